//! The game of guarding several territories (docs/MODEL.md, "The game"), as a Gymnasium-like environment.
//!
//! ## Action space
//! Each agent's steering angle `theta`, continuous, clipped to `[-pi/4, pi/4]` (a NaN
//! steers straight). An [`Action`] also names the goal each agent is currently heading
//! for (the invader's pretended goal, the defender's belief): the observation features and
//! the rewards are relative to those goals.
//!
//! ## Observation space
//! Per agent, the four LLP inputs of eq. 11 ([`Observation`]): invader
//! `[d_ID, d_IG, alpha_I, beta_I]`, defender `[d_ID, d_DG, alpha_D, beta_D]`; distances in
//! `[0, 50 sqrt 2]`, angles in `(-pi, pi]`.
//!
//! ## Rewards
//! Eq. 12 per step with weights `W_I`, `W_D` ([`RewardWeights`]).
//!
//! ## Starting state
//! The test start (invader `(5, 5)` at `pi/4`, defender `(30, 30)` at `-3pi/4`, the three
//! test goals), a given [`Start`], or a random training start ([`Start::random`]).
//!
//! ## Episode end
//! Checked after each step, in this order: **capture** (`d_ID <= 1`, terminated),
//! **invasion** (invader within 1 of its *true* goal, terminated), **timeout** at 200 s
//! (2000 steps, truncated).
//!
//! ## Code map
//! - `scenario.rs`: the speed scenarios, the goals ([`Goal`]) and the starts;
//! - `geometry.rs`: points, angles and distances;
//! - `car.rs`: the car (eq. 1) and one step of its motion;
//! - this file: the environment [`Game`] (observations eq. 11, rewards eq. 12, the
//!   terminal rules) and the [`Distances`] the belief models share.

mod car;
mod geometry;
mod scenario;

pub use car::{car_step, clip_steer, Pose, DT, MAX_STEER, WHEELBASE};
pub use geometry::{
    bearing, dist, finite_point, perp, turn, unit, wrap_angle, wrap_angle_select, Point, FIELD,
    MAX_DIST,
};
pub use scenario::{test_goals, Goal, Speeds, Start, CAPTURE_RADIUS, GOAL_RADIUS, TEST_GOALS};

use car::move_car;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::rng::Rng;

/// The time limit in steps (200 s).
pub const MAX_STEPS: u32 = 2000;

/// How a game ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    Capture,
    Invasion,
    Timeout,
}

impl Outcome {
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Capture => "capture",
            Outcome::Invasion => "invasion",
            Outcome::Timeout => "timeout",
        }
    }
}

/// The weights of eq. 12.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RewardWeights {
    pub wi: f64,
    pub wd: f64,
}

impl RewardWeights {
    /// The paper's values, `W_I = 0.65`, `W_D = 0.50`.
    pub const PAPER: RewardWeights = RewardWeights { wi: 0.65, wd: 0.50 };
}

/// Both agents' LLP inputs (eq. 11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// `[d_ID, d_IG, alpha_I, beta_I]`
    pub invader: [f64; 4],
    /// `[d_ID, d_DG, alpha_D, beta_D]`
    pub defender: [f64; 4],
}

/// One step's input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Action {
    pub invader_steer: f64,
    pub defender_steer: f64,
    /// The goal the invader heads for in this step (0-based).
    pub invader_goal: usize,
    /// The goal the defender believes in this step (0-based).
    pub defender_goal: usize,
}

/// One step's result, Gymnasium style.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The features after the step, for the goals of the action.
    pub obs: Observation,
    pub reward_invader: f64,
    pub reward_defender: f64,
    pub outcome: Option<Outcome>,
    /// Capture or invasion.
    pub terminated: bool,
    /// The time limit.
    pub truncated: bool,
}

/// The most goals whose distances [`Distances`] keeps (and the defender's belief weighs).
pub const MAX_GOALS: usize = 8;

/// Distances of one state that several parts of a step need: the terminal rules, the
/// defender's belief (eq. 13: the invader's distance to every goal) and the next step's
/// observation. Measured once per step by [`Game::advance_measured`]; each is the same
/// `dist` call the parts would make, so sharing them changes no bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distances {
    /// Invader–defender distance.
    pub d_id: f64,
    /// The invader's distance to goal `j`, for `j < n`.
    pub invader_goals: [f64; MAX_GOALS],
    /// `min(goals, MAX_GOALS)`.
    pub n: usize,
}

impl Distances {
    /// The invader's distance to goal `j` (measured now if beyond [`MAX_GOALS`]).
    #[inline]
    pub fn invader_goal(&self, g: &Game, j: usize) -> f64 {
        if j < self.n {
            self.invader_goals[j]
        } else {
            dist(&g.invader.pos, &g.goals[j.min(g.goals.len() - 1)])
        }
    }
}

/// A running game.
#[derive(Clone, Debug, PartialEq)]
pub struct Game {
    pub speeds: Speeds,
    v_inv: f64,
    v_def: f64,
    pub weights: RewardWeights,
    pub goals: Vec<Point>,
    pub true_goal: usize,
    pub invader: Pose,
    pub defender: Pose,
    /// Steps taken since the reset.
    pub steps: u32,
    pub outcome: Option<Outcome>,
}

impl Game {
    /// A game at `start` (call [`Start::validate`] first on untrusted starts).
    pub fn new(speeds: Speeds, start: &Start) -> Game {
        let (v_inv, v_def) = speeds.values();
        let mut g = Game {
            speeds,
            v_inv,
            v_def,
            weights: RewardWeights::PAPER,
            goals: Vec::new(),
            true_goal: 0,
            invader: start.invader,
            defender: start.defender,
            steps: 0,
            outcome: None,
        };
        g.reset(start, 0, 0);
        g
    }

    /// Restart from `start`; returns the observation for the given goals.
    pub fn reset(
        &mut self,
        start: &Start,
        invader_goal: usize,
        defender_goal: usize,
    ) -> Observation {
        self.goals.clear();
        self.goals.extend_from_slice(&start.goals);
        self.true_goal = start.true_goal;
        self.invader = start.invader;
        self.defender = start.defender;
        self.steps = 0;
        self.outcome = None;
        self.observe(invader_goal, defender_goal)
    }

    /// Restart from a random training start drawn from `rng` (docs/MODEL.md, "Lower-level policies").
    pub fn reset_random(&mut self, rng: &mut Rng) -> Observation {
        let s = Start::random(rng);
        self.reset(&s, 0, 0)
    }

    /// Game time in seconds.
    pub fn time(&self) -> f64 {
        self.steps as f64 * DT
    }

    pub fn is_over(&self) -> bool {
        self.outcome.is_some()
    }

    /// Invader–defender distance.
    #[inline]
    pub fn d_id(&self) -> f64 {
        dist(&self.invader.pos, &self.defender.pos)
    }

    /// The LLP inputs of both agents for the given goals (eq. 11).
    #[inline]
    pub fn observe(&self, invader_goal: usize, defender_goal: usize) -> Observation {
        let gi = &self.goals[invader_goal.min(self.goals.len() - 1)];
        self.observe_from(
            invader_goal,
            defender_goal,
            self.d_id(),
            dist(&self.invader.pos, gi),
        )
    }

    /// [`Game::observe`] given the invader–defender distance and the invader's distance
    /// to its goal, when the caller already has them ([`Distances`]): the same bits.
    #[inline]
    pub fn observe_from(
        &self,
        invader_goal: usize,
        defender_goal: usize,
        d_id: f64,
        d_ig: f64,
    ) -> Observation {
        let i = &self.invader;
        let d = &self.defender;
        let gi = &self.goals[invader_goal.min(self.goals.len() - 1)];
        let gd = &self.goals[defender_goal.min(self.goals.len() - 1)];
        // The line of sight defender -> invader is the reverse of invader -> defender;
        // one atan2 serves both.
        let los_id = bearing(&i.pos, &d.pos);
        Observation {
            invader: [
                d_id,
                d_ig,
                wrap_angle(los_id - i.heading),
                wrap_angle(bearing(&i.pos, gi) - i.heading),
            ],
            defender: [
                d_id,
                dist(&d.pos, gd),
                wrap_angle(los_id + PI - d.heading),
                wrap_angle(bearing(&d.pos, gd) - d.heading),
            ],
        }
    }

    /// The distances of the current state that the terminal rules, the defender's belief
    /// and the next observation all need (see [`Distances`]).
    #[inline]
    pub fn distances(&self) -> Distances {
        let mut m = Distances {
            d_id: self.d_id(),
            invader_goals: [0.0; MAX_GOALS],
            n: self.goals.len().min(MAX_GOALS),
        };
        for j in 0..m.n {
            m.invader_goals[j] = dist(&self.invader.pos, &self.goals[j]);
        }
        m
    }

    /// [`Game::advance`] that also returns the new state's [`Distances`], measured once:
    /// the terminal rules read them, and so can the caller. Same outcome, same bits.
    #[inline]
    pub fn advance_measured(
        &mut self,
        invader_steer: f64,
        defender_steer: f64,
    ) -> (Option<Outcome>, Distances) {
        if self.outcome.is_some() {
            return (self.outcome, self.distances());
        }
        self.move_both(invader_steer, defender_steer);
        let m = self.distances();
        self.outcome = self.terminal(m.d_id, m.invader_goal(self, self.true_goal));
        (self.outcome, m)
    }

    /// Eq. 1 for both cars, one step.
    #[inline(always)]
    fn move_both(&mut self, invader_steer: f64, defender_steer: f64) {
        move_car(&mut self.invader, self.v_inv, invader_steer);
        move_car(&mut self.defender, self.v_def, defender_steer);
        self.steps += 1;
    }

    /// The terminal rules after a move, from the invader–defender distance and the
    /// invader's distance to its true goal: capture first, then invasion, then the time
    /// limit.
    #[inline]
    fn terminal(&self, d_id: f64, d_true_goal: f64) -> Option<Outcome> {
        terminal_rule(d_id, d_true_goal, self.steps)
    }

    /// Move both cars one step and apply the terminal rules; the minimal kernel behind
    /// [`Game::step`]. Stepping a finished game does nothing and returns its outcome.
    #[inline]
    pub fn advance(&mut self, invader_steer: f64, defender_steer: f64) -> Option<Outcome> {
        if self.outcome.is_some() {
            return self.outcome;
        }
        self.move_both(invader_steer, defender_steer);
        self.outcome = self.terminal(
            self.d_id(),
            dist(&self.invader.pos, &self.goals[self.true_goal]),
        );
        self.outcome
    }

    /// One Gymnasium-style step: move, apply the terminal rules, observe and reward.
    pub fn step(&mut self, a: Action) -> Step {
        let gi = self.goals[a.invader_goal.min(self.goals.len() - 1)];
        let gd = self.goals[a.defender_goal.min(self.goals.len() - 1)];
        let d_id0 = self.d_id();
        let d_ig0 = dist(&self.invader.pos, &gi);
        let d_dg0 = dist(&self.defender.pos, &gd);
        let was_over = self.outcome.is_some();
        let outcome = self.advance(a.invader_steer, a.defender_steer);
        let obs = self.observe(a.invader_goal, a.defender_goal);
        let (ri, rd) = if was_over {
            (0.0, 0.0)
        } else {
            rewards(
                self.weights,
                d_id0,
                obs.invader[0],
                d_ig0,
                obs.invader[1],
                d_dg0,
                obs.defender[1],
            )
        };
        Step {
            obs,
            reward_invader: ri,
            reward_defender: rd,
            outcome,
            terminated: matches!(outcome, Some(Outcome::Capture | Outcome::Invasion)),
            truncated: outcome == Some(Outcome::Timeout),
        }
    }
}

/// Eq. 12 from the distances before (`0`) and after (`1`) a step.
#[inline]
pub fn rewards(
    w: RewardWeights,
    d_id0: f64,
    d_id1: f64,
    d_ig0: f64,
    d_ig1: f64,
    d_dg0: f64,
    d_dg1: f64,
) -> (f64, f64) {
    let r_inv = (1.0 - w.wi) * (d_id1 - d_id0) + w.wi * (d_ig0 - d_ig1);
    let k = if d_dg0 - d_dg1 > 0.0 { 1.0 } else { 0.0 };
    let r_def = w.wd * (d_id0 - d_id1) + k * (1.0 - w.wd) * (d_dg0 - d_dg1);
    (r_inv, r_def)
}

/// The terminal rules after `steps` steps, from the invader–defender distance and the
/// invader's distance to its true goal: capture first, then invasion, then the time limit.
#[inline(always)]
pub fn terminal_rule(d_id: f64, d_true_goal: f64, steps: u32) -> Option<Outcome> {
    if d_id <= CAPTURE_RADIUS {
        Some(Outcome::Capture)
    } else if d_true_goal <= GOAL_RADIUS {
        Some(Outcome::Invasion)
    } else if steps >= MAX_STEPS {
        Some(Outcome::Timeout)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_4, TAU};

    #[test]
    fn wrap_is_half_open() {
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(7.0) - (7.0 - TAU)).abs() < 1e-12);
        assert_eq!(wrap_angle(f64::NAN), 0.0);
    }

    #[test]
    fn wrap_select_is_wrap_bit_for_bit() {
        let mut r = crate::rng::rng_from_seed(5);
        let mut xs: Vec<f64> = (0..200_000)
            .map(|k| {
                let span = [4.0, 8.0, 100.0, 1e6][k % 4];
                crate::rng::uniform(&mut r, -span, span)
            })
            .collect();
        xs.extend([
            PI,
            -PI,
            TAU,
            -TAU,
            3.0 * PI,
            f64::NAN,
            f64::INFINITY,
            -0.0,
            1e300,
        ]);
        for x in xs {
            assert_eq!(
                wrap_angle_select(x).to_bits(),
                wrap_angle(x).to_bits(),
                "{x:e}"
            );
            let q = (x + PI) / TAU;
            assert_eq!(q.floor().to_bits(), libm::floor(q).to_bits(), "{q:e}");
        }
    }

    #[test]
    fn straight_line_motion() {
        let mut g = Game::new(Speeds::Equal, &Start::test(1));
        g.advance(0.0, 0.0);
        let h = FRAC_PI_4;
        assert!((g.invader.pos.x - (5.0 + 0.1 * libm::cos(h))).abs() < 1e-12);
        assert!((g.invader.heading - h).abs() < 1e-15);
    }

    #[test]
    fn capture_precedes_invasion() {
        // Invader one step from its goal, defender right next to it.
        let s = Start {
            invader: Pose::new(10.0, 10.0, 0.0),
            defender: Pose::new(11.15, 10.0, PI),
            goals: vec![Point::new(11.05, 10.0)],
            true_goal: 0,
        };
        let mut g = Game::new(Speeds::Equal, &s);
        let st = g.step(Action {
            invader_steer: 0.0,
            defender_steer: 0.0,
            invader_goal: 0,
            defender_goal: 0,
        });
        assert_eq!(st.outcome, Some(Outcome::Capture));
        assert!(st.terminated && !st.truncated);
    }

    #[test]
    fn fake_goal_ends_nothing_and_timeout_truncates() {
        let s = Start {
            invader: Pose::new(1.0, 1.0, PI),
            defender: Pose::new(49.0, 49.0, 0.0),
            goals: vec![Point::new(1.0, 1.2), Point::new(40.0, 1.0)],
            true_goal: 1,
        };
        let mut g = Game::new(Speeds::Equal, &s);
        let mut last = None;
        for _ in 0..MAX_STEPS {
            let st = g.step(Action {
                invader_steer: 0.0,
                defender_steer: 0.0,
                invader_goal: 0,
                defender_goal: 0,
            });
            last = Some(st);
            if st.outcome.is_some() {
                break;
            }
        }
        let st = last.expect("stepped");
        assert_eq!(st.outcome, Some(Outcome::Timeout));
        assert!(st.truncated && !st.terminated);
        assert_eq!(g.steps, MAX_STEPS);
    }

    #[test]
    fn rewards_match_eq12_by_hand() {
        let w = RewardWeights::PAPER;
        // d_ID grows by 0.1, d_IG shrinks by 0.2, d_DG shrinks by 0.3.
        let (ri, rd) = rewards(w, 10.0, 10.1, 5.0, 4.8, 7.0, 6.7);
        assert!((ri - (0.35 * 0.1 + 0.65 * 0.2)).abs() < 1e-12);
        assert!((rd - (0.5 * -0.1 + 0.5 * 0.3)).abs() < 1e-12);
        // d_DG grows: k = 0.
        let (_, rd) = rewards(w, 10.0, 9.9, 5.0, 4.8, 7.0, 7.3);
        assert!((rd - 0.5 * 0.1).abs() < 1e-12);
    }

    #[test]
    fn speeds_round_trip() {
        for s in Speeds::ALL {
            assert_eq!(Speeds::parse(s.name()), Ok(s));
        }
        assert!(Speeds::parse("fast").is_err());
    }
}
