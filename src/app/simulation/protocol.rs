//! What the window and the simulation thread say to each other.

use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::analysis::Analysis;
use crate::scenario::Scenario;

/// Simulated seconds per wall second by default: a 40 ms transit in 4 s.
pub const DEFAULT_SLOW_MOTION: f64 = 0.01;

/// What the window asks of the simulation.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// Analyse this scenario and play it from t = 0.
    SetScenario(Box<Scenario>),
    Play,
    Pause,
    /// To the next recorded time step (pauses).
    Step,
    /// Back to t = 0 (keeps playing or paused).
    Reset,
    /// To this time of the record (s; the scrubber), playing or paused.
    Seek(f64),
    /// Simulated seconds per wall second.
    SetSlowMotion(f64),
    /// Wall seconds the transit (to the exit) takes, whatever its length;
    /// `None` returns to the slow-motion rate.
    SetPace(Option<f64>),
    /// Start again at the end.
    SetLooping(bool),
    /// Animate natural mode i (from 0) instead of the transit; `None` returns.
    ShowMode(Option<usize>),
    /// Which comparison curves to compute and send.
    SetComparisons(Comparisons),
    Quit,
}

impl Command {
    /// The command's name, as acknowledged.
    pub fn kind(&self) -> &'static str {
        match self {
            Command::SetScenario(_) => "set scenario",
            Command::Play => "play",
            Command::Pause => "pause",
            Command::Step => "step",
            Command::Reset => "reset",
            Command::Seek(_) => "seek",
            Command::SetSlowMotion(_) => "set slow motion",
            Command::SetPace(_) => "set pace",
            Command::SetLooping(_) => "set looping",
            Command::ShowMode(_) => "show mode",
            Command::SetComparisons(_) => "set comparisons",
            Command::Quit => "quit",
        }
    }
}

pub use crate::analysis::Comparisons;

/// The comparisons a window starts with: the other load model's curve
/// beside the selected one's (the elements and Euler–Bernoulli off).
pub const SHOWN_AT_START: Comparisons = Comparisons {
    other_load_model: true,
    euler: false,
    fem: None,
};

/// What the simulation tells the window besides frames.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// A command was carried out.
    Done(&'static str),
    /// A scenario could not be analysed; the previous one keeps running.
    Failed(String),
    /// A new scenario is analysed; `latency` is from its command to here.
    Prepared { generation: u64, latency: Duration },
    /// What the user should know of analysis `generation`'s result: it has
    /// not converged in Δt or in the modes. Found after it is prepared, off
    /// the simulation thread (each check runs transits of its own), so it
    /// comes later than its `Prepared`, or not at all for a stale one.
    Noted { generation: u64, note: String },
}

/// One frame: the analysis being played and where in it. No result is
/// copied: the scene builder reads the stored histories at `time_s`.
#[derive(Debug, Clone)]
pub struct Frame {
    pub analysis: Arc<Analysis>,
    /// Counts the analyses, from 1.
    pub generation: u64,
    pub comparisons: Comparisons,
    /// The transit's time shown.
    pub time_s: f64,
    /// The wall-clock instant the playback clock read `time_s`.
    pub at: Instant,
    pub playing: bool,
    pub finished: bool,
    /// The mode being animated, if the mode viewer is on, and its phase
    /// (−1 to 1).
    pub mode: Option<usize>,
    pub mode_phase: f64,
}

impl Frame {
    /// The load's position, or `None` once it has left the beam (or in the
    /// mode viewer).
    pub fn load_position_m(&self) -> Option<f64> {
        if self.mode.is_some() {
            return None;
        }
        let shown = self.analysis.shown();
        (self.time_s <= shown.exit_time_s * (1.0 + 1e-12)).then(|| {
            shown
                .load
                .motion
                .position_m(self.time_s)
                .min(self.analysis.scenario.beam.length_m())
        })
    }

    /// The shown transit as CSV: the muzzle's history, then every
    /// observation point's (the columns of `stepbeam run --history`),
    /// after a `#` line of provenance, or, without `comment_line`, with the
    /// provenance beside the file (`NAME.provenance.json`).
    pub fn write_history(&self, path: &std::path::Path, comment_line: bool) -> std::io::Result<()> {
        let model = self.analysis.scenario.load.model;
        let histories: Vec<_> = self
            .analysis
            .probes
            .iter()
            .map(|p| p.history(model).clone())
            .collect();
        let scenario = &self.analysis.scenario;
        let provenance = crate::provenance::Provenance::new(scenario, "the window's Export");
        let comment = crate::export::comment_for(path, &provenance, comment_line)?;
        crate::export::write_history(
            path,
            &comment,
            &scenario.beam,
            self.analysis.shown(),
            &histories,
        )
    }
}
