//! `feint study deceivability` on a tiny grid: the file's keys, resuming a stopped study,
//! refusing another budget; `feint study calibrate` refusing a log of another budget; and the report's narrated-games table is what the shipped
//! fronts play now.

mod common;

use feint::deception::front::FrontFile;
use feint::deception::{play, Case, InputSet, InvaderHlp};
use feint::experiment::deceivability::Story;
use feint::experiment::narrated::{paper_stories, table_md};
use feint::learn::file::RuleBaseFile;

use common::{failed_with, root, run, stderr};

fn read_json(path: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("read")).expect("json")
}

/// The tiny grid: 1 x 2 x 1 settings, short training, a small evolve budget.
const TINY: [&str; 14] = [
    "--speeds", "equal", "--wi", "0.65", "--wd", "0.5,0.6", "--seeds", "3", "--epochs", "300",
    "--pop", "8", "--gens", "2",
];

fn study(out: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["--quiet"];
    args.extend(extra);
    study_loud(out, &args)
}

/// The study with its progress on stderr (a pipe here, not a terminal).
fn study_loud(out: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["study", "deceivability"];
    args.extend(TINY);
    args.extend(["--out", out]);
    args.extend(extra);
    run(&args)
}

#[test]
fn study_json_has_the_documented_keys_and_resumes() {
    let out = format!("{}/study-tiny", env!("CARGO_TARGET_TMPDIR"));
    std::fs::remove_dir_all(&out).ok();
    let file = format!("{out}/deceivability.json");

    // A study stopped after one setting keeps it in the file.
    let o = study(&out, &["--stop-after", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let first = read_json(&file);
    assert_eq!(first["format"], "feint-deceivability");
    assert_eq!(first["settings"].as_array().expect("settings").len(), 1);
    assert!(String::from_utf8_lossy(&o.stdout).contains("not in the file yet"));

    // Run again: only the missing setting runs, the first is kept as it was. Its
    // stderr is no terminal, so the progress comes as plain lines, and the run's CPU
    // time is printed beside its wall time.
    let o = study_loud(&out, &["--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("1 already in"), "{e}");
    assert!(
        e.contains("\n1/1 settings, "),
        "no plain progress line in {e}"
    );
    if cfg!(target_os = "linux") {
        assert!(e.contains("s of CPU time;"), "no CPU time in {e}");
    }
    let v = read_json(&file);
    let settings = v["settings"].as_array().expect("settings");
    assert_eq!(settings.len(), 2);
    assert_eq!(settings[0], first["settings"][0]);
    for s in settings {
        for k in [
            "wi",
            "wd",
            "seed",
            "capture_errors",
            "captured",
            "cases",
            "wall_s",
        ] {
            assert!(s.get(k).is_some(), "missing {k}: {s}");
        }
        if cfg!(target_os = "linux") {
            let cpu = s["cpu_s"].as_f64().expect("cpu_s");
            assert!(cpu >= 0.0 && cpu.is_finite(), "cpu_s {cpu}");
        }
        assert_eq!(s["speeds"], "equal");
        assert_eq!(s["captured"].as_array().expect("captured").len(), 3);
        assert_eq!(s["capture_errors"].as_array().expect("errors").len(), 3);
        let cases = s["cases"].as_array().expect("cases");
        assert_eq!(cases.len(), 3);
        for (g, c) in cases.iter().enumerate() {
            assert_eq!(c["goal"].as_u64(), Some(g as u64 + 1));
            for k in ["hypervolume", "invades", "m", "d", "belief_lag_s"] {
                assert!(c.get(k).is_some(), "missing {k}: {c}");
            }
            let hv = c["hypervolume"].as_f64().expect("hv");
            assert!((0.0..=1.0).contains(&hv));
            // m and d belong to an invading front.
            assert_eq!(c["m"].is_null(), !c["invades"].as_bool().expect("bool"));
        }
    }
    assert_eq!(settings[0]["wd"].as_f64(), Some(0.5));
    assert_eq!(settings[1]["wd"].as_f64(), Some(0.6));
    let summary: serde_json::Value =
        serde_json::from_slice(&o.stdout).expect("the summary is JSON");
    assert_eq!(summary["missing"].as_u64(), Some(0));
    assert_eq!(summary["scenarios"][0]["settings"].as_u64(), Some(2));
    let svg = std::fs::read_to_string(format!("{out}/deceivability.svg")).expect("svg");
    assert!(svg.starts_with("<svg") && svg.contains("Fig. 4 threshold"));

    // Nothing left: the file does not change.
    let before = std::fs::read(&file).expect("read");
    let o = study(&out, &[]);
    assert!(o.status.success());
    let after = read_json(&file);
    assert_eq!(after["settings"], read_json_bytes(&before)["settings"]);

    // Another budget is refused with a sentence, and the file is kept.
    let mut args = vec!["study", "deceivability"];
    args.extend(&TINY[..TINY.len() - 1]);
    args.extend(["3", "--out", &out, "--quiet"]);
    failed_with(&run(&args), "a study of another budget", "another budget");
    assert_eq!(read_json(&file)["settings"], after["settings"]);
}

fn read_json_bytes(b: &[u8]) -> serde_json::Value {
    serde_json::from_slice(b).expect("json")
}

#[test]
fn bad_study_input_is_one_sentence() {
    let out = format!("{}/study-bad", env!("CARGO_TARGET_TMPDIR"));
    for (args, needle) in [
        (vec!["--speeds", "warp"], "speeds"),
        (vec!["--speeds", "equal", "--wi", "0.6,x"], "--wi"),
        (vec!["--speeds", "equal", "--pop", "7"], "--pop"),
    ] {
        let mut a = vec!["study", "deceivability", "--out", &out];
        a.extend(args);
        failed_with(&run(&a), &format!("{a:?}"), needle);
    }
    assert!(!std::path::Path::new(&out)
        .join("deceivability.json")
        .exists());
}

/// The shipped study, written before settings recorded their CPU time, still resumes: a
/// run of its whole grid finds every setting done and keeps them as they were.
#[test]
fn the_shipped_study_resumes() {
    let out = common::dir("study-shipped");
    let shipped = read_json(&format!("{}/docs/repro/deceivability.json", root()));
    std::fs::copy(
        format!("{}/docs/repro/deceivability.json", root()),
        out.join("deceivability.json"),
    )
    .expect("copy");
    let o = run(&[
        "study",
        "deceivability",
        "--speeds",
        "equal,superior-invader",
        "--out",
        out.to_str().expect("utf-8 path"),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains(", 0 to run"), "{}", stderr(&o));
    let after = read_json(out.join("deceivability.json").to_str().expect("path"));
    assert_eq!(after["settings"], shipped["settings"]);
}

/// A calibration log is resumed only at the budget it was made with: another `--pop` or
/// `--gens` is refused in one sentence naming what differs, and the log is kept.
#[test]
fn calibrate_refuses_a_log_of_another_budget() {
    let out = common::dir("calibrate-budget");
    let log = out.join("calibration-equal.json");
    let shipped = std::fs::read(format!("{}/docs/repro/calibration-equal.json", root()))
        .expect("the shipped calibration log");
    std::fs::write(&log, &shipped).expect("write");
    let from = format!("{}/docs/repro/deceivability.json", root());
    let calibrate = |pop: &str, gens: &str| {
        run(&[
            "study",
            "calibrate",
            "--speeds",
            "equal",
            "--from",
            &from,
            "--out",
            out.to_str().expect("utf-8 path"),
            "--pop",
            pop,
            "--gens",
            gens,
        ])
    };
    for (pop, gens, said, unsaid) in [
        ("8", "2", "--pop 1000 --gens 400, not --pop 8 --gens 2", ""),
        ("1000", "2", "--gens 400, not --gens 2", "--pop"),
        ("8", "400", "--pop 1000, not --pop 8", "--gens"),
    ] {
        let e = failed_with(
            &calibrate(pop, gens),
            "a calibration of another budget",
            said,
        );
        assert_eq!(e.trim().lines().count(), 1, "{e}");
        assert!(unsaid.is_empty() || !e.contains(unsaid), "{e}");
        assert_eq!(
            std::fs::read(&log).expect("read"),
            shipped,
            "the log changed"
        );
    }
}

/// The narrated-games table of `docs/repro/REPORT.md` is what the shipped fronts play now.
#[test]
fn narrated_games_table_is_current() {
    let papers = paper_stories();
    let mut ours = Vec::new();
    for p in &papers {
        let llp = RuleBaseFile::parse(
            &std::fs::read_to_string(format!(
                "{}/www/policies/llp-{}.json",
                root(),
                p.speeds.name()
            ))
            .expect("read"),
        )
        .expect("llp");
        let front = FrontFile::parse(
            &std::fs::read_to_string(format!(
                "{}/www/policies/fronts/front-{}-g{}-i{}.json",
                root(),
                p.speeds.name(),
                p.goal,
                p.input
            ))
            .expect("read"),
        )
        .expect("front");
        let case = Case::from_rule_base(&llp, p.goal.try_into().expect("goal"));
        let games: Vec<Story> = (0..front.members.len())
            .map(|k| {
                let hlp = InvaderHlp::fuzzy(
                    InputSet::from_number(p.input).expect("input"),
                    front.genes(k).expect("genes"),
                )
                .expect("hlp");
                let r = play(&case, &hlp, true);
                Story::of(&r.trajectory, r.outcome)
            })
            .collect();
        ours.push(games);
    }
    let table = table_md(&papers, &ours);
    let report =
        std::fs::read_to_string(format!("{}/docs/repro/REPORT.md", root())).expect("report");
    assert!(
        report.contains(&table),
        "docs/repro/REPORT.md lacks the current narrated-games table; regenerate it with `feint repro --use-shipped-fronts --out docs/repro`:\n{table}"
    );
}
