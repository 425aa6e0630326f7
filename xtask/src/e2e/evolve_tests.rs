//! End-to-end tests of the evolve and train panels, registered in the `tests!`
//! table at the end and run after the playground's tests.
//!
//! The page's side of the contract (kept in sync with `www/lab/evolve.js` and
//! `www/lab/train.js`, which comment the same names): `#evolve-panel`'s dataset has
//! `status` (`idle`, `running`, `paused`, `done`, ...), `generation`, `evaluations`,
//! `frontSize`, `savedGeneration`, `chartFrames`, `watchCount`; `#ev-front`'s dataset
//! `points` holds the clickable front points `[x, y, member]` in CSS pixels; `#ev-json` is
//! the front JSON that Export fills and Import reads; `#ev-error` shows import errors.
//! `#train-panel`'s dataset has `status`, `epoch`, `captureError`, `captureTests`,
//! `heatFrames`; `#tr-json` holds the trained `feint-llp` file.
//!
//! Fronts made in the browser are compared with `feint evolve` run natively with the same
//! settings (everything but `wall_s` must be equal), with 1, 2 and 3 workers.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use anyhow::{bail, ensure, Context, Result};
use fantoccini::actions::{InputSource, MouseActions, PointerAction, MOUSE_BUTTON_LEFT};
use serde_json::{json, Value};

use super::{Harness, Test, TestFuture, NO_POLICIES_SUBPATH};
use crate::sh;

const LOAD: Duration = Duration::from_secs(30);
const RUN: Duration = Duration::from_secs(240);

/// The settings of one evolve run, as the form takes them.
#[derive(Clone, Copy, Debug)]
struct Run {
    speeds: &'static str,
    goal: u8,
    input: u8,
    pop: u32,
    gens: u32,
    seed: u64,
    workers: u32,
}

const SMALL: Run = Run {
    speeds: "equal",
    goal: 1,
    input: 1,
    pop: 40,
    gens: 20,
    seed: 3,
    workers: 2,
};

/// Long enough to pause, reload and resume in the middle.
const LONGER: Run = Run {
    speeds: "superior-invader",
    goal: 3,
    input: 2,
    pop: 60,
    gens: 90,
    seed: 11,
    workers: 2,
};

/// The page with the playground in the sandbox's default view (a link without `learn=`:
/// watching the faster invader), whose game a rule base imported here restarts.
async fn open(h: &Harness) -> Result<()> {
    // From a blank page, so that opening the same link again reloads the page.
    h.goto("about:blank").await?;
    h.goto(&h.url("#v=1")).await?;
    h.wait_for("document.body.dataset.ready === 'true'", LOAD)
        .await?;
    // The playground's watch panel (www/play/) starts too: its first game is computed
    // on load, which is not evolving.
    h.wait_for(
        "(() => { const p = document.getElementById('play-panel'); return !p || p.dataset.ready === 'true'; })()",
        LOAD,
    )
    .await?;
    // The lab panels load when scrolled near (www/main.js).
    h.scroll_to("#evolve-panel", "start").await?;
    h.wait_for(
        "(() => { const p = document.querySelector('#evolve-panel'); return p && p.dataset.status && p.dataset.status !== 'starting'; })()",
        LOAD,
    )
    .await
}

async fn panel_number(h: &Harness, key: &str) -> Result<f64> {
    let v = h
        .js(&format!(
            "return Number(document.querySelector('#evolve-panel').dataset[{}] || 'NaN');",
            json!(key)
        ))
        .await?;
    Ok(v.as_f64().unwrap_or(f64::NAN))
}

/// Fill the evolve form and press Start.
async fn start_run(h: &Harness, r: Run) -> Result<()> {
    h.js(&format!(
        "const set = (id, v) => {{ const e = document.getElementById(id); e.value = v; e.dispatchEvent(new Event('change')); }};
         set('ev-speeds', {}); set('ev-goal', '{}'); set('ev-input', '{}'); set('ev-pop', '{}');
         set('ev-gens', '{}'); set('ev-crossover', '0.8'); set('ev-mutation', '0.2'); set('ev-seed', '{}');
         set('ev-workers', '{}');
         document.getElementById('ev-start').scrollIntoView({{block: 'center'}});",
        json!(r.speeds),
        r.goal,
        r.input,
        r.pop,
        r.gens,
        r.seed,
        r.workers
    ))
    .await?;
    h.click("#ev-start").await?;
    h.wait_for(
        "['running', 'done'].includes(document.querySelector('#evolve-panel').dataset.status)",
        LOAD,
    )
    .await
}

async fn wait_done(h: &Harness) -> Result<()> {
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'done'",
        RUN,
    )
    .await
}

/// Press Export and return the front JSON it wrote into `#ev-json`.
async fn export(h: &Harness) -> Result<String> {
    h.js("document.querySelector('#evolve-panel details.ev-io').open = true; document.getElementById('ev-json').value = '';")
        .await?;
    h.click("#ev-export").await?;
    h.wait_for("document.getElementById('ev-json').value.length > 0", LOAD)
        .await?;
    let v = h
        .js("return document.getElementById('ev-json').value;")
        .await?;
    Ok(v.as_str().unwrap_or_default().to_string())
}

/// A front file without its wall time (the one field that differs between runs).
fn comparable(text: &str) -> Result<Value> {
    let mut v: Value = serde_json::from_str(text).context("the front is not JSON")?;
    let obj = v
        .as_object_mut()
        .context("the front is not a JSON object")?;
    ensure!(
        obj.remove("wall_s").is_some(),
        "the front has no wall_s: {}",
        &text[..text.len().min(200)]
    );
    Ok(v)
}

/// Native fronts already computed in this process, by settings.
static NATIVE: Mutex<Option<HashMap<String, Value>>> = Mutex::new(None);

/// `feint evolve` with the same settings, natively (the release build the native test
/// stage makes, so that `cargo xtask test` does not build it again).
fn native_front(r: Run) -> Result<Value> {
    let key = format!("{r:?}");
    if let Some(v) = NATIVE
        .lock()
        .ok()
        .and_then(|m| m.as_ref().and_then(|m| m.get(&key).cloned()))
    {
        return Ok(v);
    }
    let root = crate::repo_root()?;
    let out: PathBuf = crate::wasm::target_dir(&root).join("e2e").join(format!(
        "native-front-{}-g{}-i{}-p{}-g{}-s{}.json",
        r.speeds, r.goal, r.input, r.pop, r.gens, r.seed
    ));
    let t = Instant::now();
    let mut c = sh::cargo();
    c.current_dir(&root)
        .args([
            "run",
            "--release",
            "--quiet",
            "--bin",
            "feint",
            "--",
            "evolve",
        ])
        .args(["--speeds", r.speeds, "--goal", &r.goal.to_string()])
        .args(["--input", &r.input.to_string(), "--pop", &r.pop.to_string()])
        .args(["--gens", &r.gens.to_string(), "--seed", &r.seed.to_string()])
        .args([
            "--crossover",
            "0.8",
            "--mutation",
            "0.2",
            "--no-checkpoint",
            "--quiet",
        ])
        .arg("--out")
        .arg(&out);
    sh::run(&mut c)?;
    let text =
        std::fs::read_to_string(&out).with_context(|| format!("reading {}", out.display()))?;
    println!(
        "    native feint evolve {key}: {:.1} s",
        t.elapsed().as_secs_f64()
    );
    let v = comparable(&text)?;
    if let Ok(mut m) = NATIVE.lock() {
        m.get_or_insert_with(HashMap::new).insert(key, v.clone());
    }
    Ok(v)
}

fn ensure_same_front(browser: &str, native: &Value, what: &str) -> Result<()> {
    let b = comparable(browser)?;
    if &b != native {
        let short = |v: &Value| {
            json!({
                "members": v["members"].as_array().map(|m| m.len()),
                "objectives": v["members"].as_array().map(|m| m.iter().map(|x| x["objectives"].clone()).collect::<Vec<_>>()),
                "last_hv": v["hypervolume"].as_array().and_then(|h| h.last().cloned()),
                "evaluations": v["evaluations"].clone(),
                "settings": v["settings"].clone(),
            })
        };
        bail!(
            "{what}: the browser's front differs from the native one\n  browser {}\n  native  {}",
            short(&b),
            short(native)
        );
    }
    Ok(())
}

/// Record long tasks and animation frames on the main thread from now on.
const OBSERVE: &str = r#"
window.__evLong = [];
window.__evRaf = 0;
new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__evLong.push(Math.round(e.duration)); })
  .observe({ type: 'longtask', buffered: false });
// Long animation frames name the scripts that made them long (for the failure message).
window.__evLoaf = [];
if (PerformanceObserver.supportedEntryTypes.includes('long-animation-frame')) {
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) {
      window.__evLoaf.push({ ms: Math.round(e.duration), blocking: Math.round(e.blockingDuration),
        scripts: e.scripts.map((s) => ({ what: `${s.invoker} ${s.sourceURL.split('/').slice(-2).join('/')}:${s.sourceCharPosition}`, ms: Math.round(s.duration) })) });
    }
  }).observe({ type: 'long-animation-frame', buffered: false });
}
const tick = () => { window.__evRaf++; requestAnimationFrame(tick); };
requestAnimationFrame(tick);
return PerformanceObserver.supportedEntryTypes.includes('longtask');
"#;

/// The 1-minute load average of this machine (0 where there is no /proc/loadavg).
fn load_average() -> f64 {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|t| t.split_whitespace().next().and_then(|v| v.parse().ok()))
        .unwrap_or(0.0)
}

/// No main-thread task over 50 ms while evolving. On a machine that was already busy
/// before the run (other builds or browsers: load above 3/4 of the cores), a task can be
/// stretched by the scheduler whatever it does; then only tasks of the evolve scripts
/// (named by the long-animation-frame entries) or over 150 ms fail, and the others are
/// reported.
fn check_long_tasks(long: &[i64], loaf: &Value, load_before: f64) -> Result<()> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
    let ours: Vec<String> = loaf
        .as_array()
        .into_iter()
        .flatten()
        .flat_map(|f| f["scripts"].as_array().cloned().unwrap_or_default())
        .filter(|sc| {
            sc["ms"].as_i64().unwrap_or(0) > 50
                && sc["what"].as_str().is_some_and(|w| w.contains("lab/"))
        })
        .map(|sc| sc.to_string())
        .collect();
    ensure!(
        ours.is_empty(),
        "scripts of www/lab ran over 50 ms on the main thread: {ours:?}"
    );
    if long.is_empty() {
        return Ok(());
    }
    let busy = load_before > 0.75 * cores;
    ensure!(
        busy && long.iter().all(|&ms| ms <= 150),
        "main-thread tasks over 50 ms while evolving: {long:?} ms (load {load_before:.1} on {cores} cores before the run); long frames: {loaf}"
    );
    println!(
        "    note: {} main-thread tasks of {long:?} ms, none from www/lab; the machine was busy before the run (load {load_before:.1} on {cores} cores)",
        long.len()
    );
    Ok(())
}

/// A small run completes, shows a front and its hypervolume, keeps the main thread free
/// (no long task, the canvas animates), and gives the native front.
async fn evolve_small_run(h: &Harness) -> Result<()> {
    open(h).await?;
    // Let the page's start-up tasks (wasm compilation, the first watched game) pass.
    tokio::time::sleep(Duration::from_millis(1000)).await;
    let supported = h.js(OBSERVE).await?;
    ensure!(
        supported.as_bool() == Some(true),
        "this Chromium has no longtask entries"
    );
    let frames0 = panel_number(h, "chartFrames").await?;
    let load = load_average();
    let t = Instant::now();
    start_run(h, SMALL).await?;
    h.wait_for(
        "Number(document.querySelector('#evolve-panel').dataset.generation) >= 3",
        RUN,
    )
    .await?;
    h.scroll_to("#ev-front", "center").await?;
    h.screenshot("evolve-running").await?;
    wait_done(h).await?;
    let secs = t.elapsed().as_secs_f64();
    let v = h
        .js("return { long: window.__evLong, raf: window.__evRaf, loaf: window.__evLoaf };")
        .await?;
    let long: Vec<i64> = v["long"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_i64).collect())
        .unwrap_or_default();
    let raf = v["raf"].as_f64().unwrap_or(0.0);
    println!(
        "    {} generations of {} in {secs:.1} s; {raf} animation frames; long tasks {long:?}",
        SMALL.gens, SMALL.pop
    );
    check_long_tasks(&long, &v["loaf"], load)?;
    ensure!(
        raf >= 10.0 * secs.min(10.0),
        "the page animated only {raf} frames in {secs:.1} s"
    );
    let frames = panel_number(h, "chartFrames").await?;
    ensure!(
        frames >= frames0 + 3.0,
        "the front chart was redrawn only {} times",
        frames - frames0
    );
    ensure!(panel_number(h, "frontSize").await? >= 1.0, "no front shown");
    let status_text = h.text("#ev-status").await?;
    ensure!(
        status_text.contains("Done") && status_text.contains("generation 20 of 20"),
        "#ev-status says {status_text:?}"
    );
    h.screenshot("evolve-done").await?;
    let browser = export(h).await?;
    ensure_same_front(&browser, &native_front(SMALL)?, "2 workers")?;
    h.assert_no_console_errors().await
}

/// A medium run keeps the main thread free (no task over 50 ms, the page animates), and
/// growing the pool from 1 to 2 workers in the middle changes nothing in the front.
async fn evolve_main_thread_free(h: &Harness) -> Result<()> {
    const MEDIUM: Run = Run {
        speeds: "equal",
        goal: 1,
        input: 3,
        pop: 300,
        gens: 30,
        seed: 7,
        workers: 1,
    };
    open(h).await?;
    tokio::time::sleep(Duration::from_millis(1000)).await;
    h.js(OBSERVE).await?;
    let load = load_average();
    let t = Instant::now();
    start_run(h, MEDIUM).await?;
    h.wait_for(
        "Number(document.querySelector('#evolve-panel').dataset.generation) >= 8",
        RUN,
    )
    .await?;
    h.js("const e = document.getElementById('ev-workers'); e.value = '2'; e.dispatchEvent(new Event('change'));")
        .await?;
    wait_done(h).await?;
    let secs = t.elapsed().as_secs_f64();
    let v = h
        .js("return { long: window.__evLong, raf: window.__evRaf, loaf: window.__evLoaf, slow: window.__feint.evolveSlowest, workers: document.querySelector('#evolve-panel').dataset.workers };")
        .await?;
    let long: Vec<i64> = v["long"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_i64).collect())
        .unwrap_or_default();
    let raf = v["raf"].as_f64().unwrap_or(0.0);
    println!(
        "    {} x {} in {secs:.1} s; {raf} animation frames; long tasks {long:?}; workers at the end {}; slowest message handling (ms) {}",
        MEDIUM.pop, MEDIUM.gens, v["workers"], v["slow"]
    );
    check_long_tasks(&long, &v["loaf"], load)?;
    ensure!(
        raf >= 20.0 * secs,
        "the page animated only {raf} frames in {secs:.1} s"
    );
    ensure!(
        v["workers"] == "2",
        "the pool did not grow to 2 workers: {}",
        v["workers"]
    );
    let browser = export(h).await?;
    ensure_same_front(&browser, &native_front(MEDIUM)?, "1 then 2 workers")?;
    h.assert_no_console_errors().await
}

/// The front does not depend on the number of workers.
async fn evolve_workers_1_and_3(h: &Harness) -> Result<()> {
    open(h).await?;
    let native = native_front(SMALL)?;
    for workers in [1, 3] {
        start_run(h, Run { workers, ..SMALL }).await?;
        wait_done(h).await?;
        let w = panel_number(h, "workers").await?;
        ensure!(
            w == workers as f64,
            "the pool has {w} workers, asked for {workers}"
        );
        let browser = export(h).await?;
        ensure_same_front(&browser, &native, &format!("{workers} workers"))?;
    }
    h.assert_no_console_errors().await
}

/// Pause stops evaluation; resume continues to the front of an uninterrupted run.
async fn evolve_pause_resume(h: &Harness) -> Result<()> {
    open(h).await?;
    start_run(h, LONGER).await?;
    h.wait_for(
        "Number(document.querySelector('#evolve-panel').dataset.generation) >= 4",
        RUN,
    )
    .await?;
    h.click("#ev-pause").await?;
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'paused'",
        LOAD,
    )
    .await?;
    let (e0, g0) = (
        panel_number(h, "evaluations").await?,
        panel_number(h, "generation").await?,
    );
    ensure!(
        g0 < LONGER.gens as f64,
        "the run ended before it could be paused"
    );
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let (e1, g1) = (
        panel_number(h, "evaluations").await?,
        panel_number(h, "generation").await?,
    );
    ensure!(
        e0 == e1 && g0 == g1,
        "evaluation went on while paused: {e0} -> {e1} games, generation {g0} -> {g1}"
    );
    h.screenshot("evolve-paused").await?;
    h.click("#ev-resume").await?;
    h.wait_for(
        &format!("Number(document.querySelector('#evolve-panel').dataset.evaluations) > {e1}"),
        LOAD,
    )
    .await?;
    wait_done(h).await?;
    let browser = export(h).await?;
    ensure_same_front(&browser, &native_front(LONGER)?, "paused and resumed")?;
    h.assert_no_console_errors().await
}

/// A reload in the middle of a run offers to resume it, and the resumed run ends with the
/// front of an uninterrupted one.
async fn evolve_reload_resumes(h: &Harness) -> Result<()> {
    open(h).await?;
    h.js("localStorage.clear();").await?;
    start_run(h, LONGER).await?;
    h.wait_for(
        "Number(document.querySelector('#evolve-panel').dataset.savedGeneration) >= 5",
        RUN,
    )
    .await?;
    let saved = panel_number(h, "savedGeneration").await?;
    ensure!(
        saved < LONGER.gens as f64,
        "the run ended before the reload"
    );
    open(h).await?;
    h.wait_for("!document.getElementById('ev-resume-offer').hidden", LOAD)
        .await?;
    let offer = h.text("#ev-resume-text").await?;
    ensure!(
        offer.contains("generation") && offer.contains("seed 11"),
        "the resume offer says {offer:?}"
    );
    h.scroll_to("#ev-resume-offer", "center").await?;
    h.screenshot("evolve-resume-offer").await?;
    h.click("#ev-resume-saved").await?;
    h.wait_for(
        "['running', 'done'].includes(document.querySelector('#evolve-panel').dataset.status)",
        LOAD,
    )
    .await?;
    let g = panel_number(h, "generation").await?;
    ensure!(g >= saved, "resumed at generation {g}, saved at {saved}");
    wait_done(h).await?;
    let browser = export(h).await?;
    ensure_same_front(&browser, &native_front(LONGER)?, "reloaded and resumed")?;
    h.assert_no_console_errors().await
}

/// Export then import gives the same front; a bad file shows the core's message.
async fn evolve_export_import(h: &Harness) -> Result<()> {
    open(h).await?;
    start_run(h, SMALL).await?;
    wait_done(h).await?;
    let first = export(h).await?;
    // A broken file: the core's parser says what is wrong, on the page, and nothing breaks.
    h.js("document.getElementById('ev-json').value = '{\"format\": \"feint-front\", \"version\": 1, \"members\": []}';")
        .await?;
    h.click("#ev-import-text").await?;
    h.wait_for("!document.getElementById('ev-error').hidden", LOAD)
        .await?;
    let msg = h.text("#ev-error").await?;
    ensure!(
        msg.contains("Import failed") && msg.contains("front file"),
        "the import error says {msg:?}"
    );
    h.scroll_to("#ev-error", "center").await?;
    h.screenshot("evolve-import-error").await?;
    // Another run replaces the front on screen; importing the first brings it back.
    start_run(h, Run { seed: 4, ..SMALL }).await?;
    wait_done(h).await?;
    let other = export(h).await?;
    ensure!(other != first, "two seeds gave the same front file");
    h.js(&format!(
        "document.getElementById('ev-json').value = {};",
        json!(first)
    ))
    .await?;
    h.click("#ev-import-text").await?;
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'imported'",
        LOAD,
    )
    .await?;
    ensure!(
        h.js("return document.getElementById('ev-error').hidden;")
            .await?
            .as_bool()
            == Some(true),
        "an error is shown after a good import"
    );
    let again = export(h).await?;
    ensure!(
        again == first,
        "export after import differs from the file imported"
    );
    let seed = h
        .js("return document.getElementById('ev-seed').value;")
        .await?;
    ensure!(
        seed.as_str() == Some("3"),
        "the form does not show the imported run's seed: {seed}"
    );
    h.assert_no_console_errors().await
}

/// Clicking a point of the front dispatches `feint:watch` with that member.
async fn evolve_click_watches(h: &Harness) -> Result<()> {
    open(h).await?;
    // The shipped paper-budget front of this case, through the import path.
    h.js(
        "fetch('www/policies/fronts/front-equal-g1-i2.json').then(r => r.text()).then(t => {
           document.querySelector('#evolve-panel details.ev-io').open = true;
           document.getElementById('ev-json').value = t;
           document.getElementById('ev-import-text').click();
         });
         window.__watch = [];
         window.addEventListener('feint:watch', (e) => window.__watch.push(e.detail));",
    )
    .await?;
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'imported'",
        LOAD,
    )
    .await?;
    h.scroll_to("#ev-front", "center").await?;
    h.wait_for(
        "JSON.parse(document.getElementById('ev-front').dataset.points || '[]').length > 0",
        LOAD,
    )
    .await?;
    let p = h
        .js(
            "const c = document.getElementById('ev-front'); const r = c.getBoundingClientRect();
             const pts = JSON.parse(c.dataset.points);
             const p = pts[pts.length - 1];
             return { x: r.left + p[0], y: r.top + p[1], member: p[2], members: document.getElementById('ev-member').options.length };",
        )
        .await?;
    let (x, y) = (
        p["x"].as_f64().unwrap_or(0.0),
        p["y"].as_f64().unwrap_or(0.0),
    );
    let member = p["member"].as_u64().unwrap_or(0);
    let mouse = MouseActions::new("mouse".into())
        .then(PointerAction::MoveTo {
            duration: None,
            x: x.round(),
            y: y.round(),
        })
        .then(PointerAction::Down {
            button: MOUSE_BUTTON_LEFT,
        })
        .then(PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        });
    h.client
        .perform_actions(mouse)
        .await
        .context("clicking the front point")?;
    h.wait_for("window.__watch.length === 1", LOAD).await?;
    let d = h.js("return window.__watch[0];").await?;
    let front: Value = serde_json::from_str(
        &std::fs::read_to_string(
            crate::repo_root()?.join("www/policies/fronts/front-equal-g1-i2.json"),
        )
        .context("reading the shipped front")?,
    )?;
    let want = &front["members"][member as usize];
    ensure!(
        d["speeds"] == "equal" && d["goal"] == 1 && d["input"] == 2,
        "feint:watch names the wrong case: {d}"
    );
    let nums = |v: &Value| -> Vec<f64> {
        v.as_array()
            .map(|a| a.iter().filter_map(Value::as_f64).collect())
            .unwrap_or_default()
    };
    ensure!(
        d["genes"] == want["genes"] && nums(&d["objectives"]) == nums(&want["objectives"]),
        "feint:watch carries member {member}'s genes and objectives? got {}",
        d["objectives"]
    );
    ensure!(
        d["label"].as_str().is_some_and(|l| !l.is_empty()),
        "feint:watch has no label: {d}"
    );
    h.screenshot("evolve-front-clicked").await?;
    // The playground's watch mode (#play-panel, www/play/play.js) replays that member.
    let has_watch = h
        .js("return !!document.getElementById('play-panel');")
        .await?
        .as_bool()
        == Some(true);
    if has_watch {
        h.wait_for(
            "(() => { const d = document.getElementById('play-panel').dataset;
                      return d.mode === 'watch' && d.speeds === 'equal' && d.goal === '1' && d.input === '2' && Number(d.steps) > 1; })()",
            LOAD,
        )
        .await?;
        let info = h.text("#pl-info").await?;
        let m = nums(&want["objectives"]).first().copied().unwrap_or(-1.0);
        ensure!(
            info.contains(&format!("m = {m} goal changes")),
            "the watch mode does not replay member {member} (m = {m}): {info:?}"
        );
        h.screenshot("evolve-front-watched").await?;
    } else {
        println!("    (no watch mode on this page: only the event was checked)");
    }
    // The keyboard way: the member list and its Watch button.
    h.click("#ev-watch").await?;
    h.wait_for("window.__watch.length === 2", LOAD).await?;
    h.assert_no_console_errors().await
}

/// A short training run completes, shows its capture error and heat map, equals
/// `feint train-llp`, and its rule base becomes the evolve panel's LLP.
async fn train_short_run(h: &Harness) -> Result<()> {
    open(h).await?;
    h.js(
        "const set = (id, v) => { const e = document.getElementById(id); e.value = v; };
         set('tr-speeds', 'superior-defender'); set('tr-epochs', '2000'); set('tr-seed', '5');
         set('tr-every', '500');
         window.__llp = [];
         window.addEventListener('feint:llp', (e) => window.__llp.push(e.detail));
         document.getElementById('tr-start').scrollIntoView({block: 'center'});",
    )
    .await?;
    h.click("#tr-start").await?;
    h.wait_for(
        "document.querySelector('#train-panel').dataset.status === 'done'",
        RUN,
    )
    .await?;
    let v = h
        .js("const d = document.querySelector('#train-panel').dataset; return [d.captureError, d.captureTests, d.epoch];")
        .await?;
    ensure!(
        v[1] == "4" && v[2] == "2000",
        "after 2000 epochs with a test every 500: {v}"
    );
    let err = v[0].as_str().unwrap_or_default();
    ensure!(
        err == "none" || err.parse::<f64>().is_ok_and(|e| e.is_finite() && e >= 0.0),
        "captureError is {err:?}"
    );
    let text = h.text("#tr-capture").await?;
    ensure!(
        text.contains("Capture error") && text.contains("epoch 2000"),
        "#tr-capture says {text:?}"
    );
    println!("    {text}");
    // The heat map is drawn (not just the empty message): many coloured pixels.
    h.wait_for(
        "(() => { const c = document.getElementById('tr-heat'); const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
                  let n = 0; for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - d[i + 2]) > 40) n++; return n > 500; })()",
        LOAD,
    )
    .await?;
    h.scroll_to("#tr-heat", "center").await?;
    h.screenshot("train-done").await?;
    let json = h
        .js("return document.getElementById('tr-json').value;")
        .await?;
    let json = json.as_str().unwrap_or_default().to_string();
    // The same file natively.
    let root = crate::repo_root()?;
    let out = crate::wasm::target_dir(&root).join("e2e/native-llp.json");
    let mut c = sh::cargo();
    c.current_dir(&root)
        .args([
            "run",
            "--release",
            "--quiet",
            "--bin",
            "feint",
            "--",
            "train-llp",
        ])
        .args([
            "--speeds",
            "superior-defender",
            "--epochs",
            "2000",
            "--seed",
            "5",
            "--quiet",
        ])
        .arg("--out")
        .arg(&out);
    sh::run(&mut c)?;
    let native: Value = serde_json::from_str(&std::fs::read_to_string(&out)?)?;
    let browser: Value = serde_json::from_str(&json).context("#tr-json is not JSON")?;
    ensure!(
        browser == native,
        "the browser's rule base differs from feint train-llp's (format {}, epochs {})",
        browser["format"],
        browser["epochs"]
    );
    h.click("#tr-use").await?;
    h.wait_for("window.__llp.length === 1", LOAD).await?;
    let sel = h
        .js("return [document.getElementById('ev-llp').value, document.getElementById('ev-speeds').value];")
        .await?;
    ensure!(
        sel[0] == "trained" && sel[1] == "superior-defender",
        "the evolve panel did not take the trained rule base: {sel}"
    );
    // A short run on it works.
    h.js(
        "const set = (id, v) => { const e = document.getElementById(id); e.value = v; };
          set('ev-pop', '20'); set('ev-gens', '3');",
    )
    .await?;
    h.click("#ev-start").await?;
    wait_done(h).await?;
    let front: Value = serde_json::from_str(&export(h).await?)?;
    let llp = front["settings"]["llp"].as_str().unwrap_or_default();
    ensure!(
        llp.contains("seed 5 epochs 2000"),
        "the run did not use the trained LLP: {llp:?}"
    );
    h.assert_no_console_errors().await
}

/// Both panels fit a phone screen without horizontal scrolling, and a wide one.
async fn evolve_layouts(h: &Harness) -> Result<()> {
    for (w, hgt, name) in [(390, 844, "narrow"), (1280, 860, "wide")] {
        h.set_viewport(w, hgt).await?;
        open(h).await?;
        start_run(h, Run { gens: 8, ..SMALL }).await?;
        wait_done(h).await?;
        let v = h
            .js("return [document.documentElement.scrollWidth, window.innerWidth];")
            .await?;
        let (scroll, inner) = (
            v[0].as_f64().unwrap_or(f64::MAX),
            v[1].as_f64().unwrap_or(0.0),
        );
        ensure!(
            scroll <= inner,
            "horizontal scrolling at {w} px: scrollWidth {scroll} > innerWidth {inner}"
        );
        for id in ["evolve-panel", "train-panel"] {
            h.js(&format!(
                "document.getElementById({}).scrollIntoView({{block: 'start'}});",
                json!(id)
            ))
            .await?;
            h.screenshot(&format!("{id}-{name}")).await?;
        }
    }
    h.assert_no_console_errors().await
}

/// A run that cannot start (the site has no shipped LLPs) says why on the panel.
async fn evolve_error_is_visible(h: &Harness) -> Result<()> {
    h.goto(&h.url_at(NO_POLICIES_SUBPATH)).await?;
    h.scroll_to("#evolve-panel", "start").await?;
    h.wait_for_allowing_errors(
        "(() => { const p = document.querySelector('#evolve-panel'); return p && p.dataset.status === 'idle'; })()",
        LOAD,
    )
    .await?;
    h.scroll_to("#ev-start", "center").await?;
    h.click("#ev-start").await?;
    h.wait_for_allowing_errors("!document.getElementById('ev-error').hidden", LOAD)
        .await?;
    let msg = h.text("#ev-error").await?;
    ensure!(
        msg.contains("Cannot start") && msg.contains("llp-equal.json") && msg.contains("404"),
        "the error box says {msg:?}"
    );
    let st = h
        .js("return document.querySelector('#evolve-panel').dataset.status;")
        .await?;
    ensure!(st == "idle", "after the failed start the panel is {st}");
    h.screenshot("evolve-start-error").await?;
    Ok(())
}

/// Importing a rule base in the Train panel: a truncated file is refused with the core's
/// message and changes nothing; the whole file is checked, offered to Play and Evolve,
/// and the watch panel's cars then use it (and say so).
async fn train_import_rule_base(h: &Harness) -> Result<()> {
    open(h).await?;
    h.js("document.getElementById('tr-io').open = true;
         document.getElementById('tr-io').scrollIntoView({block: 'center'});
         window.__llp = [];
         window.addEventListener('feint:llp', (e) => window.__llp.push(e.detail.speeds));")
        .await?;
    h.js(
        "fetch('www/policies/llp-superior-invader.json').then((r) => r.text()).then((t) => {
             window.__llpText = t;
             document.getElementById('tr-json').value = t.slice(0, Math.floor(t.length / 2));
         });",
    )
    .await?;
    h.wait_for("typeof window.__llpText === 'string'", LOAD)
        .await?;
    let len = h.js("return window.__llpText.length;").await?;
    ensure!(
        len.as_u64().unwrap_or(0) > 1000,
        "the shipped LLP file is {len} characters"
    );
    h.click("#tr-import-text").await?;
    h.wait_for(
        "!!document.querySelector('#train-panel').dataset.importError",
        LOAD,
    )
    .await?;
    let (error, events) = {
        let v = h
            .js("const e = document.getElementById('tr-import-error'); return [e.hidden ? '' : e.textContent, window.__llp.length];")
            .await?;
        (v[0].as_str().unwrap_or_default().to_string(), v[1].clone())
    };
    ensure!(
        error.starts_with("Not imported") && error.len() > 40,
        "a truncated rule base gave no clear visible error: {error:?}"
    );
    ensure!(events == 0, "a refused file was offered to Play and Evolve");
    println!("    truncated file: {error}");
    h.scroll_to("#tr-import-error", "center").await?;
    h.screenshot("train-import-refused").await?;
    h.js("document.getElementById('tr-json').value = window.__llpText;")
        .await?;
    h.click("#tr-import-text").await?;
    h.wait_for(
        "document.querySelector('#train-panel').dataset.imported === 'superior-invader' && document.getElementById('tr-import-error').hidden && !document.getElementById('tr-import-status').hidden",
        LOAD,
    )
    .await?;
    // The watch panel (superior-invader by default) restarts with the imported LLPs.
    h.wait_for(
        "(() => { const p = document.getElementById('play-panel'); return !p || (p.dataset.llp === 'custom' && document.getElementById('pl-info').textContent.includes('imported')); })()",
        LOAD,
    )
    .await?;
    let status = h.text("#tr-status").await?;
    println!("    {status}");
    h.assert_no_console_errors().await
}

/// The form's bounds and the "Paper budget" button come from the core (`runRules`): a
/// population below the core's lower bound is refused with its bounds, and the button
/// fills in the paper's preset.
async fn evolve_rules_from_the_core(h: &Harness) -> Result<()> {
    open(h).await?;
    h.js("document.getElementById('ev-pop').value = '3';
         document.getElementById('ev-start').scrollIntoView({block: 'center'});")
        .await?;
    h.click("#ev-start").await?;
    h.wait_for("!document.getElementById('ev-error').hidden", LOAD)
        .await?;
    let msg = h.text("#ev-error").await?;
    ensure!(
        msg.contains("Population must be a whole number from 4 to 20000"),
        "the error box says {msg:?}"
    );
    h.click("#ev-paper").await?;
    h.wait_for("document.getElementById('ev-pop').value === '1000'", LOAD)
        .await?;
    let v = h
        .js("return ['ev-pop', 'ev-gens', 'ev-crossover', 'ev-mutation'].map((id) => document.getElementById(id).value).join(' ');")
        .await?;
    ensure!(v == "1000 400 0.8 0.2", "the paper budget filled in {v:?}");
    h.assert_no_console_errors().await
}

tests! {
    evolve_small_run: 400,
    evolve_workers_1_and_3: 300,
    evolve_main_thread_free: 300,
    evolve_pause_resume: 400,
    evolve_reload_resumes: 400,
    evolve_export_import: 300,
    evolve_click_watches: 120,
    train_short_run: 400,
    evolve_layouts: 200,
    evolve_error_is_visible: 60,
    evolve_rules_from_the_core: 60,
    train_import_rule_base: 90,
}
