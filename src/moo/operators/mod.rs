//! Variation and selection operators, each a small serialisable part with its
//! parameters; [`crate::moo::Nsga2Config`] composes them.

pub mod crossover;
pub mod mutation;
pub mod selection;

pub use crossover::{Crossover, Sbx, UniformCrossover};
pub use mutation::{InsertionMutation, Mutation, PolynomialMutation, RandomResetting};
pub use selection::{binary_tournament, Contestants, Tournament};

/// Checks that a probability is in `[0, 1]`.
pub(crate) fn check_prob(owner: &str, what: &str, p: f64) -> Result<(), String> {
    if (0.0..=1.0).contains(&p) {
        Ok(())
    } else {
        Err(format!("{owner}: {what} must be in [0, 1], got {p}"))
    }
}

/// Checks that a distribution index is finite and `>= 0`.
pub(crate) fn check_eta(owner: &str, eta: f64) -> Result<(), String> {
    if eta.is_finite() && eta >= 0.0 {
        Ok(())
    } else {
        Err(format!(
            "{owner}: distribution index eta must be finite and >= 0, got {eta}"
        ))
    }
}
