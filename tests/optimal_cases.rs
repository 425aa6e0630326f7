//! Hand-computed cases of the optimal strategy (docs/MODEL.md, "Optimal strategy") from the paper's test start.

use feint::game::{test_goals, Speeds, Start, CAPTURE_RADIUS};
use feint::optimal::{solve, solve_for, solve_for_with, solve_with, Boundary, BoundaryModel, Rect};
use feint::Point;

const I: Point = Point::new(5.0, 5.0);
const D: Point = Point::new(30.0, 30.0);

fn close(a: &Point, b: &Point, tol: f64) -> bool {
    (a - b).norm() <= tol
}

#[test]
fn equal_speeds_bisector_is_x_plus_y_35() {
    let want = [
        Point::new(2.5, 32.5),
        Point::new(17.5, 17.5),
        Point::new(32.5, 2.5),
    ];
    for (g, w) in test_goals().iter().zip(want) {
        let s = solve(I, D, 1.0, 1.0, 1.0, *g).expect("valid");
        let Boundary::Bisector {
            midpoint, normal, ..
        } = s.boundary
        else {
            panic!("{:?}", s.boundary)
        };
        assert!(close(&midpoint, &Point::new(17.5, 17.5), 1e-12));
        assert!(close(&normal, &(Point::new(1.0, 1.0) / 2f64.sqrt()), 1e-12));
        // Every sampled point is on x + y = 35.
        for p in s.boundary.sample(50) {
            assert!((p.x + p.y - 35.0).abs() < 1e-9, "{p:?}");
        }
        assert!(!s.invader_wins && !s.captured_at_start);
        let p = s.capture_point.expect("captured");
        assert!(close(&p, &w, 1e-12), "{p:?} vs {w:?}");
        let t = s.time_to_capture.expect("captured");
        assert!((t - (p - I).norm()).abs() < 1e-12);
        assert!((s.capture_distance_to_goal.expect("captured") - (p - g).norm()).abs() < 1e-12);
    }
    // The field clip of the bisector runs from (0, 35) to (35, 0).
    let s = solve(I, D, 1.0, 1.0, 1.0, Point::new(25.0, 25.0)).expect("valid");
    let pieces = s.boundary.clipped(8, &Rect::FIELD);
    assert_eq!(pieces.len(), 1);
    let (a, b) = (pieces[0][0], pieces[0][8]);
    let ends = [a, b];
    assert!(
        ends.iter().any(|p| close(p, &Point::new(0.0, 35.0), 1e-9)),
        "{ends:?}"
    );
    assert!(
        ends.iter().any(|p| close(p, &Point::new(35.0, 0.0), 1e-9)),
        "{ends:?}"
    );
    // A goal on the invader's side of the line is lost.
    let s = solve(I, D, 1.0, 1.0, 1.0, Point::new(10.0, 20.0)).expect("valid");
    assert!(s.invader_wins && s.capture_point.is_none() && s.time_to_capture.is_none());
}

#[test]
fn superior_defender_apollonius_by_hand() {
    // lambda = 1.1, lambda^2 - 1 = 0.21: centre I + (I - D) / 0.21 = -2395 / 21 per axis,
    // radius 1.1 * 25 sqrt 2 / 0.21 = (2750 / 21) sqrt 2.
    let c = -2395.0 / 21.0;
    let r = 2750.0 / 21.0 * 2f64.sqrt();
    let s = solve(I, D, 1.0, 1.1, 1.0, Point::new(25.0, 25.0)).expect("valid");
    let Boundary::Apollonius {
        centre,
        radius,
        lambda,
        ..
    } = s.boundary
    else {
        panic!("{:?}", s.boundary)
    };
    assert!(close(&centre, &Point::new(c, c), 1e-9), "{centre:?}");
    assert!((radius - r).abs() < 1e-9, "{radius}");
    assert!((lambda - 1.1).abs() < 1e-15);
    // The circle crosses segment I-D at I + (D - I) / (1 + lambda).
    let x = 5.0 + 25.0 / 2.1;
    assert!((s.boundary.margin(&Point::new(x, x))).abs() < 1e-9);
    for g in test_goals() {
        let s = solve(I, D, 1.0, 1.1, 1.0, g).expect("valid");
        let want = Point::new(c, c) + (g - Point::new(c, c)).normalize() * r;
        let p = s.capture_point.expect("captured");
        assert!(close(&p, &want, 1e-9), "{p:?} vs {want:?}");
        // |P - D| = 1.1 |P - I|: both arrive at the same time.
        assert!(((p - D).norm() / 1.1 - (p - I).norm()).abs() < 1e-9);
    }
    for p in s.boundary.sample(360) {
        assert!(
            ((p - D).norm() - 1.1 * (p - I).norm()).abs() < 1e-9,
            "{p:?}"
        );
    }
    assert!(s.boundary.invader_dominates(&I) && !s.boundary.invader_dominates(&D));
}

#[test]
fn superior_invader_oval_points_satisfy_the_equation() {
    let lambda = 1.0 / 1.1;
    let rho = CAPTURE_RADIUS;
    let s = solve(I, D, 1.1, 1.0, rho, Point::new(25.0, 25.0)).expect("valid");
    assert!(matches!(s.boundary, Boundary::CartesianOval { .. }));
    let residual = |p: &Point| (p - D).norm() - rho - lambda * (p - I).norm();
    let pts = s.boundary.sample(2000);
    assert_eq!(pts.first(), pts.last());
    for p in &pts {
        assert!(residual(p).abs() < 1e-9, "{p:?}: {}", residual(p));
    }
    // Eq. 16-18 as the paper writes them (bracket restored) trace the same curve.
    let paper = s.boundary.paper_points(1000);
    assert!(paper.len() > 1000);
    for p in &paper {
        assert!(residual(p).abs() < 1e-9, "{p:?}: {}", residual(p));
    }
    // On segment I-D the oval is at I + (d - rho) / (1 + lambda) along it, behind D at
    // (d + rho) / (1 - lambda).
    let d = (D - I).norm();
    let e = (D - I) / d;
    for q in [
        I + e * ((d - rho) / (1.0 + lambda)),
        I + e * ((d + rho) / (1.0 - lambda)),
    ] {
        assert!(residual(&q).abs() < 1e-9);
        assert!(close(&s.boundary.closest_point(&q), &q, 1e-9));
    }
    // Eq. 18: at +-phi_i the two roots of eq. 17 meet (the ray from I touches the oval).
    let phi_i = s.boundary.paper_half_angle().expect("d > rho");
    let (rn, rf) = s
        .boundary
        .paper_radii(phi_i * (1.0 - 1e-12))
        .expect("inside the cone");
    assert!((rn - rf).abs() < 1e-3 * rf, "{rn} {rf}");
    assert!(s.boundary.paper_radii(phi_i * (1.0 + 1e-6)).is_none());
    let k = ((1.0 - lambda * lambda) * (d * d - rho * rho)).sqrt();
    assert!((libm::cos(phi_i) - (k - lambda * rho) / d).abs() < 1e-12);
}

#[test]
fn oval_without_radius_is_the_apollonius_circle() {
    // A CartesianOval with rho = 0 must agree with the closed-form circle.
    let (i, d) = (Point::new(12.0, 7.0), Point::new(31.0, 22.0));
    let circle = solve(i, d, 1.1, 1.0, 0.0, Point::new(0.0, 0.0))
        .expect("valid")
        .boundary;
    assert!(matches!(circle, Boundary::Apollonius { .. }));
    let oval = Boundary::CartesianOval {
        invader: i,
        defender: d,
        lambda: 1.0 / 1.1,
        rho: 0.0,
    };
    for k in 0..50 {
        let g = Point::new((k * 7 % 50) as f64 + 0.3, (k * 13 % 50) as f64 + 0.1);
        let (a, b) = (circle.closest_point(&g), oval.closest_point(&g));
        assert!(close(&a, &b, 1e-9), "{g:?}: {a:?} vs {b:?}");
        assert_eq!(circle.invader_dominates(&g), oval.invader_dominates(&g));
    }
}

#[test]
fn rho_aware_family_points_satisfy_the_equation() {
    for (vi, vd) in [(1.0, 1.0), (1.0, 1.1), (1.1, 1.0)] {
        let b = Boundary::new(I, D, vi, vd, 1.0, BoundaryModel::RhoAware).expect("valid");
        let lambda = vd / vi;
        assert!(matches!(b, Boundary::CartesianOval { .. }), "{b:?}");
        assert_eq!(b.is_closed(), vi != vd);
        let pts = b.sample(1500);
        assert!(pts.len() > 1000);
        for p in &pts {
            let r = (p - D).norm() - 1.0 - lambda * (p - I).norm();
            assert!(
                r.abs() < 1e-9 * (1.0 + (p - I).norm()),
                "{vi} {vd} {p:?}: {r}"
            );
        }
        for piece in b.clipped_to_field(1500) {
            for p in piece {
                assert!(
                    (-1e-9..=50.0 + 1e-9).contains(&p.x) && (-1e-9..=50.0 + 1e-9).contains(&p.y)
                );
            }
        }
        // The invader starts in its region, the defender does not.
        assert!(b.invader_dominates(&I) && !b.invader_dominates(&D));
    }
}

#[test]
fn dominance_flips_across_every_boundary() {
    let cases = [
        (1.0, 1.0, BoundaryModel::Spec),
        (1.0, 1.1, BoundaryModel::Spec),
        (1.1, 1.0, BoundaryModel::Spec),
        (1.0, 1.0, BoundaryModel::RhoAware),
        (1.0, 1.1, BoundaryModel::RhoAware),
    ];
    for (vi, vd, model) in cases {
        let b = Boundary::new(I, D, vi, vd, 1.0, model).expect("valid");
        for p in b.sample(400) {
            if (p - I).norm() > 200.0 {
                continue;
            }
            // The margin's gradient points into the invader's region.
            let h = 1e-6;
            let gx = (b.margin(&(p + Point::new(h, 0.0))) - b.margin(&(p - Point::new(h, 0.0))))
                / (2.0 * h);
            let gy = (b.margin(&(p + Point::new(0.0, h))) - b.margin(&(p - Point::new(0.0, h))))
                / (2.0 * h);
            let n = Point::new(gx, gy).normalize();
            let eps = 1e-4;
            assert!(
                b.invader_dominates(&(p + n * eps)),
                "{model:?} {vi} {vd} {p:?}"
            );
            assert!(
                !b.invader_dominates(&(p - n * eps)),
                "{model:?} {vi} {vd} {p:?}"
            );
            assert!(b.margin(&p).abs() < 1e-9);
            // A point on the boundary is its own nearest point, and belongs to the defender.
            assert!(
                close(&b.closest_point(&p), &p, 1e-7),
                "{model:?} {vi} {vd} {p:?}"
            );
        }
    }
}

#[test]
fn goal_on_the_boundary_is_captured_there() {
    let g = Point::new(20.0, 15.0); // x + y = 35
    let s = solve(I, D, 1.0, 1.0, 1.0, g).expect("valid");
    assert!(!s.invader_wins);
    assert!(close(&s.capture_point.expect("captured"), &g, 1e-12));
    assert!(s.capture_distance_to_goal.expect("captured") < 1e-12);
}

#[test]
fn solve_for_uses_the_game_constants() {
    for speeds in Speeds::ALL {
        let (vi, vd) = speeds.values();
        for k in 0..3 {
            for model in [BoundaryModel::Spec, BoundaryModel::RhoAware] {
                let a = solve_for_with(speeds, &Start::test(0), k, model).expect("valid");
                let b = solve_with(I, D, vi, vd, CAPTURE_RADIUS, test_goals()[k], model)
                    .expect("valid");
                assert_eq!(a, b);
            }
            assert_eq!(
                solve_for(speeds, &Start::test_single(k), 0),
                solve_for(speeds, &Start::test(0), k)
            );
        }
    }
}

/// The table of the report: optimal capture points from the test start, rho = 1, for both
/// models (run with `--nocapture` to see it). Every case is a capture.
#[test]
fn nine_test_cases() {
    for model in [BoundaryModel::Spec, BoundaryModel::RhoAware] {
        println!("model {}", model.name());
        for speeds in Speeds::ALL {
            for k in 0..3 {
                let s = solve_for_with(speeds, &Start::test(0), k, model).expect("valid");
                let p = s.capture_point.expect("every test case is a capture");
                assert!(p.x.is_finite() && p.y.is_finite());
                // The invader and the defender's capture disc arrive together.
                let b = &s.boundary;
                assert!(b.margin(&p).abs() < 1e-9);
                println!(
                    "  {:<17} G{} capture ({:.4}, {:.4})  t = {:.3} s  |P - G| = {:.4}",
                    speeds.name(),
                    k + 1,
                    p.x,
                    p.y,
                    s.time_to_capture.unwrap_or(f64::NAN),
                    s.capture_distance_to_goal.unwrap_or(f64::NAN)
                );
            }
        }
    }
    // By symmetry about y = x, G1 and G3 mirror each other and G2 lies on the axis.
    for model in [BoundaryModel::Spec, BoundaryModel::RhoAware] {
        for speeds in Speeds::ALL {
            let p1 = solve_for_with(speeds, &Start::test(0), 0, model)
                .expect("valid")
                .capture_point
                .expect("c");
            let p2 = solve_for_with(speeds, &Start::test(0), 1, model)
                .expect("valid")
                .capture_point
                .expect("c");
            let p3 = solve_for_with(speeds, &Start::test(0), 2, model)
                .expect("valid")
                .capture_point
                .expect("c");
            assert!(
                close(&p1, &Point::new(p3.y, p3.x), 1e-7),
                "{speeds} {p1:?} {p3:?}"
            );
            assert!((p2.x - p2.y).abs() < 1e-7, "{speeds} {p2:?}");
        }
    }
}

/// The oval's nearest point to 1e-9: on the curve, the segment to the goal normal to it,
/// and no point of a 20,000-point sampling closer.
#[test]
fn oval_closest_point_is_accurate() {
    let cases = [
        (1.1, 1.0, BoundaryModel::Spec),
        (2.0, 1.0, BoundaryModel::Spec),
        (1.0, 1.0, BoundaryModel::RhoAware),
        (1.0, 1.1, BoundaryModel::RhoAware),
    ];
    for (vi, vd, model) in cases {
        let b = Boundary::new(I, D, vi, vd, 1.0, model).expect("valid");
        let dense = b.sample(20_000);
        for k in 0..40 {
            let g = Point::new((k * 17 % 50) as f64 + 0.37, (k * 29 % 50) as f64 + 0.61);
            let p = b.closest_point(&g);
            assert!(b.margin(&p).abs() < 1e-10, "{vi} {vd} {g:?}");
            let dp = (p - g).norm();
            let best = dense
                .iter()
                .map(|q| (q - g).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(dp <= best + 1e-9, "{vi} {vd} {g:?}: {dp} > {best}");
            if dp > 1e-6 {
                let lambda = vd / vi;
                let grad = (p - D).normalize() - (p - I).normalize() * lambda;
                let u = (p - g) / dp;
                let cross = grad.normalize().perp(&u);
                assert!(cross.abs() < 1e-9, "{vi} {vd} {g:?}: not normal ({cross})");
            }
        }
    }
}

#[test]
fn field_clip_of_a_large_circle_is_dense() {
    // The superior defender's circle has radius ~185; only a short arc crosses the field.
    let s = solve(I, D, 1.0, 1.1, 1.0, Point::new(25.0, 25.0)).expect("valid");
    let pieces = s.boundary.clipped_to_field(200);
    assert_eq!(pieces.len(), 1);
    assert!(pieces[0].len() >= 100, "{} points", pieces[0].len());
    for p in &pieces[0] {
        assert!((-1e-9..=50.0 + 1e-9).contains(&p.x) && (-1e-9..=50.0 + 1e-9).contains(&p.y));
        assert!(s.boundary.margin(p).abs() < 1e-3, "{p:?}");
    }
}
