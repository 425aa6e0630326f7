//! NSGA-II end to end: a golden seeded run, checkpoint/resume, ask/tell, thread-count
//! independence, operators' invariants, validation, and quality on ZDT1.

// Tests may unwrap: a panic is a failure, with its message.
#![allow(clippy::unwrap_used)]

mod common;
use common::golden::golden;

use feint::moo::operators::{
    Crossover, InsertionMutation, Mutation, RandomResetting, Tournament, UniformCrossover,
};
use feint::moo::{
    dominates, non_dominated_brute_force, Evaluator, Gene, Nsga2, Nsga2Config, Parallel, Problem,
    Space, Zdt,
};
use feint::rng::rng_from_seed;
use proptest::prelude::*;

/// Two objectives over genes in {1, 2, 3}, cheap but with structure: count of 1s in the
/// first half against count of 3s in the second, plus a coupling term.
struct Genes3 {
    n: usize,
}

impl Problem for Genes3 {
    type Gene = u8;
    fn space(&self) -> Space<u8> {
        Space::uniform(self.n, 1, 3).unwrap()
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[u8], f: &mut [f64]) {
        let h = x.len() / 2;
        let a = x[..h].iter().filter(|&&g| g != 1).count() as f64;
        let b = x[h..].iter().filter(|&&g| g != 3).count() as f64;
        let c = x.windows(2).filter(|w| w[0] == w[1]).count() as f64;
        f[0] = a + 0.1 * c;
        f[1] = b + 0.1 * (x.len() as f64 - c);
    }
}

fn zdt1_run(pop: usize, gens: usize, seed: u64) -> Nsga2<f64> {
    let p = Zdt::zdt1();
    let config = Nsga2Config::real_coded()
        .with_population(pop)
        .with_generations(gens);
    let mut nsga = Nsga2::new(config, p.space(), p.n_obj(), seed).unwrap();
    nsga.run(&p).unwrap();
    nsga
}

#[test]
fn seeded_zdt1_run_matches_the_golden_file() {
    let nsga = zdt1_run(20, 10, 1);
    let pop = nsga.population();
    let got = serde_json::json!({
        "problem": "zdt1",
        "pop": 20,
        "gens": 10,
        "seed": 1,
        "evaluations": nsga.evaluations(),
        "hypervolume": nsga.hypervolume(&[1.1, 1.1]).unwrap(),
        "ranks": pop.ranks(),
        "objectives": (0..pop.len()).map(|i| pop.objectives(i).to_vec()).collect::<Vec<_>>(),
        "genomes": (0..pop.len()).map(|i| pop.genome(i).to_vec()).collect::<Vec<_>>(),
    });
    let want = golden("moo_zdt1.json", &got);
    assert_eq!(
        got, want,
        "the seeded run changed; if intended, regenerate with FEINT_UPDATE_GOLDEN=1"
    );
    assert_eq!(nsga.evaluations(), 200);
}

#[test]
fn same_seed_same_run_different_seed_different_run() {
    assert_eq!(zdt1_run(20, 8, 3), zdt1_run(20, 8, 3));
    assert_ne!(zdt1_run(20, 8, 3), zdt1_run(20, 8, 4));
}

#[test]
fn checkpoint_and_resume_equals_an_uninterrupted_run() {
    let p = Zdt::zdt1();
    let config = Nsga2Config::real_coded()
        .with_population(24)
        .with_generations(15);
    let full = zdt1_run(24, 15, 9);
    for k in [1usize, 2, 7, 14] {
        let mut a = Nsga2::new(config.clone(), p.space(), 2, 9).unwrap();
        for _ in 0..k {
            a.next_generation(&p).unwrap();
        }
        let saved = serde_json::to_string(&a).unwrap();
        drop(a);
        let mut b: Nsga2<f64> = serde_json::from_str(&saved).unwrap();
        assert_eq!(b.generation(), k);
        b.run(&p).unwrap();
        assert_eq!(b, full, "resumed after generation {k}");
        assert_eq!(
            serde_json::to_string(&b).unwrap(),
            serde_json::to_string(&full).unwrap()
        );
    }
    // A checkpoint between ask and tell keeps the asked genomes.
    let mut a = Nsga2::new(config, p.space(), 2, 9).unwrap();
    a.next_generation(&p).unwrap();
    let asked = a.ask();
    let mut b: Nsga2<f64> = serde_json::from_str(&serde_json::to_string(&a).unwrap()).unwrap();
    assert_eq!(b.ask(), asked);
    b.run(&p).unwrap();
    assert_eq!(b, full);
}

#[test]
fn integer_checkpoint_resumes_exactly_too() {
    let p = Genes3 { n: 101 };
    let config = Nsga2Config::integer_coded(30, 12, 0.8, 0.2);
    let mut full = Nsga2::new(config.clone(), p.space(), 2, 5).unwrap();
    full.run(&p).unwrap();
    let mut a = Nsga2::new(config, p.space(), 2, 5).unwrap();
    for _ in 0..6 {
        a.next_generation(&p).unwrap();
    }
    let saved = serde_json::to_string(&a).unwrap();
    // Genes in {1, 2, 3} are stored base 3, five per byte.
    assert!(saved.contains(r#"{"Base3":{"min":1,"#), "{}", &saved[..200]);
    let mut b: Nsga2<u8> = serde_json::from_str(&saved).unwrap();
    b.run(&p).unwrap();
    assert_eq!(b, full);
    // A corrupted checkpoint is an error, not a panic.
    let at = saved.find(r#""data":""#).unwrap() + r#""data":""#.len();
    let corrupt = format!("{}*{}", &saved[..at], &saved[at + 1..]);
    assert!(serde_json::from_str::<Nsga2<u8>>(&corrupt)
        .unwrap_err()
        .to_string()
        .contains("not base64"));
    // Genes outside the decision space are refused too.
    let wide = saved.replace(r#"{"Base3":{"min":1,"#, r#"{"Base3":{"min":2,"#);
    assert!(serde_json::from_str::<Nsga2<u8>>(&wide)
        .unwrap_err()
        .to_string()
        .contains("outside the decision space"));
}

#[test]
fn ask_tell_equals_next_generation() {
    let p = Zdt::zdt2();
    let config = Nsga2Config::real_coded()
        .with_population(16)
        .with_generations(9);
    let mut a = Nsga2::new(config.clone(), p.space(), 2, 21).unwrap();
    a.run(&p).unwrap();
    let mut b = Nsga2::new(config, p.space(), 2, 21).unwrap();
    while !b.is_done() {
        let xs = b.ask();
        // Asking twice before telling gives the same batch.
        assert_eq!(b.ask(), xs);
        let fs: Vec<Vec<f64>> = xs
            .iter()
            .map(|x| {
                let mut f = vec![0.0; 2];
                p.evaluate(x, &mut f);
                f
            })
            .collect();
        b.tell(fs).unwrap();
    }
    assert_eq!(a, b);
    assert_eq!(b.evaluations(), 16 * 9);
}

#[test]
fn one_and_many_threads_give_identical_runs() {
    let p = Genes3 { n: 301 };
    let config = Nsga2Config::integer_coded(40, 8, 0.8, 0.2);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut n = Nsga2::new(config.clone(), p.space(), 2, 77).unwrap();
            n.run(&Parallel(&p)).unwrap();
            n
        })
    };
    let one = run(1);
    assert_eq!(one, run(4));
    assert_eq!(one, run(3));
    let mut serial = Nsga2::new(config.clone(), p.space(), 2, 77).unwrap();
    serial.run(&p).unwrap();
    assert_eq!(one, serial);
}

#[test]
fn the_parallel_evaluator_writes_every_row_by_index() {
    let p = Zdt::zdt3();
    let mut rng = rng_from_seed(4);
    let xs: Vec<f64> = (0..300 * 30)
        .map(|_| f64::sample(&mut rng, 0.0, 1.0))
        .collect();
    let mut a = vec![0.0; 600];
    let mut b = vec![0.0; 600];
    p.evaluate_batch(&xs, 30, &mut a);
    rayon::ThreadPoolBuilder::new()
        .num_threads(4)
        .build()
        .unwrap()
        .install(|| Parallel(&p).evaluate_batch(&xs, 30, &mut b));
    assert_eq!(a, b);
}

#[test]
fn the_final_front_is_exactly_the_non_dominated_members() {
    let nsga = zdt1_run(40, 20, 2);
    let pop = nsga.population();
    let pts: Vec<&[f64]> = (0..pop.len()).map(|i| pop.objectives(i)).collect();
    let nd = non_dominated_brute_force(&pts);
    let front: Vec<usize> = (0..pop.len()).filter(|&i| pop.ranks()[i] == 0).collect();
    assert_eq!(front, nd);
    let f = nsga.pareto_front();
    for a in &f {
        for b in &f {
            assert!(!dominates(a.objectives, b.objectives));
        }
    }
    assert!(pop.crowding().iter().all(|c| !c.is_nan()));
}

#[test]
fn zdt1_reaches_a_good_hypervolume() {
    // A third of the usual budget gets within 4% of the true front's 0.8716.
    let nsga = zdt1_run(100, 80, 1);
    let hv = nsga.hypervolume(&[1.1, 1.1]).unwrap();
    assert!(hv > 0.83, "hypervolume {hv}");
    assert_eq!(nsga.evaluations(), 8000);
}

#[test]
fn duplicate_elimination_keeps_the_population_distinct() {
    let p = Genes3 { n: 40 };
    let mut on = Nsga2::new(
        Nsga2Config::integer_coded(60, 25, 0.8, 0.2),
        p.space(),
        2,
        8,
    )
    .unwrap();
    on.run(&p).unwrap();
    let pop = on.population();
    for i in 0..pop.len() {
        for j in 0..i {
            assert_ne!(pop.genome(i), pop.genome(j), "members {j} and {i}");
        }
    }
    let mut config = Nsga2Config::integer_coded(60, 25, 0.8, 0.2);
    config.eliminate_duplicates = false;
    let mut off = Nsga2::new(config, p.space(), 2, 8).unwrap();
    off.run(&p).unwrap();
    let pop = off.population();
    let dups = (0..pop.len())
        .filter(|&i| (0..i).any(|j| pop.genome(i) == pop.genome(j)))
        .count();
    assert!(dups > 0, "without elimination, copies of parents survive");
}

#[test]
fn integer_genes_stay_in_bounds() {
    // Per-variable bounds, random resetting and uniform crossover.
    let lower: Vec<u8> = (0..50).map(|i| (i % 4) as u8).collect();
    let upper: Vec<u8> = (0..50).map(|i| (i % 4) as u8 + (i % 3) as u8).collect();
    let space = Space::new(lower, upper).unwrap();
    let config = Nsga2Config {
        population: 30,
        offspring: 30,
        generations: 15,
        tournament: Tournament::DominanceAndCrowding,
        crossover: Crossover::Uniform(UniformCrossover {
            prob: 0.9,
            swap_prob: 0.3,
        }),
        mutations: vec![Mutation::RandomResetting(RandomResetting {
            prob: 1.0,
            var_prob: Some(0.2),
        })],
        eliminate_duplicates: true,
    };
    let mut nsga = Nsga2::new(config, space.clone(), 2, 3).unwrap();
    while !nsga.is_done() {
        let xs = nsga.ask();
        assert!(xs.iter().all(|x| space.contains(x)));
        let fs = xs
            .iter()
            .map(|x| vec![x.iter().map(|&g| f64::from(g)).sum(), -f64::from(x[0])])
            .collect();
        nsga.tell(fs).unwrap();
    }
    // The full i32 range, where the span (2^32) does not fit a u32.
    let space = Space::uniform(20, i32::MIN, i32::MAX).unwrap();
    let mut config = Nsga2Config::integer_coded(20, 5, 0.8, 0.2);
    config
        .mutations
        .push(Mutation::RandomResetting(RandomResetting {
            prob: 1.0,
            var_prob: None,
        }));
    let mut nsga = Nsga2::new(config, space.clone(), 1, 3).unwrap();
    while !nsga.is_done() {
        let xs = nsga.ask();
        assert!(xs.iter().all(|x| space.contains(x)));
        nsga.tell(xs.iter().map(|x| vec![f64::from(x[0])]).collect())
            .unwrap();
    }
    // Reals with SBX and polynomial mutation near the bounds.
    let nsga = zdt1_run(20, 10, 6);
    let s = Zdt::zdt1().space();
    assert!((0..20).all(|i| s.contains(nsga.population().genome(i))));
}

proptest! {
    #[test]
    fn insertion_mutation_preserves_the_multiset(genes in prop::collection::vec(1u8..4, 2..200), seed in any::<u64>()) {
        let mut x = genes.clone();
        let mut rng = rng_from_seed(seed);
        InsertionMutation { prob: 1.0 }.apply(&mut rng, &mut x);
        let mut a = genes.clone();
        let mut b = x.clone();
        a.sort_unstable();
        b.sort_unstable();
        prop_assert_eq!(a, b);
        // Exactly one gene moved: x equals genes with one element removed and reinserted.
        let moved = (0..genes.len()).any(|from| (0..genes.len()).any(|to| {
            let mut y = genes.clone();
            let g = y.remove(from);
            y.insert(to, g);
            y == x
        }));
        prop_assert!(moved);
    }
}

#[test]
fn insertion_mutation_moves_a_gene_between_positions() {
    let mut rng = rng_from_seed(1);
    let base: Vec<i32> = (0..10).collect();
    let mut changed = 0;
    for _ in 0..100 {
        let mut x = base.clone();
        InsertionMutation { prob: 1.0 }.apply(&mut rng, &mut x);
        changed += usize::from(x != base);
    }
    // Distinct genes: every insertion to another position changes the genome.
    assert_eq!(changed, 100);
    let mut x = base.clone();
    InsertionMutation { prob: 0.0 }.apply(&mut rng, &mut x);
    assert_eq!(x, base);
}

#[test]
fn configurations_are_validated_with_clear_messages() {
    let s = Space::uniform(10, 1u8, 3).unwrap();
    let e = Nsga2::new(
        Nsga2Config::integer_coded(2, 400, 0.8, 0.2),
        s.clone(),
        2,
        0,
    )
    .unwrap_err();
    assert_eq!(e, "Nsga2Config: population must be >= 4, got 2");
    let e = Nsga2::new(Nsga2Config::real_coded(), s.clone(), 2, 0).unwrap_err();
    assert!(e.starts_with("Sbx: needs real (f64) genes"), "{e}");
    let mut c = Nsga2Config::integer_coded(1000, 400, 0.8, 0.2);
    c.crossover = Crossover::Uniform(UniformCrossover::new(1.5));
    assert!(Nsga2::new(c, s.clone(), 2, 0)
        .unwrap_err()
        .contains("prob must be in [0, 1], got 1.5"));
    let uneven = Space::new(vec![0u8, 0], vec![1, 2]).unwrap();
    assert!(Nsga2::new(
        Nsga2Config::integer_coded(1000, 400, 0.8, 0.2),
        uneven,
        2,
        0
    )
    .unwrap_err()
    .starts_with("InsertionMutation"));
    assert!(Nsga2::new(
        Nsga2Config::integer_coded(1000, 0, 0.8, 0.2),
        s.clone(),
        2,
        0
    )
    .is_err());
    assert!(Nsga2::new(
        Nsga2Config::integer_coded(1000, 400, 0.8, 0.2),
        s.clone(),
        0,
        0
    )
    .is_err());
    // Runs too large to hold, or to count exactly, are refused before anything is allocated.
    let huge = Nsga2Config::integer_coded(100_000_000, 400, 0.8, 0.2);
    let e = Nsga2::new(huge, Space::uniform(2401, 1u8, 3).unwrap(), 2, 0).unwrap_err();
    assert!(e.contains("GB of genes, more than the"), "{e}");
    let long = Nsga2Config::integer_coded(100, usize::MAX / 2, 0.8, 0.2);
    let e = Nsga2::new(long, s, 2, 0).unwrap_err();
    assert!(e.contains("more than 2^53"), "{e}");
    assert!(Space::new(vec![3u8], vec![1])
        .unwrap_err()
        .contains("lower <= upper"));
    assert!(Space::new(vec![0.0], vec![f64::INFINITY])
        .unwrap_err()
        .contains("finite"));
    assert!(Space::<u8>::new(vec![], vec![]).is_err());
}

#[test]
fn tell_rejects_bad_objectives_and_keeps_the_batch() {
    let p = Genes3 { n: 8 };
    let mut n = Nsga2::new(
        Nsga2Config::integer_coded(6, 400, 0.8, 0.2),
        p.space(),
        2,
        0,
    )
    .unwrap();
    assert!(n.tell(vec![]).unwrap_err().contains("call ask first"));
    let xs = n.ask();
    assert!(n
        .tell(vec![vec![0.0, 0.0]; 5])
        .unwrap_err()
        .contains("expected 6 individuals"));
    let mut fs = vec![vec![0.0, 0.0]; 6];
    fs[4][1] = f64::NAN;
    assert_eq!(
        n.tell(fs).unwrap_err(),
        "Nsga2::tell: objective 1 of individual 4 is NaN"
    );
    assert!(n
        .tell(vec![vec![0.0]; 6])
        .unwrap_err()
        .contains("individual 0 has 1 objectives"));
    assert_eq!(n.ask(), xs);
    n.tell(vec![vec![1.0, 2.0]; 6]).unwrap();
    assert_eq!(n.generation(), 1);
}
