//! Replays in wasm: the fixed set of `tests/replay_set` replays to the hash the native
//! build pins (`tests/golden/replay_hash.json`, checked natively by `tests/replay.rs`), so
//! a game shared from the page replays natively bit for bit. Runs in Node:
//! `cargo xtask test --only wasm`.
#![cfg(target_arch = "wasm32")]

mod replay_set;

use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn wasm_replays_equal_native_golden() {
    assert_eq!(replay_set::hash(), replay_set::golden());
}

/// The page's handle: a replay checked, played step by step from its header and played
/// whole from its text are one game, with the text, the figure and the observers the
/// core gives natively.
#[cfg(feature = "lab")]
#[wasm_bindgen_test]
fn the_page_handle_replays_a_defend_game() {
    use feint::deception::replay::{defend_draw, play, FrontKind, Invader, Mode, Replay};
    use feint::deception::{Case, InputSet, InvaderHlp};
    use feint::web::files::WebRuleBase;
    use feint::web::replay::{check_replay, ReplayGame};

    const LLP: &str = include_str!("../www/policies/llp-equal.json");
    let front = feint::deception::front::FrontFile::parse(include_str!(
        "../www/policies/fronts/robust/front-equal-g2-i1.json"
    ))
    .expect("front");
    // A defend game whose secret goal is G2, so the G2 front above is the invader's.
    let seed = (0..100u64)
        .find(|&s| defend_draw(s).0.number() == 2)
        .expect("a seed for G2");
    let (goal, start) = defend_draw(seed);
    let mut r = Replay::new(
        Mode::DefendGoal,
        feint::game::Speeds::Equal,
        goal,
        Invader::Evolved {
            input: InputSet::One,
            front: FrontKind::Robust,
            member: 0,
            against: feint::belief::Defender::DistanceDecrease,
        },
        feint::belief::Defender::DistanceDecrease,
        start,
        seed,
    );
    let genes = front.genes(0).expect("genes");
    let packed = front.members[0].genes.clone();
    let llp = feint::learn::file::RuleBaseFile::parse(LLP).expect("llp");
    let case = Case::from_rule_base(&llp, goal);
    let hlp = InvaderHlp::fuzzy(InputSet::One, genes).expect("hlp");
    r.inputs = vec![3; 2000];
    // The native game, to its end: its inputs are the first `steps` of them.
    let mut rec =
        feint::deception::replay::Recorder::new(&r, case.clone(), hlp.clone()).expect("recorder");
    while rec.outcome().is_none() {
        rec.step(3);
    }
    let text = rec.replay().encode();
    let native = play(&Replay::decode(&text).expect("decode"), case, hlp).expect("play");
    let rows: Vec<f64> = native.rows().iter().flatten().copied().collect();

    let web_llp = WebRuleBase::new(LLP).expect("rule base");
    let header = check_replay(&text).expect("a good replay");
    let mut stepped = ReplayGame::new(&web_llp, header, &packed).expect("game");
    while stepped.outcome().is_none() {
        stepped.step(3);
    }
    let whole = ReplayGame::from_text(&web_llp, &text, &packed).expect("replayed");
    assert_eq!(stepped.rows(), rows);
    assert_eq!(whole.rows(), rows);
    assert_eq!(stepped.text(), text);
    assert_eq!(whole.svg(), stepped.svg());
    assert!(whole.svg().starts_with("<svg"));
    assert_eq!(whole.observers().len(), 4 * native.rows().len());
    for bad in ["", "R1_w", &text.replacen("R1_", "R2_", 1), "nope"] {
        assert!(check_replay(bad).is_err(), "{bad}");
    }
}
