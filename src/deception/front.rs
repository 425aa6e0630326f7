//! The evolved-front file: the final Pareto front of one deception case.
//!
//! Format `feint-front`, version 1, JSON (see `docs/FORMATS.md`). Chromosomes (2401 genes
//! in `{1, 2, 3}`) are packed base-3, five genes per byte (3^5 = 243 <= 256), then
//! base64: 644 characters per member instead of 4,802.

use serde::{Deserialize, Serialize};

use super::settings::EvolveSettings;
use super::{InputSet, HLP_RULES, PENALTY};

pub const FORMAT: &str = "feint-front";
pub const VERSION: u32 = 1;

/// One member of a front.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Member {
    /// `[f1, f2]` = `[m, 1/d]`.
    pub objectives: [f64; 2],
    /// Packed genes ([`pack_genes`]).
    pub genes: String,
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
        let v = crate::format::parse_versioned(text, "front file", FORMAT, VERSION)?;
        let f: FrontFile = serde_json::from_value(v).map_err(|e| format!("front file: {e}"))?;
        f.validate()?;
        Ok(f)
    }

    pub fn validate(&self) -> Result<(), String> {
        self.settings
            .validate()
            .map_err(|e| format!("front file: {e}"))?;
        if self.members.is_empty() {
            return Err("front file: no members".into());
        }
        for (k, m) in self.members.iter().enumerate() {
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
            unpack_genes(&m.genes).map_err(|e| format!("front file: member {k}: {e}"))?;
        }
        if !self
            .hypervolume
            .iter()
            .all(|h| h.is_finite() && (0.0..=1.0).contains(h))
        {
            return Err("front file: hypervolumes must be in [0, 1]".into());
        }
        Ok(())
    }

    pub fn input_set(&self) -> InputSet {
        self.settings.input_set().unwrap_or(InputSet::One)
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
        self.members.iter().any(|m| m.objectives[0] < PENALTY)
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
