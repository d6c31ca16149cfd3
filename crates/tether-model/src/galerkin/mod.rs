//! The paper's Galerkin tether–UAV model (docs/model.md §4–5), for any number n of modes per
//! direction.
//!
//! * Modes: U_k(s) = sin(β_k s/l) in both directions with β tan β = ρl/m ([`modes`]).
//! * Unknowns: q = [q11..q1n, q21..q2n], u1 = Σ q1k U_k along e1(s), u2 = Σ q2k U_k along e2(s);
//!   state x = (q, q̇), 4n numbers.
//! * Equations: M q̈ = Q_g − F_int(q) + Q_drag(q, q̇, t) + Q_uav(q̇, t) ([`operators`]), with
//!   M, Q_g precomputed, F_int and Q_drag by Gauss–Legendre quadrature at every evaluation (one
//!   pass over the points, no trigonometric functions: the deformed angle enters through
//!   sin θ = (sin θ0 (1 + e1) + cos θ0 e2)/|r,s|), and Q_uav from the tip values and
//!   [`crate::loads::uav_loads`].
//! * Outputs: the force-method tensions (docs/model.md §8.1–8.2), the UAV motion, the loads and
//!   the validity flags (lowest point, minimum axial force).

mod diagnostics;
mod kernel;
mod modal;
pub mod modes;
pub mod operators;
pub mod quadrature;
#[cfg(test)]
mod tests;

use std::sync::Arc;

pub use modal::ModalAnalysis;
pub use modes::{beta_root, beta_roots, Modes};
pub use operators::{CubicOperators, Operators, PointData};

use super::loads::{total_wind, uav_loads_in, UavLoads};
use super::params::{CableDragLaw, OperatingPoint, Parameters};
use super::statics::{no_equilibrium_message, unphysical_message, StaticSolution};
use super::wind::WindField;
use crate::signals::Inputs;
use crate::system::{ModelError, Outputs, StaticSummary, TetherSystem};

/// [`TetherSystem::check_state`] rejects a state whose Green–Lagrange strain exceeds this in
/// magnitude at any quadrature point. Real tethers break below 5 % strain; the static strain of
/// Table 1 is 1e-3 and the (unconverged) modal strain of a 2+2 gust run stays near 1e-2, so 0.2
/// only trips when the integration has blown up.
pub const STRAIN_LIMIT: f64 = 0.2;

use crate::numerics::math;
pub use crate::numerics::RK4_STABILITY_LIMIT;

/// Intervals of the uniform grid on which the lowest point and the minimum axial force of the
/// deformed cable are sampled (the static lowest point is added to it).
pub const OUTPUT_GRID_INTERVALS: usize = 400;

#[derive(Debug, Clone)]
struct Scratch {
    kernel: kernel::KernelScratch,
    force: Vec<f64>,
    dx: Vec<f64>,
}

/// The Galerkin model in its static equilibrium, implementing [`TetherSystem`].
#[derive(Debug, Clone)]
pub struct GalerkinSystem {
    params: Parameters,
    op: OperatingPoint,
    solution: Arc<StaticSolution>,
    summary: StaticSummary,
    modes: Modes,
    quad: Arc<PointData>,
    blocks: Arc<kernel::Blocks>,
    grid: Arc<PointData>,
    ops: Arc<Operators>,
    ea: f64,
    rho: f64,
    /// ½ ρ_f C_dn d.
    kn: f64,
    /// ½ ρ_f C_dt d.
    kt: f64,
    top_sin: f64,
    top_cos: f64,
    omega_max: f64,
    /// Whether the kernel runs the build chosen for this CPU (AVX2 where it has it) rather than
    /// the portable one (the tests compare the two).
    avx2: bool,
    scratch: Box<Scratch>,
    /// The wind over the height (docs/model.md §14); boxed so that [`crate::AnyTether`]'s
    /// variants stay of similar size.
    wind: Box<WindField>,
}

impl GalerkinSystem {
    /// Solves the statics at `op` and builds the model.
    ///
    /// Errors: a parameter out of range; no static equilibrium; an unphysical static state (cable
    /// or UAV below the anchor) unless `params.allow_unphysical_statics`, as
    /// [`ModelError::Unphysical`] with the reason and the fix; a `solver_step` beyond the RK4
    /// stability limit of the chosen modes.
    pub fn new(params: &Parameters, op: &OperatingPoint) -> Result<Self, ModelError> {
        params.validate()?;
        super::params::validate_operating_point(op)?;
        // No equilibrium (the tension vanishes) is refused with the fixes that give one.
        let solution = StaticSolution::solve(params, op).map_err(|e| match e {
            ModelError::NoEquilibrium(reason) => {
                ModelError::Unphysical(no_equilibrium_message(params, op, &reason))
            }
            other => other,
        })?;
        if !solution.is_physical() && !params.allow_unphysical_statics {
            return Err(ModelError::Unphysical(unphysical_message(
                params, op, &solution,
            )));
        }
        let summary = *solution.summary();
        let l = params.cable_length;
        let n = params.galerkin_modes;
        let mu = params.cable_linear_density * l / params.uav_mass;
        let modes = Modes::new(mu, n, l);
        let (qs, qw) = quadrature::gauss_legendre_on(params.galerkin_quadrature_points, 0.0, l);
        let quad = PointData::new(&solution, &modes, &qs, &qw);
        let mut gs: Vec<f64> = (0..=OUTPUT_GRID_INTERVALS)
            .map(|i| l * i as f64 / OUTPUT_GRID_INTERVALS as f64)
            .collect();
        gs.push(summary.lowest_s);
        gs.sort_by(|a, b| a.total_cmp(b));
        gs.dedup();
        let gw = vec![0.0; gs.len()];
        let grid = PointData::new(&solution, &modes, &gs, &gw);
        let ea = params.axial_stiffness();
        let ops = Operators::new(
            &quad,
            &modes,
            params.cable_linear_density,
            ea,
            params.uav_mass,
            params.gravity,
            summary.top_angle,
        )
        .map_err(ModelError::NoEquilibrium)?;
        let (top_sin, top_cos) = math::sin_cos(summary.top_angle);
        let blocks = kernel::Blocks::new(&quad, n);
        let mut sys = GalerkinSystem {
            params: params.clone(),
            op: *op,
            solution: Arc::new(solution),
            summary,
            modes,
            quad: Arc::new(quad),
            grid: Arc::new(grid),
            ops: Arc::new(ops),
            ea,
            rho: params.cable_linear_density,
            kn: 0.5
                * params.air_density
                * params.cable_normal_drag_coefficient
                * params.cable_diameter,
            kt: 0.5
                * params.air_density
                * params.cable_tangential_drag_coefficient
                * params.cable_diameter,
            top_sin,
            top_cos,
            omega_max: 0.0,
            avx2: kernel::avx2_available(),
            scratch: Box::new(Scratch {
                kernel: kernel::KernelScratch::new(blocks.np),
                force: vec![0.0; 2 * n],
                dx: vec![0.0; 4 * n],
            }),
            blocks: Arc::new(blocks),
            wind: Box::new(WindField::new(params, op.wind_speed)),
        };
        let modal = sys.modal_analysis();
        let f_max = modal
            .frequencies_hz
            .iter()
            .fold(0.0_f64, |a, f| a.max(f.abs()));
        sys.omega_max = 2.0 * std::f64::consts::PI * f_max;
        // Only the fixed-step RK4 has a stability limit on solver_step: the adaptive integrators
        // choose their own step (docs/model.md §7.4).
        if params.integrator == crate::params::IntegratorKind::Rk4 {
            crate::validity::check_solver_step(
                params,
                sys.omega_max,
                &format!(
                    "for {n} Galerkin modes (their fastest structural mode; fewer galerkin_modes \
                     allow a longer step)"
                ),
            )?;
        }
        Ok(sys)
    }

    /// The operating point the statics were computed at.
    pub fn operating_point(&self) -> &OperatingPoint {
        &self.op
    }

    /// The largest RK4 step this mode set accepts (s).
    pub fn max_stable_step(&self) -> f64 {
        crate::validity::max_solver_step(self.omega_max)
    }

    /// Tip displacement (u1(l), u2(l)) of the modal vector `q` (2n).
    fn tip_of(&self, q: &[f64]) -> (f64, f64) {
        let n = self.modes.len();
        let (mut a, mut b) = (0.0, 0.0);
        for k in 0..n {
            a += q[k] * self.ops.tip[k];
            b += q[n + k] * self.ops.tip[k];
        }
        (a, b)
    }

    /// UAV loads at the state's tip velocity.
    fn uav_at(&self, x: &[f64], wind: [f64; 2], rotor_speeds: &[f64; 4]) -> (UavLoads, [f64; 2]) {
        let d = 2 * self.modes.len();
        let (v1, v2) = self.tip_of(&x[d..2 * d]);
        let vel = [
            v1 * self.top_cos - v2 * self.top_sin,
            v1 * self.top_sin + v2 * self.top_cos,
        ];
        (uav_loads_in(&self.params, wind, rotor_speeds, vel), vel)
    }

    /// The UAV's height above the anchor in state `x` (m).
    fn uav_height(&self, x: &[f64]) -> f64 {
        let (u1, u2) = self.tip_of(&x[..2 * self.modes.len()]);
        self.summary.uav_y + u1 * self.top_sin + u2 * self.top_cos
    }

    /// Writes the wind at every quadrature point (at its static height: the Galerkin model's
    /// small-displacement frame, docs/model.md §14.2) into the kernel's scratch and returns the wind
    /// at the UAV (at its current height). `with_gust` false: the mean field of the statics.
    fn load_wind(&mut self, t: f64, x: &[f64], u: &Inputs, with_gust: bool) -> [f64; 2] {
        let sc = &mut self.scratch.kernel;
        if self.wind.is_uniform() {
            let horizontal = if with_gust {
                total_wind(&self.params, u.wind_speed, t)
            } else {
                u.wind_speed
            };
            sc.wind_x.iter_mut().for_each(|v| *v = horizontal);
            sc.wind_y
                .iter_mut()
                .for_each(|v| *v = u.vertical_wind_speed);
            return [horizontal, u.vertical_wind_speed];
        }
        let heights = &self.blocks.y0;
        for ((wx, wy), &z) in sc.wind_x.iter_mut().zip(sc.wind_y.iter_mut()).zip(heights) {
            let w = if with_gust {
                self.wind.at(&self.params, u, t, z)
            } else {
                self.wind.mean_at(u, z)
            };
            (*wx, *wy) = (w[0], w[1]);
        }
        let z = self.uav_height(x);
        if with_gust {
            self.wind.at(&self.params, u, t, z)
        } else {
            self.wind.mean_at(u, z)
        }
    }

    /// Q = Q_g − F_int + Q_drag + Q_uav into `scratch.force`, in the wind already loaded
    /// ([`Self::load_wind`]) with `uav_wind` at the UAV. Allocates nothing.
    fn accumulate(&mut self, x: &[f64], uav_wind: [f64; 2], rotor_speeds: &[f64; 4]) -> UavLoads {
        let n = self.modes.len();
        let c = kernel::Constants {
            ea: self.ea,
            kn: self.kn,
            kt: self.kt,
        };
        let law = match self.params.cable_drag_law {
            CableDragLaw::Paper => kernel::LAW_PAPER,
            CableDragLaw::Reference => kernel::LAW_REFERENCE,
            CableDragLaw::Exact => kernel::LAW_EXACT,
        };
        kernel::run(
            law,
            self.avx2,
            &self.blocks,
            &mut self.scratch.kernel,
            x,
            &c,
            &mut self.scratch.force,
        );
        // UAV loads at the tip (lift, drag; the weight is in Q_g)
        let (loads, _) = self.uav_at(x, uav_wind, rotor_speeds);
        let mg = self.params.uav_weight();
        let (fx, fy) = (loads.force[0], loads.force[1] + mg);
        let f1 = fx * self.top_cos + fy * self.top_sin;
        let f2 = -fx * self.top_sin + fy * self.top_cos;
        let sc = &mut self.scratch;
        for k in 0..n {
            let t = self.ops.tip[k];
            sc.force[k] += self.ops.gravity[k] + t * f1;
            sc.force[n + k] += self.ops.gravity[n + k] + t * f2;
        }
        loads
    }

    /// e1, e2 at quadrature point `i` for the modal vector `q`.
    fn strains_at(&self, pts: &PointData, i: usize, q: &[f64]) -> (f64, f64) {
        let n = self.modes.len();
        let nq = pts.len;
        let (mut u1, mut u1s, mut u2, mut u2s) = (0.0, 0.0, 0.0, 0.0);
        for k in 0..n {
            let (u, us) = (pts.u[k * nq + i], pts.us[k * nq + i]);
            u1 += q[k] * u;
            u1s += q[k] * us;
            u2 += q[n + k] * u;
            u2s += q[n + k] * us;
        }
        let kk = pts.k[i];
        (u1s - kk * u2, u2s + kk * u1)
    }

    /// q̈ = M⁻¹ Q into `dx[2n..]` and q̇ into `dx[..2n]`, from `scratch.force`.
    fn finish_derivative(&self, x: &[f64], dx: &mut [f64]) {
        let n = self.modes.len();
        let d = 2 * n;
        dx[..d].copy_from_slice(&x[d..2 * d]);
        let minv = &self.ops.mass_block_inv;
        let f = &self.scratch.force;
        for j in 0..n {
            let row = &minv[j * n..(j + 1) * n];
            let (mut a, mut b) = (0.0, 0.0);
            for k in 0..n {
                a += row[k] * f[k];
                b += row[k] * f[n + k];
            }
            dx[d + j] = a;
            dx[d + n + j] = b;
        }
    }
}

impl TetherSystem for GalerkinSystem {
    fn set_time_origin(&mut self, t0: f64) {
        self.wind.set_origin(t0);
    }

    fn state_len(&self) -> usize {
        4 * self.modes.len()
    }

    fn initial_state(&self, x: &mut [f64]) {
        x.iter_mut().for_each(|v| *v = 0.0);
    }

    fn derivative(&mut self, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
        let wind = self.load_wind(t, x, u, true);
        self.accumulate(x, wind, &u.rotor_speeds);
        self.finish_derivative(x, dx);
    }

    fn outputs(&mut self, t: f64, x: &[f64], u: &Inputs) -> Outputs {
        let n = self.modes.len();
        let d = 2 * n;
        let wind = self.load_wind(t, x, u, true);
        let loads = self.accumulate(x, wind, &u.rotor_speeds);
        let mut dx = std::mem::take(&mut self.scratch.dx);
        self.finish_derivative(x, &mut dx);
        let (_, vel) = self.uav_at(x, wind, &u.rotor_speeds);
        let (c, s) = (self.top_cos, self.top_sin);
        let (u1l, u2l) = self.tip_of(&x[..d]);
        let (a1, a2) = self.tip_of(&dx[d..2 * d]);
        let m = self.params.uav_mass;
        let acc_tip = [a1 * c - a2 * s, a1 * s + a2 * c];
        // force method: the cable force on the UAV = (lift + drag + weight) − m ü(l)
        let top = [
            loads.force[0] - m * acc_tip[0],
            loads.force[1] - m * acc_tip[1],
        ];
        // global momentum balance for the anchor force R
        let quad = &*self.quad;
        let nq = quad.len;
        let (mut mom, mut ext) = ([0.0; 2], [0.0; 2]);
        for i in 0..nq {
            let (mut a1, mut a2) = (0.0, 0.0);
            for k in 0..n {
                let uk = quad.u[k * nq + i];
                a1 += dx[d + k] * uk;
                a2 += dx[d + n + k] * uk;
            }
            let (s0, c0, w) = (quad.sin0[i], quad.cos0[i], quad.w[i]);
            mom[0] += w * self.rho * (a1 * c0 - a2 * s0);
            mom[1] += w * self.rho * (a1 * s0 + a2 * c0);
            let (f1, f2) = self.scratch.kernel.drag_at(i);
            ext[0] += w * (f1 * c0 - f2 * s0);
            ext[1] += w * (f1 * s0 + f2 * c0);
        }
        ext[1] -= self.params.cable_weight();
        let r = [
            mom[0] + m * acc_tip[0] - ext[0] - loads.force[0],
            mom[1] + m * acc_tip[1] - ext[1] - loads.force[1],
        ];
        self.scratch.dx = dx;
        // lowest point and minimum axial force on the output grid
        let grid = &*self.grid;
        let (mut lowest, mut min_n) = (f64::INFINITY, f64::INFINITY);
        for i in 0..grid.len {
            let (mut u1, mut u2) = (0.0, 0.0);
            for k in 0..n {
                let uk = grid.u[k * grid.len + i];
                u1 += x[k] * uk;
                u2 += x[n + k] * uk;
            }
            let y = grid.y0[i] + u1 * grid.sin0[i] + u2 * grid.cos0[i];
            lowest = lowest.min(y);
            let (e1, e2) = self.strains_at(grid, i, &x[..d]);
            min_n = min_n.min(grid.p[i] + self.ea * (e1 + 0.5 * (e1 * e1 + e2 * e2)));
        }
        let mut out = Outputs {
            top_tension: math::hypot(top[0], top[1]),
            bottom_tension: math::hypot(r[0], r[1]),
            uav_tangential_displacement: u1l,
            uav_normal_displacement: u2l,
            uav_x: self.summary.uav_x + u1l * c - u2l * s,
            uav_y: self.summary.uav_y + u1l * s + u2l * c,
            uav_vx: vel[0],
            uav_vy: vel[1],
            lift: loads.lift,
            uav_drag: loads.drag,
            total_wind_speed: wind[0],
            uav_vertical_wind: wind[1],
            cable_on_ground_length: 0.0,
            cable_lowest_height: lowest,
            cable_slack: min_n < 0.0,
            min_axial_force: min_n,
            ..Outputs::default()
        };
        // `top` is the UAV's loads minus m ü: the cable's force on the UAV is its negative
        let tension = [-top[0], -top[1]];
        crate::outputs::fill_planar_vehicle(&mut out, &self.params, u, wind, acc_tip, tension);
        out
    }

    fn statics(&self) -> &StaticSummary {
        &self.summary
    }

    fn parameters(&self) -> &Parameters {
        &self.params
    }

    fn set_tunable(&mut self, p: &Parameters) {
        self.params.copy_tunable_from(p);
    }

    fn check_state(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        if x.len() != self.state_len() {
            return Err(ModelError::BadState(format!(
                "expected {} state values, got {}",
                self.state_len(),
                x.len()
            )));
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::OutOfDomain {
                time: t,
                reason: format!("state component {i} is not finite"),
            });
        }
        let d = 2 * self.modes.len();
        let quad = &*self.quad;
        for i in 0..quad.len {
            let (e1, e2) = self.strains_at(quad, i, &x[..d]);
            let eps = e1 + 0.5 * (e1 * e1 + e2 * e2);
            if eps.abs() > STRAIN_LIMIT || !eps.is_finite() {
                return Err(ModelError::OutOfDomain {
                    time: t,
                    reason: format!(
                        "the cable strain {eps:.3e} at s = {:.2} m exceeds the Galerkin model's \
                         bound {STRAIN_LIMIT}: the integration has diverged or the loads are beyond \
                         what the small-vibration model covers (reduce solver_step or the loads, or \
                         use tether_model = lumped)",
                        quad.s[i]
                    ),
                });
            }
        }
        Ok(())
    }

    fn cable_position(&self, x: &[f64], s: f64) -> [f64; 2] {
        let pt = self.solution.at(s);
        let [u1, u2] = self.cable_displacement(x, s);
        let (s0, c0) = math::sin_cos(pt.angle);
        [pt.x + u1 * c0 - u2 * s0, pt.y + u1 * s0 + u2 * c0]
    }

    fn cable_displacement(&self, x: &[f64], s: f64) -> [f64; 2] {
        let n = self.modes.len();
        let s = s.clamp(0.0, self.params.cable_length);
        let (mut u1, mut u2) = (0.0, 0.0);
        for k in 0..n {
            let uk = self.modes.value(k, s);
            u1 += x[k] * uk;
            u2 += x[n + k] * uk;
        }
        [u1, u2]
    }
}
