//! The reproduction report as a pure function of its inputs: [`build`] makes REPORT.md,
//! `results.json` and every figure from the LLPs, the 27 fronts and the studies' files,
//! and reads and writes nothing (`feint repro` reads the inputs and writes the outputs).
//!
//! The paper's sections come first, in the paper's order ([`paper`]); then each study's
//! own section, from its `report` module, in the order of [`STUDY_SECTIONS`]. A new study
//! is one line there.

pub mod figures;
pub mod inputs;
pub mod paper;
pub mod plan;

use serde::Serialize;

pub use inputs::{Files, ReportInputs, Setup};

use crate::experiment::paper::capture::CaptureCase;
use crate::experiment::study;

/// What the report states in `results.json`: every number of its tables, typed.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Results {
    pub budget: paper::BudgetRow,
    pub capture_test: Vec<CaptureCase>,
    pub non_deceptive: Vec<paper::NonDeceptiveRow>,
    pub cases: Vec<paper::CaseRow>,
    pub deceptive: Vec<paper::DeceptiveRow>,
    /// The paper-start fronts' evolve runs' wall time, summed.
    pub wall_s: f64,
    /// The held-out judgement of the robust fronts, when there are robust fronts.
    pub robust: Option<study::robust::report::HeldOutResults>,
}

impl Results {
    /// `results.json`: the keys in alphabetical order at every level, pretty-printed.
    pub fn to_json(&self) -> Result<String, String> {
        let v = serde_json::to_value(self).map_err(|e| e.to_string())?;
        serde_json::to_string_pretty(&v).map_err(|e| e.to_string())
    }
}

/// The report: its Markdown, its results and its figures (file name in `figures/`, SVG
/// text), in the order they are made.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    pub markdown: String,
    pub results: Results,
    pub figures: Vec<(String, String)>,
}

/// The report being built: what every section appends to.
#[derive(Default)]
pub struct Out {
    pub md: String,
    pub results: Results,
    pub figures: Vec<(String, String)>,
}

impl Out {
    /// Adds `figures/<name>`.
    pub fn figure(&mut self, name: &str, svg: String) {
        self.figures.push((name.to_string(), svg));
    }
}

/// A section of the report.
pub type Section = fn(&ReportInputs, &mut Out) -> Result<(), String>;

/// The paper's sections, in the paper's order.
pub const PAPER_SECTIONS: [Section; 6] = [
    paper::capture,
    paper::non_deceptive,
    paper::fronts,
    paper::table3,
    paper::deceptive,
    paper::narrated,
];

/// The studies' sections, after the paper's; each says how to make its file when the
/// file is missing, and a study that does not apply to the run leaves nothing.
pub const STUDY_SECTIONS: [Section; 4] = [
    study::robust::report::section,
    study::deceivability::report::section,
    study::transfer::report::section,
    study::arms_race::report::section,
];

/// REPORT.md, results.json and the figures of `inputs`.
pub fn build(inputs: &ReportInputs) -> Result<Report, String> {
    let mut o = Out::default();
    paper::header(inputs, &mut o);
    for section in PAPER_SECTIONS.iter().chain(&STUDY_SECTIONS) {
        section(inputs, &mut o)?;
    }
    Ok(Report {
        markdown: o.md,
        results: o.results,
        figures: o.figures,
    })
}
