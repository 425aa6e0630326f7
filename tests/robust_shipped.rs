//! The shipped robust fronts: all 27 load as robust version 2 fronts of their case,
//! member 0 has the highest training invasion rate, and `feint robustness --robust`
//! judges every case.

mod common;
use common::{json, root};

use feint::deception::front::FrontFile;
use feint::deception::settings::Objectives;
use feint::experiment::robustness::training_rate;

const SPEEDS: [&str; 3] = ["equal", "superior-invader", "superior-defender"];

#[test]
fn every_shipped_robust_front_loads_with_its_best_member_first() {
    for s in SPEEDS {
        for g in 1..=3u8 {
            for i in 1..=3u8 {
                let p = format!(
                    "{}/www/policies/fronts/robust/front-{s}-g{g}-i{i}.json",
                    root()
                );
                let f =
                    FrontFile::parse(&std::fs::read_to_string(&p).expect("shipped robust front"))
                        .unwrap_or_else(|e| panic!("{p}: {e}"));
                assert_eq!(f.version, 2, "{p}");
                assert_eq!(f.settings.speeds.name(), s, "{p}");
                assert_eq!(
                    (f.settings.goal.number(), f.settings.input.number()),
                    (g, i),
                    "{p}"
                );
                assert_eq!(f.settings.starts.objectives, Objectives::Robust, "{p}");
                assert!(f.settings.starts.n > 1, "{p}: one training start");
                let best = training_rate(&f, 0).expect("three objectives");
                for k in 0..f.members.len() {
                    let r = training_rate(&f, k).expect("three objectives");
                    assert!(
                        r <= best,
                        "{p}: member {k} invades from more training starts than member 0"
                    );
                }
            }
        }
    }
}

#[test]
fn robustness_judges_every_shipped_robust_front() {
    for s in SPEEDS {
        for g in ["1", "2", "3"] {
            for i in ["1", "2", "3"] {
                let v = json(&[
                    "robustness",
                    "--speeds",
                    s,
                    "--goal",
                    g,
                    "--input",
                    i,
                    "--robust",
                    "--starts",
                    "50",
                    "--json",
                ]);
                assert_eq!(v["games"], 50, "{s} G{g} input {i}");
                assert_eq!(v["member"], 0, "{s} G{g} input {i}");
                assert!(
                    v["invader"].as_str().expect("invader").contains("robust"),
                    "{s} G{g} input {i}: {v}"
                );
            }
        }
    }
}
