//! Mutation: one child changed in place.

use serde::{Deserialize, Serialize};

use super::{check_eta, check_prob};
use crate::moo::problem::{Gene, Space};
use crate::rng::{below, uniform01, Rng};

/// Calls `f` on each index of `0..n` picked independently with probability `p`, jumping
/// over the unpicked ones by geometric skips (one draw per picked index, not per index).
fn for_each_picked(rng: &mut Rng, n: usize, p: f64, mut f: impl FnMut(&mut Rng, usize)) {
    if p >= 1.0 {
        for i in 0..n {
            f(rng, i);
        }
        return;
    }
    if p <= 0.0 {
        return;
    }
    let log_q = libm::log1p(-p);
    let mut i = 0usize;
    loop {
        // 1 - u is in (0, 1], so the skip is finite and >= 0.
        let skip = libm::floor(libm::log(1.0 - uniform01(rng)) / log_q);
        if skip >= (n - i) as f64 {
            return;
        }
        i += skip as usize;
        f(rng, i);
        i += 1;
        if i >= n {
            return;
        }
    }
}

/// Insertion mutation (docs/MODEL.md, "Evolving the HLP"): with probability `prob` per child, one gene is taken out
/// and put back at another position; the genes between shift by one. The multiset of
/// genes is unchanged, so bounds that are the same for every variable stay satisfied.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InsertionMutation {
    /// Probability that a child is mutated.
    pub prob: f64,
}

impl InsertionMutation {
    /// Checks the probability.
    pub fn validate(&self) -> Result<(), String> {
        check_prob("InsertionMutation", "prob", self.prob)
    }

    /// Mutates `x` in place.
    pub fn apply<G: Gene>(&self, rng: &mut Rng, x: &mut [G]) {
        let n = x.len();
        if n < 2 || uniform01(rng) >= self.prob {
            return;
        }
        // `Space` holds at most u32::MAX variables.
        let from = below(rng, n as u32) as usize;
        let mut to = below(rng, n as u32 - 1) as usize;
        if to >= from {
            to += 1;
        }
        if from < to {
            x[from..=to].rotate_left(1);
        } else {
            x[to..=from].rotate_right(1);
        }
    }
}

/// Random resetting: with probability `prob` per child, each gene is redrawn uniformly
/// within its bounds with probability `var_prob` (`None`: `1 / n_var`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomResetting {
    /// Probability that a child is mutated.
    pub prob: f64,
    /// Per-gene probability; `None` means `1 / n_var`.
    pub var_prob: Option<f64>,
}

impl RandomResetting {
    /// Checks the probabilities.
    pub fn validate(&self) -> Result<(), String> {
        check_prob("RandomResetting", "prob", self.prob)?;
        if let Some(p) = self.var_prob {
            check_prob("RandomResetting", "var_prob", p)?;
        }
        Ok(())
    }

    /// Mutates `x` in place.
    pub fn apply<G: Gene>(&self, rng: &mut Rng, space: &Space<G>, x: &mut [G]) {
        if uniform01(rng) >= self.prob {
            return;
        }
        let p = self.var_prob.unwrap_or(1.0 / x.len() as f64);
        let (lo, hi) = (space.lower(), space.upper());
        for_each_picked(rng, x.len(), p, |rng, i| {
            x[i] = G::sample(rng, lo[i], hi[i])
        });
    }
}

/// Polynomial mutation for real variables, bounded form (Deb & Goyal 1996; the variant of
/// Deb's NSGA-II C code and pymoo): with probability `prob` per child, each variable is
/// perturbed with probability `var_prob` (`None`: `1 / n_var`).
///
/// ## References
/// - K. Deb, M. Goyal, "A combined genetic adaptive search (GeneAS) for engineering
///   design", Computer Science and Informatics 26(4), 1996.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolynomialMutation {
    /// Probability that a child is mutated (1 in NSGA-II).
    pub prob: f64,
    /// Distribution index (larger keeps the mutant closer to the original).
    pub eta: f64,
    /// Per-variable probability; `None` means `1 / n_var`.
    pub var_prob: Option<f64>,
}

impl PolynomialMutation {
    /// pymoo's and Deb's default for NSGA-II: `eta` 20, `var_prob` `1 / n_var`.
    pub fn default_nsga2() -> Self {
        PolynomialMutation {
            prob: 1.0,
            eta: 20.0,
            var_prob: None,
        }
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), String> {
        check_prob("PolynomialMutation", "prob", self.prob)?;
        if let Some(p) = self.var_prob {
            check_prob("PolynomialMutation", "var_prob", p)?;
        }
        check_eta("PolynomialMutation", self.eta)
    }

    /// Mutates `x` in place, within `[lower, upper]`.
    pub fn apply(&self, rng: &mut Rng, lower: &[f64], upper: &[f64], x: &mut [f64]) {
        if uniform01(rng) >= self.prob {
            return;
        }
        let p = self.var_prob.unwrap_or(1.0 / x.len() as f64);
        let eta = self.eta;
        let pow = 1.0 / (eta + 1.0);
        for_each_picked(rng, x.len(), p, |rng, i| {
            let (lo, hi) = (lower[i], upper[i]);
            if lo == hi {
                return;
            }
            let v = x[i];
            let d1 = (v - lo) / (hi - lo);
            let d2 = (hi - v) / (hi - lo);
            let u = uniform01(rng);
            let dq = if u <= 0.5 {
                let val = 2.0 * u + (1.0 - 2.0 * u) * libm::pow(1.0 - d1, eta + 1.0);
                libm::pow(val, pow) - 1.0
            } else {
                let val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * libm::pow(1.0 - d2, eta + 1.0);
                1.0 - libm::pow(val, pow)
            };
            x[i] = (v + dq * (hi - lo)).clamp(lo, hi);
        });
    }
}

/// One mutation of a configuration; a configuration applies a list of them in order.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Mutation {
    /// [`InsertionMutation`], for every gene type.
    Insertion(InsertionMutation),
    /// [`RandomResetting`], for every gene type.
    RandomResetting(RandomResetting),
    /// [`PolynomialMutation`], for real genes only.
    Polynomial(PolynomialMutation),
}

impl Mutation {
    /// Checks the parameters and that the operator fits the gene type.
    pub fn validate<G: Gene>(&self) -> Result<(), String> {
        match self {
            Mutation::Insertion(m) => m.validate(),
            Mutation::RandomResetting(m) => m.validate(),
            Mutation::Polynomial(m) => {
                if !G::REAL {
                    return Err(format!(
                        "PolynomialMutation: needs real (f64) genes, the problem has {} genes",
                        G::NAME
                    ));
                }
                m.validate()
            }
        }
    }

    /// Mutates `x` in place.
    pub fn apply<G: Gene>(&self, rng: &mut Rng, space: &Space<G>, x: &mut [G]) {
        match self {
            Mutation::Insertion(m) => m.apply(rng, x),
            Mutation::RandomResetting(m) => m.apply(rng, space, x),
            Mutation::Polynomial(m) => {
                // `validate` guarantees real genes; other types are left unchanged.
                if let (Some(lo), Some(hi), Some(v)) = (
                    G::as_real(space.lower()),
                    G::as_real(space.upper()),
                    G::as_real_mut(x),
                ) {
                    m.apply(rng, lo, hi, v);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::rng_from_seed;

    #[test]
    fn geometric_skips_pick_each_index_with_the_given_probability() {
        let mut rng = rng_from_seed(3);
        let n = 1000;
        let mut hits = vec![0u32; n];
        let trials = 2000;
        for _ in 0..trials {
            for_each_picked(&mut rng, n, 0.01, |_, i| hits[i] += 1);
        }
        let total: u32 = hits.iter().sum();
        let expected = 0.01 * (n * trials) as f64;
        assert!(
            (f64::from(total) - expected).abs() < 4.0 * expected.sqrt(),
            "{total} vs {expected}"
        );
        // Both ends are reachable, and p = 1 / p = 0 are exact.
        assert!(hits[0] > 0 && hits[n - 1] > 0);
        let mut all = 0;
        for_each_picked(&mut rng, 7, 1.0, |_, _| all += 1);
        assert_eq!(all, 7);
        for_each_picked(&mut rng, 7, 0.0, |_, _| unreachable!());
    }

    #[test]
    fn polynomial_mutation_and_sbx_stay_in_bounds() {
        use crate::moo::operators::Sbx;
        let mut rng = rng_from_seed(8);
        let (lo, hi) = (vec![-1.0, 0.0, 5.0], vec![1.0, 0.0, 6.0]);
        let pm = PolynomialMutation {
            prob: 1.0,
            eta: 20.0,
            var_prob: Some(1.0),
        };
        let sbx = Sbx {
            prob: 1.0,
            eta: 2.0,
            var_prob: 1.0,
        };
        for _ in 0..10_000 {
            let mut a = vec![-1.0, 0.0, 6.0];
            let mut b = vec![1.0, 0.0, 5.5];
            sbx.apply(&mut rng, &lo, &hi, &mut a, &mut b);
            pm.apply(&mut rng, &lo, &hi, &mut a);
            for v in [&a, &b] {
                assert!(
                    v.iter()
                        .zip(&lo)
                        .zip(&hi)
                        .all(|((x, l), h)| l <= x && x <= h),
                    "{v:?}"
                );
            }
        }
    }
}
