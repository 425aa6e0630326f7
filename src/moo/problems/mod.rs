//! Standard test problems, for checking the optimiser against the literature.

pub mod dtlz;
pub mod zdt;

pub use dtlz::Dtlz2;
pub use zdt::{Zdt, ZdtKind};
