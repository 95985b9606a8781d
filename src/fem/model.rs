//! The assembled finite-element beam: elements along each segment, two
//! degrees of freedom (w, θ) per node, the supports' held ones removed.

use super::banded::SymmetricBanded;
use super::element::Element;
use crate::modal::FieldEquations;
use crate::model::{Beam, BeamTheory, Supports};

/// Elements per segment when nothing else is asked.
pub const DEFAULT_ELEMENTS_PER_SEGMENT: usize = 20;

/// The most elements a model may have.
pub const MAX_ELEMENTS: usize = 20_000;

/// An element in place.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedElement {
    pub element: Element,
    pub x_start_m: f64,
    pub segment: usize,
    /// The reduced degree of freedom of each of [w₁, θ₁, w₂, θ₂], if free.
    pub dofs: [Option<usize>; 4],
}

#[derive(Debug, Clone, PartialEq)]
pub struct FemBeam {
    pub theory: BeamTheory,
    pub supports: Supports,
    pub length_m: f64,
    pub elements: Vec<PlacedElement>,
    /// Free degrees of freedom.
    pub size: usize,
    pub stiffness: SymmetricBanded,
    pub mass: SymmetricBanded,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FemError {
    #[error("the model needs at least one element per segment")]
    NoElements,
    #[error("{0} elements are more than the limit of {MAX_ELEMENTS}")]
    TooManyElements(usize),
    #[error("{requested} modes asked of a model with {available} degrees of freedom")]
    TooFewDegreesOfFreedom { requested: usize, available: usize },
    #[error("the mass matrix is not positive definite")]
    SingularMass,
    #[error(transparent)]
    Transit(#[from] crate::dynamics::TransitError),
}

impl FemBeam {
    pub fn new(
        beam: &Beam,
        theory: BeamTheory,
        elements_per_segment: usize,
    ) -> Result<FemBeam, FemError> {
        if elements_per_segment == 0 {
            return Err(FemError::NoElements);
        }
        let count = elements_per_segment * beam.segments.len();
        if count > MAX_ELEMENTS {
            return Err(FemError::TooManyElements(count));
        }
        // Global dof 2j is w at node j, 2j + 1 its θ; held ones get no number.
        let nodes = count + 1;
        let [left_w, left_theta] = beam.supports.left.holds_displacements();
        let [right_w, right_theta] = beam.supports.right.holds_displacements();
        let held = |dof: usize| match dof {
            0 => left_w,
            1 => left_theta,
            d if d == 2 * nodes - 2 => right_w,
            d if d == 2 * nodes - 1 => right_theta,
            _ => false,
        };
        let mut reduced = vec![None; 2 * nodes];
        let mut size = 0;
        for (dof, slot) in reduced.iter_mut().enumerate() {
            if !held(dof) {
                *slot = Some(size);
                size += 1;
            }
        }

        let mut elements = Vec::with_capacity(count);
        let mut x = 0.0;
        for (si, segment) in beam.segments.iter().enumerate() {
            let eq = FieldEquations::new(&segment.section(), theory);
            let length = segment.length_m / elements_per_segment as f64;
            let element = Element::new(&eq, length);
            for k in 0..elements_per_segment {
                let node = elements.len();
                let dofs = [0, 1, 2, 3].map(|d| reduced[2 * node + d]);
                elements.push(PlacedElement {
                    element: element.clone(),
                    x_start_m: x + k as f64 * length,
                    segment: si,
                    dofs,
                });
            }
            x += segment.length_m;
        }

        let mut stiffness = SymmetricBanded::zeros(size, 3);
        let mut mass = SymmetricBanded::zeros(size, 3);
        for e in &elements {
            for (a, da) in e.dofs.iter().enumerate() {
                for (b, db) in e.dofs.iter().enumerate().take(a + 1) {
                    if let (Some(i), Some(j)) = (da, db) {
                        stiffness.add(*i, *j, e.element.stiffness[(a, b)]);
                        mass.add(*i, *j, e.element.mass[(a, b)]);
                    }
                }
            }
        }
        Ok(FemBeam {
            theory,
            supports: beam.supports,
            length_m: x,
            elements,
            size,
            stiffness,
            mass,
        })
    }

    /// The element holding x (on a node: the one on its right; x = L: the last).
    pub fn element_at(&self, x_m: f64) -> usize {
        let h = self.elements[0].element.length_m;
        // Elements differ in length from segment to segment: search.
        let guess = ((x_m / h) as usize).min(self.elements.len() - 1);
        let mut e = guess;
        while e > 0 && self.elements[e].x_start_m > x_m {
            e -= 1;
        }
        while e + 1 < self.elements.len() && self.elements[e + 1].x_start_m <= x_m {
            e += 1;
        }
        e
    }

    /// x of every interior node, where the fields of neighbouring elements differ.
    pub fn nodes_m(&self) -> Vec<f64> {
        self.elements[1..].iter().map(|e| e.x_start_m).collect()
    }
}
