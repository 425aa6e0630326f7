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

/// The reference point of the deception problem in `(f1, f2)` (SPEC §7).
pub const DECEPTION_REFERENCE: [f64; 2] = [40.0, 1.0];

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
        return Err(format!("hypervolume: the reference point must not be NaN, got {r}"));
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
    Ok(hv_flat(&mut kept, reference))
}

/// The hypervolume normalised by the volume of the box between `ideal` and `reference`.
pub fn normalised_hypervolume<P: AsRef<[f64]>>(points: &[P], reference: &[f64], ideal: &[f64]) -> Result<f64, String> {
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

/// The deception problem's hypervolume (SPEC §7): reference `(40, 1)` in `(f1, f2)`,
/// normalised by `40 * 1`, the scale of the paper's Table 2.
pub fn deception_hypervolume<P: AsRef<[f64]>>(points: &[P]) -> Result<f64, String> {
    normalised_hypervolume(points, &DECEPTION_REFERENCE, &[0.0, 0.0])
}

/// Points `pts` (row-major, all strictly inside the reference box) in any dimension.
fn hv_flat(pts: &mut [f64], r: &[f64]) -> f64 {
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
            // Slice along the last objective: between consecutive values z_k and
            // z_{k+1}, the cross-section is the (d-1)-dimensional hypervolume of the
            // points with last coordinate <= z_k.
            let mut rows: Vec<&[f64]> = pts.chunks_exact(d).collect();
            rows.sort_by(|a, b| a[d - 1].total_cmp(&b[d - 1]));
            let mut acc: Vec<f64> = Vec::with_capacity(n * (d - 1));
            let mut total = 0.0;
            for k in 0..n {
                acc.extend_from_slice(&rows[k][..d - 1]);
                let top = if k + 1 < n { rows[k + 1][d - 1] } else { r[d - 1] };
                let h = top - rows[k][d - 1];
                if h > 0.0 {
                    let mut slice = acc.clone();
                    total += hv_flat(&mut slice, &r[..d - 1]) * h;
                }
            }
            total
        }
    }
}

/// Two objectives: sort by f1, sweep keeping the lowest f2 so far.
fn hv2(pts: &mut [f64], r: &[f64]) -> f64 {
    let mut rows: Vec<(f64, f64)> = pts.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut area = 0.0;
    let mut best_y = r[1];
    for (k, &(x, y)) in rows.iter().enumerate() {
        if y < best_y {
            best_y = y;
        }
        let next_x = rows.get(k + 1).map_or(r[0], |p| p.0);
        area += (next_x - x) * (r[1] - best_y);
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
/// seen so far in (f1, f2) and its dominated area, updated per insertion.
fn hv3(pts: &mut [f64], r: &[f64]) -> f64 {
    let mut rows: Vec<[f64; 3]> = pts.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    rows.sort_by(|a, b| a[2].total_cmp(&b[2]));
    // x -> y, x ascending and y strictly descending.
    let mut stairs: BTreeMap<Key, f64> = BTreeMap::new();
    let mut area = 0.0;
    let mut volume = 0.0;
    let mut removed: Vec<Key> = Vec::new();
    for (k, p) in rows.iter().enumerate() {
        let (x, y) = (p[0], p[1]);
        let dominated = stairs.range(..=Key(x)).next_back().is_some_and(|(_, &qy)| qy <= y);
        if !dominated {
            // Height of the staircase just left of x.
            let mut height = stairs.range(..Key(x)).next_back().map_or(r[1], |(_, &qy)| qy);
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
        let top = rows.get(k + 1).map_or(r[2], |q| q[2]);
        volume += area * (top - p[2]);
    }
    volume
}
