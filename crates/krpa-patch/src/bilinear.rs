//! The bilinear patch (Farin, *Curves and Surfaces for CAGD*, 5th ed., section 16.1).
use crate::ParametricSurface;
use krpa_core::Interval;
use krpa_core::prelude::*;

/// The bilinear patch
/// `S(u, v) = (1-u)(1-v) P00 + u (1-v) P10 + (1-u) v P01 + u v P11` on `[0, 1]^2`, the
/// hyperbolic paraboloid through four corners (a plane when they are coplanar).
/// `(u, v)` is clamped into the unit square. Partials: `S_u = (1-v)(P10 - P00) + v (P11 -
/// P01)`, `S_v = (1-u)(P01 - P00) + u (P11 - P10)`, `S_uv = P11 - P10 - P01 + P00`;
/// `S_uu = S_vv = 0`.
///
/// ```
/// use krpa_patch::{BilinearPatch, ParametricSurface};
/// let s = BilinearPatch::new([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 1.0]);
/// assert_eq!(s.point(0.5, 0.5), [0.5, 0.5, 0.25]);
/// assert_eq!(s.point(1.0, 0.0), [1.0, 0.0, 0.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BilinearPatch<P: Linear> {
    /// The corner `S(0, 0)`.
    pub p00: P,
    /// The corner `S(1, 0)`.
    pub p10: P,
    /// The corner `S(0, 1)`.
    pub p01: P,
    /// The corner `S(1, 1)`.
    pub p11: P,
}

impl<P: Linear> BilinearPatch<P> {
    /// The patch with corners `S(0,0) = p00`, `S(1,0) = p10`, `S(0,1) = p01`,
    /// `S(1,1) = p11`.
    ///
    /// ```
    /// use krpa_patch::BilinearPatch;
    /// let s = BilinearPatch::new(0.0_f64, 1.0, 2.0, 3.0);
    /// assert_eq!(s.p01, 2.0);
    /// ```
    pub fn new(p00: P, p10: P, p01: P, p11: P) -> Self {
        Self { p00, p10, p01, p11 }
    }

    /// The twist `S_uv = P11 - P10 - P01 + P00` (constant over the patch; zero exactly for
    /// a parallelogram).
    ///
    /// ```
    /// use krpa_patch::BilinearPatch;
    /// assert_eq!(BilinearPatch::new(0.0_f64, 1.0, 1.0, 3.0).twist(), 1.0);
    /// ```
    pub fn twist(&self) -> P {
        self.p11.sub(self.p10).sub(self.p01).add(self.p00)
    }
}

impl<P: Linear> ParametricSurface for BilinearPatch<P> {
    type Point = P;

    fn domain(&self) -> (Interval<P::Scalar>, Interval<P::Scalar>) {
        (Interval::unit(), Interval::unit())
    }

    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, d: usize, out: &mut [P]) {
        let (du, dv) = self.domain();
        let (u, v) = (crate::clamp_nan(&du, u), crate::clamp_nan(&dv, v));
        let w = d + 1;
        for o in out.iter_mut().take(w * w) {
            *o = P::zero();
        }
        let bottom = self.p00.lerp_to(self.p10, u);
        let top = self.p01.lerp_to(self.p11, u);
        out[0] = bottom.lerp_to(top, v);
        if d >= 1 {
            let e0 = self.p10.sub(self.p00);
            let e1 = self.p11.sub(self.p01);
            out[w] = e0.lerp_to(e1, v);
            out[1] = top.sub(bottom);
            if d >= 2 {
                out[w + 1] = self.twist();
            }
        }
    }
}
