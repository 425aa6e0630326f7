//! `feint evolve`: a run killed mid-way and continued with `--resume` ends with the same
//! front as an uninterrupted run; output files are never half-written.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use feint::deception::front::FrontFile;

fn feint() -> Command {
    Command::new(env!("CARGO_BIN_EXE_feint"))
}

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

const ARGS: [&str; 12] = [
    "evolve", "--speeds", "equal", "--goal", "3", "--input", "2", "--pop", "40", "--gens", "25",
    "--quiet",
];

fn policies() -> String {
    format!("{}/www/policies", env!("CARGO_MANIFEST_DIR"))
}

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
    let o = feint()
        .args([
            "evolve",
            "--speeds",
            "fast",
            "--goal",
            "1",
            "--input",
            "1",
            "--out",
            "/tmp/x.json",
        ])
        .output()
        .expect("run");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown speed scenario \"fast\""));
    let o = feint()
        .args([
            "evolve",
            "--speeds",
            "equal",
            "--goal",
            "4",
            "--input",
            "1",
            "--out",
            "/tmp/x.json",
        ])
        .output()
        .expect("run");
    assert!(!o.status.success());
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
    assert!(!o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("version 9 is not supported"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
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
