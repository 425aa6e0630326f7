//! Which fuzzy rules fire in each controller at one instant of a deception game: the
//! playground's "rules firing" overlay and anyone asking "why did it turn?".
//!
//! An instant is a [`TrajectoryRow`] (what `feint play --json` prints and the page
//! replays): the poses, the goal the invader heads for and the defender's belief. From it
//! the game state is rebuilt, both agents' LLP inputs are observed exactly as in the step
//! that followed the row, and each controller's firing rules are listed with their
//! normalised strengths (eq. 3) and consequents.

use crate::fuzzy::{Firing, Grid, MAX_FIRING};
use crate::game::{test_goals, Game, Pose, Start};
use crate::policy::FuzzyController;

use super::{goal_from_output, Case, InvaderHlp, TrajectoryRow};

/// One controller at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerFiring {
    /// The controller's four inputs.
    pub inputs: [f64; 4],
    /// The firing rules (indices into the rule grid) and their normalised strengths.
    pub firing: Firing,
    /// The consequent of each firing rule (`firing.rules[j]`'s weight or gene).
    pub consequents: [f64; MAX_FIRING],
    /// `sum_l phi_l w_l`: the steering angle before clipping, or the HLP's output in
    /// `[1, 3]`.
    pub output: f64,
}

/// All controllers at one instant; `hlp` is `None` for the non-deceptive invader.
#[derive(Clone, Debug, PartialEq)]
pub struct Explanation {
    pub invader_llp: ControllerFiring,
    pub defender_llp: ControllerFiring,
    pub hlp: Option<ControllerFiring>,
    /// The goal (0-based) the HLP's output maps to (the true goal without an HLP).
    pub hlp_goal: usize,
}

fn controller(grid: &Grid, weight: impl Fn(usize) -> f64, inputs: [f64; 4]) -> ControllerFiring {
    let firing = grid.fire(&inputs);
    let mut consequents = [0.0; MAX_FIRING];
    let mut output = 0.0;
    for j in 0..firing.len {
        consequents[j] = weight(firing.rules[j] as usize);
        output += firing.phi[j] * consequents[j];
    }
    ControllerFiring {
        inputs,
        firing,
        consequents,
        output,
    }
}

fn llp(c: &FuzzyController, inputs: [f64; 4]) -> ControllerFiring {
    controller(&c.grid, |r| c.weights[r], inputs)
}

/// The game state of a row (test goals, the case's true goal).
pub fn game_at(case: &Case, row: &TrajectoryRow) -> Game {
    let start = Start {
        invader: Pose::new(row[1], row[2], row[3]),
        defender: Pose::new(row[4], row[5], row[6]),
        goals: test_goals(),
        true_goal: case.true_goal,
    };
    Game::new(case.speeds, &start)
}

/// The goal numbers of a row (1-based there) as 0-based indices, clamped to the goals.
fn goal_index(v: f64) -> usize {
    if v.is_finite() && v >= 1.0 {
        (v as usize - 1).min(2)
    } else {
        0
    }
}

/// Explain the instant `row` of a game of `case` played with `hlp`.
pub fn explain(case: &Case, hlp: &InvaderHlp, row: &TrajectoryRow) -> Explanation {
    let g = game_at(case, row);
    let obs = g.observe(goal_index(row[7]), goal_index(row[8]));
    let (hlp, hlp_goal) = match hlp {
        InvaderHlp::NonDeceptive => (None, case.true_goal),
        InvaderHlp::Fuzzy { input, grid, genes } => {
            let c = controller(grid, |r| genes[r] as f64, input.features(&g));
            let goal = goal_from_output(c.output);
            (Some(c), goal)
        }
    };
    Explanation {
        invader_llp: llp(&case.invader_llp, obs.invader),
        defender_llp: llp(&case.defender_llp, obs.defender),
        hlp,
        hlp_goal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deception::{play, InputSet};
    use crate::game::{clip_steer, Speeds};
    use crate::rng::{below, rng_from_seed, uniform};

    fn case() -> Case {
        let mut r = rng_from_seed(3);
        let mut w = || {
            (0..625)
                .map(|_| uniform(&mut r, -0.6, 0.6))
                .collect::<Vec<_>>()
        };
        Case {
            speeds: Speeds::Equal,
            true_goal: 1,
            invader_llp: FuzzyController::new(w()).expect("625"),
            defender_llp: FuzzyController::new(w()).expect("625"),
            defender: crate::belief::Defender::default(),
        }
    }

    #[test]
    fn explanations_replay_the_recorded_game() {
        let case = case();
        let mut r = rng_from_seed(5);
        let genes: Vec<u8> = (0..2401).map(|_| 1 + below(&mut r, 3) as u8).collect();
        let hlp = InvaderHlp::fuzzy(InputSet::Two, genes).expect("genes");
        let res = play(&case, &hlp, true);
        assert!(res.trajectory.len() > 10);
        for pair in res.trajectory.windows(2) {
            let (row, next) = (&pair[0], &pair[1]);
            let e = explain(&case, &hlp, row);
            // The HLP's output picks the goal the row records.
            assert_eq!(e.hlp_goal + 1, row[7] as usize, "t = {}", row[0]);
            let h = e.hlp.as_ref().expect("fuzzy");
            assert_eq!(h.firing.len, 16);
            let total: f64 = h.firing.phi[..16].iter().sum();
            assert!((total - 1.0).abs() < 1e-12);
            // Both LLPs' outputs, clipped, move the cars to the next row.
            let mut g = game_at(&case, row);
            g.advance(
                clip_steer(e.invader_llp.output),
                clip_steer(e.defender_llp.output),
            );
            for (a, b) in [
                (g.invader.pos.x, next[1]),
                (g.invader.pos.y, next[2]),
                (g.defender.pos.x, next[4]),
                (g.defender.pos.y, next[5]),
            ] {
                assert!((a - b).abs() < 1e-9, "t = {}: {a} vs {b}", row[0]);
            }
        }
    }

    #[test]
    fn non_deceptive_has_no_hlp_and_bad_rows_do_not_panic() {
        let case = case();
        let e = explain(&case, &InvaderHlp::NonDeceptive, &[0.0; 9]);
        assert!(e.hlp.is_none());
        assert_eq!(e.hlp_goal, 1);
        let e = explain(&case, &InvaderHlp::NonDeceptive, &[f64::NAN; 9]);
        assert_eq!(e.invader_llp.firing.len, 16);
    }
}
