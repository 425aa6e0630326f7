//! The boundary of the invader's dominance region and its geometry.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use super::clip::{clip_polyline, clip_segment, Rect};
use super::minimise::{closest_on_curve, ParamCurve};
use super::oval::{Oval, OvalCurve};
use crate::game::{dist, finite_point as finite, perp, unit, Point, MAX_DIST};

/// How far an open curve (line, hyperbola branch) reaches in [`Boundary::sample`], measured
/// from the midpoint of the invader and the defender: twice the field's diagonal.
pub const OPEN_EXTENT: f64 = 2.0 * MAX_DIST;

/// The boundary of the invader's dominance region for point agents.
///
/// Every variant keeps the problem it was built from, and [`Boundary::margin`] evaluates
/// the defining inequality directly, so [`Boundary::invader_dominates`] is exactly the
/// model's definition; the geometric fields (midpoint, centre, radius) are for drawing and
/// for the nearest-point computations.
///
/// `lambda` is always the speed ratio `v_defender / v_invader`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Boundary {
    /// Equal speeds: the perpendicular bisector of `I`–`D`, `{P : |P - D| = |P - I|}`.
    /// The invader's region is the open half-plane on its own side.
    Bisector {
        invader: Point,
        defender: Point,
        /// `(I + D) / 2`.
        midpoint: Point,
        /// Unit vector from the invader towards the defender (the line's normal).
        normal: Point,
    },
    /// Unequal speeds without capture radius: the Apollonius circle
    /// `{P : |P - D| = lambda |P - I|}`. For a superior defender (`lambda > 1`) it encloses
    /// the invader and the invader's region is its open interior; for a superior invader
    /// (`lambda < 1`) it encloses the defender and the invader's region is the open
    /// exterior.
    Apollonius {
        invader: Point,
        defender: Point,
        lambda: f64,
        /// `I + (I - D) / (lambda^2 - 1)`.
        centre: Point,
        /// `lambda |I - D| / |lambda^2 - 1|`.
        radius: f64,
    },
    /// With capture radius `rho > 0`: `{P : |P - D| - rho = lambda |P - I|}`, the points the
    /// invader and the defender's capture disc reach at the same time (paper eq. 16–18).
    /// The invader's region is `|P - D| - rho > lambda |P - I|`.
    ///
    /// - `lambda < 1` (superior invader): a closed oval around the defender; the invader's
    ///   region is outside it.
    /// - `lambda = 1`: the branch of the hyperbola with foci `I`, `D` and
    ///   `|P - D| - |P - I| = rho` that bends around the invader; the invader's region is the
    ///   convex side, containing `I`.
    /// - `lambda > 1`: a closed oval around the invader; the invader's region is inside it.
    CartesianOval {
        invader: Point,
        defender: Point,
        lambda: f64,
        rho: f64,
    },
    /// The invader starts inside the capture disc (`|I - D| <= rho`): it is captured at
    /// `at` (its own position) at time zero and has no dominance region.
    Captured { at: Point },
}

impl Boundary {
    /// The speed ratio `v_defender / v_invader` the boundary was built with (`1` for the
    /// bisector, `NaN` for [`Boundary::Captured`]).
    pub fn lambda(&self) -> f64 {
        match *self {
            Boundary::Bisector { .. } => 1.0,
            Boundary::Apollonius { lambda, .. } | Boundary::CartesianOval { lambda, .. } => lambda,
            Boundary::Captured { .. } => f64::NAN,
        }
    }

    /// The capture radius the boundary accounts for (`0` for the bisector and the
    /// Apollonius circle, which ignore it).
    pub fn rho(&self) -> f64 {
        match *self {
            Boundary::CartesianOval { rho, .. } => rho,
            _ => 0.0,
        }
    }

    /// `|P - D| - rho - lambda |P - I|`, which is `v_defender` times (defender's time to
    /// bring its capture disc to `P`) minus (invader's time to reach `P`): positive exactly
    /// in the invader's dominance region, zero on the boundary. For
    /// [`Boundary::Captured`] it is `-|P - at|` (never positive).
    pub fn margin(&self, p: &Point) -> f64 {
        match *self {
            Boundary::Bisector {
                invader, defender, ..
            } => dist(p, &defender) - dist(p, &invader),
            Boundary::Apollonius {
                invader,
                defender,
                lambda,
                ..
            } => dist(p, &defender) - lambda * dist(p, &invader),
            Boundary::CartesianOval {
                invader,
                defender,
                lambda,
                rho,
            } => dist(p, &defender) - rho - lambda * dist(p, &invader),
            Boundary::Captured { at } => -dist(p, &at),
        }
    }

    /// Whether the invader strictly dominates `p`: it reaches `p` before the defender can
    /// capture it there, so a goal at `p` is lost for the defender. Points on the boundary
    /// belong to the defender.
    pub fn invader_dominates(&self, p: &Point) -> bool {
        self.margin(p) > 0.0
    }

    /// Whether the curve is closed (circle, oval around a player, single point).
    pub fn is_closed(&self) -> bool {
        match self {
            Boundary::Bisector { .. } => false,
            Boundary::CartesianOval { .. } => self.oval() != Oval::Hyperbola,
            _ => true,
        }
    }

    fn oval(&self) -> Oval {
        match *self {
            Boundary::CartesianOval {
                invader,
                defender,
                lambda,
                rho,
            } => Oval::of(&invader, &defender, lambda, rho),
            _ => Oval::Empty,
        }
    }

    /// The point of the curve nearest to `g`: the optimal capture point when `g` is the
    /// goal and the invader does not dominate it (see [`super::solve`]). Exact for the line
    /// and the circle; for the ovals and the hyperbola a dense scan, golden-section
    /// refinement and a polish on the normality condition (accurate to about `1e-9` on the
    /// field's scale).
    pub fn closest_point(&self, g: &Point) -> Point {
        match *self {
            Boundary::Bisector {
                midpoint, normal, ..
            } => g - normal * (g - midpoint).dot(&normal),
            Boundary::Apollonius {
                invader,
                defender,
                lambda,
                centre,
                radius,
            } => apollonius_closest(&invader, &defender, lambda, &centre, radius, g),
            Boundary::CartesianOval { invader, .. } => {
                let Some(curve) = self.oval_curve(Some(g), OPEN_EXTENT) else {
                    return invader;
                };
                match closest_on_curve(&curve, g) {
                    Some((_, p)) => p,
                    None => invader,
                }
            }
            Boundary::Captured { at } => at,
        }
    }

    /// The parametrisation of an oval or hyperbola (see [`OvalCurve::new`]).
    fn oval_curve(&self, goal: Option<&Point>, extent: f64) -> Option<OvalCurve> {
        match *self {
            Boundary::CartesianOval {
                invader,
                defender,
                lambda,
                rho,
            } => OvalCurve::new(invader, defender, lambda, rho, goal, extent),
            _ => None,
        }
    }

    /// The curve as a polyline of about `n` segments (at least 4): closed curves as a
    /// closed loop (last point = first point), the line and the hyperbola branch over the
    /// part within [`OPEN_EXTENT`] of the midpoint of `I` and `D`. [`Boundary::Captured`]
    /// gives its single point.
    pub fn sample(&self, n: usize) -> Vec<Point> {
        self.sample_reaching(n, OPEN_EXTENT)
    }

    fn sample_reaching(&self, n: usize, extent: f64) -> Vec<Point> {
        let n = n.clamp(4, 1 << 20);
        let mut out = Vec::with_capacity(n + 1);
        match *self {
            Boundary::Bisector {
                midpoint, normal, ..
            } => {
                let t = perp(&normal);
                for j in 0..=n {
                    let s = -extent + 2.0 * extent * (j as f64) / (n as f64);
                    out.push(midpoint + t * s);
                }
            }
            Boundary::Apollonius { centre, radius, .. } => {
                for j in 0..n {
                    let a = -PI + 2.0 * PI * (j as f64) / (n as f64);
                    out.push(centre + Point::new(libm::cos(a), libm::sin(a)) * radius);
                }
                if let Some(&first) = out.first() {
                    out.push(first);
                }
            }
            Boundary::CartesianOval { .. } => {
                if let Some(curve) = self.oval_curve(None, extent) {
                    let (lo, hi) = curve.range();
                    let count = if curve.periodic() { n } else { n + 1 };
                    for j in 0..count {
                        let t = lo + (hi - lo) * (j as f64) / (n as f64);
                        out.push(curve.point(t));
                    }
                    if curve.periodic() {
                        if let Some(&first) = out.first() {
                            out.push(first);
                        }
                    }
                }
            }
            Boundary::Captured { at } => out.push(at),
        }
        out.retain(finite);
        out
    }

    /// The curve clipped to `window`, as the polylines of its visible pieces (none when it
    /// misses the window), with about `n` segments inside the window (up to 64 n over the
    /// whole curve when only a small arc is visible).
    pub fn clipped(&self, n: usize, window: &Rect) -> Vec<Vec<Point>> {
        if !window.is_valid() {
            return Vec::new();
        }
        match *self {
            Boundary::Bisector {
                midpoint, normal, ..
            } => {
                // Clip the line exactly, then subdivide the visible segment.
                let reach = window
                    .corners()
                    .iter()
                    .map(|c| dist(c, &midpoint))
                    .fold(0.0, f64::max)
                    + 1.0;
                let t = perp(&normal);
                let Some((a, b, _, _)) =
                    clip_segment(&(midpoint - t * reach), &(midpoint + t * reach), window)
                else {
                    return Vec::new();
                };
                let n = n.clamp(1, 1 << 20);
                let piece: Vec<Point> = (0..=n)
                    .map(|j| a + (b - a) * (j as f64 / n as f64))
                    .collect();
                if piece.iter().all(finite) {
                    vec![piece]
                } else {
                    Vec::new()
                }
            }
            Boundary::Captured { at } => {
                let inside = at.x >= window.min.x
                    && at.x <= window.max.x
                    && at.y >= window.min.y
                    && at.y <= window.max.y;
                if inside {
                    vec![vec![at]]
                } else {
                    Vec::new()
                }
            }
            Boundary::Apollonius { .. } | Boundary::CartesianOval { .. } => {
                let (invader, defender) = match *self {
                    Boundary::Apollonius {
                        invader, defender, ..
                    }
                    | Boundary::CartesianOval {
                        invader, defender, ..
                    } => (invader, defender),
                    _ => return Vec::new(),
                };
                let midpoint = (invader + defender) * 0.5;
                let reach = window
                    .corners()
                    .iter()
                    .map(|c| dist(c, &midpoint))
                    .fold(0.0, f64::max)
                    + 1.0;
                // Resample so that about `n` segments fall inside the window.
                let n = n.clamp(4, 1 << 20);
                let first = clip_polyline(&self.sample_reaching(n, reach), window);
                let visible: usize = first.iter().map(|p| p.len().saturating_sub(1)).sum();
                if visible == 0 || visible >= n / 2 {
                    return first;
                }
                let more = (n * n / visible).min(64 * n);
                clip_polyline(&self.sample_reaching(more, reach), window)
            }
        }
    }

    /// [`Boundary::clipped`] to the playing field.
    pub fn clipped_to_field(&self, n: usize) -> Vec<Vec<Point>> {
        self.clipped(n, &Rect::FIELD)
    }

    /// `(lambda, rho, d)` of a Cartesian oval around the defender with `d > rho`: the only
    /// boundary paper eq. 17–18 describe.
    fn paper_oval(&self) -> Option<(f64, f64, f64)> {
        let Boundary::CartesianOval {
            invader,
            defender,
            lambda,
            rho,
        } = *self
        else {
            return None;
        };
        let d = dist(&invader, &defender);
        if self.oval() != Oval::AroundDefender || d <= rho {
            return None;
        }
        Some((lambda, rho, d))
    }

    /// Paper eq. 18: the half-angle `phi_i` of the cone, seen from the invader with
    /// `phi` measured from the direction invader -> defender, that contains the Cartesian
    /// oval. Defined for an oval around the defender (`lambda < 1`) with `d > rho`:
    /// `phi_i = acos((sqrt((1 - lambda^2)(d^2 - rho^2)) - lambda rho) / d)`. `None` otherwise
    /// (with `d <= rho` the oval surrounds the invader and every direction meets it once).
    pub fn paper_half_angle(&self) -> Option<f64> {
        let (lambda, rho, d) = self.paper_oval()?;
        let k = ((1.0 - lambda) * (1.0 + lambda) * (d - rho) * (d + rho))
            .max(0.0)
            .sqrt();
        Some(libm::acos(((k - lambda * rho) / d).clamp(-1.0, 1.0)))
    }

    /// Paper eq. 17 with its bracket restored: the two distances `(R_near, R_far)` from the
    /// invader to the oval along the direction at angle `phi` from invader -> defender,
    /// the roots of `(1 - lambda^2) R^2 - 2 (lambda rho + d cos phi) R + (d^2 - rho^2) = 0`,
    /// `R = (lambda rho + d cos phi -+ sqrt((lambda rho + d cos phi)^2 - (1 - lambda^2)(d^2 - rho^2))) / (1 - lambda^2)`.
    /// Both roots are on the oval for `|phi| <= phi_i` ([`Boundary::paper_half_angle`]); the
    /// near root traces the side facing the invader, the far root the back side, and they
    /// meet at `+-phi_i`, where the rays from the invader touch the oval. `None` outside
    /// that range and for anything but an oval around the defender with `d > rho`.
    pub fn paper_radii(&self, phi: f64) -> Option<(f64, f64)> {
        let (lambda, rho, d) = self.paper_oval()?;
        let a = (1.0 - lambda) * (1.0 + lambda);
        let b = lambda * rho + d * libm::cos(phi);
        let e = (d - rho) * (d + rho);
        let disc = b * b - a * e;
        if b <= 0.0 || disc < -1e-12 * b * b {
            return None;
        }
        let s = disc.max(0.0).sqrt();
        // The near root in the form without cancellation.
        Some((e / (b + s), (b + s) / a))
    }

    /// The oval traced with eq. 16–17 as the paper writes it: near roots for `phi` from
    /// `-phi_i` to `phi_i`, then far roots back, `n` points per side, placed at
    /// `I + R (cos(eta + phi), sin(eta + phi))` with `eta` the bearing from the invader to
    /// the defender. Empty when [`Boundary::paper_radii`] is not defined. For
    /// cross-checking the derivation; [`Boundary::sample`] is the better-conditioned way to
    /// draw the curve.
    pub fn paper_points(&self, n: usize) -> Vec<Point> {
        let (
            Some(phi_i),
            Boundary::CartesianOval {
                invader, defender, ..
            },
        ) = (self.paper_half_angle(), *self)
        else {
            return Vec::new();
        };
        let n = n.clamp(2, 1 << 20);
        let eta = crate::game::bearing(&invader, &defender);
        let at =
            |phi: f64, r: f64| invader + Point::new(libm::cos(eta + phi), libm::sin(eta + phi)) * r;
        let mut near = Vec::with_capacity(n + 1);
        let mut far = Vec::with_capacity(n + 1);
        for j in 0..=n {
            let phi = -phi_i + 2.0 * phi_i * (j as f64) / (n as f64);
            // At the ends rounding may push the discriminant below zero: use the tangent
            // angle's double root.
            let (rn, rf) = self
                .paper_radii(phi)
                .or_else(|| self.paper_radii(phi * (1.0 - 1e-15)))
                .unwrap_or((f64::NAN, f64::NAN));
            near.push(at(phi, rn));
            far.push(at(phi, rf));
        }
        far.reverse();
        near.extend(far);
        near.retain(finite);
        near
    }
}

/// The point of the Apollonius circle nearest to `g`, computed along the ray from the
/// centre through `g` as the root of the defining quadratic
/// `|P - D|^2 - lambda^2 |P - I|^2 = 0` nearest to `g`. This stays accurate when the speeds
/// are nearly equal and the circle is huge (where `centre + radius * unit(g - centre)`
/// loses everything to cancellation).
fn apollonius_closest(
    i: &Point,
    d: &Point,
    lambda: f64,
    centre: &Point,
    radius: f64,
    g: &Point,
) -> Point {
    if radius.is_nan() || radius <= 0.0 {
        return *centre;
    }
    let k = 1.0 / ((lambda - 1.0) * (lambda + 1.0));
    // g - centre without forming the (possibly huge) centre.
    let gc = (g - i) - (i - d) * k;
    let w = unit(&gc)
        .or_else(|| unit(&(d - i)))
        .unwrap_or(Point::new(1.0, 0.0));
    // P = g + s w; the wanted root is the larger one (s = radius - |g - centre|).
    let gd = g - d;
    let gi = g - i;
    let l2 = lambda * lambda;
    let qa = (1.0 - lambda) * (1.0 + lambda);
    let qb = 2.0 * (gd.dot(&w) - l2 * gi.dot(&w));
    let qc = gd.norm_squared() - l2 * gi.norm_squared();
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0);
    let q = -0.5 * (qb + qb.signum() * disc.sqrt());
    let s = if q == 0.0 {
        0.0
    } else {
        let (s1, s2) = (q / qa, qc / q);
        match (s1.is_finite(), s2.is_finite()) {
            (true, true) => s1.max(s2),
            (true, false) => s1,
            (false, true) => s2,
            (false, false) => 0.0,
        }
    };
    let p = g + w * s;
    if finite(&p) {
        p
    } else {
        centre + w * radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_of_tiny_and_zero() {
        assert!(unit(&Point::new(0.0, 0.0)).is_none());
        let u = unit(&Point::new(1e-300, 1e-300)).expect("non-zero");
        assert!((u.norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn clipping_a_loop_that_crosses_the_window() {
        let b = Boundary::Apollonius {
            invader: Point::new(0.0, 0.0),
            defender: Point::new(0.0, 0.0),
            lambda: 2.0,
            centre: Point::new(0.0, 0.0),
            radius: 10.0,
        };
        let pieces = b.clipped(400, &Rect::FIELD);
        assert_eq!(pieces.len(), 1);
        for p in &pieces[0] {
            assert!(p.x >= -1e-12 && p.y >= -1e-12);
            assert!((p.norm() - 10.0).abs() < 0.01);
        }
    }

    #[test]
    fn clipping_a_line() {
        let b = Boundary::Bisector {
            invader: Point::new(5.0, 5.0),
            defender: Point::new(30.0, 30.0),
            midpoint: Point::new(17.5, 17.5),
            normal: Point::new(1.0, 1.0) / 2f64.sqrt(),
        };
        let pieces = b.clipped_to_field(10);
        assert_eq!(pieces.len(), 1);
        let (a, z) = (pieces[0][0], pieces[0][10]);
        let ends = [a, z];
        assert!(
            ends.iter()
                .any(|p| (p - Point::new(0.0, 35.0)).norm() < 1e-9),
            "{ends:?}"
        );
        assert!(
            ends.iter()
                .any(|p| (p - Point::new(35.0, 0.0)).norm() < 1e-9),
            "{ends:?}"
        );
    }
}
