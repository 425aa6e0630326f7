//! Non-dominated sorting: Deb's fast non-dominated sort for any number of objectives and
//! an `O(N log N)` sweep for two.
//!
//! Both return the same [`Fronts`]: front `k` holds the points dominated only by points of
//! fronts `0..k`, each front's indices in ascending order. Identical points share a front
//! (neither dominates the other). Objective values must not be NaN.
//!
//! ## References
//! - K. Deb, A. Pratap, S. Agarwal, T. Meyarivan, "A fast and elitist multiobjective genetic
//!   algorithm: NSGA-II", IEEE TEVC 6(2), 2002 (the fast non-dominated sort, section III-A).
//! - M. T. Jensen, "Reducing the run-time complexity of multiobjective EAs: the NSGA-II and
//!   other algorithms", IEEE TEVC 7(5), 2003 (the two-objective sweep).

use std::cmp::Ordering;

use crate::moo::problem::dominates;

/// Points partitioned into non-dominated fronts.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Fronts {
    /// Point indices, front by front, ascending within a front.
    order: Vec<u32>,
    /// `starts[k]..starts[k + 1]` is front `k` in `order`.
    starts: Vec<u32>,
    /// The front index of every point.
    rank: Vec<u32>,
}

impl Fronts {
    /// The number of fronts.
    pub fn len(&self) -> usize {
        self.starts.len().saturating_sub(1)
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The point indices of front `k` (ascending).
    pub fn front(&self, k: usize) -> &[u32] {
        &self.order[self.starts[k] as usize..self.starts[k + 1] as usize]
    }

    /// The fronts, best first.
    pub fn iter(&self) -> impl Iterator<Item = &[u32]> + '_ {
        (0..self.len()).map(move |k| self.front(k))
    }

    /// The front index (rank) of every point.
    pub fn ranks(&self) -> &[u32] {
        &self.rank
    }

    /// The fronts as vectors of `usize` indices.
    pub fn to_vecs(&self) -> Vec<Vec<usize>> {
        self.iter()
            .map(|f| f.iter().map(|&i| i as usize).collect())
            .collect()
    }

    /// Rebuilds `order` and `starts` from `rank` (a counting sort by rank, stable in index).
    fn group_by_rank(&mut self, n_fronts: usize) {
        self.starts.clear();
        self.starts.resize(n_fronts + 1, 0);
        for &r in &self.rank {
            self.starts[r as usize + 1] += 1;
        }
        for k in 0..n_fronts {
            self.starts[k + 1] += self.starts[k];
        }
        self.order.clear();
        self.order.resize(self.rank.len(), 0);
        let mut next: Vec<u32> = self.starts[..n_fronts].to_vec();
        for (i, &r) in self.rank.iter().enumerate() {
            let slot = &mut next[r as usize];
            self.order[*slot as usize] = i as u32;
            *slot += 1;
        }
    }
}

/// Reusable buffers for repeated sorting (one per optimiser, so the hot loop does not
/// allocate).
#[derive(Clone, Debug, Default)]
pub struct Sorter {
    fronts: Fronts,
    count: Vec<u32>,
    dominated: Vec<Vec<u32>>,
    idx: Vec<u32>,
    last: Vec<(f64, f64)>,
}

/// A total order on objective values that treats `-0.0` and `0.0` as equal.
#[inline]
pub(crate) fn cmp_obj(a: f64, b: f64) -> Ordering {
    (a + 0.0).total_cmp(&(b + 0.0))
}

impl Sorter {
    /// A sorter with empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Sorts `objectives` (row-major, `n_obj` per point) with the fastest exact method:
    /// the sweep for two objectives, the efficient non-dominated sort otherwise. All
    /// methods give identical [`Fronts`].
    pub fn sort(&mut self, objectives: &[f64], n_obj: usize) -> &Fronts {
        if n_obj == 2 {
            self.sort_2d(objectives)
        } else {
            self.sort_ens(objectives, n_obj)
        }
    }

    /// The efficient non-dominated sort with sequential search (ENS-SS, Zhang et al.
    /// 2015): points in lexicographic order (so every dominator of a point comes before
    /// it) each join the first front none of whose members dominates them. `O(M N^2)` in
    /// the worst case like Deb's, without the domination lists, and far fewer comparisons
    /// in practice.
    ///
    /// ## References
    /// - X. Zhang, Y. Tian, R. Cheng, Y. Jin, "An efficient approach to nondominated
    ///   sorting for evolutionary multiobjective optimization", IEEE TEVC 19(2), 2015.
    pub fn sort_ens(&mut self, objectives: &[f64], n_obj: usize) -> &Fronts {
        let n = objectives.len().checked_div(n_obj).unwrap_or(0);
        let row = |i: u32| &objectives[i as usize * n_obj..(i as usize + 1) * n_obj];
        self.idx.clear();
        self.idx.extend(0..n as u32);
        self.idx.sort_unstable_by(|&a, &b| {
            row(a)
                .iter()
                .zip(row(b))
                .map(|(&x, &y)| cmp_obj(x, y))
                .find(|o| o.is_ne())
                .unwrap_or(Ordering::Equal)
                .then(a.cmp(&b))
        });
        let rank = &mut self.fronts.rank;
        rank.clear();
        rank.resize(n, 0);
        // `dominated` doubles as the members of each front, in insertion order.
        let mut n_fronts = 0;
        for &p in &self.idx {
            let x = row(p);
            let mut k = 0;
            while k < n_fronts
                && self.dominated[k]
                    .iter()
                    .rev()
                    .any(|&q| dominates(row(q), x))
            {
                k += 1;
            }
            if k == n_fronts {
                if self.dominated.len() == n_fronts {
                    self.dominated.push(Vec::new());
                }
                self.dominated[k].clear();
                n_fronts += 1;
            }
            self.dominated[k].push(p);
            rank[p as usize] = k as u32;
        }
        self.fronts.group_by_rank(n_fronts);
        &self.fronts
    }

    /// Deb's fast non-dominated sort, `O(M N^2)` comparisons.
    pub fn sort_deb(&mut self, objectives: &[f64], n_obj: usize) -> &Fronts {
        let n = objectives.len().checked_div(n_obj).unwrap_or(0);
        self.count.clear();
        self.count.resize(n, 0);
        if self.dominated.len() < n {
            self.dominated.resize_with(n, Vec::new);
        }
        for d in &mut self.dominated[..n] {
            d.clear();
        }
        for i in 0..n {
            let a = &objectives[i * n_obj..(i + 1) * n_obj];
            for j in i + 1..n {
                let b = &objectives[j * n_obj..(j + 1) * n_obj];
                let (mut a_better, mut b_better) = (false, false);
                for (&x, &y) in a.iter().zip(b) {
                    a_better |= x < y;
                    b_better |= y < x;
                }
                if a_better && !b_better {
                    self.dominated[i].push(j as u32);
                    self.count[j] += 1;
                } else if b_better && !a_better {
                    self.dominated[j].push(i as u32);
                    self.count[i] += 1;
                }
            }
        }
        let rank = &mut self.fronts.rank;
        rank.clear();
        rank.resize(n, 0);
        // `idx` holds the current front, then the next one is appended after it.
        self.idx.clear();
        self.idx
            .extend((0..n as u32).filter(|&i| self.count[i as usize] == 0));
        let mut start = 0;
        let mut k = 0u32;
        while start < self.idx.len() {
            let end = self.idx.len();
            for p in start..end {
                let i = self.idx[p] as usize;
                rank[i] = k;
                for &j in &self.dominated[i] {
                    let c = &mut self.count[j as usize];
                    *c -= 1;
                    if *c == 0 {
                        self.idx.push(j);
                    }
                }
            }
            start = end;
            k += 1;
        }
        self.fronts.group_by_rank(k as usize);
        &self.fronts
    }

    /// The two-objective sweep, `O(N log N)`: points in lexicographic order each join the
    /// first front whose last member does not dominate them (found by binary search).
    pub fn sort_2d(&mut self, objectives: &[f64]) -> &Fronts {
        let n = objectives.len() / 2;
        self.idx.clear();
        self.idx.extend(0..n as u32);
        self.idx.sort_unstable_by(|&a, &b| {
            let (a, b) = (a as usize, b as usize);
            cmp_obj(objectives[2 * a], objectives[2 * b])
                .then(cmp_obj(objectives[2 * a + 1], objectives[2 * b + 1]))
                .then(a.cmp(&b))
        });
        let rank = &mut self.fronts.rank;
        rank.clear();
        rank.resize(n, 0);
        self.last.clear();
        for &i in &self.idx {
            let (x, y) = (objectives[2 * i as usize], objectives[2 * i as usize + 1]);
            // Every earlier point has f1 <= x, so the last member (lowest f2) of a front
            // dominates (x, y) iff its f2 is lower, or equal with a lower f1. That holds for
            // a prefix of the fronts.
            let k = self
                .last
                .partition_point(|&(lx, ly)| ly < y || (ly == y && lx < x));
            if k == self.last.len() {
                self.last.push((x, y));
            } else {
                self.last[k] = (x, y);
            }
            rank[i as usize] = k as u32;
        }
        let n_fronts = self.last.len();
        self.fronts.group_by_rank(n_fronts);
        &self.fronts
    }
}

/// The non-dominated fronts of `objectives` (row-major, `n_obj` per point), by the fastest
/// exact method.
///
/// # Example
/// ```
/// use feint::moo::non_dominated_sort;
/// let f = non_dominated_sort(&[1.0, 2.0, 2.0, 1.0, 2.0, 2.0, 1.0, 2.0], 2);
/// assert_eq!(f.to_vecs(), vec![vec![0, 1, 3], vec![2]]);
/// ```
pub fn non_dominated_sort(objectives: &[f64], n_obj: usize) -> Fronts {
    let mut s = Sorter::new();
    s.sort(objectives, n_obj);
    s.fronts
}

/// The non-dominated subset's indices (front 0) of a set of points, by brute force; a
/// reference for tests and small sets.
pub fn non_dominated_brute_force<P: AsRef<[f64]>>(points: &[P]) -> Vec<usize> {
    (0..points.len())
        .filter(|&i| {
            !points
                .iter()
                .any(|q| dominates(q.as_ref(), points[i].as_ref()))
        })
        .collect()
}
