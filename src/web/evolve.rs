//! Evolve in the browser: the NSGA-II run that `www/lab/coordinator.js`
//! drives ask/tell, the evaluator each pool worker (`www/lab/worker.js`) owns, and the
//! `feint bench` workload for `cargo xtask bench-web`.
//!
//! The run is [`crate::experiment::evolve::EvolveState`], the same type `feint evolve`
//! steps, so the same settings and seed give the same front file (members and
//! hypervolume history) natively and in the page, whatever the number of workers: the
//! workers only compute objectives, and the coordinator puts them back by index.
//!
//! Coupling with JS: genomes cross the boundary row-major, [`GENES`] bytes each, and
//! objectives two per genome (`www/lab/pool.js` slices them the same way); the
//! checkpoint text of [`WebEvolve::checkpoint`] is what the page keeps in localStorage
//! (`www/lab/evolve.js`).

use serde::Serialize;
use serde_json::Value;
use wasm_bindgen::prelude::*;

use super::{install_panic_hook, js_error, to_js};
use crate::deception::front::{FrontFile, Member};
use crate::deception::problem::DeceptionProblem;
use crate::deception::settings::EvolveSettings;
use crate::deception::{Case, InputSet, HLP_RULES};
use crate::experiment::bench::{bench_workload, BenchWorkload};
use crate::experiment::evolve::{front_members, llp_provenance, EvolveState};
use crate::experiment::saved_run::{decode_checkpoint, encode_checkpoint};
use crate::game::{Goal, Speeds};
use crate::learn::file::RuleBaseFile;
use crate::moo::Evaluator;

/// Genes per genome (the HLP's rule count); `www/lab/pool.js` (`GENES`) slices by it.
pub const GENES: usize = HLP_RULES;
/// Objectives per genome (`[m, 1/d]`).
pub const OBJECTIVES: usize = 2;

fn parse_llp(json: &str, speeds: Option<Speeds>) -> Result<RuleBaseFile, JsError> {
    let llp = RuleBaseFile::parse(json).map_err(js_error)?;
    if let Some(s) = speeds {
        if llp.speeds != s {
            return Err(js_error(format!(
                "rule-base file: trained for {} speeds, but the run is for {s}",
                llp.speeds
            )));
        }
    }
    Ok(llp)
}

fn parse_seed(seed: &str) -> Result<u64, JsError> {
    seed.trim().parse::<u64>().map_err(|_| {
        js_error(format!(
            "seed must be a whole number from 0 to {}, got {seed:?}",
            u64::MAX
        ))
    })
}

/// The objectives of the deception problem for one case, in a pool worker.
#[wasm_bindgen]
pub struct WebEvaluator {
    problem: DeceptionProblem,
}

#[wasm_bindgen]
impl WebEvaluator {
    /// `llp_json` is a `feint-llp` file (its speed scenario is the case's); `goal` the true
    /// goal and `input` the HLP input set, both 1, 2 or 3.
    #[wasm_bindgen(constructor)]
    pub fn new(llp_json: &str, goal: u8, input: u8) -> Result<WebEvaluator, JsError> {
        install_panic_hook();
        let llp = parse_llp(llp_json, None)?;
        let goal = Goal::from_number(u32::from(goal)).map_err(js_error)?;
        let case = Case::from_rule_base(&llp, goal);
        let input = InputSet::from_number(input).map_err(js_error)?;
        Ok(WebEvaluator {
            problem: DeceptionProblem::new(case, input),
        })
    }

    /// Objectives of genomes given row-major ([`GENES`] genes in `{1, 2, 3}` each):
    /// [`OBJECTIVES`] values per genome, in the same order. The games run in the lanes
    /// engine's SIMD build, several at once; the objectives are those of one game at a
    /// time bit for bit.
    pub fn evaluate(&self, genes: &[u8]) -> Result<Vec<f64>, JsError> {
        check_genes(genes)?;
        let mut out = vec![0.0; genes.len() / GENES * OBJECTIVES];
        self.problem.evaluate_batch(genes, GENES, &mut out);
        Ok(out)
    }

    /// [`WebEvaluator::evaluate`] one game at a time, the engine the page used before
    /// the lanes: what `cargo xtask bench-web` times the lanes against.
    #[wasm_bindgen(js_name = evaluateOneAtATime)]
    pub fn evaluate_one_at_a_time(&self, genes: &[u8]) -> Result<Vec<f64>, JsError> {
        check_genes(genes)?;
        let mut out = Vec::with_capacity(genes.len() / GENES * OBJECTIVES);
        for g in genes.chunks_exact(GENES) {
            out.extend_from_slice(&self.problem.objectives(g));
        }
        Ok(out)
    }
}

/// Whole genomes of genes in `{1, 2, 3}`, or a sentence saying which gene is not.
fn check_genes(genes: &[u8]) -> Result<(), JsError> {
    if genes.len() % GENES != 0 {
        return Err(js_error(format!(
            "WebEvaluator: genes must come in whole genomes of {GENES}, got {}",
            genes.len()
        )));
    }
    if let Some(i) = genes.iter().position(|g| !(1..=3).contains(g)) {
        return Err(js_error(format!(
            "WebEvaluator: gene {} of genome {} is {}, genes must be 1, 2 or 3",
            i % GENES,
            i / GENES,
            genes[i]
        )));
    }
    Ok(())
}

/// A member of a front for JS: objectives and packed genes (the `feint-front` form).
#[derive(Serialize)]
struct MemberDto<'a> {
    f1: f64,
    f2: f64,
    genes: &'a str,
}

fn members_to_js(members: &[Member]) -> Result<JsValue, JsError> {
    let dto: Vec<MemberDto> = members
        .iter()
        .map(|m| MemberDto {
            f1: m.objectives[0],
            f2: m.objectives[1],
            genes: &m.genes,
        })
        .collect();
    to_js(&dto)
}

/// What the page shows of a front file: its settings and members.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct FrontDto<'a> {
    settings: &'a EvolveSettings,
    hypervolume: &'a [f64],
    evaluations: u64,
    wall_s: f64,
    members: Vec<MemberDto<'a>>,
    /// The file in canonical form (what exporting it again writes).
    json: String,
}

/// Check a `feint-front` file with the core's parser and return
/// `{settings, hypervolume, evaluations, wallS, members: [{f1, f2, genes}], json}`;
/// the error is the parser's sentence.
#[wasm_bindgen(js_name = checkFront)]
pub fn check_front(text: &str) -> Result<JsValue, JsError> {
    install_panic_hook();
    let f = FrontFile::parse(text).map_err(js_error)?;
    to_js(&FrontDto {
        settings: &f.settings,
        hypervolume: &f.hypervolume,
        evaluations: f.evaluations,
        wall_s: f.wall_s,
        members: f
            .members
            .iter()
            .map(|m| MemberDto {
                f1: m.objectives[0],
                f2: m.objectives[1],
                genes: &m.genes,
            })
            .collect(),
        json: f.to_json(),
    })
}

/// One NSGA-II run of the deception problem, driven ask/tell by the page's coordinator
/// worker while the pool evaluates.
#[wasm_bindgen]
pub struct WebEvolve {
    state: EvolveState,
}

#[wasm_bindgen]
impl WebEvolve {
    /// A new run, exactly as `feint evolve --speeds S --goal G --input N --pop P --gens G
    /// --crossover C --mutation M --seed S` with the same LLP file. `seed` is a decimal
    /// string (a u64 does not fit a JS number).
    #[wasm_bindgen(constructor)]
    pub fn new(
        speeds: &str,
        goal: u8,
        input: u8,
        pop: u32,
        gens: u32,
        crossover: f64,
        mutation: f64,
        seed: &str,
        llp_json: &str,
    ) -> Result<WebEvolve, JsError> {
        install_panic_hook();
        let speeds = Speeds::parse(speeds).map_err(js_error)?;
        let llp = parse_llp(llp_json, Some(speeds))?;
        let goal = Goal::from_number(u32::from(goal)).map_err(js_error)?;
        let settings = EvolveSettings {
            speeds,
            goal,
            input,
            pop,
            gens,
            crossover,
            mutation,
            seed: parse_seed(seed)?,
            llp: llp_provenance(&llp),
            defender: crate::belief::Defender::default(),
            starts: Default::default(),
        };
        let state = EvolveState::new(settings).map_err(js_error)?;
        Ok(WebEvolve { state })
    }

    /// A run continued from [`WebEvolve::checkpoint`] text; `llp_json` must be the LLP
    /// file it was started with (its provenance is checked).
    #[wasm_bindgen(js_name = fromCheckpoint)]
    pub fn from_checkpoint(text: &str, llp_json: &str) -> Result<WebEvolve, JsError> {
        install_panic_hook();
        let state = decode_checkpoint(text).map_err(js_error)?;
        let llp = parse_llp(llp_json, Some(state.settings.speeds))?;
        if llp_provenance(&llp) != state.settings.llp {
            return Err(js_error(format!(
                "saved run: it was started with the LLP \"{}\", not \"{}\"",
                state.settings.llp,
                llp_provenance(&llp)
            )));
        }
        Ok(WebEvolve { state })
    }

    /// The genomes to evaluate next, row-major ([`GENES`] each). Asking again before
    /// telling returns the same genomes.
    pub fn ask(&mut self) -> Vec<u8> {
        self.state.ask().to_vec()
    }

    /// The objectives of the asked genomes ([`OBJECTIVES`] each, same order); completes
    /// the generation, records its hypervolume and adds `wall_s` to the run's wall time.
    pub fn tell(&mut self, objectives: &[f64], wall_s: f64) -> Result<(), JsError> {
        self.state.tell(objectives, wall_s).map_err(js_error)
    }

    /// Completed generations (the initial population is the first).
    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> u32 {
        self.state.nsga.generation() as u32
    }

    /// The generation budget.
    #[wasm_bindgen(getter)]
    pub fn generations(&self) -> u32 {
        self.state.settings.gens
    }

    /// Games played so far (a JS number holds it exactly below 2^53).
    #[wasm_bindgen(getter)]
    pub fn evaluations(&self) -> f64 {
        self.state.nsga.evaluations() as f64
    }

    #[wasm_bindgen(getter, js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.state.is_done()
    }

    /// Wall time of the generations so far, s.
    #[wasm_bindgen(getter, js_name = wallS)]
    pub fn wall_s(&self) -> f64 {
        self.state.wall_s
    }

    /// Normalised hypervolume after every generation so far.
    pub fn hypervolume(&self) -> Vec<f64> {
        self.state.hypervolume.clone()
    }

    /// The current first front as `[{f1, f2, genes}]`, one member per distinct objective
    /// vector, sorted by f1 (what the front file will hold).
    pub fn front(&self) -> Result<JsValue, JsError> {
        members_to_js(&front_members(self.state.nsga.population()))
    }

    /// The settings as `feint-front` writes them, `{speeds, goal, input, pop, gens,
    /// crossover, mutation, seed, llp}`, except that `seed` is a string: a u64 does not fit
    /// a JS number.
    pub fn settings(&self) -> Result<JsValue, JsError> {
        let s = &self.state.settings;
        let mut v = serde_json::to_value(s).map_err(|e| js_error(format!("settings: {e}")))?;
        v["seed"] = Value::String(s.seed.to_string());
        to_js(&v)
    }

    /// The front so far as a `feint-front` file (what `feint evolve` writes at the end).
    #[wasm_bindgen(js_name = frontJson)]
    pub fn front_json(&self) -> String {
        self.state.front_file().to_json()
    }

    /// The whole run as compact text: the state `feint evolve` checkpoints, with every
    /// genome packed base-3 as in `feint-front` (five genes per byte instead of one per
    /// character), so that it fits in localStorage.
    pub fn checkpoint(&self) -> Result<String, JsError> {
        encode_checkpoint(&self.state).map_err(js_error)
    }
}

/// The bench workload of `feint bench` (`crate::experiment::bench`), for
/// `cargo xtask bench-web`: the same games natively and in the browser.
#[wasm_bindgen]
pub struct WebBench {
    workload: BenchWorkload,
}

/// What one timed run of the bench did; `checksum` keeps the work from being optimised away.
#[derive(Serialize)]
struct BenchDto {
    steps: f64,
    games: f64,
    checksum: f64,
}

#[wasm_bindgen]
impl WebBench {
    /// With the equal-speed LLP file when given (as `feint bench` does when the shipped
    /// policies are present), else the file-free pseudo-random LLPs.
    #[wasm_bindgen(constructor)]
    pub fn new(llp_json: Option<String>) -> Result<WebBench, JsError> {
        install_panic_hook();
        let workload = match llp_json {
            Some(text) => {
                let llp = parse_llp(&text, Some(Speeds::Equal))?;
                BenchWorkload::with_llps(Case::from_rule_base(&llp, Goal::ALL[0]))
            }
            None => BenchWorkload::new(),
        };
        Ok(WebBench { workload })
    }

    /// Play whole games until at least `steps` game steps were taken: `{steps, games, checksum}`.
    pub fn run(&self, steps: f64) -> Result<JsValue, JsError> {
        let r = bench_workload(&self.workload, steps.max(0.0) as u64);
        to_js(&BenchDto {
            steps: r.steps as f64,
            games: r.games as f64,
            checksum: r.checksum,
        })
    }

    pub fn describe(&self) -> String {
        self.workload.describe()
    }
}
