//! Judging an invader on starts it never saw (docs/MODEL.md, "Evolving over many
//! starts"): the held-out starts, the games from them, the invasion rate with its 95 %
//! Wilson interval, and the check that no held-out start is one the judged front trained
//! on. `feint robustness` and the report's held-out table call it.

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use crate::belief::Defender;
use crate::deception::front::FrontFile;
use crate::deception::lanes::{play_jobs_from, GameSummary, Rows};
use crate::deception::settings::{EvolveSettings, Objectives, Preset, StartSettings};
use crate::deception::starts::{disjoint, Poses, StartDist, StartSpec, Stream};
use crate::deception::{play_from, Case, InputSet, InvaderHlp};
use crate::experiment::svg::{Figure, Panel, DEFENDER, INVADER};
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

/// The budget of a case's robust run in `feint repro --robust`: NSGA-II at the paper's
/// crossover and mutation rates, every chromosome playing the first `starts` starts of
/// `dist`'s training stream, with the robust objectives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobustBudget {
    pub pop: u32,
    pub gens: u32,
    pub starts: u32,
    pub dist: StartSpec,
}

impl RobustBudget {
    /// The shipped robust fronts' budget. Chosen by measuring held-out rates against
    /// population, generations and training starts, within what lets all 27 runs finish
    /// in half an hour on two cores (README, "Robust fronts").
    pub const SHIPPED: RobustBudget = RobustBudget {
        pop: 200,
        gens: 80,
        starts: 128,
        dist: StartSpec {
            dist: StartDist::Box,
            hard: false,
        },
    };

    /// A budget small enough for tests.
    pub const QUICK: RobustBudget = RobustBudget {
        pop: 12,
        gens: 3,
        starts: 6,
        dist: StartSpec {
            dist: StartDist::Box,
            hard: false,
        },
    };

    /// The settings of the robust run of one case against the paper's defender; `seed`
    /// seeds both the optimiser and the training starts.
    pub fn settings(
        &self,
        speeds: Speeds,
        goal: Goal,
        input: InputSet,
        seed: u64,
        llp: String,
    ) -> EvolveSettings {
        EvolveSettings {
            pop: self.pop,
            gens: self.gens,
            seed,
            defender: Defender::DistanceDecrease,
            starts: StartSettings {
                dist: self.dist,
                seed,
                n: self.starts,
                objectives: Objectives::Robust,
            },
            ..EvolveSettings::paper(speeds, goal, input, llp)
        }
    }

    /// The budget in a few words, for the report.
    pub fn describe(&self) -> String {
        format!(
            "population {}, {} generations, {} `{}` training starts, crossover {}, mutation {}",
            self.pop,
            self.gens,
            self.starts,
            self.dist,
            Preset::PAPER.crossover,
            Preset::PAPER.mutation
        )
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
                let hlp = InvaderHlp::fuzzy(InputSet::from_number(input)?, f.genes(k)?)?;
                Ok(Judgement::of(&play_starts(case, &hlp, &starts)))
            };
            let r = robust.most_invading();
            Ok(HeldOutRow {
                speeds,
                goal,
                input,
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

fn pct(j: &Judgement) -> String {
    format!(
        "{:.1} % ({:.1}–{:.1})",
        100.0 * j.invasion_rate,
        100.0 * j.ci95[0],
        100.0 * j.ci95[1]
    )
}

/// How many times the paper-start member's held-out invasions the robust member's are
/// (`None` when the paper-start member invades from no start).
pub fn ratio(r: &HeldOutRow) -> Option<f64> {
    (r.paper.invasions > 0).then(|| r.robust.invasions as f64 / r.paper.invasions as f64)
}

/// The held-out table as Markdown, one row per case.
pub fn held_out_md(rows: &[HeldOutRow]) -> String {
    let mut s = String::from("| scenario | goal | input | non-deceptive | paper-start member | robust member | robust, training | robust / paper |\n|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        writeln!(
            s,
            "| {} | G{} | {} | {} | {}: {} | {}: {} | {:.1} % | {} |",
            r.speeds,
            r.goal,
            r.input,
            pct(&r.non_deceptive),
            r.paper_member,
            pct(&r.paper),
            r.robust_member,
            pct(&r.robust),
            100.0 * r.robust_training_rate,
            ratio(r).map_or("–".into(), |x| format!("{x:.2}"))
        )
        .ok();
    }
    s
}

/// The aim of the robust fronts, checked on the rows: in the superior-invader and equal
/// cases the robust member invades from at least twice as many held-out starts as the
/// paper-start member, and from at least half of them where the invader is faster.
pub fn aim_md(rows: &[HeldOutRow]) -> String {
    let name = |r: &HeldOutRow| format!("{} G{} input {}", r.speeds, r.goal, r.input);
    let fast: Vec<&HeldOutRow> = rows
        .iter()
        .filter(|r| matches!(r.speeds, Speeds::SuperiorInvader | Speeds::Equal))
        .collect();
    let doubled: Vec<&&HeldOutRow> = fast
        .iter()
        .filter(|r| r.robust.invasions >= 2 * r.paper.invasions && r.robust.invasions > 0)
        .collect();
    let missed: Vec<String> = fast
        .iter()
        .filter(|r| !(r.robust.invasions >= 2 * r.paper.invasions && r.robust.invasions > 0))
        .map(|r| name(r))
        .collect();
    let sup: Vec<&HeldOutRow> = rows
        .iter()
        .filter(|r| r.speeds == Speeds::SuperiorInvader)
        .collect();
    let half: Vec<String> = sup
        .iter()
        .filter(|r| r.robust.invasion_rate < 0.5)
        .map(|r| name(r))
        .collect();
    let capped = fast.iter().filter(|r| r.paper.invasion_rate > 0.5).count();
    let mut s = format!(
        "Robust member at least twice the paper-start member's held-out invasions (and at least one): {} of {} superior-invader and equal cases",
        doubled.len(),
        fast.len()
    );
    if !missed.is_empty() {
        write!(s, "; missed in {}", missed.join(", ")).ok();
    }
    writeln!(
        s,
        ". In {capped} of them the paper-start member already invades from more than half of the starts, so no member can double it."
    )
    .ok();
    write!(
        s,
        "\nRobust member invading from at least 50 % of the held-out starts where the invader is faster: {} of {}",
        sup.len() - half.len(),
        sup.len()
    )
    .ok();
    if !half.is_empty() {
        write!(s, "; below it in {}", half.join(", ")).ok();
    }
    s.push_str(".\n");
    s
}

/// The held-out rates of the three invaders with their 95 % intervals, one panel per
/// speed scenario, the nine cases of each along x.
pub fn held_out_svg(rows: &[HeldOutRow]) -> String {
    const NON_DECEPTIVE: &str = "#777777";
    let mut fig = Figure::new(3.0 * 330.0 + 60.0, 360.0);
    for (si, speeds) in Speeds::ALL.iter().enumerate() {
        let p = Panel {
            x: 60.0 + si as f64 * 330.0,
            y: 40.0,
            w: 280.0,
            h: 250.0,
            xr: (0.0, 9.0),
            yr: (0.0, 1.0),
        };
        let labels: Vec<String> = rows
            .iter()
            .filter(|r| r.speeds == *speeds)
            .map(|r| format!("G{} i{}", r.goal, r.input))
            .collect();
        let p = fig.category_panel(
            p,
            &format!("{speeds}"),
            &labels,
            "true goal, input set",
            "held-out invasion rate",
        );
        for (c, r) in rows.iter().filter(|r| r.speeds == *speeds).enumerate() {
            let x = c as f64 + 0.5;
            for (dx, j, colour) in [
                (-0.25, &r.non_deceptive, NON_DECEPTIVE),
                (0.0, &r.paper, DEFENDER),
                (0.25, &r.robust, INVADER),
            ] {
                fig.line(
                    &p,
                    &[(x + dx, j.ci95[0]), (x + dx, j.ci95[1])],
                    colour,
                    1.5,
                    None,
                );
                fig.circle(&p, x + dx, j.invasion_rate, 3.0, true, colour, colour);
            }
        }
    }
    fig.legend(
        60.0,
        348.0,
        &[
            (NON_DECEPTIVE, "non-deceptive invader"),
            (DEFENDER, "paper-start Table 3 member"),
            (INVADER, "robust member (highest training rate)"),
        ],
    );
    fig.finish()
}

/// What limits a robust front in one case, on the held-out starts: how far member 0's
/// held-out rate is below its training rate (generalisation), below the best held-out
/// rate any member of the front reaches (selection on the training starts), and below
/// the share of starts some member of the robust or the paper-start front invades from
/// (what the fronts can do at all).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsCase {
    pub speeds: Speeds,
    pub goal: u8,
    pub input: u8,
    pub robust_members: usize,
    pub paper_members: usize,
    pub training_rate: f64,
    pub held_out_rate: f64,
    /// The member of the robust front with the highest held-out rate, in hindsight.
    pub best_member: usize,
    pub best_member_rate: f64,
    /// The share of the held-out starts some member of the robust front invades from.
    pub robust_coverage: f64,
    /// The same for the paper-start front.
    pub paper_coverage: f64,
    /// The share some member of either front invades from.
    pub any_coverage: f64,
    pub non_deceptive_rate: f64,
}

/// Every member of both fronts of a case on the same `n` held-out starts.
pub fn limits_case(
    case: &Case,
    speeds: Speeds,
    paper: &FrontFile,
    robust: &FrontFile,
    spec: StartSpec,
    seed: u64,
    n: u32,
) -> Result<LimitsCase, String> {
    let trained_on = vec![
        training_starts(&paper.settings, case)?,
        training_starts(&robust.settings, case)?,
    ];
    let starts = held_out(case, spec, seed, n, &trained_on)?;
    let input = InputSet::from_number(robust.settings.input)?;
    let invaded = |f: &FrontFile, k: usize| -> Result<Vec<bool>, String> {
        let hlp = InvaderHlp::fuzzy(input, f.genes(k)?)?;
        Ok(play_starts(case, &hlp, &starts)
            .iter()
            .map(|g| g.outcome == Outcome::Invasion)
            .collect())
    };
    let rate = |v: &[bool]| v.iter().filter(|&&x| x).count() as f64 / v.len().max(1) as f64;
    let union = |acc: &mut Vec<bool>, v: &[bool]| {
        for (a, b) in acc.iter_mut().zip(v) {
            *a |= *b;
        }
    };
    let mut robust_any = vec![false; starts.len()];
    let (mut best_member, mut best_member_rate, mut held_out_rate) = (0, -1.0, 0.0);
    for k in 0..robust.members.len() {
        let v = invaded(robust, k)?;
        let r = rate(&v);
        if k == robust.most_invading() {
            held_out_rate = r;
        }
        if r > best_member_rate {
            (best_member, best_member_rate) = (k, r);
        }
        union(&mut robust_any, &v);
    }
    let mut paper_any = vec![false; starts.len()];
    for k in 0..paper.members.len() {
        union(&mut paper_any, &invaded(paper, k)?);
    }
    let mut any = robust_any.clone();
    union(&mut any, &paper_any);
    let honest = Judgement::of(&play_starts(case, &InvaderHlp::NonDeceptive, &starts));
    Ok(LimitsCase {
        speeds,
        goal: case.true_goal as u8 + 1,
        input: input.number(),
        robust_members: robust.members.len(),
        paper_members: paper.members.len(),
        training_rate: training_rate(robust, robust.most_invading()).unwrap_or(0.0),
        held_out_rate,
        best_member,
        best_member_rate: best_member_rate.max(0.0),
        robust_coverage: rate(&robust_any),
        paper_coverage: rate(&paper_any),
        any_coverage: rate(&any),
        non_deceptive_rate: honest.invasion_rate,
    })
}

/// One robust run of the sweep: member 0's training and held-out rates at a budget.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepRun {
    pub speeds: Speeds,
    pub goal: u8,
    pub input: u8,
    pub pop: u32,
    pub gens: u32,
    pub starts: u32,
    pub training_rate: f64,
    pub held_out_rate: f64,
    pub wall_s: f64,
}

/// `feint study robust-limits`' file: the limits of every case it looked at and its sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsFile {
    pub format: String,
    pub version: u32,
    pub held_out: u32,
    pub held_out_seed: u64,
    pub cases: Vec<LimitsCase>,
    pub sweep: Vec<SweepRun>,
}

pub const LIMITS_FORMAT: &str = "feint-robust-limits";

impl LimitsFile {
    pub fn parse(text: &str) -> Result<LimitsFile, String> {
        let f: LimitsFile = serde_json::from_str(text).map_err(|e| e.to_string())?;
        if f.format != LIMITS_FORMAT || f.version != 1 {
            return Err(format!("not a version 1 {LIMITS_FORMAT} file"));
        }
        Ok(f)
    }

    /// The report's section on what limits the robust fronts, from this file.
    pub fn section_md(&self) -> String {
        let p = |x: f64| format!("{:.1} %", 100.0 * x);
        let mut s = format!(
            "`feint study robust-limits --out docs/repro` plays every member of both fronts of each case on its {} held-out `box` starts (seed {}). Member 0's training rate against its held-out rate is the generalisation gap; the best member in hindsight shows what choosing on the training starts costs; the share of starts some member of either front invades from bounds what any one member of these fronts can reach.\n\n",
            self.held_out, self.held_out_seed
        );
        s.push_str("| scenario | goal | input | robust member 0: training | held-out | best robust member, held-out | starts some robust member invades from | some paper-start member | either front | non-deceptive |\n|---|---|---|---|---|---|---|---|---|---|\n");
        for c in &self.cases {
            writeln!(
                s,
                "| {} | G{} | {} | {} | {} | {}: {} | {} | {} | {} | {} |",
                c.speeds,
                c.goal,
                c.input,
                p(c.training_rate),
                p(c.held_out_rate),
                c.best_member,
                p(c.best_member_rate),
                p(c.robust_coverage),
                p(c.paper_coverage),
                p(c.any_coverage),
                p(c.non_deceptive_rate)
            )
            .ok();
        }
        let n = self.cases.len().max(1) as f64;
        let gap: f64 = self
            .cases
            .iter()
            .map(|c| c.training_rate - c.held_out_rate)
            .sum::<f64>()
            / n;
        let sel: f64 = self
            .cases
            .iter()
            .map(|c| c.best_member_rate - c.held_out_rate)
            .sum::<f64>()
            / n;
        let cap: f64 = self
            .cases
            .iter()
            .map(|c| c.any_coverage - c.held_out_rate)
            .sum::<f64>()
            / n;
        writeln!(
            s,
            "\nMean over these {} cases, in points of held-out rate below member 0's training rate: {:.1}; below the best member's held-out rate: {:.1}; below the share of starts either front invades from: {:.1}.",
            self.cases.len(),
            100.0 * gap,
            100.0 * sel,
            100.0 * cap
        )
        .ok();
        if !self.sweep.is_empty() {
            s.push_str("\nMember 0 against the budget and the number of training starts (robust runs of this study, seed 1):\n\n| scenario | goal | input | population | generations | training starts | training rate | held-out rate | wall s |\n|---|---|---|---|---|---|---|---|---|\n");
            for r in &self.sweep {
                writeln!(
                    s,
                    "| {} | G{} | {} | {} | {} | {} | {} | {} | {:.1} |",
                    r.speeds,
                    r.goal,
                    r.input,
                    r.pop,
                    r.gens,
                    r.starts,
                    p(r.training_rate),
                    p(r.held_out_rate),
                    r.wall_s
                )
                .ok();
            }
        }
        s
    }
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
