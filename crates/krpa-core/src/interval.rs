//! Closed parameter intervals.

use crate::Real;

/// Why an [`Interval`] could not be built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IntervalError {
    /// An end is NaN or infinite.
    NotFinite {
        /// The lower end as given.
        lo: f64,
        /// The upper end as given.
        hi: f64,
    },
    /// `lo > hi`.
    Reversed {
        /// The lower end as given.
        lo: f64,
        /// The upper end as given.
        hi: f64,
    },
}

impl core::fmt::Display for IntervalError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::NotFinite { lo, hi } => write!(f, "interval [{lo}, {hi}] has a non-finite end"),
            Self::Reversed { lo, hi } => write!(f, "interval [{lo}, {hi}] has lo > hi"),
        }
    }
}

impl std::error::Error for IntervalError {}

/// The closed interval `[lo, hi]` with `lo <= hi`, both finite.
///
/// ```
/// use krpa_core::Interval;
/// let d = Interval::new(1.0_f64, 3.0).unwrap();
/// assert_eq!(d.length(), 2.0);
/// assert_eq!(d.clamp(5.0), 3.0);
/// assert_eq!(d.normalize(2.0), 0.5);
/// assert_eq!(d.denormalize(0.5), 2.0);
/// assert!(d.contains(1.0) && !d.contains(0.0));
/// assert!(Interval::new(2.0_f64, 1.0).is_err());
/// ```
///
/// With the `serde` feature an interval is written as `[lo, hi]` and checked by
/// [`Interval::new`] when read, so a reversed or non-finite interval is a deserialisation
/// error.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "[S; 2]", into = "[S; 2]")
)]
pub struct Interval<S: Real> {
    lo: S,
    hi: S,
}

impl<S: Real> TryFrom<[S; 2]> for Interval<S> {
    type Error = IntervalError;
    /// `[lo, hi]` through [`Interval::new`].
    fn try_from([lo, hi]: [S; 2]) -> Result<Self, IntervalError> {
        Self::new(lo, hi)
    }
}

impl<S: Real> From<Interval<S>> for [S; 2] {
    /// `[lo, hi]`.
    fn from(i: Interval<S>) -> Self {
        [i.lo, i.hi]
    }
}

impl<S: Real> Interval<S> {
    /// Builds `[lo, hi]`; errors when an end is not finite or `lo > hi`.
    pub fn new(lo: S, hi: S) -> Result<Self, IntervalError> {
        if !lo.is_finite() || !hi.is_finite() {
            return Err(IntervalError::NotFinite {
                lo: lo.as_f64(),
                hi: hi.as_f64(),
            });
        }
        if lo > hi {
            return Err(IntervalError::Reversed {
                lo: lo.as_f64(),
                hi: hi.as_f64(),
            });
        }
        Ok(Self { lo, hi })
    }
    /// The unit interval `[0, 1]`.
    pub fn unit() -> Self {
        Self {
            lo: S::zero(),
            hi: S::one(),
        }
    }
    /// The lower end.
    pub fn lo(&self) -> S {
        self.lo
    }
    /// The upper end.
    pub fn hi(&self) -> S {
        self.hi
    }
    /// `hi - lo`.
    pub fn length(&self) -> S {
        self.hi - self.lo
    }
    /// Whether `lo <= t <= hi`.
    pub fn contains(&self, t: S) -> bool {
        self.lo <= t && t <= self.hi
    }
    /// `t` clamped into the interval (NaN maps to `lo`).
    pub fn clamp(&self, t: S) -> S {
        if t.is_nan() || t < self.lo {
            self.lo
        } else if t > self.hi {
            self.hi
        } else {
            t
        }
    }
    /// The affine map to `[0, 1]`: `(t - lo) / (hi - lo)`; a degenerate interval maps to 0.
    pub fn normalize(&self, t: S) -> S {
        let len = self.length();
        if len == S::zero() {
            S::zero()
        } else {
            (t - self.lo) / len
        }
    }
    /// The inverse of [`normalize`](Self::normalize): `lo + s (hi - lo)`, exact at both ends.
    pub fn denormalize(&self, s: S) -> S {
        (S::one() - s) * self.lo + s * self.hi
    }
}
