//! The Cartesian oval `|P - D| - rho = lambda |P - I|` (eq. 16–18) and its hyperbola
//! limit as parametrised curves: their shapes, the radius along a ray, and the curve the
//! nearest-point search walks.

use std::f64::consts::PI;

use super::minimise::ParamCurve;
use crate::game::{dist, finite_point as finite, perp, turn, unit, Point};

/// The four shapes a [`Boundary::CartesianOval`] can take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Oval {
    /// `lambda < 1`: star-shaped about `D`, one point on every ray from `D`.
    AroundDefender,
    /// `lambda > 1`, `d > rho`: star-shaped about `I`.
    AroundInvader,
    /// `lambda = 1`, `d > rho`.
    Hyperbola,
    /// Invalid parameters, or `lambda >= 1` with `d <= rho`: no point at all.
    Empty,
}

impl Oval {
    /// The shape of the oval `|P - D| - rho = lambda |P - I|`.
    pub(super) fn of(invader: &Point, defender: &Point, lambda: f64, rho: f64) -> Oval {
        let (invader, defender) = (*invader, *defender);
        let ok = lambda.is_finite() && lambda > 0.0 && rho.is_finite() && rho >= 0.0;
        if !ok || !finite(&invader) || !finite(&defender) {
            return Oval::Empty;
        }
        let d = dist(&invader, &defender);
        if lambda < 1.0 {
            Oval::AroundDefender
        } else if d <= rho {
            Oval::Empty
        } else if lambda == 1.0 {
            Oval::Hyperbola
        } else {
            Oval::AroundInvader
        }
    }
}

/// A [`Boundary::CartesianOval`] as a parametrised curve: polar angle around the defender
/// (from `D -> I`) for `lambda < 1`, around the invader (from `I -> D`) for `lambda > 1`,
/// and `P(t) = M - a cosh(t) e + b sinh(t) e_perp` for the hyperbola branch (`lambda = 1`;
/// `M` the midpoint, `e` the unit vector `I -> D`, `a = rho / 2`, `b^2 = (d / 2)^2 - a^2`).
pub(super) struct OvalCurve {
    shape: Oval,
    invader: Point,
    defender: Point,
    lambda: f64,
    rho: f64,
    d: f64,
    /// Unit vector `I -> D`.
    e_id: Point,
    midpoint: Point,
    a: f64,
    b: f64,
    lo: f64,
    hi: f64,
}

impl OvalCurve {
    /// The parametrisation of the oval or hyperbola branch of `I`, `D`, `lambda`, `rho`. For the hyperbola the range covers the
    /// part of the branch that can hold the point nearest to `goal`, or reaches `extent`
    /// from the midpoint of `I`, `D` without a goal.
    pub(super) fn new(
        invader: Point,
        defender: Point,
        lambda: f64,
        rho: f64,
        goal: Option<&Point>,
        extent: f64,
    ) -> Option<OvalCurve> {
        let shape = Oval::of(&invader, &defender, lambda, rho);
        if shape == Oval::Empty {
            return None;
        }
        let d = dist(&invader, &defender);
        let e_id = unit(&(defender - invader)).unwrap_or(Point::new(1.0, 0.0));
        let midpoint = (invader + defender) * 0.5;
        let a = 0.5 * rho;
        let c = 0.5 * d;
        let b = ((c - a) * (c + a)).max(0.0).sqrt();
        let mut curve = OvalCurve {
            shape,
            invader,
            defender,
            lambda,
            rho,
            d,
            e_id,
            midpoint,
            a,
            b,
            lo: -PI,
            hi: PI,
        };
        if shape == Oval::Hyperbola {
            // A point P(t) of the branch has |P - M| >= b |sinh t|; beyond the bound it is
            // farther from the goal than the vertex (or outside the extent).
            let vertex = midpoint - e_id * a;
            let reach = match goal {
                Some(g) => dist(g, &midpoint) + dist(g, &vertex),
                None => extent,
            };
            let ratio = reach / b;
            let ratio = if ratio.is_finite() { ratio } else { 1e300 };
            let t = libm::asinh(ratio.max(1e-9)) * (1.0 + 1e-9) + 1e-9;
            curve.lo = -t;
            curve.hi = t;
        }
        Some(curve)
    }
}

impl ParamCurve for OvalCurve {
    fn point(&self, t: f64) -> Point {
        match self.shape {
            Oval::AroundDefender => {
                let u = turn(&(-self.e_id), t);
                let r = radius_around_defender(
                    self.lambda,
                    self.rho,
                    self.d,
                    libm::cos(t),
                    libm::sin(t),
                );
                self.defender + u * r
            }
            Oval::AroundInvader => {
                let u = turn(&self.e_id, t);
                self.invader
                    + u * radius_around_invader(self.lambda, self.rho, self.d, libm::cos(t))
            }
            Oval::Hyperbola | Oval::Empty => {
                self.midpoint - self.e_id * (self.a * libm::cosh(t))
                    + perp(&self.e_id) * (self.b * libm::sinh(t))
            }
        }
    }

    fn normal(&self, p: &Point) -> Option<Point> {
        let g = unit(&(p - self.defender))? - unit(&(p - self.invader))? * self.lambda;
        (g.norm_squared() > 0.0 && finite(&g)).then_some(g)
    }

    fn range(&self) -> (f64, f64) {
        (self.lo, self.hi)
    }

    fn periodic(&self) -> bool {
        self.shape != Oval::Hyperbola
    }
}

/// Distance from `D` to the oval `|P - D| - rho = lambda |P - I|` (`lambda < 1`) along the
/// ray at angle `theta` from the direction `D -> I` (`c = cos theta`, `s = sin theta`).
///
/// With `r = |P - D|`: `(1 - lambda^2) r^2 - 2 (rho - lambda^2 d c) r + (rho^2 - lambda^2 d^2) = 0`.
/// Along the ray `r - rho - lambda |P - I|` increases strictly (its derivative is at least
/// `1 - lambda`) and is `<= 0` at `r = rho`, so exactly one root is valid, the larger (the
/// other, when positive, solves `r - rho = -lambda |P - I|`). The discriminant is
/// `lambda^2 ((rho - d c)^2 + (1 - lambda^2) d^2 s^2) >= 0`.
fn radius_around_defender(lambda: f64, rho: f64, d: f64, c: f64, s: f64) -> f64 {
    let a = (1.0 - lambda) * (1.0 + lambda);
    let b = rho - lambda * lambda * d * c;
    let cc = (rho - lambda * d) * (rho + lambda * d);
    let q = rho - d * c;
    let disc = lambda * lambda * (q * q + a * d * d * s * s);
    let root = disc.max(0.0).sqrt();
    let r = if b >= 0.0 {
        (b + root) / a
    } else {
        cc / (b - root)
    };
    r.max(0.0)
}

/// Distance from `I` to the oval (`lambda > 1`, `d > rho`) along the ray at angle `phi`
/// from `I -> D` (`c = cos phi`): the only positive root of
/// `(1 - lambda^2) R^2 - 2 (lambda rho + d c) R + (d^2 - rho^2) = 0` (the product of the
/// roots is negative); along the ray `|P - D| - rho - lambda R` decreases strictly from
/// `d - rho > 0`.
fn radius_around_invader(lambda: f64, rho: f64, d: f64, c: f64) -> f64 {
    let m = (lambda - 1.0) * (lambda + 1.0);
    let b = lambda * rho + d * c;
    let e = (d - rho) * (d + rho);
    let root = (b * b + m * e).max(0.0).sqrt();
    let r = if b > 0.0 {
        e / (b + root)
    } else {
        (root - b) / m
    };
    r.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radii_solve_their_equations() {
        let (lambda, rho, d) = (1.0 / 1.1, 1.0, 20.0);
        for k in 0..64 {
            let t = -PI + 2.0 * PI * k as f64 / 64.0;
            let r = radius_around_defender(lambda, rho, d, libm::cos(t), libm::sin(t));
            // |P - I| with P at distance r from D, angle t from D -> I.
            let pi = (r * r + d * d - 2.0 * r * d * libm::cos(t)).sqrt();
            assert!((r - rho - lambda * pi).abs() < 1e-9, "t = {t}");
            let lambda = 1.1;
            let r = radius_around_invader(lambda, rho, d, libm::cos(t));
            let pd = (r * r + d * d - 2.0 * r * d * libm::cos(t)).sqrt();
            assert!((pd - rho - lambda * r).abs() < 1e-9, "t = {t}");
        }
    }
}
