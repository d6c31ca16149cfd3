//! C132: the blade-element momentum solution of [`super::bemt`] (Newton from the edgewise guess,
//! accepted once it converges quadratically, docs/model.md §16.7) against an independent one: the
//! same residual, momentum side minus blade element, halved 200 times in its bracket. The faster
//! solver changes the loads by no more than 1e-12 of the thrust scale over every working state.

use super::bemt::{blade_element_thrust, rotor_loads};
use super::inflow::momentum_thrust;
use super::*;
use crate::params::Parameters;

/// The induced inflow λ_i at λ_c, μ by bisection of the residual alone (no Newton, no guess).
fn bisected_induced(g: &RotorGeometry, lambda_c: f64, mu: f64) -> f64 {
    let residual =
        |li: f64| momentum_thrust(li, lambda_c, mu).0 - blade_element_thrust(g, lambda_c + li, mu);
    // the blade thrust vanishes at λ_i = C_T,blade(λ_c)/(σa/4): the root lies between it and 0
    let sa4 = 0.25 * g.solidity() * g.lift_curve_slope;
    let end = blade_element_thrust(g, lambda_c, mu) / sa4;
    let (mut lo, mut hi) = if end > 0.0 { (0.0, end) } else { (end, 0.0) };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if residual(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn c132_the_fast_solution_is_the_bisected_one_to_1e_12() {
    let g = RotorGeometry::from_params(&Parameters::default());
    let (rho, omega) = (1.29, 482.0);
    let tip = omega * g.radius;
    let hover = rotor_loads(&g, rho, omega, DiscFlow::HOVER);
    // what an error in λ_i does to the thrust: dT = ρA(ΩR)² (σa/4) dλ_i, against the hover thrust
    let scale = rho * g.disc_area() * tip * tip;
    let sa4 = 0.25 * g.solidity() * g.lift_curve_slope;
    let mut worst = 0.0f64;
    let mut cases = 0;
    for i in 0..=80 {
        // climb from −0.5 (deep windmill) to +0.3 of the tip speed, through the vortex ring
        let lambda_c = -0.5 + 0.01 * i as f64;
        for j in 0..=30 {
            let mu = 0.02 * j as f64;
            let flow = DiscFlow {
                climb_speed: lambda_c * tip,
                edgewise_speed: mu * tip,
            };
            let fast = rotor_loads(&g, rho, omega, flow);
            let li = bisected_induced(&g, flow.climb_speed / tip, flow.edgewise_speed / tip);
            let thrust = scale * blade_element_thrust(&g, flow.climb_speed / tip + li, mu);
            let error = (fast.thrust - thrust).abs() / hover.thrust;
            let inflow = (fast.induced_velocity / tip - li).abs() * scale * sa4 / hover.thrust;
            worst = worst.max(error).max(inflow);
            cases += 1;
        }
    }
    eprintln!("C132: {cases} cases, largest difference {worst:e} of the hover thrust");
    assert!(worst < 1e-12, "{worst}");
}
