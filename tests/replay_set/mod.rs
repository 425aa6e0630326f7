//! A fixed set of replayed games, one per mode, case, start and defender mix, played from
//! the shipped files compiled in, and one hash of their texts and rows: the native test
//! (`tests/replay.rs`) and the wasm test (`tests/wasm_replay.rs`) both pin it to
//! `tests/golden/replay_hash.json`, so a replay is the same game on both targets.

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::replay::{play, FrontKind, Invader, Mode, Recorder, Replay};
use feint::deception::starts::StartText;
use feint::deception::{Case, InputSet, InvaderHlp};
use feint::game::{Goal, Speeds};
use feint::learn::file::RuleBaseFile;
use feint::rng::{below, rng_from_seed};

const LLP: &str = include_str!("../../www/policies/llp-equal.json");
const PAPER: &str = include_str!("../../www/policies/fronts/front-equal-g2-i1.json");
const ROBUST: &str = include_str!("../../www/policies/fronts/robust/front-equal-g2-i1.json");

fn fnv(h: &mut u64, bytes: &[u8]) {
    for &b in bytes {
        *h ^= u64::from(b);
        *h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
}

/// The hash of the set: every game's replay text and every bit of its rows.
pub fn hash() -> String {
    let llp = RuleBaseFile::parse(LLP).expect("rule base");
    let fronts = [
        FrontFile::parse(PAPER).expect("front"),
        FrontFile::parse(ROBUST).expect("robust front"),
    ];
    let goal = Goal::ALL[1];
    let starts = ["paper", "box:3", "field:9"];
    let mut rng = rng_from_seed(7);
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for (k, mode) in Mode::ALL.into_iter().enumerate() {
        for (j, defender) in Defender::all_default().into_iter().enumerate() {
            let evolved = !matches!(mode, Mode::Steer | Mode::Hlp);
            let f = (k + j) % 2;
            let member = (j as u32) % fronts[f].members.len() as u32;
            let invader = if evolved {
                Invader::Evolved {
                    input: InputSet::One,
                    front: [FrontKind::Paper, FrontKind::Robust][f],
                    member,
                    against: Defender::DistanceDecrease,
                }
            } else {
                Invader::NonDeceptive
            };
            let hlp = if evolved {
                let genes = fronts[f].genes(member as usize).expect("genes");
                InvaderHlp::fuzzy(InputSet::One, genes).expect("hlp")
            } else {
                InvaderHlp::NonDeceptive
            };
            let start = StartText::parse(starts[(k + j) % 3]).expect("start");
            let header = Replay::new(mode, Speeds::Equal, goal, invader, defender, start, 1);
            let case = Case::from_rule_base(&llp, goal).with_defender(defender);
            let mut rec = Recorder::new(&header, case.clone(), hlp.clone()).expect("recorder");
            let (lo, span) = if mode.steers() { (-16, 33) } else { (1, 3) };
            let mut x = 0;
            let mut t = 0;
            while rec.outcome().is_none() {
                if t % 17 == 0 {
                    x = lo + below(&mut rng, span) as i8;
                }
                rec.step(x);
                t += 1;
            }
            let text = rec.replay().encode();
            let again = play(&Replay::decode(&text).expect("decode"), case, hlp).expect("play");
            fnv(&mut h, text.as_bytes());
            for row in again.rows() {
                for v in row {
                    fnv(&mut h, &v.to_bits().to_le_bytes());
                }
            }
        }
    }
    format!("{h:016x}")
}

/// The pinned hash.
pub fn golden() -> String {
    let v: serde_json::Value =
        serde_json::from_str(include_str!("../golden/replay_hash.json")).expect("golden");
    v["hash"].as_str().expect("hash").to_string()
}
