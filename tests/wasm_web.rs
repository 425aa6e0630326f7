//! The web boundary in wasm (Node): a `WebGame` plays from the test start to an end, its
//! frames have the documented layout, bad arguments are errors with a sentence.
#![cfg(target_arch = "wasm32")]

use feint::web::{WebGame, FRAME_LEN};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn a_game_plays_to_its_end_in_frames() {
    for speeds in ["equal", "superior-invader", "superior-defender"] {
        for goal in 1..=3 {
            let mut g = WebGame::new(speeds, goal).expect("valid game");
            assert_eq!(g.true_goal(), goal);
            assert_eq!(g.frame().len(), FRAME_LEN);
            assert!(g.outcome().is_none());
            let mut steps = 0;
            loop {
                let buf = g.advance(37);
                assert_eq!(buf.len() % FRAME_LEN, 0);
                if buf.is_empty() {
                    break;
                }
                for f in buf.chunks(FRAME_LEN) {
                    assert!((0.0..=50.0).contains(&f[0]) && (0.0..=50.0).contains(&f[1]));
                    assert!((0.0..=50.0).contains(&f[3]) && (0.0..=50.0).contains(&f[4]));
                    assert_eq!(f[6], goal as f64);
                    assert!((1.0..=3.0).contains(&f[7]));
                }
                steps += buf.len() / FRAME_LEN;
            }
            assert_eq!(steps as u32, g.steps());
            assert!(matches!(
                g.outcome().as_deref(),
                Some("capture" | "invasion" | "timeout")
            ));
            // Reset replays the same game.
            let end = g.frame();
            g.reset();
            assert_eq!(g.steps(), 0);
            while !g.advance(500).is_empty() {}
            assert_eq!(g.frame(), end);
        }
    }
}

#[wasm_bindgen_test]
fn bad_arguments_are_errors() {
    assert!(WebGame::new("fast", 1).is_err());
    assert!(WebGame::new("equal", 0).is_err());
    assert!(WebGame::new("equal", 4).is_err());
    let mut g = WebGame::new("equal", 2).expect("valid game");
    assert!(g.load_rule_base("{}").is_err());
    assert!(g.load_rule_base("not json").is_err());
    // A failed load changes nothing.
    assert_eq!(g.steps(), 0);
}

/// The shipped rule bases load in wasm, drive a game to its end, and are refused for
/// another speed scenario.
#[wasm_bindgen_test]
fn shipped_rule_bases_load_and_play() {
    let files = [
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
    for (speeds, text) in files {
        let mut g = WebGame::new(speeds, 1).expect("valid game");
        g.load_rule_base(text).expect("the shipped file loads");
        while !g.advance(500).is_empty() {}
        assert!(g.outcome().is_some(), "{speeds}: the game ends");
        let other = if speeds == "equal" {
            "superior-invader"
        } else {
            "equal"
        };
        let mut wrong = WebGame::new(other, 1).expect("valid game");
        assert!(
            wrong.load_rule_base(text).is_err(),
            "a {speeds} file must not load into a {other} game"
        );
    }
}

/// With a trained rule base, the page's game is the core's non-deceptive deception game
/// (what `feint play --non-deceptive` records) frame for frame, bit for bit.
#[wasm_bindgen_test]
fn trained_game_equals_the_core_deception_game() {
    use feint::deception::{play, Case, InvaderHlp};
    use feint::learn::file::RuleBaseFile;
    use feint::Speeds;

    let text = include_str!("../www/policies/llp-superior-invader.json");
    let file = RuleBaseFile::parse(text).expect("shipped file");
    let (invader_llp, defender_llp) = file.controllers();
    for goal in 1..=3u32 {
        let case = Case {
            speeds: Speeds::SuperiorInvader,
            true_goal: goal as usize - 1,
            invader_llp: invader_llp.clone(),
            defender_llp: defender_llp.clone(),
            defender: feint::belief::Defender::default(),
        };
        let core = play(&case, &InvaderHlp::NonDeceptive, true);
        let mut g = WebGame::new("superior-invader", goal).expect("valid game");
        g.load_rule_base(text).expect("loads");
        let mut frames = vec![g.frame()];
        loop {
            let buf = g.advance(64);
            if buf.is_empty() {
                break;
            }
            frames.extend(buf.chunks(FRAME_LEN).map(<[f64]>::to_vec));
        }
        assert_eq!(
            frames.len(),
            core.trajectory.len(),
            "goal {goal}: step count"
        );
        for (k, (f, row)) in frames.iter().zip(&core.trajectory).enumerate() {
            // A row is [t, xI, yI, hI, xD, yD, hD, invader goal, belief]; a frame drops t.
            let same = f
                .iter()
                .zip(&row[1..])
                .all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(same, "goal {goal}, step {k}: page {f:?} vs core {row:?}");
        }
        assert_eq!(g.outcome().as_deref(), Some(core.outcome.name()));
    }
}
