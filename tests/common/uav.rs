//! Tethered-UAV specifics for the harness: value references by name, the GUID, and a configuration
//! the tether models available in this build can initialize.

use super::{Instance, OK};
use fmi_shell::variables::VariableType;
use fmi_shell::FmuModel;
use tether_model::{build_simulation, OperatingPoint, Parameters, TetherKind};
use tethered_uav_fmu::TetheredUav;

/// The FMU's GUID.
pub fn guid() -> &'static str {
    tethered_uav_fmu::guid()
}

/// The value reference of the variable `name`.
pub fn vr(name: &str) -> u32 {
    TetheredUav::variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// Value references of every Real output, in table order, with their names.
pub fn real_outputs() -> Vec<(u32, &'static str)> {
    TetheredUav::variables()
        .into_iter()
        .filter(|v| v.causality.as_str() == "output" && matches!(v.kind, VariableType::Real { .. }))
        .map(|v| (v.value_reference, v.name))
        .collect()
}

/// Value references of the inputs.
pub fn inputs() -> [u32; 7] {
    [
        vr("wind_speed"),
        vr("rotor_speed_1"),
        vr("rotor_speed_2"),
        vr("rotor_speed_3"),
        vr("rotor_speed_4"),
        vr("vertical_wind_speed"),
        vr("wind_direction"),
    ]
}

/// A configuration (parameter settings beyond the defaults, and inputs) that a tether model of this
/// build can initialize: the default lumped case, else the Galerkin model at 555 rad/s. `None`
/// while neither model is implemented yet.
#[derive(Debug, Clone)]
pub struct Case {
    pub params: Parameters,
    pub op: OperatingPoint,
}

pub fn runnable_case() -> Option<Case> {
    runnable_cases().into_iter().next()
}

/// The configurations the FMU tests run: the default lumped case and the Galerkin model at
/// 555 rad/s. Both tether models exist, so each must build: a case that does not is a failure,
/// never a skipped test.
pub fn runnable_cases() -> Vec<Case> {
    let lumped = Case {
        params: Parameters::default(),
        op: OperatingPoint::default(),
    };
    let galerkin = Case {
        params: Parameters {
            tether_model: TetherKind::Galerkin,
            ..Parameters::default()
        },
        op: OperatingPoint {
            wind_speed: 5.0,
            rotor_speeds: [555.0; 4],
            wind_direction: 0.0,
        },
    };
    let cases = vec![lumped, galerkin];
    for case in &cases {
        if let Err(e) = build_simulation(&case.params, &case.op, 0.0) {
            panic!(
                "test case {:?} does not build: {e}",
                case.params.tether_model
            );
        }
    }
    cases
}

/// The rigid-body UAV on the 3-D cable (docs/model.md §15–16) in a wind from 0.3 rad near 555 rad/s,
/// the tether at the centre of mass. The counter-clockwise pair 2 rad/s faster (a yaw moment,
/// 0.04 rad/s²) and rotor 1 another 0.1 rad/s (a little roll and pitch, 0.03 rad/s²): open loop
/// it turns slowly out of the wind, the air meets it from the side and its thrust axis leaves the
/// wind's plane (every wind component and `wind_direction` act on the outputs, and the body-y
/// drag V|V| is away from its kink at V = 0, where a finite difference is not its derivative).
/// A 50 m cable, so that the UAV's sideways motion reaches the anchor segment within the 2 s the
/// derivative test runs (the anchor force then depends on the wind direction too).
pub fn rigid_body_case() -> Case {
    Case {
        params: Parameters {
            uav_dynamics: tether_model::UavDynamics::RigidBody,
            cable_length: 50.0,
            ..Parameters::default()
        },
        op: OperatingPoint {
            wind_speed: 5.0,
            rotor_speeds: [556.1, 556.0, 554.0, 554.0],
            wind_direction: 0.3,
        },
    }
}

/// A legal configuration whose integration leaves the model's validity domain: the Galerkin model
/// at 555 rad/s in a 95 m/s headwind gust (gust_amplitude = -100 m/s over 20 s). Its cable strain
/// passes the Galerkin bound of 0.2 from about 5.5 s on (0.38 at 8 s), so a step from 0 to
/// [`DIVERGING_STEP`] is discarded. The excursion is transient, but the bound is checked along the
/// way (`model::VALIDITY_CHECK_INTERVAL`), so a longer step is discarded too. (A
/// solver step beyond RK4's stability limit, the old way to provoke this, is now refused at
/// initialization by both tether models.)
pub fn diverging_case() -> Case {
    let mut case = runnable_cases().pop().expect("the Galerkin case");
    assert_eq!(case.params.tether_model, TetherKind::Galerkin);
    case.params.gust_amplitude = -100.0;
    case.params.gust_period = 20.0;
    case
}

/// The communication step from 0 that [`diverging_case`] discards.
pub const DIVERGING_STEP: f64 = 8.0;

impl Case {
    /// Writes the case's parameters (those differing from the defaults) and inputs.
    pub fn apply<H: fmi_host::Host + ?Sized>(&self, inst: &H) {
        let defaults = Parameters::default();
        if self.params.tether_model != defaults.tether_model {
            assert_eq!(
                inst.set_integer(&[vr("tether_model")], &[self.params.tether_model as i32]),
                OK
            );
        }
        for spec in tether_model::PARAMETERS {
            let (v, d) = ((spec.get)(&self.params), (spec.get)(&defaults));
            if v != d && spec.name != "tether_model" {
                let r = vr(spec.name);
                let status = match spec.kind {
                    tether_model::ParamKind::Real { .. } => inst.set_real(&[r], &[v]),
                    tether_model::ParamKind::Boolean => inst.set_boolean(&[r], &[v as i32]),
                    _ => inst.set_integer(&[r], &[v as i32]),
                };
                assert_eq!(status, OK, "{}", spec.name);
            }
        }
        assert_eq!(inst.set_real(&inputs(), &input_values(&self.op)), OK);
    }

    /// Instantiates, applies the case and initializes at `start` (stop time `stop`).
    pub fn initialized(
        &self,
        fmu: &std::sync::Arc<super::Fmu>,
        name: &str,
        start: f64,
        stop: Option<f64>,
    ) -> Instance {
        let inst = Instance::new(fmu, name, guid());
        assert_eq!(inst.setup(start, stop), OK);
        self.apply(&inst);
        assert_eq!(inst.enter_init(), OK);
        assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
        inst
    }
}

/// The inputs of a case as the array the FMU takes.
pub fn input_values(op: &OperatingPoint) -> [f64; 7] {
    [
        op.wind_speed,
        op.rotor_speeds[0],
        op.rotor_speeds[1],
        op.rotor_speeds[2],
        op.rotor_speeds[3],
        0.0,
        op.wind_direction,
    ]
}

/// All Real outputs of an instance at its current point.
pub fn outputs_of(inst: &Instance) -> Vec<f64> {
    let vrs: Vec<u32> = real_outputs().iter().map(|(v, _)| *v).collect();
    let (status, values) = inst.get_real(&vrs);
    assert_eq!(status, OK, "{:?}", inst.take_log());
    values
}

/// The same Real outputs from the library's own [`tether_model::Outputs`].
pub fn library_outputs(o: &tether_model::Outputs) -> Vec<f64> {
    let all = tether_model::output_array(o);
    let names: Vec<&str> = real_outputs().iter().map(|(_, n)| *n).collect();
    tether_model::OUTPUTS
        .iter()
        .zip(all)
        .filter(|(spec, _)| names.contains(&spec.name))
        .map(|(_, v)| v)
        .collect()
}

/// Bitwise equality of two output vectors, naming the first difference.
pub fn assert_bits_equal(a: &[f64], b: &[f64], context: &str) {
    assert_eq!(a.len(), b.len());
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            x.to_bits() == y.to_bits(),
            "{context}: output {} differs: {x:e} vs {y:e}",
            real_outputs()[i].1
        );
    }
}
