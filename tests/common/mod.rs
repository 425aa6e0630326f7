//! What the command-line tests share: running the binary, reading its JSON, expecting a
//! failure with a given message, and a fresh scratch folder.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// `feint ARGS` in the crate's folder (the shipped policies are found from there).
pub fn feint(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_feint"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .expect("run feint")
}

/// The JSON `feint ARGS` prints; it must succeed.
pub fn json(args: &[&str]) -> serde_json::Value {
    let o = feint(args);
    assert!(
        o.status.success(),
        "feint {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("JSON on stdout")
}

/// `feint ARGS` must fail, and its message must contain `part`.
pub fn fails_with(args: &[&str], part: &str) {
    let o = feint(args);
    assert!(!o.status.success(), "feint {args:?} succeeded");
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains(part), "feint {args:?}: {e}");
}

/// An empty scratch folder of this name under the target's temporary folder.
pub fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

/// The shipped rule base of a scenario.
pub fn llp(speeds: &str) -> feint::learn::file::RuleBaseFile {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("www/policies/llp-{speeds}.json"));
    let text = std::fs::read_to_string(&p).expect("shipped rule base");
    feint::learn::file::RuleBaseFile::parse(&text).expect("parse rule base")
}
