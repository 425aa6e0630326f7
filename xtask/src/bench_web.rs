//! `cargo xtask bench-web [--json] [--only PARTS]`: the `feint bench` workload natively and
//! in headless Chromium in one run and their ratio; the page's evaluation both ways; one
//! paper-scale evolve run (population 1000, 400 generations) in the page's worker pool,
//! timed beside `feint evolve` of the same case in the same run, with the ratio, whether
//! the two fronts are the same and where the coordinator's time went per generation; and
//! the first load's steps up to the drawn field (the `feint:*` marks of `www/lib/marks.js`);
//! and Lighthouse's mobile and desktop scores of the first visit ([`crate::lighthouse`]).
//!
//! The browser half reuses the end-to-end harness ([`crate::e2e::run_selected`]: the
//! served dist site, chromedriver, session cleanup) with one [`Test`] per part. In the
//! page, `window.feintBenchWeb` (`www/lab/evolve.js`) runs the workload of
//! `feint::experiment::bench` in one pool worker (`www/lab/worker.js`, `WebBench` in
//! `src/web/evolve.rs`) with the same warm-up, repeats and median as `feint bench`.
//!
//! The page's evolve engine is timed both ways in the same run:
//! `window.feintBenchEvaluate` (`www/lab/bench.js`) evaluates 1000 seeded random
//! genomes in one worker with the lanes engine's `simd128` build (`WebEvaluator::evaluate`)
//! and one game at a time (`evaluateOneAtATime`), and checks that both give the same
//! objectives bit for bit.
//!
//! With `--json` the last line is one object of every figure printed
//! (`native_steps_per_s`, `browser_steps_per_s`, `ratio`, `paper_evolve_browser_s`,
//! `paper_evolve_native_s`, `paper_evolve_browser_over_native`,
//! `first_draw_after_wasm_ms`, …); the parts not run leave their keys out.

use std::path::Path;
use std::process::Command;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use anyhow::{bail, ensure, Context, Result};
use serde_json::{json, Value};

use crate::e2e::{self, Harness, Test, TestFuture};
use crate::{lighthouse, sh, tools, wasm};

/// What the browser tests measured (a test is a plain `fn`, so results travel here).
struct Measured {
    bench: Option<Value>,
    evaluate: Option<Value>,
    evolve: Option<Value>,
    first_draw: Option<Value>,
}

static MEASURED: Mutex<Measured> = Mutex::new(Measured {
    bench: None,
    evaluate: None,
    evolve: None,
    first_draw: None,
});

/// The workload size, shared with the browser test.
static SIZE: Mutex<(u64, u32)> = Mutex::new((2_000_000, 7));

struct Options {
    json: bool,
    steps: u64,
    repeats: u32,
    /// The parts to run, from [`PARTS`] (`--only`; `--no-evolve` drops `evolve`).
    parts: Vec<&'static str>,
    /// Lighthouse runs per preset (`--lighthouse-runs`).
    lighthouse_runs: usize,
}

/// The parts of the bench, in the order they run: the `feint bench` workload natively and
/// in one worker, the page's evaluation both ways, the paper-scale evolve run (with the
/// native run of the same case), the first load's breakdown up to the drawn field, and
/// Lighthouse's scores of the first visit.
const PARTS: [&str; 5] = ["workload", "evaluate", "evolve", "first-draw", "lighthouse"];

impl Options {
    fn has(&self, part: &str) -> bool {
        self.parts.contains(&part)
    }
}

impl Options {
    fn parse(args: Vec<String>) -> Result<Options> {
        let mut o = Options {
            json: false,
            steps: 2_000_000,
            repeats: 7,
            parts: PARTS.to_vec(),
            lighthouse_runs: 3,
        };
        let mut it = args.into_iter();
        while let Some(a) = it.next() {
            let mut value = |name: &str| it.next().with_context(|| format!("{name} needs a value"));
            match a.as_str() {
                "--json" => o.json = true,
                "--steps" => {
                    let v = value("--steps")?;
                    o.steps = v
                        .parse()
                        .with_context(|| format!("--steps: {v:?} is not a number"))?;
                }
                "--repeats" => {
                    let v = value("--repeats")?;
                    o.repeats = v
                        .parse()
                        .with_context(|| format!("--repeats: {v:?} is not a number"))?;
                }
                "--no-evolve" => o.parts.retain(|p| *p != "evolve"),
                "--lighthouse-runs" => {
                    let v = value("--lighthouse-runs")?;
                    o.lighthouse_runs = v.parse().ok().filter(|n| *n >= 1).with_context(|| {
                        format!("--lighthouse-runs: {v:?} is not a number of runs (1 or more)")
                    })?;
                }
                "--only" => {
                    let v = value("--only")?;
                    let mut parts = Vec::new();
                    for name in v.split(',').map(str::trim) {
                        let part = PARTS.iter().find(|p| **p == name).with_context(|| {
                            format!(
                                "--only: {name:?} is not a part of the bench (the parts: {})",
                                PARTS.join(", ")
                            )
                        })?;
                        parts.push(*part);
                    }
                    o.parts = PARTS
                        .iter()
                        .copied()
                        .filter(|p| parts.contains(p))
                        .collect();
                }
                other => bail!("bench-web: unknown option {other:?} (see `cargo xtask help`)"),
            }
        }
        ensure!(
            o.steps >= 1000 && o.repeats >= 1,
            "bench-web: --steps must be >= 1000 and --repeats >= 1"
        );
        Ok(o)
    }
}

pub fn run(root: &Path, args: Vec<String>) -> Result<()> {
    let o = Options::parse(args)?;
    tools::ensure_wasm_target()?;
    tools::ensure_wasm_bindgen(root)?;
    tools::ensure_chromium()?;
    wasm::build(root)?;
    let lab = wasm::sizes(&root.join("www/pkg/feint_lab_bg.wasm"))?;
    let page = wasm::sizes(&root.join("www/pkg/feint_bg.wasm"))?;

    // Native: the release binary with the crate's own release profile (fat LTO), for the
    // parts that compare with it.
    let feint = wasm::target_dir(root).join("release/feint");
    if o.has("workload") || o.has("evolve") {
        sh::run(
            sh::cargo()
                .current_dir(root)
                .args(["build", "--release", "--bin", "feint"]),
        )?;
    }
    let native = if o.has("workload") {
        Some(native_bench(root, &feint, &o)?)
    } else {
        None
    };
    let native_evolve = if o.has("evolve") {
        Some(native_paper_evolve(root, &feint)?)
    } else {
        None
    };

    if let Ok(mut s) = SIZE.lock() {
        *s = (o.steps, o.repeats);
    }
    let mut tests: Vec<&Test> = Vec::new();
    for (part, test) in [
        ("workload", &BROWSER_BENCH),
        ("evaluate", &BROWSER_EVALUATE),
        ("evolve", &PAPER_EVOLVE),
        ("first-draw", &FIRST_DRAW),
    ] {
        if o.has(part) {
            tests.push(test);
        }
    }
    if !tests.is_empty() {
        e2e::run_selected(root, &tests)?;
    }
    let lighthouse = if o.has("lighthouse") {
        Some(lighthouse::run(root, &lighthouse::Runs(o.lighthouse_runs))?)
    } else {
        None
    };
    let m = MEASURED
        .lock()
        .map_err(|_| anyhow::anyhow!("a browser test panicked"))?;
    let mut summary = serde_json::Map::new();
    println!();
    println!(
        "wasm                     page {} B ({} B gzipped), lab {} B ({} B gzipped)",
        page.0,
        page.1.unwrap_or(0),
        lab.0,
        lab.1.unwrap_or(0)
    );
    summary.insert("wasm_page_gz_bytes".into(), json!(page.1));
    summary.insert("wasm_lab_gz_bytes".into(), json!(lab.1));

    let mut same_workload = true;
    if let Some(native) = &native {
        let bench = m
            .bench
            .clone()
            .context("the browser bench reported nothing")?;
        // The browser plays one game at a time, so it is compared with the native game one
        // at a time; the native optimiser's lanes rate is printed beside it.
        let native_rate = native["scalar_game_steps_per_s"]
            .as_f64()
            .context("feint bench: no scalar_game_steps_per_s")?;
        let native_lanes = native["game_steps_per_s"].as_f64().unwrap_or(f64::NAN);
        let browser_rate = bench["game_steps_per_s"]
            .as_f64()
            .context("the browser bench: no game_steps_per_s")?;
        let ratio = browser_rate / native_rate;
        same_workload = bench["workload"] == native["workload"];
        println!(
            "workload                 {}",
            native["workload"].as_str().unwrap_or("?")
        );
        println!(
            "native  game steps/s     {native_rate:.0} (median of {}, one game at a time; the optimiser's lanes: {native_lanes:.0})",
            o.repeats
        );
        println!(
            "browser game steps/s     {browser_rate:.0} (median of {}, one worker; workload {})",
            o.repeats,
            if same_workload {
                "identical"
            } else {
                "DIFFERENT"
            }
        );
        println!("browser / native         {ratio:.3}");
        summary.insert("native_steps_per_s".into(), json!(native_rate));
        summary.insert("native_lanes_steps_per_s".into(), json!(native_lanes));
        summary.insert("browser_steps_per_s".into(), json!(browser_rate));
        summary.insert("ratio".into(), json!(ratio));
        if !same_workload {
            println!(
                "                         the browser ran {} (native: {})",
                bench["workload"], native["workload"]
            );
        }
    }

    let mut evaluate_identical = true;
    if o.has("evaluate") {
        let evaluate = m
            .evaluate
            .clone()
            .context("the browser evaluation bench reported nothing")?;
        let (lanes_s, one_s) = (
            evaluate["lanes_s"].as_f64().unwrap_or(f64::NAN),
            evaluate["one_at_a_time_s"].as_f64().unwrap_or(f64::NAN),
        );
        let speedup = one_s / lanes_s;
        evaluate_identical = evaluate["identical"] == Value::Bool(true);
        println!(
            "page evolve engine       {} genomes in one worker: lanes (simd128) {:.3} s, one game at a time {:.3} s: {speedup:.2}x (median of {}); objectives identical: {}",
            evaluate["genomes"], lanes_s, one_s, evaluate["repeats"], evaluate["identical"]
        );
        summary.insert("evaluate_lanes_s".into(), json!(lanes_s));
        summary.insert("evaluate_one_at_a_time_s".into(), json!(one_s));
        summary.insert("evaluate_speedup".into(), json!(speedup));
        summary.insert("evaluate_identical".into(), evaluate["identical"].clone());
    }

    let mut front_differs = false;
    if let Some(native_evolve) = &native_evolve {
        let evolve = m.evolve.clone().unwrap_or(Value::Null);
        let browser_s = evolve["total_s"].as_f64().unwrap_or(f64::NAN);
        let native_s = native_evolve.wall_s;
        let matches = front_equal(&evolve["front"], &native_evolve.front);
        front_differs = matches != Some(true);
        println!(
            "paper-scale evolve       browser {browser_s:.1} s from Start to the front ({:.1} s of generations) on {} workers; native `feint evolve` {native_s:.1} s ({} threads); browser / native {:.2}",
            evolve["generations_s"].as_f64().unwrap_or(f64::NAN),
            evolve["workers"],
            native_evolve.threads,
            browser_s / native_s,
        );
        println!(
            "                         {} games; front identical to this run's native front: {}; to the shipped front: {}",
            evolve["evaluations"],
            matches.map_or("?".to_string(), |b| b.to_string()),
            evolve["matches_shipped"],
        );
        let p = &evolve["profile"];
        let per = |k: &str| {
            let g = p["generations"].as_f64().unwrap_or(f64::NAN);
            p[k].as_f64()
                .map_or("?".to_string(), |v| format!("{:.1}", v / g))
        };
        println!(
            "                         per generation (ms): ask {}, evaluate {} (the workers evaluating {} summed, the busiest {}), tell {}, progress {}, checkpoints {} ({} written)",
            per("ask"),
            per("evaluate"),
            per("workerEval"),
            per("slowestWorker"),
            per("tell"),
            per("progress"),
            per("checkpoint"),
            p["checkpoints"],
        );
        println!(
            "                         main-thread long tasks meanwhile: {} (longest {} ms)",
            evolve["long_tasks"], evolve["longest_task_ms"]
        );
        summary.insert("paper_evolve_browser_s".into(), evolve["total_s"].clone());
        summary.insert(
            "paper_evolve_generations_s".into(),
            evolve["generations_s"].clone(),
        );
        summary.insert("paper_evolve_workers".into(), evolve["workers"].clone());
        summary.insert("paper_evolve_native_s".into(), json!(native_s));
        summary.insert(
            "paper_evolve_browser_over_native".into(),
            json!(browser_s / native_s),
        );
        summary.insert("paper_front_matches_native".into(), json!(matches));
        summary.insert(
            "paper_front_matches_shipped".into(),
            evolve["matches_shipped"].clone(),
        );
        summary.insert("paper_evolve_profile_ms".into(), evolve["profile"].clone());
    }

    let mut first_errors = false;
    if o.has("first-draw") {
        let fd = m
            .first_draw
            .clone()
            .context("the first-draw bench reported nothing")?;
        first_errors = fd["console_errors"].as_u64() != Some(0);
        let ms = |k: &str| {
            fd["median_ms"][k]
                .as_f64()
                .map_or("?".to_string(), |v| format!("{v:.0}"))
        };
        println!(
            "first draw               field drawn {} ms after the wasm arrived, playground's first frame (interactive) {} ms after (median of {} first visits)",
            ms("after_wasm"),
            ms("interactive_after_wasm"),
            fd["loads"],
        );
        println!(
            "                         ms since navigation: html {}, main.js runs {}, wasm fetched {}, instantiated {}, policies fetched {}, parsed {}, field drawn {}, game ready {}, first frame {} ({} scripts fetched, the last at {})",
            ms("html"),
            ms("main"),
            ms("wasm-fetched"),
            ms("wasm-instantiated"),
            ms("policies-fetched"),
            ms("policies-parsed"),
            ms("field-drawn"),
            ms("game-ready"),
            ms("first-frame"),
            fd["scripts"],
            ms("last-script"),
        );
        println!(
            "                         console errors: {}",
            fd["console_errors"]
        );
        summary.insert(
            "first_draw_after_wasm_ms".into(),
            fd["median_ms"]["after_wasm"].clone(),
        );
        summary.insert(
            "first_frame_after_wasm_ms".into(),
            fd["median_ms"]["interactive_after_wasm"].clone(),
        );
        summary.insert("first_draw_ms".into(), fd["median_ms"].clone());
    }

    if let Some(Value::Object(figures)) = lighthouse {
        summary.extend(figures);
    }

    if o.json {
        println!("{}", Value::Object(summary));
    }
    ensure!(
        evaluate_identical,
        "the page's lanes and one-game-at-a-time evaluation gave different objectives"
    );
    ensure!(
        same_workload,
        "the browser ran another workload than native"
    );
    ensure!(
        !front_differs,
        "the browser's paper-scale front differs from the native front of the same case"
    );
    ensure!(!first_errors, "the first load logged console errors");
    Ok(())
}

fn native_bench(root: &Path, feint: &Path, o: &Options) -> Result<Value> {
    println!(
        "native: feint bench --json ({} steps x {} repeats)",
        o.steps, o.repeats
    );
    let out = Command::new(feint)
        .current_dir(root)
        .args([
            "bench",
            "--json",
            "--steps",
            &o.steps.to_string(),
            "--repeats",
            &o.repeats.to_string(),
        ])
        .output()
        .with_context(|| format!("running {}", feint.display()))?;
    ensure!(
        out.status.success(),
        "feint bench failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(text.lines().last().unwrap_or_default())
        .with_context(|| format!("feint bench --json printed {text:?}"))
}

/// The native run of the case the browser evolves, in the same invocation.
struct NativeEvolve {
    wall_s: f64,
    threads: usize,
    front: Value,
}

/// `feint evolve` of the paper-scale case ([`PAPER_CASE`]), timed from start to its front
/// file, on all the machine's threads (as `feint repro` runs it).
fn native_paper_evolve(root: &Path, feint: &Path) -> Result<NativeEvolve> {
    let dir = wasm::target_dir(root).join("bench-web");
    std::fs::create_dir_all(&dir)?;
    let out = dir.join("native-front.json");
    std::fs::remove_file(&out).ok();
    let mut args: Vec<&str> = vec!["evolve"];
    args.extend_from_slice(PAPER_CASE);
    println!("native: feint {} (timed)", args.join(" "));
    let t = Instant::now();
    let status = Command::new(feint)
        .current_dir(root)
        .args(&args)
        .args(["--no-checkpoint", "--quiet", "--out"])
        .arg(&out)
        .status()
        .with_context(|| format!("running {}", feint.display()))?;
    let wall_s = t.elapsed().as_secs_f64();
    ensure!(status.success(), "feint evolve failed ({status})");
    let text =
        std::fs::read_to_string(&out).with_context(|| format!("reading {}", out.display()))?;
    Ok(NativeEvolve {
        wall_s,
        threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        front: serde_json::from_str(&text).context("the native front")?,
    })
}

/// The case and budget of the paper-scale run, as `feint evolve` flags: the equal-speed G1
/// case with input set 1 and seed 1, the settings of the shipped front.
const PAPER_CASE: &[&str] = &[
    "--speeds", "equal", "--goal", "1", "--input", "1", "--pop", "1000", "--gens", "400", "--seed",
    "1",
];

/// Two `feint-front` files are the same run's result: equal but for the wall time (`None`
/// when either is missing).
fn front_equal(a: &Value, b: &Value) -> Option<bool> {
    let strip = |v: &Value| {
        let mut v = v.as_object()?.clone();
        v.remove("wall_s");
        Some(v)
    };
    Some(strip(a)? == strip(b)?)
}

const BROWSER_BENCH: Test = Test {
    name: "bench_web_workload",
    run: |h| -> TestFuture<'_> { Box::pin(browser_bench(h)) },
    timeout: Duration::from_secs(900),
};

const BROWSER_EVALUATE: Test = Test {
    name: "bench_web_evaluate",
    run: |h| -> TestFuture<'_> { Box::pin(browser_evaluate(h)) },
    timeout: Duration::from_secs(600),
};

const PAPER_EVOLVE: Test = Test {
    name: "bench_web_paper_evolve",
    run: |h| -> TestFuture<'_> { Box::pin(paper_evolve(h)) },
    timeout: Duration::from_secs(1800),
};

async fn open(h: &Harness) -> Result<()> {
    h.goto(&h.url("")).await?;
    // The lab panels, which define the bench's entry points, load when scrolled near.
    h.scroll_to("#evolve-panel", "start").await?;
    h.wait_for(
        "document.body.dataset.ready === 'true' && typeof window.feintBenchWeb === 'function'",
        Duration::from_secs(30),
    )
    .await
}

async fn browser_bench(h: &Harness) -> Result<()> {
    open(h).await?;
    let (steps, repeats) = SIZE.lock().map(|s| *s).unwrap_or((2_000_000, 7));
    h.js(&format!(
        "window.__bench = null;
         window.feintBenchWeb({{ steps: {steps}, repeats: {repeats} }})
           .then((r) => {{ window.__bench = r; }}, (e) => {{ window.__bench = {{ error: String(e && e.message || e) }}; }});"
    ))
    .await?;
    h.wait_for("window.__bench !== null", Duration::from_secs(880))
        .await?;
    let r = h.js("return window.__bench;").await?;
    if let Some(e) = r.get("error") {
        bail!("the browser bench failed: {e}");
    }
    println!(
        "    browser: {:.0} game steps/s (range {:.0} .. {:.0})",
        r["game_steps_per_s"].as_f64().unwrap_or(0.0),
        r["min_steps_per_s"].as_f64().unwrap_or(0.0),
        r["max_steps_per_s"].as_f64().unwrap_or(0.0)
    );
    if let Ok(mut m) = MEASURED.lock() {
        m.bench = Some(r);
    }
    Ok(())
}

async fn browser_evaluate(h: &Harness) -> Result<()> {
    open(h).await?;
    h.js(
        "window.__evaluate = null;
         window.feintBenchEvaluate({ genomes: 1000, repeats: 5 })
           .then((r) => { window.__evaluate = r; }, (e) => { window.__evaluate = { error: String(e && e.message || e) }; });",
    )
    .await?;
    h.wait_for("window.__evaluate !== null", Duration::from_secs(580))
        .await?;
    let r = h.js("return window.__evaluate;").await?;
    if let Some(e) = r.get("error") {
        bail!("the browser evaluation bench failed: {e}");
    }
    println!("    browser evaluation: {r}");
    if let Ok(mut m) = MEASURED.lock() {
        m.evaluate = Some(r);
    }
    Ok(())
}

/// One paper-scale run of the equal-speed G1 case with input set 1 and seed 1 — the
/// settings of the shipped front, which `feint repro` evolved natively — on as many
/// workers as the browser reports cores.
async fn paper_evolve(h: &Harness) -> Result<()> {
    open(h).await?;
    h.js(
        "const set = (id, v) => { const e = document.getElementById(id); e.value = v; };
         set('ev-speeds', 'equal'); set('ev-goal', '1'); set('ev-input', '1'); set('ev-seed', '1');
         document.getElementById('ev-paper').click();
         window.__evLong = [];
         new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__evLong.push(Math.round(e.duration)); for (const e of l.getEntries()) (window.__evLongAt = window.__evLongAt || []).push([Math.round(e.startTime), Math.round(e.duration)]); })
           .observe({ type: 'longtask' });",
    )
    .await?;
    let t = Instant::now();
    h.js("document.getElementById('ev-start').click();").await?;
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'done'",
        Duration::from_secs(1780),
    )
    .await?;
    let total = t.elapsed().as_secs_f64();
    let v = h
        .js(
            "const d = document.querySelector('#evolve-panel').dataset;
             document.querySelector('#evolve-panel details.ev-io').open = true;
             document.getElementById('ev-json').value = '';
             document.getElementById('ev-export').click();
             return { wallS: Number(d.wallS), workers: Number(d.workers), evaluations: Number(d.evaluations), long: window.__evLong,
                      ms: Number(d.doneMs) - Number(d.startedMs), profile: window.__feint.evolveProfile || null };",
        )
        .await?;
    h.wait_for(
        "document.getElementById('ev-json').value.length > 0",
        Duration::from_secs(30),
    )
    .await?;
    let json = h
        .js("return document.getElementById('ev-json').value;")
        .await?;
    let browser: Value =
        serde_json::from_str(json.as_str().unwrap_or_default()).context("the exported front")?;
    let root = crate::repo_root()?;
    let shipped_path = root.join("www/policies/fronts/front-equal-g1-i1.json");
    let matches = match std::fs::read_to_string(&shipped_path) {
        Ok(text) => {
            let shipped: Value = serde_json::from_str(&text)?;
            if shipped["settings"] == browser["settings"] {
                json!(front_equal(&shipped, &browser))
            } else {
                Value::Null
            }
        }
        Err(_) => Value::Null,
    };
    let long: Vec<i64> = v["long"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_i64).collect())
        .unwrap_or_default();
    let result = json!({
        "total_s": (total * 10.0).round() / 10.0,
        "generations_s": (v["wallS"].as_f64().unwrap_or(f64::NAN) * 10.0).round() / 10.0,
        "workers": v["workers"],
        "evaluations": v["evaluations"],
        "matches_shipped": matches,
        "long_tasks": long.len(),
        "longest_task_ms": long.iter().max(),
        "profile": v["profile"],
    });
    println!("    paper-scale evolve in the browser: {result}");
    let mut result = result;
    result["front"] = browser;
    // Checkpoints written to localStorage by the main thread: [start ms, took ms, chars].
    let saves = h.js("return window.__feint.evolveSaves || [];").await?;
    let saves: Vec<(i64, i64)> = saves
        .as_array()
        .map(|a| {
            a.iter()
                .map(|s| (s[1].as_i64().unwrap_or(0), s[2].as_i64().unwrap_or(0)))
                .collect()
        })
        .unwrap_or_default();
    println!(
        "    {} checkpoints saved to localStorage (largest {} KB, slowest write {} ms); long tasks at [start ms, ms]: {}",
        saves.len(),
        saves.iter().map(|s| s.1).max().unwrap_or(0) / 1000,
        saves.iter().map(|s| s.0).max().unwrap_or(0),
        h.js("return window.__evLongAt || [];").await?
    );
    h.js("document.getElementById('evolve-panel').scrollIntoView({block: 'start'});")
        .await?;
    h.screenshot("bench-web-paper-evolve").await?;
    if let Ok(mut m) = MEASURED.lock() {
        m.evolve = Some(result);
    }
    ensure!(
        matches != Value::Bool(false),
        "the browser's paper-scale front differs from the shipped native front"
    );
    Ok(())
}

/// First visits measured: the median of each start-up step is printed.
const FIRST_LOADS: usize = 7;

const FIRST_DRAW: Test = Test {
    name: "bench_web_first_draw",
    run: |h| -> TestFuture<'_> { Box::pin(first_draw(h)) },
    timeout: Duration::from_secs(300),
};

/// The page's start-up, step by step (the `feint:*` performance marks of
/// `www/lib/marks.js`), over [`FIRST_LOADS`] first visits (the test server sends
/// `no-store`, so each fetches everything again); the first visit's resource timeline is
/// printed to show what waits for what.
async fn first_draw(h: &Harness) -> Result<()> {
    let mut runs: Vec<Value> = Vec::new();
    let mut errors: Vec<String> = Vec::new();
    for k in 0..FIRST_LOADS {
        h.goto(&h.url("")).await?;
        h.js("localStorage.clear();").await?;
        h.goto(&h.url("")).await?;
        h.wait_for(
            "document.body.dataset.ready === 'true'",
            Duration::from_secs(30),
        )
        .await?;
        let v = h
            .js("const n = performance.getEntriesByType('navigation')[0];
                 const m = {};
                 for (const e of performance.getEntriesByType('mark')) if (e.name.startsWith('feint:')) m[e.name.slice(6)] = e.startTime;
                 const res = performance.getEntriesByType('resource');
                 const scripts = res.filter((e) => /[.]js$/.test(e.name.split(/[?#]/)[0]) && e.startTime <= (m['first-frame'] || Infinity));
                 m.html = n.responseEnd;
                 m['last-script'] = Math.max(0, ...scripts.map((e) => e.responseEnd));
                 m.after_wasm = m['field-drawn'] - m['wasm-fetched'];
                 m.interactive_after_wasm = m['first-frame'] - m['wasm-fetched'];
                 const base = new URL('.', location.href).href;
                 const timeline = res.map((e) => `${e.name.replace(base, '')} ${e.startTime.toFixed(0)}-${e.responseEnd.toFixed(0)}`);
                 return { marks: m, scripts: scripts.length, timeline, dcl: n.domContentLoadedEventEnd };")
            .await?;
        if k == 0 {
            println!(
                "    first visit: marks {}, DOMContentLoaded {:.0} ms",
                v["marks"],
                v["dcl"].as_f64().unwrap_or(f64::NAN)
            );
            println!(
                "    resources (ms since navigation): {}",
                v["timeline"]
                    .as_array()
                    .map(|a| a
                        .iter()
                        .filter_map(Value::as_str)
                        .collect::<Vec<_>>()
                        .join("; "))
                    .unwrap_or_default()
            );
        }
        runs.push(v);
        for e in h.console_errors().await? {
            if !errors.contains(&e) {
                errors.push(e);
            }
        }
    }
    let mut median = serde_json::Map::new();
    let keys: Vec<String> = runs[0]["marks"]
        .as_object()
        .map(|o| o.keys().cloned().collect())
        .unwrap_or_default();
    for key in keys {
        let mut xs: Vec<f64> = runs
            .iter()
            .filter_map(|r| r["marks"][&key].as_f64())
            .collect();
        xs.sort_by(f64::total_cmp);
        if let Some(x) = xs.get(xs.len() / 2) {
            median.insert(key, json!((x * 10.0).round() / 10.0));
        }
    }
    let result = json!({
        "loads": runs.len(),
        "median_ms": median,
        "scripts": runs[0]["scripts"],
        "console_errors": errors.len(),
    });
    println!("    first draw: {result}");
    if !errors.is_empty() {
        println!("    console errors:\n      {}", errors.join("\n      "));
    }
    if let Ok(mut m) = MEASURED.lock() {
        m.first_draw = Some(result);
    }
    Ok(())
}
