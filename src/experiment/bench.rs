//! The `feint bench` workload, shared by the native CLI and the browser benchmark so the
//! two measure the same thing: the full deception game (invader HLP + LLP, defender
//! belief + LLP) from the test start.

use crate::deception::{choose_fuzzy, play_with, Case, InputSet, HLP_RULES};
use crate::fuzzy::Grid;
use crate::game::Speeds;
use crate::policy::{FuzzyController, LLP_RULES};
use crate::rng::{below, rng_from_seed, uniform};

/// Both LLPs as 625-rule controllers with fixed pseudo-random consequents (or the shipped
/// ones), and a pool of pseudo-random 2401-rule HLP chromosomes played in turn.
pub struct BenchWorkload {
    pub case: Case,
    pub input: InputSet,
    grid: Grid,
    pub chromosomes: Vec<Vec<u8>>,
}

/// What one run of the workload did.
pub struct BenchResult {
    pub steps: u64,
    pub games: u64,
    /// Folded objectives, so the work cannot be optimised away.
    pub checksum: f64,
}

impl Default for BenchWorkload {
    fn default() -> Self {
        Self::new()
    }
}

impl BenchWorkload {
    /// Pseudo-random LLPs (no files needed; identical natively and in the browser).
    pub fn new() -> Self {
        let mut r = rng_from_seed(2024);
        let mut w = || {
            (0..LLP_RULES)
                .map(|_| uniform(&mut r, -0.8, 0.8))
                .collect::<Vec<_>>()
        };
        let (wi, wd) = (w(), w());
        let (Ok(invader_llp), Ok(defender_llp)) =
            (FuzzyController::new(wi), FuzzyController::new(wd))
        else {
            unreachable!("625 weights always make a controller")
        };
        Self::with_llps(Case {
            speeds: Speeds::Equal,
            true_goal: 0,
            invader_llp,
            defender_llp,
        })
    }

    /// The workload over given LLPs (the shipped ones, for realistic game lengths).
    pub fn with_llps(case: Case) -> Self {
        let mut r = rng_from_seed(7);
        let chromosomes = (0..64)
            .map(|_| (0..HLP_RULES).map(|_| 1 + below(&mut r, 3) as u8).collect())
            .collect();
        BenchWorkload {
            case,
            input: InputSet::One,
            grid: InputSet::One.grid(),
            chromosomes,
        }
    }

    pub fn describe(&self) -> String {
        format!(
            "deception game: 2401-rule HLP (input {}) + 625-rule invader LLP, belief + 625-rule defender LLP, {} speeds, test start, true goal G{}",
            self.input.number(),
            self.case.speeds,
            self.case.true_goal + 1
        )
    }
}

/// Play whole games of the workload until at least `steps` game steps were taken.
pub fn bench_workload(w: &BenchWorkload, steps: u64) -> BenchResult {
    let mut done = 0;
    let mut games = 0;
    let mut checksum = 0.0;
    while done < steps {
        let genes = &w.chromosomes[(games % w.chromosomes.len() as u64) as usize];
        let r = play_with(&w.case, |g| choose_fuzzy(w.input, &w.grid, genes, g), false);
        done += r.steps as u64;
        games += 1;
        checksum += r.objectives[0] + r.terminal_distance;
    }
    BenchResult {
        steps: done,
        games,
        checksum,
    }
}
