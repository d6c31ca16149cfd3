//! Forces on the nodes of the lumped-mass cable: axial elasticity and damping (tension only),
//! gravity, Morison drag in the wind relative to each node, and the penalty ground.
//!
//! The discretisation follows the MoorDyn line model (Hall & Goupee 2015) in 2-D so that the two can
//! be compared node for node: N segments of unstretched length L0 = l/N between nodes 0..=N (node 0
//! is the anchor, node N carries the UAV); every node owns half of each adjacent segment for its
//! mass, weight, drag and ground contact; the drag at an interior node uses the tangent through its
//! two neighbours, at the top node the direction of the top segment.

use super::node_wind::{NodeWind, PerNodeWind, UniformWind};
use crate::loads::cable_drag_per_length;
use crate::params::Parameters;

/// Constants of the discrete cable derived once from the parameters.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CableConstants {
    /// Number of segments N.
    pub segments: usize,
    /// Unstretched segment length L0 = l / N (m).
    pub segment_length: f64,
    /// 1 / L0 (1/m).
    pub inverse_length: f64,
    /// Axial stiffness EA (N).
    pub axial_stiffness: f64,
    /// Internal axial damping c (N·s): damping force = c · (dl/dt) / L0.
    pub axial_damping: f64,
    /// Cable weight per unit length ρ g (N/m).
    pub weight_per_length: f64,
    /// Mass of an interior node ρ L0 (kg).
    pub node_mass: f64,
    /// Mass of the top node: UAV mass m plus half a segment, m + ρ L0 / 2 (kg).
    pub top_mass: f64,
    /// Ground penalty (stiffness per length N/m², damping per length N·s/m²), `None` without ground.
    pub ground: Option<(f64, f64)>,
    /// Let segments carry compression too (a smooth law the static solver starts with; never in
    /// the dynamics).
    pub bilateral: bool,
}

impl CableConstants {
    /// The constants of `p`.
    pub fn new(p: &Parameters) -> Self {
        let n = p.lumped_segments;
        let l0 = p.cable_length / n as f64;
        CableConstants {
            segments: n,
            segment_length: l0,
            inverse_length: 1.0 / l0,
            axial_stiffness: p.axial_stiffness(),
            axial_damping: p.lumped_axial_damping,
            weight_per_length: p.cable_linear_density * p.gravity,
            node_mass: p.cable_linear_density * l0,
            top_mass: p.uav_mass + 0.5 * p.cable_linear_density * l0,
            ground: p
                .ground_contact
                .then_some((p.ground_stiffness, p.ground_damping)),
            bilateral: false,
        }
    }

    /// Mass of node `i` (1..=N).
    pub fn mass(&self, i: usize) -> f64 {
        if i == self.segments {
            self.top_mass
        } else {
            self.node_mass
        }
    }
}

/// Axial force of a segment with stretched length `length`, stretch rate `rate` (m/s): the elastic
/// force EA (l − L0)/L0 plus the damping c l̇ / L0 while the segment is stretched, clamped at zero
/// (a cable cannot push); zero when slack. (With `bilateral`, the linear law in both directions.)
#[inline]
pub(crate) fn axial_force(c: &CableConstants, length: f64, rate: f64) -> f64 {
    let strain = length * c.inverse_length - 1.0;
    let force = c.axial_stiffness * strain + c.axial_damping * rate * c.inverse_length;
    if c.bilateral {
        force
    } else if strain > 0.0 {
        force.max(0.0)
    } else {
        0.0
    }
}

/// The kernel's loops run over whole multiples of this many nodes or segments (one AVX2 vector of
/// `f64`, the vectoriser's step), so that no scalar remainder iterations are left.
const LANES: usize = 4;

/// Node and segment data of one force evaluation, one array per component (structure of arrays,
/// so that the loops over nodes and segments vectorise). The arrays are padded past node N and
/// segment N − 1 to whole multiples of [`LANES`]; the padding is computed on and never read back.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ForceScratch {
    /// Number of segments N.
    n: usize,
    /// Node positions x, y and velocities vx, vy of nodes 0..=N (node 0, the anchor, stays at 0).
    x: Vec<f64>,
    y: Vec<f64>,
    vx: Vec<f64>,
    vy: Vec<f64>,
    /// The wind (horizontal, vertical) at nodes 0..=N (m/s), set by the caller before
    /// [`node_forces`] ([`ForceScratch::wind_mut`]); not read while `uniform_wind` is set.
    wx: Vec<f64>,
    wy: Vec<f64>,
    /// The one wind at every node ([`ForceScratch::set_uniform_wind`]): the kernel then reads this
    /// pair instead of the arrays (the paper's field, docs/model.md §14.2).
    uniform_wind: Option<[f64; 2]>,
    /// Whether [`ForceScratch::set_uniform_wind`] takes the fast path above (default) or fills the
    /// arrays like a sheared field (for the benchmark that compares the two).
    uniform_fast_path: bool,
    /// Unit vector (ux, uy) of segments 0..N from the lower to the upper node (segment j joins
    /// nodes j and j+1; zero for a zero-length segment).
    ux: Vec<f64>,
    uy: Vec<f64>,
    /// Stretched length of segments 0..N (m).
    length: Vec<f64>,
    /// Axial force of segments 0..N, ≥ 0 (elastic + damping, zero when slack) (N); negative only
    /// with `bilateral`.
    force: Vec<f64>,
    /// Net force (fx, fy) on nodes 0..=N (index 0, the anchor, is left at zero) (N).
    fx: Vec<f64>,
    fy: Vec<f64>,
    /// Whether [`node_forces`] runs its AVX2 build: only ever true when [`avx2_available`] is
    /// (private, set in [`ForceScratch::new`] and [`ForceScratch::set_avx2`]; the `unsafe` calls
    /// rely on it).
    avx2: bool,
}

/// Segments 0..S and interior nodes 1..=M the kernel's loops cover: S = N and M = N − 1 rounded up
/// to whole multiples of [`LANES`].
fn padded_counts(n: usize) -> (usize, usize) {
    (n.next_multiple_of(LANES), (n - 1).next_multiple_of(LANES))
}

impl ForceScratch {
    /// Scratch space for `segments` segments, all nodes at the origin and at rest.
    pub fn new(segments: usize) -> Self {
        let (s, m) = padded_counts(segments);
        // The segment loop reads nodes 0..=S; the node loop reads nodes 0..=M + 1, segments 0..=M
        // and writes node forces 1..=M. (Segments past S are only read for padding nodes.)
        let nodes = vec![0.0; (s + 1).max(m + 2)];
        let segs = vec![0.0; s.max(m + 1)];
        ForceScratch {
            n: segments,
            x: nodes.clone(),
            y: nodes.clone(),
            vx: nodes.clone(),
            vy: nodes.clone(),
            wx: nodes.clone(),
            wy: nodes.clone(),
            uniform_wind: None,
            uniform_fast_path: true,
            ux: segs.clone(),
            uy: segs.clone(),
            length: segs.clone(),
            force: segs,
            fx: nodes.clone(),
            fy: nodes,
            avx2: avx2_available(),
        }
    }

    /// Loads the free nodes 1..=N from a state vector laid out as the model's: positions of nodes
    /// 1..=N as (x, y) pairs, then their velocities. The anchor stays at rest at the origin.
    #[inline(always)]
    pub fn load_state(&mut self, state: &[f64]) {
        let n = self.n;
        let (positions, velocities) = state[..4 * n].split_at(2 * n);
        let (x, y) = (&mut self.x[1..=n], &mut self.y[1..=n]);
        for ((x, y), r) in x
            .iter_mut()
            .zip(y.iter_mut())
            .zip(positions.chunks_exact(2))
        {
            *x = r[0];
            *y = r[1];
        }
        let (vx, vy) = (&mut self.vx[1..=n], &mut self.vy[1..=n]);
        for ((vx, vy), v) in vx
            .iter_mut()
            .zip(vy.iter_mut())
            .zip(velocities.chunks_exact(2))
        {
            *vx = v[0];
            *vy = v[1];
        }
    }

    /// The same wind `wind` (horizontal, vertical) at every node (m/s).
    pub fn set_uniform_wind(&mut self, wind: [f64; 2]) {
        if self.uniform_fast_path {
            self.uniform_wind = Some(wind);
        } else {
            self.wx.iter_mut().for_each(|v| *v = wind[0]);
            self.wy.iter_mut().for_each(|v| *v = wind[1]);
            self.uniform_wind = None;
        }
    }

    /// The wind (horizontal, vertical) at nodes 0..=N, to be written (m/s).
    pub fn wind_mut(&mut self) -> (&mut [f64], &mut [f64]) {
        let n = self.n;
        self.uniform_wind = None;
        (&mut self.wx[..=n], &mut self.wy[..=n])
    }

    /// The wind (horizontal, vertical) at node `i` (0..=N) (m/s).
    pub fn wind(&self, i: usize) -> [f64; 2] {
        self.uniform_wind
            .unwrap_or_else(|| [self.wx[..=self.n][i], self.wy[..=self.n][i]])
    }

    /// Switches the uniform-wind fast path on (default) or off; the results are the same bits.
    pub fn set_uniform_fast_path(&mut self, on: bool) {
        self.uniform_fast_path = on;
    }

    /// Chooses the AVX2 build (`true`, if the CPU has AVX2) or the portable one (`false`).
    #[cfg(test)]
    pub fn set_avx2(&mut self, on: bool) {
        self.avx2 = on && avx2_available();
    }

    /// Sets node `i` (1..=N) to position `r` and velocity `v`.
    pub fn set_node(&mut self, i: usize, r: [f64; 2], v: [f64; 2]) {
        assert!((1..=self.n).contains(&i), "node {i} is not a free node");
        (self.x[i], self.y[i]) = (r[0], r[1]);
        (self.vx[i], self.vy[i]) = (v[0], v[1]);
    }

    /// Position of node `i` (0..=N).
    pub fn position(&self, i: usize) -> [f64; 2] {
        [self.x[..=self.n][i], self.y[..=self.n][i]]
    }

    /// Velocity of node `i` (0..=N).
    pub fn velocity(&self, i: usize) -> [f64; 2] {
        [self.vx[..=self.n][i], self.vy[..=self.n][i]]
    }

    /// Heights y of nodes 0..=N (m).
    pub fn heights(&self) -> &[f64] {
        &self.y[..=self.n]
    }

    /// Net force on node `i` (0..=N) after [`node_forces`].
    pub fn node_force(&self, i: usize) -> [f64; 2] {
        [self.fx[..=self.n][i], self.fy[..=self.n][i]]
    }

    /// Unit vector of segment `j` (0..N) after [`node_forces`].
    pub fn direction(&self, j: usize) -> [f64; 2] {
        [self.ux[..self.n][j], self.uy[..self.n][j]]
    }

    /// Stretched lengths of segments 0..N after [`node_forces`] (m).
    pub fn lengths(&self) -> &[f64] {
        &self.length[..self.n]
    }

    /// Axial forces of segments 0..N after [`node_forces`] (N).
    pub fn axial_forces(&self) -> &[f64] {
        &self.force[..self.n]
    }
}

/// Whether this CPU runs the AVX2 build of [`node_forces`].
pub(crate) fn avx2_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Computes the segment states and the net force on every free node 1..=N from the node positions
/// and velocities loaded into `s` (see [`ForceScratch::load_state`]).
///
/// The wind at every node is the scratch's (set before the call), `uav_force` the lift + drag +
/// weight of the UAV (eqs 14–16,
/// from [`crate::loads::uav_loads`]). [`ForceScratch::node_force`] then gives the force on
/// node i.
/// Allocates nothing. The AVX2 build (`s.avx2`) performs the same operations in the same order as
/// the portable one (no fused multiply-add), so the two agree bit for bit.
pub(crate) fn node_forces(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    s: &mut ForceScratch,
) {
    #[cfg(target_arch = "x86_64")]
    if s.avx2 {
        // SAFETY: `s.avx2` (private) is only true when `avx2_available` is, i.e. the CPU has AVX2,
        // the one requirement of `node_forces_avx2`.
        unsafe { node_forces_avx2(c, p, uav_force, s) };
        return;
    }
    node_forces_impl(c, p, uav_force, s)
}

/// The state derivative of the cable for the state vector `state` (the model's layout, see
/// [`ForceScratch::load_state`]) into `dx` (same layout: the velocities, then the accelerations
/// force / mass of nodes 1..=N), through [`node_forces`]; `s` keeps the node and segment data.
/// Loading, force assembly and the division by the masses all run in the AVX2 build when `s.avx2`.
pub(crate) fn state_derivative(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    state: &[f64],
    dx: &mut [f64],
    s: &mut ForceScratch,
) {
    #[cfg(target_arch = "x86_64")]
    if s.avx2 {
        // SAFETY: `s.avx2` (private) is only true when `avx2_available` is, i.e. the CPU has AVX2,
        // the one requirement of `state_derivative_avx2`.
        unsafe { state_derivative_avx2(c, p, uav_force, state, dx, s) };
        return;
    }
    state_derivative_impl(c, p, uav_force, state, dx, s)
}

/// [`state_derivative_impl`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2 (checked by [`avx2_available`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn state_derivative_avx2(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    state: &[f64],
    dx: &mut [f64],
    s: &mut ForceScratch,
) {
    state_derivative_impl(c, p, uav_force, state, dx, s)
}

#[inline(always)]
fn state_derivative_impl(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    state: &[f64],
    dx: &mut [f64],
    s: &mut ForceScratch,
) {
    let n = c.segments;
    s.load_state(state);
    node_forces_impl(c, p, uav_force, s);
    let (rates, accelerations) = dx[..4 * n].split_at_mut(2 * n);
    rates.copy_from_slice(&state[2 * n..4 * n]);
    let (inner, top) = (1.0 / c.node_mass, 1.0 / c.top_mass);
    let (fx, fy) = (&s.fx[1..=n], &s.fy[1..=n]);
    for ((a, fx), fy) in accelerations.chunks_exact_mut(2).zip(fx).zip(fy) {
        a[0] = fx * inner;
        a[1] = fy * inner;
    }
    accelerations[2 * n - 2] = fx[n - 1] * top;
    accelerations[2 * n - 1] = fy[n - 1] * top;
}

/// [`node_forces_impl`] compiled for AVX2 (four nodes per instruction).
///
/// # Safety
/// The CPU must support AVX2 (checked by [`avx2_available`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn node_forces_avx2(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    s: &mut ForceScratch,
) {
    node_forces_impl(c, p, uav_force, s)
}

/// The force assembly. Every segment's vector, length (one square root), unit vector and axial
/// force are computed once, in a loop over segments, and used for both end nodes; then a loop over
/// the interior nodes adds the weight, the drag in the tangent through the two neighbours (MoorDyn's
/// q_i) and the ground; the top node (the top segment's direction as tangent, the UAV loads, half a
/// segment) comes last. Both loops run over whole multiples of [`LANES`] (the padding past the top
/// is computed and discarded; the top node's force is overwritten last), and the conditions (zero
/// length, slack, ground) are selects, not branches, so both loops vectorise without remainder.
#[inline(always)]
fn node_forces_impl(c: &CableConstants, p: &Parameters, uav_force: [f64; 2], s: &mut ForceScratch) {
    match s.uniform_wind {
        Some(wind) => node_forces_in(c, p, uav_force, s, UniformWind(wind)),
        None => {
            // moved out for the call (no allocation), so the kernel can borrow `s` mutably
            let (wx, wy) = (std::mem::take(&mut s.wx), std::mem::take(&mut s.wy));
            let len = padded_node_count(c.segments);
            let wind = PerNodeWind {
                wx: &wx[..len],
                wy: &wy[..len],
            };
            node_forces_in(c, p, uav_force, s, wind);
            (s.wx, s.wy) = (wx, wy);
        }
    }
}

/// The node arrays' length the loops read: nodes 0..=max(S, M + 1).
fn padded_node_count(n: usize) -> usize {
    let (m_seg, m_node) = padded_counts(n);
    m_seg.max(m_node + 1) + 1
}

#[inline(always)]
fn node_forces_in<W: NodeWind>(
    c: &CableConstants,
    p: &Parameters,
    uav_force: [f64; 2],
    s: &mut ForceScratch,
    wind: W,
) {
    let n = c.segments;
    debug_assert_eq!(n, s.n);
    let (m_seg, m_node) = padded_counts(n);
    // Slices of exactly the lengths the loops use, so the compiler drops the bounds checks.
    let len = padded_node_count(n);
    let nodes = Nodes {
        x: &s.x[..len],
        y: &s.y[..len],
        vx: &s.vx[..len],
        vy: &s.vy[..len],
    };
    segment_loop(
        c,
        &nodes,
        &mut s.ux[..m_seg],
        &mut s.uy[..m_seg],
        &mut s.length[..m_seg],
        &mut s.force[..m_seg],
    );
    let segments = [&s.ux[..=m_node], &s.uy[..=m_node], &s.force[..=m_node]];
    node_loop(
        c,
        p,
        &nodes,
        wind,
        segments,
        &mut s.fx[..=m_node],
        &mut s.fy[..=m_node],
    );
    let (fx, fy) = (&mut s.fx[..=n], &mut s.fy[..=n]);
    fx[0] = 0.0;
    fy[0] = 0.0;
    let l0 = c.segment_length;
    let (stiffness, damping) = c.ground.unwrap_or((0.0, 0.0));
    let ground = c.ground.is_some();
    let (y, vx, vy) = (&s.y[..=n], &s.vx[..=n], &s.vy[..=n]);
    let (ux, uy, force) = (&s.ux[..n], &s.uy[..n], &s.force[..n]);
    // the top node: the top segment, the UAV loads, and the top segment's direction as tangent
    let half = 0.5 * l0;
    let (ex, ey, t) = (ux[n - 1], uy[n - 1], force[n - 1]);
    let mut f = [uav_force[0] - t * ex, uav_force[1] - t * ey];
    f[1] -= c.weight_per_length * half;
    let [wx, wy] = wind.at(n);
    let drag = cable_drag_per_length(p, [ex, ey], [wx - vx[n], -(vy[n] - wy)]);
    f[0] += drag[0] * half;
    f[1] += drag[1] * half;
    if ground && y[n] < 0.0 {
        f[1] += (-stiffness * y[n] - damping * vy[n]) * half;
    }
    fx[n] = f[0];
    fy[n] = f[1];
}

/// The node arrays the loops read (nodes 0..=N and the padding).
struct Nodes<'a> {
    x: &'a [f64],
    y: &'a [f64],
    vx: &'a [f64],
    vy: &'a [f64],
}

/// Segments 0..S (S = `ux.len()`): unit vector, length and axial force. The outputs are separate
/// `&mut` arguments so the compiler knows they alias nothing (no run-time overlap checks).
#[inline(always)]
fn segment_loop(
    c: &CableConstants,
    nodes: &Nodes,
    ux: &mut [f64],
    uy: &mut [f64],
    length: &mut [f64],
    force: &mut [f64],
) {
    let m = ux.len();
    let (x, y, vx, vy) = (
        &nodes.x[..=m],
        &nodes.y[..=m],
        &nodes.vx[..=m],
        &nodes.vy[..=m],
    );
    let (uy, length, force) = (&mut uy[..m], &mut length[..m], &mut force[..m]);
    for j in 0..m {
        let (dx, dy) = (x[j + 1] - x[j], y[j + 1] - y[j]);
        let len = (dx * dx + dy * dy).sqrt();
        let inv = 1.0 / len;
        let positive = len > 0.0;
        let (ex, ey) = if positive {
            (dx * inv, dy * inv)
        } else {
            (0.0, 0.0)
        };
        let len = if positive { len } else { 0.0 };
        let rate = ex * (vx[j + 1] - vx[j]) + ey * (vy[j + 1] - vy[j]);
        ux[j] = ex;
        uy[j] = ey;
        length[j] = len;
        force[j] = axial_force(c, len, rate);
    }
}

/// Interior nodes 1..=M (M = `fx.len() − 1`): the two segments' forces, the weight, the drag in the
/// tangent through the two neighbours (MoorDyn's q_i) and the ground. `segments` holds the unit
/// vector components and axial forces of segments 0..=M.
#[inline(always)]
fn node_loop<W: NodeWind>(
    c: &CableConstants,
    p: &Parameters,
    nodes: &Nodes,
    wind: W,
    segments: [&[f64]; 3],
    fx: &mut [f64],
    fy: &mut [f64],
) {
    let m = fx.len() - 1;
    let (x, y) = (&nodes.x[..m + 2], &nodes.y[..m + 2]);
    let (vx, vy) = (&nodes.vx[..m + 2], &nodes.vy[..m + 2]);
    let wind = wind.first(m + 2);
    let [ux, uy, force] = segments.map(|a| &a[..=m]);
    let fy = &mut fy[..=m];
    let (stiffness, damping) = c.ground.unwrap_or((0.0, 0.0));
    let ground = c.ground.is_some();
    let l0 = c.segment_length;
    let weight = c.weight_per_length * l0;
    for i in 1..m + 1 {
        let mut f = [
            force[i] * ux[i] - force[i - 1] * ux[i - 1],
            force[i] * uy[i] - force[i - 1] * uy[i - 1],
        ];
        let (qx, qy) = (x[i + 1] - x[i - 1], y[i + 1] - y[i - 1]);
        let q = (qx * qx + qy * qy).sqrt();
        let inv = 1.0 / q;
        let tangent = if q > 0.0 {
            [qx * inv, qy * inv]
        } else {
            [0.0, 0.0]
        };
        f[1] -= weight;
        // −(v_y − w_y) rather than w_y − v_y: the same bits as −v_y when w_y = 0, whatever v_y
        let [wx, wy] = wind.at(i);
        let drag = cable_drag_per_length(p, tangent, [wx - vx[i], -(vy[i] - wy)]);
        f[0] += drag[0] * l0;
        f[1] += drag[1] * l0;
        let contact = f[1] + (-stiffness * y[i] - damping * vy[i]) * l0;
        fx[i] = f[0];
        fy[i] = if ground && y[i] < 0.0 { contact } else { f[1] };
    }
}
