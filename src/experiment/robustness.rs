//! Judging an invader on starts it never saw (docs/MODEL.md, "Evolving over many
//! starts"): the held-out starts, the games from them, the invasion rate with its 95 %
//! Wilson interval, and the check that no held-out start is one the judged front trained
//! on. `feint robustness` and the report's held-out table call it.

use serde::Serialize;

use crate::deception::lanes::{play_jobs_from, GameSummary};
use crate::deception::settings::EvolveSettings;
use crate::deception::starts::{disjoint, Poses, StartSpec, Stream};
use crate::deception::{play_from, Case, InvaderHlp};
use crate::game::{Goal, Outcome};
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
                GameSummary {
                    outcome: r.outcome,
                    steps: r.steps,
                    goal_changes: r.goal_changes,
                    terminal_distance: r.terminal_distance,
                    objectives: r.objectives,
                }
            })
            .collect(),
        InvaderHlp::Fuzzy { input, grid, genes } => {
            let mut out = vec![None; starts.len()];
            play_jobs_from(
                case,
                *input,
                grid,
                genes,
                genes.len(),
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
    if let Some(k) = trained_on.iter().position(|t| !disjoint(t, &starts)) {
        return Err(format!(
            "held-out starts of {spec} seed {seed} share a start with training set {k}; pick another --seed"
        ));
    }
    Ok(starts)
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
