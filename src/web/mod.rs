//! The wasm-bindgen boundary, and nothing else: opaque handles that own core values, small
//! DTOs for JS, and one `Float64Array` per animation frame.
//!
//! Architecture Invariant: this is the only module that names wasm-bindgen, js-sys,
//! web-sys or serde-wasm-bindgen, and it is compiled only for wasm32. The core never
//! imports it; everything here is a thin newtype or a conversion.
//!
//! JS side: `www/main.js` (wiring) and `www/draw.js` (rendering) consume these exports;
//! the frame layout [`FRAME_LEN`] is shared with them and commented on both sides.

// Evolve and train in the browser (www/evolve/), in the workers' module only.
#[cfg(feature = "lab")]
pub mod evolve;
#[cfg(feature = "lab")]
pub mod train;
// The watch and play panel (www/play/).
pub mod play;
mod rules;
// The saved evolve run's record, checked before the page uses it (www/evolve/saved.js).
mod saved;

use std::sync::Once;

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::belief::{Belief, Defender, DistanceDecrease, Scene};
use crate::deception::{Case, DeceptionGame};
use crate::game::{
    Game, Goal, Speeds, Start, CAPTURE_RADIUS, DT, FIELD, GOAL_RADIUS, MAX_STEER, MAX_STEPS,
    WHEELBASE,
};
use crate::learn::file::RuleBaseFile;
use crate::policy::{GreedyDefender, GreedyInvader, Steer};

/// Values per step in the buffers [`WebGame::advance`] and [`WebGame::frame`] return:
/// `[xI, yI, headingI, xD, yD, headingD, invaderGoal, defenderBelief]`, goals 1-based.
/// `www/draw.js` (`FRAME_LEN`) reads this layout.
pub const FRAME_LEN: usize = 8;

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

/// Who drives the cars.
#[derive(Clone, Debug)]
enum Driver {
    /// The greedy baselines, with the defender's belief (eq. 13) kept for drawing.
    Baseline {
        game: Game,
        belief: DistanceDecrease,
        believed: usize,
    },
    /// Trained LLPs through the core's step-wise deception game, so that a game here is
    /// the native `feint play` game bit for bit.
    Trained {
        case: Box<Case>,
        dg: Box<DeceptionGame>,
    },
}

/// What the page says about the policies in use (`#policy-note`).
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct PoliciesDto {
    /// `false` while the greedy baselines drive.
    trained: bool,
    /// Where the controllers come from, in a few words.
    source: String,
    invader: String,
    defender: String,
    belief: String,
}

impl PoliciesDto {
    fn baseline() -> PoliciesDto {
        PoliciesDto {
            trained: false,
            source: "the greedy baselines".into(),
            invader: "greedy baseline: steers straight at its goal".into(),
            defender: "greedy baseline: steers straight at the invader".into(),
            belief: "eq. 13: the goal the invader's distance shrank most toward".into(),
        }
    }
}

/// A game of guarding several territories from the paper's test start, stepped in wasm.
///
/// The invader heads for its true goal (no deception yet); the defender keeps the belief
/// of eq. 13. Both cars are driven by the greedy baselines until a trained rule base is
/// loaded with [`WebGame::load_rule_base`].
#[wasm_bindgen]
pub struct WebGame {
    start: Start,
    driver: Driver,
    policies: PoliciesDto,
}

#[wasm_bindgen]
impl WebGame {
    /// `speeds` is `equal`, `superior-invader` or `superior-defender`; `goal` is the true
    /// goal, 1, 2 or 3 as in the paper.
    #[wasm_bindgen(constructor)]
    pub fn new(speeds: &str, goal: u32) -> Result<WebGame, JsError> {
        install_panic_hook();
        let speeds = Speeds::parse(speeds).map_err(|e| js_error(format!("WebGame: {e}")))?;
        let goal = Goal::from_number(goal).map_err(|e| js_error(format!("WebGame: {e}")))?;
        let start = Start::test(goal.index());
        let mut g = WebGame {
            driver: Driver::Baseline {
                game: Game::new(speeds, &start),
                belief: DistanceDecrease::default(),
                believed: 0,
            },
            start,
            policies: PoliciesDto::baseline(),
        };
        g.reset();
        Ok(g)
    }

    /// Back to the start, same scenario, goal and policies.
    pub fn reset(&mut self) {
        match &mut self.driver {
            Driver::Baseline {
                game,
                belief,
                believed,
            } => {
                game.reset(&self.start, self.start.true_goal, 0);
                *believed = belief.reset(&Scene::new(
                    game.invader.pos,
                    game.defender.pos,
                    &game.goals,
                ));
            }
            Driver::Trained { case, dg } => **dg = DeceptionGame::new(case),
        }
    }

    /// Take up to `max_steps` steps (fewer if the game ends) and return the state after
    /// each, [`FRAME_LEN`] values per step; empty once the game is over.
    pub fn advance(&mut self, max_steps: u32) -> Vec<f64> {
        let mut out = Vec::with_capacity(max_steps.min(MAX_STEPS) as usize * FRAME_LEN);
        for _ in 0..max_steps {
            if self.game().is_over() {
                break;
            }
            self.step_once();
            self.push_frame(&mut out);
        }
        out
    }

    /// The current state, [`FRAME_LEN`] values.
    pub fn frame(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(FRAME_LEN);
        self.push_frame(&mut out);
        out
    }

    /// Goal centres, flat `[x1, y1, x2, y2, x3, y3]`.
    pub fn goals(&self) -> Vec<f64> {
        self.game().goals.iter().flat_map(|g| [g.x, g.y]).collect()
    }

    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> u32 {
        self.game().steps
    }

    /// Game time in seconds.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.game().time()
    }

    /// `"capture"`, `"invasion"`, `"timeout"`, or `undefined` while the game runs.
    #[wasm_bindgen(getter)]
    pub fn outcome(&self) -> Option<String> {
        self.game().outcome.map(|o| o.name().to_string())
    }

    /// Invader–defender distance now.
    #[wasm_bindgen(getter)]
    pub fn distance(&self) -> f64 {
        self.game().d_id()
    }

    /// The true goal, 1-based.
    #[wasm_bindgen(getter, js_name = trueGoal)]
    pub fn true_goal(&self) -> u32 {
        self.game().true_goal as u32 + 1
    }

    #[wasm_bindgen(getter)]
    pub fn speeds(&self) -> String {
        self.game().speeds.name().to_string()
    }

    /// `{ trained, source, invader, defender, belief }`: what drives the cars, for the
    /// page to say.
    pub fn policies(&self) -> Result<JsValue, JsError> {
        to_js(&self.policies)
    }

    /// Drive both cars with the trained LLPs of a `feint-llp` rule-base file (the format
    /// belongs to `learn::file`); the file must be for this game's speed scenario. The
    /// game restarts. On error nothing changes and the message says what is wrong.
    #[wasm_bindgen(js_name = loadRuleBase)]
    pub fn load_rule_base(&mut self, json: &str) -> Result<(), JsError> {
        let file = RuleBaseFile::parse(json).map_err(js_error)?;
        let speeds = self.game().speeds;
        if file.speeds != speeds {
            return Err(js_error(format!(
                "rule-base file: trained for {} speeds, but this game is {}",
                file.speeds, speeds
            )));
        }
        let (invader_llp, defender_llp) = file.controllers();
        let case = Box::new(Case {
            speeds,
            true_goal: self.start.true_goal,
            invader_llp,
            defender_llp,
            defender: Defender::default(),
        });
        self.driver = Driver::Trained {
            dg: Box::new(DeceptionGame::new(&case)),
            case,
        };
        let source = format!(
            "FACL-trained LLPs ({} epochs, seed {}, W_I = {}, W_D = {})",
            file.epochs, file.seed, file.facl.weights.wi, file.facl.weights.wd
        );
        self.policies = PoliciesDto {
            trained: true,
            source,
            invader: "trained LLP heading for its true goal (no deception)".into(),
            defender: "trained LLP steering by its belief".into(),
            ..PoliciesDto::baseline()
        };
        self.reset();
        Ok(())
    }
}

impl WebGame {
    fn game(&self) -> &Game {
        match &self.driver {
            Driver::Baseline { game, .. } => game,
            Driver::Trained { dg, .. } => &dg.game,
        }
    }

    /// The defender's current belief (0-based).
    fn believed(&self) -> usize {
        match &self.driver {
            Driver::Baseline { believed, .. } => *believed,
            Driver::Trained { dg, .. } => dg.belief_goal,
        }
    }

    /// One step: the invader heads for its true goal, the defender's LLP uses its belief.
    fn step_once(&mut self) {
        match &mut self.driver {
            Driver::Baseline {
                game,
                belief,
                believed,
            } => {
                let obs = game.observe(game.true_goal, *believed);
                let ui = GreedyInvader.steer(&obs.invader);
                let ud = GreedyDefender { toward_goal: false }.steer(&obs.defender);
                if game.advance(ui, ud).is_none() {
                    *believed = belief.update(&Scene::new(
                        game.invader.pos,
                        game.defender.pos,
                        &game.goals,
                    ));
                }
            }
            Driver::Trained { case, dg } => {
                dg.step_goal(case, case.true_goal);
            }
        }
    }

    fn push_frame(&self, out: &mut Vec<f64>) {
        let g = self.game();
        let (i, d) = (&g.invader, &g.defender);
        out.extend_from_slice(&[
            i.pos.x,
            i.pos.y,
            i.heading,
            d.pos.x,
            d.pos.y,
            d.heading,
            (g.true_goal + 1) as f64,
            (self.believed() + 1) as f64,
        ]);
    }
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
struct FieldDto {
    size: f64,
    dt: f64,
    goal_radius: f64,
    capture_radius: f64,
    max_steps: u32,
    max_steer: f64,
    wheelbase: f64,
    frame_len: usize,
    /// The columns of a trajectory row ([`play::ROW_COLUMNS`]), in order.
    row: [&'static str; play::ROW_LEN],
    /// Genes per HLP chromosome (its rule count): the rows the evolve workers slice.
    genes: usize,
    /// The test goals, `[[x, y], ...]`.
    goals: Vec<[f64; 2]>,
    speed_scenarios: Vec<SpeedsDto>,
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
        frame_len: FRAME_LEN,
        row: play::ROW_COLUMNS,
        genes: crate::deception::HLP_RULES,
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
