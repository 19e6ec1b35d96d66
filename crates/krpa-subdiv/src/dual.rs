//! The dual and mid-edge splits: Doo-Sabin and Peters and Reif's mid-edge scheme.

use krpa_scheme::{DooSabin, MidEdge};

use crate::polymesh::{Adjacency, NONE, PolyMesh, SchemeError, combine, refine_levels};
use crate::{Primvar, TopologyDescriptor};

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
/// Boundaries: no extra rule and no faces for boundary edges and vertices, so the boundary
/// of the child runs through the corner points of the boundary faces (CGAL's
/// `DooSabin_subdivision` does the same; Doo and Sabin's paper treats closed meshes only).
/// Isolated vertices disappear.
///
/// # Errors
/// [`SchemeError`] for non-manifold or inconsistently oriented meshes, faces of fewer than
/// three vertices or repeating a vertex, interior vertices of valence 2 (which would give a
/// face of two vertices; CGAL makes that 2-gon), tags, or a point count that is not the
/// vertex count;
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
/// ```
pub fn doo_sabin<P: Primvar>(
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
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
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
    refine_levels(
        "Doo-Sabin",
        None,
        false,
        base_mesh,
        points,
        levels,
        budget,
        |a, p, l| doo_sabin_step("Doo-Sabin", a, p, l),
    )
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
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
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
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
    refine_levels(
        "mid-edge",
        None,
        true,
        base_mesh,
        points,
        levels,
        budget,
        |a, p, l| mid_edge_step("mid-edge", a, p, l),
    )
}

pub(crate) fn doo_sabin_step<P: Primvar>(
    scheme: &'static str,
    adj: &Adjacency,
    points: &[P],
    level: usize,
) -> Result<PolyMesh<P>, SchemeError> {
    let nh = adj.fv.len();
    let interior_edges = adj
        .edge_halfedge
        .iter()
        .filter(|&&h| adj.twin[h as usize] != NONE);
    let num_interior_edges = interior_edges.clone().count();
    let interior_vertices = adj.interior_vertices();
    let vertex_corners = adj.interior_valence_sum(scheme)?;
    adj.check_size(level, nh, nh + 4 * num_interior_edges + vertex_corners)?;
    let mut pts = Vec::with_capacity(nh);
    let mut weights = Vec::new();
    let mut terms = Vec::new();
    for f in 0..adj.num_faces() {
        let r = adj.face_range(f);
        let n = r.len();
        if n > HARMONIC_FROM {
            harmonic_corners(&adj.fv[r], points, &mut pts);
            continue;
        }
        DooSabin::corner_weights(n, &mut weights);
        for h in r.clone() {
            terms.clear();
            terms.extend((0..n).map(|i| (adj.fv[r.start + (h - r.start + i) % n], weights[i])));
            pts.push(combine(points, &terms));
        }
    }
    let mut sizes = Vec::with_capacity(adj.num_faces() + num_interior_edges + adj.num_vertices());
    let mut fv: Vec<u32> = (0..nh as u32).collect();
    sizes.extend(adj.offsets.windows(2).map(|w| (w[1] - w[0]) as u32));
    for &h in interior_edges {
        let t = adj.twin[h as usize];
        fv.extend_from_slice(&[h, adj.next(t), t, adj.next(h)]);
        sizes.push(4);
    }
    let mut ring = Vec::new();
    for v in interior_vertices {
        adj.outgoing(v, &mut ring);
        fv.extend_from_slice(&ring);
        sizes.push(ring.len() as u32);
    }
    Ok(PolyMesh {
        face_sizes: sizes,
        face_vertices: fv,
        points: pts,
    })
}

/// Faces above this size get their corner points from [`DooSabin::corner_harmonics`]
/// (linear in the face size); smaller ones from the direct sums (exact quarters and
/// sixteenths on quads).
const HARMONIC_FROM: usize = 16;

/// The Doo-Sabin corner points of one face (vertices `fv`), appended to `out`, in `O(n)`
/// through the harmonic split of the weights ([`DooSabin::corner_harmonics`]).
fn harmonic_corners<P: Primvar>(fv: &[u32], points: &[P], out: &mut Vec<P>) {
    let n = fv.len();
    let [own, mean, harmonic] = DooSabin::corner_harmonics(n);
    let Some(&first) = fv.first() else {
        return;
    };
    let mut sum = points[first as usize].clone();
    sum.clear();
    let (mut c, mut s) = (sum.clone(), sum.clone());
    let trig: Vec<(f64, f64)> = (0..n).map(|i| DooSabin::harmonic(n, i)).collect();
    for (&v, &(cos, sin)) in fv.iter().zip(&trig) {
        let p = &points[v as usize];
        sum.add_weighted(p, 1.0);
        c.add_weighted(p, cos);
        s.add_weighted(p, sin);
    }
    for (&v, &(cos, sin)) in fv.iter().zip(&trig) {
        let mut q = sum.clone();
        q.clear();
        q.add_weighted(&points[v as usize], own);
        q.add_weighted(&sum, mean);
        q.add_weighted(&c, harmonic * cos);
        q.add_weighted(&s, harmonic * sin);
        out.push(q);
    }
}

pub(crate) fn mid_edge_step<P: Primvar>(
    scheme: &'static str,
    adj: &Adjacency,
    points: &[P],
    level: usize,
) -> Result<PolyMesh<P>, SchemeError> {
    let ne = adj.num_edges();
    let interior_vertices = adj.interior_vertices();
    let vertex_corners = adj.interior_valence_sum(scheme)?;
    adj.check_size(level, ne, adj.fv.len() + vertex_corners)?;
    let [wa, wb] = MidEdge::EDGE;
    let pts: Vec<P> = adj
        .edge_halfedge
        .iter()
        .map(|&h| combine(points, &[(adj.fv[h as usize], wa), (adj.to(h), wb)]))
        .collect();
    let mut sizes: Vec<u32> = adj
        .offsets
        .windows(2)
        .map(|w| (w[1] - w[0]) as u32)
        .collect();
    let mut fv: Vec<u32> = adj.edge.clone();
    let mut ring = Vec::new();
    for v in interior_vertices {
        adj.outgoing(v, &mut ring);
        fv.extend(ring.iter().map(|&h| adj.edge[h as usize]));
        sizes.push(ring.len() as u32);
    }
    Ok(PolyMesh {
        face_sizes: sizes,
        face_vertices: fv,
        points: pts,
    })
}
