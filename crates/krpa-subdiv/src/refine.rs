//! Uniform refinement: the one refinement loop and the [`Refiner`] API. The child levels are
//! written by the scheme's topology split (`crate::split`); sharpness and rules follow the
//! parent-to-child maps of [`Refinement`] and do not depend on the split.

use crate::level::range;
use crate::sharpness::rules_from_parent;
use crate::{Level, SubdivError, TopologyDescriptor, TopologyWarning, split};
use krpa_scheme::{Crease, Options, Rule, SchemeKind, Split};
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
    /// The parent level's index.
    level: u32,
}

impl Refinement {
    /// The split of the step.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let mut r = Refiner::new(SchemeKind::Sqrt3, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// assert_eq!(r.refinement(0).split(), Split::Sqrt3);
    /// ```
    pub fn split(&self) -> Split {
        self.split
    }
    /// Whether a sqrt(3) step trisects the boundary edges: the steps that make the even
    /// levels (Kobbelt 2000, section 4).
    #[inline]
    pub(crate) fn trisects(&self) -> bool {
        self.split == Split::Sqrt3 && self.level % 2 == 1
    }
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
            // No halves: the maps of these splits are not index arithmetic.
            Split::Sqrt3 | Split::Dual | Split::MidEdge => return [0, 0],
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
            Split::Sqrt3 | Split::Dual | Split::MidEdge => 0..0,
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
        split::of(split).child_counts(self)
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
    /// Per refinement, the weight table of the schemes whose weights go through one.
    tables: Vec<Option<split::weights::WeightTable>>,
    warnings: Vec<TopologyWarning>,
}

/// The newest level of a [`Refiner`] as refinement leaves it: its faces and the rules of its
/// vertices (all that the faces and the primvars of the level need), with the full
/// [`Level`] built the first time something asks for it (OpenSubdiv builds the same reduced
/// last level unless `fullTopologyInLastLevel` is set, but can never complete it).
#[derive(Clone, Debug)]
struct Tail {
    num_vertices: usize,
    /// Vertices per face, when every child face has the same size.
    size: usize,
    /// The face offsets when the sizes differ (the dual splits); empty otherwise.
    offsets: Vec<u32>,
    verts: Vec<u32>,
    /// Empty when no face is a hole.
    holes: Vec<bool>,
    /// Empty when the rules could not be derived from the parent alone (degenerate edges):
    /// then the full level is built at once; also empty for the splits that write only
    /// faces (sqrt(3), dual, mid-edge), whose rules come with the full level.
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
        split::check_defined(scheme, &base, descriptor)?;
        Ok(Self {
            scheme,
            options,
            order: VertexOrder::default(),
            budget: DEFAULT_MEMORY_BUDGET,
            levels: vec![base],
            tail: None,
            refinements: Vec::new(),
            tables: Vec::new(),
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
            Some(t) if i == self.levels.len() => t.full.get_or_init(|| self.build_tail(t)),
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
                offsets: (!t.offsets.is_empty()).then_some(&t.offsets[..]),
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
    /// The full newest level `t`, from its parent.
    fn build_tail(&self, t: &Tail) -> Level {
        match (self.levels.last(), self.refinements.last()) {
            (Some(p), Some(r)) => {
                let input = step_input(self.scheme, self.options, p, r);
                if split::indexed(r.split).is_some() {
                    full_child(&input, None)
                } else {
                    child_from_tail(&input, t)
                }
            }
            _ => Level::default(),
        }
    }
    /// The weight table of the step from level `i` to level `i + 1`, for the schemes whose
    /// weights go through one.
    pub(crate) fn weight_table(&self, i: usize) -> Option<&split::weights::WeightTable> {
        self.tables.get(i).and_then(Option::as_ref)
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
        // The newest level of a split that writes only faces holds no edges: its counts come
        // from its full level (built here if nothing asked for it yet), not from the bound.
        let made = if split::indexed(split).is_some() {
            self.levels.len()
        } else {
            self.num_levels()
        };
        for i in 0..=levels {
            let e = if i < made {
                let l = self.level(i);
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
                    Level::estimate_bytes(t.num_vertices, 0, t.num_faces(), nc)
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
            if let Some(estimated) = levels_over_budget(more, per_level + newest, self.budget) {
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
            let mut t = *t;
            let full = match (t.full.take(), self.levels.last(), self.refinements.last()) {
                (Some(l), _, _) => l,
                (None, Some(p), Some(r)) => {
                    let input = step_input(self.scheme, self.options, p, r);
                    if split::indexed(r.split).is_some() {
                        full_child(&input, Some((t.verts, t.rules)))
                    } else {
                        child_from_tail(&input, &t)
                    }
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
            level: (li - 1) as u32,
        };
        let crease = Crease::new(self.options);
        let topology = split::of(split);
        let faces_only = topology.faces_only(&step_input(self.scheme, self.options, p, &r))?;
        if let Some(f) = faces_only {
            // A split that writes only faces: the newest level keeps them, its relations are
            // derived when asked for (`child_from_tail`). The faces are checked here, so
            // that deriving them cannot fail later.
            TopologyDescriptor::new(f.num_vertices, &f.sizes, &f.verts).check_faces()?;
            let table = crate::rules::step_table(self.scheme, p, &r, &crease);
            // The budget covers the weight table too.
            let total = est.saturating_add(table.as_ref().map_or(0, |t| t.bytes()));
            if total > self.budget {
                return Err(SubdivError::MemoryBudget {
                    level: li,
                    estimated: total,
                    budget: self.budget,
                });
            }
            let first = f.sizes.first().copied().unwrap_or(0);
            let (size, offsets) = if f.sizes.iter().all(|&n| n == first) {
                (first as usize, Vec::new())
            } else {
                let mut o = Vec::with_capacity(f.sizes.len() + 1);
                o.push(0u32);
                let mut at = 0u32;
                for &n in &f.sizes {
                    // Fits: the corner count was checked against u32 above.
                    at += n;
                    o.push(at);
                }
                (0, o)
            };
            self.tail = Some(Box::new(Tail {
                num_vertices: f.num_vertices,
                size,
                offsets,
                verts: f.verts,
                holes: f.holes,
                rules: Vec::new(),
                full: OnceLock::new(),
            }));
            self.refinements.push(r);
            self.tables.push(table);
            return Ok(());
        }
        let Some((size, verts)) = topology.reduced_faces(p, &r) else {
            // A split that builds the whole child at once.
            let child =
                topology.child_level(&step_input(self.scheme, self.options, p, &r), None)?;
            let table = crate::rules::step_table(self.scheme, p, &r, &crease);
            // The budget covers the weight table too.
            let total = est.saturating_add(table.as_ref().map_or(0, |t| t.bytes()));
            if total > self.budget {
                return Err(SubdivError::MemoryBudget {
                    level: li,
                    estimated: total,
                    budget: self.budget,
                });
            }
            self.levels.push(child);
            self.refinements.push(r);
            self.tables.push(table);
            return Ok(());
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
            offsets: Vec::new(),
            verts,
            holes,
            full: OnceLock::new(),
            rules,
        };
        if tail.rules.is_empty() {
            // Degenerate edges: the rules come from the full level.
            let _ = tail.full.set(full_child(
                &step_input(self.scheme, self.options, p, &r),
                None,
            ));
        }
        let table = crate::rules::step_table(self.scheme, p, &r, &crease);
        if let Some(t) = &table {
            // The budget covers the weight table too.
            let total = est.saturating_add(t.bytes());
            if total > self.budget {
                return Err(SubdivError::MemoryBudget {
                    level: li,
                    estimated: total,
                    budget: self.budget,
                });
            }
        }
        self.tail = Some(Box::new(tail));
        self.refinements.push(r);
        self.tables.push(table);
        Ok(())
    }
}

/// The bookkeeping bytes of `levels` levels of `per_level` bytes each, when they exceed
/// `budget` (so that a request for `usize::MAX` levels of a mesh that does not grow fails at
/// once instead of running until killed).
fn levels_over_budget(levels: usize, per_level: usize, budget: usize) -> Option<usize> {
    let bytes = levels.saturating_mul(per_level);
    (bytes > budget).then_some(bytes)
}

/// The full child level of `p` under `r` for a split with a reduced level (the quad and
/// triangle splits): faces, every relation, sharpness, tags and rules (`reuse`: the faces
/// and rules a reduced level already holds).
fn full_child(input: &split::StepInput<'_>, reuse: Option<(Vec<u32>, Vec<Rule>)>) -> Level {
    match split::indexed(input.refinement.split) {
        Some(s) => split::indexed_child(s, input, reuse),
        // Only the index-arithmetic splits leave a reduced level to complete.
        None => Level::default(),
    }
}

/// The full level of a tail made by a split that writes only faces: its relations derived
/// from the faces as for a base level.
fn child_from_tail(input: &split::StepInput<'_>, t: &Tail) -> Level {
    if let Some(l) =
        split::of(input.refinement.split).level_from_faces(input, &t.verts, t.num_vertices)
    {
        return l;
    }
    let sizes: Vec<u32> = if t.offsets.is_empty() {
        vec![t.size as u32; t.num_faces()]
    } else {
        t.offsets.windows(2).map(|w| w[1] - w[0]).collect()
    };
    // The faces passed `check_faces` when they were made and carry no tags, so deriving
    // the level cannot fail (the default is never reached).
    let mut level =
        split::child_from_faces(input, &sizes, &t.verts, t.num_vertices).unwrap_or_default();
    split::set_holes(&mut level, &t.holes);
    level
}

impl Tail {
    fn num_faces(&self) -> usize {
        if self.offsets.is_empty() {
            self.verts.len() / self.size.max(1)
        } else {
            self.offsets.len() - 1
        }
    }
}

/// The input of the split of `p` under `r`.
fn step_input<'a>(
    scheme: SchemeKind,
    options: Options,
    p: &'a Level,
    r: &'a Refinement,
) -> split::StepInput<'a> {
    let counts = split::of(r.split).child_counts(&LevelEstimate::of(
        p.num_vertices(),
        p.num_edges(),
        p.num_faces(),
        p.num_face_vertices(),
    ));
    split::StepInput {
        parent: p,
        refinement: r,
        counts,
        scheme,
        options,
    }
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
