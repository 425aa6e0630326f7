//! The arms race (docs/MODEL.md, "The arms race"): rounds in which the invader's HLP is
//! evolved against the current defender, then the defender's parameters are tuned with
//! NSGA-II against the fronts just evolved.
//!
//! Round `r` (1-based):
//! 1. every case of [`ArmsRaceSettings::cases`] is evolved at the settings' budget against
//!    the round's defender; the members of the final fronts are the round's deceptive
//!    invaders;
//! 2. the tuned family, `bayes:kappa=K,forget=F` ([`defender_of`]), is searched by a
//!    real-coded NSGA-II on two minimised objectives: the fractions of the deceptive
//!    invaders and of the non-deceptive invaders (per speed scenario and goal of the
//!    cases, from the training starts of [`HonestStarts`]) that the defender does *not*
//!    stop. A game is stopped when it ends without invasion (capture or timeout);
//! 3. [`choose`] picks one member of the tuning front; it is the next round's defender,
//!    and is judged once more on as many non-deceptive invaders from held-out starts.
//!
//! Every seed is a child of the settings' seed, so a run is a function of its settings,
//! and a run resumed from its file after any completed round is the run that was not
//! interrupted. The core does the rounds' parts; the CLI joins them, runs the cases in
//! parallel and writes the file.

use serde::{Deserialize, Serialize};

use crate::belief::Defender;
use crate::deception::front::Member;
use crate::deception::problem::deception_hypervolume;
use crate::deception::settings::{EvolveSettings, Objectives, StartSettings};
use crate::deception::starts::{StartSpec, Stream};
use crate::deception::{play, play_from, Case, InputSet, InvaderHlp};
use crate::experiment::paper::evolve::{front_members, invaded, EvolveState};
use crate::game::{Goal, Outcome, Speeds, Start};
use crate::learn::file::RuleBaseFile;
use crate::moo::{Nsga2, Nsga2Config, Population, Problem, Space};
use crate::rng::child_seed;

/// The file's `format`.
pub const FORMAT: &str = "feint-arms-race";
/// The file's `version`.
pub const VERSION: u32 = 1;

/// The tuned parameters and their bounds: `kappa` in `[0, KAPPA_MAX]`, `forget` in `[0, 1]`.
pub const KAPPA_MAX: f64 = 10.0;

/// The speed scenarios of the race: those in which the paper's invader deceives.
pub const SPEEDS: [Speeds; 2] = [Speeds::Equal, Speeds::SuperiorInvader];

/// Everything a run depends on (with the LLP files): checked by [`ArmsRaceSettings::validate`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmsRaceSettings {
    pub seed: u64,
    /// The input sets evolved in each of the 6 (speed scenario, goal) pairs.
    pub inputs: Vec<u8>,
    /// The invader's evolve budget per case.
    pub pop: u32,
    pub gens: u32,
    /// The defender's tuning budget per round.
    pub defender_pop: u32,
    pub defender_gens: u32,
    /// The defender of round 1.
    pub first_defender: Defender,
    /// The LLP files' provenance ([`crate::experiment::paper::evolve::llp_provenance`]), per scenario of
    /// [`SPEEDS`].
    pub llp: Vec<String>,
    /// Where the non-deceptive invaders start. Absent in files of runs that played them
    /// from the test start alone, which read as before.
    #[serde(default = "HonestStarts::paper")]
    pub honest_starts: HonestStarts,
}

/// The non-deceptive invaders' starts (docs/MODEL.md, "The arms race"): per speed
/// scenario and goal, the first `n` starts of `dist`'s training stream for `seed` in the
/// tuning, and the first `n` of its held-out stream in the chosen defender's judgement.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HonestStarts {
    pub dist: StartSpec,
    pub seed: u64,
    pub n: u32,
}

impl HonestStarts {
    /// The test start alone: there every defender the tuning met stopped every
    /// non-deceptive invader, so that objective could not tell defenders apart.
    pub fn paper() -> Self {
        HonestStarts {
            dist: StartSpec::PAPER,
            seed: 0,
            n: 1,
        }
    }

    /// The bounds and rules of an evolve run's starts.
    pub fn validate(&self) -> Result<(), String> {
        StartSettings {
            dist: self.dist,
            seed: self.seed,
            n: self.n,
            objectives: Objectives::Paper,
        }
        .validate()
        .map_err(|e| format!("the non-deceptive invaders' starts: {e}"))
    }

    /// The starts of `stream` in `case`.
    fn draw(&self, case: &Case, stream: Stream) -> Result<Vec<Start>, String> {
        Ok(self
            .dist
            .draw_set(case, stream, self.seed, self.n)?
            .into_iter()
            .map(|(_, p)| p.start(case.true_goal))
            .collect())
    }
}

/// One case of the race.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CaseKey {
    pub speeds: Speeds,
    pub goal: Goal,
    pub input: InputSet,
}

impl ArmsRaceSettings {
    /// The settings' rules: input sets 1–3 without repeats, and budgets NSGA-II accepts.
    pub fn validate(&self) -> Result<(), String> {
        if self.inputs.is_empty() {
            return Err("the arms race needs at least one input set".into());
        }
        for (k, &i) in self.inputs.iter().enumerate() {
            InputSet::from_number(i)?;
            if self.inputs[..k].contains(&i) {
                return Err(format!("input set {i} is given twice"));
            }
        }
        if self.llp.len() != SPEEDS.len() {
            return Err(format!(
                "the arms race needs one LLP per speed scenario ({}), got {}",
                SPEEDS.len(),
                self.llp.len()
            ));
        }
        self.evolve_settings(self.cases()[0], self.first_defender, 0)?
            .validate()?;
        self.honest_starts.validate()?;
        self.tuning_config()
            .validate(&defender_space()?)
            .map_err(|e| format!("defender tuning: {e}"))?;
        Ok(())
    }

    /// The cases, scenario by scenario, goal by goal, then input set.
    pub fn cases(&self) -> Vec<CaseKey> {
        let mut v = Vec::new();
        for speeds in SPEEDS {
            for goal in Goal::ALL {
                for &i in &self.inputs {
                    if let Ok(input) = InputSet::from_number(i) {
                        v.push(CaseKey {
                            speeds,
                            goal,
                            input,
                        });
                    }
                }
            }
        }
        v
    }

    /// The evolve run of case number `case` in round `round` against `defender`.
    pub fn evolve_settings(
        &self,
        key: CaseKey,
        defender: Defender,
        seed: u64,
    ) -> Result<EvolveSettings, String> {
        let s = SPEEDS
            .iter()
            .position(|&x| x == key.speeds)
            .ok_or_else(|| format!("the arms race has no {} cases", key.speeds))?;
        Ok(EvolveSettings {
            speeds: key.speeds,
            goal: key.goal,
            input: key.input.number(),
            pop: self.pop,
            gens: self.gens,
            crossover: crate::deception::settings::Preset::PAPER.crossover,
            mutation: crate::deception::settings::Preset::PAPER.mutation,
            seed,
            llp: self.llp.get(s).cloned().unwrap_or_default(),
            defender,
            starts: Default::default(),
        })
    }

    /// The seed of case `case`'s evolve run in round `round` (1-based).
    pub fn evolve_seed(&self, round: u32, case: usize) -> u64 {
        child_seed(self.seed, (u64::from(round) << 32) | case as u64)
    }

    /// The seed of round `round`'s defender tuning.
    pub fn tuning_seed(&self, round: u32) -> u64 {
        child_seed(self.seed, (u64::from(round) << 32) | 0xFFFF_FFFF)
    }

    /// The defender's NSGA-II: the usual real-coded one at the settings' budget.
    pub fn tuning_config(&self) -> Nsga2Config {
        Nsga2Config::real_coded()
            .with_population(self.defender_pop as usize)
            .with_generations(self.defender_gens as usize)
    }
}

/// The tuned family's decision space: `[kappa, forget]`.
pub fn defender_space() -> Result<Space<f64>, String> {
    Space::new(vec![0.0, 0.0], vec![KAPPA_MAX, 1.0])
}

/// The defender of the tuned family at `genes = [kappa, forget]` (clamped to the space).
pub fn defender_of(genes: &[f64]) -> Defender {
    let g = |k: usize, hi: f64| genes.get(k).copied().unwrap_or(0.0).clamp(0.0, hi);
    Defender::Bayes {
        kappa: g(0, KAPPA_MAX),
        forget: g(1, 1.0),
    }
}

/// One case's evolve run to the end, on the calling thread (the lanes engine where the
/// CPU has it and the defender is eq. 13's): the final front.
pub fn evolve_front(llp: &RuleBaseFile, settings: EvolveSettings) -> Result<Vec<Member>, String> {
    let mut st = EvolveState::new(settings)?;
    let problem = st.problem(llp)?;
    while !st.is_done() {
        st.step(&problem)?;
    }
    Ok(front_members(st.nsga.population()))
}

/// The games a defender is judged on: the deceptive invaders of the round's fronts, by
/// case, and the non-deceptive invader of each (scenario, goal) from its training starts;
/// and, apart, from its held-out starts.
pub struct DefenderProblem {
    deceptive: Vec<(Case, Vec<InvaderHlp>)>,
    honest: Vec<(Case, Vec<Start>)>,
    held_out: Vec<(Case, Vec<Start>)>,
    n_deceptive: usize,
}

/// What a defender stops: fractions of the deceptive and of the non-deceptive invaders.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Score {
    pub deceptive_stopped: f64,
    pub honest_stopped: f64,
}

impl DefenderProblem {
    /// The problem of the fronts `fronts` (one per case of `keys`), played with the LLPs
    /// `llps` (one per scenario of [`SPEEDS`]), the non-deceptive invaders from `starts`.
    pub fn new(
        llps: &[RuleBaseFile],
        keys: &[CaseKey],
        fronts: &[Vec<Member>],
        starts: &HonestStarts,
    ) -> Result<Self, String> {
        let llp = |s: Speeds| {
            SPEEDS
                .iter()
                .position(|&x| x == s)
                .and_then(|k| llps.get(k))
                .ok_or_else(|| format!("no LLP for {s}"))
        };
        let mut deceptive = Vec::new();
        let mut honest: Vec<(Case, Vec<Start>)> = Vec::new();
        let mut held_out = Vec::new();
        let mut n_deceptive = 0;
        for (key, front) in keys.iter().zip(fronts) {
            let case = Case::from_rule_base(llp(key.speeds)?, key.goal);
            let hlps = front
                .iter()
                .map(|m| {
                    InvaderHlp::fuzzy(key.input, crate::deception::front::unpack_genes(&m.genes)?)
                })
                .collect::<Result<Vec<_>, _>>()?;
            n_deceptive += hlps.len();
            if !honest
                .iter()
                .any(|(c, _)| c.speeds == case.speeds && c.true_goal == case.true_goal)
            {
                honest.push((case.clone(), starts.draw(&case, Stream::Train)?));
                held_out.push((case.clone(), starts.draw(&case, Stream::HeldOut)?));
            }
            deceptive.push((case, hlps));
        }
        Ok(DefenderProblem {
            deceptive,
            honest,
            held_out,
            n_deceptive,
        })
    }

    /// Deceptive invaders (front members) judged.
    pub fn deceptive_games(&self) -> usize {
        self.n_deceptive
    }

    /// Non-deceptive invaders judged (games: one per training start of each scenario
    /// and goal).
    pub fn honest_games(&self) -> usize {
        self.honest.iter().map(|(_, s)| s.len()).sum()
    }

    /// What `defender` stops.
    pub fn score(&self, defender: Defender) -> Score {
        let stopped = |case: &Case, hlp: &InvaderHlp| {
            (play(case, hlp, false).outcome != Outcome::Invasion) as u32
        };
        let mut dec = 0;
        for (case, hlps) in &self.deceptive {
            let case = case.clone().with_defender(defender);
            dec += hlps.iter().map(|h| stopped(&case, h)).sum::<u32>();
        }
        Score {
            deceptive_stopped: fraction(dec, self.n_deceptive),
            honest_stopped: honest_stopped(&self.honest, defender),
        }
    }

    /// The fraction of the non-deceptive invaders from the held-out starts that
    /// `defender` stops.
    pub fn held_out_honest_stopped(&self, defender: Defender) -> f64 {
        honest_stopped(&self.held_out, defender)
    }
}

fn fraction(k: u32, n: usize) -> f64 {
    if n == 0 {
        0.0
    } else {
        k as f64 / n as f64
    }
}

/// The fraction of the non-deceptive invaders of `games` that `defender` stops.
fn honest_stopped(games: &[(Case, Vec<Start>)], defender: Defender) -> f64 {
    let mut stopped = 0;
    let mut n = 0;
    for (case, starts) in games {
        let case = case.clone().with_defender(defender);
        for s in starts {
            let r = play_from(&case, s, &InvaderHlp::NonDeceptive, false);
            stopped += (r.outcome != Outcome::Invasion) as u32;
            n += 1;
        }
    }
    fraction(stopped, n)
}

impl Problem for DefenderProblem {
    type Gene = f64;

    fn space(&self) -> Space<f64> {
        match defender_space() {
            Ok(s) => s,
            Err(e) => panic!("DefenderProblem::space: {e}"),
        }
    }

    fn n_obj(&self) -> usize {
        2
    }

    fn evaluate(&self, x: &[f64], f: &mut [f64]) {
        let s = self.score(defender_of(x));
        f[0] = 1.0 - s.deceptive_stopped;
        f[1] = 1.0 - s.honest_stopped;
    }
}

/// A new tuning run of round `round`.
pub fn tuning_run(settings: &ArmsRaceSettings, round: u32) -> Result<Nsga2<f64>, String> {
    Nsga2::new(
        settings.tuning_config(),
        defender_space()?,
        2,
        settings.tuning_seed(round),
    )
}

/// One defender of a tuning front.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tuned {
    pub defender: Defender,
    pub kappa: f64,
    pub forget: f64,
    #[serde(flatten)]
    pub score: Score,
}

/// The first front of a finished tuning run, one member per distinct objective vector
/// (the first in population order), in population order.
pub fn tuning_front(pop: &Population<f64>) -> Vec<Tuned> {
    let mut v: Vec<Tuned> = Vec::new();
    for ind in pop.pareto_front() {
        let d = defender_of(ind.genome);
        let score = Score {
            deceptive_stopped: 1.0 - ind.objectives[0],
            honest_stopped: 1.0 - ind.objectives[1],
        };
        if v.iter().any(|t| t.score == score) {
            continue;
        }
        if let Defender::Bayes { kappa, forget } = d {
            v.push(Tuned {
                defender: d,
                kappa,
                forget,
                score,
            });
        }
    }
    v
}

/// The next round's defender among a tuning front: the most invaders stopped,
/// deceptive and non-deceptive fractions summed with equal weight; ties go to the more
/// non-deceptive invaders stopped, then the smaller `kappa`, then the smaller `forget`.
pub fn choose(front: &[Tuned]) -> Option<usize> {
    (0..front.len()).min_by(|&a, &b| {
        let (x, y) = (&front[a], &front[b]);
        let sum = |t: &Tuned| t.score.deceptive_stopped + t.score.honest_stopped;
        sum(y)
            .total_cmp(&sum(x))
            .then(y.score.honest_stopped.total_cmp(&x.score.honest_stopped))
            .then(x.kappa.total_cmp(&y.kappa))
            .then(x.forget.total_cmp(&y.forget))
    })
}

/// The invader's side of a round: its fronts against the defender they were evolved
/// against.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InvaderSide {
    pub cases: u32,
    /// Cases in which some member invades.
    pub cases_invaded: u32,
    /// Front members (deceptive invaders), and those that invade.
    pub members: u32,
    pub members_invading: u32,
    /// `members_invading / members`.
    pub success_rate: f64,
    /// Mean normalised hypervolume of the fronts.
    pub mean_hypervolume: f64,
}

impl InvaderSide {
    pub fn of(fronts: &[Vec<Member>]) -> Result<Self, String> {
        let mut s = InvaderSide {
            cases: fronts.len() as u32,
            cases_invaded: 0,
            members: 0,
            members_invading: 0,
            success_rate: 0.0,
            mean_hypervolume: 0.0,
        };
        for f in fronts {
            let inv = f.iter().filter(|m| invaded(m)).count() as u32;
            s.cases_invaded += (inv > 0) as u32;
            s.members += f.len() as u32;
            s.members_invading += inv;
            let o: Vec<[f64; 2]> = f.iter().map(|m| m.pair()).collect();
            s.mean_hypervolume += deception_hypervolume(&o)?;
        }
        if s.members > 0 {
            s.success_rate = s.members_invading as f64 / s.members as f64;
        }
        if s.cases > 0 {
            s.mean_hypervolume /= s.cases as f64;
        }
        Ok(s)
    }
}

/// One round, as the file records it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Round {
    /// 1-based.
    pub round: u32,
    /// The defender the invader was evolved against.
    pub defender: Defender,
    pub invader: InvaderSide,
    /// What the round's defender stops of the fronts evolved against it, and of the
    /// non-deceptive invaders.
    pub before: Score,
    /// The tuning front (the defender's Pareto front of the round).
    pub tuning_front: Vec<Tuned>,
    /// The chosen member: the next round's defender.
    pub tuned: Tuned,
    /// The fraction of the non-deceptive invaders from the held-out starts that the
    /// chosen member stops. Absent in files of runs without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub held_out_honest_stopped: Option<f64>,
    /// Wall time of the round (s).
    pub wall_s: f64,
}

/// A line of the figure: colour, label, points.
type Series<'a> = (&'a str, &'a str, Vec<(f64, f64)>);

/// A defender for a table: the name, and the tuned family's parameters to 3 decimals
/// (the file has them in full).
fn short(d: &Defender) -> String {
    match d {
        Defender::Bayes { kappa, forget } => {
            format!("`bayes` kappa {kappa:.3}, forget {forget:.3}")
        }
        d => format!("`{d}`"),
    }
}

/// An arms-race file: the settings and the rounds done, written after every round.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmsRaceFile {
    pub format: String,
    pub version: u32,
    pub settings: ArmsRaceSettings,
    pub rounds: Vec<Round>,
}

impl ArmsRaceFile {
    pub fn new(settings: ArmsRaceSettings) -> Self {
        ArmsRaceFile {
            format: FORMAT.into(),
            version: VERSION,
            settings,
            rounds: Vec::new(),
        }
    }

    /// The defender of the next round to run.
    pub fn next_defender(&self) -> Defender {
        self.rounds
            .last()
            .map(|r| r.tuned.defender)
            .unwrap_or(self.settings.first_defender)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Read a file written by [`ArmsRaceFile::to_json`]; the rounds must be numbered 1, 2,
    /// … and each must be played against the defender the round before chose.
    pub fn parse(text: &str) -> Result<Self, String> {
        let f: ArmsRaceFile =
            crate::format::parse_versioned(text, "arms-race file", FORMAT, VERSION)?;
        f.settings
            .validate()
            .map_err(|e| format!("arms-race file: {e}"))?;
        let mut defender = f.settings.first_defender;
        for (k, r) in f.rounds.iter().enumerate() {
            if r.round as usize != k + 1 {
                return Err(format!(
                    "arms-race file: round {} is number {} in the file",
                    r.round,
                    k + 1
                ));
            }
            if r.defender != defender {
                return Err(format!(
                    "arms-race file: round {} is played against {}, but the round before chose {defender}",
                    r.round, r.defender
                ));
            }
            defender = r.tuned.defender;
        }
        Ok(f)
    }

    /// The rounds as a Markdown table.
    pub fn table_md(&self) -> String {
        let mut md = String::from(
            "| round | defender played | cases invaded | invader success | its stopped (deceptive / non-deceptive) | tuned defender | tuned stops (deceptive / non-deceptive) | tuned stops non-deceptive, held-out starts | tuning front |\n|---|---|---|---|---|---|---|---|---|\n",
        );
        for r in &self.rounds {
            md.push_str(&format!(
                "| {} | {} | {}/{} | {:.3} ({}/{}) | {:.3} / {:.3} | {} | {:.3} / {:.3} | {} | {} |\n",
                r.round,
                short(&r.defender),
                r.invader.cases_invaded,
                r.invader.cases,
                r.invader.success_rate,
                r.invader.members_invading,
                r.invader.members,
                r.before.deceptive_stopped,
                r.before.honest_stopped,
                short(&r.tuned.defender),
                r.tuned.score.deceptive_stopped,
                r.tuned.score.honest_stopped,
                r.held_out_honest_stopped
                    .map_or("–".to_string(), |x| format!("{x:.3}")),
                r.tuning_front.len()
            ));
        }
        md
    }

    /// Both sides' success per round (SVG): the invader's (members that invade the
    /// defender they were evolved against), and the tuned defender's (deceptive invaders
    /// of the round it stops, and non-deceptive ones).
    pub fn figure(&self) -> String {
        use crate::experiment::svg::{Figure, Panel, DEFENDER, GOAL, INVADER};
        // Ticks at quarters of the x range: a range of a multiple of 4 rounds puts them on
        // whole rounds.
        let n = self.rounds.len().max(1) as f64;
        let xmax = 4.0 * ((n + 1.0) / 4.0).ceil();
        let mut fig = Figure::new(760.0, 440.0);
        let p = fig.panel(
            Panel {
                x: 70.0,
                y: 40.0,
                w: 640.0,
                h: 300.0,
                xr: (0.0, xmax),
                yr: (0.0, 1.0),
            },
            "Arms race: each side's success per round",
            "round",
            "fraction of games",
        );
        let series = |f: &dyn Fn(&Round) -> f64| -> Vec<(f64, f64)> {
            self.rounds.iter().map(|r| (r.round as f64, f(r))).collect()
        };
        let lines: [Series; 3] = [
            (
                INVADER,
                "invader: its members that invade the defender played",
                series(&|r| r.invader.success_rate),
            ),
            (
                DEFENDER,
                "tuned defender: those members it stops",
                series(&|r| r.tuned.score.deceptive_stopped),
            ),
            (
                GOAL,
                "tuned defender: non-deceptive invaders it stops",
                series(&|r| r.tuned.score.honest_stopped),
            ),
        ];
        for (colour, _, pts) in &lines {
            fig.line(&p, pts, colour, 2.0, None);
            for &(x, y) in pts {
                fig.circle(&p, x, y, 3.0, true, colour, colour);
            }
        }
        let held_out: Vec<(f64, f64)> = self
            .rounds
            .iter()
            .filter_map(|r| Some((r.round as f64, r.held_out_honest_stopped?)))
            .collect();
        fig.line(&p, &held_out, GOAL, 1.5, Some("4 2"));
        // The parameters of the defender each round played, where it is the tuned family.
        let param = |f: &dyn Fn(f64, f64) -> f64| -> Vec<(f64, f64)> {
            self.rounds
                .iter()
                .filter_map(|r| match r.defender {
                    Defender::Bayes { kappa, forget } => Some((r.round as f64, f(kappa, forget))),
                    _ => None,
                })
                .collect()
        };
        const MUTED: &str = "#777777";
        fig.line(&p, &param(&|_, f| f), MUTED, 1.2, Some("6 3"));
        fig.line(&p, &param(&|k, _| k / KAPPA_MAX), MUTED, 1.2, Some("1 3"));
        let items: Vec<(&str, &str)> = lines.iter().map(|(c, l, _)| (*c, *l)).collect();
        fig.legend(70.0, 380.0, &items[..2]);
        let mut row = items[2..].to_vec();
        if !held_out.is_empty() {
            row.push((GOAL, "the same from held-out starts (dashed)"));
        }
        fig.legend(70.0, 402.0, &row);
        fig.legend(
            70.0,
            424.0,
            &[(
                MUTED,
                "defender played: forget (dashed), kappa / 10 (dotted)",
            )],
        );
        fig.finish()
    }

    /// The ranges over the rounds, in one paragraph: the invader's success, what each
    /// round's defender stopped of the fronts evolved against it, what the tuned one
    /// stopped of them.
    pub fn summary(&self) -> Option<String> {
        let range = |f: &dyn Fn(&Round) -> f64| {
            let v = self.rounds.iter().map(f);
            let lo = v.clone().fold(f64::INFINITY, f64::min);
            let hi = v.fold(f64::NEG_INFINITY, f64::max);
            (lo, hi)
        };
        if self.rounds.is_empty() {
            return None;
        }
        let inv = range(&|r| r.invader.success_rate);
        let cases = range(&|r| r.invader.cases_invaded as f64);
        let before = range(&|r| r.before.deceptive_stopped);
        let tuned = range(&|r| r.tuned.score.deceptive_stopped);
        let honest = range(&|r| r.tuned.score.honest_stopped);
        let forget = range(&|r| r.tuned.forget);
        let held_out = if self
            .rounds
            .iter()
            .all(|r| r.held_out_honest_stopped.is_some())
        {
            let h = range(&|r| r.held_out_honest_stopped.unwrap_or(0.0));
            format!(" ({:.3}–{:.3} from the held-out starts)", h.0, h.1)
        } else {
            String::new()
        };
        Some(format!(
            "Over the {} rounds: the invader invades in {:.0}–{:.0} of {} cases, with {:.3}–{:.3} of its front members; the defender each round played stops {:.3}–{:.3} of the invaders evolved against it; the tuned defender stops {:.3}–{:.3} of them and {:.3}–{:.3} of the non-deceptive invaders{held_out}; the tuned `forget` ranges over {:.3}–{:.3}.",
            self.rounds.len(),
            cases.0,
            cases.1,
            self.rounds[0].invader.cases,
            inv.0,
            inv.1,
            before.0,
            before.1,
            tuned.0,
            tuned.1,
            honest.0,
            honest.1,
            forget.0,
            forget.1
        ))
    }

    /// The report's section: what was run, the table, the figure at `figure`.
    pub fn section_md(&self, figure: &str) -> String {
        let s = &self.settings;
        let wall: f64 = self.rounds.iter().map(|r| r.wall_s).sum();
        let inputs: Vec<String> = s.inputs.iter().map(|i| i.to_string()).collect();
        let pairs = s.cases().len() / s.inputs.len().max(1);
        let h = &s.honest_starts;
        let honest = if *h == HonestStarts::paper() {
            format!("the {pairs} non-deceptive invaders (test start)")
        } else {
            format!(
                "{} non-deceptive invaders ({} per speed scenario and goal, from the first {} `{}` starts of the training stream, seed {})",
                pairs * h.n as usize,
                h.n,
                h.n,
                h.dist,
                h.seed
            )
        };
        let mut md = format!(
            "Each round evolves the invader's HLP in {} cases (equal and superior-invader speeds, 3 goals, input sets {}; population {}, {} generations) against the round's defender, then tunes the defender `bayes:kappa=K,forget=F` (docs/MODEL.md, The arms race) with NSGA-II (population {}, {} generations) on the fractions of the round's deceptive invaders and of {honest} it stops. The defender with the most of both, summed, plays the next round; it is judged again on as many non-deceptive invaders from the held-out stream. Round 1 plays `{}`. Seed {}; {} rounds in {:.0} s. `feint study arms-race --out docs/repro` makes `docs/repro/arms-race.json`; `feint repro --use-shipped-fronts --out docs/repro` puts it here.\n\n",
            s.cases().len(),
            inputs.join(", "),
            s.pop,
            s.gens,
            s.defender_pop,
            s.defender_gens,
            s.first_defender,
            s.seed,
            self.rounds.len(),
            wall
        );
        md.push_str(&self.table_md());
        if let Some(sum) = self.summary() {
            md.push('\n');
            md.push_str(&sum);
            md.push('\n');
        }
        md.push_str(&format!("\n![Arms race]({figure})\n"));
        md
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tuned(dec: f64, hon: f64, kappa: f64, forget: f64) -> Tuned {
        Tuned {
            defender: Defender::Bayes { kappa, forget },
            kappa,
            forget,
            score: Score {
                deceptive_stopped: dec,
                honest_stopped: hon,
            },
        }
    }

    #[test]
    fn the_choice_sums_then_prefers_the_honest_then_small_parameters() {
        let f = [
            tuned(0.5, 1.0, 3.0, 0.1),
            tuned(0.9, 0.5, 1.0, 0.1),
            tuned(0.75, 0.75, 2.0, 0.1),
        ];
        // Sums 1.5, 1.4, 1.5: the tie goes to more non-deceptive stops.
        assert_eq!(choose(&f), Some(0));
        let g = [tuned(0.5, 1.0, 3.0, 0.2), tuned(0.5, 1.0, 3.0, 0.1)];
        assert_eq!(choose(&g), Some(1));
        assert_eq!(choose(&[]), None);
    }

    #[test]
    fn genes_map_into_the_family() {
        assert_eq!(
            defender_of(&[2.5, 0.25]),
            Defender::Bayes {
                kappa: 2.5,
                forget: 0.25
            }
        );
        assert_eq!(
            defender_of(&[-1.0, 7.0]),
            Defender::Bayes {
                kappa: 0.0,
                forget: 1.0
            }
        );
    }
}
