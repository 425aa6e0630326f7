//! Installing what the tasks need when it is missing: the wasm32 target, rustfmt and
//! clippy, the wasm-bindgen CLI at the version `Cargo.lock` pins, Node.js for the wasm
//! tests, Chromium and chromedriver for the end-to-end tests, binaryen's `wasm-opt`
//! (from npm) for the page's wasm, axe-core (from npm) for the e2e accessibility checks,
//! ESLint (from npm) for the page's JavaScript, Lighthouse (from npm) for the first-visit
//! bench, and esbuild (from npm, `bundle.rs`) to bundle the dist folder.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};

use crate::sh;

pub const WASM_TARGET: &str = "wasm32-unknown-unknown";
/// Where Debian's packages put the browser and its driver (the e2e harness uses them).
pub const CHROMIUM: &str = "/usr/bin/chromium";
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
/// The axe-core release the e2e stage checks the page with: a newer one may add rules,
/// so a version change is a deliberate edit here.
pub const AXE_CORE: &str = "4.10.2";

pub fn ensure_wasm_target() -> Result<()> {
    if let Some(list) = sh::probe(Command::new("rustup").args(["target", "list", "--installed"])) {
        if list.lines().any(|l| l.trim() == WASM_TARGET) {
            return Ok(());
        }
        return sh::run(Command::new("rustup").args(["target", "add", WASM_TARGET]));
    }
    // No rustup: accept a toolchain that already has the target's standard library.
    let sysroot =
        sh::probe(Command::new("rustc").args(["--print", "sysroot"])).context("rustc not found")?;
    if Path::new(&sysroot)
        .join("lib/rustlib")
        .join(WASM_TARGET)
        .is_dir()
    {
        return Ok(());
    }
    bail!("the {WASM_TARGET} target is missing and rustup is not available to add it")
}

/// rustfmt and clippy, which a minimal rustup profile leaves out.
pub fn ensure_components() -> Result<()> {
    let mut missing = Vec::new();
    if sh::probe(sh::cargo().args(["fmt", "--version"])).is_none() {
        missing.push("rustfmt");
    }
    if sh::probe(sh::cargo().args(["clippy", "--version"])).is_none() {
        missing.push("clippy");
    }
    if missing.is_empty() {
        return Ok(());
    }
    sh::run(
        Command::new("rustup")
            .arg("component")
            .arg("add")
            .args(&missing),
    )
}

/// The wasm-bindgen version in `Cargo.lock`: the CLI must match the crate exactly, or the
/// generated glue does not fit the wasm.
pub fn wasm_bindgen_version(root: &Path) -> Result<String> {
    let lock = std::fs::read_to_string(root.join("Cargo.lock")).context("reading Cargo.lock")?;
    let mut lines = lock.lines();
    while let Some(l) = lines.next() {
        if l.trim() == r#"name = "wasm-bindgen""# {
            if let Some(v) = lines
                .next()
                .and_then(|v| v.trim().strip_prefix("version = \""))
            {
                return Ok(v.trim_end_matches('"').to_string());
            }
        }
    }
    bail!("Cargo.lock has no wasm-bindgen package; is the wasm32 dependency section intact?")
}

/// `wasm-bindgen` and `wasm-bindgen-test-runner` at the pinned version.
pub fn ensure_wasm_bindgen(root: &Path) -> Result<()> {
    let want = wasm_bindgen_version(root)?;
    let have = sh::probe(Command::new("wasm-bindgen").arg("--version")).unwrap_or_default();
    let runner = sh::have("wasm-bindgen-test-runner");
    if have == format!("wasm-bindgen {want}") && runner {
        return Ok(());
    }
    eprintln!(
        "wasm-bindgen CLI {want} is needed (found {:?}); installing it",
        if have.is_empty() { "none" } else { &have }
    );
    let locked = sh::run(sh::cargo().args([
        "install",
        "wasm-bindgen-cli",
        "--version",
        &want,
        "--locked",
        "--force",
    ]));
    if let Err(e) = locked {
        // The CLI's lock file can name a dependency version that a registry mirror lacks;
        // the unlocked resolution builds the same CLI.
        eprintln!("{e:#}; retrying without --locked");
        sh::run(sh::cargo().args(["install", "wasm-bindgen-cli", "--version", &want, "--force"]))?;
    }
    let have = sh::probe(Command::new("wasm-bindgen").arg("--version")).unwrap_or_default();
    if have != format!("wasm-bindgen {want}") {
        bail!("installed wasm-bindgen-cli {want}, but `wasm-bindgen --version` says {have:?}; is ~/.cargo/bin on the PATH?");
    }
    Ok(())
}

fn is_root() -> bool {
    sh::probe(Command::new("id").arg("-u")).as_deref() == Some("0")
}

/// Install Debian packages when running as root (`apt-get update` once if the first try
/// fails); otherwise stop with a message that names them.
fn apt_install(packages: &[&str], why: &str) -> Result<()> {
    if !is_root() {
        bail!("{why} needs the Debian packages {}: run `sudo apt-get install -y --no-install-recommends {}` and try again", packages.join(", "), packages.join(" "));
    }
    let install = || {
        let mut c = Command::new("apt-get");
        c.env("DEBIAN_FRONTEND", "noninteractive")
            .args(["install", "-y", "--no-install-recommends"])
            .args(packages);
        sh::run(&mut c)
    };
    if install().is_ok() {
        return Ok(());
    }
    sh::run(
        Command::new("apt-get")
            .env("DEBIAN_FRONTEND", "noninteractive")
            .arg("update"),
    )?;
    install()
}

/// Node.js runs the wasm tests (wasm-bindgen-test-runner's default environment).
pub fn ensure_node() -> Result<()> {
    if sh::have("node") {
        return Ok(());
    }
    apt_install(&["nodejs"], "running the wasm tests")
}

pub fn ensure_chromium() -> Result<()> {
    if Path::new(CHROMIUM).is_file() && Path::new(CHROMEDRIVER).is_file() {
        return Ok(());
    }
    apt_install(&["chromium", "chromium-driver"], "the end-to-end tests")?;
    if !(Path::new(CHROMIUM).is_file() && Path::new(CHROMEDRIVER).is_file()) {
        bail!("installed chromium and chromium-driver, but {CHROMIUM} or {CHROMEDRIVER} is still missing");
    }
    Ok(())
}

/// The binaryen release whose `wasm-opt` shrinks the page's wasm. Debian's binaryen is
/// older (version 108) and its output breaks wasm-bindgen pages, so the xtask installs
/// this one from npm instead of asking apt.
pub const BINARYEN: &str = "132.0.0";

/// `wasm-opt` from binaryen [`BINARYEN`], installed with npm under `dir` when it is missing
/// or another version (npm itself from Debian's packages if need be).
pub fn ensure_wasm_opt(dir: &Path) -> Result<PathBuf> {
    let pkg = npm_package(dir, "binaryen", BINARYEN, "shrinking the page's wasm")?;
    let bin = pkg.join("bin/wasm-opt");
    if !bin.is_file() {
        bail!(
            "binaryen@{BINARYEN} is installed under {}, but {} is missing",
            dir.display(),
            bin.display()
        );
    }
    Ok(bin)
}

/// The folder of npm package `name` at exactly `version` under `dir/node_modules`,
/// installing it there first when it is missing or another version.
pub fn npm_package(dir: &Path, name: &str, version: &str, why: &str) -> Result<PathBuf> {
    let pkg = dir.join("node_modules").join(name);
    let installed = || -> Option<String> {
        let text = std::fs::read_to_string(pkg.join("package.json")).ok()?;
        let v: serde_json::Value = serde_json::from_str(&text).ok()?;
        v["version"].as_str().map(str::to_string)
    };
    if installed().as_deref() == Some(version) {
        return Ok(pkg);
    }
    if !sh::have("npm") {
        apt_install(&["npm"], why)?;
    }
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    sh::run(
        Command::new("npm")
            .arg("install")
            .arg("--prefix")
            .arg(dir)
            .args(["--no-save", "--no-audit", "--no-fund", "--no-package-lock"])
            .arg(format!("{name}@{version}")),
    )?;
    let have = installed();
    if have.as_deref() != Some(version) {
        bail!(
            "installed {name}@{version} under {}, but found version {have:?}",
            dir.display()
        );
    }
    Ok(pkg)
}

/// The ESLint release the lint-js stage runs: a newer one may change what a rule reports,
/// so a version change is a deliberate edit here.
pub const ESLINT: &str = "10.16.0";

/// ESLint's command-line script at [`ESLINT`] (run with `node`), installed with npm under
/// `dir` when it is missing or another version.
pub fn ensure_eslint(dir: &Path) -> Result<PathBuf> {
    let pkg = npm_package(dir, "eslint", ESLINT, "linting the page's JavaScript")?;
    let bin = pkg.join("bin/eslint.js");
    if !bin.is_file() {
        bail!(
            "eslint@{ESLINT} is installed under {}, but {} is missing",
            dir.display(),
            bin.display()
        );
    }
    Ok(bin)
}

/// axe-core's browser bundle at [`AXE_CORE`], installed with npm under `dir` when it is
/// missing or another version.
pub fn ensure_axe(dir: &Path) -> Result<PathBuf> {
    let pkg = npm_package(
        dir,
        "axe-core",
        AXE_CORE,
        "the accessibility checks of the end-to-end tests",
    )?;
    let bundle = pkg.join("axe.min.js");
    if !bundle.is_file() {
        bail!(
            "axe-core@{AXE_CORE} is installed under {}, but {} is missing",
            dir.display(),
            bundle.display()
        );
    }
    Ok(bundle)
}

/// The Lighthouse release `cargo xtask bench-web --only lighthouse` runs: its scores and
/// audits change between releases, so a version change is a deliberate edit here (the
/// 12 line is the last to run on Node.js 20).
pub const LIGHTHOUSE: &str = "12.2.3";

/// Lighthouse's command-line entry at [`LIGHTHOUSE`], installed with npm under `dir` when
/// it is missing or another version.
pub fn ensure_lighthouse(dir: &Path) -> Result<PathBuf> {
    let pkg = npm_package(dir, "lighthouse", LIGHTHOUSE, "the Lighthouse bench")?;
    let cli = pkg.join("cli/index.js");
    if !cli.is_file() {
        bail!(
            "lighthouse@{LIGHTHOUSE} is installed under {}, but {} is missing",
            dir.display(),
            cli.display()
        );
    }
    Ok(cli)
}

/// The esbuild release that bundles the dist folder's page scripts: its output is what
/// visitors run, so a version change is a deliberate edit here.
pub const ESBUILD: &str = "0.28.2";
