//! The 1-D search behind [`super::Boundary::closest_point`] for the curves that have no
//! closed-form nearest point (the Cartesian ovals and the hyperbola branch).
//!
//! The curve is given as a map `t -> P(t)` over `[lo, hi]` (periodic or not). The search
//! samples the squared distance to the goal densely, refines the best sample's
//! neighbourhood by golden-section search, then polishes the result by bisection on the
//! orthogonality condition `cross(grad F(P), P - G) = 0` (the segment from the goal to the
//! nearest point is normal to the curve). Golden-section alone locates a minimum only to
//! about `sqrt(eps)` of the bracket; the polish brings the location to rounding level.

use crate::game::Point;

/// Number of samples of the dense pass; the basins of the distance function along the
/// curves used here are far wider than `1 / SAMPLES` of the parameter range.
pub(crate) const SAMPLES: usize = 1024;

/// A parametrised curve for [`closest_on_curve`].
pub(crate) trait ParamCurve {
    /// The point at parameter `t`.
    fn point(&self, t: f64) -> Point;
    /// The gradient of the implicit function whose zero set is the curve (any non-zero
    /// normal works), or `None` where it is undefined.
    fn normal(&self, p: &Point) -> Option<Point>;
    /// The parameter range `(lo, hi)`.
    fn range(&self) -> (f64, f64);
    /// Whether `t` and `t + (hi - lo)` are the same point.
    fn periodic(&self) -> bool;
}

#[inline]
fn sq(p: &Point, g: &Point) -> f64 {
    let v = (p - g).norm_squared();
    if v.is_finite() {
        v
    } else {
        f64::INFINITY
    }
}

#[inline]
fn cross(a: &Point, b: &Point) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The parameter and point of `curve` nearest to `g` (global over the sampled range).
/// Returns `None` only when no sampled point is finite.
pub(crate) fn closest_on_curve(curve: &impl ParamCurve, g: &Point) -> Option<(f64, Point)> {
    let (lo, hi) = curve.range();
    let periodic = curve.periodic();
    if !(lo.is_finite() && hi.is_finite() && hi >= lo) {
        return None;
    }
    let span = hi - lo;
    let n = SAMPLES;
    let count = if periodic { n } else { n + 1 };
    let at = |j: usize| lo + span * (j as f64) / (n as f64);
    let f = |t: f64| sq(&curve.point(t), g);

    // Dense pass.
    let mut best_t = lo;
    let mut best_f = f64::INFINITY;
    for j in 0..count {
        let t = at(j);
        let v = f(t);
        if v < best_f {
            best_f = v;
            best_t = t;
        }
    }
    if !best_f.is_finite() {
        return None;
    }

    // Golden-section search on the neighbouring sample interval.
    let h = span / n as f64;
    let (mut a, mut b) = (best_t - h, best_t + h);
    if !periodic {
        a = a.max(lo);
        b = b.min(hi);
    }
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let mut x1 = b - INV_PHI * (b - a);
    let mut x2 = a + INV_PHI * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..200 {
        if b - a <= 1e-15 * (1.0 + a.abs().max(b.abs())) {
            break;
        }
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - INV_PHI * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + INV_PHI * (b - a);
            f2 = f(x2);
        }
    }
    for (t, v) in [(x1, f1), (x2, f2), (0.5 * (a + b), f(0.5 * (a + b)))] {
        if v < best_f {
            best_f = v;
            best_t = t;
        }
    }

    // Polish: bisection on the orthogonality condition in a small bracket around the
    // golden-section result, accepted only when it does not increase the distance.
    let s = |t: f64| -> Option<f64> {
        let p = curve.point(t);
        let nrm = curve.normal(&p)?;
        let v = cross(&nrm, &(p - g));
        v.is_finite().then_some(v)
    };
    let mut w = h * 1e-4;
    while w <= h {
        let (ta, tb) = if periodic {
            (best_t - w, best_t + w)
        } else {
            ((best_t - w).max(lo), (best_t + w).min(hi))
        };
        if let (Some(sa), Some(sb)) = (s(ta), s(tb)) {
            if sa == 0.0 || sb == 0.0 || (sa < 0.0) != (sb < 0.0) {
                let t = bisect(&s, ta, tb, sa);
                let v = f(t);
                if v <= best_f * (1.0 + 1e-13) {
                    best_t = t;
                }
                break;
            }
        }
        w *= 8.0;
    }
    let p = curve.point(best_t);
    (p.x.is_finite() && p.y.is_finite()).then_some((best_t, p))
}

/// Bisection for a sign change of `s` on `[a, b]` (`sa = s(a)`).
fn bisect(s: &impl Fn(f64) -> Option<f64>, mut a: f64, mut b: f64, mut sa: f64) -> f64 {
    if sa == 0.0 {
        return a;
    }
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        match s(m) {
            Some(0.0) => return m,
            Some(v) if (v < 0.0) == (sa < 0.0) => {
                a = m;
                sa = v;
            }
            Some(_) => b = m,
            None => break,
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Circle;
    impl ParamCurve for Circle {
        fn point(&self, t: f64) -> Point {
            Point::new(libm::cos(t), libm::sin(t))
        }
        fn normal(&self, p: &Point) -> Option<Point> {
            Some(*p)
        }
        fn range(&self) -> (f64, f64) {
            (-std::f64::consts::PI, std::f64::consts::PI)
        }
        fn periodic(&self) -> bool {
            true
        }
    }

    struct Parabola;
    impl ParamCurve for Parabola {
        fn point(&self, t: f64) -> Point {
            Point::new(t, t * t)
        }
        fn normal(&self, p: &Point) -> Option<Point> {
            Some(Point::new(2.0 * p.x, -1.0))
        }
        fn range(&self) -> (f64, f64) {
            (-3.0, 3.0)
        }
        fn periodic(&self) -> bool {
            false
        }
    }

    #[test]
    fn unit_circle_from_outside_and_inside() {
        for g in [
            Point::new(3.0, 4.0),
            Point::new(0.1, -0.2),
            Point::new(-2.0, 0.0),
        ] {
            let (_, p) = closest_on_curve(&Circle, &g).expect("finite");
            let want = g / g.norm();
            assert!((p - want).norm() < 1e-12, "{p:?} vs {want:?}");
        }
    }

    #[test]
    fn open_parabola() {
        // y = x^2, nearest point to (0, 2): x = +-sqrt(1.5); the search returns one of them.
        let (_, p) = closest_on_curve(&Parabola, &Point::new(0.0, 2.0)).expect("finite");
        assert!((p.x.abs() - 1.5f64.sqrt()).abs() < 1e-10, "{p:?}");
    }
}
