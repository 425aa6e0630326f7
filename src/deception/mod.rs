//! The deceptive invader: its higher-level policy (HLP) and the deception game (docs/MODEL.md, "Higher-level policy" and "Evolving the HLP").
//!
//! The HLP is a 2401-rule zero-order Takagi–Sugeno system (4 inputs, K = 7) whose
//! consequents are goal numbers in `{1, 2, 3}`; its weighted output in `[1, 3]` maps to a
//! goal by thirds. At every step it picks the goal the invader *pretends* to head for; the
//! invader's LLP steers toward that goal, the defender's belief (eq. 13) picks the goal its
//! LLP defends. One deterministic game from the test start is one evaluation of the
//! deception problem.
//!
//! ## Code map
//! - this file: the HLP's input sets, [`Case::from_rule_base`], [`DeceptionGame`] and
//!   [`play`];
//! - [`settings`]: an evolve run's settings and every rule they obey;
//! - [`starts`]: the start distributions (`paper`, `box`, `field`, the filter `hard`),
//!   their seeded streams and the text forms of a start;
//! - [`problem`]: the NSGA-II problem over one or many starts, its objectives (the
//!   paper's, the robust ones) and hypervolumes;
//! - [`front`]: the `feint-front` format;
//! - [`lanes`]: the optimiser's 8-games-at-once engine (jobs of chromosome × start;
//!   `Rows`, the chromosomes a call plays and where); `lanes/math.rs` computes libm's
//!   `atan2` and `sincos` per lane with the same bits, `lanes/simd128.rs` is its
//!   WebAssembly build for the workers' module;
//! - [`explain`]: the rules firing at one instant;
//! - [`replay`]: replays (the `R1_…` text, the `feint-replay` file, [`replay::Recorder`]
//!   stepping any mode, the belief models observing any game).

pub mod explain;
pub mod front;
pub mod lanes;
pub mod problem;
pub mod replay;
pub mod settings;
pub mod starts;

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::belief::{Belief, Defender, Model, Scene};
use crate::fuzzy::{ConstGrid4, Grid};
use crate::game::{
    bearing, dist, Distances, Game, Goal, Outcome, Point, Speeds, Start, FIELD, MAX_DIST,
};
use crate::learn::file::RuleBaseFile;
use crate::policy::{FuzzyController, GreedyDefender, GreedyInvader, Steer};

/// Triangles per HLP input (docs/MODEL.md, "Fuzzy inference": K = 7).
pub const HLP_K: u32 = 7;
/// Number of HLP rules, the chromosome length.
pub const HLP_RULES: usize = 2401;
/// The penalty objectives after a capture or a timeout (docs/MODEL.md, "Evolving the HLP").
pub const PENALTY: f64 = 1000.0;

/// The three HLP input sets, all about the true goal (docs/MODEL.md, "Higher-level policy").
/// Files, links and the command line write one as its number, 1, 2 or 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "u8", into = "u8")]
pub enum InputSet {
    /// `[X_IG, Y_IG, X_ID, Y_ID]`, offsets goal − invader and defender − invader.
    One,
    /// `[X_IG, Y_IG, LOS_ID, d_ID]`, the world-frame bearing to the defender and its distance.
    Two,
    /// `[X_IG, Y_IG, d_ID, heading_D]`.
    Three,
}

impl TryFrom<u8> for InputSet {
    type Error = String;
    fn try_from(n: u8) -> Result<InputSet, String> {
        InputSet::from_number(n)
    }
}

impl From<InputSet> for u8 {
    fn from(i: InputSet) -> u8 {
        i.number()
    }
}

impl std::fmt::Display for InputSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.number())
    }
}

impl InputSet {
    pub const ALL: [InputSet; 3] = [InputSet::One, InputSet::Two, InputSet::Three];

    /// 1, 2 or 3.
    pub const fn number(self) -> u8 {
        match self {
            InputSet::One => 1,
            InputSet::Two => 2,
            InputSet::Three => 3,
        }
    }

    pub fn from_number(n: impl Into<u32>) -> Result<InputSet, String> {
        let n: u32 = n.into();
        match n {
            1 => Ok(InputSet::One),
            2 => Ok(InputSet::Two),
            3 => Ok(InputSet::Three),
            _ => Err(InputSet::refusal(n)),
        }
    }

    /// The one parser of an input set's text (`1`, `2` or `3`), for the command line.
    pub fn parse(s: &str) -> Result<InputSet, String> {
        match s.trim().parse::<u8>() {
            Ok(n) => InputSet::from_number(n),
            Err(_) => Err(InputSet::refusal(format!("{s:?}"))),
        }
    }

    fn refusal(got: impl std::fmt::Display) -> String {
        format!("input set must be 1, 2 or 3, got {got}")
    }

    /// The index of the set in [`InputSet::ALL`].
    pub const fn index(self) -> usize {
        self.number() as usize - 1
    }

    /// Each input's range.
    pub const fn ranges(self) -> [(f64, f64); 4] {
        let off = (-FIELD, FIELD);
        let ang = (-PI, PI);
        let d = (0.0, MAX_DIST);
        match self {
            InputSet::One => [off, off, off, off],
            InputSet::Two => [off, off, ang, d],
            InputSet::Three => [off, off, d, ang],
        }
    }

    /// The HLP's input partition for this set.
    pub fn grid(self) -> Grid {
        const GRIDS: [ConstGrid4; 3] = [
            ConstGrid4::uniform(InputSet::One.ranges(), HLP_K),
            ConstGrid4::uniform(InputSet::Two.ranges(), HLP_K),
            ConstGrid4::uniform(InputSet::Three.ranges(), HLP_K),
        ];
        Grid::of(GRIDS[self.index()])
    }

    /// The inputs in the state of `g` with respect to its true goal.
    #[inline]
    pub fn features(self, g: &Game) -> [f64; 4] {
        let i = &g.invader.pos;
        let d = &g.defender.pos;
        let goal = &g.goals[g.true_goal];
        let (xg, yg) = (goal.x - i.x, goal.y - i.y);
        match self {
            InputSet::One => [xg, yg, d.x - i.x, d.y - i.y],
            InputSet::Two => [xg, yg, bearing(i, d), dist(i, d)],
            InputSet::Three => [xg, yg, dist(i, d), g.defender.heading],
        }
    }
}

/// Map the HLP's weighted output in `[1, 3]` to a goal (0-based) by thirds (docs/MODEL.md, "Fuzzy inference").
#[inline]
pub fn goal_from_output(u: f64) -> usize {
    if u < 5.0 / 3.0 {
        0
    } else if u < 7.0 / 3.0 {
        1
    } else {
        2
    }
}

/// The invader's higher-level policy: which goal to pretend to go to.
#[derive(Clone, Debug, PartialEq)]
pub enum InvaderHlp {
    /// Always the true goal.
    NonDeceptive,
    /// An evolved fuzzy HLP: genes in `{1, 2, 3}`, one per rule.
    Fuzzy {
        input: InputSet,
        grid: Box<Grid>,
        genes: Vec<u8>,
    },
}

impl InvaderHlp {
    /// A fuzzy HLP; the genes must be 2401 values in `{1, 2, 3}`.
    pub fn fuzzy(input: InputSet, genes: Vec<u8>) -> Result<Self, String> {
        if genes.len() != HLP_RULES {
            return Err(format!(
                "HLP: expected {HLP_RULES} genes, got {}",
                genes.len()
            ));
        }
        if let Some((i, g)) = genes
            .iter()
            .enumerate()
            .find(|(_, &g)| !(1..=3).contains(&g))
        {
            return Err(format!("HLP: gene {i} is {g}, genes must be 1, 2 or 3"));
        }
        Ok(InvaderHlp::Fuzzy {
            input,
            grid: Box::new(input.grid()),
            genes,
        })
    }

    /// The goal (0-based) in the state of `g`.
    #[inline]
    pub fn choose(&self, g: &Game) -> usize {
        match self {
            InvaderHlp::NonDeceptive => g.true_goal,
            InvaderHlp::Fuzzy { input, grid, genes } => choose_fuzzy(*input, grid, genes, g),
        }
    }
}

/// Everything fixed in one case of the deception problem: speed scenario, true goal and
/// how each car steers toward the goal its observation names. That is both trained LLPs
/// (the paper's, and the default); a `Case<Greedy>` ([`Case::greedy`]) steers with the
/// greedy baselines instead, for a page without its trained rule bases. The game is the
/// same either way ([`DeceptionGame`] is generic over the [`Steer`]).
#[derive(Clone, Debug)]
pub struct Case<S = FuzzyController> {
    pub speeds: Speeds,
    /// The true goal, 0-based.
    pub true_goal: usize,
    pub invader_llp: S,
    pub defender_llp: S,
    /// The defender's belief model (docs/MODEL.md, "Defenders").
    pub defender: Defender,
}

/// The greedy baselines of [`crate::policy`] as one [`Steer`] type, so that a [`Case`]
/// can hold them where the trained LLPs go.
#[derive(Clone, Copy, Debug)]
pub enum Greedy {
    /// Straight at the goal it heads for.
    Invader(GreedyInvader),
    /// Straight at the invader (or at its believed goal).
    Defender(GreedyDefender),
}

impl Steer for Greedy {
    #[inline]
    fn steer(&self, features: &[f64; 4]) -> f64 {
        match self {
            Greedy::Invader(g) => g.steer(features),
            Greedy::Defender(g) => g.steer(features),
        }
    }
}

impl Case<Greedy> {
    /// The greedy baselines' case: the invader steers straight at its goal, the defender
    /// straight at the invader, and the defender's belief is kept as in any case.
    pub fn greedy(speeds: Speeds, goal: Goal) -> Self {
        Case {
            speeds,
            true_goal: goal.index(),
            invader_llp: Greedy::Invader(GreedyInvader),
            defender_llp: Greedy::Defender(GreedyDefender { toward_goal: false }),
            defender: Defender::default(),
        }
    }
}

impl Case {
    /// The case of true goal `goal` in the speed scenario of `llp`, with both of its
    /// trained controllers.
    pub fn from_rule_base(llp: &RuleBaseFile, goal: Goal) -> Case {
        let (invader_llp, defender_llp) = llp.controllers();
        Case {
            speeds: llp.speeds,
            true_goal: goal.index(),
            invader_llp,
            defender_llp,
            defender: Defender::default(),
        }
    }

    /// This case against another defender.
    pub fn with_defender(mut self, defender: Defender) -> Case {
        self.defender = defender;
        self
    }
}

/// One recorded step: `[t, xI, yI, headingI, xD, yD, headingD, invader_goal, defender_belief]`
/// with goals 1-based, as `feint play --json` prints it.
pub type TrajectoryRow = [f64; 9];

/// The result of one deception game.
#[derive(Clone, Debug, PartialEq)]
pub struct DeceptionResult {
    pub outcome: Outcome,
    pub steps: u32,
    /// `m`: steps at which the HLP's output differs from the previous step's.
    pub goal_changes: u32,
    /// Invader–defender distance at the end.
    pub terminal_distance: f64,
    /// `[f1, f2]` = `[m, 1/d]` after an invasion, `[1000, 1000]` otherwise (docs/MODEL.md, "Evolving the HLP").
    pub objectives: [f64; 2],
    /// Filled when recording was asked for; the last row is the terminal state.
    pub trajectory: Vec<TrajectoryRow>,
    /// The defender's posterior over the goals at each row of `trajectory`, when it is
    /// recorded and the belief model keeps one ([`crate::belief::Model::posterior`]);
    /// empty otherwise.
    pub posterior: Vec<Vec<f64>>,
}

/// The objectives of a finished game (docs/MODEL.md, "Evolving the HLP").
pub fn objectives(outcome: Outcome, goal_changes: u32, terminal_distance: f64) -> [f64; 2] {
    if outcome == Outcome::Invasion {
        [goal_changes as f64, 1.0 / terminal_distance]
    } else {
        [PENALTY, PENALTY]
    }
}

/// Play one deterministic deception game from the test start: invader = HLP + LLP,
/// defender = the case's belief model + LLP.
pub fn play<S: Steer>(case: &Case<S>, hlp: &InvaderHlp, record: bool) -> DeceptionResult {
    play_with(case, |g| hlp.choose(g), record)
}

/// [`play`] from any start (docs/MODEL.md, "Starts"); `start`'s true goal should be the
/// case's.
pub fn play_from<S: Steer>(
    case: &Case<S>,
    start: &Start,
    hlp: &InvaderHlp,
    record: bool,
) -> DeceptionResult {
    play_from_with(case, start, |g| hlp.choose(g), record)
}

/// The HLP of `genes` over `grid` (the grid of `input`), borrowed: the allocation-free
/// form the optimiser evaluates with.
#[inline]
pub fn choose_fuzzy(input: InputSet, grid: &Grid, genes: &[u8], g: &Game) -> usize {
    goal_from_output(grid.dot4(genes, &input.features(g)))
}

/// A deception game stepped from outside: the browser's play and watch modes and
/// [`play_with`] all run through it, so a game in the page is the native game bit for bit.
#[derive(Clone, Debug)]
pub struct DeceptionGame {
    pub game: Game,
    belief: Model,
    /// The defender's current belief (0-based).
    pub belief_goal: usize,
    /// The invader's goal in the last step (0-based); `None` before the first step.
    pub invader_goal: Option<usize>,
    /// `m`: changes of the invader's goal so far.
    pub goal_changes: u32,
    /// The current state's distances, measured by the last move (and the positions they
    /// were measured at, so a state changed from outside is measured again).
    dists: Distances,
    dists_at: (Point, Point),
}

impl DeceptionGame {
    /// A game from the test start for `case`.
    pub fn new<S>(case: &Case<S>) -> Self {
        Self::from_start(case, &Start::test(case.true_goal))
    }

    /// A game from any (validated) start.
    pub fn from_start<S>(case: &Case<S>, start: &Start) -> Self {
        let game = Game::new(case.speeds, start);
        let mut belief = case.defender.model(case.speeds);
        let belief_goal = belief.reset(&Scene::new(
            game.invader.pos,
            game.defender.pos,
            &game.goals,
        ));
        DeceptionGame {
            dists: game.distances(),
            dists_at: (game.invader.pos, game.defender.pos),
            game,
            belief,
            belief_goal,
            invader_goal: None,
            goal_changes: 0,
        }
    }

    /// The current state's [`Distances`].
    #[inline]
    fn distances(&mut self) -> Distances {
        if self.dists_at != (self.game.invader.pos, self.game.defender.pos) {
            self.dists = self.game.distances();
            self.dists_at = (self.game.invader.pos, self.game.defender.pos);
        }
        self.dists
    }

    /// The defender's belief model in its current state (its posterior, if it keeps one).
    pub fn belief(&self) -> &Model {
        &self.belief
    }

    /// Move both cars; then, unless the game ended, the defender's belief follows the
    /// new positions (eq. 13 or another model).
    #[inline]
    fn advance(&mut self, invader_steer: f64, defender_steer: f64) -> Option<Outcome> {
        let (out, d) = self.game.advance_measured(invader_steer, defender_steer);
        self.dists = d;
        self.dists_at = (self.game.invader.pos, self.game.defender.pos);
        if out.is_none() {
            // The belief weighs the first MAX_GOALS goals, the ones `d` holds.
            let scene = Scene::measured(
                self.game.invader.pos,
                self.game.defender.pos,
                &self.game.goals,
                &d.invader_goals[..d.n],
            );
            self.belief_goal = self.belief.update(&scene);
        }
        out
    }

    fn note_goal(&mut self, choice: usize) {
        if self.invader_goal.is_some_and(|p| p != choice) {
            self.goal_changes += 1;
        }
        self.invader_goal = Some(choice);
    }

    /// One step in which the invader heads for `choice` (0-based) with its LLP: what an
    /// HLP, or a visitor being the HLP, does.
    #[inline]
    pub fn step_goal<S: Steer>(&mut self, case: &Case<S>, choice: usize) -> Option<Outcome> {
        if let Some(o) = self.game.outcome {
            return Some(o);
        }
        let choice = choice.min(self.game.goals.len() - 1);
        self.note_goal(choice);
        // The distances measured by the last move serve this observation.
        let d = self.distances();
        let obs = self.game.observe_from(
            choice,
            self.belief_goal,
            d.d_id,
            d.invader_goal(&self.game, choice),
        );
        self.advance(
            case.invader_llp.steer(&obs.invader),
            case.defender_llp.steer(&obs.defender),
        )
    }

    /// One step in which the invader is steered directly (a visitor at the wheel). Its
    /// "goal" for `m` is the goal it appears to head for: the one its heading points
    /// closest to.
    pub fn step_steer<S: Steer>(&mut self, case: &Case<S>, steer: f64) -> Option<Outcome> {
        if let Some(o) = self.game.outcome {
            return Some(o);
        }
        let apparent = apparent_goal(&self.game, Car::Invader);
        self.note_goal(apparent);
        let obs = self.game.observe(apparent, self.belief_goal);
        self.advance(steer, case.defender_llp.steer(&obs.defender))
    }

    /// One step in which the defender's higher-level policy is outside the game (a
    /// visitor being the deceived): the invader heads for `choice` (0-based, its HLP's
    /// pick) with its LLP, and the defender's LLP drives to guard `guard` (0-based), as
    /// it drives to its belief in [`DeceptionGame::step_goal`]. `guard` becomes the
    /// defender's belief; the case's belief model still watches, unused.
    pub fn step_defend<S: Steer>(
        &mut self,
        case: &Case<S>,
        choice: usize,
        guard: usize,
    ) -> Option<Outcome> {
        if let Some(o) = self.game.outcome {
            return Some(o);
        }
        let last = self.game.goals.len() - 1;
        let (choice, guard) = (choice.min(last), guard.min(last));
        self.note_goal(choice);
        let d = self.distances();
        let obs = self
            .game
            .observe_from(choice, guard, d.d_id, d.invader_goal(&self.game, choice));
        let out = self.advance(
            case.invader_llp.steer(&obs.invader),
            case.defender_llp.steer(&obs.defender),
        );
        self.belief_goal = guard;
        out
    }

    /// One step in which the defender is steered directly (a visitor at its wheel) while
    /// the invader heads for `choice` with its LLP. The defender's "belief" is the goal
    /// it appears to guard: the one its heading points closest to, before the move.
    pub fn step_defend_steer<S: Steer>(
        &mut self,
        case: &Case<S>,
        choice: usize,
        steer: f64,
    ) -> Option<Outcome> {
        if let Some(o) = self.game.outcome {
            return Some(o);
        }
        let choice = choice.min(self.game.goals.len() - 1);
        let apparent = apparent_goal(&self.game, Car::Defender);
        self.note_goal(choice);
        let d = self.distances();
        let obs =
            self.game
                .observe_from(choice, apparent, d.d_id, d.invader_goal(&self.game, choice));
        let out = self.advance(case.invader_llp.steer(&obs.invader), steer);
        self.belief_goal = apparent;
        out
    }

    /// The trajectory row of the current state.
    pub fn row(&self) -> TrajectoryRow {
        row(
            &self.game,
            self.invader_goal.unwrap_or(self.game.true_goal),
            self.belief_goal,
        )
    }

    /// `[m, 1/d]` or the penalty, once the game is over.
    pub fn objectives(&self) -> Option<[f64; 2]> {
        self.game
            .outcome
            .map(|o| objectives(o, self.goal_changes, self.game.d_id()))
    }
}

/// One of the two cars.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Car {
    Invader,
    Defender,
}

/// The goal (0-based) a car's heading points closest to: what a steered car appears to
/// head for (the invader) or to guard (the defender). The first goal wins ties.
pub fn apparent_goal(g: &Game, car: Car) -> usize {
    (0..g.goals.len())
        .map(|k| {
            let a = match car {
                Car::Invader => g.observe(k, 0).invader[3],
                Car::Defender => g.observe(0, k).defender[3],
            };
            (k, a.abs())
        })
        .fold(
            (0, f64::INFINITY),
            |best, (k, a)| if a < best.1 { (k, a) } else { best },
        )
        .0
}

/// [`play`] with any goal-choosing function of the game state.
pub fn play_with<S: Steer>(
    case: &Case<S>,
    choose: impl FnMut(&Game) -> usize,
    record: bool,
) -> DeceptionResult {
    play_from_with(case, &Start::test(case.true_goal), choose, record)
}

/// [`play_with`] from any start.
pub fn play_from_with<S: Steer>(
    case: &Case<S>,
    start: &Start,
    mut choose: impl FnMut(&Game) -> usize,
    record: bool,
) -> DeceptionResult {
    let mut dg = DeceptionGame::from_start(case, start);
    let mut trajectory = Vec::new();
    let mut posterior = Vec::new();
    let outcome = loop {
        let choice = choose(&dg.game);
        if record {
            trajectory.push(row(&dg.game, choice, dg.belief_goal));
            posterior.extend(dg.belief.posterior().map(<[f64]>::to_vec));
        }
        if let Some(o) = dg.step_goal(case, choice) {
            break o;
        }
    };
    if record {
        // The terminal state, with the goals in force during the last step.
        trajectory.push(dg.row());
        posterior.extend(dg.belief.posterior().map(<[f64]>::to_vec));
    }
    let d = dg.game.d_id();
    DeceptionResult {
        outcome,
        steps: dg.game.steps,
        goal_changes: dg.goal_changes,
        terminal_distance: d,
        objectives: objectives(outcome, dg.goal_changes, d),
        trajectory,
        posterior,
    }
}

fn row(g: &Game, invader_goal: usize, belief: usize) -> TrajectoryRow {
    [
        g.time(),
        g.invader.pos.x,
        g.invader.pos.y,
        g.invader.heading,
        g.defender.pos.x,
        g.defender.pos.y,
        g.defender.heading,
        (invader_goal + 1) as f64,
        (belief + 1) as f64,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The greedy case is the greedy baselines' game: the invader steered straight at its
    /// goal, the defender straight at the invader, the belief following eq. 13, step by
    /// step to the end, bit for bit.
    #[test]
    fn greedy_case_is_the_greedy_baselines() {
        for speeds in Speeds::ALL {
            for goal in Goal::ALL {
                let case = Case::greedy(speeds, goal);
                let mut dg = DeceptionGame::new(&case);
                let mut game = Game::new(speeds, &Start::test(goal.index()));
                let mut belief = crate::belief::DistanceDecrease::default();
                let mut believed = belief.reset(&Scene::new(
                    game.invader.pos,
                    game.defender.pos,
                    &game.goals,
                ));
                loop {
                    let out = dg.step_goal(&case, goal.index());
                    let obs = game.observe(goal.index(), believed);
                    let reference = game.advance(
                        GreedyInvader.steer(&obs.invader),
                        GreedyDefender { toward_goal: false }.steer(&obs.defender),
                    );
                    if reference.is_none() {
                        believed = belief.update(&Scene::new(
                            game.invader.pos,
                            game.defender.pos,
                            &game.goals,
                        ));
                    }
                    let t = game.steps;
                    assert_eq!(out, reference, "{speeds} {goal:?}, step {t}");
                    assert_eq!(dg.belief_goal, believed, "{speeds} {goal:?}, step {t}");
                    assert_eq!(dg.row()[1..7], {
                        let (i, d) = (&game.invader, &game.defender);
                        [i.pos.x, i.pos.y, i.heading, d.pos.x, d.pos.y, d.heading]
                    });
                    if out.is_some() {
                        break;
                    }
                }
            }
        }
    }

    /// `step_goal` shares one measurement of the distances between the terminal rules, the
    /// belief and the next observation; this is the step without sharing, measured anew
    /// each time. They must agree bit for bit, also after the state is changed from
    /// outside (the shared distances are then measured again).
    #[test]
    fn shared_distances_change_no_bit() {
        let w = crate::experiment::bench::BenchWorkload::new();
        let case = &w.case;
        let mut dg = DeceptionGame::new(case);
        let mut game = Game::new(case.speeds, &Start::test(case.true_goal));
        let mut belief = crate::belief::DistanceDecrease::default();
        let scene = |g: &Game| {
            Scene::new(g.invader.pos, g.defender.pos, &g.goals)
                .distances()
                .to_vec()
        };
        let mut believed = belief.reset(&Scene::new(
            game.invader.pos,
            game.defender.pos,
            &game.goals,
        ));
        for t in 0..400u32 {
            if t == 150 {
                for g in [&mut dg.game, &mut game] {
                    g.invader.pos = Point::new(20.0, 12.5);
                    g.defender.heading = 1.0;
                }
            }
            let choice = ((t / 37) % 3) as usize;
            let out = dg.step_goal(case, choice);
            let obs = game.observe(choice, believed);
            let reference = game.advance(
                case.invader_llp.steer(&obs.invader),
                case.defender_llp.steer(&obs.defender),
            );
            if reference.is_none() {
                believed = belief.update_distances(&scene(&game));
            }
            assert_eq!(out, reference, "step {t}");
            assert_eq!(dg.belief_goal, believed, "step {t}");
            for (a, b) in [
                (dg.game.invader.pos.x, game.invader.pos.x),
                (dg.game.invader.pos.y, game.invader.pos.y),
                (dg.game.invader.heading, game.invader.heading),
                (dg.game.defender.pos.x, game.defender.pos.x),
                (dg.game.defender.pos.y, game.defender.pos.y),
                (dg.game.defender.heading, game.defender.heading),
            ] {
                assert_eq!(a.to_bits(), b.to_bits(), "step {t}");
            }
            if out.is_some() {
                break;
            }
        }
    }

    #[test]
    fn thirds() {
        assert_eq!(goal_from_output(1.0), 0);
        assert_eq!(goal_from_output(1.666), 0);
        assert_eq!(goal_from_output(5.0 / 3.0), 1);
        assert_eq!(goal_from_output(2.3333), 1);
        assert_eq!(goal_from_output(7.0 / 3.0), 2);
        assert_eq!(goal_from_output(3.0), 2);
    }

    #[test]
    fn constant_genes_pick_that_goal() {
        let g = Game::new(Speeds::Equal, &Start::test(0));
        for k in 1..=3u8 {
            for input in InputSet::ALL {
                let h = InvaderHlp::fuzzy(input, vec![k; HLP_RULES]).expect("hlp");
                assert_eq!(h.choose(&g), (k - 1) as usize);
            }
        }
    }

    #[test]
    fn rejects_bad_genes() {
        assert!(InvaderHlp::fuzzy(InputSet::One, vec![1; 10]).is_err());
        let mut v = vec![1; HLP_RULES];
        v[7] = 4;
        assert!(InvaderHlp::fuzzy(InputSet::One, v)
            .unwrap_err()
            .contains("gene 7"));
    }

    fn straight_case(goal: usize) -> Case {
        // Zero consequents steer straight, enough to exercise the bookkeeping.
        let z = FuzzyController::new(vec![0.0; crate::policy::LLP_RULES]).expect("ctrl");
        Case {
            speeds: Speeds::Equal,
            true_goal: goal,
            invader_llp: z.clone(),
            defender_llp: z,
            defender: Defender::default(),
        }
    }

    #[test]
    fn goal_changes_are_counted_from_the_trajectory() {
        // A half-and-half HLP switches as the invader crosses rule boundaries.
        let mut genes = vec![1u8; HLP_RULES];
        for (i, g) in genes.iter_mut().enumerate() {
            *g = 1 + (i % 3) as u8;
        }
        let h = InvaderHlp::fuzzy(InputSet::One, genes).expect("hlp");
        let r = play(&straight_case(1), &h, true);
        let rows = &r.trajectory;
        let mut changes = 0;
        for w in rows[..rows.len() - 1].windows(2) {
            if w[0][7] != w[1][7] {
                changes += 1;
            }
        }
        assert_eq!(changes, r.goal_changes);
        assert_eq!(rows.len() as u32, r.steps + 1);
    }

    #[test]
    fn penalty_unless_invasion() {
        assert_eq!(objectives(Outcome::Capture, 3, 1.0), [PENALTY, PENALTY]);
        assert_eq!(objectives(Outcome::Timeout, 0, 9.0), [PENALTY, PENALTY]);
        assert_eq!(objectives(Outcome::Invasion, 2, 4.0), [2.0, 0.25]);
    }
}
