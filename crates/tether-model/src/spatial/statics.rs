//! The static state of the spatial system (docs/model.md §17.4): the planar lumped static state
//! (`lumped::chain_statics`, through [`LumpedSystem`], with its refusals) in the vertical plane of
//! the mean wind, turned by ψ_w about the vertical. The UAV at the trim attitude (roll 0, pitch
//! −φ, yaw ψ_w), body rates 0. The attachment point P sits where the planar model's top node
//! does, so the cable is in equilibrium; the centre of mass is at P − R(q) d. With an offset d ≠ 0
//! the tension then makes a moment from t = 0 (the flight controller holds it).

use super::body::Body;
use super::cable::Cable3;
use super::frames::trim_attitude;
use super::layout::StateLayout;
use super::{Inner, SpatialSystem};
use crate::lumped::forces::CableConstants;
use crate::lumped::LumpedSystem;
use crate::numerics::math;
use crate::params::{
    Fix, OperatingPoint, ParamError, Parameters, Setting, TetherKind, UavDragProjection,
    UavDynamics,
};
use crate::system::{ModelError, StaticSummary, TetherSystem};
use crate::wind::WindField;

/// A planar (x, y) point turned by ψ about the vertical y axis: (x cos ψ, y, x sin ψ).
pub(crate) fn turn(r: [f64; 2], psi: f64) -> [f64; 3] {
    let (s, c) = math::sin_cos(psi);
    [r[0] * c, r[1], r[0] * s]
}

/// What the rigid body cannot be combined with, refused naming the fix.
pub(crate) fn check_combination(p: &Parameters) -> Result<(), ModelError> {
    if p.tether_model != TetherKind::Lumped {
        return Err(ModelError::Parameter(
            ParamError::new(
                "uav_dynamics",
                p.uav_dynamics as i64 as f64,
                "1 (point_mass) with tether_model = galerkin: the Galerkin model is the paper's \
                 planar cable; the rigid body flies on the 3-D lumped tether"
                    .into(),
            )
            .with_fixes(vec![
                Fix::set(Setting::equal(
                    "tether_model",
                    TetherKind::Lumped as i64 as f64,
                )),
                Fix::set(Setting::equal(
                    "uav_dynamics",
                    UavDynamics::PointMass as i64 as f64,
                )),
            ]),
        ));
    }
    if p.uav_drag_projection == UavDragProjection::Paper {
        return Err(ModelError::Parameter(
            ParamError::new(
                "uav_drag_projection",
                UavDragProjection::Paper as i64 as f64,
                "1 (consistent) with uav_dynamics = rigid_body: the rigid body's drag is the air \
                 velocity in its body axes, which eq (15)'s sign as printed contradicts"
                    .into(),
            )
            .with_fixes(vec![Fix::set(Setting::equal(
                "uav_drag_projection",
                UavDragProjection::Consistent as i64 as f64,
            ))]),
        ));
    }
    Ok(())
}

/// Builds the system in its static state (see the module docs).
pub(super) fn build(params: &Parameters, op: &OperatingPoint) -> Result<SpatialSystem, ModelError> {
    params.validate()?;
    check_combination(params)?;
    let body = Body::new(params)?;
    let planar_params = Parameters {
        uav_dynamics: UavDynamics::PointMass,
        // the static state has the motors at their commands: no lag to refuse there
        motor_time_constant: 0.0,
        motor_max_acceleration: 0.0,
        // ... nor a gust (the statics are the mean field's), so its direction is moot
        gust_direction: 0.0,
        ..params.clone()
    };
    let planar_op = OperatingPoint {
        wind_direction: 0.0,
        ..*op
    };
    let planar = LumpedSystem::new(&planar_params, &planar_op)?;
    let psi = op.wind_direction;
    let n = planar.segments();
    let layout = StateLayout {
        segments: n,
        motors: params.motor_time_constant > 0.0,
    };
    let positions: Vec<[f64; 3]> = planar
        .static_positions()
        .iter()
        .map(|&r| turn(r, psi))
        .collect();
    // The static basis: central-difference tangents inside, the anchor segment at the bottom, the
    // net static load on the UAV (the planar top angle) at the top; e2 the in-plane normal.
    let planar_positions = planar.static_positions();
    let normalized = |v: [f64; 2]| {
        let l = math::hypot(v[0], v[1]);
        if l > 0.0 {
            [v[0] / l, v[1] / l]
        } else {
            [1.0, 0.0]
        }
    };
    let basis = (0..=n)
        .map(|i| {
            let e1 = if i == n {
                let a = planar.statics().top_angle;
                [math::cos(a), math::sin(a)]
            } else {
                let (lo, hi) = (i.saturating_sub(1), i + 1);
                let (a, b) = (planar_positions[lo], planar_positions[hi]);
                normalized([b[0] - a[0], b[1] - a[1]])
            };
            [turn(e1, psi), turn([-e1[1], e1[0]], psi)]
        })
        .collect();
    let q = trim_attitude(params.pitch_angle, psi);
    let d = body.attachment_world(&q);
    let mut initial = vec![0.0; layout.len()];
    for i in 1..n {
        initial[layout.node_position(i)..layout.node_position(i) + 3]
            .copy_from_slice(&positions[i]);
    }
    let top = positions[n];
    let r = [top[0] - d[0], top[1] - d[1], top[2] - d[2]];
    initial[layout.uav_position()..layout.uav_position() + 3].copy_from_slice(&r);
    let a = layout.attitude();
    initial[a..a + 4].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    if layout.motors {
        // at rest the motors turn at their commands (angles from 0)
        for (i, &omega) in op.rotor_speeds.iter().enumerate() {
            initial[layout.rotor_speed(i)] = omega;
        }
    }
    let planar_statics = *planar.statics();
    let (s, c) = math::sin_cos(psi);
    let statics = StaticSummary {
        uav_x: planar_statics.uav_x * c,
        uav_z: planar_statics.uav_x * s,
        ..planar_statics
    };
    Ok(SpatialSystem {
        params: params.clone(),
        statics,
        layout,
        inner: Box::new(Inner {
            constants: CableConstants::new(params),
            body,
            cable: Cable3::new(n),
            wind: WindField::with_lateral(params, op.wind_speed),
            initial,
            static_positions: positions,
            static_basis: basis,
            gradients: Vec::new(),
            perturbed: Vec::new(),
        }),
    })
}

impl SpatialSystem {
    /// The static node positions 0..=N (world, m).
    pub fn static_positions(&self) -> &[[f64; 3]] {
        &self.inner.static_positions
    }
}
