//! The window's parts: the simulation thread's channel protocol, the panels
//! (driven by egui_kittest, no window), and the real window under Xvfb.

use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use stepbeam::app::panels::{Action, AppState};
use stepbeam::app::simulation::{Command, Comparisons, Event, Simulation};
use stepbeam::scenario::Scenario;

const WAIT: Duration = Duration::from_secs(10);

fn simulation() -> Simulation {
    Simulation::spawn(Scenario::default(), || {}).expect("the thread starts")
}

fn done(sim: &Simulation, kind: &'static str) {
    assert!(
        sim.wait_for_event(WAIT, |e| *e == Event::Done(kind))
            .is_some(),
        "no answer to {kind}"
    );
}

/// Every command gets its answer.
#[test]
fn the_simulation_answers_every_command() {
    let sim = simulation();
    let mut lighter = Scenario::default();
    lighter.load.mass_kg = 5.0;
    let commands = [
        Command::Pause,
        Command::Play,
        Command::Step,
        Command::Reset,
        Command::SetSlowMotion(0.05),
        Command::SetLooping(false),
        Command::ShowMode(Some(1)),
        Command::ShowMode(None),
        Command::SetComparisons(Comparisons {
            other_load_model: true,
            euler: true,
            fem: None,
        }),
        Command::SetScenario(Box::new(lighter)),
    ];
    for command in commands {
        let kind = command.kind();
        sim.send(command);
        done(&sim, kind);
    }
}

/// While playing, frames keep coming, their time moving forward.
#[test]
fn frames_keep_flowing_while_playing() {
    let sim = simulation();
    sim.send(Command::SetSlowMotion(0.05));
    let first = sim
        .wait_for_frame(WAIT, |f| f.time_s > 0.0)
        .expect("a frame");
    let later = sim
        .wait_for_frame(WAIT, |f| f.time_s > first.time_s + 1e-3)
        .expect("frames keep flowing");
    assert!(later.time_s > first.time_s, "time moves on");
    assert!(later.load_position_m().expect("on the beam") > 0.0);
}

/// A new scenario is analysed, its transit restarts at t = 0, and its frames
/// carry it.
#[test]
fn a_new_scenario_restarts_the_transit() {
    let sim = simulation();
    sim.send(Command::SetSlowMotion(0.1));
    sim.wait_for_frame(WAIT, |f| f.time_s > 5e-3)
        .expect("running");
    let mut heavy = Scenario::default();
    heavy.load.mass_kg = 50.0;
    sim.send(Command::SetScenario(Box::new(heavy)));
    let prepared = sim.wait_for_event(WAIT, |e| matches!(e, Event::Prepared { generation: 2, .. }));
    assert!(prepared.is_some(), "the new scenario is analysed");
    let frame = sim
        .wait_for_frame(WAIT, |f| f.generation == 2)
        .expect("a frame of the new scenario");
    assert_eq!(frame.analysis.scenario.load.mass_kg, 50.0);
    assert!(
        frame.time_s < 5e-3,
        "restarted near t = 0: {}",
        frame.time_s
    );
}

/// A fast load at the paper's Δt is analysed, then noted: halving Δt moves
/// its result (as `stepbeam run` notes it). The note comes after the
/// analysis, found off the simulation thread; the paper's own scenario
/// gets none.
#[test]
fn a_time_step_too_long_for_the_load_comes_with_a_note() {
    let sim = simulation();
    let mut fast = Scenario::default();
    fast.load.motion.speed_m_per_s = 750.0;
    sim.send(Command::SetScenario(Box::new(fast)));
    let mut seen = Vec::new();
    let noted = sim.wait_for_event(WAIT, |e| {
        seen.push(e.clone());
        matches!(e, Event::Noted { generation: 2, .. })
    });
    let Some(Event::Noted { note, .. }) = noted else {
        panic!("no note: {seen:?}");
    };
    assert!(
        note.starts_with("Not converged in Δt: halving it moves the exit slope +8.04 %."),
        "{note}"
    );
    assert!(
        seen.iter()
            .any(|e| matches!(e, Event::Prepared { generation: 2, .. })),
        "prepared first: {seen:?}"
    );
    assert!(
        !seen
            .iter()
            .any(|e| matches!(e, Event::Noted { generation: 1, .. })),
        "{seen:?}"
    );
    let late = sim.wait_for_event(Duration::from_secs(1), |e| {
        matches!(e, Event::Noted { generation: 1, .. })
    });
    assert_eq!(late, None, "the paper's scenario is resolved");
}

/// The window shows the note of the analysis it plays, and not one that
/// comes late for an analysis since replaced.
#[test]
fn a_note_for_a_replaced_analysis_is_not_shown() {
    let mut state = AppState::new(Scenario::default());
    let prepared = |generation| Event::Prepared {
        generation,
        latency: Duration::ZERO,
    };
    let noted = |generation, note: &str| Event::Noted {
        generation,
        note: note.into(),
    };
    state.event(&prepared(2));
    state.event(&prepared(3));
    state.event(&noted(2, "of the second"));
    assert_ne!(state.messages.latest_note(), Some("of the second"));
    state.event(&noted(3, "of the third"));
    assert_eq!(state.messages.latest_note(), Some("of the third"));
}

/// A paused window that is slow to take its frames (software rendering
/// takes 150 ms a frame) still gets the new analysis: its first frame,
/// dropped while the queue is full, is sent again until there is room.
#[test]
fn a_paused_window_slow_to_take_frames_still_gets_the_new_analysis() {
    let sim = simulation();
    sim.send(Command::Pause);
    done(&sim, "pause");
    // Every step is a frame nobody takes: the queue (two frames) fills.
    for _ in 0..4 {
        sim.send(Command::Step);
        done(&sim, "step");
        // Past the frame pacing (8 ms), so that each step is sent.
        std::thread::sleep(Duration::from_millis(12));
    }
    let mut heavy = Scenario::default();
    heavy.load.mass_kg = 50.0;
    sim.send(Command::SetScenario(Box::new(heavy)));
    assert!(
        sim.wait_for_event(WAIT, |e| matches!(e, Event::Prepared { .. }))
            .is_some(),
        "the new scenario is analysed"
    );
    // Only now are the old frames taken, as a slow window would.
    std::thread::sleep(Duration::from_millis(50));
    let frame = sim
        .wait_for_frame(Duration::from_secs(2), |f| {
            f.analysis.scenario.load.mass_kg == 50.0
        })
        .expect("the new analysis reaches the paused window");
    assert!(!frame.playing);
}

/// A scenario that cannot be analysed is refused and the previous one keeps running.
#[test]
fn a_bad_scenario_keeps_the_previous_one_running() {
    let sim = simulation();
    sim.wait_for_frame(WAIT, |_| true).expect("running");
    let mut bad = Scenario::default();
    bad.beam.segments[0].outer_diameter_m = -1.0;
    sim.send(Command::SetScenario(Box::new(bad)));
    let failed = sim.wait_for_event(WAIT, |e| matches!(e, Event::Failed(_)));
    assert!(
        matches!(failed, Some(Event::Failed(reason)) if reason.contains("segment.1.outer_diameter"))
    );
    let frame = sim.wait_for_frame(WAIT, |_| true).expect("still running");
    assert_eq!(frame.generation, 1);
}

/// The window's CSV export is the file `stepbeam run --history` writes for
/// the same scenario: the muzzle's columns, then every observation point's.
#[test]
fn the_exported_history_is_the_command_lines() {
    let scenario = Scenario {
        probes_m: vec![2.0, 4.0],
        ..Default::default()
    };
    let sim = Simulation::spawn(scenario, || {}).expect("the thread starts");
    let frame = sim.wait_for_frame(WAIT, |_| true).expect("running");
    let exported = crate::support::temp_path("window-history.csv");
    frame
        .write_history(&exported, true)
        .expect("writes the CSV");
    let from_cli = crate::support::temp_path("run-history.csv");
    let cli = from_cli.to_str().expect("a UTF-8 temp path");
    let out = crate::support::stepbeam(&["run", "--probe", "2", "--probe", "4", "--history", cli]);
    assert!(out.status.success(), "{}", crate::support::stderr(&out));

    let window_csv = crate::support::csv_file(&exported);
    let header = window_csv.lines().next().expect("a header");
    for column in ["muzzle_deflection_m", "deflection_at_2m_m", "shear_at_4m_n"] {
        assert!(
            header.split(',').any(|c| c == column),
            "{column} in {header}"
        );
    }
    assert_eq!(
        window_csv.lines().count(),
        frame.analysis.shown().times_s.len() + 1,
        "a row per time step"
    );
    assert_eq!(
        window_csv,
        crate::support::csv_file(&from_cli),
        "the same rows, below the line that says what made each"
    );
    // Without the # line: the same table from its first line, the
    // provenance beside it.
    let plain = crate::support::temp_path("window-history-plain.csv");
    frame.write_history(&plain, false).expect("writes the CSV");
    assert_eq!(
        std::fs::read_to_string(&plain).expect("written"),
        window_csv
    );
    let sidecar = stepbeam::export::sidecar_path(&plain);
    let provenance = std::fs::read_to_string(&sidecar).expect("the sidecar");
    assert!(provenance.contains("the window's Export"), "{provenance}");
    for path in [plain, sidecar] {
        let _ = std::fs::remove_file(path);
    }
    let _ = std::fs::remove_file(exported);
    let _ = std::fs::remove_file(from_cli);
}

/// Step pauses and advances exactly one time step; reset goes back to 0.
#[test]
fn step_advances_one_time_step_and_reset_returns_to_zero() {
    let sim = simulation();
    sim.send(Command::Pause);
    done(&sim, "pause");
    sim.send(Command::Reset);
    done(&sim, "reset");
    let before = sim
        .wait_for_frame(WAIT, |f| !f.playing && f.time_s == 0.0)
        .expect("paused at 0");
    sim.send(Command::Step);
    done(&sim, "step");
    let after = sim
        .wait_for_frame(WAIT, |f| f.time_s > before.time_s)
        .expect("a frame after the step");
    assert!(
        (after.time_s - 2e-4).abs() < 1e-12,
        "one step of Δt: {}",
        after.time_s
    );
    sim.send(Command::Reset);
    sim.wait_for_frame(WAIT, |f| f.time_s == 0.0)
        .expect("back at 0");
}

/// The mode viewer animates the chosen mode.
#[test]
fn the_mode_viewer_shows_the_chosen_mode() {
    let sim = simulation();
    sim.send(Command::ShowMode(Some(2)));
    let frame = sim
        .wait_for_frame(WAIT, |f| f.mode == Some(2))
        .expect("mode frames");
    assert!(
        frame.load_position_m().is_none(),
        "no load in the mode viewer"
    );
}

/// Playback runs at the rate set, whatever the machine: the transit's time
/// advances by the wall clock, so at 1, 10 and 100 ms of simulation per
/// second the time shown moves by that much per second, within 5 % (the
/// frames' own clock readings; over at least 300 ms, the transit not yet
/// ended).
#[test]
fn playback_runs_at_the_rate_set() {
    for rate_ms_per_s in [1.0, 10.0, 100.0] {
        let sim = simulation();
        sim.send(Command::Pause);
        sim.send(Command::Reset);
        sim.send(Command::SetSlowMotion(rate_ms_per_s * 1e-3));
        done(&sim, "set slow motion");
        sim.send(Command::Play);
        let first = sim
            .wait_for_frame(WAIT, |f| f.playing && f.time_s > 0.0)
            .expect("playing");
        let last = sim
            .wait_for_frame(WAIT, |f| {
                f.at.duration_since(first.at) >= Duration::from_millis(300) && !f.finished
            })
            .expect("still playing");
        let wall_s = last.at.duration_since(first.at).as_secs_f64();
        let rate = (last.time_s - first.time_s) / wall_s * 1e3;
        assert!(
            (rate / rate_ms_per_s - 1.0).abs() < 0.05,
            "set {rate_ms_per_s} ms/s, played {rate:.3} ms/s"
        );
    }
}

/// What the window shows is what `stepbeam render` draws: the window's scene
/// of a frame paused at t = 10 ms (50 steps of Δt), drawn offscreen, equals
/// `stepbeam render --time 0.01` of the same scenario pixel for pixel (both
/// on the software rasteriser; a channel may differ by 2 on at most 0.1 %
/// of the pixels, the rasteriser's own jitter).
#[test]
fn the_window_shows_what_render_draws() {
    use stepbeam::app::view::{ViewState, scene_of};
    use stepbeam::render::headless::{Headless, Image};
    use stepbeam::render::{FrameLayout, Renderer};

    let sim = simulation();
    sim.send(Command::Pause);
    sim.send(Command::Reset);
    for _ in 0..50 {
        sim.send(Command::Step);
    }
    let frame = sim
        .wait_for_frame(WAIT, |f| !f.playing && (f.time_s - 0.01).abs() < 1e-9)
        .expect("paused at 10 ms");
    let size = [640, 360];
    let shape = FrameLayout::new(size, Renderer::pixels_per_point_for(size)).view_shape();
    let scene = scene_of(&frame, &ViewState::default(), shape);
    let mut headless = Headless::software().expect("llvmpipe (the test script installs it)");
    let (window, _) = headless.render(&scene, size).expect("drawn");

    let path = crate::support::temp_path("render-at-10ms.png");
    let out = crate::support::stepbeam(&[
        "render",
        "--time",
        "0.01",
        "--size",
        "640x360",
        "--out",
        path.to_str().expect("a UTF-8 temp path"),
    ]);
    assert!(out.status.success(), "{}", crate::support::stderr(&out));
    let cli = Image::read_png(&path).expect("render's PNG");
    let _ = std::fs::remove_file(&path);
    let differing = window
        .rgba
        .chunks(4)
        .zip(cli.rgba.chunks(4))
        .filter(|(a, b)| a.iter().zip(*b).any(|(x, y)| x.abs_diff(*y) > 2))
        .count();
    assert!(
        differing * 1000 <= window.rgba.len() / 4,
        "{differing} pixels differ"
    );
}

/// Frames the window does not read are dropped: the thread never blocks
/// on them and keeps answering. (Waits for the thread to say it dropped
/// one, not for a time.)
#[test]
fn an_unread_frame_channel_never_blocks_the_simulation() {
    let sim = simulation();
    sim.send(Command::SetSlowMotion(0.2));
    let deadline = std::time::Instant::now() + WAIT;
    while sim.frames_dropped() < 3 {
        assert!(
            std::time::Instant::now() < deadline,
            "no frame dropped in {WAIT:?}"
        );
        std::thread::yield_now();
    }
    sim.send(Command::Pause);
    done(&sim, "pause");
}

fn panels() -> Harness<'static, AppState> {
    Harness::builder()
        .with_size(egui::vec2(1400.0, 1000.0))
        .build_ui_state(
            |ui, state: &mut AppState| state.ui(ui, None),
            AppState::new(Scenario::default()),
        )
}

fn sent_scenarios(actions: &[Action]) -> Vec<Scenario> {
    actions
        .iter()
        .filter_map(|a| match a {
            Action::Simulate(Command::SetScenario(s)) => Some((**s).clone()),
            _ => None,
        })
        .collect()
}

/// Frames without input send nothing and leave the draft as it was: no
/// widget rewrites a value on its own (E is shown in GPa, kept in Pa).
#[test]
fn an_idle_ui_sends_nothing_and_changes_nothing() {
    let mut harness = panels();
    harness.run();
    harness.state_mut().take_actions();
    harness.run_steps(10);
    assert!(harness.state_mut().take_actions().is_empty());
    assert_eq!(harness.state().editor.draft, Scenario::default());
}

/// Editing a segment in the table sends the edited scenario to the simulation.
#[test]
fn editing_a_segment_changes_the_scenario_the_simulation_receives() {
    let mut harness = panels();
    harness.run();
    harness.state_mut().take_actions();
    harness
        .get_by_label("segment 1 length")
        .set_value_accesskit(1.5);
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(sent.len(), 1, "one new scenario");
    assert_eq!(sent[0].beam.segments[0].length_m, 1.5);
    assert_eq!(harness.state().editor.running.beam.length_m(), 4.5);
}

/// A rectangular segment's numbers are edited in the segments table like
/// a tube's diameters, and reach the simulation.
#[test]
fn a_rectangles_height_is_edited_in_the_segments_table() {
    let mut scenario = Scenario::default();
    scenario.beam.segments[0].section = stepbeam::model::Section::Rectangle {
        width_m: 0.4,
        height_m: 0.4,
        wall_m: 0.0,
    };
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1400.0, 1000.0))
        .build_ui_state(
            |ui, state: &mut AppState| state.ui(ui, None),
            AppState::new(scenario),
        );
    harness.run();
    harness.state_mut().take_actions();
    harness
        .get_by_label("segment 1 height")
        .set_value_accesskit(0.5);
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(sent.len(), 1, "one new scenario");
    assert_eq!(
        sent[0].beam.segments[0].section,
        stepbeam::model::Section::Rectangle {
            width_m: 0.4,
            height_m: 0.5,
            wall_m: 0.0
        }
    );
}

/// An invalid value shows its reason and keeps the last valid scenario.
#[test]
fn an_invalid_value_shows_its_error_and_keeps_the_old_scenario() {
    let mut harness = panels();
    harness.run();
    harness.state_mut().take_actions();
    // An outer diameter below the bore (0.18 m).
    harness
        .get_by_label("segment 2 outer diameter")
        .set_value_accesskit(0.1);
    harness.run();
    assert!(
        sent_scenarios(&harness.state_mut().take_actions()).is_empty(),
        "nothing sent"
    );
    assert_eq!(
        harness.state().editor.running,
        Scenario::default(),
        "the old scenario keeps running"
    );
    assert!(
        harness
            .state()
            .editor
            .error("segment.2.inner_diameter")
            .is_some()
    );
    harness.get_by_label_contains("must be smaller than the outer diameter");
    // Fixing it sends the fixed scenario.
    harness
        .get_by_label("segment 2 outer diameter")
        .set_value_accesskit(0.3);
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(
        sent.last().map(|s| s.beam.segments[1].outer_diameter_m),
        Some(0.3)
    );
}

/// A load slider sends its value.
#[test]
fn the_mass_slider_changes_the_load() {
    let mut harness = panels();
    harness.run();
    harness.state_mut().take_actions();
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "mass m")
        .set_value_accesskit(42.0);
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(sent.last().map(|s| s.load.mass_kg), Some(42.0));
}

/// F11: presentation, full screen with the panels folded away, but the
/// load's sliders kept in a bar below the view; a slider there changes the
/// scenario as the Load panel's does. F11 again brings the panels back.
#[test]
fn presentation_keeps_the_load_sliders() {
    let mut harness = panels();
    harness.run();
    harness.state_mut().take_actions();
    harness.key_press(egui::Key::F11);
    harness.run();
    assert!(harness.state().presentation);
    assert!(
        harness
            .state_mut()
            .take_actions()
            .contains(&Action::Fullscreen(true))
    );
    assert!(
        harness.query_by_label("Segments").is_none(),
        "the panels are folded away"
    );
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "speed v₀")
        .set_value_accesskit(150.0);
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(
        sent.last().map(|s| s.load.motion.speed_m_per_s),
        Some(150.0)
    );
    harness.key_press(egui::Key::F11);
    harness.run();
    assert!(!harness.state().presentation);
    harness.get_by_label("Segments");
}

/// Observation points: "Add" puts one at midspan after the default (the
/// muzzle), a click on the beam adds one there (snapped to 1 cm on a 4 m
/// beam), and "×" removes one; each change is sent as a new scenario.
#[test]
fn observation_points_are_added_and_removed() {
    let mut harness = panels();
    harness.run();
    harness.state_mut().take_actions();
    harness.get_by_label("Add").click();
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(
        sent.last().map(|s| s.probes_m.clone()),
        Some(vec![4.0, 2.0])
    );

    harness.state_mut().add_probe(2.9468);
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(
        sent.last().map(|s| s.probes_m.clone()),
        Some(vec![4.0, 2.0, 2.95])
    );
    // The same point again adds nothing.
    harness.state_mut().add_probe(2.951);
    assert!(sent_scenarios(&harness.state_mut().take_actions()).is_empty());

    harness.get_by_label("P2").hover();
    let remove = harness.get_all_by_label("×").count();
    assert!(remove >= 3, "a remove button per point (and per segment)");
    // The last "×" is the last point's.
    harness
        .get_all_by_label("×")
        .last()
        .expect("a button")
        .click();
    harness.run();
    let sent = sent_scenarios(&harness.state_mut().take_actions());
    assert_eq!(
        sent.last().map(|s| s.probes_m.clone()),
        Some(vec![4.0, 2.0])
    );
}

/// Turning the Euler and FEM comparisons on adds their columns to the
/// frequency table: the Table 1 beam's Euler modes as the paper prints them
/// (Table 4, 28.78 Hz first), the finite elements within 0.05 % of the
/// transfer matrices (Table 4's agreement is 0.01 %).
#[test]
fn the_comparisons_add_their_columns_to_the_frequency_table() {
    let sim = simulation();
    sim.send(Command::SetComparisons(Comparisons {
        other_load_model: true,
        euler: true,
        fem: Some(stepbeam::fem::DEFAULT_ELEMENTS_PER_SEGMENT),
    }));
    let frame = sim
        .wait_for_frame(WAIT, |f| f.generation == 2)
        .expect("the comparisons prepared");
    let analysis = &frame.analysis;
    let frequencies_hz = analysis.frequencies_hz().to_vec();
    let euler = analysis
        .euler
        .as_ref()
        .expect("Euler's column")
        .frequencies_hz
        .clone();
    let fem = analysis
        .fem
        .as_ref()
        .expect("the FEM's column")
        .frequencies_hz
        .clone();
    assert_eq!(euler.len(), frequencies_hz.len());
    assert_eq!(fem.len(), frequencies_hz.len());
    assert!(
        (euler[0] - 28.78).abs() < 0.005,
        "Euler mode 1: {}",
        euler[0]
    );
    for (i, (&t, &m)) in frequencies_hz.iter().zip(&fem).take(4).enumerate() {
        assert!(
            ((t - m) / m).abs() < 5e-4,
            "mode {}: transfer matrices {t} Hz, FEM {m} Hz",
            i + 1
        );
    }

    let mut harness = panels();
    harness.state_mut().frame = Some(frame.clone());
    harness.run();
    harness.get_by_label("FEM (Hz)");
    harness.get_by_label("Euler (Hz)");
    // The highest mode, where the three differ in the printed digits.
    let last = fem.len() - 1;
    let shown = |f: f64| format!("{f:.3}");
    assert_ne!(shown(fem[last]), shown(frequencies_hz[last]));
    harness.get_by_label(&shown(fem[last]));
    harness.get_by_label(&shown(euler[last]));
}

/// The study panel sweeps the running scenario in the background and its
/// plot fills in: 41 points of λ_I against the mass, rising.
#[test]
fn the_study_panel_runs_a_sweep_in_the_background() {
    let mut harness = panels();
    harness.run();
    harness.get_by_label("Study").click();
    harness.run();
    harness.get_by_label("Run study").click();
    // From here the study's thread asks for repaints as points arrive, so
    // the UI does not settle while it runs: step, never run.
    harness.step();
    let deadline = std::time::Instant::now() + WAIT;
    while harness.state().study.is_running() && std::time::Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
        harness.step();
    }
    harness.step();
    assert!(!harness.state().study.is_running(), "the study finished");
    assert_eq!(harness.state().study.points_done(), 41);
    harness.get_by_label_contains("41 of 41 points");
}

/// Space pauses, and → steps.
#[test]
fn keyboard_shortcuts_drive_the_playback() {
    let mut harness = panels();
    harness.run();
    harness.state_mut().take_actions();
    harness.key_press(egui::Key::Space);
    harness.run();
    let actions = harness.state_mut().take_actions();
    assert!(
        actions.contains(&Action::Simulate(Command::Pause)),
        "{actions:?}"
    );
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    let actions = harness.state_mut().take_actions();
    assert!(
        actions.contains(&Action::Simulate(Command::Step)),
        "{actions:?}"
    );
}

/// The real window under Xvfb: it opens, draws frames and closes cleanly.
/// Needs xvfb-run (the test script installs xvfb and xauth).
#[test]
fn the_window_opens_draws_and_closes_under_xvfb() {
    let output = std::process::Command::new("xvfb-run")
        .args([
            "-a",
            "-s",
            "-screen 0 1280x800x24",
            env!("CARGO_BIN_EXE_stepbeam"),
            "gui",
            "--exit-after-frames",
            "20",
        ])
        .output()
        .expect("xvfb-run (Debian: xvfb and xauth, which the test script installs)");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "exit {:?}\n{stdout}\n{stderr}",
        output.status
    );
    assert!(stdout.contains("drew 20 frames"), "{stdout}\n{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

/// The scale held for a lesson: a heavier load is drawn at the same
/// exaggeration (so the barrel bends more on screen), the run before the
/// change is kept as the previous one; a result that would be drawn past a
/// fifth of the beam makes the scale give way, and says so.
#[test]
fn a_held_scale_keeps_the_factor_when_the_mass_changes() {
    use stepbeam::app::view::{Exaggeration, ViewState};
    let sim = simulation();
    let light = sim
        .wait_for_frame(WAIT, |f| f.generation == 1)
        .expect("the first frame");
    let mut view = ViewState::default();
    view.set_hold(true, Some(&light));
    let Exaggeration::Fixed(held) = view.exaggeration else {
        panic!("held: {:?}", view.exaggeration)
    };
    assert_eq!(held, 2e4);
    let frame_of = |mass_kg: f64, generation: u64| {
        let mut s = Scenario::default();
        s.load.mass_kg = mass_kg;
        sim.send(Command::SetScenario(Box::new(s)));
        sim.wait_for_frame(WAIT, |f| f.generation == generation)
            .expect("the new frame")
    };
    let heavier = frame_of(20.0, 2);
    assert_eq!(view.new_analysis(Some(&light), &heavier), None);
    assert_eq!(view.exaggeration, Exaggeration::Fixed(held));
    assert_eq!(
        view.previous.as_ref().map(|a| a.scenario.load.mass_kg),
        Some(10.0)
    );
    let heaviest = frame_of(100.0, 3);
    let note = view
        .new_analysis(Some(&heavier), &heaviest)
        .expect("the scale gives way");
    assert!(note.contains("Scale changed from ×20"), "{note}");
    let Exaggeration::Fixed(now) = view.exaggeration else {
        panic!("still held")
    };
    assert!(now < held / 5.0, "×{now}");
}

/// The window plays at the rate asked on its command line, read from
/// outside: under Xvfb, `--slow-motion 5` draws captions whose time moves
/// 5 ms per second of the frames' wall time, within 5 % (from the fifth
/// frame on, past the start-up; the 40 ms transit lasts 8 s at that rate,
/// longer than the frames drawn).
#[test]
fn the_window_plays_at_the_rate_on_its_command_line() {
    let output = std::process::Command::new("xvfb-run")
        .args([
            "-a",
            "-s",
            "-screen 0 1280x800x24",
            env!("CARGO_BIN_EXE_stepbeam"),
            "gui",
            "--slow-motion",
            "5",
            "--exit-after-frames",
            "30",
            "--log-frames",
        ])
        .output()
        .expect("xvfb-run (Debian: xvfb and xauth, which the test script installs)");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    // "frame at 1.2345 s: t = 6.17 ms — 10 kg at 100 m/s, …"
    let frames: Vec<(f64, f64)> = stdout
        .lines()
        .filter_map(|line| {
            let rest = line.strip_prefix("frame at ")?;
            let (wall, caption) = rest.split_once(" s: t = ")?;
            let (t_ms, _) = caption.split_once(" ms")?;
            Some((wall.parse().ok()?, t_ms.parse().ok()?))
        })
        .collect();
    assert!(frames.len() >= 20, "{stdout}");
    // The frames while it plays: after the first few (the window settling),
    // up to where playback loops back to the start (a slow machine draws
    // few frames a second, and 30 of them may span the whole transit).
    let mut playing: Vec<&(f64, f64)> = Vec::new();
    for f in frames.iter().skip(4).filter(|f| f.1 > 0.0) {
        if playing.last().is_some_and(|p| f.1 < p.1) {
            break;
        }
        playing.push(f);
    }
    // The rate as the least-squares slope of caption time over wall time:
    // one late frame on a loaded machine moves an end point, not the fit.
    let n = playing.len() as f64;
    let (mean_w, mean_t) = (
        playing.iter().map(|f| f.0).sum::<f64>() / n,
        playing.iter().map(|f| f.1).sum::<f64>() / n,
    );
    let covariance: f64 = playing
        .iter()
        .map(|f| (f.0 - mean_w) * (f.1 - mean_t))
        .sum();
    let variance: f64 = playing.iter().map(|f| (f.0 - mean_w).powi(2)).sum();
    let rate = covariance / variance;
    let span = playing[playing.len() - 1].0 - playing[0].0;
    assert!(
        (rate / 5.0 - 1.0).abs() < 0.05 && span > 1.0,
        "{rate:.3} ms/s over {span:.2} s from {} frames: {playing:?}",
        playing.len()
    );
}

/// A rate outside 0.1 to 1000 ms/s is refused before any window opens.
#[test]
fn the_window_refuses_a_rate_it_cannot_play() {
    let out = crate::support::stepbeam(&["gui", "--slow-motion", "5000"]);
    assert_eq!(out.status.code(), Some(2));
    let err = crate::support::stderr(&out);
    assert!(
        err.contains("--slow-motion") && err.contains("real time"),
        "{err}"
    );
}

/// A lesson's pace (`gui --pace 4`): the transit, t = 0 to the exit, lasts
/// 4 ± 0.5 s on screen whether it takes 10 ms (the paper's barrel at
/// 400 m/s) or 750 ms (the stepped girder at 40 m/s). Measured by the
/// frames' own clock readings, from the first frame after t = 0 to the
/// first at the exit; the two play side by side.
#[test]
fn a_pace_plays_any_transit_in_the_time_set() {
    use stepbeam::scenario::Draft;
    let mut fast = Scenario::default();
    fast.load.motion.speed_m_per_s = 400.0;
    let girder = Draft::preset("stepped-girder")
        .expect("preset")
        .validate()
        .expect("valid");
    let measure = |scenario: Scenario| {
        std::thread::spawn(move || {
            let sim = Simulation::spawn(scenario, || {}).expect("the thread starts");
            sim.send(Command::Pause);
            sim.send(Command::SetPace(Some(4.0)));
            done(&sim, "set pace");
            sim.send(Command::Reset);
            sim.send(Command::Play);
            let first = sim
                .wait_for_frame(WAIT, |f| f.playing && f.time_s > 0.0)
                .expect("playing");
            let exit_s = first.analysis.shown().exit_time_s;
            let exit = sim
                .wait_for_frame(WAIT, |f| f.time_s >= exit_s)
                .expect("reaches the exit");
            // From t = 0: the first frame is already one tick in.
            let wall_s =
                exit.at.duration_since(first.at).as_secs_f64() + first.time_s / exit_s * 4.0;
            (exit_s, wall_s)
        })
    };
    let runs = [measure(fast), measure(girder)];
    for run in runs {
        let (exit_s, wall_s) = run.join().expect("measured");
        assert!(
            (wall_s - 4.0).abs() <= 0.5,
            "a {:.0} ms transit played in {wall_s:.3} s",
            exit_s * 1e3
        );
    }
}
