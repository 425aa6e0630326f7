//! The fronts shipped for the defenders other than the paper's
//! (`www/policies/fronts/<defender>/`): each records its defender, and every member
//! replays to its recorded objectives bit for bit.

use std::path::Path;

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::{play, Case, InvaderHlp};
use feint::experiment::transfer::TRANSFER_SPEEDS;
use feint::game::Goal;
use feint::learn::file::RuleBaseFile;

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn shipped_fronts_of_every_defender_replay_bit_for_bit() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("www/policies");
    let mut members = 0;
    for d in Defender::all_default().into_iter().skip(1) {
        for s in TRANSFER_SPEEDS {
            let llp = RuleBaseFile::parse(&read(&root.join(format!("llp-{}.json", s.name()))))
                .expect("shipped LLP");
            for goal in Goal::ALL {
                for input in 1..=3u8 {
                    let p = root.join("fronts").join(d.slug()).join(format!(
                        "front-{}-g{}-i{input}.json",
                        s.name(),
                        goal.number()
                    ));
                    let f = FrontFile::parse(&read(&p)).expect("valid front");
                    assert_eq!(f.settings.defender, d, "{}", p.display());
                    let case = Case::from_rule_base(&llp, goal).with_defender(d);
                    for (k, m) in f.members.iter().enumerate() {
                        let genes = f.genes(k).expect("genes");
                        let hlp = InvaderHlp::fuzzy(f.input_set(), genes).expect("hlp");
                        let o = play(&case, &hlp, false).objectives;
                        assert_eq!(
                            o.map(f64::to_bits),
                            m.pair().map(f64::to_bits),
                            "{} member {k}",
                            p.display()
                        );
                        members += 1;
                    }
                }
            }
        }
    }
    assert!(members >= 54, "{members}");
}
