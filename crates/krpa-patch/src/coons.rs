//! The bilinearly blended Coons patch (Coons, "Surfaces for computer-aided design of space
//! forms", MIT MAC-TR-41, 1967; Farin, *Curves and Surfaces for CAGD*, 5th ed.,
//! section 22.2).
use crate::{ParametricSurface, PatchError};
use krpa_core::Interval;
use krpa_core::prelude::*;
use krpa_curve::ParametricCurve;

/// The bilinearly blended Coons patch of four boundary curves,
/// `S(u, v) = (1-v) c0(u) + v c1(u) + (1-u) d0(v) + u d1(v)
///  - [(1-u)(1-v) P00 + u (1-v) P10 + (1-u) v P01 + u v P11]`
/// on `[0, 1]^2` (Farin, eq. 22.3), where `c0` is the boundary `v = 0` (bottom), `c1` the
/// boundary `v = 1` (top), both running in `u`; `d0` the boundary `u = 0` (left) and `d1`
/// the boundary `u = 1` (right), both running in `v`. The corner points are taken from the
/// `u`-curves: `P00 = c0(0)`, `P10 = c0(1)`, `P01 = c1(0)`, `P11 = c1(1)`.
///
/// Each curve's own domain `[a, b]` is mapped affinely onto `[0, 1]` (so derivatives carry
/// the factor `(b - a)^k`). The curves can be of any [`ParametricCurve`] type: the `u`-pair
/// has type `U`, the `v`-pair type `V`. When the corners match exactly the patch reproduces
/// all four boundaries exactly up to rounding.
///
/// ```
/// use krpa_curve::BezierCurve;
/// use krpa_patch::{CoonsPatch, ParametricSurface};
/// let line = |a: [f64; 3], b: [f64; 3]| BezierCurve::new(vec![a, b]).unwrap();
/// let arch = BezierCurve::new(vec![[0.0, 0.0, 0.0], [0.5, 0.0, 1.0], [1.0, 0.0, 0.0]]).unwrap();
/// let top = BezierCurve::new(vec![[0.0, 1.0, 0.0], [0.5, 1.0, 0.0], [1.0, 1.0, 0.0]]).unwrap();
/// let s = CoonsPatch::new(arch, top, line([0.0; 3], [0.0, 1.0, 0.0]),
///     line([1.0, 0.0, 0.0], [1.0, 1.0, 0.0]), 1e-12).unwrap();
/// // Half-way up the arch fades out linearly: z = (1 - v) * 1/2 at u = 1/2.
/// assert_eq!(s.point(0.5, 0.5), [0.5, 0.5, 0.25]);
/// ```
#[derive(Clone, Debug)]
pub struct CoonsPatch<U, V = U> {
    c0: U,
    c1: U,
    d0: V,
    d1: V,
}

fn eval_normalized<C: ParametricCurve>(
    c: &C,
    t: <C::Point as Linear>::Scalar,
    out: &mut [C::Point],
) {
    let dom = c.domain();
    let s = dom.denormalize(t);
    c.derivatives_into(s, out);
    let len = dom.length();
    let mut f = len;
    for o in out.iter_mut().skip(1) {
        *o = o.scale(f);
        f *= len;
    }
}

impl<P, U, V> CoonsPatch<U, V>
where
    P: Euclidean,
    U: ParametricCurve<Point = P>,
    V: ParametricCurve<Point = P>,
{
    /// Builds the patch from the bottom `c0` (`v = 0`), top `c1` (`v = 1`), left `d0`
    /// (`u = 0`) and right `d1` (`u = 1`) boundaries, checking that they meet at the four
    /// corners within `relative_tolerance` times the data scale (the largest distance of a
    /// boundary sample — 9 per curve — from `c0`'s start, or 1 when that is zero).
    ///
    /// # Errors
    /// [`PatchError::IncompatibleCorners`] naming the first corner (0 = (0,0), 1 = (1,0),
    /// 2 = (1,1), 3 = (0,1)) where the two curve ends are farther apart, with that
    /// distance; [`PatchError::InvalidArgument`] for a negative or non-finite tolerance.
    ///
    /// ```
    /// use krpa_curve::BezierCurve;
    /// use krpa_patch::{CoonsPatch, PatchError};
    /// let line = |a: [f64; 2], b: [f64; 2]| BezierCurve::new(vec![a, b]).unwrap();
    /// let e = CoonsPatch::new(line([0.0, 0.0], [1.0, 0.0]), line([0.0, 1.0], [1.0, 1.0]),
    ///     line([0.0, 0.0], [0.0, 1.0]), line([1.0, 0.5], [1.0, 1.0]), 1e-9).unwrap_err();
    /// assert_eq!(e, PatchError::IncompatibleCorners { corner: 1, distance: 0.5 });
    /// ```
    pub fn new(
        c0: U,
        c1: U,
        d0: V,
        d1: V,
        relative_tolerance: P::Scalar,
    ) -> Result<Self, PatchError> {
        if !(relative_tolerance.is_finite() && relative_tolerance >= P::Scalar::zero()) {
            return Err(PatchError::InvalidArgument(format!(
                "the relative tolerance must be finite and non-negative, got {relative_tolerance}"
            )));
        }
        let s = Self { c0, c1, d0, d1 };
        let z = P::Scalar::zero();
        let one = P::Scalar::one();
        let c0 = |t| s.curve_point(0, t);
        let c1 = |t| s.curve_point(1, t);
        let d0 = |t| s.curve_point(2, t);
        let d1 = |t| s.curve_point(3, t);
        let origin = c0(z);
        let mut scale = z;
        for k in 0..=8 {
            let t = P::Scalar::from_usize(k) / P::Scalar::from_usize(8);
            for c in [&c0 as &dyn Fn(P::Scalar) -> P, &c1, &d0, &d1] {
                scale = scale.max(c(t).distance(origin));
            }
        }
        if scale == z || !scale.is_finite() {
            scale = one;
        }
        let tol = relative_tolerance * scale;
        let pairs = [
            (c0(z), d0(z)),
            (c0(one), d1(z)),
            (c1(one), d1(one)),
            (c1(z), d0(one)),
        ];
        for (corner, (a, b)) in pairs.into_iter().enumerate() {
            let distance = a.distance(b);
            if distance.is_nan() || distance > tol {
                return Err(PatchError::IncompatibleCorners {
                    corner,
                    distance: distance.as_f64(),
                });
            }
        }
        Ok(s)
    }
}

impl<P, U, V> CoonsPatch<U, V>
where
    P: Linear,
    U: ParametricCurve<Point = P>,
    V: ParametricCurve<Point = P>,
{
    /// Boundary curve `which` (0 = `c0`, 1 = `c1`, 2 = `d0`, 3 = `d1`) at the normalised
    /// parameter `t` in `[0, 1]`.
    fn curve_point(&self, which: usize, t: P::Scalar) -> P {
        let mut o = [P::zero()];
        match which {
            0 => eval_normalized(&self.c0, t, &mut o),
            1 => eval_normalized(&self.c1, t, &mut o),
            2 => eval_normalized(&self.d0, t, &mut o),
            _ => eval_normalized(&self.d1, t, &mut o),
        }
        o[0]
    }

    /// The four boundaries `(c0, c1, d0, d1)`.
    ///
    /// ```
    /// use krpa_curve::BezierCurve;
    /// use krpa_patch::CoonsPatch;
    /// let l = |a: f64, b: f64| BezierCurve::new(vec![a, b]).unwrap();
    /// let s = CoonsPatch::new(l(0.0, 1.0), l(2.0, 3.0), l(0.0, 2.0), l(1.0, 3.0), 0.0).unwrap();
    /// assert_eq!(s.boundaries().1.control_points(), &[2.0, 3.0]);
    /// ```
    pub fn boundaries(&self) -> (&U, &U, &V, &V) {
        (&self.c0, &self.c1, &self.d0, &self.d1)
    }
}

impl<P, U, V> ParametricSurface for CoonsPatch<U, V>
where
    P: Linear,
    U: ParametricCurve<Point = P>,
    V: ParametricCurve<Point = P>,
{
    type Point = P;

    fn domain(&self) -> (Interval<P::Scalar>, Interval<P::Scalar>) {
        (Interval::unit(), Interval::unit())
    }

    /// Differentiates the formula term by term: the linear blends `1 - t`, `t` have
    /// derivatives `-1`, `1` and then zero, the curves' derivatives come from
    /// [`ParametricCurve::derivatives_into`] scaled by their domain lengths.
    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, d: usize, out: &mut [P]) {
        let unit = Interval::<P::Scalar>::unit();
        let (u, v) = (crate::clamp_nan(&unit, u), crate::clamp_nan(&unit, v));
        let w = d + 1;
        let z = P::Scalar::zero();
        let one = P::Scalar::one();
        for o in out.iter_mut().take(w * w) {
            *o = P::zero();
        }
        let mut c0 = vec![P::zero(); w];
        let mut c1 = vec![P::zero(); w];
        let mut d0 = vec![P::zero(); w];
        let mut d1 = vec![P::zero(); w];
        eval_normalized(&self.c0, u, &mut c0);
        eval_normalized(&self.c1, u, &mut c1);
        eval_normalized(&self.d0, v, &mut d0);
        eval_normalized(&self.d1, v, &mut d1);
        let p00 = self.curve_point(0, z);
        let p10 = self.curve_point(0, one);
        let p01 = self.curve_point(1, z);
        let p11 = self.curve_point(1, one);
        // Derivatives of the blends (1 - t) and t of order k.
        let lo = |t: P::Scalar, k: usize| match k {
            0 => one - t,
            1 => -one,
            _ => z,
        };
        let hi = |t: P::Scalar, k: usize| match k {
            0 => t,
            1 => one,
            _ => z,
        };
        for k in 0..=d {
            for l in 0..=d - k {
                let mut s = c0[k].scale(lo(v, l)).add(c1[k].scale(hi(v, l)));
                s = s.add(d0[l].scale(lo(u, k))).add(d1[l].scale(hi(u, k)));
                let corners = p00
                    .scale(lo(u, k) * lo(v, l))
                    .add(p10.scale(hi(u, k) * lo(v, l)))
                    .add(p01.scale(lo(u, k) * hi(v, l)))
                    .add(p11.scale(hi(u, k) * hi(v, l)));
                out[k * w + l] = s.sub(corners);
            }
        }
    }
}
