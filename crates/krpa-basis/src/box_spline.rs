//! The quartic three-direction box spline: the basis of a regular Loop patch.
//!
//! On a regular triangle mesh (every vertex of valence 6) Loop subdivision converges to the
//! box spline `M_{222}` whose directions are the three edge directions of the lattice, each
//! taken twice (Loop, *Smooth subdivision surfaces based on triangles*, MS thesis, Utah 1987;
//! de Boor, Hoellig and Riemenschneider, *Box splines*, 1993). Over one triangle of the
//! lattice it is a quartic polynomial patch controlled by 12 points: the triangle's corners
//! and the nine points of their one-rings (Stam, *Evaluation of Loop subdivision surfaces*,
//! SIGGRAPH 1998 course notes, whose 12 basis functions these are, in another order).
//!
//! # Layout
//!
//! The triangle has corners `c0` at `(s, t) = (0, 0)`, `c1` at `(1, 0)` and `c2` at `(0, 1)`
//! (barycentric `(1 - s - t, s, t)`). Control point `k` sits at lattice coordinates
//! [`LOOP_PATCH_LATTICE`]`[k] = [a, b]`, the point `c0 + a (c1 - c0) + b (c2 - c0)` of the
//! regular net; the lattice's three directions are `(1, 0)`, `(0, 1)` and `(-1, 1)`. The
//! weight of point `(a, b)` at `(s, t)` is the centred box spline `N(s - a, t - b)`.
//!
//! The polynomials were derived exactly (rational arithmetic) from Loop's regular rules
//! (vertex `5/8, 1/16`, edge `3/8, 3/8, 1/8, 1/8`) and limit mask (`1/2, 1/12`) on the
//! lattice, and agree with Stam's closed forms; krpa-subdiv's tests check them against its
//! refinement engine at dyadic points.

use krpa_core::prelude::*;

/// Lattice coordinates `[a, b]` of the 12 control points of a regular Loop patch (see the
/// module documentation): the corners `(0, 0)`, `(1, 0)`, `(0, 1)`, then the one-ring of
/// `c0` (`(-1, 0)`, `(0, -1)`, `(1, -1)`, `(-1, 1)`), of `c1` (`(2, 0)`, `(1, 1)`,
/// `(2, -1)`) and of `c2` (`(0, 2)`, `(-1, 2)`).
///
/// ```
/// use krpa_basis::LOOP_PATCH_LATTICE;
/// // Every point is a corner or a lattice neighbour of one.
/// let corners = [[0, 0], [1, 0], [0, 1]];
/// let dirs = [[1, 0], [0, 1], [-1, 1], [-1, 0], [0, -1], [1, -1]];
/// assert!(LOOP_PATCH_LATTICE.iter().all(|p| corners.iter().any(|c| p == c
///     || dirs.iter().any(|d| [c[0] + d[0], c[1] + d[1]] == *p))));
/// ```
pub const LOOP_PATCH_LATTICE: [[i32; 2]; 12] = [
    [0, 0],
    [1, 0],
    [0, 1],
    [-1, 0],
    [0, -1],
    [1, -1],
    [-1, 1],
    [2, 0],
    [1, 1],
    [2, -1],
    [0, 2],
    [-1, 2],
];

/// Exponents `(i, j)` of the monomials `s^i t^j` of [`COEFFICIENTS`], by degree.
const MONOMIALS: [(i32, i32); 15] = [
    (0, 0),
    (0, 1),
    (1, 0),
    (0, 2),
    (1, 1),
    (2, 0),
    (0, 3),
    (1, 2),
    (2, 1),
    (3, 0),
    (0, 4),
    (1, 3),
    (2, 2),
    (3, 1),
    (4, 0),
];

/// Twelve times the monomial coefficients of each basis function (rows in the order of
/// [`LOOP_PATCH_LATTICE`], columns in the order of [`MONOMIALS`]).
const COEFFICIENTS: [[i8; 15]; 12] = [
    [6, 0, 0, -12, -12, -12, 8, 12, 12, 8, -1, -2, 0, -2, -1],
    [1, 2, 4, 0, 6, 6, -4, -12, -6, -4, 2, 4, 0, -2, -1],
    [1, 4, 2, 6, 6, 0, -4, -6, -12, -4, -1, -2, 0, 4, 2],
    [1, -2, -4, 0, 6, 6, 2, 0, -6, -4, -1, -2, 0, 2, 1],
    [1, -4, -2, 6, 6, 0, -4, -6, 0, 2, 1, 2, 0, -2, -1],
    [1, -2, 2, 0, -6, 0, 2, 6, 0, -4, -1, -2, 0, 4, 2],
    [1, 2, -2, 0, -6, 0, -4, 0, 6, 2, 2, 4, 0, -2, -1],
    [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 1],
    [0, 0, 0, 0, 0, 0, 2, 6, 6, 2, -1, -2, 0, -2, -1],
    [0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, -2, -1],
    [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 0, 0, 0],
    [0, 0, 0, 0, 0, 0, 2, 0, 0, 0, -1, -2, 0, 0, 0],
];

/// The weights of the 12 control points of a regular Loop patch at `(s, t)` (see the
/// module documentation for the layout) and their partial derivatives: entry `[d][k]` is
/// the weight of point `k` in the position (`d = 0`), `d/ds` (1), `d/dt` (2), `d2/ds2` (3),
/// `d2/ds dt` (4) and `d2/dt2` (5).
///
/// The patch is defined on the triangle `s, t >= 0`, `s + t <= 1`; the polynomials are
/// evaluated as they are outside it (no clamping). There, the position weights are
/// non-negative and sum to one; the derivative weights sum to zero.
///
/// ```
/// use krpa_basis::loop_patch_weights;
/// // At corner c0 the patch is Loop's limit mask: 1/2 for the vertex, 1/12 per neighbour.
/// let w = loop_patch_weights(0.0_f64, 0.0);
/// assert!((w[0][0] - 0.5).abs() < 1e-15);
/// assert!(w[0][1..7].iter().all(|&x| (x - 1.0 / 12.0).abs() < 1e-15));
/// assert!(w[0][7..].iter().all(|&x| x == 0.0));
/// let w = loop_patch_weights(0.2_f64, 0.3);
/// assert!((w[0].iter().sum::<f64>() - 1.0).abs() < 1e-15);
/// assert!(w[1..].iter().all(|d| d.iter().sum::<f64>().abs() < 1e-14));
/// ```
pub fn loop_patch_weights<S: Real>(s: S, t: S) -> [[S; 12]; 6] {
    let mono = monomial_derivatives(s, t);
    let twelfth = S::one() / S::from_f64(12.0);
    let mut out = [[S::zero(); 12]; 6];
    for (k, row) in COEFFICIENTS.iter().enumerate() {
        let c: [S; 15] = core::array::from_fn(|m| S::from_f64(f64::from(row[m])));
        for d in 0..6 {
            let mut acc = S::zero();
            for m in 0..15 {
                acc += c[m] * mono[d][m];
            }
            out[d][k] = acc * twelfth;
        }
    }
    out
}

/// The regular Loop patch over `points` (in the order of [`LOOP_PATCH_LATTICE`]) in power
/// form: the coefficients of the monomials `s^i t^j`, `i + j <= 4`, by degree
/// (`1, t, s, t^2, s t, s^2, t^3, ...`, the order [`loop_power_form_derivatives`] takes).
/// Converting once per patch and evaluating the power form is cheaper than
/// [`loop_patch_weights`] per point when a patch is evaluated at many points; the values
/// are the same polynomials (to rounding).
///
/// ```
/// use krpa_basis::{loop_patch_power_form, loop_power_form_derivatives, loop_patch_weights};
/// let pts: [f64; 12] = core::array::from_fn(|k| (k * k) as f64 * 0.1);
/// let c = loop_patch_power_form(&pts);
/// let d = loop_power_form_derivatives(&c, 0.2, 0.3);
/// let w = loop_patch_weights(0.2, 0.3);
/// let direct: f64 = (0..12).map(|k| w[1][k] * pts[k]).sum();
/// assert!((d[1] - direct).abs() < 1e-13);
/// ```
pub fn loop_patch_power_form<P: Linear>(points: &[P; 12]) -> [P; 15] {
    let twelfth = P::Scalar::one() / P::Scalar::from_f64(12.0);
    core::array::from_fn(|m| {
        let mut acc = P::zero();
        for (row, p) in COEFFICIENTS.iter().zip(points) {
            if row[m] != 0 {
                acc = acc.add_scaled(*p, P::Scalar::from_f64(f64::from(row[m])));
            }
        }
        acc.scale(twelfth)
    })
}

/// A power form of [`loop_patch_power_form`] at `(s, t)`: position, `d/ds`, `d/dt`,
/// `d2/ds2`, `d2/ds dt`, `d2/dt2`.
///
/// ```
/// use krpa_basis::{loop_patch_power_form, loop_power_form_derivatives};
/// // The patch of constant points is that constant, with zero derivatives.
/// let c = loop_patch_power_form(&[2.0f64; 12]);
/// let d = loop_power_form_derivatives(&c, 0.4, 0.1);
/// assert!((d[0] - 2.0).abs() < 1e-14 && d[1..].iter().all(|x| x.abs() < 1e-13));
/// ```
pub fn loop_power_form_derivatives<P: Linear>(c: &[P; 15], s: P::Scalar, t: P::Scalar) -> [P; 6] {
    let w = monomial_derivatives(s, t);
    core::array::from_fn(|d| {
        let mut acc = P::zero();
        for (x, &cm) in w[d].iter().zip(c) {
            acc = acc.add_scaled(cm, *x);
        }
        acc
    })
}

/// The 15 monomials of the power form ([`loop_patch_power_form`]'s order `1, t, s, t^2, s t,
/// s^2, ...`) at `(s, t)`, with their five partial derivatives: rows position, `d/ds`, `d/dt`,
/// `d2/ds2`, `d2/ds dt`, `d2/dt2`. [`loop_power_form_derivatives`] is the product of a
/// power form with these rows; computing them once per parameter lets many patches share
/// them (a grid of points evaluated on every face of a mesh).
///
/// ```
/// use krpa_basis::loop_monomial_derivatives;
/// let m = loop_monomial_derivatives(0.5_f64, 0.25);
/// // The monomial s t (index 4) is 1/8, its d/ds is t, its d2/ds dt is 1.
/// assert_eq!((m[0][4], m[1][4], m[4][4]), (0.125, 0.25, 1.0));
/// // s^2 (index 5): d2/ds2 = 2; t^4 (index 10): d2/dt2 = 12 t^2.
/// assert_eq!((m[3][5], m[5][10]), (2.0, 0.75));
/// ```
pub fn loop_monomial_derivatives<S: Real>(s: S, t: S) -> [[S; 15]; 6] {
    monomial_derivatives(s, t)
}

/// Each monomial of [`MONOMIALS`] at `(s, t)` with its five partial derivatives.
fn monomial_derivatives<S: Real>(s: S, t: S) -> [[S; 15]; 6] {
    let mut ps = [S::one(); 5];
    let mut pt = [S::one(); 5];
    let mut int = [S::zero(); 5];
    for i in 1..5 {
        ps[i] = ps[i - 1] * s;
        pt[i] = pt[i - 1] * t;
        int[i] = int[i - 1] + S::one();
    }
    let mut mono = [[S::zero(); 15]; 6];
    for (m, &(i, j)) in MONOMIALS.iter().enumerate() {
        let (i, j) = (i as usize, j as usize);
        let p = |a: usize, b: usize| ps[a] * pt[b];
        mono[0][m] = p(i, j);
        if i >= 1 {
            mono[1][m] = int[i] * p(i - 1, j);
        }
        if j >= 1 {
            mono[2][m] = int[j] * p(i, j - 1);
        }
        if i >= 2 {
            mono[3][m] = int[i] * int[i - 1] * p(i - 2, j);
        }
        if i >= 1 && j >= 1 {
            mono[4][m] = int[i] * int[j] * p(i - 1, j - 1);
        }
        if j >= 2 {
            mono[5][m] = int[j] * int[j - 1] * p(i, j - 2);
        }
    }
    mono
}

/// The regular Loop patch over `points` (in the order of [`LOOP_PATCH_LATTICE`]) as the 15
/// control points of a quartic Bezier triangle, in the layout of
/// [`triangle`](crate::triangle#index-ordering) (`b_{ijk}` at
/// [`triangle_index`](crate::triangle_index)`(4, i, j, k)`), with `i` the weight of corner
/// `c0`, `j` of `c1` and `k` of `c2`: the patch at `(s, t)` is the Bezier triangle at
/// barycentric `(1 - s - t, s, t)`.
///
/// A box-spline patch over one lattice triangle is a polynomial of total degree 4, so it is
/// exactly one quartic Bezier triangle (Lai, *Fortran subroutines for B-nets of box
/// splines on three- and four-directional meshes*, Numer. Algorithms 2, 1992). The points
/// come from the power form ([`loop_patch_power_form`]): the monomial `s^a t^b` has the
/// Bezier ordinates `C(j, a) C(k, b) / (C(4, a + b) C(a + b, a))` (zero where `j < a` or
/// `k < b`), from expanding `s^a t^b (c0 + s + t)^(4 - a - b)` in the barycentric
/// Bernstein basis.
///
/// ```
/// use krpa_basis::{loop_patch_bezier_points, loop_patch_weights, triangle_index};
/// let pts: [f64; 12] = core::array::from_fn(|k| ((k * 7) % 5) as f64);
/// let b = loop_patch_bezier_points(&pts);
/// // The corner ordinate b_{400} is the limit of c0: 1/2 for it, 1/12 per ring point.
/// let limit = 0.5 * pts[0] + pts[1..7].iter().sum::<f64>() / 12.0;
/// assert!((b[triangle_index(4, 4, 0, 0).unwrap()] - limit).abs() < 1e-14);
/// // Inside, the Bernstein sum equals the box spline.
/// let (s, t) = (0.3, 0.2);
/// let w = loop_patch_weights(s, t);
/// let direct: f64 = (0..12).map(|k| w[0][k] * pts[k]).sum();
/// let mut bern = [0.0; 15];
/// krpa_basis::triangle_bernstein_all_into(4, 1.0 - s - t, s, t, &mut bern).unwrap();
/// let bezier: f64 = (0..15).map(|k| bern[k] * b[k]).sum();
/// assert!((bezier - direct).abs() < 1e-14);
/// ```
pub fn loop_patch_bezier_points<P: Linear>(points: &[P; 12]) -> [P; 15] {
    let power = loop_patch_power_form(points);
    let binom = |n: usize, k: usize| -> f64 {
        (0..k).fold(1.0, |acc, m| acc * (n - m) as f64 / (m + 1) as f64)
    };
    let mut out = [P::zero(); 15];
    for (idx, slot) in out.iter_mut().enumerate() {
        // Row r = j + k of the triangle layout holds k = 0..=r.
        let r = (0..=4).find(|&r| (r + 1) * (r + 2) / 2 > idx).unwrap_or(4);
        let k = idx - r * (r + 1) / 2;
        let j = r - k;
        let mut acc = P::zero();
        for (m, &(a, b)) in MONOMIALS.iter().enumerate() {
            let (a, b) = (a as usize, b as usize);
            if a > j || b > k {
                continue;
            }
            let w = binom(j, a) * binom(k, b) / (binom(4, a + b) * binom(a + b, a));
            acc = acc.add_scaled(power[m], P::Scalar::from_f64(w));
        }
        *slot = acc;
    }
    out
}
