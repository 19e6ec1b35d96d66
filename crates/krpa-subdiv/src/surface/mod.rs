//! The limit surface as a parametric surface over the base faces.
//!
//! [`LimitSurface`] evaluates the Catmull-Clark and Loop limit surfaces exactly at any
//! `(base face, u, v)`: position, first and second partial derivatives and the
//! normal. The parameterisation is OpenSubdiv's (and Bfr's) for quads: `u` runs from the
//! face's corner 0 to corner 1, `v` from corner 0 to corner 3.
//!
//! The method is feature-adaptive refinement (Niessner, Loop, Meyer and DeRose,
//! *Feature-adaptive GPU rendering of Catmull-Clark subdivision surfaces*, TOG 31, 2012): the
//! face is a bicubic B-spline patch when its 4 x 4 neighbourhood is regular (Catmull and
//! Clark 1978; the uniform cubic B-spline basis of krpa-basis), also when one or two of its
//! edges are infinitely sharp or on the boundary with regular crease or corner vertices (the
//! crease rules are the cubic B-spline's with phantom points `2 P_0 - P_1`). Otherwise the
//! neighbourhood (two rings of faces) is refined once by the engine, [`Refiner`], and the
//! quadrant holding `(u, v)` is evaluated in its place, until it is regular. Semi-sharp
//! creases decay to smooth within `ceil(sharpness)` steps, and a point at distance `d` from
//! an extraordinary vertex is reached in about `log2(1 / d)` steps; a point exactly at an
//! irregular vertex takes its limit from the vertex's limit mask (exact for smooth, crease and
//! corner rules once sharpness has decayed).
//!
//! A quad with one smooth interior extraordinary vertex (all else regular) is evaluated by
//! Stam's method without any local refinement: Stam's subdivision matrix and picking
//! matrices, read off the engine once per valence, applied to its `2n + 8` control points
//! (Stam, SIGGRAPH 1998; see `stam.rs`). Refined pieces use it too once they reach that
//! configuration.
//!
//! Non-quad faces follow OpenSubdiv Bfr's parameterisation: an `n`-gon has one sub-face per
//! corner, the quad of the first refinement at that corner, laid out as half-tiles in a grid
//! `udim` tiles wide ([`LimitSurface::evaluate`] takes Bfr's `(u, v)`,
//! [`LimitSurface::evaluate_subface`] the normalised sub-face coordinates).
//!
//! Loop (`tri.rs`): triangles in Bfr's barycentric `(u, v)`; regular triangles are quartic
//! three-direction box-spline patches over 12 points (Stam, *Evaluation of Loop subdivision
//! surfaces*, SIGGRAPH 1998 course notes; the basis in krpa-basis), straight infinitely sharp
//! or boundary creases through their corners boundary rules of the patch (phantom points by
//! the parallelogram rule); everything else is refined locally as above, a triangle into
//! its three corner children and the middle one. Regular triangles are exported as quartic
//! Bezier triangles (`patches.rs`, feature `patch`).
//!
//! Face-varying data (`fvar.rs`): [`FaceVaryingSurface`] evaluates a channel at the same
//! `(face, u, v)` as OpenSubdiv's Bfr does, the limit surface of the channel's own topology
//! (seams as boundaries, sharpened by the linear-interpolation mode), linear per face under
//! mode `all`.
//!
//! Not built yet: Stam's eigenbasis method for Loop (pieces next to one extraordinary
//! vertex are refined locally instead).

mod corner;
mod curvature;
mod eval;
mod fvar;
#[cfg(feature = "patch")]
mod patches;
mod stam;
mod tessellate;
mod tessellate_rates;
mod tri;

pub use curvature::Curvature;
pub use eval::{EvalError, LimitPoint, LimitSurface};
pub use fvar::FaceVaryingSurface;
#[cfg(feature = "patch")]
pub use patches::PatchExport;
pub use tessellate::Tessellation;
pub use tessellate_rates::MAX_EDGE_RATE;
