//! End-to-end tests of the page's languages (`www/lib/i18n.js`, `www/i18n/`, `lang=` of the
//! view state): the walk over every chapter, the sandbox in each mode, an end card and a
//! notice, at 1440 and 390 px. In the pseudo-locale (`lang=qps`) every visible text and
//! every `aria-label` is wrapped in ⟦…⟧ (apart from numbers, goal names and the proper
//! names below), no view scrolls sideways and no label or button clips its text; in each
//! shipped language no visible text equals the English one of the same view (apart from
//! the words below). `#learn=1&lang=de` opens chapter 1 in German, Copy link keeps
//! `lang`, an unknown `lang=` gets a notice and English. Screenshots of chapter 1 and the
//! sandbox in each language at 390 px: `target/e2e/i18n-<lang>-*.png`.

use std::collections::BTreeSet;
use std::time::Duration;

use anyhow::{ensure, Result};
use serde_json::json;

use super::{Harness, Test, TestFuture, LOAD, PANEL};

tests! {
    i18n_link_and_picker: 120,
    i18n_pseudo_walk: 900,
    i18n_languages_walk: 900,
}

/// Proper names and symbols that stay as they are in every language, the pseudo-locale too.
const NAMES: [&str; 21] = [
    "feint",
    "NSGA-II",
    "WebAssembly",
    "FACL",
    "HLP",
    "LLP",
    "JSON",
    "feint-front",
    "feint-llp",
    "English",
    "Deutsch",
    "Español",
    "W",
    "I",
    "D",
    "φ",
    "α",
    "β",
    "d_ID",
    "d_G",
    "ID",
];

/// Words a shipped language may share with English (the same word, or a proper name).
const SAME_WORDS: [&str; 6] = ["Front", "Population", "Agent", "Workers", "Start", "Pause"];

/// Whole texts every language shows as they are: the paper's title, cited in the footer.
const PROPER_TEXTS: [&str; 1] = ["Learning multi-objective deception in a two-player differential game using reinforcement learning and multi-objective genetic algorithm"];

/// A played game to its end at the fastest speed.
const GAME: Duration = Duration::from_secs(120);

/// The page's words on screen, by a walk of the document (run in the page, `__NAMES__`
/// the proper names): `{texts, outside, labels, sideways, clipped}`. `texts`: every visible
/// text node's text, trimmed; `outside`: the visible texts with letters outside ⟦…⟧ (the
/// brackets counted over the whole document in order, so a message's inline markup stays
/// inside its brackets), proper names, goal names and triangle names removed first;
/// `labels`: every `aria-label` and `title` of a shown element and the text each visible
/// select shows; `sideways`: the page is wider than the viewport; `clipped`: labels and
/// buttons whose text is wider than their box.
const WALK: &str = r#"
const names = __NAMES__;
const esc = (n) => n.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const whole = names.map((n) => new RegExp(`(?<![\\p{L}\\p{N}_])${esc(n)}(?![\\p{L}\\p{N}_])`, 'gu'));
const strip = (s) => {
  let r = ' ' + s + ' ';
  for (const re of whole) r = r.replace(re, ' ');
  return r.replace(/(?<![\p{L}\p{N}_])[GT]\d+(?![\p{L}\p{N}_])/gu, ' ');
};
const hasLetters = (s) => /\p{L}/u.test(strip(s));
const shown = (el) => el && el.checkVisibility({ checkOpacity: true, checkVisibilityCSS: true }) && el.getClientRects().length > 0;
const texts = [];
const outside = [];
let depth = 0;
const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
for (let n = walker.nextNode(); n; n = walker.nextNode()) {
  const p = n.parentElement;
  if (!p || p.closest('script, style, template, option, textarea')) continue;
  const visible = shown(p);
  let out = '';
  for (const ch of n.data) {
    if (ch === '\u27e6') depth++;
    else if (ch === '\u27e7') depth = Math.max(0, depth - 1);
    else if (depth === 0) out += ch;
  }
  const text = n.data.trim();
  if (!visible || !text) continue;
  texts.push(text);
  if (hasLetters(out)) outside.push(`${text.slice(0, 80)} (in ${p.tagName.toLowerCase()}${p.id ? '#' + p.id : ''}${p.className ? '.' + String(p.className).split(' ')[0] : ''})`);
}
const labels = [];
const wrapped = (s) => { const t = s.trim(); return t.startsWith('\u27e6') && t.endsWith('\u27e7'); };
const unwrapped = [];
for (const el of document.querySelectorAll('[aria-label], [title]')) {
  if (!shown(el) && !(el.tagName === 'CANVAS' && el.closest('[hidden]') === null && el.getClientRects().length > 0)) continue;
  for (const a of ['aria-label', 'title']) {
    const v = el.getAttribute(a);
    if (v === null || !v.trim()) continue;
    labels.push(v.trim());
    if (!wrapped(v) && hasLetters(v)) unwrapped.push(`${a} ${JSON.stringify(v.slice(0, 80))} (on ${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''})`);
  }
}
for (const s of document.querySelectorAll('select')) {
  if (!shown(s) || s.id === 'lang-picker') continue;
  const o = s.options[s.selectedIndex];
  if (!o) continue;
  labels.push(o.text.trim());
  if (!wrapped(o.text) && hasLetters(o.text)) unwrapped.push(`option ${JSON.stringify(o.text.slice(0, 80))} (of select#${s.id})`);
}
if (!wrapped(document.title)) unwrapped.push(`the document's title ${JSON.stringify(document.title)}`);
const sideways = document.documentElement.scrollWidth > window.innerWidth;
const clipped = [];
for (const el of document.querySelectorAll('label, button, summary, legend')) {
  if (!shown(el)) continue;
  if (el.scrollWidth > el.clientWidth + 1) clipped.push(`${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''} ${JSON.stringify(el.textContent.trim().slice(0, 60))}: ${el.scrollWidth} > ${el.clientWidth}`);
}
return { texts, outside, labels, unwrapped, sideways: sideways ? `${document.documentElement.scrollWidth} > ${window.innerWidth}` : '', clipped, lang: document.documentElement.lang };
"#;

/// What one view shows (see [`WALK`]).
struct Seen {
    texts: Vec<String>,
    labels: Vec<String>,
    problems: Vec<String>,
}

async fn walk(h: &Harness, view: &str) -> Result<Seen> {
    let v = h
        .js(&WALK.replace("__NAMES__", &json!(NAMES).to_string()))
        .await?;
    let list = |k: &str| -> Vec<String> {
        v[k].as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|x| x.as_str().map(String::from))
                    .collect()
            })
            .unwrap_or_default()
    };
    let mut problems = Vec::new();
    for t in list("outside") {
        problems.push(format!("{view}: text not from the catalog: {t}"));
    }
    for t in list("unwrapped") {
        problems.push(format!("{view}: {t} not from the catalog"));
    }
    if let Some(s) = v["sideways"].as_str().filter(|s| !s.is_empty()) {
        problems.push(format!("{view}: the page scrolls sideways ({s})"));
    }
    for c in list("clipped") {
        problems.push(format!("{view}: clipped text: {c}"));
    }
    Ok(Seen {
        texts: list("texts"),
        labels: list("labels"),
        problems,
    })
}

/// The views of the walk, each opened from its link in `lang` (`None`: the browser's,
/// English in the tests): every chapter, the sandbox in each mode, an end card and a
/// notice. Returns (view name, what it showed).
async fn views(h: &Harness, lang: &str, width: u32) -> Result<Vec<(String, Seen)>> {
    let mut out = Vec::new();
    let suffix = if lang.is_empty() {
        String::new()
    } else {
        format!("&lang={lang}")
    };
    let chapters = {
        h.open(&format!("#v=1&learn=1{suffix}")).await?;
        h.js("return document.querySelectorAll('#learn-dots .learn-dot').length - 1;")
            .await?
            .as_u64()
            .unwrap_or(0)
    };
    ensure!(chapters >= 6, "the chapter bar shows {chapters} chapters");
    for n in 1..=chapters {
        h.open(&format!("#v=1&learn={n}{suffix}")).await?;
        h.wait_for(&format!("{PANEL}.learn === '{n}'"), LOAD)
            .await?;
        out.push((
            format!("chapter {n} at {width} px"),
            walk(h, &format!("chapter {n} at {width} px")).await?,
        ));
    }
    for mode in ["watch", "steer", "hlp"] {
        h.open(&format!("#v=1&mode={mode}{suffix}")).await?;
        if mode == "watch" {
            h.wait_for(&format!("!!{PANEL}.outcome"), LOAD).await?;
        }
        let name = format!("the sandbox, {mode}, at {width} px");
        out.push((name.clone(), walk(h, &name).await?));
    }
    // An end card: a played game at the fastest speed, started by its prompt.
    h.open(&format!(
        "#v=1&mode=steer&speeds=superior-defender&goal=1&tier=16{suffix}"
    ))
    .await?;
    h.wait_for(&format!("{PANEL}.waiting === 'true'"), LOAD)
        .await?;
    h.click("#pl-prompt").await?;
    h.wait_for(&format!("!!{PANEL}.endCard"), GAME).await?;
    h.scroll_to("#pl-end", "center").await?;
    let name = format!("an end card at {width} px");
    out.push((name.clone(), walk(h, &name).await?));
    // A notice: a link with a value the core cannot use.
    h.open(&format!("#v=1&mode=fly{suffix}")).await?;
    h.wait_for("!document.querySelector('#pl-notice').hidden", LOAD)
        .await?;
    let name = format!("a notice at {width} px");
    out.push((name.clone(), walk(h, &name).await?));
    Ok(out)
}

/// `#learn=1&lang=de` opens chapter 1 in German with `<html lang="de">`; Copy link and the
/// embed code keep `lang=de`; the picker reloads the page in the language it is set to;
/// an unknown `lang=` gets a notice and English.
async fn i18n_link_and_picker(h: &Harness) -> Result<()> {
    h.open("#learn=1&lang=de").await?;
    let title = h.text("#learn-title").await?;
    let lang = h.js("return document.documentElement.lang;").await?;
    ensure!(lang == "de", "<html lang> is {lang}, not de");
    ensure!(
        title == "1. Das Rennen",
        "chapter 1's title in German is {title:?}"
    );
    let picker = h
        .js("return document.querySelector('#lang-picker').value;")
        .await?;
    ensure!(picker == "de", "the language picker shows {picker}");
    // The chapters hide the sandbox's buttons: the page's own click, as the embed API's.
    h.js("document.querySelector('#pl-copy-link').click();")
        .await?;
    let link = h.js(&format!("return {PANEL}.shared;")).await?;
    ensure!(
        link.as_str()
            .is_some_and(|s| s.contains("#v=1&learn=1&") && s.ends_with("&lang=de")),
        "Copy link loses lang=de: {link}"
    );
    h.js("document.querySelector('#pl-copy-embed').click();")
        .await?;
    let embed = h.js(&format!("return {PANEL}.shared;")).await?;
    ensure!(
        embed.as_str().is_some_and(|s| s.contains("lang=de")),
        "the embed code loses lang=de: {embed}"
    );
    // The picker: Spanish, in a new load of the same view.
    h.js("const s = document.querySelector('#lang-picker'); s.value = 'es'; s.dispatchEvent(new Event('change'));")
        .await?;
    h.wait_for(
        &format!("document.documentElement.lang === 'es' && {PANEL}.ready === 'true'"),
        LOAD,
    )
    .await?;
    let title = h.text("#learn-title").await?;
    ensure!(
        title == "1. La carrera",
        "after picking Spanish, chapter 1 is {title:?}"
    );
    ensure!(
        h.js("return location.hash;")
            .await?
            .as_str()
            .is_some_and(|s| s.contains("lang=es")),
        "the picker's language is not in the link"
    );
    // An unknown language: a notice, and English.
    h.open("#v=1&learn=1&lang=xx").await?;
    let notice = h.shown_text("#pl-notice").await?;
    ensure!(
        notice.contains("language \"xx\"") && notice.contains("English"),
        "lang=xx gets the notice {notice:?}"
    );
    let title = h.text("#learn-title").await?;
    ensure!(
        title == "1. The race",
        "lang=xx shows chapter 1 as {title:?}"
    );
    h.assert_no_console_errors().await
}

/// Whether `text` holds a word a translation changes: not a proper name, one of
/// [`SAME_WORDS`], a goal (G1) or triangle (T3) name, a single letter or a number.
fn has_words(text: &str) -> bool {
    text.split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-'))
        .map(|w| w.trim_matches('-'))
        .filter(|w| w.chars().count() > 1 && w.chars().any(char::is_alphabetic))
        .any(|w| {
            let code = w.len() > 1
                && matches!(w.as_bytes()[0], b'G' | b'T')
                && w[1..].chars().all(|c| c.is_ascii_digit());
            !code && !NAMES.contains(&w) && !SAME_WORDS.contains(&w)
        })
}

/// The pseudo-locale at 1440 and 390 px: every visible text and label wrapped, nothing
/// sideways, nothing clipped.
async fn i18n_pseudo_walk(h: &Harness) -> Result<()> {
    let mut problems = Vec::new();
    for (width, height) in [(1440, 900), (390, 844)] {
        h.set_viewport(width, height).await?;
        for (_, seen) in views(h, "qps", width).await? {
            problems.extend(seen.problems);
        }
        if width == 390 {
            h.open("#v=1&learn=1&lang=qps").await?;
            h.screenshot("i18n-qps-chapter1-390").await?;
            h.open("#v=1&lang=qps").await?;
            h.scroll_to("#pl-sandbox", "start").await?;
            h.screenshot("i18n-qps-sandbox-390").await?;
        }
    }
    problems.dedup();
    ensure!(
        problems.is_empty(),
        "{} problems in lang=qps:\n  {}",
        problems.len(),
        problems.join("\n  ")
    );
    h.assert_no_console_errors().await
}

/// Each shipped language other than English: no visible text or label of a view equals
/// the English one of the same view (apart from [`SAME_WORDS`], proper names and text
/// without letters); no view scrolls sideways, no label or button clips; screenshots at
/// 390 px of chapter 1 and the sandbox in every language, English included.
async fn i18n_languages_walk(h: &Harness) -> Result<()> {
    let languages = {
        h.open("#v=1").await?;
        h.js("return Array.from(document.querySelectorAll('#lang-picker option')).map((o) => o.value);")
            .await?
    };
    let languages: Vec<String> = languages
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|x| x.as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    ensure!(
        languages.len() >= 3 && languages[0] == "en",
        "the picker offers {languages:?}"
    );
    let mut problems = Vec::new();
    for (width, height) in [(1440, 900), (390, 844)] {
        h.set_viewport(width, height).await?;
        let english = views(h, "en", width).await?;
        for lang in languages.iter().filter(|l| *l != "en") {
            let theirs = views(h, lang, width).await?;
            for ((view, en), (_, seen)) in english.iter().zip(&theirs) {
                let same: BTreeSet<&String> = en
                    .texts
                    .iter()
                    .chain(&en.labels)
                    .filter(|t| has_words(t))
                    .collect();
                for t in seen.texts.iter().chain(&seen.labels) {
                    if same.contains(t) && !PROPER_TEXTS.contains(&t.as_str()) {
                        problems.push(format!("{lang}, {view}: English text {t:?}"));
                    }
                }
                problems.extend(
                    seen.problems
                        .iter()
                        .filter(|p| p.contains("sideways") || p.contains("clipped"))
                        .map(|p| format!("{lang}, {p}")),
                );
            }
        }
    }
    for lang in &languages {
        h.open(&format!("#v=1&learn=1&lang={lang}")).await?;
        h.screenshot(&format!("i18n-{lang}-chapter1-390")).await?;
        h.open(&format!("#v=1&lang={lang}")).await?;
        h.scroll_to("#pl-sandbox", "start").await?;
        h.screenshot(&format!("i18n-{lang}-sandbox-390")).await?;
    }
    problems.sort();
    problems.dedup();
    ensure!(
        problems.is_empty(),
        "{} problems in the shipped languages:\n  {}",
        problems.len(),
        problems.join("\n  ")
    );
    h.assert_no_console_errors().await
}
