//! A seeded trajectory hashes to the same value natively and in wasm (docs/MODEL.md,
//! "Determinism"). This test
//! pins the native hashes to `tests/golden/trajectory_hash.json`; `tests/wasm_determinism.rs`
//! checks the same file in wasm, so both passing means the two targets agree bit for bit.
//!
//! After a deliberate change to the game or the generator, rewrite the golden file with
//! `FEINT_UPDATE_GOLDEN=1 cargo test --test determinism` and say why in the commit.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::golden::golden;

use feint::experiment::trace::seeded_trajectory_hash;
use serde_json::{json, Value};

/// Seeds and game count of the golden file (the wasm test reads them from the file).
const SEEDS: [u64; 5] = [0, 1, 42, 2024, u64::MAX];
const GAMES: u32 = 30;

fn compute() -> Value {
    let hashes: Vec<Value> = SEEDS
        .iter()
        .map(|&seed| json!({ "seed": seed.to_string(), "hash": seeded_trajectory_hash(seed, GAMES).to_string() }))
        .collect();
    json!({
        "about": "feint::experiment::trace::seeded_trajectory_hash(seed, games); u64 values as decimal strings. Written by FEINT_UPDATE_GOLDEN=1 cargo test --test determinism.",
        "games": GAMES,
        "hashes": hashes,
    })
}

#[test]
fn trajectory_hash_matches_golden() {
    let now = compute();
    let golden = golden("trajectory_hash.json", &now);
    assert_eq!(
        golden["games"], now["games"],
        "game count differs from the golden file"
    );
    assert_eq!(
        golden["hashes"], now["hashes"],
        "seeded trajectories changed; if deliberate, rerun with FEINT_UPDATE_GOLDEN=1 and say why in the commit"
    );
}

#[test]
fn same_seed_twice_same_hash_and_seeds_differ() {
    assert_eq!(seeded_trajectory_hash(7, 3), seeded_trajectory_hash(7, 3));
    assert_ne!(seeded_trajectory_hash(7, 3), seeded_trajectory_hash(8, 3));
    assert_ne!(seeded_trajectory_hash(7, 3), seeded_trajectory_hash(7, 4));
}
