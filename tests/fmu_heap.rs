//! 1 000 instantiate/initialize/step/free cycles through the shared library leave the heap as it
//! was. The FMU's Rust code allocates with the same C `malloc` as this test binary, so glibc's
//! `mallinfo2().uordblks` (bytes in use, over all arenas) counts the FMU's allocations too; this
//! binary holds one test only, so nothing else allocates while it measures.
//!
//! The measurement is checked for sensitivity first: FMU states held alive must show up in it, and
//! the bound must be far below what a leak of one such state per cycle would add.

mod common;

use common::uav::*;
use common::*;
use std::ffi::c_void;
use std::ptr::null_mut;
use std::sync::Arc;

/// glibc's `struct mallinfo2` (glibc ≥ 2.33).
#[repr(C)]
#[derive(Default)]
struct Mallinfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

extern "C" {
    fn mallinfo2() -> Mallinfo2;
}

/// Bytes of heap in use now (small-block and mmapped allocations).
fn heap_in_use() -> usize {
    // SAFETY: mallinfo2 takes no arguments and returns a plain struct by value.
    let m = unsafe { mallinfo2() };
    m.uordblks + m.hblkhd
}

/// One full life of an instance: instantiate, set inputs and a parameter, initialize, step, save and
/// serialize and restore an FMU state (one left for fmi2FreeInstance to free), refused calls, free.
fn cycle(fmu: &Arc<Fmu>, case: &Case, i: usize) {
    let inst = case.initialized(fmu, "cycle", 0.0, None);
    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(inst.do_step(t, 0.02), OK);
        t += 0.02;
    }
    let mut kept: *mut c_void = null_mut();
    assert_eq!(inst.get_fmu_state(&mut kept), OK);
    let (status, bytes) = inst.serialize(kept);
    assert_eq!(status, OK);
    let mut copy: *mut c_void = null_mut();
    assert_eq!(inst.deserialize(&bytes, &mut copy), OK);
    assert_eq!(inst.set_fmu_state(copy), OK);
    assert_eq!(inst.free_fmu_state(&mut copy), OK);
    assert_eq!(
        inst.deserialize(&bytes[..bytes.len() / 2], &mut copy),
        ERROR
    );
    assert_eq!(inst.do_step(t + 1.0, 0.02), ERROR);
    assert_eq!(inst.set_real(&[vr("wind_speed")], &[f64::NAN]), ERROR);
    assert_eq!(inst.do_step(t, 0.02), OK);
    if i % 2 == 0 {
        assert_eq!(inst.reset(), OK);
    }
    assert!(!inst.take_log().is_empty(), "the refused calls were logged");
    // `kept` is freed by fmi2FreeInstance when `inst` drops.
}

#[test]
fn a_thousand_instance_lifecycles_do_not_grow_the_heap() {
    let Some(case) = runnable_case() else { return };
    let fmu = uav_fmu();
    // Warm-up: lazily initialised statics of the test harness, the allocator's own structures and per-thread caches (a few kB that settle after some hundred cycles).
    for i in 0..300 {
        cycle(&fmu, &case, i);
    }

    // Sensitivity: 100 FMU states held alive in the FMU are seen by the measurement.
    let inst = case.initialized(&fmu, "probe", 0.0, None);
    let before = heap_in_use();
    let mut states = vec![null_mut::<c_void>(); 100];
    for s in &mut states {
        assert_eq!(inst.get_fmu_state(s), OK);
    }
    let per_state = (heap_in_use().saturating_sub(before)) / states.len();
    for s in &mut states {
        assert_eq!(inst.free_fmu_state(s), OK);
    }
    drop(inst);
    let bound = 64 * 1024;
    assert!(
        per_state * 1000 > 10 * bound,
        "a leak of one {per_state}-byte FMU state per cycle must exceed the bound of {bound} bytes tenfold"
    );

    let start = heap_in_use();
    for i in 0..1000 {
        cycle(&fmu, &case, i);
    }
    let growth = heap_in_use() as i64 - start as i64;
    eprintln!("heap: {start} bytes in use before, growth {growth} bytes over 1000 cycles; one FMU state {per_state} bytes");
    assert!(
        growth < bound as i64,
        "the heap grew by {growth} bytes over 1000 cycles (bound {bound})"
    );

    // And the measurement does flag a leak of that size: 1000 cycles that each leak an FMU-state-sized
    // block (here from the test itself, as the FMU offers no way to leak).
    let start = heap_in_use();
    let mut leaked = Vec::new();
    for i in 0..1000 {
        cycle(&fmu, &case, i);
        leaked.push(vec![1u8; per_state]);
    }
    let growth = heap_in_use() as i64 - start as i64;
    assert!(
        growth >= bound as i64,
        "a deliberate leak of {per_state} bytes per cycle grew the heap by {growth} bytes only"
    );
    drop(leaked);
}
