//! The `stepbeam` program: parses the command line and reports errors.

use std::process::ExitCode;

use clap::Parser;
use stepbeam::cli::{Cli, execute};

/// The program's allocator: a study runs millions of short transits, each
/// setting up and dropping some thirty small buffers, and mimalloc's
/// per-thread free lists serve those at about a tenth of a study's
/// instructions less than the system allocator (glibc's spills them past
/// its per-thread cache). The libraries leave the choice to whoever embeds
/// them; the benchmarks of the studies choose it too, to measure what the
/// program does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> ExitCode {
    ignore_file_size_signal();
    give_mesa_a_runtime_dir();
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

/// Mesa's Vulkan device-select layer looks for a Wayland display under
/// `XDG_RUNTIME_DIR` and prints "error: XDG_RUNTIME_DIR is invalid" twice
/// where there is none (a server, a container, CI), though nothing failed.
/// A run that succeeds must not print "error", so where the variable is
/// missing or not a folder it is pointed at a private one of our own.
fn give_mesa_a_runtime_dir() {
    #[cfg(unix)]
    {
        use std::os::unix::fs::DirBuilderExt;
        let usable =
            std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_dir());
        if usable {
            return;
        }
        // SAFETY: getuid cannot fail and touches no memory of ours.
        let uid = unsafe { libc::getuid() };
        let dir = std::env::temp_dir().join(format!("stepbeam-runtime-{uid}"));
        let made = std::fs::DirBuilder::new().mode(0o700).create(&dir);
        if made.is_ok() || dir.is_dir() {
            // SAFETY: no other thread has started yet: nothing reads the
            // environment concurrently.
            unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
        }
    }
}
