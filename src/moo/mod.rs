//! A generic NSGA-II: problems, non-dominated sorting, crowding distance, variation
//! operators, hypervolume, and standard test problems (docs/MODEL.md, "Evolving the HLP").
//!
//! Code map, in reading order:
//! - [`problem`]: the [`Gene`] types (`u8`, `i32`, `f64`), the decision [`Space`], the
//!   [`Problem`] and [`Evaluator`] traits, and natively [`Parallel`] evaluation;
//! - [`population`]: flat storage of genomes, objectives, ranks, crowding;
//! - [`sort`]: Deb's fast non-dominated sort and the two-objective sweep;
//! - [`crowding`]: crowding distance, total (never NaN);
//! - [`operators`]: crossover, mutation, selection;
//! - [`nsga2`]: the configuration presets and the step-wise / ask–tell optimiser;
//! - [`hypervolume`]: exact hypervolume, and normalised by a box;
//! - [`problems`]: ZDT1–3 and DTLZ2.
//!
//! Architecture Invariant: nothing here does I/O, reads a clock or uses a platform crate;
//! rayon appears only behind `cfg(not(target_arch = "wasm32"))` in [`Parallel`] and [`par_map`].
//!
//! # Example
//! ```
//! use feint::moo::{hypervolume, Nsga2, Nsga2Config, Problem, Space};
//!
//! /// Two objectives over 16 genes in {1, 2, 3}.
//! struct Toy;
//! impl Problem for Toy {
//!     type Gene = u8;
//!     fn space(&self) -> Space<u8> { Space::uniform(16, 1, 3).unwrap() }
//!     fn n_obj(&self) -> usize { 2 }
//!     fn evaluate(&self, x: &[u8], f: &mut [f64]) {
//!         f[0] = x.iter().filter(|&&g| g == 1).count() as f64;
//!         f[1] = x.iter().filter(|&&g| g == 3).count() as f64;
//!     }
//! }
//!
//! let config = Nsga2Config::integer_coded(40, 10, 0.8, 0.2);
//! let mut nsga = Nsga2::new(config, Toy.space(), Toy.n_obj(), 7).unwrap();
//! // Ask/tell, as a worker pool would drive it:
//! while !nsga.is_done() {
//!     let genomes = nsga.ask();
//!     let objectives = genomes.iter().map(|x| { let mut f = vec![0.0; 2]; Toy.evaluate(x, &mut f); f }).collect();
//!     nsga.tell(objectives).unwrap();
//! }
//! let front: Vec<Vec<f64>> = nsga.population().front_objectives();
//! assert!(hypervolume(&front, &[17.0, 17.0]).unwrap() > 0.0);
//! ```
//!
//! Beside the optimiser: [`nsga2`]'s folder holds the presets (`config.rs`), mating
//! (`mating.rs`) and survival (`survival.rs`), joined in its `mod.rs`; [`base3`] packs genes
//! of three values five to a byte, the compact form of the deception problem's chromosomes
//! in files and checkpoints.

pub mod base3;
pub mod crowding;
pub mod hypervolume;
pub mod nsga2;
pub mod operators;
pub mod population;
pub mod problem;
pub mod problems;
pub mod sort;

pub use crowding::crowding_distance;
pub use hypervolume::{hypervolume, normalised_hypervolume};
pub use nsga2::{Nsga2, Nsga2Config};
pub use operators::{
    Crossover, InsertionMutation, Mutation, PolynomialMutation, RandomResetting, Sbx, Tournament,
    UniformCrossover,
};
pub use population::{Individual, Population};
#[cfg(not(target_arch = "wasm32"))]
pub use problem::Parallel;
pub use problem::{
    dominates, in_order, par_map, ConstBounds, Evaluator, Gene, PackedGenes, Problem, Space,
};
pub use problems::{Dtlz2, Zdt, ZdtKind};
pub use sort::{non_dominated_brute_force, non_dominated_sort, Fronts, Sorter};
