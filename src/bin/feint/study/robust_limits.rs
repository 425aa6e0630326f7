//! `feint study robust-limits`: what limits the shipped robust fronts on unseen starts
//! (generalisation, selection, or what the fronts can do at all), and how member 0's
//! held-out rate moves with the budget and the number of training starts.

use std::path::PathBuf;

use rayon::prelude::*;

use feint::deception::settings::{Objectives, Preset};
use feint::deception::{Case, InputSet, InvaderHlp};
use feint::experiment::robustness::{
    held_out, limits_case, play_starts, training_rate, training_starts, HeldOut, Judgement,
    LimitsCase, LimitsFile, SweepRun, LIMITS_FORMAT,
};
use feint::game::{Goal, Speeds};

use crate::evolve::{evolve, Args as EvolveArgs};
use crate::io::write_atomic;
use crate::policies::{load_front, load_llp, load_robust_front, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// The scenarios whose 9 cases are looked at.
    #[arg(long, value_delimiter = ',', value_parser = Speeds::parse, default_value = "equal,superior-invader")]
    speeds: Vec<Speeds>,
    /// How many held-out starts (the held-out judgement's distribution and seed) every
    /// member plays.
    #[arg(long, default_value_t = HeldOut::DEFAULT.starts, value_parser = clap::value_parser!(u32).range(1..=i64::from(HeldOut::MAX_TABLE_STARTS)))]
    held_out: u32,
    /// The cases of the sweep, SPEEDS:GOAL:INPUT separated by commas (none: no sweep).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "equal:2:1,equal:2:3,superior-invader:2:1"
    )]
    sweep_cases: Vec<String>,
    /// The training starts of the sweep, at --sweep-pop x --sweep-gens.
    #[arg(long, value_delimiter = ',', default_value = "16,32,64,128,256")]
    sweep_starts: Vec<u32>,
    #[arg(long, default_value_t = 100)]
    sweep_pop: u32,
    #[arg(long, default_value_t = 40)]
    sweep_gens: u32,
    /// Budgets POPxGENS of the sweep, each at 128 training starts.
    #[arg(long, value_delimiter = ',', default_value = "50x20,100x40,200x80")]
    sweep_budgets: Vec<String>,
    /// Folder of robust-limits.json.
    #[arg(long)]
    out: PathBuf,
}

fn parse_case(s: &str) -> Result<(Speeds, u8, u8), String> {
    let p: Vec<&str> = s.split(':').collect();
    let bad = || format!("a sweep case is SPEEDS:GOAL:INPUT (equal:3:1), got {s:?}");
    if p.len() != 3 {
        return Err(bad());
    }
    let speeds = Speeds::parse(p[0])?;
    let goal: u8 = p[1].parse().map_err(|_| bad())?;
    let input: u8 = p[2].parse().map_err(|_| bad())?;
    Goal::try_from(goal)?;
    InputSet::from_number(input)?;
    Ok((speeds, goal, input))
}

fn parse_budget(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("a sweep budget is POPxGENS (100x40), got {s:?}");
    let (p, g) = s.split_once('x').ok_or_else(bad)?;
    Ok((p.parse().map_err(|_| bad())?, g.parse().map_err(|_| bad())?))
}

pub fn run(a: Args) -> Result<(), String> {
    crate::io::check_out_folder(&a.out)?;
    let HeldOut {
        dist: spec,
        seed: held_out_seed,
        ..
    } = HeldOut::DEFAULT;
    let sweep_cases = a
        .sweep_cases
        .iter()
        .filter(|s| !s.is_empty())
        .map(|s| parse_case(s))
        .collect::<Result<Vec<_>, _>>()?;
    let budgets = a
        .sweep_budgets
        .iter()
        .map(|s| parse_budget(s))
        .collect::<Result<Vec<_>, _>>()?;
    let mut keys = Vec::new();
    for &s in &a.speeds {
        for goal in 1..=3u8 {
            for input in 1..=3u8 {
                keys.push((s, goal, input));
            }
        }
    }
    let cases: Vec<LimitsCase> = keys
        .par_iter()
        .map(|&(s, goal, input)| {
            let llp = load_llp(&a.policies, s)?;
            let case = Case::from_rule_base(&llp, Goal::try_from(goal)?);
            let paper = load_front(&a.policies, s, goal, input)?;
            let robust = load_robust_front(&a.policies, s, goal, input)?;
            let c = limits_case(&case, s, &paper, &robust, spec, held_out_seed, a.held_out)?;
            eprintln!(
                "{s} G{goal} input {input}: training {:.3}, held-out {:.3}, best member {:.3}, either front {:.3}",
                c.training_rate, c.held_out_rate, c.best_member_rate, c.any_coverage
            );
            Ok(c)
        })
        .collect::<Result<_, String>>()?;
    let mut runs: Vec<(Speeds, u8, u8, u32, u32, u32)> = Vec::new();
    for &(s, g, i) in &sweep_cases {
        for &n in &a.sweep_starts {
            runs.push((s, g, i, a.sweep_pop, a.sweep_gens, n));
        }
        for &(p, gens) in &budgets {
            runs.push((s, g, i, p, gens, 128));
        }
    }
    let mut sweep = Vec::new();
    for (s, goal, input, pop, gens, n) in runs {
        let llp = load_llp(&a.policies, s)?;
        let ea = EvolveArgs {
            speeds: s,
            goal: Goal::try_from(goal)?,
            input: InputSet::from_number(input)?,
            pop,
            gens,
            seed: 1,
            crossover: Preset::PAPER.crossover,
            mutation: Preset::PAPER.mutation,
            policies: a.policies.clone(),
            out: a.out.join("robust-limits-sweep.json"),
            resume: false,
            force: true,
            no_checkpoint: true,
            stop_after: None,
            quiet: true,
            starts: n,
            start_dist: spec,
            start_seed: 1,
            objectives: Objectives::Robust,
            defender: feint::belief::Defender::DistanceDecrease,
        };
        let st = evolve(&ea, &llp, &indicatif::ProgressBar::hidden())?;
        let f = st.front_file();
        let case = Case::from_rule_base(&llp, Goal::try_from(goal)?);
        let starts = held_out(
            &case,
            spec,
            held_out_seed,
            a.held_out,
            &[training_starts(&f.settings, &case)?],
        )?;
        let k = f.most_invading();
        let hlp = InvaderHlp::fuzzy(InputSet::from_number(input)?, f.genes(k)?)?;
        let j = Judgement::of(&play_starts(&case, &hlp, &starts));
        let r = SweepRun {
            speeds: s,
            goal,
            input,
            pop,
            gens,
            starts: n,
            training_rate: training_rate(&f, k).unwrap_or(0.0),
            held_out_rate: j.invasion_rate,
            wall_s: f.wall_s,
        };
        eprintln!(
            "sweep {s} G{goal} input {input}, {pop} x {gens} x {n} starts: training {:.3}, held-out {:.3} ({:.1} s)",
            r.training_rate, r.held_out_rate, r.wall_s
        );
        sweep.push(r);
    }
    let file = LimitsFile {
        format: LIMITS_FORMAT.into(),
        version: 1,
        held_out: a.held_out,
        held_out_seed,
        cases,
        sweep,
    };
    let p = a.out.join("robust-limits.json");
    write_atomic(
        &p,
        serde_json::to_string_pretty(&file)
            .map_err(|e| e.to_string())?
            .as_bytes(),
    )?;
    eprintln!("wrote {}", p.display());
    Ok(())
}
