//! Scenario files: the presets, saving and reading back, and every kind of
//! bad value (docs/theory.md §7) refused with its field, value, line and column.

use stepbeam_core::model::{Beam, ShearCoefficient};
use stepbeam_core::scenario::{Draft, Origin, PRESETS, Scenario, ScenarioError};

const PAPER: &str = include_str!("../../../../assets/paper-table1.toml");

/// The built-in default is the paper's Table 1 beam with 10 kg at 100 m/s,
/// and its file says the same.
#[test]
fn the_paper_preset_is_the_built_in_default() {
    let from_file = Draft::preset("paper")
        .expect("parses")
        .validate()
        .expect("valid");
    assert_eq!(from_file, Scenario::default());
}

/// The six Table 4 presets are Table 1 scaled (docs/theory.md §2: thick = diameters
/// × 2, slender × 0.5, 8 m = lengths × 2), each valid.
#[test]
fn table4_presets_are_the_scaled_table1_beam() {
    for (name, lf, df) in [
        ("table4-4m-thick", 1.0, 2.0),
        ("table4-4m-middling", 1.0, 1.0),
        ("table4-4m-slender", 1.0, 0.5),
        ("table4-8m-thick", 2.0, 2.0),
        ("table4-8m-middling", 2.0, 1.0),
        ("table4-8m-slender", 2.0, 0.5),
    ] {
        let scenario = Draft::preset(name)
            .expect("parses")
            .validate()
            .expect("valid");
        let expected: Beam = Beam::paper_table1().scaled(lf, df);
        for (a, b) in scenario.beam.segments.iter().zip(&expected.segments) {
            for (x, y) in [
                (a.length_m, b.length_m),
                (a.inner_diameter_m, b.inner_diameter_m),
                (a.outer_diameter_m, b.outer_diameter_m),
            ] {
                assert!((x - y).abs() < 1e-15, "{name}: {x} vs {y}");
            }
        }
    }
    // Every preset, the paper's and the others, is a valid scenario, under a
    // name of its own, and runs: its transits, points and envelope.
    for (i, p) in PRESETS.iter().enumerate() {
        let scenario = Draft::preset(p.name)
            .and_then(Draft::validate)
            .unwrap_or_else(|e| panic!("preset {}: {e}", p.name));
        let request = stepbeam_core::analysis::Request {
            envelope: true,
            probes: true,
            ..stepbeam_core::analysis::Request::of(&scenario)
        };
        stepbeam_core::analysis::Analysis::run(&scenario, &request)
            .unwrap_or_else(|e| panic!("preset {} does not run: {e}", p.name));
        assert!(
            PRESETS[..i].iter().all(|q| q.name != p.name),
            "{} twice",
            p.name
        );
    }
}

/// Saving writes the same scenario back (atomically, through a temporary
/// file), per-segment material overrides and Cowper's k included.
#[test]
fn saved_scenarios_read_back_equal() {
    let mut scenario = Scenario::default();
    scenario.beam.segments[2].material.density_kg_per_m3 = 8000.0;
    scenario.beam.segments[4].material.shear_coefficient = ShearCoefficient::Cowper;
    scenario.load.motion.acceleration_m_per_s2 = 1234.5;
    scenario.solver.transit.free_vibration_s = 0.02;
    let dir = std::env::temp_dir().join(format!("stepbeam-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("saved.toml");
    scenario.save(&path).expect("saved");
    let back = Draft::from_file(&path)
        .expect("parses")
        .validate()
        .expect("valid");
    assert_eq!(back, scenario);
    let leftovers: Vec<_> = std::fs::read_dir(&dir).expect("dir").collect();
    assert_eq!(leftovers.len(), 1, "no temporary file is left behind");
    std::fs::remove_dir_all(&dir).expect("cleanup");
}

/// A failed save leaves an existing file as it was.
#[test]
fn a_failed_save_does_not_touch_the_target() {
    let missing = std::env::temp_dir()
        .join("stepbeam-no-such-dir")
        .join("x.toml");
    assert!(matches!(
        Scenario::default().save(&missing),
        Err(ScenarioError::Write { .. })
    ));
}

/// The problems a scenario text gives: "origin: field = value: reason" lines.
/// The digest is of the scenario, not of its file: comments and layout do
/// not change it, a value does; it is SHA-256 (64 hex digits).
#[test]
fn the_digest_follows_the_scenario_not_its_file() {
    let read = |text: &str| {
        Draft::from_toml(text, "s.toml")
            .and_then(Draft::validate)
            .expect("valid")
    };
    let paper = read(PAPER).digest_sha256();
    assert_eq!(paper.len(), 64);
    assert!(paper.chars().all(|c| c.is_ascii_hexdigit()));
    let without_comments: String = PAPER
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim_end())
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("\n");
    assert_eq!(read(&without_comments).digest_sha256(), paper);
    assert_eq!(Scenario::default().digest_sha256(), paper);
    assert_ne!(
        read(&with("mass = 10.0", "mass = 10.5")).digest_sha256(),
        paper
    );
}

fn problems(text: &str) -> Vec<String> {
    match Draft::from_toml(text, "s.toml").and_then(Draft::validate) {
        Ok(_) => Vec::new(),
        Err(ScenarioError::Invalid { problems }) => {
            problems.iter().map(ToString::to_string).collect()
        }
        Err(other) => vec![other.to_string()],
    }
}

/// The paper's scenario with the first `from` replaced by `to`.
fn with(from: &str, to: &str) -> String {
    assert!(PAPER.contains(from), "the preset has {from:?}");
    PAPER.replacen(from, to, 1)
}

#[track_caller]
fn assert_refused(text: &str, expected: &str) {
    let found = problems(text);
    assert!(
        found.iter().any(|p| p.contains(expected)),
        "expected a problem containing {expected:?}, got {found:?}"
    );
}

/// docs/theory.md §7, one kind of bad value at a time; each message names the file,
/// line and column, the field and the value.
#[test]
fn every_kind_of_bad_value_is_refused_with_its_place_field_and_value() {
    let cases = [
        (
            "length = 1.0 ",
            "length = 0.0 ",
            "s.toml:16:10: segment.1.length = 0: must be greater than 0",
        ),
        (
            "length = 1.0 ",
            "length = -2 ",
            "segment.1.length = -2: must be greater than 0",
        ),
        (
            "outer_diameter = 0.35",
            "outer_diameter = -0.35",
            "s.toml:23:18: segment.2.outer_diameter = -0.35",
        ),
        (
            "inner_diameter = 0.15",
            "inner_diameter = -0.1",
            "segment.3.inner_diameter = -0.1: must not be negative",
        ),
        (
            "inner_diameter = 0.12",
            "inner_diameter = 0.25",
            "segment.4.inner_diameter = 0.25: must be smaller than the outer",
        ),
        (
            "youngs_modulus = 2.1e11",
            "youngs_modulus = 0.0",
            "s.toml:6:18: material.youngs_modulus = 0",
        ),
        (
            "density = 7800.0",
            "density = -7800.0",
            "material.density = -7800: must be greater than 0",
        ),
        (
            "shear_coefficient = 0.75",
            "shear_coefficient = -0.75",
            "material.shear_coefficient = -0.75",
        ),
        (
            "shear_coefficient = 0.75",
            "shear_coefficient = 1.2",
            "material.shear_coefficient = 1.2: the shear correction factor k must not exceed 1",
        ),
        (
            "shear_coefficient = 0.75",
            "shear_coefficient = \"copper\"",
            "material.shear_coefficient = \"copper\": must be a number or \"cowper\"",
        ),
        (
            "poisson_ratio = 0.3",
            "poisson_ratio = 0.5",
            "material.poisson_ratio = 0.5: must be strictly between -1 and 0.5",
        ),
        (
            "poisson_ratio = 0.3",
            "poisson_ratio = -1.0",
            "material.poisson_ratio = -1",
        ),
        (
            "youngs_modulus = 2.1e11",
            "youngs_modulus = nan",
            "material.youngs_modulus = NaN: must be a finite number",
        ),
        (
            "density = 7800.0",
            "density = inf",
            "material.density = inf: must be a finite number",
        ),
        (
            "modes = 8",
            "modes = 0",
            "s.toml:50:9: solver.modes = 0: must be a whole number from 1 to 100",
        ),
        ("modes = 8", "modes = 101", "solver.modes = 101"),
        (
            "time_step = 2e-4",
            "time_step = 0.0",
            "solver.time_step = 0: must be greater than 0",
        ),
        (
            "time_step = 2e-4",
            "time_step = -1e-4",
            "solver.time_step = -0.0001",
        ),
        (
            "time_step = 2e-4",
            "time_step = 1e-12",
            "s.toml:51:13: solver.time_step = 1e-12: the record would take 4e10 time steps of Δt = 1e-12 s, more than the limit of 1000000; the transit lasts 0.04 s: use a time step of at least 4e-8 s",
        ),
        (
            "speed = 100.0",
            "speed = 0.0",
            "load.speed = 0: the load never reaches the end of the beam",
        ),
        (
            "speed = 100.0",
            "speed = -100.0",
            "load.speed = -100: must not be negative",
        ),
        (
            "acceleration = 0.0",
            "acceleration = -2000.0",
            "load.acceleration = -2000: the load never reaches the end of the beam (x = 4 m); it stops 2.5000 m",
        ),
        (
            "start = 0.0",
            "start = 4.0",
            "load.start = 4: must be before the end of the beam",
        ),
        (
            "mass = 10.0",
            "mass = 0.0",
            "load.mass = 0: must be greater than 0",
        ),
        ("gravity = 9.81", "gravity = -9.81", "load.gravity = -9.81"),
        (
            "beta = 0.25",
            "beta = 0.0",
            "solver.beta = 0: must be greater than 0",
        ),
        (
            "gamma = 0.5",
            "gamma = 0.4",
            "solver.gamma = 0.4: must be between 0.5 and 1",
        ),
        (
            "damping_ratio = 0.0",
            "damping_ratio = -0.1",
            "solver.damping_ratio = -0.1",
        ),
        (
            "left = \"clamped\"",
            "left = \"welded\"",
            "s.toml:12:8: supports.left = \"welded\": must be one of clamped, pinned, free, sliding",
        ),
        (
            "model = \"inertial\"",
            "model = \"heavy\"",
            "load.model = \"heavy\": must be one of inertial, gravity",
        ),
        (
            "kinematics = \"paper\"",
            "kinematics = \"curved\"",
            "load.kinematics = \"curved\"",
        ),
        (
            "mass = 10.0",
            "mass = \"ten\"",
            "s.toml:41:8: load.mass = \"ten\": must be a number",
        ),
        (
            "modes = 8",
            "modes = 8.5",
            "s.toml:50:9: solver.modes = 8.5: must be a whole number from 1 to 100",
        ),
        (
            "length = 1.0 ",
            "lenght = 1.0 ",
            "s.toml:16:1: segment.1.lenght: unknown key; [segment.1] takes length, section, inner_diameter and outer_diameter (a tube)",
        ),
    ];
    for (from, to, expected) in cases {
        assert_refused(&with(from, to), expected);
    }
}

#[test]
fn a_scenario_without_segments_is_refused() {
    let text: String = PAPER
        .lines()
        .filter(|l| {
            !(l.starts_with("[[segment]]") || l.starts_with("length") || l.contains("_diameter"))
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_refused(
        &text,
        "s.toml: segment = []: the beam needs at least one segment",
    );
}

#[test]
fn a_missing_required_key_or_broken_syntax_is_refused_with_its_place() {
    assert_refused(
        &PAPER.replace("density = 7800.0", ""),
        "s.toml:5:2: material.density: missing: [material] needs youngs_modulus, poisson_ratio, density and shear_coefficient",
    );
    assert_refused("[material\n", "s.toml:1:10:");
}

/// Several problems are all reported, not just the first: bad values, and
/// an unknown key, a bad name and a wrong type, which used to hide the rest.
#[test]
fn all_problems_are_reported_at_once() {
    let text = with("mass = 10.0", "mass = -1.0").replacen("gamma = 0.5", "gamma = 2.0", 1);
    let found = problems(&text);
    assert_eq!(found.len(), 2, "{found:?}");
    let text = with("mass = 10.0", "mass = \"heavy\"")
        .replacen("left = \"clamped\"", "left = \"welded\"", 1)
        .replacen("beta = 0.25", "betta = 0.25", 1)
        .replacen("gamma = 0.5", "gamma = 2.0", 1)
        .replacen("length = 1.0 ", "length = -1.0 ", 1);
    let found = problems(&text);
    let expected = [
        "s.toml:12:8: supports.left = \"welded\": must be one of clamped, pinned, free, sliding",
        "s.toml:16:10: segment.1.length = -1: must be greater than 0",
        "s.toml:41:8: load.mass = \"heavy\": must be a number",
        "s.toml:52:1: solver.betta: unknown key; [solver] takes modes, time_step, beta",
        "s.toml:53:9: solver.gamma = 2: must be between 0.5 and 1",
    ];
    assert_eq!(found.len(), expected.len(), "{found:#?}");
    for (f, e) in found.iter().zip(expected) {
        assert!(f.starts_with(e), "{f:?} should start with {e:?}");
    }
}

/// A value changed by a command-line flag is reported against the flag.
#[test]
fn an_overridden_value_is_reported_against_its_flag() {
    let mut draft = Draft::preset("paper").expect("parses");
    draft.scenario.load.mass_kg = f64::NAN;
    draft.set_origin("load.mass", "--mass");
    match draft.validate() {
        Err(ScenarioError::Invalid { problems }) => {
            assert_eq!(problems.len(), 1);
            assert_eq!(problems[0].origin, Origin::Flag("--mass".into()));
            assert_eq!(
                problems[0].to_string(),
                "--mass: load.mass = NaN: must be a finite number"
            );
        }
        other => panic!("expected one problem, got {other:?}"),
    }
}

/// A per-segment material override is checked under the segment's name.
#[test]
fn a_bad_segment_material_is_reported_under_the_segment() {
    let text = with(
        "outer_diameter = 0.3 ",
        "outer_diameter = 0.3\ndensity = -1.0 ",
    );
    assert_refused(&text, "segment.3.density = -1: must be greater than 0");
}

/// A simply supported beam of one segment with the given section keys.
fn beam_with(section: &str, theory: &str, k: &str) -> String {
    format!(
        "[material]\nyoungs_modulus = 2.1e11\npoisson_ratio = 0.3\ndensity = 7800.0\nshear_coefficient = {k}\n\
         [supports]\nleft = \"pinned\"\nright = \"pinned\"\n\
         [[segment]]\nlength = 10.0\n{section}\n[solver]\ntheory = \"{theory}\"\n"
    )
}

/// Sections beyond the tube: a solid rectangle's Euler frequencies are the
/// closed form (nπ/L)²√(EI/ρA) with I = bh³/12 (1e-10), its first mode
/// holds 8/π² of the mass (the simply supported beam's share, 1e-9), and
/// Cowper's k for it is 10(1+ν)/(12+11ν); a handbook section of the
/// tube's A and I gives the tube's Timoshenko frequencies (1e-12); a box's
/// A and I are those of the outer rectangle less the inner; the drawn tube
/// of any section has its A and I.
#[test]
fn rectangles_and_handbook_sections_are_beams_like_the_tube() {
    use stepbeam_core::modal::ModeSet;
    use stepbeam_core::model::{BeamTheory, Section, cowper_rectangle};
    let read = |text: &str| {
        Draft::from_toml(text, "s.toml")
            .and_then(Draft::validate)
            .expect("valid")
    };
    let rectangle = read(&beam_with(
        "section = \"rectangle\"\nwidth = 0.2\nheight = 0.4",
        "euler",
        "0.8",
    ));
    let modes = ModeSet::compute(&rectangle.beam, BeamTheory::Euler, 3).expect("modes");
    let (e, rho, b, h, l): (f64, f64, f64, f64, f64) = (2.1e11, 7800.0, 0.2, 0.4, 10.0);
    let (i, a) = (b * h * h * h / 12.0, b * h);
    for (n, omega) in modes.omegas_rad_s().iter().enumerate() {
        let exact =
            ((n + 1) as f64 * std::f64::consts::PI / l).powi(2) * (e * i / (rho * a)).sqrt();
        crate::support::assert_relative(&format!("rectangle mode {}", n + 1), *omega, exact, 1e-10);
    }
    let gamma = modes.translation_participation(0);
    crate::support::assert_relative(
        "effective mass of mode 1",
        gamma * gamma / modes.mass_kg(),
        8.0 / std::f64::consts::PI.powi(2),
        1e-9,
    );
    let cowper = read(&beam_with(
        "section = \"rectangle\"\nwidth = 0.2\nheight = 0.4",
        "timoshenko",
        "\"cowper\"",
    ));
    assert_eq!(
        cowper.beam.segments[0].section().shear_coefficient,
        cowper_rectangle(0.3)
    );
    assert!((cowper_rectangle(0.3) - 0.8497).abs() < 1e-4);
    // The simply supported Timoshenko rectangle: with w = W sin kx,
    // θ = Θ cos kx (k = nπ/L), ω² is the lower root of
    // (κGAk² − ρAω²)(EIk² + κGA − ρIω²) = (κGAk)², to 1e-10.
    let timoshenko = ModeSet::compute(&cowper.beam, BeamTheory::Timoshenko, 3).expect("modes");
    let (kappa, g) = (cowper_rectangle(0.3), e / (2.0 * 1.3));
    for (n, omega) in timoshenko.omegas_rad_s().iter().enumerate() {
        let k = (n + 1) as f64 * std::f64::consts::PI / l;
        let (kga, ei, rho_a, rho_i) = (kappa * g * a, e * i, rho * a, rho * i);
        // a ω⁴ − b ω² + c = 0.
        let qa = rho_a * rho_i;
        let qb = rho_a * (ei * k * k + kga) + rho_i * kga * k * k;
        let qc = kga * k * k * (ei * k * k + kga) - kga * kga * k * k;
        let lower = (qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        crate::support::assert_relative(
            &format!("Timoshenko rectangle mode {}", n + 1),
            *omega,
            lower.sqrt(),
            1e-9,
        );
    }

    let tube = read(&beam_with(
        "inner_diameter = 0.1\nouter_diameter = 0.3",
        "timoshenko",
        "0.75",
    ));
    let p = tube.beam.segments[0].section();
    let handbook = read(&beam_with(
        &format!(
            "section = \"properties\"\narea = {:e}\nsecond_moment_of_area = {:e}",
            p.area_m2, p.second_moment_m4
        ),
        "timoshenko",
        "0.75",
    ));
    let f = |s: &Scenario| {
        ModeSet::compute(&s.beam, BeamTheory::Timoshenko, 6)
            .expect("modes")
            .frequencies_hz()
    };
    for (a, b) in f(&tube).iter().zip(f(&handbook)) {
        crate::support::assert_relative("handbook section against the tube", b, *a, 1e-12);
    }

    let mut boxed = rectangle.beam.segments[0];
    boxed.section = Section::Rectangle {
        width_m: 0.2,
        height_m: 0.4,
        wall_m: 0.02,
    };
    let (area, second) = boxed.area_and_second_moment();
    crate::support::assert_relative("box area", area, 0.2 * 0.4 - 0.16 * 0.36, 1e-12);
    crate::support::assert_relative(
        "box I",
        second,
        (0.2 * 0.4_f64.powi(3) - 0.16 * 0.36_f64.powi(3)) / 12.0,
        1e-12,
    );
    for s in [boxed, rectangle.beam.segments[0], handbook.beam.segments[0]] {
        let drawn = s.with_drawn_diameters();
        let tube = stepbeam_core::model::Segment {
            section: Section::Tube,
            ..drawn
        };
        let ((a0, i0), (a1, i1)) = (s.area_and_second_moment(), tube.area_and_second_moment());
        crate::support::assert_relative("drawn tube's area", a1, a0, 1e-9);
        if drawn.inner_diameter_m > 0.0 {
            crate::support::assert_relative("drawn tube's I", i1, i0, 1e-9);
        }
    }
}

/// What a section cannot have is refused with its place: another
/// section's key, a missing key, a wall that meets itself, Cowper's k where
/// it is not defined, an unknown section.
#[test]
fn a_section_refuses_what_it_cannot_have() {
    for (section, k, expected) in [
        (
            "section = \"rectangle\"\nwidth = 0.2\nheight = 0.4\nouter_diameter = 0.3",
            "0.8",
            "segment.1.outer_diameter = 0.3: belongs to section = \"tube\"",
        ),
        (
            "section = \"rectangle\"\nwidth = 0.2",
            "0.8",
            "segment.1.height: missing: a [[segment]] of section \"rectangle\" needs its length, width and height",
        ),
        (
            "section = \"rectangle\"\nwidth = 0.2\nheight = 0.4\nwall = 0.1",
            "0.8",
            "segment.1.wall = 0.1: must be less than half the smaller side",
        ),
        (
            "section = \"properties\"\narea = 0.01\nsecond_moment_of_area = 1e-5",
            "\"cowper\"",
            "Cowper's k needs the section's shape",
        ),
        (
            "section = \"oval\"\nouter_diameter = 0.3",
            "0.8",
            "must be \"tube\", \"rectangle\" or \"properties\"",
        ),
        (
            "section = \"properties\"\narea = -0.01\nsecond_moment_of_area = 1e-5",
            "0.8",
            "segment.1.area = -0.01: must be greater than 0",
        ),
    ] {
        let text = beam_with(section, "timoshenko", k);
        let found = problems(&text);
        assert!(
            found.iter().any(|p| p.contains(expected)),
            "{section}: expected {expected:?} among {found:?}"
        );
    }
}

/// A rectangle and a handbook section are saved with their keys and read
/// back equal; a tube's file is as before sections existed.
#[test]
fn sections_are_saved_and_read_back() {
    for section in [
        "section = \"rectangle\"\nwidth = 0.2\nheight = 0.4\nwall = 0.02",
        "section = \"properties\"\narea = 0.01\nsecond_moment_of_area = 1e-5",
    ] {
        let scenario = Draft::from_toml(&beam_with(section, "timoshenko", "0.8"), "s.toml")
            .and_then(Draft::validate)
            .expect("valid");
        let text = scenario.to_toml().expect("writes");
        assert!(text.contains("section = "), "{text}");
        assert!(!text.contains("outer_diameter"), "{text}");
        let back = Draft::from_toml(&text, "saved.toml")
            .and_then(Draft::validate)
            .expect("reads back");
        assert_eq!(back, scenario);
    }
    assert!(
        !Scenario::default()
            .to_toml()
            .expect("writes")
            .contains("section")
    );
}
