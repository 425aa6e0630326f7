//! `feint study deceivability`: a measured study over many LLP settings.
//!
//! `deceivability` trains, capture-tests and deceives every (W_I, W_D, seed) setting of a
//! grid (`experiment::deceivability`), the settings in parallel, and keeps
//! `DIR/deceivability.json` current after every setting, so a killed study continues
//! where it stopped.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use feint::experiment::deceivability::{
    default_grid, figure, run_setting, Budget, Setting, SettingResult, StudyFile,
};
use feint::experiment::paper;
use feint::game::Speeds;

use crate::cpu::Reading;
use crate::io::{read_text, write_atomic};
use crate::progress::Progress;

/// A comma-separated list of values.
fn list<T: std::str::FromStr>(s: &str, what: &str) -> Result<Vec<T>, String> {
    let v: Vec<T> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<T>()
                .map_err(|_| format!("--{what}: cannot parse {x:?} in {s:?}"))
        })
        .collect::<Result<_, _>>()?;
    if v.is_empty() {
        return Err(format!("--{what} is empty"));
    }
    Ok(v)
}

#[derive(clap::Args)]
pub struct Args {
    /// Speed scenarios, comma-separated (equal, superior-invader, superior-defender).
    #[arg(long)]
    speeds: String,
    /// Comma-separated W_I values (default 0.50, 0.55, ..., 0.90).
    #[arg(long)]
    wi: Option<String>,
    /// Comma-separated W_D values (default 0.30, 0.35, ..., 0.90).
    #[arg(long)]
    wd: Option<String>,
    /// Comma-separated training seeds (default 1,2,3,4).
    #[arg(long)]
    seeds: Option<String>,
    /// FACL training games per setting.
    #[arg(long, default_value_t = 20_000)]
    epochs: u32,
    /// Population of each evolve run.
    #[arg(long, default_value_t = 200)]
    pop: u32,
    /// Generations of each evolve run (the initial population counting as the first).
    #[arg(long, default_value_t = 60)]
    gens: u32,
    /// Output folder: deceivability.json (kept current, resumed from) and deceivability.svg.
    #[arg(long)]
    out: PathBuf,
    /// Print the summary as one JSON object instead of tables.
    #[arg(long)]
    json: bool,
    /// Run at most this many new settings in this invocation (for tests of resuming).
    #[arg(long, hide = true)]
    stop_after: Option<usize>,
    #[arg(long)]
    quiet: bool,
}

fn study_path(dir: &Path) -> PathBuf {
    dir.join("deceivability.json")
}

fn load_study(path: &Path, budget: &Budget) -> Result<StudyFile, String> {
    if !path.exists() {
        return Ok(StudyFile::new(budget.clone()));
    }
    let f = StudyFile::parse(&read_text(path)?).map_err(|e| format!("{}: {e}", path.display()))?;
    if f.budget != *budget {
        return Err(format!(
            "{} was made with another budget ({:?}); use another --out or delete it to start over",
            path.display(),
            f.budget
        ));
    }
    Ok(f)
}

pub fn deceivability(a: Args) -> Result<(), String> {
    let t0 = Instant::now();
    let cpu0 = Reading::process();
    let speeds: Vec<Speeds> = a
        .speeds
        .split(',')
        .map(|s| Speeds::parse(s.trim()).map_err(|e| format!("--speeds: {e}")))
        .collect::<Result<_, _>>()?;
    let (dwi, dwd, dseeds) = default_grid();
    let wis: Vec<f64> = a.wi.as_deref().map_or(Ok(dwi), |s| list(s, "wi"))?;
    let wds: Vec<f64> = a.wd.as_deref().map_or(Ok(dwd), |s| list(s, "wd"))?;
    let seeds: Vec<u64> = a
        .seeds
        .as_deref()
        .map_or(Ok(dseeds), |s| list(s, "seeds"))?;
    if a.pop < 4 || a.pop % 2 != 0 {
        return Err(format!(
            "--pop must be an even number of at least 4, got {}",
            a.pop
        ));
    }
    if a.gens == 0 {
        return Err("--gens must be at least 1".into());
    }
    let budget = Budget {
        epochs: a.epochs,
        pop: a.pop,
        gens: a.gens,
        ..Budget::reduced()
    };
    for &wi in &wis {
        for &wd in &wds {
            feint::experiment::deceivability::facl_config(a.epochs, wi, wd).validate()?;
        }
    }
    // Seeds outermost, then the scenarios interleaved: a study stopped early has covered
    // the whole grid of weights for its first seeds, in every scenario.
    let mut grid = Vec::new();
    for &seed in &seeds {
        for &wi in &wis {
            for &wd in &wds {
                for &s in &speeds {
                    grid.push(Setting {
                        speeds: s,
                        wi,
                        wd,
                        seed,
                    });
                }
            }
        }
    }
    let path = study_path(&a.out);
    let file = load_study(&path, &budget)?;
    let mut pending: Vec<Setting> = grid.iter().filter(|s| !file.has(s)).copied().collect();
    let done_before = grid.len() - pending.len();
    if let Some(n) = a.stop_after {
        pending.truncate(n);
    }
    eprintln!(
        "{} settings ({} already in {}), {} to run on {} threads",
        grid.len(),
        done_before,
        path.display(),
        pending.len(),
        rayon::current_num_threads()
    );
    let pb = Progress::new(pending.len() as u64, "settings", a.quiet)?;
    let shared = Mutex::new((file, t0.elapsed().as_secs_f64()));
    // Each setting is independent and seeded, and the file keeps grid order, so the
    // results do not depend on the threads. The threads take settings in order from one
    // counter, and every finished setting is written at once.
    let next = AtomicUsize::new(0);
    let one = |s: &Setting| -> Result<(), String> {
        let t = Instant::now();
        let cpu = Reading::thread();
        let mut r = run_setting(s, &budget)?;
        r.wall_s = t.elapsed().as_secs_f64();
        r.cpu_s = cpu.seconds_to(Reading::thread());
        let msg = format!(
            "last: {} W_I {} W_D {} seed {}: HV {:.3}",
            s.speeds, s.wi, s.wd, s.seed, r.mean_hypervolume
        );
        let mut g = shared
            .lock()
            .map_err(|_| "a study thread panicked".to_string())?;
        let (file, mark) = &mut *g;
        file.insert(r);
        let now = t0.elapsed().as_secs_f64();
        file.elapsed_s += now - *mark;
        *mark = now;
        write_atomic(&path, file.to_json().as_bytes())?;
        pb.inc(msg);
        Ok(())
    };
    let failed = AtomicBool::new(false);
    std::thread::scope(|sc| {
        let workers: Vec<_> = (0..rayon::current_num_threads().max(1))
            .map(|_| {
                sc.spawn(|| -> Result<(), String> {
                    while !failed.load(Ordering::Relaxed) {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        let Some(s) = pending.get(k) else {
                            return Ok(());
                        };
                        if let Err(e) = one(s) {
                            failed.store(true, Ordering::Relaxed);
                            return Err(e);
                        }
                    }
                    Ok(())
                })
            })
            .collect();
        workers
            .into_iter()
            .map(|w| {
                w.join()
                    .unwrap_or_else(|_| Err("a study thread panicked".into()))
            })
            .collect::<Result<Vec<()>, String>>()
    })?;
    pb.finish();
    let (mut file, mark) = shared
        .into_inner()
        .map_err(|_| "a study thread panicked".to_string())?;
    file.elapsed_s += t0.elapsed().as_secs_f64() - mark;
    write_atomic(&path, file.to_json().as_bytes())?;
    write_atomic(&a.out.join("deceivability.svg"), figure(&file).as_bytes())?;
    let in_grid: Vec<&SettingResult> = file
        .settings
        .iter()
        .filter(|r| grid.contains(&r.setting()))
        .collect();
    let missing = grid.len() - in_grid.len();
    print_summary(&file, &speeds, missing, a.json)?;
    let cpu = cpu0
        .seconds_to(Reading::process())
        .map_or(String::new(), |s| format!(", {s:.1} s of CPU time"));
    eprintln!(
        "this run: {} settings in {:.1} s{cpu}; the file: {} settings, {:.1} s of wall time ({:.1} s of setting work); wrote {} and deceivability.svg",
        pending.len(),
        t0.elapsed().as_secs_f64(),
        file.settings.len(),
        file.elapsed_s,
        file.wall_s,
        path.display()
    );
    Ok(())
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |x| format!("{x:.digits$}"))
}

/// Per scenario: how many settings pass, the best passing settings, the best hypervolume
/// any passing setting reaches per goal against the paper, and whether each goal invades
/// with some passing setting.
fn print_summary(
    file: &StudyFile,
    speeds: &[Speeds],
    missing: usize,
    json: bool,
) -> Result<(), String> {
    let mut out = Vec::new();
    for &s in speeds {
        let all = file.settings.iter().filter(|r| r.speeds == s).count();
        let passing = file.passing(s);
        let best_per_goal: Vec<serde_json::Value> = (0..3)
            .map(|g| {
                let best = passing
                    .iter()
                    .max_by(|a, b| a.cases[g].hypervolume.total_cmp(&b.cases[g].hypervolume));
                serde_json::json!({
                    "goal": g + 1,
                    "best_hypervolume": best.map(|r| r.cases[g].hypervolume),
                    "paper_hypervolume": paper::table2(s).map(|t| t[g][file.budget.input as usize - 1]),
                    "best_setting": best.map(|r| serde_json::json!({"wi": r.wi, "wd": r.wd, "seed": r.seed})),
                    "invading_passing_settings": passing.iter().filter(|r| r.cases[g].invades).count(),
                })
            })
            .collect();
        out.push(serde_json::json!({
            "speeds": s.name(),
            "settings": all,
            "passing": passing.len(),
            "best": passing.iter().take(5).map(|r| serde_json::json!({
                "wi": r.wi, "wd": r.wd, "seed": r.seed, "worst_capture_error": r.worst_capture_error(),
                "shortfall": r.shortfall(), "mean_hypervolume": r.mean_hypervolume,
                "cases": r.cases,
            })).collect::<Vec<_>>(),
            "per_goal": best_per_goal,
        }));
        if json {
            continue;
        }
        println!(
            "{s}: {all} settings, {} pass the capture test (every goal captured within 1.0 of the optimal point)",
            passing.len()
        );
        println!(
            "  best passing settings (least Table 2 shortfall over the 3 goals, input set {}):",
            file.budget.input
        );
        for r in passing.iter().take(5) {
            let cells: Vec<String> = r
                .cases
                .iter()
                .map(|c| {
                    format!(
                        "G{} {:.3} m {} d {} lag {}",
                        c.goal,
                        c.hypervolume,
                        fmt_opt(c.m, 0),
                        fmt_opt(c.d, 1),
                        fmt_opt(c.belief_lag_s, 1)
                    )
                })
                .collect();
            println!(
                "    W_I {:.2} W_D {:.2} seed {}  error {:.2}  shortfall {:.3}  {}",
                r.wi,
                r.wd,
                r.seed,
                r.worst_capture_error(),
                r.shortfall(),
                cells.join("  ")
            );
        }
        for v in &best_per_goal {
            println!(
                "  G{}: best hypervolume of a passing setting {} (paper {}), {} passing settings invade",
                v["goal"],
                fmt_opt(v["best_hypervolume"].as_f64(), 3),
                fmt_opt(v["paper_hypervolume"].as_f64(), 3),
                v["invading_passing_settings"]
            );
        }
    }
    if missing > 0 && !json {
        println!("{missing} settings of the grid are not in the file yet (run the same command again to continue)");
    }
    if json {
        println!(
            "{}",
            serde_json::json!({"scenarios": out, "missing": missing, "elapsed_s": file.elapsed_s, "wall_s": file.wall_s})
        );
    }
    Ok(())
}
