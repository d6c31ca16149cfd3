//! Position hold of the rigid-body `TetheredUAV` (`uav_dynamics` = 2) by `FlightController`
//! (issue 27, docs/flight-control.md §4): the UAV holds its static position through the paper's
//! gust, its tether attached below its centre of mass, its motors lagging.
//!
//! # Algorithm
//!
//! Connections, name to name (docs/vehicle-interface.md): the UAV's `uav_x`, `uav_y`, `uav_z`,
//! `uav_vx`, `uav_vy`, `uav_vz`, `uav_qw` … `uav_qz`, `uav_roll_rate`, `uav_pitch_rate`,
//! `uav_yaw_rate` → the controller's inputs of the same names; the controller's
//! `rotor_speed_1..4` → the UAV's.
//!
//! Initialization (as [`crate::closed_loop`]):
//! 1. instantiate both; set the UAV variables given by the caller (the scenario's are
//!    [`rigid_body_settings`]) and the controller parameters given by the caller;
//! 2. `fmi2SetupExperiment(start, stop)` and `fmi2EnterInitializationMode` on both;
//! 3. set `UAV.gust_start`;
//! 4. still in initialization mode: read `C.rotor_speed_1..4` (its `initial_rotor_speed`) and set
//!    them as the UAV's, then read the UAV's connected outputs (its static state at those speeds)
//!    and set them as the controller's inputs;
//! 5. the setpoint: `C.setpoint_x/y/z` = the static `uav_x/y/z`, `C.setpoint_yaw` = the static
//!    yaw (`uav_yaw`); with [`FlightScenario::feedforward`], `C.force_feedforward_x/y/z` = the
//!    static cable force on the UAV (`top_tension_x/y/z`), the pull the controller would
//!    otherwise have to learn with its integrators;
//! 6. `fmi2ExitInitializationMode` on both.
//!
//! Stepping: fixed step h, Jacobi ([`crate::system::Exchange`]), t_k = start + k·h from k: read
//! every connected output at t_k, set every connected input, `fmi2DoStep(t_k, h)` on both; a row
//! of results at every t_k.

mod results;

pub use results::{FlightRow, FlightRun};

use crate::closed_loop::apply_settings;
use crate::model_description::ModelDescription;
use crate::participant::{Fmi, Participant, Setting};
use crate::system::{Connection, System};

/// The UAV's outputs that the controller reads, by the same names.
pub const MEASUREMENTS: [&str; 13] = [
    "uav_x",
    "uav_y",
    "uav_z",
    "uav_vx",
    "uav_vy",
    "uav_vz",
    "uav_qw",
    "uav_qx",
    "uav_qy",
    "uav_qz",
    "uav_roll_rate",
    "uav_pitch_rate",
    "uav_yaw_rate",
];

/// The rotor speeds, the controller's outputs and the UAV's inputs.
pub const ROTORS: [&str; 4] = [
    "rotor_speed_1",
    "rotor_speed_2",
    "rotor_speed_3",
    "rotor_speed_4",
];

const UAV: usize = 0;
const CONTROLLER: usize = 1;

/// The experiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightScenario {
    /// Start and stop time (s).
    pub start: f64,
    pub stop: f64,
    /// Communication step h (s).
    pub step: f64,
    /// The UAV's `gust_start` (s).
    pub gust_start: f64,
    /// Whether the controller is given the static cable force as its feed-forward (step 5).
    pub feedforward: bool,
}

/// The UAV of the scenario (issue 27): the rigid body (`uav_dynamics` = 2), its tether attached
/// 0.1 m below the centre of mass (`tether_attachment_offset_z`, body FRD, +z down), blade-element
/// rotors (`rotor_model` = 2, docs/model.md §16: the thrust sees the inflow, so a vertical gust
/// acts with the sign a real rotor gives it) and motors with a 30 ms lag (`motor_time_constant`,
/// §16.5), as multirotor simulators model them. `uav_dynamics` and `rotor_model` are enumerations
/// (Integer-typed); `TetheredUAVSystem.ssp` carries the same set.
pub const RIGID_BODY_SETTINGS: [(&str, f64); 4] = [
    ("uav_dynamics", 2.0),
    ("tether_attachment_offset_z", 0.1),
    ("rotor_model", 2.0),
    ("motor_time_constant", 0.03),
];

/// [`RIGID_BODY_SETTINGS`] as settings.
pub fn rigid_body_settings(_uav: &ModelDescription) -> Vec<Setting> {
    RIGID_BODY_SETTINGS
        .into_iter()
        .map(|(name, value)| Setting {
            name: name.to_string(),
            value,
        })
        .collect()
}

/// The connections of the module documentation.
pub fn connections() -> Vec<Connection> {
    let mut c: Vec<Connection> = MEASUREMENTS
        .iter()
        .map(|m| Connection::new((UAV, m), (CONTROLLER, m)))
        .collect();
    c.extend(ROTORS.map(|r| Connection::new((CONTROLLER, r), (UAV, r))));
    c
}

fn vrs<const N: usize>(d: &ModelDescription, names: [&str; N]) -> Result<[u32; N], String> {
    let mut out = [0; N];
    for (o, n) in out.iter_mut().zip(names) {
        *o = d.vr(n)?;
    }
    Ok(out)
}

/// Runs the scenario (module documentation) with `uav_settings` on the UAV (the scenario's are
/// [`rigid_body_settings`]).
pub fn run(
    uav: &Participant,
    uav_settings: &[Setting],
    controller: &Participant,
    controller_parameters: &[Setting],
    scenario: &FlightScenario,
) -> Result<FlightRun, String> {
    let n = crate::closed_loop::Scenario {
        start: scenario.start,
        stop: scenario.stop,
        step: scenario.step,
        gust_start: scenario.gust_start,
        hold: crate::closed_loop::Hold::Height,
    }
    .steps()?;
    let (start, h) = (scenario.start, scenario.step);
    let (ud, cd) = (&uav.description, &controller.description);
    let position = vrs(ud, ["uav_x", "uav_y", "uav_z"])?;
    let measured = vrs(ud, MEASUREMENTS)?;
    let uav_rotors = vrs(ud, ROTORS)?;
    let static_yaw = ud.vr("uav_yaw")?;
    let pull = vrs(ud, ["top_tension_x", "top_tension_y", "top_tension_z"])?;
    let tension = ud.vr("top_tension")?;
    let inputs = vrs(cd, MEASUREMENTS)?;
    let setpoint_vrs = vrs(
        cd,
        ["setpoint_x", "setpoint_y", "setpoint_z", "setpoint_yaw"],
    )?;
    let feedforward = vrs(
        cd,
        [
            "force_feedforward_x",
            "force_feedforward_y",
            "force_feedforward_z",
        ],
    )?;
    let outputs = vrs(cd, ROTORS)?;
    let saturated = cd.vr("saturated")?;
    let limits = vrs(cd, ["rotor_speed_min", "rotor_speed_max"])?;

    let system = System {
        participants: vec![uav, controller],
        connections: connections(),
    };
    let exchange = system.exchange()?;
    let u = Fmi::new(uav, "uav")?;
    apply_settings(&u, ud, uav_settings)?;
    let c = Fmi::new(controller, "flight controller")?;
    apply_settings(&c, cd, controller_parameters)?;

    for f in [&u, &c] {
        f.check(
            f.instance.setup(start, Some(scenario.stop)),
            "fmi2SetupExperiment",
        )?;
    }
    for f in [&u, &c] {
        f.check(f.instance.enter_init(), "fmi2EnterInitializationMode")?;
    }
    u.set(
        &[ud.vr("gust_start")?],
        &[scenario.gust_start],
        "fmi2SetReal(gust_start)",
    )?;
    let rotors = c.get(&outputs, "fmi2GetReal(rotor speeds)")?;
    u.set(&uav_rotors, &rotors, "fmi2SetReal(rotor speeds)")?;
    let y = u.get(&measured, "fmi2GetReal(measurements)")?;
    c.set(&inputs, &y, "fmi2SetReal(measurements)")?;
    let yaw = u.get(&[static_yaw], "fmi2GetReal(uav_yaw)")?[0];
    let setpoint = [y[0], y[1], y[2]];
    c.set(
        &setpoint_vrs,
        &[setpoint[0], setpoint[1], setpoint[2], yaw],
        "fmi2SetReal(setpoints)",
    )?;
    let static_pull = u.get(&pull, "fmi2GetReal(top_tension_x, _y, _z)")?;
    if scenario.feedforward {
        c.set(&feedforward, &static_pull, "fmi2SetReal(force_feedforward)")?;
    }
    let limits = c.get(&limits, "fmi2GetReal(rotor limits)")?;
    for f in [&u, &c] {
        f.check(f.instance.exit_init(), "fmi2ExitInitializationMode")?;
    }

    let instances = [&u, &c];
    let mut rows = Vec::with_capacity(n as usize + 1);
    for k in 0..=n {
        let time = start + k as f64 * h;
        let p = u.get(&position, "fmi2GetReal(position)")?;
        let w = c.get(&outputs, "fmi2GetReal(rotor speeds)")?;
        let (s, sat) = c.instance.get_boolean(&[saturated]);
        c.check(s, "fmi2GetBoolean(saturated)")?;
        exchange.run(&instances)?;
        let top_tension = u.get(&[tension], "fmi2GetReal(top_tension)")?[0];
        rows.push(FlightRow {
            time,
            position: [p[0], p[1], p[2]],
            rotor_speeds: [w[0], w[1], w[2], w[3]],
            saturated: sat[0] != 0,
            top_tension,
        });
        if k == n {
            break;
        }
        for f in instances {
            f.check(f.instance.do_step(time, h), &format!("fmi2DoStep({time})"))?;
        }
    }
    for f in instances {
        f.check(f.instance.terminate(), "fmi2Terminate")?;
    }
    Ok(FlightRun {
        setpoint,
        static_pull: [static_pull[0], static_pull[1], static_pull[2]],
        rotor_limits: [limits[0], limits[1]],
        step: h,
        rows,
    })
}
