//! Architecture Invariant: only `src/web/` names the web crates. The core (everything else
//! under `src/`) does no I/O and knows no platform, so it must never mention wasm-bindgen,
//! js-sys, web-sys or serde-wasm-bindgen. On native builds those crates are not even
//! dependencies; this test also guards the wasm32 build, where they are.
#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};

const WEB_CRATES: [&str; 5] = [
    "wasm_bindgen",
    "js_sys",
    "web_sys",
    "serde_wasm_bindgen",
    "wasm-bindgen",
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("read src") {
        let p = entry.expect("entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn only_src_web_names_web_crates() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let web = src.join("web");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    assert!(
        files.len() > 5,
        "found only {} files under src/",
        files.len()
    );
    let mut offenders = Vec::new();
    for f in files.iter().filter(|f| !f.starts_with(&web)) {
        let text = std::fs::read_to_string(f).expect("read file");
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            if WEB_CRATES.iter().any(|c| code.contains(c)) {
                offenders.push(format!("{}:{}: {}", f.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(
        offenders.is_empty(),
        "web crates named outside src/web/:\n{}",
        offenders.join("\n")
    );
}
