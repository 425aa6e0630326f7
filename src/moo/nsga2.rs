//! NSGA-II (Deb et al. 2002): binary tournament (on rank or dominance, then crowding),
//! variation, and elitist (mu + lambda) survival by non-dominated sorting and crowding
//! distance.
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

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::moo::crowding::{crowding_distance_into, CrowdingScratch};
use crate::moo::hypervolume::hypervolume;
use crate::moo::operators::selection::{binary_tournament, shuffle, Contestants, Tournament};
use crate::moo::operators::{
    Crossover, InsertionMutation, Mutation, PolynomialMutation, Sbx, UniformCrossover,
};
use crate::moo::population::{Individual, Population};
use crate::moo::problem::{Evaluator, Gene, Problem, Space};
use crate::moo::sort::Sorter;
use crate::rng::{child_seed, rng_from_seed, Rng};

/// How many times the mating of one generation is repeated to replace duplicates before
/// duplicates are accepted (pymoo's `n_max_iterations`).
const MAX_DEDUP_ROUNDS: usize = 100;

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

/// An identity hasher for fingerprints, which are already well mixed (deterministic, no
/// random state).
#[derive(Default)]
struct FingerprintHasher(u64);
impl Hasher for FingerprintHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 << 8) | u64::from(b);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = v;
    }
}

/// Where a known genome lives.
#[derive(Clone, Copy)]
enum Loc {
    Population(u32),
    Offspring(u32),
}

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

/// Buffers reused from generation to generation; never serialised.
struct Scratch<G> {
    sorter: Sorter,
    crowd: CrowdingScratch,
    merged: Vec<f64>,
    off_obj: Vec<f64>,
    spare: Vec<G>,
    next_genomes: Vec<G>,
    next_obj: Vec<f64>,
    selected: Vec<(u32, u32, f64)>,
    front_cd: Vec<f64>,
    order: Vec<u32>,
    perm: Vec<u32>,
    parents: Vec<u32>,
    pop_fp: Vec<u64>,
    off_fp: Vec<u64>,
    next_fp: Vec<u64>,
    seen: SeenMap,
}

/// Known genomes by fingerprint.
type SeenMap = HashMap<u64, Loc, BuildHasherDefault<FingerprintHasher>>;

impl<G> Default for Scratch<G> {
    fn default() -> Self {
        Scratch {
            sorter: Sorter::default(),
            crowd: CrowdingScratch::default(),
            merged: Vec::new(),
            off_obj: Vec::new(),
            spare: Vec::new(),
            next_genomes: Vec::new(),
            next_obj: Vec::new(),
            selected: Vec::new(),
            front_cd: Vec::new(),
            order: Vec::new(),
            perm: Vec::new(),
            parents: Vec::new(),
            pop_fp: Vec::new(),
            off_fp: Vec::new(),
            next_fp: Vec::new(),
            seen: HashMap::default(),
        }
    }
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
    s: State<G>,
    x: Scratch<G>,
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
            s: State {
                config,
                space,
                n_obj,
                seed,
                generation: 0,
                evaluations: 0,
                population,
                pending: None,
            },
            x: Scratch::default(),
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
            s,
            x: Scratch::default(),
        })
    }

    /// The settings.
    pub fn config(&self) -> &Nsga2Config {
        &self.s.config
    }

    /// The decision space.
    pub fn space(&self) -> &Space<G> {
        &self.s.space
    }

    /// The number of objectives.
    pub fn n_obj(&self) -> usize {
        self.s.n_obj
    }

    /// The seed of the run.
    pub fn seed(&self) -> u64 {
        self.s.seed
    }

    /// Completed generations (the initial population is generation 1).
    pub fn generation(&self) -> usize {
        self.s.generation as usize
    }

    /// Evaluations told so far.
    pub fn evaluations(&self) -> u64 {
        self.s.evaluations
    }

    /// Whether the configured number of generations is complete.
    pub fn is_done(&self) -> bool {
        self.generation() >= self.s.config.generations
    }

    /// The current population (empty before the first generation is told).
    pub fn population(&self) -> &Population<G> {
        &self.s.population
    }

    /// The non-dominated members of the population.
    pub fn pareto_front(&self) -> Vec<Individual<'_, G>> {
        self.s.population.pareto_front().collect()
    }

    /// The hypervolume of the population's non-dominated members.
    pub fn hypervolume(&self, reference: &[f64]) -> Result<f64, String> {
        let f: Vec<&[f64]> = self
            .s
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
        if self.s.pending.is_none() {
            let batch = self.make_batch();
            self.s.pending = Some(batch);
        }
        self.s.pending.as_deref().unwrap_or(&[])
    }

    /// The genomes to evaluate next, one `Vec` each (see [`Nsga2::ask_flat`]).
    pub fn ask(&mut self) -> Vec<Vec<G>> {
        let n_var = self.s.space.n_var();
        self.ask_flat()
            .chunks_exact(n_var)
            .map(<[G]>::to_vec)
            .collect()
    }

    /// Takes the objectives of the asked genomes, in order, and completes the generation.
    pub fn tell(&mut self, objectives: Vec<Vec<f64>>) -> Result<(), String> {
        let n_obj = self.s.n_obj;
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
        let n_var = self.s.space.n_var();
        let n_obj = self.s.n_obj;
        let Some(batch) = self.s.pending.take() else {
            return Err("Nsga2::tell: there is nothing to tell, call ask first".into());
        };
        let n_off = batch.len() / n_var;
        if objectives.len() != n_off * n_obj {
            let got = objectives.len();
            self.s.pending = Some(batch);
            return Err(format!(
                "Nsga2::tell: expected {n_off} individuals x {n_obj} objectives = {} values, got {got}",
                n_off * n_obj
            ));
        }
        if let Some(k) = objectives.iter().position(|v| v.is_nan()) {
            self.s.pending = Some(batch);
            return Err(format!(
                "Nsga2::tell: objective {} of individual {} is NaN",
                k % n_obj,
                k / n_obj
            ));
        }
        self.survive(&batch, objectives);
        self.x.spare = batch;
        self.s.generation += 1;
        self.s.evaluations += n_off as u64;
        Ok(())
    }

    /// Runs one generation: asks, evaluates with `eval`, tells.
    pub fn next_generation<E: Evaluator<Gene = G>>(&mut self, eval: &E) -> Result<(), String> {
        let n_var = self.s.space.n_var();
        let n_obj = self.s.n_obj;
        self.ask_flat();
        let mut obj = std::mem::take(&mut self.x.off_obj);
        let batch = self.s.pending.as_deref().unwrap_or(&[]);
        obj.clear();
        obj.resize(batch.len() / n_var * n_obj, 0.0);
        eval.evaluate_batch(batch, n_var, &mut obj);
        let r = self.tell_flat(&obj);
        self.x.off_obj = obj;
        r
    }

    /// Runs generations until [`Nsga2::is_done`].
    pub fn run<E: Evaluator<Gene = G>>(&mut self, eval: &E) -> Result<(), String> {
        while !self.is_done() {
            self.next_generation(eval)?;
        }
        Ok(())
    }

    /// Whether `out[slot]` equals a known genome (a population member or an earlier child);
    /// if not, remembers it as offspring `slot`. Returns the verdict and the fingerprint.
    fn check_child(
        seen: &mut SeenMap,
        pop: &Population<G>,
        out: &[G],
        n_var: usize,
        slot: usize,
    ) -> (bool, u64) {
        let x = &out[slot * n_var..(slot + 1) * n_var];
        let fp = G::fingerprint(x);
        let dup = match seen.get(&fp) {
            Some(&Loc::Population(i)) => pop.genome(i as usize) == x,
            Some(&Loc::Offspring(i)) => &out[i as usize * n_var..(i as usize + 1) * n_var] == x,
            None => {
                seen.insert(fp, Loc::Offspring(slot as u32));
                false
            }
        };
        // A fingerprint collision between different genomes (about 2^-64) only means the
        // second genome is not remembered; it is still accepted.
        (dup, fp)
    }

    /// The next batch to evaluate: the initial population or the offspring. Children are
    /// built in place at the end of the batch and dropped again if they are duplicates.
    fn make_batch(&mut self) -> Vec<G> {
        let s = &self.s;
        let x = &mut self.x;
        let n_var = s.space.n_var();
        let generation = s.generation + 1;
        let mut rng: Rng = rng_from_seed(child_seed(s.seed, 2 * generation));
        let dedup = s.config.eliminate_duplicates;
        let pop = &s.population;
        let target = if pop.is_empty() {
            s.config.population
        } else {
            s.config.offspring
        };
        let mut out = std::mem::take(&mut x.spare);
        out.clear();
        out.reserve((target + 1) * n_var);
        x.off_fp.clear();
        x.seen.clear();
        if dedup {
            if x.pop_fp.len() != pop.len() {
                x.pop_fp.clear();
                x.pop_fp
                    .extend((0..pop.len()).map(|i| G::fingerprint(pop.genome(i))));
            }
            for (i, &fp) in x.pop_fp.iter().enumerate() {
                x.seen.entry(fp).or_insert(Loc::Population(i as u32));
            }
        }
        let mut count = 0usize;
        if pop.is_empty() {
            while count < target {
                out.resize((count + 1) * n_var, s.space.lower()[0]);
                for attempt in 0..MAX_DEDUP_ROUNDS {
                    s.space.sample_into(&mut rng, &mut out[count * n_var..]);
                    if !dedup {
                        break;
                    }
                    let (dup, fp) = Self::check_child(&mut x.seen, pop, &out, n_var, count);
                    if !dup || attempt + 1 == MAX_DEDUP_ROUNDS {
                        x.off_fp.push(fp);
                        break;
                    }
                }
                count += 1;
            }
            return out;
        }
        let mut round = 0;
        while count < target {
            round += 1;
            let last = round >= MAX_DEDUP_ROUNDS;
            let pairs = (target - count).div_ceil(2);
            x.parents.clear();
            let contestants = Contestants {
                rank: &pop.rank,
                crowding: &pop.crowding,
                objectives: &pop.objectives,
                n_obj: pop.n_obj,
            };
            binary_tournament(
                &mut rng,
                s.config.tournament,
                &contestants,
                2 * pairs,
                &mut x.perm,
                &mut x.parents,
            );
            for k in 0..pairs {
                if count == target {
                    break;
                }
                let base = count * n_var;
                out.truncate(base);
                out.extend_from_slice(pop.genome(x.parents[2 * k] as usize));
                out.extend_from_slice(pop.genome(x.parents[2 * k + 1] as usize));
                {
                    let (c1, c2) = out[base..].split_at_mut(n_var);
                    s.config
                        .crossover
                        .apply(&mut rng, s.space.lower(), s.space.upper(), c1, c2);
                    for m in &s.config.mutations {
                        m.apply(&mut rng, &s.space, c1);
                    }
                    for m in &s.config.mutations {
                        m.apply(&mut rng, &s.space, c2);
                    }
                }
                // Keep each child that is new (or any child in the last round).
                for _ in 0..2 {
                    if count == target || out.len() <= count * n_var {
                        break;
                    }
                    let (dup, fp) = if dedup {
                        Self::check_child(&mut x.seen, pop, &out, n_var, count)
                    } else {
                        (false, 0)
                    };
                    if dup && !last {
                        // Drop the child: move the next one (if any) into its place.
                        let start = count * n_var;
                        out.copy_within(start + n_var.., start);
                        out.truncate(out.len() - n_var);
                    } else {
                        if dedup {
                            x.off_fp.push(fp);
                        }
                        count += 1;
                    }
                }
            }
            out.truncate(count * n_var);
        }
        out
    }

    /// Elitist survival of the population plus the evaluated `batch`: whole fronts while
    /// they fit, then the most isolated members of the first front that does not
    /// (crowding distance descending, ties in random order).
    fn survive(&mut self, batch: &[G], batch_obj: &[f64]) {
        let s = &mut self.s;
        let x = &mut self.x;
        let n_var = s.space.n_var();
        let n_obj = s.n_obj;
        let mut rng: Rng = rng_from_seed(child_seed(s.seed, 2 * (s.generation + 1) + 1));
        let pop = &s.population;
        let n_pop = pop.len();
        x.merged.clear();
        x.merged.extend_from_slice(&pop.objectives);
        x.merged.extend_from_slice(batch_obj);
        let total = x.merged.len() / n_obj;
        let keep = s.config.population.min(total);
        let fronts = x.sorter.sort(&x.merged, n_obj);
        x.selected.clear();
        for (k, front) in fronts.iter().enumerate() {
            x.front_cd.clear();
            x.front_cd.resize(front.len(), 0.0);
            crowding_distance_into(&x.merged, n_obj, front, &mut x.front_cd, &mut x.crowd);
            let room = keep - x.selected.len();
            if front.len() <= room {
                x.selected.extend(
                    front
                        .iter()
                        .zip(&x.front_cd)
                        .map(|(&i, &d)| (i, k as u32, d)),
                );
            } else {
                x.order.clear();
                x.order.extend(0..front.len() as u32);
                shuffle(&mut rng, &mut x.order);
                let cd = &x.front_cd;
                x.order
                    .sort_by(|&a, &b| cd[b as usize].total_cmp(&cd[a as usize]));
                x.selected.extend(
                    x.order[..room]
                        .iter()
                        .map(|&p| (front[p as usize], k as u32, cd[p as usize])),
                );
            }
            if x.selected.len() == keep {
                break;
            }
        }
        // Storage order: survivors of the old population first, then new children.
        x.selected.sort_unstable_by_key(|t| t.0);
        x.next_genomes.clear();
        x.next_obj.clear();
        x.next_fp.clear();
        // Fingerprints carry over when both sides have them (duplicate elimination on).
        let n_off = batch.len() / n_var;
        let carry_fp = x.pop_fp.len() == n_pop && x.off_fp.len() == n_off;
        let pop = &mut s.population;
        pop.rank.clear();
        pop.crowding.clear();
        for &(i, r, d) in &x.selected {
            let i = i as usize;
            let g = if i < n_pop {
                &pop.genomes[i * n_var..(i + 1) * n_var]
            } else {
                &batch[(i - n_pop) * n_var..(i - n_pop + 1) * n_var]
            };
            x.next_genomes.extend_from_slice(g);
            x.next_obj
                .extend_from_slice(&x.merged[i * n_obj..(i + 1) * n_obj]);
            if carry_fp {
                x.next_fp.push(if i < n_pop {
                    x.pop_fp[i]
                } else {
                    x.off_fp[i - n_pop]
                });
            }
            pop.rank.push(r);
            pop.crowding.push(d);
        }
        std::mem::swap(&mut pop.genomes, &mut x.next_genomes);
        std::mem::swap(&mut pop.objectives, &mut x.next_obj);
        std::mem::swap(&mut x.pop_fp, &mut x.next_fp);
        x.off_fp.clear();
    }
}

impl<G: Gene> Serialize for Nsga2<G> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        self.s.serialize(ser)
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
            s: self.s.clone(),
            x: Scratch::default(),
        }
    }
}

impl<G: Gene> std::fmt::Debug for Nsga2<G> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Nsga2")
            .field("config", &self.s.config)
            .field("n_var", &self.s.space.n_var())
            .field("n_obj", &self.s.n_obj)
            .field("seed", &self.s.seed)
            .field("generation", &self.s.generation)
            .field("evaluations", &self.s.evaluations)
            .finish()
    }
}

impl<G: Gene> PartialEq for Nsga2<G> {
    /// Two runs are equal when their serialisable states are.
    fn eq(&self, o: &Self) -> bool {
        self.s == o.s
    }
}
