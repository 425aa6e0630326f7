//! The page's saved evolve run read back (`experiment::saved_run`): the record, the
//! checkpoint and the LLP file are accepted only as one run; a record of another run
//! beside a checkpoint is refused with a sentence saying the two disagree.

use feint::deception::settings::EvolveSettings;
use feint::deception::InputSet;
use feint::experiment::evolve::{llp_provenance, EvolveState};
use feint::experiment::saved_run::{check_saved_run, decode_checkpoint, encode_checkpoint};
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;
use serde_json::{json, Value};

fn read(rel: &str) -> String {
    let p = format!("{}/{rel}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
}

/// A tiny run saved after two generations, as the page saves it: record, checkpoint, LLP.
pub fn saved() -> (Value, String, String) {
    let llp_text = read("www/policies/llp-equal.json");
    let llp = RuleBaseFile::parse(&llp_text).expect("llp");
    let settings = EvolveSettings {
        pop: 8,
        gens: 5,
        seed: 2,
        ..EvolveSettings::paper(
            Speeds::Equal,
            Goal::ALL[0],
            InputSet::One,
            llp_provenance(&llp),
        )
    };
    let mut st = EvolveState::new(settings.clone()).expect("state");
    let problem = st.problem(&llp).expect("problem");
    for _ in 0..2 {
        st.step(&problem).expect("generation");
    }
    let meta = json!({
        "v": 1,
        "settings": {"speeds": "equal", "goal": 1, "input": 1, "pop": 8, "gens": 5,
                     "crossover": settings.crossover, "mutation": settings.mutation,
                     "seed": "2", "llp": settings.llp},
        "generation": st.generation(), "gens": 5, "savedAt": 1,
    });
    (meta, encode_checkpoint(&st).expect("checkpoint"), llp_text)
}

#[test]
fn one_run_is_accepted_and_a_mismatch_is_refused() {
    let (meta, ckpt, llp) = saved();
    let m = check_saved_run(&meta.to_string(), &ckpt, &llp).expect("one run");
    assert_eq!(m.generation, 2);
    assert_eq!(decode_checkpoint(&ckpt).expect("valid").generation(), 2);

    let with = |f: &dyn Fn(&mut Value)| {
        let mut m = meta.clone();
        f(&mut m);
        m.to_string()
    };
    for (what, m, part) in [
        (
            "another seed",
            with(&|m| m["settings"]["seed"] = json!("3")),
            "different runs",
        ),
        (
            "another population",
            with(&|m| m["settings"]["pop"] = json!(10)),
            "different runs",
        ),
        (
            "another generation",
            with(&|m| m["generation"] = json!(1)),
            "not one save",
        ),
    ] {
        let e = check_saved_run(&m, &ckpt, &llp).expect_err(what);
        assert!(e.contains(part), "{what}: {e}");
        assert!(!e.contains('\n'));
    }
    // Another rule base of the same speeds: another run's LLP.
    let mut other: Value = serde_json::from_str(&llp).expect("json");
    other["seed"] = json!(12345);
    let e = check_saved_run(&meta.to_string(), &ckpt, &other.to_string()).expect_err("llp");
    assert!(e.contains("started with the LLP"), "{e}");
    // Another speed scenario's LLP file.
    let si = read("www/policies/llp-superior-invader.json");
    assert!(check_saved_run(&meta.to_string(), &ckpt, &si).is_err());
}
