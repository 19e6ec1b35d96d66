//! Wavefront OBJ reading and writing, with OpenSubdiv's subdivision tag lines.
//!
//! Supported statements (Wavefront Technologies, *Advanced Visualizer* manual, appendix B1
//! "Object Files (.obj)"):
//!
//! * `v x y z [w]` positions (`w` ignored), `vt u [v [w]]` texture coordinates (`w`
//!   ignored), `vn x y z` normals;
//! * `f` polygons with corners `v`, `v/vt`, `v//vn` or `v/vt/vn`; indices are 1-based, or
//!   negative (relative: `-1` is the last element defined so far); an index must refer to an
//!   element defined earlier in the file;
//! * `#` comments, blank lines and `\` line continuation;
//! * `t NAME NI/NF/NS ...` tags: `crease`, `corner`, `hole`, `interpolateboundary`,
//!   `facevaryinginterpolateboundary`, `creasemethod`, `smoothtriangles` are interpreted into
//!   [`SubdivTags`]; any other tag is kept verbatim in [`SubdivTags::other`];
//! * `g NAME...`, `o NAME`, `usemtl NAME`, `s N|off` and `mtllib FILE...` are kept as
//!   per-face attributes in [`ObjData::attributes`] ([`FaceAttributes`]: the group, object,
//!   material and smoothing group in force at each face, and the material libraries);
//!   the writer puts each statement back before the first face and wherever its value
//!   changes, in face order;
//! * any other statement is ignored, with one note per kind in [`ObjData::notes`].
//!
//! The reader is the stable entry point for polygon soups: [`read_obj`] and [`parse_obj`]
//! return an [`ObjData`] that needs no half-edge mesh. Writing streams the text through a
//! buffer (no whole-file string) and prints every `f64` with the shortest round-trip
//! formatting (at most 17 significant digits, by the `zmij` crate; integers by `itoa`), so
//! positions read back bit for bit; [`Precision::F32`] prints the shortest decimal of the
//! nearest `f32` instead (at most 9 digits).
//!
//! ```
//! let data = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt corner 1/1/0 0 2.5\n")?;
//! assert_eq!(data.face_sizes, vec![3]);
//! assert_eq!(data.face_vertices, vec![0, 1, 2]);
//! assert_eq!(data.tags.corners, vec![(0, 2.5)]);
//! # Ok::<(), krpa_mesh::MeshError>(())
//! ```

use std::borrow::Cow;
use std::collections::HashMap;
use std::io::Write;
use std::path::Path;

use crate::error::{FileErrorKind, MeshError};
use crate::io_util::{Chunking, Fmt, Precision, TextOut};
use crate::tags::{
    CreaseMethod, EdgeCrease, InterpolateBoundary, RawTag, SubdivTags, TriangleSubdivision,
};

/// A polygon soup read from an OBJ file.
///
/// Faces are stored flat: face `i` has `face_sizes[i]` corners, and its vertex indices
/// (0-based) follow those of face `i - 1` in `face_vertices`. Texture-coordinate and normal
/// indices per corner are present only when every corner of every face has one.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ObjData {
    /// Vertex positions (`v`).
    pub positions: Vec<[f64; 3]>,
    /// Texture coordinates (`vt`, `u v`; a missing `v` reads as 0).
    pub texcoords: Vec<[f64; 2]>,
    /// Normals (`vn`).
    pub normals: Vec<[f64; 3]>,
    /// Per-vertex RGBA colours in [0, 1], one per position or none (PLY `red green blue
    /// [alpha]`; OBJ holds none).
    pub vertex_colors: Vec<[f32; 4]>,
    /// Number of corners of each face.
    pub face_sizes: Vec<u32>,
    /// 0-based position index of each face corner.
    pub face_vertices: Vec<u32>,
    /// 0-based texture-coordinate index of each face corner, if all corners have one.
    pub face_texcoords: Option<Vec<u32>>,
    /// 0-based normal index of each face corner, if all corners have one.
    pub face_normals: Option<Vec<u32>>,
    /// Subdivision tags.
    pub tags: SubdivTags,
    /// Groups, objects, materials and smoothing groups per face (OBJ's `g`, `o`, `usemtl`,
    /// `s`) and the material libraries (`mtllib`).
    pub attributes: FaceAttributes,
    /// What was ignored while reading (one note per kind of statement).
    pub notes: Vec<String>,
}

/// The per-face attributes of OBJ's grouping statements (Wavefront OBJ specification,
/// appendix B1, "Grouping" and "Display/render attributes"): for each kind, the distinct
/// names faces use, in order of first use, and, per face, the index of the name in force at
/// that face (`None` before the first statement of the kind, or after one without a name).
///
/// A per-face vector is empty when the file has no statement of its kind, else it holds
/// one entry per face. A `g` statement's names (OBJ allows several) are kept as one name,
/// joined by single spaces; `s off` and `s 0` are smoothing group 0.
///
/// ```
/// let d = krpa_mesh::obj::parse_obj(
///     "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\ng top\nusemtl red\nf 1 2 3\nusemtl blue\nf 1 3 2\n",
/// )?;
/// let a = &d.attributes;
/// assert_eq!(a.material_libraries, ["a.mtl"]);
/// assert_eq!(a.materials, ["red", "blue"]);
/// assert_eq!(a.face_materials, [Some(0), Some(1)]);
/// assert_eq!(a.face_groups, [Some(0), Some(0)]);
/// assert!(a.face_objects.is_empty() && a.face_smoothing.is_empty());
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FaceAttributes {
    /// Group names (`g`).
    pub groups: Vec<String>,
    /// Object names (`o`).
    pub objects: Vec<String>,
    /// Material names (`usemtl`).
    pub materials: Vec<String>,
    /// Material library file names (`mtllib`), in file order.
    pub material_libraries: Vec<String>,
    /// Index into [`groups`](Self::groups) per face (empty: no `g` statement).
    pub face_groups: Vec<Option<u32>>,
    /// Index into [`objects`](Self::objects) per face (empty: no `o` statement).
    pub face_objects: Vec<Option<u32>>,
    /// Index into [`materials`](Self::materials) per face (empty: no `usemtl` statement).
    pub face_materials: Vec<Option<u32>>,
    /// Smoothing group per face, 0 for off and for faces before the first `s` statement
    /// (empty: no `s` statement).
    pub face_smoothing: Vec<u32>,
}

impl FaceAttributes {
    /// Whether there is nothing to write: no per-face values and no material library.
    ///
    /// ```
    /// assert!(krpa_mesh::obj::FaceAttributes::default().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.material_libraries.is_empty()
            && self.face_groups.is_empty()
            && self.face_objects.is_empty()
            && self.face_materials.is_empty()
            && self.face_smoothing.is_empty()
    }

    /// The same attributes with only the names some face uses, numbered in order of first
    /// use (the form the reader returns, so that reading back what the writer wrote gives
    /// `self.compacted()`).
    ///
    /// ```
    /// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\n")?;
    /// let c = d.attributes.for_faces(&[1])?.compacted();
    /// assert_eq!((&c.materials[..], &c.face_materials[..]), (&["b".to_string()][..], &[Some(0)][..]));
    /// # Ok::<(), krpa_mesh::MeshError>(())
    /// ```
    pub fn compacted(&self) -> FaceAttributes {
        fn compact(names: &[String], per_face: &[Option<u32>]) -> (Vec<String>, Vec<Option<u32>>) {
            let mut new_index = vec![None; names.len()];
            let mut kept = Vec::new();
            let faces = per_face
                .iter()
                .map(|x| {
                    x.and_then(|i| {
                        let slot = new_index.get_mut(i as usize)?;
                        Some(*slot.get_or_insert_with(|| {
                            kept.push(names[i as usize].clone());
                            kept.len() as u32 - 1
                        }))
                    })
                })
                .collect();
            (kept, faces)
        }
        let (groups, face_groups) = compact(&self.groups, &self.face_groups);
        let (objects, face_objects) = compact(&self.objects, &self.face_objects);
        let (materials, face_materials) = compact(&self.materials, &self.face_materials);
        FaceAttributes {
            groups,
            objects,
            materials,
            material_libraries: self.material_libraries.clone(),
            face_groups,
            face_objects,
            face_materials,
            face_smoothing: self.face_smoothing.clone(),
        }
    }

    /// The attributes of faces that each take those of a source face: new face `i` gets the
    /// values of face `sources[i]` (names and libraries kept). This carries a base mesh's
    /// groups and materials to the faces of a refined mesh through its base-face map
    /// (krpa-subdiv's `Refiner::base_faces`), or to any derived mesh.
    ///
    /// # Errors
    /// [`MeshError::InvalidElement`] (`what` = "source face") for a source index past the
    /// per-face vectors.
    ///
    /// ```
    /// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\n")?;
    /// let child = d.attributes.for_faces(&[1, 1, 0])?;
    /// assert_eq!(child.face_materials, [Some(1), Some(1), Some(0)]);
    /// assert_eq!(child.materials, ["a", "b"]);
    /// assert!(d.attributes.for_faces(&[2]).is_err());
    /// # Ok::<(), krpa_mesh::MeshError>(())
    /// ```
    pub fn for_faces(&self, sources: &[u32]) -> Result<FaceAttributes, MeshError> {
        fn pick<T: Copy>(v: &[T], sources: &[u32]) -> Result<Vec<T>, MeshError> {
            if v.is_empty() {
                return Ok(Vec::new());
            }
            sources
                .iter()
                .map(|&s| {
                    v.get(s as usize).copied().ok_or(MeshError::InvalidElement {
                        what: "source face",
                        index: s,
                    })
                })
                .collect()
        }
        Ok(FaceAttributes {
            groups: self.groups.clone(),
            objects: self.objects.clone(),
            materials: self.materials.clone(),
            material_libraries: self.material_libraries.clone(),
            face_groups: pick(&self.face_groups, sources)?,
            face_objects: pick(&self.face_objects, sources)?,
            face_materials: pick(&self.face_materials, sources)?,
            face_smoothing: pick(&self.face_smoothing, sources)?,
        })
    }
}

/// The names of one kind of grouping statement while reading.
#[derive(Default)]
struct NameTrack {
    seen: bool,
    current: Option<u32>,
    index: HashMap<String, u32>,
    names: Vec<String>,
    per_face: Vec<Option<u32>>,
}

impl NameTrack {
    /// A statement naming `name` (`None`: a statement without a name) before face
    /// `faces`.
    fn set(&mut self, name: Option<String>, faces: usize) {
        if !self.seen {
            self.seen = true;
            self.per_face = vec![None; faces];
        }
        self.current = name.map(|n| match self.index.get(&n) {
            Some(&i) => i,
            None => {
                let i = self.names.len() as u32;
                self.index.insert(n.clone(), i);
                self.names.push(n);
                i
            }
        });
    }
    fn face(&mut self) {
        if self.seen {
            self.per_face.push(self.current);
        }
    }
}

impl ObjData {
    /// Number of faces.
    ///
    /// ```
    /// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")?;
    /// assert_eq!(d.num_faces(), 1);
    /// # Ok::<(), krpa_mesh::MeshError>(())
    /// ```
    pub fn num_faces(&self) -> usize {
        self.face_sizes.len()
    }

    /// Equality of everything but the notes.
    ///
    /// ```
    /// let a = krpa_mesh::obj::parse_obj("v 0 0 0\nl 1 1\n")?;
    /// let b = krpa_mesh::obj::parse_obj("v 0 0 0\n")?;
    /// assert!(a.same_content(&b) && a != b);
    /// # Ok::<(), krpa_mesh::MeshError>(())
    /// ```
    pub fn same_content(&self, other: &ObjData) -> bool {
        self.positions == other.positions
            && self.texcoords == other.texcoords
            && self.normals == other.normals
            && self.vertex_colors == other.vertex_colors
            && self.face_sizes == other.face_sizes
            && self.face_vertices == other.face_vertices
            && self.face_texcoords == other.face_texcoords
            && self.face_normals == other.face_normals
            && self.tags == other.tags
            && self.attributes == other.attributes
    }
}

/// Reads an OBJ file.
///
/// # Errors
/// [`MeshError::Io`] if the file cannot be read, [`MeshError::File`] (with file name, line
/// and reason) if it is not a valid OBJ file; see [`parse_obj_named`].
pub fn read_obj(path: impl AsRef<Path>) -> Result<ObjData, MeshError> {
    read_obj_limited(path, u64::MAX)
}

/// Reads an OBJ file (or a pipe) of at most `max_bytes` bytes; see
/// [`read_file_limited`](crate::read_file_limited). The soup read from OBJ text takes at most
/// about three bytes per byte of text, so a memory budget `B` allows `B / 4` bytes of file.
///
/// # Errors
/// As [`read_obj`], plus [`MeshError::TooLarge`] and [`MeshError::NotAFile`].
///
/// ```
/// let e = krpa_mesh::obj::read_obj_limited("/dev/zero", 1 << 20).unwrap_err();
/// assert!(matches!(e, krpa_mesh::MeshError::NotAFile { .. }));
/// ```
pub fn read_obj_limited(path: impl AsRef<Path>, max_bytes: u64) -> Result<ObjData, MeshError> {
    let path = path.as_ref();
    let bytes = crate::io_util::read_file_limited(path, max_bytes)?;
    parse_obj_bytes(&bytes, &path.display().to_string())
}

/// Parses OBJ text held in memory; errors name the file `<string>`.
///
/// # Errors
/// As [`parse_obj_named`].
pub fn parse_obj(text: &str) -> Result<ObjData, MeshError> {
    parse_obj_named(text, "<string>")
}

/// Parses OBJ bytes, checking that they are UTF-8 first.
///
/// # Errors
/// [`FileErrorKind::NotUtf8`] (with the line of the first bad byte), then as
/// [`parse_obj_named`].
///
/// ```
/// use krpa_mesh::{MeshError, FileErrorKind};
/// let e = krpa_mesh::obj::parse_obj_bytes(b"v 0 0 0\n\xff\xfe", "x.obj").unwrap_err();
/// assert!(matches!(e, MeshError::File { line: 2, kind: FileErrorKind::NotUtf8, .. }));
/// ```
pub fn parse_obj_bytes(bytes: &[u8], file: &str) -> Result<ObjData, MeshError> {
    match std::str::from_utf8(bytes) {
        Ok(text) => parse_obj_named(text, file),
        Err(e) => {
            let line = 1 + bytes[..e.valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            Err(MeshError::file(file, line, FileErrorKind::NotUtf8))
        }
    }
}

/// Logical lines: `(1-based line number of the first physical line, text)`, joining lines
/// that end in `\`.
struct Lines<'a> {
    rest: &'a str,
    line: usize,
}

impl<'a> Iterator for Lines<'a> {
    type Item = (usize, Cow<'a, str>);
    fn next(&mut self) -> Option<Self::Item> {
        if self.rest.is_empty() {
            return None;
        }
        let start_line = self.line + 1;
        let mut joined: Option<String> = None;
        loop {
            let (raw, rest) = match self.rest.find('\n') {
                Some(i) => (&self.rest[..i], &self.rest[i + 1..]),
                None => (self.rest, ""),
            };
            self.rest = rest;
            self.line += 1;
            let raw = raw.strip_suffix('\r').unwrap_or(raw);
            if let Some(head) = raw.strip_suffix('\\') {
                joined.get_or_insert_with(String::new).push_str(head);
                joined.get_or_insert_with(String::new).push(' ');
                if self.rest.is_empty() {
                    return joined.map(|j| (start_line, Cow::Owned(j)));
                }
                continue;
            }
            return Some(match joined {
                Some(mut j) => {
                    j.push_str(raw);
                    (start_line, Cow::Owned(j))
                }
                None => (start_line, Cow::Borrowed(raw)),
            });
        }
    }
}

struct Ctx<'a> {
    file: &'a str,
    line: usize,
}

impl Ctx<'_> {
    fn err(&self, kind: FileErrorKind) -> MeshError {
        MeshError::file(self.file, self.line, kind)
    }

    fn float(&self, tok: Option<&str>, what: &'static str) -> Result<f64, MeshError> {
        let tok = tok.ok_or_else(|| self.err(FileErrorKind::MissingValue { what }))?;
        let x: f64 = tok.parse().map_err(|_| {
            self.err(FileErrorKind::NotANumber {
                token: tok.to_string(),
            })
        })?;
        if !x.is_finite() {
            return Err(self.err(FileErrorKind::NonFinite {
                token: tok.to_string(),
            }));
        }
        Ok(x)
    }

    fn int(&self, tok: &str) -> Result<i64, MeshError> {
        tok.parse().map_err(|_| {
            self.err(FileErrorKind::NotANumber {
                token: tok.to_string(),
            })
        })
    }

    /// Resolves a 1-based or negative OBJ index against `count` elements.
    fn index(&self, tok: &str, count: usize) -> Result<u32, MeshError> {
        let i = self.int(tok)?;
        let resolved = if i > 0 {
            i - 1
        } else if i < 0 {
            count as i64 + i
        } else {
            return Err(self.err(FileErrorKind::IndexZero));
        };
        if resolved < 0 || resolved >= count as i64 || resolved > u32::MAX as i64 {
            return Err(self.err(FileErrorKind::IndexOutOfRange { index: i, count }));
        }
        Ok(resolved as u32)
    }

    fn bad_tag(&self, reason: impl Into<String>) -> MeshError {
        self.err(FileErrorKind::BadTag {
            reason: reason.into(),
        })
    }
}

#[derive(Default)]
struct Notes {
    kinds: Vec<(String, usize, usize)>,
}

impl Notes {
    fn add(&mut self, kind: &str, line: usize) {
        if let Some(k) = self.kinds.iter_mut().find(|k| k.0 == kind) {
            k.2 += 1;
        } else {
            self.kinds.push((kind.to_string(), line, 1));
        }
    }
    fn finish(self) -> Vec<String> {
        self.kinds
            .into_iter()
            .map(|(k, line, n)| format!("ignored {n} `{k}` statement(s), first at line {line}"))
            .collect()
    }
}

/// The note [`parse_obj_named`] leaves in [`ObjData::notes`] when some face corners have a
/// texture index and others do not (the indices are dropped; the note gives the line where
/// the corners first disagree).
///
/// ```
/// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3\n")?;
/// assert!(d.face_texcoords.is_none());
/// assert!(d.notes[0].contains(krpa_mesh::obj::PARTIAL_TEXCOORDS) && d.notes[0].ends_with("line 5"));
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub const PARTIAL_TEXCOORDS: &str = "texture index on only some corners, dropped";

/// Parses OBJ text; `file` names the source in errors.
///
/// # Errors
/// [`MeshError::File`] with the 1-based line and one of: [`FileErrorKind::NotANumber`],
/// [`FileErrorKind::NonFinite`] (NaN or infinite coordinates or sharpness),
/// [`FileErrorKind::MissingValue`] (too few coordinates), [`FileErrorKind::IndexZero`],
/// [`FileErrorKind::IndexOutOfRange`], [`FileErrorKind::FaceTooSmall`] (fewer than 3
/// corners), [`FileErrorKind::BadTag`], and [`FileErrorKind::Empty`] (line 0) when the text
/// holds neither vertices nor faces.
///
/// ```
/// use krpa_mesh::{MeshError, FileErrorKind};
/// let e = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nf 1 2 0\n").unwrap_err();
/// assert!(matches!(e, MeshError::File { line: 3, kind: FileErrorKind::IndexZero, .. }));
/// ```
pub fn parse_obj_named(text: &str, file: &str) -> Result<ObjData, MeshError> {
    let mut d = ObjData::default();
    let mut notes = Notes::default();
    let mut ctx = Ctx { file, line: 0 };
    let mut fvt: Vec<u32> = Vec::new();
    let mut fvn: Vec<u32> = Vec::new();
    let mut all_vt = true;
    let mut all_vn = true;
    // The first lines with a corner with and without a texture index.
    let mut vt_lines: [Option<usize>; 2] = [None, None];
    let mut corners = 0usize;
    let (mut groups, mut objects, mut materials) = (
        NameTrack::default(),
        NameTrack::default(),
        NameTrack::default(),
    );
    let mut smoothing: Option<(u32, Vec<u32>)> = None;
    for (line_no, line) in (Lines {
        rest: text,
        line: 0,
    }) {
        ctx.line = line_no;
        let line: &str = &line;
        let body = match line.find('#') {
            Some(i) => &line[..i],
            None => line,
        };
        let mut toks = body.split_ascii_whitespace();
        let Some(kw) = toks.next() else { continue };
        match kw {
            "v" => {
                let x = ctx.float(toks.next(), "x coordinate")?;
                let y = ctx.float(toks.next(), "y coordinate")?;
                let z = ctx.float(toks.next(), "z coordinate")?;
                d.positions.push([x, y, z]);
            }
            "vt" => {
                let u = ctx.float(toks.next(), "u coordinate")?;
                let v = match toks.next() {
                    Some(t) => ctx.float(Some(t), "v coordinate")?,
                    None => 0.0,
                };
                d.texcoords.push([u, v]);
            }
            "vn" => {
                let x = ctx.float(toks.next(), "normal x")?;
                let y = ctx.float(toks.next(), "normal y")?;
                let z = ctx.float(toks.next(), "normal z")?;
                d.normals.push([x, y, z]);
            }
            "f" => {
                let mut n = 0usize;
                for tok in toks {
                    let mut parts = tok.split('/');
                    let vtok = parts.next().unwrap_or("");
                    let v = ctx.index(vtok, d.positions.len())?;
                    d.face_vertices.push(v);
                    match parts.next() {
                        Some(t) if !t.is_empty() => {
                            fvt.push(ctx.index(t, d.texcoords.len())?);
                            vt_lines[0].get_or_insert(line_no);
                        }
                        _ => {
                            all_vt = false;
                            vt_lines[1].get_or_insert(line_no);
                        }
                    }
                    match parts.next() {
                        Some(t) if !t.is_empty() => {
                            fvn.push(ctx.index(t, d.normals.len())?);
                        }
                        _ => all_vn = false,
                    }
                    n += 1;
                }
                if n < 3 {
                    return Err(ctx.err(FileErrorKind::FaceTooSmall { size: n }));
                }
                corners += n;
                groups.face();
                objects.face();
                materials.face();
                if let Some((s, v)) = &mut smoothing {
                    v.push(*s);
                }
                if corners > u32::MAX as usize {
                    return Err(MeshError::TooManyElements {
                        what: "face corners",
                        count: corners,
                    });
                }
                d.face_sizes.push(n as u32);
            }
            "t" => parse_tag(&ctx, toks, &mut d.tags)?,
            "g" | "o" | "usemtl" => {
                let name = toks.collect::<Vec<_>>().join(" ");
                let name = (!name.is_empty()).then_some(name);
                let track = match kw {
                    "g" => &mut groups,
                    "o" => &mut objects,
                    _ => &mut materials,
                };
                track.set(name, d.face_sizes.len());
            }
            "mtllib" => d
                .attributes
                .material_libraries
                .extend(toks.map(str::to_string)),
            "s" => {
                let tok = toks.next().ok_or_else(|| {
                    ctx.err(FileErrorKind::MissingValue {
                        what: "smoothing group",
                    })
                })?;
                let group = if tok == "off" {
                    0
                } else {
                    tok.parse::<u32>().map_err(|_| {
                        ctx.err(FileErrorKind::NotANumber {
                            token: tok.to_string(),
                        })
                    })?
                };
                let faces = d.face_sizes.len();
                smoothing.get_or_insert_with(|| (0, vec![0; faces])).0 = group;
            }
            other => notes.add(other, line_no),
        }
    }
    if d.positions.is_empty() && d.face_sizes.is_empty() {
        return Err(MeshError::file(file, 0, FileErrorKind::Empty));
    }
    if all_vt && !d.face_sizes.is_empty() {
        d.face_texcoords = Some(fvt);
    } else if !fvt.is_empty() {
        // The line where the corners first disagree: the later of the first corner with a
        // texture index and the first without.
        let line = vt_lines[0].max(vt_lines[1]).unwrap_or(0);
        notes
            .kinds
            .push((PARTIAL_TEXCOORDS.into(), line, fvt.len()));
    }
    if all_vn && !d.face_sizes.is_empty() {
        d.face_normals = Some(fvn);
    } else if !fvn.is_empty() {
        notes.kinds.push((
            "normal index on only some corners, dropped".into(),
            0,
            fvn.len(),
        ));
    }
    d.notes = notes.finish();
    let a = &mut d.attributes;
    (a.groups, a.face_groups) = (groups.names, groups.per_face);
    (a.objects, a.face_objects) = (objects.names, objects.per_face);
    (a.materials, a.face_materials) = (materials.names, materials.per_face);
    a.face_smoothing = smoothing.map(|s| s.1).unwrap_or_default();
    // Names that no face uses (a `g default` before the first group, say) are dropped.
    d.attributes = d.attributes.compacted();
    Ok(d)
}

fn sharpness(ctx: &Ctx<'_>, s: f64) -> Result<f64, MeshError> {
    if s < 0.0 {
        return Err(ctx.bad_tag(format!("negative sharpness {s}")));
    }
    Ok(s)
}

/// The sharpness of the `k`-th element of a tag: the single value when `floats` holds one,
/// else `floats[k]`.
fn nth_sharpness(ctx: &Ctx<'_>, floats: &[f64], k: usize) -> Result<f64, MeshError> {
    sharpness(
        ctx,
        if floats.len() == 1 {
            floats[0]
        } else {
            floats[k]
        },
    )
}

fn vertex_arg(ctx: &Ctx<'_>, i: i64) -> Result<u32, MeshError> {
    u32::try_from(i).map_err(|_| ctx.bad_tag(format!("index {i} is not a valid 0-based index")))
}

fn parse_tag<'t>(
    ctx: &Ctx<'_>,
    mut toks: impl Iterator<Item = &'t str>,
    tags: &mut SubdivTags,
) -> Result<(), MeshError> {
    let name = toks.next().ok_or_else(|| ctx.bad_tag("missing tag name"))?;
    let counts = toks
        .next()
        .ok_or_else(|| ctx.bad_tag(format!("`{name}` has no NI/NF/NS counts")))?;
    let mut cs = counts.split('/');
    let mut count = || -> Result<usize, MeshError> {
        let c = cs
            .next()
            .ok_or_else(|| ctx.bad_tag(format!("counts `{counts}` are not NI/NF/NS")))?;
        c.parse::<usize>()
            .map_err(|_| ctx.bad_tag(format!("counts `{counts}` are not NI/NF/NS")))
    };
    let (ni, nf, ns) = (count()?, count()?, count()?);
    let mut ints = Vec::with_capacity(ni.min(1 << 16));
    for _ in 0..ni {
        let t = toks.next().ok_or_else(|| {
            ctx.err(FileErrorKind::MissingValue {
                what: "tag integer",
            })
        })?;
        ints.push(ctx.int(t)?);
    }
    let mut floats = Vec::with_capacity(nf.min(1 << 16));
    for _ in 0..nf {
        floats.push(ctx.float(toks.next(), "tag float")?);
    }
    let mut strings = Vec::with_capacity(ns.min(1 << 16));
    for _ in 0..ns {
        let t = toks
            .next()
            .ok_or_else(|| ctx.err(FileErrorKind::MissingValue { what: "tag string" }))?;
        strings.push(t.to_string());
    }
    if let Some(extra) = toks.next() {
        return Err(ctx.bad_tag(format!("`{name}` has an extra argument `{extra}`")));
    }
    match name {
        "crease" => {
            if ints.len() < 2 {
                return Err(ctx.bad_tag("crease needs at least 2 vertices"));
            }
            let pairs = ints.len() - 1;
            if floats.len() != 1 && floats.len() != pairs {
                return Err(ctx.bad_tag(format!(
                    "crease chain of {pairs} edges needs 1 or {pairs} sharpness values, got {}",
                    floats.len()
                )));
            }
            for k in 0..pairs {
                let s = nth_sharpness(ctx, &floats, k)?;
                tags.creases.push(EdgeCrease {
                    v0: vertex_arg(ctx, ints[k])?,
                    v1: vertex_arg(ctx, ints[k + 1])?,
                    sharpness: s,
                });
            }
        }
        "corner" => {
            if ints.is_empty() || (floats.len() != 1 && floats.len() != ints.len()) {
                return Err(ctx.bad_tag(format!(
                    "corner needs vertices and 1 or {} sharpness values",
                    ints.len()
                )));
            }
            for (k, &v) in ints.iter().enumerate() {
                let s = nth_sharpness(ctx, &floats, k)?;
                tags.corners.push((vertex_arg(ctx, v)?, s));
            }
        }
        "hole" => {
            for &f in &ints {
                tags.holes.push(vertex_arg(ctx, f)?);
            }
        }
        "interpolateboundary" => {
            let [k] = ints[..] else {
                return Err(ctx.bad_tag("interpolateboundary needs exactly 1 integer"));
            };
            tags.interpolate_boundary = Some(
                InterpolateBoundary::from_code(k)
                    .ok_or_else(|| ctx.bad_tag(format!("interpolateboundary {k} (0, 1 or 2)")))?,
            );
        }
        "facevaryinginterpolateboundary" => {
            let [k] = ints[..] else {
                return Err(ctx.bad_tag("facevaryinginterpolateboundary needs exactly 1 integer"));
            };
            if !(0..=5).contains(&k) {
                return Err(ctx.bad_tag(format!("facevaryinginterpolateboundary {k} (0 to 5)")));
            }
            tags.face_varying_interpolate_boundary = Some(k as u32);
        }
        "creasemethod" => {
            let [s] = &strings[..] else {
                return Err(ctx.bad_tag("creasemethod needs exactly 1 string"));
            };
            tags.crease_method = Some(
                CreaseMethod::from_name(s)
                    .ok_or_else(|| ctx.bad_tag(format!("creasemethod `{s}`")))?,
            );
        }
        "smoothtriangles" => {
            let [s] = &strings[..] else {
                return Err(ctx.bad_tag("smoothtriangles needs exactly 1 string"));
            };
            tags.smooth_triangles = Some(
                TriangleSubdivision::from_name(s)
                    .ok_or_else(|| ctx.bad_tag(format!("smoothtriangles `{s}`")))?,
            );
        }
        _ => tags.other.push(RawTag {
            name: name.to_string(),
            ints,
            floats,
            strings,
        }),
    }
    Ok(())
}

/// Writes `data` as OBJ text: `v`, `vt`, `vn`, `f` (with `v/vt/vn` forms as present) and
/// the tag lines, in that order. Floats use the shortest round-trip formatting
/// ([`Precision::Shortest`]), so [`parse_obj`] of the output gives back the same numbers
/// bit for bit; see [`write_obj_with`] for the other choice.
///
/// # Errors
/// [`MeshError::Io`] if the writer fails, [`MeshError::FaceSizeMismatch`] if the face
/// arrays disagree, [`MeshError::Unwritable`] for a tag name or string that OBJ cannot hold
/// (empty, or with whitespace or `#`).
///
/// ```
/// let d = krpa_mesh::obj::parse_obj("v 0.1 0.2 0.30000000000000004\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")?;
/// let mut out = Vec::new();
/// krpa_mesh::obj::write_obj(&mut out, &d)?;
/// assert!(std::str::from_utf8(&out).unwrap().starts_with("v 0.1 0.2 0.30000000000000004\nv 1 0 0\n"));
/// let back = krpa_mesh::obj::parse_obj(std::str::from_utf8(&out).unwrap())?;
/// assert!(back.same_content(&d));
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_obj(w: impl Write, data: &ObjData) -> Result<(), MeshError> {
    write_obj_with(w, data, Precision::Shortest)
}

/// Writes `data` as OBJ text (as [`write_obj`]) with the float formatting `precision`.
///
/// # Errors
/// As [`write_obj`].
///
/// ```
/// use krpa_mesh::Precision;
/// let d = krpa_mesh::obj::parse_obj("v 0.1 0.2 0.3\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")?;
/// let (mut a, mut b) = (Vec::new(), Vec::new());
/// krpa_mesh::obj::write_obj_with(&mut a, &d, Precision::Shortest)?;
/// krpa_mesh::obj::write_obj_with(&mut b, &d, Precision::F32)?;
/// // 0.1 is not an f32: the f32 choice prints the f32 nearest to it, shortest.
/// assert_eq!(a, b);
/// let d = krpa_mesh::obj::parse_obj("v 0.123456789012 0 0\n")?;
/// let mut c = Vec::new();
/// krpa_mesh::obj::write_obj_with(&mut c, &d, Precision::F32)?;
/// assert_eq!(c, b"v 0.12345679 0 0\n");
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_obj_with(
    w: impl Write,
    data: &ObjData,
    precision: Precision,
) -> Result<(), MeshError> {
    let path = Path::new("<writer>");
    write_obj_inner(w, data, precision).map_err(|e| match e {
        WriteError::Io(e) => MeshError::io(path, &e),
        WriteError::Mesh(m) => m,
    })
}

pub(crate) enum WriteError {
    Io(std::io::Error),
    Mesh(MeshError),
}

impl From<std::io::Error> for WriteError {
    fn from(e: std::io::Error) -> Self {
        WriteError::Io(e)
    }
}

/// A tag name or string must be one non-empty token without `#`, or it reads back
/// differently.
fn check_token(tag: &str, what: &str, t: &str) -> Result<(), WriteError> {
    let reason = if t.is_empty() {
        "it is empty"
    } else if t.contains(|c: char| c.is_ascii_whitespace()) {
        "it holds whitespace"
    } else if t.contains('#') {
        "it holds `#`, which starts an OBJ comment"
    } else {
        return Ok(());
    };
    Err(WriteError::Mesh(MeshError::Unwritable {
        what: format!("OBJ tag `{tag}` {what} `{t}`"),
        reason: reason.to_string(),
    }))
}

/// The per-face vectors of `a` are empty or one per face, their indices name a name, and
/// every name reads back as itself (one line, no `#`, no final `\`; library names one token).
fn check_attributes(a: &FaceAttributes, faces: usize) -> Result<(), WriteError> {
    let bad = |what: String, reason: String| {
        Err(WriteError::Mesh(MeshError::Unwritable { what, reason }))
    };
    for (what, per_face, names) in [
        ("group", &a.face_groups, &a.groups),
        ("object", &a.face_objects, &a.objects),
        ("material", &a.face_materials, &a.materials),
    ] {
        if !per_face.is_empty() && per_face.len() != faces {
            return bad(
                format!("OBJ {what}s"),
                format!("{} per-face values for {faces} faces", per_face.len()),
            );
        }
        if let Some(i) = per_face
            .iter()
            .flatten()
            .find(|&&i| i as usize >= names.len())
        {
            return bad(
                format!("OBJ {what} {i}"),
                format!("there are {} {what} names", names.len()),
            );
        }
        for n in names {
            let reason = if n.trim().is_empty() {
                "it is blank"
            } else if n.contains(['\n', '\r']) {
                "it holds a line break"
            } else if n.contains('#') {
                "it holds `#`, which starts an OBJ comment"
            } else if n.ends_with('\\') {
                "it ends in `\\`, which continues the line"
            } else if n.trim() != n || n.contains("  ") {
                "it has leading, trailing or repeated whitespace, which reads back as one space"
            } else {
                continue;
            };
            return bad(format!("OBJ {what} name `{n}`"), reason.to_string());
        }
    }
    if !a.face_smoothing.is_empty() && a.face_smoothing.len() != faces {
        return bad(
            "OBJ smoothing groups".to_string(),
            format!(
                "{} per-face values for {faces} faces",
                a.face_smoothing.len()
            ),
        );
    }
    if let Some(m) = a
        .material_libraries
        .iter()
        .find(|m| m.is_empty() || m.contains(|c: char| c.is_ascii_whitespace() || c == '#'))
    {
        return bad(
            format!("OBJ material library `{m}`"),
            "it must be one non-empty token without `#`".to_string(),
        );
    }
    Ok(())
}

/// The lines of face `f` (its corners `corners`): the grouping statements whose value
/// changes at `f` (all of them at the first face), then the `f` line.
fn face_line(o: &mut Fmt, d: &ObjData, f: usize, corners: std::ops::Range<usize>) {
    let a = &d.attributes;
    // A grouping statement before the first face and where its value changes.
    fn changed(v: &[Option<u32>], f: usize) -> Option<&Option<u32>> {
        v.get(f).filter(|x| f == 0 || v.get(f - 1) != Some(x))
    }
    for (kw, per_face, names) in [
        (&b"o"[..], &a.face_objects, &a.objects),
        (b"g", &a.face_groups, &a.groups),
        (b"usemtl", &a.face_materials, &a.materials),
    ] {
        if let Some(x) = changed(per_face, f) {
            o.bytes(kw);
            if let Some(i) = x {
                o.push(b' ');
                o.bytes(names[*i as usize].as_bytes());
            }
            o.push(b'\n');
        }
    }
    if let Some(&g) = a.face_smoothing.get(f)
        && (f == 0 || a.face_smoothing[f - 1] != g)
    {
        o.bytes(b"s ");
        if g == 0 {
            o.bytes(b"off");
        } else {
            o.uint(u64::from(g));
        }
        o.push(b'\n');
    }
    o.push(b'f');
    for k in corners {
        o.push(b' ');
        o.uint(u64::from(d.face_vertices[k]) + 1);
        match (&d.face_texcoords, &d.face_normals) {
            (None, None) => {}
            (Some(t), None) => {
                o.push(b'/');
                o.uint(u64::from(t[k]) + 1);
            }
            (None, Some(nn)) => {
                o.push(b'/');
                o.push(b'/');
                o.uint(u64::from(nn[k]) + 1);
            }
            (Some(t), Some(nn)) => {
                o.push(b'/');
                o.uint(u64::from(t[k]) + 1);
                o.push(b'/');
                o.uint(u64::from(nn[k]) + 1);
            }
        }
    }
    o.push(b'\n');
}

fn write_obj_inner(w: impl Write, d: &ObjData, precision: Precision) -> Result<(), WriteError> {
    write_obj_chunked(w, d, precision, Chunking::DEFAULT)
}

/// [`write_obj_inner`] with the line runs cut by `chunking` (the tests cut them small).
pub(crate) fn write_obj_chunked(
    w: impl Write,
    d: &ObjData,
    precision: Precision,
    chunking: Chunking,
) -> Result<(), WriteError> {
    let total: usize = d.face_sizes.iter().map(|&n| n as usize).sum();
    let check = |len: usize| {
        if len != total {
            Err(WriteError::Mesh(MeshError::FaceSizeMismatch {
                expected: total,
                found: len,
            }))
        } else {
            Ok(())
        }
    };
    check(d.face_vertices.len())?;
    if let Some(t) = &d.face_texcoords {
        check(t.len())?;
    }
    if let Some(t) = &d.face_normals {
        check(t.len())?;
    }
    for r in &d.tags.other {
        check_token(&r.name, "name", &r.name)?;
        for s in &r.strings {
            check_token(&r.name, "string", s)?;
        }
    }
    let a = &d.attributes;
    check_attributes(a, d.face_sizes.len())?;
    let mut o = TextOut::with_chunking(w, precision, chunking);
    // Bytes go to the buffer without a check; it is handed to the writer at each line end
    // (a line as long as a face of a million corners just grows the buffer).
    if !a.material_libraries.is_empty() {
        o.bytes(b"mtllib")?;
        for m in &a.material_libraries {
            o.push(b' ');
            o.bytes(m.as_bytes())?;
        }
        o.newline()?;
    }
    // The long runs of lines go through `chunked` (in parallel with the `rayon` feature).
    o.chunked(d.positions.len(), |t, r| {
        for p in &d.positions[r] {
            t.push(b'v');
            t.floats(p);
            t.push(b'\n');
        }
    })?;
    o.chunked(d.texcoords.len(), |t, r| {
        for p in &d.texcoords[r] {
            t.bytes(b"vt");
            t.floats(p);
            t.push(b'\n');
        }
    })?;
    o.chunked(d.normals.len(), |t, r| {
        for p in &d.normals[r] {
            t.bytes(b"vn");
            t.floats(p);
            t.push(b'\n');
        }
    })?;
    // The first corner of every `stride`-th face, so that a chunk finds its first corner
    // without summing the sizes before it.
    let stride = o.chunking().seq;
    let mut starts = Vec::with_capacity(d.face_sizes.len() / stride + 1);
    let mut c = 0usize;
    for (f, &n) in d.face_sizes.iter().enumerate() {
        if f % stride == 0 {
            starts.push(c);
        }
        c += n as usize;
    }
    o.chunked(d.face_sizes.len(), |t, r| {
        let base = r.start - r.start % stride;
        let mut c = starts[r.start / stride]
            + d.face_sizes[base..r.start]
                .iter()
                .map(|&n| n as usize)
                .sum::<usize>();
        for f in r {
            let n = d.face_sizes[f] as usize;
            face_line(t, d, f, c..c + n);
            c += n;
        }
    })?;
    let t = &d.tags;
    if let Some(ib) = t.interpolate_boundary {
        o.bytes(b"t interpolateboundary 1/0/0 ")?;
        o.int(ib.code())?;
        o.newline()?;
    }
    if let Some(k) = t.face_varying_interpolate_boundary {
        o.bytes(b"t facevaryinginterpolateboundary 1/0/0 ")?;
        o.uint(u64::from(k))?;
        o.newline()?;
    }
    if let Some(m) = t.crease_method {
        o.bytes(b"t creasemethod 0/0/1 ")?;
        o.bytes(m.name().as_bytes())?;
        o.newline()?;
    }
    if let Some(s) = t.smooth_triangles {
        o.bytes(b"t smoothtriangles 0/0/1 ")?;
        o.bytes(s.name().as_bytes())?;
        o.newline()?;
    }
    // Tag values are always shortest: they are subdivision parameters, not coordinates.
    for c in &t.creases {
        o.bytes(b"t crease 2/1/0 ")?;
        o.uint(u64::from(c.v0))?;
        o.bytes(b" ")?;
        o.uint(u64::from(c.v1))?;
        o.bytes(b" ")?;
        o.float_shortest(c.sharpness)?;
        o.newline()?;
    }
    for &(v, s) in &t.corners {
        o.bytes(b"t corner 1/1/0 ")?;
        o.uint(u64::from(v))?;
        o.bytes(b" ")?;
        o.float_shortest(s)?;
        o.newline()?;
    }
    if !t.holes.is_empty() {
        o.bytes(b"t hole ")?;
        o.uint(t.holes.len() as u64)?;
        o.bytes(b"/0/0")?;
        for &h in &t.holes {
            o.bytes(b" ")?;
            o.uint(u64::from(h))?;
        }
        o.newline()?;
    }
    for r in &t.other {
        o.bytes(b"t ")?;
        o.bytes(r.name.as_bytes())?;
        o.bytes(b" ")?;
        o.uint(r.ints.len() as u64)?;
        o.bytes(b"/")?;
        o.uint(r.floats.len() as u64)?;
        o.bytes(b"/")?;
        o.uint(r.strings.len() as u64)?;
        for &i in &r.ints {
            o.bytes(b" ")?;
            o.int(i)?;
        }
        for &x in &r.floats {
            o.bytes(b" ")?;
            o.float_shortest(x)?;
        }
        for s in &r.strings {
            o.bytes(b" ")?;
            o.bytes(s.as_bytes())?;
        }
        // A line ending in `\` continues on the next one: end it with an empty comment.
        if r.strings.last().is_some_and(|s| s.ends_with('\\')) {
            o.bytes(b" #")?;
        }
        o.newline()?;
    }
    o.finish()?;
    Ok(())
}

/// Writes `data` to `path` through a temporary sibling file that is renamed into place, so a
/// failed write never leaves a truncated file behind.
///
/// # Errors
/// [`MeshError::Io`] naming the path; as [`write_obj`] otherwise.
///
/// ```
/// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")?;
/// let path = std::env::temp_dir().join("krpa_mesh_doc_write_obj_file.obj");
/// krpa_mesh::obj::write_obj_file(&path, &d)?;
/// assert!(krpa_mesh::obj::read_obj(&path)?.same_content(&d));
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_obj_file(path: impl AsRef<Path>, data: &ObjData) -> Result<(), MeshError> {
    write_obj_file_with(path, data, Precision::Shortest)
}

/// Writes `data` to `path` as [`write_obj_file`] does, with the float formatting
/// `precision`; the text streams through a 256 KiB buffer into the temporary file.
///
/// # Errors
/// As [`write_obj_file`].
///
/// ```
/// let d = krpa_mesh::obj::parse_obj("v 0.5 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")?;
/// let path = std::env::temp_dir().join("krpa_mesh_doc_write_obj_file_with.obj");
/// krpa_mesh::obj::write_obj_file_with(&path, &d, krpa_mesh::Precision::F32)?;
/// assert!(krpa_mesh::obj::read_obj(&path)?.same_content(&d));
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_obj_file_with(
    path: impl AsRef<Path>,
    data: &ObjData,
    precision: Precision,
) -> Result<(), MeshError> {
    crate::io_util::write_atomically_inner(path.as_ref(), |w| write_obj_inner(w, data, precision))
}

// Names before issue 17's one verb per capability (ARCHITECTURE.md, Conventions):
// forwarding aliases, hidden and deprecated, kept for one release.
impl ObjData {
    /// Deprecated alias of [`num_faces`](Self::num_faces).
    #[deprecated(since = "0.2.0", note = "use `num_faces`")]
    #[doc(hidden)]
    #[inline]
    pub fn face_count(&self) -> usize {
        self.num_faces()
    }
}
