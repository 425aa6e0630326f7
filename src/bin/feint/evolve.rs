//! `feint evolve`: NSGA-II on one deception case, with a checkpoint every generation.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::settings::{EvolveSettings, Objectives, Preset, StartSettings};
use feint::deception::starts::StartSpec;
use feint::deception::InputSet;
use feint::experiment::evolve::{llp_provenance, EvolveState, Termination};
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;
use feint::moo::Parallel;

use crate::io::{read_text, remove_stale_temporaries, write_atomic};
use crate::policies::{load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, value_parser = Speeds::parse)]
    pub speeds: Speeds,
    /// The invader's true goal: 1, 2 or 3.
    #[arg(long, value_parser = Goal::parse)]
    pub goal: Goal,
    /// HLP input set: 1, 2 or 3.
    #[arg(long, value_parser = InputSet::parse)]
    pub input: InputSet,
    /// Population (and offspring per generation).
    #[arg(long, default_value_t = Preset::PAPER.pop)]
    pub pop: u32,
    /// Generations, the initial population counting as the first.
    #[arg(long, default_value_t = Preset::PAPER.gens)]
    pub gens: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Uniform-crossover probability per mating.
    #[arg(long, default_value_t = Preset::PAPER.crossover)]
    pub crossover: f64,
    /// Insertion-mutation probability per child.
    #[arg(long, default_value_t = Preset::PAPER.mutation)]
    pub mutation: f64,
    /// The defender to evolve against, NAME[:k=v,...]: distance-decrease (the paper's),
    /// smoothed[:tau=S], bayes[:kappa=K] or guard.
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease")]
    pub defender: Defender,
    /// How many starts every chromosome plays (docs/MODEL.md, "Starts"): the first N of
    /// --start-dist's training stream for --start-seed.
    #[arg(long = "starts", default_value_t = 1)]
    pub starts: u32,
    /// The start distribution: paper (the test start alone), box, field, or hard-box,
    /// hard-field (only starts where the non-deceptive invader is captured).
    #[arg(long, value_parser = StartSpec::parse, default_value = "paper")]
    pub start_dist: StartSpec,
    /// The seed of the training starts (the paper distribution takes none).
    #[arg(long, default_value_t = 0)]
    pub start_seed: u64,
    /// What the run minimises: paper ([m, 1/d], averaged over the starts) or robust
    /// ([fraction of starts not invaded, mean m, mean 1/d over the invading games]).
    #[arg(long, value_parser = Objectives::parse, default_value = "paper")]
    pub objectives: Objectives,
    /// Folder with the LLP files (llp-<speeds>.json).
    #[arg(long, default_value = DEFAULT_POLICIES)]
    pub policies: PathBuf,
    /// Output front file (feint-front JSON); the checkpoint is <out>.ckpt. Missing
    /// folders on the path are created.
    #[arg(long)]
    pub out: PathBuf,
    /// Continue from <out>.ckpt (its settings must be these). Without a checkpoint the run
    /// starts fresh and says so; if <out> already holds the finished front of these
    /// settings there is nothing to do.
    #[arg(long)]
    pub resume: bool,
    /// Replace an existing <out>.ckpt of other settings (or one that cannot be read)
    /// instead of refusing to start.
    #[arg(long)]
    pub force: bool,
    /// Do not write <out>.ckpt every generation (a killed run then cannot be resumed).
    #[arg(long)]
    pub no_checkpoint: bool,
    /// Stop after N generations of this invocation and keep the checkpoint, to continue
    /// with --resume.
    #[arg(long, value_name = "N")]
    pub stop_after: Option<u32>,
    #[arg(long)]
    pub quiet: bool,
}

impl Args {
    /// When this invocation stops: at the budget, or paused after `--stop-after N`.
    pub fn termination(&self) -> Termination {
        self.stop_after
            .map_or(Termination::Budget, |after| Termination::Pause { after })
    }
}

pub fn checkpoint_path(out: &Path) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(".ckpt");
    PathBuf::from(s)
}

pub fn settings(a: &Args, llp: &RuleBaseFile) -> EvolveSettings {
    EvolveSettings {
        speeds: a.speeds,
        goal: a.goal,
        input: a.input,
        pop: a.pop,
        gens: a.gens,
        crossover: a.crossover,
        mutation: a.mutation,
        seed: a.seed,
        llp: llp_provenance(llp),
        defender: a.defender,
        starts: a.start_settings(),
    }
}

impl Args {
    /// The run's starts and objectives.
    pub fn start_settings(&self) -> StartSettings {
        StartSettings {
            dist: self.start_dist,
            seed: self.start_seed,
            n: self.starts,
            objectives: self.objectives,
        }
    }
}

/// The settings in a few words, for messages.
fn describe(s: &EvolveSettings) -> String {
    let st = &s.starts;
    format!(
        "{} G{} input {}, population {}, {} generations, crossover {}, mutation {}, seed {}, defender {}, {} {} start(s) of seed {}, {} objectives",
        s.speeds, s.goal, s.input, s.pop, s.gens, s.crossover, s.mutation, s.seed,
        s.defender, st.n, st.dist, st.seed, st.objectives.name()
    )
}

/// The settings in which `have` (a file's) differs from `want` (this run's), each as
/// "name X, not Y", so that a refusal names what differs even where [`describe`] does
/// not show it (the LLP files).
fn differences(have: &EvolveSettings, want: &EvolveSettings) -> String {
    let field = |s: &EvolveSettings| {
        let st = &s.starts;
        [
            ("speeds", s.speeds.to_string()),
            ("goal", format!("G{}", s.goal)),
            ("input", s.input.to_string()),
            ("population", s.pop.to_string()),
            ("generations", s.gens.to_string()),
            ("crossover", s.crossover.to_string()),
            ("mutation", s.mutation.to_string()),
            ("seed", s.seed.to_string()),
            ("defender", s.defender.to_string()),
            ("LLP", format!("'{}'", s.llp)),
            ("start distribution", st.dist.to_string()),
            ("start seed", st.seed.to_string()),
            ("starts", st.n.to_string()),
            ("objectives", st.objectives.name().to_string()),
        ]
    };
    let list: Vec<String> = field(have)
        .into_iter()
        .zip(field(want))
        .filter(|(h, w)| h.1 != w.1)
        .map(|((name, h), (_, w))| format!("{name} {h}, not {w}"))
        .collect();
    list.join("; ")
}

/// Where a run starts: its checkpoint with `--resume`, else a fresh state. A checkpoint
/// that would be overwritten is never replaced silently: one of these settings is
/// replaced with a notice, any other (or one that cannot be read) only with `--force`.
fn starting_state(a: &Args, ckpt: &Path, wanted: EvolveSettings) -> Result<EvolveState, String> {
    let existing = ckpt
        .symlink_metadata()
        .is_ok()
        .then(|| read_text(ckpt).and_then(|t| EvolveState::from_checkpoint(&t)));
    let c = ckpt.display();
    match existing {
        None => {
            if a.resume {
                eprintln!("no checkpoint; starting fresh ({c} does not exist)");
            }
            EvolveState::new(wanted)
        }
        Some(Ok(st)) if a.resume => {
            if st.settings != wanted {
                return Err(format!(
                    "{c} holds a run of other settings ({}: {}); run with those settings to continue it, or without --resume and with --force to replace it",
                    describe(&st.settings),
                    differences(&st.settings, &wanted)
                ));
            }
            Ok(st)
        }
        Some(Err(e)) if a.resume => Err(format!(
            "{c} is not a valid checkpoint ({e}); run without --resume and with --force to start over"
        )),
        Some(Ok(st)) if st.settings == wanted => {
            eprintln!(
                "starting fresh: replacing {c}, an earlier run of these settings at generation {} (--resume continues it)",
                st.generation()
            );
            EvolveState::new(wanted)
        }
        Some(_) if a.force => {
            eprintln!("starting fresh: --force replaces {c}");
            EvolveState::new(wanted)
        }
        Some(Ok(st)) => Err(format!(
            "{c} holds a run of other settings ({}: {}) at generation {}; --force replaces it",
            describe(&st.settings),
            differences(&st.settings, &wanted),
            st.generation()
        )),
        Some(Err(e)) => Err(format!(
            "{c} exists but is not a valid checkpoint ({e}); --force replaces it"
        )),
    }
}

/// The front at `out` if it is the finished front of `wanted` (what `--resume` after the
/// end of a run finds: the checkpoint is removed once the front is written).
fn finished_front(out: &Path, wanted: &EvolveSettings) -> Option<FrontFile> {
    let f = FrontFile::parse(&read_text(out).ok()?).ok()?;
    (f.settings == *wanted && f.hypervolume.len() == wanted.gens as usize).then_some(f)
}

/// Run (or continue) one case; returns the final state.
pub fn evolve(a: &Args, llp: &RuleBaseFile, pb: &ProgressBar) -> Result<EvolveState, String> {
    let ckpt = checkpoint_path(&a.out);
    let wanted = settings(a, llp);
    wanted.validate()?;
    let mut st = starting_state(a, &ckpt, wanted)?;
    let problem = st.problem(llp)?;
    let eval = Parallel(&problem);
    pb.set_length(a.gens as u64);
    pb.set_position(st.hypervolume.len() as u64);
    let termination = a.termination();
    let mut this_run = 0;
    while !termination.is_reached(&st, this_run) {
        let t = Instant::now();
        let before = st.nsga.evaluations();
        st.step(&eval)?;
        let dt = t.elapsed().as_secs_f64();
        st.add_wall_s(dt);
        if !a.no_checkpoint {
            // A checkpoint its own loader would refuse is never written.
            st.validate()
                .map_err(|e| format!("this run's state does not pass the checkpoint's checks, so it is not written: {e}"))?;
            write_atomic(&ckpt, st.to_checkpoint()?.as_bytes())?;
        }
        let front = st.nsga.population().front_objectives().len();
        pb.set_position(st.hypervolume.len() as u64);
        pb.set_message(format!(
            "{:.0} evals/s  front {}  HV {:.4}",
            (st.nsga.evaluations() - before) as f64 / dt,
            front,
            st.hypervolume.last().copied().unwrap_or(0.0)
        ));
        this_run += 1;
    }
    Ok(st)
}

/// The front file of a finished run as text, checked by the front loader first: a run
/// never writes a file its own loader refuses.
pub fn front_text(st: &EvolveState) -> Result<String, String> {
    let text = st.front_file().to_json();
    FrontFile::parse(&text).map_err(|e| {
        format!("this run's front does not pass the front loader, so it is not written: {e}")
    })?;
    Ok(text)
}

pub fn run(a: Args) -> Result<(), String> {
    crate::io::check_out_file(&a.out)?;
    let llp = load_llp(&a.policies, a.speeds)?;
    let wanted = settings(&a, &llp);
    wanted.validate()?;
    let ckpt = checkpoint_path(&a.out);
    for p in [&a.out, &ckpt] {
        let n = remove_stale_temporaries(p);
        if n > 0 {
            eprintln!(
                "removed {n} temporary file(s) of {} left by a killed run",
                p.display()
            );
        }
    }
    if a.resume && ckpt.symlink_metadata().is_err() {
        if let Some(f) = finished_front(&a.out, &wanted) {
            eprintln!(
                "{} already finished: it holds the front of these settings after {} generations ({} members); nothing to do",
                a.out.display(),
                f.hypervolume.len(),
                f.members.len()
            );
            return Ok(());
        }
    }
    let pb = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(a.gens as u64)
    };
    pb.set_style(
        ProgressStyle::with_template("gen {pos}/{len} {bar:25} ETA {eta}  {msg}")
            .map_err(|e| e.to_string())?,
    );
    let st = evolve(&a, &llp, &pb)?;
    pb.finish();
    if !st.is_done() {
        eprintln!(
            "stopped after generation {} (checkpoint {})",
            st.hypervolume.len(),
            checkpoint_path(&a.out).display()
        );
        return Ok(());
    }
    let f = st.front_file();
    write_atomic(&a.out, front_text(&st)?.as_bytes())?;
    std::fs::remove_file(checkpoint_path(&a.out)).ok();
    eprintln!(
        "{} evaluations in {:.1} s; front of {} members, normalised hypervolume {:.4}; wrote {}",
        f.evaluations,
        f.wall_s,
        f.members.len(),
        f.hypervolume.last().copied().unwrap_or(0.0),
        a.out.display()
    );
    Ok(())
}
