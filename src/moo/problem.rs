//! What NSGA-II needs to know about a problem: the gene type, the decision space, the
//! number of objectives, and how to evaluate a genome.
//!
//! A genome is a `&[G]` of one of three gene types: `u8` (small integer ranges such as the
//! deception problem's consequents in `{1, 2, 3}`, one byte each), `i32` (wider integer
//! ranges) and `f64` (real variables). All objectives are minimised.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::rng::{below, uniform01, Rng};
use rand::Rng as _;

/// A decision-variable type: `u8`, `i32` (integers, bounds inclusive) or `f64` (reals,
/// bounds inclusive).
///
/// The trait is sealed in spirit: the operators know these three types; the real-only
/// ones (SBX, polynomial mutation) reach the `f64` genes through [`Gene::as_real_mut`].
pub trait Gene:
    Copy + PartialEq + PartialOrd + std::fmt::Debug + Send + Sync + Serialize + DeserializeOwned + 'static
{
    /// `true` for real-valued genes.
    const REAL: bool;
    /// The type's name in messages.
    const NAME: &'static str;
    /// A uniform sample in `[lo, hi]` (`lo <= hi`).
    fn sample(rng: &mut Rng, lo: Self, hi: Self) -> Self;
    /// The genes as reals, if they are.
    fn as_real(xs: &[Self]) -> Option<&[f64]>;
    /// The genes as mutable reals, if they are.
    fn as_real_mut(xs: &mut [Self]) -> Option<&mut [f64]>;
    /// A 64-bit fingerprint of a genome, for duplicate elimination (equal genomes give
    /// equal fingerprints; `-0.0` and `0.0` are the same real).
    fn fingerprint(xs: &[Self]) -> u64;
    /// Whether the value is usable as a bound (finite for reals).
    fn is_valid_bound(self) -> bool;
}

/// One step of a 64-bit multiply–xor hash (the wyhash mixer); deterministic everywhere.
#[inline]
fn mix(h: u64, v: u64) -> u64 {
    let m = ((h ^ v) as u128).wrapping_mul(0x9E37_79B9_7F4A_7C15_F39C_C060_5CED_C835);
    (m as u64) ^ ((m >> 64) as u64)
}

impl Gene for u8 {
    const REAL: bool = false;
    const NAME: &'static str = "u8";
    #[inline]
    fn sample(rng: &mut Rng, lo: u8, hi: u8) -> u8 {
        lo + below(rng, u32::from(hi - lo) + 1) as u8
    }
    fn as_real(_: &[u8]) -> Option<&[f64]> {
        None
    }
    fn as_real_mut(_: &mut [u8]) -> Option<&mut [f64]> {
        None
    }
    fn fingerprint(xs: &[u8]) -> u64 {
        let mut h = xs.len() as u64;
        let mut chunks = xs.chunks_exact(8);
        for c in &mut chunks {
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            h = mix(h, u64::from_le_bytes(b));
        }
        for &x in chunks.remainder() {
            h = mix(h, u64::from(x) | 0x100);
        }
        h
    }
    fn is_valid_bound(self) -> bool {
        true
    }
}

impl Gene for i32 {
    const REAL: bool = false;
    const NAME: &'static str = "i32";
    #[inline]
    fn sample(rng: &mut Rng, lo: i32, hi: i32) -> i32 {
        // The span can be 2^32, so draw with a u64 multiply-shift, not `below`.
        let span = (i64::from(hi) - i64::from(lo) + 1) as u128;
        let k = ((rng.next_u64() as u128 * span) >> 64) as i64;
        (i64::from(lo) + k) as i32
    }
    fn as_real(_: &[i32]) -> Option<&[f64]> {
        None
    }
    fn as_real_mut(_: &mut [i32]) -> Option<&mut [f64]> {
        None
    }
    fn fingerprint(xs: &[i32]) -> u64 {
        xs.iter().fold(xs.len() as u64, |h, &x| mix(h, x as u32 as u64))
    }
    fn is_valid_bound(self) -> bool {
        true
    }
}

impl Gene for f64 {
    const REAL: bool = true;
    const NAME: &'static str = "f64";
    #[inline]
    fn sample(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
        (lo + (hi - lo) * uniform01(rng)).clamp(lo, hi)
    }
    fn as_real(xs: &[f64]) -> Option<&[f64]> {
        Some(xs)
    }
    fn as_real_mut(xs: &mut [f64]) -> Option<&mut [f64]> {
        Some(xs)
    }
    fn fingerprint(xs: &[f64]) -> u64 {
        // Adding 0.0 turns -0.0 into 0.0, so numerically equal genomes hash alike.
        xs.iter().fold(xs.len() as u64, |h, &x| mix(h, (x + 0.0).to_bits()))
    }
    fn is_valid_bound(self) -> bool {
        self.is_finite()
    }
}

/// The decision space: inclusive lower and upper bounds per variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "G: Gene")]
pub struct Space<G> {
    lower: Vec<G>,
    upper: Vec<G>,
}

impl<G: Gene> Space<G> {
    /// A space with per-variable bounds; needs at least one variable, `lower[i] <= upper[i]`
    /// and finite real bounds.
    pub fn new(lower: Vec<G>, upper: Vec<G>) -> Result<Self, String> {
        if lower.is_empty() {
            return Err("Space: there must be at least one variable".into());
        }
        if lower.len() != upper.len() {
            return Err(format!(
                "Space: lower and upper bounds must have the same length, got {} and {}",
                lower.len(),
                upper.len()
            ));
        }
        for (i, (&lo, &hi)) in lower.iter().zip(&upper).enumerate() {
            if !lo.is_valid_bound() || !hi.is_valid_bound() {
                return Err(format!("Space: bounds of variable {i} must be finite, got [{lo:?}, {hi:?}]"));
            }
            if lo > hi {
                return Err(format!("Space: variable {i} must have lower <= upper, got [{lo:?}, {hi:?}]"));
            }
        }
        if lower.len() > u32::MAX as usize {
            return Err(format!("Space: at most 2^32 - 1 variables, got {}", lower.len()));
        }
        Ok(Space { lower, upper })
    }

    /// `n_var` variables, each in `[lo, hi]`.
    ///
    /// # Example
    /// ```
    /// use feint::moo::Space;
    /// let s = Space::uniform(2401, 1u8, 3).unwrap();
    /// assert_eq!(s.n_var(), 2401);
    /// ```
    pub fn uniform(n_var: usize, lo: G, hi: G) -> Result<Self, String> {
        Space::new(vec![lo; n_var], vec![hi; n_var])
    }

    /// The number of decision variables.
    pub fn n_var(&self) -> usize {
        self.lower.len()
    }

    /// Inclusive lower bounds.
    pub fn lower(&self) -> &[G] {
        &self.lower
    }

    /// Inclusive upper bounds.
    pub fn upper(&self) -> &[G] {
        &self.upper
    }

    /// Whether a genome has the right length and every gene is within its bounds.
    pub fn contains(&self, x: &[G]) -> bool {
        x.len() == self.n_var() && x.iter().zip(&self.lower).zip(&self.upper).all(|((v, lo), hi)| lo <= v && v <= hi)
    }

    /// Fills `x` with a uniform sample of the space.
    pub fn sample_into(&self, rng: &mut Rng, x: &mut [G]) {
        for ((v, &lo), &hi) in x.iter_mut().zip(&self.lower).zip(&self.upper) {
            *v = G::sample(rng, lo, hi);
        }
    }
}

/// A multi-objective problem: every objective is minimised.
///
/// `evaluate` must be a pure function of the genome (no interior mutability that changes
/// results), so that evaluating in any order or on any thread gives the same numbers.
pub trait Problem: Sync {
    /// The decision-variable type.
    type Gene: Gene;
    /// The decision space.
    fn space(&self) -> Space<Self::Gene>;
    /// The number of objectives.
    fn n_obj(&self) -> usize;
    /// Writes the `n_obj` objective values of `x` into `f` (`f.len() == n_obj`).
    fn evaluate(&self, x: &[Self::Gene], f: &mut [f64]);
}

/// Something that evaluates a batch of genomes: row `i` of `genomes` (stride `n_var`) is
/// evaluated into row `i` of `objectives` (stride `n_obj`).
///
/// Every [`Problem`] is an evaluator that runs in order on the calling thread; natively,
/// [`Parallel`] runs a problem on rayon's pool, writing results by index.
pub trait Evaluator {
    /// The decision-variable type.
    type Gene: Gene;
    /// Evaluates `genomes.len() / n_var` genomes into `objectives`.
    fn evaluate_batch(&self, genomes: &[Self::Gene], n_var: usize, objectives: &mut [f64]);
}

impl<P: Problem> Evaluator for P {
    type Gene = P::Gene;
    fn evaluate_batch(&self, genomes: &[P::Gene], n_var: usize, objectives: &mut [f64]) {
        let n_obj = self.n_obj();
        for (x, f) in genomes.chunks_exact(n_var).zip(objectives.chunks_exact_mut(n_obj)) {
            self.evaluate(x, f);
        }
    }
}

/// Evaluates a problem on rayon's current thread pool (native only). Each genome's result
/// is written to its own row, so the outcome never depends on the number of threads.
#[cfg(not(target_arch = "wasm32"))]
pub struct Parallel<'a, P>(pub &'a P);

#[cfg(not(target_arch = "wasm32"))]
impl<P: Problem> Evaluator for Parallel<'_, P> {
    type Gene = P::Gene;
    fn evaluate_batch(&self, genomes: &[P::Gene], n_var: usize, objectives: &mut [f64]) {
        use rayon::prelude::*;
        let n_obj = self.0.n_obj();
        genomes
            .par_chunks_exact(n_var)
            .zip(objectives.par_chunks_exact_mut(n_obj))
            .for_each(|(x, f)| self.0.evaluate(x, f));
    }
}

/// Whether `a` Pareto-dominates `b` (minimisation): no worse in every objective and
/// better in at least one.
#[inline]
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut better = false;
    for (&x, &y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        if x < y {
            better = true;
        }
    }
    better
}
