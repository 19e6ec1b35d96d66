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

/// All options that shape the limit surface, as in OpenSubdiv's `Sdc::Options`.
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
}
