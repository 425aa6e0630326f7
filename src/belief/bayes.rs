//! Inverse planning: a posterior over the goals from the invader's direction of travel.

use super::{argmin, Belief, Scene, MAX_GOALS};
use crate::game::Point;

/// A Bayesian observer that assumes the invader heads, noisily, for its goal. From a
/// uniform prior `p_j(0) = 1/n`, each step multiplies goal `j`'s weight by a likelihood
/// and normalises:
///
/// `p_j(t) = p_j(t-1)^(1 - forget) exp(kappa cos theta_j) / sum_k (same for k)`,
///
/// where `theta_j` is the angle between the invader's velocity over the last step (its
/// displacement) and the bearing from its new position to goal `j`, and `kappa >= 0` is
/// how sharply the observer trusts the direction (`kappa = 0` never learns). The belief is
/// `argmax_j p_j(t)`, ties to the lower goal number; the first belief, from the flat
/// prior, is the nearest goal (eq. 13's first step). An invader that did not move, or
/// stands on a goal, gives `cos theta = 0` for that goal: no evidence.
///
/// `forget` in `[0, 1]` is how much of the old evidence each step drops: with `forget = 0`
/// (the default) evidence accumulates for the whole game, so after a long feint the
/// posterior takes about as long to come back; with `forget = 1` only the last step
/// counts. In log weights it is `ln w_j(t) = (1 - forget) ln w_j(t-1) + kappa cos theta_j`.
///
/// The weights are kept as logarithms (`ln p_j` up to a constant, shifted so the largest
/// is 0), which is the same product without underflow in a long game.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bayes {
    kappa: f64,
    /// `1 - forget`, the weight of the old evidence.
    keep: f64,
    n: usize,
    log_w: [f64; MAX_GOALS],
    posterior: [f64; MAX_GOALS],
    last: Point,
    current: usize,
}

impl Bayes {
    /// The model with concentration `kappa` (finite, `>= 0`) that never forgets.
    pub fn new(kappa: f64) -> Bayes {
        Bayes::forgetting(kappa, 0.0)
    }

    /// The model with concentration `kappa` (finite, `>= 0`) and forgetting rate `forget`
    /// (in `[0, 1]`; both checked by [`super::Defender::parse`]).
    pub fn forgetting(kappa: f64, forget: f64) -> Bayes {
        Bayes {
            kappa,
            keep: 1.0 - forget,
            n: 0,
            log_w: [0.0; MAX_GOALS],
            posterior: [0.0; MAX_GOALS],
            last: Point::new(0.0, 0.0),
            current: 0,
        }
    }

    /// The posterior over the goals (one value per goal, summing to 1).
    pub fn posterior(&self) -> &[f64] {
        &self.posterior[..self.n]
    }

    fn normalise(&mut self) {
        let n = self.n;
        let max = self.log_w[..n]
            .iter()
            .fold(f64::NEG_INFINITY, |m, &w| m.max(w));
        let mut sum = 0.0;
        for j in 0..n {
            self.log_w[j] -= max;
            self.posterior[j] = libm::exp(self.log_w[j]);
            sum += self.posterior[j];
        }
        for p in &mut self.posterior[..n] {
            *p /= sum;
        }
    }
}

/// `cos` of the angle between `v` and `w`; 0 when either is the zero vector.
fn cos_between(v: Point, w: Point) -> f64 {
    let nv = libm::sqrt(v.x * v.x + v.y * v.y);
    let nw = libm::sqrt(w.x * w.x + w.y * w.y);
    if nv > 0.0 && nw > 0.0 {
        ((v.x * w.x + v.y * w.y) / (nv * nw)).clamp(-1.0, 1.0)
    } else {
        0.0
    }
}

impl Belief for Bayes {
    fn reset(&mut self, s: &Scene) -> usize {
        self.n = s.goals.len().min(MAX_GOALS);
        self.log_w = [0.0; MAX_GOALS];
        self.normalise();
        self.last = s.invader;
        self.current = argmin(s.distances());
        self.current
    }

    fn update(&mut self, s: &Scene) -> usize {
        let v = Point::new(s.invader.x - self.last.x, s.invader.y - self.last.y);
        self.last = s.invader;
        for j in 0..self.n {
            let g = s.goals[j];
            let to_goal = Point::new(g.x - s.invader.x, g.y - s.invader.y);
            // `keep` is exactly 1 when nothing is forgotten, so that is the plain sum.
            self.log_w[j] = self.keep * self.log_w[j] + self.kappa * cos_between(v, to_goal);
        }
        self.normalise();
        let mut best = 0;
        for j in 1..self.n {
            if self.posterior[j] > self.posterior[best] {
                best = j;
            }
        }
        self.current = best;
        self.current
    }

    fn current(&self) -> usize {
        self.current
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_step_by_hand() {
        // Goals up, right and down-left of the origin; the invader steps up by 1.
        let goals = [
            Point::new(0.0, 11.0),
            Point::new(10.0, 1.0),
            Point::new(-10.0, -9.0),
        ];
        let def = Point::new(20.0, 20.0);
        let mut b = Bayes::new(2.0);
        // Flat prior; the nearest goal is goal 1 (sqrt(101) < 11 < sqrt(181)).
        assert_eq!(b.reset(&Scene::new(Point::new(0.0, 0.0), def, &goals)), 1);
        for p in b.posterior() {
            assert!((p - 1.0 / 3.0).abs() < 1e-15);
        }
        // From (0, 1) the bearings to the goals are at 0, 90 and 135 degrees from the
        // step: cos = 1, 0, -1/sqrt(2); weights e^2, 1, e^(-sqrt 2), normalised.
        assert_eq!(b.update(&Scene::new(Point::new(0.0, 1.0), def, &goals)), 0);
        let w = [
            libm::exp(2.0),
            1.0,
            libm::exp(-2.0 / std::f64::consts::SQRT_2),
        ];
        let sum: f64 = w.iter().sum();
        for j in 0..3 {
            assert!((b.posterior()[j] - w[j] / sum).abs() < 1e-12, "goal {j}");
        }
        // Standing still is no evidence: the posterior stays.
        let before = b.posterior().to_vec();
        assert_eq!(b.update(&Scene::new(Point::new(0.0, 1.0), def, &goals)), 0);
        for j in 0..3 {
            assert!((b.posterior()[j] - before[j]).abs() < 1e-15);
        }
    }

    #[test]
    fn evidence_accumulates_and_can_be_overturned() {
        // Two goals symmetric about the y axis; the invader goes right 3 steps, then left.
        let goals = [Point::new(-10.0, 10.0), Point::new(10.0, 10.0)];
        let def = Point::new(0.0, 30.0);
        let mut b = Bayes::new(1.0);
        let mut p = Point::new(0.0, 0.0);
        b.reset(&Scene::new(p, def, &goals));
        for _ in 0..3 {
            p.x += 0.1;
            assert_eq!(b.update(&Scene::new(p, def, &goals)), 1);
        }
        // One step back left: each goal's cos changes sign but the three steps of
        // evidence for goal 1 outweigh one against it.
        p.x -= 0.1;
        assert_eq!(b.update(&Scene::new(p, def, &goals)), 1);
        for _ in 0..4 {
            p.x -= 0.1;
            b.update(&Scene::new(p, def, &goals));
        }
        assert_eq!(b.current(), 0);
        let s: f64 = b.posterior().iter().sum();
        assert!((s - 1.0).abs() < 1e-15);
    }

    #[test]
    fn forgetting_by_hand() {
        // Two goals, left-up and right-up; the invader steps right twice, then left once.
        let goals = [Point::new(-10.0, 10.0), Point::new(10.0, 10.0)];
        let def = Point::new(0.0, 30.0);
        let (kappa, forget) = (1.0, 0.5);
        let mut b = Bayes::forgetting(kappa, forget);
        let mut p = Point::new(0.0, 0.0);
        b.reset(&Scene::new(p, def, &goals));
        // ln w after each step, by hand: shift = max, so the larger weight is 0.
        let cos =
            |p: Point, g: Point, v: Point| super::cos_between(v, Point::new(g.x - p.x, g.y - p.y));
        let mut lw = [0.0f64; 2];
        for (dx, want) in [(1.0, 1), (1.0, 1), (-1.0, 0)] {
            p.x += dx;
            let v = Point::new(dx, 0.0);
            for j in 0..2 {
                lw[j] = (1.0 - forget) * lw[j] + kappa * cos(p, goals[j], v);
            }
            let m = lw[0].max(lw[1]);
            lw = [lw[0] - m, lw[1] - m];
            assert_eq!(b.update(&Scene::new(p, def, &goals)), want, "step {dx}");
            let z = libm::exp(lw[0]) + libm::exp(lw[1]);
            for j in 0..2 {
                assert!((b.posterior()[j] - libm::exp(lw[j]) / z).abs() < 1e-12);
            }
        }
        // Without forgetting, two steps of evidence for goal 1 outweigh one against it.
        let mut n = Bayes::new(kappa);
        let mut p = Point::new(0.0, 0.0);
        n.reset(&Scene::new(p, def, &goals));
        for dx in [1.0, 1.0, -1.0] {
            p.x += dx;
            n.update(&Scene::new(p, def, &goals));
        }
        assert_eq!(n.current(), 1);
        // forget = 0 is the plain accumulation, bit for bit.
        assert_eq!(Bayes::forgetting(kappa, 0.0), Bayes::new(kappa));
    }

    #[test]
    fn zero_kappa_never_learns() {
        let goals = crate::game::test_goals();
        let def = Point::new(30.0, 30.0);
        let mut b = Bayes::new(0.0);
        b.reset(&Scene::new(Point::new(5.0, 5.0), def, &goals));
        b.update(&Scene::new(Point::new(5.0, 6.0), def, &goals));
        assert_eq!(b.current(), 0);
        assert!(b.posterior().iter().all(|&p| (p - 1.0 / 3.0).abs() < 1e-15));
    }
}
