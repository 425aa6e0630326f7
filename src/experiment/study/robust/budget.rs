//! The budget of the robust runs (`feint repro --robust`): population, generations and
//! training starts, and the evolve settings of one case's run.

use serde::{Deserialize, Serialize};

use crate::belief::Defender;
use crate::deception::settings::{EvolveSettings, Objectives, Preset, StartSettings};
use crate::deception::starts::{StartDist, StartSpec};
use crate::deception::InputSet;
use crate::game::{Goal, Speeds};

/// The budget of a case's robust run in `feint repro --robust`: NSGA-II at the paper's
/// crossover and mutation rates, every chromosome playing the first `starts` starts of
/// `dist`'s training stream, with the robust objectives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobustBudget {
    pub pop: u32,
    pub gens: u32,
    pub starts: u32,
    pub dist: StartSpec,
}

impl RobustBudget {
    /// The shipped robust fronts' budget. Chosen by measuring held-out rates against
    /// population, generations and training starts, within what lets all 27 runs finish
    /// in half an hour on two cores (docs/RESULTS.md, "Robust fronts").
    pub const SHIPPED: RobustBudget = RobustBudget {
        pop: 200,
        gens: 80,
        starts: 128,
        dist: StartSpec {
            dist: StartDist::Box,
            hard: false,
        },
    };

    /// A budget small enough for tests.
    pub const QUICK: RobustBudget = RobustBudget {
        pop: 12,
        gens: 3,
        starts: 6,
        dist: StartSpec {
            dist: StartDist::Box,
            hard: false,
        },
    };

    /// The settings of the robust run of one case against the paper's defender; `seed`
    /// seeds both the optimiser and the training starts.
    pub fn settings(
        &self,
        speeds: Speeds,
        goal: Goal,
        input: InputSet,
        seed: u64,
        llp: String,
    ) -> EvolveSettings {
        EvolveSettings {
            pop: self.pop,
            gens: self.gens,
            seed,
            defender: Defender::DistanceDecrease,
            starts: StartSettings {
                dist: self.dist,
                seed,
                n: self.starts,
                objectives: Objectives::Robust,
            },
            ..EvolveSettings::paper(speeds, goal, input, llp)
        }
    }

    /// The budget in a few words, for the report.
    pub fn describe(&self) -> String {
        format!(
            "population {}, {} generations, {} `{}` training starts, crossover {}, mutation {}",
            self.pop,
            self.gens,
            self.starts,
            self.dist,
            Preset::PAPER.crossover,
            Preset::PAPER.mutation
        )
    }
}
