//! `feint study arms-race`: rounds of invader evolution and defender tuning (docs/MODEL.md,
//! "The arms race"), the file rewritten after every round so a killed run resumes.

use std::path::{Path, PathBuf};
use std::time::Instant;

use rayon::prelude::*;

use feint::belief::Defender;
use feint::deception::starts::StartSpec;
use feint::experiment::arms_race::{
    choose, evolve_front, tuning_front, tuning_run, ArmsRaceFile, ArmsRaceSettings,
    DefenderProblem, HonestStarts, InvaderSide, Round, SPEEDS,
};
use feint::experiment::evolve::llp_provenance;
use feint::moo::Parallel;

use crate::io::{check_out_folder, read_text, remove_stale_temporaries, write_atomic};
use crate::policies::{load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    /// Rounds to have in the file; a file with fewer is continued, one with as many is
    /// only reported.
    #[arg(long, default_value_t = 10)]
    rounds: u32,
    /// Output folder: arms-race.json (kept current, resumed from) and arms-race.svg.
    #[arg(long)]
    out: PathBuf,
    /// Folder with the LLP files.
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The input sets evolved per speed scenario and goal, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "1,2,3")]
    inputs: Vec<u8>,
    /// Population of each of the invader's evolve runs.
    #[arg(long, default_value_t = 100)]
    pop: u32,
    /// Generations of each of the invader's evolve runs.
    #[arg(long, default_value_t = 40)]
    gens: u32,
    /// Population of the defender's tuning run in each round.
    #[arg(long, default_value_t = 20)]
    defender_pop: u32,
    /// Generations of the defender's tuning run in each round.
    #[arg(long, default_value_t = 10)]
    defender_gens: u32,
    /// Non-deceptive invaders per speed scenario and goal, each from its own start
    /// (default 64; 1 for paper).
    #[arg(long)]
    honest_starts: Option<u32>,
    /// The distribution their starts are drawn from (paper, box, field, hard-box, ...).
    #[arg(long, value_parser = StartSpec::parse, default_value = "box")]
    honest_start_dist: StartSpec,
    /// The seed of their starts (default 1; paper takes none): the tuning plays its
    /// training stream, the chosen defender is judged on its held-out stream.
    #[arg(long)]
    honest_start_seed: Option<u64>,
    /// The defender of round 1, NAME[:k=v,...].
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease")]
    first_defender: Defender,
    /// Print the rounds as one JSON object (the file's content) instead of a table.
    #[arg(long)]
    json: bool,
    /// No per-round lines on stderr.
    #[arg(long)]
    quiet: bool,
}

fn race_path(dir: &Path) -> PathBuf {
    dir.join("arms-race.json")
}

/// The non-deceptive invaders' starts of the flags: the test start alone for `paper`.
fn honest_starts(a: &Args) -> HonestStarts {
    let paper = a.honest_start_dist == StartSpec::PAPER;
    HonestStarts {
        dist: a.honest_start_dist,
        seed: a.honest_start_seed.unwrap_or(if paper { 0 } else { 1 }),
        n: a.honest_starts.unwrap_or(if paper { 1 } else { 64 }),
    }
}

pub fn run(a: Args) -> Result<(), String> {
    if a.rounds == 0 {
        return Err("--rounds must be at least 1".into());
    }
    check_out_folder(&a.out)?;
    let llps = SPEEDS
        .iter()
        .map(|&s| load_llp(&a.policies, s))
        .collect::<Result<Vec<_>, _>>()?;
    let settings = ArmsRaceSettings {
        seed: a.seed,
        inputs: a.inputs.clone(),
        pop: a.pop,
        gens: a.gens,
        defender_pop: a.defender_pop,
        defender_gens: a.defender_gens,
        first_defender: a.first_defender,
        llp: llps.iter().map(llp_provenance).collect(),
        honest_starts: honest_starts(&a),
    };
    settings.validate()?;
    let path = race_path(&a.out);
    remove_stale_temporaries(&path);
    let mut file = if path.exists() {
        let f = ArmsRaceFile::parse(&read_text(&path)?)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        if f.settings != settings {
            return Err(format!(
                "{} was made with other settings; use another --out or delete it to start over",
                path.display()
            ));
        }
        if !a.quiet && !f.rounds.is_empty() {
            let done = f.rounds.len();
            if done as u32 >= a.rounds {
                eprintln!("{}: {done} round(s) done already", path.display());
            } else {
                eprintln!("{}: {done} round(s) done, continuing", path.display());
            }
        }
        f
    } else {
        ArmsRaceFile::new(settings)
    };
    let keys = file.settings.cases();
    while (file.rounds.len() as u32) < a.rounds {
        let t0 = Instant::now();
        let round = file.rounds.len() as u32 + 1;
        let defender = file.next_defender();
        let s = &file.settings;
        let fronts = keys
            .par_iter()
            .enumerate()
            .map(|(k, &key)| {
                let llp = &llps[SPEEDS.iter().position(|&x| x == key.speeds).unwrap_or(0)];
                evolve_front(
                    llp,
                    s.evolve_settings(key, defender, s.evolve_seed(round, k))?,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let problem = DefenderProblem::new(&llps, &keys, &fronts, &s.honest_starts)?;
        let mut nsga = tuning_run(s, round)?;
        while !nsga.is_done() {
            nsga.next_generation(&Parallel(&problem))?;
        }
        let front = tuning_front(nsga.population());
        let tuned = choose(&front)
            .and_then(|k| front.get(k).cloned())
            .ok_or("the defender's tuning front is empty")?;
        let r = Round {
            round,
            defender,
            invader: InvaderSide::of(&fronts)?,
            before: problem.score(defender),
            tuning_front: front,
            held_out_honest_stopped: Some(problem.held_out_honest_stopped(tuned.defender)),
            tuned,
            wall_s: t0.elapsed().as_secs_f64(),
        };
        if !a.quiet {
            eprintln!(
                "round {round}: against {defender} the invader invades in {}/{} cases ({}/{} members); tuned {} stops {:.3} of them and {:.3} of the non-deceptive ({:.3} from held-out starts) ({:.1} s)",
                r.invader.cases_invaded,
                r.invader.cases,
                r.invader.members_invading,
                r.invader.members,
                r.tuned.defender,
                r.tuned.score.deceptive_stopped,
                r.tuned.score.honest_stopped,
                r.held_out_honest_stopped.unwrap_or(0.0),
                r.wall_s
            );
        }
        file.rounds.push(r);
        write_atomic(&path, file.to_json().as_bytes())?;
    }
    write_atomic(&a.out.join("arms-race.svg"), file.figure().as_bytes())?;
    if a.json {
        println!("{}", file.to_json());
    } else {
        print!("{}", file.table_md());
    }
    Ok(())
}
