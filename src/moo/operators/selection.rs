//! Parent selection.

use std::cmp::Ordering;

use serde::{Deserialize, Serialize};

use crate::moo::problem::dominates;
use crate::rng::{below, Rng};
use rand::Rng as _;

/// Shuffles `xs` in place (Fisher–Yates with portable `u32` draws).
pub(crate) fn shuffle(rng: &mut Rng, xs: &mut [u32]) {
    for i in (1..xs.len()).rev() {
        let j = below(rng, i as u32 + 1) as usize;
        xs.swap(i, j);
    }
}

/// How a binary tournament compares two contestants before falling back on crowding
/// distance (larger wins) and then a coin flip.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Tournament {
    /// The lower rank wins: the crowded-comparison operator of the NSGA-II paper (Deb et
    /// al. 2002, section III-C), which the paper uses (docs/MODEL.md, "Evolving the HLP").
    RankAndCrowding,
    /// The dominating contestant wins; contestants that do not dominate each other are
    /// compared by crowding even if their ranks differ. This is what Deb's own NSGA-II C
    /// code and pymoo do; it keeps more diversity, since a contestant of a worse front
    /// that no one dominates still competes on crowding.
    DominanceAndCrowding,
}

/// What a tournament looks at: per-individual rank and crowding, and the objectives
/// (row-major, `n_obj` per individual).
#[derive(Clone, Copy, Debug)]
pub struct Contestants<'a> {
    /// Front index of every individual.
    pub rank: &'a [u32],
    /// Crowding distance of every individual.
    pub crowding: &'a [f64],
    /// Objective values, row-major.
    pub objectives: &'a [f64],
    /// Objectives per individual.
    pub n_obj: usize,
}

/// Binary tournaments: pushes `n_select` winners (indices of contestants) onto `out`.
///
/// Competitors are consecutive entries of concatenated random permutations of the
/// population (as in pymoo), so every individual takes part in about the same number of
/// tournaments. `perm` is a scratch buffer.
pub fn binary_tournament(
    rng: &mut Rng,
    kind: Tournament,
    c: &Contestants<'_>,
    n_select: usize,
    perm: &mut Vec<u32>,
    out: &mut Vec<u32>,
) {
    let n = c.rank.len();
    if n == 0 {
        return;
    }
    perm.clear();
    perm.extend(0..n as u32);
    let mut next = n; // Forces a shuffle before the first draw.
    let mut draw = |rng: &mut Rng, perm: &mut Vec<u32>| {
        if next == n {
            shuffle(rng, perm);
            next = 0;
        }
        next += 1;
        perm[next - 1] as usize
    };
    let row = |i: usize| &c.objectives[i * c.n_obj..(i + 1) * c.n_obj];
    for _ in 0..n_select {
        let a = draw(rng, perm);
        let b = draw(rng, perm);
        let decided = match kind {
            Tournament::RankAndCrowding => match c.rank[a].cmp(&c.rank[b]) {
                Ordering::Less => Some(a),
                Ordering::Greater => Some(b),
                Ordering::Equal => None,
            },
            Tournament::DominanceAndCrowding => {
                if dominates(row(a), row(b)) {
                    Some(a)
                } else if dominates(row(b), row(a)) {
                    Some(b)
                } else {
                    None
                }
            }
        };
        let w = decided.unwrap_or_else(|| match c.crowding[a].total_cmp(&c.crowding[b]) {
            Ordering::Greater => a,
            Ordering::Less => b,
            Ordering::Equal => {
                if rng.next_u64() >> 63 == 0 {
                    a
                } else {
                    b
                }
            }
        });
        out.push(w as u32);
    }
}
