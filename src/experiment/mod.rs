//! The paper's runs, tables and workloads, shared by the CLI and the page.

pub mod arms_race;
pub mod bench;
pub mod capture;
pub mod deceivability;
pub mod evolve;
pub mod game_figure;
pub mod llp;
pub mod narrated;
pub mod paper;
pub mod report;
pub mod robustness;
pub mod select;
pub mod svg;
pub mod trace;
pub mod transfer;
