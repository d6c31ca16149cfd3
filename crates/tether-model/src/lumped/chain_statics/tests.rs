//! The static solver over the configurations issue 29 found it failing on (docs/model.md §6.3.2):
//! each converges, checked by the dynamics' own forces at rest, not by the solver's residual.

use super::*;
use crate::lumped::LumpedSystem;
use crate::params::{OperatingPoint, Preset};
use crate::signals::Inputs;
use crate::system::TetherSystem;

/// Table 1 as printed with `name = value` and `segments` segments.
fn case(name: &str, value: f64, segments: usize) -> (Parameters, OperatingPoint) {
    let (mut p, op) = Preset::PaperBase.build();
    p.lumped_segments = segments;
    crate::params::param_spec(name)
        .unwrap()
        .apply(&mut p, value)
        .unwrap();
    (p, op)
}

/// The largest force on a free node at the static state, by the dynamics' force evaluation, over
/// the largest load in the problem (the UAV's net load or the cable's weight).
fn imbalance(p: &Parameters, op: &OperatingPoint) -> (f64, LumpedSystem) {
    let mut sys = LumpedSystem::new(p, op).unwrap_or_else(|e| panic!("{e}"));
    let mut x = vec![0.0; sys.state_len()];
    sys.initial_state(&mut x);
    let u = Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    };
    let f = sys.node_forces(-1.0, &x, &u);
    let largest = f
        .iter()
        .fold(0.0f64, |m, v| m.max(v[0].abs()).max(v[1].abs()));
    let load = p.cable_weight().max(sys.statics().top_tension);
    (largest / load, sys)
}

/// C146: the stiff cables the Newton path's differences could not resolve (steel, the log
/// sweep at 20 and 40 segments) reach equilibrium, and a stiffer cable changes the hover height
/// only by its smaller stretch (under 0.1 % from 1e11 Pa to 1e12 Pa).
#[test]
fn c146_stiff_cables_reach_their_equilibrium() {
    for segments in [20, 40] {
        let (p, op) = case("cable_elastic_modulus", 1e11, segments);
        let (_, soft) = imbalance(&p, &op);
        let soft_height = soft.statics().uav_y;
        for e in [2e11, 3.98e11, 4.47e11, 5e11, 7e11, 7.08e11, 8.91e11, 1e12] {
            let (p, op) = case("cable_elastic_modulus", e, segments);
            let (r, sys) = imbalance(&p, &op);
            assert!(
                r < 1e-7,
                "E = {e}, N = {segments}: imbalance {r:e} of the load"
            );
            let h = sys.statics().uav_y;
            assert!(
                (h - soft_height).abs() < 1e-3 * soft_height && h <= soft_height + 1e-9,
                "E = {e}, N = {segments}: UAV at {h} m against {soft_height} m at 1e11 Pa"
            );
        }
    }
}

/// C147: with shear (wind_shear_exponent 0.17 … 0.6, where the Newton path failed) the solver
/// follows the hovering branch from the uniform wind: every state balances and the UAV climbs as
/// the shear grows (a stronger wind aloft pushes the lift and drag higher), above the uniform
/// wind's 42 m.
#[test]
fn c147_sheared_statics_follow_the_hovering_branch() {
    let (p, op) = case("wind_shear_exponent", 0.0, 20);
    let mut previous = imbalance(&p, &op).1.statics().uav_y;
    for alpha in [0.17, 0.21, 0.3, 0.6] {
        let (p, op) = case("wind_shear_exponent", alpha, 20);
        let (r, sys) = imbalance(&p, &op);
        assert!(r < 1e-9, "alpha = {alpha}: imbalance {r:e}");
        let h = sys.statics().uav_y;
        assert!(
            h > previous,
            "alpha = {alpha}: UAV at {h} m, below {previous} m"
        );
        previous = h;
    }
}

/// C148: a thick cable (cable_diameter 0.08 and 0.2 m: its drag dominates the loads) balances,
/// and the thicker cable is blown lower.
#[test]
fn c148_thick_cables_balance_in_the_wind() {
    let heights: Vec<f64> = [0.08, 0.2]
        .iter()
        .map(|&d| {
            let (p, op) = case("cable_diameter", d, 20);
            let (r, sys) = imbalance(&p, &op);
            assert!(r < 1e-7, "d = {d}: imbalance {r:e}");
            sys.statics().uav_y
        })
        .collect();
    assert!(heights[1] < heights[0] && heights[1] > 0.0, "{heights:?}");
}
