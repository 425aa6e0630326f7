//! The ZDT problems 1–3 (Zitzler, Deb & Thiele 2000): two objectives, `n` real variables
//! in `[0, 1]` (30 in the standard form).
//!
//! ## References
//! - E. Zitzler, K. Deb, L. Thiele, "Comparison of multiobjective evolutionary algorithms:
//!   empirical results", Evolutionary Computation 8(2), 173–195, 2000.

use serde::{Deserialize, Serialize};

use crate::moo::problem::{Problem, Space};

/// Which ZDT problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ZdtKind {
    /// Convex front `f2 = 1 - sqrt(f1)`.
    Zdt1,
    /// Concave front `f2 = 1 - f1^2`.
    Zdt2,
    /// Disconnected front `f2 = 1 - sqrt(f1) - f1 sin(10 pi f1)`.
    Zdt3,
}

/// A ZDT problem with `n_var` variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Zdt {
    /// Which problem.
    pub kind: ZdtKind,
    /// Number of variables (`>= 2`).
    pub n_var: usize,
}

impl Zdt {
    /// ZDT1 with 30 variables.
    pub fn zdt1() -> Self {
        Zdt {
            kind: ZdtKind::Zdt1,
            n_var: 30,
        }
    }

    /// ZDT2 with 30 variables.
    pub fn zdt2() -> Self {
        Zdt {
            kind: ZdtKind::Zdt2,
            n_var: 30,
        }
    }

    /// ZDT3 with 30 variables.
    pub fn zdt3() -> Self {
        Zdt {
            kind: ZdtKind::Zdt3,
            n_var: 30,
        }
    }
}

impl Problem for Zdt {
    type Gene = f64;

    fn space(&self) -> Space<f64> {
        // Infallible for n_var >= 1; a zero-variable ZDT degenerates to one variable.
        Space::uniform(self.n_var.max(1), 0.0, 1.0)
            .unwrap_or_else(|_| unreachable!("finite ordered bounds"))
    }

    fn n_obj(&self) -> usize {
        2
    }

    fn evaluate(&self, x: &[f64], f: &mut [f64]) {
        let f1 = x[0];
        let rest = &x[1..];
        let g = if rest.is_empty() {
            1.0
        } else {
            1.0 + 9.0 * rest.iter().sum::<f64>() / rest.len() as f64
        };
        let r = f1 / g;
        let h = match self.kind {
            ZdtKind::Zdt1 => 1.0 - r.sqrt(),
            ZdtKind::Zdt2 => 1.0 - r * r,
            ZdtKind::Zdt3 => 1.0 - r.sqrt() - r * libm::sin(10.0 * std::f64::consts::PI * f1),
        };
        f[0] = f1;
        f[1] = g * h;
    }
}
