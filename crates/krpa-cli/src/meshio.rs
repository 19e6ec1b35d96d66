//! Mesh files by extension (or `--format` for `-`, standard input and output), read under
//! the memory budget and streamed into their temporary file.

use std::io::{Read, Write};
use std::path::Path;
use std::sync::OnceLock;

use krpa_mesh::formats::{
    PlyEncoding, parse_off, read_ply_from, read_ply_limited, write_off, write_off_file, write_ply,
    write_ply_file,
};
use krpa_mesh::gltf::{write_glb, write_glb_file, write_gltf, write_gltf_file};
use krpa_mesh::obj::{ObjData, parse_obj_bytes, write_obj_file_with, write_obj_with};
use krpa_mesh::stl::{parse_stl, write_stl, write_stl_file};
use krpa_mesh::{MeshError, Precision};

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
        if self == Format::Ply {
            let mut lost = krpa_mesh::formats::ply_drops(d);
            if !d.attributes.is_empty() {
                lost.push("groups, objects, materials and smoothing groups");
            }
            return lost;
        }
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
        if !d.vertex_colors.is_empty() {
            lost.push("vertex colours");
        }
        if self != Format::Obj && !d.attributes.is_empty() {
            lost.push("groups, objects, materials and smoothing groups");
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

/// The memory that reading an input may take: the subdivision budget.
const READ_BUDGET: u64 = krpa_subdiv::DEFAULT_MEMORY_BUDGET as u64;

/// Reads a mesh file of any supported format (`-`: standard input, with `--format`): a
/// regular file or a pipe, never a device; what reading holds (the text of OBJ, OFF and STL
/// files, about 3 bytes of soup per byte of text; the streamed PLY soup) must fit the memory
/// budget.
pub fn read_mesh(path: &Path) -> Result<(ObjData, Format), CliError> {
    let format = Format::of(path)?;
    if matches!(format, Format::Gltf | Format::Glb) {
        return Err(CliError::BadInput(format!(
            "{}: glTF is an output format only (krpa reads .obj, .off, .ply and .stl)",
            path.display()
        )));
    }
    let stdio = is_stdio(path);
    let name = if stdio {
        "<stdin>".to_string()
    } else {
        path.display().to_string()
    };
    let data = if format == Format::Ply {
        if stdio {
            read_ply_from(std::io::stdin().lock(), &name, READ_BUDGET)
        } else {
            read_ply_limited(path, READ_BUDGET)
        }
        .map_err(bad)?
    } else {
        let bytes = if stdio {
            let mut b = Vec::new();
            std::io::stdin()
                .lock()
                .take(READ_BUDGET / 4 + 1)
                .read_to_end(&mut b)
                .map_err(|e| CliError::BadInput(format!("standard input: {e}")))?;
            if b.len() as u64 > READ_BUDGET / 4 {
                return Err(CliError::BadInput(format!(
                    "standard input: more than {} bytes, above the memory budget",
                    READ_BUDGET / 4
                )));
            }
            b
        } else {
            krpa_mesh::read_file_limited(path, READ_BUDGET / 4).map_err(bad)?
        };
        match format {
            Format::Obj => parse_obj_bytes(&bytes, &name),
            Format::Off => parse_off(&bytes, &name),
            _ => parse_stl(&bytes, &name),
        }
        .map_err(bad)?
    };
    Ok((data, format))
}

/// Writes `bytes` to `path` through a temporary file (`-`: standard output); failure is bad
/// input (the path).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    if is_stdio(path) {
        // StdoutSink never fails; its error is reported by `main`.
        let mut out = crate::StdoutSink;
        let _ = out.write_all(bytes).and_then(|()| out.flush());
        return Ok(());
    }
    krpa_mesh::write_atomically(path, |w| w.write_all(bytes))
        .map_err(|e| CliError::BadInput(format!("cannot write {e}")))
}

/// Streams a mesh in the format of `path` (or `--format` for `-`) into its temporary file and
/// renames it into place. PLY is ASCII for small meshes and binary little-endian for large
/// ones ([`PlyEncoding::for_data`]); STL is written binary. OBJ floats are the shortest
/// decimals that read back as the same f64.
pub fn write_mesh(path: &Path, data: &ObjData) -> Result<(), CliError> {
    write_mesh_with(path, data, Precision::Shortest)
}

/// [`write_mesh`] with OBJ floats at `precision` (the other formats ignore it).
pub fn write_mesh_with(path: &Path, data: &ObjData, precision: Precision) -> Result<(), CliError> {
    let format = Format::of(path)?;
    let result = if is_stdio(path) {
        // StdoutSink never fails; its error is reported by `main`.
        let mut out = std::io::BufWriter::new(crate::StdoutSink);
        let r = match format {
            Format::Obj => write_obj_with(&mut out, data, precision),
            Format::Off => write_off(&mut out, data),
            Format::Ply => write_ply(&mut out, data, PlyEncoding::for_data(data)),
            Format::Stl => write_stl(&mut out, data, true),
            Format::Gltf => write_gltf(&mut out, data),
            Format::Glb => write_glb(&mut out, data),
        };
        let _ = out.flush();
        r
    } else {
        match format {
            Format::Obj => write_obj_file_with(path, data, precision),
            Format::Off => write_off_file(path, data),
            Format::Ply => write_ply_file(path, data, PlyEncoding::for_data(data)),
            Format::Stl => write_stl_file(path, data, true),
            Format::Gltf => write_gltf_file(path, data),
            Format::Glb => write_glb_file(path, data),
        }
    };
    result.map_err(|e| match e {
        e @ (MeshError::Io { .. } | MeshError::Unwritable { .. }) => {
            CliError::BadInput(format!("cannot write {e}"))
        }
        // Values glTF cannot hold (beyond f32, zero normals, no triangles) are the input's.
        e @ MeshError::OperationRejected { .. } => bad(e),
        e => CliError::Internal(format!("cannot encode {}: {e}", path.display())),
    })
}
