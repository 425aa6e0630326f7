//! The one portable, seeded generator of the core (docs/MODEL.md, "Determinism").
//!
//! Every random choice in feint takes a `&mut Rng` that the caller made from a `u64` seed.
//! `Pcg64Mcg` is value-stable across platforms and crate versions of `rand_pcg` 0.10, so a
//! seed gives the same stream natively and in wasm32.
//!
//! Architecture Invariant: no code in the core samples `usize` ranges (its width differs
//! between x86_64 and wasm32, and so would the stream); use the helpers below.

use rand::Rng as _;

/// The generator used everywhere in the core.
pub type Rng = rand_pcg::Pcg64Mcg;

/// A generator from a seed. Seeds are mixed with SplitMix64 so that nearby seeds give
/// unrelated streams.
pub fn rng_from_seed(seed: u64) -> Rng {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    let state = ((z as u128) << 64) | (seed as u128) | 1;
    rand_pcg::Pcg64Mcg::new(state)
}

/// A uniform `f64` in `[0, 1)` from the top 53 bits of one `u64`.
#[inline]
pub fn uniform01(rng: &mut Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A uniform `f64` in `[lo, hi)`.
#[inline]
pub fn uniform(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * uniform01(rng)
}

/// A uniform integer in `0..n` (`n > 0`), by Lemire's multiply-shift on a `u64`; the tiny
/// bias (n / 2^64) is irrelevant here and the result is identical on every platform.
#[inline]
pub fn below(rng: &mut Rng, n: u32) -> u32 {
    debug_assert!(n > 0);
    ((rng.next_u64() as u128 * n as u128) >> 64) as u32
}

/// A standard normal sample by Box–Muller with `libm` (portable, unlike the system libm).
#[inline]
pub fn normal(rng: &mut Rng) -> f64 {
    // 1 - u is in (0, 1], so the logarithm is finite.
    let u1 = 1.0 - uniform01(rng);
    let u2 = uniform01(rng);
    libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(std::f64::consts::TAU * u2)
}

/// A derived seed: the `k`-th independent child of `seed` (for parallel, order-free use).
pub fn child_seed(seed: u64, k: u64) -> u64 {
    let mut r = rng_from_seed(seed ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03));
    r.next_u64()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream() {
        let mut a = rng_from_seed(7);
        let mut b = rng_from_seed(7);
        for _ in 0..100 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        let mut c = rng_from_seed(8);
        assert_ne!(rng_from_seed(7).next_u64(), c.next_u64());
    }

    #[test]
    fn below_stays_in_range_and_covers_it() {
        let mut r = rng_from_seed(1);
        let mut seen = [0u32; 3];
        for _ in 0..3000 {
            let k = below(&mut r, 3);
            assert!(k < 3);
            seen[k as usize] += 1;
        }
        assert!(seen.iter().all(|&s| s > 800), "{seen:?}");
    }

    #[test]
    fn normal_has_unit_moments() {
        let mut r = rng_from_seed(3);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| normal(&mut r)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.02, "var {var}");
    }
}
