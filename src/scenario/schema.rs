//! The scenario file as written: every value keeps its place in the file, so
//! a bad one can be reported by line and column. Keys are SI units; this
//! schema is a contract (keys may be added, none renamed).

use serde::{Deserialize, Serialize};
use toml::Spanned;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileScenario {
    /// Observation points, m from the left end (a top-level key).
    #[serde(default)]
    pub probes: Option<Vec<Spanned<f64>>>,
    pub material: FileMaterial,
    #[serde(default)]
    pub supports: Option<FileSupports>,
    #[serde(default)]
    pub segment: Vec<FileSegment>,
    #[serde(default)]
    pub load: Option<FileLoad>,
    #[serde(default)]
    pub solver: Option<FileSolver>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileMaterial {
    pub youngs_modulus: Spanned<f64>,
    pub poisson_ratio: Spanned<f64>,
    pub density: Spanned<f64>,
    pub shear_coefficient: Spanned<NumberOrName>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileSupports {
    pub left: Option<Spanned<String>>,
    pub right: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileSegment {
    pub length: Spanned<f64>,
    #[serde(default)]
    pub inner_diameter: Option<Spanned<f64>>,
    pub outer_diameter: Spanned<f64>,
    // Optional per-segment material, overriding [material] key by key.
    pub youngs_modulus: Option<Spanned<f64>>,
    pub poisson_ratio: Option<Spanned<f64>>,
    pub density: Option<Spanned<f64>>,
    pub shear_coefficient: Option<Spanned<NumberOrName>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileLoad {
    pub mass: Option<Spanned<f64>>,
    pub speed: Option<Spanned<f64>>,
    pub acceleration: Option<Spanned<f64>>,
    pub start: Option<Spanned<f64>>,
    pub gravity: Option<Spanned<f64>>,
    pub model: Option<Spanned<String>>,
    pub kinematics: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileSolver {
    pub modes: Option<Spanned<i64>>,
    pub time_step: Option<Spanned<f64>>,
    pub beta: Option<Spanned<f64>>,
    pub gamma: Option<Spanned<f64>>,
    pub damping_ratio: Option<Spanned<f64>>,
    /// Seconds of free vibration to follow after the exit.
    pub free_vibration: Option<Spanned<f64>>,
    /// "timoshenko" or "euler".
    pub theory: Option<Spanned<String>>,
}

/// A value that is a number or a name: `shear_coefficient = 0.75 | "cowper"`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum NumberOrName {
    Number(f64),
    Name(String),
}

impl<'de> Deserialize<'de> for NumberOrName {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = NumberOrName;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or the string \"cowper\"")
            }
            fn visit_f64<E>(self, v: f64) -> Result<NumberOrName, E> {
                Ok(NumberOrName::Number(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<NumberOrName, E> {
                Ok(NumberOrName::Number(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<NumberOrName, E> {
                Ok(NumberOrName::Number(v as f64))
            }
            fn visit_str<E>(self, v: &str) -> Result<NumberOrName, E> {
                Ok(NumberOrName::Name(v.to_owned()))
            }
        }
        deserializer.deserialize_any(Visitor)
    }
}

/// The scenario as it is saved: plain values, the same keys.
#[derive(Debug, Serialize)]
pub struct SavedScenario {
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub probes: Vec<f64>,
    pub material: SavedMaterial,
    pub supports: SavedSupports,
    pub segment: Vec<SavedSegment>,
    pub load: SavedLoad,
    pub solver: SavedSolver,
}

#[derive(Debug, Serialize)]
pub struct SavedMaterial {
    pub youngs_modulus: f64,
    pub poisson_ratio: f64,
    pub density: f64,
    pub shear_coefficient: NumberOrName,
}

#[derive(Debug, Serialize)]
pub struct SavedSupports {
    pub left: String,
    pub right: String,
}

#[derive(Debug, Serialize)]
pub struct SavedSegment {
    pub length: f64,
    pub inner_diameter: f64,
    pub outer_diameter: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub youngs_modulus: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shear_coefficient: Option<NumberOrName>,
}

#[derive(Debug, Serialize)]
pub struct SavedLoad {
    pub mass: f64,
    pub speed: f64,
    pub acceleration: f64,
    pub start: f64,
    pub gravity: f64,
    pub model: String,
    pub kinematics: String,
}

#[derive(Debug, Serialize)]
pub struct SavedSolver {
    pub modes: i64,
    pub time_step: f64,
    pub beta: f64,
    pub gamma: f64,
    pub damping_ratio: f64,
    pub free_vibration: f64,
    pub theory: String,
}
