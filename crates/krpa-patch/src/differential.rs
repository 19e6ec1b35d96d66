//! Differential geometry of parametric surfaces: normals, the first and second fundamental
//! forms, Gaussian, mean and principal curvatures and principal directions, for every
//! [`ParametricSurface`] with [`Cross`] points.
//!
//! # Conventions
//!
//! The normal is `n = S_u x S_v / |S_u x S_v|` (right-hand rule: counter-clockwise
//! `(u, v)` seen from the side `n` points to). The second fundamental form is taken against
//! this `n` (do Carmo, *Differential Geometry of Curves and Surfaces*, section 3-3):
//! `L = S_uu . n`, `M = S_uv . n`, `N = S_vv . n`, so a sphere with outward normal has
//! principal curvatures `-1/r` and mean curvature `-1/r`, and `K > 0` regardless of the
//! orientation.
use crate::ParametricSurface;
use krpa_core::Linear;
use krpa_core::prelude::*;

/// `a x b / |a x b|`, or `None` when `|a x b| <= 16 eps max(|a|, |b|)^2`: parallel
/// partials, or one of them zero to rounding relative to the other (the parametrisation is
/// singular there; a rational surface's partials at a collapsed edge are rounding noise
/// of that size, in no particular direction).
#[inline]
pub(crate) fn unit_cross<P: Cross>(a: P, b: P) -> Option<P> {
    let c = a.cross(b);
    let n2 = c.norm_squared();
    let tol = P::Scalar::EPSILON_REL * P::Scalar::from_f64(16.0);
    let m = a.norm_squared().max(b.norm_squared());
    if n2 > tol * tol * m * m && n2.is_finite() {
        Some(c.scale(n2.sqrt().recip()))
    } else {
        None
    }
}

/// The unit normal `S_u x S_v / |S_u x S_v|` at `(u, v)` (clamped), with a defined value
/// where the parametrisation is singular.
///
/// Where `|S_u x S_v| <= 16 eps max(|S_u|, |S_v|)^2` — a collapsed edge such as the pole of a
/// surface of revolution, or a degenerate corner — the normal is the limit of the normals
/// approached along the diagonal towards the domain's centre, `(u, v) + h (s_u, s_v)` with
/// `s_u, s_v = +-1` pointing inwards (`+1` at the centre). To first order in `h` that limit
/// is the direction of `(s_u S_uu + s_v S_uv) x S_v + S_u x (s_u S_uv + s_v S_vv)`; when
/// this vanishes too, the normal at the neighbouring point `h = 1e-4` of each domain length
/// inwards is used. `None` when even that is undefined (a surface collapsed to a curve or
/// point).
///
/// ```
/// use glam::DVec3;
/// use krpa_patch::{BSplineSurface, surface_normal};
/// // A triangle as a bilinear patch with the edge u = 0 collapsed to the origin.
/// let pts = vec![DVec3::ZERO, DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0)];
/// let s = BSplineSurface::clamped_uniform(pts, 2, 2, 1, 1).unwrap();
/// assert_eq!(surface_normal(&s, 0.5, 0.5), Some(DVec3::Z));
/// // At the collapsed edge S_v = 0, and the limit is still +z.
/// let n = surface_normal(&s, 0.0, 0.3).unwrap();
/// assert!((n - DVec3::Z).length() < 1e-15);
/// ```
pub fn surface_normal<S>(
    s: &S,
    u: <S::Point as Linear>::Scalar,
    v: <S::Point as Linear>::Scalar,
) -> Option<S::Point>
where
    S: ParametricSurface + ?Sized,
    S::Point: Cross,
{
    let (du, dv) = s.domain();
    let (u, v) = (crate::clamp_nan(&du, u), crate::clamp_nan(&dv, v));
    let (_, su, sv) = s.point_and_partials(u, v);
    if let Some(n) = unit_cross(su, sv) {
        return Some(n);
    }
    let one = <S::Point as Linear>::Scalar::one();
    let half = <S::Point as Linear>::Scalar::from_f64(0.5);
    let sgn = |t: <S::Point as Linear>::Scalar, lo, hi| {
        if t <= (lo + hi) * half { one } else { -one }
    };
    let (gu, gv) = (sgn(u, du.lo(), du.hi()), sgn(v, dv.lo(), dv.hi()));
    let mut d = [S::Point::zero(); 9];
    s.derivatives_into(u, v, 2, &mut d);
    // Layout out[k * 3 + l].
    let (suu, suv, svv) = (d[6], d[4], d[2]);
    let a = suu.scale(gu).add(suv.scale(gv));
    let b = suv.scale(gu).add(svv.scale(gv));
    let first = a.cross(sv).add(su.cross(b));
    let scale = (suu.norm() + suv.norm() + svv.norm()) * (su.norm() + sv.norm());
    let tol =
        <S::Point as Linear>::Scalar::EPSILON_REL * <S::Point as Linear>::Scalar::from_f64(64.0);
    if first.norm() > tol * scale
        && let Some(n) = first.normalized()
    {
        return Some(n);
    }
    let h = <S::Point as Linear>::Scalar::from_f64(1e-4);
    let (u2, v2) = (u + gu * h * du.length(), v + gv * h * dv.length());
    let (_, su, sv) = s.point_and_partials(u2, v2);
    unit_cross(su, sv)
}

/// The coefficients of the first (`E, F, G`) and second (`L, M, N`) fundamental forms at a
/// point: `E = S_u . S_u`, `F = S_u . S_v`, `G = S_v . S_v`, `L = S_uu . n`,
/// `M = S_uv . n`, `N = S_vv . n` with `n` the unit normal of [`surface_normal`]
/// (do Carmo, sections 2-5 and 3-3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FundamentalForms<S> {
    /// `E = S_u . S_u`.
    pub e: S,
    /// `F = S_u . S_v`.
    pub f: S,
    /// `G = S_v . S_v`.
    pub g: S,
    /// `L = S_uu . n`.
    pub l: S,
    /// `M = S_uv . n`.
    pub m: S,
    /// `N = S_vv . n`.
    pub n: S,
}

/// The first and second fundamental forms at `(u, v)` (clamped).
///
/// Returns `None` where the surface is singular (`EG - F^2` vanishes to rounding, or no
/// normal is defined): there the forms do not describe the surface's metric.
///
/// ```
/// use glam::DVec3;
/// use krpa_patch::{BSplineSurface, fundamental_forms};
/// // The plane z = 0 scaled by 2 in u: E = 4, F = 0, G = 1, II = 0.
/// let pts = vec![DVec3::ZERO, DVec3::Y, DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 0.0)];
/// let s = BSplineSurface::clamped_uniform(pts, 2, 2, 1, 1).unwrap();
/// let f = fundamental_forms(&s, 0.3, 0.6).unwrap();
/// assert_eq!((f.e, f.f, f.g, f.l, f.m, f.n), (4.0, 0.0, 1.0, 0.0, 0.0, 0.0));
/// ```
pub fn fundamental_forms<S>(
    s: &S,
    u: <S::Point as Linear>::Scalar,
    v: <S::Point as Linear>::Scalar,
) -> Option<FundamentalForms<<S::Point as Linear>::Scalar>>
where
    S: ParametricSurface + ?Sized,
    S::Point: Cross,
{
    let mut d = [S::Point::zero(); 9];
    s.derivatives_into(u, v, 2, &mut d);
    let (su, sv, suu, suv, svv) = (d[3], d[1], d[6], d[4], d[2]);
    let n = unit_cross(su, sv)?;
    let (e, f, g) = (su.dot(su), su.dot(sv), sv.dot(sv));
    let det = e * g - f * f;
    let tol =
        <S::Point as Linear>::Scalar::EPSILON_REL * <S::Point as Linear>::Scalar::from_f64(64.0);
    if det.is_nan() || det <= tol * e * g {
        return None;
    }
    Some(FundamentalForms {
        e,
        f,
        g,
        l: suu.dot(n),
        m: suv.dot(n),
        n: svv.dot(n),
    })
}

fn one_of<P: Linear>() -> P::Scalar {
    P::Scalar::one()
}

/// Curvatures at a point of a surface (do Carmo, section 3-3, with the orientation of
/// [`surface_normal`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceCurvature<P: Linear> {
    /// Gaussian curvature `K = (LN - M^2) / (EG - F^2) = k1 k2`.
    pub gaussian: P::Scalar,
    /// Mean curvature `H = (EN - 2FM + GL) / (2 (EG - F^2)) = (k1 + k2) / 2`.
    pub mean: P::Scalar,
    /// The larger principal curvature `k1 = H + sqrt(H^2 - K)`.
    pub k1: P::Scalar,
    /// The smaller principal curvature `k2 = H - sqrt(H^2 - K)`.
    pub k2: P::Scalar,
    /// The unit principal direction of `k1` (a tangent vector in space).
    pub dir1: P,
    /// The unit principal direction of `k2`, `n x dir1`.
    pub dir2: P,
    /// The unit normal the signs refer to.
    pub normal: P,
}

/// Gaussian, mean and principal curvatures and principal directions at `(u, v)`.
///
/// `k1 >= k2` are the eigenvalues of the shape operator `I^{-1} II`; `dir1` is the
/// eigenvector `a S_u + b S_v` of `k1` with `(L - k1 E) a + (M - k1 F) b = 0` (the better
/// conditioned of the two equivalent rows), normalised, and `dir2 = n x dir1`. At an
/// umbilic (`k1 = k2` to rounding) every direction is principal and `dir1` is `S_u`
/// normalised. The sign of `dir1` is fixed by `dir1 . S_u > 0` (or `dir1 . S_v > 0` when
/// `dir1` is orthogonal to `S_u`). The discriminant `H^2 - K` is clamped at zero against rounding.
///
/// Returns `None` where [`fundamental_forms`] does.
///
/// ```
/// use glam::DVec3;
/// use krpa_patch::{BSplineSurface, surface_curvature};
/// // The parabolic cylinder z = x^2 (degree 2 in u, 1 in v): k1 = 2 at x = 0 in the
/// // x-direction with normal +z, k2 = 0.
/// let pts = vec![
///     DVec3::new(-1.0, 0.0, 1.0), DVec3::new(-1.0, 1.0, 1.0),
///     DVec3::new(0.0, 0.0, -1.0), DVec3::new(0.0, 1.0, -1.0),
///     DVec3::new(1.0, 0.0, 1.0), DVec3::new(1.0, 1.0, 1.0),
/// ];
/// let s = BSplineSurface::clamped_uniform(pts, 3, 2, 2, 1).unwrap();
/// let c = surface_curvature(&s, 0.5, 0.5).unwrap();
/// assert!((c.k1 - 2.0).abs() < 1e-12 && c.k2.abs() < 1e-12 && c.gaussian.abs() < 1e-12);
/// assert!((c.dir1 - DVec3::X).length() < 1e-12);
/// ```
pub fn surface_curvature<S>(
    s: &S,
    u: <S::Point as Linear>::Scalar,
    v: <S::Point as Linear>::Scalar,
) -> Option<SurfaceCurvature<S::Point>>
where
    S: ParametricSurface + ?Sized,
    S::Point: Cross,
{
    let ff = fundamental_forms(s, u, v)?;
    let (_, su, sv) = s.point_and_partials(u, v);
    let normal = unit_cross(su, sv)?;
    let FundamentalForms { e, f, g, l, m, n } = ff;
    let two = <S::Point as Linear>::Scalar::from_f64(2.0);
    let det = e * g - f * f;
    let gaussian = (l * n - m * m) / det;
    let mean = (e * n - two * f * m + g * l) / (two * det);
    let disc = (mean * mean - gaussian).max(<S::Point as Linear>::Scalar::zero());
    let root = disc.sqrt();
    let (k1, k2) = (mean + root, mean - root);
    // Eigenvector of k1 from the better conditioned row of (II - k I) x = 0.
    let (r1a, r1b) = (l - k1 * e, m - k1 * f);
    let (r2a, r2b) = (m - k1 * f, n - k1 * g);
    let n1 = r1a.abs() + r1b.abs();
    let n2 = r2a.abs() + r2b.abs();
    let scale = (l.abs() + m.abs() + n.abs()) + (k1.abs() * (e + f.abs() + g));
    let tol =
        <S::Point as Linear>::Scalar::EPSILON_REL * <S::Point as Linear>::Scalar::from_f64(1e4);
    let tangent = if n1.max(n2) <= tol * scale {
        su
    } else if n1 >= n2 {
        su.scale(-r1b).add(sv.scale(r1a))
    } else {
        su.scale(r2b).add(sv.scale(-r2a))
    };
    let mut dir1 = tangent.normalized()?;
    // Fix the sign: dir1 . S_u > 0, or dir1 . S_v > 0 when dir1 is orthogonal to S_u.
    let zero = <S::Point as Linear>::Scalar::zero();
    let along = dir1.dot(su);
    if along < zero || (along == zero && dir1.dot(sv) < zero) {
        dir1 = dir1.scale(-one_of::<S::Point>());
    }
    let dir2 = normal.cross(dir1);
    Some(SurfaceCurvature {
        gaussian,
        mean,
        k1,
        k2,
        dir1,
        dir2,
        normal,
    })
}
