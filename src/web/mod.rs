//! The wasm-bindgen boundary, and nothing else: opaque handles that own core values, small
//! DTOs for JS, and one `Float64Array` per animation frame.
//!
//! Architecture Invariant: this is the only module that names wasm-bindgen, js-sys,
//! web-sys or serde-wasm-bindgen, and it is compiled only for wasm32. The core never
//! imports it; everything here is a thin newtype or a conversion.
//!
//! JS side: `www/lib/core.js` loads the module and reads [`field_info`] (the constants and
//! the trajectory row's layout, [`play::ROW_COLUMNS`], that every JS file reads rows by);
//! `www/main.js` and `www/play/` drive the games of [`play`] with the files of [`files`].

// Evolve and train in the browser (www/lab/), in the workers' module only.
#[cfg(feature = "lab")]
pub mod evolve;
// The held-out judgement and the robust fronts of the watch panel, in its worker.
#[cfg(feature = "lab")]
pub mod robustness;
#[cfg(feature = "lab")]
pub mod train;
// The page's parsed files as handles: rule bases and fronts.
pub mod files;
// The games of the page's field and of the watch and play panel (www/play/).
pub mod play;
// Replays of every mode, for the page's `replay=` and its exports; in the workers' module
// until the page's own module has room for it in its size budget.
#[cfg(feature = "lab")]
pub mod replay;
mod rules;
// Start distributions and the `start=` forms.
pub mod starts;
// The saved evolve run's record, checked before the page uses it (www/lab/saved.js).
mod saved;

use std::sync::Once;

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::belief::Defender;
use crate::game::{
    Speeds, CAPTURE_RADIUS, DT, FIELD, GOAL_RADIUS, MAX_STEER, MAX_STEPS, WHEELBASE,
};

static PANIC_HOOK: Once = Once::new();

/// Route Rust panics to `console.error`, which the page records and shows in its error
/// box (`www/errors.js`); without this a panic is an opaque `unreachable` trap.
fn install_panic_hook() {
    PANIC_HOOK.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            web_sys::console::error_1(&JsValue::from_str(&format!(
                "feint (wasm) panicked: {info}"
            )));
        }));
    });
}

fn js_error(msg: impl AsRef<str>) -> JsError {
    JsError::new(msg.as_ref())
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| js_error(format!("feint: cannot convert a result for JS: {e}")))
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct SpeedsDto {
    name: &'static str,
    /// The scenario in a few words, for the page's selects.
    label: &'static str,
    invader: f64,
    defender: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct DefenderDto {
    /// The canonical form (`bayes:kappa=1`), the value of the link's `defender=`.
    spec: String,
    name: &'static str,
    /// The model in a few words, for the page's select.
    label: &'static str,
    /// Its directory-safe form, the folder of the fronts evolved against it.
    slug: String,
    /// Whether it keeps a posterior over the goals (the page draws it).
    posterior: bool,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct FieldDto {
    size: f64,
    dt: f64,
    goal_radius: f64,
    capture_radius: f64,
    max_steps: u32,
    max_steer: f64,
    wheelbase: f64,
    /// The columns of a trajectory row ([`play::ROW_COLUMNS`]), in order.
    row: [&'static str; play::ROW_LEN],
    /// Genes per HLP chromosome (its rule count): the rows the evolve workers slice.
    genes: usize,
    /// Triangles per input of an LLP and of the HLP (their rule grids are K^4).
    llp_k: u32,
    hlp_k: u32,
    /// The test goals, `[[x, y], ...]`.
    goals: Vec<[f64; 2]>,
    speed_scenarios: Vec<SpeedsDto>,
    /// Each belief model with its default parameters, the paper's first.
    defenders: Vec<DefenderDto>,
    /// The objectives of a game without invasion (docs/MODEL.md, "Evolving the HLP").
    penalty: f64,
    /// The shipped languages, English first, and the pseudo-locale (`lang=` of the view).
    languages: &'static [&'static str],
    pseudo_lang: &'static str,
    version: &'static str,
}

/// The game's constants and layouts for the page: field size, radii, time step, steering
/// limit, test goals, speed scenarios (with their labels), the trajectory row's columns
/// and the HLP's gene count. The page fills its selects and sizes its buffers from them.
#[wasm_bindgen(js_name = fieldInfo)]
pub fn field_info() -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&FieldDto {
        size: FIELD,
        dt: DT,
        goal_radius: GOAL_RADIUS,
        capture_radius: CAPTURE_RADIUS,
        max_steps: MAX_STEPS,
        max_steer: MAX_STEER,
        wheelbase: WHEELBASE,
        row: play::ROW_COLUMNS,
        genes: crate::deception::HLP_RULES,
        llp_k: crate::policy::LLP_K,
        hlp_k: crate::deception::HLP_K,
        goals: crate::game::TEST_GOALS
            .iter()
            .map(|&(x, y)| [x, y])
            .collect(),
        speed_scenarios: Speeds::ALL
            .iter()
            .map(|&s| {
                let (invader, defender) = s.values();
                SpeedsDto {
                    name: s.name(),
                    label: match s {
                        Speeds::Equal => "Equal",
                        Speeds::SuperiorInvader => "Faster invader",
                        Speeds::SuperiorDefender => "Faster defender",
                    },
                    invader,
                    defender,
                }
            })
            .collect(),
        defenders: Defender::all_default()
            .iter()
            .map(|d| DefenderDto {
                spec: d.to_string(),
                name: d.name(),
                label: match d {
                    Defender::DistanceDecrease => "Paper (eq. 13)",
                    Defender::Smoothed { .. } => "Smoothed",
                    Defender::Bayes { .. } => "Bayesian",
                    Defender::Guard => "Guard (closest race)",
                },
                slug: d.slug(),
                posterior: d.model(Speeds::Equal).posterior().is_some(),
            })
            .collect(),
        penalty: crate::deception::PENALTY,
        languages: &crate::viewstate::LANGUAGES,
        pseudo_lang: crate::viewstate::PSEUDO_LANG,
        version: env!("CARGO_PKG_VERSION"),
    })
}

/// The determinism check's hash (docs/MODEL.md, "Determinism") computed in wasm, as a
/// decimal `u64` string (a JS number cannot hold it): it must equal the native
/// [`crate::experiment::trace::seeded_trajectory_hash`] for the same arguments.
#[wasm_bindgen(js_name = trajectoryHash)]
pub fn trajectory_hash(seed: u64, games: u32) -> String {
    install_panic_hook();
    crate::experiment::trace::seeded_trajectory_hash(seed, games).to_string()
}
