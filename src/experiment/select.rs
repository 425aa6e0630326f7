//! Choosing one member of each front as the paper's Table 3 does.
//!
//! The paper prefers members with few goal changes and, for a fair comparison, members
//! of roughly the same number of changes across the three input sets, then the best
//! terminal distance. Written down as a rule: let `m*` be the smallest number of changes
//! that every input set's front reaches (the largest of the fronts' minimum `f1`); from
//! each front pick the member with the largest `f1 <= m*`, which on a front is the one
//! with the smallest `f2` among those with at most `m*` changes. A front without an
//! invading member selects its first member (the penalty point).

use crate::deception::front::Member;
use crate::deception::PENALTY;

/// The selected member index of each front of one (speeds, goal) case.
pub fn select_members(fronts: &[&[Member]]) -> Vec<usize> {
    let invading = |f: &[Member]| {
        f.iter()
            .filter(|m| m.objectives[0] < PENALTY)
            .map(|m| m.objectives[0])
            .fold(f64::INFINITY, f64::min)
    };
    let m_star = fronts
        .iter()
        .map(|f| invading(f))
        .filter(|m| m.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    fronts
        .iter()
        .map(|f| {
            let mut best: Option<usize> = None;
            for (k, m) in f.iter().enumerate() {
                if m.objectives[0] >= PENALTY || m.objectives[0] > m_star {
                    continue;
                }
                let better = match best {
                    None => true,
                    Some(b) => m.objectives[1] < f[b].objectives[1],
                };
                if better {
                    best = Some(k);
                }
            }
            // No member within m*: the front's fewest-changes invader, else member 0.
            best.or_else(|| {
                f.iter()
                    .enumerate()
                    .filter(|(_, m)| m.objectives[0] < PENALTY)
                    .min_by(|a, b| a.1.objectives[0].total_cmp(&b.1.objectives[0]))
                    .map(|(k, _)| k)
            })
            .unwrap_or(0)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(f1: f64, f2: f64) -> Member {
        Member {
            objectives: [f1, f2],
            genes: String::new(),
        }
    }

    #[test]
    fn picks_the_common_change_count() {
        let a = [m(2.0, 0.5), m(4.0, 0.1), m(6.0, 0.05)];
        let b = [m(3.0, 0.3), m(5.0, 0.2)];
        let c = [m(PENALTY, PENALTY)];
        // m* = max(2, 3) = 3: a takes (2, 0.5), b takes (3, 0.3), c has no invader.
        assert_eq!(select_members(&[&a, &b, &c]), vec![0, 0, 0]);
        let b = [m(1.0, 0.3), m(4.0, 0.2)];
        // m* = max(2, 1) = 2: b takes (1, 0.3).
        assert_eq!(select_members(&[&a, &b]), vec![0, 0]);
        let b = [m(4.0, 0.3)];
        // m* = 4: a takes (4, 0.1).
        assert_eq!(select_members(&[&a, &b]), vec![1, 0]);
    }
}
