//! `feint capture-test` (paper Fig. 4) and `feint sweep-llp` (the reward-weight search the
//! paper's authors did by trial and error, as a command).

use std::path::PathBuf;

use rayon::prelude::*;

use feint::belief::Defender;
use feint::experiment::capture::{
    capture_cases, capture_cases_with, worst_error, CaptureCase, CAPTURE_TOLERANCE,
};
use feint::game::Speeds;
use feint::learn::file::RuleBaseFile;
use feint::learn::{FaclConfig, Trainer};

use crate::io::write_atomic;
use crate::policies::{load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct CaptureArgs {
    /// Folder with llp-<speeds>.json files.
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// Print a JSON array of the 9 cases.
    #[arg(long)]
    json: bool,
    /// Play the games as deception games against this defender, NAME[:k=v,...] (with one
    /// goal every belief model believes it).
    #[arg(long, value_parser = Defender::parse)]
    defender: Option<Defender>,
}

pub fn capture_test(a: CaptureArgs) -> Result<(), String> {
    let mut all: Vec<CaptureCase> = Vec::new();
    for s in Speeds::ALL {
        let f = load_llp(&a.policies, s)?;
        all.extend(match a.defender {
            Some(d) => capture_cases_with(&f, d),
            None => capture_cases(&f),
        });
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&all).map_err(|e| e.to_string())?
        );
    } else {
        println!(
            "{:<18} {:>4} {:>9} {:>18} {:>18} {:>8} {:>7}",
            "speeds", "goal", "outcome", "capture point", "optimal point", "error", "time"
        );
        let pt = |p: Option<[f64; 2]>| {
            p.map_or("-".to_string(), |p| format!("({:.2}, {:.2})", p[0], p[1]))
        };
        for c in &all {
            println!(
                "{:<18} {:>4} {:>9} {:>18} {:>18} {:>8} {:>6.1}s",
                c.speeds.name(),
                format!("G{}", c.goal),
                c.outcome.name(),
                pt(c.capture_point),
                pt(c.optimal_capture_point),
                c.distance_to_optimal
                    .map_or("-".into(), |d| format!("{d:.3}")),
                c.time_s
            );
        }
        let pass = all.iter().filter(|c| c.passes(CAPTURE_TOLERANCE)).count();
        println!(
            "{pass}/{} cases captured within {CAPTURE_TOLERANCE} of the optimal capture point",
            all.len()
        );
    }
    Ok(())
}

/// A comma-separated list of values.
fn list<T: std::str::FromStr>(s: &str) -> Result<Vec<T>, String> {
    s.split(',')
        .map(|x| {
            x.trim()
                .parse::<T>()
                .map_err(|_| format!("cannot parse {x:?} in list {s:?}"))
        })
        .collect()
}

#[derive(clap::Args)]
pub struct SweepArgs {
    #[arg(long, value_parser = Speeds::parse)]
    speeds: Speeds,
    /// Comma-separated W_I values.
    #[arg(long, default_value = "0.6,0.65,0.7,0.75")]
    wi: String,
    /// Comma-separated W_D values.
    #[arg(long, default_value = "0.5,0.6,0.7,0.8")]
    wd: String,
    /// Comma-separated seeds.
    #[arg(long, default_value = "1,2,3")]
    seeds: String,
    #[arg(long, default_value_t = FaclConfig::paper().epochs)]
    epochs: u32,
    /// Write the best setting's rule-base file here (missing folders are created).
    #[arg(long)]
    out_best: Option<PathBuf>,
    /// One JSON object per line instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn sweep(a: SweepArgs) -> Result<(), String> {
    if let Some(p) = &a.out_best {
        crate::io::check_out_file(p)?;
    }
    let wis: Vec<f64> = list(&a.wi)?;
    let wds: Vec<f64> = list(&a.wd)?;
    let seeds: Vec<u64> = list(&a.seeds)?;
    let mut settings = Vec::new();
    for &wi in &wis {
        for &wd in &wds {
            for &seed in &seeds {
                settings.push((wi, wd, seed));
            }
        }
    }
    for &(wi, wd, _) in &settings {
        crate::train::config(a.epochs, wi, wd).validate()?;
    }
    eprintln!(
        "sweeping {} settings of {} epochs on {} threads",
        settings.len(),
        a.epochs,
        rayon::current_num_threads()
    );
    // Each setting is independent and seeded, so the results do not depend on the threads.
    let mut results: Vec<(f64, f64, u64, Vec<CaptureCase>, RuleBaseFile)> = settings
        .par_iter()
        .map(|&(wi, wd, seed)| {
            let mut t = Trainer::new(crate::train::config(a.epochs, wi, wd), a.speeds, seed)?;
            while !t.is_done() {
                t.run_epoch();
            }
            let f = t.to_file();
            Ok((wi, wd, seed, capture_cases(&f), f))
        })
        .collect::<Result<_, String>>()?;
    results.sort_by(|x, y| worst_error(&x.3).total_cmp(&worst_error(&y.3)));
    for (wi, wd, seed, cases, _) in &results {
        let errs: Vec<Option<f64>> = cases
            .iter()
            .map(|c| {
                if c.outcome == feint::game::Outcome::Capture {
                    c.distance_to_optimal
                } else {
                    None
                }
            })
            .collect();
        if a.json {
            println!(
                "{}",
                serde_json::json!({"speeds": a.speeds.name(), "wi": wi, "wd": wd, "seed": seed, "epochs": a.epochs, "worst_error": worst_error(cases), "errors": errs})
            );
        } else {
            let e = errs
                .iter()
                .map(|e| e.map_or(" lost".into(), |d| format!("{d:5.2}")))
                .collect::<Vec<_>>()
                .join(" ");
            println!(
                "wi {wi:.3} wd {wd:.3} seed {seed:>3}  worst {:6.3}  G1..G3 {e}",
                worst_error(cases)
            );
        }
    }
    if let (Some(path), Some(best)) = (a.out_best, results.first()) {
        write_atomic(&path, crate::train::llp_text(&best.4)?.as_bytes())?;
        eprintln!(
            "best: W_I {} W_D {} seed {} (worst error {:.3}) written to {}",
            best.0,
            best.1,
            best.2,
            worst_error(&best.3),
            path.display()
        );
    }
    Ok(())
}
