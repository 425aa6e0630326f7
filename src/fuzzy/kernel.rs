//! The hot path of every game: `u = sum_l Phi_l w_l` over a 4-input grid without building
//! a [`Firing`](super::Firing), for one evaluation ([`Grid::dot4`](super::Grid::dot4)(super::Grid::dot4)) or
//! several at once ([`Grid::dot4_lanes`](super::Grid::dot4_lanes)(super::Grid::dot4_lanes)), every path running the
//! same operations in the same order.

use super::partition::{locate, locate_f, Partition};

/// The 4-input hot path's view of a grid: no vectors to chase or bounds to check, and
/// `k - 1` and `k - 2` precomputed; it locates inputs with the same [`locate`] as
/// [`Partition`], so the results are the same bits.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Kernel4 {
    pub(super) ready: bool,
    min: [f64; 4],
    scale: [f64; 4],
    span: [f64; 4],
    last: [u32; 4],
    stride: [u32; 4],
    /// `K` when all four inputs have `K` triangles (the LLP's 5, the HLP's 7), else 0.
    pub(super) uniform_k: u32,
}

impl Kernel4 {
    pub(super) fn of(inputs: &[Partition], strides: &[u32]) -> Kernel4 {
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

/// A rule consequent [`Grid::dot4`](super::Grid::dot4) can read: `f64` (the LLPs) or a `u8` gene (the HLP).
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
/// `r = 8a + 4b + 2c + d`. Every path of [`Grid::dot4`](super::Grid::dot4) and [`Grid::dot4_lanes`](super::Grid::dot4_lanes) runs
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

/// [`Grid::dot4`](super::Grid::dot4) with `K` triangles on every input (the LLP's 5, the HLP's 7) for `L`
/// lanes: lane `l` reads the consequents at `w[offset[l]..]`. The strides are constants;
/// every read index is clamped into `w` (a no-op for valid offsets, which the caller
/// checks), which lets the compiler drop the bounds checks and gather the 16 reads of
/// all lanes with vector loads.
#[inline(always)]
pub(super) fn dot4_k<T: Consequent, const K: u32, const L: usize>(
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

/// The weighted mean of eq. 2–3 for one evaluation (the scalar path of [`Grid::dot4`](super::Grid::dot4)):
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

/// [`Grid::dot4`](super::Grid::dot4) with `K` triangles on every input, one evaluation: the 16 reads come
/// from one bounds-checked window of `K^3 + K^2 + K + 1` consequents.
#[inline(always)]
pub(super) fn dot4_k1<T: Consequent, const K: u32>(k: &Kernel4, w: &[T], x: &[f64; 4]) -> f64 {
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

/// [`Grid::dot4`](super::Grid::dot4) for any four partitions.
#[inline(always)]
pub(super) fn dot4_any<T: Consequent>(k: &Kernel4, w: &[T], x: &[f64; 4]) -> f64 {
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
