//! DTLZ2 (Deb, Thiele, Laumanns & Zitzler 2002): `M` objectives, `n` real variables in
//! `[0, 1]` (3 objectives and 12 variables in the standard form); the front is the part
//! of the unit sphere in the positive orthant.
//!
//! ## References
//! - K. Deb, L. Thiele, M. Laumanns, E. Zitzler, "Scalable multi-objective optimization
//!   test problems", CEC 2002, 825–830.

use serde::{Deserialize, Serialize};

use crate::moo::problem::{Problem, Space};

/// DTLZ2 with `n_var` variables and `n_obj` objectives (`n_var >= n_obj >= 2`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Dtlz2 {
    /// Number of variables.
    pub n_var: usize,
    /// Number of objectives.
    pub n_obj: usize,
}

impl Dtlz2 {
    /// DTLZ2 with 3 objectives and 12 variables (k = 10).
    pub fn standard() -> Self {
        Dtlz2 {
            n_var: 12,
            n_obj: 3,
        }
    }

    /// DTLZ2 with the given sizes; needs `n_var >= n_obj >= 2`.
    pub fn new(n_var: usize, n_obj: usize) -> Result<Self, String> {
        if n_obj < 2 || n_var < n_obj {
            return Err(format!(
                "Dtlz2: needs n_var >= n_obj >= 2, got n_var {n_var}, n_obj {n_obj}"
            ));
        }
        Ok(Dtlz2 { n_var, n_obj })
    }
}

impl Problem for Dtlz2 {
    type Gene = f64;

    fn space(&self) -> Space<f64> {
        Space::uniform(self.n_var.max(1), 0.0, 1.0)
            .unwrap_or_else(|_| unreachable!("finite ordered bounds"))
    }

    fn n_obj(&self) -> usize {
        self.n_obj
    }

    fn evaluate(&self, x: &[f64], f: &mut [f64]) {
        let m = self.n_obj;
        let g: f64 = x[m - 1..].iter().map(|v| (v - 0.5) * (v - 0.5)).sum();
        let half_pi = std::f64::consts::FRAC_PI_2;
        for (i, fi) in f.iter_mut().enumerate().take(m) {
            // f_i = (1 + g) * prod_{j < m-1-i} cos(x_j pi/2) * (sin(x_{m-1-i} pi/2) if i > 0)
            let mut v = 1.0 + g;
            for xj in &x[..m - 1 - i] {
                v *= libm::cos(xj * half_pi);
            }
            if i > 0 {
                v *= libm::sin(x[m - 1 - i] * half_pi);
            }
            *fi = v;
        }
    }
}
