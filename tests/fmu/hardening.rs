//! Attacks on the FMU beyond single calls: FMU states that hop across instances, processes and
//! threads and must continue bit for bit; instances on several threads at once with FMU-state
//! traffic between them; and a hostile C master whose logger interprets the format string.

use crate::common;

use common::uav::*;
use common::*;
use fmi_host::{Instance, ERROR, OK};
use std::ffi::c_void;
use std::path::PathBuf;
use std::process::Command;
use std::ptr::null_mut;
use std::sync::Arc;
use tether_model::TetherKind;

const H: f64 = 0.05;

/// `steps` steps of `H` from the instance's current time (as a master continues: from
/// fmi2LastSuccessfulTime, so every path sends the same communication points): all Real outputs
/// after each step.
fn run(inst: &Instance, steps: usize) -> Vec<Vec<f64>> {
    let (status, mut t) = inst.real_status(LAST_SUCCESSFUL_TIME);
    assert_eq!(status, OK);
    (0..steps)
        .map(|_| {
            assert_eq!(inst.do_step(t, H), OK, "{:?}", inst.take_log());
            t += H;
            outputs_of(inst)
        })
        .collect()
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

/// The serialized current state of an instance (the snapshot is freed again).
fn serialized_now(inst: &Instance) -> Vec<u8> {
    let mut s: *mut c_void = null_mut();
    assert_eq!(inst.get_fmu_state(&mut s), OK);
    let (status, bytes) = inst.serialize(s);
    assert_eq!(status, OK);
    assert_eq!(inst.free_fmu_state(&mut s), OK);
    bytes
}

/// A new instance restored from serialized bytes.
fn restored(fmu: &Arc<Fmu>, name: &str, bytes: &[u8]) -> Instance {
    let inst = Instance::new(fmu, name, guid());
    let mut s: *mut c_void = null_mut();
    assert_eq!(inst.deserialize(bytes, &mut s), OK, "{:?}", inst.take_log());
    assert_eq!(inst.set_fmu_state(s), OK);
    inst
}

/// Every configuration of this build that initializes: the default (lumped) case, the lumped model
/// at 4 segments with other parameters, and the Galerkin model at 555 rad/s.
fn cases() -> Vec<Case> {
    let Some(base) = runnable_case() else {
        return Vec::new();
    };
    let mut few = base.clone();
    few.params.lumped_segments = 4;
    few.params.gust_amplitude = 9.0;
    few.op.wind_speed = 6.5;
    let mut galerkin = base.clone();
    galerkin.params.tether_model = TetherKind::Galerkin;
    galerkin.op.rotor_speeds = [555.0; 4];
    [base, few, galerkin]
        .into_iter()
        .filter(|c| tether_model::build_simulation(&c.params, &c.op, 0.0).is_ok())
        .collect()
}

/// Runs by the hop test in a child process: restores the state file, continues 20 steps, writes
/// the output bits and then its own serialized state.
#[test]
#[ignore = "run by serialized_states_hop_across_instances_and_processes_bit_for_bit"]
fn hop_child() {
    let (Ok(state_file), Ok(out_file)) = (
        std::env::var("HOP_STATE_FILE"),
        std::env::var("HOP_OUTPUT_FILE"),
    ) else {
        panic!("hop_child is run by its parent test only");
    };
    let fmu = uav_fmu();
    let inst = restored(&fmu, "child", &std::fs::read(state_file).unwrap());
    let rows = bits(&run(&inst, 20));
    let mut text = String::new();
    for row in rows {
        let words: Vec<String> = row.iter().map(|b| format!("{b:016x}")).collect();
        text += &words.join(" ");
        text.push('\n');
    }
    std::fs::write(&out_file, text).unwrap();
    std::fs::write(format!("{out_file}.state"), serialized_now(&inst)).unwrap();
}

/// For every tether model: A runs 0 → 1 s and serializes; B (another instance) continues 1 → 2 s and
/// serializes; a child process continues 2 → 3 s and serializes; C (back in this process) continues
/// from the child's bytes 3 → 4 s. Outputs and the final serialized state equal A's uninterrupted
/// run bit for bit.
#[test]
fn serialized_states_hop_across_instances_and_processes_bit_for_bit() {
    let cases = cases();
    assert!(!cases.is_empty() || runnable_case().is_none());
    let fmu = uav_fmu();
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    for (k, case) in cases.iter().enumerate() {
        let a = case.initialized(&fmu, "a", 0.0, None);
        run(&a, 20);
        let at_1 = serialized_now(&a);
        let uninterrupted = bits(&run(&a, 80));
        let final_state = serialized_now(&a);

        let b = restored(&fmu, "b", &at_1);
        assert_eq!(bits(&run(&b, 20)), uninterrupted[..20], "case {k}: B");
        let at_2 = serialized_now(&b);
        drop(b);

        let state_file = dir.join(format!("hop_{k}.bin"));
        let out_file = dir.join(format!("hop_{k}.txt"));
        std::fs::write(&state_file, &at_2).unwrap();
        let _ = std::fs::remove_file(&out_file);
        run_child_test(
            "hardening::hop_child",
            &[
                ("HOP_STATE_FILE", &state_file),
                ("HOP_OUTPUT_FILE", &out_file),
            ],
        );
        let child_rows: Vec<Vec<u64>> = std::fs::read_to_string(&out_file)
            .unwrap()
            .lines()
            .map(|l| {
                l.split(' ')
                    .map(|w| u64::from_str_radix(w, 16).unwrap())
                    .collect()
            })
            .collect();
        assert_eq!(child_rows, uninterrupted[20..40], "case {k}: child process");
        let at_3 = std::fs::read(format!("{}.state", out_file.display())).unwrap();

        let c = restored(&fmu, "c", &at_3);
        assert_eq!(bits(&run(&c, 40)), uninterrupted[40..], "case {k}: C");
        assert!(
            serialized_now(&c) == final_state,
            "case {k}: the final serialized state differs"
        );
    }
}

/// Four instances (different tether models and parameters) on four threads at once, each rewinding
/// itself with FMU states, handing serialized states to other threads, and one instance moved to
/// another thread halfway: every trajectory equals its single-threaded run.
#[test]
fn instances_on_four_threads_with_state_traffic_equal_their_single_threaded_runs() {
    let mut cases = cases();
    if cases.is_empty() {
        return;
    }
    while cases.len() < 4 {
        let mut c = cases[0].clone();
        c.params.gust_amplitude = -3.0 - cases.len() as f64;
        c.op.rotor_speeds[2] += 4.0;
        cases.push(c);
    }
    let fmu = uav_fmu();
    // Single-threaded: 40 steps each, and the serialized state after 20.
    let single: Vec<(Vec<Vec<u64>>, Vec<u8>)> = cases
        .iter()
        .map(|c| {
            let inst = c.initialized(&fmu, "single", 0.0, None);
            let mut rows = bits(&run(&inst, 20));
            let mid = serialized_now(&inst);
            rows.extend(bits(&run(&inst, 20)));
            (rows, mid)
        })
        .collect();
    let distinct: std::collections::HashSet<_> = single.iter().map(|s| &s.0).collect();
    assert_eq!(
        distinct.len(),
        4,
        "the four runs must differ to mean anything"
    );

    let (to_main, from_threads) = std::sync::mpsc::channel();
    let threads: Vec<_> = cases
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let inst = c.initialized(&fmu, "threaded", 0.0, None);
            let to_main = to_main.clone();
            std::thread::spawn(move || {
                let mut rows = bits(&run(&inst, 10));
                // Rewind: save, run 5 steps, restore, run them again.
                let mut saved: *mut c_void = null_mut();
                assert_eq!(inst.get_fmu_state(&mut saved), OK);
                let detour = bits(&run(&inst, 5));
                assert_eq!(inst.set_fmu_state(saved), OK);
                assert_eq!(bits(&run(&inst, 5)), detour);
                assert_eq!(inst.free_fmu_state(&mut saved), OK);
                rows.extend(detour);
                rows.extend(bits(&run(&inst, 5)));
                to_main.send((k, serialized_now(&inst))).unwrap();
                (rows, inst)
            })
        })
        .collect();
    drop(to_main);
    // Each serialized state continues on a new thread, in a new instance.
    let continued: Vec<_> = from_threads
        .iter()
        .map(|(k, bytes)| {
            let fmu = fmu.clone();
            let thread = std::thread::spawn(move || {
                let inst = restored(&fmu, "continued", &bytes);
                (bits(&run(&inst, 20)), bytes)
            });
            (k, thread)
        })
        .collect();
    let mut firsts: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    for (k, thread) in continued {
        let (rows, bytes) = thread.join().unwrap();
        assert!(bytes == single[k].1, "case {k}: the state after 20 steps");
        assert_eq!(
            rows,
            single[k].0[20..],
            "case {k}: continued on another thread"
        );
    }
    // The original instances moved again, to new threads, and finish their runs there.
    let movers: Vec<_> = firsts
        .drain(..)
        .map(|(rows, inst)| std::thread::spawn(move || (rows, bits(&run(&inst, 20)))))
        .collect();
    for (k, mover) in movers.into_iter().enumerate() {
        let (mut rows, rest) = mover.join().unwrap();
        rows.extend(rest);
        assert_eq!(rows, single[k].0, "case {k}: the moved instance");
    }
}

/// `tests/c/hardening.c`: wrong GUID, ModelExchange and unknown fmuType, empty and NULL names,
/// NULL logger, NULL callbacks and NULL GUID are refused, messages full of `%s%n` reach a logger
/// that runs them through vsnprintf as text, and a correct instance afterwards runs.
#[test]
fn hostile_c_master_with_a_printf_logger() {
    let (exe, lib_dir) = compile_c_caller("hardening.c");
    let output = Command::new(&exe)
        .env("LD_LIBRARY_PATH", &lib_dir)
        .arg(guid())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    if runnable_case().is_none() {
        assert!(stdout.contains("ok: a wrong GUID is refused"), "{stdout}");
        return;
    }
    assert!(
        output.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(stdout.contains("0 failed"), "{stdout}");
    assert_eq!(stdout.matches("ok: ").count(), 20, "{stdout}");
}

/// A warm start (a running state restored in initialization mode, docs/model.md §9.11) continues
/// the restored motion; a fixed parameter set to another value there would not apply to it, so
/// the set call is refused naming the parameter, both values and both ways out, changes nothing,
/// and each way out then works: fmi2ExitInitializationMode continues the restored motion bit for
/// bit, fmi2Reset applies the new value. (The fuzzer found the silent case, `tether_model` = 2
/// after a warm start running the lumped model, and later that refusing it only at the exit left
/// the instance in state error, where the advice "set it back" could no longer be followed.)
#[test]
fn a_fixed_parameter_changed_after_a_warm_start_is_refused_and_its_fixes_work() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "warm", guid());
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), OK);
    let at_rest = outputs_of(&inst);
    // 2 s into the paper's gust: the cable and the UAV are well away from the static state
    run(&inst, 40);
    let mut saved: *mut c_void = null_mut();
    assert_eq!(inst.get_fmu_state(&mut saved), OK);
    let continued = run(&inst, 4);
    let moved = at_rest
        .iter()
        .zip(&continued[0])
        .map(|(a, b)| (a - b).abs() / a.abs().max(1.0))
        .fold(0.0, f64::max);
    assert!(moved > 1e-2, "the UAV moved by {moved} relative");
    let tether_model = vr("tether_model");

    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.set_fmu_state(saved), OK);
    // the same value is no change and is taken
    assert_eq!(inst.set_integer(&[tether_model], &[1]), OK);
    let _ = inst.take_log();
    assert_eq!(inst.set_integer(&[tether_model], &[2]), ERROR);
    let log: String = inst
        .take_log()
        .into_iter()
        .map(|r| r.message + "\n")
        .collect();
    for needle in [
        "tether_model = 2",
        "tether_model = 1",
        "nothing changed",
        "ExitInitializationMode continues the restored motion",
        "call Reset",
    ] {
        assert!(log.contains(needle), "{needle:?} missing from {log}");
    }
    // ... nothing changed, also with other values in the same call
    let (status, values) = inst.get_integer(&[tether_model]);
    assert_eq!((status, values), (OK, vec![1]));
    let (gust, length) = (vr("gust_amplitude"), vr("cable_length"));
    let (_, before) = inst.get_real(&[gust, length]);
    assert_eq!(
        inst.set_real(&[gust, length], &[before[0] + 1.0, 2.0 * before[1]]),
        ERROR
    );
    assert_eq!(inst.get_real(&[gust, length]), (OK, before));
    // the first way out: leaving initialization continues the restored motion, bit for bit
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    assert_eq!(run(&inst, 4), continued);
    // the second: fmi2Reset, then the new value applies (and the Galerkin model at the default
    // rotor speeds is refused for its own reason, not silently run as lumped)
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.set_integer(&[tether_model], &[2]), OK);
    assert_eq!(inst.exit_init(), ERROR);
    let log: String = inst
        .take_log()
        .into_iter()
        .map(|r| r.message + "\n")
        .collect();
    assert!(log.contains("Galerkin"), "{log}");
    let mut slot = saved;
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.free_fmu_state(&mut slot), OK);
}
