//! One input's strong triangular partition and where an input falls in it: the one place
//! the locating arithmetic lives, so every evaluation path gives the same bits.

use serde::{Deserialize, Serialize};

/// The left active triangle `i` of a partition starting at `min` with `span = k - 1`
/// intervals of width `1 / scale`, and the membership `frac` of triangle `i + 1`
/// (`last = k - 2`): the one place this arithmetic lives, so every evaluation path gives
/// the same bits.
#[inline(always)]
pub(super) fn locate(x: f64, min: f64, scale: f64, span: f64, last: u32) -> (u32, f64) {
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
pub(super) fn locate_f(x: f64, min: f64, scale: f64, span: f64, last: f64) -> (f64, f64) {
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
    pub(super) fn locate_scaled(&self, x: f64, scale: f64) -> (u32, f64) {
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
