//! Scheme options (the analogue of OpenSubdiv's `Sdc::Options`).

/// How the boundary of an open mesh is interpolated.
///
/// Boundary edges are always infinitely sharp (OpenSubdiv sharpens them regardless of this
/// option, `Sdc::Crease::SharpenBoundaryEdge`); the modes differ in what else happens:
///
/// * [`None`](Self::None): faces touching the boundary are tagged as holes by the topology
///   layer (for schemes with a non-empty neighbourhood), so the surface stops short of the
///   boundary;
/// * [`EdgeOnly`](Self::EdgeOnly): boundary edges are interpolated as creases; a boundary
///   vertex with a single incident face stays a crease vertex;
/// * [`EdgeAndCorner`](Self::EdgeAndCorner): as `EdgeOnly`, and a boundary vertex with one
///   incident face and two incident edges becomes an infinitely sharp corner.
///
/// OpenSubdiv's default is `None`; krpa's is `EdgeOnly`, the mode most users expect.
///
/// ```
/// use krpa_scheme::BoundaryInterpolation;
/// assert_eq!(BoundaryInterpolation::default(), BoundaryInterpolation::EdgeOnly);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum BoundaryInterpolation {
    /// No boundary interpolation: boundary faces become holes.
    None,
    /// Boundary edges sharpened and interpolated.
    #[default]
    EdgeOnly,
    /// Boundary edges and corner vertices (one face, two edges) sharpened.
    EdgeAndCorner,
}

/// How semi-sharp edge sharpness decays from one level to the next.
///
/// * [`Uniform`](Self::Uniform): every semi-sharp value `s` becomes `max(s - 1, 0)`
///   (DeRose, Kass and Truong, *Subdivision Surfaces in Character Animation*, SIGGRAPH 1998).
/// * [`Chaikin`](Self::Chaikin): a child edge at vertex `v` gets `3/4 s + 1/4 avg - 1`, where
///   `avg` is the mean sharpness of the other semi-sharp edges at `v`, which smooths
///   sharpness along crease chains (OpenSubdiv's `CREASE_CHAIKIN`).
///
/// ```
/// use krpa_scheme::CreasingMethod;
/// assert_eq!(CreasingMethod::default(), CreasingMethod::Uniform);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CreasingMethod {
    /// Subtract one per level.
    #[default]
    Uniform,
    /// Chaikin's averaging along crease chains, then subtract one.
    Chaikin,
}

/// Weights of Catmull-Clark edge points next to triangles.
///
/// * [`Catmark`](Self::Catmark): the ordinary rule for every face size.
/// * [`Smooth`](Self::Smooth): an edge with two incident faces, at least one of them a
///   triangle, uses the face weight `0.47` for each triangle (`0.25` for other faces) averaged
///   over the two faces, and the vertex weights `(1 - 2 f) / 2` (Hbr's "smooth triangle"
///   rule, OpenSubdiv's `TRI_SUB_SMOOTH`). Only the base level can hold triangles, so the
///   option only affects the first refinement.
///
/// ```
/// use krpa_scheme::TriangleSubdivision;
/// assert_eq!(TriangleSubdivision::default(), TriangleSubdivision::Catmark);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum TriangleSubdivision {
    /// Standard Catmull-Clark weights.
    #[default]
    Catmark,
    /// The "smooth triangle" weights.
    Smooth,
}

/// The smooth vertex weight `beta` of Loop subdivision (the vertex point of an interior
/// vertex of valence `n` is `(1 - n beta) v + beta sum v_i`).
///
/// * [`Loop`](Self::Loop): Loop's original `beta = (5/8 - (3/8 + 1/4 cos(2 pi / n))^2) / n`
///   (C. Loop, *Smooth Subdivision Surfaces Based on Triangles*, M.S. thesis, University of
///   Utah, 1987), OpenSubdiv's only choice (`sdc/loopScheme.h`).
/// * [`Warren`](Self::Warren): Warren's simplified `beta = 3 / (8 n)` for `n > 3` and
///   `3/16` for `n = 3` (J. Warren, *Subdivision methods for geometric design*, 1995; Warren
///   and Weimer, *Subdivision Methods for Geometric Design*, 2002, section 7.3), which needs
///   no cosine and gives the same regular (valence 6) rule, `1/16`.
///
/// OpenSubdiv has no tag for this choice, so `krpa-subdiv`'s `options_from_tags` and
/// `options_to_tags` leave it at the default; the `krpa` command selects it with
/// `--loop-weights`.
///
/// ```
/// use krpa_scheme::LoopWeights;
/// assert_eq!(LoopWeights::default(), LoopWeights::Loop);
/// assert_eq!(LoopWeights::Warren.beta(6), 1.0 / 16.0);
/// assert_eq!(LoopWeights::Warren.beta(3), 3.0 / 16.0);
/// assert!((LoopWeights::Loop.beta(6) - 1.0 / 16.0).abs() < 1e-17);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum LoopWeights {
    /// Loop's original weight (OpenSubdiv's).
    #[default]
    Loop,
    /// Warren's `3 / (8 n)` (`3/16` at valence 3).
    Warren,
}

impl LoopWeights {
    /// The weight `beta` on each of the `n` neighbours of a smooth interior vertex of
    /// valence `n` (the formulas above). Valence 6 gives exactly `1/16` for both choices;
    /// valence 0 gives 0 (no neighbours).
    ///
    /// ```
    /// use krpa_scheme::LoopWeights;
    /// assert_eq!(LoopWeights::Warren.beta(4), 3.0 / 32.0);
    /// // Loop's original at valence 3: (5/8 - (3/8 - 1/8)^2) / 3 = 3/16, as Warren's.
    /// assert!((LoopWeights::Loop.beta(3) - 3.0 / 16.0).abs() < 1e-16);
    /// ```
    pub fn beta(self, n: usize) -> f64 {
        if n == 0 {
            return 0.0;
        }
        if n == 6 {
            return 0.0625;
        }
        let nf = n as f64;
        match self {
            Self::Loop => {
                let c = (core::f64::consts::PI * 2.0 / nf).cos();
                let b = 0.25 * c + 0.375;
                (0.625 - b * b) / nf
            }
            Self::Warren if n == 3 => 0.1875,
            Self::Warren => 0.375 / nf,
        }
    }
}

/// The weights of the mid-edge scheme ([`crate::MidEdge`]).
///
/// * [`Basic`](Self::Basic): every new vertex is the midpoint of its edge (J. Peters and
///   U. Reif, *The simplest subdivision scheme for smoothing polyhedra*, ACM TOG 16(4), 1997,
///   the scheme of their section 2; OpenMesh's `MidpointT`). Around a face of `n != 4` sides
///   the two-step subdominant eigenvalue is `cos^2(pi / n)`: `1/4` at triangles (tied with the
///   ring's `1/4`), towards `1` for large `n`.
/// * [`Improved`](Self::Improved): the new vertices of the edges of an `n`-sided face
///   (`n != 4`) whose edges are all interior, smooth and shared with faces that are not such
///   faces take the Fourier-designed mask [`crate::MidEdge::improved_weights`], which keeps
///   the face's constant and first-harmonic modes of the regular case (two-step eigenvalues
///   `1` and `1/2, 1/2`) and removes every other mode, as Peters and Reif's improvement of the
///   scheme does at extraordinary faces. On a quad it is the basic rule.
///
/// ```
/// use krpa_scheme::MidEdgeWeights;
/// assert_eq!(MidEdgeWeights::default(), MidEdgeWeights::Basic);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum MidEdgeWeights {
    /// Every new vertex at its edge's midpoint.
    #[default]
    Basic,
    /// The improved mask at extraordinary faces.
    Improved,
}

/// All options that shape the limit surface, as in OpenSubdiv's `Sdc::Options`, and
/// krpa's [`LoopWeights`] choice, which OpenSubdiv does not have.
///
/// ```
/// use krpa_scheme::{BoundaryInterpolation, CreasingMethod, Options};
/// let o = Options::default()
///     .with_boundary(BoundaryInterpolation::EdgeAndCorner)
///     .with_creasing(CreasingMethod::Chaikin);
/// assert_eq!(o.boundary, BoundaryInterpolation::EdgeAndCorner);
/// assert_eq!(o.creasing, CreasingMethod::Chaikin);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Options {
    /// Boundary interpolation of vertex data.
    pub boundary: BoundaryInterpolation,
    /// Decay of semi-sharp creases.
    pub creasing: CreasingMethod,
    /// Catmull-Clark weights next to triangles.
    pub triangle_subdivision: TriangleSubdivision,
    /// Loop's smooth vertex weight (Loop's original by default, OpenSubdiv's).
    pub loop_weights: LoopWeights,
    /// The mid-edge scheme's weights (the basic midpoints by default).
    pub mid_edge_weights: MidEdgeWeights,
}

impl Options {
    /// Returns the options with `boundary` replaced.
    ///
    /// ```
    /// use krpa_scheme::{BoundaryInterpolation, Options};
    /// assert_eq!(Options::default().with_boundary(BoundaryInterpolation::None).boundary,
    ///            BoundaryInterpolation::None);
    /// ```
    #[must_use]
    pub fn with_boundary(mut self, boundary: BoundaryInterpolation) -> Self {
        self.boundary = boundary;
        self
    }
    /// Returns the options with `creasing` replaced.
    ///
    /// ```
    /// use krpa_scheme::{CreasingMethod, Options};
    /// assert_eq!(Options::default().with_creasing(CreasingMethod::Chaikin).creasing,
    ///            CreasingMethod::Chaikin);
    /// ```
    #[must_use]
    pub fn with_creasing(mut self, creasing: CreasingMethod) -> Self {
        self.creasing = creasing;
        self
    }
    /// Returns the options with `triangle_subdivision` replaced.
    ///
    /// ```
    /// use krpa_scheme::{Options, TriangleSubdivision};
    /// let o = Options::default().with_triangle_subdivision(TriangleSubdivision::Smooth);
    /// assert_eq!(o.triangle_subdivision, TriangleSubdivision::Smooth);
    /// ```
    #[must_use]
    pub fn with_triangle_subdivision(mut self, t: TriangleSubdivision) -> Self {
        self.triangle_subdivision = t;
        self
    }
    /// Returns the options with `loop_weights` replaced.
    ///
    /// ```
    /// use krpa_scheme::{LoopWeights, Options};
    /// let o = Options::default().with_loop_weights(LoopWeights::Warren);
    /// assert_eq!(o.loop_weights, LoopWeights::Warren);
    /// ```
    #[must_use]
    pub fn with_loop_weights(mut self, w: LoopWeights) -> Self {
        self.loop_weights = w;
        self
    }
    /// Returns the options with `mid_edge_weights` replaced.
    ///
    /// ```
    /// use krpa_scheme::{MidEdgeWeights, Options};
    /// let o = Options::default().with_mid_edge_weights(MidEdgeWeights::Improved);
    /// assert_eq!(o.mid_edge_weights, MidEdgeWeights::Improved);
    /// ```
    #[must_use]
    pub fn with_mid_edge_weights(mut self, w: MidEdgeWeights) -> Self {
        self.mid_edge_weights = w;
        self
    }
}
