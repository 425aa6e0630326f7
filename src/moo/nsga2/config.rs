//! The settings of a run: population, offspring, budget and operators, the usual presets,
//! and the checks a run is held to before anything is allocated.

use serde::{Deserialize, Serialize};

use crate::moo::operators::selection::Tournament;
use crate::moo::operators::{
    Crossover, InsertionMutation, Mutation, PolynomialMutation, Sbx, UniformCrossover,
};
use crate::moo::problem::{Gene, Space};

/// The most bytes of genes a run may hold at once. A larger run is refused with a
/// sentence before anything is allocated: asked for more memory than the machine has, the
/// allocator would abort the process instead of returning an error.
pub const MAX_GENE_BYTES: u128 = 16 << 30;

/// The most evaluations a run may budget: counts up to 2^53 stay exact as `f64`, the
/// number JavaScript reads them as.
pub const MAX_EVALUATIONS: u128 = 1 << 53;

/// The settings of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Nsga2Config {
    /// Population size (mu).
    pub population: usize,
    /// Offspring per generation (lambda).
    pub offspring: usize,
    /// The budget in generations, the initial population being generation 1; used by
    /// [`Nsga2::is_done`] and [`Nsga2::run`].
    pub generations: usize,
    /// How parents are chosen (binary tournaments, then crowding distance).
    pub tournament: Tournament,
    /// Recombination of two parents.
    pub crossover: Crossover,
    /// Mutations, applied to each child in this order.
    pub mutations: Vec<Mutation>,
    /// Replace offspring identical (gene for gene) to a member of the population or to an
    /// earlier child by mating again, so no evaluation is spent on a known genome.
    pub eliminate_duplicates: bool,
}

impl Nsga2Config {
    /// The integer-coded NSGA-II of the deception problem (docs/MODEL.md, "Evolving the
    /// HLP"): population and offspring `population`, a budget of `generations`, uniform
    /// crossover with probability `crossover` per mating (genes swapped with probability
    /// 0.5), insertion mutation with probability `mutation` per child, binary tournament
    /// on (rank, crowding), elitist survival.
    ///
    /// Duplicate elimination is on, which the paper does not state: without it a child
    /// that neither crossover nor mutation touched is a copy of a parent, and its
    /// evaluation is wasted. Set `eliminate_duplicates = false` for the literal algorithm.
    pub fn integer_coded(
        population: usize,
        generations: usize,
        crossover: f64,
        mutation: f64,
    ) -> Self {
        Nsga2Config {
            population,
            offspring: population,
            generations,
            tournament: Tournament::RankAndCrowding,
            crossover: Crossover::Uniform(UniformCrossover::new(crossover)),
            mutations: vec![Mutation::Insertion(InsertionMutation { prob: mutation })],
            eliminate_duplicates: true,
        }
    }

    /// The usual real-coded NSGA-II, as in Deb's NSGA-II C code and pymoo: population
    /// 100, 250 generations, binary tournament on dominance then crowding, SBX (eta 15,
    /// probability 0.9, per variable 0.5), polynomial mutation of every child (eta 20, per
    /// variable 1 / n_var; pymoo mutates 90% of the children), duplicate elimination
    /// (pymoo's default).
    pub fn real_coded() -> Self {
        Nsga2Config {
            population: 100,
            offspring: 100,
            generations: 250,
            tournament: Tournament::DominanceAndCrowding,
            crossover: Crossover::Sbx(Sbx::default_nsga2()),
            mutations: vec![Mutation::Polynomial(PolynomialMutation::default_nsga2())],
            eliminate_duplicates: true,
        }
    }

    /// The same settings with population and offspring `n`.
    pub fn with_population(mut self, n: usize) -> Self {
        self.population = n;
        self.offspring = n;
        self
    }

    /// The same settings with a budget of `g` generations.
    pub fn with_generations(mut self, g: usize) -> Self {
        self.generations = g;
        self
    }

    /// Checks the settings against the gene type and the decision space.
    pub fn validate<G: Gene>(&self, space: &Space<G>) -> Result<(), String> {
        if self.population < 4 {
            return Err(format!(
                "Nsga2Config: population must be >= 4, got {}",
                self.population
            ));
        }
        if self.offspring < 2 {
            return Err(format!(
                "Nsga2Config: offspring must be >= 2, got {}",
                self.offspring
            ));
        }
        let max = (u32::MAX / 4) as usize;
        if self.population > max || self.offspring > max {
            return Err(format!(
                "Nsga2Config: population and offspring must be <= {max}, got {} and {}",
                self.population, self.offspring
            ));
        }
        if self.generations < 1 {
            return Err("Nsga2Config: generations must be >= 1 (the initial population is generation 1), got 0".into());
        }
        // Held at once: the population and the offspring, and as much again for the next
        // population and the spare batch.
        let genes = 2 * (self.population as u128 + self.offspring as u128) * space.n_var() as u128;
        let bytes = genes * std::mem::size_of::<G>() as u128;
        let limit = MAX_GENE_BYTES.min(isize::MAX as u128);
        if bytes > limit {
            return Err(format!(
                "Nsga2Config: population {} and offspring {} of {} genes need {:.1} GB of genes, more than the {:.1} GB a run may hold",
                self.population,
                self.offspring,
                space.n_var(),
                bytes as f64 / 1e9,
                limit as f64 / 1e9
            ));
        }
        let evaluations =
            self.population as u128 + self.offspring as u128 * (self.generations as u128 - 1);
        if evaluations > MAX_EVALUATIONS {
            return Err(format!(
                "Nsga2Config: population {} over {} generations is {evaluations} evaluations, more than 2^53 (counted exactly)",
                self.population, self.generations
            ));
        }
        self.crossover.validate::<G>()?;
        for m in &self.mutations {
            m.validate::<G>()?;
            if let Mutation::Insertion(_) = m {
                let (lo, hi) = (space.lower(), space.upper());
                if lo.iter().any(|v| *v != lo[0]) || hi.iter().any(|v| *v != hi[0]) {
                    return Err("InsertionMutation: needs the same bounds for every variable (it moves genes between positions)".into());
                }
            }
        }
        Ok(())
    }
}
