//! The figures and tables of `feint repro`, built from results (no I/O here).

use std::fmt::Write;

use crate::deception::{DeceptionResult, PENALTY};
use crate::experiment::paper;
use crate::experiment::paper::capture::CaptureCase;
use crate::experiment::svg::{Figure, Panel, DEFENDER, GOAL, INPUT_COLOURS, INVADER, OPTIMAL};
use crate::game::{test_goals, Speeds, FIELD, GOAL_RADIUS};

fn field_panel(fig: &mut Figure, x: f64, y: f64, size: f64, title: &str) -> Panel {
    let p = Panel {
        x,
        y,
        w: size,
        h: size,
        xr: (0.0, FIELD),
        yr: (0.0, FIELD),
    };
    let p = fig.panel(p, title, "x", "y");
    for (k, g) in test_goals().iter().enumerate() {
        fig.circle(&p, g.x, g.y, GOAL_RADIUS, false, GOAL, "none");
        fig.text(
            p.px(g.x) + 6.0,
            p.py(g.y) - 6.0,
            &format!("G{}", k + 1),
            10.0,
            "start",
        );
    }
    p
}

/// Fig. 4: the LLPs' capture points against the optimal ones, one panel per scenario.
pub fn fig4(cases: &[CaptureCase], paths: &[Vec<(f64, f64, f64, f64)>]) -> String {
    let mut fig = Figure::new(3.0 * 300.0 + 60.0, 380.0);
    for (s, speeds) in Speeds::ALL.iter().enumerate() {
        let p = field_panel(
            &mut fig,
            50.0 + s as f64 * 300.0,
            40.0,
            250.0,
            &format!("{speeds}"),
        );
        for (c, path) in cases.iter().zip(paths).filter(|(c, _)| c.speeds == *speeds) {
            let inv: Vec<(f64, f64)> = path.iter().map(|r| (r.0, r.1)).collect();
            let def: Vec<(f64, f64)> = path.iter().map(|r| (r.2, r.3)).collect();
            fig.line(&p, &inv, INVADER, 1.3, None);
            fig.line(&p, &def, DEFENDER, 1.3, None);
            if let Some(o) = c.optimal_capture_point {
                fig.cross(&p, o[0], o[1], OPTIMAL);
            }
            if let Some(cp) = c.capture_point {
                fig.circle(&p, cp[0], cp[1], 3.0, true, "#000", "#000");
            }
        }
    }
    fig.legend(
        50.0,
        365.0,
        &[
            (INVADER, "invader"),
            (DEFENDER, "defender"),
            (OPTIMAL, "optimal capture point (x)"),
            ("#000", "LLP capture point (dot)"),
        ],
    );
    fig.finish()
}

/// Figs 5–6 and 8–13: trajectories of one scenario, one panel per goal, with the
/// invader's goal and the defender's belief over time under each panel.
pub fn trajectories(title: &str, games: &[(u8, &DeceptionResult)]) -> String {
    let n = games.len().max(1) as f64;
    let mut fig = Figure::new(n * 300.0 + 60.0, 560.0);
    fig.text(30.0, 20.0, title, 14.0, "start");
    for (k, (goal, r)) in games.iter().enumerate() {
        let x0 = 50.0 + k as f64 * 300.0;
        let p = field_panel(
            &mut fig,
            x0,
            50.0,
            250.0,
            &format!("true goal G{goal}: {}", r.outcome.name()),
        );
        let inv: Vec<(f64, f64)> = r.trajectory.iter().map(|t| (t[1], t[2])).collect();
        let def: Vec<(f64, f64)> = r.trajectory.iter().map(|t| (t[4], t[5])).collect();
        fig.line(&p, &inv, INVADER, 1.4, None);
        fig.line(&p, &def, DEFENDER, 1.4, None);
        let tmax = r.trajectory.last().map_or(1.0, |t| t[0]).max(1.0);
        let q = Panel {
            x: x0,
            y: 360.0,
            w: 250.0,
            h: 120.0,
            xr: (0.0, tmax),
            yr: (0.5, 3.5),
        };
        let q = fig.panel(q, "goal over time", "t (s)", "goal");
        let ig: Vec<(f64, f64)> = r.trajectory.iter().map(|t| (t[0], t[7] + 0.05)).collect();
        let db: Vec<(f64, f64)> = r.trajectory.iter().map(|t| (t[0], t[8] - 0.05)).collect();
        fig.steps(&q, &ig, INVADER, 1.6, None);
        fig.steps(&q, &db, DEFENDER, 1.6, Some("4 2"));
    }
    fig.legend(
        50.0,
        545.0,
        &[
            (INVADER, "invader (pretended goal)"),
            (DEFENDER, "defender (belief, dashed)"),
        ],
    );
    fig.finish()
}

/// Fig. 7: the final fronts of one scenario, one panel per goal, one colour per input set.
pub fn fronts_figure(speeds: Speeds, fronts: &[[Vec<[f64; 2]>; 3]; 3]) -> String {
    let mut fig = Figure::new(3.0 * 300.0 + 60.0, 360.0);
    for (g, per_input) in fronts.iter().enumerate() {
        let pts: Vec<[f64; 2]> = per_input
            .iter()
            .flatten()
            .filter(|o| o[0] < PENALTY)
            .copied()
            .collect();
        let xmax = pts.iter().map(|o| o[0]).fold(1.0, f64::max) + 1.0;
        let ymax = pts.iter().map(|o| o[1]).fold(0.1, f64::max) * 1.1;
        let p = Panel {
            x: 50.0 + g as f64 * 300.0,
            y: 40.0,
            w: 250.0,
            h: 250.0,
            xr: (0.0, xmax),
            yr: (0.0, ymax),
        };
        let p = fig.panel(
            p,
            &format!("{speeds}, G{}", g + 1),
            "f1 = goal changes m",
            "f2 = 1 / terminal distance",
        );
        for (i, front) in per_input.iter().enumerate() {
            let mut f: Vec<(f64, f64)> = front
                .iter()
                .filter(|o| o[0] < PENALTY)
                .map(|o| (o[0], o[1]))
                .collect();
            f.sort_by(|a, b| a.0.total_cmp(&b.0));
            fig.steps(&p, &f, INPUT_COLOURS[i], 1.0, Some("3 2"));
            for &(x, y) in &f {
                fig.circle(&p, x, y, 3.0, true, INPUT_COLOURS[i], INPUT_COLOURS[i]);
            }
        }
    }
    fig.legend(
        50.0,
        345.0,
        &[
            (INPUT_COLOURS[0], "Input 1"),
            (INPUT_COLOURS[1], "Input 2"),
            (INPUT_COLOURS[2], "Input 3"),
        ],
    );
    fig.finish()
}

/// Table 2 as Markdown: our normalised hypervolume beside the paper's.
pub fn table2_md(hv: &[[[f64; 3]; 3]; 3]) -> String {
    let mut s = String::from("| scenario | goal | Input 1 (ours / paper) | Input 2 (ours / paper) | Input 3 (ours / paper) |\n|---|---|---|---|---|\n");
    for (si, speeds) in Speeds::ALL.iter().enumerate() {
        let p = paper::table2(*speeds);
        for g in 0..3 {
            write!(s, "| {speeds} | G{} |", g + 1).ok();
            for i in 0..3 {
                let ours = hv[si][g][i];
                match p {
                    Some(t) => {
                        let mark = if ours >= t[g][i] { "**" } else { "" };
                        write!(s, " {mark}{ours:.3}{mark} / {:.3} |", t[g][i]).ok();
                    }
                    None => {
                        write!(s, " {ours:.3} / – |").ok();
                    }
                }
            }
            s.push('\n');
        }
    }
    s
}

/// Table 3 as Markdown: the selected members beside the paper's.
pub fn table3_md(sel: &[[[Option<[f64; 2]>; 3]; 3]; 3]) -> String {
    let mut s = String::from("| scenario | input | G1 f1, f2 (ours / paper) | G2 f1, f2 (ours / paper) | G3 f1, f2 (ours / paper) |\n|---|---|---|---|---|\n");
    for (si, speeds) in Speeds::ALL.iter().enumerate() {
        let p = paper::table3(*speeds);
        for i in 0..3 {
            write!(s, "| {speeds} | Input {} |", i + 1).ok();
            for g in 0..3 {
                let ours = match sel[si][g][i] {
                    Some(o) if o[0] < PENALTY => format!("{}, {:.3}", o[0], o[1]),
                    _ => "no invasion".into(),
                };
                let theirs = p.map_or("–".to_string(), |t| {
                    format!("{}, {:.3}", t[g][i].0, t[g][i].1)
                });
                write!(s, " {ours} / {theirs} |").ok();
            }
            s.push('\n');
        }
    }
    s
}
