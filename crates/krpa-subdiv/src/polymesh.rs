//! The output of the schemes with their own splits (sqrt(3), Doo-Sabin, butterfly,
//! mid-edge), their errors, and the small half-edge adjacency they refine from.

use crate::{SubdivError, TopologyDescriptor};

/// One level of a mesh refined by one of the schemes with their own splits: faces as flat
/// slices (as in [`TopologyDescriptor`]) and one point per vertex.
///
/// Faces are counter-clockwise seen from outside when the input's are.
///
/// ```
/// use krpa_subdiv::{PolyMesh, TopologyDescriptor};
/// let m = PolyMesh { face_sizes: vec![3], face_vertices: vec![0, 1, 2], points: vec![0.0, 1.0, 2.0] };
/// assert_eq!(m.face(0), &[0, 1, 2]);
/// assert_eq!(m.descriptor(), TopologyDescriptor::new(3, &[3], &[0, 1, 2]));
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PolyMesh<P> {
    /// Number of vertices of each face.
    pub face_sizes: Vec<u32>,
    /// Vertex indices of all faces, concatenated.
    pub face_vertices: Vec<u32>,
    /// One point (or any primvar) per vertex.
    pub points: Vec<P>,
}

impl<P> PolyMesh<P> {
    /// Number of vertices (points).
    ///
    /// ```
    /// let m = krpa_subdiv::PolyMesh::<f64>::default();
    /// assert_eq!(m.num_vertices(), 0);
    /// ```
    pub fn num_vertices(&self) -> usize {
        self.points.len()
    }

    /// Number of faces.
    ///
    /// ```
    /// let m = krpa_subdiv::PolyMesh::<f64>::default();
    /// assert_eq!(m.num_faces(), 0);
    /// ```
    pub fn num_faces(&self) -> usize {
        self.face_sizes.len()
    }

    /// The vertices of face `f`.
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    ///
    /// ```
    /// let m = krpa_subdiv::PolyMesh { face_sizes: vec![3, 3], face_vertices: vec![0, 1, 2, 2, 1, 3], points: vec![0.0; 4] };
    /// assert_eq!(m.face(1), &[2, 1, 3]);
    /// ```
    pub fn face(&self, f: usize) -> &[u32] {
        let start: usize = self.face_sizes[..f].iter().map(|&n| n as usize).sum();
        &self.face_vertices[start..start + self.face_sizes[f] as usize]
    }

    /// The topology as a descriptor (without tags), e.g. to refine it further with another
    /// scheme.
    ///
    /// ```
    /// let m = krpa_subdiv::PolyMesh { face_sizes: vec![3], face_vertices: vec![0, 1, 2], points: vec![0.0; 3] };
    /// assert_eq!(m.descriptor().num_vertices, 3);
    /// ```
    pub fn descriptor(&self) -> TopologyDescriptor<'_> {
        TopologyDescriptor::new(self.points.len(), &self.face_sizes, &self.face_vertices)
    }
}

/// The errors of the schemes with their own splits (sqrt(3), Doo-Sabin, butterfly,
/// mid-edge, Kobbelt), folded into [`SubdivError`]: one error type for every scheme. The
/// name stays for existing code.
///
/// ```
/// use krpa_subdiv::{SchemeError, SubdivError, TopologyDescriptor, sqrt3};
/// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
/// let e: SubdivError = sqrt3(&d, &[0.0; 4], 1).unwrap_err();
/// assert_eq!(e, SchemeError::NotTriangle { scheme: "sqrt3", face: 0, size: 4 });
/// ```
pub type SchemeError = SubdivError;

pub(crate) const NONE: u32 = u32::MAX;

/// Half-edges of an oriented manifold polygon mesh (with boundary): half-edge `h` is corner
/// `h` of the flat face-vertex list, running from `fv[h]` to the next corner of its face.
pub(crate) struct Adjacency {
    /// Face-vertex indices (the half-edges' start vertices).
    pub fv: Vec<u32>,
    /// Face of each half-edge.
    pub face: Vec<u32>,
    /// Start of each face's corners, `num_faces + 1` entries.
    pub offsets: Vec<usize>,
    /// The opposite half-edge, [`NONE`] on the boundary.
    pub twin: Vec<u32>,
    /// Edge index of each half-edge (edges numbered in the order of first appearance).
    pub edge: Vec<u32>,
    /// One half-edge of each edge (the first to appear).
    pub edge_halfedge: Vec<u32>,
    /// Per vertex: an outgoing half-edge starting its counter-clockwise fan (the outgoing
    /// boundary half-edge on the boundary), [`NONE`] for an isolated vertex.
    pub first_out: Vec<u32>,
    /// Per vertex: the incoming boundary half-edge, [`NONE`] for interior vertices.
    pub boundary_in: Vec<u32>,
    /// Per vertex: the number of outgoing half-edges (faces around it).
    pub num_out: Vec<u32>,
    /// The memory budget of the next level, in bytes of topology.
    pub budget: usize,
}

impl Adjacency {
    /// Validates the mesh and builds its half-edges. With `pinched`, boundary vertices may
    /// have several fans (the mid-edge scheme makes such vertices on open meshes); they
    /// count as boundary vertices, with no fan order.
    pub fn new(
        scheme: &'static str,
        d: &TopologyDescriptor<'_>,
        num_points: usize,
        face_size: Option<usize>,
        pinched: bool,
    ) -> Result<Self, SchemeError> {
        check_tags(scheme, d)?;
        let nv = d.num_vertices;
        if num_points != nv {
            return Err(SchemeError::PointCount {
                num_vertices: nv,
                points: num_points,
            });
        }
        d.check_faces()?;
        let expected = d.face_vertices.len();
        if expected >= NONE as usize || nv >= NONE as usize {
            return Err(SchemeError::TooLarge {
                level: 0,
                what: "corners",
            });
        }
        let mut offsets = Vec::with_capacity(d.face_sizes.len() + 1);
        let mut face = Vec::with_capacity(expected);
        offsets.push(0);
        let mut start = 0usize;
        let mut seen = vec![0u32; nv];
        for (f, &n) in d.face_sizes.iter().enumerate() {
            let n = n as usize;
            match face_size {
                Some(3) if n != 3 => {
                    return Err(SchemeError::NotTriangle {
                        scheme,
                        face: f,
                        size: n,
                    });
                }
                Some(k) if n != k => {
                    return Err(SchemeError::NotQuad {
                        scheme,
                        face: f,
                        size: n,
                    });
                }
                _ => {}
            }
            // `seen[v]`: the last face (plus one) that used `v`; linear in the face size.
            for &v in &d.face_vertices[start..start + n] {
                if seen[v as usize] == f as u32 + 1 {
                    return Err(SchemeError::RepeatedVertex { face: f, vertex: v });
                }
                seen[v as usize] = f as u32 + 1;
            }
            start += n;
            offsets.push(start);
            face.extend(std::iter::repeat_n(f as u32, n));
        }
        let fv = d.face_vertices.to_vec();
        let mut adj = Adjacency {
            fv,
            face,
            offsets,
            twin: vec![NONE; expected],
            edge: vec![NONE; expected],
            edge_halfedge: Vec::new(),
            first_out: vec![NONE; nv],
            boundary_in: vec![NONE; nv],
            num_out: vec![0; nv],
            budget: crate::DEFAULT_MEMORY_BUDGET,
        };
        let mut directed = std::collections::HashMap::with_capacity(expected);
        for h in 0..expected {
            let key = (adj.fv[h], adj.to(h as u32));
            if directed.insert(key, h as u32).is_some() {
                return Err(SchemeError::NonManifoldEdge {
                    from: key.0,
                    to: key.1,
                    face: adj.face[h] as usize,
                });
            }
        }
        for h in 0..expected {
            let (a, b) = (adj.fv[h], adj.to(h as u32));
            if let Some(&t) = directed.get(&(b, a)) {
                adj.twin[h] = t;
            }
            if adj.edge[h] == NONE {
                let e = adj.edge_halfedge.len() as u32;
                adj.edge[h] = e;
                if adj.twin[h] != NONE {
                    adj.edge[adj.twin[h] as usize] = e;
                }
                adj.edge_halfedge.push(h as u32);
            }
            adj.num_out[a as usize] += 1;
            if adj.first_out[a as usize] == NONE {
                adj.first_out[a as usize] = h as u32;
            }
        }
        // Boundary half-edges start the fans; a vertex with two is non-manifold.
        let mut boundary_out = vec![NONE; nv];
        for h in 0..expected as u32 {
            if adj.twin[h as usize] == NONE {
                let (a, b) = (adj.fv[h as usize], adj.to(h));
                if !pinched
                    && (boundary_out[a as usize] != NONE || adj.boundary_in[b as usize] != NONE)
                {
                    let vertex = if boundary_out[a as usize] != NONE {
                        a
                    } else {
                        b
                    };
                    return Err(SchemeError::NonManifoldVertex { vertex });
                }
                boundary_out[a as usize] = h;
                adj.boundary_in[b as usize] = h;
            }
        }
        for v in 0..nv {
            if boundary_out[v] != NONE {
                adj.first_out[v] = boundary_out[v];
            }
            let Some(start) = Some(adj.first_out[v]).filter(|&h| h != NONE) else {
                continue;
            };
            // Walk the fan counter-clockwise; it must reach every outgoing half-edge.
            let mut count = 0u32;
            let mut h = start;
            loop {
                count += 1;
                let t = adj.twin[adj.prev(h) as usize];
                if t == NONE || t == start || count > adj.num_out[v] {
                    break;
                }
                h = t;
            }
            if count != adj.num_out[v] && !(pinched && adj.boundary_in[v] != NONE) {
                return Err(SchemeError::NonManifoldVertex { vertex: v as u32 });
            }
        }
        Ok(adj)
    }

    pub fn num_faces(&self) -> usize {
        self.offsets.len() - 1
    }

    pub fn num_edges(&self) -> usize {
        self.edge_halfedge.len()
    }

    pub fn num_vertices(&self) -> usize {
        self.first_out.len()
    }

    pub fn face_range(&self, f: usize) -> core::ops::Range<usize> {
        self.offsets[f]..self.offsets[f + 1]
    }

    pub fn next(&self, h: u32) -> u32 {
        let f = self.face[h as usize] as usize;
        if h as usize + 1 == self.offsets[f + 1] {
            self.offsets[f] as u32
        } else {
            h + 1
        }
    }

    pub fn prev(&self, h: u32) -> u32 {
        let f = self.face[h as usize] as usize;
        if h as usize == self.offsets[f] {
            (self.offsets[f + 1] - 1) as u32
        } else {
            h - 1
        }
    }

    /// The end vertex of half-edge `h`.
    pub fn to(&self, h: u32) -> u32 {
        self.fv[self.next(h) as usize]
    }

    pub fn is_boundary_vertex(&self, v: usize) -> bool {
        self.boundary_in[v] != NONE
    }

    /// The outgoing half-edges of `v` in counter-clockwise order (from the boundary one on
    /// the boundary), written into `out`.
    pub fn outgoing(&self, v: usize, out: &mut Vec<u32>) {
        out.clear();
        let start = self.first_out[v];
        if start == NONE {
            return;
        }
        let mut h = start;
        loop {
            out.push(h);
            let t = self.twin[self.prev(h) as usize];
            if t == NONE || t == start {
                break;
            }
            h = t;
        }
    }

    /// The two boundary neighbours of boundary vertex `v`: `(previous, next)` along the
    /// boundary, the start of the incoming and the end of the outgoing boundary half-edge.
    pub fn boundary_neighbors(&self, v: usize) -> (u32, u32) {
        (
            self.fv[self.boundary_in[v] as usize],
            self.to(self.first_out[v]),
        )
    }
}

/// `sum w_i * points[i]`.
pub(crate) fn combine<P: crate::Primvar>(points: &[P], terms: &[(u32, f64)]) -> P {
    let mut r = points[terms[0].0 as usize].clone();
    r.clear();
    for &(i, w) in terms {
        r.add_weighted(&points[i as usize], w);
    }
    r
}

impl Adjacency {
    /// [`check_size`], then the memory budget of a level of `vertices` vertices and
    /// `corners` face corners, estimated as [`Refiner`](crate::Refiner) estimates its levels
    /// (at most one edge per corner and one face per three corners).
    pub(crate) fn check_size(
        &self,
        level: usize,
        vertices: usize,
        corners: usize,
    ) -> Result<(), SchemeError> {
        check_size(level, vertices, corners)?;
        let estimated = crate::Level::estimate_bytes(vertices, corners, corners / 3, corners);
        if estimated > self.budget {
            return Err(SchemeError::MemoryBudget {
                level,
                estimated,
                budget: self.budget,
            });
        }
        Ok(())
    }
}

/// The bookkeeping bytes of `levels` levels of `per_level` bytes each, when they exceed
/// `budget` (so that a request for `usize::MAX` levels of a mesh that does not grow fails at
/// once instead of running until killed).
pub(crate) fn levels_over_budget(levels: usize, per_level: usize, budget: usize) -> Option<usize> {
    let bytes = levels.saturating_mul(per_level);
    (bytes > budget).then_some(bytes)
}

pub(crate) fn check_size(level: usize, vertices: usize, corners: usize) -> Result<(), SchemeError> {
    if vertices >= NONE as usize {
        return Err(SchemeError::TooLarge {
            level,
            what: "vertices",
        });
    }
    if corners >= NONE as usize {
        return Err(SchemeError::TooLarge {
            level,
            what: "corners",
        });
    }
    Ok(())
}

impl Adjacency {
    /// The used vertices that are not on the boundary.
    pub(crate) fn interior_vertices(&self) -> impl Iterator<Item = usize> + Clone + '_ {
        (0..self.num_vertices())
            .filter(|&v| self.first_out[v] != NONE && !self.is_boundary_vertex(v))
    }

    /// The sum of the valences of the interior vertices, or [`SubdivError::LowValence`] for
    /// the first interior vertex of valence below 3 (which `scheme` cannot take).
    pub(crate) fn interior_valence_sum(&self, scheme: &'static str) -> Result<usize, SchemeError> {
        let mut sum = 0;
        for v in self.interior_vertices() {
            let valence = self.num_out[v] as usize;
            if valence < 3 {
                return Err(SchemeError::LowValence {
                    scheme,
                    vertex: v as u32,
                    valence,
                });
            }
            sum += valence;
        }
        Ok(sum)
    }
}

/// The tags these schemes take: none, or creases and corners of sharpness 0 (smooth: the
/// same surface as no tag). NaN and negative sharpness and mismatched tag slices are the
/// errors [`Refiner`](crate::Refiner) gives them; positive sharpness and holes are
/// [`SubdivError::TagsNotSupported`].
fn check_tags(scheme: &'static str, d: &TopologyDescriptor<'_>) -> Result<(), SchemeError> {
    for (what, indices, values) in [
        ("creases", d.creases.len(), d.crease_sharpness),
        ("corners", d.corners.len(), d.corner_sharpness),
    ] {
        if indices != values.len() {
            return Err(SubdivError::TagLengthMismatch {
                what,
                indices,
                values: values.len(),
            });
        }
        let tag = if what == "creases" {
            "crease"
        } else {
            "corner"
        };
        for (i, &s) in values.iter().enumerate() {
            crate::level::check_sharpness(tag, i, s)?;
        }
    }
    let sharp = d
        .crease_sharpness
        .iter()
        .chain(d.corner_sharpness)
        .any(|&s| s > 0.0);
    if sharp || !d.holes.is_empty() {
        return Err(SchemeError::TagsNotSupported { scheme });
    }
    Ok(())
}

/// The base level as a [`PolyMesh`].
pub(crate) fn base<P: Clone>(d: &TopologyDescriptor<'_>, points: &[P]) -> PolyMesh<P> {
    PolyMesh {
        face_sizes: d.face_sizes.to_vec(),
        face_vertices: d.face_vertices.to_vec(),
        points: points.to_vec(),
    }
}

/// Every level of a scheme of its own split: the base, then `levels` results of
/// `step(adjacency, points, level)`, the adjacency of each level validated as
/// [`Adjacency::new`] validates it (`face_size`, `pinched`) before the step from it, each
/// step held to `budget` bytes of topology.
#[allow(clippy::too_many_arguments)]
pub(crate) fn refine_levels<P: crate::Primvar>(
    scheme: &'static str,
    face_size: Option<usize>,
    pinched: bool,
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
    mut step: impl FnMut(&Adjacency, &[P], usize) -> Result<PolyMesh<P>, SchemeError>,
) -> Result<Vec<PolyMesh<P>>, SchemeError> {
    let mut adj = Adjacency::new(scheme, base_mesh, points.len(), face_size, pinched)?;
    adj.budget = budget;
    let per_level = core::mem::size_of::<PolyMesh<P>>();
    if let Some(estimated) = levels_over_budget(levels, per_level, adj.budget) {
        return Err(SchemeError::MemoryBudget {
            level: levels,
            estimated,
            budget: adj.budget,
        });
    }
    let finite = |level: usize, points: &[P]| match points.iter().position(|p| !p.is_finite()) {
        Some(vertex) => Err(SchemeError::NonFinite { level, vertex }),
        None => Ok(()),
    };
    finite(0, points)?;
    let mut out = vec![base(base_mesh, points)];
    for level in 0..levels {
        let next = step(&adj, &out[level].points, level + 1)?;
        // Finite points stay finite unless a weighted sum overflows (coordinates near
        // f64::MAX).
        finite(level + 1, &next.points)?;
        if level + 1 < levels {
            adj = Adjacency::new(
                scheme,
                &next.descriptor(),
                next.points.len(),
                face_size,
                pinched,
            )?;
            adj.budget = budget;
        }
        out.push(next);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn too_large_names_the_level_and_what() {
        assert_eq!(
            check_size(3, NONE as usize, 0),
            Err(SchemeError::TooLarge {
                level: 3,
                what: "vertices"
            })
        );
        assert_eq!(
            check_size(2, 10, NONE as usize + 1),
            Err(SchemeError::TooLarge {
                level: 2,
                what: "corners"
            })
        );
        assert_eq!(check_size(1, 10, 10), Ok(()));
    }
}
