//! Eq. 13 on smoothed distance changes: a defender that a single swerve does not turn.

use super::{argmin, Belief, Scene, MAX_GOALS};
use crate::game::DT;

/// Eq. 13 applied to exponentially weighted distance changes. With `c_j(t) = d_j(t) -
/// d_j(t-1)` the last step's change of the invader's distance to goal `j`,
///
/// `s_j(t) = s_j(t-1) + alpha (c_j(t) - s_j(t-1))`, `alpha = 1 - exp(-dt / tau)`,
/// `s_j(0) = 0`, and `b(t) = argmin_j s_j(t)`,
///
/// where `dt` is the game's step (0.1 s) and `tau` the time constant in seconds: a change
/// older than `tau` weighs `1/e` of a new one. The first belief is the nearest goal, as in
/// eq. 13, and ties go to the lower goal number. `tau = 0` gives `alpha = 1`, eq. 13 itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Smoothed {
    alpha: f64,
    prev: [f64; MAX_GOALS],
    smooth: [f64; MAX_GOALS],
    current: usize,
}

impl Smoothed {
    /// The model with time constant `tau` seconds (finite, `>= 0`; checked by
    /// [`super::Defender::parse`]).
    pub fn new(tau: f64) -> Smoothed {
        let alpha = if tau > 0.0 {
            1.0 - libm::exp(-DT / tau)
        } else {
            1.0
        };
        Smoothed {
            alpha,
            prev: [0.0; MAX_GOALS],
            smooth: [0.0; MAX_GOALS],
            current: 0,
        }
    }

    /// The smoothed distance changes `s_j`.
    pub fn smoothed(&self) -> &[f64; MAX_GOALS] {
        &self.smooth
    }
}

impl Belief for Smoothed {
    fn reset(&mut self, s: &Scene) -> usize {
        let d = s.distances();
        self.prev[..d.len()].copy_from_slice(d);
        self.smooth = [0.0; MAX_GOALS];
        self.current = argmin(d);
        self.current
    }

    fn update(&mut self, s: &Scene) -> usize {
        let d = s.distances();
        for (j, &dj) in d.iter().enumerate() {
            let c = dj - self.prev[j];
            self.prev[j] = dj;
            self.smooth[j] += self.alpha * (c - self.smooth[j]);
        }
        self.current = argmin(&self.smooth[..d.len()]);
        self.current
    }

    fn current(&self) -> usize {
        self.current
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::{dist, Point};

    #[test]
    fn a_short_swerve_does_not_turn_it() {
        // Goals straight up and straight right of the invader, 10 away.
        let goals = [Point::new(0.0, 10.0), Point::new(10.0, 0.0)];
        let def = Point::new(20.0, 20.0);
        let tau = DT / std::f64::consts::LN_2; // alpha = 1/2
        let mut b = Smoothed::new(tau);
        assert!((b.alpha - 0.5).abs() < 1e-15);
        let mut p = Point::new(0.0, 0.0);
        // Both goals 10 away: a tie, the lower goal.
        assert_eq!(b.reset(&Scene::new(p, def, &goals)), 0);
        // Up by 1: c = (9 - 10, sqrt(101) - 10), s = alpha c = c / 2 (up to alpha's rounding).
        p.y += 1.0;
        assert_eq!(b.update(&Scene::new(p, def, &goals)), 0);
        let r101 = libm::sqrt(101.0);
        assert!((b.smoothed()[0] + 0.5).abs() < 1e-15);
        assert!((b.smoothed()[1] - 0.5 * (r101 - 10.0)).abs() < 1e-15);
        // Then right by 0.2: goal 1 now gets closer faster (c_1 < c_0), but the smoothed
        // s_j = (s_j + c_j) / 2 still favour goal 0.
        p.x += 0.2;
        let before = *b.smoothed();
        let c = [dist(&p, &goals[0]) - 9.0, dist(&p, &goals[1]) - r101];
        assert!(c[1] < c[0]);
        assert_eq!(b.update(&Scene::new(p, def, &goals)), 0);
        for j in 0..2 {
            let want = before[j] + 0.5 * (c[j] - before[j]);
            assert!((b.smoothed()[j] - want).abs() < 1e-15, "goal {j}");
        }
        // Eq. 13 turns at once.
        let mut e = super::super::DistanceDecrease::default();
        let mut q = Point::new(0.0, 0.0);
        e.reset(&Scene::new(q, def, &goals));
        q.y += 1.0;
        e.update(&Scene::new(q, def, &goals));
        q.x += 0.2;
        assert_eq!(e.update(&Scene::new(q, def, &goals)), 1);
    }

    #[test]
    fn zero_tau_is_eq_13() {
        let goals = crate::game::test_goals();
        let def = Point::new(30.0, 30.0);
        let mut a = Smoothed::new(0.0);
        let mut b = super::super::DistanceDecrease::default();
        let mut p = Point::new(5.0, 5.0);
        assert_eq!(
            a.reset(&Scene::new(p, def, &goals)),
            b.reset(&Scene::new(p, def, &goals))
        );
        for k in 0..50 {
            p += Point::new(0.1 * ((k % 7) as f64 - 3.0), 0.05 * ((k % 5) as f64 - 2.0));
            let s = Scene::new(p, def, &goals);
            assert_eq!(a.update(&s), b.update(&s), "step {k}");
        }
    }
}
