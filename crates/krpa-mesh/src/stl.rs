//! STL files (stereolithography), ASCII and binary, read into and written from the same
//! polygon soup as OBJ ([`ObjData`]).
//!
//! The format (3D Systems, *StereoLithography Interface Specification*, 1988; the binary
//! layout as every slicer reads it):
//!
//! * binary: an 80-byte header (ignored when reading), a little-endian `u32` triangle count,
//!   then per triangle 50 bytes: the facet normal and three vertices as twelve little-endian
//!   `f32`, and a `u16` "attribute byte count" (written 0, ignored when reading);
//! * ASCII: `solid NAME`, then per triangle `facet normal nx ny nz` / `outer loop` / three
//!   `vertex x y z` / `endloop` / `endfacet`, and `endsolid NAME`.
//!
//! A file is binary when its size is exactly `84 + 50 n` for the count `n` in its header
//! (many binary files begin with the word `solid` too); otherwise it is ASCII if it begins
//! with `solid`, and an error if not.
//!
//! STL holds triangles only, each with its own three corner positions. Reading welds
//! corners with bit-identical coordinates (with `-0.0` equal to `0.0`) into shared vertices,
//! so the half-edge mesh and subdivision see the connectivity; the facet normals are kept as
//! one normal per face (`normals[i]` is face `i`'s, and `face_normals` points every corner
//! of face `i` at it). Writing cuts every polygon into a fan from its first corner (correct
//! for convex faces; triangulate non-convex ones first, for example with
//! [`SurfaceMesh::triangulate`](crate::SurfaceMesh::triangulate)) and writes each triangle's
//! unit normal computed from its corners (the file's normals are not trusted). Binary STL
//! stores `f32`, so positions round-trip exactly only when they are `f32` values; ASCII
//! prints Rust's shortest round-trip form of the `f64` and round-trips exactly. Texture
//! coordinates, corner normals and subdivision tags are not part of the format.
//!
//! ```
//! use krpa_mesh::{obj::parse_obj, stl};
//! let quad = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")?;
//! let mut bytes = Vec::new();
//! stl::write_stl(&mut bytes, &quad, true)?;
//! assert_eq!(bytes.len(), 84 + 2 * 50);
//! let back = stl::parse_stl(&bytes, "quad.stl")?;
//! assert_eq!(back.positions, quad.positions);
//! assert_eq!(back.face_vertices, vec![0, 1, 2, 0, 2, 3]);
//! assert_eq!(back.normals[0], [0.0, 0.0, 1.0]);
//! # Ok::<(), krpa_mesh::MeshError>(())
//! ```

use std::collections::HashMap;
use std::io::Write;
use std::path::Path;

use crate::error::{FileErrorKind, MeshError};
use crate::obj::{ObjData, WriteError};

/// Bytes of the binary header: 80 free bytes and the `u32` triangle count.
const HEADER: usize = 84;
/// Bytes of one binary triangle record.
const RECORD: usize = 50;

/// Parses STL bytes (binary or ASCII, see the [module docs](self)); `file` names the source
/// in errors.
///
/// # Errors
/// [`MeshError::File`] with [`FileErrorKind::Empty`] (no triangles),
/// [`FileErrorKind::BadHeader`] (neither a binary size nor an ASCII `solid` start),
/// [`FileErrorKind::Truncated`] or [`FileErrorKind::CountTooLarge`] (a binary file shorter
/// or longer than its count says and not ASCII), [`FileErrorKind::NotUtf8`],
/// [`FileErrorKind::MissingValue`], [`FileErrorKind::NotANumber`] or
/// [`FileErrorKind::NonFinite`] (a NaN or infinite coordinate, in either encoding).
///
/// ```
/// let text = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
/// let d = krpa_mesh::stl::parse_stl(text, "t.stl")?;
/// assert_eq!((d.positions.len(), d.face_sizes.clone()), (3, vec![3]));
/// assert!(krpa_mesh::stl::parse_stl(b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n", "bad.stl").is_err());
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn parse_stl(bytes: &[u8], file: &str) -> Result<ObjData, MeshError> {
    let binary_count = (bytes.len() >= HEADER)
        .then(|| u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64);
    let is_binary_size = binary_count.is_some_and(|n| {
        (HEADER as u64).checked_add(n.saturating_mul(RECORD as u64)) == Some(bytes.len() as u64)
    });
    let starts_solid = {
        let t = bytes.trim_ascii_start();
        t.len() >= 5 && t[..5].eq_ignore_ascii_case(b"solid")
    };
    if is_binary_size {
        parse_binary(bytes, file)
    } else if starts_solid {
        parse_ascii(bytes, file)
    } else if let Some(n) = binary_count {
        let expected = (HEADER as u64).saturating_add(n.saturating_mul(RECORD as u64));
        let kind = if expected > bytes.len() as u64 {
            FileErrorKind::CountTooLarge {
                what: "STL triangles",
                count: n,
            }
        } else {
            FileErrorKind::BadHeader {
                reason: format!(
                    "binary STL with {n} triangles should be {expected} bytes, the file has {}",
                    bytes.len()
                ),
            }
        };
        Err(MeshError::file(file, 0, kind))
    } else {
        Err(MeshError::file(
            file,
            1,
            FileErrorKind::BadHeader {
                reason: "neither binary STL (shorter than 84 bytes) nor ASCII (no `solid`)"
                    .to_string(),
            },
        ))
    }
}

/// Reads an STL file. Errors as [`parse_stl`], plus [`MeshError::Io`].
///
/// # Errors
/// See [`parse_stl`].
pub fn read_stl(path: impl AsRef<Path>) -> Result<ObjData, MeshError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| MeshError::io(path, &e))?;
    parse_stl(&bytes, &path.display().to_string())
}

/// Welds corners into shared vertices by their exact coordinates.
struct Welder {
    index: HashMap<[u64; 3], u32>,
    d: ObjData,
}

impl Welder {
    fn new(triangles: usize) -> Self {
        Self {
            index: HashMap::with_capacity(triangles / 2 + 3),
            d: ObjData {
                face_sizes: Vec::with_capacity(triangles),
                face_vertices: Vec::with_capacity(3 * triangles),
                normals: Vec::with_capacity(triangles),
                face_normals: Some(Vec::with_capacity(3 * triangles)),
                ..ObjData::default()
            },
        }
    }

    fn vertex(&mut self, p: [f64; 3]) -> u32 {
        // +0.0 and -0.0 are the same point.
        let key = p.map(|x| (x + 0.0).to_bits());
        let next = self.d.positions.len() as u32;
        let i = *self.index.entry(key).or_insert(next);
        if i == next {
            self.d.positions.push(p);
        }
        i
    }

    fn triangle(&mut self, normal: [f64; 3], corners: [[f64; 3]; 3]) {
        let n = self.d.normals.len() as u32;
        self.d.normals.push(normal);
        self.d.face_sizes.push(3);
        for c in corners {
            let v = self.vertex(c);
            self.d.face_vertices.push(v);
        }
        if let Some(fnorm) = self.d.face_normals.as_mut() {
            fnorm.extend_from_slice(&[n, n, n]);
        }
    }

    fn finish(self, file: &str, line: usize) -> Result<ObjData, MeshError> {
        if self.d.face_sizes.is_empty() {
            return Err(MeshError::file(file, line, FileErrorKind::Empty));
        }
        Ok(self.d)
    }
}

fn parse_binary(bytes: &[u8], file: &str) -> Result<ObjData, MeshError> {
    let n = (bytes.len() - HEADER) / RECORD;
    let mut w = Welder::new(n);
    for (t, rec) in bytes[HEADER..].chunks_exact(RECORD).enumerate() {
        let mut f = [0.0f64; 12];
        for (k, x) in f.iter_mut().enumerate() {
            let b = [rec[4 * k], rec[4 * k + 1], rec[4 * k + 2], rec[4 * k + 3]];
            let v = f32::from_le_bytes(b);
            if !v.is_finite() {
                return Err(MeshError::file(
                    file,
                    0,
                    FileErrorKind::NonFinite {
                        token: format!("{v} (triangle {t}, value {k})"),
                    },
                ));
            }
            *x = f64::from(v);
        }
        w.triangle(
            [f[0], f[1], f[2]],
            [[f[3], f[4], f[5]], [f[6], f[7], f[8]], [f[9], f[10], f[11]]],
        );
    }
    w.finish(file, 0)
}

fn parse_ascii(bytes: &[u8], file: &str) -> Result<ObjData, MeshError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        MeshError::file(file, line, FileErrorKind::NotUtf8)
    })?;
    let mut toks = text
        .lines()
        .enumerate()
        .flat_map(|(i, l)| l.split_ascii_whitespace().map(move |t| (i + 1, t)));
    let err = |line, kind| MeshError::file(file, line, kind);
    let mut last = 1usize;
    let mut next = |what: &'static str, last: &mut usize| match toks.next() {
        Some((l, t)) => {
            *last = l;
            Ok((l, t))
        }
        None => Err(err(*last, FileErrorKind::MissingValue { what })),
    };
    // `solid` and an optional name (the rest of the first line).
    let (first_line, _) = next("solid", &mut last)?;
    let mut w = Welder::new(bytes.len() / 256);
    let number = |l: usize, t: &str| -> Result<f64, MeshError> {
        let x: f64 = t.parse().map_err(|_| {
            err(
                l,
                FileErrorKind::NotANumber {
                    token: t.to_string(),
                },
            )
        })?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(err(
                l,
                FileErrorKind::NonFinite {
                    token: t.to_string(),
                },
            ))
        }
    };
    let expect = |l: usize, t: &str, word: &'static str| {
        if t.eq_ignore_ascii_case(word) {
            Ok(())
        } else {
            Err(err(
                l,
                FileErrorKind::BadHeader {
                    reason: format!("expected `{word}`, found `{t}`"),
                },
            ))
        }
    };
    // Files cut after the last `endfacet` (no `endsolid`) are common; accept them.
    while let Ok((l, t)) = next("facet or endsolid", &mut last) {
        if l == first_line {
            continue; // the solid's name
        }
        if t.eq_ignore_ascii_case("endsolid") {
            break;
        }
        expect(l, t, "facet")?;
        let (l, t) = next("normal", &mut last)?;
        expect(l, t, "normal")?;
        let mut nrm = [0.0; 3];
        for x in &mut nrm {
            let (l, t) = next("facet normal coordinate", &mut last)?;
            *x = number(l, t)?;
        }
        let (l, t) = next("outer", &mut last)?;
        expect(l, t, "outer")?;
        let (l, t) = next("loop", &mut last)?;
        expect(l, t, "loop")?;
        let mut c = [[0.0; 3]; 3];
        for p in &mut c {
            let (l, t) = next("vertex", &mut last)?;
            expect(l, t, "vertex")?;
            for x in p.iter_mut() {
                let (l, t) = next("vertex coordinate", &mut last)?;
                *x = number(l, t)?;
            }
        }
        let (l, t) = next("endloop", &mut last)?;
        expect(l, t, "endloop")?;
        let (l, t) = next("endfacet", &mut last)?;
        expect(l, t, "endfacet")?;
        w.triangle(nrm, c);
    }
    w.finish(file, last)
}

/// The unit normal of triangle `a b c` (counter-clockwise), zero when it is degenerate.
fn unit_normal(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        n.map(|x| x / len)
    } else {
        [0.0; 3]
    }
}

/// Calls `f` with the three corner positions of every fan triangle of every face.
fn for_each_triangle(
    d: &ObjData,
    mut f: impl FnMut([[f64; 3]; 3]) -> Result<(), WriteError>,
) -> Result<(), WriteError> {
    let mut start = 0usize;
    let bad = |expected: usize| {
        WriteError::Mesh(MeshError::FaceSizeMismatch {
            expected,
            found: d.face_vertices.len(),
        })
    };
    for (face, &n) in d.face_sizes.iter().enumerate() {
        let pos = |c: usize| -> Result<[f64; 3], WriteError> {
            let v = *d.face_vertices.get(c).ok_or_else(|| bad(c + 1))?;
            d.positions.get(v as usize).copied().ok_or(WriteError::Mesh(
                MeshError::VertexOutOfRange {
                    face,
                    corner: c - start,
                    index: v,
                    vertex_count: d.positions.len(),
                },
            ))
        };
        let n = n as usize;
        let end = start.checked_add(n).ok_or_else(|| bad(usize::MAX))?;
        if end > d.face_vertices.len() {
            return Err(bad(end));
        }
        if n >= 3 {
            let a = pos(start)?;
            for k in start + 1..end - 1 {
                f([a, pos(k)?, pos(k + 1)?])?;
            }
        }
        start = end;
    }
    Ok(())
}

/// Number of triangles the fan cut of `d` makes.
fn triangle_count(d: &ObjData) -> u64 {
    d.face_sizes
        .iter()
        .map(|&n| u64::from(n.saturating_sub(2)))
        .sum()
}

fn write_stl_inner(w: impl Write, d: &ObjData, binary: bool) -> Result<(), WriteError> {
    let mut w = std::io::BufWriter::with_capacity(1 << 16, w);
    if binary {
        let count = triangle_count(d);
        let count = u32::try_from(count).map_err(|_| {
            WriteError::Mesh(MeshError::TooManyElements {
                what: "binary STL triangles (at most 2^32 - 1)",
                count: usize::try_from(count).unwrap_or(usize::MAX),
            })
        })?;
        let mut header = [b' '; 80];
        let title = b"binary STL written by krpa-mesh";
        header[..title.len()].copy_from_slice(title);
        w.write_all(&header)?;
        w.write_all(&count.to_le_bytes())?;
        let mut rec = [0u8; RECORD];
        for_each_triangle(d, |[a, b, c]| {
            let n = unit_normal(a, b, c);
            for (k, x) in n.iter().chain(&a).chain(&b).chain(&c).enumerate() {
                rec[4 * k..4 * k + 4].copy_from_slice(&(*x as f32).to_le_bytes());
            }
            w.write_all(&rec)?;
            Ok(())
        })?;
    } else {
        writeln!(w, "solid krpa")?;
        for_each_triangle(d, |[a, b, c]| {
            let n = unit_normal(a, b, c);
            writeln!(w, "  facet normal {} {} {}", n[0], n[1], n[2])?;
            writeln!(w, "    outer loop")?;
            for p in [a, b, c] {
                writeln!(w, "      vertex {} {} {}", p[0], p[1], p[2])?;
            }
            writeln!(w, "    endloop")?;
            writeln!(w, "  endfacet")?;
            Ok(())
        })?;
        writeln!(w, "endsolid krpa")?;
    }
    w.flush()?;
    Ok(())
}

/// Writes the faces of `d` as STL, binary or ASCII, cut into fans (see the
/// [module docs](self)).
///
/// # Errors
/// [`MeshError::Io`]; [`MeshError::FaceSizeMismatch`] or [`MeshError::VertexOutOfRange`]
/// for inconsistent face arrays; [`MeshError::TooManyElements`] for more than `2^32 - 1`
/// triangles in binary.
///
/// ```
/// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")?;
/// let mut text = Vec::new();
/// krpa_mesh::stl::write_stl(&mut text, &d, false)?;
/// assert!(String::from_utf8(text.clone()).unwrap().contains("facet normal 0 0 1"));
/// assert_eq!(krpa_mesh::stl::parse_stl(&text, "t.stl")?.positions, d.positions);
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_stl(w: impl Write, d: &ObjData, binary: bool) -> Result<(), MeshError> {
    write_stl_inner(w, d, binary).map_err(|e| match e {
        WriteError::Io(e) => MeshError::io(Path::new("<writer>"), &e),
        WriteError::Mesh(m) => m,
    })
}

/// Writes STL to `path` through a temporary sibling and a rename.
///
/// # Errors
/// As [`write_stl`].
pub fn write_stl_file(path: impl AsRef<Path>, d: &ObjData, binary: bool) -> Result<(), MeshError> {
    crate::io_util::write_atomically_inner(path.as_ref(), |w| write_stl_inner(w, d, binary))
}
