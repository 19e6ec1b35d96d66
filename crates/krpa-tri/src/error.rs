//! The error type of every fallible operation of krpa-tri.

use krpa_curve::CurveError;

/// Why a triangle patch, a PN or Phong patch, a tessellation pattern or a mesh tessellation
/// could not be built. Each variant names the offending count, index, value or face.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TriError {
    /// A degree of zero where at least one is needed.
    #[error("degree {degree} is invalid: a Bezier triangle needs degree >= 1")]
    InvalidDegree {
        /// The degree asked for.
        degree: usize,
    },
    /// A degree so high that its `(n + 1)(n + 2) / 2` control points overflow or cannot be
    /// allocated.
    #[error("degree {degree} is too high: its control points cannot be counted or allocated")]
    DegreeTooHigh {
        /// The degree asked for.
        degree: usize,
    },
    /// A slice has the wrong length.
    #[error("{what}: expected {expected}, got {got}")]
    CountMismatch {
        /// Which count.
        what: &'static str,
        /// The expected count.
        expected: usize,
        /// The count given.
        got: usize,
    },
    /// An input coordinate or scalar is NaN or infinite.
    #[error("{what} {index} is not finite")]
    NotFinite {
        /// Which input.
        what: &'static str,
        /// Its index (corner, control point, vertex, ...).
        index: usize,
    },
    /// Barycentric coordinates that are not usable for the operation (negative where a point
    /// inside the triangle is needed, or summing to zero).
    #[error("barycentric coordinates ({u}, {v}, {w}) are invalid: {reason}")]
    BadCoordinates {
        /// First coordinate.
        u: f64,
        /// Second coordinate.
        v: f64,
        /// Third coordinate.
        w: f64,
        /// What is wrong with them.
        reason: &'static str,
    },
    /// A direction for a directional derivative whose barycentric components do not sum to
    /// zero, so it is not a vector in the domain plane.
    #[error("direction ({d0}, {d1}, {d2}) is not tangent: its components sum to {sum}, not 0")]
    DirectionNotTangent {
        /// First component.
        d0: f64,
        /// Second component.
        d1: f64,
        /// Third component.
        d2: f64,
        /// Their sum.
        sum: f64,
    },
    /// An edge number outside `0..3` (triangles) or `0..4` (quads).
    #[error("edge {edge} does not exist: a {what} has edges 0..{count}")]
    BadEdge {
        /// The edge asked for.
        edge: usize,
        /// Triangle or quad.
        what: &'static str,
        /// The number of edges.
        count: usize,
    },
    /// Two patches, or a patch and a curve, whose degrees must match (or be raisable) do not.
    #[error("degree mismatch: {left} against {right}")]
    DegreeMismatch {
        /// The first degree.
        left: usize,
        /// The second degree.
        right: usize,
    },
    /// A tessellation level of zero or above [`MAX_LEVEL`](crate::MAX_LEVEL).
    #[error("tessellation level {level} is outside 1..={max}")]
    InvalidLevel {
        /// The level asked for.
        level: u32,
        /// The largest level accepted.
        max: u32,
    },
    /// A Phong shape factor outside `[0, 1]` (or not finite).
    #[error("Phong shape factor alpha = {alpha} is outside [0, 1]")]
    InvalidShapeFactor {
        /// The value given.
        alpha: f64,
    },
    /// A mesh face that the scheme cannot tessellate (PN triangles take triangles only,
    /// Phong tessellation triangles and quads).
    #[error("face {face} has {size} corners; {scheme} tessellates only {accepted}")]
    UnsupportedFace {
        /// The face id.
        face: u32,
        /// Its number of corners.
        size: usize,
        /// The scheme.
        scheme: &'static str,
        /// What the scheme accepts.
        accepted: &'static str,
    },
    /// A pattern of the wrong domain shape (a quad pattern for a triangle patch, or the
    /// reverse).
    #[error("the pattern's domain is a {got}, but this patch needs a {expected}")]
    DomainMismatch {
        /// The domain the patch needs.
        expected: &'static str,
        /// The pattern's domain.
        got: &'static str,
    },
    /// The output would need more vertices than `u32` indices can address.
    #[error("the tessellation would have {vertices} vertices, more than u32 indices address")]
    TooLarge {
        /// The number of vertices it would need.
        vertices: u64,
    },
    /// A curve could not be built (boundary curves).
    #[error("curve error: {0}")]
    Curve(#[from] CurveError),
}
