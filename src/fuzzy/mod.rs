//! Zero-order Takagi–Sugeno inference over triangular strong partitions (docs/MODEL.md, "Fuzzy inference").
//!
//! A [`Grid`] is the full rule grid over `n` inputs with `K` triangles each. Evaluation
//! is sparse: with a strong partition at most two triangles of each input are non-zero, so
//! at most `2^n` rules fire; [`Grid::fire`] touches exactly those and returns their indices
//! and normalised strengths (eq. 3) in a [`Firing`], which learning and drawing reuse.
//!
//! Rule index layout: the first input varies slowest,
//! `rule = sum_j i_j * K^(n-1-j)`, where `i_j` is the triangle index of input `j`.
//!
//! ## Code map
//! - `partition.rs`: one input's triangles ([`Partition`]);
//! - `grid.rs`: the rule grid and its firing ([`Grid`], [`Firing`]);
//! - `kernel.rs`: the 4-input hot path, `dot4`, and `dot4_lanes` for the 8-games-at-once
//!   engine, which sums in the same order and so gives the same bits.

mod grid;
mod kernel;
mod partition;

pub use grid::{ConstGrid4, Firing, Grid, MAX_FIRING, MAX_INPUTS};
pub use kernel::Consequent;
pub use partition::Partition;

#[cfg(test)]
use kernel::dot4_any;
#[cfg(test)]
use partition::{locate, locate_f};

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
