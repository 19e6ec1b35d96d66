//! Mesh files by extension, read under the memory budget and written atomically.

use std::path::Path;

use krpa_mesh::MeshError;
use krpa_mesh::formats::{
    PlyEncoding, parse_off, read_ply_limited, write_off_file, write_ply_file,
};
use krpa_mesh::obj::{ObjData, parse_obj_bytes, write_obj_file};

use crate::CliError;

/// The mesh formats krpa reads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Wavefront OBJ with OpenSubdiv tags.
    Obj,
    /// Geomview OFF.
    Off,
    /// Stanford PLY.
    Ply,
}

impl Format {
    /// The format of a path's extension (case-insensitive).
    pub fn of(path: &Path) -> Result<Format, CliError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("obj") => Ok(Format::Obj),
            Some("off") => Ok(Format::Off),
            Some("ply") => Ok(Format::Ply),
            _ => Err(CliError::BadInput(format!(
                "{}: unknown mesh format (the extension must be .obj, .off or .ply)",
                path.display()
            ))),
        }
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Format::Obj => "obj",
            Format::Off => "off",
            Format::Ply => "ply",
        }
    }
}

/// A mesh error as bad input (exit 3).
pub fn bad(e: MeshError) -> CliError {
    CliError::BadInput(e.to_string())
}

/// The memory that reading an input may take: the subdivision budget.
const READ_BUDGET: u64 = krpa_subdiv::DEFAULT_MEMORY_BUDGET as u64;

/// Reads a mesh file of any supported format: a regular file or a pipe, never a device;
/// what reading holds (the text of OBJ and OFF files, about 3 bytes of soup per byte of
/// text; the streamed PLY soup) must fit the memory budget.
pub fn read_mesh(path: &Path) -> Result<(ObjData, Format), CliError> {
    let format = Format::of(path)?;
    let name = path.display().to_string();
    let data = match format {
        Format::Obj | Format::Off => {
            let bytes = krpa_mesh::read_file_limited(path, READ_BUDGET / 4).map_err(bad)?;
            match format {
                Format::Obj => parse_obj_bytes(&bytes, &name),
                _ => parse_off(&bytes, &name),
            }
        }
        Format::Ply => read_ply_limited(path, READ_BUDGET),
    }
    .map_err(bad)?;
    Ok((data, format))
}

/// Writes `bytes` to `path` through a temporary file; failure is bad input (the path).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    krpa_mesh::write_atomically(path, |w| w.write_all(bytes))
        .map_err(|e| CliError::BadInput(format!("cannot write {e}")))
}

/// Streams a mesh in the format of `path` into its temporary file and renames it into
/// place. PLY is ASCII for small meshes and binary little-endian for large ones
/// ([`PlyEncoding::for_data`]).
pub fn write_mesh(path: &Path, data: &ObjData) -> Result<(), CliError> {
    let format = Format::of(path)?;
    match format {
        Format::Obj => write_obj_file(path, data),
        Format::Off => write_off_file(path, data),
        Format::Ply => write_ply_file(path, data, PlyEncoding::for_data(data)),
    }
    .map_err(|e| match e {
        e @ (MeshError::Io { .. } | MeshError::Unwritable { .. }) => {
            CliError::BadInput(format!("cannot write {e}"))
        }
        e => CliError::Internal(format!("cannot encode {}: {e}", path.display())),
    })
}
