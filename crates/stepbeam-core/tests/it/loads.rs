//! Loads beyond the paper's point mass at constant acceleration: a travel
//! curve from a table, trains of followers, a sprung mass. Each against an
//! independent reference: the constant-acceleration motion the table was
//! sampled from, linearity and time invariance (superposition), the
//! moving-mass and moving-force limits of the oscillator, and the finite
//! elements.

use std::io::Write;
use std::sync::Arc;

use stepbeam_core::analysis::BeamModel;
use stepbeam_core::dynamics::{
    Follower, Kinematics, LoadComparison, LoadModel, MovingLoad, Suspension, TransitResult,
    TransitSettings, TravelCurve, simulate,
};
use stepbeam_core::fem::FemBeam;
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Beam, BeamTheory};
use stepbeam_core::scenario::{Draft, read_travel};

use crate::support::assert_relative;

fn paper_modes(count: usize) -> ModeSet {
    ModeSet::compute(&Beam::paper_table1(), BeamTheory::Timoshenko, count).expect("modes")
}

/// s = a t²/2 sampled at `rows` times up to past the muzzle (4 m).
fn sampled_acceleration(a: f64, rows: usize) -> TravelCurve {
    let end = (2.0 * 4.2 / a).sqrt();
    let table: Vec<(f64, f64)> = (0..=rows)
        .map(|k| {
            let t = end * k as f64 / rows as f64;
            (t, 0.5 * a * t * t)
        })
        .collect();
    TravelCurve::new(&table).expect("increasing")
}

fn accelerating(a: f64) -> MovingLoad {
    let mut load = MovingLoad::paper();
    load.motion.speed_m_per_s = 0.0;
    load.motion.acceleration_m_per_s2 = a;
    load
}

fn on_table(load: &MovingLoad, curve: TravelCurve) -> MovingLoad {
    let mut with = load.clone();
    with.motion.travel = Some(Arc::new(curve));
    with
}

/// The check: a travel table sampled from constant acceleration
/// (from rest: PCHIP's end slope is not exactly 0, its interior slopes are
/// within O(h²)) reproduces `acceleration` to 0.2 % at the muzzle, for both
/// load models; the exit time to 10⁻⁶ (the table's root by Brent).
#[test]
fn a_travel_table_reproduces_constant_acceleration() {
    let modes = paper_modes(8);
    let settings = TransitSettings::default();
    let reference = accelerating(20_000.0);
    let table = on_table(&reference, sampled_acceleration(20_000.0, 200));
    for model in [LoadModel::Inertial, LoadModel::GravityOnly] {
        let exact = simulate(&modes, &reference.with_model(model), &settings).unwrap();
        let tabled = simulate(&modes, &table.with_model(model), &settings).unwrap();
        let (e, t) = (exact.exit(), tabled.exit());
        assert_relative("exit time", t.time_s, e.time_s, 1e-6);
        assert_relative(
            "exit speed",
            t.load_speed_m_per_s,
            e.load_speed_m_per_s,
            2e-3,
        );
        assert_relative(
            &format!("{} exit deflection", model.name()),
            t.deflection_m,
            e.deflection_m,
            2e-3,
        );
        assert_relative("exit slope", t.slope_rad, e.slope_rad, 2e-3);
    }
    // And the finite elements on the same table (1 %): gravity-only and
    // inertial on the centreline, both converged (60 modes, 20 elements a
    // segment; 48 and 10) at a Δt that resolves the transit (it leaves at
    // 400 m/s), as the point mass's own check.
    let settings = TransitSettings {
        time_step_s: 2e-5,
        ..settings
    };
    let all = paper_modes(60);
    for (model, modes, per_segment) in [
        (LoadModel::GravityOnly, 60, 20),
        (LoadModel::Inertial, 48, 10),
    ] {
        let fem = BeamModel::Elements(
            FemBeam::new(&Beam::paper_table1(), BeamTheory::Timoshenko, per_segment).unwrap(),
        );
        let modal = BeamModel::Modes(all.truncated(modes));
        let load = MovingLoad {
            kinematics: stepbeam_core::dynamics::Kinematics::Centreline,
            ..table.with_model(model)
        };
        let (m, f) = (
            modal.transit(&load, &settings).unwrap().exit(),
            fem.transit(&load, &settings).unwrap().exit(),
        );
        assert_relative(
            &format!("table, {}: modes against elements", model.name()),
            m.deflection_m,
            f.deflection_m,
            1e-2,
        );
    }
}

/// A file of the table reads back to the same curve; a row that steps
/// back is named by its line in the file, and so is a missing column.
#[test]
fn a_travel_file_reads_and_names_its_bad_rows() {
    let folder = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let path = folder.path().join(name);
        std::fs::File::create(&path)
            .unwrap()
            .write_all(text.as_bytes())
            .unwrap();
        path
    };
    let good = write(
        "good.csv",
        "# from a ballistics code\ntime_s,pressure_pa,position_m\n0,1e8,0\n0.001,2e8,0.5\n0.002,1e8,2\n0.004,5e7,5\n",
    );
    let curve = read_travel(&good).unwrap();
    assert_eq!(
        curve.rows().collect::<Vec<_>>(),
        vec![(0.0, 0.0), (0.001, 0.5), (0.002, 2.0), (0.004, 5.0)]
    );
    let back = write("back.csv", "time_s,position_m\n0,0\n0.001,0.5\n0.002,0.4\n");
    let message = read_travel(&back).unwrap_err();
    assert!(
        message.contains("line 4") && message.contains("must increase"),
        "{message}"
    );
    let missing = write("missing.csv", "t,x\n0,0\n1,1\n");
    let message = read_travel(&missing).unwrap_err();
    assert!(message.contains("no column \"time_s\""), "{message}");

    // In a scenario: relative to its folder, and refused beside a speed.
    let paper = Draft::preset("paper").unwrap().scenario.to_toml().unwrap();
    let (head, rest) = paper.split_once("[load]").unwrap();
    let solver = &rest[rest.find("[solver]").unwrap()..];
    let scenario = |load: &str| {
        let path = write("s.toml", &format!("{head}{load}\n{solver}"));
        Draft::from_file(&path).and_then(Draft::validate)
    };
    let ok = scenario("[load]\nmass = 10.0\ntravel = \"good.csv\"\n").unwrap();
    let travel = ok.load.motion.travel.as_ref().unwrap();
    assert_eq!(travel.end_m(), 5.0);
    let both = scenario("[load]\nmass = 10.0\nspeed = 3.0\ntravel = \"good.csv\"\n")
        .unwrap_err()
        .to_string();
    assert!(
        both.contains("load.speed") && both.contains("travel"),
        "{both}"
    );
    let short = write("short.csv", "time_s,position_m\n0,0\n0.01,3.9\n");
    let short = scenario(&format!(
        "[load]\nmass = 10.0\ntravel = \"{}\"\n",
        short.display()
    ))
    .unwrap_err()
    .to_string();
    assert!(short.contains("short of x = 4 m"), "{short}");
    // The digest counts the rows, not the folder the table lies in.
    let copy = folder.path().join("copy");
    std::fs::create_dir(&copy).unwrap();
    std::fs::copy(&good, copy.join("good.csv")).unwrap();
    let mut moved = ok.clone();
    let mut curve = read_travel(&copy.join("good.csv")).unwrap();
    curve.source = Some(copy.join("good.csv"));
    moved.load.motion.travel = Some(Arc::new(curve));
    assert_ne!(moved, ok);
    assert_eq!(moved.digest_sha256(), ok.digest_sha256());
}

fn with_followers(load: &MovingLoad, followers: &[(f64, f64)]) -> MovingLoad {
    let mut train = load.clone();
    train.followers = followers
        .iter()
        .map(|&(offset_m, mass_kg)| Follower { offset_m, mass_kg })
        .collect();
    train
}

/// The check: a follower at offset 0 with the lead's mass is the
/// lead's force twice — the gravity-only history equals that of twice the
/// mass, to rounding (10⁻¹²), through every step and crossing.
#[test]
fn a_follower_at_offset_zero_doubles_a_gravity_only_load() {
    let modes = paper_modes(8);
    let settings = TransitSettings::default();
    let single = MovingLoad::paper().with_model(LoadModel::GravityOnly);
    let mut doubled = single.clone();
    doubled.mass_kg *= 2.0;
    let pair = with_followers(&single, &[(0.0, single.mass_kg)]);
    let (a, b) = (
        simulate(&modes, &doubled, &settings).unwrap(),
        simulate(&modes, &pair, &settings).unwrap(),
    );
    assert_eq!(a.times_s, b.times_s);
    let scale = a.displacements.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (x, y) in a.displacements.iter().zip(&b.displacements) {
        assert!((x - y).abs() <= 1e-12 * scale, "{x} vs {y}");
    }
    assert_relative("exit", b.exit().deflection_m, a.exit().deflection_m, 1e-12);
}

/// The modal coordinate history of a run, at the grid's times.
fn history(result: &TransitResult) -> Vec<(f64, Vec<f64>)> {
    (0..result.times_s.len())
        .map(|k| (result.times_s[k], result.coordinates(k).to_vec()))
        .collect()
}

/// The check: the gravity-only train on the bridge preset is the
/// sum of its axles' single runs, each shifted by its offset's time — the
/// beam is linear and time-invariant, the time grid the same. To 10⁻⁹ of
/// the largest coordinate, at every step of the train's transit.
#[test]
fn a_trains_gravity_only_response_is_the_sum_of_shifted_single_runs() {
    let scenario = Draft::preset("axle-train").unwrap().validate().unwrap();
    let modes = ModeSet::compute(
        &scenario.beam,
        BeamTheory::Timoshenko,
        scenario.solver.mode_count,
    )
    .unwrap();
    let mut train = scenario.load.with_model(LoadModel::GravityOnly);
    // 50 m/s, near the preset's resonance: the axles' offsets are then
    // whole numbers of steps apart, so that every shifted run lies on the
    // train's own time grid.
    train.motion.speed_m_per_s = 50.0;
    let speed = train.motion.speed_m_per_s;
    let settings = TransitSettings {
        time_step_s: 1e-3,
        free_vibration_s: 0.0,
        ..scenario.solver.transit
    };
    let whole = simulate(&modes, &train, &settings).unwrap();
    let end = *whole.times_s.last().unwrap();
    let mut sum: Vec<Vec<f64>> = vec![vec![0.0; modes.len()]; whole.times_s.len()];
    for (offset, mass) in train.bearing_masses() {
        let mut alone = train.clone();
        alone.followers.clear();
        alone.mass_kg = mass;
        let single = TransitSettings {
            // Long enough for the shifted run to cover the train's transit.
            free_vibration_s: end - 20.0 / speed,
            ..settings
        };
        let run = simulate(&modes, &alone, &single).unwrap();
        let shift = offset / speed;
        for (k, &t) in whole.times_s.iter().enumerate() {
            if t + 1e-9 < shift {
                continue;
            }
            let q = run.coordinates_at_time(t - shift);
            for (s, qi) in sum[k].iter_mut().zip(q) {
                *s += qi;
            }
        }
    }
    let scale = whole
        .displacements
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut worst = 0.0_f64;
    for (k, (t, q)) in history(&whole).into_iter().enumerate() {
        for (a, b) in q.iter().zip(&sum[k]) {
            worst = worst.max((a - b).abs() / scale);
            assert!(
                (a - b).abs() <= 1e-9 * scale,
                "t = {t}: {a} vs the superposition's {b}"
            );
        }
    }
    assert!(worst.is_finite());
    // The transit runs until the last axle leaves; the exit is the lead's.
    assert_relative("end", end, (20.0 + 50.0) / speed, 1e-9);
    assert_relative("exit", whole.exit_time_s, 20.0 / speed, 1e-9);
}

/// The unsprung mass, its sprung mass and suspension.
fn sprung(unsprung_kg: f64, sprung_kg: f64, stiffness: f64, damping: f64) -> MovingLoad {
    let mut load = MovingLoad::paper();
    load.mass_kg = unsprung_kg;
    load.motion.speed_m_per_s = 150.0;
    load.kinematics = Kinematics::Centreline;
    load.suspension = Suspension {
        sprung_mass_kg: sprung_kg,
        stiffness_n_per_m: stiffness,
        damping_n_s_per_m: damping,
    };
    load
}

/// The checks of the oscillator's two limits. A suspension far
/// stiffer than the beam under the load (10¹⁰ N/m, where the muzzle's is
/// about 10⁶) makes the sprung mass ride with the lead: the moving mass of
/// both together, to 0.5 %. A very soft one (10 N/m, 0.05 Hz) leaves the
/// sprung mass at rest on its spring: the moving mass of the unsprung part
/// carrying the sprung weight as a constant force, to 10⁻⁴. Centreline
/// kinematics, where the path's slope is the centreline's own, so that the
/// spring follows exactly the motion the moving mass has.
#[test]
fn a_sprung_mass_has_the_moving_mass_and_moving_force_limits() {
    let modes = paper_modes(16);
    let settings = TransitSettings {
        time_step_s: 2e-5,
        ..TransitSettings::default()
    };
    let exit = |load: &MovingLoad| simulate(&modes, load, &settings).unwrap().exit();
    let stiff = exit(&sprung(10.0, 90.0, 1e10, 0.0));
    let mut together = sprung(100.0, 0.0, 0.0, 0.0);
    together.suspension = Suspension::default();
    let rigid = exit(&together);
    assert_relative(
        "stiff suspension: the moving mass",
        stiff.deflection_m,
        rigid.deflection_m,
        5e-3,
    );
    assert_relative(
        "stiff suspension: slope",
        stiff.slope_rad,
        rigid.slope_rad,
        5e-3,
    );

    let soft = exit(&sprung(10.0, 90.0, 10.0, 0.0));
    let mut carried = sprung(10.0, 0.0, 0.0, 0.0);
    carried.suspension = Suspension::default();
    carried.gravity_m_per_s2 *= 100.0 / 10.0; // (m_u + m_s) g on the inertia of m_u
    let force = exit(&carried);
    assert_relative(
        "soft suspension: the moving force",
        soft.deflection_m,
        force.deflection_m,
        1e-4,
    );
    // In between, the sprung mass matters: neither limit.
    let middle = exit(&sprung(10.0, 90.0, 1e6, 2e3));
    assert!(
        (middle.deflection_m / rigid.deflection_m - 1.0).abs() > 1e-3
            && (middle.deflection_m / force.deflection_m - 1.0).abs() > 1e-3,
        "{} against {} and {}",
        middle.deflection_m,
        rigid.deflection_m,
        force.deflection_m
    );
}

/// The check of modal against finite elements for the train and
/// the sprung mass: within 1 %, gravity-only with both converged (60 modes,
/// 20 elements a segment), inertial at matched resolution (48 modes, 10
/// elements) as the point mass's own comparison does.
#[test]
fn trains_and_sprung_masses_agree_between_modes_and_elements() {
    let beam = Beam::paper_table1();
    let settings = TransitSettings {
        time_step_s: 2e-5,
        ..TransitSettings::default()
    };
    let modes = paper_modes(60);
    let pair = |load: &MovingLoad, count: usize, per_segment: usize| {
        let mesh = FemBeam::new(&beam, BeamTheory::Timoshenko, per_segment).unwrap();
        (
            LoadComparison::run(&modes.truncated(count), load, &settings).unwrap(),
            BeamModel::Elements(mesh).transits(load, &settings).unwrap(),
        )
    };
    let mut train = with_followers(&MovingLoad::paper(), &[(0.7, 20.0), (1.9, 5.0)]);
    train.mass_kg = 50.0;
    let mut body = sprung(20.0, 80.0, 2e6, 1e3);
    body.kinematics = Kinematics::Paper;
    for (what, load) in [("train", train), ("sprung mass", body)] {
        let (modal, fem) = pair(&load, 60, 20);
        assert_relative(
            &format!("{what}, gravity-only"),
            modal.gravity_only.exit().deflection_m,
            fem.gravity_only.exit().deflection_m,
            1e-2,
        );
        let (modal, fem) = pair(&load, 48, 10);
        assert_relative(
            &format!("{what}, inertial"),
            modal.inertial.exit().deflection_m,
            fem.inertial.exit().deflection_m,
            1e-2,
        );
    }
}

/// A suspension the time step cannot follow is refused, saying the step
/// that would.
#[test]
fn an_unresolved_suspension_is_refused() {
    let modes = paper_modes(8);
    let error = simulate(
        &modes,
        &sprung(10.0, 90.0, 1e10, 0.0),
        &TransitSettings::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(error.contains("needs Δt ≤ 4.743"), "{error}");
}
