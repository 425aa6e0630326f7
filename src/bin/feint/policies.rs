//! Where the CLI finds the shipped policies: the same folder the page loads them from.

use std::path::{Path, PathBuf};

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::game::Speeds;
use feint::learn::file::RuleBaseFile;

use crate::io::read_text;

/// The shipped policies (LLP rule bases and evolved fronts).
pub const DEFAULT_POLICIES: &str = "www/policies";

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

/// The front file of a case evolved against `defender`.
pub fn front_path_for(
    dir: &Path,
    defender: Defender,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> PathBuf {
    fronts_dir(dir, defender).join(format!("front-{}-g{goal}-i{input}.json", speeds.name()))
}

/// The folder of the shipped robust fronts (evolved over many starts with the robust
/// objectives against the paper's defender, docs/MODEL.md, "Evolving over many starts").
pub fn robust_fronts_dir(dir: &Path) -> PathBuf {
    dir.join("fronts").join("robust")
}

/// The robust front file of a case.
pub fn robust_front_path(dir: &Path, speeds: Speeds, goal: u8, input: u8) -> PathBuf {
    robust_fronts_dir(dir).join(format!("front-{}-g{goal}-i{input}.json", speeds.name()))
}

/// The robust front of a case, checked to hold that case and robust objectives.
pub fn load_robust_front(
    dir: &Path,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> Result<FrontFile, String> {
    let p = robust_front_path(dir, speeds, goal, input);
    let f = FrontFile::parse(&read_text(&p)?).map_err(|e| format!("{}: {e}", p.display()))?;
    let s = &f.settings;
    if s.speeds != speeds || s.goal.number() != goal || s.input != input {
        return Err(format!(
            "{}: holds case {} G{} input {}, expected {} G{goal} input {input}",
            p.display(),
            s.speeds,
            s.goal,
            s.input,
            speeds
        ));
    }
    if s.starts.objectives != feint::deception::settings::Objectives::Robust {
        return Err(format!(
            "{}: is not a front of the robust objectives",
            p.display()
        ));
    }
    Ok(f)
}

pub fn load_llp(dir: &Path, speeds: Speeds) -> Result<RuleBaseFile, String> {
    let p = llp_path(dir, speeds);
    let f = RuleBaseFile::parse(&read_text(&p)?).map_err(|e| format!("{}: {e}", p.display()))?;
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

pub fn load_front(dir: &Path, speeds: Speeds, goal: u8, input: u8) -> Result<FrontFile, String> {
    load_front_for(dir, Defender::DistanceDecrease, speeds, goal, input)
}

/// The front of a case evolved against `defender`, checked to hold that case and defender.
pub fn load_front_for(
    dir: &Path,
    defender: Defender,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> Result<FrontFile, String> {
    let p = front_path_for(dir, defender, speeds, goal, input);
    let f = FrontFile::parse(&read_text(&p)?).map_err(|e| format!("{}: {e}", p.display()))?;
    let s = &f.settings;
    if s.speeds != speeds || s.goal.number() != goal || s.input != input {
        return Err(format!(
            "{}: holds case {} G{} input {}, expected {} G{goal} input {input}",
            p.display(),
            s.speeds,
            s.goal,
            s.input,
            speeds
        ));
    }
    if s.defender != defender {
        return Err(format!(
            "{}: was evolved against defender {}, expected {defender}",
            p.display(),
            s.defender
        ));
    }
    Ok(f)
}
