//! The report's section on deception from unseen starts: the held-out table of the
//! robust fronts, the aim's check, the figure, and what limits the robust fronts.

use std::fmt::Write;

use serde::Serialize;

use super::{held_out_rows, HeldOut, HeldOutRow, Judgement, LimitsFile};
use crate::deception::front::FrontFile;
use crate::deception::Case;
use crate::experiment::report::{self, Out, ReportInputs};
use crate::experiment::svg::{Figure, Panel, DEFENDER, INVADER};
use crate::game::{Goal, Speeds};
use crate::moo::par_map;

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

impl LimitsFile {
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

/// The held-out judgement in `results.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HeldOutResults {
    /// The robust fronts' budget, from their settings.
    pub budget: RobustBudgetRow,
    pub held_out: HeldOutRowSettings,
    pub cases: Vec<HeldOutRow>,
    /// The robust runs' wall time, summed.
    pub wall_s: f64,
}

/// The robust fronts' budget as `results.json` states it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobustBudgetRow {
    pub pop: u32,
    pub gens: u32,
    pub starts: u32,
    pub start_dist: String,
    pub start_seed: u64,
}

/// The held-out starts as `results.json` states them.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HeldOutRowSettings {
    pub starts: u32,
    pub start_dist: String,
    pub seed: u64,
}

/// The section: each case's three invaders on the same unseen starts, the aim's check,
/// the figure, then what limits the robust fronts.
pub fn section(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    o.md.push_str("\n## Deception on unseen starts: robust fronts, held out\n\n");
    let Some(robust) = &a.robust else {
        o.md.push_str(if a.setup.defender.is_distance_decrease() {
            "No robust fronts in this run: `feint repro --robust` evolves them, `--use-shipped-fronts` reports on the shipped ones.\n"
        } else {
            "Robust fronts are evolved against the paper's defender only.\n"
        });
        return Ok(());
    };
    let HeldOut {
        dist: spec, seed, ..
    } = HeldOut::DEFAULT;
    let n = a.setup.held_out;
    let selected = report::paper::selected(&a.paper);
    let groups: Vec<(usize, Goal)> = (0..Speeds::ALL.len())
        .flat_map(|si| Goal::ALL.map(move |g| (si, g)))
        .collect();
    let rows = par_map(&groups, |&(si, goal)| {
        let case = Case::from_rule_base(&a.llps[si], goal);
        let g = goal.index();
        let per: Vec<(&FrontFile, usize, &FrontFile)> = (0..3)
            .map(|i| {
                let c = si * 9 + g * 3 + i;
                (&a.paper[c], selected[si][g][i], &robust[c])
            })
            .collect();
        held_out_rows(&case, Speeds::ALL[si], &per, spec, seed, n)
    });
    let rows: Vec<HeldOutRow> = rows
        .into_iter()
        .collect::<Result<Vec<_>, String>>()?
        .into_iter()
        .flatten()
        .collect();
    let s0 = &robust[0].settings;
    let wall: f64 = robust.iter().map(|f| f.wall_s).sum();
    o.md.push_str(&format!(
        "Each case's three invaders play the same {n} held-out `{spec}` starts (seed {seed} of the held-out stream; none is a start any front of the case trained on, docs/MODEL.md, \"Evolving over many starts\"): the non-deceptive invader, the paper-start front's Table 3 member, and the robust front's member with the highest training invasion rate (chosen on the training starts, never on these). Invasion rates with their 95 % Wilson intervals; `feint robustness --speeds S --goal G (--input N [--robust] | --non-deceptive)` plays one of them.\n\nRobust fronts: population {}, {} generations, {} `{}` training starts of seed {}, robust objectives, against the paper's defender.\nWall time of the 27 robust evolve runs (their fronts' `wall_s`, summed): {wall:.1} s.\n\n",
        s0.pop, s0.gens, s0.starts.n, s0.starts.dist, s0.starts.seed
    ));
    o.md.push_str(&held_out_md(&rows));
    o.md.push('\n');
    o.md.push_str(&aim_md(&rows));
    o.figure("held-out.svg", held_out_svg(&rows));
    o.md.push_str("\n![Held-out invasion rates](figures/held-out.svg)\n");
    o.md.push_str("\n### What limits the robust fronts\n\n");
    match &a.robust_limits {
        Some(f) => o.md.push_str(&f.section_md()),
        None => o.md.push_str(&format!(
            "No file at `{}`: `feint study robust-limits --out docs/repro` makes it.\n",
            a.setup.robust_limits.display()
        )),
    }
    o.results.robust = Some(HeldOutResults {
        budget: RobustBudgetRow {
            pop: s0.pop,
            gens: s0.gens,
            starts: s0.starts.n,
            start_dist: s0.starts.dist.name(),
            start_seed: s0.starts.seed,
        },
        held_out: HeldOutRowSettings {
            starts: n,
            start_dist: spec.name(),
            seed,
        },
        cases: rows,
        wall_s: wall,
    });
    Ok(())
}
