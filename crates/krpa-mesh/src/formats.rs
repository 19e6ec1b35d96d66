//! OFF and PLY files, read into and written from the same polygon soup as OBJ
//! ([`ObjData`]; subdivision tags are not part of these formats, and OFF holds positions
//! and faces only).
//!
//! * OFF: Geomview's Object File Format (`OFF`, counts `V F E`, then `x y z` lines, then
//!   `n i0 .. i(n-1)` lines with 0-based indices; `#` comments; trailing colour values on
//!   face lines are ignored). Reference: the Geomview manual, section "OFF Files".
//! * PLY: Turk's Polygon File Format, ASCII and binary in either byte order, with normals,
//!   texture coordinates and colours, by a streaming reader and writer of this crate (see
//!   [`parse_ply`] and the PLY section below).
//!
//! Header counts are checked against the file size before anything is allocated; the
//! `*_limited` readers also take a size limit (the memory budget of the caller).
//!
//! # PLY
//!
//! Why by hand: the PLY crates of the ecosystem (`ply-rs` and its fork `ply-rs-bw`, the
//! one krpa used) parse every element into a map from property names to boxed values,
//! about 18 times the file's size in memory (3.3 GB for a 184 MB file) and slow to write
//! (5.2 s for 559k vertices); none streams into flat arrays. krpa-mesh's own codec reads straight
//! from a buffered source into the [`ObjData`] arrays and writes straight from them, so
//! reading needs the soup and a 256 KiB buffer, and writing only the buffer.
//!
//! Format (Greg Turk, "The PLY Polygon File Format", 1994, and the conventions of the
//! tools that write it):
//!
//! * header: `ply`, `format ascii|binary_little_endian|binary_big_endian 1.0`, `comment`
//!   and `obj_info` lines, `element NAME COUNT` followed by `property TYPE NAME` and
//!   `property list COUNT_TYPE ITEM_TYPE NAME` lines, `end_header`; the types are `char`
//!   `uchar` `short` `ushort` `int` `uint` `float` `double` and their sized aliases
//!   `int8` .. `float64`;
//! * `vertex`: `x y z` (required), normals `nx ny nz`, texture coordinates `u v`, `s t`,
//!   `texture_u texture_v` or `texture_s texture_t`, colours `red green blue [alpha]`
//!   (integer types scaled from their range to [0, 1], float types as they are);
//! * `face`: the index list `vertex_indices` (or `vertex_index`), and per-corner texture
//!   coordinates as MeshLab writes them, a list `texcoord` of `2n` values;
//! * every other element and property is read past and ignored.
//!
//! Reading maps per-vertex UVs and normals to one texture coordinate / normal per vertex
//! with `face_texcoords` / `face_normals` equal to the corner's vertex; per-corner UVs to one
//! texture coordinate per corner. Writing puts UVs per vertex when every corner of a vertex
//! has the same UV, else as the per-face `texcoord` list (UV seams); normals per vertex when
//! they agree at every vertex (else they are not written; [`ply_drops`] says so). Positions,
//! normals and UVs are written as `double` (exact), colours as `uchar` when every channel is
//! a multiple of 1/255, else as `float`.
//!
//! Errors name the file and, for the header and ASCII bodies, the 1-based line
//! ([`MeshError::File`]); for binary bodies the byte offset ([`MeshError::FileAtByte`]).
//! Header counts are checked against the file's size (when it is known) and against the
//! reader's memory limit before anything is allocated.

use std::io::Write;
use std::path::Path;

use crate::error::{FileErrorKind, MeshError};
use crate::io_util::{Precision, TextOut};
use crate::obj::{ObjData, WriteError};

pub use crate::ply::{
    PLY_ASCII_MAX_ELEMENTS, PlyEncoding, parse_ply, ply_drops, read_ply, read_ply_from,
    read_ply_limited, write_ply, write_ply_file,
};

/// Parses OFF bytes; `file` names the source in errors.
///
/// # Errors
/// [`MeshError::File`] with [`FileErrorKind::NotUtf8`], [`FileErrorKind::Empty`],
/// [`FileErrorKind::BadHeader`], [`FileErrorKind::CountTooLarge`] (more elements announced
/// than the file can hold), [`FileErrorKind::Truncated`], [`FileErrorKind::NotANumber`],
/// [`FileErrorKind::NonFinite`], [`FileErrorKind::IndexOutOfRange`] or
/// [`FileErrorKind::FaceTooSmall`].
///
/// ```
/// let d = krpa_mesh::formats::parse_off(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off")?;
/// assert_eq!((d.positions.len(), d.face_vertices.clone()), (3, vec![0, 1, 2]));
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn parse_off(bytes: &[u8], file: &str) -> Result<ObjData, MeshError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        MeshError::file(file, line, FileErrorKind::NotUtf8)
    })?;
    let mut toks = text.lines().enumerate().flat_map(|(i, l)| {
        let l = l.split('#').next().unwrap_or("");
        l.split_ascii_whitespace().map(move |t| (i + 1, t))
    });
    let err = |line, kind| MeshError::file(file, line, kind);
    let Some((l0, head)) = toks.next() else {
        return Err(err(0, FileErrorKind::Empty));
    };
    if head != "OFF" {
        return Err(err(
            l0,
            FileErrorKind::BadHeader {
                reason: format!("expected `OFF`, found `{head}`"),
            },
        ));
    }
    let mut count = |what: &'static str| -> Result<u64, MeshError> {
        let (l, t) = toks
            .next()
            .ok_or(err(l0, FileErrorKind::Truncated { what: "header" }))?;
        t.parse::<u64>().map_err(|_| {
            err(
                l,
                FileErrorKind::BadHeader {
                    reason: format!("{what} count `{t}`"),
                },
            )
        })
    };
    let nv = count("vertex")?;
    let nf = count("face")?;
    let _ne = count("edge")?;
    // Each vertex takes at least 6 bytes ("0 0 0\n"), each face at least 8 ("3 0 1 2\n").
    let len = bytes.len() as u64;
    if nv > len / 6 {
        return Err(err(
            l0,
            FileErrorKind::CountTooLarge {
                what: "vertex",
                count: nv,
            },
        ));
    }
    if nf > len / 8 {
        return Err(err(
            l0,
            FileErrorKind::CountTooLarge {
                what: "face",
                count: nf,
            },
        ));
    }
    let mut d = ObjData::default();
    d.positions.reserve(nv as usize);
    let mut last = l0;
    let mut num = |what: &'static str,
                   toks: &mut dyn Iterator<Item = (usize, &str)>|
     -> Result<(usize, f64), MeshError> {
        let (l, t) = toks
            .next()
            .ok_or(err(last, FileErrorKind::Truncated { what }))?;
        last = l;
        let x: f64 = t.parse().map_err(|_| {
            err(
                l,
                FileErrorKind::NotANumber {
                    token: t.to_string(),
                },
            )
        })?;
        Ok((l, x))
    };
    for _ in 0..nv {
        let mut p = [0.0; 3];
        for c in &mut p {
            let (l, x) = num("vertices", &mut toks)?;
            if !x.is_finite() {
                return Err(err(
                    l,
                    FileErrorKind::NonFinite {
                        token: x.to_string(),
                    },
                ));
            }
            *c = x;
        }
        d.positions.push(p);
    }
    // Faces: `n i0 ... i(n-1)` and possibly colour values up to the end of the line.
    let mut pending: Option<(usize, &str)> = None;
    for _ in 0..nf {
        let (l, t) = match pending.take().or_else(|| toks.next()) {
            Some(x) => x,
            None => return Err(err(last, FileErrorKind::Truncated { what: "faces" })),
        };
        let n: usize = t.parse().map_err(|_| {
            err(
                l,
                FileErrorKind::NotANumber {
                    token: t.to_string(),
                },
            )
        })?;
        if n < 3 {
            return Err(err(l, FileErrorKind::FaceTooSmall { size: n }));
        }
        if n as u64 > len {
            return Err(err(
                l,
                FileErrorKind::CountTooLarge {
                    what: "face corner",
                    count: n as u64,
                },
            ));
        }
        for _ in 0..n {
            let (li, t) = toks
                .next()
                .ok_or(err(l, FileErrorKind::Truncated { what: "face" }))?;
            let i: i64 = t.parse().map_err(|_| {
                err(
                    li,
                    FileErrorKind::NotANumber {
                        token: t.to_string(),
                    },
                )
            })?;
            if i < 0 || i as u64 >= nv {
                return Err(err(
                    li,
                    FileErrorKind::IndexOutOfRange {
                        index: i,
                        count: nv as usize,
                    },
                ));
            }
            d.face_vertices.push(i as u32);
        }
        d.face_sizes.push(n as u32);
        // Skip colour tokens on the same line.
        for (lt, t) in toks.by_ref() {
            if lt != l {
                pending = Some((lt, t));
                break;
            }
        }
        last = l;
    }
    if d.positions.is_empty() && d.face_sizes.is_empty() {
        return Err(err(l0, FileErrorKind::Empty));
    }
    Ok(d)
}

/// Reads an OFF file. Errors as [`parse_off`], plus [`MeshError::Io`].
///
/// # Errors
/// See [`parse_off`].
pub fn read_off(path: impl AsRef<Path>) -> Result<ObjData, MeshError> {
    read_off_limited(path, u64::MAX)
}

/// Reads an OFF file (or a pipe) of at most `max_bytes` bytes; see
/// [`read_file_limited`](crate::read_file_limited).
///
/// # Errors
/// As [`parse_off`], plus [`MeshError::TooLarge`], [`MeshError::NotAFile`] and
/// [`MeshError::Io`].
///
/// ```
/// let e = krpa_mesh::formats::read_off_limited("/dev/zero", 1 << 20).unwrap_err();
/// assert!(matches!(e, krpa_mesh::MeshError::NotAFile { .. }));
/// ```
pub fn read_off_limited(path: impl AsRef<Path>, max_bytes: u64) -> Result<ObjData, MeshError> {
    let path = path.as_ref();
    let bytes = crate::io_util::read_file_limited(path, max_bytes)?;
    parse_off(&bytes, &path.display().to_string())
}

fn write_off_inner(w: impl Write, d: &ObjData) -> Result<(), WriteError> {
    let total: usize = d.face_sizes.iter().map(|&n| n as usize).sum();
    if total != d.face_vertices.len() {
        return Err(WriteError::Mesh(MeshError::FaceSizeMismatch {
            expected: total,
            found: d.face_vertices.len(),
        }));
    }
    let mut o = TextOut::new(w, Precision::Shortest);
    o.bytes(b"OFF\n")?;
    o.uint(d.positions.len() as u64)?;
    o.bytes(b" ")?;
    o.uint(d.face_sizes.len() as u64)?;
    o.bytes(b" 0")?;
    o.newline()?;
    for p in &d.positions {
        o.float(p[0])?;
        o.floats(&p[1..])?;
        o.newline()?;
    }
    let mut c = 0usize;
    for &n in &d.face_sizes {
        o.uint(u64::from(n))?;
        for &v in &d.face_vertices[c..c + n as usize] {
            o.bytes(b" ")?;
            o.uint(u64::from(v))?;
        }
        o.newline()?;
        c += n as usize;
    }
    o.finish()?;
    Ok(())
}

/// Writes positions and faces as OFF (shortest round-trip float formatting).
///
/// # Errors
/// [`MeshError::Io`], or [`MeshError::FaceSizeMismatch`] for inconsistent face arrays.
///
/// ```
/// let d = krpa_mesh::formats::parse_off(b"OFF 3 1 0 0.1 0 0 1 0 0 0 1 0 3 0 1 2", "a")?;
/// let mut out = Vec::new();
/// krpa_mesh::formats::write_off(&mut out, &d)?;
/// assert_eq!(krpa_mesh::formats::parse_off(&out, "b")?, d);
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_off(w: impl Write, d: &ObjData) -> Result<(), MeshError> {
    write_off_inner(w, d).map_err(|e| match e {
        WriteError::Io(e) => MeshError::io(Path::new("<writer>"), &e),
        WriteError::Mesh(m) => m,
    })
}

/// Writes OFF to `path` through a temporary sibling and a rename.
///
/// # Errors
/// As [`write_off`].
pub fn write_off_file(path: impl AsRef<Path>, d: &ObjData) -> Result<(), MeshError> {
    crate::io_util::write_atomically_inner(path.as_ref(), |w| write_off_inner(w, d))
}
