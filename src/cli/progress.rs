//! Long studies on a terminal: a progress bar (indicatif, drawn only when
//! stderr is a terminal) and Ctrl-C, which stops the study between points
//! and keeps the points done.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

use super::CliError;
use crate::studies::{StreamSummary, Sweep, SweepResult};

/// Set by Ctrl-C.
static CANCEL: AtomicBool = AtomicBool::new(false);

/// Installs the Ctrl-C handler once; a second install (another study in the
/// same run) keeps the first. Called before the sweep is checked, so that a
/// Ctrl-C at any time ends it cleanly.
pub fn catch_interrupt() {
    let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::SeqCst));
}

/// Runs `sweep` with a progress bar labelled `what`; the time it took.
pub fn run(sweep: &Sweep, what: &str) -> Result<(SweepResult, Duration), CliError> {
    catch_interrupt();
    let bar = bar(sweep, what);
    let started = Instant::now();
    let result = sweep.run(&|_| bar.inc(1), &CANCEL);
    bar.finish_and_clear();
    Ok((result?, started.elapsed()))
}

/// The same, the points streamed to the CSV at `path` as they finish.
pub fn run_streamed(
    sweep: &Sweep,
    what: &str,
    path: &std::path::Path,
    comment: &str,
) -> Result<(StreamSummary, Duration), CliError> {
    catch_interrupt();
    let bar = bar(sweep, what);
    let started = Instant::now();
    let summary =
        crate::export::write_sweep_streamed(path, comment, sweep, &|_| bar.inc(1), &CANCEL)
            .map_err(|source| CliError::Write {
                path: path.display().to_string(),
                source,
            })?;
    bar.finish_and_clear();
    Ok((summary, started.elapsed()))
}

fn bar(sweep: &Sweep, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(sweep.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{msg:>14} [{bar:40}] {pos}/{len} points, {per_sec}, {eta} left",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}
