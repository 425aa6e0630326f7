//! What the report is made of, and where a policy folder keeps it: the LLP files, the
//! fronts of the 27 cases (paper-start and robust), the fronts evolved against each
//! other defender, and the studies' files. [`ReportInputs::load`] reads them through a
//! [`Files`] the caller gives (the CLI's reads the disk), so the layout and every check
//! of what a file holds live here once, with no I/O of their own.

use std::path::{Path, PathBuf};

use crate::belief::Defender;
use crate::deception::front::FrontFile;
use crate::deception::settings::{Objectives, Preset};
use crate::deception::InputSet;
use crate::experiment::study::arms_race::ArmsRaceFile;
use crate::experiment::study::deceivability::file::CalibrationLog;
use crate::experiment::study::deceivability::StudyFile;
use crate::experiment::study::robust::{HeldOut, LimitsFile};
use crate::experiment::study::transfer::TRANSFER_SPEEDS;
use crate::game::{Goal, Speeds};
use crate::learn::file::RuleBaseFile;

/// Where the shipped policies live (LLP rule bases and evolved fronts): the folder the
/// page loads them from.
pub const SHIPPED_POLICIES: &str = "www/policies";
/// Where the shipped deceivability study lives, beside the report.
pub const SHIPPED_STUDY: &str = "docs/repro/deceivability.json";
/// Where the shipped arms race lives, beside the report.
pub const SHIPPED_ARMS_RACE: &str = "docs/repro/arms-race.json";
/// Where the study of the robust fronts' limits lives, beside the report.
pub const SHIPPED_ROBUST_LIMITS: &str = "docs/repro/robust-limits.json";

/// Reads the files of a report (the caller's I/O).
pub trait Files {
    /// The text of a file; the error names the file and says why it cannot be read.
    fn read(&self, path: &Path) -> Result<String, String>;
    /// Whether there is something at `path`.
    fn exists(&self, path: &Path) -> bool;
}

/// The LLP file of a scenario inside a policy folder.
pub fn llp_path(dir: &Path, speeds: Speeds) -> PathBuf {
    dir.join(format!("llp-{}.json", speeds.name()))
}

/// The folder of the fronts evolved against `defender`: `fronts/` for the paper's
/// defender, `fronts/<defender>/` (its canonical name made a file name, `bayes-kappa-1`)
/// for every other.
pub fn fronts_dir(dir: &Path, defender: Defender) -> PathBuf {
    let d = dir.join("fronts");
    if defender.is_distance_decrease() {
        d
    } else {
        d.join(defender.slug())
    }
}

fn front_name(speeds: Speeds, goal: u8, input: u8) -> String {
    format!("front-{}-g{goal}-i{input}.json", speeds.name())
}

/// The front file of a case evolved against `defender`.
pub fn front_path(dir: &Path, defender: Defender, speeds: Speeds, goal: u8, input: u8) -> PathBuf {
    fronts_dir(dir, defender).join(front_name(speeds, goal, input))
}

/// The folder of the robust fronts (evolved over many starts with the robust objectives
/// against the paper's defender, docs/MODEL.md, "Evolving over many starts").
pub fn robust_fronts_dir(dir: &Path) -> PathBuf {
    dir.join("fronts").join("robust")
}

/// The robust front file of a case.
pub fn robust_front_path(dir: &Path, speeds: Speeds, goal: u8, input: u8) -> PathBuf {
    robust_fronts_dir(dir).join(front_name(speeds, goal, input))
}

/// The LLP file of `speeds`, checked to hold that scenario.
pub fn load_llp(files: &dyn Files, dir: &Path, speeds: Speeds) -> Result<RuleBaseFile, String> {
    let p = llp_path(dir, speeds);
    let f = RuleBaseFile::parse(&files.read(&p)?).map_err(|e| format!("{}: {e}", p.display()))?;
    if f.speeds != speeds {
        return Err(format!(
            "{}: holds the {} scenario, expected {}",
            p.display(),
            f.speeds,
            speeds
        ));
    }
    Ok(f)
}

/// A front file, checked to hold the case (`speeds`, `goal`, `input`).
fn load_case(
    files: &dyn Files,
    p: &Path,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> Result<FrontFile, String> {
    let f = FrontFile::parse(&files.read(p)?).map_err(|e| format!("{}: {e}", p.display()))?;
    f.expect_case(speeds, Goal::try_from(goal)?, InputSet::from_number(input)?)
        .map_err(|e| format!("{}: {e}", p.display()))?;
    Ok(f)
}

/// The front of a case evolved against `defender`, checked to hold that case and defender.
pub fn load_front(
    files: &dyn Files,
    dir: &Path,
    defender: Defender,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> Result<FrontFile, String> {
    let p = front_path(dir, defender, speeds, goal, input);
    let f = load_case(files, &p, speeds, goal, input)?;
    if f.settings.defender != defender {
        return Err(format!(
            "{}: was evolved against defender {}, expected {defender}",
            p.display(),
            f.settings.defender
        ));
    }
    Ok(f)
}

/// The robust front of a case, checked to hold that case and the robust objectives.
pub fn load_robust_front(
    files: &dyn Files,
    dir: &Path,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> Result<FrontFile, String> {
    let p = robust_front_path(dir, speeds, goal, input);
    let f = load_case(files, &p, speeds, goal, input)?;
    if f.settings.starts.objectives != Objectives::Robust {
        return Err(format!(
            "{}: is not a front of the robust objectives",
            p.display()
        ));
    }
    Ok(f)
}

/// The 27 cases in report order: scenario, then goal, then input set.
pub fn cases() -> impl Iterator<Item = (Speeds, u8, u8)> {
    Speeds::ALL.into_iter().flat_map(|s| {
        Goal::ALL
            .into_iter()
            .flat_map(move |g| InputSet::ALL.map(move |i| (s, g.number(), i.number())))
    })
}

/// What the run was: its budget, its defender and where its files are.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// The paper-start runs' population and generations.
    pub pop: u32,
    pub gens: u32,
    pub seed: u64,
    pub defender: Defender,
    /// The paper-start fronts are the shipped ones, not evolved by the run.
    pub paper_shipped: bool,
    /// How many held-out starts each invader of the held-out table plays.
    pub held_out: u32,
    pub policies: PathBuf,
    pub study: PathBuf,
    pub arms_race: PathBuf,
    pub robust_limits: PathBuf,
}

impl Setup {
    /// The report of the shipped files (`feint repro --use-shipped-fronts` with every
    /// other flag at its default): what docs/repro/ holds.
    pub fn shipped() -> Setup {
        Setup {
            pop: Preset::PAPER.pop,
            gens: Preset::PAPER.gens,
            seed: 1,
            defender: Defender::DistanceDecrease,
            paper_shipped: true,
            held_out: HeldOut::DEFAULT.starts,
            policies: SHIPPED_POLICIES.into(),
            study: SHIPPED_STUDY.into(),
            arms_race: SHIPPED_ARMS_RACE.into(),
            robust_limits: SHIPPED_ROBUST_LIMITS.into(),
        }
    }
}

/// The deceivability study with the calibration logs beside it.
#[derive(Clone, Debug)]
pub struct Deceivability {
    pub study: StudyFile,
    pub calibrations: Vec<CalibrationLog>,
}

/// The transfer matrix's fronts: `fronts[d]` the 18 fronts evolved against
/// `defenders[d]`, in the order of [`transfer_cases`].
#[derive(Clone, Debug)]
pub struct Transfer {
    pub defenders: Vec<Defender>,
    pub fronts: Vec<Vec<FrontFile>>,
}

/// The 18 cases of the transfer matrix: its scenarios, then goal, then input set.
pub fn transfer_cases() -> impl Iterator<Item = (Speeds, u8, u8)> {
    cases().filter(|(s, _, _)| TRANSFER_SPEEDS.contains(s))
}

impl Transfer {
    /// The fronts of the 18 cases evolved against each of `defenders`.
    pub fn load(
        files: &dyn Files,
        policies: &Path,
        defenders: &[Defender],
    ) -> Result<Transfer, String> {
        let fronts = defenders
            .iter()
            .map(|&d| {
                transfer_cases()
                    .map(|(s, g, i)| load_front(files, policies, d, s, g, i))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<_, _>>()?;
        Ok(Transfer {
            defenders: defenders.to_vec(),
            fronts,
        })
    }
}

/// Everything the report is made of.
#[derive(Clone, Debug)]
pub struct ReportInputs {
    pub setup: Setup,
    /// The LLPs of the three scenarios, in [`Speeds::ALL`] order.
    pub llps: Vec<RuleBaseFile>,
    /// The 27 paper-start fronts, in [`cases`] order.
    pub paper: Vec<FrontFile>,
    /// The 27 robust fronts, when there are.
    pub robust: Option<Vec<FrontFile>>,
    /// The robust fronts' limits, when there are robust fronts and the file.
    pub robust_limits: Option<LimitsFile>,
    pub deceivability: Option<Deceivability>,
    /// With the shipped fronts of the paper's defender only.
    pub transfer: Option<Transfer>,
    pub arms_race: Option<ArmsRaceFile>,
}

/// The fronts a run evolved: `paper[c]` case `c`'s, if evolved; `robust` all 27 when the
/// run evolves robust fronts.
#[derive(Clone, Debug, Default)]
pub struct Evolved {
    pub paper: Vec<Option<FrontFile>>,
    pub robust: Option<Vec<FrontFile>>,
}

fn parse_at<T>(
    files: &dyn Files,
    p: &Path,
    parse: impl Fn(&str) -> Result<T, String>,
) -> Result<T, String> {
    parse(&files.read(p)?).map_err(|e| format!("{}: {e}", p.display()))
}

/// A file that may be missing: `None` then.
fn optional<T>(
    files: &dyn Files,
    p: &Path,
    parse: impl Fn(&str) -> Result<T, String>,
) -> Result<Option<T>, String> {
    if files.exists(p) {
        parse_at(files, p, parse).map(Some)
    } else {
        Ok(None)
    }
}

/// The shipped robust fronts: all 27, none, or an error naming the first missing or bad
/// file when only some are there.
fn shipped_robust(files: &dyn Files, policies: &Path) -> Result<Option<Vec<FrontFile>>, String> {
    if !cases().any(|(s, g, i)| files.exists(&robust_front_path(policies, s, g, i))) {
        return Ok(None);
    }
    cases()
        .map(|(s, g, i)| load_robust_front(files, policies, s, g, i))
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

impl ReportInputs {
    /// The inputs of `setup`'s report: the fronts `evolved` by the run, the others and
    /// every study's file from where `setup` says.
    pub fn load(setup: Setup, evolved: Evolved, files: &dyn Files) -> Result<ReportInputs, String> {
        let llps = Speeds::ALL
            .iter()
            .map(|&s| load_llp(files, &setup.policies, s))
            .collect::<Result<Vec<_>, _>>()?;
        let mut given = evolved.paper.into_iter();
        let paper = cases()
            .map(|(s, g, i)| match given.next().flatten() {
                Some(f) => Ok(f),
                None => load_front(files, &setup.policies, setup.defender, s, g, i),
            })
            .collect::<Result<Vec<_>, _>>()?;
        let dd = setup.defender.is_distance_decrease();
        let robust = match evolved.robust {
            Some(r) => Some(r),
            None if setup.paper_shipped && dd => shipped_robust(files, &setup.policies)?,
            None => None,
        };
        let robust_limits = match robust {
            Some(_) => optional(files, &setup.robust_limits, LimitsFile::parse)?,
            None => None,
        };
        let deceivability = match optional(files, &setup.study, StudyFile::parse)? {
            Some(study) => {
                let dir = setup.study.parent().unwrap_or(Path::new("."));
                let mut calibrations = Vec::new();
                for sp in [Speeds::Equal, Speeds::SuperiorInvader] {
                    let p = dir.join(CalibrationLog::file_name(sp));
                    if let Some(log) = optional(files, &p, CalibrationLog::parse)? {
                        calibrations.push(log);
                    }
                }
                Some(Deceivability {
                    study,
                    calibrations,
                })
            }
            None => None,
        };
        let transfer = if setup.paper_shipped && dd {
            Some(Transfer::load(
                files,
                &setup.policies,
                &Defender::all_default(),
            )?)
        } else {
            None
        };
        let arms_race = optional(files, &setup.arms_race, ArmsRaceFile::parse)?;
        Ok(ReportInputs {
            setup,
            llps,
            paper,
            robust,
            robust_limits,
            deceivability,
            transfer,
            arms_race,
        })
    }
}
