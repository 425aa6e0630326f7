//! Parent selection.

use crate::rng::{below, Rng};
use rand::Rng as _;

/// Shuffles `xs` in place (Fisher–Yates with portable `u32` draws).
pub(crate) fn shuffle(rng: &mut Rng, xs: &mut [u32]) {
    for i in (1..xs.len()).rev() {
        let j = below(rng, i as u32 + 1) as usize;
        xs.swap(i, j);
    }
}

/// Binary tournament on (rank, crowding), as in NSGA-II: the lower rank wins, then the
/// larger crowding distance, then a coin flip. Pushes `n_select` winners (indices into
/// `rank` and `crowding`) onto `out`.
///
/// Competitors are consecutive entries of concatenated random permutations of the
/// population (as in pymoo), so every individual takes part in about the same number of
/// tournaments. `perm` is a scratch buffer.
pub fn binary_tournament(
    rng: &mut Rng,
    rank: &[u32],
    crowding: &[f64],
    n_select: usize,
    perm: &mut Vec<u32>,
    out: &mut Vec<u32>,
) {
    let n = rank.len();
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
    for _ in 0..n_select {
        let a = draw(rng, perm);
        let b = draw(rng, perm);
        let w = if rank[a] != rank[b] {
            if rank[a] < rank[b] {
                a
            } else {
                b
            }
        } else {
            match crowding[a].total_cmp(&crowding[b]) {
                std::cmp::Ordering::Greater => a,
                std::cmp::Ordering::Less => b,
                std::cmp::Ordering::Equal => {
                    if rng.next_u64() >> 63 == 0 {
                        a
                    } else {
                        b
                    }
                }
            }
        };
        out.push(w as u32);
    }
}
