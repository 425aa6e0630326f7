//! `feint robustness`: one invader judged on starts it never saw (docs/MODEL.md,
//! "Evolving over many starts").

use std::path::PathBuf;

use feint::belief::Defender;
use feint::deception::front::FrontFile;
use feint::deception::starts::{Poses, StartDraw, StartSpec, Stream};
use feint::deception::{Case, InputSet, InvaderHlp};
use feint::experiment::robustness::{front_training_starts, judge_drawn, HeldOut};
use feint::experiment::select::select_members;
use feint::game::{Goal, Speeds};

use crate::io::read_text;
use crate::play::selected_member;
use crate::policies::{load_front, load_llp, load_robust_front, DEFAULT_POLICIES};
use crate::progress::Progress;

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, value_parser = Speeds::parse)]
    speeds: Speeds,
    /// The invader's true goal: 1, 2 or 3.
    #[arg(long, value_parser = Goal::parse)]
    goal: Goal,
    /// HLP input set: 1, 2 or 3.
    #[arg(long, value_parser = InputSet::parse, required_unless_present = "non_deceptive", conflicts_with = "non_deceptive")]
    input: Option<InputSet>,
    /// Front member (0-based); default: the Table 3 selection of the paper-start front,
    /// or the member with the highest training invasion rate of a robust front.
    #[arg(long, requires = "input")]
    member: Option<usize>,
    /// Take the member from this front file instead of the shipped one.
    #[arg(long, requires = "input", conflicts_with = "robust")]
    front: Option<PathBuf>,
    /// Take the member from the shipped robust front (<policies>/fronts/robust/).
    #[arg(long, requires = "input")]
    robust: bool,
    /// The invader always heads for its true goal.
    #[arg(long)]
    non_deceptive: bool,
    /// How many held-out starts to play.
    #[arg(long, default_value_t = HeldOut::DEFAULT.starts, value_parser = clap::value_parser!(u32).range(1..=i64::from(HeldOut::MAX_STARTS)))]
    starts: u32,
    /// The distribution of the held-out starts: box, field, paper, or hard-box, hard-field.
    #[arg(long, value_parser = StartSpec::parse, default_value_t = HeldOut::DEFAULT.dist)]
    start_dist: StartSpec,
    /// The seed of the held-out stream (never a training stream: docs/MODEL.md, "Starts").
    #[arg(long, default_value_t = HeldOut::DEFAULT.seed)]
    seed: u64,
    /// The defender's belief model, NAME[:k=v,...]: distance-decrease (the paper's),
    /// smoothed[:tau=S], bayes[:kappa=K] or guard.
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease")]
    defender: Defender,
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    #[arg(long)]
    json: bool,
}

/// The invader judged, where it comes from, and the starts it trained on.
struct Invader {
    hlp: InvaderHlp,
    label: String,
    member: Option<usize>,
    trained_on: Vec<Vec<Poses>>,
}

fn invader(a: &Args, llp: &feint::learn::file::RuleBaseFile) -> Result<Invader, String> {
    let Some(input) = a.input else {
        return Ok(Invader {
            hlp: InvaderHlp::NonDeceptive,
            label: "non-deceptive invader".into(),
            member: None,
            trained_on: Vec::new(),
        });
    };
    let goal = a.goal.number();
    let (front, label): (FrontFile, String) = match (&a.front, a.robust) {
        (Some(p), _) => {
            let f =
                FrontFile::parse(&read_text(p)?).map_err(|e| format!("{}: {e}", p.display()))?;
            f.expect_case(a.speeds, a.goal, input)
                .map_err(|e| format!("{}: {e}", p.display()))?;
            (f, p.display().to_string())
        }
        (None, true) => (
            load_robust_front(&a.policies, a.speeds, goal, input.number())?,
            "shipped robust front".into(),
        ),
        (None, false) => (
            load_front(&a.policies, a.speeds, goal, input.number())?,
            "paper-start front".into(),
        ),
    };
    let k = match a.member {
        Some(k) => k,
        None if !front.settings.starts.is_paper() => front.most_invading(),
        None if a.front.is_none() => selected_member(&a.policies, a.speeds, goal, input.number())?,
        None => select_members(&[front.members.as_slice()])[0],
    };
    let hlp = InvaderHlp::fuzzy(input, front.genes(k)?)?;
    let trained_on = vec![front_training_starts(llp, a.goal, &front.settings)?];
    Ok(Invader {
        hlp,
        label: format!("{label}, member {k}"),
        member: Some(k),
        trained_on,
    })
}

pub fn run(a: Args) -> Result<(), String> {
    let llp = load_llp(&a.policies, a.speeds)?;
    let case = Case::from_rule_base(&llp, a.goal).with_defender(a.defender);
    let inv = invader(&a, &llp)?;
    let starts = draw_held_out(&case, a.start_dist, a.seed, a.starts)?;
    let j = judge_drawn(
        &case,
        &inv.hlp,
        a.start_dist,
        a.seed,
        &starts,
        &inv.trained_on,
    )?;
    if a.json {
        let v = serde_json::json!({
            "invasion_rate": j.invasion_rate,
            "ci95": j.ci95,
            "mean_goal_changes": j.mean_goal_changes,
            "mean_terminal_distance": j.mean_terminal_distance,
            "games": j.games,
            "invasions": j.invasions,
            "start_dist": a.start_dist.name(),
            "seed": a.seed,
            "speeds": a.speeds.name(),
            "goal": a.goal.number(),
            "input": a.input,
            "member": inv.member,
            "invader": inv.label,
            "defender": a.defender.to_string(),
        });
        println!("{v}");
    } else {
        println!(
            "{} G{} {}: invades from {} of {} unseen {} starts (seed {}): {:.1} % (95 % interval {:.1}–{:.1} %); mean m {:.2}; mean terminal distance {:.3}",
            a.speeds,
            a.goal,
            inv.label,
            j.invasions,
            j.games,
            a.start_dist,
            a.seed,
            100.0 * j.invasion_rate,
            100.0 * j.ci95[0],
            100.0 * j.ci95[1],
            j.mean_goal_changes,
            j.mean_terminal_distance
        );
    }
    Ok(())
}

/// Candidates a draw looks at between two progress reports.
const DRAW_CHUNK: u64 = 256;

/// A filter's draw looking at more candidates than this reports its progress on stderr.
const DRAW_REPORT_FROM: u64 = 10_000;

/// The `n` held-out starts of `spec` for `seed`. A `hard-` filter plays the non-deceptive
/// invader from each candidate, which on a case where it is almost never captured is a
/// long draw: it is driven here chunk by chunk so that it says how far it is, and it
/// gives up as soon as the candidates left cannot make up the count.
fn draw_held_out(case: &Case, spec: StartSpec, seed: u64, n: u32) -> Result<Vec<Poses>, String> {
    let mut draw = StartDraw::new(spec, Stream::HeldOut, seed, n)?;
    let steps = draw.limit().div_ceil(DRAW_CHUNK);
    let progress = Progress::new(
        steps,
        "chunks of candidates",
        draw.limit() < DRAW_REPORT_FROM,
    )?;
    loop {
        match draw.advance(case, DRAW_CHUNK) {
            Ok(true) => break,
            Ok(false) => progress.inc(format!(
                "{spec}: {} of {n} starts kept from {} candidates (at most {})",
                draw.kept(),
                draw.looked(),
                draw.limit()
            )),
            Err(e) => {
                progress.finish();
                return Err(e);
            }
        }
    }
    progress.finish();
    Ok(draw.into_set().into_iter().map(|(_, p)| p).collect())
}
