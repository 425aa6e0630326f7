//! `feint repro`: every table and figure of the paper, for all 27 cases, into one folder.

use std::path::PathBuf;
use std::time::Instant;

use indicatif::ProgressBar;

use feint::belief::Defender;
use feint::deception::front::{FrontFile, Member};
use feint::deception::settings::Preset;
use feint::deception::{play, Case, InputSet, InvaderHlp, PENALTY};
use feint::experiment::capture::{capture_cases, CaptureCase, CAPTURE_TOLERANCE};
use feint::experiment::deceivability::{self, Story, StudyFile};
use feint::experiment::llp::play_single_goal;
use feint::experiment::narrated;
use feint::experiment::report;
use feint::experiment::select::select_members;
use feint::game::{Goal, Outcome, Speeds};

use crate::evolve::{evolve, Args as EvolveArgs};
use crate::io::write_atomic;
use crate::policies::{front_path_for, load_front_for, load_llp, DEFAULT_POLICIES};

#[derive(clap::Args)]
pub struct Args {
    /// A small budget (population 24, 6 generations) for tests.
    #[arg(long)]
    quick: bool,
    /// Output folder: REPORT.md, results.json, figures/*.svg, fronts/*.json (created,
    /// with any missing parents).
    #[arg(long)]
    out: PathBuf,
    /// Folder with the LLP files (and the fronts, with --use-shipped-fronts).
    #[arg(long, default_value = DEFAULT_POLICIES)]
    policies: PathBuf,
    /// Report on the fronts in <policies>/fronts instead of evolving new ones.
    #[arg(long)]
    use_shipped_fronts: bool,
    /// Override the population (default: the paper's 1000, or 24 with --quick).
    #[arg(long)]
    pop: Option<u32>,
    /// Override the generations (default: the paper's 400, or 6 with --quick).
    #[arg(long)]
    gens: Option<u32>,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The deceivability study to report on (`feint study deceivability`); its section
    /// says how to make it when the file is missing. Calibration files
    /// (`feint study calibrate`) beside it are reported too.
    #[arg(long, default_value = DEFAULT_STUDY)]
    study: PathBuf,
    /// The defender every game is played against and every front evolved against,
    /// NAME[:k=v,...]; its fronts are <policies>/fronts/<defender>/ with
    /// --use-shipped-fronts, and are written to <out>/fronts/<defender>/.
    #[arg(long, value_parser = Defender::parse, default_value = "distance-decrease")]
    defender: Defender,
    /// The arms race to report on (`feint study arms-race`); its section says how to make
    /// it when the file is missing.
    #[arg(long, default_value = DEFAULT_ARMS_RACE)]
    arms_race: PathBuf,
}

/// The transfer matrix of the shipped fronts (`feint study transfer`), with the budget of
/// the runs against each defender, read from their files.
fn transfer_section(
    md: &mut String,
    policies: &std::path::Path,
    figs: &std::path::Path,
) -> Result<(), String> {
    let defenders = Defender::all_default();
    let cells = crate::study::transfer_matrix(policies, &defenders)?;
    md.push_str(
        "\n## Transfer: deception evolved against one defender, played against another\n\n",
    );
    md.push_str("Rows: the defender the invader's fronts were evolved against; columns: the defender they play (docs/MODEL.md, Defenders). Each cell: the cases, of the 18 with equal and superior-invader speeds (3 goals x 3 input sets), in which some front member invades, and the mean normalised hypervolume of the replayed fronts. `feint study transfer` prints it.\n\n");
    md.push_str(&feint::experiment::transfer::matrix_md(&defenders, &cells));
    write_atomic(
        &figs.join("transfer-matrix.svg"),
        feint::experiment::transfer::heatmap_svg(&defenders, &cells).as_bytes(),
    )?;
    md.push_str("\nBudgets of the fronts (and the wall time of their 18 evolve runs, summed):");
    for d in defenders {
        let mut wall_s = 0.0;
        let mut budget = (0, 0);
        for s in feint::experiment::transfer::TRANSFER_SPEEDS {
            for goal in 1..=3u8 {
                for input in 1..=3u8 {
                    let f = load_front_for(policies, d, s, goal, input)?;
                    wall_s += f.wall_s;
                    budget = (f.settings.pop, f.settings.gens);
                }
            }
        }
        md.push_str(&format!(
            " `{d}` population {}, {} generations ({wall_s:.0} s);",
            budget.0, budget.1
        ));
    }
    md.pop();
    md.push_str(".\n\n![Transfer matrix](figures/transfer-matrix.svg)\n");
    Ok(())
}

/// Where the shipped study lives, beside the report.
const DEFAULT_STUDY: &str = "docs/repro/deceivability.json";
/// Where the shipped arms race lives, beside the report.
const DEFAULT_ARMS_RACE: &str = "docs/repro/arms-race.json";

/// The arms race's section, from its file (`feint study arms-race`), and its figure.
fn arms_race_section(
    md: &mut String,
    path: &std::path::Path,
    figs: &std::path::Path,
) -> Result<(), String> {
    use feint::experiment::arms_race::ArmsRaceFile;
    md.push_str("\n## The arms race: the invader evolves, the defender is tuned\n\n");
    if !path.exists() {
        md.push_str(&format!(
            "No arms-race file at `{}`: `feint study arms-race --out docs/repro` makes it.\n",
            path.display()
        ));
        return Ok(());
    }
    let f = ArmsRaceFile::parse(&crate::io::read_text(path)?)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    write_atomic(&figs.join("arms-race.svg"), f.figure().as_bytes())?;
    md.push_str(&f.section_md("figures/arms-race.svg"));
    Ok(())
}

fn idx(s: Speeds) -> usize {
    Speeds::ALL.iter().position(|&x| x == s).unwrap_or(0)
}

pub fn run(a: Args) -> Result<(), String> {
    crate::io::check_out_folder(&a.out)?;
    let t0 = Instant::now();
    let (pop, gens) = match (a.quick, a.pop, a.gens) {
        (_, Some(p), Some(g)) => (p, g),
        (true, p, g) => (p.unwrap_or(24), g.unwrap_or(6)),
        (false, p, g) => (
            p.unwrap_or(Preset::PAPER.pop),
            g.unwrap_or(Preset::PAPER.gens),
        ),
    };
    let figs = a.out.join("figures");
    let llps = Speeds::ALL
        .iter()
        .map(|&s| load_llp(&a.policies, s))
        .collect::<Result<Vec<_>, _>>()?;

    // Fig. 4: the capture test.
    let mut capture: Vec<CaptureCase> = Vec::new();
    let mut paths = Vec::new();
    for f in &llps {
        capture.extend(capture_cases(f));
        let (i, d) = f.controllers();
        for goal in 0..3 {
            let r = play_single_goal(f.speeds, &i, &d, goal);
            paths.push(
                r.path
                    .iter()
                    .map(|(p, q)| (p.x, p.y, q.x, q.y))
                    .collect::<Vec<_>>(),
            );
        }
    }
    write_atomic(
        &figs.join("fig4-capture-test.svg"),
        report::fig4(&capture, &paths).as_bytes(),
    )?;

    // Figs 5-6: the non-deceptive invader.
    let mut non_deceptive = Vec::new();
    for f in &llps {
        let games: Vec<_> = (1..=3u8)
            .map(|g| {
                let c = Case::from_rule_base(f, Goal::try_from(g)?).with_defender(a.defender);
                Ok::<_, String>((g, play(&c, &InvaderHlp::NonDeceptive, true)))
            })
            .collect::<Result<_, _>>()?;
        let refs: Vec<(u8, &_)> = games.iter().map(|(g, r)| (*g, r)).collect();
        let name = format!("fig5-6-non-deceptive-{}.svg", f.speeds.name());
        write_atomic(
            &figs.join(name),
            report::trajectories(&format!("Non-deceptive invader, {}", f.speeds), &refs).as_bytes(),
        )?;
        non_deceptive.push((f.speeds, games));
    }

    // Fig. 7 and Table 2: the fronts of all 27 cases.
    let mut fronts: Vec<Vec<Vec<FrontFile>>> = Vec::new();
    let pb = ProgressBar::hidden();
    for f in &llps {
        let mut per_goal = Vec::new();
        for goal in 1..=3u8 {
            let mut per_input = Vec::new();
            for input in 1..=3u8 {
                let front = if a.use_shipped_fronts {
                    load_front_for(&a.policies, a.defender, f.speeds, goal, input)?
                } else {
                    let out = front_path_for(&a.out, a.defender, f.speeds, goal, input);
                    let ea = EvolveArgs {
                        speeds: f.speeds,
                        goal: Goal::try_from(goal)?,
                        input,
                        pop,
                        gens,
                        seed: a.seed,
                        crossover: Preset::PAPER.crossover,
                        mutation: Preset::PAPER.mutation,
                        policies: a.policies.clone(),
                        out: out.clone(),
                        resume: false,
                        force: true,
                        no_checkpoint: true,
                        stop_after: None,
                        quiet: true,
                        starts: 1,
                        start_dist: feint::deception::starts::StartSpec::PAPER,
                        start_seed: 0,
                        objectives: feint::deception::settings::Objectives::Paper,
                        defender: a.defender,
                    };
                    let st = evolve(&ea, f, &pb)?;
                    let ff = st.front_file();
                    write_atomic(&out, crate::evolve::front_text(&st)?.as_bytes())?;
                    std::fs::remove_file(crate::evolve::checkpoint_path(&out)).ok();
                    eprintln!(
                        "{} G{goal} input {input}: HV {:.4}, {} members, {:.1} s",
                        f.speeds,
                        ff.hypervolume.last().copied().unwrap_or(0.0),
                        ff.members.len(),
                        ff.wall_s
                    );
                    ff
                };
                per_input.push(front);
            }
            per_goal.push(per_input);
        }
        fronts.push(per_goal);
    }
    let evolve_wall_s: f64 = fronts.iter().flatten().flatten().map(|f| f.wall_s).sum();
    let mut hv = [[[0.0; 3]; 3]; 3];
    let mut sel = [[[None; 3]; 3]; 3];
    let mut selected_idx = [[[0usize; 3]; 3]; 3];
    for (si, per_goal) in fronts.iter().enumerate() {
        let mut objs: [[Vec<[f64; 2]>; 3]; 3] = Default::default();
        for (g, per_input) in per_goal.iter().enumerate() {
            let refs: Vec<&[Member]> = per_input.iter().map(|f| f.members.as_slice()).collect();
            let chosen = select_members(&refs);
            for (i, f) in per_input.iter().enumerate() {
                hv[si][g][i] = f.hypervolume.last().copied().unwrap_or(0.0);
                objs[g][i] = f.members.iter().map(|m| m.pair()).collect();
                selected_idx[si][g][i] = chosen[i];
                sel[si][g][i] = f.members.get(chosen[i]).map(|m| m.pair());
            }
        }
        write_atomic(
            &figs.join(format!("fig7-fronts-{}.svg", Speeds::ALL[si].name())),
            report::fronts_figure(Speeds::ALL[si], &objs).as_bytes(),
        )?;
    }

    // Figs 8-13: the selected deceptive members played.
    let mut deceptive = Vec::new();
    for f in &llps {
        let si = idx(f.speeds);
        for input in 1..=3u8 {
            let mut games = Vec::new();
            for goal in 1..=3u8 {
                let front = &fronts[si][(goal - 1) as usize][(input - 1) as usize];
                let k = selected_idx[si][(goal - 1) as usize][(input - 1) as usize];
                let hlp = InvaderHlp::fuzzy(InputSet::from_number(input)?, front.genes(k)?)?;
                games.push((
                    goal,
                    k,
                    play(
                        &Case::from_rule_base(f, Goal::try_from(goal)?).with_defender(a.defender),
                        &hlp,
                        true,
                    ),
                ));
            }
            let refs: Vec<(u8, &_)> = games.iter().map(|(g, _, r)| (*g, r)).collect();
            let name = format!("fig8-13-deceptive-{}-input{input}.svg", f.speeds.name());
            write_atomic(
                &figs.join(name),
                report::trajectories(
                    &format!("Deceptive invader, {}, Input {input}", f.speeds),
                    &refs,
                )
                .as_bytes(),
            )?;
            deceptive.push((f.speeds, input, games));
        }
    }

    // REPORT.md and results.json.
    let mut md = String::new();
    md.push_str("# feint: reproduction report\n\n");
    // With the shipped fronts the report is a pure function of the files (docs/repro/ is
    // checked against it by a test), so it states the wall time of their evolve runs.
    let wall_s = if a.use_shipped_fronts {
        evolve_wall_s
    } else {
        t0.elapsed().as_secs_f64()
    };
    md.push_str(&format!(
        "Budget: population {pop}, {gens} generations (initial population = generation 1), seed {}; fronts {}.\n{} {:.1} s. LLPs from `{}`.\n\n",
        a.seed,
        if a.use_shipped_fronts { "loaded from the shipped files" } else { "evolved by this run" },
        if a.use_shipped_fronts {
            "Wall time of the 27 evolve runs (the shipped files' `wall_s`, summed):"
        } else {
            "Wall time of this run:"
        },
        wall_s,
        a.policies.display()
    ));
    if !a.defender.is_distance_decrease() {
        md.push_str(&format!(
            "Defender: `{}` (docs/MODEL.md, Defenders); fronts evolved and games played against it.\n\n",
            a.defender
        ));
    }
    md.push_str("## Fig. 4: capture test of the LLPs\n\n![Fig. 4](figures/fig4-capture-test.svg)\n\n| scenario | goal | outcome | capture point | optimal | error |\n|---|---|---|---|---|---|\n");
    for c in &capture {
        let pt =
            |p: Option<[f64; 2]>| p.map_or("–".into(), |p| format!("({:.2}, {:.2})", p[0], p[1]));
        md.push_str(&format!(
            "| {} | G{} | {} | {} | {} | {} |\n",
            c.speeds,
            c.goal,
            c.outcome.name(),
            pt(c.capture_point),
            pt(c.optimal_capture_point),
            c.distance_to_optimal
                .map_or("–".into(), |d| format!("{d:.3}"))
        ));
    }
    let pass = capture
        .iter()
        .filter(|c| c.passes(CAPTURE_TOLERANCE))
        .count();
    md.push_str(&format!("\n{pass}/9 captured within {CAPTURE_TOLERANCE} of the optimal capture point (paper: \"close\" in all cases).\n\n"));
    md.push_str("## Figs 5–6: the non-deceptive invader\n\nThe paper: captured in every case.\n\n| scenario | G1 | G2 | G3 |\n|---|---|---|---|\n");
    for (s, games) in &non_deceptive {
        md.push_str(&format!("| {s} |"));
        for (_, r) in games {
            md.push_str(&format!(
                " {} at {:.1} s |",
                r.outcome.name(),
                r.steps as f64 / 10.0
            ));
        }
        md.push('\n');
    }
    for s in Speeds::ALL {
        md.push_str(&format!(
            "\n![{s}](figures/fig5-6-non-deceptive-{}.svg)\n",
            s.name()
        ));
    }
    md.push_str("\n## Table 2: normalised hypervolume (reference (40, 1), divided by 40); bold where ours ≥ the paper's\n\n");
    md.push_str(&report::table2_md(&hv));
    for s in Speeds::ALL {
        md.push_str(&format!(
            "\n![Fig. 7 {s}](figures/fig7-fronts-{}.svg)\n",
            s.name()
        ));
    }
    md.push_str("\n## Table 3: selected members (f1 = goal changes, f2 = 1/terminal distance)\n\n");
    md.push_str("Selection rule (`experiment::select`, a knee rule): each front's knee is its invading member farthest from the line through its two extremes, objectives scaled to [0, 1] over the front (fewest changes with one or two invaders); then the knee m that the most of the three fronts have a member at (then the one closest to the knees, then the smaller) is taken on every front that has it, the others keep their knee.\n\n");
    md.push_str(&report::table3_md(&sel));
    md.push_str("\n## Figs 8–13: the selected deceptive members\n\n| scenario | input | G1 | G2 | G3 |\n|---|---|---|---|---|\n");
    let mut invasions = 0;
    for (s, input, games) in &deceptive {
        md.push_str(&format!("| {s} | {input} |"));
        for (_, k, r) in games {
            if r.outcome == Outcome::Invasion {
                invasions += 1;
            }
            md.push_str(&format!(
                " member {k}: {} at {:.1} s, m = {} |",
                r.outcome.name(),
                r.steps as f64 / 10.0,
                r.goal_changes
            ));
        }
        md.push('\n');
    }
    md.push_str(&format!(
        "\n{invasions}/27 selected deceptive members invade (the paper: most of its 18).\n"
    ));
    for (s, input, _) in &deceptive {
        md.push_str(&format!(
            "\n![{s} input {input}](figures/fig8-13-deceptive-{}-input{input}.svg)\n",
            s.name()
        ));
    }
    md.push_str("\n## Figs 8–13: the paper's narrated games and ours\n\n");
    md.push_str("The paper tells one game of each deception figure in words. Beside it, the shipped member of the same case whose game tells the same story: the same sequence of pretended goals, ending within 15 % of the paper's end time (at least 85 % of its last narrated time where it states no end); where no member does, the closest one (fewest edits to the goal sequence, then the closest end). Times in seconds; the belief is the defender's (eq. 13).\n\n");
    let papers = narrated::paper_stories();
    let mut ours = Vec::new();
    for p in &papers {
        let si = idx(p.speeds);
        let front = &fronts[si][(p.goal - 1) as usize][(p.input - 1) as usize];
        let case = Case::from_rule_base(&llps[si], Goal::try_from(p.goal)?);
        let mut games = Vec::new();
        for k in 0..front.members.len() {
            let hlp = InvaderHlp::fuzzy(InputSet::from_number(p.input)?, front.genes(k)?)?;
            let r = play(&case, &hlp, true);
            games.push(Story::of(&r.trajectory, r.outcome));
        }
        ours.push(games);
    }
    md.push_str(&narrated::table_md(&papers, &ours));

    md.push_str("\n## How deceivable is the defender\n\n");
    if a.study.exists() {
        let text = std::fs::read_to_string(&a.study)
            .map_err(|e| format!("cannot read {}: {e}", a.study.display()))?;
        let study = StudyFile::parse(&text).map_err(|e| format!("{}: {e}", a.study.display()))?;
        write_atomic(
            &figs.join("deceivability.svg"),
            deceivability::figure(&study).as_bytes(),
        )?;
        md.push_str(&deceivability::study_md(
            &study,
            "figures/deceivability.svg",
        ));
        md.push_str(&calibration_md(&a.study)?);
    } else {
        md.push_str(&format!(
            "No study file at `{}`: `feint study deceivability --speeds equal,superior-invader --out docs/repro` makes it.\n",
            a.study.display()
        ));
    }
    if a.use_shipped_fronts && a.defender.is_distance_decrease() {
        transfer_section(&mut md, &a.policies, &figs)?;
    }
    arms_race_section(&mut md, &a.arms_race, &figs)?;
    write_atomic(&a.out.join("REPORT.md"), md.as_bytes())?;

    let results = serde_json::json!({
        "budget": {"pop": pop, "gens": gens, "seed": a.seed, "shipped_fronts": a.use_shipped_fronts},
        "capture_test": capture,
        "non_deceptive": non_deceptive.iter().flat_map(|(s, games)| games.iter().map(move |(g, r)| serde_json::json!({
            "speeds": s.name(), "goal": g, "outcome": r.outcome.name(), "time_s": r.steps as f64 / 10.0,
            "terminal_distance": r.terminal_distance}))).collect::<Vec<_>>(),
        "cases": fronts.iter().enumerate().flat_map(|(si, per_goal)| per_goal.iter().enumerate().flat_map(move |(g, per_input)| per_input.iter().enumerate().map(move |(i, f)| serde_json::json!({
            "speeds": Speeds::ALL[si].name(), "goal": g + 1, "input": i + 1,
            "hypervolume": f.hypervolume.last().copied().unwrap_or(0.0),
            "paper_hypervolume": feint::experiment::paper::table2(Speeds::ALL[si]).map(|t| t[g][i]),
            "front": f.members.iter().map(|m| m.pair()).filter(|o| o[0] < PENALTY).collect::<Vec<_>>(),
            "evaluations": f.evaluations, "wall_s": f.wall_s,
        })))).collect::<Vec<_>>(),
        "deceptive": deceptive.iter().flat_map(|(s, input, games)| games.iter().map(move |(g, k, r)| serde_json::json!({
            "speeds": s.name(), "goal": g, "input": input, "member": k, "outcome": r.outcome.name(),
            "goal_changes": r.goal_changes, "terminal_distance": r.terminal_distance, "objectives": r.objectives,
            "time_s": r.steps as f64 / 10.0}))).collect::<Vec<_>>(),
        "wall_s": wall_s,
    });
    write_atomic(
        &a.out.join("results.json"),
        serde_json::to_string_pretty(&results)
            .map_err(|e| e.to_string())?
            .as_bytes(),
    )?;
    eprintln!(
        "wrote {} ({:.1} s)",
        a.out.join("REPORT.md").display(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The calibration files (`feint study calibrate`) beside the study, as the report's
/// paragraph on the paper-calibrated LLPs.
fn calibration_md(study: &std::path::Path) -> Result<String, String> {
    let dir = study.parent().unwrap_or(std::path::Path::new("."));
    let mut s = String::new();
    for sp in [Speeds::Equal, Speeds::SuperiorInvader] {
        let p = dir.join(format!("calibration-{}.json", sp.name()));
        if !p.exists() {
            continue;
        }
        let text =
            std::fs::read_to_string(&p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
        let v: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| format!("{}: not a calibration file ({e})", p.display()))?;
        let shipped = v["shipped"]["shortfall"].as_f64().unwrap_or(f64::NAN);
        let cands = v["candidates"].as_array().cloned().unwrap_or_default();
        let best = cands.iter().min_by(|a, b| {
            a["shortfall"]
                .as_f64()
                .unwrap_or(f64::INFINITY)
                .total_cmp(&b["shortfall"].as_f64().unwrap_or(f64::INFINITY))
        });
        s.push_str(&format!(
            "\n**Paper-calibrated LLPs, {sp}** (`feint study calibrate`): of {} passing settings, the {} with the least study shortfall were re-evolved in all 9 cases at population {} × {} generations. Total Table 2 shortfall: shipped LLPs {shipped:.3}",
            v["passing_settings"], v["re_evolved"], v["budget"]["pop"], v["budget"]["gens"]
        ));
        if let Some(b) = best {
            let bs = b["shortfall"].as_f64().unwrap_or(f64::INFINITY);
            s.push_str(&format!(
                "; best calibrated W_I {:.2}, W_D {:.2}, seed {}: {bs:.3} (G1–G3 × inputs 1–3: {}). {}\n",
                b["wi"].as_f64().unwrap_or(0.0),
                b["wd"].as_f64().unwrap_or(0.0),
                b["seed"],
                b["hypervolume"]
                    .as_array()
                    .map(|rows| rows
                        .iter()
                        .map(|r| r
                            .as_array()
                            .map(|c| c
                                .iter()
                                .map(|x| format!("{:.3}", x.as_f64().unwrap_or(0.0)))
                                .collect::<Vec<_>>()
                                .join(", "))
                            .unwrap_or_default())
                        .collect::<Vec<_>>()
                        .join("; "))
                    .unwrap_or_default(),
                if bs < shipped {
                    "It is closer to the paper than the shipped LLPs."
                } else {
                    "The shipped LLPs are at least as close, so they stay."
                }
            ));
        } else {
            s.push_str(".\n");
        }
        // The best any re-evolved passing setting reaches in each cell, beside the paper.
        if let (false, Some(t)) = (cands.is_empty(), feint::experiment::paper::table2(sp)) {
            let cell = |g: usize, i: usize| {
                cands
                    .iter()
                    .filter_map(|c| c["hypervolume"][g][i].as_f64())
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let cells: Vec<String> = (0..3)
                .map(|g| {
                    (0..3)
                        .map(|i| format!("{:.3} ({:.3})", cell(g, i), t[g][i]))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .collect();
            s.push_str(&format!(
                "The best any of them reaches per cell, paper in brackets (G1–G3 × inputs 1–3): {}.\n",
                cells.join("; ")
            ));
        }
    }
    Ok(s)
}
