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
use crate::experiment::report::inputs::{transfer_cases, Transfer};
use crate::game::{Goal, Speeds};
use crate::learn::file::RuleBaseFile;
use crate::moo::par_map;

pub mod report;

pub use report::{heatmap_svg, matrix_md};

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
    let input = front.settings.input;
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

/// Every cell of the matrix of `t`'s fronts (rows: each defender evolved against,
/// columns: each defender played), their cases built from the LLP of their scenario
/// among `llps`.
pub fn matrix(llps: &[RuleBaseFile], t: &Transfer) -> Result<Vec<TransferCell>, String> {
    let cases = transfer_cases()
        .map(|(s, g, _)| {
            let llp = llps
                .iter()
                .find(|f| f.speeds == s)
                .ok_or_else(|| format!("the transfer matrix needs the LLPs of the {s} scenario"))?;
            Ok(Case::from_rule_base(llp, Goal::try_from(g)?))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let n = t.defenders.len();
    let pairs: Vec<(usize, usize)> = (0..n).flat_map(|r| (0..n).map(move |c| (r, c))).collect();
    par_map(&pairs, |&(r, c)| {
        let row: Vec<TransferCase> = cases
            .iter()
            .zip(&t.fronts[r])
            .map(|(case, front)| TransferCase { case, front })
            .collect();
        cell(t.defenders[r], &row, t.defenders[c])
    })
    .into_iter()
    .collect()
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
