//! The optimal strategy for point agents (docs/MODEL.md, "Optimal strategy", paper §4.3): the boundary of the
//! invader's dominance region, whether the goal lies in it, and the optimal capture point.
//!
//! Point agents move in straight lines at constant speed; the invader at `I` with speed
//! `v_I`, the defender at `D` with `v_D`, capture radius `rho`, goal `G`, and
//! `lambda = v_D / v_I`. A point `P` is in the invader's *dominance region* when the
//! invader reaches it strictly before the defender can capture it there:
//! `|P - D| - rho > lambda |P - I|` ([`Boundary::margin`] is the left side minus the right).
//! If `G` is in that region the invader wins; otherwise the defender can hold the invader
//! to the region's closure, and the invader's best outcome is the point of the boundary
//! nearest to `G`, which is the optimal capture point (the invader runs straight to it,
//! the defender meets it there).
//!
//! ## The boundary ([`BoundaryModel::Spec`], the default)
//!
//! One curve per speed scenario (docs/MODEL.md, "Optimal strategy"):
//!
//! | scenario | boundary | capture radius |
//! |---|---|---|
//! | equal speeds | perpendicular bisector of `I`–`D` ([`Boundary::Bisector`]) | ignored |
//! | superior defender | Apollonius circle around `I` ([`Boundary::Apollonius`]) | ignored |
//! | superior invader, `rho > 0` | Cartesian oval around `D` ([`Boundary::CartesianOval`], eq. 16–18) | used |
//! | superior invader, `rho = 0` | Apollonius circle around `D` (the oval's limit) | — |
//!
//! The bisector and the Apollonius circle treat capture as meeting (`rho = 0`), as in the
//! paper and its references; [`BoundaryModel::RhoAware`] uses the capture radius in every
//! scenario instead (the whole Cartesian-oval family: for equal speeds a hyperbola branch
//! around the invader, for a superior defender an oval around the invader).
//!
//! In both models an invader that starts inside the capture disc (`|I - D| <= rho`) is
//! captured at once where it stands ([`Boundary::Captured`]). The goal is a point: the
//! goal radius of the game is not part of this model.
//!
//! ## The Cartesian oval (eq. 16–18)
//!
//! In polar coordinates `P = I + R (cos(eta + phi), sin(eta + phi))` around the invader,
//! with `eta` the bearing from the invader to the defender (the paper's "line of sight";
//! `phi` is measured from the direction `I -> D`, otherwise eq. 17's sign of `cos phi`
//! would flip), squaring `|P - D| = rho + lambda R` gives
//! `(1 - lambda^2) R^2 - 2 (lambda rho + d cos phi) R + (d^2 - rho^2) = 0`,
//! `R = (lambda rho + d cos phi -+ sqrt((lambda rho + d cos phi)^2 - (1 - lambda^2)(d^2 - rho^2))) / (1 - lambda^2)`
//! (eq. 17 with the bracket the paper lost). Squaring adds no spurious points
//! (`rho + lambda R >= 0`). For `lambda < 1` and `d > rho` both roots have the sign of
//! `lambda rho + d cos phi`, so real positive roots need
//! `lambda rho + d cos phi >= sqrt((1 - lambda^2)(d^2 - rho^2))`, that is `|phi| <= phi_i`
//! with `cos phi_i = (sqrt((1 - lambda^2)(d^2 - rho^2)) - lambda rho) / d` (eq. 18). The
//! closed oval is the `-` root (the side facing the invader) from `-phi_i` to `phi_i` and
//! the `+` root (the back side) on the way back; they meet where the rays from `I` touch
//! the oval. With `d <= rho` the `-` root is not positive, the `+` root alone covers every
//! direction, and the invader is inside the oval: already captured.
//!
//! The library draws and searches the oval in polar coordinates around the *defender*
//! instead, where every ray meets it exactly once (along a ray from `D`,
//! `|P - D| - rho - lambda |P - I|` increases strictly), which avoids the square-root
//! behaviour at `+-phi_i`; [`Boundary::paper_points`] traces eq. 16–18 for comparison.
//!
//! ## Example
//!
//! ```
//! use feint::optimal::{solve, BoundaryModel, Boundary};
//! use feint::Point;
//!
//! // The paper's test start, equal speeds, goal G1.
//! let s = solve(Point::new(5.0, 5.0), Point::new(30.0, 30.0), 1.0, 1.0, 1.0, Point::new(10.0, 40.0))?;
//! assert!(!s.invader_wins);
//! let p = s.capture_point.ok_or("the defender captures")?;
//! assert!((p - Point::new(2.5, 32.5)).norm() < 1e-9);
//! assert!(matches!(s.boundary, Boundary::Bisector { .. }));
//! // The curve, clipped to the field, for drawing.
//! let pieces = s.boundary.clipped_to_field(64);
//! assert_eq!(pieces.len(), 1);
//!
//! // The same with the capture radius taken into account: a hyperbola branch.
//! let r = feint::optimal::solve_with(
//!     Point::new(5.0, 5.0), Point::new(30.0, 30.0), 1.0, 1.0, 1.0, Point::new(10.0, 40.0),
//!     BoundaryModel::RhoAware,
//! )?;
//! assert!(matches!(r.boundary, Boundary::CartesianOval { .. }));
//! # Ok::<(), String>(())
//! ```
//!
//! ## Code map
//! - `boundary.rs`: the dominance boundary and the optimal capture point;
//! - `oval.rs`: the Cartesian oval;
//! - `clip.rs`: clipping curves to a window;
//! - `minimise.rs`: the nearest-point search for the curves with no closed form.
//!
//! ## References
//! - Paper §4.3 and eq. 16–18; docs/MODEL.md, "Optimal strategy".

mod boundary;
mod clip;
mod minimise;
mod oval;

pub use boundary::{Boundary, OPEN_EXTENT};
pub use clip::Rect;

use serde::{Deserialize, Serialize};

use crate::game::{dist, Point, Speeds, Start, CAPTURE_RADIUS};

/// Largest accepted coordinate magnitude and capture radius; keeps every derived quantity
/// finite.
pub const MAX_COORD: f64 = 1e9;
/// Smallest accepted speed.
pub const MIN_SPEED: f64 = 1e-9;
/// Largest accepted speed.
pub const MAX_SPEED: f64 = 1e9;

/// Which boundary family [`solve_with`] uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BoundaryModel {
    /// The model of docs/MODEL.md, "Optimal strategy": bisector (equal speeds) and Apollonius circle (superior defender) ignore the
    /// capture radius; a superior invader gets the Cartesian oval.
    #[default]
    Spec,
    /// The capture radius counts in every scenario: `|P - D| - rho = lambda |P - I|`
    /// (hyperbola branch for equal speeds, oval around the invader for a superior defender,
    /// oval around the defender for a superior invader; bisector and circles when `rho = 0`).
    RhoAware,
}

impl BoundaryModel {
    pub fn name(self) -> &'static str {
        match self {
            BoundaryModel::Spec => "spec",
            BoundaryModel::RhoAware => "rho-aware",
        }
    }

    pub fn parse(s: &str) -> Result<BoundaryModel, String> {
        match s {
            "spec" => Ok(BoundaryModel::Spec),
            "rho-aware" => Ok(BoundaryModel::RhoAware),
            _ => Err(format!(
                "unknown boundary model {s:?}: expected spec or rho-aware"
            )),
        }
    }
}

/// The optimal play of one configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Solution {
    pub model: BoundaryModel,
    /// The boundary of the invader's dominance region.
    pub boundary: Boundary,
    /// The goal lies in the invader's dominance region: the invader reaches it first.
    pub invader_wins: bool,
    /// The invader starts inside the capture disc (`|I - D| <= rho`).
    pub captured_at_start: bool,
    /// Where the defender captures the invader under optimal play (the point of the
    /// boundary nearest to the goal; the invader's start when captured at the start);
    /// `None` when the invader wins.
    pub capture_point: Option<Point>,
    /// `|capture_point - I| / v_I`.
    pub time_to_capture: Option<f64>,
    /// `|capture_point - G|`, the invader's payoff (smaller is better for it).
    pub capture_distance_to_goal: Option<f64>,
    /// `|G - I| / v_I`, the invader's time to the goal when unopposed.
    pub invader_time_to_goal: f64,
}

fn check_point(name: &str, p: &Point) -> Result<(), String> {
    let ok = |v: f64| v.is_finite() && v.abs() <= MAX_COORD;
    if ok(p.x) && ok(p.y) {
        Ok(())
    } else {
        Err(format!(
            "optimal: {name} ({}, {}) must be finite with coordinates within +-{MAX_COORD:e}",
            p.x, p.y
        ))
    }
}

fn check_speed(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && (MIN_SPEED..=MAX_SPEED).contains(&v) {
        Ok(())
    } else {
        Err(format!(
            "optimal: {name} speed {v} must be finite and in [{MIN_SPEED:e}, {MAX_SPEED:e}]"
        ))
    }
}

impl Boundary {
    /// The boundary for point agents at `invader` and `defender` with speeds `v_invader`,
    /// `v_defender` and capture radius `rho`, in the given model (see the module docs).
    pub fn new(
        invader: Point,
        defender: Point,
        v_invader: f64,
        v_defender: f64,
        rho: f64,
        model: BoundaryModel,
    ) -> Result<Boundary, String> {
        check_point("invader", &invader)?;
        check_point("defender", &defender)?;
        check_speed("invader", v_invader)?;
        check_speed("defender", v_defender)?;
        if !(rho.is_finite() && (0.0..=MAX_COORD).contains(&rho)) {
            return Err(format!(
                "optimal: capture radius {rho} must be finite and in [0, {MAX_COORD:e}]"
            ));
        }
        let d = dist(&invader, &defender);
        if d <= rho {
            return Ok(Boundary::Captured { at: invader });
        }
        let lambda = v_defender / v_invader;
        let rho_used = match model {
            BoundaryModel::Spec if v_defender >= v_invader => 0.0,
            _ => rho,
        };
        if rho_used > 0.0 {
            return Ok(Boundary::CartesianOval {
                invader,
                defender,
                lambda,
                rho: rho_used,
            });
        }
        if v_invader == v_defender {
            let normal = crate::game::unit(&(defender - invader)).ok_or_else(|| {
                format!(
                    "optimal: the invader and the defender are too close ({d:e}) for a bisector"
                )
            })?;
            return Ok(Boundary::Bisector {
                invader,
                defender,
                midpoint: (invader + defender) * 0.5,
                normal,
            });
        }
        // 1 / (lambda^2 - 1) from the speeds, without cancellation.
        let k = v_invader * v_invader / ((v_defender - v_invader) * (v_defender + v_invader));
        let centre = invader + (invader - defender) * k;
        let radius = lambda * d * k.abs();
        if !(centre.x.is_finite() && centre.y.is_finite() && radius.is_finite()) {
            return Err("optimal: the Apollonius circle overflows for these speeds".into());
        }
        Ok(Boundary::Apollonius {
            invader,
            defender,
            lambda,
            centre,
            radius,
        })
    }
}

/// [`solve_with`] in the model of docs/MODEL.md ([`BoundaryModel::Spec`]).
pub fn solve(
    invader: Point,
    defender: Point,
    v_invader: f64,
    v_defender: f64,
    rho: f64,
    goal: Point,
) -> Result<Solution, String> {
    solve_with(
        invader,
        defender,
        v_invader,
        v_defender,
        rho,
        goal,
        BoundaryModel::Spec,
    )
}

/// The optimal play for point agents: the boundary, whether the invader wins and, if not,
/// the optimal capture point. Inputs are validated: finite, coordinates and `rho` within
/// [`MAX_COORD`], speeds within [`MIN_SPEED`]..[`MAX_SPEED`], `rho >= 0`.
pub fn solve_with(
    invader: Point,
    defender: Point,
    v_invader: f64,
    v_defender: f64,
    rho: f64,
    goal: Point,
    model: BoundaryModel,
) -> Result<Solution, String> {
    check_point("goal", &goal)?;
    let boundary = Boundary::new(invader, defender, v_invader, v_defender, rho, model)?;
    let invader_time_to_goal = dist(&invader, &goal) / v_invader;
    let captured_at_start = matches!(boundary, Boundary::Captured { .. });
    let invader_wins = !captured_at_start && boundary.invader_dominates(&goal);
    let capture_point = if invader_wins {
        None
    } else if captured_at_start {
        Some(invader)
    } else {
        Some(boundary.closest_point(&goal))
    };
    Ok(Solution {
        model,
        boundary,
        invader_wins,
        captured_at_start,
        capture_point,
        time_to_capture: capture_point.map(|p| dist(&p, &invader) / v_invader),
        capture_distance_to_goal: capture_point.map(|p| dist(&p, &goal)),
        invader_time_to_goal,
    })
}

/// [`solve_for_with`] in the model of docs/MODEL.md ([`BoundaryModel::Spec`]).
pub fn solve_for(speeds: Speeds, start: &Start, goal_index: usize) -> Result<Solution, String> {
    solve_for_with(speeds, start, goal_index, BoundaryModel::Spec)
}

/// The optimal play from a game start: the agents' positions, the scenario's speeds, the
/// game's capture radius ([`CAPTURE_RADIUS`]) and `start.goals[goal_index]` (0-based).
pub fn solve_for_with(
    speeds: Speeds,
    start: &Start,
    goal_index: usize,
    model: BoundaryModel,
) -> Result<Solution, String> {
    let goal = start.goals.get(goal_index).ok_or_else(|| {
        format!(
            "optimal: goal index {goal_index} out of range for {} goals",
            start.goals.len()
        )
    })?;
    let (vi, vd) = speeds.values();
    solve_with(
        start.invader.pos,
        start.defender.pos,
        vi,
        vd,
        CAPTURE_RADIUS,
        *goal,
        model,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_names_round_trip() {
        for m in [BoundaryModel::Spec, BoundaryModel::RhoAware] {
            assert_eq!(BoundaryModel::parse(m.name()), Ok(m));
        }
        assert!(BoundaryModel::parse("x").is_err());
    }

    #[test]
    fn validation_messages() {
        let p = Point::new(1.0, 2.0);
        let e = solve(p, Point::new(f64::NAN, 0.0), 1.0, 1.0, 1.0, p).expect_err("invalid");
        assert!(e.contains("defender"), "{e}");
        let e = solve(p, Point::new(9.0, 0.0), 0.0, 1.0, 1.0, p).expect_err("invalid");
        assert!(e.contains("invader speed"), "{e}");
        let e = solve(p, Point::new(9.0, 0.0), 1.0, 1.0, -1.0, p).expect_err("invalid");
        assert!(e.contains("capture radius"), "{e}");
        let e = solve_for(Speeds::Equal, &Start::test(0), 3).expect_err("invalid");
        assert!(e.contains("goal index 3"), "{e}");
    }

    #[test]
    fn captured_at_start() {
        let s = solve(
            Point::new(1.0, 1.0),
            Point::new(1.5, 1.0),
            1.1,
            1.0,
            1.0,
            Point::new(40.0, 40.0),
        )
        .expect("valid");
        assert!(s.captured_at_start && !s.invader_wins);
        assert_eq!(s.capture_point, Some(Point::new(1.0, 1.0)));
        assert_eq!(s.time_to_capture, Some(0.0));
    }

    #[test]
    fn superior_invader_without_radius_is_a_circle_around_the_defender() {
        let b = Boundary::new(
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            2.0,
            1.0,
            0.0,
            BoundaryModel::Spec,
        )
        .expect("valid");
        let Boundary::Apollonius { centre, radius, .. } = b else {
            panic!("{b:?}")
        };
        // |P - D| = |P - I| / 2 on the axis: P = (20/3, 0) and (20, 0).
        assert!((centre - Point::new(40.0 / 3.0, 0.0)).norm() < 1e-12);
        assert!((radius - 20.0 / 3.0).abs() < 1e-12);
        assert!(b.invader_dominates(&Point::new(0.0, 5.0)));
        assert!(!b.invader_dominates(&Point::new(12.0, 0.0)));
    }
}
