//! The error type of every fallible curve operation.

use krpa_basis::KnotError;

/// Why a curve could not be built or an operation could not be carried out. Each variant
/// names the offending index, count or value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CurveError {
    /// The knot vector is invalid (see [`KnotError`]).
    #[error("invalid knot vector: {0}")]
    Knot(#[from] KnotError),
    /// Not enough control (or data) points for the requested construction.
    #[error("{what}: need at least {needed} points, got {got}")]
    TooFewPoints {
        /// What was being built.
        what: &'static str,
        /// The minimum number of points.
        needed: usize,
        /// The number given.
        got: usize,
    },
    /// The degree is zero or too high for the number of points.
    #[error(
        "degree {degree} is invalid for {points} control points (need 1 <= degree <= points - 1)"
    )]
    InvalidDegree {
        /// The degree asked for.
        degree: usize,
        /// The number of control points.
        points: usize,
    },
    /// Two inputs that must have matching lengths do not.
    #[error("{what}: expected {expected}, got {got}")]
    CountMismatch {
        /// Which count.
        what: &'static str,
        /// The expected count.
        expected: usize,
        /// The count given.
        got: usize,
    },
    /// A rational weight is not finite and positive, or is subnormal (below the smallest
    /// normal number of the scalar type).
    #[error("weight {index} is {value}; weights must be finite, positive and normal")]
    InvalidWeight {
        /// Index of the weight.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A coordinate or scalar input is NaN or infinite.
    #[error("{what} {index} is not finite")]
    NotFinite {
        /// Which input (for example "control point", "data point", "parameter").
        what: &'static str,
        /// Its index.
        index: usize,
    },
    /// A parameter value is outside the range where the operation is defined.
    #[error("{what} = {value} is outside [{lo}, {hi}]")]
    ParameterOutOfRange {
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: f64,
        /// The lower bound.
        lo: f64,
        /// The upper bound.
        hi: f64,
    },
    /// A knot could not be removed within the tolerance.
    #[error(
        "knot {value} cannot be removed {times} time(s) within tolerance {tolerance} (removed {removed})"
    )]
    KnotNotRemovable {
        /// The knot value.
        value: f64,
        /// How often removal was asked for.
        times: usize,
        /// How often it could be removed.
        removed: usize,
        /// The tolerance.
        tolerance: f64,
    },
    /// Inserting the knot would exceed multiplicity `p` (or it is not in the domain).
    #[error("knot {value} would reach multiplicity {multiplicity}, above the degree {degree}")]
    KnotMultiplicity {
        /// The knot value.
        value: f64,
        /// The multiplicity it would reach.
        multiplicity: usize,
        /// The degree.
        degree: usize,
    },
    /// Two consecutive data points coincide, so the parametrisation is undefined.
    #[error("data points {index} and {} coincide", index + 1)]
    CoincidentPoints {
        /// The index of the first of the two points.
        index: usize,
    },
    /// A linear system of a fit or interpolation is singular.
    #[error("the {what} system is singular")]
    Singular {
        /// Which system.
        what: &'static str,
    },
    /// The integrand of an arc-length integral, the speed `|C'(t)|`, is NaN or infinite at
    /// `t` (control points so large that the derivative overflows, or NaN inside).
    #[error("the speed |C'(t)| is not finite at t = {t}")]
    SpeedNotFinite {
        /// The parameter where it was found, widened to f64.
        t: f64,
    },
    /// Any other invalid argument, with its explanation.
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
}
