//! The `stepbeam` program: parses the command line and reports errors.

use std::process::ExitCode;

use clap::Parser;
use stepbeam::cli::{Cli, execute};

fn main() -> ExitCode {
    ignore_file_size_signal();
    let cli = Cli::parse();
    match execute(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) if error.is_closed_pipe() => ExitCode::SUCCESS,
        Err(error) => {
            let code = error.exit_code();
            eprintln!("error: {:#}", anyhow::Error::new(error));
            ExitCode::from(code)
        }
    }
}

/// A write beyond the file-size limit (`ulimit -f`) raises SIGXFSZ, whose
/// default action kills the process mid-write, leaving a temporary file
/// behind. Ignored, the write fails with EFBIG instead: the temporary is
/// removed, the target left as it was, and the error reported.
fn ignore_file_size_signal() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to SIG_IGN has no handler to
    // race with; it is done once, before any other thread starts.
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}
