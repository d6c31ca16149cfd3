//! The three-dimensional lumped cable (docs/model.md §17.3): the planar lumped model's laws
//! (`lumped/forces`) with every vector in 3-D. N segments of unstretched length L0 = l/N between
//! nodes 0..=N; node 0 is the anchor at the origin, node N the attachment point P on the UAV.
//!
//! * Axial: tension only, EA (l − L0)/L0 plus the damping c l̇/L0 while stretched
//!   (`lumped::forces::axial_force`, the same law).
//! * Gravity on each node's half segments, along −y.
//! * Morison drag in the wind relative to each node, normal and tangential
//!   ([`cable_drag_per_length_3d`]), the tangent through the two neighbours (MoorDyn's q_i), at the
//!   top node the top segment's direction.
//! * The ground y = 0: a normal penalty per unit length on the node's share of cable, frictionless
//!   (like MoorDyn's seabed default): a grounded node slides freely in x and z.
//!
//! The data are held as structure of arrays (one array per coordinate, padded to whole multiples
//! of [`LANES`]) and the two loops of [`Cable3::evaluate`] (segments, then interior nodes) are
//! free of branches, as the planar kernel's (docs/model.md §17.6): the compiler runs them on
//! whole vectors of nodes ([`super::kernel_dispatch`] adds the AVX2 build).

use crate::lumped::forces::CableConstants;
use crate::params::Parameters;

use super::lanes::{
    abs, add, dot, first_lane, lanes, map, mul, neg, select, splat, sqrt, sub, unit, LANES, V,
};

/// Morison drag per unit length on a cable element with unit tangent `tangent` in the relative
/// flow `relative_velocity` = wind − element velocity (N/m): [`crate::loads::cable_drag_per_length`]
/// in 3-D, the normal part ½ ρ_f C_dn d |w_n| w_n and the tangential part ½ ρ_f C_dt d |w_t| w_t.
/// With a zero third component it is that function's value to the bit (adding +0 products).
#[inline]
pub(crate) fn cable_drag_per_length_3d(
    p: &Parameters,
    tangent: [f64; 3],
    relative_velocity: [f64; 3],
) -> [f64; 3] {
    drag_with(&DragConstants::of(p), tangent, relative_velocity)
}

/// ½ ρ_f C_dn d and ½ ρ_f C_dt d (kg/m²), multiplied in the order the planar drag law multiplies
/// them, so that hoisting them out of the node loop changes no bit.
#[derive(Debug, Clone, Copy)]
struct DragConstants {
    normal: f64,
    tangential: f64,
}

impl DragConstants {
    fn of(p: &Parameters) -> Self {
        DragConstants {
            normal: 0.5 * p.air_density * p.cable_normal_drag_coefficient * p.cable_diameter,
            tangential: 0.5
                * p.air_density
                * p.cable_tangential_drag_coefficient
                * p.cable_diameter,
        }
    }
}

/// [`cable_drag_per_length_3d`]'s law on LANES elements: the tangential and normal parts of the
/// relative flow, |w_n| by one square root.
#[inline(always)]
fn drag_lanes(k: &DragConstants, tangent: [V; 3], relative: [V; 3]) -> [V; 3] {
    let wt = dot(relative, tangent);
    let normal = [
        sub(relative[0], mul(wt, tangent[0])),
        sub(relative[1], mul(wt, tangent[1])),
        sub(relative[2], mul(wt, tangent[2])),
    ];
    let wn = sqrt(dot(normal, normal));
    let kn = mul(splat(k.normal), wn);
    let ktwt = mul(mul(splat(k.tangential), abs(wt)), wt);
    [
        add(mul(kn, normal[0]), mul(ktwt, tangent[0])),
        add(mul(kn, normal[1]), mul(ktwt, tangent[1])),
        add(mul(kn, normal[2]), mul(ktwt, tangent[2])),
    ]
}

/// [`drag_lanes`] for one element.
#[inline(always)]
fn drag_with(k: &DragConstants, tangent: [f64; 3], relative_velocity: [f64; 3]) -> [f64; 3] {
    first_lane(drag_lanes(
        k,
        tangent.map(splat),
        relative_velocity.map(splat),
    ))
}

/// LANES segments' unit vectors, stretched lengths and axial forces from their vectors `d`
/// (lower to upper node) and the differences `dv` of their nodes' velocities: `axial_force`'s law
/// (never bilateral in the dynamics), tension only, as selects.
#[inline(always)]
fn segment_lanes(c: &CableConstants, d: [V; 3], dv: [V; 3]) -> ([V; 3], V, V) {
    let (e, len) = unit(d);
    let rate = dot(e, dv);
    let strain = sub(mul(len, splat(c.inverse_length)), splat(1.0));
    let f = add(
        mul(splat(c.axial_stiffness), strain),
        mul(mul(splat(c.axial_damping), rate), splat(c.inverse_length)),
    );
    let f = lanes(|l| if strain[l] > 0.0 { f[l].max(0.0) } else { 0.0 });
    (e, len, f)
}

/// [`segment_lanes`] for one segment.
#[inline(always)]
fn segment_law(c: &CableConstants, d: [f64; 3], dv: [f64; 3]) -> ([f64; 3], f64, f64) {
    let (e, len, f) = segment_lanes(c, d.map(splat), dv.map(splat));
    (first_lane(e), len[0], f[0])
}

/// One coordinate array per component.
type Xyz = [Vec<f64>; 3];

/// The node and segment data of one evaluation (nodes 0..=N, segments 0..N), padded.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Cable3 {
    pub(super) n: usize,
    /// Node positions (m) and velocities (m/s), world axes; node 0 at rest at the origin.
    pub(super) position: Xyz,
    pub(super) velocity: Xyz,
    /// The wind at each node (m/s), world axes.
    pub(super) wind: Xyz,
    /// Unit vector of each segment from its lower to its upper node (zero for zero length).
    pub(super) direction: Xyz,
    /// Stretched length of each segment (m).
    pub(super) length: Vec<f64>,
    /// Axial force of each segment (N, ≥ 0).
    pub(super) force: Vec<f64>,
    /// Net force on nodes 1..N−1, and at N the half segment's weight, drag and ground contact
    /// without the top segment's tension (N).
    pub(super) node_force: Xyz,
}

/// The segments the loop computes (S) and the interior nodes (1..=M): whole multiples of LANES.
fn padded(n: usize) -> (usize, usize) {
    (n.next_multiple_of(LANES), (n - 1).next_multiple_of(LANES))
}

impl Cable3 {
    /// Scratch for `segments` segments, every node at the origin and at rest.
    pub fn new(segments: usize) -> Self {
        let (s, m) = padded(segments);
        let nodes = (s + 1).max(m + 2).max(segments + 1);
        let xyz = |len: usize| [vec![0.0; len], vec![0.0; len], vec![0.0; len]];
        Cable3 {
            n: segments,
            position: xyz(nodes),
            velocity: xyz(nodes),
            wind: xyz(nodes),
            direction: xyz(s.max(m + 1)),
            length: vec![0.0; s.max(m + 1)],
            force: vec![0.0; s.max(m + 1)],
            node_force: xyz(nodes),
        }
    }

    /// Sets node `i`'s (1..=N) position and velocity.
    #[inline]
    pub fn set_node(&mut self, i: usize, r: [f64; 3], v: [f64; 3]) {
        for k in 0..3 {
            self.position[k][i] = r[k];
            self.velocity[k][i] = v[k];
        }
    }

    /// Loads nodes 1..N−1 from `positions` and `velocities`, triples in node order (the state's
    /// layout, [`super::layout`]).
    #[inline]
    pub fn load_free_nodes(&mut self, positions: &[f64], velocities: &[f64]) {
        super::kernel_dispatch::load_free_nodes(self, positions, velocities);
    }

    /// [`Cable3::load_free_nodes`]'s body, compiled portable and for AVX2 by the dispatch.
    #[inline(always)]
    pub(super) fn load_free_nodes_impl(&mut self, positions: &[f64], velocities: &[f64]) {
        let free = self.n - 1;
        for (coordinates, values) in [
            (&mut self.position, &positions[..3 * free]),
            (&mut self.velocity, &velocities[..3 * free]),
        ] {
            let [x, y, z] = coordinates;
            let (x, y, z) = (&mut x[1..self.n], &mut y[1..self.n], &mut z[1..self.n]);
            for (((x, y), z), r) in x
                .iter_mut()
                .zip(y.iter_mut())
                .zip(z.iter_mut())
                .zip(values.chunks_exact(3))
            {
                (*x, *y, *z) = (r[0], r[1], r[2]);
            }
        }
    }

    /// Writes the accelerations of nodes 1..N−1 (`node_force` / `mass`) into `out`, triples in
    /// node order.
    #[inline]
    pub fn free_accelerations(&self, inverse_mass: f64, out: &mut [f64]) {
        super::kernel_dispatch::free_accelerations(self, inverse_mass, out);
    }

    /// [`Cable3::free_accelerations`]'s body, compiled portable and for AVX2 by the dispatch.
    #[inline(always)]
    pub(super) fn free_accelerations_impl(&self, inverse_mass: f64, out: &mut [f64]) {
        let free = self.n - 1;
        let [fx, fy, fz] = &self.node_force;
        let (fx, fy, fz) = (&fx[1..self.n], &fy[1..self.n], &fz[1..self.n]);
        for (((a, x), y), z) in out[..3 * free].chunks_exact_mut(3).zip(fx).zip(fy).zip(fz) {
            a[0] = x * inverse_mass;
            a[1] = y * inverse_mass;
            a[2] = z * inverse_mass;
        }
    }

    /// Node heights y_0..y_N (m).
    pub fn heights(&self) -> &[f64] {
        &self.position[1][..=self.n]
    }

    /// The same wind `w` (world, m/s) at every node.
    pub fn set_uniform_wind(&mut self, w: [f64; 3]) {
        for (k, c) in self.wind.iter_mut().enumerate() {
            c.iter_mut().for_each(|v| *v = w[k]);
        }
    }

    /// The wind at node `i` (world, m/s).
    pub fn set_wind(&mut self, i: usize, w: [f64; 3]) {
        for (k, c) in self.wind.iter_mut().enumerate() {
            c[i] = w[k];
        }
    }

    /// The wind at node `i`.
    pub fn wind(&self, i: usize) -> [f64; 3] {
        std::array::from_fn(|k| self.wind[k][i])
    }

    /// Segment `j`'s unit vector.
    pub fn direction(&self, j: usize) -> [f64; 3] {
        std::array::from_fn(|k| self.direction[k][j])
    }

    /// The segments' stretched lengths (m).
    pub fn lengths(&self) -> &[f64] {
        &self.length[..self.n]
    }

    /// The segments' axial forces (N).
    pub fn forces(&self) -> &[f64] {
        &self.force[..self.n]
    }

    /// Node `i`'s net force ([`Cable3::evaluate`]), N.
    #[inline]
    pub fn node_force(&self, i: usize) -> [f64; 3] {
        std::array::from_fn(|k| self.node_force[k][i])
    }

    /// Every segment's direction, length and axial force, then every node's net force (the top
    /// node's without its segment's tension, [`Cable3::node_force`]). Positions, velocities and
    /// the wind must be set.
    pub fn evaluate(&mut self, c: &CableConstants, p: &Parameters) {
        super::kernel_dispatch::evaluate(self, c, p);
    }

    /// [`Cable3::evaluate`]'s body, compiled portable and for AVX2 by the dispatch.
    #[inline(always)]
    pub(super) fn evaluate_impl(&mut self, c: &CableConstants, p: &Parameters) {
        let n = self.n;
        debug_assert_eq!(n, c.segments);
        let (m_seg, m_node) = padded(n);
        let drag = DragConstants::of(p);
        self.segments(c, m_seg);
        self.interior(c, &drag, m_node);
        self.top_node(c, &drag);
    }

    /// The top segment (N − 1) and the top node's net force alone, as [`Cable3::evaluate`]
    /// computes them: what the body feels, after node N − 1 or node N moved and nothing else
    /// (the body's columns of the Jacobian, docs/model.md §7.16).
    pub fn evaluate_top(&mut self, c: &CableConstants, p: &Parameters) {
        let j = self.n - 1;
        let d = std::array::from_fn(|k| self.position[k][j + 1] - self.position[k][j]);
        let dv = std::array::from_fn(|k| self.velocity[k][j + 1] - self.velocity[k][j]);
        let (e, len, force) = segment_law(c, d, dv);
        for (k, ek) in e.iter().enumerate() {
            self.direction[k][j] = *ek;
        }
        self.length[j] = len;
        self.force[j] = force;
        self.top_node(c, &DragConstants::of(p));
    }

    /// The top node: half a segment, the top segment's direction as tangent, no tension.
    #[inline(always)]
    fn top_node(&mut self, c: &CableConstants, drag: &DragConstants) {
        let n = self.n;
        let l0 = c.segment_length;
        let (stiffness, damping) = c.ground.unwrap_or((0.0, 0.0));
        let half = 0.5 * l0;
        let below = self.direction(n - 1);
        let mut f = [0.0; 3];
        f[1] -= c.weight_per_length * half;
        let (v, w) = (
            std::array::from_fn::<f64, 3, _>(|k| self.velocity[k][n]),
            self.wind(n),
        );
        let d = drag_with(drag, below, [w[0] - v[0], -(v[1] - w[1]), -(v[2] - w[2])]);
        for k in 0..3 {
            f[k] += d[k] * half;
        }
        let y = self.position[1][n];
        if c.ground.is_some() && y < 0.0 {
            f[1] += (-stiffness * y - damping * v[1]) * half;
        }
        for (k, fk) in f.iter().enumerate() {
            self.node_force[k][n] = *fk;
        }
    }

    /// Segments 0..S: unit vector, length and axial force (the padding past the top is computed
    /// and never read).
    #[inline(always)]
    fn segments(&mut self, c: &CableConstants, m: usize) {
        debug_assert!(!c.bilateral, "the 3-D cable's dynamics never push");
        let [x, y, z] = &self.position;
        let (x, y, z) = (&x[..=m], &y[..=m], &z[..=m]);
        let [vx, vy, vz] = &self.velocity;
        let (vx, vy, vz) = (&vx[..=m], &vy[..=m], &vz[..=m]);
        let [ex, ey, ez] = &mut self.direction;
        let (ex, ey, ez) = (&mut ex[..m], &mut ey[..m], &mut ez[..m]);
        let (length, force) = (&mut self.length[..m], &mut self.force[..m]);
        // whole chunks of LANES segments, each operation one vector instruction (`lanes`)
        for j0 in (0..m).step_by(LANES) {
            let at = |a: &[f64], o: usize| -> V {
                let w: &[f64; LANES] = a[j0 + o..j0 + o + LANES].try_into().unwrap();
                *w
            };
            let d = [
                sub(at(x, 1), at(x, 0)),
                sub(at(y, 1), at(y, 0)),
                sub(at(z, 1), at(z, 0)),
            ];
            let dv = [
                sub(at(vx, 1), at(vx, 0)),
                sub(at(vy, 1), at(vy, 0)),
                sub(at(vz, 1), at(vz, 0)),
            ];
            let (e, len, f) = segment_lanes(c, d, dv);
            let range = j0..j0 + LANES;
            ex[range.clone()].copy_from_slice(&e[0]);
            ey[range.clone()].copy_from_slice(&e[1]);
            ez[range.clone()].copy_from_slice(&e[2]);
            length[range.clone()].copy_from_slice(&len);
            force[range].copy_from_slice(&f);
        }
    }

    /// Interior nodes 1..=M: the two segments' forces, the weight, the drag in the tangent
    /// through the two neighbours and the ground (a select: the loop has no branch).
    #[inline(always)]
    fn interior(&mut self, c: &CableConstants, drag: &DragConstants, m: usize) {
        let [x, y, z] = &self.position;
        let (x, y, z) = (&x[..m + 2], &y[..m + 2], &z[..m + 2]);
        let [vx, vy, vz] = &self.velocity;
        let (vx, vy, vz) = (&vx[..m + 2], &vy[..m + 2], &vz[..m + 2]);
        let [wx, wy, wz] = &self.wind;
        let (wx, wy, wz) = (&wx[..m + 2], &wy[..m + 2], &wz[..m + 2]);
        let [ex, ey, ez] = &self.direction;
        let (ex, ey, ez) = (&ex[..=m], &ey[..=m], &ez[..=m]);
        let force = &self.force[..=m];
        let [fx, fy, fz] = &mut self.node_force;
        let (fx, fy, fz) = (&mut fx[..=m], &mut fy[..=m], &mut fz[..=m]);
        let (stiffness, damping) = c.ground.unwrap_or((0.0, 0.0));
        let ground = c.ground.is_some();
        let l0 = c.segment_length;
        let weight = c.weight_per_length * l0;
        // chunks of LANES nodes from node 1, as the segments, in two passes: the tangents
        // (parked in the force arrays), then the forces; each pass's chain of square root and
        // division is short enough for the processor to overlap the chunks
        for i0 in (1..m + 1).step_by(LANES) {
            let at = |a: &[f64], o: usize| -> V {
                let w: &[f64; LANES] = a[i0 + o - 1..i0 + o - 1 + LANES].try_into().unwrap();
                *w
            };
            let chord = [
                sub(at(x, 2), at(x, 0)),
                sub(at(y, 2), at(y, 0)),
                sub(at(z, 2), at(z, 0)),
            ];
            let (tangent, _) = unit(chord);
            let range = i0..i0 + LANES;
            fx[range.clone()].copy_from_slice(&tangent[0]);
            fy[range.clone()].copy_from_slice(&tangent[1]);
            fz[range].copy_from_slice(&tangent[2]);
        }
        for i0 in (1..m + 1).step_by(LANES) {
            let at = |a: &[f64], o: usize| -> V {
                let w: &[f64; LANES] = a[i0 + o - 1..i0 + o - 1 + LANES].try_into().unwrap();
                *w
            };
            let range = i0..i0 + LANES;
            let parked = |a: &[f64]| -> V { a[range.clone()].try_into().unwrap() };
            let tangent = [parked(fx), parked(fy), parked(fz)];
            let (t, tb) = (at(force, 1), at(force, 0));
            let tension = |e: &[f64]| sub(mul(t, at(e, 1)), mul(tb, at(e, 0)));
            let mut f = [tension(ex), tension(ey), tension(ez)];
            f[1] = sub(f[1], splat(weight));
            let (vxi, vyi, vzi, yi) = (at(vx, 1), at(vy, 1), at(vz, 1), at(y, 1));
            // −(v − w) as the planar kernel writes it, so a zero wind gives the same bits as −v
            let relative = [
                sub(at(wx, 1), vxi),
                neg(sub(vyi, at(wy, 1))),
                neg(sub(vzi, at(wz, 1))),
            ];
            let d = drag_lanes(drag, tangent, relative);
            for k in 0..3 {
                f[k] = add(f[k], mul(d[k], splat(l0)));
            }
            let contact = add(
                f[1],
                mul(
                    sub(mul(splat(-stiffness), yi), mul(splat(damping), vyi)),
                    splat(l0),
                ),
            );
            let grounded = map(yi, |v| ground && v < 0.0);
            let range = i0..i0 + LANES;
            fx[range.clone()].copy_from_slice(&f[0]);
            fy[range.clone()].copy_from_slice(&select(grounded, contact, f[1]));
            fz[range].copy_from_slice(&f[2]);
        }
    }

    /// The top segment's force on the attachment point P (N): −T e of segment N − 1.
    pub fn top_tension(&self) -> [f64; 3] {
        let j = self.n - 1;
        let (t, e) = (self.force[j], self.direction(j));
        [-t * e[0], -t * e[1], -t * e[2]]
    }
}
