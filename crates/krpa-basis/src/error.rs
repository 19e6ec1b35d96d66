//! The error type of the basis functions that take caller data.

use crate::KnotError;

/// Why a basis computation rejected its arguments. Every variant names the offending count,
/// index or value.
///
/// ```
/// use krpa_basis::{BasisError, bezier_blossom};
/// let e = bezier_blossom(&[0.0_f64, 1.0, 2.0], 0.0, 1.0, &[0.5]).unwrap_err();
/// assert_eq!(e, BasisError::ArgumentCount { degree: 2, got: 1 });
/// assert_eq!(e.to_string(), "a blossom of degree 2 takes 2 arguments, got 1");
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BasisError {
    /// An output buffer is shorter than the number of values to be written.
    #[error("output buffer holds {got} values but {needed} are needed")]
    BufferTooShort {
        /// How many values the call writes.
        needed: usize,
        /// The length of the buffer given.
        got: usize,
    },
    /// An operation that needs at least one control point or coefficient got none.
    #[error("{what} needs at least one point, got none")]
    NoPoints {
        /// The operation that was called.
        what: &'static str,
    },
    /// A blossom got the wrong number of arguments (it takes exactly the degree many).
    #[error("a blossom of degree {degree} takes {degree} arguments, got {got}")]
    ArgumentCount {
        /// The degree, which is the number of arguments expected.
        degree: usize,
        /// The number of arguments given.
        got: usize,
    },
    /// A parameter interval `[a, b]` is empty, reversed or not finite.
    #[error("the parameter interval [{a}, {b}] must be finite with a < b")]
    BadInterval {
        /// The start of the interval, widened to f64.
        a: f64,
        /// The end of the interval, widened to f64.
        b: f64,
    },
    /// A knot span index is outside `p..=n`.
    #[error("span {span} is outside the valid range {lo}..={hi}")]
    SpanOutOfRange {
        /// The span given.
        span: usize,
        /// The smallest valid span, the degree `p`.
        lo: usize,
        /// The largest valid span, `n` (one less than the number of control points).
        hi: usize,
    },
    /// A knot span `[u_span, u_{span+1})` has zero length, so no polynomial piece lives on it.
    #[error("span {span} is empty: u_{span} = u_{} = {value}", span.saturating_add(1))]
    EmptySpan {
        /// The span given.
        span: usize,
        /// The repeated knot value, widened to f64.
        value: f64,
    },
    /// A triangle multi-index `(i, j, k)` does not sum to the degree.
    #[error("multi-index ({i}, {j}, {k}) does not sum to the degree {degree}")]
    BadMultiIndex {
        /// The first index.
        i: usize,
        /// The second index.
        j: usize,
        /// The third index.
        k: usize,
        /// The degree `n`, which `i + j + k` must equal.
        degree: usize,
    },
    /// A linear index into the triangle coefficients is too large for the degree.
    #[error("index {index} is out of range for degree {degree}, which has {count} coefficients")]
    IndexOutOfRange {
        /// The index given.
        index: usize,
        /// The degree.
        degree: usize,
        /// The number of coefficients, `(n + 1)(n + 2) / 2`.
        count: usize,
    },
    /// A matrix does not have the shape the operation needs.
    #[error(
        "matrix has shape {rows}x{cols} (row {row} checked) but {expected_rows}x{expected_cols} is needed"
    )]
    MatrixShape {
        /// Rows found.
        rows: usize,
        /// Columns found in row `row`.
        cols: usize,
        /// The first row whose length is wrong (or 0 when the row count is wrong).
        row: usize,
        /// Rows needed.
        expected_rows: usize,
        /// Columns needed.
        expected_cols: usize,
    },
    /// A requested size (a degree, a count of rows or points) overflows `usize`, cannot be
    /// allocated, or exceeds a documented limit such as [`crate::MAX_ELEVATED_DEGREE`].
    #[error("{what} is too large: {count}")]
    TooLarge {
        /// What was asked for.
        what: &'static str,
        /// The size asked for (saturated at `usize::MAX` when it overflowed).
        count: usize,
    },
    /// The knot vector rejected the control points (their count does not fit).
    #[error(transparent)]
    Knot(#[from] KnotError),
}
