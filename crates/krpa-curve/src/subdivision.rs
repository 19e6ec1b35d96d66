//! Curve subdivision of control polygons: Chaikin corner cutting, Lane-Riesenfeld of any
//! degree, the cubic B-spline rule (binary and ternary), and the interpolating 4-point
//! scheme.
//!
//! Every rule forms affine combinations only (weights summing to one), so the schemes work
//! for any [`Linear`] point type and commute with affine maps. A polygon is either
//! [`PolygonKind::Open`] (a sequence with two ends) or [`PolygonKind::Closed`] (the last
//! point is joined to the first; the first point is not repeated at the end). Each function
//! applies `levels` rounds at once; `levels == 0` returns a copy.
//!
//! # The B-spline schemes and their ends
//!
//! Chaikin, the cubic rule and Lane-Riesenfeld of degree `d` are knot insertion at all
//! midpoints of a uniform B-spline of degree `d` (2 for Chaikin, 3 for the cubic rule): the
//! refined polygon is the control polygon of the *same* curve, and the polygons converge to
//! it. For a closed polygon of `n` points that curve is the periodic uniform B-spline; for
//! an open polygon it is the uniform (unclamped) B-spline with knots `0, 1, ..., n + d` on
//! its domain `[d, n]`. The open rules simply drop the points that would need a neighbour
//! beyond an end, so an open polygon of `n` points becomes `2 n - d` points, and the limit
//! starts near (not at) the first control point; for Chaikin it starts at the midpoint of
//! the first edge. A closed polygon of `n` points becomes `2 n` points.
//!
//! Reference: Chaikin, "An algorithm for high-speed curve generation", *Computer Graphics
//! and Image Processing* 3, 1974; Lane and Riesenfeld, "A theoretical development for the
//! computer generation and display of piecewise polynomial surfaces", *IEEE PAMI* 2(1),
//! 1980; Warren and Weimer, *Subdivision Methods for Geometric Design*, chapter 2.
//!
//! # The 4-point scheme and its ends
//!
//! The 4-point scheme (Dyn, Levin and Gregory, "A 4-point interpolatory subdivision scheme
//! for curve design", *Computer Aided Geometric Design* 4, 1987) keeps every old point and
//! inserts `(1/2 + w)(p_i + p_{i+1}) - w (p_{i-1} + p_{i+2})` on each edge; the limit is
//! `C^1` for `0 < w < (sqrt 5 - 1) / 8`, and `w = 1/16` reproduces cubic polynomials. For an
//! open polygon the missing neighbours of the first and last edge are the linearly
//! extrapolated ghost points `p_{-1} = 2 p_0 - p_1` and `p_n = 2 p_{n-1} - p_{n-2}`, so the
//! ends are kept and straight end pieces stay straight; an open polygon of `n` points
//! becomes `2 n - 1` points.

use crate::CurveError;
use krpa_core::prelude::*;

/// Whether a control polygon is open or closed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PolygonKind {
    /// A sequence `p_0, ..., p_{n-1}` with two ends.
    Open,
    /// A closed loop: `p_{n-1}` is joined to `p_0`, which is not repeated.
    Closed,
}

/// The tension `w = 1/16` of the classical 4-point scheme, which reproduces cubics.
pub const FOUR_POINT_DEFAULT_TENSION: f64 = 1.0 / 16.0;

/// The number of points after `levels` rounds of a rule that maps `n` points to
/// `2 n - drop` (open) or `2 n` (closed), or an error when it would not fit in memory.
fn output_len<P>(
    n: usize,
    drop: usize,
    kind: PolygonKind,
    levels: usize,
) -> Result<usize, CurveError> {
    output_len_of::<P>(n, 2, drop, kind, levels)
}

/// [`output_len`] for a rule of arity `arity` (`arity n - drop` points from `n`).
fn output_len_of<P>(
    n: usize,
    arity: usize,
    drop: usize,
    kind: PolygonKind,
    levels: usize,
) -> Result<usize, CurveError> {
    let limit = (isize::MAX as usize) / core::mem::size_of::<P>().max(1);
    let mut m = n;
    for _ in 0..levels {
        m = m
            .checked_mul(arity)
            .and_then(|x| match kind {
                PolygonKind::Open => x.checked_sub(drop),
                PolygonKind::Closed => Some(x),
            })
            .filter(|&x| x <= limit)
            .ok_or_else(|| {
                CurveError::InvalidArgument(format!(
                    "{levels} subdivision levels of {n} points would exceed the addressable memory"
                ))
            })?;
    }
    Ok(m)
}

fn check_count(
    what: &'static str,
    n: usize,
    kind: PolygonKind,
    open_needed: usize,
) -> Result<(), CurveError> {
    let needed = match kind {
        PolygonKind::Open => open_needed,
        PolygonKind::Closed => 3,
    };
    if n < needed {
        return Err(CurveError::TooFewPoints {
            what,
            needed,
            got: n,
        });
    }
    Ok(())
}

/// The most averaging steps `degree x output points x levels` of [`lane_riesenfeld`].
const MAX_AVERAGING_STEPS: usize = 1 << 32;

fn half<S: Real>() -> S {
    S::from_f64(0.5)
}

/// One Lane-Riesenfeld round: doubling, then `d` rounds of midpoint averaging.
/// `levels` rounds of `round(cur, next)` from `points`, each writing the next polygon into
/// the (cleared) `next`; both buffers are allocated once with capacity `len`.
fn refine_levels<P: Linear>(
    points: &[P],
    len: usize,
    levels: usize,
    mut round: impl FnMut(&[P], &mut Vec<P>),
) -> Vec<P> {
    let mut cur = Vec::with_capacity(len);
    cur.extend_from_slice(points);
    let mut next = Vec::with_capacity(len);
    for _ in 0..levels {
        next.clear();
        round(&cur, &mut next);
        core::mem::swap(&mut cur, &mut next);
    }
    cur
}

fn lr_round<P: Linear>(points: &[P], kind: PolygonKind, degree: usize, out: &mut Vec<P>) {
    out.clear();
    for p in points {
        out.push(*p);
        out.push(*p);
    }
    let h = half::<P::Scalar>();
    for _ in 0..degree {
        let m = out.len();
        match kind {
            PolygonKind::Open => {
                for i in 0..m - 1 {
                    out[i] = out[i].add(out[i + 1]).scale(h);
                }
                out.pop();
            }
            PolygonKind::Closed => {
                let first = out[0];
                for i in 0..m - 1 {
                    out[i] = out[i].add(out[i + 1]).scale(h);
                }
                out[m - 1] = out[m - 1].add(first).scale(h);
            }
        }
    }
}

/// Lane-Riesenfeld subdivision of degree `d >= 1`, `levels` times. One round doubles every
/// point (`p_0, p_0, p_1, p_1, ...`) and then replaces the sequence `d` times by the
/// midpoints of consecutive entries (cyclically for a closed polygon). The limit is the
/// uniform B-spline of degree `d` of the polygon (see the module docs for the ends):
/// degree 1 inserts edge midpoints, degree 2 is Chaikin's rule, degree 3 the cubic rule.
///
/// An open polygon of `n` points becomes `2 n - d`; a closed one `2 n`, where entry `j` of
/// the result is the `j`-th midpoint of the last averaging round (for `d = 3`: the edge
/// point of edge `(0, 1)`, the vertex point of `p_1`, the edge point of `(1, 2)`, ...).
///
/// Errors: [`CurveError::InvalidDegree`] when `degree == 0` or, for an open polygon,
/// `n < degree + 1`; [`CurveError::TooFewPoints`] for a closed polygon of fewer than 3
/// points; [`CurveError::InvalidArgument`] when the result would not fit in memory, or the
/// `degree x points x levels` averaging steps exceed 2^32 (closed polygons take any
/// degree, so this bounds the time).
///
/// Reference: Lane and Riesenfeld, *IEEE PAMI* 2(1), 1980.
///
/// ```
/// use krpa_curve::{PolygonKind, lane_riesenfeld};
/// let p = [[0.0_f64, 0.0], [4.0, 0.0], [4.0, 4.0]];
/// // Degree 1 inserts the midpoints.
/// let r = lane_riesenfeld(&p, PolygonKind::Open, 1, 1).unwrap();
/// assert_eq!(r, vec![[0.0, 0.0], [2.0, 0.0], [4.0, 0.0], [4.0, 2.0], [4.0, 4.0]]);
/// ```
pub fn lane_riesenfeld<P: Linear>(
    points: &[P],
    kind: PolygonKind,
    degree: usize,
    levels: usize,
) -> Result<Vec<P>, CurveError> {
    let n = points.len();
    if degree == 0 || (kind == PolygonKind::Open && n <= degree) {
        return Err(CurveError::InvalidDegree { degree, points: n });
    }
    check_count(
        "Lane-Riesenfeld subdivision",
        n,
        kind,
        degree.saturating_add(1),
    )?;
    let len = output_len::<P>(n, degree, kind, levels)?;
    // Each level makes `degree` averaging passes over at most `2 len` points: a closed
    // polygon takes any degree, so bound the work instead (usize::MAX passes never end).
    if degree.saturating_mul(len).saturating_mul(levels) > MAX_AVERAGING_STEPS {
        return Err(CurveError::InvalidArgument(format!(
            "Lane-Riesenfeld subdivision of degree {degree} to {len} points in {levels} levels would take more than {MAX_AVERAGING_STEPS} averaging steps"
        )));
    }
    Ok(refine_levels(points, len, levels, |cur, next| {
        lr_round(cur, kind, degree, next);
    }))
}

/// Chaikin's corner cutting, `levels` times: every edge `(p_i, p_{i+1})` is replaced by the
/// two points `3/4 p_i + 1/4 p_{i+1}` and `1/4 p_i + 3/4 p_{i+1}`, in order (for a closed
/// polygon the edge `(p_{n-1}, p_0)` too). The limit is the uniform quadratic B-spline of
/// the polygon; an open polygon loses its end points (the limit starts at the midpoint of
/// the first edge). The same as [`lane_riesenfeld`] with degree 2.
///
/// Errors: [`CurveError::TooFewPoints`] for fewer than 3 points (open or closed);
/// [`CurveError::InvalidArgument`] when the result would not fit in memory.
///
/// Reference: Chaikin, *Computer Graphics and Image Processing* 3, 1974.
///
/// ```
/// use krpa_curve::{PolygonKind, chaikin};
/// let p = [[0.0_f64, 0.0], [4.0, 0.0], [4.0, 4.0]];
/// let r = chaikin(&p, PolygonKind::Open, 1).unwrap();
/// assert_eq!(r, vec![[1.0, 0.0], [3.0, 0.0], [4.0, 1.0], [4.0, 3.0]]);
/// ```
pub fn chaikin<P: Linear>(
    points: &[P],
    kind: PolygonKind,
    levels: usize,
) -> Result<Vec<P>, CurveError> {
    let n = points.len();
    check_count("Chaikin subdivision", n, kind, 3)?;
    let len = output_len::<P>(n, 2, kind, levels)?;
    let q = P::Scalar::from_f64(0.25);
    let tq = P::Scalar::from_f64(0.75);
    Ok(refine_levels(points, len, levels, |cur, next| {
        let m = cur.len();
        let edges = match kind {
            PolygonKind::Open => m - 1,
            PolygonKind::Closed => m,
        };
        for i in 0..edges {
            let (a, b) = (cur[i], cur[(i + 1) % m]);
            next.push(a.scale(tq).add(b.scale(q)));
            next.push(a.scale(q).add(b.scale(tq)));
        }
    }))
}

/// The cubic B-spline rule, `levels` times: the vertex point of `p_i` is
/// `1/8 p_{i-1} + 3/4 p_i + 1/8 p_{i+1}` and the edge point of `(p_i, p_{i+1})` is
/// `1/2 p_i + 1/2 p_{i+1}`. The output alternates edge and vertex points starting with the
/// edge point of `(p_0, p_1)`: open `e_0, v_1, e_1, ..., v_{n-2}, e_{n-2}` (`2 n - 3`
/// points; the end vertices have no vertex point), closed `e_0, v_1, ..., e_{n-1}, v_0`
/// (`2 n` points). The limit is the uniform cubic B-spline of the polygon; the result equals
/// [`lane_riesenfeld`] with degree 3.
///
/// Errors: [`CurveError::TooFewPoints`] for an open polygon of fewer than 4 or a closed one
/// of fewer than 3 points; [`CurveError::InvalidArgument`] when the result would not fit in
/// memory.
///
/// Reference: Lane and Riesenfeld, 1980; Warren and Weimer, *Subdivision Methods for
/// Geometric Design*, section 2.1.
///
/// ```
/// use krpa_curve::{PolygonKind, cubic_bspline_subdivision};
/// let p = [[0.0_f64, 0.0], [8.0, 0.0], [8.0, 8.0], [0.0, 8.0]];
/// let r = cubic_bspline_subdivision(&p, PolygonKind::Open, 1).unwrap();
/// assert_eq!(r, vec![[4.0, 0.0], [7.0, 1.0], [8.0, 4.0], [7.0, 7.0], [4.0, 8.0]]);
/// ```
pub fn cubic_bspline_subdivision<P: Linear>(
    points: &[P],
    kind: PolygonKind,
    levels: usize,
) -> Result<Vec<P>, CurveError> {
    let n = points.len();
    check_count("cubic B-spline subdivision", n, kind, 4)?;
    let len = output_len::<P>(n, 3, kind, levels)?;
    let h = half::<P::Scalar>();
    let eighth = P::Scalar::from_f64(0.125);
    let six_eighths = P::Scalar::from_f64(0.75);
    let vertex = |a: P, b: P, c: P| a.add(c).scale(eighth).add(b.scale(six_eighths));
    Ok(refine_levels(points, len, levels, |cur, next| {
        let m = cur.len();
        match kind {
            PolygonKind::Open => {
                for i in 0..m - 1 {
                    if i > 0 {
                        next.push(vertex(cur[i - 1], cur[i], cur[i + 1]));
                    }
                    next.push(cur[i].add(cur[i + 1]).scale(h));
                }
            }
            PolygonKind::Closed => {
                for i in 0..m {
                    let (b, c) = (cur[i], cur[(i + 1) % m]);
                    next.push(b.add(c).scale(h));
                    next.push(vertex(b, c, cur[(i + 2) % m]));
                }
            }
        }
    }))
}

/// The ternary cubic B-spline rule, `levels` times: every knot interval of the uniform
/// cubic B-spline is trisected. The vertex point of `p_i` is
/// `(4 p_{i-1} + 19 p_i + 4 p_{i+1}) / 27` and the edge `(p_i, p_{i+1})` gets the two points
/// `(p_{i-1} + 16 p_i + 10 p_{i+1}) / 27` (near `p_i`) and
/// `(10 p_i + 16 p_{i+1} + p_{i+2}) / 27` (near `p_{i+1}`): the nine-point mask
/// `(1, 4, 10, 16, 19, 16, 10, 4, 1) / 27`, the coefficients of the symbol
/// `(1 + z + z^2)^4 / 27`. The limit is the uniform cubic B-spline of the polygon, the same
/// curve as [`cubic_bspline_subdivision`]'s.
///
/// Output: closed `v_0, a_0, b_0, v_1, a_1, b_1, ..., v_{n-1}, a_{n-1}, b_{n-1}` (`3 n`
/// points; `a_i`, `b_i` the points of edge `(p_i, p_{i+1})` near `p_i` and near `p_{i+1}`,
/// indices cyclic); open `b_0, v_1, a_1, b_1, ..., v_{n-2}, a_{n-2}` (`3 n - 6` points: the
/// points that need a neighbour beyond an end are dropped, as the other B-spline rules
/// drop theirs, so the refined polygon is the control polygon of the same curve on the
/// same domain).
///
/// Errors: [`CurveError::TooFewPoints`] for an open polygon of fewer than 4 or a closed one
/// of fewer than 3 points; [`CurveError::InvalidArgument`] when the result would not fit in
/// memory.
///
/// Reference: Kobbelt, "sqrt(3)-subdivision", SIGGRAPH 2000, section 4 (the boundary rule
/// of sqrt(3) subdivision, applied every second step); Hassan and Dodgson, "Ternary and
/// three-point univariate subdivision schemes", *Curve and Surface Fitting: Saint-Malo
/// 2002*, the ternary B-spline masks.
///
/// ```
/// use krpa_curve::{PolygonKind, ternary_cubic_bspline_subdivision};
/// let p = [[0.0_f64, 0.0], [27.0, 0.0], [27.0, 27.0], [0.0, 27.0]];
/// let r = ternary_cubic_bspline_subdivision(&p, PolygonKind::Closed, 1).unwrap();
/// assert_eq!(r.len(), 12);
/// // v_1 = (4 p_0 + 19 p_1 + 4 p_2) / 27, a_1 = (p_0 + 16 p_1 + 10 p_2) / 27.
/// assert_eq!(r[3], [23.0, 4.0]);
/// assert_eq!(r[4], [26.0, 10.0]);
/// let open = ternary_cubic_bspline_subdivision(&p, PolygonKind::Open, 2).unwrap();
/// assert_eq!(open.len(), 3 * (3 * 4 - 6) - 6);
/// ```
pub fn ternary_cubic_bspline_subdivision<P: Linear>(
    points: &[P],
    kind: PolygonKind,
    levels: usize,
) -> Result<Vec<P>, CurveError> {
    let n = points.len();
    check_count("ternary cubic B-spline subdivision", n, kind, 4)?;
    let len = output_len_of::<P>(n, 3, 6, kind, levels)?;
    let w = |x: f64| P::Scalar::from_f64(x / 27.0);
    let (v0, v1) = (w(4.0), w(19.0));
    let (e0, e1, e2) = (w(1.0), w(16.0), w(10.0));
    let vertex = |a: P, b: P, c: P| a.add(c).scale(v0).add(b.scale(v1));
    // The point of edge (b, c) near b, with b's other neighbour a.
    let near = |a: P, b: P, c: P| a.scale(e0).add(b.scale(e1)).add(c.scale(e2));
    Ok(refine_levels(points, len, levels, |cur, next| {
        let m = cur.len();
        match kind {
            PolygonKind::Open => {
                next.push(near(cur[2], cur[1], cur[0]));
                for i in 1..m - 1 {
                    next.push(vertex(cur[i - 1], cur[i], cur[i + 1]));
                    next.push(near(cur[i - 1], cur[i], cur[i + 1]));
                    if i + 2 < m {
                        next.push(near(cur[i + 2], cur[i + 1], cur[i]));
                    }
                }
            }
            PolygonKind::Closed => {
                for i in 0..m {
                    let (a, b) = (cur[(i + m - 1) % m], cur[i]);
                    let (c, d) = (cur[(i + 1) % m], cur[(i + 2) % m]);
                    next.push(vertex(a, b, c));
                    next.push(near(a, b, c));
                    next.push(near(d, c, b));
                }
            }
        }
    }))
}

/// The interpolating 4-point scheme with tension `w`, `levels` times: the output is
/// `p_0, q_0, p_1, q_1, ...` with the old points kept and, on each edge,
/// `q_i = (1/2 + w)(p_i + p_{i+1}) - w (p_{i-1} + p_{i+2})` (indices cyclic for a closed
/// polygon, which becomes `2 n` points with `q_{n-1}` last). An open polygon uses the ghost
/// points `p_{-1} = 2 p_0 - p_1` and `p_n = 2 p_{n-1} - p_{n-2}` and becomes `2 n - 1`
/// points ending with `p_{n-1}`. Use [`FOUR_POINT_DEFAULT_TENSION`] (`1/16`; for `f32`
/// points `f32::from_f64` of it, or `1.0 / 16.0`) for the classical scheme; `w = 0` gives midpoint insertion, and the limit is `C^1` for
/// `0 < w < (sqrt 5 - 1) / 8` (any finite `w` is accepted).
///
/// Errors: [`CurveError::TooFewPoints`] for an open polygon of fewer than 2 or a closed one
/// of fewer than 3 points; [`CurveError::InvalidArgument`] for a NaN or infinite tension or
/// when the result would not fit in memory.
///
/// Reference: Dyn, Levin and Gregory, *CAGD* 4, 1987, equation (2.1).
///
/// ```
/// use krpa_curve::{FOUR_POINT_DEFAULT_TENSION, PolygonKind, four_point_subdivision};
/// // Samples of the cubic y = x^3 at x = -1, 0, 1, 2: the inserted middle point is
/// // exactly on the cubic, (1/2, 1/8).
/// let p = [[-1.0_f64, -1.0], [0.0, 0.0], [1.0, 1.0], [2.0, 8.0]];
/// let r = four_point_subdivision(&p, PolygonKind::Open, FOUR_POINT_DEFAULT_TENSION, 1).unwrap();
/// assert_eq!(r.len(), 7);
/// assert_eq!(r[2], [0.0, 0.0]);
/// assert_eq!(r[3], [0.5, 0.125]);
/// ```
pub fn four_point_subdivision<P: Linear>(
    points: &[P],
    kind: PolygonKind,
    tension: P::Scalar,
    levels: usize,
) -> Result<Vec<P>, CurveError> {
    if !tension.is_finite() {
        return Err(CurveError::InvalidArgument(format!(
            "the 4-point tension must be finite, got {tension}"
        )));
    }
    let n = points.len();
    check_count("4-point subdivision", n, kind, 2)?;
    let len = output_len::<P>(n, 1, kind, levels)?;
    let w = tension;
    let a = half::<P::Scalar>() + w;
    let two = P::Scalar::from_f64(2.0);
    let insert = |p0: P, p1: P, p2: P, p3: P| p1.add(p2).scale(a).sub(p0.add(p3).scale(w));
    Ok(refine_levels(points, len, levels, |cur, next| {
        interpolating_level(cur, next, kind, two, |a, b, c, d, next| {
            next.push(insert(a, b, c, d))
        });
    }))
}

/// The interpolating ternary 4-point scheme, `levels` times: the old points kept and each
/// edge `(p_i, p_{i+1})` trisected by
/// `a_i = (-5 p_{i-1} + 60 p_i + 30 p_{i+1} - 4 p_{i+2}) / 81` (near `p_i`) and its mirror
/// image `b_i = (-4 p_{i-1} + 30 p_i + 60 p_{i+1} - 5 p_{i+2}) / 81`: the cubic through the
/// four points evaluated at a third and two thirds of the edge, so cubics are reproduced.
/// The output is `p_0, a_0, b_0, p_1, ...`; a closed polygon of `n` points becomes `3 n`
/// (indices cyclic), an open one `3 n - 2` ending with `p_{n-1}`, with the ghost points
/// `p_{-1} = 2 p_0 - p_1` and `p_n = 2 p_{n-1} - p_{n-2}` (as
/// [`four_point_subdivision`]'s ends). This is the boundary rule of Labsik and Greiner's
/// interpolating sqrt(3) subdivision (applied every second step).
///
/// Errors: [`CurveError::TooFewPoints`] for an open polygon of fewer than 2 or a closed one
/// of fewer than 3 points; [`CurveError::InvalidArgument`] when the result would not fit in
/// memory.
///
/// Reference: Hassan, Ivrissimtzis, Dodgson and Sabin, "An interpolating 4-point C^2
/// ternary stationary subdivision scheme", *CAGD* 19, 2002 (the scheme with `mu = 1/27`,
/// the cubic-precision member of that family); Labsik and Greiner, "Interpolatory
/// sqrt(3)-subdivision", Eurographics 2000, section 5.
///
/// ```
/// use krpa_curve::{PolygonKind, ternary_four_point_subdivision};
/// // Samples of y = x^3 at x = -3, 0, 3, 6: the points at x = 1 and 2 are on the cubic.
/// let p = [[-3.0_f64, -27.0], [0.0, 0.0], [3.0, 27.0], [6.0, 216.0]];
/// let r = ternary_four_point_subdivision(&p, PolygonKind::Open, 1).unwrap();
/// assert_eq!(r.len(), 10);
/// assert_eq!(r[3], [0.0, 0.0]);
/// assert!((r[4][0] - 1.0).abs() < 1e-14 && (r[4][1] - 1.0).abs() < 1e-13);
/// assert!((r[5][0] - 2.0).abs() < 1e-14 && (r[5][1] - 8.0).abs() < 1e-13);
/// ```
pub fn ternary_four_point_subdivision<P: Linear>(
    points: &[P],
    kind: PolygonKind,
    levels: usize,
) -> Result<Vec<P>, CurveError> {
    let n = points.len();
    check_count("ternary 4-point subdivision", n, kind, 2)?;
    let len = output_len_of::<P>(n, 3, 2, kind, levels)?;
    let w = |x: f64| P::Scalar::from_f64(x / 81.0);
    let (w0, w1, w2, w3) = (w(-5.0), w(60.0), w(30.0), w(-4.0));
    let two = P::Scalar::from_f64(2.0);
    // The point of edge (b, c) near b, with a before b and d after c.
    let near = |a: P, b: P, c: P, d: P| {
        a.scale(w0)
            .add(b.scale(w1))
            .add(c.scale(w2))
            .add(d.scale(w3))
    };
    Ok(refine_levels(points, len, levels, |cur, next| {
        interpolating_level(cur, next, kind, two, |a, b, c, d, next| {
            next.push(near(a, b, c, d));
            next.push(near(d, c, b, a));
        });
    }))
}

/// One level of an interpolating edge-insertion scheme: each old point `p_i` is kept and
/// followed by the points `insert(p_{i-1}, p_i, p_{i+1}, p_{i+2})` pushes for edge
/// `(p_i, p_{i+1})`; indices are cyclic on a closed polygon, and an open one ends with its
/// last point and takes the ghost points `p_{-1} = 2 p_0 - p_1`, `p_n = 2 p_{n-1} - p_{n-2}`
/// (`two` is the scalar 2). Shared by the binary and ternary 4-point schemes.
fn interpolating_level<P: Linear>(
    cur: &[P],
    next: &mut Vec<P>,
    kind: PolygonKind,
    two: P::Scalar,
    insert: impl Fn(P, P, P, P, &mut Vec<P>),
) {
    let m = cur.len();
    match kind {
        PolygonKind::Open => {
            for i in 0..m - 1 {
                let before = if i == 0 {
                    cur[0].scale(two).sub(cur[1])
                } else {
                    cur[i - 1]
                };
                let after = if i + 2 == m {
                    cur[m - 1].scale(two).sub(cur[m - 2])
                } else {
                    cur[i + 2]
                };
                next.push(cur[i]);
                insert(before, cur[i], cur[i + 1], after, next);
            }
            next.push(cur[m - 1]);
        }
        PolygonKind::Closed => {
            for i in 0..m {
                next.push(cur[i]);
                insert(
                    cur[(i + m - 1) % m],
                    cur[i],
                    cur[(i + 1) % m],
                    cur[(i + 2) % m],
                    next,
                );
            }
        }
    }
}
