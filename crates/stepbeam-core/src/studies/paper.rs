//! The paper's studies (docs/theory.md §3), as sweeps on the Table 1 beam, its
//! Table 4 recomputed with our finite elements beside it, and its claims
//! checked against our numbers: each one holds, holds in its trend but not
//! at every point, or does not hold. Nothing is forced: the verdicts are
//! computed from the results.

use std::collections::HashMap;
use std::fmt::Write as _;

use super::parameter::Axis;
use super::sweep::{Sweep, SweepError, SweepResult};
use crate::analysis::{Analysis, AnalysisError, Comparisons, Method, Request, frequencies_hz};
use crate::dynamics::LoadComparison;
use crate::fem::DEFAULT_ELEMENTS_PER_SEGMENT;
use crate::model::{BeamTheory, ShearCoefficient};
use crate::scenario::{Draft, Scenario};

/// One of the paper's studies: a sweep and the figures it stands for.
#[derive(Debug, Clone)]
pub struct Study {
    /// Its folder.
    pub name: &'static str,
    pub title: &'static str,
    /// The paper's figures it regenerates.
    pub figures: &'static str,
    pub sweep: Sweep,
}

/// The paper's Table 1 beam and load, with `modes` modes.
pub fn paper_scenario(modes: usize) -> Scenario {
    // The built-in preset is valid (a test holds it so).
    let mut s = Draft::preset("paper")
        .and_then(Draft::validate)
        .unwrap_or_default();
    s.solver.mode_count = modes;
    s
}

fn axis(spec: &str) -> Result<Axis, SweepError> {
    Ok(Axis::parse(spec)?)
}

/// The paper's sweeps (docs/theory.md §3) and the convergence studies, in order.
pub fn studies(modes: usize) -> Result<Vec<Study>, SweepError> {
    let base = paper_scenario(modes);
    let method = Method::TransferMatrix(BeamTheory::Timoshenko);
    let study = |name, title, figures, axes: Vec<Axis>| -> Result<Study, SweepError> {
        Ok(Study {
            name,
            title,
            figures,
            sweep: Sweep::new(base.clone(), method, axes)?,
        })
    };
    Ok(vec![
        study(
            "mass",
            "Mass 5 to 500 kg at 100 m/s",
            "Figs. 8 and 9",
            vec![axis("mass=5:500:5")?],
        )?,
        study(
            "speed",
            "Speed 150 to 750 m/s with 10 kg",
            "Figs. 10 and 11",
            vec![axis("speed=150:750:5")?],
        )?,
        study(
            "acceleration",
            "Acceleration 0 to 2000 m/s² with 10 kg from 100 m/s",
            "Figs. 12 and 13",
            vec![axis("acceleration=0:2000:10")?],
        )?,
        study(
            "mass-speed",
            "Speed 100 to 750 m/s for 10, 20, 50 and 100 kg",
            "Fig. 14",
            vec![axis("speed=100:750:10")?, axis("mass=10,20,50,100")?],
        )?,
        study(
            "mass-acceleration",
            "Acceleration 0 to 2000 m/s² from 100 m/s for 10, 20, 50 and 100 kg",
            "Fig. 15",
            vec![axis("acceleration=0:2000:50")?, axis("mass=10,20,50,100")?],
        )?,
        study(
            "convergence-modes",
            "Convergence in the number of modes (10 kg at 100 m/s)",
            "beyond the paper",
            vec![axis("modes=1:40:1")?],
        )?,
        study(
            "convergence-time-step",
            "Convergence in the time step (10 kg at 100 m/s)",
            "beyond the paper",
            vec![axis(
                "time_step=1.6e-3,8e-4,4e-4,2e-4,1e-4,5e-5,2.5e-5,1.25e-5",
            )?],
        )?,
    ])
}

/// A Table 4 row as the paper prints it: (ANSYS, Timoshenko, Euler) in Hz
/// for the first four modes, and the preset of its beam.
pub struct PrintedRow {
    pub beam: &'static str,
    pub preset: &'static str,
    pub hz: [[f64; 3]; 4],
}

/// The paper's Table 4, as printed.
pub const PRINTED_TABLE4: [PrintedRow; 6] = [
    PrintedRow {
        beam: "4 m thick",
        preset: "table4-4m-thick",
        hz: [
            [55.16, 55.62, 57.57],
            [210.2, 215.94, 247.36],
            [444.56, 464.18, 599.25],
            [709.51, 749.94, 1089.49],
        ],
    },
    PrintedRow {
        beam: "4 m middling",
        preset: "table4-4m-middling",
        hz: [
            [28.45, 28.54, 28.78],
            [118.03, 119.13, 123.68],
            [272.17, 276.88, 299.63],
            [467.72, 479.57, 544.75],
        ],
    },
    PrintedRow {
        beam: "4 m slender",
        preset: "table4-4m-slender",
        hz: [
            [14.34, 14.36, 14.39],
            [61.07, 61.24, 61.84],
            [145.9, 146.65, 149.81],
            [260.73, 262.77, 272.37],
        ],
    },
    PrintedRow {
        beam: "8 m thick",
        preset: "table4-8m-thick",
        hz: [
            [14.23, 14.26, 14.39],
            [59.02, 59.54, 61.84],
            [136.09, 138.37, 149.81],
            [233.86, 239.66, 272.37],
        ],
    },
    PrintedRow {
        beam: "8 m middling",
        preset: "table4-8m-middling",
        hz: [
            [7.17, 7.18, 7.2],
            [30.53, 30.61, 30.92],
            [72.95, 73.33, 74.91],
            [130.36, 131.39, 136.19],
        ],
    },
    PrintedRow {
        beam: "8 m slender",
        preset: "table4-8m-slender",
        hz: [
            [3.59, 3.59, 3.6],
            [15.4, 15.42, 15.46],
            [37.19, 37.25, 37.45],
            [67.31, 67.46, 68.09],
        ],
    },
];

/// One frequency of Table 4: the paper's three and our three (finite
/// elements, Timoshenko and Euler transfer matrices), in Hz.
#[derive(Debug, Clone, PartialEq)]
pub struct Table4Entry {
    pub beam: &'static str,
    pub mode: usize,
    pub paper: [f64; 3],
    pub ours: [f64; 3],
    /// Timoshenko transfer matrices with Cowper's k instead of 0.75: what
    /// ANSYS BEAM188 is closer to.
    pub cowper_hz: f64,
}

/// Table 4 recomputed: our FEM (20 Timoshenko elements per segment, k as
/// the scenario gives it), Timoshenko and Euler.
pub fn table4() -> Result<Vec<Table4Entry>, AnalysisError> {
    let mut out = Vec::new();
    for row in &PRINTED_TABLE4 {
        let mut scenario = Draft::preset(row.preset)
            .and_then(Draft::validate)
            .unwrap_or_default();
        scenario.solver.mode_count = 4;
        let fem = frequencies_hz(
            &scenario,
            Method::FiniteElements {
                elements_per_segment: DEFAULT_ELEMENTS_PER_SEGMENT,
            },
        )?
        .0;
        let timoshenko =
            frequencies_hz(&scenario, Method::TransferMatrix(BeamTheory::Timoshenko))?.0;
        let euler = frequencies_hz(&scenario, Method::TransferMatrix(BeamTheory::Euler))?.0;
        let k = ShearCoefficient::Cowper;
        scenario.material.shear_coefficient = k;
        for segment in &mut scenario.beam.segments {
            segment.material.shear_coefficient = k;
        }
        let cowper = frequencies_hz(&scenario, Method::TransferMatrix(BeamTheory::Timoshenko))?.0;
        for mode in 0..4 {
            out.push(Table4Entry {
                beam: row.beam,
                mode: mode + 1,
                paper: row.hz[mode],
                ours: [fem[mode], timoshenko[mode], euler[mode]],
                cowper_hz: cowper[mode],
            });
        }
    }
    Ok(out)
}

/// The paper's load on its beam by every model: (model, y_I, y_g, λ_I).
pub fn four_models(modes: usize) -> Result<Vec<(&'static str, f64, f64, f64)>, AnalysisError> {
    let scenario = paper_scenario(modes);
    let analysis = Analysis::run(
        &scenario,
        &Request {
            method: Method::TransferMatrix(BeamTheory::Timoshenko),
            comparisons: Comparisons {
                euler: true,
                fem: Some(DEFAULT_ELEMENTS_PER_SEGMENT),
            },
            envelope: false,
            probes: false,
        },
    )?;
    let row = |name: &'static str, c: &LoadComparison| {
        (
            name,
            c.inertial.exit().deflection_m,
            c.gravity_only.exit().deflection_m,
            c.inertia_coefficient_percent().unwrap_or(f64::NAN),
        )
    };
    let mut rows = vec![row("Timoshenko, transfer matrices", &analysis.transits)];
    if let Some(euler) = &analysis.euler {
        rows.push(row("Euler–Bernoulli, transfer matrices", &euler.transits));
    }
    if let Some(fem) = &analysis.fem {
        rows.push(row(
            "Timoshenko finite elements (20 per segment)",
            &fem.transits,
        ));
    }
    Ok(rows)
}

/// What our numbers say of a claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    Holds,
    /// True of the ends of the range, not at every point of it.
    HoldsInTrend,
    DoesNotHold,
}

impl Verdict {
    pub fn text(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::HoldsInTrend => "holds in trend, not at every point",
            Verdict::DoesNotHold => "does not hold",
        }
    }
}

/// One of the paper's claims, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    pub statement: &'static str,
    /// Where the paper says it.
    pub source: &'static str,
    pub verdict: Verdict,
    /// Our numbers, in a sentence.
    pub evidence: String,
}

/// A column of a one-parameter result as (parameter value, result) pairs.
fn series(result: &SweepResult, column: &str) -> Vec<(f64, f64)> {
    let k = result.column(column).unwrap_or(0);
    result
        .points
        .iter()
        .map(|p| (p.values[0], p.outputs[k]))
        .collect()
}

/// A column of a two-parameter result along the first axis, at a value of the second.
fn series_at(result: &SweepResult, column: &str, second: f64) -> Vec<(f64, f64)> {
    let k = result.column(column).unwrap_or(0);
    result
        .points
        .iter()
        .filter(|p| p.values[1] == second)
        .map(|p| (p.values[0], p.outputs[k]))
        .collect()
}

fn value_at(points: &[(f64, f64)], x: f64) -> f64 {
    points
        .iter()
        .find(|p| (p.0 - x).abs() <= 1e-9 * x.abs().max(1.0))
        .map_or(f64::NAN, |p| p.1)
}

/// Whether values rise (`sign` 1) or fall (−1) at every step, at the ends
/// only, or not even there; and how many steps go the claimed way.
fn monotone(points: &[(f64, f64)], sign: f64) -> (Verdict, usize, usize) {
    let steps = points.len().saturating_sub(1);
    let good = points
        .windows(2)
        .filter(|w| sign * (w[1].1 - w[0].1) > 0.0)
        .count();
    let ends = match (points.first(), points.last()) {
        (Some(a), Some(b)) => sign * (b.1 - a.1) > 0.0,
        _ => false,
    };
    let verdict = if good == steps && steps > 0 {
        Verdict::Holds
    } else if ends {
        Verdict::HoldsInTrend
    } else {
        Verdict::DoesNotHold
    };
    (verdict, good, steps)
}

fn um(m: f64) -> String {
    format!("{:.2} µm", m * 1e6)
}

/// The claims of docs/theory.md §3, checked on the studies' results (by name) and
/// Table 4.
pub fn claims(results: &HashMap<&str, SweepResult>, table: &[Table4Entry]) -> Vec<Claim> {
    let mut out = Vec::new();
    let get = |name: &str| results.get(name);
    let (yi, yg, li) = (
        "inertial_exit_deflection_m",
        "gravity_only_exit_deflection_m",
        "inertia_coefficient_percent",
    );

    if let Some(r) = get("mass") {
        let (a, b) = (series(r, yi), series(r, yg));
        let (va, ga, n) = monotone(&a, 1.0);
        let (vb, gb, _) = monotone(&b, 1.0);
        let verdict = if va == Verdict::Holds && vb == Verdict::Holds {
            Verdict::Holds
        } else if va != Verdict::DoesNotHold && vb != Verdict::DoesNotHold {
            Verdict::HoldsInTrend
        } else {
            Verdict::DoesNotHold
        };
        out.push(Claim {
            statement: "The exit response grows with the mass.",
            source: "§3.2.1, Fig. 8",
            verdict,
            evidence: format!(
                "y_I {} → {}, y_g {} → {} from 5 to 500 kg; rising in {ga} and {gb} of {n} steps",
                um(a[0].1),
                um(a[a.len() - 1].1),
                um(b[0].1),
                um(b[b.len() - 1].1)
            ),
        });
        let l = series(r, li);
        let (v, g, n) = monotone(&l, 1.0);
        out.push(Claim {
            statement: "λ_I grows with the mass.",
            source: "§3.2.1, Fig. 9",
            verdict: v,
            evidence: format!(
                "λ_I {:.3} % at 5 kg → {:.3} % at 500 kg; rising in {g} of {n} steps",
                l[0].1,
                l[l.len() - 1].1
            ),
        });
    }

    // The inertial response below the gravity-only one, over the three sweeps.
    let mut below = (0usize, 0usize);
    let mut worst = (f64::NEG_INFINITY, String::new());
    for name in ["mass", "speed", "acceleration"] {
        if let Some(r) = get(name) {
            for (a, b) in series(r, yi).iter().zip(series(r, yg)) {
                below.1 += 1;
                if a.1 < b.1 {
                    below.0 += 1;
                }
                let excess = (a.1 - b.1) / b.1.abs();
                if excess > worst.0 {
                    worst = (excess, format!("{name} = {}", a.0));
                }
            }
        }
    }
    if below.1 > 0 {
        out.push(Claim {
            statement: "The inertial response is below the gravity-only one.",
            source: "§3.2, Figs. 8, 10, 12; Eq. 35",
            verdict: if below.0 == below.1 {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!(
                "y_I < y_g at {} of {} points of the mass, speed and acceleration sweeps; \
                 closest at {} (y_I − y_g = {:+.3} % of y_g)",
                below.0,
                below.1,
                worst.1,
                worst.0 * 100.0
            ),
        });
    }

    if let Some(r) = get("speed") {
        let (a, b) = (series(r, yi), series(r, yg));
        let (va, ga, n) = monotone(&a, -1.0);
        let (vb, gb, _) = monotone(&b, -1.0);
        let verdict = if va == Verdict::Holds && vb == Verdict::Holds {
            Verdict::Holds
        } else if va != Verdict::DoesNotHold && vb != Verdict::DoesNotHold {
            Verdict::HoldsInTrend
        } else {
            Verdict::DoesNotHold
        };
        out.push(Claim {
            statement: "The exit response falls with the speed.",
            source: "§3.2.2, Fig. 10",
            verdict,
            evidence: format!(
                "y_I {} → {}, y_g {} → {} from 150 to 750 m/s; falling in {ga} and {gb} of {n} steps",
                um(a[0].1),
                um(a[a.len() - 1].1),
                um(b[0].1),
                um(b[b.len() - 1].1)
            ),
        });
        let l = series(r, li);
        let (v, g, n) = monotone(&l, 1.0);
        out.push(Claim {
            statement: "λ_I grows with the speed.",
            source: "§3.2.2, Fig. 11",
            verdict: v,
            evidence: format!(
                "λ_I {:.3} % at 150 m/s → {:.3} % at 750 m/s; rising in {g} of {n} steps",
                l[0].1,
                l[l.len() - 1].1
            ),
        });
    }

    if let Some(r) = get("acceleration") {
        let (a, b) = (series(r, yi), series(r, yg));
        let rel = |p: &[(f64, f64)], x: f64| (value_at(p, x) / p[0].1 - 1.0) * 100.0;
        let (va, _, n) = monotone(&a, 1.0);
        let (vb, _, _) = monotone(&b, 1.0);
        let verdict = if va == Verdict::Holds && vb == Verdict::Holds {
            Verdict::Holds
        } else if va != Verdict::DoesNotHold && vb != Verdict::DoesNotHold {
            Verdict::HoldsInTrend
        } else {
            Verdict::DoesNotHold
        };
        out.push(Claim {
            statement: "The exit response grows with the acceleration.",
            source: "§3.2.3, Fig. 12",
            verdict,
            evidence: format!(
                "y_g changes by {:+.2} % at 500 m/s² and {:+.2} % at 2000 m/s², y_I by {:+.2} % \
                 and {:+.2} % ({n} steps): nearly flat, then falling as the transit gets shorter",
                rel(&b, 500.0),
                rel(&b, 2000.0),
                rel(&a, 500.0),
                rel(&a, 2000.0)
            ),
        });
        let l = series(r, li);
        let (v, g, n) = monotone(&l, 1.0);
        out.push(Claim {
            statement: "λ_I grows with the acceleration.",
            source: "§3.2.3, Fig. 13",
            verdict: v,
            evidence: format!(
                "λ_I {:.3} % at 0 → {:.3} % at 2000 m/s²; rising in {g} of {n} steps",
                l[0].1,
                l[l.len() - 1].1
            ),
        });
        let (l0, l1, l2) = (
            value_at(&l, 0.0),
            value_at(&l, 1000.0),
            value_at(&l, 2000.0),
        );
        out.push(Claim {
            statement: "λ_I is nearly flat up to 1000 m/s² and rises faster beyond.",
            source: "§3.2.3, Fig. 13",
            verdict: if l2 - l1 > l1 - l0 && l1 >= l0 {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!(
                "λ_I rises by {:.3} points from 0 to 1000 m/s² and by {:.3} from 1000 to 2000",
                l1 - l0,
                l2 - l1
            ),
        });
    }

    if let (Some(m), Some(s), Some(a)) = (get("mass"), get("speed"), get("acceleration")) {
        let span = |r: &SweepResult| {
            let l = series(r, li);
            let (lo, hi) = l
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p.1), hi.max(p.1))
                });
            (lo, hi)
        };
        let (sm, ss, sa) = (span(m), span(s), span(a));
        let width = |s: (f64, f64)| s.1 - s.0;
        out.push(Claim {
            statement: "Of mass, speed and acceleration, the mass matters most to λ_I.",
            source: "§3.3.1, Fig. 14; Conclusions",
            verdict: if width(sm) > width(ss) && width(sm) > width(sa) {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!(
                "over the paper's ranges λ_I spans {:.2}–{:.2} % with the mass (5–500 kg), \
                 {:.2}–{:.2} % with the speed (150–750 m/s), {:.2}–{:.2} % with the \
                 acceleration (0–2000 m/s²)",
                sm.0, sm.1, ss.0, ss.1, sa.0, sa.1
            ),
        });
    }

    if let Some(r) = get("mass-speed") {
        let l50 = series_at(r, li, 50.0);
        let l100 = series_at(r, li, 100.0);
        let (a, b) = (value_at(&l50, 150.0), value_at(&l100, 150.0));
        out.push(Claim {
            statement: "At 150 m/s, λ_I of 100 kg is more than twice that of 50 kg.",
            source: "§3.3.1, Fig. 14",
            verdict: if b > 2.0 * a {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!(
                "λ_I = {b:.3} % for 100 kg and {a:.3} % for 50 kg: {:.2} times",
                b / a
            ),
        });
        let at = value_at(&l50, 120.0);
        out.push(Claim {
            statement: "λ_I exceeds 5 % for 50 kg at 120 m/s.",
            source: "§3.3.1, Fig. 14",
            verdict: if at > 5.0 {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!("λ_I = {at:.3} %"),
        });
        let lowest = l100.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        out.push(Claim {
            statement: "For a large mass λ_I cannot be neglected at any speed.",
            source: "§3.3.1, Fig. 14",
            verdict: if lowest > 5.0 {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!(
                "for 100 kg λ_I is at least {lowest:.3} % from 100 to 750 m/s (5 % is the \
                 paper's own threshold of not negligible)"
            ),
        });
    }

    if let Some(r) = get("mass-acceleration") {
        let highest = |m: f64| {
            series_at(r, li, m)
                .iter()
                .map(|p| p.1)
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let at_zero = |m: f64| value_at(&series_at(r, li, m), 0.0);
        let (z10, z20) = (at_zero(10.0), at_zero(20.0));
        out.push(Claim {
            statement: "For 10 and 20 kg at a constant 100 m/s, λ_I is below 2 %.",
            source: "§3.2.1, Fig. 9",
            verdict: if z10 < 2.0 && z20 < 2.0 {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!("λ_I = {z10:.3} % for 10 kg and {z20:.3} % for 20 kg"),
        });
        let (h10, h20) = (highest(10.0), highest(20.0));
        out.push(Claim {
            statement: "For 10 and 20 kg, λ_I stays below 2 % (from 100 m/s, 0 to 2000 m/s²).",
            source: "§3.3.2, Fig. 15",
            verdict: if h10 < 2.0 && h20 < 2.0 {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!("the largest λ_I is {h10:.3} % for 10 kg and {h20:.3} % for 20 kg"),
        });
    }

    if !table.is_empty() {
        let deviation = |e: &Table4Entry, model: usize| (e.ours[model] / e.ours[0] - 1.0).abs();
        let closer = table
            .iter()
            .filter(|e| deviation(e, 1) < deviation(e, 2))
            .count();
        out.push(Claim {
            statement: "Timoshenko is closer to the finite elements than Euler–Bernoulli.",
            source: "§3.1, Tables 2 and 4",
            verdict: if closer == table.len() {
                Verdict::Holds
            } else {
                Verdict::DoesNotHold
            },
            evidence: format!(
                "for {closer} of the {} frequencies of Table 4, against our finite elements",
                table.len()
            ),
        });
        if let Some(e) = table.iter().find(|e| e.beam == "4 m thick" && e.mode == 4) {
            let ours = deviation(e, 1) * 100.0;
            let printed = (e.paper[1] / e.paper[0] - 1.0) * 100.0;
            let cowper = (e.cowper_hz / e.paper[0] - 1.0) * 100.0;
            out.push(Claim {
                statement: "On the 4 m thick beam Timoshenko's 4th frequency is more than 5 % \
                            from the finite elements.",
                source: "§3.1, Table 4",
                verdict: if ours > 5.0 {
                    Verdict::Holds
                } else {
                    Verdict::DoesNotHold
                },
                evidence: format!(
                    "{ours:.3} % from our Timoshenko elements with the same k = 0.75; the paper's \
                     {printed:.2} % is against ANSYS BEAM188, whose own shear correction differs: \
                     with Cowper's k our transfer matrices are {cowper:+.2} % from the paper's \
                     FEM value"
                ),
            });
        }
    }
    out
}

/// The report, as Markdown: the claims, Table 4, the four models, the
/// figures and how to make them again.
pub fn report(
    modes: usize,
    studies: &[Study],
    results: &HashMap<&str, SweepResult>,
    figures: &HashMap<&str, Vec<String>>,
    table: &[Table4Entry],
    models: &[(&'static str, f64, f64, f64)],
) -> String {
    let mut r = String::new();
    let scenario = paper_scenario(modes);
    let t = &scenario.solver.transit;
    let _ = writeln!(r, "# The paper's studies, recomputed by stepbeam\n");
    let _ = writeln!(
        r,
        "\"Vibration characteristics of Timoshenko stepped beam under moving load considering \
         inertial effect\": its Table 1 beam (five steps, 4 m, clamped at the breech), \
         Timoshenko transfer-matrix modes ({modes} modes), Newmark-β (β = {}, γ = {}, \
         Δt = {} s), paper kinematics, no damping. λ_I = |y_I − y_g| / |y_g| at the muzzle as \
         the load leaves it (Eq. 38). Made by `stepbeam paper`.\n",
        t.newmark.beta, t.newmark.gamma, t.time_step_s
    );
    let list = claims(results, table);
    let holding = list.iter().filter(|c| c.verdict == Verdict::Holds).count();
    let _ = writeln!(r, "## The paper's claims\n");
    let _ = writeln!(
        r,
        "{holding} of {} hold as stated; the others are marked.\n",
        list.len()
    );
    let _ = writeln!(r, "| claim | where | verdict | our numbers |");
    let _ = writeln!(r, "|---|---|---|---|");
    for c in &list {
        let verdict = match c.verdict {
            Verdict::Holds => c.verdict.text().to_string(),
            _ => format!("**{}**", c.verdict.text()),
        };
        let _ = writeln!(
            r,
            "| {} | {} | {} | {} |",
            c.statement, c.source, verdict, c.evidence
        );
    }

    let _ = writeln!(r, "\n## Table 4: natural frequencies (Hz)\n");
    let _ = writeln!(
        r,
        "The paper's columns as printed (its FEM is ANSYS BEAM188), then ours: Timoshenko \
         finite elements (20 per segment, k = 0.75 as the transfer matrices use), Timoshenko \
         and Euler transfer matrices. Δ is from the FEM of the same source. Also in \
         `table4.csv`.\n"
    );
    let _ = writeln!(
        r,
        "| beam | mode | paper FEM | paper Timoshenko | paper Euler | our FEM | our Timoshenko (Δ) | our Euler (Δ) | our Timoshenko, Cowper's k (Δ from the paper's FEM) |"
    );
    let _ = writeln!(r, "|---|---|---|---|---|---|---|---|---|");
    for e in table {
        let d = |model: usize| (e.ours[model] / e.ours[0] - 1.0) * 100.0;
        let _ = writeln!(
            r,
            "| {} | {} | {} | {} | {} | {:.2} | {:.2} ({:+.3} %) | {:.2} ({:+.2} %) | {:.2} ({:+.2} %) |",
            e.beam,
            e.mode,
            e.paper[0],
            e.paper[1],
            e.paper[2],
            e.ours[0],
            e.ours[1],
            d(1),
            e.ours[2],
            d(2),
            e.cowper_hz,
            (e.cowper_hz / e.paper[0] - 1.0) * 100.0
        );
    }

    let _ = writeln!(r, "\n## The paper's load by every model\n");
    let _ = writeln!(r, "10 kg at 100 m/s, the muzzle at exit.\n");
    let _ = writeln!(r, "| model | y_I (µm) | y_g (µm) | λ_I (%) |");
    let _ = writeln!(r, "|---|---|---|---|");
    for (name, a, b, l) in models {
        let _ = writeln!(r, "| {name} | {:.4} | {:.4} | {l:.3} |", a * 1e6, b * 1e6);
    }

    let _ = writeln!(r, "\n## Figures\n");
    for s in studies {
        let Some(result) = results.get(s.name) else {
            continue;
        };
        let _ = writeln!(
            r,
            "### {} ({}; {} points, `{}/sweep.csv`)\n",
            s.title,
            s.figures,
            result.points.len(),
            s.name
        );
        for f in figures.get(s.name).into_iter().flatten() {
            let _ = writeln!(r, "![{f}]({}/{f})\n", s.name);
        }
    }
    let _ = writeln!(
        r,
        "## Again, or differently\n\n`stepbeam paper --output DIR [--modes N]` writes all of \
         this. Each study is one `stepbeam sweep`, for instance \
         `stepbeam sweep --vary speed=100:750:10 --vary mass=10,20,50,100` (Fig. 14); any \
         parameter can be varied, on any scenario."
    );
    r
}
