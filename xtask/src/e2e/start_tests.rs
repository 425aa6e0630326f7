//! End-to-end tests of where the watch and play panel's game starts (`www/play/start.js`,
//! `www/play/drag.js`): "New start", a link's `start=`, and a car dragged while paused.
//! The page's side of the contract is `#play-panel`'s dataset `start` (the text `feint
//! play --start` reads, `paper` for the test start), commented at the top of play.js.

use std::time::Duration;

use anyhow::{ensure, Result};
use serde_json::Value;

use super::{Harness, Test, TestFuture, LOAD, PANEL};

/// The page's watched game equals `feint play ARGS --start START --json` bit for bit.
async fn same_as_native(h: &Harness, args: &[&str], start: &str) -> Result<()> {
    let mut argv = args.to_vec();
    argv.extend(["--start", start]);
    h.same_as_native_play(&argv).await?;
    Ok(())
}

async fn start_now(h: &Harness) -> Result<String> {
    let v = h.js(&format!("return {PANEL}.start || '';")).await?;
    Ok(v.as_str().unwrap_or_default().to_string())
}

/// "New start" draws a start from the box distribution; the game from it equals
/// `feint play --start box:SEED`; the link keeps it, and a link's start (with another
/// defender) plays the same game as the command line.
async fn new_start_matches_native(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    h.open_panel().await?;
    h.choose(&[
        ("mode", "watch"),
        ("speeds", "superior-invader"),
        ("goal", "2"),
        ("input", "1"),
        ("tier", "end"),
    ])
    .await?;
    h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
    ensure!(
        start_now(h).await? == "paper",
        "the first game is not from the paper's start"
    );
    let games = h.js(&format!("return Number({PANEL}.games);")).await?;
    h.click("#pl-new-start").await?;
    h.wait_for(
        &format!("Number({PANEL}.games) > {games} && {PANEL}.start.startsWith('box:') && !!{PANEL}.outcome"),
        LOAD,
    )
    .await?;
    let start = start_now(h).await?;
    same_as_native(
        h,
        &[
            "--speeds",
            "superior-invader",
            "--goal",
            "2",
            "--input",
            "1",
        ],
        &start,
    )
    .await?;
    let hash = h.js("return location.hash;").await?;
    ensure!(
        hash.as_str()
            .is_some_and(|s| s.contains(&format!("&start={start}"))),
        "the link does not keep the start {start}: {hash}"
    );
    h.scroll_to("#play-panel", "start").await?;
    h.screenshot("start-new-1440").await?;
    // A link's start against the Bayesian defender, a non-deceptive invader.
    h.open("#v=1&mode=watch&speeds=equal&goal=3&input=0&tier=end&seed=1&defender=bayes:kappa=1&start=box:12").await?;
    h.scroll_to("#play-panel", "start").await?;
    h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
    ensure!(
        start_now(h).await? == "box:12",
        "the link's start=box:12 is not played"
    );
    same_as_native(
        h,
        &[
            "--speeds",
            "equal",
            "--goal",
            "3",
            "--non-deceptive",
            "--defender",
            "bayes:kappa=1",
        ],
        "box:12",
    )
    .await?;
    // A bad start: a notice, the paper's start.
    h.open("#v=1&mode=watch&start=moon:1").await?;
    let notice = h.shown_text("#pl-notice").await?;
    ensure!(
        notice.contains("start") && notice.contains("paper's start"),
        "no visible notice for start=moon:1: {notice:?}"
    );
    ensure!(
        start_now(h).await? == "paper",
        "start=moon:1 did not fall back to the paper's start"
    );
    println!("    start=moon:1: {notice}");
    h.assert_no_console_errors().await
}

/// Client coordinates of field point (x, y) on `#pl-field` (www/draw.js's margin).
const FIELD_AT: &str = "const at = (x, y) => { const r = document.querySelector('#pl-field').getBoundingClientRect(); const m = 22, s = (r.width - 2 * m) / 50; return [r.left + m + x * s, r.top + r.height - m - y * s]; };";

/// Drag the invader while paused: the cars and the optimal overlay follow the pointer,
/// and on release the game starts there, paused; its game equals `feint play --start` of
/// the page's start bit for bit. At 1440 and 390 px.
async fn drag_a_car_sets_the_start(h: &Harness) -> Result<()> {
    for (w, hgt) in [(1440, 900), (390, 844)] {
        h.set_viewport(w, hgt).await?;
        h.open_panel().await?;
        h.choose(&[
            ("mode", "watch"),
            ("speeds", "equal"),
            ("goal", "1"),
            ("input", "2"),
            ("tier", "1"),
        ])
        .await?;
        h.click("#pl-play").await?; // pause near the start
        h.js("document.querySelector('#pl-optimal').click();")
            .await?;
        h.scroll_to("#pl-field", "center").await?;
        h.wait_for(&format!("!!{PANEL}.optimal"), LOAD).await?;
        let before = h.js(&format!("return {PANEL}.optimal;")).await?;
        let games = h.js(&format!("return Number({PANEL}.games);")).await?;
        // The invader's place on screen, picked up and moved to (14, 12).
        let v = h
            .js(&format!(
                "{FIELD_AT} const a = window.__feint.trajectory(); const k = Number({PANEL}.step);
                 const [x0, y0] = at(a[9 * k + 1], a[9 * k + 2]); const [x1, y1] = at(14, 12);
                 const c = document.querySelector('#pl-field');
                 const ev = (type, x, y) => c.dispatchEvent(new PointerEvent(type, {{ clientX: x, clientY: y, pointerId: 5, bubbles: true }}));
                 ev('pointerdown', x0, y0); ev('pointermove', (x0 + x1) / 2, (y0 + y1) / 2); ev('pointermove', x1, y1);
                 return [x1, y1];"
            ))
            .await?;
        h.wait_for(&format!("{PANEL}.optimal !== {before}"), LOAD)
            .await?;
        let during = h.text("#pl-outcome").await?;
        ensure!(
            during.starts_with("Dragged: the invader at (14.0, 12.0)"),
            "while dragging the panel says {during:?}"
        );
        h.screenshot(&format!("start-dragging-{w}")).await?;
        h.js(&format!(
            "const c = document.querySelector('#pl-field'); c.dispatchEvent(new PointerEvent('pointerup', {{ clientX: {}, clientY: {}, pointerId: 5, bubbles: true }}));",
            v[0], v[1]
        ))
        .await?;
        h.wait_for(&format!("Number({PANEL}.games) > {games}"), LOAD)
            .await?;
        let start = start_now(h).await?;
        let p: Vec<f64> = start
            .split(',')
            .map(|x| x.parse::<f64>().unwrap_or(f64::NAN))
            .collect();
        ensure!(
            p.len() == 6 && (p[0] - 14.0).abs() < 0.05 && (p[1] - 12.0).abs() < 0.05,
            "the dropped invader did not set the start: {start:?}"
        );
        let state = h
            .js(&format!(
                "return [{PANEL}.step, document.querySelector('#pl-play').textContent];"
            ))
            .await?;
        ensure!(
            state[0] == "0" && state[1] == "Play",
            "the game from the dropped start is not waiting paused at its start: {state}"
        );
        // Play it to the end: the native game from that start.
        h.js("const t = document.querySelector('#pl-tier'); t.value = 'end'; t.dispatchEvent(new Event('change'));")
            .await?;
        h.click("#pl-play").await?;
        h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
        same_as_native(
            h,
            &["--speeds", "equal", "--goal", "1", "--input", "2"],
            &start,
        )
        .await?;
        let hash: Value = h.js("return location.hash;").await?;
        ensure!(
            hash.as_str()
                .is_some_and(|s| s.contains(&format!("&start={start}"))),
            "the link does not keep the dragged start: {hash}"
        );
        let scroll = h
            .js("return document.documentElement.scrollWidth <= window.innerWidth;")
            .await?;
        ensure!(scroll == true, "horizontal scrolling at {w} px");
        h.scroll_to("#pl-field", "start").await?;
        h.screenshot(&format!("start-dropped-{w}")).await?;
        h.goto("about:blank").await?;
    }
    h.assert_no_console_errors().await
}

tests! {
    new_start_matches_native: 150,
    drag_a_car_sets_the_start: 180,
}
