//! The optimal strategy against a brute-force grid search over random configurations.
//!
//! The brute force knows nothing of the curves: it classifies grid points by the dominance
//! inequality written from the speeds (`(|P - D| - rho) / v_D > |P - I| / v_I`, with the
//! capture radius where the model uses it), takes the cells whose corners disagree as the
//! boundary cells, and finds those nearest the goal, first on a coarse grid around the
//! goal, then on a fine grid (step <= 0.02) inside the coarse candidates. The nearest
//! boundary point lies within half a cell diagonal of some boundary cell centre, so the
//! distances must agree to about one fine step, the library's point must lie in the band of
//! near-optimal boundary cells and near that band's centroid.

use std::collections::HashSet;

use feint::optimal::{solve_with, BoundaryModel, Solution};
use feint::rng::{rng_from_seed, uniform, Rng};
use feint::Point;

const FINE: f64 = 0.02;

struct Case {
    i: Point,
    d: Point,
    vi: f64,
    vd: f64,
    rho: f64,
    g: Point,
    model: BoundaryModel,
}

impl Case {
    /// The capture radius the model accounts for (docs/MODEL.md, "Optimal strategy": only the superior invader's oval).
    fn rho_used(&self) -> f64 {
        match self.model {
            BoundaryModel::Spec if self.vd >= self.vi => 0.0,
            _ => self.rho,
        }
    }

    /// Defender's time minus invader's time to `p`: positive in the invader's region.
    fn margin(&self, p: &Point) -> f64 {
        ((p - self.d).norm() - self.rho_used()) / self.vd - (p - self.i).norm() / self.vi
    }

    fn invader(&self, p: &Point) -> bool {
        self.margin(p) > 0.0
    }
}

/// What the brute force finds.
struct Found {
    /// Distance from the goal to the nearest boundary cell centre.
    dist: f64,
    /// Centres of the boundary cells at most `dist + 2 h2` from the goal: the band of the
    /// boundary that the grid cannot tell from the optimum.
    band: Vec<Point>,
    /// The fine step.
    h2: f64,
}

/// Brute-force nearest boundary point.
fn brute_force(c: &Case) -> Found {
    let g = c.g;
    // Upper bound: the invader's start is in its region, the goal is not; bisect the
    // segment between them for the boundary.
    let (mut a, mut b) = (0.0f64, 1.0f64); // along g -> i; at 0 defender's, at 1 invader's
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if c.invader(&(g + (c.i - g) * m)) {
            b = m;
        } else {
            a = m;
        }
    }
    let ub = (c.i - g).norm() * b;

    // Coarse grid centred on the goal.
    let h1 = (ub / 100.0).clamp(0.005, 0.5);
    let n = ((ub + 2.0 * h1) / h1).ceil() as i64;
    let side = (2 * n + 1) as usize;
    let at = |ix: i64, iy: i64| g + Point::new(ix as f64 * h1, iy as f64 * h1);
    let mut cls = vec![false; side * side];
    for iy in -n..=n {
        for ix in -n..=n {
            cls[((iy + n) as usize) * side + (ix + n) as usize] = c.invader(&at(ix, iy));
        }
    }
    let idx = |ix: i64, iy: i64| ((iy + n) as usize) * side + (ix + n) as usize;
    let mut cells = Vec::new();
    for iy in -n..n {
        for ix in -n..n {
            let k = [
                idx(ix, iy),
                idx(ix + 1, iy),
                idx(ix, iy + 1),
                idx(ix + 1, iy + 1),
            ];
            let inv = k.iter().filter(|&&j| cls[j]).count();
            if inv != 0 && inv != 4 {
                let centre = at(ix, iy) + Point::new(0.5 * h1, 0.5 * h1);
                cells.push((ix, iy, (centre - g).norm()));
            }
        }
    }
    assert!(!cells.is_empty(), "no coarse boundary cell (ub = {ub})");
    let dc = cells.iter().map(|c| c.2).fold(f64::INFINITY, f64::min);
    // Candidates and their neighbours (a curve may cut a cell's corner without a sign
    // change at its corners).
    let mut cand = HashSet::new();
    for &(ix, iy, dist) in &cells {
        if dist <= dc + 2.0 * h1 * std::f64::consts::SQRT_2 {
            for dy in -1..=1 {
                for dx in -1..=1 {
                    cand.insert((ix + dx, iy + dy));
                }
            }
        }
    }
    // Fine grid inside each candidate coarse cell.
    let m = (h1 / FINE).ceil().max(1.0) as usize;
    let h2 = h1 / m as f64;
    let mut fine: Vec<(f64, Point)> = Vec::new();
    let mut row = vec![false; (m + 1) * (m + 1)];
    for &(ix, iy) in &cand {
        let o = at(ix, iy);
        for v in 0..=m {
            for u in 0..=m {
                row[v * (m + 1) + u] = c.invader(&(o + Point::new(u as f64 * h2, v as f64 * h2)));
            }
        }
        for v in 0..m {
            for u in 0..m {
                let k = [
                    row[v * (m + 1) + u],
                    row[v * (m + 1) + u + 1],
                    row[(v + 1) * (m + 1) + u],
                    row[(v + 1) * (m + 1) + u + 1],
                ];
                let inv = k.iter().filter(|&&x| x).count();
                if inv != 0 && inv != 4 {
                    let centre = o + Point::new((u as f64 + 0.5) * h2, (v as f64 + 0.5) * h2);
                    fine.push(((centre - g).norm(), centre));
                }
            }
        }
    }
    let df = fine.iter().map(|x| x.0).fold(f64::INFINITY, f64::min);
    let band = fine
        .iter()
        .filter(|x| x.0 <= df + 2.0 * h2)
        .map(|x| x.1)
        .collect();
    Found { dist: df, band, h2 }
}

fn random_case(rng: &mut Rng, vi: f64, vd: f64, model: BoundaryModel) -> Case {
    loop {
        let p = |rng: &mut Rng| Point::new(uniform(rng, 0.0, 50.0), uniform(rng, 0.0, 50.0));
        let (i, d, g) = (p(rng), p(rng), p(rng));
        if (i - d).norm() > 1.5 {
            return Case {
                i,
                d,
                vi,
                vd,
                rho: 1.0,
                g,
                model,
            };
        }
    }
}

/// Returns (1 if a capture was checked, the centroid error of the band).
fn check(c: &Case, rng: &mut Rng) -> (usize, f64) {
    let s: Solution = solve_with(c.i, c.d, c.vi, c.vd, c.rho, c.g, c.model).expect("valid");
    // The dominance test agrees with the inequality at random points of the field.
    for _ in 0..50 {
        let q = Point::new(uniform(rng, 0.0, 50.0), uniform(rng, 0.0, 50.0));
        if c.margin(&q).abs() > 1e-12 {
            assert_eq!(
                s.boundary.invader_dominates(&q),
                c.invader(&q),
                "dominance at {q:?}"
            );
        }
    }
    let want_win = c.invader(&c.g);
    assert_eq!(s.invader_wins, want_win, "classification of the goal");
    if want_win {
        assert!(s.capture_point.is_none());
        return (0, 0.0);
    }
    let p = s.capture_point.expect("a capture");
    // On the boundary: the two arrival times agree.
    assert!(
        c.margin(&p).abs() < 1e-9,
        "margin {} at {p:?}",
        c.margin(&p)
    );
    let found = brute_force(c);
    let (df, h2) = (found.dist, found.h2);
    let dp = (p - c.g).norm();
    // The nearest boundary point is within half a cell diagonal of a boundary cell centre,
    // and every boundary cell centre is within half a diagonal of a boundary point:
    // |d* - df| <= h2 / sqrt 2. Allow one fine step.
    assert!(
        (dp - df).abs() <= FINE + 1e-9,
        "distance {dp} vs brute force {df} (p = {p:?})"
    );
    // Location: the library's point lies in the band of near-optimal boundary cells ...
    let near = found
        .band
        .iter()
        .map(|q| (q - p).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(
        near <= 2.0 * h2,
        "{p:?} is {near} from the brute force's near-optimal cells"
    );
    // ... and near its centroid (the band is symmetric about the optimum to first order).
    let n = found.band.len() as f64;
    let centroid = found.band.iter().fold(Point::new(0.0, 0.0), |a, q| a + q) / n;
    let err = (centroid - p).norm();
    // Lattice effects shift the band's centroid by a few fine steps.
    assert!(
        err <= 10.0 * FINE,
        "{p:?} is {err} from the centroid {centroid:?} of the near-optimal cells"
    );
    (1, err)
}

fn run(seed: u64, vi: f64, vd: f64, model: BoundaryModel, n: usize) {
    let mut rng = rng_from_seed(seed);
    let (mut captures, mut worst) = (0, 0.0f64);
    for _ in 0..n {
        let c = random_case(&mut rng, vi, vd, model);
        let (a, err) = check(&c, &mut rng);
        captures += a;
        worst = worst.max(err);
    }
    println!("{model:?} vi={vi} vd={vd}: {n} cases, {captures} captures, worst centroid error {worst:.4}");
    assert!(captures >= n / 10, "too few captures to test: {captures}");
}

#[test]
fn equal_speeds_spec() {
    run(1, 1.0, 1.0, BoundaryModel::Spec, 100);
}

#[test]
fn superior_invader_spec() {
    run(2, 1.1, 1.0, BoundaryModel::Spec, 150);
}

#[test]
fn superior_defender_spec() {
    run(3, 1.0, 1.1, BoundaryModel::Spec, 100);
}

#[test]
fn equal_speeds_rho_aware() {
    run(4, 1.0, 1.0, BoundaryModel::RhoAware, 100);
}

#[test]
fn superior_defender_rho_aware() {
    run(5, 1.0, 1.1, BoundaryModel::RhoAware, 100);
}

#[test]
fn strong_speed_ratios() {
    // Far from the paper's ratios the ovals are small and strongly curved.
    run(6, 2.0, 1.0, BoundaryModel::Spec, 150);
    run(7, 1.0, 2.0, BoundaryModel::RhoAware, 40);
    run(8, 1.0, 2.0, BoundaryModel::Spec, 40);
}
