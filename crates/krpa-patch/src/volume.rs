//! Trivariate tensor-product volumes: [`BezierVolume`] and [`BSplineVolume`].
//!
//! A volume maps a parameter box to points:
//! `V(u, v, w) = sum_i sum_j sum_k B_i(u) B_j(v) B_k(w) P_ijk`, with Bernstein polynomials
//! on `[0, 1]^3` for the Bezier volume and B-spline basis functions on the knot domains for
//! the B-spline volume (Sederberg and Parry 1986, eq. 3; *The NURBS Book*, 2nd ed., section
//! 3.4 extended to three directions).
//!
//! **Control lattice layout.** A lattice of `nu x nv x nw` points (for a Bezier volume of
//! degrees `(l, m, n)`: `nu = l + 1`, `nv = m + 1`, `nw = n + 1`) is stored flat with `w`
//! fastest: `P_ijk = points[(i * nv + j) * nw + k]`, `i` along `u`, `j` along `v`, `k`
//! along `w`. [`lattice_index`] computes this index.
//!
//! **Derivative layout.** `derivatives_into(u, v, w, d, out)` writes
//! `d^{a+b+c} V / du^a dv^b dw^c` for all `a + b + c <= d` into
//! `out[(a * (d + 1) + b) * (d + 1) + c]` (entries with `a + b + c > d` are zero), so `out`
//! holds at least `(d + 1)^3` points. [`derivative_index`] computes this index.
//!
//! Parameters are clamped into the domain, as for surfaces.

use crate::PatchError;
use krpa_basis::{KnotVector, bernstein_ders};
use krpa_core::{Interval, Linear};

/// The flat index of lattice point `(i, j, k)` in a lattice of `dims = [nu, nv, nw]` points:
/// `(i * nv + j) * nw + k` (`w` fastest).
///
/// ```
/// use krpa_patch::lattice_index;
/// assert_eq!(lattice_index([2, 3, 4], 1, 2, 3), (1 * 3 + 2) * 4 + 3);
/// assert_eq!(lattice_index([2, 3, 4], 0, 0, 1), 1);
/// ```
#[inline]
pub fn lattice_index(dims: [usize; 3], i: usize, j: usize, k: usize) -> usize {
    (i * dims[1] + j) * dims[2] + k
}

/// The index of `d^{a+b+c} V / du^a dv^b dw^c` in the output of a volume's
/// `derivatives_into(.., d, out)`: `(a * (d + 1) + b) * (d + 1) + c`.
///
/// ```
/// use krpa_patch::derivative_index;
/// assert_eq!(derivative_index(1, 1, 0, 0), 4); // V_u
/// assert_eq!(derivative_index(1, 0, 1, 0), 2); // V_v
/// assert_eq!(derivative_index(1, 0, 0, 1), 1); // V_w
/// assert_eq!(derivative_index(2, 0, 0, 2), 2); // V_ww
/// ```
#[inline]
pub fn derivative_index(d: usize, a: usize, b: usize, c: usize) -> usize {
    (a * (d + 1) + b) * (d + 1) + c
}

/// A trivariate parametric volume `V: [u0, u1] x [v0, v1] x [w0, w1] -> P`.
///
/// The derivative layout is the one of the [module docs](self). Parameters are clamped into
/// [`domain`](ParametricVolume::domain).
///
/// ```
/// use krpa_patch::{BezierVolume, ParametricVolume};
/// // The trilinear volume over the unit cube with corner values 0..8: V(u, v, w) = 4u + 2v + w.
/// let vol = BezierVolume::new((0..8).map(|x| x as f64).collect(), [2, 2, 2]).unwrap();
/// assert_eq!(vol.point(0.5, 0.25, 1.0), 2.0 + 0.5 + 1.0);
/// let [p, pu, pv, pw] = vol.point_and_partials(0.3, 0.3, 0.3);
/// assert!((p - 2.1).abs() < 1e-15);
/// assert!((pu - 4.0).abs() < 1e-14 && (pv - 2.0).abs() < 1e-14 && (pw - 1.0).abs() < 1e-14);
/// ```
pub trait ParametricVolume {
    /// The point type.
    type Point: Linear;

    /// The parameter domain `[[u0, u1], [v0, v1], [w0, w1]]`.
    fn domain(&self) -> [Interval<<Self::Point as Linear>::Scalar>; 3];

    /// Writes all partial derivatives of total order at most `d` into `out` (length at least
    /// `(d + 1)^3`, layout `out[(a * (d + 1) + b) * (d + 1) + c]`); the parameters are
    /// clamped into the domain.
    ///
    /// # Panics
    /// If `out` is shorter than `(d + 1)^3` (a caller bug, not data).
    fn derivatives_into(
        &self,
        u: <Self::Point as Linear>::Scalar,
        v: <Self::Point as Linear>::Scalar,
        w: <Self::Point as Linear>::Scalar,
        d: usize,
        out: &mut [Self::Point],
    );

    /// `V(u, v, w)`, clamped into the domain.
    fn point(
        &self,
        u: <Self::Point as Linear>::Scalar,
        v: <Self::Point as Linear>::Scalar,
        w: <Self::Point as Linear>::Scalar,
    ) -> Self::Point {
        let mut out = [Self::Point::zero()];
        self.derivatives_into(u, v, w, 0, &mut out);
        out[0]
    }

    /// `[V, V_u, V_v, V_w]` at `(u, v, w)`.
    fn point_and_partials(
        &self,
        u: <Self::Point as Linear>::Scalar,
        v: <Self::Point as Linear>::Scalar,
        w: <Self::Point as Linear>::Scalar,
    ) -> [Self::Point; 4] {
        let mut out = [Self::Point::zero(); 8];
        self.derivatives_into(u, v, w, 1, &mut out);
        [
            out[0],
            out[derivative_index(1, 1, 0, 0)],
            out[derivative_index(1, 0, 1, 0)],
            out[derivative_index(1, 0, 0, 1)],
        ]
    }
}

/// Rejects a lattice whose size does not match `dims` or that holds a non-finite point.
fn check_lattice<P: Linear>(
    what: &'static str,
    points: &[P],
    dims: [usize; 3],
) -> Result<(), PatchError> {
    for (axis, &n) in ["u", "v", "w"].iter().zip(&dims) {
        if n == 0 {
            return Err(PatchError::InvalidArgument(format!(
                "{what}: the lattice has no points in {axis}"
            )));
        }
    }
    let expected = dims[0]
        .checked_mul(dims[1])
        .and_then(|x| x.checked_mul(dims[2]))
        .ok_or_else(|| PatchError::InvalidArgument(format!("{what}: lattice size overflows")))?;
    if points.len() != expected {
        return Err(PatchError::GridMismatch {
            what,
            expected,
            got: points.len(),
        });
    }
    // `p - p` is zero exactly when every component of `p` is finite.
    if let Some(index) = points.iter().position(|p| p.sub(*p) != P::zero()) {
        return Err(PatchError::NotFinite {
            what: "control point",
            index,
        });
    }
    Ok(())
}

/// The tensor contraction shared by both volume types: `tables[dir][r][i]` is the `r`-th
/// derivative of the `i`-th non-zero basis function in direction `dir`, whose global index is
/// `offsets[dir] + i`.
fn contract<P: Linear>(
    points: &[P],
    dims: [usize; 3],
    tables: [&[Vec<P::Scalar>]; 3],
    offsets: [usize; 3],
    d: usize,
    out: &mut [P],
) {
    let w1 = d + 1;
    assert!(
        out.len() >= w1 * w1 * w1,
        "derivatives_into: out holds {} points, {} needed",
        out.len(),
        w1 * w1 * w1
    );
    for o in out.iter_mut() {
        *o = P::zero();
    }
    let (nu, nv, nw) = (tables[0][0].len(), tables[1][0].len(), tables[2][0].len());
    for a in 0..=d {
        for b in 0..=d - a {
            for c in 0..=d - a - b {
                let (ta, tb, tc) = (&tables[0][a], &tables[1][b], &tables[2][c]);
                let mut acc = P::zero();
                for (i, &wa) in ta.iter().enumerate().take(nu) {
                    let mut acc_j = P::zero();
                    for (j, &wb) in tb.iter().enumerate().take(nv) {
                        let base = lattice_index(dims, offsets[0] + i, offsets[1] + j, offsets[2]);
                        let mut acc_k = P::zero();
                        for (k, &bk) in tc.iter().enumerate().take(nw) {
                            acc_k = acc_k.add_scaled(points[base + k], bk);
                        }
                        acc_j = acc_j.add_scaled(acc_k, wb);
                    }
                    acc = acc.add_scaled(acc_j, wa);
                }
                out[derivative_index(d, a, b, c)] = acc;
            }
        }
    }
}

/// A Bezier volume of degrees `(l, m, n)` over `[0, 1]^3`:
/// `V(u, v, w) = sum_{i,j,k} B_{i,l}(u) B_{j,m}(v) B_{k,n}(w) P_ijk`
/// (Sederberg and Parry 1986, eq. 3), with the lattice layout of the [module docs](self).
///
/// Degree 0 in a direction is allowed (the volume is then constant along it).
///
/// ```
/// use krpa_patch::{BezierVolume, ParametricVolume};
/// // Control points at (i/2, j/1, k/1) reproduce the identity map (linear precision).
/// let mut pts = Vec::new();
/// for i in 0..3 { for j in 0..2 { for k in 0..2 {
///     pts.push([i as f64 / 2.0, j as f64, k as f64]);
/// }}}
/// let vol = BezierVolume::new(pts, [3, 2, 2]).unwrap();
/// let p = vol.point(0.3, 0.6, 0.9);
/// assert!((p[0] - 0.3).abs() < 1e-15 && (p[1] - 0.6).abs() < 1e-15 && (p[2] - 0.9).abs() < 1e-15);
/// assert_eq!(vol.degrees(), [2, 1, 1]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BezierVolume<P: Linear> {
    points: Vec<P>,
    dims: [usize; 3],
}

impl<P: Linear> BezierVolume<P> {
    /// A Bezier volume from its lattice of `dims = [l + 1, m + 1, n + 1]` points, laid out as
    /// `points[(i * (m + 1) + j) * (n + 1) + k]`.
    ///
    /// # Errors
    /// [`PatchError::InvalidArgument`] when a dimension is zero;
    /// [`PatchError::GridMismatch`] when `points.len()` is not the product of `dims`;
    /// [`PatchError::NotFinite`] for a control point with a NaN or infinite component.
    ///
    /// ```
    /// use krpa_patch::{BezierVolume, PatchError};
    /// let e = BezierVolume::new(vec![0.0_f64; 7], [2, 2, 2]).unwrap_err();
    /// assert_eq!(e, PatchError::GridMismatch { what: "Bezier volume lattice", expected: 8, got: 7 });
    /// ```
    pub fn new(points: Vec<P>, dims: [usize; 3]) -> Result<Self, PatchError> {
        check_lattice("Bezier volume lattice", &points, dims)?;
        Ok(Self { points, dims })
    }

    /// The degrees `[l, m, n]`.
    ///
    /// ```
    /// use krpa_patch::BezierVolume;
    /// assert_eq!(BezierVolume::new(vec![0.0_f64; 24], [2, 3, 4]).unwrap().degrees(), [1, 2, 3]);
    /// ```
    pub fn degrees(&self) -> [usize; 3] {
        [self.dims[0] - 1, self.dims[1] - 1, self.dims[2] - 1]
    }

    /// The lattice size `[l + 1, m + 1, n + 1]`.
    ///
    /// ```
    /// use krpa_patch::BezierVolume;
    /// assert_eq!(BezierVolume::new(vec![0.0_f64; 24], [2, 3, 4]).unwrap().dims(), [2, 3, 4]);
    /// ```
    pub fn dims(&self) -> [usize; 3] {
        self.dims
    }

    /// The flat control lattice (layout in the [module docs](self)).
    ///
    /// ```
    /// use krpa_patch::BezierVolume;
    /// let v = BezierVolume::new((0..8).map(|x| x as f64).collect(), [2, 2, 2]).unwrap();
    /// assert_eq!(v.control_points()[5], 5.0);
    /// ```
    pub fn control_points(&self) -> &[P] {
        &self.points
    }

    /// Control point `P_ijk`, or `None` when an index is out of range.
    ///
    /// ```
    /// use krpa_patch::BezierVolume;
    /// let v = BezierVolume::new((0..8).map(|x| x as f64).collect(), [2, 2, 2]).unwrap();
    /// assert_eq!(v.control_point(1, 0, 1), Some(5.0));
    /// assert_eq!(v.control_point(2, 0, 0), None);
    /// ```
    pub fn control_point(&self, i: usize, j: usize, k: usize) -> Option<P> {
        if i < self.dims[0] && j < self.dims[1] && k < self.dims[2] {
            Some(self.points[lattice_index(self.dims, i, j, k)])
        } else {
            None
        }
    }

    /// Replaces control point `P_ijk`.
    ///
    /// # Errors
    /// [`PatchError::ParameterOutOfRange`] naming the first index out of range;
    /// [`PatchError::NotFinite`] when `p` has a NaN or infinite component.
    ///
    /// ```
    /// use krpa_patch::{BezierVolume, ParametricVolume};
    /// let mut v = BezierVolume::new(vec![0.0_f64; 8], [2, 2, 2]).unwrap();
    /// v.set_control_point(1, 1, 1, 8.0).unwrap();
    /// assert_eq!(v.point(1.0, 1.0, 1.0), 8.0);
    /// assert!(v.set_control_point(0, 2, 0, 1.0).is_err());
    /// ```
    pub fn set_control_point(
        &mut self,
        i: usize,
        j: usize,
        k: usize,
        p: P,
    ) -> Result<(), PatchError> {
        check_index(self.dims, [i, j, k])?;
        if p.sub(p) != P::zero() {
            return Err(PatchError::NotFinite {
                what: "control point",
                index: lattice_index(self.dims, i, j, k),
            });
        }
        self.points[lattice_index(self.dims, i, j, k)] = p;
        Ok(())
    }

    /// The same volume as a [`BSplineVolume`] with clamped knot vectors and no interior
    /// knots.
    ///
    /// # Errors
    /// [`PatchError::Knot`] when a degree is 0 (B-splines here have degree at least 1).
    ///
    /// ```
    /// use krpa_patch::{BezierVolume, ParametricVolume};
    /// let v = BezierVolume::new((0..27).map(|x| (x * x) as f64).collect(), [3, 3, 3]).unwrap();
    /// let b = v.to_bspline().unwrap();
    /// assert!((v.point(0.2, 0.7, 0.4) - b.point(0.2, 0.7, 0.4)).abs() < 1e-12);
    /// ```
    pub fn to_bspline(&self) -> Result<BSplineVolume<P>, PatchError> {
        let mut knots = Vec::with_capacity(3);
        for (dir, &n) in ["u", "v", "w"].iter().zip(&self.dims) {
            knots.push(KnotVector::clamped_uniform(n, n - 1).map_err(|source| {
                PatchError::Knot {
                    direction: dir,
                    source,
                }
            })?);
        }
        let mut it = knots.into_iter();
        match (it.next(), it.next(), it.next()) {
            (Some(ku), Some(kv), Some(kw)) => {
                BSplineVolume::new(self.points.clone(), self.dims, [ku, kv, kw])
            }
            _ => Err(PatchError::InvalidArgument(
                "Bezier volume: three knot vectors expected".into(),
            )),
        }
    }
}

/// Checks a lattice multi-index against `dims`.
pub(crate) fn check_index(dims: [usize; 3], idx: [usize; 3]) -> Result<(), PatchError> {
    for ((name, &n), &i) in ["i", "j", "k"].iter().zip(&dims).zip(&idx) {
        if i >= n {
            return Err(PatchError::ParameterOutOfRange {
                what: name,
                value: i as f64,
                lo: 0.0,
                hi: (n - 1) as f64,
            });
        }
    }
    Ok(())
}

impl<P: Linear> ParametricVolume for BezierVolume<P> {
    type Point = P;

    fn domain(&self) -> [Interval<P::Scalar>; 3] {
        [Interval::unit(), Interval::unit(), Interval::unit()]
    }

    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, w: P::Scalar, d: usize, out: &mut [P]) {
        let unit = Interval::<P::Scalar>::unit();
        let tu = bernstein_ders(self.dims[0] - 1, crate::clamp_nan(&unit, u), d);
        let tv = bernstein_ders(self.dims[1] - 1, crate::clamp_nan(&unit, v), d);
        let tw = bernstein_ders(self.dims[2] - 1, crate::clamp_nan(&unit, w), d);
        contract(&self.points, self.dims, [&tu, &tv, &tw], [0; 3], d, out);
    }
}

/// A B-spline volume: `V(u, v, w) = sum_{i,j,k} N_{i,p}(u) N_{j,q}(v) N_{k,r}(w) P_ijk` over
/// the product of the three knot domains (*The NURBS Book*, 2nd ed., eq. 3.11 extended to a
/// third direction), lattice layout of the [module docs](self).
///
/// Evaluation works on the non-zero window of `(p + 1)(q + 1)(r + 1)` control points (spans
/// from *The NURBS Book* A2.1, basis from A2.2/A2.3); at the upper end of a domain the last
/// non-empty span is used.
///
/// ```
/// use krpa_basis::KnotVector;
/// use krpa_patch::{BSplineVolume, ParametricVolume};
/// // Linear in each direction over 3 x 2 x 2 points with values 4i + 2j + k... times 1:
/// let pts: Vec<f64> = (0..3).flat_map(|i| (0..2).flat_map(move |j| (0..2).map(move |k| (i + j + k) as f64))).collect();
/// let kv = |n, p| KnotVector::clamped_uniform(n, p).unwrap();
/// let vol = BSplineVolume::new(pts, [3, 2, 2], [kv(3, 1), kv(2, 1), kv(2, 1)]).unwrap();
/// // u has knots 0, 0, 1/2, 1, 1: at u = 1/4 the value is halfway between i = 0 and i = 1.
/// assert!((vol.point(0.25, 0.0, 0.0) - 0.5).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BSplineVolume<P: Linear> {
    points: Vec<P>,
    dims: [usize; 3],
    knots: [KnotVector<P::Scalar>; 3],
}

impl<P: Linear> BSplineVolume<P> {
    /// A B-spline volume from its lattice of `dims` points and one knot vector per direction
    /// (`knots[0]` for `u`, ...); each knot vector must carry exactly `dims[dir]` points.
    ///
    /// # Errors
    /// [`PatchError::InvalidArgument`] for a zero dimension; [`PatchError::GridMismatch`] when
    /// `points.len()` is not the product of `dims`; [`PatchError::Knot`] (with the direction)
    /// when a knot vector does not fit its point count; [`PatchError::NotFinite`] for a
    /// non-finite control point.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// use krpa_patch::{BSplineVolume, PatchError};
    /// let kv = |n, p| KnotVector::<f64>::clamped_uniform(n, p).unwrap();
    /// let e = BSplineVolume::new(vec![0.0; 8], [2, 2, 2], [kv(2, 1), kv(3, 1), kv(2, 1)]).unwrap_err();
    /// assert!(matches!(e, PatchError::Knot { direction: "v", .. }));
    /// ```
    pub fn new(
        points: Vec<P>,
        dims: [usize; 3],
        knots: [KnotVector<P::Scalar>; 3],
    ) -> Result<Self, PatchError> {
        check_lattice("B-spline volume lattice", &points, dims)?;
        for ((dir, kv), &n) in ["u", "v", "w"].iter().zip(&knots).zip(&dims) {
            kv.check_points(n).map_err(|source| PatchError::Knot {
                direction: dir,
                source,
            })?;
        }
        Ok(Self {
            points,
            dims,
            knots,
        })
    }

    /// The lattice size `[nu, nv, nw]`.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// use krpa_patch::BSplineVolume;
    /// let kv = |n, p| KnotVector::<f64>::clamped_uniform(n, p).unwrap();
    /// let v = BSplineVolume::new(vec![0.0; 24], [2, 3, 4], [kv(2, 1), kv(3, 2), kv(4, 3)]).unwrap();
    /// assert_eq!((v.dims(), v.degrees()), ([2, 3, 4], [1, 2, 3]));
    /// ```
    pub fn dims(&self) -> [usize; 3] {
        self.dims
    }

    /// The degrees `[p, q, r]`.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// use krpa_patch::BSplineVolume;
    /// let kv = |n, p| KnotVector::<f64>::clamped_uniform(n, p).unwrap();
    /// let v = BSplineVolume::new(vec![0.0; 8], [2, 2, 2], [kv(2, 1), kv(2, 1), kv(2, 1)]).unwrap();
    /// assert_eq!(v.degrees(), [1, 1, 1]);
    /// ```
    pub fn degrees(&self) -> [usize; 3] {
        [
            self.knots[0].degree(),
            self.knots[1].degree(),
            self.knots[2].degree(),
        ]
    }

    /// The knot vectors `[u, v, w]`.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// use krpa_patch::BSplineVolume;
    /// let kv = |n, p| KnotVector::<f64>::clamped_uniform(n, p).unwrap();
    /// let v = BSplineVolume::new(vec![0.0; 8], [2, 2, 2], [kv(2, 1), kv(2, 1), kv(2, 1)]).unwrap();
    /// assert_eq!(v.knot_vectors()[2].knots(), &[0.0, 0.0, 1.0, 1.0]);
    /// ```
    pub fn knot_vectors(&self) -> &[KnotVector<P::Scalar>; 3] {
        &self.knots
    }

    /// The flat control lattice (layout in the [module docs](self)).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// use krpa_patch::BSplineVolume;
    /// let kv = |n, p| KnotVector::<f64>::clamped_uniform(n, p).unwrap();
    /// let v = BSplineVolume::new((0..8).map(f64::from).collect(), [2, 2, 2], [kv(2, 1), kv(2, 1), kv(2, 1)]).unwrap();
    /// assert_eq!(v.control_points()[3], 3.0);
    /// ```
    pub fn control_points(&self) -> &[P] {
        &self.points
    }
}

impl<P: Linear> ParametricVolume for BSplineVolume<P> {
    type Point = P;

    fn domain(&self) -> [Interval<P::Scalar>; 3] {
        self.knots.clone().map(|kv| {
            let (lo, hi) = kv.domain();
            // A validated knot vector has a non-empty finite domain.
            Interval::new(lo, hi).unwrap_or_else(|_| Interval::unit())
        })
    }

    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, w: P::Scalar, d: usize, out: &mut [P]) {
        let params = [u, v, w];
        let mut offsets = [0usize; 3];
        let tables: [Vec<Vec<P::Scalar>>; 3] = core::array::from_fn(|dir| {
            let kv = &self.knots[dir];
            let t = kv.clamp(params[dir]);
            let span = kv.find_span(t);
            offsets[dir] = span - kv.degree();
            kv.ders_basis_funs(span, t, d)
        });
        contract(
            &self.points,
            self.dims,
            [&tables[0], &tables[1], &tables[2]],
            offsets,
            d,
            out,
        );
    }
}
