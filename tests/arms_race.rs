//! `feint study arms-race` at a tiny budget: the file's keys, the same file from one run
//! and from runs stopped and continued (by a smaller `--rounds`, by a lost last round, by a
//! kill), refusing other settings.

mod common;

use std::process::Stdio;
use std::time::{Duration, Instant};

use common::{fails_with, llp, run as feint};
use feint::belief::Defender;
use feint::deception::starts::StartSpec;
use feint::deception::InputSet;
use feint::experiment::arms_race::{ArmsRaceFile, CaseKey, DefenderProblem, HonestStarts, SPEEDS};
use feint::game::Goal;

/// One input set, tiny evolve and tuning budgets.
const TINY: [&str; 12] = [
    "--inputs",
    "1",
    "--pop",
    "8",
    "--gens",
    "2",
    "--defender-pop",
    "4",
    "--defender-gens",
    "2",
    "--seed",
    "7",
];

/// `feint study arms-race` of `rounds` rounds into `out` at the tiny budget.
fn race_args<'a>(out: &'a str, rounds: &'a str, quiet: bool) -> Vec<&'a str> {
    let mut args = vec!["study", "arms-race", "--out", out, "--rounds", rounds];
    if quiet {
        args.push("--quiet");
    }
    args.extend(TINY);
    args
}

fn race(out: &str, rounds: u32, extra: &[&str]) -> std::process::Output {
    let rounds = rounds.to_string();
    let mut args = race_args(out, &rounds, true);
    args.extend(extra);
    feint(&args)
}

/// A fresh scratch folder for one run.
fn dir(name: &str) -> String {
    common::dir(&format!("arms-race-{name}"))
        .display()
        .to_string()
}

fn read(out: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(format!("{out}/arms-race.json")).expect("read"))
        .expect("json")
}

/// The file without the rounds' wall times, the one thing that depends on the machine.
fn timeless(mut v: serde_json::Value) -> serde_json::Value {
    for r in v["rounds"].as_array_mut().expect("rounds") {
        r.as_object_mut().expect("round").remove("wall_s");
    }
    v
}

fn ok(o: &std::process::Output) {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn the_file_has_the_documented_keys() {
    let out = dir("schema");
    let o = race(&out, 2, &["--json"]);
    ok(&o);
    let v = read(&out);
    let printed: serde_json::Value = serde_json::from_slice(&o.stdout).expect("stdout json");
    assert_eq!(printed, v, "--json prints the file");
    assert_eq!(v["format"], "feint-arms-race");
    assert_eq!(v["version"], 1);
    let s = &v["settings"];
    for k in [
        "seed",
        "inputs",
        "pop",
        "gens",
        "defender_pop",
        "defender_gens",
        "first_defender",
        "llp",
        "honest_starts",
    ] {
        assert!(s.get(k).is_some(), "settings lack {k}");
    }
    assert_eq!(s["first_defender"], "distance-decrease");
    assert_eq!(
        s["honest_starts"],
        serde_json::json!({"dist": "box", "seed": 1, "n": 64})
    );
    let rounds = v["rounds"].as_array().expect("rounds");
    assert_eq!(rounds.len(), 2);
    for (k, r) in rounds.iter().enumerate() {
        assert_eq!(r["round"], k as u64 + 1);
        let inv = &r["invader"];
        assert_eq!(inv["cases"], 6, "2 scenarios x 3 goals x 1 input set");
        let (m, i) = (
            inv["members"].as_u64().expect("members"),
            inv["members_invading"].as_u64().expect("invading"),
        );
        assert!(i <= m && m > 0);
        assert_eq!(inv["success_rate"].as_f64(), Some(i as f64 / m as f64));
        for side in [&r["before"], &r["tuned"]] {
            for k in ["deceptive_stopped", "honest_stopped"] {
                let x = side[k].as_f64().expect(k);
                assert!((0.0..=1.0).contains(&x), "{k} {x}");
            }
        }
        let t = &r["tuned"];
        let (kappa, forget) = (
            t["kappa"].as_f64().expect("kappa"),
            t["forget"].as_f64().expect("forget"),
        );
        assert!((0.0..=10.0).contains(&kappa) && (0.0..=1.0).contains(&forget));
        let d = t["defender"].as_str().expect("defender");
        assert!(d.starts_with("bayes:kappa="), "{d}");
        assert!(!r["tuning_front"].as_array().expect("front").is_empty());
        assert!(r["tuning_front"].as_array().expect("front").contains(t));
        assert!(r["wall_s"].as_f64().expect("wall_s") >= 0.0);
        let h = r["held_out_honest_stopped"].as_f64().expect("held out");
        assert!((0.0..=1.0).contains(&h), "held-out {h}");
    }
    // Each round plays the defender the round before chose.
    assert_eq!(rounds[1]["defender"], rounds[0]["tuned"]["defender"]);
    let svg = std::fs::read_to_string(format!("{out}/arms-race.svg")).expect("svg");
    assert!(svg.starts_with("<svg") && svg.contains("Arms race"));

    // A file of a run before the starts were recorded played the test start alone.
    let mut old = v.clone();
    old["settings"]
        .as_object_mut()
        .expect("settings")
        .remove("honest_starts");
    for r in old["rounds"].as_array_mut().expect("rounds") {
        r.as_object_mut()
            .expect("round")
            .remove("held_out_honest_stopped");
    }
    let f = ArmsRaceFile::parse(&old.to_string()).expect("an older file loads");
    assert_eq!(f.settings.honest_starts, HonestStarts::paper());
    assert!(f.rounds.iter().all(|r| r.held_out_honest_stopped.is_none()));
}

#[test]
fn a_stopped_run_continues_to_the_same_file() {
    let whole = dir("whole");
    ok(&race(&whole, 3, &[]));
    let want = timeless(read(&whole));

    // The same command again: deterministic from the seed.
    let again = dir("again");
    ok(&race(&again, 3, &[]));
    assert_eq!(timeless(read(&again)), want);

    // One round, then continued to three.
    let stepped = dir("stepped");
    ok(&race(&stepped, 1, &[]));
    assert_eq!(
        read(&stepped)["rounds"].as_array().expect("rounds").len(),
        1
    );
    let o = race(&stepped, 3, &[]);
    ok(&o);
    assert_eq!(timeless(read(&stepped)), want);

    // A run killed during round 3 left the file of two rounds.
    let killed = dir("lost-round");
    let mut two = read(&whole);
    two["rounds"].as_array_mut().expect("rounds").pop();
    std::fs::write(
        format!("{killed}/arms-race.json"),
        serde_json::to_string_pretty(&two).expect("json"),
    )
    .expect("write");
    let o = feint(&race_args(&killed, "3", false));
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stderr).contains("2 round(s) done, continuing"));
    assert_eq!(timeless(read(&killed)), want);

    // As many rounds as the file has: reported, nothing run.
    let o = race(&whole, 3, &[]);
    ok(&o);
    assert_eq!(timeless(read(&whole)), want);
}

#[test]
fn a_killed_run_resumes() {
    let out = dir("kill");
    let file = format!("{out}/arms-race.json");
    let args = race_args(&out, "1000", true);
    let mut child = common::feint()
        .args(&args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    let t0 = Instant::now();
    while !std::path::Path::new(&file).exists() && t0.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().expect("kill");
    child.wait().expect("wait");
    let done = read(&out)["rounds"].as_array().expect("rounds").len() as u32;
    assert!(done >= 1);
    // Continue one round further; the same as a run that was never killed.
    ok(&race(&out, done + 1, &[]));
    let fresh = dir("kill-fresh");
    ok(&race(&fresh, done + 1, &[]));
    assert_eq!(timeless(read(&out)), timeless(read(&fresh)));
}

#[test]
fn bad_input_is_refused_in_one_sentence() {
    let out = dir("refuse");
    ok(&race(&out, 1, &[]));
    // Other settings than the file's.
    let mut args = race_args(&out, "2", false);
    args.extend(["--first-defender", "guard"]);
    fails_with(&args, "made with other settings");
    for (extra, part) in [
        (vec!["--rounds", "0"], "--rounds must be at least 1"),
        (vec!["--inputs", "4"], "input set"),
        (vec!["--inputs", "1,1"], "given twice"),
        (
            vec!["--honest-starts", "0"],
            "starts must be from 1 to 1024",
        ),
        (
            vec!["--honest-start-dist", "paper", "--honest-starts", "2"],
            "holds 1 start",
        ),
    ] {
        let d = dir("refuse-fresh");
        // Refused before any work, so the default budget costs nothing.
        let mut args = vec!["study", "arms-race", "--out", &d];
        args.extend(extra);
        let e = fails_with(&args, part);
        assert_eq!(e.trim().lines().count(), 1, "{e}");
        assert!(!std::path::Path::new(&format!("{d}/arms-race.json")).exists());
    }
}

/// The non-deceptive objective separates defenders from `box` starts, where from the test
/// start every defender of the tuned family stops every non-deceptive invader.
#[test]
fn box_starts_tell_defenders_apart_where_the_test_start_cannot() {
    let llps = [llp("equal"), llp("superior-invader")];
    let keys: Vec<CaseKey> = SPEEDS
        .iter()
        .flat_map(|&speeds| {
            Goal::ALL.into_iter().map(move |goal| CaseKey {
                speeds,
                goal,
                input: InputSet::One,
            })
        })
        .collect();
    let fronts = vec![Vec::new(); keys.len()];
    let defenders: Vec<Defender> = [
        "bayes:kappa=0.5",
        "bayes:kappa=2",
        "bayes:kappa=5,forget=1",
        "bayes:kappa=10,forget=0.9",
        "bayes:kappa=0.6,forget=0.65",
        "bayes:kappa=8,forget=0.01",
    ]
    .iter()
    .map(|d| Defender::parse(d).expect("defender"))
    .collect();
    let honest = |starts: &HonestStarts| -> Vec<(f64, f64)> {
        let p = DefenderProblem::new(&llps, &keys, &fronts, starts).expect("problem");
        assert_eq!(p.honest_games(), keys.len() * starts.n as usize);
        defenders
            .iter()
            .map(|&d| (p.score(d).honest_stopped, p.held_out_honest_stopped(d)))
            .collect()
    };
    let paper = honest(&HonestStarts::paper());
    assert!(paper.iter().all(|&x| x == (1.0, 1.0)), "{paper:?}");
    let boxed = honest(&HonestStarts {
        dist: StartSpec::parse("box").expect("box"),
        seed: 1,
        n: 64,
    });
    assert!(boxed.iter().any(|x| x.0 != boxed[0].0), "{boxed:?}");
    assert!(boxed.iter().any(|x| x.1 != boxed[0].1), "{boxed:?}");
}
