//! `feint moo-bench`: NSGA-II on a standard test problem (ZDT1–3, DTLZ2) with the usual
//! real-coded settings, reporting the hypervolume of the final front with respect to the
//! reference point 1.1 in every objective.

use std::time::Instant;

use feint::moo::{hypervolume, Dtlz2, Nsga2, Nsga2Config, Problem, Zdt};

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum BenchProblem {
    Zdt1,
    Zdt2,
    Zdt3,
    Dtlz2,
}

impl BenchProblem {
    fn name(self) -> &'static str {
        match self {
            BenchProblem::Zdt1 => "zdt1",
            BenchProblem::Zdt2 => "zdt2",
            BenchProblem::Zdt3 => "zdt3",
            BenchProblem::Dtlz2 => "dtlz2",
        }
    }

    /// The hypervolume of the true Pareto front for the reference point 1.1^M.
    fn best_hypervolume(self) -> f64 {
        match self {
            BenchProblem::Zdt1 => 0.8716,
            BenchProblem::Zdt2 => 0.5383,
            BenchProblem::Zdt3 => 1.3340,
            BenchProblem::Dtlz2 => 1.331 - std::f64::consts::PI / 6.0,
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The test problem (ZDT problems with 30 variables, DTLZ2 with 3 objectives and 12).
    #[arg(long, value_enum)]
    problem: BenchProblem,
    /// Population size (and offspring per generation).
    #[arg(long, default_value_t = 100)]
    pop: usize,
    /// Generations, the initial population being generation 1 (pop x gens evaluations).
    #[arg(long, default_value_t = 250)]
    gens: usize,
    /// Seed of the run.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print one JSON object instead of a summary.
    #[arg(long)]
    json: bool,
}

struct Outcome {
    evaluations: u64,
    hypervolume: f64,
    reference: Vec<f64>,
    front: Vec<Vec<f64>>,
    wall_s: f64,
}

fn solve<P: Problem<Gene = f64>>(problem: &P, a: &Args) -> Result<Outcome, String> {
    let config = Nsga2Config::real_coded()
        .with_population(a.pop)
        .with_generations(a.gens);
    let start = Instant::now();
    let mut nsga = Nsga2::new(config, problem.space(), problem.n_obj(), a.seed)?;
    nsga.run(problem)?;
    let wall_s = start.elapsed().as_secs_f64();
    let reference = vec![1.1; problem.n_obj()];
    let front = nsga.population().front_objectives();
    let hypervolume = hypervolume(&front, &reference)?;
    Ok(Outcome {
        evaluations: nsga.evaluations(),
        hypervolume,
        reference,
        front,
        wall_s,
    })
}

pub fn run(a: Args) -> Result<(), String> {
    let o = match a.problem {
        BenchProblem::Zdt1 => solve(&Zdt::zdt1(), &a)?,
        BenchProblem::Zdt2 => solve(&Zdt::zdt2(), &a)?,
        BenchProblem::Zdt3 => solve(&Zdt::zdt3(), &a)?,
        BenchProblem::Dtlz2 => solve(&Dtlz2::standard(), &a)?,
    };
    if a.json {
        println!(
            "{}",
            serde_json::json!({
                "problem": a.problem.name(),
                "pop": a.pop,
                "gens": a.gens,
                "evaluations": o.evaluations,
                "hypervolume": o.hypervolume,
                "ref_point": o.reference,
                "front": o.front,
                "wall_s": o.wall_s,
            })
        );
    } else {
        let best = a.problem.best_hypervolume();
        println!("problem        {}", a.problem.name());
        println!(
            "budget         pop {} x {} generations, seed {}",
            a.pop, a.gens, a.seed
        );
        println!("evaluations    {}", o.evaluations);
        println!(
            "hypervolume    {:.6} (reference {:?}; true front {:.4}, {:.2}%)",
            o.hypervolume,
            o.reference,
            best,
            100.0 * o.hypervolume / best
        );
        println!("front size     {}", o.front.len());
        println!("wall time      {:.3} s", o.wall_s);
    }
    Ok(())
}
