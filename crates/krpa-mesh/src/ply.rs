//! The PLY codec behind [`crate::formats`]'s PLY functions; its documentation (why it is
//! written by hand, the format, the mapping to [`ObjData`]) is there.

use std::io::{Read, Write};
use std::path::Path;

use crate::error::{FileErrorKind, MeshError};
use crate::io_util::{Chunking, Fmt, Precision, TextOut, open_limited};
use crate::obj::{ObjData, WriteError};

/// The encoding of a PLY body.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlyEncoding {
    /// `format ascii 1.0`: one element per line, numbers as text.
    Ascii,
    /// `format binary_little_endian 1.0`.
    BinaryLittleEndian,
    /// `format binary_big_endian 1.0`.
    BinaryBigEndian,
}

/// Meshes with more vertices plus faces than this are written as binary by
/// [`PlyEncoding::for_data`].
pub const PLY_ASCII_MAX_ELEMENTS: usize = 10_000;

impl PlyEncoding {
    /// The default for a mesh: ASCII for small meshes (readable in a text editor), binary
    /// little-endian beyond [`PLY_ASCII_MAX_ELEMENTS`] vertices plus faces (about a third of
    /// the size and ten times faster to read and write).
    ///
    /// ```
    /// use krpa_mesh::formats::PlyEncoding;
    /// let mut d = krpa_mesh::obj::ObjData::default();
    /// assert_eq!(PlyEncoding::for_data(&d), PlyEncoding::Ascii);
    /// d.positions = vec![[0.0; 3]; 20_000];
    /// assert_eq!(PlyEncoding::for_data(&d), PlyEncoding::BinaryLittleEndian);
    /// ```
    pub fn for_data(d: &ObjData) -> PlyEncoding {
        if d.positions.len() + d.face_sizes.len() > PLY_ASCII_MAX_ELEMENTS {
            PlyEncoding::BinaryLittleEndian
        } else {
            PlyEncoding::Ascii
        }
    }

    fn header_name(self) -> &'static str {
        match self {
            PlyEncoding::Ascii => "ascii",
            PlyEncoding::BinaryLittleEndian => "binary_little_endian",
            PlyEncoding::BinaryBigEndian => "binary_big_endian",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(s: &str) -> Option<Scalar> {
        Some(match s {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn is_float(self) -> bool {
        matches!(self, Scalar::F32 | Scalar::F64)
    }

    /// The largest value of an unsigned integer type (to scale colours), 1 for the rest.
    fn colour_scale(self) -> f64 {
        match self {
            Scalar::U8 => 255.0,
            Scalar::U16 => 65535.0,
            Scalar::U32 => 4_294_967_295.0,
            Scalar::I8 => 127.0,
            Scalar::I16 => 32767.0,
            Scalar::I32 => 2_147_483_647.0,
            Scalar::F32 | Scalar::F64 => 1.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Scalar(Scalar),
    List(Scalar, Scalar),
}

/// Where a vertex or face property goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Pos(usize),
    Normal(usize),
    Uv(usize),
    Colour(usize),
    Indices,
    Texcoord,
    Skip,
}

struct Prop {
    kind: Kind,
    slot: Slot,
}

struct Element {
    name: String,
    count: u64,
    props: Vec<Prop>,
    line: usize,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Body {
    Ascii,
    Binary { big: bool },
}

/// A buffered byte source that tracks the byte offset and (for text) the line.
struct Src<R> {
    r: R,
    buf: Vec<u8>,
    pos: usize,
    end: usize,
    /// Bytes of the input before `buf[0]`.
    base: u64,
    eof: bool,
    line: usize,
}

const BUF: usize = 1 << 18;

impl<R: Read> Src<R> {
    fn new(r: R) -> Self {
        Src {
            r,
            buf: vec![0; BUF],
            pos: 0,
            end: 0,
            base: 0,
            eof: false,
            line: 1,
        }
    }

    fn offset(&self) -> u64 {
        self.base + self.pos as u64
    }

    /// Makes at least `n` bytes available from `pos` if the input has them; returns
    /// whether it does.
    fn need(&mut self, n: usize) -> std::io::Result<bool> {
        while self.end - self.pos < n {
            if self.eof {
                return Ok(false);
            }
            if self.pos > 0 {
                self.buf.copy_within(self.pos..self.end, 0);
                self.base += self.pos as u64;
                self.end -= self.pos;
                self.pos = 0;
            }
            if self.buf.len() < n {
                self.buf.resize(n.next_power_of_two(), 0);
            }
            let k = match self.r.read(&mut self.buf[self.end..]) {
                Ok(k) => k,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            };
            if k == 0 {
                self.eof = true;
            }
            self.end += k;
        }
        Ok(true)
    }

    /// The next header line, without its `\n` (and `\r`), or `None` at the end of input.
    fn header_line(&mut self) -> std::io::Result<Option<String>> {
        let mut line = Vec::new();
        loop {
            if self.pos == self.end && !self.need(1)? {
                return Ok(if line.is_empty() {
                    None
                } else {
                    Some(String::from_utf8_lossy(&line).into_owned())
                });
            }
            let avail = &self.buf[self.pos..self.end];
            if let Some(i) = avail.iter().position(|&b| b == b'\n') {
                line.extend_from_slice(&avail[..i]);
                self.pos += i + 1;
                self.line += 1;
                if line.last() == Some(&b'\r') {
                    line.pop();
                }
                return Ok(Some(String::from_utf8_lossy(&line).into_owned()));
            }
            line.extend_from_slice(avail);
            self.pos = self.end;
            if line.len() > 1 << 16 {
                // No header line is that long; binary garbage.
                return Ok(Some(String::from_utf8_lossy(&line[..64]).into_owned()));
            }
        }
    }

    /// The next whitespace-separated token of an ASCII body (at most 64 bytes), with the
    /// line it is on; `None` at the end of input.
    fn token(&mut self, tok: &mut Vec<u8>) -> std::io::Result<bool> {
        tok.clear();
        loop {
            if self.pos == self.end && !self.need(1)? {
                return Ok(!tok.is_empty());
            }
            let b = self.buf[self.pos];
            if b.is_ascii_whitespace() {
                if !tok.is_empty() {
                    return Ok(true);
                }
                if b == b'\n' {
                    self.line += 1;
                }
                self.pos += 1;
            } else {
                if tok.len() < 64 {
                    tok.push(b);
                }
                self.pos += 1;
            }
        }
    }
}

/// The reader's state: where it is, for errors.
struct Reader<'a, R> {
    src: Src<R>,
    file: &'a str,
    body: Body,
    tok: Vec<u8>,
    /// Offset of the value being read (binary) for errors.
    at: u64,
}

impl<R: Read> Reader<'_, R> {
    fn err(&self, kind: FileErrorKind) -> MeshError {
        match self.body {
            Body::Ascii => MeshError::file(self.file, self.src.line, kind),
            Body::Binary { .. } => MeshError::FileAtByte {
                file: self.file.to_string(),
                offset: self.at,
                kind,
            },
        }
    }

    fn io(&self, e: &std::io::Error) -> MeshError {
        MeshError::io(Path::new(self.file), e)
    }

    /// The next value of type `s` as f64 (integers are exact: at most 32 bits).
    #[inline]
    fn value(&mut self, s: Scalar, what: &'static str) -> Result<f64, MeshError> {
        match self.body {
            Body::Ascii => {
                let mut tok = std::mem::take(&mut self.tok);
                let got = self.src.token(&mut tok).map_err(|e| self.io(&e))?;
                let r = if !got {
                    Err(self.err(FileErrorKind::Truncated { what }))
                } else {
                    let t = std::str::from_utf8(&tok).unwrap_or("?");
                    let x = if s.is_float() {
                        t.parse::<f64>().ok()
                    } else {
                        t.parse::<i64>().ok().map(|i| i as f64)
                    };
                    x.ok_or_else(|| {
                        self.err(FileErrorKind::NotANumber {
                            token: t.to_string(),
                        })
                    })
                };
                self.tok = tok;
                r
            }
            Body::Binary { big } => {
                self.at = self.src.offset();
                let n = s.size();
                if !self.src.need(n).map_err(|e| self.io(&e))? {
                    return Err(self.err(FileErrorKind::Truncated { what }));
                }
                let b = &self.src.buf[self.src.pos..self.src.pos + n];
                let x = decode(s, b, big);
                self.src.pos += n;
                Ok(x)
            }
        }
    }

    /// A list count or an index: a non-negative integer.
    fn count(&mut self, s: Scalar, what: &'static str) -> Result<u64, MeshError> {
        let x = self.value(s, what)?;
        if x < 0.0 || x.fract() != 0.0 {
            return Err(self.err(FileErrorKind::NotANumber {
                token: x.to_string(),
            }));
        }
        Ok(x as u64)
    }
}

#[inline]
fn decode(s: Scalar, b: &[u8], big: bool) -> f64 {
    macro_rules! get {
        ($t:ty, $n:expr) => {{
            let mut a = [0u8; $n];
            a.copy_from_slice(&b[..$n]);
            if big {
                <$t>::from_be_bytes(a)
            } else {
                <$t>::from_le_bytes(a)
            }
        }};
    }
    match s {
        Scalar::I8 => f64::from(b[0] as i8),
        Scalar::U8 => f64::from(b[0]),
        Scalar::I16 => f64::from(get!(i16, 2)),
        Scalar::U16 => f64::from(get!(u16, 2)),
        Scalar::I32 => f64::from(get!(i32, 4)),
        Scalar::U32 => f64::from(get!(u32, 4)),
        Scalar::F32 => f64::from(get!(f32, 4)),
        Scalar::F64 => get!(f64, 8),
    }
}

fn bad_header(file: &str, line: usize, reason: impl Into<String>) -> MeshError {
    MeshError::file(
        file,
        line,
        FileErrorKind::BadHeader {
            reason: reason.into(),
        },
    )
}

fn vertex_slot(name: &str) -> Slot {
    match name {
        "x" => Slot::Pos(0),
        "y" => Slot::Pos(1),
        "z" => Slot::Pos(2),
        "nx" => Slot::Normal(0),
        "ny" => Slot::Normal(1),
        "nz" => Slot::Normal(2),
        "u" | "s" | "texture_u" | "texture_s" => Slot::Uv(0),
        "v" | "t" | "texture_v" | "texture_t" => Slot::Uv(1),
        "red" | "diffuse_red" => Slot::Colour(0),
        "green" | "diffuse_green" => Slot::Colour(1),
        "blue" | "diffuse_blue" => Slot::Colour(2),
        "alpha" => Slot::Colour(3),
        _ => Slot::Skip,
    }
}

/// Parses the header; returns the body encoding and the elements.
fn read_header<R: Read>(src: &mut Src<R>, file: &str) -> Result<(Body, Vec<Element>), MeshError> {
    let io = |e: std::io::Error| MeshError::io(Path::new(file), &e);
    match src.header_line().map_err(io)? {
        None => return Err(MeshError::file(file, 0, FileErrorKind::Empty)),
        Some(l) if l.trim_end() == "ply" => {}
        Some(l) => {
            return Err(bad_header(
                file,
                1,
                format!(
                    "expected `ply`, found `{}`",
                    l.chars().take(40).collect::<String>()
                ),
            ));
        }
    }
    let mut body = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        let line_no = src.line;
        let Some(line) = src.header_line().map_err(io)? else {
            return Err(MeshError::file(
                file,
                line_no,
                FileErrorKind::Truncated {
                    what: "header (no end_header)",
                },
            ));
        };
        if src.offset() > 1 << 24 {
            return Err(bad_header(file, line_no, "header longer than 16 MiB"));
        }
        let mut t = line.split_ascii_whitespace();
        match t.next() {
            None | Some("comment") | Some("obj_info") => {}
            Some("format") => {
                let enc = t.next().unwrap_or("");
                let version = t.next().unwrap_or("");
                body = Some(match enc {
                    "ascii" => Body::Ascii,
                    "binary_little_endian" => Body::Binary { big: false },
                    "binary_big_endian" => Body::Binary { big: true },
                    other => {
                        return Err(bad_header(
                            file,
                            line_no,
                            format!("unknown format `{other}`"),
                        ));
                    }
                });
                if version != "1.0" {
                    return Err(bad_header(
                        file,
                        line_no,
                        format!("version `{version}` (1.0)"),
                    ));
                }
            }
            Some("element") => {
                let name = t.next().unwrap_or("").to_string();
                let count = t
                    .next()
                    .and_then(|c| c.parse::<u64>().ok())
                    .ok_or_else(|| {
                        bad_header(file, line_no, format!("element `{name}` without a count"))
                    })?;
                if elements.iter().any(|e| e.name == name) {
                    return Err(bad_header(file, line_no, format!("element `{name}` twice")));
                }
                elements.push(Element {
                    name,
                    count,
                    props: Vec::new(),
                    line: line_no,
                });
            }
            Some("property") => {
                let Some(el) = elements.last_mut() else {
                    return Err(bad_header(file, line_no, "property before any element"));
                };
                let ty = t.next().unwrap_or("");
                let scalar = |s: &str| {
                    Scalar::parse(s)
                        .ok_or_else(|| bad_header(file, line_no, format!("unknown type `{s}`")))
                };
                let (kind, name) = if ty == "list" {
                    let c = scalar(t.next().unwrap_or(""))?;
                    let i = scalar(t.next().unwrap_or(""))?;
                    if c.is_float() {
                        return Err(bad_header(file, line_no, "a list count must be an integer"));
                    }
                    (Kind::List(c, i), t.next().unwrap_or(""))
                } else {
                    (Kind::Scalar(scalar(ty)?), t.next().unwrap_or(""))
                };
                if name.is_empty() {
                    return Err(bad_header(file, line_no, "property without a name"));
                }
                let slot = match (el.name.as_str(), kind) {
                    ("vertex", Kind::Scalar(_)) => vertex_slot(name),
                    ("face", Kind::List(_, i))
                        if name == "vertex_indices" || name == "vertex_index" =>
                    {
                        if i.is_float() {
                            return Err(bad_header(file, line_no, "face indices must be integers"));
                        }
                        Slot::Indices
                    }
                    ("face", Kind::List(_, _)) if name == "texcoord" => Slot::Texcoord,
                    _ => Slot::Skip,
                };
                if slot != Slot::Skip && el.props.iter().any(|p| p.slot == slot) {
                    return Err(bad_header(
                        file,
                        line_no,
                        format!("property `{name}` twice"),
                    ));
                }
                el.props.push(Prop { kind, slot });
            }
            Some("end_header") => break,
            Some(other) => {
                return Err(bad_header(
                    file,
                    line_no,
                    format!(
                        "unknown header line `{}`",
                        other.chars().take(40).collect::<String>()
                    ),
                ));
            }
        }
    }
    let body = body.ok_or_else(|| bad_header(file, 2, "no `format` line"))?;
    Ok((body, elements))
}

/// Bytes of the soup per vertex and per face corner that reading allocates, for the memory
/// check: positions, texture coordinates, normals, colours; indices.
fn soup_bytes(nv: u64, vertex: &Element, nf: u64) -> u64 {
    let has = |f: fn(Slot) -> bool| vertex.props.iter().any(|p| f(p.slot));
    let mut per_v = 24u64;
    if has(|s| matches!(s, Slot::Uv(_))) {
        per_v += 16 + 4;
    }
    if has(|s| matches!(s, Slot::Normal(_))) {
        per_v += 24 + 4;
    }
    if has(|s| matches!(s, Slot::Colour(_))) {
        per_v += 16;
    }
    // At least three corners of 4 bytes and a size of 4 bytes per face.
    nv.saturating_mul(per_v)
        .saturating_add(nf.saturating_mul(16))
}

fn read_body<R: Read>(
    src: Src<R>,
    file: &str,
    size: Option<u64>,
    limit: u64,
) -> Result<ObjData, MeshError> {
    let mut src = src;
    let (body, elements) = read_header(&mut src, file)?;
    let mut rd = Reader {
        src,
        file,
        body,
        tok: Vec::with_capacity(64),
        at: 0,
    };
    // Counts against the file's size and the memory limit, before any allocation.
    let header_end = rd.src.offset();
    let remaining = size.map(|s| s.saturating_sub(header_end));
    let vertex = elements.iter().find(|e| e.name == "vertex");
    let nv = vertex.map_or(0, |e| e.count);
    let nf = elements
        .iter()
        .find(|e| e.name == "face")
        .map_or(0, |e| e.count);
    if let Some(v) = vertex {
        for k in 0..3 {
            if !v.props.iter().any(|p| p.slot == Slot::Pos(k)) {
                return Err(bad_header(file, v.line, "vertex needs scalar x, y, z"));
            }
        }
    }
    if let Some(f) = elements.iter().find(|e| e.name == "face")
        && !f.props.iter().any(|p| p.slot == Slot::Indices)
    {
        return Err(bad_header(file, f.line, "face needs a vertex_indices list"));
    }
    // Each element takes at least one byte: a count past the bytes left is absurd (a
    // truncated file within that bound reports where it ends, as `Truncated`).
    for el in &elements {
        if let Some(rem) = remaining
            && el.count > rem
        {
            let what = match el.name.as_str() {
                "vertex" => "vertex",
                "face" => "face",
                _ => "element",
            };
            return Err(MeshError::file(
                file,
                el.line,
                FileErrorKind::CountTooLarge {
                    what,
                    count: el.count,
                },
            ));
        }
    }
    let need = vertex.map_or(nf.saturating_mul(16), |v| soup_bytes(nv, v, nf));
    if need > limit {
        return Err(MeshError::TooLarge {
            path: file.to_string(),
            size: need,
            limit,
        });
    }
    if nv > u64::from(u32::MAX / 2) {
        return Err(MeshError::TooManyElements {
            what: "vertices",
            count: usize::try_from(nv).unwrap_or(usize::MAX),
        });
    }
    let nv_us = nv as usize;
    let mut d = ObjData::default();
    let mut uv_per_corner: Vec<[f64; 2]> = Vec::new();
    let mut faces_with_uv = 0usize;
    let mut used = need;
    for el in &elements {
        let is_vertex = el.name == "vertex";
        let is_face = el.name == "face";
        let has = |f: fn(Slot) -> bool| el.props.iter().any(|p| f(p.slot));
        let (want_n, want_uv, want_c) = if is_vertex {
            d.positions.reserve_exact(nv_us);
            let n = has(|s| matches!(s, Slot::Normal(_)));
            let u = has(|s| matches!(s, Slot::Uv(_)));
            let c = has(|s| matches!(s, Slot::Colour(_)));
            if n {
                d.normals.reserve_exact(nv_us);
            }
            if u {
                d.texcoords.reserve_exact(nv_us);
            }
            if c {
                d.vertex_colors.reserve_exact(nv_us);
            }
            (n, u, c)
        } else {
            (false, false, false)
        };
        if is_face {
            let nf_us = usize::try_from(nf).unwrap_or(usize::MAX);
            d.face_sizes.reserve_exact(nf_us);
            d.face_vertices.reserve(nf_us.saturating_mul(3));
        }
        for _ in 0..el.count {
            let mut p = [0.0f64; 3];
            let mut n = [0.0f64; 3];
            let mut uv = [0.0f64; 2];
            let mut c = [0.0f32, 0.0, 0.0, 1.0];
            let mut size = 0usize;
            for prop in &el.props {
                match prop.kind {
                    Kind::Scalar(s) => {
                        let what = if is_vertex { "vertices" } else { "elements" };
                        let x = rd.value(s, what)?;
                        match prop.slot {
                            Slot::Pos(k) | Slot::Normal(k) | Slot::Uv(k) => {
                                if !x.is_finite() {
                                    return Err(rd.err(FileErrorKind::NonFinite {
                                        token: x.to_string(),
                                    }));
                                }
                                match prop.slot {
                                    Slot::Pos(_) => p[k] = x,
                                    Slot::Normal(_) => n[k] = x,
                                    _ => uv[k] = x,
                                }
                            }
                            Slot::Colour(k) => {
                                let v = x / s.colour_scale();
                                if !v.is_finite() {
                                    return Err(rd.err(FileErrorKind::NonFinite {
                                        token: x.to_string(),
                                    }));
                                }
                                c[k] = v as f32;
                            }
                            _ => {}
                        }
                    }
                    Kind::List(cs, is) => {
                        let what = if is_face { "faces" } else { "elements" };
                        let count = rd.count(cs, what)?;
                        // A list cannot be longer than the rest of the file.
                        if let Some(left) = remaining
                            && count > (header_end + left).saturating_sub(rd.src.offset()) + 1
                        {
                            return Err(rd.err(FileErrorKind::CountTooLarge {
                                what: "list item",
                                count,
                            }));
                        }
                        match prop.slot {
                            Slot::Indices => {
                                if count < 3 {
                                    return Err(rd.err(FileErrorKind::FaceTooSmall {
                                        size: count as usize,
                                    }));
                                }
                                used = used.saturating_add(count.saturating_sub(3) * 4);
                                if used > limit {
                                    return Err(MeshError::TooLarge {
                                        path: file.to_string(),
                                        size: used,
                                        limit,
                                    });
                                }
                                if d.face_vertices.len() as u64 + count > u64::from(u32::MAX / 2) {
                                    return Err(MeshError::TooManyElements {
                                        what: "face corners",
                                        count: d.face_vertices.len() + count as usize,
                                    });
                                }
                                for _ in 0..count {
                                    let i = rd.value(is, "faces")?;
                                    if i < 0.0 || i.fract() != 0.0 || i >= nv as f64 {
                                        return Err(rd.err(FileErrorKind::IndexOutOfRange {
                                            index: i as i64,
                                            count: nv_us,
                                        }));
                                    }
                                    d.face_vertices.push(i as u32);
                                }
                                size = count as usize;
                            }
                            Slot::Texcoord => {
                                if count % 2 == 1 {
                                    return Err(rd.err(FileErrorKind::BadHeader {
                                        reason: format!(
                                            "a texcoord list of {count} values (2 per corner)"
                                        ),
                                    }));
                                }
                                used = used.saturating_add(count.saturating_mul(8));
                                if used > limit {
                                    return Err(MeshError::TooLarge {
                                        path: file.to_string(),
                                        size: used,
                                        limit,
                                    });
                                }
                                for _ in 0..count / 2 {
                                    let mut pair = [0.0; 2];
                                    for x in &mut pair {
                                        *x = rd.value(is, "faces")?;
                                        if !x.is_finite() {
                                            return Err(rd.err(FileErrorKind::NonFinite {
                                                token: x.to_string(),
                                            }));
                                        }
                                    }
                                    uv_per_corner.push(pair);
                                }
                                faces_with_uv += 1;
                            }
                            _ => {
                                for _ in 0..count {
                                    rd.value(is, "elements")?;
                                }
                            }
                        }
                    }
                }
            }
            if is_vertex {
                d.positions.push(p);
                if want_n {
                    d.normals.push(n);
                }
                if want_uv {
                    d.texcoords.push(uv);
                }
                if want_c {
                    d.vertex_colors.push(c);
                }
            } else if is_face {
                if faces_with_uv > 0 && uv_per_corner.len() != d.face_vertices.len() {
                    // Every face needs its list once one has it (MeshLab writes all).
                    return Err(rd.err(FileErrorKind::BadHeader {
                        reason: "a face's texcoord list does not hold 2 values per corner".into(),
                    }));
                }
                d.face_sizes.push(size as u32);
            }
        }
    }
    if d.positions.is_empty() && d.face_sizes.is_empty() {
        return Err(MeshError::file(file, 0, FileErrorKind::Empty));
    }
    if faces_with_uv > 0 {
        // Per-corner UVs win over per-vertex ones.
        d.texcoords = uv_per_corner;
        d.face_texcoords = Some((0..d.face_vertices.len() as u32).collect());
    } else if !d.texcoords.is_empty() && !d.face_sizes.is_empty() {
        d.face_texcoords = Some(d.face_vertices.clone());
    }
    if !d.normals.is_empty() && !d.face_sizes.is_empty() {
        d.face_normals = Some(d.face_vertices.clone());
    }
    Ok(d)
}

/// Parses PLY bytes (ASCII or binary, either byte order); `file` names the source in
/// errors.
///
/// # Errors
/// [`MeshError::File`] (header or ASCII line) or [`MeshError::FileAtByte`] (binary
/// offset) with [`FileErrorKind::Empty`], [`FileErrorKind::BadHeader`] (not PLY, unknown
/// format or type, `x y z` or the face index list missing, ...),
/// [`FileErrorKind::CountTooLarge`] (more elements or list items than the file can hold),
/// [`FileErrorKind::Truncated`], [`FileErrorKind::NotANumber`],
/// [`FileErrorKind::NonFinite`], [`FileErrorKind::IndexOutOfRange`],
/// [`FileErrorKind::FaceTooSmall`]; [`MeshError::TooManyElements`].
///
/// ```
/// let text = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n";
/// let d = krpa_mesh::formats::parse_ply(text, "t.ply")?;
/// assert_eq!(d.face_sizes, vec![3]);
/// assert_eq!(d.vertex_colors[1], [0.0, 1.0, 0.0, 1.0]);
/// let e = krpa_mesh::formats::parse_ply(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 q 0\n", "bad.ply").unwrap_err();
/// assert_eq!(e.to_string(), "bad.ply:8: `q` is not a number");
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn parse_ply(bytes: &[u8], file: &str) -> Result<ObjData, MeshError> {
    read_body(Src::new(bytes), file, Some(bytes.len() as u64), u64::MAX)
}

/// Reads PLY from any reader (a pipe, a socket) as it streams in, allocating at most
/// `memory_limit` bytes for the soup (checked from the header counts before reading, and as
/// faces arrive).
///
/// # Errors
/// As [`parse_ply`] (counts are not checked against a size, which a stream does not have),
/// plus [`MeshError::TooLarge`] past the memory limit and [`MeshError::Io`].
///
/// ```
/// let text: &[u8] = b"ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
/// let e = krpa_mesh::formats::read_ply_from(text, "pipe", 1 << 30).unwrap_err();
/// assert!(matches!(e, krpa_mesh::MeshError::TooLarge { .. }));
/// ```
pub fn read_ply_from(r: impl Read, file: &str, memory_limit: u64) -> Result<ObjData, MeshError> {
    read_body(Src::new(r), file, None, memory_limit)
}

/// Reads a PLY file, streaming (no copy of the file in memory).
///
/// # Errors
/// As [`parse_ply`], plus [`MeshError::Io`].
pub fn read_ply(path: impl AsRef<Path>) -> Result<ObjData, MeshError> {
    read_ply_limited(path, u64::MAX)
}

/// Reads a PLY file (or a pipe) whose soup takes at most `memory_limit` bytes; the file's
/// size is at most that too.
///
/// # Errors
/// As [`read_ply_from`], plus [`MeshError::NotAFile`] for devices and directories.
///
/// ```
/// let path = std::env::temp_dir().join("krpa_mesh_doc_read_ply_limited.ply");
/// std::fs::write(&path, b"ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
/// assert_eq!(krpa_mesh::formats::read_ply_limited(&path, 1 << 20)?.positions.len(), 3);
/// assert!(krpa_mesh::formats::read_ply_limited(&path, 50).is_err());
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn read_ply_limited(path: impl AsRef<Path>, memory_limit: u64) -> Result<ObjData, MeshError> {
    let path = path.as_ref();
    let (f, size) = open_limited(path, memory_limit)?;
    read_body(Src::new(f), &path.display().to_string(), size, memory_limit)
}

/// What the PLY writer cannot hold of `d` (for a note): tags, and normals that differ
/// between the corners of a vertex.
///
/// ```
/// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt corner 1/1/0 0 2\n")?;
/// assert_eq!(krpa_mesh::formats::ply_drops(&d), vec!["subdivision tags"]);
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn ply_drops(d: &ObjData) -> Vec<&'static str> {
    let mut out = Vec::new();
    if !d.tags.is_empty() {
        out.push("subdivision tags");
    }
    if d.face_normals.is_some() && per_vertex(d, d.face_normals.as_deref(), &d.normals).is_none() {
        out.push("normals that differ between the corners of a vertex");
    }
    out
}

/// The per-vertex values of a per-corner attribute when every corner of each vertex has the
/// same value (vertices used by no face get zeros).
fn per_vertex<const N: usize>(
    d: &ObjData,
    idx: Option<&[u32]>,
    values: &[[f64; N]],
) -> Option<Vec<[f64; N]>> {
    let idx = idx?;
    if idx.len() != d.face_vertices.len() {
        return None;
    }
    let mut out = vec![[0.0; N]; d.positions.len()];
    let mut set = vec![false; d.positions.len()];
    for (&v, &i) in d.face_vertices.iter().zip(idx) {
        let x = *values.get(i as usize)?;
        let (v, slot) = (v as usize, out.get_mut(v as usize)?);
        if set[v] {
            if slot.map(f64::to_bits) != x.map(f64::to_bits) {
                return None;
            }
        } else {
            *slot = x;
            set[v] = true;
        }
    }
    Some(out)
}

/// A sink of binary or ASCII values, over one chunk's buffer.
struct Out<'a> {
    t: &'a mut Fmt,
    enc: PlyEncoding,
    first: bool,
}

impl Out<'_> {
    #[inline]
    fn f64(&mut self, x: f64) {
        match self.enc {
            PlyEncoding::Ascii => {
                self.sep();
                self.t.float(x)
            }
            PlyEncoding::BinaryLittleEndian => self.t.bytes(&x.to_le_bytes()),
            PlyEncoding::BinaryBigEndian => self.t.bytes(&x.to_be_bytes()),
        }
    }
    #[inline]
    fn f32(&mut self, x: f32) {
        match self.enc {
            PlyEncoding::Ascii => {
                self.sep();
                self.t.float(f64::from(x))
            }
            PlyEncoding::BinaryLittleEndian => self.t.bytes(&x.to_le_bytes()),
            PlyEncoding::BinaryBigEndian => self.t.bytes(&x.to_be_bytes()),
        }
    }
    #[inline]
    fn u8(&mut self, x: u8) {
        match self.enc {
            PlyEncoding::Ascii => {
                self.sep();
                self.t.uint(u64::from(x))
            }
            _ => self.t.push(x),
        }
    }
    #[inline]
    fn u32(&mut self, x: u32) {
        match self.enc {
            PlyEncoding::Ascii => {
                self.sep();
                self.t.uint(u64::from(x))
            }
            PlyEncoding::BinaryLittleEndian => self.t.bytes(&x.to_le_bytes()),
            PlyEncoding::BinaryBigEndian => self.t.bytes(&x.to_be_bytes()),
        }
    }
    #[inline]
    fn count(&mut self, wide: bool, n: u32) {
        if wide { self.u32(n) } else { self.u8(n as u8) }
    }
    #[inline]
    fn sep(&mut self) {
        if self.first {
            self.first = false;
        } else {
            self.t.push(b' ')
        }
    }
    #[inline]
    fn end(&mut self) {
        self.first = true;
        if self.enc == PlyEncoding::Ascii {
            self.t.push(b'\n')
        }
    }
}

fn write_ply_inner(w: impl Write, d: &ObjData, enc: PlyEncoding) -> Result<(), WriteError> {
    write_ply_chunked(w, d, enc, Chunking::DEFAULT)
}

/// [`write_ply_inner`] with the element runs cut by `chunking` (the tests cut them small).
pub(crate) fn write_ply_chunked(
    w: impl Write,
    d: &ObjData,
    enc: PlyEncoding,
    chunking: Chunking,
) -> Result<(), WriteError> {
    let total: usize = d.face_sizes.iter().map(|&n| n as usize).sum();
    if total != d.face_vertices.len() {
        return Err(WriteError::Mesh(MeshError::FaceSizeMismatch {
            expected: total,
            found: d.face_vertices.len(),
        }));
    }
    let nv = d.positions.len();
    if let Some(&v) = d.face_vertices.iter().find(|&&v| v as usize >= nv) {
        return Err(WriteError::Mesh(MeshError::VertexOutOfRange {
            face: 0,
            corner: 0,
            index: v,
            vertex_count: nv,
        }));
    }
    let uv_v = per_vertex(d, d.face_texcoords.as_deref(), &d.texcoords);
    let uv_c: Option<&[u32]> = if uv_v.is_none() {
        d.face_texcoords
            .as_deref()
            .filter(|t| t.len() == total && t.iter().all(|&i| (i as usize) < d.texcoords.len()))
    } else {
        None
    };
    let n_v = per_vertex(d, d.face_normals.as_deref(), &d.normals);
    let colours = d.vertex_colors.len() == nv && nv > 0;
    let c8 = colours
        && d.vertex_colors.iter().flatten().all(|&c| {
            let q = (c * 255.0).round();
            (0.0..=255.0).contains(&q) && (f64::from(q) / 255.0) as f32 == c
        });
    let alpha = colours && d.vertex_colors.iter().any(|c| c[3] != 1.0);
    let max_face = d.face_sizes.iter().copied().max().unwrap_or(0);
    let wide = max_face > 255;
    let wide_uv = 2 * u64::from(max_face) > 255;
    let mut t = TextOut::with_chunking(w, Precision::Shortest, chunking);
    let mut h = String::new();
    h.push_str("ply\nformat ");
    h.push_str(enc.header_name());
    h.push_str(" 1.0\ncomment written by krpa-mesh\n");
    h.push_str(&format!("element vertex {nv}\n"));
    h.push_str("property double x\nproperty double y\nproperty double z\n");
    if n_v.is_some() {
        h.push_str("property double nx\nproperty double ny\nproperty double nz\n");
    }
    if uv_v.is_some() {
        h.push_str("property double s\nproperty double t\n");
    }
    if colours {
        let ty = if c8 { "uchar" } else { "float" };
        for c in ["red", "green", "blue"] {
            h.push_str(&format!("property {ty} {c}\n"));
        }
        if alpha {
            h.push_str(&format!("property {ty} alpha\n"));
        }
    }
    h.push_str(&format!("element face {}\n", d.face_sizes.len()));
    h.push_str(&format!(
        "property list {} {} vertex_indices\n",
        if wide { "uint" } else { "uchar" },
        if nv > i32::MAX as usize {
            "uint"
        } else {
            "int"
        }
    ));
    if uv_c.is_some() {
        h.push_str(&format!(
            "property list {} double texcoord\n",
            if wide_uv { "uint" } else { "uchar" }
        ));
    }
    h.push_str("end_header\n");
    t.bytes(h.as_bytes())?;
    // The elements go through `chunked` (in parallel with the `rayon` feature), ASCII and
    // binary alike.
    t.chunked(nv, |t, r| {
        let mut o = Out {
            t,
            enc,
            first: true,
        };
        for i in r {
            for &x in &d.positions[i] {
                o.f64(x);
            }
            if let Some(n) = &n_v {
                for &x in &n[i] {
                    o.f64(x);
                }
            }
            if let Some(uv) = &uv_v {
                for &x in &uv[i] {
                    o.f64(x);
                }
            }
            if colours {
                let c = d.vertex_colors[i];
                let k = if alpha { 4 } else { 3 };
                for &x in &c[..k] {
                    if c8 {
                        o.u8((x * 255.0).round() as u8);
                    } else {
                        o.f32(x);
                    }
                }
            }
            o.end();
        }
    })?;
    // The first corner of every `stride`-th face (see the OBJ writer).
    let stride = t.chunking().seq;
    let mut starts = Vec::with_capacity(d.face_sizes.len() / stride + 1);
    let mut at = 0usize;
    for (f, &n) in d.face_sizes.iter().enumerate() {
        if f % stride == 0 {
            starts.push(at);
        }
        at += n as usize;
    }
    t.chunked(d.face_sizes.len(), |t, r| {
        let base = r.start - r.start % stride;
        let mut at = starts[r.start / stride]
            + d.face_sizes[base..r.start]
                .iter()
                .map(|&n| n as usize)
                .sum::<usize>();
        let mut o = Out {
            t,
            enc,
            first: true,
        };
        for &n in &d.face_sizes[r] {
            let face = &d.face_vertices[at..at + n as usize];
            o.count(wide, n);
            for &v in face {
                o.u32(v);
            }
            if let Some(ft) = uv_c {
                o.count(wide_uv, 2 * n);
                for &i in &ft[at..at + n as usize] {
                    let uv = d.texcoords[i as usize];
                    o.f64(uv[0]);
                    o.f64(uv[1]);
                }
            }
            o.end();
            at += n as usize;
        }
    })?;
    t.finish()?;
    Ok(())
}

/// Writes `d` as PLY: positions (as doubles, exact), per-vertex normals and UVs when they
/// are per vertex, per-corner UVs as a `texcoord` list at seams, colours, and faces (see the
/// module docs), streaming through a 256 KiB buffer.
///
/// # Errors
/// [`MeshError::Io`] if writing fails, [`MeshError::FaceSizeMismatch`] for inconsistent face
/// arrays, [`MeshError::VertexOutOfRange`] for an index past the positions.
///
/// ```
/// use krpa_mesh::formats::{PlyEncoding, parse_ply, write_ply};
/// let d = krpa_mesh::obj::parse_obj("v 0.1 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.25\nf 1/1 2/1 3/1\n")?;
/// for enc in [PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian] {
///     let mut out = Vec::new();
///     write_ply(&mut out, &d, enc)?;
///     let back = parse_ply(&out, "x")?;
///     assert_eq!((back.positions.clone(), back.face_vertices.clone()), (d.positions.clone(), d.face_vertices.clone()));
///     assert_eq!(back.texcoords, vec![[0.5, 0.25]; 3]);
/// }
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_ply(w: impl Write, d: &ObjData, encoding: PlyEncoding) -> Result<(), MeshError> {
    write_ply_inner(w, d, encoding).map_err(|e| match e {
        WriteError::Io(e) => MeshError::io(Path::new("<writer>"), &e),
        WriteError::Mesh(m) => m,
    })
}

/// Writes PLY to `path` through a temporary sibling and a rename.
///
/// # Errors
/// As [`write_ply`].
///
/// ```
/// use krpa_mesh::formats::{PlyEncoding, read_ply, write_ply_file};
/// let d = krpa_mesh::obj::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")?;
/// let path = std::env::temp_dir().join("krpa_mesh_doc_write_ply_file.ply");
/// write_ply_file(&path, &d, PlyEncoding::BinaryLittleEndian)?;
/// assert!(read_ply(&path)?.same_content(&d));
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), krpa_mesh::MeshError>(())
/// ```
pub fn write_ply_file(
    path: impl AsRef<Path>,
    d: &ObjData,
    encoding: PlyEncoding,
) -> Result<(), MeshError> {
    crate::io_util::write_atomically_inner(path.as_ref(), |w| write_ply_inner(w, d, encoding))
}
