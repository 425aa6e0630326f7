//! `feint play` and `feint front`: one shipped game, one shipped front.

use std::path::PathBuf;

use feint::belief::Defender;
use feint::deception::explain::{explain, ControllerFiring};
use feint::deception::front::FrontFile;
use feint::deception::replay::{
    against_models, observe, play as play_replay, pretended_goals, summarise, FrontKind, Invader,
    Mode, Replay, ReplayFile,
};
use feint::deception::starts::{StartSpec, StartText};
use feint::deception::{play_from, Case, DeceptionResult, InputSet, InvaderHlp};
use feint::experiment::game_figure::replay_svg;
use feint::experiment::select::select_members;
use feint::game::{Goal, Speeds, Start};

use crate::io::{check_out_file, read_text, write_atomic};
use crate::policies::{load_front, load_front_for, load_llp, load_robust_front, DEFAULT_POLICIES};

/// One game of the shipped policies: the case and the invader, or a replay.
#[derive(clap::Args)]
pub struct GameArgs {
    #[arg(long, value_parser = Speeds::parse, required_unless_present = "replay")]
    speeds: Option<Speeds>,
    /// The invader's true goal: 1, 2 or 3.
    #[arg(long, value_parser = Goal::parse, required_unless_present = "replay")]
    goal: Option<Goal>,
    /// HLP input set: 1, 2 or 3 (with the shipped front of that case).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3), required_unless_present_any = ["non_deceptive", "replay"], conflicts_with = "non_deceptive")]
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
    /// Replay a game instead (any mode: watched, steered, the HLP played, defended): its
    /// text (R1_…, as the page's "Share this game" link carries it) or a file holding the
    /// text or a feint-replay JSON file (the page's "Download replay").
    #[arg(long, conflicts_with_all = ["speeds", "goal", "input", "member", "non_deceptive", "start", "robust", "defender", "evolved_against"])]
    replay: Option<String>,
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
}

/// A game played to its end, with what it was played from.
struct Played {
    case: Case,
    hlp: InvaderHlp,
    replay: Replay,
    result: DeceptionResult,
    /// Whether it was replayed (`--replay`) rather than described by flags.
    replayed: bool,
}

impl GameArgs {
    /// The replay `--replay` gives: a text, or a file of a text or a feint-replay file
    /// (whose recorded outcome is returned to be checked).
    fn read_replay(text: &str) -> Result<(Replay, Option<ReplayFile>), String> {
        let t = text.trim();
        let looks_like_text = t.starts_with('R') && t.contains('_') && !t.contains('/');
        let path = std::path::Path::new(t);
        if looks_like_text || !path.exists() {
            return Replay::decode(t).map(|r| (r, None)).map_err(|e| {
                if looks_like_text {
                    format!("--replay: {e}")
                } else {
                    format!("--replay: {t:?} is neither a file nor a replay text ({e})")
                }
            });
        }
        let content = read_text(path)?;
        let in_file = |e: String| format!("{}: {e}", path.display());
        if content.trim_start().starts_with('{') {
            let (f, r) = ReplayFile::parse(&content).map_err(in_file)?;
            Ok((r, Some(f)))
        } else {
            Ok((Replay::decode(&content).map_err(in_file)?, None))
        }
    }

    /// The invader a replay names, loaded from the shipped fronts.
    fn replay_invader(&self, r: &Replay) -> Result<InvaderHlp, String> {
        match r.invader {
            Invader::NonDeceptive => Ok(InvaderHlp::NonDeceptive),
            Invader::Evolved {
                input,
                front,
                member,
                against,
            } => {
                let (goal, i) = (r.goal.number(), input.number());
                let f = match front {
                    FrontKind::Paper => load_front_for(&self.policies, against, r.speeds, goal, i)?,
                    FrontKind::Robust => load_robust_front(&self.policies, r.speeds, goal, i)?,
                };
                let genes = f
                    .genes(member as usize)
                    .map_err(|e| format!("the replay's invader: {e}"))?;
                InvaderHlp::fuzzy(input, genes)
            }
        }
    }

    /// Play the game: the one `--replay` holds, or the one the flags describe (a watched
    /// game, whose replay is made from the flags).
    fn play(&self) -> Result<Played, String> {
        if let Some(text) = &self.replay {
            let (replay, file) = Self::read_replay(text)?;
            let llp = load_llp(&self.policies, replay.speeds)?;
            let case = Case::from_rule_base(&llp, replay.goal).with_defender(replay.defender);
            let hlp = self.replay_invader(&replay)?;
            let rec = play_replay(&replay, case.clone(), hlp.clone())?;
            let result = rec.result().ok_or("the replayed game did not end")?;
            if let Some(f) = file {
                f.check(&result)?;
            }
            return Ok(Played {
                case,
                hlp,
                replay,
                result,
                replayed: true,
            });
        }
        let (case, hlp, invader) = self.case_and_hlp()?;
        let start = self.start(&case)?;
        let result = play_from(&case, &start, &hlp, true);
        let replay = Replay::new(
            Mode::Watch,
            case.speeds,
            Goal::ALL[case.true_goal],
            invader,
            case.defender,
            self.start.unwrap_or(StartText::Drawn {
                spec: StartSpec::PAPER,
                seed: 0,
            }),
            0,
        );
        Ok(Played {
            case,
            hlp,
            replay,
            result,
            replayed: false,
        })
    }

    /// The start of this game in `case`.
    fn start(&self, case: &Case) -> Result<Start, String> {
        match self.start {
            None => Ok(Start::test(case.true_goal)),
            Some(t) => Ok(t.poses(case)?.start(case.true_goal)),
        }
    }

    /// The case, the invader and how a replay names it.
    fn case_and_hlp(&self) -> Result<(Case, InvaderHlp, Invader), String> {
        let (Some(speeds), Some(goal)) = (self.speeds, self.goal) else {
            return Err("a game needs --speeds and --goal, or --replay".into());
        };
        let llp = load_llp(&self.policies, speeds)?;
        let case = Case::from_rule_base(&llp, goal).with_defender(self.defender);
        let (hlp, invader) = match self.input {
            None => (InvaderHlp::NonDeceptive, Invader::NonDeceptive),
            Some(input) => {
                let g = goal.number();
                let against = self.evolved_against;
                let front = if self.robust {
                    load_robust_front(&self.policies, speeds, g, input)?
                } else {
                    load_front_for(&self.policies, against, speeds, g, input)?
                };
                let k = match self.member {
                    Some(k) => k,
                    None if self.robust => front.most_invading(),
                    None => selected_member_for(&self.policies, against, speeds, g, input)?,
                };
                let set = InputSet::from_number(input)?;
                let invader = Invader::Evolved {
                    input: set,
                    front: if self.robust {
                        FrontKind::Robust
                    } else {
                        FrontKind::Paper
                    },
                    member: u32::try_from(k).map_err(|_| format!("--member {k} is too large"))?,
                    against,
                };
                (InvaderHlp::fuzzy(set, front.genes(k)?)?, invader)
            }
        };
        Ok((case, hlp, invader))
    }
}

#[derive(clap::Args)]
pub struct PlayArgs {
    #[command(flatten)]
    game: GameArgs,
    #[arg(long)]
    json: bool,
    /// Write the game's replay to this file (feint-replay JSON, docs/FORMATS.md).
    #[arg(long)]
    save_replay: Option<PathBuf>,
    /// Write the game's figure to this file: the paths and the goals over time, in the
    /// style of the paper's Figs 8-13 (the page's "Download figure").
    #[arg(long)]
    svg: Option<PathBuf>,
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
    for path in [&a.save_replay, &a.svg].into_iter().flatten() {
        check_out_file(path)?;
    }
    let p = a.game.play()?;
    let r = &p.result;
    let start = p.replay.start_in(&p.case)?;
    let models = Defender::all_default();
    let observers = observe(&r.trajectory, p.case.speeds, &models);
    if let Some(path) = &a.save_replay {
        write_atomic(path, ReplayFile::new(&p.replay, r).to_json().as_bytes())?;
    }
    if let Some(path) = &a.svg {
        write_atomic(path, replay_svg(&p.replay, r).as_bytes())?;
    }
    if a.json {
        let mut v = serde_json::json!({
            "defender": p.case.defender.to_string(),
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
        if p.replayed {
            let goal = p.replay.goal;
            let beliefs: Vec<u8> = r.trajectory.iter().map(|t| t[8] as u8).collect();
            let summary = |b: &[u8]| {
                let s = summarise(&r.trajectory, b, goal);
                serde_json::json!({"settled_at_s": s.settled_at, "pretended_share": s.pretended_share})
            };
            let mut obs = serde_json::Map::new();
            let mut sums = serde_json::Map::new();
            sums.insert("game".into(), summary(&beliefs));
            for (d, b) in models.iter().zip(&observers) {
                obs.insert(d.to_string(), serde_json::json!(b));
                sums.insert(d.to_string(), summary(b));
            }
            let extra = serde_json::json!({
                "mode": p.replay.mode.name(),
                "replay": p.replay.encode(),
                "true_goal": goal.number(),
                "pretended_goals": pretended_goals(&r.trajectory, goal),
                "observers": obs,
                "beliefs": sums,
                // What the same invader does from the same start against each model
                // defender, when the invader is not the human.
                "against_models": (!matches!(p.replay.mode, Mode::Steer | Mode::Hlp)).then(|| {
                    models.iter().zip(against_models(&p.case, &start, &p.hlp, &models)).map(|(d, g)| serde_json::json!({
                        "defender": d.to_string(),
                        "outcome": g.outcome.name(),
                        "goal_changes": g.goal_changes,
                        "terminal_distance": g.terminal_distance,
                    })).collect::<Vec<_>>()
                }),
            });
            if let (Some(v), serde_json::Value::Object(e)) = (v.as_object_mut(), extra) {
                v.extend(e);
            }
        }
        println!("{v}");
    } else {
        println!(
            "{}{} after {:.1} s; {} goal changes; terminal distance {:.3}; objectives [{}, {:.4}]",
            if p.replayed {
                format!("{} game: ", p.replay.mode.name())
            } else {
                String::new()
            },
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
    let Played {
        case,
        hlp,
        result: r,
        ..
    } = a.game.play()?;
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
