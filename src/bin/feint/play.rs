//! `feint play` and `feint front`: one shipped game, one shipped front.

use std::path::PathBuf;

use feint::deception::front::FrontFile;
use feint::deception::{play, InputSet, InvaderHlp};
use feint::experiment::evolve::case_for;
use feint::experiment::select::select_members;
use feint::game::Speeds;

use crate::policies::{load_front, load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct PlayArgs {
    #[arg(long, value_parser = Speeds::parse)]
    speeds: Speeds,
    /// The invader's true goal: 1, 2 or 3.
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3))]
    goal: u8,
    /// HLP input set: 1, 2 or 3 (with the shipped front of that case).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3), required_unless_present = "non_deceptive", conflicts_with = "non_deceptive")]
    input: Option<u8>,
    /// Front member (0-based, sorted by goal changes); default: the Table 3 selection.
    #[arg(long, requires = "input")]
    member: Option<usize>,
    /// The invader always heads for its true goal.
    #[arg(long)]
    non_deceptive: bool,
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    #[arg(long)]
    json: bool,
}

/// The Table 3 selection of a case's front, from the three shipped fronts of its goal.
pub fn selected_member(
    policies: &std::path::Path,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> Result<usize, String> {
    let fronts: Vec<FrontFile> = (1..=3)
        .map(|i| load_front(policies, speeds, goal, i))
        .collect::<Result<_, _>>()?;
    let refs: Vec<&[feint::deception::front::Member]> =
        fronts.iter().map(|f| f.members.as_slice()).collect();
    Ok(select_members(&refs)[(input - 1) as usize])
}

pub fn play_cmd(a: PlayArgs) -> Result<(), String> {
    let llp = load_llp(&a.policies, a.speeds)?;
    let case = case_for(&llp, a.goal)?;
    let hlp = match a.input {
        None => InvaderHlp::NonDeceptive,
        Some(input) => {
            let front = load_front(&a.policies, a.speeds, a.goal, input)?;
            let k = match a.member {
                Some(k) => k,
                None => selected_member(&a.policies, a.speeds, a.goal, input)?,
            };
            InvaderHlp::fuzzy(InputSet::from_number(input)?, front.genes(k)?)?
        }
    };
    let r = play(&case, &hlp, true);
    if a.json {
        let v = serde_json::json!({
            "outcome": r.outcome.name(),
            "time_s": r.steps as f64 * feint::game::DT,
            "goal_changes": r.goal_changes,
            "terminal_distance": r.terminal_distance,
            "objectives": r.objectives,
            "trajectory": r.trajectory,
        });
        println!("{v}");
    } else {
        println!(
            "{} after {:.1} s; {} goal changes; terminal distance {:.3}; objectives [{}, {:.4}]",
            r.outcome.name(),
            r.steps as f64 * feint::game::DT,
            r.goal_changes,
            r.terminal_distance,
            r.objectives[0],
            r.objectives[1]
        );
    }
    Ok(())
}

#[derive(clap::Args)]
pub struct FrontArgs {
    #[arg(long, value_parser = Speeds::parse)]
    speeds: Speeds,
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3))]
    goal: u8,
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3))]
    input: u8,
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    #[arg(long)]
    json: bool,
}

pub fn front_cmd(a: FrontArgs) -> Result<(), String> {
    let f = load_front(&a.policies, a.speeds, a.goal, a.input)?;
    let selected = selected_member(&a.policies, a.speeds, a.goal, a.input)?;
    let hv = f.hypervolume.last().copied().unwrap_or(0.0);
    if a.json {
        let objectives: Vec<[f64; 2]> = f.members.iter().map(|m| m.objectives).collect();
        println!(
            "{}",
            serde_json::json!({"hypervolume": hv, "objectives": objectives, "selected": selected})
        );
    } else {
        println!(
            "{} G{} input {}: normalised hypervolume {hv:.4}, {} members",
            a.speeds,
            a.goal,
            a.input,
            f.members.len()
        );
        for (k, m) in f.members.iter().enumerate() {
            println!(
                "{}{k:>3}  f1 = {:>4}  f2 = {:.4}",
                if k == selected { "*" } else { " " },
                m.objectives[0],
                m.objectives[1]
            );
        }
    }
    Ok(())
}
