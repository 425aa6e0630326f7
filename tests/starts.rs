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
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/starts.json");
    let got = start_hashes();
    if std::env::var_os("FEINT_UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, format!("{got:#}\n")).expect("write golden");
    }
    let want: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("golden file")).expect("json");
    assert_eq!(
        got, want,
        "drawn starts differ from tests/golden/starts.json"
    );
}
