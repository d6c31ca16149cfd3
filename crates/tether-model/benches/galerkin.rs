//! CPU time per simulated second of the Galerkin model (issue 2: target N = 2 ≤ 1 ms).
//!
//! Run with `cargo bench -p tether-model --bench galerkin`. Under `cargo test` (no `--bench` argument) it runs a
//! short smoke version so the target stays tested without slowing the suite.
//!
//! CPU time is the thread's CPU clock ([`common::time_of`]), so other processes on the machine do
//! not inflate it; where the OS does not give it, wall-clock time. Each figure is the best of
//! several repeats.

mod common;

use tether_model::galerkin::GalerkinSystem;
use tether_model::{InputSignal, Inputs, IntegratorKind, Preset, Simulation, TetherSystem};

fn measure(modes: usize, simulated: f64, outputs_every: Option<f64>) -> (f64, f64, &'static str) {
    let (mut p, op) = Preset::PaperBase.build();
    p.allow_unphysical_statics = true;
    p.galerkin_modes = modes;
    p.integrator = IntegratorKind::Rk4;
    let sys = GalerkinSystem::new(&p, &op).expect("model builds");
    let dt = sys.parameters().solver_step;
    let mut sim = Simulation::new(sys, 0.0);
    let inputs = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    });
    let timing = common::time_of(|| match outputs_every {
        None => sim.advance(simulated, &inputs).expect("finite"),
        Some(h) => {
            let steps = (simulated / h).round() as usize;
            for i in 1..=steps {
                sim.advance(i as f64 * h, &inputs).expect("finite");
                std::hint::black_box(sim.outputs(&inputs));
            }
        }
    });
    (timing.seconds / simulated * 1e3, dt, timing.clock)
}

fn main() {
    let bench = std::env::args().any(|a| a == "--bench");
    let (simulated, repeats) = if bench { (200.0, 3) } else { (1.0, 1) };
    println!("Galerkin model, Table 1 base gust (V_A = 6 m/s, T = 6 s), RK4, one thread:");
    for modes in [2, 8] {
        let best = |every: Option<f64>| {
            (0..repeats).map(|_| measure(modes, simulated, every)).fold(
                (f64::INFINITY, 0.0, "CPU"),
                |a, b| if b.0 < a.0 { b } else { a },
            )
        };
        let (ms, dt, kind) = best(None);
        let (ms_out, _, _) = best(Some(0.01));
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
