//! The `feint bench` workload, shared by the native CLI and the browser benchmark so the
//! two measure the same thing: the full deception game (invader HLP + LLP, defender
//! belief + LLP) from the test start.

use crate::deception::lanes;
use crate::deception::{
    choose_fuzzy, goal_from_output, play_with, Case, DeceptionGame, InputSet, HLP_RULES,
};
use crate::fuzzy::Grid;
use crate::game::Speeds;
use crate::policy::{FuzzyController, Steer, LLP_RULES};
use crate::rng::{below, rng_from_seed, uniform};

/// Both LLPs as 625-rule controllers with fixed pseudo-random consequents (or the shipped
/// ones), and a pool of pseudo-random 2401-rule HLP chromosomes played in turn.
pub struct BenchWorkload {
    pub case: Case,
    pub input: InputSet,
    grid: Grid,
    pub chromosomes: Vec<Vec<u8>>,
}

/// What one run of the workload did.
pub struct BenchResult {
    pub steps: u64,
    pub games: u64,
    /// Folded objectives, so the work cannot be optimised away.
    pub checksum: f64,
}

impl Default for BenchWorkload {
    fn default() -> Self {
        Self::new()
    }
}

impl BenchWorkload {
    /// Pseudo-random LLPs (no files needed; identical natively and in the browser).
    pub fn new() -> Self {
        let mut r = rng_from_seed(2024);
        let mut w = || {
            FuzzyController::of(std::array::from_fn::<_, LLP_RULES, _>(|_| {
                uniform(&mut r, -0.8, 0.8)
            }))
        };
        let (invader_llp, defender_llp) = (w(), w());
        Self::with_llps(Case {
            speeds: Speeds::Equal,
            true_goal: 0,
            invader_llp,
            defender_llp,
            defender: crate::belief::Defender::default(),
        })
    }

    /// The workload over given LLPs (the shipped ones, for realistic game lengths).
    pub fn with_llps(case: Case) -> Self {
        let mut r = rng_from_seed(7);
        let chromosomes = (0..64)
            .map(|_| (0..HLP_RULES).map(|_| 1 + below(&mut r, 3) as u8).collect())
            .collect();
        BenchWorkload {
            case,
            input: InputSet::One,
            grid: InputSet::One.grid(),
            chromosomes,
        }
    }

    pub fn describe(&self) -> String {
        format!(
            "deception game: 2401-rule HLP (input {}) + 625-rule invader LLP, belief + 625-rule defender LLP, {} speeds, test start, true goal G{}",
            self.input.number(),
            self.case.speeds,
            self.case.true_goal + 1
        )
    }
}

/// Play whole games of the workload until at least `steps` game steps were taken.
pub fn bench_workload(w: &BenchWorkload, steps: u64) -> BenchResult {
    let mut done = 0;
    let mut games = 0;
    let mut checksum = 0.0;
    while done < steps {
        let genes = &w.chromosomes[(games % w.chromosomes.len() as u64) as usize];
        let r = play_with(&w.case, |g| choose_fuzzy(w.input, &w.grid, genes, g), false);
        done += r.steps as u64;
        games += 1;
        checksum += r.objectives[0] + r.terminal_distance;
    }
    BenchResult {
        steps: done,
        games,
        checksum,
    }
}

/// [`bench_workload`] on the optimiser's engine, [`crate::deception::lanes`]: the same
/// games (every chromosome in turn), [`lanes::LANES`] at a time, in whole rounds of the pool
/// until at least `steps` game steps were taken.
pub fn bench_workload_lanes(w: &BenchWorkload, steps: u64) -> BenchResult {
    bench_workload_build(w, steps, lanes::Build::best())
}

/// [`bench_workload_lanes`] on a given build of the lanes engine (`None`: one game at a
/// time through the same rounds).
pub fn bench_workload_build(
    w: &BenchWorkload,
    steps: u64,
    build: Option<lanes::Build>,
) -> BenchResult {
    let flat: Vec<u8> = w.chromosomes.concat();
    let rows = w.chromosomes.len();
    let mut r = BenchResult {
        steps: 0,
        games: 0,
        checksum: 0.0,
    };
    while r.steps < steps {
        let mut round = vec![0.0; rows];
        let mut next = crate::moo::in_order(rows);
        let mut done = |k: usize, s: lanes::GameSummary| {
            r.steps += s.steps as u64;
            r.games += 1;
            round[k] = s.objectives[0] + s.terminal_distance;
        };
        lanes::play_rows_with(
            build,
            lanes::Rows::new(&w.case, w.input, &w.grid, &flat, HLP_RULES),
            &mut next,
            &mut done,
        );
        // Summed in game order, as `bench_workload` sums.
        r.checksum += round.iter().sum::<f64>();
    }
    r
}

/// The multi-start workload (docs/MODEL.md, "Evolving over many starts"): every
/// chromosome of the workload from each of `n` `box` starts, through the deception
/// problem's own row evaluation with the robust objectives, as an evolve run over many
/// starts evaluates a generation.
pub struct MultiStart {
    problem: crate::deception::problem::DeceptionProblem,
    flat: Vec<u8>,
    /// Game steps and games of one round (every chromosome from every start).
    round: (u64, u64),
}

impl MultiStart {
    pub fn new(w: &BenchWorkload, n: u32) -> Self {
        use crate::deception::settings::Objectives;
        use crate::deception::starts::{StartDist, Stream};
        let starts: Vec<_> = (0..u64::from(n.max(1)))
            .map(|k| {
                StartDist::Box
                    .draw(Stream::Train, 1, k)
                    .start(w.case.true_goal)
            })
            .collect();
        let flat: Vec<u8> = w.chromosomes.concat();
        // The round's steps, counted once, untimed.
        let (mut steps, mut games) = (0, 0);
        let jobs = w.chromosomes.len() * starts.len();
        lanes::play_jobs_from(
            lanes::Rows::new(&w.case, w.input, &w.grid, &flat, HLP_RULES),
            &starts,
            &mut crate::moo::in_order(jobs),
            &mut |_, s| {
                steps += u64::from(s.steps);
                games += 1;
            },
        );
        let problem = crate::deception::problem::DeceptionProblem::with_starts(
            w.case.clone(),
            w.input,
            starts,
            Objectives::Robust,
        );
        MultiStart {
            problem,
            flat,
            round: (steps, games),
        }
    }

    /// The starts each chromosome plays.
    pub fn starts(&self) -> usize {
        self.problem.starts().len()
    }
}

/// Whole rounds of the multi-start workload until at least `steps` game steps were taken.
pub fn bench_workload_starts(m: &MultiStart, steps: u64) -> BenchResult {
    use crate::moo::Problem;
    let rows = m.flat.len() / HLP_RULES;
    let mut r = BenchResult {
        steps: 0,
        games: 0,
        checksum: 0.0,
    };
    while r.steps < steps {
        let mut round = vec![0.0; rows];
        m.problem.evaluate_rows(
            &m.flat,
            HLP_RULES,
            &mut crate::moo::in_order(rows),
            &mut |k, f| round[k] = f.iter().sum(),
        );
        r.checksum += round.iter().sum::<f64>();
        r.steps += m.round.0;
        r.games += m.round.1;
    }
    r
}

/// The costly parts of one game step, each timed alone by `feint bench` over inputs
/// recorded from the workload's own games: how the step's time divides, and whether the
/// parts alone already exceed a per-step budget.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// The 2401-rule HLP (`Grid::dot4` over `u8` genes), once per step.
    HlpDot4,
    /// A 625-rule LLP (`Grid::dot4` over `f64` consequents, then the steering clip),
    /// twice per step (invader and defender).
    LlpDot4,
    /// `libm::atan2`, three times per step (the line of sight and two bearings to goals).
    Atan2,
    /// `libm::sincos`, twice per step (one car each).
    Sincos,
}

impl Part {
    pub const ALL: [Part; 4] = [Part::HlpDot4, Part::LlpDot4, Part::Atan2, Part::Sincos];

    /// How many times one game step calls this part.
    pub fn calls_per_step(self) -> u32 {
        match self {
            Part::HlpDot4 => 1,
            Part::LlpDot4 => 2,
            Part::Atan2 => 3,
            Part::Sincos => 2,
        }
    }

    /// The key used in `feint bench --json`.
    pub fn key(self) -> &'static str {
        match self {
            Part::HlpDot4 => "hlp_dot4",
            Part::LlpDot4 => "llp_dot4",
            Part::Atan2 => "atan2",
            Part::Sincos => "sincos",
        }
    }
}

/// Every input the parts saw during some games of the workload, in step order.
pub struct StepInputs {
    /// (chromosome, HLP input) per step.
    hlp: Vec<(u32, [f64; 4])>,
    /// Invader and defender LLP inputs, two per step.
    llp: Vec<[f64; 4]>,
    /// `(dy, dx)` of the three bearings, three per step.
    atan2: Vec<(f64, f64)>,
    /// The two cars' headings, two per step.
    sincos: Vec<f64>,
}

impl StepInputs {
    /// Play games of `w` (its chromosomes in turn, as [`bench_workload`] does) until at
    /// least `steps` steps were recorded.
    pub fn record(w: &BenchWorkload, steps: usize) -> StepInputs {
        let mut r = StepInputs {
            hlp: Vec::with_capacity(steps),
            llp: Vec::with_capacity(2 * steps),
            atan2: Vec::with_capacity(3 * steps),
            sincos: Vec::with_capacity(2 * steps),
        };
        let mut game = 0usize;
        while r.hlp.len() < steps {
            let c = game % w.chromosomes.len();
            let genes = &w.chromosomes[c];
            let mut dg = DeceptionGame::new(&w.case);
            loop {
                let g = &dg.game;
                let x = w.input.features(g);
                let choice = goal_from_output(w.grid.dot4(genes, &x));
                let obs = g.observe(choice, dg.belief_goal);
                r.hlp.push((c as u32, x));
                r.llp.extend([obs.invader, obs.defender]);
                let (i, d) = (g.invader.pos, g.defender.pos);
                let (gi, gd) = (g.goals[choice], g.goals[dg.belief_goal]);
                r.atan2.extend([
                    (d.y - i.y, d.x - i.x),
                    (gi.y - i.y, gi.x - i.x),
                    (gd.y - d.y, gd.x - d.x),
                ]);
                r.sincos.extend([g.invader.heading, g.defender.heading]);
                if dg.step_goal(&w.case, choice).is_some() {
                    break;
                }
            }
            game += 1;
        }
        r
    }

    /// Steps recorded.
    pub fn steps(&self) -> usize {
        self.hlp.len()
    }

    /// Run `part` once over every recorded input: returns the number of calls and a
    /// checksum of the results (so the work cannot be optimised away). The calls are
    /// independent of each other, so this is the part's throughput, not its latency.
    pub fn run(&self, w: &BenchWorkload, part: Part) -> (u64, f64) {
        let mut acc = 0.0;
        let calls = match part {
            Part::HlpDot4 => {
                for (c, x) in &self.hlp {
                    acc += w.grid.dot4(&w.chromosomes[*c as usize], x);
                }
                self.hlp.len()
            }
            Part::LlpDot4 => {
                for (k, x) in self.llp.iter().enumerate() {
                    let llp = if k % 2 == 0 {
                        &w.case.invader_llp
                    } else {
                        &w.case.defender_llp
                    };
                    acc += llp.steer(x);
                }
                self.llp.len()
            }
            Part::Atan2 => {
                for &(y, x) in &self.atan2 {
                    acc += libm::atan2(y, x);
                }
                self.atan2.len()
            }
            Part::Sincos => {
                for &h in &self.sincos {
                    let (s, c) = libm::sincos(h);
                    acc += s + c;
                }
                self.sincos.len()
            }
        };
        (calls as u64, acc)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recorded_parts_are_the_calls_of_the_steps() {
        let w = BenchWorkload::new();
        let inputs = StepInputs::record(&w, 500);
        let steps = inputs.steps();
        assert!(steps >= 500);
        for part in Part::ALL {
            let (calls, checksum) = inputs.run(&w, part);
            assert_eq!(
                calls,
                steps as u64 * part.calls_per_step() as u64,
                "{part:?}"
            );
            assert!(checksum.is_finite(), "{part:?}");
        }
        // The first step's recorded inputs are the test start's.
        let dg = DeceptionGame::new(&w.case);
        let g = &dg.game;
        assert_eq!(inputs.hlp[0], (0, w.input.features(g)));
        let choice = goal_from_output(w.grid.dot4(&w.chromosomes[0], &inputs.hlp[0].1));
        let obs = g.observe(choice, dg.belief_goal);
        assert_eq!(inputs.llp[..2], [obs.invader, obs.defender]);
        assert_eq!(inputs.sincos[..2], [g.invader.heading, g.defender.heading]);
        let gi = g.goals[choice];
        assert_eq!(
            inputs.atan2[1],
            (gi.y - g.invader.pos.y, gi.x - g.invader.pos.x)
        );
    }
}
