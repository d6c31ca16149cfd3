//! Parallel runs: the worker-thread limit and the progress bar (indicatif on stderr, with the ETA;
//! indicatif draws nothing when stderr is not a terminal: pipes, CI, tests).

use crate::error::CliError;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Most worker threads `--jobs` may ask for.
const MAX_JOBS: usize = 256;

/// Checks `--jobs`: 1 ..= 256 when given.
pub fn check_jobs(jobs: Option<usize>) -> Result<(), CliError> {
    match jobs {
        Some(n) if n == 0 || n > MAX_JOBS => Err(CliError::Usage(format!(
            "--jobs = {n} is out of range: allowed >= 1 and <= {MAX_JOBS}"
        ))),
        _ => Ok(()),
    }
}

/// A progress bar over `runs` runs, labelled `what`.
pub fn bar(runs: usize, what: &str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(runs as u64), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template(
        "{msg} [{elapsed_precise}] {wide_bar} {pos}/{len} runs, ETA {eta}",
    )
    .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_message(what.to_string());
    bar
}
