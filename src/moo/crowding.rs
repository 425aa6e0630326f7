//! Crowding distance (Deb et al. 2002, section III-B), made total: never NaN.
//!
//! Rules, for the members of one front:
//! - a front of at most two members: every member gets `+inf`;
//! - identical objective vectors count once: the lowest-index copy is the representative
//!   and gets the distance, the other copies get `0` (so survival drops copies first);
//! - if at most two distinct points remain, the representatives get `+inf`;
//! - per objective with a positive range, the two extreme representatives get `+inf` and
//!   every other one adds `(next - previous) / range`; an objective whose range is zero
//!   adds nothing; a contribution that would be NaN (infinite objective values) adds `0`.

use crate::moo::sort::cmp_obj;

/// Reusable buffers for [`crowding_distance_into`].
#[derive(Clone, Debug, Default)]
pub struct CrowdingScratch {
    pos: Vec<u32>,
    reps: Vec<u32>,
}

/// The crowding distance of each of `members` (indices of rows of `objectives`, row-major
/// with `n_obj` per row), written to `out[k]` for `members[k]`.
pub fn crowding_distance_into(
    objectives: &[f64],
    n_obj: usize,
    members: &[u32],
    out: &mut [f64],
    scratch: &mut CrowdingScratch,
) {
    let k = members.len();
    debug_assert_eq!(out.len(), k);
    if k <= 2 {
        out.fill(f64::INFINITY);
        return;
    }
    let row = |p: u32| {
        let i = members[p as usize] as usize;
        &objectives[i * n_obj..(i + 1) * n_obj]
    };
    // Lexicographic order groups identical vectors; ties go to the lower member index.
    let pos = &mut scratch.pos;
    pos.clear();
    pos.extend(0..k as u32);
    pos.sort_unstable_by(|&a, &b| {
        let (ra, rb) = (row(a), row(b));
        ra.iter()
            .zip(rb)
            .map(|(&x, &y)| cmp_obj(x, y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(members[a as usize].cmp(&members[b as usize]))
    });
    out.fill(0.0);
    let reps = &mut scratch.reps;
    reps.clear();
    for &p in pos.iter() {
        match reps.last() {
            Some(&q) if row(q) == row(p) => {}
            _ => reps.push(p),
        }
    }
    if reps.len() <= 2 {
        for &p in reps.iter() {
            out[p as usize] = f64::INFINITY;
        }
        return;
    }
    let u = reps.len();
    for m in 0..n_obj {
        // Stable, so ties in objective m keep the lexicographic order.
        reps.sort_by(|&a, &b| cmp_obj(row(a)[m], row(b)[m]));
        let lo = row(reps[0])[m];
        let hi = row(reps[u - 1])[m];
        let range = hi - lo;
        if range.is_nan() || range <= 0.0 {
            continue;
        }
        out[reps[0] as usize] = f64::INFINITY;
        out[reps[u - 1] as usize] = f64::INFINITY;
        for w in 1..u - 1 {
            let c = (row(reps[w + 1])[m] - row(reps[w - 1])[m]) / range;
            if !c.is_nan() {
                out[reps[w] as usize] += c;
            }
        }
    }
}

/// The crowding distance of every point of one front.
///
/// # Example
/// ```
/// use feint::moo::crowding_distance;
/// let d = crowding_distance(&[vec![0.0, 2.0], vec![1.0, 1.0], vec![2.0, 0.0]]);
/// assert_eq!(d, vec![f64::INFINITY, 2.0, f64::INFINITY]);
/// ```
pub fn crowding_distance<P: AsRef<[f64]>>(front: &[P]) -> Vec<f64> {
    let n_obj = front.first().map_or(0, |p| p.as_ref().len());
    let flat: Vec<f64> = front
        .iter()
        .flat_map(|p| p.as_ref().iter().copied())
        .collect();
    let members: Vec<u32> = (0..front.len() as u32).collect();
    let mut out = vec![0.0; front.len()];
    crowding_distance_into(
        &flat,
        n_obj,
        &members,
        &mut out,
        &mut CrowdingScratch::default(),
    );
    out
}
