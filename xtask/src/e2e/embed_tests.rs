//! The embedding API (`www/embed.js`): `mount(element, options)` and the
//! `<feint-playground>` custom element, exercised through `www/embed-demo.html`.

use std::time::Duration;

use anyhow::{ensure, Result};

use super::{Harness, Test, TestFuture};

const LOAD: Duration = Duration::from_secs(60);

/// Both embeds on the demo page load the playground in a lazy, sandboxed iframe with the
/// options as its view state, and the mounted watch plays to its end.
async fn embed_api_mount_and_element(h: &Harness) -> Result<()> {
    h.set_viewport(900, 1800).await?;
    h.goto(&h.url("www/embed-demo.html")).await?;
    h.wait_for("document.querySelectorAll('iframe').length === 2", LOAD)
        .await?;
    let attrs = h
        .js("return Array.from(document.querySelectorAll('iframe'), f => ({ src: f.src, sandbox: f.getAttribute('sandbox'), loading: f.loading }));")
        .await?;
    let frames = attrs.as_array().cloned().unwrap_or_default();
    ensure!(frames.len() == 2, "two iframes: {attrs}");
    for f in &frames {
        let src = f["src"].as_str().unwrap_or_default();
        ensure!(
            src.contains("index.html#v=1&mode=watch") && src.contains("hide=page"),
            "iframe src: {src}"
        );
        ensure!(
            f["sandbox"] == "allow-scripts allow-same-origin" && f["loading"] == "lazy",
            "iframe: {f}"
        );
    }
    ensure!(
        frames[0]["src"]
            .as_str()
            .unwrap_or_default()
            .contains("speeds=superior-invader&goal=2&input=1"),
        "mount() options in the hash: {attrs}"
    );
    // The mounted playground (same origin) reaches its outcome: superior invader, G2,
    // input 1, Table 3 member, which invades.
    let outcome = "(() => { const d = document.querySelector('#by-mount iframe').contentDocument; const p = d && d.querySelector('#play-panel'); return p && p.dataset.outcome; })()";
    h.wait_for(outcome, LOAD).await?;
    let o = h.js(&format!("return {outcome};")).await?;
    ensure!(
        o == "invasion",
        "the mounted watch ends in an invasion, got {o}"
    );
    h.screenshot("embed-api").await?;
    h.assert_no_console_errors().await
}

/// The optimal-strategy overlay: ticking #pl-optimal draws the dominance boundary and the
/// optimal capture point from the current positions (the core's `optimal::solve`).
async fn optimal_overlay_draws(h: &Harness) -> Result<()> {
    h.set_viewport(1200, 1000).await?;
    h.goto(&h.url("#v=1&mode=watch&speeds=equal&goal=1&input=0&tier=0.25"))
        .await?;
    let panel = "document.querySelector('#play-panel').dataset";
    h.wait_for(&format!("{panel}.ready === 'true'"), LOAD)
        .await?;
    h.js("const b = document.getElementById('pl-optimal'); b.scrollIntoView({block: 'center'}); b.click(); return b.checked;").await?;
    h.wait_for(&format!("!!{panel}.optimal"), LOAD).await?;
    let v = h.js(&format!("return {panel}.optimal;")).await?;
    let s = v.as_str().unwrap_or_default();
    let xy: Vec<f64> = s.split(',').filter_map(|t| t.parse().ok()).collect();
    ensure!(
        xy.len() == 2 && xy.iter().all(|c| (0.0..=50.0).contains(c)),
        "optimal capture point on the page: {v}"
    );
    h.js("document.getElementById('pl-field').scrollIntoView({block: 'start'}); return 0;")
        .await?;
    h.screenshot("play-optimal-overlay").await?;
    h.assert_no_console_errors().await
}

tests! {
    embed_api_mount_and_element: 150,
    optimal_overlay_draws: 120,
}
