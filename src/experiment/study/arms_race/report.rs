//! The report's arms-race section: the rounds' table, the figure and a summary drawn
//! from their numbers.

use super::{ArmsRaceFile, HonestStarts, Round, KAPPA_MAX};
use crate::belief::Defender;
use crate::experiment::report::{Out, ReportInputs};

/// A line of the figure: colour, label, points.
type Series<'a> = (&'a str, &'a str, Vec<(f64, f64)>);

/// A defender for a table: the name, and the tuned family's parameters to 3 decimals
/// (the file has them in full).
fn short(d: &Defender) -> String {
    match d {
        Defender::Bayes { kappa, forget } => {
            format!("`bayes` kappa {kappa:.3}, forget {forget:.3}")
        }
        d => format!("`{d}`"),
    }
}

impl ArmsRaceFile {
    /// The rounds as a Markdown table.
    pub fn table_md(&self) -> String {
        let mut md = String::from(
            "| round | defender played | cases invaded | invader success | its stopped (deceptive / non-deceptive) | tuned defender | tuned stops (deceptive / non-deceptive) | tuned stops non-deceptive, held-out starts | tuning front |\n|---|---|---|---|---|---|---|---|---|\n",
        );
        for r in &self.rounds {
            md.push_str(&format!(
                "| {} | {} | {}/{} | {:.3} ({}/{}) | {:.3} / {:.3} | {} | {:.3} / {:.3} | {} | {} |\n",
                r.round,
                short(&r.defender),
                r.invader.cases_invaded,
                r.invader.cases,
                r.invader.success_rate,
                r.invader.members_invading,
                r.invader.members,
                r.before.deceptive_stopped,
                r.before.honest_stopped,
                short(&r.tuned.defender),
                r.tuned.score.deceptive_stopped,
                r.tuned.score.honest_stopped,
                r.held_out_honest_stopped
                    .map_or("–".to_string(), |x| format!("{x:.3}")),
                r.tuning_front.len()
            ));
        }
        md
    }

    /// Both sides' success per round (SVG): the invader's (members that invade the
    /// defender they were evolved against), and the tuned defender's (deceptive invaders
    /// of the round it stops, and non-deceptive ones).
    pub fn figure(&self) -> String {
        use crate::experiment::svg::{Figure, Panel, DEFENDER, GOAL, INVADER};
        // Ticks at quarters of the x range: a range of a multiple of 4 rounds puts them on
        // whole rounds.
        let n = self.rounds.len().max(1) as f64;
        let xmax = 4.0 * ((n + 1.0) / 4.0).ceil();
        let mut fig = Figure::new(760.0, 440.0);
        let p = fig.panel(
            Panel {
                x: 70.0,
                y: 40.0,
                w: 640.0,
                h: 300.0,
                xr: (0.0, xmax),
                yr: (0.0, 1.0),
            },
            "Arms race: each side's success per round",
            "round",
            "fraction of games",
        );
        let series = |f: &dyn Fn(&Round) -> f64| -> Vec<(f64, f64)> {
            self.rounds.iter().map(|r| (r.round as f64, f(r))).collect()
        };
        let lines: [Series; 3] = [
            (
                INVADER,
                "invader: its members that invade the defender played",
                series(&|r| r.invader.success_rate),
            ),
            (
                DEFENDER,
                "tuned defender: those members it stops",
                series(&|r| r.tuned.score.deceptive_stopped),
            ),
            (
                GOAL,
                "tuned defender: non-deceptive invaders it stops",
                series(&|r| r.tuned.score.honest_stopped),
            ),
        ];
        for (colour, _, pts) in &lines {
            fig.line(&p, pts, colour, 2.0, None);
            for &(x, y) in pts {
                fig.circle(&p, x, y, 3.0, true, colour, colour);
            }
        }
        let held_out: Vec<(f64, f64)> = self
            .rounds
            .iter()
            .filter_map(|r| Some((r.round as f64, r.held_out_honest_stopped?)))
            .collect();
        fig.line(&p, &held_out, GOAL, 1.5, Some("4 2"));
        // The parameters of the defender each round played, where it is the tuned family.
        let param = |f: &dyn Fn(f64, f64) -> f64| -> Vec<(f64, f64)> {
            self.rounds
                .iter()
                .filter_map(|r| match r.defender {
                    Defender::Bayes { kappa, forget } => Some((r.round as f64, f(kappa, forget))),
                    _ => None,
                })
                .collect()
        };
        const MUTED: &str = "#777777";
        fig.line(&p, &param(&|_, f| f), MUTED, 1.2, Some("6 3"));
        fig.line(&p, &param(&|k, _| k / KAPPA_MAX), MUTED, 1.2, Some("1 3"));
        let items: Vec<(&str, &str)> = lines.iter().map(|(c, l, _)| (*c, *l)).collect();
        fig.legend(70.0, 380.0, &items[..2]);
        let mut row = items[2..].to_vec();
        if !held_out.is_empty() {
            row.push((GOAL, "the same from held-out starts (dashed)"));
        }
        fig.legend(70.0, 402.0, &row);
        fig.legend(
            70.0,
            424.0,
            &[(
                MUTED,
                "defender played: forget (dashed), kappa / 10 (dotted)",
            )],
        );
        fig.finish()
    }

    /// The ranges over the rounds, in one paragraph: the invader's success, what each
    /// round's defender stopped of the fronts evolved against it, what the tuned one
    /// stopped of them.
    pub fn summary(&self) -> Option<String> {
        let range = |f: &dyn Fn(&Round) -> f64| {
            let v = self.rounds.iter().map(f);
            let lo = v.clone().fold(f64::INFINITY, f64::min);
            let hi = v.fold(f64::NEG_INFINITY, f64::max);
            (lo, hi)
        };
        if self.rounds.is_empty() {
            return None;
        }
        let inv = range(&|r| r.invader.success_rate);
        let cases = range(&|r| r.invader.cases_invaded as f64);
        let before = range(&|r| r.before.deceptive_stopped);
        let tuned = range(&|r| r.tuned.score.deceptive_stopped);
        let honest = range(&|r| r.tuned.score.honest_stopped);
        let forget = range(&|r| r.tuned.forget);
        let held_out = if self
            .rounds
            .iter()
            .all(|r| r.held_out_honest_stopped.is_some())
        {
            let h = range(&|r| r.held_out_honest_stopped.unwrap_or(0.0));
            format!(" ({:.3}–{:.3} from the held-out starts)", h.0, h.1)
        } else {
            String::new()
        };
        Some(format!(
            "Over the {} rounds: the invader invades in {:.0}–{:.0} of {} cases, with {:.3}–{:.3} of its front members; the defender each round played stops {:.3}–{:.3} of the invaders evolved against it; the tuned defender stops {:.3}–{:.3} of them and {:.3}–{:.3} of the non-deceptive invaders{held_out}; the tuned `forget` ranges over {:.3}–{:.3}.",
            self.rounds.len(),
            cases.0,
            cases.1,
            self.rounds[0].invader.cases,
            inv.0,
            inv.1,
            before.0,
            before.1,
            tuned.0,
            tuned.1,
            honest.0,
            honest.1,
            forget.0,
            forget.1
        ))
    }

    /// The report's section: what was run, the table, the figure at `figure`.
    pub fn section_md(&self, figure: &str) -> String {
        let s = &self.settings;
        let wall: f64 = self.rounds.iter().map(|r| r.wall_s).sum();
        let inputs: Vec<String> = s.inputs.iter().map(|i| i.to_string()).collect();
        let pairs = s.cases().len() / s.inputs.len().max(1);
        let h = &s.honest_starts;
        let honest = if *h == HonestStarts::paper() {
            format!("the {pairs} non-deceptive invaders (test start)")
        } else {
            format!(
                "{} non-deceptive invaders ({} per speed scenario and goal, from the first {} `{}` starts of the training stream, seed {})",
                pairs * h.n as usize,
                h.n,
                h.n,
                h.dist,
                h.seed
            )
        };
        let mut md = format!(
            "Each round evolves the invader's HLP in {} cases (equal and superior-invader speeds, 3 goals, input sets {}; population {}, {} generations) against the round's defender, then tunes the defender `bayes:kappa=K,forget=F` (docs/MODEL.md, The arms race) with NSGA-II (population {}, {} generations) on the fractions of the round's deceptive invaders and of {honest} it stops. The defender with the most of both, summed, plays the next round; it is judged again on as many non-deceptive invaders from the held-out stream. Round 1 plays `{}`. Seed {}; {} rounds in {:.0} s. `feint study arms-race --out docs/repro` makes `docs/repro/arms-race.json`; `feint repro --use-shipped-fronts --out docs/repro` puts it here.\n\n",
            s.cases().len(),
            inputs.join(", "),
            s.pop,
            s.gens,
            s.defender_pop,
            s.defender_gens,
            s.first_defender,
            s.seed,
            self.rounds.len(),
            wall
        );
        md.push_str(&self.table_md());
        if let Some(sum) = self.summary() {
            md.push('\n');
            md.push_str(&sum);
            md.push('\n');
        }
        md.push_str(&format!("\n![Arms race]({figure})\n"));
        md
    }
}

/// The section, from the arms race's file (`feint study arms-race`), and its figure.
pub fn section(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    o.md.push_str("\n## The arms race: the invader evolves, the defender is tuned\n\n");
    match &a.arms_race {
        Some(f) => {
            o.figure("arms-race.svg", f.figure());
            o.md.push_str(&f.section_md("figures/arms-race.svg"));
        }
        None => o.md.push_str(&format!(
            "No arms-race file at `{}`: `feint study arms-race --out docs/repro` makes it.\n",
            a.setup.arms_race.display()
        )),
    }
    Ok(())
}
