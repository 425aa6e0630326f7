//! Replays (docs/FORMATS.md, "Replays"): a game is its case, its start and the human's
//! inputs, so a few hundred characters replay it bit for bit, natively and in the page.
//!
//! * [`Replay`] is one game's description and [`Replay::encode`] / [`Replay::decode`] its
//!   versioned text, `R1_…`, made of the characters a link carries unescaped. The
//!   decoder is total: a malformed, truncated, future-version or tampered text (a
//!   checksum covers the rest) gets one sentence saying what is wrong.
//! * [`Recorder`] steps a game in any [`Mode`] from the human's per-step inputs, records
//!   its rows as [`super::play`] does and gives its replay back; [`play`] replays one.
//! * [`observe`]: every belief model watches any game's invader, so each model's belief
//!   can be set beside the one the game's defender (or visitor) held; [`summarise`] says
//!   when a belief settled on the true goal and how long it believed a pretended goal.

use super::starts::{Poses, StartSpec, StartText};
use super::{
    apparent_goal, objectives, play_from, Car, Case, DeceptionGame, DeceptionResult, InputSet,
    InvaderHlp, TrajectoryRow,
};
use crate::belief::{Belief, Defender, Scene};
use crate::game::{test_goals, Goal, Outcome, Point, Speeds, Start, MAX_STEER, MAX_STEPS};
use crate::policy::Steer;
use crate::rng::{below, child_seed, rng_from_seed};

/// The only version of the text this build reads and writes.
pub const VERSION: u32 = 1;
/// Steering levels on each side of straight: a steered step turns by
/// `level / STEER_LEVELS` of the full lock, so a step's input is a small integer that
/// run-length encodes well and replays exactly.
pub const STEER_LEVELS: i8 = 16;
/// The longest replay text the decoder reads (characters): a game of [`MAX_STEPS`]
/// steps whose every input differs from the last fits several times over.
pub const MAX_TEXT: usize = 32 * 1024;
/// The text's parts, separated by `_`.
const PARTS: usize = 11;

/// Who plays what in a replayed game.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// No human: the invader's HLP (or the honest invader) against the belief model.
    Watch,
    /// The human steers the invader (inputs: steering levels).
    Steer,
    /// The human is the invader's HLP (inputs: goals 1–3).
    Hlp,
    /// The human is the defender's HLP (inputs: the goal to guard, 1–3) against an
    /// evolved invader.
    DefendGoal,
    /// The human steers the defender (inputs: steering levels) against an evolved invader.
    DefendSteer,
}

impl Mode {
    pub const ALL: [Mode; 5] = [
        Mode::Watch,
        Mode::Steer,
        Mode::Hlp,
        Mode::DefendGoal,
        Mode::DefendSteer,
    ];

    /// The name `feint play --json` prints.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Watch => "watch",
            Mode::Steer => "steer",
            Mode::Hlp => "hlp",
            Mode::DefendGoal => "defend",
            Mode::DefendSteer => "defend-steer",
        }
    }

    fn code(self) -> &'static str {
        match self {
            Mode::Watch => "w",
            Mode::Steer => "s",
            Mode::Hlp => "h",
            Mode::DefendGoal => "dg",
            Mode::DefendSteer => "ds",
        }
    }

    /// Whether the human is the defender.
    pub fn defends(self) -> bool {
        matches!(self, Mode::DefendGoal | Mode::DefendSteer)
    }

    /// Whether the human's inputs are steering levels (else goals 1–3; none in watch).
    pub fn steers(self) -> bool {
        matches!(self, Mode::Steer | Mode::DefendSteer)
    }

    /// The inputs a step of this mode accepts.
    fn input_range(self) -> (i8, i8) {
        if self.steers() {
            (-STEER_LEVELS, STEER_LEVELS)
        } else {
            (1, 3)
        }
    }
}

/// The steering angle (radians) of a steering level.
pub fn steer_of_level(level: i8) -> f64 {
    let l = level.clamp(-STEER_LEVELS, STEER_LEVELS);
    MAX_STEER * f64::from(l) / f64::from(STEER_LEVELS)
}

/// The steering level nearest to `steer` radians (a non-number steers straight).
pub fn level_of_steer(steer: f64) -> i8 {
    if !steer.is_finite() {
        return 0;
    }
    let x = (steer / MAX_STEER * f64::from(STEER_LEVELS)).round();
    x.clamp(-f64::from(STEER_LEVELS), f64::from(STEER_LEVELS)) as i8
}

/// Which front an evolved invader comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FrontKind {
    /// Evolved from the paper's test start (`www/policies/fronts/…`).
    Paper,
    /// The robust front, evolved over many starts (`www/policies/fronts/robust/`).
    Robust,
}

impl FrontKind {
    pub fn name(self) -> &'static str {
        match self {
            FrontKind::Paper => "paper",
            FrontKind::Robust => "robust",
        }
    }
}

/// The invader of a replay: the honest one, or a member of a shipped front (the replay
/// names it; whoever plays it loads the genes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Invader {
    NonDeceptive,
    Evolved {
        input: InputSet,
        front: FrontKind,
        /// The member, 0-based, as the front is sorted.
        member: u32,
        /// The defender the paper-start front was evolved against (the robust fronts
        /// are evolved against the paper's).
        against: Defender,
    },
}

/// One game: everything but the rule bases and the genes, which are shipped files.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    pub mode: Mode,
    pub speeds: Speeds,
    /// The invader's true goal.
    pub goal: Goal,
    pub invader: Invader,
    /// The defender's belief model (the one a human defender replaces in the defend
    /// modes, where it only watches).
    pub defender: Defender,
    pub start: StartText,
    /// The seed the page drew the game from (the random goal, a defend game's start);
    /// kept so the game can be drawn again, not needed to replay it.
    pub seed: u64,
    /// The human's input at each step, from the first; empty in watch mode.
    pub inputs: Vec<i8>,
}

/// A defend game's secret: the invader's true goal and a fresh `box` start, both drawn
/// from `seed`, so a game cannot be memorised.
pub fn defend_draw(seed: u64) -> (Goal, StartText) {
    let mut rng = rng_from_seed(child_seed(seed, 0x6465_6665_6e64)); // "defend"
    let goal = Goal::ALL[below(&mut rng, 3) as usize];
    let start = StartText::Drawn {
        spec: StartSpec {
            dist: super::starts::StartDist::Box,
            hard: false,
        },
        seed,
    };
    (goal, start)
}

/// `body` with its checksum appended: the text [`Replay::encode`] writes for a body
/// (everything up to the last `_`). Tools that edit a replay on purpose, and the fuzz
/// test that reaches the field parsers past the checksum, seal their edits with it.
pub fn seal(body: &str) -> String {
    format!("{body}_{:08x}", checksum(body))
}

/// FNV-1a, 32 bits: enough to notice an edited or damaged text.
fn checksum(text: &str) -> u32 {
    let mut h: u32 = 0x811c_9dc5;
    for b in text.bytes() {
        h ^= u32::from(b);
        h = h.wrapping_mul(0x0100_0193);
    }
    h
}

fn speeds_code(s: Speeds) -> &'static str {
    match s {
        Speeds::Equal => "e",
        Speeds::SuperiorInvader => "i",
        Speeds::SuperiorDefender => "d",
    }
}

fn defender_code(d: &Defender) -> String {
    match *d {
        Defender::DistanceDecrease => "d".into(),
        Defender::Guard => "g".into(),
        Defender::Smoothed { tau } => format!("s{tau}"),
        Defender::Bayes { kappa, forget: 0.0 } => format!("b{kappa}"),
        Defender::Bayes { kappa, forget } => format!("b{kappa}f{forget}"),
    }
}

/// A defender's code back, through [`Defender::parse`] (the one parser of its ranges).
fn parse_defender(code: &str, what: &str) -> Result<Defender, String> {
    let bad = || format!("the replay's {what} {code:?} is not a defender code (d, g, s0.5, b1)");
    let spec = match code.split_at_checked(1) {
        Some(("d", "")) => "distance-decrease".to_string(),
        Some(("g", "")) => "guard".to_string(),
        Some(("s", tau)) if number_like(tau) => format!("smoothed:tau={tau}"),
        Some(("b", rest)) => match rest.split_once('f') {
            None if number_like(rest) => format!("bayes:kappa={rest}"),
            Some((k, f)) if number_like(k) && number_like(f) => {
                format!("bayes:kappa={k},forget={f}")
            }
            _ => return Err(bad()),
        },
        _ => return Err(bad()),
    };
    Defender::parse(&spec).map_err(|e| format!("the replay's {what}: {e}"))
}

/// Digits with at most one point: what `f64`'s `Display` writes for the values a
/// defender takes (no sign, no exponent).
fn number_like(s: &str) -> bool {
    !s.is_empty()
        && s.bytes().all(|b| b.is_ascii_digit() || b == b'.')
        && s.bytes().filter(|&b| b == b'.').count() <= 1
        && s != "."
}

fn start_code(s: &StartText) -> String {
    match s {
        StartText::Drawn { spec, seed: 0 } if *spec == StartSpec::PAPER => "paper".into(),
        StartText::Drawn { spec, seed } => format!("{}~{seed}", spec.name()),
        StartText::Explicit(p) => p.to_array().map(|x| x.to_string()).join("~"),
    }
}

fn parse_start(code: &str) -> Result<StartText, String> {
    let text = code.replace(
        '~',
        if code.matches('~').count() == 1 {
            ":"
        } else {
            ","
        },
    );
    if !code
        .bytes()
        .all(|b| b.is_ascii_alphanumeric() || b"~.-".contains(&b))
    {
        return Err(format!(
            "the replay's start {code:?} has characters no start has"
        ));
    }
    StartText::parse(&text).map_err(|e| format!("the replay's {e}"))
}

fn invader_code(i: &Invader) -> String {
    match i {
        Invader::NonDeceptive => "n".into(),
        Invader::Evolved {
            input,
            front,
            member,
            against,
        } => {
            let f = match front {
                FrontKind::Paper => 'p',
                FrontKind::Robust => 'r',
            };
            format!("{}{f}{member}~{}", input.number(), defender_code(against))
        }
    }
}

fn parse_invader(code: &str) -> Result<Invader, String> {
    if code == "n" {
        return Ok(Invader::NonDeceptive);
    }
    let bad = || {
        format!("the replay's invader {code:?} is neither n (honest) nor an evolved member such as 1p3~d")
    };
    let (head, against) = code.split_once('~').ok_or_else(bad)?;
    let mut chars = head.chars();
    let input = match chars.next() {
        Some(c @ '1'..='3') => InputSet::from_number(c as u8 - b'0')?,
        _ => return Err(bad()),
    };
    let front = match chars.next() {
        Some('p') => FrontKind::Paper,
        Some('r') => FrontKind::Robust,
        _ => return Err(bad()),
    };
    let member = parse_whole(chars.as_str(), "invader's member", u64::from(u32::MAX))? as u32;
    let against = parse_defender(against, "invader's defender")?;
    if front == FrontKind::Robust && against != Defender::DistanceDecrease {
        return Err(format!(
            "the replay's invader comes from a robust front, which is evolved against distance-decrease, not {against}"
        ));
    }
    Ok(Invader::Evolved {
        input,
        front,
        member,
        against,
    })
}

/// A whole number from 0 to `max`, written plainly (no sign, no leading zero).
fn parse_whole(s: &str, what: &str, max: u64) -> Result<u64, String> {
    let plain =
        !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()) && (s == "0" || !s.starts_with('0'));
    match s.parse::<u64>() {
        Ok(n) if plain && n <= max => Ok(n),
        _ => Err(format!(
            "the replay's {what} {s:?} is not a whole number from 0 to {max}"
        )),
    }
}

/// Runs of equal inputs: `V` or `VxN` (N ≥ 2), joined by `.`.
fn inputs_code(v: &[i8]) -> String {
    let mut out = String::new();
    let mut k = 0;
    while k < v.len() {
        let mut n = 1;
        while k + n < v.len() && v[k + n] == v[k] {
            n += 1;
        }
        if !out.is_empty() {
            out.push('.');
        }
        out.push_str(&v[k].to_string());
        if n > 1 {
            out.push('x');
            out.push_str(&n.to_string());
        }
        k += n;
    }
    out
}

fn parse_inputs(code: &str, mode: Mode) -> Result<Vec<i8>, String> {
    let mut v = Vec::new();
    if code.is_empty() {
        return Ok(v);
    }
    let (lo, hi) = mode.input_range();
    for run in code.split('.') {
        let (value, count) = match run.split_once('x') {
            Some((a, n)) => {
                let n = parse_whole(n, "run length", u64::from(MAX_STEPS))?;
                if n < 2 {
                    return Err(format!(
                        "the replay's run {run:?} repeats an input fewer than two times"
                    ));
                }
                (a, n as usize)
            }
            None => (run, 1),
        };
        let (neg, digits) = match value.strip_prefix('-') {
            Some(d) => (true, d),
            None => (false, value),
        };
        let x = parse_whole(digits, "input", 127)? as i8;
        let x = if neg { -x } else { x };
        if !(lo..=hi).contains(&x) || (neg && x == 0) {
            return Err(format!(
                "the replay's input {value:?} is not one a {} game takes ({lo} to {hi})",
                mode.name()
            ));
        }
        if v.len() + count > MAX_STEPS as usize {
            return Err(format!(
                "the replay has more inputs than a game has steps ({MAX_STEPS})"
            ));
        }
        v.extend(std::iter::repeat_n(x, count));
    }
    Ok(v)
}

impl Replay {
    /// The header of a game about to be played: no inputs yet.
    pub fn new(
        mode: Mode,
        speeds: Speeds,
        goal: Goal,
        invader: Invader,
        defender: Defender,
        start: StartText,
        seed: u64,
    ) -> Replay {
        Replay {
            mode,
            speeds,
            goal,
            invader,
            defender,
            start,
            seed,
            inputs: Vec::new(),
        }
    }

    /// The text: `R1_<mode>_<speeds>_<goal>_<invader>_<defender>_<start>_<seed>_<inputs>_<n>_<checksum>`,
    /// only letters, digits and `_ ~ . -`, so it needs no escaping in a link.
    pub fn encode(&self) -> String {
        let body = format!(
            "R{VERSION}_{}_{}_{}_{}_{}_{}_{}_{}_{}",
            self.mode.code(),
            speeds_code(self.speeds),
            self.goal.number(),
            invader_code(&self.invader),
            defender_code(&self.defender),
            start_code(&self.start),
            self.seed,
            inputs_code(&self.inputs),
            self.inputs.len(),
        );
        seal(&body)
    }

    /// The replay a text encodes; a sentence saying what is wrong otherwise. Never panics.
    pub fn decode(text: &str) -> Result<Replay, String> {
        let text = text.trim();
        if text.is_empty() {
            return Err("the replay is empty".into());
        }
        if text.len() > MAX_TEXT {
            return Err(format!(
                "the replay is {} characters long, more than any game needs ({MAX_TEXT})",
                text.len()
            ));
        }
        let version = text
            .strip_prefix('R')
            .map(|r| r.split('_').next().unwrap_or(""))
            .filter(|v| !v.is_empty() && v.bytes().all(|b| b.is_ascii_digit()));
        let Some(version) = version else {
            return Err("this is not a feint replay: a replay starts with R1_".into());
        };
        match version.parse::<u64>() {
            Ok(v) if v == u64::from(VERSION) => {}
            Ok(v) if v > u64::from(VERSION) => {
                return Err(format!(
                    "the replay is in format {v}, written by a newer feint; this one reads format {VERSION}"
                ))
            }
            _ => {
                return Err(format!(
                    "the replay's format R{version} is unknown; this feint reads R{VERSION}"
                ))
            }
        }
        if let Some(c) = text
            .chars()
            .find(|&c| !(c.is_ascii_alphanumeric() || "_~.-".contains(c)))
        {
            return Err(format!(
                "the replay has the character {c:?}, which no replay has (was it copied whole?)"
            ));
        }
        let parts: Vec<&str> = text.split('_').collect();
        if parts.len() < PARTS {
            return Err(format!(
                "the replay is cut short: it has {} of its {PARTS} parts (was the link copied whole?)",
                parts.len()
            ));
        }
        if parts.len() > PARTS {
            return Err(format!(
                "the replay has {} parts, more than the {PARTS} a replay has",
                parts.len()
            ));
        }
        let sum = parts[PARTS - 1];
        if sum.len() != 8 || !sum.bytes().all(|b| b.is_ascii_hexdigit()) {
            return Err(
                "the replay is cut short: its checksum is incomplete (was the link copied whole?)"
                    .into(),
            );
        }
        let body = &text[..text.len() - sum.len() - 1];
        if u32::from_str_radix(sum, 16).ok() != Some(checksum(body)) {
            return Err(
                "the replay's checksum does not match its content: it was altered or damaged"
                    .into(),
            );
        }
        let mode = Mode::ALL
            .into_iter()
            .find(|m| m.code() == parts[1])
            .ok_or_else(|| format!("the replay's mode {:?} is not w, s, h, dg or ds", parts[1]))?;
        let speeds = Speeds::ALL
            .into_iter()
            .find(|&s| speeds_code(s) == parts[2])
            .ok_or_else(|| format!("the replay's speeds {:?} are not e, i or d", parts[2]))?;
        let goal = match parts[3] {
            "1" | "2" | "3" => Goal::parse(parts[3])?,
            g => return Err(format!("the replay's goal {g:?} is not 1, 2 or 3")),
        };
        let invader = parse_invader(parts[4])?;
        let defender = parse_defender(parts[5], "defender")?;
        let start = parse_start(parts[6])?;
        let seed = parse_whole(parts[7], "seed", u64::MAX)?;
        let inputs = parse_inputs(parts[8], mode)?;
        let n = parse_whole(parts[9], "input count", u64::from(MAX_STEPS))?;
        if n != inputs.len() as u64 {
            return Err(format!(
                "the replay says it has {n} inputs but holds {}",
                inputs.len()
            ));
        }
        match mode {
            Mode::Watch if !inputs.is_empty() => {
                return Err(
                    "the replay of a watched game holds inputs, which only played games have"
                        .into(),
                )
            }
            Mode::Steer | Mode::Hlp | Mode::DefendGoal | Mode::DefendSteer if inputs.is_empty() => {
                return Err(format!(
                    "the replay of a {} game holds no inputs",
                    mode.name()
                ))
            }
            Mode::Steer | Mode::Hlp if invader != Invader::NonDeceptive => {
                return Err(format!(
                "the replay of a {} game names an evolved invader, but the human is the invader",
                mode.name()
            ))
            }
            _ => {}
        }
        Ok(Replay {
            mode,
            speeds,
            goal,
            invader,
            defender,
            start,
            seed,
            inputs,
        })
    }

    /// The start in `case` (a `hard-` start plays the honest invader to find it).
    pub fn start_in<S: Steer>(&self, case: &Case<S>) -> Result<Start, String> {
        Ok(self.start.poses(case)?.start(self.goal.index()))
    }
}

/// A game stepped from the human's inputs in any [`Mode`], recording its rows as
/// [`super::play_from`] does (row `k` is the state before step `k` with the goals in
/// force during that step; the last row is the terminal state) and its inputs, so the
/// game it played is [`Recorder::replay`].
#[derive(Clone, Debug)]
pub struct Recorder<S = crate::policy::FuzzyController> {
    replay: Replay,
    case: Case<S>,
    hlp: InvaderHlp,
    dg: DeceptionGame,
    rows: Vec<TrajectoryRow>,
    posterior: Vec<Vec<f64>>,
}

impl<S: Steer> Recorder<S> {
    /// A game of `replay`'s header (its inputs are ignored) in `case`, with the invader
    /// `hlp` (the member `replay.invader` names), from `replay`'s start. The case must be
    /// the replay's.
    pub fn new(replay: &Replay, case: Case<S>, hlp: InvaderHlp) -> Result<Recorder<S>, String> {
        if case.speeds != replay.speeds
            || case.true_goal != replay.goal.index()
            || case.defender != replay.defender
        {
            return Err(format!(
                "the case ({}, true goal G{}, defender {}) is not the replay's ({}, G{}, {})",
                case.speeds,
                case.true_goal + 1,
                case.defender,
                replay.speeds,
                replay.goal,
                replay.defender
            ));
        }
        let start = replay.start_in(&case)?;
        let dg = DeceptionGame::from_start(&case, &start);
        let mut header = replay.clone();
        header.inputs.clear();
        Ok(Recorder {
            replay: header,
            case,
            hlp,
            dg,
            rows: Vec::new(),
            posterior: Vec::new(),
        })
    }

    pub fn mode(&self) -> Mode {
        self.replay.mode
    }

    pub fn game(&self) -> &DeceptionGame {
        &self.dg
    }

    pub fn case(&self) -> &Case<S> {
        &self.case
    }

    pub fn hlp(&self) -> &InvaderHlp {
        &self.hlp
    }

    /// The outcome, once the game is over.
    pub fn outcome(&self) -> Option<Outcome> {
        self.dg.game.outcome
    }

    /// The rows so far; the last is the current state once the game is over.
    pub fn rows(&self) -> &[TrajectoryRow] {
        &self.rows
    }

    /// One step with the human's `input` (a steering level or a goal 1–3, clamped to the
    /// mode's range; ignored in watch mode). Stepping a finished game does nothing.
    pub fn step(&mut self, input: i8) -> Option<Outcome> {
        if let Some(o) = self.dg.game.outcome {
            return Some(o);
        }
        let mode = self.replay.mode;
        let (lo, hi) = mode.input_range();
        let input = input.clamp(lo, hi);
        let goal = |x: i8| (x - 1) as usize;
        let g = &self.dg.game;
        // The goals in force during this step: (the invader's, the defender's).
        let (choice, guard) = match mode {
            Mode::Watch => (self.hlp.choose(g), self.dg.belief_goal),
            Mode::Hlp => (goal(input), self.dg.belief_goal),
            Mode::Steer => (apparent_goal(g, Car::Invader), self.dg.belief_goal),
            Mode::DefendGoal => (self.hlp.choose(g), goal(input)),
            Mode::DefendSteer => (self.hlp.choose(g), apparent_goal(g, Car::Defender)),
        };
        self.rows.push(super::row(g, choice, guard));
        self.note_posterior();
        let case = &self.case;
        let out = match mode {
            Mode::Watch | Mode::Hlp => self.dg.step_goal(case, choice),
            Mode::Steer => self.dg.step_steer(case, steer_of_level(input)),
            Mode::DefendGoal => self.dg.step_defend(case, choice, guard),
            Mode::DefendSteer => self
                .dg
                .step_defend_steer(case, choice, steer_of_level(input)),
        };
        if mode != Mode::Watch {
            self.replay.inputs.push(input);
        }
        if out.is_some() {
            self.rows.push(self.dg.row());
            self.note_posterior();
        }
        out
    }

    /// The belief model's posterior, when it is the defender and keeps one.
    fn note_posterior(&mut self) {
        if !self.replay.mode.defends() {
            self.posterior
                .extend(self.dg.belief().posterior().map(<[f64]>::to_vec));
        }
    }

    /// A watched game to its end.
    pub fn run_to_end(&mut self) -> Outcome {
        loop {
            if let Some(o) = self.step(0) {
                return o;
            }
        }
    }

    /// The game so far as a replay.
    pub fn replay(&self) -> Replay {
        self.replay.clone()
    }

    /// The game's result, as [`super::play_from`] gives it (rows and, for a belief model
    /// that keeps one, its posterior), once it is over.
    pub fn result(&self) -> Option<DeceptionResult> {
        let outcome = self.dg.game.outcome?;
        let d = self.dg.game.d_id();
        Some(DeceptionResult {
            outcome,
            steps: self.dg.game.steps,
            goal_changes: self.dg.goal_changes,
            terminal_distance: d,
            objectives: objectives(outcome, self.dg.goal_changes, d),
            trajectory: self.rows.clone(),
            posterior: self.posterior.clone(),
        })
    }
}

/// Replay `replay` in `case` with the invader `hlp` (the member it names, loaded by the
/// caller): its inputs step the game, which must end exactly with the last of them.
pub fn play<S: Steer>(
    replay: &Replay,
    case: Case<S>,
    hlp: InvaderHlp,
) -> Result<Recorder<S>, String> {
    let mut r = Recorder::new(replay, case, hlp)?;
    if replay.mode == Mode::Watch {
        r.run_to_end();
        return Ok(r);
    }
    for (k, &x) in replay.inputs.iter().enumerate() {
        if r.outcome().is_some() {
            return Err(format!(
                "the replay holds {} inputs, but its game ended after {k} steps",
                replay.inputs.len()
            ));
        }
        r.step(x);
    }
    if r.outcome().is_none() {
        return Err(format!(
            "the replay's inputs end after {} steps, but its game goes on",
            replay.inputs.len()
        ));
    }
    Ok(r)
}

/// The belief (1-based) each of `defenders` would have formed at every row of a game
/// (`rows` as [`super::play_from`] records them, in scenario `speeds` among the test
/// goals), watching its cars as the game's own defender does: reset at the first row,
/// updated at every later row but the terminal one, where the game stopped updating.
/// For the game's own belief model this is the game's belief column, bit for bit.
pub fn observe(rows: &[TrajectoryRow], speeds: Speeds, defenders: &[Defender]) -> Vec<Vec<u8>> {
    let goals = test_goals();
    let at = |r: &TrajectoryRow| (Point::new(r[1], r[2]), Point::new(r[4], r[5]));
    defenders
        .iter()
        .map(|d| {
            let mut m = d.model(speeds);
            let mut out = Vec::with_capacity(rows.len());
            let mut b = 0;
            for (k, r) in rows.iter().enumerate() {
                let (i, p) = at(r);
                if k == 0 {
                    b = m.reset(&Scene::new(i, p, &goals));
                } else if k + 1 < rows.len() {
                    b = m.update(&Scene::new(i, p, &goals));
                }
                out.push(b as u8 + 1);
            }
            out
        })
        .collect()
}

/// What a belief did over a game.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeliefSummary {
    /// The time (s) from which the belief stayed on the true goal to the end; `None` if
    /// it ended elsewhere.
    pub settled_at: Option<f64>,
    /// The share of the rows at which it believed a goal the invader pretended (headed
    /// for at some step, other than its true goal).
    pub pretended_share: f64,
}

/// The goals (1-based, ascending) other than the true one that the invader headed for
/// at some step of `rows`.
pub fn pretended_goals(rows: &[TrajectoryRow], true_goal: Goal) -> Vec<u8> {
    let mut seen = [false; 3];
    for r in rows {
        let g = r[7] as usize;
        if (1..=3).contains(&g) && g != true_goal.number() as usize {
            seen[g - 1] = true;
        }
    }
    (1..=3u8).filter(|&g| seen[g as usize - 1]).collect()
}

/// [`BeliefSummary`] of `beliefs` (1-based, one per row of `rows`).
pub fn summarise(rows: &[TrajectoryRow], beliefs: &[u8], true_goal: Goal) -> BeliefSummary {
    let t = true_goal.number();
    let n = rows.len().min(beliefs.len());
    let pretended = pretended_goals(rows, true_goal);
    let mut settled = None;
    for k in (0..n).rev() {
        if beliefs[k] != t {
            break;
        }
        settled = Some(rows[k][0]);
    }
    let fooled = beliefs[..n]
        .iter()
        .filter(|b| pretended.contains(b))
        .count();
    BeliefSummary {
        settled_at: settled,
        pretended_share: if n == 0 {
            0.0
        } else {
            fooled as f64 / n as f64
        },
    }
}

/// What the invader `hlp` does from `start` in `case` against each of `defenders`
/// (the models a visitor's defence is set beside).
pub fn against_models<S: Steer + Clone>(
    case: &Case<S>,
    start: &Start,
    hlp: &InvaderHlp,
    defenders: &[Defender],
) -> Vec<DeceptionResult> {
    defenders
        .iter()
        .map(|&d| {
            let mut c = case.clone();
            c.defender = d;
            play_from(&c, start, hlp, false)
        })
        .collect()
}

/// The `feint-replay` file's format name.
pub const FILE_FORMAT: &str = "feint-replay";

/// The `feint-replay` file (docs/FORMATS.md): the replay's text, and what its game came
/// to, so a reader sees it without playing it and a player can check it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReplayFile {
    pub format: String,
    pub version: u32,
    /// [`Replay::encode`]'s text.
    pub replay: String,
    /// [`Mode::name`].
    pub mode: String,
    /// The outcome's name.
    pub outcome: String,
    /// Steps the game lasted.
    pub steps: u32,
}

impl ReplayFile {
    /// The file of a finished game.
    pub fn new(replay: &Replay, result: &DeceptionResult) -> ReplayFile {
        ReplayFile {
            format: FILE_FORMAT.into(),
            version: VERSION,
            replay: replay.encode(),
            mode: replay.mode.name().into(),
            outcome: result.outcome.name().into(),
            steps: result.steps,
        }
    }

    /// The file's JSON, pretty-printed.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Parse a file and decode its replay, whose mode must be the one the file names.
    pub fn parse(text: &str) -> Result<(ReplayFile, Replay), String> {
        let f: ReplayFile =
            crate::format::parse_versioned(text, "replay file", FILE_FORMAT, VERSION)?;
        let r = Replay::decode(&f.replay).map_err(|e| format!("replay file: {e}"))?;
        if r.mode.name() != f.mode {
            return Err(format!(
                "replay file: it says mode {:?}, but its replay is of mode {:?}",
                f.mode,
                r.mode.name()
            ));
        }
        Ok((f, r))
    }

    /// Whether a replayed game came to what the file says; a sentence if not.
    pub fn check(&self, result: &DeceptionResult) -> Result<(), String> {
        if self.outcome != result.outcome.name() || self.steps != result.steps {
            return Err(format!(
                "replay file: it says {} after {} steps, but its replay ends in {} after {} steps",
                self.outcome,
                self.steps,
                result.outcome.name(),
                result.steps
            ));
        }
        Ok(())
    }
}

/// Six numbers as a start a replay can name (checked as `feint play --start` checks it).
pub fn explicit_start(p: Poses) -> Result<StartText, String> {
    StartText::parse(&p.to_array().map(|x| x.to_string()).join(","))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Replay {
        Replay {
            mode: Mode::DefendGoal,
            speeds: Speeds::SuperiorInvader,
            goal: Goal::ALL[1],
            invader: Invader::Evolved {
                input: InputSet::Two,
                front: FrontKind::Paper,
                member: 4,
                against: Defender::Bayes {
                    kappa: 2.5,
                    forget: 0.25,
                },
            },
            defender: Defender::Smoothed { tau: 0.5 },
            start: StartText::parse("box:77").expect("start"),
            seed: 123,
            inputs: [vec![1; 30], vec![3; 5], vec![2]].concat(),
        }
    }

    #[test]
    fn encodes_and_decodes() {
        let r = sample();
        let t = r.encode();
        assert!(
            t.starts_with("R1_dg_i_2_2p4~b2.5f0.25_s0.5_box~77_123_1x30.3x5.2_36_"),
            "{t}"
        );
        assert_eq!(Replay::decode(&t), Ok(r));
        let mut e = sample();
        e.mode = Mode::DefendSteer;
        e.inputs = vec![-16, -16, 0, 5, 16];
        e.start = explicit_start(Poses::new(1.5, 2.0, -3.0, 30.0, 31.25, 0.1)).expect("p");
        e.invader = Invader::NonDeceptive;
        assert_eq!(Replay::decode(&e.encode()), Ok(e));
    }

    #[test]
    fn refusals_are_sentences() {
        let t = sample().encode();
        let cut = &t[..t.len() - 12];
        let tampered = t.replacen("1x30", "1x31", 1);
        for (text, part) in [
            ("", "empty"),
            ("hello", "not a feint replay"),
            (&t.replacen("R1_", "R2_", 1), "newer feint"),
            (cut, "cut short"),
            (&t[..t.len() - 3], "checksum is incomplete"),
            (&tampered, "checksum does not match"),
            (&format!("{t} x"), "character"),
        ] {
            let e = Replay::decode(text).expect_err(text);
            assert!(e.contains(part), "{text}: {e}");
            assert!(!e.contains('\n'));
        }
    }

    #[test]
    fn steering_levels_round_trip() {
        for l in -STEER_LEVELS..=STEER_LEVELS {
            assert_eq!(level_of_steer(steer_of_level(l)), l);
        }
        assert_eq!(level_of_steer(f64::NAN), 0);
        assert_eq!(level_of_steer(10.0), STEER_LEVELS);
    }
}
