//! The deceivability study's file (`deceivability.json`: every setting's results, kept
//! current as the study runs) and the calibration logs beside it
//! (`calibration-<speeds>.json`, `feint study calibrate`).

use serde::{Deserialize, Serialize};

use crate::game::Speeds;

pub const FORMAT: &str = "feint-deceivability";
pub const VERSION: u32 = 1;

/// What every setting of one study shares.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Budget {
    /// FACL training games per setting.
    pub epochs: u32,
    /// The evolve runs' population and generations (initial population = generation 1).
    pub pop: u32,
    pub gens: u32,
    /// The evolve runs' seed (the same for every setting).
    pub evolve_seed: u64,
    /// The HLP input set the goals are evolved with.
    pub input: u8,
}

impl Budget {
    /// The study's default: the paper's 20,000 training games, and a reduced evolve
    /// budget (population 200 for 60 generations, input set 1) so a grid of hundreds of
    /// settings fits in an hour; `feint repro` on the shipped LLPs measures how close it
    /// comes to the paper's budget (docs/RESULTS.md, "How deceivable is the defender").
    pub fn reduced() -> Self {
        Budget {
            epochs: 20_000,
            pop: 200,
            gens: 60,
            evolve_seed: 1,
            input: 1,
        }
    }
}

/// One LLP setting of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Setting {
    pub speeds: Speeds,
    pub wi: f64,
    pub wd: f64,
    /// The FACL training seed.
    pub seed: u64,
}

/// One true goal of a setting, deceived by the evolved front.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseResult {
    /// 1-based.
    pub goal: u8,
    /// Normalised hypervolume of the final front.
    pub hypervolume: f64,
    /// Whether any member of the front invades.
    pub invades: bool,
    /// The Table 3 member's goal changes and terminal distance (its knee, `select`);
    /// `None` when nothing invades.
    pub m: Option<f64>,
    pub d: Option<f64>,
    /// In the Table 3 member's game: the time from the invader's last switch to its true
    /// goal to the belief's last switch to it ([`belief_lag`]).
    pub belief_lag_s: Option<f64>,
    /// The paper's Table 2 value of this cell (input set 1), where the paper has one.
    pub paper_hypervolume: Option<f64>,
    /// The largest terminal distance on the front (its fewest-`1/d` member).
    pub best_d: Option<f64>,
    /// The invading members' `[m, 1/d]`, sorted by `m`.
    pub front: Vec<[f64; 2]>,
}

/// One setting's results, one object of `deceivability.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SettingResult {
    pub speeds: Speeds,
    pub wi: f64,
    pub wd: f64,
    pub seed: u64,
    /// Per goal: distance of the capture point to the optimal one, `None` when the
    /// defender did not capture.
    pub capture_errors: Vec<Option<f64>>,
    /// Per goal: whether the defender captured.
    pub captured: Vec<bool>,
    /// The Fig. 4 test: every goal captured within 1.0 of the optimal capture point.
    pub passes_capture_test: bool,
    pub cases: Vec<CaseResult>,
    /// The mean hypervolume over the three goals.
    pub mean_hypervolume: f64,
    /// Wall time of this setting (training, capture test, three evolve runs), set by the
    /// caller, which owns the clock.
    pub wall_s: f64,
    /// CPU time of this setting (it runs on one thread), set by the caller like `wall_s`.
    /// Absent where the platform does not report it and in files written before it was
    /// recorded, which read as before.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cpu_s: Option<f64>,
}

impl SettingResult {
    pub fn setting(&self) -> Setting {
        Setting {
            speeds: self.speeds,
            wi: self.wi,
            wd: self.wd,
            seed: self.seed,
        }
    }

    /// The largest capture error, infinite when a goal is not captured.
    pub fn worst_capture_error(&self) -> f64 {
        self.capture_errors
            .iter()
            .map(|e| e.unwrap_or(f64::INFINITY))
            .fold(0.0, f64::max)
    }

    /// The summed shortfall of the cases' hypervolumes below the paper's (cells the paper
    /// does not report count nothing).
    pub fn shortfall(&self) -> f64 {
        self.cases
            .iter()
            .filter_map(|c| c.paper_hypervolume.map(|p| (p - c.hypervolume).max(0.0)))
            .sum()
    }
}

/// The whole study file, `DIR/deceivability.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    pub format: String,
    pub version: u32,
    pub budget: Budget,
    /// Summed wall time of the settings' own work (the runs were parallel).
    pub wall_s: f64,
    /// Wall time of the invocations that wrote the file, summed over resumes.
    pub elapsed_s: f64,
    pub settings: Vec<SettingResult>,
}

impl StudyFile {
    pub fn new(budget: Budget) -> Self {
        StudyFile {
            format: FORMAT.into(),
            version: VERSION,
            budget,
            wall_s: 0.0,
            elapsed_s: 0.0,
            settings: Vec::new(),
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    pub fn parse(text: &str) -> Result<Self, String> {
        let f: StudyFile =
            serde_json::from_str(text).map_err(|e| format!("not a {FORMAT} file ({e})"))?;
        if f.format != FORMAT {
            return Err(format!("format is {:?}, expected {FORMAT:?}", f.format));
        }
        if f.version != VERSION {
            return Err(format!(
                "version {} is not supported (expected {VERSION})",
                f.version
            ));
        }
        Ok(f)
    }

    /// Whether the file already holds `s`.
    pub fn has(&self, s: &Setting) -> bool {
        self.settings.iter().any(|r| r.setting() == *s)
    }

    /// Add one result, keeping the settings in grid order (speeds, W_I, W_D, seed) so
    /// the file does not depend on which thread finished first.
    pub fn insert(&mut self, r: SettingResult) {
        self.wall_s += r.wall_s;
        self.settings.retain(|x| x.setting() != r.setting());
        self.settings.push(r);
        self.settings.sort_by(|a, b| {
            let k = |r: &SettingResult| {
                (
                    Speeds::ALL.iter().position(|&s| s == r.speeds).unwrap_or(0),
                    r.wi,
                    r.wd,
                    r.seed,
                )
            };
            let (x, y) = (k(a), k(b));
            x.0.cmp(&y.0)
                .then(x.1.total_cmp(&y.1))
                .then(x.2.total_cmp(&y.2))
                .then(x.3.cmp(&y.3))
        });
    }

    /// The settings of one scenario that pass the capture test, least shortfall first.
    pub fn passing(&self, speeds: Speeds) -> Vec<&SettingResult> {
        let mut v: Vec<&SettingResult> = self
            .settings
            .iter()
            .filter(|r| r.speeds == speeds && r.passes_capture_test)
            .collect();
        v.sort_by(|a, b| {
            a.shortfall()
                .total_cmp(&b.shortfall())
                .then(b.mean_hypervolume.total_cmp(&a.mean_hypervolume))
        });
        v
    }
}

/// One calibration candidate's 9 hypervolumes at the paper's budget.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Candidate {
    pub wi: f64,
    pub wd: f64,
    pub seed: u64,
    /// The study's shortfall (reduced budget, input set 1), the order candidates are
    /// tried in.
    pub study_shortfall: f64,
    /// `[goal][input]`.
    pub hypervolume: [[f64; 3]; 3],
    pub shortfall: f64,
    pub wall_s: f64,
}

/// The evolve budget of a calibration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationBudget {
    pub pop: u32,
    pub gens: u32,
    pub seed: u64,
}

/// The shipped LLPs' hypervolumes and shortfall at the calibration's budget.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shipped {
    /// `[goal][input]`.
    pub hypervolume: [[f64; 3]; 3],
    pub shortfall: f64,
}

/// `feint study calibrate`'s log: the candidates re-evolved so far, rewritten after each
/// so a killed calibration resumes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationLog {
    pub speeds: Speeds,
    /// The study the candidates come from.
    pub from: String,
    pub budget: CalibrationBudget,
    /// How many settings of the study pass the capture test.
    pub passing_settings: usize,
    /// How many of them are re-evolved.
    pub re_evolved: usize,
    pub shipped: Shipped,
    pub candidates: Vec<Candidate>,
}

impl CalibrationLog {
    /// The log's file name beside its study.
    pub fn file_name(speeds: Speeds) -> String {
        format!("calibration-{}.json", speeds.name())
    }

    pub fn parse(text: &str) -> Result<CalibrationLog, String> {
        serde_json::from_str(text).map_err(|e| format!("not a calibration file ({e})"))
    }

    /// The log as written: its keys in alphabetical order, pretty-printed.
    pub fn to_json(&self) -> Result<String, String> {
        let v = serde_json::to_value(self).map_err(|e| e.to_string())?;
        serde_json::to_string_pretty(&v).map_err(|e| e.to_string())
    }

    /// The candidate with the least shortfall.
    pub fn best(&self) -> Option<&Candidate> {
        self.candidates
            .iter()
            .min_by(|a, b| a.shortfall.total_cmp(&b.shortfall))
    }
}
