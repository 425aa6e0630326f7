//! What limits the robust fronts (`feint study robust-limits`): every member of both
//! fronts of a case on the same held-out starts, and its file.

use serde::{Deserialize, Serialize};

use super::{held_out, play_starts, training_rate, training_starts, Judgement};
use crate::deception::front::FrontFile;
use crate::deception::starts::StartSpec;
use crate::deception::{Case, InvaderHlp};
use crate::game::{Outcome, Speeds};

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
    let input = robust.settings.input;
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
}
