//! The versioned-JSON header shared by feint's file formats (`feint-llp`, `feint-front`):
//! one place that checks `"format"` and `"version"` before any field is decoded, so a
//! wrong file gets its own sentence rather than a field error, and then decodes the text
//! straight into the file's typed structs, which reject unknown fields at every level and
//! keys given twice.

use serde::de::DeserializeOwned;
use serde::Deserialize;

/// The largest file any loader reads (bytes). The largest real files are checkpoints and
/// fronts of the largest population the settings allow, whose genomes are packed base 3;
/// this leaves them room several times over, while a runaway file is refused before it
/// is parsed.
pub const MAX_FILE_BYTES: usize = 64 << 20;

/// Only the header; every other key is skipped without being decoded.
#[derive(Deserialize)]
struct Header {
    format: Option<serde_json::Value>,
    version: Option<serde_json::Value>,
}

/// Parse `text` as JSON, check its header, then decode it as `T`; `what` names the file
/// kind in messages ("rule-base file", "front file").
pub fn parse_versioned<T: DeserializeOwned>(
    text: &str,
    what: &str,
    format: &str,
    version: u32,
) -> Result<T, String> {
    parse_versions(text, what, format, &[version])
}

/// [`parse_versioned`] for a format of which this build reads several versions.
pub fn parse_versions<T: DeserializeOwned>(
    text: &str,
    what: &str,
    format: &str,
    versions: &[u32],
) -> Result<T, String> {
    check_size(text.len(), what)?;
    if !text.trim_start().starts_with('{') {
        if text.trim().is_empty() {
            return Err(format!("{what}: the file is empty, it looks truncated"));
        }
        return Err(format!("{what}: not a JSON object"));
    }
    let h: Header = serde_json::from_str(text).map_err(|e| json_error(what, &e))?;
    match h.format.as_ref().map(|f| f.as_str()) {
        Some(Some(f)) if f == format => {}
        Some(Some(other)) => {
            return Err(format!("{what}: format is {other:?}, expected {format:?}"))
        }
        _ => return Err(format!("{what}: missing \"format\": {format:?}")),
    }
    match h.version.as_ref().and_then(|v| v.as_u64()) {
        Some(n) if versions.iter().any(|&v| u64::from(v) == n) => {}
        Some(n) => {
            let list = versions
                .iter()
                .map(u32::to_string)
                .collect::<Vec<_>>()
                .join(" and ");
            let s = if versions.len() > 1 { "s" } else { "" };
            return Err(format!(
                "{what}: version {n} is not supported (this build reads version{s} {list})"
            ));
        }
        None => return Err(format!("{what}: missing or non-integer \"version\"")),
    }
    serde_json::from_str(text).map_err(|e| json_error(what, &e))
}

/// Refuse a file longer than [`MAX_FILE_BYTES`].
pub fn check_size(len: usize, what: &str) -> Result<(), String> {
    if len > MAX_FILE_BYTES {
        return Err(format!(
            "{what}: {len} bytes is larger than the {} MiB a file may hold",
            MAX_FILE_BYTES >> 20
        ));
    }
    Ok(())
}

/// A decoding error as one sentence about `what`: serde's message, kept on one line and
/// short (it may quote a key or value of the damaged file).
pub fn json_error(what: &str, e: &serde_json::Error) -> String {
    let m = one_line(&e.to_string());
    if e.is_eof() {
        format!("{what}: the text ends too early, the file looks truncated ({m})")
    } else if e.is_syntax() {
        format!("{what}: not valid JSON ({m})")
    } else {
        format!("{what}: {m}")
    }
}

/// The most characters of a decoder's message a sentence keeps.
const MESSAGE_CHARS: usize = 240;

/// `text` on one line (control characters shown as `?`) and at most [`MESSAGE_CHARS`]
/// characters, for a message that may quote what a damaged file holds.
pub fn one_line(text: &str) -> String {
    let mut out: String = text
        .chars()
        .take(MESSAGE_CHARS)
        .map(|c| if c.is_control() { '?' } else { c })
        .collect();
    if text.chars().count() > MESSAGE_CHARS {
        out.push('…');
    }
    out
}

/// The most characters of a value a message quotes: enough to recognise it, short enough
/// that a hostile value (a 100,000-character flag, a link's parameter) cannot flood a
/// terminal or a notice.
pub const QUOTE_CHARS: usize = 60;

/// `value` quoted for a message, once: in single quotes, control characters shown as `?`,
/// cut to [`QUOTE_CHARS`] characters with `…` and its length when it is longer.
pub fn quote(value: &str) -> String {
    let n = value.chars().count();
    let clean: String = value
        .chars()
        .take(QUOTE_CHARS)
        .map(|c| if c.is_control() { '?' } else { c })
        .collect();
    if n > QUOTE_CHARS {
        format!("'{clean}…' ({n} characters)")
    } else {
        format!("'{clean}'")
    }
}
