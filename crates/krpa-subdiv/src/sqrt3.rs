//! Kobbelt's sqrt(3) refinement of triangle meshes.

use krpa_scheme::Sqrt3;

use crate::polymesh::{Adjacency, NONE, PolyMesh, SchemeError, combine, refine_levels};
use crate::{Primvar, TopologyDescriptor};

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
/// New vertices are numbered after the old ones, face by face.
///
/// # Errors
/// [`SchemeError`] for faces that are not triangles, non-manifold or inconsistently
/// oriented meshes, tags, or a point count that is not the vertex count;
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
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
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
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
    // Level `l` is made by step `l`: the even steps trisect the boundary.
    refine_levels(
        "sqrt3",
        Some(3),
        false,
        base_mesh,
        points,
        levels,
        budget,
        |adj, p, l| step(adj, p, l % 2 == 0, l),
    )
}

/// One step; `trisect` in even steps (the boundary rule).
fn step<P: Primvar>(
    adj: &Adjacency,
    points: &[P],
    trisect: bool,
    level: usize,
) -> Result<PolyMesh<P>, SchemeError> {
    let nv = adj.num_vertices();
    let nf = adj.num_faces();
    // For every face: its boundary half-edge in a trisecting step (at most one).
    let mut boundary_he = vec![NONE; nf];
    if trisect {
        for f in 0..nf {
            for h in adj.face_range(f) {
                if adj.twin[h] == NONE {
                    if boundary_he[f] != NONE {
                        // Cannot follow an odd step; only possible for a caller-made mesh.
                        return Err(SchemeError::NonManifoldVertex { vertex: adj.fv[h] });
                    }
                    boundary_he[f] = h as u32;
                }
            }
        }
    }
    // New vertex ids: one per face, or two for a trisected boundary face.
    let mut first_new = Vec::with_capacity(nf);
    let mut count = nv;
    for f in 0..nf {
        first_new.push(count as u32);
        count += if boundary_he[f] != NONE { 2 } else { 1 };
    }
    adj.check_size(level, count, 3 * (3 * nf + adj.num_edges()))?;
    let mut pts: Vec<P> = Vec::with_capacity(count);
    let mut ring = Vec::new();
    let mut terms: Vec<(u32, f64)> = Vec::new();
    for v in 0..nv {
        if adj.first_out[v] == NONE {
            pts.push(points[v].clone());
        } else if adj.is_boundary_vertex(v) {
            if trisect {
                let (a, b) = adj.boundary_neighbors(v);
                let w = Sqrt3::BOUNDARY_VERTEX;
                pts.push(combine(points, &[(a, w[0]), (v as u32, w[1]), (b, w[2])]));
            } else {
                pts.push(points[v].clone());
            }
        } else {
            adj.outgoing(v, &mut ring);
            let (own, each) = Sqrt3::vertex_weights(ring.len());
            terms.clear();
            terms.push((v as u32, own));
            terms.extend(ring.iter().map(|&h| (adj.to(h), each)));
            pts.push(combine(points, &terms));
        }
    }
    for f in 0..nf {
        let bh = boundary_he[f];
        if bh == NONE {
            terms.clear();
            terms.extend(adj.face_range(f).map(|h| (adj.fv[h], Sqrt3::FACE)));
            pts.push(combine(points, &terms));
        } else {
            // Boundary edge u -> w: the point near u, then the one near w.
            let (u, w) = (adj.fv[bh as usize], adj.to(bh));
            let (u_out, _) = adj.boundary_neighbors(u as usize);
            let (_, w_out) = adj.boundary_neighbors(w as usize);
            let e = Sqrt3::BOUNDARY_EDGE;
            pts.push(combine(points, &[(u_out, e[0]), (u, e[1]), (w, e[2])]));
            pts.push(combine(points, &[(w_out, e[0]), (w, e[1]), (u, e[2])]));
        }
    }
    // The vertex of face f that lies across half-edge h after the split of f.
    let apex = |h: u32| -> u32 {
        let f = adj.face[h as usize] as usize;
        let bh = boundary_he[f];
        // In a trisected face only w -> c takes the second point (near w); c -> u takes
        // the first (near u), like the centroid of an untouched face.
        if bh != NONE && h == adj.next(bh) {
            first_new[f] + 1
        } else {
            first_new[f]
        }
    };
    let mut fv = Vec::with_capacity(3 * (2 * adj.num_edges() + nf));
    for &h in &adj.edge_halfedge {
        let t = adj.twin[h as usize];
        let (a, b) = (adj.fv[h as usize], adj.to(h));
        if t == NONE {
            if !trisect {
                fv.extend_from_slice(&[a, b, apex(h)]);
            }
        } else {
            let (pf, pg) = (apex(h), apex(t));
            fv.extend_from_slice(&[a, pg, pf, b, pf, pg]);
        }
    }
    for f in 0..nf {
        let bh = boundary_he[f];
        if bh != NONE {
            let c = adj.to(adj.next(bh));
            fv.extend_from_slice(&[first_new[f], first_new[f] + 1, c]);
        }
    }
    Ok(PolyMesh {
        face_sizes: vec![3; fv.len() / 3],
        face_vertices: fv,
        points: pts,
    })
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
pub fn sqrt3_limit<P: Primvar>(mesh: &PolyMesh<P>) -> Result<Vec<P>, SchemeError> {
    let adj = Adjacency::new(
        "sqrt3",
        &mesh.descriptor(),
        mesh.points.len(),
        Some(3),
        false,
    )?;
    if let Some(vertex) = mesh.points.iter().position(|p| !p.is_finite()) {
        return Err(SchemeError::NonFinite { level: 0, vertex });
    }
    let mut ring = Vec::new();
    let mut terms = Vec::new();
    let mut out = Vec::with_capacity(mesh.points.len());
    for v in 0..adj.num_vertices() {
        if adj.first_out[v] == NONE {
            out.push(mesh.points[v].clone());
            continue;
        }
        if adj.is_boundary_vertex(v) {
            return Err(SchemeError::Boundary {
                what: "sqrt3 limit positions",
                vertex: v as u32,
            });
        }
        adj.outgoing(v, &mut ring);
        let (own, each) = Sqrt3::limit_weights(ring.len());
        terms.clear();
        terms.push((v as u32, own));
        terms.extend(ring.iter().map(|&h| (adj.to(h), each)));
        out.push(combine(&mesh.points, &terms));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The budget every step checks before it allocates the next level (the public
    /// functions use `DEFAULT_MEMORY_BUDGET`; here a small one shows where the run stops).
    #[test]
    fn steps_stop_at_the_memory_budget() {
        let p: [[f64; 3]; 4] = [
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ];
        let fv = [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2];
        let d = TopologyDescriptor::new(4, &[3; 4], &fv);
        let mut adj = Adjacency::new("sqrt3", &d, 4, Some(3), false).unwrap();
        assert!(step(&adj, &p, false, 1).is_ok());
        adj.budget = 100;
        assert!(matches!(
            step(&adj, &p, false, 1),
            Err(SchemeError::MemoryBudget {
                level: 1,
                budget: 100,
                ..
            })
        ));
        let mut adj = Adjacency::new("Doo-Sabin", &d, 4, None, false).unwrap();
        adj.budget = 100;
        assert!(matches!(
            crate::dual::doo_sabin_step("Doo-Sabin", &adj, &p, 1),
            Err(SchemeError::MemoryBudget { level: 1, .. })
        ));
        let mut adj = Adjacency::new("mid-edge", &d, 4, None, true).unwrap();
        adj.budget = 100;
        assert!(matches!(
            crate::dual::mid_edge_step("mid-edge", &adj, &p, 1),
            Err(SchemeError::MemoryBudget { level: 1, .. })
        ));
    }
}
