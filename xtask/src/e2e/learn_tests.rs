//! End-to-end tests of the chapters (`www/learn/`, `#learn`): each chapter loads from
//! `#learn=N`, its control works, and its "try it" (`#play-panel`'s `learnTry`, and
//! `#learn-try` in words) judges both what succeeds and what fails; a keyboard-only walk
//! through every chapter; a corrupted stored best; screenshots of every chapter at 1440,
//! 1024 and 390 px. The chapters share one browser session per test.

use std::time::Duration;

use anyhow::{ensure, Context, Result};
use fantoccini::key::Key;
use serde_json::Value;

use super::{Harness, Test, TestFuture, LOAD, PANEL};

/// Open chapter `n` from its link in a fresh load and wait for its first frame.
async fn chapter(h: &Harness, n: u8) -> Result<()> {
    h.open(&format!("#v=1&learn={n}")).await?;
    h.wait_for(&format!("{PANEL}.learn === '{n}'"), LOAD)
        .await?;
    let title = h.text("#learn-title").await?;
    ensure!(
        title.starts_with(&format!("{n}. ")),
        "chapter {n} shows {title:?}"
    );
    Ok(())
}

/// Start a new game of the chapter on screen (the end card's Play again, or Replay).
async fn again(h: &Harness) -> Result<()> {
    let games = h.js(&format!("return Number({PANEL}.games);")).await?;
    let games = games.as_u64().unwrap_or(0);
    h.js("document.querySelector('#pl-replay').click();")
        .await?;
    h.wait_for(&format!("Number({PANEL}.games) > {games}"), LOAD)
        .await?;
    h.js(&format!("delete {PANEL}.learnTry;")).await?;
    Ok(())
}

/// The verdict of the chapter on screen once it has one.
async fn verdict(h: &Harness, timeout: Duration) -> Result<String> {
    h.wait_for(&format!("!!{PANEL}.learnTry"), timeout).await?;
    let v = h.js(&format!("return {PANEL}.learnTry;")).await?;
    Ok(v.as_str().unwrap_or_default().to_string())
}

/// Hold the pointer on the field at field point (x, y), as a visitor steering does
/// (a synthetic pointer: the game reads where it is held).
fn press_at(x: f64, y: f64, kind: &str) -> String {
    format!(
        "{{ const c = document.querySelector('#pl-field'); const r = c.getBoundingClientRect(); const m = 22, s = (r.width - 2 * m) / 50;
         const X = r.left + m + {x} * s, Y = r.top + r.height - m - {y} * s;
         c.dispatchEvent(new PointerEvent('{kind}', {{ clientX: X, clientY: Y, pointerId: 5, bubbles: true }})); }}"
    )
}

/// Every chapter from its link: the control works and the "try it" tells success from
/// failure.
async fn learn_chapters(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;

    // 1. The race: at equal speeds, driving off without a plan is caught (a failure).
    chapter(h, 1).await?;
    h.js("document.querySelector('#pl-tier').value = '16'; document.querySelector('#pl-field').focus();")
        .await?;
    h.hold(char::from(Key::Right), 100).await?;
    let v = verdict(h, Duration::from_secs(60)).await?;
    let outcome = h.js(&format!("return {PANEL}.outcome;")).await?;
    ensure!(
        (outcome == "invasion") == (v == "success"),
        "chapter 1 judged a {outcome} as {v}"
    );
    println!("    chapter 1: {outcome} judged {v}");

    // 2. Who can win: dragging a car moves the boundary; near G1 the invader wins.
    chapter(h, 2).await?;
    let playing = h
        .js("return document.querySelector('#pl-play').textContent;")
        .await?;
    ensure!(
        playing == "Play",
        "chapter 2 does not start paused: {playing}"
    );
    h.wait_for(&format!("!!{PANEL}.optimal"), LOAD).await?;
    let before = h.js(&format!("return {PANEL}.optimal;")).await?;
    // Drag the defender a little: the defender still wins.
    h.js(&format!(
        "{}{}{}",
        press_at(30.0, 30.0, "pointerdown"),
        press_at(33.0, 33.0, "pointermove"),
        press_at(33.0, 33.0, "pointerup")
    ))
    .await?;
    ensure!(
        verdict(h, LOAD).await? == "failure",
        "a drag that leaves the defender winning is not judged a failure"
    );
    // The next frame draws the overlay from the dragged cars.
    h.wait_for(&format!("{PANEL}.optimal !== {before}"), LOAD)
        .await
        .context("dragging did not move the optimal capture point")?;
    h.js(&format!("delete {PANEL}.learnTry;")).await?;
    // Drag the invader next to G1: it wins.
    h.js(&format!(
        "{}{}{}",
        press_at(5.0, 5.0, "pointerdown"),
        press_at(10.0, 37.5, "pointermove"),
        press_at(10.0, 37.5, "pointerup")
    ))
    .await?;
    ensure!(
        verdict(h, LOAD).await? == "success",
        "the invader next to G1 is not judged a win"
    );
    // Another scenario: the boundary changes with the speeds.
    h.js("document.querySelector('#learn-speeds-superior-defender').click();")
        .await?;
    h.wait_for(&format!("{PANEL}.speeds === 'superior-defender'"), LOAD)
        .await?;
    h.screenshot("learn-2-dragged").await?;

    // 3. The defender reads you: heading for G3 makes it believe G3 (success); heading
    // straight for G2 never fools it (failure).
    chapter(h, 3).await?;
    h.js(&format!(
        "document.querySelector('#pl-tier').value = '8'; {}",
        press_at(40.0, 10.0, "pointerdown")
    ))
    .await?;
    let v = verdict(h, Duration::from_secs(60)).await?;
    h.js(&press_at(40.0, 10.0, "pointerup")).await?;
    ensure!(
        v == "success",
        "heading for G3 did not fool the defender: {}",
        h.text("#learn-try").await?
    );
    again(h).await?;
    h.js(&format!(
        "document.querySelector('#pl-tier').value = '16'; {}",
        press_at(25.0, 25.0, "pointerdown")
    ))
    .await?;
    let v = verdict(h, Duration::from_secs(60)).await?;
    h.js(&press_at(25.0, 25.0, "pointerup")).await?;
    println!(
        "    chapter 3, straight to G2: {v}: {}",
        h.text("#learn-try").await?
    );
    ensure!(
        v == "failure",
        "heading straight for G2 was judged a success"
    );

    // 4. Feint: pretending G2 only is no feint (failure); the evolved invader's choices,
    // pressed as keys, are one.
    chapter(h, 4).await?;
    h.js("document.querySelector('#pl-tier').value = '16'; document.querySelector('#pl-field').focus();")
        .await?;
    h.hold('2', 50).await?;
    let v = verdict(h, Duration::from_secs(60)).await?;
    ensure!(
        v == "failure",
        "pretending the true goal only was judged a feint"
    );
    // The evolved invader's choices, key by key and step by step: a feint that works.
    h.goto("about:blank").await?;
    h.goto(&h.url("#v=1&mode=watch&speeds=superior-invader&goal=2&input=1&tier=end"))
        .await?;
    h.wait_for(
        &format!("{PANEL}.ready === 'true' && !!{PANEL}.outcome"),
        LOAD,
    )
    .await?;
    let goals = h
        .js("const a = window.__feintTrajectory(); const g = []; for (let k = 9; k < a.length; k += 9) g.push(a[k + 7]); return g;")
        .await?;
    chapter(h, 4).await?;
    h.js(&format!(
        "const step = document.querySelector('#pl-step');
         for (const g of {goals}) {{ document.dispatchEvent(new KeyboardEvent('keydown', {{ key: String(g) }})); step.click(); }}"
    ))
    .await?;
    let feint = verdict(h, LOAD).await?;
    println!(
        "    chapter 4, the evolved choices by key: {feint}: {}",
        h.text("#learn-try").await?
    );
    ensure!(
        feint == "success",
        "the evolved feint, played by keys, was not judged a success"
    );
    let fig = h.js("return getComputedStyle(document.querySelector('#pl-front-fig')).display !== 'none' && !document.querySelector('#pl-front-fig').hidden;").await?;
    ensure!(fig == true, "the visitor's game is not shown on the fronts");

    // 5. Evolution: a short run grows the front; a policy with m = 0 is no feint, one
    // with m >= 1 is.
    chapter(h, 5).await?;
    h.click("#learn-evolve").await?;
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'done'",
        Duration::from_secs(240),
    )
    .await?;
    h.wait_for(
        "document.querySelector('#learn-member').options.length > 0",
        LOAD,
    )
    .await?;
    let options: Value = h
        .js("return [...document.querySelector('#learn-member').options].map((o) => o.textContent);")
        .await?;
    let labels: Vec<String> = serde_json::from_value(options)?;
    println!("    chapter 5 front: {labels:?}");
    let m_of = |s: &str| {
        s.split("m = ")
            .nth(1)
            .and_then(|r| r.split(',').next())
            .and_then(|m| m.parse::<u32>().ok())
    };
    let feinting = labels.iter().position(|l| m_of(l).is_some_and(|m| m >= 1));
    let plain = labels
        .iter()
        .position(|l| m_of(l) == Some(0) || l.contains("no invasion"));
    ensure!(
        feinting.is_some(),
        "the run found no policy with m >= 1: {labels:?}"
    );
    for (k, want) in [(plain, "failure"), (feinting, "success")] {
        let Some(k) = k else { continue };
        h.js(&format!("delete {PANEL}.learnTry; const s = document.querySelector('#learn-member'); s.value = '{k}'; document.querySelector('#learn-watch').click();"))
            .await?;
        let v = verdict(h, LOAD).await?;
        ensure!(v == want, "policy {} judged {v}, not {want}", labels[k]);
    }
    h.wait_for(
        &format!("{PANEL}.mode === 'watch' && {PANEL}.learn === '5'"),
        LOAD,
    )
    .await?;
    h.screenshot("learn-5-evolved").await?;

    // 6. Beyond the paper: the paper's feint against each defender; a defender it does
    // not fool is a right answer, one it fools a wrong one; Watch plays it on the field.
    chapter(h, 6).await?;
    h.wait_for(
        "[...document.querySelectorAll('.learn-defenders li')].every((c) => !!c.dataset.outcome)",
        LOAD,
    )
    .await?;
    let outcomes: Value = h
        .js("return [...document.querySelectorAll('.learn-defenders li')].map((c) => c.dataset.outcome);")
        .await?;
    let outcomes: Vec<String> = serde_json::from_value(outcomes)?;
    println!("    chapter 6, the paper's feint against each defender: {outcomes:?}");
    for (k, o) in outcomes.iter().enumerate() {
        h.js(&format!("delete {PANEL}.learnTry; document.querySelectorAll('.learn-choices button')[{k}].click();"))
            .await?;
        let v = verdict(h, LOAD).await?;
        let want = if o == "invasion" {
            "failure"
        } else {
            "success"
        };
        ensure!(v == want, "answer {k} ({o}) judged {v}");
    }
    ensure!(
        outcomes.iter().any(|o| o == "invasion") && outcomes.iter().any(|o| o != "invasion"),
        "the games ({outcomes:?}) leave no right or no wrong answer to check"
    );
    let last = outcomes.len() - 1;
    h.js(&format!(
        "document.querySelectorAll('.learn-defenders li button')[{last}].click();"
    ))
    .await?;
    h.wait_for(&format!("{PANEL}.learn === '6' && {PANEL}.defender !== document.querySelector('#pl-defender').options[0].value && {PANEL}.outcome === {:?}", outcomes[last]), LOAD)
        .await?;
    h.assert_no_console_errors().await
}

/// Keyboard only: Tab reaches the chapter bar, the arrow keys walk every chapter to the
/// sandbox, and every control of a chapter takes a visible focus.
async fn learn_keyboard_walk(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    h.goto(&h.url("")).await?;
    h.wait_for(&format!("{PANEL}.ready === 'true'"), LOAD)
        .await?;
    // Tab from the top until the "next chapter" button has the focus.
    let mut tabs = 0;
    loop {
        h.keys(&char::from(Key::Tab).to_string()).await?;
        tabs += 1;
        let id = h
            .js("return document.activeElement && document.activeElement.id;")
            .await?;
        if id == "learn-next" {
            break;
        }
        ensure!(tabs < 40, "Tab never reached the next-chapter button");
    }
    h.keys(&char::from(Key::Enter).to_string()).await?;
    h.wait_for(&format!("{PANEL}.learn === '2'"), LOAD).await?;
    // Back to the dots: focus chapter 2's dot, then the arrow keys.
    h.js("document.querySelectorAll('.learn-dot')[1].focus();")
        .await?;
    for n in 3..=7 {
        h.keys(&char::from(Key::Right).to_string()).await?;
        let want = if n == 7 { 0 } else { n };
        h.wait_for(&format!("{PANEL}.learn === '{want}'"), LOAD)
            .await?;
        let focus = h
            .js("const e = document.activeElement; const s = getComputedStyle(e); return [e.className, s.outlineStyle, s.outlineWidth];")
            .await?;
        ensure!(
            focus[1] != "none" && focus[2] != "0px",
            "the focused dot has no visible focus: {focus}"
        );
        if want > 0 {
            // Every control of the chapter card is reachable and shows its focus.
            let bad = h
                .js("const out = []; for (const e of document.querySelectorAll('#learn button, #learn input, #learn select, #pl-field')) { if (e.disabled || !e.getClientRects().length) continue; e.focus(); const s = getComputedStyle(e); if (document.activeElement !== e || s.outlineStyle === 'none') out.push(e.id || e.className || e.tagName); } return out;")
                .await?;
            ensure!(
                bad.as_array().is_some_and(|a| a.is_empty()),
                "chapter {want}: controls without a visible focus: {bad}"
            );
            h.js(&format!(
                "document.querySelectorAll('.learn-dot')[{}].focus();",
                want - 1
            ))
            .await?;
        }
    }
    // The sandbox's controls are on screen.
    let shown = h.js("return document.querySelector('#pl-form').getClientRects().length > 0 && document.querySelector('#learn').hidden;").await?;
    ensure!(
        shown == true,
        "the sandbox's controls are not shown after the last chapter"
    );
    h.keys(&char::from(Key::Left).to_string()).await.ok();
    h.assert_no_console_errors().await
}

/// A stored best that is not this page's gives a notice, and chapter 1 still plays.
async fn learn_best_corrupted(h: &Harness) -> Result<()> {
    h.goto(&h.url("#v=1&learn=1")).await?;
    h.wait_for(&format!("{PANEL}.ready === 'true'"), LOAD)
        .await?;
    h.js("localStorage.setItem('feint-best', '{\"format\": \"feint-best\", \"version\": 1, \"cases\": {\"equal-G1\": {\"m\": -3}}');")
        .await?;
    h.open("#v=1&learn=1").await?;
    h.wait_for("!document.querySelector('#pl-notice').hidden", LOAD)
        .await?;
    let notice = h.text("#pl-notice").await?;
    ensure!(
        notice.contains("stored best"),
        "the notice does not name the stored best: {notice:?}"
    );
    h.js("document.querySelector('#pl-tier').value = '16'; document.querySelector('#pl-field').focus();")
        .await?;
    h.hold(char::from(Key::Left), 100).await?;
    h.wait_for(&format!("!!{PANEL}.endCard"), Duration::from_secs(60))
        .await?;
    h.screenshot("learn-best-corrupted").await?;
    // Broken JSON too.
    h.js("localStorage.setItem('feint-best', '{not json');")
        .await?;
    h.goto("about:blank").await?;
    h.goto(&h.url("#v=1&learn=1")).await?;
    h.wait_for(
        &format!("{PANEL}.ready === 'true' && !document.querySelector('#pl-notice').hidden"),
        LOAD,
    )
    .await?;
    h.assert_no_console_errors().await
}

/// Open chapter `n` (the sandbox for 0) from its link, settled: chapter 6's games
/// played. Returns the link.
async fn open_view(h: &Harness, n: u8) -> Result<String> {
    let link = if n == 0 {
        "#v=1".to_string()
    } else {
        format!("#v=1&learn={n}")
    };
    h.open(&link).await?;
    if n == 6 {
        h.wait_for("[...document.querySelectorAll('.learn-defenders li')].every((c) => !!c.dataset.outcome)", LOAD).await?;
    }
    Ok(link)
}

/// Every chapter and the sandbox at 1440, 1024 and 390 px: screenshots, no sideways
/// scrolling.
async fn learn_screenshots(h: &Harness) -> Result<()> {
    for (w, hh) in [(1440u32, 900u32), (1024, 768), (390, 844)] {
        h.set_viewport(w, hh).await?;
        for n in 0..=6u8 {
            open_view(h, n).await?;
            let v = h
                .js("return [document.documentElement.scrollWidth, window.innerWidth];")
                .await?;
            ensure!(
                v[0].as_f64() <= v[1].as_f64(),
                "chapter {n} scrolls sideways at {w} px: {v}"
            );
            let name = if n == 0 {
                format!("learn-sandbox-{w}")
            } else {
                format!("learn-{n}-{w}")
            };
            h.screenshot(&name).await?;
        }
    }
    h.assert_no_console_errors().await
}

/// axe-core on every chapter and on the sandbox, wide and narrow: no serious or
/// critical violation.
async fn learn_axe(h: &Harness) -> Result<()> {
    let mut found = Vec::new();
    for (w, hh) in [(1440u32, 900u32), (390, 844)] {
        h.set_viewport(w, hh).await?;
        for n in 0..=6u8 {
            let link = open_view(h, n).await?;
            let (v, passed, minor) = h.axe().await?;
            println!(
                "    axe, {link} at {w} px: {} serious or critical, {minor} lesser, {passed} rules passed",
                v.len()
            );
            ensure!(
                passed > 10,
                "axe-core checked almost nothing on {link}: {passed} rules passed"
            );
            found.extend(v.into_iter().map(|x| format!("{link} at {w} px: {x}")));
        }
    }
    ensure!(found.is_empty(), "axe-core found:\n{}", found.join("\n"));
    h.assert_no_console_errors().await
}

tests! {
    learn_chapters: 480,
    learn_keyboard_walk: 120,
    learn_best_corrupted: 120,
    learn_screenshots: 240,
    learn_axe: 240,
}
