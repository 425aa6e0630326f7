//! A defender without inference: it guards the goal it is closest to losing.

use super::{Belief, Scene, MAX_GOALS};
use crate::game::CAPTURE_RADIUS;
use crate::optimal::{Boundary, BoundaryModel};

/// No inference about the invader's intent. Each step the defender defends the goal whose
/// margin
///
/// `M_j = t_I(G_j) - t_D(G_j)`
///
/// is smallest: the invader's time to reach goal `j` minus the defender's time to bring
/// its capture disc there, for point agents moving straight at full speed. The times come
/// from the optimal strategy's dominance-region boundary ([`Boundary::margin`], docs/MODEL.md,
/// "Optimal strategy"), which is `v_D (t_D - t_I)`, so `M_j = -margin(G_j) / v_D`: with
/// equal speeds and a superior defender the straight-line times `|G - I| / v_I - |G - D| / v_D`
/// (the bisector and Apollonius circle ignore the capture radius), with a superior
/// invader the Cartesian oval's `|G - I| / v_I - (|G - D| - rho) / v_D`. A negative margin
/// means the invader would win a race to that goal. Ties go to the lower goal number; an
/// invader already inside the capture disc makes every margin its distance to the goal,
/// so the nearest goal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Guard {
    v_invader: f64,
    v_defender: f64,
    margins: [f64; MAX_GOALS],
    current: usize,
}

impl Guard {
    /// The model for an invader of speed `v_invader` and a defender of speed `v_defender`.
    pub fn new(v_invader: f64, v_defender: f64) -> Guard {
        Guard {
            v_invader,
            v_defender,
            margins: [0.0; MAX_GOALS],
            current: 0,
        }
    }

    /// The margins `M_j` of the last step, in seconds.
    pub fn margins(&self) -> &[f64; MAX_GOALS] {
        &self.margins
    }

    fn decide(&mut self, s: &Scene) -> usize {
        let n = s.goals.len().min(MAX_GOALS);
        // Positions the optimal strategy rejects (not finite, or the cars on top of each
        // other) keep the last decision.
        if let Ok(b) = Boundary::new(
            s.invader,
            s.defender,
            self.v_invader,
            self.v_defender,
            CAPTURE_RADIUS,
            BoundaryModel::Spec,
        ) {
            for j in 0..n {
                self.margins[j] = -b.margin(&s.goals[j]) / self.v_defender;
            }
            self.current = super::argmin(&self.margins[..n]);
        }
        self.current
    }
}

impl Belief for Guard {
    fn reset(&mut self, s: &Scene) -> usize {
        self.current = 0;
        self.decide(s)
    }

    fn update(&mut self, s: &Scene) -> usize {
        self.decide(s)
    }

    fn current(&self) -> usize {
        self.current
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::{test_goals, Point};

    #[test]
    fn equal_speeds_race_by_hand() {
        // The test start: I = (5, 5), D = (30, 30), speeds 1.
        let goals = test_goals();
        let (i, d) = (Point::new(5.0, 5.0), Point::new(30.0, 30.0));
        let mut b = Guard::new(1.0, 1.0);
        b.reset(&Scene::new(i, d, &goals));
        // G1 (10, 40): |G-I| = sqrt(25 + 1225), |G-D| = sqrt(400 + 100).
        let m1 = libm::sqrt(1250.0) - libm::sqrt(500.0);
        // G2 (25, 25): sqrt(800) - sqrt(50); G3 mirrors G1.
        let m2 = libm::sqrt(800.0) - libm::sqrt(50.0);
        assert!((b.margins()[0] - m1).abs() < 1e-12);
        assert!((b.margins()[1] - m2).abs() < 1e-12);
        assert!((b.margins()[2] - m1).abs() < 1e-12);
        // m1 = 13.03 < m2 = 21.21; G1 and G3 tie, the lower goal.
        assert_eq!(b.current(), 0);
        // Move the invader toward G3: G3's margin drops below G1's.
        assert_eq!(b.update(&Scene::new(Point::new(8.0, 5.0), d, &goals)), 2);
    }

    #[test]
    fn superior_invader_counts_the_capture_radius() {
        let goals = [Point::new(0.0, 10.0), Point::new(10.0, 0.0)];
        let (i, d) = (Point::new(0.0, 0.0), Point::new(20.0, 0.0));
        let mut b = Guard::new(1.1, 1.0);
        b.reset(&Scene::new(i, d, &goals));
        // Goal 0: 10 / 1.1 - (sqrt(500) - 1); goal 1: 10 / 1.1 - (10 - 1).
        let m0 = 10.0 / 1.1 - (libm::sqrt(500.0) - 1.0);
        let m1 = 10.0 / 1.1 - 9.0;
        assert!((b.margins()[0] - m0).abs() < 1e-12);
        assert!((b.margins()[1] - m1).abs() < 1e-12);
        assert_eq!(b.current(), 0);
    }
}
