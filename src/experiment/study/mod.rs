//! The studies beyond the paper, one folder each: its run (`mod.rs`), its file
//! (`file.rs`) and its section of the report (`report.rs`).

pub mod arms_race;
pub mod deceivability;
pub mod robust;
pub mod transfer;
