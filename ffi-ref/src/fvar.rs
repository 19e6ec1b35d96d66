//! Face-varying data through OpenSubdiv 3.5's Far: one channel (UVs or any three-component
//! value) with its own value index per face-vertex, refined with the vertex topology under one
//! of Sdc's six linear-interpolation modes, interpolated level by level
//! (`PrimvarRefiner::InterpolateFaceVarying`) and taken to the limit
//! (`PrimvarRefiner::LimitFaceVarying`). The oracle for krpa's face-varying channels.
//!
//! ```
//! use ffi_ref::fvar::{self, FVarChannel, FVarMode};
//! use ffi_ref::{Boundary, OsdOptions};
//! use krpa_testkit::shapes;
//!
//! // The cube with one UV value per face-vertex (every edge a seam), mode "all": the refined
//! // UVs stay bilinear, so every level-1 value lies in the unit square.
//! let cube = shapes::cube();
//! let n = cube.face_indices.len();
//! let values: Vec<[f64; 2]> = (0..n).map(|k| [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]][k % 4]).collect();
//! let channel = FVarChannel { mode: FVarMode::All, values, indices: (0..n as u32).collect() };
//! let levels = fvar::refine(&cube, &OsdOptions::catmull_clark(Boundary::EdgeOnly), &channel, 1).unwrap();
//! assert_eq!(levels.len(), 2);
//! assert_eq!(levels[1].indices.len(), 4 * 24);
//! assert!(levels[1].values.iter().all(|uv| (0.0..=1.0).contains(&uv[0]) && (0.0..=1.0).contains(&uv[1])));
//! ```
use crate::raw;
use crate::{Evaluation, FfiError, Library, Location, MeshSoup, OsdOptions, PointsAndTangents};

const LIB: Library = Library::OpenSubdiv;

/// Sdc's face-varying linear-interpolation modes (`Sdc::Options::FVarLinearInterpolation`),
/// in OpenSubdiv's order (the `facevaryinginterpolateboundary` tag values 0 to 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FVarMode {
    /// Smooth everywhere, boundaries included (`FVAR_LINEAR_NONE`).
    None,
    /// Sharpen corners only (`FVAR_LINEAR_CORNERS_ONLY`).
    CornersOnly,
    /// Corners plus junctions of more than two seams (`FVAR_LINEAR_CORNERS_PLUS1`).
    CornersPlus1,
    /// As plus-one, and propagate corners (`FVAR_LINEAR_CORNERS_PLUS2`).
    CornersPlus2,
    /// Sharpen every fvar boundary (`FVAR_LINEAR_BOUNDARIES`).
    Boundaries,
    /// Bilinear everywhere (`FVAR_LINEAR_ALL`, Sdc's default).
    All,
}

impl FVarMode {
    /// All six modes, in tag order.
    pub const ALL: [FVarMode; 6] = [
        FVarMode::None,
        FVarMode::CornersOnly,
        FVarMode::CornersPlus1,
        FVarMode::CornersPlus2,
        FVarMode::Boundaries,
        FVarMode::All,
    ];

    fn code(self) -> i32 {
        match self {
            FVarMode::None => 0,
            FVarMode::CornersOnly => 1,
            FVarMode::CornersPlus1 => 2,
            FVarMode::CornersPlus2 => 3,
            FVarMode::Boundaries => 4,
            FVarMode::All => 5,
        }
    }
}

/// One face-varying channel of two-component values (UVs).
#[derive(Clone, Debug, PartialEq)]
pub struct FVarChannel {
    /// The interpolation mode.
    pub mode: FVarMode,
    /// The channel's values.
    pub values: Vec<[f64; 2]>,
    /// One value index per face-vertex, in the soup's `face_indices` order.
    pub indices: Vec<u32>,
}

/// One level of a refined channel.
#[derive(Clone, Debug, PartialEq)]
pub struct FVarLevel {
    /// The values of the level.
    pub values: Vec<[f64; 2]>,
    /// One value index per face-vertex of the level (faces in OpenSubdiv's level order).
    pub indices: Vec<u32>,
}

/// What [`refine_with_limit`] returns.
#[derive(Clone, Debug, PartialEq)]
pub struct FVarRefinement {
    /// Levels `0..=level`.
    pub levels: Vec<FVarLevel>,
    /// `LimitFaceVarying` of the last level's values (one per value of that level).
    pub limit: Vec<[f64; 2]>,
    /// Per vertex of the last level: whether its face-varying topology differs from the
    /// vertex topology (`!DoesVertexFVarTopologyMatch`: a seam or fvar-boundary vertex).
    pub mismatch: Vec<bool>,
}

fn bad(message: String) -> FfiError {
    FfiError::BadArgument {
        library: LIB,
        message,
    }
}

fn run(
    soup: &MeshSoup,
    options: &OsdOptions,
    channel: &FVarChannel,
    level: u32,
    limit: bool,
) -> Result<FVarRefinement, FfiError> {
    soup.validate()?;
    if level > 8 {
        return Err(bad(format!("fvar level {level} is above 8")));
    }
    let (values, indices) = marshal(soup, channel)?;
    let o = options.to_sys();
    let r = raw::fvar_refine(
        soup,
        &o,
        channel.mode.code(),
        &values,
        &indices,
        level as i32,
        limit,
    )?;
    let uv =
        |k: usize| -> Vec<[f64; 2]> { r.points(k).into_iter().map(|p| [p[0], p[1]]).collect() };
    let levels = (0..=level as usize)
        .map(|k| FVarLevel {
            values: uv(k),
            indices: r.u(k),
        })
        .collect();
    Ok(FVarRefinement {
        levels,
        limit: if limit {
            uv(level as usize + 1)
        } else {
            Vec::new()
        },
        mismatch: r
            .i(level as usize + 1)
            .into_iter()
            .map(|m| m != 0)
            .collect(),
    })
}

/// The channel's values padded to three doubles and its indices as `i32`, after checking
/// the index count and range against the soup.
fn marshal(soup: &MeshSoup, channel: &FVarChannel) -> Result<(Vec<f64>, Vec<i32>), FfiError> {
    if channel.indices.len() != soup.face_indices.len() {
        return Err(bad(format!(
            "{} fvar indices for {} face-vertices",
            channel.indices.len(),
            soup.face_indices.len()
        )));
    }
    if channel.values.len() > i32::MAX as usize {
        return Err(bad("too many fvar values".into()));
    }
    if let Some(k) = channel
        .indices
        .iter()
        .position(|&i| i as usize >= channel.values.len())
    {
        return Err(bad(format!(
            "fvar index at face-vertex {k} is out of range"
        )));
    }
    let values: Vec<f64> = channel
        .values
        .iter()
        .flat_map(|v| [v[0], v[1], 0.0])
        .collect();
    let indices: Vec<i32> = channel.indices.iter().map(|&i| i as i32).collect();
    Ok((values, indices))
}

/// Refines `soup` uniformly `level` times (0 to 8) with one face-varying channel; returns
/// levels `0..=level` of the channel, in OpenSubdiv's face order of each level.
///
/// # Errors
/// [`FfiError::BadArgument`] for a level above 8, an index count that differs from the
/// soup's face-vertex count or an index out of range; [`FfiError::Rejected`] for topology
/// OpenSubdiv refuses.
pub fn refine(
    soup: &MeshSoup,
    options: &OsdOptions,
    channel: &FVarChannel,
    level: u32,
) -> Result<Vec<FVarLevel>, FfiError> {
    Ok(run(soup, options, channel, level, false)?.levels)
}

/// As [`refine`], plus the limit values of the last level's channel values and the fvar
/// topology mismatch flag of each last-level vertex.
///
/// # Errors
/// As [`refine`]; OpenSubdiv's limit evaluation is only run on manifold soups (see
/// `osd::limit`), others are [`FfiError::Rejected`].
pub fn refine_with_limit(
    soup: &MeshSoup,
    options: &OsdOptions,
    channel: &FVarChannel,
    level: u32,
) -> Result<FVarRefinement, FfiError> {
    if let Some(defect) = soup.manifold_defect() {
        return Err(FfiError::Rejected {
            library: LIB,
            message: format!("face-varying limits are only run on manifold input ({defect})"),
        });
    }
    run(soup, options, channel, level, true)
}

/// The first vertex with two faces and no boundary edge (an interior vertex of valence 2).
fn interior_valence_two(soup: &MeshSoup) -> Option<u32> {
    let mut faces = vec![0u32; soup.num_vertices()];
    let mut boundary = vec![false; soup.num_vertices()];
    for &v in &soup.face_indices {
        faces[v as usize] += 1;
    }
    for ((a, b), uses) in soup.edge_uses() {
        if uses == 1 {
            boundary[a as usize] = true;
            boundary[b as usize] = true;
        }
    }
    (0..soup.num_vertices())
        .find(|&v| faces[v] == 2 && !boundary[v])
        .map(|v| v as u32)
}

/// The width in tiles of Bfr's parameterisation of an `n`-gon under Catmull-Clark
/// (`Bfr::Parameterization`, `QUAD_SUBFACES`): 2 below 5 sides, 3 below 10, else
/// `1 + floor(sqrt(n - 1))`.
fn udim(n: u32) -> u32 {
    if n < 5 {
        2
    } else if n < 10 {
        3
    } else {
        1 + ((n - 1) as f64).sqrt() as u32
    }
}

/// Evaluates the channel's face-varying surface with OpenSubdiv's Bfr
/// (`Bfr::RefinerSurfaceFactory::InitFaceVaryingSurface` and `Bfr::Surface::Evaluate`, in
/// double precision) at base-face locations in Bfr's own parameterisation: the unit square
/// on Catmull-Clark quads, the barycentric unit triangle under Loop, and on other
/// Catmull-Clark faces the tile grid of sub-faces (`u, v >= 0` in a tile whose index is
/// below the face size). Values are UVs (two components, zero third component of the
/// derivatives dropped); `found` is false on faces without a face-varying surface.
///
/// # Errors
/// As [`refine`] for the channel; [`FfiError::BadArgument`] for a face out of range or a
/// location outside the face's domain; [`FfiError::Rejected`] for non-manifold soups (Bfr
/// is only run on manifold input, as `osd::bfr_eval`), soups with an interior vertex of
/// valence 2 (OpenSubdiv 3.5's face-varying Bfr crashes on `catmark_val2_interior` under
/// mode boundaries) and topology OpenSubdiv refuses.
///
/// ```
/// use ffi_ref::fvar::{self, FVarChannel, FVarMode};
/// use ffi_ref::{Boundary, Location, OsdOptions};
/// use krpa_testkit::shapes;
/// // A constant channel on the cube evaluates to that constant.
/// let cube = shapes::cube();
/// let channel = FVarChannel { mode: FVarMode::None, values: vec![[0.25, 0.75]], indices: vec![0; 24] };
/// let at = [Location { face: 2, u: 0.3, v: 0.6 }];
/// let e = fvar::bfr_eval(&cube, &OsdOptions::catmull_clark(Boundary::EdgeOnly), &channel, &at).unwrap();
/// assert!(e.found[0]);
/// assert!((e.points.positions[0][0] - 0.25).abs() < 1e-12 && e.points.du[0][0].abs() < 1e-12);
/// ```
pub fn bfr_eval(
    soup: &MeshSoup,
    options: &OsdOptions,
    channel: &FVarChannel,
    at: &[Location],
) -> Result<Evaluation, FfiError> {
    soup.validate()?;
    if let Some(defect) = soup.manifold_defect() {
        return Err(FfiError::Rejected {
            library: LIB,
            message: format!(
                "Bfr face-varying evaluation is only run on manifold input ({defect})"
            ),
        });
    }
    if let Some(v) = interior_valence_two(soup) {
        return Err(FfiError::Rejected {
            library: LIB,
            message: format!(
                "Bfr face-varying evaluation is not run at interior vertices of valence 2 \
                 (vertex {v}; OpenSubdiv 3.5 crashes there)"
            ),
        });
    }
    let (values, indices) = marshal(soup, channel)?;
    let triangles = matches!(options.scheme, crate::Scheme::Loop);
    let (mut face, mut u, mut v) = (Vec::new(), Vec::new(), Vec::new());
    for (k, loc) in at.iter().enumerate() {
        let Some(&n) = soup.face_sizes.get(loc.face as usize) else {
            return Err(bad(format!("location {k}: face {} out of range", loc.face)));
        };
        let ok = loc.u >= 0.0
            && loc.v >= 0.0
            && loc.u.is_finite()
            && loc.v.is_finite()
            && if triangles {
                loc.u + loc.v <= 1.0 + 1e-15
            } else if n == 4 {
                loc.u <= 1.0 && loc.v <= 1.0
            } else {
                let w = udim(n);
                let (ti, tj) = (loc.u.floor() as u32, loc.v.floor() as u32);
                ti < w && tj * w + ti < n && loc.u - ti as f64 <= 0.5 && loc.v - tj as f64 <= 0.5
            };
        if !ok {
            return Err(bad(format!(
                "location {k} {loc:?} is outside the face's domain"
            )));
        }
        face.push(loc.face as i32);
        u.push(loc.u);
        v.push(loc.v);
    }
    let o = options.to_sys();
    let r = raw::fvar_bfr_eval(
        soup,
        &o,
        channel.mode.code(),
        &values,
        &indices,
        &face,
        &u,
        &v,
    )?;
    Ok(Evaluation {
        points: PointsAndTangents {
            positions: r.points(0),
            du: r.points(1),
            dv: r.points(2),
        },
        found: r.i(0).into_iter().map(|f| f != 0).collect(),
    })
}
