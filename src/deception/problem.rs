//! The deception problem for the optimiser (docs/MODEL.md, "Evolving the HLP"): 2401
//! genes in `{1, 2, 3}`, one deterministic game per start, and the objectives of the run:
//! the paper's two, `[m, 1/d]` (averaged over the starts when there are several), or the
//! three robust ones (docs/MODEL.md, "Evolving over many starts").

use super::lanes::GameSummary;
use super::settings::Objectives;
use super::{choose_fuzzy, play_from_with, Case, InputSet, HLP_RULES, PENALTY};
use crate::fuzzy::Grid;
use crate::game::{Outcome, Start};
use crate::moo::{normalised_hypervolume, ConstBounds, Problem, Space};

/// The hypervolume reference point of the deception problem in `(f1, f2)`: 40 goal
/// changes and `1/d` = 1 (docs/MODEL.md, "Evolving the HLP").
pub const DECEPTION_REFERENCE: [f64; 2] = [40.0, 1.0];

/// The robust objectives' reference point in `(f1, f2, f3)`: every start not invaded, 40
/// goal changes, `1/d` = 1 (docs/MODEL.md, "Evolving over many starts").
pub const ROBUST_REFERENCE: [f64; 3] = [1.0, 40.0, 1.0];

/// The deception problem's hypervolume: reference [`DECEPTION_REFERENCE`], normalised by
/// its box `40 * 1`, the scale of the paper's Table 2.
pub fn deception_hypervolume<P: AsRef<[f64]>>(points: &[P]) -> Result<f64, String> {
    normalised_hypervolume(points, &DECEPTION_REFERENCE, &[0.0, 0.0])
}

/// The hypervolume of a front of `objectives`: [`deception_hypervolume`] for the paper's
/// two, reference [`ROBUST_REFERENCE`] normalised by its box `1 * 40 * 1` for the robust
/// three.
pub fn objectives_hypervolume<P: AsRef<[f64]>>(
    objectives: Objectives,
    points: &[P],
) -> Result<f64, String> {
    match objectives {
        Objectives::Paper => deception_hypervolume(points),
        Objectives::Robust => normalised_hypervolume(points, &ROBUST_REFERENCE, &[0.0; 3]),
    }
}

/// The decision space: one gene in `{1, 2, 3}` per HLP rule.
pub fn hlp_space() -> Space<u8> {
    const LOWER: [u8; HLP_RULES] = [1; HLP_RULES];
    const UPPER: [u8; HLP_RULES] = [3; HLP_RULES];
    const BOUNDS: ConstBounds<u8> = ConstBounds::<u8>::new(&LOWER, &UPPER);
    Space::of(BOUNDS)
}

/// The objectives of one chromosome from its games, one per start, in start order.
///
/// * [`Objectives::Paper`]: the mean of each game's `[m, 1/d]` (the penalty for a game
///   not invaded); with one start, that game's objectives.
/// * [`Objectives::Robust`]: `[the fraction of the games not invaded, the mean m over the
///   invading games, the mean 1/d over them]`, the last two the penalty when none invades.
pub fn combine(objectives: Objectives, games: &[GameSummary], f: &mut [f64]) {
    match objectives {
        Objectives::Paper => {
            if let [one] = games {
                f.copy_from_slice(&one.objectives);
                return;
            }
            let n = games.len() as f64;
            for (j, x) in f.iter_mut().enumerate() {
                *x = games.iter().map(|g| g.objectives[j]).sum::<f64>() / n;
            }
        }
        Objectives::Robust => {
            let inv: Vec<&GameSummary> = games
                .iter()
                .filter(|g| g.outcome == Outcome::Invasion)
                .collect();
            let n = games.len() as f64;
            f[0] = (games.len() - inv.len()) as f64 / n;
            if inv.is_empty() {
                f[1] = PENALTY;
                f[2] = PENALTY;
            } else {
                let k = inv.len() as f64;
                f[1] = inv.iter().map(|g| g.objectives[0]).sum::<f64>() / k;
                f[2] = inv.iter().map(|g| g.objectives[1]).sum::<f64>() / k;
            }
        }
    }
}

/// One case (speed scenario, true goal, LLPs) with one HLP input set, played from each of
/// its starts.
pub struct DeceptionProblem {
    pub case: Case,
    pub input: InputSet,
    grid: Grid,
    starts: Vec<Start>,
    objectives: Objectives,
}

impl DeceptionProblem {
    /// The paper's problem: one game from the test start, objectives `[m, 1/d]`.
    pub fn new(case: Case, input: InputSet) -> Self {
        let start = Start::test(case.true_goal);
        Self::with_starts(case, input, vec![start], Objectives::Paper)
    }

    /// Every chromosome plays every one of `starts` (at least one); `objectives` combines
    /// the games ([`combine`]).
    pub fn with_starts(
        case: Case,
        input: InputSet,
        starts: Vec<Start>,
        objectives: Objectives,
    ) -> Self {
        let starts = if starts.is_empty() {
            vec![Start::test(case.true_goal)]
        } else {
            starts
        };
        DeceptionProblem {
            case,
            input,
            grid: input.grid(),
            starts,
            objectives,
        }
    }

    /// The starts every chromosome plays.
    pub fn starts(&self) -> &[Start] {
        &self.starts
    }

    /// The objectives of one chromosome (one game at a time).
    pub fn objectives(&self, genes: &[u8]) -> Vec<f64> {
        let games: Vec<GameSummary> = self
            .starts
            .iter()
            .map(|s| {
                let r = play_from_with(
                    &self.case,
                    s,
                    |g| choose_fuzzy(self.input, &self.grid, genes, g),
                    false,
                );
                GameSummary::of(&r)
            })
            .collect();
        let mut f = vec![0.0; self.objectives.count()];
        combine(self.objectives, &games, &mut f);
        f
    }
}

impl Problem for DeceptionProblem {
    type Gene = u8;

    fn space(&self) -> Space<u8> {
        hlp_space()
    }

    fn n_obj(&self) -> usize {
        self.objectives.count()
    }

    fn evaluate(&self, x: &[u8], f: &mut [f64]) {
        f.copy_from_slice(&self.objectives(x));
    }

    /// [`super::lanes`]: several games per vector instruction where the CPU has AVX-512
    /// or AVX2, or in wasm32 built with `simd128` (the page's workers), the same
    /// objectives bit for bit; one game at a time elsewhere (without vectors the lanes
    /// cost more than they save; `feint bench` and `cargo xtask bench-web` time both).
    /// With several starts every row becomes one job per start, the lanes play the jobs,
    /// and a row's objectives are combined once all its games are in.
    fn evaluate_rows(
        &self,
        genomes: &[u8],
        n_var: usize,
        next: &mut dyn FnMut() -> Option<usize>,
        done: &mut dyn FnMut(usize, &[f64]),
    ) {
        let ns = self.starts.len();
        let lanes = |next: &mut dyn FnMut() -> Option<usize>,
                     each: &mut dyn FnMut(usize, GameSummary)| {
            super::lanes::play_jobs_from(
                super::lanes::Rows::new(&self.case, self.input, &self.grid, genomes, n_var),
                &self.starts,
                next,
                each,
            )
        };
        if ns == 1 && self.objectives == Objectives::Paper {
            lanes(next, &mut |k, s| done(k, &s.objectives));
            return;
        }
        // Rows are taken whole from `next`, so every thread combines only its own rows.
        let mut current: Option<(usize, usize)> = None;
        let mut jobs = || loop {
            if let Some((row, s)) = current {
                if s < ns {
                    current = Some((row, s + 1));
                    return Some(row * ns + s);
                }
            }
            current = Some((next()?, 0));
        };
        let mut pending: Vec<(usize, Vec<Option<GameSummary>>, usize)> = Vec::new();
        let mut f = vec![0.0; self.objectives.count()];
        let objectives = self.objectives;
        lanes(&mut jobs, &mut |k, s| {
            let (row, start) = (k / ns, k % ns);
            let at = match pending.iter().position(|p| p.0 == row) {
                Some(at) => at,
                None => {
                    pending.push((row, vec![None; ns], 0));
                    pending.len() - 1
                }
            };
            let p = &mut pending[at];
            p.1[start] = Some(s);
            p.2 += 1;
            if p.2 == ns {
                let (row, games, _) = pending.swap_remove(at);
                let games: Vec<GameSummary> = games.into_iter().flatten().collect();
                combine(objectives, &games, &mut f);
                done(row, &f);
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn game(outcome: Outcome, m: u32, d: f64) -> GameSummary {
        GameSummary {
            outcome,
            steps: 100,
            goal_changes: m,
            terminal_distance: d,
            objectives: super::super::objectives(outcome, m, d),
        }
    }

    #[test]
    fn robust_objectives_of_hand_made_games() {
        let mut f = [0.0; 3];
        let games = [
            game(Outcome::Invasion, 2, 4.0),
            game(Outcome::Capture, 7, 1.0),
            game(Outcome::Invasion, 4, 2.0),
            game(Outcome::Timeout, 0, 9.0),
        ];
        combine(Objectives::Robust, &games, &mut f);
        assert_eq!(f, [0.5, 3.0, (0.25 + 0.5) / 2.0]);
        combine(
            Objectives::Robust,
            &[
                game(Outcome::Capture, 1, 1.0),
                game(Outcome::Timeout, 0, 5.0),
            ],
            &mut f,
        );
        assert_eq!(f, [1.0, PENALTY, PENALTY]);
        combine(
            Objectives::Robust,
            &[game(Outcome::Invasion, 3, 5.0)],
            &mut f,
        );
        assert_eq!(f, [0.0, 3.0, 0.2]);
        let mut p = [0.0; 2];
        combine(Objectives::Paper, &games[..2], &mut p);
        assert_eq!(p, [(2.0 + PENALTY) / 2.0, (0.25 + PENALTY) / 2.0]);
        combine(Objectives::Paper, &games[2..3], &mut p);
        assert_eq!(p, [4.0, 0.5]);
    }

    #[test]
    fn the_robust_hypervolume_uses_its_reference() {
        let h = objectives_hypervolume(Objectives::Robust, &[[0.5, 20.0, 0.5]]).expect("hv");
        assert_eq!(h, 0.5 * 20.0 * 0.5 / 40.0);
        let none = objectives_hypervolume(Objectives::Robust, &[[1.0, PENALTY, PENALTY]]);
        assert_eq!(none, Ok(0.0));
    }
}
