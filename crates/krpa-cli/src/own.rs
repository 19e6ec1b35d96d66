//! The six schemes beyond OpenSubdiv's (sqrt(3), Doo-Sabin, modified butterfly, mid-edge,
//! Kobbelt, interpolating sqrt(3)), refined by krpa-subdiv's engine (`Refiner` and
//! `PrimvarRefiner`, in parallel on the `--threads` pool): creases and corners for sqrt(3),
//! butterfly, kobbelt, Doo-Sabin, mid-edge and interpolating sqrt(3) (the schemes whose
//! `SchemeKind::supports_creases`), no holes or
//! boundary modes beyond edge-only; limit positions (the library's) for the primal schemes,
//! not for the dual ones.

use std::time::Instant;

use krpa_mesh::obj::ObjData;
use krpa_mesh::tags::SubdivTags;
use krpa_scheme::{BoundaryInterpolation, Options};

use crate::engine::{Job, Subdivided};
use crate::{Boundary, CliError, Creasing, Scheme};

/// One of the schemes with their own split.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Own {
    /// Kobbelt's sqrt(3) (triangles).
    Sqrt3,
    /// Doo-Sabin (any polygons).
    DooSabin,
    /// Modified butterfly (triangles).
    Butterfly,
    /// Mid-edge (any polygons).
    MidEdge,
    /// Kobbelt's interpolatory quad scheme (quad meshes; regular boundary vertices).
    Kobbelt,
    /// Labsik and Greiner's interpolating sqrt(3) (closed triangle meshes).
    InterpolatingSqrt3,
}

/// The own-split engine of a command-line scheme, if it has one.
pub fn own(scheme: Scheme) -> Option<Own> {
    match scheme {
        Scheme::Sqrt3 => Some(Own::Sqrt3),
        Scheme::DooSabin => Some(Own::DooSabin),
        Scheme::Butterfly => Some(Own::Butterfly),
        Scheme::MidEdge => Some(Own::MidEdge),
        Scheme::Kobbelt => Some(Own::Kobbelt),
        Scheme::InterpolatingSqrt3 => Some(Own::InterpolatingSqrt3),
        _ => None,
    }
}

impl Own {
    /// The library's scheme.
    pub fn kind(self) -> krpa_scheme::SchemeKind {
        use krpa_scheme::SchemeKind;
        match self {
            Own::Sqrt3 => SchemeKind::Sqrt3,
            Own::DooSabin => SchemeKind::DooSabin,
            Own::Butterfly => SchemeKind::Butterfly,
            Own::MidEdge => SchemeKind::MidEdge,
            Own::Kobbelt => SchemeKind::Kobbelt,
            Own::InterpolatingSqrt3 => SchemeKind::InterpolatingSqrt3,
        }
    }

    /// Whether `--limit` is built ([`SchemeKind::has_limit`](krpa_scheme::SchemeKind::has_limit):
    /// limits at vertices, every scheme; the dual schemes' from the face a vertex's children
    /// make one level down).
    pub fn has_limit(self) -> bool {
        self.kind().has_limit()
    }
}

fn nanos(t: Instant) -> u64 {
    u64::try_from(t.elapsed().as_nanos()).unwrap_or(u64::MAX)
}

/// Refines `data` (named `name`) `levels` times with `scheme`. For the schemes with crease
/// rules ([`SchemeKind::supports_creases`](krpa_scheme::SchemeKind::supports_creases):
/// sqrt3, butterfly, kobbelt, doo-sabin and mid-edge) the file's crease and corner tags and its crease method go
/// to the refiner (`flags`, `--boundary` and `--creasing`, over the file's tags, and
/// `--mid-edge-weights`; boundary
/// mode `none` is not built for them and falls back to edge-only with a warning), and the
/// result carries the decayed tags; the other schemes ignore creases and corners with a
/// warning on stderr. Hole tags are bad input, since refining the hole faces would change
/// the surface. Groups and materials go to every child face from its base face; vertex
/// colours are refined by the scheme's vertex rules (and left at the last level by
/// `--limit`); normals are dropped with a warning. The run is
/// [`crate::engine::subdivide`]'s (its memory guard from `Refiner::estimate`, its phases),
/// with the library's limit positions of the last level with `limit`
/// (`PrimvarRefiner::limit`).
///
/// # Errors
/// Bad input (exit 3) for a mesh the scheme rejects (non-triangles for sqrt3 and butterfly,
/// non-quads and interior vertices of
/// valence below 3 for kobbelt, non-manifold meshes, interior vertices of valence 2 for the
/// dual schemes, holes), for a run whose estimated memory passes `budget`, and with
/// `limit` for a vertex without a limit rule (sqrt(3): an interior vertex of a boundary
/// face when the last level is odd).
#[allow(clippy::too_many_arguments)]
pub fn subdivide(
    data: &ObjData,
    name: &str,
    scheme: Scheme,
    own: Own,
    levels: u32,
    budget: usize,
    count_edges: bool,
    limit: bool,
    flags: (
        Option<Boundary>,
        Option<Creasing>,
        Option<krpa_scheme::MidEdgeWeights>,
    ),
) -> Result<Subdivided, CliError> {
    let t = Instant::now();
    let tags = &data.tags;
    if !tags.holes.is_empty() {
        return Err(CliError::BadInput(format!(
            "{name}: the mesh has hole tags, but the {} scheme has no holes",
            scheme.name()
        )));
    }
    let creases = own.kind().supports_creases();
    if !creases && (!tags.creases.is_empty() || !tags.corners.is_empty()) {
        crate::warn(format!(
            "{name}: the {} scheme has no creases or corners; the file's crease and corner tags are ignored",
            scheme.name()
        ));
    }
    let mut options = Options::default();
    if creases {
        options = crate::engine::options(tags, flags.0, flags.1);
        if options.boundary == BoundaryInterpolation::None {
            crate::warn(format!(
                "{name}: boundary mode none is not built for the {} scheme; edge-only is used",
                scheme.name()
            ));
            options.boundary = BoundaryInterpolation::EdgeOnly;
        }
    }
    if let Some(w) = flags.2 {
        options.mid_edge_weights = w;
    }
    // The engine on the mesh with its creases and corners where the scheme has them, else
    // without tags: positions as they are.
    let plain = ObjData {
        positions: data.positions.clone(),
        face_sizes: data.face_sizes.clone(),
        face_vertices: data.face_vertices.clone(),
        attributes: data.attributes.clone(),
        vertex_colors: data.vertex_colors.clone(),
        tags: if creases {
            SubdivTags {
                creases: tags.creases.clone(),
                corners: tags.corners.clone(),
                ..Default::default()
            }
        } else {
            Default::default()
        },
        ..Default::default()
    };
    let job = Job {
        budget,
        count_edges,
        limit,
        ..Job::new(own.kind(), options, levels)
    };
    let setup = nanos(t);
    let mut r = crate::engine::subdivide(&plain, name, &job, || {})?;
    if data.face_normals.is_some() {
        crate::warn(format!(
            "{name}: the input's normals are dropped: {}",
            crate::engine::normals_dropped_because(own.kind(), false)
        ));
    }
    r.times.build = r.times.build.saturating_add(setup);
    // The result has its creases and corners with their decayed sharpness (the schemes
    // with crease rules) and no other tags.
    r.data.tags = if creases {
        SubdivTags {
            creases: std::mem::take(&mut r.data.tags.creases),
            corners: std::mem::take(&mut r.data.tags.corners),
            ..Default::default()
        }
    } else {
        SubdivTags::default()
    };
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_own_scheme_refines_the_tetrahedron() {
        let p = vec![
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ];
        let data = ObjData {
            positions: p,
            face_sizes: vec![3; 4],
            face_vertices: vec![0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2],
            ..Default::default()
        };
        for (s, faces) in [
            (Scheme::Sqrt3, 12),
            (Scheme::DooSabin, 14),
            (Scheme::Butterfly, 16),
            (Scheme::MidEdge, 8),
            (Scheme::InterpolatingSqrt3, 12),
        ] {
            let own = own(s).unwrap();
            let r = subdivide(
                &data,
                "t",
                s,
                own,
                1,
                usize::MAX,
                true,
                false,
                (None, None, None),
            )
            .unwrap();
            assert_eq!(r.output.faces, faces, "{s:?}");
            assert_eq!(r.input.edges, 6);
        }
    }
}
