//! The simulation thread: it owns the solver, takes [`Command`]s over a
//! channel, steps the Newmark transit in simulated time at the slow-motion
//! factor, and sends [`Frame`]s over a bounded channel. The window takes the
//! newest frame each redraw; neither side ever waits on the other (a full
//! frame channel drops the frame, the thread never blocks on it).
//!
//! A new scenario recomputes the modes and the comparison transits and
//! restarts the transit; the window keeps drawing the last frame meanwhile.

use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, SyncSender, TrySendError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::dynamics::{
    ExitResponse, LoadComparison, LoadModel, MuzzleSample, ProbeHistory, ProbeSummary, Transit,
    TransitResult, summarise,
};
use crate::fem::{self, DEFAULT_ELEMENTS_PER_SEGMENT, FemBeam};
use crate::modal::{ModalValue, ModeSet};
use crate::model::BeamTheory;
use crate::render::{BeamGeometry, PlotCurve, SNAPSHOT_STATIONS, Snapshot, colors, probes_to_plot};
use crate::scenario::Scenario;
use crate::statics::StaticBeam;

/// Simulated seconds per wall second by default: a 40 ms transit in 4 s.
pub const DEFAULT_SLOW_MOTION: f64 = 0.01;

/// What the window asks of the simulation.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// Recompute everything for this scenario and restart the transit.
    SetScenario(Box<Scenario>),
    Play,
    Pause,
    /// One Newmark step (pauses).
    Step,
    /// Back to t = 0 (keeps playing or paused).
    Reset,
    /// Simulated seconds per wall second.
    SetSlowMotion(f64),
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
            Command::SetSlowMotion(_) => "set slow motion",
            Command::SetLooping(_) => "set looping",
            Command::ShowMode(_) => "show mode",
            Command::SetComparisons(_) => "set comparisons",
            Command::Quit => "quit",
        }
    }
}

/// Ghost curves on the muzzle plot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Comparisons {
    pub gravity_only: bool,
    pub euler: bool,
    pub fem: bool,
}

impl Default for Comparisons {
    fn default() -> Self {
        Comparisons {
            gravity_only: true,
            euler: false,
            fem: false,
        }
    }
}

/// What the simulation tells the window besides frames.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// A command was carried out.
    Done(&'static str),
    /// A scenario could not be analysed; the previous one keeps running.
    Failed(String),
    /// A new scenario is analysed; `latency` is from its command to here.
    Prepared { generation: u64, latency: Duration },
}

/// Everything about one analysed scenario that frames share.
#[derive(Debug, Clone)]
pub struct Prepared {
    pub generation: u64,
    pub scenario: Scenario,
    pub geometry: BeamGeometry,
    pub frequencies_hz: Vec<f64>,
    /// The same modes on an Euler–Bernoulli beam, when that comparison is
    /// on (and the scenario's own theory is not Euler already).
    pub euler_frequencies_hz: Option<Vec<f64>>,
    /// The finite-element reference's, when that comparison is on.
    pub fem_frequencies_hz: Option<Vec<f64>>,
    pub exit_time_s: f64,
    pub end_time_s: f64,
    pub inertial_exit: ExitResponse,
    pub gravity_exit: ExitResponse,
    pub inertia_coefficient_percent: Option<f64>,
    /// The comparison curves, whole; the plot cuts them at the frame's time.
    pub ghosts: Vec<PlotCurve>,
    /// Whether the right end moves: where it is held, the muzzle curves are
    /// flat at 0 and left out.
    pub muzzle_moves: bool,
    /// The observation points' deflection curves of the shown transit, whole.
    pub probe_curves: Vec<PlotCurve>,
    /// Every observation point's peak, static maximum and amplification.
    pub probe_summaries: Vec<ProbeSummary>,
    /// The largest muzzle deflection of the shown transit (for the exaggeration).
    pub max_deflection_m: f64,
    /// The shown transit's muzzle history, whole (for CSV export).
    pub history: Arc<TransitResult>,
    /// Every observation point's histories of the shown transit (for CSV export).
    pub probe_histories: Vec<ProbeHistory>,
}

impl Prepared {
    /// The shown transit as CSV: the muzzle's history, then every
    /// observation point's (the columns of `stepbeam run --history`).
    pub fn write_history(&self, path: &std::path::Path) -> std::io::Result<()> {
        crate::export::write_history(path, &self.history, &self.probe_histories)
    }
}

/// One frame's worth of state.
#[derive(Debug, Clone)]
pub struct Frame {
    pub prepared: Arc<Prepared>,
    pub time_s: f64,
    pub load_position_m: Option<f64>,
    pub snapshot: Snapshot,
    pub muzzle: MuzzleSample,
    /// (t, muzzle deflection) so far.
    pub curve: Arc<Vec<(f64, f64)>>,
    pub playing: bool,
    pub finished: bool,
    /// The mode being animated, if the mode viewer is on.
    pub mode: Option<usize>,
}

/// The window's end of the channels.
pub struct Simulation {
    commands: Sender<(Command, Instant)>,
    frames: Receiver<Frame>,
    events: Receiver<Event>,
    thread: Option<JoinHandle<()>>,
}

impl Simulation {
    /// Starts the thread on `scenario`; `wake` is called (from the thread)
    /// whenever there is a new frame or event, to ask for a repaint.
    pub fn spawn(scenario: Scenario, wake: impl Fn() + Send + 'static) -> Simulation {
        let (command_tx, command_rx) = mpsc::channel();
        // Two frames in flight at most: a slow window drops, never stalls, the thread.
        let (frame_tx, frame_rx) = mpsc::sync_channel(2);
        let (event_tx, event_rx) = mpsc::channel();
        let thread = std::thread::Builder::new()
            .name("stepbeam simulation".into())
            .spawn(move || {
                Worker {
                    commands: command_rx,
                    frames: frame_tx,
                    events: event_tx,
                    wake: Box::new(wake),
                    settings: Settings::default(),
                    generation: 0,
                }
                .run(scenario)
            })
            .expect("the OS starts a thread");
        Simulation {
            commands: command_tx,
            frames: frame_rx,
            events: event_rx,
            thread: Some(thread),
        }
    }

    pub fn send(&self, command: Command) {
        // A send fails only once the thread has ended; nothing to do then.
        let _ = self.commands.send((command, Instant::now()));
    }

    /// The newest frame, if any arrived since the last call.
    pub fn latest_frame(&self) -> Option<Frame> {
        self.frames.try_iter().last()
    }

    pub fn events(&self) -> Vec<Event> {
        self.events.try_iter().collect()
    }

    /// Waits (for tests) for a frame matching `accept`.
    pub fn wait_for_frame(
        &self,
        timeout: Duration,
        accept: impl Fn(&Frame) -> bool,
    ) -> Option<Frame> {
        let deadline = Instant::now() + timeout;
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.frames.recv_timeout(left) {
                Ok(frame) if accept(&frame) => return Some(frame),
                Ok(_) => {}
                Err(_) => return None,
            }
        }
        None
    }

    /// Waits (for tests) for an event matching `accept`.
    pub fn wait_for_event(
        &self,
        timeout: Duration,
        accept: impl Fn(&Event) -> bool,
    ) -> Option<Event> {
        let deadline = Instant::now() + timeout;
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.events.recv_timeout(left) {
                Ok(event) if accept(&event) => return Some(event),
                Ok(_) => {}
                Err(_) => return None,
            }
        }
        None
    }
}

impl Drop for Simulation {
    fn drop(&mut self) {
        self.send(Command::Quit);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// Playback settings that survive a new scenario.
#[derive(Debug, Clone, Copy)]
struct Settings {
    playing: bool,
    slow_motion: f64,
    looping: bool,
    mode: Option<usize>,
    comparisons: Comparisons,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            playing: true,
            slow_motion: DEFAULT_SLOW_MOTION,
            looping: true,
            mode: None,
            comparisons: Comparisons::default(),
        }
    }
}

/// What ends the playing of one scenario.
enum Next {
    Scenario(Box<Scenario>, Instant),
    Quit,
}

struct Worker {
    commands: Receiver<(Command, Instant)>,
    frames: SyncSender<Frame>,
    events: Sender<Event>,
    wake: Box<dyn Fn() + Send>,
    settings: Settings,
    generation: u64,
}

/// Frames are sent at most this often.
const FRAME_INTERVAL: Duration = Duration::from_millis(8);
/// Pause at the end of a transit before looping.
const LOOP_PAUSE: Duration = Duration::from_millis(900);

impl Worker {
    fn run(mut self, first: Scenario) {
        let mut pending = Some((Box::new(first), Instant::now()));
        let mut current: Option<(Arc<Prepared>, ModeSet)> = None;
        while let Some((scenario, asked_at)) = pending.take() {
            match self.prepare(*scenario) {
                Ok((prepared, modes)) => {
                    let _ = self.events.send(Event::Prepared {
                        generation: prepared.generation,
                        latency: asked_at.elapsed(),
                    });
                    current = Some((prepared, modes));
                }
                Err(reason) => {
                    let _ = self.events.send(Event::Failed(reason));
                    (self.wake)();
                    if current.is_none() {
                        // Nothing to play: wait for a scenario that works.
                        match self.wait_for_scenario() {
                            Next::Scenario(s, at) => pending = Some((s, at)),
                            Next::Quit => return,
                        }
                        continue;
                    }
                }
            }
            let Some((prepared, modes)) = &current else {
                return;
            };
            match self.play(prepared, modes) {
                Next::Scenario(s, at) => pending = Some((s, at)),
                Next::Quit => return,
            }
        }
    }

    fn wait_for_scenario(&mut self) -> Next {
        loop {
            match self.commands.recv() {
                Ok((Command::SetScenario(s), at)) => return Next::Scenario(s, at),
                Ok((Command::Quit, _)) | Err(_) => return Next::Quit,
                Ok((other, _)) => {
                    self.apply_setting(&other);
                    let _ = self.events.send(Event::Done(other.kind()));
                }
            }
        }
    }

    /// Settings that need no transit.
    fn apply_setting(&mut self, command: &Command) {
        match command {
            Command::Play => self.settings.playing = true,
            Command::Pause | Command::Step => self.settings.playing = false,
            Command::SetSlowMotion(f) if f.is_finite() && *f > 0.0 => {
                self.settings.slow_motion = *f
            }
            Command::SetLooping(l) => self.settings.looping = *l,
            Command::ShowMode(m) => self.settings.mode = *m,
            Command::SetComparisons(c) => self.settings.comparisons = *c,
            _ => {}
        }
    }

    /// Modes, the whole transit under both loads, and the comparison curves.
    fn prepare(&mut self, scenario: Scenario) -> Result<(Arc<Prepared>, ModeSet), String> {
        let errors = scenario.validate();
        if let Some(e) = errors.first() {
            return Err(e.to_string());
        }
        let modes = ModeSet::compute(
            &scenario.beam,
            scenario.solver.theory,
            scenario.solver.mode_count,
        )
        .map_err(|e| e.to_string())?;
        let transit = &scenario.solver.transit;
        let both =
            LoadComparison::run(&modes, &scenario.load, transit).map_err(|e| e.to_string())?;
        let shown = both.of(scenario.load.model).clone();
        let mut ghosts = Vec::new();
        let c = self.settings.comparisons;
        let other = match scenario.load.model {
            LoadModel::Inertial => (&both.gravity_only, "gravity only", colors::GRAVITY_ONLY),
            LoadModel::GravityOnly => (&both.inertial, "inertial", colors::INERTIAL),
        };
        if c.gravity_only && both.muzzle_moves {
            ghosts.push(PlotCurve::muzzle_history(
                other.1,
                other.2,
                other.0,
                f64::INFINITY,
                true,
            ));
        }
        // A comparison adds its column to the frequency table, and its ghost
        // curve where the muzzle moves.
        let mut euler_frequencies_hz = None;
        if c.euler && scenario.solver.theory != BeamTheory::Euler {
            let euler = ModeSet::compute(
                &scenario.beam,
                BeamTheory::Euler,
                scenario.solver.mode_count,
            )
            .map_err(|e| e.to_string())?;
            euler_frequencies_hz = Some(euler.frequencies_hz());
            if both.muzzle_moves {
                let result = crate::dynamics::simulate(&euler, &scenario.load, transit)
                    .map_err(|e| e.to_string())?;
                ghosts.push(PlotCurve::muzzle_history(
                    "Euler–Bernoulli",
                    colors::EULER,
                    &result,
                    f64::INFINITY,
                    true,
                ));
            }
        }
        let mut fem_frequencies_hz = None;
        if c.fem {
            let model = FemBeam::new(
                &scenario.beam,
                BeamTheory::Timoshenko,
                DEFAULT_ELEMENTS_PER_SEGMENT,
            )
            .map_err(|e| e.to_string())?;
            fem_frequencies_hz = Some(
                fem::fem_modes(&model, scenario.solver.mode_count)
                    .map_err(|e| e.to_string())?
                    .frequencies_hz(),
            );
            if both.muzzle_moves {
                let result =
                    fem::simulate(&model, &scenario.load, transit).map_err(|e| e.to_string())?;
                ghosts.push(PlotCurve::muzzle_history(
                    "finite elements",
                    colors::FEM,
                    &result,
                    f64::INFINITY,
                    true,
                ));
            }
        }
        self.generation += 1;
        let positions_m = scenario.probe_positions_m();
        let probe_histories: Vec<ProbeHistory> = positions_m
            .iter()
            .map(|&x| ProbeHistory::of(&shown, &modes, x))
            .collect();
        let statics = StaticBeam::new(&scenario.beam, scenario.solver.theory);
        let probe_summaries = summarise(&shown, &probe_histories, &statics);
        // The same points, in the same order, as the renderer's pins.
        let plotted_m = probes_to_plot(&positions_m, modes.length_m(), both.muzzle_moves);
        let probe_curves: Vec<PlotCurve> = probe_histories
            .iter()
            .filter(|h| plotted_m.contains(&h.x_m))
            .enumerate()
            .map(|(i, h)| PlotCurve::probe_history(colors::probe(i), &shown, h, f64::INFINITY))
            .collect();
        // For the exaggeration: the muzzle, or the probes where it is held.
        let max_deflection_m = shown
            .muzzle
            .iter()
            .map(|m| m.deflection_m.abs())
            .chain(
                probe_curves
                    .iter()
                    .flat_map(|c| c.points.iter().map(|p| p.1.abs())),
            )
            .fold(0.0, f64::max);
        let prepared = Prepared {
            generation: self.generation,
            geometry: BeamGeometry::of(&scenario.beam),
            frequencies_hz: modes.frequencies_hz(),
            euler_frequencies_hz,
            fem_frequencies_hz,
            exit_time_s: shown.exit_time_s,
            end_time_s: shown.times_s.last().copied().unwrap_or(shown.exit_time_s),
            inertial_exit: both.inertial.exit(),
            gravity_exit: both.gravity_only.exit(),
            inertia_coefficient_percent: both.inertia_coefficient_percent(),
            ghosts,
            muzzle_moves: both.muzzle_moves,
            probe_curves,
            probe_summaries,
            max_deflection_m,
            history: Arc::new(shown),
            probe_histories,
            scenario,
        };
        Ok((Arc::new(prepared), modes))
    }

    /// Plays one prepared scenario until a new one (or quit) arrives.
    fn play(&mut self, prepared: &Arc<Prepared>, modes: &ModeSet) -> Next {
        let s = &prepared.scenario;
        let new_transit = || Transit::modal(modes, &s.load, &s.solver.transit);
        let Ok(mut transit) = new_transit() else {
            let _ = self
                .events
                .send(Event::Failed("the transit could not start".into()));
            return self.wait_for_scenario();
        };
        let mut curve: Vec<(f64, f64)> = vec![(0.0, 0.0)];
        let mut sim_clock = Instant::now();
        let mut last_frame = Instant::now() - FRAME_INTERVAL;
        let mut finished_at: Option<Instant> = None;
        let mut dirty = true;
        let mode_clock = Instant::now();
        let mut mode_values = vec![ModalValue::default(); modes.len()];
        loop {
            // Commands first: every one is answered.
            let wait = if self.settings.playing || self.settings.mode.is_some() {
                FRAME_INTERVAL.saturating_sub(last_frame.elapsed())
            } else {
                Duration::from_millis(250)
            };
            match self.commands.recv_timeout(wait) {
                Ok((command, at)) => {
                    let kind = command.kind();
                    match command {
                        Command::SetScenario(next) => {
                            let _ = self.events.send(Event::Done(kind));
                            return Next::Scenario(next, at);
                        }
                        Command::Quit => return Next::Quit,
                        Command::Reset => {
                            if let Ok(t) = new_transit() {
                                transit = t;
                            }
                            curve = vec![(0.0, 0.0)];
                            finished_at = None;
                        }
                        Command::Step => {
                            self.settings.playing = false;
                            if transit.is_finished() {
                                if let Ok(t) = new_transit() {
                                    transit = t;
                                }
                                curve = vec![(0.0, 0.0)];
                            }
                            if transit.step().unwrap_or(false) {
                                curve.push((transit.time_s(), transit.muzzle().deflection_m));
                            }
                        }
                        Command::SetComparisons(c) if c != self.settings.comparisons => {
                            // The ghosts are part of the preparation: redo it.
                            self.settings.comparisons = c;
                            let _ = self.events.send(Event::Done(kind));
                            return Next::Scenario(Box::new(prepared.scenario.clone()), at);
                        }
                        other => self.apply_setting(&other),
                    }
                    let _ = self.events.send(Event::Done(kind));
                    sim_clock = Instant::now();
                    dirty = true;
                }
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return Next::Quit,
            }

            // Advance the transit in simulated time.
            if self.settings.playing && self.settings.mode.is_none() {
                let target = transit.time_s()
                    + sim_clock.elapsed().as_secs_f64() * self.settings.slow_motion;
                sim_clock = Instant::now();
                while !transit.is_finished() && transit.time_s() < target {
                    match transit.step() {
                        Ok(true) => curve.push((transit.time_s(), transit.muzzle().deflection_m)),
                        _ => break,
                    }
                    dirty = true;
                }
                if transit.is_finished() {
                    let since = *finished_at.get_or_insert_with(Instant::now);
                    if self.settings.looping && since.elapsed() >= LOOP_PAUSE {
                        if let Ok(t) = new_transit() {
                            transit = t;
                        }
                        curve = vec![(0.0, 0.0)];
                        finished_at = None;
                        dirty = true;
                    }
                }
            } else {
                sim_clock = Instant::now();
            }
            if self.settings.mode.is_some() {
                dirty = true;
            }

            if dirty && last_frame.elapsed() >= FRAME_INTERVAL {
                let frame = self.frame(
                    prepared,
                    modes,
                    &transit,
                    &curve,
                    mode_clock,
                    &mut mode_values,
                );
                match self.frames.try_send(frame) {
                    Ok(()) | Err(TrySendError::Full(_)) => {}
                    Err(TrySendError::Disconnected(_)) => return Next::Quit,
                }
                (self.wake)();
                last_frame = Instant::now();
                dirty = false;
            }
        }
    }

    fn frame(
        &self,
        prepared: &Arc<Prepared>,
        modes: &ModeSet,
        transit: &Transit<crate::dynamics::ModalBasis<'_>>,
        curve: &[(f64, f64)],
        mode_clock: Instant,
        values: &mut [ModalValue],
    ) -> Frame {
        let geometry = &prepared.geometry;
        let (snapshot, load, time, muzzle) = match self.settings.mode.filter(|&i| i < modes.len()) {
            Some(i) => {
                // Mode i, half a cycle a second, scaled so its largest
                // deflection is the transit's: the same exaggeration shows it.
                let phase = (std::f64::consts::PI * mode_clock.elapsed().as_secs_f64()).sin();
                let mut q = vec![0.0; modes.len()];
                let peak = (0..=64)
                    .map(|k| {
                        modes
                            .value(i, geometry.length_m() * k as f64 / 64.0)
                            .deflection
                            .abs()
                    })
                    .fold(0.0, f64::max);
                q[i] = phase * prepared.max_deflection_m.max(1e-9) / peak.max(1e-300);
                let snapshot = Snapshot::from_modes(geometry, modes, &q, SNAPSHOT_STATIONS);
                modes.values_at(geometry.length_m(), values);
                let muzzle = MuzzleSample {
                    deflection_m: values[i].deflection * q[i],
                    slope_rad: values[i].slope * q[i],
                    velocity_m_per_s: 0.0,
                };
                (snapshot, None, transit.time_s(), muzzle)
            }
            None => (
                Snapshot::from_modes(geometry, modes, &transit.state().q, SNAPSHOT_STATIONS),
                transit.load_position_m(),
                transit.time_s(),
                transit.muzzle(),
            ),
        };
        Frame {
            prepared: prepared.clone(),
            time_s: time,
            load_position_m: load,
            snapshot,
            muzzle,
            curve: Arc::new(curve.to_vec()),
            playing: self.settings.playing,
            finished: transit.is_finished(),
            mode: self.settings.mode,
        }
    }
}
