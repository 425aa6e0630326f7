//! What the page does with damaged state: a saved evolve run in localStorage that cannot
//! be read (garbage, a wrong type, a missing field, markup, in each stored key) is
//! discarded with a notice and the panel starts; a storage that refuses every write does
//! not stop a run; an edited URL hash is applied as a new view; a hash with thousands of
//! bad keys shows a few notices and a count.

use std::time::Duration;

use anyhow::{ensure, Result};
use serde_json::{json, Value};

use super::{Harness, Test, TestFuture};

const LOAD: Duration = Duration::from_secs(45);
const RUN: Duration = Duration::from_secs(120);
const EVOLVE: &str = "document.querySelector('#evolve-panel').dataset";
const PLAY: &str = "document.querySelector('#play-panel').dataset";

const META: &str = "feint.evolve.v1.meta";
const CHECKPOINT: &str = "feint.evolve.v1.checkpoint";
const LLP: &str = "feint.evolve.v1.llp";
const FRONT: &str = "feint.evolve.v1.front";

/// Load the page with `entries` in localStorage (and nothing else) and wait until the
/// evolve panel has started.
async fn load_with(h: &Harness, entries: &[(&str, String)]) -> Result<()> {
    h.goto(&h.url("")).await?;
    h.wait_for(&format!("!!{EVOLVE}.status"), LOAD).await?;
    let set: Vec<Value> = entries.iter().map(|(k, v)| json!([k, v])).collect();
    h.js(&format!(
        "localStorage.clear(); for (const [k, v] of {}) localStorage.setItem(k, v); return 0;",
        Value::Array(set)
    ))
    .await?;
    h.goto("about:blank").await?;
    h.goto(&h.url("")).await?;
    h.wait_for(
        &format!("{EVOLVE}.status && {EVOLVE}.status !== 'starting'"),
        LOAD,
    )
    .await
}

/// The evolve panel's state: status, error box, the offer and what localStorage holds.
async fn evolve_state(h: &Harness) -> Result<Value> {
    h.js(&format!(
        "const e = document.getElementById('ev-error');
         return {{ status: {EVOLVE}.status, discarded: {EVOLVE}.savedDiscarded || null,
           error: e.hidden ? '' : e.textContent, offer: !document.getElementById('ev-resume-offer').hidden,
           keys: Object.keys(localStorage).filter(k => k.startsWith('feint.evolve')).sort(),
           injected: !!document.querySelector('#evolve-panel img, #evolve-panel script'),
           pwned: window.__pwned === undefined ? null : window.__pwned }};"
    ))
    .await
}

fn ensure_discarded(v: &Value, what: &str, keys_left: &[&str]) -> Result<()> {
    ensure!(
        v["error"]
            .as_str()
            .unwrap_or_default()
            .contains("A saved run could not be read and was discarded"),
        "{what}: no notice: {v}"
    );
    ensure!(
        v["status"] == "idle" || v["status"] == "restored",
        "{what}: the panel did not start: {v}"
    );
    ensure!(
        v["offer"] == false,
        "{what}: a resume is still offered: {v}"
    );
    ensure!(
        v["keys"] == json!(keys_left),
        "{what}: localStorage still holds {}",
        v["keys"]
    );
    ensure!(
        v["injected"] == false && v["pwned"].is_null(),
        "{what}: markup from storage ran: {v}"
    );
    Ok(())
}

/// Fill the evolve form with a tiny run and start it.
async fn start_tiny(h: &Harness, gens: u32) -> Result<()> {
    h.js(&format!(
        "const set = (id, v) => {{ const e = document.getElementById(id); e.value = v; e.dispatchEvent(new Event('change')); }};
         set('ev-speeds', 'equal'); set('ev-goal', '1'); set('ev-input', '1'); set('ev-pop', '8');
         set('ev-gens', '{gens}'); set('ev-crossover', '0.8'); set('ev-mutation', '0.2'); set('ev-seed', '2');
         set('ev-workers', '1');
         document.getElementById('ev-start').scrollIntoView({{block: 'center'}}); return 0;"
    ))
    .await?;
    h.click("#ev-start").await?;
    h.wait_for(
        &format!("['running', 'done'].includes({EVOLVE}.status)"),
        LOAD,
    )
    .await
}

/// A valid record of a saved run of the tiny settings.
fn meta() -> Value {
    json!({
        "v": 1,
        "settings": {"speeds": "equal", "goal": 1, "input": 1, "pop": 8, "gens": 40,
                     "crossover": 0.8, "mutation": 0.2, "seed": "2", "llp": "x"},
        "generation": 3, "gens": 40, "savedAt": 1,
    })
}

/// Every stored key of the saved run, damaged each way: the panel starts, says the run
/// was discarded, and removes it.
async fn saved_run_damage_is_discarded(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 1000).await?;
    // A real saved run to damage: a tiny run paused part-way.
    load_with(h, &[]).await?;
    start_tiny(h, 400).await?;
    h.wait_for(&format!("Number({EVOLVE}.savedGeneration) >= 1"), RUN)
        .await?;
    h.click("#ev-pause").await?;
    h.wait_for(&format!("{EVOLVE}.status === 'paused'"), LOAD)
        .await?;
    let saved = h
        .js(&format!(
            "return [localStorage.getItem('{META}'), localStorage.getItem('{CHECKPOINT}'), localStorage.getItem('{LLP}')];"
        ))
        .await?;
    let (good_meta, good_ckpt, good_llp) = (
        saved[0].as_str().unwrap_or_default().to_string(),
        saved[1].as_str().unwrap_or_default().to_string(),
        saved[2].as_str().unwrap_or_default().to_string(),
    );
    ensure!(
        !good_meta.is_empty() && !good_ckpt.is_empty() && !good_llp.is_empty(),
        "the run was saved: {saved}"
    );
    let markup = "<img src=x onerror=\"window.__pwned=1\">".to_string();
    let bad_meta = |f: fn(&mut Value)| {
        let mut m = meta();
        f(&mut m);
        m.to_string()
    };
    // The record the offer is made from (checked by the core at load).
    let meta_cases: Vec<(&str, String)> = vec![
        ("meta garbage", "{\"v\":1,".into()),
        ("meta wrong type", "[1, 2, 3]".into()),
        ("meta missing field", "{\"v\":1}".into()),
        (
            "meta field of a wrong type",
            bad_meta(|m| m["settings"]["pop"] = json!("eight")),
        ),
        (
            "meta markup",
            bad_meta(|m| {
                m["settings"]["speeds"] = json!("<img src=x onerror=\"window.__pwned=1\">")
            }),
        ),
        (
            "meta out of bounds",
            bad_meta(|m| m["settings"]["pop"] = json!(100_000_000)),
        ),
    ];
    for (what, m) in meta_cases {
        load_with(
            h,
            &[
                (META, m),
                (CHECKPOINT, good_ckpt.clone()),
                (LLP, good_llp.clone()),
            ],
        )
        .await?;
        ensure_discarded(&evolve_state(h).await?, what, &[])?;
    }
    // A missing key: the rest is discarded too.
    load_with(h, &[(META, good_meta.clone()), (LLP, good_llp.clone())]).await?;
    ensure_discarded(&evolve_state(h).await?, "no checkpoint", &[])?;
    // The checkpoint and the LLP file, checked by the core with the record at load: a
    // damaged one, or a pair of record and checkpoint that are not of one run.
    let mut other_seed: Value = serde_json::from_str(&good_meta)?;
    other_seed["settings"]["seed"] = json!("3");
    let mut other_generation: Value = serde_json::from_str(&good_meta)?;
    let g = other_generation["generation"].as_u64().unwrap_or_default();
    other_generation["generation"] = json!(if g > 0 { g - 1 } else { g + 1 });
    let load_cases: Vec<(&str, String, String, String)> = vec![
        (
            "checkpoint garbage",
            good_meta.clone(),
            "garbage".into(),
            good_llp.clone(),
        ),
        (
            "checkpoint wrong type",
            good_meta.clone(),
            "42".into(),
            good_llp.clone(),
        ),
        (
            "checkpoint missing field",
            good_meta.clone(),
            "{\"format\":\"feint-evolve-web\",\"version\":2}".into(),
            good_llp.clone(),
        ),
        (
            "checkpoint markup",
            good_meta.clone(),
            markup.clone(),
            good_llp.clone(),
        ),
        (
            "checkpoint damaged value",
            good_meta.clone(),
            good_ckpt.replacen("\"generation\":", "\"generation\":9", 1),
            good_llp.clone(),
        ),
        (
            "llp garbage",
            good_meta.clone(),
            good_ckpt.clone(),
            "garbage".into(),
        ),
        (
            "llp markup",
            good_meta.clone(),
            good_ckpt.clone(),
            markup.clone(),
        ),
        (
            "record of another seed",
            other_seed.to_string(),
            good_ckpt.clone(),
            good_llp.clone(),
        ),
        (
            "record of another generation",
            other_generation.to_string(),
            good_ckpt.clone(),
            good_llp.clone(),
        ),
    ];
    for (what, m, ckpt, llp) in load_cases {
        load_with(h, &[(META, m), (CHECKPOINT, ckpt), (LLP, llp)]).await?;
        let v = evolve_state(h).await?;
        ensure_discarded(&v, what, &[])?;
        if what.starts_with("record of another") {
            let e = v["error"].as_str().unwrap_or_default();
            ensure!(
                e.contains("different runs") || e.contains("not one save"),
                "{what}: the notice does not say the two disagree: {e}"
            );
            println!("    {what}: {e}");
        }
    }
    // The good triple is still offered.
    load_with(
        h,
        &[
            (META, good_meta.clone()),
            (CHECKPOINT, good_ckpt.clone()),
            (LLP, good_llp.clone()),
        ],
    )
    .await?;
    h.wait_for("!document.getElementById('ev-resume-offer').hidden", LOAD)
        .await?;
    // The kept front of a finished run, shown again through the core's parser.
    for (what, front) in [
        ("front garbage", "garbage".to_string()),
        ("front wrong type", "[]".to_string()),
        (
            "front missing field",
            "{\"format\":\"feint-front\",\"version\":1}".to_string(),
        ),
        ("front markup", markup.clone()),
    ] {
        load_with(h, &[(FRONT, front)]).await?;
        h.wait_for(&format!("!!{EVOLVE}.savedDiscarded"), LOAD)
            .await?;
        ensure_discarded(&evolve_state(h).await?, what, &[])?;
    }
    h.scroll_to("#ev-error", "center").await?;
    h.screenshot("evolve-saved-run-discarded").await?;
    h.set_viewport(390, 844).await?;
    h.scroll_to("#ev-error", "center").await?;
    h.screenshot("evolve-saved-run-discarded-390").await?;
    // And after all that the panel runs.
    h.set_viewport(1440, 1000).await?;
    start_tiny(h, 3).await?;
    h.wait_for(&format!("{EVOLVE}.status === 'done'"), RUN)
        .await?;
    h.assert_no_console_errors().await
}

/// A storage whose every write fails (a full quota) loses the saving, not the run.
async fn saved_run_full_quota_keeps_running(h: &Harness) -> Result<()> {
    load_with(h, &[]).await?;
    h.js("Storage.prototype.setItem = function () { throw new DOMException('the quota is full', 'QuotaExceededError'); }; return 0;")
        .await?;
    start_tiny(h, 4).await?;
    h.wait_for(&format!("{EVOLVE}.status === 'done'"), RUN)
        .await?;
    let v = h
        .js(&format!(
            "return {{ gen: {EVOLVE}.generation, refused: {EVOLVE}.saveRefused || '', stats: document.getElementById('ev-stats').textContent, keys: Object.keys(localStorage) }};"
        ))
        .await?;
    ensure!(v["gen"] == "4", "the run did not finish: {v}");
    ensure!(
        v["refused"].as_str().unwrap_or_default().contains("quota"),
        "the refusal is recorded: {v}"
    );
    ensure!(
        v["stats"]
            .as_str()
            .unwrap_or_default()
            .contains("not saved"),
        "the page says the run is not saved: {v}"
    );
    h.assert_no_console_errors().await
}

/// Editing the hash of an open page applies it as a new view state, notices included.
async fn edited_hash_is_applied(h: &Harness) -> Result<()> {
    h.goto(&h.url("#v=1&mode=watch&speeds=equal&goal=1&input=1"))
        .await?;
    h.wait_for(&format!("{PLAY}.ready === 'true' && !!{PLAY}.hash"), LOAD)
        .await?;
    h.js("location.hash = '#v=1&mode=watch&speeds=superior-invader&goal=3&input=2&member=1&tier=16'; return 0;")
        .await?;
    h.wait_for(
        &format!("document.getElementById('pl-speeds').value === 'superior-invader' && {PLAY}.member === '1' && {PLAY}.hashChanges === '1'"),
        LOAD,
    )
    .await?;
    let v = h
        .js("const v = (id) => document.getElementById('pl-' + id).value; return { goal: v('goal'), input: v('input'), tier: v('tier'), member: v('member') };")
        .await?;
    ensure!(
        v == json!({"goal": "3", "input": "2", "tier": "16", "member": "1"}),
        "the edited hash was not applied: {v}"
    );
    // A bad value in an edited hash: a notice, and the default.
    h.js("location.hash = '#v=1&mode=watch&speeds=warp&goal=2&input=1'; return 0;")
        .await?;
    h.wait_for(&format!("{PLAY}.hashChanges === '2'"), LOAD)
        .await?;
    let v = h
        .js("const n = document.getElementById('pl-notice'); return { notice: n.hidden ? '' : n.textContent, speeds: document.getElementById('pl-speeds').value, goal: document.getElementById('pl-goal').value };")
        .await?;
    ensure!(
        v["notice"].as_str().unwrap_or_default().contains("speeds") && v["goal"] == "2",
        "the bad edited hash: {v}"
    );
    h.scroll_to("#play-panel", "start").await?;
    h.screenshot("play-hash-edited").await?;
    h.assert_no_console_errors().await
}

/// A hash with thousands of bad keys shows the first few notices and how many more.
async fn hash_notices_are_capped(h: &Harness) -> Result<()> {
    let bad: Vec<String> = (0..20_000).map(|k| format!("bogus{k}=1")).collect();
    h.goto(&h.url(&format!("#v=1&{}", bad.join("&")))).await?;
    h.wait_for(&format!("{PLAY}.ready === 'true'"), LOAD)
        .await?;
    let v = h
        .js(&format!("const n = document.getElementById('pl-notice'); return {{ paragraphs: n.querySelectorAll('p').length, last: n.lastElementChild ? n.lastElementChild.textContent : '', count: {PLAY}.notices }};"))
        .await?;
    ensure!(
        v["paragraphs"]
            .as_u64()
            .is_some_and(|p| (2..=6).contains(&p)),
        "the notices are not capped: {v}"
    );
    ensure!(
        v["last"]
            .as_str()
            .unwrap_or_default()
            .contains("19995 more"),
        "the count of the rest: {v}"
    );
    ensure!(v["count"] == "20000", "all 20,000 were found: {v}");
    h.set_viewport(390, 844).await?;
    h.scroll_to("#pl-notice", "center").await?;
    h.screenshot("play-hash-notices-capped-390").await?;
    h.set_viewport(1440, 900).await?;
    h.scroll_to("#pl-notice", "center").await?;
    h.screenshot("play-hash-notices-capped").await?;
    h.assert_no_console_errors().await
}

/// One bad entry in the best-games store (`www/play/best.js`) is named and dropped alone:
/// the next invasion keeps every other case's best.
async fn best_store_keeps_good_entries(h: &Harness) -> Result<()> {
    h.goto(&h.url("")).await?;
    h.wait_for(&format!("{PLAY}.ready === 'true'"), LOAD)
        .await?;
    let v = h
        .js("localStorage.setItem('feint-best', JSON.stringify({ format: 'feint-best', version: 1, cases: {
               'equal-G1': { m: 2, d: 1.5, t: 20 }, 'equal-G2': { m: 0, d: 3, t: 12 },
               'bogus': { m: 1, d: 1, t: 1 }, 'equal-G3': { m: -3, d: 1, t: 1 } } }));
             return import(new URL('www/play/best.js', document.baseURI).href).then(({ createBest }) => {
               const notices = [];
               const best = createBest((lines) => notices.push(...lines));
               const kept = best.get('equal', 1);
               const r = best.record('superior-invader', 1, { invaded: true, m: 1, d: 2, t: 30 });
               return { notices, kept, isNew: r.isNew, stored: JSON.parse(localStorage.getItem('feint-best')).cases };
             });")
        .await?;
    ensure!(
        v["kept"] == json!({"m": 2, "d": 1.5, "t": 20}),
        "a good entry was lost: {v}"
    );
    ensure!(v["isNew"] == true, "the invasion was not recorded: {v}");
    ensure!(
        v["stored"]
            == json!({
                "equal-G1": {"m": 2, "d": 1.5, "t": 20},
                "equal-G2": {"m": 0, "d": 3, "t": 12},
                "superior-invader-G1": {"m": 1, "d": 2, "t": 30}
            }),
        "the store did not keep exactly the good entries and the new one: {v}"
    );
    let n = v["notices"].as_array().cloned().unwrap_or_default();
    let text = n.first().and_then(Value::as_str).unwrap_or_default();
    ensure!(
        n.len() == 1
            && text.contains("\"bogus\"")
            && text.contains("\"equal-G3\"")
            && text.contains("other best games are kept"),
        "the notice does not name the bad entries once: {v}"
    );
    println!("    {text}");
    h.js("localStorage.removeItem('feint-best'); return 0;")
        .await?;
    h.assert_no_console_errors().await
}

tests! {
    best_store_keeps_good_entries: 120,
    saved_run_damage_is_discarded: 600,
    saved_run_full_quota_keeps_running: 180,
    edited_hash_is_applied: 120,
    hash_notices_are_capped: 120,
}
