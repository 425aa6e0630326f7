//! The evolved-front file: the final Pareto front of one deception case.
//!
//! Format `feint-front`, version 1, JSON (see `docs/FORMATS.md`). Chromosomes (2401 genes
//! in `{1, 2, 3}`) are packed base-3, five genes per byte (3^5 = 243 <= 256), then
//! base64: 644 characters per member instead of 4,802.

use serde::{Deserialize, Serialize};

use super::{InputSet, HLP_RULES, PENALTY};
use crate::game::Speeds;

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

/// The settings an evolve run used (everything needed to reproduce it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvolveSettings {
    pub speeds: Speeds,
    /// 1-based, as on the command line.
    pub goal: u8,
    pub input: u8,
    pub pop: u32,
    pub gens: u32,
    pub crossover: f64,
    pub mutation: f64,
    pub seed: u64,
    /// The LLP rule-base file's seed and weights the games used (for provenance).
    pub llp: String,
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
        let f: FrontFile = crate::format::parse_versioned(text, "front file", FORMAT, VERSION)?;
        f.validate()?;
        Ok(f)
    }

    pub fn validate(&self) -> Result<(), String> {
        let s = &self.settings;
        if !(1..=3).contains(&s.goal) {
            return Err(format!(
                "front file: goal must be 1, 2 or 3, got {}",
                s.goal
            ));
        }
        InputSet::from_number(s.input).map_err(|e| format!("front file: {e}"))?;
        if s.pop < 4 || s.gens < 1 {
            return Err("front file: pop must be >= 4 and gens >= 1".into());
        }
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
        // Both objectives are minimised, so a front sorted by f1 without duplicates or
        // dominated members has f1 strictly rising and f2 strictly falling; `--member K`
        // and the page's member list count on that order.
        for (k, w) in self.members.windows(2).enumerate() {
            let (a, b) = (w[0].objectives, w[1].objectives);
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

    pub fn input_set(&self) -> InputSet {
        InputSet::from_number(self.settings.input).unwrap_or(InputSet::One)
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

const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Marks a byte that is not a base64 digit in [`B64_VALUE`].
const NOT_B64: u8 = 0xff;

/// Each byte's base64 value (its index in [`B64`]), or [`NOT_B64`]: one load per
/// character instead of a search of the alphabet.
const B64_VALUE: [u8; 256] = {
    let mut t = [NOT_B64; 256];
    let mut i = 0;
    while i < 64 {
        t[B64[i] as usize] = i as u8;
        i += 1;
    }
    t
};

/// Pack genes in `{1, 2, 3}` base-3 (five per byte) and base64-encode them.
pub fn pack_genes(genes: &[u8]) -> String {
    let bytes: Vec<u8> = genes
        .chunks(5)
        .map(|c| {
            c.iter()
                .rev()
                .fold(0u8, |acc, &g| acc * 3 + (g.clamp(1, 3) - 1))
        })
        .collect();
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                out.push(B64[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// The inverse of [`pack_genes`] for a 2401-gene chromosome.
pub fn unpack_genes(s: &str) -> Result<Vec<u8>, String> {
    let need = HLP_RULES.div_ceil(5);
    if s.len() > need.div_ceil(3) * 4 {
        return Err(format!(
            "packed genes are {} characters long, expected {} (2401 genes)",
            s.len(),
            need.div_ceil(3) * 4
        ));
    }
    let mut bytes = Vec::with_capacity(s.len() * 3 / 4);
    let mut acc = 0u32;
    let mut bits = 0;
    for ch in s.bytes() {
        if ch == b'=' {
            break;
        }
        let v = B64_VALUE[ch as usize];
        if v == NOT_B64 {
            return Err(format!("packed genes contain {:?}, not base64", ch as char));
        }
        acc = acc << 6 | v as u32;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            bytes.push((acc >> bits & 0xff) as u8);
        }
    }
    if bytes.len() != need {
        return Err(format!(
            "packed genes hold {} bytes, expected {need} (2401 genes)",
            bytes.len()
        ));
    }
    let mut genes = Vec::with_capacity(HLP_RULES);
    for (i, &b) in bytes.iter().enumerate() {
        if b >= 243 {
            return Err(format!("packed byte {i} is {b}, must be < 243"));
        }
        let mut v = b;
        for _ in 0..5 {
            if genes.len() < HLP_RULES {
                genes.push(v % 3 + 1);
            }
            v /= 3;
        }
    }
    Ok(genes)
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
