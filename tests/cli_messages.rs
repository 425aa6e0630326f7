//! What the command line says to a careless user: a negative number reaches the option's
//! range check, options that cannot apply are refused, an output path under a file is
//! named as such, and a policy path that is not a regular file (a link to an endless
//! device, a FIFO) is refused at once instead of reading forever or blocking.

mod common;

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::{dir, failed_with, feint, policies, stderr};

/// Run `cmd` to its end, killing it if it takes longer than `limit` (a blocked read).
fn run_within(mut cmd: Command, limit: Duration) -> Output {
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn feint");
    let t = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            return child.wait_with_output().expect("output");
        }
        if t.elapsed() > limit {
            child.kill().ok();
            child.wait().ok();
            panic!("feint was still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn evolve(extra: &[&str]) -> Command {
    let mut c = feint();
    c.args([
        "evolve",
        "--speeds",
        "equal",
        "--goal",
        "1",
        "--input",
        "1",
        "--pop",
        "8",
        "--gens",
        "2",
        "--quiet",
        "--policies",
    ])
    .arg(policies())
    .args(extra);
    c
}

#[test]
fn negative_numbers_reach_the_range_check() {
    let d = dir("cli-negative");
    let out = d.join("f.json");
    for flag in ["--crossover", "--mutation"] {
        let mut c = evolve(&[flag, "-0.1", "--out"]);
        c.arg(&out);
        let o = run_within(c, Duration::from_secs(60));
        // The message names the value.
        let e = failed_with(&o, &format!("{flag} -0.1"), "-0.1");
        assert!(!e.contains("unexpected argument"), "{flag}: {e}");
        assert!(!out.exists());
    }
    let mut c = feint();
    c.args([
        "train-llp",
        "--speeds",
        "equal",
        "--epochs",
        "1",
        "--wi",
        "-0.5",
        "--out",
    ])
    .arg(d.join("llp.json"));
    let e = failed_with(&run_within(c, Duration::from_secs(60)), "--wi -0.5", "W_I");
    assert!(!e.contains("unexpected argument"), "{e}");
}

#[test]
fn member_with_non_deceptive_is_refused() {
    for cmd in ["play", "explain"] {
        let mut c = feint();
        c.args([
            cmd,
            "--speeds",
            "equal",
            "--goal",
            "1",
            "--non-deceptive",
            "--member",
            "1",
            "--policies",
        ])
        .arg(policies());
        let o = run_within(c, Duration::from_secs(60));
        let what = format!("{cmd}: --member with --non-deceptive");
        let e = failed_with(&o, &what, "--member");
        assert!(e.contains("--non-deceptive"), "{e}");
    }
}

#[test]
fn out_under_a_file_says_so_before_any_work() {
    let d = dir("cli-out-under-file");
    let file = d.join("a-file");
    std::fs::write(&file, "not a folder").expect("write");
    let out = file.join("sub").join("f.json");
    let mut c = evolve(&["--out"]);
    c.arg(&out);
    let o = run_within(c, Duration::from_secs(60));
    let e = failed_with(&o, "evolve --out under a file", "is a file, not a folder");
    assert!(!e.contains("File exists"), "{e}");
    let mut c = feint();
    c.args(["repro", "--quick", "--out"])
        .arg(file.join("report"));
    let o = run_within(c, Duration::from_secs(60));
    failed_with(&o, "repro --out under a file", "is a file, not a folder");
    // A missing folder is created.
    let made = d.join("new").join("deeper").join("f.json");
    let mut c = evolve(&["--out"]);
    c.arg(&made);
    let o = run_within(c, Duration::from_secs(120));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(made.is_file());
}

/// A policy folder whose equal-speed LLP is `make(path)`, and `feint front`/`play` on it.
fn with_special_llp(name: &str, make: impl Fn(&Path)) -> Output {
    let d = dir(name);
    make(&d.join("llp-equal.json"));
    let mut c = feint();
    c.args([
        "play",
        "--speeds",
        "equal",
        "--goal",
        "1",
        "--non-deceptive",
    ])
    .arg("--policies")
    .arg(&d);
    run_within(c, Duration::from_secs(20))
}

#[test]
fn a_link_to_an_endless_device_is_refused() {
    let o = with_special_llp("cli-dev-zero", |p| {
        std::os::unix::fs::symlink("/dev/zero", p).expect("symlink")
    });
    failed_with(&o, "a link to /dev/zero", "not a regular file");
}

#[test]
fn a_fifo_is_refused_without_blocking() {
    let o = with_special_llp("cli-fifo", |p| {
        let st = Command::new("mkfifo").arg(p).status().expect("mkfifo");
        assert!(st.success());
    });
    failed_with(&o, "a FIFO", "not a regular file");
}

#[test]
fn a_folder_in_place_of_a_file_is_refused() {
    let o = with_special_llp("cli-folder", |p| std::fs::create_dir(p).expect("mkdir"));
    failed_with(&o, "a folder", "is a folder, not a file");
}
