//! `stepbeam render`: simulates to a time and writes the frame the window
//! would show there as PNG.

use super::flags::apply_load_flags;
use super::out::{Out, say};
use super::output::instant_asked;
use super::{CliError, Format, RenderArgs, ViewArg, load_scenario};
use crate::analysis::{Analysis, Comparisons, Request};
use crate::files::check_outputs;
use crate::present::{SceneSettings, View, ViewKind, beam_geometry, mode_scene, transit_scene};
use crate::render::headless::Headless;
use crate::render::{FrameLayout, OrbitCamera, Renderer};

pub fn execute(args: &RenderArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    if args.scenario.format != Format::Table {
        return Err(CliError::Flag {
            flag: "--format",
            value: format!("{:?}", args.scenario.format).to_lowercase(),
            reason: "render writes a PNG and prints one line; --format chooses how modes, run, compare, shape and sweep print their results".into(),
        });
    }
    let loaded = load_scenario(&args.scenario, |draft| apply_load_flags(&args.load, draft))?;
    if !args
        .out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        return Err(CliError::Flag {
            flag: "--out",
            value: args.out.display().to_string(),
            reason: "stepbeam writes PNG images: name the file .png".into(),
        });
    }
    check_outputs(&loaded.inputs(), &[("--out", &args.out)])?;
    let mut scenario = loaded.scenario;
    let length_m = scenario.beam.length_m();
    let t_s = instant_asked(&mut scenario, args.time, args.at_exit)?;
    if let Some(x) = args.exaggeration
        && !(x.is_finite() && x > 0.0)
    {
        return Err(CliError::Flag {
            flag: "--exaggeration",
            value: x.to_string(),
            reason: "must be greater than 0".into(),
        });
    }
    let analysis = Analysis::run(
        &scenario,
        &Request {
            method: loaded.method,
            comparisons: Comparisons::of_curves(&args.curves),
            envelope: false,
            probes: true,
        },
    )?;
    let [width, height] = args.size;
    let shape = FrameLayout::new(args.size, Renderer::pixels_per_point_for(args.size)).view_shape();
    let mut camera = None;
    if let Some([yaw, pitch, distance]) = args.camera {
        let geometry = beam_geometry(&scenario.beam);
        let mut c = OrbitCamera::framing(length_m, geometry.max_outer_diameter_m(), shape);
        c.yaw_deg = yaw;
        c.pitch_deg = pitch.clamp(-89.0, 89.0);
        c.distance_m *= distance;
        camera = Some(c);
    }
    let curves = args.curves.clone();
    let mut view = View::of(shape);
    view.camera = camera;
    view.exaggeration = args.exaggeration;
    view.kind = match args.view {
        ViewArg::ThreeD => ViewKind::ThreeD,
        ViewArg::Side => ViewKind::Side,
    };
    let settings = SceneSettings::new(curves, view);
    let scene = match args.mode {
        None => transit_scene(&analysis, t_s, &settings),
        Some(n) => {
            let modes = analysis.frequencies_hz().len();
            if !(1..=modes).contains(&n) || analysis.beam.model.modes().is_none() {
                return Err(CliError::Flag {
                    flag: "--mode",
                    value: n.to_string(),
                    reason: if analysis.beam.model.modes().is_none() {
                        "the finite-element model draws no mode shapes: use --model timoshenko or euler".into()
                    } else {
                        format!("must be a mode from 1 to {modes} (--modes sets how many)")
                    },
                });
            }
            mode_scene(&analysis, n - 1, 1.0, t_s, &settings)
        }
    };
    let mut headless = Headless::new()?;
    headless.renderer.mesh_options.cutaway = !args.no_cutaway;
    let (image, _) = headless.render(&scene, args.size)?;
    image.write_png(&args.out)?;
    say!(
        out,
        "wrote {} ({width}×{height}, t = {:.3} ms, deflection ×{}, on {})",
        args.out.display(),
        t_s * 1e3,
        scene.exaggeration,
        headless.adapter_name
    );
    Ok(())
}
