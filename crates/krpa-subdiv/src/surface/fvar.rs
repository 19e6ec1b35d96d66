//! Face-varying data evaluated at `(face, u, v)`, as OpenSubdiv's
//! `Bfr::SurfaceFactory::InitFaceVaryingSurface` and `Bfr::Surface::Evaluate` do it: the
//! limit surface of the channel's own topology.

use super::eval::{EvalError, LimitPoint, LimitSurface, subface_udim};
use crate::{FVarChannel, Level, Refiner, SubdivError, TopologyDescriptor};
use krpa_scheme::{
    BoundaryInterpolation, FVarLinearInterpolation, Options, SHARPNESS_INFINITE, SchemeKind,
    is_infinite,
};

type P3 = [f64; 3];

/// One face-varying channel of a base mesh evaluated at any `(face, u, v)` of the base faces,
/// with its first and second partial derivatives, as OpenSubdiv 3.5's Bfr evaluates it
/// (`Bfr::SurfaceFactory::InitFaceVaryingSurface` followed by `Bfr::Surface::Evaluate`).
///
/// The face-varying surface is the limit surface of the channel's own topology: a mesh whose
/// vertices are the channel's values around each vertex and whose faces are the base faces
/// with their value indices, so that seams (edges whose two faces disagree at either end)
/// are boundaries. Around each base vertex the faces are gathered into *subsets*, the runs
/// of consecutive faces that agree across their shared edges (`Bfr::FaceVertex::
/// FindFaceVaryingSubset`); each subset is one vertex of the channel topology, with
/// the base vertex's sharpness (and the base edges' sharpness inside it). A subset that is
/// a boundary and not infinitely sharp is then sharpened by the linear-interpolation mode
/// (`Bfr::FaceSurface::sharpenBySdcFVarLinearInterpolation`):
///
/// * [`None`](FVarLinearInterpolation::None): nothing;
/// * [`CornersOnly`](FVarLinearInterpolation::CornersOnly): a subset of one face;
/// * [`CornersPlus1`](FVarLinearInterpolation::CornersPlus1): as corners-only, and a
///   vertex with more than two subsets (three distinct values, or the other value in two
///   runs); otherwise, when more than one face lies outside the subset, the vertex has
///   sharp interior edges and the subset none, the subset takes the largest sharpness of
///   those edges off its seams when that exceeds the vertex's (dependent sharpness);
/// * [`CornersPlus2`](FVarLinearInterpolation::CornersPlus2): as plus-one, and also a dart
///   made by a single seam at an interior vertex and a concave corner (one face outside the
///   subset);
/// * [`Boundaries`](FVarLinearInterpolation::Boundaries): every boundary subset;
/// * [`All`](FVarLinearInterpolation::All): no limit surface at all — each face is linear
///   in its own values (bilinear on quads, linear on Loop's triangles, and on an `n`-gon
///   the bilinear quad of sub-face `k` between corner `k`, the middle of edge `k`, the
///   face's centroid and the middle of edge `k - 1`). The bilinear scheme is linear too.
///
/// Subsets at a non-manifold vertex and a value that occurs in more than one subset of a
/// vertex are infinitely sharp. The channel topology takes boundary interpolation edge-only
/// (the base mesh's corner sharpening under edge-and-corner is already in the base vertex's
/// sharpness, as OpenSubdiv's Far puts it there), the creasing method of the options, and
/// the base holes. The parameterisation is [`LimitSurface`]'s (Bfr's), and faces without a
/// vertex limit surface (holes, boundary interpolation none) have no face-varying one.
///
/// Where the channel topology matches the vertex topology (no seams) and the mode is not
/// `All`, this is the vertex limit surface of the same values.
///
/// ```
/// use krpa_scheme::{FVarLinearInterpolation as M, Options, SchemeKind};
/// use krpa_subdiv::{FVarChannel, FaceVaryingSurface, TopologyDescriptor};
/// // Two quads side by side, each its own UV island (the middle edge is a seam).
/// let d = TopologyDescriptor::new(6, &[4, 4], &[0, 1, 4, 3, 1, 2, 5, 4]);
/// let c = FVarChannel::new(8, (0..8).collect()).unwrap();
/// let uv = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0],
///           [2.0, 0.0, 0.0], [3.0, 0.0, 0.0], [3.0, 1.0, 0.0], [2.0, 1.0, 0.0]];
/// // Mode "all": each face is bilinear in its own UVs.
/// let s = FaceVaryingSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &c, M::All, &uv).unwrap();
/// let p = s.evaluate(1, 0.25, 0.5).unwrap();
/// assert_eq!(p.position, [2.25, 0.5, 0.0]);
/// assert_eq!((p.du, p.dv), ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]));
/// // Mode "corners only": each island is a single smooth quad with sharp corners, whose
/// // limit is bilinear too.
/// let s = FaceVaryingSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &c, M::CornersOnly, &uv).unwrap();
/// let q = s.evaluate(0, 0.5, 0.5).unwrap().position;
/// assert!((q[0] - 0.5).abs() < 1e-14 && (q[1] - 0.5).abs() < 1e-14);
/// ```
#[derive(Debug)]
pub struct FaceVaryingSurface {
    scheme: SchemeKind,
    mode: FVarLinearInterpolation,
    /// The limit surface of the channel topology (`None` when linear).
    surface: Option<LimitSurface>,
    /// Face offsets into `corners` (the base faces).
    offsets: Vec<u32>,
    /// The value of each face-vertex (for the linear evaluation).
    corners: Vec<P3>,
    /// Per face: 0 evaluable, 1 a hole, 2 no vertex limit.
    state: Vec<u8>,
}

/// The channel topology of `channel` over the base level `l`: the subset (channel vertex)
/// of every face-vertex, the number of subsets, the sharpness of each subset.
struct ChannelTopology {
    corner_subset: Vec<u32>,
    sharpness: Vec<f32>,
    value_of: Vec<u32>,
}

/// The faces around manifold vertex `v` in ring order, with the value of each at `v`, and
/// whether faces `k` and `k + 1` (mod the count) agree across their shared edge.
struct Ring {
    faces: Vec<(u32, u16)>,
    values: Vec<u32>,
    links: Vec<bool>,
    boundary: bool,
}

fn ring(l: &Level, v: usize, idx: &[u32]) -> Ring {
    let faces: Vec<(u32, u16)> = l
        .vertex_faces(v)
        .iter()
        .copied()
        .zip(l.vertex_face_corners(v).iter().copied())
        .collect();
    let at = |f: u32, c: usize| idx[l.face_offsets[f as usize] as usize + c];
    let size = |f: u32| l.face_vertices(f as usize).len();
    let values: Vec<u32> = faces.iter().map(|&(f, c)| at(f, c as usize)).collect();
    let n = faces.len();
    let boundary = l.is_vertex_boundary(v);
    // Face k's edge entering v is shared with face k + 1's edge leaving v (Level's ring
    // convention): agree when the values at v and at the edge's other end are equal.
    let links = (0..n)
        .map(|k| {
            if boundary && k + 1 == n {
                return false;
            }
            let (fa, ca) = faces[k];
            let (fb, cb) = faces[(k + 1) % n];
            let (na, nb) = (size(fa), size(fb));
            let prev_a = (ca as usize + na - 1) % na;
            let next_b = (cb as usize + 1) % nb;
            values[k] == values[(k + 1) % n] && at(fa, prev_a) == at(fb, next_b)
        })
        .collect();
    Ring {
        faces,
        values,
        links,
        boundary,
    }
}

impl Ring {
    fn next(&self, k: usize) -> Option<usize> {
        let n = self.faces.len();
        if self.boundary && k + 1 == n {
            None
        } else {
            Some((k + 1) % n)
        }
    }

    fn prev(&self, k: usize) -> Option<usize> {
        let n = self.faces.len();
        if self.boundary && k == 0 {
            None
        } else {
            Some((k + n - 1) % n)
        }
    }

    /// The subsets: runs of ring positions joined by links, and whether each is a boundary.
    fn subsets(&self) -> Vec<(Vec<usize>, bool)> {
        let n = self.faces.len();
        if n == 0 {
            return Vec::new();
        }
        if !self.boundary && self.links.iter().all(|&x| x) {
            return vec![((0..n).collect(), false)];
        }
        // Start after a break: at 0 on a boundary, else after the first unlinked position.
        let start = if self.boundary {
            0
        } else {
            self.links
                .iter()
                .position(|&x| !x)
                .map_or(0, |k| (k + 1) % n)
        };
        let mut out: Vec<(Vec<usize>, bool)> = Vec::new();
        let mut run = Vec::new();
        for i in 0..n {
            let k = (start + i) % n;
            run.push(k);
            if !self.links[k] {
                out.push((std::mem::take(&mut run), true));
            }
        }
        if !run.is_empty() {
            out.push((run, true));
        }
        out
    }

    /// `fvar_plus::hasMoreThanTwoFVarSubsets` for a subset of value `value`.
    fn more_than_two_subsets(&self, value: u32) -> bool {
        let mut other = None;
        let mut discontinuities = 1;
        for k in 0..self.faces.len() {
            let x = self.values[k];
            if x == value {
                continue;
            }
            if other.is_some_and(|o| o != x) {
                return true;
            }
            other = Some(x);
            discontinuities += usize::from(self.next(k).is_none() || !self.links[k]);
            if discontinuities > 2 {
                return true;
            }
        }
        false
    }
}

impl ChannelTopology {
    fn new(l: &Level, channel: &FVarChannel, mode: FVarLinearInterpolation) -> Self {
        use FVarLinearInterpolation as M;
        let idx = channel.indices();
        let mut corner_subset = vec![u32::MAX; idx.len()];
        let mut sharpness: Vec<f32> = Vec::new();
        let mut value_of: Vec<u32> = Vec::new();
        for v in 0..l.num_vertices() {
            let vs = l.vertex_sharpness(v);
            if l.is_vertex_non_manifold(v) {
                // One sharp subset per distinct value.
                let mut seen: Vec<(u32, u32)> = Vec::new();
                for (&f, &c) in l.vertex_faces(v).iter().zip(l.vertex_face_corners(v)) {
                    let k = l.face_offsets[f as usize] as usize + c as usize;
                    let x = idx[k];
                    let id = match seen.iter().find(|p| p.0 == x) {
                        Some(p) => p.1,
                        None => {
                            let id = sharpness.len() as u32; // not a weight: an index
                            sharpness.push(SHARPNESS_INFINITE);
                            value_of.push(x);
                            seen.push((x, id));
                            id
                        }
                    };
                    corner_subset[k] = id;
                }
                continue;
            }
            let r = ring(l, v, idx);
            let n = r.faces.len();
            let edges = l.vertex_edges(v);
            let edge_sharp = |k: usize| l.edge_sharpness(edges[k] as usize);
            // Interior edges of the ring: edge k lies between faces k - 1 and k.
            let interior = |k: usize| r.prev(k).is_some();
            let vertex_sharp_edges = (0..n).any(|k| interior(k) && edge_sharp(k) > 0.0);
            for (run, boundary) in r.subsets() {
                let value = r.values[run[0]];
                let mut s = vs;
                let sharp = is_infinite(s);
                if !sharp && run.len() < n {
                    let occurrences = r.values.iter().filter(|&&x| x == value).count();
                    if occurrences > run.len() {
                        s = SHARPNESS_INFINITE;
                    }
                }
                if boundary && !is_infinite(s) {
                    let one_face = run.len() == 1;
                    let more = || r.more_than_two_subsets(value);
                    // Interior edges of the subset: between consecutive faces of the run.
                    let subset_sharp_edges = run.windows(2).any(|w| edge_sharp(w[1]) > 0.0);
                    let dependent = || -> f32 {
                        if n - run.len() > 1 && vertex_sharp_edges && !subset_sharp_edges {
                            let (first, last) = (run[0], run[run.len() - 1]);
                            let skip_first = r.prev(first).map(|_| first);
                            let skip_last = r.next(last);
                            let m = (0..n)
                                .filter(|&k| interior(k))
                                .filter(|&k| Some(k) != skip_first && Some(k) != skip_last)
                                .map(edge_sharp)
                                .fold(0.0f32, f32::max);
                            if m > vs { m } else { 0.0 }
                        } else {
                            0.0
                        }
                    };
                    let make_sharp = match mode {
                        M::None | M::All => false,
                        M::CornersOnly => one_face,
                        M::CornersPlus1 => {
                            let x = one_face || more();
                            if !x {
                                s = s.max(dependent());
                            }
                            x
                        }
                        M::CornersPlus2 => {
                            let mut x = one_face || more();
                            if !x {
                                match n - run.len() {
                                    0 => x = !r.boundary,
                                    1 => x = true,
                                    _ => s = s.max(dependent()),
                                }
                            }
                            x
                        }
                        M::Boundaries => true,
                    };
                    if make_sharp {
                        s = SHARPNESS_INFINITE;
                    }
                }
                let id = sharpness.len() as u32; // not a weight: an index
                sharpness.push(s);
                value_of.push(value);
                for &k in &run {
                    let (f, c) = r.faces[k];
                    corner_subset[l.face_offsets[f as usize] as usize + c as usize] = id;
                }
            }
        }
        ChannelTopology {
            corner_subset,
            sharpness,
            value_of,
        }
    }
}

/// Bilinear interpolation of the quad `q` at `(s, t)` (corner 0 at `(0, 0)`, 1 at `(1, 0)`,
/// 2 at `(1, 1)`, 3 at `(0, 1)`), with its derivatives scaled by `scale`.
fn bilinear(q: [P3; 4], s: f64, t: f64, scale: f64) -> LimitPoint {
    let mut p = LimitPoint::default();
    for i in 0..3 {
        let [a, b, c, d] = [q[0][i], q[1][i], q[2][i], q[3][i]];
        p.position[i] =
            (1.0 - s) * (1.0 - t) * a + s * (1.0 - t) * b + s * t * c + (1.0 - s) * t * d;
        p.du[i] = scale * ((1.0 - t) * (b - a) + t * (c - d));
        p.dv[i] = scale * ((1.0 - s) * (d - a) + s * (c - b));
        p.duv[i] = scale * scale * (a - b + c - d);
    }
    p
}

impl FaceVaryingSurface {
    /// The face-varying surface of `channel` (value indices per face-vertex of
    /// `descriptor`) with values `values` (one per channel value; pad UVs with a zero) under
    /// `scheme`, `options` and the linear-interpolation `mode`.
    ///
    /// # Errors
    /// [`EvalError::Unsupported`] for schemes other than Catmull-Clark, Loop and bilinear;
    /// [`SubdivError::FVarIndexCount`] (as [`EvalError::Subdiv`]) when the channel does not
    /// have one index per face-vertex; [`EvalError::ValueCount`] when `values` does not have
    /// one value per channel value; [`EvalError::NonFinite`] for a value that is NaN or
    /// infinite; the topology's [`SubdivError`]s.
    ///
    /// ```
    /// use krpa_scheme::{FVarLinearInterpolation as M, Options, SchemeKind};
    /// use krpa_subdiv::{EvalError, FVarChannel, FaceVaryingSurface, SubdivError, TopologyDescriptor};
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let o = Options::default();
    /// let c = FVarChannel::new(4, vec![0, 1, 2, 3]).unwrap();
    /// let e = FaceVaryingSurface::new(SchemeKind::CatmullClark, o, &d, &c, M::None, &[[0.0; 3]; 3]).unwrap_err();
    /// assert_eq!(e, EvalError::ValueCount { expected: 4, found: 3 });
    /// let short = FVarChannel::new(4, vec![0, 1, 2]).unwrap();
    /// let e = FaceVaryingSurface::new(SchemeKind::CatmullClark, o, &d, &short, M::None, &[[0.0; 3]; 4]).unwrap_err();
    /// assert_eq!(e, EvalError::Subdiv(SubdivError::FVarIndexCount { expected: 4, found: 3 }));
    /// ```
    pub fn new(
        scheme: SchemeKind,
        options: Options,
        descriptor: &TopologyDescriptor<'_>,
        channel: &FVarChannel,
        mode: FVarLinearInterpolation,
        values: &[P3],
    ) -> Result<Self, EvalError> {
        if !matches!(
            scheme,
            SchemeKind::CatmullClark | SchemeKind::Loop | SchemeKind::Bilinear
        ) {
            return Err(EvalError::Unsupported {
                face: 0,
                what: "face-varying evaluation for a scheme other than Catmull-Clark, Loop and bilinear",
            });
        }
        let refiner = Refiner::new(scheme, options, descriptor)?;
        let l = refiner.level(0);
        if channel.indices().len() != l.num_face_vertices() {
            return Err(SubdivError::FVarIndexCount {
                expected: l.num_face_vertices(),
                found: channel.indices().len(),
            }
            .into());
        }
        if values.len() != channel.num_values() {
            return Err(EvalError::ValueCount {
                expected: channel.num_values(),
                found: values.len(),
            });
        }
        if let Some(index) = values.iter().position(|p| p.iter().any(|x| !x.is_finite())) {
            return Err(EvalError::NonFinite { index });
        }
        let mut state = vec![0u8; l.num_faces()];
        for &h in descriptor.holes {
            if let Some(x) = state.get_mut(h as usize) {
                *x = 1;
            }
        }
        for (f, x) in state.iter_mut().enumerate() {
            if *x == 0 && l.is_face_hole(f) {
                *x = 2;
            }
        }
        let corners: Vec<P3> = channel
            .indices()
            .iter()
            .map(|&i| values[i as usize])
            .collect();
        let linear = mode.is_linear() || scheme == SchemeKind::Bilinear;
        let surface = if linear {
            None
        } else {
            let t = ChannelTopology::new(l, channel, mode);
            let points: Vec<P3> = t.value_of.iter().map(|&i| values[i as usize]).collect();
            // Creases: the base edges with positive sharpness, by their channel ends.
            let mut creases: Vec<[u32; 2]> = Vec::new();
            let mut crease_sharpness: Vec<f32> = Vec::new();
            for f in 0..l.num_faces() {
                let fv = l.face_vertices(f);
                let fe = l.face_edges(f);
                let o = l.face_offsets[f] as usize;
                let n = fv.len();
                for i in 0..n {
                    let e = fe[i] as usize;
                    let s = l.edge_sharpness(e);
                    if s > 0.0 && !l.is_edge_boundary(e) {
                        let j = (i + 1) % n;
                        creases.push([t.corner_subset[o + i], t.corner_subset[o + j]]);
                        crease_sharpness.push(s);
                    }
                }
            }
            let corners_list: Vec<u32> = (0..t.sharpness.len() as u32)
                .filter(|&k| t.sharpness[k as usize] > 0.0)
                .collect();
            let corner_sharpness: Vec<f32> = corners_list
                .iter()
                .map(|&k| t.sharpness[k as usize])
                .collect();
            let d = TopologyDescriptor {
                num_vertices: t.sharpness.len(),
                face_sizes: descriptor.face_sizes,
                face_vertices: &t.corner_subset,
                creases: &creases,
                crease_sharpness: &crease_sharpness,
                corners: &corners_list,
                corner_sharpness: &corner_sharpness,
                holes: descriptor.holes,
            };
            let o = options.with_boundary(BoundaryInterpolation::EdgeOnly);
            Some(LimitSurface::new(scheme, o, &d, &points)?)
        };
        Ok(FaceVaryingSurface {
            scheme,
            mode,
            surface,
            offsets: l.face_offsets.clone(),
            corners,
            state,
        })
    }

    /// [`new`](Self::new) for two-component values (texture coordinates): each `[u, v]` is
    /// the value `[u, v, 0]`, so the third component of every evaluation is zero.
    ///
    /// # Errors
    /// As [`new`](Self::new).
    ///
    /// ```
    /// use krpa_scheme::{FVarLinearInterpolation as M, Options, SchemeKind};
    /// use krpa_subdiv::{FVarChannel, FaceVaryingSurface, TopologyDescriptor};
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let c = FVarChannel::new(3, vec![0, 1, 2]).unwrap();
    /// let uv = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    /// let s = FaceVaryingSurface::from_uvs(SchemeKind::Loop, Options::default(), &d, &c, M::All, &uv).unwrap();
    /// assert_eq!(s.evaluate(0, 0.25, 0.5).unwrap().position, [0.25, 0.5, 0.0]);
    /// ```
    pub fn from_uvs(
        scheme: SchemeKind,
        options: Options,
        descriptor: &TopologyDescriptor<'_>,
        channel: &FVarChannel,
        mode: FVarLinearInterpolation,
        uvs: &[[f64; 2]],
    ) -> Result<Self, EvalError> {
        let values: Vec<P3> = uvs.iter().map(|p| [p[0], p[1], 0.0]).collect();
        Self::new(scheme, options, descriptor, channel, mode, &values)
    }

    /// The number of base faces.
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let c = FVarChannel::new(1, vec![0, 0, 0]).unwrap();
    /// let s = FaceVaryingSurface::new(SchemeKind::Loop, Options::default(), &d, &c, FVarLinearInterpolation::None, &[[0.5; 3]]).unwrap();
    /// assert_eq!(s.num_faces(), 1);
    /// ```
    pub fn num_faces(&self) -> usize {
        self.state.len()
    }

    /// The linear-interpolation mode.
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let c = FVarChannel::new(1, vec![0, 0, 0]).unwrap();
    /// let s = FaceVaryingSurface::new(SchemeKind::Loop, Options::default(), &d, &c, FVarLinearInterpolation::Boundaries, &[[0.5; 3]]).unwrap();
    /// assert_eq!(s.mode(), FVarLinearInterpolation::Boundaries);
    /// ```
    pub fn mode(&self) -> FVarLinearInterpolation {
        self.mode
    }

    /// Whether the channel is linear on every face (mode
    /// [`All`](FVarLinearInterpolation::All) or the bilinear scheme): each face is
    /// interpolated from its own values only.
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let c = FVarChannel::new(1, vec![0, 0, 0]).unwrap();
    /// let s = FaceVaryingSurface::new(SchemeKind::Loop, Options::default(), &d, &c, FVarLinearInterpolation::All, &[[0.5; 3]]).unwrap();
    /// assert!(s.is_linear());
    /// ```
    pub fn is_linear(&self) -> bool {
        self.surface.is_none()
    }

    /// The limit surface of the channel topology (its vertices the subsets of the values
    /// around each base vertex, see [`FaceVaryingSurface`]), `None` when the channel is
    /// [linear](Self::is_linear). Its faces are the base faces.
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// // One quad: four values, four channel vertices.
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let c = FVarChannel::new(4, vec![0, 1, 2, 3]).unwrap();
    /// let s = FaceVaryingSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &c, FVarLinearInterpolation::None, &[[0.0; 3]; 4]).unwrap();
    /// assert_eq!(s.channel_surface().unwrap().num_faces(), 1);
    /// ```
    pub fn channel_surface(&self) -> Option<&LimitSurface> {
        self.surface.as_ref()
    }

    fn check_face(&self, face: usize) -> Result<(), EvalError> {
        match self.state.get(face) {
            None => Err(EvalError::FaceOutOfRange {
                face,
                faces: self.state.len(),
            }),
            Some(1) => Err(EvalError::Hole { face }),
            Some(2) => Err(EvalError::NoLimit { face }),
            Some(_) => Ok(()),
        }
    }

    fn face_corners(&self, face: usize) -> &[P3] {
        let (a, b) = (self.offsets[face] as usize, self.offsets[face + 1] as usize);
        &self.corners[a..b]
    }

    /// The linear evaluation at normalised `(s, t)` of sub-face `sub` (derivatives with
    /// respect to `(s, t)` times `scale`).
    fn linear_subface(&self, face: usize, sub: usize, s: f64, t: f64, scale: f64) -> LimitPoint {
        let c = self.face_corners(face);
        let n = c.len();
        if n == 4 {
            return bilinear([c[0], c[1], c[2], c[3]], s, t, scale);
        }
        let [wa, wb] = krpa_scheme::Bilinear::EDGE_POINT;
        let mid = |a: P3, b: P3| {
            [
                wa * a[0] + wb * b[0],
                wa * a[1] + wb * b[1],
                wa * a[2] + wb * b[2],
            ]
        };
        let mut centre = [0.0; 3];
        for p in c {
            for i in 0..3 {
                centre[i] += p[i];
            }
        }
        let centre = centre.map(|x| x / n as f64);
        let (p, q, r) = (c[sub], c[(sub + 1) % n], c[(sub + n - 1) % n]);
        bilinear([p, mid(p, q), centre, mid(r, p)], s, t, scale)
    }

    fn linear_triangle(&self, face: usize, u: f64, v: f64) -> LimitPoint {
        let c = self.face_corners(face);
        let mut p = LimitPoint::default();
        for i in 0..3 {
            p.position[i] = (1.0 - u - v) * c[0][i] + u * c[1][i] + v * c[2][i];
            p.du[i] = c[1][i] - c[0][i];
            p.dv[i] = c[2][i] - c[0][i];
        }
        p
    }

    /// The face-varying value at Bfr's `(u, v)` of base face `face` (the unit square on
    /// quads, sub-face tiles on other faces, barycentric on Loop's triangles; see
    /// [`LimitSurface::evaluate`]), with its partial derivatives.
    ///
    /// # Errors
    /// [`EvalError::FaceOutOfRange`], [`EvalError::ParameterOutOfRange`],
    /// [`EvalError::Hole`], [`EvalError::NoLimit`] (no vertex limit surface).
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// // A constant channel is constant, with zero derivatives.
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let c = FVarChannel::new(1, vec![0; 4]).unwrap();
    /// let s = FaceVaryingSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &c, FVarLinearInterpolation::None, &[[0.25, 0.5, 0.0]]).unwrap();
    /// let p = s.evaluate(0, 0.3, 0.7).unwrap();
    /// assert!((p.position[0] - 0.25).abs() < 1e-15 && p.du[0].abs() < 1e-14);
    /// assert!(matches!(s.evaluate(1, 0.5, 0.5), Err(EvalError::FaceOutOfRange { face: 1, faces: 1 })));
    /// ```
    pub fn evaluate(&self, face: usize, u: f64, v: f64) -> Result<LimitPoint, EvalError> {
        self.check_face(face)?;
        if let Some(s) = &self.surface {
            return s.evaluate(face, u, v);
        }
        let out = EvalError::ParameterOutOfRange { face, u, v };
        let n = self.face_corners(face).len();
        if self.scheme == SchemeKind::Loop {
            let slack = 4.0 * f64::EPSILON; // not a weight: rounding of u + v
            if !(u >= 0.0 && v >= 0.0 && u + v <= 1.0 + slack) {
                return Err(out);
            }
            return Ok(self.linear_triangle(face, u, v));
        }
        if n == 4 {
            if !((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)) {
                return Err(out);
            }
            return Ok(self.linear_subface(face, 0, u, v, 1.0));
        }
        let (k, s, t) = subface_of(n, u, v).ok_or(out)?;
        Ok(self.linear_subface(face, k, s, t, 2.0)) // not a weight: d(s, t) / d(u, v)
    }

    /// The face-varying values on a `k x k` grid of base face `face`, in the layout of
    /// [`LimitSurface::evaluate_grid`] (Bfr's triangle grid under Loop, one `k x k` grid
    /// per sub-face of an `n`-gon over its normalised `(s, t)`, derivatives with respect to
    /// `(s, t)` there), equal to [`evaluate`](Self::evaluate) point for point.
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate); [`EvalError::Unsupported`] for `k` below 2 or above
    /// 4096.
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let c = FVarChannel::new(4, vec![0, 1, 2, 3]).unwrap();
    /// let uv = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
    /// let s = FaceVaryingSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &c, FVarLinearInterpolation::All, &uv).unwrap();
    /// let g = s.evaluate_grid(0, 3).unwrap();
    /// assert_eq!(g.len(), 9);
    /// assert_eq!(g[5].position, [1.0, 0.5, 0.0]);
    /// ```
    pub fn evaluate_grid(&self, face: usize, k: usize) -> Result<Vec<LimitPoint>, EvalError> {
        self.check_face(face)?;
        if let Some(s) = &self.surface {
            return s.evaluate_grid(face, k);
        }
        if !(2..=4096).contains(&k) {
            return Err(EvalError::Unsupported {
                face,
                what: "a grid size outside 2 to 4096",
            });
        }
        let h = 1.0 / (k - 1) as f64;
        if self.scheme == SchemeKind::Loop {
            return Ok((0..k)
                .flat_map(|j| (0..k - j).map(move |i| (i, j)))
                .map(|(i, j)| self.linear_triangle(face, i as f64 * h, j as f64 * h))
                .collect());
        }
        let n = self.face_corners(face).len();
        let subs = if n == 4 { 1 } else { n };
        Ok((0..subs)
            .flat_map(|sub| (0..k * k).map(move |m| (sub, m)))
            .map(|(sub, m)| {
                self.linear_subface(face, sub, (m % k) as f64 * h, (m / k) as f64 * h, 1.0)
            })
            .collect())
    }

    /// [`evaluate_grid`](Self::evaluate_grid) for each of `faces` (in parallel with the
    /// `rayon` feature, as [`LimitSurface::evaluate_grids`]).
    ///
    /// # Errors
    /// The first error of [`evaluate_grid`](Self::evaluate_grid) in face order.
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let c = FVarChannel::new(1, vec![0; 4]).unwrap();
    /// let s = FaceVaryingSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &c, FVarLinearInterpolation::None, &[[1.0; 3]]).unwrap();
    /// assert_eq!(s.evaluate_grids(&[0], 4).unwrap()[0].len(), 16);
    /// assert!(s.evaluate_grids(&[0, 1], 4).is_err());
    /// ```
    pub fn evaluate_grids(
        &self,
        faces: &[usize],
        k: usize,
    ) -> Result<Vec<Vec<LimitPoint>>, EvalError> {
        if let Some(s) = &self.surface {
            for &f in faces {
                self.check_face(f)?;
            }
            return s.evaluate_grids(faces, k);
        }
        faces.iter().map(|&f| self.evaluate_grid(f, k)).collect()
    }
}

/// Bfr's `(u, v)` of an `n`-gon to its sub-face and normalised `(s, t)` (see
/// `LimitSurface::subface_of`).
fn subface_of(n: usize, u: f64, v: f64) -> Option<(usize, f64, f64)> {
    let udim = subface_udim(n);
    if !(u >= 0.0 && v >= 0.0 && u.is_finite() && v.is_finite()) {
        return None;
    }
    let (ti, tj) = (u.floor(), v.floor());
    let (s, t) = ((u - ti) + (u - ti), (v - tj) + (v - tj));
    let k = tj as usize * udim + ti as usize;
    if ti as usize >= udim || k >= n || s > 1.0 || t > 1.0 {
        return None;
    }
    Some((k, s, t))
}
