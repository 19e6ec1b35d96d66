//! The modified butterfly scheme: interpolating, triangles split into four; the public
//! functions, on the engine ([`Refiner`](crate::Refiner) with the triangle split and the
//! weights of [`krpa_scheme::Butterfly`]).

#[cfg(doc)]
use krpa_scheme::Butterfly;
use krpa_scheme::SchemeKind;

use crate::polymesh::{PolyMesh, refine_levels};
use crate::{Primvar, SubdivError, TopologyDescriptor};

/// Refines a triangle mesh `levels` times by the modified butterfly scheme of Zorin,
/// Schroeder and Sweldens (*Interpolating subdivision for meshes with arbitrary topology*,
/// SIGGRAPH 1996) and returns every level, the base first.
///
/// Old vertices keep their points; every edge gets a new point and every triangle becomes
/// four. The edge point of an interior edge `(a, b)` ([`Butterfly`]):
/// * when both ends are regular (valence 6), or one end is on the boundary and the other
///   regular, or both are on the boundary: the eight-point butterfly
///   `1/2 (a + b) + 1/8 (c + d) - 1/16 (w_1 + w_2 + w_3 + w_4)`, `c, d` the opposite
///   vertices of the two triangles and `w_i` the vertices across their other edges; a wing
///   across a boundary edge `(x, y)` of the triangle `(x, y, z)` is the reflected point
///   `x + y - z`;
/// * otherwise: the extraordinary stencil `3/4 a + sum s_j e_j` of each end that is interior
///   and of valence `k != 6` (`e_0 = b`, `s_j` of [`Butterfly::extraordinary_weights`]),
///   averaged when both ends are.
///
/// A boundary edge gets the four-point point `(-p + 9 a + 9 b - q) / 16` of the boundary
/// polygon (`p, q` the boundary neighbours of `a` and `b`).
///
/// This is the rule set of OpenMesh's `ModifiedButterflyT`. The regular and extraordinary
/// stencils are those of the paper; the special stencils of Zorin's later work for interior
/// edges next to the boundary are not built: there the reflected wings above are used.
///
/// Runs on the engine: [`Refiner`](crate::Refiner) with [`SchemeKind::Butterfly`] and
/// [`PrimvarRefiner::interpolate_all`](crate::PrimvarRefiner::interpolate_all). Old
/// vertices keep their indices; new vertex `V + e` is on edge `e` of the level before
/// ([`Level::edge_vertices`](crate::Level::edge_vertices) of
/// [`Refiner::level`](crate::Refiner::level), OpenSubdiv's edge order), and the faces are
/// the triangle split's ([`Refiner::faces`](crate::Refiner::faces)).
///
/// # Errors
/// [`SubdivError`] for faces that are not triangles, non-manifold or inconsistently oriented
/// meshes, interior vertices of valence below 3, or a
/// point count that is not the vertex count (creases, corners and holes are taken: a hole
/// is refined, its child faces left out of the output, as OpenSubdiv's);
/// [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a level would need more than
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) bytes of topology (or `levels`
/// is so large that the levels' bookkeeping alone would), [`SubdivError::NonFinite`](crate::SubdivError::NonFinite) for a
/// NaN or infinite point.
///
/// ```
/// use krpa_subdiv::{TopologyDescriptor, butterfly};
/// // An octahedron (all valence 4): the edge point between two poles' neighbours uses the
/// // valence-4 stencil 3/4 a + 3/8 b - 1/8 (opposite of b) from both ends.
/// let p: [[f64; 3]; 6] = [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
/// let fv = [0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5];
/// let l = butterfly(&TopologyDescriptor::new(6, &[3; 8], &fv), &p, 1).unwrap();
/// assert_eq!((l[1].num_vertices(), l[1].num_faces()), (18, 32));
/// assert_eq!(&l[1].points[..6], &p[..]);
/// // Edge 0 joins vertices 0 and 2: (3/4 p_0 + 3/8 p_2 - 1/8 p_3 = (3/4, 1/2, 0)) averaged
/// // with (3/4 p_2 + 3/8 p_0 - 1/8 p_1 = (1/2, 3/4, 0)).
/// assert_eq!(l[1].points[6], [0.625, 0.625, 0.0]);
/// ```
pub fn butterfly<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    butterfly_with_budget(base_mesh, points, levels, crate::DEFAULT_MEMORY_BUDGET)
}

/// [`butterfly`] with a memory budget of `budget` bytes of topology per level instead of
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) (the estimate
/// [`Refiner::set_memory_budget`](crate::Refiner::set_memory_budget) compares).
///
/// # Errors
/// As [`butterfly`]; [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a
/// level's topology is estimated above `budget`, before it is allocated.
///
/// ```
/// use krpa_subdiv::{SubdivError, TopologyDescriptor, butterfly_with_budget};
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let d = TopologyDescriptor::new(4, &[3; 4], &fv);
/// assert_eq!(butterfly_with_budget(&d, &p, 2, usize::MAX).unwrap().len(), 3);
/// let e = butterfly_with_budget(&d, &p, 8, 10_000).unwrap_err();
/// assert!(matches!(e, SubdivError::MemoryBudget { budget: 10_000, .. }));
/// ```
pub fn butterfly_with_budget<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    refine_levels(SchemeKind::Butterfly, base_mesh, points, levels, budget)
}
