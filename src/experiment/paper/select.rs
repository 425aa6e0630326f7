//! Choosing one member of each front as the paper's Table 3 does.
//!
//! The paper takes "solutions close to the trade-off point" of each front and, for a fair
//! comparison, members of roughly the same number of goal changes across the three input
//! sets. Written down as a rule (a knee rule):
//!
//! 1. **The knee of a front.** Among its invading members (f1 below the penalty), scale
//!    each objective to `[0, 1]` over the front (`(f - min) / (max - min)`, 0 where the
//!    front has one value). The two extremes, fewest changes and largest terminal
//!    distance, are then `(0, 1)` and `(1, 0)`; the knee is the member farthest on the
//!    origin's side of the line through them, i.e. with the largest `1 - f1' - f2'`.
//!    Ties go to fewer changes. A front of one or two invading members has no interior
//!    point; its knee is its fewest-changes member.
//! 2. **The same m across input sets.** The knees' change counts are the candidates. Take
//!    the candidate `m*` that the most fronts have a member at (f1 = m*), then the one
//!    closest to the knees (least total |m* - m_knee|), then the smaller. A front with a
//!    member at `m*` selects it; a front without one keeps its own knee.
//! 3. A front without an invading member selects its first member (the penalty point).

use crate::deception::front::Member;
use crate::deception::PENALTY;

fn invading(m: &Member) -> bool {
    m.objectives[0] < PENALTY
}

/// The knee of one front (rule 1 above): the index of its member closest to the trade-off
/// point, `None` when no member invades.
pub fn knee(front: &[Member]) -> Option<usize> {
    let inv: Vec<(usize, [f64; 2])> = front
        .iter()
        .enumerate()
        .filter(|(_, m)| invading(m))
        .map(|(k, m)| (k, m.pair()))
        .collect();
    let range = |j: usize| {
        inv.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, o)| {
                (lo.min(o[j]), hi.max(o[j]))
            })
    };
    let (r1, r2) = (range(0), range(1));
    let scale = |v: f64, (lo, hi): (f64, f64)| if hi > lo { (v - lo) / (hi - lo) } else { 0.0 };
    let mut best: Option<(usize, f64, f64)> = None;
    for &(k, o) in &inv {
        let gap = if inv.len() <= 2 {
            0.0
        } else {
            1.0 - scale(o[0], r1) - scale(o[1], r2)
        };
        let better = match best {
            None => true,
            Some((_, g, f1)) => gap > g || (gap == g && o[0] < f1),
        };
        if better {
            best = Some((k, gap, o[0]));
        }
    }
    best.map(|(k, _, _)| k)
}

/// The selected member index of each front of one (speeds, goal) case (rules 1–3 above).
pub fn select_members(fronts: &[&[Member]]) -> Vec<usize> {
    let knees: Vec<Option<usize>> = fronts.iter().map(|f| knee(f)).collect();
    let knee_m: Vec<f64> = fronts
        .iter()
        .zip(&knees)
        .filter_map(|(f, k)| k.map(|k| f[k].objectives[0]))
        .collect();
    let at = |f: &[Member], m: f64| f.iter().position(|x| invading(x) && x.objectives[0] == m);
    let mut m_star: Option<(f64, usize, f64)> = None;
    for &m in &knee_m {
        let count = fronts.iter().filter(|f| at(f, m).is_some()).count();
        let spread: f64 = knee_m.iter().map(|k| (m - k).abs()).sum();
        let better = match m_star {
            None => true,
            Some((bm, bc, bs)) => {
                count > bc || (count == bc && (spread < bs || (spread == bs && m < bm)))
            }
        };
        if better {
            m_star = Some((m, count, spread));
        }
    }
    fronts
        .iter()
        .zip(&knees)
        .map(|(f, k)| m_star.and_then(|(m, _, _)| at(f, m)).or(*k).unwrap_or(0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(f1: f64, f2: f64) -> Member {
        Member {
            objectives: vec![f1, f2],
            genes: String::new(),
        }
    }

    #[test]
    fn the_knee_is_farthest_from_the_extremes_line() {
        // Normalised: (0, 1), (1/3, 0.2), (2/3, 0.1), (1, 0): gaps 0, 0.467, 0.233, 0.
        let f = [m(1.0, 0.5), m(2.0, 0.1), m(3.0, 0.05), m(4.0, 0.0)];
        assert_eq!(knee(&f), Some(1));
        // A straight front: every gap is 0, the tie goes to fewer changes.
        let f = [m(1.0, 0.3), m(2.0, 0.2), m(3.0, 0.1)];
        assert_eq!(knee(&f), Some(0));
        // The knee late on the front.
        let f = [
            m(1.0, 0.9),
            m(2.0, 0.85),
            m(3.0, 0.8),
            m(4.0, 0.1),
            m(9.0, 0.05),
        ];
        assert_eq!(knee(&f), Some(3));
        // Two invaders: no interior point, fewest changes.
        assert_eq!(knee(&[m(2.0, 0.4), m(5.0, 0.1)]), Some(0));
        // The penalty point is not a member of the trade-off.
        assert_eq!(knee(&[m(PENALTY, PENALTY)]), None);
        assert_eq!(knee(&[m(3.0, 0.2), m(PENALTY, PENALTY)]), Some(0));
    }

    #[test]
    fn the_same_m_where_the_fronts_allow_it() {
        // Knees at m = 2, 3 and 2; m = 2 is on all three fronts.
        let a = [m(1.0, 0.5), m(2.0, 0.1), m(3.0, 0.09), m(4.0, 0.08)];
        let b = [m(1.0, 0.6), m(2.0, 0.4), m(3.0, 0.1), m(5.0, 0.08)];
        let c = [m(1.0, 0.7), m(2.0, 0.2), m(4.0, 0.15), m(6.0, 0.1)];
        assert_eq!(knee(&b), Some(2));
        assert_eq!(select_members(&[&a, &b, &c]), vec![1, 1, 1]);
        // A front without that m keeps its own knee; one without invaders its member 0.
        // Here m = 3 (the knee of d) is on two fronts, m = 2 (the knee of a) on one, so
        // a gives its member at m = 3.
        let d = [m(3.0, 0.3), m(4.0, 0.2), m(5.0, 0.1)];
        let e = [m(PENALTY, PENALTY)];
        assert_eq!(knee(&d), Some(0));
        assert_eq!(select_members(&[&a, &d, &e]), vec![2, 0, 0]);
        let f = [m(7.0, 0.3), m(8.0, 0.2)];
        assert_eq!(select_members(&[&a, &f]), vec![1, 0]);
        // Equal counts: the candidate closest to the knees (m = 4: 2 + 0 + 0 against
        // m = 2: 0 + 2 + 2); the first front has no member at 4 and keeps its knee.
        let g = [m(2.0, 0.5), m(3.0, 0.2)];
        let h = [m(1.0, 0.9), m(2.0, 0.85), m(4.0, 0.1), m(8.0, 0.05)];
        let k = [m(4.0, 0.5), m(5.0, 0.3)];
        assert_eq!(knee(&h), Some(2));
        assert_eq!(select_members(&[&g, &h, &k]), vec![0, 2, 0]);
    }
}
