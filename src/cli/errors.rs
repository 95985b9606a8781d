//! What a command refuses or fails at, as one error type: `main` prints
//! it, with its status (2 for a refusal, 1 for a failure).

use crate::analysis::AnalysisError;
use crate::app::window::WindowError;
use crate::dynamics::TransitError;
use crate::fem::FemError;
use crate::modal::ModalError;
use crate::plots::PlotError;
use crate::render::headless::RenderError;
use crate::scenario::ScenarioError;
use crate::studies::SweepError;

/// What can go wrong in a command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// Modes, transits, finite elements.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
    #[error(transparent)]
    Plot(#[from] PlotError),
    #[error(
        "{failed} of {total} points could not be computed (at {first}); every other point is written, and the failed ones' rows in sweep.csv say why"
    )]
    PointsFailed {
        failed: usize,
        total: usize,
        first: String,
    },
    #[error("interrupted: {done} of {total} points done; their results are written")]
    Interrupted { done: usize, total: usize },
    #[error(transparent)]
    Window(#[from] WindowError),
    #[error("{flag} {value}: {reason}")]
    Flag {
        flag: &'static str,
        value: String,
        reason: String,
    },
    #[error(transparent)]
    Folder(#[from] crate::files::FolderError),
    #[error(transparent)]
    Clash(#[from] crate::files::PathClash),
    #[error("cannot write to standard output")]
    Stdout(#[source] std::io::Error),
    #[error("cannot write {path}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
}

impl CliError {
    /// The exit status, by one rule: 2 when the request is refused (bad
    /// input, or an answer the program cannot vouch for), 1 when the
    /// machine fails it (a file or standard output cannot be written, no
    /// display, no graphics adapter), 130 when interrupted (as a shell
    /// reports SIGINT). A closed pipe on standard output is not an error
    /// (`main` ends quietly with 0).
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Interrupted { .. } => 130,
            CliError::Folder(crate::files::FolderError::Io { .. }) => 1,
            CliError::Folder(_) | CliError::Clash(_) => 2,
            CliError::Stdout(_) | CliError::Write { .. } | CliError::Window(_) => 1,
            CliError::Scenario(ScenarioError::Write { .. }) => 1,
            CliError::Plot(_) => 1,
            CliError::Render(RenderError::BadSize(..)) => 2,
            CliError::Render(_) => 1,
            CliError::Scenario(_)
            | CliError::Analysis(_)
            | CliError::Flag { .. }
            | CliError::PointsFailed { .. }
            | CliError::Sweep(_) => 2,
        }
    }

    /// Whether this is standard output closed by its reader (`| head`).
    pub fn is_closed_pipe(&self) -> bool {
        matches!(self, CliError::Stdout(e) if e.kind() == std::io::ErrorKind::BrokenPipe)
    }
}

// The analyses' errors, wherever a command meets them directly.
impl From<ModalError> for CliError {
    fn from(e: ModalError) -> CliError {
        CliError::Analysis(e.into())
    }
}

impl From<TransitError> for CliError {
    fn from(e: TransitError) -> CliError {
        CliError::Analysis(e.into())
    }
}

impl From<FemError> for CliError {
    fn from(e: FemError) -> CliError {
        CliError::Analysis(e.into())
    }
}
