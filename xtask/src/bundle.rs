//! The dist folder's page scripts and styles in few files: a first visit on a phone pays
//! a round trip for every file of the import graph, so `cargo xtask dist` bundles the
//! page's main-thread modules with esbuild ([`tools::ESBUILD`], from npm) into
//! `www/bundle/` and its stylesheets into one file, and rewrites `index.html` to load
//! those. The repository's `index.html` and `www/` stay as they are (and `cargo xtask
//! serve` serves them so, module by module, for editing).
//!
//! What esbuild keeps apart stays apart: each dynamic `import()` of the page (the
//! playground, the lab panels) is its own chunk, loaded when the page asks for it, and
//! code they share is in shared chunks. The workers are not bundled: they start from
//! their own files (`new Worker(new URL(...))`), which dist copies unchanged.
//!
//! Every chunk lands in `www/bundle/`, one folder below `www/` like the modules it comes
//! from, so a URL a module builds from `import.meta.url` holds in both places when it is
//! written from `www/` down (`../policies/…`, `../lab/worker.js`); [`bundle`] refuses a
//! chunk that builds one from `./`. Chunk names carry esbuild's content hash
//! ([`crate::assets::is_hashed`]), and `index.html` preloads the entry's static imports.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use serde_json::Value;

use crate::{sh, tools};

/// Where the bundle goes, relative to the dist folder.
pub const BUNDLE_DIR: &str = "www/bundle";

/// The page's entry module, relative to the dist folder.
const ENTRY: &str = "www/main.js";

/// The modules of the first view: the entry, and the playground it imports dynamically so
/// that the wasm compiles while the playground arrives. `index.html` preloads them and
/// their static imports, in the repository module by module (xtask/src/preload.rs holds
/// that list), in the dist folder as the chunks that hold them.
pub const FIRST_VIEW: [&str; 2] = [ENTRY, "www/play/play.js"];

/// Bundle `out/www/main.js` and its imports into `out/www/bundle/`, merge the
/// stylesheets `out/index.html` links into one file there, and point `out/index.html` at
/// both (its module preloads replaced by the entry chunk's static imports).
pub fn bundle(out: &Path, esbuild: &Path) -> Result<()> {
    let meta_path = out.join(".esbuild-meta.json");
    let status = Command::new(esbuild)
        .current_dir(out)
        .arg(ENTRY)
        .args([
            "--bundle",
            "--splitting",
            "--format=esm",
            "--minify",
            "--sourcemap",
            "--log-level=warning",
            "--outbase=www",
            "--outdir=www",
            "--entry-names=bundle/[name].[hash]",
            "--chunk-names=bundle/[name].[hash]",
        ])
        .arg(format!("--metafile={}", meta_path.display()))
        .status()
        .with_context(|| format!("starting {}", esbuild.display()))?;
    if !status.success() {
        bail!("esbuild could not bundle {ENTRY} ({status}); its messages are above");
    }
    let meta: Value = serde_json::from_str(
        &std::fs::read_to_string(&meta_path).context("reading esbuild's metafile")?,
    )
    .context("esbuild's metafile is not JSON")?;
    std::fs::remove_file(&meta_path).ok();
    let outputs = meta["outputs"]
        .as_object()
        .context("esbuild's metafile lists no outputs")?;
    let entry = outputs
        .iter()
        .find(|(_, o)| o["entryPoint"].as_str() == Some(ENTRY))
        .map(|(k, _)| k.clone())
        .context("esbuild's metafile names no output for www/main.js")?;
    for name in outputs.keys().filter(|k| k.ends_with(".js")) {
        let text = std::fs::read_to_string(out.join(name))?;
        for bad in ["new URL(\"./", "new URL('./", "new URL(`./"] {
            if text.contains(bad) {
                bail!(
                    "{name} builds a URL from import.meta.url with {bad}…: in the bundle it would point into {BUNDLE_DIR}/; write it from www/ down (`../folder/file`)"
                );
            }
        }
    }
    // The first view's chunks and their static imports, transitively: the entry's own
    // are what it cannot run without, the playground's what it imports at once.
    let mut preload: Vec<String> = Vec::new();
    let mut stack: Vec<String> = outputs
        .iter()
        .filter(|(k, o)| {
            *k != &entry
                && o["entryPoint"]
                    .as_str()
                    .is_some_and(|e| FIRST_VIEW.contains(&e))
        })
        .map(|(k, _)| k.clone())
        .collect();
    preload.extend(stack.iter().cloned());
    stack.push(entry.clone());
    while let Some(o) = stack.pop() {
        for import in outputs[&o]["imports"].as_array().into_iter().flatten() {
            let path = import["path"].as_str().unwrap_or("");
            if import["kind"] == "import-statement"
                && !import["external"].as_bool().unwrap_or(false)
                && !preload.iter().any(|p| p == path)
            {
                preload.push(path.to_string());
                stack.push(path.to_string());
            }
        }
    }
    // docs/SERVING.md lets hosts cache all of the bundle's folder for good.
    for entry in std::fs::read_dir(out.join(BUNDLE_DIR))? {
        let name = entry?.file_name().to_string_lossy().to_string();
        if !crate::assets::is_hashed(&name) {
            bail!("{BUNDLE_DIR}/{name} has no hashed name, but every file there must (hosts cache that folder for good)");
        }
    }
    let html_path = out.join("index.html");
    let html = std::fs::read_to_string(&html_path).context("reading index.html")?;
    let css = merge_styles(out, &html)?;
    let html = rewrite_html(&html, &entry, &preload, &css)?;
    std::fs::write(&html_path, html).context("writing index.html")?;
    Ok(())
}

/// The stylesheets `html` links, in order, concatenated into one file of the bundle
/// named after its content; returns its path relative to the folder.
fn merge_styles(out: &Path, html: &str) -> Result<String> {
    let mut css = String::new();
    for href in links(html, "<link rel=\"stylesheet\" href=\"") {
        let text = std::fs::read_to_string(out.join(&href))
            .with_context(|| format!("reading {href}, which index.html links"))?;
        if text.contains("url(") || text.contains("@import") {
            bail!("{href} refers to other files (url() or @import); merging it would break them");
        }
        css.push_str(&format!("/* {href} */\n{text}\n"));
    }
    let name = format!(
        "{BUNDLE_DIR}/page.{}.css",
        crate::assets::short_hash(css.as_bytes())
    );
    std::fs::create_dir_all(out.join(BUNDLE_DIR))?;
    std::fs::write(out.join(&name), css).with_context(|| format!("writing {name}"))?;
    Ok(name)
}

/// The `href` of every line of `html` that starts (after indentation) with `prefix`.
fn links(html: &str, prefix: &str) -> Vec<String> {
    html.lines()
        .filter_map(|l| l.trim().strip_prefix(prefix))
        .filter_map(|rest| rest.split('"').next())
        .map(str::to_string)
        .collect()
}

/// `html` loading the bundle: the entry `script` and the merged stylesheet in place of
/// the first of each, the other stylesheets and every module preload dropped, and the
/// entry's chunks preloaded before the script.
fn rewrite_html(html: &str, entry: &str, preload: &[String], css: &str) -> Result<String> {
    let mut out = String::with_capacity(html.len());
    let (mut script, mut style) = (false, false);
    for line in html.lines() {
        let t = line.trim();
        let indent = &line[..line.len() - line.trim_start().len()];
        if t.starts_with("<link rel=\"modulepreload\" href=\"") {
            continue;
        }
        if t.starts_with("<link rel=\"stylesheet\" href=\"") {
            if !style {
                out.push_str(&format!(
                    "{indent}<link rel=\"stylesheet\" href=\"{css}\">\n"
                ));
                style = true;
            }
            continue;
        }
        if t == format!("<script type=\"module\" src=\"{ENTRY}\"></script>") {
            for p in preload {
                out.push_str(&format!(
                    "{indent}<link rel=\"modulepreload\" href=\"{p}\">\n"
                ));
            }
            out.push_str(&format!(
                "{indent}<script type=\"module\" src=\"{entry}\"></script>\n"
            ));
            script = true;
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    if !script {
        bail!("index.html has no line `<script type=\"module\" src=\"{ENTRY}\"></script>` to point at the bundle");
    }
    Ok(out)
}

/// esbuild's command-line entry at [`tools::ESBUILD`], installed with npm under `dir`.
pub fn ensure_esbuild(dir: &Path) -> Result<PathBuf> {
    let pkg = tools::npm_package(dir, "esbuild", tools::ESBUILD, "bundling the dist folder")?;
    let bin = pkg.join("bin/esbuild");
    if !bin.is_file() {
        bail!(
            "esbuild@{} is installed under {}, but {} is missing",
            tools::ESBUILD,
            dir.display(),
            bin.display()
        );
    }
    // The native binary (when npm ran esbuild's install script) or its node launcher.
    if sh::probe(Command::new(&bin).arg("--version")).is_none() {
        bail!(
            "esbuild@{} under {} does not run (`{} --version` failed); is its platform package there?",
            tools::ESBUILD,
            dir.display(),
            bin.display()
        );
    }
    Ok(bin)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_html_is_pointed_at_the_bundle() {
        let html = "<head>\n  <link rel=\"stylesheet\" href=\"www/style.css\">\n  <link rel=\"stylesheet\" href=\"www/play/play.css\">\n  <link rel=\"modulepreload\" href=\"www/main.js\">\n  <link rel=\"preload\" href=\"www/pkg/feint_bg.0123456789abcdef.wasm\" as=\"fetch\">\n  <script type=\"module\" src=\"www/main.js\"></script>\n</head>\n";
        let got = rewrite_html(
            html,
            "www/bundle/main.ABCDEFGH.js",
            &["www/bundle/chunk.IJKLMNOP.js".to_string()],
            "www/bundle/page.0123456789abcdef.css",
        )
        .expect("rewritten");
        assert_eq!(
            got,
            "<head>\n  <link rel=\"stylesheet\" href=\"www/bundle/page.0123456789abcdef.css\">\n  <link rel=\"preload\" href=\"www/pkg/feint_bg.0123456789abcdef.wasm\" as=\"fetch\">\n  <link rel=\"modulepreload\" href=\"www/bundle/chunk.IJKLMNOP.js\">\n  <script type=\"module\" src=\"www/bundle/main.ABCDEFGH.js\"></script>\n</head>\n"
        );
        assert!(rewrite_html("<head></head>", "x", &[], "y").is_err());
    }
}
