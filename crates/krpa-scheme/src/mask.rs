//! Masks and the neighbourhood descriptions they are computed from.

use crate::{Crease, Options, Rule};

/// The weights of one refined or limit point, written by the scheme into caller-owned
/// buffers that are reused from one point to the next (no allocation once they have grown).
///
/// * `vertex`: weights of the vertices of the parent component: the face's corners for a
///   face point, the edge's two ends for an edge point, the vertex itself (one weight) for a
///   vertex point or limit point;
/// * `edge`: for a vertex, the weights of the far ends of its incident edges, in the order
///   of the neighbourhood's edges;
/// * `face`: for an edge or vertex, one weight per incident face, applied either to the
///   face's centre (the child face point, when `face_centers`) or, when not, to the vertex
///   of the face opposite the edge (Loop edge points) or opposite the vertex in a quad
///   (Catmull-Clark limit masks).
///
/// ```
/// use krpa_scheme::Mask;
/// let mut m = Mask::new();
/// m.reset(1, 2, 0, false);
/// m.vertex[0] = 0.5;
/// m.edge[1] = 0.5;
/// assert_eq!(m.sum(), 1.0);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mask {
    /// Weights of the component's own vertices.
    pub vertex: Vec<f64>,
    /// Weights of the far ends of the incident edges.
    pub edge: Vec<f64>,
    /// Weights of the incident faces (centres or opposite vertices).
    pub face: Vec<f64>,
    /// Whether `face` weights apply to face centres (else to opposite vertices).
    pub face_centers: bool,
}

impl Mask {
    /// An empty mask.
    ///
    /// ```
    /// assert!(krpa_scheme::Mask::new().vertex.is_empty());
    /// ```
    pub fn new() -> Self {
        Self::default()
    }

    /// Resizes the three weight lists to the given lengths, zero-filled, and sets the face
    /// interpretation.
    ///
    /// ```
    /// let mut m = krpa_scheme::Mask::new();
    /// m.reset(1, 3, 3, true);
    /// assert_eq!((m.vertex.len(), m.edge.len(), m.face.len()), (1, 3, 3));
    /// assert_eq!(m.sum(), 0.0);
    /// ```
    pub fn reset(&mut self, vertices: usize, edges: usize, faces: usize, face_centers: bool) {
        fn fill(v: &mut Vec<f64>, n: usize) {
            v.clear();
            v.resize(n, 0.0);
        }
        fill(&mut self.vertex, vertices);
        fill(&mut self.edge, edges);
        fill(&mut self.face, faces);
        self.face_centers = face_centers;
    }

    /// The sum of all weights: 1 for a refinement or limit-position mask, 0 for a tangent
    /// mask (both are affine, respectively vector, combinations).
    ///
    /// ```
    /// let mut m = krpa_scheme::Mask::new();
    /// m.reset(2, 0, 0, false);
    /// m.vertex.copy_from_slice(&[0.25, 0.75]);
    /// assert_eq!(m.sum(), 1.0);
    /// ```
    pub fn sum(&self) -> f64 {
        self.vertex.iter().chain(&self.edge).chain(&self.face).sum()
    }

    /// `self = self_coeff * self + other_coeff * other`, where a list missing from one mask
    /// counts as zeros (`Sdc::Scheme::LocalMask::CombineVertexVertexMasks`).
    fn blend_from(&mut self, self_coeff: f64, other: &Mask, other_coeff: f64) {
        fn mix(dst: &mut Vec<f64>, a: f64, src: &[f64], b: f64) {
            if dst.len() < src.len() {
                dst.resize(src.len(), 0.0);
            }
            for (i, d) in dst.iter_mut().enumerate() {
                let s = src.get(i).copied().unwrap_or(0.0);
                *d = a * *d + b * s;
            }
        }
        mix(&mut self.vertex, self_coeff, &other.vertex, other_coeff);
        mix(&mut self.edge, self_coeff, &other.edge, other_coeff);
        if !other.face.is_empty() {
            self.face_centers = other.face_centers;
        }
        mix(&mut self.face, self_coeff, &other.face, other_coeff);
    }
}

/// What a scheme needs to know about an edge to compute its edge point.
///
/// ```
/// use krpa_scheme::EdgeNeighborhood;
/// let e = EdgeNeighborhood::new(0.0, &[4, 4]);
/// assert_eq!(e.face_sizes.len(), 2);
/// assert_eq!(e.child_sharpness, [0.0, 0.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeNeighborhood<'a> {
    /// The edge's sharpness.
    pub sharpness: f32,
    /// The number of vertices of each incident face, in the edge's face order.
    pub face_sizes: &'a [u32],
    /// The sharpness of the two child edges (used only when the child rule is not given
    /// and the creasing is Chaikin).
    pub child_sharpness: [f32; 2],
}

impl<'a> EdgeNeighborhood<'a> {
    /// An edge of the given sharpness and incident face sizes, whose children decay
    /// uniformly.
    ///
    /// ```
    /// use krpa_scheme::EdgeNeighborhood;
    /// assert_eq!(EdgeNeighborhood::new(2.5, &[4, 3]).child_sharpness, [1.5, 1.5]);
    /// ```
    pub fn new(sharpness: f32, face_sizes: &'a [u32]) -> Self {
        let c = Crease::default().subdivide_uniform(sharpness);
        Self {
            sharpness,
            face_sizes,
            child_sharpness: [c, c],
        }
    }
}

/// What a scheme needs to know about a vertex to compute its vertex point or limit masks.
///
/// Incident edges and faces are ordered counter-clockwise around a manifold vertex, face `i`
/// lying between edges `i` and `i + 1`; a boundary vertex has one more edge than faces, its
/// first and last edges being the boundary edges (OpenSubdiv's convention).
///
/// ```
/// use krpa_scheme::VertexNeighborhood;
/// let v = VertexNeighborhood::new(4, 0.0, &[0.0; 4], &[0.0; 4]);
/// assert_eq!(v.num_edges(), 4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VertexNeighborhood<'a> {
    /// The number of incident faces.
    pub num_faces: usize,
    /// The vertex's sharpness.
    pub sharpness: f32,
    /// The sharpness of each incident edge.
    pub edge_sharpness: &'a [f32],
    /// The sharpness of the child of each incident edge at this vertex (after one step).
    pub child_edge_sharpness: &'a [f32],
}

impl<'a> VertexNeighborhood<'a> {
    /// A vertex with `num_faces` faces, its sharpness, and the sharpness of its edges before
    /// and after one step (see [`Crease::subdivide_edges_around_vertex`]).
    ///
    /// ```
    /// use krpa_scheme::VertexNeighborhood;
    /// let v = VertexNeighborhood::new(3, 0.0, &[10.0, 0.0, 0.0, 10.0], &[10.0, 0.0, 0.0, 10.0]);
    /// assert_eq!((v.num_faces, v.num_edges()), (3, 4));
    /// ```
    pub fn new(
        num_faces: usize,
        sharpness: f32,
        edge_sharpness: &'a [f32],
        child_edge_sharpness: &'a [f32],
    ) -> Self {
        Self {
            num_faces,
            sharpness,
            edge_sharpness,
            child_edge_sharpness,
        }
    }
    /// The number of incident edges.
    ///
    /// ```
    /// use krpa_scheme::VertexNeighborhood;
    /// assert_eq!(VertexNeighborhood::new(1, 0.0, &[10.0, 10.0], &[10.0, 10.0]).num_edges(), 2);
    /// ```
    pub fn num_edges(&self) -> usize {
        self.edge_sharpness.len()
    }
}

/// How a scheme splits faces: the topology of one uniform refinement step (krpa-subdiv's
/// `split` modules implement one split each).
///
/// ```
/// use krpa_scheme::{CatmullClark, Loop, Scheme, SchemeKind, Split};
/// assert_eq!(CatmullClark::SPLIT, Split::ToQuads);
/// assert_eq!(Loop::SPLIT, Split::ToTriangles);
/// assert_eq!(SchemeKind::DooSabin.split(), Split::Dual);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Split {
    /// An n-gon becomes n quads around a new face point (Catmull-Clark, bilinear, Kobbelt).
    ToQuads,
    /// A triangle becomes four triangles (no face points; Loop, butterfly).
    ToTriangles,
    /// Kobbelt's sqrt(3) split: a point per triangle, every interior edge flipped to join
    /// the points of its two triangles; on the boundary, every second step trisects the
    /// boundary edges (Kobbelt 2000, section 4).
    Sqrt3,
    /// The dual split of Doo-Sabin: a child vertex per face corner, a child face per face
    /// (its corners' points), per interior edge (a quad) and per interior vertex.
    Dual,
    /// The mid-edge split of Peters and Reif: a child vertex per edge, a child face per face
    /// (its edges' points) and per interior vertex.
    MidEdge,
}

/// The schemes of krpa, for run-time selection, with their capabilities.
///
/// The first three are OpenSubdiv's (their rules are the [`Scheme`] impls of this crate);
/// the others take their weights from the functions of [`crate::Sqrt3`], [`crate::DooSabin`],
/// [`crate::Butterfly`], [`crate::MidEdge`] and [`crate::Kobbelt`].
///
/// ```
/// use krpa_scheme::{CatmullClark, Scheme, SchemeKind};
/// assert_eq!(CatmullClark::KIND, SchemeKind::CatmullClark);
/// assert_eq!(SchemeKind::Loop.regular_face_size(), 3);
/// assert_eq!(SchemeKind::ALL.len(), 9);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SchemeKind {
    /// [`crate::Bilinear`].
    Bilinear,
    /// [`crate::CatmullClark`].
    CatmullClark,
    /// [`crate::Loop`].
    Loop,
    /// Kobbelt's sqrt(3) scheme ([`crate::Sqrt3`]; triangles).
    Sqrt3,
    /// Doo and Sabin's dual quadratic scheme ([`crate::DooSabin`]; any polygons).
    DooSabin,
    /// The modified butterfly of Zorin, Schroeder and Sweldens ([`crate::Butterfly`];
    /// triangles, interpolating).
    Butterfly,
    /// Peters and Reif's mid-edge scheme ([`crate::MidEdge`]; any polygons).
    MidEdge,
    /// Kobbelt's interpolatory quad scheme ([`crate::Kobbelt`]; quads, interpolating).
    Kobbelt,
    /// The interpolating sqrt(3) scheme of Labsik and Greiner
    /// ([`crate::InterpolatingSqrt3`]; closed triangle meshes, the sqrt(3) split).
    InterpolatingSqrt3,
}

impl SchemeKind {
    /// Every scheme, OpenSubdiv's first.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::SchemeKind::ALL[0], krpa_scheme::SchemeKind::Bilinear);
    /// ```
    pub const ALL: [SchemeKind; 9] = [
        Self::Bilinear,
        Self::CatmullClark,
        Self::Loop,
        Self::Sqrt3,
        Self::DooSabin,
        Self::Butterfly,
        Self::MidEdge,
        Self::Kobbelt,
        Self::InterpolatingSqrt3,
    ];

    /// The name used in error messages ("Catmull-Clark", "Loop", "bilinear", "sqrt3",
    /// "Doo-Sabin", "butterfly", "mid-edge", "Kobbelt", "interpolating sqrt3").
    ///
    /// ```
    /// assert_eq!(krpa_scheme::SchemeKind::Kobbelt.name(), "Kobbelt");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Bilinear => "bilinear",
            Self::CatmullClark => "Catmull-Clark",
            Self::Loop => "Loop",
            Self::Sqrt3 => "sqrt3",
            Self::DooSabin => "Doo-Sabin",
            Self::Butterfly => "butterfly",
            Self::MidEdge => "mid-edge",
            Self::Kobbelt => "Kobbelt",
            Self::InterpolatingSqrt3 => "interpolating sqrt3",
        }
    }

    /// The split of the scheme.
    ///
    /// ```
    /// use krpa_scheme::{SchemeKind, Split};
    /// assert_eq!(SchemeKind::Bilinear.split(), Split::ToQuads);
    /// assert_eq!(SchemeKind::Butterfly.split(), Split::ToTriangles);
    /// assert_eq!(SchemeKind::MidEdge.split(), Split::MidEdge);
    /// ```
    pub fn split(self) -> Split {
        match self {
            Self::Bilinear | Self::CatmullClark | Self::Kobbelt => Split::ToQuads,
            Self::Loop | Self::Butterfly => Split::ToTriangles,
            Self::Sqrt3 | Self::InterpolatingSqrt3 => Split::Sqrt3,
            Self::DooSabin => Split::Dual,
            Self::MidEdge => Split::MidEdge,
        }
    }
    /// The size of a regular face: 3 for the triangle schemes (Loop, sqrt(3), butterfly),
    /// 4 for the others (the dual schemes are regular on quad nets).
    ///
    /// ```
    /// assert_eq!(krpa_scheme::SchemeKind::CatmullClark.regular_face_size(), 4);
    /// assert_eq!(krpa_scheme::SchemeKind::Sqrt3.regular_face_size(), 3);
    /// ```
    pub fn regular_face_size(self) -> usize {
        match self {
            Self::Loop | Self::Sqrt3 | Self::Butterfly | Self::InterpolatingSqrt3 => 3,
            _ => 4,
        }
    }
    /// The one face size the scheme's rules are defined for, if it has one: triangles for
    /// Loop, sqrt(3) and butterfly, quads for Kobbelt; `None` for the schemes that take any
    /// polygon (Catmull-Clark, bilinear, Doo-Sabin, mid-edge).
    ///
    /// ```
    /// use krpa_scheme::SchemeKind;
    /// assert_eq!(SchemeKind::Kobbelt.required_face_size(), Some(4));
    /// assert_eq!(SchemeKind::DooSabin.required_face_size(), None);
    /// ```
    pub fn required_face_size(self) -> Option<usize> {
        match self {
            Self::Loop | Self::Sqrt3 | Self::Butterfly | Self::InterpolatingSqrt3 => Some(3),
            Self::Kobbelt => Some(4),
            _ => None,
        }
    }
    /// Whether the scheme is one of OpenSubdiv's (Catmull-Clark, Loop, bilinear): its
    /// rules are a [`Scheme`] impl and OpenSubdiv is its test oracle.
    ///
    /// ```
    /// assert!(krpa_scheme::SchemeKind::Loop.is_opensubdiv());
    /// assert!(!krpa_scheme::SchemeKind::Sqrt3.is_opensubdiv());
    /// ```
    pub fn is_opensubdiv(self) -> bool {
        matches!(self, Self::Bilinear | Self::CatmullClark | Self::Loop)
    }
    /// Whether the scheme interpolates: every vertex keeps its position in every later
    /// level, so each level's points lie on the limit surface (bilinear, butterfly,
    /// Kobbelt, interpolating sqrt(3)).
    ///
    /// ```
    /// use krpa_scheme::SchemeKind;
    /// assert!(SchemeKind::Butterfly.is_interpolating());
    /// assert!(!SchemeKind::CatmullClark.is_interpolating());
    /// ```
    pub fn is_interpolating(self) -> bool {
        matches!(
            self,
            Self::Bilinear | Self::Butterfly | Self::Kobbelt | Self::InterpolatingSqrt3
        )
    }
    /// Whether krpa builds limit positions at the vertices of a level (krpa-subdiv's
    /// `PrimvarRefiner::limit`, `StencilTable::limit`): every scheme, from its limit masks
    /// (OpenSubdiv's three; sqrt(3) by Kobbelt's rule in the interior, pulled back through
    /// the step at odd levels next to a boundary, and the ternary cubic B-spline's on the
    /// boundary; the interpolating schemes, whose points are on the limit; the dual schemes,
    /// Doo-Sabin and mid-edge, by the limit point of the face a vertex's children make one
    /// level down). The dual schemes also have limit points at faces
    /// ([`limit_at_faces`](Self::limit_at_faces)). Some configurations have no rule (a
    /// typed error naming the vertex: e.g. a dual scheme's boundary vertices).
    ///
    /// ```
    /// use krpa_scheme::SchemeKind;
    /// assert!(SchemeKind::Sqrt3.has_limit());
    /// assert!(SchemeKind::DooSabin.has_limit());
    /// ```
    pub fn has_limit(self) -> bool {
        true
    }
    /// Whether the scheme's limit points belong to the faces of a level (krpa-subdiv's
    /// `PrimvarRefiner::face_limit`): the dual schemes, Doo-Sabin and mid-edge, where each
    /// face's child face (the same index one level down) shrinks to a point of the limit
    /// surface, the centroid of the face's corners.
    ///
    /// ```
    /// use krpa_scheme::SchemeKind;
    /// assert!(SchemeKind::MidEdge.limit_at_faces());
    /// assert!(!SchemeKind::Loop.limit_at_faces());
    /// ```
    pub fn limit_at_faces(self) -> bool {
        matches!(self, Self::DooSabin | Self::MidEdge)
    }
    /// Whether the scheme takes sharp and semi-sharp creases and corners (OpenSubdiv's
    /// decay and blend): OpenSubdiv's three (which also take holes and the boundary modes),
    /// sqrt(3) (a crease refined as Kobbelt's boundary: kept in odd steps, trisected by the
    /// ternary cubic B-spline rule in even ones; see
    /// [`CurveRule::TernaryCubicBSpline`](crate::CurveRule::TernaryCubicBSpline)), and the
    /// modified butterfly and Kobbelt's quad scheme with the four-point rule along creases
    /// ([`CurveRule::FourPoint`](crate::CurveRule::FourPoint)), Doo-Sabin and mid-edge with
    /// Chaikin's rule ([`CurveRule::QuadraticBSpline`](crate::CurveRule::QuadraticBSpline)).
    /// Interpolating sqrt(3) takes none yet.
    ///
    /// ```
    /// use krpa_scheme::SchemeKind;
    /// assert!(SchemeKind::CatmullClark.supports_creases());
    /// assert!(SchemeKind::Sqrt3.supports_creases());
    /// assert!(SchemeKind::Butterfly.supports_creases());
    /// assert!(SchemeKind::Kobbelt.supports_creases());
    /// assert!(SchemeKind::DooSabin.supports_creases());
    /// assert!(SchemeKind::MidEdge.supports_creases());
    /// assert!(SchemeKind::InterpolatingSqrt3.supports_creases());
    /// ```
    pub fn supports_creases(self) -> bool {
        self.is_opensubdiv()
            || matches!(
                self,
                Self::Sqrt3
                    | Self::Butterfly
                    | Self::Kobbelt
                    | Self::DooSabin
                    | Self::MidEdge
                    | Self::InterpolatingSqrt3
            )
    }
    /// The size of the neighbourhood that influences a point: 0 for bilinear, 1 otherwise.
    /// With boundary interpolation `None`, faces on the boundary become holes only when it
    /// is non-zero.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::SchemeKind::Bilinear.neighborhood(), 0);
    /// ```
    pub fn neighborhood(self) -> usize {
        match self {
            Self::Bilinear => 0,
            _ => 1,
        }
    }
}

/// A subdivision scheme: its topological split and its masks (OpenSubdiv's `Sdc::Scheme`).
///
/// The required methods assign the elementary masks of one rule each; the provided methods
/// choose and blend them from the crease rules: [`edge_vertex_mask`](Self::edge_vertex_mask)
/// blends crease and smooth masks by the edge's sharpness when a semi-sharp edge decays to
/// smooth, [`vertex_vertex_mask`](Self::vertex_vertex_mask) blends the parent and child rule
/// masks by [`Crease::fractional_weight`].
pub trait Scheme: Copy + Default + Send + Sync + 'static {
    /// Run-time tag.
    const KIND: SchemeKind;
    /// Face split.
    const SPLIT: Split;
    /// Size of a regular face.
    const REGULAR_FACE_SIZE: usize;
    /// Valence of a regular interior vertex.
    const REGULAR_VALENCE: usize;

    /// The smooth edge-point mask.
    fn smooth_edge_mask(options: &Options, edge: &EdgeNeighborhood<'_>, mask: &mut Mask);
    /// The crease vertex-point mask; `ends` are the indices of the two crease edges.
    fn crease_vertex_mask(vertex: &VertexNeighborhood<'_>, mask: &mut Mask, ends: [usize; 2]);
    /// The smooth vertex-point mask (also used for darts).
    fn smooth_vertex_mask(vertex: &VertexNeighborhood<'_>, mask: &mut Mask);
    /// Limit position of a smooth (or dart) vertex.
    fn smooth_limit_mask(vertex: &VertexNeighborhood<'_>, mask: &mut Mask);
    /// Limit position of a crease vertex.
    fn crease_limit_mask(vertex: &VertexNeighborhood<'_>, mask: &mut Mask, ends: [usize; 2]);
    /// Limit tangents of a smooth (or dart) vertex.
    fn smooth_tangent_masks(vertex: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask);
    /// Limit tangents of a crease vertex: `t1` along the crease (towards edge `ends[0]`),
    /// `t2` across the faces between `ends[0]` and `ends[1]`.
    fn crease_tangent_masks(
        vertex: &VertexNeighborhood<'_>,
        t1: &mut Mask,
        t2: &mut Mask,
        ends: [usize; 2],
    );
    /// Limit tangents of a corner vertex.
    fn corner_tangent_masks(vertex: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask);

    /// The smooth vertex-point mask under `options`: [`smooth_vertex_mask`](Self::smooth_vertex_mask)
    /// for every scheme whose smooth rule has no option; [`crate::Loop`] reads
    /// [`Options::loop_weights`]. Refinement calls this one.
    ///
    /// ```
    /// use krpa_scheme::{Loop, LoopWeights, Mask, Options, Scheme, VertexNeighborhood};
    /// let (mut m, v) = (Mask::new(), VertexNeighborhood::new(4, 0.0, &[0.0; 4], &[0.0; 4]));
    /// Loop::smooth_vertex_mask_with(&Options::default().with_loop_weights(LoopWeights::Warren), &v, &mut m);
    /// assert_eq!(m.edge, vec![3.0 / 32.0; 4]);
    /// assert_eq!(m.vertex, vec![1.0 - 4.0 * 3.0 / 32.0]);
    /// ```
    fn smooth_vertex_mask_with(
        options: &Options,
        vertex: &VertexNeighborhood<'_>,
        mask: &mut Mask,
    ) {
        let _ = options;
        Self::smooth_vertex_mask(vertex, mask);
    }

    /// The smooth limit-position mask under `options`, the limit of
    /// [`smooth_vertex_mask_with`](Self::smooth_vertex_mask_with): by default
    /// [`smooth_limit_mask`](Self::smooth_limit_mask).
    ///
    /// ```
    /// use krpa_scheme::{Loop, LoopWeights, Mask, Options, Scheme, VertexNeighborhood};
    /// let (mut m, v) = (Mask::new(), VertexNeighborhood::new(4, 0.0, &[0.0; 4], &[0.0; 4]));
    /// Loop::smooth_limit_mask_with(&Options::default().with_loop_weights(LoopWeights::Warren), &v, &mut m);
    /// // chi = 1 / (n + 3 / (8 beta)) = 1 / (4 + 4) with beta = 3/32.
    /// assert_eq!(m.edge, vec![0.125; 4]);
    /// assert_eq!(m.vertex, vec![0.5]);
    /// ```
    fn smooth_limit_mask_with(options: &Options, vertex: &VertexNeighborhood<'_>, mask: &mut Mask) {
        let _ = options;
        Self::smooth_limit_mask(vertex, mask);
    }

    /// The face-point mask: the centroid, `1/n` on each of the `n` corners.
    ///
    /// ```
    /// use krpa_scheme::{CatmullClark, Mask, Scheme};
    /// let mut m = Mask::new();
    /// CatmullClark::face_vertex_mask(5, &mut m);
    /// assert_eq!(m.vertex, vec![0.2; 5]);
    /// ```
    fn face_vertex_mask(face_size: usize, mask: &mut Mask) {
        mask.reset(face_size, 0, 0, false);
        let w = 1.0 / face_size as f64;
        mask.vertex.fill(w);
    }

    /// The crease edge-point mask: the midpoint.
    ///
    /// ```
    /// use krpa_scheme::{EdgeNeighborhood, Loop, Mask, Scheme};
    /// let mut m = Mask::new();
    /// Loop::crease_edge_mask(&EdgeNeighborhood::new(10.0, &[3]), &mut m);
    /// assert_eq!(m.vertex, vec![0.5, 0.5]);
    /// ```
    fn crease_edge_mask(_edge: &EdgeNeighborhood<'_>, mask: &mut Mask) {
        mask.reset(2, 0, 0, false);
        mask.vertex[0] = 0.5;
        mask.vertex[1] = 0.5;
    }

    /// The corner mask: the vertex itself.
    ///
    /// ```
    /// use krpa_scheme::{Loop, Mask, Scheme, VertexNeighborhood};
    /// let mut m = Mask::new();
    /// Loop::corner_vertex_mask(&VertexNeighborhood::new(1, 10.0, &[10.0; 2], &[10.0; 2]), &mut m);
    /// assert_eq!(m.vertex, vec![1.0]);
    /// ```
    fn corner_vertex_mask(_vertex: &VertexNeighborhood<'_>, mask: &mut Mask) {
        mask.reset(1, 0, 0, false);
        mask.vertex[0] = 1.0;
    }

    /// The edge-point mask for `parent` and `child` rules (`None` when not known: they are
    /// then derived from the sharpness), as `Sdc::Scheme::ComputeEdgeVertexMask`:
    ///
    /// * a smooth parent edge: the smooth mask;
    /// * a child crease (both child edges sharp): the midpoint;
    /// * otherwise the edge decays to smooth in this step and the mask is
    ///   `s * crease + (1 - s) * smooth` with `s` the edge's sharpness.
    ///
    /// ```
    /// use krpa_scheme::{CatmullClark, EdgeNeighborhood, Mask, Options, Rule, Scheme};
    /// let mut m = Mask::new();
    /// let e = EdgeNeighborhood::new(0.5, &[4, 4]);
    /// CatmullClark::edge_vertex_mask(&Options::default(), &e, &mut m, None, None);
    /// // Half way between the midpoint and the smooth rule (1/4, 1/4 | 1/4, 1/4):
    /// assert_eq!(m.vertex, vec![0.375, 0.375]);
    /// assert_eq!(m.face, vec![0.125, 0.125]);
    /// ```
    fn edge_vertex_mask(
        options: &Options,
        edge: &EdgeNeighborhood<'_>,
        mask: &mut Mask,
        parent: Option<Rule>,
        child: Option<Rule>,
    ) {
        let parent_smooth = match parent {
            Some(r) => r == Rule::Smooth,
            None => edge.sharpness <= 0.0,
        };
        if parent_smooth {
            Self::smooth_edge_mask(options, edge, mask);
            return;
        }
        if child == Some(Rule::Crease) {
            Self::crease_edge_mask(edge, mask);
            return;
        }
        if child.is_none() {
            let crease = Crease::new(*options);
            let child_is_crease = if parent == Some(Rule::Crease) || edge.sharpness >= 1.0 {
                true
            } else if crease.is_uniform() {
                false
            } else {
                edge.child_sharpness[0] > 0.0 && edge.child_sharpness[1] > 0.0
            };
            if child_is_crease {
                Self::crease_edge_mask(edge, mask);
                return;
            }
        }
        // The edge decays to smooth in this step (0 < s < 1): the scheme's crease mask (two
        // end weights) blended with its smooth mask by the one semi-sharp rule of every
        // scheme.
        Self::crease_edge_mask(edge, mask);
        let ends = [
            mask.vertex.first().copied().unwrap_or(0.0),
            mask.vertex.get(1).copied().unwrap_or(0.0),
        ];
        Self::smooth_edge_mask(options, edge, mask);
        let t = crate::semi_sharp_blend(edge.sharpness);
        crate::blend_masks(&ends, &mut mask.vertex, t);
        crate::blend_masks(&[], &mut mask.face, t);
    }

    /// The vertex-point mask for `parent` and `child` rules (`None` when not known), as
    /// `Sdc::Scheme::ComputeVertexVertexMask`: the mask of the parent rule, blended with the
    /// mask of the child rule by [`Crease::fractional_weight`] when the two differ. `scratch`
    /// is a second buffer for the child mask.
    ///
    /// ```
    /// use krpa_scheme::{CatmullClark, Mask, Options, Scheme, VertexNeighborhood};
    /// let (mut m, mut s) = (Mask::new(), Mask::new());
    /// // A valence-4 interior vertex on a crease of sharpness 0.5 through edges 0 and 2.
    /// let v = VertexNeighborhood::new(4, 0.0, &[0.5, 0.0, 0.5, 0.0], &[0.0; 4]);
    /// CatmullClark::vertex_vertex_mask(&Options::default(), &v, &mut m, &mut s, None, None);
    /// // 0.5 * crease (3/4; 1/8 on the crease edges) + 0.5 * smooth (1/2; 1/16; 1/16).
    /// assert_eq!(m.vertex, vec![0.625]);
    /// assert_eq!(m.edge, vec![0.09375, 0.03125, 0.09375, 0.03125]);
    /// assert_eq!(m.face, vec![0.03125; 4]);
    /// ```
    fn vertex_vertex_mask(
        options: &Options,
        vertex: &VertexNeighborhood<'_>,
        mask: &mut Mask,
        scratch: &mut Mask,
        parent: Option<Rule>,
        child: Option<Rule>,
    ) {
        if matches!(parent, Some(Rule::Smooth | Rule::Dart)) {
            Self::smooth_vertex_mask_with(options, vertex, mask);
            return;
        }
        let crease = Crease::new(*options);
        let child = child.or(parent);
        let parent = parent.unwrap_or_else(|| {
            crease.vertex_rule_from_edges(vertex.sharpness, vertex.edge_sharpness)
        });
        if !Self::assign_rule_mask(&crease, vertex, mask, parent, vertex.edge_sharpness) {
            return;
        }
        let child_vertex = crease.subdivide_vertex(vertex.sharpness);
        let child = child.unwrap_or_else(|| {
            crease.vertex_rule_from_edges(child_vertex, vertex.child_edge_sharpness)
        });
        if child == parent {
            return;
        }
        Self::assign_rule_mask(&crease, vertex, scratch, child, vertex.child_edge_sharpness);
        let p = f64::from(crease.fractional_weight(
            vertex.sharpness,
            child_vertex,
            vertex.edge_sharpness,
            vertex.child_edge_sharpness,
        ));
        let c = 1.0 - p;
        mask.blend_from(p, scratch, c);
    }

    /// Assigns the mask of one rule; returns `false` for smooth and dart (never blended).
    #[doc(hidden)]
    fn assign_rule_mask(
        crease: &Crease,
        vertex: &VertexNeighborhood<'_>,
        mask: &mut Mask,
        rule: Rule,
        edge_sharpness: &[f32],
    ) -> bool {
        match rule {
            Rule::Smooth | Rule::Dart => {
                Self::smooth_vertex_mask_with(&crease.options(), vertex, mask);
                false
            }
            Rule::Crease => {
                let ends = crease.sharp_edge_pair(edge_sharpness).unwrap_or([0, 0]);
                Self::crease_vertex_mask(vertex, mask, ends);
                true
            }
            Rule::Corner => {
                Self::corner_vertex_mask(vertex, mask);
                true
            }
        }
    }

    /// The limit-position mask of a vertex with the given rule.
    ///
    /// ```
    /// use krpa_scheme::{CatmullClark, Mask, Rule, Scheme, VertexNeighborhood};
    /// let mut m = Mask::new();
    /// let v = VertexNeighborhood::new(4, 0.0, &[0.0; 4], &[0.0; 4]);
    /// CatmullClark::limit_mask(&v, &mut m, Rule::Smooth);
    /// assert_eq!(m.vertex, vec![4.0 / 9.0]);
    /// assert!((m.sum() - 1.0).abs() < 1e-15);
    /// ```
    fn limit_mask(vertex: &VertexNeighborhood<'_>, mask: &mut Mask, rule: Rule) {
        Self::limit_mask_with(&Options::default(), vertex, mask, rule);
    }

    /// The limit-position mask of a vertex with the given rule under `options` (the smooth
    /// case through [`smooth_limit_mask_with`](Self::smooth_limit_mask_with)); the engine's
    /// limits call this one.
    ///
    /// ```
    /// use krpa_scheme::{Loop, LoopWeights, Mask, Options, Rule, Scheme, VertexNeighborhood};
    /// let mut m = Mask::new();
    /// let v = VertexNeighborhood::new(3, 0.0, &[0.0; 3], &[0.0; 3]);
    /// let o = Options::default().with_loop_weights(LoopWeights::Warren);
    /// Loop::limit_mask_with(&o, &v, &mut m, Rule::Smooth);
    /// // beta = 3/16 at valence 3: chi = 1 / (3 + 2) = 1/5.
    /// assert!((m.edge[0] - 0.2).abs() < 1e-16);
    /// assert!((m.sum() - 1.0).abs() < 1e-15);
    /// ```
    fn limit_mask_with(
        options: &Options,
        vertex: &VertexNeighborhood<'_>,
        mask: &mut Mask,
        rule: Rule,
    ) {
        match rule {
            Rule::Smooth | Rule::Dart => Self::smooth_limit_mask_with(options, vertex, mask),
            Rule::Crease => {
                let ends = Crease::default()
                    .sharp_edge_pair(vertex.edge_sharpness)
                    .unwrap_or([0, 0]);
                Self::crease_limit_mask(vertex, mask, ends);
            }
            Rule::Corner => Self::corner_vertex_mask(vertex, mask),
        }
    }

    /// The two limit-tangent masks of a vertex with the given rule. Tangent masks sum to 0.
    ///
    /// ```
    /// use krpa_scheme::{CatmullClark, Mask, Rule, Scheme, VertexNeighborhood};
    /// let (mut t1, mut t2) = (Mask::new(), Mask::new());
    /// let v = VertexNeighborhood::new(4, 0.0, &[0.0; 4], &[0.0; 4]);
    /// CatmullClark::tangent_masks(&v, &mut t1, &mut t2, Rule::Smooth);
    /// assert_eq!(t1.edge, vec![4.0, 0.0, -4.0, 0.0]);
    /// assert_eq!(t2.edge, vec![0.0, 4.0, 0.0, -4.0]);
    /// assert_eq!(t1.sum(), 0.0);
    /// ```
    fn tangent_masks(vertex: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask, rule: Rule) {
        match rule {
            Rule::Smooth | Rule::Dart => Self::smooth_tangent_masks(vertex, t1, t2),
            Rule::Crease => {
                let ends = Crease::default()
                    .sharp_edge_pair(vertex.edge_sharpness)
                    .unwrap_or([0, 0]);
                Self::crease_tangent_masks(vertex, t1, t2, ends);
            }
            Rule::Corner => Self::corner_tangent_masks(vertex, t1, t2),
        }
    }
}
