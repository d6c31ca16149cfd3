//! The calls of the life cycle: experiment setup, initialization, stepping, termination, reset,
//! the status functions and debug logging, each predicted by the reference.

use super::ops::{CurrentSel, StartSel, StepSel, StopSel};
use super::reference::{allowed, ok_or_error, Reference};
use super::rules::StepOutcome;
use super::run::Run;
use super::subject::GRID_STEP;
use crate::checks::State;
use fmi_host::{DISCARD, ERROR, LAST_SUCCESSFUL_TIME, OK, TERMINATED, WARNING};
use fmi_shell::instance::TIME_TOLERANCE;
use std::ffi::{c_char, c_int};
use std::ptr::null;

impl Run<'_> {
    pub(super) fn setup(&mut self, start: StartSel, stop: StopSel) {
        let s = match start {
            StartSel::Zero => 0.0,
            StartSel::Positive => 2.5,
            StartSel::Negative => -3.0,
            StartSel::Large => 1e9,
            StartSel::Enormous => 1e300,
            StartSel::Nan => f64::NAN,
            StartSel::Inf => f64::INFINITY,
        };
        let e = match stop {
            StopSel::None => None,
            StopSel::After(k) => Some(s + f64::from(k) / 64.0),
            StopSel::BeforeStart => Some(s - 1.0),
            StopSel::Nan => Some(f64::NAN),
        };
        let got = self.inst.setup(s, e);
        let valid = s.is_finite() && e.map_or(true, |e| e.is_finite() && e >= s);
        let ok = allowed("fmi2SetupExperiment", self.r.state) && valid;
        if ok {
            self.r.start = s;
            self.r.stop = e;
            self.r.time = s;
            self.r.last_successful_time = s;
        }
        self.expect(
            &format!("SetupExperiment({s}, {e:?})"),
            got,
            ok_or_error(ok),
        );
    }

    pub(super) fn enter_init(&mut self) {
        let got = self.inst.enter_init();
        let ok = allowed("fmi2EnterInitializationMode", self.r.state);
        if ok {
            self.r.state = State::InitializationMode;
        }
        self.expect("EnterInitializationMode", got, ok_or_error(ok));
    }

    pub(super) fn exit_init(&mut self) {
        // fmi2Warning is a success with a notice (the model's warning about the initialized
        // configuration, e.g. the discretisation error of its static state).
        let got = match self.inst.exit_init() {
            WARNING => OK,
            other => other,
        };
        let legal = allowed("fmi2ExitInitializationMode", self.r.state);
        let ok = legal && self.r.exits_initialization(self.subject);
        if legal {
            self.r.warm_fixed = None;
        }
        if ok {
            self.r.state = State::StepComplete;
            self.r.time = self.r.start;
            self.r.last_successful_time = self.r.start;
        } else if legal {
            self.r.state = State::Error;
        }
        self.expect("ExitInitializationMode", got, ok_or_error(ok));
    }

    pub(super) fn terminate(&mut self) {
        let got = self.inst.terminate();
        let ok = allowed("fmi2Terminate", self.r.state);
        if ok {
            self.r.state = State::Terminated;
        }
        self.expect("Terminate", got, ok_or_error(ok));
    }

    pub(super) fn reset(&mut self) {
        let got = self.inst.reset();
        let ok = allowed("fmi2Reset", self.r.state);
        if ok {
            self.r = Reference::fresh(self.subject);
        }
        self.expect("Reset", got, ok_or_error(ok));
    }

    pub(super) fn cancel_step(&mut self) {
        let got = self.inst.cancel_step();
        let ok = allowed("fmi2CancelStep", self.r.state);
        self.expect("CancelStep", got, ok_or_error(ok));
    }

    pub(super) fn do_step(&mut self, current: CurrentSel, step: StepSel) {
        let now = self.r.time;
        let c = match current {
            CurrentSel::Exact => now,
            CurrentSel::Rounded => now + now.abs() * 1e-15,
            CurrentSel::Off => now + 1e-3 * now.abs().max(1.0),
            CurrentSel::Past => now - GRID_STEP * now.abs().max(1.0),
            CurrentSel::Nan => f64::NAN,
        };
        let h = match step {
            StepSel::Grid(k) => f64::from(k) * GRID_STEP,
            StepSel::Zero => 0.0,
            StepSel::Negative => -GRID_STEP,
            StepSel::Nan => f64::NAN,
            StepSel::Inf => f64::INFINITY,
            StepSel::Huge(i) => [1e12, 1e300, f64::MAX][i as usize % 3],
        };
        let outputs_before = (self.r.state == State::StepComplete)
            .then(|| self.inst.get_real(&self.subject.real_outputs));
        let got = self.inst.do_step(c, h);
        // FMI 2.0: the master's point must be the FMU's time (within the tolerance), the step
        // positive, the end not past a defined stop time; then the model decides.
        let tolerance = TIME_TOLERANCE * now.abs().max(h.abs()).max(1.0);
        let t_end = c + h;
        let well_formed = allowed("fmi2DoStep", self.r.state)
            && h.is_finite()
            && h > 0.0
            && c.is_finite()
            && (c - now).abs() <= tolerance
            && (self.r.stop).map_or(true, |stop| {
                t_end <= stop + TIME_TOLERANCE * stop.abs().max(1.0)
            });
        let outcome = if well_formed {
            (self.subject.fut.fuzzing.step)(&self.r.configuration(self.subject), t_end)
        } else {
            StepOutcome::Refused
        };
        let call = format!("DoStep({c:e}, {h:e})");
        if outcome == StepOutcome::OkOrDiscard && got == DISCARD {
            self.expect(&call, got, DISCARD);
            self.r.state = State::StepFailed;
            self.r.terminated = true;
            let after = self.inst.get_real(&self.subject.real_outputs);
            let before = outputs_before.unwrap();
            let same =
                |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(a, b)| a.to_bits() == b.to_bits());
            if after.0 != OK || !same(&after.1, &before.1) {
                self.fail(format!(
                    "a discarded step changed the outputs: {before:?} -> {after:?}"
                ));
            }
            self.trace
                .push("  (outputs of the last good point kept)".into());
            return;
        }
        let ok = outcome != StepOutcome::Refused;
        self.expect(&call, got, ok_or_error(ok));
        if ok {
            self.r.time = t_end;
            self.r.last_successful_time = t_end;
            for (vr, rate) in &self.r.rates {
                if *rate != 0.0 {
                    self.r.values.insert(*vr, None);
                }
            }
            let (s, out) = self.inst.get_real(&self.subject.real_outputs);
            self.inst.take_log();
            if s != OK || out.iter().any(|x| !x.is_finite()) {
                self.fail(format!("outputs after an OK step: {s} {out:?}"));
            }
        }
    }

    /// One of the five status functions; only `fmi2LastSuccessfulTime` and `fmi2Terminated` exist
    /// (steps are never asynchronous).
    pub(super) fn status(&mut self, which: u8, kind: i32) {
        let inst = self.inst;
        let f = &inst.fmu.f;
        let state = self.r.state;
        let (name, got, want) = match which {
            0 => {
                let mut v: c_int = -1;
                // SAFETY: one writable value.
                let s = unsafe { (f.fmi2GetStatus)(inst.c, kind, &mut v) };
                ("GetStatus", s, ERROR)
            }
            1 => {
                let (s, v) = inst.real_status(kind);
                let ok = allowed("fmi2GetRealStatus", state) && kind == LAST_SUCCESSFUL_TIME;
                let want = self.r.last_successful_time;
                if ok && v.to_bits() != want.to_bits() {
                    self.fail(format!("fmi2LastSuccessfulTime = {v}, expected {want}"));
                }
                ("GetRealStatus", s, ok_or_error(ok))
            }
            2 => {
                let mut v: c_int = -1;
                // SAFETY: one writable value.
                let s = unsafe { (f.fmi2GetIntegerStatus)(inst.c, kind, &mut v) };
                ("GetIntegerStatus", s, ERROR)
            }
            3 => {
                let (s, v) = inst.boolean_status(kind);
                let ok = allowed("fmi2GetBooleanStatus", state) && kind == TERMINATED;
                if ok && v != c_int::from(self.r.terminated) {
                    self.fail(format!(
                        "fmi2Terminated = {v}, expected {}",
                        self.r.terminated
                    ));
                }
                ("GetBooleanStatus", s, ok_or_error(ok))
            }
            _ => {
                let mut v: *const c_char = null();
                // SAFETY: one writable value.
                let s = unsafe { (f.fmi2GetStringStatus)(inst.c, kind, &mut v) };
                ("GetStringStatus", s, ERROR)
            }
        };
        self.expect(&format!("{name}({kind})"), got, want);
    }

    pub(super) fn debug_logging(&mut self, on: bool, categories: &[u8]) {
        const NAMES: [&str; 7] = [
            "logStatusError",
            "logStatusWarning",
            "logEvents",
            "logFmiCalls",
            "logAll",
            "logNoSuchCategory",
            "%s%n%s%n",
        ];
        let names: Vec<&str> = categories.iter().map(|c| NAMES[*c as usize % 7]).collect();
        let got = self.inst.set_debug_logging(on, &names);
        let ok = allowed("fmi2SetDebugLogging", self.r.state)
            && names.iter().all(|n| NAMES[..5].contains(n));
        self.expect(
            &format!("SetDebugLogging({on}, {names:?})"),
            got,
            ok_or_error(ok),
        );
    }
}
