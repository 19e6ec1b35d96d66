//! The trait every parametric surface implements.

use krpa_core::{Interval, Linear};

/// A parametric surface `S: [u0, u1] x [v0, v1] -> P`.
///
/// Evaluation clamps `(u, v)` into [`domain`](ParametricSurface::domain); a NaN parameter
/// gives NaN (the evaluators are infallible, so NaN in means NaN out). Tessellation,
/// differential geometry and continuity checks are written against this trait, so they serve
/// every surface type.
///
/// `derivatives_into(u, v, d, out)` writes the partial derivatives
/// `S_{u^k v^l} = d^{k+l} S / du^k dv^l` for all `k + l <= d` into `out`, laid out row by row
/// as `out[k * (d + 1) + l]` (entries with `k + l > d` are left zero), the layout of
/// `SKL[k][l]` in *The NURBS Book*, A3.6.
///
/// ```
/// use krpa_core::Interval;
/// use krpa_patch::ParametricSurface;
///
/// /// The plane (u, v) -> (u, v, u v) on the unit square.
/// struct Saddle;
/// impl ParametricSurface for Saddle {
///     type Point = [f64; 3];
///     fn domain(&self) -> (Interval<f64>, Interval<f64>) { (Interval::unit(), Interval::unit()) }
///     fn derivatives_into(&self, u: f64, v: f64, d: usize, out: &mut [[f64; 3]]) {
///         let (u, v) = (u.clamp(0.0, 1.0), v.clamp(0.0, 1.0));
///         for o in out.iter_mut() { *o = [0.0; 3]; }
///         let w = d + 1;
///         out[0] = [u, v, u * v];
///         if d >= 1 { out[w] = [1.0, 0.0, v]; out[1] = [0.0, 1.0, u]; }
///         if d >= 2 { out[w + 1] = [0.0, 0.0, 1.0]; }
///     }
/// }
/// assert_eq!(Saddle.point(0.5, 0.5), [0.5, 0.5, 0.25]);
/// let (s, su, sv) = Saddle.point_and_partials(0.5, 1.0);
/// assert_eq!((s, su, sv), ([0.5, 1.0, 0.5], [1.0, 0.0, 1.0], [0.0, 1.0, 0.5]));
/// ```
pub trait ParametricSurface {
    /// The point type.
    type Point: Linear;

    /// The parameter domain `([u0, u1], [v0, v1])`.
    #[allow(clippy::type_complexity)]
    fn domain(
        &self,
    ) -> (
        Interval<<Self::Point as Linear>::Scalar>,
        Interval<<Self::Point as Linear>::Scalar>,
    );

    /// Writes all partial derivatives of total order at most `d` into `out` (length at least
    /// `(d + 1)^2`, layout `out[k * (d + 1) + l] = S_{u^k v^l}`); `(u, v)` is clamped.
    fn derivatives_into(
        &self,
        u: <Self::Point as Linear>::Scalar,
        v: <Self::Point as Linear>::Scalar,
        d: usize,
        out: &mut [Self::Point],
    );

    /// `S(u, v)`, clamped into the domain.
    fn point(
        &self,
        u: <Self::Point as Linear>::Scalar,
        v: <Self::Point as Linear>::Scalar,
    ) -> Self::Point {
        let mut out = [Self::Point::zero()];
        self.derivatives_into(u, v, 0, &mut out);
        out[0]
    }

    /// `(S, S_u, S_v)` at `(u, v)`.
    fn point_and_partials(
        &self,
        u: <Self::Point as Linear>::Scalar,
        v: <Self::Point as Linear>::Scalar,
    ) -> (Self::Point, Self::Point, Self::Point) {
        let mut out = [Self::Point::zero(); 4];
        self.derivatives_into(u, v, 1, &mut out);
        (out[0], out[2], out[1])
    }

    /// All partials of total order at most `d` as `skl[k][l]`.
    fn derivatives(
        &self,
        u: <Self::Point as Linear>::Scalar,
        v: <Self::Point as Linear>::Scalar,
        d: usize,
    ) -> Vec<Vec<Self::Point>> {
        let w = d + 1;
        let mut out = vec![Self::Point::zero(); w * w];
        self.derivatives_into(u, v, d, &mut out);
        out.chunks(w).map(|r| r.to_vec()).collect()
    }
}
