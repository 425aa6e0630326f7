//! One evolve run of the deception problem (docs/MODEL.md, "Evolving the HLP"), shared by
//! `feint evolve`, `feint repro` and the page: the optimiser, the hypervolume history, when
//! to stop, and the final front as a [`FrontFile`]. The settings and their rules are
//! [`crate::deception::settings`].

use serde::{Deserialize, Serialize};

use crate::deception::front::{pack_genes, version_for, FrontFile, Member, FORMAT};
use crate::deception::problem::objectives_hypervolume;
use crate::deception::problem::DeceptionProblem;
use crate::deception::settings::{EvolveSettings, Objectives};
use crate::deception::starts::Stream;
use crate::deception::{Case, PENALTY};
use crate::learn::file::RuleBaseFile;
use crate::moo::{Evaluator, Nsga2, Population};

/// A short provenance string for the LLP file a run used.
pub fn llp_provenance(llp: &RuleBaseFile) -> String {
    format!(
        "llp-{} seed {} epochs {} W_I {} W_D {}",
        llp.speeds.name(),
        llp.seed,
        llp.epochs,
        llp.facl.weights.wi,
        llp.facl.weights.wd
    )
}

/// A resumable run: everything a checkpoint needs.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvolveState {
    pub settings: EvolveSettings,
    pub nsga: Nsga2<u8>,
    /// Normalised hypervolume after every generation so far.
    pub hypervolume: Vec<f64>,
    pub wall_s: f64,
}

impl EvolveState {
    /// A run that has evaluated nothing yet; the settings must pass
    /// [`EvolveSettings::validate`].
    pub fn new(settings: EvolveSettings) -> Result<Self, String> {
        settings.validate()?;
        let nsga = Nsga2::new(
            settings.nsga_config(),
            crate::deception::problem::hlp_space(),
            settings.starts.objectives.count(),
            settings.seed,
        )?;
        Ok(EvolveState {
            settings,
            nsga,
            hypervolume: Vec::new(),
            wall_s: 0.0,
        })
    }

    /// The deception problem of this run's case, with the LLPs of `llp`, played from the
    /// run's training starts.
    pub fn problem(&self, llp: &RuleBaseFile) -> Result<DeceptionProblem, String> {
        let s = &self.settings;
        let input = s.input;
        let case = Case::from_rule_base(llp, s.goal).with_defender(s.defender);
        if s.starts.is_paper() {
            return Ok(DeceptionProblem::new(case, input));
        }
        let starts = s
            .starts
            .dist
            .draw_set(&case, Stream::Train, s.starts.seed, s.starts.n)?
            .into_iter()
            .map(|(_, p)| p.start(case.true_goal))
            .collect();
        Ok(DeceptionProblem::with_starts(
            case,
            input,
            starts,
            s.starts.objectives,
        ))
    }

    /// The objectives this run minimises.
    pub fn objectives(&self) -> Objectives {
        self.settings.starts.objectives
    }

    /// The genomes to evaluate next, row-major ([`crate::deception::HLP_RULES`] genes
    /// each); asking again before telling returns the same genomes.
    pub fn ask(&mut self) -> &[u8] {
        self.nsga.ask_flat()
    }

    /// The objectives of the asked genomes (two per genome, same order), evaluated
    /// elsewhere in `wall_s` seconds: completes the generation and records its
    /// hypervolume and wall time.
    pub fn tell(&mut self, objectives: &[f64], wall_s: f64) -> Result<(), String> {
        self.nsga.tell_flat(objectives)?;
        self.record(wall_s);
        Ok(())
    }

    /// One generation evaluated by `eval`, its hypervolume recorded. The core reads no
    /// clock: a driver that times the step adds the time with [`EvolveState::add_wall_s`].
    pub fn step<E: Evaluator<Gene = u8>>(&mut self, eval: &E) -> Result<(), String> {
        self.nsga.next_generation(eval)?;
        self.record(0.0);
        Ok(())
    }

    /// Adds `wall_s` seconds to the run's wall time (ignored unless finite and positive).
    pub fn add_wall_s(&mut self, wall_s: f64) {
        if wall_s.is_finite() && wall_s > 0.0 {
            self.wall_s += wall_s;
        }
    }

    /// The hypervolume of the generation just completed, and its wall time.
    fn record(&mut self, wall_s: f64) {
        self.hypervolume
            .push(front_hypervolume(self.objectives(), self.nsga.population()));
        self.add_wall_s(wall_s);
    }

    /// Generations completed (the initial population is the first).
    pub fn generation(&self) -> usize {
        self.nsga.generation()
    }

    pub fn is_done(&self) -> bool {
        self.nsga.is_done()
    }

    /// The checkpoint text `feint evolve` writes after every generation.
    pub fn to_checkpoint(&self) -> Result<String, String> {
        serde_json::to_string(self).map_err(|e| format!("checkpoint: {e}"))
    }

    /// Read a checkpoint written by [`EvolveState::to_checkpoint`] and hold every value
    /// to its settings ([`EvolveState::validate`]); never panics, and says what is wrong
    /// with a damaged one.
    pub fn from_checkpoint(text: &str) -> Result<Self, String> {
        crate::format::check_size(text.len(), "checkpoint")?;
        let st: EvolveState =
            serde_json::from_str(text).map_err(|e| crate::format::json_error("checkpoint", &e))?;
        st.validate().map_err(|e| format!("checkpoint: {e}"))?;
        Ok(st)
    }

    /// Every value of the run against its settings, as [`FrontFile::validate`] holds a
    /// front: the optimiser is the one the settings make (configuration, seed, decision
    /// space), at most the budget of generations is complete, the history has one
    /// hypervolume per generation and the last is the population's, the evaluations are
    /// those of that many generations, the population is whole with objectives in
    /// [0, 1000] and the ranks of its non-dominated fronts, and the wall time is a time.
    /// So a run resumed from any state this accepts writes only files their loaders accept.
    pub fn validate(&self) -> Result<(), String> {
        let s = &self.settings;
        s.validate()?;
        let n = &self.nsga;
        if *n.config() != s.nsga_config() {
            return Err("the optimiser's configuration is not the one its settings make".into());
        }
        if n.seed() != s.seed {
            return Err(format!(
                "the optimiser's seed {} is not the settings' seed {}",
                n.seed(),
                s.seed
            ));
        }
        let n_obj = s.starts.objectives.count();
        if *n.space() != crate::deception::problem::hlp_space() || n.n_obj() != n_obj {
            return Err(format!(
                "the optimiser does not search the HLP's 2401 genes in {{1, 2, 3}} for {n_obj} objectives"
            ));
        }
        let g = n.generation();
        if g > s.gens as usize {
            return Err(format!(
                "generation {g} is past the budget of {} generations",
                s.gens
            ));
        }
        if self.hypervolume.len() != g {
            return Err(format!(
                "the hypervolume history holds {} values, but generation {g} is complete",
                self.hypervolume.len()
            ));
        }
        if let Some((k, h)) = self
            .hypervolume
            .iter()
            .enumerate()
            .find(|(_, h)| !(h.is_finite() && (0.0..=1.0).contains(*h)))
        {
            return Err(format!(
                "hypervolume {k} of the history is {h}, not in [0, 1]"
            ));
        }
        let c = n.config();
        let evaluations = match g as u64 {
            0 => 0,
            g => c.population as u64 + c.offspring as u64 * (g - 1),
        };
        if n.evaluations() != evaluations {
            return Err(format!(
                "{} evaluations, but {g} generations of population {} make {evaluations}",
                n.evaluations(),
                s.pop
            ));
        }
        let pop = n.population();
        let size = if g == 0 { 0 } else { c.population };
        if pop.len() != size {
            return Err(format!(
                "the population holds {} individuals, expected {size} after generation {g}",
                pop.len()
            ));
        }
        if let Some((k, x)) = pop.objectives_flat().iter().enumerate().find(|(k, x)| {
            let top = if n_obj == 3 && k % 3 == 0 {
                1.0
            } else {
                PENALTY
            };
            !(x.is_finite() && (0.0..=top).contains(*x))
        }) {
            return Err(format!(
                "objective {} of individual {} is {x}, not in [0, {}]",
                k % n_obj,
                k / n_obj,
                if n_obj == 3 && k % 3 == 0 { 1 } else { 1000 }
            ));
        }
        if let Some(i) = pop.crowding().iter().position(|d| d.is_nan() || *d < 0.0) {
            return Err(format!(
                "the crowding distance of individual {i} is {}, not a distance",
                pop.crowding()[i]
            ));
        }
        let fronts = crate::moo::sort::non_dominated_sort(pop.objectives_flat(), n_obj);
        if let Some(i) = (0..pop.len()).find(|&i| pop.ranks()[i] != fronts.ranks()[i]) {
            return Err(format!(
                "individual {i} has rank {}, but its objectives put it in front {}",
                pop.ranks()[i],
                fronts.ranks()[i]
            ));
        }
        if let Some(&last) = self.hypervolume.last() {
            let h = front_hypervolume(self.objectives(), pop);
            if last != h {
                return Err(format!(
                    "the last hypervolume of the history is {last}, the population's is {h}"
                ));
            }
        }
        if !(self.wall_s.is_finite() && self.wall_s >= 0.0) {
            return Err(format!(
                "wall_s must be a finite number of seconds >= 0, got {}",
                self.wall_s
            ));
        }
        Ok(())
    }

    pub fn front_file(&self) -> FrontFile {
        FrontFile {
            format: FORMAT.into(),
            version: version_for(&self.settings),
            code_version: env!("CARGO_PKG_VERSION").into(),
            settings: self.settings.clone(),
            hypervolume: self.hypervolume.clone(),
            evaluations: self.nsga.evaluations(),
            wall_s: self.wall_s,
            members: front_members(self.nsga.population()),
        }
    }
}

/// When a driver stops stepping a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Termination {
    /// At the settings' generation budget: the run is complete.
    Budget,
    /// After `after` generations of this call, or at the budget if that comes first: the
    /// state is left to be resumed.
    Pause { after: u32 },
}

impl Termination {
    /// Whether to stop once `this_call` generations were stepped in this call.
    pub fn is_reached(self, st: &EvolveState, this_call: u32) -> bool {
        st.is_done()
            || match self {
                Termination::Budget => false,
                Termination::Pause { after } => this_call >= after,
            }
    }
}

/// The normalised hypervolume of a population's first front for its objectives.
pub fn front_hypervolume(objectives: Objectives, pop: &Population<u8>) -> f64 {
    objectives_hypervolume(objectives, &pop.front_objectives()).unwrap_or(0.0)
}

/// The first front, one member per distinct objective vector (the first such member in
/// population order), sorted by `f1`, then `f2`, then `f3`.
pub fn front_members(pop: &Population<u8>) -> Vec<Member> {
    let mut members: Vec<Member> = Vec::new();
    for ind in pop.pareto_front() {
        let o = ind.objectives.to_vec();
        if !members.iter().any(|m| m.objectives == o) {
            members.push(Member {
                objectives: o,
                genes: pack_genes(ind.genome),
            });
        }
    }
    members.sort_by(|a, b| {
        a.objectives
            .iter()
            .zip(&b.objectives)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    members
}

/// Whether a member invaded ([`crate::deception::front::invaded`]).
pub fn invaded(m: &Member) -> bool {
    crate::deception::front::invaded(m)
}
