//! The deception game for [`LANES`] games at once: the optimiser's evaluation engine.
//!
//! One game step (HLP, belief, observation, two LLPs, two moves, the terminal rules) is a
//! few hundred floating-point operations that depend on each other, so one game leaves
//! most of a core's vector units idle. Here `LANES` games from the test start advance in
//! step, their state held lane by lane (structure of arrays), so each operation of the
//! step runs on all lanes in one loop the compiler vectorises (AVX-512 or AVX2 when the
//! CPU has them, chosen at run time; in wasm32, `simd128`, which the module is built
//! with: [`simd128`]). Elsewhere the optimiser plays one game at a time: without vectors
//! the lane bookkeeping costs more than it saves (`feint bench` times every build). A lane whose game ends is refilled with the next chromosome, so the
//! lanes stay busy.
//!
//! This is a second implementation of [`DeceptionGame::step_goal`] with the HLP's choice
//! in front, and it must stay the same game: it calls the same arithmetic
//! (`Grid::dot4_lanes` runs `dot4`'s sum in the same order, [`car_step`], [`terminal_rule`], the belief's
//! `update_distances`, [`math`] is libm bit for bit), and the tests check every
//! game's outcome, step count, goal changes and objectives against [`super::play`] bit
//! for bit, for random and shipped chromosomes in every case. The scalar game stays the
//! reference (the page, `feint play`, recorded trajectories); this one only ever returns
//! what `play` would.

pub mod math;
mod simd128;

use std::f64::consts::PI;

use super::{goal_from_output, objectives, Case, DeceptionGame, InputSet};
use crate::belief::{DistanceDecrease, Model};
use crate::fuzzy::Grid;
use crate::game::Start;
use crate::game::{car_step, clip_steer, terminal_rule, wrap_angle_select, Outcome, Point};
use crate::moo::in_order;

/// Games stepped together.
pub const LANES: usize = 8;

/// The test start's goals, the most the lanes keep (three in every case of the paper).
const NG: usize = 3;

/// What one game ended with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GameSummary {
    pub outcome: Outcome,
    pub steps: u32,
    pub goal_changes: u32,
    pub terminal_distance: f64,
    pub objectives: [f64; 2],
}

/// The game start every lane is (re)filled with.
struct Template {
    inv: (f64, f64, f64),
    def: (f64, f64, f64),
    belief: DistanceDecrease,
    belief_goal: usize,
    d_id: f64,
    d_goal: [f64; NG],
}

/// `L` games, lane by lane.
struct Lanes<const L: usize> {
    ix: [f64; L],
    iy: [f64; L],
    ih: [f64; L],
    dx: [f64; L],
    dy: [f64; L],
    dh: [f64; L],
    /// The distances measured by the last move: invader–defender, invader–goal `j`.
    d_id: [f64; L],
    d_goal: [[f64; L]; NG],
    belief: [DistanceDecrease; L],
    belief_goal: [usize; L],
    /// The previous step's goal; `usize::MAX` before the first step.
    last_goal: [usize; L],
    changes: [u32; L],
    steps: [u32; L],
    /// The chromosome each lane plays; `usize::MAX` when the lane has none left.
    job: [usize; L],
}

impl<const L: usize> Lanes<L> {
    fn fill(&mut self, l: usize, t: &Template, job: usize) {
        (self.ix[l], self.iy[l], self.ih[l]) = t.inv;
        (self.dx[l], self.dy[l], self.dh[l]) = t.def;
        self.d_id[l] = t.d_id;
        for j in 0..NG {
            self.d_goal[j][l] = t.d_goal[j];
        }
        self.belief[l] = t.belief;
        self.belief_goal[l] = t.belief_goal;
        self.last_goal[l] = usize::MAX;
        self.changes[l] = 0;
        self.steps[l] = 0;
        self.job[l] = job;
    }
}

/// The chromosomes the engine plays, and where: row `k` of `genomes`, `n_var` genes
/// each, is an HLP of input set `input` over `grid` (`input.grid()`), played in `case`.
#[derive(Clone, Copy)]
pub struct Rows<'a> {
    pub case: &'a Case,
    pub input: InputSet,
    pub grid: &'a Grid,
    pub genomes: &'a [u8],
    pub n_var: usize,
}

impl<'a> Rows<'a> {
    pub fn new(
        case: &'a Case,
        input: InputSet,
        grid: &'a Grid,
        genomes: &'a [u8],
        n_var: usize,
    ) -> Self {
        Rows {
            case,
            input,
            grid,
            genomes,
            n_var,
        }
    }

    /// How many chromosomes `genomes` holds.
    pub fn count(&self) -> usize {
        self.genomes.len().checked_div(self.n_var).unwrap_or(0)
    }
}

/// Play the game of every chromosome of `rows` from the test start of its case, and pass
/// each summary to `done(k, summary)`. The same summaries as [`super::play`], bit for bit.
pub fn play_rows(rows: Rows, done: &mut dyn FnMut(usize, GameSummary)) {
    play_rows_from(rows, &mut in_order(rows.count()), done)
}

/// [`play_rows`] for the rows `next()` hands out, until it returns `None`: a lane that
/// finishes a game asks for the next row, so threads sharing one `next` share the work to
/// the end. It runs the best build this CPU has ([`Build::best`]), or one game at a time
/// where there is none: without wide vectors, holding eight games lane by lane costs more
/// than it saves (`feint bench`'s "lanes builds" line times every build).
pub fn play_rows_from(
    rows: Rows,
    next: &mut dyn FnMut() -> Option<usize>,
    done: &mut dyn FnMut(usize, GameSummary),
) {
    play_rows_with(Build::best(), rows, next, done);
}

/// The builds of the lanes engine: one per instruction set it is compiled for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Build {
    /// AVX-512 (F, DQ, VL): 8 lanes in one register.
    Avx512,
    /// AVX2: 8 lanes in two registers.
    Avx2,
    /// WebAssembly's 128-bit SIMD (`simd128`, [`simd128`]): 8 lanes in four registers.
    Simd128,
    /// No target features (SSE2 on x86-64; every other target).
    Plain,
}

impl Build {
    pub fn name(self) -> &'static str {
        match self {
            Build::Avx512 => "avx512",
            Build::Avx2 => "avx2",
            Build::Simd128 => "simd128",
            Build::Plain => "plain",
        }
    }

    /// Whether this CPU can run the build.
    pub fn available(self) -> bool {
        match self {
            #[cfg(target_arch = "x86_64")]
            Build::Avx512 => {
                std::is_x86_feature_detected!("avx512f")
                    && std::is_x86_feature_detected!("avx512dq")
                    && std::is_x86_feature_detected!("avx512vl")
            }
            #[cfg(target_arch = "x86_64")]
            Build::Avx2 => std::is_x86_feature_detected!("avx2"),
            #[cfg(not(target_arch = "x86_64"))]
            Build::Avx512 | Build::Avx2 => false,
            Build::Simd128 => simd128::AVAILABLE,
            Build::Plain => true,
        }
    }

    /// The builds this CPU can run, fastest first.
    pub fn all_available() -> Vec<Build> {
        [Build::Avx512, Build::Avx2, Build::Simd128, Build::Plain]
            .into_iter()
            .filter(|b| b.available())
            .collect()
    }

    /// The vector build the optimiser uses here, if any.
    pub fn best() -> Option<Build> {
        [Build::Avx512, Build::Avx2, Build::Simd128]
            .into_iter()
            .find(|b| b.available())
    }
}

/// Which build [`play_rows`] uses on this machine: "avx512", "avx2", "simd128" (wasm32),
/// or "baseline" (no vector build: one game at a time).
pub fn vector_isa() -> &'static str {
    Build::best().map_or("baseline", Build::name)
}

/// [`play_rows_from`] with a given build, or one game at a time (`None`). A build this CPU
/// cannot run ([`Build::available`]) plays one game at a time too; every choice gives the
/// same summaries.
pub fn play_rows_with(
    build: Option<Build>,
    rows: Rows,
    next: &mut dyn FnMut() -> Option<usize>,
    done: &mut dyn FnMut(usize, GameSummary),
) {
    let start = [Start::test(rows.case.true_goal)];
    play_jobs_with(build, rows, &start, next, done);
}

/// The games of every chromosome from each of several starts (docs/MODEL.md, "Starts"):
/// job `k` is row `k / starts.len()` of `rows` played from start `k % starts.len()`,
/// `next()` hands out jobs and `done(k, summary)` gets each game. The same summaries as
/// [`super::play_from`], bit for bit, with the best build this CPU has ([`Build::best`]).
pub fn play_jobs_from(
    rows: Rows,
    starts: &[Start],
    next: &mut dyn FnMut() -> Option<usize>,
    done: &mut dyn FnMut(usize, GameSummary),
) {
    play_jobs_with(Build::best(), rows, starts, next, done);
}

/// [`play_jobs_from`] with a given build, or one game at a time (`None`), as
/// [`play_rows_with`].
///
/// The crate's one `unsafe`: calling the vector-instruction builds, after checking that
/// the CPU has those instructions (the only thing that call requires).
#[allow(unsafe_code)]
pub fn play_jobs_with(
    build: Option<Build>,
    rows: Rows,
    starts: &[Start],
    next: &mut dyn FnMut() -> Option<usize>,
    done: &mut dyn FnMut(usize, GameSummary),
) {
    let (case, n_var) = (rows.case, rows.n_var);
    if n_var == 0 || rows.genomes.len() < n_var || starts.is_empty() {
        return;
    }
    let dgs: Vec<DeceptionGame> = starts
        .iter()
        .map(|s| DeceptionGame::from_start(case, s))
        .collect();
    let dg = &dgs[..];
    // The lanes hold eq. 13's state; other defenders play the scalar game.
    let build = build.filter(|b| {
        b.available()
            && dgs.iter().all(|d| {
                d.game.goals == dgs[0].game.goals && d.game.true_goal == dgs[0].game.true_goal
            })
            && dgs[0].game.goals.len() == NG
            && case.defender.is_distance_decrease()
    });
    match build {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `available` found the instructions the build is compiled for.
        Some(Build::Avx512) => unsafe { run_avx512(rows, dg, next, done) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above.
        Some(Build::Avx2) => unsafe { run_avx2(rows, dg, next, done) },
        Some(_) => run::<LANES>(rows, dg, next, done),
        None => {
            // One game at a time (also any number of goals but the paper's three, and
            // every defender but eq. 13's).
            let ns = starts.len();
            while let Some(k) = next() {
                let row = k / ns;
                let Some(genes) = rows.genomes.get(row * n_var..(row + 1) * n_var) else {
                    break;
                };
                let r = super::play_from_with(
                    case,
                    &starts[k % ns],
                    |g| super::choose_fuzzy(rows.input, rows.grid, genes, g),
                    false,
                );
                done(k, GameSummary::of(&r));
            }
        }
    }
}

/// One `#[target_feature]` build of [`run`] per instruction set: the same generic engine,
/// compiled for those instructions.
macro_rules! vector_build {
    ($name:ident, $features:literal) => {
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $features)]
        fn $name(
            rows: Rows,
            dg: &[DeceptionGame],
            next: &mut dyn FnMut() -> Option<usize>,
            done: &mut dyn FnMut(usize, GameSummary),
        ) {
            run::<LANES>(rows, dg, next, done)
        }
    };
}
vector_build!(run_avx512, "avx512f,avx512dq,avx512vl,avx2,avx,sse4.1");
vector_build!(run_avx2, "avx2,avx,sse4.1");

impl GameSummary {
    /// What a played game ended with.
    pub fn of(r: &super::DeceptionResult) -> GameSummary {
        GameSummary {
            outcome: r.outcome,
            steps: r.steps,
            goal_changes: r.goal_changes,
            terminal_distance: r.terminal_distance,
            objectives: r.objectives,
        }
    }
}

/// The engine, generic over the lane count; compiled inside each instruction-set build,
/// and plain.
#[inline(always)]
fn run<const L: usize>(
    rows: Rows,
    dgs: &[DeceptionGame],
    next: &mut dyn FnMut() -> Option<usize>,
    done: &mut dyn FnMut(usize, GameSummary),
) {
    let Rows {
        case,
        input,
        grid,
        genomes,
        n_var,
    } = rows;
    let g = &dgs[0].game;
    let goals: [Point; NG] = [g.goals[0], g.goals[1], g.goals[2]];
    let tg = g.true_goal;
    let (v_inv, v_def) = case.speeds.values();
    let ns = dgs.len();
    let template = |dg: &DeceptionGame| Template {
        inv: (
            dg.game.invader.pos.x,
            dg.game.invader.pos.y,
            dg.game.invader.heading,
        ),
        def: (
            dg.game.defender.pos.x,
            dg.game.defender.pos.y,
            dg.game.defender.heading,
        ),
        // `play_rows_with` runs the lanes for eq. 13's defender only.
        belief: match dg.belief() {
            Model::DistanceDecrease(b) => *b,
            _ => DistanceDecrease::default(),
        },
        belief_goal: dg.belief_goal,
        d_id: dg.dists.d_id,
        d_goal: [
            dg.dists.invader_goals[0],
            dg.dists.invader_goals[1],
            dg.dists.invader_goals[2],
        ],
    };
    let ts: Vec<Template> = dgs.iter().map(template).collect();
    // Job `k` is row `k / ns` from start `k % ns`; an idle lane (`usize::MAX`) replays
    // the first start.
    let start_of = |job: usize| {
        if job == usize::MAX {
            &ts[0]
        } else {
            &ts[job % ns]
        }
    };
    let fits = |k: usize| (k / ns + 1) * n_var <= genomes.len();
    let mut s = Lanes::<L> {
        ix: [0.0; L],
        iy: [0.0; L],
        ih: [0.0; L],
        dx: [0.0; L],
        dy: [0.0; L],
        dh: [0.0; L],
        d_id: [0.0; L],
        d_goal: [[0.0; L]; NG],
        belief: [DistanceDecrease::default(); L],
        belief_goal: [0; L],
        last_goal: [usize::MAX; L],
        changes: [0; L],
        steps: [0; L],
        job: [usize::MAX; L],
    };
    let mut live = 0;
    for l in 0..L {
        // Lanes with no chromosome play the first one again, unrecorded.
        let job = next().filter(|&k| fits(k)).unwrap_or(usize::MAX);
        live += (job != usize::MAX) as usize;
        s.fill(l, start_of(job), job);
    }
    // Each lane's HLP consequents as f64 (the values `Consequent for u8` reads), lane `l`
    // at `l * n_var`, converted when the lane takes a chromosome.
    let mut hlp_w = vec![0.0f64; L * n_var];
    let load = |hlp_w: &mut [f64], l: usize, job: usize| {
        if job == usize::MAX {
            return; // an idle lane keeps its consequents
        }
        let row = job / ns;
        for (w, &g) in hlp_w[l * n_var..(l + 1) * n_var]
            .iter_mut()
            .zip(&genomes[row * n_var..(row + 1) * n_var])
        {
            *w = g as f64;
        }
    };
    for l in 0..L {
        load(&mut hlp_w, l, s.job[l]);
    }
    let hlp_off: [usize; L] = std::array::from_fn(|l| l * n_var);
    let llp_off = [0usize; L];
    let (inv_w, def_w) = (
        &case.invader_llp.weights[..],
        &case.defender_llp.weights[..],
    );
    let (inv_grid, def_grid) = (&case.invader_llp.grid, &case.defender_llp.grid);
    while live > 0 {
        // The line of sight invader -> defender: the HLP's input set 2 and both LLPs.
        let mut ody = [0.0; L];
        let mut odx = [0.0; L];
        for l in 0..L {
            ody[l] = s.dy[l] - s.iy[l];
            odx[l] = s.dx[l] - s.ix[l];
        }
        let los = math::atan2(&ody, &odx);
        // The HLP (InputSet::features, choose_fuzzy).
        let mut x = [[0.0; L]; 4];
        for l in 0..L {
            x[0][l] = goals[tg].x - s.ix[l];
            x[1][l] = goals[tg].y - s.iy[l];
            let (a, b) = match input {
                InputSet::One => (odx[l], ody[l]),
                InputSet::Two => (los[l], s.d_id[l]),
                InputSet::Three => (s.d_id[l], s.dh[l]),
            };
            x[2][l] = a;
            x[3][l] = b;
        }
        let u = grid.dot4_lanes(&hlp_w, &hlp_off, &x);
        // note_goal, then the observation of both agents (Game::observe_from).
        let mut giy = [0.0; L];
        let mut gix = [0.0; L];
        let mut gdy = [0.0; L];
        let mut gdx = [0.0; L];
        let mut d_ig = [0.0; L];
        for l in 0..L {
            let c = goal_from_output(u[l]);
            if s.last_goal[l] != usize::MAX && s.last_goal[l] != c {
                s.changes[l] += 1;
            }
            s.last_goal[l] = c;
            // goals[c] and goals[belief], d_goal[c] as selects (no per-lane indexing).
            let b = s.belief_goal[l];
            let pick = |k: usize, v: [f64; NG]| {
                if k == 0 {
                    v[0]
                } else if k == 1 {
                    v[1]
                } else {
                    v[2]
                }
            };
            let (gxs, gys) = (goals.map(|g| g.x), goals.map(|g| g.y));
            giy[l] = pick(c, gys) - s.iy[l];
            gix[l] = pick(c, gxs) - s.ix[l];
            gdy[l] = pick(b, gys) - s.dy[l];
            gdx[l] = pick(b, gxs) - s.dx[l];
            d_ig[l] = pick(c, [s.d_goal[0][l], s.d_goal[1][l], s.d_goal[2][l]]);
        }
        let bi = math::atan2(&giy, &gix);
        let bd = math::atan2(&gdy, &gdx);
        let mut oi = [[0.0; L]; 4];
        let mut od = [[0.0; L]; 4];
        for l in 0..L {
            oi[0][l] = s.d_id[l];
            oi[1][l] = d_ig[l];
            oi[2][l] = wrap_angle_select(los[l] - s.ih[l]);
            oi[3][l] = wrap_angle_select(bi[l] - s.ih[l]);
            od[0][l] = s.d_id[l];
            // dist(defender, believed goal): (d - g)^2 is (g - d)^2 bit for bit.
            od[1][l] = (gdx[l] * gdx[l] + gdy[l] * gdy[l]).sqrt();
            od[2][l] = wrap_angle_select(los[l] + PI - s.dh[l]);
            od[3][l] = wrap_angle_select(bd[l] - s.dh[l]);
        }
        let si = inv_grid.dot4_lanes(inv_w, &llp_off, &oi);
        let sd = def_grid.dot4_lanes(def_w, &llp_off, &od);
        // Both moves (eq. 1), then the distances of the new state (Game::distances).
        let (s_i, c_i) = math::sincos(&s.ih);
        let (s_d, c_d) = math::sincos(&s.dh);
        for l in 0..L {
            (s.ix[l], s.iy[l], s.ih[l]) = car_step(
                s.ix[l],
                s.iy[l],
                s.ih[l],
                v_inv,
                clip_steer(si[l]),
                s_i[l],
                c_i[l],
                wrap_angle_select,
            );
            (s.dx[l], s.dy[l], s.dh[l]) = car_step(
                s.dx[l],
                s.dy[l],
                s.dh[l],
                v_def,
                clip_steer(sd[l]),
                s_d[l],
                c_d[l],
                wrap_angle_select,
            );
            s.steps[l] += 1;
            let (ex, ey) = (s.ix[l] - s.dx[l], s.iy[l] - s.dy[l]);
            s.d_id[l] = (ex * ex + ey * ey).sqrt();
            for j in 0..NG {
                let (ex, ey) = (s.ix[l] - goals[j].x, s.iy[l] - goals[j].y);
                s.d_goal[j][l] = (ex * ex + ey * ey).sqrt();
            }
        }
        // The terminal rules; a lane that goes on updates its belief (eq. 13), a lane
        // that ended reports and takes the next chromosome.
        for l in 0..L {
            match terminal_rule(s.d_id[l], s.d_goal[tg][l], s.steps[l]) {
                None => {
                    let d = [s.d_goal[0][l], s.d_goal[1][l], s.d_goal[2][l]];
                    s.belief_goal[l] = s.belief[l].update_distances(&d);
                }
                Some(o) => {
                    if s.job[l] != usize::MAX {
                        let d = s.d_id[l];
                        done(
                            s.job[l],
                            GameSummary {
                                outcome: o,
                                steps: s.steps[l],
                                goal_changes: s.changes[l],
                                terminal_distance: d,
                                objectives: objectives(o, s.changes[l], d),
                            },
                        );
                        live -= 1;
                    }
                    let job = next().filter(|&k| fits(k)).unwrap_or(usize::MAX);
                    live += (job != usize::MAX) as usize;
                    s.fill(l, start_of(job), job);
                    load(&mut hlp_w, l, job);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deception::{play, InvaderHlp, HLP_RULES};
    use crate::experiment::bench::BenchWorkload;
    use crate::game::Speeds;
    use crate::rng::{below, rng_from_seed};

    fn check(case: &Case, input: InputSet, genomes: &[Vec<u8>]) -> u64 {
        let flat: Vec<u8> = genomes.concat();
        let mut got = vec![None; genomes.len()];
        let grid = input.grid();
        play_rows(
            Rows::new(case, input, &grid, &flat, HLP_RULES),
            &mut |k, s| {
                assert!(got[k].is_none(), "game {k} reported twice");
                got[k] = Some(s);
            },
        );
        let mut steps = 0;
        for (k, genes) in genomes.iter().enumerate() {
            let Ok(hlp) = InvaderHlp::fuzzy(input, genes.clone()) else {
                panic!("bad genes")
            };
            let r = play(case, &hlp, false);
            let s = got[k].unwrap_or_else(|| panic!("game {k} not reported"));
            assert_eq!(s, GameSummary::of(&r), "game {k}");
            assert_eq!(
                s.objectives.map(f64::to_bits),
                r.objectives.map(f64::to_bits)
            );
            steps += r.steps as u64;
        }
        steps
    }

    fn random_genomes(seed: u64, n: usize) -> Vec<Vec<u8>> {
        let mut r = rng_from_seed(seed);
        (0..n)
            .map(|_| (0..HLP_RULES).map(|_| 1 + below(&mut r, 3) as u8).collect())
            .collect()
    }

    /// Random chromosomes (every game a different length, so lanes are refilled at
    /// different steps), every input set, every speed scenario, fewer games than lanes
    /// and not a multiple of them.
    #[test]
    fn lanes_play_the_scalar_game_bit_for_bit() {
        let w = BenchWorkload::new();
        let mut steps = 0;
        for (si, speeds) in Speeds::ALL.into_iter().enumerate() {
            for true_goal in 0..3 {
                let case = Case {
                    speeds,
                    true_goal,
                    ..w.case.clone()
                };
                for input in InputSet::ALL {
                    let n = [3, 8, 21][(si + true_goal) % 3];
                    let seed = (si * 9 + true_goal * 3 + input.number() as usize) as u64;
                    steps += check(&case, input, &random_genomes(seed, n));
                }
            }
        }
        assert!(steps > 10_000, "{steps}");
    }

    /// Defenders other than eq. 13's play the scalar game, so `play_rows` is `play` for
    /// them too, and a defender changes the games.
    #[test]
    fn other_defenders_play_the_scalar_game() {
        let w = BenchWorkload::new();
        let input = InputSet::One;
        let genomes = random_genomes(7, 5);
        let base: Vec<_> = genomes
            .iter()
            .map(|g| {
                play(
                    &w.case,
                    &InvaderHlp::fuzzy(input, g.clone()).expect("hlp"),
                    false,
                )
            })
            .collect();
        let mut differs = false;
        for d in crate::belief::Defender::all_default().into_iter().skip(1) {
            let case = w.case.clone().with_defender(d);
            check(&case, input, &genomes);
            differs |= genomes.iter().zip(&base).any(|(g, b)| {
                play(
                    &case,
                    &InvaderHlp::fuzzy(input, g.clone()).expect("hlp"),
                    false,
                ) != *b
            });
        }
        assert!(differs, "no defender changed any game");
    }

    /// Every build this CPU can run, and one game at a time, give the same games.
    #[test]
    fn every_build_plays_the_same_games() {
        let w = BenchWorkload::new();
        let input = InputSet::Two;
        let grid = input.grid();
        let flat = random_genomes(99, 13).concat();
        let play = |build: Option<Build>| {
            let mut v = vec![None; 13];
            let mut next = in_order(13);
            play_rows_with(
                build,
                Rows::new(&w.case, input, &grid, &flat, HLP_RULES),
                &mut next,
                &mut |k, s| v[k] = Some(s),
            );
            v
        };
        let scalar = play(None);
        assert!(scalar.iter().all(Option::is_some));
        let builds = Build::all_available();
        // The optimiser's build is the fastest available vector build.
        assert_eq!(
            Build::best(),
            builds.iter().copied().find(|&b| b != Build::Plain)
        );
        for b in builds {
            assert_eq!(play(Some(b)), scalar, "{}", b.name());
        }
    }

    /// Jobs of chromosome × start: every game is `play_from`'s from its start, bit for
    /// bit, for starts of the box distribution.
    #[test]
    fn jobs_play_each_start_bit_for_bit() {
        use crate::deception::starts::{StartDist, Stream};
        let w = BenchWorkload::new();
        let input = InputSet::Three;
        let grid = input.grid();
        let genomes = random_genomes(5, 6);
        let flat = genomes.concat();
        let starts: Vec<Start> = (0..5)
            .map(|k| {
                StartDist::Box
                    .draw(Stream::Train, 2, k)
                    .start(w.case.true_goal)
            })
            .collect();
        let mut got = vec![None; 30];
        play_jobs_from(
            Rows::new(&w.case, input, &grid, &flat, HLP_RULES),
            &starts,
            &mut in_order(30),
            &mut |k, s| got[k] = Some(s),
        );
        for k in 0..30 {
            let hlp = InvaderHlp::fuzzy(input, genomes[k / 5].clone()).expect("hlp");
            let r = crate::deception::play_from(&w.case, &starts[k % 5], &hlp, false);
            assert_eq!(got[k], Some(GameSummary::of(&r)), "job {k}");
        }
    }

    #[test]
    fn no_rows_no_games() {
        let w = BenchWorkload::new();
        let input = InputSet::One;
        let grid = input.grid();
        play_rows(
            Rows::new(&w.case, input, &grid, &[], HLP_RULES),
            &mut |_, _| panic!("no game to report"),
        );
    }
}
