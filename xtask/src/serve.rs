//! A small static HTTP/1.1 server on std only: GET and HEAD, correct MIME types (above all
//! `application/wasm`, which `WebAssembly.instantiateStreaming` requires), directory
//! index, and nothing outside its roots (no `..`, no dotfiles, no symlink escapes).
//!
//! It sends what a good static host sends for a dist folder (docs/SERVING.md): the
//! pre-compressed `<file>.br` or `<file>.gz` beside a file when the request's
//! `Accept-Encoding` allows it, with `Content-Encoding` and `Vary: Accept-Encoding`;
//! `Cache-Control: immutable` for a year for the files named after their content
//! ([`crate::assets::is_hashed`]) and `no-cache` with an `ETag` (answered by
//! `304 Not Modified`) for the rest, so that `index.html` is revalidated on each visit.
//!
//! It serves one or more [`Mount`]s: the playground (`cargo xtask serve`) mounts the repo
//! root at `/` restricted to `index.html` and `www/`; the end-to-end tests mount a dist
//! folder under a subpath to prove the page needs no particular base URL.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, Result};

use crate::assets;

/// A folder served under a URL prefix.
#[derive(Clone, Debug)]
pub struct Mount {
    /// Starts and ends with `/` (`/` or `/feint/`).
    pub prefix: String,
    /// Canonical path of the folder.
    pub root: PathBuf,
    /// If set, only these top-level entries of `root` are visible.
    pub only: Option<Vec<String>>,
}

impl Mount {
    pub fn new(prefix: &str, root: &Path, only: Option<&[&str]>) -> Result<Mount> {
        let mut prefix = prefix.trim_matches('/').to_string();
        prefix = if prefix.is_empty() {
            "/".into()
        } else {
            format!("/{prefix}/")
        };
        let root = root
            .canonicalize()
            .with_context(|| format!("cannot serve {}", root.display()))?;
        Ok(Mount {
            prefix,
            root,
            only: only.map(|o| o.iter().map(|s| s.to_string()).collect()),
        })
    }
}

/// What a request path resolves to.
#[derive(Debug, PartialEq)]
pub enum Resolved {
    File(PathBuf),
    /// A directory named without its trailing slash: relative links inside it need one.
    Redirect(String),
    NotFound,
    BadRequest,
}

pub fn mime(path: &Path) -> &'static str {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("html") | Some("htm") => "text/html; charset=utf-8",
        Some("js") | Some("mjs") => "text/javascript; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") | Some("map") => "application/json",
        Some("css") => "text/css; charset=utf-8",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("jpg") | Some("jpeg") => "image/jpeg",
        Some("ico") => "image/x-icon",
        Some("txt") | Some("md") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Map a request target (path, maybe with a query) to a file under one of the mounts.
pub fn resolve(mounts: &[Mount], target: &str) -> Resolved {
    let raw = target.split(['?', '#']).next().unwrap_or("");
    if !raw.starts_with('/') {
        return Resolved::BadRequest;
    }
    let Some(path) = percent_decode(raw) else {
        return Resolved::BadRequest;
    };
    // The longest prefix wins; `/feint` (no slash) redirects to `/feint/`.
    let mut mounts: Vec<&Mount> = mounts.iter().collect();
    mounts.sort_by_key(|m| std::cmp::Reverse(m.prefix.len()));
    for m in mounts {
        if m.prefix.len() > 1 && path == m.prefix[..m.prefix.len() - 1] {
            return Resolved::Redirect(m.prefix.clone());
        }
        let Some(rest) = path.strip_prefix(&m.prefix) else {
            continue;
        };
        let mut file = m.root.clone();
        let mut first = true;
        for seg in rest.split('/') {
            if seg.is_empty() || seg == "." {
                continue;
            }
            if seg == ".." || seg.starts_with('.') || seg.contains(['\\', '\0']) {
                return Resolved::NotFound;
            }
            if first {
                if let Some(only) = &m.only {
                    if !only.iter().any(|o| o == seg) {
                        return Resolved::NotFound;
                    }
                }
                first = false;
            }
            file.push(seg);
        }
        if file.is_dir() {
            if !path.ends_with('/') {
                return Resolved::Redirect(format!("{raw}/"));
            }
            file.push("index.html");
            if first {
                if let Some(only) = &m.only {
                    if !only.iter().any(|o| o == "index.html") {
                        return Resolved::NotFound;
                    }
                }
            }
        }
        // Symlinks must not lead out of the root.
        return match file.canonicalize() {
            Ok(c) if c.starts_with(&m.root) && c.is_file() => Resolved::File(c),
            _ => Resolved::NotFound,
        };
    }
    Resolved::NotFound
}

/// Bind on loopback (`port` 0 picks a free one).
pub fn bind(port: u16) -> Result<TcpListener> {
    TcpListener::bind(("127.0.0.1", port))
        .with_context(|| format!("cannot listen on 127.0.0.1:{port}"))
}

/// The cache headers a server sends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Caching {
    /// As a static host should: hashed files immutable, the rest revalidated.
    Headers,
    /// `no-store` on everything, so that each visit fetches every file again (the
    /// end-to-end tests and their timings want every load to be a first visit).
    NoStore,
}

/// Accept connections on a background thread, one short-lived thread per connection,
/// sending the cache headers of [`Caching::Headers`].
pub fn spawn(listener: TcpListener, mounts: Vec<Mount>, log: bool) -> Result<SocketAddr> {
    spawn_caching(listener, mounts, log, Caching::Headers)
}

/// [`spawn`] with the given cache headers.
pub fn spawn_caching(
    listener: TcpListener,
    mounts: Vec<Mount>,
    log: bool,
    caching: Caching,
) -> Result<SocketAddr> {
    let addr = listener.local_addr()?;
    let mounts = Arc::new(mounts);
    std::thread::Builder::new()
        .name("static-server".into())
        .spawn(move || {
            for stream in listener.incoming().flatten() {
                let mounts = Arc::clone(&mounts);
                let spawned = std::thread::Builder::new().spawn(move || {
                    if let Err(e) = handle(stream, &mounts, log, caching) {
                        if log {
                            eprintln!("serve: {e:#}");
                        }
                    }
                });
                // Without a thread the connection is closed unanswered; the server goes on.
                if let Err(e) = spawned {
                    if log {
                        eprintln!("serve: no thread for a request: {e}");
                    }
                }
            }
        })?;
    Ok(addr)
}

/// The request headers the server acts on.
#[derive(Default)]
struct Headers {
    accept_encoding: String,
    if_none_match: Option<String>,
}

fn handle(stream: TcpStream, mounts: &[Mount], log: bool, caching: Caching) -> Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(10)))?;
    let mut reader = BufReader::new(stream.try_clone()?);
    // Keep-alive: serve requests on this connection until the client closes it.
    loop {
        let mut line = String::new();
        match reader.by_ref().take(8192).read_line(&mut line) {
            Ok(0) => return Ok(()),
            Ok(_) => {}
            // An idle keep-alive connection timing out or a client going away is normal.
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock
                        | std::io::ErrorKind::TimedOut
                        | std::io::ErrorKind::ConnectionReset
                ) =>
            {
                return Ok(())
            }
            Err(e) => return Err(e.into()),
        }
        let mut headers_len = 0usize;
        let mut close = false;
        let mut headers = Headers::default();
        loop {
            let mut h = String::new();
            let n = reader.by_ref().take(8192).read_line(&mut h)?;
            headers_len += n;
            if n == 0 || h == "\r\n" || h == "\n" || headers_len > 65536 {
                break;
            }
            let Some((name, value)) = h.split_once(':') else {
                continue;
            };
            let value = value.trim();
            match name.trim().to_ascii_lowercase().as_str() {
                "connection" if value.to_ascii_lowercase().contains("close") => close = true,
                "accept-encoding" => headers.accept_encoding = value.to_string(),
                "if-none-match" => headers.if_none_match = Some(value.to_string()),
                _ => {}
            }
        }
        let mut parts = line.split_whitespace();
        let (method, target, version) = (
            parts.next().unwrap_or(""),
            parts.next().unwrap_or(""),
            parts.next().unwrap_or(""),
        );
        if version == "HTTP/1.0" {
            close = true;
        }
        let status = respond(&stream, mounts, method, target, &headers, caching)?;
        if log {
            eprintln!("{status} {method} {target}");
        }
        if close {
            return Ok(());
        }
    }
}

/// Whether an `Accept-Encoding` value allows `coding` (by name or `*`, with a nonzero
/// q-value).
pub fn accepts(accept_encoding: &str, coding: &str) -> bool {
    let mut by_name = None;
    let mut star = None;
    for item in accept_encoding.split(',') {
        let mut params = item.split(';');
        let name = params.next().unwrap_or("").trim().to_ascii_lowercase();
        let q = params
            .filter_map(|p| p.trim().strip_prefix("q="))
            .filter_map(|q| q.trim().parse::<f64>().ok())
            .next()
            .unwrap_or(1.0);
        if name == coding {
            by_name = Some(q > 0.0);
        } else if name == "*" {
            star = Some(q > 0.0);
        }
    }
    by_name.or(star).unwrap_or(false)
}

/// The representation of `path` to send: the pre-compressed copy the request accepts
/// (brotli before gzip), else the file itself; with its `Content-Encoding`, if any.
fn representation(path: &Path, accept_encoding: &str) -> (PathBuf, Option<&'static str>) {
    for (suffix, coding) in [("br", "br"), ("gz", "gzip")] {
        if !accepts(accept_encoding, coding) {
            continue;
        }
        let mut name = path.as_os_str().to_owned();
        name.push(format!(".{suffix}"));
        let packed = PathBuf::from(name);
        // The copy sits beside a file that [`resolve`] has already checked, and must
        // itself be a plain file in the same folder (not a symlink leading elsewhere).
        if std::fs::symlink_metadata(&packed).is_ok_and(|m| m.is_file()) {
            return (packed, Some(coding));
        }
    }
    (path.to_path_buf(), None)
}

/// The `Cache-Control` value for a file.
fn cache_control(path: &Path, caching: Caching) -> &'static str {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    match caching {
        Caching::NoStore => "no-store",
        Caching::Headers if assets::is_hashed(name) => "public, max-age=31536000, immutable",
        Caching::Headers => "no-cache",
    }
}

/// A validator for the bytes sent: their length and modification time, and the coding
/// (each representation needs its own tag).
fn etag(meta: &std::fs::Metadata, coding: Option<&str>) -> String {
    let mtime = meta
        .modified()
        .ok()
        .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
        .map_or(0, |d| d.as_nanos());
    format!(
        "\"{:x}-{mtime:x}{}\"",
        meta.len(),
        coding.map_or(String::new(), |c| format!("-{c}"))
    )
}

fn respond(
    mut stream: &TcpStream,
    mounts: &[Mount],
    method: &str,
    target: &str,
    headers: &Headers,
    caching: Caching,
) -> Result<u16> {
    let head = method == "HEAD";
    let simple = |mut s: &TcpStream, code: u16, reason: &str, extra: &str| -> Result<u16> {
        let body = format!("{code} {reason}\n");
        write!(
            s,
            "HTTP/1.1 {code} {reason}\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: {}\r\nCache-Control: no-store\r\n{extra}\r\n",
            body.len()
        )?;
        if !head {
            s.write_all(body.as_bytes())?;
        }
        s.flush()?;
        Ok(code)
    };
    if method != "GET" && !head {
        return simple(stream, 405, "Method Not Allowed", "Allow: GET, HEAD\r\n");
    }
    match resolve(mounts, target) {
        Resolved::BadRequest => simple(stream, 400, "Bad Request", ""),
        Resolved::NotFound => simple(stream, 404, "Not Found", ""),
        Resolved::Redirect(to) => simple(
            stream,
            301,
            "Moved Permanently",
            &format!("Location: {to}\r\n"),
        ),
        Resolved::File(path) => {
            let (send, coding) = representation(&path, &headers.accept_encoding);
            let meta = std::fs::metadata(&send)?;
            let mut common = format!(
                "Content-Type: {}\r\nCache-Control: {}\r\nVary: Accept-Encoding\r\nX-Content-Type-Options: nosniff\r\n",
                mime(&path),
                cache_control(&path, caching),
            );
            if let Some(coding) = coding {
                common.push_str(&format!("Content-Encoding: {coding}\r\n"));
            }
            if caching == Caching::Headers {
                let tag = etag(&meta, coding);
                let matches = headers
                    .if_none_match
                    .as_deref()
                    .is_some_and(|v| v.trim() == "*" || v.split(',').any(|t| t.trim() == tag));
                common.push_str(&format!("ETag: {tag}\r\n"));
                if matches {
                    write!(stream, "HTTP/1.1 304 Not Modified\r\n{common}\r\n")?;
                    stream.flush()?;
                    return Ok(304);
                }
            }
            let body = std::fs::read(&send)?;
            write!(
                stream,
                "HTTP/1.1 200 OK\r\n{common}Content-Length: {}\r\n\r\n",
                body.len()
            )?;
            if !head {
                stream.write_all(&body)?;
            }
            stream.flush()?;
            Ok(200)
        }
    }
}

/// `cargo xtask serve`: the repo's `index.html` and `www/` on `/` (or, with `--dist`, a
/// dist folder: the hashed and pre-compressed files a host would serve), until
/// interrupted.
pub fn serve_playground(root: &Path, port: u16, dist: Option<&Path>) -> Result<()> {
    let mounts = match dist {
        Some(dir) => vec![Mount::new("/", dir, None)?],
        None => vec![Mount::new("/", root, Some(&["index.html", "www"]))?],
    };
    let listener = bind(port)?;
    let addr = spawn(listener, mounts, true)?;
    println!("\nfeint playground: http://{addr}/  (Ctrl-C to stop)\n");
    loop {
        std::thread::park();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    fn site(tag: &str) -> (PathBuf, Vec<Mount>) {
        let dir = std::env::temp_dir().join(format!("xtask-serve-{tag}-{}", std::process::id()));
        std::fs::remove_dir_all(&dir).ok();
        std::fs::create_dir_all(dir.join("site/www/pkg")).expect("mkdir");
        std::fs::write(dir.join("site/index.html"), "<!doctype html>").expect("write");
        std::fs::write(dir.join("site/www/pkg/feint_bg.wasm"), b"\0asm").expect("write");
        std::fs::write(dir.join("site/www/a b.js"), "export {}").expect("write");
        std::fs::write(dir.join("site/.secret"), "no").expect("write");
        std::fs::write(dir.join("outside.txt"), "no").expect("write");
        std::fs::create_dir_all(dir.join("site/src")).expect("mkdir");
        std::fs::write(dir.join("site/src/lib.rs"), "no").expect("write");
        let m = vec![
            Mount::new("/", &dir.join("site"), Some(&["index.html", "www"])).expect("mount"),
            Mount::new("/sub/", &dir.join("site"), None).expect("mount"),
        ];
        (dir, m)
    }

    #[test]
    fn resolves_files_dirs_and_refuses_escapes() {
        let (dir, m) = site("resolve");
        let root = m[0].root.clone();
        assert_eq!(resolve(&m, "/"), Resolved::File(root.join("index.html")));
        assert_eq!(
            resolve(&m, "/index.html?x=1"),
            Resolved::File(root.join("index.html"))
        );
        assert_eq!(
            resolve(&m, "/www/a%20b.js"),
            Resolved::File(root.join("www/a b.js"))
        );
        assert_eq!(resolve(&m, "/www"), Resolved::Redirect("/www/".into()));
        assert_eq!(resolve(&m, "/sub"), Resolved::Redirect("/sub/".into()));
        assert_eq!(
            resolve(&m, "/sub/"),
            Resolved::File(root.join("index.html"))
        );
        assert_eq!(
            resolve(&m, "/sub/src/lib.rs"),
            Resolved::File(root.join("src/lib.rs"))
        );
        for bad in [
            "/../outside.txt",
            "/www/../../outside.txt",
            "/%2e%2e/outside.txt",
            "/sub/..%2F..%2Foutside.txt",
            "/.secret",
            "/src/lib.rs",
            "/nope",
        ] {
            assert_eq!(resolve(&m, bad), Resolved::NotFound, "{bad}");
        }
        assert_eq!(resolve(&m, "/%zz"), Resolved::BadRequest);
        assert_eq!(resolve(&m, "http://x/"), Resolved::BadRequest);
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn mime_types() {
        assert_eq!(mime(Path::new("a.wasm")), "application/wasm");
        assert!(mime(Path::new("a.js")).starts_with("text/javascript"));
        assert_eq!(mime(Path::new("a.json")), "application/json");
        assert!(mime(Path::new("a.css")).starts_with("text/css"));
        assert_eq!(mime(Path::new("a.svg")), "image/svg+xml");
    }

    fn request(addr: SocketAddr, req: &str) -> String {
        let mut s = TcpStream::connect(addr).expect("connect");
        s.write_all(req.as_bytes()).expect("send");
        let mut out = String::new();
        s.read_to_string(&mut out).expect("read");
        out
    }

    #[test]
    fn serves_get_head_404_and_405_over_tcp() {
        let (dir, m) = site("tcp");
        let addr = spawn(bind(0).expect("bind"), m, false).expect("spawn");
        let get = request(
            addr,
            "GET /www/pkg/feint_bg.wasm HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        );
        assert!(get.starts_with("HTTP/1.1 200 OK"), "{get}");
        assert!(get.contains("Content-Type: application/wasm"));
        assert!(get.contains("Content-Length: 4"));
        let head = request(addr, "HEAD /index.html HTTP/1.0\r\n\r\n");
        assert!(
            head.starts_with("HTTP/1.1 200 OK") && head.ends_with("\r\n\r\n"),
            "{head}"
        );
        let missing = request(addr, "GET /../outside.txt HTTP/1.0\r\n\r\n");
        assert!(missing.starts_with("HTTP/1.1 404"), "{missing}");
        let post = request(addr, "POST / HTTP/1.0\r\n\r\n");
        assert!(
            post.starts_with("HTTP/1.1 405") && post.contains("Allow: GET, HEAD"),
            "{post}"
        );
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn accept_encoding_is_read_with_its_q_values() {
        assert!(accepts("gzip, deflate, br, zstd", "br"));
        assert!(accepts("gzip, deflate, br, zstd", "gzip"));
        assert!(!accepts("gzip, deflate", "br"));
        assert!(!accepts("br;q=0, gzip", "br"));
        assert!(accepts("BR;q=0.5", "br"));
        assert!(accepts("*", "br"));
        assert!(!accepts("*, br;q=0", "br"));
        assert!(!accepts("", "gzip"));
    }

    fn header<'a>(response: &'a str, name: &str) -> Option<&'a str> {
        let head = response.split("\r\n\r\n").next()?;
        head.lines().find_map(|l| {
            let (n, v) = l.split_once(':')?;
            n.eq_ignore_ascii_case(name).then(|| v.trim())
        })
    }

    #[test]
    fn sends_the_precompressed_wasm_with_its_encoding_type_and_cache_headers() {
        let (dir, m) = site("encoding");
        let pkg = dir.join("site/www/pkg");
        let wasm = "feint_bg.0123456789abcdef.wasm";
        std::fs::write(pkg.join(wasm), b"\0asm raw bytes").expect("write");
        std::fs::write(pkg.join(format!("{wasm}.br")), b"BR").expect("write");
        std::fs::write(pkg.join(format!("{wasm}.gz")), b"GZIP").expect("write");
        let addr = spawn(bind(0).expect("bind"), m, false).expect("spawn");
        let get = |encoding: &str| {
            request(
                addr,
                &format!("GET /www/pkg/{wasm} HTTP/1.1\r\nHost: x\r\nAccept-Encoding: {encoding}\r\nConnection: close\r\n\r\n"),
            )
        };
        let br = get("br");
        assert!(br.starts_with("HTTP/1.1 200 OK"), "{br}");
        assert_eq!(header(&br, "Content-Encoding"), Some("br"), "{br}");
        assert_eq!(
            header(&br, "Content-Type"),
            Some("application/wasm"),
            "{br}"
        );
        assert_eq!(header(&br, "Content-Length"), Some("2"), "{br}");
        assert_eq!(header(&br, "Vary"), Some("Accept-Encoding"), "{br}");
        assert_eq!(
            header(&br, "Cache-Control"),
            Some("public, max-age=31536000, immutable"),
            "{br}"
        );
        assert!(br.ends_with("\r\n\r\nBR"), "{br}");
        let gz = get("gzip, deflate");
        assert_eq!(header(&gz, "Content-Encoding"), Some("gzip"), "{gz}");
        assert!(gz.ends_with("GZIP"), "{gz}");
        let plain = get("identity");
        assert_eq!(header(&plain, "Content-Encoding"), None, "{plain}");
        assert_eq!(header(&plain, "Content-Length"), Some("14"), "{plain}");
        assert_ne!(header(&plain, "ETag"), header(&br, "ETag"));
        // index.html is revalidated: no-cache, and its tag answered by 304.
        let index = request(addr, "GET / HTTP/1.0\r\nAccept-Encoding: br\r\n\r\n");
        assert_eq!(header(&index, "Cache-Control"), Some("no-cache"), "{index}");
        assert_eq!(header(&index, "Content-Encoding"), None, "{index}");
        let tag = header(&index, "ETag").expect("an ETag").to_string();
        let again = request(
            addr,
            &format!("GET /index.html HTTP/1.0\r\nIf-None-Match: {tag}\r\n\r\n"),
        );
        assert!(again.starts_with("HTTP/1.1 304 Not Modified"), "{again}");
        assert!(again.ends_with("\r\n\r\n"), "{again}");
        // The test harness's server stores nothing.
        let (dir2, m) = site("no-store");
        let addr =
            spawn_caching(bind(0).expect("bind"), m, false, Caching::NoStore).expect("spawn");
        let r = request(addr, "GET / HTTP/1.0\r\n\r\n");
        assert_eq!(header(&r, "Cache-Control"), Some("no-store"), "{r}");
        assert_eq!(header(&r, "ETag"), None, "{r}");
        std::fs::remove_dir_all(dir).ok();
        std::fs::remove_dir_all(dir2).ok();
    }
}
