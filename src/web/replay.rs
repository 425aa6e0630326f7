//! Replays for the page (docs/FORMATS.md, "Replays"): the core's replay text, its
//! recorder and its observers as one handle, so a game the page plays in any mode is a
//! replay that `feint play --replay` plays bit for bit, and a `replay=` link replays here
//! exactly as there.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::files::WebRuleBase;
use super::{install_panic_hook, js_error, to_js};
use crate::belief::Defender;
use crate::deception::front::unpack_genes;
use crate::deception::replay::{
    defend_draw, observe, play, FrontKind, Invader, Mode, Recorder, Replay, ReplayFile,
};
use crate::deception::starts::StartText;
use crate::deception::{InputSet, InvaderHlp};
use crate::experiment::game_figure::replay_svg;
use crate::game::{Goal, Speeds};

/// A replay's header as the page reads and writes it: what to load (the rule base of
/// `speeds`, the front of `input`, `front`, `against`) and how the game starts.
#[derive(Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
struct HeaderDto {
    /// `watch`, `steer`, `hlp`, `defend` or `defend-steer`.
    mode: String,
    speeds: String,
    goal: u8,
    /// 0 the honest invader, else the input set of the evolved member.
    input: u8,
    /// `paper` or `robust` (ignored for the honest invader).
    front: String,
    member: u32,
    /// The defender the member's front was evolved against, canonical.
    against: String,
    /// The game's belief model, canonical.
    defender: String,
    /// A text form of the start (`paper`, `box:7`, `xI,yI,hI,xD,yD,hD`).
    start: String,
    seed: f64,
    /// Inputs the replay holds (0 for a header of a game to be played).
    #[serde(default)]
    steps: u32,
}

fn start_text(s: &StartText) -> String {
    match s {
        StartText::Drawn { spec, seed } => format!("{}:{seed}", spec.name()),
        StartText::Explicit(p) => p.to_array().map(|x| x.to_string()).join(","),
    }
}

fn header_dto(r: &Replay) -> HeaderDto {
    let (input, front, member, against) = match r.invader {
        Invader::NonDeceptive => (0, "paper", 0, Defender::DistanceDecrease),
        Invader::Evolved {
            input,
            front,
            member,
            against,
        } => (input.number(), front.name(), member, against),
    };
    HeaderDto {
        mode: r.mode.name().into(),
        speeds: r.speeds.name().into(),
        goal: r.goal.number(),
        input,
        front: front.into(),
        member,
        against: against.to_string(),
        defender: r.defender.to_string(),
        start: start_text(&r.start),
        seed: r.seed as f64,
        steps: r.inputs.len() as u32,
    }
}

fn header_of(d: &HeaderDto) -> Result<Replay, String> {
    let mode = Mode::ALL
        .into_iter()
        .find(|m| m.name() == d.mode)
        .ok_or_else(|| format!("unknown mode {:?}", d.mode))?;
    let invader = if d.input == 0 {
        Invader::NonDeceptive
    } else {
        Invader::Evolved {
            input: InputSet::from_number(d.input)?,
            front: match d.front.as_str() {
                "robust" => FrontKind::Robust,
                "paper" => FrontKind::Paper,
                f => return Err(format!("unknown front {f:?}: expected paper or robust")),
            },
            member: d.member,
            against: Defender::parse(&d.against)?,
        }
    };
    let seed = super::starts::seed_of(d.seed).map_err(|_| format!("bad seed {}", d.seed))?;
    let r = Replay::new(
        mode,
        Speeds::parse(&d.speeds)?,
        Goal::from_number(u32::from(d.goal))?,
        invader,
        Defender::parse(&d.defender)?,
        StartText::parse(&d.start)?,
        seed,
    );
    // Held to the decoder's rules: the header must be one a replay can carry.
    let mut probe = r.clone();
    if mode != Mode::Watch {
        probe.inputs = vec![if mode.steers() { 0 } else { 1 }];
    }
    Replay::decode(&probe.encode())?;
    Ok(r)
}

/// The header of a replay text (what to load to play it), or a sentence saying what is
/// wrong with it: the page's check of `replay=` before anything runs.
#[wasm_bindgen(js_name = checkReplay)]
pub fn check_replay(text: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    let r = Replay::decode(text).map_err(js_error)?;
    to_js(&header_dto(&r))
}

/// The replay text of a `feint-replay` file, or a sentence saying what is wrong with it.
#[wasm_bindgen(js_name = replayFileText)]
pub fn replay_file_text(json: &str) -> Result<String, JsError> {
    install_panic_hook();
    Ok(ReplayFile::parse(json).map_err(js_error)?.0.replay)
}

/// A defend game's secret for `seed`: `{goal, start}`, the true goal and its `box` start.
#[wasm_bindgen(js_name = defendDraw)]
pub fn defend_draw_js(seed: f64) -> Result<JsValue, JsError> {
    install_panic_hook();
    let (goal, start) = defend_draw(super::starts::seed_of(seed)?);
    #[derive(Serialize)]
    struct Dto {
        goal: u8,
        start: String,
    }
    to_js(&Dto {
        goal: goal.number(),
        start: start_text(&start),
    })
}

/// A game of any mode stepped from the page's inputs, or a replay played whole.
#[wasm_bindgen]
pub struct ReplayGame {
    rec: Box<Recorder>,
}

fn invader_of(r: &Replay, genes: &str) -> Result<InvaderHlp, String> {
    match r.invader {
        Invader::NonDeceptive => Ok(InvaderHlp::NonDeceptive),
        Invader::Evolved { input, .. } => InvaderHlp::fuzzy(input, unpack_genes(genes)?),
    }
}

#[wasm_bindgen]
impl ReplayGame {
    /// A game to be played: `header` as [`check_replay`] gives it, `llp` the rule base of
    /// its scenario, `genes` the named member's packed genes (ignored for the honest
    /// invader).
    #[wasm_bindgen(constructor)]
    pub fn new(llp: &WebRuleBase, header: JsValue, genes: &str) -> Result<ReplayGame, JsError> {
        install_panic_hook();
        let d: HeaderDto = serde_wasm_bindgen::from_value(header)
            .map_err(|e| js_error(format!("replay header: {e}")))?;
        let r = header_of(&d).map_err(js_error)?;
        let case = llp
            .case(u32::from(r.goal.number()))?
            .with_defender(r.defender);
        let hlp = invader_of(&r, genes).map_err(js_error)?;
        let rec = Recorder::new(&r, case, hlp).map_err(js_error)?;
        Ok(ReplayGame { rec: Box::new(rec) })
    }

    /// The replay `text` played whole (`llp` and `genes` as [`ReplayGame::new`]).
    #[wasm_bindgen(js_name = fromText)]
    pub fn from_text(llp: &WebRuleBase, text: &str, genes: &str) -> Result<ReplayGame, JsError> {
        install_panic_hook();
        let r = Replay::decode(text).map_err(js_error)?;
        let case = llp
            .case(u32::from(r.goal.number()))?
            .with_defender(r.defender);
        let hlp = invader_of(&r, genes).map_err(js_error)?;
        let rec = play(&r, case, hlp).map_err(js_error)?;
        Ok(ReplayGame { rec: Box::new(rec) })
    }

    /// One step with the person's input (a goal 1–3, or a steering level −16…16);
    /// returns the rows recorded so far, flat.
    pub fn step(&mut self, input: i32) -> Vec<f64> {
        self.rec.step(input.clamp(-128, 127) as i8);
        self.rows()
    }

    /// The rows so far, flat (the layout of `watchGame`'s trajectory).
    pub fn rows(&self) -> Vec<f64> {
        self.rec.rows().iter().flatten().copied().collect()
    }

    /// `"capture"`, `"invasion"`, `"timeout"`, or `undefined` while the game runs.
    #[wasm_bindgen(getter)]
    pub fn outcome(&self) -> Option<String> {
        self.rec.outcome().map(|o| o.name().to_string())
    }

    /// The game so far as a replay text.
    pub fn text(&self) -> String {
        self.rec.replay().encode()
    }

    /// The `feint-replay` file of the finished game (empty while it runs).
    pub fn file(&self) -> String {
        self.rec
            .result()
            .map(|res| ReplayFile::new(&self.rec.replay(), &res).to_json())
            .unwrap_or_default()
    }

    /// Each default belief model's belief (1-based) at every row, model after model
    /// (`distance-decrease`, `smoothed`, `bayes`, `guard`), flat.
    pub fn observers(&self) -> Vec<u8> {
        let models = Defender::all_default();
        observe(self.rec.rows(), self.rec.case().speeds, &models).concat()
    }

    /// The game's figure, the file `feint play --replay … --svg` writes (empty while it
    /// runs).
    pub fn svg(&self) -> String {
        self.rec
            .result()
            .map(|res| replay_svg(&self.rec.replay(), &res))
            .unwrap_or_default()
    }
}
