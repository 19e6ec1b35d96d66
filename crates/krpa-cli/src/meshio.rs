//! Mesh files by extension (or `--format` for `-`, standard input and output), and atomic
//! output.

use std::io::{Read, Write};
use std::path::Path;
use std::sync::OnceLock;

use krpa_mesh::MeshError;
use krpa_mesh::formats::{parse_off, parse_ply, write_off, write_ply};
use krpa_mesh::gltf::{write_glb, write_gltf};
use krpa_mesh::obj::{ObjData, parse_obj_bytes, write_obj};
use krpa_mesh::stl::{parse_stl, write_stl};

use crate::CliError;

/// The mesh formats krpa reads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Wavefront OBJ with OpenSubdiv tags.
    Obj,
    /// Geomview OFF.
    Off,
    /// Stanford PLY.
    Ply,
    /// STL (read: ASCII or binary; written binary).
    Stl,
    /// glTF 2.0 JSON with the buffer embedded (written only).
    Gltf,
    /// Binary glTF 2.0 (written only).
    Glb,
}

/// The format `--format` gives to `-` (set once, from the command line).
static STDIO_FORMAT: OnceLock<Format> = OnceLock::new();

/// Records the `--format` of the command line for `-` paths.
pub fn set_stdio_format(f: Option<Format>) {
    if let Some(f) = f {
        let _ = STDIO_FORMAT.set(f);
    }
}

/// Whether `path` is `-` (standard input or output).
pub fn is_stdio(path: &Path) -> bool {
    path.as_os_str() == "-"
}

impl Format {
    /// The format of a path's extension (case-insensitive), or `--format` for `-`.
    pub fn of(path: &Path) -> Result<Format, CliError> {
        if is_stdio(path) {
            return STDIO_FORMAT.get().copied().ok_or_else(|| {
                CliError::BadInput(
                    "`-` (standard input or output) needs --format obj|off|ply|stl|gltf|glb"
                        .to_string(),
                )
            });
        }
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("obj") => Ok(Format::Obj),
            Some("off") => Ok(Format::Off),
            Some("ply") => Ok(Format::Ply),
            Some("stl") => Ok(Format::Stl),
            Some("gltf") => Ok(Format::Gltf),
            Some("glb") => Ok(Format::Glb),
            _ => Err(CliError::BadInput(format!(
                "{}: unknown mesh format (the extension must be .obj, .off, .ply, .stl, .gltf or .glb)",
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
            Format::Stl => "stl",
            Format::Gltf => "gltf",
            Format::Glb => "glb",
        }
    }

    /// What of an [`ObjData`] the format cannot hold, for the note `convert` prints.
    pub fn cannot_hold(self, d: &ObjData) -> Vec<&'static str> {
        let mut lost = Vec::new();
        if self != Format::Obj && !d.tags.is_empty() {
            lost.push("subdivision tags");
        }
        if !matches!(self, Format::Obj | Format::Gltf | Format::Glb) {
            if !d.texcoords.is_empty() {
                lost.push("texture coordinates");
            }
            if !d.normals.is_empty() && self != Format::Stl {
                lost.push("normals");
            }
        }
        lost
    }

    /// Whether the format holds triangles only (polygons are cut into fans on writing).
    pub fn triangles_only(self) -> bool {
        matches!(self, Format::Stl | Format::Gltf | Format::Glb)
    }
}

/// A mesh error as bad input (exit 3).
pub fn bad(e: MeshError) -> CliError {
    CliError::BadInput(e.to_string())
}

/// Reads a mesh file of any supported format (`-`: standard input, with `--format`).
pub fn read_mesh(path: &Path) -> Result<(ObjData, Format), CliError> {
    let format = Format::of(path)?;
    let (bytes, name) = if is_stdio(path) {
        let mut b = Vec::new();
        std::io::stdin()
            .lock()
            .read_to_end(&mut b)
            .map_err(|e| CliError::BadInput(format!("standard input: {e}")))?;
        (b, "<stdin>".to_string())
    } else {
        let b = std::fs::read(path)
            .map_err(|e| CliError::BadInput(format!("{}: {e}", path.display())))?;
        (b, path.display().to_string())
    };
    let data = match format {
        Format::Obj => parse_obj_bytes(&bytes, &name),
        Format::Off => parse_off(&bytes, &name),
        Format::Ply => parse_ply(&bytes, &name),
        Format::Stl => parse_stl(&bytes, &name),
        Format::Gltf | Format::Glb => {
            return Err(CliError::BadInput(format!(
                "{name}: glTF is an output format only (krpa reads .obj, .off, .ply and .stl)"
            )));
        }
    }
    .map_err(bad)?;
    Ok((data, format))
}

/// Writes `bytes` to `path` through a temporary file (`-`: standard output); failure is bad
/// input (the path).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    if is_stdio(path) {
        let mut out = std::io::stdout().lock();
        return out
            .write_all(bytes)
            .and_then(|()| out.flush())
            .map_err(|e| CliError::BadInput(format!("cannot write standard output: {e}")));
    }
    krpa_render::write_atomically(path, bytes)
        .map_err(|e| CliError::BadInput(format!("cannot write {}: {e}", path.display())))
}

/// Encodes a mesh in the format of `path` (or `--format` for `-`) and writes it atomically.
pub fn write_mesh(path: &Path, data: &ObjData) -> Result<(), CliError> {
    let format = Format::of(path)?;
    let mut buf = Vec::new();
    let encoded = match format {
        Format::Obj => write_obj(&mut buf, data),
        Format::Off => write_off(&mut buf, data),
        Format::Ply => write_ply(&mut buf, data, false),
        Format::Stl => write_stl(&mut buf, data, true),
        Format::Gltf => write_gltf(&mut buf, data),
        Format::Glb => write_glb(&mut buf, data),
    };
    match encoded {
        Ok(()) => {}
        // Values glTF cannot hold (beyond f32, zero normals, no triangles) are the input's.
        Err(e @ MeshError::OperationRejected { .. }) => return Err(bad(e)),
        Err(e) => {
            return Err(CliError::Internal(format!(
                "cannot encode {}: {e}",
                path.display()
            )));
        }
    }
    write_file(path, &buf)
}
