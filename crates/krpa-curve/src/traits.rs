//! The trait every parametric curve implements.

use krpa_core::{Interval, Linear};

/// A parametric curve `C: [a, b] -> P`.
///
/// Evaluation clamps the parameter into [`domain`](ParametricCurve::domain): `C(t)` for
/// `t < a` is `C(a)` and for `t > b` is `C(b)`, and derivatives likewise are those at the
/// clamped parameter. A NaN parameter gives NaN in every coordinate (these evaluators are
/// infallible; the fallible operations, such as splitting and arc length, reject a NaN
/// parameter with [`CurveError::NotFinite`](crate::CurveError::NotFinite)). Metric algorithms (arc length, Frenet frame, nearest point) are written
/// against this trait, so they serve every curve type.
///
/// ```
/// use krpa_core::Interval;
/// use krpa_curve::ParametricCurve;
///
/// /// The parabola t -> (t, t^2) on [0, 1].
/// struct Parabola;
/// impl ParametricCurve for Parabola {
///     type Point = [f64; 2];
///     fn domain(&self) -> Interval<f64> { Interval::unit() }
///     fn derivatives_into(&self, t: f64, out: &mut [[f64; 2]]) {
///         let t = t.clamp(0.0, 1.0);
///         let all = [[t, t * t], [1.0, 2.0 * t], [0.0, 2.0]];
///         for (k, o) in out.iter_mut().enumerate() {
///             *o = if k < 3 { all[k] } else { [0.0, 0.0] };
///         }
///     }
/// }
/// assert_eq!(Parabola.point(0.5), [0.5, 0.25]);
/// assert_eq!(Parabola.derivatives(0.5, 2), vec![[0.5, 0.25], [1.0, 1.0], [0.0, 2.0]]);
/// assert_eq!(Parabola.point(7.0), [1.0, 1.0]);
/// ```
pub trait ParametricCurve {
    /// The point type.
    type Point: Linear;

    /// The parameter domain `[a, b]`.
    fn domain(&self) -> Interval<<Self::Point as Linear>::Scalar>;

    /// Writes `C(t), C'(t), ..., C^(k)(t)` into `out`, where `k = out.len() - 1`; orders
    /// above the polynomial degree are zero. `t` is clamped into the domain.
    fn derivatives_into(&self, t: <Self::Point as Linear>::Scalar, out: &mut [Self::Point]);

    /// `C(t)`, with `t` clamped into the domain.
    fn point(&self, t: <Self::Point as Linear>::Scalar) -> Self::Point {
        let mut out = [Self::Point::zero()];
        self.derivatives_into(t, &mut out);
        out[0]
    }

    /// `[C(t), C'(t), ..., C^(order)(t)]`.
    fn derivatives(&self, t: <Self::Point as Linear>::Scalar, order: usize) -> Vec<Self::Point> {
        let mut out = vec![Self::Point::zero(); order + 1];
        self.derivatives_into(t, &mut out);
        out
    }

    /// The `k`-th derivative `C^(k)(t)`.
    fn derivative(&self, t: <Self::Point as Linear>::Scalar, k: usize) -> Self::Point {
        self.derivatives(t, k)[k]
    }
}
