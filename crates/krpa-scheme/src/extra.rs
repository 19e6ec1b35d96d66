//! Rules of the schemes OpenSubdiv does not have: Kobbelt's sqrt(3), Doo-Sabin, the
//! modified butterfly, the mid-edge scheme and Kobbelt's interpolatory quad scheme.
//!
//! These schemes have no crease rules and do not take part in [`SchemeKind`](crate::SchemeKind)
//! (which selects OpenSubdiv's three); each is a zero-sized type whose associated functions
//! and constants give its weights. The refinement (the topological split and the loops that
//! apply these weights) is in `krpa-subdiv`.

use core::f64::consts::PI;

use crate::Mask;

/// Kobbelt's sqrt(3) subdivision of triangle meshes (L. Kobbelt, *sqrt(3)-Subdivision*,
/// SIGGRAPH 2000, pp. 103-112).
///
/// One step inserts the centroid of every triangle (weights 1/3), flips every old interior
/// edge and smooths every old interior vertex of valence `n` to
/// `(1 - alpha_n) p + alpha_n / n * sum p_i` with `alpha_n = (4 - 2 cos(2 pi / n)) / 9`
/// (Kobbelt 2000). For `n = 6`, `alpha_6 = (4 - 1) / 9 = 1/3`.
///
/// Boundaries (the paper's boundary rule): in odd steps boundary vertices stay fixed and
/// boundary edges are not flipped; in even steps every boundary edge is trisected by the
/// ternary cubic B-spline rule, whose masks are [`BOUNDARY_VERTEX`](Self::BOUNDARY_VERTEX)
/// (`(4, 19, 4) / 27`) for an old boundary vertex and [`BOUNDARY_EDGE`](Self::BOUNDARY_EDGE)
/// (`(1, 16, 10) / 27`) for the new point of an edge next to its nearer end.
///
/// Creases (krpa-subdiv's engine; Kobbelt's boundary rule carried over to a crease, the
/// boundary being the crease with one face): an edge of sharpness `s >= 1` is kept in odd
/// steps and trisected by the same masks in even steps, its pieces sharpness `s - 1`, so
/// after every two steps a crease chain is the ternary cubic B-spline rule applied to the
/// chain ([`crate::CurveRule::TernaryCubicBSpline`]); a crease vertex stays fixed in odd
/// steps, a corner (three or more crease edges, or a sharp vertex) in all, and where a chain
/// ends the new point uses [`CREASE_END_EDGE`](Self::CREASE_END_EDGE). A semi-sharp edge
/// (`0 < s < 1`) is flipped as a smooth edge; a vertex whose rule changes with the decay
/// blends the two rules by OpenSubdiv's fractional weight
/// ([`crate::Crease::fractional_weight`]).
///
/// ```
/// use krpa_scheme::Sqrt3;
/// assert!((Sqrt3::alpha(6) - 1.0 / 3.0).abs() < 1e-15);
/// let (own, each) = Sqrt3::vertex_weights(5);
/// assert!((own + 5.0 * each - 1.0).abs() < 1e-15);
/// assert_eq!(Sqrt3::BOUNDARY_VERTEX.iter().sum::<f64>(), 1.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Sqrt3;

impl Sqrt3 {
    /// Weight of each corner in the new face point (the centroid).
    ///
    /// ```
    /// assert_eq!(3.0 * krpa_scheme::Sqrt3::FACE, 1.0);
    /// ```
    pub const FACE: f64 = 1.0 / 3.0;
    /// The boundary vertex rule of even steps, `(previous, vertex, next)`: `(4, 19, 4) / 27`,
    /// the ternary cubic B-spline rule at an old point.
    ///
    /// ```
    /// let w = krpa_scheme::Sqrt3::BOUNDARY_VERTEX;
    /// assert_eq!((w[0] * 27.0, w[1] * 27.0), (4.0, 19.0));
    /// ```
    pub const BOUNDARY_VERTEX: [f64; 3] = [4.0 / 27.0, 19.0 / 27.0, 4.0 / 27.0];
    /// The new point on a boundary edge `(a, b)` nearer to `a`, in even steps, as weights of
    /// `(a's other boundary neighbour, a, b)`: `(1, 16, 10) / 27`.
    ///
    /// ```
    /// // On a straight line with points at 0, 1 and 2 the new point is at 4/3: a third of
    /// // the way from a = 1 to b = 2.
    /// let w = krpa_scheme::Sqrt3::BOUNDARY_EDGE;
    /// assert!((w[1] * 1.0 + w[2] * 2.0 - 4.0 / 3.0).abs() < 1e-15);
    /// ```
    pub const BOUNDARY_EDGE: [f64; 3] = [1.0 / 27.0, 16.0 / 27.0, 10.0 / 27.0];
    /// The new point on a crease edge `(a, b)` nearer to `a` where the crease chain ends at
    /// `a` (a corner, a vertex of one or of three or more crease edges, or a sharp vertex):
    /// [`BOUNDARY_EDGE`](Self::BOUNDARY_EDGE) on the phantom point `2 a - b` beyond `a`, as
    /// weights of `(a, b)`: `(2, 1) / 3`. With the phantom, the vertex rule
    /// [`BOUNDARY_VERTEX`](Self::BOUNDARY_VERTEX) keeps `a` fixed, so the crease curve ends
    /// at the corner (the end condition of an interpolated end point of a uniform cubic
    /// B-spline, as OpenSubdiv's phantom points at boundary corners).
    ///
    /// ```
    /// use krpa_scheme::Sqrt3;
    /// let [e0, e1, e2] = Sqrt3::BOUNDARY_EDGE;
    /// let [a, b] = Sqrt3::CREASE_END_EDGE;
    /// // a = 0, b = 1, phantom -1: (1 (-1) + 16 (0) + 10 (1)) / 27 = 1/3 = a 0 + b 1.
    /// assert!((e0 * -1.0 + e2 - b).abs() < 1e-15 && (a + b - 1.0).abs() < 1e-15);
    /// assert!((2.0 * e0 + e1 - a).abs() < 1e-15);
    /// ```
    pub const CREASE_END_EDGE: [f64; 2] = [2.0 / 3.0, 1.0 / 3.0];

    /// `alpha_n = (4 - 2 cos(2 pi / n)) / 9` for an interior vertex of valence `n >= 1`.
    ///
    /// ```
    /// // n = 3: (4 + 1) / 9; n = 4: 4 / 9.
    /// assert!((krpa_scheme::Sqrt3::alpha(3) - 5.0 / 9.0).abs() < 1e-15);
    /// assert!((krpa_scheme::Sqrt3::alpha(4) - 4.0 / 9.0).abs() < 1e-15);
    /// ```
    pub fn alpha(valence: usize) -> f64 {
        let n = valence.max(1) as f64;
        (4.0 - 2.0 * (2.0 * PI / n).cos()) / 9.0
    }

    /// `(1 - alpha_n, alpha_n / n)`: the weight of the vertex itself and of each of its `n`
    /// neighbours in the smoothing rule.
    ///
    /// ```
    /// let (own, each) = krpa_scheme::Sqrt3::vertex_weights(6);
    /// assert!((own - 2.0 / 3.0).abs() < 1e-15 && (each - 1.0 / 18.0).abs() < 1e-15);
    /// ```
    pub fn vertex_weights(valence: usize) -> (f64, f64) {
        let a = Self::alpha(valence);
        (1.0 - a, a / valence.max(1) as f64)
    }

    /// `(1 - beta_n, beta_n / n)` with `beta_n = 3 alpha_n / (1 + 3 alpha_n)`: the limit
    /// position of an interior vertex of valence `n` whose neighbourhood is refined by the
    /// interior rules (closed meshes).
    ///
    /// Derivation: after a step the neighbours of `p` are the centroids of its faces, so the
    /// vertex and the mean `q` of its neighbours evolve by `p' = (1 - alpha) p + alpha q`,
    /// `q' = (p + 2 q) / 3`; the left eigenvector of that 2 x 2 matrix for the eigenvalue 1
    /// is `(1, 3 alpha) / (1 + 3 alpha)`, the other eigenvalue `2/3 - alpha` is below 1.
    ///
    /// ```
    /// // Regular vertex: alpha_6 = 1/3, beta_6 = 1/2, halfway to the mean of the ring.
    /// let (own, each) = krpa_scheme::Sqrt3::limit_weights(6);
    /// assert!((own - 0.5).abs() < 1e-15 && (6.0 * each - 0.5).abs() < 1e-15);
    /// ```
    pub fn limit_weights(valence: usize) -> (f64, f64) {
        let a = Self::alpha(valence);
        let b = 3.0 * a / (1.0 + 3.0 * a);
        (1.0 - b, b / valence.max(1) as f64)
    }

    /// Writes the smoothing mask of an interior vertex of valence `n` into `mask`: the
    /// vertex weight in `mask.vertex[0]`, the neighbour weights in `mask.edge`.
    ///
    /// ```
    /// use krpa_scheme::{Mask, Sqrt3};
    /// let mut m = Mask::new();
    /// Sqrt3::vertex_mask(7, &mut m);
    /// assert_eq!(m.edge.len(), 7);
    /// assert!((m.sum() - 1.0).abs() < 1e-15);
    /// ```
    pub fn vertex_mask(valence: usize, mask: &mut Mask) {
        let (own, each) = Self::vertex_weights(valence);
        mask.reset(1, valence, 0, false);
        mask.vertex[0] = own;
        mask.edge.fill(each);
    }
}

/// Doo-Sabin subdivision of polygon meshes (D. Doo and M. Sabin, *Behaviour of recursive
/// division surfaces near extraordinary points*, CAD 10(6), 1978, pp. 356-360).
///
/// A dual scheme: every corner `(f, v)` of an `n`-gon `f` with vertices `p_0 = v, p_1, ...,
/// p_{n-1}` (in face order) becomes a new vertex `sum alpha_i p_i` with
/// `alpha_0 = (n + 5) / (4n)` and `alpha_i = (3 + 2 cos(2 pi i / n)) / (4n)` for `i > 0`.
/// New faces: one per old face (its corner points), one per interior edge (a quad) and one
/// per interior vertex (an `n`-gon for valence `n`). For quads this is the biquadratic
/// B-spline rule `(9, 3, 1, 3) / 16`.
///
/// ```
/// use krpa_scheme::DooSabin;
/// let mut w = Vec::new();
/// DooSabin::corner_weights(4, &mut w);
/// assert_eq!(w, vec![9.0 / 16.0, 3.0 / 16.0, 1.0 / 16.0, 3.0 / 16.0]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct DooSabin;

impl DooSabin {
    /// `alpha_i` of an `n`-gon (`n >= 1`): the weight of the corner `i` steps after the one
    /// the new point belongs to.
    ///
    /// ```
    /// // Triangle: alpha_0 = 8/12, alpha_1 = alpha_2 = (3 - 1) / 12.
    /// assert!((krpa_scheme::DooSabin::weight(3, 0) - 2.0 / 3.0).abs() < 1e-15);
    /// assert!((krpa_scheme::DooSabin::weight(3, 1) - 1.0 / 6.0).abs() < 1e-15);
    /// ```
    pub fn weight(n: usize, i: usize) -> f64 {
        let nf = n.max(1) as f64;
        if i.is_multiple_of(n.max(1)) {
            (nf + 5.0) / (4.0 * nf)
        } else {
            (3.0 + 2.0 * (2.0 * PI * i as f64 / nf).cos()) / (4.0 * nf)
        }
    }

    /// Writes the `n` weights `alpha_0 .. alpha_{n-1}` into `out` (cleared first). Exact
    /// quarters and sixteenths for the quad, so that regular meshes give the biquadratic
    /// B-spline to rounding.
    ///
    /// ```
    /// let mut w = Vec::new();
    /// krpa_scheme::DooSabin::corner_weights(6, &mut w);
    /// assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    /// ```
    pub fn corner_weights(n: usize, out: &mut Vec<f64>) {
        out.clear();
        if n == 4 {
            out.extend_from_slice(&[9.0 / 16.0, 3.0 / 16.0, 1.0 / 16.0, 3.0 / 16.0]);
            return;
        }
        out.extend((0..n).map(|i| Self::weight(n, i)));
    }

    /// The corner weights of an `n`-gon (`n >= 1`) split into a constant and a first
    /// harmonic, `[own, mean, harmonic]`: with `theta_i = 2 pi i / n`,
    /// `alpha_i = [i = 0] own + mean + harmonic cos(theta_i)`, that is `own = 1/4`,
    /// `mean = 3 / (4n)`, `harmonic = 1 / (2n)` (from `alpha_0 = (n + 5) / (4n)` and
    /// `alpha_i = (3 + 2 cos theta_i) / (4n)`). Since
    /// `cos(theta_i - theta_k) = cos theta_i cos theta_k + sin theta_i sin theta_k`, the corner
    /// point `k` is `own p_k + mean sum p_i + harmonic (cos theta_k C + sin theta_k S)` with
    /// `C = sum cos theta_i p_i` and `S = sum sin theta_i p_i` (see
    /// [`harmonic`](Self::harmonic)): all `n` corner points of a face in `O(n)` instead of
    /// `O(n^2)`.
    ///
    /// ```
    /// use krpa_scheme::DooSabin;
    /// let n = 7;
    /// let [own, mean, harmonic] = DooSabin::corner_harmonics(n);
    /// for i in 0..n {
    ///     let a = if i == 0 { own } else { 0.0 } + mean + harmonic * DooSabin::harmonic(n, i).0;
    ///     assert!((a - DooSabin::weight(n, i)).abs() < 1e-15);
    /// }
    /// ```
    pub fn corner_harmonics(n: usize) -> [f64; 3] {
        let nf = n.max(1) as f64;
        [0.25, 3.0 / (4.0 * nf), 1.0 / (2.0 * nf)]
    }

    /// `(cos theta_i, sin theta_i)` with `theta_i = 2 pi i / n` (`n >= 1`), the first
    /// harmonic of [`corner_harmonics`](Self::corner_harmonics).
    ///
    /// ```
    /// let (c, s) = krpa_scheme::DooSabin::harmonic(4, 1);
    /// assert!(c.abs() < 1e-15 && (s - 1.0).abs() < 1e-15);
    /// ```
    pub fn harmonic(n: usize, i: usize) -> (f64, f64) {
        let t = 2.0 * PI * i as f64 / n.max(1) as f64;
        (t.cos(), t.sin())
    }
}

/// The modified butterfly scheme of D. Zorin, P. Schroeder and W. Sweldens (*Interpolating
/// subdivision for meshes with arbitrary topology*, SIGGRAPH 1996, pp. 189-192):
/// interpolating, each triangle split into four, old vertices kept.
///
/// Edge points (edge `(a, b)`):
/// * both ends regular (valence 6): Dyn, Levin and Gregory's butterfly with tension 0,
///   `1/2` on `a, b`, `1/8` on the two opposite vertices, `-1/16` on the four wing vertices
///   ([`REGULAR`](Self::REGULAR));
/// * one end `a` extraordinary (valence `k != 6`), the other regular: `3/4` on `a` and
///   `s_j` on its neighbours `e_j`, `e_0 = b`, from [`extraordinary_weights`](Self::extraordinary_weights);
/// * both ends extraordinary: the average of the two stencils;
/// * boundary edges: the four-point rule `(-1, 9, 9, -1) / 16` along the boundary.
///
/// ```
/// use krpa_scheme::Butterfly;
/// let mut w = Vec::new();
/// Butterfly::extraordinary_weights(3, &mut w);
/// assert_eq!(w, vec![5.0 / 12.0, -1.0 / 12.0, -1.0 / 12.0]);
/// assert!((w.iter().sum::<f64>() + Butterfly::CENTER - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Butterfly;

impl Butterfly {
    /// Regular stencil `[ends, opposite vertices, wings]`: `[1/2, 1/8, -1/16]`.
    ///
    /// ```
    /// let [a, b, c] = krpa_scheme::Butterfly::REGULAR;
    /// assert_eq!(2.0 * a + 2.0 * b + 4.0 * c, 1.0);
    /// ```
    pub const REGULAR: [f64; 3] = [0.5, 0.125, -0.0625];

    /// The share of each extraordinary end's stencil in an edge point with `ends` (1 or 2)
    /// extraordinary ends: the stencils are averaged, `1 / ends`.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::Butterfly::end_share(2), 0.5);
    /// assert_eq!(krpa_scheme::Butterfly::end_share(1), 1.0);
    /// ```
    pub fn end_share(ends: usize) -> f64 {
        1.0 / ends.max(1) as f64
    }
    /// Weight of the extraordinary vertex itself in its stencil.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::Butterfly::CENTER, 0.75);
    /// ```
    pub const CENTER: f64 = 0.75;
    /// The four-point rule `(-1, 9, 9, -1) / 16` (Dyn, Levin and Gregory 1987) for boundary
    /// edges; the same weights as [`Kobbelt::four_point`].
    ///
    /// ```
    /// use krpa_scheme::{Butterfly, Kobbelt};
    /// assert_eq!(Butterfly::FOUR_POINT, Kobbelt::four_point());
    /// ```
    pub const FOUR_POINT: [f64; 4] = [-1.0 / 16.0, 9.0 / 16.0, 9.0 / 16.0, -1.0 / 16.0];

    /// Writes the weights `s_0 .. s_{k-1}` of the neighbours of an extraordinary vertex of
    /// valence `k` (neighbour 0 the other end of the edge, then in rotational order; the
    /// weights are symmetric so the direction does not matter):
    /// * `k = 3`: `5/12, -1/12, -1/12`;
    /// * `k = 4`: `3/8, 0, -1/8, 0`;
    /// * `k >= 5`: `s_j = (1/4 + cos(2 pi j / k) + 1/2 cos(4 pi j / k)) / k`.
    ///
    /// With [`CENTER`](Self::CENTER) they sum to one. Valences below 3 write nothing.
    ///
    /// ```
    /// let mut w = Vec::new();
    /// krpa_scheme::Butterfly::extraordinary_weights(4, &mut w);
    /// assert_eq!(w, vec![0.375, 0.0, -0.125, 0.0]);
    /// ```
    pub fn extraordinary_weights(k: usize, out: &mut Vec<f64>) {
        out.clear();
        match k {
            0..=2 => {}
            3 => out.extend_from_slice(&[5.0 / 12.0, -1.0 / 12.0, -1.0 / 12.0]),
            4 => out.extend_from_slice(&[0.375, 0.0, -0.125, 0.0]),
            _ => {
                let kf = k as f64;
                out.extend((0..k).map(|j| {
                    let t = 2.0 * PI * j as f64 / kf;
                    (0.25 + t.cos() + 0.5 * (2.0 * t).cos()) / kf
                }));
            }
        }
    }
}

/// The mid-edge scheme of J. Peters and U. Reif (*The simplest subdivision scheme for
/// smoothing polyhedra*, ACM TOG 16(4), 1997, pp. 420-431), in its basic form: every edge
/// midpoint becomes a vertex and is joined to the four midpoints of the edges that follow and
/// precede it in its two faces. New faces: one per old face (the midpoints of its edges) and
/// one per interior vertex (the midpoints of its edges). On a regular quad grid the limit is
/// the four-direction (Zwart-Powell) box spline, piecewise quadratic and C1.
///
/// ```
/// assert_eq!(krpa_scheme::MidEdge::EDGE, [0.5, 0.5]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MidEdge;

impl MidEdge {
    /// Weights of the two ends of an edge in its new vertex.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::MidEdge::EDGE.iter().sum::<f64>(), 1.0);
    /// ```
    pub const EDGE: [f64; 2] = [0.5, 0.5];

    /// The improved mask of an `n`-sided face ([`crate::MidEdgeWeights::Improved`]): the
    /// weight `w_k` of the face's vertex `p_(j+k)` (indices mod `n`, in the face's order) in
    /// the new vertex of its edge `(p_j, p_(j+1))`, for `k = 0..n`, written to `out`:
    ///
    /// `w_k = (1 + sqrt(2) cos((2k - 1) pi / n)) / n`.
    ///
    /// Derivation (Peters and Reif 1997 improve the scheme at extraordinary faces by a
    /// circulant mask; the paper's own weights were not at hand, so this mask is derived
    /// from the properties they ask for). The new vertices of a face depend only on its
    /// own vertices, through a circulant matrix whose Fourier symbol at frequency `l` is
    /// `mu_l = sum_k w_k exp(2 pi i k l / n)`. The basic midpoints give
    /// `mu_l = exp(i pi l / n) cos(pi l / n)`: the phase is the half-edge shift of the new
    /// vertices, the modulus the contraction of the mode per step. On a quad
    /// (`n = 4`) the moduli are `1, 1/sqrt 2, 0, 1/sqrt 2`. The improved mask keeps that
    /// phase and sets the moduli of any `n` to those of the quad: `1` for `l = 0`
    /// (affine invariance), `1/sqrt 2` for `l = 1, n - 1` (two steps: the subdominant pair
    /// `1/2`, the regular value, for every `n`) and `0` for the other frequencies. The
    /// inverse transform of that symbol is the formula above; `n = 4` gives the basic
    /// rule `(1/2, 1/2, 0, 0)` exactly (returned as such), and the weights sum to 1 and are
    /// symmetric about the edge (`w_k = w_(1-k)`). The check is
    /// `crates/krpa-subdiv/tests/mid_edge_improved.rs`: the symbol for `n = 3..16`, and the
    /// contraction of the harmonics of the engine's extraordinary faces.
    ///
    /// `n < 3` (no face) gives the basic midpoint `(1/2, 1/2)`.
    ///
    /// ```
    /// let mut w = Vec::new();
    /// krpa_scheme::MidEdge::improved_weights(4, &mut w);
    /// assert_eq!(w, [0.5, 0.5, 0.0, 0.0]);
    /// krpa_scheme::MidEdge::improved_weights(6, &mut w);
    /// assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    /// // Symmetric about the edge (p_0, p_1): w_0 = w_1, w_5 = w_2 (k = -1 and k = 2).
    /// assert!((w[0] - w[1]).abs() < 1e-15 && (w[5] - w[2]).abs() < 1e-15);
    /// ```
    pub fn improved_weights(n: usize, out: &mut Vec<f64>) {
        out.clear();
        if n < 3 || n == 4 {
            out.extend_from_slice(&Self::EDGE);
            out.resize(n.max(2), 0.0);
            return;
        }
        let nf = n as f64;
        let step = core::f64::consts::PI / nf;
        out.extend((0..n).map(|k| {
            let angle = (2.0 * k as f64 - 1.0) * step;
            (1.0 + core::f64::consts::SQRT_2 * angle.cos()) / nf
        }));
    }
}

/// Kobbelt's interpolatory quad scheme (L. Kobbelt, *Interpolatory subdivision on open
/// quadrilateral nets with arbitrary topology*, Eurographics 1996): every quad is split into
/// four; edge points and face points come from the four-point rule with `w = 1/16`,
/// `(-w, 1/2 + w, 1/2 + w, -w)`; old vertices are kept. At an extraordinary interior vertex
/// the missing point of a line is a virtual point
/// ([`virtual_opposite_weights`](Self::virtual_opposite_weights),
/// [`extraordinary_edge_weights`](Self::extraordinary_edge_weights)).
///
/// ```
/// use krpa_scheme::Kobbelt;
/// assert_eq!(Kobbelt::W, 1.0 / 16.0);
/// assert_eq!(Kobbelt::four_point().iter().sum::<f64>(), 1.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Kobbelt;

impl Kobbelt {
    /// The tension of the four-point rule, the value that reproduces cubics.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::Kobbelt::W * 16.0, 1.0);
    /// ```
    pub const W: f64 = 1.0 / 16.0;

    /// `(-w, 1/2 + w, 1/2 + w, -w)` with `w = 1/16`.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::Kobbelt::four_point(), [-0.0625, 0.5625, 0.5625, -0.0625]);
    /// ```
    pub fn four_point() -> [f64; 4] {
        [-Self::W, 0.5 + Self::W, 0.5 + Self::W, -Self::W]
    }

    /// Where a grid line ends (a boundary), the missing point beyond `p` (seen from its
    /// neighbour `q` on the line) is the linear extrapolation `2 p - q`: the weights
    /// `[on p, on q]`. A line through such virtual points keeps reproducing linear
    /// functions (Kobbelt 1996, section 4, the boundary rule).
    ///
    /// ```
    /// let [a, b] = krpa_scheme::Kobbelt::EXTRAPOLATION;
    /// // The virtual point of 1 seen from 0 on the line x: 2.
    /// assert_eq!(a * 1.0 + b * 0.0, 2.0);
    /// assert_eq!(a + b, 1.0);
    /// ```
    pub const EXTRAPOLATION: [f64; 2] = [2.0, -1.0];

    /// The virtual point opposite neighbour `q_0` across an interior vertex `p` of valence
    /// `n` (neighbours `q_0, ..., q_{n-1}` in ring order): `r = c_p p + sum_j c_j q_j`, the
    /// weights written into `out` (`n` of them) and `c_p` returned. With `theta = 2 pi / n`,
    ///
    /// ```text
    /// c_j = (1 - 2 cos(j theta) + 2 cos(2 j theta)) / n     (n >= 5)
    /// c_j = (1 - 2 cos(j theta) + cos(2 j theta)) / 4       (n = 4: c = (0, 0, 1, 0))
    /// c_j = (1 - 2 cos(j theta)) / 3                        (n = 3: (-1, 2, 2) / 3)
    /// c_p = 1 - sum_j c_j
    /// ```
    ///
    /// Derivation (Kobbelt 1996 defines the scheme on regular nets by the tensor four-point
    /// rule and extends it by virtual points that make the neighbourhood of an extraordinary
    /// vertex regular; this is that construction written out, the paper's text was not at
    /// hand). The four-point rule on the line `(r, p, q_0, s)` needs the point `r` beyond
    /// `p`. Write the ring relative to `p`, `d_j = q_j - p`, and take its trigonometric
    /// interpolant of degree 2 in the angle (the harmonics 0, +-1, +-2 of the sequence
    /// `d_j`); evaluate it at the angle of `q_0` plus `pi`, where harmonic `k` changes sign by
    /// `(-1)^k`: `r - p = (1/n) sum_j (d^0 - 2 d^1_j + 2 d^2_j)` in Fourier terms, which is
    /// the formula for `c_j` (at `n = 4` the harmonic 2 is its own conjugate and counts
    /// once, at `n = 3` it aliases harmonic 1 and is left out). Checks (the tests): at
    /// `n = 4` the virtual point is the real opposite neighbour `q_2`, so the rule is
    /// Kobbelt's regular rule; the weights sum to 1 and are symmetric (`c_j = c_{n-j}`);
    /// on a planar regular ring (`q_j` at angle `j theta` around `p`) sampled from any
    /// quadratic polynomial the virtual point has the polynomial's value at `2 p - q_0`
    /// (`n >= 4`; linear polynomials at `n = 3`), so the edge point of `(p, q_0)` is the
    /// polynomial at the edge midpoint.
    ///
    /// ```
    /// use krpa_scheme::Kobbelt;
    /// let mut c = Vec::new();
    /// let cp = Kobbelt::virtual_opposite_weights(4, &mut c);
    /// assert!(cp.abs() < 1e-15);
    /// assert!(c.iter().zip([0.0, 0.0, 1.0, 0.0]).all(|(a, b)| (a - b).abs() < 1e-15));
    /// let cp = Kobbelt::virtual_opposite_weights(3, &mut c);
    /// assert!((cp - 0.0).abs() < 1e-15 && (c[0] + 1.0 / 3.0).abs() < 1e-15);
    /// ```
    pub fn virtual_opposite_weights(n: usize, out: &mut Vec<f64>) -> f64 {
        out.clear();
        if n == 0 {
            return 1.0;
        }
        let nf = n as f64;
        let theta = 2.0 * core::f64::consts::PI / nf;
        let second = match n {
            3 => 0.0,
            4 => 1.0,
            _ => 2.0,
        };
        out.extend((0..n).map(|j| {
            let t = j as f64 * theta;
            (1.0 - 2.0 * t.cos() + second * (2.0 * t).cos()) / nf
        }));
        1.0 - out.iter().sum::<f64>()
    }

    /// The edge point of edge `(p, q_0)` at an interior vertex `p` of valence `n`, the four-
    /// point rule `(-w, 1/2 + w, 1/2 + w, -w)` on `(r, p, q_0, s)` with `r` the virtual point
    /// of [`virtual_opposite_weights`](Self::virtual_opposite_weights) and `s` the point
    /// beyond `q_0` on the line (a real point where `q_0` is regular): the ring weights into
    /// `ring` (`n` of them, `q_0` first) and `[on p, on s]` returned. At `n = 4` this is the
    /// regular rule.
    ///
    /// ```
    /// use krpa_scheme::Kobbelt;
    /// let mut ring = Vec::new();
    /// let [wp, ws] = Kobbelt::extraordinary_edge_weights(4, &mut ring);
    /// assert!((wp - 0.5625).abs() < 1e-15 && ws == -0.0625);
    /// assert!((ring[0] - 0.5625).abs() < 1e-15 && (ring[2] + 0.0625).abs() < 1e-15);
    /// let [wp, ws] = Kobbelt::extraordinary_edge_weights(7, &mut ring);
    /// assert!((wp + ws + ring.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    /// ```
    pub fn extraordinary_edge_weights(n: usize, ring: &mut Vec<f64>) -> [f64; 2] {
        let cp = Self::virtual_opposite_weights(n, ring);
        let [a, b, _, d] = Self::four_point();
        for c in ring.iter_mut() {
            *c *= a;
        }
        if let Some(q0) = ring.first_mut() {
            *q0 += b;
        }
        [a * cp + b, d]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_sum_to_one() {
        let mut w = Vec::new();
        for n in 3..40 {
            let (own, each) = Sqrt3::vertex_weights(n);
            assert!((own + n as f64 * each - 1.0).abs() < 1e-14);
            DooSabin::corner_weights(n, &mut w);
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14, "Doo-Sabin {n}");
            Butterfly::extraordinary_weights(n, &mut w);
            assert!((w.iter().sum::<f64>() + Butterfly::CENTER - 1.0).abs() < 1e-14);
        }
        let r = Butterfly::REGULAR;
        assert_eq!(2.0 * r[0] + 2.0 * r[1] + 4.0 * r[2], 1.0);
        assert!((Sqrt3::BOUNDARY_EDGE.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }

    /// Doo and Sabin's general weights give (9, 3, 1, 3) / 16 for the quad: the table is
    /// the formula.
    #[test]
    fn doo_sabin_quad_is_the_formula() {
        for i in 0..4 {
            let mut w = Vec::new();
            DooSabin::corner_weights(4, &mut w);
            assert!((w[i] - DooSabin::weight(4, i)).abs() < 1e-15);
        }
    }

    /// The extraordinary weights are symmetric, `s_j = s_{k-j}`, so the direction in which
    /// the neighbours are numbered does not matter.
    #[test]
    fn butterfly_weights_are_symmetric() {
        let mut w = Vec::new();
        for k in 3..20 {
            Butterfly::extraordinary_weights(k, &mut w);
            for j in 1..k {
                assert!((w[j] - w[k - j]).abs() < 1e-15);
            }
        }
    }

    /// The ternary cubic B-spline subdivision mask (1, 4, 10, 16, 19, 16, 10, 4, 1) / 27
    /// holds both of Kobbelt's boundary stencils; it reproduces linear functions.
    #[test]
    fn sqrt3_boundary_rule_reproduces_lines() {
        // Points at 0, 1, 2 on a line: the vertex stays, the edge point is at 1/3 of the edge.
        let v: f64 = Sqrt3::BOUNDARY_VERTEX[0] * 0.0
            + Sqrt3::BOUNDARY_VERTEX[1] * 1.0
            + Sqrt3::BOUNDARY_VERTEX[2] * 2.0;
        assert!((v - 1.0).abs() < 1e-15);
        let e = Sqrt3::BOUNDARY_EDGE[0] * 0.0
            + Sqrt3::BOUNDARY_EDGE[1] * 1.0
            + Sqrt3::BOUNDARY_EDGE[2] * 2.0;
        assert!((e - 4.0 / 3.0).abs() < 1e-15);
    }

    /// Kobbelt's virtual point at an extraordinary vertex (see
    /// `Kobbelt::virtual_opposite_weights`): affine, symmetric, the real neighbour at
    /// valence 4, and on a planar regular ring (any radius and rotation) sampled from a
    /// quadratic polynomial it has the polynomial's value at the reflected point `2 p - q_0`
    /// (valences 4 to 16; linear polynomials at valence 3); the edge point of `(p, q_0)`
    /// with `s = 2 q_0 - p` beyond `q_0` is the polynomial at the edge midpoint.
    #[test]
    fn kobbelt_virtual_point_reproduces_quadratics() {
        let quad =
            |x: f64, y: f64| 0.7 * x * x - 1.3 * x * y + 0.4 * y * y + 2.0 * x - 0.5 * y + 3.0;
        let lin = |x: f64, y: f64| 2.0 * x - 0.5 * y + 3.0;
        let (mut c, mut ring) = (Vec::new(), Vec::new());
        for n in 3..=16 {
            let cp = Kobbelt::virtual_opposite_weights(n, &mut c);
            assert!((cp + c.iter().sum::<f64>() - 1.0).abs() < 1e-14, "n = {n}");
            for j in 1..n {
                assert!((c[j] - c[n - j]).abs() < 1e-14, "n = {n}");
            }
            let f: &dyn Fn(f64, f64) -> f64 = if n == 3 { &lin } else { &quad };
            for (rho, phi, px, py) in [
                (1.0, 0.0, 0.0, 0.0),
                (0.3, 0.4, 1.5, -2.0),
                (2.0, -1.1, -0.5, 0.25),
            ] {
                let theta = 2.0 * core::f64::consts::PI / n as f64;
                let q: Vec<(f64, f64)> = (0..n)
                    .map(|j| {
                        let a = phi + j as f64 * theta;
                        (px + rho * a.cos(), py + rho * a.sin())
                    })
                    .collect();
                let r: f64 = cp * f(px, py)
                    + c.iter()
                        .zip(&q)
                        .map(|(w, &(x, y))| w * f(x, y))
                        .sum::<f64>();
                let (rx, ry) = (2.0 * px - q[0].0, 2.0 * py - q[0].1);
                assert!(
                    (r - f(rx, ry)).abs() < 1e-12,
                    "n = {n}: {r} vs {}",
                    f(rx, ry)
                );
                let [wp, ws] = Kobbelt::extraordinary_edge_weights(n, &mut ring);
                let (sx, sy) = (2.0 * q[0].0 - px, 2.0 * q[0].1 - py);
                let e = wp * f(px, py)
                    + ws * f(sx, sy)
                    + ring
                        .iter()
                        .zip(&q)
                        .map(|(w, &(x, y))| w * f(x, y))
                        .sum::<f64>();
                let (mx, my) = (0.5 * (px + q[0].0), 0.5 * (py + q[0].1));
                assert!((e - f(mx, my)).abs() < 1e-12, "n = {n}: edge point");
            }
        }
        // At valence 4 the virtual point is the opposite neighbour.
        Kobbelt::virtual_opposite_weights(4, &mut c);
        assert!((c[2] - 1.0).abs() < 1e-15 && c[0].abs() + c[1].abs() + c[3].abs() < 1e-15);
    }

    /// The four-point rule reproduces cubics: points of t^3 at -1, 0, 1, 2 give 1/8 at 1/2.
    #[test]
    fn four_point_reproduces_cubics() {
        let w = Kobbelt::four_point();
        let v: f64 = [-1.0f64, 0.0, 1.0, 2.0]
            .iter()
            .zip(w)
            .map(|(t, w)| w * t.powi(3))
            .sum();
        assert!((v - 0.125).abs() < 1e-15);
    }
}
