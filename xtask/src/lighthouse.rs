//! `cargo xtask bench-web --only lighthouse`: Lighthouse ([`tools::LIGHTHOUSE`], from npm)
//! against the dist folder served as `cargo xtask serve --dist` serves it (hashed names,
//! pre-compressed copies, cache headers), in its mobile preset (a mid-range phone on a
//! throttled 4G link, simulated) and its desktop preset, on the first visit to chapter 1
//! (`#learn=1`). Each preset runs [`Runs`] times and the run with the median performance
//! score is reported: the four category scores, LCP, TBT, CLS, and the bytes and requests
//! of the visit. Every report is kept as JSON under `target/bench-web/lighthouse/`.
//!
//! It is a benchmark, not a test: it fails only when Lighthouse itself fails. Lighthouse
//! scales the main thread's measured work by its simulated phone's slowdown, so a loaded
//! machine lowers the mobile score; the load average is printed beside the figures.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{bail, Context, Result};
use serde_json::{json, Value};

use crate::serve::{self, Mount};
use crate::{tools, wasm};

/// Lighthouse runs per preset (`--lighthouse-runs`); the median by performance is kept.
pub struct Runs(pub usize);

/// The page's first visit as a link opens it: chapter 1 of the guided tour.
const FIRST_VISIT: &str = "#learn=1";

/// The URL prefix the site is served under: a subpath, as a host would.
const SUBPATH: &str = "/feint/";

/// Chromium's flags: headless as root in a sandbox-less container, and none of the
/// background connections that this machine's closed network refuses.
const CHROME_FLAGS: &[&str] = &[
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-dev-shm-usage",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-quic",
    "--no-first-run",
];

/// What one preset's reported run measured.
pub struct Preset {
    pub name: &'static str,
    pub report: Value,
    pub path: PathBuf,
}

/// The load average over the last minute, as `/proc/loadavg` gives it.
fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|l| l.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "?".into())
}

/// Write the dist folder, serve it, run every preset; print and return the figures.
pub fn run(root: &Path, runs: &Runs) -> Result<Value> {
    let dir = wasm::target_dir(root).join("bench-web/lighthouse");
    std::fs::create_dir_all(&dir)?;
    // Its own npm folder: an install with --no-save prunes what else a folder holds.
    let cli = tools::ensure_lighthouse(&dir.join("npm"))?;
    let site = dir.join("site");
    wasm::dist(root, &site)?;
    let addr = serve::spawn(
        serve::bind(0)?,
        vec![Mount::new(SUBPATH, &site, None)?],
        false,
    )?;
    let url = format!("http://{addr}{SUBPATH}{FIRST_VISIT}");
    let load_before = load();
    let mut presets = Vec::new();
    for (name, preset) in [("mobile", None), ("desktop", Some("desktop"))] {
        let mut reports = Vec::new();
        for k in 1..=runs.0 {
            let path = dir.join(format!("{name}-{k}.json"));
            lighthouse(&cli, &url, preset, &path)?;
            let text = std::fs::read_to_string(&path)
                .with_context(|| format!("reading {}", path.display()))?;
            let report: Value = serde_json::from_str(&text)
                .with_context(|| format!("{} is not a Lighthouse report", path.display()))?;
            if let Some(e) = report["runtimeError"]["message"].as_str() {
                bail!("Lighthouse ({name}) could not load {url}: {e}");
            }
            println!("    lighthouse {name} run {k}: {}", one_line(&report));
            reports.push((report, path));
        }
        reports.sort_by(|a, b| score(&a.0, "performance").total_cmp(&score(&b.0, "performance")));
        let (report, path) = reports.swap_remove(reports.len() / 2);
        presets.push(Preset { name, report, path });
    }
    let load_after = load();
    let mut summary = serde_json::Map::new();
    println!();
    for p in &presets {
        println!(
            "lighthouse {:<14} {} (median of {} by performance; {})",
            p.name,
            one_line(&p.report),
            runs.0,
            p.path.display()
        );
        let (requests, bytes) = first_visit(&p.report);
        for category in ["performance", "accessibility", "best-practices", "seo"] {
            summary.insert(
                format!("lighthouse_{}_{}", p.name, category.replace('-', "_")),
                json!(score(&p.report, category)),
            );
        }
        for (key, audit) in [
            ("lcp_ms", "largest-contentful-paint"),
            ("fcp_ms", "first-contentful-paint"),
            ("tbt_ms", "total-blocking-time"),
            ("cls", "cumulative-layout-shift"),
        ] {
            summary.insert(
                format!("lighthouse_{}_{key}", p.name),
                p.report["audits"][audit]["numericValue"].clone(),
            );
        }
        summary.insert(format!("lighthouse_{}_requests", p.name), json!(requests));
        summary.insert(format!("lighthouse_{}_bytes", p.name), json!(bytes));
    }
    if let Some(mobile) = presets.first() {
        let (requests, bytes) = first_visit(&mobile.report);
        println!(
            "first visit {FIRST_VISIT:<13} {requests} requests, {bytes} bytes ({:.1} KiB) transferred (mobile run)",
            bytes as f64 / 1024.0
        );
        println!("                         {}", requests_line(&mobile.report));
    }
    println!("                         load average (1 min): {load_before} before, {load_after} after, on {} cores", std::thread::available_parallelism().map_or(1, |n| n.get()));
    summary.insert("lighthouse_load_before".into(), json!(load_before));
    summary.insert("lighthouse_load_after".into(), json!(load_after));
    Ok(Value::Object(summary))
}

/// One Lighthouse run of `url` with `preset` (Lighthouse's default, mobile, when `None`),
/// its JSON report written to `out`. Lighthouse runs in its own process group, which is
/// killed when it ends, so that no Chromium it started outlives it.
fn lighthouse(cli: &Path, url: &str, preset: Option<&str>, out: &Path) -> Result<()> {
    use std::os::unix::process::CommandExt;
    std::fs::remove_file(out).ok();
    let mut cmd = Command::new("node");
    cmd.arg(cli)
        .arg(url)
        .args([
            "--output=json",
            "--quiet",
            "--only-categories=performance,accessibility,best-practices,seo",
        ])
        // The full-page screenshot grows the viewport to the whole page after the load,
        // which would fetch what loads on scrolling; a first visit sees one screen.
        .arg("--disable-full-page-screenshot")
        .arg(format!("--output-path={}", out.display()))
        .arg(format!("--chrome-flags={}", CHROME_FLAGS.join(" ")))
        .env("CHROME_PATH", tools::CHROMIUM)
        .stdin(Stdio::null())
        .process_group(0);
    if let Some(p) = preset {
        cmd.arg(format!("--preset={p}"));
    }
    let mut child = cmd.spawn().context("starting Lighthouse (node)")?;
    let status = child.wait();
    let pgid = child.id();
    // Whatever Lighthouse left running in its group (a Chromium) ends with it.
    if let Err(e) = Command::new("kill")
        .args(["-KILL", "--", &format!("-{pgid}")])
        .stderr(Stdio::null())
        .status()
    {
        eprintln!("could not end Lighthouse's process group {pgid}: {e}");
    }
    let status = status.context("waiting for Lighthouse")?;
    if !status.success() || !out.is_file() {
        bail!("Lighthouse failed on {url} ({status}); its messages are above");
    }
    Ok(())
}

/// A category's score out of 100 (NaN when it is missing).
fn score(report: &Value, category: &str) -> f64 {
    report["categories"][category]["score"]
        .as_f64()
        .map_or(f64::NAN, |s| (s * 100.0).round())
}

/// The scores and the main metrics on one line.
fn one_line(report: &Value) -> String {
    let ms = |audit: &str| {
        report["audits"][audit]["numericValue"]
            .as_f64()
            .unwrap_or(f64::NAN)
    };
    let (requests, bytes) = first_visit(report);
    format!(
        "performance {}, accessibility {}, best practices {}, SEO {}; FCP {:.2} s, LCP {:.2} s, TBT {:.0} ms, CLS {:.3}; {requests} requests, {:.1} KiB",
        score(report, "performance"),
        score(report, "accessibility"),
        score(report, "best-practices"),
        score(report, "seo"),
        ms("first-contentful-paint") / 1000.0,
        ms("largest-contentful-paint") / 1000.0,
        ms("total-blocking-time"),
        ms("cumulative-layout-shift"),
        bytes as f64 / 1024.0,
    )
}

/// The network requests of the visit (data: URLs are no requests).
fn requests(report: &Value) -> Vec<&Value> {
    report["audits"]["network-requests"]["details"]["items"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter(|r| r["url"].as_str().is_some_and(|u| u.starts_with("http")))
                .collect()
        })
        .unwrap_or_default()
}

/// Requests made and bytes transferred (headers included) by the visit.
fn first_visit(report: &Value) -> (usize, u64) {
    let rs = requests(report);
    let bytes = rs
        .iter()
        .filter_map(|r| r["transferSize"].as_f64())
        .sum::<f64>();
    (rs.len(), bytes as u64)
}

/// Every request of the visit, largest first: its file and KiB transferred.
fn requests_line(report: &Value) -> String {
    let mut rs: Vec<(String, f64)> = requests(report)
        .iter()
        .map(|r| {
            let url = r["url"].as_str().unwrap_or("");
            let path = url.split(SUBPATH).nth(1).unwrap_or(url);
            let file = if path.is_empty() { "index.html" } else { path };
            (
                file.to_string(),
                r["transferSize"].as_f64().unwrap_or(0.0) / 1024.0,
            )
        })
        .collect();
    rs.sort_by(|a, b| b.1.total_cmp(&a.1));
    rs.iter()
        .map(|(f, kib)| format!("{f} {kib:.1}"))
        .collect::<Vec<_>>()
        .join(", ")
        + " (KiB)"
}
