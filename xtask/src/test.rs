//! `cargo xtask test`: every check, in the order CI runs them. Each stage prints a header
//! and its time; the first failure stops the run with a non-zero exit.

use std::path::Path;
use std::time::{Duration, Instant};

use anyhow::{bail, Result};

use crate::{e2e, sh, tools, wasm};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    Fmt,
    LintJs,
    Clippy,
    ClippyWasm,
    Native,
    Wasm,
    E2e,
}

impl Stage {
    pub const ALL: [Stage; 7] = [
        Stage::Fmt,
        Stage::LintJs,
        Stage::Clippy,
        Stage::ClippyWasm,
        Stage::Native,
        Stage::Wasm,
        Stage::E2e,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Stage::Fmt => "fmt",
            Stage::LintJs => "lint-js",
            Stage::Clippy => "clippy",
            Stage::ClippyWasm => "clippy-wasm",
            Stage::Native => "native",
            Stage::Wasm => "wasm",
            Stage::E2e => "e2e",
        }
    }

    fn describe(self) -> &'static str {
        match self {
            Stage::Fmt => "formatting (cargo fmt --check)",
            Stage::LintJs => "ESLint over www/ (eslint.config.js); index.html has no inline script",
            Stage::Clippy => "clippy, native, all targets, -D warnings",
            Stage::ClippyWasm => "clippy, wasm32 library, -D warnings",
            Stage::Native => "native tests (release)",
            Stage::Wasm => "wasm tests in Node (wasm-bindgen-test)",
            Stage::E2e => "end-to-end tests in headless Chromium over WebDriver",
        }
    }

    fn parse_list(s: &str) -> Result<Vec<Stage>> {
        s.split(',')
            .filter(|p| !p.is_empty())
            .map(|p| match Stage::ALL.into_iter().find(|st| st.name() == p) {
                Some(st) => Ok(st),
                None => bail!(
                    "unknown stage {p:?}: expected one of {}",
                    Stage::ALL.map(Stage::name).join(", ")
                ),
            })
            .collect()
    }
}

#[derive(Debug)]
pub struct Options {
    pub stages: Vec<Stage>,
    /// Substrings: run only the e2e tests whose name contains one of them.
    pub e2e_filter: Vec<String>,
    pub list: bool,
}

impl Options {
    pub fn parse(args: Vec<String>) -> Result<Options> {
        let mut only: Option<Vec<Stage>> = None;
        let mut skip = Vec::new();
        let mut e2e_filter = Vec::new();
        let mut list = false;
        let mut it = args.into_iter();
        while let Some(a) = it.next() {
            let mut value = |name: &str| {
                it.next()
                    .ok_or_else(|| anyhow::anyhow!("{name} needs a value"))
            };
            match a.as_str() {
                "--only" => only
                    .get_or_insert_with(Vec::new)
                    .extend(Stage::parse_list(&value("--only")?)?),
                "--skip" => skip.extend(Stage::parse_list(&value("--skip")?)?),
                "--e2e-only" => only.get_or_insert_with(Vec::new).push(Stage::E2e),
                "--e2e" => e2e_filter.push(value("--e2e")?),
                "--list" => list = true,
                other => bail!("test: unknown option {other:?} (see `cargo xtask help`)"),
            }
        }
        let stages = Stage::ALL
            .into_iter()
            .filter(|s| only.as_ref().is_none_or(|o| o.contains(s)) && !skip.contains(s))
            .collect();
        Ok(Options {
            stages,
            e2e_filter,
            list,
        })
    }
}

pub fn run(root: &Path, opts: Options) -> Result<()> {
    if opts.list {
        for s in Stage::ALL {
            println!("{:<12} {}", s.name(), s.describe());
        }
        println!("\ne2e tests:");
        for t in e2e::all_tests() {
            println!("  {}", t.name);
        }
        return Ok(());
    }
    if opts.stages.is_empty() {
        bail!("no stage selected");
    }
    let total = Instant::now();
    let mut times: Vec<(Stage, Duration)> = Vec::new();
    for (i, &stage) in opts.stages.iter().enumerate() {
        println!(
            "\n==> [{}/{}] {}: {}",
            i + 1,
            opts.stages.len(),
            stage.name(),
            stage.describe()
        );
        let t = Instant::now();
        let r = run_stage(root, stage, &opts);
        let dt = t.elapsed();
        times.push((stage, dt));
        match r {
            Ok(()) => println!("==> {} passed in {:.1} s", stage.name(), dt.as_secs_f64()),
            Err(e) => {
                summary(&times, total.elapsed());
                return Err(e.context(format!("stage `{}` failed", stage.name())));
            }
        }
    }
    summary(&times, total.elapsed());
    println!("all {} stages passed", times.len());
    Ok(())
}

fn summary(times: &[(Stage, Duration)], total: Duration) {
    println!("\n==> stage times");
    for (s, d) in times {
        println!("    {:<12} {:>7.1} s", s.name(), d.as_secs_f64());
    }
    println!("    {:<12} {:>7.1} s", "total", total.as_secs_f64());
}

fn run_stage(root: &Path, stage: Stage, opts: &Options) -> Result<()> {
    let cargo = || {
        let mut c = sh::cargo();
        c.current_dir(root);
        c
    };
    match stage {
        Stage::Fmt => {
            tools::ensure_components()?;
            sh::run(cargo().args(["fmt", "--all", "--", "--check"]))
        }
        Stage::LintJs => {
            inline_scripts(root)?;
            let eslint = tools::ensure_eslint(&wasm::target_dir(root).join("eslint"))?;
            tools::ensure_node()?;
            sh::run(
                std::process::Command::new("node")
                    .current_dir(root)
                    .arg(eslint)
                    .args(["--max-warnings", "0", "--no-warn-ignored", "www"]),
            )
        }
        Stage::Clippy => {
            tools::ensure_components()?;
            sh::run(cargo().args([
                "clippy",
                "--workspace",
                "--all-targets",
                "--",
                "-D",
                "warnings",
            ]))
        }
        Stage::ClippyWasm => {
            tools::ensure_components()?;
            tools::ensure_wasm_target()?;
            sh::run(cargo().args([
                "clippy",
                "-p",
                "feint",
                "--lib",
                "--target",
                tools::WASM_TARGET,
                "--",
                "-D",
                "warnings",
            ]))
        }
        Stage::Native => {
            // Every test target in release, with the release profile exactly as
            // `cargo build --release` uses it: an override (LTO, codegen units) would build
            // a second libfeint at the same unhashed path (a cdylib) and the two would
            // overwrite each other (cargo#6313). Doctests cannot link against a fat-LTO
            // rlib ("failed to get bitcode"), so they run in the test profile.
            sh::run(cargo().args(["test", "--workspace", "--release", "--all-targets"]))?;
            sh::run(cargo().args(["test", "--workspace", "--doc"]))
        }
        Stage::Wasm => {
            tools::ensure_wasm_target()?;
            tools::ensure_wasm_bindgen(root)?;
            tools::ensure_node()?;
            let tests = wasm_tests(root)?;
            if tests.is_empty() {
                bail!("no tests/wasm_*.rs found");
            }
            let mut c = cargo();
            c.env(
                "CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER",
                "wasm-bindgen-test-runner",
            );
            // The workers' module's flags: the tests check its lanes build.
            c.env(wasm::SIMD_RUSTFLAGS.0, wasm::SIMD_RUSTFLAGS.1);
            // Without the default `cli` feature cargo does not try to build the native CLI for wasm32.
            c.args([
                "test",
                "-p",
                "feint",
                "--no-default-features",
                "--target",
                tools::WASM_TARGET,
                "--release",
            ]);
            for t in &tests {
                c.args(["--test", t]);
            }
            sh::run(&mut c)
        }
        Stage::E2e => {
            tools::ensure_wasm_target()?;
            tools::ensure_wasm_bindgen(root)?;
            tools::ensure_chromium()?;
            let page = wasm::build(root)?;
            wasm::check_page_budget(&page)?;
            e2e::run(root, &opts.e2e_filter)
        }
    }
}

/// The lint stage checks the JavaScript under www/: a script written inside index.html would
/// escape it, so every `<script>` there must load a file (`src="www/…"`).
fn inline_scripts(root: &Path) -> Result<()> {
    let html = std::fs::read_to_string(root.join("index.html"))?;
    let inline: Vec<usize> = html
        .lines()
        .enumerate()
        .filter(|(_, l)| l.contains("<script") && !l.contains("src=\"www/"))
        .map(|(i, _)| i + 1)
        .collect();
    if !inline.is_empty() {
        bail!(
            "index.html line {inline:?}: a <script> without src=\"www/...\"; move its code into a file under www/ so that ESLint checks it"
        );
    }
    Ok(())
}

/// The integration tests that run in wasm: `tests/wasm_*.rs`.
fn wasm_tests(root: &Path) -> Result<Vec<String>> {
    let mut names = Vec::new();
    for entry in std::fs::read_dir(root.join("tests"))? {
        let name = entry?.file_name().to_string_lossy().to_string();
        if let Some(stem) = name.strip_suffix(".rs") {
            if stem.starts_with("wasm_") {
                names.push(stem.to_string());
            }
        }
    }
    names.sort();
    Ok(names)
}
