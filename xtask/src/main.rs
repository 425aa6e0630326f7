//! `cargo xtask`: feint's build, serve, dist and test tasks, in Rust so that they run the
//! same on every machine (the alias lives in `.cargo/config.toml`).
//!
//! - `cargo xtask serve [--port P] [--dist]`: install what is missing, build the wasm, serve
//!   the playground on http://127.0.0.1:P (default 8000); with `--dist`, the dist folder.
//! - `cargo xtask dist [--out DIR]`: a self-contained static folder (default `dist/`) with
//!   relative paths only, for any static host under any subpath.
//! - `cargo xtask package [--out DIR]`: the embeddable playground as an npm package,
//!   `feint-playground-<version>.tgz` (default DIR `target/package/`; docs/EMBED.md).
//! - `cargo xtask test [...]`: every check, in CI order; `.ci/run` runs exactly this.
//!
//! Each module does one thing: [`tools`] installs, [`wasm`] builds, [`serve`] serves,
//! [`test`] sequences the stages, [`e2e`] drives a real Chromium.

mod assets;
mod bench_web;
mod bundle;
// The browser helpers still drop their cleanup results (killing Chromium, closing the
// session, removing its profile) untyped; until they name them, the two lints stop here.
#[allow(clippy::let_underscore_untyped, clippy::let_underscore_must_use)]
mod e2e;
mod lighthouse;
mod package;
#[cfg(test)]
mod preload;
mod serve;
mod sh;
mod test;
mod tools;
mod wasm;

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};

const HELP: &str = "\
cargo xtask <command> [options]

commands:
  serve [--port P]       build the wasm and serve the playground on http://127.0.0.1:P (default 8000)
    --dist               write dist/ first and serve it (hashed names, pre-compressed copies)
  dist [--out DIR]       write a self-contained static site to DIR (default dist/)
  package [--out DIR]    write the npm package feint-playground-<version>.tgz to DIR (default target/package/)
  test [options]         run every check, in order: fmt, clippy, clippy-wasm, native, wasm, e2e
    --only S1,S2         run only these stages
    --skip S1,S2         skip these stages
    --e2e-only           the same as --only e2e
    --e2e NAME           run only the end-to-end tests whose name contains NAME (repeatable)
    --list               list the stages and end-to-end tests, run nothing
  bench-web [--json]     the `feint bench` workload natively and in headless Chromium, their ratio,
                         the page's evaluation (lanes against one game at a time), one paper-scale
                         evolve run (1000 x 400) in the browser's worker pool beside the native run
                         of the same case, the first load's steps to the drawn field, and
                         Lighthouse's mobile and desktop scores of the first visit
    --steps N, --repeats N   the workload size (default 2000000 steps, 7 repeats, as feint bench)
    --only P1,P2         run only these parts: workload, evaluate, evolve, first-draw, lighthouse
    --lighthouse-runs N  Lighthouse runs per preset, the median kept (default 3)
    --no-evolve          skip the paper-scale evolve run
  help                   this text
";

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("\nxtask: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<()> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    if args.is_empty() {
        eprint!("{HELP}");
        bail!("no command given");
    }
    let command = args.remove(0);
    let root = repo_root()?;
    match command.as_str() {
        "serve" => {
            let mut port = 8000u16;
            let mut dist = false;
            let mut it = args.into_iter();
            while let Some(a) = it.next() {
                match a.as_str() {
                    "--dist" => dist = true,
                    "--port" | "-p" => {
                        let v = it.next().context("--port needs a number")?;
                        port = v
                            .parse()
                            .with_context(|| format!("--port: {v:?} is not a port number"))?;
                    }
                    other => bail!("serve: unknown option {other:?} (see `cargo xtask help`)"),
                }
            }
            tools::ensure_wasm_target()?;
            tools::ensure_wasm_bindgen(&root)?;
            wasm::build(&root)?;
            if dist {
                let out = root.join("dist");
                wasm::dist(&root, &out)?;
                return serve::serve_playground(&root, port, Some(&out));
            }
            serve::serve_playground(&root, port, None)
        }
        "dist" => {
            let mut out = root.join("dist");
            let mut it = args.into_iter();
            while let Some(a) = it.next() {
                match a.as_str() {
                    "--out" | "-o" => {
                        let v = it.next().context("--out needs a directory")?;
                        out = std::env::current_dir()?.join(v);
                    }
                    other => bail!("dist: unknown option {other:?} (see `cargo xtask help`)"),
                }
            }
            tools::ensure_wasm_target()?;
            tools::ensure_wasm_bindgen(&root)?;
            wasm::build(&root)?;
            wasm::dist(&root, &out)?;
            println!("wrote {}", out.display());
            Ok(())
        }
        "package" => {
            let mut out = wasm::target_dir(&root).join("package");
            let mut it = args.into_iter();
            while let Some(a) = it.next() {
                match a.as_str() {
                    "--out" | "-o" => {
                        let v = it.next().context("--out needs a directory")?;
                        out = std::env::current_dir()?.join(v);
                    }
                    other => bail!("package: unknown option {other:?} (see `cargo xtask help`)"),
                }
            }
            let path = package::run(&root, &out)?;
            println!("wrote {}", path.display());
            Ok(())
        }
        "test" => test::run(&root, test::Options::parse(args)?),
        "bench-web" => bench_web::run(&root, args),
        "help" | "--help" | "-h" => {
            print!("{HELP}");
            Ok(())
        }
        other => {
            eprint!("{HELP}");
            bail!("unknown command {other:?}")
        }
    }
}

/// The workspace root: the parent of this crate's manifest directory.
fn repo_root() -> Result<PathBuf> {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let root = here.parent().context("xtask has no parent directory")?;
    root.canonicalize()
        .with_context(|| format!("cannot resolve {}", root.display()))
}
