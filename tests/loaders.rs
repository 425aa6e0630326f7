//! The loaders reject what `docs/FORMATS.md` says they reject: unknown fields at every
//! level, keys given twice, fronts whose members are out of order, repeated, dominated or
//! more than the population, an empty hypervolume history, a negative wall time, and
//! files larger than the stated limit. The shipped files still load.

use feint::deception::front::FrontFile;
use feint::format::MAX_FILE_BYTES;
use feint::game::Speeds;
use feint::learn::file::RuleBaseFile;
use serde_json::{json, Value};

fn read(rel: &str) -> String {
    let p = format!("{}/{rel}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
}

fn llp() -> Value {
    serde_json::from_str(&read("www/policies/llp-equal.json")).expect("json")
}

/// A shipped front with six members (equal speeds, G3, input set 3).
fn front() -> Value {
    serde_json::from_str(&read("www/policies/fronts/front-equal-g3-i3.json")).expect("json")
}

/// Where an edit goes, and the edit.
type Edit = (&'static str, fn(&mut Value));

fn llp_err(v: &Value) -> String {
    RuleBaseFile::parse(&v.to_string()).expect_err("the rule-base file must be refused")
}

fn front_err(v: &Value) -> String {
    FrontFile::parse(&v.to_string()).expect_err("the front file must be refused")
}

#[test]
fn every_shipped_file_still_loads() {
    for s in Speeds::ALL {
        RuleBaseFile::parse(&read(&format!("www/policies/llp-{}.json", s.name())))
            .expect("shipped LLP");
        for g in 1..=3 {
            for i in 1..=3 {
                let p = format!("www/policies/fronts/front-{}-g{g}-i{i}.json", s.name());
                FrontFile::parse(&read(&p)).unwrap_or_else(|e| panic!("{p}: {e}"));
            }
        }
    }
}

#[test]
fn rule_base_unknown_fields_are_refused_at_every_level() {
    let cases: [Edit; 5] = [
        ("top", |v| v["extra"] = json!(1)),
        ("facl", |v| v["facl"]["extra"] = json!(1)),
        ("facl.weights", |v| v["facl"]["weights"]["extra"] = json!(1)),
        ("partition[2]", |v| v["partition"][2]["extra"] = json!(1)),
        ("invader", |v| v["invader"]["extra"] = json!(1)),
    ];
    for (at, edit) in cases {
        let mut v = llp();
        edit(&mut v);
        let e = llp_err(&v);
        assert!(e.contains("unknown field `extra`"), "{at}: {e}");
    }
}

#[test]
fn front_unknown_fields_are_refused_at_every_level() {
    let cases: [Edit; 3] = [
        ("top", |v| v["extra"] = json!(1)),
        ("settings", |v| v["settings"]["extra"] = json!(1)),
        ("members[1]", |v| v["members"][1]["extra"] = json!(1)),
    ];
    for (at, edit) in cases {
        let mut v = front();
        edit(&mut v);
        let e = front_err(&v);
        assert!(e.contains("unknown field `extra`"), "{at}: {e}");
    }
}

/// Insert `"key": value,` right after the first `"key":` object's opening brace found at
/// `anchor` (the text of a serialised file, so the key really appears twice).
fn duplicate_after(text: &str, anchor: &str, extra: &str) -> String {
    let at = text.find(anchor).expect("anchor") + anchor.len();
    format!("{}{extra}{}", &text[..at], &text[at..])
}

#[test]
fn duplicate_keys_are_refused() {
    let t = read("www/policies/llp-equal.json");
    for (anchor, extra) in [
        ("{", "\"seed\": 99, "),
        ("\"facl\":{", "\"gamma\": 0.5, "),
        ("\"weights\":{", "\"wi\": 0.1, "),
    ] {
        let e = RuleBaseFile::parse(&duplicate_after(&t, anchor, extra))
            .expect_err("a key given twice must be refused");
        assert!(e.contains("duplicate field"), "{anchor}: {e}");
    }
    let t = read("www/policies/fronts/front-equal-g3-i3.json");
    for (anchor, extra) in [
        ("{", "\"wall_s\": 1, "),
        ("\"settings\":{", "\"seed\": 7, "),
        ("\"members\":[{", "\"genes\": \"x\", "),
    ] {
        let e = FrontFile::parse(&duplicate_after(&t, anchor, extra))
            .expect_err("a key given twice must be refused");
        assert!(e.contains("duplicate field"), "{anchor}: {e}");
    }
}

#[test]
fn fronts_must_be_sorted_unique_and_non_dominated() {
    let mut v = front();
    v["members"].as_array_mut().expect("members").swap(1, 3);
    assert!(front_err(&v).contains("not sorted"), "{}", front_err(&v));

    let mut v = front();
    let m = v["members"][2].clone();
    v["members"].as_array_mut().expect("members").insert(2, m);
    assert!(
        front_err(&v).contains("same objectives"),
        "{}",
        front_err(&v)
    );

    // Member 2 gets a larger f2 than member 1: worse in both objectives than member 1.
    let mut v = front();
    let f2 = v["members"][1]["objectives"][1].as_f64().expect("f2");
    v["members"][2]["objectives"][1] = json!(f2 + 0.01);
    assert!(front_err(&v).contains("dominated"), "{}", front_err(&v));

    // The same f1 twice: the one with the larger f2 is dominated.
    let mut v = front();
    let f1 = v["members"][1]["objectives"][0].clone();
    v["members"][2]["objectives"][0] = f1;
    assert!(front_err(&v).contains("dominated"), "{}", front_err(&v));
}

#[test]
fn fronts_need_a_history_and_a_wall_time_and_at_most_pop_members() {
    let mut v = front();
    v["hypervolume"] = json!([]);
    assert!(front_err(&v).contains("hypervolume history is empty"));

    let mut v = front();
    v["wall_s"] = json!(-1.0);
    assert!(front_err(&v).contains("wall_s"), "{}", front_err(&v));

    let mut v = front();
    v["settings"]["pop"] = json!(5);
    assert!(
        front_err(&v).contains("6 members, more than the population of 5"),
        "{}",
        front_err(&v)
    );

    let mut v = front();
    v["settings"]["gens"] = json!(10);
    assert!(
        front_err(&v).contains("more than the 10 generations"),
        "{}",
        front_err(&v)
    );
}

#[test]
fn oversized_text_is_refused_before_it_is_parsed() {
    let big = format!(
        "{{\"format\": \"feint-front\"{}}}",
        " ".repeat(MAX_FILE_BYTES)
    );
    let e = FrontFile::parse(&big).expect_err("too large");
    assert!(e.contains("larger than"), "{e}");
    let e = RuleBaseFile::parse(&big).expect_err("too large");
    assert!(e.contains("larger than"), "{e}");
}
