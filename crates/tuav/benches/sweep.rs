//! Wall time of the sweep benchmark: `tuav sweep --param cable_length=100:280:1`
//! (181 runs of 300 s simulated) with the Galerkin model at 2 modes (paper fidelity, so
//! `allow_unphysical_statics=1`) and with the default lumped model, on all cores.
//!
//! Run with `cargo bench -p tuav --bench sweep` (target: Galerkin under 30 s on 2 cores). Without the
//! `--bench` argument (under `cargo test --benches`) it runs a 3-point, 10 s smoke version.
//! The figure is wall time of the whole command (statics, runs, CSV and PNG), as a user sees it.

use std::process::Command;
use std::time::Instant;

fn time_sweep(label: &str, grid: &str, t_end: &str, case: &[&str]) -> f64 {
    let out = std::env::temp_dir().join(format!("tuav-bench-sweep-{}", std::process::id()));
    let started = Instant::now();
    let status = Command::new(env!("CARGO_BIN_EXE_tuav"))
        .args(["sweep", "--param", grid, "--t-end", t_end, "--out"])
        .arg(&out)
        .args(case)
        .status()
        .expect("the tuav binary runs");
    let seconds = started.elapsed().as_secs_f64();
    assert!(status.success(), "{label}: tuav sweep failed");
    let _ = std::fs::remove_dir_all(&out);
    println!("{label}: {seconds:.2} s wall");
    seconds
}

fn main() {
    let full = std::env::args().any(|a| a == "--bench");
    let (grid, t_end) = if full {
        ("cable_length=100:280:1", "300")
    } else {
        ("cable_length=100:200:50", "10")
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("tuav sweep --param {grid} --t-end {t_end} on {cores} cores");
    time_sweep(
        "galerkin, 2 modes",
        grid,
        t_end,
        &["--model", "galerkin", "--set", "allow_unphysical_statics=1"],
    );
    time_sweep("lumped, 20 segments", grid, t_end, &["--model", "lumped"]);
}
