//! `feint repro`: every table and figure of the paper, for all 27 cases, into one folder.
//!
//! The runner evolves the plan's runs (all, or one shard's), reads the report's inputs,
//! calls `experiment::report::build` and writes what it returns; `--merge` does the same
//! from the shards' folders. It formats no report section.

mod merge;
mod plan;

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::ProgressBar;

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::settings::{Objectives, Preset};
use feint::deception::starts::StartSpec;
use feint::deception::InputSet;
use feint::experiment::report::inputs::{SHIPPED_ARMS_RACE, SHIPPED_ROBUST_LIMITS, SHIPPED_STUDY};
use feint::experiment::report::{build, Report, ReportInputs};
use feint::experiment::robustness::HeldOut;
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;

use feint::experiment::report::plan::{Plan, RunId, Shard, ShardFile, SHARD_FILE, SHARD_FORMAT};

use crate::evolve::{evolve, Args as EvolveArgs};
use crate::io::write_atomic;
use crate::policies::{load_llp, Disk, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    /// A small budget (population 24, 6 generations) for tests.
    #[arg(long)]
    quick: bool,
    /// Output folder: REPORT.md, results.json, figures/*.svg, fronts/*.json (created,
    /// with any missing parents).
    #[arg(long)]
    out: PathBuf,
    /// Folder with the LLP files (and the fronts, with --use-shipped-fronts).
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// Report on the fronts in <policies>/fronts instead of evolving new ones.
    #[arg(long)]
    use_shipped_fronts: bool,
    /// Override the population (default: the paper's 1000, or 24 with --quick).
    #[arg(long)]
    pop: Option<u32>,
    /// Override the generations (default: the paper's 400, or 6 with --quick).
    #[arg(long)]
    gens: Option<u32>,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The deceivability study to report on (`feint study deceivability`); its section
    /// says how to make it when the file is missing. Calibration files
    /// (`feint study calibrate`) beside it are reported too.
    #[arg(long, default_value = SHIPPED_STUDY)]
    study: PathBuf,
    /// The defender every game is played against and every front evolved against,
    /// NAME[:k=v,...]; its fronts are <policies>/fronts/<defender>/ with
    /// --use-shipped-fronts, and are written to <out>/fronts/<defender>/.
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease")]
    defender: Defender,
    /// The arms race to report on (`feint study arms-race`); its section says how to make
    /// it when the file is missing.
    #[arg(long, default_value = SHIPPED_ARMS_RACE)]
    arms_race: PathBuf,
    /// The study of what limits the robust fronts to report on (`feint study
    /// robust-limits`); its section says how to make it when the file is missing.
    #[arg(long, default_value = SHIPPED_ROBUST_LIMITS)]
    robust_limits: PathBuf,
    /// Also evolve a robust front of every case into <out>/fronts/robust/ (many training
    /// starts, the robust objectives; docs/MODEL.md, "Evolving over many starts"), and
    /// judge it on held-out starts. With --use-shipped-fronts only the robust runs are
    /// evolved.
    #[arg(long)]
    robust: bool,
    /// Override the robust runs' population (default: the shipped robust fronts').
    #[arg(long, requires = "robust")]
    robust_pop: Option<u32>,
    /// Override the robust runs' generations.
    #[arg(long, requires = "robust")]
    robust_gens: Option<u32>,
    /// Override the robust runs' number of training starts.
    #[arg(long, requires = "robust")]
    robust_starts: Option<u32>,
    /// How many held-out starts each invader of the held-out table plays.
    #[arg(long, default_value_t = HeldOut::DEFAULT.starts, value_parser = clap::value_parser!(u32).range(1..=i64::from(HeldOut::MAX_TABLE_STARTS)))]
    held_out: u32,
    /// Run only shard K of N (1 <= K <= N) of the evolve runs: every N-th from the K-th.
    /// Writes their fronts and <out>/shard.json; --merge makes the report.
    #[arg(long, value_parser = Shard::parse, value_name = "K/N")]
    shard: Option<Shard>,
    /// Assemble the report into --out from the folders of all the shards of one run
    /// (their budget comes from their shard.json).
    #[arg(long, num_args = 1.., value_name = "DIR", conflicts_with_all = ["shard", "quick", "use_shipped_fronts", "pop", "gens", "seed", "defender", "robust", "held_out"])]
    merge: Vec<PathBuf>,
}

pub fn run(a: Args) -> Result<(), String> {
    let t0 = Instant::now();
    let c0 = crate::cpu::Reading::process();
    crate::io::check_out_folder(&a.out)?;
    if !a.merge.is_empty() {
        return merge::merge(&a, t0, c0);
    }
    let plan = plan::of(&a)?;
    let llps = Speeds::ALL
        .iter()
        .map(|&s| load_llp(&a.policies, s))
        .collect::<Result<Vec<_>, _>>()?;
    let runs = plan.runs();
    if let Some(shard) = a.shard {
        if runs.is_empty() {
            return Err(
                "--shard splits the evolve runs, and --use-shipped-fronts without --robust has none"
                    .into(),
            );
        }
        let mine: Vec<RunId> = runs
            .iter()
            .enumerate()
            .filter(|(i, _)| shard.owns(*i))
            .map(|(_, r)| *r)
            .collect();
        // A re-run shard starts from nothing: its manifest goes first, and is written again
        // only when every front of it is.
        std::fs::remove_file(a.out.join(SHARD_FILE)).ok();
        for r in &mine {
            evolve_run(&plan, *r, &llps[r.si], &a.policies, &a.out)?;
        }
        let file = ShardFile {
            format: SHARD_FORMAT.into(),
            version: 1,
            shard,
            plan,
            runs: mine.iter().map(RunId::name).collect(),
        };
        let text = serde_json::to_string_pretty(&file).map_err(|e| e.to_string())?;
        write_atomic(&a.out.join(SHARD_FILE), text.as_bytes())?;
        print_times(
            &format!(
                "shard {}/{}: {} of {} evolve runs into {}",
                shard.k,
                shard.n,
                mine.len(),
                runs.len(),
                a.out.display()
            ),
            t0,
            c0,
        );
        return Ok(());
    }
    let mut evolved: Vec<(RunId, FrontFile)> = Vec::new();
    for r in &runs {
        evolved.push((*r, evolve_run(&plan, *r, &llps[r.si], &a.policies, &a.out)?));
    }
    let inputs = ReportInputs::load(plan::setup(&plan, &a), plan.evolved(evolved), &Disk)?;
    write_report(&a.out, &build(&inputs)?)?;
    print_times(
        &format!("wrote {}", a.out.join("REPORT.md").display()),
        t0,
        c0,
    );
    Ok(())
}

/// Evolve one run into `out` and return its front (as written: the text too).
fn evolve_run(
    plan: &Plan,
    run: RunId,
    llp: &RuleBaseFile,
    policies: &Path,
    out: &Path,
) -> Result<FrontFile, String> {
    let path = run.path(out, plan.defender);
    let speeds = Speeds::ALL[run.si];
    let (pop, gens, starts, start_dist, start_seed, objectives) = match (run.robust, plan.robust) {
        (true, Some(b)) => (
            b.pop,
            b.gens,
            b.starts,
            b.dist,
            plan.seed,
            Objectives::Robust,
        ),
        _ => (
            plan.pop,
            plan.gens,
            1,
            StartSpec::PAPER,
            0,
            Objectives::Paper,
        ),
    };
    let ea = EvolveArgs {
        speeds,
        goal: Goal::try_from(run.goal)?,
        input: InputSet::from_number(run.input)?,
        pop,
        gens,
        seed: plan.seed,
        crossover: Preset::PAPER.crossover,
        mutation: Preset::PAPER.mutation,
        policies: policies.to_path_buf(),
        out: path.clone(),
        resume: false,
        force: true,
        no_checkpoint: true,
        stop_after: None,
        quiet: true,
        starts,
        start_dist,
        start_seed,
        objectives,
        defender: plan.defender,
    };
    let st = evolve(&ea, llp, &ProgressBar::hidden())?;
    let ff = st.front_file();
    write_atomic(&path, crate::evolve::front_text(&st)?.as_bytes())?;
    std::fs::remove_file(crate::evolve::checkpoint_path(&path)).ok();
    eprintln!(
        "{}: HV {:.4}, {} members, {:.1} s",
        run.name(),
        ff.hypervolume.last().copied().unwrap_or(0.0),
        ff.members.len(),
        ff.wall_s
    );
    Ok(ff)
}

/// The time a run took, wall and CPU: the CPU seconds over the cores it used is the wall
/// time it needs on that many idle cores.
pub(super) fn print_times(what: &str, t0: Instant, c0: crate::cpu::Reading) {
    let wall = t0.elapsed().as_secs_f64();
    let cores = rayon::current_num_threads();
    match c0.seconds_to(crate::cpu::Reading::process()) {
        Some(cpu) => eprintln!(
            "{what}: wall {wall:.1} s; CPU {cpu:.1} s (user + system), {:.1} s on each of the {cores} cores it used",
            cpu / cores as f64
        ),
        None => eprintln!("{what}: wall {wall:.1} s"),
    }
}

/// Writes the report into `out`: its figures, REPORT.md and results.json, each atomically.
pub(super) fn write_report(out: &Path, r: &Report) -> Result<(), String> {
    let figs = out.join("figures");
    for (name, svg) in &r.figures {
        write_atomic(&figs.join(name), svg.as_bytes())?;
    }
    write_atomic(&out.join("REPORT.md"), r.markdown.as_bytes())?;
    write_atomic(&out.join("results.json"), r.results.to_json()?.as_bytes())
}
