//! Rigid-body modes: the motions y = a + b·x, θ = b that the supports allow.
//! They carry no strain (M = Q = 0), so their frequency is 0; a free–free
//! beam has two, and the modal model must carry them.

use crate::model::{Beam, Support};

/// (a, b) of each rigid motion y = a + b·x, θ = b allowed by the supports
/// and the springs to the ground of a beam, as an orthonormal basis of the
/// null space of their constraints (mass-orthonormalised later).
pub fn rigid_body_motions(beam: &Beam) -> Vec<[f64; 2]> {
    let (supports, length_m) = (beam.supports, beam.length_m());
    // Each held component at an end is one linear constraint on (a, b).
    let mut rows: Vec<[f64; 2]> = Vec::new();
    let mut constrain = |support: Support, x: f64| {
        let [holds_y, holds_theta] = support.holds_displacements();
        if holds_y {
            rows.push([1.0, x]);
        }
        if holds_theta {
            rows.push([0.0, 1.0]);
        }
    };
    constrain(supports.left, 0.0);
    constrain(supports.right, length_m);
    for s in &beam.intermediate_supports {
        let [y, theta] = s.hold.holds();
        if y {
            rows.push([1.0, s.x_m]);
        }
        if theta {
            rows.push([0.0, 1.0]);
        }
    }
    // A spring to the ground holds what it is attached to as a support does.
    for a in &beam.attachments {
        if a.stiffness_n_per_m > 0.0 {
            rows.push([1.0, a.x_m]);
        }
        if a.rotational_stiffness_n_m_per_rad > 0.0 {
            rows.push([0.0, 1.0]);
        }
    }
    match rank(&rows) {
        0 => vec![[1.0, 0.0], [0.0, 1.0]],
        1 => {
            let r = rows
                .iter()
                .find(|r| r[0] != 0.0 || r[1] != 0.0)
                .copied()
                .unwrap_or([1.0, 0.0]);
            let norm = r[0].hypot(r[1]);
            vec![[-r[1] / norm, r[0] / norm]]
        }
        _ => Vec::new(),
    }
}

pub fn rigid_body_mode_count(beam: &Beam) -> usize {
    rigid_body_motions(beam).len()
}

fn rank(rows: &[[f64; 2]]) -> usize {
    let nonzero: Vec<&[f64; 2]> = rows.iter().filter(|r| r[0] != 0.0 || r[1] != 0.0).collect();
    match nonzero.as_slice() {
        [] => 0,
        [first, rest @ ..] => {
            if rest
                .iter()
                .any(|r| first[0] * r[1] - first[1] * r[0] != 0.0)
            {
                2
            } else {
                1
            }
        }
    }
}
