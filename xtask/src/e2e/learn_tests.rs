//! End-to-end tests of the chapters (`www/learn/`, `#learn`): each chapter loads from
//! `#learn=N`, its control works, and its "try it" (`#play-panel`'s `learnTry`, and
//! `#learn-try` in words) judges both what succeeds and what fails, each path driven by
//! real input (WebDriver keys, mouse and clicks, as a visitor would); a keyboard-only walk
//! that operates every chapter's control; reduced motion; the throttled status line for
//! screen readers; a corrupted stored best; screenshots of every chapter at 1440, 1024 and
//! 390 px; axe-core; a link without `v=`.
//!
//! To keep the tests short, a played game is sped up by setting the playground's speed
//! (`#pl-tier`, the sandbox's Speed select, hidden in the chapters) once it has started;
//! steering toward a point held by the mouse gives the same game at any speed.

use std::time::Duration;

use anyhow::{ensure, Context, Result};
use fantoccini::key::Key;
use serde_json::Value;

use super::{Harness, Test, TestFuture, LOAD, PANEL};

/// A played game to its end at the fastest speed.
const GAME: Duration = Duration::from_secs(90);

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
    h.scroll_to("#pl-field", "center").await?;
    h.wait_for(&format!("{PANEL}.visible === 'true'"), LOAD)
        .await
}

/// The verdict of the chapter on screen once it has one, and its words.
async fn verdict(h: &Harness, timeout: Duration) -> Result<(String, String)> {
    h.wait_for(&format!("!!{PANEL}.learnTry"), timeout).await?;
    let v = h.js(&format!("return {PANEL}.learnTry;")).await?;
    let words = h.text("#learn-try").await?;
    Ok((v.as_str().unwrap_or_default().to_string(), words))
}

/// Forget the verdict on screen (the test's own bookkeeping: the next one is awaited).
async fn forget_verdict(h: &Harness) -> Result<()> {
    h.js(&format!("delete {PANEL}.learnTry;")).await?;
    Ok(())
}

/// The game on screen at `tier` × (a test speed-up; see the module's comment).
async fn speed(h: &Harness, tier: &str) -> Result<()> {
    h.js(&format!(
        "const t = document.querySelector('#pl-tier'); t.value = '{tier}'; if (t.value !== '{tier}') throw new Error('no speed {tier}');"
    ))
    .await?;
    Ok(())
}

/// The end card's "Play again", clicked: a new game that waits for its player.
async fn play_again(h: &Harness) -> Result<()> {
    h.wait_for(&format!("!!{PANEL}.endCard"), GAME).await?;
    let games = h.js(&format!("return Number({PANEL}.games);")).await?;
    h.click("#pl-end-again").await?;
    h.wait_for(
        &format!(
            "Number({PANEL}.games) > {} && {PANEL}.waiting === 'true'",
            games.as_u64().unwrap_or(0)
        ),
        LOAD,
    )
    .await?;
    forget_verdict(h).await?;
    h.scroll_to("#pl-field", "center").await
}

/// The cars' places at the row on screen: [xI, yI, xD, yD].
async fn cars(h: &Harness) -> Result<[f64; 4]> {
    let v = h
        .js(&format!(
            "const a = window.__feint.trajectory(); const k = 9 * Number({PANEL}.step); return [a[k + 1], a[k + 2], a[k + 4], a[k + 5]];"
        ))
        .await?;
    let c: Vec<f64> = serde_json::from_value(v)?;
    ensure!(c.len() == 4, "no row on screen: {c:?}");
    Ok([c[0], c[1], c[2], c[3]])
}

/// Tab to the field (Shift+Tab when Tab's starting point is past it, as after a
/// chapter's card replaced the focused element), and check that it shows its focus.
async fn focus_field(h: &Harness, what: &str) -> Result<()> {
    // Off screen the field ignores keys: wait until the page knows it is on screen.
    h.wait_for(&format!("{PANEL}.visible === 'true'"), LOAD)
        .await?;
    if h.tab_to("#pl-field", false, 40).await.is_err() {
        h.tab_to("#pl-field", true, 80).await?;
    }
    // Tabbing may pass through the lab panels below and scroll the field away and back:
    // the page must know it is on screen again before a key counts.
    h.wait_for(&format!("{PANEL}.visible === 'true'"), LOAD)
        .await?;
    h.ensure_visible_focus(what).await
}

/// Hold the real mouse on the field at field point (`x`, `y`) for `ms`: the invader
/// steers toward it from the first press (which starts a waiting game) to the release.
async fn steer_toward(h: &Harness, x: f64, y: f64, ms: u64) -> Result<()> {
    let p = h.field_point(x, y).await?;
    h.mouse_path(&[p], ms).await
}

/// Chapter 1's win by the mouse: held toward this field point from the first press,
/// then on G1 from about row [`CH1_TURN`] (with the shipped policies a turn anywhere
/// from row 100 to 180 wins; no point held all along does).
const CH1_FEINT: (f64, f64) = (45.0, 25.0);
const CH1_TURN: u32 = 140;
/// Chapter 3: heading for G1 makes the defender believe G1 for over 20 s.
const CH3_FOOL: (f64, f64) = (10.0, 40.0);
/// Chapter 4's feint by keys: G1 from the first key, G2 from about this row on, at this
/// speed (a turn anywhere from row 220 to 260 invades).
const CH4_TURN: u32 = 240;
const CH4_TIER: &str = "2";

/// Chapter 1, the race: played by keys from the first keypress to the end card (driving
/// off without a plan is caught: a failure), then by the mouse held on a point that wins
/// the race (a success), each judged and shown on the end card.
async fn learn_chapter_1(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    chapter(h, 1).await?;
    let v = h
        .js(&format!("return [{PANEL}.mode, {PANEL}.speeds, {PANEL}.goal, {PANEL}.waiting, document.querySelector('#pl-tier').value];"))
        .await?;
    ensure!(
        v == serde_json::json!(["steer", "equal", "1", "true", "1"]),
        "chapter 1 is not the race at equal speeds to G1, waiting, at 1×: {v}"
    );
    // By keys: Tab to the field, the first keypress starts the game.
    focus_field(h, "chapter 1's field").await?;
    h.hold(char::from(Key::Right), 300).await?;
    h.wait_for(
        &format!("{PANEL}.waiting === 'false' && Number({PANEL}.step) > 0"),
        LOAD,
    )
    .await?;
    speed(h, "16").await?;
    h.wait_for(&format!("!!{PANEL}.endCard"), GAME).await?;
    let (v, words) = verdict(h, LOAD).await?;
    let outcome = h.js(&format!("return {PANEL}.outcome;")).await?;
    let card = h.text("#pl-end").await?;
    println!("    chapter 1 by keys: {outcome}, judged {v}: {words} / end card: {card}");
    ensure!(
        outcome != "invasion" && v == "failure" && words.starts_with("Not yet."),
        "driving off by keys ended in {outcome}, judged {v}: {words}"
    );
    ensure!(
        card.contains("m = ") && card.contains("d = ") && card.contains("time "),
        "the end card lacks m, d or the time: {card:?}"
    );
    h.screenshot("learn-1-caught").await?;
    // By the mouse: held toward the right first, the defender believes G2 or G3; turned
    // onto G1 in time, the invader gets there first.
    play_again(h).await?;
    speed(h, "4").await?;
    let (x, y) = CH1_FEINT;
    let p = h.field_point(x, y).await?;
    h.mouse_down(p.0, p.1).await?;
    h.wait_for(&format!("Number({PANEL}.step) >= {CH1_TURN}"), GAME)
        .await?;
    let g1 = h.field_point(10.0, 40.0).await?;
    h.mouse_move(g1.0, g1.1).await?;
    let turned = h.js(&format!("return {PANEL}.step;")).await?;
    speed(h, "16").await?;
    h.wait_for(&format!("!!{PANEL}.endCard"), GAME).await?;
    h.mouse_up().await?;
    let (v, words) = verdict(h, LOAD).await?;
    let outcome = h.js(&format!("return {PANEL}.outcome;")).await?;
    println!("    chapter 1 by the mouse, toward ({x}, {y}), then G1 from row {turned}: {outcome}, judged {v}: {words}");
    ensure!(
        outcome == "invasion" && v == "success" && words.starts_with("Yes!"),
        "the mouse's feint (G1 from row {turned}) ended in {outcome}, judged {v}: {words}"
    );
    let title = h.text("#pl-end-title").await?;
    ensure!(title.starts_with("Invaded"), "the end card says {title:?}");
    h.screenshot("learn-1-invaded").await?;
    h.assert_no_console_errors().await
}

/// Chapter 2, who can win: paused at its start; the real mouse drags the defender (it
/// still wins: a failure) and the invader next to G1 (it wins: a success); the overlay
/// follows; the speeds' radio buttons change the scenario.
async fn learn_chapter_2(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    chapter(h, 2).await?;
    h.wait_for(&format!("!!{PANEL}.optimal"), LOAD).await?;
    tokio::time::sleep(Duration::from_millis(500)).await;
    let step = h.js(&format!("return {PANEL}.step;")).await?;
    ensure!(
        step == "0",
        "chapter 2 does not wait paused at its start: step {step}"
    );
    let before = h.js(&format!("return {PANEL}.optimal;")).await?;
    let [xi, yi, xd, yd] = cars(h).await?;
    let from = h.field_point(xd, yd).await?;
    let to = h.field_point(xd + 3.0, yd + 3.0).await?;
    h.mouse_path(&[from, to], 100).await?;
    let (v, words) = verdict(h, LOAD).await?;
    ensure!(
        v == "failure",
        "a drag that leaves the defender winning was judged {v}: {words}"
    );
    h.wait_for(&format!("{PANEL}.optimal !== {before}"), LOAD)
        .await
        .context("dragging did not move the optimal capture point")?;
    forget_verdict(h).await?;
    let from = h.field_point(xi, yi).await?;
    let mid = h.field_point(8.0, 20.0).await?;
    let to = h.field_point(10.0, 37.5).await?;
    h.mouse_path(&[from, mid, to], 100).await?;
    let (v, words) = verdict(h, LOAD).await?;
    ensure!(
        v == "success",
        "the invader next to G1 was judged {v}: {words}"
    );
    let moved = cars(h).await;
    println!("    chapter 2: dragged the defender (failure), then the invader to G1: {words} ({moved:?})");
    h.click("#learn-speeds-superior-defender").await?;
    h.wait_for(&format!("{PANEL}.speeds === 'superior-defender'"), LOAD)
        .await?;
    h.screenshot("learn-2-dragged").await?;
    h.assert_no_console_errors().await
}

/// Chapter 3, the defender reads you: the mouse held toward G3 makes it believe G3 for
/// two seconds (a success); held on G2 it never does (a failure).
async fn learn_chapter_3(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    chapter(h, 3).await?;
    let tl = h
        .js("return getComputedStyle(document.querySelector('#pl-timeline')).display !== 'none';")
        .await?;
    ensure!(tl == true, "chapter 3 does not show the timeline");
    speed(h, "4").await?;
    let (x, y) = CH3_FOOL;
    steer_toward(h, x, y, 3000).await?;
    let (v, words) = verdict(h, GAME).await?;
    ensure!(
        v == "success",
        "heading for ({x}, {y}) did not fool the defender: {v}: {words}"
    );
    println!("    chapter 3, toward ({x}, {y}): {words}");
    speed(h, "16").await?;
    play_again(h).await?;
    speed(h, "8").await?;
    steer_toward(h, 25.0, 25.0, 8000).await?;
    let (v, words) = verdict(h, GAME).await?;
    println!("    chapter 3, straight for G2: {v}: {words}");
    ensure!(
        v == "failure",
        "heading straight for G2 was judged {v}: {words}"
    );
    h.assert_no_console_errors().await
}

/// Chapter 4, feint: by the goal keys; pretending the true goal only is no feint (a
/// failure); pretending G1 first and turning to G2 later is one (a success), scored on
/// the case's fronts.
async fn learn_chapter_4(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    chapter(h, 4).await?;
    focus_field(h, "chapter 4's field").await?;
    h.keys("2").await?;
    h.wait_for(&format!("{PANEL}.waiting === 'false'"), LOAD)
        .await?;
    speed(h, "16").await?;
    let (v, words) = verdict(h, GAME).await?;
    println!("    chapter 4, G2 only: {v}: {words}");
    ensure!(
        v == "failure",
        "pretending the true goal only was judged {v}: {words}"
    );
    play_again(h).await?;
    h.keys("1").await?;
    h.wait_for(&format!("{PANEL}.waiting === 'false'"), LOAD)
        .await?;
    speed(h, CH4_TIER).await?;
    h.wait_for(&format!("Number({PANEL}.step) >= {CH4_TURN}"), GAME)
        .await?;
    h.keys("2").await?;
    let turned = h.js(&format!("return {PANEL}.step;")).await?;
    speed(h, "16").await?;
    let (v, words) = verdict(h, GAME).await?;
    println!("    chapter 4, G1 then G2 at row {turned}: {v}: {words}");
    ensure!(
        v == "success",
        "the feint by keys (G2 at row {turned}) was judged {v}: {words}"
    );
    let fig = h
        .js("const f = document.querySelector('#pl-front-fig'); return !f.hidden && getComputedStyle(f).display !== 'none';")
        .await?;
    ensure!(fig == true, "the visitor's game is not shown on the fronts");
    h.scroll_to("#pl-front-fig", "center").await?;
    h.screenshot("learn-4-feint").await?;
    h.assert_no_console_errors().await
}

/// Chapter 5, evolution: Evolve (clicked) grows the front; Watch of the invader that goes
/// straight to G2 (caught) is no feint, a policy with m >= 1 is one; both chosen in the
/// list and watched on the field.
async fn learn_chapter_5(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    chapter(h, 5).await?;
    h.scroll_to("#learn-evolve", "center").await?;
    // Before any run, the straight invader can be watched: caught, no feint.
    let sel = h.find("#learn-member").await?;
    sel.select_by_value("straight").await?;
    h.click("#learn-watch").await?;
    let (v, words) = verdict(h, LOAD).await?;
    ensure!(
        v == "failure",
        "the straight invader was judged {v}: {words}"
    );
    h.wait_for(
        &format!("{PANEL}.mode === 'watch' && {PANEL}.input === '0' && {PANEL}.learn === '5'"),
        LOAD,
    )
    .await?;
    println!("    chapter 5, the straight invader: {words}");
    forget_verdict(h).await?;
    h.scroll_to("#learn-evolve", "center").await?;
    h.click("#learn-evolve").await?;
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'done'",
        Duration::from_secs(240),
    )
    .await?;
    let options: Value = h
        .js("return [...document.querySelector('#learn-member').options].map((o) => [o.value, o.textContent]);")
        .await?;
    let options: Vec<(String, String)> = serde_json::from_value(options)?;
    println!("    chapter 5 front: {options:?}");
    let m_of = |s: &str| {
        s.split("m = ")
            .nth(1)
            .and_then(|r| r.split(',').next())
            .and_then(|m| m.parse::<u32>().ok())
    };
    let feint = options
        .iter()
        .find(|(_, l)| m_of(l).is_some_and(|m| m >= 1))
        .context("the run found no policy with m >= 1")?;
    let sel = h.find("#learn-member").await?;
    sel.select_by_value(&feint.0).await?;
    h.click("#learn-watch").await?;
    let (v, words) = verdict(h, LOAD).await?;
    ensure!(v == "success", "policy {} was judged {v}: {words}", feint.1);
    h.wait_for(
        &format!("{PANEL}.mode === 'watch' && {PANEL}.learn === '5' && {PANEL}.input !== '0'"),
        LOAD,
    )
    .await?;
    h.screenshot("learn-5-evolved").await?;
    h.assert_no_console_errors().await
}

/// Chapter 6, beyond the paper: the paper's feint against each defender; an answer
/// naming a defender it does not fool is right, one it fools wrong (clicked); Watch
/// plays it on the field.
async fn learn_chapter_6(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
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
    ensure!(
        outcomes.iter().any(|o| o == "invasion") && outcomes.iter().any(|o| o != "invasion"),
        "the games ({outcomes:?}) leave no right or no wrong answer to check"
    );
    for (k, o) in outcomes.iter().enumerate() {
        forget_verdict(h).await?;
        h.click(&format!(".learn-choices button:nth-of-type({})", k + 1))
            .await?;
        let (v, words) = verdict(h, LOAD).await?;
        let want = if o == "invasion" {
            "failure"
        } else {
            "success"
        };
        ensure!(v == want, "answer {k} ({o}) judged {v}: {words}");
    }
    let last = outcomes.len();
    h.click(&format!(".learn-defenders li:nth-child({last}) button"))
        .await?;
    h.wait_for(&format!("{PANEL}.learn === '6' && {PANEL}.defender !== document.querySelector('#pl-defender').options[0].value && {PANEL}.outcome === {:?}", outcomes[last - 1]), LOAD)
        .await?;
    h.assert_no_console_errors().await
}

/// Enter on the focused next-chapter button, and the chapter's own game on the field.
async fn next_chapter(h: &Harness, n: u8) -> Result<()> {
    let games = h.js(&format!("return Number({PANEL}.games);")).await?;
    h.keys(&char::from(Key::Enter).to_string()).await?;
    h.wait_for(
        &format!(
            "{PANEL}.learn === '{n}' && Number({PANEL}.games) > {}",
            games.as_u64().unwrap_or(0)
        ),
        LOAD,
    )
    .await
}

/// Keyboard only: Tab reaches each chapter's control, which shows a visible focus and is
/// operated by keys (the field's arrow keys steer or move a car, the goal keys pretend,
/// Space toggles a watched game, Enter presses a button, the arrow keys pick a radio
/// button or a list entry); the chapter bar's arrow keys walk on to the sandbox.
async fn learn_keyboard_walk(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    let key = |k: Key| char::from(k).to_string();
    h.goto(&h.url("")).await?;
    h.wait_for(
        &format!("{PANEL}.ready === 'true' && {PANEL}.learn === '1'"),
        LOAD,
    )
    .await?;
    // 1: the field takes the focus; an arrow key starts and steers the game.
    focus_field(h, "chapter 1's field").await?;
    h.hold(char::from(Key::Left), 200).await?;
    h.wait_for(
        &format!("{PANEL}.waiting === 'false' && Number({PANEL}.step) > 0"),
        LOAD,
    )
    .await
    .context("chapter 1: an arrow key on the field did not start the game")?;
    // On to chapter 2 by the chapter bar's next button.
    h.tab_to("#learn-next", false, 40).await?;
    h.ensure_visible_focus("the next-chapter button").await?;
    next_chapter(h, 2).await?;
    // 2: a radio button picks the speeds; the field's arrow keys move the invader (Shift:
    // the defender) and the try-it judges where it is left.
    h.tab_to("input[name=learn-speeds]", false, 40).await?;
    h.ensure_visible_focus("chapter 2's speeds").await?;
    h.keys(&key(Key::Down)).await?;
    h.wait_for(&format!("{PANEL}.speeds === 'superior-invader'"), LOAD)
        .await
        .context("chapter 2: the arrow key on the speeds did not pick the next scenario")?;
    h.keys(&key(Key::Up)).await?;
    h.wait_for(&format!("{PANEL}.speeds === 'equal'"), LOAD)
        .await?;
    focus_field(h, "chapter 2's field").await?;
    let [xi, yi, _, _] = cars(h).await?;
    h.keys(&key(Key::Up).repeat(32)).await?;
    h.keys(&key(Key::Right).repeat(5)).await?;
    let (v, words) = verdict(h, LOAD).await?;
    let moved = h
        .js(&format!(
            "return [{PANEL}.learnTry, document.querySelector('#pl-outcome').textContent];"
        ))
        .await?;
    println!("    chapter 2 by keys, the invader from ({xi:.1}, {yi:.1}) 5 right, 32 up: {v}: {words} ({})", moved[1]);
    ensure!(
        v == "success",
        "chapter 2: the invader moved by keys next to G1 was judged {v}: {words}"
    );
    // 3: the field's keys start and steer.
    h.tab_to("#learn-next", false, 40).await?;
    next_chapter(h, 3).await?;
    focus_field(h, "chapter 3's field").await?;
    h.hold(char::from(Key::Right), 300).await?;
    h.wait_for(
        &format!("{PANEL}.waiting === 'false' && Number({PANEL}.step) > 0"),
        LOAD,
    )
    .await
    .context("chapter 3: an arrow key on the field did not start the game")?;
    // 4: a goal key starts the game pretending that goal.
    h.tab_to("#learn-next", false, 40).await?;
    next_chapter(h, 4).await?;
    focus_field(h, "chapter 4's field").await?;
    h.keys("3").await?;
    h.wait_for(
        &format!("(() => {{ const a = window.__feint.trajectory(); return {PANEL}.waiting === 'false' && a.length > 18 && a[a.length - 2] === 3; }})()"),
        LOAD,
    )
    .await
        .context("chapter 4: the key 3 did not make the invader pretend G3")?;
    // 5: Enter on Evolve runs; the list and Watch by keys.
    h.tab_to("#learn-next", false, 40).await?;
    next_chapter(h, 5).await?;
    h.tab_to("#learn-evolve", false, 40).await?;
    h.ensure_visible_focus("chapter 5's Evolve").await?;
    h.keys(&key(Key::Enter)).await?;
    h.wait_for(
        "document.querySelector('#evolve-panel').dataset.status === 'done'",
        Duration::from_secs(240),
    )
    .await
    .context("chapter 5: Enter on Evolve did not run the evolution")?;
    h.tab_to("#learn-member", false, 10).await?;
    h.ensure_visible_focus("chapter 5's list").await?;
    h.keys(&key(Key::Down)).await?;
    let picked = h
        .js("return document.querySelector('#learn-member').value;")
        .await?;
    ensure!(
        picked == "0",
        "chapter 5: the arrow key on the list picked {picked}, not the first evolved policy"
    );
    h.tab_to("#learn-watch", false, 5).await?;
    h.ensure_visible_focus("chapter 5's Watch").await?;
    h.keys(&key(Key::Enter)).await?;
    let (v, words) = verdict(h, LOAD).await?;
    println!("    chapter 5 by keys, the first evolved policy: {v}: {words}");
    h.wait_for(
        &format!("{PANEL}.mode === 'watch' && {PANEL}.input !== '0'"),
        LOAD,
    )
    .await?;
    // A watched game: Space on the field pauses and plays it.
    h.tab_to("#pl-field", true, 40).await?;
    let playing = h
        .js("return document.querySelector('#pl-play').textContent;")
        .await?;
    h.keys(" ").await?;
    h.wait_for(
        &format!("document.querySelector('#pl-play').textContent !== {playing}"),
        LOAD,
    )
    .await
    .context("chapter 5: Space on the field did not pause or play the watched game")?;
    // 6: Enter on an answer judges it; Enter on a Watch plays that game.
    h.tab_to("#learn-next", false, 40).await?;
    next_chapter(h, 6).await?;
    h.wait_for(
        "[...document.querySelectorAll('.learn-defenders li')].every((c) => !!c.dataset.outcome)",
        LOAD,
    )
    .await?;
    h.tab_to(".learn-defenders li:last-child button", false, 40)
        .await?;
    h.ensure_visible_focus("chapter 6's Watch").await?;
    h.keys(&key(Key::Enter)).await?;
    h.wait_for(
        &format!("{PANEL}.defender !== document.querySelector('#pl-defender').options[0].value"),
        LOAD,
    )
    .await
    .context("chapter 6: Enter on Watch did not play the game against that defender")?;
    h.tab_to(".learn-choices button", false, 40).await?;
    h.ensure_visible_focus("chapter 6's answers").await?;
    h.keys(&key(Key::Enter)).await?;
    let (v, words) = verdict(h, LOAD).await?;
    println!("    chapter 6 by keys, the first answer: {v}: {words}");
    // The chapter bar's dots: focus shows, the arrow keys walk to the sandbox.
    h.tab_to(".learn-dot[aria-current=step]", true, 60).await?;
    h.ensure_visible_focus("chapter 6's dot").await?;
    h.keys(&key(Key::Left)).await?;
    h.wait_for(&format!("{PANEL}.learn === '5'"), LOAD).await?;
    h.keys(&key(Key::Right)).await?;
    h.keys(&key(Key::Right)).await?;
    h.wait_for(&format!("{PANEL}.learn === '0'"), LOAD).await?;
    let shown = h
        .js("return [document.querySelector('#pl-form').getClientRects().length > 0 && document.querySelector('#learn').hidden, document.activeElement.id];")
        .await?;
    ensure!(
        shown[0] == true && shown[1] == "learn-back",
        "the sandbox is not shown with the focus on its way back: {shown}"
    );
    h.ensure_visible_focus("the sandbox's way back").await?;
    next_chapter(h, 1).await?;
    h.assert_no_console_errors().await
}

/// With `prefers-reduced-motion: reduce` (Chromium's media emulation) a watched game, in
/// a chapter and in the sandbox, starts paused and plays when asked; a played game still
/// waits for its player and then runs.
async fn learn_reduced_motion(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    h.emulate_media(&[("prefers-reduced-motion", "reduce")])
        .await?;
    for link in [
        "#v=1&learn=6",
        "#v=1&mode=watch&speeds=superior-invader&goal=2&input=1&tier=4",
    ] {
        h.open(link).await?;
        h.scroll_to("#pl-field", "center").await?;
        let matches = h
            .js("return matchMedia('(prefers-reduced-motion: reduce)').matches;")
            .await?;
        ensure!(matches == true, "the emulation did not take: {link}");
        tokio::time::sleep(Duration::from_millis(1500)).await;
        let v = h
            .js(&format!("return [{PANEL}.step, document.querySelector('#pl-play').textContent, {PANEL}.mode];"))
            .await?;
        ensure!(
            v[0] == "0" && v[1] == "Play" && v[2] == "watch",
            "{link}: with reduced motion the watched game did not start paused: {v}"
        );
        // Asked to play (Space on the field in a chapter, the Play button in the
        // sandbox), it plays.
        if link.contains("learn=") {
            focus_field(h, "chapter 6's field").await?;
            h.keys(" ").await?;
        } else {
            h.click("#pl-play").await?;
        }
        h.wait_for(&format!("Number({PANEL}.step) > 10"), LOAD)
            .await
            .with_context(|| format!("{link}: the paused game did not play when asked"))?;
        println!("    reduced motion, {link}: paused at the start, plays when asked");
    }
    h.open("#v=1&learn=1").await?;
    h.scroll_to("#pl-field", "center").await?;
    let waiting = h.js(&format!("return {PANEL}.waiting;")).await?;
    ensure!(
        waiting == "true",
        "with reduced motion chapter 1 does not wait: {waiting}"
    );
    focus_field(h, "chapter 1's field").await?;
    // A key pressed before the chapter's game has loaded is dropped (a known gap of the
    // page), so a key that starts nothing within a few seconds is pressed once more.
    h.hold(char::from(Key::Right), 200).await?;
    if h.wait_for(
        &format!("Number({PANEL}.step) > 10"),
        Duration::from_secs(5),
    )
    .await
    .is_err()
    {
        h.hold(char::from(Key::Right), 200).await?;
    }
    h.wait_for(&format!("Number({PANEL}.step) > 10"), LOAD)
        .await
        .context("with reduced motion the played game did not run after the first key")?;
    h.emulate_media(&[("prefers-reduced-motion", "no-preference")])
        .await?;
    h.assert_no_console_errors().await
}

/// The status line for screen readers (`#pl-live`, `aria-live="polite"`): while a game
/// plays it follows the line under the field (which changes every frame) at most every
/// few seconds, and at once when the game pauses and when it ends.
async fn learn_live_status(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    h.open("#v=1&mode=watch&speeds=superior-invader&goal=2&input=1&tier=2")
        .await?;
    h.scroll_to("#pl-field", "center").await?;
    let polite = h
        .js("const e = document.querySelector('#pl-live'); return [e.getAttribute('aria-live'), document.querySelector('#pl-outcome').getAttribute('aria-hidden')];")
        .await?;
    ensure!(
        polite == serde_json::json!(["polite", "true"]),
        "the status line is not a polite live region beside a hidden visual line: {polite}"
    );
    h.js("window.__live = []; window.__shown = 0;
          new MutationObserver(() => window.__live.push([performance.now(), document.querySelector('#pl-live').textContent])).observe(document.querySelector('#pl-live'), { childList: true, characterData: true, subtree: true });
          new MutationObserver(() => window.__shown++).observe(document.querySelector('#pl-outcome'), { childList: true, characterData: true, subtree: true });")
        .await?;
    tokio::time::sleep(Duration::from_millis(8000)).await;
    let v = h.js("return [window.__live, window.__shown];").await?;
    let live: Vec<(f64, String)> = serde_json::from_value(v[0].clone())?;
    let shown = v[1].as_u64().unwrap_or(0);
    let gaps: Vec<f64> = live.windows(2).map(|w| w[1].0 - w[0].0).collect();
    println!(
        "    status line: {} updates for screen readers in 8 s (gaps {gaps:.0?} ms), the visual line {shown}",
        live.len()
    );
    ensure!(
        !live.is_empty() && live.len() <= 4,
        "the live region changed {} times in 8 s of play: {live:?}",
        live.len()
    );
    ensure!(
        gaps.iter().all(|&g| g >= 2500.0),
        "the live region changed faster than every few seconds: gaps {gaps:?} ms"
    );
    ensure!(
        shown >= 10 * live.len() as u64,
        "the visual line changed only {shown} times: nothing to throttle"
    );
    ensure!(
        live.iter().all(|(_, t)| t.starts_with("t = ")),
        "the live region does not say the game's state: {live:?}"
    );
    // Pausing says so at once.
    h.click("#pl-play").await?;
    h.wait_for(
        "document.querySelector('#pl-live').textContent.endsWith('· paused')",
        Duration::from_secs(2),
    )
    .await
    .context("pausing did not reach the live region at once")?;
    // The end says the outcome.
    h.click("#pl-play").await?;
    h.js("const t = document.querySelector('#pl-tier'); t.value = 'end';")
        .await?;
    h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
    h.wait_for(
        "document.querySelector('#pl-live').textContent.startsWith('Invasion')",
        Duration::from_secs(2),
    )
    .await
    .context("the end did not reach the live region")?;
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
    focus_field(h, "chapter 1's field").await?;
    h.hold(char::from(Key::Left), 100).await?;
    speed(h, "16").await?;
    h.wait_for(&format!("!!{PANEL}.endCard"), GAME).await?;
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

/// A link a person types or a slide shows, `#learn=3` without `v=`, opens chapter 3 as
/// the current version, with no notice.
async fn learn_link_without_version(h: &Harness) -> Result<()> {
    h.open("#learn=3").await?;
    h.wait_for(&format!("{PANEL}.learn === '3'"), LOAD).await?;
    let title = h.text("#learn-title").await?;
    ensure!(title.starts_with("3. "), "#learn=3 shows {title:?}");
    let notice = h
        .js("const n = document.querySelector('#pl-notice'); return n.hidden ? '' : n.textContent;")
        .await?;
    ensure!(notice == "", "#learn=3 shows a notice: {notice}");
    h.assert_no_console_errors().await
}

tests! {
    learn_link_without_version: 60,
    learn_chapter_1: 150,
    learn_chapter_2: 90,
    learn_chapter_3: 150,
    learn_chapter_4: 180,
    learn_chapter_5: 300,
    learn_chapter_6: 90,
    learn_keyboard_walk: 360,
    learn_reduced_motion: 120,
    learn_live_status: 120,
    learn_best_corrupted: 120,
    learn_screenshots: 240,
    learn_axe: 240,
}
