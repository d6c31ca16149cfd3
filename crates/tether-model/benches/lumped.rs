//! CPU time per RK4 step of the lumped-mass tether (Table 1 cases, the paper's gust, default dt).
//!
//! `cargo bench -p tether-model --bench lumped` prints one line per case: the CPU time of the integrating thread
//! ([`common::time_of`]; wall-clock time where the OS does not give it) divided by the number of
//! RK4 steps. Each step is four evaluations of the right-hand side. The checksum (the sum of node
//! 1's x at the 2400 communication points, printed to all 17 digits) identifies the trajectory: a
//! change that is meant to leave the physics bit for bit unchanged must leave it unchanged.

mod common;

use tether_model::lumped::LumpedSystem;
use tether_model::{InputSignal, Inputs, IntegratorKind, Parameters, Preset, Simulation};

fn main() {
    let t_end = 120.0;
    for (preset, label) in [
        (Preset::Suspended, "suspended (555 rad/s)"),
        (Preset::PaperBase, "paper-base (482 rad/s, on the ground)"),
    ] {
        for segments in [20, 50] {
            let (p, op) = preset.build();
            let p = Parameters {
                lumped_segments: segments,
                integrator: IntegratorKind::Rk4,
                ..p
            };
            let input = InputSignal::constant(Inputs {
                wind_speed: op.wind_speed,
                rotor_speeds: op.rotor_speeds,
                ..Default::default()
            });
            let system = match LumpedSystem::new(&p, &op) {
                Ok(s) => s,
                Err(e) => {
                    println!("lumped {label} N={segments}: cannot build: {e}");
                    continue;
                }
            };
            let mut sim = Simulation::new(system, 0.0);
            let steps = (t_end / p.solver_step).round();
            let mut checksum = 0.0;
            let timing = common::time_of(|| {
                for k in 1..=2400 {
                    if let Err(e) = sim.advance(k as f64 * t_end / 2400.0, &input) {
                        println!("lumped {label} N={segments}: failed: {e}");
                        break;
                    }
                    checksum += sim.state()[0];
                }
            });
            println!(
                "lumped {label} N={segments} dt={}: {:.3} us/step {} ({:.3} us wall), {} steps, checksum {checksum:.16e}",
                p.solver_step,
                1e6 * timing.seconds / steps,
                timing.clock,
                1e6 * timing.wall / steps,
                steps
            );
        }
    }
}
