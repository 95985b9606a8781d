//! The renderer on whatever adapter the machine has — Mesa's llvmpipe in CI
//! (the test script installs mesa-vulkan-drivers). Shaders validated by
//! naga; semantic checks that fail on a blank or wrong picture; golden images
//! compared with a tolerance (regenerate with UPDATE_SNAPSHOTS=1).

use std::path::{Path, PathBuf};

use glam::Vec3;
use stepbeam::analysis::{Analysis, Request};
use stepbeam::dynamics::{LoadModel, ProbeHistory};
use stepbeam::palette as colors;
use stepbeam::present::{Curve, SceneSettings, View, transit_scene};
use stepbeam::render::headless::{Headless, Image};
use stepbeam::render::{
    CAPTION_HEIGHT_POINTS, FrameLayout, OrbitCamera, Renderer, Scene, ViewShape, beam_x_at,
};
use stepbeam::scenario::{Draft, Scenario};

/// Every shader in shaders/ parses and validates (naga, all capabilities).
#[test]
fn every_shader_parses_and_validates() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).expect("shaders/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "wgsl") {
            let source = std::fs::read_to_string(&path).expect("readable");
            let module = naga::front::wgsl::parse_str(&source)
                .unwrap_or_else(|e| panic!("{}: {}", path.display(), e.emit_to_string(&source)));
            naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::all(),
            )
            .validate(&module)
            .unwrap_or_else(|e| panic!("{}: {e:?}", path.display()));
            count += 1;
        }
    }
    assert!(count >= 1, "no shaders found in {}", dir.display());
    assert_eq!(
        stepbeam::render::SHADER,
        include_str!("../../shaders/mesh.wgsl")
    );
}

/// The software adapter, so that the goldens hold on any machine.
fn headless() -> Headless {
    Headless::software().expect(
        "Mesa's software rasteriser llvmpipe (Debian: mesa-vulkan-drivers, which the test script installs)",
    )
}

struct Case {
    scene: Scene,
    analysis: Analysis,
}

/// The paper's beam with a load, shown at `t_s` (the exit if `None`).
fn case(
    mass_kg: f64,
    speed: f64,
    free_vibration_s: f64,
    t_s: Option<f64>,
    exaggeration: Option<f64>,
    size: [u32; 2],
) -> Case {
    let mut scenario = Scenario::default();
    scenario.load.mass_kg = mass_kg;
    scenario.load.motion.speed_m_per_s = speed;
    scenario.solver.transit.free_vibration_s = free_vibration_s;
    let analysis = Analysis::run(&scenario, &Request::of(&scenario)).expect("analysis");
    let t = t_s.unwrap_or(analysis.transits.inertial.exit_time_s);
    let scene = transit_scene(
        &analysis,
        t,
        &SceneSettings::new(vec![Curve::Inertial, Curve::GravityOnly], {
            let mut view = View::of(image_view_shape(size));
            view.exaggeration = exaggeration;
            view
        }),
    );
    Case { scene, analysis }
}

/// Pixels (x, y) matching `predicate`, within a rectangle of pixels.
fn pixels_where(
    image: &Image,
    [x0, y0, x1, y1]: [u32; 4],
    predicate: impl Fn([u8; 4]) -> bool,
) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for y in y0..y1.min(image.height) {
        for x in x0..x1.min(image.width) {
            if predicate(image.pixel(x, y)) {
                out.push((x, y));
            }
        }
    }
    out
}

fn viewport_pixels(layout: &FrameLayout) -> [u32; 4] {
    let [x1, y1] = layout.to_pixels(layout.viewport.max);
    [0, 0, x1 as u32, y1 as u32]
}

/// The screen point of a point of the deflected axis, in pixels.
fn axis_pixel(layout: &FrameLayout, scene: &Scene, x_m: f64) -> [f32; 2] {
    let (y, _) = scene.snapshot.at(x_m);
    let world = Vec3::new(x_m as f32, -(scene.exaggeration * y) as f32, 0.0);
    layout.to_pixels(
        layout
            .project(&scene.camera, world)
            .expect("in front of the camera"),
    )
}

/// Pixels of the object (not the background) in column x of the 3D view:
/// the background is the same across a row, so compare with the row's left edge.
fn object_rows(image: &Image, layout: &FrameLayout, x: u32) -> Vec<u32> {
    let [_, _, _, bottom] = viewport_pixels(layout);
    (0..bottom)
        .filter(|&y| {
            let (p, bg) = (image.pixel(x, y), image.pixel(2, y));
            (0..3).any(|c| (p[c] as i32 - bg[c] as i32).abs() > 40)
        })
        .collect()
}

fn is_projectile(p: [u8; 4]) -> bool {
    p[0] > 190 && p[1] < 140 && p[2] < 90 && p[0] as i32 - p[1] as i32 > 90
}

/// The projectile's colour is found at the column its simulated position
/// maps to (within 2 % of the width), mid-transit, and nowhere else.
#[test]
fn projectile_is_drawn_where_the_load_is() {
    let mut h = headless();
    let size = [1280, 720];
    let c = case(10.0, 100.0, 0.0, Some(0.024), None, size);
    let (image, layout) = h.render(&c.scene, size).expect("rendered");
    let found = pixels_where(&image, viewport_pixels(&layout), is_projectile);
    assert!(found.len() > 200, "projectile pixels: {}", found.len());
    let mean_x = found.iter().map(|p| p.0 as f64).sum::<f64>() / found.len() as f64;
    let s = c.scene.load_position_m.expect("on the beam");
    let expected = axis_pixel(&layout, &c.scene, s);
    assert!(
        (mean_x - expected[0] as f64).abs() < 0.02 * size[0] as f64,
        "projectile at column {mean_x:.0}, load at s = {s} m maps to {:.0}",
        expected[0]
    );
    let spread = found
        .iter()
        .map(|p| (p.0 as f64 - mean_x).abs())
        .fold(0.0, f64::max);
    assert!(
        spread < 0.06 * size[0] as f64,
        "projectile pixels spread over {spread:.0} columns"
    );
}

/// The Table 1 barrel (D = 0.4 m at the breech, 0.2 m at the muzzle) is
/// drawn thicker at the breech: more than 1.3 times as many rows.
#[test]
fn barrel_is_thicker_at_the_breech_than_at_the_muzzle() {
    let mut h = headless();
    let size = [1280, 720];
    let c = case(10.0, 100.0, 0.0, Some(0.01), Some(1.0), size);
    let (image, layout) = h.render(&c.scene, size).expect("rendered");
    let breech = object_rows(
        &image,
        &layout,
        axis_pixel(&layout, &c.scene, 0.7)[0] as u32,
    )
    .len();
    let muzzle = object_rows(
        &image,
        &layout,
        axis_pixel(&layout, &c.scene, 3.8)[0] as u32,
    )
    .len();
    assert!(
        muzzle > 10,
        "the barrel is drawn at the muzzle: {muzzle} rows"
    );
    assert!(
        breech as f64 > 1.3 * muzzle as f64,
        "breech {breech} rows, muzzle {muzzle} rows"
    );
}

/// With exaggeration the muzzle end moves in the direction of the simulated
/// deflection: down at the exit of the paper's load (+13.6 µm), up at
/// t = 47 ms for 100 kg at 150 m/s (−120 µm). Measured against the same
/// frame drawn at exaggeration 1, in the same pixel column.
#[test]
fn muzzle_moves_with_the_simulated_deflection() {
    let mut h = headless();
    let size = [1280, 720];
    for (mass, speed, free, t) in [(10.0, 100.0, 0.0, None), (100.0, 150.0, 0.03, Some(0.047))] {
        let exact = case(mass, speed, free, t, Some(1.0), size);
        let drawn = case(mass, speed, free, t, None, size);
        let deflection = drawn.scene.snapshot.at(3.9).0;
        let (plain, layout) = h.render(&exact.scene, size).expect("rendered");
        let column = axis_pixel(&layout, &exact.scene, 3.9)[0] as u32;
        let (bent, _) = h.render(&drawn.scene, size).expect("rendered");
        let centre =
            |rows: Vec<u32>| rows.iter().map(|&r| r as f64).sum::<f64>() / rows.len().max(1) as f64;
        let (before, after) = (
            centre(object_rows(&plain, &layout, column)),
            centre(object_rows(&bent, &layout, column)),
        );
        let shift = after - before;
        assert!(
            shift.signum() == deflection.signum() && shift.abs() > 5.0,
            "deflection {deflection:e} m drawn ×{}: the muzzle moved {shift:.1} px (down is +)",
            drawn.scene.exaggeration
        );
    }
}

/// The plotted inertial curve ends (its end dot) at the pixel of the exit
/// response, within 3 pixels.
#[test]
fn plotted_curve_ends_at_the_exit_response() {
    let mut h = headless();
    let size = [1280, 720];
    let c = case(10.0, 100.0, 0.0, None, None, size);
    let (image, layout) = h.render(&c.scene, size).expect("rendered");
    let exit = c.analysis.transits.inertial.exit();
    let [ex, ey] = layout.to_pixels(layout.plot.to_screen(exit.time_s, exit.deflection_m));
    let [x0, y0] = layout.to_pixels(layout.plot.rect.min);
    let [x1, y1] = layout.to_pixels(layout.plot.rect.max);
    let blue = colors::INERTIAL;
    let near = |p: [u8; 4]| (0..3).all(|i| (p[i] as i32 - blue[i] as i32).abs() < 30);
    let found = pixels_where(
        &image,
        [x0 as u32, y0 as u32, x1 as u32 + 6, y1 as u32],
        near,
    );
    let right = found.iter().map(|p| p.0).max().expect("the curve is drawn");
    let tip: Vec<&(u32, u32)> = found.iter().filter(|p| p.0 + 8 >= right).collect();
    let (mx, my) = tip
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0 as f64, b + p.1 as f64));
    let (mx, my) = (mx / tip.len() as f64, my / tip.len() as f64);
    assert!(
        (mx - ex as f64).abs() < 3.0 && (my - ey as f64).abs() < 3.0,
        "curve ends at ({mx:.1}, {my:.1}), exit response ({ex:.1}, {ey:.1})"
    );
}

/// A picture against its golden: at most 0.5 % of pixels may differ by more
/// than 32 levels in a channel (llvmpipe's rasterisation varies slightly
/// between versions). On failure the actual image and a difference image
/// are written beside the golden. UPDATE_SNAPSHOTS=1 rewrites the golden.
fn assert_matches_golden(name: &str, image: &Image) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    let golden = dir.join(format!("{name}.png"));
    let sibling = |suffix: &str| -> PathBuf { dir.join(format!("{name}-{suffix}.png")) };
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::create_dir_all(&dir).expect("snapshot dir");
        image.write_png(&golden).expect("golden written");
        return;
    }
    let expected = match Image::read_png(&golden) {
        Ok(g) => g,
        Err(e) => {
            image.write_png(&sibling("actual")).expect("actual written");
            panic!(
                "no golden {} ({e}); run the tests with UPDATE_SNAPSHOTS=1 to create it",
                golden.display()
            );
        }
    };
    assert_eq!(
        (expected.width, expected.height),
        (image.width, image.height),
        "{name}: size"
    );
    let mut differing = 0usize;
    let mut difference = Image {
        width: image.width,
        height: image.height,
        rgba: vec![255; image.rgba.len()],
    };
    for (i, (a, b)) in image
        .rgba
        .chunks(4)
        .zip(expected.rgba.chunks(4))
        .enumerate()
    {
        let d = (0..3)
            .map(|c| (a[c] as i32 - b[c] as i32).unsigned_abs())
            .max()
            .unwrap_or(0);
        if d > 32 {
            differing += 1;
        }
        let shade = 255 - (4 * d).min(255) as u8;
        difference.rgba[4 * i..4 * i + 3].copy_from_slice(&[255, shade, shade]);
    }
    let fraction = differing as f64 / (image.width * image.height) as f64;
    if fraction > 0.005 {
        image.write_png(&sibling("actual")).expect("actual written");
        difference
            .write_png(&sibling("difference"))
            .expect("difference written");
        panic!(
            "{name}: {:.2} % of pixels differ from the golden (at most 0.5 %); see {}",
            100.0 * fraction,
            sibling("difference").display()
        );
    }
}

/// The paper's load at the exit, the default picture of `stepbeam render --at-exit`.
#[test]
fn golden_paper_beam_at_exit() {
    let mut h = headless();
    let size = [1280, 720];
    let c = case(10.0, 100.0, 0.0, None, None, size);
    let (image, _) = h.render(&c.scene, size).expect("rendered");
    assert_matches_golden("paper-at-exit-1280x720", &image);
}

/// A heavy fast load in free vibration after the exit, the whole tube (no
/// cutaway), at another size.
#[test]
fn golden_free_vibration_whole_tube() {
    let mut h = headless();
    h.renderer.mesh_options.cutaway = false;
    let size = [960, 540];
    let c = case(100.0, 150.0, 0.03, Some(0.047), None, size);
    let (image, _) = h.render(&c.scene, size).expect("rendered");
    assert_matches_golden("free-vibration-whole-tube-960x540", &image);
}

/// The stepped girder preset with observation points at 7.5 m and 15 m, at
/// t = 0.42 s (the load past midspan): no muzzle curves (its right end is
/// held), the points' curves and pins instead.
struct GirderCase {
    scene: Scene,
    histories: Vec<ProbeHistory>,
    time_s: f64,
    shown: stepbeam::dynamics::TransitResult,
}

fn girder_case(size: [u32; 2], curves: Vec<Curve>) -> GirderCase {
    let mut scenario = Draft::preset("stepped-girder")
        .and_then(Draft::validate)
        .expect("the preset");
    scenario.probes_m = vec![7.5, 15.0];
    let analysis = Analysis::run(&scenario, &Request::of(&scenario)).expect("analysis");
    assert!(!analysis.muzzle_moves());
    let shown = analysis.transits.inertial.clone();
    let histories: Vec<ProbeHistory> = analysis
        .probes
        .iter()
        .map(|p| p.history(LoadModel::Inertial).clone())
        .collect();
    let time_s = 0.42;
    let scene = transit_scene(
        &analysis,
        time_s,
        &SceneSettings::new(curves, View::of(image_view_shape(size))),
    );
    GirderCase {
        scene,
        histories,
        time_s,
        shown,
    }
}

/// Each observation point: a pin of its colour above the beam at its x, and
/// its curve in the plot ending at its deflection now, within 3 pixels, on
/// a millimetre axis (a bridge's deflections).
#[test]
fn probes_are_pinned_on_the_beam_and_plotted() {
    let mut h = headless();
    let size = [1280, 720];
    let c = girder_case(size, vec![Curve::Inertial]);
    let (image, layout) = h.render(&c.scene, size).expect("rendered");
    assert_eq!(layout.plot.unit, "mm");
    let k = c.shown.times_s.partition_point(|&t| t <= c.time_s) - 1;
    for (i, history) in c.histories.iter().enumerate() {
        let color = colors::probe(i);
        let near = |p: [u8; 4]| (0..3).all(|ch| (p[ch] as i32 - color[ch] as i32).abs() < 30);
        // The pin: its colour straight above the beam's axis at x.
        let [ax, ay] = axis_pixel(&layout, &c.scene, history.x_m);
        let pin = pixels_where(
            &image,
            [
                ax as u32 - 12,
                (ay as u32).saturating_sub(120),
                ax as u32 + 12,
                ay as u32,
            ],
            near,
        );
        assert!(
            pin.len() > 20,
            "pin {i} at x = {}: {} pixels",
            history.x_m,
            pin.len()
        );
        // The curve: its rightmost pixels at (t, y) of the history.
        let [ex, ey] = layout.to_pixels(
            layout
                .plot
                .to_screen(c.shown.times_s[k], history.deflection_m[k]),
        );
        let [x0, y0] = layout.to_pixels(layout.plot.rect.min);
        let [x1, y1] = layout.to_pixels(layout.plot.rect.max);
        // (The legend's sample of the colour is at the left: the tip is right of it.)
        let found = pixels_where(
            &image,
            [x0 as u32, y0 as u32, x1 as u32 + 6, y1 as u32],
            near,
        );
        let right = found.iter().map(|p| p.0).max().expect("the curve is drawn");
        let tip: Vec<_> = found.iter().filter(|p| p.0 + 6 >= right).collect();
        let my = tip.iter().map(|p| p.1 as f64).sum::<f64>() / tip.len() as f64;
        assert!(
            (right as f64 - ex as f64).abs() < 6.0 && (my - ey as f64).abs() < 4.0,
            "curve {i} ends at ({right}, {my:.1}), expected ({ex:.1}, {ey:.1})"
        );
    }
    // No muzzle curve: the inertial blue is nowhere in the plot.
    let blue = colors::INERTIAL;
    let [x0, y0] = layout.to_pixels(layout.plot.rect.min);
    let [x1, y1] = layout.to_pixels(layout.plot.rect.max);
    let muzzle = pixels_where(&image, [x0 as u32, y0 as u32, x1 as u32, y1 as u32], |p| {
        (0..3).all(|ch| (p[ch] as i32 - blue[ch] as i32).abs() < 20)
    });
    assert!(muzzle.is_empty(), "{} muzzle-blue pixels", muzzle.len());
    assert_matches_golden("stepped-girder-probes-1280x720", &image);
}

/// A point of the drawn beam picks its x (the window adds an observation
/// point where it is clicked); a point off the beam picks nothing.
#[test]
fn a_point_on_the_drawn_beam_picks_its_x() {
    let size = [1280, 720];
    let c = girder_case(size, vec![Curve::Inertial]);
    let layout = FrameLayout::new(size, 1.0);
    for x in [2.0, 9.3, 21.7] {
        let [px, py] = axis_pixel(&layout, &c.scene, x);
        let picked = beam_x_at(&c.scene, &layout, egui::pos2(px, py), 6.0).expect("on the beam");
        assert!((picked - x).abs() <= 0.1, "picked {picked} for {x}");
    }
    assert_eq!(
        beam_x_at(&c.scene, &layout, egui::pos2(640.0, 30.0), 6.0),
        None
    );
    assert_eq!(
        beam_x_at(&c.scene, &layout, egui::pos2(640.0, 600.0), 6.0),
        None,
        "the plot"
    );
}

/// The default camera keeps the beam's ends and the breech wall inside the
/// 3D view and below its captions, for the window's usual view, a short
/// wide one, the presentation mode's (larger text, 1.6 pixels per point),
/// a narrow one, and a 30 m girder.
#[test]
fn the_default_framing_keeps_the_beam_below_the_captions() {
    for (size_px, ppp, length_m, diameter_m) in [
        ([1280, 720], 1.0, 4.0, 0.4),
        ([1400, 420], 1.0, 4.0, 0.4),
        ([1254, 617], 1.6, 4.0, 0.4),
        ([520, 760], 1.0, 4.0, 0.4),
        ([1280, 720], 1.0, 30.0, 1.6),
    ] {
        let layout = FrameLayout::new(size_px, ppp);
        let camera = OrbitCamera::framing(length_m, diameter_m, layout.view_shape());
        let (l, r, d) = (length_m as f32, 0.5 * diameter_m as f32, diameter_m as f32);
        let viewport = layout.viewport;
        for corner in [
            Vec3::new(0.0, r, 0.0),
            Vec3::new(0.0, -r, 0.0),
            Vec3::new(l, r, 0.0),
            Vec3::new(l, -r, 0.0),
            Vec3::new(-0.24 * d, 0.75 * d, 0.75 * d),
            Vec3::new(-0.24 * d, 0.75 * d, -0.75 * d),
        ] {
            let p = layout
                .project(&camera, corner)
                .expect("in front of the camera");
            assert!(
                p.y >= viewport.min.y + CAPTION_HEIGHT_POINTS && p.y <= viewport.max.y,
                "{size_px:?} at {ppp}: {corner} drawn at y = {} (captions to {CAPTION_HEIGHT_POINTS}, view to {})",
                p.y,
                viewport.max.y
            );
            assert!(
                p.x >= viewport.min.x && p.x <= viewport.max.x,
                "{size_px:?} at {ppp}: {corner} drawn at x = {}",
                p.x
            );
        }
    }
}

/// The 3D view of a headless image of `size` pixels.
fn image_view_shape(size: [u32; 2]) -> ViewShape {
    FrameLayout::new(size, Renderer::pixels_per_point_for(size)).view_shape()
}

/// A box girder is drawn as a box: the outer surface of a rectangular
/// segment lies on its rectangle (|z| = b/2 or |up| = h/2 at every vertex
/// of the undeformed beam, normals along z or up), where a tube's lies on
/// its circle.
#[test]
fn a_rectangular_section_is_drawn_as_a_rectangle() {
    let text = "[material]\nyoungs_modulus = 2.1e11\npoisson_ratio = 0.3\ndensity = 7800.0\n\
        shear_coefficient = 0.44\n[supports]\nleft = \"pinned\"\nright = \"pinned\"\n\
        [[segment]]\nlength = 10.0\nsection = \"rectangle\"\nwidth = 0.6\nheight = 1.0\nwall = 0.03\n";
    let scenario = Draft::from_toml(text, "box.toml")
        .and_then(Draft::validate)
        .unwrap();
    let analysis = Analysis::run(&scenario, &Request::of(&scenario)).unwrap();
    let mut scene = transit_scene(
        &analysis,
        0.0,
        &SceneSettings::new(vec![], View::of(image_view_shape([640, 360]))),
    );
    scene.load_position_m = None;
    let mesh = stepbeam::render::build_mesh(
        &scene,
        &stepbeam::render::MeshOptions {
            ring_segments: 48,
            cutaway: false,
        },
    );
    let barrel = stepbeam::render::linear(colors::BARREL);
    let outer: Vec<_> = mesh.vertices.iter().filter(|v| v.color == barrel).collect();
    assert!(!outer.is_empty());
    for v in outer {
        let [_, y, z] = v.position;
        let on_side = (z.abs() - 0.3).abs() < 1e-4 && y.abs() <= 0.5 + 1e-4;
        let on_top = (y.abs() - 0.5).abs() < 1e-4 && z.abs() <= 0.3 + 1e-4;
        assert!(
            on_side || on_top,
            "a vertex off the rectangle: {:?}",
            v.position
        );
        let [_, ny, nz] = v.normal;
        assert!(
            (ny.abs() - 1.0).abs() < 1e-5 || (nz.abs() - 1.0).abs() < 1e-5,
            "a face not flat: {:?}",
            v.normal
        );
    }
}

/// A load that bears over a length is drawn along it: a sleeve in the
/// bore over the patch's length, beside the shell.
#[test]
fn a_contact_patch_is_drawn_along_its_length() {
    let mut scenario = Scenario::default();
    scenario.load.contact_length_m = 0.6;
    let analysis = Analysis::run(&scenario, &Request::of(&scenario)).unwrap();
    let scene = transit_scene(
        &analysis,
        0.025,
        &SceneSettings::new(vec![], View::of(image_view_shape([640, 360]))),
    );
    assert_eq!(scene.contact_length_m, 0.6);
    let mesh = stepbeam::render::build_mesh(&scene, &stepbeam::render::MeshOptions::default());
    let [r, g, b] = colors::PROJECTILE;
    let sleeve = stepbeam::render::linear([r, g.saturating_add(90), b.saturating_add(90)]);
    let xs: Vec<f32> = mesh
        .vertices
        .iter()
        .filter(|v| v.color == sleeve)
        .map(|v| v.position[0])
        .collect();
    let (lo, hi) = xs
        .iter()
        .fold((f32::MAX, f32::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    assert!(
        (lo - 2.2).abs() < 0.01 && (hi - 2.8).abs() < 0.01,
        "drawn from {lo} to {hi}"
    );
}
