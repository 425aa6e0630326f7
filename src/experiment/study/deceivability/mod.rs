//! How deceivable is the defender: one LLP setting (speed scenario, `W_I`, `W_D`, training
//! seed) trained, put through the capture test (paper Fig. 4), and deceived by evolved
//! HLPs (input set 1, every true goal) at a reduced budget, the cells of the study behind
//! `feint study deceivability`.
//!
//! The paper's authors chose `W_I` and `W_D` by trial and error until the LLPs captured
//! where the optimal strategy does; how much the learned defender then guards its believed
//! goal rather than chasing the invader decides how far it can be lured. The study
//! measures that over a grid, so the choice of LLPs is a rule applied to numbers rather
//! than a guess. Pure and seeded like the rest of the core: the CLI runs the settings in
//! parallel, times them and keeps the file.

use serde::{Deserialize, Serialize};

use crate::deception::front::Member;
use crate::deception::settings::EvolveSettings;
use crate::deception::{play, Case, InputSet, InvaderHlp, TrajectoryRow, PENALTY};
use crate::experiment::paper;
use crate::experiment::paper::capture::{capture_cases, CAPTURE_TOLERANCE};
use crate::experiment::paper::evolve::{front_hypervolume, front_members, EvolveState};
use crate::experiment::paper::select::knee;
use crate::game::{Goal, Outcome, RewardWeights, Speeds};
use crate::learn::file::RuleBaseFile;
use crate::learn::{FaclConfig, Trainer};

pub const FORMAT: &str = "feint-deceivability";
pub const VERSION: u32 = 1;

/// What every setting of one study shares.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Budget {
    /// FACL training games per setting.
    pub epochs: u32,
    /// The evolve runs' population and generations (initial population = generation 1).
    pub pop: u32,
    pub gens: u32,
    /// The evolve runs' seed (the same for every setting).
    pub evolve_seed: u64,
    /// The HLP input set the goals are evolved with.
    pub input: u8,
}

impl Budget {
    /// The study's default: the paper's 20,000 training games, and a reduced evolve
    /// budget (population 200 for 60 generations, input set 1) so a grid of hundreds of
    /// settings fits in an hour; `feint repro` on the shipped LLPs measures how close it
    /// comes to the paper's budget (README).
    pub fn reduced() -> Self {
        Budget {
            epochs: 20_000,
            pop: 200,
            gens: 60,
            evolve_seed: 1,
            input: 1,
        }
    }
}

/// One LLP setting of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Setting {
    pub speeds: Speeds,
    pub wi: f64,
    pub wd: f64,
    /// The FACL training seed.
    pub seed: u64,
}

/// One true goal of a setting, deceived by the evolved front.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseResult {
    /// 1-based.
    pub goal: u8,
    /// Normalised hypervolume of the final front.
    pub hypervolume: f64,
    /// Whether any member of the front invades.
    pub invades: bool,
    /// The Table 3 member's goal changes and terminal distance (its knee, `select`);
    /// `None` when nothing invades.
    pub m: Option<f64>,
    pub d: Option<f64>,
    /// In the Table 3 member's game: the time from the invader's last switch to its true
    /// goal to the belief's last switch to it ([`belief_lag`]).
    pub belief_lag_s: Option<f64>,
    /// The paper's Table 2 value of this cell (input set 1), where the paper has one.
    pub paper_hypervolume: Option<f64>,
    /// The largest terminal distance on the front (its fewest-`1/d` member).
    pub best_d: Option<f64>,
    /// The invading members' `[m, 1/d]`, sorted by `m`.
    pub front: Vec<[f64; 2]>,
}

/// One setting's results, one object of `deceivability.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SettingResult {
    pub speeds: Speeds,
    pub wi: f64,
    pub wd: f64,
    pub seed: u64,
    /// Per goal: distance of the capture point to the optimal one, `None` when the
    /// defender did not capture.
    pub capture_errors: Vec<Option<f64>>,
    /// Per goal: whether the defender captured.
    pub captured: Vec<bool>,
    /// The Fig. 4 test: every goal captured within 1.0 of the optimal capture point.
    pub passes_capture_test: bool,
    pub cases: Vec<CaseResult>,
    /// The mean hypervolume over the three goals.
    pub mean_hypervolume: f64,
    /// Wall time of this setting (training, capture test, three evolve runs), set by the
    /// caller, which owns the clock.
    pub wall_s: f64,
    /// CPU time of this setting (it runs on one thread), set by the caller like `wall_s`.
    /// Absent where the platform does not report it and in files written before it was
    /// recorded, which read as before.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cpu_s: Option<f64>,
}

impl SettingResult {
    pub fn setting(&self) -> Setting {
        Setting {
            speeds: self.speeds,
            wi: self.wi,
            wd: self.wd,
            seed: self.seed,
        }
    }

    /// The largest capture error, infinite when a goal is not captured.
    pub fn worst_capture_error(&self) -> f64 {
        self.capture_errors
            .iter()
            .map(|e| e.unwrap_or(f64::INFINITY))
            .fold(0.0, f64::max)
    }

    /// The summed shortfall of the cases' hypervolumes below the paper's (cells the paper
    /// does not report count nothing).
    pub fn shortfall(&self) -> f64 {
        self.cases
            .iter()
            .filter_map(|c| c.paper_hypervolume.map(|p| (p - c.hypervolume).max(0.0)))
            .sum()
    }
}

/// The whole study file, `DIR/deceivability.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    pub format: String,
    pub version: u32,
    pub budget: Budget,
    /// Summed wall time of the settings' own work (the runs were parallel).
    pub wall_s: f64,
    /// Wall time of the invocations that wrote the file, summed over resumes.
    pub elapsed_s: f64,
    pub settings: Vec<SettingResult>,
}

impl StudyFile {
    pub fn new(budget: Budget) -> Self {
        StudyFile {
            format: FORMAT.into(),
            version: VERSION,
            budget,
            wall_s: 0.0,
            elapsed_s: 0.0,
            settings: Vec::new(),
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    pub fn parse(text: &str) -> Result<Self, String> {
        let f: StudyFile =
            serde_json::from_str(text).map_err(|e| format!("not a {FORMAT} file ({e})"))?;
        if f.format != FORMAT {
            return Err(format!("format is {:?}, expected {FORMAT:?}", f.format));
        }
        if f.version != VERSION {
            return Err(format!(
                "version {} is not supported (expected {VERSION})",
                f.version
            ));
        }
        Ok(f)
    }

    /// Whether the file already holds `s`.
    pub fn has(&self, s: &Setting) -> bool {
        self.settings.iter().any(|r| r.setting() == *s)
    }

    /// Add one result, keeping the settings in grid order (speeds, W_I, W_D, seed) so
    /// the file does not depend on which thread finished first.
    pub fn insert(&mut self, r: SettingResult) {
        self.wall_s += r.wall_s;
        self.settings.retain(|x| x.setting() != r.setting());
        self.settings.push(r);
        self.settings.sort_by(|a, b| {
            let k = |r: &SettingResult| {
                (
                    Speeds::ALL.iter().position(|&s| s == r.speeds).unwrap_or(0),
                    r.wi,
                    r.wd,
                    r.seed,
                )
            };
            let (x, y) = (k(a), k(b));
            x.0.cmp(&y.0)
                .then(x.1.total_cmp(&y.1))
                .then(x.2.total_cmp(&y.2))
                .then(x.3.cmp(&y.3))
        });
    }

    /// The settings of one scenario that pass the capture test, least shortfall first.
    pub fn passing(&self, speeds: Speeds) -> Vec<&SettingResult> {
        let mut v: Vec<&SettingResult> = self
            .settings
            .iter()
            .filter(|r| r.speeds == speeds && r.passes_capture_test)
            .collect();
        v.sort_by(|a, b| {
            a.shortfall()
                .total_cmp(&b.shortfall())
                .then(b.mean_hypervolume.total_cmp(&a.mean_hypervolume))
        });
        v
    }
}

/// The FACL configuration of a setting: the paper's, with the setting's weights.
pub fn facl_config(epochs: u32, wi: f64, wd: f64) -> FaclConfig {
    FaclConfig {
        epochs,
        weights: RewardWeights { wi, wd },
        ..FaclConfig::paper()
    }
}

/// Train both LLPs of a setting.
pub fn train(s: &Setting, epochs: u32) -> Result<RuleBaseFile, String> {
    let mut t = Trainer::new(facl_config(epochs, s.wi, s.wd), s.speeds, s.seed)?;
    while !t.is_done() {
        t.run_epoch();
    }
    Ok(t.to_file())
}

/// One evolve run of a case to the end on the calling thread (the lanes engine where the
/// CPU has it): its final front and hypervolume.
pub fn evolve_case(
    llp: &RuleBaseFile,
    goal: u8,
    input: u8,
    pop: u32,
    gens: u32,
    seed: u64,
) -> Result<(Vec<Member>, f64), String> {
    let mut st = EvolveState::new(EvolveSettings {
        speeds: llp.speeds,
        goal: Goal::try_from(goal)?,
        input,
        pop,
        gens,
        crossover: 0.8,
        mutation: 0.2,
        seed,
        llp: crate::experiment::paper::evolve::llp_provenance(llp),
        defender: crate::belief::Defender::default(),
        starts: Default::default(),
    })?;
    let problem = st.problem(llp)?;
    while !st.is_done() {
        st.step(&problem)?;
    }
    let pop = st.nsga.population();
    Ok((front_members(pop), front_hypervolume(st.objectives(), pop)))
}

/// The switch times of a game: when the invader's pretended goal and the belief change.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Story {
    /// `(t, goal)` from the start: the first entry is the goal at t = 0 (1-based).
    pub invader: Vec<(f64, u8)>,
    pub belief: Vec<(f64, u8)>,
    pub outcome: Outcome,
    pub end_s: f64,
}

fn switches(rows: &[TrajectoryRow], col: usize) -> Vec<(f64, u8)> {
    let mut v: Vec<(f64, u8)> = Vec::new();
    for r in rows {
        let g = r[col] as u8;
        if v.last().is_none_or(|l| l.1 != g) {
            v.push((r[0], g));
        }
    }
    v
}

impl Story {
    /// The story of a recorded game (`play(.., true)`).
    pub fn of(rows: &[TrajectoryRow], outcome: Outcome) -> Story {
        // The last row is the terminal state, with the goals in force during the last
        // step: it changes no goal, it only ends the game.
        let steps = &rows[..rows.len().saturating_sub(1)];
        Story {
            invader: switches(steps, 7),
            belief: switches(steps, 8),
            outcome,
            end_s: rows.last().map_or(0.0, |r| r[0]),
        }
    }

    /// The sequence of pretended goals, 1-based.
    pub fn goals(&self) -> Vec<u8> {
        self.invader.iter().map(|s| s.1).collect()
    }
}

/// The time between the invader's last switch to its true goal and the belief's last
/// switch to it: how long the defender stays deceived once the invader heads home.
/// Negative when the belief settled on the true goal first; `None` when the game does
/// not end with both on the true goal.
pub fn belief_lag(story: &Story, true_goal: u8) -> Option<f64> {
    let last = |v: &[(f64, u8)]| v.last().filter(|s| s.1 == true_goal).map(|s| s.0);
    Some(last(&story.belief)? - last(&story.invader)?)
}

/// The Table 3 member's game: goal changes, terminal distance, belief lag.
#[derive(Default)]
struct KneeGame {
    m: Option<f64>,
    d: Option<f64>,
    lag: Option<f64>,
}

/// The knee member of a front played with recording.
fn knee_case(
    llp: &RuleBaseFile,
    goal: u8,
    input: u8,
    front: &[Member],
) -> Result<KneeGame, String> {
    let Some(k) = knee(front) else {
        return Ok(KneeGame::default());
    };
    let genes = crate::deception::front::unpack_genes(&front[k].genes)?;
    let hlp = InvaderHlp::fuzzy(InputSet::from_number(input)?, genes)?;
    let r = play(
        &Case::from_rule_base(llp, Goal::try_from(goal)?),
        &hlp,
        true,
    );
    let story = Story::of(&r.trajectory, r.outcome);
    Ok(KneeGame {
        m: Some(r.goal_changes as f64),
        d: Some(r.terminal_distance),
        lag: belief_lag(&story, goal),
    })
}

/// One setting of the study: train, capture test, evolve the three goals (`wall_s` = 0,
/// `cpu_s` = `None`; the caller times it).
pub fn run_setting(s: &Setting, b: &Budget) -> Result<SettingResult, String> {
    let llp = train(s, b.epochs)?;
    let capture = capture_cases(&llp);
    let captured: Vec<bool> = capture
        .iter()
        .map(|c| c.outcome == Outcome::Capture)
        .collect();
    let capture_errors: Vec<Option<f64>> = capture
        .iter()
        .map(|c| {
            if c.outcome == Outcome::Capture {
                c.distance_to_optimal
            } else {
                None
            }
        })
        .collect();
    let table2 = paper::table2(s.speeds);
    let mut cases = Vec::new();
    for goal in 1..=3u8 {
        let (front, hv) = evolve_case(&llp, goal, b.input, b.pop, b.gens, b.evolve_seed)?;
        let KneeGame { m, d, lag } = knee_case(&llp, goal, b.input, &front)?;
        cases.push(CaseResult {
            goal,
            hypervolume: hv,
            invades: front.iter().any(|m| m.objectives[0] < PENALTY),
            m,
            d,
            belief_lag_s: lag,
            paper_hypervolume: table2.map(|t| t[(goal - 1) as usize][(b.input - 1) as usize]),
            best_d: front
                .iter()
                .filter(|m| m.objectives[0] < PENALTY)
                .map(|m| 1.0 / m.objectives[1])
                .reduce(f64::max),
            front: front
                .iter()
                .filter(|m| m.objectives[0] < PENALTY)
                .map(|m| m.pair())
                .collect(),
        });
    }
    let mean_hypervolume = cases.iter().map(|c| c.hypervolume).sum::<f64>() / 3.0;
    Ok(SettingResult {
        speeds: s.speeds,
        wi: s.wi,
        wd: s.wd,
        seed: s.seed,
        passes_capture_test: capture.iter().all(|c| c.passes(CAPTURE_TOLERANCE)),
        capture_errors,
        captured,
        cases,
        mean_hypervolume,
        wall_s: 0.0,
        cpu_s: None,
    })
}

/// The default grid of one scenario: W_I in 0.50, 0.55, …, 0.90, W_D in 0.30, 0.35, …,
/// 0.90, seeds 1–4.
pub fn default_grid() -> (Vec<f64>, Vec<f64>, Vec<u64>) {
    let steps = |from: u32, to: u32| (from..=to).step_by(5).map(|k| k as f64 / 100.0).collect();
    (steps(50, 90), steps(30, 90), vec![1, 2, 3, 4])
}

/// The total shortfall of a scenario's 9 cells (`[goal][input]` hypervolumes) below the
/// paper's Table 2.
pub fn table2_shortfall(speeds: Speeds, hv: &[[f64; 3]; 3]) -> Option<f64> {
    let t = paper::table2(speeds)?;
    Some(
        (0..3)
            .flat_map(|g| (0..3).map(move |i| (g, i)))
            .map(|(g, i)| (t[g][i] - hv[g][i]).max(0.0))
            .sum(),
    )
}

/// The report's section on a study: per scenario the best passing settings, the best
/// hypervolume any passing setting reaches per goal, and one sentence drawn from those
/// numbers. `figure` is the path of the study's figure, relative to the report.
pub fn study_md(file: &StudyFile, figure: &str) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let mut scenarios: Vec<Speeds> = Vec::new();
    for r in &file.settings {
        if !scenarios.contains(&r.speeds) {
            scenarios.push(r.speeds);
        }
    }
    let b = &file.budget;
    writeln!(
        s,
        "`feint study deceivability` trained {} LLP settings ({} FACL games each), ran the capture test and evolved the three goals with input set {} (population {}, {} generations, seed {}): {:.0} s of wall time on this machine, shared with other work while it ran ({:.0} s of work summed over the settings, which run in parallel).\n",
        file.settings.len(),
        b.epochs,
        b.input,
        b.pop,
        b.gens,
        b.evolve_seed,
        file.elapsed_s,
        file.wall_s
    ).ok();
    let (wis, wds, seeds) = default_grid();
    let in_grid = file
        .settings
        .iter()
        .filter(|r| {
            r.speeds != Speeds::SuperiorDefender
                && wis.contains(&r.wi)
                && wds.contains(&r.wd)
                && seeds.contains(&r.seed)
        })
        .count();
    let full = wis.len() * wds.len() * seeds.len() * 2;
    let mut per_seed: Vec<(u64, usize)> = Vec::new();
    for r in &file.settings {
        match per_seed.iter_mut().find(|(k, _)| *k == r.seed) {
            Some(e) => e.1 += 1,
            None => per_seed.push((r.seed, 1)),
        }
    }
    per_seed.sort();
    writeln!(
        s,
        "The file holds {in_grid} of the default grid's {full} settings (W_I 0.50–0.90 × W_D 0.30–0.90 in steps of 0.05 × seeds 1–4, equal and superior-invader){}; settings per training seed: {}. Running the same command again continues it.\n",
        if in_grid < file.settings.len() {
            format!(" and {} others", file.settings.len() - in_grid)
        } else {
            String::new()
        },
        per_seed
            .iter()
            .map(|(k, n)| format!("seed {k}: {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
    .ok();
    writeln!(s, "![capture error against hypervolume]({figure})\n").ok();
    let mut parts = Vec::new();
    let mut reached_any = false;
    for &sp in &scenarios {
        let all = file.settings.iter().filter(|r| r.speeds == sp).count();
        let passing = file.passing(sp);
        writeln!(
            s,
            "**{sp}**: {} of {all} settings pass the capture test. The best passing settings (least Table 2 shortfall over the three goals, input set {}):\n",
            passing.len(),
            b.input
        ).ok();
        s.push_str("| W_I | W_D | seed | capture error | G1 HV / paper | G2 HV / paper | G3 HV / paper | Table 3 member: m, d, belief lag (G1; G2; G3) |\n|---|---|---|---|---|---|---|---|\n");
        let cell = |c: &CaseResult| {
            format!(
                "{:.3} / {}",
                c.hypervolume,
                c.paper_hypervolume
                    .map_or("–".into(), |p| format!("{p:.3}"))
            )
        };
        let member = |c: &CaseResult| match (c.m, c.d) {
            (Some(m), Some(d)) => format!(
                "{m}, {d:.1}, {}",
                c.belief_lag_s.map_or("–".into(), |l| format!("{l:.1} s"))
            ),
            _ => "no invasion".into(),
        };
        for r in passing.iter().take(5) {
            writeln!(
                s,
                "| {:.2} | {:.2} | {} | {:.2} | {} | {} | {} | {} |",
                r.wi,
                r.wd,
                r.seed,
                r.worst_capture_error(),
                cell(&r.cases[0]),
                cell(&r.cases[1]),
                cell(&r.cases[2]),
                r.cases.iter().map(member).collect::<Vec<_>>().join("; ")
            )
            .ok();
        }
        let mut best = Vec::new();
        s.push_str("\n| goal | best HV of a passing setting (W_I, W_D, seed) | paper | passing settings whose front invades |\n|---|---|---|---|\n");
        for g in 0..3 {
            let top = passing
                .iter()
                .max_by(|x, y| x.cases[g].hypervolume.total_cmp(&y.cases[g].hypervolume));
            let paper_hv = paper::table2(sp).map(|t| t[g][(b.input - 1) as usize]);
            let inv = passing.iter().filter(|r| r.cases[g].invades).count();
            if let Some(t) = top {
                best.push((t.cases[g].hypervolume, paper_hv));
                if paper_hv.is_some_and(|p| t.cases[g].hypervolume >= p) {
                    reached_any = true;
                }
            }
            writeln!(
                s,
                "| G{} | {} | {} | {inv} of {} |",
                g + 1,
                top.map_or("–".into(), |t| format!(
                    "{:.3} ({:.2}, {:.2}, {})",
                    t.cases[g].hypervolume, t.wi, t.wd, t.seed
                )),
                paper_hv.map_or("–".into(), |p| format!("{p:.3}")),
                passing.len()
            )
            .ok();
        }
        // The trade-off: the most deceivable defender of any setting, and how far it
        // misses the optimal capture point.
        let top_any = file
            .settings
            .iter()
            .filter(|r| r.speeds == sp)
            .max_by(|x, y| x.mean_hypervolume.total_cmp(&y.mean_hypervolume));
        if let Some(t) = top_any {
            let e = t.worst_capture_error();
            writeln!(
                s,
                "\nThe highest mean hypervolume of any {sp} setting, passing or not: {:.3} (W_I {:.2}, W_D {:.2}, seed {}), whose largest capture error is {}.",
                t.mean_hypervolume,
                t.wi,
                t.wd,
                t.seed,
                if e.is_finite() { format!("{e:.2}") } else { "a goal not captured".into() }
            )
            .ok();
        }
        // A goal that no passing setting lets invade: how near to passing the settings
        // that do let it invade come.
        for g in 0..3 {
            if passing.iter().any(|r| r.cases[g].invades) {
                continue;
            }
            let invading: Vec<&SettingResult> = file
                .settings
                .iter()
                .filter(|r| r.speeds == sp && r.cases[g].invades)
                .collect();
            let nearest = invading
                .iter()
                .min_by(|x, y| x.worst_capture_error().total_cmp(&y.worst_capture_error()));
            let Some(t) = nearest else {
                writeln!(
                    s,
                    "\nG{} invades with none of the {all} {sp} settings.",
                    g + 1
                )
                .ok();
                continue;
            };
            let e = t.worst_capture_error();
            let miss = if e.is_finite() {
                format!("misses the optimal capture point by {e:.2}")
            } else {
                "lets a goal through".into()
            };
            writeln!(
                s,
                "\nG{} invades with no passing {sp} setting. It invades with {} of the {all}; the nearest of them to passing {miss} (W_I {:.2}, W_D {:.2}, seed {}), against the threshold of {CAPTURE_TOLERANCE:.1}.",
                g + 1,
                invading.len(),
                t.wi,
                t.wd,
                t.seed
            )
            .ok();
        }
        s.push('\n');
        if best.is_empty() {
            parts.push(format!(
                "with {sp} none of the {all} settings passes the capture test"
            ));
            continue;
        }
        let g2 = passing.iter().filter(|r| r.cases[1].invades).count();
        let range = |v: Vec<f64>| {
            let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            format!("{lo:.3}–{hi:.3}")
        };
        let paper_range = if best.iter().any(|b| b.1.is_some()) {
            format!(
                " (paper {})",
                range(best.iter().filter_map(|b| b.1).collect())
            )
        } else {
            String::new()
        };
        parts.push(format!(
            "with {sp} the best of them reach {} per goal{paper_range}, and {g2} of {} let G2 invade",
            range(best.iter().map(|b| b.0).collect()),
            passing.len()
        ));
    }
    let mut lags: Vec<f64> = file
        .settings
        .iter()
        .flat_map(|r| r.cases.iter().filter_map(|c| c.belief_lag_s))
        .collect();
    if !lags.is_empty() {
        lags.sort_by(f64::total_cmp);
        let n = lags.len();
        let median = (lags[(n - 1) / 2] + lags[n / 2]) / 2.0;
        writeln!(
            s,
            "The belief lag of the Table 3 members' games (from the invader's last switch to its true goal to the belief's): median {median:.1} s over the {n} games that end with both on the true goal, over 2 s in {} of them.\n",
            lags.iter().filter(|&&l| l > 2.0).count()
        )
        .ok();
    }
    if !parts.is_empty() {
        writeln!(
            s,
            "**Conclusion.** Among the LLPs that pass the capture test, {} at this budget: {}.\n",
            if reached_any {
                "some reach the paper's hypervolume in a cell"
            } else {
                "none reaches the paper's hypervolume in any cell"
            },
            parts.join("; ")
        )
        .ok();
    }
    s
}

/// The study's figure: every setting's largest capture error against its mean
/// hypervolume, one colour per scenario, with the Fig. 4 threshold and the range of the
/// paper's Table 2 for each scenario. Settings whose defender lets a goal through sit in
/// a column right of the axis.
pub fn figure(file: &StudyFile) -> String {
    use crate::experiment::svg::{Figure, Panel, DEFENDER, GOAL, INVADER};
    const MUTED: &str = "#777777";
    let colour = |s: Speeds| match s {
        Speeds::Equal => DEFENDER,
        Speeds::SuperiorInvader => INVADER,
        Speeds::SuperiorDefender => GOAL,
    };
    let worst = file
        .settings
        .iter()
        .map(|r| r.worst_capture_error())
        .filter(|e| e.is_finite())
        .fold(2.0, f64::max);
    // Four ticks at whole numbers, and room right of the largest error for the column
    // of settings that let a goal through.
    let xmax = 4.0 * ((worst * 1.02 + 2.0) / 4.0).ceil();
    let (sep, lost_x) = (xmax - 1.5, xmax - 0.75);
    let mut fig = Figure::new(900.0, 500.0);
    let p = Panel {
        x: 70.0,
        y: 40.0,
        w: 780.0,
        h: 360.0,
        xr: (0.0, xmax),
        yr: (0.0, 1.0),
    };
    let p = fig.panel(
        p,
        "How deceivable is the defender: one point per LLP setting",
        "largest capture error of the three goals (Fig. 4 test); right of the grey line: a goal not captured",
        "mean normalised hypervolume (input set 1)",
    );
    let mut scenarios: Vec<Speeds> = Vec::new();
    for r in &file.settings {
        if !scenarios.contains(&r.speeds) {
            scenarios.push(r.speeds);
        }
    }
    let mut bands = Vec::new();
    for &s in &scenarios {
        if let Some(t) = paper::table2(s) {
            let cells = t.iter().flatten();
            let lo = cells.clone().copied().fold(f64::INFINITY, f64::min);
            let hi = cells.copied().fold(f64::NEG_INFINITY, f64::max);
            for y in [lo, hi] {
                fig.line(&p, &[(0.0, y), (sep, y)], colour(s), 1.0, Some("6 3"));
            }
            bands.push((
                colour(s),
                format!("paper's Table 2, {s}: {lo:.3}–{hi:.3} (dashed)"),
            ));
        }
    }
    fig.line(&p, &[(1.0, 0.0), (1.0, 1.0)], MUTED, 1.2, Some("2 2"));
    fig.text(
        p.px(1.0) + 4.0,
        p.py(0.03),
        "Fig. 4 threshold 1.0",
        10.0,
        "start",
    );
    fig.line(&p, &[(sep, 0.0), (sep, 1.0)], MUTED, 0.8, None);
    fig.text(p.px(lost_x), p.py(0.03), "lost", 10.0, "middle");
    for r in &file.settings {
        let e = r.worst_capture_error();
        let x = if e.is_finite() { e } else { lost_x };
        let c = colour(r.speeds);
        let fill = if r.passes_capture_test { c } else { "none" };
        fig.circle(&p, x, r.mean_hypervolume, 2.6, true, c, fill);
    }
    let names: Vec<(&str, String)> = scenarios
        .iter()
        .map(|&s| (colour(s), format!("{s} (filled: passes the capture test)")))
        .collect();
    let items: Vec<(&str, &str)> = names.iter().map(|(c, l)| (*c, l.as_str())).collect();
    fig.legend(70.0, 462.0, &items);
    let items: Vec<(&str, &str)> = bands.iter().map(|(c, l)| (*c, l.as_str())).collect();
    fig.legend(70.0, 484.0, &items);
    fig.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(t: f64, inv: u8, bel: u8) -> TrajectoryRow {
        [t, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, inv as f64, bel as f64]
    }

    #[test]
    fn the_belief_lag_is_between_the_last_switches() {
        // Invader G3, then G2 (true) at 2.0; the belief G2, G3 at 1.0, G2 at 2.5.
        let rows = [
            row(0.0, 3, 2),
            row(1.0, 3, 3),
            row(2.0, 2, 3),
            row(2.5, 2, 2),
            row(3.0, 2, 2),
            row(3.1, 2, 2),
        ];
        let s = Story::of(&rows, Outcome::Invasion);
        assert_eq!(s.goals(), vec![3, 2]);
        assert_eq!(s.belief, vec![(0.0, 2), (1.0, 3), (2.5, 2)]);
        assert_eq!(s.end_s, 3.1);
        assert_eq!(belief_lag(&s, 2), Some(0.5));
        // Ending on another goal: no lag.
        assert_eq!(belief_lag(&s, 3), None);
    }

    #[test]
    fn the_default_grid_is_the_documented_one() {
        let (wi, wd, seeds) = default_grid();
        assert_eq!(wi.len(), 9);
        assert_eq!(wd.len(), 13);
        assert_eq!(seeds, vec![1, 2, 3, 4]);
        assert_eq!(wi[3], 0.65);
        assert_eq!(wd[4], 0.50);
    }
}
