//! The native `feint` command line: train, evolve, play, reproduce, benchmark.
//!
//! Each subcommand lives in its own module; this file only parses and dispatches.
//! Errors are printed as one sentence: a command line clap refuses (an unknown flag, a
//! value out of its range) exits with status 2, every other error with status 1.

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

mod bench;
mod capture;
mod cpu;
mod evolve;
mod io;
mod moo_bench;
mod play;
mod policies;
mod progress;
mod repro;
mod robustness;
mod study;
mod train;

#[derive(Parser)]
#[command(
    name = "feint",
    version,
    about = "Multi-objective deception in a two-player differential game"
)]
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
    /// Play the shipped LLPs from the test start against each single goal (paper Fig. 4).
    CaptureTest(capture::CaptureArgs),
    /// Train over a grid of reward weights and seeds and report each setting's capture error.
    SweepLlp(capture::SweepArgs),
    /// Evolve the invader's higher-level policy with NSGA-II for one case.
    Evolve(evolve::Args),
    /// Play one game from the test start with the shipped policies.
    Play(play::PlayArgs),
    /// Show the shipped Pareto front of one case.
    Front(play::FrontArgs),
    /// The fuzzy rules firing in each controller at one instant of a shipped game.
    Explain(play::ExplainArgs),
    /// Judge an invader on held-out starts it never saw: invasion rate with a 95 % interval.
    Robustness(robustness::Args),
    /// Every table and figure of the paper for all 27 cases: REPORT.md, SVG figures, results.json.
    Repro(repro::Args),
    /// NSGA-II on a standard test problem (ZDT1-3, DTLZ2): hypervolume of the final front.
    MooBench(moo_bench::Args),
    /// Studies: `deceivability` and `calibrate` (LLP settings), `transfer` (other defenders), `arms-race`.
    Study(study::Args),
}

/// The command line with every option that takes a value accepting a negative number
/// (`--crossover -0.1`), so that the option's own range check answers rather than clap's
/// "unexpected argument '-0'".
fn command() -> clap::Command {
    let mut cmd = Cli::command();
    let subcommands: Vec<String> = cmd
        .get_subcommands()
        .map(|s| s.get_name().to_string())
        .collect();
    for name in subcommands {
        cmd = cmd.mut_subcommand(name, |mut sub| {
            let ids: Vec<clap::Id> = sub
                .get_arguments()
                .filter(|a| a.get_action().takes_values() && !a.is_positional())
                .map(|a| a.get_id().clone())
                .collect();
            for id in ids {
                sub = sub.mut_arg(id, |a| a.allow_negative_numbers(true));
            }
            sub
        });
    }
    cmd
}

/// Exit quietly when stdout or stderr is a pipe whose reader has gone (`feint front |
/// head`): `println!` panics on the broken pipe, and this hook turns that one panic into
/// the exit status a process killed by SIGPIPE has (128 + 13), with nothing printed.
/// Outputs are written atomically, so what the reader did not want is never half-written.
fn exit_quietly_on_broken_pipe() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let text = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or_default();
        if text.starts_with("failed printing to std") && text.contains("Broken pipe") {
            std::process::exit(141);
        }
        default(info)
    }));
}

/// A command-line error, printed and exited on. A value a parser refused is quoted at
/// most once and cut short (`format::quote`): clap's own message repeats the whole value
/// before the parser's sentence, which a 100,000-character `--defender` made 200 KB.
fn exit_on(e: clap::Error) -> ! {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if e.kind() == ErrorKind::ValueValidation {
        let arg = match e.get(ContextKind::InvalidArg) {
            Some(ContextValue::String(a)) => Some(a.clone()),
            _ => None,
        };
        let value = match e.get(ContextKind::InvalidValue) {
            Some(ContextValue::String(v)) => v.clone(),
            _ => String::new(),
        };
        if let (Some(arg), Some(source)) = (arg, std::error::Error::source(&e)) {
            let why = source.to_string();
            // A parser whose sentence quotes what it refused (the defender's, the start's)
            // is not quoted again.
            if why.contains(['\'', '"']) {
                eprintln!("error: {arg}: {why}");
            } else {
                eprintln!(
                    "error: invalid value {} for '{arg}': {why}",
                    feint::format::quote(&value)
                );
            }
            std::process::exit(2);
        }
    }
    e.exit()
}

fn main() {
    exit_quietly_on_broken_pipe();
    let matches = command().try_get_matches().unwrap_or_else(|e| exit_on(e));
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| exit_on(e));
    let result = match cli.command {
        Command::Bench(a) => bench::run(a),
        Command::TrainLlp(a) => train::run(a),
        Command::CaptureTest(a) => capture::capture_test(a),
        Command::SweepLlp(a) => capture::sweep(a),
        Command::Evolve(a) => evolve::run(a),
        Command::Play(a) => play::play_cmd(a),
        Command::Front(a) => play::front_cmd(a),
        Command::Explain(a) => play::explain_cmd(a),
        Command::Repro(a) => repro::run(a),
        Command::Robustness(a) => robustness::run(a),
        Command::MooBench(a) => moo_bench::run(a),
        Command::Study(a) => study::run(a),
    };
    if let Err(e) = result {
        eprintln!("feint: {e}");
        std::process::exit(1);
    }
}
