//! # krpa-subdiv
//!
//! Subdivision **refinement**, the analogue of OpenSubdiv's `Vtr` and `Far` layers, on top
//! of the rules in [`krpa_scheme`]:
//!
//! ## Place in the layers
//!
//! Depends on krpa-core and krpa-scheme (its rules), krpa-basis and krpa-patch (the limit
//! surface's patches), and krpa-mesh behind the `mesh` feature. Used by the `krpa` command
//! and the facade (`krpa::subdiv`); nothing below depends on it.
//!
//! * [`TopologyDescriptor`]: the base mesh as flat slices (face sizes, face-vertex indices,
//!   creases, corners, holes), validated by [`Refiner::new`] into a [`Level`] of CSR
//!   relations with OpenSubdiv's sharpening of boundaries, corners and non-manifold
//!   features;
//! * [`Refiner::refine_uniform`]: uniform refinement by index arithmetic (an n-gon becomes
//!   n quads for Catmull-Clark and bilinear, a triangle four triangles for Loop), with the
//!   parent-to-child maps of each [`Refinement`] and a memory budget;
//! * [`PrimvarRefiner`]: interpolation of any [`Primvar`] (positions, UVs, colours in f32 or
//!   f64) level by level, including semi-sharp creases and their fractional blends, and
//!   [`PrimvarRefiner::limit`] for limit positions and tangents at the vertices of a level;
//! * [`StencilTable`]: refined and limit points as weighted sums of the base points, with
//!   [`StencilTable::apply`] for repeated evaluation, and [`CompactStencilTable`] (runs of
//!   equal-size rows, 16-bit indices, `f32` or `f64` weights: [`StencilPrecision`]) for
//!   moving fewer bytes per application;
//! * [`sqrt3`], [`doo_sabin`], [`butterfly`], [`mid_edge`], [`kobbelt`] and
//!   [`interpolating_sqrt3`]: the schemes OpenSubdiv lacks as one-call functions returning
//!   every level as a [`PolyMesh`], run on the same engine ([`Refiner`] with their splits:
//!   sqrt(3) with edge flips, the dual and mid-edge splits, the triangle and quad 1-to-4
//!   splits; [`PrimvarRefiner`] with their weights), checked against OpenMesh, CGAL and
//!   krpa-curve; errors are [`SubdivError`]s; [`sqrt3_limit`] gives sqrt(3)'s limit
//!   positions on closed meshes;
//! * with the `mesh` feature, `MeshTopology::from_mesh` and `Refiner::to_mesh`: conversions
//!   from and to `krpa_mesh::SurfaceMesh` with its sharpness and hole tags.
//!
//! Bad input gives a [`SubdivError`] naming the element; nothing here panics on user data.
//! What OpenSubdiv accepts is accepted: repeated vertices in a face become degenerate,
//! non-manifold edges, and tags OpenSubdiv skips with a warning are skipped and listed as
//! [`TopologyWarning`]s.
//!
//! ```
//! use glam::DVec3;
//! use krpa_scheme::{Options, SchemeKind};
//! use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
//!
//! // The unit cube, one Catmull-Clark step.
//! let p: Vec<DVec3> = (0..8)
//!     .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
//!     .collect();
//! let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
//! let d = TopologyDescriptor::new(8, &[4; 6], &fv);
//! let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
//! r.refine_uniform(1).unwrap();
//! let l1 = PrimvarRefiner::new(&r).interpolate(1, &p).unwrap();
//! // A corner of valence 3: (Q + 2 R + (n - 3) V) / n = 2/9 (1, 1, 1) (Catmull and Clark 1978).
//! assert!((l1[0] - DVec3::splat(2.0 / 9.0)).length() < 1e-15);
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
#![cfg_attr(docsrs, feature(doc_cfg))]
// Index loops mirror the CSR relations (several parallel arrays per component).
#![allow(clippy::needless_range_loop)]

mod butterfly;
mod descriptor;
mod dual;
mod eigen;
mod error;
mod fvar;
mod interp_sqrt3;
mod kobbelt;
mod level;
mod limit;
mod limit_step;
#[cfg(feature = "mesh")]
mod mesh;
mod par;
mod polymesh;
mod primvar;
mod refine;
mod rules;
#[cfg(feature = "serde")]
mod serde_impls;
mod sharpness;
mod split;
mod sqrt3;
mod stencil;
mod surface;
mod varying;
mod warning;

pub use butterfly::{butterfly, butterfly_with_budget};
pub use descriptor::TopologyDescriptor;
pub use dual::{doo_sabin, doo_sabin_with_budget, mid_edge, mid_edge_with_budget};
pub use eigen::{
    EigenAnalysis, EigenError, MAX_VALENCE, ReifTest, SubdivisionMatrix, VertexConfig,
    eigenvalue_table,
};

pub use error::SubdivError;
pub use fvar::{FVarChannel, FVarRefiner};
pub use interp_sqrt3::{interpolating_sqrt3, interpolating_sqrt3_with_budget};
pub use kobbelt::{kobbelt, kobbelt_with_budget};
pub use level::Level;
#[cfg(feature = "mesh")]
#[cfg_attr(docsrs, doc(cfg(feature = "mesh")))]
pub use mesh::{
    MeshConversionError, MeshTopology, fvar_mode_from_tags, options_from_tags, options_to_tags,
};
pub use polymesh::PolyMesh;
#[allow(deprecated)]
pub use polymesh::SchemeError;
pub use primvar::{Primvar, PrimvarRefiner};
pub use refine::{
    DEFAULT_MEMORY_BUDGET, Faces, LevelEstimate, Refinement, Refiner, VertexOrder, refine,
};
pub use sharpness::{SharpEdge, SharpFeatures, SharpVertex};
pub use sqrt3::{sqrt3, sqrt3_limit, sqrt3_with_budget};
pub use stencil::{CompactStencilTable, StencilPrecision, StencilTable};
#[cfg(feature = "patch")]
pub use surface::PatchExport;
pub use surface::{
    Curvature, EvalError, FaceVaryingSurface, LimitPoint, LimitSurface, MAX_EDGE_RATE, Tessellation,
};
pub use warning::TopologyWarning;

/// The most vertices a face may have: 65535, OpenSubdiv's `Vtr::VALENCE_LIMIT`. The corner
/// of a face is stored as a 16-bit index (see [`Level::vertex_face_corners`]).
///
/// ```
/// use krpa_subdiv::{MAX_FACE_SIZE, Refiner, SubdivError, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// let n = MAX_FACE_SIZE + 1;
/// let fv: Vec<u32> = (0..n as u32).collect();
/// let sizes = [n as u32];
/// let d = TopologyDescriptor::new(n, &sizes, &fv);
/// let e = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap_err();
/// assert_eq!(e, SubdivError::FaceTooLarge { face: 0, size: n, max: MAX_FACE_SIZE });
/// ```
pub const MAX_FACE_SIZE: usize = u16::MAX as usize;
