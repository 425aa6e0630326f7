//! Where the CLI finds the shipped policies: the same folder the page loads them from,
//! laid out as `experiment::report::inputs` says, read from the disk.

use std::path::Path;

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::experiment::report::inputs;
use feint::game::Speeds;
use feint::learn::file::RuleBaseFile;

pub use inputs::front_path as front_path_for;

/// The shipped policies (LLP rule bases and evolved fronts).
pub const DEFAULT_POLICIES: &str = inputs::SHIPPED_POLICIES;

/// The files of the disk, each read through [`crate::io::read_text`].
pub struct Disk;

impl inputs::Files for Disk {
    fn read(&self, path: &Path) -> Result<String, String> {
        crate::io::read_text(path)
    }

    fn exists(&self, path: &Path) -> bool {
        path.exists()
    }
}

/// The robust front of a case, checked to hold that case and robust objectives.
pub fn load_robust_front(dir: &Path, s: Speeds, g: u8, i: u8) -> Result<FrontFile, String> {
    inputs::load_robust_front(&Disk, dir, s, g, i)
}

pub fn load_llp(dir: &Path, speeds: Speeds) -> Result<RuleBaseFile, String> {
    inputs::load_llp(&Disk, dir, speeds)
}

pub fn load_front(dir: &Path, speeds: Speeds, goal: u8, input: u8) -> Result<FrontFile, String> {
    load_front_for(dir, Defender::DistanceDecrease, speeds, goal, input)
}

/// The front of a case evolved against `d`, checked to hold that case and defender.
pub fn load_front_for(
    dir: &Path,
    d: Defender,
    s: Speeds,
    g: u8,
    i: u8,
) -> Result<FrontFile, String> {
    inputs::load_front(&Disk, dir, d, s, g, i)
}
