//! The shipped LLP rule bases load and pass the capture test (paper Fig. 4), and the
//! loader rejects bad files with a message that says what is wrong, never panicking.

use feint::experiment::capture::{capture_cases, CAPTURE_TOLERANCE};
use feint::game::{Outcome, Speeds};
use feint::learn::file::RuleBaseFile;
use feint::learn::FaclConfig;
use proptest::prelude::*;

fn shipped(s: Speeds) -> String {
    let p = format!(
        "{}/www/policies/llp-{}.json",
        env!("CARGO_MANIFEST_DIR"),
        s.name()
    );
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
}

#[test]
fn shipped_files_load_and_pass_the_capture_test() {
    for s in Speeds::ALL {
        let f = RuleBaseFile::parse(&shipped(s)).expect("shipped file parses");
        assert_eq!(f.speeds, s);
        assert_eq!(f.epochs, FaclConfig::paper().epochs);
        for c in capture_cases(&f) {
            assert_eq!(c.outcome, Outcome::Capture, "{s} G{}", c.goal);
            let d = c.distance_to_optimal.expect("optimal point");
            assert!(
                d <= CAPTURE_TOLERANCE,
                "{s} G{}: {d:.3} from the optimal capture point",
                c.goal
            );
        }
    }
}

#[test]
fn shipped_files_are_reproducible_from_their_settings() {
    // Retrain the superior-defender file from its recorded seed and weights: bit-identical.
    let f = RuleBaseFile::parse(&shipped(Speeds::SuperiorDefender)).expect("parse");
    let t = feint::learn::train(f.facl, f.speeds, f.seed, |_| {}).expect("train");
    assert_eq!(t.to_file().to_json(), f.to_json());
}

fn valid() -> String {
    shipped(Speeds::Equal)
}

fn err(text: &str) -> String {
    RuleBaseFile::parse(text).expect_err("must be rejected")
}

#[test]
fn rejects_truncated_files() {
    let t = valid();
    for cut in [0, 1, 10, t.len() / 2, t.len() - 1] {
        let e = err(&t[..cut]);
        assert!(e.contains("truncated"), "cut at {cut}: {e}");
    }
}

#[test]
fn rejects_nan_and_huge_values() {
    let mut v: serde_json::Value = serde_json::from_str(&valid()).expect("json");
    v["invader"]["actor"][3] = serde_json::Value::Null; // what NaN serialises to
    let e = err(&v.to_string());
    assert!(
        e.contains("invader") || e.contains("null") || e.contains("f64"),
        "{e}"
    );
    let mut v: serde_json::Value = serde_json::from_str(&valid()).expect("json");
    v["defender"]["critic"][7] = serde_json::json!(1e300);
    let e = err(&v.to_string());
    assert!(e.contains("defender.critic[7]"), "{e}");
}

#[test]
fn rejects_wrong_sizes() {
    let mut v: serde_json::Value = serde_json::from_str(&valid()).expect("json");
    v["invader"]["critic"].as_array_mut().expect("array").pop();
    let e = err(&v.to_string());
    assert!(
        e.contains("invader.critic has 624 values, expected 625"),
        "{e}"
    );
    let mut v: serde_json::Value = serde_json::from_str(&valid()).expect("json");
    v["partition"].as_array_mut().expect("array").pop();
    assert!(err(&v.to_string()).contains("partition"));
}

#[test]
fn rejects_wrong_versions_and_formats() {
    let mut v: serde_json::Value = serde_json::from_str(&valid()).expect("json");
    v["version"] = serde_json::json!(2);
    assert!(err(&v.to_string()).contains("version 2 is not supported"));
    v["format"] = serde_json::json!("feint-front");
    assert!(err(&v.to_string()).contains("format is \"feint-front\""));
    let mut v: serde_json::Value = serde_json::from_str(&valid()).expect("json");
    v["speeds"] = serde_json::json!("fast");
    assert!(err(&v.to_string()).contains("fast"));
    let mut v: serde_json::Value = serde_json::from_str(&valid()).expect("json");
    v["facl"]["gamma"] = serde_json::json!(1.5);
    assert!(err(&v.to_string()).contains("gamma"));
}

#[test]
fn round_trip_is_exact() {
    let t = valid();
    let f = RuleBaseFile::parse(&t).expect("parse");
    assert_eq!(f.to_json(), t);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn arbitrary_text_never_panics(s in ".{0,400}") {
        // No text this short is a rule base; each is refused with a sentence.
        let e = RuleBaseFile::parse(&s).unwrap_err();
        prop_assert!(e.starts_with("rule-base file"), "{}", e);
    }

    #[test]
    fn mutated_files_never_panic(pos in 0usize..52_000, byte in any::<u8>(), cut in 0usize..52_000) {
        let mut b = valid().into_bytes();
        let p = pos % b.len();
        b[p] = byte;
        b.truncate(cut.max(p + 1).min(b.len()));
        let s = String::from_utf8_lossy(&b);
        if let Err(e) = RuleBaseFile::parse(&s) {
            prop_assert!(!e.is_empty());
        }
    }
}
