//! One game's figure in the style of the paper's Figs 8–13: the field with both cars'
//! paths, and under it the invader's goal and the defender's belief over time; for a
//! replayed game also the belief each model would have formed watching it
//! (`feint play --svg`, and the page's "Download figure", the same file).

use super::svg::{Figure, Panel, DEFENDER, GOAL, INPUT_COLOURS, INVADER, OPTIMAL};
use crate::belief::Defender;
use crate::deception::replay::{observe, Replay};
use crate::deception::{DeceptionResult, TrajectoryRow};
use crate::game::{test_goals, DT, FIELD, GOAL_RADIUS};

/// The figure of a played game: `result` of `replay`, with the four belief models'
/// beliefs watching it. `feint play --svg` and the page's "Download figure" both write
/// this, so the two files are one.
pub fn replay_svg(replay: &Replay, result: &DeceptionResult) -> String {
    let models = Defender::all_default();
    let observers = observe(&result.trajectory, replay.speeds, &models);
    let named: Vec<(String, Vec<u8>)> = models
        .iter()
        .map(|d| d.to_string())
        .zip(observers)
        .collect();
    let who = if replay.mode.defends() {
        "you".to_string()
    } else {
        replay.defender.to_string()
    };
    let title = format!(
        "{}, {} game: {} after {:.1} s, m = {}",
        replay.speeds,
        replay.mode.name(),
        result.outcome.name(),
        f64::from(result.steps) * DT,
        result.goal_changes
    );
    game_svg(
        &title,
        &result.trajectory,
        replay.goal.number(),
        &who,
        &named,
    )
}

/// The colours of the observers' belief lines, in the order they are given.
const OBSERVER_COLOURS: [&str; 4] = [
    INPUT_COLOURS[0],
    INPUT_COLOURS[1],
    OPTIMAL,
    INPUT_COLOURS[2],
];

/// The figure of a game of `rows` (as `feint play --json` prints them) with true goal
/// `true_goal` (1–3), titled `title`; `defender` names who held the belief column (a
/// belief model, or "you"); `observers` are (name, belief per row, 1-based) lines drawn in
/// a panel of their own when there are any.
pub fn game_svg(
    title: &str,
    rows: &[TrajectoryRow],
    true_goal: u8,
    defender: &str,
    observers: &[(String, Vec<u8>)],
) -> String {
    let height = if observers.is_empty() { 560.0 } else { 740.0 };
    let mut fig = Figure::new(400.0, height);
    fig.text(20.0, 20.0, title, 13.0, "start");
    let end = rows.last().map_or(0.0, |r| r[0]);
    let p = Panel {
        x: 70.0,
        y: 50.0,
        w: 250.0,
        h: 250.0,
        xr: (0.0, FIELD),
        yr: (0.0, FIELD),
    };
    let p = fig.panel(p, &format!("true goal G{true_goal}, {end:.1} s"), "x", "y");
    for (k, g) in test_goals().iter().enumerate() {
        let fill = if k + 1 == true_goal as usize {
            GOAL
        } else {
            "none"
        };
        fig.circle(&p, g.x, g.y, GOAL_RADIUS, false, GOAL, fill);
        fig.text(
            p.px(g.x) + 6.0,
            p.py(g.y) - 6.0,
            &format!("G{}", k + 1),
            10.0,
            "start",
        );
    }
    let inv: Vec<(f64, f64)> = rows.iter().map(|t| (t[1], t[2])).collect();
    let def: Vec<(f64, f64)> = rows.iter().map(|t| (t[4], t[5])).collect();
    fig.line(&p, &inv, INVADER, 1.4, None);
    fig.line(&p, &def, DEFENDER, 1.4, None);
    if let Some(r) = rows.first() {
        fig.circle(&p, r[1], r[2], 3.0, true, INVADER, INVADER);
        fig.circle(&p, r[4], r[5], 3.0, true, DEFENDER, DEFENDER);
    }
    let tmax = end.max(1.0);
    let timeline = |y: f64| Panel {
        x: 70.0,
        y,
        w: 250.0,
        h: 120.0,
        xr: (0.0, tmax),
        yr: (0.5, 3.5),
    };
    let q = fig.panel(timeline(360.0), "goal over time", "t (s)", "goal");
    let ig: Vec<(f64, f64)> = rows.iter().map(|t| (t[0], t[7] + 0.05)).collect();
    let db: Vec<(f64, f64)> = rows.iter().map(|t| (t[0], t[8] - 0.05)).collect();
    fig.steps(&q, &ig, INVADER, 1.6, None);
    fig.steps(&q, &db, DEFENDER, 1.6, Some("4 2"));
    let who = format!("{defender} (belief, dashed)");
    fig.legend(
        20.0,
        525.0,
        &[(INVADER, "invader (pretended goal)"), (DEFENDER, &who)],
    );
    if !observers.is_empty() {
        let o = fig.panel(timeline(560.0), "the models' beliefs", "t (s)", "goal");
        let n = observers.len() as f64;
        let mut items = Vec::new();
        for (k, (name, beliefs)) in observers.iter().enumerate() {
            // Each model's line a little apart, so equal beliefs stay visible.
            let off = (k as f64 - (n - 1.0) / 2.0) * 0.06;
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .zip(beliefs)
                .map(|(t, &b)| (t[0], f64::from(b) + off))
                .collect();
            let colour = OBSERVER_COLOURS[k % OBSERVER_COLOURS.len()];
            fig.steps(&o, &pts, colour, 1.3, None);
            items.push((colour, name.as_str()));
        }
        for (row, chunk) in items.chunks(2).enumerate() {
            fig.legend(20.0, 715.0 + row as f64 * 16.0, chunk);
        }
    }
    fig.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_a_game_and_its_observers() {
        let rows: Vec<TrajectoryRow> = (0..20)
            .map(|k| {
                let t = f64::from(k) * 0.1;
                [t, 5.0 + t, 5.0, 0.0, 30.0, 30.0, 0.0, 1.0, 2.0]
            })
            .collect();
        let plain = game_svg("a game", &rows, 2, "distance-decrease", &[]);
        assert!(plain.starts_with("<svg") && plain.ends_with("</svg>"));
        let obs = vec![("guard".to_string(), vec![3u8; 20])];
        let with = game_svg("a <game>", &rows, 2, "you", &obs);
        assert!(with.contains("the models&#39; beliefs") || with.contains("the models' beliefs"));
        assert!(with.contains("a &lt;game&gt;"));
        assert!(with.contains(">guard<"));
    }
}
