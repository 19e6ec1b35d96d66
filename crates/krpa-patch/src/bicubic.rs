//! The bicubic patch in matrix form `Q(u, v) = U M_u G M_v^T V^T` for any cubic basis
//! matrices (Foley, van Dam, Feiner, Hughes, *Computer Graphics: Principles and Practice*,
//! 2nd ed., section 11.3; Ferguson, "Multivariable curve interpolation", J. ACM 11, 1964).
//!
//! The conventions are those of [`krpa_basis::Mat4`]: `U = [u^3, u^2, u, 1]`, row `r` of
//! `M` multiplies `u^(3 - r)`, and the geometry matrix `G` is a 4x4 grid of points with
//! `G[i][j]` the entry paired with column `i` of `M_u` and column `j` of `M_v` (so `i` runs
//! along `u`, as for [`BezierSurface`](crate::BezierSurface)).
#![allow(clippy::needless_range_loop)]

use crate::ParametricSurface;
use krpa_basis::{Mat4, bezier_matrix, bspline_matrix, hermite_matrix};
use krpa_core::Interval;
use krpa_core::prelude::*;

/// A bicubic patch `Q(u, v) = U M_u G M_v^T V^T` on `[0, 1]^2`, also stored with its
/// power-basis coefficient matrix `C = M_u G M_v^T` (`Q(u, v) = sum_rs u^(3-r) v^(3-s)
/// C[r][s]`). Every partial replaces `U` or `V` by its derivative
/// (`U' = [3u^2, 2u, 1, 0]`, `U'' = [6u, 2, 0, 0]`, `U''' = [6, 0, 0, 0]`).
///
/// With the Bezier matrix and `G` the control points it is the bicubic
/// [`BezierSurface`](crate::BezierSurface); with the uniform B-spline matrix and `G` a 4x4
/// window of de Boor points it is one span of a uniform bicubic B-spline surface; with the
/// Hermite matrix it is the Ferguson / Hermite patch of [`ferguson`](Self::ferguson).
/// Trait evaluation clamps `(u, v)` into the unit square.
///
/// ```
/// use krpa_patch::{BicubicPatch, ParametricSurface};
/// // Bezier form: all control points 1 except G[3][3] = 9 gives Q(1, 1) = 9.
/// let mut g = [[1.0_f64; 4]; 4];
/// g[3][3] = 9.0;
/// let q = BicubicPatch::bezier(g);
/// assert_eq!(q.point(1.0, 1.0), 9.0);
/// assert_eq!(q.point(0.0, 0.0), 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BicubicPatch<P: Linear> {
    mu: Mat4<P::Scalar>,
    mv: Mat4<P::Scalar>,
    g: [[P; 4]; 4],
    c: [[P; 4]; 4],
}

/// `d^k/dt^k [t^3, t^2, t, 1]`.
fn power_ders<S: Real>(t: S, k: usize) -> [S; 4] {
    let z = S::zero();
    let one = S::one();
    let two = S::from_f64(2.0);
    let three = S::from_f64(3.0);
    let six = S::from_f64(6.0);
    match k {
        0 => [t * t * t, t * t, t, one],
        1 => [three * t * t, two * t, one, z],
        2 => [six * t, two, z, z],
        3 => [six, z, z, z],
        _ => [z; 4],
    }
}

impl<P: Linear> BicubicPatch<P> {
    /// The patch `U M G M^T V^T` with the same basis matrix in both directions.
    ///
    /// ```
    /// use krpa_basis::bezier_matrix;
    /// use krpa_patch::{BicubicPatch, ParametricSurface};
    /// let q = BicubicPatch::new(bezier_matrix(), [[2.0_f64; 4]; 4]);
    /// assert!((q.point(0.3, 0.4) - 2.0).abs() < 1e-15);
    /// ```
    pub fn new(m: Mat4<P::Scalar>, g: [[P; 4]; 4]) -> Self {
        Self::with_matrices(m, m, g)
    }

    /// The patch `U M_u G M_v^T V^T` with different basis matrices in `u` and `v`.
    ///
    /// ```
    /// use krpa_basis::{bezier_matrix, bspline_matrix};
    /// use krpa_patch::{BicubicPatch, ParametricSurface};
    /// let q = BicubicPatch::with_matrices(bezier_matrix(), bspline_matrix(), [[1.0_f64; 4]; 4]);
    /// assert!((q.point(0.5, 0.5) - 1.0).abs() < 1e-15);
    /// ```
    pub fn with_matrices(mu: Mat4<P::Scalar>, mv: Mat4<P::Scalar>, g: [[P; 4]; 4]) -> Self {
        let mut c = [[P::zero(); 4]; 4];
        for r in 0..4 {
            for s in 0..4 {
                let mut acc = P::zero();
                for (i, gi) in g.iter().enumerate() {
                    for (j, gij) in gi.iter().enumerate() {
                        acc = acc.add_scaled(*gij, mu[r][i] * mv[s][j]);
                    }
                }
                c[r][s] = acc;
            }
        }
        Self { mu, mv, g, c }
    }

    /// The bicubic Bezier patch with control points `g[i][j]` (Bezier matrix, Foley et al.
    /// eq. 11.28).
    ///
    /// ```
    /// use krpa_patch::{BicubicPatch, ParametricSurface};
    /// let q = BicubicPatch::bezier([[0.0_f64, 1.0, 2.0, 3.0]; 4]);
    /// assert!((q.point(0.2, 0.5) - 1.5).abs() < 1e-15);
    /// ```
    pub fn bezier(g: [[P; 4]; 4]) -> Self {
        Self::new(bezier_matrix(), g)
    }

    /// One span of the uniform bicubic B-spline surface over the 4x4 window `g` of de
    /// Boor points (uniform B-spline matrix, Foley et al. eq. 11.34).
    ///
    /// ```
    /// use krpa_patch::{BicubicPatch, ParametricSurface};
    /// // Reproduces linear data: de Boor points i + j give Q = (u + 1) + (v + 1).
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i + j) as f64));
    /// let q = BicubicPatch::uniform_bspline(g);
    /// assert!((q.point(0.25, 0.5) - 2.75).abs() < 1e-14);
    /// ```
    pub fn uniform_bspline(g: [[P; 4]; 4]) -> Self {
        Self::new(bspline_matrix(), g)
    }

    /// The Ferguson (bicubic Hermite) patch from its corner data, indexed `[i][j]` for the
    /// corner `(u, v) = (i, j)`: the points `Q`, the `u`-tangents `Q_u`, the `v`-tangents
    /// `Q_v` and the twist vectors `Q_uv` (Ferguson 1964 uses zero twists; Coons' bicubic
    /// form takes them as data). The geometry matrix for the Hermite matrix is
    /// `[[Q00, Q01, Qv00, Qv01], [Q10, Q11, Qv10, Qv11], [Qu00, Qu01, Quv00, Quv01],
    /// [Qu10, Qu11, Quv10, Quv11]]` (Foley et al., section 11.3.1).
    ///
    /// ```
    /// use krpa_patch::{BicubicPatch, ParametricSurface};
    /// let p = [[[0.0_f64, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]];
    /// let du = [[[1.0, 0.0]; 2]; 2];
    /// let dv = [[[0.0, 1.0]; 2]; 2];
    /// let q = BicubicPatch::ferguson(p, du, dv, [[[0.0; 2]; 2]; 2]);
    /// // The identity map of the unit square.
    /// let x = q.point(0.3, 0.8);
    /// assert!((x[0] - 0.3).abs() < 1e-15 && (x[1] - 0.8).abs() < 1e-15);
    /// assert_eq!(q.partial_u(1.0, 1.0), [1.0, 0.0]);
    /// ```
    pub fn ferguson(
        points: [[P; 2]; 2],
        du: [[P; 2]; 2],
        dv: [[P; 2]; 2],
        twists: [[P; 2]; 2],
    ) -> Self {
        let g = [
            [points[0][0], points[0][1], dv[0][0], dv[0][1]],
            [points[1][0], points[1][1], dv[1][0], dv[1][1]],
            [du[0][0], du[0][1], twists[0][0], twists[0][1]],
            [du[1][0], du[1][1], twists[1][0], twists[1][1]],
        ];
        Self::new(hermite_matrix(), g)
    }

    /// The geometry matrix `G`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert_eq!(q.geometry()[3][3], 1.0);
    /// ```
    pub fn geometry(&self) -> &[[P; 4]; 4] {
        &self.g
    }
    /// The basis matrices `(M_u, M_v)`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert_eq!(q.matrices().0, &krpa_basis::bezier_matrix::<f64>());
    /// ```
    pub fn matrices(&self) -> (&Mat4<P::Scalar>, &Mat4<P::Scalar>) {
        (&self.mu, &self.mv)
    }
    /// The power-basis coefficient matrix `C = M_u G M_v^T`: `C[r][s]` multiplies
    /// `u^(3-r) v^(3-s)`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// // Q = u v in Bezier form has the single coefficient C[2][2] (u^1 v^1) = 1.
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let c = BicubicPatch::bezier(g).coefficients();
    /// assert!((c[2][2] - 1.0).abs() < 1e-14 && c[0][0].abs() < 1e-14 && c[3][3].abs() < 1e-15);
    /// ```
    pub fn coefficients(&self) -> [[P; 4]; 4] {
        self.c
    }

    /// `d^(k+l) Q / du^k dv^l` at `(u, v)`, not clamped: `(U^(k) M_u) G (V^(l) M_v)^T`,
    /// the blending weights applied to the geometry (more accurate than summing the power
    /// coefficients of [`coefficients`](Self::coefficients): at the corners of a Hermite
    /// or Bezier patch the weights are exact).
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert!((q.partial(0.5, 0.25, 1, 1) - 1.0).abs() < 1e-14);
    /// assert_eq!(q.partial(0.5, 0.25, 4, 0), 0.0);
    /// ```
    pub fn partial(&self, u: P::Scalar, v: P::Scalar, k: usize, l: usize) -> P {
        let pu = power_ders(u, k);
        let pv = power_ders(v, l);
        let z = P::Scalar::zero();
        let mut a = [z; 4];
        let mut b = [z; 4];
        for r in 0..4 {
            for c in 0..4 {
                a[c] += pu[r] * self.mu[r][c];
                b[c] += pv[r] * self.mv[r][c];
            }
        }
        let mut s = P::zero();
        for (row, &ai) in self.g.iter().zip(&a) {
            let mut t = P::zero();
            for (g, &bj) in row.iter().zip(&b) {
                t = t.add_scaled(*g, bj);
            }
            s = s.add_scaled(t, ai);
        }
        s
    }

    /// `Q_u = U' M_u G M_v^T V^T`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert!((q.partial_u(0.3, 0.6) - 0.6).abs() < 1e-14);
    /// ```
    pub fn partial_u(&self, u: P::Scalar, v: P::Scalar) -> P {
        self.partial(u, v, 1, 0)
    }
    /// `Q_v = U M_u G M_v^T V'^T`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert!((q.partial_v(0.3, 0.6) - 0.3).abs() < 1e-14);
    /// ```
    pub fn partial_v(&self, u: P::Scalar, v: P::Scalar) -> P {
        self.partial(u, v, 0, 1)
    }
    /// The twist `Q_uv = U' M_u G M_v^T V'^T`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert!((q.partial_uv(0.3, 0.6) - 1.0).abs() < 1e-14);
    /// ```
    pub fn partial_uv(&self, u: P::Scalar, v: P::Scalar) -> P {
        self.partial(u, v, 1, 1)
    }
    /// `Q_uu = U'' M_u G M_v^T V^T`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert!(q.partial_uu(0.3, 0.6).abs() < 1e-14);
    /// ```
    pub fn partial_uu(&self, u: P::Scalar, v: P::Scalar) -> P {
        self.partial(u, v, 2, 0)
    }
    /// `Q_vv = U M_u G M_v^T V''^T`.
    ///
    /// ```
    /// use krpa_patch::BicubicPatch;
    /// let g = std::array::from_fn(|i| std::array::from_fn(|j| (i * j) as f64 / 9.0));
    /// let q = BicubicPatch::bezier(g); // Q = u v
    /// assert!(q.partial_vv(0.3, 0.6).abs() < 1e-14);
    /// ```
    pub fn partial_vv(&self, u: P::Scalar, v: P::Scalar) -> P {
        self.partial(u, v, 0, 2)
    }
}

impl<P: Linear> ParametricSurface for BicubicPatch<P> {
    type Point = P;

    fn domain(&self) -> (Interval<P::Scalar>, Interval<P::Scalar>) {
        (Interval::unit(), Interval::unit())
    }

    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, d: usize, out: &mut [P]) {
        let unit = Interval::<P::Scalar>::unit();
        let (u, v) = (crate::clamp_nan(&unit, u), crate::clamp_nan(&unit, v));
        let w = d + 1;
        for o in out.iter_mut().take(w * w) {
            *o = P::zero();
        }
        for k in 0..=d.min(3) {
            for l in 0..=(d - k).min(3) {
                out[k * w + l] = self.partial(u, v, k, l);
            }
        }
    }
}
