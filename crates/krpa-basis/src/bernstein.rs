//! The Bernstein basis of degree `n` on `[0, 1]`, its derivatives, degree elevation and the
//! change of basis to and from the power (monomial) basis.
//!
//! `B_{i,n}(t) = C(n, i) t^i (1 - t)^(n - i)` for `0 <= i <= n` (*The NURBS Book*, 2nd ed.,
//! eq. 1.8; Farin, *Curves and Surfaces for CAGD*, 5th ed., section 4.1). By convention
//! `B_{i,n} = 0` for `i > n`.
//!
//! **Domain.** The natural domain is `[0, 1]`, where the functions are non-negative and sum
//! to one. They are polynomials, defined for every real `t`, and nothing here clamps: outside
//! `[0, 1]` the values are the polynomial's (they still sum to one but some are negative).
//! Curve types clamp their parameter before calling in.

use crate::BasisError;
use krpa_core::prelude::*;

/// The binomial coefficient `C(n, k)` as a scalar (0 when `k > n`).
///
/// Computed by the product `C(n, k) = prod_{i=1}^{k} (n - k + i) / i`, in which every partial
/// product is itself a binomial coefficient, so the result is exact while it fits the mantissa
/// (`n <= 56` for `f64`).
///
/// ```
/// use krpa_basis::binomial;
/// assert_eq!(binomial::<f64>(5, 2), 10.0);
/// assert_eq!(binomial::<f64>(5, 0), 1.0);
/// assert_eq!(binomial::<f64>(3, 4), 0.0);
/// assert_eq!(binomial::<f64>(50, 25), 126_410_606_437_752.0);
/// ```
pub fn binomial<S: Real>(n: usize, k: usize) -> S {
    if k > n {
        return S::zero();
    }
    let k = k.min(n - k);
    let mut c = S::one();
    for i in 1..=k {
        c = c * S::from_usize(n - k + i) / S::from_usize(i);
    }
    c
}

/// All Bernstein polynomials `B_{0,n}(t), ..., B_{n,n}(t)` into `out[..=n]`.
///
/// Uses the triangular recurrence `B_{i,n} = (1 - t) B_{i,n-1} + t B_{i-1,n-1}`, starting
/// from `B_{0,0} = 1` (*The NURBS Book* A1.3). It forms only products and sums of
/// non-negative numbers on `[0, 1]`, so it is stable there; no power or binomial is
/// evaluated. `t` is not clamped (see the [module docs](self)). Entries of `out` past `n` are
/// left untouched.
///
/// # Errors
/// [`BasisError::BufferTooShort`] when `out.len() < n + 1`.
///
/// ```
/// use krpa_basis::bernstein_all_into;
/// let mut b = [0.0_f64; 4];
/// bernstein_all_into(3, 0.5, &mut b).unwrap();
/// assert_eq!(b, [0.125, 0.375, 0.375, 0.125]);
/// assert!(bernstein_all_into(3, 0.5, &mut [0.0; 3]).is_err());
/// ```
pub fn bernstein_all_into<S: Real>(n: usize, t: S, out: &mut [S]) -> Result<(), BasisError> {
    if out.len() < n + 1 {
        return Err(BasisError::BufferTooShort {
            needed: n + 1,
            got: out.len(),
        });
    }
    fill_bernstein(n, t, out);
    Ok(())
}

/// The recurrence of [`bernstein_all_into`] without the length check (`out.len() > n`).
pub(crate) fn fill_bernstein<S: Real>(n: usize, t: S, out: &mut [S]) {
    let t1 = S::one() - t;
    out[0] = S::one();
    for j in 1..=n {
        let mut saved = S::zero();
        for k in 0..j {
            let temp = out[k];
            out[k] = saved + t1 * temp;
            saved = t * temp;
        }
        out[j] = saved;
    }
}

/// All Bernstein polynomials of degree `n` at `t` as a vector of length `n + 1` (see
/// [`bernstein_all_into`]).
///
/// # Panics
/// When the output size `n + 1` overflows `usize` or cannot be allocated (the size is the
/// caller's; no input data can cause it).
///
/// ```
/// use krpa_basis::bernstein_all;
/// let b = bernstein_all(2, 0.25_f64);
/// assert_eq!(b, vec![0.5625, 0.375, 0.0625]);
/// // Not clamped: outside [0, 1] the polynomials still sum to one.
/// let b = bernstein_all(2, 2.0_f64);
/// assert_eq!(b, vec![1.0, -4.0, 4.0]);
/// ```
pub fn bernstein_all<S: Real>(n: usize, t: S) -> Vec<S> {
    let mut out = vec![S::zero(); n + 1];
    fill_bernstein(n, t, &mut out);
    out
}

/// The single Bernstein polynomial `B_{i,n}(t)`, 0 for `i > n` (*The NURBS Book* A1.2: the
/// same triangular recurrence, restricted to the entries that reach `B_{i,n}`). `t` is not
/// clamped.
///
/// # Panics
/// When the output size `n + 1` overflows `usize` or cannot be allocated (the size is the
/// caller's; no input data can cause it).
///
/// ```
/// use krpa_basis::bernstein;
/// assert_eq!(bernstein(1, 3, 0.5_f64), 0.375);
/// assert_eq!(bernstein(4, 3, 0.5_f64), 0.0);
/// assert_eq!(bernstein(0, 0, 0.3_f64), 1.0);
/// ```
pub fn bernstein<S: Real>(i: usize, n: usize, t: S) -> S {
    if i > n {
        return S::zero();
    }
    let t1 = S::one() - t;
    let mut temp = vec![S::zero(); n + 1];
    temp[n - i] = S::one();
    for k in 1..=n {
        for j in (k..=n).rev() {
            temp[j] = t1 * temp[j] + t * temp[j - 1];
        }
    }
    temp[n]
}

/// All Bernstein polynomials of degree `n` and their derivatives up to order `k`:
/// `ders[r][i] = d^r/dt^r B_{i,n}(t)` for `r = 0..=k`, `i = 0..=n`. Orders above `n` are zero.
///
/// The values of degree `n - r` come from the triangular recurrence (one pass keeps the rows
/// of degrees `n - k..=n`); the `r`-th derivative then follows from applying
/// `B'_{i,m} = m (B_{i-1,m-1} - B_{i,m-1})` (with `B_{-1,m-1} = B_{m,m-1} = 0`) `r` times,
/// for `m = n - r + 1, ..., n` (Farin, *CAGD*, section 5.3; *The NURBS Book* eq. 1.9). `t` is
/// not clamped.
///
/// # Panics
/// When the output size `(k + 1) (n + 1)` overflows `usize` or cannot be allocated (the size is the
/// caller's; no input data can cause it).
///
/// ```
/// use krpa_basis::bernstein_ders;
/// let d = bernstein_ders(2, 0.25_f64, 3);
/// // B_{0,2} = (1-t)^2, B_{1,2} = 2t(1-t), B_{2,2} = t^2.
/// assert_eq!(d[0], vec![0.5625, 0.375, 0.0625]);
/// assert_eq!(d[1], vec![-1.5, 1.0, 0.5]);
/// assert_eq!(d[2], vec![2.0, -4.0, 2.0]);
/// assert_eq!(d[3], vec![0.0, 0.0, 0.0]);
/// ```
pub fn bernstein_ders<S: Real>(n: usize, t: S, k: usize) -> Vec<Vec<S>> {
    let mut ders = vec![vec![S::zero(); n + 1]; k + 1];
    let kk = k.min(n);
    // rows[r] holds the Bernstein values of degree n - r (length n - r + 1).
    let mut rows: Vec<Vec<S>> = vec![Vec::new(); kk + 1];
    let t1 = S::one() - t;
    let mut cur = vec![S::zero(); n + 1];
    cur[0] = S::one();
    if n <= kk {
        rows[n] = vec![S::one()];
    }
    for j in 1..=n {
        let mut saved = S::zero();
        for r in 0..j {
            let temp = cur[r];
            cur[r] = saved + t1 * temp;
            saved = t * temp;
        }
        cur[j] = saved;
        if n - j <= kk {
            rows[n - j] = cur[..=j].to_vec();
        }
    }
    for (r, row) in rows.into_iter().enumerate() {
        // Differentiate the degree-(n - r) values r times, raising the degree each time.
        let mut a = row;
        for m in (n - r + 1)..=n {
            let fm = S::from_usize(m);
            let mut b = vec![S::zero(); m + 1];
            for (i, bi) in b.iter_mut().enumerate() {
                let left = if i > 0 { a[i - 1] } else { S::zero() };
                let right = if i < m { a[i] } else { S::zero() };
                *bi = fm * (left - right);
            }
            a = b;
        }
        ders[r] = a;
    }
    ders
}

/// The degree-elevation matrix `E` of size `(n + 2) x (n + 1)`: the Bezier points of a
/// degree-`n` polynomial written in degree `n + 1` are `Q = E P`, that is
/// `Q_i = (i / (n + 1)) P_{i-1} + (1 - i / (n + 1)) P_i` for `i = 0..=n+1`
/// (*The NURBS Book* eq. 5.41 with `t = 1`; Farin, *CAGD*, section 5.1). Row `i` holds the
/// weights of output point `Q_i`; every row sums to one.
///
/// # Panics
/// When `n + 1` exceeds [`MAX_ELEVATED_DEGREE`], as [`elevation_matrix_by`] (a caller bug;
/// [`elevate_bezier_points`] has no limit).
///
/// ```
/// use krpa_basis::elevation_matrix;
/// let e = elevation_matrix::<f64>(1);
/// assert_eq!(e, vec![vec![1.0, 0.0], vec![0.5, 0.5], vec![0.0, 1.0]]);
/// ```
pub fn elevation_matrix<S: Real>(n: usize) -> Vec<Vec<S>> {
    elevation_matrix_by(n, 1)
}

/// The matrix of `r`-fold degree elevation, of size `(n + r + 1) x (n + 1)`:
/// `Q_i = sum_j C(n, j) C(r, i - j) / C(n + r, i) P_j`, the sum over
/// `max(0, i - r) <= j <= min(n, i)` (*The NURBS Book* eq. 5.36). `r = 0` gives the identity.
///
/// # Panics
/// If `n + r` exceeds [`MAX_ELEVATED_DEGREE`] (a caller bug: the matrix would have more
/// than a million entries and its binomials would overflow);
/// [`elevate_bezier_points_by`] checks the degree and returns an error instead.
///
/// ```
/// use krpa_basis::{elevation_matrix, elevation_matrix_by};
/// // Elevating twice by one is elevating once by two.
/// let e1 = elevation_matrix::<f64>(2);
/// let e2 = elevation_matrix::<f64>(3);
/// let e = elevation_matrix_by::<f64>(2, 2);
/// for i in 0..5 {
///     for j in 0..3 {
///         let prod: f64 = (0..4).map(|l| e2[i][l] * e1[l][j]).sum();
///         assert!((prod - e[i][j]).abs() < 1e-15);
///     }
/// }
/// ```
pub fn elevation_matrix_by<S: Real>(n: usize, r: usize) -> Vec<Vec<S>> {
    let degree = match n.checked_add(r) {
        Some(d) if d <= MAX_ELEVATED_DEGREE => d,
        _ => panic!(
            "elevation_matrix_by: degree {n} + {r} exceeds MAX_ELEVATED_DEGREE = {MAX_ELEVATED_DEGREE}"
        ),
    };
    let mut e = vec![vec![S::zero(); n + 1]; degree + 1];
    for (i, row) in e.iter_mut().enumerate() {
        // The weights are hypergeometric probabilities (at most 1); the binomials are
        // formed in f64, where they stay finite up to MAX_ELEVATED_DEGREE, so the weights
        // are right in f32 too.
        let denom: f64 = binomial(degree, i);
        let lo = i.saturating_sub(r);
        for (j, eij) in row.iter_mut().enumerate().take(n.min(i) + 1).skip(lo) {
            *eij = S::from_f64(binomial::<f64>(n, j) * binomial::<f64>(r, i - j) / denom);
        }
    }
    e
}

/// The highest degree that [`elevation_matrix_by`] and [`elevate_bezier_points_by`] build:
/// their weights `C(n, j) C(r, i - j) / C(n + r, i)` are formed from binomial coefficients
/// in `f64`, which overflow beyond degree 1029.
///
/// ```
/// use krpa_basis::{MAX_ELEVATED_DEGREE, binomial};
/// assert!(binomial::<f64>(MAX_ELEVATED_DEGREE, MAX_ELEVATED_DEGREE / 2).is_finite());
/// ```
pub const MAX_ELEVATED_DEGREE: usize = 1000;

/// Raises the degree of a Bezier control polygon by one: `n + 1` points in, `n + 2` out,
/// describing the same polynomial (see [`elevation_matrix`] for the formula). The end points
/// are kept exactly.
///
/// # Errors
/// [`BasisError::NoPoints`] for an empty slice.
///
/// ```
/// use krpa_basis::elevate_bezier_points;
/// let q = elevate_bezier_points(&[[0.0_f64, 0.0], [2.0, 2.0], [4.0, 0.0]]).unwrap();
/// let expected = [[0.0, 0.0], [4.0 / 3.0, 4.0 / 3.0], [8.0 / 3.0, 4.0 / 3.0], [4.0, 0.0]];
/// assert_eq!(q.len(), 4);
/// for (a, b) in q.iter().zip(&expected) {
///     assert!((a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15);
/// }
/// ```
pub fn elevate_bezier_points<P: Linear>(points: &[P]) -> Result<Vec<P>, BasisError> {
    let (first, last) = match (points.first(), points.last()) {
        (Some(f), Some(l)) => (*f, *l),
        _ => {
            return Err(BasisError::NoPoints {
                what: "degree elevation",
            });
        }
    };
    let n = points.len() - 1;
    let n1 = P::Scalar::from_usize(n + 1);
    let mut out = Vec::with_capacity(n + 2);
    out.push(first);
    for i in 1..=n {
        let a = P::Scalar::from_usize(i) / n1;
        out.push(points[i].lerp_to(points[i - 1], a));
    }
    out.push(last);
    Ok(out)
}

/// Raises the degree of a Bezier control polygon by `r` in one step (see
/// [`elevation_matrix_by`] for the formula); `r = 0` returns a copy.
///
/// # Errors
/// [`BasisError::NoPoints`] for an empty slice; [`BasisError::TooLarge`] when the degree
/// `n + r` overflows or exceeds [`MAX_ELEVATED_DEGREE`].
///
/// ```
/// use krpa_basis::{elevate_bezier_points, elevate_bezier_points_by};
/// assert!(elevate_bezier_points_by(&[0.0_f64, 1.0], usize::MAX).is_err());
/// let p = [1.0_f64, 3.0, 2.0];
/// let twice = elevate_bezier_points(&elevate_bezier_points(&p).unwrap()).unwrap();
/// let once = elevate_bezier_points_by(&p, 2).unwrap();
/// for (a, b) in twice.iter().zip(&once) {
///     assert!((a - b).abs() < 1e-15);
/// }
/// ```
pub fn elevate_bezier_points_by<P: Linear>(points: &[P], r: usize) -> Result<Vec<P>, BasisError> {
    if points.is_empty() {
        return Err(BasisError::NoPoints {
            what: "degree elevation",
        });
    }
    let n = points.len() - 1;
    match n.checked_add(r) {
        Some(d) if d <= MAX_ELEVATED_DEGREE => {}
        d => {
            return Err(BasisError::TooLarge {
                what: "elevated Bezier degree",
                count: d.unwrap_or(usize::MAX),
            });
        }
    }
    let e = elevation_matrix_by::<P::Scalar>(n, r);
    Ok(apply_matrix(&e, points))
}

/// `out_i = sum_j m[i][j] p_j` for a matrix whose rows have `p.len()` entries.
pub(crate) fn apply_matrix<P: Linear>(m: &[Vec<P::Scalar>], p: &[P]) -> Vec<P> {
    m.iter()
        .map(|row| {
            row.iter()
                .zip(p)
                .fold(P::zero(), |acc, (w, q)| acc.add_scaled(*q, *w))
        })
        .collect()
}

/// The `(n + 1) x (n + 1)` matrix `M` taking Bernstein coefficients to power coefficients:
/// `a = M b` where `sum_i b_i B_{i,n}(t) = sum_j a_j t^j`. Entries
/// `M[j][i] = (-1)^(j - i) C(n, j) C(j, i)` for `i <= j` and 0 above the diagonal, so
/// `a_j = C(n, j) Delta^j b_0` (Farin, *CAGD*, section 5.5; *The NURBS Book* eq. 6.7 for
/// the cubic case). Row `j` is the coefficient of `t^j`; column `i` is the power expansion of
/// `B_{i,n}`.
///
/// # Panics
/// When the output size `(n + 1)^2` overflows `usize` or cannot be allocated (the size is the
/// caller's; no input data can cause it).
///
/// ```
/// use krpa_basis::bernstein_to_power_matrix;
/// let m = bernstein_to_power_matrix::<f64>(2);
/// // B_{0,2} = 1 - 2t + t^2, B_{1,2} = 2t - 2t^2, B_{2,2} = t^2.
/// assert_eq!(m, vec![vec![1.0, 0.0, 0.0], vec![-2.0, 2.0, 0.0], vec![1.0, -2.0, 1.0]]);
/// ```
pub fn bernstein_to_power_matrix<S: Real>(n: usize) -> Vec<Vec<S>> {
    let mut m = vec![vec![S::zero(); n + 1]; n + 1];
    for (j, row) in m.iter_mut().enumerate() {
        let cnj: S = binomial(n, j);
        for (i, mji) in row.iter_mut().enumerate().take(j + 1) {
            let v = cnj * binomial::<S>(j, i);
            *mji = if (j - i) % 2 == 0 { v } else { -v };
        }
    }
    m
}

/// The `(n + 1) x (n + 1)` matrix `M^{-1}` taking power coefficients to Bernstein
/// coefficients: `b = M^{-1} a` with `b_i = sum_{j <= i} C(i, j) / C(n, j) a_j` (Farin,
/// *CAGD*, section 5.5), which follows from `t^j = sum_{i >= j} C(i, j) / C(n, j) B_{i,n}(t)`.
/// It is lower triangular with unit first column.
///
/// # Panics
/// When the output size `(n + 1)^2` overflows `usize` or cannot be allocated (the size is the
/// caller's; no input data can cause it).
///
/// ```
/// use krpa_basis::power_to_bernstein_matrix;
/// let m = power_to_bernstein_matrix::<f64>(2);
/// // t = (B_{1,2} + 2 B_{2,2}) / 2, t^2 = B_{2,2}.
/// assert_eq!(m, vec![vec![1.0, 0.0, 0.0], vec![1.0, 0.5, 0.0], vec![1.0, 1.0, 1.0]]);
/// ```
pub fn power_to_bernstein_matrix<S: Real>(n: usize) -> Vec<Vec<S>> {
    let mut m = vec![vec![S::zero(); n + 1]; n + 1];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, mij) in row.iter_mut().enumerate().take(i + 1) {
            *mij = binomial::<S>(i, j) / binomial::<S>(n, j);
        }
    }
    m
}

/// The power-basis coefficients `a_0, ..., a_n` (ascending powers, `C(t) = sum_j a_j t^j`) of
/// the Bezier curve with control points `P_0, ..., P_n`, by forward differences:
/// `a_j = C(n, j) Delta^j P_0` (Farin, *CAGD*, section 5.5). An empty slice gives an empty
/// vector (the zero polynomial).
///
/// ```
/// use krpa_basis::bezier_to_power;
/// let a = bezier_to_power(&[[0.0_f64, 0.0], [1.0, 2.0], [2.0, 0.0]]);
/// // C(t) = (2t, 4t - 4t^2).
/// assert_eq!(a, vec![[0.0, 0.0], [2.0, 4.0], [0.0, -4.0]]);
/// ```
pub fn bezier_to_power<P: Linear>(points: &[P]) -> Vec<P> {
    let Some(n) = points.len().checked_sub(1) else {
        return Vec::new();
    };
    let mut diff = points.to_vec();
    let mut out = Vec::with_capacity(n + 1);
    for j in 0..=n {
        out.push(diff[0].scale(binomial(n, j)));
        for i in 0..n - j {
            diff[i] = diff[i + 1].sub(diff[i]);
        }
    }
    out
}

/// The Bezier control points of the polynomial `sum_j a_j t^j` of degree `n = a.len() - 1`
/// (ascending coefficients), with `P_i = sum_{j <= i} C(i, j) / C(n, j) a_j` (see
/// [`power_to_bernstein_matrix`]). An empty slice gives an empty vector.
///
/// ```
/// use krpa_basis::{bezier_to_power, power_to_bezier};
/// // t^2 on [0, 1] has Bezier points 0, 0, 1.
/// assert_eq!(power_to_bezier(&[0.0_f64, 0.0, 1.0]), vec![0.0, 0.0, 1.0]);
/// let p = [1.0_f64, -2.0, 5.0, 3.0];
/// let back = power_to_bezier(&bezier_to_power(&p));
/// for (a, b) in p.iter().zip(&back) {
///     assert!((a - b).abs() < 1e-14);
/// }
/// ```
pub fn power_to_bezier<P: Linear>(coeffs: &[P]) -> Vec<P> {
    let Some(n) = coeffs.len().checked_sub(1) else {
        return Vec::new();
    };
    let m = power_to_bernstein_matrix::<P::Scalar>(n);
    apply_matrix(&m, coeffs)
}

/// Evaluates the power form `sum_j a_j t^j` (ascending coefficients) by Horner's rule,
/// `(...((a_n t + a_{n-1}) t + a_{n-2}) ...) t + a_0` (*The NURBS Book* A1.1). An empty slice
/// gives zero. Defined for every `t`; nothing is clamped.
///
/// ```
/// use krpa_basis::horner;
/// // 1 + 2t + 3t^2 at t = 2.
/// assert_eq!(horner(&[1.0_f64, 2.0, 3.0], 2.0), 17.0);
/// assert_eq!(horner(&[[1.0_f64, 0.0], [0.0, 1.0]], 3.0), [1.0, 3.0]);
/// assert_eq!(horner::<f64>(&[], 3.0), 0.0);
/// ```
pub fn horner<P: Linear>(coeffs: &[P], t: P::Scalar) -> P {
    coeffs
        .iter()
        .rev()
        .fold(P::zero(), |acc, a| acc.scale(t).add(*a))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Farin, *CAGD* 5th ed., section 4.1: the cubic Bernstein polynomials in closed form.
    #[test]
    fn cubic_closed_forms() {
        for s in 0..=20 {
            let t = s as f64 / 20.0 * 1.4 - 0.2;
            let b = bernstein_all(3, t);
            let u = 1.0 - t;
            let exact = [u * u * u, 3.0 * t * u * u, 3.0 * t * t * u, t * t * t];
            for i in 0..4 {
                assert!((b[i] - exact[i]).abs() < 1e-14, "i={i} t={t}");
                assert!((bernstein(i, 3, t) - exact[i]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn buffer_too_short_is_reported() {
        let mut out = [0.0_f64; 2];
        assert_eq!(
            bernstein_all_into(2, 0.5, &mut out),
            Err(BasisError::BufferTooShort { needed: 3, got: 2 })
        );
    }

    #[test]
    fn elevation_of_nothing_is_an_error() {
        let e = elevate_bezier_points::<f64>(&[]);
        assert_eq!(
            e,
            Err(BasisError::NoPoints {
                what: "degree elevation"
            })
        );
        assert!(elevate_bezier_points_by::<f64>(&[], 2).is_err());
    }

    #[test]
    fn degree_zero_cases() {
        assert_eq!(bernstein_all(0, 0.7_f64), vec![1.0]);
        assert_eq!(
            bernstein_ders(0, 0.7_f64, 2),
            vec![vec![1.0], vec![0.0], vec![0.0]]
        );
        assert_eq!(elevate_bezier_points(&[2.0_f64]).unwrap(), vec![2.0, 2.0]);
        assert_eq!(bezier_to_power(&[2.0_f64]), vec![2.0]);
        assert!(bezier_to_power::<f64>(&[]).is_empty());
        assert!(power_to_bezier::<f64>(&[]).is_empty());
    }

    /// The matrices are inverse to each other.
    #[test]
    fn conversion_matrices_are_inverse() {
        for n in 0..=9 {
            let m = bernstein_to_power_matrix::<f64>(n);
            let mi = power_to_bernstein_matrix::<f64>(n);
            for i in 0..=n {
                for j in 0..=n {
                    let p: f64 = (0..=n).map(|l| m[i][l] * mi[l][j]).sum();
                    let id = if i == j { 1.0 } else { 0.0 };
                    let scale = (0..=n).map(|l| m[i][l].abs()).sum::<f64>();
                    assert!((p - id).abs() < 1e-13 * scale, "n={n} ({i},{j}) {p}");
                }
            }
        }
    }

    /// The cubic Bezier matrix of *The NURBS Book*, eq. 6.7 (written for ascending powers).
    #[test]
    fn cubic_bernstein_to_power_matches_book() {
        let m = bernstein_to_power_matrix::<f64>(3);
        let book = [
            [1.0, 0.0, 0.0, 0.0],
            [-3.0, 3.0, 0.0, 0.0],
            [3.0, -6.0, 3.0, 0.0],
            [-1.0, 3.0, -3.0, 1.0],
        ];
        for j in 0..4 {
            assert_eq!(m[j], book[j].to_vec());
        }
    }

    #[test]
    fn f32_works() {
        let b = bernstein_all(3, 0.5_f32);
        assert_eq!(b, vec![0.125, 0.375, 0.375, 0.125]);
    }
}
