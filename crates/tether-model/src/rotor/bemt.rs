//! Blade-element momentum theory with uniform inflow (docs/model.md §16.1–16.2): the blade
//! element side, its closed form in axial flow, and the one scalar equation that joins it to the
//! momentum side of [`super::inflow`] in every working state.
//!
//! Blade-element integrals (no flapping, uniform inflow, small angles, radial flow neglected;
//! Johnson, *Helicopter Theory*, 1980, ch. 5; Leishman, *Principles of Helicopter Aerodynamics*,
//! 2nd ed., 2006, ch. 3 and 5), with θ(r) = θ_75 + θ_tw (r − ¾) and θ_½ = θ_75 − θ_tw/4:
//!
//! ```text
//! C_T = (σa/2) [θ_75/3 + μ² θ_½/2 − λ/2]
//! C_Q = (σa/2) λ (θ_75/3 − λ/2) + (σ C_d0/8)(1 + μ²)          (= λ C_T + σ C_d0/8 at μ = 0)
//! C_H = σ C_d0 μ/4 + (σa/4) λ μ θ_½
//! T = ρ A (ΩR)² C_T,   Q = ρ A (ΩR)² R C_Q,   H = ρ A (ΩR)² C_H
//! ```
//!
//! For an untwisted blade θ_½ = θ_75 = θ and C_T = (σa/2)(θ(1/3 + μ²/2) − λ/2).

use super::inflow::{momentum_thrust, normal_state_thrust, WorkingState};
use super::RotorGeometry;
use crate::numerics::math;

/// The air velocity through a rotor's disc, relative to the rotor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscFlow {
    /// V_c (m/s): the rotor's velocity relative to the air along its thrust axis, positive in a
    /// climb. An updraft W through a hovering rotor gives V_c = −W.
    pub climb_speed: f64,
    /// V_e ≥ 0 (m/s): the magnitude of the air velocity in the disc plane (the sign is ignored).
    pub edgewise_speed: f64,
}

impl DiscFlow {
    /// Hover in still air.
    pub const HOVER: DiscFlow = DiscFlow {
        climb_speed: 0.0,
        edgewise_speed: 0.0,
    };
}

/// A rotor's loads and inflow in its own disc coordinates (thrust axis, edgewise direction):
/// what [`rotor_loads`] returns; [`super::set::RotorSet`] turns it into body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscLoads {
    /// Thrust T (N) along the thrust axis.
    pub thrust: f64,
    /// Aerodynamic torque Q (N·m) against the rotation: what the motor supplies, and (reversed) the
    /// reaction torque on the airframe.
    pub torque: f64,
    /// H-force (N) in the disc plane, along the edgewise air velocity seen by the rotor (a drag).
    pub h_force: f64,
    /// Aerodynamic power P = Q Ω (W).
    pub power: f64,
    /// Total inflow ratio λ = λ_c + λ_i (positive down through the disc).
    pub inflow_ratio: f64,
    /// Induced velocity v_i = λ_i Ω R (m/s).
    pub induced_velocity: f64,
    /// C_T.
    pub thrust_coefficient: f64,
    /// C_Q.
    pub torque_coefficient: f64,
    /// C_H.
    pub h_force_coefficient: f64,
    /// The momentum working state.
    pub state: WorkingState,
    /// The angle of attack α (rad) at ¾ radius on the retreating side (azimuth 270°), where it is
    /// largest in edgewise flow: θ_75 − atan2(λ, ¾ − μ) (docs/model.md §16.7).
    pub retreating_angle_of_attack: f64,
    /// |α| beyond [`STALL_ANGLE`] at ¾ radius on the retreating side, or that station in reverse
    /// flow (μ ≥ ¾): the linear lift curve no longer holds there.
    pub stalled: bool,
}

/// The section angle of attack beyond which a blade is taken as stalled (rad): 0.26 rad (15°),
/// the upper end of the stall angles of small-propeller airfoils at Reynolds numbers near 10⁵
/// (docs/model.md §16.7). Only reported: the loads keep the linear lift curve.
pub const STALL_ANGLE: f64 = 0.26;

/// Above this |λ_c| or μ the tip speed is below 1e-50 of the airspeed: the rotor is taken as
/// stopped (no loads). This only guards the arithmetic (squares of λ and μ stay below 1e100, so
/// every finite input gives finite loads); the model itself holds for μ up to about 0.5 and
/// |λ_c| up to about 1 (docs/model.md §16.7), far below it.
const STOPPED_RATIO: f64 = 1e50;

/// A rotor's geometry with the combinations every evaluation needs computed once: the solidity
/// (a division), σa, θ_75/3, θ_½ and the disc area. [`super::RotorSet`] keeps one, so that an
/// evaluation repeats none of them; each value is the expression the formulas of the module docs
/// would compute, so the loads are the same.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeConstants {
    /// R (m).
    radius: f64,
    /// σ = N_b c/(πR).
    sigma: f64,
    /// σ a.
    sa: f64,
    /// θ_75.
    pitch: f64,
    /// θ_75 / 3.
    third_pitch: f64,
    /// θ_½ = θ_75 − θ_tw/4.
    half_pitch: f64,
    /// C_d0.
    profile_drag: f64,
    /// πR² (m²).
    disc_area: f64,
    /// σaθ_75/12, the closed form's constant.
    sa_pitch_12: f64,
}

impl BladeConstants {
    /// The constants of `g`.
    pub fn new(g: &RotorGeometry) -> Self {
        let sigma = g.solidity();
        BladeConstants {
            radius: g.radius,
            sigma,
            sa: sigma * g.lift_curve_slope,
            pitch: g.blade_pitch,
            // products with the reciprocals (no division at every evaluation: the point mass builds
            // its rotors at each one)
            third_pitch: g.blade_pitch * (1.0 / 3.0),
            half_pitch: g.half_radius_pitch(),
            profile_drag: g.profile_drag_coefficient,
            disc_area: g.disc_area(),
            sa_pitch_12: sigma * g.lift_curve_slope * g.blade_pitch * (1.0 / 12.0),
        }
    }

    /// Blade-element C_T at total inflow λ and advance ratio μ (module docs).
    #[inline]
    fn thrust_coefficient(&self, lambda: f64, mu: f64) -> f64 {
        0.5 * self.sa * (self.third_pitch + 0.5 * mu * mu * self.half_pitch - 0.5 * lambda)
    }

    /// [`axial_closed_form`]'s λ.
    #[inline]
    fn axial_inflow(&self, lambda_c: f64) -> f64 {
        let b = self.sa / 16.0 - 0.5 * lambda_c;
        -b + (b * b + self.sa_pitch_12).sqrt()
    }
}

/// Blade-element thrust coefficient at total inflow λ and advance ratio μ (module docs).
pub fn blade_element_thrust(g: &RotorGeometry, lambda: f64, mu: f64) -> f64 {
    BladeConstants::new(g).thrust_coefficient(lambda, mu)
}

/// The BEMT closed form in axial flow (normal working state):
/// λ = −(σa/16 − λ_c/2) + √((σa/16 − λ_c/2)² + σaθ_75/12), returned with C_T = (σa/2)(θ_75/3 − λ/2).
/// It solves C_T = 2λ(λ − λ_c) together with the blade element; [`rotor_loads`] uses it where
/// the normal state holds and the general solution elsewhere.
pub fn axial_closed_form(g: &RotorGeometry, lambda_c: f64) -> (f64, f64) {
    let k = BladeConstants::new(g);
    let lambda = k.axial_inflow(lambda_c);
    (lambda, k.thrust_coefficient(lambda, 0.0))
}

/// The induced inflow λ_i that makes momentum and blade element agree, and the working state.
///
/// The residual r(λ_i) = C_T,momentum(λ_i) − C_T,blade(λ_c + λ_i) is strictly increasing (the
/// momentum side increases, the blade side decreases), so it has one root, and it lies between
/// λ_i = 0 (where r = −C_T,blade(λ_c)) and the λ_i at which the blade thrust vanishes. Newton steps
/// inside that bracket from the axial closed form's inflow, bisection whenever a step would leave
/// it; at most 100 iterations. A Newton step that converges quadratically (relative step below
/// 1e-8 and below the square of the previous relative step) is taken as the root without a
/// further residual: its error, of the order of the step squared, is below rounding (3 residuals
/// for a tethered UAV in wind, where 5 confirmed the step once more).
fn solve_induced(k: &BladeConstants, lambda_c: f64, mu: f64) -> (f64, WorkingState) {
    let sa4 = 0.25 * k.sa;
    let axial = k.axial_inflow(lambda_c);
    if mu == 0.0 {
        let ct = k.thrust_coefficient(axial, 0.0);
        let lambda_i = axial - lambda_c;
        let (_, _, state) = momentum_thrust(lambda_i, lambda_c, 0.0);
        if ct >= 0.0 && state == WorkingState::Normal {
            return (lambda_i, state);
        }
    }
    // The blade element's C_T = (σa/2)(θ_75/3 + μ²θ_½/2) − (σa/4)λ, its constant part once.
    let blade_at_no_inflow = k.thrust_coefficient(0.0, mu);
    let residual = |li: f64| {
        let (ct, slope, state) = momentum_thrust(li, lambda_c, mu);
        (
            ct - (blade_at_no_inflow - sa4 * (lambda_c + li)),
            slope + sa4,
            state,
        )
    };
    let at_zero = k.thrust_coefficient(lambda_c, mu);
    let zero_thrust = at_zero / sa4; // λ_i at which the blade thrust vanishes
    if at_zero == 0.0 {
        return (0.0, momentum_thrust(0.0, lambda_c, mu).2);
    }
    let (mut lo, mut hi) = if at_zero > 0.0 {
        (0.0, zero_thrust)
    } else {
        (zero_thrust, 0.0)
    };
    // Start from the axial closed form's induced inflow: the root itself at μ = 0 in the normal
    // state, and close to it in the mild edgewise flow of a hovering or tethered UAV (which
    // lowers it); the bracket's midpoint where that guess falls outside (or is NaN).
    let guess = edgewise_guess(k, axial, lambda_c, mu);
    let mut x = if guess > lo && guess < hi {
        guess
    } else {
        0.5 * (lo + hi)
    };
    let mut state = WorkingState::Normal;
    let mut previous = f64::INFINITY; // the previous step
    for _ in 0..100 {
        // the usual normal state with one division, the general momentum side elsewhere
        let (r, newton, s) = match normal_state_thrust(x, lambda_c, mu) {
            Some((ct, speed, slope_speed)) => {
                let r = ct - (blade_at_no_inflow - sa4 * (lambda_c + x));
                (
                    r,
                    x - r * speed / (slope_speed + sa4 * speed),
                    WorkingState::Normal,
                )
            }
            None => {
                let (r, slope, s) = residual(x);
                (r, x - r / slope, s)
            }
        };
        state = s;
        if r == 0.0 {
            break;
        }
        if r > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        // Newton converges quadratically: a step within a few rounding errors of x is the root
        // (without this test a step that rounds onto the bracket's end would fall back to
        // bisection from there).
        let (step, size) = ((newton - x).abs(), x.abs());
        if step <= 4.0 * f64::EPSILON * size {
            x = newton;
            break;
        }
        // relative step ≤ 1e-8 and ≤ the previous relative step squared (x barely moved since),
        // written without a division
        if step <= 1e-8 * size && step * size <= previous * previous && newton > lo && newton < hi {
            // quadratic convergence: the error after this step is ~ relative² ≤ 1e-16 of x (the
            // state is the last residual's, as after the step of the test above)
            x = newton;
            break;
        }
        previous = step;
        let next = if newton.is_finite() && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - x).abs() <= 1e-16 * x.abs() || next == lo || next == hi {
            x = next;
            break;
        }
        x = next;
    }
    (x, state)
}

/// The first guess of the induced inflow in edgewise flow: the axial closed form's λ_i0 (at
/// μ = 0), corrected to first order in m = μ² in the rational form λ_i ≈ λ_i0 / (1 + m s/λ_i0)
/// with s = −dλ_i/dm = F_m/F_λ at μ = 0 (F the normal-state residual 2λ_i√(m + λ²) − C_T,blade):
/// λ_i falls as 1/√(μ² + λ²) does, which the rational form follows where the linear one
/// overshoots. 0.2 % from the root at the base case's μ = 0.05 (the linear form 1 %, the axial
/// closed form 7.7 %), which saves a Newton step. Only a guess: outside the normal state, or where
/// it does not apply, it is the axial one, and the bracket keeps Newton safe whatever it is.
#[inline]
fn edgewise_guess(k: &BladeConstants, axial: f64, lambda_c: f64, mu: f64) -> f64 {
    let li0 = axial - lambda_c;
    let m = mu * mu;
    if !(axial > 0.0 && li0 > 0.0 && m > 0.0) {
        return li0;
    }
    // F_m = λ_i/λ − (σa/4) θ_½ and F_λ = 2λ + 2λ_i + σa/4 at μ = 0 (λ = |λ| > 0 here); the
    // guess λ_i0² F_λ λ / (λ_i0 F_λ λ + m λ F_m), one division
    let lambda_f_m = li0 - 0.25 * k.sa * k.half_pitch * axial;
    let f_l = 2.0 * axial + 2.0 * li0 + 0.25 * k.sa;
    let a = li0 * f_l * axial;
    li0 * a / (a + m * lambda_f_m)
}

/// The zero loads of a stopped rotor (or an airspeed beyond [`STOPPED_RATIO`] tip speeds).
const STOPPED: DiscLoads = DiscLoads {
    thrust: 0.0,
    torque: 0.0,
    h_force: 0.0,
    power: 0.0,
    inflow_ratio: 0.0,
    induced_velocity: 0.0,
    thrust_coefficient: 0.0,
    torque_coefficient: 0.0,
    h_force_coefficient: 0.0,
    state: WorkingState::Normal,
    retreating_angle_of_attack: 0.0,
    stalled: false,
};

/// Thrust, torque and H-force of a rotor turning at Ω (rad/s; its sign, the spin direction, is the
/// layout's and ignored here) in air of density ρ (kg/m³) with the disc flow `flow` (module docs).
/// Every finite input gives finite loads.
pub fn rotor_loads(g: &RotorGeometry, rho: f64, omega: f64, flow: DiscFlow) -> DiscLoads {
    rotor_loads_with(&BladeConstants::new(g), rho, omega, flow)
}

/// The ratios λ_c, μ and the tip speed ΩR of `flow`, `None` for a stopped rotor.
#[inline]
fn ratios(k: &BladeConstants, omega: f64, flow: DiscFlow) -> Option<(f64, f64, f64)> {
    let tip_speed = omega.abs() * k.radius;
    let per_tip_speed = 1.0 / tip_speed;
    let lambda_c = flow.climb_speed * per_tip_speed;
    let mu = flow.edgewise_speed.abs() * per_tip_speed;
    (lambda_c.abs() <= STOPPED_RATIO && mu <= STOPPED_RATIO).then_some((lambda_c, mu, tip_speed))
}

/// [`rotor_loads`] with the constants computed once.
pub fn rotor_loads_with(k: &BladeConstants, rho: f64, omega: f64, flow: DiscFlow) -> DiscLoads {
    let Some((lambda_c, mu, tip_speed)) = ratios(k, omega, flow) else {
        return STOPPED;
    };
    let (lambda_i, state) = solve_induced(k, lambda_c, mu);
    let lambda = lambda_c + lambda_i;
    let sigma = k.sigma;
    let sa = k.sa;
    let ct = k.thrust_coefficient(lambda, mu);
    let cq = 0.5 * sa * lambda * (k.third_pitch - 0.5 * lambda)
        + sigma * k.profile_drag * (1.0 + mu * mu) / 8.0;
    let ch = 0.25 * sigma * k.profile_drag * mu + 0.25 * sa * lambda * mu * k.half_pitch;
    let scale = rho * k.disc_area * tip_speed * tip_speed;
    let torque = scale * k.radius * cq;
    let tangential = 0.75 - mu;
    let alpha = k.pitch - math::atan2(lambda, tangential);
    DiscLoads {
        thrust: scale * ct,
        torque,
        h_force: scale * ch,
        power: torque * omega.abs(),
        inflow_ratio: lambda,
        induced_velocity: lambda_i * tip_speed,
        thrust_coefficient: ct,
        torque_coefficient: cq,
        h_force_coefficient: ch,
        state,
        retreating_angle_of_attack: alpha,
        stalled: tangential <= 0.0 || alpha.abs() > STALL_ANGLE,
    }
}

/// [`rotor_loads_with`]'s thrust alone (N), the same bits, without the torque, the H-force and the
/// stall angle (an arctangent) that only the rigid body and the reports need: the point mass's
/// lift (docs/model.md §16.6).
pub fn rotor_thrust_with(k: &BladeConstants, rho: f64, omega: f64, flow: DiscFlow) -> f64 {
    let Some((lambda_c, mu, tip_speed)) = ratios(k, omega, flow) else {
        return 0.0;
    };
    let (lambda_i, _) = solve_induced(k, lambda_c, mu);
    let lambda = lambda_c + lambda_i;
    let scale = rho * k.disc_area * tip_speed * tip_speed;
    scale * k.thrust_coefficient(lambda, mu)
}
