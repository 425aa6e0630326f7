//! End-to-end tests of the watch and play panel's defender (`#pl-defender`,
//! `www/play/defender.js`) and the Bayesian defender's posterior (`#pl-posterior`,
//! `www/play/posterior.js`). The page's side of the contract is commented at the top of
//! play.js: `#play-panel`'s dataset `defender`, `evolvedAgainst` and `posterior`, and
//! `window.__feint.posterior()`.

use std::time::Duration;

use anyhow::{ensure, Context, Result};

use super::{Harness, Test, TestFuture, LOAD, PANEL};

/// The defenders the page offers: `#pl-defender`'s option values (the core's list).
async fn offered(h: &Harness) -> Result<Vec<String>> {
    let v = h
        .js("return Array.from(document.querySelectorAll('#pl-defender option'), (o) => o.value);")
        .await?;
    let list: Vec<String> = serde_json::from_value(v)?;
    ensure!(
        list.len() >= 4,
        "#pl-defender offers {list:?}, not every defender"
    );
    Ok(list)
}

/// The watched game against each defender the page offers, with the front evolved against
/// it, equals `feint play --defender D --evolved-against D --json` bit for bit, trajectory
/// and (for bayes) the posterior; the non-deceptive invader and a scenario without such
/// fronts (faster defender: the paper's fronts, and the page says so) too.
async fn watch_each_defender_matches_native(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    h.open_panel().await?;
    let defenders = offered(h).await?;
    // (speeds, goal, input (0 = non-deceptive))
    let cases: [(&str, u8, u8); 3] = [
        ("superior-invader", 2, 1),
        ("equal", 1, 3),
        ("superior-defender", 3, 2),
    ];
    let mut posteriors = 0;
    for d in &defenders {
        for (k, (speeds, goal, input)) in cases.into_iter().enumerate() {
            // The non-deceptive invader once per defender, in the last case's place.
            let input = if k == 2 && d.starts_with("guard") {
                0
            } else {
                input
            };
            let (g, i) = (goal.to_string(), input.to_string());
            h.choose(&[
                ("mode", "watch"),
                ("tier", "end"),
                ("speeds", speeds),
                ("goal", &g),
                ("defender", d),
                ("input", &i),
            ])
            .await?;
            h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
            let shown = h
                .js(&format!(
                    "return [{PANEL}.defender, {PANEL}.evolvedAgainst || '', document.querySelector('#pl-info').textContent];"
                ))
                .await?;
            ensure!(
                shown[0] == d.as_str(),
                "the panel plays against {}, not {d}",
                shown[0]
            );
            let mut args: Vec<String> = ["--speeds", speeds, "--goal", &g, "--defender", d]
                .iter()
                .map(|s| s.to_string())
                .collect();
            if input == 0 {
                args.push("--non-deceptive".into());
            } else {
                let against = shown[1].as_str().unwrap_or_default();
                let want = if speeds == "superior-defender" {
                    "distance-decrease"
                } else {
                    d.as_str()
                };
                ensure!(
                    against == want,
                    "{speeds} against {d}: the front is the one evolved against {against:?}, not {want}"
                );
                let info = shown[2].as_str().unwrap_or_default();
                ensure!(
                    (against == d.as_str()) != info.contains("No fronts evolved against"),
                    "{speeds} against {d}: the info does not say whose front it is: {info:?}"
                );
                args.extend([
                    "--input".into(),
                    i.clone(),
                    "--evolved-against".into(),
                    against.into(),
                ]);
            }
            let argv: Vec<&str> = args.iter().map(String::as_str).collect();
            let native = h.same_as_native_play(&argv).await?;
            if native["posterior"].is_null() {
                let hidden = h
                    .js("return document.querySelector('#pl-posterior').hidden;")
                    .await?;
                ensure!(hidden == true, "{d}: posterior bars without a posterior");
            } else {
                posteriors += 1;
            }
        }
    }
    ensure!(
        posteriors > 0,
        "no defender the page offers kept a posterior"
    );
    h.assert_no_console_errors().await
}

/// Pixels of the timeline in the posterior band's colour (the belief's, at the band's
/// opacity over the field).
const BAND_PIXELS: &str = "const c = document.querySelector('#pl-timeline'); const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0; for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 238) <= 4 && Math.abs(d[i + 1] - 215) <= 4 && Math.abs(d[i + 2] - 225) <= 4) n++;
  return n;";

/// The Bayesian defender's posterior is drawn: three bars beside the field that follow the
/// row on screen (and sum to 1), and a band on the timeline; in a live game too, at 1440
/// and 390 px.
async fn posterior_bars_and_band(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    h.goto(&h.url(
        "#v=1&mode=watch&speeds=superior-invader&goal=2&input=1&tier=4&seed=1&defender=bayes:kappa=1",
    ))
    .await?;
    h.wait_for(
        &format!("{PANEL}.ready === 'true' && !!{PANEL}.posterior"),
        LOAD,
    )
    .await?;
    h.scroll_to("#play-panel", "start").await?;
    h.wait_for(&format!("Number({PANEL}.step) > 60"), LOAD)
        .await?;
    h.click("#pl-play").await?; // pause on one instant
    let v = h
        .js(&format!(
            "const p = {PANEL}.posterior.split(',').map(Number); const k = Number({PANEL}.step);
             const a = window.__feint.posterior().slice(3 * k, 3 * k + 3);
             const bars = Array.from(document.querySelectorAll('#pl-posterior .pl-post-fill'), (b) => b.getBoundingClientRect().height);
             const f = document.querySelector('#pl-field').getBoundingClientRect(), b = document.querySelector('#pl-posterior').getBoundingClientRect();
             return [p, a, bars, f.right <= b.left + 1 && b.top < f.bottom, document.documentElement.scrollWidth <= window.innerWidth];"
        ))
        .await?;
    let p: Vec<f64> = serde_json::from_value(v[0].clone())?;
    let a: Vec<f64> = serde_json::from_value(v[1].clone())?;
    let bars: Vec<f64> = serde_json::from_value(v[2].clone())?;
    ensure!(p.len() == 3, "the posterior on screen is {p:?}");
    ensure!(
        (p.iter().sum::<f64>() - 1.0).abs() < 1e-3,
        "the posterior on screen sums to {}",
        p.iter().sum::<f64>()
    );
    ensure!(
        p.iter().zip(&a).all(|(x, y)| (x - y).abs() < 1e-4),
        "the bars show {p:?}, the game's posterior at the row on screen is {a:?}"
    );
    let (hi, lo) = (
        (0..3).fold(0, |b, j| if p[j] > p[b] { j } else { b }),
        (0..3).fold(0, |b, j| if p[j] < p[b] { j } else { b }),
    );
    ensure!(
        bars[hi] > bars[lo],
        "the bars' heights {bars:?} do not follow the posterior {p:?}"
    );
    ensure!(v[3] == true, "the bars are not beside the field");
    ensure!(v[4] == true, "horizontal scrolling at 1440 px");
    let band = h.js(BAND_PIXELS).await?.as_u64().unwrap_or(0);
    ensure!(
        band > 200,
        "the timeline has no posterior band ({band} pixels)"
    );
    println!("    posterior on screen {p:?}, bar heights {bars:?} px; timeline band {band} px");
    h.screenshot("defender-bayes-watch-1440").await?;
    // The paper's defender keeps no posterior: no bars, no band.
    h.choose(&[("defender", "distance-decrease")]).await?;
    h.wait_for(
        &format!("!{PANEL}.posterior && document.querySelector('#pl-posterior').hidden"),
        LOAD,
    )
    .await?;
    h.wait_for(&format!("Number({PANEL}.step) > 5"), LOAD)
        .await?;
    let none = h.js(BAND_PIXELS).await?.as_u64().unwrap_or(u64::MAX);
    ensure!(
        none < band / 10,
        "a band without a posterior ({none} pixels)"
    );
    // A phone: the bars go under the field, nothing scrolls sideways.
    h.set_viewport(390, 844).await?;
    h.choose(&[("defender", "bayes:kappa=1"), ("tier", "1")])
        .await?;
    h.wait_for(
        &format!("!!{PANEL}.posterior && Number({PANEL}.step) > 40"),
        LOAD,
    )
    .await?;
    h.click("#pl-play").await?;
    let w = h
        .js("const f = document.querySelector('#pl-field').getBoundingClientRect(), b = document.querySelector('#pl-posterior').getBoundingClientRect();
             return [document.documentElement.scrollWidth, window.innerWidth, b.top >= f.bottom - 1, f.width];")
        .await?;
    ensure!(
        w[0].as_f64() <= w[1].as_f64(),
        "horizontal scrolling at 390 px with the posterior: {w}"
    );
    ensure!(
        w[2] == true,
        "at 390 px the bars are not under the field: {w}"
    );
    ensure!(
        w[3].as_f64().unwrap_or(0.0) >= 280.0,
        "the field is {} px wide at 390 px",
        w[3]
    );
    h.scroll_to("#pl-field", "start").await?;
    h.screenshot("defender-bayes-watch-390").await?;
    // A live game against bayes: the posterior follows each step (a goal key starts a
    // game that waits for its player).
    h.choose(&[("mode", "hlp"), ("tier", "4")]).await?;
    h.js("document.querySelector('#pl-field').focus();").await?;
    h.keys("2").await?;
    h.wait_for(
        &format!("Number({PANEL}.step) > 20 && !!{PANEL}.posterior"),
        Duration::from_secs(30),
    )
    .await?;
    let live = h
        .js(&format!(
            "const a = window.__feint.posterior(); return [a.length, 3 * Number({PANEL}.steps)];"
        ))
        .await?;
    ensure!(
        live[0].as_u64() >= Some(60) && live[0].as_u64() <= live[1].as_u64(),
        "the live game's posterior has {} values for {} rows' worth",
        live[0],
        live[1]
    );
    h.screenshot("defender-bayes-play-390").await?;
    h.assert_no_console_errors().await
}

/// The panel's view: the defender select, what the panel plays, the hash.
const VIEW: &str = "const d = document.querySelector('#play-panel').dataset;
  return { defender: document.querySelector('#pl-defender').value, playing: d.defender, speeds: document.querySelector('#pl-speeds').value, input: document.querySelector('#pl-input').value, hash: location.hash };";

/// `defender=` in a link: opened, kept by the page's own link, by Copy link and by the
/// embed code; parameters other than the shipped ones are offered and played; a bad value
/// gives a notice and the paper's defender.
async fn defender_link_round_trip(h: &Harness) -> Result<()> {
    h.set_viewport(1440, 900).await?;
    let link = "#v=1&mode=watch&speeds=equal&goal=1&input=2&tier=16&seed=1&defender=guard";
    h.goto(&h.url(link)).await?;
    h.wait_for(&format!("{PANEL}.ready === 'true' && !!{PANEL}.hash"), LOAD)
        .await?;
    let a = h.js(VIEW).await?;
    ensure!(
        a["defender"] == "guard" && a["playing"] == "guard" && a["input"] == "2",
        "the link said guard: {a}"
    );
    let hash = a["hash"].as_str().unwrap_or_default().to_string();
    ensure!(
        hash.contains("&defender=guard"),
        "the page's hash is {hash:?}"
    );
    h.open(&hash).await?;
    h.wait_for(&format!("!!{PANEL}.hash"), LOAD).await?;
    let b = h.js(VIEW).await?;
    ensure!(a == b, "the round trip changed the view: {a} then {b}");
    h.ensure_copy_link(&hash).await?;
    h.click("#pl-copy-embed").await?;
    let code = h.js(&format!("return {PANEL}.shared;")).await?;
    ensure!(
        code.as_str()
            .is_some_and(|s| s.contains("defender=guard") && s.contains("hide=")),
        "the embed code lost the defender: {code}"
    );
    // Choosing another defender writes it into the link.
    h.choose(&[("defender", "smoothed:tau=0.5")]).await?;
    let c = h.js(VIEW).await?;
    ensure!(
        c["hash"]
            .as_str()
            .is_some_and(|s| s.contains("&defender=smoothed:tau=0.5")),
        "the link does not follow the select: {c}"
    );
    // Other parameters than the shipped ones: offered, played, the paper's fronts.
    h.open("#v=1&mode=watch&speeds=equal&goal=1&input=2&tier=end&seed=1&defender=bayes:kappa=2.5")
        .await?;
    // Off screen nothing advances: the panel is scrolled to, then the game ends.
    h.scroll_to("#play-panel", "start").await?;
    h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
    let d = h.js(VIEW).await?;
    ensure!(
        d["defender"] == "bayes:kappa=2.5" && d["playing"] == "bayes:kappa=2.5",
        "bayes:kappa=2.5 from the link is not played: {d}"
    );
    let native = h
        .same_as_native_play(&[
            "--speeds",
            "equal",
            "--goal",
            "1",
            "--input",
            "2",
            "--defender",
            "bayes:kappa=2.5",
        ])
        .await?;
    ensure!(
        !native["posterior"].is_null(),
        "feint play --defender bayes:kappa=2.5 kept no posterior"
    );
    // Bad values: a visible notice, the paper's defender, no error.
    for bad in ["sherlock", "bayes:kappa=-1", "guard:kappa=2"] {
        h.open(&format!("#v=1&mode=watch&defender={bad}")).await?;
        let notice = h.shown_text("#pl-notice").await?;
        ensure!(
            notice.contains("defender") && notice.contains("using the default"),
            "no visible notice for defender={bad}: {notice:?}"
        );
        let e = h.js(VIEW).await?;
        ensure!(
            e["defender"] == "distance-decrease" && e["playing"] == "distance-decrease",
            "defender={bad} did not fall back to the paper's: {e}"
        );
        ensure!(
            !e["hash"].as_str().unwrap_or_default().contains("defender"),
            "the page's link kept the bad defender: {e}"
        );
        println!("    defender={bad}: {notice}");
    }
    h.scroll_to("#play-panel", "start").await?;
    h.screenshot("defender-bad-link").await?;
    h.assert_no_console_errors()
        .await
        .context("after the bad links")
}

tests! {
    watch_each_defender_matches_native: 300,
    posterior_bars_and_band: 150,
    defender_link_round_trip: 150,
}
