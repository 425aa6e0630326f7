//! The URL-state parser (`feint::viewstate`): arbitrary strings never panic and always
//! give a valid state; valid states survive `to_hash` then `parse` unchanged.

use feint::viewstate::{
    parse, ViewState, CHAPTERS, FRONTS, HIDE, LANGUAGES, PSEUDO_LANG, SHOW, TIERS,
};
use proptest::prelude::*;

fn state() -> impl Strategy<Value = ViewState> {
    (
        prop::sample::select(vec!["watch", "steer", "hlp"]),
        prop::sample::select(vec!["equal", "superior-invader", "superior-defender"]),
        0u8..=3,
        0u8..=3,
        prop::option::of(0u32..=9999),
        prop::sample::select(TIERS.to_vec()),
        any::<u64>(),
        prop::sample::subsequence(HIDE.to_vec(), 0..=HIDE.len()),
        prop::sample::subsequence(SHOW.to_vec(), 0..=SHOW.len()),
        defender(),
        (start(), prop::sample::select(FRONTS.to_vec()), lang()),
        0u8..=CHAPTERS,
    )
        .prop_map(
            |(
                mode,
                speeds,
                goal,
                input,
                member,
                tier,
                seed,
                hide,
                show,
                defender,
                (start, front, lang),
                learn,
            )| {
                let goal = if mode == "watch" && goal == 0 {
                    1
                } else {
                    goal
                };
                ViewState {
                    mode: mode.into(),
                    speeds: speeds.into(),
                    goal,
                    input,
                    member: if input == 0 { None } else { member },
                    tier: tier.into(),
                    seed,
                    defender,
                    start,
                    // A non-deceptive invader comes from no front.
                    front: if input == 0 { "paper" } else { front }.into(),
                    hide: hide.into_iter().map(String::from).collect(),
                    show: show.into_iter().map(String::from).collect(),
                    learn,
                    lang,
                }
            },
        )
}

/// No language (the browser's), a shipped one or the pseudo-locale.
fn lang() -> impl Strategy<Value = Option<String>> {
    let mut codes = LANGUAGES.to_vec();
    codes.push(PSEUDO_LANG);
    prop::option::of(prop::sample::select(codes).prop_map(String::from))
}

/// A defender in its canonical form, default parameters or any.
fn defender() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec![
            "distance-decrease",
            "smoothed:tau=0.5",
            "bayes:kappa=1",
            "guard"
        ])
        .prop_map(String::from),
        (0.0..=1e6f64).prop_map(|k| format!("bayes:kappa={k}")),
        (0.0..=1e6f64).prop_map(|t| format!("smoothed:tau={t}")),
    ]
}

/// No start (the paper's), a drawn one, or explicit poses inside the field.
fn start() -> impl Strategy<Value = Option<String>> {
    prop_oneof![
        Just(None),
        (
            prop::sample::select(vec!["box", "field", "hard-box"]),
            any::<u64>()
        )
            .prop_map(|(d, s)| Some(format!("{d}:{s}"))),
        (
            0.0..15.0f64,
            0.0..15.0f64,
            -3.0..3.0f64,
            25.0..35.0f64,
            25.0..35.0f64,
            -3.0..3.0f64
        )
            .prop_map(|(a, b, c, d, e, f)| Some(format!("{a},{b},{c},{d},{e},{f}"))),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn arbitrary_strings_give_a_valid_state(s in any::<String>()) {
        let p = parse(&s);
        prop_assert!(p.state.is_valid(), "{:?} -> {:?}", s, p.state);
    }

    #[test]
    fn hash_like_strings_give_a_valid_state(
        s in "#?(v|learn|mode|speeds|goal|input|member|tier|seed|defender|start|hide|show|x)=[a-z0-9,%+.:=-]{0,12}(&(v|learn|mode|speeds|goal|input|member|tier|seed|defender|start|hide|show|x)=[a-z0-9,%+.:=-]{0,12}){0,8}"
    ) {
        let p = parse(&s);
        prop_assert!(p.state.is_valid(), "{:?} -> {:?}", s, p.state);
    }

    #[test]
    fn valid_states_round_trip(st in state()) {
        prop_assert!(st.is_valid());
        let p = parse(&st.to_hash());
        prop_assert!(p.notices.is_empty(), "{:?}", p.notices);
        prop_assert_eq!(p.state, st);
    }
}
