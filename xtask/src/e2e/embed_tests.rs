//! The embedding API (`www/embed.js`, the host's side, and `www/play/embed-host.js`, the
//! page's): `mount(element, options)` and the `<feint-playground>` custom element, through
//! `www/embed-demo.html` and through host pages these tests write and serve from other
//! loopback origins (other ports of 127.0.0.1: one origin each), with the message protocol
//! of docs/EMBED.md between them.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use anyhow::{bail, ensure, Context, Result};
use serde_json::Value;

use super::{Harness, Test, TestFuture, SUBPATH};
use crate::serve::{self, Mount};

const LOAD: Duration = Duration::from_secs(60);

/// The host pages' strict policy: nothing inline, no eval of any kind (no
/// `wasm-unsafe-eval`, no `unsafe-eval`), frames only from the origins named.
fn host_csp(frames: &str) -> String {
    format!("default-src 'none'; script-src 'self'; style-src 'self'; img-src data:; frame-src {frames}; base-uri 'none'; form-action 'none'")
}

/// A folder of host pages for `test`, emptied.
fn host_dir(test: &str) -> Result<PathBuf> {
    let dir = crate::wasm::target_dir(&super::workspace_root())
        .join("e2e/hosts")
        .join(test);
    if dir.exists() {
        std::fs::remove_dir_all(&dir)?;
    }
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// Records the embeds' events (`window.__events`), from a file: the host's CSP allows no
/// inline script.
const EVENTS_JS: &str = "window.__events = [];\n\
for (const t of ['feint-ready', 'feint-view', 'feint-outcome', 'feint-error']) {\n\
  document.addEventListener(t, (e) => window.__events.push({ type: t, id: e.target.id, detail: JSON.parse(JSON.stringify(e.detail)) }));\n\
}\n";

/// A host page: the page's error recorder (`www/errors.js` of the folder `www`, so
/// `window.__feint.errors` is the host's too), the events recorder, the element module
/// (`{www}/embed.js`, on the host's own origin), and `body`.
fn host_page(dir: &Path, name: &str, csp: &str, www: &str, body: &str) -> Result<()> {
    std::fs::write(dir.join("events.js"), EVENTS_JS)?;
    let (errors, embed) = (format!("{www}/errors.js"), format!("{www}/embed.js"));
    std::fs::write(
        dir.join(name),
        format!(
            "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <meta http-equiv=\"Content-Security-Policy\" content=\"{csp}\">\n\
             <link rel=\"icon\" href=\"data:,\">\n<title>A host page</title>\n\
             <script src=\"{errors}\"></script>\n<script type=\"module\" src=\"events.js\"></script>\n\
             <script type=\"module\" src=\"{embed}\"></script>\n</head>\n<body>\n{body}\n</body>\n</html>\n"
        ),
    )?;
    Ok(())
}

/// Another loopback origin: a server on another port with `dir` under `/host/` and the
/// e2e site (the playground, and so `embed.js`) under the usual subpath. Its thread ends
/// with the test run.
fn other_origin(dir: &Path) -> Result<String> {
    let site = crate::wasm::target_dir(&super::workspace_root()).join("e2e/site");
    let mounts = vec![
        Mount::new("/host/", dir, None)?,
        Mount::new(SUBPATH, &site, None)?,
    ];
    let addr = serve::spawn(serve::bind(0)?, mounts, false)?;
    Ok(format!("http://{addr}"))
}

/// `script` run inside the iframe matched by `css` (WebDriver switches into it and back).
async fn in_frame(h: &Harness, css: &str, script: &str) -> Result<Value> {
    h.find(css)
        .await?
        .enter_frame()
        .await
        .with_context(|| format!("entering the frame {css}"))?;
    let r = h.js(script).await;
    h.client
        .enter_parent_frame()
        .await
        .context("leaving the frame")?;
    r
}

/// The recorded events of `type` (`feint-outcome`, …), as details.
async fn events(h: &Harness, kind: &str) -> Result<Vec<Value>> {
    let v = h
        .js(&format!(
            "return window.__events.filter((e) => e.type === '{kind}').map((e) => e.detail);"
        ))
        .await?;
    Ok(v.as_array().cloned().unwrap_or_default())
}

/// The playground's step on screen, read inside its frame.
async fn step(h: &Harness, frame: &str) -> Result<i64> {
    let v = in_frame(
        h,
        frame,
        "return Number(document.querySelector('#play-panel').dataset.step);",
    )
    .await?;
    v.as_i64().context("no step on the panel")
}

/// The errors the playground page inside `frame` recorded.
async fn frame_errors(h: &Harness, frame: &str) -> Result<Value> {
    in_frame(
        h,
        frame,
        "return ((window.__feint || {}).errors || []).map(String);",
    )
    .await
}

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

/// A `base` that is not http(s) or relative (`javascript:`, `data:`) makes no iframe, through
/// the element and through `mount()`: the script never runs in the embedding page, the
/// element says why and the console has one error each. Relative and http(s) bases work.
async fn embed_base_refuses_script_urls(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    h.goto(&h.url("www/embed-demo.html")).await?;
    h.wait_for("document.querySelectorAll('iframe').length === 2", LOAD)
        .await?;
    h.js(r#"
        const el = document.createElement('feint-playground');
        el.id = 'xss-el';
        el.setAttribute('base', 'javascript:parent.__feintXss = 1;//');
        document.body.prepend(el);
        const div = document.createElement('div');
        div.id = 'xss-mount';
        document.body.prepend(div);
        const ok = document.createElement('feint-playground');
        ok.id = 'relative-el';
        ok.setAttribute('base', '../index.html');
        ok.setAttribute('height', '50px');
        document.body.append(ok);
        import(new URL('embed.js', location.href).href).then((m) => {
          const r = m.mount(div, { base: 'data:text/html,<script>parent.__feintXss = 2</script>' });
          window.__mounted = {
            iframe: r.iframe === null,
            error: String(r.error && r.error.message),
            https: String(m.checkBase('https://example.org/feint/index.html').href),
            protocolRelative: String(m.checkBase('//example.org/x').protocol),
            vbscript: m.checkBase('vbscript:x') instanceof Error,
          };
        });
        return 0;"#)
        .await?;
    h.wait_for(
        "window.__mounted && document.querySelector('#xss-el .feint-embed-error')",
        LOAD,
    )
    .await?;
    let v = h
        .js(r#"return {
            elFrames: document.querySelectorAll('#xss-el iframe').length,
            mountFrames: document.querySelectorAll('#xss-mount iframe').length,
            elText: document.querySelector('#xss-el').textContent,
            mountText: document.querySelector('#xss-mount').textContent,
            relative: (document.querySelector('#relative-el iframe') || {}).src || null,
            xss: window.__feintXss === undefined ? null : window.__feintXss,
            mounted: window.__mounted,
        };"#)
        .await?;
    ensure!(
        v["xss"].is_null(),
        "script from base ran in the embedding page: {v}"
    );
    ensure!(
        v["elFrames"] == 0 && v["mountFrames"] == 0,
        "a refused base makes no iframe: {v}"
    );
    for key in ["elText", "mountText"] {
        let t = v[key].as_str().unwrap_or_default();
        ensure!(
            t.contains("was refused") && t.contains("only http:, https: and relative URLs"),
            "{key}: the element says why: {v}"
        );
    }
    ensure!(
        v["mounted"]["iframe"] == true && v["mounted"]["vbscript"] == true,
        "mount() returns no iframe and checkBase refuses vbscript: {v}"
    );
    ensure!(
        v["mounted"]["https"] == "https://example.org/feint/index.html"
            && (v["mounted"]["protocolRelative"] == "https:"
                || v["mounted"]["protocolRelative"] == "http:"),
        "http(s) bases are accepted: {v}"
    );
    let rel = v["relative"].as_str().unwrap_or_default();
    ensure!(
        rel.starts_with(&h.url("index.html#v=1")),
        "a relative base resolves against embed.js: {v}"
    );
    h.scroll_to("#xss-el", "start").await?;
    h.screenshot("embed-base-refused").await?;
    h.set_viewport(390, 844).await?;
    h.screenshot("embed-base-refused-390").await?;
    let errors = h.console_errors().await?;
    let refused = errors.iter().filter(|e| e.contains("was refused")).count();
    ensure!(
        refused >= 2 && errors.iter().all(|e| e.contains("was refused")),
        "one console error per refused base and nothing else: {errors:?}"
    );
    Ok(())
}

/// The version the page reports: the crate's.
fn crate_version() -> Result<String> {
    let manifest = std::fs::read_to_string(super::workspace_root().join("Cargo.toml"))?;
    Ok(crate::package::meta(&manifest)?.version)
}

/// The outcome of `feint play ARGS --json`, as the embed's `outcome` names its fields:
/// (outcome, t, m, d).
fn native_outcome(args: &[&str]) -> Result<(String, f64, u64, f64)> {
    let mut argv = vec!["play"];
    argv.extend_from_slice(args);
    let n = super::native_json(&argv)?;
    Ok((
        n["outcome"].as_str().unwrap_or_default().to_string(),
        n["time_s"].as_f64().context("time_s")?,
        n["goal_changes"].as_u64().context("goal_changes")?,
        n["terminal_distance"]
            .as_f64()
            .context("terminal_distance")?,
    ))
}

/// `outcome` (an `outcome` message) is the native game's.
fn ensure_same_outcome(outcome: &Value, native: &(String, f64, u64, f64)) -> Result<()> {
    let (o, t, m, d) = native;
    ensure!(
        outcome["outcome"].as_str() == Some(o.as_str())
            && outcome["t"].as_f64().is_some_and(|x| (x - t).abs() < 1e-9)
            && outcome["m"].as_u64() == Some(*m)
            && outcome["d"].as_f64().map(f64::to_bits) == Some(d.to_bits()),
        "the embed's outcome {outcome} differs from feint play --json: {native:?}"
    );
    Ok(())
}

/// Wait until an event of `kind` past the first `after` matches the JS predicate `pred`
/// (on `d`, its detail); returns its detail.
async fn wait_event(h: &Harness, kind: &str, after: usize, pred: &str) -> Result<Value> {
    let find = format!(
        "window.__events.filter((e) => e.type === '{kind}').slice({after}).map((e) => e.detail).find((d) => {pred})"
    );
    h.wait_for(&format!("!!({find})"), LOAD)
        .await
        .with_context(|| format!("waiting for {kind} with {pred}"))?;
    h.js(&format!("return {find};")).await
}

/// The host page on one origin, the playground on another, and the protocol between them:
/// `feint-ready` with the crate's version and the view; auto-height; `pause()` and `play()`;
/// an attribute changing the view in place (no reload); `setView` to an outcome equal to
/// `feint play --json`; refused views answered with `feint-error`; a host-set height kept.
/// The host's CSP has no `wasm-unsafe-eval` and no `unsafe-eval`.
async fn embed_protocol_across_origins(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    let dir = host_dir("protocol")?;
    let host = other_origin(&dir)?;
    let playground = h.url_at("");
    ensure!(host != playground, "one origin for both: {host}");
    let csp = host_csp(&playground);
    ensure!(!csp.contains("unsafe-eval"), "{csp}");
    host_page(
        &dir,
        "host.html",
        &csp,
        &format!("{SUBPATH}www"),
        &format!(
            r#"<h1>A host page</h1>
<feint-playground id="pg" base="{}" mode="watch" speeds="equal" goal="1" input="0" tier="0.25"></feint-playground>"#,
            h.url("index.html")
        ),
    )?;
    h.goto(&format!("{host}/host/host.html")).await?;
    let ready = wait_event(h, "feint-ready", 0, "true").await?;
    let version = crate_version()?;
    ensure!(
        ready["feint"] == 1
            && ready["version"] == version.as_str()
            && ready["view"]["mode"] == "watch"
            && ready["view"]["speeds"] == "equal"
            && ready["view"]["goal"] == 1
            && ready["view"]["input"] == 0
            && ready["view"]["tier"] == "0.25"
            && ready["view"]["hide"] == serde_json::json!(["page"])
            && ready["notices"] == serde_json::json!([]),
        "ready: {ready}"
    );
    let cross = h
        .js("const f = document.querySelector('#pg iframe'); let blocked = false; try { void f.contentWindow.document.body; } catch { blocked = true; } return [new URL(f.src).origin, blocked, location.origin];")
        .await?;
    ensure!(
        cross[0] == playground.as_str() && cross[1] == true && cross[2] == host.as_str(),
        "two origins, the playground's closed to the host: {cross}"
    );

    // Auto-height: the iframe is as tall as the page inside says it is.
    let frame = "#pg iframe";
    let mut heights = Value::Null;
    for _ in 0..50 {
        let inner = in_frame(
            h,
            frame,
            "return Math.ceil(document.documentElement.getBoundingClientRect().height);",
        )
        .await?;
        let outer = h
            .js("return document.querySelector('#pg iframe').getBoundingClientRect().height;")
            .await?;
        heights = serde_json::json!([inner, outer]);
        if let (Some(i), Some(o)) = (inner.as_f64(), outer.as_f64()) {
            if (i - o).abs() <= 1.0 && o != 900.0 {
                break;
            }
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    let (inner, outer) = (
        heights[0].as_f64().unwrap_or(0.0),
        heights[1].as_f64().unwrap_or(-9.0),
    );
    ensure!(
        (inner - outer).abs() <= 1.0,
        "the iframe's height follows the page's: [page, iframe] = {heights}"
    );

    // pause() and play().
    let s0 = step(h, frame).await?;
    tokio::time::sleep(Duration::from_millis(800)).await;
    let s1 = step(h, frame).await?;
    ensure!(s1 > s0, "the watched game plays: step {s0} then {s1}");
    h.js("document.getElementById('pg').pause(); return 0;")
        .await?;
    tokio::time::sleep(Duration::from_millis(400)).await;
    let p0 = step(h, frame).await?;
    tokio::time::sleep(Duration::from_millis(1000)).await;
    let p1 = step(h, frame).await?;
    ensure!(p0 == p1, "pause() stops the game: step {p0} then {p1}");
    h.js("document.getElementById('pg').play(); return 0;")
        .await?;
    tokio::time::sleep(Duration::from_millis(1000)).await;
    let p2 = step(h, frame).await?;
    ensure!(p2 > p1, "play() goes on: step {p1} then {p2}");

    // An attribute changes the view in place: the same document, one ready.
    in_frame(h, frame, "window.__embedMarker = 42; return 0;").await?;
    let views = events(h, "feint-view").await?.len();
    h.js("document.getElementById('pg').setAttribute('speeds', 'superior-invader'); return 0;")
        .await?;
    wait_event(
        h,
        "feint-view",
        views,
        "d.view.speeds === 'superior-invader'",
    )
    .await?;
    let marker = in_frame(h, frame, "return window.__embedMarker === 42;").await?;
    ensure!(
        marker == true && events(h, "feint-ready").await?.len() == 1,
        "the view changed without reloading the iframe"
    );

    // setView to the end of a watched game: the native game's outcome.
    let outcomes = events(h, "feint-outcome").await?.len();
    h.js("document.getElementById('pg').setView({mode: 'watch', speeds: 'superior-invader', goal: 2, input: 1, tier: 'end'}); return 0;")
        .await?;
    let outcome = wait_event(
        h,
        "feint-outcome",
        outcomes,
        "d.speeds === 'superior-invader' && d.goal === 2 && d.input === 1",
    )
    .await?;
    let native = native_outcome(&[
        "--speeds",
        "superior-invader",
        "--goal",
        "2",
        "--input",
        "1",
    ])?;
    ensure_same_outcome(&outcome, &native)?;
    ensure!(
        outcome["mode"] == "watch"
            && outcome["defender"].is_string()
            && outcome["start"] == "paper"
            && outcome["member"].is_u64(),
        "the outcome names its game: {outcome}"
    );

    // Refused views: the core's parser (a bad value), the element (an unknown key).
    let errors = events(h, "feint-error").await?.len();
    h.js("document.getElementById('pg').setView({goal: 'seven'}); return 0;")
        .await?;
    let refused = wait_event(h, "feint-error", errors, "true").await?;
    ensure!(
        refused["message"]
            .as_str()
            .is_some_and(|m| m.contains("goal") && m.contains("\"seven\"")),
        "a refused set-view says why: {refused}"
    );
    h.js("document.getElementById('pg').setView({colour: 'red'}); return 0;")
        .await?;
    let unknown = wait_event(h, "feint-error", errors + 1, "true").await?;
    ensure!(
        unknown["message"]
            .as_str()
            .is_some_and(|m| m.contains("unknown view key \"colour\"")),
        "an unknown key is refused: {unknown}"
    );
    let speeds = in_frame(
        h,
        frame,
        "return document.querySelector('#play-panel').dataset.hash;",
    )
    .await?;
    ensure!(
        speeds.as_str().is_some_and(|s| s.contains("goal=2")),
        "a refused view changes nothing: {speeds}"
    );

    // A height the host sets is kept.
    h.js("document.getElementById('pg').setAttribute('height', '420px'); return 0;")
        .await?;
    tokio::time::sleep(Duration::from_millis(300)).await;
    let fixed = h
        .js("return document.querySelector('#pg iframe').getBoundingClientRect().height;")
        .await?;
    ensure!(fixed == 420.0, "height=420px: the iframe is {fixed} px");
    h.screenshot("embed-protocol").await?;
    h.set_viewport(390, 844).await?;
    h.screenshot("embed-protocol-390").await?;
    let inside = frame_errors(h, frame).await?;
    ensure!(
        inside == serde_json::json!([]),
        "errors in the playground: {inside}"
    );
    h.assert_no_console_errors().await
}

/// Messages from a third window (on a third origin), and malformed, unknown and oversized
/// messages either way, are ignored and counted, change nothing, and log no error in
/// either page.
async fn embed_ignores_foreign_messages(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 1200).await?;
    let dir = host_dir("foreign")?;
    let host = other_origin(&dir)?;
    let third_dir = host_dir("foreign-third")?;
    std::fs::write(
        third_dir.join("third.html"),
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><link rel=\"icon\" href=\"data:,\"><title>A third page</title></head><body><p>A third page.</p></body></html>\n",
    )?;
    let third = other_origin(&third_dir)?;
    let playground = h.url_at("");
    host_page(
        &dir,
        "host.html",
        &host_csp(&format!("{playground} {third}")),
        &format!("{SUBPATH}www"),
        &format!(
            r#"<feint-playground id="pg" base="{}" mode="watch" speeds="equal" goal="1" input="0" tier="0.25" height="700px"></feint-playground>
<iframe id="third" src="{third}/host/third.html" title="A third page"></iframe>"#,
            h.url("index.html")
        ),
    )?;
    h.goto(&format!("{host}/host/host.html")).await?;
    wait_event(h, "feint-ready", 0, "true").await?;
    let frame = "#pg iframe";
    h.js("document.getElementById('pg').pause(); return 0;")
        .await?;
    tokio::time::sleep(Duration::from_millis(400)).await;
    let s0 = step(h, frame).await?;
    let counted = "return Number(document.documentElement.dataset.embedIgnored || 0);";
    let (host0, page0) = (
        h.js("return document.getElementById('pg').ignoredMessages;")
            .await?
            .as_u64()
            .unwrap_or(99),
        in_frame(h, frame, counted).await?.as_u64().unwrap_or(99),
    );
    let before = h.js("return window.__events.length;").await?;

    // A third window on a third origin, to the host and to the playground.
    in_frame(h, "#third", "parent.postMessage({feint: 1, type: 'outcome', outcome: 'capture', t: 1, m: 0, d: 1}, '*'); parent.frames[0].postMessage({feint: 1, type: 'play'}, '*'); parent.frames[0].postMessage({feint: 1, type: 'set-view', view: {speeds: 'superior-invader'}}, '*'); return 0;").await?;
    // The host (the right window and origin) with what the playground must refuse.
    h.js("const f = document.querySelector('#pg iframe'); const w = f.contentWindow, o = new URL(f.src).origin;
          w.postMessage('garbage', o); w.postMessage(null, o); w.postMessage({feint: 1, type: 'explode'}, o);
          w.postMessage({feint: 2, type: 'play'}, o);
          w.postMessage({feint: 1, type: 'set-view', view: {speeds: 'superior-invader'}, pad: 'x'.repeat(100000)}, o);
          return 0;")
        .await?;
    // The playground's window with what the host must refuse.
    in_frame(h, frame, "parent.postMessage('garbage', '*'); parent.postMessage([1, 2], '*'); parent.postMessage({feint: 1, type: 'nope'}, '*'); parent.postMessage({feint: 7, type: 'outcome', outcome: 'capture'}, '*'); parent.postMessage({feint: 1, type: 'view', view: {}, pad: 'x'.repeat(1100000)}, '*'); return 0;").await?;
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let host1 = h
        .js("return document.getElementById('pg').ignoredMessages;")
        .await?
        .as_u64()
        .unwrap_or(0);
    let page1 = in_frame(h, frame, counted).await?.as_u64().unwrap_or(0);
    ensure!(
        host1 - host0 == 6,
        "the element ignored {} messages, not the 6 sent (1 from the third window, 5 malformed from its iframe)",
        host1 - host0
    );
    ensure!(
        page1 - page0 == 7,
        "the playground ignored {} messages, not the 7 sent (2 from the third window, 5 malformed from the host)",
        page1 - page0
    );
    let after = h.js("return window.__events.length;").await?;
    let s1 = step(h, frame).await?;
    let speeds = in_frame(
        h,
        frame,
        "return document.querySelector('#play-panel').dataset.speeds;",
    )
    .await?;
    ensure!(
        before == after && s0 == s1 && speeds == "equal",
        "nothing changed: events {before} then {after}, step {s0} then {s1}, speeds {speeds}"
    );
    let inside = frame_errors(h, frame).await?;
    ensure!(
        inside == serde_json::json!([]),
        "errors in the playground: {inside}"
    );
    h.assert_no_console_errors().await
}

/// `cargo xtask package`'s tarball, installed with `npm install` into an empty project,
/// served from that project: the element from `node_modules` finds the packaged page
/// beside it and plays the game `feint play` plays.
async fn embed_npm_package_installs(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    let root = super::workspace_root();
    let site = crate::wasm::target_dir(&root).join("e2e/site");
    let dir = host_dir("npm")?;
    let (pack, project) = (dir.join("pack"), dir.join("project"));
    std::fs::create_dir_all(&project)?;
    std::fs::write(
        project.join("package.json"),
        "{ \"name\": \"embed-host\", \"version\": \"1.0.0\", \"private\": true }\n",
    )?;
    let tgz = crate::package::write(&root, &site, &pack)?;
    let out = Command::new("npm")
        .args(["install", "--no-audit", "--no-fund", "--ignore-scripts"])
        .arg(&tgz)
        .current_dir(&project)
        .output()
        .context("running npm install")?;
    if !out.status.success() {
        bail!(
            "npm install {} failed: {}",
            tgz.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let installed = project.join("node_modules/feint-playground");
    let pj: Value =
        serde_json::from_str(&std::fs::read_to_string(installed.join("package.json"))?)?;
    ensure!(
        pj["name"] == "feint-playground" && pj["version"] == crate_version()?.as_str(),
        "installed package.json: {pj}"
    );
    // The dist folder names its wasm after its content (feint_bg.<hash>.wasm).
    let has_wasm = std::fs::read_dir(installed.join("playground/www/pkg"))
        .map(|d| {
            d.flatten().any(|e| {
                let n = e.file_name().to_string_lossy().to_string();
                n.starts_with("feint_bg.") && n.ends_with(".wasm")
            })
        })
        .unwrap_or(false);
    ensure!(has_wasm, "the packaged playground has its wasm");
    host_page(
        &project,
        "index.html",
        &host_csp("'self'"),
        "node_modules/feint-playground/playground/www",
        r#"<feint-playground id="pg" mode="watch" speeds="equal" goal="1" input="2" tier="end" height="700px"></feint-playground>"#,
    )?;
    // The element as a package user imports it: the package's root module.
    let page = std::fs::read_to_string(project.join("index.html"))?.replace(
        "node_modules/feint-playground/playground/www/embed.js",
        "node_modules/feint-playground/embed.js",
    );
    std::fs::write(project.join("index.html"), page)?;
    let addr = serve::spawn(
        serve::bind(0)?,
        vec![Mount::new("/", &project, None)?],
        false,
    )?;
    let origin = format!("http://{addr}");
    h.goto(&format!("{origin}/index.html")).await?;
    let outcome = wait_event(h, "feint-outcome", 0, "true").await?;
    let src = h
        .js("return document.querySelector('#pg iframe').src;")
        .await?;
    ensure!(
        src.as_str().is_some_and(|s| s.starts_with(&format!(
            "{origin}/node_modules/feint-playground/playground/index.html#v=1"
        ))),
        "the element's default base is the packaged page: {src}"
    );
    let native = native_outcome(&["--speeds", "equal", "--goal", "1", "--input", "2"])?;
    ensure_same_outcome(&outcome, &native)?;
    h.screenshot("embed-npm").await?;
    h.assert_no_console_errors().await
}

/// Ten `click-to-run` embeds fetch no `.wasm` (and no page) before a click: the host's
/// resource timing has none, and no iframe exists. A click on one runs that one alone.
async fn embed_click_to_run_fetches_nothing(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    let dir = host_dir("click")?;
    let host = other_origin(&dir)?;
    let base = h.url("index.html");
    let body: String = (0..10)
        .map(|k| {
            format!(
                "<feint-playground id=\"c{k}\" click-to-run base=\"{base}\" mode=\"watch\" speeds=\"equal\" goal=\"{}\" input=\"1\" tier=\"end\" height=\"320px\"></feint-playground>\n",
                1 + k % 3
            )
        })
        .collect();
    host_page(
        &dir,
        "host.html",
        &host_csp(&h.url_at("")),
        &format!("{SUBPATH}www"),
        &body,
    )?;
    h.goto(&format!("{host}/host/host.html")).await?;
    h.wait_for(
        "document.querySelectorAll('feint-playground .feint-embed-run').length === 10",
        LOAD,
    )
    .await?;
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let fetched = "performance.getEntriesByType('resource').map((e) => e.name)";
    let before = h
        .js(&format!(
            "return {{ frames: document.querySelectorAll('iframe').length, wasm: {fetched}.filter((n) => n.endsWith('.wasm')).length, pages: {fetched}.filter((n) => n.includes('index.html')).length }};"
        ))
        .await?;
    ensure!(
        before["frames"] == 0 && before["wasm"] == 0 && before["pages"] == 0,
        "before a click: {before}"
    );
    h.screenshot("embed-click-to-run").await?;
    h.set_viewport(390, 844).await?;
    h.screenshot("embed-click-to-run-390").await?;
    h.set_viewport(1440, 900).await?;
    h.click("#c2 .feint-embed-run").await?;
    h.wait_for(
        "window.__events.some((e) => e.type === 'feint-ready' && e.id === 'c2')",
        LOAD,
    )
    .await?;
    let after = h
        .js(&format!(
            "return {{ frames: document.querySelectorAll('iframe').length, inC2: document.querySelectorAll('#c2 iframe').length, wasm: {fetched}.filter((n) => n.endsWith('.wasm')).length }};"
        ))
        .await?;
    let inside = in_frame(
        h,
        "#c2 iframe",
        &format!("return {fetched}.filter((n) => n.endsWith('.wasm')).length;"),
    )
    .await?;
    ensure!(
        after["frames"] == 1
            && after["inC2"] == 1
            && after["wasm"] == 0
            && inside.as_u64() >= Some(1),
        "after one click: {after}, wasm fetched in its frame: {inside}"
    );
    h.screenshot("embed-click-to-run-clicked").await?;
    h.assert_no_console_errors().await
}

/// Every view key reaches the page: an element upgraded with `defender`, `start`,
/// `front`, `learn` and a comma `hide` renders one iframe, and the page reads each from
/// its link with no notice; `mount()` takes comma strings for `hide` and `show`.
async fn embed_every_view_key(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 1000).await?;
    let dir = host_dir("keys")?;
    let host = other_origin(&dir)?;
    let base = h.url("index.html");
    host_page(
        &dir,
        "host.html",
        &host_csp(&h.url_at("")),
        &format!("{SUBPATH}www"),
        r#"<div id="box"></div><div id="mounted"></div>"#,
    )?;
    h.goto(&format!("{host}/host/host.html")).await?;
    h.wait_for("!!customElements.get('feint-playground')", LOAD)
        .await?;
    h.js(&format!(
        r#"window.__frames = 0;
        new MutationObserver((records) => {{ for (const r of records) for (const n of r.addedNodes) if (n.nodeName === 'IFRAME') window.__frames++; }})
          .observe(document.getElementById('box'), {{ childList: true, subtree: true }});
        document.getElementById('box').innerHTML = '<feint-playground id="keys" base="{base}" defender="bayes" start="box:12" front="robust" learn="4" hide="legend,page" height="700px"></feint-playground>';
        import(new URL('{SUBPATH}www/embed.js', location.href).href).then((m) => {{
          m.mount(document.getElementById('mounted'), {{ base: '{base}', mode: 'watch', speeds: 'equal', goal: 3, input: 2, hide: 'page,controls', show: 'optimal,rules', height: '600px' }});
        }});
        return 0;"#
    ))
    .await?;
    let ready = wait_event(h, "feint-ready", 0, "d && d.link && d.link.learn === 4").await?;
    let link = &ready["link"];
    ensure!(
        link["defender"]
            .as_str()
            .is_some_and(|d| d.starts_with("bayes"))
            && link["start"] == "box:12"
            && link["front"] == "robust"
            && link["learn"] == 4
            && link["hide"] == serde_json::json!(["legend", "page"])
            && ready["notices"] == serde_json::json!([]),
        "the element's keys in the page's view: {ready}"
    );
    let frames = h.js("return window.__frames;").await?;
    ensure!(frames == 1, "one iframe for one element, made {frames}");
    let learn = in_frame(
        h,
        "#keys iframe",
        "return document.querySelector('#play-panel').dataset.learn;",
    )
    .await?;
    ensure!(learn == "4", "the page opened chapter 4: {learn}");
    let mounted = wait_event(h, "feint-ready", 0, "d && d.link && d.link.goal === 3").await?;
    ensure!(
        mounted["link"]["hide"] == serde_json::json!(["controls", "page"])
            && mounted["link"]["show"] == serde_json::json!(["optimal", "rules"])
            && mounted["link"]["input"] == 2
            && mounted["notices"] == serde_json::json!([]),
        "mount()'s comma strings: {mounted}"
    );
    h.screenshot("embed-every-key").await?;
    h.assert_no_console_errors().await
}

/// Hostile values: a script URL as `base`, HTML in a view value, a huge value and an
/// unknown option make no element from the value and run no script in the host page. Each
/// gets a message: in the element when it is refused there, or as the page's notice (and
/// `feint-error`) when the value reaches the page inside the URL hash.
async fn embed_hostile_values(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 1000).await?;
    let dir = host_dir("hostile")?;
    let host = other_origin(&dir)?;
    let base = h.url("index.html");
    host_page(
        &dir,
        "host.html",
        &host_csp(&h.url_at("")),
        &format!("{SUBPATH}www"),
        r#"<div id="m1"></div><div id="m2"></div>"#,
    )?;
    h.goto(&format!("{host}/host/host.html")).await?;
    h.wait_for("!!customElements.get('feint-playground')", LOAD)
        .await?;
    h.js(&format!(
        r#"const add = (id, attrs) => {{ const el = document.createElement('feint-playground'); el.id = id; for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v); document.body.append(el); }};
        add('h1', {{ base: 'javascript:window.top.__feintXss = 1;//' }});
        add('h2', {{ base: '{base}', height: '500px', mode: '"><img src=x onerror="window.top.__feintXss = 2">' }});
        add('h3', {{ base: '{base}', speeds: 'x'.repeat(100000) }});
        add('h4', {{ base: '{base}', height: '500px', start: '<script>window.top.__feintXss = 4</script>' }});
        add('h5', {{ base: '{base}', colour: 'red' }});
        import(new URL('{SUBPATH}www/embed.js', location.href).href).then((m) => {{
          window.__unknown = m.mount(document.getElementById('m1'), {{ base: '{base}', onload: 'window.top.__feintXss = 5' }});
          window.__unreadable = m.mount(document.getElementById('m2'), {{ base: '{base}', mode: {{ toString() {{ throw new Error('no'); }} }} }});
        }});
        return 0;"#
    ))
    .await?;
    h.wait_for_allowing_errors(
        "window.__unreadable && window.__events.filter((e) => e.type === 'feint-ready').length === 2",
        LOAD,
    )
    .await?;
    let v = h
        .js(r#"const text = (id) => document.getElementById(id).textContent;
            const frames = (id) => document.querySelectorAll(`#${id} iframe`).length;
            return {
              xss: window.__feintXss === undefined ? null : window.__feintXss,
              imgs: document.querySelectorAll('img').length,
              inlineScripts: Array.from(document.scripts).filter((s) => !s.src).length,
              frames: ['h1', 'h2', 'h3', 'h4', 'h5', 'm1', 'm2'].map(frames),
              h1: text('h1'), h3: text('h3'), h5: text('h5'), m1: text('m1'), m2: text('m2'),
              errors: window.__events.filter((e) => e.type === 'feint-error').map((e) => [e.id, e.detail.message]),
            };"#)
        .await?;
    ensure!(v["xss"].is_null(), "a script ran in the host page: {v}");
    ensure!(
        v["imgs"] == 0 && v["inlineScripts"] == 0,
        "a value became an element: {v}"
    );
    ensure!(
        v["frames"] == serde_json::json!([0, 1, 0, 1, 0, 0, 0]),
        "iframes only for values the page refuses itself: {v}"
    );
    for (key, says) in [
        ("h1", "was refused"),
        ("h3", "100000 characters long"),
        ("h5", "unknown attribute \"colour\""),
        ("m1", "unknown option \"onload\""),
        ("m2", "cannot be read as text"),
    ] {
        ensure!(
            v[key].as_str().is_some_and(|t| t.contains(says)),
            "{key}: the element says why ({says}): {v}"
        );
    }
    let errors = v["errors"].to_string();
    ensure!(
        errors.contains("[\"h2\",\"Link: mode") && errors.contains("[\"h4\",\"Link: start"),
        "the page's notices come back as feint-error: {v}"
    );
    let notice = in_frame(
        h,
        "#h2 iframe",
        "return [document.getElementById('pl-notice').textContent, document.querySelectorAll('img').length, window.__feintXss === undefined];",
    )
    .await?;
    ensure!(
        notice[0].as_str().is_some_and(|t| t.contains("mode"))
            && notice[1] == 0
            && notice[2] == true,
        "the page's notice, and no element from the value inside it either: {notice}"
    );
    h.scroll_to("#h1", "start").await?;
    h.screenshot("embed-hostile").await?;
    let console = h.console_errors().await?;
    ensure!(
        console.iter().all(|e| e.contains("feint embed:"))
            && [
                "was refused",
                "100000 characters",
                "unknown option",
                "cannot be read"
            ]
            .iter()
            .all(|s| console.iter().any(|e| e.contains(s))),
        "one console error per refused embed and nothing else: {console:?}"
    );
    Ok(())
}

/// A playground that names the hosts it accepts (index.html's `feint-allow-origin`)
/// answers no other: an embed on a host not on its list gets no `ready` while the page
/// runs, and the page counts the refused handshake; the same host gets `ready` from a
/// playground that names no hosts.
async fn embed_allow_origin_refuses_hosts(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 1600).await?;
    let site = crate::wasm::target_dir(&super::workspace_root()).join("e2e/site");
    let dir = host_dir("allow")?;
    let strict = dir.join("playground");
    std::fs::create_dir_all(&strict)?;
    let index = std::fs::read_to_string(site.join("index.html"))?;
    let any = "<meta name=\"feint-allow-origin\" content=\"\">";
    ensure!(index.contains(any), "index.html has no {any}");
    std::fs::write(
        strict.join("index.html"),
        index.replace(
            any,
            "<meta name=\"feint-allow-origin\" content=\"http://example.invalid https://example.org\">",
        ),
    )?;
    let addr = serve::spawn(
        serve::bind(0)?,
        vec![
            Mount::new("/allow/", &strict, None)?,
            Mount::new("/allow/www/", &site.join("www"), None)?,
        ],
        false,
    )?;
    let listed = format!("http://{addr}");
    let host = other_origin(&dir)?;
    host_page(
        &dir,
        "host.html",
        &host_csp(&format!("{listed} {}", h.url_at(""))),
        &format!("{SUBPATH}www"),
        &format!(
            r#"<feint-playground id="refused" base="{listed}/allow/index.html" mode="watch" speeds="equal" goal="1" input="0" height="700px"></feint-playground>
<feint-playground id="open" base="{}" mode="watch" speeds="equal" goal="1" input="0" height="700px"></feint-playground>"#,
            h.url("index.html")
        ),
    )?;
    h.goto(&format!("{host}/host/host.html")).await?;
    h.wait_for(
        "window.__events.some((e) => e.type === 'feint-ready' && e.id === 'open')",
        LOAD,
    )
    .await?;
    let frame = "#refused iframe";
    let mut page = Value::Null;
    for _ in 0..100 {
        page = in_frame(
            h,
            frame,
            "const p = document.querySelector('#play-panel'); return [p && p.dataset.ready, Number(document.documentElement.dataset.embedIgnored || 0)];",
        )
        .await?;
        if page[0] == "true" && page[1].as_u64() >= Some(1) {
            break;
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    ensure!(
        page[0] == "true" && page[1].as_u64() >= Some(1),
        "the listed-only playground runs and refuses the host's hello: {page}"
    );
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let refused = h
        .js("return window.__events.filter((e) => e.id === 'refused').length;")
        .await?;
    ensure!(
        refused == 0,
        "a host not on the list heard {refused} messages"
    );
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
    h.scroll_to("#pl-field", "start").await?;
    h.screenshot("play-optimal-overlay").await?;
    h.assert_no_console_errors().await
}

tests! {
    embed_api_mount_and_element: 150,
    embed_base_refuses_script_urls: 90,
    embed_protocol_across_origins: 240,
    embed_ignores_foreign_messages: 150,
    embed_npm_package_installs: 240,
    embed_click_to_run_fetches_nothing: 150,
    embed_every_view_key: 150,
    embed_hostile_values: 150,
    embed_allow_origin_refuses_hosts: 150,
    optimal_overlay_draws: 120,
}
