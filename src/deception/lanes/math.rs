//! `libm`'s `atan2` and `sincos` for `L` arguments at once, bit for bit.
//!
//! The deception game calls `atan2` three times and `sincos` twice per step, and libm's
//! versions branch on the argument, so they cannot run on several games' arguments in one
//! vector instruction. These are the same operations in the same order, with every branch
//! the game's arguments take computed for all lanes and the right one selected per lane,
//! so the compiler can vectorise the loop over lanes (see `deception::lanes`). Arguments
//! on libm's other paths (zeros, `x == 1`, huge or tiny ratios, infinities, NaN, the
//! narrow bands near multiples of pi/2 where libm switches to its "medium" reduction,
//! `|x| > 5 pi / 4`) are rare in a game; their lanes are recomputed by libm itself. The
//! constants are libm 0.2's (fdlibm's), copied digit for digit.
//!
//! Every result equals libm's bit for bit: the tests compare millions of arguments, the
//! bands and the special values.

// The constants keep libm's digits so they can be checked against its source line by
// line; each rounds to the same `f64` as libm's.
#![allow(clippy::excessive_precision, clippy::approx_constant)]

use std::f64::consts::PI;

const ATANHI: [f64; 4] = [
    4.63647609000806093515e-01,
    7.85398163397448278999e-01,
    9.82793723247329054082e-01,
    1.57079632679489655800e+00,
];
const ATANLO: [f64; 4] = [
    2.26987774529616870924e-17,
    3.06161699786838301793e-17,
    1.39033110312309984516e-17,
    6.12323399573676603587e-17,
];
const AT: [f64; 11] = [
    3.33333333333329318027e-01,
    -1.99999999998764832476e-01,
    1.42857142725034663711e-01,
    -1.11111104054623557880e-01,
    9.09088713343650656196e-02,
    -7.69187620504482999495e-02,
    6.66107313738753120669e-02,
    -5.83357013379057348645e-02,
    4.97687799461593236017e-02,
    -3.65315727442169155270e-02,
    1.62858201153657823623e-02,
];
const PI_LO: f64 = 1.2246467991473531772E-16;

const S1: f64 = -1.66666666666666324348e-01;
const S2: f64 = 8.33333333332248946124e-03;
const S3: f64 = -1.98412698298579493134e-04;
const S4: f64 = 2.75573137070700676789e-06;
const S5: f64 = -2.50507602534068634195e-08;
const S6: f64 = 1.58969099521155010221e-10;
const C1: f64 = 4.16666666666666019037e-02;
const C2: f64 = -1.38888888888741095749e-03;
const C3: f64 = 2.48015872894767294178e-05;
const C4: f64 = -2.75573143513906633035e-07;
const C5: f64 = 2.08757232129817482790e-09;
const C6: f64 = -1.13596475577881948265e-11;
const PIO2_1: f64 = 1.57079632673412561417e+00;
const PIO2_1T: f64 = 6.07710050650619224932e-11;

#[inline(always)]
fn high(x: f64) -> u32 {
    (x.to_bits() >> 32) as u32
}

/// `if c { a } else { b }`, which the compiler turns into a select (a blend) in a loop.
#[inline(always)]
fn sel(c: bool, a: f64, b: f64) -> f64 {
    if c {
        a
    } else {
        b
    }
}

/// libm's `atan2(y, x)` on its common path, and whether that path is libm's for these
/// arguments (when it is not, the value is meaningless). Written without branches or
/// short-circuits (`&`, `|` on `bool`, [`sel`]) so a loop over lanes vectorises.
#[inline(always)]
fn atan2_common(y: f64, x: f64) -> (f64, bool) {
    let (hx, lx) = (high(x), x.to_bits() as u32);
    let (hy, ly) = (high(y), y.to_bits() as u32);
    let (ix, iy) = (hx & 0x7fff_ffff, hy & 0x7fff_ffff);
    let (y_neg, x_neg) = (hy >> 31 != 0, hx >> 31 != 0);
    // libm's early exits, in its order: NaN, x == 1, y == 0, x == 0, x infinite,
    // |y/x| > 2^64 or y infinite, and |y/x| < 2^-64 with x < 0.
    let common = (ix < 0x7ff0_0000)
        & (iy < 0x7ff0_0000)
        & ((hx.wrapping_sub(0x3ff0_0000) | lx) != 0)
        & ((iy | ly) != 0)
        & ((ix | lx) != 0)
        & (ix.wrapping_add(64 << 20) >= iy)
        & !(x_neg & (iy.wrapping_add(64 << 20) < ix));
    // atan(|y/x|): libm's reduction to one of five intervals, as selects.
    let t = (y / x).abs();
    let it = high(t);
    let (c0, c1, c2, c3) = (
        it < 0x3fdc_0000,
        it < 0x3fe6_0000,
        it < 0x3ff3_0000,
        it < 0x4003_8000,
    );
    let num = sel(
        c0,
        t,
        sel(c1, 2. * t - 1., sel(c2, t - 1., sel(c3, t - 1.5, -1.))),
    );
    let den = sel(
        c0,
        1.0,
        sel(c1, 2. + t, sel(c2, t + 1., sel(c3, 1. + 1.5 * t, t))),
    );
    let hi = sel(
        c1,
        ATANHI[0],
        sel(c2, ATANHI[1], sel(c3, ATANHI[2], ATANHI[3])),
    );
    let lo = sel(
        c1,
        ATANLO[0],
        sel(c2, ATANLO[1], sel(c3, ATANLO[2], ATANLO[3])),
    );
    let common = common & (it < 0x4410_0000);
    let xr = num / den;
    let z = xr * xr;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    let reduced = hi - (xr * (s1 + s2) - lo - xr);
    let direct = xr - xr * (s1 + s2);
    let a = sel(c0, sel(it < 0x3e40_0000, t, direct), reduced);
    // The quadrant.
    let r = sel(
        x_neg,
        sel(y_neg, (a - PI_LO) - PI, PI - (a - PI_LO)),
        sel(y_neg, -a, a),
    );
    (r, common)
}

/// `libm::atan2(y[l], x[l])` for every lane.
#[inline(always)]
pub fn atan2<const L: usize>(y: &[f64; L], x: &[f64; L]) -> [f64; L] {
    let mut out = [0.0; L];
    let mut ok = [false; L];
    for l in 0..L {
        (out[l], ok[l]) = atan2_common(y[l], x[l]);
    }
    for l in 0..L {
        if !ok[l] {
            out[l] = libm::atan2(y[l], x[l]);
        }
    }
    out
}

/// libm's `sincos(x)` on its common paths (`|x| <= 5 pi / 4` outside the bands near
/// pi/2 and pi), and whether they are libm's for this argument. Branch-free like
/// [`atan2_common`].
#[inline(always)]
fn sincos_common(x: f64) -> (f64, f64, bool) {
    let hx = high(x);
    let ix = hx & 0x7fff_ffff;
    let sign = hx >> 31 != 0;
    let tiny = ix < 0x3e46_a09e;
    let direct = ix <= 0x3fe9_21fb;
    let common = direct | ((ix <= 0x400f_6a7a) & ((ix & 0xfffff) != 0x921fb));
    // rem_pio2's reduction by n = 0, +-1 or +-2 quarter turns.
    let quarter = !direct & (ix <= 0x4002_d97c);
    let nf = sel(direct, 0.0, sel(quarter, 1.0, 2.0));
    let nf = sel(sign, -nf, nf);
    let zr = x - nf * PIO2_1;
    let y0 = zr - nf * PIO2_1T;
    let y1 = (zr - y0) - nf * PIO2_1T;
    // k_sin (iy = 0 for the unreduced argument, as libm calls it, else 1) and k_cos.
    let z = y0 * y0;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * y0;
    let s = sel(
        direct,
        y0 + v * (S1 + z * r),
        y0 - ((z * (0.5 * y1 - v * r) - y1) - v * S1),
    );
    let rc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let wc = 1.0 - hz;
    let c = wc + (((1.0 - wc) - hz) + (z * rc - y0 * y1));
    // The quadrant n & 3: 0 (s, c), 1 (c, -s), 2 and -2 (-s, -c), -1 (-c, s).
    let odd = !direct & quarter;
    let half = !direct & !quarter;
    let (sn, cn) = (
        sel(odd, sel(sign, -c, c), sel(half, -s, s)),
        sel(odd, sel(sign, s, -s), sel(half, -c, c)),
    );
    (sel(tiny, x, sn), sel(tiny, 1.0, cn), common)
}

/// `libm::sincos(x[l])` for every lane: `(sin, cos)`.
#[inline(always)]
pub fn sincos<const L: usize>(x: &[f64; L]) -> ([f64; L], [f64; L]) {
    let mut s = [0.0; L];
    let mut c = [0.0; L];
    let mut ok = [false; L];
    for l in 0..L {
        (s[l], c[l], ok[l]) = sincos_common(x[l]);
    }
    for l in 0..L {
        if !ok[l] {
            (s[l], c[l]) = libm::sincos(x[l]);
        }
    }
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{rng_from_seed, uniform};

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// Compares every argument with libm and returns how many took the common path.
    fn check_atan2(ys: &[f64], xs: &[f64]) -> usize {
        let common = ys
            .iter()
            .zip(xs)
            .filter(|(&y, &x)| atan2_common(y, x).1)
            .count();
        for (yc, xc) in ys.chunks_exact(8).zip(xs.chunks_exact(8)) {
            let y: [f64; 8] = yc.try_into().unwrap();
            let x: [f64; 8] = xc.try_into().unwrap();
            let r = atan2(&y, &x);
            for l in 0..8 {
                let e = libm::atan2(y[l], x[l]);
                assert!(
                    same(r[l], e),
                    "atan2({:e}, {:e}) = {:e}, libm {:e}",
                    y[l],
                    x[l],
                    r[l],
                    e
                );
            }
        }
        common
    }

    fn check_sincos(xs: &[f64]) -> usize {
        let common = xs.iter().filter(|&&x| sincos_common(x).2).count();
        for xc in xs.chunks_exact(8) {
            let x: [f64; 8] = xc.try_into().unwrap();
            let (s, c) = sincos(&x);
            for l in 0..8 {
                let (es, ec) = libm::sincos(x[l]);
                assert!(
                    same(s[l], es) && same(c[l], ec),
                    "sincos({:e}) = ({:e}, {:e}), libm ({es:e}, {ec:e})",
                    x[l],
                    s[l],
                    c[l]
                );
            }
        }
        common
    }

    /// Field-sized offsets (the game's arguments), wide magnitudes, and every special
    /// value libm branches on, mixed into the same lane groups.
    #[test]
    fn atan2_is_libms_bit_for_bit() {
        let mut r = rng_from_seed(11);
        let n = 400_000;
        let mut ys = Vec::with_capacity(n);
        let mut xs = Vec::with_capacity(n);
        for k in 0..n {
            let (y, x) = match k % 4 {
                0 | 1 => (uniform(&mut r, -50.0, 50.0), uniform(&mut r, -50.0, 50.0)),
                2 => {
                    let e1 = uniform(&mut r, -80.0, 80.0);
                    let e2 = uniform(&mut r, -80.0, 80.0);
                    (
                        uniform(&mut r, -1.0, 1.0) * 2f64.powf(e1),
                        uniform(&mut r, -1.0, 1.0) * 2f64.powf(e2),
                    )
                }
                _ => {
                    // Ratios near libm's interval edges 7/16, 11/16, 19/16, 39/16.
                    let edge = [0.4375, 0.6875, 1.1875, 2.4375][k / 4 % 4];
                    let x = uniform(&mut r, -50.0, 50.0);
                    let t = edge * (1.0 + uniform(&mut r, -1e-12, 1e-12));
                    (x * t, x)
                }
            };
            ys.push(y);
            xs.push(x);
        }
        // All but libm's rare cases take the vector path: a quarter of these arguments have
        // magnitudes up to 2^80 apart, of which some are beyond libm's 2^64 ratio.
        let common = check_atan2(&ys, &xs);
        assert!(common as f64 > 0.9 * n as f64, "{common} of {n}");
        let field = (0..n)
            .filter(|k| k % 4 < 2)
            .filter(|&k| atan2_common(ys[k], xs[k]).1);
        assert_eq!(
            field.count(),
            n / 2,
            "every field-sized argument takes the vector path"
        );
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            1e-300,
            -1e-300,
            5e-324,
            1e300,
            2f64.powi(64),
            2f64.powi(-64),
            3.0,
            25.0,
            -25.0,
        ];
        let (mut ys, mut xs) = (Vec::new(), Vec::new());
        for &a in &special {
            for &b in &special {
                ys.push(a);
                xs.push(b);
            }
        }
        check_atan2(&ys, &xs);
    }

    /// Headings over the whole circle and beyond 5 pi / 4, with the bands near pi/4,
    /// pi/2, 3 pi / 4 and pi where libm changes path, and tiny arguments.
    #[test]
    fn sincos_is_libms_bit_for_bit() {
        let mut r = rng_from_seed(12);
        let mut xs = Vec::new();
        for k in 0..400_000 {
            xs.push(match k % 4 {
                0 | 1 => uniform(&mut r, -PI, PI),
                2 => uniform(&mut r, -10.0, 10.0),
                _ => {
                    let edge = [PI / 4.0, PI / 2.0, 3.0 * PI / 4.0, PI, 5.0 * PI / 4.0][k / 4 % 5];
                    let s = if k % 8 < 4 { 1.0 } else { -1.0 };
                    s * edge * (1.0 + uniform(&mut r, -1e-5, 1e-5))
                }
            });
        }
        for e in [-40, -30, -28, -27, -26, -20, -1] {
            for m in [1.0, 1.3, -1.0, -1.4] {
                xs.push(m * 2f64.powi(e));
            }
        }
        xs.extend([
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            1e300,
            5e-324,
            PI,
            -PI,
        ]);
        while xs.len() % 8 != 0 {
            xs.push(0.5);
        }
        // Headings take the vector path except in libm's narrow bands and beyond 5 pi / 4.
        let common = check_sincos(&xs);
        assert!(
            common as f64 > 0.7 * xs.len() as f64,
            "{common} of {}",
            xs.len()
        );
    }
}
