//! The vehicle outputs of the planar point-mass models (docs/vehicle-interface.md): the UAV stays
//! in the x–y plane at the trim attitude, so z = 0, the attitude is roll 0, pitch −φ, yaw 0, the
//! body rates are 0; the rotor outputs are each rotor's part of the planar lift (eq (16), or the
//! blade-element rotor with rotor_model = 2) with its torque.

use crate::numerics::math;
use crate::params::Parameters;
use crate::rotor::RotorSet;
use crate::signals::Inputs;
use crate::system::Outputs;

/// Fills the vehicle outputs of `out` for a planar model whose UAV accelerates at `acceleration`
/// (x, y), feels the cable force `tension` (x, y) and sees the wind `wind` (horizontal, vertical).
pub(crate) fn fill_planar_vehicle(
    out: &mut Outputs,
    p: &Parameters,
    u: &Inputs,
    wind: [f64; 2],
    acceleration: [f64; 2],
    tension: [f64; 2],
) {
    // q = (cos(−φ/2), 0, sin(−φ/2), 0): a rotation by −φ about the body y axis (nose down by φ).
    let half = -0.5 * p.pitch_angle;
    (out.uav_qw, out.uav_qx, out.uav_qy, out.uav_qz) = (math::cos(half), 0.0, math::sin(half), 0.0);
    (out.uav_roll, out.uav_pitch, out.uav_yaw) = (0.0, -p.pitch_angle, 0.0);
    (out.uav_ax, out.uav_ay, out.uav_az) = (acceleration[0], acceleration[1], 0.0);
    (out.top_tension_x, out.top_tension_y) = (tension[0], tension[1]);
    (out.wind_x, out.wind_y, out.wind_z) = (wind[0], wind[1], 0.0);
    let rotors = RotorSet::new_unchecked(p);
    let velocity = [out.uav_vx, out.uav_vy];
    let mut power = 0.0;
    for (i, &omega) in u.rotor_speeds.iter().enumerate() {
        let mut loads = rotors.planar_loads(p, omega, wind, velocity);
        if rotors.model() == crate::params::RotorModel::MomentumEq16 {
            // the bits of the planar lift's own terms (eq (16), `uav_loads_in`)
            loads.thrust = crate::loads::rotor_lift_in(p, wind, omega);
        }
        out.rotor_thrust[i] = loads.thrust;
        out.rotor_torque[i] = loads.torque;
        out.rotor_inflow_ratio[i] = loads.inflow_ratio;
        out.rotor_h_force[i] = math::hypot(loads.h_force[0], loads.h_force[1]);
        out.rotor_speed_actual[i] = omega;
        power += loads.torque * omega;
    }
    out.aerodynamic_power = power;
}
