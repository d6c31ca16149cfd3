//! Seeded Dryden or von Kármán turbulence on a fixed time grid, correlated between heights
//! (docs/model.md §14.3, §14.6).
//!
//! * **Filters.** The longitudinal component is Dryden's first-order filter
//!   H_u(s) = σ_u √(2L_u/(πV)) / (1 + (L_u/V) s), the vertical one Dryden's second-order filter
//!   H_w(s) = σ_w √(L_w/(πV)) (1 + √3 (L_w/V) s) / (1 + (L_w/V) s)² (MIL-HDBK-1797), driven by white
//!   noise. Both are sampled **exactly** on the grid t_k = k Δ: a filter state x obeys
//!   x_{k+1} = Φ x_k + G n_k with Φ = e^{AΔ} and G Gᵀ = P − Φ P Φᵀ (P the stationary covariance), so
//!   the samples have the filter's autocovariance whatever Δ, and the first state is drawn from P
//!   (no start-up transient). Von Kármán's approximations (second-order longitudinal, third-order
//!   vertical) are sampled the same way by [`super::rational`].
//! * **Lateral component** (on request, [`TurbulenceSpec::lateral`]): v′ has the vertical
//!   component's shape with L_v = L_u (MIL-F-8785C; MIL-HDBK-1797 writes the same filter with
//!   2L_v = L_u): Dryden's H_v(s) = σ_v √(L_v/(πV)) (1 + √3 (L_v/V) s) / (1 + (L_v/V) s)², von
//!   Kármán's vertical-shape approximation at τ = L_v/V (docs/model.md §14.8). Its noise streams
//!   are their own ([`LATERAL_STREAM`] …), so u′ and w′ keep their bits with or without it.
//! * **Heights.** K channels at heights z_j = j Δz from the anchor to the cable length; the white
//!   noise of channel j is ρ_j n_{j−1} + √(1 − ρ_j²) η_j with ρ_j = exp(−Δz/L_u), so every pair of
//!   channels has the frequency-independent coherence γ = exp(−|z_i − z_j| / L_u).
//! * **Random access.** The samples are computed in blocks of [`BLOCK`] from checkpoints of the
//!   filter states kept for every block generated so far; the field at any (t, z) is a pure
//!   function of the seed, the parameters, t and z, so any integrator stage, any communication step
//!   and any restored FMU state see the same wind.

use super::dryden::DiscreteDryden;
use super::rational::{rational_draw, rational_step, DiscreteRational, VON_KARMAN_U, VON_KARMAN_W};
use super::rng::standard_normal;
use crate::params::TurbulenceSpectrum;

/// Samples per block of the cache (each block is computed from the filter states at its start).
pub const BLOCK: usize = 512;

/// The most channels: heights closer than L_u/4 add nothing but cost.
pub const MAX_CHANNELS: usize = 65;

/// The number of height channels for a cable of `top_height` and a length scale L_u: at most L_u/4
/// apart, at least 2, at most [`MAX_CHANNELS`].
pub fn channel_count(top_height: f64, length_scale: f64) -> usize {
    ((4.0 * top_height / length_scale).ceil() as usize + 1).clamp(2, MAX_CHANNELS)
}

/// Filter states of one channel. Dryden: x_u (first-order), x_w1, x_w2 (second-order); von
/// Kármán: x_u1, x_u2 (second-order), x_w1 … x_w3 (third-order); then from [`LATERAL_STATE`] on
/// the lateral filter's states (Dryden 2, von Kármán 3), zero without the lateral component.
type ChannelState = [f64; 8];

/// The index in [`ChannelState`] of the lateral filter's first state.
const LATERAL_STATE: usize = 5;

/// The first noise stream (component number of [`Turbulence::noise`]) of the lateral filter: past
/// every stream the longitudinal and vertical filters use (at most 5), so that switching the
/// lateral component on leaves their random numbers, and so their bits, unchanged.
pub const LATERAL_STREAM: usize = 8;

/// The components of one sample: [u′, w′, v′] (the first two are what the planar models read).
type Sample = [f64; 3];

/// The discrete filters of the selected spectrum.
#[derive(Debug, Clone, PartialEq)]
enum Filters {
    /// The Dryden filters; the second one's vertical part is the lateral filter (the vertical
    /// shape at τ_v = L_v/V).
    Dryden(Box<[DiscreteDryden; 2]>),
    /// The longitudinal, the vertical and the lateral filter; the noise streams of u are
    /// 0 … n_u − 1, those of w follow, those of v start at [`LATERAL_STREAM`].
    Rational(Box<[DiscreteRational; 3]>),
}

/// The turbulence generator of one parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    seed: u64,
    dt: f64,
    sigma_u: f64,
    sigma_w: f64,
    /// σ_v (m/s); 0 without the lateral component.
    sigma_v: f64,
    /// Whether the lateral component v′ is generated.
    lateral: bool,
    /// t_0 of the grid t_k = t_0 + k Δ: the experiment's start time ([`Turbulence::set_origin`]).
    origin: f64,
    filters: Filters,
    /// Channel heights z_j (m), equally spaced from 0.
    spacing: f64,
    channels: usize,
    /// ρ between neighbouring channels and √(1 − ρ²).
    rho: f64,
    rho_complement: f64,
    /// Filter states of every channel at the start of blocks 0, 1, … generated so far.
    checkpoints: Vec<Vec<ChannelState>>,
    /// The two most recently used blocks: (block index, samples (BLOCK + 1) × channels of
    /// [u', w', v']).
    cache: Vec<(usize, Vec<Sample>)>,
}

/// What the turbulence needs to know (docs/model.md §14.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbulenceSpec {
    /// Seed of the random numbers.
    pub seed: u64,
    /// σ_u (m/s).
    pub sigma_u: f64,
    /// σ_w (m/s).
    pub sigma_w: f64,
    /// σ_v (m/s), used when `lateral`.
    pub sigma_v: f64,
    /// Whether to generate the lateral component v′ (the three-dimensional models read it; the
    /// planar ones do not, and do not pay for it).
    pub lateral: bool,
    /// L_u (m); L_w = L_u / 2, L_v = L_u.
    pub length_scale: f64,
    /// The mean wind that convects the turbulence, V (m/s, > 0).
    pub convection_speed: f64,
    /// Sample period Δ (s).
    pub sample_period: f64,
    /// The highest channel (m): the cable length.
    pub top_height: f64,
    /// The spectrum (docs/model.md §14.3, §14.6).
    pub spectrum: TurbulenceSpectrum,
}

impl Turbulence {
    /// The generator of `spec`.
    pub fn new(spec: &TurbulenceSpec) -> Self {
        let tau_u = spec.length_scale / spec.convection_speed;
        let channels = channel_count(spec.top_height, spec.length_scale);
        let spacing = spec.top_height / (channels - 1) as f64;
        let rho = libm::exp(-spacing / spec.length_scale);
        Turbulence {
            seed: spec.seed,
            dt: spec.sample_period,
            sigma_u: spec.sigma_u,
            sigma_w: spec.sigma_w,
            sigma_v: if spec.lateral { spec.sigma_v } else { 0.0 },
            lateral: spec.lateral,
            filters: match spec.spectrum {
                TurbulenceSpectrum::Dryden => Filters::Dryden(Box::new([
                    DiscreteDryden::new(tau_u, 0.5 * tau_u, spec.sample_period),
                    DiscreteDryden::new(tau_u, tau_u, spec.sample_period),
                ])),
                TurbulenceSpectrum::VonKarman => Filters::Rational(Box::new([
                    DiscreteRational::new(&VON_KARMAN_U, tau_u, spec.sample_period),
                    DiscreteRational::new(&VON_KARMAN_W, 0.5 * tau_u, spec.sample_period),
                    DiscreteRational::new(&VON_KARMAN_W, tau_u, spec.sample_period),
                ])),
            },
            spacing,
            channels,
            rho,
            rho_complement: libm::sqrt(1.0 - rho * rho),
            origin: 0.0,
            checkpoints: Vec::new(),
            cache: Vec::with_capacity(2),
        }
    }

    /// Starts the grid at `t0`, t_k = t_0 + k Δ (docs/model.md §14.3): the experiment's start time,
    /// so that the wind costs the same whatever the absolute time and has its statistics from the
    /// first instant of the run. 0 by default (the grid of a run that starts at 0 is unchanged).
    /// Moving the origin forgets every generated block.
    pub fn set_origin(&mut self, t0: f64) {
        if t0.to_bits() != self.origin.to_bits() {
            self.origin = t0;
            self.checkpoints.clear();
            self.cache.clear();
        }
    }

    /// The number of blocks of [`BLOCK`] samples generated so far (their checkpoints are kept).
    pub fn generated_blocks(&self) -> usize {
        self.checkpoints.len()
    }

    /// The channel heights (m).
    pub fn channel_heights(&self) -> Vec<f64> {
        (0..self.channels)
            .map(|j| j as f64 * self.spacing)
            .collect()
    }

    /// The correlated white noise of sample `k` for every channel, component `component` (0: the
    /// first-order filter, 1 and 2: the second-order one), into `out`.
    fn noise(&self, k: u64, component: u64, out: &mut [f64]) {
        let mut previous = 0.0;
        for (j, o) in out.iter_mut().enumerate() {
            let eta = standard_normal(self.seed, component * MAX_CHANNELS as u64 + j as u64, k);
            previous = if j == 0 {
                eta
            } else {
                self.rho * previous + self.rho_complement * eta
            };
            *o = previous;
        }
    }

    /// The noise of `streams` components of sample `index` for every channel.
    fn noises(&self, index: u64, streams: usize) -> Vec<Vec<f64>> {
        (0..streams)
            .map(|c| {
                let mut v = vec![0.0; self.channels];
                self.noise(index, c as u64, &mut v);
                v
            })
            .collect()
    }

    fn first_states(&self) -> Vec<ChannelState> {
        let k = self.channels;
        let mut states: Vec<ChannelState> = match &self.filters {
            Filters::Dryden(f) => {
                let n = self.noises(0, 3);
                let p = &f[0].p_w;
                (0..k)
                    .map(|j| {
                        let mut x = [0.0; 8];
                        x[0] = n[0][j];
                        x[1] = p[0][0] * n[1][j];
                        x[2] = p[1][0] * n[1][j] + p[1][1] * n[2][j];
                        x
                    })
                    .collect()
            }
            Filters::Rational(f) => {
                let n = self.noises(0, f[0].order + f[1].order);
                (0..k)
                    .map(|j| {
                        let mut x = [0.0; 8];
                        rational_draw(&f[0], &f[0].p_chol, &n, 0, j, &mut x[..f[0].order]);
                        let (o, rest) = (f[0].order, f[1].order);
                        rational_draw(&f[1], &f[1].p_chol, &n, o, j, &mut x[o..o + rest]);
                        x
                    })
                    .collect()
            }
        };
        if self.lateral {
            let n = self.lateral_noises(0);
            for (j, x) in states.iter_mut().enumerate() {
                let v = &mut x[LATERAL_STATE..];
                match &self.filters {
                    Filters::Dryden(f) => {
                        let p = &f[1].p_w;
                        v[0] = p[0][0] * n[0][j];
                        v[1] = p[1][0] * n[0][j] + p[1][1] * n[1][j];
                    }
                    Filters::Rational(f) => {
                        rational_draw(&f[2], &f[2].p_chol, &n, 0, j, &mut v[..f[2].order]);
                    }
                }
            }
        }
        states
    }

    /// The number of noise streams of the lateral filter.
    fn lateral_streams(&self) -> usize {
        match &self.filters {
            Filters::Dryden(_) => 2,
            Filters::Rational(f) => f[2].order,
        }
    }

    /// The lateral filter's noise of sample `index` for every channel (streams from
    /// [`LATERAL_STREAM`]).
    fn lateral_noises(&self, index: u64) -> Vec<Vec<f64>> {
        (0..self.lateral_streams())
            .map(|c| {
                let mut v = vec![0.0; self.channels];
                self.noise(index, (LATERAL_STREAM + c) as u64, &mut v);
                v
            })
            .collect()
    }

    fn output(&self, x: &ChannelState) -> Sample {
        let v = &x[LATERAL_STATE..];
        match &self.filters {
            Filters::Dryden(f) => {
                let (c, cv) = (&f[0].c_w, &f[1].c_w);
                [
                    self.sigma_u * x[0],
                    self.sigma_w * (c[0] * x[1] + c[1] * x[2]),
                    self.sigma_v * (cv[0] * v[0] + cv[1] * v[1]),
                ]
            }
            Filters::Rational(f) => {
                let (nu, nw, nv) = (f[0].order, f[1].order, f[2].order);
                let dot = |c: &[f64], x: &[f64]| c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>();
                [
                    self.sigma_u * dot(&f[0].c[..nu], &x[..nu]),
                    self.sigma_w * dot(&f[1].c[..nw], &x[nu..nu + nw]),
                    self.sigma_v * dot(&f[2].c[..nv], &v[..nv]),
                ]
            }
        }
    }

    /// Computes block `b` (its samples and the checkpoint of block b + 1), generating the blocks
    /// before it first if they have never been generated.
    fn generate(&mut self, b: usize) -> Vec<Sample> {
        if self.checkpoints.is_empty() {
            let first = self.first_states();
            self.checkpoints.push(first);
        }
        while self.checkpoints.len() <= b {
            let last = self.checkpoints.len() - 1;
            self.run_block(last);
        }
        self.run_block(b)
    }

    fn run_block(&mut self, b: usize) -> Vec<Sample> {
        let k = self.channels;
        let filters = self.filters.clone();
        let mut state = self.checkpoints[b].clone();
        let mut samples = Vec::with_capacity((BLOCK + 1) * k);
        samples.extend(state.iter().map(|x| self.output(x)));
        let streams = match &filters {
            Filters::Dryden(_) => 3,
            Filters::Rational(f) => f[0].order + f[1].order,
        };
        let mut n = vec![vec![0.0; k]; streams];
        let mut nv = vec![vec![0.0; k]; self.lateral_streams()];
        for i in 1..=BLOCK {
            let index = (b * BLOCK + i) as u64;
            for (c, v) in n.iter_mut().enumerate() {
                self.noise(index, c as u64, v);
            }
            match &filters {
                Filters::Dryden(f) => {
                    let f = &f[0];
                    for (j, x) in state.iter_mut().enumerate() {
                        let (w1, w2) = (x[1], x[2]);
                        x[0] = f.a_u * x[0] + f.b_u * n[0][j];
                        x[1] = f.phi_w[0][0] * w1 + f.g_w[0][0] * n[1][j];
                        x[2] = f.phi_w[1][0] * w1
                            + f.phi_w[1][1] * w2
                            + f.g_w[1][0] * n[1][j]
                            + f.g_w[1][1] * n[2][j];
                    }
                }
                Filters::Rational(f) => {
                    let (nu, nw) = (f[0].order, f[1].order);
                    for (j, x) in state.iter_mut().enumerate() {
                        rational_step(&f[0], &n, 0, j, &mut x[..nu]);
                        rational_step(&f[1], &n, nu, j, &mut x[nu..nu + nw]);
                    }
                }
            }
            if self.lateral {
                for (c, v) in nv.iter_mut().enumerate() {
                    self.noise(index, (LATERAL_STREAM + c) as u64, v);
                }
                for (j, x) in state.iter_mut().enumerate() {
                    let v = &mut x[LATERAL_STATE..];
                    match &filters {
                        Filters::Dryden(f) => {
                            let f = &f[1];
                            let (v1, v2) = (v[0], v[1]);
                            v[0] = f.phi_w[0][0] * v1 + f.g_w[0][0] * nv[0][j];
                            v[1] = f.phi_w[1][0] * v1
                                + f.phi_w[1][1] * v2
                                + f.g_w[1][0] * nv[0][j]
                                + f.g_w[1][1] * nv[1][j];
                        }
                        Filters::Rational(f) => {
                            let order = f[2].order;
                            rational_step(&f[2], &nv, 0, j, &mut v[..order]);
                        }
                    }
                }
            }
            samples.extend(state.iter().map(|x| self.output(x)));
        }
        if self.checkpoints.len() == b + 1 {
            self.checkpoints.push(state);
        }
        samples
    }

    /// The samples of block `b`, from the cache or computed.
    fn block(&mut self, b: usize) -> &[Sample] {
        let position = match self.cache.iter().position(|(i, _)| *i == b) {
            Some(p) => p,
            None => {
                let samples = self.generate(b);
                if self.cache.len() == 2 {
                    self.cache.remove(0);
                }
                self.cache.push((b, samples));
                self.cache.len() - 1
            }
        };
        &self.cache[position].1
    }

    /// The sample [u', w'] of channel `j` at grid index `k`.
    pub fn sample(&mut self, k: usize, j: usize) -> [f64; 2] {
        let [u, w, _] = self.sample_3d(k, j);
        [u, w]
    }

    /// The sample [u', w', v'] of channel `j` at grid index `k` (v′ = 0 without the lateral
    /// component).
    pub fn sample_3d(&mut self, k: usize, j: usize) -> Sample {
        let channels = self.channels;
        let (b, i) = (k / BLOCK, k % BLOCK);
        self.block(b)[i * channels + j]
    }

    /// The turbulence [u', w'] (m/s) at time `t` and height `z`: linear in time between the grid
    /// samples; between the two channels around `z` a linear blend whose weights are normalised
    /// by the blend's standard deviation, so the variance is σ² at every height. Heights below 0
    /// take channel 0, heights above the cable length the top channel; times before the grid's
    /// origin ([`Turbulence::set_origin`], the start time) the sample at the origin.
    ///
    /// The time is first rounded to 2⁻²⁰ of a sample period, so that two times that differ only in
    /// their last bits (the same instant reached by a master's different communication steps:
    /// t0 + k·h summed differently) read the same bits of wind.
    pub fn at(&mut self, t: f64, z: f64) -> [f64; 2] {
        let [u, w, _] = self.interpolate::<2>(t, z);
        [u, w]
    }

    /// [`Turbulence::at`] with the lateral component: [u′, w′, v′] (m/s), v′ = 0 unless
    /// [`TurbulenceSpec::lateral`]. u′ and w′ are the bits of [`Turbulence::at`].
    pub fn at_3d(&mut self, t: f64, z: f64) -> [f64; 3] {
        self.interpolate::<3>(t, z)
    }

    /// The first `C` components of the interpolated sample (the others 0).
    fn interpolate<const C: usize>(&mut self, t: f64, z: f64) -> [f64; 3] {
        const TIME_QUANTUM: f64 = (1u64 << 20) as f64;
        let s = (((t - self.origin) / self.dt).max(0.0) * TIME_QUANTUM).round() / TIME_QUANTUM;
        let k = s.floor();
        let ft = s - k;
        let k = k as usize;
        let h = (z / self.spacing).clamp(0.0, (self.channels - 1) as f64);
        let j = (h.floor() as usize).min(self.channels - 2);
        let g = h - j as f64;
        let (wa, wb) = (1.0 - g, g);
        let norm = 1.0 / libm::sqrt(wa * wa + wb * wb + 2.0 * self.rho * wa * wb);
        let mut out = [0.0; 3];
        for (step, weight_t) in [(0usize, 1.0 - ft), (1, ft)] {
            let a = self.sample_3d(k + step, j);
            let b = self.sample_3d(k + step, j + 1);
            for c in 0..C {
                out[c] += weight_t * norm * (wa * a[c] + wb * b[c]);
            }
        }
        out
    }
}

#[cfg(test)]
#[path = "turbulence_tests.rs"]
mod tests;
