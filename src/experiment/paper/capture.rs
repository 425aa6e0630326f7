//! The capture test (paper Fig. 4): the trained LLPs from the test start against each
//! single goal, for every speed scenario, compared with the optimal capture point.

use serde::Serialize;

use crate::belief::Defender;
use crate::deception::{Case, DeceptionGame};
use crate::experiment::llp::play_single_goal;
use crate::game::{dist, Outcome, Point, Speeds, Start};
use crate::learn::file::RuleBaseFile;
use crate::optimal;

/// One row of the capture test, as `feint capture-test --json` prints it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaptureCase {
    pub speeds: Speeds,
    /// 1-based.
    pub goal: u8,
    pub outcome: Outcome,
    pub capture_point: Option<[f64; 2]>,
    pub optimal_capture_point: Option<[f64; 2]>,
    pub distance_to_optimal: Option<f64>,
    pub time_s: f64,
}

impl CaptureCase {
    /// Captured, and within `tol` of the optimal capture point.
    pub fn passes(&self, tol: f64) -> bool {
        self.outcome == Outcome::Capture && self.distance_to_optimal.is_some_and(|d| d <= tol)
    }
}

/// The Fig. 4 tolerance the shipped policies are held to.
pub const CAPTURE_TOLERANCE: f64 = 1.0;

/// The three single-goal games of one rule-base file.
pub fn capture_cases(file: &RuleBaseFile) -> Vec<CaptureCase> {
    let (inv, def) = file.controllers();
    (0..3)
        .map(|goal| {
            let r = play_single_goal(file.speeds, &inv, &def, goal);
            let opt = optimal::solve_for(file.speeds, &Start::test_single(goal), 0)
                .ok()
                .and_then(|s| s.capture_point);
            CaptureCase {
                speeds: file.speeds,
                goal: goal as u8 + 1,
                outcome: r.outcome,
                capture_point: r.capture_point.map(|p| [p.x, p.y]),
                optimal_capture_point: opt.map(|p| [p.x, p.y]),
                distance_to_optimal: match (r.capture_point, opt) {
                    (Some(a), Some(b)) => Some(dist(&a, &b)),
                    _ => None,
                },
                time_s: r.time_s,
            }
        })
        .collect()
}

/// [`capture_cases`] with the defender's belief model `defender`, each game stepped as
/// a deception game. With a single goal every belief model believes that goal, so this
/// checks that the model leaves the LLPs' capture as it is.
pub fn capture_cases_with(file: &RuleBaseFile, defender: Defender) -> Vec<CaptureCase> {
    let (invader_llp, defender_llp) = file.controllers();
    let case = Case {
        speeds: file.speeds,
        true_goal: 0,
        invader_llp,
        defender_llp,
        defender,
    };
    let mut rows = capture_cases(file);
    for (goal, row) in rows.iter_mut().enumerate() {
        let mut dg = DeceptionGame::from_start(&case, &Start::test_single(goal));
        let outcome = loop {
            if let Some(o) = dg.step_goal(&case, 0) {
                break o;
            }
        };
        let capture_point = (outcome == Outcome::Capture).then_some(dg.game.invader.pos);
        row.outcome = outcome;
        row.capture_point = capture_point.map(|p| [p.x, p.y]);
        row.distance_to_optimal = match (row.capture_point, row.optimal_capture_point) {
            (Some(a), Some(b)) => Some(dist(&Point::new(a[0], a[1]), &Point::new(b[0], b[1]))),
            _ => None,
        };
        row.time_s = dg.game.time();
    }
    rows
}

/// The worst capture error of a file: the largest distance to optimal, infinite when a
/// case is not captured.
pub fn worst_error(cases: &[CaptureCase]) -> f64 {
    cases
        .iter()
        .map(|c| {
            if c.outcome == Outcome::Capture {
                c.distance_to_optimal.unwrap_or(f64::INFINITY)
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
}
