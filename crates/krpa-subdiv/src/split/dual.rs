//! The dual splits: Doo and Sabin's (1978) and Peters and Reif's mid-edge split (1997).
//!
//! Doo-Sabin: a child vertex per parent face corner (at the corner's index); child faces
//! for every face (its corners' vertices, in order), every interior edge (the quad of the
//! four corners at its ends, in the faces on either side) and every interior vertex (its
//! corners, counter-clockwise). Mid-edge: a child vertex per parent edge (at the edge's
//! index); child faces for every face (its edges' vertices) and every interior vertex (its
//! edges' vertices, counter-clockwise). Boundary edges and vertices make no faces.
//! Parent faces (for per-face data): a face's child face takes the face, an edge's quad the
//! edge's first face (lowest face, then local index), a vertex's face the vertex's
//! lowest-numbered face (a sector's face the sector's).
//!
//! Creases (Chaikin's quadratic B-spline rule, the dual schemes' curve rule; Nasri 1987
//! treats Doo-Sabin's boundaries and creases as corner-cutting curves, see
//! [`krpa_scheme::CurveRule::QuadraticBSpline`]): an interior edge of sharpness at least 1
//! ([`is_crease_edge`]) gives its two Chaikin points, `3/4 a + 1/4 b` near `a` and
//! `1/4 a + 3/4 b` near `b`, which both faces beside it share. Doo-Sabin merges the two
//! corners beside the edge at each end into that end's point (a corner with a crease edge
//! on both sides becomes two child vertices, the crease points of its two edges, in the
//! face's order), so the edge's quad degenerates and is dropped and the two faces' children
//! meet along the edge; the mid-edge split gives the edge two child vertices instead of its
//! midpoint. Around an interior vertex with two crease edges the vertex's face is cut along
//! the crease into one face per sector (the faces between two crease edges); a sector face
//! with fewer than three vertices is dropped (its edges are those of the edge quads or the
//! face children beside it). A corner vertex ([`is_corner_vertex`]: an interior vertex of
//! sharpness at least 1 or with three or more crease edges) gets a child vertex at its own
//! position, which ends every crease chain through it: Doo-Sabin puts every corner at the
//! vertex without a crease edge at its sides there too, and closes each sector by it (a
//! corner vertex with two crease edges and sectors of at most two faces pins the side
//! without a crease edge of a two-face sector's corners there instead, so that its point
//! has three faces or more);
//! the mid-edge split fans each sector around it with triangles. A dart (one crease edge,
//! no vertex sharpness) keeps its ring face. So a crease chain refines to krpa-curve's
//! Chaikin points of the chain, with its corners kept as ends. The child crease edges are
//! decayed by one unit (OpenSubdiv's uniform rule), the piece at a vertex on the chain by
//! the mean of its two edges; the corner's point keeps the corner's decayed sharpness.
//! Boundary edges and vertices make no faces whatever their tags (CGAL's boundary).
//! Holes are refined as OpenSubdiv refines them (every point as if the hole were there) and a
//! child face is a hole when any parent face it overlaps is one ([`child_hole`]: a face's
//! child its face, an edge's quad the edge's two faces, a vertex's face or sector face the
//! faces of its ring or sector). Every dual point depends on one parent face (Doo-Sabin's
//! corner points), edge (mid-edge points, Chaikin points) or vertex (a corner's point) alone,
//! so on untagged meshes the faces a hole leaves are exactly those of the mesh without the
//! hole face, refined with the boundary rule above: a hole is a boundary
//! (`tests/holes_own.rs`).
//! Child vertices when a step has crease edges or corners: the parent's corners (Doo-Sabin)
//! or edges (mid-edge) in order, each giving its child vertex or vertices when first met,
//! then the corner points in vertex order; without them the numbering above.

use super::sqrt3::decayed;
use super::sqrt3::{edge_corners, next_corner};
use super::{
    ChildFaces, ChildTags, StepInput, TopologySplit, child_faces, child_from_tagged_faces,
    child_hole, set_holes,
};
use crate::level::{Level, range};
use crate::{LevelEstimate, Refinement, SubdivError};
use krpa_scheme::{Rule, SchemeKind};

/// The Doo-Sabin split (see the module documentation).
pub(crate) struct DualSplit;

/// The mid-edge split (see the module documentation).
pub(crate) struct MidEdgeSplit;

impl TopologySplit for DualSplit {
    /// A vertex per corner; at most a face per face, edge and vertex, `C + 2 E` edges and
    /// `2 C + 4 E` corners (exact on closed meshes).
    fn child_counts(&self, parent: &LevelEstimate) -> LevelEstimate {
        let (v, e, f, c) = (parent.vertices, parent.edges, parent.faces, parent.corners);
        let four_e = e.saturating_mul(4);
        LevelEstimate::of(
            c,
            c.saturating_add(e.saturating_mul(2)),
            f.saturating_add(e).saturating_add(v),
            c.saturating_mul(2).saturating_add(four_e),
        )
    }
    fn reduced_faces(&self, _: &Level, _: &Refinement) -> Option<(usize, Vec<u32>)> {
        None
    }
    fn child_level(
        &self,
        input: &StepInput<'_>,
        _: Option<(Vec<u32>, Vec<Rule>)>,
    ) -> Result<Level, SubdivError> {
        creased_or_plain(self, input, SchemeKind::DooSabin)
    }
    /// Only for a step without crease edges or corners (their child tags are not in the
    /// faces: such a step builds the whole child level at once).
    fn faces_only(&self, input: &StepInput<'_>) -> Result<Option<ChildFaces>, SubdivError> {
        let p = input.parent;
        if reshapes(p) {
            return Ok(None);
        }
        let mut sizes: Vec<u32> = (0..p.num_faces())
            .map(|f| range(&p.face_offsets, f).len() as u32)
            .collect();
        let mut fv: Vec<u32> = (0..p.num_face_vertices() as u32).collect();
        let mut holes = Holes::new(p);
        for e in 0..p.num_edges() {
            if let (f0, h, Some((f1, t))) = edge_corners(p, e) {
                let (nh, nt) = (next_corner(p, f0, h), next_corner(p, f1, t));
                fv.extend_from_slice(&[h as u32, nt as u32, t as u32, nh as u32]);
                sizes.push(4); // not a weight: a quad
                holes.push(p, [f0, f1]);
            }
        }
        for v in interior_vertices(p) {
            low_valence(input, v)?;
            let n = ring(p, v, |c| c as u32, &mut fv);
            sizes.push(n as u32);
            holes.push_vertex(p, v);
        }
        Ok(Some(ChildFaces {
            num_vertices: p.num_face_vertices(),
            sizes,
            verts: fv,
            holes: holes.0,
        }))
    }
    /// A face's child takes the face; an edge's quad the edge's first face, a vertex's
    /// face the vertex's lowest-numbered face.
    fn parent_faces(&self, p: &Level, _: &Refinement, out: &mut [u32]) {
        if reshapes(p) {
            return creased_parent_faces(p, SchemeKind::DooSabin, out);
        }
        let faces = (0..p.num_faces() as u32)
            .chain(
                (0..p.num_edges())
                    .map(|e| edge_corners(p, e))
                    .filter(|(_, _, other)| other.is_some())
                    .map(|(f0, _, _)| f0 as u32),
            )
            .chain(lowest_faces(p));
        for (o, f) in out.iter_mut().zip(faces) {
            *o = f;
        }
    }
}

impl TopologySplit for MidEdgeSplit {
    /// A vertex per edge, a corner-edge per corner; at most a face per face and vertex and
    /// `2 C` corners (exact on closed meshes).
    fn child_counts(&self, parent: &LevelEstimate) -> LevelEstimate {
        let (v, e, f, c) = (parent.vertices, parent.edges, parent.faces, parent.corners);
        LevelEstimate::of(e, c, f.saturating_add(v), c.saturating_mul(2))
    }
    fn reduced_faces(&self, _: &Level, _: &Refinement) -> Option<(usize, Vec<u32>)> {
        None
    }
    fn child_level(
        &self,
        input: &StepInput<'_>,
        _: Option<(Vec<u32>, Vec<Rule>)>,
    ) -> Result<Level, SubdivError> {
        creased_or_plain(self, input, SchemeKind::MidEdge)
    }
    /// Only for a step without crease edges or corners (as for Doo-Sabin).
    fn faces_only(&self, input: &StepInput<'_>) -> Result<Option<ChildFaces>, SubdivError> {
        let p = input.parent;
        if reshapes(p) {
            return Ok(None);
        }
        let mut sizes: Vec<u32> = (0..p.num_faces())
            .map(|f| range(&p.face_offsets, f).len() as u32)
            .collect();
        let mut fv: Vec<u32> = p.face_edges.clone();
        let mut holes = Holes::new(p);
        for v in interior_vertices(p) {
            low_valence(input, v)?;
            let n = ring(p, v, |c| p.face_edges[c], &mut fv);
            sizes.push(n as u32);
            holes.push_vertex(p, v);
        }
        Ok(Some(ChildFaces {
            num_vertices: p.num_edges(),
            sizes,
            verts: fv,
            holes: holes.0,
        }))
    }
    /// A face's child takes the face, a vertex's face the vertex's lowest-numbered face.
    fn parent_faces(&self, p: &Level, _: &Refinement, out: &mut [u32]) {
        if reshapes(p) {
            return creased_parent_faces(p, SchemeKind::MidEdge, out);
        }
        let faces = (0..p.num_faces() as u32).chain(lowest_faces(p));
        for (o, f) in out.iter_mut().zip(faces) {
            *o = f;
        }
    }
}

/// The hole flags of a dual step's child faces ([`child_hole`]: a face's child lies in
/// the face, an edge's quad overlaps the edge's two faces, a vertex's face (or a sector's)
/// the vertex's faces (the sector's)); empty, and left so, when the parent has no hole.
struct Holes(Vec<bool>);

impl Holes {
    /// The flags of the face children, when `p` has holes.
    fn new(p: &Level) -> Self {
        Holes(if p.face_holes.contains(&true) {
            p.face_holes.clone()
        } else {
            Vec::new()
        })
    }
    /// Adds a child face overlapping the parent faces `faces`.
    fn push(&mut self, p: &Level, faces: impl IntoIterator<Item = usize>) {
        if !self.0.is_empty() {
            self.0.push(child_hole(p, faces));
        }
    }
    /// Adds the face of interior vertex `v`.
    fn push_vertex(&mut self, p: &Level, v: usize) {
        if !self.0.is_empty() {
            let h = child_hole(p, p.vertex_faces(v).iter().map(|&f| f as usize));
            self.0.push(h);
        }
    }
}

/// The lowest-numbered face of every interior vertex, in vertex order: the parent face
/// of its child face.
fn lowest_faces(p: &Level) -> impl Iterator<Item = u32> + '_ {
    interior_vertices(p).map(|v| p.vertex_faces(v).iter().copied().min().unwrap_or(0))
}

/// [`SubdivError::LowValence`] for an interior vertex of fewer than three faces, whose
/// vertex face would be degenerate.
fn low_valence(input: &StepInput<'_>, v: usize) -> Result<(), SubdivError> {
    let valence = input.parent.vertex_faces(v).len();
    if valence < 3 {
        return Err(SubdivError::LowValence {
            scheme: input.scheme.name(),
            vertex: v as u32,
            valence,
        });
    }
    Ok(())
}

/// The vertices with faces none of whose edges is on the boundary.
pub(crate) fn interior_vertices(p: &Level) -> impl Iterator<Item = usize> + '_ {
    (0..p.num_vertices()).filter(|&v| {
        !p.vertex_faces(v).is_empty()
            && p.vertex_edges(v)
                .iter()
                .all(|&e| range(&p.edge_face_offsets, e as usize).len() == 2)
    })
}

/// Appends `of(c)` for the corners `c` at interior vertex `v`, counter-clockwise, and
/// returns how many.
fn ring(p: &Level, v: usize, of: impl Fn(usize) -> u32, out: &mut Vec<u32>) -> usize {
    let faces = p.vertex_faces(v);
    let locals = p.vertex_face_corners(v);
    for (&f, &j) in faces.iter().zip(locals) {
        out.push(of(p.face_offsets[f as usize] as usize + j as usize));
    }
    faces.len()
}

/// "No child vertex" in a [`Plan`].
const NONE: u32 = u32::MAX;

/// Whether edge `e` of `p` is refined as a crease by the dual splits: an interior edge (two
/// faces) of sharpness at least 1. The same predicate decides the topology and the weights.
#[inline]
pub(crate) fn is_crease_edge(p: &Level, e: usize) -> bool {
    range(&p.edge_face_offsets, e).len() == 2 && p.edge_sharpness[e] >= 1.0 // not a weight: a sharpness threshold
}

/// Whether `v` has faces and every edge of it has two faces (so its ring closes).
#[inline]
pub(crate) fn is_interior(p: &Level, v: usize) -> bool {
    !p.vertex_faces(v).is_empty()
        && p.vertex_edges(v)
            .iter()
            .all(|&e| range(&p.edge_face_offsets, e as usize).len() == 2)
}

/// The crease edges of `v` ([`is_crease_edge`]).
#[inline]
fn crease_count(p: &Level, v: usize) -> usize {
    p.vertex_edges(v)
        .iter()
        .filter(|&&e| is_crease_edge(p, e as usize))
        .count()
}

/// Whether `v` is a corner of the dual splits: an interior vertex of sharpness at least 1 or
/// with three or more crease edges.
#[inline]
pub(crate) fn is_corner_vertex(p: &Level, v: usize) -> bool {
    is_interior(p, v) && (p.vert_sharpness[v] >= 1.0 || crease_count(p, v) >= 3) // not a weight: sharpness and count thresholds
}

/// Whether a step from `p` changes the dual topology: a crease edge or a corner vertex.
pub(crate) fn reshapes(p: &Level) -> bool {
    (0..p.num_edges()).any(|e| is_crease_edge(p, e))
        || (0..p.num_vertices()).any(|v| p.vert_sharpness[v] >= 1.0 && is_interior(p, v)) // not a weight: a sharpness threshold
}

/// Whether `p` has any positive sharpness the dual rules read: on an interior edge or an
/// interior vertex (boundary edges and corners are sharpened by the boundary mode, which
/// these schemes do not read).
pub(crate) fn has_tags(p: &Level) -> bool {
    (0..p.num_edges())
        .any(|e| p.edge_sharpness[e] > 0.0 && range(&p.edge_face_offsets, e).len() == 2)
        || (0..p.num_vertices()).any(|v| p.vert_sharpness[v] > 0.0 && is_interior(p, v))
}

/// Whether the dual scheme's face limit rule holds at face `f` of `p`: its child face is
/// made by the smooth rule from its own corners at every later step. Doo-Sabin: no edge at
/// a corner of `f` with positive sharpness (two faces), no corner at a vertex of positive
/// sharpness or with three or more crease edges; mid-edge: no edge of `f` with positive
/// sharpness.
pub(crate) fn face_is_smooth(p: &Level, scheme: SchemeKind, f: usize) -> bool {
    let sharp = |e: u32| {
        p.edge_sharpness[e as usize] > 0.0 && range(&p.edge_face_offsets, e as usize).len() == 2
    };
    match scheme {
        SchemeKind::DooSabin => p.face_vertices(f).iter().all(|&v| {
            let v = v as usize;
            !(p.vertex_edges(v).iter().any(|&e| sharp(e))
                || (is_interior(p, v) && p.vert_sharpness[v] > 0.0))
        }),
        _ => !p.face_edges(f).iter().any(|&e| sharp(e)),
    }
}

/// What a child vertex of a creased dual step is (its weights follow from it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Point {
    /// Doo-Sabin's corner point of corner `local` of face `face`.
    Corner { face: u32, local: u32 },
    /// The Chaikin point of the crease edge `(near, far)` near `near`.
    Near { near: u32, far: u32 },
    /// A corner vertex kept at its position.
    Vertex(u32),
    /// The mid-edge point of an edge.
    Middle(u32),
}

/// The child vertices of a creased dual step and where each parent element sends its own
/// (see the module documentation).
pub(crate) struct Plan {
    /// The child vertices in order.
    pub(crate) points: Vec<Point>,
    /// Doo-Sabin: per parent corner, its child vertex on the side of the edge entering it
    /// and of the edge leaving it (equal unless both are crease edges).
    corner_in: Vec<u32>,
    corner_out: Vec<u32>,
    /// Per parent edge, its child vertex near its first and its second end (Doo-Sabin: only
    /// for crease edges; mid-edge: its midpoint twice unless it is a crease edge).
    near: Vec<[u32; 2]>,
    /// Per parent vertex, its corner point, or [`NONE`].
    vertex_point: Vec<u32>,
}

impl Plan {
    /// The child vertices of a creased step from `p` under `scheme` (Doo-Sabin or mid-edge).
    pub(crate) fn new(p: &Level, scheme: SchemeKind) -> Self {
        let (nv, ne, nc) = (p.num_vertices(), p.num_edges(), p.num_face_vertices());
        let corner: Vec<bool> = (0..nv).map(|v| is_corner_vertex(p, v)).collect();
        let mut plan = Plan {
            points: Vec::new(),
            corner_in: Vec::new(),
            corner_out: Vec::new(),
            near: vec![[NONE; 2]; ne],
            vertex_point: vec![NONE; nv],
        };
        if scheme == SchemeKind::DooSabin {
            let pinned = thin_sectors(p, &corner);
            plan.corner_in = vec![NONE; nc];
            plan.corner_out = vec![NONE; nc];
            for f in 0..p.num_faces() {
                let r = range(&p.face_offsets, f);
                for c in r.clone() {
                    let v = p.face_verts[c];
                    let prev = if c == r.start { r.end - 1 } else { c - 1 };
                    let (ei, eo) = (p.face_edges[prev] as usize, p.face_edges[c] as usize);
                    let (si, so) = (is_crease_edge(p, ei), is_crease_edge(p, eo));
                    let (a, b) = match (si, so) {
                        (false, false) if corner[v as usize] => (NONE, NONE),
                        (false, false) => {
                            let id = plan.push(Point::Corner {
                                face: f as u32,
                                local: (c - r.start) as u32,
                            });
                            (id, id)
                        }
                        // In a thin sector of a corner (`pinned`) the side without a crease
                        // edge is the vertex's own point (filled in below).
                        (true, false) if pinned[c] => (plan.near_point(p, ei, v), NONE),
                        (false, true) if pinned[c] => (NONE, plan.near_point(p, eo, v)),
                        (true, false) => {
                            let id = plan.near_point(p, ei, v);
                            (id, id)
                        }
                        (false, true) => {
                            let id = plan.near_point(p, eo, v);
                            (id, id)
                        }
                        (true, true) => (plan.near_point(p, ei, v), plan.near_point(p, eo, v)),
                    };
                    plan.corner_in[c] = a;
                    plan.corner_out[c] = b;
                }
            }
        } else {
            for e in 0..ne {
                if is_crease_edge(p, e) {
                    let [a, b] = p.edge_verts[e];
                    plan.near_point(p, e, a);
                    plan.near_point(p, e, b);
                } else {
                    let id = plan.push(Point::Middle(e as u32));
                    plan.near[e] = [id, id];
                }
            }
        }
        for v in 0..nv {
            if corner[v] {
                plan.vertex_point[v] = plan.push(Point::Vertex(v as u32));
            }
        }
        // Doo-Sabin: the corners (or pinned sides) without a crease edge at a corner vertex
        // are its point.
        for c in 0..plan.corner_in.len() {
            let x = plan.vertex_point[p.face_verts[c] as usize];
            for side in [&mut plan.corner_in[c], &mut plan.corner_out[c]] {
                if *side == NONE {
                    *side = x;
                }
            }
        }
        plan
    }

    fn push(&mut self, x: Point) -> u32 {
        self.points.push(x);
        (self.points.len() - 1) as u32
    }

    /// The child vertex of crease edge `e` near its end `v`, made when first asked for.
    fn near_point(&mut self, p: &Level, e: usize, v: u32) -> u32 {
        let [a, b] = p.edge_verts[e];
        let (k, far) = if a == v { (0, b) } else { (1, a) };
        if self.near[e][k] == NONE {
            self.near[e][k] = self.push(Point::Near { near: v, far });
        }
        self.near[e][k]
    }

    /// The child vertex of edge `e` near its end `v` (mid-edge: every edge; Doo-Sabin: crease
    /// edges).
    fn at(&self, p: &Level, e: usize, v: u32) -> u32 {
        self.near[e][usize::from(p.edge_verts[e][0] != v)]
    }
}

/// Doo-Sabin: the corners whose side without a crease edge goes to their corner vertex's
/// point while the other side is the crease point. A corner vertex with two crease edges
/// whose sectors both have at most two faces would have a point of valence 2 (one face
/// per sector); its first sector of two faces is pinned instead, which gives the point the
/// two face children and the edge triangle between them.
fn thin_sectors(p: &Level, corner: &[bool]) -> Vec<bool> {
    let mut pinned = vec![false; p.num_face_vertices()];
    for v in 0..p.num_vertices() {
        if !corner[v] {
            continue;
        }
        let edges = p.vertex_edges(v);
        let n = edges.len();
        let sharp: Vec<usize> = (0..n)
            .filter(|&k| is_crease_edge(p, edges[k] as usize))
            .collect();
        let [a, b] = sharp[..] else {
            continue;
        };
        let (ja, jb) = (b - a, n - (b - a));
        if ja > 2 || jb > 2 {
            continue;
        }
        // not a weight: a sector of two faces
        let start = if ja == 2 {
            a
        } else if jb == 2 {
            b
        } else {
            continue;
        };
        let (faces, locals) = (p.vertex_faces(v), p.vertex_face_corners(v));
        for k in [start, start + 1] {
            let k = k % n;
            pinned[p.face_offsets[faces[k] as usize] as usize + locals[k] as usize] = true;
        }
    }
    pinned
}

/// Appends `x` to `out` unless it repeats the last entry.
#[inline]
fn push_new(out: &mut Vec<u32>, x: u32) {
    if out.last() != Some(&x) {
        out.push(x);
    }
}

/// The faces of a creased dual step as they are collected, with each face's parent face.
struct Collect {
    sizes: Vec<u32>,
    verts: Vec<u32>,
    parents: Vec<u32>,
    /// Per face whether it is a hole (only when the parent has holes).
    holes: Vec<bool>,
    holed: bool,
    scratch: Vec<u32>,
}

impl Collect {
    /// Adds the polygon `poly` (consecutive repeats already removed but for the wrap) when
    /// it has at least three vertices, none twice; else drops it (a degenerate face whose
    /// edges pair up with each other).
    fn polygon(&mut self, poly: &mut Vec<u32>, parent: u32, hole: bool) {
        while poly.len() > 1 && poly.first() == poly.last() {
            poly.pop();
        }
        if poly.len() < 3 {
            return;
        }
        self.scratch.clear();
        self.scratch.extend_from_slice(poly);
        self.scratch.sort_unstable();
        if self.scratch.windows(2).any(|w| w[0] == w[1]) {
            return;
        }
        self.verts.extend_from_slice(poly);
        self.sizes.push(poly.len() as u32);
        self.parents.push(parent);
        if self.holed {
            self.holes.push(hole);
        }
    }
}

/// The faces, child tags and parent faces of a step from `p` with crease edges or corners
/// (see the module documentation).
fn creased_faces(
    p: &Level,
    scheme: SchemeKind,
    check: Option<&StepInput<'_>>,
) -> Result<(ChildFaces, ChildTags, Vec<u32>), SubdivError> {
    let plan = Plan::new(p, scheme);
    let ds = scheme == SchemeKind::DooSabin;
    let holed = p.face_holes.contains(&true);
    let mut out = Collect {
        sizes: Vec::new(),
        verts: Vec::new(),
        parents: Vec::new(),
        holes: Vec::new(),
        holed,
        scratch: Vec::new(),
    };
    let mut poly: Vec<u32> = Vec::new();
    // Every face's child, at the face's index.
    for f in 0..p.num_faces() {
        poly.clear();
        for c in range(&p.face_offsets, f) {
            if ds {
                push_new(&mut poly, plan.corner_in[c]);
                push_new(&mut poly, plan.corner_out[c]);
            } else {
                let e = p.face_edges[c] as usize;
                push_new(&mut poly, plan.at(p, e, p.face_verts[c]));
                let w = p.face_verts[next_corner(p, f, c)];
                push_new(&mut poly, plan.at(p, e, w));
            }
        }
        out.polygon(&mut poly, f as u32, p.face_holes[f]);
    }
    // Doo-Sabin: the quad of every interior edge, where it does not degenerate.
    if ds {
        for e in 0..p.num_edges() {
            if let (f0, h, Some((f1, t))) = edge_corners(p, e) {
                let (nh, nt) = (next_corner(p, f0, h), next_corner(p, f1, t));
                poly.clear();
                for x in [
                    plan.corner_out[h],
                    plan.corner_in[nt],
                    plan.corner_out[t],
                    plan.corner_in[nh],
                ] {
                    push_new(&mut poly, x);
                }
                out.polygon(&mut poly, f0 as u32, child_hole(p, [f0, f1]));
            }
        }
    }
    // The faces of interior vertices: the ring, one face per sector between crease edges, or
    // the sectors closed by (Doo-Sabin) or fanned around (mid-edge) a corner's point.
    let mut sector: Vec<u32> = Vec::new();
    let mut tags = ChildTags::default();
    for v in 0..p.num_vertices() {
        if !is_interior(p, v) {
            continue;
        }
        if let Some(input) = check {
            low_valence(input, v)?;
        }
        let faces = p.vertex_faces(v);
        let locals = p.vertex_face_corners(v);
        let edges = p.vertex_edges(v);
        let n = faces.len();
        let lowest = faces.iter().copied().min().unwrap_or(0);
        let corner_of = |k: usize| p.face_offsets[faces[k] as usize] as usize + locals[k] as usize;
        // The points of ring position k: Doo-Sabin its corner's two sides, mid-edge the point
        // of its leaving edge (edge k) at v.
        let points = |k: usize, into: &mut Vec<u32>| {
            if ds {
                let c = corner_of(k);
                push_new(into, plan.corner_out[c]);
                push_new(into, plan.corner_in[c]);
            } else {
                push_new(into, plan.at(p, edges[k] as usize, v as u32));
            }
        };
        let sharp: Vec<usize> = (0..n)
            .filter(|&k| is_crease_edge(p, edges[k] as usize))
            .collect();
        let apex = plan.vertex_point[v];
        let vv = v as u32;
        // The faces of ring positions `k0..k1` (modulo `n`) overlap those faces.
        let overlaps =
            |k0: usize, k1: usize| holed && child_hole(p, (k0..k1).map(|k| faces[k % n] as usize));
        if apex == NONE && sharp.len() < 2 {
            poly.clear();
            (0..n).for_each(|k| points(k, &mut poly));
            out.polygon(&mut poly, lowest, overlaps(0, n));
            continue;
        }
        // Sectors, each from a crease edge to the next (one sector round the whole ring
        // from the only crease edge; the whole ring, closed, where there is none).
        let starts: Vec<usize> = if sharp.is_empty() {
            vec![0]
        } else {
            sharp.clone()
        };
        for (i, &k0) in starts.iter().enumerate() {
            let k1 = if sharp.is_empty() {
                k0 + n
            } else {
                let next = starts[(i + 1) % starts.len()];
                if next > k0 { next } else { next + n }
            };
            sector.clear();
            for k in k0..k1 {
                points(k % n, &mut sector);
            }
            if !ds && !sharp.is_empty() {
                // The point of the closing crease edge.
                push_new(&mut sector, plan.at(p, edges[k1 % n] as usize, vv));
            }
            if sharp.is_empty() && !ds {
                // A corner without crease edges: the closed ring.
                let first = sector[0];
                push_new(&mut sector, first);
            }
            let hole = overlaps(k0, k1);
            // A sector's face takes the sector's lowest face (one it overlaps).
            let lowest = (k0..k1).map(|k| faces[k % n]).min().unwrap_or(lowest);
            if apex == NONE {
                out.polygon(&mut sector, lowest, hole);
            } else if ds {
                push_new(&mut sector, apex);
                out.polygon(&mut sector, lowest, hole);
            } else {
                for w in sector.windows(2) {
                    poly.clear();
                    poly.extend_from_slice(&[w[0], w[1], apex]);
                    out.polygon(&mut poly, lowest, hole);
                }
            }
        }
        // The crease pieces at v and the corner's point.
        if apex != NONE {
            for &k in &sharp {
                let e = edges[k] as usize;
                tags.crease(apex, plan.at(p, e, vv), decayed(p.edge_sharpness[e]));
            }
            tags.corner(apex, decayed(p.vert_sharpness[v]));
        } else if let [a, b] = sharp[..] {
            let (ea, eb) = (edges[a] as usize, edges[b] as usize);
            // not a weight: the mean sharpness of the two crease edges
            let s = (p.edge_sharpness[ea] + p.edge_sharpness[eb]) / 2.0;
            tags.crease(plan.at(p, ea, vv), plan.at(p, eb, vv), decayed(s));
        }
    }
    for e in 0..p.num_edges() {
        if is_crease_edge(p, e) {
            let [a, b] = plan.near[e];
            tags.crease(a, b, decayed(p.edge_sharpness[e]));
        }
    }
    tags.holes = out.holes;
    let faces = ChildFaces {
        num_vertices: plan.points.len(),
        sizes: out.sizes,
        verts: out.verts,
        holes: Vec::new(),
    };
    Ok((faces, tags, out.parents))
}

/// The child level of a dual step: creased ([`creased_faces`] with its tags) or plain.
fn creased_or_plain(
    split: &dyn TopologySplit,
    input: &StepInput<'_>,
    scheme: SchemeKind,
) -> Result<Level, SubdivError> {
    if reshapes(input.parent) {
        let (f, tags, _) = creased_faces(input.parent, scheme, Some(input))?;
        return child_from_tagged_faces(input, &f.sizes, &f.verts, f.num_vertices, &tags);
    }
    let f = child_faces(split, input)?;
    let mut level = child_from_tagged_faces(
        input,
        &f.sizes,
        &f.verts,
        f.num_vertices,
        &ChildTags::default(),
    )?;
    set_holes(&mut level, &f.holes);
    Ok(level)
}

/// [`TopologySplit::parent_faces`] of a creased dual step.
fn creased_parent_faces(p: &Level, scheme: SchemeKind, out: &mut [u32]) {
    if let Ok((_, _, parents)) = creased_faces(p, scheme, None) {
        for (o, f) in out.iter_mut().zip(parents) {
            *o = f;
        }
    }
}
