//! The defender's belief about the invader's true goal (its higher-level policy,
//! docs/MODEL.md, "Belief" and "Defenders").
//!
//! Belief models sit behind [`Belief`]; a [`Defender`] names one model and its
//! parameters (`NAME[:k=v,...]`, parsed in one place, [`Defender::parse`]) and makes its
//! state for a game ([`Defender::model`]):
//!
//! | name | model | parameters |
//! |---|---|---|
//! | `distance-decrease` | [`DistanceDecrease`], eq. 13, the paper's and the default | — |
//! | `smoothed` | [`Smoothed`], eq. 13 on exponentially weighted distance changes | `tau` (s) |
//! | `bayes` | [`Bayes`], inverse planning: a posterior over the goals | `kappa` |
//! | `guard` | [`Guard`], no inference: the goal the defender is closest to losing | — |
//!
//! One file per model: `distance.rs`, `smoothed.rs`, `bayes.rs` and `guard.rs` (race
//! margins from the optimal strategy's dominance boundary, [`crate::optimal`]); `spec.rs`
//! holds [`Defender`], the one parser of `NAME[:k=v,...]` and its canonical string.

mod bayes;
mod distance;
mod guard;
mod smoothed;
mod spec;

pub use bayes::Bayes;
pub use distance::DistanceDecrease;
pub use guard::Guard;
pub use smoothed::Smoothed;
pub use spec::Defender;

use crate::game::{dist, Point};

/// The largest number of goals a belief model tracks without allocating.
pub use crate::game::MAX_GOALS;

/// What a belief model sees after a step: both positions, the goals (at most
/// [`MAX_GOALS`] are weighed) and the invader's distance to each.
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a> {
    pub invader: Point,
    pub defender: Point,
    pub goals: &'a [Point],
    n: usize,
    dist: [f64; MAX_GOALS],
}

impl<'a> Scene<'a> {
    /// The scene, measuring the invader's distances to the goals.
    pub fn new(invader: Point, defender: Point, goals: &'a [Point]) -> Self {
        let n = goals.len().min(MAX_GOALS);
        let mut d = [0.0; MAX_GOALS];
        for j in 0..n {
            d[j] = dist(&invader, &goals[j]);
        }
        Scene {
            invader,
            defender,
            goals,
            n,
            dist: d,
        }
    }

    /// The scene with the invader's goal distances measured already (the game's
    /// `Distances`, the same numbers [`Scene::new`] computes).
    pub fn measured(invader: Point, defender: Point, goals: &'a [Point], d: &[f64]) -> Self {
        let n = goals.len().min(d.len()).min(MAX_GOALS);
        let mut m = [0.0; MAX_GOALS];
        m[..n].copy_from_slice(&d[..n]);
        Scene {
            invader,
            defender,
            goals,
            n,
            dist: m,
        }
    }

    /// The invader's distance to each weighed goal.
    #[inline]
    pub fn distances(&self) -> &[f64] {
        &self.dist[..self.n]
    }
}

/// A belief model: which goal (0-based) the defender thinks the invader is heading for.
pub trait Belief {
    /// The belief at the first step, from the start positions.
    fn reset(&mut self, s: &Scene) -> usize;
    /// The belief after both cars moved in the last step.
    fn update(&mut self, s: &Scene) -> usize;
    /// The current belief.
    fn current(&self) -> usize;
}

/// Index of the smallest value; the first one wins ties.
#[inline]
fn argmin(v: &[f64]) -> usize {
    let mut best = 0;
    for j in 1..v.len() {
        if v[j] < v[best] {
            best = j;
        }
    }
    best
}

/// The state of one defender's belief model in one game.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    DistanceDecrease(DistanceDecrease),
    Smoothed(Smoothed),
    Bayes(Bayes),
    Guard(Guard),
}

impl Model {
    /// The posterior over the goals, for a model that keeps one ([`Bayes`]).
    pub fn posterior(&self) -> Option<&[f64]> {
        match self {
            Model::Bayes(b) => Some(b.posterior()),
            _ => None,
        }
    }
}

impl Belief for Model {
    fn reset(&mut self, s: &Scene) -> usize {
        match self {
            Model::DistanceDecrease(b) => b.reset(s),
            Model::Smoothed(b) => b.reset(s),
            Model::Bayes(b) => b.reset(s),
            Model::Guard(b) => b.reset(s),
        }
    }

    #[inline]
    fn update(&mut self, s: &Scene) -> usize {
        match self {
            Model::DistanceDecrease(b) => b.update_distances(s.distances()),
            Model::Smoothed(b) => b.update(s),
            Model::Bayes(b) => b.update(s),
            Model::Guard(b) => b.update(s),
        }
    }

    fn current(&self) -> usize {
        match self {
            Model::DistanceDecrease(b) => b.current(),
            Model::Smoothed(b) => b.current(),
            Model::Bayes(b) => b.current(),
            Model::Guard(b) => b.current(),
        }
    }
}
