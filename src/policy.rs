//! Lower-level steering policies: the fuzzy LLP controller and the greedy baselines.
//!
//! A [`Steer`] maps one agent's four LLP inputs (eq. 11, see [`crate::game::Observation`])
//! to a steering angle. The fuzzy controller is the trained actor of FACL; the greedy
//! baselines are what the page and the tests use before trained rule bases exist, and stay
//! useful as baselines afterwards.

use std::f64::consts::PI;

use crate::fuzzy::{ConstGrid4, Firing, Grid};
use crate::game::{clip_steer, MAX_DIST};

/// Number of triangles per LLP input (docs/MODEL.md, "Fuzzy inference": K = 5, 625 rules).
pub const LLP_K: u32 = 5;
/// Number of LLP rules.
pub const LLP_RULES: usize = 625;

/// The LLP's input partition: `[d_ID, d_G, alpha, beta]` with distances in
/// `[0, 50 sqrt 2]` and angles in `[-pi, pi]`, five triangles each.
const LLP_GRID: ConstGrid4 = ConstGrid4::uniform(
    [(0.0, MAX_DIST), (0.0, MAX_DIST), (-PI, PI), (-PI, PI)],
    LLP_K,
);

/// The LLP's rule grid ([`LLP_GRID`]).
pub fn llp_grid() -> Grid {
    Grid::of(LLP_GRID)
}

/// Something that steers one car from its LLP inputs.
pub trait Steer {
    fn steer(&self, features: &[f64; 4]) -> f64;
}

/// Steer straight at the current goal: `theta = clip(beta)`.
#[derive(Clone, Copy, Debug, Default)]
pub struct GreedyInvader;

impl Steer for GreedyInvader {
    fn steer(&self, f: &[f64; 4]) -> f64 {
        clip_steer(f[3])
    }
}

/// Steer straight at the invader (`clip(alpha)`) or, with `toward_goal`, at the believed goal.
#[derive(Clone, Copy, Debug, Default)]
pub struct GreedyDefender {
    pub toward_goal: bool,
}

impl Steer for GreedyDefender {
    fn steer(&self, f: &[f64; 4]) -> f64 {
        clip_steer(if self.toward_goal { f[3] } else { f[2] })
    }
}

/// A 625-rule zero-order Takagi–Sugeno steering controller (the actor of FACL).
#[derive(Clone, Debug, PartialEq)]
pub struct FuzzyController {
    pub grid: Grid,
    pub weights: Vec<f64>,
}

impl FuzzyController {
    /// A controller over [`llp_grid`] with the given consequents (must be 625 of them).
    pub fn new(weights: Vec<f64>) -> Result<Self, String> {
        let grid = llp_grid();
        if weights.len() != grid.rule_count() {
            return Err(format!(
                "FuzzyController: expected {} consequents, got {}",
                grid.rule_count(),
                weights.len()
            ));
        }
        Ok(FuzzyController { grid, weights })
    }

    /// A controller over [`llp_grid`] with one consequent per rule: it cannot fail.
    pub fn of(weights: [f64; LLP_RULES]) -> Self {
        FuzzyController {
            grid: llp_grid(),
            weights: weights.to_vec(),
        }
    }

    /// The unclipped output and the rules that fired.
    #[inline]
    pub fn eval(&self, f: &[f64; 4]) -> (f64, Firing) {
        self.grid.eval(&self.weights, f)
    }
}

impl Steer for FuzzyController {
    #[inline]
    fn steer(&self, f: &[f64; 4]) -> f64 {
        clip_steer(self.grid.dot4(&self.weights, f))
    }
}
