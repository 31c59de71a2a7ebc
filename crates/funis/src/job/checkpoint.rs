//! Checkpoints of paver runs, written atomically, and their loading.
//!
//! A checkpoint records what its paving depends on (`inputs`: the caller's
//! description of the robot, the constraints, the workspace and the
//! settings that change decisions) and a SHA-256 digest of its contents'
//! JSON text, written once and hashed as written. Reading it back checks the digest (a file modified or damaged
//! after it was written is refused) and that its boxes partition the
//! paving's initial box ([`crate::solver::check_partition`]); whether its inputs are
//! the caller's is for the caller to check (issue 12: a resume trusted a
//! checkpoint that no longer matched its job).

use crate::solver::{PaveSettings, Paving};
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
    /// The file is not a funis checkpoint, or not one that can be trusted.
    #[error("checkpoint {path} is not a valid funis checkpoint: {message} (run without --resume to start over)")]
    Format {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// What a checkpoint file holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// What the paving depends on, as the caller described it.
    pub inputs: serde_json::Value,
    /// Settings of the run.
    pub settings: PaveSettings,
    /// The paving, with its pending boxes.
    pub paving: Paving,
}

/// The file: a format marker, the SHA-256 (hex) of the body's JSON text, and
/// the body (a [`Checkpoint`]) as that very text.
#[derive(Serialize, Deserialize)]
struct File<'a> {
    format: String,
    digest: String,
    #[serde(borrow)]
    body: &'a serde_json::value::RawValue,
}

const FORMAT: &str = "funis-checkpoint-2";

/// The digest of a body's JSON text.
fn digest(body: &str) -> String {
    crate::io::sha256_hex(body.as_bytes())
}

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

/// Writes a checkpoint of `paving` with the `inputs` it depends on (JSON;
/// floats round-trip exactly).
pub fn write_checkpoint(
    path: &Path,
    inputs: &serde_json::Value,
    settings: &PaveSettings,
    paving: &Paving,
) -> Result<(), CheckpointError> {
    #[derive(Serialize)]
    struct Body<'b> {
        inputs: &'b serde_json::Value,
        settings: &'b PaveSettings,
        paving: &'b Paving,
    }
    write_digested(
        path,
        FORMAT,
        &Body {
            inputs,
            settings,
            paving,
        },
    )
}

/// Writes `body` to `path` atomically as a file of `format` with the
/// SHA-256 of the body's JSON text (see [`read_digested`]).
pub fn write_digested(
    path: &Path,
    format: &str,
    body: &impl Serialize,
) -> Result<(), CheckpointError> {
    let format_error = |e: serde_json::Error| CheckpointError::Format {
        path: path.into(),
        message: e.to_string(),
    };
    let body = serde_json::to_string(body).map_err(format_error)?;
    let raw = serde_json::value::RawValue::from_string(body).map_err(format_error)?;
    let file = File {
        format: format.into(),
        digest: digest(raw.get()),
        body: &raw,
    };
    let json = serde_json::to_vec(&file).map_err(format_error)?;
    write_atomically(path, &json).map_err(|source| CheckpointError::Io {
        path: path.into(),
        source,
    })
}

/// Reads a checkpoint written by [`write_checkpoint`], with its digest and
/// its paving checked ([`Paving::check_consistency`]).
pub fn read_checkpoint(path: &Path) -> Result<Checkpoint, CheckpointError> {
    let cp: Checkpoint = read_digested(path, FORMAT)?;
    cp.paving
        .check_consistency()
        .map_err(|message| CheckpointError::Format {
            path: path.into(),
            message,
        })?;
    Ok(cp)
}

/// Reads a file written by [`write_digested`] with the same `format`,
/// refusing it if its digest does not match its body.
pub fn read_digested<T: serde::de::DeserializeOwned>(
    path: &Path,
    format: &str,
) -> Result<T, CheckpointError> {
    let bytes = std::fs::read(path).map_err(|source| CheckpointError::Io {
        path: path.into(),
        source,
    })?;
    let invalid = |message: String| CheckpointError::Format {
        path: path.into(),
        message,
    };
    #[derive(Deserialize)]
    struct Marker {
        format: Option<String>,
    }
    let marker: Marker = serde_json::from_slice(&bytes).map_err(|e| invalid(e.to_string()))?;
    if marker.format.as_deref() != Some(format) {
        return Err(invalid(format!(
            "format {:?}, expected {format:?} (written by another version of funis, or another kind of run)",
            marker.format
        )));
    }
    let file: File = serde_json::from_slice(&bytes).map_err(|e| invalid(e.to_string()))?;
    if digest(file.body.get()) != file.digest {
        return Err(invalid(
            "its contents do not match their digest: the file was modified or damaged after funis wrote it".into(),
        ));
    }
    serde_json::from_str(file.body.get()).map_err(|e| invalid(e.to_string()))
}
