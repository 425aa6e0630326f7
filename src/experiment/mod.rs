//! The paper's runs, tables and workloads, shared by the CLI and the page.
//!
//! `paper/` holds the paper's own experiments, `study/` one folder per study beyond it
//! (its run, its file, its report section), and `report/` the report made of both.

pub mod bench;
pub mod game_figure;
pub mod llp;
pub mod paper;
pub mod report;
pub mod saved_run;
pub mod study;
pub mod svg;
pub mod trace;

pub use paper::{capture, evolve, narrated, select};
pub use study::{arms_race, deceivability, robust as robustness, transfer};
