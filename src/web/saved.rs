//! The page's saved evolve run (`www/lab/saved.js`, localStorage), checked by the core
//! before the page believes any of it: the small record the resume offer is made from.
//! The checkpoint itself is held to its settings by the coordinator's
//! `WebEvolve::fromCheckpoint` (`EvolveState::validate`), and a kept front by
//! `checkFront`; whatever fails is discarded by the page with a notice.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::{install_panic_hook, js_error, to_js};
use crate::belief::Defender;
use crate::deception::settings::EvolveSettings;
use crate::deception::InputSet;
use crate::game::{Goal, Speeds};

/// A run's settings as the page holds them (`WebEvolve::settings`; the seed is a string,
/// a u64 does not fit a JS number).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PageSettings {
    speeds: Speeds,
    goal: Goal,
    input: u8,
    pop: u32,
    gens: u32,
    crossover: f64,
    mutation: f64,
    seed: String,
    llp: String,
    /// Absent for the paper's defender, as in the settings themselves.
    #[serde(default, skip_serializing_if = "Defender::is_distance_decrease")]
    defender: Defender,
}

/// `feint.evolve.v1.meta`: what the resume offer says about the saved run.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
struct SavedMeta {
    v: u32,
    settings: PageSettings,
    generation: u32,
    gens: u32,
    saved_at: f64,
}

fn check(text: &str) -> Result<SavedMeta, String> {
    crate::format::check_size(text.len(), "saved run")?;
    let m: SavedMeta = serde_json::from_str(text)
        .map_err(|e| format!("saved run: its record is damaged ({e})"))?;
    if m.v != 1 {
        return Err(format!("saved run: record version {} is not 1", m.v));
    }
    let s = &m.settings;
    let seed = s.seed.trim().parse::<u64>().map_err(|_| {
        format!(
            "saved run: seed must be a whole number from 0 to {}, got {:?}",
            u64::MAX,
            s.seed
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
    Ok(m)
}

/// The saved run's record (`feint.evolve.v1.meta`) as the page may use it, `{v, settings:
/// {speeds, goal, input, pop, gens, crossover, mutation, seed, llp}, generation, gens,
/// savedAt}`; throws a sentence when any value is missing, of the wrong type, unknown or
/// out of the settings' bounds.
#[wasm_bindgen(js_name = checkSavedMeta)]
pub fn check_saved_meta(text: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&check(text).map_err(js_error)?)
}
