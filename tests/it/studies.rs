//! Parameter studies: the grid a sweep computes, its points against single
//! runs, the paper's claims that hold, Frýba's curve, bad specifications,
//! Ctrl-C, and `stepbeam paper`.

use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use stepbeam::analysis::Method;
use stepbeam::model::BeamTheory;
use stepbeam::scenario::{Draft, Scenario};
use stepbeam::scenario::{LoadKey, MaterialKey, SegmentKey, SolverKey};
use stepbeam::studies::paper::{self, Verdict};
use stepbeam::studies::{Axis, Parameter, Sweep, SweepResult};

use crate::support::{json, stderr, stdout, stepbeam, temp_path};

const TIMOSHENKO: Method = Method::TransferMatrix(BeamTheory::Timoshenko);

fn run(sweep: &Sweep) -> SweepResult {
    sweep
        .run(&|_| {}, &AtomicBool::new(false))
        .expect("the sweep runs")
}

fn column(result: &SweepResult, name: &str) -> Vec<f64> {
    let k = result.column(name).expect("a column");
    result.points.iter().map(|p| p.outputs[k]).collect()
}

fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = crate::support::csv_file(path);
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn axes_parse_ranges_lists_and_names() {
    let a = Axis::parse("mass=5:500:5").unwrap();
    assert_eq!(a.parameter, Parameter::Load(LoadKey::Mass));
    assert_eq!(a.values.len(), 100);
    assert_eq!((a.values[0], a.values[99]), (5.0, 500.0));
    // No drift: each value is FROM + k·STEP.
    assert_eq!(a.values[37], 5.0 + 37.0 * 5.0);
    let b = Axis::parse("segment.3.outer_diameter=0.2:0.4:0.01").unwrap();
    assert_eq!(
        b.parameter,
        Parameter::Segment(2, SegmentKey::OuterDiameter)
    );
    assert_eq!(b.values.len(), 21, "TO is included when the steps reach it");
    assert!((b.values[20] - 0.4).abs() < 1e-12);
    // Each value the decimal it stands for: 0.3, not 0.1 + 2 × 0.1.
    let d = Axis::parse("k=0.1:0.5:0.1").unwrap();
    assert_eq!(d.values, vec![0.1, 0.2, 0.3, 0.4, 0.5]);
    let c = Axis::parse("dt=4e-4,2e-4,1e-4").unwrap();
    assert_eq!(c.parameter, Parameter::Solver(SolverKey::TimeStep));
    assert_eq!(c.values, vec![4e-4, 2e-4, 1e-4]);
    assert_eq!(
        Axis::parse("k=0.5:0.9:0.4").unwrap().parameter,
        Parameter::Material(MaterialKey::ShearCoefficient)
    );
    assert_eq!(
        Axis::parse("solver.modes=1:4:1").unwrap().values,
        vec![1.0, 2.0, 3.0, 4.0]
    );
    assert_eq!(
        Axis::parse("load.speed=100:150:20").unwrap().values,
        vec![100.0, 120.0, 140.0]
    );
}

/// A two-parameter sweep holds exactly the grid asked for, first parameter
/// outer, and each point is what a single `stepbeam run` gives (the same
/// computation: equal to rounding, 1e-12).
#[test]
fn a_sweep_is_its_grid_of_single_runs() {
    let dir = temp_path("sweep-grid");
    let o = stepbeam(&[
        "sweep",
        "--vary",
        "mass=10:30:10",
        "--vary",
        "speed=100,150",
        "--output",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&dir.join("sweep.csv"));
    assert_eq!(
        &header[..4],
        [
            "mass_kg",
            "speed_m_per_s",
            "exit_time_s",
            "inertial_exit_deflection_m"
        ]
    );
    let grid: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r[0].parse().unwrap(), r[1].parse().unwrap()))
        .collect();
    assert_eq!(
        grid,
        vec![
            (10.0, 100.0),
            (10.0, 150.0),
            (20.0, 100.0),
            (20.0, 150.0),
            (30.0, 100.0),
            (30.0, 150.0)
        ]
    );
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    for row in [&rows[1], &rows[4]] {
        let v = json(&stepbeam(&[
            "run", "--mass", &row[0], "--speed", &row[1], "--format", "json",
        ]));
        let same = |csv_column: &str, value: &serde_json::Value| {
            let a: f64 = row[col(csv_column)].parse().unwrap();
            let b = value.as_f64().unwrap();
            assert!((a - b).abs() <= 1e-12 * b.abs(), "{csv_column}: {a} vs {b}");
        };
        same(
            "inertial_exit_deflection_m",
            &v["inertial_exit_deflection_m"],
        );
        same(
            "gravity_only_exit_deflection_m",
            &v["gravity_only_exit_deflection_m"],
        );
        same(
            "inertia_coefficient_percent",
            &v["inertia_coefficient_percent"],
        );
        same(
            "inertial_launch_angle_disturbance_mrad",
            &v["launch_angle_disturbance_mrad"],
        );
        same("inertial_exit_slope_rad", &v["inertial"]["slope_rad"]);
    }
    // A family of curves and a heat map per figure.
    for name in [
        "inertia-coefficient-curves.png",
        "inertia-coefficient-map.png",
        "exit-deflection-map.png",
    ] {
        let bytes = std::fs::read(dir.join(name)).expect("a plot");
        assert_eq!(&bytes[1..4], b"PNG", "{name}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The paper's single-parameter claims that hold (docs/theory.md §3), on its own
/// grids: λ_I grows with the mass, the speed and the acceleration; the
/// inertial response stays below the gravity-only one across the mass
/// sweep; λ_I is above 5 % at 50 kg and 120 m/s. And the one that does not:
/// the exit response does not grow with the acceleration (+0.8 % at
/// 500 m/s², −5.7 % at 2000 m/s², to 0.1 points).
#[test]
fn the_papers_claims_that_hold_hold() {
    let base = paper::paper_scenario(8);
    let sweep = |spec: &str| {
        run(&Sweep::new(base.clone(), TIMOSHENKO, vec![Axis::parse(spec).unwrap()]).unwrap())
    };
    let rising = |v: &[f64]| v.windows(2).all(|w| w[1] > w[0]);
    let mass = sweep("mass=5:500:5");
    assert!(
        rising(&column(&mass, "inertia_coefficient_percent")),
        "λ_I grows with the mass"
    );
    let (yi, yg) = (
        column(&mass, "inertial_exit_deflection_m"),
        column(&mass, "gravity_only_exit_deflection_m"),
    );
    assert!(
        yi.iter().zip(&yg).all(|(i, g)| i < g),
        "y_I < y_g across the mass sweep"
    );
    assert!(
        rising(&yi) && rising(&yg),
        "the exit response grows with the mass"
    );
    let speed = sweep("speed=150:750:5");
    assert!(
        rising(&column(&speed, "inertia_coefficient_percent")),
        "λ_I grows with the speed"
    );
    let acceleration = sweep("acceleration=0:2000:10");
    let l = column(&acceleration, "inertia_coefficient_percent");
    assert!(rising(&l), "λ_I grows with the acceleration");
    assert!(
        (l[0] - 0.70).abs() < 0.01 && (l[200] - 1.63).abs() < 0.01,
        "{} {}",
        l[0],
        l[200]
    );
    let g = column(&acceleration, "gravity_only_exit_deflection_m");
    let change = |k: usize| (g[k] / g[0] - 1.0) * 100.0;
    assert!(
        (change(50) - 0.8).abs() < 0.1 && (change(200) + 5.7).abs() < 0.1,
        "{} {}",
        change(50),
        change(200)
    );

    let point = Sweep::new(
        base,
        TIMOSHENKO,
        vec![
            Axis::parse("mass=50").unwrap(),
            Axis::parse("speed=120").unwrap(),
        ],
    )
    .unwrap();
    let lambda = column(&run(&point), "inertia_coefficient_percent")[0];
    assert!(
        lambda > 5.0 && lambda < 5.1,
        "λ_I = {lambda} % at 50 kg, 120 m/s"
    );
}

/// Frýba's curve from a sweep: the midspan amplification against the speed
/// parameter α, at α = 0.5 and 0.6 his printed 1.705 and 1.731 (1e-3), and
/// the peak of the curve between them and α = 0.8.
#[test]
fn frybas_curve_comes_out_of_a_sweep() {
    let base = Draft::preset("fryba").and_then(Draft::validate).unwrap();
    // v_cr = ω₁L/π of the preset's beam.
    let modes = stepbeam::modal::ModeSet::compute(&base.beam, BeamTheory::Euler, 1).unwrap();
    let critical = modes.omegas_rad_s()[0] * base.beam.length_m() / PI;
    let alphas = [0.3, 0.5, 0.6, 0.7, 0.8, 1.0];
    let speeds: Vec<String> = alphas.iter().map(|a| (a * critical).to_string()).collect();
    let sweep = Sweep::new(
        base,
        Method::TransferMatrix(BeamTheory::Euler),
        vec![Axis::parse(&format!("speed={}", speeds.join(","))).unwrap()],
    )
    .unwrap();
    assert_eq!(sweep.probes_m(), [5.0], "midspan, the right end being held");
    let result = run(&sweep);
    assert!(!result.muzzle_moves);
    let daf = column(&result, "probe1_dynamic_amplification");
    assert!((daf[1] - 1.705).abs() < 1e-3, "α = 0.5: {}", daf[1]);
    assert!((daf[2] - 1.731).abs() < 1e-3, "α = 0.6: {}", daf[2]);
    let peak = daf.iter().cloned().fold(0.0, f64::max);
    assert!(
        peak == daf[2] || peak == daf[3],
        "the peak near α = 0.6–0.7: {daf:?}"
    );
    assert!(
        daf[0] < daf[1] && daf[5] < daf[4],
        "rising to the peak, falling after: {daf:?}"
    );
    // λ_I at a held end is undefined, not a ratio of rounding errors.
    assert!(
        column(&result, "inertia_coefficient_percent")
            .iter()
            .all(|v| v.is_nan())
    );
}

/// A beam parameter recomputes the modes per value; the result is the same
/// as a sweep computing every point on its own (the cache keyed right).
#[test]
fn a_beam_sweep_recomputes_the_modes_per_value() {
    let base = Scenario::default();
    let grid = Sweep::new(
        base.clone(),
        TIMOSHENKO,
        vec![
            Axis::parse("segment.5.outer_diameter=0.2,0.25").unwrap(),
            Axis::parse("mass=10,40").unwrap(),
        ],
    )
    .unwrap();
    let result = run(&grid);
    for p in &result.points {
        let single = Sweep::new(
            grid.scenario(p.index),
            TIMOSHENKO,
            vec![Axis::parse(&format!("mass={}", p.values[1])).unwrap()],
        )
        .unwrap();
        assert_eq!(
            run(&single).points[0].outputs,
            p.outputs,
            "point {}",
            grid.describe(p.index)
        );
    }
    // A heavier muzzle segment changes the answer (the modes were redone).
    let y = column(&result, "inertial_exit_deflection_m");
    assert!((y[0] / y[2] - 1.0).abs() > 1e-3, "{y:?}");
}

/// A sweep without probes keeps no history of its transits, only their
/// exits; with probes it keeps them whole. The exit columns are the same to
/// the bit either way (loads of every kind, on the modes and on elements).
#[test]
fn the_exit_columns_do_not_depend_on_keeping_the_histories() {
    for method in [
        TIMOSHENKO,
        Method::FiniteElements {
            elements_per_segment: 3,
        },
    ] {
        let axes = || {
            vec![
                Axis::parse("mass=5,40").unwrap(),
                Axis::parse("speed=150,600").unwrap(),
            ]
        };
        let exits_only = Sweep::new(Scenario::default(), method, axes()).unwrap();
        assert!(exits_only.probes_m().is_empty(), "a cantilever has none");
        let probed = Scenario {
            probes_m: vec![2.0],
            ..Scenario::default()
        };
        let with_probes = Sweep::new(probed, method, axes()).unwrap();
        let (a, b) = (run(&exits_only), run(&with_probes));
        // The exit columns: all of the first sweep's, its Δt check (the
        // last, which the probed sweep makes on the same exits) included.
        let names: Vec<&str> = a.columns.iter().map(|c| c.name.as_str()).collect();
        assert!(names.len() >= 11 && b.columns.len() > names.len());
        assert!(a.points.len() == 4 && b.points.len() == 4);
        for (p, q) in a.points.iter().zip(&b.points) {
            assert!(p.failure.is_none(), "{:?}", p.failure);
            let of_b: Vec<f64> = names
                .iter()
                .map(|n| q.outputs[b.column(n).expect("the same column")])
                .collect();
            assert_eq!(
                format!("{:?}", p.outputs),
                format!("{of_b:?}"),
                "point {}",
                exits_only.describe(p.index)
            );
            assert_eq!(p.unresolved, q.unresolved);
        }
    }
}

/// Cancelling keeps the points done, in grid order, and says so.
#[test]
fn a_cancelled_sweep_keeps_the_points_done() {
    let sweep = Sweep::new(
        Scenario::default(),
        TIMOSHENKO,
        vec![Axis::parse("mass=1:400:1").unwrap()],
    )
    .unwrap();
    let cancel = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    let result = sweep
        .run(
            &|_| {
                if done.fetch_add(1, Ordering::SeqCst) >= 20 {
                    cancel.store(true, Ordering::SeqCst);
                }
            },
            &cancel,
        )
        .unwrap();
    assert!(result.cancelled);
    assert!(
        result.points.len() >= 21 && result.points.len() < 400,
        "{}",
        result.points.len()
    );
    assert!(result.points.windows(2).all(|w| w[0].index < w[1].index));
    for p in &result.points {
        assert_eq!(p.values[0], 1.0 + p.index as f64);
    }
}

/// Ctrl-C on the command line: the points done are written, exit status
/// 130. The interrupt is sent once the study has written rows (its CSV,
/// streamed into the folder it stages beside the target, has grown past
/// its first buffer), not after a guess at the time that takes.
#[test]
fn ctrl_c_writes_the_points_done() {
    let dir = temp_path("sweep-interrupted");
    let _ = std::fs::remove_dir_all(&dir);
    let parent = dir.parent().expect("a parent").to_path_buf();
    let staged_prefix = format!(".{}.", dir.file_name().expect("a name").to_string_lossy());
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_stepbeam"))
        .args([
            "sweep",
            "--vary",
            "mass=1:1000:1",
            "--vary",
            "speed=100:1099:1",
            "--modes",
            "12",
            "--no-plots",
            "--output",
        ])
        .arg(&dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the binary starts");
    // The bytes written so far into the staged folder's files.
    let written = || -> u64 {
        let Ok(entries) = std::fs::read_dir(&parent) else {
            return 0;
        };
        entries
            .flatten()
            .filter(|e| e.file_name().to_string_lossy().starts_with(&staged_prefix))
            .filter_map(|e| std::fs::read_dir(e.path()).ok())
            .flatten()
            .flatten()
            .filter_map(|f| f.metadata().ok())
            .map(|m| m.len())
            .sum()
    };
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    while written() < 64 * 1024 {
        assert!(
            std::time::Instant::now() < deadline,
            "no rows written in 120 s"
        );
        std::thread::yield_now();
    }
    // The shell's own kill: no procps needed on a bare machine.
    let status = std::process::Command::new("sh")
        .args(["-c", &format!("kill -INT {}", child.id())])
        .status()
        .expect("sh");
    assert!(status.success());
    let output = child.wait_with_output().expect("it ends");
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{err}");
    assert!(
        err.contains("interrupted:") && err.contains("of 1000000 points done"),
        "{err}"
    );
    let (_, rows) = read_csv(&dir.join("sweep.csv"));
    assert!(
        !rows.is_empty() && rows.len() < 1_000_000,
        "{} rows",
        rows.len()
    );
    // The points done, in grid order (the first parameter outer): rayon
    // hands out the grid in blocks, so not only a prefix is done.
    let place = |r: &Vec<String>| {
        let (m, v): (f64, f64) = (r[0].parse().unwrap(), r[1].parse().unwrap());
        (m - 1.0) * 1000.0 + (v - 100.0)
    };
    assert!(rows.windows(2).all(|w| place(&w[0]) < place(&w[1])));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A sweep streamed to its CSV (no plots) writes the rows the kept one
/// does, in grid order across the blocks it is computed in; one too large
/// to keep is refused unless it is streamed.
#[test]
fn a_streamed_sweep_writes_what_the_kept_one_does() {
    let grid = [
        "--vary",
        "mass=5:50:5",
        "--vary",
        "speed=100:140:10",
        "--modes",
        "6",
    ];
    let kept_dir = temp_path("sweep-kept");
    let kept_arg = kept_dir.to_str().unwrap();
    let kept = stepbeam(
        &[
            &[
                "sweep",
                "--format",
                "csv",
                "--no-plots",
                "--output",
                kept_arg,
            ][..],
            &grid[..],
        ]
        .concat(),
    );
    assert!(kept.status.success(), "{}", stderr(&kept));
    std::fs::remove_dir_all(&kept_dir).unwrap();
    let dir = temp_path("sweep-streamed");
    let dir_arg = dir.to_str().unwrap();
    let streamed =
        stepbeam(&[&["sweep", "--no-plots", "--output", dir_arg][..], &grid[..]].concat());
    assert!(streamed.status.success(), "{}", stderr(&streamed));
    assert!(
        stdout(&streamed).contains("streamed to the CSV"),
        "{}",
        stdout(&streamed)
    );
    let rows = |text: &str| -> Vec<String> {
        text.lines()
            .filter(|l| !l.starts_with('#'))
            .map(String::from)
            .collect()
    };
    let written = crate::support::csv_file(&dir.join("sweep.csv"));
    assert_eq!(rows(&written), rows(&stdout(&kept)));
    assert_eq!(rows(&written).len(), 1 + 50);
    std::fs::remove_dir_all(&dir).unwrap();

    // Over the blocks of 4096 points the sweep is computed in: the same
    // points, in the same order, as the kept run.
    let base = Scenario::default();
    let sweep = Sweep::new(
        base,
        TIMOSHENKO,
        vec![Axis::parse("mass=1:5000:1").unwrap()],
    )
    .unwrap();
    let kept = run(&sweep);
    // What each point was prepared into, where it was computed, comes
    // with it.
    let mut streamed = Vec::new();
    let prepare = |p: &stepbeam::studies::Point| p.index;
    let summary = sweep.run_in_order(
        &|_| {},
        &AtomicBool::new(false),
        &prepare,
        &mut |p, index| {
            assert_eq!(index, p.index);
            streamed.push(p);
            true
        },
    );
    assert_eq!(summary.done, 5000);
    assert!(!summary.cancelled && summary.failed == 0);
    assert_eq!(streamed, kept.points);

    let too_many = stepbeam(&[
        "sweep",
        "--vary",
        "mass=1:600:1",
        "--vary",
        "speed=100:599:1",
        "--output",
        dir_arg,
    ]);
    assert_eq!(too_many.status.code(), Some(2));
    assert!(
        stderr(&too_many).contains("with no plots (a CSV only) a sweep is streamed"),
        "{}",
        stderr(&too_many)
    );
    assert!(!dir.exists(), "nothing is written for a refused sweep");
}

/// Bad specifications: a message naming what is wrong, exit status 2.
#[test]
fn bad_sweeps_are_refused_with_status_2() {
    let cases: [(&[&str], &str); 10] = [
        (&["--vary", "mass=5:1:1"], "TO (1) is below FROM (5)"),
        (&["--vary", "mass=1:5:0"], "the step must be greater than 0"),
        (
            &["--vary", "mass=1:5"],
            "expected NAME=FROM:TO:STEP or NAME=V1,V2,…",
        ),
        (&["--vary", "weight=1:5:1"], "unknown parameter \"weight\""),
        (&["--vary", "mass=a:5:1"], "\"a\" is not a number"),
        (
            &["--vary", "segment.9.length=1:2:1"],
            "segment 9 does not exist: the beam has 5 segments",
        ),
        (
            &["--vary", "modes=1.5,2"],
            "solver.modes: takes whole numbers, got 1.5",
        ),
        (
            &["--vary", "mass=-5:5:5"],
            "at load.mass = -5: load.mass = -5: must not be negative",
        ),
        (
            &["--vary", "mass=1:2:1", "--vary", "mass=3,4"],
            "load.mass is varied twice",
        ),
        (
            &["--vary", "mass=1", "--vary", "speed=1", "--vary", "start=0"],
            "a sweep varies one or two parameters, got 3",
        ),
    ];
    for (args, expected) in cases {
        let mut all = vec!["sweep", "--no-plots", "--output", "/nonexistent/never"];
        all.extend_from_slice(args);
        let o = stepbeam(&all);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(expected), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
    let o = stepbeam(&[
        "sweep",
        "--vary",
        "mass=1,2",
        "--plot",
        "nonsense",
        "--output",
        "/nonexistent/never",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--plot nonsense: no such result column; the columns are: exit_time_s"),
        "{}",
        stderr(&o)
    );
}

/// `stepbeam paper`: the report with the claims, Table 4, the figures of
/// every study, in one run.
#[test]
fn paper_writes_its_figures_and_report() {
    let dir = temp_path("paper");
    let o = stepbeam(&["paper", "--output", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("DOES NOT HOLD  The exit response grows with the acceleration."),
        "{out}"
    );
    assert!(
        out.contains("holds          λ_I exceeds 5 % for 50 kg at 120 m/s."),
        "{out}"
    );
    let report = std::fs::read_to_string(dir.join("report.md")).expect("the report");
    assert!(report.contains("| The inertial response is below the gravity-only one. |"));
    assert!(report.contains("## Table 4: natural frequencies (Hz)"));
    for figure in [
        "mass/exit-deflection.png",
        "mass/inertia-coefficient.png",
        "speed/exit-deflection.png",
        "acceleration/inertia-coefficient.png",
        "mass-speed/inertia-coefficient-curves.png",
        "mass-acceleration/inertia-coefficient-map.png",
        "convergence-modes/exit-deflection.png",
        "convergence-time-step/exit-deflection.png",
    ] {
        assert!(dir.join(figure).is_file(), "{figure}");
        assert!(
            report.contains(&format!("]({figure})")),
            "{figure} in the report"
        );
    }
    let (header, rows) = read_csv(&dir.join("table4.csv"));
    assert_eq!(header[0], "beam");
    assert_eq!(rows.len(), 24, "six beams, four modes");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The claims' verdicts come from the numbers: on the paper's results the
/// ones docs/theory.md §3 lists as holding hold, and the acceleration one does not.
#[test]
fn the_claims_verdicts_follow_the_numbers() {
    let studies = paper::studies(6).unwrap();
    let mut results = HashMap::new();
    for s in studies
        .iter()
        .filter(|s| ["mass", "speed", "acceleration", "mass-speed"].contains(&s.name))
    {
        results.insert(s.name, run(&s.sweep));
    }
    let claims = paper::claims(&results, &[]);
    let verdict = |start: &str| {
        claims
            .iter()
            .find(|c| c.statement.starts_with(start))
            .unwrap_or_else(|| panic!("a claim {start:?}"))
            .verdict
    };
    assert_eq!(verdict("λ_I grows with the mass"), Verdict::Holds);
    assert_eq!(verdict("λ_I grows with the speed"), Verdict::Holds);
    assert_eq!(verdict("λ_I grows with the acceleration"), Verdict::Holds);
    assert_eq!(verdict("The inertial response is below"), Verdict::Holds);
    assert_eq!(verdict("λ_I exceeds 5 %"), Verdict::Holds);
    assert_eq!(
        verdict("The exit response grows with the acceleration"),
        Verdict::DoesNotHold
    );
    // Take the acceleration sweep's gravity-only deflections and make them
    // rise: the verdict turns.
    let acceleration = results.get_mut("acceleration").unwrap();
    let k = acceleration
        .column("gravity_only_exit_deflection_m")
        .unwrap();
    let ki = acceleration.column("inertial_exit_deflection_m").unwrap();
    for (i, p) in acceleration.points.iter_mut().enumerate() {
        p.outputs[k] = 1e-5 * (1.0 + i as f64);
        p.outputs[ki] = 0.9e-5 * (1.0 + i as f64);
    }
    let claims = paper::claims(&results, &[]);
    let turned = claims
        .iter()
        .find(|c| {
            c.statement
                .starts_with("The exit response grows with the acceleration")
        })
        .unwrap();
    assert_eq!(turned.verdict, Verdict::Holds);
}

/// `--speed-parameter` draws Frýba's curve against α = v/v_cr; it needs
/// the speed as the first parameter, and says so otherwise.
#[test]
fn the_speed_parameter_axis_needs_a_speed_sweep() {
    let dir = temp_path("alpha-axis");
    let _ = std::fs::remove_dir_all(&dir);
    let o = stepbeam(&[
        "sweep",
        "--preset",
        "fryba",
        "--vary",
        "speed=30:90:30",
        "--plot",
        "probe1_dynamic_amplification",
        "--speed-parameter",
        "--output",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("probe1-dynamic-amplification.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
    let o = stepbeam(&[
        "sweep",
        "--vary",
        "mass=1,2",
        "--speed-parameter",
        "--no-plots",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("the first --vary must be the speed"),
        "{}",
        stderr(&o)
    );
}
