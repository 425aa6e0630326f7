//! The full rule grid over up to [`MAX_INPUTS`] inputs and its sparse evaluation: the rules
//! that fire for an input vector and their normalised strengths (eq. 2–3).

use serde::{Deserialize, Serialize};

use super::kernel::{dot4_any, dot4_k, dot4_k1, Consequent, Kernel4};
use super::partition::Partition;

/// The largest number of inputs a grid may have; it bounds [`Firing`] to 16 rules so
/// evaluation needs no allocation.
pub const MAX_INPUTS: usize = 4;
/// The largest number of firing rules (`2^MAX_INPUTS`).
pub const MAX_FIRING: usize = 1 << MAX_INPUTS;

/// The rules that fire for one input vector: indices and normalised strengths. Only the
/// first `len` entries are meaningful.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Firing {
    pub len: usize,
    pub rules: [u32; MAX_FIRING],
    pub phi: [f64; MAX_FIRING],
}

impl Firing {
    /// `sum_l phi_l * w_l` over the firing rules (eq. 2).
    #[inline]
    pub fn dot(&self, w: &[f64]) -> f64 {
        let mut u = 0.0;
        for j in 0..self.len {
            u += self.phi[j] * w[self.rules[j] as usize];
        }
        u
    }

    /// The same weighted sum for small integer consequents (the HLP's genes).
    #[inline]
    pub fn dot_u8(&self, w: &[u8]) -> f64 {
        let mut u = 0.0;
        for j in 0..self.len {
            u += self.phi[j] * w[self.rules[j] as usize] as f64;
        }
        u
    }

    /// `w_l += step * phi_l` for every firing rule (the shape of eq. 4 and eq. 9).
    #[inline]
    pub fn add_scaled(&self, w: &mut [f64], step: f64) {
        for j in 0..self.len {
            w[self.rules[j] as usize] += step * self.phi[j];
        }
    }

    /// The firing rules and strengths as pairs (for drawing and DTOs).
    pub fn pairs(&self) -> impl Iterator<Item = (u32, f64)> + '_ {
        (0..self.len).map(move |j| (self.rules[j], self.phi[j]))
    }
}

/// The bounds of a grid of four inputs with `k` triangles each, for grids of constants:
/// [`ConstGrid4::uniform`] asserts the rules of [`Partition::new`] and [`Grid::new`], so
/// made in a `const` item a bad constant fails to compile, and [`Grid::of`] cannot fail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstGrid4 {
    ranges: [(f64, f64); 4],
    k: u32,
}

impl ConstGrid4 {
    /// Finite, ordered bounds and 2 to 215 triangles (at most 2^31 rules).
    pub const fn uniform(ranges: [(f64, f64); 4], k: u32) -> ConstGrid4 {
        let mut i = 0;
        while i < ranges.len() {
            let (lo, hi) = ranges[i];
            assert!(
                lo.is_finite() && hi.is_finite() && lo < hi,
                "a grid input's bounds must be finite, min < max"
            );
            i += 1;
        }
        assert!(
            k >= 2 && (k as u64).pow(4) <= 1 << 31,
            "a grid of four inputs needs 2 to 215 triangles each"
        );
        ConstGrid4 { ranges, k }
    }
}

/// The full rule grid over up to [`MAX_INPUTS`] inputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    pub(super) inputs: Vec<Partition>,
    #[serde(skip)]
    pub(super) strides: Vec<u32>,
    /// `(k - 1) / (max - min)` per input, so locating an input needs no division.
    #[serde(skip)]
    pub(super) scales: Vec<f64>,
    /// Everything [`Grid::dot4`] reads, in fixed-size arrays (built by [`Grid::new`]).
    #[serde(skip)]
    pub(super) kernel: Kernel4,
}

impl Grid {
    /// A grid over the given partitions (1 to [`MAX_INPUTS`] inputs, at most 2^31 rules).
    pub fn new(inputs: Vec<Partition>) -> Result<Self, String> {
        if inputs.is_empty() || inputs.len() > MAX_INPUTS {
            return Err(format!(
                "Grid: needs 1 to {MAX_INPUTS} inputs, got {}",
                inputs.len()
            ));
        }
        let mut count: u64 = 1;
        for p in &inputs {
            Partition::new(p.min, p.max, p.k)?;
            count *= p.k as u64;
        }
        if count > (1u64 << 31) {
            return Err(format!("Grid: {count} rules is too many"));
        }
        Ok(Grid::build(inputs))
    }

    /// The grid of constant bounds `c`, checked when `c` was made.
    pub fn of(c: ConstGrid4) -> Grid {
        Grid::build(
            c.ranges
                .iter()
                .map(|&(min, max)| Partition { min, max, k: c.k })
                .collect(),
        )
    }

    /// The grid of partitions that obey [`Grid::new`]'s rules.
    fn build(inputs: Vec<Partition>) -> Grid {
        let mut strides = vec![1u32; inputs.len()];
        for j in (0..inputs.len().saturating_sub(1)).rev() {
            strides[j] = strides[j + 1] * inputs[j + 1].k;
        }
        let scales = inputs
            .iter()
            .map(|p| (p.k - 1) as f64 / (p.max - p.min))
            .collect();
        let kernel = Kernel4::of(&inputs, &strides);
        Grid {
            inputs,
            strides,
            scales,
            kernel,
        }
    }

    /// A grid with `n` inputs sharing `k` triangles but each with its own range.
    pub fn uniform(ranges: &[(f64, f64)], k: u32) -> Result<Self, String> {
        let parts = ranges
            .iter()
            .map(|&(lo, hi)| Partition::new(lo, hi, k))
            .collect::<Result<Vec<_>, _>>()?;
        Grid::new(parts)
    }

    /// Rebuild derived data after deserialising.
    pub fn validated(self) -> Result<Self, String> {
        Grid::new(self.inputs)
    }

    pub fn inputs(&self) -> &[Partition] {
        &self.inputs
    }

    /// Number of rules `K^n`.
    pub fn rule_count(&self) -> usize {
        self.inputs.iter().map(|p| p.k as usize).product()
    }

    /// The triangle index of every input in rule `rule`.
    pub fn rule_cell(&self, rule: u32) -> Vec<u32> {
        self.strides
            .iter()
            .zip(&self.inputs)
            .map(|(&s, p)| (rule / s) % p.k)
            .collect()
    }

    /// The firing rules for `x` (`x.len()` must equal the number of inputs).
    #[inline]
    pub fn fire(&self, x: &[f64]) -> Firing {
        debug_assert_eq!(x.len(), self.inputs.len());
        // Dispatch to a const-size body so the hot 4-input case is fully unrolled; every
        // size runs the same sequence of operations, so results do not depend on it.
        match self.inputs.len() {
            4 => self.fire_n::<4>(x),
            3 => self.fire_n::<3>(x),
            2 => self.fire_n::<2>(x),
            _ => self.fire_n::<1>(x),
        }
    }

    #[inline(always)]
    fn fire_n<const N: usize>(&self, x: &[f64]) -> Firing {
        let mut f = Firing {
            len: 1 << N,
            rules: [0; MAX_FIRING],
            phi: [0.0; MAX_FIRING],
        };
        f.phi[0] = 1.0;
        let mut len = 1;
        // Build the 2^n products input by input: each existing entry splits into a "left"
        // (triangle i) and a "right" (triangle i+1) child.
        for j in 0..N {
            let (i, frac) = self.inputs[j].locate_scaled(x[j], self.scales[j]);
            let s = self.strides[j];
            let base = i * s;
            for e in 0..len {
                let r = f.rules[e];
                let p = f.phi[e];
                f.rules[e] = r + base;
                f.phi[e] = p * (1.0 - frac);
                f.rules[e + len] = r + base + s;
                f.phi[e + len] = p * frac;
            }
            len *= 2;
        }
        // Normalise (eq. 3). With a strong partition the sum is 1 up to rounding.
        let mut sum = 0.0;
        for j in 0..(1 << N) {
            sum += f.phi[j];
        }
        let inv = 1.0 / sum;
        for j in 0..(1 << N) {
            f.phi[j] *= inv;
        }
        f
    }

    /// `u = sum_l Phi_l w_l` for a 4-input grid without building a [`Firing`]: the hot
    /// path of every game (both LLPs and the HLP). The products and the normalising sum
    /// are formed in a fixed order, so the result is the same on every target; it equals
    /// `fire(x).dot(w)` up to rounding.
    #[inline]
    pub fn dot4<T: Consequent>(&self, w: &[T], x: &[f64; 4]) -> f64 {
        debug_assert_eq!(self.inputs.len(), 4);
        debug_assert!(w.len() >= self.rule_count(), "dot4: too few consequents");
        let built;
        let k = if self.kernel.ready {
            &self.kernel
        } else {
            // A grid deserialised without `validated()`: the same numbers, built here.
            built = Kernel4::of(&self.inputs, &self.strides);
            &built
        };
        match k.uniform_k {
            5 => dot4_k1::<T, 5>(k, w, x),
            7 => dot4_k1::<T, 7>(k, w, x),
            _ => dot4_any(k, w, x),
        }
    }

    /// [`Grid::dot4`] for `L` evaluations at once: lane `l` reads its consequents at
    /// `w[offset[l]..offset[l] + rule_count()]` and its inputs at `x[j][l]` (input `j`).
    /// Each lane's result is `dot4(&w[offset[l]..], ..)` bit for bit; the loops over lanes
    /// are written so the compiler can vectorise them. An offset that leaves fewer than
    /// `rule_count()` consequents gives NaN in that lane.
    #[inline(always)]
    pub fn dot4_lanes<T: Consequent, const L: usize>(
        &self,
        w: &[T],
        offset: &[usize; L],
        x: &[[f64; L]; 4],
    ) -> [f64; L] {
        let n = self.rule_count();
        if offset
            .iter()
            .any(|&o| o.checked_add(n).is_none_or(|e| e > w.len()))
        {
            return std::array::from_fn(|l| match w.get(offset[l]..offset[l].saturating_add(n)) {
                Some(wl) => self.dot4(wl, &[x[0][l], x[1][l], x[2][l], x[3][l]]),
                None => f64::NAN,
            });
        }
        match (self.kernel.ready, self.kernel.uniform_k) {
            (true, 5) => dot4_k::<T, 5, L>(&self.kernel, w, offset, x),
            (true, 7) => dot4_k::<T, 7, L>(&self.kernel, w, offset, x),
            _ => std::array::from_fn(|l| {
                self.dot4(
                    &w[offset[l]..offset[l] + n],
                    &[x[0][l], x[1][l], x[2][l], x[3][l]],
                )
            }),
        }
    }

    /// `u = sum_l Phi_l w_l`, with the firing rules.
    #[inline]
    pub fn eval(&self, w: &[f64], x: &[f64]) -> (f64, Firing) {
        let f = self.fire(x);
        (f.dot(w), f)
    }

    /// The dense reference: every rule's normalised strength, computed from the product of
    /// memberships over all `K^n` rules (for tests; never on a hot path).
    pub fn dense_strengths(&self, x: &[f64]) -> Vec<f64> {
        let mus: Vec<Vec<f64>> = self
            .inputs
            .iter()
            .zip(x)
            .map(|(p, &xi)| p.memberships(xi))
            .collect();
        let n = self.rule_count();
        let mut s: Vec<f64> = (0..n as u32)
            .map(|r| {
                self.rule_cell(r)
                    .iter()
                    .enumerate()
                    .map(|(j, &c)| mus[j][c as usize])
                    .product()
            })
            .collect();
        let total: f64 = s.iter().sum();
        for v in &mut s {
            *v /= total;
        }
        s
    }
}
