//! Primvar interpolation from one level to the next.

use crate::par::{extend_indexed, for_chunks, join};
use crate::rules::{MaskVisitor, with_masks};
use crate::{Level, Refinement, Refiner, SubdivError};
use core::ops::Range;
use krpa_core::{Linear, Real};
use krpa_scheme::{
    Crease, EdgeNeighborhood, Mask, Options, Rule, SHARPNESS_INFINITE, Scheme, SchemeKind,
    TriangleSubdivision, VertexNeighborhood,
};

/// Data attached to vertices that subdivision interpolates: anything that can be cleared
/// and accumulate weighted copies of its own kind.
///
/// Every [`Linear`] type (f32 / f64 scalars and arrays, glam vectors, ...) is a `Primvar`,
/// with the `f64` weight rounded to its scalar.
///
/// ```
/// use krpa_subdiv::Primvar;
/// let mut p = [1.0_f32, 2.0];
/// p.clear();
/// p.add_weighted(&[4.0, 8.0], 0.25);
/// assert_eq!(p, [1.0, 2.0]);
/// ```
pub trait Primvar: Clone + Send + Sync {
    /// Sets the value to zero.
    fn clear(&mut self);
    /// `self += weight * src`.
    fn add_weighted(&mut self, src: &Self, weight: f64);
    /// Whether every component is finite (neither NaN nor infinite). The entry points that
    /// take primvars reject values that are not, with [`SubdivError::NonFinite`]. The
    /// default, for types that cannot tell, is `true`; every [`Linear`] type tells (a value
    /// is finite exactly when scaling it by zero gives zero).
    ///
    /// ```
    /// use krpa_subdiv::Primvar;
    /// assert!([1.0_f64, 2.0].is_finite());
    /// assert!(![1.0_f64, f64::NAN].is_finite());
    /// assert!(!f32::INFINITY.is_finite());
    /// ```
    #[inline]
    fn is_finite(&self) -> bool {
        true
    }
}

/// [`SubdivError::NonFinite`] for the first value of `values` (of level `level`) that is
/// not finite.
pub(crate) fn check_finite<P: Primvar>(level: usize, values: &[P]) -> Result<(), SubdivError> {
    match values.iter().position(|p| !p.is_finite()) {
        Some(vertex) => Err(SubdivError::NonFinite { level, vertex }),
        None => Ok(()),
    }
}

impl<T: Linear> Primvar for T {
    #[inline]
    fn clear(&mut self) {
        *self = T::zero();
    }
    #[inline]
    fn add_weighted(&mut self, src: &Self, weight: f64) {
        *self = self.add_scaled(*src, <T::Scalar as Real>::from_f64(weight));
    }
    #[inline]
    fn is_finite(&self) -> bool {
        // 0 * x is 0 for finite x and NaN for NaN and infinities.
        self.scale(<T::Scalar as Real>::from_f64(0.0)) == T::zero()
    }
}

/// Receives the weighted sums that make up each child vertex.
pub(crate) trait Sink {
    /// Starts child vertex `dst`.
    fn begin(&mut self, dst: usize);
    /// Adds `w` times parent vertex `src`.
    fn parent(&mut self, dst: usize, src: usize, w: f64);
    /// Adds `w` times child vertex `other`, already finished.
    fn child(&mut self, dst: usize, other: usize, w: f64);
    /// Finishes child vertex `dst`.
    fn end(&mut self, dst: usize);
}

/// Writes the child vertices of one contiguous range `out` (child vertex `out_base + i` is
/// `out[i]`), reading parent values `src` and the finished face points `faces` (child vertex
/// `face_base + i` is `faces[i]`). Each sum is formed in `acc` and stored once.
struct ChunkSink<'a, P> {
    src: &'a [P],
    faces: &'a [P],
    face_base: usize,
    out: &'a mut [P],
    out_base: usize,
    /// The sum of the parent terms.
    acc: P,
    /// The sum of the child (face point) terms, kept apart so that the two chains of
    /// additions do not wait for each other.
    acc_child: P,
}

impl<'a, P: Primvar> ChunkSink<'a, P> {
    /// `None` for an empty `out` (nothing to write, and no value to start `acc` from).
    fn new(
        src: &'a [P],
        faces: &'a [P],
        face_base: usize,
        out: &'a mut [P],
        out_base: usize,
    ) -> Option<Self> {
        let acc = out.first()?.clone();
        Some(ChunkSink {
            src,
            faces,
            face_base,
            out,
            out_base,
            acc_child: acc.clone(),
            acc,
        })
    }
}

impl<P: Primvar> Sink for ChunkSink<'_, P> {
    #[inline]
    fn begin(&mut self, _dst: usize) {
        self.acc.clear();
        self.acc_child.clear();
    }
    #[inline]
    fn parent(&mut self, _dst: usize, src: usize, w: f64) {
        self.acc.add_weighted(&self.src[src], w);
    }
    #[inline]
    fn child(&mut self, _dst: usize, other: usize, w: f64) {
        let face = &self.faces[other - self.face_base];
        self.acc_child.add_weighted(face, w);
    }
    #[inline]
    fn end(&mut self, dst: usize) {
        self.acc.add_weighted(&self.acc_child, 1.0);
        self.out[dst - self.out_base].clone_from(&self.acc);
    }
}

/// Forms one child vertex at a time, in the same order of additions as [`ChunkSink`] (so
/// the two agree bit for bit): after `end`, `acc` holds the child value.
struct ValueSink<'a, P> {
    src: &'a [P],
    faces: &'a [P],
    face_base: usize,
    acc: P,
    acc_child: P,
}

impl<'a, P: Primvar> ValueSink<'a, P> {
    fn new(src: &'a [P], faces: &'a [P], face_base: usize, any: &P) -> Self {
        ValueSink {
            src,
            faces,
            face_base,
            acc: any.clone(),
            acc_child: any.clone(),
        }
    }
}

impl<P: Primvar> Sink for ValueSink<'_, P> {
    #[inline]
    fn begin(&mut self, _dst: usize) {
        self.acc.clear();
        self.acc_child.clear();
    }
    #[inline]
    fn parent(&mut self, _dst: usize, src: usize, w: f64) {
        self.acc.add_weighted(&self.src[src], w);
    }
    #[inline]
    fn child(&mut self, _dst: usize, other: usize, w: f64) {
        let face = &self.faces[other - self.face_base];
        self.acc_child.add_weighted(face, w);
    }
    #[inline]
    fn end(&mut self, _dst: usize) {
        self.acc.add_weighted(&self.acc_child, 1.0);
    }
}

/// One refinement step: the two levels, the maps and the options.
#[derive(Clone, Copy)]
struct Step<'a> {
    options: &'a Options,
    crease: Crease,
    parent: &'a Level,
    /// The rules of the child vertices.
    child_rules: &'a [Rule],
    r: &'a Refinement,
    /// The first child vertex of the parent vertices, faces and edges.
    bases: (usize, usize, usize),
}

/// Reused buffers of the masks of one task.
struct Scratch {
    mask: Mask,
    scratch: Mask,
    sizes: Vec<u32>,
    es: Vec<f32>,
    ces: Vec<f32>,
    /// Smooth vertex weights `(vertex, edge, face)` by valence (NaN: not computed yet).
    smooth: Vec<(f64, f64, f64)>,
    /// Crease vertex weights `(vertex, first end, second end)` by valence (NaN: not yet).
    crease: Vec<(f64, f64, f64)>,
    /// Face-point weights by face size (NaN: not computed yet).
    centroid: Vec<f64>,
    /// The weights of the fast paths that do not depend on a valence, read once from the
    /// scheme's masks (`None`: not yet).
    fixed: Option<Fixed>,
}

/// The scheme's weights behind the fast paths of one step, taken from its masks: the engine
/// caches them but writes none of its own.
#[derive(Clone, Copy)]
struct Fixed {
    /// [`Scheme::crease_edge_mask`]: the two ends.
    crease_edge: [f64; 2],
    /// [`Scheme::smooth_edge_mask`] of an interior edge between two regular faces: the two
    /// ends and the two face terms (face centres or opposite corners).
    smooth_edge: [f64; 2],
    smooth_edge_faces: [f64; 2],
    /// [`Scheme::corner_vertex_mask`]: the vertex itself.
    corner: f64,
}

impl Scratch {
    /// The vertex, edge and face weights of the smooth vertex mask of valence `n`, computed
    /// once per valence (Loop's beta needs a cosine). The masks of every scheme are the same
    /// on every edge (and face) of a smooth vertex.
    #[inline]
    fn smooth_weights<S: Scheme>(&mut self, options: &Options, n: usize) -> (f64, f64, f64) {
        match self.smooth.get(n) {
            Some(&w) if !w.0.is_nan() => w,
            _ => self.smooth_weights_new::<S>(options, n),
        }
    }

    /// [`smooth_weights`](Self::smooth_weights) of a valence not cached yet.
    #[cold]
    #[inline(never)]
    fn smooth_weights_new<S: Scheme>(&mut self, options: &Options, n: usize) -> (f64, f64, f64) {
        S::smooth_vertex_mask_with(
            options,
            &VertexNeighborhood::new(n, 0.0, &[], &[]),
            &mut self.mask,
        );
        let we = self.mask.edge.first().copied().unwrap_or(0.0);
        let wf = self.mask.face.first().copied().unwrap_or(0.0);
        let w = (self.mask.vertex[0], we, wf);
        cache(&mut self.smooth, n, w, (f64::NAN, 0.0, 0.0));
        w
    }

    /// The vertex weight and the weights of the two crease ends of the crease vertex mask
    /// of valence `n` (ends at the first two edges; every scheme's crease mask depends on
    /// the two ends only, not on where they are in the ring).
    fn crease_weights<S: Scheme>(&mut self, n: usize) -> (f64, f64, f64) {
        if let Some(&w) = self.crease.get(n)
            && !w.0.is_nan()
        {
            return w;
        }
        let n = n.max(2);
        let sharp = [SHARPNESS_INFINITE; 2];
        self.es.clear();
        self.es.resize(n, 0.0);
        self.es[..2].copy_from_slice(&sharp);
        let vn = VertexNeighborhood::new(n - 1, 0.0, &self.es, &self.es);
        S::crease_vertex_mask(&vn, &mut self.mask, [0, 1]);
        let e = |i: usize| self.mask.edge.get(i).copied().unwrap_or(0.0);
        let w = (self.mask.vertex[0], e(0), e(1));
        cache(&mut self.crease, n, w, (f64::NAN, 0.0, 0.0));
        w
    }

    /// The face-point weight of each corner of an `n`-gon ([`Scheme::face_vertex_mask`]).
    #[inline]
    fn centroid_weight<S: Scheme>(&mut self, n: usize) -> f64 {
        match self.centroid.get(n) {
            Some(&w) if !w.is_nan() => w,
            _ => self.centroid_weight_new::<S>(n),
        }
    }

    /// [`centroid_weight`](Self::centroid_weight) of a face size not cached yet.
    #[cold]
    #[inline(never)]
    fn centroid_weight_new<S: Scheme>(&mut self, n: usize) -> f64 {
        S::face_vertex_mask(n, &mut self.mask);
        let w = self.mask.vertex.first().copied().unwrap_or(0.0);
        cache(&mut self.centroid, n, w, f64::NAN);
        w
    }

    /// The valence-free weights of the fast paths ([`Fixed`]).
    #[inline]
    fn fixed<S: Scheme>(&mut self, options: &Options) -> Fixed {
        match self.fixed {
            Some(f) => f,
            None => {
                let f = Self::fixed_new::<S>(&mut self.mask, options);
                self.fixed = Some(f);
                f
            }
        }
    }

    /// The [`Fixed`] weights of scheme `S`, read from its masks.
    #[cold]
    #[inline(never)]
    fn fixed_new<S: Scheme>(m: &mut Mask, options: &Options) -> Fixed {
        let r = S::REGULAR_FACE_SIZE as u32;
        let sizes = [r, r];
        S::crease_edge_mask(&EdgeNeighborhood::new(SHARPNESS_INFINITE, &sizes), m);
        let crease_edge = [m.vertex[0], m.vertex[1]];
        S::smooth_edge_mask(options, &EdgeNeighborhood::new(0.0, &sizes), m);
        let smooth_edge = [m.vertex[0], m.vertex[1]];
        let face = |i: usize| m.face.get(i).copied().unwrap_or(0.0);
        let smooth_edge_faces = [face(0), face(1)];
        let es = [SHARPNESS_INFINITE; 2];
        S::corner_vertex_mask(&VertexNeighborhood::new(1, SHARPNESS_INFINITE, &es, &es), m);
        Fixed {
            crease_edge,
            smooth_edge,
            smooth_edge_faces,
            corner: m.vertex[0],
        }
    }

    fn new() -> Self {
        Scratch {
            mask: Mask::new(),
            scratch: Mask::new(),
            sizes: Vec::new(),
            es: Vec::new(),
            ces: Vec::new(),
            smooth: Vec::new(),
            crease: Vec::new(),
            centroid: Vec::new(),
            fixed: None,
        }
    }
}

/// Stores `w` at `cache[n]` for small `n` (larger valences and faces are rare and
/// recomputed).
fn cache<T: Copy>(cache: &mut Vec<T>, n: usize, w: T, empty: T) {
    if n < 64 {
        if cache.len() <= n {
            cache.resize(n + 1, empty);
        }
        cache[n] = w;
    }
}

/// [`SubdivError::NotOnEngine`] for `what` when `scheme` has no masks on the engine yet
/// (the five schemes beyond OpenSubdiv's, whose points their own functions compute).
pub(crate) fn check_masks(scheme: SchemeKind, what: &'static str) -> Result<(), SubdivError> {
    if scheme.is_opensubdiv() {
        Ok(())
    } else {
        Err(SubdivError::NotOnEngine {
            scheme: scheme.name(),
            what,
        })
    }
}

/// Runs the interpolation of one step for the refiner's scheme, in the order face points,
/// edge points, vertex points.
pub(crate) fn interpolate_step<K: Sink>(
    scheme: SchemeKind,
    options: &Options,
    parent: &Level,
    child_rules: &[Rule],
    r: &Refinement,
    sink: &mut K,
) {
    let st = Step {
        options,
        crease: Crease::new(*options),
        parent,
        child_rules,
        r,
        bases: bases(r),
    };
    struct All<'s, 'a, K>(&'s Step<'a>, &'s mut K);
    impl<K: Sink> MaskVisitor for All<'_, '_, K> {
        type Output = ();
        fn visit<S: Scheme>(self) {
            self.0.all::<S, K>(self.1, &mut Scratch::new());
        }
    }
    // `None` for the table schemes, refused at the entry points (`check_masks`).
    let _ = with_masks(scheme, All(&st, sink));
}

/// `(k + 2) mod n` for a corner `k < n` of a face of `n >= 3` corners (the corner opposite
/// edge `k` of a triangle), without a division.
#[inline]
fn opposite(k: usize, n: usize) -> usize {
    if k + 2 >= n { k + 2 - n } else { k + 2 }
}

/// [`Refinement::bases`] as indices.
fn bases(r: &Refinement) -> (usize, usize, usize) {
    let (v, f, e) = r.bases();
    (v as usize, f as usize, e as usize)
}

#[inline]
fn other_end(l: &Level, e: usize, v: usize) -> usize {
    let [a, b] = l.edge_verts[e];
    if a as usize == v {
        b as usize
    } else {
        a as usize
    }
}

/// Splits `dst` at the (disjoint, contiguous, together complete) child ranges of vertices,
/// faces and edges; returns the three slices in that order.
fn split3<'a, P>(
    dst: &'a mut [P],
    v: Range<usize>,
    f: Range<usize>,
    e: Range<usize>,
) -> (&'a mut [P], &'a mut [P], &'a mut [P]) {
    let mut parts: [(usize, Range<usize>); 3] = [(0, v), (1, f), (2, e)];
    parts.sort_by_key(|p| p.1.start);
    let mut out: [&'a mut [P]; 3] = [&mut [], &mut [], &mut []];
    let mut rest = dst;
    let mut at = 0;
    for (k, r) in parts {
        if r.is_empty() {
            continue;
        }
        let tail = core::mem::take(&mut rest);
        let (_, tail) = tail.split_at_mut(r.start - at);
        let (mid, tail) = tail.split_at_mut(r.len());
        out[k] = mid;
        rest = tail;
        at = r.end;
    }
    let [a, b, c] = out;
    (a, b, c)
}

impl Step<'_> {
    fn all<S: Scheme, K: Sink>(&self, sink: &mut K, sc: &mut Scratch) {
        if S::KIND != SchemeKind::Loop {
            self.face_points::<S, K>(0..self.parent.num_faces(), sink, sc);
        }
        self.edge_points::<S, K>(0..self.parent.num_edges(), sink, sc);
        self.vertex_points::<S, K>(0..self.parent.num_vertices(), sink, sc);
    }

    /// The child vertex ranges of parent vertices, faces and edges.
    fn ranges(&self) -> (Range<usize>, Range<usize>, Range<usize>) {
        let (p, r) = (self.parent, self.r);
        let v0 = r.vertex_child_vertex(0);
        let f0 = r.face_child_vertex(0).unwrap_or(0);
        let nf = if r.face_child_vertex(0).is_some() {
            p.num_faces()
        } else {
            0
        };
        let e0 = r.edge_child_vertex(0);
        (
            v0..v0 + p.num_vertices(),
            f0..f0 + nf,
            e0..e0 + p.num_edges(),
        )
    }

    /// Interpolates `src` into `dst`: face points first, then edge and vertex points, each
    /// phase in independent chunks (in parallel with the `rayon` feature).
    fn interpolate<S: Scheme, P: Primvar>(&self, src: &[P], dst: &mut [P]) {
        let (vr, fr, er) = self.ranges();
        let (vb, fb, eb) = (vr.start, fr.start, er.start);
        let (dv, df, de) = split3(dst, vr, fr, er);
        if S::KIND != SchemeKind::Loop {
            for_chunks(df, |start, out| {
                let n = out.len();
                let Some(mut sink) = ChunkSink::new(src, &[], fb, out, fb + start) else {
                    return;
                };
                self.face_points::<S, _>(start..start + n, &mut sink, &mut Scratch::new());
            });
        }
        let faces: &[P] = df;
        join(
            || {
                for_chunks(de, |start, out| {
                    let n = out.len();
                    let Some(mut sink) = ChunkSink::new(src, faces, fb, out, eb + start) else {
                        return;
                    };
                    self.edge_points::<S, _>(start..start + n, &mut sink, &mut Scratch::new());
                })
            },
            || {
                for_chunks(dv, |start, out| {
                    let n = out.len();
                    let Some(mut sink) = ChunkSink::new(src, faces, fb, out, vb + start) else {
                        return;
                    };
                    self.vertex_points::<S, _>(start..start + n, &mut sink, &mut Scratch::new());
                })
            },
        );
    }

    /// The child values of `src` in a new vector of `n` values, each written once and in
    /// output order (no pre-filled buffer): the face points first into their own vector
    /// (the edge and vertex points read them), then the three runs of children in the
    /// order of the child numbering, the face points copied into theirs. Equal bit for bit
    /// to [`interpolate`](Self::interpolate): every value is formed by the same additions.
    fn interpolated<S: Scheme, P: Primvar>(&self, src: &[P], any: &P, n: usize) -> Vec<P> {
        let (vr, fr, er) = self.ranges();
        let fb = fr.start;
        let mut fp = Vec::new();
        if S::KIND != SchemeKind::Loop && !fr.is_empty() {
            fp.reserve_exact(fr.len());
            let init = || (ValueSink::new(src, &[], fb, any), Scratch::new());
            extend_indexed(&mut fp, 0..fr.len(), init, |(k, sc), f| {
                self.face_points::<S, _>(f..f + 1, k, sc);
                k.acc.clone()
            });
        }
        let faces: &[P] = &fp;
        let init = || (ValueSink::new(src, faces, fb, any), Scratch::new());
        let mut out = Vec::with_capacity(n);
        let mut runs = [(vr, 0u8), (fr, 1), (er, 2)];
        runs.sort_by_key(|r| r.0.start);
        for (run, kind) in runs {
            if run.is_empty() {
                continue;
            }
            debug_assert_eq!(run.start, out.len());
            match kind {
                0 => extend_indexed(&mut out, 0..run.len(), init, |(k, sc), v| {
                    self.vertex_points::<S, _>(v..v + 1, k, sc);
                    k.acc.clone()
                }),
                1 => out.extend_from_slice(faces),
                _ => extend_indexed(&mut out, 0..run.len(), init, |(k, sc), e| {
                    self.edge_points::<S, _>(e..e + 1, k, sc);
                    k.acc.clone()
                }),
            }
        }
        debug_assert_eq!(out.len(), n);
        out
    }

    #[inline]
    fn face_points<S: Scheme, K: Sink>(&self, faces: Range<usize>, sink: &mut K, sc: &mut Scratch) {
        let parent = self.parent;
        for f in faces {
            let c = self.bases.1 + f;
            let fv = parent.face_vertices(f);
            let w = sc.centroid_weight::<S>(fv.len());
            sink.begin(c);
            for &v in fv {
                sink.parent(c, v as usize, w);
            }
            sink.end(c);
        }
    }

    #[inline]
    fn edge_points<S: Scheme, K: Sink>(&self, edges: Range<usize>, sink: &mut K, sc: &mut Scratch) {
        let (options, parent) = (self.options, self.parent);
        let fb = self.bases.1;
        let smooth_tris = options.triangle_subdivision == TriangleSubdivision::Smooth;
        let fixed = sc.fixed::<S>(options);
        for e in edges {
            let c = self.bases.2 + e;
            let [a, b] = parent.edge_verts[e];
            let (a, b) = (a as usize, b as usize);
            let s = parent.edge_sharpness[e];
            let faces = parent.edge_faces(e);
            let child_rule = self.child_rules[c];
            sink.begin(c);
            if S::KIND == SchemeKind::Bilinear || (s > 0.0 && child_rule == Rule::Crease) {
                sink.parent(c, a, fixed.crease_edge[0]);
                sink.parent(c, b, fixed.crease_edge[1]);
            } else if s <= 0.0 && faces.len() == 2 && S::KIND == SchemeKind::CatmullClark && {
                !smooth_tris
                    || faces.iter().all(|&f| {
                        let f = f as usize;
                        parent.face_offsets[f + 1] - parent.face_offsets[f] != 3
                    })
            } {
                // Catmull-Clark's smooth interior edge: the ends and the face points.
                sink.parent(c, a, fixed.smooth_edge[0]);
                sink.parent(c, b, fixed.smooth_edge[1]);
                sink.child(c, fb + faces[0] as usize, fixed.smooth_edge_faces[0]);
                sink.child(c, fb + faces[1] as usize, fixed.smooth_edge_faces[1]);
            } else if s <= 0.0 && faces.len() == 2 && S::KIND == SchemeKind::Loop {
                // Loop's smooth interior edge: the ends and the opposite corners.
                sink.parent(c, a, fixed.smooth_edge[0]);
                sink.parent(c, b, fixed.smooth_edge[1]);
                let base = parent.edge_face_offsets[e] as usize;
                for i in 0..2 {
                    let f = faces[i] as usize;
                    let s0 = parent.face_offsets[f] as usize;
                    let n = parent.face_offsets[f + 1] as usize - s0;
                    let k = parent.edge_face_local[base + i] as usize;
                    let w = fixed.smooth_edge_faces[i];
                    sink.parent(c, parent.face_verts[s0 + opposite(k, n)] as usize, w);
                }
            } else {
                let mask = &mut sc.mask;
                sc.sizes.clear();
                sc.sizes.extend(faces.iter().map(|&f| {
                    let f = f as usize;
                    parent.face_offsets[f + 1] - parent.face_offsets[f]
                }));
                let en = EdgeNeighborhood::new(s, &sc.sizes);
                let pr = if s > 0.0 { Rule::Crease } else { Rule::Smooth };
                S::edge_vertex_mask(options, &en, mask, Some(pr), Some(child_rule));
                sink.parent(c, a, mask.vertex[0]);
                sink.parent(c, b, mask.vertex[1]);
                let base = parent.edge_face_offsets[e] as usize;
                for (i, &w) in mask.face.iter().enumerate() {
                    let f = faces[i] as usize;
                    if mask.face_centers {
                        sink.child(c, fb + f, w);
                    } else {
                        let s0 = parent.face_offsets[f] as usize;
                        let n = parent.face_offsets[f + 1] as usize - s0;
                        let k = parent.edge_face_local[base + i] as usize;
                        sink.parent(c, parent.face_verts[s0 + opposite(k, n)] as usize, w);
                    }
                }
            }
            sink.end(c);
        }
    }

    #[inline]
    fn vertex_points<S: Scheme, K: Sink>(
        &self,
        verts: Range<usize>,
        sink: &mut K,
        sc: &mut Scratch,
    ) {
        let (options, parent) = (self.options, self.parent);
        let fb = self.bases.1;
        let fixed = sc.fixed::<S>(options);
        for v in verts {
            let c = self.bases.0 + v;
            let pr = parent.vert_rules[v];
            let cr = self.child_rules[c];
            let edges = parent.vertex_edges(v);
            let faces = parent.vertex_faces(v);
            sink.begin(c);
            if S::KIND == SchemeKind::Bilinear || (pr == Rule::Corner && cr == Rule::Corner) {
                sink.parent(c, v, fixed.corner);
            } else if matches!(pr, Rule::Smooth | Rule::Dart) {
                let (wv, we, wf) = sc.smooth_weights::<S>(options, faces.len());
                if S::KIND != SchemeKind::Loop {
                    for &f in faces {
                        sink.child(c, fb + f as usize, wf);
                    }
                }
                for &e in edges {
                    sink.parent(c, other_end(parent, e as usize, v), we);
                }
                sink.parent(c, v, wv);
            } else if pr == Rule::Crease && cr == Rule::Crease {
                let (wv, w0, w1) = sc.crease_weights::<S>(edges.len());
                let mut end = 0;
                for &e in edges {
                    if parent.edge_sharpness[e as usize] > 0.0 {
                        let w = if end == 0 { w0 } else { w1 };
                        sink.parent(c, other_end(parent, e as usize, v), w);
                        end += 1;
                    }
                }
                sink.parent(c, v, wv);
            } else {
                sc.es.clear();
                sc.es
                    .extend(edges.iter().map(|&e| parent.edge_sharpness[e as usize]));
                // The child sharpness of each edge's half at `v`, as the refinement
                // subdivided it.
                sc.ces.clear();
                sc.ces.resize(sc.es.len(), 0.0);
                self.crease
                    .subdivide_edges_around_vertex(&sc.es, &mut sc.ces);
                let vn =
                    VertexNeighborhood::new(faces.len(), parent.vert_sharpness[v], &sc.es, &sc.ces);
                S::vertex_vertex_mask(
                    options,
                    &vn,
                    &mut sc.mask,
                    &mut sc.scratch,
                    Some(pr),
                    Some(cr),
                );
                let mask = &sc.mask;
                for (i, &w) in mask.face.iter().enumerate() {
                    if w != 0.0 {
                        sink.child(c, fb + faces[i] as usize, w);
                    }
                }
                for (i, &w) in mask.edge.iter().enumerate() {
                    if w != 0.0 {
                        sink.parent(c, other_end(parent, edges[i] as usize, v), w);
                    }
                }
                sink.parent(c, v, mask.vertex[0]);
            }
            sink.end(c);
        }
    }
}

/// Interpolates primvars from level to level of a [`Refiner`] (OpenSubdiv's
/// `Far::PrimvarRefiner`).
///
/// ```
/// use glam::DVec3;
/// use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
/// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
/// r.refine_uniform(1).unwrap();
/// let p = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let l1 = PrimvarRefiner::new(&r).interpolate(1, &p).unwrap();
/// assert_eq!(l1.len(), 9);
/// assert_eq!(l1[4], DVec3::new(0.5, 0.5, 0.0)); // the face point
/// // Under edge-only boundaries a lone quad's corner follows the crease rule: 3/4, 1/8, 1/8.
/// assert_eq!(l1[0], DVec3::new(0.125, 0.125, 0.0));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct PrimvarRefiner<'a> {
    refiner: &'a Refiner,
}

impl<'a> PrimvarRefiner<'a> {
    /// A primvar refiner over `refiner`'s levels.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// let _p = PrimvarRefiner::new(&r);
    /// ```
    pub fn new(refiner: &'a Refiner) -> Self {
        Self { refiner }
    }

    /// The refiner whose levels are interpolated.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// assert_eq!(PrimvarRefiner::new(&r).refiner().num_levels(), 1);
    /// ```
    pub fn refiner(&self) -> &'a Refiner {
        self.refiner
    }

    fn check_step(&self, level: usize) -> Result<(), SubdivError> {
        if level == 0 || level >= self.refiner.num_levels() {
            return Err(SubdivError::NoSuchLevel {
                level,
                levels: self.refiner.num_levels(),
            });
        }
        if self.refiner.weight_table(level - 1).is_none() {
            check_masks(self.refiner.scheme(), "primvar interpolation")?;
        }
        Ok(())
    }

    /// Computes the vertices of `level` (at least 1) from those of `level - 1` into `dst`.
    ///
    /// # Errors
    /// [`SubdivError::NoSuchLevel`] for level 0 or a level not refined,
    /// [`SubdivError::BufferLength`] when `src` or `dst` does not match the vertex counts,
    /// [`SubdivError::NonFinite`] naming the first value of `src` that is NaN or infinite.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// let mut dst = [0.0f64; 6];
    /// PrimvarRefiner::new(&r).interpolate_into(1, &[0.0, 3.0, 6.0], &mut dst).unwrap();
    /// // Boundary corners follow the crease rule 3/4, 1/8, 1/8 under the default edge-only mode.
    /// assert_eq!(dst, [1.125, 3.0, 4.875, 1.5, 4.5, 3.0]);
    /// ```
    pub fn interpolate_into<P: Primvar>(
        &self,
        level: usize,
        src: &[P],
        dst: &mut [P],
    ) -> Result<(), SubdivError> {
        self.check_step(level)?;
        let parent = self.refiner.level(level - 1);
        let child_vertices = self.refiner.num_vertices(level);
        if src.len() != parent.num_vertices() {
            return Err(SubdivError::BufferLength {
                what: "source primvars",
                expected: parent.num_vertices(),
                found: src.len(),
            });
        }
        if dst.len() != child_vertices {
            return Err(SubdivError::BufferLength {
                what: "destination primvars",
                expected: child_vertices,
                found: dst.len(),
            });
        }
        check_finite(level - 1, src)?;
        if let Some(t) = self.refiner.weight_table(level - 1) {
            debug_assert_eq!(t.len(), dst.len());
            t.apply(src, dst);
            return Ok(());
        }
        let options = self.refiner.options();
        let r = self.refiner.refinement(level - 1);
        let st = Step {
            options: &options,
            crease: Crease::new(options),
            parent,
            child_rules: self.refiner.vertex_rules(level),
            r,
            bases: bases(r),
        };
        struct Interpolate<'s, 'a, P>(&'s Step<'a>, &'s [P], &'s mut [P]);
        impl<P: Primvar> MaskVisitor for Interpolate<'_, '_, P> {
            type Output = ();
            fn visit<S: Scheme>(self) {
                self.0.interpolate::<S, P>(self.1, self.2);
            }
        }
        // `None` for the table schemes, refused by `check_step`.
        let _ = with_masks(self.refiner.scheme(), Interpolate(&st, src, dst));
        Ok(())
    }

    /// Computes the vertices of `level` from those of `level - 1` into a new vector.
    ///
    /// # Errors
    /// As [`interpolate_into`](Self::interpolate_into).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let mut r = Refiner::new(SchemeKind::Bilinear, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// let v = PrimvarRefiner::new(&r).interpolate(1, &[0.0f64, 3.0, 6.0]).unwrap();
    /// assert_eq!(v[3], 3.0); // face point
    /// ```
    pub fn interpolate<P: Primvar>(&self, level: usize, src: &[P]) -> Result<Vec<P>, SubdivError> {
        self.check_step(level)?;
        let n = self.refiner.num_vertices(level);
        let Some(first) = src.first() else {
            return Err(SubdivError::BufferLength {
                what: "source primvars",
                expected: self.refiner.level(level - 1).num_vertices(),
                found: 0,
            });
        };
        if let Some(t) = self.refiner.weight_table(level - 1) {
            // The weight-table schemes: every value written once, no pre-filled buffer.
            let expected = self.refiner.level(level - 1).num_vertices();
            if src.len() != expected {
                return Err(SubdivError::BufferLength {
                    what: "source primvars",
                    expected,
                    found: src.len(),
                });
            }
            check_finite(level - 1, src)?;
            debug_assert_eq!(t.len(), n);
            return Ok(t.to_vec(src));
        }
        let parent = self.refiner.level(level - 1);
        if src.len() != parent.num_vertices() {
            return Err(SubdivError::BufferLength {
                what: "source primvars",
                expected: parent.num_vertices(),
                found: src.len(),
            });
        }
        check_finite(level - 1, src)?;
        let options = self.refiner.options();
        let r = self.refiner.refinement(level - 1);
        let st = Step {
            options: &options,
            crease: Crease::new(options),
            parent,
            child_rules: self.refiner.vertex_rules(level),
            r,
            bases: bases(r),
        };
        struct ToVec<'s, 'a, P>(&'s Step<'a>, &'s [P], &'s P, usize);
        impl<P: Primvar> MaskVisitor for ToVec<'_, '_, P> {
            type Output = Vec<P>;
            fn visit<S: Scheme>(self) -> Vec<P> {
                self.0.interpolated::<S, P>(self.1, self.2, self.3)
            }
        }
        // `None` for the table schemes, refused by `check_step`.
        with_masks(self.refiner.scheme(), ToVec(&st, src, first, n)).ok_or(
            SubdivError::NotOnEngine {
                scheme: self.refiner.scheme().name(),
                what: "primvar interpolation",
            },
        )
    }

    /// The primvars of every level, base first, from the base values.
    ///
    /// # Errors
    /// [`SubdivError::BufferLength`] when `base` does not match the base vertex count,
    /// [`SubdivError::NonFinite`] for a value that is NaN or infinite (in the base, or made
    /// by overflow in a refined level).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let mut r = Refiner::new(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2])).unwrap();
    /// r.refine_uniform(2).unwrap();
    /// let all = PrimvarRefiner::new(&r).interpolate_all(&[[0.0f64; 2], [1.0, 0.0], [0.0, 1.0]]).unwrap();
    /// assert_eq!(all.len(), 3);
    /// assert_eq!(all[2].len(), r.level(2).num_vertices());
    /// ```
    pub fn interpolate_all<P: Primvar>(&self, base: &[P]) -> Result<Vec<Vec<P>>, SubdivError> {
        let n0 = self.refiner.level(0).num_vertices();
        if base.len() != n0 {
            return Err(SubdivError::BufferLength {
                what: "base primvars",
                expected: n0,
                found: base.len(),
            });
        }
        check_finite(0, base)?;
        let mut out = vec![base.to_vec()];
        for l in 1..self.refiner.num_levels() {
            let next = self.interpolate(l, &out[l - 1])?;
            out.push(next);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    //! The engine takes every weight from the scheme: a scheme that differs from
    //! Catmull-Clark in one mask only changes exactly the points that mask makes.
    use super::*;
    use crate::TopologyDescriptor;
    use krpa_scheme::{CatmullClark, Split};

    /// Catmull-Clark with its crease masks changed: crease edge points at 1/3 of the edge,
    /// crease vertex points `(1/2, 1/4, 1/4)` (the quadratic-like rule) instead of
    /// `(3/4, 1/8, 1/8)`.
    #[derive(Clone, Copy, Debug, Default)]
    struct OtherCrease;

    impl Scheme for OtherCrease {
        const KIND: SchemeKind = SchemeKind::CatmullClark;
        const SPLIT: Split = Split::ToQuads;
        const REGULAR_FACE_SIZE: usize = 4;
        const REGULAR_VALENCE: usize = 4;
        fn smooth_edge_mask(o: &Options, e: &EdgeNeighborhood<'_>, m: &mut Mask) {
            CatmullClark::smooth_edge_mask(o, e, m)
        }
        fn crease_edge_mask(_e: &EdgeNeighborhood<'_>, m: &mut Mask) {
            m.reset(2, 0, 0, false);
            m.vertex.copy_from_slice(&[2.0 / 3.0, 1.0 / 3.0]);
        }
        fn crease_vertex_mask(v: &VertexNeighborhood<'_>, m: &mut Mask, ends: [usize; 2]) {
            m.reset(1, v.num_edges(), 0, false);
            m.vertex[0] = 0.5;
            m.edge[ends[0]] = 0.25;
            m.edge[ends[1]] = 0.25;
        }
        fn smooth_vertex_mask(v: &VertexNeighborhood<'_>, m: &mut Mask) {
            CatmullClark::smooth_vertex_mask(v, m)
        }
        fn smooth_limit_mask(v: &VertexNeighborhood<'_>, m: &mut Mask) {
            CatmullClark::smooth_limit_mask(v, m)
        }
        fn crease_limit_mask(v: &VertexNeighborhood<'_>, m: &mut Mask, ends: [usize; 2]) {
            CatmullClark::crease_limit_mask(v, m, ends)
        }
        fn smooth_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
            CatmullClark::smooth_tangent_masks(v, t1, t2)
        }
        fn crease_tangent_masks(
            v: &VertexNeighborhood<'_>,
            t1: &mut Mask,
            t2: &mut Mask,
            ends: [usize; 2],
        ) {
            CatmullClark::crease_tangent_masks(v, t1, t2, ends)
        }
        fn corner_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
            CatmullClark::corner_tangent_masks(v, t1, t2)
        }
    }

    /// One step of `S` over the refinement of `r` from level 0.
    fn step<S: Scheme>(r: &Refiner, p: &[f64]) -> Vec<f64> {
        let options = r.options();
        let rf = r.refinement(0);
        let st = Step {
            options: &options,
            crease: Crease::new(options),
            parent: r.level(0),
            child_rules: r.vertex_rules(1),
            r: rf,
            bases: bases(rf),
        };
        let mut out = vec![0.0; r.num_vertices(1)];
        st.interpolate::<S, f64>(p, &mut out);
        out
    }

    #[test]
    fn changing_a_crease_mask_changes_the_refined_points() {
        // A 3x1 strip of quads (open: its boundary is infinitely sharp) with the scalar
        // primvar x + 10 y: boundary edge points and boundary vertex points follow the
        // crease masks, interior ones the smooth masks.
        let fv = [0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6];
        let d = TopologyDescriptor::new(8, &[4; 3], &fv);
        let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
        r.refine_uniform(1).unwrap();
        let p: Vec<f64> = (0..8)
            .map(|i| (i % 4) as f64 + 10.0 * (i / 4) as f64)
            .collect();
        let cc = step::<CatmullClark>(&r, &p);
        // The engine's own result is Catmull-Clark's.
        assert_eq!(cc, PrimvarRefiner::new(&r).interpolate(1, &p).unwrap());
        let other = step::<OtherCrease>(&r, &p);
        let (rf, l0) = (r.refinement(0), r.level(0));
        // Vertex 1 on the boundary: crease neighbours 0 and 2.
        let v1 = rf.vertex_child_vertex(1);
        assert_eq!(cc[v1], 0.75 * p[1] + 0.125 * (p[0] + p[2]));
        assert_eq!(other[v1], 0.5 * p[1] + 0.25 * (p[0] + p[2]));
        // A boundary edge (its child edges stay sharp): the crease edge mask.
        let e = l0.find_edge(1, 2).unwrap();
        let c = rf.edge_child_vertex(e);
        let [a, b] = l0.edge_vertices(e);
        assert_eq!(cc[c], 0.5 * (p[a as usize] + p[b as usize]));
        assert_eq!(
            other[c],
            2.0 / 3.0 * p[a as usize] + 1.0 / 3.0 * p[b as usize]
        );
        // Face points and the interior edges are the smooth rules, unchanged.
        for f in 0..3 {
            let c = rf.face_child_vertex(f).unwrap();
            assert_eq!(cc[c], other[c]);
        }
        let e = l0.find_edge(1, 5).unwrap();
        let c = rf.edge_child_vertex(e);
        assert_eq!(cc[c], other[c]);
    }
}
