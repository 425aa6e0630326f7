//! `--defender NAME[:k=v,...]` on the command line: the games it plays, the files it
//! writes, its errors, and the transfer matrix's shape.

mod common;

use std::path::{Path, PathBuf};

use feint::deception::front::FrontFile;

use common::{dir, fails_with, policies, run, stderr};

fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(o.status.success(), "feint {args:?}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("JSON on stdout")
}

const GAME: [&str; 7] = ["--speeds", "equal", "--goal", "1", "--input", "1", "--json"];

#[test]
fn play_and_explain_take_the_defender() {
    let base = json(&[&["play"][..], &GAME].concat());
    assert_eq!(base["defender"], "distance-decrease");
    let same = json(&[&["play", "--defender", "distance-decrease"][..], &GAME].concat());
    assert_eq!(same, base);
    let mut differs = false;
    for (flag, canon) in [
        ("smoothed:tau=0.5", "smoothed:tau=0.5"),
        ("bayes", "bayes:kappa=1"),
        ("bayes:kappa=3", "bayes:kappa=3"),
        ("guard", "guard"),
    ] {
        let v = json(&[&["play", "--defender", flag][..], &GAME].concat());
        assert_eq!(v["defender"], canon);
        let rows = v["trajectory"].as_array().expect("rows");
        // Every belief (column 8, 1-based) is a goal.
        assert!(rows
            .iter()
            .all(|r| (1.0..=3.0).contains(&r[8].as_f64().expect("belief"))));
        differs |= v["trajectory"] != base["trajectory"];
        // A posterior row per trajectory row, summing to 1, for bayes only; its argmax
        // is the belief after the first step.
        match v["posterior"].as_array() {
            Some(post) => {
                assert!(canon.starts_with("bayes"), "{canon} has a posterior");
                assert_eq!(post.len(), rows.len());
                for (k, (p, r)) in post.iter().zip(rows).enumerate() {
                    let p: Vec<f64> = p
                        .as_array()
                        .expect("posterior row")
                        .iter()
                        .map(|x| x.as_f64().expect("probability"))
                        .collect();
                    assert_eq!(p.len(), 3);
                    assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{p:?}");
                    if k > 0 {
                        let best = (0..3).fold(0, |b, j| if p[j] > p[b] { j } else { b });
                        assert_eq!(r[8].as_f64(), Some((best + 1) as f64), "row {k}");
                    }
                }
            }
            None => {
                assert!(v["posterior"].is_null(), "{canon}: {}", v["posterior"]);
                assert!(!canon.starts_with("bayes"), "{canon} has no posterior");
            }
        }
        let e = json(&[
            "explain",
            "--speeds",
            "equal",
            "--goal",
            "1",
            "--input",
            "1",
            "--t",
            "3",
            "--defender",
            flag,
            "--json",
        ]);
        assert_eq!(e["row"], rows[30]);
    }
    assert!(differs, "no defender changed the game");
}

#[test]
fn bad_defenders_are_refused_in_one_sentence() {
    for (spec, part) in [
        ("sherlock", "unknown defender 'sherlock'"),
        ("bayes:tau=1", "has no parameter 'tau'"),
        ("smoothed:tau=-2", "tau must be a number"),
        ("guard:kappa=1", "takes no parameters"),
    ] {
        fails_with(&[&["play", "--defender", spec][..], &GAME].concat(), part);
        fails_with(&["capture-test", "--defender", spec], part);
        fails_with(
            &[
                "evolve",
                "--speeds",
                "equal",
                "--goal",
                "1",
                "--input",
                "1",
                "--out",
                "/nonexistent/never-written.json",
                "--defender",
                spec,
            ],
            part,
        );
        let out = dir("repro-bad-defender");
        std::fs::remove_dir_all(&out).ok();
        fails_with(
            &[
                "repro",
                "--quick",
                "--out",
                out.to_str().expect("utf-8"),
                "--defender",
                spec,
            ],
            part,
        );
        assert!(
            !out.exists(),
            "repro wrote {} before failing",
            out.display()
        );
    }
}

#[test]
fn capture_test_plays_through_the_defender() {
    let base = json(&["capture-test", "--json"]);
    for d in ["distance-decrease", "bayes:kappa=2", "guard"] {
        // A single goal leaves every belief model that goal: the LLPs' captures stay.
        assert_eq!(
            json(&["capture-test", "--json", "--defender", d]),
            base,
            "{d}"
        );
    }
}

fn evolve(policies: &Path, out: &Path, speeds: &str, goal: u8, input: u8, defender: &str) {
    let o = run(&[
        "evolve",
        "--speeds",
        speeds,
        "--goal",
        &goal.to_string(),
        "--input",
        &input.to_string(),
        "--pop",
        "4",
        "--gens",
        "2",
        "--quiet",
        "--no-checkpoint",
        "--policies",
        policies.to_str().expect("utf-8"),
        "--defender",
        defender,
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn fronts_record_the_defender_and_the_default_writes_no_key() {
    let d = dir("defender-fronts");
    let shipped = PathBuf::from(policies());
    let (plain, guard) = (d.join("plain.json"), d.join("guard.json"));
    evolve(&shipped, &plain, "equal", 2, 3, "distance-decrease");
    evolve(&shipped, &guard, "equal", 2, 3, "guard");
    let text = std::fs::read_to_string(&plain).expect("front");
    assert!(!text.contains("\"defender\""), "{text}");
    let f = FrontFile::parse(&std::fs::read_to_string(&guard).expect("front")).expect("parses");
    assert_eq!(f.settings.defender.to_string(), "guard");
    assert!(std::fs::read_to_string(&guard)
        .expect("front")
        .contains("\"defender\":\"guard\""));
}

#[test]
fn transfer_matrix_has_a_cell_per_pair() {
    let shipped = PathBuf::from(policies());
    let p = dir("transfer-policies");
    for s in ["equal", "superior-invader"] {
        let llp = format!("llp-{s}.json");
        std::fs::copy(shipped.join(&llp), p.join(&llp)).expect("copy llp");
    }
    for (defender, sub) in [("distance-decrease", ""), ("guard", "guard")] {
        let fronts = p.join("fronts").join(sub);
        std::fs::create_dir_all(&fronts).expect("fronts dir");
        for s in ["equal", "superior-invader"] {
            for g in 1..=3u8 {
                for i in 1..=3u8 {
                    let out = fronts.join(format!("front-{s}-g{g}-i{i}.json"));
                    evolve(&p, &out, s, g, i, defender);
                }
            }
        }
    }
    let ps = p.to_str().expect("utf-8");
    let v = json(&[
        "study",
        "transfer",
        "--policies",
        ps,
        "--defenders",
        "distance-decrease;guard",
        "--json",
    ]);
    assert_eq!(v["cases"], 18);
    assert_eq!(
        v["defenders"],
        serde_json::json!(["distance-decrease", "guard"])
    );
    let cells = v["cells"].as_array().expect("cells");
    assert_eq!(cells.len(), 4);
    for c in cells {
        assert_eq!(c["cases"], 18);
        assert!(c["invasions"].as_u64().expect("invasions") <= 18);
        let hv = c["mean_hypervolume"].as_f64().expect("hv");
        assert!((0.0..=1.0).contains(&hv));
        for k in ["evolved_against", "plays"] {
            assert!(c[k].is_string(), "{k}");
        }
    }
    // A defender whose fronts are missing is named in the error.
    fails_with(
        &[
            "study",
            "transfer",
            "--policies",
            ps,
            "--defenders",
            "bayes",
            "--json",
        ],
        "bayes-kappa-1",
    );
}
