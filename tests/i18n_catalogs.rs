//! The page's catalogs (`www/i18n/<code>.json`, read by `www/lib/i18n.js`): one file per
//! language the core lists (`feint::viewstate::LANGUAGES`) and no other; every catalog
//! has every English key and none English lacks; every message keeps English's
//! placeholders (`{name}`) and, in a `.html` message, its tags; plural forms are named by
//! Intl.PluralRules' categories; every catalog's header names its language and, beside
//! English, gives the glossary of the game's terms.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use feint::viewstate::{LANGUAGES, PSEUDO_LANG};
use serde_json::{Map, Value};

const PLURAL_FORMS: [&str; 6] = ["zero", "one", "two", "few", "many", "other"];
/// The game's terms every glossary translates, chosen once per language.
const TERMS: [&str; 5] = ["invader", "defender", "feint", "belief", "front"];

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("www/i18n")
}

fn catalog(code: &str) -> Map<String, Value> {
    let path = dir().join(format!("{code}.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    match serde_json::from_str::<Value>(&text) {
        Ok(Value::Object(m)) => m,
        Ok(_) => panic!("{path:?} is not a JSON object"),
        Err(e) => panic!("{path:?} is not JSON: {e}"),
    }
}

/// The messages of a catalog: every key not starting with `_`.
fn messages(cat: &Map<String, Value>) -> BTreeMap<&str, &Value> {
    cat.iter()
        .filter(|(k, _)| !k.starts_with('_'))
        .map(|(k, v)| (k.as_str(), v))
        .collect()
}

/// The `{name}` placeholders of a message text.
fn placeholders(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = text;
    while let Some(i) = rest.find('{') {
        let tail = &rest[i + 1..];
        match tail.find('}') {
            Some(j)
                if j > 0
                    && tail[..j]
                        .chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '_') =>
            {
                out.insert(tail[..j].to_string());
                rest = &tail[j + 1..];
            }
            _ => rest = tail,
        }
    }
    out
}

/// The tags of a `.html` message, in order (`<strong class="x">`, `</strong>`, …).
fn tags(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find('<') {
        match rest[i..].find('>') {
            Some(j) => {
                out.push(rest[i..i + j + 1].to_string());
                rest = &rest[i + j + 1..];
            }
            None => break,
        }
    }
    out
}

/// A message's texts: itself, or each of its plural forms (checked to be named right).
fn forms<'a>(code: &str, key: &str, v: &'a Value) -> Vec<(&'a str, &'a str)> {
    match v {
        Value::String(s) => {
            assert!(!s.trim().is_empty(), "{code}.json: {key} is empty");
            vec![("", s.as_str())]
        }
        Value::Object(m) => {
            assert!(
                m.contains_key("other"),
                "{code}.json: the plural message {key} has no \"other\" form"
            );
            m.iter()
                .map(|(form, s)| {
                    assert!(
                        PLURAL_FORMS.contains(&form.as_str()),
                        "{code}.json: {key} has the form {form:?}, not a plural category ({PLURAL_FORMS:?})"
                    );
                    let s = s.as_str().unwrap_or_else(|| {
                        panic!("{code}.json: {key}.{form} is not a string")
                    });
                    assert!(!s.trim().is_empty(), "{code}.json: {key}.{form} is empty");
                    (form.as_str(), s)
                })
                .collect()
        }
        _ => panic!("{code}.json: {key} is neither a string nor plural forms"),
    }
}

#[test]
fn one_catalog_per_listed_language() {
    let mut on_disk: Vec<String> = std::fs::read_dir(dir())
        .expect("www/i18n")
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().into_string().ok())
        .filter_map(|n| n.strip_suffix(".json").map(String::from))
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = LANGUAGES.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(
        on_disk, listed,
        "www/i18n/ must hold one catalog per language of feint::viewstate::LANGUAGES"
    );
    assert_eq!(
        LANGUAGES[0], "en",
        "English comes first: it is the fallback"
    );
    assert!(
        !LANGUAGES.contains(&PSEUDO_LANG),
        "the pseudo-locale is generated, not shipped"
    );
}

#[test]
fn every_catalog_has_every_english_message_and_its_placeholders() {
    let en = catalog("en");
    let english = messages(&en);
    assert!(english.len() > 100, "en.json holds the page's words");
    for (key, v) in &english {
        for (_, text) in forms("en", key, v) {
            let open = text.matches('<').count();
            assert!(
                key.ends_with(".html") || open == 0,
                "en.json: {key} has markup but its key does not end in .html"
            );
        }
    }
    for code in LANGUAGES.iter().filter(|c| **c != "en") {
        let cat = catalog(code);
        let theirs = messages(&cat);
        let missing: Vec<_> = english
            .keys()
            .filter(|k| !theirs.contains_key(*k))
            .collect();
        let extra: Vec<_> = theirs
            .keys()
            .filter(|k| !english.contains_key(*k))
            .collect();
        assert!(missing.is_empty(), "{code}.json lacks {missing:?}");
        assert!(
            extra.is_empty(),
            "{code}.json has keys English lacks: {extra:?}"
        );
        for (key, v) in &english {
            let en_forms = forms("en", key, v);
            let want = placeholders(en_forms.last().map(|f| f.1).unwrap_or_default());
            let want_tags = {
                let mut t = tags(en_forms[0].1);
                t.sort();
                t
            };
            for (form, text) in forms(code, key, theirs[key]) {
                let got = placeholders(text);
                // A plural form other than "other" may say its number in words.
                let ok = if form.is_empty() || form == "other" {
                    got == want
                } else {
                    got.is_subset(&want) && want.difference(&got).all(|p| p == "count")
                };
                assert!(
                    ok,
                    "{code}.json: {key}{} has the placeholders {got:?}, English {want:?}",
                    if form.is_empty() {
                        String::new()
                    } else {
                        format!(".{form}")
                    }
                );
                if key.ends_with(".html") {
                    let mut t = tags(text);
                    t.sort();
                    assert_eq!(t, want_tags, "{code}.json: {key} must keep English's tags");
                }
            }
        }
    }
}

#[test]
fn every_catalog_names_its_language_and_its_terms() {
    for code in LANGUAGES {
        let cat = catalog(code);
        let meta = cat
            .get("_meta")
            .and_then(Value::as_object)
            .unwrap_or_else(|| panic!("{code}.json has no \"_meta\" header object"));
        assert!(
            meta.get("language")
                .and_then(Value::as_str)
                .is_some_and(|s| !s.is_empty()),
            "{code}.json: _meta.language names the language"
        );
        if code == "en" {
            continue;
        }
        let glossary = meta
            .get("glossary")
            .and_then(Value::as_object)
            .unwrap_or_else(|| panic!("{code}.json: _meta.glossary is an object"));
        for term in TERMS {
            assert!(
                glossary
                    .get(term)
                    .and_then(Value::as_str)
                    .is_some_and(|s| !s.is_empty()),
                "{code}.json: the glossary translates {term:?}"
            );
        }
    }
}

#[test]
fn placeholders_and_tags_are_read_as_the_page_reads_them() {
    assert_eq!(
        placeholders("Caught at t = {time} s, {count} {x y} {}"),
        ["count", "time"].iter().map(|s| s.to_string()).collect()
    );
    assert_eq!(
        tags("a <strong class=\"x\">b</strong>"),
        ["<strong class=\"x\">", "</strong>"]
    );
}
