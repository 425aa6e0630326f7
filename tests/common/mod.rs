//! What the command-line tests share: the `feint` cargo built for them, the shipped
//! policies, a fresh scratch folder per test, and runs that must fail with a sentence.
//! Each test target uses its own part of it.
#![allow(dead_code)]

pub mod golden;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The crate's root, where the shipped policies are.
pub fn root() -> &'static str {
    env!("CARGO_MANIFEST_DIR")
}

/// The `feint` binary, run from the crate's root (so default paths are the shipped ones).
pub fn feint() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_feint"));
    c.current_dir(root());
    c
}

/// `feint ARGS`, run to its end.
pub fn run(args: &[&str]) -> Output {
    feint().args(args).output().expect("run feint")
}

/// The shipped policies folder.
pub fn policies() -> String {
    format!("{}/www/policies", root())
}

/// An empty folder `name` under cargo's temporary folder for this test target, emptied
/// first if an earlier run left it.
pub fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts that the run `o` (`what` names it) failed with `part` in its message, and
/// returns the message.
pub fn failed_with(o: &Output, what: &str, part: &str) -> String {
    let e = stderr(o);
    assert!(!o.status.success(), "{what} succeeded: {e}");
    assert!(e.contains(part), "{what}: no {part:?} in {e}");
    e
}

/// `feint ARGS`, which must fail with `part` in its message; returns the message.
pub fn fails_with(args: &[&str], part: &str) -> String {
    failed_with(&run(args), &format!("feint {args:?}"), part)
}

/// The JSON `feint ARGS` prints; it must succeed.
pub fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(o.status.success(), "feint {args:?}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("JSON on stdout")
}

/// The shipped rule base of a scenario.
pub fn llp(speeds: &str) -> feint::learn::file::RuleBaseFile {
    let p = Path::new(root()).join(format!("www/policies/llp-{speeds}.json"));
    let text = std::fs::read_to_string(&p).expect("shipped rule base");
    feint::learn::file::RuleBaseFile::parse(&text).expect("parse rule base")
}
