//! The checks of a whole parameter set, and the setters by name.

use super::error::ParamError;
use super::fix::{Fix, Setting};
use super::table::{param_spec, PARAMETERS};
use super::{Parameters, RotorModel, TetherKind, UavDynamics, WindProfile};

impl Parameters {
    /// Checks every parameter against its range. Returns the first parameter out of range.
    pub fn validate(&self) -> Result<(), ParamError> {
        for spec in PARAMETERS {
            spec.check((spec.get)(self))?;
        }
        if self.wind_profile == WindProfile::Log
            && self.wind_roughness_length >= self.wind_reference_height
        {
            return Err(ParamError::new(
                "wind_roughness_length",
                self.wind_roughness_length,
                format!(
                    "< wind_reference_height = {} with the log law",
                    self.wind_reference_height
                ),
            )
            .with_fixes(vec![Fix::set(Setting::equal(
                "wind_profile",
                WindProfile::Power as i64 as f64,
            ))]));
        }
        self.validate_rotors()?;
        self.validate_gust_direction()
    }

    /// The planar models' refusal of a gust from another direction than the mean wind's
    /// (docs/model.md §15.5), the way they refuse a `wind_direction` (§17.1): the point mass lives
    /// in the plane of the mean wind, and a turned gust would need motion out of it. A gust of
    /// amplitude 0 has no direction. Checked at initialization and, as the gust parameters are
    /// tunable, on every change during the run.
    pub fn validate_gust_direction(&self) -> Result<(), ParamError> {
        if self.gust_direction == 0.0
            || self.gust_amplitude == 0.0
            || self.uav_dynamics == UavDynamics::RigidBody
        {
            return Ok(());
        }
        let mut rigid = vec![Setting::equal(
            "uav_dynamics",
            UavDynamics::RigidBody as i64 as f64,
        )];
        if self.tether_model == TetherKind::Galerkin {
            rigid.push(Setting::equal(
                "tether_model",
                TetherKind::Lumped as i64 as f64,
            ));
        }
        Err(ParamError::new(
            "gust_direction",
            self.gust_direction,
            "0 with uav_dynamics = point_mass (or gust_amplitude = 0): the paper's planar model \
             takes the gust along the mean wind in its x-y plane; a gust from another direction \
             needs the rigid body (uav_dynamics = 2) on the 3-D lumped tether"
                .into(),
        )
        .with_fixes(vec![
            Fix::set(Setting::equal("gust_direction", 0.0)),
            Fix::all(rigid),
            Fix::set(Setting::equal("gust_amplitude", 0.0)),
        ]))
    }

    /// The blade-element rotor's geometry as a whole (solidity below 1; the ranges of the table
    /// hold already) when `rotor_model` = blade_element, and the motor lag (docs/model.md §16.5):
    /// an acceleration limit needs a time constant.
    fn validate_rotors(&self) -> Result<(), ParamError> {
        if self.rotor_model == RotorModel::BladeElement {
            super::RotorGeometry::from_params(self)
                .validate()
                .map_err(|e| {
                    let default = param_spec(e.name).map(|s| (s.get)(&Parameters::default()));
                    let fixes = default
                        .map(|v| vec![Fix::set(Setting::equal(e.name, v))])
                        .unwrap_or_default();
                    e.with_fixes(fixes)
                })?;
        }
        // The motor lag (docs/model.md §16.5, §16.8) makes the four rotor speeds states of every
        // model; an acceleration limit without a lag has nothing to limit.
        let lagging = self.motor_time_constant > 0.0;
        if self.motor_max_acceleration != 0.0 && !lagging {
            return Err(ParamError::new(
                "motor_max_acceleration",
                self.motor_max_acceleration,
                "0 while motor_time_constant = 0 (an acceleration limit belongs to a motor that lags; \
                 with instantaneous motors the rotor speed inputs act at once)"
                    .into(),
            )
            .with_fixes(vec![
                Fix::set(Setting::equal("motor_max_acceleration", 0.0)),
                Fix::set(Setting::at_least("motor_time_constant", 0.03))
                    .because("(a 30 ms motor, as multirotor simulators use)"),
            ]));
        }
        Ok(())
    }

    /// Copies every parameter the table flags `tunable` from `from`, leaving the others as they are:
    /// what a model takes over when a tunable parameter changes during the simulation.
    pub fn copy_tunable_from(&mut self, from: &Parameters) {
        for spec in PARAMETERS.iter().filter(|s| s.tunable) {
            (spec.set)(self, (spec.get)(from));
        }
    }

    /// Sets a parameter by its name, checking the value.
    pub fn set_by_name(&mut self, name: &str, value: f64) -> Result<(), String> {
        let spec = param_spec(name).ok_or_else(|| format!("unknown parameter '{name}'"))?;
        spec.apply(self, value).map_err(|e| e.to_string())
    }
}
