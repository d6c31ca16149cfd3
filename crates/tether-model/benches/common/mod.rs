//! The clock of the benchmarks: the CPU time of the measuring thread, so that other processes on a
//! shared machine do not inflate a figure, read from `/proc/thread-self/schedstat` (no `unsafe`
//! system call); wall-clock time where the OS does not give it.

use std::time::Instant;

/// How long a piece of work took.
#[derive(Debug, Clone, Copy)]
pub struct Timing {
    /// The thread's CPU time (s), or the wall-clock time where there is no CPU clock.
    pub seconds: f64,
    /// Which clock `seconds` is: "CPU" or "wall-clock".
    pub clock: &'static str,
    /// Wall-clock time (s).
    #[allow(dead_code)] // not every bench that includes this module reads it
    pub wall: f64,
}

/// CPU time of this thread in seconds (the first field of schedstat, in ns), if the OS tells it.
fn thread_cpu_seconds() -> Option<f64> {
    // Linux brings a running thread's figure up to date at the next scheduler tick (a few ms) or
    // when the thread yields: yielding makes short measurements exact instead of tick-quantised.
    std::thread::yield_now();
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Runs `work` on this thread and times it.
pub fn time_of(work: impl FnOnce()) -> Timing {
    let (cpu0, wall0) = (thread_cpu_seconds(), Instant::now());
    work();
    let wall = wall0.elapsed().as_secs_f64();
    match (cpu0, thread_cpu_seconds()) {
        (Some(a), Some(b)) => Timing {
            seconds: b - a,
            clock: "CPU",
            wall,
        },
        _ => Timing {
            seconds: wall,
            clock: "wall-clock",
            wall,
        },
    }
}
