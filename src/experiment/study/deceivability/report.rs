//! The report's section on how deceivable the defender is: the study's table and
//! figure, and the paper-calibrated LLPs from the calibration logs.

use super::{default_grid, CalibrationLog, CaseResult, SettingResult, StudyFile};
use crate::experiment::paper;
use crate::experiment::paper::capture::CAPTURE_TOLERANCE;
use crate::experiment::report::{Out, ReportInputs};
use crate::game::Speeds;

/// The report's section on a study: per scenario the best passing settings, the best
/// hypervolume any passing setting reaches per goal, and one sentence drawn from those
/// numbers. `figure` is the path of the study's figure, relative to the report.
pub fn study_md(file: &StudyFile, figure: &str) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let mut scenarios: Vec<Speeds> = Vec::new();
    for r in &file.settings {
        if !scenarios.contains(&r.speeds) {
            scenarios.push(r.speeds);
        }
    }
    let b = &file.budget;
    writeln!(
        s,
        "`feint study deceivability` trained {} LLP settings ({} FACL games each), ran the capture test and evolved the three goals with input set {} (population {}, {} generations, seed {}): {:.0} s of wall time on this machine, shared with other work while it ran ({:.0} s of work summed over the settings, which run in parallel).\n",
        file.settings.len(),
        b.epochs,
        b.input,
        b.pop,
        b.gens,
        b.evolve_seed,
        file.elapsed_s,
        file.wall_s
    ).ok();
    let (wis, wds, seeds) = default_grid();
    let in_grid = file
        .settings
        .iter()
        .filter(|r| {
            r.speeds != Speeds::SuperiorDefender
                && wis.contains(&r.wi)
                && wds.contains(&r.wd)
                && seeds.contains(&r.seed)
        })
        .count();
    let full = wis.len() * wds.len() * seeds.len() * 2;
    let mut per_seed: Vec<(u64, usize)> = Vec::new();
    for r in &file.settings {
        match per_seed.iter_mut().find(|(k, _)| *k == r.seed) {
            Some(e) => e.1 += 1,
            None => per_seed.push((r.seed, 1)),
        }
    }
    per_seed.sort();
    writeln!(
        s,
        "The file holds {in_grid} of the default grid's {full} settings (W_I 0.50–0.90 × W_D 0.30–0.90 in steps of 0.05 × seeds 1–4, equal and superior-invader){}; settings per training seed: {}. Running the same command again continues it.\n",
        if in_grid < file.settings.len() {
            format!(" and {} others", file.settings.len() - in_grid)
        } else {
            String::new()
        },
        per_seed
            .iter()
            .map(|(k, n)| format!("seed {k}: {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
    .ok();
    writeln!(s, "![capture error against hypervolume]({figure})\n").ok();
    let mut parts = Vec::new();
    let mut reached_any = false;
    for &sp in &scenarios {
        let all = file.settings.iter().filter(|r| r.speeds == sp).count();
        let passing = file.passing(sp);
        writeln!(
            s,
            "**{sp}**: {} of {all} settings pass the capture test. The best passing settings (least Table 2 shortfall over the three goals, input set {}):\n",
            passing.len(),
            b.input
        ).ok();
        s.push_str("| W_I | W_D | seed | capture error | G1 HV / paper | G2 HV / paper | G3 HV / paper | Table 3 member: m, d, belief lag (G1; G2; G3) |\n|---|---|---|---|---|---|---|---|\n");
        let cell = |c: &CaseResult| {
            format!(
                "{:.3} / {}",
                c.hypervolume,
                c.paper_hypervolume
                    .map_or("–".into(), |p| format!("{p:.3}"))
            )
        };
        let member = |c: &CaseResult| match (c.m, c.d) {
            (Some(m), Some(d)) => format!(
                "{m}, {d:.1}, {}",
                c.belief_lag_s.map_or("–".into(), |l| format!("{l:.1} s"))
            ),
            _ => "no invasion".into(),
        };
        for r in passing.iter().take(5) {
            writeln!(
                s,
                "| {:.2} | {:.2} | {} | {:.2} | {} | {} | {} | {} |",
                r.wi,
                r.wd,
                r.seed,
                r.worst_capture_error(),
                cell(&r.cases[0]),
                cell(&r.cases[1]),
                cell(&r.cases[2]),
                r.cases.iter().map(member).collect::<Vec<_>>().join("; ")
            )
            .ok();
        }
        let mut best = Vec::new();
        s.push_str("\n| goal | best HV of a passing setting (W_I, W_D, seed) | paper | passing settings whose front invades |\n|---|---|---|---|\n");
        for g in 0..3 {
            let top = passing
                .iter()
                .max_by(|x, y| x.cases[g].hypervolume.total_cmp(&y.cases[g].hypervolume));
            let paper_hv = paper::table2(sp).map(|t| t[g][(b.input - 1) as usize]);
            let inv = passing.iter().filter(|r| r.cases[g].invades).count();
            if let Some(t) = top {
                best.push((t.cases[g].hypervolume, paper_hv));
                if paper_hv.is_some_and(|p| t.cases[g].hypervolume >= p) {
                    reached_any = true;
                }
            }
            writeln!(
                s,
                "| G{} | {} | {} | {inv} of {} |",
                g + 1,
                top.map_or("–".into(), |t| format!(
                    "{:.3} ({:.2}, {:.2}, {})",
                    t.cases[g].hypervolume, t.wi, t.wd, t.seed
                )),
                paper_hv.map_or("–".into(), |p| format!("{p:.3}")),
                passing.len()
            )
            .ok();
        }
        // The trade-off: the most deceivable defender of any setting, and how far it
        // misses the optimal capture point.
        let top_any = file
            .settings
            .iter()
            .filter(|r| r.speeds == sp)
            .max_by(|x, y| x.mean_hypervolume.total_cmp(&y.mean_hypervolume));
        if let Some(t) = top_any {
            let e = t.worst_capture_error();
            writeln!(
                s,
                "\nThe highest mean hypervolume of any {sp} setting, passing or not: {:.3} (W_I {:.2}, W_D {:.2}, seed {}), whose largest capture error is {}.",
                t.mean_hypervolume,
                t.wi,
                t.wd,
                t.seed,
                if e.is_finite() { format!("{e:.2}") } else { "a goal not captured".into() }
            )
            .ok();
        }
        // A goal that no passing setting lets invade: how near to passing the settings
        // that do let it invade come.
        for g in 0..3 {
            if passing.iter().any(|r| r.cases[g].invades) {
                continue;
            }
            let invading: Vec<&SettingResult> = file
                .settings
                .iter()
                .filter(|r| r.speeds == sp && r.cases[g].invades)
                .collect();
            let nearest = invading
                .iter()
                .min_by(|x, y| x.worst_capture_error().total_cmp(&y.worst_capture_error()));
            let Some(t) = nearest else {
                writeln!(
                    s,
                    "\nG{} invades with none of the {all} {sp} settings.",
                    g + 1
                )
                .ok();
                continue;
            };
            let e = t.worst_capture_error();
            let miss = if e.is_finite() {
                format!("misses the optimal capture point by {e:.2}")
            } else {
                "lets a goal through".into()
            };
            writeln!(
                s,
                "\nG{} invades with no passing {sp} setting. It invades with {} of the {all}; the nearest of them to passing {miss} (W_I {:.2}, W_D {:.2}, seed {}), against the threshold of {CAPTURE_TOLERANCE:.1}.",
                g + 1,
                invading.len(),
                t.wi,
                t.wd,
                t.seed
            )
            .ok();
        }
        s.push('\n');
        if best.is_empty() {
            parts.push(format!(
                "with {sp} none of the {all} settings passes the capture test"
            ));
            continue;
        }
        let g2 = passing.iter().filter(|r| r.cases[1].invades).count();
        let range = |v: Vec<f64>| {
            let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            format!("{lo:.3}–{hi:.3}")
        };
        let paper_range = if best.iter().any(|b| b.1.is_some()) {
            format!(
                " (paper {})",
                range(best.iter().filter_map(|b| b.1).collect())
            )
        } else {
            String::new()
        };
        parts.push(format!(
            "with {sp} the best of them reach {} per goal{paper_range}, and {g2} of {} let G2 invade",
            range(best.iter().map(|b| b.0).collect()),
            passing.len()
        ));
    }
    let mut lags: Vec<f64> = file
        .settings
        .iter()
        .flat_map(|r| r.cases.iter().filter_map(|c| c.belief_lag_s))
        .collect();
    if !lags.is_empty() {
        lags.sort_by(f64::total_cmp);
        let n = lags.len();
        let median = (lags[(n - 1) / 2] + lags[n / 2]) / 2.0;
        writeln!(
            s,
            "The belief lag of the Table 3 members' games (from the invader's last switch to its true goal to the belief's): median {median:.1} s over the {n} games that end with both on the true goal, over 2 s in {} of them.\n",
            lags.iter().filter(|&&l| l > 2.0).count()
        )
        .ok();
    }
    if !parts.is_empty() {
        writeln!(
            s,
            "**Conclusion.** Among the LLPs that pass the capture test, {} at this budget: {}.\n",
            if reached_any {
                "some reach the paper's hypervolume in a cell"
            } else {
                "none reaches the paper's hypervolume in any cell"
            },
            parts.join("; ")
        )
        .ok();
    }
    s
}

/// The study's figure: every setting's largest capture error against its mean
/// hypervolume, one colour per scenario, with the Fig. 4 threshold and the range of the
/// paper's Table 2 for each scenario. Settings whose defender lets a goal through sit in
/// a column right of the axis.
pub fn figure(file: &StudyFile) -> String {
    use crate::experiment::svg::{Figure, Panel, DEFENDER, GOAL, INVADER};
    const MUTED: &str = "#777777";
    let colour = |s: Speeds| match s {
        Speeds::Equal => DEFENDER,
        Speeds::SuperiorInvader => INVADER,
        Speeds::SuperiorDefender => GOAL,
    };
    let worst = file
        .settings
        .iter()
        .map(|r| r.worst_capture_error())
        .filter(|e| e.is_finite())
        .fold(2.0, f64::max);
    // Four ticks at whole numbers, and room right of the largest error for the column
    // of settings that let a goal through.
    let xmax = 4.0 * ((worst * 1.02 + 2.0) / 4.0).ceil();
    let (sep, lost_x) = (xmax - 1.5, xmax - 0.75);
    let mut fig = Figure::new(900.0, 500.0);
    let p = Panel {
        x: 70.0,
        y: 40.0,
        w: 780.0,
        h: 360.0,
        xr: (0.0, xmax),
        yr: (0.0, 1.0),
    };
    let p = fig.panel(
        p,
        "How deceivable is the defender: one point per LLP setting",
        "largest capture error of the three goals (Fig. 4 test); right of the grey line: a goal not captured",
        "mean normalised hypervolume (input set 1)",
    );
    let mut scenarios: Vec<Speeds> = Vec::new();
    for r in &file.settings {
        if !scenarios.contains(&r.speeds) {
            scenarios.push(r.speeds);
        }
    }
    let mut bands = Vec::new();
    for &s in &scenarios {
        if let Some(t) = paper::table2(s) {
            let cells = t.iter().flatten();
            let lo = cells.clone().copied().fold(f64::INFINITY, f64::min);
            let hi = cells.copied().fold(f64::NEG_INFINITY, f64::max);
            for y in [lo, hi] {
                fig.line(&p, &[(0.0, y), (sep, y)], colour(s), 1.0, Some("6 3"));
            }
            bands.push((
                colour(s),
                format!("paper's Table 2, {s}: {lo:.3}–{hi:.3} (dashed)"),
            ));
        }
    }
    fig.line(&p, &[(1.0, 0.0), (1.0, 1.0)], MUTED, 1.2, Some("2 2"));
    fig.text(
        p.px(1.0) + 4.0,
        p.py(0.03),
        "Fig. 4 threshold 1.0",
        10.0,
        "start",
    );
    fig.line(&p, &[(sep, 0.0), (sep, 1.0)], MUTED, 0.8, None);
    fig.text(p.px(lost_x), p.py(0.03), "lost", 10.0, "middle");
    for r in &file.settings {
        let e = r.worst_capture_error();
        let x = if e.is_finite() { e } else { lost_x };
        let c = colour(r.speeds);
        let fill = if r.passes_capture_test { c } else { "none" };
        fig.circle(&p, x, r.mean_hypervolume, 2.6, true, c, fill);
    }
    let names: Vec<(&str, String)> = scenarios
        .iter()
        .map(|&s| (colour(s), format!("{s} (filled: passes the capture test)")))
        .collect();
    let items: Vec<(&str, &str)> = names.iter().map(|(c, l)| (*c, l.as_str())).collect();
    fig.legend(70.0, 462.0, &items);
    let items: Vec<(&str, &str)> = bands.iter().map(|(c, l)| (*c, l.as_str())).collect();
    fig.legend(70.0, 484.0, &items);
    fig.finish()
}

/// The section: the study's table and figure, then the calibration logs beside it.
pub fn section(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    o.md.push_str("\n## How deceivable is the defender\n\n");
    match &a.deceivability {
        Some(d) => {
            o.figure("deceivability.svg", figure(&d.study));
            o.md.push_str(&study_md(&d.study, "figures/deceivability.svg"));
            for log in &d.calibrations {
                o.md.push_str(&calibration_md(log));
            }
        }
        None => o.md.push_str(&format!(
            "No study file at `{}`: `feint study deceivability --speeds equal,superior-invader --out docs/repro` makes it.\n",
            a.setup.study.display()
        )),
    }
    Ok(())
}

/// A calibration log (`feint study calibrate`) as the report's paragraph on the
/// paper-calibrated LLPs of its scenario.
pub fn calibration_md(log: &CalibrationLog) -> String {
    let sp = log.speeds;
    let shipped = log.shipped.shortfall;
    let mut s = format!(
        "\n**Paper-calibrated LLPs, {sp}** (`feint study calibrate`): of {} passing settings, the {} with the least study shortfall were re-evolved in all 9 cases at population {} × {} generations. Total Table 2 shortfall: shipped LLPs {shipped:.3}",
        log.passing_settings, log.re_evolved, log.budget.pop, log.budget.gens
    );
    let cells3 = |rows: &[[f64; 3]; 3], f: &dyn Fn(usize, usize, f64) -> String| {
        rows.iter()
            .enumerate()
            .map(|(g, r)| {
                r.iter()
                    .enumerate()
                    .map(|(i, &x)| f(g, i, x))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .collect::<Vec<_>>()
            .join("; ")
    };
    match log.best() {
        Some(b) => s.push_str(&format!(
            "; best calibrated W_I {:.2}, W_D {:.2}, seed {}: {:.3} (G1–G3 × inputs 1–3: {}). {}\n",
            b.wi,
            b.wd,
            b.seed,
            b.shortfall,
            cells3(&b.hypervolume, &|_, _, x| format!("{x:.3}")),
            if b.shortfall < shipped {
                "It is closer to the paper than the shipped LLPs."
            } else {
                "The shipped LLPs are at least as close, so they stay."
            }
        )),
        None => s.push_str(".\n"),
    }
    // The best any re-evolved passing setting reaches in each cell, beside the paper.
    if let (false, Some(t)) = (log.candidates.is_empty(), paper::table2(sp)) {
        let best = |g: usize, i: usize| {
            log.candidates
                .iter()
                .map(|c| c.hypervolume[g][i])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        s.push_str(&format!(
            "The best any of them reaches per cell, paper in brackets (G1–G3 × inputs 1–3): {}.\n",
            cells3(&t, &|g, i, p| format!("{:.3} ({p:.3})", best(g, i)))
        ));
    }
    s
}
