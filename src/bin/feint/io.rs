//! File output that is never half-written: write a temporary file beside the target,
//! flush it to disk, then rename it over the target (atomic on POSIX file systems). A
//! killed run leaves the previous file intact and at worst a stray `*.tmp`.

use std::io::{Read, Write};
use std::path::Path;

use feint::format::{check_size, MAX_FILE_BYTES};

pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), String> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    create_folders(dir)?;
    let name = path
        .file_name()
        .ok_or_else(|| format!("{} is not a file path", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)
            .map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
        f.write_all(contents)
            .map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
        f.sync_all()
            .map_err(|e| format!("cannot sync {}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, path)
            .map_err(|e| format!("cannot rename {} to {}: {e}", tmp.display(), path.display()))
    })();
    if result.is_err() {
        std::fs::remove_file(&tmp).ok();
    }
    result
}

/// Remove the temporary files killed writers of `path` left beside it
/// (`.NAME.PID.tmp`, see [`write_atomic`]) whose process is gone; returns how many. A
/// writer that is still running keeps its file.
pub fn remove_stale_temporaries(path: &Path) -> usize {
    let (Some(dir), Some(name)) = (
        path.parent().map(|p| {
            if p.as_os_str().is_empty() {
                Path::new(".")
            } else {
                p
            }
        }),
        path.file_name(),
    ) else {
        return 0;
    };
    let prefix = format!(".{}.", name.to_string_lossy());
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    let proc_fs = Path::new("/proc/self").exists();
    let mut removed = 0;
    for e in entries.flatten() {
        let file = e.file_name();
        let file = file.to_string_lossy();
        let Some(pid) = file
            .strip_prefix(prefix.as_str())
            .and_then(|rest| rest.strip_suffix(".tmp"))
        else {
            continue;
        };
        let Ok(pid) = pid.parse::<u32>() else {
            continue;
        };
        let alive = pid == std::process::id()
            || (proc_fs && Path::new("/proc").join(pid.to_string()).exists());
        if !alive
            && e.file_type().is_ok_and(|t| t.is_file())
            && std::fs::remove_file(e.path()).is_ok()
        {
            removed += 1;
        }
    }
    removed
}

/// Create `dir` and its missing parents, saying which part of the path is in the way when
/// one is a file.
fn create_folders(dir: &Path) -> Result<(), String> {
    check_out_folder(dir)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))
}

/// Refuse an output folder that cannot be made because a part of its path is a file,
/// before any work is done. Missing folders are fine: writing creates them.
pub fn check_out_folder(dir: &Path) -> Result<(), String> {
    match dir
        .ancestors()
        .find(|p| !p.as_os_str().is_empty() && p.exists() && !p.is_dir())
    {
        Some(file) => Err(format!(
            "cannot create the folder {}: {} is a file, not a folder",
            dir.display(),
            file.display()
        )),
        None => Ok(()),
    }
}

/// Refuse an output file path that is a folder, or under a file, before any work is done.
pub fn check_out_file(path: &Path) -> Result<(), String> {
    if path.is_dir() {
        return Err(format!("{} is a folder, not a file path", path.display()));
    }
    match path.parent().filter(|p| !p.as_os_str().is_empty()) {
        Some(dir) => check_out_folder(dir),
        None => Ok(()),
    }
}

/// Read a whole text file with a message that names it. Only a regular file (or a link to
/// one) of at most [`MAX_FILE_BYTES`] is read: a path to a device, a FIFO or a folder
/// would otherwise read forever or block.
pub fn read_text(path: &Path) -> Result<String, String> {
    let cannot = |e: std::io::Error| format!("cannot read {}: {e}", path.display());
    // Checked before opening: opening a FIFO for reading blocks until a writer comes.
    check_regular(path, &std::fs::metadata(path).map_err(cannot)?)?;
    let f = std::fs::File::open(path).map_err(cannot)?;
    // And again on what was opened, in case the path changed in between.
    check_regular(path, &f.metadata().map_err(cannot)?)?;
    let mut text = String::new();
    f.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_string(&mut text)
        .map_err(cannot)?;
    check_size(text.len(), &path.display().to_string())?;
    Ok(text)
}

fn check_regular(path: &Path, m: &std::fs::Metadata) -> Result<(), String> {
    if m.is_file() {
        check_size(
            usize::try_from(m.len()).unwrap_or(usize::MAX),
            &path.display().to_string(),
        )
    } else if m.is_dir() {
        Err(format!("{} is a folder, not a file", path.display()))
    } else {
        Err(format!(
            "{} is not a regular file (a device, FIFO or socket); only files are read",
            path.display()
        ))
    }
}
