//! The systems the build writes as `.ssp` (scripts/build-fmu.sh, the binary `write_ssp`).
//!
//! `TetheredUAVHeightHold.ssp`: the closed loop of [`closed_loop`](crate::closed_loop) (the UAV
//! held at its static height by `TetherController`), with the same connections and parameters:
//! - components `uav` (`resources/TetheredUAV.fmu`, `gust_start`) and `ctrl`
//!   (`resources/TetherController.fmu`, `controlled_variable` = 1 (height), `height_setpoint` and
//!   `tension_setpoint` = the static state at the controller's initial rotor speeds, which the
//!   closed loop reads in initialization mode and an SSP must carry as numbers: [`static_state`]);
//! - connections `uav.uav_y → ctrl.uav_height`, `uav.top_tension → ctrl.top_tension`,
//!   `ctrl.rotor_speed_i → uav.rotor_speed_i`;
//! - the UAV's positions `uav_x`, `uav_y` (and `uav_z` where the FMU has it) declared as outputs,
//!   so that every engine can record them by connector.
//!
//! `TetheredUAVSystem.ssp`: the rigid-body UAV held at its static position by FlightController
//! ([`flight_system`], the connections and the UAV parameters of [`crate::flight_hold`], the
//! setpoint computed by [`flight_static_state`]).

use super::{Component, Connection, Connector, ConnectorKind, Experiment, Parameter};
use super::{SystemDescription, Value};
use crate::participant::{Fmi, Participant};

/// The rotor-speed variables, the same names on the UAV (inputs) and the controllers (outputs).
pub const ROTORS: [&str; 4] = [
    "rotor_speed_1",
    "rotor_speed_2",
    "rotor_speed_3",
    "rotor_speed_4",
];

/// The UAV's static state at the controller's initial rotor speeds (the closed loop's setpoints).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticState {
    /// `uav_y` after initialization (m).
    pub uav_y: f64,
    /// `top_tension` after initialization (N).
    pub top_tension: f64,
}

/// Initializes `controller` and reads its rotor speeds, then initializes `uav` (with `gust_start`)
/// at those rotor speeds and reads `uav_y` and `top_tension`, in initialization mode: steps 4 and
/// 5 of [`closed_loop`](crate::closed_loop), so the setpoints are that scenario's, bit for bit.
pub fn static_state(
    uav: &Participant,
    controller: &Participant,
    gust_start: f64,
) -> Result<StaticState, String> {
    let (ud, cd) = (&uav.description, &controller.description);
    let c = Fmi::new(controller, "ctrl")?;
    c.check(c.instance.setup(0.0, None), "fmi2SetupExperiment")?;
    c.check(c.instance.enter_init(), "fmi2EnterInitializationMode")?;
    let rotor_vrs = |d: &crate::ModelDescription| -> Result<Vec<u32>, String> {
        ROTORS.iter().map(|r| d.vr(r)).collect()
    };
    let rotors = c.get(&rotor_vrs(cd)?, "fmi2GetReal(rotor speeds)")?;
    let u = Fmi::new(uav, "uav")?;
    u.set(
        &[ud.vr("gust_start")?],
        &[gust_start],
        "fmi2SetReal(gust_start)",
    )?;
    u.check(u.instance.setup(0.0, None), "fmi2SetupExperiment")?;
    u.check(u.instance.enter_init(), "fmi2EnterInitializationMode")?;
    u.set(&rotor_vrs(ud)?, &rotors, "fmi2SetReal(rotor speeds)")?;
    let y = u.get(
        &[ud.vr("uav_y")?, ud.vr("top_tension")?],
        "fmi2GetReal(uav_y, top_tension)",
    )?;
    Ok(StaticState {
        uav_y: y[0],
        top_tension: y[1],
    })
}

/// `TetheredUAVHeightHold`: see the module documentation. `uav_z`: whether the UAV FMU has the
/// output `uav_z` (declared as a connector only then).
pub fn height_hold(
    statics: StaticState,
    gust_start: f64,
    experiment: Experiment,
    uav_z: bool,
) -> SystemDescription {
    let output = |n: &str| Connector::real(n, ConnectorKind::Output);
    let input = |n: &str| Connector::real(n, ConnectorKind::Input);
    let mut uav_connectors = vec![output("uav_x"), output("uav_y")];
    if uav_z {
        uav_connectors.push(output("uav_z"));
    }
    uav_connectors.push(output("top_tension"));
    uav_connectors.extend(ROTORS.map(input));
    let mut ctrl_connectors = vec![input("uav_height"), input("top_tension")];
    ctrl_connectors.extend(ROTORS.map(output));
    let mut connections = vec![
        Connection::new(("uav", "uav_y"), ("ctrl", "uav_height")),
        Connection::new(("uav", "top_tension"), ("ctrl", "top_tension")),
    ];
    connections.extend(ROTORS.map(|r| Connection::new(("ctrl", r), ("uav", r))));
    SystemDescription {
        name: "TetheredUAVHeightHold".to_string(),
        description: Some(
            "The tethered UAV (point mass, lumped tether, the paper's gust) held at its static \
             height by TetherController"
                .to_string(),
        ),
        components: vec![
            Component {
                name: "uav".to_string(),
                source: "resources/TetheredUAV.fmu".to_string(),
                connectors: uav_connectors,
                parameters: vec![Parameter::new("gust_start", Value::Real(gust_start))],
            },
            Component {
                name: "ctrl".to_string(),
                source: "resources/TetherController.fmu".to_string(),
                connectors: ctrl_connectors,
                parameters: vec![
                    Parameter::new("controlled_variable", Value::Integer(1)),
                    Parameter::new("height_setpoint", Value::Real(statics.uav_y)),
                    Parameter::new("tension_setpoint", Value::Real(statics.top_tension)),
                ],
            },
        ],
        connections,
        experiment,
    }
}

/// The rigid body's static position and yaw (`TetheredUAVSystem`'s setpoints).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightStatics {
    /// `uav_x`, `uav_y`, `uav_z` after initialization (m).
    pub position: [f64; 3],
    /// `uav_yaw` after initialization (rad).
    pub yaw: f64,
}

/// The UAV parameters of `TetheredUAVSystem` (the 30 ms motors among them): the scenario's of
/// [`flight_hold::rigid_body_settings`](crate::flight_hold::rigid_body_settings) with `gust_start`.
fn flight_uav_parameters(gust_start: f64) -> Vec<Parameter> {
    let mut parameters: Vec<Parameter> = crate::flight_hold::RIGID_BODY_SETTINGS
        .iter()
        .map(|&(name, value)| match name {
            // enumerations, Integer-typed in the model description
            "uav_dynamics" | "rotor_model" => Parameter::new(name, Value::Integer(value as i32)),
            _ => Parameter::new(name, Value::Real(value)),
        })
        .collect();
    parameters.push(Parameter::new("gust_start", Value::Real(gust_start)));
    parameters
}

/// Initializes `controller` and reads its rotor speeds, then the rigid-body `uav` (its parameters
/// of `TetheredUAVSystem`) at those speeds, and reads its position and yaw in initialization mode:
/// steps 1–5 of [`flight_hold`](crate::flight_hold), so the setpoints are that scenario's.
pub fn flight_static_state(
    uav: &Participant,
    controller: &Participant,
    gust_start: f64,
) -> Result<FlightStatics, String> {
    let (ud, cd) = (&uav.description, &controller.description);
    let c = Fmi::new(controller, "ctrl")?;
    c.check(c.instance.setup(0.0, None), "fmi2SetupExperiment")?;
    c.check(c.instance.enter_init(), "fmi2EnterInitializationMode")?;
    let rotor_vrs = |d: &crate::ModelDescription| -> Result<Vec<u32>, String> {
        ROTORS.iter().map(|r| d.vr(r)).collect()
    };
    let rotors = c.get(&rotor_vrs(cd)?, "fmi2GetReal(rotor speeds)")?;
    let u = Fmi::new(uav, "uav")?;
    crate::closed_loop::apply_settings(&u, ud, &crate::flight_hold::rigid_body_settings(ud))?;
    u.set(
        &[ud.vr("gust_start")?],
        &[gust_start],
        "fmi2SetReal(gust_start)",
    )?;
    u.check(u.instance.setup(0.0, None), "fmi2SetupExperiment")?;
    u.check(u.instance.enter_init(), "fmi2EnterInitializationMode")?;
    u.set(&rotor_vrs(ud)?, &rotors, "fmi2SetReal(rotor speeds)")?;
    let y = u.get(
        &[
            ud.vr("uav_x")?,
            ud.vr("uav_y")?,
            ud.vr("uav_z")?,
            ud.vr("uav_yaw")?,
        ],
        "fmi2GetReal(uav_x, uav_y, uav_z, uav_yaw)",
    )?;
    Ok(FlightStatics {
        position: [y[0], y[1], y[2]],
        yaw: y[3],
    })
}

/// `TetheredUAVSystem`: the rigid-body TetheredUAV (`uav`, `uav_dynamics` = 2, the tether 0.1 m
/// below the centre of mass) held at its static position by FlightController (`ctrl`, its default
/// gains, the setpoint `statics`), connected name to name as
/// [`flight_hold`](crate::flight_hold) connects them: the thirteen measurements
/// ([`flight_hold::MEASUREMENTS`](crate::flight_hold::MEASUREMENTS)) from the UAV to the
/// controller, the four rotor speeds back.
pub fn flight_system(
    statics: FlightStatics,
    gust_start: f64,
    experiment: Experiment,
) -> SystemDescription {
    let measurements = crate::flight_hold::MEASUREMENTS;
    let output = |n: &str| Connector::real(n, ConnectorKind::Output);
    let input = |n: &str| Connector::real(n, ConnectorKind::Input);
    let mut uav_connectors: Vec<Connector> = measurements.iter().map(|m| output(m)).collect();
    uav_connectors.extend(ROTORS.map(input));
    let mut ctrl_connectors: Vec<Connector> = measurements.iter().map(|m| input(m)).collect();
    ctrl_connectors.extend(ROTORS.map(output));
    let mut connections: Vec<Connection> = measurements
        .iter()
        .map(|m| Connection::new(("uav", m), ("ctrl", m)))
        .collect();
    connections.extend(ROTORS.map(|r| Connection::new(("ctrl", r), ("uav", r))));
    let [x, y, z] = statics.position;
    SystemDescription {
        name: "TetheredUAVSystem".to_string(),
        description: Some(
            "The rigid-body tethered UAV (3-D lumped tether, the paper's gust) held at its static \
             position by FlightController"
                .to_string(),
        ),
        components: vec![
            Component {
                name: "uav".to_string(),
                source: "resources/TetheredUAV.fmu".to_string(),
                connectors: uav_connectors,
                parameters: flight_uav_parameters(gust_start),
            },
            Component {
                name: "ctrl".to_string(),
                source: "resources/FlightController.fmu".to_string(),
                connectors: ctrl_connectors,
                parameters: vec![
                    Parameter::new("setpoint_x", Value::Real(x)),
                    Parameter::new("setpoint_y", Value::Real(y)),
                    Parameter::new("setpoint_z", Value::Real(z)),
                    Parameter::new("setpoint_yaw", Value::Real(statics.yaw)),
                ],
            },
        ],
        connections,
        experiment,
    }
}
