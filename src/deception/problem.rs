//! The deception problem for the optimiser (docs/MODEL.md, "Evolving the HLP"): 2401 genes in `{1, 2, 3}`, two
//! minimised objectives `[m, 1/d]`, one deterministic game per evaluation.

use super::{choose_fuzzy, play_with, Case, InputSet, HLP_RULES};
use crate::fuzzy::Grid;
use crate::moo::{normalised_hypervolume, Problem, Space};

/// The hypervolume reference point of the deception problem in `(f1, f2)`: 40 goal
/// changes and `1/d` = 1 (docs/MODEL.md, "Evolving the HLP").
pub const DECEPTION_REFERENCE: [f64; 2] = [40.0, 1.0];

/// The deception problem's hypervolume: reference [`DECEPTION_REFERENCE`], normalised by
/// its box `40 * 1`, the scale of the paper's Table 2.
pub fn deception_hypervolume<P: AsRef<[f64]>>(points: &[P]) -> Result<f64, String> {
    normalised_hypervolume(points, &DECEPTION_REFERENCE, &[0.0, 0.0])
}

/// The decision space: one gene in `{1, 2, 3}` per HLP rule.
pub fn hlp_space() -> Result<Space<u8>, String> {
    Space::uniform(HLP_RULES, 1, 3)
}

/// One case (speed scenario, true goal, LLPs) with one HLP input set.
pub struct DeceptionProblem {
    pub case: Case,
    pub input: InputSet,
    grid: Grid,
}

impl DeceptionProblem {
    pub fn new(case: Case, input: InputSet) -> Self {
        DeceptionProblem {
            case,
            input,
            grid: input.grid(),
        }
    }

    /// The objectives of one chromosome.
    #[inline]
    pub fn objectives(&self, genes: &[u8]) -> [f64; 2] {
        play_with(
            &self.case,
            |g| choose_fuzzy(self.input, &self.grid, genes, g),
            false,
        )
        .objectives
    }
}

impl Problem for DeceptionProblem {
    type Gene = u8;

    fn space(&self) -> Space<u8> {
        match hlp_space() {
            Ok(s) => s,
            Err(e) => panic!("DeceptionProblem::space: {e}"),
        }
    }

    fn n_obj(&self) -> usize {
        2
    }

    fn evaluate(&self, x: &[u8], f: &mut [f64]) {
        let o = self.objectives(x);
        f[0] = o[0];
        f[1] = o[1];
    }

    /// [`super::lanes`]: several games per vector instruction where the CPU has AVX-512
    /// or AVX2, or in wasm32 built with `simd128` (the page's workers), the same
    /// objectives bit for bit; one game at a time elsewhere (without vectors the lanes
    /// cost more than they save; `feint bench` and `cargo xtask bench-web` time both).
    fn evaluate_rows(
        &self,
        genomes: &[u8],
        n_var: usize,
        next: &mut dyn FnMut() -> Option<usize>,
        done: &mut dyn FnMut(usize, &[f64]),
    ) {
        let mut each = |k: usize, s: super::lanes::GameSummary| done(k, &s.objectives);
        super::lanes::play_rows_from(
            &self.case, self.input, &self.grid, genomes, n_var, next, &mut each,
        );
    }
}
