//! The transfer matrix: does a deception evolved against one defender fool another?
//!
//! Rows are the defender an invader's fronts were evolved against, columns the defender
//! it now plays. A cell replays every member of every front of the 18 cases with an
//! evolved deceptive invader a defender can be fooled by (equal and superior-invader
//! speeds, three goals, three input sets) against the column's defender, and reports how
//! many cases still invade (some member reaches its true goal) and the mean normalised
//! hypervolume of the replayed fronts.

use serde::Serialize;

use crate::belief::Defender;
use crate::deception::front::FrontFile;
use crate::deception::problem::deception_hypervolume;
use crate::deception::{play, Case, InvaderHlp, PENALTY};
use crate::game::Speeds;

/// The speed scenarios of the matrix: those in which the paper's invader deceives.
pub const TRANSFER_SPEEDS: [Speeds; 2] = [Speeds::Equal, Speeds::SuperiorInvader];
/// Cases per cell: 2 scenarios x 3 goals x 3 input sets.
pub const TRANSFER_CASES: usize = 18;

/// One case's front, with the case it was evolved in (the row's defender is the front's).
pub struct TransferCase<'a> {
    /// The case (speeds, goal, LLPs); its defender is replaced by each column's.
    pub case: &'a Case,
    pub front: &'a FrontFile,
}

/// What one front does against one defender.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Replay {
    /// Some member invades.
    pub invades: bool,
    /// The normalised hypervolume of the members' replayed objectives.
    pub hypervolume: f64,
}

/// Every member of `front` played in `case` against `defender`.
pub fn replay(case: &Case, front: &FrontFile, defender: Defender) -> Result<Replay, String> {
    let case = case.clone().with_defender(defender);
    let input = front.settings.input_set()?;
    let mut objectives = Vec::with_capacity(front.members.len());
    for k in 0..front.members.len() {
        let hlp = InvaderHlp::fuzzy(input, front.genes(k)?)?;
        objectives.push(play(&case, &hlp, false).objectives);
    }
    Ok(Replay {
        invades: objectives.iter().any(|o| o[0] < PENALTY),
        hypervolume: deception_hypervolume(&objectives)?,
    })
}

/// One cell of the matrix.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TransferCell {
    /// The defender the fronts were evolved against (canonical form).
    pub evolved_against: String,
    /// The defender they played (canonical form).
    pub plays: String,
    /// Cases in which some member invades.
    pub invasions: u32,
    /// Cases played.
    pub cases: u32,
    /// The mean normalised hypervolume of the replayed fronts.
    pub mean_hypervolume: f64,
}

/// The cell of fronts `row` (evolved against `evolved_against`) against `plays`.
pub fn cell(
    evolved_against: Defender,
    row: &[TransferCase],
    plays: Defender,
) -> Result<TransferCell, String> {
    let mut invasions = 0;
    let mut hv = 0.0;
    for c in row {
        let r = replay(c.case, c.front, plays)?;
        invasions += r.invades as u32;
        hv += r.hypervolume;
    }
    Ok(TransferCell {
        evolved_against: evolved_against.to_string(),
        plays: plays.to_string(),
        invasions,
        cases: row.len() as u32,
        mean_hypervolume: if row.is_empty() {
            0.0
        } else {
            hv / row.len() as f64
        },
    })
}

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deception::front::{pack_genes, Member};
    use crate::deception::settings::EvolveSettings;
    use crate::deception::{InputSet, HLP_RULES};
    use crate::game::Goal;

    #[test]
    fn a_replayed_front_keeps_its_objectives_against_its_own_defender() {
        let w = crate::experiment::bench::BenchWorkload::new();
        let genes: Vec<Vec<u8>> = (1..=3u8).map(|k| vec![k; HLP_RULES]).collect();
        let hlp = |g: &Vec<u8>| InvaderHlp::fuzzy(InputSet::One, g.clone()).expect("hlp");
        let objectives: Vec<[f64; 2]> = genes
            .iter()
            .map(|g| play(&w.case, &hlp(g), false).objectives)
            .collect();
        let front = FrontFile {
            format: crate::deception::front::FORMAT.into(),
            version: crate::deception::front::VERSION,
            code_version: "test".into(),
            settings: EvolveSettings::paper(Speeds::Equal, Goal::ALL[0], InputSet::One, "t".into()),
            hypervolume: vec![0.0],
            evaluations: 3,
            wall_s: 0.0,
            members: genes
                .iter()
                .zip(&objectives)
                .map(|(g, o)| Member {
                    objectives: o.to_vec(),
                    genes: pack_genes(g),
                })
                .collect(),
        };
        let r = replay(&w.case, &front, Defender::DistanceDecrease).expect("replay");
        assert_eq!(r.invades, objectives.iter().any(|o| o[0] < PENALTY));
        assert_eq!(
            r.hypervolume.to_bits(),
            deception_hypervolume(&objectives).expect("hv").to_bits()
        );
        let row = [TransferCase {
            case: &w.case,
            front: &front,
        }];
        let c = cell(Defender::DistanceDecrease, &row, Defender::Guard).expect("cell");
        assert_eq!((c.cases, c.plays.as_str()), (1, "guard"));
        let cells = [c];
        let md = matrix_md(&[Defender::DistanceDecrease, Defender::Guard], &cells);
        assert!(md.contains("| `distance-decrease` | – |"), "{md}");
        let svg = heatmap_svg(&[Defender::DistanceDecrease, Defender::Guard], &cells);
        assert_eq!(svg.matches("<rect").count(), 2, "background and one cell");
    }
}
