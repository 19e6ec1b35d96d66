//! OFF and PLY files, read into and written from the same polygon soup as OBJ
//! ([`ObjData`]; tags and corner attributes are not part of these formats).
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
