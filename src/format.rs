//! The versioned-JSON header shared by feint's file formats (`feint-llp`, `feint-front`):
//! one place that checks `"format"` and `"version"` before any field is decoded, so a
//! wrong file gets its own sentence rather than a field error.

/// Parse `text` as JSON and check its header; `what` names the file kind in messages
/// ("rule-base file", "front file").
pub fn parse_versioned(
    text: &str,
    what: &str,
    format: &str,
    version: u32,
) -> Result<serde_json::Value, String> {
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| {
        if e.is_eof() {
            format!("{what}: the text ends too early, the file looks truncated ({e})")
        } else {
            format!("{what}: not valid JSON ({e})")
        }
    })?;
    match v.get("format").and_then(|f| f.as_str()) {
        Some(f) if f == format => {}
        Some(other) => return Err(format!("{what}: format is {other:?}, expected {format:?}")),
        None => return Err(format!("{what}: missing \"format\": {format:?}")),
    }
    match v.get("version").and_then(|f| f.as_u64()) {
        Some(n) if n == version as u64 => {}
        Some(n) => {
            return Err(format!(
                "{what}: version {n} is not supported (this build reads version {version})"
            ))
        }
        None => return Err(format!("{what}: missing or non-integer \"version\"")),
    }
    Ok(v)
}
