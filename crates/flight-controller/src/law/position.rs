//! The outer loops (docs/flight-control.md §2.1–§2.2): position P → velocity PID → the thrust
//! vector, in NED ([`super::frames`]).
//!
//! ```text
//! v_sp = K_xy e_xy (|v_sp,xy| <= v_xy,max),  K_z e_z (|v_sp,z| <= v_z,max)    e = p_sp − p
//! a_sp = PID_xy(v_sp − v) per horizontal axis, PID_z(v_sp,z − v_z)          (super::pid)
//! F    = m a_sp − m g e_down − F_ff                                          (the thrust wanted)
//! ```
//!
//! F is the force the rotors must make so that F + m g e_down + F_ff = m a_sp, with F_ff the
//! feed-forward of the known external force (the tether's static pull, `force_feedforward_*`, 0
//! by default: then the velocity integrators take it up, which is why their limits have room for
//! the ~45 N pull of the default base case, 7.8 m/s² at 5.8 kg).
//!
//! **Vertical first, tilt limited** (as PX4's position controller): the upward component
//! F_up = −F_z is clamped to [T_min, T_max]; the horizontal part is then cut, direction kept, to
//! |F_xy| <= min(F_up tan θ_max, √(T_max² − F_up²)), so that the UAV never trades height for
//! horizontal force and never tilts beyond θ_max. While an axis is cut, its velocity integrator holds
//! if its error would drive it further ([`super::pid::Pid::integrate`]); it holds too while the
//! speed limit cuts that axis' velocity setpoint in the error's direction: the velocity error of a
//! long move at the speed limit is no steady force to learn, and integrating it overshoots the
//! setpoint (0.82 m instead of 0.08 m on the 7.1 m move of C121 with the pull fed forward).

use super::pid::{Pid, PidState};
use nalgebra::Vector3;
use tether_model::numerics::math;

/// The outer loops' configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionLoop {
    /// K_xy, K_z (1/s): velocity setpoint per metre of position error.
    pub position_gain: [f64; 2],
    /// v_xy,max, v_z,max (m/s).
    pub speed_max: [f64; 2],
    /// The velocity PIDs of the north, east and down axes (m/s² per m/s).
    pub velocity: [Pid; 3],
    /// m (kg), the mass the thrust is computed for.
    pub mass: f64,
    /// g (m/s²).
    pub gravity: f64,
    /// F_ff (N, NED): the external force expected on the UAV besides gravity.
    pub force_feedforward: Vector3<f64>,
    /// T_min, T_max (N): the collective thrust the rotors can make.
    pub thrust_range: [f64; 2],
    /// θ_max (rad), < π/2.
    pub tilt_max: f64,
}

/// What the outer loops ask of the attitude loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThrustSetpoint {
    /// F (N, NED) after the limits.
    pub force: Vector3<f64>,
    /// Whether the vertical or the horizontal part was cut.
    pub limited: bool,
}

/// One sample of the outer loops: the thrust vector, and the velocity PIDs' states for the next.
pub fn thrust_setpoint(
    config: &PositionLoop,
    state: &mut [PidState; 3],
    position: &Vector3<f64>,
    velocity: &Vector3<f64>,
    setpoint: &Vector3<f64>,
) -> ThrustSetpoint {
    let error = setpoint - position;
    let mut v_sp = Vector3::new(
        config.position_gain[0] * error.x,
        config.position_gain[0] * error.y,
        config.position_gain[1] * error.z,
    );
    let horizontal = v_sp.xy().norm();
    let mut speed_limited = [0.0; 3];
    if horizontal > config.speed_max[0] {
        let scale = config.speed_max[0] / horizontal;
        v_sp.x *= scale;
        v_sp.y *= scale;
        speed_limited[0] = sign(v_sp.x);
        speed_limited[1] = sign(v_sp.y);
    }
    if v_sp.z.abs() > config.speed_max[1] {
        speed_limited[2] = sign(v_sp.z);
    }
    v_sp.z = v_sp.z.clamp(-config.speed_max[1], config.speed_max[1]);

    let mut a_sp = Vector3::zeros();
    let mut velocity_error = Vector3::zeros();
    for axis in 0..3 {
        let (a, e) = config.velocity[axis].command(&mut state[axis], v_sp[axis], velocity[axis]);
        a_sp[axis] = a;
        velocity_error[axis] = e;
    }
    let wanted =
        config.mass * (a_sp - Vector3::new(0.0, 0.0, config.gravity)) - config.force_feedforward;
    let (force, saturation) = limit(config, &wanted);
    for axis in 0..3 {
        // Held while the thrust is cut, and while the speed limit cuts the position loop (the
        // velocity error of a long move is not a force to learn).
        let cut = if saturation[axis] != 0.0 {
            saturation[axis]
        } else {
            speed_limited[axis]
        };
        config.velocity[axis].integrate(&mut state[axis], velocity_error[axis], cut);
    }
    ThrustSetpoint {
        force,
        limited: saturation != [0.0; 3],
    }
}

/// The velocity integrators' start (the bumpless start of [`crate::controller`]): the acceleration
/// the rotors' force `force` (N, NED) gives together with gravity and the feed-forward,
/// a = (F + m g e_down + F_ff)/m, so that the first thrust vector is the force in force; each axis
/// within its integrator limit.
pub fn initial_integrals(config: &PositionLoop, force: &Vector3<f64>) -> [f64; 3] {
    let a =
        (force + config.force_feedforward) / config.mass + Vector3::new(0.0, 0.0, config.gravity);
    [0, 1, 2].map(|axis| {
        let limit = config.velocity[axis].gains.integral_limit;
        a[axis].clamp(-limit, limit)
    })
}

/// Vertical first, then the tilt and the total: the force the rotors are asked for, and per axis
/// the sign in which the acceleration command a = (F + m g e_down + F_ff)/m was cut.
fn limit(config: &PositionLoop, wanted: &Vector3<f64>) -> (Vector3<f64>, [f64; 3]) {
    let [t_min, t_max] = config.thrust_range;
    let mut saturation = [0.0; 3];
    let up_wanted = -wanted.z;
    let up = up_wanted.clamp(t_min, t_max);
    if up_wanted > t_max {
        // Less up-thrust than wanted: the down acceleration is cut from below.
        saturation[2] = -1.0;
    } else if up_wanted < t_min {
        saturation[2] = 1.0;
    }
    let horizontal_max =
        (up * math::tan(config.tilt_max)).min((t_max * t_max - up * up).max(0.0).sqrt());
    let horizontal = wanted.xy().norm();
    let mut force = Vector3::new(wanted.x, wanted.y, -up);
    if horizontal > horizontal_max {
        let scale = horizontal_max / horizontal;
        force.x *= scale;
        force.y *= scale;
        saturation[0] = sign(wanted.x);
        saturation[1] = sign(wanted.y);
    }
    (force, saturation)
}

/// −1, 0 or +1 (`f64::signum` gives +1 for 0, which would freeze an axis that was not cut).
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::super::pid::{low_pass_coefficient, PidGains};
    use super::*;

    fn config(ki: f64) -> PositionLoop {
        let pid = |p: f64| Pid {
            gains: PidGains {
                proportional: p,
                integral: ki,
                derivative: 0.0,
                integral_limit: 10.0,
            },
            alpha: low_pass_coefficient(5.0, 0.01),
            sample_period: 0.01,
        };
        PositionLoop {
            position_gain: [1.0, 2.0],
            speed_max: [5.0, 2.0],
            velocity: [pid(2.0), pid(2.0), pid(4.0)],
            mass: 5.8,
            gravity: 9.81,
            force_feedforward: Vector3::zeros(),
            thrust_range: [2.0, 200.0],
            tilt_max: 0.5,
        }
    }

    fn at_rest(c: &PositionLoop, setpoint: Vector3<f64>) -> ThrustSetpoint {
        let mut state = [PidState::default(); 3];
        thrust_setpoint(
            c,
            &mut state,
            &Vector3::zeros(),
            &Vector3::zeros(),
            &setpoint,
        )
    }

    #[test]
    fn at_the_setpoint_it_asks_for_the_weight_minus_the_feedforward() {
        let mut c = config(1.0);
        let f = at_rest(&c, Vector3::zeros());
        assert_eq!(f.force, Vector3::new(0.0, 0.0, -5.8 * 9.81));
        c.force_feedforward = Vector3::new(20.0, -5.0, 30.0); // a pull downwind and down
        let f = at_rest(&c, Vector3::zeros());
        assert!((f.force - Vector3::new(-20.0, 5.0, -5.8 * 9.81 - 30.0)).norm() < 1e-12);
        assert!(!f.limited);
    }

    #[test]
    fn the_bumpless_start_asks_for_the_force_in_force() {
        let mut c = config(1.0);
        c.force_feedforward = Vector3::new(3.0, 0.0, 4.0);
        let force = Vector3::new(5.0, -2.0, -60.0);
        let mut state = [PidState::default(); 3];
        let start = initial_integrals(&c, &force);
        for axis in 0..3 {
            state[axis].integral = start[axis];
        }
        let f = thrust_setpoint(
            &c,
            &mut state,
            &Vector3::zeros(),
            &Vector3::zeros(),
            &Vector3::zeros(),
        );
        assert!((f.force - force).norm() < 1e-12, "{:?}", f.force);
        // Within the integrator limits.
        let huge = initial_integrals(&c, &Vector3::new(1e4, 0.0, 0.0));
        assert_eq!(huge[0], 10.0);
    }

    #[test]
    fn speeds_are_limited_and_the_tilt_never_exceeds_its_limit() {
        let c = config(0.0);
        // 1 km north: v_sp cut to 5 m/s, a = 2·5 = 10 m/s² wanted, more than tan 0.5 · g allows.
        let f = at_rest(&c, Vector3::new(1000.0, 0.0, 0.0));
        let up = -f.force.z;
        assert!(
            (up - 5.8 * 9.81).abs() < 1e-9,
            "vertical served first: {up}"
        );
        assert!(
            (f.force.x / up - math::tan(0.5f64)).abs() < 1e-12,
            "at the tilt limit"
        );
        assert!(f.limited);
        // 1 km up: v_sp,z cut to 2 m/s: a_z = −8 m/s², F_up = 5.8 (9.81 + 8).
        let f = at_rest(&c, Vector3::new(0.0, 0.0, -1000.0));
        assert!((-f.force.z - 5.8 * (9.81 + 8.0)).abs() < 1e-9);
    }

    #[test]
    fn the_total_thrust_stays_within_the_rotor_limit_vertical_first() {
        let mut c = config(0.0);
        c.thrust_range = [2.0, 60.0];
        c.tilt_max = 1.2;
        let f = at_rest(&c, Vector3::new(1000.0, 0.0, -1000.0));
        assert!((-f.force.z - 60.0).abs() < 1e-12, "all of it vertical");
        assert!(f.force.x.abs() < 1e-6, "nothing left for the horizontal");
        let f = at_rest(&c, Vector3::new(1000.0, 0.0, 0.0));
        assert!((f.force.norm() - 60.0).abs() < 1e-9, "{}", f.force.norm());
        assert!((-f.force.z - 5.8 * 9.81).abs() < 1e-9);
    }

    #[test]
    fn the_integrators_hold_while_the_thrust_is_cut_in_their_direction() {
        let c = config(1.0);
        let mut state = [PidState::default(); 3];
        let far = Vector3::new(1000.0, 0.0, 0.0);
        for _ in 0..100 {
            thrust_setpoint(&c, &mut state, &Vector3::zeros(), &Vector3::zeros(), &far);
        }
        assert_eq!(
            state[0].integral, 0.0,
            "north held: the tilt is at its limit"
        );
        let near = Vector3::new(0.1, 0.0, 0.0);
        thrust_setpoint(&c, &mut state, &Vector3::zeros(), &Vector3::zeros(), &near);
        assert!(state[0].integral > 0.0, "integrates once within the limit");
    }
}
