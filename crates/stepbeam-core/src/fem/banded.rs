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

    /// Adds v to `A[i][j]` (and so to `A[j][i]`); entries outside the band are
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
        let (n, b) = (self.size, self.half_bandwidth);
        let w = b + 1;
        let (x, y) = (&x[..n], &mut y[..n]);
        y.iter_mut().for_each(|v| *v = 0.0);
        for (i, row) in self.band.chunks_exact(w).enumerate().take(n) {
            // Row i's band: A[i][i], A[i][i − 1], …; each off-diagonal
            // entry acts on both sides of the diagonal.
            let xi = x[i];
            let mut yi = y[i] + row[0] * xi;
            for k in 1..=b.min(i) {
                let a = row[k];
                yi += a * x[i - k];
                y[i - k] += a * xi;
            }
            y[i] = yi;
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
    /// 1/L[i][i]: the substitutions multiply, where a division on their
    /// chain of dependent rows would stall each one.
    inverse_diagonal: Vec<f64>,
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
        let inverse_diagonal = (0..n).map(|i| 1.0 / l[i * w]).collect();
        Some(BandedCholesky {
            size: n,
            half_bandwidth: b,
            band: l,
            inverse_diagonal,
        })
    }

    /// x ← A⁻¹ x and z ← A⁻¹ z in one pass over the factor: the two
    /// substitutions' chains interleave, each step's rows loaded once.
    pub fn solve_two_in_place(&self, x: &mut [f64], z: &mut [f64]) {
        let (n, b) = (self.size, self.half_bandwidth);
        let w = b + 1;
        let (x, z) = (&mut x[..n], &mut z[..n]);
        let (band, inverse) = (&self.band[..n * w], &self.inverse_diagonal[..n]);
        for i in 0..n {
            let row = &band[i * w..(i + 1) * w];
            let (mut sx, mut sz) = (x[i], z[i]);
            for k in 1..=b.min(i) {
                sx -= row[k] * x[i - k];
                sz -= row[k] * z[i - k];
            }
            x[i] = sx * inverse[i];
            z[i] = sz * inverse[i];
        }
        for i in (0..n).rev() {
            let (xi, zi) = (x[i] * inverse[i], z[i] * inverse[i]);
            x[i] = xi;
            z[i] = zi;
            let row = &band[i * w..(i + 1) * w];
            for k in 1..=b.min(i) {
                x[i - k] -= row[k] * xi;
                z[i - k] -= row[k] * zi;
            }
        }
    }

    /// x ← A⁻¹ x.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let (n, b) = (self.size, self.half_bandwidth);
        let w = b + 1;
        let x = &mut x[..n];
        let (band, inverse) = (&self.band[..n * w], &self.inverse_diagonal[..n]);
        // L y = x: row i of L against the solved entries before it.
        for i in 0..n {
            let row = &band[i * w..(i + 1) * w];
            let mut sum = x[i];
            for k in 1..=b.min(i) {
                sum -= row[k] * x[i - k];
            }
            x[i] = sum * inverse[i];
        }
        // Lᵀ x = y: column i of L below the diagonal, row by row. The
        // solved entry x[i] is spread to the rows above it at once, so
        // that each row's sum is ready when its turn comes.
        for i in (0..n).rev() {
            let xi = x[i] * inverse[i];
            x[i] = xi;
            let row = &band[i * w..(i + 1) * w];
            for k in 1..=b.min(i) {
                x[i - k] -= row[k] * xi;
            }
        }
    }
}
