//! Fuzzy actor–critic learning (FACL) of both agents' lower-level policies (docs/MODEL.md, "Lower-level policies").
//!
//! A [`Trainer`] owns both agents' actor and critic consequents over the 625-rule LLP
//! partition and learns from one game per [`Trainer::run_epoch`] call. Loops, progress
//! bars and files live outside (the CLI, the browser worker).
//!
//! Per step, for each agent (eq. 2–10):
//! `u = Σ Φ w`, `u' = clip(u + N(0, σ))`, `δ = r + γ V(s') − V(s)` (`V(s') = 0` at a
//! terminal state), critic `z_l += α δ Φ_l(s)`, actor `w_l += β δ ((u' − u)/σ) Φ_l(s)`.
//!
//! Choices where the paper is silent (docs/MODEL.md, "Lower-level policies"):
//! - A timeout is a truncation, not a terminal state: `V(s')` is bootstrapped there
//!   (the Gymnasium convention).
//! - Both agents' updates use `δ` computed with the critic before this step's update,
//!   and the actor update uses the clipped executed action `u'`.
//! - The learning rates of epoch `e` (0-based) are `rate0 · 0.1^(e / epochs)`, which is
//!   the per-epoch factor `10^(log10(0.1)/epochs)` applied `e` times, so the rate
//!   after the last epoch is exactly 10 % of the start.
//!
//! The trained consequents of both agents are saved and loaded as the versioned
//! `feint-llp` format of [`file`] (docs/FORMATS.md).

pub mod file;

use serde::{Deserialize, Serialize};

use crate::fuzzy::{Firing, Grid};
use crate::game::{clip_steer, Action, Game, Outcome, RewardWeights, Speeds, Start};
use crate::policy::{llp_grid, FuzzyController, LLP_RULES};
use crate::rng::{normal, rng_from_seed, Rng};

/// FACL hyper-parameters; [`FaclConfig::paper`] is the paper's (docs/MODEL.md,
/// "Lower-level policies").
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaclConfig {
    /// Discount factor γ.
    pub gamma: f64,
    /// Critic learning rate α at the first epoch.
    pub alpha: f64,
    /// Actor learning rate β at the first epoch.
    pub beta: f64,
    /// Exploration noise σ (rad).
    pub sigma: f64,
    /// Number of epochs (games) the rates decay over.
    pub epochs: u32,
    /// Reward weights of eq. 12.
    pub weights: RewardWeights,
}

impl FaclConfig {
    /// The paper's settings (section 5.1 and eq. 12): γ 0.9, α 0.1, β 0.05, σ 1 rad,
    /// 20,000 epochs, W_I 0.65, W_D 0.50.
    pub fn paper() -> Self {
        FaclConfig {
            gamma: 0.9,
            alpha: 0.1,
            beta: 0.05,
            sigma: 1.0,
            epochs: 20_000,
            weights: RewardWeights::PAPER,
        }
    }

    /// Checks every field; the message names the field and what must hold.
    pub fn validate(&self) -> Result<(), String> {
        let unit = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 && v < 1.0 {
                Ok(())
            } else {
                Err(format!("FaclConfig: {name} must be in (0, 1), got {v}"))
            }
        };
        unit("gamma", self.gamma)?;
        unit("alpha", self.alpha)?;
        unit("beta", self.beta)?;
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return Err(format!("FaclConfig: sigma must be > 0, got {}", self.sigma));
        }
        if self.epochs == 0 {
            return Err("FaclConfig: epochs must be >= 1".into());
        }
        for (name, w) in [("W_I", self.weights.wi), ("W_D", self.weights.wd)] {
            if !(w.is_finite() && (0.0..=1.0).contains(&w)) {
                return Err(format!("FaclConfig: {name} must be in [0, 1], got {w}"));
            }
        }
        Ok(())
    }

    /// The factor applied to both rates at epoch `e` (0-based): `0.1^(e / epochs)`.
    pub fn decay(&self, epoch: u32) -> f64 {
        libm::pow(0.1, epoch as f64 / self.epochs as f64)
    }
}

/// One agent's actor and critic consequents.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActorCritic {
    pub actor: Vec<f64>,
    pub critic: Vec<f64>,
}

impl ActorCritic {
    /// Both start at zero (docs/MODEL.md, "Lower-level policies").
    pub fn zeros() -> Self {
        ActorCritic {
            actor: vec![0.0; LLP_RULES],
            critic: vec![0.0; LLP_RULES],
        }
    }

    /// The deterministic steering controller (the actor, no exploration).
    pub fn controller(&self) -> FuzzyController {
        FuzzyController {
            grid: llp_grid(),
            weights: self.actor.clone(),
        }
    }

    /// One FACL update for a transition `s -> s'` (eq. 4, 8, 9); returns δ.
    ///
    /// `u` is the actor output at `s`, `u_exec` the clipped executed action, `v_next` is
    /// `V(s')` (0 at a terminal state).
    #[inline]
    pub fn update(
        &mut self,
        fs: &Firing,
        u: f64,
        u_exec: f64,
        reward: f64,
        v_next: f64,
        c: &FaclConfig,
        rate: f64,
    ) -> f64 {
        let v = fs.dot(&self.critic);
        let delta = reward + c.gamma * v_next - v;
        fs.add_scaled(&mut self.critic, c.alpha * rate * delta);
        fs.add_scaled(
            &mut self.actor,
            c.beta * rate * delta * ((u_exec - u) / c.sigma),
        );
        delta
    }
}

/// What one epoch did.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpochReport {
    pub epoch: u32,
    pub outcome: Outcome,
    pub steps: u32,
}

/// Both agents learning at once in one speed scenario.
#[derive(Clone, Debug)]
pub struct Trainer {
    pub config: FaclConfig,
    pub speeds: Speeds,
    pub seed: u64,
    pub invader: ActorCritic,
    pub defender: ActorCritic,
    /// Epochs run so far.
    pub epoch: u32,
    grid: Grid,
    rng: Rng,
    game: Game,
}

impl Trainer {
    /// A trainer from zero consequents.
    pub fn new(config: FaclConfig, speeds: Speeds, seed: u64) -> Result<Self, String> {
        config.validate()?;
        let mut rng = rng_from_seed(seed);
        let start = Start::random(&mut rng);
        Ok(Trainer {
            config,
            speeds,
            seed,
            invader: ActorCritic::zeros(),
            defender: ActorCritic::zeros(),
            epoch: 0,
            grid: llp_grid(),
            rng,
            game: Game::new(speeds, &start),
        })
    }

    pub fn is_done(&self) -> bool {
        self.epoch >= self.config.epochs
    }

    /// One training game from a random start with a random goal (docs/MODEL.md, "Lower-level policies").
    pub fn run_epoch(&mut self) -> EpochReport {
        let c = self.config;
        let rate = c.decay(self.epoch);
        let start = Start::random(&mut self.rng);
        self.game.reset(&start, 0, 0);
        self.game.weights = c.weights;
        let obs = self.game.observe(0, 0);
        let mut fi = self.grid.fire(&obs.invader);
        let mut fd = self.grid.fire(&obs.defender);
        let outcome = loop {
            let ui = fi.dot(&self.invader.actor);
            let ud = fd.dot(&self.defender.actor);
            let ui_exec = clip_steer(ui + c.sigma * normal(&mut self.rng));
            let ud_exec = clip_steer(ud + c.sigma * normal(&mut self.rng));
            let st = self.game.step(Action {
                invader_steer: ui_exec,
                defender_steer: ud_exec,
                invader_goal: 0,
                defender_goal: 0,
            });
            let fi2 = self.grid.fire(&st.obs.invader);
            let fd2 = self.grid.fire(&st.obs.defender);
            let (vi2, vd2) = if st.terminated {
                (0.0, 0.0)
            } else {
                (
                    fi2.dot(&self.invader.critic),
                    fd2.dot(&self.defender.critic),
                )
            };
            self.invader
                .update(&fi, ui, ui_exec, st.reward_invader, vi2, &c, rate);
            self.defender
                .update(&fd, ud, ud_exec, st.reward_defender, vd2, &c, rate);
            if let Some(o) = st.outcome {
                break o;
            }
            fi = fi2;
            fd = fd2;
        };
        let r = EpochReport {
            epoch: self.epoch,
            outcome,
            steps: self.game.steps,
        };
        self.epoch += 1;
        r
    }

    /// The trained pair as a rule-base file.
    pub fn to_file(&self) -> file::RuleBaseFile {
        file::RuleBaseFile::new(
            self.speeds,
            self.seed,
            self.epoch,
            self.config,
            self.invader.clone(),
            self.defender.clone(),
        )
    }
}

/// Train a whole scenario (for tests and the sweep); `on_epoch` sees every report.
pub fn train(
    config: FaclConfig,
    speeds: Speeds,
    seed: u64,
    mut on_epoch: impl FnMut(&EpochReport),
) -> Result<Trainer, String> {
    let mut t = Trainer::new(config, speeds, seed)?;
    while !t.is_done() {
        let r = t.run_epoch();
        on_epoch(&r);
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decay_ends_at_ten_percent() {
        let c = FaclConfig::paper();
        assert_eq!(c.decay(0), 1.0);
        assert!((c.decay(c.epochs) - 0.1).abs() < 1e-15);
        // The per-epoch factor is 10^(log10(0.1)/epochs).
        let f = libm::pow(10.0, libm::log10(0.1) / c.epochs as f64);
        assert!((c.decay(1) - f).abs() < 1e-15);
        let mut r = 1.0;
        for _ in 0..c.epochs {
            r *= f;
        }
        assert!((r - 0.1).abs() < 1e-9);
    }

    #[test]
    fn update_by_hand() {
        // One input on [0, 4], 5 triangles: x = 1.25 fires rule 1 (0.75) and rule 2 (0.25).
        let g = Grid::uniform(&[(0.0, 4.0)], 5).expect("grid");
        let f = g.fire(&[1.25]);
        let c = FaclConfig {
            gamma: 0.9,
            alpha: 0.1,
            beta: 0.05,
            sigma: 1.0,
            ..FaclConfig::paper()
        };
        let mut ac = ActorCritic {
            actor: vec![0.0, 0.4, 0.8, 0.0, 0.0],
            critic: vec![0.0, 1.0, 2.0, 0.0, 0.0],
        };
        // V(s) = 0.75*1 + 0.25*2 = 1.25; u = 0.75*0.4 + 0.25*0.8 = 0.5.
        let u = f.dot(&ac.actor);
        assert!((u - 0.5).abs() < 1e-12);
        // r = 0.3, V(s') = 2: δ = 0.3 + 0.9*2 - 1.25 = 0.85.
        let delta = ac.update(&f, u, 0.7, 0.3, 2.0, &c, 1.0);
        assert!((delta - 0.85).abs() < 1e-12);
        // Critic: z_l += 0.1 * 0.85 * Φ_l.
        assert!((ac.critic[1] - (1.0 + 0.1 * 0.85 * 0.75)).abs() < 1e-12);
        assert!((ac.critic[2] - (2.0 + 0.1 * 0.85 * 0.25)).abs() < 1e-12);
        // Actor: w_l += 0.05 * 0.85 * ((0.7 - 0.5)/1) * Φ_l.
        assert!((ac.actor[1] - (0.4 + 0.05 * 0.85 * 0.2 * 0.75)).abs() < 1e-12);
        assert!((ac.actor[2] - (0.8 + 0.05 * 0.85 * 0.2 * 0.25)).abs() < 1e-12);
        assert_eq!(ac.actor[0], 0.0);
        // A decayed rate scales both steps.
        let mut ac2 = ActorCritic {
            actor: vec![0.0; 5],
            critic: vec![0.0; 5],
        };
        ac2.update(&f, 0.0, 1.0, 1.0, 0.0, &c, 0.5);
        assert!((ac2.critic[1] - 0.1 * 0.5 * 1.0 * 0.75).abs() < 1e-12);
        assert!((ac2.actor[1] - 0.05 * 0.5 * 1.0 * 1.0 * 0.75).abs() < 1e-12);
    }

    #[test]
    fn same_seed_same_rule_base() {
        let c = FaclConfig {
            epochs: 60,
            ..FaclConfig::paper()
        };
        let a = train(c, Speeds::Equal, 5, |_| {}).expect("train");
        let b = train(c, Speeds::Equal, 5, |_| {}).expect("train");
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a.invader.actor), bits(&b.invader.actor));
        assert_eq!(bits(&a.defender.critic), bits(&b.defender.critic));
        let d = train(c, Speeds::Equal, 6, |_| {}).expect("train");
        assert_ne!(bits(&a.invader.actor), bits(&d.invader.actor));
    }

    #[test]
    fn config_validation_names_the_field() {
        let c = FaclConfig {
            gamma: 1.5,
            ..FaclConfig::paper()
        };
        assert!(c.validate().unwrap_err().contains("gamma"));
        let c = FaclConfig {
            epochs: 0,
            ..FaclConfig::paper()
        };
        assert!(c.validate().unwrap_err().contains("epochs"));
    }
}
