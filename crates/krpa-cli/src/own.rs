//! The six schemes beyond OpenSubdiv's (sqrt(3), Doo-Sabin, modified butterfly, mid-edge,
//! Kobbelt, interpolating sqrt(3)), refined by krpa-subdiv's engine (`Refiner` and
//! `PrimvarRefiner`, in parallel on the `--threads` pool): creases, corners, holes and the
//! three boundary modes for all six (krpa-subdiv's rules); limit positions (the library's)
//! for the primal schemes, not for the dual ones.

use std::time::Instant;

use krpa_mesh::obj::ObjData;
use krpa_mesh::tags::SubdivTags;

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

/// Refines `data` (named `name`) `levels` times with `scheme`: the file's crease, corner
/// and hole tags, its boundary mode and crease method (`flags`, `--boundary` and
/// `--creasing`, over the file's tags), and the mid-edge weights (`--mid-edge-weights`) go to the refiner, every scheme taking all of them
/// (krpa-subdiv's rules; boundary mode none makes holes of the faces at the boundary, as
/// OpenSubdiv does), and the result carries the decayed creases and corners, the hole faces
/// and the boundary and crease-method tags, as for the OpenSubdiv schemes. Hole faces are
/// refined as if they were there and their child faces stay, tagged holes (for the sqrt(3)
/// and dual splits, whose child faces straddle parent faces, every child face that overlaps
/// a hole). Groups and materials go to every child face from its base face; vertex colours
/// are refined by the scheme's vertex rules (and left at the last level by `--limit`);
/// normals are dropped with a warning. The run is [`crate::engine::subdivide`]'s (its
/// memory guard from `Refiner::estimate`, its phases), with the library's limit positions
/// of the last level with `limit` (`PrimvarRefiner::limit`).
///
/// # Errors
/// Bad input (exit 3) for a mesh the scheme rejects (non-triangles for sqrt3 and butterfly,
/// non-quads and interior vertices of valence below 3 for kobbelt, non-manifold meshes,
/// interior vertices of valence 2 for the dual schemes), and for a run whose estimated
/// memory passes `budget`. With `limit`, a vertex without a limit rule (a boundary vertex
/// of the dual schemes, one beside a crease) keeps its refined position, with a warning.
#[allow(clippy::too_many_arguments)]
pub fn subdivide(
    data: &ObjData,
    name: &str,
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
    let mut options = crate::engine::options(tags, flags.0, flags.1);
    if let Some(w) = flags.2 {
        options.mid_edge_weights = w;
    }
    // The engine on the mesh with its creases, corners and holes: positions as they are.
    let plain = ObjData {
        positions: data.positions.clone(),
        face_sizes: data.face_sizes.clone(),
        face_vertices: data.face_vertices.clone(),
        attributes: data.attributes.clone(),
        vertex_colors: data.vertex_colors.clone(),
        tags: SubdivTags {
            creases: tags.creases.clone(),
            corners: tags.corners.clone(),
            holes: tags.holes.clone(),
            ..Default::default()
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
