//! Instance life cycles: reset, FMU states (save, restore, serialize, deserialize, forged
//! handles), instances that failed, and instances on several threads. Each check runs on either
//! front ([`Front`]: FMI 2.0 or FMI 3.0), where the two standards agree.

use super::values::{get_value, set_value};
use super::{FmuUnderTest, VariableInfo};
use fmi_host::{Front, Host, ERROR, OK};
use std::ffi::c_void;
use std::ptr::null_mut;
use std::sync::Arc;

/// The serialized current state of an instance (the snapshot is freed again).
pub fn serialized_now<H: Host>(inst: &H) -> Vec<u8> {
    let mut s: *mut c_void = null_mut();
    assert_eq!(inst.get_fmu_state(&mut s), OK);
    let (status, bytes) = inst.serialize(s);
    assert_eq!(status, OK);
    assert_eq!(inst.free_fmu_state(&mut s), OK);
    bytes
}

/// A new instance of `fut` restored from serialized bytes.
pub fn restored<F: Front>(
    fut: &FmuUnderTest,
    fmu: &Arc<F>,
    name: &str,
    bytes: &[u8],
) -> F::Instance {
    let inst = fut.instance(fmu, name);
    let mut s: *mut c_void = null_mut();
    assert_eq!(inst.deserialize(bytes, &mut s), OK, "{:?}", inst.take_log());
    assert_eq!(inst.set_fmu_state(s), OK);
    inst
}

fn settable_with_other(fut: &FmuUnderTest) -> impl Iterator<Item = (&VariableInfo, f64)> {
    fut.variables
        .iter()
        .filter(|v| v.settable_before_init())
        .filter_map(|v| v.other_value().map(|o| (v, o)))
}

/// Reset after changing every settable variable (and the experiment) brings back an instantiated
/// instance with every start value; a run after reset (from changed inputs and tunable
/// parameters) equals a fresh instance's run bit for bit.
pub fn reset_returns_to_the_start_values_and_reruns_identically<F: Front>(fut: &FmuUnderTest) {
    let fmu = fut.load_front::<F>();
    let inst = fut.instance(&fmu, "reset");
    assert_eq!(inst.enter_init_at(3.0, Some(10.0)), OK);
    let mut changed = 0;
    for (v, other) in settable_with_other(fut) {
        assert_eq!(set_value(&inst, v, other), OK, "{}", v.name);
        changed += 1;
    }
    assert!(changed > 0);
    assert_eq!(inst.reset(), OK);
    let probe = settable_with_other(fut).next().unwrap().0;
    assert_eq!(
        get_value(&inst, probe).0,
        ERROR,
        "instantiated again: no getters"
    );
    assert_eq!(inst.enter_init(), OK);
    for v in fut.variables.iter().filter(|v| v.settable_before_init()) {
        if let Some(start) = v.start() {
            assert_eq!(get_value(&inst, v), (OK, start), "{} after reset", v.name);
        }
    }
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());

    let fresh = fut.run(&fut.initialized(&fmu, "fresh"), 10);
    let reused = fut.initialized(&fmu, "reused");
    fut.set_inputs(&reused, 3);
    for v in fut.variables.iter().filter(|v| {
        v.causality == fmi_shell::variables::Causality::Parameter
            && v.variability == fmi_shell::variables::Variability::Tunable
            && !fut.held_inputs.contains(&v.name.as_str())
    }) {
        if let Some(other) = v.other_value() {
            assert_eq!(set_value(&reused, v, other), OK, "tunable {}", v.name);
        }
    }
    fut.run(&reused, 5);
    assert_eq!(reused.reset(), OK);
    assert_eq!(reused.enter_init_at(0.0, None), OK);
    assert_eq!(reused.exit_init(), OK);
    assert_eq!(fut.run(&reused, 10), fresh);
}

/// FMU states taken before initialization bring back values and the machine state, in the same
/// instance (one of many snapshots) and, serialized, in another.
pub fn fmu_states_before_initialization_save_restore_and_serialize<F: Front>(fut: &FmuUnderTest) {
    let fmu = fut.load_front::<F>();
    let (v, other) = settable_with_other(fut)
        .find(|(v, _)| v.is_real())
        .expect("a settable Real");
    let start = v.start().unwrap();
    let vr = [v.value_reference];
    let a = fut.instance(&fmu, "a");
    assert_eq!(a.set_real(&vr, &[other]), OK);
    let mut saved: *mut c_void = null_mut();
    assert_eq!(a.get_fmu_state(&mut saved), OK);
    assert!(!saved.is_null());
    let value = |i: usize| start + (other - start) * (i + 1) as f64 / 21.0;
    let mut many: Vec<*mut c_void> = Vec::new();
    for i in 0..20 {
        assert_eq!(a.set_real(&vr, &[value(i)]), OK);
        let mut s = null_mut();
        assert_eq!(a.get_fmu_state(&mut s), OK);
        many.push(s);
    }
    assert_eq!(a.set_fmu_state(many[5]), OK);
    assert_eq!(a.enter_init(), OK);
    assert_eq!(a.get_real(&vr), (OK, vec![value(5)]));
    assert_eq!(a.set_fmu_state(saved), OK);
    assert_eq!(
        a.enter_init(),
        OK,
        "the snapshot's machine state (instantiated) came back"
    );
    assert_eq!(a.get_real(&vr), (OK, vec![other]));

    let (status, bytes) = a.serialize(saved);
    assert_eq!(status, OK);
    // The frame both fronts share (docs/model.md §12); each front refuses the other's.
    assert_eq!(&bytes[..8], b"FMI2STAT");
    let b = fut.instance(&fmu, "b");
    let mut restored = null_mut();
    assert_eq!(b.deserialize(&bytes, &mut restored), OK);
    assert_eq!(b.set_fmu_state(restored), OK);
    assert_eq!(b.enter_init(), OK);
    assert_eq!(b.get_real(&vr), (OK, vec![other]));
    assert_eq!(a.free_fmu_state(&mut saved), OK);
    // `many` and `restored` are freed with their instances.
}

/// After steps: a saved state restored in the same instance, and serialized into a fresh instance
/// that was never initialized, continues bit for bit, down to the serialized state at the end; a
/// reused handle is overwritten in place.
pub fn fmu_states_after_steps_continue_bit_for_bit_across_instances<F: Front>(fut: &FmuUnderTest) {
    let fmu = fut.load_front::<F>();
    let a = fut.initialized(&fmu, "a");
    fut.set_inputs(&a, 2);
    fut.run(&a, 10);
    let mut saved: *mut c_void = null_mut();
    assert_eq!(a.get_fmu_state(&mut saved), OK);
    let (status, bytes) = a.serialize(saved);
    assert_eq!(status, OK);
    let uninterrupted = fut.run(&a, 10);
    let final_state = serialized_now(&a);
    assert_eq!(a.set_fmu_state(saved), OK);
    assert_eq!(
        fut.run(&a, 10),
        uninterrupted,
        "restored in the same instance"
    );
    let b = restored(fut, &fmu, "b", &bytes);
    assert_eq!(fut.run(&b, 10), uninterrupted, "deserialized in another");
    assert!(
        serialized_now(&b) == final_state,
        "the final serialized state differs"
    );
    let mut reuse = saved;
    assert_eq!(a.get_fmu_state(&mut reuse), OK);
    assert_eq!(reuse, saved, "a reused handle is overwritten in place");
    assert_eq!(a.free_fmu_state(&mut saved), OK);
}

/// Truncated, corrupted and foreign buffers are refused; a handle of another instance, or a freed
/// one, is refused, never dereferenced.
pub fn corrupted_and_foreign_fmu_states_are_refused<F: Front>(fut: &FmuUnderTest) {
    let fmu = fut.load_front::<F>();
    let a = fut.initialized(&fmu, "a");
    fut.run(&a, 3);
    let mut saved: *mut c_void = null_mut();
    assert_eq!(a.get_fmu_state(&mut saved), OK);
    let (status, bytes) = a.serialize(saved);
    assert_eq!(status, OK);
    let b = fut.instance(&fmu, "b");
    let mut s = null_mut();
    for n in [0, 7, 8, 20, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(
            b.deserialize(&bytes[..n], &mut s),
            ERROR,
            "truncated to {n}"
        );
    }
    let mut corrupted = bytes.clone();
    let middle = corrupted.len() / 2;
    corrupted[middle] ^= 0xff;
    assert_eq!(b.deserialize(&corrupted, &mut s), ERROR);
    assert!(b.logged("checksum"));
    let mut garbage = bytes.clone();
    garbage[..8].copy_from_slice(b"NOTSTATE");
    assert_eq!(b.deserialize(&garbage, &mut s), ERROR);
    assert!(s.is_null());
    assert_eq!(b.set_fmu_state(saved), ERROR);
    assert!(b.logged("was not created by this instance"));
    let mut copy = saved;
    assert_eq!(a.free_fmu_state(&mut saved), OK);
    assert_eq!(a.set_fmu_state(copy), ERROR);
    assert_eq!(a.free_fmu_state(&mut copy), ERROR);
    // The refusals changed nothing: the instance continues as one that never saw them.
    let reference = fut.initialized(&fmu, "reference");
    fut.run(&reference, 3);
    assert_eq!(fut.run(&a, 5), fut.run(&reference, 5));
}

/// Instances that returned fmi2Error (refused calls; a failed initialization or a discarded step
/// where the FMU has them) are freed in whatever state they are in, and an instance running
/// beside them is untouched: its run equals one made alone.
pub fn an_instance_that_reported_an_error_is_freed_and_others_are_untouched<F: Front>(
    fut: &FmuUnderTest,
) {
    let fmu = fut.load_front::<F>();
    let alone = fut.run(&fut.initialized(&fmu, "alone"), 20);
    let a = fut.initialized(&fmu, "a");
    let mut rows = fut.run(&a, 10);
    let probe = fut
        .variables
        .iter()
        .find(|v| v.is_real() && v.settable_before_init())
        .unwrap();
    for stage in 0..4 {
        let b = fut.instance(&fmu, "failing");
        match stage {
            0 => {
                assert_eq!(b.do_step(0.0, fut.step), ERROR);
                assert_eq!(b.set_real(&[probe.value_reference], &[f64::NAN]), ERROR);
            }
            1 => {
                assert_eq!(b.enter_init(), OK);
                assert_eq!(b.set_real(&[fut.unknown_vr()], &[1.0]), ERROR);
                assert_eq!(b.do_step(0.0, fut.step), ERROR);
            }
            2 => {
                let Some(prepare) = fut.init_error else {
                    continue;
                };
                prepare(&b);
                assert_eq!(b.enter_init(), OK);
                assert_eq!(b.exit_init(), ERROR);
                assert_eq!(b.do_step(0.0, fut.step), ERROR, "in state error");
            }
            _ => {
                let Some(d) = fut.discard else { continue };
                (d.prepare)(&b);
                assert_eq!(b.enter_init(), OK);
                assert_eq!(b.exit_init(), OK);
                assert_eq!(b.do_step(0.0, d.step), fmi_host::DISCARD);
                assert_eq!(b.do_step(0.0, d.step), ERROR, "in state step failed");
            }
        }
        assert!(b.take_log().iter().any(|r| r.status == ERROR));
        let mut held: *mut c_void = null_mut();
        assert_eq!(b.get_fmu_state(&mut held), OK, "stage {stage}");
        drop(b); // fmi2FreeInstance, with an FMU state still held
    }
    rows.extend(fut.run(&a, 10));
    assert_eq!(rows, alone, "the instance beside the failing ones");
}

/// Several instances with different inputs on several threads at once, each rewinding itself with
/// an FMU state and handing its serialized state to a new instance on another thread: every
/// trajectory equals its single-threaded run.
pub fn instances_on_several_threads_equal_their_single_threaded_runs<F: Front>(fut: &FmuUnderTest) {
    let fmu = fut.load_front::<F>();
    let n = 4;
    let start = |k: usize| {
        let inst = fut.initialized(&fmu, "run");
        fut.set_inputs(&inst, k);
        inst
    };
    let single: Vec<(Vec<Vec<u64>>, Vec<u8>)> = (0..n)
        .map(|k| {
            let inst = start(k);
            let mut rows = fut.run(&inst, 15);
            let mid = serialized_now(&inst);
            rows.extend(fut.run(&inst, 15));
            (rows, mid)
        })
        .collect();
    let distinct: std::collections::HashSet<_> = single.iter().map(|s| &s.0).collect();
    assert_eq!(distinct.len(), n, "the runs must differ to mean anything");
    std::thread::scope(|scope| {
        let threads: Vec<_> = (0..n)
            .map(|k| {
                let inst = start(k);
                scope.spawn(move || {
                    let mut rows = fut.run(&inst, 10);
                    let mut saved: *mut c_void = null_mut();
                    assert_eq!(inst.get_fmu_state(&mut saved), OK);
                    let detour = fut.run(&inst, 5);
                    assert_eq!(inst.set_fmu_state(saved), OK);
                    assert_eq!(fut.run(&inst, 5), detour);
                    assert_eq!(inst.free_fmu_state(&mut saved), OK);
                    rows.extend(detour);
                    let bytes = serialized_now(&inst);
                    rows.extend(fut.run(&inst, 15));
                    (rows, bytes)
                })
            })
            .collect();
        let results: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
        let continued: Vec<_> = results
            .iter()
            .map(|(_, bytes)| {
                let (fmu, bytes) = (fmu.clone(), bytes.clone());
                scope.spawn(move || fut.run(&restored(fut, &fmu, "continued", &bytes), 15))
            })
            .collect();
        for (k, ((rows, bytes), cont)) in results.iter().zip(continued).enumerate() {
            assert_eq!(rows, &single[k].0, "instance {k} on its thread");
            assert!(
                bytes == &single[k].1,
                "instance {k}: the state after 15 steps"
            );
            assert_eq!(
                cont.join().unwrap(),
                single[k].0[15..],
                "instance {k} continued on another thread"
            );
        }
    });
}
