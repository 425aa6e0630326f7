//! What `bayes`' `kappa` changes: every member of every shipped front of the paper's
//! defender and of `bayes`, replayed against `bayes` at several `kappa`, with and
//! without forgetting, compared step by step on what the defender believes.

use std::path::Path;

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::starts::{StartDist, Stream};
use feint::deception::{play, play_from, Case, InvaderHlp};
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Box starts each member also plays, beside the test start.
const BOX_STARTS: u64 = 20;

/// The defender's belief at every step of a game from the test start (`start` `None`)
/// or from box start `start` of seed 1, and the game's objectives.
fn beliefs(case: &Case, hlp: &InvaderHlp, start: Option<u64>) -> (Vec<u64>, [f64; 2]) {
    let r = match start {
        None => play(case, hlp, true),
        Some(k) => {
            let p = StartDist::Box.draw(Stream::Train, 1, k);
            play_from(case, &p.start(case.true_goal), hlp, true)
        }
    };
    (
        r.trajectory.iter().map(|row| row[8].to_bits()).collect(),
        r.objectives,
    )
}

#[test]
fn kappa_and_the_believed_goal() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("www/policies");
    let kappas = [0.25, 1.0, 4.0];
    // [forget = 0, forget = 0.5]: games, and games whose beliefs differ across kappas.
    let (mut games, mut differ) = ([0u32; 2], [0u32; 2]);
    for folder in ["fronts", "fronts/bayes-kappa-1"] {
        for speeds in Speeds::ALL {
            let path = root.join(format!("llp-{}.json", speeds.name()));
            let llp = RuleBaseFile::parse(&read(&path)).expect("shipped LLP");
            for goal in Goal::ALL {
                for input in 1..=3u8 {
                    let p = root.join(folder).join(format!(
                        "front-{}-g{}-i{input}.json",
                        speeds.name(),
                        goal.number()
                    ));
                    if !p.exists() {
                        continue;
                    }
                    let f = FrontFile::parse(&read(&p)).expect("valid front");
                    for k in 0..f.members.len() {
                        let hlp = InvaderHlp::fuzzy(f.input_set(), f.genes(k).expect("genes"))
                            .expect("hlp");
                        for (i, forget) in [0.0, 0.5].into_iter().enumerate() {
                            let cases: Vec<Case> = kappas
                                .iter()
                                .map(|&kappa| {
                                    let d = Defender::Bayes { kappa, forget };
                                    Case::from_rule_base(&llp, goal).with_defender(d)
                                })
                                .collect();
                            for start in std::iter::once(None).chain((0..BOX_STARTS).map(Some)) {
                                let runs: Vec<_> =
                                    cases.iter().map(|c| beliefs(c, &hlp, start)).collect();
                                games[i] += 1;
                                if runs.iter().any(|r| *r != runs[0]) {
                                    differ[i] += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    println!(
        "kappa in {kappas:?}: forget 0: {} of {} games differ in belief or objectives; forget 0.5: {} of {}",
        differ[0], games[0], differ[1], games[1]
    );
    // Without forgetting the log-weights are kappa times one sum, so the believed goal is
    // the same for every kappa > 0 (docs/MODEL.md, "Defenders").
    assert_eq!(differ[0], 0);
    assert!(games[0] > 2000, "{} games", games[0]);
}
