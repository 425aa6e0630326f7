//! The page's saved evolve run (`www/lab/saved.js`, localStorage), checked by the core
//! before the page believes any of it (`crate::experiment::saved_run`): the small record
//! the resume offer is made from, alone and against its checkpoint and LLP file. A kept
//! front is checked by `checkFront`; whatever fails is discarded by the page with a
//! notice.

use wasm_bindgen::prelude::*;

use super::{install_panic_hook, js_error, to_js};
use crate::experiment::saved_run::{check_saved_run, SavedMeta};

/// The saved run's record (`feint.evolve.v1.meta`) as the page may use it, `{v, settings:
/// {speeds, goal, input, pop, gens, crossover, mutation, seed, llp}, generation, gens,
/// savedAt}`; throws a sentence when any value is missing, of the wrong type, unknown or
/// out of the settings' bounds.
#[wasm_bindgen(js_name = checkSavedMeta)]
pub fn check_saved_meta(text: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&SavedMeta::parse(text).map_err(js_error)?)
}

/// [`check_saved_meta`], and the record held against the checkpoint and the LLP file
/// stored beside it: throws a sentence when they are not of one run, so the page offers
/// only a run it can resume.
#[wasm_bindgen(js_name = checkSavedRun)]
pub fn check_saved_run_js(meta: &str, checkpoint: &str, llp: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&check_saved_run(meta, checkpoint, llp).map_err(js_error)?)
}
