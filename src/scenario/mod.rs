//! Scenarios: a beam, a load and solver settings, read from TOML (SI units),
//! checked, and written back (SPEC §7).
//!
//! A [`Draft`] is a scenario as read, with where each value came from (a line
//! and column of a file, a command-line flag, or a default). It can be
//! changed (the command line's overrides) and is then checked once:
//! [`Draft::validate`] gives a [`Scenario`] or every problem, each located.

mod presets;
mod schema;

use std::collections::HashMap;
use std::fmt;
use std::ops::Range;
use std::path::Path;

use toml::Spanned;

pub use presets::{PRESETS, Preset};
use schema::{
    FileMaterial, FileScenario, FileSegment, NumberOrName, SavedLoad, SavedMaterial, SavedScenario,
    SavedSegment, SavedSolver, SavedSupports,
};

use crate::dynamics::{
    Kinematics, LoadModel, LoadMotion, MAX_STEPS, MovingLoad, NewmarkParameters, TransitSettings,
};
use crate::modal::MAX_MODES;
use crate::model::{
    Beam, BeamTheory, FieldError, Material, NumberRule, Segment, ShearCoefficient, Support,
    Supports, check_number, validate_material,
};

/// Everything one analysis needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The `[material]` table: every segment's material unless it overrides it.
    pub material: Material,
    pub beam: Beam,
    pub load: MovingLoad,
    pub solver: SolverSettings,
    /// Observation points, m from the left end; empty for the default ones
    /// (see [`Scenario::probe_positions_m`]).
    pub probes_m: Vec<f64>,
}

/// The most observation points a scenario may have.
pub const MAX_PROBES: usize = 64;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    pub mode_count: usize,
    pub theory: BeamTheory,
    pub transit: TransitSettings,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            mode_count: 8,
            theory: BeamTheory::Timoshenko,
            transit: TransitSettings::default(),
        }
    }
}

impl Default for Scenario {
    /// The paper's Table 1 beam with 10 kg at 100 m/s, built into the program.
    fn default() -> Self {
        Scenario {
            material: Material::PAPER_STEEL,
            beam: Beam::paper_table1(),
            load: MovingLoad::paper(),
            solver: SolverSettings::default(),
            probes_m: Vec::new(),
        }
    }
}

/// Where a value came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Origin {
    File {
        source: String,
        line: usize,
        column: usize,
    },
    Flag(String),
    /// A file as a whole (for what is missing from it).
    Source(String),
    Default,
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::File {
                source,
                line,
                column,
            } => write!(f, "{source}:{line}:{column}"),
            Origin::Flag(flag) | Origin::Source(flag) => write!(f, "{flag}"),
            Origin::Default => f.write_str("default value"),
        }
    }
}

/// One bad value and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub origin: Origin,
    pub error: FieldError,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.origin, self.error)
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("cannot read the scenario {path}")]
    Read {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{origin}: {message}")]
    Syntax { origin: Origin, message: String },
    #[error("{}", problem_lines(problems))]
    Invalid { problems: Vec<Problem> },
    #[error("there is no preset {name:?}; the presets are: {}", preset_names())]
    UnknownPreset { name: String },
    #[error("cannot write the scenario {path}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
}

fn problem_lines(problems: &[Problem]) -> String {
    problems
        .iter()
        .map(Problem::to_string)
        .collect::<Vec<_>>()
        .join("\n")
}

fn preset_names() -> String {
    PRESETS
        .iter()
        .map(|p| p.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A scenario as read, not yet checked, with the origin of each field.
#[derive(Debug, Clone)]
pub struct Draft {
    pub scenario: Scenario,
    origins: HashMap<String, Origin>,
    /// Which `[material]` keys each segment overrides (segment index, key).
    overrides: Vec<(usize, &'static str)>,
}

impl Draft {
    /// A draft with every value at its default (nothing from a file).
    pub fn from_scenario(scenario: Scenario) -> Draft {
        Draft {
            scenario,
            origins: HashMap::new(),
            overrides: Vec::new(),
        }
    }

    pub fn from_file(path: &Path) -> Result<Draft, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Read {
            path: path.display().to_string(),
            source,
        })?;
        Draft::from_toml(&text, &path.display().to_string())
    }

    pub fn preset(name: &str) -> Result<Draft, ScenarioError> {
        let preset = PRESETS
            .iter()
            .find(|p| p.name == name)
            .ok_or_else(|| ScenarioError::UnknownPreset { name: name.into() })?;
        Draft::from_toml(preset.toml, &format!("preset {}", preset.name))
    }

    /// Reads TOML text; `source` names it in messages (a path, usually).
    pub fn from_toml(text: &str, source: &str) -> Result<Draft, ScenarioError> {
        let file: FileScenario = toml::from_str(text).map_err(|e| {
            let mut message = e.message().trim().to_string();
            // TOML puts a key under the last [table] above it: a probes list
            // written below one lands in that table.
            if message.starts_with("unknown field `probes`") {
                message.push_str(
                    "; `probes = [..]` is a top-level key: write it above the first [table]",
                );
            }
            match e.span() {
                Some(span) => ScenarioError::Syntax {
                    origin: file_origin(text, source, span.clone()),
                    message: match field_at(text, span) {
                        Some((field, Some(value))) => format!("{field} = {value}: {message}"),
                        Some((field, None)) => format!("{field}: {message}"),
                        None => message.to_string(),
                    },
                },
                None => ScenarioError::Syntax {
                    origin: Origin::Source(source.into()),
                    message: message.to_string(),
                },
            }
        })?;
        let mut reader = Reader {
            text,
            source,
            origins: HashMap::from([("segment".to_string(), Origin::Source(source.into()))]),
            problems: Vec::new(),
        };
        let scenario = reader.scenario(file);
        let overrides = scenario.1;
        if !reader.problems.is_empty() {
            return Err(ScenarioError::Invalid {
                problems: reader.problems,
            });
        }
        Ok(Draft {
            scenario: scenario.0,
            origins: reader.origins,
            overrides,
        })
    }

    /// Records that `field` now holds a value given by `flag`.
    pub fn set_origin(&mut self, field: &str, flag: &str) {
        self.origins.insert(field.into(), Origin::Flag(flag.into()));
    }

    pub fn origin(&self, field: &str) -> Origin {
        self.origins.get(field).cloned().unwrap_or(Origin::Default)
    }

    /// The scenario, or every problem with it.
    pub fn validate(self) -> Result<Scenario, ScenarioError> {
        let errors = self.scenario.validate_with(&self.overrides);
        if errors.is_empty() {
            Ok(self.scenario)
        } else {
            let problems = errors
                .into_iter()
                .map(|error| Problem {
                    origin: self.origin(&error.field),
                    error,
                })
                .collect();
            Err(ScenarioError::Invalid { problems })
        }
    }
}

fn file_origin(text: &str, source: &str, span: Range<usize>) -> Origin {
    let start = span.start.min(text.len());
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    Origin::File {
        source: source.into(),
        line,
        column: text[line_start..start].chars().count() + 1,
    }
}

/// The field a span of the file lies in, as `table.key` (`segment.N.key` for
/// the N-th `[[segment]]`), and the value's text when the span is a value:
/// serde's type errors name neither.
fn field_at(text: &str, span: Range<usize>) -> Option<(String, Option<String>)> {
    let start = span.start.min(text.len());
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let line = &text[line_start..line_end];
    // The table this line belongs to: the last header above it (or on it).
    let is_header = line.trim_start().starts_with('[');
    let through = if is_header { line_end } else { line_start };
    let mut table = String::new();
    let mut segments = 0;
    for header in text[..through].lines().map(str::trim) {
        if header == "[[segment]]" {
            segments += 1;
            table = format!("segment.{segments}");
        } else if let Some(name) = header.strip_prefix('[').and_then(|h| h.split(']').next()) {
            table = name.trim_matches('[').trim().to_string();
        }
    }
    if is_header {
        return (!table.is_empty()).then_some((table, None));
    }
    let equals = line.find('=')?;
    let key = line[..equals].trim();
    if key.is_empty() || key.starts_with('#') {
        return None;
    }
    let field = if table.is_empty() {
        key.to_string()
    } else {
        format!("{table}.{key}")
    };
    let on_value = start > line_start + equals;
    let value = on_value.then(|| {
        text[start..span.end.min(line_end).max(start)]
            .trim()
            .to_string()
    });
    Some((field, value.filter(|v| !v.is_empty())))
}

/// Turns the file's tables into a scenario, noting each value's origin.
struct Reader<'a> {
    text: &'a str,
    source: &'a str,
    origins: HashMap<String, Origin>,
    problems: Vec<Problem>,
}

impl Reader<'_> {
    fn note<T>(&mut self, field: &str, value: &Spanned<T>) {
        let origin = file_origin(self.text, self.source, value.span());
        self.origins.insert(field.into(), origin);
    }

    fn number(&mut self, field: &str, value: &Spanned<f64>) -> f64 {
        self.note(field, value);
        *value.get_ref()
    }

    fn optional(&mut self, field: &str, value: &Option<Spanned<f64>>, default: f64) -> f64 {
        value.as_ref().map_or(default, |v| self.number(field, v))
    }

    /// A name from a fixed list; a problem (and `default`) if it is not on it.
    fn name<T: Copy>(
        &mut self,
        field: &str,
        value: &Option<Spanned<String>>,
        default: T,
        parse: impl Fn(&str) -> Option<T>,
        allowed: &str,
    ) -> T {
        let Some(value) = value else {
            return default;
        };
        self.note(field, value);
        parse(value.get_ref()).unwrap_or_else(|| {
            self.problems.push(Problem {
                origin: self.origins[field].clone(),
                error: FieldError::new(
                    field,
                    format!("{:?}", value.get_ref()),
                    format!("must be one of {allowed}"),
                ),
            });
            default
        })
    }

    fn shear(&mut self, field: &str, value: &Spanned<NumberOrName>) -> ShearCoefficient {
        self.note(field, value);
        match value.get_ref() {
            NumberOrName::Number(k) => ShearCoefficient::Value(*k),
            NumberOrName::Name(n) if n.eq_ignore_ascii_case("cowper") => ShearCoefficient::Cowper,
            NumberOrName::Name(n) => {
                self.problems.push(Problem {
                    origin: self.origins[field].clone(),
                    error: FieldError::new(
                        field,
                        format!("{n:?}"),
                        "must be a number or \"cowper\"",
                    ),
                });
                ShearCoefficient::Value(0.75)
            }
        }
    }

    fn material(&mut self, m: &FileMaterial) -> Material {
        Material {
            youngs_modulus_pa: self.number("material.youngs_modulus", &m.youngs_modulus),
            poisson_ratio: self.number("material.poisson_ratio", &m.poisson_ratio),
            density_kg_per_m3: self.number("material.density", &m.density),
            shear_coefficient: self.shear("material.shear_coefficient", &m.shear_coefficient),
        }
    }

    fn segment(
        &mut self,
        index: usize,
        s: &FileSegment,
        shared: &Material,
        overrides: &mut Vec<(usize, &'static str)>,
    ) -> Segment {
        let prefix = format!("segment.{}", index + 1);
        let field = |key: &str| format!("{prefix}.{key}");
        let mut material = *shared;
        if let Some(v) = &s.youngs_modulus {
            material.youngs_modulus_pa = self.number(&field("youngs_modulus"), v);
            overrides.push((index, "youngs_modulus"));
        }
        if let Some(v) = &s.poisson_ratio {
            material.poisson_ratio = self.number(&field("poisson_ratio"), v);
            overrides.push((index, "poisson_ratio"));
        }
        if let Some(v) = &s.density {
            material.density_kg_per_m3 = self.number(&field("density"), v);
            overrides.push((index, "density"));
        }
        if let Some(v) = &s.shear_coefficient {
            material.shear_coefficient = self.shear(&field("shear_coefficient"), v);
            overrides.push((index, "shear_coefficient"));
        }
        Segment {
            length_m: self.number(&field("length"), &s.length),
            inner_diameter_m: self.optional(&field("inner_diameter"), &s.inner_diameter, 0.0),
            outer_diameter_m: self.number(&field("outer_diameter"), &s.outer_diameter),
            material,
        }
    }

    fn scenario(&mut self, file: FileScenario) -> (Scenario, Vec<(usize, &'static str)>) {
        let defaults = Scenario::default();
        let material = self.material(&file.material);
        let mut overrides = Vec::new();
        let segments = file
            .segment
            .iter()
            .enumerate()
            .map(|(i, s)| self.segment(i, s, &material, &mut overrides))
            .collect();
        let supports_names = "clamped, pinned, free, sliding";
        let (left, right) = match &file.supports {
            Some(s) => (
                self.name(
                    "supports.left",
                    &s.left,
                    Support::Clamped,
                    parse_support,
                    supports_names,
                ),
                self.name(
                    "supports.right",
                    &s.right,
                    Support::Free,
                    parse_support,
                    supports_names,
                ),
            ),
            None => (Support::Clamped, Support::Free),
        };
        let beam = Beam {
            segments,
            supports: Supports { left, right },
        };

        let d = defaults.load;
        let load = match &file.load {
            None => d,
            Some(l) => MovingLoad {
                mass_kg: self.optional("load.mass", &l.mass, d.mass_kg),
                gravity_m_per_s2: self.optional("load.gravity", &l.gravity, d.gravity_m_per_s2),
                motion: LoadMotion {
                    start_m: self.optional("load.start", &l.start, d.motion.start_m),
                    speed_m_per_s: self.optional("load.speed", &l.speed, d.motion.speed_m_per_s),
                    acceleration_m_per_s2: self.optional(
                        "load.acceleration",
                        &l.acceleration,
                        d.motion.acceleration_m_per_s2,
                    ),
                },
                model: self.name(
                    "load.model",
                    &l.model,
                    d.model,
                    parse_load_model,
                    "inertial, gravity",
                ),
                kinematics: self.name(
                    "load.kinematics",
                    &l.kinematics,
                    d.kinematics,
                    parse_kinematics,
                    "paper, centreline",
                ),
            },
        };

        let d = defaults.solver;
        let solver = match &file.solver {
            None => d,
            Some(s) => {
                let mode_count = match &s.modes {
                    Some(m) => {
                        self.note("solver.modes", m);
                        let n = *m.get_ref();
                        if (1..=MAX_MODES as i64).contains(&n) {
                            n as usize
                        } else {
                            self.problems.push(Problem {
                                origin: self.origins["solver.modes"].clone(),
                                error: modes_error(n),
                            });
                            d.mode_count
                        }
                    }
                    None => d.mode_count,
                };
                let t = d.transit;
                SolverSettings {
                    mode_count,
                    theory: self.name(
                        "solver.theory",
                        &s.theory,
                        d.theory,
                        parse_theory,
                        "timoshenko, euler",
                    ),
                    transit: TransitSettings {
                        time_step_s: self.optional("solver.time_step", &s.time_step, t.time_step_s),
                        newmark: NewmarkParameters {
                            beta: self.optional("solver.beta", &s.beta, t.newmark.beta),
                            gamma: self.optional("solver.gamma", &s.gamma, t.newmark.gamma),
                        },
                        damping_ratio: self.optional(
                            "solver.damping_ratio",
                            &s.damping_ratio,
                            t.damping_ratio,
                        ),
                        free_vibration_s: self.optional(
                            "solver.free_vibration",
                            &s.free_vibration,
                            t.free_vibration_s,
                        ),
                    },
                }
            }
        };
        let probes_m = file
            .probes
            .iter()
            .flatten()
            .enumerate()
            .map(|(i, x)| self.number(&format!("probes.{}", i + 1), x))
            .collect();
        (
            Scenario {
                material,
                beam,
                load,
                solver,
                probes_m,
            },
            overrides,
        )
    }
}

/// The problem with a number of modes outside 1..=MAX_MODES.
pub fn modes_error(n: impl fmt::Display) -> FieldError {
    FieldError::new(
        "solver.modes",
        n,
        format!("must be a whole number from 1 to {MAX_MODES}"),
    )
}

pub fn parse_support(name: &str) -> Option<Support> {
    match name.to_ascii_lowercase().as_str() {
        "guided" => Some(Support::Sliding),
        other => Support::from_name(other),
    }
}

pub fn parse_load_model(name: &str) -> Option<LoadModel> {
    match name.to_ascii_lowercase().as_str() {
        "inertial" => Some(LoadModel::Inertial),
        "gravity" | "gravity-only" | "gravity_only" => Some(LoadModel::GravityOnly),
        _ => None,
    }
}

pub fn parse_kinematics(name: &str) -> Option<Kinematics> {
    match name.to_ascii_lowercase().as_str() {
        "paper" => Some(Kinematics::Paper),
        "centreline" | "centerline" => Some(Kinematics::Centreline),
        _ => None,
    }
}

pub fn parse_theory(name: &str) -> Option<BeamTheory> {
    match name.to_ascii_lowercase().as_str() {
        "timoshenko" => Some(BeamTheory::Timoshenko),
        "euler" | "euler-bernoulli" => Some(BeamTheory::Euler),
        _ => None,
    }
}

impl Scenario {
    /// Every problem with this scenario (SPEC §7), segment materials checked
    /// where they differ from `[material]`.
    pub fn validate(&self) -> Vec<FieldError> {
        let overrides: Vec<(usize, &'static str)> = self
            .beam
            .segments
            .iter()
            .enumerate()
            .filter(|(_, s)| s.material != self.material)
            .flat_map(|(i, _)| {
                [
                    "youngs_modulus",
                    "poisson_ratio",
                    "density",
                    "shear_coefficient",
                ]
                .map(|k| (i, k))
            })
            .collect();
        self.validate_with(&overrides)
    }

    fn validate_with(&self, overrides: &[(usize, &'static str)]) -> Vec<FieldError> {
        let mut errors = validate_material("material", &self.material);
        errors.extend(self.beam.validate_geometry());
        for (i, s) in self.beam.segments.iter().enumerate() {
            let prefix = format!("segment.{}", i + 1);
            errors.extend(
                validate_material(&prefix, &s.material)
                    .into_iter()
                    .filter(|e| {
                        overrides
                            .iter()
                            .any(|&(j, key)| j == i && e.field == format!("{prefix}.{key}"))
                    }),
            );
        }
        errors.extend(self.validate_load());
        errors.extend(self.validate_solver());
        errors.extend(self.validate_probes());
        if errors.is_empty() {
            errors.extend(self.validate_transit());
        }
        errors
    }

    fn validate_load(&self) -> Vec<FieldError> {
        let l = &self.load;
        let mut errors = Vec::new();
        errors.extend(check_number("load.mass", l.mass_kg, NumberRule::Positive));
        errors.extend(check_number(
            "load.speed",
            l.motion.speed_m_per_s,
            NumberRule::NonNegative,
        ));
        errors.extend(check_number(
            "load.acceleration",
            l.motion.acceleration_m_per_s2,
            NumberRule::Any,
        ));
        errors.extend(check_number(
            "load.start",
            l.motion.start_m,
            NumberRule::NonNegative,
        ));
        errors.extend(check_number(
            "load.gravity",
            l.gravity_m_per_s2,
            NumberRule::Positive,
        ));
        errors
    }

    fn validate_solver(&self) -> Vec<FieldError> {
        let s = &self.solver;
        let t = &s.transit;
        let mut errors = Vec::new();
        if !(1..=MAX_MODES).contains(&s.mode_count) {
            errors.push(modes_error(s.mode_count));
        }
        errors.extend(check_number(
            "solver.time_step",
            t.time_step_s,
            NumberRule::Positive,
        ));
        let beta = t.newmark.beta;
        if let Some(e) = check_number(
            "solver.beta",
            beta,
            NumberRule::Range { min: 0.0, max: 1.0 },
        ) {
            errors.push(e);
        } else if beta == 0.0 {
            errors.push(FieldError::new(
                "solver.beta",
                beta,
                "must be greater than 0 (the scheme is implicit in the displacement)",
            ));
        }
        errors.extend(check_number(
            "solver.gamma",
            t.newmark.gamma,
            NumberRule::Range { min: 0.5, max: 1.0 },
        ));
        errors.extend(check_number(
            "solver.damping_ratio",
            t.damping_ratio,
            NumberRule::Range { min: 0.0, max: 1.0 },
        ));
        errors.extend(check_number(
            "solver.free_vibration",
            t.free_vibration_s,
            NumberRule::NonNegative,
        ));
        errors
    }

    fn validate_probes(&self) -> Vec<FieldError> {
        let length_m = self.beam.length_m();
        if self.probes_m.len() > MAX_PROBES {
            return vec![FieldError::new(
                "probes",
                format!("{} points", self.probes_m.len()),
                format!("at most {MAX_PROBES} observation points"),
            )];
        }
        self.probes_m
            .iter()
            .enumerate()
            .filter_map(|(i, &x)| {
                let field = format!("probes.{}", i + 1);
                check_number(&field, x, NumberRule::NonNegative).or_else(|| {
                    // A beam with bad lengths has no L to hold the point against.
                    (length_m.is_finite() && x > length_m).then(|| {
                        FieldError::new(
                            &field,
                            x,
                            format!("must lie on the beam, from 0 to L = {length_m} m"),
                        )
                    })
                })
            })
            .collect()
    }

    /// The observation points: those asked for, else the free end if there
    /// is one, else midspan.
    pub fn probe_positions_m(&self) -> Vec<f64> {
        if self.probes_m.is_empty() {
            crate::dynamics::default_probes(self.beam.supports, self.beam.length_m())
        } else {
            self.probes_m.clone()
        }
    }

    /// Checks that need the other values valid: the load's start, that it
    /// reaches the exit, and the number of time steps.
    fn validate_transit(&self) -> Vec<FieldError> {
        let length_m = self.beam.length_m();
        let motion = &self.load.motion;
        if motion.start_m >= length_m {
            return vec![FieldError::new(
                "load.start",
                motion.start_m,
                format!("must be before the end of the beam (L = {length_m} m)"),
            )];
        }
        let Some(exit_s) = motion.exit_time_s(length_m) else {
            let (field, value) = if motion.acceleration_m_per_s2 < 0.0 {
                ("load.acceleration", motion.acceleration_m_per_s2)
            } else {
                ("load.speed", motion.speed_m_per_s)
            };
            let stop = if motion.acceleration_m_per_s2 < 0.0 {
                let distance = motion.speed_m_per_s.powi(2) / (-2.0 * motion.acceleration_m_per_s2);
                format!("; it stops {distance:.4} m after its start")
            } else {
                String::new()
            };
            return vec![FieldError::new(
                field,
                value,
                format!("the load never reaches the end of the beam (x = {length_m} m){stop}"),
            )];
        };
        let t = &self.solver.transit;
        let steps = (exit_s + t.free_vibration_s) / t.time_step_s;
        if steps > MAX_STEPS as f64 {
            return vec![FieldError::new(
                "solver.time_step",
                t.time_step_s,
                format!(
                    "the transit would take {steps:.3e} steps, more than the limit of {MAX_STEPS}; use a larger time step"
                ),
            )];
        }
        Vec::new()
    }

    /// The scenario as TOML, the schema's keys, in SI units.
    pub fn to_toml(&self) -> Result<String, toml::ser::Error> {
        let shear = |k: ShearCoefficient| match k {
            ShearCoefficient::Value(v) => NumberOrName::Number(v),
            ShearCoefficient::Cowper => NumberOrName::Name("cowper".into()),
        };
        let m = &self.material;
        let saved = SavedScenario {
            probes: self.probes_m.clone(),
            material: SavedMaterial {
                youngs_modulus: m.youngs_modulus_pa,
                poisson_ratio: m.poisson_ratio,
                density: m.density_kg_per_m3,
                shear_coefficient: shear(m.shear_coefficient),
            },
            supports: SavedSupports {
                left: self.beam.supports.left.name().into(),
                right: self.beam.supports.right.name().into(),
            },
            segment: self
                .beam
                .segments
                .iter()
                .map(|s| {
                    let sm = &s.material;
                    let differs = |a: f64, b: f64| (a != b).then_some(a);
                    SavedSegment {
                        length: s.length_m,
                        inner_diameter: s.inner_diameter_m,
                        outer_diameter: s.outer_diameter_m,
                        youngs_modulus: differs(sm.youngs_modulus_pa, m.youngs_modulus_pa),
                        poisson_ratio: differs(sm.poisson_ratio, m.poisson_ratio),
                        density: differs(sm.density_kg_per_m3, m.density_kg_per_m3),
                        shear_coefficient: (sm.shear_coefficient != m.shear_coefficient)
                            .then(|| shear(sm.shear_coefficient)),
                    }
                })
                .collect(),
            load: SavedLoad {
                mass: self.load.mass_kg,
                speed: self.load.motion.speed_m_per_s,
                acceleration: self.load.motion.acceleration_m_per_s2,
                start: self.load.motion.start_m,
                gravity: self.load.gravity_m_per_s2,
                model: self.load.model.name().into(),
                kinematics: self.load.kinematics.name().into(),
            },
            solver: SavedSolver {
                modes: self.solver.mode_count as i64,
                time_step: self.solver.transit.time_step_s,
                beta: self.solver.transit.newmark.beta,
                gamma: self.solver.transit.newmark.gamma,
                damping_ratio: self.solver.transit.damping_ratio,
                free_vibration: self.solver.transit.free_vibration_s,
                theory: self.solver.theory.name().into(),
            },
        };
        toml::to_string(&saved)
    }

    /// Writes the scenario to `path` atomically: a temporary file beside it,
    /// then a rename, so a crash never leaves a half-written scenario.
    pub fn save(&self, path: &Path) -> Result<(), ScenarioError> {
        let write_error = |source| ScenarioError::Write {
            path: path.display().to_string(),
            source,
        };
        let file_name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario.toml".into());
        let temporary = path.with_file_name(format!(".{file_name}.tmp-{}", std::process::id()));
        let text = self
            .to_toml()
            .map_err(|e| write_error(std::io::Error::other(e.to_string())))?;
        std::fs::write(&temporary, text).map_err(write_error)?;
        std::fs::rename(&temporary, path).map_err(|e| {
            let _ = std::fs::remove_file(&temporary);
            write_error(e)
        })
    }
}
