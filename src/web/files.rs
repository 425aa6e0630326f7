//! The page's parsed files as opaque handles: a `feint-llp` rule base ([`WebRuleBase`])
//! and the three shipped fronts of one case ([`WebFronts`]), each parsed once by the
//! core's loader and then passed to the games, the watch mode and the rules overlay by
//! handle, never as text to parse again.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{install_panic_hook, js_error, to_js};
use crate::belief::Defender;
use crate::deception::front::{FrontFile, Member};
use crate::deception::Case;
use crate::game::Goal;
use crate::learn::file::RuleBaseFile;

/// A `feint-llp` rule base checked by the core's loader: both trained LLPs of one speed
/// scenario.
#[wasm_bindgen]
pub struct WebRuleBase {
    file: RuleBaseFile,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct RuleBaseDto {
    speeds: &'static str,
    seed: u64,
    epochs: u32,
    wi: f64,
    wd: f64,
    code_version: String,
}

#[wasm_bindgen]
impl WebRuleBase {
    /// Parse and check a `feint-llp` file (a shipped one, one trained in the page or an
    /// imported one); the error says what is wrong with it.
    #[wasm_bindgen(constructor)]
    pub fn new(json: &str) -> Result<WebRuleBase, JsError> {
        install_panic_hook();
        let file = RuleBaseFile::parse(json).map_err(js_error)?;
        Ok(WebRuleBase { file })
    }

    /// `{speeds, seed, epochs, wi, wd, codeVersion}`: where the rule base comes from.
    pub fn info(&self) -> Result<JsValue, JsError> {
        let f = &self.file;
        to_js(&RuleBaseDto {
            speeds: f.speeds.name(),
            seed: f.seed,
            epochs: f.epochs,
            wi: f.facl.weights.wi,
            wd: f.facl.weights.wd,
            code_version: f.code_version.clone(),
        })
    }

    /// The speed scenario it was trained for.
    #[wasm_bindgen(getter)]
    pub fn speeds(&self) -> String {
        self.file.speeds.name().to_string()
    }
}

impl WebRuleBase {
    /// The case of true goal `goal` (1–3) with both of this rule base's controllers.
    pub(crate) fn case(&self, goal: u32) -> Result<Case, JsError> {
        let goal = Goal::from_number(goal).map_err(js_error)?;
        Ok(Case::from_rule_base(&self.file, goal))
    }

    /// [`Self::case`] against `defender` (`NAME[:k=v,...]`, parsed by
    /// [`Defender::parse`]), or the paper's defender when there is none.
    pub(crate) fn case_against(
        &self,
        goal: u32,
        defender: Option<String>,
    ) -> Result<Case, JsError> {
        let defender = match defender {
            Some(text) => Defender::parse(&text).map_err(js_error)?,
            None => Defender::default(),
        };
        Ok(self.case(goal)?.with_defender(defender))
    }
}

/// The three fronts of one (speeds, goal) case, one per HLP input set, and the paper's
/// Table 3 selection over them ([`crate::experiment::select::select_members`]).
#[wasm_bindgen]
pub struct WebFronts {
    fronts: Vec<Vec<Member>>,
    selected: Vec<usize>,
}

#[wasm_bindgen]
impl WebFronts {
    /// `feint-front` texts for input sets 1, 2 and 3 of one case, checked by the core's
    /// parser; the error names the file that is wrong, or the case they disagree on.
    #[wasm_bindgen(constructor)]
    pub fn new(front1: &str, front2: &str, front3: &str) -> Result<WebFronts, JsError> {
        install_panic_hook();
        let mut files = Vec::with_capacity(3);
        for (k, text) in [front1, front2, front3].into_iter().enumerate() {
            let f = FrontFile::parse(text)
                .map_err(|e| js_error(format!("front of input set {}: {e}", k + 1)))?;
            files.push(f);
        }
        for (k, f) in files.iter().enumerate() {
            let (s, first) = (&f.settings, &files[0].settings);
            if s.input.index() != k || s.speeds != first.speeds || s.goal != first.goal {
                return Err(js_error(format!(
                    "fronts: the front for input set {} is for {} speeds, goal {}, input set {}; \
                     the three fronts must be one case's input sets 1, 2 and 3",
                    k + 1,
                    s.speeds,
                    s.goal,
                    s.input
                )));
            }
        }
        let fronts: Vec<Vec<Member>> = files.into_iter().map(|f| f.members).collect();
        let refs: Vec<&[Member]> = fronts.iter().map(Vec::as_slice).collect();
        let selected = crate::experiment::select::select_members(&refs);
        Ok(WebFronts { fronts, selected })
    }

    /// The Table 3 selection of input set `input` (1–3): a member index.
    pub fn selected(&self, input: u32) -> Result<u32, JsError> {
        let k = self.index(input)?;
        Ok(self.selected[k] as u32)
    }

    /// The members' objectives of input set `input`, `[[m, 1/d], …]`.
    pub fn objectives(&self, input: u32) -> Result<JsValue, JsError> {
        let k = self.index(input)?;
        let o: Vec<[f64; 2]> = self.fronts[k].iter().map(|m| m.pair()).collect();
        to_js(&o)
    }

    /// The packed genes (as in `feint-front`) of member `member` of input set `input`.
    pub fn genes(&self, input: u32, member: u32) -> Result<String, JsError> {
        let k = self.index(input)?;
        let front = &self.fronts[k];
        front
            .get(member as usize)
            .map(|m| m.genes.clone())
            .ok_or_else(|| {
                js_error(format!(
                    "fronts: input set {input} has {} members, there is no member {member}",
                    front.len()
                ))
            })
    }
}

impl WebFronts {
    fn index(&self, input: u32) -> Result<usize, JsError> {
        match input {
            1..=3 => Ok(input as usize - 1),
            _ => Err(js_error(format!(
                "fronts: input set must be 1, 2 or 3, got {input}"
            ))),
        }
    }
}
