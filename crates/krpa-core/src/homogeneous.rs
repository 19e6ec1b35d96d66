//! Homogeneous (rational) points.

use crate::{Linear, Real};
#[allow(unused_imports)]
use num_traits::Float;
use num_traits::{One, Zero};

/// A point `P` with weight `w`, stored lifted as `(w P, w)`.
///
/// Rational curves and surfaces are polynomial ones over `Homogeneous<P>`, followed by
/// [`project`](Homogeneous::project): `C(u) = sum N_i(u) w_i P_i / sum N_i(u) w_i`
/// (*The NURBS Book*, eq. 4.1 and section 4.2). Storing the lifted form means a weight can
/// be neither forgotten nor applied twice. `Homogeneous<P>` is itself [`Linear`] (the
/// operations act on `(w P, w)` component-wise), so every polynomial algorithm applies.
///
/// ```
/// use krpa_core::{Homogeneous, Linear};
/// let a = Homogeneous::lift([0.0_f64, 0.0], 1.0);
/// let b = Homogeneous::lift([2.0_f64, 0.0], 3.0);
/// // The midpoint in homogeneous space projects with the weights taken into account.
/// let m = a.lerp_to(b, 0.5);
/// assert_eq!(m.weight(), 2.0);
/// assert_eq!(m.project(), [1.5, 0.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Homogeneous<P: Linear> {
    /// The weighted point `w P`.
    pub wp: P,
    /// The weight `w`.
    pub w: P::Scalar,
}

impl<P: Linear> Homogeneous<P> {
    /// Lifts `p` with weight `w` to `(w p, w)`.
    #[inline]
    pub fn lift(p: P, w: P::Scalar) -> Self {
        Self { wp: p.scale(w), w }
    }
    /// Builds directly from the lifted components `(w P, w)`.
    #[inline]
    pub fn from_lifted(wp: P, w: P::Scalar) -> Self {
        Self { wp, w }
    }
    /// The weight `w`.
    #[inline]
    pub fn weight(&self) -> P::Scalar {
        self.w
    }
    /// The Euclidean point `wP / w`. A zero weight gives non-finite components; rational
    /// constructors reject weights that are not finite and positive, so this cannot happen
    /// inside a validated curve's domain.
    #[inline]
    pub fn project(&self) -> P {
        self.wp.scale(self.w.recip())
    }
}

impl<P: Linear> Linear for Homogeneous<P> {
    type Scalar = P::Scalar;
    #[inline]
    fn zero() -> Self {
        Self {
            wp: P::zero(),
            w: P::Scalar::zero(),
        }
    }
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            wp: self.wp.add(o.wp),
            w: self.w + o.w,
        }
    }
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self {
            wp: self.wp.sub(o.wp),
            w: self.w - o.w,
        }
    }
    #[inline]
    fn scale(self, s: P::Scalar) -> Self {
        Self {
            wp: self.wp.scale(s),
            w: self.w * s,
        }
    }
    #[inline]
    fn lerp_to(self, o: Self, t: P::Scalar) -> Self {
        let u = P::Scalar::one() - t;
        Self {
            wp: self.wp.lerp_to(o.wp, t),
            w: u * self.w + t * o.w,
        }
    }
}

impl<P> approx::AbsDiffEq for Homogeneous<P>
where
    P: Linear + approx::AbsDiffEq<Epsilon = P::Scalar>,
    P::Scalar: approx::AbsDiffEq<Epsilon = P::Scalar>,
{
    type Epsilon = P::Scalar;
    fn default_epsilon() -> Self::Epsilon {
        <P::Scalar as Real>::EPSILON_REL
    }
    fn abs_diff_eq(&self, other: &Self, epsilon: Self::Epsilon) -> bool {
        self.wp.abs_diff_eq(&other.wp, epsilon) && self.w.abs_diff_eq(&other.w, epsilon)
    }
}

impl<P> approx::RelativeEq for Homogeneous<P>
where
    P: Linear + approx::RelativeEq<Epsilon = P::Scalar>,
    P::Scalar: approx::RelativeEq<Epsilon = P::Scalar>,
{
    fn default_max_relative() -> Self::Epsilon {
        <P::Scalar as Real>::EPSILON_REL
    }
    fn relative_eq(&self, other: &Self, eps: Self::Epsilon, rel: Self::Epsilon) -> bool {
        self.wp.relative_eq(&other.wp, eps, rel) && self.w.relative_eq(&other.w, eps, rel)
    }
}
