//! `feint repro`: every table and figure of the paper, for all 27 cases, into one folder.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::ProgressBar;
use rayon::prelude::*;

use feint::belief::Defender;
use feint::deception::front::{FrontFile, Member};
use feint::deception::settings::{Objectives, Preset};
use feint::deception::starts::StartSpec;
use feint::deception::{play, Case, InputSet, InvaderHlp, PENALTY};
use feint::experiment::capture::{capture_cases, CaptureCase, CAPTURE_TOLERANCE};
use feint::experiment::deceivability::{self, Story, StudyFile};
use feint::experiment::llp::play_single_goal;
use feint::experiment::narrated;
use feint::experiment::report;
use feint::experiment::robustness::{
    aim_md, held_out_md, held_out_rows, held_out_svg, HeldOutRow, LimitsFile, RobustBudget,
};
use feint::experiment::select::select_members;
use feint::game::{Goal, Outcome, Speeds};
use feint::learn::file::RuleBaseFile;

use crate::evolve::{evolve, Args as EvolveArgs};
use crate::io::write_atomic;
use crate::policies::{
    front_path_for, load_front_for, load_llp, load_robust_front, robust_front_path,
    DEFAULT_POLICIES,
};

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
    #[arg(long, default_value = DEFAULT_STUDY)]
    study: PathBuf,
    /// The defender every game is played against and every front evolved against,
    /// NAME[:k=v,...]; its fronts are <policies>/fronts/<defender>/ with
    /// --use-shipped-fronts, and are written to <out>/fronts/<defender>/.
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease")]
    defender: Defender,
    /// The arms race to report on (`feint study arms-race`); its section says how to make
    /// it when the file is missing.
    #[arg(long, default_value = DEFAULT_ARMS_RACE)]
    arms_race: PathBuf,
    /// The study of what limits the robust fronts to report on (`feint study
    /// robust-limits`); its section says how to make it when the file is missing.
    #[arg(long, default_value = DEFAULT_ROBUST_LIMITS)]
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
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u32).range(1..=100_000))]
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

/// The transfer matrix of the shipped fronts (`feint study transfer`), with the budget of
/// the runs against each defender, read from their files.
fn transfer_section(
    md: &mut String,
    policies: &std::path::Path,
    figs: &std::path::Path,
) -> Result<(), String> {
    let defenders = Defender::all_default();
    let cells = crate::study::transfer::transfer_matrix(policies, &defenders)?;
    md.push_str(
        "\n## Transfer: deception evolved against one defender, played against another\n\n",
    );
    md.push_str("Rows: the defender the invader's fronts were evolved against; columns: the defender they play (docs/MODEL.md, Defenders). Each cell: the cases, of the 18 with equal and superior-invader speeds (3 goals x 3 input sets), in which some front member invades, and the mean normalised hypervolume of the replayed fronts. `feint study transfer` prints it.\n\n");
    md.push_str(&feint::experiment::transfer::matrix_md(&defenders, &cells));
    write_atomic(
        &figs.join("transfer-matrix.svg"),
        feint::experiment::transfer::heatmap_svg(&defenders, &cells).as_bytes(),
    )?;
    md.push_str("\nBudgets of the fronts (and the wall time of their 18 evolve runs, summed):");
    for d in defenders {
        let mut wall_s = 0.0;
        let mut budget = (0, 0);
        for s in feint::experiment::transfer::TRANSFER_SPEEDS {
            for goal in 1..=3u8 {
                for input in 1..=3u8 {
                    let f = load_front_for(policies, d, s, goal, input)?;
                    wall_s += f.wall_s;
                    budget = (f.settings.pop, f.settings.gens);
                }
            }
        }
        md.push_str(&format!(
            " `{d}` population {}, {} generations ({wall_s:.0} s);",
            budget.0, budget.1
        ));
    }
    md.pop();
    md.push_str(".\n\n![Transfer matrix](figures/transfer-matrix.svg)\n");
    Ok(())
}

/// Where the shipped study lives, beside the report.
const DEFAULT_STUDY: &str = "docs/repro/deceivability.json";
/// Where the shipped arms race lives, beside the report.
const DEFAULT_ARMS_RACE: &str = "docs/repro/arms-race.json";
/// Where the study of the robust fronts' limits lives, beside the report.
const DEFAULT_ROBUST_LIMITS: &str = "docs/repro/robust-limits.json";

/// The arms race's section, from its file (`feint study arms-race`), and its figure.
fn arms_race_section(
    md: &mut String,
    path: &std::path::Path,
    figs: &std::path::Path,
) -> Result<(), String> {
    use feint::experiment::arms_race::ArmsRaceFile;
    md.push_str("\n## The arms race: the invader evolves, the defender is tuned\n\n");
    if !path.exists() {
        md.push_str(&format!(
            "No arms-race file at `{}`: `feint study arms-race --out docs/repro` makes it.\n",
            path.display()
        ));
        return Ok(());
    }
    let f = ArmsRaceFile::parse(&crate::io::read_text(path)?)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    write_atomic(&figs.join("arms-race.svg"), f.figure().as_bytes())?;
    md.push_str(&f.section_md("figures/arms-race.svg"));
    Ok(())
}

fn idx(s: Speeds) -> usize {
    Speeds::ALL.iter().position(|&x| x == s).unwrap_or(0)
}

/// The budget and sources of one reproduction: what a shard records so that the shards of
/// one run can be told from another's, and what the merge makes the report with.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// The paper-start runs' population and generations.
    pub pop: u32,
    pub gens: u32,
    pub seed: u64,
    pub defender: Defender,
    /// The paper-start fronts are the shipped ones (`--use-shipped-fronts`), not evolved.
    pub paper_shipped: bool,
    /// The robust runs' budget, when they are evolved (`--robust`).
    pub robust: Option<RobustBudget>,
    /// How many held-out starts each invader of the held-out table plays.
    pub held_out: u32,
}

impl Plan {
    fn of(a: &Args) -> Result<Plan, String> {
        let (pop, gens) = match (a.quick, a.pop, a.gens) {
            (_, Some(p), Some(g)) => (p, g),
            (true, p, g) => (p.unwrap_or(24), g.unwrap_or(6)),
            (false, p, g) => (
                p.unwrap_or(Preset::PAPER.pop),
                g.unwrap_or(Preset::PAPER.gens),
            ),
        };
        let robust = a.robust.then(|| {
            let b = if a.quick {
                RobustBudget::QUICK
            } else {
                RobustBudget::SHIPPED
            };
            RobustBudget {
                pop: a.robust_pop.unwrap_or(b.pop),
                gens: a.robust_gens.unwrap_or(b.gens),
                starts: a.robust_starts.unwrap_or(b.starts),
                ..b
            }
        });
        if robust.is_some() && !a.defender.is_distance_decrease() {
            return Err(format!(
                "--robust evolves against the paper's defender only, not {}",
                a.defender
            ));
        }
        Ok(Plan {
            pop,
            gens,
            seed: a.seed,
            defender: a.defender,
            paper_shipped: a.use_shipped_fronts,
            robust,
            held_out: a.held_out,
        })
    }

    /// The evolve runs, in order: the paper-start runs unless shipped, then the robust
    /// runs with `--robust`; each over the speed scenarios, goals and input sets.
    pub fn runs(&self) -> Vec<RunId> {
        let mut out = Vec::new();
        for robust in [false, true] {
            if (robust && self.robust.is_none()) || (!robust && self.paper_shipped) {
                continue;
            }
            for si in 0..3 {
                for goal in 1..=3u8 {
                    for input in 1..=3u8 {
                        out.push(RunId {
                            robust,
                            si,
                            goal,
                            input,
                        });
                    }
                }
            }
        }
        out
    }
}

/// One evolve run of a reproduction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunId {
    pub robust: bool,
    pub si: usize,
    pub goal: u8,
    pub input: u8,
}

impl RunId {
    pub fn name(&self) -> String {
        format!(
            "{} {} g{} i{}",
            if self.robust { "robust" } else { "paper" },
            Speeds::ALL[self.si].name(),
            self.goal,
            self.input
        )
    }

    /// Where the run's front lives under a policy or output folder.
    pub fn path(&self, dir: &Path, defender: Defender) -> PathBuf {
        let s = Speeds::ALL[self.si];
        if self.robust {
            robust_front_path(dir, s, self.goal, self.input)
        } else {
            front_path_for(dir, defender, s, self.goal, self.input)
        }
    }

    /// The index of the case among the 27: scenario, then goal, then input set.
    fn case(&self) -> usize {
        self.si * 9 + (self.goal as usize - 1) * 3 + self.input as usize - 1
    }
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
        input: run.input,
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
fn print_times(what: &str, t0: Instant, c0: crate::cpu::Reading) {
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

/// What the report is made of: the 27 paper-start fronts and, when at hand, the 27
/// robust fronts, each in case order.
struct Fronts {
    paper: Vec<FrontFile>,
    robust: Option<Vec<FrontFile>>,
}

/// The shipped robust fronts for the report: all 27, none (the report says how to make
/// them), or an error naming the first missing or bad file when only some are there.
fn shipped_robust(policies: &Path) -> Result<Option<Vec<FrontFile>>, String> {
    let paths: Vec<(usize, u8, u8)> = (0..3)
        .flat_map(|si| (1..=3u8).flat_map(move |g| (1..=3u8).map(move |i| (si, g, i))))
        .collect();
    if !paths
        .iter()
        .any(|&(si, g, i)| robust_front_path(policies, Speeds::ALL[si], g, i).exists())
    {
        return Ok(None);
    }
    paths
        .iter()
        .map(|&(si, g, i)| load_robust_front(policies, Speeds::ALL[si], g, i))
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// A shard of a reproduction: `K` of `N`, 1-based.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Shard {
    pub k: u32,
    pub n: u32,
}

impl Shard {
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard takes K/N (shard K of N, 1 <= K <= N), got {s:?}"))?;
        let num = |x: &str| {
            x.trim()
                .parse::<u32>()
                .map_err(|_| format!("--shard takes K/N with whole numbers K and N, got {s:?}"))
        };
        let (k, n) = (num(k)?, num(n)?);
        if n == 0 {
            return Err(format!(
                "--shard K/N needs at least one shard (N >= 1), got {s:?}"
            ));
        }
        if k == 0 || k > n {
            return Err(format!(
                "--shard K/N needs 1 <= K <= N, got shard {k} of {n}"
            ));
        }
        Ok(Shard { k, n })
    }

    /// Whether run `i` of a plan's runs is this shard's: every N-th, from the K-th, so
    /// every shard gets a share of each scenario and of the paper and robust runs.
    pub fn owns(&self, i: usize) -> bool {
        i % self.n as usize == self.k as usize - 1
    }
}

/// What a shard writes beside its fronts, last, once they are all written.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ShardFile {
    format: String,
    version: u32,
    shard: Shard,
    plan: Plan,
    runs: Vec<String>,
}

const SHARD_FORMAT: &str = "feint-repro-shard";
const SHARD_FILE: &str = "shard.json";

pub fn run(a: Args) -> Result<(), String> {
    let t0 = Instant::now();
    let c0 = crate::cpu::Reading::process();
    crate::io::check_out_folder(&a.out)?;
    if !a.merge.is_empty() {
        return merge(&a, t0, c0);
    }
    let plan = Plan::of(&a)?;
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
    let fronts = assemble(&plan, &a.policies, evolved)?;
    report(&ctx(&a, &plan), &plan, &fronts, &llps)?;
    print_times(
        &format!("wrote {}", a.out.join("REPORT.md").display()),
        t0,
        c0,
    );
    Ok(())
}

/// The 27 paper-start and robust fronts from the evolved runs, the others from the
/// policies folder.
fn assemble(
    plan: &Plan,
    policies: &Path,
    evolved: Vec<(RunId, FrontFile)>,
) -> Result<Fronts, String> {
    let mut paper: Vec<Option<FrontFile>> = vec![None; 27];
    let mut robust: Vec<Option<FrontFile>> = vec![None; 27];
    for (r, f) in evolved {
        let slot = if r.robust { &mut robust } else { &mut paper };
        slot[r.case()] = Some(f);
    }
    for si in 0..3 {
        for goal in 1..=3u8 {
            for input in 1..=3u8 {
                let c = si * 9 + (goal as usize - 1) * 3 + input as usize - 1;
                if paper[c].is_none() {
                    paper[c] = Some(load_front_for(
                        policies,
                        plan.defender,
                        Speeds::ALL[si],
                        goal,
                        input,
                    )?);
                }
            }
        }
    }
    let robust = if plan.robust.is_some() {
        Some(robust.into_iter().flatten().collect::<Vec<_>>())
    } else if plan.paper_shipped && plan.defender.is_distance_decrease() {
        shipped_robust(policies)?
    } else {
        None
    };
    Ok(Fronts {
        paper: paper.into_iter().flatten().collect(),
        robust,
    })
}

/// Assemble the report from the folders of all the shards of one run, after checking
/// that they are that: one budget, every shard once, every front there. Nothing is
/// written before all of it is checked.
fn merge(a: &Args, t0: Instant, c0: crate::cpu::Reading) -> Result<(), String> {
    let mut shards: Vec<(PathBuf, ShardFile)> = Vec::new();
    for d in &a.merge {
        let p = d.join(SHARD_FILE);
        if !d.is_dir() {
            return Err(format!("shard folder {} does not exist", d.display()));
        }
        if !p.exists() {
            return Err(format!(
                "{} is not a finished shard of feint repro: it has no {SHARD_FILE}",
                d.display()
            ));
        }
        let f: ShardFile = serde_json::from_str(&crate::io::read_text(&p)?)
            .map_err(|e| format!("{}: not a shard file of feint repro ({e})", p.display()))?;
        if f.format != SHARD_FORMAT || f.version != 1 {
            return Err(format!(
                "{}: not a version 1 {SHARD_FORMAT} file",
                p.display()
            ));
        }
        shards.push((d.clone(), f));
    }
    let (d0, first) = &shards[0];
    let (n, plan) = (first.shard.n, first.plan.clone());
    for (d, f) in &shards[1..] {
        if f.plan != plan {
            return Err(format!(
                "{} and {} are shards of runs of different budgets or sources; merge the shards of one run",
                d0.display(),
                d.display()
            ));
        }
        if f.shard.n != n {
            return Err(format!(
                "{} is shard {}/{} but {} is shard {}/{}: merge the shards of one split",
                d0.display(),
                first.shard.k,
                n,
                d.display(),
                f.shard.k,
                f.shard.n
            ));
        }
    }
    let mut owner: Vec<Option<&PathBuf>> = vec![None; n as usize];
    for (d, f) in &shards {
        let slot = &mut owner[f.shard.k as usize - 1];
        if let Some(other) = slot {
            return Err(format!(
                "shard {}/{n} is given twice, {} and {}: give each shard once",
                f.shard.k,
                other.display(),
                d.display()
            ));
        }
        *slot = Some(d);
    }
    if let Some(k) = owner.iter().position(Option::is_none) {
        return Err(format!(
            "shard {}/{n} is missing: give the folders of all {n} shards",
            k + 1
        ));
    }
    let runs = plan.runs();
    for (d, f) in &shards {
        let want: Vec<String> = runs
            .iter()
            .enumerate()
            .filter(|(i, _)| f.shard.owns(*i))
            .map(|(_, r)| r.name())
            .collect();
        if f.runs != want {
            return Err(format!(
                "{}: its runs are not those of shard {}/{n} of this budget",
                d.display(),
                f.shard.k
            ));
        }
    }
    let llps = Speeds::ALL
        .iter()
        .map(|&s| load_llp(&a.policies, s))
        .collect::<Result<Vec<_>, _>>()?;
    let mut evolved = Vec::new();
    let mut texts = Vec::new();
    for (i, r) in runs.iter().enumerate() {
        let d = owner[i % n as usize].unwrap_or(d0);
        let p = r.path(d, plan.defender);
        let text = crate::io::read_text(&p).map_err(|e| {
            format!(
                "{e}; shard folder {} lacks the front of {}",
                d.display(),
                r.name()
            )
        })?;
        let f = FrontFile::parse(&text).map_err(|e| format!("{}: {e}", p.display()))?;
        evolved.push((*r, f));
        texts.push((r.path(&a.out, plan.defender), text));
    }
    let fronts = assemble(&plan, &a.policies, evolved)?;
    for (p, text) in &texts {
        write_atomic(p, text.as_bytes())?;
    }
    let c = Ctx {
        out: a.out.clone(),
        policies: a.policies.clone(),
        study: a.study.clone(),
        arms_race: a.arms_race.clone(),
        robust_limits: a.robust_limits.clone(),
        defender: plan.defender,
        seed: plan.seed,
        use_shipped_fronts: plan.paper_shipped,
    };
    report(&c, &plan, &fronts, &llps)?;
    print_times(
        &format!(
            "merged {n} shards into {}",
            a.out.join("REPORT.md").display()
        ),
        t0,
        c0,
    );
    Ok(())
}

/// What the report needs besides the fronts.
struct Ctx {
    out: PathBuf,
    policies: PathBuf,
    study: PathBuf,
    arms_race: PathBuf,
    robust_limits: PathBuf,
    defender: Defender,
    seed: u64,
    use_shipped_fronts: bool,
}

fn ctx(a: &Args, plan: &Plan) -> Ctx {
    Ctx {
        out: a.out.clone(),
        policies: a.policies.clone(),
        study: a.study.clone(),
        arms_race: a.arms_race.clone(),
        robust_limits: a.robust_limits.clone(),
        defender: plan.defender,
        seed: plan.seed,
        use_shipped_fronts: plan.paper_shipped,
    }
}

/// The held-out section: each case's three invaders on the same unseen starts, the
/// aim's check and the figure. Returns the rows for results.json (null without robust
/// fronts).
fn held_out_section(
    md: &mut String,
    a: &Ctx,
    fronts: &[Vec<Vec<FrontFile>>],
    robust: Option<&[FrontFile]>,
    selected: &[[[usize; 3]; 3]; 3],
    plan: &Plan,
    llps: &[RuleBaseFile],
    figs: &Path,
) -> Result<serde_json::Value, String> {
    md.push_str("\n## Deception on unseen starts: robust fronts, held out\n\n");
    let Some(robust) = robust else {
        md.push_str(if a.defender.is_distance_decrease() {
            "No robust fronts in this run: `feint repro --robust` evolves them, `--use-shipped-fronts` reports on the shipped ones.\n"
        } else {
            "Robust fronts are evolved against the paper's defender only.\n"
        });
        return Ok(serde_json::Value::Null);
    };
    let spec = StartSpec::parse("box")?;
    let groups: Vec<(usize, u8)> = (0..3)
        .flat_map(|si| (1..=3u8).map(move |g| (si, g)))
        .collect();
    let rows: Vec<Vec<HeldOutRow>> = groups
        .par_iter()
        .map(|&(si, goal)| {
            let case = Case::from_rule_base(&llps[si], Goal::try_from(goal)?);
            let g = (goal - 1) as usize;
            let per: Vec<(&FrontFile, usize, &FrontFile)> = (0..3)
                .map(|i| {
                    (
                        &fronts[si][g][i],
                        selected[si][g][i],
                        &robust[si * 9 + g * 3 + i],
                    )
                })
                .collect();
            held_out_rows(
                &case,
                Speeds::ALL[si],
                &per,
                spec,
                HELD_OUT_SEED,
                plan.held_out,
            )
        })
        .collect::<Result<_, String>>()?;
    let rows: Vec<HeldOutRow> = rows.into_iter().flatten().collect();
    let s0 = &robust[0].settings;
    let wall: f64 = robust.iter().map(|f| f.wall_s).sum();
    md.push_str(&format!(
        "Each case's three invaders play the same {} held-out `{spec}` starts (seed {HELD_OUT_SEED} of the held-out stream; none is a start any front of the case trained on, docs/MODEL.md, \"Evolving over many starts\"): the non-deceptive invader, the paper-start front's Table 3 member, and the robust front's member with the highest training invasion rate (chosen on the training starts, never on these). Invasion rates with their 95 % Wilson intervals; `feint robustness --speeds S --goal G (--input N [--robust] | --non-deceptive)` plays one of them.\n\nRobust fronts: population {}, {} generations, {} `{}` training starts of seed {}, robust objectives, against the paper's defender.\nWall time of the 27 robust evolve runs (their fronts' `wall_s`, summed): {wall:.1} s.\n\n",
        plan.held_out, s0.pop, s0.gens, s0.starts.n, s0.starts.dist, s0.starts.seed
    ));
    md.push_str(&held_out_md(&rows));
    md.push('\n');
    md.push_str(&aim_md(&rows));
    write_atomic(&figs.join("held-out.svg"), held_out_svg(&rows).as_bytes())?;
    md.push_str("\n![Held-out invasion rates](figures/held-out.svg)\n");
    md.push_str("\n### What limits the robust fronts\n\n");
    if a.robust_limits.exists() {
        let p = &a.robust_limits;
        let f = LimitsFile::parse(&crate::io::read_text(p)?)
            .map_err(|e| format!("{}: {e}", p.display()))?;
        md.push_str(&f.section_md());
    } else {
        md.push_str(&format!(
            "No file at `{}`: `feint study robust-limits --out docs/repro` makes it.\n",
            a.robust_limits.display()
        ));
    }
    serde_json::to_value(serde_json::json!({
        "budget": {"pop": s0.pop, "gens": s0.gens, "starts": s0.starts.n, "start_dist": s0.starts.dist.name(), "start_seed": s0.starts.seed},
        "held_out": {"starts": plan.held_out, "start_dist": spec.name(), "seed": HELD_OUT_SEED},
        "cases": rows,
        "wall_s": wall,
    }))
    .map_err(|e| e.to_string())
}

/// The seed of the held-out starts of the report (the held-out stream's, never a
/// training stream's).
const HELD_OUT_SEED: u64 = 1;

/// REPORT.md, results.json and the figures, from the fronts.
fn report(a: &Ctx, plan: &Plan, all: &Fronts, llps: &[RuleBaseFile]) -> Result<(), String> {
    let (pop, gens) = (plan.pop, plan.gens);
    let figs = a.out.join("figures");
    // Fig. 4: the capture test.
    let mut capture: Vec<CaptureCase> = Vec::new();
    let mut paths = Vec::new();
    for f in llps {
        capture.extend(capture_cases(f));
        let (i, d) = f.controllers();
        for goal in 0..3 {
            let r = play_single_goal(f.speeds, &i, &d, goal);
            paths.push(
                r.path
                    .iter()
                    .map(|(p, q)| (p.x, p.y, q.x, q.y))
                    .collect::<Vec<_>>(),
            );
        }
    }
    write_atomic(
        &figs.join("fig4-capture-test.svg"),
        report::fig4(&capture, &paths).as_bytes(),
    )?;

    // Figs 5-6: the non-deceptive invader.
    let mut non_deceptive = Vec::new();
    for f in llps {
        let games: Vec<_> = (1..=3u8)
            .map(|g| {
                let c = Case::from_rule_base(f, Goal::try_from(g)?).with_defender(a.defender);
                Ok::<_, String>((g, play(&c, &InvaderHlp::NonDeceptive, true)))
            })
            .collect::<Result<_, _>>()?;
        let refs: Vec<(u8, &_)> = games.iter().map(|(g, r)| (*g, r)).collect();
        let name = format!("fig5-6-non-deceptive-{}.svg", f.speeds.name());
        write_atomic(
            &figs.join(name),
            report::trajectories(&format!("Non-deceptive invader, {}", f.speeds), &refs).as_bytes(),
        )?;
        non_deceptive.push((f.speeds, games));
    }

    // Fig. 7 and Table 2: the fronts of all 27 cases.
    let fronts: Vec<Vec<Vec<FrontFile>>> = (0..3)
        .map(|si| {
            (0..3)
                .map(|g| {
                    (0..3)
                        .map(|i| all.paper[si * 9 + g * 3 + i].clone())
                        .collect()
                })
                .collect()
        })
        .collect();
    let fronts = &fronts;
    let robust = all.robust.as_deref();
    let evolve_wall_s: f64 = fronts.iter().flatten().flatten().map(|f| f.wall_s).sum();
    let mut hv = [[[0.0; 3]; 3]; 3];
    let mut sel = [[[None; 3]; 3]; 3];
    let mut selected_idx = [[[0usize; 3]; 3]; 3];
    for (si, per_goal) in fronts.iter().enumerate() {
        let mut objs: [[Vec<[f64; 2]>; 3]; 3] = Default::default();
        for (g, per_input) in per_goal.iter().enumerate() {
            let refs: Vec<&[Member]> = per_input.iter().map(|f| f.members.as_slice()).collect();
            let chosen = select_members(&refs);
            for (i, f) in per_input.iter().enumerate() {
                hv[si][g][i] = f.hypervolume.last().copied().unwrap_or(0.0);
                objs[g][i] = f.members.iter().map(|m| m.pair()).collect();
                selected_idx[si][g][i] = chosen[i];
                sel[si][g][i] = f.members.get(chosen[i]).map(|m| m.pair());
            }
        }
        write_atomic(
            &figs.join(format!("fig7-fronts-{}.svg", Speeds::ALL[si].name())),
            report::fronts_figure(Speeds::ALL[si], &objs).as_bytes(),
        )?;
    }

    // Figs 8-13: the selected deceptive members played.
    let mut deceptive = Vec::new();
    for f in llps {
        let si = idx(f.speeds);
        for input in 1..=3u8 {
            let mut games = Vec::new();
            for goal in 1..=3u8 {
                let front = &fronts[si][(goal - 1) as usize][(input - 1) as usize];
                let k = selected_idx[si][(goal - 1) as usize][(input - 1) as usize];
                let hlp = InvaderHlp::fuzzy(InputSet::from_number(input)?, front.genes(k)?)?;
                games.push((
                    goal,
                    k,
                    play(
                        &Case::from_rule_base(f, Goal::try_from(goal)?).with_defender(a.defender),
                        &hlp,
                        true,
                    ),
                ));
            }
            let refs: Vec<(u8, &_)> = games.iter().map(|(g, _, r)| (*g, r)).collect();
            let name = format!("fig8-13-deceptive-{}-input{input}.svg", f.speeds.name());
            write_atomic(
                &figs.join(name),
                report::trajectories(
                    &format!("Deceptive invader, {}, Input {input}", f.speeds),
                    &refs,
                )
                .as_bytes(),
            )?;
            deceptive.push((f.speeds, input, games));
        }
    }

    // REPORT.md and results.json.
    let mut md = String::new();
    md.push_str("# feint: reproduction report\n\n");
    // The report is a pure function of the fronts (docs/repro/ is checked against it by a
    // test, and a merge of shards is the one-machine report), so it states the wall time
    // of their evolve runs, not of this process.
    let wall_s = evolve_wall_s;
    md.push_str(&format!(
        "Budget: population {pop}, {gens} generations (initial population = generation 1), seed {}; fronts {}.\n{} {:.1} s. LLPs from `{}`.\n\n",
        a.seed,
        if a.use_shipped_fronts { "loaded from the shipped files" } else { "evolved by this run" },
        if a.use_shipped_fronts {
            "Wall time of the 27 evolve runs (the shipped files' `wall_s`, summed):"
        } else {
            "Wall time of the 27 evolve runs (their fronts' `wall_s`, summed):"
        },
        wall_s,
        a.policies.display()
    ));
    if !a.defender.is_distance_decrease() {
        md.push_str(&format!(
            "Defender: `{}` (docs/MODEL.md, Defenders); fronts evolved and games played against it.\n\n",
            a.defender
        ));
    }
    md.push_str("## Fig. 4: capture test of the LLPs\n\n![Fig. 4](figures/fig4-capture-test.svg)\n\n| scenario | goal | outcome | capture point | optimal | error |\n|---|---|---|---|---|---|\n");
    for c in &capture {
        let pt =
            |p: Option<[f64; 2]>| p.map_or("–".into(), |p| format!("({:.2}, {:.2})", p[0], p[1]));
        md.push_str(&format!(
            "| {} | G{} | {} | {} | {} | {} |\n",
            c.speeds,
            c.goal,
            c.outcome.name(),
            pt(c.capture_point),
            pt(c.optimal_capture_point),
            c.distance_to_optimal
                .map_or("–".into(), |d| format!("{d:.3}"))
        ));
    }
    let pass = capture
        .iter()
        .filter(|c| c.passes(CAPTURE_TOLERANCE))
        .count();
    md.push_str(&format!("\n{pass}/9 captured within {CAPTURE_TOLERANCE} of the optimal capture point (paper: \"close\" in all cases).\n\n"));
    md.push_str("## Figs 5–6: the non-deceptive invader\n\nThe paper: captured in every case.\n\n| scenario | G1 | G2 | G3 |\n|---|---|---|---|\n");
    for (s, games) in &non_deceptive {
        md.push_str(&format!("| {s} |"));
        for (_, r) in games {
            md.push_str(&format!(
                " {} at {:.1} s |",
                r.outcome.name(),
                r.steps as f64 / 10.0
            ));
        }
        md.push('\n');
    }
    for s in Speeds::ALL {
        md.push_str(&format!(
            "\n![{s}](figures/fig5-6-non-deceptive-{}.svg)\n",
            s.name()
        ));
    }
    md.push_str("\n## Table 2: normalised hypervolume (reference (40, 1), divided by 40); bold where ours ≥ the paper's\n\n");
    md.push_str(&report::table2_md(&hv));
    for s in Speeds::ALL {
        md.push_str(&format!(
            "\n![Fig. 7 {s}](figures/fig7-fronts-{}.svg)\n",
            s.name()
        ));
    }
    md.push_str("\n## Table 3: selected members (f1 = goal changes, f2 = 1/terminal distance)\n\n");
    md.push_str("Selection rule (`experiment::select`, a knee rule): each front's knee is its invading member farthest from the line through its two extremes, objectives scaled to [0, 1] over the front (fewest changes with one or two invaders); then the knee m that the most of the three fronts have a member at (then the one closest to the knees, then the smaller) is taken on every front that has it, the others keep their knee.\n\n");
    md.push_str(&report::table3_md(&sel));
    md.push_str("\n## Figs 8–13: the selected deceptive members\n\n| scenario | input | G1 | G2 | G3 |\n|---|---|---|---|---|\n");
    let mut invasions = 0;
    for (s, input, games) in &deceptive {
        md.push_str(&format!("| {s} | {input} |"));
        for (_, k, r) in games {
            if r.outcome == Outcome::Invasion {
                invasions += 1;
            }
            md.push_str(&format!(
                " member {k}: {} at {:.1} s, m = {} |",
                r.outcome.name(),
                r.steps as f64 / 10.0,
                r.goal_changes
            ));
        }
        md.push('\n');
    }
    md.push_str(&format!(
        "\n{invasions}/27 selected deceptive members invade (the paper: most of its 18).\n"
    ));
    for (s, input, _) in &deceptive {
        md.push_str(&format!(
            "\n![{s} input {input}](figures/fig8-13-deceptive-{}-input{input}.svg)\n",
            s.name()
        ));
    }
    md.push_str("\n## Figs 8–13: the paper's narrated games and ours\n\n");
    md.push_str("The paper tells one game of each deception figure in words. Beside it, the shipped member of the same case whose game tells the same story: the same sequence of pretended goals, ending within 15 % of the paper's end time (at least 85 % of its last narrated time where it states no end); where no member does, the closest one (fewest edits to the goal sequence, then the closest end). Times in seconds; the belief is the defender's (eq. 13).\n\n");
    let papers = narrated::paper_stories();
    let mut ours = Vec::new();
    for p in &papers {
        let si = idx(p.speeds);
        let front = &fronts[si][(p.goal - 1) as usize][(p.input - 1) as usize];
        let case = Case::from_rule_base(&llps[si], Goal::try_from(p.goal)?);
        let mut games = Vec::new();
        for k in 0..front.members.len() {
            let hlp = InvaderHlp::fuzzy(InputSet::from_number(p.input)?, front.genes(k)?)?;
            let r = play(&case, &hlp, true);
            games.push(Story::of(&r.trajectory, r.outcome));
        }
        ours.push(games);
    }
    md.push_str(&narrated::table_md(&papers, &ours));

    let held_out = held_out_section(&mut md, a, fronts, robust, &selected_idx, plan, llps, &figs)?;
    md.push_str("\n## How deceivable is the defender\n\n");
    if a.study.exists() {
        let text = std::fs::read_to_string(&a.study)
            .map_err(|e| format!("cannot read {}: {e}", a.study.display()))?;
        let study = StudyFile::parse(&text).map_err(|e| format!("{}: {e}", a.study.display()))?;
        write_atomic(
            &figs.join("deceivability.svg"),
            deceivability::figure(&study).as_bytes(),
        )?;
        md.push_str(&deceivability::study_md(
            &study,
            "figures/deceivability.svg",
        ));
        md.push_str(&calibration_md(&a.study)?);
    } else {
        md.push_str(&format!(
            "No study file at `{}`: `feint study deceivability --speeds equal,superior-invader --out docs/repro` makes it.\n",
            a.study.display()
        ));
    }
    if a.use_shipped_fronts && a.defender.is_distance_decrease() {
        transfer_section(&mut md, &a.policies, &figs)?;
    }
    arms_race_section(&mut md, &a.arms_race, &figs)?;
    write_atomic(&a.out.join("REPORT.md"), md.as_bytes())?;

    let results = serde_json::json!({
        "budget": {"pop": pop, "gens": gens, "seed": a.seed, "shipped_fronts": a.use_shipped_fronts},
        "capture_test": capture,
        "non_deceptive": non_deceptive.iter().flat_map(|(s, games)| games.iter().map(move |(g, r)| serde_json::json!({
            "speeds": s.name(), "goal": g, "outcome": r.outcome.name(), "time_s": r.steps as f64 / 10.0,
            "terminal_distance": r.terminal_distance}))).collect::<Vec<_>>(),
        "cases": fronts.iter().enumerate().flat_map(|(si, per_goal)| per_goal.iter().enumerate().flat_map(move |(g, per_input)| per_input.iter().enumerate().map(move |(i, f)| serde_json::json!({
            "speeds": Speeds::ALL[si].name(), "goal": g + 1, "input": i + 1,
            "hypervolume": f.hypervolume.last().copied().unwrap_or(0.0),
            "paper_hypervolume": feint::experiment::paper::table2(Speeds::ALL[si]).map(|t| t[g][i]),
            "front": f.members.iter().map(|m| m.pair()).filter(|o| o[0] < PENALTY).collect::<Vec<_>>(),
            "evaluations": f.evaluations, "wall_s": f.wall_s,
        })))).collect::<Vec<_>>(),
        "deceptive": deceptive.iter().flat_map(|(s, input, games)| games.iter().map(move |(g, k, r)| serde_json::json!({
            "speeds": s.name(), "goal": g, "input": input, "member": k, "outcome": r.outcome.name(),
            "goal_changes": r.goal_changes, "terminal_distance": r.terminal_distance, "objectives": r.objectives,
            "time_s": r.steps as f64 / 10.0}))).collect::<Vec<_>>(),
        "wall_s": wall_s,
        "robust": held_out,
    });
    write_atomic(
        &a.out.join("results.json"),
        serde_json::to_string_pretty(&results)
            .map_err(|e| e.to_string())?
            .as_bytes(),
    )?;
    Ok(())
}

/// The calibration files (`feint study calibrate`) beside the study, as the report's
/// paragraph on the paper-calibrated LLPs.
fn calibration_md(study: &std::path::Path) -> Result<String, String> {
    let dir = study.parent().unwrap_or(std::path::Path::new("."));
    let mut s = String::new();
    for sp in [Speeds::Equal, Speeds::SuperiorInvader] {
        let p = dir.join(format!("calibration-{}.json", sp.name()));
        if !p.exists() {
            continue;
        }
        let text =
            std::fs::read_to_string(&p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
        let v: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| format!("{}: not a calibration file ({e})", p.display()))?;
        let shipped = v["shipped"]["shortfall"].as_f64().unwrap_or(f64::NAN);
        let cands = v["candidates"].as_array().cloned().unwrap_or_default();
        let best = cands.iter().min_by(|a, b| {
            a["shortfall"]
                .as_f64()
                .unwrap_or(f64::INFINITY)
                .total_cmp(&b["shortfall"].as_f64().unwrap_or(f64::INFINITY))
        });
        s.push_str(&format!(
            "\n**Paper-calibrated LLPs, {sp}** (`feint study calibrate`): of {} passing settings, the {} with the least study shortfall were re-evolved in all 9 cases at population {} × {} generations. Total Table 2 shortfall: shipped LLPs {shipped:.3}",
            v["passing_settings"], v["re_evolved"], v["budget"]["pop"], v["budget"]["gens"]
        ));
        if let Some(b) = best {
            let bs = b["shortfall"].as_f64().unwrap_or(f64::INFINITY);
            s.push_str(&format!(
                "; best calibrated W_I {:.2}, W_D {:.2}, seed {}: {bs:.3} (G1–G3 × inputs 1–3: {}). {}\n",
                b["wi"].as_f64().unwrap_or(0.0),
                b["wd"].as_f64().unwrap_or(0.0),
                b["seed"],
                b["hypervolume"]
                    .as_array()
                    .map(|rows| rows
                        .iter()
                        .map(|r| r
                            .as_array()
                            .map(|c| c
                                .iter()
                                .map(|x| format!("{:.3}", x.as_f64().unwrap_or(0.0)))
                                .collect::<Vec<_>>()
                                .join(", "))
                            .unwrap_or_default())
                        .collect::<Vec<_>>()
                        .join("; "))
                    .unwrap_or_default(),
                if bs < shipped {
                    "It is closer to the paper than the shipped LLPs."
                } else {
                    "The shipped LLPs are at least as close, so they stay."
                }
            ));
        } else {
            s.push_str(".\n");
        }
        // The best any re-evolved passing setting reaches in each cell, beside the paper.
        if let (false, Some(t)) = (cands.is_empty(), feint::experiment::paper::table2(sp)) {
            let cell = |g: usize, i: usize| {
                cands
                    .iter()
                    .filter_map(|c| c["hypervolume"][g][i].as_f64())
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let cells: Vec<String> = (0..3)
                .map(|g| {
                    (0..3)
                        .map(|i| format!("{:.3} ({:.3})", cell(g, i), t[g][i]))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .collect();
            s.push_str(&format!(
                "The best any of them reaches per cell, paper in brackets (G1–G3 × inputs 1–3): {}.\n",
                cells.join("; ")
            ));
        }
    }
    Ok(s)
}
