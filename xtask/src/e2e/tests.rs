//! The end-to-end tests, one `async fn` each, registered in the `tests!` table at the end.
//!
//! The page's side of the contract (kept in sync with `www/main.js` and
//! `www/play/play.js`, which comment the same names): `document.body.dataset.ready` is
//! `"true"` once the wasm is loaded, the one field drawn and the panels below it started
//! (`www/main.js`), `firstFrameMs` when the field was drawn; the game
//! on screen is on `#play-panel`'s dataset (`learn`, `mode`, `step`, `waiting`, `outcome`,
//! `endCard`, `trained`, `drawMs`, …); `#pl-outcome` says it in words; `#policy-note`
//! names the policies in use; `#error` and `#pl-error` are the visible error boxes;
//! `window.__feint.errors` collects every error the page saw (`www/errors.js`).

use std::time::Duration;

use anyhow::{bail, ensure, Result};
use fantoccini::key::Key;

use super::{Harness, Test, TestFuture, BROKEN_SUBPATH, LOAD, NO_POLICIES_SUBPATH, PANEL};

/// First load: the wasm loads and the one field is drawn with chapter 1 waiting for the
/// visitor; played by keys from the first keypress, the game runs to its end card;
/// nothing logs an error.
async fn first_load(h: &Harness) -> Result<()> {
    h.goto(&h.url("")).await?;
    h.wait_for("document.body.dataset.ready === 'true'", LOAD)
        .await?;
    let v = h
        .js(&format!(
            "const p = document.querySelector('#pl-prompt'); return [{PANEL}.learn, {PANEL}.mode, {PANEL}.speeds, {PANEL}.waiting, p.hidden ? '' : p.textContent, document.querySelectorAll('canvas#field').length];"
        ))
        .await?;
    ensure!(
        v[0] == "1" && v[1] == "steer" && v[2] == "equal" && v[3] == "true",
        "a first visit does not open chapter 1 waiting for the visitor: {v}"
    );
    ensure!(
        v[4] == "Press ← →, tap or click to start",
        "the waiting game does not say how to start: {v}"
    );
    ensure!(v[5] == 0, "a second game field is on the page: {v}");
    // The game waits: a second later it has not moved.
    tokio::time::sleep(Duration::from_millis(1000)).await;
    let step = h.js(&format!("return {PANEL}.step;")).await?;
    ensure!(
        step == "0",
        "the game started without the visitor: step {step}"
    );
    // Both cars, the true goal and the fake goals are on the canvas in their palette colours.
    let counts = h.js(COLOUR_COUNT).await?;
    for key in ["invader", "defender", "trueGoal", "fakeGoal"] {
        let n = counts[key].as_u64().unwrap_or(0);
        ensure!(
            n >= 20,
            "too few {key} pixels on the canvas ({n}): {counts}"
        );
    }
    let note = h.text("#policy-note").await?;
    ensure!(
        note.starts_with("Trained policies"),
        "#policy-note must say the shipped trained LLPs drive: {note:?}"
    );
    let trained = h.js(&format!("return {PANEL}.trained;")).await?;
    ensure!(trained == "true", "dataset.trained is {trained}");
    h.screenshot("first-load").await?;
    // Play: it runs at 1× (real time); the test plays it faster, keeping the chapter.
    let tier = h
        .js("return document.querySelector('#pl-tier').value;")
        .await?;
    ensure!(tier == "1", "a played game starts at {tier}×, not 1×");
    h.js("document.querySelector('#pl-tier').value = '8'; document.querySelector('#pl-field').focus();")
        .await?;
    h.hold(char::from(Key::Right), 150).await?;
    h.wait_for(
        &format!("{PANEL}.waiting === 'false' && Number({PANEL}.step) >= 150"),
        LOAD,
    )
    .await?;
    h.screenshot("first-load-mid-game").await?;
    h.wait_for(
        &format!("!!{PANEL}.outcome && !!{PANEL}.endCard"),
        Duration::from_secs(90),
    )
    .await?;
    let outcome = h.js(&format!("return {PANEL}.outcome;")).await?;
    let outcome = outcome.as_str().unwrap_or_default().to_string();
    ensure!(
        ["capture", "invasion", "timeout"].contains(&outcome.as_str()),
        "unexpected outcome {outcome:?}"
    );
    let text = h.text("#pl-outcome").await?;
    ensure!(
        text.to_lowercase().contains(&outcome),
        "#pl-outcome says {text:?}, the game ended in {outcome}"
    );
    let card = h.text("#pl-end").await?;
    ensure!(
        card.contains("m = ")
            && card.contains("d = ")
            && card.contains("time ")
            && card.contains("Watch the evolved invader do it"),
        "the end card lacks m, d, the time or the way to watch: {card:?}"
    );
    let verdict = h.js(&format!("return {PANEL}.learnTry;")).await?;
    let want = if outcome == "invasion" {
        "success"
    } else {
        "failure"
    };
    ensure!(verdict == want, "chapter 1 judged a {outcome} as {verdict}");
    h.screenshot("first-load-end-card").await?;
    let t = h
        .js(&format!(
            "return [document.body.dataset.firstFrameMs, {PANEL}.drawMs];"
        ))
        .await?;
    println!(
        "    time to first frame {} ms, mean draw time {} ms per frame",
        t[0].as_str().unwrap_or("?"),
        t[1].as_str().unwrap_or("?")
    );
    // Where the first frame's time goes: when each resource was fetched (ms since navigation).
    let timeline = h
        .js("const n = performance.getEntriesByType('navigation')[0];
             const r = performance.getEntriesByType('resource').filter((e) => /feint(_bg[.]wasm|[.]js)$|main[.]js$|llp-equal[.]json$/.test(e.name))
               .map((e) => `${e.name.split('/').pop()} ${e.startTime.toFixed(0)}-${e.responseEnd.toFixed(0)}`);
             return [`html ${n.responseEnd.toFixed(0)}, DOMContentLoaded ${n.domContentLoadedEventEnd.toFixed(0)}`].concat(r).join('; ');")
        .await?;
    println!(
        "    first-load timeline: {}",
        timeline.as_str().unwrap_or("?")
    );
    h.assert_no_console_errors().await
}

/// Counts canvas pixels close to the palette colours of `www/draw.js` (Okabe–Ito).
const COLOUR_COUNT: &str = r#"
const c = document.querySelector('#pl-field');
const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
const want = { invader: [213, 94, 0], defender: [0, 114, 178], trueGoal: [0, 158, 115], fakeGoal: [230, 159, 0] };
const n = { invader: 0, defender: 0, trueGoal: 0, fakeGoal: 0 };
for (let i = 0; i < d.length; i += 4) {
  for (const k in want) {
    const w = want[k];
    if (Math.abs(d[i] - w[0]) + Math.abs(d[i + 1] - w[1]) + Math.abs(d[i + 2] - w[2]) < 24 && d[i + 3] > 200) n[k]++;
  }
}
return n;
"#;

/// In the sandbox, Replay and the selectors start a new game with the chosen scenario
/// and goal, by pointer and by keyboard.
async fn restart_with_selectors(h: &Harness) -> Result<()> {
    h.goto(&h.url("#v=1&mode=watch&speeds=equal&goal=1&input=0&tier=16"))
        .await?;
    h.wait_for(&format!("{PANEL}.ready === 'true'"), LOAD)
        .await?;
    h.js(
        "const s = document.querySelector('#pl-speeds'); s.value = 'superior-invader'; s.dispatchEvent(new Event('change'));
         const g = document.querySelector('#pl-goal'); g.value = '3'; g.dispatchEvent(new Event('change'));",
    )
    .await?;
    h.wait_for(
        &format!("{PANEL}.speeds === 'superior-invader' && {PANEL}.goal === '3'"),
        LOAD,
    )
    .await?;
    h.wait_for(&format!("!!{PANEL}.outcome"), Duration::from_secs(90))
        .await?;
    let games = h
        .js(&format!("return Number({PANEL}.games);"))
        .await?
        .as_u64()
        .unwrap_or(0);
    // Replay of a watched game replays it; in a played mode it starts a new game.
    h.js("const m = document.querySelector('#pl-mode'); m.value = 'steer'; m.dispatchEvent(new Event('change'));")
        .await?;
    h.wait_for(&format!("Number({PANEL}.games) === {}", games + 1), LOAD)
        .await?;
    h.click("#pl-replay").await?;
    h.wait_for(
        &format!(
            "Number({PANEL}.games) === {} && !{PANEL}.outcome",
            games + 2
        ),
        LOAD,
    )
    .await?;
    // The keyboard works too: Enter on the focused Replay button starts another game.
    h.js("document.querySelector('#pl-replay').focus();")
        .await?;
    h.keys(&char::from(Key::Enter).to_string()).await?;
    h.wait_for(&format!("Number({PANEL}.games) === {}", games + 3), LOAD)
        .await?;
    h.assert_no_console_errors().await
}

/// A phone-sized viewport: the page fits without horizontal scrolling.
async fn narrow_viewport(h: &Harness) -> Result<()> {
    h.set_viewport(390, 844).await?;
    h.goto(&h.url("")).await?;
    h.wait_for("document.body.dataset.ready === 'true'", LOAD)
        .await?;
    h.ensure_fits(300.0).await?;
    h.screenshot("narrow-390x844").await?;
    h.assert_no_console_errors().await
}

/// A failed wasm fetch shows in the page's error box, not only in the console.
async fn load_error_is_visible(h: &Harness) -> Result<()> {
    h.goto(&h.url_at(BROKEN_SUBPATH)).await?;
    h.wait_for_allowing_errors("(() => { const e = document.querySelector('#error'); return e && !e.hidden && e.textContent.length > 0; })()", LOAD)
        .await?;
    let text = h.text("#error").await?;
    if !text.to_lowercase().contains("wasm") && !text.to_lowercase().contains("webassembly") {
        bail!("the error box does not say what failed: {text:?}");
    }
    h.screenshot("load-error").await?;
    // The harness must see the failure too, both in the page's record and in the browser
    // log (the 404): otherwise `assert_no_console_errors` would prove nothing elsewhere.
    let errors = h.console_errors().await?;
    ensure!(
        errors.iter().any(|e| e.starts_with("page:")),
        "the page recorded no error: {errors:?}"
    );
    ensure!(
        errors
            .iter()
            .any(|e| e.starts_with("browser:") && e.contains("404")),
        "the browser log has no 404: {errors:?}"
    );
    Ok(())
}

/// Without the shipped rule bases the page still plays, with the greedy baselines, says
/// so in `#policy-note`, and shows why in the error box.
async fn missing_policies_fall_back_to_baseline(h: &Harness) -> Result<()> {
    h.goto(&h.url_at(NO_POLICIES_SUBPATH)).await?;
    h.wait_for_allowing_errors("document.body.dataset.ready === 'true'", LOAD)
        .await?;
    let trained = h.js(&format!("return {PANEL}.trained;")).await?;
    ensure!(trained == "false", "dataset.trained is {trained}");
    let note = h.text("#policy-note").await?;
    ensure!(
        note.starts_with("Baseline policies"),
        "#policy-note must say baseline policies are in use: {note:?}"
    );
    let error = h.text("#pl-error").await?;
    ensure!(
        error.contains("trained policies") && error.contains("baselines drive instead"),
        "the error box does not explain the fallback: {error:?}"
    );
    // Chapter 1 plays with the baselines: the first key starts it.
    h.js("document.querySelector('#pl-field').focus();").await?;
    h.hold(char::from(Key::Left), 100).await?;
    h.wait_for_allowing_errors(&format!("Number({PANEL}.step) >= 50"), LOAD)
        .await?;
    h.screenshot("baseline-fallback").await?;
    Ok(())
}

tests! {
    first_load: 150,
    restart_with_selectors: 150,
    narrow_viewport: 60,
    load_error_is_visible: 60,
    missing_policies_fall_back_to_baseline: 60,
}
