//! The rules of an evolve run, for the page: the paper's preset and the bounds of every
//! setting, read from the core ([`crate::deception::settings`]) so that the page's form
//! accepts exactly the runs `feint evolve` and the coordinator's [`EvolveState`] accept.
//!
//! [`EvolveState`]: crate::experiment::evolve::EvolveState

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{install_panic_hook, to_js};
use crate::deception::settings::{Limits, Preset, LIMITS};

#[derive(Serialize)]
struct RulesDto {
    paper: Preset,
    limits: Limits,
}

/// `{paper: {pop, gens, crossover, mutation}, limits: {pop: {min, max}, gens: {min, max},
/// probability: {min, max}}}`: the "Paper budget" button's values and the form's bounds.
#[wasm_bindgen(js_name = runRules)]
pub fn run_rules() -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&RulesDto {
        paper: Preset::PAPER,
        limits: LIMITS,
    })
}
