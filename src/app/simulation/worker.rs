//! The simulation thread: it analyses each scenario once (the one analysis
//! every view uses), then plays it back — the transit's time advances by
//! the wall clock at the slow-motion rate, and a frame is the stored result
//! at that time. Nothing is integrated again, so the rate is exact at any
//! setting, on any adapter.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, SyncSender, TrySendError};
use std::time::{Duration, Instant};

use super::protocol::{Command, Comparisons, DEFAULT_SLOW_MOTION, Event, Frame, SHOWN_AT_START};
use crate::analysis::{Analysis, BeamCache, Checked, Method, Request};
use crate::scenario::Scenario;

/// Frames are sent at most this often while something moves.
const FRAME_INTERVAL: Duration = Duration::from_millis(8);
/// Pause at the end of a transit before looping.
const LOOP_PAUSE: Duration = Duration::from_millis(900);
/// Hold on the exit (the load leaving the beam) where free vibration
/// follows: the moment a lesson is about, which would otherwise flash by.
const EXIT_HOLD: Duration = Duration::from_millis(1200);

/// Playback settings that survive a new scenario.
#[derive(Debug, Clone, Copy)]
struct Settings {
    playing: bool,
    slow_motion: f64,
    /// Wall seconds the transit (t = 0 to the exit) takes on screen,
    /// whatever its own duration; `None`: the slow-motion rate.
    pace_s: Option<f64>,
    looping: bool,
    mode: Option<usize>,
    comparisons: Comparisons,
}

/// The analysis being played and the playback clock.
struct Playing {
    analysis: Arc<Analysis>,
    generation: u64,
    time_s: f64,
    /// When the transit reached its end (for the pause before looping).
    finished_at: Option<Instant>,
    /// When playback reached the exit (for the hold there); `None` before.
    at_exit_since: Option<Instant>,
}

impl Playing {
    /// Back to `time_s`, the end and exit holds to come again.
    fn seek(&mut self, time_s: f64) {
        let end = self.analysis.shown().times_s.last().copied().unwrap_or(0.0);
        self.time_s = time_s.clamp(0.0, end);
        self.finished_at = None;
        self.at_exit_since = None;
    }
}

pub(super) struct Worker {
    pub commands: Receiver<(Command, Instant)>,
    pub frames: SyncSender<Frame>,
    pub events: Sender<Event>,
    pub wake: Arc<dyn Fn() + Send + Sync>,
    settings: Settings,
    generation: u64,
    /// `generation`, for the notes found off this thread.
    latest: Arc<AtomicU64>,
    /// The analysis whose note is looked for once its first frame is out
    /// (before, its checks would share the CPU with that frame).
    unnoted: Option<(Arc<Analysis>, u64)>,
    current: Option<Playing>,
    /// The last scenario asked for (re-analysed when the comparisons change).
    scenario: Option<Scenario>,
    /// Its beams, analysed: a change of the load alone takes them again.
    beams: BeamCache,
    /// When the playback clock last advanced.
    clock_read: Instant,
    /// Frames dropped on a full queue (the window slow to take them).
    pub dropped: Arc<AtomicU64>,
}

/// The request the window's analysis makes: the scenario's own theory, its
/// observation points, and the comparisons shown.
fn request(scenario: &Scenario, comparisons: Comparisons) -> Request {
    Request {
        method: Method::TransferMatrix(scenario.solver.theory),
        comparisons,
        envelope: false,
        probes: true,
    }
}

impl Worker {
    pub fn new(
        commands: Receiver<(Command, Instant)>,
        frames: SyncSender<Frame>,
        events: Sender<Event>,
        wake: Arc<dyn Fn() + Send + Sync>,
    ) -> Worker {
        Worker {
            commands,
            frames,
            events,
            wake,
            settings: Settings {
                playing: true,
                slow_motion: DEFAULT_SLOW_MOTION,
                pace_s: None,
                looping: true,
                mode: None,
                comparisons: SHOWN_AT_START,
            },
            generation: 0,
            latest: Arc::new(AtomicU64::new(0)),
            unnoted: None,
            current: None,
            scenario: None,
            beams: BeamCache::new(),
            clock_read: Instant::now(),
            dropped: Arc::new(AtomicU64::new(0)),
        }
    }

    /// Sends what the user should know of analysis `generation`'s result
    /// ([`convergence_note`]) once it is found, from rayon's pool: its
    /// checks run transits of their own, which the first frame does not
    /// wait for (a bridge's Δt check takes 7–23 ms), nor the frames after.
    /// A note for an analysis no longer the latest is not looked for, or
    /// not sent.
    fn note_later(&self, analysis: Arc<Analysis>, generation: u64) {
        let (events, wake) = (self.events.clone(), Arc::clone(&self.wake));
        let latest = Arc::clone(&self.latest);
        let current = move || latest.load(Ordering::Relaxed) == generation;
        rayon::spawn(move || {
            if current()
                && let Some(note) = convergence_note(&analysis)
                && current()
            {
                let _ = events.send(Event::Noted { generation, note });
                wake();
            }
        });
    }

    fn event(&self, event: Event) {
        let _ = self.events.send(event);
        (self.wake)();
    }

    /// Analyses `scenario`; on success it plays from t = 0, on failure the
    /// previous one keeps playing and the reason is sent.
    fn prepare(&mut self, scenario: Scenario, asked_at: Instant) {
        self.scenario = Some(scenario.clone());
        let checked = match scenario.validate().first() {
            Some(e) => Err(e.to_string()),
            None => Analysis::run_with(
                &scenario,
                &request(&scenario, self.settings.comparisons),
                &mut self.beams,
            )
            .map_err(|e| e.to_string()),
        };
        match checked {
            Ok(analysis) => {
                self.generation += 1;
                self.latest.store(self.generation, Ordering::Relaxed);
                let analysis = Arc::new(analysis);
                self.current = Some(Playing {
                    analysis: Arc::clone(&analysis),
                    generation: self.generation,
                    time_s: 0.0,
                    finished_at: None,
                    at_exit_since: None,
                });
                self.event(Event::Prepared {
                    generation: self.generation,
                    latency: asked_at.elapsed(),
                });
                self.unnoted = Some((analysis, self.generation));
            }
            Err(reason) => self.event(Event::Failed(reason)),
        }
    }

    pub fn run(mut self, first: Scenario) {
        self.prepare(first, Instant::now());
        let mut last_tick = Instant::now();
        let mut last_frame = Instant::now() - FRAME_INTERVAL;
        let mode_clock = Instant::now();
        let mut dirty = true;
        loop {
            let moving = self.settings.playing || self.settings.mode.is_some();
            let wait = if moving || dirty {
                FRAME_INTERVAL.saturating_sub(last_frame.elapsed())
            } else {
                Duration::from_millis(250)
            };
            match self.commands.recv_timeout(wait) {
                Ok((Command::Quit, _)) | Err(RecvTimeoutError::Disconnected) => return,
                Ok((command, at)) => {
                    let kind = command.kind();
                    let generation = self.generation;
                    self.apply(command, at);
                    self.event(Event::Done(kind));
                    dirty = true;
                    if self.generation != generation {
                        // A new analysis is shown at once, not at the next
                        // tick of the frame pacing: a slider answers within
                        // the time it takes to compute.
                        last_frame = Instant::now() - FRAME_INTERVAL;
                    }
                }
                Err(RecvTimeoutError::Timeout) => {}
            }
            // The playback clock: simulated time by the wall clock.
            let now = Instant::now();
            let wall = now.duration_since(last_tick).as_secs_f64();
            last_tick = now;
            self.clock_read = now;
            if self.advance(wall) {
                dirty = true;
            }
            if self.settings.mode.is_some() {
                dirty = true;
            }
            if dirty && last_frame.elapsed() >= FRAME_INTERVAL {
                let Some(frame) = self.frame(mode_clock) else {
                    continue;
                };
                // A window slow to take its frames (software rendering)
                // leaves the queue full: this frame is dropped and sent
                // again next interval, so that a paused window still gets
                // the first frame of a new analysis.
                dirty = match self.frames.try_send(frame) {
                    Ok(()) => {
                        if let Some((analysis, generation)) = self.unnoted.take() {
                            self.note_later(analysis, generation);
                        }
                        false
                    }
                    Err(TrySendError::Full(_)) => {
                        self.dropped.fetch_add(1, Ordering::Relaxed);
                        true
                    }
                    Err(TrySendError::Disconnected(_)) => return,
                };
                (self.wake)();
                last_frame = Instant::now();
            }
        }
    }

    fn apply(&mut self, command: Command, asked_at: Instant) {
        let s = &mut self.settings;
        match command {
            Command::SetScenario(scenario) => self.prepare(*scenario, asked_at),
            Command::Play => s.playing = true,
            Command::Pause => s.playing = false,
            Command::Step => {
                s.playing = false;
                if let Some(p) = &mut self.current {
                    let times = &p.analysis.shown().times_s;
                    let end = times.last().copied().unwrap_or(0.0);
                    if p.time_s >= end {
                        p.time_s = 0.0;
                    }
                    let next = times.partition_point(|&t| t <= p.time_s);
                    p.seek(times.get(next).copied().unwrap_or(end));
                }
            }
            Command::Reset => {
                if let Some(p) = &mut self.current {
                    p.seek(0.0);
                }
            }
            Command::Seek(time_s) if time_s.is_finite() => {
                if let Some(p) = &mut self.current {
                    p.seek(time_s);
                }
            }
            Command::Seek(_) => {}
            Command::SetSlowMotion(rate) if rate.is_finite() && rate > 0.0 => {
                s.slow_motion = rate;
                s.pace_s = None;
            }
            Command::SetSlowMotion(_) => {}
            Command::SetPace(Some(pace_s)) if pace_s.is_finite() && pace_s > 0.0 => {
                s.pace_s = Some(pace_s);
            }
            Command::SetPace(Some(_)) => {}
            Command::SetPace(None) => s.pace_s = None,
            Command::SetLooping(looping) => s.looping = looping,
            Command::ShowMode(mode) => s.mode = mode,
            Command::SetComparisons(c) => {
                if c != s.comparisons {
                    s.comparisons = c;
                    // The comparisons are part of the analysis: redo it,
                    // from the time shown.
                    let time = self.current.as_ref().map_or(0.0, |p| p.time_s);
                    if let Some(scenario) = self.scenario.clone() {
                        self.prepare(scenario, asked_at);
                        if let Some(p) = &mut self.current {
                            p.time_s = time;
                        }
                    }
                }
            }
            Command::Quit => {}
        }
    }

    /// Moves the playback clock by `wall_s` of wall time; whether it moved.
    fn advance(&mut self, wall_s: f64) -> bool {
        let s = self.settings;
        let Some(p) = &mut self.current else {
            return false;
        };
        if !s.playing || s.mode.is_some() {
            return false;
        }
        let shown = p.analysis.shown();
        let end = shown.times_s.last().copied().unwrap_or(0.0);
        let exit = shown.exit_time_s.min(end);
        let rate = s.pace_s.map_or(s.slow_motion, |pace| exit.max(1e-9) / pace);
        if p.time_s < end {
            // Free vibration follows: stop on the exit a moment first.
            if exit < end && p.time_s < exit {
                let next = p.time_s + wall_s * rate;
                p.time_s = next.min(exit);
                return true;
            }
            if exit < end && p.time_s == exit {
                let since = *p.at_exit_since.get_or_insert_with(Instant::now);
                if since.elapsed() < EXIT_HOLD {
                    return false;
                }
            }
            p.time_s = (p.time_s + wall_s * rate).min(end);
            return true;
        }
        let since = *p.finished_at.get_or_insert_with(Instant::now);
        if s.looping && since.elapsed() >= LOOP_PAUSE {
            p.seek(0.0);
            return true;
        }
        false
    }

    fn frame(&self, mode_clock: Instant) -> Option<Frame> {
        let p = self.current.as_ref()?;
        let end = p.analysis.shown().times_s.last().copied().unwrap_or(0.0);
        Some(Frame {
            analysis: Arc::clone(&p.analysis),
            generation: p.generation,
            comparisons: self.settings.comparisons,
            time_s: p.time_s,
            at: self.clock_read,
            playing: self.settings.playing,
            finished: p.time_s >= end,
            mode: self.settings.mode,
            // Half a cycle a second.
            mode_phase: (std::f64::consts::PI * mode_clock.elapsed().as_secs_f64()).sin(),
        })
    }
}

/// What the user should know of a result that has not converged, in Δt or
/// in the modes (one more check each: see [`Analysis::time_step_spread`]
/// and [`Analysis::kinematics_spread`]). The step's first: it moves λ_I
/// the more, and the message bar shows the start of a long note.
fn convergence_note(analysis: &Analysis) -> Option<String> {
    let time_step = analysis.time_step_spread().and_then(|t| {
        let worst = t.worst()?;
        let moved = match worst.checked {
            Checked::InertiaCoefficient => {
                format!("λ_I from {:.3} to {:.3} %", worst.value, worst.halved)
            }
            checked => format!("the {} {:+.2} %", checked.label(), worst.change_percent()),
        };
        Some(format!(
            "Not converged in Δt: halving it moves {moved}. Choose a smaller Δt."
        ))
    });
    // Advice in the structure's words: a projectile bears on a few
    // calibres of bore, a wheel on its contact patch.
    let patch = if analysis.scenario.beam.end_names().barrel {
        "a contact length of a few calibres"
    } else {
        "a contact length (the wheel's or pad's)"
    };
    let modes = analysis.kinematics_spread().map(|k| {
        format!(
            "Not converged in the modes: a point mass under the paper's kinematics is {:+.2} % from the centreline kinematics. Choose centreline, or {patch}.",
            k.spread * 100.0
        )
    });
    match (time_step, modes) {
        (Some(time_step), Some(modes)) => Some(format!("{time_step} {modes}")),
        (time_step, modes) => time_step.or(modes),
    }
}
