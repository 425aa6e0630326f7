//! The page's copies of the core's view-state lists: `www/lib/view-keys.js` (read by pages
//! that load no wasm) must list exactly [`feint::viewstate::KEYS`] in order, and the guided
//! explanation's chapter list in `www/learn/learn.js` must have [`feint::viewstate::CHAPTERS`]
//! entries, so that `learn=N` opens a chapter for every N the core accepts.

use std::path::Path;

fn read(rel: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("read {}: {e}", path.display()))
}

/// The items of the array literal that follows `marker` in `text`: the text between `[`
/// and the matching `]`, split at commas, trimmed, with empty items dropped.
fn array_after(text: &str, marker: &str) -> Vec<String> {
    let at = text
        .find(marker)
        .unwrap_or_else(|| panic!("{marker:?} not found"));
    let rest = &text[at + marker.len()..];
    let open = rest.find('[').expect("an array literal");
    let close = rest[open..].find(']').expect("the array's end") + open;
    rest[open + 1..close]
        .split(',')
        .map(|item| item.trim().to_string())
        .filter(|item| !item.is_empty())
        .collect()
}

#[test]
fn view_keys_module_lists_the_core_keys() {
    let items = array_after(&read("www/lib/view-keys.js"), "export const VIEW_KEYS");
    let keys: Vec<String> = items
        .iter()
        .map(|item| {
            item.strip_prefix('\'')
                .and_then(|i| i.strip_suffix('\''))
                .unwrap_or_else(|| panic!("not a quoted key: {item}"))
                .to_string()
        })
        .collect();
    assert_eq!(
        keys,
        feint::viewstate::KEYS,
        "www/lib/view-keys.js differs from feint::viewstate::KEYS; copy the core's list"
    );
}

#[test]
fn learn_chapter_list_has_the_core_count() {
    let items = array_after(&read("www/learn/learn.js"), "export const CHAPTERS");
    assert_eq!(
        items.len(),
        usize::from(feint::viewstate::CHAPTERS),
        "www/learn/learn.js lists {items:?}; the core has {} chapters",
        feint::viewstate::CHAPTERS
    );
}

#[test]
fn every_key_round_trips_through_a_hash() {
    // Each key names one field: a state with all of them set writes each once.
    let p = feint::viewstate::parse(
        "#v=1&learn=2&mode=hlp&speeds=equal&goal=1&input=2&member=3&tier=8&seed=5\
         &defender=bayes&start=box:4&front=robust&hide=legend&show=rules&lang=de",
    );
    assert!(p.notices.is_empty(), "{:?}", p.notices);
    let hash = p.state.to_hash();
    let written: Vec<&str> = hash
        .trim_start_matches('#')
        .split('&')
        .filter_map(|part| part.split_once('=').map(|(k, _)| k))
        .filter(|k| *k != "v")
        .collect();
    assert_eq!(written, feint::viewstate::KEYS);
}
