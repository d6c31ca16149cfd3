//! The FMU's derivatives (module docs of [`super`]): the output derivatives from the model's own
//! state derivative, and the directional derivatives ∂outputs/∂inputs by a Richardson-extrapolated
//! central difference of the output map at the current state.

use super::TetheredUav;
use crate::variables::UavKey;
use fmi_shell::variables::key_error;
use tether_model::{Inputs, OUTPUTS, OUTPUT_COUNT};

impl TetheredUav {
    /// `fmi2GetRealOutputDerivatives` of one output: the model's own output derivative along
    /// ẋ = f(t, x, u) and the input rates ([`tether_model::Simulation::output_derivatives`]).
    pub(super) fn output_derivative_of(&mut self, key: UavKey) -> Result<f64, String> {
        let UavKey::Output(i) = key else {
            return Err(key_error(key, "output"));
        };
        let (sim, signal) = self.ensure_built()?;
        let derivative = sim.output_derivatives(&signal)[i];
        if derivative.is_finite() {
            return Ok(derivative);
        }
        // Unreachable with the shell's bound on input rates; refused rather than returned.
        Err(format!(
            "the derivative of {} is not finite ({derivative}) with the input rates {:?}: set smaller input derivatives",
            OUTPUTS[i].name,
            self.input_rates.to_array()
        ))
    }

    /// ∂outputs/∂inputs · seed at the current state: a Richardson-extrapolated central difference
    /// of the output map with the state held fixed (error O(h⁴), h = 10⁻³·max(1, |u|)).
    pub(super) fn directional(
        &mut self,
        unknowns: &[UavKey],
        knowns: &[UavKey],
        seed: &[f64],
        result: &mut [f64],
    ) -> Result<(), String> {
        let (_, signal) = self.ensure_built()?;
        let u0 = signal.at(signal.t0).to_array();
        let mut columns = Vec::with_capacity(knowns.len());
        for known in knowns {
            let UavKey::Input(j) = *known else {
                return Err(key_error(*known, "input"));
            };
            let h = 1e-3 * u0[j].abs().max(1.0);
            let mut central = |h: f64| -> Result<[f64; OUTPUT_COUNT], String> {
                let (mut up, mut um) = (u0, u0);
                up[j] += h;
                um[j] -= h;
                let yp = self.outputs_at(&Inputs::from_array(up))?;
                let ym = self.outputs_at(&Inputs::from_array(um))?;
                Ok(std::array::from_fn(|i| (yp[i] - ym[i]) / (2.0 * h)))
            };
            let coarse = central(h)?;
            let fine = central(0.5 * h)?;
            let column: [f64; OUTPUT_COUNT] =
                std::array::from_fn(|i| (4.0 * fine[i] - coarse[i]) / 3.0);
            columns.push(column);
        }
        for (out, unknown) in result.iter_mut().zip(unknowns) {
            let UavKey::Output(i) = *unknown else {
                return Err(key_error(*unknown, "output"));
            };
            *out = columns.iter().zip(seed).map(|(c, s)| c[i] * s).sum::<f64>();
        }
        Ok(())
    }
}
