//! The plain run: where nothing couples the load to the beam's motion
//! (gravity only, no spring), steps taken in runs of the beam's own system.

use super::{MovingMass, Phase, PlainStep, RUN_STEPS};
use crate::dynamics::basis::{LoadBasis, PlannedStep};
use crate::dynamics::newmark::StepConstants;

impl<B: LoadBasis> MovingMass<B> {
    /// Whether [`Self::run_plain`] runs now: the single point mass on the
    /// beam, away from a landing, on a basis that runs it.
    pub fn runs_plain(&self) -> bool {
        !self.general
            && self.side.is_none()
            && self.basis.runs_point_mass()
            && self.phases.contains(&Phase::On)
    }

    /// Plain steps to each of `times_s` (at most `RUN_STEPS`, between two
    /// landings, every one of the constants `step`), in one call to the
    /// basis ([`LoadBasis::point_mass_run`]) where the single point mass is
    /// on the beam and the basis runs it: each step's readings into
    /// `steps`, its q and q̇ into `record` (n each). The same calls, in the
    /// same order, as stepping to each time and reading
    /// [`Self::after_step`] and [`Self::muzzle`]: the same numbers. `false`,
    /// with nothing done, where there is no such run.
    pub fn run_plain(
        &mut self,
        times_s: &[f64],
        step: &StepConstants,
        (q, v, a): (&mut [f64], &mut [f64], &mut [f64]),
        record: (&mut [f64], &mut [f64]),
        steps: &mut [PlainStep],
    ) -> bool {
        if !(self.runs_plain() && times_s.len() <= RUN_STEPS) {
            return false;
        }
        let (mut plan, mut kinematics_at) = (
            std::mem::take(&mut self.plan),
            std::mem::take(&mut self.plan_at),
        );
        plan.clear();
        kinematics_at.clear();
        for &t in times_s {
            let s = self.load.motion.position_m(t);
            let at = self.load_at(t, s);
            plan.push(PlannedStep {
                position_m: s,
                point: self.point_mass_terms(&at, step.a0, step.a1),
            });
            kinematics_at.push(at);
        }
        let n = self.basis.dimension();
        let kinematics = self.load.kinematics;
        let ran = self.basis.point_mass_run(
            step,
            kinematics,
            &plan,
            (&mut q[..n], &mut v[..n], &mut a[..n]),
            record,
            &mut self.readings,
        );
        // The rows are the last step's now (or, had the basis refused
        // midway, nobody's): located afresh unless they are known.
        self.located_for = None;
        if ran && let (Some(&t_last), Some(&at_last)) = (times_s.last(), kinematics_at.last()) {
            self.located_for = Some((t_last, None, self.generation));
            self.located_at = at_last;
            for ((at, reading), out) in kinematics_at.iter().zip(&self.readings).zip(steps) {
                let (force_n, load_norm, energy) = self.point_mass_readout(at, &reading.measures);
                *out = PlainStep {
                    force_n,
                    load_norm,
                    energy,
                    muzzle: reading.muzzle,
                };
            }
        }
        (self.plan, self.plan_at) = (plan, kinematics_at);
        ran
    }
}
