//! A reproduction's plan (its budget and sources), its evolve runs, and the shards that
//! split them.

use std::path::{Path, PathBuf};

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::settings::Preset;
use feint::experiment::report::inputs::Evolved;
use feint::experiment::report::Setup;
use feint::experiment::robustness::RobustBudget;
use feint::game::Speeds;

use super::Args;
use crate::policies::{front_path_for, robust_front_path};

/// The budget and sources of one reproduction: what a shard records so that the shards of
/// one run can be told from another's, and what the merge makes the report with.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// The paper-start runs' population and generations.
    pub pop: u32,
    pub gens: u32,
    pub seed: u64,
    pub defender: Defender,
    /// The paper-start fronts are the shipped ones (`--use-shipped-fronts`), not evolved.
    pub paper_shipped: bool,
    /// The robust runs' budget, when they are evolved (`--robust`).
    pub robust: Option<RobustBudget>,
    /// How many held-out starts each invader of the held-out table plays.
    pub held_out: u32,
}

impl Plan {
    pub(super) fn of(a: &Args) -> Result<Plan, String> {
        let (pop, gens) = match (a.quick, a.pop, a.gens) {
            (_, Some(p), Some(g)) => (p, g),
            (true, p, g) => (p.unwrap_or(24), g.unwrap_or(6)),
            (false, p, g) => (
                p.unwrap_or(Preset::PAPER.pop),
                g.unwrap_or(Preset::PAPER.gens),
            ),
        };
        let robust = a.robust.then(|| {
            let b = if a.quick {
                RobustBudget::QUICK
            } else {
                RobustBudget::SHIPPED
            };
            RobustBudget {
                pop: a.robust_pop.unwrap_or(b.pop),
                gens: a.robust_gens.unwrap_or(b.gens),
                starts: a.robust_starts.unwrap_or(b.starts),
                ..b
            }
        });
        if robust.is_some() && !a.defender.is_distance_decrease() {
            return Err(format!(
                "--robust evolves against the paper's defender only, not {}",
                a.defender
            ));
        }
        Ok(Plan {
            pop,
            gens,
            seed: a.seed,
            defender: a.defender,
            paper_shipped: a.use_shipped_fronts,
            robust,
            held_out: a.held_out,
        })
    }

    /// What the report states of the run, with the studies' files from `a`.
    pub(super) fn setup(&self, a: &Args) -> Setup {
        Setup {
            pop: self.pop,
            gens: self.gens,
            seed: self.seed,
            defender: self.defender,
            paper_shipped: self.paper_shipped,
            held_out: self.held_out,
            policies: a.policies.clone(),
            study: a.study.clone(),
            arms_race: a.arms_race.clone(),
            robust_limits: a.robust_limits.clone(),
        }
    }

    /// The report's evolved fronts from the runs': each in its case's slot.
    pub(super) fn evolved(&self, runs: Vec<(RunId, FrontFile)>) -> Evolved {
        let mut paper: Vec<Option<FrontFile>> = vec![None; 27];
        let mut robust: Vec<Option<FrontFile>> = vec![None; 27];
        for (r, f) in runs {
            let slot = if r.robust { &mut robust } else { &mut paper };
            slot[r.case()] = Some(f);
        }
        Evolved {
            paper,
            robust: self.robust.map(|_| robust.into_iter().flatten().collect()),
        }
    }

    /// The evolve runs, in order: the paper-start runs unless shipped, then the robust
    /// runs with `--robust`; each over the speed scenarios, goals and input sets.
    pub fn runs(&self) -> Vec<RunId> {
        let mut out = Vec::new();
        for robust in [false, true] {
            if (robust && self.robust.is_none()) || (!robust && self.paper_shipped) {
                continue;
            }
            for si in 0..3 {
                for goal in 1..=3u8 {
                    for input in 1..=3u8 {
                        out.push(RunId {
                            robust,
                            si,
                            goal,
                            input,
                        });
                    }
                }
            }
        }
        out
    }
}

/// One evolve run of a reproduction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunId {
    pub robust: bool,
    pub si: usize,
    pub goal: u8,
    pub input: u8,
}

impl RunId {
    pub fn name(&self) -> String {
        format!(
            "{} {} g{} i{}",
            if self.robust { "robust" } else { "paper" },
            Speeds::ALL[self.si].name(),
            self.goal,
            self.input
        )
    }

    /// Where the run's front lives under a policy or output folder.
    pub fn path(&self, dir: &Path, defender: Defender) -> PathBuf {
        let s = Speeds::ALL[self.si];
        if self.robust {
            robust_front_path(dir, s, self.goal, self.input)
        } else {
            front_path_for(dir, defender, s, self.goal, self.input)
        }
    }

    /// The index of the case among the 27: scenario, then goal, then input set.
    pub(super) fn case(&self) -> usize {
        self.si * 9 + (self.goal as usize - 1) * 3 + self.input as usize - 1
    }
}

/// A shard of a reproduction: `K` of `N`, 1-based.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Shard {
    pub k: u32,
    pub n: u32,
}

impl Shard {
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard takes K/N (shard K of N, 1 <= K <= N), got {s:?}"))?;
        let num = |x: &str| {
            x.trim()
                .parse::<u32>()
                .map_err(|_| format!("--shard takes K/N with whole numbers K and N, got {s:?}"))
        };
        let (k, n) = (num(k)?, num(n)?);
        if n == 0 {
            return Err(format!(
                "--shard K/N needs at least one shard (N >= 1), got {s:?}"
            ));
        }
        if k == 0 || k > n {
            return Err(format!(
                "--shard K/N needs 1 <= K <= N, got shard {k} of {n}"
            ));
        }
        Ok(Shard { k, n })
    }

    /// Whether run `i` of a plan's runs is this shard's: every N-th, from the K-th, so
    /// every shard gets a share of each scenario and of the paper and robust runs.
    pub fn owns(&self, i: usize) -> bool {
        i % self.n as usize == self.k as usize - 1
    }
}

/// What a shard writes beside its fronts, last, once they are all written.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ShardFile {
    pub(super) format: String,
    pub(super) version: u32,
    pub(super) shard: Shard,
    pub(super) plan: Plan,
    pub(super) runs: Vec<String>,
}

pub(super) const SHARD_FORMAT: &str = "feint-repro-shard";
pub(super) const SHARD_FILE: &str = "shard.json";
