//! End-to-end tests of the watch and play panel (`www/play/play.js`,
//! `#play-panel`). The page's side of the contract is commented at the top of play.js:
//! `#play-panel`'s dataset (`ready`, `mode`, `speeds`, `goal`, `input`, `member`, `step`,
//! `steps`, `games`, `outcome`, `goalChanges`, `firstFrameMs`, `frameMs`, `drawMs`) and
//! `window.__feint.trajectory()`.

use std::time::Duration;

use anyhow::{ensure, Context, Result};
use fantoccini::actions::{InputSource, PointerAction, TouchActions};
use fantoccini::key::Key;
use serde_json::{json, Value};

use super::{native_json, Harness, Test, TestFuture, LOAD, PANEL};

async fn print_timing(h: &Harness) -> Result<()> {
    let t = h
        .js(&format!(
            "return [{PANEL}.firstFrameMs, {PANEL}.frameMs, {PANEL}.drawMs, document.body.dataset.firstFrameMs, {PANEL}.computeMs];"
        ))
        .await?;
    println!(
        "    watch panel: first frame at {} ms after navigation (the page's: {} ms), mean frame interval while playing {} ms, mean draw {} ms, the whole game computed in {} ms",
        t[0].as_str().unwrap_or("?"),
        t[3].as_str().unwrap_or("?"),
        t[1].as_str().unwrap_or("?"),
        t[2].as_str().unwrap_or("?"),
        t[4].as_str().unwrap_or("?")
    );
    Ok(())
}

/// A deceptive case (faster invader, G2, input set 1, the Table 3 member) ends in an
/// invasion, read from the page; scrubbing the timeline moves the replay.
async fn watch_deceptive_invades(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    h.open_panel().await?;
    h.choose(&[
        ("mode", "watch"),
        ("speeds", "superior-invader"),
        ("goal", "2"),
        ("input", "1"),
        ("tier", "8"),
    ])
    .await?;
    h.wait_for(&format!("Number({PANEL}.step) > 80"), LOAD)
        .await?;
    h.screenshot("play-watch-deceptive-mid").await?;
    h.wait_for(&format!("{PANEL}.outcome === 'invasion'"), LOAD)
        .await?;
    let text = h.text("#pl-outcome").await?;
    ensure!(
        text.starts_with("Invasion"),
        "#pl-outcome does not say invasion: {text:?}"
    );
    let member = h.js(&format!("return {PANEL}.member;")).await?;
    let label = h.text("#pl-member").await?;
    ensure!(
        label.contains("(Table 3)"),
        "the member list does not mark the Table 3 selection: {label:?}"
    );
    println!(
        "    Table 3 member #{}: {text}",
        member.as_str().unwrap_or("?")
    );
    h.screenshot("play-watch-deceptive-end").await?;
    print_timing(h).await?;
    // Scrub: a pointer down at the middle of the timeline shows the middle of the game.
    let v = h
        .js(&format!(
            "const c = document.querySelector('#pl-timeline'); const r = c.getBoundingClientRect();
             const x = r.left + 34 + (r.width - 46) * 0.5, y = r.top + r.height / 2;
             c.dispatchEvent(new PointerEvent('pointerdown', {{ clientX: x, clientY: y, pointerId: 7, bubbles: true }}));
             c.dispatchEvent(new PointerEvent('pointerup', {{ clientX: x, clientY: y, pointerId: 7, bubbles: true }}));
             return [Number({PANEL}.steps)];"
        ))
        .await?;
    let steps = v[0].as_f64().unwrap_or(0.0);
    h.wait_for(
        &format!(
            "Math.abs(Number({PANEL}.step) - {}) <= 2 && !{PANEL}.outcome",
            (steps - 1.0) / 2.0
        ),
        LOAD,
    )
    .await?;
    h.screenshot("play-watch-scrubbed").await?;
    h.assert_no_console_errors().await
}

/// The non-deceptive invader is captured; at 390 x 844 the panel fits without
/// horizontal scrolling.
async fn watch_non_deceptive_captured_narrow(h: &Harness) -> Result<()> {
    h.set_viewport(390, 844).await?;
    h.open_panel().await?;
    h.choose(&[
        ("mode", "watch"),
        ("speeds", "equal"),
        ("goal", "1"),
        ("input", "0"),
        ("tier", "16"),
    ])
    .await?;
    h.wait_for(&format!("{PANEL}.outcome === 'capture'"), LOAD)
        .await?;
    let text = h.text("#pl-outcome").await?;
    ensure!(
        text.starts_with("Capture"),
        "#pl-outcome does not say capture: {text:?}"
    );
    h.ensure_fits(280.0).await?;
    h.scroll_to("#pl-field", "start").await?;
    h.screenshot("play-watch-captured-390x844").await?;
    h.assert_no_console_errors().await
}

/// The browser's watched trajectory equals `feint play --json` bit for bit (every value of
/// every row) for a sample of cases: Table 3 members, other members, non-deceptive.
async fn watch_matches_native_play(h: &Harness) -> Result<()> {
    h.open_panel().await?;
    // (speeds, goal, input (0 = non-deceptive), member or None for the Table 3 selection)
    let cases: [(&str, u8, u8, Option<usize>); 6] = [
        ("superior-invader", 2, 1, None),
        ("superior-invader", 3, 2, Some(0)),
        ("equal", 1, 3, None),
        ("superior-invader", 1, 3, Some(3)),
        ("superior-defender", 2, 1, Some(0)),
        ("equal", 3, 0, None),
    ];
    for (speeds, goal, input, member) in cases {
        let (g, i) = (goal.to_string(), input.to_string());
        h.choose(&[
            ("mode", "watch"),
            ("tier", "end"),
            ("speeds", speeds),
            ("goal", &g),
            ("input", &i),
        ])
        .await?;
        let mut args = vec![
            "--speeds".to_string(),
            speeds.to_string(),
            "--goal".into(),
            g.clone(),
        ];
        if input == 0 {
            args.push("--non-deceptive".into());
        } else {
            args.extend(["--input".into(), i.clone()]);
        }
        if let Some(k) = member {
            h.choose(&[("member", &k.to_string())]).await?;
            args.extend(["--member".into(), k.to_string()]);
        }
        h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        h.same_as_native_play(&argv).await?;
    }
    h.assert_no_console_errors().await
}

/// Play mode, steering with real key events (held arrow keys) until the game ends; the
/// result is placed on the front chart.
async fn play_steer_with_keys(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    h.open_panel().await?;
    h.choose(&[
        ("mode", "steer"),
        ("speeds", "equal"),
        ("goal", "3"),
        ("tier", "8"),
    ])
    .await?;
    h.js("document.querySelector('#pl-field').focus();").await?;
    let mut rounds = 0;
    while h
        .js(&format!("return !{PANEL}.outcome;"))
        .await?
        .as_bool()
        .unwrap_or(false)
    {
        ensure!(rounds < 60, "the steered game did not end");
        let key = if rounds % 2 == 0 {
            Key::Left
        } else {
            Key::Right
        };
        h.hold(char::from(key), 400).await?;
        rounds += 1;
        if rounds == 2 {
            h.screenshot("play-steer-mid").await?;
        }
    }
    let outcome = h.js(&format!("return {PANEL}.outcome;")).await?;
    let text = h.text("#pl-outcome").await?;
    ensure!(
        text.contains("Goal changes m ="),
        "#pl-outcome lacks m: {text:?}"
    );
    let fig = h
        .js("return !document.querySelector('#pl-front-fig').hidden;")
        .await?;
    ensure!(fig == true, "the front chart is not shown at the end");
    println!("    steered game: {outcome} after {rounds} key holds: {text}");
    h.scroll_to("#pl-front-fig", "center").await?;
    h.screenshot("play-steer-end").await?;
    h.assert_no_console_errors().await
}

/// Be the HLP: goal keys change the pretended goal (m counts them) until the game ends.
async fn play_hlp_with_goal_keys(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    h.open_panel().await?;
    h.choose(&[
        ("mode", "hlp"),
        ("speeds", "superior-invader"),
        ("goal", "2"),
        ("tier", "4"),
    ])
    .await?;
    h.js("document.querySelector('#pl-field').focus();").await?;
    for k in ['3', '1', '2'] {
        h.hold(k, 50).await?;
        h.wait_for(
            &format!(
                "(() => {{ const d = {PANEL}; return !!d.outcome || Number(d.step) > 0; }})()"
            ),
            LOAD,
        )
        .await?;
        tokio::time::sleep(Duration::from_millis(700)).await;
    }
    h.screenshot("play-hlp-mid").await?;
    h.js("document.querySelector('#pl-tier').value = '16';")
        .await?;
    h.wait_for(&format!("!!{PANEL}.outcome"), Duration::from_secs(60))
        .await?;
    let m = h
        .js(&format!("return Number({PANEL}.goalChanges);"))
        .await?;
    let m = m.as_u64().unwrap_or(0);
    ensure!(
        m >= 1,
        "the goal keys changed no goal (m = {m}): {}",
        h.text("#pl-outcome").await?
    );
    println!("    be-the-HLP game: {}", h.text("#pl-outcome").await?);
    h.screenshot("play-hlp-end").await?;
    h.assert_no_console_errors().await
}

/// The selectors and dataset that make up the panel's view.
const VIEW: &str = "const d = document.querySelector('#play-panel').dataset; const v = (id) => document.querySelector('#pl-' + id).value;
  return { mode: v('mode'), speeds: v('speeds'), goal: v('goal'), input: v('input'), member: v('member'), tier: v('tier'), shownMember: d.member, rules: document.querySelector('#pl-rules').checked, shownRules: d.rules || '', hash: location.hash };";

/// A link opens the view it names; the page's own link (after load) opens the same view
/// again; bad values give a visible notice and the defaults.
async fn url_state_round_trip(h: &Harness) -> Result<()> {
    let link =
        "#v=1&mode=watch&speeds=superior-invader&goal=1&input=3&member=2&tier=16&seed=1&show=rules";
    h.goto(&h.url(link)).await?;
    h.wait_for(&format!("{PANEL}.ready === 'true' && !!{PANEL}.hash"), LOAD)
        .await?;
    let a = h.js(VIEW).await?;
    for (k, want) in [
        ("mode", "watch"),
        ("speeds", "superior-invader"),
        ("goal", "1"),
        ("input", "3"),
        ("member", "2"),
        ("tier", "16"),
        ("shownMember", "2"),
    ] {
        ensure!(a[k] == want, "{k}: the view is {a}, the link said {want}");
    }
    ensure!(
        a["rules"] == true && a["shownRules"] == "16,16,16",
        "show=rules did not turn the rules overlay on: {a}"
    );
    let hash = a["hash"].as_str().unwrap_or_default().to_string();
    ensure!(hash.starts_with("#v=1&"), "the page's hash is {hash:?}");
    // Open the page's own link in a fresh load: the same view.
    h.open(&hash).await?;
    h.wait_for(&format!("!!{PANEL}.hash"), LOAD).await?;
    let b = h.js(VIEW).await?;
    ensure!(a == b, "the round trip changed the view: {a} then {b}");
    h.ensure_copy_link(&hash).await?;
    // Bad values: a visible notice, defaults, no error.
    h.open("#v=1&speeds=warp&goal=9&member=99999&bogus=%3Cb%3E")
        .await?;
    let notice = h.shown_text("#pl-notice").await?;
    ensure!(
        notice.contains("speeds") && notice.contains("goal") && notice.contains("unknown setting"),
        "no visible notice for the bad link: {notice:?}"
    );
    let c = h.js(VIEW).await?;
    ensure!(
        c["speeds"] == "superior-invader" && c["goal"] == "2",
        "bad values did not fall back to the defaults: {c}"
    );
    h.scroll_to("#play-panel", "start").await?;
    h.screenshot("play-url-bad-link").await?;
    h.assert_no_console_errors().await
}

/// An embed link hides the page around the panel and the controls named in `hide=`;
/// "Copy embed code" gives a lazy, sandboxed iframe.
async fn embed_with_hidden_controls(h: &Harness) -> Result<()> {
    h.set_viewport(760, 900).await?;
    h.open_panel().await?;
    h.click("#pl-copy-embed").await?;
    let code = h.js(&format!("return {PANEL}.shared;")).await?;
    let code = code.as_str().unwrap_or_default().to_string();
    ensure!(
        code.starts_with("<iframe ")
            && code.contains("loading=\"lazy\"")
            && code.contains("sandbox=\"")
            && code.contains("hide=page"),
        "embed code: {code}"
    );
    h.open("#v=1&mode=watch&speeds=equal&goal=1&input=1&tier=8&hide=controls,page")
        .await?;
    let v = h
        .js("const shown = (s) => { const e = document.querySelector(s); return !!e && e.getClientRects().length > 0; };
             return { form: shown('#pl-form'), buttons: shown('.pl-buttons'), header: shown('header'), evolve: shown('#evolve-panel'), field: shown('#pl-field'), timeline: shown('#pl-timeline'), legend: shown('#pl-legend') };")
        .await?;
    ensure!(
        v["form"] == false && v["buttons"] == false && v["header"] == false && v["evolve"] == false,
        "hidden parts are shown: {v}"
    );
    ensure!(
        v["field"] == true && v["timeline"] == true && v["legend"] == true,
        "parts that are not hidden are missing: {v}"
    );
    h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
    // One field only: nothing else on the page plays unseen behind the embed.
    let fields = h
        .js("return document.querySelectorAll('canvas#field').length;")
        .await?;
    ensure!(fields == 0, "a second game field is on the page: {fields}");
    h.screenshot("play-embed-hidden-controls").await?;
    h.assert_no_console_errors().await
}

/// The rules-firing overlay: with `#pl-rules` checked, each controller's 16 firing rules
/// are drawn (invader LLP, defender LLP, and the HLP when there is one), they change as
/// the replay moves, and the panel still fits a phone.
async fn rules_overlay_explains_controllers(h: &Harness) -> Result<()> {
    h.set_viewport(1280, 900).await?;
    h.open_panel().await?;
    h.choose(&[
        ("mode", "watch"),
        ("speeds", "superior-invader"),
        ("goal", "1"),
        ("input", "1"),
        ("tier", "4"),
    ])
    .await?;
    h.click("#pl-rules").await?;
    h.wait_for(&format!("{PANEL}.rules === '16,16,16'"), LOAD)
        .await?;
    // The map is drawn: many distinct colours (consequent heat maps + firing cells).
    let sig = "const c = document.querySelector('#pl-rules-map'); const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
         const seen = new Set(); let h = 0; for (let i = 0; i < d.length; i += 16) { seen.add((d[i] << 16) | (d[i+1] << 8) | d[i+2]); h = (h * 31 + d[i] + d[i+1] * 7 + d[i+2] * 13) >>> 0; }
         return [seen.size, h, c.getBoundingClientRect().height];";
    let a = h.js(sig).await?;
    let colours = a[0].as_u64().unwrap_or(0);
    ensure!(
        colours > 50,
        "the rules map has only {colours} distinct colours"
    );
    h.wait_for(&format!("Number({PANEL}.step) > 60"), LOAD)
        .await?;
    h.click("#pl-play").await?; // pause so the screenshot shows one instant
    h.scroll_to("#pl-rules-fig", "center").await?;
    h.screenshot("play-rules-overlay").await?;
    // What the overlay drew is the core's explanation of that instant, bit for bit the one
    // `feint explain --json` prints natively.
    let page = h
        .js(&format!(
            "return [Number({PANEL}.step), window.__feint.rules()];"
        ))
        .await?;
    let step = page[0].as_u64().context("no step")?;
    let t = format!("{:.1}", step as f64 / 10.0);
    let native = native_json(&[
        "explain",
        "--speeds",
        "superior-invader",
        "--goal",
        "1",
        "--input",
        "1",
        "--t",
        &t,
    ])?;
    let mut want = Vec::new();
    for c in native["controllers"].as_array().context("controllers")? {
        want.extend(c["inputs"].as_array().context("inputs")?.iter().cloned());
        want.push(c["output"].clone());
        let rules = c["rules"].as_array().context("rules")?;
        want.push(json!(rules.len()));
        for r in rules {
            want.extend([r["rule"].clone(), r["phi"].clone(), r["consequent"].clone()]);
        }
    }
    let bits = |v: &[Value]| -> Vec<String> {
        v.iter()
            .map(|x| format!("{:x}", x.as_f64().unwrap_or(f64::NAN).to_bits()))
            .collect()
    };
    let got = page[1]
        .as_array()
        .context("window.__feint.rules() is not an array")?;
    ensure!(
        bits(got) == bits(&want),
        "the rules overlay at step {step} differs from feint explain --t {t}: page {got:?}, native {want:?}"
    );
    println!(
        "    rules at step {step}: {} values equal to feint explain --json bit for bit",
        got.len()
    );
    let b = h.js(sig).await?;
    ensure!(
        a[1] != b[1],
        "the rules map did not change while the game moved"
    );
    // Non-deceptive: no HLP panel.
    h.choose(&[("input", "0")]).await?;
    h.wait_for(&format!("{PANEL}.rules === '16,16'"), LOAD)
        .await?;
    // A phone: the map stacks its panels and the page does not scroll sideways.
    h.set_viewport(390, 844).await?;
    h.choose(&[("input", "2")]).await?;
    h.wait_for(&format!("{PANEL}.rules === '16,16,16'"), LOAD)
        .await?;
    let w = h
        .js("return [document.documentElement.scrollWidth, window.innerWidth];")
        .await?;
    ensure!(
        w[0].as_f64() <= w[1].as_f64(),
        "horizontal scrolling at 390 px with the rules map: {w}"
    );
    h.scroll_to("#pl-rules-fig", "start").await?;
    h.screenshot("play-rules-overlay-narrow").await?;
    // Unchecked: the map goes away.
    h.click("#pl-rules").await?;
    h.wait_for(
        &format!("{PANEL}.rules === undefined && document.querySelector('#pl-rules-fig').hidden"),
        LOAD,
    )
    .await?;
    h.assert_no_console_errors().await
}

/// Steering by touch, as on a phone: a real WebDriver touch pointer (not a synthetic
/// event) held on the field turns the invader toward the finger, and lifting it lets go.
async fn play_steer_with_touch(h: &Harness) -> Result<()> {
    h.set_viewport(390, 844).await?;
    h.open_panel().await?;
    h.choose(&[
        ("mode", "steer"),
        ("speeds", "equal"),
        ("goal", "1"),
        ("tier", "1"),
    ])
    .await?;
    h.scroll_to("#pl-field", "center").await?;
    // The invader starts at (5, 5) heading 45°; touch the field at (45, 5), due east.
    let target = (45.0, 5.0);
    let at = h
        .js(&format!(
            "const r = document.querySelector('#pl-field').getBoundingClientRect(); const m = 22, s = (r.width - 2 * m) / 50;
             return [r.left + m + {} * s, r.top + r.height - m - {} * s];",
            target.0, target.1
        ))
        .await?;
    let (x, y) = (
        at[0].as_f64().unwrap_or(0.0).round(),
        at[1].as_f64().unwrap_or(0.0).round(),
    );
    let error = |rows: &Value| -> Result<(f64, f64)> {
        let r: Vec<f64> = rows
            .as_array()
            .context("__feint.trajectory() is not an array")?
            .iter()
            .filter_map(Value::as_f64)
            .collect();
        ensure!(r.len() >= 9, "no rows yet");
        let k = r.len() - 9;
        let want = (target.1 - r[k + 2]).atan2(target.0 - r[k + 1]);
        let e = want - r[k + 3];
        Ok((r[k], e.sin().atan2(e.cos()).abs()))
    };
    let (_, before) = error(&h.js("return window.__feint.trajectory();").await?)?;
    let touch = TouchActions::new("finger".into())
        .then(PointerAction::MoveTo {
            duration: None,
            x,
            y,
        })
        .then(PointerAction::Down { button: 0 })
        .then(PointerAction::Pause {
            duration: Duration::from_millis(2500),
        })
        .then(PointerAction::Up { button: 0 });
    h.client
        .perform_actions(touch)
        .await
        .context("performing touch actions")?;
    let (t, after) = error(&h.js("return window.__feint.trajectory();").await?)?;
    println!(
        "    touch at field ({}, {}): heading error {before:.3} rad before, {after:.3} rad after holding until t = {t:.1} s",
        target.0, target.1
    );
    ensure!(
        before > 0.6 && after < before / 2.0,
        "the touch did not turn the invader toward the finger: heading error {before:.3} -> {after:.3} rad"
    );
    h.screenshot("play-steer-touch").await?;
    h.assert_no_console_errors().await
}

tests! {
    watch_deceptive_invades: 120,
    watch_non_deceptive_captured_narrow: 90,
    watch_matches_native_play: 240,
    play_steer_with_keys: 150,
    play_hlp_with_goal_keys: 150,
    url_state_round_trip: 150,
    embed_with_hidden_controls: 120,
    rules_overlay_explains_controllers: 150,
    play_steer_with_touch: 120,
}
