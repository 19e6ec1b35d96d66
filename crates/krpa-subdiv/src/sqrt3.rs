//! Kobbelt's sqrt(3) refinement of triangle meshes: the public functions, on the engine
//! ([`Refiner`](crate::Refiner) with the sqrt(3) split and [`PrimvarRefiner`]).

use krpa_scheme::{Options, SchemeKind, Sqrt3};

use crate::polymesh::{PolyMesh, refine_levels};
use crate::{Primvar, Refiner, SubdivError, TopologyDescriptor};

/// Refines a triangle mesh `levels` times by Kobbelt's sqrt(3) scheme (L. Kobbelt,
/// *sqrt(3)-Subdivision*, SIGGRAPH 2000) and returns every level, the base first.
///
/// Each step inserts the centroid of every triangle, smooths every interior vertex of
/// valence `n` to `(1 - alpha_n) p + alpha_n / n sum p_i` with
/// `alpha_n = (4 - 2 cos(2 pi / n)) / 9` ([`Sqrt3`]) and flips every old interior edge, so
/// that a closed mesh gets three times as many triangles and a step rotates the grid by 30
/// degrees.
///
/// Boundaries follow the paper: in odd steps (from level 0, 2, ...) boundary
/// vertices stay where they are and a boundary triangle `(a, b, c)` leaves the triangle
/// `(a, b, centroid)`; in even steps every boundary edge is trisected by the ternary cubic
/// B-spline rule (new points `(1, 16, 10) / 27`, old boundary vertices `(4, 19, 4) / 27`)
/// and the boundary triangle, instead of a centroid, is split into three towards its
/// interior corner before the flips. This is also what OpenMesh's `Sqrt3T` and CGAL's
/// `Sqrt3_subdivision` do.
///
/// Runs on the engine: [`Refiner`](crate::Refiner) with [`SchemeKind::Sqrt3`] and
/// [`PrimvarRefiner::interpolate_all`](crate::PrimvarRefiner::interpolate_all); each level's faces are [`Refiner::faces`](crate::Refiner::faces) of that
/// level. New vertices are numbered after the old ones, face by face.
///
/// # Errors
/// [`SubdivError`] for faces that are not triangles, non-manifold or inconsistently
/// oriented meshes, or a point count that is not the vertex count
/// ([`SubdivError::PointCount`]) (holes are taken: a hole is refined as if it were there,
/// the child triangles overlapping it left out of the output);
/// [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a level would need more than
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) bytes of topology (or `levels`
/// is so large that the levels' bookkeeping alone would), [`SubdivError::NonFinite`](crate::SubdivError::NonFinite) for a
/// NaN or infinite point.
///
/// ```
/// use krpa_subdiv::{TopologyDescriptor, sqrt3};
/// // A tetrahedron: 4 + 4 vertices, 12 triangles after one step.
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let levels = sqrt3(&TopologyDescriptor::new(4, &[3; 4], &fv), &p, 1).unwrap();
/// assert_eq!((levels[1].num_vertices(), levels[1].num_faces()), (8, 12));
/// // Valence 3: alpha_3 = 5/9, and the neighbours of vertex 0 sum to -p_0, so
/// // p_0' = (1 - 5/9) p_0 - 5/27 p_0 = 7/27 p_0.
/// assert!((levels[1].points[0][0] - 7.0 / 27.0).abs() < 1e-15);
/// ```
pub fn sqrt3<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    sqrt3_with_budget(base_mesh, points, levels, crate::DEFAULT_MEMORY_BUDGET)
}

/// [`sqrt3`] with a memory budget of `budget` bytes of topology per level instead of
/// [`DEFAULT_MEMORY_BUDGET`](crate::DEFAULT_MEMORY_BUDGET) (the estimate
/// [`Refiner::set_memory_budget`](crate::Refiner::set_memory_budget) compares).
///
/// # Errors
/// As [`sqrt3`]; [`SubdivError::MemoryBudget`](crate::SubdivError::MemoryBudget) when a
/// level's topology is estimated above `budget`, before it is allocated.
///
/// ```
/// use krpa_subdiv::{SubdivError, TopologyDescriptor, sqrt3_with_budget};
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let d = TopologyDescriptor::new(4, &[3; 4], &fv);
/// assert_eq!(sqrt3_with_budget(&d, &p, 2, usize::MAX).unwrap().len(), 3);
/// let e = sqrt3_with_budget(&d, &p, 8, 10_000).unwrap_err();
/// assert!(matches!(e, SubdivError::MemoryBudget { budget: 10_000, .. }));
/// ```
pub fn sqrt3_with_budget<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    refine_levels(SchemeKind::Sqrt3, base_mesh, points, levels, budget)
}

/// The limit positions of the vertices of a closed triangle mesh under sqrt(3) subdivision:
/// `(1 - beta_n) p + beta_n / n sum p_i` with `beta_n = 3 alpha_n / (1 + 3 alpha_n)`
/// ([`Sqrt3::limit_weights`]); isolated vertices are their own limit. Pass any level
/// returned by [`sqrt3`] (or a base mesh).
///
/// # Errors
/// [`SubdivError::Boundary`](crate::SubdivError::Boundary) for a mesh with a boundary (the vertices of boundary faces have
/// no such mask), and the validation errors of [`sqrt3`].
///
/// ```
/// use krpa_subdiv::{TopologyDescriptor, sqrt3, sqrt3_limit};
/// let p: [[f64; 3]; 4] = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
/// let levels = sqrt3(&TopologyDescriptor::new(4, &[3; 4], &fv), &p, 2).unwrap();
/// // The limit does not depend on the level it is computed from.
/// let (l0, l2) = (sqrt3_limit(&levels[0]).unwrap(), sqrt3_limit(&levels[2]).unwrap());
/// assert!((0..3).all(|k| (l0[0][k] - l2[0][k]).abs() < 1e-14));
/// // Valence 3: alpha = 5/9, beta = 15/24, limit = (1 - 5/8) p - 5/24 p = p / 6.
/// assert!((l0[0][0] - 1.0 / 6.0).abs() < 1e-15);
/// ```
pub fn sqrt3_limit<P: Primvar>(mesh: &PolyMesh<P>) -> Result<Vec<P>, SubdivError> {
    let d = mesh.descriptor();
    let r = Refiner::new(SchemeKind::Sqrt3, Options::default(), &d)?;
    if mesh.points.len() != d.num_vertices {
        return Err(SubdivError::PointCount {
            num_vertices: d.num_vertices,
            points: mesh.points.len(),
        });
    }
    crate::primvar::check_finite(0, &mesh.points)?;
    let level = r.level(0);
    let mut out = Vec::with_capacity(mesh.points.len());
    for v in 0..level.num_vertices() {
        let edges = level.vertex_edges(v);
        if edges.is_empty() {
            out.push(mesh.points[v].clone());
            continue;
        }
        if level.is_vertex_boundary(v) {
            return Err(SubdivError::Boundary {
                what: "sqrt3 limit positions",
                vertex: v as u32,
            });
        }
        let (own, each) = Sqrt3::limit_weights(edges.len());
        let mut q = mesh.points[v].clone();
        q.clear();
        q.add_weighted(&mesh.points[v], own);
        for &e in edges {
            let [a, b] = level.edge_vertices(e as usize);
            let w = if a as usize == v { b } else { a };
            q.add_weighted(&mesh.points[w as usize], each);
        }
        out.push(q);
    }
    Ok(out)
}
