//! Playing the lower-level policies alone: the LLP validation of paper Fig. 4.

use crate::game::{Game, Outcome, Point, Speeds, Start};
use crate::policy::Steer;

/// One deterministic LLP game from the test start against a single goal (the defender
/// knows it).
#[derive(Clone, Debug, PartialEq)]
pub struct SingleGoalGame {
    pub outcome: Outcome,
    /// The invader's position at capture.
    pub capture_point: Option<Point>,
    pub time_s: f64,
    /// Invader and defender positions at every step, start included.
    pub path: Vec<(Point, Point)>,
}

/// Play `invader` against `defender` from the test start with goal `goal` (0-based) alone.
pub fn play_single_goal(
    speeds: Speeds,
    invader: &impl Steer,
    defender: &impl Steer,
    goal: usize,
) -> SingleGoalGame {
    let start = Start::test_single(goal);
    let mut g = Game::new(speeds, &start);
    let mut path = vec![(g.invader.pos, g.defender.pos)];
    let outcome = loop {
        let obs = g.observe(0, 0);
        let out = g.advance(invader.steer(&obs.invader), defender.steer(&obs.defender));
        path.push((g.invader.pos, g.defender.pos));
        if let Some(o) = out {
            break o;
        }
    };
    SingleGoalGame {
        outcome,
        capture_point: (outcome == Outcome::Capture).then_some(g.invader.pos),
        time_s: g.time(),
        path,
    }
}
