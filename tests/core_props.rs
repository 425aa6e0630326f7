//! Property tests of the game and the fuzzy core: thousands of random cases.

use feint::fuzzy::{Grid, Partition};
use feint::game::{
    clip_steer, Action, Game, Outcome, Point, Pose, Speeds, Start, FIELD, MAX_STEER,
};
use feint::rng::rng_from_seed;
use proptest::prelude::*;
use std::f64::consts::PI;

fn speeds() -> impl Strategy<Value = Speeds> {
    prop_oneof![
        Just(Speeds::Equal),
        Just(Speeds::SuperiorInvader),
        Just(Speeds::SuperiorDefender)
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn agents_stay_in_the_field_and_headings_stay_wrapped(
        seed in any::<u64>(), s in speeds(),
        steers in proptest::collection::vec((-3.0f64..3.0, -3.0f64..3.0), 1..200),
    ) {
        let mut rng = rng_from_seed(seed);
        let start = Start::random_with_test_goals(&mut rng);
        let mut g = Game::new(s, &start);
        for (a, b) in steers {
            g.step(Action { invader_steer: a, defender_steer: b, invader_goal: 0, defender_goal: 1 });
            for p in [&g.invader, &g.defender] {
                prop_assert!((0.0..=FIELD).contains(&p.pos.x) && (0.0..=FIELD).contains(&p.pos.y));
                prop_assert!(p.heading > -PI && p.heading <= PI);
            }
            if g.is_over() { break; }
        }
    }

    #[test]
    fn steering_is_clipped(theta in proptest::num::f64::ANY) {
        let c = clip_steer(theta);
        prop_assert!((-MAX_STEER..=MAX_STEER).contains(&c));
        if theta.is_finite() && theta.abs() <= MAX_STEER { prop_assert_eq!(c, theta); }
    }

    #[test]
    fn one_step_turns_at_most_the_clipped_rate(h in -PI..PI, theta in -10.0f64..10.0, s in speeds()) {
        let start = Start { invader: Pose::new(25.0, 25.0, h), defender: Pose::new(45.0, 5.0, 0.0), goals: vec![Point::new(5.0, 45.0)], true_goal: 0 };
        let mut g = Game::new(s, &start);
        g.advance(theta, 0.0);
        let (vi, _) = s.values();
        let turned = feint::game::wrap_angle(g.invader.heading - h).abs();
        prop_assert!(turned <= vi * MAX_STEER / 0.3 * 0.1 + 1e-12);
    }

    #[test]
    fn capture_is_reported_before_invasion(dx in 0.05f64..0.9, gap in 0.0f64..0.15) {
        // The invader reaches its goal in this step and the defender is within capture
        // radius after it: capture wins.
        let start = Start {
            invader: Pose::new(20.0, 20.0, 0.0),
            defender: Pose::new(20.1 + 1.0 - gap + 0.1, 20.0, PI),
            goals: vec![Point::new(20.1 + dx, 20.0)],
            true_goal: 0,
        };
        let mut g = Game::new(Speeds::Equal, &start);
        let out = g.advance(0.0, 0.0);
        prop_assert_eq!(out, Some(Outcome::Capture));
    }

    #[test]
    fn memberships_sum_to_one(lo in -100.0f64..100.0, w in 0.1f64..200.0, k in 2u32..12, x in -500.0f64..500.0) {
        let p = Partition::new(lo, lo + w, k).expect("valid");
        let mu = p.memberships(x);
        let sum: f64 = mu.iter().sum();
        prop_assert!((sum - 1.0).abs() < 1e-12);
        prop_assert!(mu.iter().all(|&m| (0.0..=1.0).contains(&m)));
        prop_assert!(mu.iter().filter(|&&m| m > 0.0).count() <= 2);
    }

    #[test]
    fn firing_strengths_sum_to_one_and_sparse_equals_dense(
        k in 2u32..6, n in 1usize..5, xs in proptest::collection::vec(-80.0f64..80.0, 4), seed in any::<u64>(),
    ) {
        let ranges: Vec<(f64, f64)> = (0..n).map(|j| (-50.0 + j as f64, 40.0 + 3.0 * j as f64)).collect();
        let g = Grid::uniform(&ranges, k).expect("grid");
        let x = &xs[..n];
        let f = g.fire(x);
        prop_assert!(f.len <= 1 << n);
        let s: f64 = f.pairs().map(|(_, p)| p).sum();
        prop_assert!((s - 1.0).abs() < 1e-12);
        let mut r = rng_from_seed(seed);
        let w: Vec<f64> = (0..g.rule_count()).map(|_| feint::rng::uniform(&mut r, -3.0, 3.0)).collect();
        let dense: f64 = g.dense_strengths(x).iter().zip(&w).map(|(a, b)| a * b).sum();
        prop_assert!((f.dot(&w) - dense).abs() < 1e-9);
        if n == 4 {
            let x4 = [x[0], x[1], x[2], x[3]];
            prop_assert!((g.dot4(&w, &x4) - dense).abs() < 1e-9);
        }
    }
}
