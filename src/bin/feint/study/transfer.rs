//! `feint study transfer`: fronts evolved against one defender replayed against another.

use std::path::PathBuf;

use feint::belief::Defender;
use feint::experiment::report::inputs::Transfer;
use feint::experiment::transfer::{matrix, matrix_md, TRANSFER_CASES, TRANSFER_SPEEDS};

use crate::policies::{load_llp, Disk, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    /// Folder with the LLP files and the fronts: <policies>/fronts for the paper's
    /// defender, <policies>/fronts/<defender>/ for the others.
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// The defenders (rows and columns), NAME[:k=v,...] separated by semicolons.
    /// Default: every belief model with its default parameters.
    #[arg(long, value_delimiter = ';', default_values_t = Defender::all_default(), value_parser = Defender::parse)]
    defenders: Vec<Defender>,
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<(), String> {
    let llps = TRANSFER_SPEEDS
        .iter()
        .map(|&s| load_llp(&a.policies, s))
        .collect::<Result<Vec<_>, _>>()?;
    let cells = matrix(&llps, &Transfer::load(&Disk, &a.policies, &a.defenders)?)?;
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
