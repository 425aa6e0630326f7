//! The web boundary in wasm (Node): the page's games (`PlayGame`, trained or greedy) play
//! from the test start to an end in rows of the documented layout, the core's parsed
//! files come as handles (`WebRuleBase`, `WebFronts`), bad arguments are errors with a
//! sentence.
#![cfg(target_arch = "wasm32")]

use feint::web::files::{WebFronts, WebRuleBase};
use feint::web::play::{PlayGame, ROW_LEN};
use wasm_bindgen_test::wasm_bindgen_test;

const LLPS: [(&str, &str); 3] = [
    ("equal", include_str!("../www/policies/llp-equal.json")),
    (
        "superior-invader",
        include_str!("../www/policies/llp-superior-invader.json"),
    ),
    (
        "superior-defender",
        include_str!("../www/policies/llp-superior-defender.json"),
    ),
];

/// Step the non-deceptive invader (always its true goal) to the end; every row.
fn rows_to_the_end(g: &mut PlayGame, goal: u32) -> Vec<Vec<f64>> {
    let mut rows = vec![g.row()];
    while g.outcome().is_none() {
        rows.push(g.step_goal(goal));
    }
    rows
}

#[wasm_bindgen_test]
fn baseline_games_play_to_their_end_in_rows() {
    for speeds in ["equal", "superior-invader", "superior-defender"] {
        for goal in 1..=3 {
            let mut g = PlayGame::baseline(speeds, goal).expect("valid game");
            assert!(g.outcome().is_none());
            let rows = rows_to_the_end(&mut g, goal);
            for (k, r) in rows.iter().enumerate() {
                assert_eq!(r.len(), ROW_LEN);
                assert!(
                    (r[0] - k as f64 * 0.1).abs() < 1e-9,
                    "row {k} is at t = {}",
                    r[0]
                );
                assert!((0.0..=50.0).contains(&r[1]) && (0.0..=50.0).contains(&r[2]));
                assert!((0.0..=50.0).contains(&r[4]) && (0.0..=50.0).contains(&r[5]));
                assert_eq!(r[7], goal as f64);
                assert!((1.0..=3.0).contains(&r[8]));
            }
            assert!(matches!(
                g.outcome().as_deref(),
                Some("capture" | "invasion" | "timeout")
            ));
            // A finished game takes no more steps.
            let last = rows[rows.len() - 1].clone();
            assert_eq!(g.step_goal(goal), last);
        }
    }
}

#[wasm_bindgen_test]
fn bad_arguments_are_errors() {
    assert!(PlayGame::baseline("fast", 1).is_err());
    assert!(PlayGame::baseline("equal", 0).is_err());
    assert!(PlayGame::baseline("equal", 4).is_err());
    assert!(WebRuleBase::new("{}").is_err());
    assert!(WebRuleBase::new("not json").is_err());
    let rb = WebRuleBase::new(LLPS[0].1).expect("the shipped file loads");
    assert!(PlayGame::new(&rb, 0, None).is_err());
    assert!(PlayGame::new(&rb, 4, None).is_err());
}

const FRONTS: [&str; 3] = [
    include_str!("../www/policies/fronts/front-superior-invader-g2-i1.json"),
    include_str!("../www/policies/fronts/front-superior-invader-g2-i2.json"),
    include_str!("../www/policies/fronts/front-superior-invader-g2-i3.json"),
];

/// A case's three shipped fronts load as one handle with the core's Table 3 selection;
/// fronts of different input sets in the wrong places, or a damaged file, are refused.
#[wasm_bindgen_test]
fn fronts_load_once_with_the_table_3_selection() {
    use feint::deception::front::{FrontFile, Member};
    use feint::experiment::select::select_members;

    let fronts = WebFronts::new(FRONTS[0], FRONTS[1], FRONTS[2]).expect("shipped fronts");
    let members: Vec<Vec<Member>> = FRONTS
        .iter()
        .map(|t| FrontFile::parse(t).expect("shipped front").members)
        .collect();
    let refs: Vec<&[Member]> = members.iter().map(Vec::as_slice).collect();
    for (k, want) in select_members(&refs).into_iter().enumerate() {
        let input = k as u32 + 1;
        assert_eq!(fronts.selected(input).expect("input set"), want as u32);
        let genes = fronts.genes(input, want as u32).expect("member");
        assert_eq!(genes, members[k][want].genes);
        assert!(fronts.genes(input, members[k].len() as u32).is_err());
    }
    assert!(fronts.selected(0).is_err() && fronts.selected(4).is_err());
    assert!(WebFronts::new(FRONTS[1], FRONTS[0], FRONTS[2]).is_err());
    assert!(WebFronts::new(&FRONTS[0][..100], FRONTS[1], FRONTS[2]).is_err());
}

/// With a trained rule base, the page's game is the core's non-deceptive deception game
/// (what `feint play --non-deceptive` records) row for row, bit for bit.
#[wasm_bindgen_test]
fn trained_game_equals_the_core_deception_game() {
    use feint::deception::{play, Case, InvaderHlp};
    use feint::game::Goal;
    use feint::learn::file::RuleBaseFile;

    for (speeds, text) in LLPS {
        let file = RuleBaseFile::parse(text).expect("shipped file");
        let rb = WebRuleBase::new(text).expect("shipped file");
        assert_eq!(rb.speeds(), speeds);
        for goal in Goal::ALL {
            let case = Case::from_rule_base(&file, goal);
            let core = play(&case, &InvaderHlp::NonDeceptive, true);
            let n = u32::from(goal.number());
            let mut g = PlayGame::new(&rb, n, None).expect("valid game");
            let rows = rows_to_the_end(&mut g, n);
            assert_eq!(rows.len(), core.trajectory.len(), "{speeds} G{goal}: steps");
            for (k, (r, want)) in rows.iter().zip(&core.trajectory).enumerate() {
                let same = r.iter().zip(want).all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(
                    same,
                    "{speeds} G{goal}, step {k}: page {r:?} vs core {want:?}"
                );
            }
            assert_eq!(g.outcome().as_deref(), Some(core.outcome.name()));
        }
    }
}
