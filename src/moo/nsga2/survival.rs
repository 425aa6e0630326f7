//! Elitist (mu + lambda) survival by rank and crowding, as pymoo's `RankAndCrowding`: the
//! population and the evaluated batch are sorted into non-dominated fronts, whole fronts
//! survive while they fit, then the most isolated members of the first front that does
//! not (crowding distance descending, ties in random order).

use crate::moo::crowding::{crowding_distance_into, CrowdingScratch};
use crate::moo::operators::selection::shuffle;
use crate::moo::population::Population;
use crate::moo::problem::Gene;
use crate::moo::sort::Sorter;
use crate::rng::Rng;

/// The survival step's buffers, reused from generation to generation; never serialised.
pub(super) struct Survival<G> {
    sorter: Sorter,
    crowd: CrowdingScratch,
    merged: Vec<f64>,
    /// The survivors: (index into population then batch, rank, crowding distance), in
    /// storage order after [`Survival::survive`].
    selected: Vec<(u32, u32, f64)>,
    front_cd: Vec<f64>,
    order: Vec<u32>,
    next_genomes: Vec<G>,
    next_obj: Vec<f64>,
}

impl<G> Default for Survival<G> {
    fn default() -> Self {
        Survival {
            sorter: Sorter::default(),
            crowd: CrowdingScratch::default(),
            merged: Vec::new(),
            selected: Vec::new(),
            front_cd: Vec::new(),
            order: Vec::new(),
            next_genomes: Vec::new(),
            next_obj: Vec::new(),
        }
    }
}

impl<G: Gene> Survival<G> {
    /// Replaces `pop` by the `keep` best of `pop` and `batch` (with objectives
    /// `batch_obj`): survivors of the old population first, then new children.
    pub(super) fn survive(
        &mut self,
        rng: &mut Rng,
        pop: &mut Population<G>,
        batch: &[G],
        batch_obj: &[f64],
        keep: usize,
    ) {
        let n_var = pop.n_var;
        let n_obj = pop.n_obj;
        let n_pop = pop.len();
        self.rank_and_crowd(rng, &pop.objectives, batch_obj, n_obj, keep);
        // Storage order: survivors of the old population first, then new children.
        self.selected.sort_unstable_by_key(|t| t.0);
        self.next_genomes.clear();
        self.next_obj.clear();
        pop.rank.clear();
        pop.crowding.clear();
        for &(i, r, d) in &self.selected {
            let i = i as usize;
            let g = if i < n_pop {
                &pop.genomes[i * n_var..(i + 1) * n_var]
            } else {
                &batch[(i - n_pop) * n_var..(i - n_pop + 1) * n_var]
            };
            self.next_genomes.extend_from_slice(g);
            self.next_obj
                .extend_from_slice(&self.merged[i * n_obj..(i + 1) * n_obj]);
            pop.rank.push(r);
            pop.crowding.push(d);
        }
        std::mem::swap(&mut pop.genomes, &mut self.next_genomes);
        std::mem::swap(&mut pop.objectives, &mut self.next_obj);
    }

    /// The survivors of the last [`Survival::survive`]: indices into the old population,
    /// then into the batch, in storage order.
    pub(super) fn survivors(&self) -> impl Iterator<Item = usize> + '_ {
        self.selected.iter().map(|t| t.0 as usize)
    }

    /// Fills `selected` with the `keep` survivors of the objectives `pop_obj` then
    /// `batch_obj`, by front and crowding distance.
    fn rank_and_crowd(
        &mut self,
        rng: &mut Rng,
        pop_obj: &[f64],
        batch_obj: &[f64],
        n_obj: usize,
        keep: usize,
    ) {
        self.merged.clear();
        self.merged.extend_from_slice(pop_obj);
        self.merged.extend_from_slice(batch_obj);
        let total = self.merged.len() / n_obj;
        let keep = keep.min(total);
        let fronts = self.sorter.sort(&self.merged, n_obj);
        self.selected.clear();
        for (k, front) in fronts.iter().enumerate() {
            self.front_cd.clear();
            self.front_cd.resize(front.len(), 0.0);
            crowding_distance_into(
                &self.merged,
                n_obj,
                front,
                &mut self.front_cd,
                &mut self.crowd,
            );
            let room = keep - self.selected.len();
            if front.len() <= room {
                self.selected.extend(
                    front
                        .iter()
                        .zip(&self.front_cd)
                        .map(|(&i, &d)| (i, k as u32, d)),
                );
            } else {
                self.order.clear();
                self.order.extend(0..front.len() as u32);
                shuffle(rng, &mut self.order);
                let cd = &self.front_cd;
                self.order
                    .sort_by(|&a, &b| cd[b as usize].total_cmp(&cd[a as usize]));
                self.selected.extend(
                    self.order[..room]
                        .iter()
                        .map(|&p| (front[p as usize], k as u32, cd[p as usize])),
                );
            }
            if self.selected.len() == keep {
                break;
            }
        }
    }
}
