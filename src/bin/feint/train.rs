//! `feint train-llp`: FACL training of both LLPs for one speed scenario.

use std::path::PathBuf;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use feint::game::{Outcome, RewardWeights, Speeds};
use feint::learn::file::RuleBaseFile;
use feint::learn::{FaclConfig, Trainer};

use crate::io::write_atomic;

#[derive(clap::Args)]
pub struct Args {
    /// Speed scenario: equal, superior-invader or superior-defender.
    #[arg(long, value_parser = Speeds::parse)]
    pub speeds: Speeds,
    /// Training games.
    #[arg(long, default_value_t = FaclConfig::paper().epochs)]
    pub epochs: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Reward weight W_I of eq. 12.
    #[arg(long, default_value_t = RewardWeights::PAPER.wi)]
    pub wi: f64,
    /// Reward weight W_D of eq. 12.
    #[arg(long, default_value_t = RewardWeights::PAPER.wd)]
    pub wd: f64,
    /// Output rule-base file (feint-llp JSON). Missing folders on the path are created.
    #[arg(long)]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

pub fn config(epochs: u32, wi: f64, wd: f64) -> FaclConfig {
    FaclConfig {
        epochs,
        weights: RewardWeights { wi, wd },
        ..FaclConfig::paper()
    }
}

/// A rule-base file as text, checked by its loader first: a run never writes a file its
/// own loader refuses.
pub fn llp_text(f: &RuleBaseFile) -> Result<String, String> {
    let text = f.to_json();
    RuleBaseFile::parse(&text).map_err(|e| {
        format!("the trained rule base does not pass its loader, so it is not written: {e}")
    })?;
    Ok(text)
}

pub fn run(a: Args) -> Result<(), String> {
    crate::io::check_out_file(&a.out)?;
    let c = config(a.epochs, a.wi, a.wd);
    let mut t = Trainer::new(c, a.speeds, a.seed)?;
    let pb = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(a.epochs as u64)
    };
    pb.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} epochs  {per_sec}  ETA {eta}  {msg}")
            .map_err(|e| e.to_string())?,
    );
    // Moving outcome rates over the last 500 epochs.
    let window = 500usize;
    let mut recent: std::collections::VecDeque<Outcome> = Default::default();
    let t0 = Instant::now();
    let mut steps = 0u64;
    while !t.is_done() {
        let r = t.run_epoch();
        steps += r.steps as u64;
        recent.push_back(r.outcome);
        if recent.len() > window {
            recent.pop_front();
        }
        if r.epoch % 100 == 0 || t.is_done() {
            let n = recent.len() as f64;
            let rate = |o| recent.iter().filter(|&&x| x == o).count() as f64 / n * 100.0;
            pb.set_position(t.epoch as u64);
            pb.set_message(format!(
                "capture {:.0}%  invasion {:.0}%  timeout {:.0}%",
                rate(Outcome::Capture),
                rate(Outcome::Invasion),
                rate(Outcome::Timeout)
            ));
        }
    }
    pb.finish();
    let wall = t0.elapsed().as_secs_f64();
    write_atomic(&a.out, llp_text(&t.to_file())?.as_bytes())?;
    eprintln!(
        "trained {} epochs ({} steps) in {:.2} s ({:.0} steps/s); wrote {}",
        t.epoch,
        steps,
        wall,
        steps as f64 / wall,
        a.out.display()
    );
    Ok(())
}
