//! The shipped fronts: they load, replaying a member reproduces its stored
//! objectives, the non-deceptive invader is captured in all nine cases, the CLI's JSON has
//! the documented keys, and `feint repro --quick` writes the whole report.

use std::process::Command;

use feint::deception::front::FrontFile;
use feint::deception::{play, Case, InputSet, InvaderHlp};
use feint::game::{Goal, Outcome, Speeds};
use feint::learn::file::RuleBaseFile;

fn root() -> &'static str {
    env!("CARGO_MANIFEST_DIR")
}

fn llp(s: Speeds) -> RuleBaseFile {
    RuleBaseFile::parse(
        &std::fs::read_to_string(format!("{}/www/policies/llp-{}.json", root(), s.name()))
            .expect("read"),
    )
    .expect("parse")
}

fn front(s: Speeds, g: u8, i: u8) -> FrontFile {
    let p = format!(
        "{}/www/policies/fronts/front-{}-g{g}-i{i}.json",
        root(),
        s.name()
    );
    FrontFile::parse(&std::fs::read_to_string(&p).expect("read")).expect("parse")
}

/// Every shipped front (all 27 cases) with its case.
fn each_front(mut f: impl FnMut(Speeds, u8, u8, &Case, &FrontFile)) {
    for s in Speeds::ALL {
        let rb = llp(s);
        for goal in Goal::ALL {
            let (g, case) = (goal.number(), Case::from_rule_base(&rb, goal));
            for i in 1..=3u8 {
                f(s, g, i, &case, &front(s, g, i));
            }
        }
    }
}

/// Member `k` of a front over input set `i` as an HLP.
fn member_hlp(fr: &FrontFile, i: u8, k: usize) -> InvaderHlp {
    InvaderHlp::fuzzy(
        InputSet::from_number(i).expect("input"),
        fr.genes(k).expect("genes"),
    )
    .expect("hlp")
}

/// The optimiser's engine (games in vector lanes) plays every member of every shipped
/// front as the scalar game does, bit for bit: outcome, steps, goal changes, objectives.
#[test]
fn lanes_replay_every_shipped_member_as_the_scalar_game() {
    use feint::deception::lanes::{play_rows, Rows};
    let mut games = 0;
    each_front(|s, g, i, case, fr| {
        let input = InputSet::from_number(i).expect("input");
        let n = fr.members.len();
        let flat: Vec<u8> = (0..n).flat_map(|k| fr.genes(k).expect("genes")).collect();
        let mut got = vec![None; n];
        let grid = input.grid();
        play_rows(Rows::new(case, input, &grid, &flat, 2401), &mut |k, r| {
            got[k] = Some(r)
        });
        for (k, r) in got.into_iter().enumerate() {
            let r = r.expect("every member reported");
            let want = play(case, &member_hlp(fr, i, k), false);
            let what = format!("{s} G{g} input {i} member {k}");
            assert_eq!(r.outcome, want.outcome, "{what}");
            assert_eq!(r.steps, want.steps, "{what}");
            assert_eq!(r.goal_changes, want.goal_changes, "{what}");
            assert_eq!(
                r.objectives.map(f64::to_bits),
                want.objectives.map(f64::to_bits),
                "{what}"
            );
            games += 1;
        }
    });
    assert!(games >= 27, "{games}");
}

#[test]
fn non_deceptive_invader_is_always_captured() {
    for s in Speeds::ALL {
        let f = llp(s);
        for g in Goal::ALL {
            let r = play(
                &Case::from_rule_base(&f, g),
                &InvaderHlp::NonDeceptive,
                false,
            );
            assert_eq!(r.outcome, Outcome::Capture, "{s} G{g}");
        }
    }
}

#[test]
fn shipped_members_replay_to_their_objectives() {
    let mut invading_cases = 0;
    each_front(|s, g, i, case, fr| {
        assert_eq!(
            (
                fr.settings.speeds,
                fr.settings.goal.number(),
                fr.settings.input.number()
            ),
            (s, g, i)
        );
        assert_eq!(fr.hypervolume.len() as u32, fr.settings.gens);
        // Hypervolume never drops under elitist survival.
        assert!(
            fr.hypervolume.windows(2).all(|w| w[1] >= w[0]),
            "{s} G{g} i{i}"
        );
        for k in 0..fr.members.len() {
            let r = play(case, &member_hlp(fr, i, k), false);
            assert_eq!(
                r.objectives,
                fr.members[k].pair(),
                "{s} G{g} input {i} member {k}"
            );
        }
        if fr.invades() {
            invading_cases += 1;
        }
    });
    // What the shipped run reached (see REPORT.md): 15 of 27 cases invade.
    assert!(invading_cases >= 15, "{invading_cases}");
}

fn feint(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_feint"))
        .current_dir(root())
        .args(args)
        .output()
        .expect("run feint")
}

/// `feint <args>`, which must succeed, its stdout parsed as JSON.
fn feint_json(args: &[&str]) -> serde_json::Value {
    let o = feint(args);
    assert!(
        o.status.success(),
        "feint {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("json")
}

/// The rules overlay's caption (index.html) says at most 142 of an HLP's 2401 rules fire
/// in any shipped game (so nothing selects the others' genes): measured here over every
/// member of every shipped front.
#[test]
fn few_hlp_rules_fire_in_a_shipped_game() {
    use feint::deception::explain::explain;
    let mut most = 0;
    each_front(|_, _, i, case, fr| {
        for k in 0..fr.members.len() {
            let hlp = member_hlp(fr, i, k);
            let r = play(case, &hlp, true);
            let mut fired = std::collections::BTreeSet::new();
            for row in &r.trajectory {
                let h = explain(case, &hlp, row).hlp.expect("an HLP");
                fired.extend(h.firing.pairs().filter(|p| p.1 > 0.0).map(|p| p.0));
            }
            most = most.max(fired.len());
        }
    });
    println!("at most {most} of 2401 HLP rules fire in one shipped game");
    assert_eq!(
        most, 142,
        "update the caption of #pl-rules-fig in index.html"
    );
}

#[test]
fn explain_lists_the_firing_rules_of_every_controller() {
    let v = feint_json(&[
        "explain",
        "--speeds",
        "superior-invader",
        "--goal",
        "1",
        "--input",
        "1",
        "--t",
        "6.8",
        "--json",
    ]);
    assert_eq!(v["step"], 68);
    let c = v["controllers"].as_array().expect("controllers");
    let names: Vec<&str> = c
        .iter()
        .map(|c| c["name"].as_str().expect("name"))
        .collect();
    assert_eq!(names, ["invader_llp", "defender_llp", "hlp"]);
    for c in c {
        let rules = c["rules"].as_array().expect("rules");
        assert_eq!(rules.len(), 16);
        let phi: f64 = rules.iter().map(|r| r["phi"].as_f64().expect("phi")).sum();
        assert!((phi - 1.0).abs() < 1e-12, "{phi}");
        assert_eq!(c["inputs"].as_array().expect("inputs").len(), 4);
    }
    // The HLP's output maps to the goal the row says the invader heads for.
    assert_eq!(v["hlp_goal"].as_f64(), v["row"][7].as_f64());
    // The non-deceptive invader has no HLP; a time after the end is a clear error.
    let v = feint_json(&[
        "explain",
        "--speeds",
        "equal",
        "--goal",
        "2",
        "--non-deceptive",
        "--json",
    ]);
    assert_eq!(v["controllers"].as_array().expect("controllers").len(), 2);
    let o = feint(&[
        "explain",
        "--speeds",
        "equal",
        "--goal",
        "2",
        "--non-deceptive",
        "--t",
        "9999",
    ]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("--t must be a time from 0 to"), "{e}");
}

#[test]
fn play_and_front_json_have_the_documented_keys() {
    let v = feint_json(&[
        "play",
        "--speeds",
        "superior-invader",
        "--goal",
        "3",
        "--input",
        "1",
        "--json",
    ]);
    for k in [
        "outcome",
        "time_s",
        "goal_changes",
        "terminal_distance",
        "objectives",
        "trajectory",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["trajectory"][0].as_array().expect("row").len(), 9);
    let v = feint_json(&[
        "play",
        "--speeds",
        "equal",
        "--goal",
        "2",
        "--non-deceptive",
        "--json",
    ]);
    assert_eq!(v["outcome"], "capture");
    let v = feint_json(&[
        "front", "--speeds", "equal", "--goal", "1", "--input", "2", "--json",
    ]);
    for k in ["hypervolume", "objectives", "selected"] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    let o = feint(&["play", "--speeds", "equal", "--goal", "1"]);
    assert!(!o.status.success(), "needs --input or --non-deceptive");
}

#[test]
fn bench_json_has_the_rate_the_budget_and_the_parts() {
    let v = feint_json(&["bench", "--json", "--repeats", "1", "--steps", "20000"]);
    assert!(v["game_steps_per_s"].as_f64().expect("rate") > 0.0);
    assert_eq!(v["steps_per_repeat"].as_u64(), Some(20000));
    // The shipped fronts are at the paper's budget, so the measured budget is their sum.
    assert!(v["paper_budget_measured_s"].as_f64().expect("measured") > 0.0);
    let ns = v["ns_per_step"].as_f64().expect("ns per step");
    let rate = v["game_steps_per_s"].as_f64().expect("rate");
    assert!((ns * rate / 1e9 - 1.0).abs() < 1e-9);
    // Both engines: the optimiser's lanes (the rate above) and one game at a time.
    assert_eq!(v["lanes"].as_u64(), Some(8));
    let isa = v["vector_isa"].as_str().expect("isa");
    assert!(["avx512", "avx2", "baseline"].contains(&isa), "{isa}");
    let scalar = v["scalar_game_steps_per_s"].as_f64().expect("scalar rate");
    assert!(scalar > 0.0);
    let sns = v["scalar_ns_per_step"].as_f64().expect("scalar ns");
    assert!((sns * scalar / 1e9 - 1.0).abs() < 1e-9);
    let speedup = v["lanes_speedup"].as_f64().expect("speedup");
    assert!((speedup - rate / scalar).abs() < 1e-9 * speedup);
    // Every build this CPU runs is timed; the plain one always runs.
    let builds = v["lanes_builds_steps_per_s"].as_object().expect("builds");
    assert!(builds["plain"].as_f64().expect("plain rate") > 0.0);
    if isa != "baseline" {
        assert!(
            builds[isa].as_f64().expect("the optimiser's build") > 0.0,
            "{isa}"
        );
    }
    let parts = v["parts_ns_per_step"].as_object().expect("parts");
    let keys: Vec<&str> = parts.keys().map(|k| k.as_str()).collect();
    for k in ["atan2", "hlp_dot4", "llp_dot4", "sincos"] {
        assert!(keys.contains(&k), "missing part {k}");
        assert!(parts[k].as_f64().expect("ns") > 0.0, "{k}");
    }
    let sum: f64 = parts.values().map(|x| x.as_f64().expect("ns")).sum();
    let said = v["parts_sum_ns_per_step"].as_f64().expect("sum");
    assert!((sum - said).abs() <= 1e-9 * said, "{sum} vs {said}");
    let o = feint(&["bench", "--repeats", "many"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--repeats"));
}

#[test]
fn capture_test_json_has_nine_rows() {
    let v = feint_json(&["capture-test", "--json"]);
    let rows = v.as_array().expect("array");
    assert_eq!(rows.len(), 9);
    for r in rows {
        for k in [
            "speeds",
            "goal",
            "outcome",
            "capture_point",
            "optimal_capture_point",
            "distance_to_optimal",
            "time_s",
        ] {
            assert!(r.get(k).is_some(), "missing {k}");
        }
        assert_eq!(r["outcome"], "capture");
        assert!(r["distance_to_optimal"].as_f64().expect("number") <= 1.0);
    }
}

#[test]
fn repro_quick_writes_the_report() {
    let out = format!("{}/repro-quick", env!("CARGO_TARGET_TMPDIR"));
    let o = feint(&["repro", "--quick", "--out", &out]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(format!("{out}/REPORT.md")).expect("report");
    for needle in ["Table 2", "Table 3", "Fig. 4", "0.935"] {
        assert!(md.contains(needle), "REPORT.md lacks {needle}");
    }
    let v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(format!("{out}/results.json")).expect("json"),
    )
    .expect("parse");
    assert_eq!(v["cases"].as_array().expect("cases").len(), 27);
    assert_eq!(v["capture_test"].as_array().expect("rows").len(), 9);
    // The deceivability study's figure comes with the shipped study file.
    let study = std::path::Path::new(root()).join("docs/repro/deceivability.json");
    let race = std::path::Path::new(root()).join("docs/repro/arms-race.json");
    assert_eq!(
        std::fs::read_dir(format!("{out}/figures"))
            .expect("figures")
            .count(),
        16 + usize::from(study.exists()) + usize::from(race.exists())
    );
    assert_eq!(
        std::fs::read_dir(format!("{out}/fronts"))
            .expect("fronts")
            .count(),
        27
    );
}

/// `docs/repro/` is what `experiment::report::build` makes of the shipped files (what
/// `feint repro --use-shipped-fronts` writes), byte for byte: the committed report cannot
/// go stale. Regenerate it with `feint repro --use-shipped-fronts --out docs/repro`.
#[test]
fn committed_report_is_current() {
    use feint::experiment::report::inputs::{Evolved, Files};
    use feint::experiment::report::{build, ReportInputs, Setup};
    use std::path::Path;
    struct Shipped;
    impl Files for Shipped {
        fn read(&self, p: &Path) -> Result<String, String> {
            std::fs::read_to_string(Path::new(root()).join(p))
                .map_err(|e| format!("cannot read {}: {e}", p.display()))
        }
        fn exists(&self, p: &Path) -> bool {
            Path::new(root()).join(p).exists()
        }
    }
    let inputs =
        ReportInputs::load(Setup::shipped(), Evolved::default(), &Shipped).expect("inputs");
    let report = build(&inputs).expect("report");
    let committed = Path::new(root()).join("docs/repro");
    let stale = |f: &str| {
        format!("docs/repro/{f} is not what `feint repro --use-shipped-fronts` writes now; regenerate it with `feint repro --use-shipped-fronts --out docs/repro`")
    };
    let read = |f: &str| std::fs::read(committed.join(f)).expect("committed file");
    assert!(
        read("REPORT.md") == report.markdown.as_bytes(),
        "{}",
        stale("REPORT.md")
    );
    let results = report.results.to_json().expect("results.json");
    assert!(
        read("results.json") == results.as_bytes(),
        "{}",
        stale("results.json")
    );
    let mut names: Vec<String> = std::fs::read_dir(committed.join("figures"))
        .expect("docs/repro/figures")
        .map(|e| {
            e.expect("entry")
                .file_name()
                .into_string()
                .expect("utf-8 name")
        })
        .collect();
    names.sort();
    let mut made: Vec<String> = report.figures.iter().map(|(n, _)| n.clone()).collect();
    made.sort();
    assert_eq!(
        names, made,
        "docs/repro/figures has other figures than feint repro writes"
    );
    for (name, svg) in &report.figures {
        let f = format!("figures/{name}");
        assert!(read(&f) == svg.as_bytes(), "{}", stale(&f));
    }
}

#[test]
fn evolve_is_identical_on_one_and_many_threads() {
    use feint::deception::settings::EvolveSettings;
    use feint::experiment::evolve::EvolveState;
    use feint::moo::Parallel;
    let f = llp(Speeds::SuperiorInvader);
    let settings = EvolveSettings {
        pop: 30,
        gens: 5,
        seed: 42,
        ..EvolveSettings::paper(
            Speeds::SuperiorInvader,
            Goal::ALL[0],
            InputSet::Three,
            "test".into(),
        )
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        pool.install(|| {
            let mut st = EvolveState::new(settings.clone()).expect("state");
            let p = st.problem(&f).expect("problem");
            while !st.is_done() {
                st.step(&Parallel(&p)).expect("generation");
            }
            let ff = st.front_file();
            (ff.members, ff.hypervolume)
        })
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(4));
}
