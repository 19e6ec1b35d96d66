//! The three schemes of OpenSubdiv: bilinear, Catmull-Clark and Loop.

use crate::{
    EdgeNeighborhood, LoopWeights, Mask, Options, Rule, Scheme, SchemeKind, Split,
    TriangleSubdivision, VertexNeighborhood,
};
use core::f64::consts::PI;

/// Bilinear subdivision: face centroids, edge midpoints, vertices kept; sharpness has no
/// effect and every point is its own limit (OpenSubdiv's `SCHEME_BILINEAR`).
///
/// ```
/// use krpa_scheme::{Bilinear, EdgeNeighborhood, Mask, Options, Scheme};
/// let mut m = Mask::new();
/// Bilinear::edge_vertex_mask(&Options::default(), &EdgeNeighborhood::new(0.0, &[4, 4]), &mut m, None, None);
/// assert_eq!(m.vertex, vec![0.5, 0.5]);
/// assert!(m.face.is_empty());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Bilinear;

/// Catmull-Clark subdivision (Catmull and Clark, *Recursively generated B-spline surfaces on
/// arbitrary topological meshes*, CAD 10(6), 1978) with the crease rules of DeRose, Kass and
/// Truong (1998), as in OpenSubdiv's `SCHEME_CATMARK`.
///
/// The smooth vertex point of valence `n` is `(n-2)/n V + 1/n^2 sum E_i + 1/n^2 sum F_i`
/// with `E_i` the neighbouring vertices and `F_i` the new face points.
///
/// ```
/// use krpa_scheme::{CatmullClark, Mask, Scheme, VertexNeighborhood};
/// let (mut m, v) = (Mask::new(), VertexNeighborhood::new(3, 0.0, &[0.0; 3], &[0.0; 3]));
/// CatmullClark::smooth_vertex_mask(&v, &mut m);
/// assert_eq!(m.vertex, vec![1.0 / 3.0]);
/// assert_eq!(m.edge, vec![1.0 / 9.0; 3]);
/// assert!(m.face_centers);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct CatmullClark;

/// Loop subdivision of triangle meshes (C. Loop, *Smooth Subdivision Surfaces Based on
/// Triangles*, M.S. thesis, University of Utah, 1987) with Loop's original
/// `beta = (5/8 - (3/8 + 1/4 cos(2 pi / n))^2) / n`, as in OpenSubdiv's `SCHEME_LOOP`, or
/// Warren's `beta = 3 / (8 n)` when [`Options::loop_weights`] is [`LoopWeights::Warren`]
/// (the `*_with` masks read the option; tangents do not depend on `beta`).
///
/// ```
/// use krpa_scheme::{Loop, Mask, Scheme, VertexNeighborhood};
/// let (mut m, v) = (Mask::new(), VertexNeighborhood::new(6, 0.0, &[0.0; 6], &[0.0; 6]));
/// Loop::smooth_vertex_mask(&v, &mut m);
/// assert_eq!(m.vertex, vec![0.625]);
/// assert_eq!(m.edge, vec![0.0625; 6]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Loop;

fn corner_tangents(vertex: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask, scale: f64) {
    let n = vertex.num_edges().max(2);
    t1.reset(1, n, 0, false);
    t2.reset(1, n, 0, false);
    t1.vertex[0] = -scale;
    t1.edge[0] = scale;
    t2.vertex[0] = -scale;
    t2.edge[1] = scale;
}

fn crease_vertex(
    vertex: &VertexNeighborhood<'_>,
    mask: &mut Mask,
    ends: [usize; 2],
    v: f64,
    e: f64,
) {
    let n = vertex.num_edges();
    mask.reset(1, n, 0, false);
    mask.vertex[0] = v;
    if let Some(w) = mask.edge.get_mut(ends[0]) {
        *w = e;
    }
    if let Some(w) = mask.edge.get_mut(ends[1]) {
        *w = e;
    }
}

impl Bilinear {
    /// The bilinear edge point: the midpoint `E = 1/2 V_0 + 1/2 V_1` of an edge's two end
    /// vertices (the weights of [`Scheme::crease_edge_mask`], which bilinear subdivision
    /// uses for every edge). OpenSubdiv's Bfr builds its linear patch of an n-gon from these
    /// midpoints and the face centroid (`Bfr::Surface` for linear face-varying data).
    ///
    /// ```
    /// use krpa_scheme::Bilinear;
    /// let [a, b] = Bilinear::EDGE_POINT;
    /// assert_eq!(a * 2.0 + b * 4.0, 3.0);
    /// ```
    pub const EDGE_POINT: [f64; 2] = [0.5, 0.5];
}

impl Scheme for Bilinear {
    const KIND: SchemeKind = SchemeKind::Bilinear;
    const SPLIT: Split = Split::ToQuads;
    const REGULAR_FACE_SIZE: usize = 4;
    const REGULAR_VALENCE: usize = 4;

    fn smooth_edge_mask(_o: &Options, e: &EdgeNeighborhood<'_>, mask: &mut Mask) {
        Self::crease_edge_mask(e, mask);
    }
    fn crease_vertex_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask, _ends: [usize; 2]) {
        Self::corner_vertex_mask(v, mask);
    }
    fn smooth_vertex_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        Self::corner_vertex_mask(v, mask);
    }
    fn smooth_limit_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        Self::corner_vertex_mask(v, mask);
    }
    fn crease_limit_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask, _ends: [usize; 2]) {
        Self::corner_vertex_mask(v, mask);
    }
    fn smooth_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
        corner_tangents(v, t1, t2, 1.0);
    }
    fn crease_tangent_masks(
        v: &VertexNeighborhood<'_>,
        t1: &mut Mask,
        t2: &mut Mask,
        _ends: [usize; 2],
    ) {
        corner_tangents(v, t1, t2, 1.0);
    }
    fn corner_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
        corner_tangents(v, t1, t2, 1.0);
    }
    fn edge_vertex_mask(
        _o: &Options,
        e: &EdgeNeighborhood<'_>,
        mask: &mut Mask,
        _p: Option<Rule>,
        _c: Option<Rule>,
    ) {
        Self::crease_edge_mask(e, mask);
    }
    fn vertex_vertex_mask(
        _o: &Options,
        v: &VertexNeighborhood<'_>,
        mask: &mut Mask,
        _scratch: &mut Mask,
        _p: Option<Rule>,
        _c: Option<Rule>,
    ) {
        Self::corner_vertex_mask(v, mask);
    }
}

impl Scheme for CatmullClark {
    const KIND: SchemeKind = SchemeKind::CatmullClark;
    const SPLIT: Split = Split::ToQuads;
    const REGULAR_FACE_SIZE: usize = 4;
    const REGULAR_VALENCE: usize = 4;

    /// `1/4` on both ends and `1/(2 m)` on each of the `m` face centres, or the smooth
    /// triangle weights (see [`TriangleSubdivision::Smooth`]).
    fn smooth_edge_mask(options: &Options, edge: &EdgeNeighborhood<'_>, mask: &mut Mask) {
        let m = edge.face_sizes.len();
        mask.reset(2, 0, m, true);
        let (tri0, tri1) = if m == 2 && options.triangle_subdivision == TriangleSubdivision::Smooth
        {
            (edge.face_sizes[0] == 3, edge.face_sizes[1] == 3)
        } else {
            (false, false)
        };
        if tri0 || tri1 {
            const TRI: f64 = 0.470;
            let f0 = if tri0 { TRI } else { 0.25 };
            let f1 = if tri1 { TRI } else { 0.25 };
            let f = 0.5 * (f0 + f1);
            let v = 0.5 * (1.0 - 2.0 * f);
            mask.vertex.fill(v);
            mask.face.fill(f);
        } else {
            mask.vertex.fill(0.25);
            let f = if m == 2 { 0.25 } else { 0.5 / m as f64 };
            mask.face.fill(f);
        }
    }
    /// `3/4` on the vertex, `1/8` on the two crease neighbours.
    fn crease_vertex_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask, ends: [usize; 2]) {
        crease_vertex(v, mask, ends, 0.75, 0.125);
    }
    fn smooth_vertex_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        let n = v.num_faces;
        mask.reset(1, n, n, true);
        let nf = n as f64;
        mask.vertex[0] = (nf - 2.0) / nf;
        let w = 1.0 / (nf * nf);
        mask.edge.fill(w);
        mask.face.fill(w);
    }
    /// Valence 4: `4/9, 1/9, 1/36`; else `f = 1/(n(n+5))`, `e = 4 f`, `v = 1 - n(e + f)`
    /// (Halstead, Kass and DeRose, *Efficient, fair interpolation using Catmull-Clark
    /// surfaces*, SIGGRAPH 1993). Face weights are on the vertices opposite in each quad.
    fn smooth_limit_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        let n = v.num_faces;
        if n == 2 {
            Self::corner_vertex_mask(v, mask);
            return;
        }
        mask.reset(1, n, n, false);
        if n == 4 {
            mask.vertex[0] = 4.0 / 9.0;
            mask.edge.fill(1.0 / 9.0);
            mask.face.fill(1.0 / 36.0);
        } else {
            let nf = n as f64;
            let f = 1.0 / (nf * (nf + 5.0));
            let e = 4.0 * f;
            mask.vertex[0] = 1.0 - nf * (e + f);
            mask.edge.fill(e);
            mask.face.fill(f);
        }
    }
    /// The cubic B-spline limit along the crease: `2/3`, `1/6`, `1/6`.
    fn crease_limit_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask, ends: [usize; 2]) {
        crease_vertex(v, mask, ends, 2.0 / 3.0, 1.0 / 6.0);
    }
    /// Valence 4: the bicubic B-spline derivative masks; otherwise the eigenvector masks
    /// `e_i = 4 cos(2 pi i / n)`, `f_i = (cos(2 pi i/n) + cos(2 pi (i+1)/n)) / (4 lambda - 1)`
    /// with `lambda` the subdominant eigenvalue; `t2` is `t1` rotated by one edge.
    fn smooth_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
        let n = v.num_faces;
        if n == 2 {
            Self::corner_tangent_masks(v, t1, t2);
            return;
        }
        t1.reset(1, n, n, false);
        t2.reset(1, n, n, false);
        if n == 4 {
            t1.edge.copy_from_slice(&[4.0, 0.0, -4.0, 0.0]);
            t1.face.copy_from_slice(&[1.0, -1.0, -1.0, 1.0]);
            t2.edge.copy_from_slice(&[0.0, 4.0, 0.0, -4.0]);
            t2.face.copy_from_slice(&[1.0, 1.0, -1.0, -1.0]);
            return;
        }
        let theta = 2.0 * PI / n as f64;
        let cos_t = theta.cos();
        let cos_half = (theta * 0.5).cos();
        let lambda = 5.0 / 16.0 + (1.0 / 16.0) * (cos_t + cos_half * (2.0 * (9.0 + cos_t)).sqrt());
        let face_scale = 1.0 / (4.0 * lambda - 1.0);
        for i in 0..n {
            let ci = (i as f64 * theta).cos();
            let cj = ((i + 1) as f64 * theta).cos();
            t1.edge[i] = 4.0 * ci;
            t1.face[i] = face_scale * (ci + cj);
        }
        for i in 0..n {
            let j = (i + n - 1) % n;
            t2.edge[i] = t1.edge[j];
            t2.face[i] = t1.face[j];
        }
    }
    /// Along the crease `(e[ends0] - e[ends1]) / 2`; across it the regular B-spline
    /// cross-derivative, the formulae of Biermann, Levin and Zorin (*Piecewise smooth
    /// subdivision surfaces with normal control*, SIGGRAPH 2000) for other valences, and the
    /// average of the boundary edges for a single face.
    fn crease_tangent_masks(
        v: &VertexNeighborhood<'_>,
        t1: &mut Mask,
        t2: &mut Mask,
        ends: [usize; 2],
    ) {
        let ne = v.num_edges();
        let nf = v.num_faces;
        t1.reset(1, ne, nf, false);
        t2.reset(1, ne, nf, false);
        let [e0, e1] = ends;
        if e0 >= ne || e1 >= ne || e1 < e0 {
            return;
        }
        t1.edge[e0] = 0.5;
        t1.edge[e1] = -0.5;
        let interior = e1 - e0 - 1;
        let set = |m: &mut Vec<f64>, i: usize, w: f64| {
            if let Some(x) = m.get_mut(i) {
                *x = w;
            }
        };
        if interior == 1 {
            t2.vertex[0] = -4.0 / 6.0;
            set(&mut t2.edge, e0, -1.0 / 6.0);
            set(&mut t2.edge, e0 + 1, 4.0 / 6.0);
            set(&mut t2.edge, e1, -1.0 / 6.0);
            set(&mut t2.face, e0, 1.0 / 6.0);
            set(&mut t2.face, e0 + 1, 1.0 / 6.0);
        } else if interior > 1 {
            let k = (interior + 1) as f64;
            let theta = PI / k;
            let (sin_t, cos_t) = theta.sin_cos();
            let denom = 1.0 / (k * (3.0 + cos_t));
            let r = (cos_t + 1.0) / sin_t;
            t2.vertex[0] = 4.0 * r * (cos_t - 1.0) * denom;
            let cw = -r * (1.0 + 2.0 * cos_t) * denom;
            set(&mut t2.edge, e0, cw);
            set(&mut t2.edge, e1, cw);
            set(&mut t2.face, e0, sin_t * denom);
            let mut s_next = sin_t;
            for i in 1..=interior {
                let s_i = s_next;
                s_next = ((i + 1) as f64 * theta).sin();
                set(&mut t2.edge, e0 + i, 4.0 * s_i * denom);
                set(&mut t2.face, e0 + i, (s_i + s_next) * denom);
            }
        } else {
            t2.vertex[0] = -6.0;
            set(&mut t2.edge, e0, 3.0);
            set(&mut t2.edge, e1, 3.0);
        }
    }
    fn corner_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
        corner_tangents(v, t1, t2, 1.0);
    }
}

/// The smooth vertex mask of a Loop-type scheme with neighbour weight `beta` at valence
/// `n`: `beta` on each neighbour and `1 - n beta` on the vertex.
fn loop_vertex(n: usize, beta: f64, mask: &mut Mask) {
    mask.reset(1, n, 0, false);
    mask.vertex[0] = 1.0 - beta * n as f64;
    mask.edge.fill(beta);
}

/// The limit mask that goes with the smooth rule of [`loop_vertex`]: `chi` on each
/// neighbour and `1 - n chi` on the vertex, `chi = 1 / (n + 3 / (8 beta))`.
///
/// Derivation (Loop 1987, section 3.3; Warren and Weimer 2002, section 8.2): in the
/// 1-ring of a smooth vertex `v` with neighbours `e_i`, one step maps `v` to
/// `(1 - n beta) v + beta S` and each `e_i` to `3/8 v + 3/8 e_i + 1/8 (e_{i-1} + e_{i+1})`,
/// so the neighbour sum `S = sum e_i` goes to `3/8 n v + 5/8 S`. On the invariant pair
/// `(v, S)` the step matrix is `[[1 - n beta, beta], [3n/8, 5/8]]`, whose dominant
/// eigenvalue is 1 with left eigenvector `l = (3n/8, beta)`: `l (v, S)` is unchanged by a
/// step, so the limit is `(3n/8 v + beta S) / (3n/8 + n beta)`, that is
/// `chi = beta / (3n/8 + n beta) = 1 / (n + 3 / (8 beta))` per neighbour. For `beta = 1/16`
/// (valence 6) `chi = 1/12`.
fn loop_limit(n: usize, beta: f64, mask: &mut Mask) {
    mask.reset(1, n, 0, false);
    if n == 0 || beta <= 0.0 {
        mask.vertex[0] = 1.0;
        return;
    }
    let nf = n as f64;
    let chi = 1.0 / (nf + 3.0 / (8.0 * beta));
    mask.vertex[0] = 1.0 - chi * nf;
    mask.edge.fill(chi);
}

impl Scheme for Loop {
    const KIND: SchemeKind = SchemeKind::Loop;
    const SPLIT: Split = Split::ToTriangles;
    const REGULAR_FACE_SIZE: usize = 3;
    const REGULAR_VALENCE: usize = 6;

    /// `3/8` on both ends and `1/8` on the vertex opposite the edge in each of the two
    /// triangles (`1/4 / m` each for `m != 2` faces).
    fn smooth_edge_mask(_o: &Options, edge: &EdgeNeighborhood<'_>, mask: &mut Mask) {
        let m = edge.face_sizes.len();
        mask.reset(2, 0, m, false);
        mask.vertex.fill(0.375);
        let mut f = 0.125;
        if m != 2 {
            f *= 2.0 / m as f64;
        }
        mask.face.fill(f);
    }
    fn crease_vertex_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask, ends: [usize; 2]) {
        crease_vertex(v, mask, ends, 0.75, 0.125);
    }
    /// Loop's original weight, [`LoopWeights::Loop`]'s `beta` on each neighbour.
    fn smooth_vertex_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        loop_vertex(v.num_faces, LoopWeights::Loop.beta(v.num_faces), mask);
    }
    /// `beta` from [`Options::loop_weights`] (Loop's original or Warren's `3 / (8 n)`).
    fn smooth_vertex_mask_with(options: &Options, v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        loop_vertex(v.num_faces, options.loop_weights.beta(v.num_faces), mask);
    }
    /// `chi = 1 / (n + 3 / (8 beta))` per neighbour (`1/12` at valence 6), `1 - n chi` on
    /// the vertex (Loop 1987, section 3.3), with Loop's original `beta`.
    fn smooth_limit_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        let n = v.num_faces;
        if n == 6 {
            mask.reset(1, n, 0, false);
            mask.vertex[0] = 0.5;
            mask.edge.fill(1.0 / 12.0);
        } else {
            loop_limit(n, LoopWeights::Loop.beta(n), mask);
        }
    }
    /// The limit of [`smooth_vertex_mask_with`](Scheme::smooth_vertex_mask_with):
    /// `chi = 1 / (n + 3 / (8 beta))` with `beta` from [`Options::loop_weights`]
    /// (for Warren's `beta = 3 / (8 n)`, `chi = 1 / (2 n)` for `n > 3`, `1/5` for `n = 3`).
    fn smooth_limit_mask_with(options: &Options, v: &VertexNeighborhood<'_>, mask: &mut Mask) {
        match options.loop_weights {
            LoopWeights::Loop => Self::smooth_limit_mask(v, mask),
            w => loop_limit(v.num_faces, w.beta(v.num_faces), mask),
        }
    }
    fn crease_limit_mask(v: &VertexNeighborhood<'_>, mask: &mut Mask, ends: [usize; 2]) {
        crease_vertex(v, mask, ends, 4.0 / 6.0, 1.0 / 6.0);
    }
    /// `t1_i = cos(2 pi i / n)`, `t2_i = sin(2 pi i / n)` on the neighbours.
    fn smooth_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
        let n = v.num_faces;
        t1.reset(1, n, 0, false);
        t2.reset(1, n, 0, false);
        if n == 6 {
            let r = 0.5 * 1.732_050_807_568_877_3_f64;
            t1.edge.copy_from_slice(&[1.0, 0.5, -0.5, -1.0, -0.5, 0.5]);
            t2.edge.copy_from_slice(&[0.0, r, r, 0.0, -r, -r]);
            return;
        }
        let a = 2.0 * PI / n as f64;
        for i in 0..n {
            let (s, c) = (a * i as f64).sin_cos();
            t1.edge[i] = c;
            t2.edge[i] = s;
        }
    }
    /// OpenSubdiv's scaled boundary formulae (see `sdc/loopScheme.h`): `1.5 (e0 - e1)` along
    /// the crease and, across it, the regular, low-valence or sine-weighted irregular mask.
    fn crease_tangent_masks(
        v: &VertexNeighborhood<'_>,
        t1: &mut Mask,
        t2: &mut Mask,
        ends: [usize; 2],
    ) {
        let ne = v.num_edges();
        t1.reset(1, ne, 0, false);
        t2.reset(1, ne, 0, false);
        let [e0, e1] = ends;
        if e0 >= ne || e1 >= ne || e1 < e0 {
            return;
        }
        t1.edge[e0] = 1.5;
        t1.edge[e1] = -1.5;
        let interior = e1 - e0 - 1;
        if interior == 2 {
            let r3 = 1.732_050_807_568_877_3_f64;
            let r3h = r3 * 0.5;
            t2.vertex[0] = -r3;
            t2.edge[e0] = -r3h;
            t2.edge[e1] = -r3h;
            t2.edge[e0 + 1] = r3;
            t2.edge[e0 + 2] = r3;
        } else if interior > 2 {
            let theta = PI / (interior + 1) as f64;
            let cw = -3.0 * theta.sin();
            t2.edge[e0] = cw;
            t2.edge[e1] = cw;
            let ec = -3.0 * 2.0 * (theta.cos() - 1.0);
            for i in 1..=interior {
                t2.edge[e0 + i] = ec * (i as f64 * theta).sin();
            }
        } else if interior == 1 {
            t2.vertex[0] = -3.0;
            t2.edge[e0 + 1] = 3.0;
        } else {
            t2.vertex[0] = -6.0;
            t2.edge[e0] = 3.0;
            t2.edge[e1] = 3.0;
        }
    }
    fn corner_tangent_masks(v: &VertexNeighborhood<'_>, t1: &mut Mask, t2: &mut Mask) {
        corner_tangents(v, t1, t2, 3.0);
    }
}
