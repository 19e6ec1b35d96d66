//! Doo-Sabin and Peters and Reif's mid-edge scheme: the public functions, on the engine
//! ([`Refiner`](crate::Refiner) with the dual and mid-edge splits and the weights of
//! [`krpa_scheme::DooSabin`] and [`krpa_scheme::MidEdge`]).

use krpa_scheme::SchemeKind;
#[cfg(doc)]
use krpa_scheme::{DooSabin, MidEdge};

use crate::polymesh::{PolyMesh, refine_levels};
use crate::{Primvar, SubdivError, TopologyDescriptor};

/// Refines a polygon mesh `levels` times by Doo and Sabin's scheme (D. Doo and M. Sabin,
/// *Behaviour of recursive division surfaces near extraordinary points*, CAD 10(6), 1978) and
/// returns every level, the base first.
///
/// Every corner `(f, v)` becomes a vertex, `sum alpha_i p_i` over the corners of `f` with the
/// weights of [`DooSabin`] (`alpha_0 = (n + 5) / (4n)` on `v` itself); new faces are the
/// corners of every old face, a quad for every interior edge and an `n`-gon for every
/// interior vertex of valence `n`. Vertex `h` of the child is corner `h` of the parent's
/// face-vertex list. On a closed mesh the child has `V + E + F` faces and every vertex has
/// valence 4.
///
/// Creases and corners (the descriptor's tags, OpenSubdiv's sharpness): an interior edge
/// of sharpness at least 1 refines by Chaikin's rule, its two faces sharing its points
/// `3/4 a + 1/4 b` and `1/4 a + 3/4 b` (the corners beside it merge), so a crease chain
/// becomes Chaikin points ([`CurveRule::QuadraticBSpline`](krpa_scheme::CurveRule::QuadraticBSpline)) of
/// the chain; a sharp vertex (or one with three or more crease edges) keeps a point at its
/// position; sharpness decays by one per step and a sharpness in `(0, 1)` blends the corner
/// points beside it towards the sharp ones (OpenSubdiv's blend). The topology is described
/// in the engine's dual split. Sharpness 0 is the untagged result.
///
/// Boundaries: no extra rule and no faces for boundary edges and vertices, so the boundary
/// of the child runs through the corner points of the boundary faces (CGAL's
/// `DooSabin_subdivision` does the same; Doo and Sabin's paper treats closed meshes only).
/// Isolated vertices disappear.
///
/// # Errors
/// [`SubdivError`] for non-manifold or inconsistently oriented meshes, faces of fewer than
/// three vertices or repeating a vertex, interior vertices of valence 2 (which would give a
/// face of two vertices; CGAL makes that 2-gon), NaN or negative sharpness, or a point
/// count that is not the vertex count (holes are taken: a hole is refined, the child faces
/// overlapping it left out of the output; see the engine's dual split);
/// [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a level would need more than
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) bytes of topology (or `levels`
/// is so large that the levels' bookkeeping alone would), [`SubdivError::NonFinite`](crate::SubdivError::NonFinite) for a
/// NaN or infinite point.
///
/// ```
/// use krpa_subdiv::{TopologyDescriptor, doo_sabin};
/// // The unit cube: 24 vertices and 6 + 12 + 8 faces; each corner point of a face is
/// // (9 p + 3 (p_prev + p_next) + p_opposite) / 16 = 1/4 and 3/4 of the edge.
/// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
/// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
/// let l = doo_sabin(&TopologyDescriptor::new(8, &[4; 6], &fv), &p, 1).unwrap();
/// assert_eq!((l[1].num_vertices(), l[1].num_faces()), (24, 26));
/// assert_eq!(l[1].points[0], [0.25, 0.25, 0.0]);
/// // Edge (0, 1) infinitely sharp: its Chaikin points are child vertices, each shared by the
/// // edge's two faces, and the edge's quad is gone.
/// let d = TopologyDescriptor::new(8, &[4; 6], &fv).with_creases(&[[0, 1]], &[10.0]);
/// let c = doo_sabin(&d, &p, 1).unwrap();
/// let at = |q: [f64; 3]| c[1].points.iter().position(|&x| x == q).unwrap() as u32;
/// let (a, b) = (at([0.25, 0.0, 0.0]), at([0.75, 0.0, 0.0]));
/// let sharing = (0..c[1].num_faces())
///     .filter(|&f| c[1].face(f).contains(&a) && c[1].face(f).contains(&b))
///     .count();
/// assert_eq!(sharing, 2);
/// ```
pub fn doo_sabin<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    doo_sabin_with_budget(base_mesh, points, levels, crate::DEFAULT_MEMORY_BUDGET)
}

/// [`doo_sabin`] with a memory budget of `budget` bytes of topology per level instead of
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) (the estimate
/// [`Refiner::set_memory_budget`](crate::Refiner::set_memory_budget) compares).
///
/// # Errors
/// As [`doo_sabin`]; [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a
/// level's topology is estimated above `budget`, before it is allocated.
///
/// ```
/// use krpa_subdiv::{SubdivError, TopologyDescriptor, doo_sabin_with_budget};
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let d = TopologyDescriptor::new(4, &[3; 4], &fv);
/// assert_eq!(doo_sabin_with_budget(&d, &p, 2, usize::MAX).unwrap().len(), 3);
/// let e = doo_sabin_with_budget(&d, &p, 8, 10_000).unwrap_err();
/// assert!(matches!(e, SubdivError::MemoryBudget { budget: 10_000, .. }));
/// ```
pub fn doo_sabin_with_budget<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    refine_levels(SchemeKind::DooSabin, base_mesh, points, levels, budget)
}

/// Refines a polygon mesh `levels` times by the mid-edge scheme of J. Peters and U. Reif
/// (*The simplest subdivision scheme for smoothing polyhedra*, ACM TOG 16(4), 1997) in its
/// basic form, and returns every level, the base first.
///
/// Every edge becomes a vertex at its midpoint ([`MidEdge`]); new faces are, for every old
/// face, the midpoints of its edges and, for every interior vertex, the midpoints of its
/// edges. Vertex `e` of the child is edge `e` of the parent (edges numbered in the order in
/// which the faces first use them). After one step every vertex of a closed mesh has valence
/// 4; on a regular quad grid the limit is the four-direction (Zwart-Powell) box spline.
///
/// Creases and corners: an interior edge of sharpness at least 1 gives two child vertices,
/// its Chaikin points, instead of its midpoint, so a crease chain refines by Chaikin's rule
/// ([`CurveRule::QuadraticBSpline`](krpa_scheme::CurveRule::QuadraticBSpline)); a sharp
/// vertex (or one with three or more crease edges) keeps a point at its position, its
/// face fanned around it; sharpness decays by one per step; a sharpness in `(0, 1)` moves
/// nothing (a midpoint is the mean of the edge's two Chaikin points).
///
/// Boundaries: boundary edges give vertices, boundary vertices no face (as OpenMesh's
/// `MidpointT`). Isolated vertices disappear.
///
/// # Errors
/// As [`doo_sabin`], except that boundary vertices with several fans are accepted (one
/// step on an open mesh makes them: the faces of a boundary vertex meet only at the
/// midpoints of its interior edges). OpenMesh aborts on interior vertices of valence 2.
///
/// ```
/// use krpa_subdiv::{TopologyDescriptor, mid_edge};
/// // A tetrahedron becomes an octahedron: 6 vertices, 4 + 4 triangles.
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let l = mid_edge(&TopologyDescriptor::new(4, &[3; 4], &fv), &p, 1).unwrap();
/// assert_eq!((l[1].num_vertices(), l[1].num_faces()), (6, 8));
/// assert_eq!(l[1].points[0], [1.0, 0.0, 0.0]);
/// ```
pub fn mid_edge<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    mid_edge_with_budget(base_mesh, points, levels, crate::DEFAULT_MEMORY_BUDGET)
}

/// [`mid_edge`] with a memory budget of `budget` bytes of topology per level instead of
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) (the estimate
/// [`Refiner::set_memory_budget`](crate::Refiner::set_memory_budget) compares).
///
/// # Errors
/// As [`mid_edge`]; [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a
/// level's topology is estimated above `budget`, before it is allocated.
///
/// ```
/// use krpa_subdiv::{SubdivError, TopologyDescriptor, mid_edge_with_budget};
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let d = TopologyDescriptor::new(4, &[3; 4], &fv);
/// assert_eq!(mid_edge_with_budget(&d, &p, 2, usize::MAX).unwrap().len(), 3);
/// let e = mid_edge_with_budget(&d, &p, 8, 10_000).unwrap_err();
/// assert!(matches!(e, SubdivError::MemoryBudget { budget: 10_000, .. }));
/// ```
pub fn mid_edge_with_budget<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    refine_levels(SchemeKind::MidEdge, base_mesh, points, levels, budget)
}
