//! Errors of topology validation, refinement and interpolation.

/// Everything that can go wrong in krpa-subdiv; each variant names the offending element.
///
/// ```
/// use krpa_subdiv::{Refiner, SubdivError, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 7]);
/// let e = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap_err();
/// assert_eq!(e, SubdivError::VertexOutOfRange { face: 0, corner: 2, vertex: 7, num_vertices: 3 });
/// assert!(e.to_string().contains("face 0"));
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SubdivError {
    /// `face_vertices.len()` differs from the sum of `face_sizes`.
    #[error("face sizes sum to {expected} corners but {found} face-vertex indices were given")]
    IndexCountMismatch {
        /// Sum of the face sizes.
        expected: usize,
        /// Length of the face-vertex slice.
        found: usize,
    },
    /// A face with fewer than three vertices.
    #[error("face {face} has {size} vertices (at least 3 are needed)")]
    DegenerateFace {
        /// The face.
        face: usize,
        /// Its size.
        size: usize,
    },
    /// A face-vertex index at or above the vertex count.
    #[error("face {face}, corner {corner}: vertex {vertex} is out of range (0..{num_vertices})")]
    VertexOutOfRange {
        /// The face.
        face: usize,
        /// The corner within the face.
        corner: usize,
        /// The index given.
        vertex: u32,
        /// The number of vertices.
        num_vertices: usize,
    },
    /// A face with more than [`MAX_FACE_SIZE`](crate::MAX_FACE_SIZE) vertices (OpenSubdiv's
    /// `Vtr::VALENCE_LIMIT`; corners within a face are 16-bit indices).
    #[error("face {face} has {size} vertices, more than the limit of {max}")]
    FaceTooLarge {
        /// The face.
        face: usize,
        /// Its size.
        size: usize,
        /// The limit, [`MAX_FACE_SIZE`](crate::MAX_FACE_SIZE).
        max: usize,
    },
    /// A triangle-only scheme (Loop, sqrt(3), butterfly) was given another polygon.
    #[error("face {face} has {size} vertices but the {scheme} scheme needs triangles")]
    NotTriangle {
        /// The scheme ("Loop", "sqrt3", "butterfly").
        scheme: &'static str,
        /// The face.
        face: usize,
        /// Its size.
        size: usize,
    },
    /// Crease and sharpness slices of different lengths, or corner slices.
    #[error("{what}: {indices} elements but {values} sharpness values")]
    TagLengthMismatch {
        /// Which tag ("creases" or "corners").
        what: &'static str,
        /// Number of tagged elements.
        indices: usize,
        /// Number of sharpness values.
        values: usize,
    },
    /// A NaN sharpness value.
    #[error("{what} {index}: sharpness is NaN")]
    NanSharpness {
        /// "crease" or "corner".
        what: &'static str,
        /// Index of the tag.
        index: usize,
    },
    /// A negative sharpness value. OpenSubdiv treats it as smooth; krpa takes it for a
    /// mistake in the input. (`+inf` and every value from 10 up are accepted: infinitely
    /// sharp, as OpenSubdiv's `Sdc::Crease::IsInfinite`.)
    #[error("{what} {index}: sharpness {sharpness} is negative")]
    NegativeSharpness {
        /// "crease" or "corner".
        what: &'static str,
        /// Index of the tag.
        index: usize,
        /// The value given.
        sharpness: f32,
    },
    /// A primvar value (a position, a UV, ...) that is NaN or infinite: subdivision would
    /// spread it over every vertex it touches.
    #[error("level {level}, vertex {vertex}: the value is NaN or infinite")]
    NonFinite {
        /// The level the values belong to (0: the base mesh).
        level: usize,
        /// The vertex.
        vertex: usize,
    },
    /// A hole on a face out of range.
    #[error("hole {hole}: face {face} is out of range (0..{num_faces})")]
    HoleOutOfRange {
        /// Index of the hole tag.
        hole: usize,
        /// The face given.
        face: u32,
        /// The number of faces.
        num_faces: usize,
    },
    /// The refined topology would exceed the memory budget.
    #[error("refining to level {level} needs about {estimated} bytes, over the budget of {budget}")]
    MemoryBudget {
        /// The level that would be created.
        level: usize,
        /// Estimated bytes of that level.
        estimated: usize,
        /// The budget.
        budget: usize,
    },
    /// More components than 32-bit indices can address.
    #[error("level {level} would have more than 2^32 - 1 {what}")]
    TooLarge {
        /// The level.
        level: usize,
        /// "vertices", "edges", "faces" or "corners".
        what: &'static str,
    },
    /// A primvar buffer of the wrong length.
    #[error("{what}: expected {expected} values, found {found}")]
    BufferLength {
        /// Which buffer.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Actual length.
        found: usize,
    },
    /// A face-varying channel whose value-index count differs from the face-vertex count.
    #[error("face-varying channel has {found} value indices for {expected} face-vertices")]
    FVarIndexCount {
        /// The level's face-vertex count.
        expected: usize,
        /// The channel's index count.
        found: usize,
    },
    /// A face-varying value index at or above the channel's value count.
    #[error(
        "face-vertex {face_vertex}: face-varying value {index} is out of range (0..{num_values})"
    )]
    FVarIndexOutOfRange {
        /// The face-vertex (position in the face-vertex list).
        face_vertex: usize,
        /// The value index given.
        index: usize,
        /// The channel's value count.
        num_values: usize,
    },
    /// A face-varying value that is NaN or infinite.
    #[error("level {level}: face-varying value {value} is not finite")]
    FVarNonFinite {
        /// The level the values belong to (0: the base channel).
        level: usize,
        /// The value.
        value: usize,
    },
    /// A level index beyond the refined levels.
    #[error("level {level} does not exist ({levels} levels)")]
    NoSuchLevel {
        /// The level asked for.
        level: usize,
        /// Number of levels.
        levels: usize,
    },

    /// The points do not match the vertex count.
    #[error("{num_vertices} vertices but {points} points were given")]
    PointCount {
        /// The descriptor's vertex count.
        num_vertices: usize,
        /// The number of points.
        points: usize,
    },
    /// A quad-only scheme was given another polygon.
    #[error("face {face} has {size} vertices but the {scheme} scheme needs quads")]
    NotQuad {
        /// The scheme.
        scheme: &'static str,
        /// The face.
        face: usize,
        /// Its size.
        size: usize,
    },
    /// A vertex whose valence the scheme has no rule for (Kobbelt's scheme: interior
    /// vertices of valence 3 or more, boundary vertices of valence 3, corners of valence 2).
    #[error(
        "vertex {vertex} has valence {valence} ({where_}); the {scheme} scheme has no rule for it"
    )]
    Extraordinary {
        /// The scheme.
        scheme: &'static str,
        /// The vertex.
        vertex: u32,
        /// Its valence.
        valence: usize,
        /// "interior" or "boundary".
        where_: &'static str,
    },
    /// A face uses a vertex twice.
    #[error("face {face} uses vertex {vertex} twice")]
    RepeatedVertex {
        /// The face.
        face: usize,
        /// The vertex.
        vertex: u32,
    },
    /// An edge traversed twice in the same direction: it has more than two faces, or its
    /// two faces are oriented inconsistently.
    #[error(
        "edge {from}->{to} is used twice in that direction (face {face}): non-manifold or inconsistently oriented"
    )]
    NonManifoldEdge {
        /// Start of the directed edge.
        from: u32,
        /// End of the directed edge.
        to: u32,
        /// The second face using it.
        face: usize,
    },
    /// A vertex whose faces form more than one fan.
    #[error("vertex {vertex} is non-manifold (its faces form more than one fan)")]
    NonManifoldVertex {
        /// The vertex.
        vertex: u32,
    },
    /// An interior vertex of too low a valence for the scheme's rule.
    #[error("vertex {vertex} has valence {valence}; the {scheme} scheme needs at least 3")]
    LowValence {
        /// The scheme.
        scheme: &'static str,
        /// The vertex.
        vertex: u32,
        /// Its valence.
        valence: usize,
    },
    /// An operation defined for closed meshes only met a boundary vertex.
    #[error("{what} need a closed mesh, but vertex {vertex} is on the boundary")]
    Boundary {
        /// The operation.
        what: &'static str,
        /// The boundary vertex.
        vertex: u32,
    },
    /// The descriptor carries creases or corners of positive sharpness for a scheme without
    /// crease rules ([`SchemeKind::supports_creases`](krpa_scheme::SchemeKind::supports_creases)
    /// false; sharpness 0 is accepted: it is no crease). Every scheme takes holes and every
    /// boundary mode.
    #[error(
        "the {scheme} scheme does not take the mesh's tags (creases and corners where it has no crease rules)"
    )]
    TagsNotSupported {
        /// The scheme.
        scheme: &'static str,
    },
    /// A capability of the refinement engine that the scheme does not have there yet:
    /// [`PrimvarRefiner`](crate::PrimvarRefiner) interpolates sqrt(3), Doo-Sabin and
    /// mid-edge through the step's weight table, but not yet butterfly and Kobbelt (their
    /// points come from [`butterfly`](crate::butterfly) and [`kobbelt`](crate::kobbelt));
    /// face-varying channels take only OpenSubdiv's three (limits and stencils take every
    /// scheme: [`SubdivError::NoLimitRule`] where a scheme has no limit rule).
    #[error("the {scheme} scheme has no {what} on the refinement engine yet")]
    NotOnEngine {
        /// The scheme.
        scheme: &'static str,
        /// The capability ("primvar interpolation", "stencils", "limit positions").
        what: &'static str,
    },
    /// The scheme has no limit rule at this vertex or face of the level (see
    /// [`PrimvarRefiner::limit`](crate::PrimvarRefiner::limit) for where each scheme has
    /// one); `site` is `"vertex"` or `"face"`.
    #[error("the {scheme} scheme has no limit {what} at {site} {index} of level {level}: {reason}")]
    NoLimitRule {
        /// The scheme.
        scheme: &'static str,
        /// `"position"` or `"tangents"`.
        what: &'static str,
        /// `"vertex"` or `"face"`.
        site: &'static str,
        /// The vertex or face.
        index: usize,
        /// The level.
        level: usize,
        /// Why there is no rule.
        reason: &'static str,
    },
    /// Limits asked of the wrong sites: face limits
    /// ([`PrimvarRefiner::face_limit`](crate::PrimvarRefiner::face_limit)) exist for the dual
    /// schemes (Doo-Sabin, mid-edge) only; every scheme has vertex limits
    /// ([`PrimvarRefiner::limit`](crate::PrimvarRefiner::limit)).
    #[error("the {scheme} scheme's limit points are at its {sites}: use {api}")]
    LimitSites {
        /// The scheme.
        scheme: &'static str,
        /// `"faces"` or `"vertices"`.
        sites: &'static str,
        /// The function to call.
        api: &'static str,
    },
    /// Stencil-table parts ([`StencilTable::from_parts`](crate::StencilTable::from_parts),
    /// or a deserialised table) that do not form a table.
    #[error("stencil table, stencil {stencil}: {problem}")]
    InvalidStencilTable {
        /// The first stencil (row) at fault (0 for a fault of the whole table).
        stencil: usize,
        /// What is wrong.
        problem: &'static str,
    },
}
