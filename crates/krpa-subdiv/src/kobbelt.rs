//! Kobbelt's interpolatory quad scheme on quad nets, with virtual points at extraordinary
//! interior and boundary vertices; the public functions, on the engine ([`Refiner`](crate::Refiner)
//! with the quad split and the weights of [`krpa_scheme::Kobbelt`]).

#[cfg(doc)]
use krpa_scheme::Kobbelt;
use krpa_scheme::SchemeKind;

use crate::polymesh::{PolyMesh, refine_levels};
use crate::{Primvar, SubdivError, TopologyDescriptor};

/// Refines a quad net `levels` times by Kobbelt's interpolatory scheme (L. Kobbelt,
/// *Interpolatory subdivision on open quadrilateral nets with arbitrary topology*,
/// Eurographics 1996) and returns every level, the base first.
///
/// Every quad is split into four; old vertices keep their points. The point of an edge
/// `(a, b)` is the four-point rule along the grid line through it,
/// `(-w, 1/2 + w, 1/2 + w, -w)` with `w = 1/16` ([`Kobbelt`]) on
/// `(a', a, b, b')`, `a'` the vertex behind `a` on that line; the point of a face is the
/// same rule applied to the new points of the face's two opposite edges and of the two
/// parallel edges beyond them. On a regular net this is the tensor product of the
/// four-point curve scheme, which reproduces bicubic polynomials.
///
/// Open nets: where the grid line ends (at the boundary, or at a corner of the net) the
/// missing point is the linear extrapolation `2 a - b` (the usual end rule of the
/// four-point scheme, also krpa-curve's), for edge
/// points and for the edge points used by face points alike, so the boundary polygon is
/// refined by the four-point curve scheme on its own (patches join with C0 continuity) and
/// straight boundary pieces stay straight.
///
/// Interior vertices may have any valence from 3: at an extraordinary interior vertex `p`
/// the point behind `p` on the line from a neighbour `q` is Kobbelt's virtual point
/// ([`Kobbelt::virtual_opposite_weights`]: the ring's degree-2 trigonometric interpolant
/// reflected through `p`, the real opposite neighbour at valence 4), and on a net with such
/// a vertex every face point is the mean of the rule's two directions.
///
/// Boundary vertices may have any valence (Kobbelt's rule at extraordinary boundary
/// vertices, derived from the scheme's definition since the paper's text was not at hand):
/// the boundary is a curve of the scheme, the four-point curve of the boundary polygon on
/// its own, continued through every boundary vertex and ended at the net's corners (one
/// face) by the extrapolation above; every grid line from the interior ends at the boundary
/// vertex it reaches, so the point behind a boundary vertex `p` on the line from an interior
/// neighbour `q` is the virtual point `2 p - q` that continues the line straight through
/// `p`, at every valence, as at a regular boundary vertex (3 edges), where it is already
/// the rule; and as at extraordinary interior vertices, face points are the mean of the
/// two directions on a net with a boundary vertex of more than two faces. So the regular
/// boundary keeps its rule, a straight boundary stays straight, the input is interpolated
/// and cubics are reproduced on the regular part (`tests/kobbelt.rs`).
///
/// Runs on the engine: [`Refiner`](crate::Refiner) with [`SchemeKind::Kobbelt`] and
/// [`PrimvarRefiner::interpolate_all`](crate::PrimvarRefiner::interpolate_all). Old
/// vertices keep their indices; new vertex `V + f` is in face `f`, new vertex `V + F + e`
/// on edge `e` of the level before ([`Level::edge_vertices`](crate::Level::edge_vertices)
/// of [`Refiner::level`](crate::Refiner::level), OpenSubdiv's edge order), as the quad
/// split numbers them for every scheme ([`Refiner::faces`](crate::Refiner::faces)).
///
/// # Errors
/// [`SubdivError::Extraordinary`](crate::SubdivError::Extraordinary) at an interior vertex
/// of valence below 3, [`SubdivError::NotQuad`](crate::SubdivError::NotQuad) for other
/// polygons, and the other [`SubdivError`]s for non-manifold or inconsistently oriented
/// meshes, or a point count that is not the vertex
/// count (creases, corners and holes are taken: a hole is refined, its child faces left
/// out of the output, as OpenSubdiv's);
/// [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a level would need more than
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) bytes of topology (or `levels`
/// is so large that the levels' bookkeeping alone would), [`SubdivError::NonFinite`](crate::SubdivError::NonFinite) for a
/// NaN or infinite point.
///
/// ```
/// use krpa_subdiv::{TopologyDescriptor, kobbelt};
/// // A 3 x 1 strip of quads with heights 0, 1, 8, 27 (x^3) along x: the new point in the
/// // middle of the strip lies on the cubic, (1.5, y, 3.375).
/// let mut p = Vec::new();
/// for y in [0.0, 1.0] {
///     for x in 0..4 {
///         p.push([x as f64, y, (x as f64).powi(3)]);
///     }
/// }
/// let fv = [0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6];
/// let l = kobbelt(&TopologyDescriptor::new(8, &[4; 3], &fv), &p, 1).unwrap();
/// assert_eq!((l[1].num_vertices(), l[1].num_faces()), (8 + 10 + 3, 12));
/// assert!(l[1].points.iter().any(|q| q == &[1.5, 0.0, 3.375]));
/// ```
pub fn kobbelt<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    kobbelt_with_budget(base_mesh, points, levels, crate::DEFAULT_MEMORY_BUDGET)
}

/// [`kobbelt`] with a memory budget of `budget` bytes of topology per level instead of
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) (the estimate
/// [`Refiner::set_memory_budget`](crate::Refiner::set_memory_budget) compares).
///
/// # Errors
/// As [`kobbelt`]; [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a
/// level's topology is estimated above `budget`, before it is allocated.
///
/// ```
/// use krpa_subdiv::{SubdivError, TopologyDescriptor, kobbelt_with_budget};
/// // A 3 x 3 grid of quads.
/// let p: Vec<[f64; 3]> = (0..16).map(|i| [f64::from(i % 4), f64::from(i / 4), 0.0]).collect();
/// let fv: Vec<u32> = (0..9u32).flat_map(|f| { let v = f / 3 * 4 + f % 3; [v, v + 1, v + 5, v + 4] }).collect();
/// let d = TopologyDescriptor::new(16, &[4; 9], &fv);
/// assert_eq!(kobbelt_with_budget(&d, &p, 2, usize::MAX).unwrap().len(), 3);
/// let e = kobbelt_with_budget(&d, &p, 8, 10_000).unwrap_err();
/// assert!(matches!(e, SubdivError::MemoryBudget { budget: 10_000, .. }));
/// ```
pub fn kobbelt_with_budget<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    refine_levels(SchemeKind::Kobbelt, base_mesh, points, levels, budget)
}
