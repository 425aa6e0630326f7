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

pub mod file;
pub mod report;

pub use file::{ArmsRaceFile, Round};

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
use crate::moo::{ConstBounds, Nsga2, Nsga2Config, Population, Problem, Space};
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
            .validate(&defender_space())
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
            input: key.input,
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
pub fn defender_space() -> Space<f64> {
    const BOUNDS: ConstBounds<f64> = ConstBounds::<f64>::new(&[0.0, 0.0], &[KAPPA_MAX, 1.0]);
    Space::of(BOUNDS)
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
        defender_space()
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
        defender_space(),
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
