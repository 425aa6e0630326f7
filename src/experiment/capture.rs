//! The capture test (paper Fig. 4): the trained LLPs from the test start against each
//! single goal, for every speed scenario, compared with the optimal capture point.

use serde::Serialize;

use super::llp::play_single_goal;
use crate::game::{dist, Outcome, Speeds, Start};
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
