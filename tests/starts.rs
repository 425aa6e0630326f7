//! Start distributions on the shipped policies: the filter `hard`, `--start` on `play`
//! and `explain`, and its errors.

mod common;
use common::{fails_with, json, llp};

use feint::deception::starts::{honest_is_captured, StartSpec, StartText, Stream};
use feint::deception::Case;
use feint::game::Goal;

#[test]
fn hard_keeps_only_starts_that_capture_the_honest_invader() {
    for (speeds, goal) in [("equal", 2), ("superior-invader", 1)] {
        let case = Case::from_rule_base(&llp(speeds), Goal::from_number(goal).expect("goal"));
        let hard = StartSpec::parse("hard-box").expect("spec");
        let set = hard
            .draw_set(&case, Stream::Train, 5, 20)
            .expect("hard set");
        assert_eq!(set.len(), 20);
        assert!(set.iter().all(|&(_, p)| honest_is_captured(&case, p)));
        // The kept starts are the distribution's own, in order, the others left out.
        let last = set[19].0;
        let skipped: Vec<u64> = (0..=last)
            .filter(|k| !set.iter().any(|(i, _)| i == k))
            .collect();
        for &k in &skipped {
            let p = hard.dist.draw(Stream::Train, 5, k);
            assert!(!honest_is_captured(&case, p), "{speeds} start {k}");
        }
        for &(k, p) in &set {
            assert_eq!(p, hard.dist.draw(Stream::Train, 5, k));
        }
        if speeds == "superior-invader" {
            assert!(
                !skipped.is_empty(),
                "the faster honest invader escapes some box starts"
            );
        }
    }
}

const GAME: [&str; 7] = ["--speeds", "equal", "--goal", "1", "--input", "1", "--json"];

#[test]
fn play_and_explain_start_anywhere() {
    let paper = json(&[&["play"][..], &GAME].concat());
    assert_eq!(
        json(&[&["play", "--start", "paper"][..], &GAME].concat()),
        paper
    );
    let drawn = json(&[&["play", "--start", "box:3"][..], &GAME].concat());
    let start: Vec<f64> = serde_json::from_value(drawn["start"].clone()).expect("start");
    assert_ne!(drawn["trajectory"], paper["trajectory"]);
    let first = &drawn["trajectory"][0];
    for (k, col) in [1, 2, 3, 4, 5, 6].into_iter().enumerate() {
        assert_eq!(first[col].as_f64(), Some(start[k]));
    }
    // The explicit form of the drawn start plays the same game, bit for bit.
    let text = start
        .iter()
        .map(f64::to_string)
        .collect::<Vec<_>>()
        .join(",");
    let explicit = json(&[&["play", "--start", &text][..], &GAME].concat());
    assert_eq!(explicit, drawn);
    let StartText::Explicit(p) = StartText::parse(&text).expect("text") else {
        panic!("explicit")
    };
    assert_eq!(p.to_array().to_vec(), start);
    let e = json(&[&["explain", "--start", "box:3", "--t", "0.5"][..], &GAME].concat());
    assert_eq!(e["row"], drawn["trajectory"][5]);
}

#[test]
fn bad_starts_are_refused_with_a_sentence() {
    let run =
        |s: &str, part: &str| fails_with(&[&["play", "--start", s][..], &GAME].concat(), part);
    run("disc:3", "unknown start distribution 'disc'");
    run("box:seven", "must be a whole number");
    run("1,2,3", "neither DIST:SEED");
    run("5,5,0,70,30,0", "xD must be from 0 to 50");
    run("5,5,0,5.5,5,0", "capture radius");
    // A value that starts with a minus sign reaches the start's own check.
    run("-1,5,0,30,30,0", "xI must be from 0 to 50");
}

/// The first 200 starts of each drawn distribution, both streams, three seeds: FNV-1a over
/// their bits. `tests/wasm_starts.rs` computes the same in wasm32 against the same file.
fn start_hashes() -> serde_json::Value {
    use feint::deception::starts::StartDist;
    let mut out = Vec::new();
    for dist in [StartDist::Box, StartDist::Field] {
        for (stream, name) in [(Stream::Train, "train"), (Stream::HeldOut, "held-out")] {
            for seed in [0u64, 1, 12345] {
                let mut h: u64 = 0xcbf2_9ce4_8422_2325;
                for k in 0..200 {
                    for x in dist.draw(stream, seed, k).to_array() {
                        for b in x.to_bits().to_le_bytes() {
                            h = (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
                        }
                    }
                }
                out.push(serde_json::json!({
                    "dist": dist.name(), "stream": name, "seed": seed, "hash": format!("{h:016x}"),
                }));
            }
        }
    }
    serde_json::json!({ "starts": 200, "hashes": out })
}

#[test]
fn drawn_starts_match_the_golden_file() {
    let got = start_hashes();
    let want = common::golden::golden("starts.json", &got);
    assert_eq!(
        got, want,
        "drawn starts differ from tests/golden/starts.json"
    );
}

/// A draw driven chunk by chunk is the whole draw, and a hopeless one gives up as soon
/// as the candidates left cannot make up the count: the faster invader, G1, `guard`,
/// where the non-deceptive invader is almost never captured from a box start.
#[test]
fn a_hard_draw_is_step_wise_and_gives_up_early() {
    use feint::belief::Defender;
    use feint::deception::starts::StartDraw;
    let hard = StartSpec::parse("hard-box").expect("spec");
    let case = Case::from_rule_base(&llp("equal"), Goal::from_number(2).expect("goal"));
    let whole = hard.draw_set(&case, Stream::HeldOut, 3, 6).expect("whole");
    let mut draw = StartDraw::new(hard, Stream::HeldOut, 3, 6).expect("draw");
    let mut calls = 0;
    while !draw.advance(&case, 3).expect("advance") {
        calls += 1;
        assert!(
            draw.looked() <= 3 * calls,
            "a call looks at 3 candidates at most"
        );
    }
    assert_eq!(draw.into_set(), whole);

    let case = Case::from_rule_base(&llp("superior-invader"), Goal::from_number(1).expect("g"))
        .with_defender(Defender::Guard);
    let mut draw = StartDraw::new(hard, Stream::HeldOut, 1, 2).expect("draw");
    assert_eq!(draw.limit(), 400);
    let e = loop {
        match draw.advance(&case, 50) {
            Ok(done) => assert!(!done, "this case should keep almost no start"),
            Err(e) => break e,
        }
    };
    let (kept, looked) = (draw.kept() as u64, draw.looked());
    // It stopped at the first candidate after which the rest could not make up 2.
    assert!(
        kept + (400 - looked) < 2 && kept + (400 - looked) + 1 >= 2,
        "{e}"
    );
    assert!(looked < 400, "{e}");
    assert!(
        e.contains(&format!("of the first {looked} box starts")),
        "{e}"
    );
    assert!(e.contains("cannot make up the 2 asked for"), "{e}");
}

/// `hard-paper` speaks of the one start it holds, and the `paper` distribution's
/// held-out refusal does not ask for another seed, which cannot help.
#[test]
fn paper_refusals_say_what_can_help() {
    let hard = StartSpec::parse("hard-paper").expect("spec");
    let case = Case::from_rule_base(&llp("superior-invader"), Goal::from_number(1).expect("g"))
        .with_defender(feint::belief::Defender::Guard);
    if let Err(e) = hard.draw_set(&case, Stream::HeldOut, 1, 1) {
        assert!(!e.contains("200"), "{e}");
        assert!(e.contains("of the 1 paper start(s)"), "{e}");
    }
    let e = fails_with(
        &[
            "robustness",
            "--speeds",
            "equal",
            "--goal",
            "1",
            "--input",
            "1",
            "--start-dist",
            "paper",
            "--starts",
            "1",
        ],
        "holds the test start alone",
    );
    assert!(!e.contains("another --seed"), "{e}");
}

/// `feint robustness` on a long hopeless `hard-box` draw says how far it is on stderr,
/// then refuses in one sentence.
#[test]
fn a_long_hard_draw_reports_progress() {
    let o = common::run(&[
        "robustness",
        "--speeds",
        "superior-invader",
        "--goal",
        "1",
        "--non-deceptive",
        "--defender",
        "guard",
        "--start-dist",
        "hard-box",
        "--starts",
        "60",
    ]);
    assert!(!o.status.success());
    let e = common::stderr(&o);
    let lines: Vec<&str> = e.lines().collect();
    assert!(lines.len() >= 3, "{e}");
    assert!(
        lines[..lines.len() - 1]
            .iter()
            .all(|l| l.contains("chunks of candidates") && l.contains("of 60 starts kept")),
        "{e}"
    );
    assert!(
        lines[lines.len() - 1].contains("cannot make up the 60 asked for"),
        "{e}"
    );
}
