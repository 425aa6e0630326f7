//! The page's module preloads: `index.html` names every module of the first view's static
//! import graph in a `<link rel="modulepreload">`, so that the browser fetches them all at
//! once instead of one import level at a time (`www/main.js` imports the playground,
//! `www/play/play.js`, dynamically, so the wasm compiles and the field is drawn while its
//! modules arrive). A test holds the list to the graph: a module added to the graph
//! without its line, or a line left for a module the graph no longer has, fails it with
//! the line to add or remove.

use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};

use anyhow::{Context, Result};

/// Where the first view's graph starts, relative to the repository root (the same modules
/// whose chunks the dist folder's `index.html` preloads).
pub const FIRST_VIEW: [&str; 2] = crate::bundle::FIRST_VIEW;

/// The modules `index.html` preloads, as paths relative to the repository root.
pub fn preloaded(root: &Path) -> Result<BTreeSet<String>> {
    let html = std::fs::read_to_string(root.join("index.html")).context("reading index.html")?;
    let mut out = BTreeSet::new();
    for line in html.lines() {
        let line = line.trim();
        if let Some(rest) = line.strip_prefix("<link rel=\"modulepreload\" href=\"") {
            if let Some(href) = rest.split('"').next() {
                out.insert(href.to_string());
            }
        }
    }
    Ok(out)
}

/// The generated wasm-bindgen glue: preloaded like the rest, but not read, because it is
/// built (absent in a fresh clone before the wasm stage) and imports nothing of the page.
const GENERATED: &str = "www/pkg/";

/// Every module statically imported from `entries`, transitively, and the entries.
pub fn static_graph(root: &Path, entries: &[&str]) -> Result<BTreeSet<String>> {
    let mut seen = BTreeSet::new();
    let mut stack: Vec<String> = entries.iter().map(|s| s.to_string()).collect();
    while let Some(module) = stack.pop() {
        if !seen.insert(module.clone()) || module.starts_with(GENERATED) {
            continue;
        }
        let text = std::fs::read_to_string(root.join(&module))
            .with_context(|| format!("reading {module}"))?;
        let dir = Path::new(&module).parent().unwrap_or(Path::new(""));
        for spec in static_imports(&text) {
            stack.push(normalise(&dir.join(&spec)));
        }
    }
    Ok(seen)
}

/// The specifiers of a module's static `import … from '…'`, `import '…'` and
/// `export … from '…'` statements (each starting its line, as the page's code is
/// formatted); dynamic `import(…)` is not followed.
fn static_imports(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut statement = String::new();
    for line in text.lines() {
        let t = line.trim_start();
        let opens =
            (t.starts_with("import ") && !t.starts_with("import(")) || t.starts_with("export ");
        if statement.is_empty() && !opens {
            continue;
        }
        statement.push_str(t.trim_end());
        statement.push(' ');
        let s = statement.trim_end();
        // An export of a declaration (`export function …`) imports nothing.
        if s.starts_with("export ") && !s.starts_with("export {") && !s.starts_with("export *") {
            statement.clear();
            continue;
        }
        if !s.ends_with(';') {
            continue;
        }
        let quoted = s.trim_end_matches(';').trim_end();
        if let Some(q) = quoted.chars().last().filter(|c| *c == '\'' || *c == '"') {
            let body = &quoted[..quoted.len() - 1];
            if let Some(open) = body.rfind(q) {
                out.push(body[open + 1..].to_string());
            }
        }
        statement.clear();
    }
    out
}

fn normalise(p: &Path) -> String {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out.to_string_lossy().replace('\\', "/")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_html_preloads_exactly_the_first_view_graph() {
        let root = crate::repo_root().expect("the repository root");
        let graph = static_graph(&root, &FIRST_VIEW).expect("the first view's modules");
        let listed = preloaded(&root).expect("index.html's preloads");
        let missing: Vec<String> = graph
            .difference(&listed)
            .map(|m| format!("<link rel=\"modulepreload\" href=\"{m}\">"))
            .collect();
        let stale: Vec<&String> = listed.difference(&graph).collect();
        assert!(
            missing.is_empty() && stale.is_empty(),
            "index.html's module preloads are not the first view's import graph: add {missing:?}, remove the lines of {stale:?}"
        );
    }

    #[test]
    fn static_imports_reads_the_forms_the_page_uses() {
        let text = "import a from './a.js';\nimport {\n  b,\n  c,\n} from '../b.js';\nimport './side.js';\nexport { d } from \"./d.js\";\nconst e = import('./lazy.js');\nexport function f() {}\n";
        assert_eq!(
            static_imports(text),
            vec!["./a.js", "../b.js", "./side.js", "./d.js"]
        );
        assert_eq!(normalise(Path::new("www/play/../lib/x.js")), "www/lib/x.js");
    }
}
