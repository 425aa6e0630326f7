//! Watch and play modes of the playground (`www/play/`): thin handles over the
//! core's deception game.
//!
//! * [`watch_game`] plays one whole game with [`crate::deception::play`] (the function
//!   `feint play --json` calls), so the trajectory the page replays is the native one bit
//!   for bit; the page only draws and scrubs it.
//! * [`select_members`] is the Table 3 selection over a case's three fronts.
//! * [`PlayGame`] is a game stepped by the visitor: steering ([`DeceptionGame::step_steer`])
//!   or being the HLP ([`DeceptionGame::step_goal`]), against the learned defender.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{install_panic_hook, js_error, to_js};
use crate::deception::front::{unpack_genes, FrontFile, Member};
use crate::deception::{play, Case, DeceptionGame, InputSet, InvaderHlp};
use crate::game::Goal;
use crate::learn::file::RuleBaseFile;

/// Values per trajectory row: `[t, xI, yI, headingI, xD, yD, headingD, invaderGoal,
/// defenderBelief]`, goals 1-based, exactly the rows of `feint play --json`.
pub const ROW_LEN: usize = 9;

/// The names of a row's columns, as the page reads them (`www/lib/core.js` builds its
/// `ROW` layout from them, so no JS file counts columns).
pub const ROW_COLUMNS: [&str; ROW_LEN] =
    ["t", "xI", "yI", "hI", "xD", "yD", "hD", "goal", "belief"];

fn case(llp_json: &str, goal: u32) -> Result<Case, JsError> {
    let llp = RuleBaseFile::parse(llp_json).map_err(js_error)?;
    let goal = Goal::from_number(goal).map_err(js_error)?;
    Ok(Case::from_rule_base(&llp, goal))
}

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
}

/// Play one whole game from the test start: `input` 0 is the non-deceptive invader,
/// 1–3 an evolved HLP over that input set with `genes` (a member's packed string of
/// `feint-front`). Returns `{outcome, steps, goalChanges, terminalDistance, objectives,
/// trajectory}`.
#[wasm_bindgen(js_name = watchGame)]
pub fn watch_game(llp_json: &str, goal: u32, input: u32, genes: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    let case = case(llp_json, goal)?;
    let hlp = invader_hlp(input, genes)?;
    let r = play(&case, &hlp, true);
    to_js(&WatchDto {
        outcome: r.outcome.name(),
        steps: r.steps,
        goal_changes: r.goal_changes,
        terminal_distance: r.terminal_distance,
        objectives: r.objectives,
        trajectory: r.trajectory.iter().flatten().copied().collect(),
    })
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

/// Parse and check a `feint-llp` rule-base file with the core's loader (an imported
/// policy): `{speeds, seed, epochs, wi, wd, codeVersion}`, or an error saying what is
/// wrong.
#[wasm_bindgen(js_name = checkRuleBase)]
pub fn check_rule_base(json: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    let f = RuleBaseFile::parse(json).map_err(js_error)?;
    to_js(&RuleBaseDto {
        speeds: f.speeds.name(),
        seed: f.seed,
        epochs: f.epochs,
        wi: f.facl.weights.wi,
        wd: f.facl.weights.wd,
        code_version: f.code_version,
    })
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct FrontDto {
    speeds: &'static str,
    goal: u8,
    input: u8,
    objectives: Vec<[f64; 2]>,
    genes: Vec<String>,
}

/// Parse and check a `feint-front` file with the core's parser: `{speeds, goal, input,
/// objectives, genes}`, or an error saying what is wrong.
#[wasm_bindgen(js_name = parseFront)]
pub fn parse_front(json: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    let f = FrontFile::parse(json).map_err(js_error)?;
    to_js(&FrontDto {
        speeds: f.settings.speeds.name(),
        goal: f.settings.goal.number(),
        input: f.settings.input,
        objectives: f.members.iter().map(|m| m.objectives).collect(),
        genes: f.members.iter().map(|m| m.genes.clone()).collect(),
    })
}

/// The paper's Table 3 selection ([`crate::experiment::select::select_members`]) over the
/// three fronts of one (speeds, goal) case, given as `feint-front` texts for input sets
/// 1, 2, 3: the selected member index of each.
#[wasm_bindgen(js_name = selectMembers)]
pub fn select_members(front1: &str, front2: &str, front3: &str) -> Result<Vec<u32>, JsError> {
    install_panic_hook();
    let fronts: Vec<Vec<Member>> = [front1, front2, front3]
        .iter()
        .map(|t| FrontFile::parse(t).map(|f| f.members))
        .collect::<Result<_, _>>()
        .map_err(js_error)?;
    let refs: Vec<&[Member]> = fronts.iter().map(Vec::as_slice).collect();
    Ok(crate::experiment::select::select_members(&refs)
        .into_iter()
        .map(|k| k as u32)
        .collect())
}

/// A game the visitor plays as the invader against the learned defender (with its belief).
#[wasm_bindgen]
pub struct PlayGame {
    case: Box<Case>,
    dg: DeceptionGame,
}

#[wasm_bindgen]
impl PlayGame {
    /// `llp_json` is the scenario's `feint-llp` file, `goal` the (secret) true goal 1–3.
    #[wasm_bindgen(constructor)]
    pub fn new(llp_json: &str, goal: u32) -> Result<PlayGame, JsError> {
        install_panic_hook();
        let case = Box::new(case(llp_json, goal)?);
        let dg = DeceptionGame::new(&case);
        Ok(PlayGame { case, dg })
    }

    /// The current row ([`ROW_LEN`] values, as in [`watch_game`]).
    pub fn row(&self) -> Vec<f64> {
        self.dg.row().to_vec()
    }

    /// One step heading for goal `goal` (1–3) with the invader's LLP: being the HLP.
    /// Returns the row after it.
    #[wasm_bindgen(js_name = stepGoal)]
    pub fn step_goal(&mut self, goal: u32) -> Vec<f64> {
        let choice = goal.clamp(1, 3) as usize - 1;
        self.dg.step_goal(&self.case, choice);
        self.row()
    }

    /// One step with the steering angle `steer` (radians, clipped by the game): driving.
    #[wasm_bindgen(js_name = stepSteer)]
    pub fn step_steer(&mut self, steer: f64) -> Vec<f64> {
        let steer = if steer.is_finite() { steer } else { 0.0 };
        self.dg.step_steer(&self.case, steer);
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
/// `{state: {mode, speeds, goal, input, member, tier, seed, hide}, notices: [sentence]}`.
#[wasm_bindgen(js_name = parseViewState)]
pub fn parse_view_state(hash: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    to_js(&crate::viewstate::parse(hash))
}

/// The hash of a view (`{mode, speeds, goal, input, member, tier, seed, hide}`), as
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
    pub fn new(llp_json: &str, goal: u32, input: u32, genes: &str) -> Result<RuleView, JsError> {
        install_panic_hook();
        let case = Box::new(case(llp_json, goal)?);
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
