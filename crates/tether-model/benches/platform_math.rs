//! What the portable libm costs (issue 28, docs/platforms.md "The comparison with Linux, and libm").
//!
//! The model's transcendental functions go through `tether_model::numerics::math` (the pure-Rust
//! `libm` crate, the same bits on every platform) instead of the platform's C library. This bench
//! measures the price, in two parts:
//!
//! 1. **per call**, side by side in one run: each function of the platform (`f64::exp`, …, glibc
//!    on Linux) and of the `libm` crate over the same 4096 arguments, the least CPU time of
//!    [`REPEATS`] sweeps, in ns per call;
//! 2. **whole runs**: the paper's base case (Table 1, N = 20, 0–120 s, communication steps of
//!    0.05 s, the paper's gust) on the lumped tether with its default integrator and with RK4, on
//!    Galerkin, and the rigid body on the 3-D cable: the least thread CPU time of [`REPEATS`] runs,
//!    and the largest top tension to 17 digits (it identifies the trajectory). Run the binary built
//!    before the change and the one built after back to back to compare (docs/platforms.md gives
//!    the figures).
//!
//! `cargo bench -p tether-model --bench platform_math`. Under `cargo test` (no `--bench`) it
//! runs 1 s of each case and one sweep as a smoke test.

#![allow(clippy::disallowed_methods)] // the platform's functions are measured beside the portable ones

mod common;

use std::hint::black_box;
use tether_model::studies::run_extremes;
use tether_model::{IntegratorKind, Parameters, Preset, TetherKind, UavDynamics};

/// Sweeps per function and runs per case; the fastest counts (the others met a busy machine).
const REPEATS: usize = 10;

type Unary = fn(f64) -> f64;
type Binary = fn(f64, f64) -> f64;

/// Least CPU time per call (ns) of `f` over `xs`.
fn per_call(xs: &[f64], repeats: usize, f: impl Fn(f64) -> f64) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let t = common::time_of(|| {
            let mut acc = 0.0;
            for &x in xs {
                acc += f(black_box(x));
            }
            black_box(acc);
        });
        best = best.min(t.seconds);
    }
    best / xs.len() as f64 * 1e9
}

fn main() {
    let bench = std::env::args().any(|a| a == "--bench");
    let (repeats, t_end) = if bench { (REPEATS, 120.0) } else { (1, 1.0) };

    // Arguments of the magnitudes the model uses: angles within a few radians, exponents of
    // decay factors, ratios of lengths.
    let n = 4096;
    let xs: Vec<f64> = (0..n).map(|k| 0.01 + 3.0 * k as f64 / n as f64).collect();
    let ys: Vec<f64> = (0..n).map(|k| 0.5 + (k % 17) as f64 * 0.1).collect();
    let unary: [(&str, Unary, Unary); 8] = [
        ("exp", f64::exp, libm::exp),
        ("ln", f64::ln, libm::log),
        ("sin", f64::sin, libm::sin),
        ("cos", f64::cos, libm::cos),
        ("tan", f64::tan, libm::tan),
        ("asin", |x| (x / 3.1).asin(), |x| libm::asin(x / 3.1)),
        ("acos", |x| (x / 3.1).acos(), |x| libm::acos(x / 3.1)),
        ("log10", f64::log10, libm::log10),
    ];
    let binary: [(&str, Binary, Binary); 3] = [
        ("powf", f64::powf, libm::pow),
        ("atan2", f64::atan2, libm::atan2),
        ("hypot", f64::hypot, libm::hypot),
    ];
    println!("| function | platform (ns/call) | libm crate (ns/call) | ratio |");
    println!("|---|---|---|---|");
    for (name, platform, portable) in unary {
        let a = per_call(&xs, repeats, platform);
        let b = per_call(&xs, repeats, portable);
        println!("| {name} | {a:.1} | {b:.1} | {:.2} |", b / a);
    }
    for (name, platform, portable) in binary {
        let a = per_call(&xs, repeats, |x| platform(x, ys[(x * 1000.0) as usize % n]));
        let b = per_call(&xs, repeats, |x| portable(x, ys[(x * 1000.0) as usize % n]));
        println!("| {name} | {a:.1} | {b:.1} | {:.2} |", b / a);
    }

    let (base, op) = Preset::PaperBase.build();
    let cases = [
        (
            "lumped, default integrator",
            TetherKind::Lumped,
            IntegratorKind::Automatic,
            UavDynamics::PointMass,
        ),
        (
            "lumped, RK4",
            TetherKind::Lumped,
            IntegratorKind::Rk4,
            UavDynamics::PointMass,
        ),
        (
            "Galerkin, default integrator",
            TetherKind::Galerkin,
            IntegratorKind::Automatic,
            UavDynamics::PointMass,
        ),
        (
            "rigid body on the 3-D cable, default",
            TetherKind::Lumped,
            IntegratorKind::Automatic,
            UavDynamics::RigidBody,
        ),
    ];
    println!();
    println!("| base case, 0–{t_end} s | time (ms) | clock | largest top tension (N) |");
    println!("|---|---|---|---|");
    for (name, tether_model, integrator, uav_dynamics) in cases {
        let p = Parameters {
            tether_model,
            integrator,
            uav_dynamics,
            allow_unphysical_statics: tether_model == TetherKind::Galerkin,
            ..base.clone()
        };
        let (mut best, mut clock) = (f64::INFINITY, "");
        let mut top = 0.0;
        for _ in 0..repeats {
            let t = common::time_of(|| {
                top = run_extremes(&p, &op, t_end, 0.05)
                    .unwrap()
                    .0
                    .top_tension
                    .max;
            });
            best = best.min(t.seconds);
            clock = t.clock;
        }
        assert!(top.is_finite() && top > 0.0, "{name}: top tension {top}");
        println!("| {name} | {:.2} | {clock} | {top:.17} |", best * 1e3);
    }
}
