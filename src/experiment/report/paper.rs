//! The paper's sections of the report, in the paper's order: Fig. 4 (the capture test),
//! Figs 5–6 (the non-deceptive invader), Table 2 and Fig. 7 (the fronts), Table 3 (the
//! selected members), Figs 8–13 (their games, and the paper's narrated games beside
//! ours). Each section appends its Markdown, its figures and its part of `results.json`.

use serde::Serialize;

use super::figures;
use super::{Out, ReportInputs};
use crate::deception::front::{FrontFile, Member};
use crate::deception::{play, Case, DeceptionResult, InputSet, InvaderHlp, PENALTY};
use crate::experiment::llp::play_single_goal;
use crate::experiment::paper::capture::{capture_cases, CaptureCase, CAPTURE_TOLERANCE};
use crate::experiment::paper::narrated;
use crate::experiment::paper::select::select_members;
use crate::experiment::study::deceivability::Story;
use crate::game::{Goal, Outcome, Speeds};

/// The budget line of `results.json`.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct BudgetRow {
    pub pop: u32,
    pub gens: u32,
    pub seed: u64,
    pub shipped_fronts: bool,
}

/// One game of the non-deceptive invader.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NonDeceptiveRow {
    pub speeds: Speeds,
    pub goal: u8,
    pub outcome: Outcome,
    pub time_s: f64,
    pub terminal_distance: f64,
}

/// One case's front.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseRow {
    pub speeds: Speeds,
    pub goal: u8,
    pub input: u8,
    pub hypervolume: f64,
    pub paper_hypervolume: Option<f64>,
    /// The invading members' objectives.
    pub front: Vec<[f64; 2]>,
    pub evaluations: u64,
    pub wall_s: f64,
}

/// One selected deceptive member's game.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DeceptiveRow {
    pub speeds: Speeds,
    pub goal: u8,
    pub input: u8,
    pub member: usize,
    pub outcome: Outcome,
    pub goal_changes: u32,
    pub terminal_distance: f64,
    pub objectives: [f64; 2],
    pub time_s: f64,
}

fn seconds(r: &DeceptionResult) -> f64 {
    r.steps as f64 / 10.0
}

/// The position of a scenario in [`Speeds::ALL`].
pub(super) fn scenario(s: Speeds) -> usize {
    Speeds::ALL.iter().position(|&x| x == s).unwrap_or(0)
}

/// The front of scenario `si`, goal `goal` and input set `input` (both 1-based) among the
/// 27 in case order.
pub(super) fn front(fronts: &[FrontFile], si: usize, goal: u8, input: u8) -> &FrontFile {
    &fronts[si * 9 + (goal as usize - 1) * 3 + input as usize - 1]
}

/// The fuzzy invader of a front's member `k`.
fn member(f: &FrontFile, k: usize) -> Result<InvaderHlp, String> {
    InvaderHlp::fuzzy(f.settings.input, f.genes(k)?)
}

/// The header: budget, sources, defender.
pub fn header(a: &ReportInputs, o: &mut Out) {
    let s = &a.setup;
    let wall_s: f64 = a.paper.iter().map(|f| f.wall_s).sum();
    // The report is a pure function of the fronts (docs/repro/ is checked against it by a
    // test, and a merge of shards is the one-machine report), so it states the wall time
    // of their evolve runs, not of this process.
    o.md.push_str("# feint: reproduction report\n\n");
    o.md.push_str(&format!(
        "Budget: population {}, {} generations (initial population = generation 1), seed {}; fronts {}.\n{} {:.1} s. LLPs from `{}`.\n\n",
        s.pop,
        s.gens,
        s.seed,
        if s.paper_shipped { "loaded from the shipped files" } else { "evolved by this run" },
        if s.paper_shipped {
            "Wall time of the 27 evolve runs (the shipped files' `wall_s`, summed):"
        } else {
            "Wall time of the 27 evolve runs (their fronts' `wall_s`, summed):"
        },
        wall_s,
        s.policies.display()
    ));
    if !s.defender.is_distance_decrease() {
        o.md.push_str(&format!(
            "Defender: `{}` (docs/MODEL.md, Defenders); fronts evolved and games played against it.\n\n",
            s.defender
        ));
    }
    o.results.budget = BudgetRow {
        pop: s.pop,
        gens: s.gens,
        seed: s.seed,
        shipped_fronts: s.paper_shipped,
    };
    o.results.wall_s = wall_s;
}

/// Fig. 4: the capture test of the LLPs.
pub fn capture(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    let mut capture: Vec<CaptureCase> = Vec::new();
    let mut paths = Vec::new();
    for f in &a.llps {
        capture.extend(capture_cases(f));
        let (i, d) = f.controllers();
        for goal in 0..3 {
            let r = play_single_goal(f.speeds, &i, &d, goal);
            paths.push(
                r.path
                    .iter()
                    .map(|(p, q)| (p.x, p.y, q.x, q.y))
                    .collect::<Vec<_>>(),
            );
        }
    }
    o.figure("fig4-capture-test.svg", figures::fig4(&capture, &paths));
    o.md.push_str("## Fig. 4: capture test of the LLPs\n\n![Fig. 4](figures/fig4-capture-test.svg)\n\n| scenario | goal | outcome | capture point | optimal | error |\n|---|---|---|---|---|---|\n");
    let pt =
        |p: Option<[f64; 2]>| p.map_or("–".into(), |p| format!("({:.2}, {:.2})", p[0], p[1]));
    for c in &capture {
        o.md.push_str(&format!(
            "| {} | G{} | {} | {} | {} | {} |\n",
            c.speeds,
            c.goal,
            c.outcome.name(),
            pt(c.capture_point),
            pt(c.optimal_capture_point),
            c.distance_to_optimal
                .map_or("–".into(), |d| format!("{d:.3}"))
        ));
    }
    let pass = capture
        .iter()
        .filter(|c| c.passes(CAPTURE_TOLERANCE))
        .count();
    o.md.push_str(&format!("\n{pass}/9 captured within {CAPTURE_TOLERANCE} of the optimal capture point (paper: \"close\" in all cases).\n\n"));
    o.results.capture_test = capture;
    Ok(())
}

/// Figs 5–6: the non-deceptive invader.
pub fn non_deceptive(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    o.md.push_str("## Figs 5–6: the non-deceptive invader\n\nThe paper: captured in every case.\n\n| scenario | G1 | G2 | G3 |\n|---|---|---|---|\n");
    for f in &a.llps {
        let games: Vec<(u8, DeceptionResult)> = Goal::ALL
            .iter()
            .map(|&g| {
                let c = Case::from_rule_base(f, g).with_defender(a.setup.defender);
                (g.number(), play(&c, &InvaderHlp::NonDeceptive, true))
            })
            .collect();
        let refs: Vec<(u8, &_)> = games.iter().map(|(g, r)| (*g, r)).collect();
        o.figure(
            &format!("fig5-6-non-deceptive-{}.svg", f.speeds.name()),
            figures::trajectories(&format!("Non-deceptive invader, {}", f.speeds), &refs),
        );
        o.md.push_str(&format!("| {} |", f.speeds));
        for (goal, r) in games {
            o.md.push_str(&format!(" {} at {:.1} s |", r.outcome.name(), seconds(&r)));
            o.results.non_deceptive.push(NonDeceptiveRow {
                speeds: f.speeds,
                goal,
                outcome: r.outcome,
                time_s: seconds(&r),
                terminal_distance: r.terminal_distance,
            });
        }
        o.md.push('\n');
    }
    for s in Speeds::ALL {
        o.md.push_str(&format!(
            "\n![{s}](figures/fig5-6-non-deceptive-{}.svg)\n",
            s.name()
        ));
    }
    Ok(())
}

/// Table 3's member of every case (`[scenario][goal][input]`), by the knee rule.
pub fn selected(fronts: &[FrontFile]) -> [[[usize; 3]; 3]; 3] {
    let mut out = [[[0usize; 3]; 3]; 3];
    for (si, per_goal) in out.iter_mut().enumerate() {
        for (g, row) in per_goal.iter_mut().enumerate() {
            let refs: Vec<&[Member]> = (1..=3u8)
                .map(|i| front(fronts, si, g as u8 + 1, i).members.as_slice())
                .collect();
            for (cell, k) in row.iter_mut().zip(select_members(&refs)) {
                *cell = k;
            }
        }
    }
    out
}

/// Table 2 and Fig. 7: the fronts of all 27 cases.
pub fn fronts(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    let mut hv = [[[0.0; 3]; 3]; 3];
    for (si, s) in Speeds::ALL.into_iter().enumerate() {
        let mut objs: [[Vec<[f64; 2]>; 3]; 3] = Default::default();
        for (g, per_input) in objs.iter_mut().enumerate() {
            for (i, cell) in per_input.iter_mut().enumerate() {
                let f = front(&a.paper, si, g as u8 + 1, i as u8 + 1);
                hv[si][g][i] = f.hypervolume.last().copied().unwrap_or(0.0);
                *cell = f.members.iter().map(|m| m.pair()).collect();
                o.results.cases.push(CaseRow {
                    speeds: s,
                    goal: g as u8 + 1,
                    input: i as u8 + 1,
                    hypervolume: hv[si][g][i],
                    paper_hypervolume: crate::experiment::paper::table2(s).map(|t| t[g][i]),
                    front: f
                        .members
                        .iter()
                        .map(|m| m.pair())
                        .filter(|o| o[0] < PENALTY)
                        .collect(),
                    evaluations: f.evaluations,
                    wall_s: f.wall_s,
                });
            }
        }
        o.figure(
            &format!("fig7-fronts-{}.svg", s.name()),
            figures::fronts_figure(s, &objs),
        );
    }
    o.md.push_str("\n## Table 2: normalised hypervolume (reference (40, 1), divided by 40); bold where ours ≥ the paper's\n\n");
    o.md.push_str(&figures::table2_md(&hv));
    for s in Speeds::ALL {
        o.md.push_str(&format!(
            "\n![Fig. 7 {s}](figures/fig7-fronts-{}.svg)\n",
            s.name()
        ));
    }
    Ok(())
}

/// Table 3: the selected members' objectives.
pub fn table3(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    let chosen = selected(&a.paper);
    let mut sel = [[[None; 3]; 3]; 3];
    for (si, per_goal) in sel.iter_mut().enumerate() {
        for (g, row) in per_goal.iter_mut().enumerate() {
            for (i, cell) in row.iter_mut().enumerate() {
                let f = front(&a.paper, si, g as u8 + 1, i as u8 + 1);
                *cell = f.members.get(chosen[si][g][i]).map(|m| m.pair());
            }
        }
    }
    o.md.push_str(
        "\n## Table 3: selected members (f1 = goal changes, f2 = 1/terminal distance)\n\n",
    );
    o.md.push_str("Selection rule (`experiment::select`, a knee rule): each front's knee is its invading member farthest from the line through its two extremes, objectives scaled to [0, 1] over the front (fewest changes with one or two invaders); then the knee m that the most of the three fronts have a member at (then the one closest to the knees, then the smaller) is taken on every front that has it, the others keep their knee.\n\n");
    o.md.push_str(&figures::table3_md(&sel));
    Ok(())
}

/// Figs 8–13: the selected deceptive members played.
pub fn deceptive(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    let chosen = selected(&a.paper);
    o.md.push_str("\n## Figs 8–13: the selected deceptive members\n\n| scenario | input | G1 | G2 | G3 |\n|---|---|---|---|---|\n");
    let mut invasions = 0;
    for f in &a.llps {
        let si = scenario(f.speeds);
        for input in InputSet::ALL.map(InputSet::number) {
            let mut games = Vec::new();
            for goal in Goal::ALL {
                let fr = front(&a.paper, si, goal.number(), input);
                let k = chosen[si][goal.index()][input as usize - 1];
                let case = Case::from_rule_base(f, goal).with_defender(a.setup.defender);
                games.push((goal.number(), k, play(&case, &member(fr, k)?, true)));
            }
            let refs: Vec<(u8, &_)> = games.iter().map(|(g, _, r)| (*g, r)).collect();
            o.figure(
                &format!("fig8-13-deceptive-{}-input{input}.svg", f.speeds.name()),
                figures::trajectories(
                    &format!("Deceptive invader, {}, Input {input}", f.speeds),
                    &refs,
                ),
            );
            o.md.push_str(&format!("| {} | {input} |", f.speeds));
            for (goal, k, r) in games {
                invasions += usize::from(r.outcome == Outcome::Invasion);
                o.md.push_str(&format!(
                    " member {k}: {} at {:.1} s, m = {} |",
                    r.outcome.name(),
                    seconds(&r),
                    r.goal_changes
                ));
                o.results.deceptive.push(DeceptiveRow {
                    speeds: f.speeds,
                    goal,
                    input,
                    member: k,
                    outcome: r.outcome,
                    goal_changes: r.goal_changes,
                    terminal_distance: r.terminal_distance,
                    objectives: r.objectives,
                    time_s: seconds(&r),
                });
            }
            o.md.push('\n');
        }
    }
    o.md.push_str(&format!(
        "\n{invasions}/27 selected deceptive members invade (the paper: most of its 18).\n"
    ));
    for f in &a.llps {
        for input in InputSet::ALL.map(InputSet::number) {
            o.md.push_str(&format!(
                "\n![{} input {input}](figures/fig8-13-deceptive-{}-input{input}.svg)\n",
                f.speeds,
                f.speeds.name()
            ));
        }
    }
    Ok(())
}

/// Figs 8–13 in words: the paper's narrated games beside the shipped members' games.
pub fn narrated(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    o.md.push_str("\n## Figs 8–13: the paper's narrated games and ours\n\n");
    o.md.push_str("The paper tells one game of each deception figure in words. Beside it, the shipped member of the same case whose game tells the same story: the same sequence of pretended goals, ending within 15 % of the paper's end time (at least 85 % of its last narrated time where it states no end); where no member does, the closest one (fewest edits to the goal sequence, then the closest end). Times in seconds; the belief is the defender's (eq. 13).\n\n");
    let papers = narrated::paper_stories();
    let mut ours = Vec::new();
    for p in &papers {
        let si = scenario(p.speeds);
        let fr = front(&a.paper, si, p.goal, p.input);
        let case = Case::from_rule_base(&a.llps[si], Goal::try_from(p.goal)?);
        let games = (0..fr.members.len())
            .map(|k| {
                let r = play(&case, &member(fr, k)?, true);
                Ok(Story::of(&r.trajectory, r.outcome))
            })
            .collect::<Result<Vec<_>, String>>()?;
        ours.push(games);
    }
    o.md.push_str(&narrated::table_md(&papers, &ours));
    Ok(())
}
