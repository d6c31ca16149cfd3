//! The FMU state of a tethered-UAV instance, serialized (`fmi2SerializeFMUstate`) and read back.

use super::{check_inputs, TetheredUav};
use crate::variables_fmi3::MAX_CABLE_POINTS;
use fmi_shell::serialization::{ByteReader, ByteWriter};
use tether_model::rotor::RotorEvents;
use tether_model::{build_simulation, Inputs, OperatingPoint, Parameters, PARAMETERS};

impl TetheredUav {
    /// Layout (little-endian, after the shell's header and fields): u32 parameter count, one f64 per
    /// [`PARAMETERS`] entry; the f64 inputs ([`Inputs::COUNT`]); their f64 derivatives; f64 start
    /// time; bool initialized; bool initializing; bool has-simulation, and if so: 6 f64
    /// operating point (wind, 4 rotor speeds, wind direction) of the static
    /// equilibrium, f64 time, u64 state length and the f64 state, u64 length and the f64 integrator
    /// state ([`TetherSimulation::integrator_state`]: step size, error memory, Jacobian); then u64
    /// `cable_points` (FMI 3.0's structural parameter); u8 the rotor conditions reported so far
    /// ([`RotorEvents::bits`], so a restored state reports what the run had not). Deserialization recomputes the static
    /// equilibrium from the parameters and operating point and then sets the state, checking every
    /// value. The turbulence (docs/model.md §14.3) is a pure function of its seed, the parameters
    /// and the time, all of which are here: the restored instance regenerates the same wind from
    /// them.
    pub(super) fn write_state(&self, out: &mut ByteWriter) {
        out.u32(PARAMETERS.len() as u32);
        for spec in PARAMETERS {
            out.f64((spec.get)(&self.params));
        }
        for v in self.inputs.to_array() {
            out.f64(v);
        }
        for v in self.input_rates.to_array() {
            out.f64(v);
        }
        out.f64(self.start_time);
        out.bool(self.initialized);
        out.bool(self.initializing);
        out.bool(self.simulation.is_some());
        if let Some((sim, op)) = &self.simulation {
            out.f64(op.wind_speed);
            for v in op.rotor_speeds {
                out.f64(v);
            }
            out.f64(op.wind_direction);
            out.f64(sim.time());
            out.f64_slice(sim.state());
            out.f64_slice(&sim.integrator_state());
        }
        out.u64(self.cable_points);
        out.u8(self.rotor_events.bits());
    }

    /// The inverse of [`TetheredUav::write_state`], checking every value.
    pub(super) fn read_state(input: &mut ByteReader<'_>) -> Result<Self, String> {
        let count = input.u32()? as usize;
        if count != PARAMETERS.len() {
            return Err(format!(
                "serialized FMU state has {count} parameters, this FMU has {}",
                PARAMETERS.len()
            ));
        }
        let mut params = Parameters::default();
        for spec in PARAMETERS {
            let v = input.f64()?;
            spec.apply(&mut params, v)
                .map_err(|e| format!("serialized FMU state corrupted: {e}"))?;
        }
        let mut read_inputs = |what: &str| -> Result<[f64; Inputs::COUNT], String> {
            let mut a = [0.0; Inputs::COUNT];
            for x in &mut a {
                *x = input.finite_f64(what)?;
            }
            Ok(a)
        };
        let inputs = Inputs::from_array(read_inputs("input")?);
        check_inputs(&inputs).map_err(|e| format!("serialized FMU state corrupted: {e}"))?;
        let input_rates = Inputs::from_array(read_inputs("input derivative")?);
        let start_time = input.finite_f64("start time")?;
        let initialized = input.bool()?;
        let initializing = input.bool()?;
        let simulation = if input.bool()? {
            let mut op = [0.0; 6];
            for x in &mut op {
                *x = input.finite_f64("operating point")?;
            }
            let op = OperatingPoint {
                wind_speed: op[0],
                rotor_speeds: [op[1], op[2], op[3], op[4]],
                wind_direction: op[5],
            };
            let time = input.finite_f64("time")?;
            let state = input.f64_vec()?;
            let mut sim = build_simulation(&params, &op, start_time)
                .map_err(|e| format!("serialized FMU state: {e}"))?;
            sim.set_state(time, &state)
                .map_err(|e| format!("serialized FMU state: {e}"))?;
            let integrator = input.f64_vec()?;
            sim.set_integrator_state(&integrator)
                .map_err(|e| format!("serialized FMU state: {e}"))?;
            Some((sim, op))
        } else {
            None
        };
        let cable_points = input.u64()?;
        if !(2..=MAX_CABLE_POINTS).contains(&cable_points) {
            return Err(format!(
                "serialized FMU state corrupted: cable_points = {cable_points}"
            ));
        }
        if initialized && simulation.is_none() {
            return Err("serialized FMU state corrupted: initialized without a simulation".into());
        }
        let rotor_events = input.u8()?;
        Ok(TetheredUav {
            params,
            inputs,
            input_rates,
            start_time,
            initialized,
            initializing,
            simulation,
            outputs: None,
            cable_points,
            warning: None,
            rotor_events: RotorEvents::from_bits(rotor_events),
            reports: Vec::new(),
        })
    }
}
