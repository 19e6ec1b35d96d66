//! The modified butterfly scheme: interpolating, triangles split into four.

use krpa_scheme::Butterfly;

use crate::polymesh::{Adjacency, NONE, PolyMesh, SchemeError, combine, refine_levels};
use crate::{Primvar, TopologyDescriptor};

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
/// edges next to the boundary are not built: there the reflected wings above are used. New vertex `V + e` is on edge `e` (edges numbered in
/// the order in which the faces first use them).
///
/// # Errors
/// [`SchemeError`] for faces that are not triangles, non-manifold or inconsistently oriented
/// meshes, interior vertices of valence below 3, tags, or a point count that is not the
/// vertex count;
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
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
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
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
    refine_levels(
        "butterfly",
        Some(3),
        false,
        base_mesh,
        points,
        levels,
        budget,
        step,
    )
}

fn step<P: Primvar>(
    adj: &Adjacency,
    points: &[P],
    level: usize,
) -> Result<PolyMesh<P>, SchemeError> {
    let nv = adj.num_vertices();
    let ne = adj.num_edges();
    adj.check_size(level, nv + ne, 12 * adj.num_faces())?;
    adj.interior_valence_sum("butterfly")?;
    let valence =
        |v: u32| adj.num_out[v as usize] as usize + usize::from(adj.is_boundary_vertex(v as usize));
    let boundary = |v: u32| adj.is_boundary_vertex(v as usize);
    let mut pts: Vec<P> = points.to_vec();
    pts.reserve(ne);
    let mut terms: Vec<(u32, f64)> = Vec::new();
    let mut ring = Vec::new();
    let mut weights = Vec::new();
    let [half, opposite, wing] = Butterfly::REGULAR;
    for &h in &adj.edge_halfedge {
        let t = adj.twin[h as usize];
        let (a, b) = (adj.fv[h as usize], adj.to(h));
        terms.clear();
        if t == NONE {
            let (p, _) = adj.boundary_neighbors(a as usize);
            let (_, q) = adj.boundary_neighbors(b as usize);
            let w = Butterfly::FOUR_POINT;
            terms.extend_from_slice(&[(p, w[0]), (a, w[1]), (b, w[2]), (q, w[3])]);
        } else {
            let (va, vb) = (valence(a), valence(b));
            let (ba, bb) = (boundary(a), boundary(b));
            // Each end regular or on the boundary.
            let eight = (ba || va == 6) && (bb || vb == 6);
            if eight {
                terms.extend_from_slice(&[(a, half), (b, half)]);
                for x in [h, t] {
                    terms.push((adj.to(adj.next(x)), opposite));
                    for w in [adj.next(x), adj.prev(x)] {
                        let tw = adj.twin[w as usize];
                        if tw != NONE {
                            terms.push((adj.to(adj.next(tw)), wing));
                        } else {
                            // Reflect the triangle's third vertex across the wing edge.
                            let z = adj.fv[adj.prev(w) as usize];
                            terms.extend_from_slice(&[
                                (adj.fv[w as usize], wing),
                                (adj.to(w), wing),
                                (z, -wing),
                            ]);
                        }
                    }
                }
            } else {
                let ends: Vec<(u32, u32)> = [(a, h), (b, t)]
                    .into_iter()
                    .filter(|&(v, _)| valence(v) != 6 && !boundary(v))
                    .collect();
                let scale = Butterfly::end_share(ends.len());
                for (v, out) in ends {
                    adj.outgoing(v as usize, &mut ring);
                    let k = ring.len();
                    let i0 = ring.iter().position(|&x| x == out).unwrap_or(0);
                    Butterfly::extraordinary_weights(k, &mut weights);
                    terms.push((v, Butterfly::CENTER * scale));
                    for (j, &s) in weights.iter().enumerate() {
                        terms.push((adj.to(ring[(i0 + j) % k]), s * scale));
                    }
                }
            }
        }
        pts.push(combine(points, &terms));
    }
    let mut fv = Vec::with_capacity(12 * adj.num_faces());
    for f in 0..adj.num_faces() {
        let r = adj.face_range(f);
        let (h0, h1, h2) = (r.start, r.start + 1, r.start + 2);
        let (a, b, c) = (adj.fv[h0], adj.fv[h1], adj.fv[h2]);
        let m = |h: usize| nv as u32 + adj.edge[h];
        let (m0, m1, m2) = (m(h0), m(h1), m(h2));
        fv.extend_from_slice(&[a, m0, m2, b, m1, m0, c, m2, m1, m0, m1, m2]);
    }
    Ok(PolyMesh {
        face_sizes: vec![3; fv.len() / 3],
        face_vertices: fv,
        points: pts,
    })
}
