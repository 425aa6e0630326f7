//! The command line's messages and exits under hostile or unusual use: a huge flag value
//! is quoted once and cut short, a refusal names what differs, a closed pipe ends the
//! run quietly.

mod common;

use std::io::Read;
use std::process::Stdio;

use common::{dir, feint, policies, run, stderr};

/// A 100,000-character `--defender` gives one short sentence, quoting the value once.
#[test]
fn a_huge_flag_value_is_quoted_once_and_short() {
    let long = "x".repeat(100_000);
    for spec in [
        long.clone(),
        format!("bayes:kappa={long}"),
        format!("bayes:{long}=2"),
    ] {
        let o = run(&[
            "play",
            "--speeds",
            "equal",
            "--goal",
            "1",
            "--input",
            "1",
            "--defender",
            &spec,
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", &stderr(&o)[..200]);
        let e = stderr(&o);
        assert!(e.len() < 400, "{} bytes on stderr", e.len());
        assert_eq!(e.lines().count(), 1, "{e}");
        // One quote of 60 characters: six runs of ten x.
        assert_eq!(e.matches("xxxxxxxxxx").count(), 6, "{e}");
        assert!(e.contains("(100000 characters)"), "{e}");
    }
    // A refused number that its parser does not quote is quoted by the CLI, once.
    let o = run(&["evolve", "--pop", &"7".repeat(5000)]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(e.len() < 400 && e.contains("(5000 characters)"), "{e}");
}

/// A checkpoint of another defender is refused with what differs, not with two equal
/// descriptions.
#[test]
fn a_checkpoint_of_another_defender_names_the_difference() {
    let d = dir("reliab-ckpt-defender");
    let out = d.join("front.json");
    let base = [
        "evolve", "--speeds", "equal", "--goal", "1", "--input", "1", "--pop", "8", "--gens", "3",
        "--quiet",
    ];
    let ok = feint()
        .args(base)
        .args(["--policies", &policies(), "--stop-after", "1", "--out"])
        .arg(&out)
        .args(["--defender", "guard"])
        .output()
        .expect("run feint");
    assert!(ok.status.success(), "{}", stderr(&ok));
    let o = feint()
        .args(base)
        .args(["--policies", &policies(), "--resume", "--out"])
        .arg(&out)
        .args(["--defender", "bayes"])
        .output()
        .expect("run feint");
    assert!(!o.status.success());
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.contains("defender guard") && e.contains("defender guard, not bayes:kappa=1"),
        "{e}"
    );
    // Without --resume, the same: the difference is named.
    let o = feint()
        .args(base)
        .args(["--policies", &policies(), "--out"])
        .arg(&out)
        .args(["--defender", "smoothed"])
        .output()
        .expect("run feint");
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(e.contains("defender guard, not smoothed:tau=0.5"), "{e}");
}

/// `feint … | head`: the reader goes away, feint ends quietly with SIGPIPE's status.
#[test]
fn a_closed_pipe_ends_the_run_quietly() {
    let mut child = feint()
        .args([
            "play", "--speeds", "equal", "--goal", "1", "--input", "1", "--json",
        ])
        .args(["--policies", &policies()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn feint");
    // Close the read end at once, as `head -c 0` would.
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .take()
        .expect("stderr")
        .read_to_string(&mut err)
        .expect("read stderr");
    let status = child.wait().expect("wait");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.is_empty(), "{err}");
    assert_eq!(status.code(), Some(141), "{err}");
}
