//! The fields at any point of the finite-element model, for the probes and
//! the envelope: the shape functions of the element that holds the point.

use super::model::FemBeam;
use crate::dynamics::{FieldWeight, PointFields};

impl PointFields for FemBeam {
    fn length_m(&self) -> f64 {
        self.length_m
    }

    fn steps_m(&self) -> Vec<f64> {
        self.elements
            .windows(2)
            .filter(|pair| pair[0].segment != pair[1].segment)
            .map(|pair| pair[1].x_start_m)
            .collect()
    }

    fn weights_at(&self, x_m: f64) -> Vec<FieldWeight> {
        let x = x_m.clamp(0.0, self.length_m);
        let placed = &self.elements[self.element_at(x)];
        let e = &placed.element;
        let local = (x - placed.x_start_m).clamp(0.0, e.length_m);
        let (w, r, m, q) = (
            e.deflection(local),
            e.rotation(local),
            e.moment(local),
            e.shear(),
        );
        (0..4)
            .filter_map(|k| {
                placed.dofs[k].map(|coordinate| FieldWeight {
                    coordinate,
                    deflection: w[k],
                    rotation: r[k],
                    moment: m[k],
                    shear: q[k],
                })
            })
            .collect()
    }
}
