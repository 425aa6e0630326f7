//! End-to-end tests: the built page in a real headless Chromium, driven over WebDriver.
//!
//! The harness ([`run`]) writes the dist folder, serves it under a subpath from a local
//! server on a free port, starts chromedriver on a free port, and gives each test a fresh
//! browser session ([`Harness`]) with helpers: [`Harness::goto`], [`Harness::wait_for`],
//! [`Harness::js`], [`Harness::click`], [`Harness::keys`], [`Harness::hold`],
//! [`Harness::set_viewport`], [`Harness::screenshot`], [`Harness::console_errors`]; for
//! the playground, [`Harness::open`] (a view from its link, in a fresh load),
//! [`Harness::open_panel`], [`Harness::choose`] and [`Harness::same_as_native_play`] (the
//! game on screen against `feint play --json`, bit for bit). A test is one
//! `async fn(&Harness) -> Result<()>` in [`tests`], listed in its `tests!` table.
//!
//! Cleanup is not optional: an orphaned Chromium hangs whoever started it. Every session
//! is closed whatever the test did (a panic, an error, its timeout), and chromedriver runs
//! in its own process group, which a guard kills on drop, on Ctrl-C and on SIGTERM.

/// Declares a test file's `TESTS` table, `name: timeout_secs` in running order (the
/// file imports `Test`, `TestFuture` and `Duration`).
macro_rules! tests {
    ($($name:ident: $secs:expr),* $(,)?) => {
        /// This file's e2e tests, in the order they run.
        pub const TESTS: &[Test] = &[$(Test {
            name: stringify!($name),
            run: |h| -> TestFuture<'_> { Box::pin($name(h)) },
            timeout: Duration::from_secs($secs),
        }),*];
    };
}

mod defender_tests;
mod embed_tests;
mod evolve_tests;
mod learn_tests;
mod play_tests;
mod reliability_tests;
mod robust_tests;
mod start_tests;
mod tests;

use std::cell::RefCell;
use std::future::Future;
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::pin::Pin;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{anyhow, bail, ensure, Context, Result};
use fantoccini::actions::{
    InputSource, KeyAction, KeyActions, MouseActions, PointerAction, MOUSE_BUTTON_LEFT,
};
use fantoccini::wd::WebDriverCompatibleCommand;
use fantoccini::{Client, ClientBuilder};
use serde_json::{json, Value};

use crate::serve::{self, Mount};
use crate::tools::{CHROMEDRIVER, CHROMIUM};
use crate::wasm;

/// Every e2e test: the playground's (`tests.rs`), then evolve and train's (`evolve_tests.rs`).
pub fn all_tests() -> impl Iterator<Item = &'static Test> {
    tests::TESTS
        .iter()
        .chain(evolve_tests::TESTS)
        .chain(play_tests::TESTS)
        .chain(defender_tests::TESTS)
        .chain(start_tests::TESTS)
        .chain(robust_tests::TESTS)
        .chain(embed_tests::TESTS)
        .chain(learn_tests::TESTS)
        .chain(reliability_tests::TESTS)
}

/// The URL prefix the page is served under in the tests: not `/`, so any absolute path
/// in the page would break a test.
pub const SUBPATH: &str = "/feint/";
/// The same site without its `.wasm`, to test that a loading failure shows on the page.
pub const BROKEN_SUBPATH: &str = "/broken/";
/// The same site without `www/policies/`, to test the fallback to the baseline policies.
pub const NO_POLICIES_SUBPATH: &str = "/no-policies/";

/// How long a page load, a new game or a watched game may take.
pub const LOAD: Duration = Duration::from_secs(30);
/// The playground's dataset, the page's side of the contract (commented at the top of
/// `www/play/play.js`).
pub const PANEL: &str = "document.querySelector('#play-panel').dataset";
/// The game on screen (`window.__feint.trajectory()`) as f64 bit patterns (hex).
pub const PAGE_BITS: &str = "window.__feint.trajectory()";
/// The Bayesian defender's posteriors (`window.__feint.posterior()`) as bit patterns.
pub const PAGE_POSTERIOR_BITS: &str = "window.__feint.posterior()";

/// The tests that run axe-core ([`Harness::axe`]) start with this.
pub const AXE_TESTS: &str = "learn_axe";

pub type TestFuture<'a> = Pin<Box<dyn Future<Output = Result<()>> + 'a>>;

/// One end-to-end test.
pub struct Test {
    pub name: &'static str,
    pub run: for<'a> fn(&'a Harness) -> TestFuture<'a>,
    /// The whole test, page load included, must finish within this.
    pub timeout: Duration,
}

/// What a test sees: a browser session and the site's address.
pub struct Harness {
    client: Client,
    /// `http://127.0.0.1:PORT` (no trailing slash).
    origin: String,
    shots: PathBuf,
    /// Browser-log entries already drained from chromedriver (reading them clears them).
    browser_log: RefCell<Vec<String>>,
    /// axe-core's bundle, when a selected test checks accessibility.
    axe: Option<PathBuf>,
}

/// chromedriver's browser log (Chromium's console and network errors), enabled by the
/// `goog:loggingPrefs` capability.
#[derive(Debug)]
struct BrowserLog;

impl WebDriverCompatibleCommand for BrowserLog {
    fn endpoint(
        &self,
        base: &url::Url,
        session: Option<&str>,
    ) -> Result<url::Url, url::ParseError> {
        base.join(&format!("session/{}/se/log", session.unwrap_or_default()))
    }
    fn method_and_body(&self, _url: &url::Url) -> (http::Method, Option<String>) {
        (
            http::Method::POST,
            Some(json!({ "type": "browser" }).to_string()),
        )
    }
}

/// A Chrome DevTools Protocol command through chromedriver (`goog/cdp/execute`).
#[derive(Debug)]
struct Cdp {
    cmd: &'static str,
    params: Value,
}

impl WebDriverCompatibleCommand for Cdp {
    fn endpoint(
        &self,
        base: &url::Url,
        session: Option<&str>,
    ) -> Result<url::Url, url::ParseError> {
        base.join(&format!(
            "session/{}/goog/cdp/execute",
            session.unwrap_or_default()
        ))
    }
    fn method_and_body(&self, _url: &url::Url) -> (http::Method, Option<String>) {
        (
            http::Method::POST,
            Some(json!({ "cmd": self.cmd, "params": self.params }).to_string()),
        )
    }
}

impl Harness {
    /// The page's URL under the test subpath, plus `rest` (e.g. `"#v=1&mode=watch"`).
    pub fn url(&self, rest: &str) -> String {
        format!("{}{SUBPATH}{rest}", self.origin)
    }

    /// A URL on the test server outside the main site (e.g. [`BROKEN_SUBPATH`]).
    pub fn url_at(&self, path: &str) -> String {
        format!("{}{path}", self.origin)
    }

    pub async fn goto(&self, url: &str) -> Result<()> {
        self.client
            .goto(url)
            .await
            .with_context(|| format!("loading {url}"))
    }

    /// Run `script` (a function body; use `return`) in the page.
    pub async fn js(&self, script: &str) -> Result<Value> {
        self.client
            .execute(script, vec![])
            .await
            .with_context(|| format!("running script `{}`", short(script)))
    }

    /// Wait until the JS expression `condition` is truthy; fails at once if the page
    /// records an error meanwhile.
    pub async fn wait_for(&self, condition: &str, timeout: Duration) -> Result<()> {
        self.poll(condition, timeout, true).await
    }

    /// Like [`Harness::wait_for`], for tests that expect the page to report errors.
    pub async fn wait_for_allowing_errors(&self, condition: &str, timeout: Duration) -> Result<()> {
        self.poll(condition, timeout, false).await
    }

    async fn poll(&self, condition: &str, timeout: Duration, fail_on_errors: bool) -> Result<()> {
        let script = format!(
            "return {{ ok: !!({condition}), errors: ((window.__feint || {{}}).errors || []).map(String) }};"
        );
        let t = Instant::now();
        loop {
            // A script can fail while the page navigates; that is not an answer yet.
            if let Ok(v) = self.client.execute(&script, vec![]).await {
                if v["ok"].as_bool() == Some(true) {
                    return Ok(());
                }
                if fail_on_errors {
                    if let Some(errs) = v["errors"].as_array().filter(|e| !e.is_empty()) {
                        bail!("the page reported errors while waiting for `{condition}`: {errs:?}");
                    }
                }
            }
            if t.elapsed() > timeout {
                let errors = self.console_errors().await.unwrap_or_default();
                bail!(
                    "timed out after {:.0} s waiting for `{condition}`; console errors: {errors:?}",
                    timeout.as_secs_f64()
                );
            }
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
    }

    /// The text content of the first element matching `css`.
    pub async fn text(&self, css: &str) -> Result<String> {
        let v = self
            .js(&format!(
                "const e = document.querySelector({}); return e ? e.textContent : null;",
                json!(css)
            ))
            .await?;
        v.as_str()
            .map(str::to_string)
            .ok_or_else(|| anyhow!("no element matches {css:?}"))
    }

    /// Click the first element matching `css` (a real WebDriver click, not a JS event).
    pub async fn click(&self, css: &str) -> Result<()> {
        let e = self
            .client
            .find(fantoccini::Locator::Css(css))
            .await
            .with_context(|| format!("no element matches {css:?}"))?;
        e.click()
            .await
            .with_context(|| format!("clicking {css:?}"))?;
        Ok(())
    }

    /// Type real key events into the focused element (the page body if nothing has
    /// focus); special keys from `fantoccini::key::Key`, e.g. `Key::Left.into()`.
    pub async fn keys(&self, text: &str) -> Result<()> {
        let e = self
            .client
            .active_element()
            .await
            .context("finding the focused element")?;
        e.send_keys(text).await.context("sending keys")?;
        Ok(())
    }

    /// Hold one key for `ms` (real key events, to the focused element).
    pub async fn hold(&self, key: char, ms: u64) -> Result<()> {
        let actions = KeyActions::new("keyboard".into())
            .then(KeyAction::Down { value: key })
            .then(KeyAction::Pause {
                duration: Duration::from_millis(ms),
            })
            .then(KeyAction::Up { value: key });
        self.client
            .perform_actions(actions)
            .await
            .context("performing key actions")?;
        Ok(())
    }

    /// Open the page at `rest` (e.g. `"#v=1&learn=2"`) in a fresh load, even when only
    /// the hash differs from the page on screen, and wait until the playground is ready.
    pub async fn open(&self, rest: &str) -> Result<()> {
        self.goto("about:blank").await?;
        self.goto(&self.url(rest)).await?;
        self.wait_for(&format!("{PANEL}.ready === 'true'"), LOAD)
            .await
    }

    /// The sandbox's default view (a link without `learn=`), scrolled to the playground.
    pub async fn open_panel(&self) -> Result<()> {
        self.open("#v=1").await?;
        self.scroll_to("#play-panel", "start").await
    }

    /// Scroll the first element matching `css` into view (`block`: start, center, end).
    pub async fn scroll_to(&self, css: &str, block: &str) -> Result<()> {
        self.js(&format!(
            "const e = document.querySelector({}); if (!e) throw new Error('no element matches ' + {0}); e.scrollIntoView({{ block: {} }});",
            json!(css),
            json!(block)
        ))
        .await?;
        Ok(())
    }

    /// The first element matching `css`, for WebDriver's element commands (e.g.
    /// `select_by_value`, a real click on an option).
    pub async fn find(&self, css: &str) -> Result<fantoccini::elements::Element> {
        self.client
            .find(fantoccini::Locator::Css(css))
            .await
            .with_context(|| format!("no element matches {css:?}"))
    }

    /// The text of the first element matching `css` if it is shown, `""` if it is hidden
    /// (e.g. `#pl-notice`).
    pub async fn shown_text(&self, css: &str) -> Result<String> {
        let v = self
            .js(&format!(
                "const e = document.querySelector({}); return e && !e.hidden ? e.textContent : '';",
                json!(css)
            ))
            .await?;
        Ok(v.as_str().unwrap_or_default().to_string())
    }

    /// The page does not scroll sideways, and the field is at least `min_field` CSS
    /// pixels wide and no wider than the viewport; says the width it failed at.
    pub async fn ensure_fits(&self, min_field: f64) -> Result<()> {
        let v = self
            .js("return [document.documentElement.scrollWidth, window.innerWidth, document.querySelector('#pl-field').getBoundingClientRect().width];")
            .await?;
        let (scroll, inner, field) = (
            v[0].as_f64().unwrap_or(f64::MAX),
            v[1].as_f64().unwrap_or(0.0),
            v[2].as_f64().unwrap_or(0.0),
        );
        ensure!(
            scroll <= inner,
            "horizontal scrolling at {inner} px: scrollWidth {scroll} > innerWidth {inner}"
        );
        ensure!(
            field >= min_field && field <= inner,
            "the field is {field} px wide in a {inner} px viewport"
        );
        Ok(())
    }

    /// "Copy link" gives the link of the view on screen, whose hash is `hash`.
    pub async fn ensure_copy_link(&self, hash: &str) -> Result<()> {
        self.click("#pl-copy-link").await?;
        let shared = self.js(&format!("return {PANEL}.shared;")).await?;
        ensure!(
            shared.as_str().is_some_and(|s| s.ends_with(hash)),
            "Copy link gave {shared}, the view's hash is {hash}"
        );
        Ok(())
    }

    /// Viewport coordinates (whole CSS pixels) of field point (`x`, `y`) on `#pl-field`
    /// (www/draw.js's margin and scale), for a real pointer.
    pub async fn field_point(&self, x: f64, y: f64) -> Result<(f64, f64)> {
        let v = self
            .js(&format!(
                "const r = document.querySelector('#pl-field').getBoundingClientRect(); const m = 22, s = (r.width - 2 * m) / 50;
                 return [r.left + m + {x} * s, r.top + r.height - m - {y} * s];"
            ))
            .await?;
        Ok((
            v[0].as_f64().context("no field")?.round(),
            v[1].as_f64().context("no field")?.round(),
        ))
    }

    /// A real mouse: press at each viewport point of `path` in turn (moving there with
    /// the button down after the first), holding `hold_ms` at the last before releasing.
    pub async fn mouse_path(&self, path: &[(f64, f64)], hold_ms: u64) -> Result<()> {
        let Some(&(x0, y0)) = path.first() else {
            bail!("an empty mouse path")
        };
        self.mouse_down(x0, y0).await?;
        for &(x, y) in &path[1..] {
            self.mouse_move(x, y).await?;
        }
        tokio::time::sleep(Duration::from_millis(hold_ms)).await;
        self.mouse_up().await
    }

    /// A real mouse pressed at viewport point (`x`, `y`), kept down (until
    /// [`Harness::mouse_up`]); [`Harness::mouse_move`] moves it while down.
    pub async fn mouse_down(&self, x: f64, y: f64) -> Result<()> {
        self.mouse(vec![
            PointerAction::MoveTo {
                duration: None,
                x,
                y,
            },
            PointerAction::Down {
                button: MOUSE_BUTTON_LEFT,
            },
        ])
        .await
    }

    /// Move the real mouse to viewport point (`x`, `y`).
    pub async fn mouse_move(&self, x: f64, y: f64) -> Result<()> {
        self.mouse(vec![PointerAction::MoveTo {
            duration: Some(Duration::from_millis(50)),
            x,
            y,
        }])
        .await
    }

    /// Release the real mouse's button.
    pub async fn mouse_up(&self) -> Result<()> {
        self.mouse(vec![PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        }])
        .await
    }

    async fn mouse(&self, steps: Vec<PointerAction>) -> Result<()> {
        let mut actions = MouseActions::new("mouse".into());
        for s in steps {
            actions = actions.then(s);
        }
        self.client
            .perform_actions(actions)
            .await
            .context("performing mouse actions")?;
        Ok(())
    }

    /// Emulate CSS media features for this session (e.g. `("prefers-reduced-motion",
    /// "reduce")`), through Chromium's `Emulation.setEmulatedMedia`; the emulation holds
    /// across navigations.
    pub async fn emulate_media(&self, features: &[(&str, &str)]) -> Result<()> {
        let features: Vec<Value> = features
            .iter()
            .map(|(name, value)| json!({ "name": name, "value": value }))
            .collect();
        self.client
            .issue_cmd(Cdp {
                cmd: "Emulation.setEmulatedMedia",
                params: json!({ "features": features }),
            })
            .await
            .context("emulating media features")?;
        Ok(())
    }

    /// Press Tab (Shift+Tab with `back`) until the focused element matches `css`, at
    /// most `max` times; the presses it took.
    pub async fn tab_to(&self, css: &str, back: bool, max: usize) -> Result<usize> {
        use fantoccini::key::Key;
        let (shift, tab) = (char::from(Key::Shift), char::from(Key::Tab));
        let mut path = Vec::new();
        for n in 1..=max {
            let mut press = KeyActions::new("keyboard".into());
            if back {
                press = press.then(KeyAction::Down { value: shift });
            }
            press = press
                .then(KeyAction::Down { value: tab })
                .then(KeyAction::Up { value: tab });
            if back {
                press = press.then(KeyAction::Up { value: shift });
            }
            self.client
                .perform_actions(press)
                .await
                .context("pressing Tab")?;
            let v = self
                .js(&format!(
                    "const e = document.activeElement; return [!!e && e.matches({}), e ? (e.id || e.className || e.tagName) : ''];",
                    json!(css)
                ))
                .await?;
            if v[0] == true {
                return Ok(n);
            }
            path.push(v[1].as_str().unwrap_or_default().to_string());
        }
        bail!("{max} presses of Tab did not reach {css:?}; the focus went {path:?}")
    }

    /// The focused element shows its focus: an outline or a focus ring (box-shadow)
    /// drawn by the page; its id or class otherwise in the error.
    pub async fn ensure_visible_focus(&self, what: &str) -> Result<()> {
        let v = self
            .js("const e = document.activeElement; const s = getComputedStyle(e);
                 return [e.id || e.className || e.tagName, s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) > 0 || s.boxShadow !== 'none', e.matches(':focus-visible')];")
            .await?;
        ensure!(
            v[1] == true && v[2] == true,
            "{what}: the focused {} shows no visible focus ({v})",
            v[0]
        );
        Ok(())
    }

    /// Set the playground's selectors (id suffix -> value, as a visitor choosing them
    /// would: a change event each) and wait for the new game.
    pub async fn choose(&self, pairs: &[(&str, &str)]) -> Result<()> {
        let games = self.js(&format!("return Number({PANEL}.games);")).await?;
        let games = games.as_u64().unwrap_or(0);
        let mut script = String::new();
        for (id, value) in pairs {
            script.push_str(&format!(
                "{{ const s = document.querySelector('#pl-{id}'); s.value = {v}; if (s.value !== {v}) throw new Error('no option ' + {v} + ' in #pl-{id}'); s.dispatchEvent(new Event('change')); }}\n",
                v = json!(value)
            ));
        }
        self.js(&script).await?;
        self.wait_for(&format!("Number({PANEL}.games) > {games}"), LOAD)
            .await
    }

    /// The numbers of the page's array expression `array` (e.g. [`PAGE_BITS`]) as f64
    /// bit patterns (hex), to compare with [`bits_of`] of the native output.
    pub async fn page_bits(&self, array: &str) -> Result<Vec<String>> {
        let v = self
            .js(&format!(
                "const a = {array}; const dv = new DataView(new ArrayBuffer(8));
                 return a.map((x) => {{ dv.setFloat64(0, x); return dv.getBigUint64(0).toString(16); }});"
            ))
            .await?;
        serde_json::from_value(v).with_context(|| format!("{array} is not an array of numbers"))
    }

    /// The game on screen equals `feint play ARGS --json` bit for bit: every value of
    /// its trajectory and, where the native game keeps one, of its posterior (where it
    /// keeps none, neither may the page). Returns the native output for further checks.
    pub async fn same_as_native_play(&self, args: &[&str]) -> Result<Value> {
        let mut argv = vec!["play"];
        argv.extend_from_slice(args);
        let native = native_json(&argv)?;
        let page = self.page_bits(PAGE_BITS).await?;
        ensure_same(
            "trajectory",
            &argv,
            &page,
            &bits_of(&native, "trajectory")?,
            9,
        )?;
        let posterior = self.page_bits(PAGE_POSTERIOR_BITS).await?;
        if native["posterior"].is_null() {
            ensure!(
                posterior.is_empty(),
                "{argv:?}: the page has a posterior, feint play has none"
            );
        } else {
            ensure_same(
                "posterior",
                &argv,
                &posterior,
                &bits_of(&native, "posterior")?,
                3,
            )?;
        }
        println!(
            "    {argv:?}: {} rows{} equal bit for bit",
            page.len() / 9,
            if native["posterior"].is_null() {
                ""
            } else {
                " and posteriors"
            }
        );
        Ok(native)
    }

    /// axe-core on the page as it is: its serious and critical violations, one line each
    /// (rule, help, up to three elements), and how many rules passed and how many found a
    /// lesser problem (so that a run that checked nothing shows).
    pub async fn axe(&self) -> Result<(Vec<String>, u64, u64)> {
        let path = self
            .axe
            .as_ref()
            .ok_or_else(|| anyhow!("axe-core is installed only for tests named {AXE_TESTS}*"))?;
        let src =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let v = self
            .js(&format!(
                "{src}\n;return axe.run(document).then((r) => [r.violations
                   .filter((v) => v.impact === 'serious' || v.impact === 'critical')
                   .map((v) => `${{v.impact}} ${{v.id}}: ${{v.help}} (${{v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join('; ')}})`),
                   r.passes.length, r.violations.filter((v) => v.impact !== 'serious' && v.impact !== 'critical').length]);"
            ))
            .await?;
        Ok((
            serde_json::from_value(v[0].clone())?,
            v[1].as_u64().unwrap_or(0),
            v[2].as_u64().unwrap_or(0),
        ))
    }

    /// Save a PNG of the viewport as `target/e2e/NAME.png`.
    pub async fn screenshot(&self, name: &str) -> Result<PathBuf> {
        let png = self
            .client
            .screenshot()
            .await
            .context("taking a screenshot")?;
        let path = self.shots.join(format!("{name}.png"));
        std::fs::write(&path, png).with_context(|| format!("writing {}", path.display()))?;
        println!("    screenshot {}", path.display());
        Ok(path)
    }

    /// Make the *viewport* (not the window) `width` x `height` CSS pixels, through
    /// Chromium's device-metrics emulation (resizing a headless window takes effect at an
    /// unpredictable moment), and wait until the page sees the new size.
    pub async fn set_viewport(&self, width: u32, height: u32) -> Result<()> {
        let params =
            json!({ "width": width, "height": height, "deviceScaleFactor": 0, "mobile": false });
        self.client
            .issue_cmd(Cdp {
                cmd: "Emulation.setDeviceMetricsOverride",
                params,
            })
            .await
            .context("setting the viewport size")?;
        let t = Instant::now();
        loop {
            let v = self
                .js("return [window.innerWidth, window.innerHeight];")
                .await?;
            if v[0].as_u64() == Some(width as u64) && v[1].as_u64() == Some(height as u64) {
                return Ok(());
            }
            if t.elapsed() > Duration::from_secs(5) {
                bail!("the viewport is {v} after 5 s, not [{width}, {height}]");
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }

    /// Every error the page recorded (`window.__feint.errors`: uncaught errors, rejected
    /// promises, `console.error`, CSP violations, failed resources) and every SEVERE
    /// entry of the browser log (which also catches errors before the page's scripts ran).
    pub async fn console_errors(&self) -> Result<Vec<String>> {
        let mut errors: Vec<String> = match self
            .js("return ((window.__feint || {}).errors || []).map(String);")
            .await?
            .as_array()
        {
            Some(a) => a
                .iter()
                .map(|e| format!("page: {}", e.as_str().unwrap_or_default()))
                .collect(),
            None => vec!["page: window.__feint.errors is not an array".into()],
        };
        let fresh = self
            .client
            .issue_cmd(BrowserLog)
            .await
            .context("reading the browser log")?;
        let mut log = self.browser_log.borrow_mut();
        for e in fresh.as_array().into_iter().flatten() {
            if e["level"].as_str() == Some("SEVERE") {
                log.push(format!(
                    "browser: {}",
                    e["message"].as_str().unwrap_or_default()
                ));
            }
        }
        errors.extend(log.iter().cloned());
        Ok(errors)
    }

    pub async fn assert_no_console_errors(&self) -> Result<()> {
        let errors = self.console_errors().await?;
        if !errors.is_empty() {
            bail!("console errors:\n  {}", errors.join("\n  "));
        }
        Ok(())
    }
}

fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(PathBuf::from)
        .unwrap_or_default()
}

/// `feint ARGS --json` natively (building the binary if needed), parsed.
pub fn native_json(args: &[&str]) -> Result<Value> {
    let root = workspace_root();
    let bin = crate::wasm::target_dir(&root).join("release/feint");
    if !bin.is_file() {
        let ok = Command::new(env!("CARGO"))
            .current_dir(&root)
            .args(["build", "--release", "--bin", "feint"])
            .status()
            .context("building the native feint")?
            .success();
        ensure!(ok, "cargo build --release --bin feint failed");
    }
    let out = Command::new(&bin)
        .current_dir(&root)
        .args(args)
        .arg("--json")
        .output()
        .with_context(|| format!("running {}", bin.display()))?;
    ensure!(
        out.status.success(),
        "feint {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).with_context(|| format!("feint {args:?} --json output"))
}

/// Every number of the JSON array of arrays `v[key]` (`trajectory`, `posterior`) as f64
/// bit patterns (hex).
pub fn bits_of(v: &Value, key: &str) -> Result<Vec<String>> {
    let rows = v[key]
        .as_array()
        .ok_or_else(|| anyhow!("no {key} in the native output"))?;
    let mut bits = Vec::new();
    for r in rows {
        for x in r.as_array().into_iter().flatten() {
            let x = x
                .as_f64()
                .ok_or_else(|| anyhow!("non-number {x} in {key}"))?;
            bits.push(format!("{:x}", x.to_bits()));
        }
    }
    Ok(bits)
}

/// `what` of the page equals `what` of the native `argv`, `per_row` values a row, or the
/// error names the first value that differs.
pub fn ensure_same<A: std::fmt::Debug + ?Sized>(
    what: &str,
    argv: &A,
    page: &[String],
    native: &[String],
    per_row: usize,
) -> Result<()> {
    ensure!(
        !native.is_empty() && native.len().is_multiple_of(per_row),
        "native {what} of {argv:?} has {} values",
        native.len()
    );
    if page != native {
        let first = page
            .iter()
            .zip(native)
            .position(|(a, b)| a != b)
            .unwrap_or(page.len().min(native.len()));
        bail!(
            "{argv:?}: the page's {what} ({} values) differs from the native one ({} values) first at value {first} (row {}, column {})",
            page.len(),
            native.len(),
            first / per_row,
            first % per_row
        );
    }
    Ok(())
}

fn short(s: &str) -> String {
    let s = s.split_whitespace().collect::<Vec<_>>().join(" ");
    if s.len() > 80 {
        format!(
            "{}...",
            &s[..s.char_indices().nth(77).map_or(s.len(), |(i, _)| i)]
        )
    } else {
        s
    }
}

fn free_port() -> Result<u16> {
    Ok(TcpListener::bind(("127.0.0.1", 0))?.local_addr()?.port())
}

/// chromedriver in its own process group; dropping the guard kills the group, Chromium
/// and its helpers included.
struct Chromedriver {
    child: Child,
    port: u16,
}

impl Chromedriver {
    fn start(log: &Path) -> Result<Chromedriver> {
        use std::os::unix::process::CommandExt;
        let port = free_port()?;
        let child = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .arg(format!("--log-path={}", log.display()))
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .process_group(0)
            .spawn()
            .with_context(|| format!("starting {CHROMEDRIVER}"))?;
        let driver = Chromedriver { child, port };
        let t = Instant::now();
        while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
            if t.elapsed() > Duration::from_secs(20) {
                bail!(
                    "chromedriver did not listen on port {port} within 20 s (see {})",
                    log.display()
                );
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        Ok(driver)
    }
}

impl Drop for Chromedriver {
    fn drop(&mut self) {
        // The group id is chromedriver's pid (process_group(0)); this ends only what we started.
        let pgid = self.child.id();
        let _ = Command::new("kill")
            .args(["-KILL", "--", &format!("-{pgid}")])
            .stderr(Stdio::null())
            .status();
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

async fn new_session(port: u16, profile: &Path) -> Result<Client> {
    let _ = std::fs::remove_dir_all(profile);
    std::fs::create_dir_all(profile)?;
    let caps = json!({
        "browserName": "chrome",
        "goog:chromeOptions": {
            "binary": CHROMIUM,
            "args": [
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-dev-shm-usage",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--no-first-run",
                "--disable-quic",
                "--window-size=1280,900",
                format!("--user-data-dir={}", profile.display()),
            ],
        },
        "goog:loggingPrefs": { "browser": "ALL" },
    });
    let Value::Object(caps) = caps else {
        unreachable!("a JSON object literal")
    };
    let client = ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
        .capabilities(caps)
        .connect(&format!("http://127.0.0.1:{port}"))
        .await
        .context("starting a Chromium session through chromedriver")?;
    Ok(client)
}

/// Run the end-to-end tests whose name contains one of `filter` (all if it is empty).
pub fn run(root: &Path, filter: &[String]) -> Result<()> {
    let selected: Vec<&Test> = all_tests()
        .filter(|t| filter.is_empty() || filter.iter().any(|f| t.name.contains(f.as_str())))
        .collect();
    if selected.is_empty() {
        bail!("no e2e test matches {filter:?}; `cargo xtask test --list` shows them");
    }
    run_selected(root, &selected)
}

/// Build the sites, start the server and chromedriver, run `selected` (also used by
/// `cargo xtask bench-web`, whose browser half is a [`Test`]).
pub fn run_selected(root: &Path, selected: &[&Test]) -> Result<()> {
    let out = wasm::target_dir(root).join("e2e");
    std::fs::create_dir_all(&out)?;
    // The site, and variants with a part missing: (URL prefix, folder, what to remove).
    let variants: [(&str, &str, &str); 3] = [
        (SUBPATH, "site", ""),
        (BROKEN_SUBPATH, "site-broken", "www/pkg/feint_bg.wasm"),
        (NO_POLICIES_SUBPATH, "site-no-policies", "www/policies"),
    ];
    let mut mounts = Vec::new();
    for (prefix, dir, remove) in variants {
        let site = out.join(dir);
        let written = wasm::dist(root, &site)?;
        if !remove.is_empty() {
            let victim = site.join(written.path(remove));
            if victim.is_dir() {
                std::fs::remove_dir_all(&victim)?;
            } else {
                std::fs::remove_file(&victim)
                    .with_context(|| format!("removing {}", victim.display()))?;
            }
        }
        mounts.push(Mount::new(prefix, &site, None)?);
    }
    // The accessibility checks' axe-core, installed before the browser starts.
    let axe = if selected.iter().any(|t| t.name.starts_with(AXE_TESTS)) {
        Some(crate::tools::ensure_axe(&out.join("npm"))?)
    } else {
        None
    };
    // no-store: every load in a test is a first visit, as the tests and timings expect.
    let addr = serve::spawn_caching(serve::bind(0)?, mounts, false, serve::Caching::NoStore)?;
    let driver = Chromedriver::start(&out.join("chromedriver.log"))?;
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let origin = format!("http://{addr}");
    let result = rt.block_on(async {
        let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())?;
        tokio::select! {
            r = run_tests(selected, driver.port, &origin, &out, &axe) => r,
            _ = tokio::signal::ctrl_c() => Err(anyhow!("interrupted")),
            _ = term.recv() => Err(anyhow!("terminated")),
        }
    });
    drop(rt);
    drop(driver);
    result
}

async fn run_tests(
    tests: &[&Test],
    port: u16,
    origin: &str,
    out: &Path,
    axe: &Option<PathBuf>,
) -> Result<()> {
    let (mut passed, mut failed) = (0, Vec::new());
    for test in tests {
        println!("e2e test {} ...", test.name);
        let t = Instant::now();
        let client = tokio::time::timeout(
            Duration::from_secs(60),
            new_session(port, &out.join("profiles").join(test.name)),
        )
        .await
        .map_err(|_| anyhow!("starting a browser session took over 60 s"))??;
        let h = Harness {
            client,
            origin: origin.to_string(),
            shots: out.to_path_buf(),
            axe: axe.clone(),
            browser_log: RefCell::new(Vec::new()),
        };
        let r = match tokio::time::timeout(test.timeout, (test.run)(&h)).await {
            Ok(r) => r,
            Err(_) => Err(anyhow!("timed out after {} s", test.timeout.as_secs())),
        };
        if r.is_err() {
            let _ = tokio::time::timeout(
                Duration::from_secs(10),
                h.screenshot(&format!("{}-failure", test.name)),
            )
            .await;
        }
        // Close the session whatever happened, so Chromium exits.
        let _ = tokio::time::timeout(Duration::from_secs(15), h.client.close()).await;
        match r {
            Ok(()) => {
                passed += 1;
                println!(
                    "e2e test {} ... ok ({:.1} s)",
                    test.name,
                    t.elapsed().as_secs_f64()
                );
            }
            Err(e) => {
                println!(
                    "e2e test {} ... FAILED ({:.1} s): {e:#}",
                    test.name,
                    t.elapsed().as_secs_f64()
                );
                failed.push(test.name);
            }
        }
    }
    println!("e2e: {passed} passed, {} failed", failed.len());
    if !failed.is_empty() {
        bail!("failed e2e tests: {}", failed.join(", "));
    }
    Ok(())
}
