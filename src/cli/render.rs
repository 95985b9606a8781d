//! `stepbeam render`: simulates to a time and writes the frame the window
//! would show there as PNG.

use super::flags::apply_load_flags;
use super::out::{Out, say};
use super::{CliError, CurveArg, Method, RenderArgs, load_scenario};
use crate::dynamics::{LoadComparison, LoadModel, ProbeHistory, TransitResult};
use crate::files::check_outputs;
use crate::modal::ModeSet;
use crate::model::BeamTheory;
use crate::render::headless::Headless;
use crate::render::{
    BeamGeometry, CurveSource, FrameLayout, OrbitCamera, Renderer, View, colors, probes_to_plot,
    transit_scene,
};

pub fn execute(args: &RenderArgs, out: &mut Out<'_>) -> Result<(), CliError> {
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
    check_outputs(
        &args
            .scenario
            .scenario
            .iter()
            .map(|p| p.as_path())
            .collect::<Vec<_>>(),
        &[("--out", &args.out)],
    )?;
    let theory = match loaded.method {
        Method::TransferMatrix(theory) => theory,
        Method::FiniteElements { .. } => {
            return Err(CliError::Flag {
                flag: "--model",
                value: "fem".into(),
                reason: "render draws the modal model; use --model timoshenko or --model euler"
                    .into(),
            });
        }
    };
    let mut scenario = loaded.scenario;
    let length_m = scenario.beam.length_m();
    // Validated: the load exits.
    let exit_s = scenario.load.motion.exit_time_s(length_m).unwrap_or(0.0);
    let t_s = match args.time {
        _ if args.at_exit => exit_s,
        Some(t) if t.is_finite() && t >= 0.0 => t,
        Some(t) => {
            return Err(CliError::Flag {
                flag: "--time",
                value: t.to_string(),
                reason: "must be a time of 0 s or later".into(),
            });
        }
        None => exit_s,
    };
    if let Some(x) = args.exaggeration
        && !(x.is_finite() && x > 0.0)
    {
        return Err(CliError::Flag {
            flag: "--exaggeration",
            value: x.to_string(),
            reason: "must be greater than 0".into(),
        });
    }
    // Showing a time after the exit needs the free vibration up to it.
    let transit = &mut scenario.solver.transit;
    transit.free_vibration_s = transit.free_vibration_s.max(t_s - exit_s);

    let modes = ModeSet::compute(&scenario.beam, theory, scenario.solver.mode_count)?;
    let comparison = LoadComparison::run(&modes, &scenario.load, &scenario.solver.transit)?;
    let selected = scenario.load.model;
    let shown = comparison.of(selected);
    let euler: Option<TransitResult> = if args.curves.contains(&CurveArg::Euler) {
        let euler_modes = ModeSet::compute(
            &scenario.beam,
            BeamTheory::Euler,
            scenario.solver.mode_count,
        )?;
        Some(
            LoadComparison::run(&euler_modes, &scenario.load, &scenario.solver.transit)?
                .of(selected)
                .clone(),
        )
    } else {
        None
    };
    let mut curves = Vec::new();
    // A held right end does not move: its curves would be flat lines at 0.
    let muzzle_curves = if comparison.muzzle_moves {
        args.curves.as_slice()
    } else {
        &[]
    };
    for curve in muzzle_curves {
        let source = match curve {
            CurveArg::Inertial => CurveSource {
                label: "inertial",
                color: colors::INERTIAL,
                result: &comparison.inertial,
                ghost: selected != LoadModel::Inertial,
            },
            CurveArg::Gravity => CurveSource {
                label: "gravity only",
                color: colors::GRAVITY_ONLY,
                result: &comparison.gravity_only,
                ghost: selected != LoadModel::GravityOnly,
            },
            CurveArg::Euler => CurveSource {
                label: "Euler–Bernoulli",
                color: colors::EULER,
                result: euler.as_ref().unwrap_or(shown),
                ghost: true,
            },
        };
        if !curves.iter().any(|c: &CurveSource| c.label == source.label) {
            curves.push(source);
        }
    }

    let geometry = BeamGeometry::of(&scenario.beam);
    let [width, height] = args.size;
    let shape = FrameLayout::new(args.size, Renderer::pixels_per_point_for(args.size)).view_shape();
    let mut camera = OrbitCamera::framing(length_m, geometry.max_outer_diameter_m(), shape);
    if let Some([yaw, pitch, distance]) = args.camera {
        camera.yaw_deg = yaw;
        camera.pitch_deg = pitch.clamp(-89.0, 89.0);
        camera.distance_m *= distance;
    }
    let probes: Vec<ProbeHistory> =
        probes_to_plot(&scenario.probe_positions_m(), length_m, !curves.is_empty())
            .into_iter()
            .map(|x| ProbeHistory::of(shown, &modes, x))
            .collect();
    let scene = transit_scene(
        &geometry,
        &modes,
        shown,
        &curves,
        &probes,
        t_s,
        View {
            camera: Some(camera),
            exaggeration: args.exaggeration,
            shape,
        },
    );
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
