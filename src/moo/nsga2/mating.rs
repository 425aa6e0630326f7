//! Where each generation's batch comes from, as pymoo's `Mating` composes it: the initial
//! population sampled from the decision space; afterwards parents chosen by binary
//! tournaments, children made by crossover and mutation, and children identical to a
//! known genome replaced by mating again (duplicate elimination).
//!
//! Children are built in place at the end of the batch and dropped again if they are
//! duplicates.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use super::config::Nsga2Config;
use crate::moo::operators::selection::{binary_tournament, Contestants};
use crate::moo::population::Population;
use crate::moo::problem::{Gene, Space};
use crate::rng::Rng;

/// How many times the mating of one generation is repeated to replace duplicates before
/// duplicates are accepted (pymoo's `n_max_iterations`).
const MAX_DEDUP_ROUNDS: usize = 100;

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

/// Known genomes by fingerprint.
type SeenMap = HashMap<u64, Loc, BuildHasherDefault<FingerprintHasher>>;

/// The mating step's buffers, reused from generation to generation; never serialised.
#[derive(Default)]
pub(super) struct Mating {
    perm: Vec<u32>,
    parents: Vec<u32>,
    /// The population's fingerprints (kept across generations while duplicate
    /// elimination is on).
    pop_fp: Vec<u64>,
    /// The fingerprints of the batch being built.
    off_fp: Vec<u64>,
    seen: SeenMap,
    next_fp: Vec<u64>,
    dedup: bool,
}

impl Mating {
    /// The next batch of `target` genomes into `out` (emptied first): the initial
    /// population when `pop` is empty, else offspring.
    pub(super) fn batch<G: Gene>(
        &mut self,
        rng: &mut Rng,
        config: &Nsga2Config,
        space: &Space<G>,
        pop: &Population<G>,
        target: usize,
        out: &mut Vec<G>,
    ) {
        out.clear();
        out.reserve((target + 1) * space.n_var());
        self.remember_population(pop, config.eliminate_duplicates);
        if pop.is_empty() {
            self.sample(rng, space, pop, target, out);
        } else {
            self.offspring(rng, config, space, pop, target, out);
        }
    }

    /// Forgets the last batch and knows the population's genomes (when duplicates are
    /// eliminated).
    fn remember_population<G: Gene>(&mut self, pop: &Population<G>, dedup: bool) {
        self.dedup = dedup;
        self.off_fp.clear();
        self.seen.clear();
        if dedup {
            if self.pop_fp.len() != pop.len() {
                self.pop_fp.clear();
                self.pop_fp
                    .extend((0..pop.len()).map(|i| G::fingerprint(pop.genome(i))));
            }
            for (i, &fp) in self.pop_fp.iter().enumerate() {
                self.seen.entry(fp).or_insert(Loc::Population(i as u32));
            }
        }
    }

    /// Sampling: `target` uniform genomes, each drawn again while it duplicates a known one
    /// (up to [`MAX_DEDUP_ROUNDS`] times).
    fn sample<G: Gene>(
        &mut self,
        rng: &mut Rng,
        space: &Space<G>,
        pop: &Population<G>,
        target: usize,
        out: &mut Vec<G>,
    ) {
        let n_var = space.n_var();
        for count in 0..target {
            out.resize((count + 1) * n_var, space.lower()[0]);
            for attempt in 0..MAX_DEDUP_ROUNDS {
                space.sample_into(rng, &mut out[count * n_var..]);
                if !self.dedup {
                    break;
                }
                let (dup, fp) = self.check_child(pop, out, n_var, count);
                if !dup || attempt + 1 == MAX_DEDUP_ROUNDS {
                    self.off_fp.push(fp);
                    break;
                }
            }
        }
    }

    /// Offspring: rounds of tournament, variation and duplicate elimination until `target`
    /// children are kept (in the last round, duplicates too).
    fn offspring<G: Gene>(
        &mut self,
        rng: &mut Rng,
        config: &Nsga2Config,
        space: &Space<G>,
        pop: &Population<G>,
        target: usize,
        out: &mut Vec<G>,
    ) {
        let n_var = space.n_var();
        let mut count = 0usize;
        let mut round = 0;
        while count < target {
            round += 1;
            let last = round >= MAX_DEDUP_ROUNDS;
            let pairs = (target - count).div_ceil(2);
            self.select_parents(rng, config, pop, 2 * pairs);
            for k in 0..pairs {
                if count == target {
                    break;
                }
                let (a, b) = (self.parents[2 * k], self.parents[2 * k + 1]);
                vary(rng, config, space, pop, (a, b), out, count * n_var);
                self.keep_new_children(pop, out, n_var, &mut count, target, last);
            }
            out.truncate(count * n_var);
        }
    }

    /// Selection: `n` parents by binary tournaments on the population.
    fn select_parents<G: Gene>(
        &mut self,
        rng: &mut Rng,
        config: &Nsga2Config,
        pop: &Population<G>,
        n: usize,
    ) {
        self.parents.clear();
        let contestants = Contestants {
            rank: &pop.rank,
            crowding: &pop.crowding,
            objectives: &pop.objectives,
            n_obj: pop.n_obj,
        };
        binary_tournament(
            rng,
            config.tournament,
            &contestants,
            n,
            &mut self.perm,
            &mut self.parents,
        );
    }

    /// Duplicate elimination: keeps each of the (up to two) children after `count` that is
    /// new, or any child in the `last` round, moving the next child into the place of one
    /// that is dropped.
    fn keep_new_children<G: Gene>(
        &mut self,
        pop: &Population<G>,
        out: &mut Vec<G>,
        n_var: usize,
        count: &mut usize,
        target: usize,
        last: bool,
    ) {
        for _ in 0..2 {
            if *count == target || out.len() <= *count * n_var {
                break;
            }
            let (dup, fp) = if self.dedup {
                self.check_child(pop, out, n_var, *count)
            } else {
                (false, 0)
            };
            if dup && !last {
                // Drop the child: move the next one (if any) into its place.
                let start = *count * n_var;
                out.copy_within(start + n_var.., start);
                out.truncate(out.len() - n_var);
            } else {
                if self.dedup {
                    self.off_fp.push(fp);
                }
                *count += 1;
            }
        }
    }

    /// Whether `out[slot]` equals a known genome (a population member or an earlier child);
    /// if not, remembers it as offspring `slot`. Returns the verdict and the fingerprint.
    fn check_child<G: Gene>(
        &mut self,
        pop: &Population<G>,
        out: &[G],
        n_var: usize,
        slot: usize,
    ) -> (bool, u64) {
        let x = &out[slot * n_var..(slot + 1) * n_var];
        let fp = G::fingerprint(x);
        let dup = match self.seen.get(&fp) {
            Some(&Loc::Population(i)) => pop.genome(i as usize) == x,
            Some(&Loc::Offspring(i)) => &out[i as usize * n_var..(i as usize + 1) * n_var] == x,
            None => {
                self.seen.insert(fp, Loc::Offspring(slot as u32));
                false
            }
        };
        // A fingerprint collision between different genomes (about 2^-64) only means the
        // second genome is not remembered; it is still accepted.
        (dup, fp)
    }

    /// The survivors' fingerprints become the population's: `survivors` are indices into
    /// the old population (`< n_pop`) followed by the batch, in storage order. They carry
    /// over when both sides have them (duplicate elimination on).
    pub(super) fn carry_fingerprints(
        &mut self,
        survivors: impl Iterator<Item = usize>,
        n_pop: usize,
        n_off: usize,
    ) {
        self.next_fp.clear();
        if self.pop_fp.len() == n_pop && self.off_fp.len() == n_off {
            let (pop_fp, off_fp) = (&self.pop_fp, &self.off_fp);
            self.next_fp.extend(survivors.map(|i| {
                if i < n_pop {
                    pop_fp[i]
                } else {
                    off_fp[i - n_pop]
                }
            }));
        }
        std::mem::swap(&mut self.pop_fp, &mut self.next_fp);
        self.off_fp.clear();
    }
}

/// Variation: the parents `a` and `b` copied to `out[base..]` as two children, recombined
/// by the crossover, then each mutated by every mutation in order.
fn vary<G: Gene>(
    rng: &mut Rng,
    config: &Nsga2Config,
    space: &Space<G>,
    pop: &Population<G>,
    (a, b): (u32, u32),
    out: &mut Vec<G>,
    base: usize,
) {
    let n_var = space.n_var();
    out.truncate(base);
    out.extend_from_slice(pop.genome(a as usize));
    out.extend_from_slice(pop.genome(b as usize));
    let (c1, c2) = out[base..].split_at_mut(n_var);
    config
        .crossover
        .apply(rng, space.lower(), space.upper(), c1, c2);
    for m in &config.mutations {
        m.apply(rng, space, c1);
    }
    for m in &config.mutations {
        m.apply(rng, space, c2);
    }
}
