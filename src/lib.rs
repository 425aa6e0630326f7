//! # feint
//!
//! Multi-objective deception in the game of guarding several territories: a reproduction
//! of *Learning multi-objective deception in a two-player differential game using
//! reinforcement learning and multi-objective genetic algorithm*, with a WebAssembly
//! playground.
//!
//! Modules (reading order: rng, game, fuzzy, policy, learn, belief, optimal, deception,
//! moo, experiment; see `ARCHITECTURE.md`). Everything but [`web`] is the pure core: deterministic, seeded,
//! no I/O, no platform crate (see `ARCHITECTURE.md`).

pub mod belief;
pub mod deception;
pub mod experiment;
pub mod format;
pub mod fuzzy;
pub mod game;
pub mod learn;
pub mod moo;
pub mod optimal;
pub mod policy;
pub mod rng;
// The playground's URL-hash view state.
pub mod viewstate;

#[cfg(target_arch = "wasm32")]
pub mod web;

pub use fuzzy::{Firing, Grid, Partition};
pub use game::{
    Action, Game, Observation, Outcome, Point, Pose, RewardWeights, Speeds, Start, Step,
};
pub use optimal::{Boundary, BoundaryModel, Solution};
pub use policy::{FuzzyController, GreedyDefender, GreedyInvader, Steer};
pub use rng::{rng_from_seed, Rng};
