//! File helpers the two binaries share.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

/// Writes `text` to `path` by way of `<path>.tmp` and a rename, so that a reader (or a
/// run killed mid-write) sees the old file or the new one, never part of one.
pub fn write_atomically(path: &Path, text: &str) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, path)
        .with_context(|| format!("renaming {} to {}", tmp.display(), path.display()))?;
    Ok(())
}

/// Reads a checkpoint written by `--checkpoint`.
pub fn read_checkpoint(path: &Path) -> Result<rc_evolver::evolution::Checkpoint> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading checkpoint {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("parsing checkpoint {}", path.display()))
}

/// Writes a checkpoint atomically (the `save` of `Evolution::run_checkpointed`).
pub fn write_checkpoint(path: &Path, c: &rc_evolver::evolution::Checkpoint) -> Result<()> {
    write_atomically(path, &serde_json::to_string(c)?)
}
