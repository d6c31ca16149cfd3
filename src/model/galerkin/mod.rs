//! PLACEHOLDER: replaced by the real model.

use super::params::{OperatingPoint, Parameters};
use super::system::{Inputs, ModelError, Outputs, StaticSummary, TetherSystem};

/// Placeholder.
#[derive(Debug, Clone)]
pub struct GalerkinSystem {
    params: Parameters,
    statics: StaticSummary,
}

impl GalerkinSystem {
    /// Placeholder: always fails.
    pub fn new(params: &Parameters, _op: &OperatingPoint) -> Result<Self, ModelError> {
        let _ = Self {
            params: params.clone(),
            statics: StaticSummary::default(),
        };
        Err(ModelError::NoEquilibrium(
            "galerkin model not implemented yet".into(),
        ))
    }
}

impl TetherSystem for GalerkinSystem {
    fn state_len(&self) -> usize {
        0
    }
    fn initial_state(&self, _x: &mut [f64]) {}
    fn derivative(&mut self, _t: f64, _x: &[f64], _u: &Inputs, _dx: &mut [f64]) {}
    fn outputs(&mut self, _t: f64, _x: &[f64], _u: &Inputs) -> Outputs {
        Outputs::default()
    }
    fn statics(&self) -> &StaticSummary {
        &self.statics
    }
    fn parameters(&self) -> &Parameters {
        &self.params
    }
    fn set_tunable(&mut self, p: &Parameters) {
        self.params = p.clone();
    }
    fn check_state(&self, _t: f64, _x: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }
    fn cable_position(&self, _x: &[f64], _s: f64) -> [f64; 2] {
        [0.0; 2]
    }
    fn cable_displacement(&self, _x: &[f64], _s: f64) -> [f64; 2] {
        [0.0; 2]
    }
}
