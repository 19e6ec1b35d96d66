//! The point traits: affine combinations, metric, components, cross product.

use crate::Real;
use core::fmt::Debug;
use num_traits::Float;

/// A point (or vector) that supports affine combinations.
///
/// Only `zero`, `add`, `sub` and `scale` are required; everything else has a default. The
/// algorithms of krpa use nothing but these operations on control data, which makes them
/// affinely invariant: transforming the control points by an affine map transforms the
/// result by the same map (Farin, *Curves and Surfaces for CAGD*, 5th ed., section 3.1).
///
/// `lerp_to(b, t)` is evaluated as `(1 - t) a + t b`, which returns `a` exactly at `t = 0`
/// and `b` exactly at `t = 1`.
///
/// ```
/// use krpa_core::Linear;
/// let a = [1.0_f64, 2.0];
/// let b = [3.0_f64, 6.0];
/// assert_eq!(a.lerp_to(b, 0.25), [1.5, 3.0]);
/// assert_eq!(a.add_scaled(b, 2.0), [7.0, 14.0]);
/// assert_eq!(<[f64; 2]>::zero(), [0.0, 0.0]);
/// ```
pub trait Linear: Copy + Debug + PartialEq + Send + Sync + 'static {
    /// The scalar field.
    type Scalar: Real;
    /// The additive identity (the origin).
    fn zero() -> Self;
    /// Component-wise sum `self + other`.
    fn add(self, other: Self) -> Self;
    /// Component-wise difference `self - other`.
    fn sub(self, other: Self) -> Self;
    /// Scaling `s * self`.
    fn scale(self, s: Self::Scalar) -> Self;
    /// `self + s * other` (the BLAS `axpy`), the inner step of every weighted sum.
    #[inline]
    fn add_scaled(self, other: Self, s: Self::Scalar) -> Self {
        self.add(other.scale(s))
    }
    /// `(1 - t) self + t other`: exact at both ends.
    #[inline]
    fn lerp_to(self, other: Self, t: Self::Scalar) -> Self {
        self.scale(Self::Scalar::one() - t).add(other.scale(t))
    }
}

use num_traits::One;

/// Why [`affine_combination`] could not combine: one weight per point is needed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LengthMismatch {
    /// Number of points given.
    pub points: usize,
    /// Number of weights given.
    pub weights: usize,
}

impl core::fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{} points but {} weights (one weight per point is needed)",
            self.points, self.weights
        )
    }
}

impl std::error::Error for LengthMismatch {}

/// The weighted sum `sum_i w_i p_i` (an affine combination when the weights sum to one).
///
/// # Errors
/// [`LengthMismatch`] when the slices have different lengths (a bad input, hence a
/// `Result`; krpa returns `Option` only where "no value" is a normal answer with a single
/// reason, as for [`bounding_box`] of no points).
///
/// ```
/// use krpa_core::{LengthMismatch, affine_combination};
/// let p = [[0.0_f64, 0.0], [2.0, 0.0], [0.0, 2.0]];
/// let c = affine_combination(&p, &[0.5, 0.25, 0.25])?;
/// assert_eq!(c, [0.5, 0.5]);
/// assert_eq!(affine_combination(&p, &[1.0]), Err(LengthMismatch { points: 3, weights: 1 }));
/// # Ok::<(), LengthMismatch>(())
/// ```
pub fn affine_combination<P: Linear>(
    points: &[P],
    weights: &[P::Scalar],
) -> Result<P, LengthMismatch> {
    if points.len() != weights.len() {
        return Err(LengthMismatch {
            points: points.len(),
            weights: weights.len(),
        });
    }
    Ok(points
        .iter()
        .zip(weights)
        .fold(P::zero(), |acc, (p, w)| acc.add_scaled(*p, *w)))
}

/// A [`Linear`] type with a Euclidean inner product.
///
/// `norm` is `sqrt(dot(self, self))`; `distance(a, b) = norm(a - b)`.
///
/// ```
/// use krpa_core::Euclidean;
/// let v = [3.0_f64, 4.0];
/// assert_eq!(v.norm(), 5.0);
/// assert_eq!(v.dot([1.0, 0.0]), 3.0);
/// assert_eq!(v.distance([0.0, 0.0]), 5.0);
/// ```
pub trait Euclidean: Linear {
    /// The inner product.
    fn dot(self, other: Self) -> Self::Scalar;
    /// `dot(self, self)`.
    #[inline]
    fn norm_squared(self) -> Self::Scalar {
        self.dot(self)
    }
    /// The Euclidean length.
    #[inline]
    fn norm(self) -> Self::Scalar {
        self.norm_squared().sqrt()
    }
    /// `norm(self - other)`.
    #[inline]
    fn distance(self, other: Self) -> Self::Scalar {
        self.sub(other).norm()
    }
    /// `self / norm(self)`, or `None` when the norm is zero or not finite.
    #[inline]
    fn normalized(self) -> Option<Self> {
        let n = self.norm();
        if n > Self::Scalar::zero() && n.is_finite() {
            Some(self.scale(n.recip()))
        } else {
            None
        }
    }
}

use num_traits::Zero;

/// Access to Cartesian components, for bounding boxes and per-axis algorithms.
///
/// ```
/// use krpa_core::Coordinates;
/// let p = <[f64; 3]>::from_fn(|i| i as f64);
/// assert_eq!(p, [0.0, 1.0, 2.0]);
/// assert_eq!(p.coord(2), 2.0);
/// assert_eq!(<[f64; 3]>::DIM, 3);
/// ```
pub trait Coordinates: Linear {
    /// Number of components.
    const DIM: usize;
    /// Component `i`; `i >= DIM` returns zero.
    fn coord(&self, i: usize) -> Self::Scalar;
    /// Builds a point from its components `f(0), ..., f(DIM - 1)`.
    fn from_fn(f: impl FnMut(usize) -> Self::Scalar) -> Self;
}

/// The 3D cross product, right-handed: `x cross y = z`.
///
/// ```
/// use krpa_core::Cross;
/// assert_eq!([1.0_f64, 0.0, 0.0].cross([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
/// ```
pub trait Cross: Euclidean {
    /// `self x other`.
    fn cross(self, other: Self) -> Self;
}

/// The axis-aligned bounding box `(min, max)` of a set of points, or `None` when it is empty.
///
/// ```
/// use krpa_core::bounding_box;
/// let b = bounding_box(&[[0.0_f64, 5.0], [2.0, -1.0]]).unwrap();
/// assert_eq!(b, ([0.0, -1.0], [2.0, 5.0]));
/// assert!(bounding_box::<[f64; 2]>(&[]).is_none());
/// ```
pub fn bounding_box<P: Coordinates>(points: &[P]) -> Option<(P, P)> {
    let first = points.first()?;
    let mut lo = *first;
    let mut hi = *first;
    for p in &points[1..] {
        lo = P::from_fn(|i| lo.coord(i).min(p.coord(i)));
        hi = P::from_fn(|i| hi.coord(i).max(p.coord(i)));
    }
    Some((lo, hi))
}
