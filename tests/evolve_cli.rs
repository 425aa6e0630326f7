//! `feint evolve`: a run killed mid-way and continued with `--resume` ends with the same
//! front as an uninterrupted run; output files are never half-written.

mod common;

use std::path::Path;
use std::time::{Duration, Instant};

use feint::deception::front::FrontFile;

use common::{dir, failed_with, fails_with, feint, policies};

const ARGS: [&str; 12] = [
    "evolve", "--speeds", "equal", "--goal", "3", "--input", "2", "--pop", "40", "--gens", "25",
    "--quiet",
];

fn run_to_end(out: &Path, extra: &[&str]) -> FrontFile {
    let st = feint()
        .args(ARGS)
        .args(["--policies", &policies(), "--out"])
        .arg(out)
        .args(extra)
        .status()
        .expect("run feint");
    assert!(st.success());
    FrontFile::parse(&std::fs::read_to_string(out).expect("front written")).expect("valid front")
}

fn same_front(a: &FrontFile, b: &FrontFile) {
    assert_eq!(a.members, b.members);
    assert_eq!(a.hypervolume, b.hypervolume);
    assert_eq!(a.evaluations, b.evaluations);
    assert_eq!(a.settings, b.settings);
}

#[test]
fn stop_and_resume_equals_uninterrupted() {
    let d = dir("evolve-stop");
    let whole = run_to_end(&d.join("whole.json"), &[]);
    let out = d.join("parts.json");
    let st = feint()
        .args(ARGS)
        .args(["--policies", &policies(), "--out"])
        .arg(&out)
        .args(["--stop-after", "7"])
        .status()
        .expect("run");
    assert!(st.success());
    assert!(!out.exists(), "no front before the end");
    let resumed = run_to_end(&out, &["--resume"]);
    same_front(&whole, &resumed);
    assert_eq!(whole.hypervolume.len(), 25);
}

#[test]
fn killed_run_resumes_to_the_same_front() {
    let d = dir("evolve-kill");
    let whole = run_to_end(&d.join("whole.json"), &[]);
    let out = d.join("killed.json");
    let ckpt = d.join("killed.json.ckpt");
    let mut child = feint()
        .args(ARGS)
        .args(["--policies", &policies(), "--out"])
        .arg(&out)
        .spawn()
        .expect("spawn");
    // Kill it (SIGKILL: no chance to clean up) once a checkpoint exists.
    let t = Instant::now();
    while !ckpt.exists() && t.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().ok();
    child.wait().ok();
    assert!(ckpt.exists(), "a checkpoint was written");
    if !out.exists() {
        let resumed = run_to_end(&out, &["--resume"]);
        same_front(&whole, &resumed);
    } else {
        // The run finished before the kill landed; its front must still be the same.
        same_front(
            &whole,
            &FrontFile::parse(&std::fs::read_to_string(&out).expect("read")).expect("parse"),
        );
    }
}

#[test]
fn bad_flags_and_files_give_clear_errors() {
    let game = |speeds: &'static str, goal: &'static str| {
        [
            "evolve",
            "--speeds",
            speeds,
            "--goal",
            goal,
            "--input",
            "1",
            "--out",
            "/tmp/x.json",
        ]
    };
    fails_with(&game("fast", "1"), "unknown speed scenario \"fast\"");
    fails_with(&game("equal", "4"), "goal must be 1, 2 or 3, got 4");
    let d = dir("evolve-bad");
    std::fs::write(
        d.join("llp-equal.json"),
        "{\"format\": \"feint-llp\", \"version\": 9}",
    )
    .expect("write");
    let o = feint()
        .args([
            "evolve", "--speeds", "equal", "--goal", "1", "--input", "1", "--out",
        ])
        .arg(d.join("f.json"))
        .arg("--policies")
        .arg(&d)
        .output()
        .expect("run");
    failed_with(&o, "an LLP file of version 9", "version 9 is not supported");
    assert!(!d.join("f.json").exists());
}

#[test]
fn runs_too_large_to_hold_are_refused_before_allocating() {
    let d = dir("evolve-huge");
    let out = d.join("f.json");
    let o = feint()
        .args([
            "evolve",
            "--speeds",
            "equal",
            "--goal",
            "1",
            "--input",
            "1",
            "--pop",
            "100000000",
            "--policies",
        ])
        .arg(policies())
        .arg("--out")
        .arg(&out)
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(
        err.trim_end(),
        "feint: population must be from 4 to 20000, got 100000000"
    );
    assert!(!out.exists() && !d.join("f.json.ckpt").exists());
    let o = feint()
        .args(["moo-bench", "--problem", "zdt1", "--pop", "100000000"])
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("GB of genes, more than the"), "{err}");
}
