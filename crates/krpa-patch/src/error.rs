//! The error type of every fallible surface operation.

use krpa_basis::KnotError;
use krpa_curve::CurveError;

/// Why a surface, volume or tessellation could not be built. Each variant names the
/// offending direction, index, count or value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PatchError {
    /// A knot vector is invalid; `direction` is "u", "v" or "w".
    #[error("invalid knot vector in {direction}: {source}")]
    Knot {
        /// The parametric direction.
        direction: &'static str,
        /// The knot error.
        source: KnotError,
    },
    /// A curve operation failed (boundary curves, iso-curves, constructions).
    #[error("curve error: {0}")]
    Curve(#[from] CurveError),
    /// The control grid has the wrong shape.
    #[error("{what}: expected {expected}, got {got}")]
    GridMismatch {
        /// What was being built.
        what: &'static str,
        /// The expected count.
        expected: usize,
        /// The count given.
        got: usize,
    },
    /// A degree is zero or too high for the number of control points in that direction.
    #[error("degree {degree} in {direction} is invalid for {points} control points")]
    InvalidDegree {
        /// The parametric direction.
        direction: &'static str,
        /// The degree asked for.
        degree: usize,
        /// The number of control points in that direction.
        points: usize,
    },
    /// A rational weight is not finite and positive.
    #[error("weight at ({i}, {j}) is {value}; weights must be finite, positive and normal")]
    InvalidWeight {
        /// Row index (u).
        i: usize,
        /// Column index (v).
        j: usize,
        /// The value.
        value: f64,
    },
    /// A coordinate or scalar input is NaN or infinite.
    #[error("{what} {index} is not finite")]
    NotFinite {
        /// Which input.
        what: &'static str,
        /// Its (flattened) index.
        index: usize,
    },
    /// The four boundary curves of a Coons patch do not meet at their corners.
    #[error("Coons boundaries do not meet at corner {corner}: distance {distance}")]
    IncompatibleCorners {
        /// The corner, 0 = (0,0), 1 = (1,0), 2 = (1,1), 3 = (0,1).
        corner: usize,
        /// How far apart the two curve ends are.
        distance: f64,
    },
    /// A parameter is outside the range where the operation is defined.
    #[error("{what} = {value} is outside [{lo}, {hi}]")]
    ParameterOutOfRange {
        /// Which parameter.
        what: &'static str,
        /// The value.
        value: f64,
        /// The lower bound.
        lo: f64,
        /// The upper bound.
        hi: f64,
    },
    /// A linear system (edit points, fitting) is singular.
    #[error("the {what} system is singular")]
    Singular {
        /// Which system.
        what: &'static str,
    },
    /// An operation would need more memory than its budget allows (or a size overflows).
    #[error("{what} needs about {estimated} bytes, over the memory budget of {budget}")]
    MemoryBudget {
        /// What was being built.
        what: &'static str,
        /// The estimated bytes (saturated at `usize::MAX`).
        estimated: usize,
        /// The budget in bytes.
        budget: usize,
    },
    /// A control grid size `n_u * n_v` overflows `usize`.
    #[error("{what}: the grid size {n_u} x {n_v} overflows")]
    GridOverflow {
        /// What was being built.
        what: &'static str,
        /// Points along `u`.
        n_u: usize,
        /// Points along `v`.
        n_v: usize,
    },
    /// Any other invalid argument, with its explanation.
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
}
