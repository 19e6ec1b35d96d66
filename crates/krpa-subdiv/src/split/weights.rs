//! The weights of one refinement step as a sparse table (CSR: for each child vertex the
//! parent vertices and their weights), built from krpa-scheme's rule functions on the
//! parent [`Level`]'s neighbourhoods: the one path of the schemes without OpenSubdiv masks
//! (sqrt(3), Doo-Sabin, mid-edge, modified butterfly, Kobbelt, interpolating sqrt(3)),
//! reached through each scheme's [`Rules`](crate::rules::Rules) impl.

use super::sqrt3::{edge_corners, next_corner};
use crate::level::{Level, range};
use crate::par::for_chunks;
use crate::sharpness::half_sharpness;
use crate::{Primvar, Refinement};
use krpa_scheme::{
    Butterfly, Crease, CurveRule, DooSabin, InterpolatingSqrt3, Kobbelt, MidEdge, MidEdgeWeights,
    Options, Rule, Sqrt3, blend_masks, is_sharp, semi_sharp_blend,
};

/// For each child vertex `i`, the parent vertices `parents[offsets[i]..offsets[i + 1]]`
/// and their weights. An entry `k >= aux.base` stands for the auxiliary value
/// `k - aux.base` (a sum that several rows share, such as a big face's harmonic sums), itself
/// a row over the parent vertices; with no auxiliary rows every entry is a parent vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct WeightTable {
    pub(crate) offsets: Vec<u32>,
    pub(crate) parents: Vec<u32>,
    pub(crate) weights: Vec<f64>,
    pub(crate) aux: Aux,
}

/// The auxiliary rows of a [`WeightTable`]: `offsets` empty when there are none.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Aux {
    /// The index of auxiliary value 0 in the main rows (the parent vertex count).
    pub(crate) base: u32,
    pub(crate) offsets: Vec<u32>,
    pub(crate) parents: Vec<u32>,
    pub(crate) weights: Vec<f64>,
}

impl Aux {
    fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }
    /// Appends a row and returns its index in the main rows.
    fn push(&mut self, terms: impl Iterator<Item = (u32, f64)>) -> u32 {
        if self.offsets.is_empty() {
            self.offsets.push(0);
        }
        let index = self.base + self.len() as u32;
        for (p, w) in terms {
            self.parents.push(p);
            self.weights.push(w);
        }
        self.offsets.push(self.parents.len() as u32);
        index
    }
}

impl WeightTable {
    /// Room for `rows` more rows of `terms` more terms in all.
    fn reserve(&mut self, rows: usize, terms: usize) {
        self.offsets.reserve(rows);
        self.parents.reserve(terms);
        self.weights.reserve(terms);
    }
    #[inline]
    fn push(&mut self, terms: &[(u32, f64)]) {
        self.parents.extend(terms.iter().map(|t| t.0));
        self.weights.extend(terms.iter().map(|t| t.1));
        self.offsets.push(self.parents.len() as u32);
    }
    /// Number of child vertices.
    pub(crate) fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }
    /// Heap bytes.
    pub(crate) fn bytes(&self) -> usize {
        4 * (self.offsets.len() + self.aux.offsets.len())
            + 12 * (self.parents.len() + self.aux.parents.len())
    }
    /// Row `i` over the parent vertices: `f(parent, weight)` for each term, auxiliary
    /// values expanded into their rows (so a parent may come more than once).
    pub(crate) fn for_each_term(&self, i: usize, mut f: impl FnMut(usize, f64)) {
        for k in range(&self.offsets, i) {
            let (p, w) = (self.parents[k], self.weights[k]);
            if self.aux.offsets.is_empty() || p < self.aux.base {
                f(p as usize, w);
            } else {
                for j in range(&self.aux.offsets, (p - self.aux.base) as usize) {
                    f(self.aux.parents[j] as usize, w * self.aux.weights[j]);
                }
            }
        }
    }
    /// The child values of every row, each written once into a new vector (no pre-filled
    /// buffer), in parallel with the `rayon` feature; equal to [`apply`](Self::apply) bit
    /// for bit (a table with auxiliary rows goes through `apply`).
    pub(crate) fn to_vec<P: Primvar>(&self, src: &[P]) -> Vec<P> {
        let Some(any) = src.first() else {
            return Vec::new();
        };
        if !self.aux.offsets.is_empty() {
            let mut out = vec![any.clone(); self.len()];
            self.apply(src, &mut out);
            return out;
        }
        let row = |i: usize| {
            let r = range(&self.offsets, i);
            let Some(&first) = self.parents.get(r.start).filter(|_| !r.is_empty()) else {
                return any.clone();
            };
            let mut d = src[first as usize].clone();
            d.clear();
            for k in r {
                d.add_weighted(&src[self.parents[k] as usize], self.weights[k]);
            }
            d
        };
        #[cfg(feature = "rayon")]
        {
            use rayon::prelude::*;
            (0..self.len())
                .into_par_iter()
                .with_min_len(crate::par::CHUNK)
                .map(row)
                .collect()
        }
        #[cfg(not(feature = "rayon"))]
        {
            (0..self.len()).map(row).collect()
        }
    }
    /// `dst[i] = sum_k weights[k] src[parents[k]]`, in parallel chunks with the `rayon`
    /// feature (each row summed in table order: independent of the thread count); the
    /// auxiliary values first, the same way.
    pub(crate) fn apply<P: Primvar>(&self, src: &[P], dst: &mut [P]) {
        let Some(zero) = src.first() else {
            return;
        };
        let mut aux = vec![zero.clone(); self.aux.len()];
        if !aux.is_empty() {
            rows_into(
                &self.aux.offsets,
                &self.aux.parents,
                &self.aux.weights,
                src,
                &[],
                &mut aux,
            );
        }
        rows_into(&self.offsets, &self.parents, &self.weights, src, &aux, dst);
    }
}

/// `dst[i] = sum_k weights[k] value(parents[k])` over the rows `offsets`, where `value(k)`
/// is `src[k]` below `src.len()` and `aux[k - src.len()]` from there.
fn rows_into<P: Primvar>(
    offsets: &[u32],
    parents: &[u32],
    weights: &[f64],
    src: &[P],
    aux: &[P],
    dst: &mut [P],
) {
    let value = |k: u32| -> &P {
        let k = k as usize;
        if k < src.len() {
            &src[k]
        } else {
            &aux[k - src.len()]
        }
    };
    for_chunks(dst, |start, out| {
        for (i, d) in out.iter_mut().enumerate() {
            let r = range(offsets, start + i);
            let Some(&first) = parents.get(r.start) else {
                continue;
            };
            *d = value(first).clone();
            d.clear();
            for k in r {
                d.add_weighted(value(parents[k]), weights[k]);
            }
        }
    });
}

/// Rows pushed in any order, each for a given child vertex, put into child order by
/// [`Rows::finish`].
struct Rows {
    child: Vec<u32>,
    table: WeightTable,
}

impl Rows {
    fn new() -> Self {
        Self {
            child: Vec::new(),
            table: WeightTable {
                offsets: vec![0],
                ..WeightTable::default()
            },
        }
    }
    /// [`new`](Self::new) with room for `rows` rows of `terms` terms in all.
    fn with_capacity(rows: usize, terms: usize) -> Self {
        let mut r = Self::new();
        r.child.reserve(rows);
        r.table.reserve(rows, terms);
        r
    }
    fn push(&mut self, child: usize, terms: &[(u32, f64)]) {
        self.child.push(child as u32);
        self.table.push(terms);
    }
    /// The table in child order (every child vertex has been pushed once): as it is when
    /// the rows were pushed in child order (the vertices-first numbering of the triangle
    /// and quad splits), else copied row by row into that order.
    fn finish(self) -> WeightTable {
        if self.child.iter().enumerate().all(|(i, &c)| c as usize == i) {
            return self.table;
        }
        let n = self.child.len();
        let mut row_of = vec![0u32; n];
        for (row, &c) in self.child.iter().enumerate() {
            row_of[c as usize] = row as u32;
        }
        let mut t = WeightTable {
            offsets: Vec::with_capacity(n + 1),
            parents: Vec::with_capacity(self.table.parents.len()),
            weights: Vec::with_capacity(self.table.weights.len()),
            aux: Aux::default(),
        };
        t.offsets.push(0);
        for &row in &row_of {
            let r = range(&self.table.offsets, row as usize);
            t.parents.extend_from_slice(&self.table.parents[r.clone()]);
            t.weights.extend_from_slice(&self.table.weights[r]);
            t.offsets.push(t.parents.len() as u32);
        }
        t
    }
}

/// sqrt(3)'s smooth vertex weights `(own, neighbour)` per valence.
type Sqrt3Smooth = PerValence<(f64, f64), fn(usize) -> (f64, f64)>;

/// A rule of krpa-scheme evaluated once per valence: `get(n)` is `rule(n)` bit for bit,
/// computed the first time valence `n` is met (the engine's mask cache of issue 13; the
/// weights themselves stay in krpa-scheme). The table grows to the largest valence asked
/// for, which is at most the parent's edge count.
pub(crate) struct PerValence<T, F> {
    rule: F,
    table: Vec<Option<T>>,
}

impl<T: Copy, F: Fn(usize) -> T> PerValence<T, F> {
    /// An empty cache of `rule`.
    pub(crate) fn new(rule: F) -> Self {
        Self {
            rule,
            table: Vec::new(),
        }
    }
    /// `rule(n)`, from the cache after the first call for `n`.
    #[inline]
    pub(crate) fn get(&mut self, n: usize) -> T {
        if let Some(Some(w)) = self.table.get(n) {
            return *w;
        }
        if self.table.len() <= n {
            self.table.resize(n + 1, None);
        }
        let w = (self.rule)(n);
        self.table[n] = Some(w);
        w
    }
}

/// The corners of a closed, untagged, manifold triangle level across each other: `twin[c]`
/// is the corner of the other face of corner `c`'s edge (the edge from corner `c` to the
/// next one), where that edge runs the other way; `None` unless the level is one that
/// [`closed_and_untagged`](super::sqrt3::closed_and_untagged) accepts, with three distinct
/// vertices in every triangle and every edge's two faces oppositely oriented. On such a
/// level the generic walks of the butterfly and interpolating sqrt(3) rows (the face across
/// an edge, the vertex of a face off an edge) are a lookup in `twin` and a corner step,
/// which the fast rows of [`butterfly`] and [`interpolating_sqrt3`] use. Linear in the
/// level's size.
fn closed_twins(p: &Level) -> Option<Vec<u32>> {
    if !super::sqrt3::closed_and_untagged(p)
        || p.face_verts
            .chunks_exact(3) // not a weight: triangles
            .any(|t| t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
        return None;
    }
    let fv = &p.face_verts;
    let mut twin = vec![0u32; fv.len()];
    for e in 0..p.num_edges() {
        let k = p.edge_face_offsets[e] as usize;
        let ca = 3 * p.edge_faces[k] as usize + p.edge_face_local[k] as usize;
        let cb = 3 * p.edge_faces[k + 1] as usize + p.edge_face_local[k + 1] as usize;
        if fv[ca] != fv[tri_next(cb)] || fv[cb] != fv[tri_next(ca)] {
            return None;
        }
        twin[ca] = cb as u32;
        twin[cb] = ca as u32;
    }
    Some(twin)
}

/// The corner after corner `c` of its triangle (corners `3 f .. 3 f + 3`).
#[inline]
fn tri_next(c: usize) -> usize {
    if c % 3 == 2 { c - 2 } else { c + 1 } // not a weight: corner arithmetic
}

/// The corner before corner `c` of its triangle.
#[inline]
fn tri_prev(c: usize) -> usize {
    if c.is_multiple_of(3) { c + 2 } else { c - 1 } // not a weight: corner arithmetic
}

/// Every parent vertex kept at its child vertex (the interpolating schemes).
fn keep_vertices(p: &Level, r: &Refinement, rows: &mut Rows) {
    for v in 0..p.num_vertices() {
        rows.push(r.vertex_child_vertex(v), &[(v as u32, 1.0)]); // not a weight: kept
    }
}

/// The other end of edge `e` from `v`.
#[inline]
fn other_end(p: &Level, e: u32, v: u32) -> u32 {
    let [a, b] = p.edge_verts[e as usize];
    if a == v { b } else { a }
}

/// The face across edge `e` from face `f`, if the edge has one.
fn face_across(p: &Level, e: usize, f: usize) -> Option<usize> {
    p.edge_faces(e)
        .iter()
        .map(|&g| g as usize)
        .find(|&g| g != f)
}

/// The vertex of triangle `g` that is not on its edge `e`.
fn opposite_in(p: &Level, g: usize, e: usize) -> u32 {
    let [a, b] = p.edge_verts[e];
    p.face_vertices(g)
        .iter()
        .copied()
        .find(|&x| x != a && x != b)
        .unwrap_or(a)
}

/// How much of edge `e`'s new point comes from the crease rule in this step, OpenSubdiv's
/// decision in `Sdc::Scheme::ComputeEdgeVertexMask` (the engine's masks make the same one):
/// 1 for a crease (sharpness from 1 up, boundary edges included, or under Chaikin decay
/// both child halves still sharp), 0 for a smooth edge, and
/// [`semi_sharp_blend`]`(s)` for a semi-sharp edge that becomes smooth in this step.
fn crease_share(p: &Level, crease: &Crease, e: usize, around: &mut Vec<f32>) -> f64 {
    let s = p.edge_sharpness[e];
    if s <= 0.0 {
        return 0.0;
    }
    let crease_now = s >= 1.0
        || (!crease.is_uniform()
            && p.edge_verts[e]
                .iter()
                .all(|&v| half_sharpness(p, crease, s, v as usize, around) > 0.0));
    if crease_now { 1.0 } else { semi_sharp_blend(s) }
}

/// Whether `v` bounds the smooth rules of its edges as a boundary vertex does: a boundary
/// vertex, or a crease or corner vertex (two or more sharp edges, or a sharp vertex). An
/// open edge is an infinitely sharp crease, so the boundary is the special case.
fn on_crease(p: &Level, v: usize) -> bool {
    p.is_vertex_boundary(v) || matches!(p.vert_rules[v], Rule::Crease | Rule::Corner)
}

/// `share * crease + (1 - share) * smooth` as one list of terms, in `smooth`: krpa-scheme's
/// [`blend_masks`] on the two lists laid end to end; `smooth` unchanged at share 0 and
/// replaced by `crease` at share 1 (so an untagged or fully sharp edge keeps its exact
/// weights).
fn blend_terms(smooth: &mut Vec<(u32, f64)>, crease: &[(u32, f64)], share: f64) {
    if share <= 0.0 {
        return;
    }
    if share >= 1.0 {
        smooth.clear();
        smooth.extend_from_slice(crease);
        return;
    }
    let mut w: Vec<f64> = smooth.iter().map(|t| t.1).collect();
    let mut c = vec![0.0; w.len()];
    c.extend(crease.iter().map(|t| t.1));
    blend_masks(&c, &mut w, share);
    smooth.extend_from_slice(crease);
    for (t, x) in smooth.iter_mut().zip(w) {
        t.1 = x;
    }
}

/// The four-point rule of creases, `(-1, 9, 9, -1) / 16`: krpa-scheme's
/// [`CurveRule::FourPoint`] edge-point mask.
fn crease_four_point() -> [f64; 4] {
    let m = CurveRule::FourPoint.masks()[1].weights;
    [m[0], m[1], m[2], m[3]]
}

/// The terms of the point beyond `v` on the crease chain of the sharp edge `(v, q)`, times
/// `w`. Where `v` has exactly two sharp edges the chain goes on: the other end of `v`'s
/// other sharp edge. Where it ends (a corner: a sharp vertex or three or more sharp edges;
/// a dart; with `net_corner`, Kobbelt's corner of the net, a boundary vertex with one face)
/// the point is the linear extrapolation `2 v - q` ([`Kobbelt::EXTRAPOLATION`]), the end
/// rule of krpa-curve's open four-point polygon. A semi-sharp corner that becomes smooth in
/// this step blends the two by [`blend_masks`] with share [`semi_sharp_blend`]`(s_v)`.
fn beyond_on_crease(
    p: &Level,
    crease: &Crease,
    (v, q): (u32, u32),
    w: f64,
    net_corner: bool,
    terms: &mut Vec<(u32, f64)>,
) {
    let (mut count, mut next) = (0usize, None);
    for &x in p.vertex_edges(v as usize) {
        if p.edge_sharpness[x as usize] > 0.0 {
            count += 1;
            let o = other_end(p, x, v);
            if o != q {
                next = Some(o);
            }
        }
    }
    let corner_of_net = net_corner && p.is_vertex_boundary(v as usize) && {
        // not a weight: a face count
        p.vertex_faces(v as usize).len() == 1
    };
    let vs = p.vert_sharpness[v as usize];
    let end_share = if count != 2 || corner_of_net || crease.subdivide_vertex(vs) > 0.0 {
        1.0
    } else {
        semi_sharp_blend(vs).min(1.0)
    };
    let [a, b] = Kobbelt::EXTRAPOLATION;
    match next {
        Some(o) if end_share <= 0.0 => terms.push((o, w)),
        Some(o) if end_share < 1.0 => {
            let mut on = vec![(o, w)];
            blend_terms(&mut on, &[(v, a * w), (q, b * w)], end_share);
            terms.extend_from_slice(&on);
        }
        _ => terms.extend_from_slice(&[(v, a * w), (q, b * w)]),
    }
}

/// The four-point rule along the crease chain of the sharp edge `(a, b)`, ends by
/// [`beyond_on_crease`].
fn crease_terms(
    p: &Level,
    crease: &Crease,
    (a, b): (u32, u32),
    net_corner: bool,
    terms: &mut Vec<(u32, f64)>,
) {
    let [w0, w1, w2, w3] = crease_four_point();
    beyond_on_crease(p, crease, (a, b), w0, net_corner, terms);
    terms.extend_from_slice(&[(a, w1), (b, w2)]);
    beyond_on_crease(p, crease, (b, a), w3, net_corner, terms);
}

/// The modified butterfly's smooth rule for the interior edge `e` of faces `f0`, `f1` with
/// ends `a`, `b`: the 8-point stencil when each end is regular (valence 6) or on a crease,
/// with the wing across a sharp edge of `f0` or `f1` reflected across it (Zorin's rule
/// next to a boundary, as OpenMesh's `ModifiedButterflyT` builds it: the virtual wing is
/// `x + y - c` for the sharp edge `(x, y)` and the face's third vertex `c`); else the mean
/// of the extraordinary stencils of the ends off the crease that are not regular.
#[allow(clippy::too_many_arguments)]
fn butterfly_smooth(
    p: &Level,
    e: usize,
    (f0, f1): (usize, usize),
    (a, b): (u32, u32),
    terms: &mut Vec<(u32, f64)>,
    weights: &mut Vec<f64>,
) {
    let [half, opposite, wing] = Butterfly::REGULAR;
    let valence = |v: u32| p.vertex_edges(v as usize).len();
    // not a weight: the regular valence
    let regular = |v: u32| valence(v) == 6;
    let creased = |v: u32| on_crease(p, v as usize);
    let eight = (creased(a) || regular(a)) && (creased(b) || regular(b));
    if eight {
        terms.extend_from_slice(&[(a, half), (b, half)]);
        for f in [f0, f1] {
            terms.push((opposite_in(p, f, e), opposite));
            for &w in p.face_edges(f) {
                let w = w as usize;
                if w == e {
                    continue;
                }
                match face_across(p, w, f).filter(|_| p.edge_sharpness[w] <= 0.0) {
                    Some(g) => terms.push((opposite_in(p, g, w), wing)),
                    None => {
                        // The wing reflected across the sharp (or boundary) edge.
                        let [x, y] = p.edge_verts[w];
                        terms.extend_from_slice(&[
                            (x, wing),
                            (y, wing),
                            (opposite_in(p, f, w), -wing),
                        ]);
                    }
                }
            }
        }
    } else {
        let ends = [a, b].into_iter().filter(|&v| !regular(v) && !creased(v));
        let scale = Butterfly::end_share(ends.clone().count());
        for v in ends {
            let ring = p.vertex_edges(v as usize);
            let k = ring.len();
            let i0 = ring.iter().position(|&x| x as usize == e).unwrap_or(0);
            Butterfly::extraordinary_weights(k, weights);
            terms.push((v, Butterfly::CENTER * scale));
            for (j, &s) in weights.iter().enumerate() {
                terms.push((other_end(p, ring[(i0 + j) % k], v), s * scale));
            }
        }
    }
}

/// The modified butterfly's edge points (Zorin, Schroeder and Sweldens 1996; the rule set
/// of [`crate::butterfly`], on the triangle split's numbering), with creases: a sharp edge
/// (a boundary edge is one) by the four-point rule along its crease chain
/// ([`crease_terms`]; Zorin, Schroeder and Sweldens 1996, section 4, and Zorin's
/// *Subdivision for modeling and animation*, SIGGRAPH 2000 course notes, ch. 4: the crease
/// is then the four-point curve, `C^1` and interpolating), a smooth edge by
/// [`butterfly_smooth`] with the crease vertices and sharp edges in the roles of boundary
/// vertices and edges, a semi-sharp edge that becomes smooth by the blend of both.
pub(crate) fn butterfly(p: &Level, r: &Refinement, crease: &Crease) -> WeightTable {
    butterfly_rows(p, r, crease, true)
}

/// [`butterfly`], through [`butterfly_closed`] on a closed, untagged level when `fast`
/// (the unit tests compare both paths).
fn butterfly_rows(p: &Level, r: &Refinement, crease: &Crease, fast: bool) -> WeightTable {
    // One term per kept vertex, the eight of the regular stencil per edge point.
    let (nv, ne) = (p.num_vertices(), p.num_edges());
    let mut rows = Rows::with_capacity(nv + ne, nv.saturating_add(ne.saturating_mul(8))); // not a weight: a capacity
    keep_vertices(p, r, &mut rows);
    let (mut terms, mut on_chain) = (Vec::new(), Vec::new());
    let (mut weights, mut around) = (Vec::new(), Vec::new());
    if let Some(twin) = closed_twins(p).filter(|_| fast) {
        butterfly_closed(p, r, &twin, &mut rows, &mut terms, &mut weights);
        return rows.finish();
    }
    for e in 0..p.num_edges() {
        terms.clear();
        let (f0, c0, other) = edge_corners(p, e);
        let (a, b) = (p.face_verts[c0], p.face_verts[next_corner(p, f0, c0)]);
        let share = match other {
            None => 1.0,
            Some(_) => crease_share(p, crease, e, &mut around),
        };
        if let Some((f1, _)) = other
            && share < 1.0
        {
            butterfly_smooth(p, e, (f0, f1), (a, b), &mut terms, &mut weights);
        }
        if share > 0.0 {
            on_chain.clear();
            crease_terms(p, crease, (a, b), false, &mut on_chain);
            blend_terms(&mut terms, &on_chain, share);
        }
        rows.push(r.edge_child_vertex(e), &terms);
    }
    rows.finish()
}

/// The butterfly's edge points on a closed, untagged level (`twin` from [`closed_twins`]),
/// equal term for term to the rows of [`butterfly`]'s generic path (no edge is sharp, so
/// every row is [`butterfly_smooth`]'s): the eight-point stencil where both ends are
/// regular, in the same order (the ends, then per face of the edge, first face first, the
/// vertex off the edge and the wings across the face's other two edges in the face's
/// order), read from the corners; [`butterfly_smooth`] itself at an extraordinary end.
fn butterfly_closed(
    p: &Level,
    r: &Refinement,
    twin: &[u32],
    rows: &mut Rows,
    terms: &mut Vec<(u32, f64)>,
    weights: &mut Vec<f64>,
) {
    let [half, opposite, wing] = Butterfly::REGULAR;
    let fv = &p.face_verts;
    // not a weight: the regular valence
    let regular = |v: u32| range(&p.vert_edge_offsets, v as usize).len() == 6;
    for e in 0..p.num_edges() {
        let k = p.edge_face_offsets[e] as usize;
        let ca = 3 * p.edge_faces[k] as usize + p.edge_face_local[k] as usize;
        let c0 = ca.min(twin[ca] as usize);
        let c1 = ca.max(twin[ca] as usize);
        let (a, b) = (fv[c0], fv[tri_next(c0)]);
        let child = r.edge_child_vertex(e);
        if regular(a) && regular(b) {
            let mut row = [(0u32, 0.0f64); 8]; // not a weight: the stencil's size
            row[0] = (a, half);
            row[1] = (b, half);
            let mut i = 2; // not a weight: after the two ends
            for c in [c0, c1] {
                row[i] = (fv[tri_prev(c)], opposite);
                i += 1;
                let first = c - c % 3; // not a weight: the face's first corner
                for w in first..first + 3 {
                    if w != c {
                        row[i] = (fv[tri_prev(twin[w] as usize)], wing);
                        i += 1;
                    }
                }
            }
            rows.push(child, &row);
        } else {
            terms.clear();
            butterfly_smooth(p, e, (c0 / 3, c1 / 3), (a, b), terms, weights);
            rows.push(child, terms);
        }
    }
}

/// The neighbours of `v` in the order of its edges (counter-clockwise; on the boundary
/// the two boundary neighbours first and last).
fn ring_vertices(p: &Level, v: usize, out: &mut Vec<u32>) {
    out.clear();
    out.extend(p.vertex_edges(v).iter().map(|&e| other_end(p, e, v as u32)));
}

/// The terms of the point behind `v` on the grid line from `q` through `v`, times `w`, for
/// a smooth edge `(v, q)`: the opposite neighbour, Kobbelt's virtual point at an
/// extraordinary interior vertex ([`Kobbelt::virtual_opposite_weights`], its ring started
/// at `q`), or the extrapolation `2 v - q` where the line ends: at the boundary and, as
/// there, at a crease or corner vertex (the crease cuts the line).
pub(crate) fn behind(
    p: &Level,
    v: u32,
    q: u32,
    w: f64,
    ring: &mut Vec<u32>,
    c: &mut Vec<f64>,
    terms: &mut Vec<(u32, f64)>,
) {
    let [ea, eb] = Kobbelt::EXTRAPOLATION;
    if on_crease(p, v as usize) {
        terms.extend_from_slice(&[(v, ea * w), (q, eb * w)]);
        return;
    }
    ring_vertices(p, v as usize, ring);
    let n = ring.len();
    let at = ring.iter().position(|&x| x == q);
    if n != 4
        && let Some(i) = at
    {
        let cp = Kobbelt::virtual_opposite_weights(n, c);
        if cp != 0.0 {
            terms.push((v, cp * w));
        }
        terms.extend(
            c.iter()
                .enumerate()
                .map(|(j, &cj)| (ring[(i + j) % n], cj * w)),
        );
        return;
    }
    match at {
        Some(i) if n == 4 => terms.push((ring[(i + 2) % 4], w)),
        _ => terms.extend_from_slice(&[(v, ea * w), (q, eb * w)]),
    }
}

/// Kobbelt's interpolatory quad scheme (Kobbelt 1996; the rules of [`crate::kobbelt`], on
/// the quad split's numbering): edge points by the four-point rule along the grid line,
/// face points by the same rule across the face on edge points, expanded into parent
/// vertices. Creases as his boundary (an open edge is an infinitely sharp crease): a sharp
/// edge by the four-point rule along its crease chain ([`crease_terms`], ending at corners
/// and at the net's corners), a smooth edge at a crease vertex with the extrapolated point
/// behind it ([`behind`]), and a face point next to a sharp edge from the extrapolated
/// edge point `2 E_near - E_far` across it; semi-sharp edges that become smooth blend the
/// two rules.
pub(crate) fn kobbelt(p: &Level, r: &Refinement, crease: &Crease) -> WeightTable {
    let mut rows = Rows::new();
    keep_vertices(p, r, &mut rows);
    let [w0, w1, w2, w3] = Kobbelt::four_point();
    let (mut ring, mut c, mut around) = (Vec::new(), Vec::new(), Vec::new());
    // The edge points' rows, kept for the face points.
    let mut edge_rows = WeightTable {
        offsets: vec![0],
        ..WeightTable::default()
    };
    let mut shares = Vec::with_capacity(p.num_edges());
    let mut terms: Vec<(u32, f64)> = Vec::new();
    let mut on_chain: Vec<(u32, f64)> = Vec::new();
    for e in 0..p.num_edges() {
        terms.clear();
        let [a, b] = p.edge_verts[e];
        let share = if p.edge_faces(e).len() < 2 {
            1.0
        } else {
            crease_share(p, crease, e, &mut around)
        };
        shares.push(share);
        if share < 1.0 {
            behind(p, a, b, w0, &mut ring, &mut c, &mut terms);
            terms.extend_from_slice(&[(a, w1), (b, w2)]);
            behind(p, b, a, w3, &mut ring, &mut c, &mut terms);
        }
        if share > 0.0 {
            on_chain.clear();
            crease_terms(p, crease, (a, b), true, &mut on_chain);
            blend_terms(&mut terms, &on_chain, share);
        }
        edge_rows.push(&terms);
        rows.push(r.edge_child_vertex(e), &terms);
    }
    // An extraordinary vertex in the net: interior of valence other than 4, or on the
    // boundary with more than two faces (more than three edges).
    let extraordinary = (0..p.num_vertices()).any(|v| {
        let (faces, edges) = (p.vertex_faces(v).len(), p.vertex_edges(v).len());
        // not a weight: the regular valences
        faces > 0
            && if p.is_vertex_boundary(v) {
                edges > 3
            } else {
                edges != 4
            }
    });
    // Edge-point terms: (parent edge, weight), expanded at the end.
    let mut across: Vec<(u32, f64)> = Vec::new();
    let mut one: Vec<(u32, f64)> = Vec::new();
    for f in 0..p.num_faces() {
        let Some(child) = r.face_child_vertex(f) else {
            continue;
        };
        let fe = p.face_edges(f);
        across.clear();
        // The rule across the face's edges `near` and `far` (local indices), on their points
        // and those of the parallel edges beyond them; with an extraordinary vertex in the
        // net the mean of both directions (as `crate::kobbelt`).
        let dirs: &[(usize, usize)] = if extraordinary {
            &[(3, 1), (0, 2)]
        } else {
            &[(3, 1)]
        };
        // not a weight: the mean of the directions
        let scale = 1.0 / dirs.len() as f64;
        for &(near, far) in dirs {
            let (e_near, e_far) = (fe[near], fe[far]);
            across.extend_from_slice(&[(e_near, w1 * scale), (e_far, w2 * scale)]);
            for (en, ef, w) in [(e_near, e_far, w0), (e_far, e_near, w3)] {
                let [a, b] = Kobbelt::EXTRAPOLATION;
                let extrapolated = [(en, a * w * scale), (ef, b * w * scale)];
                let beyond = face_across(p, en as usize, f).map(|g| {
                    let ge = p.face_edges(g);
                    let j = ge.iter().position(|&x| x == en).unwrap_or(0);
                    (ge[(j + 2) % 4], w * scale)
                });
                match beyond {
                    Some(t) if shares[en as usize] <= 0.0 => across.push(t),
                    Some(t) => {
                        one.clear();
                        one.push(t);
                        blend_terms(&mut one, &extrapolated, shares[en as usize]);
                        across.extend_from_slice(&one);
                    }
                    None => across.extend_from_slice(&extrapolated),
                }
            }
        }
        terms.clear();
        for &(e, w) in &across {
            let rr = range(&edge_rows.offsets, e as usize);
            for k in rr {
                terms.push((edge_rows.parents[k], edge_rows.weights[k] * w));
            }
        }
        rows.push(child, &terms);
    }
    rows.finish()
}

/// The terms of sqrt(3)'s vertex point of `v` under `rule`, times `f`: the smooth rule
/// ([`Sqrt3::vertex_weights`]) for smooth vertices and darts, the vertex fixed at corners
/// and, on a crease (two of `sharpness`, the sharpness of `v`'s edges in order, positive),
/// fixed in odd steps and the ternary rule [`Sqrt3::BOUNDARY_VERTEX`] on the two crease
/// neighbours in trisecting steps.
#[allow(clippy::too_many_arguments)]
fn sqrt3_vertex(
    p: &Level,
    v: usize,
    rule: Rule,
    sharpness: &[f32],
    trisect: bool,
    f: f64,
    smooth: &mut Sqrt3Smooth,
    terms: &mut Vec<(u32, f64)>,
) {
    let vv = v as u32;
    let edges = p.vertex_edges(v);
    match rule {
        Rule::Smooth | Rule::Dart => {
            let (own, each) = smooth.get(edges.len());
            terms.push((vv, own * f));
            for &e in edges {
                terms.push((other_end(p, e, vv), each * f));
            }
        }
        Rule::Crease if trisect => {
            let mut sharp = edges
                .iter()
                .zip(sharpness)
                .filter(|&(_, &s)| is_sharp(s))
                .map(|(&e, _)| other_end(p, e, vv));
            let w = Sqrt3::BOUNDARY_VERTEX;
            match (sharp.next(), sharp.next()) {
                (Some(a), Some(b)) => {
                    terms.extend_from_slice(&[(a, w[0] * f), (vv, w[1] * f), (b, w[2] * f)]);
                }
                _ => terms.push((vv, f)),
            }
        }
        Rule::Crease | Rule::Corner => terms.push((vv, f)),
    }
}

/// The crease neighbour of `u` beyond its crease edge to `w`, when the crease chain goes on
/// through `u` (exactly two crease edges and no vertex sharpness); `None` at a chain end.
fn crease_beyond(p: &Level, u: u32, w: u32) -> Option<u32> {
    if p.vert_sharpness[u as usize] > 0.0 {
        return None;
    }
    let mut others = p
        .vertex_edges(u as usize)
        .iter()
        .filter(|&&e| super::sqrt3::is_crease(p, e as usize))
        .map(|&e| other_end(p, e, u));
    match (others.next(), others.next(), others.next()) {
        (Some(x), Some(y), None) => Some(if x == w { y } else { x }),
        _ => None,
    }
}

/// Kobbelt's sqrt(3) weights (the numbering of [`super::sqrt3`]), with creases handled as
/// the paper's boundary: vertex points by the rule of [`sqrt3_vertex`], blended between the
/// rules before and after a crease step pair's decay by OpenSubdiv's fractional weight
/// (`Sdc::Crease::ComputeFractionalWeight`) when they differ; face points the centroids;
/// in trisecting steps the two points of a crease edge by [`Sqrt3::BOUNDARY_EDGE`] on the
/// chain (or [`Sqrt3::CREASE_END_EDGE`] where the chain ends).
pub(crate) fn sqrt3(p: &Level, trisect: bool) -> WeightTable {
    use super::sqrt3::{decayed, is_crease};
    let crease = Crease::new(Options::default()); // uniform decay: option-independent
    let mut t = WeightTable {
        offsets: vec![0],
        ..WeightTable::default()
    };
    // A term per vertex and per vertex edge end, three per face point.
    let (nv, nf) = (p.num_vertices(), p.num_faces());
    t.reserve(nv + nf, nv + p.vert_edges.len() + p.face_verts.len());
    let mut terms: Vec<(u32, f64)> = Vec::new();
    let (mut before, mut after) = (Vec::new(), Vec::new());
    let mut smooth: Sqrt3Smooth = PerValence::new(Sqrt3::vertex_weights);
    for v in 0..p.num_vertices() {
        terms.clear();
        let vv = v as u32;
        if p.vertex_faces(v).is_empty() {
            terms.push((vv, 1.0)); // not a weight: an unused vertex is copied
            t.push(&terms);
            continue;
        }
        if p.vert_rules[v] == Rule::Smooth {
            // No sharp edge and no vertex sharpness: smooth before and after the decay, the
            // row written in place (the terms of `sqrt3_vertex` at factor 1).
            let edges = p.vertex_edges(v);
            let (own, each) = smooth.get(edges.len());
            t.parents.push(vv);
            t.weights.push(own);
            t.parents.extend(edges.iter().map(|&e| other_end(p, e, vv)));
            t.weights.extend(edges.iter().map(|_| each));
            t.offsets.push(t.parents.len() as u32);
            continue;
        }
        before.clear();
        before.extend(
            p.vertex_edges(v)
                .iter()
                .map(|&e| p.edge_sharpness[e as usize]),
        );
        after.clear();
        after.extend(before.iter().map(|&s| decayed(s)));
        let (vs, vs_after) = (p.vert_sharpness[v], decayed(p.vert_sharpness[v]));
        let count = |x: &[f32]| x.iter().filter(|&&s| is_sharp(s)).count();
        let rule = crease.vertex_rule(vs, count(&before));
        let rule_after = crease.vertex_rule(vs_after, count(&after));
        if rule == rule_after {
            // not a weight: one rule
            sqrt3_vertex(p, v, rule, &before, trisect, 1.0, &mut smooth, &mut terms);
        } else {
            let w = f64::from(crease.fractional_weight(vs, vs_after, &before, &after));
            sqrt3_vertex(p, v, rule, &before, trisect, w, &mut smooth, &mut terms);
            // not a weight: the blend's complement
            let rest = 1.0 - w;
            sqrt3_vertex(
                p,
                v,
                rule_after,
                &after,
                trisect,
                rest,
                &mut smooth,
                &mut terms,
            );
        }
        t.push(&terms);
    }
    let [e0, e1, e2] = Sqrt3::BOUNDARY_EDGE;
    let [end0, end1] = Sqrt3::CREASE_END_EDGE;
    // The point of crease edge (u, w) near u, pushed as one row.
    let near = |t: &mut WeightTable, u: u32, w: u32| match crease_beyond(p, u, w) {
        Some(x) => t.push(&[(x, e0), (u, e1), (w, e2)]),
        None => t.push(&[(u, end0), (w, end1)]),
    };
    for f in 0..p.num_faces() {
        let c = range(&p.face_offsets, f);
        let crease_corner = c
            .clone()
            .find(|&k| trisect && is_crease(p, p.face_edges[k] as usize));
        match crease_corner {
            None => {
                terms.clear();
                terms.extend(c.map(|k| (p.face_verts[k], Sqrt3::FACE)));
                t.push(&terms);
            }
            Some(k) => {
                // Only the crease edge's first face owns its two points.
                if edge_corners(p, p.face_edges[k] as usize).0 != f {
                    continue;
                }
                // Crease edge u -> w: the point near u, then the one near w.
                let (u, w) = (p.face_verts[k], p.face_verts[next_corner(p, f, k)]);
                near(&mut t, u, w);
                near(&mut t, w, u);
            }
        }
    }
    t
}

/// A half-edge of a triangle mesh seen as OpenMesh sees it, with crease edges as
/// boundaries: `a -> b` inside face `f`, or, with `outside`, the outer side of the cut edge
/// `(a, b)` whose inner half-edge `b -> a` lies in face `f` (a boundary edge, or one side of
/// a crease of sharpness at least 1: [`is_crease`](super::sqrt3::is_crease)).
#[derive(Clone, Copy, Debug)]
struct HalfEdge {
    f: u32,
    a: u32,
    b: u32,
    outside: bool,
}

/// Half-edge walks on a parent level of triangles, cut along its crease edges (see
/// [`HalfEdge`]); the cut edges bound the fans of the vertices on them.
struct Walk<'a> {
    p: &'a Level,
}

impl Walk<'_> {
    /// The edge of face `f` from corner vertex `a` (the face's edge leaving `a`).
    fn edge_from(&self, f: usize, a: u32) -> usize {
        let r = range(&self.p.face_offsets, f);
        let c = r
            .clone()
            .find(|&c| self.p.face_verts[c] == a)
            .unwrap_or(r.start);
        self.p.face_edges[c] as usize
    }
    /// The corner of triangle `f` after `a` (`step` 1) or before it (`step` 2).
    fn corner(&self, f: usize, a: u32, step: usize) -> u32 {
        let vs = self.p.face_vertices(f);
        let i = vs.iter().position(|&x| x == a).unwrap_or(0);
        vs[(i + step) % vs.len()]
    }
    fn inside(f: usize, a: u32, b: u32) -> HalfEdge {
        HalfEdge {
            f: f as u32,
            a,
            b,
            outside: false,
        }
    }
    fn opposite(&self, h: HalfEdge) -> HalfEdge {
        if h.outside {
            return Self::inside(h.f as usize, h.b, h.a);
        }
        let f = h.f as usize;
        let e = self.edge_from(f, h.a);
        match face_across(self.p, e, f).filter(|_| !super::sqrt3::is_crease(self.p, e)) {
            Some(g) => Self::inside(g, h.b, h.a),
            None => HalfEdge {
                f: h.f,
                a: h.b,
                b: h.a,
                outside: true,
            },
        }
    }
    /// Around vertex `v` from face `g` (position `k` in its fan), the first cut edge met
    /// turning counter-clockwise (`forward`, through the faces' trailing edges) or clockwise
    /// (through their leading edges): the edge's other end and the face beside it.
    fn fan_end(&self, v: u32, g: u32, forward: bool) -> (u32, u32) {
        let p = self.p;
        let (faces, edges) = (p.vertex_faces(v as usize), p.vertex_edges(v as usize));
        let (nf, ne) = (faces.len(), edges.len());
        let mut k = faces.iter().position(|&x| x == g).unwrap_or(0);
        for _ in 0..ne {
            // Face k lies between edges k (leading) and k + 1 (trailing).
            let j = if forward { (k + 1) % ne } else { k };
            let e = edges[j] as usize;
            if super::sqrt3::is_crease(p, e) || nf == 0 {
                return (other_end(p, e as u32, v), faces[k]);
            }
            k = if forward { j % nf } else { (k + nf - 1) % nf };
        }
        (v, g)
    }
    fn next(&self, h: HalfEdge) -> HalfEdge {
        if !h.outside {
            return Self::inside(h.f as usize, h.b, self.corner(h.f as usize, h.b, 1));
        }
        // The inner half-edge b -> a leads at b; the fan of b turns from it to the next cut.
        let (c, g) = self.fan_end(h.b, h.f, true);
        HalfEdge {
            f: g,
            a: h.b,
            b: c,
            outside: true,
        }
    }
    fn prev(&self, h: HalfEdge) -> HalfEdge {
        if !h.outside {
            return Self::inside(h.f as usize, self.corner(h.f as usize, h.a, 2), h.a);
        }
        // The inner half-edge b -> a trails at a; the fan of a turns back to the next cut.
        let (w, g) = self.fan_end(h.a, h.f, false);
        HalfEdge {
            f: g,
            a: w,
            b: h.a,
            outside: true,
        }
    }
}

/// The interpolating sqrt(3) scheme of Labsik and Greiner (2000) on the sqrt(3) split (the
/// numbering of [`super::sqrt3`]), with boundaries and crease edges of sharpness at least 1
/// (the split's [`is_crease`](super::sqrt3::is_crease)) refined by the paper's boundary
/// rules, as OpenMesh's `InterpolatingSqrt3LGT` applies them: old vertices kept; in a
/// step that keeps the creases each face gets a point, by
/// [`InterpolatingSqrt3::BOUNDARY_FACE_ALONE`], [`InterpolatingSqrt3::BOUNDARY_FACE_EAR`] or
/// [`InterpolatingSqrt3::BOUNDARY_FACE_EDGE`] (the apex's corner stencil when it is an
/// extraordinary interior vertex) for faces with three, two or one crease edges; in a
/// trisecting step a crease edge gets its two points by the ternary four-point rule
/// [`InterpolatingSqrt3::BOUNDARY_EDGE`] on its crease chain (a phantom point
/// [`InterpolatingSqrt3::END_EXTRAPOLATION`] beyond a chain's end), and its faces no point;
/// every other face by [`interior_face`].
pub(crate) fn interpolating_sqrt3(p: &Level, trisect: bool) -> WeightTable {
    interpolating_sqrt3_rows(p, trisect, true)
}

/// [`interpolating_sqrt3`], through [`interior_face_closed`] on a closed, untagged level
/// when `fast` (the unit tests compare both paths).
fn interpolating_sqrt3_rows(p: &Level, trisect: bool, fast: bool) -> WeightTable {
    use super::sqrt3::is_crease;
    let mut t = WeightTable {
        offsets: vec![0],
        ..WeightTable::default()
    };
    for v in 0..p.num_vertices() {
        t.push(&[(v as u32, 1.0)]); // not a weight: kept
    }
    let walk = Walk { p };
    let (mut terms, mut ring_w) = (Vec::new(), Vec::new());
    if let Some(twin) = closed_twins(p).filter(|_| fast) {
        t.reserve(p.num_faces(), 9 * p.num_faces()); // not a weight: the regular row's size
        for f in 0..p.num_faces() {
            terms.clear();
            interior_face_closed(p, &walk, &twin, f, &mut terms, &mut ring_w);
            t.push(&terms);
        }
        return t;
    }
    let [e0, e1, e2, e3] = InterpolatingSqrt3::BOUNDARY_EDGE;
    let [x0, x1] = InterpolatingSqrt3::END_EXTRAPOLATION;
    // The point beyond u on the crease chain of edge (u, w), times `f`.
    let beyond = |u: u32, w: u32, f: f64, terms: &mut Vec<(u32, f64)>| match crease_beyond(p, u, w)
    {
        Some(x) => terms.push((x, f)),
        None => terms.extend_from_slice(&[(u, x0 * f), (w, x1 * f)]),
    };
    for f in 0..p.num_faces() {
        let fe = p.face_edges(f);
        let cuts = fe.iter().filter(|&&e| is_crease(p, e as usize)).count();
        terms.clear();
        if cuts == 0 {
            interior_face(p, &walk, f, &mut terms, &mut ring_w);
            t.push(&terms);
            continue;
        }
        let vs = p.face_vertices(f);
        if trisect {
            // One crease edge (the split refuses more); its first face owns its two points.
            let Some(k) = fe.iter().position(|&e| is_crease(p, e as usize)) else {
                continue;
            };
            if edge_corners(p, fe[k] as usize).0 != f {
                continue;
            }
            let (u, w) = (vs[k], vs[(k + 1) % 3]);
            for (a, b) in [(u, w), (w, u)] {
                terms.clear();
                beyond(a, b, e0, &mut terms);
                terms.extend_from_slice(&[(a, e1), (b, e2)]);
                beyond(b, a, e3, &mut terms);
                t.push(&terms);
            }
            continue;
        }
        match cuts {
            3 => {
                let w = InterpolatingSqrt3::BOUNDARY_FACE_ALONE;
                terms.extend(vs.iter().zip(w).map(|(&v, w)| (v, w)));
            }
            2 => {
                // The tip: the corner between the two crease edges.
                let k = (0..3)
                    .find(|&k| {
                        is_crease(p, fe[k] as usize) && is_crease(p, fe[(k + 1) % 3] as usize)
                    })
                    .unwrap_or(0);
                let (a, b, c) = (vs[k], vs[(k + 1) % 3], vs[(k + 2) % 3]);
                let inner = walk.opposite(Walk::inside(f, c, a));
                let d = walk.next(inner).b;
                let [wt, wo, wd] = InterpolatingSqrt3::BOUNDARY_FACE_EAR;
                terms.extend_from_slice(&[(b, wt), (c, wo), (a, wo), (d, wd)]);
            }
            _ => {
                let k = (0..3).find(|&k| is_crease(p, fe[k] as usize)).unwrap_or(0);
                let (a, b, c) = (vs[k], vs[(k + 1) % 3], vs[(k + 2) % 3]);
                if ordinary(p, c) {
                    let far = |x: u32, y: u32| walk.next(walk.opposite(Walk::inside(f, x, y))).b;
                    let [wc, wab, wde] = InterpolatingSqrt3::BOUNDARY_FACE_EDGE;
                    terms.extend_from_slice(&[
                        (c, wc),
                        (b, wab),
                        (a, wab),
                        (far(b, c), wde),
                        (far(c, a), wde),
                    ]);
                } else {
                    corner_terms(p, f, c, 1.0, &mut terms, &mut ring_w); // not a weight: one corner
                }
            }
        }
        t.push(&terms);
    }
    t
}

/// Whether corner `v` takes no stencil of its own in the face points of its faces: valence 6
/// or on a boundary or crease (a boundary vertex or two crease edges), as OpenMesh counts
/// a boundary vertex regular.
fn ordinary(p: &Level, v: u32) -> bool {
    let edges = p.vertex_edges(v as usize);
    // not a weight: the regular valence, and two crease edges
    edges.len() == 6
        || p.is_vertex_boundary(v as usize)
        || edges
            .iter()
            .filter(|&&e| super::sqrt3::is_crease(p, e as usize))
            .count()
            >= 2
}

/// The extraordinary corner stencil of corner `v` of face `f`
/// ([`InterpolatingSqrt3::corner_weights`]), times `share`: its ring runs counter-clockwise
/// from the face's corner before `v`, so the face lies between its last and first neighbour.
fn corner_terms(
    p: &Level,
    f: usize,
    v: u32,
    share: f64,
    terms: &mut Vec<(u32, f64)>,
    ring_w: &mut Vec<f64>,
) {
    let k = p
        .vertex_faces(v as usize)
        .iter()
        .position(|&g| g as usize == f)
        .unwrap_or(0);
    let edges = p.vertex_edges(v as usize);
    let n = edges.len();
    let centre = InterpolatingSqrt3::corner_weights(n, ring_w);
    terms.push((v, share * centre));
    terms.extend(
        (0..n)
            .map(|j| other_end(p, edges[(k + 1 + j) % n], v))
            .zip(ring_w.iter())
            .map(|(x, &w)| (x, share * w)),
    );
}

/// The point of face `f` with no crease edge: [`InterpolatingSqrt3::REGULAR`] when all three
/// corners are [`ordinary`] (each corner `v` with the vertex across the edge from the corner
/// before it and the next two vertices turning on around `v`, along the boundary or crease
/// where the fan of `v` ends there, as OpenMesh's half-edge walk goes), else the mean of
/// [`InterpolatingSqrt3::corner_weights`] over the other corners.
fn interior_face(
    p: &Level,
    walk: &Walk<'_>,
    f: usize,
    terms: &mut Vec<(u32, f64)>,
    ring_w: &mut Vec<f64>,
) {
    let corners = p.face_vertices(f);
    let irregular = corners.iter().filter(|&&v| !ordinary(p, v)).count();
    if irregular == 0 {
        let [wc, wa, wb] = InterpolatingSqrt3::REGULAR;
        for i in 0..3 {
            let (u, v) = (corners[(i + 2) % 3], corners[i]);
            terms.push((v, wc));
            let mut h = walk.opposite(Walk::inside(f, u, v));
            terms.push((walk.next(h).b, wa));
            for _ in 0..2 {
                h = walk.opposite(walk.prev(h));
                terms.push((walk.next(h).b, wb));
            }
        }
        return;
    }
    // not a weight: the mean over the irregular corners
    let share = 1.0 / irregular as f64;
    for &v in corners {
        if !ordinary(p, v) {
            corner_terms(p, f, v, share, terms, ring_w);
        }
    }
}

/// [`interior_face`] on a closed, untagged level (`twin` from [`closed_twins`]), term for
/// term: with three regular corners the same walk read from the corners (the half-edge
/// `u -> v` is corner `3 f + i - 1`, its opposite `twin` of it, the turn to the previous
/// half-edge a corner step), else [`interior_face`] itself.
fn interior_face_closed(
    p: &Level,
    walk: &Walk<'_>,
    twin: &[u32],
    f: usize,
    terms: &mut Vec<(u32, f64)>,
    ring_w: &mut Vec<f64>,
) {
    let fv = &p.face_verts;
    let first = 3 * f; // not a weight: the first corner of a triangle
    // not a weight: the regular valence (a closed level has no boundary or crease)
    let regular = |v: u32| range(&p.vert_edge_offsets, v as usize).len() == 6;
    if !fv[first..first + 3].iter().all(|&v| regular(v)) {
        interior_face(p, walk, f, terms, ring_w);
        return;
    }
    let [wc, wa, wb] = InterpolatingSqrt3::REGULAR;
    for c in first..first + 3 {
        terms.push((fv[c], wc));
        let mut h = twin[tri_prev(c)] as usize;
        terms.push((fv[tri_prev(h)], wa));
        for _ in 0..2 {
            h = twin[tri_prev(h)] as usize;
            terms.push((fv[tri_prev(h)], wb));
        }
    }
}

/// Doo and Sabin's corner points (a child vertex per parent corner); with tags, the child
/// vertices of [`super::dual::Plan`] ([`dual_creased`]).
pub(crate) fn doo_sabin(p: &Level) -> WeightTable {
    if super::dual::has_tags(p) {
        return dual_creased(
            p,
            krpa_scheme::SchemeKind::DooSabin,
            &mut ImprovedMidEdge::new(p, MidEdgeWeights::Basic),
        );
    }
    let mut t = WeightTable {
        offsets: vec![0],
        ..WeightTable::default()
    };
    let mut weights = Vec::new();
    let mut terms: Vec<(u32, f64)> = Vec::new();
    t.aux.base = p.num_vertices() as u32;
    // Auxiliary values are numbered after the parent vertices: big faces take the harmonic
    // path only while their indices fit.
    let mut aux_room = (u32::MAX - t.aux.base) as usize;
    for f in 0..p.num_faces() {
        let vs = p.face_vertices(f);
        let n = vs.len();
        if n > HARMONIC_FROM && aux_room >= 3 {
            aux_room -= 3;
            harmonic_corners(vs, &mut t);
            continue;
        }
        DooSabin::corner_weights(n, &mut weights);
        for j in 0..n {
            terms.clear();
            terms.extend((0..n).map(|i| (vs[(j + i) % n], weights[i])));
            t.push(&terms);
        }
    }
    t
}

/// Faces above this size get their corner points from [`DooSabin::corner_harmonics`]
/// (linear in the face size); smaller ones from the direct sums (exact quarters and
/// sixteenths on quads).
const HARMONIC_FROM: usize = 16; // not a weight: a face size

/// The Doo-Sabin corner rows of one face (vertices `vs`) in `O(n)`, through the harmonic
/// split of its weights ([`DooSabin::corner_harmonics`]): three auxiliary values, the sum
/// of the face's points and its first harmonics `C = sum cos theta_i p_i`,
/// `S = sum sin theta_i p_i`, and per corner `k` the row
/// `own p_k + mean sum + harmonic (cos theta_k C + sin theta_k S)`.
fn harmonic_corners(vs: &[u32], t: &mut WeightTable) {
    let n = vs.len();
    let [own, mean, harmonic] = DooSabin::corner_harmonics(n);
    let trig: Vec<(f64, f64)> = (0..n).map(|i| DooSabin::harmonic(n, i)).collect();
    let sum = t.aux.push(vs.iter().map(|&v| (v, 1.0))); // not a weight: a plain sum
    let c = t
        .aux
        .push(vs.iter().zip(&trig).map(|(&v, &(cos, _))| (v, cos)));
    let s = t
        .aux
        .push(vs.iter().zip(&trig).map(|(&v, &(_, sin))| (v, sin)));
    for (&v, &(cos, sin)) in vs.iter().zip(&trig) {
        t.push(&[
            (v, own),
            (sum, mean),
            (c, harmonic * cos),
            (s, harmonic * sin),
        ]);
    }
}

/// The mid-edge points (a child vertex per parent edge); with tags, the child vertices of
/// [`super::dual::Plan`] ([`dual_creased`]).
///
/// Under [`MidEdgeWeights::Improved`] the points of the edges of the faces
/// [`ImprovedMidEdge`] selects take [`MidEdge::improved_weights`].
pub(crate) fn mid_edge(p: &Level, weights: MidEdgeWeights) -> WeightTable {
    let mut improved = ImprovedMidEdge::new(p, weights);
    if super::dual::has_tags(p) {
        return dual_creased(p, krpa_scheme::SchemeKind::MidEdge, &mut improved);
    }
    let mut t = WeightTable {
        offsets: vec![0],
        ..WeightTable::default()
    };
    let [wa, wb] = MidEdge::EDGE;
    let mut terms = Vec::new();
    for e in 0..p.num_edges() {
        if improved.row(p, e, &mut terms) {
            t.push(&terms);
            continue;
        }
        let (f0, c0, _) = edge_corners(p, e);
        let (a, b) = (p.face_verts[c0], p.face_verts[next_corner(p, f0, c0)]);
        t.push(&[(a, wa), (b, wb)]);
    }
    t
}

/// The faces whose edge points take the improved mid-edge mask
/// ([`MidEdgeWeights::Improved`]): faces of `n != 4` sides, not holes, whose edges are all
/// interior, manifold and smooth (sharpness 0) and whose vertices are manifold and smooth,
/// so that the face's new vertices depend on its own vertices only and its mode analysis
/// holds. An edge takes the mask of such a face only when its other face is not one too
/// (two such faces touch only in the first steps, before quads separate them); otherwise it
/// keeps its midpoint. Masks are cached per face size.
pub(crate) struct ImprovedMidEdge {
    /// Per face: whether it takes the improved mask (empty under the basic weights).
    faces: Vec<bool>,
    /// The mask of each face size met so far ([`MidEdge::improved_weights`]).
    masks: std::collections::BTreeMap<usize, Vec<f64>>,
}

impl ImprovedMidEdge {
    pub(crate) fn new(p: &Level, weights: MidEdgeWeights) -> Self {
        let faces = match weights {
            MidEdgeWeights::Basic => Vec::new(),
            MidEdgeWeights::Improved => (0..p.num_faces())
                .map(|f| {
                    let smooth_vertex = |v: u32| {
                        let v = v as usize;
                        // not a weight: sharpness zero means smooth
                        p.vertex_sharpness(v) == 0.0 && !p.is_vertex_non_manifold(v)
                    };
                    let smooth_edge = |e: u32| {
                        let e = e as usize;
                        // not a weight: two faces, sharpness zero
                        p.edge_faces(e).len() == 2 && p.edge_sharpness(e) == 0.0
                    };
                    p.face_vertices(f).len() != 4 // not a weight: the regular face size
                        && !p.is_face_hole(f)
                        && p.face_vertices(f).iter().all(|&v| smooth_vertex(v))
                        && p.face_edges(f).iter().all(|&e| smooth_edge(e))
                })
                .collect(),
        };
        Self {
            faces,
            masks: std::collections::BTreeMap::new(),
        }
    }

    /// Writes the improved row of edge `e` to `terms` and returns `true`, or returns
    /// `false` when the edge keeps its midpoint.
    pub(crate) fn row(&mut self, p: &Level, e: usize, terms: &mut Vec<(u32, f64)>) -> bool {
        let Some((f, c)) = self.mask_face(p, e) else {
            return false;
        };
        let vs = p.face_vertices(f);
        let (n, j) = (vs.len(), c - p.face_offsets[f] as usize);
        let mask = self.masks.entry(n).or_insert_with(|| {
            let mut w = Vec::new();
            MidEdge::improved_weights(n, &mut w);
            w
        });
        terms.clear();
        terms.extend(mask.iter().enumerate().map(|(k, &w)| (vs[(j + k) % n], w)));
        true
    }

    /// The face whose improved mask gives edge `e`'s point, with the corner of `e` in it;
    /// `None` when the point is the midpoint.
    pub(crate) fn mask_face(&self, p: &Level, e: usize) -> Option<(usize, usize)> {
        if self.faces.is_empty() {
            return None;
        }
        match edge_corners(p, e) {
            (f0, c0, Some((f1, c1))) if self.faces[f0] != self.faces[f1] => {
                Some(if self.faces[f0] { (f0, c0) } else { (f1, c1) })
            }
            _ => None,
        }
    }
}

/// The weights of a dual step from a level with tags, child vertex by child vertex of
/// [`super::dual::Plan`]: a crease point by Chaikin's rule
/// ([`CurveRule::QuadraticBSpline`]: `3/4` of its near end, `1/4` of its far end), a corner
/// vertex kept, a mid-edge point [`MidEdge::EDGE`], a Doo-Sabin corner point
/// [`DooSabin::corner_weights`] (faces above [`HARMONIC_FROM`] corners through their
/// harmonic sums, shared by the face's rows). A semi-sharp feature (sharpness `s` in
/// `(0, 1)`, OpenSubdiv's blend [`semi_sharp_blend`]) pulls a Doo-Sabin corner point beside
/// it towards its sharp position: an interior edge at the corner towards the edge's
/// Chaikin point near the corner, an interior vertex towards the vertex, each by `s / m`
/// for the corner's `m` such features. (A mid-edge point is the mean of its edge's two
/// Chaikin points, so a semi-sharp edge moves no mid-edge point.)
fn dual_creased(
    p: &Level,
    scheme: krpa_scheme::SchemeKind,
    improved: &mut ImprovedMidEdge,
) -> WeightTable {
    use super::dual::{Plan, Point, is_interior};
    let plan = Plan::new(p, scheme);
    let mut t = WeightTable {
        offsets: vec![0],
        ..WeightTable::default()
    };
    t.aux.base = p.num_vertices() as u32;
    let mut aux_room = (u32::MAX - t.aux.base) as usize;
    // Per face: its first auxiliary value (the harmonic sums), made when first needed.
    let mut face_aux = vec![u32::MAX; p.num_faces()];
    let chaikin = CurveRule::QuadraticBSpline.masks()[0].weights;
    let (mut weights, mut terms, mut targets) = (Vec::new(), Vec::<(u32, f64)>::new(), Vec::new());
    for x in &plan.points {
        terms.clear();
        match *x {
            Point::Near { near, far } => {
                terms.extend_from_slice(&[(near, chaikin[0]), (far, chaikin[1])]);
            }
            Point::Vertex(v) => terms.push((v, 1.0)), // not a weight: a corner is kept
            Point::Middle(e) if improved.row(p, e as usize, &mut terms) => {}
            Point::Middle(e) => {
                let [wa, wb] = MidEdge::EDGE;
                let (f0, c0, _) = edge_corners(p, e as usize);
                let (a, b) = (p.face_verts[c0], p.face_verts[next_corner(p, f0, c0)]);
                terms.extend_from_slice(&[(a, wa), (b, wb)]);
            }
            Point::Corner { face, local } => {
                let f = face as usize;
                let vs = p.face_vertices(f);
                let (n, j) = (vs.len(), local as usize);
                if n > HARMONIC_FROM && (face_aux[f] != u32::MAX || aux_room >= 3) {
                    if face_aux[f] == u32::MAX {
                        aux_room -= 3;
                        let trig: Vec<(f64, f64)> =
                            (0..n).map(|i| DooSabin::harmonic(n, i)).collect();
                        // not a weight: a plain sum
                        face_aux[f] = t.aux.push(vs.iter().map(|&v| (v, 1.0)));
                        t.aux
                            .push(vs.iter().zip(&trig).map(|(&v, &(cos, _))| (v, cos)));
                        t.aux
                            .push(vs.iter().zip(&trig).map(|(&v, &(_, sin))| (v, sin)));
                    }
                    let [own, mean, harmonic] = DooSabin::corner_harmonics(n);
                    let (cos, sin) = DooSabin::harmonic(n, j);
                    let a = face_aux[f];
                    terms.extend_from_slice(&[
                        (vs[j], own),
                        (a, mean),
                        (a + 1, harmonic * cos),
                        (a + 2, harmonic * sin),
                    ]);
                } else {
                    DooSabin::corner_weights(n, &mut weights);
                    terms.extend((0..n).map(|i| (vs[(j + i) % n], weights[i])));
                }
                // Semi-sharp features at the corner.
                let v = vs[j];
                let (ei, eo) = {
                    let fe = p.face_edges(f);
                    (fe[(j + n - 1) % n], fe[j])
                };
                targets.clear();
                for e in [ei, eo] {
                    let s = p.edge_sharpness[e as usize];
                    if s > 0.0 && range(&p.edge_face_offsets, e as usize).len() == 2 {
                        let w = other_end(p, e, v);
                        targets.push((semi_sharp_blend(s), [(v, chaikin[0]), (w, chaikin[1])]));
                    }
                }
                let sv = p.vert_sharpness[v as usize];
                if sv > 0.0 && is_interior(p, v as usize) {
                    // not a weight: the vertex itself, as a two-term row
                    targets.push((semi_sharp_blend(sv), [(v, 1.0), (v, 0.0)]));
                }
                if !targets.is_empty() {
                    // not a weight: the mean over the corner's semi-sharp features
                    let share = 1.0 / targets.len() as f64;
                    let total: f64 = targets.iter().map(|&(b, _)| b * share).sum();
                    for term in terms.iter_mut() {
                        term.1 *= 1.0 - total; // not a weight: the blend's complement
                    }
                    for &(b, row) in &targets {
                        terms.extend(row.iter().map(|&(q, w)| (q, w * b * share)));
                    }
                }
            }
        }
        t.push(&terms);
    }
    if t.aux.offsets.is_empty() {
        t.aux.base = 0;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::TopologyDescriptor;
    use krpa_scheme::SchemeKind;
    use krpa_testkit::shapes;
    use proptest::prelude::*;

    /// `soup`'s triangles with the vertices renumbered by the swaps `vperm` and each face's
    /// corners rotated by `rot` (indices taken modulo).
    fn relabelled(soup: &krpa_testkit::MeshSoup, vperm: &[usize], rot: &[usize]) -> Vec<u32> {
        let nv = soup.num_vertices();
        let mut vmap: Vec<u32> = (0..nv as u32).collect();
        for (i, &k) in vperm.iter().enumerate() {
            vmap.swap(i % nv, k % nv);
        }
        let mut fv = Vec::with_capacity(soup.face_indices.len());
        for (i, t) in soup.face_indices.chunks_exact(3).enumerate() {
            let r = rot.get(i).copied().unwrap_or(0) % 3;
            fv.extend((0..3).map(|j| vmap[t[(j + r) % 3] as usize]));
        }
        fv
    }

    /// Refines `levels` steps of `scheme` and checks at each parent level that the fast
    /// rows of a closed level equal the generic rows exactly; returns how many parents took
    /// the fast path.
    fn check(scheme: SchemeKind, nv: usize, fv: &[u32], levels: usize) -> usize {
        let sizes = vec![3u32; fv.len() / 3];
        let d = TopologyDescriptor::new(nv, &sizes, fv);
        let mut r = crate::Refiner::new(scheme, Options::default(), &d).unwrap();
        r.refine_uniform(levels).unwrap();
        let crease = Crease::new(Options::default());
        let mut fast = 0;
        for l in 0..levels {
            let (p, step) = (r.level(l), r.refinement(l));
            fast += usize::from(closed_twins(p).is_some());
            let (a, b) = match scheme {
                SchemeKind::Butterfly => (
                    butterfly_rows(p, step, &crease, true),
                    butterfly_rows(p, step, &crease, false),
                ),
                _ => (
                    interpolating_sqrt3_rows(p, step.trisects(), true),
                    interpolating_sqrt3_rows(p, step.trisects(), false),
                ),
            };
            assert_eq!(a, b, "{scheme:?} level {l}");
        }
        fast
    }

    /// The shapes: valences 3, 4 and 5 at level 0 (the generic fallback of extraordinary
    /// ends and corners), mixed with 6 from level 1, and the all-regular torus.
    #[test]
    fn closed_rows_equal_the_generic_rows_on_the_shapes() {
        for scheme in [SchemeKind::Butterfly, SchemeKind::InterpolatingSqrt3] {
            for s in [
                shapes::tetrahedron(),
                shapes::octahedron(),
                shapes::icosahedron(),
                shapes::tri_torus(5, 4),
            ] {
                assert_eq!(check(scheme, s.num_vertices(), &s.face_indices, 3), 3);
            }
        }
    }

    /// An open level or a creased one takes the generic path.
    #[test]
    fn open_and_creased_levels_have_no_twins() {
        let grid = shapes::tri_grid(2, 2);
        let d = TopologyDescriptor::new(grid.num_vertices(), &grid.face_sizes, &grid.face_indices);
        let r = crate::Refiner::new(SchemeKind::Butterfly, Options::default(), &d).unwrap();
        assert!(closed_twins(r.level(0)).is_none());
        let t = shapes::tetrahedron();
        let d = TopologyDescriptor::new(4, &t.face_sizes, &t.face_indices)
            .with_creases(&[[0, 1]], &[0.5]);
        let r = crate::Refiner::new(SchemeKind::Butterfly, Options::default(), &d).unwrap();
        assert!(closed_twins(r.level(0)).is_none());
        let d = TopologyDescriptor::new(4, &t.face_sizes, &t.face_indices);
        let r = crate::Refiner::new(SchemeKind::Butterfly, Options::default(), &d).unwrap();
        assert!(closed_twins(r.level(0)).is_some());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn closed_rows_equal_the_generic_rows_relabelled(
            shape in 0usize..4,
            interp in any::<bool>(),
            vperm in proptest::collection::vec(0usize..1000, 0..40),
            rot in proptest::collection::vec(0usize..3, 0..60),
        ) {
            let s = match shape {
                0 => shapes::tetrahedron(),
                1 => shapes::octahedron(),
                2 => shapes::icosahedron(),
                _ => shapes::tri_torus(4, 3),
            };
            let scheme = if interp { SchemeKind::InterpolatingSqrt3 } else { SchemeKind::Butterfly };
            let fv = relabelled(&s, &vperm, &rot);
            prop_assert_eq!(check(scheme, s.num_vertices(), &fv, 2), 2);
        }
    }
}
