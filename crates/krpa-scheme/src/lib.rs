//! # krpa-scheme
//!
//! Subdivision **rules** only, the analogue of OpenSubdiv's `Sdc` layer: no mesh, no
//! refinement. Given a description of a face, edge or vertex neighbourhood, a [`Scheme`]
//! writes the weights of the new point into a caller-owned [`Mask`].
//!
//! ## Place in the layers
//!
//! Depends on no other krpa crate. Used by krpa-subdiv (every weight it applies comes
//! from here), the `krpa` command and the facade (`krpa::scheme`).
//!
//! * [`Options`]: boundary interpolation, creasing method, Catmull-Clark triangle weights.
//! * [`Crease`]: sharpness decay (uniform and Chaikin), vertex [`Rule`]s (smooth, dart,
//!   crease, corner) and the fractional blend when a semi-sharp feature decays to smooth.
//! * [`Bilinear`], [`CatmullClark`], [`Loop`]: refinement masks for face, edge and vertex
//!   points, limit-position masks and limit-tangent masks, with OpenSubdiv's conventions
//!   (`opensubdiv/sdc/*.h`, OpenSubdiv 3.5) so that results agree with it to rounding.
//! * [`CurveRule`]: the crease and boundary curve rules (cubic and ternary cubic B-spline,
//!   Chaikin, 4-point) and [`semi_sharp_blend`], the semi-sharp blend of every scheme.
//! * [`LoopWeights`]: Loop's original or Warren's smooth vertex weight.
//! * [`MidEdgeWeights`]: the mid-edge scheme's basic midpoints or its improved mask at
//!   extraordinary faces.
//! * [`Sqrt3`], [`DooSabin`], [`Butterfly`], [`MidEdge`], [`Kobbelt`]: the weights of the
//!   schemes OpenSubdiv does not have (no creases; refined by `krpa-subdiv`'s own splits).
//!
//! Sharpness is `f32` as in OpenSubdiv; weights are `f64`.
//!
//! ```
//! use krpa_scheme::{CatmullClark, EdgeNeighborhood, Mask, Options, Scheme};
//! let mut mask = Mask::new();
//! // A smooth edge between two quads: 1/4 on each end and on each face point.
//! CatmullClark::edge_vertex_mask(
//!     &Options::default(), &EdgeNeighborhood::new(0.0, &[4, 4]), &mut mask, None, None);
//! assert_eq!(mask.vertex, vec![0.25, 0.25]);
//! assert_eq!(mask.face, vec![0.25, 0.25]);
//! assert_eq!(mask.sum(), 1.0);
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
#![cfg_attr(docsrs, feature(doc_cfg))]

mod crease;
mod curve_rules;
mod extra;
mod fvar;
mod interp_sqrt3;
mod limits;
mod mask;
mod options;
mod schemes;

pub use crease::{
    Crease, LOOP_PHANTOM_POINT_WEIGHTS, PHANTOM_POINT_WEIGHTS, Rule, SHARPNESS_INFINITE,
    SHARPNESS_SMOOTH, is_infinite, is_semi_sharp, is_sharp, is_smooth,
};
pub use curve_rules::{CurveMask, CurveRule, blend_masks, semi_sharp_blend};
pub use extra::{Butterfly, DooSabin, Kobbelt, MidEdge, Sqrt3};
pub use fvar::{FVarLinearInterpolation, FVarRules, UnknownFVarMode};
pub use interp_sqrt3::InterpolatingSqrt3;
pub use limits::ring_harmonics;
pub use mask::{EdgeNeighborhood, Mask, Scheme, SchemeKind, Split, VertexNeighborhood};
pub use options::{
    BoundaryInterpolation, CreasingMethod, LoopWeights, MidEdgeWeights, Options,
    TriangleSubdivision,
};
pub use schemes::{Bilinear, CatmullClark, Loop};
