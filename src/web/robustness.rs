//! Judging an invader on starts it never saw, for the watch panel (`www/play/heldout.js`
//! through its worker, `www/play/heldout-worker.js`): the core's
//! [`crate::experiment::robustness::judge`], the function `feint robustness` calls, so the
//! page's invasion rate is the command line's bit for bit; and the shipped robust front
//! of a case, checked by the core's parser. In the workers' module only: its thousand
//! games run off the main thread, on the lanes engine the page's own module leaves out.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::starts::seed_of;
use super::{install_panic_hook, js_error, to_js};
use crate::belief::Defender;
use crate::deception::front::FrontFile;
use crate::deception::settings::Objectives;
use crate::deception::starts::StartSpec;
use crate::deception::{Case, InputSet, InvaderHlp};
use crate::experiment::robustness::{front_training_starts, judge, HeldOut, Judgement};
use crate::game::{Goal, Speeds};
use crate::learn::file::RuleBaseFile;

/// A robust front as the watch panel shows it.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct RobustFrontDto {
    /// Each member's three objectives: the share of its training starts not invaded, the
    /// mean goal changes and the mean 1/d over the invading games.
    objectives: Vec<Vec<f64>>,
    /// Each member's packed genes, as `watchGameFrom` takes them.
    genes: Vec<String>,
    /// The member with the highest training invasion rate (the default one).
    best: usize,
    /// The training starts: distribution, seed and how many.
    start_dist: String,
    start_seed: u64,
    starts: u32,
    /// The defender it was evolved against, canonical.
    defender: String,
}

/// The shipped robust front of case (`speeds`, `goal` 1–3, `input` 1–3) from its
/// `feint-front` text: the error says what is wrong, or that it holds another case or the
/// paper's objectives.
#[wasm_bindgen(js_name = robustFront)]
pub fn robust_front(text: &str, speeds: &str, goal: u32, input: u32) -> Result<JsValue, JsError> {
    install_panic_hook();
    let f = FrontFile::parse(text).map_err(js_error)?;
    let s = &f.settings;
    let speeds = Speeds::parse(speeds).map_err(js_error)?;
    let goal = Goal::from_number(goal).map_err(js_error)?;
    let input = u8::try_from(input).map_err(|_| js_error(format!("no input set {input}")))?;
    f.expect_case(speeds, goal, input)
        .map_err(|e| js_error(format!("the robust front {e}")))?;
    if s.starts.objectives != Objectives::Robust {
        return Err(js_error(
            "the robust front is not a front of the robust objectives",
        ));
    }
    to_js(&RobustFrontDto {
        objectives: f.members.iter().map(|m| m.objectives.clone()).collect(),
        genes: f.members.iter().map(|m| m.genes.clone()).collect(),
        best: f.most_invading(),
        start_dist: s.starts.dist.name(),
        start_seed: s.starts.seed,
        starts: s.starts.n,
        defender: s.defender.to_string(),
    })
}

/// The judgement as `feint robustness --json` writes it (its keys), with what was judged.
#[derive(Serialize)]
struct JudgementDto {
    #[serde(flatten)]
    judgement: Judgement,
    start_dist: String,
    seed: u64,
    member: Option<u32>,
    defender: String,
}

/// An invader judged on `starts` held-out starts of `dist` (`box`, `field`, `paper`,
/// `hard-box`, `hard-field`) for `seed`, against `defender` (canonical `NAME[:k=v,...]`),
/// with the rule base `llp` (a `feint-llp` text) and true goal `goal` (1–3): member
/// `member` of the front `front` (a `feint-front` text), or without a front the
/// non-deceptive invader. The held-out starts are checked to avoid the front's training
/// starts. `{games, invasions, invasion_rate, ci95, mean_goal_changes,
/// mean_terminal_distance, start_dist, seed, member, defender}`.
#[wasm_bindgen(js_name = judgeHeldOut)]
#[allow(clippy::too_many_arguments)]
pub fn judge_held_out(
    llp: &str,
    goal: u32,
    front: Option<String>,
    member: Option<u32>,
    defender: &str,
    starts: u32,
    dist: &str,
    seed: f64,
) -> Result<JsValue, JsError> {
    install_panic_hook();
    let llp = RuleBaseFile::parse(llp).map_err(js_error)?;
    let goal = Goal::from_number(goal).map_err(js_error)?;
    let defender = Defender::parse(defender).map_err(js_error)?;
    let spec = StartSpec::parse(dist).map_err(js_error)?;
    let seed = seed_of(seed)?;
    HeldOut::check_starts(starts).map_err(js_error)?;
    let (hlp, trained_on) = match &front {
        None => (InvaderHlp::NonDeceptive, Vec::new()),
        Some(text) => {
            let f = FrontFile::parse(text).map_err(js_error)?;
            if f.settings.speeds != llp.speeds || f.settings.goal != goal {
                return Err(js_error(format!(
                    "the front is for {} G{}, the rule base and goal for {} G{}",
                    f.settings.speeds, f.settings.goal, llp.speeds, goal
                )));
            }
            let k = member.ok_or_else(|| js_error("an evolved invader needs its member"))?;
            let input = InputSet::from_number(f.settings.input).map_err(js_error)?;
            let hlp = InvaderHlp::fuzzy(input, f.genes(k as usize).map_err(js_error)?)
                .map_err(js_error)?;
            let trained = front_training_starts(&llp, goal, &f.settings).map_err(js_error)?;
            (hlp, vec![trained])
        }
    };
    let case = Case::from_rule_base(&llp, goal).with_defender(defender);
    let judgement = judge(&case, &hlp, spec, seed, starts, &trained_on).map_err(js_error)?;
    to_js(&JudgementDto {
        judgement,
        start_dist: spec.name(),
        seed,
        member: front.is_some().then_some(member).flatten(),
        defender: defender.to_string(),
    })
}
