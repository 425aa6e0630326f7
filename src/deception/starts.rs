//! Where deception games start (docs/MODEL.md, "Starts"): named, seeded distributions of
//! both cars' poses, the filter `hard`, and the text forms the command line and the page
//! share (`box:SEED`, `hard-box:SEED`, `xI,yI,hI,xD,yD,hD`).
//!
//! A start is addressed by its distribution, a stream, a seed and an index: start `k` of
//! a stream is drawn from its own generator, made from the seed, the stream and `k`, so
//! any start is drawn without the ones before it, natively and in wasm32 alike. Training
//! ([`Stream::Train`], `feint evolve --start-seed`) and judging ([`Stream::HeldOut`],
//! `feint robustness --seed`) draw from separate streams, so a held-out start is never
//! one a run was trained on ([`disjoint`] checks it for any given sets).
//!
//! The goals are always the three test goals; the case names the true one.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use super::{play_from, Case, InvaderHlp};
use crate::format::quote;
use crate::game::{dist, test_goals, Outcome, Pose, Start, CAPTURE_RADIUS, FIELD, GOAL_RADIUS};
use crate::policy::Steer;
use crate::rng::{child_seed, rng_from_seed, uniform, Rng};

/// The distributions a start is drawn from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StartDist {
    /// The paper's test start alone.
    Paper,
    /// The invader uniform in [0, 15]², the defender uniform in [25, 35]², both headings
    /// uniform: the test start's neighbourhood, the invader on the far side of the
    /// defender from the goals.
    Box,
    /// Anywhere in the field, the cars at least [`FIELD_MIN_APART`] apart and the
    /// invader at least [`FIELD_MIN_FROM_GOAL`] from every goal.
    Field,
}

/// `field`: the least distance between the cars.
pub const FIELD_MIN_APART: f64 = 10.0;
/// `field`: the least distance from the invader to any goal.
pub const FIELD_MIN_FROM_GOAL: f64 = 10.0;
/// `box`: the invader's square, `[0, BOX_INVADER]²`.
pub const BOX_INVADER: (f64, f64) = (0.0, 15.0);
/// `box`: the defender's square, `[25, 35]²`.
pub const BOX_DEFENDER: (f64, f64) = (25.0, 35.0);
/// How many candidates `hard` looks at per start it keeps, at most, before it gives up
/// on a case where the honest invader is almost never captured.
pub const HARD_TRIES_PER_START: u64 = 200;

impl StartDist {
    pub const ALL: [StartDist; 3] = [StartDist::Paper, StartDist::Box, StartDist::Field];

    pub fn name(self) -> &'static str {
        match self {
            StartDist::Paper => "paper",
            StartDist::Box => "box",
            StartDist::Field => "field",
        }
    }

    /// How many distinct starts the distribution holds (`None`: unbounded).
    pub fn size(self) -> Option<u64> {
        match self {
            StartDist::Paper => Some(1),
            StartDist::Box | StartDist::Field => None,
        }
    }

    /// Start `index` of `stream` for `seed`.
    pub fn draw(self, stream: Stream, seed: u64, index: u64) -> Poses {
        let mut rng = start_rng(stream, seed, index);
        match self {
            StartDist::Paper => Poses::paper(),
            StartDist::Box => {
                let (a, b) = BOX_INVADER;
                let (c, d) = BOX_DEFENDER;
                let (xi, yi) = (uniform(&mut rng, a, b), uniform(&mut rng, a, b));
                let (xd, yd) = (uniform(&mut rng, c, d), uniform(&mut rng, c, d));
                let (hi, hd) = (heading(&mut rng), heading(&mut rng));
                Poses::new(xi, yi, hi, xd, yd, hd)
            }
            StartDist::Field => loop {
                let xi = uniform(&mut rng, 0.0, FIELD);
                let yi = uniform(&mut rng, 0.0, FIELD);
                let xd = uniform(&mut rng, 0.0, FIELD);
                let yd = uniform(&mut rng, 0.0, FIELD);
                let (hi, hd) = (heading(&mut rng), heading(&mut rng));
                let p = Poses::new(xi, yi, hi, xd, yd, hd);
                let apart = dist(&p.invader.pos, &p.defender.pos) >= FIELD_MIN_APART;
                let far = test_goals()
                    .iter()
                    .all(|g| dist(&p.invader.pos, g) >= FIELD_MIN_FROM_GOAL);
                if apart && far {
                    break p;
                }
            },
        }
    }
}

fn heading(rng: &mut Rng) -> f64 {
    uniform(rng, -PI, PI)
}

/// Which stream of starts: the ones runs train on, or the ones they are judged on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    /// `feint evolve --start-seed S` and the text form `box:S`.
    Train,
    /// `feint robustness --seed S`.
    HeldOut,
}

/// The generator of start `index` of `stream` for `seed`: the seed, then the stream, then
/// the index, each through [`child_seed`].
fn start_rng(stream: Stream, seed: u64, index: u64) -> Rng {
    let tag = match stream {
        Stream::Train => 0x7472_6169_6e00_0001,   // "train"
        Stream::HeldOut => 0x6865_6c64_6f75_7402, // "heldout"
    };
    rng_from_seed(child_seed(child_seed(seed, tag), index))
}

/// Both cars' poses at the start of a game (the goals are the test goals).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Poses {
    pub invader: Pose,
    pub defender: Pose,
}

impl Poses {
    pub fn new(xi: f64, yi: f64, hi: f64, xd: f64, yd: f64, hd: f64) -> Poses {
        Poses {
            invader: Pose::new(xi, yi, hi),
            defender: Pose::new(xd, yd, hd),
        }
    }

    /// The paper's test start.
    pub fn paper() -> Poses {
        let s = Start::test(0);
        Poses {
            invader: s.invader,
            defender: s.defender,
        }
    }

    /// `[xI, yI, hI, xD, yD, hD]`.
    pub fn to_array(self) -> [f64; 6] {
        let (i, d) = (self.invader, self.defender);
        [i.pos.x, i.pos.y, i.heading, d.pos.x, d.pos.y, d.heading]
    }

    /// The start of a game with true goal `true_goal` (0-based) among the test goals.
    pub fn start(self, true_goal: usize) -> Start {
        Start {
            invader: self.invader,
            defender: self.defender,
            ..Start::test(true_goal)
        }
    }

    /// Checks that a game can start here: inside the field, finite headings in
    /// [-pi, pi], the cars farther apart than the capture radius and the invader farther
    /// than the goal radius from every goal.
    pub fn validate(self) -> Result<(), String> {
        let v = self.to_array();
        let names = ["xI", "yI", "hI", "xD", "yD", "hD"];
        for (k, (&x, name)) in v.iter().zip(names).enumerate() {
            if !x.is_finite() {
                return Err(format!("start: {name} must be a number, got {x}"));
            }
            let heading = k == 2 || k == 5;
            if heading && !(-PI..=PI).contains(&x) {
                return Err(format!(
                    "start: heading {name} must be from -pi to pi radians, got {x}"
                ));
            }
            if !heading && !(0.0..=FIELD).contains(&x) {
                return Err(format!(
                    "start: {name} must be from 0 to {FIELD} (inside the field), got {x}"
                ));
            }
        }
        if dist(&self.invader.pos, &self.defender.pos) <= CAPTURE_RADIUS {
            return Err(format!(
                "start: the cars are within the capture radius {CAPTURE_RADIUS} of each other, so the game would be over before it began"
            ));
        }
        if let Some(k) = test_goals()
            .iter()
            .position(|g| dist(&self.invader.pos, g) <= GOAL_RADIUS)
        {
            return Err(format!(
                "start: the invader is within the goal radius {GOAL_RADIUS} of goal G{}, so the game would be over before it began",
                k + 1
            ));
        }
        Ok(())
    }
}

/// A distribution with or without the filter `hard` (keep only the starts from which the
/// non-deceptive invader is captured: there deception is needed).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct StartSpec {
    pub dist: StartDist,
    pub hard: bool,
}

impl StartSpec {
    pub const PAPER: StartSpec = StartSpec {
        dist: StartDist::Paper,
        hard: false,
    };

    /// `paper`, `box`, `field`, or one of them after `hard-`.
    pub fn parse(s: &str) -> Result<StartSpec, String> {
        let (hard, name) = match s.strip_prefix("hard-") {
            Some(rest) => (true, rest),
            None => (false, s),
        };
        StartDist::ALL
            .into_iter()
            .find(|d| d.name() == name)
            .map(|dist| StartSpec { dist, hard })
            .ok_or_else(|| {
                format!(
                    "unknown start distribution {}: expected paper, box or field, optionally after hard- (hard-box)",
                    quote(s)
                )
            })
    }

    /// The name [`StartSpec::parse`] reads.
    pub fn name(self) -> String {
        format!(
            "{}{}",
            if self.hard { "hard-" } else { "" },
            self.dist.name()
        )
    }

    /// Whether a start of this spec needs the case (to play the honest invader).
    pub fn needs_case(self) -> bool {
        self.hard
    }

    /// The first `n` starts of `stream` for `seed` in the case of `case`: the
    /// distribution's starts in index order, those the honest invader escapes from left
    /// out when `hard`. Each start is returned with its index in the stream. The whole
    /// of a [`StartDraw`]; a caller that reports progress drives one itself.
    pub fn draw_set<S: Steer>(
        self,
        case: &Case<S>,
        stream: Stream,
        seed: u64,
        n: u32,
    ) -> Result<Vec<(u64, Poses)>, String> {
        let mut draw = StartDraw::new(self, stream, seed, n)?;
        while !draw.advance(case, u64::MAX)? {}
        Ok(draw.into_set())
    }
}

/// A draw of [`StartSpec::draw_set`], step by step: each [`StartDraw::advance`] looks at
/// a bounded number of candidates, so a long `hard` draw can report its progress and be
/// given up on. It looks at most at [`StartDraw::limit`] candidates, and gives up as soon
/// as those left cannot make up the count asked for.
#[derive(Clone, Debug)]
pub struct StartDraw {
    spec: StartSpec,
    stream: Stream,
    seed: u64,
    n: u32,
    limit: u64,
    /// The index of the next candidate.
    next: u64,
    out: Vec<(u64, Poses)>,
}

impl StartDraw {
    /// A draw of the first `n` starts of `spec`; refused at once when the distribution
    /// holds fewer.
    pub fn new(spec: StartSpec, stream: Stream, seed: u64, n: u32) -> Result<StartDraw, String> {
        let wanted = u64::from(n);
        if let Some(size) = spec.dist.size() {
            if wanted > size {
                return Err(format!(
                    "the {} distribution holds {size} start, so it cannot give {n}",
                    spec.dist.name()
                ));
            }
        }
        let tries = if spec.hard {
            HARD_TRIES_PER_START * wanted.max(1)
        } else {
            wanted
        };
        let limit = spec.dist.size().map_or(tries, |size| tries.min(size));
        Ok(StartDraw {
            spec,
            stream,
            seed,
            n,
            limit,
            next: 0,
            out: Vec::new(),
        })
    }

    /// Look at up to `candidates` more starts; `true` once the `n` starts are there. The
    /// error says how many were kept of how many looked at, as soon as the candidates
    /// left cannot make up the count.
    pub fn advance<S: Steer>(&mut self, case: &Case<S>, candidates: u64) -> Result<bool, String> {
        let wanted = self.n as usize;
        let stop = self.next.saturating_add(candidates).min(self.limit);
        loop {
            if self.out.len() == wanted {
                return Ok(true);
            }
            let left = self.limit - self.next;
            if (self.out.len() as u64).saturating_add(left) < u64::from(self.n) {
                return Err(self.shortfall());
            }
            if self.next >= stop {
                return Ok(false);
            }
            let index = self.next;
            let p = self.spec.dist.draw(self.stream, self.seed, index);
            if !self.spec.hard || honest_is_captured(case, p) {
                self.out.push((index, p));
            }
            self.next += 1;
        }
    }

    fn shortfall(&self) -> String {
        let (kept, looked, n) = (self.out.len(), self.next, self.n);
        let dist = self.spec.dist.name();
        match self.spec.dist.size() {
            Some(size) if self.next >= size => format!(
                "{}: only {kept} of the {size} {dist} start(s) the distribution holds capture the non-deceptive invader in this case, fewer than the {n} asked for",
                self.spec
            ),
            _ => format!(
                "{}: only {kept} of the first {looked} {dist} starts capture the non-deceptive invader in this case, and the {} left of the {} it looks at cannot make up the {n} asked for",
                self.spec,
                self.limit - looked,
                self.limit
            ),
        }
    }

    /// How many candidates the draw looks at, at most.
    pub fn limit(&self) -> u64 {
        self.limit
    }

    /// How many candidates it has looked at.
    pub fn looked(&self) -> u64 {
        self.next
    }

    /// How many starts it has kept, of the `n` asked for.
    pub fn kept(&self) -> usize {
        self.out.len()
    }

    /// The starts kept, each with its index in the stream.
    pub fn into_set(self) -> Vec<(u64, Poses)> {
        self.out
    }
}

impl std::fmt::Display for StartSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

impl TryFrom<String> for StartSpec {
    type Error = String;
    fn try_from(s: String) -> Result<StartSpec, String> {
        StartSpec::parse(&s)
    }
}

impl From<StartSpec> for String {
    fn from(s: StartSpec) -> String {
        s.name()
    }
}

/// Whether the non-deceptive invader is captured from `p` in `case`.
pub fn honest_is_captured<S: Steer>(case: &Case<S>, p: Poses) -> bool {
    let r = play_from(
        case,
        &p.start(case.true_goal),
        &InvaderHlp::NonDeceptive,
        false,
    );
    r.outcome == Outcome::Capture
}

/// A start as the command line and the page write it: drawn (`box:SEED`, `hard-box:SEED`,
/// `paper`), or explicit (`xI,yI,hI,xD,yD,hD`, headings in radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StartText {
    /// The first start `--start-dist SPEC --start-seed SEED` trains on.
    Drawn {
        spec: StartSpec,
        seed: u64,
    },
    Explicit(Poses),
}

impl StartText {
    pub fn parse(s: &str) -> Result<StartText, String> {
        let s = s.trim();
        if s == "paper" {
            return Ok(StartText::Drawn {
                spec: StartSpec::PAPER,
                seed: 0,
            });
        }
        if let Some((name, seed)) = s.split_once(':') {
            let spec = StartSpec::parse(name)?;
            let seed = seed.trim().parse::<u64>().map_err(|_| {
                format!(
                    "start {}: the seed after {name:?} must be a whole number from 0 to {}",
                    quote(s),
                    u64::MAX
                )
            })?;
            return Ok(StartText::Drawn { spec, seed });
        }
        let parts: Vec<&str> = s.split(',').collect();
        if parts.len() != 6 {
            return Err(format!(
                "start {} is neither DIST:SEED (box:7, field:7, hard-box:7) nor six numbers xI,yI,hI,xD,yD,hD",
                quote(s)
            ));
        }
        let mut v = [0.0; 6];
        for (x, p) in v.iter_mut().zip(&parts) {
            *x = p
                .trim()
                .parse::<f64>()
                .map_err(|_| format!("start: {} is not a number", quote(p.trim())))?;
        }
        let p = Poses::new(v[0], v[1], v[2], v[3], v[4], v[5]);
        // Checked on the values given, before Pose::new wraps the headings.
        let given = Poses {
            invader: Pose {
                pos: p.invader.pos,
                heading: v[2],
            },
            defender: Pose {
                pos: p.defender.pos,
                heading: v[5],
            },
        };
        given.validate()?;
        Ok(StartText::Explicit(p))
    }

    /// The poses of this start in `case` (needed by `hard-`; the drawn forms are the
    /// first start of their training stream).
    pub fn poses<S: Steer>(self, case: &Case<S>) -> Result<Poses, String> {
        match self {
            StartText::Explicit(p) => Ok(p),
            StartText::Drawn { spec, seed } => {
                let set = spec.draw_set(case, Stream::Train, seed, 1)?;
                Ok(set[0].1)
            }
        }
    }
}

/// Whether no start of `a` is a start of `b` (same six numbers).
pub fn disjoint(a: &[Poses], b: &[Poses]) -> bool {
    let key = |p: &Poses| p.to_array().map(f64::to_bits);
    let set: std::collections::HashSet<[u64; 6]> = a.iter().map(key).collect();
    !b.iter().any(|p| set.contains(&key(p)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_are_deterministic_and_in_range() {
        for dist in [StartDist::Box, StartDist::Field] {
            for k in 0..500 {
                let p = dist.draw(Stream::Train, 3, k);
                assert_eq!(p, dist.draw(Stream::Train, 3, k));
                assert_ne!(p, dist.draw(Stream::Train, 4, k));
                assert_ne!(p, dist.draw(Stream::HeldOut, 3, k));
                assert_eq!(p.validate(), Ok(()), "{dist:?} {k}");
                let [xi, yi, hi, xd, yd, hd] = p.to_array();
                for h in [hi, hd] {
                    assert!((-PI..=PI).contains(&h));
                }
                if dist == StartDist::Box {
                    for x in [xi, yi] {
                        assert!((0.0..15.0).contains(&x), "{x}");
                    }
                    for x in [xd, yd] {
                        assert!((25.0..35.0).contains(&x), "{x}");
                    }
                } else {
                    assert!(dist_of(xi, yi, xd, yd) >= 10.0);
                    for g in test_goals() {
                        assert!(dist_of(xi, yi, g.x, g.y) >= 10.0);
                    }
                }
            }
        }
        assert_eq!(StartDist::Paper.draw(Stream::HeldOut, 9, 0), Poses::paper());
    }

    fn dist_of(a: f64, b: f64, c: f64, d: f64) -> f64 {
        ((a - c).powi(2) + (b - d).powi(2)).sqrt()
    }

    #[test]
    fn the_draws_cover_their_boxes() {
        let ps: Vec<Poses> = (0..2000)
            .map(|k| StartDist::Box.draw(Stream::Train, 1, k))
            .collect();
        let min = |f: fn(&Poses) -> f64| ps.iter().map(f).fold(f64::INFINITY, f64::min);
        let max = |f: fn(&Poses) -> f64| ps.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
        assert!(min(|p| p.invader.pos.x) < 0.1 && max(|p| p.invader.pos.x) > 14.9);
        assert!(min(|p| p.defender.pos.y) < 25.1 && max(|p| p.defender.pos.y) > 34.9);
        assert!(min(|p| p.invader.heading) < -3.1 && max(|p| p.defender.heading) > 3.1);
    }

    #[test]
    fn streams_are_disjoint() {
        for seed in 0..8 {
            let train: Vec<Poses> = (0..300)
                .map(|k| StartDist::Box.draw(Stream::Train, seed, k))
                .collect();
            for held in 0..4 {
                let out: Vec<Poses> = (0..300)
                    .map(|k| StartDist::Box.draw(Stream::HeldOut, held, k))
                    .collect();
                assert!(disjoint(&train, &out));
            }
        }
        let p = [Poses::paper()];
        assert!(!disjoint(&p, &p));
    }

    #[test]
    fn names_and_text_forms_parse() {
        for s in [
            "paper",
            "box",
            "field",
            "hard-box",
            "hard-field",
            "hard-paper",
        ] {
            assert_eq!(StartSpec::parse(s).map(StartSpec::name), Ok(s.to_string()));
        }
        assert!(StartSpec::parse("boxes")
            .unwrap_err()
            .contains("unknown start distribution 'boxes'"));
        assert_eq!(
            StartText::parse("hard-box:12"),
            Ok(StartText::Drawn {
                spec: StartSpec {
                    dist: StartDist::Box,
                    hard: true
                },
                seed: 12
            })
        );
        let t = StartText::parse("5, 5, 0.785, 30, 30, -2.356").expect("explicit");
        let StartText::Explicit(p) = t else {
            panic!("not explicit")
        };
        assert_eq!(p.to_array()[3], 30.0);
        let err = |s: &str| StartText::parse(s).unwrap_err();
        assert!(err("box:x").contains("the seed after \"box\" must be a whole number"));
        assert!(err("box:-1").contains("whole number"));
        assert!(err("disc:4").contains("unknown start distribution"));
        assert!(err("1,2,3").contains("neither DIST:SEED"));
        assert!(err("1,2,a,4,5,6").contains("'a' is not a number"));
        assert!(err("60,5,0,30,30,0").contains("xI must be from 0 to 50"));
        assert!(err("5,5,4,30,30,0").contains("heading hI must be from -pi to pi"));
        assert!(err("5,5,0,5.5,5,0").contains("capture radius"));
        assert!(err("25,25.5,0,5,5,0").contains("goal G2"));
        assert!(err("5,5,NaN,30,30,0").contains("hI must be a number"));
    }

    #[test]
    fn the_paper_distribution_holds_one_start() {
        let w = crate::experiment::bench::BenchWorkload::new();
        let e = StartSpec::PAPER
            .draw_set(&w.case, Stream::Train, 1, 2)
            .unwrap_err();
        assert!(e.contains("holds 1 start"), "{e}");
        let one = StartSpec::PAPER
            .draw_set(&w.case, Stream::Train, 1, 1)
            .expect("one");
        assert_eq!(one, vec![(0, Poses::paper())]);
    }
}
