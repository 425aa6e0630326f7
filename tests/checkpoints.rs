//! Checkpoints of `feint evolve`: a damaged one is refused with a sentence (every value is
//! held to its settings, as a front file is), a run never writes a file its own loader
//! refuses, and overwriting is explicit: a checkpoint of other settings needs `--force`,
//! `--resume` without a checkpoint says it starts fresh, resuming a finished run is done
//! at once, and a killed run's temporary files are cleared by the next run of the same
//! output.

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

use feint::deception::front::FrontFile;
use feint::experiment::evolve::EvolveState;
use feint::learn::file::RuleBaseFile;
use serde_json::{json, Value};

use common::{dir, failed_with, feint, policies, stderr};

/// `feint evolve` on a small case (population 8, `gens` generations) writing `out`.
fn evolve(out: &Path, gens: u32, extra: &[&str]) -> Output {
    feint()
        .args([
            "evolve", "--speeds", "equal", "--goal", "3", "--input", "2", "--pop", "8", "--quiet",
            "--gens",
        ])
        .arg(gens.to_string())
        .arg("--policies")
        .arg(policies())
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .expect("run feint")
}

fn ckpt(out: &Path) -> PathBuf {
    PathBuf::from(format!("{}.ckpt", out.display()))
}

/// A run of 4 generations stopped after 2: its output path and checkpoint text.
fn stopped_run(name: &str) -> (PathBuf, String) {
    let d = dir(name);
    let out = d.join("f.json");
    let o = evolve(&out, 4, &["--stop-after", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(ckpt(&out)).expect("checkpoint written");
    (out, text)
}

/// What is damaged, the damage, and a word the refusal must contain.
type Damage = (&'static str, Box<dyn Fn(&mut Value)>, &'static str);

#[test]
fn damaged_checkpoints_are_refused_with_a_sentence() {
    let (out, text) = stopped_run("ckpt-damaged");
    let good: Value = serde_json::from_str(&text).expect("json");
    EvolveState::from_checkpoint(&text).expect("the run's own checkpoint loads");
    let cases: Vec<Damage> = vec![
        (
            "objective -1e308",
            Box::new(|v| v["nsga"]["population"]["objectives"][3] = json!(-1e308)),
            "objective",
        ),
        (
            "generation 0",
            Box::new(|v| v["nsga"]["generation"] = json!(0)),
            "generation",
        ),
        (
            "generation 140",
            Box::new(|v| v["nsga"]["generation"] = json!(140)),
            "generation",
        ),
        (
            "generation 2^63",
            Box::new(|v| v["nsga"]["generation"] = json!(1u64 << 63)),
            "generation",
        ),
        (
            "empty history",
            Box::new(|v| v["hypervolume"] = json!([])),
            "hypervolume",
        ),
        (
            "history 1e300",
            Box::new(|v| v["hypervolume"][1] = json!(1e300)),
            "hypervolume",
        ),
        (
            "evaluations 0",
            Box::new(|v| v["nsga"]["evaluations"] = json!(0)),
            "evaluations",
        ),
        (
            "unknown field at the top",
            Box::new(|v| v["extra"] = json!(1)),
            "unknown field",
        ),
        (
            "unknown field in nsga",
            Box::new(|v| v["nsga"]["extra"] = json!(1)),
            "unknown field",
        ),
        (
            "unknown field in the population",
            Box::new(|v| v["nsga"]["population"]["extra"] = json!(1)),
            "unknown field",
        ),
        (
            "a rank that is not the population's",
            Box::new(|v| v["nsga"]["population"]["rank"][0] = json!(7)),
            "rank",
        ),
        (
            "negative wall time",
            Box::new(|v| v["wall_s"] = json!(-3.0)),
            "wall_s",
        ),
        (
            "a seed that is not the settings'",
            Box::new(|v| v["nsga"]["seed"] = json!(99)),
            "seed",
        ),
    ];
    for (what, edit, word) in &cases {
        let mut v = good.clone();
        edit(&mut v);
        let e = EvolveState::from_checkpoint(&v.to_string())
            .err()
            .unwrap_or_else(|| panic!("{what}: the damaged checkpoint was accepted"));
        assert!(e.contains(word) && !e.contains('\n'), "{what}: {e}");
        // And through the command line: refused, and no front is written.
        std::fs::write(ckpt(&out), v.to_string()).expect("write");
        failed_with(&evolve(&out, 4, &["--resume"]), what, word);
        assert!(!out.exists(), "{what}: a front was written");
    }
}

#[test]
fn every_file_a_run_writes_loads_with_its_loader() {
    let d = dir("ckpt-round-trip");
    // Every checkpoint of a run, generation by generation, then its front.
    let out = d.join("f.json");
    for g in 1..=3 {
        let extra: &[&str] = if g == 1 {
            &["--stop-after", "1"]
        } else {
            &["--stop-after", "1", "--resume"]
        };
        let o = evolve(&out, 4, extra);
        assert!(o.status.success(), "{}", stderr(&o));
        let st = EvolveState::from_checkpoint(&std::fs::read_to_string(ckpt(&out)).expect("ckpt"))
            .unwrap_or_else(|e| panic!("checkpoint after generation {g}: {e}"));
        assert_eq!(st.generation(), g);
        // Its front so far is a front file the loader accepts (the page exports it).
        FrontFile::parse(&st.front_file().to_json())
            .unwrap_or_else(|e| panic!("front after generation {g}: {e}"));
    }
    let o = evolve(&out, 4, &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    FrontFile::parse(&std::fs::read_to_string(&out).expect("front")).expect("front loads");
    // A trained rule base.
    let llp = d.join("llp.json");
    let o = feint()
        .args([
            "train-llp",
            "--speeds",
            "superior-defender",
            "--epochs",
            "30",
            "--quiet",
            "--out",
        ])
        .arg(&llp)
        .output()
        .expect("run");
    assert!(o.status.success(), "{}", stderr(&o));
    RuleBaseFile::parse(&std::fs::read_to_string(&llp).expect("llp")).expect("llp loads");
    // Every front of a (small) reproduction.
    let report = d.join("repro");
    let o = feint()
        .args([
            "repro",
            "--quick",
            "--pop",
            "8",
            "--gens",
            "2",
            "--policies",
        ])
        .arg(policies())
        .arg("--out")
        .arg(&report)
        .output()
        .expect("run");
    assert!(o.status.success(), "{}", stderr(&o));
    let mut n = 0;
    for e in std::fs::read_dir(report.join("fronts")).expect("fronts") {
        let p = e.expect("entry").path();
        FrontFile::parse(&std::fs::read_to_string(&p).expect("read"))
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        n += 1;
    }
    assert_eq!(n, 27);
}

#[test]
fn a_checkpoint_of_other_settings_is_kept_without_force() {
    let (out, text) = stopped_run("ckpt-other-settings");
    // Another population, no --resume: refused, the checkpoint untouched.
    let o = feint()
        .args([
            "evolve",
            "--speeds",
            "equal",
            "--goal",
            "3",
            "--input",
            "2",
            "--pop",
            "12",
            "--gens",
            "2",
            "--quiet",
            "--policies",
        ])
        .arg(policies())
        .arg("--out")
        .arg(&out)
        .output()
        .expect("run");
    failed_with(&o, "another population without --force", "--force");
    assert_eq!(std::fs::read_to_string(ckpt(&out)).expect("ckpt"), text);
    assert!(!out.exists());
    // With --force it starts over.
    let o = evolve(&out, 2, &["--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.exists());
}

#[test]
fn resume_without_a_checkpoint_says_it_starts_fresh() {
    let d = dir("ckpt-none");
    let out = d.join("f.json");
    let o = evolve(&out, 2, &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("no checkpoint; starting fresh"),
        "{}",
        stderr(&o)
    );
    assert!(out.exists());
}

#[test]
fn resuming_a_finished_run_is_done() {
    let d = dir("ckpt-finished");
    let out = d.join("f.json");
    let o = evolve(&out, 3, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let front = std::fs::read_to_string(&out).expect("front");
    let modified = std::fs::metadata(&out)
        .expect("meta")
        .modified()
        .expect("mtime");
    let o = evolve(&out, 3, &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("already finished"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&out).expect("front"), front);
    assert_eq!(
        std::fs::metadata(&out)
            .expect("meta")
            .modified()
            .expect("mtime"),
        modified,
        "the front was not written again"
    );
    assert!(!ckpt(&out).exists());
}

#[test]
fn a_killed_runs_temporary_files_are_removed_at_start() {
    let d = dir("ckpt-stale-tmp");
    let out = d.join("f.json");
    // What a run killed mid-write leaves: its pid is long gone.
    let stale = [
        d.join(".f.json.ckpt.999999999.tmp"),
        d.join(".f.json.999999999.tmp"),
    ];
    let other = d.join(".g.json.ckpt.999999999.tmp");
    for p in stale.iter().chain([&other]) {
        std::fs::write(p, "partial").expect("write");
    }
    let o = evolve(&out, 2, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    for p in &stale {
        assert!(!p.exists(), "{} was left", p.display());
    }
    assert!(
        other.exists(),
        "another output's file is not this run's to remove"
    );
}
