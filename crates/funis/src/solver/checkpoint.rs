//! Checkpoints of paver runs, written atomically, and their loading.

use super::{PaveSettings, Paving};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};

/// A checkpoint could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// File system error.
    #[error("checkpoint {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The file is not a funis checkpoint.
    #[error("checkpoint {path} is not a valid funis checkpoint: {message}")]
    Format {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// What a checkpoint file holds: the settings and the paving so far.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Format marker and version.
    pub format: String,
    /// Settings of the run.
    pub settings: PaveSettings,
    /// The paving, with its pending boxes.
    pub paving: Paving,
}

const FORMAT: &str = "funis-checkpoint-1";

/// Writes `contents` to `path` atomically: a temporary file in the same
/// folder, flushed to disk, then renamed over the target.
pub fn write_atomically(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// Writes a checkpoint of `paving` (JSON; floats round-trip exactly).
pub fn write_checkpoint(
    path: &Path,
    settings: &PaveSettings,
    paving: &Paving,
) -> Result<(), CheckpointError> {
    let cp = Checkpoint {
        format: FORMAT.into(),
        settings: settings.clone(),
        paving: paving.clone(),
    };
    let json = serde_json::to_vec(&cp).map_err(|e| CheckpointError::Format {
        path: path.into(),
        message: e.to_string(),
    })?;
    write_atomically(path, &json).map_err(|source| CheckpointError::Io {
        path: path.into(),
        source,
    })
}

/// Reads a checkpoint written by [`write_checkpoint`].
pub fn read_checkpoint(path: &Path) -> Result<Checkpoint, CheckpointError> {
    let bytes = std::fs::read(path).map_err(|source| CheckpointError::Io {
        path: path.into(),
        source,
    })?;
    let cp: Checkpoint = serde_json::from_slice(&bytes).map_err(|e| CheckpointError::Format {
        path: path.into(),
        message: e.to_string(),
    })?;
    if cp.format != FORMAT {
        return Err(CheckpointError::Format {
            path: path.into(),
            message: format!("format {:?}, expected {FORMAT:?}", cp.format),
        });
    }
    Ok(cp)
}
