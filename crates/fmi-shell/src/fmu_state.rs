//! FMU states: owned snapshots of an instance's [`Core`], and their portable serialization.
//!
//! The handle given to the master is the address of a boxed snapshot the instance keeps in its own
//! table; a handle is looked up there before use, so a foreign, stale or freed handle is refused
//! (never dereferenced), and every snapshot the master forgets is freed with the instance.
//!
//! A snapshot holds the serialized payload ([`Snapshot`]), not a clone of the instance: a clone
//! carries the integrator's and the kernels' workspaces, 4.25× the serialized size for a
//! 2000-segment cable, where the payload is the serialized size itself (docs/model.md §9.11).
//! Restoring reads the payload back with every check of `fmi2DeSerializeFMUstate`, and the
//! instance it builds continues bit for bit as the saved one would (the model's `deserialize`
//! contract, checked by the lifecycle conformance checks).

use crate::fmi2::types::{fmi2FMUstate, fmi2Status};
use crate::instance::{CallError, CallResult, Core, Instance};
use crate::machine_state::MachineState;
use crate::model_interface::FmuModel;
use crate::serialization::{frame, unframe, ByteReader, ByteWriter};

impl<M: FmuModel> Core<M> {
    /// The serialized payload: the shell's fields, then the model's.
    pub fn write(&self, out: &mut ByteWriter) {
        out.u8(self.state as u8);
        out.f64(self.start_time);
        out.bool(self.stop_time.is_some());
        out.f64(self.stop_time.unwrap_or(0.0));
        out.f64(self.time);
        out.f64(self.last_successful_time);
        out.bool(self.terminated);
        self.model.serialize(out);
    }

    /// Inverse of [`Core::write`], rejecting any inconsistent value.
    pub fn read(input: &mut ByteReader<'_>) -> Result<Self, String> {
        let state = input.u8()?;
        let state = MachineState::from_u8(state)
            .filter(|s| *s != MachineState::Fatal)
            .ok_or_else(|| format!("serialized FMU state corrupted: machine state {state}"))?;
        let start_time = input.finite_f64("start time")?;
        let has_stop = input.bool()?;
        let stop = input.finite_f64("stop time")?;
        let time = input.finite_f64("time")?;
        let last_successful_time = input.finite_f64("last successful time")?;
        let terminated = input.bool()?;
        let model = M::deserialize(input)?;
        Ok(Core {
            state,
            start_time,
            stop_time: has_stop.then_some(stop),
            time,
            last_successful_time,
            terminated,
            model,
        })
    }
}

/// One FMU state: the payload of [`Core::write`], exactly as long as it is (no spare capacity).
#[derive(Debug)]
pub struct Snapshot {
    payload: Vec<u8>,
}

impl Snapshot {
    /// The snapshot of `core`.
    fn of<M: FmuModel>(core: &Core<M>) -> Self {
        let mut out = ByteWriter::new();
        core.write(&mut out);
        let mut payload = out.into_bytes();
        payload.shrink_to_fit();
        Snapshot { payload }
    }

    /// The core it holds, rebuilt.
    fn core<M: FmuModel>(&self) -> Result<Core<M>, CallError> {
        let mut reader = ByteReader::new(&self.payload);
        let core = Core::read(&mut reader).map_err(CallError::error)?;
        reader.finish().map_err(CallError::error)?;
        Ok(core)
    }
}

impl<M: FmuModel> Instance<M> {
    fn snapshot(&self, handle: fmi2FMUstate) -> Result<&Snapshot, CallError> {
        self.snapshots
            .get(&(handle as usize))
            .map(|b| &**b)
            .ok_or_else(|| {
                CallError::error(format!(
                    "FMU state {handle:p} was not created by this instance or was already freed"
                ))
            })
    }

    /// Stores `core` in `*slot`: reuses the snapshot `*slot` names if it is one of ours, else
    /// allocates a new one.
    fn store(&mut self, slot: &mut fmi2FMUstate, snapshot: Snapshot) -> CallResult {
        if !slot.is_null() {
            let existing = self.snapshots.get_mut(&(*slot as usize)).ok_or_else(|| {
                CallError::error(format!(
                    "FMU state {:p} passed for reuse was not created by this instance",
                    *slot
                ))
            })?;
            **existing = snapshot;
            return Ok(fmi2Status::fmi2OK);
        }
        let mut boxed = Box::new(snapshot);
        let handle = &mut *boxed as *mut Snapshot as fmi2FMUstate;
        self.snapshots.insert(handle as usize, boxed);
        *slot = handle;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetFMUstate`.
    pub fn get_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> CallResult {
        let snapshot = Snapshot::of(&self.core);
        self.store(slot, snapshot)?;
        self.event(&format!(
            "FMU state saved at t = {} s ({} alive)",
            number_text::number(self.core.time),
            self.snapshots.len()
        ));
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetFMUstate`: the instance becomes the snapshot, machine state included, with one
    /// exception: in initialization mode, a snapshot taken after a completed step keeps the
    /// instance in initialization mode, with the snapshot's time as the start time, so that the
    /// `fmi2ExitInitializationMode` the master must call next is legal and continues from the
    /// snapshot (a warm start). A snapshot of a failed step, a terminated or an erroneous instance
    /// cannot be restored there (fmi2Error, nothing changes).
    pub fn set_fmu_state(&mut self, handle: fmi2FMUstate) -> CallResult {
        let mut core: Core<M> = self.snapshot(handle)?.core()?;
        // past initialization the structural parameters are fixed (FMI 3.0 §2.2.4): a state
        // deserialized from another configuration must not resize the arrays under the master
        if !matches!(
            self.core.state,
            MachineState::Instantiated
                | MachineState::InitializationMode
                | MachineState::ConfigurationMode
        ) {
            self.core
                .model
                .check_structural(&core.model)
                .map_err(|why| {
                    let function = match self.standard {
                        crate::instance::Standard::Fmi2 => "fmi2SetFMUstate",
                        crate::instance::Standard::Fmi3 => "fmi3SetFMUState",
                    };
                    CallError::error(format!(
                        "{function} refused in state '{}': {why}",
                        self.core.state.name()
                    ))
                })?;
        }
        let setup_snapshot = matches!(
            core.state,
            MachineState::Instantiated | MachineState::InitializationMode
        );
        if self.core.state == MachineState::InitializationMode && !setup_snapshot {
            if core.state != MachineState::StepComplete {
                return Err(CallError::error(format!(
                    "FMU state {handle:p} was saved in state '{}'; in initialization mode only a \
                     state saved before initialization or after a completed step can be \
                     restored (restore it after {}ExitInitializationMode)",
                    core.state.name(),
                    self.standard.prefix()
                )));
            }
            core.state = MachineState::InitializationMode;
            core.start_time = core.time;
        }
        self.core = core;
        self.event(&format!(
            "FMU state restored to t = {} s",
            number_text::number(self.core.time)
        ));
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2FreeFMUstate`: a NULL handle is a no-op; the slot is set to NULL.
    pub fn free_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> CallResult {
        if slot.is_null() {
            return Ok(fmi2Status::fmi2OK);
        }
        self.snapshot(*slot)?;
        self.snapshots.remove(&(*slot as usize));
        *slot = std::ptr::null_mut();
        Ok(fmi2Status::fmi2OK)
    }

    /// The framed bytes of a snapshot.
    pub fn serialized(&self, handle: fmi2FMUstate) -> Result<Vec<u8>, CallError> {
        let snapshot = self.snapshot(handle)?;
        Ok(frame(&self.description.guid, &snapshot.payload))
    }

    /// `fmi2DeSerializeFMUstate`: checks header, version, GUID, length and checksum, then every
    /// value, before a snapshot is created.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut fmi2FMUstate) -> CallResult {
        let payload = unframe(&self.description.guid, bytes).map_err(CallError::error)?;
        let mut reader = ByteReader::new(payload);
        Core::<M>::read(&mut reader).map_err(CallError::error)?;
        reader.finish().map_err(CallError::error)?;
        let mut payload = payload.to_vec();
        payload.shrink_to_fit();
        self.store(slot, Snapshot { payload })
    }
}
