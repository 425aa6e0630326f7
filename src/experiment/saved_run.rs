//! The page's saved evolve run (localStorage, `www/lab/saved.js`), read back: the page's
//! checkpoint format (`feint-evolve-web`, an [`EvolveState`] behind a header), the small
//! record the resume offer is made from, and the check that the record, the checkpoint
//! and the LLP file are of one run. Here in the core so that the page and the native
//! tests (and the loader fuzz test) hold them to one rule.

use serde::{Deserialize, Serialize};

use crate::belief::Defender;
use crate::deception::settings::EvolveSettings;
use crate::deception::InputSet;
use crate::experiment::evolve::{llp_provenance, EvolveState};
use crate::game::{Goal, Speeds};
use crate::learn::file::RuleBaseFile;

/// The page checkpoint's format name.
pub const CHECKPOINT_FORMAT: &str = "feint-evolve-web";
/// Version 2: the gene buffers as the core packs them. Version 1 packed them in the
/// page, by their place in the serialised optimiser; such a run is refused with a
/// sentence.
pub const CHECKPOINT_VERSION: u32 = 2;

/// The page's checkpoint: a header and the [`EvolveState`] exactly as `feint evolve`
/// checkpoints it (the core packs the gene buffers base 3, [`crate::moo::PackedGenes`]).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Checkpoint<S> {
    format: String,
    version: u32,
    state: S,
}

/// The page's checkpoint text of `state`.
pub fn encode_checkpoint(state: &EvolveState) -> Result<String, String> {
    serde_json::to_string(&Checkpoint {
        format: CHECKPOINT_FORMAT.to_string(),
        version: CHECKPOINT_VERSION,
        state,
    })
    .map_err(|e| format!("checkpoint: {e}"))
}

/// Read a page checkpoint and hold every value to its settings, as `feint evolve
/// --resume` holds a checkpoint.
pub fn decode_checkpoint(text: &str) -> Result<EvolveState, String> {
    let c: Checkpoint<EvolveState> =
        crate::format::parse_versioned(text, "saved run", CHECKPOINT_FORMAT, CHECKPOINT_VERSION)
            .map_err(|e| {
            if e.contains("version 1 is not supported") {
                "saved run: it was saved by an earlier version of this page and cannot be resumed; discard it and start again".to_string()
            } else {
                e
            }
        })?;
    c.state.validate().map_err(|e| format!("saved run: {e}"))?;
    Ok(c.state)
}

/// A run's settings as the page holds them (`WebEvolve::settings`; the seed is a string,
/// a u64 does not fit a JS number).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PageSettings {
    pub speeds: Speeds,
    pub goal: Goal,
    pub input: u8,
    pub pop: u32,
    pub gens: u32,
    pub crossover: f64,
    pub mutation: f64,
    pub seed: String,
    pub llp: String,
    /// Absent for the paper's defender, as in the settings themselves.
    #[serde(default, skip_serializing_if = "Defender::is_distance_decrease")]
    pub defender: Defender,
}

/// `feint.evolve.v1.meta`: what the resume offer says about the saved run.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub struct SavedMeta {
    pub v: u32,
    pub settings: PageSettings,
    pub generation: u32,
    pub gens: u32,
    pub saved_at: f64,
}

impl SavedMeta {
    /// Read the record and hold every value to the settings' bounds; the error is one
    /// sentence.
    pub fn parse(text: &str) -> Result<SavedMeta, String> {
        Self::parse_settings(text).map(|(m, _)| m)
    }

    fn parse_settings(text: &str) -> Result<(SavedMeta, EvolveSettings), String> {
        crate::format::check_size(text.len(), "saved run")?;
        let m: SavedMeta = serde_json::from_str(text)
            .map_err(|e| crate::format::json_error("saved run: its record", &e))?;
        if m.v != 1 {
            return Err(format!("saved run: record version {} is not 1", m.v));
        }
        let s = &m.settings;
        let seed = s.seed.trim().parse::<u64>().map_err(|_| {
            format!(
                "saved run: seed must be a whole number from 0 to {}, got {}",
                u64::MAX,
                crate::format::quote(&s.seed)
            )
        })?;
        let settings = EvolveSettings {
            speeds: s.speeds,
            goal: s.goal,
            input: InputSet::from_number(s.input).map_err(|e| format!("saved run: {e}"))?,
            pop: s.pop,
            gens: s.gens,
            crossover: s.crossover,
            mutation: s.mutation,
            seed,
            llp: s.llp.clone(),
            defender: s.defender,
            starts: Default::default(),
        };
        settings.validate().map_err(|e| format!("saved run: {e}"))?;
        if m.gens != s.gens || m.generation > m.gens {
            return Err(format!(
                "saved run: generation {} of {} does not fit a run of {} generations",
                m.generation, m.gens, s.gens
            ));
        }
        if !(m.saved_at.is_finite() && m.saved_at >= 0.0) {
            return Err(format!("saved run: savedAt {} is not a time", m.saved_at));
        }
        Ok((m, settings))
    }
}

/// The saved run as a whole: the record `meta`, the checkpoint and the LLP file, each
/// valid alone and all three of one run (the record's settings and generation are the
/// checkpoint's, the LLP file is the one the run was started with). The error says which
/// disagree; the page then discards the three together.
pub fn check_saved_run(meta: &str, checkpoint: &str, llp: &str) -> Result<SavedMeta, String> {
    let (m, settings) = SavedMeta::parse_settings(meta)?;
    let state = decode_checkpoint(checkpoint)?;
    let llp = RuleBaseFile::parse(llp).map_err(|e| format!("saved run: {e}"))?;
    if state.settings != settings {
        return Err(
            "saved run: its record and its checkpoint are of different runs (their settings differ), so neither can be trusted".into(),
        );
    }
    let generation = state.generation() as u64;
    if generation != u64::from(m.generation) {
        return Err(format!(
            "saved run: its record says generation {} but its checkpoint holds generation {generation}, so they are not one save",
            m.generation
        ));
    }
    let provenance = llp_provenance(&llp);
    if llp.speeds != settings.speeds || provenance != settings.llp {
        return Err(format!(
            "saved run: it was started with the LLP {}, not the stored {}",
            crate::format::quote(&settings.llp),
            crate::format::quote(&provenance)
        ));
    }
    Ok(m)
}
