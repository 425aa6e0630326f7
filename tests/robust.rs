//! Evolving over many starts and judging on held-out ones: `feint evolve --starts`, the
//! version 2 front it writes (and version 1 still loading), resume with the start
//! settings, and `feint robustness`.

mod common;
use common::{dir, fails_with, json, llp, run};

use feint::deception::front::FrontFile;
use feint::deception::settings::Objectives;
use feint::experiment::evolve::EvolveState;
use feint::moo::Problem;

const CASE: [&str; 6] = [
    "--speeds",
    "superior-invader",
    "--goal",
    "1",
    "--input",
    "1",
];

/// `feint evolve` of [`CASE`] at a tiny budget from `starts` box starts of seed 2, with
/// the robust objectives, into `out`, then `extra`.
fn evolve_args<'a>(out: &'a str, starts: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let base = [
        "evolve",
        "--pop",
        "8",
        "--gens",
        "3",
        "--starts",
        starts,
        "--start-dist",
        "box",
        "--start-seed",
        "2",
        "--objectives",
        "robust",
        "--quiet",
        "--out",
        out,
    ];
    [&base[..], &CASE, extra].concat()
}

/// The run of [`evolve_args`] from 5 starts, which must succeed, and the front it wrote.
fn evolve(out: &str, extra: &[&str]) -> FrontFile {
    let o = run(&evolve_args(out, "5", extra));
    assert!(o.status.success(), "{}", common::stderr(&o));
    FrontFile::parse(&std::fs::read_to_string(out).expect("front")).expect("parse")
}

#[test]
fn a_robust_run_writes_a_version_2_front_whose_members_replay() {
    let d = dir("robust-v2");
    let out = d.join("f.json");
    let f = evolve(out.to_str().expect("path"), &["--no-checkpoint"]);
    assert_eq!(f.version, 2);
    let st = &f.settings.starts;
    assert_eq!((st.dist.name(), st.seed, st.n), ("box".to_string(), 2, 5));
    assert_eq!(st.objectives, Objectives::Robust);
    // Each member's objectives are its games' from the five training starts, played one
    // at a time (the run played them on the lanes engine).
    let state = EvolveState::new(f.settings.clone()).expect("state");
    let problem = state.problem(&llp("superior-invader")).expect("problem");
    assert_eq!(problem.starts().len(), 5);
    for (k, m) in f.members.iter().enumerate() {
        assert_eq!(m.objectives.len(), 3);
        let genes = f.genes(k).expect("genes");
        let mut o = vec![0.0; 3];
        problem.evaluate(&genes, &mut o);
        assert_eq!(o, m.objectives, "member {k}");
    }
    // The version must match the settings, both ways.
    let text = std::fs::read_to_string(&out).expect("front");
    let v1 = text.replacen("\"version\":2", "\"version\":1", 1);
    let e = FrontFile::parse(&v1).unwrap_err();
    assert!(e.contains("version 1 has no start settings"), "{e}");
    let shipped = std::fs::read_to_string(
        std::path::Path::new(common::root()).join("www/policies/fronts/front-equal-g1-i1.json"),
    )
    .expect("shipped front");
    let paper = FrontFile::parse(&shipped).expect("a version 1 front still loads");
    assert_eq!(paper.version, 1);
    let v2 = shipped.replacen("\"version\":1", "\"version\":2", 1);
    assert!(FrontFile::parse(&v2)
        .unwrap_err()
        .contains("the settings are the paper's test start"));
    let v3 = shipped.replacen("\"version\":1", "\"version\":3", 1);
    assert!(FrontFile::parse(&v3)
        .unwrap_err()
        .contains("reads versions 1 and 2"));
}

#[test]
fn resume_carries_the_start_settings() {
    let d = dir("robust-resume");
    let whole = d.join("whole.json");
    let parts = d.join("parts.json");
    let a = evolve(whole.to_str().expect("path"), &["--no-checkpoint"]);
    let p = parts.to_str().expect("path");
    let o = run(&evolve_args(p, "5", &["--stop-after", "1"]));
    assert!(o.status.success(), "{}", common::stderr(&o));
    // Other start settings are other settings: the checkpoint is not theirs.
    fails_with(&evolve_args(p, "6", &["--resume"]), "starts 5, not 6");
    let b = evolve(p, &["--resume"]);
    assert_eq!(a.members, b.members);
    assert_eq!(a.hypervolume, b.hypervolume);
    assert_eq!(a.settings, b.settings);
}

#[test]
fn bad_start_settings_are_refused() {
    let d = dir("robust-bad");
    let out = d.join("f.json");
    let o = out.to_str().expect("path");
    let ev = |extra: &[&str], part: &str| {
        fails_with(&[&["evolve", "--out", o][..], &CASE, extra].concat(), part);
    };
    ev(
        &["--starts", "0", "--start-dist", "box"],
        "starts must be from 1 to 1024, got 0",
    );
    ev(
        &["--starts", "4"],
        "the paper start distribution holds 1 start",
    );
    ev(
        &["--start-dist", "ring"],
        "unknown start distribution 'ring'",
    );
    ev(&["--objectives", "best"], "unknown objectives \"best\"");
    assert!(!out.exists());
}

#[test]
fn robustness_judges_on_held_out_starts() {
    let v = json(&[&["robustness", "--starts", "40", "--json"][..], &CASE].concat());
    for key in [
        "invasion_rate",
        "ci95",
        "mean_goal_changes",
        "mean_terminal_distance",
        "games",
        "start_dist",
        "seed",
    ] {
        assert!(v.get(key).is_some(), "no {key} in {v}");
    }
    assert_eq!(v["games"], 40);
    assert_eq!(v["start_dist"], "box");
    let rate = v["invasion_rate"].as_f64().expect("rate");
    let ci = &v["ci95"];
    assert!(ci[0].as_f64().expect("lo") <= rate && rate <= ci[1].as_f64().expect("hi"));
    let honest = json(&[
        "robustness",
        "--speeds",
        "superior-invader",
        "--goal",
        "1",
        "--non-deceptive",
        "--starts",
        "40",
        "--seed",
        "3",
        "--json",
        "--defender",
        "guard",
    ]);
    assert_eq!(honest["seed"], 3);
    assert_eq!(honest["defender"], "guard");
    // A front trained on box starts is judged on the held-out stream; its own training
    // starts are checked to be none of them.
    let d = dir("robust-judge");
    let out = d.join("f.json");
    let o = out.to_str().expect("path");
    evolve(o, &["--no-checkpoint"]);
    let r = json(
        &[
            &["robustness", "--front", o, "--starts", "30", "--json"][..],
            &CASE,
        ]
        .concat(),
    );
    assert_eq!(r["member"], 0);
    assert_eq!(r["games"], 30);
    fails_with(
        &[
            &["robustness", "--starts", "2", "--start-dist", "paper"][..],
            &CASE,
        ]
        .concat(),
        "holds 1 start",
    );
}
