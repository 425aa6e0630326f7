//! The lanes engine in wasm: the module is built with `simd128`, the optimiser's
//! evaluation uses the SIMD build, and its games are the scalar game's bit for bit (which
//! `tests/wasm_determinism.rs` holds to the native golden hashes).
//! Runs in Node: `cargo xtask test --only wasm`.
#![cfg(target_arch = "wasm32")]

use feint::deception::lanes::{play_rows_with, Build, GameSummary, Rows};
use feint::deception::{play, Case, InputSet, InvaderHlp, HLP_RULES};
use feint::experiment::bench::BenchWorkload;
use feint::game::Speeds;
use feint::rng::{below, rng_from_seed};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn the_wasm_build_uses_simd128_lanes() {
    assert_eq!(Build::best(), Some(Build::Simd128));
    assert!(Build::Simd128.available());
    assert!(!Build::Avx2.available());
}

#[wasm_bindgen_test]
fn simd128_lanes_play_the_scalar_game_bit_for_bit() {
    let w = BenchWorkload::new();
    let mut r = rng_from_seed(5);
    let mut games = 0;
    for speeds in Speeds::ALL {
        for true_goal in 0..3 {
            let case = Case {
                speeds,
                true_goal,
                ..w.case.clone()
            };
            for input in InputSet::ALL {
                // 11 games: more than the lanes, not a multiple of them.
                let genomes: Vec<Vec<u8>> = (0..11)
                    .map(|_| (0..HLP_RULES).map(|_| 1 + below(&mut r, 3) as u8).collect())
                    .collect();
                let flat = genomes.concat();
                let rows = genomes.len();
                let mut got: Vec<Option<GameSummary>> = vec![None; rows];
                let mut k = 0;
                let mut next = || {
                    k += 1;
                    (k <= rows).then_some(k - 1)
                };
                let grid = input.grid();
                play_rows_with(
                    Some(Build::Simd128),
                    Rows::new(&case, input, &grid, &flat, HLP_RULES),
                    &mut next,
                    &mut |k, s| got[k] = Some(s),
                );
                for (k, g) in genomes.iter().enumerate() {
                    let hlp = InvaderHlp::fuzzy(input, g.clone()).expect("genes");
                    let want = play(&case, &hlp, false);
                    let s = got[k].expect("every game reported");
                    assert_eq!(
                        (s.outcome, s.steps, s.goal_changes),
                        (want.outcome, want.steps, want.goal_changes)
                    );
                    assert_eq!(
                        s.terminal_distance.to_bits(),
                        want.terminal_distance.to_bits()
                    );
                    assert_eq!(
                        s.objectives.map(f64::to_bits),
                        want.objectives.map(f64::to_bits)
                    );
                    games += 1;
                }
            }
        }
    }
    assert_eq!(games, 27 * 11);
}
