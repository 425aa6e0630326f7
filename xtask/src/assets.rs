//! The dist folder's cacheable, compressed form: the wasm modules and their wasm-bindgen
//! glue renamed after their content ([`hash_names`]), so that a host may keep them for a
//! year, and a `.br` and a `.gz` copy beside every text and wasm file ([`precompress`]),
//! so that a host which compresses nothing itself can still send the compressed bytes.
//!
//! Only the wasm and the glue are hashed: every other file keeps its name (the page builds
//! the URLs of policies, fronts and catalogs at run time, and `index.html` is the address
//! a visitor types), so a host revalidates those on each visit. A hashed file's name
//! changes with its content, so a stale copy can never be served under the new name.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use sha2::{Digest, Sha256};

/// The wasm-bindgen outputs that get hashed names: the page's module and the workers'.
const MODULES: [&str; 2] = ["feint", "feint_lab"];

/// Hex digits of the content hash in a hashed name (`feint_bg.<16 hex>.wasm`).
const HASH_HEX: usize = 16;

/// Extensions of the files that get `.br` and `.gz` copies: text and wasm. Images and
/// other binaries are compressed already or absent.
const COMPRESSIBLE: [&str; 9] = [
    "html", "js", "mjs", "css", "json", "wasm", "svg", "txt", "map",
];

/// Files smaller than this are sent as they are: the copies would save less than a packet.
const MIN_COMPRESS: u64 = 512;

/// The first [`HASH_HEX`] hex digits of the SHA-256 of `bytes`.
pub fn short_hash(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .take(HASH_HEX / 2)
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Whether a file name carries a content hash: `stem.<16 lowercase hex>.ext` as
/// [`hash_names`] writes it, or `stem.<8 of A–Z, 2–7>.ext` as esbuild names the bundle's
/// chunks ([`crate::bundle`]), maybe followed by `.map`, `.br` or `.gz`. Such a file
/// never changes under its name, so it may be cached for good.
pub fn is_hashed(name: &str) -> bool {
    let mut name = name;
    for suffix in [".br", ".gz", ".map"] {
        name = name.strip_suffix(suffix).unwrap_or(name);
    }
    let parts: Vec<&str> = name.split('.').collect();
    parts.len() >= 3 && {
        let h = parts[parts.len() - 2];
        let ours = h.len() == HASH_HEX
            && h.bytes()
                .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b));
        let esbuild = h.len() == 8
            && h.bytes()
                .all(|b| b.is_ascii_uppercase() || (b'2'..=b'7').contains(&b));
        ours || esbuild
    }
}

/// Rename `www/pkg/<module>_bg.wasm` and `www/pkg/<module>.js` after their content and
/// rewrite every reference to them in the folder's HTML and JavaScript. Returns the
/// renames, as paths relative to `out` (`www/pkg/feint_bg.wasm` to its hashed name).
///
/// The wasm is hashed first and its new name written into the glue, then the glue is
/// hashed, so the glue's name also changes when only the wasm did.
pub fn hash_names(out: &Path) -> Result<BTreeMap<String, String>> {
    let pkg = out.join("www/pkg");
    let mut renamed = BTreeMap::new();
    // (old text, new text) to replace in the page's files, longest first.
    let mut references: Vec<(String, String)> = Vec::new();
    for module in MODULES {
        let wasm = pkg.join(format!("{module}_bg.wasm"));
        let glue = pkg.join(format!("{module}.js"));
        if !wasm.is_file() && !glue.is_file() {
            continue;
        }
        let bytes = std::fs::read(&wasm).with_context(|| {
            format!("reading {} (its glue {module}.js is there)", wasm.display())
        })?;
        let wasm_name = format!("{module}_bg.{}.wasm", short_hash(&bytes));
        let text = std::fs::read_to_string(&glue).with_context(|| {
            format!(
                "reading {} (its wasm {module}_bg.wasm is there)",
                glue.display()
            )
        })?;
        // wasm-bindgen's `--target web` glue finds its wasm with
        // `new URL('<module>_bg.wasm', import.meta.url)`: exactly one quoted name. It is
        // written from www/ down, so that it also holds from the bundle's folder.
        let quoted = format!("'{module}_bg.wasm'");
        if text.matches(&quoted).count() != 1 {
            bail!(
                "{} does not name {quoted} exactly once, so its wasm cannot be renamed; has wasm-bindgen's output changed?",
                glue.display()
            );
        }
        let text = text.replace(&quoted, &format!("'../pkg/{wasm_name}'"));
        let glue_name = format!("{module}.{}.js", short_hash(text.as_bytes()));
        std::fs::write(pkg.join(&glue_name), &text)
            .with_context(|| format!("writing {glue_name}"))?;
        std::fs::remove_file(&glue)?;
        std::fs::rename(&wasm, pkg.join(&wasm_name))
            .with_context(|| format!("renaming {}", wasm.display()))?;
        for (old, new) in [
            (format!("{module}_bg.wasm"), wasm_name),
            (format!("{module}.js"), glue_name),
        ] {
            references.push((format!("pkg/{old}"), format!("pkg/{new}")));
            renamed.insert(format!("www/pkg/{old}"), format!("www/pkg/{new}"));
        }
    }
    // docs/SERVING.md lets hosts cache all of `www/pkg/` for good: it must hold nothing else.
    if pkg.is_dir() {
        for file in files(&pkg)? {
            let name = file.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if !is_hashed(name) {
                bail!(
                    "{} has no hashed name, but every file of www/pkg/ must (hosts cache that folder for good)",
                    file.display()
                );
            }
        }
    }
    references.sort_by_key(|(old, _)| std::cmp::Reverse(old.len()));
    let mut stale = Vec::new();
    for file in files(out)? {
        let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
        let name = file.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if !matches!(ext, "html" | "js" | "mjs") || is_hashed(name) {
            continue;
        }
        let text = std::fs::read_to_string(&file)
            .with_context(|| format!("reading {}", file.display()))?;
        let mut new = text.clone();
        for (old, hashed) in &references {
            new = replace_name(&new, old, hashed);
        }
        for (old, _) in &references {
            if replace_name(&new, old, "").len() != new.len() {
                stale.push(format!("{}: {old}", file.display()));
            }
        }
        if new != text {
            std::fs::write(&file, new).with_context(|| format!("writing {}", file.display()))?;
        }
    }
    if !stale.is_empty() {
        bail!(
            "references to renamed files were left unrewritten:\n  {}",
            stale.join("\n  ")
        );
    }
    Ok(renamed)
}

/// `text` with every `old` that is not part of a longer name (the character after it is
/// not a name character) replaced by `new`.
fn replace_name(text: &str, old: &str, new: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(old) {
        let after = rest[at + old.len()..].chars().next();
        let whole = !after.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_');
        out.push_str(&rest[..at]);
        out.push_str(if whole { new } else { old });
        rest = &rest[at + old.len()..];
    }
    out.push_str(rest);
    out
}

/// Every file under `dir`, in a stable order.
fn files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).with_context(|| format!("reading {}", d.display()))? {
            let entry = entry?;
            let ty = entry.file_type()?;
            if ty.is_dir() {
                stack.push(entry.path());
            } else if ty.is_file() {
                out.push(entry.path());
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Brotli at its densest setting (quality 11, a 4 MiB window): the work is done once per
/// build, and every visit gains from it.
fn brotli(bytes: &[u8]) -> Result<Vec<u8>> {
    let params = brotli::enc::BrotliEncoderParams {
        quality: 11,
        lgwin: 22,
        size_hint: bytes.len(),
        ..Default::default()
    };
    let mut out = Vec::new();
    brotli::BrotliCompress(&mut &bytes[..], &mut out, &params).context("brotli")?;
    Ok(out)
}

/// gzip at level 9, with no file name and a zero time stamp, so the same input always
/// gives the same bytes.
fn gzip(bytes: &[u8]) -> Result<Vec<u8>> {
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    e.write_all(bytes)?;
    Ok(e.finish()?)
}

/// Write `<file>.br` and `<file>.gz` beside every text and wasm file of `out` that is at
/// least [`MIN_COMPRESS`] bytes, keeping a copy only when it is smaller than the file.
///
/// Brotli at quality 11 is slow, and the end-to-end tests write the dist folder several
/// times per run, so each compressed copy is kept in `cache` under the hash of its input
/// and reused when the same bytes come again. Returns the bytes of the files and of their
/// smallest forms.
pub fn precompress(out: &Path, cache: &Path) -> Result<(u64, u64)> {
    std::fs::create_dir_all(cache).with_context(|| format!("creating {}", cache.display()))?;
    let (mut raw, mut smallest) = (0u64, 0u64);
    for file in files(out)? {
        let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
        if !COMPRESSIBLE.contains(&ext) {
            continue;
        }
        let bytes = std::fs::read(&file).with_context(|| format!("reading {}", file.display()))?;
        raw += bytes.len() as u64;
        let mut least = bytes.len() as u64;
        if (bytes.len() as u64) >= MIN_COMPRESS {
            let key = short_hash(&bytes);
            for (suffix, encode) in [("br", brotli as fn(&[u8]) -> Result<Vec<u8>>), ("gz", gzip)] {
                let cached = cache.join(format!("{key}-{}.{suffix}", bytes.len()));
                let packed = match std::fs::read(&cached) {
                    Ok(p) => p,
                    Err(_) => {
                        let p = encode(&bytes)
                            .with_context(|| format!("compressing {}", file.display()))?;
                        write_new(&cached, &p)?;
                        p
                    }
                };
                if packed.len() < bytes.len() {
                    let mut name = file.clone().into_os_string();
                    name.push(format!(".{suffix}"));
                    std::fs::write(&name, &packed)
                        .with_context(|| format!("writing {}", Path::new(&name).display()))?;
                    least = least.min(packed.len() as u64);
                }
            }
        }
        smallest += least;
    }
    Ok((raw, smallest))
}

/// Write `path` through a temporary file beside it, so that a reader (another dist run
/// sharing the cache) never sees half of it.
fn write_new(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(format!(".{}.tmp", std::process::id()));
    std::fs::write(&tmp, bytes).with_context(|| format!("writing {}", path.display()))?;
    std::fs::rename(&tmp, path).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    fn folder(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("xtask-assets-{tag}-{}", std::process::id()));
        std::fs::remove_dir_all(&dir).ok();
        std::fs::create_dir_all(dir.join("www/pkg")).expect("mkdir");
        dir
    }

    #[test]
    fn hashed_names_are_recognised() {
        assert!(is_hashed("feint_bg.0123456789abcdef.wasm"));
        assert!(is_hashed("feint.0123456789abcdef.js.br"));
        assert!(!is_hashed("feint_bg.wasm"));
        assert!(!is_hashed("main.js"));
        assert!(!is_hashed("feint.0123456789ABCDEF.js"));
        assert!(!is_hashed("0123456789abcdef.js"));
        assert!(is_hashed("main.2KMFIMDY.js"));
        assert!(is_hashed("main.2KMFIMDY.js.map.br"));
        assert!(!is_hashed("main.2KMFIMD1.js"));
        assert!(!is_hashed("main.AbCDEFGH.js"));
    }

    #[test]
    fn hash_names_renames_the_modules_and_rewrites_every_reference() {
        let dir = folder("hash");
        let pkg = dir.join("www/pkg");
        std::fs::write(pkg.join("feint_bg.wasm"), b"\0asm page").expect("write");
        std::fs::write(
            pkg.join("feint.js"),
            "module_or_path = new URL('feint_bg.wasm', import.meta.url);",
        )
        .expect("write");
        std::fs::write(pkg.join("feint_lab_bg.wasm"), b"\0asm lab").expect("write");
        std::fs::write(
            pkg.join("feint_lab.js"),
            "module_or_path = new URL('feint_lab_bg.wasm', import.meta.url);",
        )
        .expect("write");
        std::fs::write(
            dir.join("index.html"),
            "<link rel=\"modulepreload\" href=\"www/pkg/feint.js\"><link href=\"www/pkg/feint_bg.wasm\">",
        )
        .expect("write");
        std::fs::write(
            dir.join("www/main.js"),
            "import a from './pkg/feint.js';\nimport b from './pkg/feint_lab.js';\n// pkg/feint.jsx stays\n",
        )
        .expect("write");
        let renamed = hash_names(&dir).expect("hash_names");
        assert_eq!(renamed.len(), 4, "{renamed:?}");
        let wasm = &renamed["www/pkg/feint_bg.wasm"];
        let glue = &renamed["www/pkg/feint.js"];
        let lab = &renamed["www/pkg/feint_lab.js"];
        for new in renamed.values() {
            assert!(dir.join(new).is_file(), "{new}");
            assert!(is_hashed(new), "{new}");
        }
        assert!(!pkg.join("feint.js").exists() && !pkg.join("feint_bg.wasm").exists());
        let glue_text = std::fs::read_to_string(dir.join(glue)).expect("glue");
        let wasm_file = wasm.trim_start_matches("www/pkg/");
        assert!(
            glue_text.contains(&format!("'../pkg/{wasm_file}'")),
            "{glue_text}"
        );
        let html = std::fs::read_to_string(dir.join("index.html")).expect("html");
        assert_eq!(
            html,
            format!("<link rel=\"modulepreload\" href=\"{glue}\"><link href=\"{wasm}\">")
        );
        let main = std::fs::read_to_string(dir.join("www/main.js")).expect("main");
        let (g, l) = (
            glue.trim_start_matches("www/"),
            lab.trim_start_matches("www/"),
        );
        assert_eq!(
            main,
            format!("import a from './{g}';\nimport b from './{l}';\n// pkg/feint.jsx stays\n")
        );
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn hash_names_refuses_glue_it_cannot_rewrite() {
        let dir = folder("glue");
        std::fs::write(dir.join("www/pkg/feint_bg.wasm"), b"\0asm").expect("write");
        std::fs::write(dir.join("www/pkg/feint.js"), "fetch(wasmUrl)").expect("write");
        let e = hash_names(&dir).expect_err("the glue does not name its wasm");
        assert!(format!("{e:#}").contains("exactly once"), "{e:#}");
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn precompress_writes_copies_that_decode_to_the_file() {
        let dir = folder("compress");
        let text = "export const x = 'feint';\n".repeat(100);
        std::fs::write(dir.join("www/a.js"), &text).expect("write");
        std::fs::write(dir.join("www/tiny.js"), "export {};").expect("write");
        std::fs::write(dir.join("www/b.png"), text.as_bytes()).expect("write");
        let cache = dir.join("cache");
        let out = dir.join("www");
        let (raw, least) = precompress(&out, &cache).expect("precompress");
        assert_eq!(raw, text.len() as u64 + 10);
        assert!(least < raw / 4, "{least} of {raw}");
        let br = std::fs::read(dir.join("www/a.js.br")).expect("a.js.br");
        let mut decoded = Vec::new();
        brotli::Decompressor::new(&br[..], 4096)
            .read_to_end(&mut decoded)
            .expect("brotli decodes");
        assert_eq!(decoded, text.as_bytes());
        let gz = std::fs::read(dir.join("www/a.js.gz")).expect("a.js.gz");
        let mut decoded = Vec::new();
        flate2::read::GzDecoder::new(&gz[..])
            .read_to_end(&mut decoded)
            .expect("gzip decodes");
        assert_eq!(decoded, text.as_bytes());
        assert!(!dir.join("www/tiny.js.br").exists());
        assert!(!dir.join("www/b.png.br").exists());
        // A second run reads the cache and writes the same bytes.
        precompress(&out, &cache).expect("precompress again");
        assert_eq!(std::fs::read(dir.join("www/a.js.br")).expect("again"), br);
        std::fs::remove_dir_all(dir).ok();
    }
}
