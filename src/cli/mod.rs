//! The command line: `stepbeam modes`, `stepbeam run`, `stepbeam presets`.
//! A thin shell: it reads a scenario, applies the flags over it, calls the
//! library, and prints. Errors go back to `main`, which prints them.

mod compare;
mod flags;
mod modes;
mod out;
mod output;
mod paper;
mod progress;
mod render;
mod run;
mod shape;
mod sweep;

pub use crate::analysis::Method;

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use out::{Out, say};

use crate::analysis::AnalysisError;
use crate::app::panels::{PACE_RANGE_S, SLOW_MOTION_RANGE_MS_PER_S, Source};
use crate::app::window::{Options as WindowOptions, WindowError};
use crate::dynamics::{Kinematics, LoadModel, TransitError};
use crate::fem::{DEFAULT_ELEMENTS_PER_SEGMENT, FemError, MAX_ELEMENTS};
use crate::modal::ModalError;
use crate::model::{BeamTheory, ShearCoefficient};
use crate::plots::PlotError;
use crate::render::headless::RenderError;
use crate::scenario::{
    Draft, KINEMATICS, LOAD_MODELS, NumberField, PRESETS, Scenario, ScenarioError, SolverKey,
    THEORIES,
};
use crate::studies::SweepError;

#[derive(Debug, Parser)]
#[command(
    name = "stepbeam",
    version,
    about = "Stepped Timoshenko beams under a moving load that carries inertia",
    long_about = "Stepped Timoshenko beams under a moving load that carries inertia.\n\n\
        Natural frequencies by the transfer matrix method, the moving-mass transit by \
        Newmark-β on the modes. Without a scenario file every command uses the paper's \
        Table 1 beam: a five-step 4 m gun barrel with 10 kg at 100 m/s."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// The window (the default): the barrel, the projectile and the muzzle
    /// plot live, with panels that change everything.
    Gui(GuiArgs),
    /// Natural frequencies in Hz and rad/s, lowest first (rigid-body modes as 0).
    Modes(ModesArgs),
    /// One transit of the load: the muzzle response at exit, inertial and gravity-only.
    Run(RunArgs),
    /// Every model side by side: frequencies by Timoshenko and Euler transfer
    /// matrices and by finite elements (the paper's Table 4), and their transits.
    Compare(CompareArgs),
    /// The beam at one instant: deflection, rotation, bending moment and
    /// shear force along it, as a table, CSV or JSON, and as a plot.
    Shape(ShapeArgs),
    /// One frame of the transit drawn to PNG, as the window shows it; any
    /// adapter, Mesa's software rasteriser included.
    Render(RenderArgs),
    /// A study over one or two parameters: every point's exit response
    /// under both loads, λ_I, the launch-angle disturbance (and the
    /// observation points' results), as CSV and PNG plots.
    Sweep(SweepArgs),
    /// The paper's studies regenerated into a folder (Table 4, the mass,
    /// speed and acceleration sweeps, the two grids, convergence), with a
    /// report that checks each of its claims against our numbers.
    Paper(PaperArgs),
    /// The built-in scenarios (the paper's beams, and others); with
    /// --write, one of them as a scenario file to start from.
    Presets(PresetsArgs),
    /// Shell completions for bash, zsh, fish, elvish or powershell, to
    /// standard output.
    Completions {
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// The manual page (roff), to standard output: `stepbeam man > stepbeam.1`.
    Man,
}

#[derive(Debug, Args)]
pub struct PresetsArgs {
    /// Write preset NAME as a scenario file (TOML, commented) to FILE.
    #[arg(long, num_args = 2, value_names = ["NAME", "FILE"])]
    pub write: Vec<String>,
}

/// Where the scenario comes from, and the flags every command shares.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    /// Scenario file (TOML, SI units); the paper's Table 1 beam when omitted.
    pub scenario: Option<PathBuf>,
    /// A built-in scenario instead of a file (see `stepbeam presets`).
    #[arg(long, conflicts_with = "scenario")]
    pub preset: Option<String>,
    /// Number of modes (overrides [solver] modes).
    #[arg(long, value_name = "N")]
    pub modes: Option<usize>,
    /// Timoshenko or Euler transfer matrices, or Timoshenko finite elements:
    /// timoshenko | euler | fem (any case; euler-bernoulli too).
    #[arg(long, value_name = "MODEL", value_parser = parse_model)]
    pub model: Option<ModelArg>,
    /// Elements per segment of the finite-element model (default 20).
    #[arg(long, value_name = "N")]
    pub elements_per_segment: Option<usize>,
    /// Shear correction factor k for every segment: a number, or `cowper`.
    #[arg(long, value_name = "K|cowper", value_parser = parse_shear_coefficient)]
    pub shear_coefficient: Option<ShearCoefficient>,
    /// Output format.
    #[arg(long, value_enum, ignore_case = true, default_value_t = Format::Table)]
    pub format: Format,
}

#[derive(Debug, Args)]
pub struct GuiArgs {
    /// Scenario file (TOML, SI units); the paper's Table 1 beam when omitted.
    pub scenario: Option<PathBuf>,
    /// A built-in scenario instead of a file (see `stepbeam presets`).
    #[arg(long, conflicts_with = "scenario")]
    pub preset: Option<String>,
    /// Playback rate to start at: milliseconds of the transit per second
    /// of wall time, from 0.1 to 1000 (real time). Default 10: the paper's
    /// 40 ms transit plays in 4 s.
    #[arg(long, value_name = "MS_PER_S")]
    pub slow_motion: Option<f64>,
    /// A lesson's pace: the transit (t = 0 to the load's exit) lasts this
    /// many seconds on screen, whatever the speed and the beam, from 0.5 to
    /// 600 (e.g. 4; instead of --slow-motion).
    #[arg(long, value_name = "SECONDS", conflicts_with = "slow_motion")]
    pub pace: Option<f64>,
    /// Close after this many frames and print what was drawn (for tests).
    #[arg(long, hide = true, value_name = "N")]
    pub exit_after_frames: Option<u64>,
    /// With --exit-after-frames: print each frame's wall time and caption.
    #[arg(long, hide = true)]
    pub log_frames: bool,
}

#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Write the mass-normalised mode shapes as CSV: x, then φ, ψ, M and Q
    /// of each mode (transfer matrices only).
    #[arg(long, value_name = "FILE.csv")]
    pub shapes: Option<PathBuf>,
    /// Where along the beam (m from the left end) the shapes are written;
    /// by default 201 evenly spaced points and every step of section.
    #[arg(long, value_name = "X,…", value_delimiter = ',', requires = "shapes")]
    pub stations: Vec<f64>,
    /// Write a PNG per mode into this folder: φ and ψ along the beam,
    /// normalised, with the nodes marked (transfer matrices only).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Start CSV files with the header, without the `#` line of provenance
    /// (for Excel and MATLAB's default import); the provenance is then
    /// written beside each file as NAME.provenance.json.
    #[arg(long)]
    pub no_comment: bool,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub load: LoadFlags,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub load: LoadFlags,
    /// Write the time history as CSV: the muzzle (deflection, slope,
    /// velocity) and each observation point (deflection, rotation, velocity,
    /// bending moment, shear force).
    #[arg(long, value_name = "FILE.csv")]
    pub history: Option<PathBuf>,
    /// Write the envelope as CSV: the largest deflection and bending moment
    /// at points along the beam, with the static deflection and their ratio.
    #[arg(long, value_name = "FILE.csv")]
    pub envelope: Option<PathBuf>,
    /// Write the plots into this folder: the right end's (the muzzle's)
    /// and each observation point's deflection history under both load
    /// models, and the envelope along the beam.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Start CSV files with the header, without the `#` line of provenance
    /// (for Excel and MATLAB's default import); the provenance is then
    /// written beside each file as NAME.provenance.json.
    #[arg(long)]
    pub no_comment: bool,
}

/// The load and time-integration flags of `run`, `compare`, `shape` and
/// `render`.
#[derive(Debug, Args)]
pub struct LoadFlags {
    /// Load model reported as the result (both are computed for λ_I):
    /// inertial | gravity, as in the scenario's `[load] model`.
    #[arg(long = "load", value_name = "MODEL", value_parser = parse_load_model)]
    pub load_model: Option<LoadModel>,
    /// Path slope in the Coriolis and tangential terms: paper | centreline,
    /// as in the scenario's `[load] kinematics`.
    #[arg(long, value_name = "KINEMATICS", value_parser = parse_kinematics)]
    pub kinematics: Option<Kinematics>,
    /// Mass of the moving load (kg).
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    pub mass: Option<f64>,
    /// Speed of the load at the start (m/s).
    #[arg(long, value_name = "M_PER_S", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Constant acceleration of the load (m/s²).
    #[arg(long, value_name = "M_PER_S2", allow_negative_numbers = true)]
    pub acceleration: Option<f64>,
    /// Start position of the load, from the left end (m).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub start: Option<f64>,
    /// Gravitational acceleration (m/s²).
    #[arg(long, value_name = "M_PER_S2", allow_negative_numbers = true)]
    pub gravity: Option<f64>,
    /// The length the mass bears on, centred on its position (m; 0 = a
    /// point, as in the paper).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub contact_length: Option<f64>,
    /// The load's travel from a table, CSV with the columns
    /// time_s,position_m (interior ballistics gives one); it sets the
    /// speed and acceleration, so neither may be given with it.
    #[arg(long, value_name = "FILE.csv")]
    pub travel: Option<PathBuf>,
    /// A follower of the load: OFFSET,MASS (m behind it along the path,
    /// kg), repeatable for a train; replaces the scenario's followers.
    #[arg(long = "follower", value_name = "OFFSET_M,MASS_KG", value_parser = parse_follower)]
    pub followers: Vec<crate::dynamics::Follower>,
    /// The beam's own weight (and its attachments') loads it too: the
    /// transit runs over its static droop, and the results give both the
    /// total and the part due to the load.
    #[arg(long)]
    pub self_weight: bool,
    /// The bore's elevation above the horizontal (degrees, −90 to 90):
    /// gravity's part across the beam is g·cos(elevation).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub elevation: Option<f64>,
    /// A sprung mass on a spring and damper above the load (kg; 0 = none).
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    pub sprung_mass: Option<f64>,
    /// The suspension's spring under the sprung mass (N/m).
    #[arg(long, value_name = "N_PER_M", allow_negative_numbers = true)]
    pub suspension_stiffness: Option<f64>,
    /// The suspension's damper (N·s/m).
    #[arg(long, value_name = "N_S_PER_M", allow_negative_numbers = true)]
    pub suspension_damping: Option<f64>,
    /// Time step Δt (s).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub time_step: Option<f64>,
    /// Newmark β (1/4 with γ = 1/2: the average acceleration rule).
    #[arg(long, value_name = "BETA", allow_negative_numbers = true)]
    pub beta: Option<f64>,
    /// Newmark γ.
    #[arg(long, value_name = "GAMMA", allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Modal damping ratio ζ of every mode.
    #[arg(long, value_name = "ZETA", allow_negative_numbers = true)]
    pub damping_ratio: Option<f64>,
    /// Free vibration to follow after the exit (s).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub free_vibration: Option<f64>,
    /// An observation point, m from the left end (repeatable; replaces the
    /// scenario's `probes`). Default: the free end, else midspan.
    #[arg(long = "probe", value_name = "X_M", allow_negative_numbers = true)]
    pub probes: Vec<f64>,
}

/// `--follower 2.5,10`: the offset (m) and the mass (kg).
fn parse_follower(text: &str) -> Result<crate::dynamics::Follower, String> {
    let (offset, mass) = text
        .split_once(',')
        .ok_or_else(|| format!("expected OFFSET_M,MASS_KG such as 2.5,10, got {text:?}"))?;
    let number = |t: &str, what: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("the {what} {t:?} is not a number"))
    };
    Ok(crate::dynamics::Follower {
        offset_m: number(offset, "offset")?,
        mass_kg: number(mass, "mass")?,
    })
}

/// The `--vary` help: the form, and every name a study can vary.
fn vary_help() -> String {
    format!(
        "A parameter and its values: NAME=FROM:TO:STEP (TO included) or NAME=V1,V2,…; \
         once or twice (a grid). NAME is one of: {}",
        crate::studies::parameter_names()
    )
}

/// `stepbeam sweep`: a one- or two-parameter study.
#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub load: LoadFlags,
    /// A parameter and its values (the help lists the names from the
    /// scenario's own fields, so it cannot drift from them).
    #[arg(
        long = "vary",
        value_name = "NAME=FROM:TO:STEP",
        required = true,
        help = vary_help()
    )]
    pub vary: Vec<String>,
    /// The folder for sweep.csv and the plots (made if missing).
    #[arg(long, value_name = "DIR", default_value = "sweep")]
    pub output: PathBuf,
    /// Plot this result column (repeatable), e.g. probe1_dynamic_amplification,
    /// instead of the default figures.
    #[arg(long = "plot", value_name = "COLUMN")]
    pub plots: Vec<String>,
    /// Write the CSV only.
    #[arg(long)]
    pub no_plots: bool,
    /// Draw a speed axis as the speed parameter α = v/v_cr of Frýba, with
    /// v_cr = ω₁L/π (the speed whose load crosses in half a period of the
    /// first mode); the first --vary must be the speed.
    #[arg(long)]
    pub speed_parameter: bool,
    /// Start CSV files with the header, without the `#` line of provenance
    /// (for Excel and MATLAB's default import); the provenance is then
    /// written beside each file as NAME.provenance.json.
    #[arg(long)]
    pub no_comment: bool,
}

/// `stepbeam paper`: the paper's studies and a report of its claims.
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// The folder for the report, the CSVs and the figures (made if missing).
    #[arg(long, value_name = "DIR", default_value = "paper")]
    pub output: PathBuf,
    /// Modes of the transfer-matrix transits (the paper does not say; the
    /// independent reference figures of docs/verification.md use 6).
    #[arg(long, value_name = "N", default_value_t = 8)]
    pub modes: usize,
}

/// `stepbeam render`: one frame of the transit as PNG.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("when").required(true).args(["time", "at_exit"])))]
pub struct RenderArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub load: LoadFlags,
    /// The time to show (s from the load's start); after the exit the beam
    /// vibrates freely.
    #[arg(long, value_name = "T_S", allow_negative_numbers = true)]
    pub time: Option<f64>,
    /// Show the moment the load leaves the muzzle.
    #[arg(long)]
    pub at_exit: bool,
    /// The PNG to write.
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
    /// Image size in pixels.
    #[arg(long, value_name = "WxH", default_value = "1280x720", value_parser = parse_size)]
    pub size: [u32; 2],
    /// How many times deflections are drawn (default: the largest muzzle
    /// deflection of the transit shown at 8 % of the length).
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub exaggeration: Option<f64>,
    /// Camera yaw and pitch in degrees, and optionally a distance factor
    /// (1 = the default framing).
    #[arg(long, value_name = "YAW,PITCH[,DISTANCE]", allow_negative_numbers = true, value_parser = parse_camera)]
    pub camera: Option<[f32; 3]>,
    /// Curves of the plot, from: inertial, gravity, euler, fem — at the
    /// muzzle, or where the right end is held at each observation point
    /// (`--probe`).
    #[arg(long, value_delimiter = ',', value_enum, ignore_case = true, default_values = ["inertial", "gravity"])]
    pub curves: Vec<CurveArg>,
    /// Draw the whole tube instead of the quarter cutaway.
    #[arg(long)]
    pub no_cutaway: bool,
    /// The view: 3d (perspective, from in front of the muzzle and above)
    /// or side (the side elevation, in parallel projection).
    #[arg(long, value_enum, ignore_case = true, default_value_t = ViewArg::ThreeD)]
    pub view: ViewArg,
    /// Draw natural mode N (from 1) instead of the transit: its shape on the
    /// beam, and φ(x) and ψ(x) along it in the plot with its nodes.
    #[arg(long, value_name = "N")]
    pub mode: Option<usize>,
}

#[derive(Debug, Args)]
pub struct ShapeArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub load: LoadFlags,
    /// The time (s from the load's start); after the exit the beam
    /// vibrates freely. The recorded step nearest it is shown.
    #[arg(long, value_name = "T_S", allow_negative_numbers = true)]
    pub time: Option<f64>,
    /// The moment the load leaves the beam (the default).
    #[arg(long, conflicts_with = "time")]
    pub at_exit: bool,
    /// Where along the beam (m from the left end); by default every L/40
    /// and every step of section.
    #[arg(
        long,
        value_name = "X,…",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub stations: Vec<f64>,
    /// Also draw the four fields along the beam to this PNG.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ViewArg {
    #[value(name = "3d")]
    ThreeD,
    Side,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CurveArg {
    Inertial,
    Gravity,
    Euler,
    /// The finite-element reference (20 elements per segment).
    Fem,
}

fn parse_size(text: &str) -> Result<[u32; 2], String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WIDTHxHEIGHT such as 1280x720, got {text:?}"))?;
    let parse = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|_| format!("expected WIDTHxHEIGHT in whole pixels, got {text:?}"))
    };
    Ok([parse(w)?, parse(h)?])
}

fn parse_camera(text: &str) -> Result<[f32; 3], String> {
    let parts: Vec<&str> = text.split(',').collect();
    if !(2..=3).contains(&parts.len()) {
        return Err(format!(
            "expected YAW,PITCH or YAW,PITCH,DISTANCE, got {text:?}"
        ));
    }
    let mut out = [0.0, 0.0, 1.0];
    for (slot, part) in out.iter_mut().zip(&parts) {
        *slot = part
            .trim()
            .parse::<f32>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("expected numbers in YAW,PITCH[,DISTANCE], got {text:?}"))?;
    }
    if out[2] <= 0.0 {
        return Err(format!(
            "the distance factor must be greater than 0, got {}",
            out[2]
        ));
    }
    Ok(out)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    Table,
    Csv,
    Json,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelArg {
    Timoshenko,
    Euler,
    Fem,
}

/// `--model`: a theory by the scenario's names, or the finite elements.
fn parse_model(text: &str) -> Result<ModelArg, String> {
    if ["fem", "finite-elements", "finite_elements"]
        .contains(&text.trim().to_ascii_lowercase().as_str())
    {
        return Ok(ModelArg::Fem);
    }
    match THEORIES.parse(text) {
        Some(BeamTheory::Timoshenko) => Ok(ModelArg::Timoshenko),
        Some(BeamTheory::Euler) => Ok(ModelArg::Euler),
        None => Err(format!(
            "expected {} or fem, got {text:?}",
            THEORIES.listed()
        )),
    }
}

/// `--load`: the names of the scenario's `[load] model`.
fn parse_load_model(text: &str) -> Result<LoadModel, String> {
    LOAD_MODELS
        .parse(text)
        .ok_or_else(|| format!("expected {}, got {text:?}", LOAD_MODELS.listed()))
}

/// `--kinematics`: the names of the scenario's `[load] kinematics`.
fn parse_kinematics(text: &str) -> Result<Kinematics, String> {
    KINEMATICS
        .parse(text)
        .ok_or_else(|| format!("expected {}, got {text:?}", KINEMATICS.listed()))
}

fn parse_shear_coefficient(text: &str) -> Result<ShearCoefficient, String> {
    if text.eq_ignore_ascii_case("cowper") {
        return Ok(ShearCoefficient::Cowper);
    }
    text.parse::<f64>()
        .map(ShearCoefficient::Value)
        .map_err(|_| format!("expected a number or \"cowper\", got {text:?}"))
}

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

/// `stepbeam presets`: the list, or one written out to start from.
fn presets(args: &PresetsArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let [name, file] = args.write.as_slice() else {
        for p in PRESETS {
            say!(out, "{:<20} {}", p.name, p.description);
        }
        return Ok(());
    };
    let Some(preset) = PRESETS.iter().find(|p| p.name == name) else {
        return Err(CliError::Flag {
            flag: "--write",
            value: name.clone(),
            reason: format!(
                "no such preset; the presets are {}",
                PRESETS
                    .iter()
                    .map(|p| p.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        });
    };
    let path = std::path::Path::new(file);
    if path.exists() {
        return Err(CliError::Flag {
            flag: "--write",
            value: file.clone(),
            reason: "the file exists; stepbeam does not overwrite a scenario: name a new file"
                .into(),
        });
    }
    crate::files::write_bytes(path, preset.toml.as_bytes()).map_err(|source| CliError::Write {
        path: file.clone(),
        source,
    })?;
    say!(out, "wrote {file} (preset {name}: {})", preset.description);
    Ok(())
}

/// Runs the parsed command line, its results to standard output.
pub fn execute(cli: Cli) -> Result<(), CliError> {
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    let mut out = Out::new(&mut lock);
    let result = execute_to(cli, &mut out);
    // A failed write to standard output is reported after the command's own
    // error, if it had one (that one matters more).
    let written = out.finish();
    result?;
    written.map_err(CliError::Stdout)
}

fn execute_to(cli: Cli, out: &mut Out<'_>) -> Result<(), CliError> {
    match cli.command {
        None => gui(
            &GuiArgs {
                scenario: None,
                preset: None,
                slow_motion: None,
                pace: None,
                exit_after_frames: None,
                log_frames: false,
            },
            out,
        ),
        Some(Command::Gui(args)) => gui(&args, out),
        Some(Command::Presets(args)) => presets(&args, out),
        Some(Command::Completions { shell }) => {
            let mut command = <Cli as clap::CommandFactory>::command();
            clap_complete::generate(shell, &mut command, "stepbeam", out);
            Ok(())
        }
        Some(Command::Man) => {
            let command = <Cli as clap::CommandFactory>::command();
            clap_mangen::Man::new(command)
                .render(out)
                .map_err(CliError::Stdout)
        }
        Some(Command::Modes(args)) => modes::execute(&args, out),
        Some(Command::Shape(args)) => shape::execute(&args, out),
        Some(Command::Run(args)) => run::execute(&args, out),
        Some(Command::Compare(args)) => compare::execute(&args, out),
        Some(Command::Render(args)) => render::execute(&args, out),
        Some(Command::Sweep(args)) => sweep::execute(&args, out),
        Some(Command::Paper(args)) => paper::execute(&args, out),
    }
}

fn gui(args: &GuiArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let (draft, source) = match (&args.scenario, &args.preset) {
        (Some(path), _) => (Draft::from_file(path)?, Source::File(path.clone())),
        (None, Some(name)) => (Draft::preset(name)?, Source::Preset(name.clone())),
        (None, None) => (Draft::preset("paper")?, Source::Preset("paper".into())),
    };
    let scenario = draft.validate()?;
    let (slowest, fastest) = SLOW_MOTION_RANGE_MS_PER_S;
    let slow_motion_ms_per_s = match args.slow_motion {
        None => WindowOptions::default().slow_motion_ms_per_s,
        Some(rate) if (slowest..=fastest).contains(&rate) => rate,
        Some(rate) => {
            return Err(CliError::Flag {
                flag: "--slow-motion",
                value: crate::text::number(rate),
                reason: format!(
                    "must be from {slowest} to {fastest} ms of the transit per second (1000 is real time)"
                ),
            });
        }
    };
    let (shortest, longest) = PACE_RANGE_S;
    let pace_s = match args.pace {
        Some(pace) if !(shortest..=longest).contains(&pace) => {
            return Err(CliError::Flag {
                flag: "--pace",
                value: crate::text::number(pace),
                reason: format!("must be from {shortest} to {longest} s for the transit"),
            });
        }
        pace => pace,
    };
    let options = WindowOptions {
        source,
        slow_motion_ms_per_s,
        pace_s,
        exit_after_frames: args.exit_after_frames,
        log_frames: args.log_frames,
    };
    let summary = crate::app::window::run(scenario, options)?;
    if args.exit_after_frames.is_some() {
        say!(
            out,
            "drew {} frames on {}, {:.2} ms each on average{}",
            summary.frames,
            summary.adapter,
            summary.mean_frame.as_secs_f64() * 1e3,
            summary
                .last_scenario_latency
                .map_or(String::new(), |l| format!(
                    "; scenario analysed in {:.3} ms",
                    l.as_secs_f64() * 1e3
                ))
        );
        for (wall_s, caption) in &summary.frame_log {
            say!(out, "frame at {wall_s:.4} s: {caption}");
        }
    }
    Ok(())
}

/// The scenario file, preset or default, with the shared flags applied over
/// it; `extra` applies the command's own flags before the one validation.
pub(crate) fn load_scenario(
    args: &ScenarioArgs,
    extra: impl FnOnce(&mut Draft),
) -> Result<Loaded, CliError> {
    let (mut draft, source) = match (&args.scenario, &args.preset) {
        (Some(path), _) => (Draft::from_file(path)?, path.display().to_string()),
        (None, Some(name)) => (Draft::preset(name)?, format!("preset {name}")),
        (None, None) => (
            Draft::preset("paper")?,
            "the paper's Table 1 beam (built in)".to_string(),
        ),
    };
    if let Some(n) = args.modes {
        draft.set_from_flag(NumberField::Solver(SolverKey::Modes), n as f64);
    }
    // The finite elements are Timoshenko's; the transfer matrices either theory.
    match args.model {
        Some(ModelArg::Timoshenko | ModelArg::Fem) => {
            draft.scenario.solver.theory = BeamTheory::Timoshenko
        }
        Some(ModelArg::Euler) => draft.scenario.solver.theory = BeamTheory::Euler,
        None => {}
    }
    if let Some(k) = args.shear_coefficient {
        draft.scenario.material.shear_coefficient = k;
        for s in &mut draft.scenario.beam.segments {
            s.material.shear_coefficient = k;
        }
        draft.set_origin("material.shear_coefficient", "--shear-coefficient");
    }
    extra(&mut draft);
    let scenario = draft.validate()?;
    let elements_per_segment = args
        .elements_per_segment
        .unwrap_or(DEFAULT_ELEMENTS_PER_SEGMENT);
    let limit = MAX_ELEMENTS / scenario.beam.segments.len();
    if !(1..=limit).contains(&elements_per_segment) {
        return Err(CliError::Flag {
            flag: "--elements-per-segment",
            value: elements_per_segment.to_string(),
            reason: format!("must be a whole number from 1 to {limit} for this beam"),
        });
    }
    let method = match args.model {
        Some(ModelArg::Fem) => Method::FiniteElements {
            elements_per_segment,
        },
        _ => Method::TransferMatrix(scenario.solver.theory),
    };
    Ok(Loaded {
        scenario,
        source,
        method,
        elements_per_segment,
        file: args.scenario.clone(),
    })
}

/// A checked scenario, where it came from, and how to analyse it.
pub(crate) struct Loaded {
    pub scenario: Scenario,
    pub source: String,
    pub method: Method,
    /// For the finite elements, whether or not they are the method.
    pub elements_per_segment: usize,
    /// The scenario's file, where it came from one.
    pub file: Option<PathBuf>,
}

impl Loaded {
    /// Every file read for the scenario (the scenario, its travel table),
    /// named for a refusal: no output may replace one.
    pub fn inputs(&self) -> Vec<(&'static str, &std::path::Path)> {
        let travel = self.scenario.load.motion.travel.as_ref();
        self.file
            .iter()
            .map(|p| ("the scenario", p.as_path()))
            .chain(
                travel
                    .and_then(|t| t.source.as_deref())
                    .map(|p| ("the travel table", p)),
            )
            .collect()
    }
}
