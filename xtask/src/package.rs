//! `cargo xtask package [--out DIR]`: the embeddable playground as an npm package,
//! `feint-playground-<version>.tgz`, in the layout `npm pack` writes (every entry under
//! `package/`), so `npm install ./feint-playground-<version>.tgz` installs it with no
//! registry. Inside: `package.json`, `embed.js` (the element module, which re-exports the
//! playground's own `www/embed.js` so that its default `base` is the packaged page),
//! `README.md` (docs/EMBED.md) and `playground/`, the `dist` folder as it is.
//!
//! The tarball is reproducible: entries in sorted order, one fixed modification time,
//! fixed modes and owners, so the same tree packs to the same bytes.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde_json::json;

/// The package's name on npm and in its file name.
pub const NAME: &str = "feint-playground";
/// The folder inside the package that holds the static playground.
const PLAYGROUND: &str = "playground";
/// The modification time of every entry: the one `npm pack` writes (1985-10-26), so
/// that a rebuild of the same tree is the same file.
const MTIME: u64 = 499_162_500;

/// What the package says about itself, read from the root `Cargo.toml`.
#[derive(Debug, PartialEq)]
pub struct Meta {
    pub version: String,
    pub license: String,
    pub description: String,
}

/// `version`, `license` and `description` of the root manifest's `[package]` table.
pub fn meta(cargo_toml: &str) -> Result<Meta> {
    let mut in_package = false;
    let (mut version, mut license, mut description) = (None, None, None);
    for line in cargo_toml.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_package = line == "[package]";
            continue;
        }
        if !in_package {
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        let value = value.trim();
        let text = value
            .strip_prefix('"')
            .and_then(|v| v.strip_suffix('"'))
            .map(str::to_string);
        match key.trim() {
            "version" => version = text,
            "license" => license = text,
            "description" => description = text,
            _ => {}
        }
    }
    Ok(Meta {
        version: version.context("Cargo.toml's [package] has no version = \"...\"")?,
        license: license.context("Cargo.toml's [package] has no license = \"...\"")?,
        description: description.unwrap_or_default(),
    })
}

/// The package's `package.json`.
pub fn package_json(meta: &Meta) -> String {
    let v = json!({
        "name": NAME,
        "version": meta.version,
        "description": meta.description,
        "license": meta.license,
        "type": "module",
        "main": "./embed.js",
        "exports": {
            ".": "./embed.js",
            "./embed.js": "./embed.js",
            "./playground/*": "./playground/*",
            "./package.json": "./package.json"
        },
        "files": ["embed.js", "README.md", format!("{PLAYGROUND}/")],
        "keywords": ["feint", "playground", "embed", "web-component", "webassembly", "deception", "pursuit-evasion"],
        "sideEffects": ["./embed.js", format!("./{PLAYGROUND}/www/embed.js")]
    });
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}

/// The element module at the package's root: the packaged page's own `www/embed.js`.
const EMBED_JS: &str = "\
// feint-playground: the <feint-playground> element and mount() (docs in README.md).
// The module lives beside the page it embeds, so its default base is that page.
export * from './playground/www/embed.js';
";

/// Every file under `dir`, as (path relative to `dir` with `/` separators, full path),
/// sorted; dotfiles are left out (the dist marker among them).
fn files(dir: &Path) -> Result<Vec<(String, PathBuf)>> {
    let mut out = Vec::new();
    let mut stack = vec![(String::new(), dir.to_path_buf())];
    while let Some((rel, d)) = stack.pop() {
        for entry in std::fs::read_dir(&d).with_context(|| format!("reading {}", d.display()))? {
            let entry = entry?;
            let name = entry.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') {
                continue;
            }
            let path = entry.path();
            let r = if rel.is_empty() {
                name
            } else {
                format!("{rel}/{name}")
            };
            let ty = entry.file_type()?;
            if ty.is_dir() {
                stack.push((r, path));
            } else if ty.is_file() {
                out.push((r, path));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// A script, page or stylesheet that loads something from another site at run time (a
/// hyperlink, `<a href="https://...">`, loads nothing and is allowed).
fn third_party(path: &str, text: &str) -> Option<String> {
    let linked = text
        .lines()
        .any(|l| l.contains("<link") && (l.contains("href=\"http") || l.contains("href=\"//")));
    if linked {
        return Some(format!("{path}: a <link> to another site"));
    }
    for pat in [
        "src=\"http",
        "src='http",
        "from 'http",
        "from \"http",
        "import('http",
        "import(\"http",
        "fetch('http",
        "fetch(\"http",
        "url(http",
        "url('http",
        "url(\"http",
        "src=\"//",
        "from '//",
    ] {
        if text.contains(pat) {
            return Some(format!("{path}: loads from another site ({pat:?})"));
        }
    }
    None
}

fn header(size: u64) -> tar::Header {
    let mut h = tar::Header::new_ustar();
    h.set_size(size);
    h.set_mode(0o644);
    h.set_mtime(MTIME);
    h.set_uid(0);
    h.set_gid(0);
    h.set_entry_type(tar::EntryType::Regular);
    h
}

/// The gzipped tarball of the package whose playground is the dist folder `site`.
pub fn tarball(meta: &Meta, site: &Path, readme: &str) -> Result<Vec<u8>> {
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        (
            "package/package.json".into(),
            package_json(meta).into_bytes(),
        ),
        ("package/embed.js".into(), EMBED_JS.as_bytes().to_vec()),
        ("package/README.md".into(), readme.as_bytes().to_vec()),
    ];
    let mut bad = Vec::new();
    for (rel, path) in files(site)? {
        let bytes = std::fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
        if rel.ends_with(".html") || rel.ends_with(".js") || rel.ends_with(".css") {
            if let Some(b) = third_party(&rel, &String::from_utf8_lossy(&bytes)) {
                bad.push(b);
            }
        }
        entries.push((format!("package/{PLAYGROUND}/{rel}"), bytes));
    }
    if !bad.is_empty() {
        bail!(
            "the package must fetch nothing from another site at run time:\n  {}",
            bad.join("\n  ")
        );
    }
    let gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    let mut tar = tar::Builder::new(gz);
    for (path, bytes) in &entries {
        tar.append_data(&mut header(bytes.len() as u64), path, bytes.as_slice())
            .with_context(|| format!("packing {path}"))?;
    }
    let gz = tar.into_inner().context("finishing the tar stream")?;
    gz.finish().context("finishing the gzip stream")
}

/// The tarball's file name.
pub fn file_name(meta: &Meta) -> String {
    format!("{NAME}-{}.tgz", meta.version)
}

/// Build the dist folder and write the package into `out_dir`; returns the file written.
/// The file is written beside its final name and renamed, so a failed run leaves no
/// half-written package.
pub fn run(root: &Path, out_dir: &Path) -> Result<PathBuf> {
    crate::tools::ensure_wasm_target()?;
    crate::tools::ensure_wasm_bindgen(root)?;
    crate::wasm::build(root)?;
    let site = crate::wasm::target_dir(root).join("package/site");
    crate::wasm::dist(root, &site)?;
    write(root, &site, out_dir)
}

/// Write the package whose playground is the dist folder `site` into `out_dir` (the
/// e2e test packs the site it serves); returns the file written.
pub fn write(root: &Path, site: &Path, out_dir: &Path) -> Result<PathBuf> {
    let manifest =
        std::fs::read_to_string(root.join("Cargo.toml")).context("reading Cargo.toml")?;
    let meta = meta(&manifest)?;
    let readme =
        std::fs::read_to_string(root.join("docs/EMBED.md")).context("reading docs/EMBED.md")?;
    let bytes = tarball(&meta, site, &readme)?;
    if out_dir.exists() && !out_dir.is_dir() {
        bail!("--out {} is a file, not a folder", out_dir.display());
    }
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let path = out_dir.join(file_name(&meta));
    let tmp = out_dir.join(format!(".{}.tmp", file_name(&meta)));
    let mut f =
        std::fs::File::create(&tmp).with_context(|| format!("writing {}", tmp.display()))?;
    f.write_all(&bytes)
        .and_then(|()| f.sync_all())
        .with_context(|| format!("writing {}", tmp.display()))?;
    drop(f);
    std::fs::rename(&tmp, &path).with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    const MANIFEST: &str = "[workspace]\nmembers = [\".\"]\n\n[package]\nname = \"feint\"\nversion = \"1.2.3\"\ndescription = \"A game\"\nlicense = \"MIT\"\n\n[dependencies]\nversion = \"9\"\n";

    #[test]
    fn reads_the_package_table_only() {
        let m = meta(MANIFEST).expect("meta");
        assert_eq!(
            m,
            Meta {
                version: "1.2.3".into(),
                license: "MIT".into(),
                description: "A game".into()
            }
        );
        let err = meta("[package]\nname = \"x\"\n").expect_err("no version");
        assert!(err.to_string().contains("no version"), "{err}");
    }

    fn site(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("xtask-package-{tag}-{}", std::process::id()));
        std::fs::remove_dir_all(&dir).ok();
        std::fs::create_dir_all(dir.join("www/pkg")).expect("mkdir");
        std::fs::write(
            dir.join("index.html"),
            "<script src=\"www/main.js\"></script>",
        )
        .expect("write");
        std::fs::write(dir.join("www/embed.js"), "export const a = 1;").expect("write");
        std::fs::write(dir.join("www/pkg/feint_bg.wasm"), b"\0asm").expect("write");
        std::fs::write(dir.join(".feint-dist"), "marker").expect("write");
        dir
    }

    fn unpack(bytes: &[u8]) -> Vec<(String, Vec<u8>, u32, u64)> {
        let mut a = tar::Archive::new(flate2::read::GzDecoder::new(bytes));
        let mut out = Vec::new();
        for e in a.entries().expect("entries") {
            let mut e = e.expect("entry");
            let path = e.path().expect("path").to_string_lossy().into_owned();
            let (mode, mtime) = (
                e.header().mode().expect("mode"),
                e.header().mtime().expect("mtime"),
            );
            let mut body = Vec::new();
            e.read_to_end(&mut body).expect("read");
            out.push((path, body, mode, mtime));
        }
        out
    }

    #[test]
    fn packs_npm_layout_reproducibly() {
        let dir = site("layout");
        let m = meta(MANIFEST).expect("meta");
        let a = tarball(&m, &dir, "# readme\n").expect("pack");
        let b = tarball(&m, &dir, "# readme\n").expect("pack again");
        assert_eq!(a, b, "the same tree packs to the same bytes");
        let entries = unpack(&a);
        let names: Vec<&str> = entries.iter().map(|e| e.0.as_str()).collect();
        assert_eq!(
            names,
            [
                "package/package.json",
                "package/embed.js",
                "package/README.md",
                "package/playground/index.html",
                "package/playground/www/embed.js",
                "package/playground/www/pkg/feint_bg.wasm",
            ]
        );
        assert!(entries.iter().all(|e| e.2 == 0o644 && e.3 == MTIME));
        let pj: serde_json::Value = serde_json::from_slice(&entries[0].1).expect("package.json");
        assert_eq!(pj["name"], NAME);
        assert_eq!(pj["version"], "1.2.3");
        assert_eq!(pj["license"], "MIT");
        assert_eq!(pj["exports"]["."], "./embed.js");
        assert_eq!(entries[5].1, b"\0asm");
        assert_eq!(file_name(&m), "feint-playground-1.2.3.tgz");
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn refuses_a_page_that_loads_from_another_site() {
        let dir = site("third");
        std::fs::write(
            dir.join("about.html"),
            "<a href=\"https://example.org/paper\">paper</a>",
        )
        .expect("write");
        let m = meta(MANIFEST).expect("meta");
        assert!(tarball(&m, &dir, "").is_ok(), "a hyperlink loads nothing");
        std::fs::write(
            dir.join("about.html"),
            "<link rel=\"stylesheet\" href=\"https://cdn.example/a.css\">",
        )
        .expect("write");
        let err = tarball(&m, &dir, "").expect_err("refused");
        assert!(err.to_string().contains("about.html"), "{err}");
        std::fs::remove_file(dir.join("about.html")).expect("rm");
        std::fs::write(
            dir.join("www/x.js"),
            "import { a } from 'https://cdn.example/a.js';",
        )
        .expect("write");
        let err = tarball(&meta(MANIFEST).expect("meta"), &dir, "").expect_err("refused");
        assert!(err.to_string().contains("www/x.js"), "{err}");
        std::fs::remove_dir_all(dir).ok();
    }
}
