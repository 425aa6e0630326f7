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
    Copy
    + PartialEq
    + PartialOrd
    + std::fmt::Debug
    + Send
    + Sync
    + Serialize
    + DeserializeOwned
    + 'static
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
    /// The compact checkpoint form of a gene buffer.
    fn pack(xs: &[Self]) -> PackedGenes;
    /// The gene buffer back from its checkpoint form.
    fn unpack(p: PackedGenes) -> Result<Vec<Self>, String>;
    /// Swaps `a[i]` and `b[i]` where bit `i` of `bits` is set (at most 64 genes), without
    /// data-dependent branches.
    #[inline]
    fn swap_where(a: &mut [Self], b: &mut [Self], bits: u64) {
        for (i, (x, y)) in a.iter_mut().zip(b.iter_mut()).enumerate() {
            let s = (bits >> i) & 1 == 1;
            let (u, v) = (*x, *y);
            *x = if s { v } else { u };
            *y = if s { u } else { v };
        }
    }
}

/// A gene buffer in checkpoint form. Genes of three neighbouring values (such as the
/// deception problem's `{1, 2, 3}`) are packed base 3, five per byte ([`super::base3`]);
/// other small integers (`u8` below 64) are one character each; everything else is a plain
/// array. Strings are what JSON writes and reads without parsing a number per gene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum PackedGenes {
    /// `u8` genes in `min..=min + 2`, `len` of them, packed by [`super::base3::encode`].
    Base3 { min: u8, len: u64, data: String },
    /// `u8` genes below 64, one character of [`DIGITS`] each (`1` is `'1'`).
    Digits(String),
    /// Any `u8` genes.
    Bytes(Vec<u8>),
    /// `i32` genes.
    I32(Vec<i32>),
    /// `f64` genes.
    F64(Vec<f64>),
}

/// The characters of [`PackedGenes::Digits`], in value order.
pub const DIGITS: &[u8; 64] = b"0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz-_";

fn digit_value(c: u8) -> Option<u8> {
    match c {
        b'0'..=b'9' => Some(c - b'0'),
        b'A'..=b'Z' => Some(c - b'A' + 10),
        b'a'..=b'z' => Some(c - b'a' + 36),
        b'-' => Some(62),
        b'_' => Some(63),
        _ => None,
    }
}

/// `BYTE_MASKS[b]` has byte `k` set to 0xFF where bit `k` of `b` is set.
const BYTE_MASKS: [u64; 256] = {
    let mut t = [0u64; 256];
    let mut b = 0;
    while b < 256 {
        let mut k = 0;
        while k < 8 {
            if (b >> k) & 1 == 1 {
                t[b] |= 0xFF << (8 * k);
            }
            k += 1;
        }
        b += 1;
    }
    t
};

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
        // Four independent lanes of 8 bytes, so the multiplies overlap.
        let mut h = [xs.len() as u64, 1, 2, 3];
        let mut chunks = xs.chunks_exact(32);
        for c in &mut chunks {
            for (lane, w) in h.iter_mut().zip(c.chunks_exact(8)) {
                *lane = mix(*lane, word(w));
            }
        }
        let mut t = h[0];
        for &l in &h[1..] {
            t = mix(t, l);
        }
        for &x in chunks.remainder() {
            t = mix(t, u64::from(x) | 0x100);
        }
        t
    }
    fn is_valid_bound(self) -> bool {
        true
    }
    fn pack(xs: &[u8]) -> PackedGenes {
        if let (Some(&min), Some(&max)) = (xs.iter().min(), xs.iter().max()) {
            if max - min <= 2 {
                return PackedGenes::Base3 {
                    min,
                    len: xs.len() as u64,
                    data: super::base3::encode(xs, min),
                };
            }
        }
        if xs.iter().all(|&g| g < 64) {
            let ascii: Vec<u8> = xs.iter().map(|&g| DIGITS[g as usize]).collect();
            // DIGITS is ASCII, so this cannot fail; bytes are the fallback all the same.
            String::from_utf8(ascii)
                .map_or_else(|e| PackedGenes::Bytes(e.into_bytes()), PackedGenes::Digits)
        } else {
            PackedGenes::Bytes(xs.to_vec())
        }
    }
    fn unpack(p: PackedGenes) -> Result<Vec<u8>, String> {
        match p {
            PackedGenes::Digits(s) => s
                .bytes()
                .map(|c| {
                    digit_value(c)
                        .ok_or_else(|| format!("PackedGenes: {:?} is not a gene digit", c as char))
                })
                .collect(),
            PackedGenes::Base3 { min, len, data } => {
                let len = usize::try_from(len)
                    .map_err(|_| format!("PackedGenes: {len} genes do not fit in memory"))?;
                super::base3::decode(&data, len, min).map_err(|e| format!("PackedGenes: {e}"))
            }
            PackedGenes::Bytes(v) => Ok(v),
            _ => Err("PackedGenes: expected u8 genes".into()),
        }
    }
    #[inline]
    fn swap_where(a: &mut [u8], b: &mut [u8], bits: u64) {
        // Eight genes per word: swap the bytes selected by a mask with one xor.
        let mut ca = a.chunks_exact_mut(8);
        let mut cb = b.chunks_exact_mut(8);
        let mut shift = 0;
        for (x, y) in (&mut ca).zip(&mut cb) {
            let m = BYTE_MASKS[((bits >> shift) & 0xFF) as usize];
            let (u, v) = (word(x), word(y));
            let d = (u ^ v) & m;
            x.copy_from_slice(&(u ^ d).to_le_bytes());
            y.copy_from_slice(&(v ^ d).to_le_bytes());
            shift += 8;
        }
        let rest = if shift < 64 { bits >> shift } else { 0 };
        for (i, (x, y)) in ca
            .into_remainder()
            .iter_mut()
            .zip(cb.into_remainder().iter_mut())
            .enumerate()
        {
            let m = 0u8.wrapping_sub(((rest >> i) & 1) as u8);
            let d = (*x ^ *y) & m;
            *x ^= d;
            *y ^= d;
        }
    }
}

/// Eight bytes as a little-endian word.
#[inline]
fn word(b: &[u8]) -> u64 {
    let mut w = [0u8; 8];
    w.copy_from_slice(b);
    u64::from_le_bytes(w)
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
        xs.iter()
            .fold(xs.len() as u64, |h, &x| mix(h, x as u32 as u64))
    }
    fn is_valid_bound(self) -> bool {
        true
    }
    fn pack(xs: &[i32]) -> PackedGenes {
        PackedGenes::I32(xs.to_vec())
    }
    fn unpack(p: PackedGenes) -> Result<Vec<i32>, String> {
        match p {
            PackedGenes::I32(v) => Ok(v),
            _ => Err("PackedGenes: expected i32 genes".into()),
        }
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
        xs.iter()
            .fold(xs.len() as u64, |h, &x| mix(h, (x + 0.0).to_bits()))
    }
    fn is_valid_bound(self) -> bool {
        self.is_finite()
    }
    fn pack(xs: &[f64]) -> PackedGenes {
        PackedGenes::F64(xs.to_vec())
    }
    fn unpack(p: PackedGenes) -> Result<Vec<f64>, String> {
        match p {
            PackedGenes::F64(v) => Ok(v),
            _ => Err("PackedGenes: expected f64 genes".into()),
        }
    }
}

/// The decision space: inclusive lower and upper bounds per variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "G: Gene")]
#[serde(deny_unknown_fields)]
pub struct Space<G> {
    lower: Vec<G>,
    upper: Vec<G>,
}

/// The bounds of a space of constants: [`ConstBounds::new`] asserts [`Space::new`]'s
/// rules, so made in a `const` item a bad constant fails to compile, and [`Space::of`]
/// cannot fail.
#[derive(Clone, Copy, Debug)]
pub struct ConstBounds<G: 'static> {
    lower: &'static [G],
    upper: &'static [G],
}

impl ConstBounds<u8> {
    /// At least one variable, as many lower as upper bounds, `lower[i] <= upper[i]`.
    pub const fn new(lower: &'static [u8], upper: &'static [u8]) -> Self {
        assert!(!lower.is_empty() && lower.len() == upper.len());
        let mut i = 0;
        while i < lower.len() {
            assert!(lower[i] <= upper[i], "a space's bounds must be ordered");
            i += 1;
        }
        ConstBounds { lower, upper }
    }
}

impl ConstBounds<f64> {
    /// At least one variable, as many lower as upper bounds, finite, `lower[i] <= upper[i]`.
    pub const fn new(lower: &'static [f64], upper: &'static [f64]) -> Self {
        assert!(!lower.is_empty() && lower.len() == upper.len());
        let mut i = 0;
        while i < lower.len() {
            assert!(
                lower[i].is_finite() && upper[i].is_finite() && lower[i] <= upper[i],
                "a space's bounds must be finite and ordered"
            );
            i += 1;
        }
        ConstBounds { lower, upper }
    }
}

impl<G: Gene> Space<G> {
    /// The space of constant bounds `b`, checked when `b` was made.
    pub fn of(b: ConstBounds<G>) -> Self {
        Space {
            lower: b.lower.to_vec(),
            upper: b.upper.to_vec(),
        }
    }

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
                return Err(format!(
                    "Space: bounds of variable {i} must be finite, got [{lo:?}, {hi:?}]"
                ));
            }
            if lo > hi {
                return Err(format!(
                    "Space: variable {i} must have lower <= upper, got [{lo:?}, {hi:?}]"
                ));
            }
        }
        if lower.len() > u32::MAX as usize {
            return Err(format!(
                "Space: at most 2^32 - 1 variables, got {}",
                lower.len()
            ));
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
        x.len() == self.n_var()
            && x.iter()
                .zip(&self.lower)
                .zip(&self.upper)
                .all(|((v, lo), hi)| lo <= v && v <= hi)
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
    /// Evaluates the rows of `genomes` (stride `n_var`) that `next()` hands out, until it
    /// returns `None`, passing each row's index and its `n_obj` objectives to `done`:
    /// [`Problem::evaluate`] row by row unless the problem has a faster way to do many at
    /// once. Each row's values must be what `evaluate` gives it, whatever the other rows
    /// and the order are, so batching and sharing `next` between threads change no result.
    fn evaluate_rows(
        &self,
        genomes: &[Self::Gene],
        n_var: usize,
        next: &mut dyn FnMut() -> Option<usize>,
        done: &mut dyn FnMut(usize, &[f64]),
    ) {
        let mut f = vec![0.0; self.n_obj()];
        while let Some(k) = next() {
            let Some(x) = genomes.get(k * n_var..(k + 1) * n_var) else {
                break;
            };
            self.evaluate(x, &mut f);
            done(k, &f);
        }
    }
}

/// A row source for [`Problem::evaluate_rows`] that hands out `0, 1, .., rows - 1` in
/// order, then `None`.
pub fn in_order(rows: usize) -> impl FnMut() -> Option<usize> {
    let mut k = 0;
    move || {
        k += 1;
        (k <= rows).then_some(k - 1)
    }
}

/// Every row of `genomes` in order, for [`Problem::evaluate_rows`], with each row's
/// objectives written into row `k` of `objectives`.
fn rows_into<P: Problem>(p: &P, genomes: &[P::Gene], n_var: usize, objectives: &mut [f64]) {
    let (rows, n_obj) = (genomes.len().checked_div(n_var).unwrap_or(0), p.n_obj());
    let mut next = in_order(rows);
    p.evaluate_rows(genomes, n_var, &mut next, &mut |k, f| {
        objectives[k * n_obj..(k + 1) * n_obj].copy_from_slice(f)
    });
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
        rows_into(self, genomes, n_var, objectives);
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
        use std::sync::atomic::{AtomicUsize, Ordering};
        let n_obj = self.0.n_obj();
        let rows = genomes.len().checked_div(n_var).unwrap_or(0);
        if rows == 0 || n_obj == 0 {
            return;
        }
        // Every thread of the pool takes rows from one counter until none are left, so
        // the threads finish together; each keeps (row, objectives) and they are written
        // by row afterwards.
        let counter = AtomicUsize::new(0);
        let parts = rayon::broadcast(|_| {
            let (mut rows_done, mut values) = (Vec::new(), Vec::new());
            let mut next = || {
                let k = counter.fetch_add(1, Ordering::Relaxed);
                (k < rows).then_some(k)
            };
            self.0
                .evaluate_rows(genomes, n_var, &mut next, &mut |k, f| {
                    rows_done.push(k);
                    values.extend_from_slice(f);
                });
            (rows_done, values)
        });
        for (rows_done, values) in parts {
            for (&k, f) in rows_done.iter().zip(values.chunks_exact(n_obj)) {
                objectives[k * n_obj..(k + 1) * n_obj].copy_from_slice(f);
            }
        }
    }
}

/// `f` applied to every item, natively on rayon's current thread pool, in order on
/// wasm32. The results come back in the items' order, so they never depend on the number
/// of threads.
#[cfg(not(target_arch = "wasm32"))]
pub fn par_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    use rayon::prelude::*;
    items.par_iter().map(f).collect()
}

/// `f` applied to every item, in order (the page runs studies in its workers instead).
#[cfg(target_arch = "wasm32")]
pub fn par_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    items.iter().map(f).collect()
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::rng_from_seed;

    #[test]
    fn byte_swap_equals_the_generic_swap() {
        let mut rng = rng_from_seed(5);
        for len in 0..=64usize {
            for _ in 0..20 {
                let bits = rng.next_u64();
                let a0: Vec<u8> = (0..len).map(|_| u8::sample(&mut rng, 0, 255)).collect();
                let b0: Vec<u8> = (0..len).map(|_| u8::sample(&mut rng, 0, 255)).collect();
                let (mut a, mut b) = (a0.clone(), b0.clone());
                u8::swap_where(&mut a, &mut b, bits);
                for i in 0..len {
                    let s = (bits >> i) & 1 == 1;
                    assert_eq!(a[i], if s { b0[i] } else { a0[i] }, "len {len} gene {i}");
                    assert_eq!(b[i], if s { a0[i] } else { b0[i] }, "len {len} gene {i}");
                }
            }
        }
    }

    #[test]
    fn fingerprints_agree_on_equal_genomes() {
        assert_eq!(
            f64::fingerprint(&[0.0, 1.0]),
            f64::fingerprint(&[-0.0, 1.0])
        );
        assert_ne!(f64::fingerprint(&[0.0, 1.0]), f64::fingerprint(&[1.0, 0.0]));
        let a: Vec<u8> = (0..2401).map(|i| (i % 3 + 1) as u8).collect();
        let mut b = a.clone();
        assert_eq!(u8::fingerprint(&a), u8::fingerprint(&b));
        b[2400] = 2;
        assert_ne!(u8::fingerprint(&a), u8::fingerprint(&b));
        assert_ne!(u8::fingerprint(&a[..2400]), u8::fingerprint(&a));
    }

    #[test]
    fn samples_cover_inclusive_bounds() {
        let mut rng = rng_from_seed(2);
        let mut seen = [false; 3];
        for _ in 0..300 {
            let g = u8::sample(&mut rng, 1, 3);
            assert!((1..=3).contains(&g));
            seen[(g - 1) as usize] = true;
        }
        assert!(seen.iter().all(|&s| s));
        for _ in 0..300 {
            let v = i32::sample(&mut rng, -2, 2);
            assert!((-2..=2).contains(&v));
        }
    }
}
