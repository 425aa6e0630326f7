//! The rule-base file: both agents' trained LLPs for one speed scenario.
//!
//! Format `feint-llp`, version 1, JSON (documented in `docs/FORMATS.md`):
//!
//! ```json
//! {
//!   "format": "feint-llp", "version": 1, "code_version": "0.1.0",
//!   "speeds": "equal", "seed": 1, "epochs": 20000,
//!   "facl": {"gamma": 0.9, "alpha": 0.1, "beta": 0.05, "sigma": 1.0, "epochs": 20000,
//!            "weights": {"wi": 0.65, "wd": 0.5}},
//!   "partition": [{"min": 0, "max": 70.71.., "k": 5}, ... 4 inputs],
//!   "invader":  {"actor": [625 numbers], "critic": [625 numbers]},
//!   "defender": {"actor": [625 numbers], "critic": [625 numbers]}
//! }
//! ```
//!
//! Numbers are written in shortest round-trip form and read back exactly, so a file loads
//! to the same bits natively and in the browser. [`RuleBaseFile::parse`] checks every
//! field and says precisely what is wrong; it never panics on any input.

use serde::{Deserialize, Serialize};

use super::{ActorCritic, FaclConfig};
use crate::fuzzy::Partition;
use crate::game::Speeds;
use crate::policy::{llp_grid, FuzzyController, LLP_RULES};

/// The format tag.
pub const FORMAT: &str = "feint-llp";
/// The only version this code reads and writes.
pub const VERSION: u32 = 1;
/// Consequents larger than this are rejected as corrupt (trained values are O(1)).
pub const MAX_ABS_CONSEQUENT: f64 = 1e6;

/// A trained LLP pair for one speed scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RuleBaseFile {
    pub format: String,
    pub version: u32,
    pub code_version: String,
    pub speeds: Speeds,
    pub seed: u64,
    /// Epochs actually trained.
    pub epochs: u32,
    pub facl: FaclConfig,
    pub partition: Vec<Partition>,
    pub invader: ActorCritic,
    pub defender: ActorCritic,
}

impl RuleBaseFile {
    pub fn new(
        speeds: Speeds,
        seed: u64,
        epochs: u32,
        facl: FaclConfig,
        invader: ActorCritic,
        defender: ActorCritic,
    ) -> Self {
        RuleBaseFile {
            format: FORMAT.into(),
            version: VERSION,
            code_version: env!("CARGO_PKG_VERSION").into(),
            speeds,
            seed,
            epochs,
            facl,
            partition: llp_grid().inputs().to_vec(),
            invader,
            defender,
        }
    }

    /// Serialise (pretty enough to diff, compact numbers).
    pub fn to_json(&self) -> String {
        // Serialising plain data with finite floats cannot fail.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Parse and validate a file's text.
    pub fn parse(text: &str) -> Result<Self, String> {
        let f: RuleBaseFile =
            crate::format::parse_versioned(text, "rule-base file", FORMAT, VERSION)?;
        f.validate()?;
        Ok(f)
    }

    /// Every check [`RuleBaseFile::parse`] makes after decoding.
    pub fn validate(&self) -> Result<(), String> {
        self.facl
            .validate()
            .map_err(|e| format!("rule-base file: {e}"))?;
        if self.epochs == 0 {
            return Err("rule-base file: epochs must be >= 1".into());
        }
        let expected = llp_grid();
        if self.partition.as_slice() != expected.inputs() {
            return Err(format!(
                "rule-base file: partition must be the LLP partition (4 inputs, K = 5, ranges [0, 50√2], [0, 50√2], [-π, π], [-π, π]); got {} inputs",
                self.partition.len()
            ));
        }
        for (agent, ac) in [("invader", &self.invader), ("defender", &self.defender)] {
            for (part, w) in [("actor", &ac.actor), ("critic", &ac.critic)] {
                if w.len() != LLP_RULES {
                    return Err(format!(
                        "rule-base file: {agent}.{part} has {} values, expected {LLP_RULES}",
                        w.len()
                    ));
                }
                if let Some((i, x)) = w
                    .iter()
                    .enumerate()
                    .find(|(_, x)| !x.is_finite() || x.abs() > MAX_ABS_CONSEQUENT)
                {
                    return Err(format!("rule-base file: {agent}.{part}[{i}] = {x} is not a finite number of magnitude <= {MAX_ABS_CONSEQUENT}"));
                }
            }
        }
        Ok(())
    }

    /// The deterministic controllers (actors) of both agents.
    pub fn controllers(&self) -> (FuzzyController, FuzzyController) {
        (self.invader.controller(), self.defender.controller())
    }
}
