//! The end-to-end tests, one `async fn` each, registered in the `tests!` table at the end.
//!
//! The page's side of the contract (kept in sync with `www/main.js`, which comments the
//! same names): `document.body.dataset.ready` is `"true"` once the wasm is loaded and a
//! first frame drawn; `dataset.frames` counts drawn frames; `dataset.time` is the game time on screen; `dataset.outcome` holds
//! `capture` / `invasion` / `timeout` once the game has ended; `dataset.firstFrameMs` and
//! `dataset.drawMs` time the first frame and the mean draw; `#outcome` says it in words;
//! `#policy-note` names the policies in use; `#error` is the visible error box;
//! `window.__feintErrors` collects every error the page saw (`www/errors.js`).

use std::time::Duration;

use anyhow::{bail, ensure, Result};
use fantoccini::key::Key;

use super::{Harness, Test, TestFuture, BROKEN_SUBPATH, NO_POLICIES_SUBPATH};

const LOAD: Duration = Duration::from_secs(20);

/// First load: the wasm loads, a game is drawn and played to its end, nothing logs an error.
async fn first_load(h: &Harness) -> Result<()> {
    h.goto(&h.url("")).await?;
    h.wait_for("document.body.dataset.ready === 'true'", LOAD)
        .await?;
    h.wait_for("Number(document.body.dataset.time) >= 15", LOAD)
        .await?;
    h.screenshot("first-load-mid-game").await?;
    h.wait_for("!!document.body.dataset.outcome", Duration::from_secs(90))
        .await?;
    let outcome = h.js("return document.body.dataset.outcome;").await?;
    let outcome = outcome.as_str().unwrap_or_default().to_string();
    ensure!(
        ["capture", "invasion", "timeout"].contains(&outcome.as_str()),
        "unexpected outcome {outcome:?}"
    );
    let text = h.text("#outcome").await?;
    ensure!(
        text.to_lowercase().contains(&outcome),
        "#outcome says {text:?}, the game ended in {outcome}"
    );
    let note = h.text("#policy-note").await?;
    ensure!(
        note.starts_with("Trained policies"),
        "#policy-note must say the shipped trained LLPs drive: {note:?}"
    );
    let trained = h.js("return document.body.dataset.trained;").await?;
    ensure!(trained == "true", "dataset.trained is {trained}");
    // Both cars, the true goal and the fake goals are on the canvas in their palette colours.
    let counts = h.js(COLOUR_COUNT).await?;
    for key in ["invader", "defender", "trueGoal", "fakeGoal"] {
        let n = counts[key].as_u64().unwrap_or(0);
        ensure!(
            n >= 20,
            "too few {key} pixels on the canvas ({n}): {counts}"
        );
    }
    h.screenshot("first-load").await?;
    let t = h
        .js("return [document.body.dataset.firstFrameMs, document.body.dataset.drawMs];")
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
const c = document.querySelector('#field');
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

/// Restart and the selectors start a new game with the chosen scenario and goal.
async fn restart_with_selectors(h: &Harness) -> Result<()> {
    h.goto(&h.url("")).await?;
    h.wait_for("document.body.dataset.ready === 'true'", LOAD)
        .await?;
    h.js(
        "const s = document.querySelector('#speeds'); s.value = 'superior-invader'; s.dispatchEvent(new Event('change'));
         const g = document.querySelector('#goal'); g.value = '3'; g.dispatchEvent(new Event('change'));",
    )
    .await?;
    h.wait_for(
        "document.body.dataset.speeds === 'superior-invader' && document.body.dataset.goal === '3'",
        LOAD,
    )
    .await?;
    h.wait_for("!!document.body.dataset.outcome", Duration::from_secs(90))
        .await?;
    let games = h
        .js("return Number(document.body.dataset.games);")
        .await?
        .as_u64()
        .unwrap_or(0);
    h.click("#restart").await?;
    h.wait_for(
        &format!(
            "Number(document.body.dataset.games) === {} && !document.body.dataset.outcome",
            games + 1
        ),
        LOAD,
    )
    .await?;
    // The keyboard works too: Enter on the focused Restart button starts another game.
    h.js("document.querySelector('#restart').focus();").await?;
    h.keys(&char::from(Key::Enter).to_string()).await?;
    h.wait_for(
        &format!("Number(document.body.dataset.games) === {}", games + 2),
        LOAD,
    )
    .await?;
    h.assert_no_console_errors().await
}

/// A phone-sized viewport: the page fits without horizontal scrolling.
async fn narrow_viewport(h: &Harness) -> Result<()> {
    h.set_viewport(390, 844).await?;
    h.goto(&h.url("")).await?;
    h.wait_for("document.body.dataset.ready === 'true'", LOAD)
        .await?;
    h.wait_for("Number(document.body.dataset.frames) > 20", LOAD)
        .await?;
    let v = h.js("return [document.documentElement.scrollWidth, window.innerWidth, document.querySelector('#field').getBoundingClientRect().width];").await?;
    let (scroll, inner, canvas) = (
        v[0].as_f64().unwrap_or(f64::MAX),
        v[1].as_f64().unwrap_or(0.0),
        v[2].as_f64().unwrap_or(0.0),
    );
    ensure!(
        scroll <= inner,
        "horizontal scrolling at 390 px: scrollWidth {scroll} > innerWidth {inner}"
    );
    ensure!(
        canvas >= 300.0 && canvas <= inner,
        "the field is {canvas} px wide in a {inner} px viewport"
    );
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
    let trained = h.js("return document.body.dataset.trained;").await?;
    ensure!(trained == "false", "dataset.trained is {trained}");
    let note = h.text("#policy-note").await?;
    ensure!(
        note.starts_with("Baseline policies"),
        "#policy-note must say baseline policies are in use: {note:?}"
    );
    let error = h.text("#error").await?;
    ensure!(
        error.contains("trained policies") && error.contains("baselines drive instead"),
        "the error box does not explain the fallback: {error:?}"
    );
    h.wait_for_allowing_errors("Number(document.body.dataset.time) >= 5", LOAD)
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
