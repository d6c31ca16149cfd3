//! C193 (docs/model.md Appendix A.18): the model description's texts state no bound the validator
//! does not enforce. Every Real parameter's declared range is the validator's (at the bound
//! accepted, just beyond it refused), and every description that states a bound ("at least",
//! "at most", "refuses", "must be", "no moment above", ">=") is checked here against the code
//! at the bound and just beyond it; a description with a bound this test does not know fails it.

use fmi_shell::variables::VariableType;
use fmi_shell::FmuModel;
use tether_model::numerics::math;
use tether_model::params::param_spec;
use tether_model::uav::inertia::Inertia;
use tether_model::{
    build_simulation, IntegratorKind, ModelError, OperatingPoint, Parameters, WindProfile,
};
use tethered_uav_fmu::TetheredUav;

/// Whether the base case with `change` applied builds; the refusal names `name` when it does not
/// (or `solver_step`, the parameter a stability bound of RK4 is stated in).
fn builds(name: &str, change: impl Fn(&mut Parameters, &mut OperatingPoint)) -> bool {
    let (mut p, mut op) = (Parameters::default(), OperatingPoint::default());
    change(&mut p, &mut op);
    match build_simulation(&p, &op, 0.0) {
        Ok(_) => true,
        Err(e) => {
            let text = e.to_string();
            let named = text.contains(name)
                || (p.integrator == IntegratorKind::Rk4 && text.contains("solver_step <="));
            assert!(named, "a refusal that does not name {name}: {text}");
            false
        }
    }
}

/// `accepted` at the stated bound, refused just beyond it (a relative step of 1 %).
fn at_the_bound(name: &str, bound: f64, beyond: f64, set: impl Fn(&mut Parameters, f64)) {
    assert!(
        builds(name, |p, _| set(p, bound)),
        "{name} = {bound}, the stated bound, is refused"
    );
    assert!(
        !builds(name, |p, _| set(p, beyond)),
        "{name} = {beyond}, beyond the stated bound {bound}, is accepted"
    );
}

fn rk4(p: &mut Parameters) {
    p.integrator = IntegratorKind::Rk4;
}

/// The descriptions' stated bounds, each with the check that the code enforces it.
fn check_stated_bound(name: &str, description: &str) {
    let d = Parameters::default();
    // The bound this test checks is the one the text states.
    let states = |phrases: &[&str]| {
        for phrase in phrases {
            assert!(
                description.contains(phrase),
                "the description of {name} no longer states '{phrase}': {description}"
            );
        }
    };
    match name {
        "gust_period" => {
            states(&[
                "integrator = rk4 at least 20 solver steps",
                "adaptive integrators",
                "at least 1 ms",
            ]);
            // integrator = rk4: at least 20 solver steps.
            let shortest = 20.0 * d.solver_step;
            at_the_bound(name, shortest, 0.99 * shortest, |p, v| {
                rk4(p);
                p.gust_period = v;
            });
            // the adaptive integrators: at least 1 ms.
            at_the_bound(name, 1e-3, 0.99e-3, |p, v| p.gust_period = v);
            // a gust of zero amplitude is never refused
            assert!(builds(name, |p, _| {
                p.gust_amplitude = 0.0;
                p.gust_period = 1e-9;
            }));
        }
        "ground_stiffness" => {
            states(&["integrator = rk4", "sqrt(k/rho)*solver_step > 2.8"]);
            // integrator = rk4 (lumped): sqrt(k/rho)*solver_step <= 2.8.
            let k = |x: f64| d.cable_linear_density * math::powi(x / d.solver_step, 2);
            at_the_bound(name, k(2.79), k(2.83), |p, v| {
                rk4(p);
                p.ground_stiffness = v;
            });
        }
        "ground_damping" => {
            states(&["integrator = rk4", "c/rho*solver_step > 2.8"]);
            // integrator = rk4 (lumped): c/rho*solver_step <= 2.8.
            let c = |x: f64| d.cable_linear_density * x / d.solver_step;
            at_the_bound(name, c(2.79), c(2.83), |p, v| {
                rk4(p);
                p.ground_damping = v;
            });
        }
        "wind_roughness_length" => {
            states(&["wind_profile = log", "below wind_reference_height"]);
            // with the log law, below wind_reference_height (Parameters::validate; a roughness
            // that close to the reference height blows the wind up far above it, so the whole
            // build would fail on the strain first); with the power law no such bound.
            let z_ref = d.wind_reference_height;
            let with = |profile: WindProfile, z0: f64| Parameters {
                wind_profile: profile,
                wind_roughness_length: z0,
                ..Parameters::default()
            };
            assert!(with(WindProfile::Log, 0.99 * z_ref).validate().is_ok());
            let refused = with(WindProfile::Log, z_ref).validate().unwrap_err();
            assert_eq!(refused.name, name);
            assert!(with(WindProfile::Power, z_ref).validate().is_ok());
        }
        "turbulence_length_scale" => {
            states(&["at least 1 m"]);
            // at least 1 m (the declared minimum).
            let spec = param_spec(name).unwrap();
            assert!(spec.check(1.0).is_ok() && spec.check(0.99).is_err());
        }
        "turbulence_sample_period" => {
            states(&["at least 1 ms", "at most L_u/(20*|wind_speed|)"]);
            // at least 1 ms and at most L_u/(20*|wind_speed|).
            let spec = param_spec(name).unwrap();
            assert!(spec.check(1e-3).is_ok() && spec.check(0.99e-3).is_err());
            let longest = d.turbulence_length_scale / (20.0 * OperatingPoint::default().wind_speed);
            at_the_bound(name, longest, 1.01 * longest, |p, v| {
                p.turbulence_intensity = 0.1;
                p.turbulence_sample_period = v;
            });
        }
        "inertia_xx" => {
            states(&["no moment above the sum of the other two"]);
            // no moment above the sum of the other two.
            let (iyy, izz) = (d.inertia_yy, d.inertia_zz);
            assert!(Inertia::principal(iyy + izz, iyy, izz).is_ok());
            let refused = Inertia::principal(1.01 * (iyy + izz), iyy, izz)
                .expect_err("a moment above the sum of the other two is refused");
            assert_eq!(refused.name, "inertia_xx");
        }
        "solver_step" => {
            states(&[
                "refuse a step beyond the RK4 stability limit",
                "naming the largest allowed",
            ]);
            // integrator = rk4 refuses a step beyond the stability limit, naming the largest.
            let (mut p, op) = (Parameters::default(), OperatingPoint::default());
            rk4(&mut p);
            p.solver_step = 0.1;
            match build_simulation(&p, &op, 0.0) {
                Err(ModelError::Parameter(e)) => {
                    assert_eq!(e.name, "solver_step");
                    assert!(e.allowed.contains("<= "), "{}", e.allowed);
                }
                other => panic!("solver_step = 0.1 s with rk4: {:?}", other.err()),
            }
        }
        // "(paper: 2; converged: >= 8)": advice on convergence, not a bound of the validator.
        "galerkin_modes" => {}
        _ => panic!("the description of {name} states a bound that no check of this test covers"),
    }
}

/// Words that state a bound in a description.
const BOUND_WORDS: [&str; 7] = [
    "at least",
    "at most",
    "refuse",
    "must be",
    "no moment above",
    ">=",
    "<=",
];

#[test]
fn c193_every_bound_the_descriptions_state_is_the_validators() {
    let table = TetheredUav::variables();
    // The declared ranges are the validator's.
    for v in &table {
        let (
            VariableType::Real {
                min,
                max,
                min_exclusive,
                ..
            },
            Some(spec),
        ) = (&v.kind, param_spec(v.name))
        else {
            continue;
        };
        assert_eq!(
            (*min, *max, *min_exclusive),
            (spec.min, spec.max, spec.min_exclusive),
            "{}",
            v.name
        );
        if min.is_finite() {
            assert_eq!(
                spec.check(*min).is_ok(),
                !min_exclusive,
                "{} at min",
                v.name
            );
            assert!(
                spec.check(min - 1e-6 * min.abs().max(1.0)).is_err(),
                "{} below min",
                v.name
            );
        }
        if max.is_finite() {
            assert!(spec.check(*max).is_ok(), "{} at max", v.name);
            assert!(
                spec.check(max + 1e-6 * max.abs().max(1.0)).is_err(),
                "{} above max",
                v.name
            );
        }
    }
    // Every description that states a bound is checked.
    let mut checked = 0;
    for v in &table {
        if BOUND_WORDS.iter().any(|w| v.description.contains(w)) {
            check_stated_bound(v.name, &v.description);
            checked += 1;
        }
    }
    assert!(checked >= 8, "{checked} descriptions with a bound");
}
