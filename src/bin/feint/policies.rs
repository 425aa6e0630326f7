//! Where the CLI finds the shipped policies: the same folder the page loads them from.

use std::path::{Path, PathBuf};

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

/// The front file of a case inside a policy folder.
pub fn front_path(dir: &Path, speeds: Speeds, goal: u8, input: u8) -> PathBuf {
    dir.join("fronts")
        .join(format!("front-{}-g{goal}-i{input}.json", speeds.name()))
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
    let p = front_path(dir, speeds, goal, input);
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
    Ok(f)
}
