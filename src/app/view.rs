//! How the window shows its frames — the view's kind and camera, the scale
//! and whether it is held across changes, the run before the last change —
//! and the scene of a frame under them, through the one scene builder of
//! `present`.

use std::sync::Arc;

use super::simulation::Frame;
use crate::analysis::Analysis;
use crate::present::{
    Curve, SceneSettings, View, ViewKind, mode_scene, transit_exaggeration, transit_plot_range_m,
    transit_scene,
};
use crate::render::{OrbitCamera, Scene, ViewShape};

/// The exaggeration: chosen for each analysis, or fixed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Exaggeration {
    /// The largest plotted deflection drawn as 8 % of the length.
    Auto,
    /// This factor, whatever the analysis (typed, or held by the lock).
    Fixed(f64),
}

/// How the window shows its frames.
#[derive(Debug, Clone)]
pub struct ViewState {
    pub kind: ViewKind,
    /// `None`: the default framing of the kind.
    pub camera: Option<OrbitCamera>,
    pub exaggeration: Exaggeration,
    /// The scale (exaggeration and plot axes) held across changes, so that
    /// a heavier load bends the beam more on screen.
    pub hold_scale: bool,
    /// The plot's deflection axis (m) while the scale is held.
    pub held_range_m: Option<(f64, f64)>,
    /// Draw the run before the last change, faintly.
    pub show_previous: bool,
    /// The analysis shown before the last change of the scenario.
    pub previous: Option<Arc<Analysis>>,
    /// A scenario from outside was set: its first frame starts afresh.
    afresh: bool,
    /// The analysis shown when a drag began: every change the drag makes is
    /// a change from it, not from the drag's last step.
    before_drag: Option<Arc<Analysis>>,
    /// The drag has ended; `before_drag` serves its last analysis still.
    drag_ended: bool,
}

/// A held scale gives way where it would draw the beam's deflection beyond
/// this share of its length.
const HELD_SCALE_LIMIT: f64 = 0.2;

impl Default for ViewState {
    fn default() -> Self {
        ViewState {
            kind: ViewKind::ThreeD,
            camera: None,
            exaggeration: Exaggeration::Auto,
            hold_scale: false,
            held_range_m: None,
            show_previous: true,
            previous: None,
            afresh: false,
            before_drag: None,
            drag_ended: false,
        }
    }
}

impl ViewState {
    /// The factor a frame is drawn at under these settings.
    pub fn exaggeration_of(&self, frame: &Frame) -> f64 {
        match self.exaggeration {
            Exaggeration::Fixed(x) => x,
            Exaggeration::Auto => transit_exaggeration(&frame.analysis, &frame_curves(frame)),
        }
    }

    /// Holds (or releases) the scale at what `frame` is drawn with now.
    pub fn set_hold(&mut self, hold: bool, frame: Option<&Frame>) {
        self.hold_scale = hold;
        if !hold {
            self.held_range_m = None;
            self.exaggeration = Exaggeration::Auto;
            return;
        }
        if let Some(frame) = frame {
            // What the frame is drawn at now; automatic for a new hold.
            let factor = match self.exaggeration {
                Exaggeration::Fixed(x) if self.held_range_m.is_none() => x,
                _ => transit_exaggeration(&frame.analysis, &frame_curves(frame)),
            };
            self.exaggeration = Exaggeration::Fixed(factor);
            self.held_range_m = Some(transit_plot_range_m(&frame.analysis, &frame_curves(frame)));
        }
    }

    /// A scenario from outside (a preset, a file): nothing of the last
    /// one carries over. No faint run of another structure, the default
    /// framing, the exaggeration fitted again, and a held scale (still
    /// held) taken afresh from the new scenario's first frame.
    pub fn start_afresh(&mut self) {
        self.camera = None;
        self.previous = None;
        self.before_drag = None;
        self.drag_ended = false;
        self.held_range_m = None;
        self.exaggeration = Exaggeration::Auto;
        self.afresh = true;
    }

    /// The held scale fitted again to `frame` (the presentation bar's
    /// Re-fit: a heavy load set it, a light one now looks flat).
    pub fn refit(&mut self, frame: Option<&Frame>) {
        self.held_range_m = None;
        self.exaggeration = Exaggeration::Auto;
        if self.hold_scale {
            self.set_hold(true, frame);
        }
    }

    /// A drag in the window began, with `shown` on screen.
    pub fn drag_began(&mut self, shown: Option<Arc<Analysis>>) {
        self.before_drag = shown;
        self.drag_ended = false;
    }

    /// The drag ended; `computing`: its last change is still being analysed.
    pub fn drag_ended(&mut self, computing: bool) {
        if computing {
            self.drag_ended = true;
        } else {
            self.before_drag = None;
        }
    }

    /// A frame of a new analysis arrived: the one shown so far (or the one
    /// shown when a drag began) becomes the previous run. A held scale is
    /// taken from the first frame if it has none yet, and gives way (with
    /// the reason returned) where it would draw the new result beyond a
    /// fifth of the beam's length.
    pub fn new_analysis(&mut self, old: Option<&Frame>, new: &Frame) -> Option<String> {
        let changed = old.is_none_or(|old| old.analysis.scenario != new.analysis.scenario);
        if self.afresh && changed {
            // The first frame of a scenario from outside: no "before".
            self.afresh = false;
        } else if let Some(old) = old
            && old.analysis.scenario != new.analysis.scenario
        {
            let before = self
                .before_drag
                .clone()
                .unwrap_or_else(|| Arc::clone(&old.analysis));
            self.previous = Some(before);
        }
        if self.drag_ended {
            self.before_drag = None;
            self.drag_ended = false;
        }
        if !self.hold_scale {
            return None;
        }
        if self.held_range_m.is_none() {
            self.set_hold(true, Some(new));
            return None;
        }
        let Exaggeration::Fixed(held) = self.exaggeration else {
            return None;
        };
        let (lo, hi) = transit_plot_range_m(&new.analysis, &frame_curves(new));
        let drawn = held * lo.abs().max(hi.abs());
        let length = new.analysis.scenario.beam.length_m();
        if drawn > HELD_SCALE_LIMIT * length {
            self.exaggeration = Exaggeration::Auto;
            self.set_hold(true, Some(new));
            let now = self.exaggeration_of(new);
            return Some(format!(
                "Scale changed from ×{} to ×{}: held, the new result would be drawn beyond a fifth of the beam; the faint run before is drawn at the new scale too",
                crate::text::grouped(held),
                crate::text::grouped(now)
            ));
        }
        None
    }

    /// The settings of the scene builder for `frame` in a view of `shape`.
    pub fn settings(&self, frame: &Frame, shape: ViewShape) -> SceneSettings {
        let previous = self
            .previous
            .as_ref()
            .filter(|_| self.show_previous && frame.mode.is_none())
            .map(Arc::clone);
        SceneSettings {
            curves: frame_curves(frame),
            view: View {
                camera: self.camera,
                exaggeration: match self.exaggeration {
                    Exaggeration::Auto => None,
                    Exaggeration::Fixed(x) => Some(x),
                },
                plot_range_m: self.held_range_m.filter(|_| self.hold_scale),
                kind: self.kind,
                shape,
            },
            previous,
        }
    }
}

fn frame_curves(frame: &Frame) -> Vec<Curve> {
    frame.comparisons.curves(frame.analysis.scenario.load.model)
}

/// The scene of a frame: the transit at its time (or the mode it animates),
/// as `view` shows it in a 3D view of `shape`.
pub fn scene_of(frame: &Frame, view: &ViewState, shape: ViewShape) -> Scene {
    let settings = view.settings(frame, shape);
    match frame.mode {
        Some(i) => mode_scene(
            &frame.analysis,
            i,
            frame.mode_phase,
            frame.time_s,
            &settings,
        ),
        None => transit_scene(&frame.analysis, frame.time_s, &settings),
    }
}
