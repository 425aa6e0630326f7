//! Starts for the page (docs/MODEL.md, "Starts"): the core's distributions and the text
//! forms of `start=` (`box:SEED`, `hard-box:SEED`, `xI,yI,hI,xD,yD,hD`), so the page draws
//! and checks a start exactly as `feint play --start` does.

use wasm_bindgen::prelude::*;

use super::files::WebRuleBase;
use super::{install_panic_hook, js_error};
use crate::deception::starts::{Poses, StartSpec, StartText, Stream};

/// A seed from JS: a whole number from 0 to 2^53 (a JS number holds those exactly).
pub(crate) fn seed_of(seed: f64) -> Result<u64, JsError> {
    if seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 9_007_199_254_740_992.0 {
        Ok(seed as u64)
    } else {
        Err(js_error(format!(
            "a start's seed must be a whole number from 0 to 2^53, got {seed}"
        )))
    }
}

/// The first start of distribution `dist` (`paper`, `box` or `field`) for `seed`, as
/// `[xI, yI, hI, xD, yD, hD]`: the start `feint play --start DIST:SEED` plays. A `hard-`
/// distribution depends on the case; [`resolve_start`] draws it.
#[wasm_bindgen(js_name = drawStart)]
pub fn draw_start(dist: &str, seed: f64) -> Result<Vec<f64>, JsError> {
    install_panic_hook();
    let spec = StartSpec::parse(dist).map_err(js_error)?;
    if spec.hard {
        return Err(js_error(format!(
            "start distribution {dist:?} depends on the case; resolve it with the rule base"
        )));
    }
    Ok(spec
        .dist
        .draw(Stream::Train, seed_of(seed)?, 0)
        .to_array()
        .to_vec())
}

/// Any text form of a start (`paper`, `box:SEED`, `field:SEED`, `hard-box:SEED`,
/// `xI,yI,hI,xD,yD,hD`) in the case of true goal `goal` (1–3) with the rule base `llp`
/// against `defender` (a `hard-` filter plays the honest invader against it),
/// as `[xI, yI, hI, xD, yD, hD]`; a bad form is an error naming what is wrong.
#[wasm_bindgen(js_name = resolveStart)]
pub fn resolve_start(
    text: &str,
    llp: &WebRuleBase,
    goal: u32,
    defender: Option<String>,
) -> Result<Vec<f64>, JsError> {
    install_panic_hook();
    let t = StartText::parse(text).map_err(js_error)?;
    let case = llp.case_against(goal, defender)?;
    Ok(t.poses(&case).map_err(js_error)?.to_array().to_vec())
}

/// Six numbers from JS as a start the game can begin from.
pub(crate) fn poses_of(v: &[f64]) -> Result<Poses, JsError> {
    let a: [f64; 6] = v
        .try_into()
        .map_err(|_| js_error(format!("a start has six numbers, got {}", v.len())))?;
    let text = a.map(|x| x.to_string()).join(",");
    match StartText::parse(&text).map_err(js_error)? {
        StartText::Explicit(p) => Ok(p),
        StartText::Drawn { .. } => Err(js_error("a start has six numbers")),
    }
}
