//! Judging an invader on starts it never saw (docs/MODEL.md, "Evolving over many
//! starts"): the held-out starts, the games from them, the invasion rate with its 95 %
//! Wilson interval, and the check that no held-out start is one the judged front trained
//! on. `feint robustness` and the report's held-out table call it. `budget` is the
//! robust runs' budget, `limits` what limits their fronts, `report` the report's section.

pub mod budget;
pub mod limits;
pub mod report;

pub use budget::RobustBudget;
pub use limits::{limits_case, LimitsCase, LimitsFile, SweepRun, LIMITS_FORMAT};
pub use report::{aim_md, held_out_md, held_out_svg, ratio};

use serde::Serialize;

use crate::deception::front::FrontFile;
use crate::deception::lanes::{play_jobs_from, GameSummary, Rows};
use crate::deception::settings::EvolveSettings;
use crate::deception::starts::{disjoint, Poses, StartDist, StartSpec, Stream};
use crate::deception::{play_from, Case, InvaderHlp};
use crate::game::{Goal, Outcome, Speeds};
use crate::learn::file::RuleBaseFile;
use crate::moo::in_order;

/// The normal quantile of a two-sided 95 % interval.
pub const Z95: f64 = 1.959_963_984_540_054;

/// The 95 % Wilson score interval of `k` successes in `n` trials (`[0, 1]` when `n` is 0).
pub fn wilson95(k: u64, n: u64) -> [f64; 2] {
    if n == 0 {
        return [0.0, 1.0];
    }
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = Z95 * Z95;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    [(centre - half).max(0.0), (centre + half).min(1.0)]
}

/// How an invader fared on a set of starts.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Judgement {
    pub games: u64,
    pub invasions: u64,
    pub invasion_rate: f64,
    /// The 95 % Wilson interval of the invasion rate.
    pub ci95: [f64; 2],
    /// The mean `m` over all games.
    pub mean_goal_changes: f64,
    /// The mean invader–defender distance at the end, over all games.
    pub mean_terminal_distance: f64,
}

impl Judgement {
    /// The judgement of these games, in start order.
    pub fn of(games: &[GameSummary]) -> Judgement {
        let n = games.len() as u64;
        let invasions = games
            .iter()
            .filter(|g| g.outcome == Outcome::Invasion)
            .count() as u64;
        let mean = |f: fn(&GameSummary) -> f64| {
            if n == 0 {
                0.0
            } else {
                games.iter().map(f).sum::<f64>() / n as f64
            }
        };
        Judgement {
            games: n,
            invasions,
            invasion_rate: if n == 0 {
                0.0
            } else {
                invasions as f64 / n as f64
            },
            ci95: wilson95(invasions, n),
            mean_goal_changes: mean(|g| f64::from(g.goal_changes)),
            mean_terminal_distance: mean(|g| g.terminal_distance),
        }
    }
}

/// The games of `hlp` in `case` from each of `starts`, in start order: an evolved HLP on
/// the optimiser's lanes engine, the non-deceptive invader one game at a time (the same
/// games bit for bit either way).
pub fn play_starts(case: &Case, hlp: &InvaderHlp, starts: &[Poses]) -> Vec<GameSummary> {
    let starts: Vec<_> = starts.iter().map(|p| p.start(case.true_goal)).collect();
    match hlp {
        InvaderHlp::NonDeceptive => starts
            .iter()
            .map(|s| {
                let r = play_from(case, s, hlp, false);
                GameSummary::of(&r)
            })
            .collect(),
        InvaderHlp::Fuzzy { input, grid, genes } => {
            let mut out = vec![None; starts.len()];
            play_jobs_from(
                Rows::new(case, *input, grid, genes, genes.len()),
                &starts,
                &mut in_order(starts.len()),
                &mut |k, s| out[k] = Some(s),
            );
            out.into_iter().flatten().collect()
        }
    }
}

/// The training starts of a run of `settings` in `case`: the test start for a paper run.
pub fn training_starts(settings: &EvolveSettings, case: &Case) -> Result<Vec<Poses>, String> {
    let st = &settings.starts;
    Ok(st
        .dist
        .draw_set(case, Stream::Train, st.seed, st.n)?
        .into_iter()
        .map(|(_, p)| p)
        .collect())
}

/// The `n` held-out starts of `spec` for `seed` in `case`, checked to share no start with
/// `trained_on` (every training set the judged invader came from).
pub fn held_out(
    case: &Case,
    spec: StartSpec,
    seed: u64,
    n: u32,
    trained_on: &[Vec<Poses>],
) -> Result<Vec<Poses>, String> {
    let starts: Vec<Poses> = spec
        .draw_set(case, Stream::HeldOut, seed, n)?
        .into_iter()
        .map(|(_, p)| p)
        .collect();
    check_held_out(spec, seed, &starts, trained_on)?;
    Ok(starts)
}

/// Refuse held-out `starts` (of `spec` for `seed`) that share a start with one of
/// `trained_on`. The `paper` distribution holds the test start alone, so no seed helps
/// there: the sentence says so rather than asking for another seed.
pub fn check_held_out(
    spec: StartSpec,
    seed: u64,
    starts: &[Poses],
    trained_on: &[Vec<Poses>],
) -> Result<(), String> {
    let Some(k) = trained_on.iter().position(|t| !disjoint(t, starts)) else {
        return Ok(());
    };
    Err(if spec.dist.size().is_some() {
        format!(
            "{spec} holds the test start alone, which the judged invader trained on (training set {k}), so no seed gives an unseen start; judge on box or field starts"
        )
    } else {
        format!(
            "held-out starts of {spec} seed {seed} share a start with training set {k}; pick another --seed"
        )
    })
}

/// The starts the members of a front trained on: its run's training set, drawn in the
/// run's own case (the rule base `llp`, true goal `goal`, the front's defender), so that
/// held-out starts can be checked against it whatever defender judges them.
pub fn front_training_starts(
    llp: &RuleBaseFile,
    goal: Goal,
    settings: &EvolveSettings,
) -> Result<Vec<Poses>, String> {
    let case = Case::from_rule_base(llp, goal).with_defender(settings.defender);
    training_starts(settings, &case)
}

/// `hlp` in `case` judged on the `n` held-out starts of `spec` for `seed`, which must share
/// no start with `trained_on`: what `feint robustness` prints and the page's watch panel
/// says.
pub fn judge(
    case: &Case,
    hlp: &InvaderHlp,
    spec: StartSpec,
    seed: u64,
    n: u32,
    trained_on: &[Vec<Poses>],
) -> Result<Judgement, String> {
    let starts = held_out(case, spec, seed, n, trained_on)?;
    Ok(Judgement::of(&play_starts(case, hlp, &starts)))
}

/// [`judge`] on held-out `starts` already drawn (by a caller that reports the draw's
/// progress): checked against `trained_on`, then played.
pub fn judge_drawn(
    case: &Case,
    hlp: &InvaderHlp,
    spec: StartSpec,
    seed: u64,
    starts: &[Poses],
    trained_on: &[Vec<Poses>],
) -> Result<Judgement, String> {
    check_held_out(spec, seed, starts, trained_on)?;
    Ok(Judgement::of(&play_starts(case, hlp, starts)))
}

/// The held-out judgement's defaults: how many starts, of which distribution, from which
/// seed of the held-out stream. `feint robustness`, the report, the limits study and the
/// page all judge on these unless told otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldOut {
    pub starts: u32,
    pub dist: StartSpec,
    pub seed: u64,
}

impl HeldOut {
    pub const DEFAULT: HeldOut = HeldOut {
        starts: 1000,
        dist: StartSpec {
            dist: StartDist::Box,
            hard: false,
        },
        seed: 1,
    };

    /// The most held-out starts one judgement plays (`feint robustness`, the page).
    pub const MAX_STARTS: u32 = 1_000_000;

    /// The most held-out starts each invader of a table plays (the report's held-out
    /// table, the limits study), where every case's invaders play them.
    pub const MAX_TABLE_STARTS: u32 = 100_000;

    /// Refuses a number of held-out starts outside 1 to [`HeldOut::MAX_STARTS`].
    pub fn check_starts(starts: u32) -> Result<(), String> {
        if (1..=Self::MAX_STARTS).contains(&starts) {
            Ok(())
        } else {
            Err(format!(
                "held-out starts must number from 1 to {}, got {starts}",
                Self::MAX_STARTS
            ))
        }
    }
}

/// The training invasion rate of a robust front's member: one minus its first objective.
pub fn training_rate(front: &FrontFile, k: usize) -> Option<f64> {
    let m = front.members.get(k)?;
    (m.objectives.len() == 3).then(|| 1.0 - m.objectives[0])
}

/// One case of the held-out table: three invaders on the same unseen starts.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HeldOutRow {
    pub speeds: Speeds,
    pub goal: u8,
    pub input: u8,
    pub non_deceptive: Judgement,
    /// The paper-start front's Table 3 member.
    pub paper_member: usize,
    pub paper: Judgement,
    /// The robust front's member with the highest training invasion rate.
    pub robust_member: usize,
    pub robust: Judgement,
    pub robust_training_rate: f64,
}

/// The held-out rows of one scenario and goal, one per input set: `fronts[i]` is input
/// `i + 1`'s paper-start front with its Table 3 member and its robust front. All invaders
/// play the same `n` held-out starts of `spec` for `seed`, checked to be none of the
/// starts any of these fronts trained on.
pub fn held_out_rows(
    case: &Case,
    speeds: Speeds,
    fronts: &[(&FrontFile, usize, &FrontFile)],
    spec: StartSpec,
    seed: u64,
    n: u32,
) -> Result<Vec<HeldOutRow>, String> {
    let mut trained_on = Vec::new();
    for (paper, _, robust) in fronts {
        trained_on.push(training_starts(&paper.settings, case)?);
        trained_on.push(training_starts(&robust.settings, case)?);
    }
    let starts = held_out(case, spec, seed, n, &trained_on)?;
    let non_deceptive = Judgement::of(&play_starts(case, &InvaderHlp::NonDeceptive, &starts));
    let goal = case.true_goal as u8 + 1;
    fronts
        .iter()
        .map(|(paper, k, robust)| {
            let input = paper.settings.input;
            let judge = |f: &FrontFile, k: usize| -> Result<Judgement, String> {
                let hlp = InvaderHlp::fuzzy(input, f.genes(k)?)?;
                Ok(Judgement::of(&play_starts(case, &hlp, &starts)))
            };
            let r = robust.most_invading();
            Ok(HeldOutRow {
                speeds,
                goal,
                input: input.number(),
                non_deceptive: non_deceptive.clone(),
                paper_member: *k,
                paper: judge(paper, *k)?,
                robust_member: r,
                robust: judge(robust, r)?,
                robust_training_rate: training_rate(robust, r).unwrap_or(0.0),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_intervals_of_hand_values() {
        let close =
            |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 5e-5 && (a[1] - b[1]).abs() < 5e-5;
        // 0 of 10: [0, z²/n / (1 + z²/n)].
        assert!(
            close(wilson95(0, 10), [0.0, 0.277_53]),
            "{:?}",
            wilson95(0, 10)
        );
        assert!(
            close(wilson95(5, 10), [0.236_59, 0.763_41]),
            "{:?}",
            wilson95(5, 10)
        );
        assert!(
            close(wilson95(10, 10), [0.722_47, 1.0]),
            "{:?}",
            wilson95(10, 10)
        );
        assert!(
            close(wilson95(610, 1000), [0.579_40, 0.639_75]),
            "{:?}",
            wilson95(610, 1000)
        );
        assert_eq!(wilson95(0, 0), [0.0, 1.0]);
    }

    #[test]
    fn a_judgement_counts_its_games() {
        let g = |outcome, m, d| GameSummary {
            outcome,
            steps: 10,
            goal_changes: m,
            terminal_distance: d,
            objectives: [0.0, 0.0],
        };
        let j = Judgement::of(&[
            g(Outcome::Invasion, 2, 3.0),
            g(Outcome::Capture, 0, 1.0),
            g(Outcome::Invasion, 4, 5.0),
            g(Outcome::Timeout, 0, 7.0),
        ]);
        assert_eq!((j.games, j.invasions, j.invasion_rate), (4, 2, 0.5));
        assert_eq!(j.mean_goal_changes, 1.5);
        assert_eq!(j.mean_terminal_distance, 4.0);
        assert_eq!(j.ci95, wilson95(2, 4));
    }
}
