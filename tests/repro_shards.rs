//! `feint repro --shard K/N` and `--merge`: the shards of a run, merged, are the
//! one-machine run (REPORT.md, results.json, figures and fronts, byte for byte but for
//! the wall times, the one thing that depends on the machine), and bad splits or merges
//! are refused with a sentence before anything is written.

mod common;
use common::{dir, failed_with, run, stderr};

use std::path::{Path, PathBuf};

/// A quick reproduction with robust fronts and few held-out starts, so the test is short.
const QUICK: [&str; 4] = ["--quick", "--robust", "--held-out", "40"];

fn repro(extra: &[&str], out: &Path) {
    let out = out.to_str().expect("utf-8 path");
    let o = run(&[&["repro"][..], &QUICK, extra, &["--out", out]].concat());
    assert!(o.status.success(), "repro {extra:?}: {}", stderr(&o));
}

/// A copy of the folder `from` (and everything in it) at `to`.
fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("create");
    for e in std::fs::read_dir(from).expect("read dir") {
        let p = e.expect("entry").path();
        let q = to.join(p.file_name().expect("name"));
        if p.is_dir() {
            copy_dir(&p, &q);
        } else {
            std::fs::copy(&p, &q).expect("copy");
        }
    }
}

/// Every file under `d`, relative to it, sorted.
fn files(d: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut todo = vec![d.to_path_buf()];
    while let Some(x) = todo.pop() {
        for e in std::fs::read_dir(&x).expect("read dir") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                todo.push(p);
            } else {
                out.push(p.strip_prefix(d).expect("under d").to_path_buf());
            }
        }
    }
    out.sort();
    out
}

/// The text with every wall time replaced by `#`: the number after each `"wall_s":` key,
/// and the numbers of the report's lines that start with "Wall time".
fn mask_wall(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.split_inclusive('\n') {
        if line.starts_with("Wall time") {
            let (body, end) = match line.strip_suffix('\n') {
                Some(b) => (b, "\n"),
                None => (line, ""),
            };
            let masked: String = body
                .split(' ')
                .map(|w| {
                    if w.starts_with(|c: char| c.is_ascii_digit()) {
                        "#"
                    } else {
                        w
                    }
                })
                .collect::<Vec<_>>()
                .join(" ");
            out.push_str(&masked);
            out.push_str(end);
            continue;
        }
        let mut rest = line;
        while let Some(at) = rest.find("\"wall_s\":") {
            let (head, tail) = rest.split_at(at + "\"wall_s\":".len());
            out.push_str(head);
            let tail = tail.trim_start_matches(' ');
            let end = tail
                .find(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))
                .unwrap_or(tail.len());
            out.push('#');
            rest = &tail[end..];
        }
        out.push_str(rest);
    }
    out
}

#[test]
fn merged_shards_are_the_one_machine_run() {
    let base = dir("repro-shards");
    let one = base.join("one");
    repro(&[], &one);
    let shards: Vec<PathBuf> = (1..=3).map(|k| base.join(format!("shard{k}"))).collect();
    for (k, s) in shards.iter().enumerate() {
        repro(&["--shard", &format!("{}/3", k + 1)], s);
        assert!(
            s.join("shard.json").exists(),
            "shard {} wrote no shard.json",
            k + 1
        );
        assert!(!s.join("REPORT.md").exists(), "a shard writes no report");
    }
    // Each run is in exactly one shard: 54 fronts (27 paper-start, 27 robust) in all.
    let fronts: usize = shards.iter().map(|s| files(&s.join("fronts")).len()).sum();
    assert_eq!(fronts, 54);
    let merged = base.join("merged");
    let mut args = vec!["repro", "--merge"];
    // In another order than 1, 2, 3: the merge does not depend on it.
    let order = [&shards[2], &shards[0], &shards[1]];
    for s in order {
        args.push(s.to_str().expect("utf-8 path"));
    }
    args.extend(["--out", merged.to_str().expect("utf-8 path")]);
    let o = run(&args);
    assert!(o.status.success(), "merge: {}", stderr(&o));

    let (a, b) = (files(&one), files(&merged));
    assert_eq!(a, b, "the merge wrote other files than the one-machine run");
    assert!(a.contains(&PathBuf::from("REPORT.md")));
    assert!(a.contains(&PathBuf::from("results.json")));
    assert!(a.contains(&PathBuf::from("figures/held-out.svg")));
    assert_eq!(a.iter().filter(|p| p.starts_with("fronts")).count(), 54);
    for f in &a {
        let x = std::fs::read_to_string(one.join(f)).expect("one-machine file");
        let y = std::fs::read_to_string(merged.join(f)).expect("merged file");
        assert!(
            mask_wall(&x) == mask_wall(&y),
            "{} differs between the one-machine run and the merge",
            f.display()
        );
    }
    let md = std::fs::read_to_string(merged.join("REPORT.md")).expect("report");
    assert!(
        md.contains("## Deception on unseen starts"),
        "no held-out section"
    );
}

#[test]
fn the_wall_mask_masks_only_wall_times() {
    assert_eq!(
        mask_wall("{\"a\":1.5,\"wall_s\":12.25,\"b\":2}"),
        "{\"a\":1.5,\"wall_s\":#,\"b\":2}"
    );
    assert_eq!(mask_wall("  \"wall_s\": 3e-2\n"), "  \"wall_s\":#\n");
    assert_eq!(
        mask_wall("Wall time of the 27 evolve runs: 183.0 s. LLPs 7\nrate 61.0 %\n"),
        "Wall time of the # evolve runs: # s. LLPs #\nrate 61.0 %\n"
    );
}

#[test]
fn bad_splits_and_merges_are_refused_and_write_nothing() {
    let base = dir("repro-shards-bad");
    let out = base.join("out");
    let o = out.to_str().expect("utf-8 path");
    for (shard, part) in [
        ("4/3", "1 <= K <= N"),
        ("0/3", "1 <= K <= N"),
        ("1/0", "N >= 1"),
        ("2", "K/N"),
        ("a/3", "whole numbers"),
    ] {
        let r = run(&["repro", "--quick", "--shard", shard, "--out", o]);
        failed_with(&r, &format!("--shard {shard}"), part);
        assert!(!out.exists(), "--shard {shard} wrote {}", out.display());
    }
    let r = run(&[
        "repro",
        "--use-shipped-fronts",
        "--shard",
        "1/2",
        "--out",
        o,
    ]);
    failed_with(&r, "a shard of no runs", "has none");
    assert!(!out.exists());

    // Shards 1 and 2 of 2 of a quick run, robust runs only (the paper-start fronts are
    // the shipped ones), so the split is small.
    let split = |k: u32, extra: &[&str]| {
        let d = base.join(format!("s{k}{}", extra.join("")));
        let r = run(&[
            &[
                "repro",
                "--quick",
                "--use-shipped-fronts",
                "--robust",
                "--shard",
                &format!("{k}/2"),
                "--out",
                d.to_str().expect("utf-8 path"),
            ][..],
            extra,
        ]
        .concat());
        assert!(r.status.success(), "shard {k}/2: {}", stderr(&r));
        d
    };
    let s1 = split(1, &[]);
    let s2 = split(2, &[]);
    let s2_other = split(2, &["--robust-gens", "2"]);
    let p = |d: &Path| d.to_str().expect("utf-8 path").to_string();
    let merge = |dirs: &[String], what: &str, part: &str| {
        let mut args = vec!["repro".to_string(), "--merge".into()];
        args.extend(dirs.iter().cloned());
        args.extend(["--out".into(), o.into()]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let e = failed_with(&run(&args), what, part);
        assert_eq!(e.trim().lines().count(), 1, "{what}: not one sentence: {e}");
        assert!(!out.exists(), "{what} wrote {}", out.display());
    };
    merge(&[p(&s1)], "an incomplete merge", "shard 2/2 is missing");
    merge(
        &[p(&s1), p(&s1), p(&s2)],
        "an overlapping merge",
        "given twice",
    );
    merge(
        &[p(&s1), p(&base.join("nowhere"))],
        "a missing shard folder",
        "does not exist",
    );
    merge(
        &[p(&s1), p(&s2_other)],
        "shards of two budgets",
        "different budgets",
    );
    // Copies of shard 1 with its shard.json or one of its fronts edited: each is refused
    // in one sentence, before anything is written.
    let tampered = |name: &str, file: &str, edit: &dyn Fn(String) -> String| {
        let d = base.join(name);
        copy_dir(&s1, &d);
        let f = d.join(file);
        let text = std::fs::read_to_string(&f).expect("shard file");
        let edited = edit(text.clone());
        assert_ne!(edited, text, "{name}: the edit changed nothing");
        std::fs::write(&f, edited).expect("write");
        p(&d)
    };
    let shard_json =
        |from: &'static str, to: &'static str| move |t: String| t.replacen(from, to, 1);
    merge(
        &[
            tampered("k0", "shard.json", &shard_json("\"k\": 1", "\"k\": 0")),
            p(&s2),
        ],
        "a shard numbered 0",
        "1 <= K <= N",
    );
    merge(
        &[
            tampered(
                "nmax",
                "shard.json",
                &shard_json("\"n\": 2", "\"n\": 4294967295"),
            ),
            p(&s2),
        ],
        "a shard of 4294967295",
        "are not those of shard 1/4294967295",
    );
    merge(
        &[
            tampered(
                "heldout",
                "shard.json",
                &shard_json("\"held_out\": 40", "\"held_out\": 100000000"),
            ),
            p(&s2),
        ],
        "a plan beyond the held-out bound",
        "held-out starts must number from 1 to 100000",
    );
    let robust = "fronts/robust/front-equal-g1-i1.json";
    let other = std::fs::read_to_string(s1.join("fronts/robust/front-equal-g1-i3.json"))
        .expect("shard 1 has the front of equal G1 input 3");
    merge(
        &[tampered("foreign", robust, &|_| other.clone()), p(&s2)],
        "a front of another case",
        "holds case equal G1 input 3",
    );
    merge(
        &[
            tampered(
                "llp",
                robust,
                &shard_json("\"llp\":\"llp-", "\"llp\":\"llp-other-"),
            ),
            p(&s2),
        ],
        "a front of other LLPs",
        "was evolved with the LLPs",
    );

    // A shard stopped before its end has no shard.json.
    std::fs::remove_file(s2.join("shard.json")).expect("remove");
    merge(
        &[p(&s1), p(&s2)],
        "an unfinished shard",
        "not a finished shard",
    );
}
