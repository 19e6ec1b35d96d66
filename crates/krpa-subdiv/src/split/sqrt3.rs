//! Kobbelt's sqrt(3) split (Kobbelt 2000, "sqrt(3)-Subdivision", SIGGRAPH): a new vertex per
//! triangle, every interior edge flipped to join the new vertices of its two triangles.
//!
//! On the boundary the split alternates (Kobbelt's section 4): in odd steps a boundary edge
//! keeps its triangle (the edge, and the new vertex of its face); in even steps each
//! boundary edge is trisected by two new vertices of its face instead of one, the first
//! near the edge's start, and its face becomes the triangle of those two and the face's
//! third vertex. Child vertices: the parent's at their indices, then per face its new
//! vertex (two for a trisected face), in face order. Child faces: per parent edge in edge
//! order its two triangles (or its boundary triangle in an odd step), then the trisected
//! faces in face order; a flipped edge's triangle at the edge's start takes the edge's
//! first face as its parent face, the one at its end the other face.
//!
//! Creases are refined as the boundary ([`is_crease`]: an edge of sharpness at least 1; a
//! boundary is the crease with one face): not flipped in odd steps (each of its faces keeps
//! the triangle of the edge and its new vertex, the edge its sharpness), trisected in even
//! steps, where both faces of the edge share the edge's two new vertices (owned by the
//! edge's first face, which numbers them; the second face has no new vertex of its own)
//! and the three pieces get the sharpness decayed by one ([`decayed`]). So sharpness counts
//! crease step pairs, as OpenSubdiv's counts steps; vertex sharpness decays in the even
//! steps too. An edge of sharpness below 1 is flipped as a smooth edge (its vertices blend
//! the rules; see `split/weights.rs`).
//!
//! Holes (tagged, or the faces at a boundary under boundary mode none) are refined as
//! OpenSubdiv refines them (`Vtr::Refinement`: a hole's children are computed as if it were
//! there and inherit its tag; `Far::TopologyRefiner` documents holes as faces "refined but
//! not rendered"), so every point is the unholed refinement's. A flipped edge's two
//! triangles straddle the edge's faces: a child triangle is a hole when any face it overlaps
//! is one ([`child_hole`]), a kept or trisected face's triangle when its face is. So a hole
//! covers at least its face and grows by at most one child ring per step (a face's new
//! vertex is only in holes); the non-hole faces never reach into a hole face.

use super::{ChildFaces, ChildTags, StepInput, TopologySplit, child_from_tagged_faces, child_hole};
use crate::level::{Level, range};
use crate::{LevelEstimate, Refinement, SubdivError};
use krpa_scheme::{Crease, Options, Rule};

/// The sqrt(3) split (see the module documentation).
pub(crate) struct Sqrt3Split;

impl TopologySplit for Sqrt3Split {
    /// `V + F` vertices (at most `V + 2 F` in a trisecting step), three triangles per
    /// triangle, `E + 3 F` edges (at most `E + 4 F`).
    fn child_counts(&self, parent: &LevelEstimate) -> LevelEstimate {
        let (v, e, f) = (parent.vertices, parent.edges, parent.faces);
        LevelEstimate::of(
            v.saturating_add(f.saturating_mul(2)),
            e.saturating_add(f.saturating_mul(4)),
            f.saturating_mul(3),
            f.saturating_mul(9),
        )
    }
    fn reduced_faces(&self, _: &Level, _: &Refinement) -> Option<(usize, Vec<u32>)> {
        None
    }
    /// Only for a parent without sharpness: a creased step carries its child tags, which
    /// the faces alone do not hold, so it builds the whole child level at once.
    fn faces_only(&self, input: &StepInput<'_>) -> Result<Option<ChildFaces>, SubdivError> {
        let p = input.parent;
        if p.edge_sharpness.iter().any(|&s| s > 0.0) || p.vert_sharpness.iter().any(|&s| s > 0.0) {
            return Ok(None);
        }
        let (nv, fv, tags) = faces(p, input.refinement.trisects())?;
        let sizes = vec![3u32; fv.len() / 3]; // not a weight: triangles
        Ok(Some(ChildFaces {
            num_vertices: nv,
            sizes,
            verts: fv,
            holes: tags.holes,
        }))
    }
    /// The closed, untagged, manifold case by index arithmetic ([`closed_child`]).
    fn level_from_faces(
        &self,
        input: &StepInput<'_>,
        verts: &[u32],
        num_vertices: usize,
    ) -> Option<Level> {
        closed_child(input.parent, verts, num_vertices)
    }
    fn child_level(
        &self,
        input: &StepInput<'_>,
        _: Option<(Vec<u32>, Vec<Rule>)>,
    ) -> Result<Level, SubdivError> {
        let (nv, fv, tags) = faces(input.parent, input.refinement.trisects())?;
        let sizes = vec![3u32; fv.len() / 3]; // not a weight: triangles
        child_from_tagged_faces(input, &sizes, &fv, nv, &tags)
    }
    /// A triangle of a flipped edge straddles the edge's two faces: it takes the face in
    /// which the edge starts at the triangle's parent vertex (the triangle at the edge's
    /// first incidence, its start `a`, takes that face; the one at its end `b` the other).
    /// A kept crease or boundary triangle, and the triangle of a trisected face, takes its
    /// face. The order is that of `faces`.
    fn parent_faces(&self, p: &Level, r: &Refinement, out: &mut [u32]) {
        let trisect = r.trisects();
        let mut k = 0;
        let mut put = |f: usize, out: &mut [u32]| {
            if let Some(o) = out.get_mut(k) {
                *o = f as u32;
            }
            k += 1;
        };
        for e in 0..p.num_edges() {
            let (f0, _, other) = edge_corners(p, e);
            if is_crease(p, e) {
                if !trisect {
                    put(f0, out);
                    if let Some((f1, _)) = other {
                        put(f1, out);
                    }
                }
                continue;
            }
            if let Some((f1, _)) = other {
                put(f0, out);
                put(f1, out);
            }
        }
        if trisect {
            // A trisected face has one crease edge (`faces` refuses more): one triangle each.
            for f in 0..p.num_faces() {
                if range(&p.face_offsets, f).any(|c| is_crease(p, p.face_edges[c] as usize)) {
                    put(f, out);
                }
            }
        }
    }
}

/// The corner after corner `c` of face `f`.
#[inline]
pub(crate) fn next_corner(p: &Level, f: usize, c: usize) -> usize {
    let r = range(&p.face_offsets, f);
    if c + 1 == r.end { r.start } else { c + 1 }
}

/// The first incidence of edge `e` (the corner where the edge first appears, the lowest
/// face and local index) and its other incidence, if any.
#[inline]
pub(crate) fn edge_corners(p: &Level, e: usize) -> (usize, usize, Option<(usize, usize)>) {
    let fr = range(&p.edge_face_offsets, e);
    let corner = |k: usize| {
        let f = p.edge_faces[k] as usize;
        (
            f,
            p.face_offsets[f] as usize + p.edge_face_local[k] as usize,
        )
    };
    let mut first = corner(fr.start);
    let mut other = None;
    for k in fr.start + 1..fr.end {
        let x = corner(k);
        if x < first {
            other = Some(first);
            first = x;
        } else {
            other = Some(x);
        }
    }
    (first.0, first.1, other)
}

/// Whether edge `e` of `p` is refined as a crease by the sqrt(3) split: a boundary edge, or
/// an edge of sharpness at least 1 (a whole crease step pair; see the module
/// documentation). The same predicate decides the topology and the weights.
#[inline]
pub(crate) fn is_crease(p: &Level, e: usize) -> bool {
    range(&p.edge_face_offsets, e).len() == 1 || p.edge_sharpness[e] >= 1.0 // not a weight: a sharpness threshold
}

/// The sharpness of a child of a crease of sharpness `s` after a trisecting step (uniform
/// decay, `Sdc::Crease::SubdivideUniformSharpness`: one unit per crease step pair).
#[inline]
pub(crate) fn decayed(s: f32) -> f32 {
    Crease::new(Options::default()).subdivide_uniform(s)
}

/// The child vertex count, the child triangles and the child tags (see the module
/// documentation).
pub(crate) fn faces(p: &Level, trisect: bool) -> Result<(usize, Vec<u32>, ChildTags), SubdivError> {
    let (nv, ne, nf) = (p.num_vertices(), p.num_edges(), p.num_faces());
    let mut tags = ChildTags::default();
    // Per face: its crease corner in a trisecting step (at most one).
    let none = usize::MAX; // not a weight: "no corner"
    let mut bc = vec![none; nf];
    if trisect {
        for f in 0..nf {
            for c in range(&p.face_offsets, f) {
                if is_crease(p, p.face_edges[c] as usize) {
                    if bc[f] != none {
                        // Cannot follow an odd step; only possible for a caller-made mesh.
                        return Err(SubdivError::NonManifoldVertex {
                            vertex: p.face_verts[c],
                        });
                    }
                    bc[f] = c;
                }
            }
        }
    }
    // The new vertices of each face: its centre, or the two points of its trisected crease
    // edge (near the edge's start in the face, near its end), owned by the edge's first face.
    let mut first_new = vec![0u32; nf];
    let mut second_new = vec![0u32; nf];
    let mut count = nv;
    for f in 0..nf {
        first_new[f] = count as u32;
        if bc[f] == none {
            count += 1;
        } else if edge_corners(p, p.face_edges[bc[f]] as usize).0 == f {
            second_new[f] = count as u32 + 1;
            count += 2;
        }
    }
    for f in 0..nf {
        if bc[f] != none {
            let (f0, _, other) = edge_corners(p, p.face_edges[bc[f]] as usize);
            if f0 != f && other.is_some() {
                // The second face of an interior crease runs along it the other way.
                (first_new[f], second_new[f]) = (second_new[f0], first_new[f0]);
            }
        }
    }
    // The new vertex of face `f` across its corner `c` (the second one of a trisected face
    // for the corner after the crease corner, the edge that ends near it).
    let apex = |f: usize, c: usize| -> u32 {
        if bc[f] != none && c == next_corner(p, f, bc[f]) {
            second_new[f]
        } else {
            first_new[f]
        }
    };
    let mut fv = Vec::with_capacity(9 * nf);
    // Hole flags (`child_hole`): a kept or trisected face's triangle lies in its face, a
    // flipped edge's two triangles overlap both faces of the edge.
    let holed = p.face_holes.contains(&true);
    let mut holes = Vec::new();
    let mut hole = |overlapped: &[usize]| {
        if holed {
            holes.push(child_hole(p, overlapped.iter().copied()));
        }
    };
    for e in 0..ne {
        let (f0, c0, other) = edge_corners(p, e);
        let (a, b) = (p.face_verts[c0], p.face_verts[next_corner(p, f0, c0)]);
        let s = p.edge_sharpness[e];
        if is_crease(p, e) {
            if !trisect {
                // Kept: a triangle on each side, the sharpness unchanged.
                fv.extend_from_slice(&[a, b, apex(f0, c0)]);
                hole(&[f0]);
                if let Some((f1, c1)) = other {
                    fv.extend_from_slice(&[b, a, apex(f1, c1)]);
                    hole(&[f1]);
                    tags.crease(a, b, s);
                }
            } else if other.is_some() {
                // Trisected: the three pieces, one step of decay.
                let (x, y) = (first_new[f0], second_new[f0]);
                let d = decayed(s);
                tags.crease(a, x, d);
                tags.crease(x, y, d);
                tags.crease(y, b, d);
            }
            continue;
        }
        if let Some((f1, c1)) = other {
            let (pf, pg) = (apex(f0, c0), apex(f1, c1));
            fv.extend_from_slice(&[a, pg, pf, b, pf, pg]);
            hole(&[f0, f1]);
            hole(&[f0, f1]);
        }
    }
    for f in 0..nf {
        if bc[f] != none {
            let c = p.face_verts[next_corner(p, f, next_corner(p, f, bc[f]))];
            fv.extend_from_slice(&[first_new[f], second_new[f], c]);
            hole(&[f]);
        }
    }
    tags.holes = holes;
    for v in 0..nv {
        let s = p.vert_sharpness[v];
        tags.corner(v as u32, if trisect { decayed(s) } else { s });
    }
    Ok((count, fv, tags))
}

/// Writes the ring `ring(0) .. ring(n - 1)` of a child vertex (its faces, each with the
/// vertex's corner in it) into the fronts of `faces`, `locals` and `edges` (the corner's
/// leaving edge from the child's `face_edges`), started at its lowest face: the ring of a
/// base level, without a rotation pass.
#[inline]
fn put_ring(
    ring: impl Fn(usize) -> (u32, u16),
    n: usize,
    face_edges: &[u32],
    (faces, locals, edges): (&mut [u32], &mut [u16], &mut [u32]),
) {
    let lowest = (0..n).min_by_key(|&i| ring(i).0).unwrap_or(0);
    let mut i = lowest;
    for k in 0..n {
        let (f, l) = ring(i);
        faces[k] = f;
        locals[k] = l;
        edges[k] = face_edges[3 * f as usize + l as usize]; // not a weight: triangle corners
        i = if i + 1 == n { 0 } else { i + 1 };
    }
}

/// Whether the child of `p` is made by [`closed_child`]: every edge in two faces of
/// opposite directions joining two different faces, no two edges joining the same two faces
/// (which would make their flipped edges one), every vertex used and manifold, no sharpness
/// and no holes. Linear in the size of `p`.
pub(crate) fn closed_and_untagged(p: &Level) -> bool {
    let manifold = p.edge_tags.iter().all(|&t| t == 0)
        && p.vert_tags.iter().all(|&t| t == 0)
        && p.edge_face_offsets.windows(2).all(|w| w[1] - w[0] == 2) // not a weight: two faces per edge
        && p.face_offsets.windows(2).all(|w| w[1] - w[0] == 3) // not a weight: triangles
        && !p.face_holes.contains(&true);
    let untagged =
        p.edge_sharpness.iter().all(|&s| s == 0.0) && p.vert_sharpness.iter().all(|&s| s == 0.0);
    if !(manifold && untagged) {
        return false;
    }
    (0..p.num_faces()).all(|f| {
        let across = |c: usize| {
            let k = p.edge_face_offsets[p.face_edges[c] as usize] as usize;
            let g = p.edge_faces[k];
            if g as usize == f {
                p.edge_faces[k + 1]
            } else {
                g
            }
        };
        let c = 3 * f; // not a weight: the first corner of a triangle
        let (x, y, z) = (across(c), across(c + 1), across(c + 2));
        x != f as u32 && y != f as u32 && z != f as u32 && x != y && y != z && x != z
    })
}

/// The child level of a closed, untagged, manifold parent ([`closed_and_untagged`]) by
/// index arithmetic, equal field for field to what [`child_from_tagged_faces`] derives from
/// the faces of [`faces`] (`fv`, the child's faces, and `nv`, its vertex count, as `faces`
/// made them); `None` for any other parent.
///
/// Child face `2 e` is `[a, P(f1), P(f0)]` and `2 e + 1` is `[b, P(f0), P(f1)]` for parent
/// edge `e` from `a` to `b` in its first face `f0` (its second `f1`), `P(f) = V + f`. The
/// child edges are the flipped edges (one per parent edge) and the spokes (one per parent
/// corner `c`: its vertex to the point of its face), numbered in order of discovery over
/// the child faces as a base level's are, found without a search: a spoke occurs in the
/// child face of its corner's leaving edge (at local 2) and of its entering edge (at
/// local 0). The ring of a parent vertex is its parent ring with each edge replaced by its
/// child face at the vertex; the ring of a face point alternates the child faces at the
/// face's corners and at the ends of its edges. Every ring starts at its lowest face.
pub(crate) fn closed_child(p: &Level, fv: &[u32], nv: usize) -> Option<Level> {
    let (pv, ne, nf) = (p.num_vertices(), p.num_edges(), p.num_faces());
    if nf == 0 || nv != pv + nf || fv.len() != 6 * ne || !closed_and_untagged(p) {
        return None;
    }
    // Per parent edge: its first corner (in its first face) and its second corner.
    let first_corner = |e: usize| {
        let k = p.edge_face_offsets[e] as usize;
        let (f0, l0) = (p.edge_faces[k] as usize, p.edge_face_local[k] as usize);
        let (f1, l1) = (
            p.edge_faces[k + 1] as usize,
            p.edge_face_local[k + 1] as usize,
        );
        let (c0, c1) = (3 * f0 + l0, 3 * f1 + l1);
        if c0 < c1 { (c0, c1) } else { (c1, c0) }
    };
    let next = |c: usize| if c % 3 == 2 { c - 2 } else { c + 1 };
    let ce = ne + 3 * nf; // not a weight: three spokes per triangle
    let none = u32::MAX; // not a weight: "no edge yet"
    let mut spoke = vec![none; 3 * nf];
    let mut face_edges = vec![0u32; fv.len()];
    let mut edge_verts: Vec<[u32; 2]> = Vec::with_capacity(ce);
    let mut edge_faces = vec![0u32; 2 * ce];
    let mut edge_local = vec![0u16; 2 * ce];
    // Records the occurrence of child edge `x` (a new one when `None`) at `(k, j)`.
    let mut seen = |x: Option<u32>, ends: [u32; 2], k: usize, j: usize| -> u32 {
        let (x, second) = match x {
            Some(x) => (x, 1),
            None => {
                edge_verts.push(ends);
                ((edge_verts.len() - 1) as u32, 0)
            }
        };
        let slot = 2 * x as usize + second;
        edge_faces[slot] = k as u32;
        edge_local[slot] = j as u16;
        face_edges[3 * k + j] = x;
        x
    };
    for e in 0..ne {
        let (c0, c1) = first_corner(e);
        let (a, b) = (p.face_verts[c0], p.face_verts[next(c0)]);
        let (pf, pg) = ((pv + c0 / 3) as u32, (pv + c1 / 3) as u32);
        let k = 2 * e;
        // Face 2e: a -> P(f1) (the spoke of a's corner in f1, after c1), the flipped edge,
        // P(f0) -> a (the spoke of c0).
        let known = |s: u32| (s != none).then_some(s);
        let x = seen(known(spoke[next(c1)]), [a, pg], k, 0);
        spoke[next(c1)] = x;
        let flip = seen(None, [pg, pf], k, 1);
        let x = seen(known(spoke[c0]), [pf, a], k, 2);
        spoke[c0] = x;
        // Face 2e + 1: b -> P(f0) (the spoke after c0), the flipped edge, P(f1) -> b.
        let x = seen(known(spoke[next(c0)]), [b, pf], k + 1, 0);
        spoke[next(c0)] = x;
        seen(Some(flip), [pf, pg], k + 1, 1);
        let x = seen(known(spoke[c1]), [pg, b], k + 1, 2);
        spoke[c1] = x;
    }
    drop(spoke);
    // Per parent edge: its start in its first face, so that the child face of edge `e`
    // holding its end `v` is `2 e` at the start and `2 e + 1` at the end.
    let starts: Vec<u32> = (0..ne).map(|e| p.face_verts[first_corner(e).0]).collect();
    let at_end = |e: usize, v: u32| (2 * e + usize::from(starts[e] != v)) as u32;
    // Vertex relations: parent vertices keep their valence, face points have six.
    let mut voff = Vec::with_capacity(nv + 1);
    voff.push(0u32);
    let mut at = 0u32;
    for v in 0..pv {
        at += p.vert_edge_offsets[v + 1] - p.vert_edge_offsets[v];
        voff.push(at);
    }
    for _ in 0..nf {
        at += 6; // not a weight: six faces around a face point
        voff.push(at);
    }
    let total = at as usize;
    let mut vfaces = vec![0u32; total];
    let mut vlocal = vec![0u16; total];
    let mut vedges = vec![0u32; total];
    for v in 0..pv {
        let edges = p.vertex_edges(v);
        let s = voff[v] as usize;
        put_ring(
            |i| (at_end(edges[i] as usize, v as u32), 0),
            edges.len(),
            &face_edges,
            (&mut vfaces[s..], &mut vlocal[s..], &mut vedges[s..]),
        );
    }
    for f in 0..nf {
        let vs = &p.face_verts[3 * f..3 * f + 3];
        let es = &p.face_edges[3 * f..3 * f + 3];
        let ring: [(u32, u16); 6] = core::array::from_fn(|i| {
            let k = i / 2; // not a weight: two ring faces per edge of the face
            let e = es[k] as usize;
            if i % 2 == 0 {
                (at_end(e, vs[k]), 2)
            } else {
                (at_end(e, vs[(k + 1) % 3]), 1)
            }
        });
        let s = voff[pv + f] as usize;
        put_ring(
            |i| ring[i],
            6, // not a weight: six faces around a face point
            &face_edges,
            (&mut vfaces[s..], &mut vlocal[s..], &mut vedges[s..]),
        );
    }
    let mut face_offsets = Vec::with_capacity(2 * ne + 1);
    face_offsets.extend((0..=2 * ne).map(|k| 3 * k as u32));
    Some(Level {
        num_vertices: nv,
        face_offsets,
        face_verts: fv.to_vec(),
        face_edges,
        face_holes: vec![false; 2 * ne],
        edge_face_offsets: (0..=ce).map(|x| 2 * x as u32).collect(),
        edge_faces,
        edge_face_local: edge_local,
        edge_sharpness: vec![0.0; ce],
        edge_tags: vec![0; ce],
        edge_verts,
        vert_face_offsets: voff.clone(),
        vert_faces: vfaces,
        vert_face_local: vlocal,
        vert_edge_offsets: voff,
        vert_edges: vedges,
        vert_sharpness: vec![0.0; nv],
        vert_rules: vec![Rule::Smooth; nv],
        vert_tags: vec![0; nv],
        max_valence: p.max_valence.max(6),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::TopologyDescriptor;
    use krpa_scheme::SchemeKind;
    use krpa_testkit::shapes;
    use proptest::prelude::*;

    /// The closed triangle meshes with their vertices renumbered by `vperm`, their faces
    /// reordered by `fperm` and each face's corners rotated by `rot` (all taken modulo).
    fn relabelled(
        soup: &krpa_testkit::MeshSoup,
        vperm: &[usize],
        fperm: &[usize],
        rot: &[usize],
    ) -> (usize, Vec<u32>) {
        let nv = soup.num_vertices();
        let nf = soup.face_sizes.len();
        let mut vmap: Vec<u32> = (0..nv as u32).collect();
        for (i, &k) in vperm.iter().enumerate() {
            vmap.swap(i % nv, k % nv);
        }
        let mut order: Vec<usize> = (0..nf).collect();
        for (i, &k) in fperm.iter().enumerate() {
            order.swap(i % nf, k % nf);
        }
        let mut fv = Vec::with_capacity(3 * nf);
        for (i, &f) in order.iter().enumerate() {
            let t = &soup.face_indices[3 * f..3 * f + 3];
            let r = rot.get(i).copied().unwrap_or(0) % 3;
            fv.extend((0..3).map(|j| vmap[t[(j + r) % 3] as usize]));
        }
        (nv, fv)
    }

    /// Refines `levels` sqrt(3) steps, checking at each that the index-arithmetic child
    /// equals the child derived from its faces, field for field.
    fn check(nv: usize, fv: &[u32], levels: usize) {
        let sizes = vec![3u32; fv.len() / 3];
        let d = TopologyDescriptor::new(nv, &sizes, fv);
        let mut r = crate::Refiner::new(SchemeKind::Sqrt3, Options::default(), &d).unwrap();
        r.refine_uniform(levels).unwrap();
        for l in 0..levels {
            let (p, step) = (r.level(l), r.refinement(l));
            let input = StepInput {
                parent: p,
                refinement: step,
                counts: Sqrt3Split.child_counts(&LevelEstimate::of(
                    p.num_vertices(),
                    p.num_edges(),
                    p.num_faces(),
                    p.num_face_vertices(),
                )),
                scheme: SchemeKind::Sqrt3,
                options: Options::default(),
            };
            let (cnv, cfv, _) = faces(p, step.trisects()).unwrap();
            let fast = closed_child(p, &cfv, cnv).expect("a closed untagged parent");
            let sizes = vec![3u32; cfv.len() / 3];
            let derived = super::super::child_from_faces(&input, &sizes, &cfv, cnv).unwrap();
            assert_eq!(fast, derived, "level {}", l + 1);
            assert_eq!(&fast, r.level(l + 1));
        }
    }

    #[test]
    fn closed_child_equals_the_derived_level_on_the_shapes() {
        for s in [
            shapes::tetrahedron(),
            shapes::octahedron(),
            shapes::icosahedron(),
        ] {
            check(s.num_vertices(), &s.face_indices, 3);
        }
        let t = shapes::tri_torus(5, 4);
        check(t.num_vertices(), &t.face_indices, 3);
    }

    #[test]
    fn closed_child_refuses_open_tagged_and_doubled_parents() {
        let grid = shapes::tri_grid(2, 2);
        let d = TopologyDescriptor::new(grid.num_vertices(), &grid.face_sizes, &grid.face_indices);
        let r = crate::Refiner::new(SchemeKind::Sqrt3, Options::default(), &d).unwrap();
        let (nv, fv, _) = faces(r.level(0), false).unwrap();
        assert!(closed_child(r.level(0), &fv, nv).is_none());
        let t = shapes::tetrahedron();
        let d = TopologyDescriptor::new(4, &t.face_sizes, &t.face_indices)
            .with_creases(&[[0, 1]], &[0.5]);
        let r = crate::Refiner::new(SchemeKind::Sqrt3, Options::default(), &d).unwrap();
        let (nv, fv, _) = faces(r.level(0), false).unwrap();
        assert!(closed_child(r.level(0), &fv, nv).is_none());
        // Two triangles on the same three vertices: every edge joins the same two faces, so
        // the flipped edges coincide and the level is derived.
        let d = TopologyDescriptor::new(3, &[3, 3], &[0, 1, 2, 0, 2, 1]);
        let r = crate::Refiner::new(SchemeKind::Sqrt3, Options::default(), &d).unwrap();
        let (nv, fv, _) = faces(r.level(0), false).unwrap();
        assert!(closed_child(r.level(0), &fv, nv).is_none());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn closed_child_equals_the_derived_level_relabelled(
            shape in 0usize..4,
            vperm in proptest::collection::vec(0usize..1000, 0..40),
            fperm in proptest::collection::vec(0usize..1000, 0..60),
            rot in proptest::collection::vec(0usize..3, 0..60),
        ) {
            let s = match shape {
                0 => shapes::tetrahedron(),
                1 => shapes::octahedron(),
                2 => shapes::icosahedron(),
                _ => shapes::tri_torus(4, 3),
            };
            let (nv, fv) = relabelled(&s, &vperm, &fperm, &rot);
            check(nv, &fv, 2);
        }
    }
}
