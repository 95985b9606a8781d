//! The comparison curves, one type for every front end: which other models
//! an analysis runs beside the scenario's own (`Comparisons`), and the
//! curves a view draws from them (`Curve`): the window's toggles, a
//! render's `--curves`, the scene's plot.

use crate::dynamics::LoadModel;
use crate::fem::DEFAULT_ELEMENTS_PER_SEGMENT;

/// A curve of a transit's plot, besides the observation points' own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Curve {
    /// The right end under the inertial load.
    Inertial,
    /// The right end under gravity alone.
    GravityOnly,
    /// The same load model on an Euler–Bernoulli beam (where the analysis
    /// ran that comparison).
    Euler,
    /// The same from the finite elements (where the analysis ran them).
    Fem,
}

impl Curve {
    /// Every curve, in the order a legend lists them.
    pub const ALL: [Curve; 4] = [
        Curve::Inertial,
        Curve::GravityOnly,
        Curve::Euler,
        Curve::Fem,
    ];

    /// Its name on the command line: `inertial`, `gravity`, `euler`, `fem`.
    pub fn name(self) -> &'static str {
        match self {
            Curve::Inertial => "inertial",
            Curve::GravityOnly => "gravity",
            Curve::Euler => "euler",
            Curve::Fem => "fem",
        }
    }

    /// A curve by its name, in any case (`gravity-only`, `euler-bernoulli`
    /// and `elements` too).
    pub fn parse(text: &str) -> Option<Curve> {
        let t = text.trim().to_lowercase().replace(['-', '_', ' '], "");
        match t.as_str() {
            "inertial" => Some(Curve::Inertial),
            "gravity" | "gravityonly" => Some(Curve::GravityOnly),
            "euler" | "eulerbernoulli" => Some(Curve::Euler),
            "fem" | "elements" | "finiteelements" => Some(Curve::Fem),
            _ => None,
        }
    }
}

/// The other models to run the same scenario on beside its own, and so the
/// curves drawn against the result shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Comparisons {
    /// The other load model's curve beside the selected one's (both load
    /// models are always computed: λ_I needs them).
    pub other_load_model: bool,
    /// Euler–Bernoulli transfer matrices (skipped where the scenario's own
    /// method is that already).
    pub euler: bool,
    /// Timoshenko finite elements, this many on a segment of mean length
    /// (skipped where the method is the elements already).
    pub fem: Option<usize>,
}

impl Comparisons {
    /// The finite elements with the default mesh.
    pub fn with_fem(mut self) -> Comparisons {
        self.fem = Some(DEFAULT_ELEMENTS_PER_SEGMENT);
        self
    }

    /// The curves a view draws: the load model selected first, then those
    /// the comparisons turn on.
    pub fn curves(self, selected: LoadModel) -> Vec<Curve> {
        let (shown, other) = match selected {
            LoadModel::Inertial => (Curve::Inertial, Curve::GravityOnly),
            LoadModel::GravityOnly => (Curve::GravityOnly, Curve::Inertial),
        };
        let mut out = vec![shown];
        if self.other_load_model {
            out.push(other);
        }
        if self.euler {
            out.push(Curve::Euler);
        }
        if self.fem.is_some() {
            out.push(Curve::Fem);
        }
        out
    }

    /// What a list of curves asks to be run (a render's `--curves`): the
    /// elements with the default mesh.
    pub fn of_curves(curves: &[Curve]) -> Comparisons {
        Comparisons {
            other_load_model: curves.contains(&Curve::Inertial)
                && curves.contains(&Curve::GravityOnly),
            euler: curves.contains(&Curve::Euler),
            fem: curves
                .contains(&Curve::Fem)
                .then_some(DEFAULT_ELEMENTS_PER_SEGMENT),
        }
    }
}
