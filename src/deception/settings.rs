//! The settings of one evolve run of the deception problem and the rules they obey.
//!
//! One place for every rule of a run: the paper's preset ([`Preset::PAPER`]), the bounds
//! of each setting ([`LIMITS`]) and the check against them ([`EvolveSettings::validate`]),
//! and the optimiser the settings make ([`EvolveSettings::nsga_config`]). The command
//! line takes its defaults from here, the page reads the preset and the bounds through one
//! exported function, and front files and checkpoints are held to the same check, so a
//! run one of them accepts is a run every other accepts and reproduces.

use serde::{Deserialize, Serialize};

use super::starts::{StartDist, StartSpec};
use super::InputSet;
use crate::belief::Defender;
use crate::game::{Goal, Speeds};
use crate::moo::Nsga2Config;

/// The optimiser's budget and operator rates (docs/MODEL.md, "Evolving the HLP").
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Preset {
    /// Population (and offspring per generation).
    pub pop: u32,
    /// Generations, the initial population counting as the first.
    pub gens: u32,
    /// Uniform-crossover probability per mating.
    pub crossover: f64,
    /// Insertion-mutation probability per child.
    pub mutation: f64,
}

impl Preset {
    /// The paper's run: population 1000, 400 generations, crossover 0.8, mutation 0.2.
    pub const PAPER: Preset = Preset {
        pop: 1000,
        gens: 400,
        crossover: 0.8,
        mutation: 0.2,
    };
}

/// Inclusive bounds of one setting.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Bounds<T> {
    pub min: T,
    pub max: T,
}

impl<T: PartialOrd + Copy + std::fmt::Display> Bounds<T> {
    /// `v` if it lies within the bounds, else a sentence naming the setting.
    pub fn check(&self, name: &str, v: T) -> Result<T, String> {
        if self.min <= v && v <= self.max {
            Ok(v)
        } else {
            Err(format!(
                "{name} must be from {} to {}, got {v}",
                self.min, self.max
            ))
        }
    }
}

/// The bounds of an evolve run's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limits {
    /// Population. Below 4 a binary tournament has too few contestants to choose from;
    /// 20,000 genomes of 2401 genes are 48 MB per generation, which a browser tab holds
    /// twice (the population and its offspring), and the same bound natively keeps every
    /// run reproducible in the page.
    pub pop: Bounds<u32>,
    /// Generations: at least the initial population; at most a bound that keeps the
    /// hypervolume history of a front file small.
    pub gens: Bounds<u32>,
    /// The crossover and mutation probabilities.
    pub probability: Bounds<f64>,
    /// Starts every chromosome plays: a generation is population × starts games, and
    /// 1024 keeps a generation of the largest population within a day of one core.
    pub starts: Bounds<u32>,
}

/// The bounds every driver of a run holds its settings to.
pub const LIMITS: Limits = Limits {
    pop: Bounds {
        min: 4,
        max: 20_000,
    },
    gens: Bounds {
        min: 1,
        max: 100_000,
    },
    probability: Bounds { min: 0.0, max: 1.0 },
    starts: Bounds { min: 1, max: 1024 },
};

/// What a run minimises (docs/MODEL.md, "Evolving over many starts").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Objectives {
    /// The paper's `[m, 1/d]`, averaged over the starts.
    #[default]
    Paper,
    /// `[fraction of the starts not invaded, mean m over the invading games, mean 1/d
    /// over them]`.
    Robust,
}

impl Objectives {
    pub fn name(self) -> &'static str {
        match self {
            Objectives::Paper => "paper",
            Objectives::Robust => "robust",
        }
    }

    pub fn parse(s: &str) -> Result<Objectives, String> {
        match s {
            "paper" => Ok(Objectives::Paper),
            "robust" => Ok(Objectives::Robust),
            _ => Err(format!(
                "unknown objectives {s:?}: expected paper or robust"
            )),
        }
    }

    /// How many objectives a front of this kind has.
    pub fn count(self) -> usize {
        match self {
            Objectives::Paper => 2,
            Objectives::Robust => 3,
        }
    }
}

/// The starts a run trains on and how their games make the objectives (docs/MODEL.md,
/// "Starts"): the first `n` starts of `dist`'s training stream for `seed`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartSettings {
    pub dist: StartSpec,
    pub seed: u64,
    pub n: u32,
    pub objectives: Objectives,
}

impl Default for StartSettings {
    /// The paper's: its test start alone, its two objectives.
    fn default() -> Self {
        StartSettings {
            dist: StartSpec::PAPER,
            seed: 0,
            n: 1,
            objectives: Objectives::Paper,
        }
    }
}

impl StartSettings {
    /// Whether these are the paper's settings (a run written as a version 1 front).
    pub fn is_paper(&self) -> bool {
        *self == StartSettings::default()
    }

    pub fn validate(&self) -> Result<(), String> {
        LIMITS.starts.check("starts", self.n)?;
        if let Some(size) = self.dist.dist.size() {
            if u64::from(self.n) > size {
                return Err(format!(
                    "the {} start distribution holds {size} start, so starts must be 1, got {}",
                    self.dist, self.n
                ));
            }
        }
        if self.dist.dist == StartDist::Paper && !self.dist.hard && self.seed != 0 {
            return Err(format!(
                "the paper start distribution takes no seed (it is the test start), got start seed {}",
                self.seed
            ));
        }
        Ok(())
    }
}

/// The settings an evolve run used (everything needed to reproduce it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvolveSettings {
    pub speeds: Speeds,
    /// The invader's true goal.
    pub goal: Goal,
    /// The HLP input set (its number in files).
    pub input: InputSet,
    pub pop: u32,
    pub gens: u32,
    pub crossover: f64,
    pub mutation: f64,
    pub seed: u64,
    /// The LLP rule-base file's seed and weights the games used (for provenance).
    pub llp: String,
    /// The defender the invader is evolved against (docs/MODEL.md, "Defenders"). Absent
    /// for the paper's defender, so files of eq. 13's runs read and write as before.
    #[serde(default, skip_serializing_if = "Defender::is_distance_decrease")]
    pub defender: Defender,
    /// The starts the run trains on and its objectives. Absent for the paper's (its test
    /// start, `[m, 1/d]`), so the paper's runs read and write as before.
    #[serde(default, skip_serializing_if = "StartSettings::is_paper")]
    pub starts: StartSettings,
}

impl EvolveSettings {
    /// The paper's run of one case ([`Preset::PAPER`], seed 1).
    pub fn paper(speeds: Speeds, goal: Goal, input: InputSet, llp: String) -> Self {
        let p = Preset::PAPER;
        EvolveSettings {
            speeds,
            goal,
            input,
            pop: p.pop,
            gens: p.gens,
            crossover: p.crossover,
            mutation: p.mutation,
            seed: 1,
            llp,
            defender: Defender::DistanceDecrease,
            starts: StartSettings::default(),
        }
    }

    /// Checks every setting against [`LIMITS`]; the message names the setting and its
    /// bounds.
    pub fn validate(&self) -> Result<(), String> {
        self.starts.validate()?;
        LIMITS.pop.check("population", self.pop)?;
        LIMITS.gens.check("generations", self.gens)?;
        for (name, p) in [("crossover", self.crossover), ("mutation", self.mutation)] {
            if !p.is_finite() {
                return Err(format!("{name} probability must be a number, got {p}"));
            }
            LIMITS
                .probability
                .check(&format!("{name} probability"), p)?;
        }
        Ok(())
    }

    /// The optimiser these settings make: the paper's integer-coded NSGA-II
    /// ([`Nsga2Config::integer_coded`]) with this budget and these rates.
    pub fn nsga_config(&self) -> Nsga2Config {
        Nsga2Config::integer_coded(
            self.pop as usize,
            self.gens as usize,
            self.crossover,
            self.mutation,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings() -> EvolveSettings {
        EvolveSettings::paper(Speeds::Equal, Goal::ALL[0], InputSet::One, "test".into())
    }

    #[test]
    fn the_paper_preset_is_valid_and_the_bounds_are_enforced() {
        assert_eq!(settings().validate(), Ok(()));
        type Edit = fn(&mut EvolveSettings);
        let cases: [(Edit, &str); 8] = [
            (|s| s.pop = 3, "population must be from 4 to 20000, got 3"),
            (
                |s| s.pop = 100_000_000,
                "population must be from 4 to 20000, got 100000000",
            ),
            (
                |s| s.gens = 0,
                "generations must be from 1 to 100000, got 0",
            ),
            (
                |s| s.crossover = 1.5,
                "crossover probability must be from 0 to 1, got 1.5",
            ),
            (
                |s| s.mutation = f64::NAN,
                "mutation probability must be a number, got NaN",
            ),
            (|s| s.starts.n = 0, "starts must be from 1 to 1024, got 0"),
            (
                |s| s.starts.n = 2,
                "the paper start distribution holds 1 start, so starts must be 1, got 2",
            ),
            (
                |s| s.starts.seed = 3,
                "the paper start distribution takes no seed (it is the test start), got start seed 3",
            ),
        ];
        for (edit, message) in cases {
            let mut s = settings();
            edit(&mut s);
            assert_eq!(s.validate().unwrap_err(), message);
        }
    }

    #[test]
    fn start_settings_are_written_only_when_not_the_papers() {
        let mut robust = settings();
        robust.starts = StartSettings {
            dist: StartSpec::parse("hard-box").expect("spec"),
            seed: 4,
            n: 64,
            objectives: Objectives::Robust,
        };
        assert_eq!(robust.validate(), Ok(()));
        assert!(!serde_json::to_string(&settings())
            .expect("json")
            .contains("starts"));
        let json = serde_json::to_string(&robust).expect("json");
        assert!(
            json.contains(r#""starts":{"dist":"hard-box","seed":4,"n":64,"objectives":"robust"}"#),
            "{json}"
        );
        assert_eq!(
            serde_json::from_str::<EvolveSettings>(&json).ok(),
            Some(robust)
        );
    }

    #[test]
    fn goals_parse_from_one_place() {
        assert_eq!(Goal::parse("2").map(Goal::index), Ok(1));
        assert_eq!(
            Goal::parse("4").unwrap_err(),
            "goal must be 1, 2 or 3, got 4"
        );
        assert!(Goal::parse("x").is_err());
        let json = serde_json::to_string(&settings()).expect("json");
        assert!(json.contains("\"goal\":1,"), "{json}");
        let bad = json.replace("\"goal\":1,", "\"goal\":0,");
        let e = serde_json::from_str::<EvolveSettings>(&bad).unwrap_err();
        assert!(
            e.to_string().contains("goal must be 1, 2 or 3, got 0"),
            "{e}"
        );
    }
}
