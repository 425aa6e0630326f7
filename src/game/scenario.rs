//! What a game is played in: the speed scenarios, the test goals, and where a game starts
//! (the paper's test start or a random training start).

use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_4, PI};

use super::car::Pose;
use super::geometry::{dist, Point, FIELD};
use crate::rng::{below, uniform, Rng};

/// Goal radius: the invader invades within this distance of its true goal.
pub const GOAL_RADIUS: f64 = 1.0;
/// Capture radius.
pub const CAPTURE_RADIUS: f64 = 1.0;

/// The test goals G1, G2, G3 (paper Table 1).
pub const TEST_GOALS: [(f64, f64); 3] = [(10.0, 40.0), (25.0, 25.0), (40.0, 10.0)];

/// The three speed scenarios.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Speeds {
    Equal,
    SuperiorInvader,
    SuperiorDefender,
}

impl Speeds {
    pub const ALL: [Speeds; 3] = [
        Speeds::Equal,
        Speeds::SuperiorInvader,
        Speeds::SuperiorDefender,
    ];

    /// `(invader, defender)` speed in units per second.
    pub fn values(self) -> (f64, f64) {
        match self {
            Speeds::Equal => (1.0, 1.0),
            Speeds::SuperiorInvader => (1.1, 1.0),
            Speeds::SuperiorDefender => (1.0, 1.1),
        }
    }

    /// The name used on the command line, in files and in URLs.
    pub fn name(self) -> &'static str {
        match self {
            Speeds::Equal => "equal",
            Speeds::SuperiorInvader => "superior-invader",
            Speeds::SuperiorDefender => "superior-defender",
        }
    }

    pub fn parse(s: &str) -> Result<Speeds, String> {
        Speeds::ALL.into_iter().find(|v| v.name() == s).ok_or_else(|| {
            format!("unknown speed scenario {s:?}: expected equal, superior-invader or superior-defender")
        })
    }
}

impl std::fmt::Display for Speeds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One of the three test goals, numbered 1, 2 and 3 as in the paper (G1, G2, G3), on the
/// command line, in files and in the page; [`Goal::index`] is its place in
/// [`TEST_GOALS`]. [`Goal::from_number`] is the one check of a goal number; files
/// (de)serialise the number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "u8", into = "u8")]
pub struct Goal(u8);

impl Goal {
    pub const ALL: [Goal; 3] = [Goal(1), Goal(2), Goal(3)];

    /// The goal numbered `n`: 1, 2 or 3.
    pub fn from_number(n: u32) -> Result<Goal, String> {
        match n {
            1..=3 => Ok(Goal(n as u8)),
            _ => Err(format!("goal must be 1, 2 or 3, got {n}")),
        }
    }

    /// The goal written as its number (the command line's `--goal`).
    pub fn parse(s: &str) -> Result<Goal, String> {
        let n = s
            .trim()
            .parse::<u32>()
            .map_err(|_| format!("goal must be 1, 2 or 3, got {s:?}"))?;
        Goal::from_number(n)
    }

    /// The goal at `index` (0-based) of the three test goals.
    pub fn from_index(index: usize) -> Result<Goal, String> {
        match index {
            0..=2 => Ok(Goal(index as u8 + 1)),
            _ => Err(format!("goal index must be 0, 1 or 2, got {index}")),
        }
    }

    /// 1, 2 or 3.
    pub fn number(self) -> u8 {
        self.0
    }

    /// 0, 1 or 2: the goal's place among the test goals.
    pub fn index(self) -> usize {
        usize::from(self.0 - 1)
    }
}

impl TryFrom<u8> for Goal {
    type Error = String;
    fn try_from(n: u8) -> Result<Goal, String> {
        Goal::from_number(u32::from(n))
    }
}

impl From<Goal> for u8 {
    fn from(g: Goal) -> u8 {
        g.0
    }
}

impl std::fmt::Display for Goal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.0)
    }
}

/// Where a game starts: both poses, the goals and which of them is the invader's true goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Start {
    pub invader: Pose,
    pub defender: Pose,
    pub goals: Vec<Point>,
    /// Index into `goals` (0-based).
    pub true_goal: usize,
}

impl Start {
    /// The test start of the paper with the three test goals; `true_goal` is 0-based.
    pub fn test(true_goal: usize) -> Start {
        Start {
            invader: Pose::new(5.0, 5.0, FRAC_PI_4),
            defender: Pose::new(30.0, 30.0, -3.0 * FRAC_PI_4),
            goals: test_goals(),
            true_goal: true_goal.min(2),
        }
    }

    /// The test start against a single goal (the LLP validation, paper Fig. 4).
    pub fn test_single(goal: usize) -> Start {
        let g = test_goals()[goal.min(2)];
        Start {
            goals: vec![g],
            true_goal: 0,
            ..Start::test(0)
        }
    }

    /// A training start (docs/MODEL.md, "Lower-level policies"): uniform positions and headings for both agents and one
    /// uniformly placed goal, redrawn until the start is not already terminal.
    pub fn random(rng: &mut Rng) -> Start {
        loop {
            let pose = |rng: &mut Rng| {
                Pose::new(
                    uniform(rng, 0.0, FIELD),
                    uniform(rng, 0.0, FIELD),
                    uniform(rng, -PI, PI),
                )
            };
            let invader = pose(rng);
            let defender = pose(rng);
            let goal = Point::new(uniform(rng, 0.0, FIELD), uniform(rng, 0.0, FIELD));
            if dist(&invader.pos, &defender.pos) > CAPTURE_RADIUS
                && dist(&invader.pos, &goal) > GOAL_RADIUS
            {
                return Start {
                    invader,
                    defender,
                    goals: vec![goal],
                    true_goal: 0,
                };
            }
        }
    }

    /// A random start among the test goals: random poses, a random true goal of the three.
    pub fn random_with_test_goals(rng: &mut Rng) -> Start {
        let mut s = Start::random(rng);
        s.goals = test_goals();
        s.true_goal = below(rng, 3) as usize;
        s
    }

    /// Checks that a start is usable: finite, inside the field, at least one goal.
    pub fn validate(&self) -> Result<(), String> {
        let inside = |p: &Point| {
            p.x.is_finite()
                && p.y.is_finite()
                && (0.0..=FIELD).contains(&p.x)
                && (0.0..=FIELD).contains(&p.y)
        };
        if !inside(&self.invader.pos) || !inside(&self.defender.pos) {
            return Err("Start: agents must be inside the field [0, 50] x [0, 50]".into());
        }
        if !self.invader.heading.is_finite() || !self.defender.heading.is_finite() {
            return Err("Start: headings must be finite".into());
        }
        if self.goals.is_empty() || !self.goals.iter().all(inside) {
            return Err("Start: needs at least one goal inside the field".into());
        }
        if self.true_goal >= self.goals.len() {
            return Err(format!(
                "Start: true goal {} of {} goals",
                self.true_goal + 1,
                self.goals.len()
            ));
        }
        Ok(())
    }
}

/// The test goals as points.
pub fn test_goals() -> Vec<Point> {
    TEST_GOALS.iter().map(|&(x, y)| Point::new(x, y)).collect()
}
