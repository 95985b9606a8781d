//! Newmark-β time integration of M(t)q̈ + C(t)q̇ + K(t)q = F(t), with matrices
//! that change with time (docs/theory.md §3). The system solves its own effective
//! equations, so the modal model can use its rank-one structure and a finite
//! element model its sparsity.

/// β and γ of the Newmark family (β = 1/4, γ = 1/2: the average acceleration rule).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewmarkParameters {
    pub beta: f64,
    pub gamma: f64,
}

impl NewmarkParameters {
    /// 2β ≥ γ ≥ ½: stable for every time step (Hughes, *The Finite Element
    /// Method*, §9.1).
    pub fn is_unconditionally_stable(&self) -> bool {
        self.gamma >= 0.5 && 2.0 * self.beta >= self.gamma
    }

    /// The largest Ω = ωΔt at which the scheme is stable for a mode of
    /// damping ratio ζ (infinite where it is unconditionally stable):
    /// Ω_crit = [ζ(γ − ½) + √(γ/2 − β + ζ²(γ − ½)²)] / (γ/2 − β).
    /// The ζ = 0 value bounds the others from below.
    pub fn stability_limit(&self, damping_ratio: f64) -> f64 {
        if self.is_unconditionally_stable() {
            return f64::INFINITY;
        }
        let (beta, gamma, zeta) = (self.beta, self.gamma, damping_ratio.max(0.0));
        let excess = 0.5 * gamma - beta;
        let shift = zeta * (gamma - 0.5);
        (shift + (excess + shift * shift).sqrt()) / excess
    }
}

impl Default for NewmarkParameters {
    fn default() -> Self {
        NewmarkParameters {
            beta: 0.25,
            gamma: 0.5,
        }
    }
}

/// A second-order system that Newmark can step.
pub trait SecondOrderSystem {
    fn dimension(&self) -> usize;

    /// a = M(t)⁻¹ (F(t) − C(t)v − K(t)q).
    fn acceleration(&mut self, t_s: f64, q: &[f64], v: &[f64], a: &mut [f64]);

    /// Solves (K + c_m M + c_c C)(t) x = F(t) + M(t) w_m + C(t) w_c.
    fn solve_effective(
        &mut self,
        t_s: f64,
        c_m: f64,
        c_c: f64,
        w_m: &[f64],
        w_c: &[f64],
        x: &mut [f64],
    );
}

/// Displacement, velocity and acceleration at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct NewmarkState {
    pub t_s: f64,
    pub q: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
}

impl NewmarkState {
    /// At rest at `t_s`, with the acceleration the system gives there.
    pub fn at_rest(system: &mut impl SecondOrderSystem, t_s: f64) -> NewmarkState {
        let n = system.dimension();
        let mut state = NewmarkState {
            t_s,
            q: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
        };
        state.recompute_acceleration(system);
        state
    }

    /// Re-evaluates a from the equations of motion, e.g. after the load has
    /// left the beam and the force has jumped.
    pub fn recompute_acceleration(&mut self, system: &mut impl SecondOrderSystem) {
        system.acceleration(self.t_s, &self.q, &self.v, &mut self.a);
    }
}

/// The Newmark stepper, with its scratch vectors.
#[derive(Debug, Clone)]
pub struct Newmark {
    pub parameters: NewmarkParameters,
    w_m: Vec<f64>,
    w_c: Vec<f64>,
    q_next: Vec<f64>,
    /// The integration constants of the last step length used.
    constants: Constants,
}

/// a₀…a₅ of the Newmark update for one step length.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Constants {
    dt: f64,
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
}

impl Constants {
    fn new(NewmarkParameters { beta, gamma }: NewmarkParameters, dt: f64) -> Constants {
        Constants {
            dt,
            a0: 1.0 / (beta * dt * dt),
            a1: gamma / (beta * dt),
            a2: 1.0 / (beta * dt),
            a3: 0.5 / beta - 1.0,
            a4: gamma / beta - 1.0,
            a5: 0.5 * dt * (gamma / beta - 2.0),
        }
    }
}

impl Newmark {
    pub fn new(parameters: NewmarkParameters, dimension: usize) -> Newmark {
        Newmark {
            parameters,
            w_m: vec![0.0; dimension],
            w_c: vec![0.0; dimension],
            q_next: vec![0.0; dimension],
            constants: Constants::new(parameters, f64::NAN),
        }
    }

    /// Advances `state` to `t_next_s` (any step length: the last step of a
    /// transit is shortened to land on the exit).
    pub fn step(
        &mut self,
        system: &mut impl SecondOrderSystem,
        state: &mut NewmarkState,
        t_next_s: f64,
    ) {
        // Steps of one length on a grid of times kΔt differ in their last
        // bits; they keep the constants (and the system its factorisation)
        // of the first, a step 10⁻¹² longer or shorter.
        let dt = t_next_s - state.t_s;
        if !((self.constants.dt - dt).abs() <= 1e-12 * dt) {
            self.constants = Constants::new(self.parameters, dt);
        }
        let dt = self.constants.dt;
        let Constants {
            a0,
            a1,
            a2,
            a3,
            a4,
            a5,
            ..
        } = self.constants;
        let gamma = self.parameters.gamma;
        let n = state.q.len();
        let (q, v, a) = (&mut state.q[..n], &mut state.v[..n], &mut state.a[..n]);
        let (w_m, w_c) = (&mut self.w_m[..n], &mut self.w_c[..n]);
        for ((wm, wc), ((&qi, &vi), &ai)) in w_m
            .iter_mut()
            .zip(w_c.iter_mut())
            .zip(q.iter().zip(v.iter()).zip(a.iter()))
        {
            *wm = a0 * qi + a2 * vi + a3 * ai;
            *wc = a1 * qi + a4 * vi + a5 * ai;
        }
        system.solve_effective(t_next_s, a0, a1, w_m, w_c, &mut self.q_next[..n]);
        for (((qi, vi), ai), &q_new) in q
            .iter_mut()
            .zip(v.iter_mut())
            .zip(a.iter_mut())
            .zip(&self.q_next[..n])
        {
            let a_new = a0 * (q_new - *qi) - a2 * *vi - a3 * *ai;
            *vi += dt * ((1.0 - gamma) * *ai + gamma * a_new);
            *ai = a_new;
            *qi = q_new;
        }
        state.t_s = t_next_s;
    }
}
