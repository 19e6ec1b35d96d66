//! # krpa-basis
//!
//! Weights only: the polynomial bases behind krpa's curves and surfaces. Control points
//! appear only as generic [`Linear`](krpa_core::Linear) slices in the few operations that
//! are pure changes of basis (degree elevation, power-form conversion, blossoms).
//!
//! ## Place in the layers
//!
//! Depends on krpa-core only. Used by krpa-curve, krpa-patch and krpa-tri (their
//! bases and knot vectors), krpa-subdiv (patch export) and the facade (`krpa::basis`).
//!
//! * [`mod@bernstein`]: the Bernstein basis on `[0, 1]` with derivatives, degree elevation and
//!   conversion to and from the power basis (*The NURBS Book*, chapter 1; Farin, *CAGD*).
//! * [`KnotVector`]: validated knot vectors, span search and the B-spline basis with its
//!   derivatives (*The NURBS Book*, chapter 2).
//! * [`triangle`]: the barycentric Bernstein basis over a triangle, with its index layout.
//! * [`hermite`]: the cubic Hermite basis `F1..F4` and its derivatives.
//! * [`matrix`]: 4x4 (and degree-`n`) basis matrices in the convention `Q(t) = U M G`.
//! * [`blossom`]: polar forms of Bezier and B-spline segments.
//! * [`box_spline`]: the quartic three-direction box spline, the basis of a regular Loop
//!   patch (12 control points), with first and second derivatives.
//!
//! Nothing here clamps a parameter: the bases are polynomials (piecewise, for B-splines,
//! whose [`KnotVector`] methods clamp into the domain), and curve types clamp before they
//! call in. Errors on caller data are [`BasisError`] and [`KnotError`] values naming the
//! offending index or count.
//!
//! ```
//! use krpa_basis::{KnotVector, bernstein_all};
//! let kv = KnotVector::<f64>::clamped_uniform(4, 3).unwrap();
//! let span = kv.find_span(0.5);
//! let mut n = [0.0; 4];
//! kv.basis_funs(span, 0.5, &mut n);
//! // A clamped cubic with no interior knots has the cubic Bernstein basis: 1/8, 3/8, 3/8, 1/8.
//! assert!((n[1] - 0.375).abs() < 1e-15);
//! assert_eq!(bernstein_all(3, 0.5), vec![0.125, 0.375, 0.375, 0.125]);
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
#![cfg_attr(docsrs, feature(doc_cfg))]
// The algorithms follow the published index notation (The NURBS Book, Farin); iterator
// rewrites of those loops would obscure the correspondence with the references.
#![allow(clippy::needless_range_loop)]

pub mod bernstein;
pub mod blossom;
pub mod box_spline;
mod error;
pub mod hermite;
mod knots;
pub mod matrix;
pub mod triangle;

#[cfg(feature = "serde")]
mod serde_impls;
pub use bernstein::{
    MAX_ELEVATED_DEGREE, bernstein, bernstein_all, bernstein_all_into, bernstein_ders,
    bernstein_to_power_matrix, bezier_to_power, binomial, elevate_bezier_points,
    elevate_bezier_points_by, elevation_matrix, elevation_matrix_by, horner,
    power_to_bernstein_matrix, power_to_bezier,
};
pub use blossom::{bezier_blossom, bspline_blossom};
pub use box_spline::{
    LOOP_PATCH_LATTICE, loop_monomial_derivatives, loop_patch_bezier_points, loop_patch_power_form,
    loop_patch_weights, loop_power_form_derivatives,
};
pub use error::BasisError;
pub use hermite::{hermite_basis, hermite_basis_d1, hermite_basis_d2, hermite_basis_ders};
pub use knots::{KnotError, KnotVector, basis_funs_in};
pub use matrix::{
    Mat4, bezier_matrix, bezier_matrix_n, bspline_matrix, bspline_matrix_n, cardinal_matrix,
    catmull_rom_matrix, hermite_matrix, matrix_form_derivatives, matrix_form_derivatives_n,
    matrix_weights,
};
#[doc(hidden)]
#[allow(deprecated)]
pub use matrix::{eval_matrix_form, eval_matrix_form_n};
#[doc(hidden)]
#[allow(deprecated)]
pub use triangle::triangle_count;
pub use triangle::{
    num_triangle_points, triangle_bernstein, triangle_bernstein_all, triangle_bernstein_all_into,
    triangle_ijk, triangle_index,
};
