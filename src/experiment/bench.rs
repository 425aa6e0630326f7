//! The `feint bench` workload, shared by the native CLI and the browser benchmark so the
//! two measure the same thing.

use crate::game::{Game, Speeds, Start};
use crate::policy::{FuzzyController, Steer, LLP_RULES};
use crate::rng::{rng_from_seed, uniform};

/// Both agents driven by 625-rule fuzzy controllers with fixed pseudo-random consequents,
/// replaying the test start for goal 2 whenever a game ends.
pub struct BenchWorkload {
    pub invader: FuzzyController,
    pub defender: FuzzyController,
}

/// What one run of the workload did.
pub struct BenchResult {
    pub steps: u64,
    pub games: u64,
    /// Folded positions, so the work cannot be optimised away.
    pub checksum: f64,
}

impl Default for BenchWorkload {
    fn default() -> Self {
        Self::new()
    }
}

impl BenchWorkload {
    pub fn new() -> Self {
        let mut r = rng_from_seed(2024);
        let mut w = || (0..LLP_RULES).map(|_| uniform(&mut r, -0.8, 0.8)).collect::<Vec<_>>();
        let (wi, wd) = (w(), w());
        match (FuzzyController::new(wi), FuzzyController::new(wd)) {
            (Ok(invader), Ok(defender)) => BenchWorkload { invader, defender },
            _ => unreachable!("625 weights always make a controller"),
        }
    }

    pub fn describe(&self) -> &'static str {
        "two 625-rule fuzzy LLPs, equal speeds, test start, goal 2"
    }
}

/// Run the workload for `steps` game steps.
pub fn bench_workload(w: &BenchWorkload, steps: u64) -> BenchResult {
    let start = Start::test(1);
    let mut g = Game::new(Speeds::Equal, &start);
    let mut done = 0;
    let mut games = 0;
    let mut checksum = 0.0;
    while done < steps {
        let obs = g.observe(1, 1);
        let ui = w.invader.steer(&obs.invader);
        let ud = w.defender.steer(&obs.defender);
        done += 1;
        if g.advance(ui, ud).is_some() {
            checksum += g.invader.pos.x + g.defender.pos.y;
            games += 1;
            g.reset(&start, 1, 1);
        }
    }
    BenchResult { steps: done, games, checksum }
}
