//! The one interface through which a UAV model asks its rotors for their loads
//! (docs/model.md §16.6; frames and names: docs/vehicle-interface.md): built once from the
//! parameters, then asked per rotor with its speed and the air it sees.
//!
//! - `rotor_model` = 1 (momentum_eq16, the default): the paper's eq (16) per rotor,
//!   T = 2ρA v_h |W − v_h n_L| with the wind W and the thrust axis n_L in world axes and
//!   v_h = √(k1 Ω²/(2ρA)) frozen at its hover value (docs/model.md §2.1, §14.4); torque k_Q Ω²,
//!   no H-force, inflow ratio v_h/(ΩR) with R = √(A/π).
//! - `rotor_model` = 2 (blade_element): [`super::bemt::rotor_loads`] in the air velocity through
//!   the disc, air_body (body FRD axes, relative to the disc): its z component (down through the
//!   disc) is the climb speed V_c, its x–y part the edgewise speed V_e and the direction of the
//!   H-force.

use super::bemt::{rotor_loads_with, rotor_thrust_with, BladeConstants, DiscFlow};
use super::inflow::WorkingState;
use super::RotorGeometry;
use crate::numerics::math;
use crate::params::{ParamError, Parameters, RotorModel};

/// The yaw-torque coefficient k_Q (N·m·s²) of eq (16)'s rotors, Q = k_Q Ω².
/// The air a rotor sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorFlow {
    /// The wind at the rotor, world axes (m/s): what eq (16) sees (model 1).
    pub wind_world: [f64; 3],
    /// The thrust axis n_L (−z_body) in world axes, a unit vector (model 1).
    pub thrust_axis_world: [f64; 3],
    /// The air velocity relative to the disc in body FRD axes, wind − UAV velocity − ω × r_i
    /// (m/s) (model 2).
    pub air_body: [f64; 3],
}

/// One rotor's loads.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotorLoads {
    /// Thrust T (N) along −z_body.
    pub thrust: f64,
    /// Aerodynamic torque Q (N·m) against the rotation, what the motor supplies; the reaction on
    /// the airframe is s_i Q about +z_body (s_i the spin sign of docs/vehicle-interface.md). ≥ 0
    /// except deep in the windmill state of model 2, where the air drives the rotor.
    pub torque: f64,
    /// H-force (N) in the disc plane, body x and y: along the in-plane air velocity (a drag
    /// opposing the rotor's motion through the air, as RotorS's rotor drag). 0 for model 1.
    pub h_force: [f64; 2],
    /// Model 1: v_h/(ΩR); model 2: the total inflow ratio λ = λ_c + λ_i down through the disc.
    pub inflow_ratio: f64,
    /// The momentum working state (always normal for model 1).
    pub state: WorkingState,
    /// The blade stalls at ¾ radius on the retreating side (model 2; docs/model.md §16.7).
    pub stalled: bool,
}

/// The four rotors of the UAV, built once from the parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorSet {
    model: RotorModel,
    geometry: RotorGeometry,
    /// The geometry's combinations, computed once (model 2).
    blade: BladeConstants,
    air_density: f64,
    lift_coefficient: f64,
    propeller_area: f64,
    yaw_torque_coefficient: f64,
}

impl RotorSet {
    /// The rotors of `p`, refusing a non-physical blade-element rotor (the parameter, its value and
    /// the allowed range) when `rotor_model` = blade_element.
    pub fn new(p: &Parameters) -> Result<Self, ParamError> {
        let set = RotorSet::new_unchecked(p);
        if set.model == RotorModel::BladeElement {
            set.geometry.validate()?;
        }
        Ok(set)
    }

    /// [`RotorSet::new`] without the check, for parameters [`Parameters::validate`] accepted
    /// (cheap: the loads of the point mass build it at every evaluation).
    pub fn new_unchecked(p: &Parameters) -> Self {
        let geometry = RotorGeometry::from_params(p);
        RotorSet {
            model: p.rotor_model,
            geometry,
            blade: BladeConstants::new(&geometry),
            air_density: p.air_density,
            lift_coefficient: p.lift_coefficient,
            propeller_area: p.propeller_area,
            yaw_torque_coefficient: p.yaw_torque_coefficient,
        }
    }

    /// The rotor model.
    pub fn model(&self) -> RotorModel {
        self.model
    }

    /// The loads of rotor `i` (0…3, docs/vehicle-interface.md's numbering less one) turning at
    /// `omega` (rad/s) in the air `flow`. Every rotor has the same geometry, so `i` only names it.
    pub fn loads(&self, i: usize, omega: f64, flow: &RotorFlow) -> RotorLoads {
        debug_assert!(i < 4, "rotor index {i}");
        match self.model {
            RotorModel::MomentumEq16 => self.eq16_loads(omega, flow),
            RotorModel::BladeElement => self.blade_element_loads(omega, flow),
        }
    }

    /// The loads of a rotor of the planar point-mass UAV (docs/vehicle-interface.md: the planar
    /// models fill the rotor outputs too), moving at `velocity` in `wind` (both in the plane), in
    /// the trim attitude: [`RotorSet::loads`] there (the point mass's blade-element lift with
    /// rotor_model = 2, §16.6; eq (16) to rounding, whose planar bits `outputs` takes from
    /// `loads::rotor_lift_in`, a layer above).
    pub fn planar_loads(
        &self,
        p: &Parameters,
        omega: f64,
        wind: [f64; 2],
        velocity: [f64; 2],
    ) -> RotorLoads {
        let (s, c) = math::sin_cos(p.pitch_angle);
        let air = [wind[0] - velocity[0], wind[1] - velocity[1]];
        let flow = RotorFlow {
            wind_world: [wind[0], wind[1], 0.0],
            thrust_axis_world: [s, c, 0.0],
            // the trim body axes: x_b = (c, −s), z_b = (−s, −c) in the plane
            air_body: [air[0] * c - air[1] * s, 0.0, -air[0] * s - air[1] * c],
        };
        self.loads(0, omega, &flow)
    }

    /// Eq (16) per rotor: 2ρA v_h √(|W|² + v_h² − 2 v_h W·n_L), the radicand clamped at 0, the
    /// same arithmetic as `loads::rotor_lift_in` in the plane (docs/model.md §14.4).
    fn eq16_loads(&self, omega: f64, flow: &RotorFlow) -> RotorLoads {
        let (rho, area) = (self.air_density, self.propeller_area);
        let vh = (self.lift_coefficient * omega * omega / (2.0 * rho * area)).sqrt();
        let [wx, wy, wz] = flow.wind_world;
        let [nx, ny, nz] = flow.thrust_axis_world;
        let radicand =
            wx * wx + wy * wy + wz * wz + vh * vh - 2.0 * vh * (wx * nx + wy * ny + wz * nz);
        // v_h / (Ω R) = sqrt(k1 / (2 ρ A)) / R for every Ω (so also its limit at Ω = 0), written
        // without Ω so that it does not depend on the speed through rounding either
        let hover_inflow_ratio = (self.lift_coefficient / (2.0 * rho * area)).sqrt()
            / (area / std::f64::consts::PI).sqrt();
        RotorLoads {
            thrust: 2.0 * rho * area * vh * radicand.max(0.0).sqrt(),
            torque: self.yaw_torque_coefficient * omega * omega,
            h_force: [0.0, 0.0],
            inflow_ratio: hover_inflow_ratio,
            state: WorkingState::Normal,
            stalled: false,
        }
    }

    /// The thrust alone of rotor `i` (N): [`RotorSet::loads`]'s, the same bits, without what the
    /// point mass's lift does not use (the torque, the H-force, the stall angle).
    pub fn thrust(&self, i: usize, omega: f64, flow: &RotorFlow) -> f64 {
        debug_assert!(i < 4, "rotor index {i}");
        match self.model {
            RotorModel::MomentumEq16 => self.eq16_loads(omega, flow).thrust,
            RotorModel::BladeElement => {
                rotor_thrust_with(&self.blade, self.air_density, omega, disc_flow(flow))
            }
        }
    }

    /// Blade-element momentum theory in the air through the disc (docs/model.md §16.1–16.3).
    fn blade_element_loads(&self, omega: f64, flow: &RotorFlow) -> RotorLoads {
        let [ax, ay, _] = flow.air_body;
        let disc_flow = disc_flow(flow);
        let edgewise = disc_flow.edgewise_speed;
        let disc = rotor_loads_with(&self.blade, self.air_density, omega, disc_flow);
        let h_force = if edgewise > 0.0 {
            [disc.h_force * ax / edgewise, disc.h_force * ay / edgewise]
        } else {
            [0.0, 0.0]
        };
        RotorLoads {
            thrust: disc.thrust,
            torque: disc.torque,
            h_force,
            inflow_ratio: disc.inflow_ratio,
            state: disc.state,
            stalled: disc.stalled,
        }
    }
}

/// The disc flow of `flow`: air moving down through the disc (+z_body) relative to it is the
/// rotor climbing through the air, V_c = a_z (an updraft W through a level rotor gives a_z = −W,
/// a descent); the edgewise speed is the in-plane air speed, |a_x| exactly when a_y = 0 (the
/// point mass's), as `hypot` gives it, without its cost.
#[inline]
fn disc_flow(flow: &RotorFlow) -> DiscFlow {
    let [ax, ay, az] = flow.air_body;
    DiscFlow {
        climb_speed: az,
        edgewise_speed: if ay == 0.0 {
            ax.abs()
        } else {
            math::hypot(ax, ay)
        },
    }
}

/// A rotor condition a run reports once through the logger (docs/model.md §16.7).
#[derive(Debug, Clone, PartialEq)]
pub struct RotorEvent {
    /// The logger category: `rotor_stall` or `rotor_windmill`.
    pub category: &'static str,
    /// The simulation time at which it was first seen (s).
    pub time: f64,
    /// The rotor, 1…4 (docs/vehicle-interface.md's numbering).
    pub rotor: usize,
    /// The message for the log.
    pub message: String,
}

/// Remembers which rotor conditions a run has reported, so that each (rotor, condition) is
/// reported once. The model keeps one per run (it is part of neither the state nor the physics).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RotorEvents {
    reported: [[bool; 2]; 4],
}

impl RotorEvents {
    /// The conditions reported, as 8 bits: bit 2i stall, bit 2i + 1 windmill of rotor i (0…3)
    /// (what an FMU state stores).
    pub fn bits(&self) -> u8 {
        let mut b = 0;
        for (i, [stall, windmill]) in self.reported.iter().enumerate() {
            b |= u8::from(*stall) << (2 * i) | u8::from(*windmill) << (2 * i + 1);
        }
        b
    }

    /// The inverse of [`RotorEvents::bits`] (every u8 is one).
    pub fn from_bits(b: u8) -> Self {
        RotorEvents {
            reported: std::array::from_fn(|i| [b >> (2 * i) & 1 == 1, b >> (2 * i + 1) & 1 == 1]),
        }
    }

    /// The conditions of rotor `i` (0…3) at time `t` not reported before: stall, then windmill.
    pub fn note(&mut self, t: f64, i: usize, loads: &RotorLoads) -> [Option<RotorEvent>; 2] {
        let rotor = i + 1;
        let mut out = [None, None];
        let conditions = [
            (
                loads.stalled,
                "rotor_stall",
                "the blades stall at 3/4 radius on the retreating side (angle of attack beyond \
                 0.26 rad, or reverse flow): the blade-element loads keep the linear lift curve \
                 there",
            ),
            (
                loads.state == WorkingState::Windmill,
                "rotor_windmill",
                "the rotor is in the windmill brake state (the air comes up through the disc \
                 faster than twice the hover induced velocity)",
            ),
        ];
        for (k, (active, category, what)) in conditions.into_iter().enumerate() {
            if active && !self.reported[i.min(3)][k] {
                self.reported[i.min(3)][k] = true;
                out[k] = Some(RotorEvent {
                    category,
                    time: t,
                    rotor,
                    message: format!("t = {} s, rotor {rotor}: {what}", time_text(t)),
                });
            }
        }
        out
    }
}

/// A communication time for reading: 12 significant digits, so the sum of steps that reached it
/// (0.15000000000000002) reads as the point it is (0.15).
fn time_text(t: f64) -> String {
    number_text::number(format!("{t:.11e}").parse().unwrap_or(t))
}
