//! The evolved-front file: the final Pareto front of one deception case.
//!
//! Format `feint-front`, JSON (see `docs/FORMATS.md`): version 1 for a run from the paper's
//! test start with its two objectives, version 2 for a run over other starts
//! (`settings.starts`: the distribution, seed, number of starts and objectives); both load. Chromosomes (2401 genes
//! in `{1, 2, 3}`) are packed base-3, five genes per byte (3^5 = 243 <= 256), then
//! base64: 644 characters per member instead of 4,802.

use serde::{Deserialize, Serialize};

use super::settings::{EvolveSettings, Objectives};
use super::{InputSet, HLP_RULES, PENALTY};
use crate::game::{Goal, Speeds};

pub const FORMAT: &str = "feint-front";
/// The version of a paper run's front.
pub const VERSION: u32 = 1;
/// The version of a front evolved over other starts or objectives.
pub const VERSION_STARTS: u32 = 2;

/// The version a front of these settings is written as.
pub fn version_for(settings: &EvolveSettings) -> u32 {
    if settings.starts.is_paper() {
        VERSION
    } else {
        VERSION_STARTS
    }
}

/// One member of a front.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Member {
    /// `[f1, f2]` = `[m, 1/d]`, or the three robust objectives (docs/MODEL.md, "Evolving
    /// over many starts").
    pub objectives: Vec<f64>,
    /// Packed genes ([`pack_genes`]).
    pub genes: String,
}

impl Member {
    /// The first two objectives, `[f1, f2]`: a paper front's `[m, 1/d]`.
    pub fn pair(&self) -> [f64; 2] {
        [
            self.objectives.first().copied().unwrap_or(PENALTY),
            self.objectives.get(1).copied().unwrap_or(PENALTY),
        ]
    }
}

/// A front file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrontFile {
    pub format: String,
    pub version: u32,
    pub code_version: String,
    pub settings: EvolveSettings,
    /// Normalised hypervolume (reference (40, 1), divided by 40) after every generation.
    pub hypervolume: Vec<f64>,
    pub evaluations: u64,
    pub wall_s: f64,
    /// Non-dominated members, one per distinct objective vector, sorted by f1.
    pub members: Vec<Member>,
}

impl FrontFile {
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    pub fn parse(text: &str) -> Result<Self, String> {
        let f: FrontFile =
            crate::format::parse_versions(text, "front file", FORMAT, &[VERSION, VERSION_STARTS])?;
        f.validate()?;
        Ok(f)
    }

    /// Refuses a front of another case than (`speeds`, `goal`, `input`) in a sentence
    /// that names both, for the caller to prefix with where the front came from.
    pub fn expect_case(&self, speeds: Speeds, goal: Goal, input: InputSet) -> Result<(), String> {
        let s = &self.settings;
        if s.speeds == speeds && s.goal == goal && s.input == input {
            return Ok(());
        }
        Err(format!(
            "holds case {} G{} input {}, expected {speeds} G{goal} input {input}",
            s.speeds, s.goal, s.input
        ))
    }

    pub fn validate(&self) -> Result<(), String> {
        let s = &self.settings;
        s.validate().map_err(|e| format!("front file: {e}"))?;
        let want = version_for(s);
        if self.version != want {
            return Err(if want == VERSION {
                format!("front file: version {} is for runs over other starts, but the settings are the paper's test start", self.version)
            } else {
                format!("front file: version {} has no start settings; a run over other starts is version {want}", self.version)
            });
        }
        let kind = s.starts.objectives;
        let n_obj = kind.count();
        if self.members.is_empty() {
            return Err("front file: no members".into());
        }
        if self.members.len() > s.pop as usize {
            return Err(format!(
                "front file: {} members, more than the population of {}",
                self.members.len(),
                s.pop
            ));
        }
        for (k, m) in self.members.iter().enumerate() {
            if m.objectives.len() != n_obj {
                return Err(format!(
                    "front file: member {k} has {} objectives, the {} objectives are {n_obj}",
                    m.objectives.len(),
                    kind.name()
                ));
            }
            if !m
                .objectives
                .iter()
                .all(|x| x.is_finite() && *x >= 0.0 && *x <= PENALTY)
            {
                return Err(format!(
                    "front file: member {k} has objectives {:?} outside [0, 1000]",
                    m.objectives
                ));
            }
            if kind == Objectives::Robust && m.objectives[0] > 1.0 {
                return Err(format!(
                    "front file: member {k} has a fraction of starts not invaded of {}, more than 1",
                    m.objectives[0]
                ));
            }
            unpack_genes(&m.genes).map_err(|e| format!("front file: member {k}: {e}"))?;
        }
        if n_obj == 3 {
            self.validate_order_3()?;
        } else {
            self.validate_order_2()?;
        }
        if self.hypervolume.is_empty() {
            return Err("front file: the hypervolume history is empty".into());
        }
        if self.hypervolume.len() > s.gens as usize {
            return Err(format!(
                "front file: {} hypervolumes, more than the {} generations",
                self.hypervolume.len(),
                s.gens
            ));
        }
        if !self
            .hypervolume
            .iter()
            .all(|h| h.is_finite() && (0.0..=1.0).contains(h))
        {
            return Err("front file: hypervolumes must be in [0, 1]".into());
        }
        if !(self.wall_s.is_finite() && self.wall_s >= 0.0) {
            return Err(format!(
                "front file: wall_s must be a finite number of seconds >= 0, got {}",
                self.wall_s
            ));
        }
        Ok(())
    }

    /// Three objectives: sorted lexicographically (so member 0 invades from the most
    /// starts), no two the same, none dominated by another.
    fn validate_order_3(&self) -> Result<(), String> {
        let ms = &self.members;
        for (k, w) in ms.windows(2).enumerate() {
            let (a, b) = (&w[0].objectives, &w[1].objectives);
            match a.partial_cmp(b) {
                Some(std::cmp::Ordering::Less) => {}
                Some(std::cmp::Ordering::Equal) => {
                    return Err(format!(
                        "front file: members {k} and {} have the same objectives {a:?}",
                        k + 1
                    ))
                }
                _ => {
                    return Err(format!(
                        "front file: members are not sorted by their objectives: member {k} {a:?} comes before member {} {b:?}",
                        k + 1
                    ))
                }
            }
        }
        for (i, a) in ms.iter().enumerate() {
            if let Some(j) = ms
                .iter()
                .position(|b| crate::moo::dominates(&b.objectives, &a.objectives))
            {
                return Err(format!(
                    "front file: member {i} {:?} is dominated by member {j} {:?}, so it is not on the front",
                    a.objectives, ms[j].objectives
                ));
            }
        }
        Ok(())
    }

    /// Two objectives: both are minimised, so a front sorted by f1 without duplicates or
    /// dominated members has f1 strictly rising and f2 strictly falling; `--member K`
    /// and the page's member list count on that order.
    fn validate_order_2(&self) -> Result<(), String> {
        for (k, w) in self.members.windows(2).enumerate() {
            let (a, b) = (w[0].pair(), w[1].pair());
            if a == b {
                return Err(format!(
                    "front file: members {k} and {} have the same objectives {a:?}",
                    k + 1
                ));
            }
            if a[0] > b[0] {
                return Err(format!(
                    "front file: members are not sorted by f1: member {k} {a:?} comes before member {} {b:?}",
                    k + 1
                ));
            }
            if a[1] <= b[1] {
                return Err(format!(
                    "front file: member {} {b:?} is dominated by member {k} {a:?}, so it is not on the front",
                    k + 1
                ));
            }
            if a[0] == b[0] {
                return Err(format!(
                    "front file: member {k} {a:?} is dominated by member {} {b:?}, so it is not on the front",
                    k + 1
                ));
            }
        }
        Ok(())
    }

    pub fn input_set(&self) -> InputSet {
        self.settings.input
    }

    /// The genes of member `k`.
    pub fn genes(&self, k: usize) -> Result<Vec<u8>, String> {
        let m = self
            .members
            .get(k)
            .ok_or_else(|| format!("front has {} members, no member {k}", self.members.len()))?;
        unpack_genes(&m.genes)
    }

    /// Whether the front holds at least one invading member.
    pub fn invades(&self) -> bool {
        self.members.iter().any(invaded)
    }

    /// The member with the highest training invasion rate: the first, as a front is
    /// sorted (for the robust objectives, by the fraction of starts not invaded first).
    pub fn most_invading(&self) -> usize {
        0
    }
}

/// Whether a member invaded: from the test start (its objectives are not the penalty),
/// or, with the robust objectives, from at least one of its starts.
pub fn invaded(m: &Member) -> bool {
    match m.objectives.len() {
        3 => m.objectives[0] < 1.0,
        _ => m.objectives[0] < PENALTY,
    }
}

/// Pack genes in `{1, 2, 3}` base-3 (five per byte) and base64-encode them.
pub fn pack_genes(genes: &[u8]) -> String {
    crate::moo::base3::encode(genes, 1)
}

/// The inverse of [`pack_genes`] for a 2401-gene chromosome.
pub fn unpack_genes(s: &str) -> Result<Vec<u8>, String> {
    crate::moo::base3::decode(s, HLP_RULES, 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{below, rng_from_seed};

    #[test]
    fn pack_round_trip() {
        let mut r = rng_from_seed(9);
        for _ in 0..20 {
            let genes: Vec<u8> = (0..HLP_RULES).map(|_| 1 + below(&mut r, 3) as u8).collect();
            let s = pack_genes(&genes);
            assert_eq!(s.len(), 644);
            assert_eq!(unpack_genes(&s).expect("unpack"), genes);
        }
    }

    #[test]
    fn unpack_rejects_garbage() {
        assert!(unpack_genes("abc").is_err());
        assert!(unpack_genes(&"!".repeat(644)).is_err());
        assert!(unpack_genes(&"/".repeat(644)).is_err()); // bytes of 255
    }
}
