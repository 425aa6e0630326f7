//! `feint bench`: throughput of the most complete game, as the median of several repeats
//! after a warm-up, on one core.

use std::time::Instant;

use feint::experiment::bench::{bench_workload, BenchWorkload};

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
}

pub fn run(a: Args) -> Result<(), String> {
    let w = BenchWorkload::new();
    // Warm-up: caches, branch predictors, CPU frequency.
    bench_workload(&w, a.steps / 4);
    let mut rates = Vec::with_capacity(a.repeats);
    for _ in 0..a.repeats.max(1) {
        let t = Instant::now();
        let done = bench_workload(&w, a.steps);
        let s = t.elapsed().as_secs_f64();
        rates.push(done.steps as f64 / s);
    }
    rates.sort_by(f64::total_cmp);
    let median = rates[rates.len() / 2];
    if a.json {
        println!(
            "{}",
            serde_json::json!({
                "workload": w.describe(),
                "game_steps_per_s": median,
                "repeats": rates.len(),
                "steps_per_repeat": a.steps,
                "min_steps_per_s": rates[0],
                "max_steps_per_s": rates[rates.len() - 1],
            })
        );
    } else {
        println!("workload          {}", w.describe());
        println!("game steps/s      {:.0} (median of {})", median, rates.len());
        println!("range             {:.0} .. {:.0}", rates[0], rates[rates.len() - 1]);
    }
    Ok(())
}
