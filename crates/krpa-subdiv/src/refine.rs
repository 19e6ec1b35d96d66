//! Uniform refinement: child levels by index arithmetic.

use crate::level::{BOUNDARY, NON_MANIFOLD, OrientBuffers, range};
use crate::par::{for_chunks, for_ranges, join};
use crate::{Level, SubdivError, TopologyDescriptor, TopologyWarning};
use krpa_scheme::{Crease, Options, Rule, SchemeKind, Split, is_sharp};
use std::sync::OnceLock;

/// Where the child vertices of each kind of parent component are placed in a child level.
///
/// OpenSubdiv's `Far::TopologyRefiner::UniformOptions::orderVerticesFromFacesFirst` chooses
/// between the two; its default is [`VerticesFirst`](Self::VerticesFirst), which keeps the
/// parent vertices' children at the same indices.
///
/// ```
/// use krpa_subdiv::VertexOrder;
/// assert_eq!(VertexOrder::default(), VertexOrder::VerticesFirst);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum VertexOrder {
    /// Children of vertices, then of faces, then of edges.
    #[default]
    VerticesFirst,
    /// Children of faces, then of edges, then of vertices.
    FacesFirst,
}

/// The parent-to-child maps of one refinement step, all implicit in index arithmetic.
///
/// For a quad split (Catmull-Clark, bilinear), parent face `f` with corners `c0 .. c0 + n`
/// has child faces `c0 .. c0 + n` (one per corner, in corner order); the child edges are the
/// `C` edges from face points (one per parent corner) followed by two per parent edge; for
/// the triangle split (Loop) face `f` has children `4 f .. 4 f + 4` (the three corner
/// triangles, then the middle one) and the child edges are `3 F` interior edges followed by
/// two per parent edge.
///
/// ```
/// use krpa_subdiv::{Refiner, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
/// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
/// r.refine_uniform(1).unwrap();
/// let m = r.refinement(0);
/// assert_eq!(m.vertex_child_vertex(2), 2);
/// assert_eq!(m.face_child_vertex(0), Some(4));
/// assert_eq!(m.edge_child_vertex(3), 8);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Refinement {
    split: Split,
    order: VertexOrder,
    parent_vertices: u32,
    parent_edges: u32,
    parent_faces: u32,
    parent_corners: u32,
}

impl Refinement {
    #[inline]
    fn nfv(&self) -> u32 {
        if self.split == Split::ToQuads {
            self.parent_faces
        } else {
            0
        }
    }
    /// The child vertex of parent vertex `v`.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).vertex_child_vertex(1), 1);
    /// ```
    #[inline]
    pub fn vertex_child_vertex(&self, v: usize) -> usize {
        match self.order {
            VertexOrder::VerticesFirst => v,
            VertexOrder::FacesFirst => (self.nfv() + self.parent_edges) as usize + v,
        }
    }
    /// The child vertex of parent face `f` (`None` for the triangle split).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).face_child_vertex(0), None);
    /// ```
    #[inline]
    pub fn face_child_vertex(&self, f: usize) -> Option<usize> {
        if self.split != Split::ToQuads {
            return None;
        }
        Some(match self.order {
            VertexOrder::VerticesFirst => self.parent_vertices as usize + f,
            VertexOrder::FacesFirst => f,
        })
    }
    /// The first child vertex of the parent vertices, faces and edges.
    #[inline]
    pub(crate) fn bases(&self) -> (u32, u32, u32) {
        match self.order {
            VertexOrder::VerticesFirst => {
                (0, self.parent_vertices, self.parent_vertices + self.nfv())
            }
            VertexOrder::FacesFirst => (self.nfv() + self.parent_edges, 0, self.nfv()),
        }
    }
    #[inline]
    pub(crate) fn fv(&self, f: usize) -> usize {
        match self.order {
            VertexOrder::VerticesFirst => self.parent_vertices as usize + f,
            VertexOrder::FacesFirst => f,
        }
    }
    /// The child vertex of parent edge `e`.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).edge_child_vertex(2), 5);
    /// ```
    #[inline]
    pub fn edge_child_vertex(&self, e: usize) -> usize {
        match self.order {
            VertexOrder::VerticesFirst => (self.parent_vertices + self.nfv()) as usize + e,
            VertexOrder::FacesFirst => self.nfv() as usize + e,
        }
    }
    /// The two child edges of parent edge `e`: the half at its first vertex, then the half
    /// at its second; both run from the edge point to the vertex point (OpenSubdiv's
    /// orientation).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).edge_child_edges(0), [3, 4]);
    /// ```
    #[inline]
    pub fn edge_child_edges(&self, e: usize) -> [usize; 2] {
        let first = match self.split {
            Split::ToQuads => self.parent_corners as usize,
            Split::ToTriangles => 3 * self.parent_faces as usize,
        } + 2 * e;
        [first, first + 1]
    }
    /// The child faces of parent face `f` (`f_start` is the face's first corner index).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).face_child_faces(0, 0, 3), 0..4);
    /// ```
    pub fn face_child_faces(
        &self,
        f: usize,
        f_start: usize,
        f_size: usize,
    ) -> core::ops::Range<usize> {
        match self.split {
            Split::ToQuads => f_start..f_start + f_size,
            Split::ToTriangles => 4 * f..4 * f + 4,
        }
    }
}

/// The counts of one level and the estimated bytes of its topology, as
/// [`Refiner::estimate`] predicts them (with the arithmetic [`Refiner::refine_uniform`]
/// uses, so that the prediction is exact for the counts and is the budget's own estimate
/// for the bytes). Counts saturate at `usize::MAX`.
///
/// ```
/// use krpa_scheme::Split;
/// use krpa_subdiv::LevelEstimate;
/// // A quad: 4 vertices, 4 edges, 1 face, 4 corners; one Catmull-Clark step makes 9, 12, 4, 16.
/// let c = LevelEstimate::of(4, 4, 1, 4).child(Split::ToQuads);
/// assert_eq!((c.vertices, c.edges, c.faces, c.corners), (9, 12, 4, 16));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LevelEstimate {
    /// Vertices.
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Faces (holes included).
    pub faces: usize,
    /// Face corners (face-vertex indices).
    pub corners: usize,
    /// Estimated heap bytes of the level's topology (what the memory budget compares).
    pub bytes: usize,
}

impl LevelEstimate {
    /// A level of these counts, with its estimated bytes: 24 a corner, 25 an edge, 15 a
    /// vertex and 5 a face (the CSR relations, sharpness, tags and rules).
    ///
    /// ```
    /// assert_eq!(krpa_subdiv::LevelEstimate::of(1, 0, 0, 0).bytes, 15);
    /// ```
    pub fn of(vertices: usize, edges: usize, faces: usize, corners: usize) -> Self {
        let bytes = 24usize
            .saturating_mul(corners)
            .saturating_add(25usize.saturating_mul(edges))
            .saturating_add(15usize.saturating_mul(vertices))
            .saturating_add(5usize.saturating_mul(faces));
        LevelEstimate {
            vertices,
            edges,
            faces,
            corners,
            bytes,
        }
    }

    /// The level one uniform step of `split` makes from this one: the quad split gives a
    /// vertex per vertex, face and edge, two edges per edge and one per corner, a quad per
    /// corner; the triangle split a vertex per vertex and edge, two edges per edge and
    /// three per face, four triangles per triangle.
    ///
    /// ```
    /// use krpa_scheme::Split;
    /// let t = krpa_subdiv::LevelEstimate::of(3, 3, 1, 3).child(Split::ToTriangles);
    /// assert_eq!((t.vertices, t.edges, t.faces, t.corners), (6, 9, 4, 12));
    /// ```
    pub fn child(&self, split: Split) -> Self {
        let (v, e, f, c) = (self.vertices, self.edges, self.faces, self.corners);
        let two_e = e.saturating_mul(2);
        match split {
            Split::ToQuads => Self::of(
                v.saturating_add(f).saturating_add(e),
                two_e.saturating_add(c),
                c,
                c.saturating_mul(4),
            ),
            Split::ToTriangles => Self::of(
                v.saturating_add(e),
                two_e.saturating_add(f.saturating_mul(3)),
                f.saturating_mul(4),
                f.saturating_mul(12),
            ),
        }
    }
}

/// The default memory budget of a refinement: 4 GiB of topology per level.
pub const DEFAULT_MEMORY_BUDGET: usize = 4 << 30;

/// A refinement hierarchy: the validated base level and its uniformly refined children
/// (the analogue of OpenSubdiv's `Far::TopologyRefiner`).
///
/// ```
/// use krpa_subdiv::{Refiner, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// // A cube.
/// let fv = [0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 1, 0, 1, 7, 5, 3, 6, 0, 2, 4];
/// let d = TopologyDescriptor::new(8, &[4; 6], &fv);
/// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
/// r.refine_uniform(2).unwrap();
/// assert_eq!(r.num_levels(), 3);
/// assert_eq!(r.level(2).num_faces(), 96);
/// // Euler characteristic of the sphere at every level.
/// for l in r.levels() {
///     assert_eq!(l.num_vertices() as i64 - l.num_edges() as i64 + l.num_faces() as i64, 2);
/// }
/// ```
#[derive(Clone, Debug)]
pub struct Refiner {
    scheme: SchemeKind,
    options: Options,
    order: VertexOrder,
    budget: usize,
    /// The levels whose relations are built (the base and every level refined from).
    levels: Vec<Level>,
    /// The newest level, while nothing has asked for more than its faces.
    tail: Option<Box<Tail>>,
    refinements: Vec<Refinement>,
    warnings: Vec<TopologyWarning>,
}

/// The newest level of a [`Refiner`] as refinement leaves it: its faces and the rules of its
/// vertices (all that the faces and the primvars of the level need), with the full
/// [`Level`] built the first time something asks for it (OpenSubdiv builds the same reduced
/// last level unless `fullTopologyInLastLevel` is set, but can never complete it).
#[derive(Clone, Debug)]
struct Tail {
    num_vertices: usize,
    /// Vertices per face (every child face has the same size).
    size: usize,
    verts: Vec<u32>,
    /// Empty when no face is a hole.
    holes: Vec<bool>,
    /// Empty when the rules could not be derived from the parent alone (degenerate edges):
    /// then the full level is built at once.
    rules: Vec<Rule>,
    full: OnceLock<Level>,
}

/// The faces of one level of a [`Refiner`], without the rest of its topology: what a
/// renderer or a file writer needs from the last level (see [`Refiner::faces`]).
///
/// ```
/// use krpa_subdiv::{Refiner, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
/// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
/// r.refine_uniform(1).unwrap();
/// let f = r.faces(1);
/// assert_eq!(f.len(), 4);
/// // Child 0 of the quad: corner 0, edge point of edge 0, the face point, edge point of edge 3.
/// assert_eq!(f.face(0), &[0, 5, 4, 8]);
/// assert!(!f.is_hole(0));
/// assert_eq!(f.iter().map(<[u32]>::len).sum::<usize>(), 16);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Faces<'a> {
    /// `None`: every face has `size` vertices.
    offsets: Option<&'a [u32]>,
    size: usize,
    verts: &'a [u32],
    holes: &'a [bool],
}

impl<'a> Faces<'a> {
    /// Number of faces.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.faces(0).len(), 1);
    /// ```
    pub fn len(&self) -> usize {
        match self.offsets {
            Some(o) => o.len() - 1,
            None => self.verts.len() / self.size.max(1),
        }
    }
    /// Whether there are no faces.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert!(!r.faces(0).is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The vertices of face `f`, counter-clockwise. Panics if `f >= len()`.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.faces(0).face(0), &[0, 1, 2]);
    /// ```
    pub fn face(&self, f: usize) -> &'a [u32] {
        match self.offsets {
            Some(o) => &self.verts[range(o, f)],
            None => &self.verts[f * self.size..(f + 1) * self.size],
        }
    }
    /// Whether face `f` is a hole (holes are inherited by every child face).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]).with_holes(&[0]);
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert!(r.faces(1).is_hole(3));
    /// ```
    pub fn is_hole(&self, f: usize) -> bool {
        self.holes.get(f).copied().unwrap_or(false)
    }
    /// The face-vertex indices of all faces, face after face.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.faces(0).vertices(), &[0, 1, 2]);
    /// ```
    pub fn vertices(&self) -> &'a [u32] {
        self.verts
    }
    /// The faces in order, as vertex slices.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.faces(0).iter().count(), 1);
    /// ```
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &'a [u32]> + '_ {
        (0..self.len()).map(|f| self.face(f))
    }
}

impl Refiner {
    /// Validates `descriptor` into a base level for `scheme` with `options`.
    ///
    /// # Errors
    /// A [`SubdivError`] naming the face, corner, tag or count that is wrong: indices out of
    /// range, faces with fewer than three vertices, non-triangles for Loop, NaN sharpness,
    /// holes out of range, slice lengths that disagree.
    ///
    /// As in OpenSubdiv, a vertex repeated in a face is accepted (consecutive corners give
    /// a degenerate, non-manifold edge), and creases on vertex pairs that share no edge
    /// and corners out of range are skipped and listed in [`warnings`](Self::warnings).
    ///
    /// ```
    /// use krpa_subdiv::{Refiner, SubdivError, TopologyDescriptor};
    /// use krpa_scheme::{Options, SchemeKind};
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]).with_creases(&[[0, 1]], &[f32::NAN]);
    /// let e = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap_err();
    /// assert_eq!(e, SubdivError::NanSharpness { what: "crease", index: 0 });
    /// ```
    pub fn new(
        scheme: SchemeKind,
        options: Options,
        descriptor: &TopologyDescriptor<'_>,
    ) -> Result<Self, SubdivError> {
        let (base, warnings) = Level::from_descriptor(scheme, &options, descriptor)?;
        Ok(Self {
            scheme,
            options,
            order: VertexOrder::default(),
            budget: DEFAULT_MEMORY_BUDGET,
            levels: vec![base],
            tail: None,
            refinements: Vec::new(),
            warnings,
        })
    }

    /// The tags of the descriptor that were ignored (see [`TopologyWarning`]).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]).with_corners(&[5], &[2.0]);
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    /// assert_eq!(r.warnings().len(), 1);
    /// ```
    pub fn warnings(&self) -> &[TopologyWarning] {
        &self.warnings
    }

    /// Sets the order of child vertices for levels refined from now on.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
    /// r.set_vertex_order(VertexOrder::FacesFirst);
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).face_child_vertex(0), Some(0));
    /// assert_eq!(r.refinement(0).vertex_child_vertex(0), 5);
    /// ```
    pub fn set_vertex_order(&mut self, order: VertexOrder) {
        self.order = order;
    }

    /// Sets the memory budget: refining a level whose topology is estimated above `bytes`
    /// fails with [`SubdivError::MemoryBudget`] before anything is allocated.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
    /// r.set_memory_budget(10_000);
    /// let e = r.refine_uniform(6).unwrap_err();
    /// assert!(matches!(e, SubdivError::MemoryBudget { level: 3, .. }));
    /// assert_eq!(r.num_levels(), 3); // levels 1 and 2 were made
    /// ```
    pub fn set_memory_budget(&mut self, bytes: usize) {
        self.budget = bytes;
    }

    /// The scheme.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.scheme(), SchemeKind::Loop);
    /// ```
    pub fn scheme(&self) -> SchemeKind {
        self.scheme
    }
    /// The options.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.options(), Options::default());
    /// ```
    pub fn options(&self) -> Options {
        self.options
    }
    /// Number of levels (the base level counts).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.num_levels(), 1);
    /// ```
    pub fn num_levels(&self) -> usize {
        self.levels.len() + usize::from(self.tail.is_some())
    }
    /// Level `i` (0 is the base), with all its relations. Panics if `i >= num_levels()`,
    /// like slice indexing.
    ///
    /// The newest level is refined with its faces and vertex rules only (all that
    /// [`faces`](Self::faces) and [`PrimvarRefiner`](crate::PrimvarRefiner) need); its other
    /// relations, sharpness and tags are built here on the first call, by the same index
    /// arithmetic, and kept.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.level(0).num_faces(), 1);
    /// ```
    pub fn level(&self, i: usize) -> &Level {
        match &self.tail {
            Some(t) if i == self.levels.len() => t.full.get_or_init(|| self.build_tail()),
            _ => &self.levels[i],
        }
    }
    /// All levels, each with all its relations (see [`level`](Self::level)).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(r.levels().len(), 1);
    /// ```
    pub fn levels(&self) -> impl ExactSizeIterator<Item = &Level> + '_ {
        (0..self.num_levels()).map(|i| self.level(i))
    }
    /// The faces of level `i`, without building the level's other relations. Panics if
    /// `i >= num_levels()`.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// r.refine_uniform(2).unwrap();
    /// assert_eq!(r.faces(2).len(), 16);
    /// assert_eq!(r.faces(2).face(15), r.level(2).face_vertices(15));
    /// ```
    pub fn faces(&self, i: usize) -> Faces<'_> {
        match &self.tail {
            Some(t) if i == self.levels.len() => Faces {
                offsets: None,
                size: t.size,
                verts: &t.verts,
                holes: &t.holes,
            },
            _ => {
                let l = &self.levels[i];
                Faces {
                    offsets: Some(&l.face_offsets),
                    size: 0,
                    verts: &l.face_verts,
                    holes: &l.face_holes,
                }
            }
        }
    }
    /// Number of vertices of level `i`, without building the level's relations. Panics if
    /// `i >= num_levels()`.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.num_vertices(1), 6);
    /// ```
    pub fn num_vertices(&self, i: usize) -> usize {
        match &self.tail {
            Some(t) if i == self.levels.len() => t.num_vertices,
            _ => self.levels[i].num_vertices(),
        }
    }
    /// The vertex rules of level `i` (what the interpolation into that level needs of it).
    pub(crate) fn vertex_rules(&self, i: usize) -> &[Rule] {
        match &self.tail {
            Some(t) if i == self.levels.len() && !t.rules.is_empty() => &t.rules,
            _ => &self.level(i).vert_rules,
        }
    }
    /// The full newest level, from its parent.
    fn build_tail(&self) -> Level {
        match (self.levels.last(), self.refinements.last()) {
            (Some(p), Some(r)) => full_child(p, r, &Crease::new(self.options), None),
            _ => Level::default(),
        }
    }
    /// The step from level `i` to level `i + 1`. Panics if that step was not made.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).edge_child_vertex(0), 3);
    /// ```
    pub fn refinement(&self, i: usize) -> &Refinement {
        &self.refinements[i]
    }

    /// The counts and topology bytes of levels `0..=levels` (a prediction for levels not
    /// refined yet, by the arithmetic of [`refine_uniform`](Self::refine_uniform)): what a
    /// caller needs to check a run against its own memory budget before refining. The
    /// list stops early at a level equal to the one before it (nothing grows any more, as
    /// in a mesh without faces or with counts saturated at `usize::MAX`): every later
    /// level is that one.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
    /// let e = r.estimate(3);
    /// assert_eq!(e.len(), 4);
    /// assert_eq!(e[3].faces, 64);
    /// r.refine_uniform(3).unwrap();
    /// assert_eq!(r.level(3).num_edges(), e[3].edges);
    /// assert_eq!(r.level(3).num_vertices(), e[3].vertices);
    /// ```
    pub fn estimate(&self, levels: usize) -> Vec<LevelEstimate> {
        let split = self.scheme.split();
        let mut out: Vec<LevelEstimate> = Vec::new();
        for i in 0..=levels {
            let e = if i < self.levels.len() {
                let l = &self.levels[i];
                LevelEstimate::of(
                    l.num_vertices(),
                    l.num_edges(),
                    l.num_faces(),
                    l.num_face_vertices(),
                )
            } else {
                match out.last() {
                    Some(p) => p.child(split),
                    None => LevelEstimate::default(),
                }
            };
            // A level equal to its parent (an empty mesh, or counts saturated at
            // usize::MAX): every later one is the same.
            let repeated = out.last() == Some(&e);
            out.push(e);
            if repeated {
                break;
            }
        }
        out
    }

    /// Refines uniformly until there are `levels + 1` levels, keeping any already made.
    ///
    /// # Errors
    /// [`SubdivError::MemoryBudget`] when a level would exceed the budget,
    /// [`SubdivError::TooLarge`] when it would need more than 32-bit indices; the levels
    /// made before stay.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// r.refine_uniform(3).unwrap();
    /// assert_eq!(r.level(3).num_faces(), 64);
    /// ```
    pub fn refine_uniform(&mut self, levels: usize) -> Result<(), SubdivError> {
        // No level is smaller than the newest one: asking for more levels than the budget
        // can hold even at that size (`usize::MAX` levels of an empty mesh) fails at once.
        let more = levels.saturating_add(1).saturating_sub(self.num_levels());
        if more > 0 {
            let newest = match (&self.tail, self.levels.last()) {
                (Some(t), _) => {
                    let nc = t.verts.len();
                    Level::estimate_bytes(t.num_vertices, 0, nc / t.size.max(1), nc)
                }
                (None, Some(l)) => Level::estimate_bytes(
                    l.num_vertices(),
                    l.num_edges(),
                    l.num_faces(),
                    l.num_face_vertices(),
                ),
                (None, None) => 0,
            };
            let per_level = core::mem::size_of::<Level>() + core::mem::size_of::<Refinement>();
            if let Some(estimated) =
                crate::polymesh::levels_over_budget(more, per_level + newest, self.budget)
            {
                return Err(SubdivError::MemoryBudget {
                    level: levels,
                    estimated,
                    budget: self.budget,
                });
            }
        }
        while self.num_levels() <= levels {
            self.refine_once()?;
        }
        Ok(())
    }

    fn refine_once(&mut self) -> Result<(), SubdivError> {
        if let Some(t) = self.tail.take() {
            // `levels` and `refinements` still end with the tail's parent and step; the
            // tail's faces and rules move into the full level.
            let Tail {
                verts, rules, full, ..
            } = *t;
            let full = match (
                full.into_inner(),
                self.levels.last(),
                self.refinements.last(),
            ) {
                (Some(l), _, _) => l,
                (None, Some(p), Some(r)) => {
                    full_child(p, r, &Crease::new(self.options), Some((verts, rules)))
                }
                (None, _, _) => Level::default(),
            };
            self.levels.push(full);
        }
        let li = self.levels.len();
        let Some(p) = self.levels.last() else {
            return Ok(());
        };
        let split = self.scheme.split();
        let (nv, ne, nf, nc) = (
            p.num_vertices(),
            p.num_edges(),
            p.num_faces(),
            p.num_face_vertices(),
        );
        let LevelEstimate {
            vertices: cv,
            edges: ce,
            faces: cf,
            corners: cc,
            bytes: est,
        } = LevelEstimate::of(nv, ne, nf, nc).child(split);
        if est > self.budget {
            return Err(SubdivError::MemoryBudget {
                level: li,
                estimated: est,
                budget: self.budget,
            });
        }
        for (n, what) in [
            (cv, "vertices"),
            (ce, "edges"),
            (cf, "faces"),
            (cc, "corners"),
        ] {
            if n >= u32::MAX as usize {
                return Err(SubdivError::TooLarge { level: li, what });
            }
        }
        let r = Refinement {
            split,
            order: self.order,
            parent_vertices: nv as u32,
            parent_edges: ne as u32,
            parent_faces: nf as u32,
            parent_corners: nc as u32,
        };
        let crease = Crease::new(self.options);
        let (size, verts) = match split {
            Split::ToQuads => (4, quad_faces(p, &r)),
            Split::ToTriangles => (3, triangle_faces(p, &r)),
        };
        let holes = if p.face_holes.iter().any(|&h| h) {
            child_holes(p, &r)
        } else {
            Vec::new()
        };
        let rules = rules_from_parent(p, &r, &crease, cv).unwrap_or_default();
        let tail = Tail {
            num_vertices: cv,
            size,
            verts,
            holes,
            full: OnceLock::new(),
            rules,
        };
        if tail.rules.is_empty() {
            // Degenerate edges: the rules come from the full level.
            let _ = tail.full.set(full_child(p, &r, &crease, None));
        }
        self.tail = Some(Box::new(tail));
        self.refinements.push(r);
        Ok(())
    }
}

/// The full child level of `p` under `r`: faces, every relation, sharpness, tags and rules
/// (`reuse`: the faces and rules a reduced level already holds).
fn full_child(
    p: &Level,
    r: &Refinement,
    crease: &Crease,
    reuse: Option<(Vec<u32>, Vec<Rule>)>,
) -> Level {
    let nc = p.num_face_vertices();
    let (nv, ne, nf) = (p.num_vertices(), p.num_edges(), p.num_faces());
    let (cv, ce, cf, cc) = match r.split {
        Split::ToQuads => (nv + nf + ne, 2 * ne + nc, nc, 4 * nc),
        Split::ToTriangles => (nv + ne, 2 * ne + 3 * nf, 4 * nf, 12 * nf),
    };
    let (faces, rules) = match reuse {
        Some((f, r)) => (Some(f), Some(r)),
        None => (None, None),
    };
    let mut child = child_level(p, r, [cv, ce, cf, cc], faces);
    child.inherit_non_manifold(p, r);
    subdivide_sharpness(p, &mut child, r, crease, rules);
    child
}

/// The half of edge `e` at vertex `v`; `leading` when the face runs along `e` from `v`
/// (which decides for a degenerate edge, as in OpenSubdiv's quad and triangle splits).
#[inline]
fn half_at(p: &Level, r: &Refinement, e: usize, v: u32, leading: bool) -> u32 {
    let [a, b] = r.edge_child_edges(e);
    let [e0, e1] = p.edge_verts[e];
    if (e0 != e1 && e0 == v) || (e0 == e1 && leading) {
        a as u32
    } else {
        b as u32
    }
}

#[inline(never)]
fn split_quads(
    p: &Level,
    r: &Refinement,
    cv: usize,
    ce: usize,
    cc: usize,
    faces: Option<Vec<u32>>,
) -> Level {
    let nf = p.num_faces();
    let face_verts = faces.unwrap_or_else(|| quad_faces(p, r));
    debug_assert_eq!(face_verts.len(), cc);
    let mut face_edges = vec![0u32; cc];
    let mut face_holes = Vec::with_capacity(p.face_verts.len());
    let mut edge_verts = vec![[0u32; 2]; ce];
    for f in 0..nf {
        let s = p.face_offsets[f] as usize;
        let n = p.face_offsets[f + 1] as usize - s;
        let fv = r.fv(f) as u32;
        let hole = p.face_holes[f];
        for j in 0..n {
            let c = s + j;
            let jp = if j == 0 { n - 1 } else { j - 1 };
            let v = p.face_verts[c];
            let en = p.face_edges[c] as usize;
            let ep = p.face_edges[s + jp] as usize;
            let edges = [
                half_at(p, r, en, v, true),
                c as u32,
                (s + jp) as u32,
                half_at(p, r, ep, v, false),
            ];
            let out = 4 * c;
            face_edges[out..out + 4].copy_from_slice(&rotated(edges, if n == 4 { j } else { 0 }));
            edge_verts[c] = [fv, r.edge_child_vertex(en) as u32];
            face_holes.push(hole);
        }
    }
    let face_offsets = (0..=p.face_verts.len() as u32).map(|c| 4 * c).collect();
    for (e, &[a, b]) in p.edge_verts.iter().enumerate() {
        let [h0, h1] = r.edge_child_edges(e);
        let m = r.edge_child_vertex(e) as u32;
        edge_verts[h0] = [m, r.vertex_child_vertex(a as usize) as u32];
        edge_verts[h1] = [m, r.vertex_child_vertex(b as usize) as u32];
    }
    Level {
        num_vertices: cv,
        face_offsets,
        face_verts,
        face_edges,
        face_holes,
        edge_verts,
        ..Level::default()
    }
}

#[inline(never)]
fn split_triangles(
    p: &Level,
    r: &Refinement,
    cv: usize,
    ce: usize,
    cf: usize,
    faces: Option<Vec<u32>>,
) -> Level {
    let nf = p.num_faces();
    let face_offsets: Vec<u32> = (0..=cf as u32).map(|i| 3 * i).collect();
    let face_verts = faces.unwrap_or_else(|| triangle_faces(p, r));
    debug_assert_eq!(face_verts.len(), 3 * cf);
    let mut face_edges = vec![0u32; 3 * cf];
    let mut face_holes = Vec::with_capacity(cf);
    let mut edge_verts = vec![[0u32; 2]; ce];
    for f in 0..nf {
        let s = p.face_offsets[f] as usize;
        let pv = [p.face_verts[s], p.face_verts[s + 1], p.face_verts[s + 2]];
        let pe = [
            p.face_edges[s] as usize,
            p.face_edges[s + 1] as usize,
            p.face_edges[s + 2] as usize,
        ];
        let (_, ev) = triangle_points(p, r, f);
        // Interior edge j separates corner triangle j from the middle one.
        let ie = [3 * f as u32, 3 * f as u32 + 1, 3 * f as u32 + 2];
        edge_verts[ie[0] as usize] = [ev[0], ev[2]];
        edge_verts[ie[1] as usize] = [ev[1], ev[0]];
        edge_verts[ie[2] as usize] = [ev[2], ev[1]];
        let h = |k: usize, v: usize| half_at(p, r, pe[k], pv[v], k == v);
        let edges = [
            [h(0, 0), ie[0], h(2, 0)],
            [h(0, 1), h(1, 1), ie[1]],
            [ie[2], h(1, 2), h(2, 2)],
            [ie[2], ie[0], ie[1]],
        ];
        for (k, fe) in edges.iter().enumerate() {
            let o = 3 * (4 * f + k);
            face_edges[o..o + 3].copy_from_slice(fe);
            face_holes.push(p.face_holes[f]);
        }
    }
    for (e, &[a, b]) in p.edge_verts.iter().enumerate() {
        let [h0, h1] = r.edge_child_edges(e);
        let m = r.edge_child_vertex(e) as u32;
        edge_verts[h0] = [m, r.vertex_child_vertex(a as usize) as u32];
        edge_verts[h1] = [m, r.vertex_child_vertex(b as usize) as u32];
    }
    Level {
        num_vertices: cv,
        face_offsets,
        face_verts,
        face_edges,
        face_holes,
        edge_verts,
        ..Level::default()
    }
}

/// `q` rotated right by `rot`: entry `k` goes to slot `(k + rot) % 4`.
#[inline]
fn rotated(q: [u32; 4], rot: usize) -> [u32; 4] {
    let r = rot & 3;
    core::array::from_fn(|i| q[(i + 4 - r) & 3])
}

/// The vertex points of triangle `f`'s corners and the edge points of its edges.
#[inline]
fn triangle_points(p: &Level, r: &Refinement, f: usize) -> ([u32; 3], [u32; 3]) {
    let s = p.face_offsets[f] as usize;
    let vv = core::array::from_fn(|k| r.vertex_child_vertex(p.face_verts[s + k] as usize) as u32);
    let ev = core::array::from_fn(|k| r.edge_child_vertex(p.face_edges[s + k] as usize) as u32);
    (vv, ev)
}

/// The child triangles of a triangle: the corner triangles, then the middle one.
#[inline]
fn triangle_children(vv: [u32; 3], ev: [u32; 3]) -> [[u32; 3]; 4] {
    [
        [vv[0], ev[0], ev[2]],
        [ev[0], vv[1], ev[1]],
        [ev[2], ev[1], vv[2]],
        [ev[1], ev[2], ev[0]],
    ]
}

/// The face-vertex indices of the quad split of `p`: the child quad of corner `j` of an
/// `n`-gon holds the corner's vertex point, the edge points of its leading and trailing
/// edges and the face point, in that order from slot 0 (for a quad, from slot `j`, as in
/// OpenSubdiv); the quad of corner `c` is at `4 c`.
#[inline(never)]
fn quad_faces(p: &Level, r: &Refinement) -> Vec<u32> {
    let (vb, fb, eb) = r.bases();
    let mut out = vec![0u32; 4 * p.face_verts.len()];
    let bound = |f: usize| 4 * p.face_offsets[f] as usize;
    for_ranges(&mut out, p.num_faces(), bound, |faces, out| {
        let mut o = 0;
        for f in faces {
            let c = range(&p.face_offsets, f);
            let (vs, es) = (&p.face_verts[c.clone()], &p.face_edges[c]);
            let fv = fb + f as u32;
            if let (Ok(v), Ok(e)) = (<&[u32; 4]>::try_from(vs), <&[u32; 4]>::try_from(es)) {
                let v = v.map(|x| vb + x);
                let e = e.map(|x| eb + x);
                out[o..o + 16].copy_from_slice(&[
                    v[0], e[0], fv, e[3], //
                    e[0], v[1], e[1], fv, //
                    fv, e[1], v[2], e[2], //
                    e[3], fv, e[2], v[3],
                ]);
                o += 16;
            } else {
                let n = vs.len();
                for j in 0..n {
                    let jp = if j == 0 { n - 1 } else { j - 1 };
                    out[o..o + 4].copy_from_slice(&[vb + vs[j], eb + es[j], fv, eb + es[jp]]);
                    o += 4;
                }
            }
        }
    });
    out
}

/// The face-vertex indices of the triangle split of `p`, as [`split_triangles`] orders them.
#[inline(never)]
fn triangle_faces(p: &Level, r: &Refinement) -> Vec<u32> {
    let mut out = vec![0u32; 12 * p.num_faces()];
    for_ranges(
        &mut out,
        p.num_faces(),
        |f| 12 * f,
        |faces, out| {
            for (k, f) in faces.enumerate() {
                let (vv, ev) = triangle_points(p, r, f);
                for (i, t) in triangle_children(vv, ev).iter().enumerate() {
                    out[12 * k + 3 * i..12 * k + 3 * i + 3].copy_from_slice(t);
                }
            }
        },
    );
    out
}

/// The hole flags of the child faces (each child inherits its parent's).
fn child_holes(p: &Level, r: &Refinement) -> Vec<bool> {
    let mut out = Vec::new();
    for f in 0..p.num_faces() {
        let n = range(&p.face_offsets, f).len();
        let k = r.face_child_faces(f, 0, n).len();
        out.extend(core::iter::repeat_n(p.face_holes[f], k));
    }
    out
}

/// The rules of the `cv` child vertices of `p`, from the parent alone
/// (`Vtr::Refinement::subdivideVertexSharpness` and the tags that follow): a face point is
/// smooth; an edge point has the parent edge's two halves as its only possibly sharp edges;
/// a vertex point has the halves at it of the parent vertex's edges and the decayed vertex
/// sharpness. `None` when `p` has a degenerate edge (both halves at one vertex), whose rules
/// come from the child's own relations.
#[inline(never)]
fn rules_from_parent(p: &Level, r: &Refinement, crease: &Crease, cv: usize) -> Option<Vec<Rule>> {
    if p.edge_verts.iter().any(|&[a, b]| a == b) {
        return None;
    }
    let mut rules = crate::par::filled(&Rule::Smooth, cv);
    let (vb, _, eb) = r.bases();
    let (vb, eb) = (vb as usize, eb as usize);
    let (nv, ne) = (p.num_vertices(), p.num_edges());
    // The children of vertices and of edges are two disjoint runs (face points stay smooth).
    let (vr, er) = if vb < eb {
        let (a, b) = rules.split_at_mut(eb);
        (&mut a[vb..vb + nv], &mut b[..ne])
    } else {
        let (a, b) = rules.split_at_mut(vb);
        (&mut b[..nv], &mut a[eb..eb + ne])
    };
    join(
        || {
            for_chunks(er, |start, out| {
                let mut around = Vec::new();
                for (i, rule) in out.iter_mut().enumerate() {
                    let e = start + i;
                    let s = p.edge_sharpness[e];
                    if s <= 0.0 {
                        continue;
                    }
                    let sharp = p.edge_verts[e]
                        .iter()
                        .filter(|&&v| {
                            is_sharp(half_sharpness(p, crease, s, v as usize, &mut around))
                        })
                        .count();
                    *rule = crease.vertex_rule(0.0, sharp);
                }
            })
        },
        || {
            for_chunks(vr, |start, out| {
                let (mut parent, mut child) = (Vec::new(), Vec::new());
                for (i, rule) in out.iter_mut().enumerate() {
                    let v = start + i;
                    // Sharpness only decays: a smooth parent vertex (no sharp edge, not sharp
                    // itself) has a smooth child.
                    if p.vert_rules[v] == Rule::Smooth {
                        continue;
                    }
                    let edges = p.vertex_edges(v);
                    let sharp = if crease.is_uniform() {
                        edges
                            .iter()
                            .filter(|&&e| {
                                is_sharp(crease.subdivide_uniform(p.edge_sharpness[e as usize]))
                            })
                            .count()
                    } else {
                        parent.clear();
                        parent.extend(edges.iter().map(|&e| p.edge_sharpness[e as usize]));
                        child.clear();
                        child.resize(parent.len(), 0.0);
                        crease.subdivide_edges_around_vertex(&parent, &mut child);
                        child.iter().filter(|&&x| is_sharp(x)).count()
                    };
                    let vs = crease.subdivide_vertex(p.vert_sharpness[v]);
                    *rule = crease.vertex_rule(vs, sharp);
                }
            })
        },
    );
    Some(rules)
}

/// The child sharpness of the half at vertex `v` of an edge of sharpness `s > 0`
/// (`around` is scratch for Chaikin's neighbourhood).
#[inline]
fn half_sharpness(p: &Level, crease: &Crease, s: f32, v: usize, around: &mut Vec<f32>) -> f32 {
    if crease.is_uniform() {
        crease.subdivide_uniform(s)
    } else {
        around.clear();
        around.extend(
            p.vertex_edges(v)
                .iter()
                .map(|&x| p.edge_sharpness[x as usize]),
        );
        crease.subdivide_edge_at_vertex(s, around)
    }
}

/// Child sharpness (`Vtr::Refinement::subdivideEdgeSharpness` / `subdivideVertexSharpness`)
/// and rules.
#[inline(never)]
fn subdivide_sharpness(
    p: &Level,
    c: &mut Level,
    r: &Refinement,
    crease: &Crease,
    rules: Option<Vec<Rule>>,
) {
    c.edge_sharpness = vec![0.0; c.num_edges()];
    let mut around = Vec::new();
    for (e, ev) in p.edge_verts.iter().enumerate() {
        let s = p.edge_sharpness[e];
        if s <= 0.0 {
            continue;
        }
        let halves = r.edge_child_edges(e);
        for k in 0..2 {
            c.edge_sharpness[halves[k]] = half_sharpness(p, crease, s, ev[k] as usize, &mut around);
        }
    }
    c.vert_sharpness = vec![0.0; c.num_vertices()];
    for v in 0..p.num_vertices() {
        c.vert_sharpness[r.vertex_child_vertex(v)] = crease.subdivide_vertex(p.vert_sharpness[v]);
    }
    match rules
        .filter(|x| x.len() == c.num_vertices())
        .or_else(|| rules_from_parent(p, r, crease, c.num_vertices()))
    {
        Some(rules) => c.vert_rules = rules,
        None => c.compute_rules(crease),
    }
}

/// Builds a refiner and refines it (a shorthand for tests and examples).
///
/// ```
/// use krpa_subdiv::{refine, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// let r = refine(SchemeKind::Bilinear, Options::default(), &TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]), 2).unwrap();
/// assert_eq!(r.level(2).num_faces(), 16);
/// ```
///
/// # Errors
/// As [`Refiner::new`] and [`Refiner::refine_uniform`].
pub fn refine(
    scheme: SchemeKind,
    options: Options,
    descriptor: &TopologyDescriptor<'_>,
    levels: usize,
) -> Result<Refiner, SubdivError> {
    let mut r = Refiner::new(scheme, options, descriptor)?;
    r.refine_uniform(levels)?;
    Ok(r)
}

/// Slot of entry `k` (0: the corner's vertex, 1: the leading edge point, 2: the face point,
/// 3: the trailing edge point) in the child quad of corner `j` of an `n`-gon: quads of a
/// quad are rotated so that child `j` starts at the parent's corner `j`, as in OpenSubdiv.
#[inline]
fn quad_slot(k: usize, j: usize, n: usize) -> u16 {
    (if n == 4 { (k + j) & 3 } else { k }) as u16
}

/// Sorts the `(face, local)` incidences `faces[r]`, `locals[r]` (a handful) by face, then
/// local index: the index order [`Level::complete`] produces.
#[inline]
fn sort_incidences(faces: &mut [u32], locals: &mut [u16]) {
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
struct EdgeRelations {
    offsets: Vec<u32>,
    faces: Vec<u32>,
    locals: Vec<u16>,
    tags: Vec<u8>,
}

/// Vertex-face and vertex-edge relations and vertex tags of a child level, with the child
/// vertices still to finish as [`Level::complete`] would (vertex, start-face hint).
struct VertexRelations {
    face_offsets: Vec<u32>,
    faces: Vec<u32>,
    locals: Vec<u16>,
    edge_offsets: Vec<u32>,
    edges: Vec<u32>,
    tags: Vec<u8>,
    max_valence: usize,
    unusual: Vec<(u32, u32)>,
}

/// The child level of `p`: its faces and edges (`split`), then its edge-face, vertex-face and
/// vertex-edge relations and tags by index arithmetic (the three parts independently, in
/// parallel with the `rayon` feature).
///
/// The relations equal what [`Level::complete`] derives with OpenSubdiv's start faces (the
/// child of a vertex starts at the child of the vertex's first face, a face point at the
/// face's child 0, an edge point at the child of its first face at the edge's second end)
/// and OpenSubdiv's order of the two faces of a face-point edge: every manifold neighbourhood
/// is written directly in its counter-clockwise order; the rare others (non-manifold edges,
/// an edge used twice by one face) are listed in index order and finished as `complete`
/// finishes them.
#[inline(never)]
fn child_level(p: &Level, r: &Refinement, counts: [usize; 4], faces: Option<Vec<u32>>) -> Level {
    let [cv, ce, cf, cc] = counts;
    let quads = r.split == Split::ToQuads;
    let (mut c, (er, vr)) = join(
        || {
            if quads {
                split_quads(p, r, cv, ce, cc, faces)
            } else {
                split_triangles(p, r, cv, ce, cf, faces)
            }
        },
        || {
            join(
                || {
                    if quads {
                        quad_child_edges(p, r, ce)
                    } else {
                        triangle_child_edges(p, r, ce)
                    }
                },
                || {
                    if quads {
                        quad_child_vertices(p, r, cv)
                    } else {
                        triangle_child_vertices(p, r, cv)
                    }
                },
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

/// The edge half of [`child_level`]'s derivation for the quad split.
#[inline(never)]
fn quad_child_edges(p: &Level, r: &Refinement, cne: usize) -> EdgeRelations {
    let nc = p.face_verts.len();
    let nf = p.num_faces();
    // Edge-faces: two per face-point edge, then each half of a parent edge has the parent
    // edge's faces (one child face each).
    let nef = 2 * nc + 2 * p.edge_faces.len();
    let mut eoff = Vec::with_capacity(cne + 1);
    let mut efaces = vec![0u32; nef];
    let mut elocal = vec![0u16; nef];
    for f in 0..nf {
        let s = p.face_offsets[f] as usize;
        let n = p.face_offsets[f + 1] as usize - s;
        for j in 0..n {
            let ci = s + j;
            let j1 = if j + 1 == n { 0 } else { j + 1 };
            efaces[2 * ci] = ci as u32;
            elocal[2 * ci] = quad_slot(1, j, n);
            efaces[2 * ci + 1] = (s + j1) as u32;
            elocal[2 * ci + 1] = quad_slot(2, j1, n);
        }
    }
    for ci in 0..nc {
        eoff.push(2 * ci as u32);
    }
    // Parent edge `e`'s corner `j` in face `f`: the child quads at its two ends.
    let ends = |f: usize, j: usize| {
        let s = p.face_offsets[f] as usize;
        let n = p.face_offsets[f + 1] as usize - s;
        let j1 = if j + 1 == n { 0 } else { j + 1 };
        (
            ((s + j) as u32, quad_slot(0, j, n)),
            ((s + j1) as u32, quad_slot(3, j1, n)),
        )
    };
    edge_halves(p, r, cne, 2 * nc, (eoff, efaces, elocal), ends)
}

/// The edge-face relations of the two halves of every parent edge (each half has one child
/// face per face of the parent edge), appended after the `interior` entries of the edges
/// inside parent faces; `ends(f, j)` gives the child face and corner at the edge's start
/// and end for its incidence as corner `j` of face `f`. Also the tags of the halves.
fn edge_halves(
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
fn child_vertex_offsets(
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

/// The vertex half of [`quad_child_edges`]'s derivation.
#[inline(never)]
fn quad_child_vertices(p: &Level, r: &Refinement, cv: usize) -> VertexRelations {
    let ne = p.num_edges();
    let nf = p.num_faces();
    let np = p.num_vertices();
    let half = |e: usize, v: u32| half_of(p, r, e, v);

    // Per child vertex: a face point has the face's corners as faces and edges, an edge
    // point two faces and one edge per parent face plus the two halves.
    let (voff, veoff, max_valence) =
        child_vertex_offsets(p, r, cv, Some(|n| (n, n)), |m| (2 * m, 2 + m));
    let mut vfaces = vec![0u32; voff[cv] as usize];
    let mut vlocal = vec![0u16; voff[cv] as usize];
    let mut vedges = vec![0u32; veoff[cv] as usize];
    let mut vtags = vec![0u8; cv];
    let (vb, fb, eb) = r.bases();
    let [rv, rf, re] = carve(
        [
            vb as usize..vb as usize + np,
            fb as usize..fb as usize + nf,
            eb as usize..eb as usize + ne,
        ],
        (&voff, &veoff),
        (&mut vfaces, &mut vlocal, &mut vedges, &mut vtags),
    );
    // Child vertices to finish as `complete` does, with their start hints.
    let (unusual_v, (unusual_e, ())) = join(
        || {
            let mut unusual = Vec::new();
            let o = rv;
            for v in 0..np {
                let x = r.vertex_child_vertex(v);
                let fo = voff[x] as usize - o.fo0;
                for (i, k) in range(&p.vert_face_offsets, v).enumerate() {
                    let f = p.vert_faces[k] as usize;
                    let j = p.vert_face_local[k] as usize;
                    let s = p.face_offsets[f] as usize;
                    let n = p.face_offsets[f + 1] as usize - s;
                    o.faces[fo + i] = (s + j) as u32;
                    o.locals[fo + i] = quad_slot(0, j, n);
                }
                let eo = veoff[x] as usize - o.eo0;
                for (i, k) in range(&p.vert_edge_offsets, v).enumerate() {
                    o.edges[eo + i] = half(p.vert_edges[k] as usize, v as u32);
                }
                // A manifold vertex's children keep its fan in the same order; a
                // non-manifold one (listed in index order, which the children keep too) is
                // re-examined.
                o.tags[x - o.x0] = p.vert_tags[v];
                if p.vert_tags[v] & NON_MANIFOLD != 0 {
                    let hint = match (p.vertex_faces(v).first(), p.vertex_face_corners(v).first()) {
                        (Some(&f), Some(&j)) => p.face_offsets[f as usize] + u32::from(j),
                        _ => u32::MAX,
                    };
                    unusual.push((x as u32, hint));
                }
            }
            unusual
        },
        || {
            join(
                || {
                    let mut unusual = Vec::new();
                    let mut o = re;
                    for e in 0..ne {
                        edge_child_vertex_relations(p, r, e, &voff, &veoff, &mut o, &mut unusual);
                    }
                    unusual
                },
                || {
                    let o = rf;
                    for f in 0..nf {
                        let s = p.face_offsets[f] as usize;
                        let n = p.face_offsets[f + 1] as usize - s;
                        let x = r.fv(f);
                        let fo = voff[x] as usize - o.fo0;
                        let eo = veoff[x] as usize - o.eo0;
                        for j in 0..n {
                            o.faces[fo + j] = (s + j) as u32;
                            o.locals[fo + j] = quad_slot(2, j, n);
                            o.edges[eo + j] = (s + if j == 0 { n - 1 } else { j - 1 }) as u32;
                        }
                    }
                },
            )
        },
    );
    let mut unusual = unusual_v;
    unusual.extend(unusual_e);
    VertexRelations {
        face_offsets: voff,
        faces: vfaces,
        locals: vlocal,
        edge_offsets: veoff,
        edges: vedges,
        tags: vtags,
        max_valence: max_valence as usize,
        unusual,
    }
}

/// The child edge of parent edge `e` at its end `v` (the second half when `v` is not the
/// first end).
#[inline]
fn half_of(p: &Level, r: &Refinement, e: usize, v: u32) -> u32 {
    let [a, b] = r.edge_child_edges(e);
    (if p.edge_verts[e][0] == v { a } else { b }) as u32
}

/// The relations of the child vertex of parent edge `e` in the quad split, written into
/// its region `o` of the child arrays (`unusual` collects the vertices to finish).
#[inline]
fn edge_child_vertex_relations(
    p: &Level,
    r: &Refinement,
    e: usize,
    voff: &[u32],
    veoff: &[u32],
    o: &mut Region<'_>,
    unusual: &mut Vec<(u32, u32)>,
) {
    let half = |e: usize, v: u32| half_of(p, r, e, v);
    let x = r.edge_child_vertex(e);
    let fo = voff[x] as usize - o.fo0;
    let eo = veoff[x] as usize - o.eo0;
    let pr = range(&p.edge_face_offsets, e);
    let tag = p.edge_tags[e];
    let corner = |k: usize| {
        let f = p.edge_faces[k] as usize;
        let j = p.edge_face_local[k] as usize;
        let s = p.face_offsets[f] as usize;
        let n = p.face_offsets[f + 1] as usize - s;
        let j1 = if j + 1 == n { 0 } else { j + 1 };
        (f, s, n, j, j1)
    };
    let [h0, h1] = r.edge_child_edges(e);
    if pr.len() == 2 && tag == 0 && p.edge_faces[pr.start] != p.edge_faces[pr.start + 1] {
        let (_, s, n, j, j1) = corner(pr.start);
        let (_, t, m, k, k1) = corner(pr.start + 1);
        let w = p.face_verts[s + j1];
        let u = p.face_verts[s + j];
        o.faces[fo..fo + 4].copy_from_slice(&[
            (s + j1) as u32,
            (s + j) as u32,
            (t + k1) as u32,
            (t + k) as u32,
        ]);
        o.locals[fo..fo + 4].copy_from_slice(&[
            quad_slot(3, j1, n),
            quad_slot(1, j, n),
            quad_slot(3, k1, m),
            quad_slot(1, k, m),
        ]);
        o.edges[eo..eo + 4].copy_from_slice(&[
            half(e, w),
            (s + j) as u32,
            half(e, u),
            (t + k) as u32,
        ]);
    } else if pr.len() == 1 && tag == BOUNDARY {
        let (_, s, n, j, j1) = corner(pr.start);
        o.faces[fo..fo + 2].copy_from_slice(&[(s + j1) as u32, (s + j) as u32]);
        o.locals[fo..fo + 2].copy_from_slice(&[quad_slot(3, j1, n), quad_slot(1, j, n)]);
        o.edges[eo..eo + 3].copy_from_slice(&[
            half(e, p.face_verts[s + j1]),
            (s + j) as u32,
            half(e, p.face_verts[s + j]),
        ]);
        o.tags[x - o.x0] = BOUNDARY;
    } else {
        // Index order: faces by (face, local), edges by index (face-point edges first).
        let m = pr.len();
        for (i, k) in pr.clone().enumerate() {
            let (_, s, n, j, j1) = corner(k);
            o.faces[fo + 2 * i] = (s + j) as u32;
            o.locals[fo + 2 * i] = quad_slot(1, j, n);
            o.faces[fo + 2 * i + 1] = (s + j1) as u32;
            o.locals[fo + 2 * i + 1] = quad_slot(3, j1, n);
            o.edges[eo + i] = (s + j) as u32;
        }
        sort_incidences(&mut o.faces[fo..fo + 2 * m], &mut o.locals[fo..fo + 2 * m]);
        o.edges[eo..eo + m].sort_unstable();
        o.edges[eo + m] = h0 as u32;
        o.edges[eo + m + 1] = h1 as u32;
        let hint = if m > 0 {
            let (_, s, _, _, j1) = corner(pr.start);
            (s + j1) as u32
        } else {
            u32::MAX
        };
        unusual.push((x as u32, hint));
    }
}

/// The part of the child vertex arrays that belongs to one run of child vertices (the
/// children of the parent vertices, faces or edges): `x0` is its first child vertex, `fo0`
/// and `eo0` its first vertex-face and vertex-edge entries.
struct Region<'a> {
    x0: usize,
    fo0: usize,
    eo0: usize,
    faces: &'a mut [u32],
    locals: &'a mut [u16],
    edges: &'a mut [u32],
    tags: &'a mut [u8],
}

/// Cuts the child vertex arrays into the regions of the three runs `runs` of child
/// vertices (disjoint, together covering every child vertex, in any order).
fn carve<'a>(
    runs: [core::ops::Range<usize>; 3],
    offsets: (&[u32], &[u32]),
    arrays: (&'a mut [u32], &'a mut [u16], &'a mut [u32], &'a mut [u8]),
) -> [Region<'a>; 3] {
    let (voff, veoff) = offsets;
    let (mut faces, mut locals, mut edges, mut tags) = arrays;
    let mut order = [0usize, 1, 2];
    order.sort_by_key(|&k| runs[k].start);
    let mut out: [Option<Region<'a>>; 3] = [None, None, None];
    for k in order {
        let run = &runs[k];
        let nf = (voff[run.end] - voff[run.start]) as usize;
        let ne = (veoff[run.end] - veoff[run.start]) as usize;
        let (f, rf) = core::mem::take(&mut faces).split_at_mut(nf);
        let (l, rl) = core::mem::take(&mut locals).split_at_mut(nf);
        let (e, re) = core::mem::take(&mut edges).split_at_mut(ne);
        let (t, rt) = core::mem::take(&mut tags).split_at_mut(run.len());
        (faces, locals, edges, tags) = (rf, rl, re, rt);
        out[k] = Some(Region {
            x0: run.start,
            fo0: voff[run.start] as usize,
            eo0: veoff[run.start] as usize,
            faces: f,
            locals: l,
            edges: e,
            tags: t,
        });
    }
    out.map(|o| {
        o.unwrap_or(Region {
            x0: 0,
            fo0: 0,
            eo0: 0,
            faces: &mut [],
            locals: &mut [],
            edges: &mut [],
            tags: &mut [],
        })
    })
}

/// As [`quad_child_edges`] for the triangle split: child face `4 f + k` (corner
/// triangles, then the middle one), interior edges `3 f + k`.
#[inline(never)]
fn triangle_child_edges(p: &Level, r: &Refinement, cne: usize) -> EdgeRelations {
    let nf = p.num_faces();
    let next = |j: usize| if j == 2 { 0 } else { j + 1 };
    // Edge-faces: interior edge 3 f + k lies in corner triangle k and the middle one.
    let nef = 6 * nf + 2 * p.edge_faces.len();
    let mut eoff = Vec::with_capacity(cne + 1);
    let mut efaces = vec![0u32; nef];
    let mut elocal = vec![0u16; nef];
    const INTERIOR_LOCAL: [u16; 3] = [1, 2, 0];
    for f in 0..nf {
        for k in 0..3 {
            let i = 3 * f + k;
            efaces[2 * i] = (4 * f + k) as u32;
            efaces[2 * i + 1] = (4 * f + 3) as u32;
            elocal[2 * i] = INTERIOR_LOCAL[k];
            elocal[2 * i + 1] = INTERIOR_LOCAL[k];
        }
    }
    for i in 0..3 * nf {
        eoff.push(2 * i as u32);
    }
    // Parent edge `e`'s corner `j` in face `f`: the corner triangles at its two ends.
    let ends = |f: usize, j: usize| {
        (
            ((4 * f + j) as u32, j as u16),
            ((4 * f + next(j)) as u32, j as u16),
        )
    };
    edge_halves(p, r, cne, 6 * nf, (eoff, efaces, elocal), ends)
}

/// The vertex half of [`triangle_child_edges`]'s derivation.
#[inline(never)]
fn triangle_child_vertices(p: &Level, r: &Refinement, cv: usize) -> VertexRelations {
    let ne = p.num_edges();
    let np = p.num_vertices();
    let half = |e: usize, v: u32| half_of(p, r, e, v);
    let next = |j: usize| if j == 2 { 0 } else { j + 1 };

    // Per child vertex: an edge point has three faces and two edges per parent face plus
    // the two halves; the triangle split has no face points.
    let (voff, veoff, max_valence) =
        child_vertex_offsets(p, r, cv, None::<fn(u32) -> (u32, u32)>, |m| {
            (3 * m, 2 + 2 * m)
        });
    let mut vfaces = vec![0u32; voff[cv] as usize];
    let mut vlocal = vec![0u16; voff[cv] as usize];
    let mut vedges = vec![0u32; veoff[cv] as usize];
    let mut vtags = vec![0u8; cv];
    let mut unusual: Vec<(u32, u32)> = Vec::new();
    for v in 0..np {
        let x = r.vertex_child_vertex(v);
        let fo = voff[x] as usize;
        for (i, k) in range(&p.vert_face_offsets, v).enumerate() {
            let f = p.vert_faces[k] as usize;
            let j = p.vert_face_local[k] as usize;
            vfaces[fo + i] = (4 * f + j) as u32;
            vlocal[fo + i] = j as u16;
        }
        let eo = veoff[x] as usize;
        for (i, k) in range(&p.vert_edge_offsets, v).enumerate() {
            vedges[eo + i] = half(p.vert_edges[k] as usize, v as u32);
        }
        vtags[x] = p.vert_tags[v];
        if p.vert_tags[v] & NON_MANIFOLD != 0 {
            let hint = match (p.vertex_faces(v).first(), p.vertex_face_corners(v).first()) {
                (Some(&f), Some(&j)) => 4 * f + u32::from(j),
                _ => u32::MAX,
            };
            unusual.push((x as u32, hint));
        }
    }
    for e in 0..ne {
        let x = r.edge_child_vertex(e);
        let fo = voff[x] as usize;
        let eo = veoff[x] as usize;
        let pr = range(&p.edge_face_offsets, e);
        let tag = p.edge_tags[e];
        let corner = |k: usize| {
            let f = p.edge_faces[k] as usize;
            let j = p.edge_face_local[k] as usize;
            (f, j, p.face_offsets[f] as usize)
        };
        let [h0, h1] = r.edge_child_edges(e);
        let fan = |f: usize, j: usize| {
            (
                [
                    (4 * f + next(j)) as u32,
                    (4 * f + 3) as u32,
                    (4 * f + j) as u32,
                ],
                [j as u16, next(next(j)) as u16, next(j) as u16],
                [(3 * f + next(j)) as u32, (3 * f + j) as u32],
            )
        };
        if pr.len() == 2 && tag == 0 && p.edge_faces[pr.start] != p.edge_faces[pr.start + 1] {
            let (f, j, s) = corner(pr.start);
            let (g, k, _) = corner(pr.start + 1);
            let (u, w) = (p.face_verts[s + j], p.face_verts[s + next(j)]);
            let (fa, la, ea) = fan(f, j);
            let (fb, lb, eb) = fan(g, k);
            vfaces[fo..fo + 3].copy_from_slice(&fa);
            vfaces[fo + 3..fo + 6].copy_from_slice(&fb);
            vlocal[fo..fo + 3].copy_from_slice(&la);
            vlocal[fo + 3..fo + 6].copy_from_slice(&lb);
            vedges[eo..eo + 6].copy_from_slice(&[
                half(e, w),
                ea[0],
                ea[1],
                half(e, u),
                eb[0],
                eb[1],
            ]);
        } else if pr.len() == 1 && tag == BOUNDARY {
            let (f, j, s) = corner(pr.start);
            let (u, w) = (p.face_verts[s + j], p.face_verts[s + next(j)]);
            let (fa, la, ea) = fan(f, j);
            vfaces[fo..fo + 3].copy_from_slice(&fa);
            vlocal[fo..fo + 3].copy_from_slice(&la);
            vedges[eo..eo + 4].copy_from_slice(&[half(e, w), ea[0], ea[1], half(e, u)]);
            vtags[x] = BOUNDARY;
        } else {
            let m = pr.len();
            for (i, k) in pr.clone().enumerate() {
                let (f, j, _) = corner(k);
                let (fa, la, ea) = fan(f, j);
                vfaces[fo + 3 * i..fo + 3 * i + 3].copy_from_slice(&fa);
                vlocal[fo + 3 * i..fo + 3 * i + 3].copy_from_slice(&la);
                vedges[eo + 2 * i..eo + 2 * i + 2].copy_from_slice(&ea);
            }
            sort_incidences(&mut vfaces[fo..fo + 3 * m], &mut vlocal[fo..fo + 3 * m]);
            vedges[eo..eo + 2 * m].sort_unstable();
            vedges[eo + 2 * m] = h0 as u32;
            vedges[eo + 2 * m + 1] = h1 as u32;
            let hint = if m > 0 {
                let (f, j, _) = corner(pr.start);
                (4 * f + next(j)) as u32
            } else {
                u32::MAX
            };
            unusual.push((x as u32, hint));
        }
    }
    VertexRelations {
        face_offsets: voff,
        faces: vfaces,
        locals: vlocal,
        edge_offsets: veoff,
        edges: vedges,
        tags: vtags,
        max_valence: max_valence as usize,
        unusual,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use krpa_scheme::{BoundaryInterpolation, CreasingMethod};

    /// The rules derived from the parent alone (used for the newest level and for every
    /// full level) equal the rules counted on the child's own relations, on every
    /// OpenSubdiv regression shape under both creasing methods and every boundary mode.
    #[test]
    fn rules_from_the_parent_equal_rules_from_the_child() {
        let shapes = krpa_testkit::data::osd_shapes().expect("osd-shapes");
        let mut compared = 0;
        for shape in &shapes {
            let scheme = match shape.scheme {
                Some(ffi_ref::Scheme::Loop) => SchemeKind::Loop,
                Some(ffi_ref::Scheme::Bilinear) => SchemeKind::Bilinear,
                _ => SchemeKind::CatmullClark,
            };
            let soup = &shape.soup;
            let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
            let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
            let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
            let ks: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
            let d =
                TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
                    .with_creases(&creases, &cs)
                    .with_corners(&corners, &ks)
                    .with_holes(&soup.holes);
            for creasing in [CreasingMethod::Uniform, CreasingMethod::Chaikin] {
                for boundary in [
                    BoundaryInterpolation::None,
                    BoundaryInterpolation::EdgeOnly,
                    BoundaryInterpolation::EdgeAndCorner,
                ] {
                    let o = Options::default()
                        .with_creasing(creasing)
                        .with_boundary(boundary);
                    let Ok(mut r) = Refiner::new(scheme, o, &d) else {
                        continue;
                    };
                    r.refine_uniform(2).expect("refines");
                    let crease = Crease::new(o);
                    let lazy = r.vertex_rules(2).to_vec();
                    for l in 1..=2 {
                        let mut own = r.level(l).clone();
                        own.compute_rules(&crease);
                        assert_eq!(
                            r.level(l).vert_rules,
                            own.vert_rules,
                            "{} {o:?} level {l}",
                            shape.name
                        );
                    }
                    assert_eq!(lazy, r.level(2).vert_rules, "{} {o:?}", shape.name);
                    compared += 1;
                }
            }
        }
        assert!(compared >= 600, "{compared}");
    }
}
