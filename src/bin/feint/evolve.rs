//! `feint evolve`: NSGA-II on one deception case, with a checkpoint every generation.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use feint::belief::Defender;
use feint::deception::settings::{EvolveSettings, Preset};
use feint::experiment::evolve::{llp_provenance, EvolveState, Termination};
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;
use feint::moo::Parallel;

use crate::io::{read_text, write_atomic};
use crate::policies::{load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, value_parser = Speeds::parse)]
    pub speeds: Speeds,
    /// The invader's true goal: 1, 2 or 3.
    #[arg(long, value_parser = Goal::parse)]
    pub goal: Goal,
    /// HLP input set: 1, 2 or 3.
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3))]
    pub input: u8,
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
    /// Folder with the LLP files (llp-<speeds>.json).
    #[arg(long, default_value = DEFAULT_POLICIES)]
    pub policies: PathBuf,
    /// Output front file (feint-front JSON); the checkpoint is <out>.ckpt. Missing
    /// folders on the path are created.
    #[arg(long)]
    pub out: PathBuf,
    /// Continue from <out>.ckpt.
    #[arg(long)]
    pub resume: bool,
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
    }
}

/// Run (or continue) one case; returns the final state.
pub fn evolve(a: &Args, llp: &RuleBaseFile, pb: &ProgressBar) -> Result<EvolveState, String> {
    let ckpt = checkpoint_path(&a.out);
    let wanted = settings(a, llp);
    wanted.validate()?;
    let mut st = if a.resume && ckpt.exists() {
        let st = EvolveState::from_checkpoint(&read_text(&ckpt)?)
            .map_err(|e| format!("{}: not a valid checkpoint ({e})", ckpt.display()))?;
        if st.settings != wanted {
            return Err(format!(
                "{}: was made with other settings ({:?}); run without --resume to start over",
                ckpt.display(),
                st.settings
            ));
        }
        st
    } else {
        EvolveState::new(wanted)?
    };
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

pub fn run(a: Args) -> Result<(), String> {
    crate::io::check_out_file(&a.out)?;
    let llp = load_llp(&a.policies, a.speeds)?;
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
    write_atomic(&a.out, f.to_json().as_bytes())?;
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
