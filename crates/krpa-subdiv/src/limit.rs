//! Limit positions and tangents at the vertices of a level.

use crate::split::sqrt3::is_crease;
use crate::split::weights::behind;
use crate::{Level, Primvar, PrimvarRefiner, SubdivError};
use krpa_scheme::{
    Bilinear, Butterfly, CatmullClark, CurveRule, DooSabin, Kobbelt, Loop, Mask, MidEdge, Options,
    Scheme, SchemeKind, Sqrt3, VertexNeighborhood,
};

/// The limit masks of one vertex as (source vertex, weight) lists, in OpenSubdiv's order of
/// accumulation (faces, edges, the vertex).
pub(crate) struct LimitTerms {
    pub pos: Vec<(u32, f64)>,
    pub tan1: Vec<(u32, f64)>,
    pub tan2: Vec<(u32, f64)>,
}

/// Why a vertex or face has no limit rule: which part (`"position"` or `"tangents"`) and
/// the reason, for [`SubdivError::NoLimitRule`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct NoRule {
    pub what: &'static str,
    pub reason: &'static str,
}

/// Calls `f` for every limit site of `level` (its vertices, or with `faces` its faces, for
/// the dual schemes: [`SchemeKind::limit_at_faces`]) with the site's limit terms, or why it
/// has none.
pub(crate) fn for_each_limit(
    refiner: &crate::Refiner,
    level: usize,
    faces: bool,
    tangents: bool,
    mut f: impl FnMut(usize, Result<&LimitTerms, NoRule>),
) {
    let options = &refiner.options();
    let l = refiner.level(level);
    let all = 0..l.num_vertices();
    match refiner.scheme() {
        SchemeKind::Bilinear => {
            limit_terms::<Bilinear>(options, l, all, tangents, |v, t| f(v, Ok(t)));
        }
        SchemeKind::CatmullClark => {
            limit_terms::<CatmullClark>(options, l, all, tangents, |v, t| f(v, Ok(t)));
        }
        SchemeKind::Loop => limit_terms::<Loop>(options, l, all, tangents, |v, t| f(v, Ok(t))),
        // The step from an odd level trisects the boundary (`Refinement::trisects`).
        SchemeKind::Sqrt3 => sqrt3_terms(l, level % 2 == 1, tangents, f), // not a weight: parity
        SchemeKind::DooSabin | SchemeKind::MidEdge if faces => {
            let improved = refiner.scheme() == SchemeKind::MidEdge
                && options.mid_edge_weights == krpa_scheme::MidEdgeWeights::Improved;
            if improved {
                improved_mid_edge_terms(l, level, tangents, f);
            } else {
                face_terms(refiner.scheme(), l, tangents, f);
            }
        }
        SchemeKind::MidEdge
            if options.mid_edge_weights == krpa_scheme::MidEdgeWeights::Improved =>
        {
            // A vertex's vertex face one level down is not yet a circulant block under the
            // improved weights (its edges may take a neighbour's mask), so its limit would
            // need two steps pulled back: not built; face limits are.
            for v in 0..l.num_vertices() {
                f(
                    v,
                    Err(NoRule {
                        what: "position",
                        reason: "vertex limits of the mid-edge scheme under its improved \
                                 weights are not built (its face limits are)",
                    }),
                );
            }
        }
        SchemeKind::DooSabin | SchemeKind::MidEdge => {
            dual_vertex_terms(refiner.scheme(), l, tangents, f)
        }
        SchemeKind::Butterfly | SchemeKind::Kobbelt | SchemeKind::InterpolatingSqrt3 => {
            interpolating_terms(refiner.scheme(), l, tangents, f)
        }
    }
}

/// The other ends of `v`'s edges, in the order of its edges (counter-clockwise around an
/// interior vertex).
fn ring_of(l: &Level, v: usize, out: &mut Vec<u32>) {
    out.clear();
    out.extend(l.vertex_edges(v).iter().map(|&e| {
        let [a, b] = l.edge_vertices(e as usize);
        if a as usize == v { b } else { a }
    }));
}

fn clear(t: &mut LimitTerms) {
    t.pos.clear();
    t.tan1.clear();
    t.tan2.clear();
}

/// Masks on the ring `ring` (`mask.edge`) and the vertex `v` (`mask.vertex[0]`) as terms.
fn ring_terms(v: usize, ring: &[u32], m: &Mask, out: &mut Vec<(u32, f64)>) {
    out.extend(ring.iter().copied().zip(m.edge.iter().copied()));
    out.push((v as u32, m.vertex.first().copied().unwrap_or(0.0)));
}

const NON_MANIFOLD: NoRule = NoRule {
    what: "position",
    reason: "a non-manifold vertex has no limit rule in this scheme",
};

/// Kobbelt's sqrt(3): an interior vertex by [`Sqrt3::limit_mask`] and
/// [`Sqrt3::tangent_masks`] (when the next step refines its faces by the interior rule,
/// i.e. unless it trisects the boundary or a crease of one of them), a boundary or crease
/// vertex (two crease edges: boundary edges or edges of sharpness at least 1, refined as
/// the boundary by the split) by the limit of the ternary cubic B-spline on its two
/// crease neighbours (no tangents: the cross-crease derivative has no rule here), a corner
/// (vertex sharpness above 0, or three or more crease edges) by itself, as OpenSubdiv's
/// limit masks treat any sharpness above 0 as infinitely sharp. A vertex on an edge of
/// sharpness in (0, 1) (flipped as a smooth edge, its rule still blending) has no rule.
fn sqrt3_terms(
    l: &Level,
    trisect_next: bool,
    tangents: bool,
    mut f: impl FnMut(usize, Result<&LimitTerms, NoRule>),
) {
    let mut t = LimitTerms {
        pos: Vec::new(),
        tan1: Vec::new(),
        tan2: Vec::new(),
    };
    let (mut pm, mut t1, mut t2) = (Mask::new(), Mask::new(), Mask::new());
    let mut ring = Vec::new();
    let curve = CurveRule::TernaryCubicBSpline.limit_mask();
    // The trisecting step, built when the first vertex needs it.
    let mut step: Option<Option<crate::limit_step::Sqrt3Step>> = None;
    let mut masks = [Mask::new(), Mask::new(), Mask::new()];
    let mut child = Vec::new();
    for v in 0..l.num_vertices() {
        clear(&mut t);
        if l.vertex_edges(v).is_empty() {
            t.pos.push((v as u32, 1.0)); // not a weight: an unused vertex is its own limit
            f(v, Ok(&t));
            continue;
        }
        if l.is_vertex_non_manifold(v) {
            f(v, Err(NON_MANIFOLD));
            continue;
        }
        let semi = l.vertex_edges(v).iter().any(|&e| {
            let s = l.edge_sharpness[e as usize];
            s > 0.0 && !is_crease(l, e as usize) // not a weight: a sharpness threshold
        });
        if semi {
            f(
                v,
                Err(NoRule {
                    what: "position",
                    reason: "a sqrt(3) vertex on a semi-sharp edge of sharpness below 1",
                }),
            );
            continue;
        }
        let creases = l
            .vertex_edges(v)
            .iter()
            .filter(|&&e| is_crease(l, e as usize))
            .count();
        if l.vert_sharpness[v] > 0.0 || creases > 2 {
            // not a weight: a sharp corner is its own limit
            t.pos.push((v as u32, 1.0));
            if tangents {
                f(
                    v,
                    Err(NoRule {
                        what: "tangents",
                        reason: "a sqrt(3) corner has no tangent rule",
                    }),
                );
            } else {
                f(v, Ok(&t));
            }
            continue;
        }
        if creases == 1 {
            f(
                v,
                Err(NoRule {
                    what: "position",
                    reason: "the end of a sqrt(3) crease (a dart) has no limit rule",
                }),
            );
            continue;
        }
        if creases == 2 {
            let ends: Vec<u32> = l
                .vertex_edges(v)
                .iter()
                .filter(|&&e| is_crease(l, e as usize))
                .map(|&e| {
                    let [a, b] = l.edge_vertices(e as usize);
                    if a as usize == v { b } else { a }
                })
                .collect();
            if ends.len() != 2 || curve.weights.len() != 3 {
                f(v, Err(NON_MANIFOLD));
                continue;
            }
            if tangents {
                f(
                    v,
                    Err(NoRule {
                        what: "tangents",
                        reason: "the cross-crease tangent of a sqrt(3) boundary or crease vertex has no rule",
                    }),
                );
                continue;
            }
            let w = curve.weights;
            t.pos
                .extend_from_slice(&[(ends[0], w[0]), (v as u32, w[1]), (ends[1], w[2])]);
            f(v, Ok(&t));
            continue;
        }
        let near_boundary = trisect_next
            && l.vertex_faces(v).iter().any(|&g| {
                l.face_edges(g as usize)
                    .iter()
                    .any(|&e| is_crease(l, e as usize))
            });
        if near_boundary {
            // Kobbelt's mask of the child, pulled back through the trisecting step.
            if step.is_none() {
                step = Some(crate::limit_step::Sqrt3Step::new(l));
            }
            let r = match step.as_ref().and_then(|s| s.as_ref()) {
                Some(s) => s.terms(v, tangents, &mut ring, &mut masks, &mut child, &mut t),
                None => Err(NoRule {
                    what: "position",
                    reason: "an interior vertex of a face with two crease edges before a trisecting step",
                }),
            };
            match r {
                Ok(()) => f(v, Ok(&t)),
                Err(e) => f(v, Err(e)),
            }
            continue;
        }
        ring_of(l, v, &mut ring);
        Sqrt3::limit_mask(ring.len(), &mut pm);
        ring_terms(v, &ring, &pm, &mut t.pos);
        if tangents {
            Sqrt3::tangent_masks(ring.len(), &mut t1, &mut t2);
            ring_terms(v, &ring, &t1, &mut t.tan1);
            ring_terms(v, &ring, &t2, &mut t.tan2);
        }
        f(v, Ok(&t));
    }
}

/// The dual schemes at the vertices of a level: the limit of each vertex's face one level
/// down (the face of its children), pulled back through the step
/// ([`crate::limit_step::DualStep`]); interior vertices whose faces keep the smooth rule.
fn dual_vertex_terms(
    scheme: SchemeKind,
    l: &Level,
    tangents: bool,
    mut f: impl FnMut(usize, Result<&LimitTerms, NoRule>),
) {
    let mut t = LimitTerms {
        pos: Vec::new(),
        tan1: Vec::new(),
        tan2: Vec::new(),
    };
    let step = crate::limit_step::DualStep::new(l, scheme);
    let mut scratch = crate::limit_step::DualScratch::default();
    for v in 0..l.num_vertices() {
        clear(&mut t);
        if l.vertex_edges(v).is_empty() {
            t.pos.push((v as u32, 1.0)); // not a weight: an unused vertex is its own limit
            f(v, Ok(&t));
            continue;
        }
        match step.terms(l, v, tangents, &mut scratch, &mut t) {
            Ok(()) => f(v, Ok(&t)),
            Err(e) => f(v, Err(e)),
        }
    }
}

/// The dual schemes: each face's limit point, [`DooSabin::face_limit_weights`] /
/// [`MidEdge::face_limit_weights`] (the centroid) and the first harmonic of its corners;
/// no rule at a face beside a tag (`split::dual::face_is_smooth`).
fn face_terms(
    scheme: SchemeKind,
    l: &Level,
    tangents: bool,
    mut f: impl FnMut(usize, Result<&LimitTerms, NoRule>),
) {
    let mut t = LimitTerms {
        pos: Vec::new(),
        tan1: Vec::new(),
        tan2: Vec::new(),
    };
    let (mut w, mut c, mut s) = (Vec::new(), Vec::new(), Vec::new());
    let tagged = crate::split::dual::has_tags(l);
    for face in 0..l.num_faces() {
        if tagged && !crate::split::dual::face_is_smooth(l, scheme, face) {
            f(
                face,
                Err(NoRule {
                    what: "position",
                    reason: "a dual-scheme face at a crease, semi-sharp edge or sharp vertex \
                             (its child is not made from its own corners alone)",
                }),
            );
            continue;
        }
        clear(&mut t);
        let fv = l.face_vertices(face);
        let n = fv.len();
        if scheme == SchemeKind::DooSabin {
            DooSabin::face_limit_weights(n, &mut w);
        } else {
            MidEdge::face_limit_weights(n, &mut w);
        }
        t.pos.extend(fv.iter().copied().zip(w.iter().copied()));
        if tangents {
            if scheme == SchemeKind::DooSabin {
                DooSabin::face_tangent_weights(n, &mut c, &mut s);
            } else {
                MidEdge::face_tangent_weights(n, &mut c, &mut s);
            }
            t.tan1.extend(fv.iter().copied().zip(c.iter().copied()));
            t.tan2.extend(fv.iter().copied().zip(s.iter().copied()));
        }
        f(face, Ok(&t));
    }
}

/// The mid-edge scheme under [`krpa_scheme::MidEdgeWeights::Improved`]: each face's limit
/// point from level 1 on (`level >= 1`; at level 0 no face has a rule).
///
/// The improved mask ([`ImprovedMidEdge`](crate::split::weights::ImprovedMidEdge)) makes
/// a face's new corners a circulant of its own corners only when every edge point of the
/// face takes the face's own mask, or every one is a midpoint. From level 2 on that holds
/// for every face: every interior vertex has had valence 4 since level 1, so the faces of
/// level 2 that take the mask are separated by quads. At level 1 a face may still be
/// mixed (an improved hexagon beside improved and plain triangles) or beside an improved
/// face. So the limit of a face of level `L >= 1` is taken one step down: the centroid of
/// its child, which is such a circulant block from level `L + 1 >= 2` on, i.e. the mean of
/// the face's edges' new points; its tangents are the first harmonic of those points
/// (the child's corners in order). A base face's child is not yet a circulant block (a
/// base vertex of valence other than 4 gives an improved face beside it at level 1).
fn improved_mid_edge_terms(
    l: &Level,
    level: usize,
    tangents: bool,
    mut f: impl FnMut(usize, Result<&LimitTerms, NoRule>),
) {
    if level == 0 {
        for face in 0..l.num_faces() {
            f(
                face,
                Err(NoRule {
                    what: "position",
                    reason: "under the improved mid-edge weights a face has a limit rule \
                             from level 1 on (refine at least one level)",
                }),
            );
        }
        return;
    }
    let tagged = crate::split::dual::has_tags(l);
    let mut improved =
        crate::split::weights::ImprovedMidEdge::new(l, krpa_scheme::MidEdgeWeights::Improved);
    let mut t = LimitTerms {
        pos: Vec::new(),
        tan1: Vec::new(),
        tan2: Vec::new(),
    };
    let (mut w, mut c, mut s, mut row) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let [wa, wb] = MidEdge::EDGE;
    for face in 0..l.num_faces() {
        if tagged && !crate::split::dual::face_is_smooth(l, SchemeKind::MidEdge, face) {
            f(
                face,
                Err(NoRule {
                    what: "position",
                    reason: "a dual-scheme face at a crease, semi-sharp edge or sharp vertex \
                             (its child is not made from its own corners alone)",
                }),
            );
            continue;
        }
        clear(&mut t);
        let fv = l.face_vertices(face);
        let n = fv.len();
        MidEdge::face_limit_weights(n, &mut w);
        if tangents {
            MidEdge::face_tangent_weights(n, &mut c, &mut s);
        }
        // The child's corner j is the new point of edge j (from corner j to j + 1).
        for (j, &e) in l.face_edges(face).iter().enumerate() {
            if !improved.row(l, e as usize, &mut row) {
                row.clear();
                row.extend_from_slice(&[(fv[j], wa), (fv[(j + 1) % n], wb)]);
            }
            t.pos.extend(row.iter().map(|&(v, x)| (v, x * w[j])));
            if tangents {
                t.tan1.extend(row.iter().map(|&(v, x)| (v, x * c[j])));
                t.tan2.extend(row.iter().map(|&(v, x)| (v, x * s[j])));
            }
        }
        f(face, Ok(&t));
    }
}

/// The interpolating schemes: every vertex is on the limit surface (each step keeps the
/// old vertices), so its limit is its own value. Tangents: the modified butterfly's at an
/// interior extraordinary vertex with regular or boundary neighbours
/// ([`Butterfly::tangent_masks`]), Kobbelt's at a regular interior vertex (the four-point
/// derivative [`Kobbelt::TANGENT`] along both grid lines, their far points the scheme's
/// own: neighbours, virtual points or extrapolations).
fn interpolating_terms(
    scheme: SchemeKind,
    l: &Level,
    tangents: bool,
    mut f: impl FnMut(usize, Result<&LimitTerms, NoRule>),
) {
    let mut t = LimitTerms {
        pos: Vec::new(),
        tan1: Vec::new(),
        tan2: Vec::new(),
    };
    let (mut t1, mut t2) = (Mask::new(), Mask::new());
    let (mut ring, mut ring2, mut c) = (Vec::new(), Vec::new(), Vec::new());
    for v in 0..l.num_vertices() {
        clear(&mut t);
        t.pos.push((v as u32, 1.0)); // not a weight: interpolated
        if !tangents || l.vertex_edges(v).is_empty() {
            f(v, Ok(&t));
            continue;
        }
        let interior = !l.is_vertex_boundary(v) && !l.is_vertex_non_manifold(v);
        ring_of(l, v, &mut ring);
        let n = ring.len();
        let no = |reason| {
            Err(NoRule {
                what: "tangents",
                reason,
            })
        };
        let r: Result<(), NoRule> = match scheme {
            SchemeKind::Butterfly if !interior => {
                no("a butterfly boundary vertex has no tangent rule yet")
            }
            SchemeKind::Butterfly if n == 6 => {
                no("a regular butterfly vertex has no tangent rule yet")
            } // not a weight: a valence
            SchemeKind::Butterfly => {
                let regular_ring = ring.iter().all(|&x| {
                    l.is_vertex_boundary(x as usize) || l.vertex_edges(x as usize).len() == 6 // not a weight: a valence
                });
                if regular_ring {
                    Butterfly::tangent_masks(n, &mut t1, &mut t2);
                    ring_terms(v, &ring, &t1, &mut t.tan1);
                    ring_terms(v, &ring, &t2, &mut t.tan2);
                    Ok(())
                } else {
                    no("an extraordinary butterfly vertex next to another has no tangent rule yet")
                }
            }
            SchemeKind::Kobbelt if !interior || n != 4 => {
                no("only regular interior Kobbelt vertices have a tangent rule yet")
            }
            SchemeKind::Kobbelt => {
                let w = Kobbelt::TANGENT;
                for (out, (back, ahead)) in [(&mut t.tan1, (2, 0)), (&mut t.tan2, (3, 1))] {
                    let (b, a) = (ring[back], ring[ahead]);
                    behind(l, b, v as u32, w[0], &mut ring2, &mut c, out);
                    out.extend_from_slice(&[(b, w[1]), (v as u32, w[2]), (a, w[3])]);
                    behind(l, a, v as u32, w[4], &mut ring2, &mut c, out);
                }
                Ok(())
            }
            _ => no("interpolating sqrt(3) has no tangent rule yet"),
        };
        match r {
            Ok(()) => f(v, Ok(&t)),
            Err(e) => f(v, Err(e)),
        }
    }
}

fn limit_terms<S: Scheme>(
    options: &Options,
    level: &Level,
    vertices: core::ops::Range<usize>,
    tangents: bool,
    mut f: impl FnMut(usize, &LimitTerms),
) {
    let (mut pm, mut t1, mut t2) = (Mask::new(), Mask::new(), Mask::new());
    let mut es = Vec::new();
    let mut eidx: Vec<u32> = Vec::new();
    let mut fidx: Vec<u32> = Vec::new();
    let mut terms = LimitTerms {
        pos: Vec::new(),
        tan1: Vec::new(),
        tan2: Vec::new(),
    };
    for v in vertices {
        terms.pos.clear();
        terms.tan1.clear();
        terms.tan2.clear();
        let edges = level.vertex_edges(v);
        if edges.is_empty() {
            terms.pos.push((v as u32, 1.0));
            f(v, &terms);
            continue;
        }
        es.clear();
        es.extend(edges.iter().map(|&e| level.edge_sharpness(e as usize)));
        let faces = level.vertex_faces(v);
        let vn = VertexNeighborhood::new(faces.len(), level.vertex_sharpness(v), &es, &es);
        let rule = level.vertex_rule(v);
        S::limit_mask_with(options, &vn, &mut pm, rule);
        if tangents {
            S::tangent_masks(&vn, &mut t1, &mut t2, rule);
        }
        eidx.clear();
        eidx.extend(edges.iter().map(|&e| {
            let [a, b] = level.edge_vertices(e as usize);
            if a as usize == v { b } else { a }
        }));
        fidx.clear();
        for (&face, &corner) in faces.iter().zip(level.vertex_face_corners(v)) {
            let fv = level.face_vertices(face as usize);
            fidx.push(fv[(corner as usize + 2) % fv.len()]);
        }
        let emit = |m: &Mask, out: &mut Vec<(u32, f64)>| {
            for (i, &w) in m.face.iter().enumerate() {
                if let Some(&x) = fidx.get(i) {
                    out.push((x, w));
                }
            }
            for (i, &w) in m.edge.iter().enumerate() {
                if let Some(&x) = eidx.get(i) {
                    out.push((x, w));
                }
            }
            out.push((v as u32, m.vertex.first().copied().unwrap_or(0.0)));
        };
        emit(&pm, &mut terms.pos);
        if tangents {
            emit(&t1, &mut terms.tan1);
            emit(&t2, &mut terms.tan2);
        }
        f(v, &terms);
    }
}

/// The limit position and the two limit tangents of vertex `v` of `level` alone, with the
/// masks and arithmetic of [`PrimvarRefiner::limit`] (bit for bit its values at `v`), for
/// the limit evaluator, which needs one vertex of a local mesh. `None` for the schemes
/// other than Catmull-Clark and Loop, or `v` or `src` out of range.
pub(crate) fn limit_of_vertex<P: Primvar>(
    refiner: &crate::Refiner,
    level: usize,
    v: usize,
    src: &[P],
) -> Option<[P; 3]> {
    if level >= refiner.num_levels() {
        return None;
    }
    let l = refiner.level(level);
    let first = src.get(v)?.clone();
    if v >= l.num_vertices() || src.len() != l.num_vertices() {
        return None;
    }
    let options = refiner.options();
    let mut out = None;
    let mut emit = |_: usize, t: &LimitTerms| {
        let mut r = [first.clone(), first.clone(), first.clone()];
        apply(&mut r[0], src, &t.pos);
        apply(&mut r[1], src, &t.tan1);
        apply(&mut r[2], src, &t.tan2);
        out = Some(r);
    };
    match refiner.scheme() {
        SchemeKind::CatmullClark => {
            limit_terms::<CatmullClark>(&options, l, v..v + 1, true, &mut emit)
        }
        SchemeKind::Loop => limit_terms::<Loop>(&options, l, v..v + 1, true, &mut emit),
        _ => return None,
    }
    out
}

fn apply<P: Primvar>(dst: &mut P, src: &[P], terms: &[(u32, f64)]) {
    dst.clear();
    for &(i, w) in terms {
        dst.add_weighted(&src[i as usize], w);
    }
}

/// `(index, NoRule)` to the typed error.
pub(crate) fn no_rule_error(
    scheme: SchemeKind,
    level: usize,
    faces: bool,
    index: usize,
    e: NoRule,
) -> SubdivError {
    SubdivError::NoLimitRule {
        scheme: scheme.name(),
        what: e.what,
        site: if faces { "face" } else { "vertex" },
        index,
        level,
        reason: e.reason,
    }
}

/// [`SubdivError::LimitSites`] for face limits (`faces`) of a scheme without them (the
/// primal schemes); every scheme has vertex limits.
pub(crate) fn check_sites(scheme: SchemeKind, faces: bool) -> Result<(), SubdivError> {
    match (scheme.limit_at_faces(), faces) {
        (false, true) => Err(SubdivError::LimitSites {
            scheme: scheme.name(),
            sites: "vertices",
            api: "limit",
        }),
        _ => Ok(()),
    }
}

impl PrimvarRefiner<'_> {
    /// Limit positions, and optionally the two limit tangents, of the vertices of `level`
    /// (`Far::PrimvarRefiner::Limit`): limit masks of each vertex's rule applied to the
    /// level's values `src`. Face weights of Catmull-Clark masks apply to the vertex opposite
    /// in each face (the level should be all quads, i.e. level 1 or more, for the exact
    /// limit); a vertex without edges keeps its value and gets zero tangents.
    ///
    /// Where each scheme has a rule (elsewhere [`SubdivError::NoLimitRule`] names the
    /// vertex; [`limit_where_defined`](Self::limit_where_defined) skips it instead):
    /// * Catmull-Clark, Loop, bilinear: everywhere, krpa-scheme's limit and tangent masks
    ///   (OpenSubdiv's).
    /// * sqrt(3) (Kobbelt 2000): an interior vertex by [`Sqrt3::limit_mask`] and the first
    ///   harmonic of its ring ([`Sqrt3::tangent_masks`]); when the next step trisects a
    ///   boundary or crease edge of one of its faces (steps from odd levels do), those masks
    ///   of its child one level down pulled back through that step (the dominant left
    ///   eigenvector of the two-step matrix; see `src/limit_step.rs`); a boundary vertex by
    ///   the ternary cubic B-spline's limit `(1, 4, 1) / 6` on its boundary neighbours
    ///   (positions only).
    /// * butterfly, Kobbelt, interpolating sqrt(3): every position is the point itself
    ///   (the schemes keep old vertices); tangents at butterfly interior extraordinary
    ///   vertices whose neighbours are regular or on the boundary
    ///   ([`Butterfly::tangent_masks`]) and at regular interior Kobbelt vertices (the
    ///   four-point derivative [`Kobbelt::TANGENT`] along both grid lines).
    /// * Doo-Sabin, mid-edge (dual schemes: a vertex has no child vertex): at each interior
    ///   vertex the limit point of its *vertex face* one level down, the face its children
    ///   make (Doo-Sabin: its corner points; mid-edge: its edge midpoints), i.e. that face's
    ///   [`face_limit`](Self::face_limit) (the centroid of its corners, tangents their first
    ///   harmonic) pulled back through the step. No rule at boundary vertices (they make no
    ///   face) nor beside a crease, semi-sharp edge or sharp vertex. The faces' own limit
    ///   points: [`face_limit`](Self::face_limit).
    ///
    /// Tangents are unnormalised; the normal is `tan1 x tan2` (for the harmonic masks the
    /// pair spans the tangent plane without a fixed scale).
    ///
    /// # Errors
    /// [`SubdivError::NoSuchLevel`], or [`SubdivError::BufferLength`] when a buffer does
    /// not have one value per vertex of `level`, [`SubdivError::NonFinite`] naming the first
    /// value of `src` that is NaN or infinite, [`SubdivError::NoLimitRule`].
    ///
    /// ```
    /// use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
    /// use krpa_scheme::{Options, SchemeKind};
    /// // Doo-Sabin on a tetrahedron: vertex 0's limit is the centroid of its three corner
    /// // points, each of which weighs it alpha_0 = 2/3 (a triangle's own corner).
    /// let t = TopologyDescriptor::new(4, &[3; 4], &[0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2]);
    /// let r = Refiner::new(SchemeKind::DooSabin, Options::default(), &t).unwrap();
    /// let p = [[1.0f64], [0.0], [0.0], [0.0]];
    /// let mut l = vec![[0.0]; 4];
    /// PrimvarRefiner::new(&r).limit(0, &p, &mut l, None).unwrap();
    /// assert!((l[0][0] - 2.0 / 3.0).abs() < 1e-15);
    /// ```
    ///
    /// ```
    /// use glam::DVec3;
    /// use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
    /// use krpa_scheme::{Options, SchemeKind};
    /// // A 3x3 grid of quads: the centre vertex 5 of the regular patch (vertices 0..16).
    /// let mut fv = Vec::new();
    /// for j in 0..3u32 { for i in 0..3u32 { let a = 4 * j + i; fv.extend([a, a + 1, a + 5, a + 4]); } }
    /// let p: Vec<DVec3> = (0..16).map(|k| DVec3::new((k % 4) as f64, (k / 4) as f64, ((k * 7) % 5) as f64)).collect();
    /// let r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(16, &[4; 9], &fv)).unwrap();
    /// let mut pos = vec![DVec3::ZERO; 16];
    /// PrimvarRefiner::new(&r).limit(0, &p, &mut pos, None).unwrap();
    /// // The bicubic B-spline at a knot: (1/36) [1 4 1] x [1 4 1] over the 3x3 neighbours.
    /// let w = [1.0, 4.0, 1.0];
    /// let mut b = DVec3::ZERO;
    /// for dj in 0..3 { for di in 0..3 { b += p[4 * dj + di] * (w[di] * w[dj] / 36.0); } }
    /// assert!((pos[5] - b).length() < 1e-14);
    ///
    /// // sqrt(3) on a tetrahedron: valence 3, beta = 5/8, limit = 3/8 p + 5/24 (sum of the others).
    /// let t = TopologyDescriptor::new(4, &[3; 4], &[0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2]);
    /// let r = Refiner::new(SchemeKind::Sqrt3, Options::default(), &t).unwrap();
    /// let q = [[1.0f64], [0.0], [0.0], [0.0]];
    /// let mut l = vec![[0.0]; 4];
    /// PrimvarRefiner::new(&r).limit(0, &q, &mut l, None).unwrap();
    /// assert!((l[0][0] - 3.0 / 8.0).abs() < 1e-15 && (l[1][0] - 5.0 / 24.0).abs() < 1e-15);
    /// ```
    pub fn limit<P: Primvar>(
        &self,
        level: usize,
        src: &[P],
        pos: &mut [P],
        tangents: Option<(&mut [P], &mut [P])>,
    ) -> Result<(), SubdivError> {
        check_sites(self.refiner().scheme(), false)?;
        self.limit_sites(level, src, pos, tangents, false, true)
            .map(|_| ())
    }

    /// The limit points of the faces of `level` for the dual schemes (Doo-Sabin, mid-edge),
    /// and optionally two tangents there: a face's child face (the face of the same index
    /// one level down, made of its corner points or edge midpoints) shrinks, level after
    /// level, to a point of the limit surface; that point is the centroid of the face's
    /// corners ([`DooSabin::face_limit_weights`], [`MidEdge::face_limit_weights`]: the
    /// dominant left eigenvector of the face's circulant one-step matrix), so a face and
    /// its child face have the same limit point. Tangents: the first harmonic of the
    /// corners (the subdominant left eigenvectors of that matrix). `pos` and the tangent
    /// buffers hold one value per face.
    ///
    /// # Errors
    /// [`SubdivError::LimitSites`] for the primal schemes (use [`limit`](Self::limit)),
    /// [`SubdivError::NoSuchLevel`], [`SubdivError::BufferLength`] (one value per vertex
    /// of `level` in `src`, per face in the others), [`SubdivError::NonFinite`].
    ///
    /// ```
    /// use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
    /// use krpa_scheme::{Options, SchemeKind};
    /// let quad = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let mut r = Refiner::new(SchemeKind::DooSabin, Options::default(), &quad).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// let p = [[0.0f64, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
    /// let mut l0 = vec![[0.0; 2]; 1];
    /// PrimvarRefiner::new(&r).face_limit(0, &p, &mut l0, None).unwrap();
    /// assert_eq!(l0[0], [1.0, 1.0]);
    /// // The child face 0 at level 1 has the same limit point.
    /// let p1 = PrimvarRefiner::new(&r).interpolate(1, &p).unwrap();
    /// let mut l1 = vec![[0.0; 2]; 1];
    /// PrimvarRefiner::new(&r).face_limit(1, &p1, &mut l1, None).unwrap();
    /// assert!((l1[0][0] - 1.0).abs() < 1e-15 && (l1[0][1] - 1.0).abs() < 1e-15);
    /// ```
    pub fn face_limit<P: Primvar>(
        &self,
        level: usize,
        src: &[P],
        pos: &mut [P],
        tangents: Option<(&mut [P], &mut [P])>,
    ) -> Result<(), SubdivError> {
        check_sites(self.refiner().scheme(), true)?;
        self.limit_sites(level, src, pos, tangents, true, true)
            .map(|_| ())
    }

    /// As [`limit`](Self::limit) (one value per vertex, every scheme), but the vertices
    /// without a rule are skipped (their outputs are left as they are) instead of failing:
    /// returns per vertex whether it has one. Useful for the dual schemes' boundaries, sqrt(3)
    /// darts and tangents of the interpolating schemes.
    ///
    /// # Errors
    /// As [`limit`](Self::limit), but no [`SubdivError::NoLimitRule`].
    ///
    /// ```
    /// use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
    /// use krpa_scheme::{Options, SchemeKind};
    /// // One triangle: three boundary vertices, no tangent rule on a sqrt(3) boundary.
    /// let r = Refiner::new(SchemeKind::Sqrt3, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// let p = [[0.0f64], [3.0], [6.0]];
    /// let (mut l, mut a, mut b) = (vec![[0.0]; 3], vec![[0.0]; 3], vec![[0.0]; 3]);
    /// let pr = PrimvarRefiner::new(&r);
    /// assert_eq!(pr.limit_where_defined(0, &p, &mut l, Some((&mut a, &mut b))).unwrap(), vec![false; 3]);
    /// assert_eq!(pr.limit_where_defined(0, &p, &mut l, None).unwrap(), vec![true; 3]);
    /// assert_eq!(l[0][0], 1.5); // (1, 4, 1) / 6 of (6, 0, 3)
    /// ```
    pub fn limit_where_defined<P: Primvar>(
        &self,
        level: usize,
        src: &[P],
        pos: &mut [P],
        tangents: Option<(&mut [P], &mut [P])>,
    ) -> Result<Vec<bool>, SubdivError> {
        self.limit_sites(level, src, pos, tangents, false, false)
    }

    /// As [`face_limit`](Self::face_limit), but the faces without a rule are skipped (their
    /// outputs are left as they are) instead of failing: returns per face whether it has
    /// one.
    ///
    /// # Errors
    /// As [`face_limit`](Self::face_limit), but no [`SubdivError::NoLimitRule`].
    ///
    /// ```
    /// use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
    /// use krpa_scheme::{Options, SchemeKind};
    /// let quad = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let r = Refiner::new(SchemeKind::MidEdge, Options::default(), &quad).unwrap();
    /// let p = [[0.0f64], [4.0], [4.0], [0.0]];
    /// let mut l = vec![[0.0]; 1];
    /// assert_eq!(PrimvarRefiner::new(&r).face_limit_where_defined(0, &p, &mut l, None).unwrap(), vec![true]);
    /// assert_eq!(l[0][0], 2.0);
    /// ```
    pub fn face_limit_where_defined<P: Primvar>(
        &self,
        level: usize,
        src: &[P],
        pos: &mut [P],
        tangents: Option<(&mut [P], &mut [P])>,
    ) -> Result<Vec<bool>, SubdivError> {
        check_sites(self.refiner().scheme(), true)?;
        self.limit_sites(level, src, pos, tangents, true, false)
    }

    fn limit_sites<P: Primvar>(
        &self,
        level: usize,
        src: &[P],
        pos: &mut [P],
        tangents: Option<(&mut [P], &mut [P])>,
        faces: bool,
        strict: bool,
    ) -> Result<Vec<bool>, SubdivError> {
        let r = self.refiner();
        if level >= r.num_levels() {
            return Err(SubdivError::NoSuchLevel {
                level,
                levels: r.num_levels(),
            });
        }
        let l = r.level(level);
        let n = l.num_vertices();
        let sites = if faces { l.num_faces() } else { n };
        for (what, len, want) in [
            ("limit source", src.len(), n),
            ("limit positions", pos.len(), sites),
        ] {
            if len != want {
                return Err(SubdivError::BufferLength {
                    what,
                    expected: want,
                    found: len,
                });
            }
        }
        crate::primvar::check_finite(level, src)?;
        let mut tangents = tangents;
        if let Some((a, b)) = &tangents {
            for (what, len) in [("first tangents", a.len()), ("second tangents", b.len())] {
                if len != sites {
                    return Err(SubdivError::BufferLength {
                        what,
                        expected: sites,
                        found: len,
                    });
                }
            }
        }
        let want = tangents.is_some();
        let mut defined = vec![false; sites];
        let mut first_error = None;
        for_each_limit(r, level, faces, want, |v, t| match t {
            Ok(t) => {
                defined[v] = true;
                apply(&mut pos[v], src, &t.pos);
                if let Some((a, b)) = tangents.as_mut() {
                    apply(&mut a[v], src, &t.tan1);
                    apply(&mut b[v], src, &t.tan2);
                }
            }
            Err(e) => {
                if first_error.is_none() {
                    first_error = Some((v, e));
                }
            }
        });
        if strict && let Some((v, e)) = first_error {
            return Err(no_rule_error(r.scheme(), level, faces, v, e));
        }
        Ok(defined)
    }

    /// Limit positions and unit limit normals of the vertices of `level`: the positions of
    /// [`limit`](Self::limit) and, per vertex, the normalised cross product `tan1 x tan2`
    /// of its two limit tangents (OpenSubdiv's convention: outward on a mesh whose faces are
    /// counter-clockwise seen from outside). A vertex whose tangents are parallel or zero
    /// (one without edges, or a degenerate neighbourhood) gets the zero vector.
    ///
    /// # Errors
    /// As [`limit`](Self::limit); `normals` must hold one value per vertex of `level`.
    ///
    /// ```
    /// use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
    /// use krpa_scheme::{Options, SchemeKind};
    /// // A 3x3 grid of quads in the plane z = 0, counter-clockwise seen from +z.
    /// let mut fv = Vec::new();
    /// for j in 0..3u32 { for i in 0..3u32 { let a = 4 * j + i; fv.extend([a, a + 1, a + 5, a + 4]); } }
    /// let p: Vec<[f64; 3]> = (0..16).map(|k| [(k % 4) as f64, (k / 4) as f64, 0.0]).collect();
    /// let r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(16, &[4; 9], &fv)).unwrap();
    /// let (mut pos, mut n) = (vec![[0.0; 3]; 16], vec![[0.0; 3]; 16]);
    /// PrimvarRefiner::new(&r).limit_normals(0, &p, &mut pos, &mut n).unwrap();
    /// for v in 0..16 { assert!((n[v][2] - 1.0).abs() < 1e-12, "{v}: {:?}", n[v]); }
    /// ```
    pub fn limit_normals(
        &self,
        level: usize,
        src: &[[f64; 3]],
        pos: &mut [[f64; 3]],
        normals: &mut [[f64; 3]],
    ) -> Result<(), SubdivError> {
        let n = src.len();
        if normals.len() != n {
            return Err(SubdivError::BufferLength {
                what: "limit normals",
                expected: n,
                found: normals.len(),
            });
        }
        let (mut t1, mut t2) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
        self.limit(level, src, pos, Some((&mut t1, &mut t2)))?;
        for ((out, a), b) in normals.iter_mut().zip(&t1).zip(&t2) {
            let c = [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ];
            let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            *out = if len > 0.0 && len.is_finite() {
                c.map(|x| x / len)
            } else {
                [0.0; 3]
            };
        }
        Ok(())
    }
}
