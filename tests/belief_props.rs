//! Property tests of the belief models: any walk of the cars, any goals, any parameters.

use feint::belief::{Belief, Defender, Model, Scene};
use feint::game::{Point, Speeds};
use proptest::prelude::*;

fn defender() -> impl Strategy<Value = Defender> {
    prop_oneof![
        Just(Defender::DistanceDecrease),
        (0.0f64..20.0).prop_map(|tau| Defender::Smoothed { tau }),
        ((0.0f64..50.0), (0.0f64..=1.0))
            .prop_map(|(kappa, forget)| Defender::Bayes { kappa, forget }),
        Just(Defender::Guard),
    ]
}

fn speeds() -> impl Strategy<Value = Speeds> {
    prop_oneof![
        Just(Speeds::Equal),
        Just(Speeds::SuperiorInvader),
        Just(Speeds::SuperiorDefender)
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (0.0f64..50.0, 0.0f64..50.0).prop_map(|(x, y)| Point::new(x, y))
}

fn check(model: &Model, belief: usize, n: usize) -> Result<(), TestCaseError> {
    prop_assert!(belief < n, "belief {belief} with {n} goals");
    prop_assert_eq!(belief, model.current());
    if let Some(p) = model.posterior() {
        prop_assert_eq!(p.len(), n);
        prop_assert!(p.iter().all(|x| x.is_finite() && (0.0..=1.0).contains(x)));
        let s: f64 = p.iter().sum();
        prop_assert!((s - 1.0).abs() < 1e-12, "posterior sums to {s}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn beliefs_are_goal_indices_and_the_posterior_sums_to_one(
        d in defender(), s in speeds(),
        goals in proptest::collection::vec(point(), 1..=3),
        start in (point(), point()),
        // Steps of the invader (often standing still or on a goal) and of the defender.
        steps in proptest::collection::vec(
            ((-1.2f64..1.2, -1.2f64..1.2), (-1.2f64..1.2, -1.2f64..1.2), 0u8..8), 1..150),
    ) {
        let mut m = d.model(s);
        let (mut i, mut p) = start;
        let b = m.reset(&Scene::new(i, p, &goals));
        check(&m, b, goals.len())?;
        for ((dx, dy), (ex, ey), k) in steps {
            match k {
                0 => {}
                1 => i = goals[0],
                _ => i = Point::new(i.x + dx, i.y + dy),
            }
            p = Point::new(p.x + ex, p.y + ey);
            let b = m.update(&Scene::new(i, p, &goals));
            check(&m, b, goals.len())?;
        }
    }

    #[test]
    fn the_parser_never_panics_and_canonical_forms_round_trip(text in ".{0,40}", d in defender()) {
        if let Err(e) = Defender::parse(&text) {
            prop_assert!(!e.is_empty() && !e.contains('\n'));
        }
        let canon = d.to_string();
        prop_assert_eq!(Defender::parse(&canon).map_err(TestCaseError::fail)?, d);
    }
}
