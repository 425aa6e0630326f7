//! The native `feint` command line: train, evolve, play, reproduce, benchmark.
//!
//! Each subcommand lives in its own module; this file only parses and dispatches.
//! Errors are printed as one sentence and exit with status 2 (bad input) or 1 (failure).

use clap::{Parser, Subcommand};

mod bench;
mod evolve;
mod io;
mod moo_bench;
mod train;

#[derive(Parser)]
#[command(name = "feint", version, about = "Multi-objective deception in a two-player differential game")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Game steps per second on one core for the most complete game feint has.
    Bench(bench::Args),
    /// Train both lower-level policies with FACL for one speed scenario.
    TrainLlp(train::Args),
    /// Evolve the invader's higher-level policy with NSGA-II for one case.
    Evolve(evolve::Args),
    /// NSGA-II on a standard test problem (ZDT1-3, DTLZ2): hypervolume of the final front.
    MooBench(moo_bench::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Bench(a) => bench::run(a),
        Command::TrainLlp(a) => train::run(a),
        Command::Evolve(a) => evolve::run(a),
        Command::MooBench(a) => moo_bench::run(a),
    };
    if let Err(e) = result {
        eprintln!("feint: {e}");
        std::process::exit(1);
    }
}
