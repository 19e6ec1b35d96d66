//! The interpolating sqrt(3) refinement of Labsik and Greiner, on closed and open triangle
//! meshes:
//! the public functions, on the engine ([`Refiner`](crate::Refiner) with
//! [`SchemeKind::InterpolatingSqrt3`], the sqrt(3) split, and the weights of
//! [`krpa_scheme::InterpolatingSqrt3`]).

#[cfg(doc)]
use krpa_scheme::InterpolatingSqrt3;
use krpa_scheme::SchemeKind;

use crate::polymesh::{PolyMesh, refine_levels};
use crate::{Primvar, SubdivError, TopologyDescriptor};

/// Refines a triangle mesh `levels` times by the interpolating sqrt(3) scheme of Labsik
/// and Greiner (*Interpolatory sqrt(3)-subdivision*, Eurographics 2000) and returns every
/// level, the base first.
///
/// Each step keeps every vertex, inserts one point per triangle (the 12-point stencil
/// when its three corners have valence 6, else the mean of the stencils of its irregular
/// corners, [`InterpolatingSqrt3`]) and flips every old edge, as Kobbelt's sqrt(3)
/// ([`sqrt3`](crate::sqrt3)) does: three times as many triangles. New vertices are
/// numbered after the old ones, face by face. Boundaries follow the paper's two-step rule:
/// kept in odd steps (the face points of boundary triangles by the boundary stencils of
/// [`InterpolatingSqrt3`]) and trisected in even ones by the interpolating ternary
/// four-point rule along the boundary, so the boundary converges to that curve
/// (krpa-curve's `ternary_four_point_subdivision`). Equal to OpenMesh's
/// `InterpolatingSqrt3LGT` on closed meshes and on open meshes without ears (OpenMesh
/// never applies its own ear rule; see `tests/interp_sqrt3.rs`). The descriptor's crease
/// and corner tags are taken: a crease of sharpness at least 1 is refined as the boundary,
/// its sharpness decaying by one per step pair; sharpness below 1 refines as smooth.
/// Runs on the engine: [`Refiner`](crate::Refiner) with
/// [`SchemeKind::InterpolatingSqrt3`] and
/// [`PrimvarRefiner::interpolate_all`](crate::PrimvarRefiner::interpolate_all).
///
/// # Errors
/// The validation errors of [`sqrt3`](crate::sqrt3) (faces that are not triangles,
/// non-manifold input, point count, non-finite points, the memory budget; holes are taken
/// as by [`sqrt3`](crate::sqrt3)).
///
/// ```
/// use krpa_subdiv::{TopologyDescriptor, interpolating_sqrt3};
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let levels = interpolating_sqrt3(&TopologyDescriptor::new(4, &[3; 4], &fv), &p, 1).unwrap();
/// assert_eq!((levels[1].num_vertices(), levels[1].num_faces()), (8, 12));
/// // Interpolating: the old vertices stay.
/// assert_eq!(levels[1].points[..4], p[..]);
/// // Face (0, 1, 2): each corner has valence 3, so the point is the mean of the three
/// // corner stencils 8/9 p_c + 4/27 (the two other corners) - 5/27 p_3; with
/// // p_0 + p_1 + p_2 = -p_3 that is (-(8/9 + 8/27) - 15/27) / 3 p_3 = -47/81 p_3.
/// let f = levels[1].points[4];
/// assert!((0..3).all(|k| (f[k] + 47.0 / 81.0 * p[3][k]).abs() < 1e-15));
/// ```
pub fn interpolating_sqrt3<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    interpolating_sqrt3_with_budget(base_mesh, points, levels, crate::DEFAULT_MEMORY_BUDGET)
}

/// [`interpolating_sqrt3`] with a memory budget of `budget` bytes of topology per level.
///
/// # Errors
/// As [`interpolating_sqrt3`];
/// [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a level's topology
/// is estimated above `budget`, before it is allocated.
///
/// ```
/// use krpa_subdiv::{SubdivError, TopologyDescriptor, interpolating_sqrt3_with_budget};
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let d = TopologyDescriptor::new(4, &[3; 4], &fv);
/// let e = interpolating_sqrt3_with_budget(&d, &p, 8, 10_000).unwrap_err();
/// assert!(matches!(e, SubdivError::MemoryBudget { budget: 10_000, .. }));
/// ```
pub fn interpolating_sqrt3_with_budget<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    refine_levels(
        SchemeKind::InterpolatingSqrt3,
        base_mesh,
        points,
        levels,
        budget,
    )
}
