//! The defender's belief about the invader's true goal (its higher-level policy, docs/MODEL.md, "Belief").
//!
//! Belief models sit behind [`Belief`] so other defenders (an optimal-strategy defender,
//! smarter belief functions) can be swapped in without touching the game loop.

use crate::game::{dist, Point};

/// The largest number of goals a belief model tracks without allocating.
pub use crate::game::MAX_GOALS;

/// A belief model: which goal (0-based) the defender thinks the invader is heading for.
pub trait Belief {
    /// The belief at the first step, from the invader's start position.
    fn reset(&mut self, invader: &Point, goals: &[Point]) -> usize;
    /// The belief after the invader moved to `invader` in the last step.
    fn update(&mut self, invader: &Point, goals: &[Point]) -> usize;
    /// The current belief.
    fn current(&self) -> usize;
}

/// Eq. 13: first the goal nearest to the invader, then the goal whose distance to the
/// invader decreased most during the last step (`argmin_j d_j(t) - d_j(t-1)`); ties go to
/// the lower goal number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistanceDecrease {
    prev: [f64; MAX_GOALS],
    current: usize,
}

impl Default for DistanceDecrease {
    fn default() -> Self {
        DistanceDecrease {
            prev: [0.0; MAX_GOALS],
            current: 0,
        }
    }
}

/// Index of the smallest value; the first one wins ties.
#[inline]
fn argmin(v: &[f64]) -> usize {
    let mut best = 0;
    for j in 1..v.len() {
        if v[j] < v[best] {
            best = j;
        }
    }
    best
}

impl DistanceDecrease {
    /// [`Belief::update`] from the invader's distance to each goal (at most
    /// [`MAX_GOALS`]), when the game has measured them already.
    #[inline]
    pub fn update_distances(&mut self, d: &[f64]) -> usize {
        let n = d.len().min(MAX_GOALS);
        let mut change = [0.0; MAX_GOALS];
        for j in 0..n {
            change[j] = d[j] - self.prev[j];
            self.prev[j] = d[j];
        }
        self.current = argmin(&change[..n]);
        self.current
    }
}

impl Belief for DistanceDecrease {
    fn reset(&mut self, invader: &Point, goals: &[Point]) -> usize {
        let n = goals.len().min(MAX_GOALS);
        for j in 0..n {
            self.prev[j] = dist(invader, &goals[j]);
        }
        self.current = argmin(&self.prev[..n]);
        self.current
    }

    #[inline]
    fn update(&mut self, invader: &Point, goals: &[Point]) -> usize {
        let n = goals.len().min(MAX_GOALS);
        let mut d = [0.0; MAX_GOALS];
        for j in 0..n {
            d[j] = dist(invader, &goals[j]);
        }
        self.update_distances(&d[..n])
    }

    fn current(&self) -> usize {
        self.current
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::test_goals;

    #[test]
    fn first_step_is_the_nearest_goal() {
        let goals = test_goals();
        let mut b = DistanceDecrease::default();
        // From the test start (5, 5): G2 (25, 25) is 28.3 away, G1 and G3 35.4.
        assert_eq!(b.reset(&Point::new(5.0, 5.0), &goals), 1);
        assert_eq!(b.current(), 1);
        assert_eq!(b.reset(&Point::new(12.0, 38.0), &goals), 0);
    }

    #[test]
    fn follows_the_fastest_decrease() {
        let goals = test_goals();
        let mut b = DistanceDecrease::default();
        let mut p = Point::new(5.0, 5.0);
        b.reset(&p, &goals);
        // Heading straight up: G1 (10, 40) gets closer fastest.
        p.y += 0.1;
        assert_eq!(b.update(&p, &goals), 0);
        // Then straight right: G3 (40, 10).
        p.x += 0.1;
        assert_eq!(b.update(&p, &goals), 2);
        // Then along the diagonal: G2.
        p += Point::new(0.07, 0.07);
        assert_eq!(b.update(&p, &goals), 1);
        // Standing still: every change is 0, a tie, so the lowest goal wins.
        assert_eq!(b.update(&p, &goals), 0);
    }

    #[test]
    fn ties_go_to_the_lower_goal() {
        let goals = [Point::new(0.0, 10.0), Point::new(10.0, 10.0)];
        let mut b = DistanceDecrease::default();
        let mut p = Point::new(5.0, 0.0);
        assert_eq!(b.reset(&p, &goals), 0);
        p.y += 0.5;
        assert_eq!(b.update(&p, &goals), 0);
        p.x += 0.5; // now closer to goal 2's side
        assert_eq!(b.update(&p, &goals), 1);
    }
}
