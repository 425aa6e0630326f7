//! Non-dominated sorting and crowding distance against brute-force references, on random
//! sets full of ties and duplicates.

// Tests may unwrap: a panic is a failure, with its message.
#![allow(clippy::unwrap_used)]

use feint::moo::crowding::{crowding_distance_into, CrowdingScratch};
use feint::moo::{
    crowding_distance, dominates, non_dominated_brute_force, non_dominated_sort, Sorter,
};
use proptest::prelude::*;

/// Fronts by peeling: front k is the non-dominated subset of what fronts 0..k left.
fn peel(points: &[Vec<f64>]) -> Vec<Vec<usize>> {
    let mut left: Vec<usize> = (0..points.len()).collect();
    let mut fronts = Vec::new();
    while !left.is_empty() {
        let sub: Vec<&Vec<f64>> = left.iter().map(|&i| &points[i]).collect();
        let nd: Vec<usize> = non_dominated_brute_force(&sub)
            .into_iter()
            .map(|k| left[k])
            .collect();
        left.retain(|i| !nd.contains(i));
        fronts.push(nd);
    }
    fronts
}

fn flat(points: &[Vec<f64>]) -> Vec<f64> {
    points.iter().flatten().copied().collect()
}

/// Points on a coarse grid, so that ties and exact duplicates are common.
fn grid_points(n_obj: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop::collection::vec(prop::collection::vec(0u8..5, n_obj), 0..80).prop_map(|v| {
        v.into_iter()
            .map(|p| p.into_iter().map(f64::from).collect())
            .collect()
    })
}

proptest! {
    #[test]
    fn two_objective_sweep_and_deb_agree_with_brute_force(points in grid_points(2)) {
        let reference = peel(&points);
        let mut s = Sorter::new();
        prop_assert_eq!(s.sort_2d(&flat(&points)).to_vecs(), reference.clone());
        prop_assert_eq!(s.sort_ens(&flat(&points), 2).to_vecs(), reference.clone());
        prop_assert_eq!(s.sort_deb(&flat(&points), 2).to_vecs(), reference);
    }

    #[test]
    fn deb_agrees_with_brute_force_in_three_and_four_objectives(p3 in grid_points(3), p4 in grid_points(4)) {
        prop_assert_eq!(non_dominated_sort(&flat(&p3), 3).to_vecs(), peel(&p3));
        prop_assert_eq!(non_dominated_sort(&flat(&p4), 4).to_vecs(), peel(&p4));
        let mut s = Sorter::new();
        prop_assert_eq!(s.sort_deb(&flat(&p3), 3).to_vecs(), peel(&p3));
        prop_assert_eq!(s.sort_ens(&flat(&p4), 4).to_vecs(), peel(&p4));
        prop_assert_eq!(s.sort_ens(&flat(&p3), 3).to_vecs(), peel(&p3));
    }

    #[test]
    fn sweep_agrees_with_deb_on_continuous_values(points in prop::collection::vec(prop::collection::vec(-1.0f64..1.0, 2), 0..200)) {
        let mut s = Sorter::new();
        let a = s.sort_2d(&flat(&points)).clone();
        let b = s.sort_deb(&flat(&points), 2).clone();
        prop_assert_eq!(a, b);
    }

    #[test]
    fn no_member_of_a_front_dominates_another_and_ranks_are_consistent(points in grid_points(3)) {
        let fronts = non_dominated_sort(&flat(&points), 3);
        for (k, front) in fronts.iter().enumerate() {
            for &i in front {
                prop_assert_eq!(fronts.ranks()[i as usize], k as u32);
                for &j in front {
                    prop_assert!(!dominates(&points[i as usize], &points[j as usize]));
                }
                // Every member of a later front is dominated by some member of the previous one.
                if k > 0 {
                    prop_assert!(fronts.front(k - 1).iter().any(|&q| dominates(&points[q as usize], &points[i as usize])));
                }
            }
        }
        prop_assert_eq!(fronts.iter().map(<[u32]>::len).sum::<usize>(), points.len());
    }

    #[test]
    fn crowding_is_never_nan_with_duplicates_and_infinities(
        points in prop::collection::vec(prop::collection::vec(prop_oneof![
            4 => (0u8..4).prop_map(f64::from),
            1 => Just(f64::INFINITY),
            1 => Just(f64::NEG_INFINITY),
            1 => Just(-0.0),
        ], 1..4usize), 0..30)
    ) {
        // Rows of mixed length are cut to the shortest, so all have n_obj values.
        let n_obj = points.iter().map(Vec::len).min().unwrap_or(1);
        let rows: Vec<Vec<f64>> = points.iter().map(|p| p[..n_obj].to_vec()).collect();
        let d = crowding_distance(&rows);
        prop_assert_eq!(d.len(), rows.len());
        for (i, &v) in d.iter().enumerate() {
            prop_assert!(!v.is_nan() && v >= 0.0, "point {} has crowding {}", i, v);
        }
        if rows.len() <= 2 {
            prop_assert!(d.iter().all(|v| v.is_infinite()));
        }
        // A later copy of an identical vector gets 0 when the front has more than two members.
        if rows.len() > 2 {
            for i in 0..rows.len() {
                if (0..i).any(|j| rows[j] == rows[i]) {
                    prop_assert_eq!(d[i], 0.0);
                }
            }
        }
    }
}

#[test]
fn hand_made_fronts() {
    let pts = [1.0, 2.0, 2.0, 1.0, 2.0, 2.0, 1.0, 2.0, 3.0, 3.0];
    assert_eq!(
        non_dominated_sort(&pts, 2).to_vecs(),
        vec![vec![0, 1, 3], vec![2], vec![4]]
    );
    assert_eq!(
        Sorter::new().sort_deb(&pts, 2).to_vecs(),
        vec![vec![0, 1, 3], vec![2], vec![4]]
    );
    // -0.0 and 0.0 are the same value.
    let z = [0.0, 1.0, -0.0, 1.0, 0.0, 0.5];
    assert_eq!(
        non_dominated_sort(&z, 2).to_vecs(),
        vec![vec![2], vec![0, 1]]
    );
    assert_eq!(
        Sorter::new().sort_deb(&z, 2).to_vecs(),
        vec![vec![2], vec![0, 1]]
    );
    assert!(non_dominated_sort(&[], 2).is_empty());
}

#[test]
fn crowding_hand_cases() {
    // Evenly spaced on a line: interior points get 2 * (2 / 4) = 1 (two objectives).
    let line: Vec<Vec<f64>> = (0..5).map(|i| vec![i as f64, 4.0 - i as f64]).collect();
    assert_eq!(
        crowding_distance(&line),
        vec![f64::INFINITY, 1.0, 1.0, 1.0, f64::INFINITY]
    );
    // Two members: both infinite.
    assert_eq!(
        crowding_distance(&[vec![0.0, 1.0], vec![1.0, 0.0]]),
        vec![f64::INFINITY; 2]
    );
    // All identical: the first copy is the representative.
    assert_eq!(
        crowding_distance(&vec![vec![1.0, 1.0]; 4]),
        vec![f64::INFINITY, 0.0, 0.0, 0.0]
    );
    // Duplicates of an interior point: the copy gets 0, the representative its distance.
    let d = crowding_distance(&[
        vec![0.0, 2.0],
        vec![1.0, 1.0],
        vec![1.0, 1.0],
        vec![2.0, 0.0],
    ]);
    assert_eq!(d, vec![f64::INFINITY, 2.0, 0.0, f64::INFINITY]);
    // Zero range in one objective contributes nothing (and no NaN).
    let flat_obj: Vec<Vec<f64>> = (0..4).map(|i| vec![i as f64, 5.0]).collect();
    assert_eq!(
        crowding_distance(&flat_obj),
        vec![f64::INFINITY, 2.0 / 3.0, 2.0 / 3.0, f64::INFINITY]
    );
    // An infinite objective value: the boundary is infinite, the rest finite, nothing NaN.
    let inf = crowding_distance(&[
        vec![0.0, f64::INFINITY],
        vec![1.0, 1.0],
        vec![2.0, 0.5],
        vec![3.0, 0.0],
    ]);
    assert!(inf.iter().all(|v| !v.is_nan()), "{inf:?}");
    assert_eq!(inf[0], f64::INFINITY);
    assert_eq!(inf[3], f64::INFINITY);
    // Through the index interface, on a subset of rows.
    let rows = [9.0, 9.0, 0.0, 2.0, 9.0, 9.0, 1.0, 1.0, 2.0, 0.0];
    let mut out = vec![0.0; 3];
    crowding_distance_into(
        &rows,
        2,
        &[1, 3, 4],
        &mut out,
        &mut CrowdingScratch::default(),
    );
    assert_eq!(out, vec![f64::INFINITY, 2.0, f64::INFINITY]);
}
