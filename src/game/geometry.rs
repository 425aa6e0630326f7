//! Plane geometry of the field: points, angles wrapped to `(-pi, pi]`, bearings and
//! distances, each computed the same way on every target.

use nalgebra::Vector2;
use std::f64::consts::{PI, TAU};

/// Side of the square field `[0, FIELD] x [0, FIELD]`.
pub const FIELD: f64 = 50.0;
/// Largest distance on the field, the upper end of every distance input.
pub const MAX_DIST: f64 = FIELD * std::f64::consts::SQRT_2;

/// A point on the field.
pub type Point = Vector2<f64>;

/// Wrap an angle to `(-pi, pi]`.
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    if !a.is_finite() {
        return 0.0;
    }
    wrap_turns(a)
}

/// [`wrap_angle`] with no early return: every path computed, the answer selected, so a
/// loop over several angles can be vectorised. The same bits for every input.
#[inline(always)]
pub fn wrap_angle_select(a: f64) -> f64 {
    let turned = wrap_turns(a);
    if a > -PI && a <= PI {
        a
    } else if !a.is_finite() {
        0.0
    } else {
        turned
    }
}

/// The whole turns taken off a finite angle outside `(-pi, pi]`. `floor` is exact on
/// every target (std's and libm's agree on every input).
#[inline(always)]
fn wrap_turns(a: f64) -> f64 {
    let mut a = a - TAU * ((a + PI) / TAU).floor();
    // Now a is in [-pi, pi) up to rounding; move the closed end to +pi.
    if a <= -PI {
        a += TAU;
    }
    if a > PI {
        a -= TAU;
    }
    a
}

/// `atan2` through `libm`, so both targets give the same bits.
#[inline]
pub fn bearing(from: &Point, to: &Point) -> f64 {
    libm::atan2(to.y - from.y, to.x - from.x)
}

/// Euclidean distance (`sqrt` is exact on every target).
#[inline]
pub fn dist(a: &Point, b: &Point) -> f64 {
    let dx = a.x - b.x;
    let dy = a.y - b.y;
    (dx * dx + dy * dy).sqrt()
}

/// `v / |v|`, or `None` for a zero or non-finite vector (scaled first so that tiny and huge
/// vectors normalise without under- or overflow).
pub fn unit(v: &Point) -> Option<Point> {
    let m = v.x.abs().max(v.y.abs());
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let s = v / m;
    let n = s.norm();
    (n > 0.0 && n.is_finite()).then(|| s / n)
}

/// `v` turned by +90 degrees.
#[inline]
pub fn perp(v: &Point) -> Point {
    Point::new(-v.y, v.x)
}

/// `e` turned by `angle` (libm, so both targets agree).
#[inline]
pub fn turn(e: &Point, angle: f64) -> Point {
    let (s, c) = (libm::sin(angle), libm::cos(angle));
    Point::new(c * e.x - s * e.y, s * e.x + c * e.y)
}

/// Whether both coordinates are finite.
#[inline]
pub fn finite_point(p: &Point) -> bool {
    p.x.is_finite() && p.y.is_finite()
}
