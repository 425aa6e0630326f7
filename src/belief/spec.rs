//! The defender spec: a belief model's name and parameters, `NAME[:k=v,...]`.

use std::fmt;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::{Bayes, DistanceDecrease, Guard, Model, Smoothed};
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

/// Largest accepted `tau` (s) and `kappa`: beyond these the models behave as at the bound.
const MAX_PARAM: f64 = 1e6;

impl Defender {
    /// The names, in the order of the docs.
    pub const NAMES: [&'static str; 4] = ["distance-decrease", "smoothed", "bayes", "guard"];
    /// `smoothed`'s `tau` when none is given, in seconds.
    pub const DEFAULT_TAU: f64 = 0.5;
    /// `bayes`'s `kappa` when none is given.
    pub const DEFAULT_KAPPA: f64 = 1.0;

    /// One defender of each kind with default parameters, in the order of [`Self::NAMES`].
    pub fn all_default() -> [Defender; 4] {
        [
            Defender::DistanceDecrease,
            Defender::Smoothed {
                tau: Self::DEFAULT_TAU,
            },
            Defender::Bayes {
                kappa: Self::DEFAULT_KAPPA,
                forget: 0.0,
            },
            Defender::Guard,
        ]
    }

    /// The model's name.
    pub fn name(&self) -> &'static str {
        match self {
            Defender::DistanceDecrease => "distance-decrease",
            Defender::Smoothed { .. } => "smoothed",
            Defender::Bayes { .. } => "bayes",
            Defender::Guard => "guard",
        }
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

    /// Parse `NAME[:k=v,...]`; the error is one sentence saying what is wrong.
    pub fn parse(text: &str) -> Result<Defender, String> {
        let text = text.trim();
        let (name, params) = match text.split_once(':') {
            Some((n, p)) => (n.trim(), Some(p)),
            None => (text, None),
        };
        let keys: &[&str] = match name {
            "distance-decrease" | "guard" => &[],
            "smoothed" => &["tau"],
            "bayes" => &["kappa", "forget"],
            _ => {
                return Err(format!(
                    "unknown defender '{name}': expected one of {}",
                    Self::NAMES.join(", ")
                ))
            }
        };
        // The values in the order of `keys`, each with its default and its largest value.
        let mut values = match name {
            "smoothed" => [Some(Self::DEFAULT_TAU), None],
            _ => [Some(Self::DEFAULT_KAPPA), Some(0.0)],
        };
        let mut seen = [false; 2];
        for item in params.into_iter().flat_map(|p| p.split(',')) {
            let item = item.trim();
            let Some((k, v)) = item.split_once('=') else {
                return Err(format!(
                    "defender {name}: parameter '{item}' needs a value, as in {}",
                    example(name)
                ));
            };
            let (k, v) = (k.trim(), v.trim());
            let Some(i) = keys.iter().position(|&x| x == k) else {
                return Err(if keys.is_empty() {
                    format!("defender {name} takes no parameters, got '{k}'")
                } else {
                    format!(
                        "defender {name} has no parameter '{k}': it takes {}",
                        keys.join(", ")
                    )
                });
            };
            if seen[i] {
                return Err(format!("defender {name}: '{k}' is given twice"));
            }
            seen[i] = true;
            let max = if k == "forget" { 1.0 } else { MAX_PARAM };
            values[i] = match v.parse::<f64>() {
                Ok(x) if x.is_finite() && (0.0..=max).contains(&x) => Some(x),
                _ => {
                    return Err(format!(
                        "defender {name}: {k} must be a number from 0 to {max:e}, got '{v}'"
                    ))
                }
            };
        }
        let [a, b] = values.map(|v| v.unwrap_or(0.0));
        Ok(match name {
            "distance-decrease" => Defender::DistanceDecrease,
            "guard" => Defender::Guard,
            "smoothed" => Defender::Smoothed { tau: a },
            _ => Defender::Bayes {
                kappa: a,
                forget: b,
            },
        })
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

fn example(name: &str) -> &'static str {
    match name {
        "smoothed" => "smoothed:tau=0.5",
        _ => "bayes:kappa=2",
    }
}

impl fmt::Display for Defender {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Defender::Smoothed { tau } => write!(f, "smoothed:tau={tau}"),
            // Without forgetting the form is the one files recorded before `forget` existed.
            Defender::Bayes { kappa, forget } if *forget == 0.0 => write!(f, "bayes:kappa={kappa}"),
            Defender::Bayes { kappa, forget } => write!(f, "bayes:kappa={kappa},forget={forget}"),
            d => f.write_str(d.name()),
        }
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
