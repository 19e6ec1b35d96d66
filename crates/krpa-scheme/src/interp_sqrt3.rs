//! The weights of the interpolating sqrt(3) scheme of Labsik and Greiner.

use core::f64::consts::PI;

/// The interpolating sqrt(3) scheme of U. Labsik and G. Greiner (*Interpolatory
/// sqrt(3)-subdivision*, Computer Graphics Forum 19(3), Eurographics 2000, pp. 131-138):
/// Kobbelt's sqrt(3) split (a point in every triangle, old edges flipped), old vertices
/// kept, so the surface interpolates every level's vertices.
///
/// Face points of a triangle `(v_0, v_1, v_2)`:
///
/// * all three corners regular (valence 6): the 12-point stencil [`REGULAR`](Self::REGULAR),
///   `32/81` on each corner, `-1/81` on the far vertex of each edge-neighbour triangle and
///   `-2/81` on the six vertices beyond (the two further neighbours of each corner, as
///   the ring of the corner continues past the edge-neighbour);
/// * otherwise the mean, over the irregular corners, of each irregular corner's stencil:
///   [`corner_weights`](Self::corner_weights) on the corner (`w_K`) and its `K`
///   neighbours (`w_0 .. w_{K-1}`, starting at the corner before it in the face and turning
///   away from the face): `K = 3`: `(4, -5, 4) / 27`, `8/9`; `K = 4`:
///   `(2, -1, -1, 2) / 9`, `7/9`; `K >= 5`: with `a = 2/3 cos(pi / K)`,
///   `w_i = (a^2 + 2 a cos(2 pi i / K + pi / K) + 2 a^2 cos(4 pi i / K + 2 pi / K)) / K` and
///   `w_K = 1 - a^2` (the paper's extraordinary rule, section 4; these are the weights of
///   OpenMesh's `InterpolatingSqrt3LGT`).
///
/// Boundary rules (the paper's section 5, as OpenMesh's `InterpolatingSqrt3LGT` builds
/// them; krpa-subdiv's engine applies them on the sqrt(3) split's two-step boundary, and
/// along sharp creases as along a boundary): in every second step a boundary edge is
/// trisected by the interpolating ternary four-point rule
/// [`BOUNDARY_EDGE`](Self::BOUNDARY_EDGE), `(-5, 60, 30, -4) / 81` (the cubic through the
/// four points evaluated at a third of the edge: the ternary four-point scheme of Hassan,
/// Ivrissimtzis, Dodgson and Sabin 2002 with `mu = 1/27`, which reproduces cubics), with
/// the phantom point [`END_EXTRAPOLATION`](Self::END_EXTRAPOLATION) beyond a crease
/// chain's end; in the other steps the face points of triangles touching the boundary use
/// [`BOUNDARY_FACE_ALONE`](Self::BOUNDARY_FACE_ALONE) (three boundary edges),
/// [`BOUNDARY_FACE_EAR`](Self::BOUNDARY_FACE_EAR) (two boundary edges),
/// [`BOUNDARY_FACE_EDGE`](Self::BOUNDARY_FACE_EDGE) (one boundary edge, regular or
/// boundary apex) or the apex's extraordinary stencil. Boundary vertices count as regular
/// corners of the other faces.
///
/// ```
/// use krpa_scheme::InterpolatingSqrt3;
/// let mut w = Vec::new();
/// let centre = InterpolatingSqrt3::corner_weights(3, &mut w);
/// assert_eq!(w, vec![4.0 / 27.0, -5.0 / 27.0, 4.0 / 27.0]);
/// assert_eq!(centre, 8.0 / 9.0);
/// let r = InterpolatingSqrt3::REGULAR;
/// assert!((3.0 * r[0] + 3.0 * r[1] + 6.0 * r[2] - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct InterpolatingSqrt3;

impl InterpolatingSqrt3 {
    /// The regular face-point stencil: `(corner, across an edge, beyond)` =
    /// `(32/81, -1/81, -2/81)`, on 3, 3 and 6 vertices.
    pub const REGULAR: [f64; 3] = [32.0 / 81.0, -1.0 / 81.0, -2.0 / 81.0];

    /// The interpolating ternary four-point rule of a boundary edge `(p_1, p_2)` with outer
    /// neighbours `p_0` (before `p_1`) and `p_3` (after `p_2`): the new point near `p_2` is
    /// `-5/81 p_3 + 20/27 p_2 + 10/27 p_1 - 4/81 p_0`, the one near `p_1` the mirror image.
    ///
    /// ```
    /// use krpa_scheme::InterpolatingSqrt3;
    /// assert!((InterpolatingSqrt3::BOUNDARY_EDGE.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    /// ```
    pub const BOUNDARY_EDGE: [f64; 4] = [-5.0 / 81.0, 20.0 / 27.0, 10.0 / 27.0, -4.0 / 81.0];

    /// The face point of a triangle all of whose edges are on the boundary: the centroid.
    pub const BOUNDARY_FACE_ALONE: [f64; 3] = [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0];

    /// The face point of a boundary triangle with two boundary edges (an ear) meeting at its
    /// tip `b`, its other corners `a`, `c` and `d` the far vertex of the triangle across
    /// its inner edge `(c, a)`: `7/24 b + 3/8 (a + c) - 1/24 d`, in the order
    /// `(b, a and c, d)` (OpenMesh's `InterpolatingSqrt3LGT`).
    ///
    /// ```
    /// use krpa_scheme::InterpolatingSqrt3;
    /// let [t, o, d] = InterpolatingSqrt3::BOUNDARY_FACE_EAR;
    /// assert!((t + 2.0 * o + d - 1.0).abs() < 1e-15);
    /// ```
    pub const BOUNDARY_FACE_EAR: [f64; 3] = [7.0 / 24.0, 3.0 / 8.0, -1.0 / 24.0];

    /// The phantom point beyond the end `u` of a crease chain whose first edge is `(u, w)`:
    /// `2 u - w` (linear extrapolation, as krpa-curve's open polygons end), in the order
    /// `(u, w)`.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::InterpolatingSqrt3::END_EXTRAPOLATION, [2.0, -1.0]);
    /// ```
    pub const END_EXTRAPOLATION: [f64; 2] = [2.0, -1.0];

    /// The face point of a boundary triangle with one boundary edge `(a, b)` and a regular
    /// (or boundary) apex `c`: `1/2 c + 1/3 (a + b) - 1/12 (d + e)`, `d` and `e` the far
    /// vertices of the triangles across `(b, c)` and `(c, a)`; in the order
    /// `(c, a and b, d and e)`.
    pub const BOUNDARY_FACE_EDGE: [f64; 3] = [0.5, 1.0 / 3.0, -1.0 / 12.0];

    /// Writes the weights of the `K` neighbours of an irregular corner of valence `K` into
    /// `out` (in ring order: the corner before it in the face first, turning away from the
    /// face) and returns the corner's own weight (see the type's documentation). The weights
    /// sum to 1. Valence 0 gives no neighbours and the weight 1.
    ///
    /// ```
    /// use krpa_scheme::InterpolatingSqrt3;
    /// let mut w = Vec::new();
    /// let c = InterpolatingSqrt3::corner_weights(7, &mut w);
    /// assert_eq!(w.len(), 7);
    /// assert!((c + w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    /// ```
    pub fn corner_weights(k: usize, out: &mut Vec<f64>) -> f64 {
        out.clear();
        match k {
            0 => 1.0,
            3 => {
                out.extend_from_slice(&[4.0 / 27.0, -5.0 / 27.0, 4.0 / 27.0]);
                8.0 / 9.0
            }
            4 => {
                out.extend_from_slice(&[2.0 / 9.0, -1.0 / 9.0, -1.0 / 9.0, 2.0 / 9.0]);
                7.0 / 9.0
            }
            _ => {
                let kf = k as f64;
                let a = 2.0 * (PI / kf).cos() / 3.0;
                let a2 = a * a;
                out.extend((0..k).map(|i| {
                    let t = 2.0 * i as f64 * PI / kf + PI / kf;
                    (a2 + 2.0 * a * t.cos() + 2.0 * a2 * (2.0 * t).cos()) / kf
                }));
                1.0 - a2
            }
        }
    }
}
