//! The exact limit position and tangent plane at a vertex where the limit masks of
//! krpa-scheme (OpenSubdiv's) are not exact: darts, interior vertices of valence 2 and
//! boundary (crease-rule) vertices with other than the regular number of faces.
//!
//! The masks come from the eigen-analysis of the vertex's own one-ring subdivision matrix
//! `S` (Doo and Sabin 1978; Peters and Reif, *Subdivision Surfaces*, 2008, ch. 4-5): the
//! one ring (the vertex, the far ends of its edges and, for Catmull-Clark, the corner
//! opposite it in each quad) is mapped by one refinement step onto the one ring of the
//! vertex's child, with weights read off the engine (unit impulses refined once), so `S` is
//! the scheme's exactly, for any configuration of settled (zero or infinite) sharpness.
//! With `l_1` the dominant left eigenvector (eigenvalue 1, scaled to sum 1) the limit
//! position is `l_1 . P`; with `l_2, l_3` the left eigenvectors of the subdominant
//! eigenvalues (a two-dimensional eigenspace when they coincide, the real and imaginary part
//! of one complex eigenvector for a complex pair) the ring after `k` steps is
//! `l_1 . P + lambda_2^k a_2 phi_2 + lambda_3^k a_3 phi_3 + ...` with `a_i = l_i . P`, so the
//! normal of the surface at `(t, t)` tends to `a_2 x a_3 / |a_2 x a_3|` as `t -> 0` (where the
//! characteristic map is regular). Its sign is the orientation of the faces around the
//! vertex.

use crate::{PrimvarRefiner, Refiner};
use krpa_scheme::SchemeKind;
use nalgebra::{Complex, DMatrix, DVector, SVD, Schur};

type P3 = [f64; 3];

/// Eigenvalues closer than this count as one (a double subdominant eigenvalue).
const CLUSTER: f64 = 1e-9;

/// The one ring of `v` at level `level` of `r` in OpenSubdiv's order (the vertex, the far end of
/// each of its edges, then for Catmull-Clark the corner opposite `v` in each of its faces),
/// and its child's in the same order at level `level + 1` of `rr` (the refinement of that level).
/// `None` where the ring is not closed under refinement (faces that are not quads or
/// triangles of the scheme) or repeats a vertex.
fn rings(r: &Refiner, rr: &Refiner, level: usize, v: usize) -> Option<(Vec<usize>, Vec<usize>)> {
    let lev = r.level(level);
    let rf = rr.refinement(level);
    let quads = r.scheme() == SchemeKind::CatmullClark;
    let mut parent = vec![v];
    let mut child = vec![rf.vertex_child_vertex(v)];
    for &e in lev.vertex_edges(v) {
        let [a, b] = lev.edge_vertices(e as usize);
        parent.push(if a as usize == v { b } else { a } as usize);
        child.push(rf.edge_child_vertex(e as usize));
    }
    let size = if quads { 4 } else { 3 }; // not a weight: the scheme's face size
    for &f in lev.vertex_faces(v) {
        let fv = lev.face_vertices(f as usize);
        if fv.len() != size {
            return None;
        }
        if quads {
            let k = fv.iter().position(|&x| x as usize == v)?;
            parent.push(fv[(k + 2) % 4] as usize);
            child.push(rf.face_child_vertex(f as usize)?);
        }
    }
    let mut sorted = parent.clone();
    sorted.sort_unstable();
    sorted.dedup();
    (sorted.len() == parent.len()).then_some((parent, child))
}

/// The one-ring subdivision matrix of `v` (rows: the child ring, columns: the parent ring)
/// and the ring, or `None` when the ring is not closed under one step.
fn one_ring_matrix(r: &Refiner, level: usize, v: usize) -> Option<(DMatrix<f64>, Vec<usize>)> {
    let owned;
    let rr = if r.num_levels() >= level + 2 {
        r
    } else {
        let mut c = r.clone();
        c.refine_uniform(level + 1).ok()?;
        owned = c;
        &owned
    };
    let (parent, child) = rings(r, rr, level, v)?;
    let m = parent.len();
    let n0 = r.level(level).num_vertices();
    let mut s = DMatrix::zeros(m, m);
    let pr = PrimvarRefiner::new(rr);
    // Three unit impulses per refinement, one per coordinate.
    for start in (0..m).step_by(3) {
        let mut src = vec![[0.0; 3]; n0];
        for c in 0..3 {
            if let Some(&p) = parent.get(start + c) {
                src[p][c] = 1.0;
            }
        }
        let out = pr.interpolate(level + 1, &src).ok()?;
        for (row, &cv) in child.iter().enumerate() {
            let val = out.get(cv)?;
            for c in 0..3 {
                if start + c < m {
                    s[(row, start + c)] = val[c];
                }
            }
        }
    }
    // Closure: every child ring point is a weighted sum of parent ring points only (the
    // weights on the ring sum to 1, affine invariance).
    for row in 0..m {
        let sum: f64 = s.row(row).iter().sum();
        if (sum - 1.0).abs() > 1e-12 {
            return None;
        }
    }
    Some((s, parent))
}

/// The null space (dimension `dim`) of the real matrix `a`, or `None` if the smallest
/// singular values are not near zero.
fn null_space(a: DMatrix<f64>, dim: usize) -> Option<Vec<DVector<f64>>> {
    let n = a.ncols();
    let scale = a.norm().max(1.0);
    let svd = SVD::try_new(a, false, true, f64::EPSILON, 100_000)?;
    let v_t = svd.v_t.as_ref()?;
    let sv = &svd.singular_values;
    if dim > n || !(n - dim..n).all(|i| sv[i] < 1e-8 * scale) {
        return None;
    }
    Some((n - dim..n).map(|i| v_t.row(i).transpose()).collect())
}

/// A null vector of the complex matrix `a` (the conjugate of the last row of `V^H`).
fn complex_null_vector(a: DMatrix<Complex<f64>>) -> Option<DVector<Complex<f64>>> {
    let n = a.ncols();
    let scale = a.norm().max(1.0);
    let svd = SVD::try_new(a, false, true, f64::EPSILON, 100_000)?;
    let v_t = svd.v_t.as_ref()?;
    if n == 0 || svd.singular_values[n - 1] >= 1e-8 * scale {
        return None;
    }
    Some(v_t.row(n - 1).transpose().map(|c| c.conj()))
}

fn apply(w: &DVector<f64>, ring: &[usize], pts: &[P3]) -> P3 {
    let mut out = [0.0; 3];
    for (k, &p) in ring.iter().enumerate() {
        for c in 0..3 {
            out[c] += w[k] * pts[p][c];
        }
    }
    out
}

fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The orientation of the faces around `v`: the sum of their Newell normals.
fn ring_orientation(r: &Refiner, level: usize, v: usize, pts: &[P3]) -> P3 {
    let lev = r.level(level);
    let mut n = [0.0; 3];
    for &f in lev.vertex_faces(v) {
        let fv = lev.face_vertices(f as usize);
        for k in 0..fv.len() {
            let (a, b) = (pts[fv[k] as usize], pts[fv[(k + 1) % fv.len()] as usize]);
            let c = cross(a, b);
            for i in 0..3 {
                n[i] += c[i];
            }
        }
    }
    n
}

/// The exact limit position of vertex `v` of level `level` of `r` (`pts` that level's points) and two tangents spanning its
/// tangent plane, ordered so that `t1 x t2` has the orientation of the faces around `v`
/// (see the module docs). `None` when the one ring is not closed under refinement, the
/// eigenvalue 1 is not simple and dominant, or the subdominant tangents are parallel
/// (degenerate data).
pub(crate) fn eigen_limit(r: &Refiner, level: usize, pts: &[P3], v: usize) -> Option<[P3; 3]> {
    let (s, ring) = one_ring_matrix(r, level, v)?;
    let m = s.nrows();
    let st = s.transpose();
    let schur = Schur::try_new(st.clone(), f64::EPSILON, 20_000)?;
    let mut z: Vec<Complex<f64>> = schur.complex_eigenvalues().iter().copied().collect();
    z.sort_by(|a, b| b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im)));
    if z.len() < 3 || (z[0] - Complex::new(1.0, 0.0)).norm() > 1e-9 || z[1].norm() >= 1.0 - 1e-9 {
        return None;
    }
    let shifted = |l: f64| &st - DMatrix::<f64>::identity(m, m) * l;
    // The limit position: the dominant left eigenvector, scaled to sum 1.
    let l1 = null_space(shifted(1.0), 1)?.into_iter().next()?;
    let sum: f64 = l1.iter().sum();
    if sum.abs() < 1e-12 {
        return None;
    }
    let position = apply(&(l1 / sum), &ring, pts);
    // The subdominant pair.
    let (w2, w3) = if z[1].im.abs() > 1e-9 * z[1].norm() {
        let cst = st.map(|x| Complex::new(x, 0.0));
        let w = complex_null_vector(&cst - DMatrix::<Complex<f64>>::identity(m, m) * z[1])?;
        (w.map(|c| c.re), w.map(|c| c.im))
    } else if (z[1] - z[2]).norm() < CLUSTER {
        let mut b = null_space(shifted(z[1].re), 2)?.into_iter();
        (b.next()?, b.next()?)
    } else {
        let b2 = null_space(shifted(z[1].re), 1)?.into_iter().next()?;
        let b3 = null_space(shifted(z[2].re), 1)?.into_iter().next()?;
        (b2, b3)
    };
    let (t1, t2) = (apply(&w2, &ring, pts), apply(&w3, &ring, pts));
    let n = cross(t1, t2);
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let scale = t1.iter().chain(&t2).fold(0.0f64, |a, x| a.max(x.abs()));
    if len.is_nan() || len <= 1e-10 * scale * scale {
        return None;
    }
    let o = ring_orientation(r, level, v, pts);
    if n[0] * o[0] + n[1] * o[1] + n[2] * o[2] < 0.0 {
        Some([position, t2, t1])
    } else {
        Some([position, t1, t2])
    }
}

/// Whether vertex `v` of level `level` of `r` is one where the scheme's limit masks are not its
/// limit and the eigen-analysis gives it: a dart, or a boundary vertex under the crease
/// rule with other than the regular number of faces (2 for Catmull-Clark, 3 for Loop), both
/// manifold, and not next to an interior vertex of valence 2. Not interior vertices of
/// valence 2 themselves: there the subdominant pair of the one-ring
/// matrix is not the tangent plane of the faces (their normal was found a quarter turn off),
/// so they keep the masks of the last local level.
pub(crate) fn needs_eigen_limit(r: &Refiner, level: usize, v: usize) -> bool {
    use krpa_scheme::Rule;
    let lev = r.level(level);
    if lev.is_vertex_non_manifold(v) {
        return false;
    }
    // Beside an interior vertex of valence 2 (a fold) the diagonal normals were found to
    // tend elsewhere (0.045 rad off on catmark_val2_interior): left to the masks.
    let folded = lev.vertex_edges(v).iter().any(|&e| {
        let [a, b] = lev.edge_vertices(e as usize);
        let w = if a as usize == v { b } else { a } as usize;
        !lev.is_vertex_boundary(w) && lev.vertex_faces(w).len() <= 2 // not a weight: a valence
    });
    if folded {
        return false;
    }
    let nf = lev.vertex_faces(v).len();
    let boundary = lev.is_vertex_boundary(v);
    let regular_boundary = if r.scheme() == SchemeKind::Loop { 3 } else { 2 }; // not a weight: face counts
    match lev.vertex_rule(v) {
        Rule::Dart => true,
        Rule::Smooth => false,
        Rule::Crease => boundary && nf != regular_boundary && lev.vertex_edges(v).len() == nf + 1,
        Rule::Corner => false,
    }
}
