//! `feint study`: experiments beyond the paper's, over the shipped policies; one runner
//! per study (threads, progress, resume and writes), its parts in `experiment::study`.

pub mod arms_race;
pub mod calibrate;
pub mod deceivability;
pub mod robust_limits;
pub mod transfer;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Subcommand)]
enum Command {
    /// Train, capture-test and deceive every LLP setting of a grid: DIR/deceivability.json and .svg.
    Deceivability(deceivability::Args),
    /// The paper-calibrated LLPs: re-evolve the best passing settings of a study at the paper's budget.
    Calibrate(calibrate::CalibrateArgs),
    /// Invasions and hypervolume of fronts evolved against one defender when they play
    /// another: rows = the defender evolved against, columns = the defender played.
    Transfer(transfer::Args),
    /// Rounds of invader evolution against the defender, then defender tuning against the
    /// fronts: DIR/arms-race.json (resumed from) and DIR/arms-race.svg.
    ArmsRace(arms_race::Args),
    /// What limits the shipped robust fronts on unseen starts, and member 0's held-out
    /// rate against the budget and the training starts: DIR/robust-limits.json.
    RobustLimits(robust_limits::Args),
}

pub fn run(a: Args) -> Result<(), String> {
    match a.command {
        Command::Transfer(t) => transfer::run(t),
        Command::ArmsRace(r) => arms_race::run(r),
        Command::RobustLimits(r) => robust_limits::run(r),
        Command::Deceivability(d) => deceivability::deceivability(d),
        Command::Calibrate(c) => calibrate::calibrate(c),
    }
}
