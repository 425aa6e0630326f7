//! `feint play` and `feint front`: one shipped game, one shipped front.

use std::path::PathBuf;

use feint::belief::Defender;
use feint::deception::explain::{explain, ControllerFiring};
use feint::deception::front::FrontFile;
use feint::deception::starts::StartText;
use feint::deception::{play_from, Case, InputSet, InvaderHlp};
use feint::experiment::select::select_members;
use feint::game::{Goal, Speeds, Start};

use crate::policies::{load_front, load_front_for, load_llp, load_robust_front, DEFAULT_POLICIES};

/// One game of the shipped policies: the case and the invader.
#[derive(clap::Args)]
pub struct GameArgs {
    #[arg(long, value_parser = Speeds::parse)]
    speeds: Speeds,
    /// The invader's true goal: 1, 2 or 3.
    #[arg(long, value_parser = Goal::parse)]
    goal: Goal,
    /// HLP input set: 1, 2 or 3 (with the shipped front of that case).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3), required_unless_present = "non_deceptive", conflicts_with = "non_deceptive")]
    input: Option<u8>,
    /// Front member (0-based, as the front is sorted); default: the Table 3 selection.
    #[arg(long, requires = "input", conflicts_with = "non_deceptive")]
    member: Option<usize>,
    /// The invader always heads for its true goal.
    #[arg(long)]
    non_deceptive: bool,
    /// The defender's belief model, NAME[:k=v,...]: distance-decrease (the paper's),
    /// smoothed[:tau=S], bayes[:kappa=K] or guard.
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease")]
    defender: Defender,
    /// Take the invader's front from the fronts evolved against this defender
    /// (<policies>/fronts/<defender>/); default: the paper's defender's, <policies>/fronts.
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease", requires = "input")]
    evolved_against: Defender,
    /// Take the invader from the shipped robust front (<policies>/fronts/robust/, evolved
    /// over many starts); default member: the one with the highest training invasion rate.
    #[arg(long, requires = "input", conflicts_with = "evolved_against")]
    robust: bool,
    /// Where the game starts: drawn, DIST:SEED (box:7, field:7, hard-box:7: the first
    /// start `feint evolve --start-dist DIST --start-seed SEED` trains on) or `paper`, or
    /// explicit, xI,yI,hI,xD,yD,hD (headings in radians); default: the paper's test start.
    #[arg(long, value_parser = StartText::parse, allow_hyphen_values = true)]
    start: Option<StartText>,
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
}

impl GameArgs {
    /// The start of this game in `case`.
    fn start(&self, case: &Case) -> Result<Start, String> {
        match self.start {
            None => Ok(Start::test(case.true_goal)),
            Some(t) => Ok(t.poses(case)?.start(case.true_goal)),
        }
    }

    fn case_and_hlp(&self) -> Result<(Case, InvaderHlp), String> {
        let llp = load_llp(&self.policies, self.speeds)?;
        let case = Case::from_rule_base(&llp, self.goal).with_defender(self.defender);
        let hlp = match self.input {
            None => InvaderHlp::NonDeceptive,
            Some(input) => {
                let goal = self.goal.number();
                let against = self.evolved_against;
                let front = if self.robust {
                    load_robust_front(&self.policies, self.speeds, goal, input)?
                } else {
                    load_front_for(&self.policies, against, self.speeds, goal, input)?
                };
                let k = match self.member {
                    Some(k) => k,
                    None if self.robust => front.most_invading(),
                    None => selected_member_for(&self.policies, against, self.speeds, goal, input)?,
                };
                InvaderHlp::fuzzy(InputSet::from_number(input)?, front.genes(k)?)?
            }
        };
        Ok((case, hlp))
    }
}

#[derive(clap::Args)]
pub struct PlayArgs {
    #[command(flatten)]
    game: GameArgs,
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
    selected_member_for(policies, Defender::DistanceDecrease, speeds, goal, input)
}

/// [`selected_member`] among the fronts evolved against `defender`.
pub fn selected_member_for(
    policies: &std::path::Path,
    defender: Defender,
    speeds: Speeds,
    goal: u8,
    input: u8,
) -> Result<usize, String> {
    let fronts: Vec<FrontFile> = (1..=3)
        .map(|i| load_front_for(policies, defender, speeds, goal, i))
        .collect::<Result<_, _>>()?;
    let refs: Vec<&[feint::deception::front::Member]> =
        fronts.iter().map(|f| f.members.as_slice()).collect();
    Ok(select_members(&refs)[(input - 1) as usize])
}

pub fn play_cmd(a: PlayArgs) -> Result<(), String> {
    let (case, hlp) = a.game.case_and_hlp()?;
    let start = a.game.start(&case)?;
    let r = play_from(&case, &start, &hlp, true);
    if a.json {
        let v = serde_json::json!({
            "defender": case.defender.to_string(),
            "start": start_array(&start),
            "outcome": r.outcome.name(),
            "time_s": r.steps as f64 * feint::game::DT,
            "goal_changes": r.goal_changes,
            "terminal_distance": r.terminal_distance,
            "objectives": r.objectives,
            "trajectory": r.trajectory,
            // One row per trajectory row for a defender that keeps a posterior (bayes).
            "posterior": (!r.posterior.is_empty()).then_some(&r.posterior),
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

/// `[xI, yI, hI, xD, yD, hD]` of a start.
fn start_array(s: &Start) -> [f64; 6] {
    let (i, d) = (&s.invader, &s.defender);
    [i.pos.x, i.pos.y, i.heading, d.pos.x, d.pos.y, d.heading]
}

#[derive(clap::Args)]
pub struct FrontArgs {
    #[arg(long, value_parser = Speeds::parse)]
    speeds: Speeds,
    #[arg(long, value_parser = Goal::parse)]
    goal: Goal,
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3))]
    input: u8,
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    #[arg(long)]
    json: bool,
}

pub fn front_cmd(a: FrontArgs) -> Result<(), String> {
    let goal = a.goal.number();
    let f = load_front(&a.policies, a.speeds, goal, a.input)?;
    let selected = selected_member(&a.policies, a.speeds, goal, a.input)?;
    let hv = f.hypervolume.last().copied().unwrap_or(0.0);
    if a.json {
        let objectives: Vec<[f64; 2]> = f.members.iter().map(|m| m.pair()).collect();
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

#[derive(clap::Args)]
pub struct ExplainArgs {
    #[command(flatten)]
    game: GameArgs,
    /// The instant, in game seconds (one step is 0.1 s): the row of `feint play --json`
    /// at that time.
    #[arg(long, default_value_t = 0.0)]
    t: f64,
    #[arg(long)]
    json: bool,
}

/// The fuzzy rules firing in every controller at one instant of a shipped game (the
/// playground's rules overlay, natively): `deception::explain` at a trajectory row.
pub fn explain_cmd(a: ExplainArgs) -> Result<(), String> {
    let (case, hlp) = a.game.case_and_hlp()?;
    let start = a.game.start(&case)?;
    let r = play_from(&case, &start, &hlp, true);
    let last = r.trajectory.len() - 1;
    let end = last as f64 * feint::game::DT;
    if !(a.t.is_finite() && a.t >= 0.0 && a.t <= end + 1e-9) {
        return Err(format!(
            "--t must be a time from 0 to {end:.1} s (this game ends after {last} steps), got {}",
            a.t
        ));
    }
    let step = ((a.t / feint::game::DT).round() as usize).min(last);
    let row = r.trajectory[step];
    let e = explain(&case, &hlp, &row);
    let mut controllers = vec![
        ("invader_llp", &e.invader_llp, &case.invader_llp.grid),
        ("defender_llp", &e.defender_llp, &case.defender_llp.grid),
    ];
    if let (Some(h), InvaderHlp::Fuzzy { grid, .. }) = (&e.hlp, &hlp) {
        controllers.push(("hlp", h, grid));
    }
    let rules = |c: &ControllerFiring, grid: &feint::fuzzy::Grid| {
        (0..c.firing.len)
            .map(|j| {
                (
                    c.firing.rules[j],
                    grid.rule_cell(c.firing.rules[j]),
                    c.firing.phi[j],
                    c.consequents[j],
                )
            })
            .collect::<Vec<_>>()
    };
    if a.json {
        let v = serde_json::json!({
            "t": step as f64 * feint::game::DT,
            "step": step,
            "row": row,
            "hlp_goal": e.hlp_goal + 1,
            "controllers": controllers.iter().map(|(name, c, grid)| serde_json::json!({
                "name": name,
                "inputs": c.inputs,
                "output": c.output,
                "rules": rules(c, grid).iter().map(|(rule, cell, phi, w)| serde_json::json!({
                    "rule": rule, "cell": cell, "phi": phi, "consequent": w,
                })).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        });
        println!("{v}");
        return Ok(());
    }
    println!(
        "t = {:.1} s (step {step}): invader at ({:.2}, {:.2}) heads for G{}, defender at ({:.2}, {:.2}) believes G{}",
        step as f64 * feint::game::DT,
        row[1],
        row[2],
        row[7],
        row[4],
        row[5],
        row[8]
    );
    for (name, c, grid) in &controllers {
        let what = if *name == "hlp" {
            format!("output {:.3} -> G{}", c.output, e.hlp_goal + 1)
        } else {
            format!("steering {:.4} rad (before clipping)", c.output)
        };
        println!(
            "\n{name}: inputs [{}], {what}",
            c.inputs.map(|x| format!("{x:.3}")).join(", ")
        );
        println!(
            "  {:>6}  {:<14} {:>7}  consequent",
            "rule", "triangles", "phi"
        );
        let mut rs = rules(c, grid);
        rs.sort_by(|a, b| b.2.total_cmp(&a.2));
        for (rule, cell, phi, w) in rs {
            let cell: Vec<String> = cell.iter().map(|i| format!("T{}", i + 1)).collect();
            println!("  {rule:>6}  {:<14} {phi:>7.4}  {w:.4}", cell.join(" "));
        }
    }
    Ok(())
}
