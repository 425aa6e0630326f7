//! Replays in wasm: the fixed set of `tests/replay_set` replays to the hash the native
//! build pins (`tests/golden/replay_hash.json`, checked natively by `tests/replay.rs`), so
//! a game shared from the page replays natively bit for bit. Runs in Node:
//! `cargo xtask test --only wasm`.
#![cfg(target_arch = "wasm32")]

mod replay_set;

use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn wasm_replays_equal_native_golden() {
    assert_eq!(replay_set::hash(), replay_set::golden());
}
