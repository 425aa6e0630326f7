//! The playground's view state in the URL hash, version 1:
//! `#v=1&learn=N&mode=watch&speeds=equal&goal=2&input=1&member=K&tier=4&seed=S&defender=bayes:kappa=1&start=box:7&front=robust&hide=controls,legend&show=optimal,rules`.
//!
//! `learn=N` opens chapter N (1–[`CHAPTERS`]) of the guided explanation; without it the
//! view is the sandbox. An empty hash is a first visit, which opens chapter 1; any other
//! link without `learn=` shows the link's own view. A link without `v=` (one a person
//! types, such as `#learn=3`) is read as the current version without a notice; only a
//! version this build does not read gets one. A playing mode without `tier=` plays
//! at 1×, a game a person plays in real time; watching defaults to 4×.
//!
//! [`parse`] is total: any string gives a valid [`ViewState`] and a list of notices, one
//! sentence per value it could not use (which then keeps its default). [`ViewState::to_hash`]
//! is its inverse for valid states. Pure; the page calls it through `src/web/play.rs`.

use serde::{Deserialize, Serialize};

use crate::belief::Defender;
use crate::deception::starts::StartText;
use crate::game::Speeds;

/// The only version this build reads and writes.
pub const VERSION: u32 = 1;
/// Names that `hide=` accepts.
pub const HIDE: [&str; 5] = ["controls", "legend", "timeline", "info", "page"];
/// Overlays that `show=` turns on: the optimal strategy and the fuzzy rules firing.
pub const SHOW: [&str; 2] = ["optimal", "rules"];
/// Playback tiers (`tier=`), `end` meaning "to the end".
pub const TIERS: [&str; 8] = ["0.25", "0.5", "1", "2", "4", "8", "16", "end"];
/// The chapters of the guided explanation (`learn=1` … `learn=CHAPTERS`).
pub const CHAPTERS: u8 = 6;
/// Largest member index accepted (the page checks it against the front it loads).
pub const MAX_MEMBER: u32 = 9999;
/// The fronts a watched invader comes from (`front=`): evolved from the paper's test
/// start, or over many starts with the robust objectives (docs/MODEL.md, "Evolving over
/// many starts"). The first is the default.
pub const FRONTS: [&str; 2] = ["paper", "robust"];

/// The link's view-state keys, one per field of [`ViewState`], in the order
/// [`ViewState::to_hash`] writes them. `v=` (the version) is not view state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    Learn,
    Mode,
    Speeds,
    Goal,
    Input,
    Member,
    Tier,
    Seed,
    Defender,
    Start,
    Front,
    Hide,
    Show,
}

impl Key {
    /// Every key, in the hash's order.
    pub const ALL: [Key; 13] = [
        Key::Learn,
        Key::Mode,
        Key::Speeds,
        Key::Goal,
        Key::Input,
        Key::Member,
        Key::Tier,
        Key::Seed,
        Key::Defender,
        Key::Start,
        Key::Front,
        Key::Hide,
        Key::Show,
    ];

    /// The key's name in the link.
    pub const fn name(self) -> &'static str {
        match self {
            Key::Learn => "learn",
            Key::Mode => "mode",
            Key::Speeds => "speeds",
            Key::Goal => "goal",
            Key::Input => "input",
            Key::Member => "member",
            Key::Tier => "tier",
            Key::Seed => "seed",
            Key::Defender => "defender",
            Key::Start => "start",
            Key::Front => "front",
            Key::Hide => "hide",
            Key::Show => "show",
        }
    }

    /// The key named `name`, if any.
    pub fn from_name(name: &str) -> Option<Key> {
        Key::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// The names of [`Key::ALL`]: every key a link accepts besides `v=`, which the page
/// exports for embedding (`viewKeys()` in src/web, `www/lib/view-keys.js`).
pub const KEYS: [&str; Key::ALL.len()] = {
    let mut names = [""; Key::ALL.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = Key::ALL[i].name();
        i += 1;
    }
    names
};

/// One view of the watch and play panel.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ViewState {
    /// `watch`, `steer` or `hlp`.
    pub mode: String,
    /// A speed scenario name.
    pub speeds: String,
    /// 1–3, or 0 for a random goal (play modes only).
    pub goal: u8,
    /// 0 (non-deceptive) or an input set 1–3.
    pub input: u8,
    /// A front member; `None` is the Table 3 selection.
    pub member: Option<u32>,
    /// One of [`TIERS`].
    pub tier: String,
    /// Seed of the random goal.
    pub seed: u64,
    /// The defender's belief model, in [`Defender`]'s canonical form (`bayes:kappa=1`).
    #[serde(default = "default_defender")]
    pub defender: String,
    /// Where the game starts, a text form of [`StartText`] other than `paper`
    /// (`box:7`, `xI,yI,hI,xD,yD,hD`); `None` is the paper's test start.
    #[serde(default)]
    pub start: Option<String>,
    /// One of [`FRONTS`]: the front a watched evolved invader comes from.
    #[serde(default = "default_front")]
    pub front: String,
    /// A subset of [`HIDE`], in that order, without repeats.
    pub hide: Vec<String>,
    /// A subset of [`SHOW`], in that order, without repeats.
    #[serde(default)]
    pub show: Vec<String>,
    /// The chapter shown, 1–[`CHAPTERS`], or 0 for the sandbox.
    #[serde(default)]
    pub learn: u8,
}

impl Default for ViewState {
    fn default() -> Self {
        ViewState {
            mode: "watch".into(),
            speeds: Speeds::SuperiorInvader.name().into(),
            goal: 2,
            input: 1,
            member: None,
            tier: "4".into(),
            seed: 1,
            defender: default_defender(),
            start: None,
            front: default_front(),
            hide: Vec::new(),
            show: Vec::new(),
            learn: 0,
        }
    }
}

fn default_defender() -> String {
    Defender::default().to_string()
}

fn default_front() -> String {
    FRONTS[0].into()
}

/// Parsed state and the notices for the visitor.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Parsed {
    pub state: ViewState,
    pub notices: Vec<String>,
}

/// Decode `%XX` and `+`; invalid escapes stay as they are.
fn unescape(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < b.len() => {
                let hex = std::str::from_utf8(&b[i + 1..i + 3]).ok();
                match hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                    Some(v) => {
                        out.push(v);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Quote a value in a notice: short, and only printable characters.
fn quote(s: &str) -> String {
    let clean: String = s
        .chars()
        .map(|c| if c.is_control() { '?' } else { c })
        .take(40)
        .collect();
    if s.chars().count() > 40 {
        format!("{clean:?}…")
    } else {
        format!("{clean:?}")
    }
}

/// Parse a URL hash (with or without the leading `#`). Never fails: what cannot be used
/// is reported in `notices` and keeps its default.
pub fn parse(hash: &str) -> Parsed {
    let mut st = ViewState::default();
    let mut notices = Vec::new();
    let body = hash.strip_prefix('#').unwrap_or(hash);
    if body.is_empty() {
        st.learn = 1;
        return Parsed { state: st, notices };
    }
    let mut tier_seen = false;
    for part in body.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        let (k, v) = (unescape(k), unescape(v));
        let bad = |what: &str| {
            format!(
                "Link: {what} {} is not valid; using the default.",
                quote(&v)
            )
        };
        if k == "v" {
            if v != VERSION.to_string() {
                notices.push(format!(
                    "Link: version {} is not supported (this page reads v={VERSION}); values are read as v={VERSION}.",
                    quote(&v)
                ));
            }
            continue;
        }
        let Some(key) = Key::from_name(&k) else {
            notices.push(format!("Link: unknown setting {}; ignored.", quote(&k)));
            continue;
        };
        match key {
            Key::Mode => match v.as_str() {
                "watch" | "steer" | "hlp" => st.mode = v,
                _ => notices.push(bad("mode (watch, steer or hlp)")),
            },
            Key::Speeds => match Speeds::parse(&v) {
                Ok(s) => st.speeds = s.name().into(),
                Err(_) => notices.push(bad("speeds")),
            },
            Key::Goal => match v.as_str() {
                "1" | "2" | "3" => st.goal = v.as_bytes()[0] - b'0',
                "random" => st.goal = 0,
                _ => notices.push(bad("goal (1, 2, 3 or random)")),
            },
            Key::Input => match v.as_str() {
                "0" | "1" | "2" | "3" => st.input = v.as_bytes()[0] - b'0',
                "none" => st.input = 0,
                _ => notices.push(bad("input (0 for non-deceptive, or 1, 2, 3)")),
            },
            Key::Member => match v.parse::<u32>() {
                Ok(m) if m <= MAX_MEMBER && !v.starts_with('+') => st.member = Some(m),
                _ if v == "table3" => st.member = None,
                _ => notices.push(bad("member")),
            },
            Key::Learn => match v.parse::<u8>() {
                Ok(n) if n <= CHAPTERS && !v.starts_with('+') => st.learn = n,
                _ if v == "sandbox" => st.learn = 0,
                _ => notices.push(bad(&format!("chapter (1 to {CHAPTERS}, or sandbox)"))),
            },
            Key::Tier => match TIERS.iter().find(|t| **t == v) {
                Some(t) => {
                    tier_seen = true;
                    st.tier = (*t).into()
                }
                None => notices.push(bad("tier")),
            },
            Key::Seed => match v.parse::<u64>() {
                Ok(s) if !v.starts_with('+') => st.seed = s,
                _ => notices.push(bad("seed")),
            },
            Key::Defender => match Defender::parse(&v) {
                Ok(d) => st.defender = d.to_string(),
                // The parser's sentence quotes the bad part, once and cut short.
                Err(e) => notices.push(format!(
                    "Link: defender is not valid ({e}); using the default, {}.",
                    default_defender()
                )),
            },
            Key::Start => match StartText::parse(&v) {
                Ok(_) if v.trim() == "paper" => st.start = None,
                Ok(_) => st.start = Some(v.trim().to_string()),
                Err(e) => notices.push(format!(
                    "Link: start is not valid ({e}); using the paper's start."
                )),
            },
            Key::Front => match FRONTS.iter().find(|f| **f == v) {
                Some(f) => st.front = (*f).into(),
                None => notices.push(format!(
                    "Link: front {} is not valid (paper or robust); using the paper's front.",
                    quote(&v)
                )),
            },
            Key::Hide => {
                st.hide = subset(
                    &v,
                    &HIDE,
                    "hide",
                    "a part of the page that can be hidden",
                    &mut notices,
                )
            }
            Key::Show => st.show = subset(&v, &SHOW, "show", "an overlay", &mut notices),
        }
    }
    if !tier_seen && st.mode != "watch" {
        st.tier = "1".into();
    }
    if st.mode == "watch" && st.goal == 0 {
        notices.push("Link: a random goal is for the play modes; watching G2.".into());
        st.goal = 2;
    }
    if st.input == 0 && st.member.is_some() {
        notices.push("Link: a non-deceptive invader has no front member; member ignored.".into());
        st.member = None;
    }
    if st.input == 0 && st.front != default_front() {
        notices.push("Link: a non-deceptive invader comes from no front; front ignored.".into());
        st.front = default_front();
    }
    Parsed { state: st, notices }
}

/// The names of the comma list `v` that `allowed` holds, in `allowed`'s order without
/// repeats; a notice for each other name.
fn subset(
    v: &str,
    allowed: &[&str],
    key: &str,
    what: &str,
    notices: &mut Vec<String>,
) -> Vec<String> {
    let mut want = Vec::new();
    for name in v.split(',').filter(|n| !n.is_empty()) {
        if allowed.contains(&name) {
            want.push(name);
        } else {
            notices.push(format!(
                "Link: {key}={} is not {what} ({}).",
                quote(name),
                allowed.join(", ")
            ));
        }
    }
    allowed
        .iter()
        .filter(|a| want.contains(a))
        .map(|a| a.to_string())
        .collect()
}

/// Whether `v` is a subset of `allowed` in its order without repeats.
fn is_ordered_subset(v: &[String], allowed: &[&str]) -> bool {
    allowed
        .iter()
        .copied()
        .filter(|h| v.iter().any(|w| w == h))
        .collect::<Vec<_>>()
        == v
}

impl ViewState {
    /// Whether every field holds a value [`parse`] could have produced.
    pub fn is_valid(&self) -> bool {
        ["watch", "steer", "hlp"].contains(&self.mode.as_str())
            && Speeds::parse(&self.speeds).is_ok()
            && self.goal <= 3
            && !(self.mode == "watch" && self.goal == 0)
            && self.input <= 3
            && self
                .member
                .is_none_or(|m| m <= MAX_MEMBER && self.input > 0)
            && TIERS.contains(&self.tier.as_str())
            && Defender::parse(&self.defender).is_ok_and(|d| d.to_string() == self.defender)
            && self.start.as_deref().is_none_or(|s| {
                s != "paper" && s.trim() == s && !s.contains('&') && StartText::parse(s).is_ok()
            })
            && FRONTS.contains(&self.front.as_str())
            && (self.input > 0 || self.front == default_front())
            && is_ordered_subset(&self.hide, &HIDE)
            && is_ordered_subset(&self.show, &SHOW)
            && self.learn <= CHAPTERS
    }

    /// The hash for this state, `#v=1&...`; [`parse`] of it gives the state back.
    pub fn to_hash(&self) -> String {
        let mut s = format!("#v={VERSION}");
        for key in Key::ALL {
            if let Some(v) = self.value(key) {
                s.push_str(&format!("&{}={v}", key.name()));
            }
        }
        s
    }

    /// The text of `key` in the hash, or `None` when the hash leaves it out.
    fn value(&self, key: Key) -> Option<String> {
        match key {
            Key::Learn => (self.learn > 0).then(|| self.learn.to_string()),
            Key::Mode => Some(self.mode.clone()),
            Key::Speeds => Some(self.speeds.clone()),
            Key::Goal => Some(if self.goal == 0 {
                "random".to_string()
            } else {
                self.goal.to_string()
            }),
            Key::Input => Some(self.input.to_string()),
            Key::Member => self.member.map(|m| m.to_string()),
            Key::Tier => Some(self.tier.clone()),
            Key::Seed => Some(self.seed.to_string()),
            // The paper's defender is the default, and links from before there were
            // others do not name it.
            Key::Defender => (self.defender != default_defender()).then(|| self.defender.clone()),
            Key::Start => self.start.clone(),
            // The paper's front is the default, and older links do not name it.
            Key::Front => (self.front != default_front()).then(|| self.front.clone()),
            Key::Hide => (!self.hide.is_empty()).then(|| self.hide.join(",")),
            Key::Show => (!self.show.is_empty()).then(|| self.show.join(",")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_notices() {
        let p = parse("#v=1&mode=hlp&speeds=equal&goal=random&input=3&member=4&tier=end&seed=9&hide=timeline,controls");
        assert!(p.notices.is_empty(), "{:?}", p.notices);
        assert_eq!(p.state.hide, vec!["controls", "timeline"]);
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        let p = parse("#v=2&speeds=fast&goal=9&bogus=1&member=-3");
        assert_eq!(p.notices.len(), 5, "{:?}", p.notices);
        assert_eq!(p.state, ViewState::default());
        assert!(parse("").notices.is_empty());
        assert_eq!(parse("").state.learn, 1, "a first visit opens chapter 1");
        assert_eq!(parse("#v=1").state.learn, 0, "a link shows its own view");
        assert_eq!(unescape("a%2Cb+c%zz%"), "a,b c%zz%");
    }

    #[test]
    fn a_link_without_a_version_is_the_current_one() {
        for hash in ["#learn=3", "learn=3", "#mode=steer&goal=1"] {
            let p = parse(hash);
            assert!(p.notices.is_empty(), "{hash}: {:?}", p.notices);
            assert_eq!(
                p.state,
                parse(&format!("#v={VERSION}&{}", hash.trim_start_matches('#'))).state
            );
        }
        assert_eq!(parse("#learn=3").state.learn, 3);
        for other in ["2", "0", "", "one"] {
            let p = parse(&format!("#v={other}&learn=3"));
            assert_eq!(p.notices.len(), 1, "v={other}: {:?}", p.notices);
            assert!(p.notices[0].starts_with("Link: version"), "{:?}", p.notices);
            assert_eq!(p.state.learn, 3);
        }
    }

    #[test]
    fn chapters_and_the_playing_tier() {
        let p = parse("#v=1&learn=3");
        assert!(p.notices.is_empty(), "{:?}", p.notices);
        assert_eq!(p.state.learn, 3);
        assert!(p.state.to_hash().starts_with("#v=1&learn=3&"));
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        assert_eq!(parse("#v=1&learn=sandbox").state.learn, 0);
        for bad in ["7", "-1", "+2", "two"] {
            let p = parse(&format!("#v=1&learn={bad}"));
            assert_eq!(p.state.learn, 0);
            assert_eq!(p.notices.len(), 1, "{bad}: {:?}", p.notices);
        }
        assert_eq!(parse("#v=1&mode=steer").state.tier, "1");
        assert_eq!(parse("#v=1&mode=hlp&tier=8").state.tier, "8");
        assert_eq!(parse("#v=1&mode=watch").state.tier, "4");
    }

    #[test]
    fn defender_in_the_link() {
        let p = parse("#v=1&defender=bayes");
        assert!(p.notices.is_empty(), "{:?}", p.notices);
        assert_eq!(p.state.defender, "bayes:kappa=1");
        assert!(p
            .state
            .to_hash()
            .ends_with("&seed=1&defender=bayes:kappa=1"));
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        let p = parse("#v=1&defender=smoothed%3Atau%3D2");
        assert_eq!(p.state.defender, "smoothed:tau=2");
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        assert!(!ViewState::default().to_hash().contains("defender"));
        for bad in [
            "sherlock",
            "bayes:tau=1",
            "guard:kappa=1",
            "bayes:kappa=-1",
            "",
        ] {
            let p = parse(&format!("#v=1&defender={bad}"));
            assert_eq!(p.state.defender, "distance-decrease", "{bad}");
            assert_eq!(p.notices.len(), 1, "{bad}: {:?}", p.notices);
            assert!(
                p.notices[0].starts_with("Link: defender"),
                "{:?}",
                p.notices
            );
        }
        let st = ViewState {
            defender: "bayes".into(), // valid, but not the canonical form
            ..ViewState::default()
        };
        assert!(!st.is_valid());
    }

    #[test]
    fn a_long_bad_value_gives_a_short_notice() {
        // A 20,000-character defender or start in a link: one short notice, the value
        // quoted once and cut.
        let long = "y".repeat(20_000);
        for hash in [
            format!("#v=1&defender={long}"),
            format!("#v=1&defender=bayes:kappa={long}"),
            format!("#v=1&start={long}"),
            format!("#v=1&start=box:{long}"),
            format!("#v=1&start=1,2,3,4,5,{long}"),
        ] {
            let p = parse(&hash);
            assert_eq!(p.notices.len(), 1, "{:?}", p.notices);
            let n = &p.notices[0];
            assert!(n.len() < 300, "{} bytes: {}", n.len(), &n[..300]);
            // One run of the value's characters, at most 60 long.
            let runs: Vec<usize> = n
                .split(|c| c != 'y')
                .map(str::len)
                .filter(|&l| l > 5)
                .collect();
            assert!(runs.len() == 1 && runs[0] <= 60, "{n}");
        }
    }

    #[test]
    fn start_in_the_link() {
        let p = parse("#v=1&start=box:7");
        assert!(p.notices.is_empty(), "{:?}", p.notices);
        assert_eq!(p.state.start.as_deref(), Some("box:7"));
        assert!(p.state.to_hash().ends_with("&seed=1&start=box:7"));
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        let p = parse("#v=1&start=12.5,3,0.5,30,31,-1");
        assert_eq!(p.state.start.as_deref(), Some("12.5,3,0.5,30,31,-1"));
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        assert_eq!(parse("#v=1&start=paper").state.start, None);
        for bad in [
            "box",
            "box:x",
            "moon:1",
            "1,2,3",
            "5,5,0,5.5,5,0",
            "60,5,0,30,30,0",
            "",
        ] {
            let p = parse(&format!("#v=1&start={bad}"));
            assert_eq!(p.state.start, None, "{bad}");
            assert_eq!(p.notices.len(), 1, "{bad}: {:?}", p.notices);
            assert!(p.notices[0].starts_with("Link: start"), "{:?}", p.notices);
        }
    }

    #[test]
    fn front_in_the_link() {
        let p = parse("#v=1&input=2&front=robust&start=box:3");
        assert!(p.notices.is_empty(), "{:?}", p.notices);
        assert_eq!(p.state.front, "robust");
        assert!(p.state.to_hash().ends_with("&start=box:3&front=robust"));
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        assert_eq!(parse("#v=1&front=paper").state, ViewState::default());
        assert!(!ViewState::default().to_hash().contains("front"));
        for bad in ["Robust", "many", "", "robust,paper"] {
            let p = parse(&format!("#v=1&front={bad}"));
            assert_eq!(p.state.front, "paper", "{bad}");
            assert_eq!(p.notices.len(), 1, "{bad}: {:?}", p.notices);
            assert!(p.notices[0].starts_with("Link: front"), "{:?}", p.notices);
        }
        let p = parse("#v=1&input=0&front=robust");
        assert_eq!(p.state.front, "paper");
        assert_eq!(p.notices.len(), 1, "{:?}", p.notices);
        let st = ViewState {
            input: 0,
            front: "robust".into(),
            ..ViewState::default()
        };
        assert!(!st.is_valid());
    }

    #[test]
    fn overlays_in_the_link() {
        let p = parse("#v=1&show=rules,optimal,rules,x-ray");
        assert_eq!(p.state.show, vec!["optimal", "rules"]);
        assert_eq!(p.notices.len(), 1, "{:?}", p.notices);
        assert!(p.notices[0].contains("x-ray"), "{:?}", p.notices);
        assert!(p.state.to_hash().ends_with("&show=optimal,rules"));
        assert_eq!(parse(&p.state.to_hash()).state, p.state);
        let mut st = p.state;
        st.show = vec!["rules".into(), "optimal".into()];
        assert!(!st.is_valid());
    }
}
