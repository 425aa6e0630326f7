//! Property tests: the optimal-strategy solver never panics and returns finite numbers.

use feint::optimal::{solve_with, Boundary, BoundaryModel, Rect, MAX_COORD, MAX_SPEED, MIN_SPEED};
use feint::Point;
use proptest::prelude::*;

fn finite(p: &Point) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

/// Coordinates on the field's scale, far away, or anywhere allowed.
fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..60.0f64,
        1 => -MAX_COORD..MAX_COORD,
        1 => -1e-6..1e-6f64,
        1 => Just(0.0),
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (coord(), coord()).prop_map(|(x, y)| Point::new(x, y))
}

/// Speeds: the paper's, near-equal, or log-uniform over the whole allowed range.
fn speed() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => prop::sample::select(vec![1.0, 1.1, 1.0 + 1e-15, 1.0 - 1e-15, 0.9999999]),
        1 => (MIN_SPEED.ln()..MAX_SPEED.ln()).prop_map(f64::exp),
    ]
}

fn rho() -> impl Strategy<Value = f64> {
    prop_oneof![2 => Just(1.0), 1 => Just(0.0), 1 => 0.0..20.0f64, 1 => 0.0..MAX_COORD]
}

fn model() -> impl Strategy<Value = BoundaryModel> {
    prop_oneof![Just(BoundaryModel::Spec), Just(BoundaryModel::RhoAware)]
}

/// The defender: anywhere, on the invader, or a hair from it.
fn defender_for(i: Point) -> impl Strategy<Value = Point> {
    prop_oneof![
        3 => point().boxed(),
        1 => Just(i).boxed(),
        1 => (-1e-9..1e-9f64, -1e-9..1e-9f64).prop_map(move |(x, y)| i + Point::new(x, y)).boxed(),
        1 => (0.0..std::f64::consts::TAU).prop_map(move |a| i + Point::new(a.cos(), a.sin())).boxed(),
    ]
}

fn check_boundary(b: &Boundary) {
    for p in b.sample(64) {
        prop_assert_finite(&p);
    }
    for piece in b.clipped(64, &Rect::FIELD) {
        for p in piece {
            prop_assert_finite(&p);
        }
    }
    for p in b.paper_points(16) {
        prop_assert_finite(&p);
    }
}

fn prop_assert_finite(p: &Point) {
    assert!(finite(p), "non-finite point {p:?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn valid_inputs_give_finite_outputs(
        (i, d) in point().prop_flat_map(|i| (Just(i), defender_for(i))),
        g in point(), vi in speed(), vd in speed(), rho in rho(), model in model(),
    ) {
        let s = solve_with(i, d, vi, vd, rho, g, model).expect("inputs are in range");
        prop_assert!(s.invader_time_to_goal.is_finite());
        prop_assert_eq!(s.invader_wins, s.capture_point.is_none());
        prop_assert_eq!(s.capture_point.is_some(), s.time_to_capture.is_some());
        if let Some(p) = s.capture_point {
            prop_assert!(finite(&p));
            let t = s.time_to_capture.unwrap_or(f64::NAN);
            let dg = s.capture_distance_to_goal.unwrap_or(f64::NAN);
            prop_assert!(t.is_finite() && t >= 0.0 && dg.is_finite() && dg >= 0.0);
        }
        check_boundary(&s.boundary);
        prop_assert!(s.boundary.margin(&g).is_finite());
        prop_assert!(finite(&s.boundary.closest_point(&g)));
    }

    /// On the field's scale the answer is also right: the capture point is on the boundary
    /// and no farther from the goal than the invader's start (which the invader dominates).
    #[test]
    fn field_scale_invariants(
        i in (0.0..50.0f64, 0.0..50.0f64), d in (0.0..50.0f64, 0.0..50.0f64),
        g in (0.0..50.0f64, 0.0..50.0f64),
        vi in prop::sample::select(vec![1.0, 1.1, 2.0, 0.5]),
        vd in prop::sample::select(vec![1.0, 1.1, 2.0, 0.5]),
        rho in prop::sample::select(vec![0.0, 1.0, 3.0]), model in model(),
    ) {
        let (i, d, g) = (Point::new(i.0, i.1), Point::new(d.0, d.1), Point::new(g.0, g.1));
        let s = solve_with(i, d, vi, vd, rho, g, model).expect("valid");
        if s.captured_at_start {
            prop_assert_eq!(s.capture_point, Some(i));
        } else if let Some(p) = s.capture_point {
            prop_assert!(s.boundary.margin(&p).abs() < 1e-8, "margin {}", s.boundary.margin(&p));
            prop_assert!((p - g).norm() <= (i - g).norm() + 1e-9);
            prop_assert!(!s.boundary.invader_dominates(&g));
        } else {
            prop_assert!(s.boundary.invader_dominates(&g));
        }
    }

    /// A goal placed on the boundary is captured where it stands.
    #[test]
    fn goal_on_the_boundary(
        i in (0.0..50.0f64, 0.0..50.0f64), d in (0.0..50.0f64, 0.0..50.0f64),
        g in (0.0..50.0f64, 0.0..50.0f64),
        vi in prop::sample::select(vec![1.0, 1.1]), vd in prop::sample::select(vec![1.0, 1.1]),
        model in model(),
    ) {
        let (i, d, g) = (Point::new(i.0, i.1), Point::new(d.0, d.1), Point::new(g.0, g.1));
        let s = solve_with(i, d, vi, vd, 1.0, g, model).expect("valid");
        prop_assume!(!s.captured_at_start);
        let on = s.boundary.closest_point(&g);
        let t = solve_with(i, d, vi, vd, 1.0, on, model).expect("valid");
        if let Some(p) = t.capture_point {
            prop_assert!((p - on).norm() < 1e-6, "{:?} vs {:?}", p, on);
        } else {
            // Rounding may put the point a hair inside the invader's region.
            prop_assert!(t.boundary.margin(&on).abs() < 1e-9);
        }
    }

    /// Arbitrary f64 (NaN, infinities, huge values) never panic: either an error or finite.
    #[test]
    fn arbitrary_inputs_never_panic(
        xs in prop::array::uniform6(prop::num::f64::ANY),
        vi in prop::num::f64::ANY, vd in prop::num::f64::ANY, rho in prop::num::f64::ANY,
        model in model(),
    ) {
        let (i, d, g) = (Point::new(xs[0], xs[1]), Point::new(xs[2], xs[3]), Point::new(xs[4], xs[5]));
        match solve_with(i, d, vi, vd, rho, g, model) {
            Ok(s) => {
                prop_assert!(s.capture_point.iter().all(finite));
                check_boundary(&s.boundary);
            }
            Err(e) => prop_assert!(e.starts_with("optimal: "), "{}", e),
        }
    }
}
