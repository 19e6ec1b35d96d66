//! # ffi-ref
//!
//! Dev-only test oracles for krpa (`publish = false`, not a default workspace member): a
//! C++17 shim over Debian's **OpenSubdiv 3.5** ([`osd`]), **OpenMesh 9** ([`openmesh`]) and
//! **CGAL 5.5** ([`cgal`]), behind a safe Rust API.
//!
//! Input is always a [`MeshSoup`] (positions, face sizes, face indices, creases, corners,
//! holes), validated before it crosses the boundary. Output is plain data: refined levels,
//! limit positions with tangents, stencil tables, patch evaluations, half-edge query results.
//! Every C++ exception is caught inside the shim and comes back as an [`FfiError`]; nothing
//! unwinds across the boundary.
//!
//! ```
//! use ffi_ref::{osd, Boundary, OsdOptions};
//! use krpa_testkit::shapes;
//!
//! let levels = osd::refine_uniform(&shapes::cube(), &OsdOptions::catmull_clark(Boundary::EdgeOnly), 2)
//!     .unwrap();
//! assert_eq!(levels.len(), 3);
//! assert_eq!(levels[2].face_sizes.len(), 6 * 16);
//! // V - E + F stays 2 on the refined sphere.
//! let soup = levels[2].to_soup(false);
//! assert_eq!(soup.num_vertices() as i64 - soup.edges().len() as i64 + soup.num_faces() as i64, 2);
//! ```
//!
//! The libraries must be installed (`apt-get install -y --no-install-recommends libosd-dev
//! libopenmesh-dev libcgal-dev libgmp-dev libmpfr-dev`); the build script says so when they
//! are not.

mod raw;
mod sys;

pub mod cgal;
pub mod fvar;
pub mod openmesh;
pub mod osd;
pub mod osd_bench;

pub use krpa_testkit::{Boundary, Creasing, MeshSoup, Scheme, SoupError, TriangleWeights};

/// Which library an error came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Library {
    /// OpenSubdiv.
    OpenSubdiv,
    /// OpenMesh.
    OpenMesh,
    /// CGAL.
    Cgal,
}

impl std::fmt::Display for Library {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Library::OpenSubdiv => "OpenSubdiv",
            Library::OpenMesh => "OpenMesh",
            Library::Cgal => "CGAL",
        })
    }
}

/// Why an oracle call failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FfiError {
    /// The soup is invalid (checked before anything reaches C++).
    #[error("invalid mesh soup: {0}")]
    InvalidSoup(#[from] SoupError),
    /// An argument other than the soup is out of range.
    #[error("{library}: bad argument: {message}")]
    BadArgument {
        /// The library the call was for.
        library: Library,
        /// What is wrong.
        message: String,
    },
    /// The library refused the input (e.g. OpenSubdiv's topology validation, a face
    /// OpenMesh or CGAL cannot add, a scheme that needs triangles).
    #[error("{library} rejected the input: {message}")]
    Rejected {
        /// The library.
        library: Library,
        /// Its reason.
        message: String,
    },
    /// The library threw a `std::exception`.
    #[error("{library} threw: {message}")]
    Exception {
        /// The library.
        library: Library,
        /// The exception's `what()`.
        message: String,
    },
    /// The library threw something that is not a `std::exception`.
    #[error("{library} threw an unknown exception")]
    UnknownException {
        /// The library.
        library: Library,
    },
    /// The library ran out of memory.
    #[error("{library} ran out of memory")]
    OutOfMemory {
        /// The library.
        library: Library,
    },
}

/// OpenSubdiv's subdivision options. There is deliberately no `Default`: OpenSubdiv's own
/// default boundary mode is `None`, which is rarely what a test means, so every caller says
/// which mode it wants.
///
/// ```
/// use ffi_ref::{Boundary, Creasing, OsdOptions, Scheme, TriangleWeights};
/// let o = OsdOptions::catmull_clark(Boundary::EdgeAndCorner).with_creasing(Creasing::Chaikin);
/// assert_eq!(o.scheme, Scheme::CatmullClark);
/// assert_eq!(o.triangles, TriangleWeights::CatmullClark);
/// assert_eq!(o.creasing, Creasing::Chaikin);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OsdOptions {
    /// The scheme.
    pub scheme: Scheme,
    /// Boundary interpolation.
    pub boundary: Boundary,
    /// Crease decay.
    pub creasing: Creasing,
    /// Catmull-Clark weights at triangles.
    pub triangles: TriangleWeights,
}

impl OsdOptions {
    /// The given scheme and boundary mode, uniform creasing, Catmull-Clark triangle weights.
    pub fn new(scheme: Scheme, boundary: Boundary) -> Self {
        OsdOptions {
            scheme,
            boundary,
            creasing: Creasing::Uniform,
            triangles: TriangleWeights::CatmullClark,
        }
    }

    /// Catmull-Clark with the given boundary mode.
    pub fn catmull_clark(boundary: Boundary) -> Self {
        Self::new(Scheme::CatmullClark, boundary)
    }

    /// Loop with the given boundary mode.
    pub fn loop_scheme(boundary: Boundary) -> Self {
        Self::new(Scheme::Loop, boundary)
    }

    /// Bilinear with the given boundary mode.
    pub fn bilinear(boundary: Boundary) -> Self {
        Self::new(Scheme::Bilinear, boundary)
    }

    /// The same options with another creasing method.
    pub fn with_creasing(self, creasing: Creasing) -> Self {
        OsdOptions { creasing, ..self }
    }

    /// The same options with other triangle weights.
    pub fn with_triangles(self, triangles: TriangleWeights) -> Self {
        OsdOptions { triangles, ..self }
    }

    pub(crate) fn to_sys(self) -> sys::OsdOptions {
        sys::OsdOptions {
            scheme: match self.scheme {
                Scheme::Bilinear => 0,
                Scheme::CatmullClark => 1,
                Scheme::Loop => 2,
            },
            boundary: match self.boundary {
                Boundary::None => 0,
                Boundary::EdgeOnly => 1,
                Boundary::EdgeAndCorner => 2,
            },
            creasing: match self.creasing {
                Creasing::Uniform => 0,
                Creasing::Chaikin => 1,
            },
            triangles: match self.triangles {
                TriangleWeights::CatmullClark => 0,
                TriangleWeights::Smooth => 1,
            },
        }
    }
}

/// Faces and positions of one refinement level.
#[derive(Clone, Debug, PartialEq)]
pub struct RefinedLevel {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Number of vertices of each face.
    pub face_sizes: Vec<u32>,
    /// Vertex indices of all faces, face after face.
    pub face_indices: Vec<u32>,
    /// Whether each face is a hole (or a child of one).
    pub holes: Vec<bool>,
}

impl RefinedLevel {
    /// The level as a soup, without tags; hole faces are dropped when `drop_holes`.
    pub fn to_soup(&self, drop_holes: bool) -> MeshSoup {
        let mut s = MeshSoup {
            positions: self.positions.clone(),
            ..MeshSoup::default()
        };
        let mut start = 0usize;
        for (f, &n) in self.face_sizes.iter().enumerate() {
            let end = start + n as usize;
            if !(drop_holes && self.holes[f]) {
                s.face_sizes.push(n);
                s.face_indices
                    .extend_from_slice(&self.face_indices[start..end]);
            }
            start = end;
        }
        s
    }
}

/// Points with their first partial derivatives, one entry per input point or location.
#[derive(Clone, Debug, PartialEq)]
pub struct PointsAndTangents {
    /// Positions.
    pub positions: Vec<[f64; 3]>,
    /// First derivatives (or first limit tangents).
    pub du: Vec<[f64; 3]>,
    /// Second derivatives (or second limit tangents).
    pub dv: Vec<[f64; 3]>,
}

/// A surface location: a face (a ptex face for the patch table) and its `(u, v)` parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Location {
    /// The face.
    pub face: u32,
    /// First parameter.
    pub u: f64,
    /// Second parameter.
    pub v: f64,
}

/// Surface evaluations at a list of locations.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// Positions and partial derivatives (zero where `found` is false).
    pub points: PointsAndTangents,
    /// Whether the location lies on the limit surface (false for holes and faces the
    /// boundary mode leaves out).
    pub found: Vec<bool>,
}

/// A table of linear combinations in compressed-row form: row `r` uses
/// `indices[offsets[r]..offsets[r + 1]]` with the matching `weights`.
#[derive(Clone, Debug, PartialEq)]
pub struct Stencils {
    /// Row starts, one more than the number of rows.
    pub offsets: Vec<usize>,
    /// Control point indices.
    pub indices: Vec<u32>,
    /// Weights.
    pub weights: Vec<f64>,
}

impl Stencils {
    fn from_sizes(sizes: &[u32], indices: Vec<u32>, weights: Vec<f64>) -> Self {
        let mut offsets = vec![0usize];
        for &s in sizes {
            offsets.push(offsets.last().copied().unwrap_or(0) + s as usize);
        }
        Stencils {
            offsets,
            indices,
            weights,
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Whether the table has no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Row `r` as (indices, weights).
    pub fn row(&self, r: usize) -> (&[u32], &[f64]) {
        let (a, b) = (self.offsets[r], self.offsets[r + 1]);
        (&self.indices[a..b], &self.weights[a..b])
    }

    /// Applies the table to control points. Indices out of range yield an error.
    pub fn apply(&self, points: &[[f64; 3]]) -> Result<Vec<[f64; 3]>, SoupError> {
        Self::apply_weights(&self.offsets, &self.indices, &self.weights, points)
    }

    fn apply_weights(
        offsets: &[usize],
        indices: &[u32],
        weights: &[f64],
        points: &[[f64; 3]],
    ) -> Result<Vec<[f64; 3]>, SoupError> {
        let mut out = Vec::with_capacity(offsets.len().saturating_sub(1));
        for r in 0..offsets.len().saturating_sub(1) {
            let mut acc = [0.0; 3];
            for k in offsets[r]..offsets[r + 1] {
                let p =
                    points
                        .get(indices[k] as usize)
                        .ok_or_else(|| SoupError::VertexOutOfRange {
                            what: format!("stencil {r}"),
                            vertex: indices[k],
                            num_vertices: points.len(),
                        })?;
                for c in 0..3 {
                    acc[c] += weights[k] * p[c];
                }
            }
            out.push(acc);
        }
        Ok(out)
    }
}

/// Limit stencils: one row per location for the position and each first derivative.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitStencils {
    /// Position weights (and the shared offsets and indices).
    pub position: Stencils,
    /// Weights of the derivative in u.
    pub du_weights: Vec<f64>,
    /// Weights of the derivative in v.
    pub dv_weights: Vec<f64>,
}

impl LimitStencils {
    /// Applies the stencils to control points.
    pub fn apply(&self, points: &[[f64; 3]]) -> Result<PointsAndTangents, SoupError> {
        let s = &self.position;
        Ok(PointsAndTangents {
            positions: s.apply(points)?,
            du: Stencils::apply_weights(&s.offsets, &s.indices, &self.du_weights, points)?,
            dv: Stencils::apply_weights(&s.offsets, &s.indices, &self.dv_weights, points)?,
        })
    }
}

/// The positions and faces of a result slot pair, as a soup.
fn soup_from(r: &raw::RawResult, fpos: usize, isizes: usize, iindices: usize) -> MeshSoup {
    MeshSoup {
        positions: r.points(fpos),
        face_sizes: r.u(isizes),
        face_indices: r.u(iindices),
        ..MeshSoup::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencils_apply_and_report_bad_indices() {
        let s = Stencils::from_sizes(&[2, 1], vec![0, 1, 1], vec![0.25, 0.75, 1.0]);
        assert_eq!(s.len(), 2);
        assert_eq!(s.row(1), (&[1u32][..], &[1.0][..]));
        let p = [[0.0, 0.0, 0.0], [4.0, 8.0, 0.0]];
        assert_eq!(s.apply(&p).unwrap(), vec![[3.0, 6.0, 0.0], [4.0, 8.0, 0.0]]);
        assert!(s.apply(&p[..1]).is_err());
    }

    #[test]
    fn level_to_soup_drops_holes() {
        let l = RefinedLevel {
            positions: vec![[0.0; 3]; 4],
            face_sizes: vec![3, 3],
            face_indices: vec![0, 1, 2, 0, 2, 3],
            holes: vec![false, true],
        };
        assert_eq!(l.to_soup(true).face_indices, vec![0, 1, 2]);
        assert_eq!(l.to_soup(false).num_faces(), 2);
    }
}
