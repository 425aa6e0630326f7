//! Watch and play modes of the playground (`www/play/`): thin handles over the
//! core's deception game.
//!
//! * [`watch_game`] plays one whole game with [`crate::deception::play`] (the function
//!   `feint play --json` calls), so the trajectory the page replays is the native one bit
//!   for bit; the page only draws and scrubs it.
//! * [`PlayGame`] is a game stepped from the page: by the visitor, steering
//!   ([`DeceptionGame::step_steer`]) or being the HLP ([`DeceptionGame::step_goal`]),
//!   against the learned defender, and by the page's own field at the top, whose invader
//!   heads for its true goal (with the greedy baselines when no rule base could load).
//! * The rule base and the fronts come parsed, as handles ([`super::files`]).

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::files::WebRuleBase;
use super::starts::poses_of;
use super::{install_panic_hook, js_error, to_js};
use crate::deception::front::unpack_genes;
use crate::deception::starts::Poses;
use crate::deception::{play_from, Case, DeceptionGame, Greedy, InputSet, InvaderHlp};
use crate::game::{Goal, Speeds};

/// Values per trajectory row: `[t, xI, yI, headingI, xD, yD, headingD, invaderGoal,
/// defenderBelief]`, goals 1-based, exactly the rows of `feint play --json`.
pub const ROW_LEN: usize = 9;

/// The names of a row's columns, as the page reads them (`www/lib/core.js` builds its
/// `ROW` layout from them, so no JS file counts columns).
pub const ROW_COLUMNS: [&str; ROW_LEN] =
    ["t", "xI", "yI", "hI", "xD", "yD", "hD", "goal", "belief"];

/// The invader of the page's `input` convention: 0 non-deceptive, 1–3 an HLP over that
/// input set with `genes` packed as in `feint-front`.
fn invader_hlp(input: u32, genes: &str) -> Result<InvaderHlp, JsError> {
    if input == 0 {
        return Ok(InvaderHlp::NonDeceptive);
    }
    let set = u8::try_from(input)
        .map_err(|_| js_error(format!("input set must be 1, 2 or 3, got {input}")))
        .and_then(|n| InputSet::from_number(n).map_err(js_error))?;
    let genes = unpack_genes(genes).map_err(js_error)?;
    InvaderHlp::fuzzy(set, genes).map_err(js_error)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct WatchDto {
    outcome: &'static str,
    steps: u32,
    goal_changes: u32,
    terminal_distance: f64,
    objectives: [f64; 2],
    /// Flat rows of [`ROW_LEN`] values; the last row is the terminal state.
    trajectory: Vec<f64>,
    /// The defender in its canonical form.
    defender: String,
    /// The defender's posterior at each row, flat (one value per goal and row), for a
    /// belief model that keeps one; else empty.
    posterior: Vec<f64>,
}

/// Play one whole game from the test start: `input` 0 is the non-deceptive invader,
/// 1–3 an evolved HLP over that input set with `genes` (a member's packed string of
/// `feint-front`), against `defender` (`NAME[:k=v,...]`; the paper's when absent).
/// Returns `{outcome, steps, goalChanges, terminalDistance, objectives, trajectory,
/// defender, posterior}`: what `feint play --defender … --json` prints.
#[wasm_bindgen(js_name = watchGame)]
pub fn watch_game(
    llp: &WebRuleBase,
    goal: u32,
    input: u32,
    genes: &str,
    defender: Option<String>,
) -> Result<JsValue, JsError> {
    watch_game_from(
        llp,
        goal,
        input,
        genes,
        &Poses::paper().to_array(),
        defender,
    )
}

/// [`watch_game`] from the start `start`, `[xI, yI, hI, xD, yD, hD]`
/// (`drawStart`, `resolveStart`): the game `feint play --start xI,yI,hI,xD,yD,hD
/// --defender …` plays.
#[wasm_bindgen(js_name = watchGameFrom)]
pub fn watch_game_from(
    llp: &WebRuleBase,
    goal: u32,
    input: u32,
    genes: &str,
    start: &[f64],
    defender: Option<String>,
) -> Result<JsValue, JsError> {
    install_panic_hook();
    let case = llp.case_against(goal, defender)?;
    let hlp = invader_hlp(input, genes)?;
    let start = poses_of(start)?.start(case.true_goal);
    let r = play_from(&case, &start, &hlp, true);
    to_js(&WatchDto {
        outcome: r.outcome.name(),
        steps: r.steps,
        goal_changes: r.goal_changes,
        terminal_distance: r.terminal_distance,
        objectives: r.objectives,
        trajectory: r.trajectory.iter().flatten().copied().collect(),
        defender: case.defender.to_string(),
        posterior: r.posterior.iter().flatten().copied().collect(),
    })
}

/// The two kinds of case a [`PlayGame`] steps: the trained LLPs, or the greedy baselines.
enum Cars {
    Trained(Box<Case>),
    Greedy(Case<Greedy>),
}

/// A deception game stepped from the page, one step per call, against the defender with
/// its belief: the visitor's game in the play modes and the page's own field.
#[wasm_bindgen]
pub struct PlayGame {
    cars: Cars,
    dg: DeceptionGame,
}

#[wasm_bindgen]
impl PlayGame {
    /// A game of the trained LLPs of `llp`, with the (secret) true goal `goal`, 1–3,
    /// against `defender` (`NAME[:k=v,...]`; the paper's when absent).
    #[wasm_bindgen(constructor)]
    pub fn new(
        llp: &WebRuleBase,
        goal: u32,
        defender: Option<String>,
    ) -> Result<PlayGame, JsError> {
        install_panic_hook();
        let case = Box::new(llp.case_against(goal, defender)?);
        let dg = DeceptionGame::new(&*case);
        Ok(PlayGame {
            cars: Cars::Trained(case),
            dg,
        })
    }

    /// [`PlayGame::new`] from the start `start`, `[xI, yI, hI, xD, yD, hD]`.
    #[wasm_bindgen(js_name = fromStart)]
    pub fn from_start(
        llp: &WebRuleBase,
        goal: u32,
        start: &[f64],
        defender: Option<String>,
    ) -> Result<PlayGame, JsError> {
        install_panic_hook();
        let case = Box::new(llp.case_against(goal, defender)?);
        let start = poses_of(start)?.start(case.true_goal);
        let dg = DeceptionGame::from_start(&*case, &start);
        Ok(PlayGame {
            cars: Cars::Trained(case),
            dg,
        })
    }

    /// A game of the greedy baselines (`speeds` `equal`, `superior-invader` or
    /// `superior-defender`; `goal` 1–3): what the page plays without a rule base.
    pub fn baseline(speeds: &str, goal: u32) -> Result<PlayGame, JsError> {
        install_panic_hook();
        let speeds = Speeds::parse(speeds).map_err(js_error)?;
        let goal = Goal::from_number(goal).map_err(js_error)?;
        let case = Case::greedy(speeds, goal);
        let dg = DeceptionGame::new(&case);
        Ok(PlayGame {
            cars: Cars::Greedy(case),
            dg,
        })
    }

    /// The current row ([`ROW_LEN`] values, as in [`watch_game`]).
    pub fn row(&self) -> Vec<f64> {
        self.dg.row().to_vec()
    }

    /// The defender's posterior over the goals now, for a belief model that keeps one
    /// (`bayes`); else empty.
    pub fn posterior(&self) -> Vec<f64> {
        self.dg
            .belief()
            .posterior()
            .map(<[f64]>::to_vec)
            .unwrap_or_default()
    }

    /// One step heading for goal `goal` (1–3) with the invader's LLP: being the HLP.
    /// Returns the row after it.
    #[wasm_bindgen(js_name = stepGoal)]
    pub fn step_goal(&mut self, goal: u32) -> Vec<f64> {
        let choice = goal.clamp(1, 3) as usize - 1;
        match &self.cars {
            Cars::Trained(case) => self.dg.step_goal(&**case, choice),
            Cars::Greedy(case) => self.dg.step_goal(case, choice),
        };
        self.row()
    }

    /// One step with the steering angle `steer` (radians, clipped by the game): driving.
    #[wasm_bindgen(js_name = stepSteer)]
    pub fn step_steer(&mut self, steer: f64) -> Vec<f64> {
        let steer = if steer.is_finite() { steer } else { 0.0 };
        match &self.cars {
            Cars::Trained(case) => self.dg.step_steer(&**case, steer),
            Cars::Greedy(case) => self.dg.step_steer(case, steer),
        };
        self.row()
    }

    /// `"capture"`, `"invasion"`, `"timeout"`, or `undefined` while the game runs.
    #[wasm_bindgen(getter)]
    pub fn outcome(&self) -> Option<String> {
        self.dg.game.outcome.map(|o| o.name().to_string())
    }

    /// `m` so far.
    #[wasm_bindgen(getter, js_name = goalChanges)]
    pub fn goal_changes(&self) -> u32 {
        self.dg.goal_changes
    }

    /// Invader–defender distance now.
    #[wasm_bindgen(getter)]
    pub fn distance(&self) -> f64 {
        self.dg.game.d_id()
    }

    /// `[m, 1/d]` (or the penalty) once the game is over, else empty.
    pub fn objectives(&self) -> Vec<f64> {
        self.dg.objectives().map(|o| o.to_vec()).unwrap_or_default()
    }
}

/// Parse the URL hash into the panel's view (`crate::viewstate::parse`, total):
/// `{state: {mode, speeds, goal, input, member, tier, seed, defender, hide, show},
/// notices: [sentence]}`.
#[wasm_bindgen(js_name = parseViewState)]
pub fn parse_view_state(hash: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&crate::viewstate::parse(hash))
}

/// The hash of a view (`{mode, speeds, goal, input, member, tier, seed, defender, hide,
/// show}`), as
/// `crate::viewstate::ViewState::to_hash` writes it; an invalid view is an error.
#[wasm_bindgen(js_name = viewStateHash)]
pub fn view_state_hash(state: JsValue) -> Result<String, JsError> {
    install_panic_hook();
    let st: crate::viewstate::ViewState =
        serde_wasm_bindgen::from_value(state).map_err(|e| js_error(format!("view state: {e}")))?;
    if !st.is_valid() {
        return Err(js_error(format!("view state: not a valid view: {st:?}")));
    }
    Ok(st.to_hash())
}

#[derive(Serialize)]
struct ViewInfoDto {
    /// Every key a link accepts besides `v=` ([`crate::viewstate::KEYS`]).
    keys: [&'static str; crate::viewstate::KEYS.len()],
    /// The chapters of the guided explanation (`learn=1` … `learn=chapters`).
    chapters: u8,
    /// The version the page reads and writes (`v=`).
    version: u32,
}

/// The view state's shape for the page: `{keys, chapters, version}`. The page's view
/// table binds exactly these keys, and its chapter list has this many chapters.
#[wasm_bindgen(js_name = viewInfo)]
pub fn view_info() -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&ViewInfoDto {
        keys: crate::viewstate::KEYS,
        chapters: crate::viewstate::CHAPTERS,
        version: crate::viewstate::VERSION,
    })
}

/// The optimal-strategy overlay (docs/MODEL.md, "Optimal strategy") from the current positions, for the page:
/// `[invaderWins (0/1), captureX, captureY (NaN when the invader wins), pieces,
/// n_1, x, y, x, y, … (n_1 points), n_2, …]`, the dominance boundary clipped to the field.
#[wasm_bindgen(js_name = optimalOverlay)]
pub fn optimal_overlay(
    speeds: &str,
    ix: f64,
    iy: f64,
    dx: f64,
    dy: f64,
    gx: f64,
    gy: f64,
) -> Result<Vec<f64>, JsError> {
    use crate::game::{Point, Speeds, CAPTURE_RADIUS};
    let s = Speeds::parse(speeds).map_err(js_error)?;
    let (vi, vd) = s.values();
    let sol = crate::optimal::solve(
        Point::new(ix, iy),
        Point::new(dx, dy),
        vi,
        vd,
        CAPTURE_RADIUS,
        Point::new(gx, gy),
    )
    .map_err(js_error)?;
    let mut out = vec![if sol.invader_wins { 1.0 } else { 0.0 }];
    match sol.capture_point {
        Some(p) => out.extend([p.x, p.y]),
        None => out.extend([f64::NAN, f64::NAN]),
    }
    let pieces = sol.boundary.clipped_to_field(96);
    out.push(pieces.len() as f64);
    for piece in pieces {
        out.push(piece.len() as f64);
        for p in piece {
            out.extend([p.x, p.y]);
        }
    }
    Ok(out)
}

/// The "rules firing" overlay: one case and invader (non-deceptive, or an HLP's genes)
/// parsed once, explained at any row of its game with
/// [`crate::deception::explain::explain`].
#[wasm_bindgen]
pub struct RuleView {
    case: Box<Case>,
    hlp: InvaderHlp,
}

#[wasm_bindgen]
impl RuleView {
    /// `input` 0 is the non-deceptive invader (genes ignored), 1–3 an HLP over that input
    /// set with `genes` packed as in `feint-front`.
    #[wasm_bindgen(constructor)]
    pub fn new(llp: &WebRuleBase, goal: u32, input: u32, genes: &str) -> Result<RuleView, JsError> {
        install_panic_hook();
        let case = Box::new(llp.case(goal)?);
        let hlp = invader_hlp(input, genes)?;
        Ok(RuleView { case, hlp })
    }

    /// Every consequent of controller `which` (0 the invader's LLP, 1 the defender's,
    /// 2 the HLP's genes; empty when there is no HLP), for the heat map.
    pub fn table(&self, which: u32) -> Vec<f64> {
        match (which, &self.hlp) {
            (0, _) => self.case.invader_llp.weights.clone(),
            (1, _) => self.case.defender_llp.weights.clone(),
            (2, InvaderHlp::Fuzzy { genes, .. }) => genes.iter().map(|&g| g as f64).collect(),
            _ => Vec::new(),
        }
    }

    /// The controllers at `row` (a trajectory row of [`ROW_LEN`] values), flat: for the
    /// invader's LLP, the defender's LLP and (when there is one) the HLP in turn,
    /// `[x1, x2, x3, x4, output, n, rule_1, phi_1, w_1, …, rule_n, phi_n, w_n]`. The
    /// outputs are the unclipped steering angles and the HLP's value in `[1, 3]`.
    pub fn at(&self, row: &[f64]) -> Result<Vec<f64>, JsError> {
        let row: crate::deception::TrajectoryRow = row
            .try_into()
            .map_err(|_| js_error(format!("a row has {ROW_LEN} values, got {}", row.len())))?;
        let e = crate::deception::explain::explain(&self.case, &self.hlp, &row);
        let mut out = Vec::with_capacity(3 * (6 + 48));
        for c in [Some(&e.invader_llp), Some(&e.defender_llp), e.hlp.as_ref()]
            .into_iter()
            .flatten()
        {
            out.extend(c.inputs);
            out.push(c.output);
            out.push(c.firing.len as f64);
            for j in 0..c.firing.len {
                out.extend([c.firing.rules[j] as f64, c.firing.phi[j], c.consequents[j]]);
            }
        }
        Ok(out)
    }
}
