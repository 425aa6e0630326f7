//! Hypervolume: hand-computed cases, monotonicity, and exact 3D against a brute-force
//! grid count and a Monte-Carlo estimate.

// Tests may unwrap: a panic is a failure, with its message.
#![allow(clippy::unwrap_used)]

use feint::deception::problem::deception_hypervolume;
use feint::moo::{hypervolume, normalised_hypervolume};
use feint::rng::{rng_from_seed, uniform01};
use proptest::prelude::*;

#[test]
fn two_dimensional_hand_cases() {
    let r = [4.0, 4.0];
    assert_eq!(hypervolume::<[f64; 2]>(&[], &r).unwrap(), 0.0);
    assert_eq!(hypervolume(&[[1.0, 1.0]], &r).unwrap(), 9.0);
    // Staircase (1,3), (2,2), (3,1): 3 + 2 + 1 = 6 unit cells.
    assert_eq!(
        hypervolume(&[[1.0, 3.0], [2.0, 2.0], [3.0, 1.0]], &r).unwrap(),
        6.0
    );
    // A dominated point and a duplicate add nothing.
    assert_eq!(
        hypervolume(
            &[[1.0, 3.0], [2.0, 2.0], [3.0, 1.0], [3.0, 3.0], [2.0, 2.0]],
            &r
        )
        .unwrap(),
        6.0
    );
    // Points not strictly better than the reference in every objective add nothing.
    assert_eq!(
        hypervolume(&[[4.0, 0.0], [0.0, 4.0], [5.0, 1.0], [f64::NAN, 1.0]], &r).unwrap(),
        0.0
    );
    // Negative coordinates are fine.
    assert_eq!(hypervolume(&[[-1.0, 0.0]], &[1.0, 1.0]).unwrap(), 2.0);
}

#[test]
fn three_dimensional_hand_cases() {
    let r = [2.0, 2.0, 2.0];
    assert_eq!(hypervolume(&[[0.0, 0.0, 0.0]], &r).unwrap(), 8.0);
    // Three unit-offset points: union of three 2x2x1 slabs overlapping pairwise in 1x1x... :
    // (0,1,1), (1,0,1), (1,1,0) each dominate a 2x1x1 box; pairwise overlaps are unit
    // cubes at (1,1,1); the triple overlap is that same cube: 3*2 - 3*1 + 1 = 4.
    assert_eq!(
        hypervolume(&[[0.0, 1.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1.0, 0.0]], &r).unwrap(),
        4.0
    );
    // Adding a dominated point changes nothing; adding the origin fills the box.
    assert_eq!(
        hypervolume(
            &[
                [0.0, 1.0, 1.0],
                [1.0, 0.0, 1.0],
                [1.0, 1.0, 0.0],
                [1.0, 1.0, 1.0]
            ],
            &r
        )
        .unwrap(),
        4.0
    );
    assert_eq!(
        hypervolume(&[[0.0, 1.0, 1.0], [0.0, 0.0, 0.0]], &r).unwrap(),
        8.0
    );
}

#[test]
fn four_dimensional_by_inclusion_exclusion() {
    // Two points: HV = V(a) + V(b) - V(max(a, b)).
    let a = [0.0, 1.0, 0.0, 1.0];
    let b = [1.0, 0.0, 1.0, 0.0];
    let r = [2.0; 4];
    let v = |p: &[f64]| p.iter().zip(&r).map(|(x, r)| r - x).product::<f64>();
    let m: Vec<f64> = a.iter().zip(&b).map(|(x, y)| f64::max(*x, *y)).collect();
    assert_eq!(hypervolume(&[a, b], &r).unwrap(), v(&a) + v(&b) - v(&m));
}

#[test]
fn deception_normalisation() {
    // One point (m = 0, f2 = 0.5): the box 40 x 0.5, normalised by 40 * 1.
    assert_eq!(deception_hypervolume(&[[0.0, 0.5]]).unwrap(), 0.5);
    // The penalty (1000, 1000) is outside the reference and adds nothing.
    assert_eq!(deception_hypervolume(&[[1000.0, 1000.0]]).unwrap(), 0.0);
    assert_eq!(
        deception_hypervolume(&[[10.0, 0.5], [20.0, 0.25], [1000.0, 1000.0]]).unwrap(),
        (10.0 * 0.5 + 20.0 * 0.75) / 40.0
    );
    assert_eq!(
        normalised_hypervolume(&[[1.0, 1.0]], &[2.0, 2.0], &[0.0, 0.0]).unwrap(),
        0.25
    );
    assert!(normalised_hypervolume(&[[1.0, 1.0]], &[2.0, 2.0], &[2.0, 0.0]).is_err());
}

#[test]
fn bad_input_is_an_error() {
    assert!(hypervolume(&[vec![1.0, 2.0]], &[3.0, 3.0, 3.0])
        .unwrap_err()
        .contains("point 0 has 2 objectives"));
    assert!(hypervolume::<[f64; 0]>(&[], &[]).is_err());
}

/// Counts unit cells of the grid `0..r` dominated by integer points: the exact volume.
fn grid_count(points: &[[f64; 3]], r: usize) -> f64 {
    let mut n = 0;
    for x in 0..r {
        for y in 0..r {
            for z in 0..r {
                let c = [x as f64, y as f64, z as f64];
                if points.iter().any(|p| p.iter().zip(&c).all(|(a, b)| a <= b)) {
                    n += 1;
                }
            }
        }
    }
    n as f64
}

proptest! {
    #[test]
    fn exact_3d_equals_grid_count(points in prop::collection::vec([0u8..8, 0u8..8, 0u8..8], 0..40)) {
        let pts: Vec<[f64; 3]> = points.iter().map(|p| [p[0] as f64, p[1] as f64, p[2] as f64]).collect();
        // Reference 8: cells 0..8; points with a coordinate 8 would be outside, none are.
        prop_assert_eq!(hypervolume(&pts, &[8.0, 8.0, 8.0]).unwrap(), grid_count(&pts, 8));
    }

    #[test]
    fn exact_2d_equals_grid_count(points in prop::collection::vec([0u8..12, 0u8..12], 0..40)) {
        let pts: Vec<[f64; 2]> = points.iter().map(|p| [p[0] as f64, p[1] as f64]).collect();
        let mut n = 0;
        for x in 0..12 {
            for y in 0..12 {
                if pts.iter().any(|p| p[0] <= x as f64 && p[1] <= y as f64) { n += 1; }
            }
        }
        prop_assert_eq!(hypervolume(&pts, &[12.0, 12.0]).unwrap(), n as f64);
    }

    #[test]
    fn four_dimensional_slicing_equals_grid_count(points in prop::collection::vec([0u8..4, 0u8..4, 0u8..4, 0u8..4], 0..12)) {
        let pts: Vec<[f64; 4]> = points.iter().map(|p| [p[0] as f64, p[1] as f64, p[2] as f64, p[3] as f64]).collect();
        let mut n = 0;
        for c in 0..256u32 {
            let cell = [(c % 4) as f64, (c / 4 % 4) as f64, (c / 16 % 4) as f64, (c / 64) as f64];
            if pts.iter().any(|p| p.iter().zip(&cell).all(|(a, b)| a <= b)) { n += 1; }
        }
        prop_assert_eq!(hypervolume(&pts, &[4.0; 4]).unwrap(), n as f64);
    }

    #[test]
    fn never_decreases_when_a_point_is_added(
        points in prop::collection::vec(prop::collection::vec(-0.5f64..1.5, 3), 0..30),
        extra in prop::collection::vec(-0.5f64..1.5, 3),
    ) {
        for d in [2usize, 3] {
            let r = vec![1.0; d];
            let base: Vec<Vec<f64>> = points.iter().map(|p| p[..d].to_vec()).collect();
            let before = hypervolume(&base, &r).unwrap();
            let mut more = base.clone();
            more.push(extra[..d].to_vec());
            let after = hypervolume(&more, &r).unwrap();
            // A dominated (or outside) point changes nothing, bit for bit; any other point
            // can only add, up to rounding of the different decomposition.
            let e = &extra[..d];
            let useless = !e.iter().zip(&r).all(|(x, r)| x < r) || base.iter().any(|p| p.iter().zip(e).all(|(a, b)| a <= b));
            if useless {
                prop_assert_eq!(after, before, "d {}: dominated point changed the volume", d);
            } else {
                prop_assert!(after >= before - 1e-12 * before, "d {}: {} -> {}", d, before, after);
            }
            // And the order of the points does not matter.
            more.reverse();
            prop_assert!((hypervolume(&more, &r).unwrap() - after).abs() <= 1e-12 * after.max(1.0));
        }
    }
}

#[test]
fn exact_3d_matches_monte_carlo_on_a_sphere_front() {
    // 200 points on the unit sphere's positive octant (the DTLZ2 front), reference 1.1^3.
    let mut rng = rng_from_seed(11);
    let pts: Vec<[f64; 3]> = (0..200)
        .map(|_| {
            let v = [
                uniform01(&mut rng),
                uniform01(&mut rng),
                uniform01(&mut rng),
            ];
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            [v[0] / n, v[1] / n, v[2] / n]
        })
        .collect();
    let exact = hypervolume(&pts, &[1.1; 3]).unwrap();
    let samples = 400_000;
    let mut hits = 0u32;
    for _ in 0..samples {
        let c = [
            1.1 * uniform01(&mut rng),
            1.1 * uniform01(&mut rng),
            1.1 * uniform01(&mut rng),
        ];
        if pts
            .iter()
            .any(|p| p[0] <= c[0] && p[1] <= c[1] && p[2] <= c[2])
        {
            hits += 1;
        }
    }
    let mc = 1.331 * f64::from(hits) / f64::from(samples);
    // Standard error of the estimate: 1.331 * sqrt(p (1 - p) / n), about 0.001.
    assert!(
        (exact - mc).abs() < 0.005,
        "exact {exact}, Monte Carlo {mc}"
    );
    // Below the true front's hypervolume 1.331 - pi/6, and not far from it.
    assert!(
        exact < 1.331 - std::f64::consts::PI / 6.0 && exact > 0.7,
        "{exact}"
    );
}
