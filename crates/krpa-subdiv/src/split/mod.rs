//! Topology splits: the only scheme-dependent part of refinement.
//!
//! A [`TopologySplit`] says how many components one uniform step makes
//! ([`child_counts`](TopologySplit::child_counts), which [`Refiner::estimate`] and the
//! memory budget share with refinement) and writes the child [`Level`] from the parent,
//! with the parent-to-child maps of [`Refinement`] fixing where every child component goes.
//!
//! * [`quad`]: an n-gon becomes n quads around a face point (Catmull-Clark, bilinear,
//!   Kobbelt);
//! * [`tri`]: a triangle becomes four (Loop, butterfly);
//! * [`sqrt3`]: Kobbelt's sqrt(3) split (face points, edge flips, the two-step boundary,
//!   creases refined as the boundary);
//! * [`dual`]: the dual split of Doo-Sabin and the mid-edge split.
//!
//! The first two write every CSR relation by index arithmetic ([`Indexed`], assembled in
//! parallel by [`assemble`]) and let sharpness, rules and non-manifold tags follow the
//! parent's edge halves; the last two write the child faces and derive the relations from
//! them as the base level's are derived (O(n log n)).
//!
//! [`Refiner::estimate`]: crate::Refiner::estimate

pub(crate) mod dual;
pub(crate) mod quad;
pub(crate) mod sqrt3;
pub(crate) mod tri;
pub(crate) mod weights;

use crate::level::{Level, OrientBuffers, range};
use crate::par::join;
use crate::sharpness::subdivide_sharpness;
use crate::{LevelEstimate, Refinement, SubdivError, TopologyDescriptor};
use krpa_scheme::{BoundaryInterpolation, Crease, Options, Rule, SchemeKind, Split};

/// What a split needs besides the parent level: the step's maps, the child counts, the
/// scheme and its options.
pub(crate) struct StepInput<'a> {
    pub(crate) parent: &'a Level,
    pub(crate) refinement: &'a Refinement,
    pub(crate) counts: LevelEstimate,
    pub(crate) scheme: SchemeKind,
    pub(crate) options: Options,
}

/// One topological split of a uniform refinement step.
///
/// Implementations are unit structs; [`of`] gives the one of a [`Split`]. Every method is a
/// pure function of the parent level and the step's [`Refinement`], so that the reduced
/// newest level of a [`Refiner`](crate::Refiner) (faces only) can be completed later with
/// the same result.
pub(crate) trait TopologySplit: Sync {
    /// The counts (and estimated bytes) of the child of a level of `parent`'s counts: exact
    /// for the quad and triangle splits, an upper bound for the others (whose counts depend
    /// on the boundary).
    fn child_counts(&self, parent: &LevelEstimate) -> LevelEstimate;
    /// The child faces alone (their common size and the face-vertex indices), for splits
    /// that write them by index arithmetic before the rest of the level (a refiner's reduced
    /// newest level); `None` for splits that build the whole child level at once.
    fn reduced_faces(&self, p: &Level, r: &Refinement) -> Option<(usize, Vec<u32>)>;
    /// The child faces of a split that writes only its faces and derives the relations
    /// from them ([`child_from_faces`]): what a refiner keeps of its newest level, the
    /// relations built when something asks for them. `None` for the index-arithmetic
    /// splits (see [`reduced_faces`](Self::reduced_faces)).
    ///
    /// # Errors
    /// As [`child_level`](Self::child_level).
    fn faces_only(&self, _input: &StepInput<'_>) -> Result<Option<ChildFaces>, SubdivError> {
        Ok(None)
    }
    /// The whole child level of the faces [`faces_only`](Self::faces_only) made (`verts`,
    /// `num_vertices`) by index arithmetic, where the split can write it so; equal to what
    /// [`child_from_faces`] derives from the faces. `None` (the default): derive it.
    fn level_from_faces(
        &self,
        _input: &StepInput<'_>,
        _verts: &[u32],
        _num_vertices: usize,
    ) -> Option<Level> {
        None
    }
    /// The whole child level with its sharpness, tags and rules (`reuse`: the faces and
    /// rules of a reduced level already made by [`reduced_faces`](Self::reduced_faces)).
    ///
    /// # Errors
    /// A [`SubdivError`] naming the element where the split is not defined.
    fn child_level(
        &self,
        input: &StepInput<'_>,
        reuse: Option<(Vec<u32>, Vec<Rule>)>,
    ) -> Result<Level, SubdivError>;
    /// The parent face of every child face, in child face order, for a step that
    /// succeeded from `p` (`out` holds one entry per child face). The splits whose child
    /// faces straddle several parent faces name one of them (see each split's module
    /// documentation), so that per-face data always has a source.
    fn parent_faces(&self, p: &Level, r: &Refinement, out: &mut [u32]);
}

/// The split of `split`.
pub(crate) fn of(split: Split) -> &'static dyn TopologySplit {
    match split {
        Split::ToQuads => &quad::QuadSplit,
        Split::ToTriangles => &tri::TriangleSplit,
        Split::Sqrt3 => &sqrt3::Sqrt3Split,
        Split::Dual => &dual::DualSplit,
        Split::MidEdge => &dual::MidEdgeSplit,
    }
}

/// The split of `split` when it writes every relation by index arithmetic.
pub(crate) fn indexed(split: Split) -> Option<&'static dyn Indexed> {
    match split {
        Split::ToQuads => Some(&quad::QuadSplit),
        Split::ToTriangles => Some(&tri::TriangleSplit),
        Split::Sqrt3 | Split::Dual | Split::MidEdge => None,
    }
}

/// The parts of a split that writes every relation of the child by index arithmetic.
pub(crate) trait Indexed: Sync {
    /// The child level's faces (`faces`: the child faces already made), face-edge
    /// relation, hole flags and edge vertices; `counts` are the split's child counts.
    fn faces_and_edges(
        &self,
        p: &Level,
        r: &Refinement,
        counts: &LevelEstimate,
        faces: Option<Vec<u32>>,
    ) -> Level;
    /// The edge-face relation and edge tags of the `ce` child edges.
    fn edge_relations(&self, p: &Level, r: &Refinement, ce: usize) -> EdgeRelations;
    /// The vertex-face and vertex-edge relations and vertex tags of the `cv` child vertices.
    fn vertex_relations(&self, p: &Level, r: &Refinement, cv: usize) -> VertexRelations;
}

/// The child level of an [`Indexed`] split with sharpness, non-manifold tags and rules
/// from the parent (`Vtr::Refinement::subdivideEdgeSharpness` and the tags that follow).
pub(crate) fn indexed_child(
    split: &dyn Indexed,
    input: &StepInput<'_>,
    reuse: Option<(Vec<u32>, Vec<Rule>)>,
) -> Level {
    let (p, r) = (input.parent, input.refinement);
    let (faces, rules) = match reuse {
        Some((f, r)) => (Some(f), Some(r)),
        None => (None, None),
    };
    let mut child = assemble(split, p, r, &input.counts, faces);
    child.inherit_non_manifold(p, r);
    subdivide_sharpness(p, &mut child, r, &Crease::new(input.options), rules);
    child
}

/// [`TopologySplit::faces_only`] of a split that has it (every caller's split does).
pub(crate) fn child_faces(
    split: &dyn TopologySplit,
    input: &StepInput<'_>,
) -> Result<ChildFaces, SubdivError> {
    Ok(split.faces_only(input)?.unwrap_or(ChildFaces {
        num_vertices: 0,
        sizes: Vec::new(),
        verts: Vec::new(),
        holes: Vec::new(),
    }))
}

/// The faces of a child level, as a split that writes only its faces makes them.
pub(crate) struct ChildFaces {
    /// Number of child vertices.
    pub(crate) num_vertices: usize,
    /// Vertices per face.
    pub(crate) sizes: Vec<u32>,
    /// Face-vertex indices, face after face.
    pub(crate) verts: Vec<u32>,
    /// Per child face whether it is a hole ([`child_hole`]); empty when none is.
    pub(crate) holes: Vec<bool>,
}

/// The hole rule of the splits whose child faces straddle parent faces (sqrt(3), the dual
/// splits): a child face is a hole when any parent face its region overlaps is one (`holes`
/// of the parent faces it overlaps). OpenSubdiv's rule for the quad and triangle splits,
/// where every child lies in one parent and inherits its tag, is the case of one parent.
#[inline]
pub(crate) fn child_hole(p: &Level, overlapped: impl IntoIterator<Item = usize>) -> bool {
    overlapped.into_iter().any(|f| p.face_holes[f])
}

/// Sets the hole flags of a level derived from a split's faces (`holes` empty: none).
pub(crate) fn set_holes(level: &mut Level, holes: &[bool]) {
    if holes.len() == level.face_holes.len() {
        level.face_holes.copy_from_slice(holes);
    }
}

/// The child level of a split that writes only its faces: the relations, boundary tags and
/// rules derived from the faces as for a base level (no sharpness is carried over; see
/// [`child_from_tagged_faces`] for splits that carry it).
pub(crate) fn child_from_faces(
    input: &StepInput<'_>,
    face_sizes: &[u32],
    face_vertices: &[u32],
    num_vertices: usize,
) -> Result<Level, SubdivError> {
    child_from_tagged_faces(
        input,
        face_sizes,
        face_vertices,
        num_vertices,
        &ChildTags::default(),
    )
}

/// The sharpness a split that writes only its faces carries to the child: crease edges as
/// child vertex pairs and sharp child vertices, each with its (decayed) sharpness.
#[derive(Clone, Debug, Default)]
pub(crate) struct ChildTags {
    pub(crate) creases: Vec<[u32; 2]>,
    pub(crate) crease_sharpness: Vec<f32>,
    pub(crate) corners: Vec<u32>,
    pub(crate) corner_sharpness: Vec<f32>,
    /// Per child face whether it is a hole ([`child_hole`]); empty when none is.
    pub(crate) holes: Vec<bool>,
}

impl ChildTags {
    /// Adds a crease edge of positive sharpness (smooth edges are left out).
    pub(crate) fn crease(&mut self, a: u32, b: u32, s: f32) {
        if s > 0.0 {
            self.creases.push([a, b]);
            self.crease_sharpness.push(s);
        }
    }
    /// Adds a sharp vertex of positive sharpness.
    pub(crate) fn corner(&mut self, v: u32, s: f32) {
        if s > 0.0 {
            self.corners.push(v);
            self.corner_sharpness.push(s);
        }
    }
}

/// [`child_from_faces`] with the creases, corners and holes of `tags` applied to the child
/// (as a base level's tags are: by binary search on the sorted edges, O(n log n)). Holes
/// come from the parent alone: boundary mode none made its holes at the base level (as
/// OpenSubdiv's factory does), so the child is derived as under edge-only (both sharpen
/// every boundary edge alike) and takes the split's hole flags.
pub(crate) fn child_from_tagged_faces(
    input: &StepInput<'_>,
    face_sizes: &[u32],
    face_vertices: &[u32],
    num_vertices: usize,
    tags: &ChildTags,
) -> Result<Level, SubdivError> {
    let d = TopologyDescriptor::new(num_vertices, face_sizes, face_vertices)
        .with_creases(&tags.creases, &tags.crease_sharpness)
        .with_corners(&tags.corners, &tags.corner_sharpness);
    let mut options = input.options;
    if options.boundary == BoundaryInterpolation::None {
        options.boundary = BoundaryInterpolation::EdgeOnly;
    }
    let (mut level, _) = Level::from_descriptor(input.scheme, &options, &d)?;
    set_holes(&mut level, &tags.holes);
    Ok(level)
}

/// The half of edge `e` at vertex `v`; `leading` when the face runs along `e` from `v`
/// (which decides for a degenerate edge, as in OpenSubdiv's quad and triangle splits).
#[inline]
pub(crate) fn half_at(p: &Level, r: &Refinement, e: usize, v: u32, leading: bool) -> u32 {
    let [a, b] = r.edge_child_edges(e);
    let [e0, e1] = p.edge_verts[e];
    if (e0 != e1 && e0 == v) || (e0 == e1 && leading) {
        a as u32
    } else {
        b as u32
    }
}

/// Sorts the `(face, local)` incidences `faces[r]`, `locals[r]` (a handful) by face, then
/// local index: the index order [`Level::complete`] produces.
#[inline]
pub(crate) fn sort_incidences(faces: &mut [u32], locals: &mut [u16]) {
    for i in 1..faces.len() {
        let mut k = i;
        while k > 0 && (faces[k - 1], locals[k - 1]) > (faces[k], locals[k]) {
            faces.swap(k - 1, k);
            locals.swap(k - 1, k);
            k -= 1;
        }
    }
}

/// Edge-face relations and edge tags of a child level.
pub(crate) struct EdgeRelations {
    pub(crate) offsets: Vec<u32>,
    pub(crate) faces: Vec<u32>,
    pub(crate) locals: Vec<u16>,
    pub(crate) tags: Vec<u8>,
}

/// Vertex-face and vertex-edge relations and vertex tags of a child level, with the child
/// vertices still to finish as [`Level::complete`] would (vertex, start-face hint).
pub(crate) struct VertexRelations {
    pub(crate) face_offsets: Vec<u32>,
    pub(crate) faces: Vec<u32>,
    pub(crate) locals: Vec<u16>,
    pub(crate) edge_offsets: Vec<u32>,
    pub(crate) edges: Vec<u32>,
    pub(crate) tags: Vec<u8>,
    pub(crate) max_valence: usize,
    pub(crate) unusual: Vec<(u32, u32)>,
}

/// The relations of the child level of `p` under `split`: its faces and edges, then its edge-face,
/// vertex-face and vertex-edge relations and tags by index arithmetic (the three parts
/// independently, in parallel with the `rayon` feature).
///
/// The relations equal what [`Level::complete`] derives with OpenSubdiv's start faces (the
/// child of a vertex starts at the child of the vertex's first face, a face point at the
/// face's child 0, an edge point at the child of its first face at the edge's second end)
/// and OpenSubdiv's order of the two faces of a face-point edge: every manifold neighbourhood
/// is written directly in its counter-clockwise order; the rare others (non-manifold edges,
/// an edge used twice by one face) are listed in index order and finished as `complete`
/// finishes them.
#[inline(never)]
pub(crate) fn assemble(
    split: &dyn Indexed,
    p: &Level,
    r: &Refinement,
    counts: &LevelEstimate,
    faces: Option<Vec<u32>>,
) -> Level {
    let (cv, ce) = (counts.vertices, counts.edges);
    let (mut c, (er, vr)) = join(
        || split.faces_and_edges(p, r, counts, faces),
        || {
            join(
                || split.edge_relations(p, r, ce),
                || split.vertex_relations(p, r, cv),
            )
        },
    );
    c.edge_face_offsets = er.offsets;
    c.edge_faces = er.faces;
    c.edge_face_local = er.locals;
    c.edge_tags = er.tags;
    c.vert_face_offsets = vr.face_offsets;
    c.vert_faces = vr.faces;
    c.vert_face_local = vr.locals;
    c.vert_edge_offsets = vr.edge_offsets;
    c.vert_edges = vr.edges;
    c.vert_tags = vr.tags;
    c.max_valence = vr.max_valence;
    let mut bufs = OrientBuffers::default();
    for (x, hint) in vr.unusual {
        let tag = c.finish_vertex(x as usize, hint, &mut bufs);
        c.vert_tags[x as usize] = tag;
    }
    c
}

/// The edge-face relations of the two halves of every parent edge (each half has one child
/// face per face of the parent edge), appended after the `interior` entries of the edges
/// inside parent faces; `ends(f, j)` gives the child face and corner at the edge's start
/// and end for its incidence as corner `j` of face `f`. Also the tags of the halves.
pub(crate) fn edge_halves(
    p: &Level,
    r: &Refinement,
    cne: usize,
    interior: usize,
    rel: (Vec<u32>, Vec<u32>, Vec<u16>),
    ends: impl Fn(usize, usize) -> ((u32, u16), (u32, u16)),
) -> EdgeRelations {
    let (mut eoff, mut efaces, mut elocal) = rel;
    let mut etags = vec![0u8; cne];
    for e in 0..p.num_edges() {
        let pr = range(&p.edge_face_offsets, e);
        let m = pr.len();
        let o0 = interior + 2 * pr.start;
        let o1 = o0 + m;
        eoff.push(o0 as u32);
        eoff.push(o1 as u32);
        let a = p.edge_verts[e][0];
        for (i, k) in pr.enumerate() {
            let f = p.edge_faces[k] as usize;
            let j = p.edge_face_local[k] as usize;
            let (at_u, at_w) = ends(f, j);
            let (at_a, at_b) = if p.face_verts[p.face_offsets[f] as usize + j] == a {
                (at_u, at_w)
            } else {
                (at_w, at_u)
            };
            (efaces[o0 + i], elocal[o0 + i]) = at_a;
            (efaces[o1 + i], elocal[o1 + i]) = at_b;
        }
        if m > 1 {
            sort_incidences(&mut efaces[o0..o1], &mut elocal[o0..o1]);
            sort_incidences(&mut efaces[o1..o1 + m], &mut elocal[o1..o1 + m]);
        }
        let [h0, h1] = r.edge_child_edges(e);
        etags[h0] = p.edge_tags[e];
        etags[h1] = p.edge_tags[e];
    }
    eoff.push(efaces.len() as u32);
    EdgeRelations {
        offsets: eoff,
        faces: efaces,
        locals: elocal,
        tags: etags,
    }
}

/// The vertex-face and vertex-edge offsets of the `cv` child vertices and the largest
/// vertex-edge count: a vertex point keeps its parent's counts, `face(n)` and `edge(m)` give
/// the counts of the points of an `n`-gon and of an edge with `m` faces (`face` is `None`
/// for a split without face points).
pub(crate) fn child_vertex_offsets(
    p: &Level,
    r: &Refinement,
    cv: usize,
    face: Option<impl Fn(u32) -> (u32, u32)>,
    edge: impl Fn(u32) -> (u32, u32),
) -> (Vec<u32>, Vec<u32>, u32) {
    let mut voff = vec![0u32; cv + 1];
    let mut veoff = vec![0u32; cv + 1];
    for v in 0..p.num_vertices() {
        let x = r.vertex_child_vertex(v) + 1;
        voff[x] = p.vert_face_offsets[v + 1] - p.vert_face_offsets[v];
        veoff[x] = p.vert_edge_offsets[v + 1] - p.vert_edge_offsets[v];
    }
    if let Some(face) = face {
        for f in 0..p.num_faces() {
            let x = r.fv(f) + 1;
            (voff[x], veoff[x]) = face(p.face_offsets[f + 1] - p.face_offsets[f]);
        }
    }
    for e in 0..p.num_edges() {
        let x = r.edge_child_vertex(e) + 1;
        (voff[x], veoff[x]) = edge(p.edge_face_offsets[e + 1] - p.edge_face_offsets[e]);
    }
    let mut max_valence = 0;
    for i in 0..cv {
        max_valence = max_valence.max(veoff[i + 1]);
        voff[i + 1] += voff[i];
        veoff[i + 1] += veoff[i];
    }
    (voff, veoff, max_valence)
}

/// The child edge of parent edge `e` at its end `v` (the second half when `v` is not the
/// first end).
#[inline]
pub(crate) fn half_of(p: &Level, r: &Refinement, e: usize, v: u32) -> u32 {
    let [a, b] = r.edge_child_edges(e);
    (if p.edge_verts[e][0] == v { a } else { b }) as u32
}

/// Checks that the rules of `scheme` are defined on base level `p` of descriptor `d`: for
/// the schemes beyond OpenSubdiv's (whose holes and boundary modes are all defined), unless
/// the scheme [`supports_creases`](SchemeKind::supports_creases), no positive sharpness
/// ([`SubdivError::TagsNotSupported`]), no vertex twice in a face, every edge in at most two
/// faces of opposite directions, one fan per vertex (the mid-edge split makes pinched
/// boundary vertices, which it accepts), interior valence at least 3 where the rule needs a
/// ring (Doo-Sabin, mid-edge, butterfly) and, for Kobbelt, interior valence at least 3
/// (boundary vertices of any valence are defined).
///
/// # Errors
/// The [`SubdivError`] naming the first element where the rule is not defined.
pub(crate) fn check_defined(
    scheme: SchemeKind,
    p: &Level,
    d: &TopologyDescriptor<'_>,
) -> Result<(), SubdivError> {
    if scheme.is_opensubdiv() {
        return Ok(());
    }
    let sharp = d
        .crease_sharpness
        .iter()
        .chain(d.corner_sharpness)
        .any(|&s| s > 0.0);
    // Holes (tagged, or made by boundary mode none at the faces of a boundary) are refined
    // as OpenSubdiv refines them: every point by the rules as if the hole were there, the
    // child faces flagged as holes by the split (`child_hole`) and not emitted.
    if sharp && !scheme.supports_creases() {
        return Err(SubdivError::TagsNotSupported {
            scheme: scheme.name(),
        });
    }
    // `seen[v]`: the last face (plus one) that used `v`; linear in the face size.
    let mut seen = vec![0u32; p.num_vertices()];
    for f in 0..p.num_faces() {
        for &v in p.face_vertices(f) {
            if seen[v as usize] == f as u32 + 1 {
                return Err(SubdivError::RepeatedVertex { face: f, vertex: v });
            }
            seen[v as usize] = f as u32 + 1;
        }
    }
    for e in 0..p.num_edges() {
        let (f0, c0, other) = sqrt3::edge_corners(p, e);
        let fr = range(&p.edge_face_offsets, e);
        let [a, b] = [
            p.face_verts[c0],
            p.face_verts[sqrt3::next_corner(p, f0, c0)],
        ];
        let same_direction = other.is_some_and(|(_, c1)| p.face_verts[c1] == a);
        if fr.len() > 2 || same_direction {
            let second = other.map_or(f0, |(f1, _)| f1);
            return Err(SubdivError::NonManifoldEdge {
                from: a,
                to: b,
                face: second,
            });
        }
    }
    for v in 0..p.num_vertices() {
        // An unused vertex is tagged non-manifold, but every rule keeps (or drops) it.
        let used = !p.vertex_faces(v).is_empty();
        if scheme != SchemeKind::MidEdge && used && p.is_vertex_non_manifold(v) {
            return Err(SubdivError::NonManifoldVertex { vertex: v as u32 });
        }
    }
    let ring_rule = matches!(
        scheme,
        SchemeKind::DooSabin | SchemeKind::MidEdge | SchemeKind::Butterfly
    );
    for v in dual::interior_vertices(p) {
        let valence = p.vertex_edges(v).len();
        if ring_rule && valence < 3 {
            return Err(SubdivError::LowValence {
                scheme: scheme.name(),
                vertex: v as u32,
                valence,
            });
        }
    }
    if scheme == SchemeKind::Kobbelt {
        for v in dual::interior_vertices(p) {
            // Inside any valence from 3 (Kobbelt's virtual points); on the boundary any
            // valence (the grid lines into the interior end there).
            let edges = p.vertex_edges(v).len();
            if edges < 3 {
                return Err(SubdivError::Extraordinary {
                    scheme: scheme.name(),
                    vertex: v as u32,
                    valence: edges,
                    where_: "interior",
                });
            }
        }
    }
    Ok(())
}
