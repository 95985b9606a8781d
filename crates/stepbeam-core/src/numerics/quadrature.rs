//! Gauss–Legendre rules on [0, h], nodes found by Newton's method on P_n.

use std::f64::consts::PI;
use std::sync::OnceLock;

/// An n-point Gauss–Legendre rule on [−1, 1]; exact for polynomials of degree 2n − 1.
#[derive(Debug, Clone)]
pub struct GaussLegendre {
    pub nodes: Vec<f64>,
    pub weights: Vec<f64>,
}

/// The largest rule kept in the cache.
pub const MAX_POINTS: usize = 64;

impl GaussLegendre {
    /// The n-point rule (1 ≤ n ≤ 64), computed once and cached.
    pub fn get(n: usize) -> &'static GaussLegendre {
        static RULES: OnceLock<Vec<GaussLegendre>> = OnceLock::new();
        let rules = RULES.get_or_init(|| (1..=MAX_POINTS).map(GaussLegendre::compute).collect());
        &rules[n.clamp(1, MAX_POINTS) - 1]
    }

    fn compute(n: usize) -> GaussLegendre {
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            // Tricomi's estimate of the i-th root, then Newton on P_n.
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut derivative = 0.0;
            for _ in 0..100 {
                let (p, dp) = legendre(n, x);
                derivative = dp;
                let dx = p / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre(n, x);
            if dp != 0.0 {
                derivative = dp;
            }
            let w = 2.0 / ((1.0 - x * x) * derivative * derivative);
            nodes[i] = -x;
            nodes[n - 1 - i] = x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        GaussLegendre { nodes, weights }
    }

    /// ∫₀ʰ f(ξ) dξ.
    pub fn integrate(&self, h: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let half = 0.5 * h;
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&t, &w)| w * f(half * (t + 1.0)))
            .sum::<f64>()
            * half
    }

    /// The points and weights of this rule mapped onto [0, h].
    pub fn on_interval(&self, h: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        let half = 0.5 * h;
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(move |(&t, &w)| (half * (t + 1.0), half * w))
    }
}

/// P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let n = n as f64;
    (p1, n * (x * p1 - p0) / (x * x - 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_polynomials_of_degree_2n_minus_1_exactly() {
        for n in 1..=MAX_POINTS {
            let rule = GaussLegendre::get(n);
            let degree = 2 * n - 1;
            let exact = 2.0_f64.powi(degree as i32 + 1) / (degree as f64 + 1.0);
            let got = rule.integrate(2.0, |x| x.powi(degree as i32));
            assert!(
                (got - exact).abs() <= 1e-12 * exact,
                "n = {n}: {got} vs {exact}"
            );
        }
    }
}
