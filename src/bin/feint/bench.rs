//! `feint bench`: throughput of the full deception game on one core, as the median of
//! several repeats after a warm-up; and the wall time of the paper's full budget (27 cases
//! × population 1000 × 400 generations), estimated from that rate and, when the shipped
//! fronts were evolved at that budget, measured.

use std::path::PathBuf;
use std::time::Instant;

use feint::deception::front::{pack_genes, FrontFile, Member, FORMAT, VERSION};
use feint::deception::lanes::{vector_isa, Build, LANES};
use feint::deception::settings::EvolveSettings;
use feint::deception::{Case, InputSet, HLP_RULES};
use feint::experiment::bench::{
    bench_workload, bench_workload_build, bench_workload_lanes, bench_workload_starts, BenchResult,
    BenchWorkload, MultiStart, Part, StepInputs,
};
use feint::game::{Goal, Speeds};

use crate::policies::{load_front, load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Number of timed repeats (the median is reported).
    #[arg(long, default_value_t = 7)]
    repeats: usize,
    /// Game steps per repeat.
    #[arg(long, default_value_t = 2_000_000)]
    steps: u64,
    /// Folder with the shipped LLPs and fronts (for realistic game lengths and the measured budget).
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// Members of the synthetic front whose loading is timed (the paper's population).
    #[arg(long, default_value_t = 1000)]
    front_members: u32,
    /// Starts per chromosome of the multi-start line (box starts, robust objectives).
    #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(1..=1024))]
    multi_starts: u32,
}

/// A valid front of `n` members at population `n` (distinct genes, objectives on a
/// falling line), as `feint evolve` would write it.
fn synthetic_front(n: u32) -> Result<String, String> {
    let members = (0..n)
        .map(|k| {
            let genes: Vec<u8> = (0..HLP_RULES)
                .map(|i| 1 + ((i as u64 * 7 + k as u64 * 13) % 3) as u8)
                .collect();
            Member {
                objectives: vec![k as f64, 0.05 + 0.9 * (n - k) as f64 / n as f64],
                genes: pack_genes(&genes),
            }
        })
        .collect();
    let f = FrontFile {
        format: FORMAT.into(),
        version: VERSION,
        code_version: env!("CARGO_PKG_VERSION").into(),
        settings: EvolveSettings {
            pop: n.max(4),
            gens: 1,
            ..EvolveSettings::paper(
                Speeds::Equal,
                Goal::ALL[0],
                InputSet::One,
                "synthetic".into(),
            )
        },
        hypervolume: vec![0.5],
        evaluations: n as u64,
        wall_s: 0.0,
        members,
    };
    f.validate()?;
    Ok(f.to_json())
}

/// The median time to load (parse and check) `text` as a front, over `repeats` loads.
fn front_load_s(text: &str, repeats: usize) -> Result<f64, String> {
    FrontFile::parse(text)?; // warm-up
    let mut times: Vec<f64> = (0..repeats.max(1))
        .map(|_| {
            let t = Instant::now();
            let f = FrontFile::parse(text);
            let dt = t.elapsed().as_secs_f64();
            std::hint::black_box(f.is_ok());
            dt
        })
        .collect();
    times.sort_by(f64::total_cmp);
    Ok(times[times.len() / 2])
}

/// The paper's budget: 27 cases × 1000 × 400 evaluations (the initial population is the first generation).
const PAPER_EVALUATIONS: f64 = 27.0 * 1000.0 * 400.0;

/// One timed run of `play`: its rate and mean game length.
fn timed(
    w: &BenchWorkload,
    play: &dyn Fn(&BenchWorkload, u64) -> BenchResult,
    steps: u64,
) -> (f64, f64) {
    let t = Instant::now();
    let done = play(w, steps);
    let rate = done.steps as f64 / t.elapsed().as_secs_f64();
    std::hint::black_box(done.checksum);
    (rate, done.steps as f64 / done.games as f64)
}

/// The median, lowest and highest of `rates`.
fn spread(mut rates: Vec<f64>) -> (f64, f64, f64) {
    rates.sort_by(f64::total_cmp);
    (rates[rates.len() / 2], rates[0], rates[rates.len() - 1])
}

/// The median, lowest and highest rate of `repeats` timed runs of `play` after a warm-up,
/// and the mean game length.
fn median_rate(
    w: &BenchWorkload,
    play: &dyn Fn(&BenchWorkload, u64) -> BenchResult,
    steps: u64,
    repeats: usize,
) -> (f64, f64, f64, f64) {
    play(w, steps / 4); // warm-up: caches, branch predictors, CPU frequency
    let runs: Vec<(f64, f64)> = (0..repeats.max(1)).map(|_| timed(w, play, steps)).collect();
    let (median, lo, hi) = spread(runs.iter().map(|r| r.0).collect());
    (median, lo, hi, runs[0].1)
}

/// Each costly part of a step timed alone over inputs recorded from the workload's games:
/// nanoseconds per game step (ns per call × calls per step), median of `repeats` timings.
fn part_costs(w: &BenchWorkload, repeats: usize) -> Vec<(Part, f64)> {
    let inputs = StepInputs::record(w, 20_000);
    Part::ALL
        .iter()
        .map(|&part| {
            inputs.run(w, part); // warm-up
            let mut per_call = Vec::with_capacity(repeats);
            for _ in 0..repeats.max(1) {
                let t = Instant::now();
                let (mut calls, mut sum) = (0u64, 0.0);
                // At least 20 ms per timing, so the clock's resolution does not matter.
                while calls == 0 || t.elapsed().as_secs_f64() < 0.02 {
                    let (n, c) = inputs.run(w, part);
                    calls += n;
                    sum += c;
                }
                per_call.push(t.elapsed().as_secs_f64() * 1e9 / calls as f64);
                std::hint::black_box(sum);
            }
            per_call.sort_by(f64::total_cmp);
            (
                part,
                per_call[per_call.len() / 2] * part.calls_per_step() as f64,
            )
        })
        .collect()
}

pub fn run(a: Args) -> Result<(), String> {
    // With the shipped LLPs when present (realistic games); otherwise pseudo-random ones.
    let w = match load_llp(&a.policies, Speeds::Equal) {
        Ok(f) => BenchWorkload::with_llps(Case::from_rule_base(&f, Goal::ALL[0])),
        Err(_) => BenchWorkload::new(),
    };
    // The optimiser's engine (lanes) and one game at a time (the page, `feint play`),
    // repeats alternating so a noisy moment hits both alike.
    bench_workload_lanes(&w, a.steps / 4); // warm-up, once per engine
    bench_workload(&w, a.steps / 4);
    let multi = MultiStart::new(&w, a.multi_starts);
    let play_multi = |_: &BenchWorkload, n: u64| bench_workload_starts(&multi, n);
    play_multi(&w, a.steps / 4);
    let (mut lanes_runs, mut scalar_runs, mut multi_runs) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..a.repeats.max(1) {
        lanes_runs.push(timed(&w, &bench_workload_lanes, a.steps));
        scalar_runs.push(timed(&w, &bench_workload, a.steps));
        multi_runs.push(timed(&w, &play_multi, a.steps));
    }
    let (multi_rate, multi_lo, multi_hi) = spread(multi_runs.iter().map(|r| r.0).collect());
    let steps_per_game = lanes_runs[0].1;
    let (median, lo, hi) = spread(lanes_runs.iter().map(|r| r.0).collect());
    let (scalar, scalar_lo, scalar_hi) = spread(scalar_runs.iter().map(|r| r.0).collect());
    // Every build of the lanes engine this CPU can run, each its median of the repeats.
    let builds: Vec<(Build, f64)> = Build::all_available()
        .into_iter()
        .map(|b| {
            let play = move |w: &BenchWorkload, n: u64| bench_workload_build(w, n, Some(b));
            (b, median_rate(&w, &play, a.steps, a.repeats).0)
        })
        .collect();
    let parts = part_costs(&w, a.repeats);
    let ns_per_step = 1e9 / median;
    let scalar_ns_per_step = 1e9 / scalar;
    let engine = match vector_isa() {
        "baseline" => "one game at a time (no vector instructions to use)".to_string(),
        isa => format!("{LANES} games in lanes ({isa})"),
    };
    let parts_sum: f64 = parts.iter().map(|p| p.1).sum();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    // Mean game length of the shipped runs' evaluations is not stored; random chromosomes
    // (what the first generations are made of) give the estimate's game length.
    let estimated = PAPER_EVALUATIONS * steps_per_game / (median * threads as f64);
    let mut measured: Option<f64> = Some(0.0);
    for s in Speeds::ALL {
        for g in 1..=3 {
            for i in 1..=3 {
                match load_front(&a.policies, s, g, i) {
                    Ok(f) if f.settings.pop == 1000 && f.settings.gens == 400 => {
                        measured = measured.map(|m| m + f.wall_s)
                    }
                    _ => measured = None,
                }
            }
        }
    }
    let front = synthetic_front(a.front_members)?;
    let front_s = front_load_s(&front, a.repeats)?;
    let front_mb_per_s = front.len() as f64 / 1e6 / front_s;
    if a.json {
        println!(
            "{}",
            serde_json::json!({
                "front_load_members": a.front_members,
                "front_load_bytes": front.len(),
                "front_load_s": front_s,
                "front_load_mb_per_s": front_mb_per_s,
                "workload": w.describe(),
                "game_steps_per_s": median,
                "engine": engine,
                "lanes": LANES,
                "vector_isa": vector_isa(),
                "scalar_game_steps_per_s": scalar,
                "scalar_min_steps_per_s": scalar_lo,
                "scalar_max_steps_per_s": scalar_hi,
                "scalar_ns_per_step": scalar_ns_per_step,
                "lanes_speedup": median / scalar,
                "multi_start_starts": multi.starts(),
                "multi_start_steps_per_s": multi_rate,
                "multi_start_min_steps_per_s": multi_lo,
                "multi_start_max_steps_per_s": multi_hi,
                "multi_start_ratio": multi_rate / median,
                "lanes_builds_steps_per_s": builds
                    .iter()
                    .map(|(b, r)| (b.name().to_string(), serde_json::json!(r)))
                    .collect::<serde_json::Map<_, _>>(),
                "repeats": a.repeats,
                "steps_per_repeat": a.steps,
                "min_steps_per_s": lo,
                "max_steps_per_s": hi,
                "mean_steps_per_game": steps_per_game,
                "threads": threads,
                "paper_budget_evaluations": PAPER_EVALUATIONS,
                "paper_budget_estimated_s": estimated,
                "paper_budget_measured_s": measured,
                "ns_per_step": ns_per_step,
                "parts_ns_per_step": parts
                    .iter()
                    .map(|(p, ns)| (p.key().to_string(), serde_json::json!(ns)))
                    .collect::<serde_json::Map<_, _>>(),
                "parts_sum_ns_per_step": parts_sum,
            })
        );
    } else {
        println!("workload               {}", w.describe());
        println!(
            "game steps/s (1 core)  {median:.0} (median of {}; range {lo:.0} .. {hi:.0}); the optimiser's engine: {engine}",
            a.repeats
        );
        println!(
            "one game at a time     {scalar:.0} (median of {}; range {scalar_lo:.0} .. {scalar_hi:.0}); the page's and feint play's engine; lanes {:.2} x",
            a.repeats,
            median / scalar
        );
        println!(
            "multi-start            {multi_rate:.0} (median of {}; range {multi_lo:.0} .. {multi_hi:.0}); every chromosome from {} box starts, robust objectives; {:.2} x the single-start lanes rate",
            a.repeats,
            multi.starts(),
            multi_rate / median
        );
        let list = builds
            .iter()
            .map(|(b, r)| format!("{} {:.2} M ({:.2} x)", b.name(), r / 1e6, r / scalar))
            .collect::<Vec<_>>()
            .join(" · ");
        println!(
            "lanes builds           {list} (each alone, median of {})",
            a.repeats
        );
        println!("mean steps per game    {steps_per_game:.0}");
        let list = parts
            .iter()
            .map(|(p, ns)| format!("{} ×{} {ns:.1}", p.key(), p.calls_per_step()))
            .collect::<Vec<_>>()
            .join(" · ");
        println!(
            "ns per step            {ns_per_step:.1} (10 M steps/s is 100.0); one game at a time {scalar_ns_per_step:.1}, its parts timed alone: {list} = {parts_sum:.1}"
        );
        println!(
            "paper budget estimate  {estimated:.0} s on {threads} threads (27 × 1000 × 400 games)"
        );
        match measured {
            Some(m) => {
                println!("paper budget measured  {m:.0} s (sum of the shipped fronts' wall times)")
            }
            None => println!(
                "paper budget measured  - (shipped fronts missing or not at the paper's budget)"
            ),
        }
        println!(
            "front file load        {:.1} ms for {} members ({:.1} MB, {front_mb_per_s:.0} MB/s; median of {})",
            front_s * 1e3,
            a.front_members,
            front.len() as f64 / 1e6,
            a.repeats
        );
    }
    Ok(())
}
