//! A reproduction's plan (its budget and sources), its evolve runs, and the shards that
//! split them: what `feint repro --shard` records in `shard.json` and `--merge` checks.

use std::path::{Path, PathBuf};

use super::inputs::{front_path, robust_front_path, Evolved};
use crate::belief::Defender;
use crate::deception::front::FrontFile;
use crate::deception::settings::{EvolveSettings, LIMITS};
use crate::deception::InputSet;
use crate::experiment::paper::evolve::llp_provenance;
use crate::experiment::study::robust::{HeldOut, RobustBudget};
use crate::game::{Goal, Speeds};
use crate::learn::file::RuleBaseFile;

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
    /// The plan's rules: the budgets [`EvolveSettings::validate`] accepts, the held-out
    /// starts within [`HeldOut::MAX_TABLE_STARTS`], robust runs against the paper's
    /// defender only.
    pub fn validate(&self) -> Result<(), String> {
        LIMITS.pop.check("population", self.pop)?;
        LIMITS.gens.check("generations", self.gens)?;
        if !(1..=HeldOut::MAX_TABLE_STARTS).contains(&self.held_out) {
            return Err(format!(
                "held-out starts must number from 1 to {}, got {}",
                HeldOut::MAX_TABLE_STARTS,
                self.held_out
            ));
        }
        if let Some(b) = self.robust {
            if !self.defender.is_distance_decrease() {
                return Err(format!(
                    "robust runs are evolved against the paper's defender only, not {}",
                    self.defender
                ));
            }
            LIMITS.pop.check("robust population", b.pop)?;
            LIMITS.gens.check("robust generations", b.gens)?;
            b.settings(
                Speeds::Equal,
                Goal::ALL[0],
                InputSet::One,
                self.seed,
                String::new(),
            )
            .starts
            .validate()?;
        }
        Ok(())
    }

    /// The settings run `run` of the plan evolves with, from the LLPs `llp`.
    pub fn settings(&self, run: RunId, llp: &RuleBaseFile) -> Result<EvolveSettings, String> {
        let (speeds, goal) = (Speeds::ALL[run.si], Goal::try_from(run.goal)?);
        let input = InputSet::from_number(run.input)?;
        let provenance = llp_provenance(llp);
        Ok(match (run.robust, self.robust) {
            (true, Some(b)) => b.settings(speeds, goal, input, self.seed, provenance),
            _ => EvolveSettings {
                pop: self.pop,
                gens: self.gens,
                seed: self.seed,
                defender: self.defender,
                ..EvolveSettings::paper(speeds, goal, input, provenance)
            },
        })
    }

    /// Refuses a front that is not what run `run` of the plan evolves from `llp`, naming
    /// the first setting that differs: case, budget, seed, defender, starts, objectives
    /// or the LLPs it was evolved with.
    pub fn check_front(&self, run: RunId, f: &FrontFile, llp: &RuleBaseFile) -> Result<(), String> {
        let want = self.settings(run, llp)?;
        let got = &f.settings;
        let case = |s: &EvolveSettings| format!("case {} G{} input {}", s.speeds, s.goal, s.input);
        let budget = |s: &EvolveSettings| {
            format!(
                "population {}, {} generations, crossover {}, mutation {}, seed {}",
                s.pop, s.gens, s.crossover, s.mutation, s.seed
            )
        };
        let starts = |s: &EvolveSettings| {
            let t = &s.starts;
            format!(
                "{} `{}` starts of seed {}, {} objectives",
                t.n,
                t.dist,
                t.seed,
                t.objectives.name()
            )
        };
        let checks: [(&str, &dyn Fn(&EvolveSettings) -> String); 5] = [
            ("holds", &case),
            ("was evolved at", &budget),
            ("was evolved against defender", &|s| s.defender.to_string()),
            ("was evolved on", &starts),
            ("was evolved with the LLPs", &|s| s.llp.clone()),
        ];
        for (what, show) in checks {
            let (g, w) = (show(got), show(&want));
            if g != w {
                return Err(format!(
                    "{what} {g}, but the plan's run {} {what} {w}",
                    run.name()
                ));
            }
        }
        Ok(())
    }

    /// The report's evolved fronts from the runs': each in its case's slot.
    pub fn evolved(&self, runs: Vec<(RunId, FrontFile)>) -> Evolved {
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
            front_path(dir, defender, s, self.goal, self.input)
        }
    }

    /// The index of the case among the 27: scenario, then goal, then input set.
    pub fn case(&self) -> usize {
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
        Shard::new(num(k)?, num(n)?)
    }

    /// Shard `k` of `n`: at least one shard, `1 <= k <= n`.
    pub fn new(k: u32, n: u32) -> Result<Shard, String> {
        if n == 0 {
            return Err("shard K/N needs at least one shard (N >= 1), got N = 0".into());
        }
        if k == 0 || k > n {
            return Err(format!("shard K/N needs 1 <= K <= N, got shard {k} of {n}"));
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
pub struct ShardFile {
    pub format: String,
    pub version: u32,
    pub shard: Shard,
    pub plan: Plan,
    pub runs: Vec<String>,
}

impl ShardFile {
    /// A shard's file, held to its rules: the format, a shard K/N with `1 <= K <= N`, a
    /// plan [`Plan::validate`] accepts, and the run names of that shard of that plan.
    pub fn parse(text: &str) -> Result<ShardFile, String> {
        crate::format::check_size(text.len(), "shard file")?;
        let f: ShardFile = serde_json::from_str(text)
            .map_err(|e| format!("not a shard file of feint repro ({e})"))?;
        if f.format != SHARD_FORMAT || f.version != 1 {
            return Err(format!("not a version 1 {SHARD_FORMAT} file"));
        }
        Shard::new(f.shard.k, f.shard.n)?;
        f.plan.validate()?;
        let want: Vec<String> = f
            .plan
            .runs()
            .iter()
            .enumerate()
            .filter(|(i, _)| f.shard.owns(*i))
            .map(|(_, r)| r.name())
            .collect();
        if f.runs != want {
            return Err(format!(
                "its runs are not those of shard {}/{} of its plan",
                f.shard.k, f.shard.n
            ));
        }
        Ok(f)
    }
}

pub const SHARD_FORMAT: &str = "feint-repro-shard";
pub const SHARD_FILE: &str = "shard.json";
