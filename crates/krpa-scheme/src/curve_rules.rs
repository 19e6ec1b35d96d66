//! The curve rules of sharp creases and boundaries, one per family of schemes, and the
//! semi-sharp blend that all schemes share.
//!
//! A sharp crease (or boundary) of a subdivision surface is refined as a curve: its new
//! points depend only on the points of the crease polyline, so the crease converges to the
//! limit curve of a univariate scheme. Each rule here is that univariate scheme, given as
//! [`CurveMask`]s: a refinement of *arity* `m` (2 binary, 3 ternary) maps the polyline
//! `p_0, p_1, ...` to `q_0, q_1, ...` with, for every old index `i` and `j = 0..m`,
//!
//! ```text
//! q_{m i + j} = sum_k  masks()[j].weights[k] * p_{i + masks()[j].first + k}
//! ```
//!
//! | rule | schemes | curve | reference |
//! | --- | --- | --- | --- |
//! | [`CurveRule::CubicBSpline`] | Catmull-Clark, Loop | uniform cubic B-spline | Lane and Riesenfeld 1980; DeRose, Kass and Truong 1998 |
//! | [`CurveRule::QuadraticBSpline`] | Doo-Sabin, mid-edge | uniform quadratic B-spline (Chaikin) | Chaikin 1974 |
//! | [`CurveRule::TernaryCubicBSpline`] | sqrt(3) (two steps) | uniform cubic B-spline, knots trisected | Kobbelt 2000, section 4 |
//! | [`CurveRule::FourPoint`] | butterfly, Kobbelt | the 4-point curve, `C^1`, interpolating | Dyn, Levin and Gregory 1987 |
//! | [`CurveRule::TernaryFourPoint`] | interpolating sqrt(3) (two steps) | the ternary 4-point curve, interpolating, cubic precision | Hassan, Ivrissimtzis, Dodgson and Sabin 2002; Labsik and Greiner 2000 |
//!
//! The modified butterfly's crease is the 4-point curve (Zorin, Schroeder and Sweldens,
//! *Interpolating subdivision for meshes with arbitrary topology*, SIGGRAPH 1996), a `C^1`
//! interpolating curve.
//!
//! A semi-sharp feature of sharpness `s` blends the crease mask and the smooth mask with
//! [`semi_sharp_blend`], OpenSubdiv's rule (`Sdc::Scheme::ComputeEdgeVertexMask`), written
//! once for every scheme: [`crate::Scheme::edge_vertex_mask`] uses it.

/// One refinement mask of a curve rule: the weights of consecutive old points starting at
/// offset `first` from the old index `i` (see the module documentation).
///
/// ```
/// use krpa_scheme::CurveRule;
/// let m = &CurveRule::CubicBSpline.masks()[0];
/// assert_eq!((m.first, m.weights), (-1, &[0.125, 0.75, 0.125][..]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveMask {
    /// Offset of the first weighted old point from the old index `i`.
    pub first: isize,
    /// Weights of the old points `p_{i + first}, p_{i + first + 1}, ...` (they sum to 1).
    pub weights: &'static [f64],
}

/// The crease and boundary curve rules of the schemes (see the module documentation).
///
/// ```
/// use krpa_scheme::CurveRule;
/// for r in [CurveRule::CubicBSpline, CurveRule::QuadraticBSpline,
///           CurveRule::TernaryCubicBSpline, CurveRule::FourPoint,
///           CurveRule::TernaryFourPoint] {
///     assert_eq!(r.masks().len(), r.arity());
///     for m in r.masks() {
///         assert!((m.weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
///     }
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CurveRule {
    /// The cubic B-spline rule of Catmull-Clark and Loop creases: vertex points
    /// `(1, 6, 1) / 8`, edge points `(1, 1) / 2` (Lane and Riesenfeld, *IEEE PAMI* 2(1),
    /// 1980; the crease rule of DeRose, Kass and Truong, SIGGRAPH 1998). Limit mask
    /// `(1, 4, 1) / 6`.
    CubicBSpline,
    /// Chaikin's corner cutting, the quadratic B-spline rule of dual schemes (Doo-Sabin,
    /// mid-edge): each edge `(p_i, p_{i+1})` gives `3/4 p_i + 1/4 p_{i+1}` and
    /// `1/4 p_i + 3/4 p_{i+1}` (Chaikin, *Computer Graphics and Image Processing* 3, 1974).
    /// The limit passes through the edge midpoints.
    QuadraticBSpline,
    /// The ternary cubic B-spline rule of Kobbelt's sqrt(3) boundary (two sqrt(3) steps
    /// trisect a boundary edge): old points `(4, 19, 4) / 27`, the points at a third and two
    /// thirds of an edge `(1, 16, 10) / 27` and `(10, 16, 1) / 27` (Kobbelt, *sqrt(3)
    /// subdivision*, SIGGRAPH 2000, section 4; the mask `(1, 4, 10, 16, 19, 16, 10, 4, 1) / 27`
    /// of the cubic B-spline with knots trisected). Limit mask `(1, 4, 1) / 6`.
    TernaryCubicBSpline,
    /// The interpolating 4-point rule of butterfly and Kobbelt creases: old points kept,
    /// edge points `(-1, 9, 9, -1) / 16` (Dyn, Levin and Gregory, *A 4-point interpolatory
    /// subdivision scheme for curve design*, CAGD 4, 1987, tension `1/16`). The limit is
    /// `C^1` and reproduces cubics; every point is its own limit.
    FourPoint,
    /// The interpolating ternary 4-point rule of the interpolating sqrt(3) boundary (two
    /// sqrt(3) steps trisect a boundary edge): old points kept, the points at a third and
    /// two thirds of an edge `(-5, 60, 30, -4) / 81` and `(-4, 30, 60, -5) / 81` (the cubic
    /// through four consecutive points; Hassan, Ivrissimtzis, Dodgson and Sabin, *An
    /// interpolating 4-point C^2 ternary stationary subdivision scheme*, CAGD 19, 2002, with
    /// `mu = 1/27`; Labsik and Greiner, *Interpolatory sqrt(3)-subdivision*, Eurographics
    /// 2000, section 5). Every point is its own limit.
    TernaryFourPoint,
}

const CUBIC: [CurveMask; 2] = [
    CurveMask {
        first: -1,
        weights: &[0.125, 0.75, 0.125],
    },
    CurveMask {
        first: 0,
        weights: &[0.5, 0.5],
    },
];
const QUADRATIC: [CurveMask; 2] = [
    CurveMask {
        first: 0,
        weights: &[0.75, 0.25],
    },
    CurveMask {
        first: 0,
        weights: &[0.25, 0.75],
    },
];
const TERNARY: [CurveMask; 3] = [
    CurveMask {
        first: -1,
        weights: &[4.0 / 27.0, 19.0 / 27.0, 4.0 / 27.0],
    },
    CurveMask {
        first: -1,
        weights: &[1.0 / 27.0, 16.0 / 27.0, 10.0 / 27.0],
    },
    CurveMask {
        first: 0,
        weights: &[10.0 / 27.0, 16.0 / 27.0, 1.0 / 27.0],
    },
];
const FOUR_POINT: [CurveMask; 2] = [
    CurveMask {
        first: 0,
        weights: &[1.0],
    },
    CurveMask {
        first: -1,
        weights: &[-0.0625, 0.5625, 0.5625, -0.0625],
    },
];
const TERNARY_FOUR_POINT: [CurveMask; 3] = [
    CurveMask {
        first: 0,
        weights: &[1.0],
    },
    CurveMask {
        first: -1,
        weights: &[-5.0 / 81.0, 60.0 / 81.0, 30.0 / 81.0, -4.0 / 81.0],
    },
    CurveMask {
        first: -1,
        weights: &[-4.0 / 81.0, 30.0 / 81.0, 60.0 / 81.0, -5.0 / 81.0],
    },
];
const CUBIC_LIMIT: CurveMask = CurveMask {
    first: -1,
    weights: &[1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0],
};
const QUADRATIC_LIMIT: CurveMask = CurveMask {
    first: 0,
    weights: &[0.5, 0.5],
};
const INTERPOLATING_LIMIT: CurveMask = CurveMask {
    first: 0,
    weights: &[1.0],
};

impl CurveRule {
    /// The number of new points per old point: 3 for the ternary rule, else 2.
    ///
    /// ```
    /// assert_eq!(krpa_scheme::CurveRule::TernaryCubicBSpline.arity(), 3);
    /// ```
    pub fn arity(self) -> usize {
        self.masks().len()
    }

    /// The refinement masks, `arity()` of them, in the order of the new points (see the
    /// module documentation for the indexing).
    ///
    /// ```
    /// use krpa_scheme::CurveRule;
    /// assert_eq!(CurveRule::FourPoint.masks()[1].weights, &[-0.0625, 0.5625, 0.5625, -0.0625]);
    /// ```
    pub fn masks(self) -> &'static [CurveMask] {
        match self {
            Self::CubicBSpline => &CUBIC,
            Self::QuadraticBSpline => &QUADRATIC,
            Self::TernaryCubicBSpline => &TERNARY,
            Self::FourPoint => &FOUR_POINT,
            Self::TernaryFourPoint => &TERNARY_FOUR_POINT,
        }
    }

    /// Whether every old point is kept (the rule interpolates its polyline).
    ///
    /// ```
    /// use krpa_scheme::CurveRule;
    /// assert!(CurveRule::FourPoint.is_interpolating());
    /// assert!(!CurveRule::CubicBSpline.is_interpolating());
    /// ```
    pub fn is_interpolating(self) -> bool {
        matches!(self, Self::FourPoint | Self::TernaryFourPoint)
    }

    /// The limit mask: the point of the limit curve that belongs to old point `i` (for the
    /// quadratic rule, to the edge `(p_i, p_{i+1})`, whose midpoint is on the curve). The
    /// cubic B-spline (binary or ternary) gives `(1, 4, 1) / 6`, the interpolating rule the
    /// point itself.
    ///
    /// ```
    /// use krpa_scheme::CurveRule;
    /// assert_eq!(CurveRule::TernaryCubicBSpline.limit_mask(), CurveRule::CubicBSpline.limit_mask());
    /// assert_eq!(CurveRule::QuadraticBSpline.limit_mask().weights, &[0.5, 0.5]);
    /// ```
    pub fn limit_mask(self) -> CurveMask {
        match self {
            Self::CubicBSpline | Self::TernaryCubicBSpline => CUBIC_LIMIT,
            Self::QuadraticBSpline => QUADRATIC_LIMIT,
            Self::FourPoint | Self::TernaryFourPoint => INTERPOLATING_LIMIT,
        }
    }

    /// One refinement of a closed polyline of `D`-dimensional points (indices taken modulo
    /// its length), `arity()` times as many points; an empty polyline stays empty. This is
    /// the rule's definition written as code, used to check a scheme's crease against the
    /// curve it should converge to.
    ///
    /// ```
    /// use krpa_scheme::CurveRule;
    /// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    /// let r = CurveRule::QuadraticBSpline.refine_closed(&square);
    /// assert_eq!(r[0], [0.25, 0.0]);
    /// assert_eq!(r[1], [0.75, 0.0]);
    /// assert_eq!(r.len(), 8);
    /// ```
    pub fn refine_closed<const D: usize>(self, points: &[[f64; D]]) -> Vec<[f64; D]> {
        let n = points.len();
        let mut out = Vec::with_capacity(n.saturating_mul(self.arity()));
        if n == 0 {
            return out;
        }
        let n_i = n as isize;
        for i in 0..n_i {
            for m in self.masks() {
                let mut q = [0.0; D];
                for (k, &w) in m.weights.iter().enumerate() {
                    let idx = (i + m.first + k as isize).rem_euclid(n_i) as usize;
                    for (c, x) in q.iter_mut().zip(&points[idx]) {
                        *c += w * x;
                    }
                }
                out.push(q);
            }
        }
        out
    }
}

/// The weight of the crease mask when a semi-sharp feature of sharpness `s` becomes smooth
/// in this step: the new point is `t * crease + (1 - t) * smooth` with `t = s` (DeRose,
/// Kass and Truong, *Subdivision surfaces in character animation*, SIGGRAPH 1998,
/// section 3; OpenSubdiv's `Sdc::Scheme::ComputeEdgeVertexMask`, which takes the parent's
/// sharpness as it is). With uniform decay ([`crate::Crease::subdivide_uniform`]) a
/// feature becomes smooth in the step where `0 < s < 1`; with Chaikin decay a feature of
/// sharpness above 1 can become smooth at once, and then `t = s > 1`, as in OpenSubdiv.
/// A smooth feature (`s <= 0`, and NaN) gives 0. Vertices blend their parent and child
/// rule masks by [`crate::Crease::fractional_weight`], the same rule for the sharpness of
/// their edges.
///
/// ```
/// use krpa_scheme::semi_sharp_blend;
/// assert_eq!(semi_sharp_blend(0.0), 0.0);
/// assert_eq!(semi_sharp_blend(0.25), 0.25);
/// assert_eq!(semi_sharp_blend(1.5), 1.5);
/// assert_eq!(semi_sharp_blend(f32::NAN), 0.0);
/// ```
pub fn semi_sharp_blend(s: f32) -> f64 {
    if s > 0.0 { f64::from(s) } else { 0.0 }
}

/// `crease * t + smooth * (1 - t)`, entry by entry, into `smooth` (a list missing from one
/// side counts as zeros): the mask of a semi-sharp feature with `t = semi_sharp_blend(s)`.
///
/// ```
/// use krpa_scheme::blend_masks;
/// let mut smooth = vec![0.25, 0.25];
/// blend_masks(&[0.5, 0.5], &mut smooth, 0.5);
/// assert_eq!(smooth, vec![0.375, 0.375]);
/// ```
pub fn blend_masks(crease: &[f64], smooth: &mut Vec<f64>, t: f64) {
    if smooth.len() < crease.len() {
        smooth.resize(crease.len(), 0.0);
    }
    let c = 1.0 - t;
    for (i, w) in smooth.iter_mut().enumerate() {
        let x = crease.get(i).copied().unwrap_or(0.0);
        *w = t * x + c * *w;
    }
}
