//! Files written whole or not at all: every output goes to a temporary file
//! in the target's folder and is renamed over the target only once it is
//! complete and flushed (`tempfile`'s `persist`). A write that fails half
//! way — a full disk, a file-size limit — leaves the old file as it was and
//! no temporary behind.

use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Writes `path` through `fill`, atomically.
pub fn write_atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if path.is_dir() {
        return Err(io::Error::other("it is a folder, not a file"));
    }
    let mut temporary = tempfile::Builder::new()
        .prefix(&format!(
            ".{}.",
            path.file_name().map_or("out".into(), |n| n.to_string_lossy())
        ))
        .suffix(".tmp")
        .tempfile_in(&folder)?;
    {
        let mut writer = BufWriter::new(temporary.as_file_mut());
        fill(&mut writer)?;
        writer.flush()?;
    }
    temporary.as_file().sync_all()?;
    // On failure the temporary is dropped, which deletes it.
    temporary.persist(path).map_err(|e| e.error)?;
    Ok(())
}

/// Writes bytes to `path` atomically.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomically(path, |w| w.write_all(bytes))
}

/// A path made comparable with others: absolute, `.` and `..` resolved as
/// far as the filesystem knows (a file that does not exist yet keeps its
/// name under its folder's canonical path).
pub fn comparable(path: &Path) -> PathBuf {
    if let Ok(p) = fs::canonicalize(path) {
        return p;
    }
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    match (absolute.parent(), absolute.file_name()) {
        (Some(parent), Some(name)) => comparable(parent).join(name),
        _ => absolute,
    }
}

/// Why a set of outputs cannot be written as asked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathClash {
    #[error("{flag} {path}: that is the scenario being read; writing it would destroy the input")]
    IsInput { flag: String, path: String },
    #[error("{flag} {path}: {other} writes the same file")]
    SameAsOther {
        flag: String,
        path: String,
        other: String,
    },
}

/// Refuses outputs that are one of the inputs or the same as each other:
/// each output is (flag, path).
pub fn check_outputs(inputs: &[&Path], outputs: &[(&str, &Path)]) -> Result<(), PathClash> {
    let inputs: Vec<PathBuf> = inputs.iter().map(|p| comparable(p)).collect();
    let mut seen: Vec<(&str, PathBuf)> = Vec::new();
    for &(flag, path) in outputs {
        let c = comparable(path);
        if inputs.contains(&c) {
            return Err(PathClash::IsInput {
                flag: flag.into(),
                path: path.display().to_string(),
            });
        }
        if let Some((other, _)) = seen.iter().find(|(_, p)| *p == c) {
            return Err(PathClash::SameAsOther {
                flag: flag.into(),
                path: path.display().to_string(),
                other: (*other).into(),
            });
        }
        seen.push((flag, c));
    }
    Ok(())
}
