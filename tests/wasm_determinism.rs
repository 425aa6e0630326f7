//! Determinism in wasm (docs/MODEL.md, "Determinism"): the seeded trajectory hashes computed by the wasm build (through the
//! exported `trajectoryHash`) equal the native ones pinned in
//! `tests/golden/trajectory_hash.json` (checked natively by `tests/determinism.rs`).
//! Runs in Node: `cargo xtask test --only wasm`.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::wasm_bindgen_test;

const GOLDEN: &str = include_str!("golden/trajectory_hash.json");

#[wasm_bindgen_test]
fn wasm_hashes_equal_native_golden() {
    let golden: serde_json::Value = serde_json::from_str(GOLDEN).expect("golden file is JSON");
    let games = golden["games"].as_u64().expect("games") as u32;
    let hashes = golden["hashes"].as_array().expect("hashes");
    assert!(!hashes.is_empty());
    for h in hashes {
        let seed: u64 = h["seed"].as_str().expect("seed").parse().expect("u64 seed");
        let want = h["hash"].as_str().expect("hash");
        let got = feint::web::trajectory_hash(seed, games);
        assert_eq!(
            got, want,
            "seed {seed}: wasm hash differs from the native golden hash"
        );
    }
}
