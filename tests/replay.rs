//! Replays (`deception::replay`) on the shipped policies: random games of every mode,
//! case, start, defender and invader, played directly and through encode → decode →
//! play, equal bit for bit; the observers agree with the game's own belief; and a seeded
//! mutation fuzz of the decoder (and of playing what it accepts) that must never panic.

use std::collections::HashMap;

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::replay::{
    defend_draw, explicit_start, observe, play, seal, steer_of_level, FrontKind, Invader, Mode,
    Recorder, Replay, STEER_LEVELS,
};
use feint::deception::starts::{StartDist, StartText, Stream};
use feint::deception::{
    apparent_goal, play_from, Car, Case, DeceptionGame, DeceptionResult, InputSet, InvaderHlp,
    TrajectoryRow,
};
use feint::game::{Goal, Outcome, Speeds};
use feint::learn::file::RuleBaseFile;
use feint::rng::{below, rng_from_seed, uniform, Rng};

fn read(rel: &str) -> Option<String> {
    std::fs::read_to_string(format!("{}/www/policies/{rel}", env!("CARGO_MANIFEST_DIR"))).ok()
}

/// The shipped rule bases and fronts, loaded once each.
struct Shipped {
    llps: HashMap<Speeds, RuleBaseFile>,
    fronts: HashMap<String, Option<FrontFile>>,
}

impl Shipped {
    fn new() -> Shipped {
        let llps = Speeds::ALL
            .into_iter()
            .map(|s| {
                let t = read(&format!("llp-{}.json", s.name())).expect("shipped rule base");
                (s, RuleBaseFile::parse(&t).expect("rule base"))
            })
            .collect();
        Shipped {
            llps,
            fronts: HashMap::new(),
        }
    }

    fn case(&self, r: &Replay) -> Case {
        Case::from_rule_base(&self.llps[&r.speeds], r.goal).with_defender(r.defender)
    }

    /// The front of an invader, if it is shipped.
    fn front(&mut self, speeds: Speeds, goal: Goal, i: &Invader) -> Option<&FrontFile> {
        let Invader::Evolved {
            input,
            front,
            against,
            ..
        } = i
        else {
            return None;
        };
        let name = format!("front-{}-g{}-i{}.json", speeds.name(), goal, input.number());
        let rel = match front {
            FrontKind::Robust => format!("fronts/robust/{name}"),
            FrontKind::Paper if against.is_distance_decrease() => format!("fronts/{name}"),
            FrontKind::Paper => format!("fronts/{}/{name}", against.slug()),
        };
        self.fronts
            .entry(rel.clone())
            .or_insert_with(|| read(&rel).map(|t| FrontFile::parse(&t).expect("front")))
            .as_ref()
    }

    fn hlp(&mut self, r: &Replay) -> InvaderHlp {
        match r.invader {
            Invader::NonDeceptive => InvaderHlp::NonDeceptive,
            Invader::Evolved { input, member, .. } => {
                let f = self.front(r.speeds, r.goal, &r.invader).expect("shipped");
                InvaderHlp::fuzzy(input, f.genes(member as usize).expect("member")).expect("hlp")
            }
        }
    }
}

fn pick<T: Copy>(rng: &mut Rng, v: &[T]) -> T {
    v[below(rng, v.len() as u32) as usize]
}

fn random_defender(rng: &mut Rng) -> Defender {
    match below(rng, 4) {
        0 => Defender::DistanceDecrease,
        1 => Defender::Smoothed {
            tau: (uniform(rng, 0.0, 3.0) * 100.0).round() / 100.0,
        },
        2 => Defender::Bayes {
            kappa: (uniform(rng, 0.0, 5.0) * 100.0).round() / 100.0,
            forget: if below(rng, 2) == 0 {
                0.0
            } else {
                (uniform(rng, 0.0, 1.0) * 100.0).round() / 100.0
            },
        },
        _ => Defender::Guard,
    }
}

fn random_start(rng: &mut Rng) -> StartText {
    let seed = u64::from(below(rng, 1_000_000));
    match below(rng, 50) {
        0..=9 => StartText::parse("paper").expect("paper"),
        10..=24 => StartText::parse(&format!("box:{seed}")).expect("box"),
        25..=36 => StartText::parse(&format!("field:{seed}")).expect("field"),
        37 => StartText::parse(&format!("hard-box:{seed}")).expect("hard"),
        _ => explicit_start(StartDist::Box.draw(Stream::HeldOut, seed, 0)).expect("explicit"),
    }
}

/// A random game's header: its invader a member of a shipped front when the mode has one.
fn random_header(rng: &mut Rng, shipped: &mut Shipped) -> Replay {
    let mode = pick(rng, &Mode::ALL);
    let speeds = pick(rng, &Speeds::ALL);
    let seed = u64::from(below(rng, u32::MAX));
    let (goal, start) = if mode.defends() && below(rng, 2) == 0 {
        defend_draw(seed)
    } else {
        (pick(rng, &Goal::ALL), random_start(rng))
    };
    let mut invader = Invader::NonDeceptive;
    if matches!(mode, Mode::Watch | Mode::DefendGoal | Mode::DefendSteer) && below(rng, 5) > 0 {
        let against = pick(
            rng,
            &[
                Defender::DistanceDecrease,
                Defender::Guard,
                Defender::Smoothed { tau: 0.5 },
                Defender::Bayes {
                    kappa: 1.0,
                    forget: 0.0,
                },
            ],
        );
        let front = if below(rng, 3) == 0 {
            FrontKind::Robust
        } else {
            FrontKind::Paper
        };
        let against = if front == FrontKind::Robust {
            Defender::DistanceDecrease
        } else {
            against
        };
        let mut i = Invader::Evolved {
            input: pick(rng, &InputSet::ALL),
            front,
            member: 0,
            against,
        };
        if let Some(f) = shipped.front(speeds, goal, &i) {
            let n = f.members.len() as u32;
            if let Invader::Evolved { member, .. } = &mut i {
                *member = below(rng, n);
            }
            invader = i;
        }
    }
    Replay::new(
        mode,
        speeds,
        goal,
        invader,
        random_defender(rng),
        start,
        seed,
    )
}

/// A random stream of inputs: runs of a held key (or of no key) of random lengths.
struct Inputs {
    value: i8,
    left: u32,
}

impl Inputs {
    fn next(&mut self, rng: &mut Rng, mode: Mode) -> i8 {
        if self.left == 0 {
            self.left = 1 + below(rng, 40);
            self.value = if mode.steers() {
                match below(rng, 4) {
                    0 => STEER_LEVELS,
                    1 => -STEER_LEVELS,
                    2 => 0,
                    _ => below(rng, 2 * STEER_LEVELS as u32 + 1) as i8 - STEER_LEVELS,
                }
            } else {
                1 + below(rng, 3) as i8
            };
        }
        self.left -= 1;
        self.value
    }
}

fn row(dg: &DeceptionGame, choice: usize, guard: usize) -> TrajectoryRow {
    let g = &dg.game;
    let (i, d) = (&g.invader, &g.defender);
    [
        g.time(),
        i.pos.x,
        i.pos.y,
        i.heading,
        d.pos.x,
        d.pos.y,
        d.heading,
        (choice + 1) as f64,
        (guard + 1) as f64,
    ]
}

/// The direct game, stepped by hand with `DeceptionGame`'s steps (not the recorder):
/// its rows and the inputs it was given.
fn direct(
    rng: &mut Rng,
    header: &Replay,
    case: &Case,
    hlp: &InvaderHlp,
) -> (DeceptionResult, Vec<i8>) {
    let start = header.start_in(case).expect("start");
    if header.mode == Mode::Watch {
        return (play_from(case, &start, hlp, true), Vec::new());
    }
    let mut dg = DeceptionGame::from_start(case, &start);
    let mut rows = Vec::new();
    let mut posterior = Vec::new();
    let mut inputs = Vec::new();
    let mut gen = Inputs { value: 0, left: 0 };
    let mode = header.mode;
    let outcome = loop {
        let x = gen.next(rng, mode);
        inputs.push(x);
        let g = &dg.game;
        let (choice, guard) = match mode {
            Mode::Hlp => ((x - 1) as usize, dg.belief_goal),
            Mode::Steer => (apparent_goal(g, Car::Invader), dg.belief_goal),
            Mode::DefendGoal => (hlp.choose(g), (x - 1) as usize),
            Mode::DefendSteer => (hlp.choose(g), apparent_goal(g, Car::Defender)),
            Mode::Watch => unreachable!(),
        };
        rows.push(row(&dg, choice, guard));
        if !mode.defends() {
            posterior.extend(dg.belief().posterior().map(<[f64]>::to_vec));
        }
        let out = match mode {
            Mode::Hlp => dg.step_goal(case, choice),
            Mode::Steer => dg.step_steer(case, steer_of_level(x)),
            Mode::DefendGoal => dg.step_defend(case, choice, guard),
            _ => dg.step_defend_steer(case, choice, steer_of_level(x)),
        };
        if let Some(o) = out {
            break o;
        }
    };
    rows.push(dg.row());
    if !mode.defends() {
        posterior.extend(dg.belief().posterior().map(<[f64]>::to_vec));
    }
    let d = dg.game.d_id();
    let r = DeceptionResult {
        outcome,
        steps: dg.game.steps,
        goal_changes: dg.goal_changes,
        terminal_distance: d,
        objectives: feint::deception::objectives(outcome, dg.goal_changes, d),
        trajectory: rows,
        posterior,
    };
    (r, inputs)
}

fn bits(rows: &[TrajectoryRow]) -> Vec<[u64; 9]> {
    rows.iter().map(|r| r.map(f64::to_bits)).collect()
}

fn same(a: &DeceptionResult, b: &DeceptionResult, what: &str) {
    assert_eq!(a.outcome, b.outcome, "{what}");
    assert_eq!(a.steps, b.steps, "{what}");
    assert_eq!(a.goal_changes, b.goal_changes, "{what}");
    assert_eq!(
        a.terminal_distance.to_bits(),
        b.terminal_distance.to_bits(),
        "{what}"
    );
    assert_eq!(bits(&a.trajectory), bits(&b.trajectory), "{what}");
    let p = |r: &DeceptionResult| -> Vec<Vec<u64>> {
        r.posterior
            .iter()
            .map(|v| v.iter().map(|x| x.to_bits()).collect())
            .collect()
    };
    assert_eq!(p(a), p(b), "{what}");
}

/// 1000 random games of every mode: the direct game, the recorder's and the replay's
/// (through its text) are one game bit for bit.
#[test]
fn random_replays_replay_bit_for_bit() {
    let mut shipped = Shipped::new();
    let mut rng = rng_from_seed(22);
    let mut per_mode: HashMap<&str, u32> = HashMap::new();
    let mut outcomes: HashMap<Outcome, u32> = HashMap::new();
    let mut lengths = Vec::new();
    for k in 0..1000 {
        let header = random_header(&mut rng, &mut shipped);
        let case = shipped.case(&header);
        let hlp = shipped.hlp(&header);
        let (want, inputs) = direct(&mut rng, &header, &case, &hlp);
        let what = format!("game {k}: {header:?}");
        // The recorder stepped with the same inputs records the same game.
        let mut rec = Recorder::new(&header, case.clone(), hlp.clone()).expect(&what);
        if header.mode == Mode::Watch {
            rec.run_to_end();
        }
        for &x in &inputs {
            rec.step(x);
        }
        same(&rec.result().expect("over"), &want, &what);
        let replay = rec.replay();
        assert_eq!(replay.inputs, inputs, "{what}");
        let text = replay.encode();
        assert!(text.len() < 4096, "{what}: {} characters", text.len());
        lengths.push(text.len());
        let decoded = Replay::decode(&text).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(decoded, replay, "{what}");
        let again = play(&decoded, shipped.case(&decoded), shipped.hlp(&decoded)).expect(&what);
        same(&again.result().expect("over"), &want, &what);
        // The observer of the game's own belief model is the game's belief column.
        if !header.mode.defends() {
            let own = observe(&want.trajectory, header.speeds, &[header.defender]);
            let column: Vec<u8> = want.trajectory.iter().map(|r| r[8] as u8).collect();
            assert_eq!(own[0], column, "{what}");
        }
        *per_mode.entry(header.mode.name()).or_default() += 1;
        *outcomes.entry(want.outcome).or_default() += 1;
    }
    lengths.sort_unstable();
    eprintln!(
        "replay text length: median {} characters, largest {}; games per mode {per_mode:?}; outcomes {outcomes:?}",
        lengths[lengths.len() / 2],
        lengths[lengths.len() - 1]
    );
    // Every mode, and more than one outcome, were played.
    assert_eq!(per_mode.len(), Mode::ALL.len(), "{per_mode:?}");
    assert!(outcomes.len() >= 2, "{outcomes:?}");
}

/// A replay whose inputs end before its game, or go on after it, is refused.
#[test]
fn inputs_must_end_with_the_game() {
    let mut shipped = Shipped::new();
    let mut header = Replay::new(
        Mode::Hlp,
        Speeds::Equal,
        Goal::ALL[0],
        Invader::NonDeceptive,
        Defender::DistanceDecrease,
        StartText::parse("paper").expect("paper"),
        0,
    );
    header.inputs = vec![1; 5];
    let hlp = shipped.hlp(&header);
    let e = play(&header, shipped.case(&header), hlp.clone()).expect_err("short");
    assert!(e.contains("goes on"), "{e}");
    header.inputs = vec![1; 2000];
    let e = play(&header, shipped.case(&header), hlp).expect_err("long");
    assert!(e.contains("ended after"), "{e}");
}

/// One mutation of a replay text.
fn mutate(rng: &mut Rng, text: &str) -> String {
    let b = text.as_bytes();
    let at = |rng: &mut Rng| below(rng, b.len() as u32 + 1) as usize;
    let hostile = [
        "",
        "_",
        "~",
        "x",
        ".",
        "-",
        "0",
        "99999999999999999999",
        "R2",
        "-0",
        "x1",
        "1x",
        "é",
        "%20",
        "NaN",
        "inf",
        "1e9",
        "..",
        "~~",
        "__",
    ];
    let lossy = |v: &[u8]| String::from_utf8_lossy(v).into_owned();
    if b.is_empty() {
        return pick(rng, &hostile).to_string();
    }
    match below(rng, 9) {
        0 => lossy(&b[..at(rng)]),
        1 => {
            let mut v = b.to_vec();
            let i = below(rng, v.len() as u32) as usize;
            v[i] = pick(rng, b"0123456789abcdefxR_~.-");
            lossy(&v)
        }
        2 => {
            let (i, j) = (at(rng), at(rng));
            let (i, j) = (i.min(j), i.max(j));
            lossy(&[&b[..i], &b[j..]].concat())
        }
        3 => {
            let i = at(rng);
            let h = pick(rng, &hostile).as_bytes();
            lossy(&[&b[..i], h, &b[i..]].concat())
        }
        // Past the checksum: edit one part and seal the result again.
        _ => {
            let body = &text[..text.rfind('_').unwrap_or(0)];
            let mut parts: Vec<String> = body.split('_').map(str::to_string).collect();
            let k = below(rng, parts.len() as u32) as usize;
            let p = &mut parts[k];
            match below(rng, 4) {
                0 => *p = pick(rng, &hostile).to_string(),
                1 => p.push_str(pick(rng, &hostile)),
                2 if !p.is_empty() => {
                    let i = below(rng, p.len() as u32) as usize;
                    if p.is_char_boundary(i) {
                        p.insert_str(i, pick(rng, &hostile));
                    }
                }
                _ => {
                    let c = pick(rng, &["1", "2", "3", "-16", "16", "17", "0", "4"]);
                    *p = format!("{c}x{}", below(rng, 3000));
                }
            }
            seal(&parts.join("_"))
        }
    }
}

/// Thousands of mutated texts: the decoder never panics, every refusal is one sentence,
/// and what it accepts encodes back to a text it decodes the same, and plays (or is
/// refused with a sentence) without panicking.
#[test]
fn mutated_replays_never_panic() {
    let mut shipped = Shipped::new();
    let mut rng = rng_from_seed(2222);
    let mut seeds = Vec::new();
    for _ in 0..40 {
        let header = random_header(&mut rng, &mut shipped);
        let case = shipped.case(&header);
        let hlp = shipped.hlp(&header);
        let (_, inputs) = direct(&mut rng, &header, &case, &hlp);
        let mut r = header.clone();
        r.inputs = inputs;
        seeds.push(r.encode());
    }
    let (mut accepted, mut played, mut deep) = (0, 0, 0);
    for k in 0..6000 {
        let mut t = seeds[k % seeds.len()].clone();
        for _ in 0..1 + below(&mut rng, 3) {
            t = mutate(&mut rng, &t);
        }
        match std::panic::catch_unwind(|| Replay::decode(&t)) {
            Err(_) => panic!("decode panicked on {t:?}"),
            Ok(Err(e)) => {
                assert!(!e.is_empty() && !e.contains('\n'), "{t:?}: {e:?}");
                // Refused by a part's parser rather than by the checksum.
                if !e.contains("checksum") && !e.contains("cut short") {
                    deep += 1;
                }
            }
            Ok(Ok(r)) => {
                accepted += 1;
                assert_eq!(Replay::decode(&r.encode()).as_ref(), Ok(&r), "{t:?}");
                // Whatever it names must be shipped to be played.
                let hlp = match r.invader {
                    Invader::NonDeceptive => Some(InvaderHlp::NonDeceptive),
                    Invader::Evolved { input, member, .. } => shipped
                        .front(r.speeds, r.goal, &r.invader)
                        .and_then(|f| f.genes(member as usize).ok())
                        .map(|g| InvaderHlp::fuzzy(input, g).expect("hlp")),
                };
                if let Some(hlp) = hlp {
                    let case = shipped.case(&r);
                    match std::panic::catch_unwind(|| play(&r, case, hlp).map(|_| ())) {
                        Err(_) => panic!("play panicked on {t:?}"),
                        Ok(Err(e)) => assert!(!e.contains('\n'), "{t:?}: {e}"),
                        Ok(Ok(())) => played += 1,
                    }
                }
            }
        }
    }
    // The structured mutations reach past the checksum, to every part's parser.
    assert!(deep > 1000, "only {deep} refused by a part's parser");
    assert!(
        accepted > 0 && played > 0,
        "{accepted} accepted, {played} played"
    );
}

mod replay_set;

/// The fixed set of replays hashes to the pinned value the wasm build checks too.
#[test]
fn replay_set_matches_golden() {
    assert_eq!(replay_set::hash(), replay_set::golden());
}
