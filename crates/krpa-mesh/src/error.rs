//! The error type of krpa-mesh.

use std::fmt;

/// Why a line (or header, or byte range) of a mesh file could not be read.
///
/// Carried inside [`MeshError::File`] together with the file name and the 1-based line, or
/// inside [`MeshError::FileAtByte`] with the byte offset (binary PLY bodies).
#[derive(Clone, Debug, PartialEq)]
pub enum FileErrorKind {
    /// The file holds no vertices and no faces.
    Empty,
    /// The bytes are not valid UTF-8 text (for example binary garbage in an OBJ or OFF file).
    NotUtf8,
    /// A token that should be a number is not one.
    NotANumber {
        /// The offending token.
        token: String,
    },
    /// A coordinate or sharpness is NaN or infinite.
    NonFinite {
        /// The offending token.
        token: String,
    },
    /// A statement ended before all of its values were read.
    MissingValue {
        /// What was expected.
        what: &'static str,
    },
    /// OBJ indices are 1-based (or negative, relative); 0 is invalid.
    IndexZero,
    /// An index refers to an element that does not exist (at that point of the file).
    IndexOutOfRange {
        /// The index as written in the file.
        index: i64,
        /// How many elements of that kind exist.
        count: usize,
    },
    /// A face with fewer than three corners.
    FaceTooSmall {
        /// Number of corners.
        size: usize,
    },
    /// A malformed OpenSubdiv tag line (`t NAME NI/NF/NS ...`).
    BadTag {
        /// What is wrong.
        reason: String,
    },
    /// A malformed OFF or PLY header (or a PLY list that does not fit its header).
    BadHeader {
        /// What is wrong.
        reason: String,
    },
    /// A header announces more elements than the file could possibly hold.
    CountTooLarge {
        /// Which count.
        what: &'static str,
        /// The announced count.
        count: u64,
    },
    /// The file ended before all announced elements were read.
    Truncated {
        /// What was being read.
        what: &'static str,
    },
}

impl fmt::Display for FileErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => write!(f, "the file holds no vertices and no faces"),
            Self::NotUtf8 => write!(f, "not UTF-8 text"),
            Self::NotANumber { token } => write!(f, "`{token}` is not a number"),
            Self::NonFinite { token } => write!(f, "`{token}` is not a finite number"),
            Self::MissingValue { what } => write!(f, "missing {what}"),
            Self::IndexZero => write!(f, "index 0 (OBJ indices start at 1)"),
            Self::IndexOutOfRange { index, count } => {
                write!(f, "index {index} out of range (there are {count})")
            }
            Self::FaceTooSmall { size } => write!(f, "face with {size} corners (at least 3)"),
            Self::BadTag { reason } => write!(f, "bad tag: {reason}"),
            Self::BadHeader { reason } => write!(f, "bad header: {reason}"),
            Self::CountTooLarge { what, count } => {
                write!(f, "{what} count {count} is larger than the file can hold")
            }
            Self::Truncated { what } => write!(f, "file ends while reading {what}"),
        }
    }
}

/// Everything that can go wrong in krpa-mesh: reading files, building a mesh from a polygon
/// soup, editing it, or validating it. Every variant names the offending element.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// A file could not be parsed: file name (or `<string>`), 1-based line (0 when the
    /// problem is not tied to a line) and the reason.
    #[error("{file}:{line}: {kind}")]
    File {
        /// File name, or `<string>` for in-memory input.
        file: String,
        /// 1-based line number, 0 if not applicable.
        line: usize,
        /// What is wrong.
        kind: FileErrorKind,
    },
    /// A binary file could not be parsed: file name, byte offset of the value being read,
    /// and the reason.
    #[error("{file}: byte {offset}: {kind}")]
    FileAtByte {
        /// File name, or `<string>` for in-memory input.
        file: String,
        /// 0-based byte offset from the start of the file.
        offset: u64,
        /// What is wrong.
        kind: FileErrorKind,
    },
    /// An I/O error opening, reading or writing a file.
    #[error("{path}: {message}")]
    Io {
        /// The path involved.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The face sizes add up to a different number than the index list holds.
    #[error("face sizes add up to {expected} corners but {found} indices were given")]
    FaceSizeMismatch {
        /// Sum of the face sizes.
        expected: usize,
        /// Length of the index list.
        found: usize,
    },
    /// A face corner refers to a vertex that does not exist.
    #[error("face {face} corner {corner}: vertex {index} out of range (there are {vertex_count})")]
    VertexOutOfRange {
        /// Face index.
        face: usize,
        /// Corner within the face.
        corner: usize,
        /// The offending vertex index.
        index: u32,
        /// Number of vertices.
        vertex_count: usize,
    },
    /// A face with fewer than three vertices.
    #[error("face {face} has {size} vertices (at least 3 are needed)")]
    FaceTooSmall {
        /// Face index.
        face: usize,
        /// Its size.
        size: usize,
    },
    /// A face that visits the same vertex twice.
    #[error("face {face} uses vertex {vertex} more than once")]
    RepeatedVertex {
        /// Face index.
        face: usize,
        /// The repeated vertex.
        vertex: u32,
    },
    /// An edge shared by more than two faces.
    #[error("edge {v0}-{v1} is used by {face_count} faces (at most 2)")]
    NonManifoldEdge {
        /// One end.
        v0: u32,
        /// The other end.
        v1: u32,
        /// How many faces use it.
        face_count: usize,
    },
    /// Two faces traverse their shared edge in the same direction.
    #[error("faces {face0} and {face1} both traverse edge {v0}->{v1}: inconsistent orientation")]
    InconsistentOrientation {
        /// First face.
        face0: usize,
        /// Second face.
        face1: usize,
        /// Start of the edge, as traversed.
        v0: u32,
        /// End of the edge.
        v1: u32,
    },
    /// Several fans of faces touch at one vertex.
    #[error("vertex {vertex} joins {fans} separate fans of faces (non-manifold)")]
    NonManifoldVertex {
        /// The vertex.
        vertex: u32,
        /// Number of fans.
        fans: usize,
    },
    /// More elements than 32-bit ids can address.
    #[error("too many {what}: {count}")]
    TooManyElements {
        /// Element kind.
        what: &'static str,
        /// Count.
        count: usize,
    },
    /// A crease tag names two vertices that are not joined by an edge.
    #[error("crease tag on {v0}-{v1}, which is not an edge of the mesh")]
    TagEdgeNotFound {
        /// One end.
        v0: u32,
        /// Other end.
        v1: u32,
    },
    /// A tag names a vertex or face that does not exist.
    #[error("{what} tag refers to {index}, out of range (there are {count})")]
    TagOutOfRange {
        /// Tag kind (`crease`, `corner`, `hole`).
        what: &'static str,
        /// The index.
        index: u32,
        /// Number of elements.
        count: usize,
    },
    /// A sharpness that is negative, NaN or infinite.
    #[error("invalid sharpness {value} on {what} {index}")]
    InvalidSharpness {
        /// `edge` or `vertex`.
        what: &'static str,
        /// Element index.
        index: u32,
        /// The value.
        value: f64,
    },
    /// An id that does not name a live element of the mesh.
    #[error("{what} {index} does not exist or was deleted")]
    InvalidElement {
        /// Element kind.
        what: &'static str,
        /// The id.
        index: u32,
    },
    /// An Euler operation whose `can_*` check fails.
    #[error("{operation} rejected: {reason}")]
    OperationRejected {
        /// The operation.
        operation: &'static str,
        /// Why.
        reason: String,
    },
    /// An attribute with this name already exists.
    #[error("attribute `{name}` already exists")]
    AttributeExists {
        /// Its name.
        name: String,
    },
    /// A file is larger than the limit its reader was given (the memory budget).
    #[error("{path}: {size} bytes or more, over the limit of {limit} bytes")]
    TooLarge {
        /// The file.
        path: String,
        /// Its size (for a pipe: the bytes read when the limit was passed).
        size: u64,
        /// The limit.
        limit: u64,
    },
    /// An input that is not a regular file or a pipe (a directory, a device such as
    /// `/dev/zero`, a socket).
    #[error("{path}: {kind}")]
    NotAFile {
        /// The path.
        path: String,
        /// What it is.
        kind: &'static str,
    },
    /// Data that the format cannot represent, so that it would not read back (for example
    /// an OBJ tag string holding whitespace or `#`).
    #[error("cannot write {what}: {reason}")]
    Unwritable {
        /// What was being written.
        what: String,
        /// Why it cannot be.
        reason: String,
    },
    /// `validate()` found a broken invariant.
    #[error("invalid mesh: {0}")]
    Invariant(String),
}

impl MeshError {
    pub(crate) fn file(file: &str, line: usize, kind: FileErrorKind) -> Self {
        MeshError::File {
            file: file.to_string(),
            line,
            kind,
        }
    }

    pub(crate) fn io(path: &std::path::Path, e: &std::io::Error) -> Self {
        MeshError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        }
    }
}
