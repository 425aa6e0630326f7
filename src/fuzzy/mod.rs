//! Zero-order Takagi–Sugeno inference over triangular strong partitions (docs/MODEL.md, "Fuzzy inference").
//!
//! A [`Grid`] is the full rule grid over `n` inputs with `K` triangles each. Evaluation
//! is sparse: with a strong partition at most two triangles of each input are non-zero, so
//! at most `2^n` rules fire; [`Grid::fire`] touches exactly those and returns their indices
//! and normalised strengths (eq. 3) in a [`Firing`], which learning and drawing reuse.
//!
//! Rule index layout: the first input varies slowest,
//! `rule = sum_j i_j * K^(n-1-j)`, where `i_j` is the triangle index of input `j`.

use serde::{Deserialize, Serialize};

/// The largest number of inputs a grid may have; it bounds [`Firing`] to 16 rules so
/// evaluation needs no allocation.
pub const MAX_INPUTS: usize = 4;
/// The largest number of firing rules (`2^MAX_INPUTS`).
pub const MAX_FIRING: usize = 1 << MAX_INPUTS;

/// The left active triangle `i` of a partition starting at `min` with `span = k - 1`
/// intervals of width `1 / scale`, and the membership `frac` of triangle `i + 1`
/// (`last = k - 2`): the one place this arithmetic lives, so every evaluation path gives
/// the same bits.
#[inline(always)]
fn locate(x: f64, min: f64, scale: f64, span: f64, last: u32) -> (u32, f64) {
    // NaN clamps to min: a non-finite input never produces a non-finite output.
    let t = if x >= min { (x - min) * scale } else { 0.0 };
    let pos = if t < span { t } else { span };
    let mut i = pos as u32; // floor, pos >= 0
    if i > last {
        i = last;
    }
    (i, pos - i as f64)
}

/// [`locate`] for the lanes ([`Grid::dot4_lanes`]): the triangle index as an `f64` (a
/// whole number) taken with `floor`, which vectorises where `pos as u32` does not (and is
/// a slow call on baseline x86-64, so the scalar path keeps the conversion). `0 <= pos <=
/// span` is finite, so `floor(pos)` is the truncation `pos as u32`: the same bits, as
/// `locate_f_is_locate` checks.
#[inline(always)]
fn locate_f(x: f64, min: f64, scale: f64, span: f64, last: f64) -> (f64, f64) {
    // NaN clamps to min: a non-finite input never produces a non-finite output.
    let t = (x - min) * scale;
    let t = if x >= min { t } else { 0.0 };
    let pos = if t < span { t } else { span };
    let i = pos.floor();
    let i = if i > last { last } else { i };
    (i, pos - i)
}

/// One input's range and number of triangles; centres are uniformly spaced from `min` to
/// `max`, neighbours cross at 0.5, inputs outside the range are clamped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Partition {
    pub min: f64,
    pub max: f64,
    pub k: u32,
}

impl Partition {
    /// A validated partition: `min < max`, both finite, `k >= 2`.
    pub fn new(min: f64, max: f64, k: u32) -> Result<Self, String> {
        if !(min.is_finite() && max.is_finite()) {
            return Err(format!(
                "Partition: bounds must be finite, got [{min}, {max}]"
            ));
        }
        if min >= max {
            return Err(format!("Partition: min must be < max, got [{min}, {max}]"));
        }
        if k < 2 {
            return Err(format!("Partition: needs at least 2 triangles, got {k}"));
        }
        Ok(Partition { min, max, k })
    }

    /// The index `i` of the left one of the two active triangles and the membership of the
    /// right one (`mu_i = 1 - frac`, `mu_{i+1} = frac`).
    #[inline]
    pub fn locate(&self, x: f64) -> (u32, f64) {
        self.locate_scaled(x, (self.k - 1) as f64 / (self.max - self.min))
    }

    /// [`Partition::locate`] with the precomputed `scale = (k - 1) / (max - min)`.
    #[inline(always)]
    fn locate_scaled(&self, x: f64, scale: f64) -> (u32, f64) {
        locate(x, self.min, scale, (self.k - 1) as f64, self.k - 2)
    }

    /// The membership of `x` in every triangle (dense; for tests and drawing).
    pub fn memberships(&self, x: f64) -> Vec<f64> {
        let (i, frac) = self.locate(x);
        let mut mu = vec![0.0; self.k as usize];
        mu[i as usize] = 1.0 - frac;
        mu[i as usize + 1] += frac;
        mu
    }

    /// The centre of triangle `i`.
    pub fn centre(&self, i: u32) -> f64 {
        self.min + (self.max - self.min) * i as f64 / (self.k - 1) as f64
    }
}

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

/// The full rule grid over up to [`MAX_INPUTS`] inputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    inputs: Vec<Partition>,
    #[serde(skip)]
    strides: Vec<u32>,
    /// `(k - 1) / (max - min)` per input, so locating an input needs no division.
    #[serde(skip)]
    scales: Vec<f64>,
    /// Everything [`Grid::dot4`] reads, in fixed-size arrays (built by [`Grid::new`]).
    #[serde(skip)]
    kernel: Kernel4,
}

/// The 4-input hot path's view of a grid: no vectors to chase or bounds to check, and
/// `k - 1` and `k - 2` precomputed; it locates inputs with the same [`locate`] as
/// [`Partition`], so the results are the same bits.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Kernel4 {
    ready: bool,
    min: [f64; 4],
    scale: [f64; 4],
    span: [f64; 4],
    last: [u32; 4],
    stride: [u32; 4],
    /// `K` when all four inputs have `K` triangles (the LLP's 5, the HLP's 7), else 0.
    uniform_k: u32,
}

impl Kernel4 {
    fn of(inputs: &[Partition], strides: &[u32]) -> Kernel4 {
        let mut k = Kernel4::default();
        if inputs.len() != 4 || strides.len() != 4 {
            return k;
        }
        for j in 0..4 {
            let p = &inputs[j];
            k.min[j] = p.min;
            k.scale[j] = (p.k - 1) as f64 / (p.max - p.min);
            k.span[j] = (p.k - 1) as f64;
            k.last[j] = p.k - 2;
            k.stride[j] = strides[j];
        }
        k.ready = true;
        k.uniform_k = if inputs.iter().all(|p| p.k == inputs[0].k) {
            inputs[0].k
        } else {
            0
        };
        k
    }

    /// [`Partition::locate`] of input `j`.
    #[inline(always)]
    fn locate(&self, j: usize, x: f64) -> (u32, f64) {
        locate(x, self.min[j], self.scale[j], self.span[j], self.last[j])
    }
}

/// A rule consequent [`Grid::dot4`] can read: `f64` (the LLPs) or a `u8` gene (the HLP).
pub trait Consequent: Copy {
    fn value(self) -> f64;
}

impl Consequent for f64 {
    #[inline(always)]
    fn value(self) -> f64 {
        self
    }
}

/// Every `u8` as `f64`: a table read (one load) instead of an integer-to-float conversion.
static U8_AS_F64: [f64; 256] = {
    let mut t = [0.0; 256];
    let mut i = 0;
    while i < 256 {
        t[i] = i as f64;
        i += 1;
    }
    t
};

impl Consequent for u8 {
    #[inline(always)]
    fn value(self) -> f64 {
        U8_AS_F64[self as usize]
    }
}

/// The weighted mean of eq. 2–3 over the 16 firing rules of a 4-input grid, for `L`
/// evaluations at once (`L = 1` is the scalar path), in one fixed order: rules by
/// (a, b, c, d) lexicographically (0 = triangle `i`, 1 = triangle `i+1`), numerator and
/// denominator accumulated in that order, then one division. `m[j][a][l]` is lane `l`'s
/// membership of input `j` in triangle `i + a`, `w(r, l)` its consequent of firing rule
/// `r = 8a + 4b + 2c + d`. Every path of [`Grid::dot4`] and [`Grid::dot4_lanes`] runs
/// exactly these operations, so they agree bit for bit; only how the 16 consequents are
/// read differs.
#[inline(always)]
fn dot4_sum_lanes<const L: usize>(
    m: &[[[f64; L]; 2]; 4],
    w: impl Fn(usize, usize) -> f64,
) -> [f64; L] {
    let mut num = [0.0; L];
    let mut den = [0.0; L];
    for a in 0..2 {
        for b in 0..2 {
            let mut pb = [0.0; L];
            for l in 0..L {
                pb[l] = m[0][a][l] * m[1][b][l];
            }
            for c in 0..2 {
                let mut pc = [0.0; L];
                for l in 0..L {
                    pc[l] = pb[l] * m[2][c][l];
                }
                for d in 0..2 {
                    let r = 8 * a + 4 * b + 2 * c + d;
                    for l in 0..L {
                        let p = pc[l] * m[3][d][l];
                        num[l] += p * w(r, l);
                        den[l] += p;
                    }
                }
            }
        }
    }
    let mut u = [0.0; L];
    for l in 0..L {
        u[l] = num[l] / den[l];
    }
    u
}

/// The offset of firing rule `r = 8a + 4b + 2c + d` from the first one, for strides `s`.
#[inline(always)]
fn rule_offset(r: usize, s: [usize; 4]) -> usize {
    (r >> 3) * s[0] + ((r >> 2) & 1) * s[1] + ((r >> 1) & 1) * s[2] + (r & 1) * s[3]
}

/// Locate lane `l`'s four inputs: the first firing rule and the memberships, into `m`.
#[inline(always)]
fn locate4<const L: usize>(
    k: &Kernel4,
    stride: [usize; 4],
    x: &[[f64; L]; 4],
    m: &mut [[[f64; L]; 2]; 4],
) -> [usize; L] {
    // The first rule's index summed as an f64 (whole numbers far below 2^53: exact),
    // converted once per lane.
    let mut base = [0.0f64; L];
    for j in 0..4 {
        let (min, scale, span) = (k.min[j], k.scale[j], k.span[j]);
        let (last, st) = (k.last[j] as f64, stride[j] as f64);
        let mut lo = [0.0f64; L];
        let mut hi = [0.0f64; L];
        for (l, &xv) in x[j].iter().enumerate() {
            let (i, frac) = locate_f(xv, min, scale, span, last);
            base[l] += i * st;
            lo[l] = 1.0 - frac;
            hi[l] = frac;
        }
        m[j] = [lo, hi];
    }
    // A whole number 0 <= b < 2^52 is the low mantissa bits of b + 2^52: an integer
    // conversion that vectorises (`as` saturates, which compiles to scalar code).
    const TWO52: f64 = 4_503_599_627_370_496.0;
    let mut out = [0usize; L];
    for l in 0..L {
        out[l] = ((base[l] + TWO52).to_bits() - TWO52.to_bits()) as usize;
    }
    out
}

/// [`Grid::dot4`] with `K` triangles on every input (the LLP's 5, the HLP's 7) for `L`
/// lanes: lane `l` reads the consequents at `w[offset[l]..]`. The strides are constants;
/// every read index is clamped into `w` (a no-op for valid offsets, which the caller
/// checks), which lets the compiler drop the bounds checks and gather the 16 reads of
/// all lanes with vector loads.
#[inline(always)]
fn dot4_k<T: Consequent, const K: u32, const L: usize>(
    k: &Kernel4,
    w: &[T],
    offset: &[usize; L],
    x: &[[f64; L]; 4],
) -> [f64; L] {
    let kk = K as usize;
    let stride = [kk * kk * kk, kk * kk, kk, 1];
    let mut m = [[[0.0f64; L]; 2]; 4];
    let base = locate4(k, stride, x, &mut m);
    if w.is_empty() {
        return [f64::NAN; L];
    }
    let last = w.len() - 1;
    let mut c = [[0.0f64; L]; 16];
    for (r, cr) in c.iter_mut().enumerate() {
        for l in 0..L {
            cr[l] = w[(offset[l] + base[l] + rule_offset(r, stride)).min(last)].value();
        }
    }
    dot4_sum_lanes(&m, |r, l| c[r][l])
}

/// The weighted mean of eq. 2–3 for one evaluation (the scalar path of [`Grid::dot4`]):
/// the same operations in the same order as [`dot4_sum_lanes`] (which the lanes use), with
/// the prefix products hoisted and the consequents read as they are needed: one evaluation
/// has no lanes to amortise the generic form's arrays over, and the browser's game steps
/// one evaluation at a time (`cargo xtask bench-web` times it). `dot4_lanes_is_dot4`
/// holds the two to the same bits.
#[inline(always)]
fn dot4_sum(m: &[[f64; 2]; 4], weight: impl Fn(usize, usize, usize, usize) -> f64) -> f64 {
    let mut num = 0.0;
    let mut den = 0.0;
    for a in 0..2 {
        let pa = m[0][a];
        for b in 0..2 {
            let pb = pa * m[1][b];
            for c in 0..2 {
                let pc = pb * m[2][c];
                for d in 0..2 {
                    let p = pc * m[3][d];
                    num += p * weight(a, b, c, d);
                    den += p;
                }
            }
        }
    }
    num / den
}

/// [`Grid::dot4`] with `K` triangles on every input, one evaluation: the 16 reads come
/// from one bounds-checked window of `K^3 + K^2 + K + 1` consequents.
#[inline(always)]
fn dot4_k1<T: Consequent, const K: u32>(k: &Kernel4, w: &[T], x: &[f64; 4]) -> f64 {
    let kk = K as usize;
    let stride = [kk * kk * kk, kk * kk, kk, 1];
    let mut base = 0usize;
    let mut m = [[0.0f64; 2]; 4];
    for j in 0..4 {
        let (i, frac) = k.locate(j, x[j]);
        base += i as usize * stride[j];
        m[j] = [1.0 - frac, frac];
    }
    let win = &w[base..base + stride[0] + stride[1] + stride[2] + stride[3] + 1];
    dot4_sum(&m, |a, b, c, d| {
        win[a * stride[0] + b * stride[1] + c * stride[2] + d * stride[3]].value()
    })
}

/// [`Grid::dot4`] for any four partitions.
#[inline(always)]
fn dot4_any<T: Consequent>(k: &Kernel4, w: &[T], x: &[f64; 4]) -> f64 {
    let mut base = 0u32;
    let mut m = [[0.0f64; 2]; 4];
    for j in 0..4 {
        let (i, frac) = k.locate(j, x[j]);
        base += i * k.stride[j];
        m[j] = [1.0 - frac, frac];
    }
    let s = k.stride;
    dot4_sum(&m, |a, b, c, d| {
        let (a, b, c, d) = (a as u32, b as u32, c as u32, d as u32);
        w[(base + a * s[0] + b * s[1] + c * s[2] + d * s[3]) as usize].value()
    })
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
        let mut strides = vec![1u32; inputs.len()];
        for j in (0..inputs.len().saturating_sub(1)).rev() {
            strides[j] = strides[j + 1] * inputs[j + 1].k;
        }
        let scales = inputs
            .iter()
            .map(|p| (p.k - 1) as f64 / (p.max - p.min))
            .collect();
        let kernel = Kernel4::of(&inputs, &strides);
        Ok(Grid {
            inputs,
            strides,
            scales,
            kernel,
        })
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

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> Grid {
        Grid::uniform(&[(0.0, 10.0), (-1.0, 1.0), (0.0, 3.0), (-5.0, 5.0)], 5).expect("grid")
    }

    #[test]
    fn rejects_bad_partitions() {
        assert!(Partition::new(1.0, 1.0, 5).is_err());
        assert!(Partition::new(0.0, f64::NAN, 5).is_err());
        assert!(Partition::new(0.0, 1.0, 1).is_err());
        assert!(Grid::new(vec![]).is_err());
        let p = Partition::new(0.0, 1.0, 3).expect("p");
        assert!(Grid::new(vec![p; 5]).is_err());
    }

    #[test]
    fn centres_have_full_membership() {
        let p = Partition::new(-2.0, 2.0, 5).expect("p");
        for i in 0..5 {
            let mu = p.memberships(p.centre(i));
            assert!((mu[i as usize] - 1.0).abs() < 1e-12, "{mu:?}");
        }
    }

    #[test]
    fn hand_example() {
        // One input on [0, 4] with 5 triangles: x = 1.25 is 75 % triangle 1, 25 % triangle 2.
        let g = Grid::uniform(&[(0.0, 4.0)], 5).expect("g");
        let w = [0.0, 10.0, 20.0, 30.0, 40.0];
        let (u, f) = g.eval(&w, &[1.25]);
        assert_eq!(f.len, 2);
        assert!((u - 12.5).abs() < 1e-12);
        assert_eq!((f.rules[0], f.rules[1]), (1, 2));
    }

    /// The lanes' sum and gathers give `dot4`'s bits, lane by lane, for both grid sizes
    /// and both consequent types, with inputs inside and outside the ranges.
    #[test]
    fn dot4_lanes_is_dot4() {
        let mut r = crate::rng::rng_from_seed(8);
        for k in [5u32, 7] {
            let g = Grid::uniform(&[(-50.0, 50.0), (-50.0, 50.0), (-3.2, 3.2), (0.0, 71.0)], k)
                .expect("grid");
            let n = g.rule_count();
            let wf: Vec<f64> = (0..3 * n)
                .map(|_| crate::rng::uniform(&mut r, -1.0, 1.0))
                .collect();
            let wu: Vec<u8> = (0..3 * n).map(|i| 1 + (i % 3) as u8).collect();
            for _ in 0..500 {
                let x: [[f64; 8]; 4] = std::array::from_fn(|_| {
                    std::array::from_fn(|_| crate::rng::uniform(&mut r, -80.0, 80.0))
                });
                let off: [usize; 8] = std::array::from_fn(|l| (l % 3) * n);
                let (lf, lu) = (g.dot4_lanes(&wf, &off, &x), g.dot4_lanes(&wu, &off, &x));
                for l in 0..8 {
                    let xl = [x[0][l], x[1][l], x[2][l], x[3][l]];
                    let o = off[l];
                    assert_eq!(lf[l].to_bits(), g.dot4(&wf[o..o + n], &xl).to_bits());
                    assert_eq!(lu[l].to_bits(), g.dot4(&wu[o..o + n], &xl).to_bits());
                }
            }
        }
    }

    #[test]
    fn locate_f_is_locate() {
        let mut r = crate::rng::rng_from_seed(3);
        for k in [2u32, 5, 7] {
            let (min, max) = (-50.0, 50.0);
            let scale = (k - 1) as f64 / (max - min);
            let (span, last) = ((k - 1) as f64, k - 2);
            let mut xs: Vec<f64> = (0..50_000)
                .map(|_| crate::rng::uniform(&mut r, -80.0, 80.0))
                .collect();
            xs.extend([
                min,
                max,
                -0.0,
                0.0,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ]);
            xs.extend((0..k).map(|i| min + i as f64 / scale));
            for x in xs {
                let (i, f) = locate(x, min, scale, span, last);
                let (fi, ff) = locate_f(x, min, scale, span, last as f64);
                assert_eq!((i as f64).to_bits(), fi.to_bits(), "{x}");
                assert_eq!(f.to_bits(), ff.to_bits(), "{x}");
            }
        }
    }

    #[test]
    fn dot4_equals_firing_dot() {
        let g = grid();
        let w: Vec<f64> = (0..g.rule_count())
            .map(|i| (i as f64 * 0.37).sin())
            .collect();
        for x in [
            [3.3, 0.2, 2.9, -7.0],
            [0.0, -1.0, 3.0, 5.0],
            [10.0, 1.0, 1.5, 0.0],
            [f64::NAN, 0.5, 9.0, -2.5],
        ] {
            let a = g.fire(&x).dot(&w);
            let b = g.dot4(&w, &x);
            assert!((a - b).abs() < 1e-12, "{a} {b}");
        }
    }

    #[test]
    fn dot4_specialisations_match_the_generic_path_bit_for_bit() {
        let mut r = crate::rng::rng_from_seed(5);
        for k in [5u32, 7] {
            let ranges = [(0.0, 70.7), (-50.0, 50.0), (-3.2, 3.2), (0.0, 1.0)];
            let g = Grid::uniform(&ranges, k).expect("grid");
            assert_eq!(g.kernel.uniform_k, k);
            let wf: Vec<f64> = (0..g.rule_count())
                .map(|_| crate::rng::uniform(&mut r, -1.0, 1.0))
                .collect();
            let wu: Vec<u8> = (0..g.rule_count())
                .map(|_| 1 + crate::rng::below(&mut r, 3) as u8)
                .collect();
            for t in 0..2000 {
                let mut x = [0.0; 4];
                for (j, v) in x.iter_mut().enumerate() {
                    let (lo, hi) = ranges[j];
                    *v = crate::rng::uniform(&mut r, lo - 5.0, hi + 5.0);
                }
                if t % 97 == 0 {
                    x[t % 4] = f64::NAN;
                }
                let a = g.dot4(&wf, &x);
                let b = dot4_any(&g.kernel, &wf, &x);
                assert_eq!(a.to_bits(), b.to_bits(), "K={k} x={x:?}");
                let a = g.dot4(&wu, &x);
                let b = dot4_any(&g.kernel, &wu, &x);
                assert_eq!(a.to_bits(), b.to_bits(), "K={k} x={x:?}");
            }
        }
        // Mixed triangle counts take the generic path and still equal `fire`.
        let parts = [(0.0, 1.0, 3), (0.0, 2.0, 5), (-1.0, 1.0, 4), (0.0, 9.0, 2)]
            .map(|(lo, hi, k)| Partition::new(lo, hi, k).expect("partition"));
        let g = Grid::new(parts.to_vec()).expect("grid");
        assert_eq!(g.kernel.uniform_k, 0);
        let w: Vec<f64> = (0..g.rule_count()).map(|i| i as f64 * 0.5).collect();
        let x = [0.3, 1.7, -0.2, 4.0];
        assert!((g.dot4(&w, &x) - g.fire(&x).dot(&w)).abs() < 1e-12);
    }

    #[test]
    fn sparse_equals_dense() {
        let g = grid();
        let w: Vec<f64> = (0..g.rule_count())
            .map(|i| (i as f64 * 0.37).sin())
            .collect();
        let x = [3.3, 0.2, 2.9, -7.0];
        let dense = g.dense_strengths(&x);
        let (u, _) = g.eval(&w, &x);
        let ud: f64 = dense.iter().zip(&w).map(|(a, b)| a * b).sum();
        assert!((u - ud).abs() < 1e-12);
    }
}
