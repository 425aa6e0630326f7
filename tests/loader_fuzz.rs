//! Seeded mutation fuzzing of every loader that reads back what a user may damage: the
//! rule-base file (`RuleBaseFile::parse`), the front file (`FrontFile::parse`), the
//! evolve checkpoint (`EvolveState::from_checkpoint`), the page's saved run (its record,
//! `SavedMeta::parse`, and its checkpoint against the record, `check_saved_run`), the
//! page's view state (`viewstate::parse`), the defender spec (`Defender::parse`), the
//! start text (`StartText::parse`) and the studies' logs (`ArmsRaceFile::parse`,
//! `StudyFile::parse`, `CalibrationLog::parse`). Each starts from a real file and
//! applies a few random mutations, of the bytes (flips, cuts, repeats, insertions) or of
//! the JSON tree (a value replaced by a hostile one, a key removed, an unknown key, an
//! element repeated). No loader may panic, every refusal is a sentence, and whatever is
//! accepted is a file the loader itself accepts again after writing it out.
//!
//! The generator is seeded, so a failure reproduces; proptest shrinks it to a small case.

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::problem::DeceptionProblem;
use feint::deception::settings::EvolveSettings;
use feint::deception::starts::StartText;
use feint::deception::InputSet;
use feint::experiment::arms_race::ArmsRaceFile;
use feint::experiment::deceivability::{CalibrationLog, StudyFile};
use feint::experiment::evolve::{llp_provenance, EvolveState};
use feint::experiment::saved_run::{
    check_saved_run, decode_checkpoint, encode_checkpoint, SavedMeta,
};
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;
use feint::viewstate;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use serde_json::{json, Value};

/// Cases per loader (eleven loaders).
const CASES: u32 = 600;

/// Starts a `load` error that is a failure of the property, not a refusal.
const BUG: &str = "BUG:";

fn read(rel: &str) -> String {
    let p = format!("{}/{rel}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
}

/// A small run's checkpoint after two of its four generations, and its problem.
fn checkpoint() -> (String, DeceptionProblem) {
    let llp = RuleBaseFile::parse(&read("www/policies/llp-equal.json")).expect("llp");
    let settings = EvolveSettings {
        pop: 8,
        gens: 4,
        seed: 5,
        ..EvolveSettings::paper(
            Speeds::Equal,
            Goal::ALL[2],
            InputSet::Two,
            llp_provenance(&llp),
        )
    };
    let mut st = EvolveState::new(settings).expect("state");
    let problem = st.problem(&llp).expect("problem");
    for _ in 0..2 {
        st.step(&problem).expect("generation");
    }
    (st.to_checkpoint().expect("checkpoint"), problem)
}

/// One mutation; positions and choices are fractions of what is there, so any value
/// applies to any text.
#[derive(Clone, Debug)]
enum Mutation {
    /// Set the byte at a position.
    Byte(f64, u8),
    /// Cut the text at a position.
    Truncate(f64),
    /// Remove a stretch (position, length).
    Delete(f64, u16),
    /// Repeat a stretch in place.
    Repeat(f64, u16),
    /// Insert text at a position.
    Insert(f64, String),
    /// Replace the value at a random path with a hostile one.
    Replace(Vec<f64>, usize),
    /// Remove the key or element at a random path.
    Remove(Vec<f64>),
    /// Add an unknown key to the object at a random path.
    Unknown(Vec<f64>),
    /// Repeat the element at a random path of an array.
    DuplicateElement(Vec<f64>),
}

/// Values a careless or hostile edit may put anywhere.
fn hostile(k: usize) -> Value {
    let all = [
        Value::Null,
        json!(true),
        json!(0),
        json!(-1),
        json!(-1e308),
        json!(1e300),
        json!(9_223_372_036_854_775_808u64),
        json!(u64::MAX),
        json!(0.5),
        json!(140),
        json!(""),
        json!("<img src=x onerror=alert(1)>"),
        json!("AAAA"),
        json!([]),
        json!([1000.0, 1000.0]),
        json!({}),
        json!({"format": "feint-front"}),
    ];
    all[k % all.len()].clone()
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let frac = 0.0..1.0f64;
    let path = prop::collection::vec(0.0..1.0f64, 0..6);
    prop_oneof![
        (frac.clone(), any::<u8>()).prop_map(|(p, b)| Mutation::Byte(p, b)),
        frac.clone().prop_map(Mutation::Truncate),
        (frac.clone(), 1..2000u16).prop_map(|(p, n)| Mutation::Delete(p, n)),
        (frac.clone(), 1..2000u16).prop_map(|(p, n)| Mutation::Repeat(p, n)),
        (frac, "[\\[\\]{}:,\"0-9eE.+-]{1,8}|.{1,8}").prop_map(|(p, s)| Mutation::Insert(p, s)),
        (path.clone(), 0..64usize).prop_map(|(p, k)| Mutation::Replace(p, k)),
        path.clone().prop_map(Mutation::Remove),
        path.clone().prop_map(Mutation::Unknown),
        path.prop_map(Mutation::DuplicateElement),
    ]
}

/// A byte position from a fraction, on a character boundary.
fn at(s: &str, p: f64) -> usize {
    let mut i = ((s.len() as f64 * p) as usize).min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// The node at the path of fractions (each picks a child of an object or array), and the
/// last container with the key or index leading to it.
fn walk<'a>(v: &'a mut Value, path: &[f64]) -> &'a mut Value {
    let mut v = v;
    for &p in path {
        let n = match &*v {
            Value::Object(m) => m.len(),
            Value::Array(a) => a.len(),
            _ => 0,
        };
        if n == 0 {
            break;
        }
        let i = ((n as f64 * p) as usize).min(n - 1);
        v = match v {
            Value::Object(m) => m.values_mut().nth(i).expect("index below len"),
            Value::Array(a) => &mut a[i],
            _ => unreachable!("only containers have children"),
        };
    }
    v
}

fn apply(text: &str, m: &Mutation) -> String {
    let tree = |f: &dyn Fn(&mut Value)| -> String {
        match serde_json::from_str::<Value>(text) {
            Ok(mut v) => {
                f(&mut v);
                v.to_string()
            }
            Err(_) => text.to_string(),
        }
    };
    let split = |path: &[f64]| -> (Vec<f64>, f64) {
        match path.split_last() {
            Some((last, rest)) => (rest.to_vec(), *last),
            None => (Vec::new(), 0.0),
        }
    };
    match m {
        Mutation::Byte(p, b) => {
            let mut bytes = text.as_bytes().to_vec();
            if !bytes.is_empty() {
                let i = ((bytes.len() as f64 * p) as usize).min(bytes.len() - 1);
                bytes[i] = *b;
            }
            String::from_utf8_lossy(&bytes).into_owned()
        }
        Mutation::Truncate(p) => text[..at(text, *p)].to_string(),
        Mutation::Delete(p, n) => {
            let i = at(text, *p);
            let j = at(
                text,
                ((i + *n as usize) as f64 / text.len().max(1) as f64).min(1.0),
            );
            format!("{}{}", &text[..i], &text[j.max(i)..])
        }
        Mutation::Repeat(p, n) => {
            let i = at(text, *p);
            let j = at(
                text,
                ((i + *n as usize) as f64 / text.len().max(1) as f64).min(1.0),
            );
            let j = j.max(i);
            format!("{}{}{}", &text[..j], &text[i..j], &text[j..])
        }
        Mutation::Insert(p, s) => {
            let i = at(text, *p);
            format!("{}{s}{}", &text[..i], &text[i..])
        }
        Mutation::Replace(path, k) => tree(&|v| *walk(v, path) = hostile(*k)),
        Mutation::Remove(path) => tree(&|v| {
            let (parent, last) = split(path);
            match walk(v, &parent) {
                Value::Object(m) if !m.is_empty() => {
                    let i = ((m.len() as f64 * last) as usize).min(m.len() - 1);
                    let key = m.keys().nth(i).cloned().unwrap_or_default();
                    m.remove(&key);
                }
                Value::Array(a) if !a.is_empty() => {
                    let i = ((a.len() as f64 * last) as usize).min(a.len() - 1);
                    a.remove(i);
                }
                _ => {}
            }
        }),
        Mutation::Unknown(path) => tree(&|v| {
            if let Value::Object(m) = walk(v, path) {
                m.insert("surprise".into(), json!(1));
            }
        }),
        Mutation::DuplicateElement(path) => tree(&|v| {
            let (parent, last) = split(path);
            if let Value::Array(a) = walk(v, &parent) {
                if !a.is_empty() {
                    let i = ((a.len() as f64 * last) as usize).min(a.len() - 1);
                    let e = a[i].clone();
                    a.insert(i, e);
                }
            }
        }),
    }
}

/// Mutate `original` `CASES` times with a runner seeded by `seed`; `load` must return a
/// sentence for what it refuses and, for what it accepts, the text it would write.
/// Returns (accepted, refused).
fn fuzz(seed: u8, original: &str, load: impl Fn(&str) -> Result<String, String>) -> (u32, u32) {
    let config = Config {
        cases: CASES,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let counts = std::cell::Cell::new((0u32, 0u32));
    let result = runner.run(&prop::collection::vec(mutation(), 1..4), |mutations| {
        let mut text = original.to_string();
        for m in &mutations {
            text = apply(&text, m);
        }
        let (ok, refused) = counts.get();
        match load(&text) {
            Ok(written) => {
                counts.set((ok + 1, refused));
                let again = load(&written);
                prop_assert!(
                    again.is_ok(),
                    "accepted, but what it writes is refused: {:?}",
                    again
                );
            }
            Err(e) => {
                counts.set((ok, refused + 1));
                prop_assert!(!e.trim().is_empty(), "an empty message");
                prop_assert!(!e.starts_with(BUG), "{e}");
                prop_assert!(!e.contains('\n'), "a one-line message: {e}");
            }
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    counts.get()
}

#[test]
fn mutated_rule_base_files_never_panic() {
    let original = read("www/policies/llp-superior-invader.json");
    let (ok, refused) = fuzz(1, &original, |t| {
        RuleBaseFile::parse(t).map(|f| f.to_json())
    });
    assert_eq!(ok + refused, CASES);
    println!("rule-base file: {ok} accepted, {refused} refused");
    assert!(refused > CASES / 2, "most mutations damage the file");
}

#[test]
fn mutated_front_files_never_panic() {
    let original = read("www/policies/fronts/front-equal-g3-i3.json");
    let (ok, refused) = fuzz(2, &original, |t| FrontFile::parse(t).map(|f| f.to_json()));
    assert_eq!(ok + refused, CASES);
    println!("front file: {ok} accepted, {refused} refused");
    assert!(refused > CASES / 2, "most mutations damage the file");
}

#[test]
fn mutated_checkpoints_never_panic() {
    let (original, problem) = checkpoint();
    let (ok, refused) = fuzz(3, &original, |t| {
        let mut st = EvolveState::from_checkpoint(t)?;
        // What a resumed run does with it: one more generation, then its front, which the
        // front loader must accept.
        if !st.is_done() {
            st.step(&problem)
                .map_err(|e| format!("{BUG} a step of an accepted state failed: {e}"))?;
        }
        let front = st.front_file().to_json();
        FrontFile::parse(&front)
            .map_err(|e| format!("{BUG} the front of an accepted state is refused: {e}"))?;
        st.to_checkpoint()
    });
    assert_eq!(ok + refused, CASES);
    println!("checkpoint: {ok} accepted, {refused} refused");
    assert!(refused > CASES / 2, "most mutations damage the file");
}

/// The page's saved run of a tiny evolve run: its record, checkpoint and LLP file.
fn saved_run() -> (String, String, String) {
    let llp_text = read("www/policies/llp-equal.json");
    let llp = RuleBaseFile::parse(&llp_text).expect("llp");
    let settings = EvolveSettings {
        pop: 8,
        gens: 4,
        seed: 5,
        ..EvolveSettings::paper(
            Speeds::Equal,
            Goal::ALL[2],
            InputSet::Two,
            llp_provenance(&llp),
        )
    };
    let mut st = EvolveState::new(settings.clone()).expect("state");
    let problem = st.problem(&llp).expect("problem");
    st.step(&problem).expect("generation");
    let meta = json!({
        "v": 1,
        "settings": {"speeds": "equal", "goal": 3, "input": 2, "pop": 8, "gens": 4,
                     "crossover": settings.crossover, "mutation": settings.mutation,
                     "seed": "5", "llp": settings.llp},
        "generation": st.generation(), "gens": 4, "savedAt": 1700000000000.0,
    });
    (
        meta.to_string(),
        encode_checkpoint(&st).expect("checkpoint"),
        llp_text,
    )
}

#[test]
fn mutated_saved_run_records_never_panic() {
    let (meta, ckpt, llp) = saved_run();
    check_saved_run(&meta, &ckpt, &llp).expect("the seed is one run");
    let (ok, refused) = fuzz(4, &meta, |t| {
        let m = SavedMeta::parse(t)?;
        serde_json::to_string(&m).map_err(|e| format!("{BUG} {e}"))
    });
    assert_eq!(ok + refused, CASES);
    println!("saved-run record: {ok} accepted, {refused} refused");
    // The record against its checkpoint: only the unchanged record is of the same run.
    let (ok, refused) = fuzz(5, &meta, |t| {
        check_saved_run(t, &ckpt, &llp).map(|_| t.into())
    });
    println!("saved-run record with its checkpoint: {ok} accepted, {refused} refused");
    assert!(refused > CASES / 2, "most mutations damage the record");
}

#[test]
fn mutated_saved_run_checkpoints_never_panic() {
    let (meta, ckpt, llp) = saved_run();
    let (ok, refused) = fuzz(6, &ckpt, |t| {
        check_saved_run(&meta, t, &llp)?;
        let st = decode_checkpoint(t)?;
        encode_checkpoint(&st).map_err(|e| format!("{BUG} {e}"))
    });
    assert_eq!(ok + refused, CASES);
    println!("saved-run checkpoint: {ok} accepted, {refused} refused");
    assert!(refused > CASES / 2, "most mutations damage the checkpoint");
}

/// The view state never fails: what it cannot use is a notice, short, and the state it
/// keeps is one the page may write.
#[test]
fn mutated_view_states_never_panic() {
    let original = "#v=1&mode=watch&speeds=superior-invader&goal=2&input=3&member=4&tier=16&seed=7&defender=bayes:kappa=2,forget=0.25&start=hard-box:3&front=robust&hide=controls,front&show=boundary";
    let (ok, refused) = fuzz(7, original, |t| {
        let p = viewstate::parse(t);
        if !p.state.is_valid() {
            return Err(format!("{BUG} an invalid state from {t:?}"));
        }
        if let Some(n) = p.notices.iter().find(|n| n.len() > 400 || n.contains('\n')) {
            return Err(format!("{BUG} a long or broken notice: {n:?}"));
        }
        Ok(p.state.to_hash())
    });
    assert_eq!(ok + refused, CASES);
    println!("view state: {ok} parsed");
}

/// A refusal of a hostile text quotes a short part of it: a long sentence is a failure.
fn short(e: String) -> String {
    if e.len() > 300 {
        format!(
            "{BUG} a {}-byte sentence: {}…",
            e.len(),
            e.chars().take(200).collect::<String>()
        )
    } else {
        e
    }
}

/// A defender spec and a start text: refused in one short sentence, or read back to the
/// same value from the canonical text.
#[test]
fn mutated_defender_specs_and_starts_never_panic() {
    for (seed, original) in [
        (8, "bayes:kappa=2.5,forget=0.125"),
        (9, "smoothed:tau=0.75"),
    ] {
        let (ok, refused) = fuzz(seed, original, |t| {
            let d = Defender::parse(t).map_err(short)?;
            let canon = d.to_string();
            match Defender::parse(&canon) {
                Ok(again) if again == d && canon.len() < 80 => Ok(canon),
                _ => Err(format!("{BUG} {canon:?} does not read back")),
            }
        });
        println!("defender spec {original}: {ok} accepted, {refused} refused");
        assert_eq!(ok + refused, CASES);
    }
    let (ok, refused) = fuzz(10, "4.5,12,0.5,30,31.25,-2.5", |t| {
        let s = StartText::parse(t).map_err(short)?;
        match s {
            StartText::Explicit(p) => {
                let a = p.to_array();
                Ok(a.iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(","))
            }
            StartText::Drawn { spec, seed } => Ok(format!("{spec}:{seed}")),
        }
    });
    println!("start text: {ok} accepted, {refused} refused");
    assert_eq!(ok + refused, CASES);
}

/// The studies' logs in `docs/repro/`: the arms race, the deceivability study and a
/// calibration log.
#[test]
fn mutated_study_logs_never_panic() {
    let arms = read("docs/repro/arms-race.json");
    let (ok, refused) = fuzz(11, &arms, |t| ArmsRaceFile::parse(t).map(|f| f.to_json()));
    println!("arms-race file: {ok} accepted, {refused} refused");
    assert_eq!(ok + refused, CASES);
    let study = read("docs/repro/deceivability.json");
    let (ok, refused) = fuzz(12, &study, |t| StudyFile::parse(t).map(|f| f.to_json()));
    println!("deceivability file: {ok} accepted, {refused} refused");
    assert_eq!(ok + refused, CASES);
    let log = read("docs/repro/calibration-equal.json");
    let (ok, refused) = fuzz(13, &log, |t| CalibrationLog::parse(t)?.to_json());
    println!("calibration log: {ok} accepted, {refused} refused");
    assert_eq!(ok + refused, CASES);
}
