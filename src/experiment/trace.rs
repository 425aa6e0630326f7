//! Seeded reference games whose whole trajectory is hashed, for the native-versus-wasm
//! determinism check (docs/MODEL.md, "Determinism"): the same seed must give the same hash on every target.

use crate::game::{Game, Speeds, Start};
use crate::policy::{FuzzyController, Steer, LLP_RULES};
use crate::rng::{normal, rng_from_seed, uniform};

/// FNV-1a over 64-bit words.
#[derive(Clone, Copy, Debug)]
pub struct TraceHash(pub u64);

impl Default for TraceHash {
    fn default() -> Self {
        TraceHash(0xcbf2_9ce4_8422_2325)
    }
}

impl TraceHash {
    #[inline]
    pub fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    #[inline]
    pub fn f64(&mut self, x: f64) {
        self.word(x.to_bits());
    }
}

/// Play `games` seeded games (random starts among the test goals, both agents driven by
/// seeded 625-rule fuzzy controllers plus Gaussian exploration noise, every speed scenario
/// in turn) and hash every pose of every step, the outcomes and the step counts.
pub fn seeded_trajectory_hash(seed: u64, games: u32) -> u64 {
    let mut rng = rng_from_seed(seed);
    let w = |r: &mut crate::rng::Rng| {
        FuzzyController::of(std::array::from_fn::<_, LLP_RULES, _>(|_| {
            uniform(r, -1.0, 1.0)
        }))
    };
    let (inv, def) = (w(&mut rng), w(&mut rng));
    let mut h = TraceHash::default();
    for k in 0..games {
        let speeds = Speeds::ALL[(k % 3) as usize];
        let start = Start::random_with_test_goals(&mut rng);
        let mut g = Game::new(speeds, &start);
        let tg = start.true_goal;
        loop {
            let obs = g.observe(tg, tg);
            let ui = inv.steer(&obs.invader) + 0.3 * normal(&mut rng);
            let ud = def.steer(&obs.defender) + 0.3 * normal(&mut rng);
            let out = g.advance(ui, ud);
            for x in [
                g.invader.pos.x,
                g.invader.pos.y,
                g.invader.heading,
                g.defender.pos.x,
                g.defender.pos.y,
                g.defender.heading,
            ] {
                h.f64(x);
            }
            if let Some(o) = out {
                h.word(o as u64);
                h.word(g.steps as u64);
                break;
            }
        }
    }
    h.0
}
