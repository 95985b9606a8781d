//! Symmetric banded matrices and their Cholesky factor: a beam's stiffness
//! and mass couple each node only to its neighbours (half-bandwidth 3 with
//! two degrees of freedom per node), so a solve costs O(n), not O(n³).

use nalgebra::DMatrix;

/// A symmetric matrix stored by its lower band: `band[i][k]` = A[i][i − k].
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricBanded {
    pub size: usize,
    pub half_bandwidth: usize,
    band: Vec<f64>,
}

impl SymmetricBanded {
    pub fn zeros(size: usize, half_bandwidth: usize) -> SymmetricBanded {
        SymmetricBanded {
            size,
            half_bandwidth,
            band: vec![0.0; size * (half_bandwidth + 1)],
        }
    }

    fn index(&self, i: usize, j: usize) -> Option<usize> {
        let (row, col) = if i >= j { (i, j) } else { (j, i) };
        (row - col <= self.half_bandwidth).then(|| row * (self.half_bandwidth + 1) + (row - col))
    }

    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.index(i, j).map_or(0.0, |k| self.band[k])
    }

    /// Adds v to A[i][j] (and so to A[j][i]); entries outside the band are
    /// ignored (there are none in an assembled beam).
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        if let Some(k) = self.index(i, j) {
            self.band[k] += v;
        }
    }

    /// self + c·other, both of the same shape.
    pub fn plus_scaled(&self, c: f64, other: &SymmetricBanded) -> SymmetricBanded {
        let mut out = self.clone();
        for (a, b) in out.band.iter_mut().zip(&other.band) {
            *a += c * b;
        }
        out
    }

    /// D A D for D = diag(d): the same pencil in the coordinates x = D x′.
    pub fn scaled(&self, d: &[f64]) -> SymmetricBanded {
        let mut out = self.clone();
        let w = self.half_bandwidth + 1;
        for i in 0..self.size {
            for k in 0..=self.half_bandwidth.min(i) {
                out.band[i * w + k] *= d[i] * d[i - k];
            }
        }
        out
    }

    /// y = A x.
    pub fn multiply(&self, x: &[f64], y: &mut [f64]) {
        let b = self.half_bandwidth;
        y.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..self.size {
            for k in 0..=b.min(i) {
                let a = self.band[i * (b + 1) + k];
                let j = i - k;
                y[i] += a * x[j];
                if k > 0 {
                    y[j] += a * x[i];
                }
            }
        }
    }

    pub fn to_dense(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.size, self.size, |i, j| self.get(i, j))
    }
}

/// L of A = L Lᵀ, banded like A.
#[derive(Debug, Clone, PartialEq)]
pub struct BandedCholesky {
    size: usize,
    half_bandwidth: usize,
    band: Vec<f64>,
}

impl BandedCholesky {
    /// `None` when A is not positive definite.
    pub fn factor(a: &SymmetricBanded) -> Option<BandedCholesky> {
        let (n, b) = (a.size, a.half_bandwidth);
        let w = b + 1;
        let mut l = vec![0.0; n * w];
        for i in 0..n {
            for k in (0..=b.min(i)).rev() {
                let j = i - k;
                // L[i][j] = (A[i][j] − Σ_{p<j} L[i][p] L[j][p]) / L[j][j]
                let mut sum = a.band[i * w + k];
                let first = i.saturating_sub(b);
                for p in first..j {
                    sum -= l[i * w + (i - p)] * l[j * w + (j - p)];
                }
                if k == 0 {
                    if !sum.is_finite() || sum <= 0.0 {
                        return None;
                    }
                    l[i * w] = sum.sqrt();
                } else {
                    l[i * w + k] = sum / l[j * w];
                }
            }
        }
        Some(BandedCholesky {
            size: n,
            half_bandwidth: b,
            band: l,
        })
    }

    /// x ← A⁻¹ x.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let (n, b) = (self.size, self.half_bandwidth);
        let w = b + 1;
        for i in 0..n {
            let mut sum = x[i];
            for k in 1..=b.min(i) {
                sum -= self.band[i * w + k] * x[i - k];
            }
            x[i] = sum / self.band[i * w];
        }
        for i in (0..n).rev() {
            let mut sum = x[i];
            for k in 1..=b.min(n - 1 - i) {
                sum -= self.band[(i + k) * w + k] * x[i + k];
            }
            x[i] = sum / self.band[i * w];
        }
    }
}
