//! The momentum side of the rotor: the thrust coefficient that momentum theory needs to induce a
//! given inflow, in every working state (normal, vortex ring, windmill brake), with and without
//! edgewise flow. docs/model.md §16.3.
//!
//! Notation (all ratios divide by the tip speed ΩR): λ_c is the climb ratio (the rotor's velocity
//! relative to the air along its thrust axis, positive when it climbs, so an updraft makes it
//! negative), λ_i the induced inflow ratio (positive down through the disc), μ the advance ratio
//! (in-plane airspeed), λ = λ_c + λ_i the total inflow; in axial flow x = λ_c/λ_h with the
//! equivalent hover inflow λ_h = √(C_T/2).
//!
//! In axial flow the induced velocity follows the ideal momentum curve v_i/v_h = f(x):
//!
//! - normal working state, x ≥ [`VORTEX_RING_START`]: f = −x/2 + √(x²/4 + 1) (climb momentum
//!   theory, continued into slow descent as the BEMT closed form does);
//! - windmill brake state, x ≤ [`WINDMILL_START`] = −2: f = −x/2 − √(x²/4 − 1);
//! - vortex ring and turbulent wake states in between, where momentum theory has no valid
//!   solution: Leishman's empirical polynomial (Principles of Helicopter Aerodynamics, ch. 2)
//!   κ + k1 x + k2 x² + k3 x³ + k4 x⁴ with k1 = −1.125, k2 = −1.372, k3 = −1.718, k4 = −0.655 for
//!   −2 ≤ x ≤ 0, fitted to measured descents; the coefficients agree with an independent
//!   implementation citing Leishman (docs/model.md §16.3 says which; the book was not opened),
//!   plus the straight line through its two end mismatches, so that the curve meets both momentum
//!   branches (κ, 1.15 here, cancels against that line: any constant gives the same curve), for
//!   continuous thrust and torque at every climb ratio.
//!
//! In edgewise flow Glauert's momentum balance C_T = 2λ_i √(μ² + λ²) holds in both momentum
//! states. Both facts are one statement: C_T = 2 hypot(λ_a², λ_i μ), where λ_a² is the axial
//! thrust (÷2) that induces λ_i at the climb ratio λ_c: λ_i(λ_i + λ_c) in the normal state,
//! λ_i(−λ_c − λ_i) in the windmill state, and the inverse of the empirical curve in between. Which
//! state applies depends only on y = λ_c/λ_i, and C_T is strictly increasing in λ_i in every state
//! (docs/model.md §16.3 shows why), which is what makes the combined blade-element momentum
//! equation have exactly one root ([`super::bemt`]).

use crate::numerics::math;

/// Where the vortex-ring correction begins: descent at half the hover induced velocity,
/// x = V_c/v_h = −0.5 (Leishman, ch. 2: momentum theory fails between about −0.5... −2
/// hover induced velocities of descent; above −0.5 the normal-state branch is kept, which is what
/// the BEMT closed form of issue 26 assumes for mild updrafts).
pub const VORTEX_RING_START: f64 = -0.5;

/// Where the windmill brake state begins: descent at twice the hover induced velocity, x = −2,
/// where the windmill momentum branch first has a real solution.
pub const WINDMILL_START: f64 = -2.0;

/// Leishman's empirical induced-velocity polynomial: κ, k1, k2, k3, k4 (docs/model.md §16.3).
const LEISHMAN_FIT: [f64; 5] = [1.15, -1.125, -1.372, -1.718, -0.655];

/// The working state of a rotor, from y = λ_c/λ_i (mirrored for negative thrust).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WorkingState {
    /// Flow down through the disc: hover, climb and slow descent (momentum theory).
    #[default]
    Normal,
    /// Vortex ring and turbulent wake states (the empirical curve).
    VortexRing,
    /// Windmill brake state: the flow goes up through the disc (momentum theory).
    Windmill,
}

/// Normal-state momentum branch v_i/v_h at x = V_c/v_h.
fn normal_branch(x: f64) -> f64 {
    -0.5 * x + (0.25 * x * x + 1.0).sqrt()
}

/// Windmill-state momentum branch v_i/v_h at x ≤ −2.
fn windmill_branch(x: f64) -> f64 {
    -0.5 * x - (0.25 * x * x - 1.0).max(0.0).sqrt()
}

/// Leishman's polynomial and its derivative.
fn leishman_fit(x: f64) -> (f64, f64) {
    let [k0, k1, k2, k3, k4] = LEISHMAN_FIT;
    let value = k0 + x * (k1 + x * (k2 + x * (k3 + x * k4)));
    let slope = k1 + x * (2.0 * k2 + x * (3.0 * k3 + x * 4.0 * k4));
    (value, slope)
}

/// The straight line added to Leishman's polynomial so that it meets the normal branch at
/// [`VORTEX_RING_START`] and the windmill branch at [`WINDMILL_START`]: (offset, slope) of
/// c(x) = offset + slope·x.
fn blend_line() -> (f64, f64) {
    let (x1, x2) = (VORTEX_RING_START, WINDMILL_START);
    let c1 = normal_branch(x1) - leishman_fit(x1).0;
    let c2 = windmill_branch(x2) - leishman_fit(x2).0;
    let slope = (c2 - c1) / (x2 - x1);
    (c1 - slope * x1, slope)
}

/// The axial induced-velocity curve v_i/v_h = f(x), x = V_c/v_h, for every x (module docs), and its
/// working state.
pub fn axial_induced_ratio(x: f64) -> (f64, WorkingState) {
    if x >= VORTEX_RING_START {
        (normal_branch(x), WorkingState::Normal)
    } else if x <= WINDMILL_START {
        (windmill_branch(x), WorkingState::Windmill)
    } else {
        let (offset, slope) = blend_line();
        (
            leishman_fit(x).0 + offset + slope * x,
            WorkingState::VortexRing,
        )
    }
}

/// y = x/f(x) at the two ends of the vortex-ring band, [`band_ends`] written out so that the state
/// test costs no square root per evaluation: −2/1 at the windmill end, −0.5/(0.25 + √1.0625) at
/// the normal one (`band_end_constants_are_the_curve`).
const BAND_ENDS: (f64, f64) = (-2.0, -0.3903882032022076);

/// y = x/f(x) at the two ends of the vortex-ring band (y increases with x: docs/model.md §16.3).
#[cfg(test)]
fn band_ends() -> (f64, f64) {
    let y = |x: f64| x / axial_induced_ratio(x).0;
    (y(WINDMILL_START), y(VORTEX_RING_START))
}

/// Inside the vortex-ring band: the x in [−2, −0.5] with x/f(x) = y, by bisection (x/f(x) is strictly
/// increasing there; 60 halvings of an interval of length 1.5 reach the last bit).
fn band_inverse(y: f64) -> f64 {
    let (mut lo, mut hi) = (WINDMILL_START, VORTEX_RING_START);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if mid / axial_induced_ratio(mid).0 < y {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The momentum thrust coefficient for an induced inflow λ_i ≥ 0 at climb ratio λ_c and advance
/// ratio μ ≥ 0, with its derivative dC_T/dλ_i and the working state (module docs).
fn momentum_thrust_positive(lambda_i: f64, lambda_c: f64, mu: f64) -> (f64, f64, WorkingState) {
    let (y_windmill, y_normal) = BAND_ENDS;
    // The states by y = λ_c/λ_i, written without the division (λ_i may be 0).
    let state = if lambda_c >= y_normal * lambda_i {
        WorkingState::Normal
    } else if lambda_c <= y_windmill * lambda_i {
        WorkingState::Windmill
    } else {
        WorkingState::VortexRing
    };
    match state {
        WorkingState::Normal | WorkingState::Windmill => {
            // Glauert: C_T = 2 λ_i √(μ² + λ²), λ = λ_c + λ_i.
            let lambda = lambda_c + lambda_i;
            // √ of the sum of squares (not hypot, 3× slower): |λ|, μ ≤ 1e50 here (bemt's guard).
            let speed = (lambda * lambda + mu * mu).sqrt();
            let slope = if speed > 0.0 {
                2.0 * speed + 2.0 * lambda_i * lambda / speed
            } else {
                0.0
            };
            (2.0 * lambda_i * speed, slope, state)
        }
        WorkingState::VortexRing => {
            // Here λ_c < 0 < λ_i. The axial hover-equivalent λ_a = λ_c/x with x/f(x) = λ_c/λ_i.
            let x = band_inverse(lambda_c / lambda_i);
            let lambda_a = lambda_c / x;
            let (f, _) = axial_induced_ratio(x);
            let (_, fit_slope) = leishman_fit(x);
            let f_slope = fit_slope + blend_line().1;
            // λ_i = λ_a f(λ_c/λ_a)  ⇒  dλ_i/dλ_a = f − x f' > 0.
            let da_di = 1.0 / (f - x * f_slope);
            let a2 = lambda_a * lambda_a;
            let root = math::hypot(a2, lambda_i * mu);
            let slope = if root > 0.0 {
                2.0 * (2.0 * a2 * lambda_a * da_di + lambda_i * mu * mu) / root
            } else {
                0.0
            };
            (2.0 * root, slope, state)
        }
    }
}

/// [`momentum_thrust`] in the usual case, the normal working state with λ_i ≥ 0 and a non-zero
/// air speed through the disc (hover, climb, mild descent): Glauert's C_T = 2 λ_i S with
/// S = √(μ² + λ²), returned with S and S · dC_T/dλ_i = 2S² + 2λ_iλ, so that a Newton step takes one
/// division; `None` elsewhere. μ ≥ 0.
#[inline]
pub(crate) fn normal_state_thrust(
    lambda_i: f64,
    lambda_c: f64,
    mu: f64,
) -> Option<(f64, f64, f64)> {
    if !(lambda_i >= 0.0 && lambda_c >= BAND_ENDS.1 * lambda_i) {
        return None;
    }
    let lambda = lambda_c + lambda_i;
    let speed = (lambda * lambda + mu * mu).sqrt();
    (speed > 0.0).then_some((
        2.0 * lambda_i * speed,
        speed,
        2.0 * speed * speed + 2.0 * lambda_i * lambda,
    ))
}

/// The momentum thrust coefficient C_T that induces the inflow λ_i at climb ratio λ_c and advance
/// ratio μ, with dC_T/dλ_i (> 0 except at the single point λ_i = λ_c = μ = 0) and the working state.
/// Negative thrust mirrors positive thrust: C_T(−λ_i, −λ_c) = −C_T(λ_i, λ_c). Continuous in all
/// three arguments and strictly increasing in λ_i.
pub fn momentum_thrust(lambda_i: f64, lambda_c: f64, mu: f64) -> (f64, f64, WorkingState) {
    let mu = mu.abs();
    if lambda_i >= 0.0 {
        momentum_thrust_positive(lambda_i, lambda_c, mu)
    } else {
        let (ct, slope, state) = momentum_thrust_positive(-lambda_i, -lambda_c, mu);
        (-ct, slope, state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_end_constants_are_the_curve() {
        assert_eq!(BAND_ENDS.0.to_bits(), band_ends().0.to_bits());
        assert_eq!(BAND_ENDS.1.to_bits(), band_ends().1.to_bits());
    }

    #[test]
    fn the_curve_meets_both_momentum_branches() {
        let (x1, x2) = (VORTEX_RING_START, WINDMILL_START);
        let eps = 1e-12;
        assert!((axial_induced_ratio(x1 - eps).0 - normal_branch(x1)).abs() < 1e-10);
        assert!((axial_induced_ratio(x2 + eps).0 - windmill_branch(x2)).abs() < 1e-10);
        assert_eq!(axial_induced_ratio(0.0).0, 1.0);
        assert_eq!(axial_induced_ratio(-2.0).0, 1.0);
    }

    #[test]
    fn x_over_f_is_strictly_increasing_in_the_band() {
        // The condition for a unique root (f − x f' > 0), checked on a fine grid.
        let n = 20_000;
        let mut previous = f64::NEG_INFINITY;
        for k in 0..=n {
            let x = WINDMILL_START + (VORTEX_RING_START - WINDMILL_START) * k as f64 / n as f64;
            let y = x / axial_induced_ratio(x).0;
            assert!(y > previous, "x/f(x) not increasing at x = {x}");
            previous = y;
        }
    }

    #[test]
    fn vortex_ring_inflow_is_above_the_momentum_continuation() {
        // In the upper vortex ring (−1.5 < x < −0.5) Leishman's curve lies above the normal-state
        // continuation (the vortex ring costs power): the blend must not undo that. Towards the
        // windmill state it comes down to 1 at x = −2.
        for k in 1..30 {
            let x = WINDMILL_START + 1.5 * k as f64 / 30.0;
            let (f, state) = axial_induced_ratio(x);
            assert_eq!(state, WorkingState::VortexRing);
            if x > -1.5 {
                assert!(f > normal_branch(x), "x = {x}: {f}");
            }
            assert!((1.0..2.5).contains(&f), "x = {x}: {f}");
        }
    }

    #[test]
    fn momentum_thrust_is_glauert_outside_the_band_and_the_axial_curve_inside() {
        // Axial: C_T = 2 λ_h² with λ_i = λ_h f(λ_c/λ_h), for λ_c/λ_h across all three states.
        let lambda_h = 0.067;
        for k in 0..=60 {
            let x = 1.0 - 4.0 * k as f64 / 60.0;
            let lambda_c = x * lambda_h;
            let lambda_i = lambda_h * axial_induced_ratio(x).0;
            let (ct, _, _) = momentum_thrust(lambda_i, lambda_c, 0.0);
            assert!(
                (ct - 2.0 * lambda_h * lambda_h).abs() < 1e-13,
                "x = {x}: {ct}"
            );
        }
        // Edgewise in the normal state: Glauert's formula.
        let (ct, _, state) = momentum_thrust(0.03, 0.01, 0.2);
        assert_eq!(state, WorkingState::Normal);
        assert!((ct - 2.0 * 0.03 * (math::powi(0.04f64, 2) + 0.04).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn momentum_thrust_is_increasing_with_the_analytic_slope() {
        for &(lambda_c, mu) in &[
            (0.02, 0.0),
            (-0.05, 0.0),
            (-0.1, 0.03),
            (-0.3, 0.1),
            (0.0, 0.2),
        ] {
            let mut previous = f64::NEG_INFINITY;
            for k in 1..400 {
                let li = -0.2 + 0.4 * k as f64 / 400.0;
                let (ct, slope, _) = momentum_thrust(li, lambda_c, mu);
                assert!(ct > previous);
                previous = ct;
                let h = 1e-7;
                let numeric = (momentum_thrust(li + h, lambda_c, mu).0
                    - momentum_thrust(li - h, lambda_c, mu).0)
                    / (2.0 * h);
                // Away from the state boundaries (kinks) the slope is the derivative.
                let states = [li - h, li + h].map(|l| momentum_thrust(l, lambda_c, mu).2);
                if states[0] == states[1] {
                    assert!(
                        (slope - numeric).abs() < 1e-5 * (1.0 + slope.abs()),
                        "λ_i = {li}, λ_c = {lambda_c}, μ = {mu}: {slope} vs {numeric}"
                    );
                }
            }
        }
    }
}
