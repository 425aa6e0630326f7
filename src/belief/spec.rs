//! The defender spec: a belief model's name and parameters, `NAME[:k=v,...]`.

use std::fmt;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::{Bayes, DistanceDecrease, Guard, Model, Smoothed};
use crate::format::quote;
use crate::game::Speeds;

/// Which belief model the defender uses, with its parameters (docs/MODEL.md, "Defenders").
/// Written `NAME[:k=v,...]`, e.g. `bayes:kappa=2`; its canonical form ([`fmt::Display`])
/// names every parameter, and serde reads and writes that string.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Defender {
    /// Eq. 13, the paper's belief.
    #[default]
    DistanceDecrease,
    /// Eq. 13 on distance changes smoothed with time constant `tau` seconds.
    Smoothed { tau: f64 },
    /// Inverse planning with concentration `kappa`, dropping the share `forget` of the
    /// old evidence at each step (0: none, the default).
    Bayes { kappa: f64, forget: f64 },
    /// The goal with the smallest race margin.
    Guard,
}

/// One parameter of a belief model: its key, the value it takes when none is given, and
/// its bounds (inclusive).
#[derive(Clone, Copy, Debug)]
pub struct Param {
    pub key: &'static str,
    pub default: f64,
    pub min: f64,
    pub max: f64,
    /// Whether the canonical name leaves the parameter out at its default (`forget`: the
    /// form files recorded before it existed).
    pub omit_default: bool,
}

/// One belief model: its name, its parameters (in the order of the canonical name), and
/// how to build it from their values.
#[derive(Clone, Copy, Debug)]
pub struct Kind {
    pub name: &'static str,
    pub params: &'static [Param],
    /// An example with parameters, for messages.
    pub example: &'static str,
    build: fn(&[f64; MAX_PARAMS]) -> Defender,
}

/// The most parameters a model takes.
const MAX_PARAMS: usize = 2;

/// Largest accepted `tau` (s) and `kappa`: beyond these the models behave as at the bound.
const MAX_PARAM: f64 = 1e6;

/// Every belief model, in the order of the docs: the one table [`Defender::parse`], the
/// canonical name and the defaults are read from.
pub const KINDS: [Kind; 4] = [
    Kind {
        name: "distance-decrease",
        params: &[],
        example: "distance-decrease",
        build: |_| Defender::DistanceDecrease,
    },
    Kind {
        name: "smoothed",
        params: &[Param {
            key: "tau",
            default: 0.5,
            min: 0.0,
            max: MAX_PARAM,
            omit_default: false,
        }],
        example: "smoothed:tau=0.5",
        build: |v| Defender::Smoothed { tau: v[0] },
    },
    Kind {
        name: "bayes",
        params: &[
            Param {
                key: "kappa",
                default: 1.0,
                min: 0.0,
                max: MAX_PARAM,
                omit_default: false,
            },
            Param {
                key: "forget",
                default: 0.0,
                min: 0.0,
                max: 1.0,
                omit_default: true,
            },
        ],
        example: "bayes:kappa=2",
        build: |v| Defender::Bayes {
            kappa: v[0],
            forget: v[1],
        },
    },
    Kind {
        name: "guard",
        params: &[],
        example: "guard",
        build: |_| Defender::Guard,
    },
];

impl Defender {
    /// The names, in the order of the docs.
    pub const NAMES: [&'static str; 4] =
        [KINDS[0].name, KINDS[1].name, KINDS[2].name, KINDS[3].name];
    /// `smoothed`'s `tau` when none is given, in seconds.
    pub const DEFAULT_TAU: f64 = KINDS[1].params[0].default;
    /// `bayes`'s `kappa` when none is given.
    pub const DEFAULT_KAPPA: f64 = KINDS[2].params[0].default;

    /// One defender of each kind with default parameters, in the order of [`Self::NAMES`].
    pub fn all_default() -> [Defender; 4] {
        KINDS.map(|k| (k.build)(&defaults(&k)))
    }

    /// The model's kind (its row of [`KINDS`]) and its parameters' values.
    fn kind(&self) -> (&'static Kind, [f64; MAX_PARAMS]) {
        match *self {
            Defender::DistanceDecrease => (&KINDS[0], [0.0; MAX_PARAMS]),
            Defender::Smoothed { tau } => (&KINDS[1], [tau, 0.0]),
            Defender::Bayes { kappa, forget } => (&KINDS[2], [kappa, forget]),
            Defender::Guard => (&KINDS[3], [0.0; MAX_PARAMS]),
        }
    }

    /// The model's name.
    pub fn name(&self) -> &'static str {
        self.kind().0.name
    }

    /// Whether this is the paper's defender (eq. 13), the one the optimiser's lanes engine
    /// plays.
    pub fn is_distance_decrease(&self) -> bool {
        matches!(self, Defender::DistanceDecrease)
    }

    /// The model's state for a game in scenario `speeds`, before [`super::Belief::reset`].
    pub fn model(&self, speeds: Speeds) -> Model {
        match *self {
            Defender::DistanceDecrease => Model::DistanceDecrease(DistanceDecrease::default()),
            Defender::Smoothed { tau } => Model::Smoothed(Smoothed::new(tau)),
            Defender::Bayes { kappa, forget } => Model::Bayes(Bayes::forgetting(kappa, forget)),
            Defender::Guard => {
                let (vi, vd) = speeds.values();
                Model::Guard(Guard::new(vi, vd))
            }
        }
    }

    /// Parse `NAME[:k=v,...]`; the error is one sentence saying what is wrong, quoting at
    /// most [`crate::format::QUOTE_CHARS`] characters of what was given.
    pub fn parse(text: &str) -> Result<Defender, String> {
        let text = text.trim();
        let (name, params) = match text.split_once(':') {
            Some((n, p)) => (n.trim(), Some(p)),
            None => (text, None),
        };
        let Some(kind) = KINDS.iter().find(|k| k.name == name) else {
            return Err(format!(
                "unknown defender {}: expected one of {}",
                quote(name),
                Self::NAMES.join(", ")
            ));
        };
        let mut values = defaults(kind);
        let mut seen = [false; MAX_PARAMS];
        for item in params.into_iter().flat_map(|p| p.split(',')) {
            let item = item.trim();
            let Some((k, v)) = item.split_once('=') else {
                return Err(format!(
                    "defender {name}: parameter {} needs a value, as in {}",
                    quote(item),
                    kind.example
                ));
            };
            let (k, v) = (k.trim(), v.trim());
            let Some(i) = kind.params.iter().position(|p| p.key == k) else {
                return Err(if kind.params.is_empty() {
                    format!("defender {name} takes no parameters, got {}", quote(k))
                } else {
                    let keys: Vec<&str> = kind.params.iter().map(|p| p.key).collect();
                    format!(
                        "defender {name} has no parameter {}: it takes {}",
                        quote(k),
                        keys.join(", ")
                    )
                });
            };
            if seen[i] {
                return Err(format!("defender {name}: '{k}' is given twice"));
            }
            seen[i] = true;
            let p = &kind.params[i];
            values[i] = match v.parse::<f64>() {
                Ok(x) if x.is_finite() && (p.min..=p.max).contains(&x) => x + 0.0,
                _ => {
                    return Err(format!(
                        "defender {name}: {k} must be a number from {} to {}, got {}",
                        number(p.min),
                        number(p.max),
                        quote(v)
                    ))
                }
            };
        }
        Ok((kind.build)(&values))
    }

    /// The directory-safe form of the canonical name (`bayes-kappa-1`), for file paths.
    pub fn slug(&self) -> String {
        self.to_string()
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '.' {
                    c
                } else {
                    '-'
                }
            })
            .collect::<String>()
            .replace("--", "-")
    }
}

/// A kind's parameters at their defaults.
fn defaults(kind: &Kind) -> [f64; MAX_PARAMS] {
    let mut v = [0.0; MAX_PARAMS];
    for (x, p) in v.iter_mut().zip(kind.params) {
        *x = p.default;
    }
    v
}

/// A parameter's value in a canonical name: the shortest text that reads back as the same
/// number, `-0` as `0`, and in exponent form outside `[1e-6, 1e21)` as JavaScript writes
/// numbers, so that one value has one name and a tiny one (`5e-324`) stays short enough to
/// be part of a folder name.
pub fn number(x: f64) -> String {
    let x = x + 0.0;
    if x == 0.0 || (1e-6..1e21).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

impl fmt::Display for Defender {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (kind, values) = self.kind();
        f.write_str(kind.name)?;
        let mut sep = ':';
        for (p, &v) in kind.params.iter().zip(&values) {
            if p.omit_default && v == p.default {
                continue;
            }
            write!(f, "{sep}{}={}", p.key, number(v))?;
            sep = ',';
        }
        Ok(())
    }
}

impl std::str::FromStr for Defender {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Defender::parse(s)
    }
}

impl Serialize for Defender {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for Defender {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        Defender::parse(&s).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_prints_canonically() {
        for (text, want, canon) in [
            (
                "distance-decrease",
                Defender::DistanceDecrease,
                "distance-decrease",
            ),
            ("guard", Defender::Guard, "guard"),
            (
                "smoothed",
                Defender::Smoothed { tau: 0.5 },
                "smoothed:tau=0.5",
            ),
            (
                "smoothed:tau=2",
                Defender::Smoothed { tau: 2.0 },
                "smoothed:tau=2",
            ),
            (
                "bayes",
                Defender::Bayes {
                    kappa: 1.0,
                    forget: 0.0,
                },
                "bayes:kappa=1",
            ),
            (
                " bayes: kappa = 0.25 ",
                Defender::Bayes {
                    kappa: 0.25,
                    forget: 0.0,
                },
                "bayes:kappa=0.25",
            ),
            (
                "bayes:forget=0.5,kappa=3",
                Defender::Bayes {
                    kappa: 3.0,
                    forget: 0.5,
                },
                "bayes:kappa=3,forget=0.5",
            ),
        ] {
            let d = Defender::parse(text).expect(text);
            assert_eq!(d, want, "{text}");
            assert_eq!(d.to_string(), canon);
            assert_eq!(Defender::parse(canon).expect(canon), d);
        }
        assert_eq!(Defender::default().to_string(), "distance-decrease");
        let b = |kappa, forget| Defender::Bayes { kappa, forget };
        assert_eq!(b(2.0, 0.0).slug(), "bayes-kappa-2");
        assert_eq!(b(2.0, 0.25).slug(), "bayes-kappa-2-forget-0.25");
        assert_eq!(Defender::Smoothed { tau: 0.5 }.slug(), "smoothed-tau-0.5");
    }

    #[test]
    fn errors_say_what_is_wrong() {
        for (text, part) in [
            ("sherlock", "unknown defender 'sherlock'"),
            (
                "bayes:tau=1",
                "has no parameter 'tau': it takes kappa, forget",
            ),
            ("bayes:forget=1.5", "forget must be a number from 0 to 1"),
            ("guard:kappa=1", "takes no parameters"),
            ("bayes:kappa", "needs a value"),
            ("bayes:kappa=x", "kappa must be a number"),
            ("smoothed:tau=-1", "tau must be a number"),
            ("smoothed:tau=inf", "tau must be a number"),
            ("bayes:kappa=1,kappa=2", "given twice"),
            ("", "unknown defender ''"),
        ] {
            let e = Defender::parse(text).expect_err(text);
            assert!(e.contains(part), "{text}: {e}");
            assert!(!e.contains('\n'));
        }
    }

    #[test]
    fn the_table_drives_every_name() {
        // Each row parses to its own kind (no name falls through to another), with the
        // row's defaults, and its example reads back.
        for (k, d) in KINDS.iter().zip(Defender::all_default()) {
            let parsed = Defender::parse(k.name).expect(k.name);
            assert_eq!(parsed.name(), k.name);
            assert_eq!(parsed, d);
            assert_eq!(Defender::parse(k.example).expect(k.example).name(), k.name);
            for p in k.params {
                assert!(p.min <= p.default && p.default <= p.max, "{}", p.key);
                let over = format!("{}:{}={}", k.name, p.key, p.max * 2.0 + 1.0);
                assert!(Defender::parse(&over).is_err(), "{over}");
            }
        }
        assert_eq!(Defender::NAMES.len(), KINDS.len());
    }

    #[test]
    fn hostile_values_are_quoted_short_and_once() {
        let long = "x".repeat(100_000);
        for text in [
            long.clone(),
            format!("bayes:{long}"),
            format!("bayes:{long}=1"),
            format!("bayes:kappa={long}"),
            format!("guard:{long}=1"),
            format!("{long}:kappa=1"),
        ] {
            let e = Defender::parse(&text).expect_err("refused");
            assert!(e.len() < 200, "{} bytes: {}", e.len(), &e[..200]);
            assert_eq!(e.matches("xxxxxxxxxx").count(), 6, "{e}");
            assert!(e.contains("(100000 characters)"), "{e}");
        }
    }

    #[test]
    fn canonical_numbers_are_unique_and_short() {
        for (text, canon) in [
            ("bayes:kappa=-0", "bayes:kappa=0"),
            ("bayes:kappa=0,forget=-0", "bayes:kappa=0"),
            ("smoothed:tau=-0.0", "smoothed:tau=0"),
            ("bayes:kappa=5e-324", "bayes:kappa=5e-324"),
            ("bayes:kappa=0.0000001", "bayes:kappa=1e-7"),
            ("bayes:kappa=1e-7", "bayes:kappa=1e-7"),
            ("bayes:kappa=0.000001", "bayes:kappa=0.000001"),
            ("bayes:kappa=1000000", "bayes:kappa=1000000"),
            (
                "bayes:kappa=1,forget=2.5e-10",
                "bayes:kappa=1,forget=2.5e-10",
            ),
        ] {
            let d = Defender::parse(text).expect(text);
            assert_eq!(d.to_string(), canon, "{text}");
            assert_eq!(Defender::parse(canon).expect(canon), d);
            // Two texts of one value have one name, and so one folder.
            assert!(d.slug().len() < 40, "{}", d.slug());
        }
        assert_eq!(
            Defender::parse("bayes:kappa=-0").expect("-0").slug(),
            Defender::parse("bayes:kappa=0").expect("0").slug()
        );
    }

    #[test]
    fn serde_is_the_canonical_string() {
        let d = Defender::Bayes {
            kappa: 2.0,
            forget: 0.0,
        };
        let j = serde_json::to_string(&d).expect("json");
        assert_eq!(j, "\"bayes:kappa=2\"");
        assert_eq!(serde_json::from_str::<Defender>(&j).expect("back"), d);
        assert!(serde_json::from_str::<Defender>("\"nobody\"").is_err());
    }
}
