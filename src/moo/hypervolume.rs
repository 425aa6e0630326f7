//! Hypervolume: the measure of the objective space dominated by a set of points and
//! bounded by a reference point (minimisation).
//!
//! Exact in any dimension: a sweep for two objectives (`O(n log n)`), the
//! Beume–Fonseca–López-Ibáñez–Paquete–Vahrenhold sweep with a sorted staircase for three
//! (`O(n log n)`), and slicing along the last objective above three (exponential in the
//! dimension; fine for small sets). Points that are not strictly better than the reference
//! in every objective add nothing, and so do NaN coordinates.
//!
//! ## References
//! - N. Beume, C. M. Fonseca, M. López-Ibáñez, L. Paquete, J. Vahrenhold, "On the
//!   complexity of computing the hypervolume indicator", IEEE TEVC 13(5), 2009.

use std::collections::BTreeMap;

/// The hypervolume of `points` with respect to `reference`.
///
/// # Example
/// ```
/// use feint::moo::hypervolume;
/// let hv = hypervolume(&[[1.0, 2.0], [2.0, 1.0]], &[3.0, 3.0]).unwrap();
/// assert_eq!(hv, 3.0);
/// ```
pub fn hypervolume<P: AsRef<[f64]>>(points: &[P], reference: &[f64]) -> Result<f64, String> {
    let d = reference.len();
    if d == 0 {
        return Err("hypervolume: the reference point needs at least one objective".into());
    }
    if let Some(r) = reference.iter().find(|r| r.is_nan()) {
        return Err(format!(
            "hypervolume: the reference point must not be NaN, got {r}"
        ));
    }
    let mut kept: Vec<f64> = Vec::with_capacity(points.len() * d);
    for (i, p) in points.iter().enumerate() {
        let p = p.as_ref();
        if p.len() != d {
            return Err(format!(
                "hypervolume: point {i} has {} objectives, the reference point has {d}",
                p.len()
            ));
        }
        if p.iter().zip(reference).all(|(x, r)| x < r) {
            // Adding 0.0 turns -0.0 into 0.0 (the sweeps key on values).
            kept.extend(p.iter().map(|x| x + 0.0));
        }
    }
    Ok(hv_flat(&kept, reference))
}

/// The hypervolume normalised by the volume of the box between `ideal` and `reference`.
pub fn normalised_hypervolume<P: AsRef<[f64]>>(
    points: &[P],
    reference: &[f64],
    ideal: &[f64],
) -> Result<f64, String> {
    if ideal.len() != reference.len() {
        return Err(format!(
            "normalised_hypervolume: ideal has {} objectives, the reference point has {}",
            ideal.len(),
            reference.len()
        ));
    }
    let volume: f64 = reference.iter().zip(ideal).map(|(r, z)| r - z).product();
    if !(volume > 0.0 && volume.is_finite()) {
        return Err(format!("normalised_hypervolume: the box from ideal to reference must have a positive finite volume, got {volume}"));
    }
    Ok(hypervolume(points, reference)? / volume)
}

/// Points `pts` (row-major, all strictly inside the reference box) in any dimension.
fn hv_flat(pts: &[f64], r: &[f64]) -> f64 {
    let d = r.len();
    let n = pts.len() / d;
    if n == 0 {
        return 0.0;
    }
    match d {
        1 => r[0] - pts.iter().copied().fold(f64::INFINITY, f64::min),
        2 => hv2(pts, r),
        3 => hv3(pts, r),
        _ => {
            // Only non-dominated points matter; dropping the others first keeps the slices
            // few and makes dominated points unable to change a bit.
            let all: Vec<&[f64]> = pts.chunks_exact(d).collect();
            let mut rows: Vec<&[f64]> = all
                .iter()
                .enumerate()
                .filter(|&(i, p)| {
                    !all.iter()
                        .enumerate()
                        .any(|(j, q)| crate::moo::problem::dominates(q, p) || (j < i && q == p))
                })
                .map(|(_, p)| *p)
                .collect();
            let n = rows.len();
            // Slice along the last objective: between consecutive values z_k and
            // z_{k+1}, the cross-section is the (d-1)-dimensional hypervolume of the
            // points with last coordinate <= z_k.
            rows.sort_by(|a, b| a[d - 1].total_cmp(&b[d - 1]));
            let mut acc: Vec<f64> = Vec::with_capacity(n * (d - 1));
            let mut total = 0.0;
            for k in 0..n {
                acc.extend_from_slice(&rows[k][..d - 1]);
                let top = if k + 1 < n {
                    rows[k + 1][d - 1]
                } else {
                    r[d - 1]
                };
                let h = top - rows[k][d - 1];
                if h > 0.0 {
                    total += hv_flat(&acc, &r[..d - 1]) * h;
                }
            }
            total
        }
    }
}

/// Two objectives: sort by (f1, f2) and sum the rectangles of the staircase. Dominated
/// points and duplicates are skipped outright, so they cannot change a single bit.
fn hv2(pts: &[f64], r: &[f64]) -> f64 {
    let mut rows: Vec<(f64, f64)> = pts.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut area = 0.0;
    // The current stair: (x, y) of the last non-dominated point.
    let mut stair: Option<(f64, f64)> = None;
    for &(x, y) in &rows {
        match stair {
            Some((_, sy)) if sy <= y => {}
            Some((sx, sy)) => {
                area += (x - sx) * (r[1] - sy);
                stair = Some((x, y));
            }
            None => stair = Some((x, y)),
        }
    }
    if let Some((sx, sy)) = stair {
        area += (r[0] - sx) * (r[1] - sy);
    }
    area
}

/// A total order on finite `f64` keys.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key(f64);
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Key {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// Three objectives: sweep along f3, keeping the non-dominated staircase of the points
/// seen so far in (f1, f2) and its dominated area, updated per insertion. The volume is
/// accumulated only when the area changes, so dominated points and duplicates cannot
/// change a single bit.
fn hv3(pts: &[f64], r: &[f64]) -> f64 {
    let mut rows: Vec<[f64; 3]> = pts.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    // Lexicographic in (f3, f1, f2): a point's dominators all come before it.
    rows.sort_by(|a, b| {
        a[2].total_cmp(&b[2])
            .then(a[0].total_cmp(&b[0]))
            .then(a[1].total_cmp(&b[1]))
    });
    // x -> y, x ascending and y strictly descending.
    let mut stairs: BTreeMap<Key, f64> = BTreeMap::new();
    let mut area = 0.0;
    let mut volume = 0.0;
    let mut last_z = 0.0;
    let mut removed: Vec<Key> = Vec::new();
    for p in &rows {
        let (x, y, z) = (p[0], p[1], p[2]);
        let dominated = stairs
            .range(..=Key(x))
            .next_back()
            .is_some_and(|(_, &qy)| qy <= y);
        if dominated {
            continue;
        }
        if !stairs.is_empty() {
            volume += area * (z - last_z);
        }
        last_z = z;
        // Height of the staircase just left of x.
        let mut height = stairs
            .range(..Key(x))
            .next_back()
            .map_or(r[1], |(_, &qy)| qy);
        let mut left = x;
        let mut right = r[0];
        removed.clear();
        for (&sx, &sy) in stairs.range(Key(x)..) {
            if sy < y {
                right = sx.0;
                break;
            }
            area += (sx.0 - left) * (height - y);
            left = sx.0;
            height = sy;
            removed.push(sx);
        }
        area += (right - left) * (height - y);
        for s in &removed {
            stairs.remove(s);
        }
        stairs.insert(Key(x), y);
    }
    if !stairs.is_empty() {
        volume += area * (r[2] - last_z);
    }
    volume
}
