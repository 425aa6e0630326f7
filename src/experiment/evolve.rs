//! One evolve run of the deception problem (SPEC §7), shared by `feint evolve`,
//! `feint repro` and the page: settings, the optimiser, the hypervolume history, and the
//! final front as a [`FrontFile`].

use serde::{Deserialize, Serialize};

use crate::deception::front::{pack_genes, EvolveSettings, FrontFile, Member, FORMAT, VERSION};
use crate::deception::problem::DeceptionProblem;
use crate::deception::{Case, InputSet, PENALTY};
use crate::learn::file::RuleBaseFile;
use crate::moo::{
    deception_hypervolume, Crossover, InsertionMutation, Mutation, Nsga2, Nsga2Config, Population,
    UniformCrossover,
};

/// The case a front belongs to, from the LLP file of its speed scenario.
pub fn case_for(llp: &RuleBaseFile, goal: u8) -> Result<Case, String> {
    if !(1..=3).contains(&goal) {
        return Err(format!("goal must be 1, 2 or 3, got {goal}"));
    }
    let (invader_llp, defender_llp) = llp.controllers();
    Ok(Case {
        speeds: llp.speeds,
        true_goal: (goal - 1) as usize,
        invader_llp,
        defender_llp,
    })
}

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

/// The optimiser's configuration for the settings (the paper's operators, SPEC §7).
pub fn nsga_config(s: &EvolveSettings) -> Nsga2Config {
    Nsga2Config {
        crossover: Crossover::Uniform(UniformCrossover::new(s.crossover)),
        mutations: vec![Mutation::Insertion(InsertionMutation { prob: s.mutation })],
        ..Nsga2Config::paper()
            .with_population(s.pop as usize)
            .with_generations(s.gens as usize)
    }
}

/// A resumable run: everything a checkpoint needs.
#[derive(Serialize, Deserialize)]
pub struct EvolveState {
    pub settings: EvolveSettings,
    pub nsga: Nsga2<u8>,
    /// Normalised hypervolume after every generation so far.
    pub hypervolume: Vec<f64>,
    pub wall_s: f64,
}

impl EvolveState {
    pub fn new(settings: EvolveSettings) -> Result<Self, String> {
        InputSet::from_number(settings.input)?;
        let c = nsga_config(&settings);
        let space = crate::moo::Space::uniform(crate::deception::HLP_RULES, 1u8, 3u8)?;
        let nsga = Nsga2::new(c, space, 2, settings.seed)?;
        Ok(EvolveState {
            settings,
            nsga,
            hypervolume: Vec::new(),
            wall_s: 0.0,
        })
    }

    pub fn problem(&self, llp: &RuleBaseFile) -> Result<DeceptionProblem, String> {
        let input = InputSet::from_number(self.settings.input)?;
        Ok(DeceptionProblem::new(
            case_for(llp, self.settings.goal)?,
            input,
        ))
    }

    /// Record the hypervolume of the generation just told.
    pub fn record(&mut self) {
        self.hypervolume
            .push(front_hypervolume(self.nsga.population()));
    }

    pub fn is_done(&self) -> bool {
        self.nsga.is_done()
    }

    /// The checkpoint text `feint evolve` writes after every generation.
    pub fn to_checkpoint(&self) -> Result<String, String> {
        serde_json::to_string(self).map_err(|e| format!("checkpoint: {e}"))
    }

    /// Read a checkpoint written by [`EvolveState::to_checkpoint`]; never panics, and says
    /// what is wrong with a damaged one.
    pub fn from_checkpoint(text: &str) -> Result<Self, String> {
        crate::format::check_size(text.len(), "checkpoint")?;
        serde_json::from_str(text).map_err(|e| {
            if e.is_eof() {
                format!("checkpoint: the text ends too early, the file looks truncated ({e})")
            } else {
                format!("checkpoint: {e}")
            }
        })
    }

    pub fn front_file(&self) -> FrontFile {
        FrontFile {
            format: FORMAT.into(),
            version: VERSION,
            code_version: env!("CARGO_PKG_VERSION").into(),
            settings: self.settings.clone(),
            hypervolume: self.hypervolume.clone(),
            evaluations: self.nsga.evaluations(),
            wall_s: self.wall_s,
            members: front_members(self.nsga.population()),
        }
    }
}

/// The normalised deception hypervolume of a population's first front.
pub fn front_hypervolume(pop: &Population<u8>) -> f64 {
    deception_hypervolume(&pop.front_objectives()).unwrap_or(0.0)
}

/// The first front, one member per distinct objective vector (the first such member in
/// population order), sorted by `f1` then `f2`.
pub fn front_members(pop: &Population<u8>) -> Vec<Member> {
    let mut members: Vec<Member> = Vec::new();
    for ind in pop.pareto_front() {
        let o = [ind.objectives[0], ind.objectives[1]];
        if !members.iter().any(|m| m.objectives == o) {
            members.push(Member {
                objectives: o,
                genes: pack_genes(ind.genome),
            });
        }
    }
    members.sort_by(|a, b| {
        a.objectives[0]
            .total_cmp(&b.objectives[0])
            .then(a.objectives[1].total_cmp(&b.objectives[1]))
    });
    members
}

/// Whether a member invaded (its objectives are not the penalty).
pub fn invaded(m: &Member) -> bool {
    m.objectives[0] < PENALTY
}
