//! OpenSubdiv-style subdivision tags, as carried by OBJ `t` lines.
//!
//! The syntax (from RenderMan and OpenSubdiv's regression shapes) is
//! `t NAME NI/NF/NS INTS... FLOATS... STRINGS...`, where `NI`, `NF` and `NS` count the
//! integer, float and string arguments. Vertex and face indices in tags are 0-based.

/// Boundary interpolation rule (`t interpolateboundary 1/0/0 k`).
///
/// The numeric values are OpenSubdiv's `Sdc::Options::VtxBoundaryInterpolation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum InterpolateBoundary {
    /// `0`: boundary faces are not subdivided into a limit surface.
    None,
    /// `1`: boundary edges are sharp and boundary vertices in one face are corners.
    EdgeAndCorner,
    /// `2`: boundary edges are sharp, vertices are not made corners.
    EdgeOnly,
}

impl InterpolateBoundary {
    /// The integer written in the tag.
    ///
    /// ```
    /// use krpa_mesh::tags::InterpolateBoundary;
    /// assert_eq!(InterpolateBoundary::EdgeOnly.code(), 2);
    /// assert_eq!(InterpolateBoundary::from_code(1), Some(InterpolateBoundary::EdgeAndCorner));
    /// ```
    pub fn code(self) -> i64 {
        match self {
            Self::None => 0,
            Self::EdgeAndCorner => 1,
            Self::EdgeOnly => 2,
        }
    }

    /// The rule for a tag integer, `None` if it is not 0, 1 or 2.
    pub fn from_code(code: i64) -> Option<Self> {
        match code {
            0 => Some(Self::None),
            1 => Some(Self::EdgeAndCorner),
            2 => Some(Self::EdgeOnly),
            _ => None,
        }
    }
}

/// Crease sharpness decay rule (`t creasemethod 0/0/1 normal|chaikin`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CreaseMethod {
    /// `normal`: uniform decay, sharpness minus one per level.
    Uniform,
    /// `chaikin`: Chaikin's averaging of neighbouring sharpness (DeRose, Kass and Truong,
    /// "Subdivision Surfaces in Character Animation", SIGGRAPH 1998).
    Chaikin,
}

impl CreaseMethod {
    /// The string written in the tag.
    ///
    /// ```
    /// use krpa_mesh::tags::CreaseMethod;
    /// assert_eq!(CreaseMethod::Chaikin.name(), "chaikin");
    /// assert_eq!(CreaseMethod::from_name("normal"), Some(CreaseMethod::Uniform));
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Uniform => "normal",
            Self::Chaikin => "chaikin",
        }
    }

    /// The method for a tag string.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "normal" | "uniform" => Some(Self::Uniform),
            "chaikin" => Some(Self::Chaikin),
            _ => None,
        }
    }
}

/// Catmull-Clark weights for triangles (`t smoothtriangles 0/0/1 catmark|smooth`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum TriangleSubdivision {
    /// `catmark`: the plain Catmull-Clark rules.
    Catmark,
    /// `smooth`: modified weights that smooth triangles (OpenSubdiv `TRI_SUB_SMOOTH`).
    Smooth,
}

impl TriangleSubdivision {
    /// The string written in the tag.
    ///
    /// ```
    /// use krpa_mesh::tags::TriangleSubdivision;
    /// assert_eq!(TriangleSubdivision::from_name("smooth"), Some(TriangleSubdivision::Smooth));
    /// assert_eq!(TriangleSubdivision::Catmark.name(), "catmark");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Self::Catmark => "catmark",
            Self::Smooth => "smooth",
        }
    }

    /// The rule for a tag string.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "catmark" => Some(Self::Catmark),
            "smooth" => Some(Self::Smooth),
            _ => None,
        }
    }
}

/// One creased edge: vertices `v0`, `v1` (0-based) and sharpness (10 or more is infinitely
/// sharp in OpenSubdiv).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EdgeCrease {
    /// One end.
    pub v0: u32,
    /// The other end.
    pub v1: u32,
    /// Sharpness, finite and non-negative.
    pub sharpness: f64,
}

/// A tag krpa does not interpret (for example the hierarchical edits `vertexedit`,
/// `edgeedit`, `faceedit`), kept verbatim so it is written back.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RawTag {
    /// Tag name.
    pub name: String,
    /// Integer arguments.
    pub ints: Vec<i64>,
    /// Float arguments.
    pub floats: Vec<f64>,
    /// String arguments.
    pub strings: Vec<String>,
}

/// All subdivision tags of a mesh file.
///
/// ```
/// use krpa_mesh::tags::SubdivTags;
/// let t = SubdivTags::default();
/// assert!(t.is_empty());
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SubdivTags {
    /// Creased edges, one entry per edge (crease chains are expanded into pairs).
    pub creases: Vec<EdgeCrease>,
    /// Corner (vertex) sharpness: `(vertex, sharpness)`.
    pub corners: Vec<(u32, f64)>,
    /// Hole faces (0-based face indices).
    pub holes: Vec<u32>,
    /// `interpolateboundary`, if given.
    pub interpolate_boundary: Option<InterpolateBoundary>,
    /// `facevaryinginterpolateboundary` (0 to 5, OpenSubdiv's `FVarLinearInterpolation`
    /// order), if given.
    pub face_varying_interpolate_boundary: Option<u32>,
    /// `creasemethod`, if given.
    pub crease_method: Option<CreaseMethod>,
    /// `smoothtriangles`, if given.
    pub smooth_triangles: Option<TriangleSubdivision>,
    /// Tags krpa does not interpret, kept verbatim.
    pub other: Vec<RawTag>,
}

impl SubdivTags {
    /// True when no tag is set.
    pub fn is_empty(&self) -> bool {
        self.creases.is_empty()
            && self.corners.is_empty()
            && self.holes.is_empty()
            && self.interpolate_boundary.is_none()
            && self.face_varying_interpolate_boundary.is_none()
            && self.crease_method.is_none()
            && self.smooth_triangles.is_none()
            && self.other.is_empty()
    }
}
