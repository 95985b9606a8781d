//! What a study can vary: a name as the scenario file spells it (or a short
//! alias), its unit, how it is set on a scenario, and the values it takes
//! (`FROM:TO:STEP` or a list).

use std::fmt;

use crate::model::ShearCoefficient;
use crate::scenario::Scenario;

/// A parameter of a scenario that a study varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Parameter {
    Mass,
    Speed,
    Acceleration,
    Start,
    Gravity,
    /// Segment index (from 0).
    SegmentLength(usize),
    SegmentInnerDiameter(usize),
    SegmentOuterDiameter(usize),
    /// k of every segment.
    ShearCoefficient,
    YoungsModulus,
    Density,
    Modes,
    TimeStep,
    DampingRatio,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    #[error(
        "unknown parameter {0:?}; the parameters are: mass, speed, acceleration, start, gravity, \
         segment.N.length, segment.N.inner_diameter, segment.N.outer_diameter, \
         shear_coefficient (k), youngs_modulus, density, modes, time_step, damping_ratio"
    )]
    Unknown(String),
    #[error("expected NAME=FROM:TO:STEP or NAME=V1,V2,…, got {0:?}")]
    Syntax(String),
    #[error("{name}: {text:?} is not a number")]
    NotANumber { name: String, text: String },
    #[error("{name}: {reason}")]
    BadRange { name: String, reason: String },
    #[error("segment {index} does not exist: the beam has {count} segment{}", if *count == 1 { "" } else { "s" })]
    NoSuchSegment { index: usize, count: usize },
}

impl Parameter {
    /// From a name: the scenario's field path (`load.mass`,
    /// `segment.3.outer_diameter`, `solver.modes`) or its short form
    /// (`mass`, `modes`, `k`, `dt`). Segments count from 1, as in the file.
    pub fn parse(name: &str) -> Result<Parameter, ParameterError> {
        let unknown = || ParameterError::Unknown(name.to_string());
        let lower = name.trim().to_ascii_lowercase();
        if let Some(rest) = lower.strip_prefix("segment.") {
            let (index, field) = rest.split_once('.').ok_or_else(unknown)?;
            let index: usize = index.parse().ok().filter(|&i| i >= 1).ok_or_else(unknown)?;
            let i = index - 1;
            return match field {
                "length" => Ok(Parameter::SegmentLength(i)),
                "inner_diameter" | "bore" => Ok(Parameter::SegmentInnerDiameter(i)),
                "outer_diameter" => Ok(Parameter::SegmentOuterDiameter(i)),
                _ => Err(unknown()),
            };
        }
        let short = lower
            .strip_prefix("load.")
            .or_else(|| lower.strip_prefix("solver."))
            .or_else(|| lower.strip_prefix("material."))
            .unwrap_or(&lower);
        Ok(match short {
            "mass" => Parameter::Mass,
            "speed" => Parameter::Speed,
            "acceleration" => Parameter::Acceleration,
            "start" => Parameter::Start,
            "gravity" => Parameter::Gravity,
            "shear_coefficient" | "k" => Parameter::ShearCoefficient,
            "youngs_modulus" | "e" => Parameter::YoungsModulus,
            "density" => Parameter::Density,
            "modes" => Parameter::Modes,
            "time_step" | "dt" => Parameter::TimeStep,
            "damping_ratio" | "zeta" => Parameter::DampingRatio,
            _ => return Err(unknown()),
        })
    }

    /// As the scenario file spells it.
    pub fn name(&self) -> String {
        match self {
            Parameter::Mass => "load.mass".into(),
            Parameter::Speed => "load.speed".into(),
            Parameter::Acceleration => "load.acceleration".into(),
            Parameter::Start => "load.start".into(),
            Parameter::Gravity => "load.gravity".into(),
            Parameter::SegmentLength(i) => format!("segment.{}.length", i + 1),
            Parameter::SegmentInnerDiameter(i) => format!("segment.{}.inner_diameter", i + 1),
            Parameter::SegmentOuterDiameter(i) => format!("segment.{}.outer_diameter", i + 1),
            Parameter::ShearCoefficient => "material.shear_coefficient".into(),
            Parameter::YoungsModulus => "material.youngs_modulus".into(),
            Parameter::Density => "material.density".into(),
            Parameter::Modes => "solver.modes".into(),
            Parameter::TimeStep => "solver.time_step".into(),
            Parameter::DampingRatio => "solver.damping_ratio".into(),
        }
    }

    /// The CSV column: the name with its unit (`mass_kg`, `segment3_outer_diameter_m`).
    pub fn column(&self) -> String {
        match self {
            Parameter::Mass => "mass_kg".into(),
            Parameter::Speed => "speed_m_per_s".into(),
            Parameter::Acceleration => "acceleration_m_per_s2".into(),
            Parameter::Start => "start_m".into(),
            Parameter::Gravity => "gravity_m_per_s2".into(),
            Parameter::SegmentLength(i) => format!("segment{}_length_m", i + 1),
            Parameter::SegmentInnerDiameter(i) => format!("segment{}_inner_diameter_m", i + 1),
            Parameter::SegmentOuterDiameter(i) => format!("segment{}_outer_diameter_m", i + 1),
            Parameter::ShearCoefficient => "shear_coefficient".into(),
            Parameter::YoungsModulus => "youngs_modulus_pa".into(),
            Parameter::Density => "density_kg_per_m3".into(),
            Parameter::Modes => "modes".into(),
            Parameter::TimeStep => "time_step_s".into(),
            Parameter::DampingRatio => "damping_ratio".into(),
        }
    }

    /// An axis title: what it is and its unit.
    pub fn label(&self) -> String {
        match self {
            Parameter::Mass => "mass m (kg)".into(),
            Parameter::Speed => "speed v₀ (m/s)".into(),
            Parameter::Acceleration => "acceleration a (m/s²)".into(),
            Parameter::Start => "start s₀ (m)".into(),
            Parameter::Gravity => "gravity g (m/s²)".into(),
            Parameter::SegmentLength(i) => format!("segment {} length (m)", i + 1),
            Parameter::SegmentInnerDiameter(i) => format!("segment {} bore d (m)", i + 1),
            Parameter::SegmentOuterDiameter(i) => format!("segment {} outer D (m)", i + 1),
            Parameter::ShearCoefficient => "shear coefficient k".into(),
            Parameter::YoungsModulus => "Young's modulus E (Pa)".into(),
            Parameter::Density => "density ρ (kg/m³)".into(),
            Parameter::Modes => "number of modes".into(),
            Parameter::TimeStep => "time step Δt (s)".into(),
            Parameter::DampingRatio => "damping ratio ζ".into(),
        }
    }

    /// Whether a change needs the beam's modes (or mesh) again; the others
    /// change only the transit.
    pub fn changes_the_beam(&self) -> bool {
        !matches!(
            self,
            Parameter::Mass
                | Parameter::Speed
                | Parameter::Acceleration
                | Parameter::Start
                | Parameter::Gravity
                | Parameter::TimeStep
                | Parameter::DampingRatio
        )
    }

    /// Only whole numbers.
    pub fn is_whole(&self) -> bool {
        matches!(self, Parameter::Modes)
    }

    /// The segment it names, if any.
    pub fn segment(&self) -> Option<usize> {
        match self {
            Parameter::SegmentLength(i)
            | Parameter::SegmentInnerDiameter(i)
            | Parameter::SegmentOuterDiameter(i) => Some(*i),
            _ => None,
        }
    }

    /// The value in a scenario.
    pub fn get(&self, s: &Scenario) -> f64 {
        let segment = |i: usize| &s.beam.segments[i.min(s.beam.segments.len() - 1)];
        match self {
            Parameter::Mass => s.load.mass_kg,
            Parameter::Speed => s.load.motion.speed_m_per_s,
            Parameter::Acceleration => s.load.motion.acceleration_m_per_s2,
            Parameter::Start => s.load.motion.start_m,
            Parameter::Gravity => s.load.gravity_m_per_s2,
            Parameter::SegmentLength(i) => segment(*i).length_m,
            Parameter::SegmentInnerDiameter(i) => segment(*i).inner_diameter_m,
            Parameter::SegmentOuterDiameter(i) => segment(*i).outer_diameter_m,
            Parameter::ShearCoefficient => match s.material.shear_coefficient {
                ShearCoefficient::Value(k) => k,
                ShearCoefficient::Cowper => f64::NAN,
            },
            Parameter::YoungsModulus => s.material.youngs_modulus_pa,
            Parameter::Density => s.material.density_kg_per_m3,
            Parameter::Modes => s.solver.mode_count as f64,
            Parameter::TimeStep => s.solver.transit.time_step_s,
            Parameter::DampingRatio => s.solver.transit.damping_ratio,
        }
    }

    /// Sets the value on a scenario (material values on every segment that
    /// shares the `[material]` value). Checking is the scenario's own.
    pub fn set(&self, s: &mut Scenario, value: f64) {
        match self {
            Parameter::Mass => s.load.mass_kg = value,
            Parameter::Speed => s.load.motion.speed_m_per_s = value,
            Parameter::Acceleration => s.load.motion.acceleration_m_per_s2 = value,
            Parameter::Start => s.load.motion.start_m = value,
            Parameter::Gravity => s.load.gravity_m_per_s2 = value,
            Parameter::SegmentLength(i) => s.beam.segments[*i].length_m = value,
            Parameter::SegmentInnerDiameter(i) => s.beam.segments[*i].inner_diameter_m = value,
            Parameter::SegmentOuterDiameter(i) => s.beam.segments[*i].outer_diameter_m = value,
            Parameter::ShearCoefficient => {
                let k = ShearCoefficient::Value(value);
                s.material.shear_coefficient = k;
                for segment in &mut s.beam.segments {
                    segment.material.shear_coefficient = k;
                }
            }
            Parameter::YoungsModulus => {
                let shared = s.material.youngs_modulus_pa;
                s.material.youngs_modulus_pa = value;
                for segment in &mut s.beam.segments {
                    if segment.material.youngs_modulus_pa == shared {
                        segment.material.youngs_modulus_pa = value;
                    }
                }
            }
            Parameter::Density => {
                let shared = s.material.density_kg_per_m3;
                s.material.density_kg_per_m3 = value;
                for segment in &mut s.beam.segments {
                    if segment.material.density_kg_per_m3 == shared {
                        segment.material.density_kg_per_m3 = value;
                    }
                }
            }
            // Whole and positive by the axis's check; the scenario checks the range.
            Parameter::Modes => s.solver.mode_count = value.max(0.0) as usize,
            Parameter::TimeStep => s.solver.transit.time_step_s = value,
            Parameter::DampingRatio => s.solver.transit.damping_ratio = value,
        }
    }
}

impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

/// The most values one axis may take.
pub const MAX_AXIS_VALUES: usize = 100_000;

/// One axis of a study: a parameter and its values, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub parameter: Parameter,
    pub values: Vec<f64>,
}

impl Axis {
    /// `NAME=FROM:TO:STEP` (FROM, FROM + STEP, … up to TO, which is included
    /// when the steps reach it to within 10⁻⁹ of a step) or `NAME=V1,V2,…`.
    pub fn parse(spec: &str) -> Result<Axis, ParameterError> {
        let (name, values) = spec
            .split_once('=')
            .ok_or_else(|| ParameterError::Syntax(spec.to_string()))?;
        let parameter = Parameter::parse(name)?;
        let pname = parameter.name();
        let number = |text: &str| {
            text.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| ParameterError::NotANumber {
                    name: pname.clone(),
                    text: text.trim().to_string(),
                })
        };
        let bad = |reason: String| ParameterError::BadRange {
            name: pname.clone(),
            reason,
        };
        let values: Vec<f64> = if values.contains(':') {
            let parts: Vec<&str> = values.split(':').collect();
            let [from, to, step] = parts[..] else {
                return Err(ParameterError::Syntax(spec.to_string()));
            };
            let (from, to, step) = (number(from)?, number(to)?, number(step)?);
            if step <= 0.0 {
                return Err(bad(format!("the step must be greater than 0, got {step}")));
            }
            if to < from {
                return Err(bad(format!("TO ({to}) is below FROM ({from})")));
            }
            let steps = ((to - from) / step * (1.0 + 1e-12) + 1e-9).floor();
            if steps + 1.0 > MAX_AXIS_VALUES as f64 {
                return Err(bad(format!(
                    "{} values, more than the limit of {MAX_AXIS_VALUES}",
                    steps + 1.0
                )));
            }
            // from + k·step, not repeated sums: no drift over long axes.
            (0..=steps as usize)
                .map(|k| from + k as f64 * step)
                .collect()
        } else {
            values.split(',').map(number).collect::<Result<_, _>>()?
        };
        if values.is_empty() || values.len() > MAX_AXIS_VALUES {
            return Err(bad(format!(
                "needs from 1 to {MAX_AXIS_VALUES} values, got {}",
                values.len()
            )));
        }
        if parameter.is_whole()
            && let Some(v) = values.iter().find(|v| v.fract() != 0.0)
        {
            return Err(bad(format!("takes whole numbers, got {v}")));
        }
        Ok(Axis { parameter, values })
    }

    /// Checks the axis fits the scenario (its segment exists).
    pub fn check(&self, scenario: &Scenario) -> Result<(), ParameterError> {
        match self.parameter.segment() {
            Some(i) if i >= scenario.beam.segments.len() => Err(ParameterError::NoSuchSegment {
                index: i + 1,
                count: scenario.beam.segments.len(),
            }),
            _ => Ok(()),
        }
    }
}
