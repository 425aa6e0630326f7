//! The paper's belief (eq. 13): the goal the invader's distance shrank most toward.

use super::{argmin, Belief, Scene, MAX_GOALS};

/// Eq. 13: first the goal nearest to the invader, then the goal whose distance to the
/// invader decreased most during the last step,
///
/// `b(t) = argmin_j [d_j(t) - d_j(t-1)]`,
///
/// with `d_j` the invader's distance to goal `j`; ties go to the lower goal number.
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
    fn reset(&mut self, s: &Scene) -> usize {
        let d = s.distances();
        self.prev[..d.len()].copy_from_slice(d);
        self.current = argmin(d);
        self.current
    }

    #[inline]
    fn update(&mut self, s: &Scene) -> usize {
        self.update_distances(s.distances())
    }

    fn current(&self) -> usize {
        self.current
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::{test_goals, Point};

    fn at(p: Point, goals: &[Point]) -> Scene<'_> {
        Scene::new(p, Point::new(30.0, 30.0), goals)
    }

    #[test]
    fn first_step_is_the_nearest_goal() {
        let goals = test_goals();
        let mut b = DistanceDecrease::default();
        // From the test start (5, 5): G2 (25, 25) is 28.3 away, G1 and G3 35.4.
        assert_eq!(b.reset(&at(Point::new(5.0, 5.0), &goals)), 1);
        assert_eq!(b.current(), 1);
        assert_eq!(b.reset(&at(Point::new(12.0, 38.0), &goals)), 0);
    }

    #[test]
    fn follows_the_fastest_decrease() {
        let goals = test_goals();
        let mut b = DistanceDecrease::default();
        let mut p = Point::new(5.0, 5.0);
        b.reset(&at(p, &goals));
        // Heading straight up: G1 (10, 40) gets closer fastest.
        p.y += 0.1;
        assert_eq!(b.update(&at(p, &goals)), 0);
        // Then straight right: G3 (40, 10).
        p.x += 0.1;
        assert_eq!(b.update(&at(p, &goals)), 2);
        // Then along the diagonal: G2.
        p += Point::new(0.07, 0.07);
        assert_eq!(b.update(&at(p, &goals)), 1);
        // Standing still: every change is 0, a tie, so the lowest goal wins.
        assert_eq!(b.update(&at(p, &goals)), 0);
    }

    #[test]
    fn ties_go_to_the_lower_goal() {
        let goals = [Point::new(0.0, 10.0), Point::new(10.0, 10.0)];
        let mut b = DistanceDecrease::default();
        let mut p = Point::new(5.0, 0.0);
        assert_eq!(b.reset(&at(p, &goals)), 0);
        p.y += 0.5;
        assert_eq!(b.update(&at(p, &goals)), 0);
        p.x += 0.5; // now closer to goal 2's side
        assert_eq!(b.update(&at(p, &goals)), 1);
    }
}
