//! `feint study transfer`: fronts evolved against one defender replayed against another.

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

pub fn run(a: Args) -> Result<(), String> {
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
