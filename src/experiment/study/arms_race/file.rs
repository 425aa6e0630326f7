//! The arms race's file (`arms-race.json`): its settings and the rounds done, rewritten
//! after every round so a killed run resumes.

use serde::{Deserialize, Serialize};

use super::{ArmsRaceSettings, InvaderSide, Score, Tuned, FORMAT, VERSION};
use crate::belief::Defender;

/// One round, as the file records it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Round {
    /// 1-based.
    pub round: u32,
    /// The defender the invader was evolved against.
    pub defender: Defender,
    pub invader: InvaderSide,
    /// What the round's defender stops of the fronts evolved against it, and of the
    /// non-deceptive invaders.
    pub before: Score,
    /// The tuning front (the defender's Pareto front of the round).
    pub tuning_front: Vec<Tuned>,
    /// The chosen member: the next round's defender.
    pub tuned: Tuned,
    /// The fraction of the non-deceptive invaders from the held-out starts that the
    /// chosen member stops. Absent in files of runs without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub held_out_honest_stopped: Option<f64>,
    /// Wall time of the round (s).
    pub wall_s: f64,
}

/// An arms-race file: the settings and the rounds done, written after every round.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmsRaceFile {
    pub format: String,
    pub version: u32,
    pub settings: ArmsRaceSettings,
    pub rounds: Vec<Round>,
}

impl ArmsRaceFile {
    pub fn new(settings: ArmsRaceSettings) -> Self {
        ArmsRaceFile {
            format: FORMAT.into(),
            version: VERSION,
            settings,
            rounds: Vec::new(),
        }
    }

    /// The defender of the next round to run.
    pub fn next_defender(&self) -> Defender {
        self.rounds
            .last()
            .map(|r| r.tuned.defender)
            .unwrap_or(self.settings.first_defender)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Read a file written by [`ArmsRaceFile::to_json`]; the rounds must be numbered 1, 2,
    /// … and each must be played against the defender the round before chose.
    pub fn parse(text: &str) -> Result<Self, String> {
        let f: ArmsRaceFile =
            crate::format::parse_versioned(text, "arms-race file", FORMAT, VERSION)?;
        f.settings
            .validate()
            .map_err(|e| format!("arms-race file: {e}"))?;
        let mut defender = f.settings.first_defender;
        for (k, r) in f.rounds.iter().enumerate() {
            if r.round as usize != k + 1 {
                return Err(format!(
                    "arms-race file: round {} is number {} in the file",
                    r.round,
                    k + 1
                ));
            }
            if r.defender != defender {
                return Err(format!(
                    "arms-race file: round {} is played against {}, but the round before chose {defender}",
                    r.round, r.defender
                ));
            }
            for t in r.tuning_front.iter().chain([&r.tuned]) {
                t.check()
                    .map_err(|e| format!("arms-race file: round {}: {e}", r.round))?;
            }
            if !r.tuning_front.contains(&r.tuned) {
                return Err(format!(
                    "arms-race file: round {}: its tuned defender is not on its tuning front",
                    r.round
                ));
            }
            defender = r.tuned.defender;
        }
        Ok(f)
    }
}
