//! The rules of an evolve run, for the page: the paper's preset and the bounds of every
//! setting, read from the core ([`crate::deception::settings`]) so that the page's form
//! accepts exactly the runs `feint evolve` and the coordinator's [`EvolveState`] accept.
//!
//! [`EvolveState`]: crate::experiment::evolve::EvolveState

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{install_panic_hook, to_js};
use crate::deception::settings::{Limits, Preset, LIMITS};
use crate::experiment::robustness::HeldOut;

/// The held-out judgement's defaults and bound, as `feint robustness` has them.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct HeldOutDto {
    starts: u32,
    dist: String,
    seed: u64,
    max_starts: u32,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct RulesDto {
    paper: Preset,
    limits: Limits,
    held_out: HeldOutDto,
}

/// `{paper: {pop, gens, crossover, mutation}, limits: {pop: {min, max}, gens: {min, max},
/// probability: {min, max}}, heldOut: {starts, dist, seed, maxStarts}}`: the "Paper
/// budget" button's values, the form's bounds, and the held-out judgement's defaults.
#[wasm_bindgen(js_name = runRules)]
pub fn run_rules() -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&RulesDto {
        paper: Preset::PAPER,
        limits: LIMITS,
        held_out: HeldOutDto {
            starts: HeldOut::DEFAULT.starts,
            dist: HeldOut::DEFAULT.dist.name(),
            seed: HeldOut::DEFAULT.seed,
            max_starts: HeldOut::MAX_STARTS,
        },
    })
}
