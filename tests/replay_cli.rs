//! `feint play --replay`, `--save-replay` and `--svg`: a saved game replays to the same
//! rows, a defend game made by the core replays natively with its observers, the figure
//! is one file whichever way the game is given, and a bad replay is one sentence with
//! nothing written.

mod common;

use common::{dir, fails_with, json, llp, run};
use feint::belief::Defender;
use feint::deception::replay::{defend_draw, FrontKind, Invader, Mode, Recorder, Replay};
use feint::deception::{Case, InputSet, InvaderHlp};
use feint::game::Speeds;

#[test]
fn a_saved_game_replays_to_the_same_rows_and_figure() {
    let d = dir("saved");
    let (file, svg1, svg2) = (d.join("g.json"), d.join("a.svg"), d.join("b.svg"));
    let (f, s1, s2) = (
        file.to_str().expect("path"),
        svg1.to_str().expect("path"),
        svg2.to_str().expect("path"),
    );
    let direct = [
        "play",
        "--speeds",
        "superior-invader",
        "--goal",
        "3",
        "--input",
        "2",
        "--start",
        "box:11",
        "--defender",
        "guard",
    ];
    let a = json(&[&direct[..], &["--json", "--save-replay", f, "--svg", s1]].concat());
    let b = json(&["play", "--replay", f, "--json", "--svg", s2]);
    for key in [
        "trajectory",
        "posterior",
        "outcome",
        "goal_changes",
        "terminal_distance",
        "start",
    ] {
        assert_eq!(a[key], b[key], "{key}");
    }
    assert_eq!(b["mode"], "watch");
    // The file's text replays the same from the command line as a text.
    let text = b["replay"].as_str().expect("replay text");
    let c = json(&["play", "--replay", text, "--json"]);
    assert_eq!(a["trajectory"], c["trajectory"]);
    // Watching, the game's own belief model is the belief column.
    let column: Vec<f64> = a["trajectory"]
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| r[8].as_f64().expect("belief"))
        .collect();
    let own: Vec<f64> = b["observers"]["guard"]
        .as_array()
        .expect("guard observer")
        .iter()
        .map(|x| x.as_f64().expect("belief"))
        .collect();
    assert_eq!(own, column);
    assert_eq!(b["observers"].as_object().map(|o| o.len()), Some(4));
    let fig = std::fs::read_to_string(&svg1).expect("svg");
    assert!(fig.starts_with("<svg") && fig.contains("the models"));
    assert_eq!(fig, std::fs::read_to_string(&svg2).expect("svg"));
}

/// A defend game stepped by the core (the page's path) replays natively, row for row,
/// with the observers, the belief summaries and the invader against every model.
#[test]
fn a_defend_game_replays_natively() {
    let (goal, start) = defend_draw(5);
    let mut header = Replay::new(
        Mode::DefendGoal,
        Speeds::Equal,
        goal,
        Invader::Evolved {
            input: InputSet::One,
            front: FrontKind::Robust,
            member: 0,
            against: Defender::DistanceDecrease,
        },
        Defender::DistanceDecrease,
        start,
        5,
    );
    let front_path = format!(
        "{}/www/policies/fronts/robust/front-equal-g{}-i1.json",
        common::root(),
        goal
    );
    let front = feint::deception::front::FrontFile::parse(
        &std::fs::read_to_string(front_path).expect("front"),
    )
    .expect("front");
    let hlp = InvaderHlp::fuzzy(InputSet::One, front.genes(0).expect("genes")).expect("hlp");
    let case = Case::from_rule_base(&llp("equal"), goal);
    header.inputs.clear();
    let mut rec = Recorder::new(&header, case, hlp).expect("recorder");
    let mut k = 0;
    while rec.step(1 + (k / 25 % 3) as i8).is_none() {
        k += 1;
    }
    let text = rec.replay().encode();
    let v = json(&["play", "--replay", &text, "--json"]);
    let want = serde_json::to_value(&rec.result().expect("over").trajectory).expect("rows");
    assert_eq!(v["trajectory"], want);
    assert_eq!(v["mode"], "defend");
    assert_eq!(v["true_goal"], goal.number());
    for d in Defender::all_default() {
        let name = d.to_string();
        assert_eq!(
            v["observers"][&name].as_array().map(Vec::len),
            want.as_array().map(Vec::len),
            "{name}"
        );
        assert!(v["beliefs"][&name]["pretended_share"].is_number());
    }
    assert!(v["beliefs"]["game"]["pretended_share"].is_number());
    assert_eq!(v["against_models"].as_array().map(Vec::len), Some(4));
}

#[test]
fn a_bad_replay_is_one_sentence_and_writes_nothing() {
    let d = dir("bad");
    let out = d.join("x.svg");
    let saved = d.join("r.json");
    let o = run(&[
        "play",
        "--speeds",
        "equal",
        "--goal",
        "1",
        "--non-deceptive",
        "--save-replay",
        saved.to_str().expect("p"),
    ]);
    assert!(o.status.success());
    let text = {
        let f = std::fs::read_to_string(d.join("r.json")).expect("file");
        let v: serde_json::Value = serde_json::from_str(&f).expect("json");
        v["replay"].as_str().expect("text").to_string()
    };
    let body = &text[..text.rfind('_').expect("sum")];
    let garbage = d.join("garbage.json");
    std::fs::write(&garbage, "{\"format\": \"feint-replay\", \"version\": 1").expect("write");
    let out_path = out.to_str().expect("path");
    for (replay, part) in [
        ("R1_w_e", "cut short"),
        (&text[..text.len() - 4], "checksum is incomplete"),
        (&text.replacen("R1_", "R9_", 1), "newer feint"),
        (
            &format!("{}_00000000", body.replacen("_e_", "_i_", 1)),
            "checksum does not match",
        ),
        ("nothing-here", "neither a file nor a replay text"),
        (garbage.to_str().expect("p"), "replay file"),
    ] {
        let e = fails_with(&["play", "--replay", replay, "--svg", out_path], part);
        assert_eq!(e.trim().lines().count(), 1, "{e}");
        assert!(!out.exists(), "{replay}: wrote the figure");
    }
    // A replay and a case given together is refused before anything runs.
    let o = run(&["play", "--replay", &text, "--speeds", "equal"]);
    assert!(!o.status.success());
}
