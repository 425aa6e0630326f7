//! How deceivable is the defender: one LLP setting (speed scenario, `W_I`, `W_D`, training
//! seed) trained, put through the capture test (paper Fig. 4), and deceived by evolved
//! HLPs (input set 1, every true goal) at a reduced budget, the cells of the study behind
//! `feint study deceivability`.
//!
//! The paper's authors chose `W_I` and `W_D` by trial and error until the LLPs captured
//! where the optimal strategy does; how much the learned defender then guards its believed
//! goal rather than chasing the invader decides how far it can be lured. The study
//! measures that over a grid, so the choice of LLPs is a rule applied to numbers rather
//! than a guess. Pure and seeded like the rest of the core: the CLI runs the settings in
//! parallel, times them and keeps the file.
//!
//! `file` is the study's file and the calibration logs, `report` its section.

pub mod file;
pub mod report;

pub use file::*;
pub use report::{figure, study_md};

use serde::{Deserialize, Serialize};

use crate::deception::front::Member;
use crate::deception::settings::EvolveSettings;
use crate::deception::{play, Case, InputSet, InvaderHlp, TrajectoryRow, PENALTY};
use crate::experiment::paper;
use crate::experiment::paper::capture::{capture_cases, CAPTURE_TOLERANCE};
use crate::experiment::paper::evolve::{front_hypervolume, front_members, EvolveState};
use crate::experiment::paper::select::knee;
use crate::game::{Goal, Outcome, RewardWeights, Speeds};
use crate::learn::file::RuleBaseFile;
use crate::learn::{FaclConfig, Trainer};

/// The FACL configuration of a setting: the paper's, with the setting's weights.
pub fn facl_config(epochs: u32, wi: f64, wd: f64) -> FaclConfig {
    FaclConfig {
        epochs,
        weights: RewardWeights { wi, wd },
        ..FaclConfig::paper()
    }
}

/// Train both LLPs of a setting.
pub fn train(s: &Setting, epochs: u32) -> Result<RuleBaseFile, String> {
    let mut t = Trainer::new(facl_config(epochs, s.wi, s.wd), s.speeds, s.seed)?;
    while !t.is_done() {
        t.run_epoch();
    }
    Ok(t.to_file())
}

/// One evolve run of a case to the end on the calling thread (the lanes engine where the
/// CPU has it): its final front and hypervolume.
pub fn evolve_case(
    llp: &RuleBaseFile,
    goal: u8,
    input: u8,
    pop: u32,
    gens: u32,
    seed: u64,
) -> Result<(Vec<Member>, f64), String> {
    let mut st = EvolveState::new(EvolveSettings {
        speeds: llp.speeds,
        goal: Goal::try_from(goal)?,
        input: InputSet::from_number(input)?,
        pop,
        gens,
        crossover: 0.8,
        mutation: 0.2,
        seed,
        llp: crate::experiment::paper::evolve::llp_provenance(llp),
        defender: crate::belief::Defender::default(),
        starts: Default::default(),
    })?;
    let problem = st.problem(llp)?;
    while !st.is_done() {
        st.step(&problem)?;
    }
    let pop = st.nsga.population();
    Ok((front_members(pop), front_hypervolume(st.objectives(), pop)))
}

/// The switch times of a game: when the invader's pretended goal and the belief change.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Story {
    /// `(t, goal)` from the start: the first entry is the goal at t = 0 (1-based).
    pub invader: Vec<(f64, u8)>,
    pub belief: Vec<(f64, u8)>,
    pub outcome: Outcome,
    pub end_s: f64,
}

fn switches(rows: &[TrajectoryRow], col: usize) -> Vec<(f64, u8)> {
    let mut v: Vec<(f64, u8)> = Vec::new();
    for r in rows {
        let g = r[col] as u8;
        if v.last().is_none_or(|l| l.1 != g) {
            v.push((r[0], g));
        }
    }
    v
}

impl Story {
    /// The story of a recorded game (`play(.., true)`).
    pub fn of(rows: &[TrajectoryRow], outcome: Outcome) -> Story {
        // The last row is the terminal state, with the goals in force during the last
        // step: it changes no goal, it only ends the game.
        let steps = &rows[..rows.len().saturating_sub(1)];
        Story {
            invader: switches(steps, 7),
            belief: switches(steps, 8),
            outcome,
            end_s: rows.last().map_or(0.0, |r| r[0]),
        }
    }

    /// The sequence of pretended goals, 1-based.
    pub fn goals(&self) -> Vec<u8> {
        self.invader.iter().map(|s| s.1).collect()
    }
}

/// The time between the invader's last switch to its true goal and the belief's last
/// switch to it: how long the defender stays deceived once the invader heads home.
/// Negative when the belief settled on the true goal first; `None` when the game does
/// not end with both on the true goal.
pub fn belief_lag(story: &Story, true_goal: u8) -> Option<f64> {
    let last = |v: &[(f64, u8)]| v.last().filter(|s| s.1 == true_goal).map(|s| s.0);
    Some(last(&story.belief)? - last(&story.invader)?)
}

/// The Table 3 member's game: goal changes, terminal distance, belief lag.
#[derive(Default)]
struct KneeGame {
    m: Option<f64>,
    d: Option<f64>,
    lag: Option<f64>,
}

/// The knee member of a front played with recording.
fn knee_case(
    llp: &RuleBaseFile,
    goal: u8,
    input: u8,
    front: &[Member],
) -> Result<KneeGame, String> {
    let Some(k) = knee(front) else {
        return Ok(KneeGame::default());
    };
    let genes = crate::deception::front::unpack_genes(&front[k].genes)?;
    let hlp = InvaderHlp::fuzzy(InputSet::from_number(input)?, genes)?;
    let r = play(
        &Case::from_rule_base(llp, Goal::try_from(goal)?),
        &hlp,
        true,
    );
    let story = Story::of(&r.trajectory, r.outcome);
    Ok(KneeGame {
        m: Some(r.goal_changes as f64),
        d: Some(r.terminal_distance),
        lag: belief_lag(&story, goal),
    })
}

/// One setting of the study: train, capture test, evolve the three goals (`wall_s` = 0,
/// `cpu_s` = `None`; the caller times it).
pub fn run_setting(s: &Setting, b: &Budget) -> Result<SettingResult, String> {
    let llp = train(s, b.epochs)?;
    let capture = capture_cases(&llp);
    let captured: Vec<bool> = capture
        .iter()
        .map(|c| c.outcome == Outcome::Capture)
        .collect();
    let capture_errors: Vec<Option<f64>> = capture
        .iter()
        .map(|c| {
            if c.outcome == Outcome::Capture {
                c.distance_to_optimal
            } else {
                None
            }
        })
        .collect();
    let table2 = paper::table2(s.speeds);
    let mut cases = Vec::new();
    for goal in 1..=3u8 {
        let (front, hv) = evolve_case(&llp, goal, b.input, b.pop, b.gens, b.evolve_seed)?;
        let KneeGame { m, d, lag } = knee_case(&llp, goal, b.input, &front)?;
        cases.push(CaseResult {
            goal,
            hypervolume: hv,
            invades: front.iter().any(|m| m.objectives[0] < PENALTY),
            m,
            d,
            belief_lag_s: lag,
            paper_hypervolume: table2.map(|t| t[(goal - 1) as usize][(b.input - 1) as usize]),
            best_d: front
                .iter()
                .filter(|m| m.objectives[0] < PENALTY)
                .map(|m| 1.0 / m.objectives[1])
                .reduce(f64::max),
            front: front
                .iter()
                .filter(|m| m.objectives[0] < PENALTY)
                .map(|m| m.pair())
                .collect(),
        });
    }
    let mean_hypervolume = cases.iter().map(|c| c.hypervolume).sum::<f64>() / 3.0;
    Ok(SettingResult {
        speeds: s.speeds,
        wi: s.wi,
        wd: s.wd,
        seed: s.seed,
        passes_capture_test: capture.iter().all(|c| c.passes(CAPTURE_TOLERANCE)),
        capture_errors,
        captured,
        cases,
        mean_hypervolume,
        wall_s: 0.0,
        cpu_s: None,
    })
}

/// The default grid of one scenario: W_I in 0.50, 0.55, …, 0.90, W_D in 0.30, 0.35, …,
/// 0.90, seeds 1–4.
pub fn default_grid() -> (Vec<f64>, Vec<f64>, Vec<u64>) {
    let steps = |from: u32, to: u32| (from..=to).step_by(5).map(|k| k as f64 / 100.0).collect();
    (steps(50, 90), steps(30, 90), vec![1, 2, 3, 4])
}

/// The total shortfall of a scenario's 9 cells (`[goal][input]` hypervolumes) below the
/// paper's Table 2.
pub fn table2_shortfall(speeds: Speeds, hv: &[[f64; 3]; 3]) -> Option<f64> {
    let t = paper::table2(speeds)?;
    Some(
        (0..3)
            .flat_map(|g| (0..3).map(move |i| (g, i)))
            .map(|(g, i)| (t[g][i] - hv[g][i]).max(0.0))
            .sum(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(t: f64, inv: u8, bel: u8) -> TrajectoryRow {
        [t, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, inv as f64, bel as f64]
    }

    #[test]
    fn the_belief_lag_is_between_the_last_switches() {
        // Invader G3, then G2 (true) at 2.0; the belief G2, G3 at 1.0, G2 at 2.5.
        let rows = [
            row(0.0, 3, 2),
            row(1.0, 3, 3),
            row(2.0, 2, 3),
            row(2.5, 2, 2),
            row(3.0, 2, 2),
            row(3.1, 2, 2),
        ];
        let s = Story::of(&rows, Outcome::Invasion);
        assert_eq!(s.goals(), vec![3, 2]);
        assert_eq!(s.belief, vec![(0.0, 2), (1.0, 3), (2.5, 2)]);
        assert_eq!(s.end_s, 3.1);
        assert_eq!(belief_lag(&s, 2), Some(0.5));
        // Ending on another goal: no lag.
        assert_eq!(belief_lag(&s, 3), None);
    }

    #[test]
    fn the_default_grid_is_the_documented_one() {
        let (wi, wd, seeds) = default_grid();
        assert_eq!(wi.len(), 9);
        assert_eq!(wd.len(), 13);
        assert_eq!(seeds, vec![1, 2, 3, 4]);
        assert_eq!(wi[3], 0.65);
        assert_eq!(wd[4], 0.50);
    }
}
