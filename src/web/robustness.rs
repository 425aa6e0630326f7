//! Judging an invader on starts it never saw, for the watch panel (`www/play/heldout.js`
//! through its worker, `www/play/heldout-worker.js`): the core's
//! [`crate::experiment::robustness::judge`], the function `feint robustness` calls, so the
//! page's invasion rate is the command line's bit for bit ([`WebJudge`], one per rule
//! base, which parses it and each front once); and the shipped robust front
//! of a case, checked by the core's parser. In the workers' module only: its thousand
//! games run off the main thread, on the lanes engine the page's own module leaves out.

use serde::{Deserialize, Serialize};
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
    let input = InputSet::from_number(input).map_err(js_error)?;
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

/// What [`WebJudge::judge`] judges, one object: the invader (member `member` of `front`,
/// a `feint-front` text, or without `front` the non-deceptive invader of true goal
/// `goal`), the defender (canonical `NAME[:k=v,...]`; the paper's without it) and the
/// held-out starts (`starts` of `dist` for `seed`; each one left out is
/// [`HeldOut::DEFAULT`]'s, as `feint robustness` has it).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JudgeOptions {
    goal: u32,
    #[serde(default)]
    front: Option<String>,
    #[serde(default)]
    member: Option<u32>,
    #[serde(default)]
    defender: Option<String>,
    #[serde(default)]
    starts: Option<u32>,
    #[serde(default)]
    dist: Option<String>,
    #[serde(default)]
    seed: Option<f64>,
}

/// How many parsed fronts a [`WebJudge`] keeps: a watched case has three input sets, and
/// each its paper-start and robust front.
const KEPT_FRONTS: usize = 8;

/// The held-out judgement of the invaders that one rule base drives, for the watch
/// panel's worker (`www/play/heldout-worker.js`): the `feint-llp` text is parsed once, when
/// the handle is made, and each front text once, the first time it is judged.
#[wasm_bindgen]
pub struct WebJudge {
    llp: RuleBaseFile,
    fronts: Vec<(String, FrontFile)>,
}

#[wasm_bindgen]
impl WebJudge {
    /// A judge for the rule base `llp` (a `feint-llp` text); the error says what is wrong
    /// with it.
    #[wasm_bindgen(constructor)]
    pub fn new(llp: &str) -> Result<WebJudge, JsError> {
        install_panic_hook();
        Ok(WebJudge {
            llp: RuleBaseFile::parse(llp).map_err(js_error)?,
            fronts: Vec::new(),
        })
    }

    /// The front of text `text`, parsed the first time only.
    fn front(&mut self, text: String) -> Result<&FrontFile, JsError> {
        let at = match self.fronts.iter().position(|(t, _)| *t == text) {
            Some(at) => at,
            None => {
                let f = FrontFile::parse(&text).map_err(js_error)?;
                if self.fronts.len() == KEPT_FRONTS {
                    self.fronts.remove(0);
                }
                self.fronts.push((text, f));
                self.fronts.len() - 1
            }
        };
        Ok(&self.fronts[at].1)
    }

    /// One invader judged on held-out starts, as [`JudgeOptions`] describes it (true goal
    /// 1–3). The held-out starts are checked to avoid the front's training starts.
    /// `{games, invasions, invasion_rate, ci95, mean_goal_changes,
    /// mean_terminal_distance, start_dist, seed, member, defender}` (the keys of
    /// `feint robustness --json`, with what was judged).
    pub fn judge(&mut self, options: JsValue) -> Result<JsValue, JsError> {
        let o: JudgeOptions = serde_wasm_bindgen::from_value(options)
            .map_err(|e| js_error(format!("held-out judgement: {e}")))?;
        let goal = Goal::from_number(o.goal).map_err(js_error)?;
        let defender = match &o.defender {
            Some(d) => Defender::parse(d).map_err(js_error)?,
            None => Defender::default(),
        };
        let spec = match &o.dist {
            Some(d) => StartSpec::parse(d).map_err(js_error)?,
            None => HeldOut::DEFAULT.dist,
        };
        let seed = match o.seed {
            Some(s) => seed_of(s)?,
            None => HeldOut::DEFAULT.seed,
        };
        let starts = o.starts.unwrap_or(HeldOut::DEFAULT.starts);
        HeldOut::check_starts(starts).map_err(js_error)?;
        let speeds = self.llp.speeds;
        let (hlp, trained_on) = match o.front {
            None => (InvaderHlp::NonDeceptive, Vec::new()),
            Some(text) => {
                let member = o.member;
                let f = self.front(text)?;
                if f.settings.speeds != speeds || f.settings.goal != goal {
                    return Err(js_error(format!(
                        "the front is for {} G{}, the rule base and goal for {speeds} G{goal}",
                        f.settings.speeds, f.settings.goal
                    )));
                }
                let k = member.ok_or_else(|| js_error("an evolved invader needs its member"))?;
                let input = f.settings.input;
                let hlp = InvaderHlp::fuzzy(input, f.genes(k as usize).map_err(js_error)?)
                    .map_err(js_error)?;
                let settings = f.settings.clone();
                let trained =
                    front_training_starts(&self.llp, goal, &settings).map_err(js_error)?;
                (hlp, vec![trained])
            }
        };
        let evolved = !trained_on.is_empty();
        let case = Case::from_rule_base(&self.llp, goal).with_defender(defender);
        let judgement = judge(&case, &hlp, spec, seed, starts, &trained_on).map_err(js_error)?;
        to_js(&JudgementDto {
            judgement,
            start_dist: spec.name(),
            seed,
            member: if evolved { o.member } else { None },
            defender: defender.to_string(),
        })
    }
}
