//! `feint study calibrate`: the paper-calibrated LLP rule applied to a study. Among the
//! settings that pass the capture test, the least total Table 2 shortfall after
//! re-evolving all 9 cases at the paper's budget, against the shipped LLPs' fronts; the
//! log is rewritten after every candidate so a killed calibration resumes.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::ProgressBar;

use feint::deception::front::FrontFile;
use feint::deception::settings::Preset;
use feint::deception::InputSet;
use feint::experiment::deceivability::{
    table2_shortfall, train, CalibrationBudget, CalibrationLog, Candidate, Shipped, StudyFile,
};
use feint::experiment::paper;
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;

use crate::evolve::{evolve, Args as EvolveArgs};
use crate::io::{read_text, write_atomic};
use crate::policies::{front_path_for, load_front, load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct CalibrateArgs {
    /// The speed scenario (one the paper reports: equal or superior-invader).
    #[arg(long, value_parser = Speeds::parse)]
    speeds: Speeds,
    /// The study file (deceivability.json) to take the passing settings from.
    #[arg(long)]
    from: PathBuf,
    /// Re-evolve this many passing settings, least study shortfall first (default: all).
    #[arg(long)]
    top: Option<usize>,
    /// The paper's budget.
    #[arg(long, default_value_t = 1000)]
    pop: u32,
    #[arg(long, default_value_t = 400)]
    gens: u32,
    /// The shipped LLPs and fronts to compare with.
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// Output folder: calibration-<speeds>.json, and per candidate its LLP file and 9 fronts.
    #[arg(long)]
    out: PathBuf,
}

/// Refuses to resume a log made at another `--pop` or `--gens`, naming those that differ.
fn check_budget(made: &CalibrationBudget, pop: u32, gens: u32) -> Result<(), String> {
    {
        let differ: Vec<(&str, u32, u32)> = [("--pop", made.pop, pop), ("--gens", made.gens, gens)]
            .into_iter()
            .filter(|&(_, was, now)| was != now)
            .collect();
        if differ.is_empty() {
            return Ok(());
        }
        let list = |f: &dyn Fn(u32, u32) -> u32| {
            differ
                .iter()
                .map(|&(flag, was, now)| format!("{flag} {}", f(was, now)))
                .collect::<Vec<_>>()
                .join(" ")
        };
        Err(format!(
            "was made with {}, not {}; run again with {} to resume it, or use another --out (or delete it) to start over",
            list(&|was, _| was),
            list(&|_, now| now),
            list(&|was, _| was)
        ))
    }
}

pub fn calibrate(a: CalibrateArgs) -> Result<(), String> {
    let t0 = Instant::now();
    if paper::table2(a.speeds).is_none() {
        return Err(format!(
            "the paper reports no Table 2 for {}; calibrate equal or superior-invader",
            a.speeds
        ));
    }
    let study =
        StudyFile::parse(&read_text(&a.from)?).map_err(|e| format!("{}: {e}", a.from.display()))?;
    let passing = study.passing(a.speeds);
    if passing.is_empty() {
        return Err(format!(
            "{}: no {} setting passes the capture test",
            a.from.display(),
            a.speeds
        ));
    }
    let n = a.top.unwrap_or(passing.len()).min(passing.len());
    // The shipped LLPs' 9 cells, from their fronts (the paper's budget).
    let mut shipped = [[0.0; 3]; 3];
    for g in 0..3 {
        for i in 0..3 {
            let f = load_front(&a.policies, a.speeds, g as u8 + 1, i as u8 + 1)?;
            shipped[g][i] = f.hypervolume.last().copied().unwrap_or(0.0);
        }
    }
    let shipped_shortfall = table2_shortfall(a.speeds, &shipped).unwrap_or(0.0);
    let shipped_llp = load_llp(&a.policies, a.speeds)?;
    let log = a.out.join(CalibrationLog::file_name(a.speeds));
    let mut done: Vec<Candidate> = if log.exists() {
        let made = CalibrationLog::parse(&read_text(&log)?)
            .map_err(|e| format!("{}: {e}", log.display()))?;
        // Candidates evolved at another budget, scenario or study are not comparable with
        // this run's.
        check_budget(&made.budget, a.pop, a.gens).map_err(|e| format!("{} {e}", log.display()))?;
        let from = a.from.display().to_string();
        if made.speeds != a.speeds || made.from != from {
            return Err(format!(
                "{} was made for {} from {}, not {} from {from}; use another --out (or delete it) to start over",
                log.display(),
                made.speeds,
                made.from,
                a.speeds
            ));
        }
        made.candidates
    } else {
        Vec::new()
    };
    eprintln!(
        "{}: {} passing settings, re-evolving the {n} with the least study shortfall at population {} x {} generations",
        a.speeds,
        passing.len(),
        a.pop,
        a.gens
    );
    let pb = ProgressBar::hidden();
    for r in passing.iter().take(n) {
        if done
            .iter()
            .any(|c| (c.wi, c.wd, c.seed) == (r.wi, r.wd, r.seed))
        {
            continue;
        }
        let t = Instant::now();
        let setting = r.setting();
        let llp: RuleBaseFile = train(&setting, study.budget.epochs)?;
        let dir = a.out.join(format!(
            "{}-wi{:.2}-wd{:.2}-seed{}",
            a.speeds.name(),
            r.wi,
            r.wd,
            r.seed
        ));
        let llp_file = dir.join(format!("llp-{}.json", a.speeds.name()));
        write_atomic(&llp_file, llp.to_json().as_bytes())?;
        let mut hv = [[0.0; 3]; 3];
        // The shipped LLPs are this very rule base: their fronts are its paper-budget run
        // (the same settings give the same fronts bit for bit), so it is not run again.
        let is_shipped = llp.to_json() == shipped_llp.to_json()
            && (a.pop, a.gens) == (Preset::PAPER.pop, Preset::PAPER.gens);
        if is_shipped {
            hv = shipped;
            eprintln!(
                "  W_I {:.2} W_D {:.2} seed {} is the shipped rule base: its shipped fronts count",
                r.wi, r.wd, r.seed
            );
        }
        for g in 1..=3u8 {
            for i in 1..=3u8 {
                if is_shipped {
                    continue;
                }
                let out = front_path_for(&dir, Default::default(), a.speeds, g, i);
                let ea = EvolveArgs {
                    speeds: a.speeds,
                    goal: Goal::try_from(g)?,
                    input: InputSet::from_number(i)?,
                    pop: a.pop,
                    gens: a.gens,
                    seed: 1,
                    crossover: 0.8,
                    mutation: 0.2,
                    policies: dir.clone(),
                    out: out.clone(),
                    resume: false,
                    force: true,
                    no_checkpoint: true,
                    stop_after: None,
                    quiet: true,
                    starts: 1,
                    start_dist: feint::deception::starts::StartSpec::PAPER,
                    start_seed: 0,
                    objectives: feint::deception::settings::Objectives::Paper,
                    defender: Default::default(),
                };
                let st = evolve(&ea, &llp, &pb)?;
                let ff: FrontFile = st.front_file();
                write_atomic(&out, ff.to_json().as_bytes())?;
                hv[(g - 1) as usize][(i - 1) as usize] =
                    ff.hypervolume.last().copied().unwrap_or(0.0);
            }
        }
        let c = Candidate {
            wi: r.wi,
            wd: r.wd,
            seed: r.seed,
            study_shortfall: r.shortfall(),
            hypervolume: hv,
            shortfall: table2_shortfall(a.speeds, &hv).unwrap_or(0.0),
            wall_s: t.elapsed().as_secs_f64(),
        };
        eprintln!(
            "  W_I {:.2} W_D {:.2} seed {}: shortfall {:.3} (shipped {:.3}), {:.0} s",
            c.wi, c.wd, c.seed, c.shortfall, shipped_shortfall, c.wall_s
        );
        done.push(c);
        // Written after every candidate, so a stopped calibration resumes from here; a
        // run with nothing left to evolve leaves the file as it is.
        write_log(
            &log,
            &a,
            passing.len(),
            n,
            &shipped,
            shipped_shortfall,
            &done,
        )?;
    }
    let best = done
        .iter()
        .min_by(|x, y| x.shortfall.total_cmp(&y.shortfall))
        .ok_or("no candidate was evolved")?;
    let llp = shipped_llp;
    println!(
        "{}: shipped LLPs (W_I {} W_D {} seed {}) total Table 2 shortfall {:.3}",
        a.speeds, llp.facl.weights.wi, llp.facl.weights.wd, llp.seed, shipped_shortfall
    );
    println!(
        "best of {} re-evolved passing settings: W_I {:.2} W_D {:.2} seed {}, shortfall {:.3}, cells (G x input) {:?}",
        done.len(),
        best.wi,
        best.wd,
        best.seed,
        best.shortfall,
        best.hypervolume
    );
    println!(
        "decision: {}",
        if best.shortfall < shipped_shortfall {
            "the calibrated setting is closer to Table 2 than the shipped LLPs; ship it"
        } else {
            "the shipped LLPs are at least as close to Table 2; keep them"
        }
    );
    eprintln!(
        "{:.0} s; wrote {}",
        t0.elapsed().as_secs_f64(),
        log.display()
    );
    Ok(())
}

fn write_log(
    log: &Path,
    a: &CalibrateArgs,
    passing: usize,
    n: usize,
    shipped: &[[f64; 3]; 3],
    shipped_shortfall: f64,
    done: &[Candidate],
) -> Result<(), String> {
    let file = CalibrationLog {
        speeds: a.speeds,
        from: a.from.display().to_string(),
        budget: CalibrationBudget {
            pop: a.pop,
            gens: a.gens,
            seed: 1,
        },
        passing_settings: passing,
        re_evolved: n,
        shipped: Shipped {
            hypervolume: *shipped,
            shortfall: shipped_shortfall,
        },
        candidates: done.to_vec(),
    };
    write_atomic(log, file.to_json()?.as_bytes())
}
