//! # krpa-curve
//!
//! Hermite, Bezier, B-spline and NURBS curves, generic over any [`krpa_core::Linear`] point
//! type, with the operations of the field: evaluation by de Casteljau and de Boor,
//! derivatives, splitting, knot insertion, refinement and removal, degree elevation and
//! reduction, Bezier decomposition, exact conics, differential geometry (Frenet frame,
//! curvature, torsion, rotation-minimising frames), arc length, nearest points,
//! interpolation and least-squares fitting, continuity classification and joins, and curve
//! subdivision (Chaikin, Lane-Riesenfeld, the cubic B-spline rule binary and ternary, the
//! 4-point scheme binary and ternary).
//!
//! ## Place in the layers
//!
//! Depends on krpa-core and krpa-basis. Used by krpa-patch (iso-curves, knot operations
//! through curves), krpa-tri (boundary curves), the `krpa` command and the facade
//! (`krpa::curve`).
//!
//! ```
//! use glam::DVec3;
//! use krpa_curve::{BSplineCurve, BezierCurve, ParametricCurve, curvature, nurbs_circle};
//!
//! // A cubic Bezier curve interpolates its end points.
//! let b = BezierCurve::new(vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::ONE]).unwrap();
//! assert_eq!(b.point(1.0), DVec3::ONE);
//!
//! // A clamped cubic B-spline, and inserting a knot leaves it unchanged.
//! let pts = vec![DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0), DVec3::new(3.0, 0.0, 1.0), DVec3::Z];
//! let c = BSplineCurve::clamped_uniform(pts, 3).unwrap();
//! let d = c.insert_knot(0.3, 1).unwrap();
//! assert!((c.point(0.7) - d.point(0.7)).length() < 1e-12);
//!
//! // The exact NURBS circle of radius 2 has curvature 1/2 everywhere.
//! let circle = nurbs_circle(DVec3::ZERO, DVec3::X, DVec3::Y, 2.0).unwrap();
//! assert!((circle.point(0.3).length() - 2.0).abs() < 1e-14);
//! assert!((curvature(&circle, 0.3).unwrap() - 0.5).abs() < 1e-12);
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
#![cfg_attr(docsrs, feature(doc_cfg))]

mod error;
mod traits;

pub mod bezier;
pub mod bspline;
pub mod conics;
pub mod continuity;
pub mod evaluator;
pub mod fit;
pub mod geometry;
pub mod hermite;
pub mod length;
pub mod nearest;
pub mod nurbs;
pub mod subdivision;

#[cfg(feature = "serde")]
mod serde_impls;
pub use error::CurveError;
pub use traits::ParametricCurve;

/// `t` clamped into `d`, NaN left as NaN (so that evaluation at NaN gives NaN; see
/// [`ParametricCurve`]).
#[inline(always)]
pub(crate) fn clamp_nan<S: krpa_core::Real>(d: &krpa_core::Interval<S>, t: S) -> S {
    if t.is_nan() { t } else { d.clamp(t) }
}

pub use bezier::*;
pub use bspline::*;
pub use conics::*;
pub use continuity::*;
pub use evaluator::*;
pub use fit::*;
pub use geometry::*;
pub use hermite::*;
pub use length::*;
pub use nearest::*;
pub use nurbs::*;
pub use subdivision::*;
