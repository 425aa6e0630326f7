//! The drawn starts in wasm32 (docs/MODEL.md, "Starts") equal the native ones pinned in
//! `tests/golden/starts.json` (checked natively by `tests/starts.rs`). Runs in Node:
//! `cargo xtask test --only wasm`.
#![cfg(target_arch = "wasm32")]

use feint::deception::starts::{StartDist, Stream};
use wasm_bindgen_test::wasm_bindgen_test;

const GOLDEN: &str = include_str!("golden/starts.json");

#[wasm_bindgen_test]
fn wasm_starts_equal_native_golden() {
    let golden: serde_json::Value = serde_json::from_str(GOLDEN).expect("golden file is JSON");
    let n = golden["starts"].as_u64().expect("starts");
    let hashes = golden["hashes"].as_array().expect("hashes");
    assert_eq!(hashes.len(), 12);
    for h in hashes {
        let dist = match h["dist"].as_str() {
            Some("box") => StartDist::Box,
            Some("field") => StartDist::Field,
            other => panic!("unknown dist {other:?}"),
        };
        let stream = match h["stream"].as_str() {
            Some("train") => Stream::Train,
            _ => Stream::HeldOut,
        };
        let seed = h["seed"].as_u64().expect("seed");
        let mut x: u64 = 0xcbf2_9ce4_8422_2325;
        for k in 0..n {
            for v in dist.draw(stream, seed, k).to_array() {
                for b in v.to_bits().to_le_bytes() {
                    x = (x ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
                }
            }
        }
        assert_eq!(
            format!("{x:016x}"),
            h["hash"].as_str().expect("hash"),
            "{h}"
        );
        // The page's export draws start 0 of the same stream.
        if stream == Stream::Train {
            let page =
                feint::web::starts::draw_start(h["dist"].as_str().expect("dist"), seed as f64)
                    .expect("drawStart");
            assert_eq!(page, dist.draw(Stream::Train, seed, 0).to_array().to_vec());
        }
    }
}
