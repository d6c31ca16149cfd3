//! CPU time per simulated second of the Galerkin model (issue 2: target N = 2 ≤ 1 ms).
//!
//! Run with `cargo bench -p tether-model --bench galerkin`. Under `cargo test` (no `--bench` argument) it runs a
//! short smoke version so the target stays tested without slowing the suite.
//!
//! CPU time is the thread's CPU clock (`clock_gettime(CLOCK_THREAD_CPUTIME_ID)` on Linux), so
//! other processes on the machine do not inflate it; elsewhere it falls back to wall-clock time.
//! Each figure is the best of several repeats.

use std::time::Instant;

#[cfg(target_os = "linux")]
mod cpu_clock {
    #[repr(C)]
    struct Timespec {
        tv_sec: i64,
        tv_nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;

    /// This thread's CPU time in seconds.
    pub fn now() -> Option<f64> {
        let mut ts = Timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: `ts` is a valid, writable timespec (64-bit time_t on the Linux targets we build).
        let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
        (rc == 0).then_some(ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9)
    }
}

#[cfg(not(target_os = "linux"))]
mod cpu_clock {
    pub fn now() -> Option<f64> {
        None
    }
}

fn thread_cpu_time() -> Option<f64> {
    cpu_clock::now()
}

/// Runs `f` and returns its CPU time (s) and whether it was measured as CPU time.
fn cpu_time_of(f: impl FnOnce()) -> (f64, bool) {
    let (c0, w0) = (thread_cpu_time(), Instant::now());
    f();
    match (c0, thread_cpu_time()) {
        (Some(a), Some(b)) => (b - a, true),
        _ => (w0.elapsed().as_secs_f64(), false),
    }
}
use tether_model::galerkin::GalerkinSystem;
use tether_model::{InputSignal, Inputs, Preset, Simulation, TetherSystem};

fn measure(modes: usize, simulated: f64, outputs_every: Option<f64>) -> (f64, f64, bool) {
    let (mut p, op) = Preset::PaperBase.build();
    p.allow_unphysical_statics = true;
    p.galerkin_modes = modes;
    let sys = GalerkinSystem::new(&p, &op).expect("model builds");
    let dt = sys.parameters().solver_step;
    let mut sim = Simulation::new(sys, 0.0);
    let inputs = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
    });
    let (cpu, is_cpu) = cpu_time_of(|| match outputs_every {
        None => sim.advance(simulated, &inputs).expect("finite"),
        Some(h) => {
            let steps = (simulated / h).round() as usize;
            for i in 1..=steps {
                sim.advance(i as f64 * h, &inputs).expect("finite");
                std::hint::black_box(sim.outputs(&inputs));
            }
        }
    });
    (cpu / simulated * 1e3, dt, is_cpu)
}

fn main() {
    let bench = std::env::args().any(|a| a == "--bench");
    let (simulated, repeats) = if bench { (200.0, 3) } else { (1.0, 1) };
    println!("Galerkin model, Table 1 base gust (V_A = 6 m/s, T = 6 s), RK4, one thread:");
    for modes in [2, 8] {
        let best = |every: Option<f64>| {
            (0..repeats).map(|_| measure(modes, simulated, every)).fold(
                (f64::INFINITY, 0.0, true),
                |a, b| if b.0 < a.0 { b } else { a },
            )
        };
        let (ms, dt, is_cpu) = best(None);
        let (ms_out, _, _) = best(Some(0.01));
        let kind = if is_cpu { "CPU" } else { "wall-clock" };
        println!(
            "  N = {modes:2}: {ms:8.3} ms {kind} per simulated second at dt = {dt} s \
             ({ms_out:.3} ms with outputs every 0.01 s; best of {repeats} x {simulated} s)"
        );
    }
    if !bench {
        println!(
            "  (smoke run; `cargo bench -p tether-model --bench galerkin` measures 3 x 200 s)"
        );
    }
}
