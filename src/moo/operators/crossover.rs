//! Crossover: two parents in, two children out. The children arrive as copies of the
//! parents and are recombined in place.

use serde::{Deserialize, Serialize};

use super::{check_eta, check_prob};
use crate::moo::problem::Gene;
use crate::rng::{uniform01, Rng};
use rand::Rng as _;

/// Uniform crossover: with probability `prob` per mating, each gene is swapped between
/// the two children with probability `swap_prob` (0.5 is the classic operator). Works for
/// every gene type.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UniformCrossover {
    /// Probability that a mating recombines at all (otherwise the children are copies).
    pub prob: f64,
    /// Per-gene swap probability.
    pub swap_prob: f64,
}

impl UniformCrossover {
    /// Uniform crossover with mating probability `prob` and the classic swap probability
    /// 0.5.
    pub fn new(prob: f64) -> Self {
        UniformCrossover {
            prob,
            swap_prob: 0.5,
        }
    }

    /// Checks the probabilities.
    pub fn validate(&self) -> Result<(), String> {
        check_prob("UniformCrossover", "prob", self.prob)?;
        check_prob("UniformCrossover", "swap_prob", self.swap_prob)
    }

    /// Recombines `c1` and `c2` (copies of the parents) in place.
    pub fn apply<G: Gene>(&self, rng: &mut Rng, c1: &mut [G], c2: &mut [G]) {
        if uniform01(rng) >= self.prob {
            return;
        }
        if self.swap_prob == 0.5 {
            // One fair coin per bit: 64 genes per draw.
            for (a, b) in c1.chunks_mut(64).zip(c2.chunks_mut(64)) {
                G::swap_where(a, b, rng.next_u64());
            }
        } else {
            for (x, y) in c1.iter_mut().zip(c2.iter_mut()) {
                if uniform01(rng) < self.swap_prob {
                    std::mem::swap(x, y);
                }
            }
        }
    }
}

/// Simulated binary crossover for real variables, bounded form (Deb & Agrawal 1995; the
/// variant of Deb's NSGA-II C code and pymoo): with probability `prob` per mating, each
/// variable is recombined with probability `var_prob`, and the two child values are
/// exchanged with probability 0.5.
///
/// ## References
/// - K. Deb, R. B. Agrawal, "Simulated binary crossover for continuous search space",
///   Complex Systems 9, 1995.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sbx {
    /// Probability that a mating recombines at all.
    pub prob: f64,
    /// Distribution index (larger keeps children closer to the parents).
    pub eta: f64,
    /// Per-variable recombination probability.
    pub var_prob: f64,
}

impl Sbx {
    /// pymoo's and Deb's default for NSGA-II: `prob` 0.9, `eta` 15, `var_prob` 0.5.
    pub fn default_nsga2() -> Self {
        Sbx {
            prob: 0.9,
            eta: 15.0,
            var_prob: 0.5,
        }
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), String> {
        check_prob("Sbx", "prob", self.prob)?;
        check_prob("Sbx", "var_prob", self.var_prob)?;
        check_eta("Sbx", self.eta)
    }

    /// Recombines `c1` and `c2` (copies of the parents) in place, within `[lower, upper]`.
    pub fn apply(
        &self,
        rng: &mut Rng,
        lower: &[f64],
        upper: &[f64],
        c1: &mut [f64],
        c2: &mut [f64],
    ) {
        if uniform01(rng) >= self.prob {
            return;
        }
        let inv = 1.0 / (self.eta + 1.0);
        let betaq = |beta: f64, u: f64| {
            let alpha = 2.0 - libm::pow(beta, -(self.eta + 1.0));
            if u <= 1.0 / alpha {
                libm::pow(u * alpha, inv)
            } else {
                libm::pow(1.0 / (2.0 - u * alpha), inv)
            }
        };
        for i in 0..c1.len() {
            if uniform01(rng) >= self.var_prob {
                continue;
            }
            let (p1, p2) = (c1[i], c2[i]);
            let (lo, hi) = (lower[i], upper[i]);
            if (p1 - p2).abs() <= 1e-14 || lo == hi {
                continue;
            }
            let (y1, y2) = if p1 < p2 { (p1, p2) } else { (p2, p1) };
            let delta = y2 - y1;
            let u = uniform01(rng);
            let b1 = betaq(1.0 + 2.0 * (y1 - lo) / delta, u);
            let b2 = betaq(1.0 + 2.0 * (hi - y2) / delta, u);
            let a = (0.5 * ((y1 + y2) - b1 * delta)).clamp(lo, hi);
            let b = (0.5 * ((y1 + y2) + b2 * delta)).clamp(lo, hi);
            if uniform01(rng) < 0.5 {
                c1[i] = b;
                c2[i] = a;
            } else {
                c1[i] = a;
                c2[i] = b;
            }
        }
    }
}

/// The crossover of a configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Crossover {
    /// No recombination: children are copies of their parents.
    None,
    /// [`UniformCrossover`], for every gene type.
    Uniform(UniformCrossover),
    /// [`Sbx`], for real genes only.
    Sbx(Sbx),
}

impl Crossover {
    /// Checks the parameters and that the operator fits the gene type.
    pub fn validate<G: Gene>(&self) -> Result<(), String> {
        match self {
            Crossover::None => Ok(()),
            Crossover::Uniform(c) => c.validate(),
            Crossover::Sbx(c) => {
                if !G::REAL {
                    return Err(format!(
                        "Sbx: needs real (f64) genes, the problem has {} genes",
                        G::NAME
                    ));
                }
                c.validate()
            }
        }
    }

    /// Recombines `c1` and `c2` (copies of the parents) in place.
    pub fn apply<G: Gene>(
        &self,
        rng: &mut Rng,
        lower: &[G],
        upper: &[G],
        c1: &mut [G],
        c2: &mut [G],
    ) {
        match self {
            Crossover::None => {}
            Crossover::Uniform(c) => c.apply(rng, c1, c2),
            Crossover::Sbx(c) => {
                // `validate` guarantees real genes; other types are left unchanged.
                if let (Some(lo), Some(hi), Some(a), Some(b)) = (
                    G::as_real(lower),
                    G::as_real(upper),
                    G::as_real_mut(c1),
                    G::as_real_mut(c2),
                ) {
                    c.apply(rng, lo, hi, a, b);
                }
            }
        }
    }
}
