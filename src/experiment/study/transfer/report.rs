//! The report's transfer section: the matrix as a table and a heat map, with the budget
//! of the fronts evolved against each defender.

use super::{matrix, TransferCell};
use crate::belief::Defender;
use crate::experiment::report::{Out, ReportInputs};

/// The matrix as a Markdown table: a row per evolved-against defender, a column per
/// played defender, each cell `invasions/cases (mean HV)`.
pub fn matrix_md(defenders: &[Defender], cells: &[TransferCell]) -> String {
    let mut md = String::from("| evolved against \\ plays |");
    for d in defenders {
        md.push_str(&format!(" `{d}` |"));
    }
    md.push_str("\n|---|");
    md.push_str(&"---|".repeat(defenders.len()));
    md.push('\n');
    for r in defenders {
        md.push_str(&format!("| `{r}` |"));
        for c in defenders {
            let (r, c) = (r.to_string(), c.to_string());
            match cells
                .iter()
                .find(|x| x.evolved_against == r && x.plays == c)
            {
                Some(x) => md.push_str(&format!(
                    " {}/{} ({:.4}) |",
                    x.invasions, x.cases, x.mean_hypervolume
                )),
                None => md.push_str(" – |"),
            }
        }
        md.push('\n');
    }
    md
}

/// The matrix as a heat map (SVG): each cell shaded by its invasions, from white (none)
/// to the invader's colour (all), labelled with the count and the mean hypervolume.
pub fn heatmap_svg(defenders: &[Defender], cells: &[TransferCell]) -> String {
    let n = defenders.len();
    let (left, top, size) = (190.0, 70.0, 120.0);
    let (w, h) = (left + size * n as f64 + 20.0, top + size * n as f64 + 40.0);
    let mut s = format!(
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="sans-serif"><rect width="100%" height="100%" fill="#fff"/>"##
    );
    s.push_str(&format!(
        r##"<text x="{:.1}" y="22" font-size="15" text-anchor="middle">Invasions of 18 (mean HV): rows evolved against, columns played</text>"##,
        w / 2.0
    ));
    for (k, d) in defenders.iter().enumerate() {
        let c = left + size * (k as f64 + 0.5);
        s.push_str(&format!(
            r##"<text x="{c:.1}" y="{:.1}" font-size="12" text-anchor="middle">{d}</text>"##,
            top - 10.0
        ));
        let r = top + size * (k as f64 + 0.5);
        s.push_str(&format!(
            r##"<text x="{:.1}" y="{r:.1}" font-size="12" text-anchor="end">{d}</text>"##,
            left - 10.0
        ));
    }
    for (i, r) in defenders.iter().enumerate() {
        for (j, c) in defenders.iter().enumerate() {
            let (r, c) = (r.to_string(), c.to_string());
            let Some(x) = cells
                .iter()
                .find(|x| x.evolved_against == r && x.plays == c)
            else {
                continue;
            };
            let f = if x.cases == 0 {
                0.0
            } else {
                x.invasions as f64 / x.cases as f64
            };
            // White to the invader's orange (#D55E00).
            let mix = |a: f64| (255.0 + (a - 255.0) * f).round() as u8;
            let (px, py) = (left + size * j as f64, top + size * i as f64);
            s.push_str(&format!(
                r##"<rect x="{px:.1}" y="{py:.1}" width="{size:.1}" height="{size:.1}" fill="#{:02x}{:02x}{:02x}" stroke="#333"/>"##,
                mix(213.0),
                mix(94.0),
                mix(0.0)
            ));
            let ink = if f > 0.6 { "#fff" } else { "#000" };
            s.push_str(&format!(
                r##"<text x="{:.1}" y="{:.1}" font-size="22" text-anchor="middle" fill="{ink}">{}/{}</text><text x="{:.1}" y="{:.1}" font-size="13" text-anchor="middle" fill="{ink}">HV {:.4}</text>"##,
                px + size / 2.0,
                py + size / 2.0,
                x.invasions,
                x.cases,
                px + size / 2.0,
                py + size / 2.0 + 24.0,
                x.mean_hypervolume
            ));
        }
    }
    s.push_str("</svg>\n");
    s
}

/// The section (with the shipped fronts of the paper's defender only): the matrix of
/// the fronts evolved against each default defender, and their budgets.
pub fn section(a: &ReportInputs, o: &mut Out) -> Result<(), String> {
    let Some(t) = &a.transfer else {
        return Ok(());
    };
    let cells = matrix(&a.llps, t)?;
    o.md.push_str(
        "\n## Transfer: deception evolved against one defender, played against another\n\n",
    );
    o.md.push_str("Rows: the defender the invader's fronts were evolved against; columns: the defender they play (docs/MODEL.md, Defenders). Each cell: the cases, of the 18 with equal and superior-invader speeds (3 goals x 3 input sets), in which some front member invades, and the mean normalised hypervolume of the replayed fronts. `feint study transfer` prints it.\n\n");
    o.md.push_str(&matrix_md(&t.defenders, &cells));
    o.figure("transfer-matrix.svg", heatmap_svg(&t.defenders, &cells));
    o.md.push_str("\nBudgets of the fronts (and the wall time of their 18 evolve runs, summed):");
    for (d, fronts) in t.defenders.iter().zip(&t.fronts) {
        let wall_s: f64 = fronts.iter().map(|f| f.wall_s).sum();
        let budget = fronts
            .last()
            .map_or((0, 0), |f| (f.settings.pop, f.settings.gens));
        o.md.push_str(&format!(
            " `{d}` population {}, {} generations ({wall_s:.0} s);",
            budget.0, budget.1
        ));
    }
    o.md.pop();
    o.md.push_str(".\n\n![Transfer matrix](figures/transfer-matrix.svg)\n");
    Ok(())
}
