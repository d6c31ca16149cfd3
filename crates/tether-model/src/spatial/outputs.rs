//! The spatial system's outputs (docs/model.md §17.5): the planar outputs with their meaning in
//! the x–y plane (the force-method top tension, the anchor force, the displacement in the static
//! basis, the cable on the ground) and the vehicle's (attitude, rates, acceleration, tension and
//! wind vectors, per-rotor loads).

use super::cable::cable_drag_per_length_3d;
use super::frames::attitude;
use super::layout::{quaternion, triple};
use super::{Evaluation, SpatialSystem};
use crate::lumped::outputs::ground_length;
use crate::numerics::math;
use crate::system::Outputs;
use crate::uav::rigid_body::roll_pitch_yaw;

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

impl SpatialSystem {
    /// Node positions 0..=N of state `x` (node N: the attachment point P = r + R(q) d).
    pub(super) fn node_positions(&self, x: &[f64]) -> Vec<[f64; 3]> {
        let lay = self.layout;
        let n = lay.segments;
        let mut nodes = vec![[0.0; 3]; n + 1];
        for (i, node) in nodes.iter_mut().enumerate().take(n).skip(1) {
            *node = triple(x, lay.node_position(i));
        }
        nodes[n] = self.top_node(x);
        nodes
    }

    /// The attachment point P = r + R(q) d of state `x` (node N).
    pub(super) fn top_node(&self, x: &[f64]) -> [f64; 3] {
        let lay = self.layout;
        let r = triple(x, lay.uav_position());
        let d = self
            .inner
            .body
            .attachment_world(&attitude(&x[lay.attitude()..lay.attitude() + 4]));
        [r[0] + d[0], r[1] + d[1], r[2] + d[2]]
    }

    /// Fractional node index of reference arc length `s` (clamped to [0, l]).
    fn locate(&self, s: f64) -> (usize, f64) {
        let n = self.layout.segments;
        let u = (s / self.inner.constants.segment_length).clamp(0.0, n as f64);
        let j = (u.floor() as usize).min(n - 1);
        (j, u - j as f64)
    }

    /// The cable point at reference arc length `s`, on the straight segment between its nodes.
    pub(super) fn cable_position_3d(&self, x: &[f64], s: f64) -> [f64; 3] {
        let (j, f) = self.locate(s);
        let nodes = self.node_positions(x);
        let (a, b) = (nodes[j], nodes[j + 1]);
        std::array::from_fn(|k| a[k] + f * (b[k] - a[k]))
    }

    /// (u1, u2): the displacement of the cable point at `s` from its static position along the
    /// static tangent e1 and the in-plane normal e2 (the vertical plane of the static wind).
    pub(super) fn displacement_at(&self, x: &[f64], s: f64) -> [f64; 2] {
        let (j, f) = self.locate(s);
        let r = self.cable_position_3d(x, s);
        let sp = &self.inner.static_positions;
        let r0: [f64; 3] = std::array::from_fn(|k| sp[j][k] + f * (sp[j + 1][k] - sp[j][k]));
        let basis = &self.inner.static_basis;
        let e = |m: usize| -> [f64; 3] {
            let v: [f64; 3] =
                std::array::from_fn(|k| basis[j][m][k] + f * (basis[j + 1][m][k] - basis[j][m][k]));
            let l = norm(v);
            v.map(|c| c / l)
        };
        let d: [f64; 3] = std::array::from_fn(|k| r[k] - r0[k]);
        [dot(d, e(0)), dot(d, e(1))]
    }

    /// The outputs after [`SpatialSystem::evaluate`] of state `x`.
    pub(super) fn outputs_of(&self, x: &[f64], e: &Evaluation) -> Outputs {
        let lay = self.layout;
        let n = lay.segments;
        let p = &self.params;
        let inner = &*self.inner;
        let cable = &inner.cable;
        let r = triple(x, lay.uav_position());
        let v = triple(x, lay.uav_velocity());
        // Force method (docs/model.md §8.1): the cable's force on the UAV of mass m is
        // m a − F_uav (the translation carries m + ρL0/2, the half segment included).
        let m = p.uav_mass;
        let top: [f64; 3] = std::array::from_fn(|k| m * e.acceleration[k] - e.loads.force[k]);
        // The anchor force: the anchor segment's force plus the anchor node's half segment
        // (its weight only while node 1 is off a ground that would carry it).
        let half = 0.5 * inner.constants.segment_length;
        let (t0, e0) = (cable.forces()[0], cable.direction(0));
        let mut bottom = e0.map(|c| t0 * c);
        if !(p.ground_contact && cable.heights()[1] <= 0.0) {
            bottom[1] -= inner.constants.weight_per_length * half;
        }
        let drag = cable_drag_per_length_3d(p, e0, cable.wind(0));
        for k in 0..3 {
            bottom[k] += drag[k] * half;
        }
        let st = inner.static_positions[n];
        let d0 = inner
            .body
            .attachment_world(&attitude(&inner.initial[lay.attitude()..]));
        let static_cm = [st[0] - d0[0], st[1] - d0[1], st[2] - d0[2]];
        let displacement: [f64; 3] = std::array::from_fn(|k| r[k] - static_cm[k]);
        let [e1, e2] = inner.static_basis[n];
        let heights = cable.heights();
        let l0 = inner.constants.segment_length;
        let q = quaternion(x, lay.attitude());
        let (roll, pitch, yaw) = roll_pitch_yaw(&q);
        let mut out = Outputs {
            top_tension: norm(top),
            bottom_tension: norm(bottom),
            uav_tangential_displacement: dot(displacement, e1),
            uav_normal_displacement: dot(displacement, e2),
            uav_x: r[0],
            uav_y: r[1],
            uav_vx: v[0],
            uav_vy: v[1],
            lift: e.loads.lift,
            uav_drag: e.loads.drag[0],
            total_wind_speed: e.uav_wind_components[0],
            cable_on_ground_length: if p.ground_contact {
                ground_length(heights, l0)
            } else {
                0.0
            },
            cable_lowest_height: heights.iter().fold(f64::INFINITY, |m, &y| m.min(y)),
            cable_slack: cable.lengths().iter().any(|&len| len <= l0),
            min_axial_force: cable.forces().iter().fold(f64::INFINITY, |m, &f| m.min(f)),
            uav_vertical_wind: e.uav_wind_components[1],
            uav_z: r[2],
            uav_vz: v[2],
            uav_qw: q.w,
            uav_qx: q.i,
            uav_qy: q.j,
            uav_qz: q.k,
            uav_roll: roll,
            uav_pitch: pitch,
            uav_yaw: yaw,
            uav_roll_rate: e.body_rates.x,
            uav_pitch_rate: e.body_rates.y,
            uav_yaw_rate: e.body_rates.z,
            uav_ax: e.acceleration[0],
            uav_ay: e.acceleration[1],
            uav_az: e.acceleration[2],
            top_tension_x: top[0],
            top_tension_y: top[1],
            top_tension_z: top[2],
            wind_x: e.uav_wind[0],
            wind_y: e.uav_wind[1],
            wind_z: e.uav_wind[2],
            ..Outputs::default()
        };
        let mut power = 0.0;
        for (i, loads) in e.loads.rotors.iter().enumerate() {
            out.rotor_thrust[i] = loads.thrust;
            out.rotor_torque[i] = loads.torque;
            out.rotor_inflow_ratio[i] = loads.inflow_ratio;
            out.rotor_h_force[i] = math::hypot(loads.h_force[0], loads.h_force[1]);
            out.rotor_speed_actual[i] = e.rotor_speeds[i];
            power += loads.torque * e.rotor_speeds[i];
        }
        out.aerodynamic_power = power;
        out
    }
}
