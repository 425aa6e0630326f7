//! Building the wasm and its JS glue into `www/pkg/`, and writing the static dist folder.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};

use crate::{assets, bundle, sh, tools};

/// The cargo target directory (honours `CARGO_TARGET_DIR`).
pub fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => root.join(d),
        None => root.join("target"),
    }
}

/// `cargo build --lib --release` for wasm32, then `wasm-bindgen --target web` into
/// `www/pkg/` (gitignored), twice: the page's module `feint` (without the `lab` feature,
/// so the main thread loads little) and `feint_lab` (with it) for the evolve and train
/// workers (`www/lab/`). Returns the path of the page's `.wasm`.
///
/// The page's module is built with the `wasm-page` profile (opt-level "z", for size: it is
/// the download a first visit waits for), the workers' with `release` (their games are the
/// hot path of an evolve run) and WebAssembly's 128-bit SIMD ([`SIMD_RUSTFLAGS`]).
///
/// The page's module then goes through binaryen's `wasm-opt -Oz`, because the page loads it
/// before the first frame and it is the one download a visitor waits for. The workers' module
/// is left as rustc wrote it.
pub fn build(root: &Path) -> Result<PathBuf> {
    let wasm_opt = tools::ensure_wasm_opt(&target_dir(root).join("npm"))?;
    let out = build_module(
        root,
        "feint",
        "wasm-page",
        &["--no-default-features"],
        Some(&wasm_opt),
        false,
    )?;
    build_module(root, "feint_lab", "release", &[], None, true)?;
    Ok(out)
}

/// The most the page's wasm may weigh gzipped (`gzip -9`): 150 KiB.
pub const PAGE_BUDGET_GZ: u64 = 150 * 1024;

/// Fail when the page's wasm is over [`PAGE_BUDGET_GZ`], saying by how much.
pub fn check_page_budget(page: &Path) -> Result<()> {
    let (_, gz) = sizes(page)?;
    let Some(gz) = gz else {
        bail!("cannot check the page's wasm size budget: `gzip` is not installed");
    };
    if gz > PAGE_BUDGET_GZ {
        bail!(
            "the page's wasm is {gz} bytes gzipped, {} over its budget of {PAGE_BUDGET_GZ} bytes",
            gz - PAGE_BUDGET_GZ
        );
    }
    Ok(())
}

/// The wasm features rustc's wasm32 target emits by default; `wasm-opt` must be told, or it
/// refuses the module.
const WASM_FEATURES: &[&str] = &[
    "--enable-bulk-memory",
    "--enable-mutable-globals",
    "--enable-nontrapping-float-to-int",
    "--enable-sign-ext",
    "--enable-reference-types",
    "--enable-multivalue",
    "--enable-simd",
];

/// The environment variable and flags that build a wasm32 module with `simd128`, so the
/// optimiser's lanes engine runs its SIMD build (src/deception/lanes/simd128.rs). Target
/// features apply to a whole module and a module cannot test for instructions at run
/// time, so only the workers' module, which evaluates, and the wasm tests, which check
/// that build, get them: the page's module stays as small as it was. Every current
/// browser runs simd128.
pub const SIMD_RUSTFLAGS: (&str, &str) = (
    "CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS",
    "-C target-feature=+simd128",
);

fn build_module(
    root: &Path,
    name: &str,
    profile: &str,
    features: &[&str],
    wasm_opt: Option<&Path>,
    simd: bool,
) -> Result<PathBuf> {
    let mut cargo = sh::cargo();
    if simd {
        cargo.env(SIMD_RUSTFLAGS.0, SIMD_RUSTFLAGS.1);
    } else {
        cargo.env_remove(SIMD_RUSTFLAGS.0);
    }
    sh::run(
        cargo
            .current_dir(root)
            .args([
                "build",
                "-p",
                "feint",
                "--lib",
                "--profile",
                profile,
                "--target",
                tools::WASM_TARGET,
            ])
            .args(features),
    )?;
    let wasm = target_dir(root)
        .join(tools::WASM_TARGET)
        .join(profile)
        .join("feint.wasm");
    if !wasm.is_file() {
        bail!("the build succeeded but {} is missing", wasm.display());
    }
    let pkg = root.join("www/pkg");
    sh::run(
        Command::new("wasm-bindgen")
            .current_dir(root)
            .args([
                "--target",
                "web",
                "--no-typescript",
                "--out-name",
                name,
                "--out-dir",
            ])
            .arg(&pkg)
            .arg(&wasm),
    )?;
    let out = pkg.join(format!("{name}_bg.wasm"));
    if let Some(wasm_opt) = wasm_opt {
        // Written beside and renamed over, so that a failed run leaves no half-written module.
        let tmp = pkg.join(format!("{name}_bg.opt.wasm"));
        sh::run(
            Command::new(wasm_opt)
                .arg("-Oz")
                .args(WASM_FEATURES)
                .arg(&out)
                .arg("-o")
                .arg(&tmp),
        )?;
        std::fs::rename(&tmp, &out).with_context(|| format!("replacing {}", out.display()))?;
    }
    let (raw, gz) = sizes(&out)?;
    eprintln!(
        "wasm: {} ({} bytes raw, {} bytes gzipped)",
        out.display(),
        raw,
        gz.map_or("?".into(), |g| g.to_string())
    );
    Ok(out)
}

/// Raw and `gzip -9` size of a file (the gzipped one if `gzip` is installed).
pub fn sizes(path: &Path) -> Result<(u64, Option<u64>)> {
    let raw = std::fs::metadata(path)
        .with_context(|| format!("reading {}", path.display()))?
        .len();
    let gz = Command::new("gzip")
        .args(["-9", "-c"])
        .arg(path)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| o.stdout.len() as u64);
    Ok((raw, gz))
}

/// The file a dist folder carries so that `dist` only ever deletes its own output.
const MARKER: &str = ".feint-dist";

/// What [`dist`] wrote: the files it renamed after their content.
pub struct Dist {
    /// Paths relative to the folder, from the built name (`www/pkg/feint_bg.wasm`) to the
    /// hashed one.
    pub renamed: BTreeMap<String, String>,
}

impl Dist {
    /// Where the built file `rel` (a path relative to the folder) is in the folder.
    pub fn path(&self, rel: &str) -> String {
        self.renamed
            .get(rel)
            .cloned()
            .unwrap_or_else(|| rel.to_string())
    }
}

/// Copy the page into `out`: `index.html` and `www/` (with the built `www/pkg/`), nothing
/// else. Every reference inside is relative, so the folder works under any subpath. The
/// wasm modules and their glue are then renamed after their content, the page's scripts
/// and styles bundled into few files ([`bundle`]), and every text and wasm file gets
/// `.br` and `.gz` copies ([`assets`]; docs/SERVING.md says how a host uses them).
pub fn dist(root: &Path, out: &Path) -> Result<Dist> {
    if out.exists() {
        let ours = out.join(MARKER).is_file() || std::fs::read_dir(out)?.next().is_none();
        if !ours {
            bail!(
                "{} exists and is not a feint dist folder (no {MARKER}); refusing to overwrite it",
                out.display()
            );
        }
        std::fs::remove_dir_all(out).with_context(|| format!("removing {}", out.display()))?;
    }
    std::fs::create_dir_all(out)?;
    std::fs::write(
        out.join(MARKER),
        "written by `cargo xtask dist`; the whole folder is replaced on the next run\n",
    )?;
    std::fs::copy(root.join("index.html"), out.join("index.html")).context("copying index.html")?;
    copy_tree(&root.join("www"), &out.join("www"))?;
    if !out.join("www/pkg/feint_bg.wasm").is_file() {
        bail!(
            "{}: www/pkg/feint_bg.wasm is missing; build the wasm first",
            out.display()
        );
    }
    let renamed = assets::hash_names(out)?;
    // Its own npm folder: an install with --no-save prunes what else a folder holds.
    let esbuild = bundle::ensure_esbuild(&target_dir(root).join("esbuild"))?;
    bundle::bundle(out, &esbuild)?;
    check_relative(out)?;
    assets::precompress(out, &target_dir(root).join("precompressed"))?;
    Ok(Dist { renamed })
}

fn copy_tree(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from).with_context(|| format!("reading {}", from.display()))? {
        let entry = entry?;
        let name = entry.file_name();
        let name_s = name.to_string_lossy();
        // wasm-bindgen writes a .gitignore into pkg/; a static host needs none of the dotfiles.
        if name_s.starts_with('.') {
            continue;
        }
        let ty = entry.file_type()?;
        if ty.is_dir() {
            copy_tree(&entry.path(), &to.join(&name))?;
        } else if ty.is_file() {
            std::fs::copy(entry.path(), to.join(&name))
                .with_context(|| format!("copying {}", entry.path().display()))?;
        }
    }
    Ok(())
}

/// Root-relative references (`src="/..."`, `from '/...'`) would break under a subpath.
fn check_relative(dir: &Path) -> Result<()> {
    let mut bad = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d)? {
            let p = entry?.path();
            if p.is_dir() {
                stack.push(p);
                continue;
            }
            let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
            if !matches!(ext, "html" | "js" | "css") {
                continue;
            }
            let text = std::fs::read_to_string(&p)?;
            for pat in [
                "src=\"/",
                "href=\"/",
                "from '/",
                "from \"/",
                "import('/",
                "url(/",
                "fetch('/",
            ] {
                if text.contains(pat) {
                    bad.push(format!("{}: contains {pat:?}", p.display()));
                }
            }
        }
    }
    if !bad.is_empty() {
        bail!(
            "the dist folder must use relative paths only:\n  {}",
            bad.join("\n  ")
        );
    }
    Ok(())
}
