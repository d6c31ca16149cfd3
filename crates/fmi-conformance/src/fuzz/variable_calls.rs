//! The calls that set and get variables and their derivatives, and the presets, each predicted
//! from the variable's declared type, causality, variability and range and the declared
//! capabilities.

use super::ops::{ValKind, ValSel};
use super::reference::{allowed, ok_or_error};
use super::rules::Preset;
use super::run::Run;
use super::subject::Subject;
use crate::checks::{State, VariableInfo};
use fmi_host::WARNING;
use fmi_shell::variables::{largest_input_rate, Causality};
use std::ffi::{c_char, CString};

/// The three base types of the set and get functions (selectors are Integers).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Base {
    Real,
    Integer,
    Boolean,
}

impl Base {
    fn of(v: &VariableInfo) -> Base {
        if v.is_real() {
            Base::Real
        } else if v.is_integer() {
            Base::Integer
        } else {
            Base::Boolean
        }
    }
    fn name(self) -> &'static str {
        match self {
            Base::Real => "Real",
            Base::Integer => "Integer",
            Base::Boolean => "Boolean",
        }
    }
}

fn is_real_with(causality: Causality) -> impl Fn(&VariableInfo) -> bool {
    move |v| v.is_real() && v.causality == causality
}

impl Run<'_> {
    /// One `fmi2Set<base>` call: OK exactly when the state allows setting and every value is legal
    /// for a settable variable of that type; then the reference takes the values.
    fn set(&mut self, base: Base, vrs: &[u32], values: &[(f64, bool)]) {
        let got = match base {
            Base::Real => {
                let v: Vec<f64> = values.iter().map(|v| v.0).collect();
                self.inst.set_real(vrs, &v)
            }
            Base::Integer => {
                let v: Vec<i32> = values.iter().map(|v| v.0 as i32).collect();
                self.inst.set_integer(vrs, &v)
            }
            Base::Boolean => {
                let v: Vec<i32> = values.iter().map(|v| v.0 as i32).collect();
                self.inst.set_boolean(vrs, &v)
            }
        };
        let name = base.name();
        let mut ok = allowed(&format!("fmi2Set{name}"), self.r.state)
            && vrs.iter().zip(values).all(|(vr, (x, _))| {
                self.subject
                    .var(*vr)
                    .is_some_and(|v| Base::of(v) == base && self.r.settable(v) && v.accepts(*x))
            });
        if let (true, Some(fixed)) = (ok, &self.r.warm_fixed) {
            // After a warm start a fixed parameter keeps the restored motion's value: another
            // one is refused at the set call, and changes nothing (docs/model.md §9.11).
            ok = vrs.iter().zip(values).all(|(vr, (x, _))| {
                fixed
                    .iter()
                    .find(|(f, _)| f == vr)
                    .map_or(true, |(_, was)| *was == Some(*x))
            });
        }
        if ok
            && !matches!(
                self.r.state,
                State::Instantiated | State::InitializationMode
            )
        {
            // The model takes the values one by one and checks each against those set so far
            // (a turned gust before the amplitude that would allow it is refused), so every
            // prefix of the call must be accepted, not only the whole.
            ok = (1..=vrs.len()).all(|k| {
                let mut after = self.r.clone();
                after.apply(&vrs[..k], &values[..k]);
                (self.subject.fut.fuzzing.accepts_while_running)(&after.configuration(self.subject))
            });
        }
        if ok {
            self.r.apply(vrs, values);
        }
        let shown: Vec<f64> = values.iter().map(|v| v.0).collect();
        self.expect(
            &format!("Set{name}({vrs:?}, {shown:?})"),
            got,
            ok_or_error(ok),
        );
    }

    pub(super) fn set_real(&mut self, list: &[(u16, ValSel)]) {
        let vrs: Vec<u32> = list.iter().map(|(s, _)| self.subject.pick_vr(*s)).collect();
        let values: Vec<(f64, bool)> = vrs
            .iter()
            .zip(list)
            .map(|(vr, (_, v))| self.subject.real_value(*vr, *v))
            .collect();
        self.set(Base::Real, &vrs, &values);
    }

    pub(super) fn set_integer(&mut self, list: &[(u16, ValSel)]) {
        let vrs: Vec<u32> = list.iter().map(|(s, _)| self.subject.pick_vr(*s)).collect();
        let values: Vec<(f64, bool)> = vrs
            .iter()
            .zip(list)
            .map(|(vr, (_, v))| {
                let (x, extreme) = self.subject.int_value(*vr, *v);
                (f64::from(x), extreme)
            })
            .collect();
        self.set(Base::Integer, &vrs, &values);
    }

    pub(super) fn set_boolean(&mut self, list: &[(u16, ValSel)]) {
        let vrs: Vec<u32> = list.iter().map(|(s, _)| self.subject.pick_vr(*s)).collect();
        let values: Vec<(f64, bool)> = list
            .iter()
            .map(|(_, v)| (f64::from(Subject::bool_value(*v)), false))
            .collect();
        self.set(Base::Boolean, &vrs, &values);
    }

    /// One `fmi2Get<base>` call: OK exactly when the state allows reading and every reference is
    /// a variable of that type whose value exists now; the values must be the tracked ones, the
    /// others finite (unless an extreme value was set), Booleans 0 or 1.
    fn get(&mut self, base: Base, list: &[u16]) {
        let vrs: Vec<u32> = list.iter().map(|s| self.subject.pick_vr(*s)).collect();
        let (got, values) = match base {
            Base::Real => self.inst.get_real(&vrs),
            Base::Integer => {
                let (s, v) = self.inst.get_integer(&vrs);
                (s, v.into_iter().map(f64::from).collect())
            }
            Base::Boolean => {
                let (s, v) = self.inst.get_boolean(&vrs);
                (s, v.into_iter().map(f64::from).collect())
            }
        };
        let name = base.name();
        let of_type = match base {
            Base::Real => VariableInfo::is_real,
            Base::Integer => VariableInfo::is_integer,
            Base::Boolean => VariableInfo::is_boolean,
        };
        let ok = allowed(&format!("fmi2Get{name}"), self.r.state)
            && self.r.readable(self.subject, &vrs, of_type);
        let provisional = ok
            && self.r.provisional_outputs(self.subject)
            && vrs.iter().any(|vr| {
                self.subject
                    .var(*vr)
                    .is_some_and(|v| !v.settable_before_init())
            });
        let want = if provisional {
            WARNING
        } else {
            ok_or_error(ok)
        };
        self.expect(&format!("Get{name}({vrs:?})"), got, want);
        if !ok {
            return;
        }
        if base == Base::Boolean && values.iter().any(|b| *b != 0.0 && *b != 1.0) {
            self.fail(format!("GetBoolean({vrs:?}) gave {values:?}"));
        }
        for (vr, x) in vrs.iter().zip(&values) {
            let v = self.subject.var(*vr).unwrap();
            if let Some(Some(want)) = self.r.values.get(vr) {
                // Compared as numbers: an input of -0.0 reads back as +0.0 after a step.
                if want != x {
                    self.fail(format!("{} = {x:e}, expected {want:e}", v.name));
                }
            } else if !v.settable_before_init() && !self.r.extreme && !x.is_finite() {
                self.fail(format!("{} = {x} is not finite", v.name));
            }
        }
    }

    pub(super) fn get_real(&mut self, list: &[u16]) {
        self.get(Base::Real, list);
    }

    pub(super) fn get_integer(&mut self, list: &[u16]) {
        self.get(Base::Integer, list);
    }

    pub(super) fn get_boolean(&mut self, list: &[u16]) {
        self.get(Base::Boolean, list);
    }

    /// `fmi2SetString`/`fmi2GetString`: no FMU of the shell has a String variable, so only an
    /// empty call succeeds.
    pub(super) fn string(&mut self, set: bool, list: &[u16]) {
        let vrs: Vec<u32> = list.iter().map(|s| self.subject.pick_vr(*s)).collect();
        let (inst, f) = (self.inst, &self.inst.fmu.f);
        let text = CString::new("%s%n").unwrap();
        let mut strings: Vec<*const c_char> = vec![text.as_ptr(); vrs.len()];
        // SAFETY: arrays of vrs.len() entries alive for the call.
        let got = unsafe {
            if set {
                (f.fmi2SetString)(inst.c, vrs.as_ptr(), vrs.len(), strings.as_ptr())
            } else {
                (f.fmi2GetString)(inst.c, vrs.as_ptr(), vrs.len(), strings.as_mut_ptr())
            }
        };
        let function = if set { "SetString" } else { "GetString" };
        let ok = allowed(&format!("fmi2{function}"), self.r.state) && vrs.is_empty();
        self.expect(&format!("{function}({vrs:?})"), got, ok_or_error(ok));
    }

    pub(super) fn input_derivatives(&mut self, list: &[(u16, i32, ValSel)]) {
        let vrs: Vec<u32> = list
            .iter()
            .map(|(s, _, _)| self.subject.pick_vr(*s))
            .collect();
        let orders: Vec<i32> = list.iter().map(|(_, o, _)| *o).collect();
        let values: Vec<f64> = list
            .iter()
            .map(|(_, _, v)| self.subject.number(*v))
            .collect();
        self.set_input_derivatives(&vrs, &orders, &values);
    }

    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) {
        let got = self.inst.set_input_derivatives(vrs, orders, values);
        let input = is_real_with(Causality::Input);
        let ok = self.subject.fut.capabilities.can_interpolate_inputs
            && allowed("fmi2SetRealInputDerivatives", self.r.state)
            && vrs.iter().zip(orders).zip(values).all(|((vr, o), x)| {
                self.subject.var(*vr).is_some_and(|v| {
                    let (min, max) = v.range();
                    input(v) && x.abs() <= largest_input_rate(min, max)
                }) && *o == 1
                    && x.is_finite()
            });
        if ok {
            for (vr, x) in vrs.iter().zip(values) {
                self.r.rates.insert(*vr, *x);
            }
        }
        self.expect(
            &format!("SetRealInputDerivatives({vrs:?}, {orders:?}, {values:?})"),
            got,
            ok_or_error(ok),
        );
    }

    pub(super) fn output_derivatives(&mut self, list: &[(u16, i32)]) {
        let vrs: Vec<u32> = list.iter().map(|(s, _)| self.subject.pick_vr(*s)).collect();
        let orders: Vec<i32> = list.iter().map(|(_, o)| *o).collect();
        let (got, values) = self.inst.output_derivatives(&vrs, &orders);
        let max = self.subject.fut.capabilities.max_output_derivative_order as i32;
        let output = is_real_with(Causality::Output);
        let ok = max > 0
            && allowed("fmi2GetRealOutputDerivatives", self.r.state)
            && vrs
                .iter()
                .zip(&orders)
                .all(|(vr, o)| self.subject.var(*vr).is_some_and(&output) && (1..=max).contains(o))
            && (vrs.is_empty() || self.r.outputs_available(self.subject));
        self.expect(
            &format!("GetRealOutputDerivatives({vrs:?}, {orders:?})"),
            got,
            ok_or_error(ok),
        );
        if ok && !self.r.extreme && values.iter().any(|x| !x.is_finite()) {
            self.fail(format!("output derivatives not finite: {values:?}"));
        }
    }

    pub(super) fn directional_derivative(
        &mut self,
        unknowns: &[u16],
        knowns: &[u16],
        seed: ValSel,
    ) {
        let u: Vec<u32> = unknowns.iter().map(|s| self.subject.pick_vr(*s)).collect();
        let k: Vec<u32> = knowns.iter().map(|s| self.subject.pick_vr(*s)).collect();
        let s = match seed.kind {
            ValKind::Valid => 1.0,
            _ => self.subject.number(seed),
        };
        let seeds = vec![s; k.len()];
        let (got, values) = self.inst.directional_derivative(&u, &k, &seeds);
        let is = |vr: &u32, c| self.subject.var(*vr).is_some_and(is_real_with(c));
        let ok = self
            .subject
            .fut
            .capabilities
            .provides_directional_derivative
            && allowed("fmi2GetDirectionalDerivative", self.r.state)
            && u.iter().all(|vr| is(vr, Causality::Output))
            && k.iter().all(|vr| is(vr, Causality::Input))
            && seeds.iter().all(|x| x.is_finite())
            && self.r.outputs_available(self.subject);
        self.expect(
            &format!("GetDirectionalDerivative({u:?}, {k:?}, {s})"),
            got,
            ok_or_error(ok),
        );
        if ok && !self.r.extreme && values.iter().any(|x| !x.is_finite()) {
            self.fail(format!("directional derivatives not finite: {values:?}"));
        }
    }

    /// One of the FMU's presets, through the ordinary calls (legal values, not extreme).
    pub(super) fn preset(&mut self, k: u8) {
        let presets = &self.subject.fut.fuzzing.presets;
        if presets.is_empty() {
            return;
        }
        match &presets[k as usize % presets.len()] {
            Preset::Values(settings) => {
                for base in [Base::Real, Base::Integer, Base::Boolean] {
                    let (vrs, values): (Vec<u32>, Vec<(f64, bool)>) = settings
                        .iter()
                        .filter(|(name, _)| Base::of(self.subject.fut.var(name)) == base)
                        .map(|(name, x)| (self.subject.vr_of(name), (*x, false)))
                        .unzip();
                    if !vrs.is_empty() {
                        self.set(base, &vrs, &values);
                    }
                }
            }
            Preset::InputDerivative(name, rate) => {
                self.set_input_derivatives(&[self.subject.vr_of(name)], &[1], &[*rate]);
            }
        }
    }
}
