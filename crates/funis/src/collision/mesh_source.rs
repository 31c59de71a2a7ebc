//! The meshes of a job: an STL file, its placement and profile error, read
//! once and recorded by the SHA-256 of its contents.

use super::{Mesh, MeshError, Placement};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A mesh of a job: its STL file (and the SHA-256 of its contents),
/// placement and profile error (m), loaded once (and again after
/// deserialisation, checked against the digest).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct MeshSource {
    /// The STL file.
    pub file: PathBuf,
    /// SHA-256 (hex) of the file's contents when it was read: what a result
    /// or a checkpoint depends on, wherever the file lies.
    pub sha256: String,
    /// Its placement.
    pub placement: Placement,
    /// Largest distance between the real surface and the mesh, either side (m).
    pub profile_error: f64,
    #[serde(skip)]
    mesh: Option<Arc<Mesh>>,
}

impl PartialEq for MeshSource {
    fn eq(&self, other: &Self) -> bool {
        self.sha256 == other.sha256
            && self.placement == other.placement
            && self.profile_error == other.profile_error
    }
}

/// The file's bytes and their SHA-256 (hex).
pub(super) fn read_with_digest(file: &Path) -> Result<(Vec<u8>, String), MeshError> {
    let bytes = std::fs::read(file).map_err(|e| MeshError::Read {
        file: file.display().to_string(),
        message: e.to_string(),
    })?;
    let digest = crate::io::sha256_hex(&bytes);
    Ok((bytes, digest))
}

impl MeshSource {
    /// Reads and validates the mesh.
    ///
    /// # Errors
    ///
    /// [`MeshError`] naming the file and the problem.
    pub fn load(
        file: PathBuf,
        placement: Placement,
        profile_error: f64,
    ) -> Result<MeshSource, MeshError> {
        let (bytes, sha256) = read_with_digest(&file)?;
        let mesh = Mesh::from_stl_bytes(&file, &bytes, placement, profile_error)?;
        Ok(MeshSource {
            file,
            sha256,
            placement,
            profile_error,
            mesh: Some(Arc::new(mesh)),
        })
    }

    /// The mesh (read again if this source was deserialised).
    ///
    /// # Errors
    ///
    /// [`MeshError`] if the file no longer reads or its contents changed.
    pub fn mesh(&self) -> Result<Arc<Mesh>, MeshError> {
        if let Some(m) = &self.mesh {
            return Ok(Arc::clone(m));
        }
        let (bytes, sha256) = read_with_digest(&self.file)?;
        if sha256 != self.sha256 {
            return Err(MeshError::Read {
                file: self.file.display().to_string(),
                message: "the file changed since the job was read (read the job again)".into(),
            });
        }
        Ok(Arc::new(Mesh::from_stl_bytes(
            &self.file,
            &bytes,
            self.placement,
            self.profile_error,
        )?))
    }
}
