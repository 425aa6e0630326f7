//! `feint study`: experiments beyond the paper's, over the shipped policies.

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::Case;
use feint::experiment::transfer::{
    cell, matrix_md, TransferCase, TransferCell, TRANSFER_CASES, TRANSFER_SPEEDS,
};
use feint::game::Goal;

use crate::policies::{load_front_for, load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Subcommand)]
enum Command {
    /// Train, capture-test and deceive every LLP setting of a grid: DIR/deceivability.json and .svg.
    Deceivability(crate::deceivability::Args),
    /// The paper-calibrated LLPs: re-evolve the best passing settings of a study at the paper's budget.
    Calibrate(crate::deceivability::CalibrateArgs),
    /// Invasions and hypervolume of fronts evolved against one defender when they play
    /// another: rows = the defender evolved against, columns = the defender played.
    Transfer(TransferArgs),
    /// Rounds of invader evolution against the defender, then defender tuning against the
    /// fronts: DIR/arms-race.json (resumed from) and DIR/arms-race.svg.
    ArmsRace(crate::arms_race::Args),
    /// What limits the shipped robust fronts on unseen starts, and member 0's held-out
    /// rate against the budget and the training starts: DIR/robust-limits.json.
    RobustLimits(crate::robust_limits::Args),
}

#[derive(clap::Args)]
pub struct TransferArgs {
    /// Folder with the LLP files and the fronts: <policies>/fronts for the paper's
    /// defender, <policies>/fronts/<defender>/ for the others.
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// The defenders (rows and columns), NAME[:k=v,...] separated by semicolons.
    #[arg(long, value_delimiter = ';', default_value = "distance-decrease;smoothed:tau=0.5;bayes:kappa=1;guard", value_parser = Defender::parse)]
    defenders: Vec<Defender>,
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<(), String> {
    match a.command {
        Command::Transfer(t) => transfer_cmd(t),
        Command::ArmsRace(r) => crate::arms_race::run(r),
        Command::RobustLimits(r) => crate::robust_limits::run(r),
        Command::Deceivability(d) => crate::deceivability::deceivability(d),
        Command::Calibrate(c) => crate::deceivability::calibrate(c),
    }
}

/// The 18 cases' fronts evolved against each defender, and every cell of the matrix.
pub fn transfer_matrix(
    policies: &Path,
    defenders: &[Defender],
) -> Result<Vec<TransferCell>, String> {
    let mut cases: Vec<Case> = Vec::new();
    let mut keys = Vec::new();
    for s in TRANSFER_SPEEDS {
        let llp = load_llp(policies, s)?;
        for goal in Goal::ALL {
            for input in 1..=3u8 {
                cases.push(Case::from_rule_base(&llp, goal));
                keys.push((s, goal.number(), input));
            }
        }
    }
    debug_assert_eq!(cases.len(), TRANSFER_CASES);
    let fronts: Vec<Vec<FrontFile>> = defenders
        .iter()
        .map(|&d| {
            keys.iter()
                .map(|&(s, g, i)| load_front_for(policies, d, s, g, i))
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<_, _>>()?;
    let pairs: Vec<(usize, Defender)> = (0..defenders.len())
        .flat_map(|r| defenders.iter().map(move |&c| (r, c)))
        .collect();
    pairs
        .par_iter()
        .map(|&(r, plays)| {
            let row: Vec<TransferCase> = cases
                .iter()
                .zip(&fronts[r])
                .map(|(case, front)| TransferCase { case, front })
                .collect();
            cell(defenders[r], &row, plays)
        })
        .collect()
}

fn transfer_cmd(a: TransferArgs) -> Result<(), String> {
    let cells = transfer_matrix(&a.policies, &a.defenders)?;
    if a.json {
        let v = serde_json::json!({
            "defenders": a.defenders.iter().map(|d| d.to_string()).collect::<Vec<_>>(),
            "cases": TRANSFER_CASES,
            "cells": cells,
        });
        println!("{v}");
    } else {
        println!("Invasions out of {TRANSFER_CASES} cases (mean normalised hypervolume):\n");
        print!("{}", matrix_md(&a.defenders, &cells));
    }
    Ok(())
}
