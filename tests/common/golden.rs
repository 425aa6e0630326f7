//! The golden files of `tests/golden/`: one switch, `FEINT_UPDATE_GOLDEN=1`, rewrites
//! them from what a test computes now; otherwise a test compares against them.

use std::path::Path;

use serde_json::Value;

/// The golden file `tests/golden/<name>` as JSON. With `FEINT_UPDATE_GOLDEN=1` it is first
/// rewritten from `now` (pretty-printed, one final newline), so the comparison after
/// passes and the diff shows what changed.
pub fn golden(name: &str, now: &Value) -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name);
    if std::env::var_os("FEINT_UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        let text = serde_json::to_string_pretty(now).expect("serialise") + "\n";
        std::fs::write(&path, text).expect("write golden file");
        eprintln!("wrote {}", path.display());
    }
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; create it with FEINT_UPDATE_GOLDEN=1",
            path.display()
        )
    });
    serde_json::from_str(&text).expect("golden file is JSON")
}
