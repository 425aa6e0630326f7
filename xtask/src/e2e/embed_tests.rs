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
    optimal_overlay_draws: 120,
}
