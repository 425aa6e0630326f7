//! The paper's runs, tables and workloads, shared by the CLI and the page.

pub mod bench;
pub mod capture;
pub mod evolve;
pub mod llp;
pub mod paper;
pub mod report;
pub mod select;
pub mod svg;
pub mod trace;
pub mod transfer;
