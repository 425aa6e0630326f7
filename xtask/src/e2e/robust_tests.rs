//! End-to-end tests of the robust front in the watch panel (`www/play/heldout.js`,
//! `www/play/watchfront.js`, the Front select `#pl-front-kind`): the shipped robust front
//! of a case watched beside the paper's-start front, how each fares on unseen starts
//! (`#pl-heldout`, equal to `feint robustness --json` bit for bit), a robust member
//! watched from another start (equal to `feint play --robust --start` bit for bit), and
//! `front=` in the link. The page's side of the contract is `#play-panel`'s dataset
//! `front` and `heldOut` and `window.__feint.heldOut()`, commented at the top of play.js.
//!
//! The native commands read the served site's policies (`--policies`), so page and
//! command line judge the same files; a case whose robust front the site lacks gets one
//! evolved at a small budget first (`feint evolve --objectives robust`).

use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;

use anyhow::{anyhow, ensure, Context, Result};
use serde_json::Value;

use super::{native_json, workspace_root, Harness, Test, TestFuture, LOAD, PANEL};

/// The case the tests watch (the page's default view).
const CASE: [&str; 6] = [
    "--speeds",
    "superior-invader",
    "--goal",
    "2",
    "--input",
    "1",
];

/// The served site's `www/policies`.
fn site_policies(h: &Harness) -> PathBuf {
    h.shots.join("site").join("www").join("policies")
}

/// `CASE`, then `extra`, then the served site's policies, for a native command.
fn case_args<'a>(policies: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = CASE.to_vec();
    v.extend_from_slice(extra);
    v.extend(["--policies", policies]);
    v
}

/// The served site has a robust front for `CASE`: the shipped one, or else one evolved
/// now at a small budget (the tests compare the page with the command line on whatever
/// front the site serves).
fn ensure_robust_front(h: &Harness) -> Result<String> {
    let policies = site_policies(h);
    let dir = policies.join("fronts").join("robust");
    let file = dir.join("front-superior-invader-g2-i1.json");
    if !file.is_file() {
        std::fs::create_dir_all(&dir)?;
        // Builds the binary if need be.
        native_json(&[
            "front",
            "--speeds",
            "superior-invader",
            "--goal",
            "2",
            "--input",
            "1",
        ])?;
        let bin = crate::wasm::target_dir(&workspace_root()).join("release/feint");
        let out = Command::new(bin)
            .current_dir(workspace_root())
            .arg("evolve")
            .args(CASE)
            .args([
                "--pop",
                "40",
                "--gens",
                "15",
                "--starts",
                "16",
                "--start-dist",
                "box",
            ])
            .args(["--start-seed", "1", "--objectives", "robust", "--policies"])
            .arg(&policies)
            .arg("--out")
            .arg(&file)
            .arg("--force")
            .output()
            .context("running feint evolve")?;
        ensure!(
            out.status.success(),
            "feint evolve --objectives robust failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let _ = std::fs::remove_file(file.with_extension("json.ckpt"));
        println!(
            "    evolved a robust front for the test: {}",
            file.display()
        );
    }
    policies
        .to_str()
        .map(str::to_string)
        .ok_or_else(|| anyhow!("{} is not UTF-8", policies.display()))
}

/// The held-out games take a moment in the worker.
const JUDGED: Duration = Duration::from_secs(60);

/// The judgement's numbers, each as its f64 bits, in a fixed order.
fn judgement_bits(v: &Value) -> Result<Vec<(String, String)>> {
    let mut out = Vec::new();
    for key in [
        "invasion_rate",
        "mean_goal_changes",
        "mean_terminal_distance",
        "games",
        "invasions",
    ] {
        let x = v[key]
            .as_f64()
            .ok_or_else(|| anyhow!("no number {key} in {v}"))?;
        out.push((key.to_string(), format!("{:x}", x.to_bits())));
    }
    for k in 0..2 {
        let x = v["ci95"][k]
            .as_f64()
            .ok_or_else(|| anyhow!("no ci95[{k}] in {v}"))?;
        out.push((format!("ci95[{k}]"), format!("{:x}", x.to_bits())));
    }
    Ok(out)
}

/// The page's judgement of `front` ('paper' or 'robust') equals `feint robustness CASE
/// extra --json` bit for bit, and its sentence shows the rate; returns the rate.
async fn held_out_matches_native(
    h: &Harness,
    policies: &str,
    front: &str,
    extra: &[&str],
) -> Result<f64> {
    let page = h.js("return window.__feint.heldOut();").await?;
    let page = page
        .as_array()
        .and_then(|a| a.iter().find(|j| j["front"] == front))
        .cloned()
        .ok_or_else(|| anyhow!("the page judged no {front} member: {page}"))?;
    let mut argv = vec!["robustness"];
    argv.extend(case_args(policies, extra));
    let native = native_json(&argv)?;
    ensure!(
        page["member"] == native["member"],
        "{argv:?}: the page judged member {} of the {front} front, the command line member {}",
        page["member"],
        native["member"]
    );
    let (p, n) = (judgement_bits(&page)?, judgement_bits(&native)?);
    ensure!(
        p == n,
        "{argv:?}: the page's held-out judgement {page} differs from the command line's {native}"
    );
    let rate = native["invasion_rate"].as_f64().unwrap_or(f64::NAN);
    let line = h.text("#pl-heldout").await?;
    let shown = format!("invades from {:.1} %", 100.0 * rate);
    ensure!(
        line.contains(&shown) && line.contains("1000 unseen box starts"),
        "the held-out line does not say {shown:?} of 1000 unseen box starts: {line:?}"
    );
    println!(
        "    {argv:?}: member {}, invasion rate {rate} equal bit for bit",
        native["member"]
    );
    Ok(rate)
}

async fn wait_judged(h: &Harness) -> Result<()> {
    h.wait_for(
        &format!("!!{PANEL}.outcome && {PANEL}.heldOut === 'done'"),
        JUDGED,
    )
    .await
}

/// The watch panel offers the robust front beside the paper's: choosing it watches its
/// best member (the game `feint play --robust` plays), the chart draws the robust front's
/// projection and says which, and the held-out line gives both fronts' rates on unseen
/// starts, equal to `feint robustness [--robust] --json`; back on the paper's front both
/// are still judged. At 1440 and 390 px.
async fn robust_front_in_watch(h: &Harness) -> Result<()> {
    let policies = ensure_robust_front(h)?;
    let policies = policies.as_str();
    for (w, hgt) in [(1440, 900), (390, 844)] {
        h.set_viewport(w, hgt).await?;
        h.open_panel().await?;
        h.choose(&[
            ("mode", "watch"),
            ("speeds", "superior-invader"),
            ("goal", "2"),
            ("input", "1"),
            ("tier", "end"),
        ])
        .await?;
        wait_judged(h).await?;
        ensure!(
            h.js(&format!("return {PANEL}.front;")).await? == "paper",
            "the default front is not the paper's"
        );
        let ms = h.js(&format!("return {PANEL}.heldOutMs;")).await?;
        println!("    held-out judgement of the paper's member in the page's worker: {ms} ms (1000 games, worker start included)");
        held_out_matches_native(h, policies, "paper", &[]).await?;
        // The robust front: its best member, from the paper's start.
        h.choose(&[("front-kind", "robust")]).await?;
        wait_judged(h).await?;
        let v = h
            .js(&format!("return [{PANEL}.front, {PANEL}.member];"))
            .await?;
        ensure!(
            v[0] == "robust",
            "choosing the robust front watches {}",
            v[0]
        );
        h.same_as_native_play(&case_args(policies, &["--robust"]))
            .await?;
        let member = v[1].as_str().unwrap_or_default().to_string();
        held_out_matches_native(h, policies, "robust", &["--robust", "--member", &member]).await?;
        held_out_matches_native(h, policies, "paper", &[]).await?;
        let fig = h
            .js("const f = document.querySelector('#pl-watch-front-fig'); return [f.hidden, f.getBoundingClientRect().height, document.querySelector('#pl-watch-front-cap').textContent];")
            .await?;
        let caption = fig[2].as_str().unwrap_or_default();
        ensure!(
            fig[0] == false && fig[1].as_f64().unwrap_or(0.0) > 100.0,
            "the robust front's chart is not shown: {fig}"
        );
        ensure!(
            caption.contains("three objectives") && caption.contains("first two"),
            "the chart does not say which projection it draws: {caption:?}"
        );
        let scroll = h
            .js("return document.documentElement.scrollWidth <= window.innerWidth;")
            .await?;
        ensure!(scroll == true, "horizontal scrolling at {w} px");
        h.js("document.querySelector('#pl-front-kind').scrollIntoView({block: 'start'});")
            .await?;
        h.screenshot(&format!("robust-watch-{w}")).await?;
        h.js("document.querySelector('#pl-watch-front-fig').scrollIntoView({block: 'end'});")
            .await?;
        h.screenshot(&format!("robust-chart-{w}")).await?;
        // Back to the paper's front: both members judged, side by side (the field on
        // screen, since an off-screen field does not play).
        h.scroll_to("#pl-field", "center").await?;
        h.choose(&[("front-kind", "paper")]).await?;
        wait_judged(h).await?;
        held_out_matches_native(h, policies, "paper", &[]).await?;
        held_out_matches_native(h, policies, "robust", &["--robust"]).await?;
        h.js("document.querySelector('#pl-watch-front-fig').scrollIntoView({block: 'end'});")
            .await?;
        h.screenshot(&format!("robust-paper-{w}")).await?;
        h.goto("about:blank").await?;
    }
    h.assert_no_console_errors().await
}

/// Another member of the robust front, picked in the member list, watched from a New start:
/// the game is `feint play --robust --member K --start box:SEED` bit for bit, and its
/// held-out judgement `feint robustness --robust --member K`.
async fn robust_member_from_a_new_start(h: &Harness) -> Result<()> {
    let policies = ensure_robust_front(h)?;
    let policies = policies.as_str();
    h.set_viewport(1440, 900).await?;
    h.goto(&h.url(
        "#v=1&mode=watch&speeds=superior-invader&goal=2&input=1&tier=end&seed=1&front=robust",
    ))
    .await?;
    h.wait_for(&format!("{PANEL}.ready === 'true'"), LOAD)
        .await?;
    wait_judged(h).await?;
    // Click the chart's point of another member.
    let games = h.js(&format!("return Number({PANEL}.games);")).await?;
    let picked = h
        .js("const o = Array.from(document.querySelectorAll('#pl-member option')).map((x) => x.value);
             return o.length > 1 ? o[o.length - 1] : null;")
        .await?;
    let k = picked
        .as_str()
        .ok_or_else(|| anyhow!("the robust front has one member only"))?
        .to_string();
    h.js(&format!(
        "const s = document.querySelector('#pl-member'); s.value = '{k}'; s.dispatchEvent(new Event('change'));"
    ))
    .await?;
    h.wait_for(
        &format!("Number({PANEL}.games) > {games} && {PANEL}.member === '{k}'"),
        LOAD,
    )
    .await?;
    let games = h.js(&format!("return Number({PANEL}.games);")).await?;
    h.click("#pl-new-start").await?;
    h.wait_for(
        &format!(
            "Number({PANEL}.games) > {games} && {PANEL}.start.startsWith('box:') && !!{PANEL}.outcome"
        ),
        LOAD,
    )
    .await?;
    let v = h
        .js(&format!(
            "return [{PANEL}.front, {PANEL}.member, {PANEL}.start];"
        ))
        .await?;
    ensure!(
        v[0] == "robust" && v[1] == k.as_str(),
        "after New start the page watches {v}, not robust member {k}"
    );
    let start = v[2].as_str().unwrap_or_default().to_string();
    h.same_as_native_play(&case_args(
        policies,
        &["--robust", "--member", &k, "--start", &start],
    ))
    .await?;
    wait_judged(h).await?;
    held_out_matches_native(h, policies, "robust", &["--robust", "--member", &k]).await?;
    let hash = h.js("return location.hash;").await?;
    let hash = hash.as_str().unwrap_or_default();
    ensure!(
        hash.contains("&front=robust") && hash.contains(&format!("&member={k}")),
        "the link does not keep the robust front and member {k}: {hash}"
    );
    h.assert_no_console_errors().await
}

/// A shipped file of the served site moved aside while a test runs, and put back after.
struct Aside {
    path: PathBuf,
    away: PathBuf,
}

impl Aside {
    fn new(h: &Harness, rel: &str) -> Result<Aside> {
        let path = h.shots.join("site").join(rel);
        let away = path.with_extension("json.aside");
        if path.is_file() {
            std::fs::rename(&path, &away)
                .with_context(|| format!("moving {} aside", path.display()))?;
        }
        Ok(Aside { path, away })
    }
}

impl Drop for Aside {
    fn drop(&mut self) {
        if self.away.is_file() {
            let _ = std::fs::rename(&self.away, &self.path);
        }
    }
}

/// `front=robust` survives the link's round trip with its member; a bad `front=` value
/// gets a notice and the paper's front; a case without a robust front file says so and
/// keeps the paper's front.
async fn robust_link_round_trip(h: &Harness) -> Result<()> {
    ensure_robust_front(h)?;
    h.set_viewport(1440, 900).await?;
    let link = "#v=1&mode=watch&speeds=superior-invader&goal=2&input=1&member=1&tier=end&seed=1&front=robust";
    h.goto(&h.url(link)).await?;
    h.wait_for(
        &format!("{PANEL}.ready === 'true' && !!{PANEL}.outcome"),
        LOAD,
    )
    .await?;
    let v = h
        .js(&format!(
            "return [{PANEL}.front, {PANEL}.member, location.hash, document.querySelector('#pl-front-kind').value];"
        ))
        .await?;
    ensure!(
        v[0] == "robust" && v[1] == "1" && v[3] == "robust",
        "the link {link} watches {v}"
    );
    ensure!(
        v[2] == link,
        "the link does not round-trip: {link} became {}",
        v[2]
    );
    // Back to the paper's front: the link drops front= and the member.
    h.choose(&[("front-kind", "paper")]).await?;
    let hash = h.js("return location.hash;").await?;
    ensure!(
        hash.as_str()
            .is_some_and(|s| !s.contains("front=") && !s.contains("member=")),
        "the paper's front keeps {hash}"
    );
    // A bad value: a notice, the paper's front.
    h.goto("about:blank").await?;
    h.goto(&h.url("#v=1&mode=watch&input=1&front=sideways"))
        .await?;
    h.wait_for(
        &format!("{PANEL}.ready === 'true' && !!{PANEL}.front"),
        LOAD,
    )
    .await?;
    let notice = h
        .js("const n = document.querySelector('#pl-notice'); return n.hidden ? '' : n.textContent;")
        .await?;
    let notice = notice.as_str().unwrap_or_default().to_string();
    ensure!(
        notice.contains("front") && notice.contains("paper's front"),
        "no visible notice for front=sideways: {notice:?}"
    );
    ensure!(
        h.js(&format!("return {PANEL}.front;")).await? == "paper",
        "front=sideways does not watch the paper's front"
    );
    println!("    front=sideways: {notice}");
    h.assert_no_console_errors().await?;
    // No robust front file for the case: a notice, the paper's front stays.
    let missing = "www/policies/fronts/robust/front-equal-g3-i2.json";
    let _aside = Aside::new(h, missing)?;
    h.goto("about:blank").await?;
    h.goto(&h.url("#v=1&mode=watch&speeds=equal&goal=3&input=2&tier=end&seed=1&front=robust"))
        .await?;
    h.wait_for_allowing_errors(
        &format!("{PANEL}.ready === 'true' && {PANEL}.front === 'paper' && !!{PANEL}.outcome"),
        LOAD,
    )
    .await?;
    let notice = h
        .js("const n = document.querySelector('#pl-notice'); return n.hidden ? '' : n.textContent;")
        .await?;
    let notice = notice.as_str().unwrap_or_default().to_string();
    ensure!(
        notice.contains("No robust front could be loaded") && notice.contains(missing),
        "no clear notice for the missing robust front: {notice:?}"
    );
    let v = h
        .js("return [document.querySelector('#pl-front-kind').value, location.hash];")
        .await?;
    ensure!(
        v[0] == "paper" && v[1].as_str().is_some_and(|s| !s.contains("front=")),
        "after a missing robust front the panel shows {v}"
    );
    println!("    missing robust front: {notice}");
    h.screenshot("robust-missing-1440").await?;
    // The only errors: the missing file's failed fetch.
    let errors = h.console_errors().await?;
    ensure!(
        errors.iter().all(|e| e.contains("front-equal-g3-i2.json")),
        "console errors other than the missing file: {errors:?}"
    );
    Ok(())
}

tests! {
    robust_front_in_watch: 240,
    robust_member_from_a_new_start: 150,
    robust_link_round_trip: 150,
}
