//! The beam's own weight and the bore's elevation: the droop against the
//! closed forms, gravity's part across the beam, and the transit over the
//! drooped beam.

use std::sync::Arc;

use stepbeam_core::analysis::BeamModel;
use stepbeam_core::dynamics::{LoadModel, MovingLoad, TransitSettings, simulate};
use stepbeam_core::fem::FemBeam;
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Attachment, Beam, BeamTheory, Material, Supports};
use stepbeam_core::statics::SelfWeight;

use crate::support::{assert_relative, uniform_beam};

/// The check: a uniform cantilever's droop at its tip under its own
/// weight q = ρAg is qL⁴/8EI + qL²/2kGA (bending and shear), its slope
/// qL³/6EI, to 1e-10; a tip mass M adds MgL³/3EI + MgL/kGA.
#[test]
fn a_cantilevers_droop_is_the_closed_form() {
    let (l, d, bore) = (3.0, 0.2, 0.1);
    let beam = uniform_beam(&[1.0, 2.0], bore, d, Supports::CANTILEVER);
    let m = Material::PAPER_STEEL;
    let area = std::f64::consts::PI * (d * d - bore * bore) / 4.0;
    let second = std::f64::consts::PI * (d.powi(4) - bore.powi(4)) / 64.0;
    let ei = m.youngs_modulus_pa * second;
    let shear = match m.shear_coefficient {
        stepbeam_core::model::ShearCoefficient::Value(k) => k,
        _ => unreachable!(),
    };
    let kga = shear * m.youngs_modulus_pa / (2.0 * (1.0 + m.poisson_ratio)) * area;
    let g = 9.81;
    let q = m.density_kg_per_m3 * area * g;
    let droop = SelfWeight::new(&beam, BeamTheory::Timoshenko, g)
        .unwrap()
        .at(l);
    assert_relative(
        "tip deflection",
        droop.deflection_m,
        q * l.powi(4) / (8.0 * ei) + q * l * l / (2.0 * kga),
        1e-10,
    );
    assert_relative(
        "tip rotation",
        droop.rotation_rad,
        q * l.powi(3) / (6.0 * ei),
        1e-10,
    );
    let tip = 40.0;
    let with_tip = Beam {
        attachments: vec![Attachment {
            x_m: l,
            mass_kg: tip,
            ..Attachment::default()
        }],
        ..beam.clone()
    };
    let heavier = SelfWeight::new(&with_tip, BeamTheory::Timoshenko, g)
        .unwrap()
        .at(l);
    assert_relative(
        "the tip mass's share",
        heavier.deflection_m - droop.deflection_m,
        tip * g * l.powi(3) / (3.0 * ei) + tip * g * l / kga,
        1e-9,
    );
}

/// Gravity's part across the beam is g·cos φ: a gravity-only transit at
/// 60° is half the horizontal one, every step (1e-12), the droop too; the
/// beam's own weight leaves a gravity-only transit (a moving force, no
/// inertia to feel the droop) as it is, to the bit.
#[test]
fn elevation_takes_gravitys_part_across_the_beam() {
    let modes = ModeSet::compute(&Beam::paper_table1(), BeamTheory::Timoshenko, 8).unwrap();
    let settings = TransitSettings::default();
    let flat = MovingLoad::paper().with_model(LoadModel::GravityOnly);
    let steep = MovingLoad {
        elevation_deg: 60.0,
        ..flat.clone()
    };
    let (a, b) = (
        simulate(&modes, &flat, &settings).unwrap(),
        simulate(&modes, &steep, &settings).unwrap(),
    );
    let scale = a.displacements.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (x, y) in a.displacements.iter().zip(&b.displacements) {
        assert!((0.5 * x - y).abs() <= 1e-12 * scale, "{x} {y}");
    }
    let beam = Beam::paper_table1();
    let (d0, d60) = (
        SelfWeight::new(&beam, BeamTheory::Timoshenko, 9.81)
            .unwrap()
            .at(4.0),
        SelfWeight::new(&beam, BeamTheory::Timoshenko, 9.81 * 0.5)
            .unwrap()
            .at(4.0),
    );
    assert_relative(
        "droop at 60°",
        d60.deflection_m,
        0.5 * d0.deflection_m,
        1e-12,
    );
    let drooped = MovingLoad {
        self_weight: true,
        droop: Some(Arc::new(
            SelfWeight::new(&beam, BeamTheory::Timoshenko, 9.81).unwrap(),
        )),
        ..flat.clone()
    };
    let c = simulate(&modes, &drooped, &settings).unwrap();
    assert_eq!(a.displacements, c.displacements);
}

/// The inertial load over the drooped barrel feels its curvature and slope
/// (m ṡ²y″ + m s̈ψ of the droop): the exit response moves, and modes and
/// elements agree on it within 1 % at matched resolution (48 modes, 10
/// elements a segment).
#[test]
fn the_inertial_load_runs_over_the_droop_alike_in_modes_and_elements() {
    let beam = Beam::paper_table1();
    let droop = Arc::new(SelfWeight::new(&beam, BeamTheory::Timoshenko, 9.81).unwrap());
    let mut load = MovingLoad::paper();
    load.mass_kg = 100.0;
    load.motion.speed_m_per_s = 150.0;
    let drooped = MovingLoad {
        self_weight: true,
        droop: Some(droop),
        ..load.clone()
    };
    let settings = TransitSettings {
        time_step_s: 2e-5,
        ..TransitSettings::default()
    };
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 48).unwrap();
    let exit = |l: &MovingLoad| simulate(&modes, l, &settings).unwrap().exit().deflection_m;
    let (plain, over) = (exit(&load), exit(&drooped));
    assert!((over / plain - 1.0).abs() > 1e-4, "{plain} {over}");
    let fem = BeamModel::Elements(FemBeam::new(&beam, BeamTheory::Timoshenko, 10).unwrap());
    let f = fem
        .transit(&drooped, &settings)
        .unwrap()
        .exit()
        .deflection_m;
    assert_relative("modes against elements over the droop", over, f, 1e-2);
}

/// A load that asks for the beam's own weight but comes without its droop
/// (a program that builds the load itself and goes round the analysis) is
/// refused, not run as if the beam were weightless; with its droop it runs.
#[test]
fn self_weight_without_its_droop_is_refused() {
    use stepbeam_core::dynamics::TransitError;
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let settings = TransitSettings::default();
    let bare = MovingLoad {
        self_weight: true,
        droop: None,
        ..MovingLoad::paper()
    };
    let refused = simulate(&modes, &bare, &settings).expect_err("refused");
    assert_eq!(refused, TransitError::NoDroop);
    assert!(refused.to_string().contains("with_droop"), "{refused}");
    let drooped = MovingLoad {
        droop: Some(Arc::new(
            SelfWeight::new(&beam, BeamTheory::Timoshenko, 9.81).expect("held"),
        )),
        ..bare
    };
    assert!(simulate(&modes, &drooped, &settings).is_ok());
}
