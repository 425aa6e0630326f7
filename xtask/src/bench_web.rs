//! `cargo xtask bench-web [--json]`: the `feint bench` workload natively and in headless
//! Chromium in one run, their ratio, and the wall time of one paper-scale evolve run
//! (population 1000, 400 generations) in the page's worker pool.
//!
//! The browser half reuses the end-to-end harness ([`crate::e2e::run_selected`]: the
//! served dist site, chromedriver, session cleanup) with two [`Test`]s. In the page,
//! `window.feintBenchWeb` (`www/evolve/evolve.js`) runs the workload of
//! `feint::experiment::bench` in one pool worker (`www/evolve/worker.js`, `WebBench` in
//! `src/web/evolve.rs`) with the same warm-up, repeats and median as `feint bench`.
//!
//! The page's evolve engine is timed both ways in the same run:
//! `window.feintBenchEvaluate` (`www/evolve/bench.js`) evaluates 1000 seeded random
//! genomes in one worker with the lanes engine's `simd128` build (`WebEvaluator::evaluate`)
//! and one game at a time (`evaluateOneAtATime`), and checks that both give the same
//! objectives bit for bit.
//!
//! With `--json` the last line is
//! `{"native_steps_per_s": …, "browser_steps_per_s": …, "ratio": …, …}`.

use std::path::Path;
use std::process::Command;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use anyhow::{bail, ensure, Context, Result};
use serde_json::{json, Value};

use crate::e2e::{self, Harness, Test, TestFuture};
use crate::{sh, tools, wasm};

/// What the browser tests measured (a test is a plain `fn`, so results travel here).
struct Measured {
    bench: Option<Value>,
    evaluate: Option<Value>,
    evolve: Option<Value>,
}

static MEASURED: Mutex<Measured> = Mutex::new(Measured {
    bench: None,
    evaluate: None,
    evolve: None,
});

/// The workload size, shared with the browser test.
static SIZE: Mutex<(u64, u32)> = Mutex::new((2_000_000, 7));

struct Options {
    json: bool,
    steps: u64,
    repeats: u32,
    evolve: bool,
}

impl Options {
    fn parse(args: Vec<String>) -> Result<Options> {
        let mut o = Options {
            json: false,
            steps: 2_000_000,
            repeats: 7,
            evolve: true,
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
                "--no-evolve" => o.evolve = false,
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

    // Native: the release binary with the crate's own release profile (fat LTO).
    sh::run(
        sh::cargo()
            .current_dir(root)
            .args(["build", "--release", "--bin", "feint"]),
    )?;
    let feint = wasm::target_dir(root).join("release/feint");
    println!(
        "native: feint bench --json ({} steps x {} repeats)",
        o.steps, o.repeats
    );
    let out = Command::new(&feint)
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
    let native: Value = serde_json::from_str(text.lines().last().unwrap_or_default())
        .with_context(|| format!("feint bench --json printed {text:?}"))?;
    // The browser plays one game at a time, so it is compared with the native game one at
    // a time; the native optimiser's lanes rate is printed beside it.
    let native_rate = native["scalar_game_steps_per_s"]
        .as_f64()
        .context("feint bench: no scalar_game_steps_per_s")?;
    let native_lanes = native["game_steps_per_s"].as_f64().unwrap_or(f64::NAN);

    if let Ok(mut s) = SIZE.lock() {
        *s = (o.steps, o.repeats);
    }
    let mut tests: Vec<&Test> = vec![&BROWSER_BENCH, &BROWSER_EVALUATE];
    if o.evolve {
        tests.push(&PAPER_EVOLVE);
    }
    e2e::run_selected(root, &tests)?;
    let m = MEASURED
        .lock()
        .map_err(|_| anyhow::anyhow!("a browser test panicked"))?;
    let bench = m
        .bench
        .clone()
        .context("the browser bench reported nothing")?;
    let browser_rate = bench["game_steps_per_s"]
        .as_f64()
        .context("the browser bench: no game_steps_per_s")?;
    let ratio = browser_rate / native_rate;
    let evolve = m.evolve.clone().unwrap_or(Value::Null);
    let evaluate = m
        .evaluate
        .clone()
        .context("the browser evaluation bench reported nothing")?;
    let (lanes_s, one_s) = (
        evaluate["lanes_s"].as_f64().unwrap_or(f64::NAN),
        evaluate["one_at_a_time_s"].as_f64().unwrap_or(f64::NAN),
    );
    let speedup = one_s / lanes_s;

    println!();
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
        if bench["workload"] == native["workload"] {
            "identical"
        } else {
            "DIFFERENT"
        }
    );
    println!("browser / native         {ratio:.3}");
    println!(
        "wasm                     page {} B ({} B gzipped), lab {} B ({} B gzipped)",
        page.0,
        page.1.unwrap_or(0),
        lab.0,
        lab.1.unwrap_or(0)
    );
    println!(
        "page evolve engine       {} genomes in one worker: lanes (simd128) {:.3} s, one game at a time {:.3} s: {speedup:.2}x (median of {}); objectives identical: {}",
        evaluate["genomes"], lanes_s, one_s, evaluate["repeats"], evaluate["identical"]
    );
    if o.evolve {
        println!(
            "paper-scale evolve       {:.1} s in the browser from Start to the front ({:.1} s of generations) on {} workers; {} games; front identical to the shipped native run: {}",
            evolve["total_s"].as_f64().unwrap_or(f64::NAN),
            evolve["generations_s"].as_f64().unwrap_or(f64::NAN),
            evolve["workers"],
            evolve["evaluations"],
            evolve["matches_native"]
        );
        println!(
            "                         main-thread long tasks meanwhile: {} (longest {} ms)",
            evolve["long_tasks"], evolve["longest_task_ms"]
        );
    }
    if o.json {
        println!(
            "{{\"native_steps_per_s\": {native_rate}, \"native_lanes_steps_per_s\": {native_lanes}, \"browser_steps_per_s\": {browser_rate}, \"ratio\": {ratio}, \"paper_evolve_browser_s\": {}, \"paper_evolve_generations_s\": {}, \"paper_evolve_workers\": {}, \"paper_front_matches_native\": {}, \"wasm_page_gz_bytes\": {}, \"wasm_lab_gz_bytes\": {}, \"evaluate_lanes_s\": {lanes_s}, \"evaluate_one_at_a_time_s\": {one_s}, \"evaluate_speedup\": {speedup}, \"evaluate_identical\": {}}}",
            evolve["total_s"],
            evolve["generations_s"],
            evolve["workers"],
            evolve["matches_native"],
            page.1.map_or(Value::Null, Value::from),
            lab.1.map_or(Value::Null, Value::from),
            evaluate["identical"],
        );
    }
    if evaluate["identical"] != Value::Bool(true) {
        bail!("the page's lanes and one-game-at-a-time evaluation gave different objectives");
    }
    if bench["workload"] != native["workload"] {
        bail!(
            "the browser ran another workload: {} (native: {})",
            bench["workload"],
            native["workload"]
        );
    }
    Ok(())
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
                      ms: Number(d.doneMs) - Number(d.startedMs) };",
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
    let mut browser: Value =
        serde_json::from_str(json.as_str().unwrap_or_default()).context("the exported front")?;
    let root = crate::repo_root()?;
    let shipped_path = root.join("www/policies/fronts/front-equal-g1-i1.json");
    let matches = match std::fs::read_to_string(&shipped_path) {
        Ok(text) => {
            let mut shipped: Value = serde_json::from_str(&text)?;
            let same_settings = shipped["settings"] == browser["settings"];
            if let (Some(a), Some(b)) = (shipped.as_object_mut(), browser.as_object_mut()) {
                a.remove("wall_s");
                b.remove("wall_s");
            }
            if same_settings {
                Value::Bool(shipped == browser)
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
        "matches_native": matches,
        "long_tasks": long.len(),
        "longest_task_ms": long.iter().max(),
    });
    println!("    paper-scale evolve in the browser: {result}");
    // Checkpoints written to localStorage by the main thread: [start ms, took ms, chars].
    let saves = h.js("return window.__evSaves || [];").await?;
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
