//! NSGA-II (Deb et al. 2002): binary tournament (on rank or dominance, then crowding),
//! variation, and elitist (mu + lambda) survival by non-dominated sorting and crowding
//! distance.
//!
//! As pymoo's `NSGA2`, the optimiser composes named parts: the settings
//! ([`Nsga2Config`], `config.rs`), mating (`mating.rs`: sampling of the initial
//! population, tournament selection, variation by crossover and mutation, duplicate
//! elimination) and survival (`survival.rs`: rank and crowding). This file holds the state
//! and the step that joins them.
//!
//! The optimiser only knows how to take one step. Two ways to drive it:
//! - [`Nsga2::next_generation`] with an [`Evaluator`] (any [`crate::moo::Problem`] in
//!   order, or natively [`crate::moo::Parallel`] on rayon's pool);
//! - ask/tell, for evaluation elsewhere (the browser's worker pool): [`Nsga2::ask`]
//!   returns the genomes to evaluate, [`Nsga2::tell`] takes their objectives in the same
//!   order.
//!
//! Generations count evaluated batches: the initial population is generation 1, so a run
//! of `generations` G with population P costs P * G evaluations (with offspring = P).
//!
//! Determinism: the generator of every step is re-derived from `(seed, generation)` with
//! [`crate::rng::child_seed`] (mating of generation g uses child `2g`, survival of
//! generation g child `2g + 1`), so the state holds no generator. A checkpoint
//! (`serde`) taken between any two calls resumes to exactly the run that was not
//! interrupted, and nothing depends on how many threads evaluated a batch.
//!
//! ## References
//! - K. Deb, A. Pratap, S. Agarwal, T. Meyarivan, "A fast and elitist multiobjective genetic
//!   algorithm: NSGA-II", IEEE TEVC 6(2), 182–197, 2002.
//! - J. Blank, K. Deb, "pymoo: Multi-objective optimization in Python", IEEE Access 8, 2020
//!   (the defaults of the real-coded preset and duplicate elimination).

mod config;
mod mating;
mod survival;

pub use config::{Nsga2Config, MAX_EVALUATIONS, MAX_GENE_BYTES};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::moo::hypervolume::hypervolume;
use crate::moo::population::{Individual, Population};
use crate::moo::problem::{Evaluator, Gene, Problem, Space};
use crate::rng::{child_seed, rng_from_seed, Rng};
use mating::Mating;
use survival::Survival;

/// The serialisable state of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "G: Gene")]
#[serde(deny_unknown_fields)]
struct State<G> {
    config: Nsga2Config,
    space: Space<G>,
    n_obj: usize,
    seed: u64,
    /// Completed generations.
    generation: u64,
    evaluations: u64,
    population: Population<G>,
    /// Genomes asked for and not yet told (row-major).
    #[serde(with = "crate::moo::population::packed::option")]
    pending: Option<Vec<G>>,
}

/// An NSGA-II run over genomes of type `G`.
///
/// # Example
/// ```
/// use feint::moo::{Nsga2, Nsga2Config, Problem, Zdt};
/// let problem = Zdt::zdt1();
/// let config = Nsga2Config::real_coded().with_population(20).with_generations(5);
/// let mut nsga = Nsga2::for_problem(config, &problem, 42).unwrap();
/// nsga.run(&problem).unwrap();
/// assert_eq!(nsga.evaluations(), 100);
/// let front = nsga.population().front_objectives();
/// assert!(!front.is_empty());
/// ```
pub struct Nsga2<G: Gene> {
    /// What a checkpoint holds: configuration, space, seed, generation, population.
    state: State<G>,
    mating: Mating,
    survival: Survival<G>,
    /// The objectives buffer of [`Nsga2::next_generation`] and the last batch's genomes,
    /// reused.
    off_obj: Vec<f64>,
    spare: Vec<G>,
}

impl<G: Gene> Nsga2<G> {
    /// A run that has not evaluated anything yet.
    pub fn new(
        config: Nsga2Config,
        space: Space<G>,
        n_obj: usize,
        seed: u64,
    ) -> Result<Self, String> {
        config.validate(&space)?;
        if n_obj < 1 {
            return Err("Nsga2: the problem must have at least one objective, got 0".into());
        }
        let population = Population::empty(space.n_var(), n_obj);
        Ok(Nsga2 {
            state: State {
                config,
                space,
                n_obj,
                seed,
                generation: 0,
                evaluations: 0,
                population,
                pending: None,
            },
            mating: Mating::default(),
            survival: Survival::default(),
            off_obj: Vec::new(),
            spare: Vec::new(),
        })
    }

    /// A run for `problem`'s decision space and number of objectives.
    pub fn for_problem<P: Problem<Gene = G>>(
        config: Nsga2Config,
        problem: &P,
        seed: u64,
    ) -> Result<Self, String> {
        Nsga2::new(config, problem.space(), problem.n_obj(), seed)
    }

    fn from_state(s: State<G>) -> Result<Self, String> {
        s.config.validate(&s.space)?;
        let p = &s.population;
        p.check()?;
        if p.n_var != s.space.n_var() || p.n_obj != s.n_obj {
            return Err(format!(
                "Nsga2: the population has {} genes and {} objectives, the problem {} and {}",
                p.n_var,
                p.n_obj,
                s.space.n_var(),
                s.n_obj
            ));
        }
        if let Some(q) = &s.pending {
            if q.len() % s.space.n_var() != 0 {
                return Err(format!(
                    "Nsga2: pending genomes must be a multiple of {} genes, got {}",
                    s.space.n_var(),
                    q.len()
                ));
            }
        }
        let n_var = s.space.n_var();
        let buffers = [Some(&p.genomes), s.pending.as_ref()];
        for (name, buffer) in ["population", "pending"].iter().zip(buffers) {
            let genomes = buffer.map_or(&[][..], |b| b.as_slice());
            if let Some(k) = genomes
                .chunks_exact(n_var)
                .position(|x| !s.space.contains(x))
            {
                return Err(format!(
                    "Nsga2: {name} genome {k} has genes outside the decision space"
                ));
            }
        }
        Ok(Nsga2 {
            state: s,
            mating: Mating::default(),
            survival: Survival::default(),
            off_obj: Vec::new(),
            spare: Vec::new(),
        })
    }

    /// The settings.
    pub fn config(&self) -> &Nsga2Config {
        &self.state.config
    }

    /// The decision space.
    pub fn space(&self) -> &Space<G> {
        &self.state.space
    }

    /// The number of objectives.
    pub fn n_obj(&self) -> usize {
        self.state.n_obj
    }

    /// The seed of the run.
    pub fn seed(&self) -> u64 {
        self.state.seed
    }

    /// Completed generations (the initial population is generation 1).
    pub fn generation(&self) -> usize {
        self.state.generation as usize
    }

    /// Evaluations told so far.
    pub fn evaluations(&self) -> u64 {
        self.state.evaluations
    }

    /// Whether the configured number of generations is complete.
    pub fn is_done(&self) -> bool {
        self.generation() >= self.state.config.generations
    }

    /// The current population (empty before the first generation is told).
    pub fn population(&self) -> &Population<G> {
        &self.state.population
    }

    /// The non-dominated members of the population.
    pub fn pareto_front(&self) -> Vec<Individual<'_, G>> {
        self.state.population.pareto_front().collect()
    }

    /// The hypervolume of the population's non-dominated members.
    pub fn hypervolume(&self, reference: &[f64]) -> Result<f64, String> {
        let f: Vec<&[f64]> = self
            .state
            .population
            .pareto_front()
            .map(|m| m.objectives)
            .collect();
        hypervolume(&f, reference)
    }

    /// The genomes to evaluate next, row-major (`n_var` genes each): the initial
    /// population, then each generation's offspring. Asking again before telling returns
    /// the same genomes.
    pub fn ask_flat(&mut self) -> &[G] {
        if self.state.pending.is_none() {
            let batch = self.make_batch();
            self.state.pending = Some(batch);
        }
        self.state.pending.as_deref().unwrap_or(&[])
    }

    /// The genomes to evaluate next, one `Vec` each (see [`Nsga2::ask_flat`]).
    pub fn ask(&mut self) -> Vec<Vec<G>> {
        let n_var = self.state.space.n_var();
        self.ask_flat()
            .chunks_exact(n_var)
            .map(<[G]>::to_vec)
            .collect()
    }

    /// Takes the objectives of the asked genomes, in order, and completes the generation.
    pub fn tell(&mut self, objectives: Vec<Vec<f64>>) -> Result<(), String> {
        let n_obj = self.state.n_obj;
        if let Some((i, f)) = objectives
            .iter()
            .enumerate()
            .find(|(_, f)| f.len() != n_obj)
        {
            return Err(format!(
                "Nsga2::tell: individual {i} has {} objectives, the problem has {n_obj}",
                f.len()
            ));
        }
        let flat: Vec<f64> = objectives.into_iter().flatten().collect();
        self.tell_flat(&flat)
    }

    /// Takes the objectives of the asked genomes, row-major (`n_obj` per genome), and
    /// completes the generation. Objective values must not be NaN.
    pub fn tell_flat(&mut self, objectives: &[f64]) -> Result<(), String> {
        let n_var = self.state.space.n_var();
        let n_obj = self.state.n_obj;
        let Some(batch) = self.state.pending.take() else {
            return Err("Nsga2::tell: there is nothing to tell, call ask first".into());
        };
        let n_off = batch.len() / n_var;
        if objectives.len() != n_off * n_obj {
            let got = objectives.len();
            self.state.pending = Some(batch);
            return Err(format!(
                "Nsga2::tell: expected {n_off} individuals x {n_obj} objectives = {} values, got {got}",
                n_off * n_obj
            ));
        }
        if let Some(k) = objectives.iter().position(|v| v.is_nan()) {
            self.state.pending = Some(batch);
            return Err(format!(
                "Nsga2::tell: objective {} of individual {} is NaN",
                k % n_obj,
                k / n_obj
            ));
        }
        self.survive(&batch, objectives);
        self.spare = batch;
        self.state.generation += 1;
        self.state.evaluations += n_off as u64;
        Ok(())
    }

    /// Runs one generation: asks, evaluates with `eval`, tells.
    pub fn next_generation<E: Evaluator<Gene = G>>(&mut self, eval: &E) -> Result<(), String> {
        let n_var = self.state.space.n_var();
        let n_obj = self.state.n_obj;
        self.ask_flat();
        let mut obj = std::mem::take(&mut self.off_obj);
        let batch = self.state.pending.as_deref().unwrap_or(&[]);
        obj.clear();
        obj.resize(batch.len() / n_var * n_obj, 0.0);
        eval.evaluate_batch(batch, n_var, &mut obj);
        let r = self.tell_flat(&obj);
        self.off_obj = obj;
        r
    }

    /// Runs generations until [`Nsga2::is_done`].
    pub fn run<E: Evaluator<Gene = G>>(&mut self, eval: &E) -> Result<(), String> {
        while !self.is_done() {
            self.next_generation(eval)?;
        }
        Ok(())
    }

    /// The next batch to evaluate: the initial population or the offspring
    /// ([`Mating`], with the generator of this generation's mating).
    fn make_batch(&mut self) -> Vec<G> {
        let s = &self.state;
        let generation = s.generation + 1;
        let mut rng: Rng = rng_from_seed(child_seed(s.seed, 2 * generation));
        let target = if s.population.is_empty() {
            s.config.population
        } else {
            s.config.offspring
        };
        let mut out = std::mem::take(&mut self.spare);
        self.mating.batch(
            &mut rng,
            &s.config,
            &s.space,
            &s.population,
            target,
            &mut out,
        );
        out
    }

    /// Elitist survival of the population plus the evaluated `batch` ([`Survival`], with
    /// the generator of this generation's survival); the survivors keep their
    /// fingerprints for the next mating.
    fn survive(&mut self, batch: &[G], batch_obj: &[f64]) {
        let s = &mut self.state;
        let mut rng: Rng = rng_from_seed(child_seed(s.seed, 2 * (s.generation + 1) + 1));
        let n_pop = s.population.len();
        let n_off = batch.len() / s.space.n_var();
        self.survival.survive(
            &mut rng,
            &mut s.population,
            batch,
            batch_obj,
            s.config.population,
        );
        self.mating
            .carry_fingerprints(self.survival.survivors(), n_pop, n_off);
    }
}

impl<G: Gene> Serialize for Nsga2<G> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        self.state.serialize(ser)
    }
}

impl<'de, G: Gene> Deserialize<'de> for Nsga2<G> {
    fn deserialize<D: Deserializer<'de>>(de: D) -> Result<Self, D::Error> {
        let s = State::<G>::deserialize(de)?;
        Nsga2::from_state(s).map_err(serde::de::Error::custom)
    }
}

impl<G: Gene> Clone for Nsga2<G> {
    fn clone(&self) -> Self {
        Nsga2 {
            state: self.state.clone(),
            mating: Mating::default(),
            survival: Survival::default(),
            off_obj: Vec::new(),
            spare: Vec::new(),
        }
    }
}

impl<G: Gene> std::fmt::Debug for Nsga2<G> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Nsga2")
            .field("config", &self.state.config)
            .field("n_var", &self.state.space.n_var())
            .field("n_obj", &self.state.n_obj)
            .field("seed", &self.state.seed)
            .field("generation", &self.state.generation)
            .field("evaluations", &self.state.evaluations)
            .finish()
    }
}

impl<G: Gene> PartialEq for Nsga2<G> {
    /// Two runs are equal when their serialisable states are.
    fn eq(&self, o: &Self) -> bool {
        self.state == o.state
    }
}
