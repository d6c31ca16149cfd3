//! Load and soak figures (issue 30 item 5, README "Reliability"): a benchmark kept in the test
//! binary because it needs the built library and the C harness. The short checks run always; the
//! figures are printed by the ignored tests, run one at a time:
//!
//! ```sh
//! cargo test --profile ci --test fmu load:: -- --ignored --nocapture --test-threads 1
//! ```
//!
//! `TUAV_SOAK_CYCLES` (default 100 000) and `TUAV_SOAK_HOURS` (default 24) shorten the soaks.

use crate::common;
use common::uav::{guid, real_outputs, vr};
use common::{Instance, OK};
use fmi_host::fmi3::{Fmu3, Instance3Handle};
use std::time::Instant;

/// The resident memory of this process (KiB), from /proc/self/statm.
fn rss_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("Linux /proc");
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4
}

/// The CPU time of the calling thread (s), from /proc/thread-self/stat (utime + stime, 100 Hz).
fn thread_cpu() -> f64 {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").expect("Linux /proc");
    let after = &stat[stat.rfind(')').unwrap() + 2..];
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks: f64 = fields[11].parse::<f64>().unwrap() + fields[12].parse::<f64>().unwrap();
    ticks / 100.0
}

/// 2 s of the base case at 0.05 s with wind `wind` through FMI 2.0: every Real output's bits.
fn run2(fmu: &std::sync::Arc<fmi_host::Fmu>, wind: f64) -> Vec<u64> {
    let inst = Instance::new(fmu, "load", guid());
    let vrs: Vec<u32> = real_outputs().iter().map(|(v, _)| *v).collect();
    assert_eq!(inst.set_real(&[vr("wind_speed")], &[wind]), OK);
    assert_eq!((inst.setup(0.0, None), inst.enter_init()), (OK, OK));
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    let mut bits = Vec::new();
    for k in 0..40 {
        assert_eq!(inst.do_step(k as f64 * 0.05, 0.05), OK);
        bits.extend(inst.get_real(&vrs).1.iter().map(|v| v.to_bits()));
    }
    bits
}

/// The same through FMI 3.0.
fn run3(fmu: &std::sync::Arc<Fmu3>, token: &str, wind: f64) -> Vec<u64> {
    let inst = Instance3Handle::new(fmu, "load3", token, false).0.unwrap();
    let vrs: Vec<u32> = real_outputs().iter().map(|(v, _)| *v).collect();
    assert_eq!(inst.set_float64(&[vr("wind_speed")], &[wind]), OK);
    assert_eq!((inst.enter_init(0.0, None), inst.exit_init()), (OK, OK));
    let mut bits = Vec::new();
    for k in 0..40 {
        assert_eq!(inst.do_step(k as f64 * 0.05, 0.05).0, OK);
        bits.extend(
            inst.get_float64(&vrs, vrs.len())
                .1
                .iter()
                .map(|v| v.to_bits()),
        );
    }
    bits
}

/// 64 instances on 64 threads give every output to the bit as the same 64 runs one after the
/// other, through FMI 2.0 and FMI 3.0 (each instance its own wind, so that a mix-up shows).
#[test]
fn sixty_four_instances_in_sixty_four_threads_are_bit_identical_to_sequential() {
    let winds: Vec<f64> = (0..64).map(|i| 4.0 + 0.02 * i as f64).collect();
    let fmu = common::uav_fmu();
    let started = Instant::now();
    let sequential: Vec<Vec<u64>> = winds.iter().map(|w| run2(&fmu, *w)).collect();
    let t_seq = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = winds.iter().map(|w| s.spawn(|| run2(&fmu, *w))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let t_par = started.elapsed().as_secs_f64();
    assert!(sequential == parallel, "FMI 2.0: a threaded run differs");
    assert!(
        sequential[0] != sequential[63],
        "the winds differ, so must the runs"
    );

    let fmu3 = Fmu3::load(&common::library_path()).unwrap();
    let token = fmi_shell::fmi3::lifecycle::description::<tethered_uav_fmu::TetheredUav>().guid;
    let sequential3: Vec<Vec<u64>> = winds.iter().map(|w| run3(&fmu3, &token, *w)).collect();
    let parallel3: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = winds
            .iter()
            .map(|w| s.spawn(|| run3(&fmu3, &token, *w)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!(sequential3 == parallel3, "FMI 3.0: a threaded run differs");
    assert!(sequential3 == sequential, "FMI 3.0 and FMI 2.0 differ");
    println!(
        "load: 64 instances x 2 s: sequential {t_seq:.2} s, 64 threads {t_par:.2} s wall; \
         bit-identical in FMI 2.0 and 3.0"
    );
}

/// Instantiate/step/free cycles from C, with the resident memory after 1000 and at the end.
#[test]
#[ignore = "a soak: run it for the README figures (see the module documentation)"]
fn soak_instantiate_step_free_from_c() {
    let cycles: u64 = std::env::var("TUAV_SOAK_CYCLES")
        .map(|v| v.parse().unwrap())
        .unwrap_or(100_000);
    let (exe, lib_dir) = common::compile_c_caller("soak.c");
    let started = Instant::now();
    let out = std::process::Command::new(exe)
        .arg(guid())
        .arg(cycles.to_string())
        .env("LD_LIBRARY_PATH", lib_dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8(out.stdout).unwrap();
    let value = |key: &str| -> u64 {
        text.lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("{key} missing from {text}"))
    };
    let (early, end) = (value("rss_kib_after_1000"), value("rss_kib_end"));
    println!(
        "soak: {cycles} instantiate/step/free cycles from C in {:.0} s: resident {early} KiB after \
         1000, {end} KiB at the end",
        started.elapsed().as_secs_f64()
    );
    assert!(
        end <= early + 1024,
        "the resident memory grew by {} KiB",
        end - early
    );
}

/// Simulated hours with turbulence and the periodic gust at 1 s steps: the resident memory after
/// the first hour and at the end, and the CPU time per simulated hour.
#[test]
#[ignore = "a soak: run it for the README figures (see the module documentation)"]
fn soak_simulated_day_with_turbulence_and_the_repeated_gust() {
    let hours: u64 = std::env::var("TUAV_SOAK_HOURS")
        .map(|v| v.parse().unwrap())
        .unwrap_or(24);
    let fmu = common::uav_fmu();
    let inst = Instance::new(&fmu, "day", guid());
    // Rotor speeds that keep the cable suspended through the gusts and the turbulence (at the
    // default 482 rad/s a gust puts the UAV on the ground, where the lumped model ends).
    for k in 1..=4 {
        assert_eq!(
            inst.set_real(&[vr(&format!("rotor_speed_{k}"))], &[555.0]),
            OK
        );
    }
    assert_eq!(inst.set_real(&[vr("turbulence_intensity")], &[0.1]), OK);
    assert_eq!(inst.set_integer(&[vr("gust_mode")], &[2]), OK);
    assert_eq!(inst.set_real(&[vr("gust_period")], &[60.0]), OK);
    assert_eq!(inst.set_real(&[vr("gust_amplitude")], &[2.0]), OK);
    assert_eq!((inst.setup(0.0, None), inst.enter_init()), (OK, OK));
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    let mut rss_first_hour = 0;
    let cpu0 = thread_cpu();
    let mut t = 0.0;
    for hour in 1..=hours {
        for _ in 0..3600 {
            assert_eq!(inst.do_step(t, 1.0), OK, "{:?}", inst.take_log());
            t += 1.0;
        }
        if hour == 1 {
            rss_first_hour = rss_kib();
        }
    }
    let cpu = thread_cpu() - cpu0;
    let rss_end = rss_kib();
    println!(
        "soak: {hours} h simulated with turbulence and the periodic gust: resident \
         {rss_first_hour} KiB after 1 h, {rss_end} KiB after {hours} h; CPU {:.2} s per simulated \
         hour",
        cpu / hours as f64
    );
}

/// The memory an FMU state of a 2000-segment cable holds against its serialized size.
#[test]
#[ignore = "a measurement: run it for the README figures (see the module documentation)"]
fn fmu_state_memory_at_2000_segments() {
    let fmu = common::uav_fmu();
    let inst = Instance::new(&fmu, "states", guid());
    assert_eq!(inst.set_integer(&[vr("lumped_segments")], &[2000]), OK);
    assert_eq!((inst.setup(0.0, None), inst.enter_init()), (OK, OK));
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    assert_eq!(inst.do_step(0.0, 0.01), OK);
    let mut probe = std::ptr::null_mut();
    assert_eq!(inst.get_fmu_state(&mut probe), OK);
    let serialized = inst.serialize(probe).1.len() as u64;
    assert_eq!(inst.free_fmu_state(&mut probe), OK);
    const STATES: usize = 20;
    let before = rss_kib();
    let mut states = vec![std::ptr::null_mut(); STATES];
    for s in &mut states {
        assert_eq!(inst.get_fmu_state(s), OK);
    }
    let per_state = (rss_kib() - before) * 1024 / STATES as u64;
    for s in &mut states {
        assert_eq!(inst.free_fmu_state(s), OK);
    }
    println!(
        "state: N = 2000: {per_state} bytes resident per FMU state, {serialized} bytes serialized \
         ({:.2}x)",
        per_state as f64 / serialized as f64
    );
}
