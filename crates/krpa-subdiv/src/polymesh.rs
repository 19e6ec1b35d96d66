//! The output of the public functions of the schemes beyond OpenSubdiv's (sqrt(3),
//! Doo-Sabin, butterfly, mid-edge, Kobbelt, interpolating sqrt(3)), and the one helper
//! that runs them on the engine ([`Refiner`] and [`PrimvarRefiner`]).

use krpa_scheme::{Options, SchemeKind};

use crate::{Primvar, PrimvarRefiner, Refiner, SubdivError, TopologyDescriptor};

/// One level of a mesh refined by one of the functions [`sqrt3`](crate::sqrt3),
/// [`doo_sabin`](crate::doo_sabin), [`butterfly`](crate::butterfly),
/// [`mid_edge`](crate::mid_edge), [`kobbelt`](crate::kobbelt) and
/// [`interpolating_sqrt3`](crate::interpolating_sqrt3): faces as flat slices (as in
/// [`TopologyDescriptor`]) and one point per vertex, the faces and vertex numbering of
/// [`Refiner::faces`] at that level.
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

/// The errors of the functions of the schemes beyond OpenSubdiv's (sqrt(3), Doo-Sabin,
/// butterfly, mid-edge, Kobbelt, interpolating sqrt(3)), folded into [`SubdivError`]: one
/// error type for every scheme. The name stays for existing code; use [`SubdivError`].
///
/// ```
/// use krpa_subdiv::{SchemeError, SubdivError, TopologyDescriptor, sqrt3};
/// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
/// let e: SubdivError = sqrt3(&d, &[0.0; 4], 1).unwrap_err();
/// assert_eq!(e, SchemeError::NotTriangle { scheme: "sqrt3", face: 0, size: 4 });
/// ```
#[deprecated(
    since = "0.2.0",
    note = "use SubdivError: every scheme has the one error type"
)]
pub type SchemeError = SubdivError;

/// Every level of `scheme` on `base_mesh` with `points`, the base first, as
/// [`PolyMesh`]es: [`Refiner::new`] with the default [`Options`], a memory budget of
/// `budget` bytes ([`Refiner::set_memory_budget`]), [`Refiner::refine_uniform`] and
/// [`PrimvarRefiner::interpolate_all`](crate::PrimvarRefiner::interpolate_all); each level's faces are [`Refiner::faces`].
pub(crate) fn refine_levels<P: Primvar>(
    scheme: SchemeKind,
    base_mesh: &TopologyDescriptor<'_>,
    points: &[P],
    levels: usize,
    budget: usize,
) -> Result<Vec<PolyMesh<P>>, SubdivError> {
    let mut r = Refiner::new(scheme, Options::default(), base_mesh)?;
    if points.len() != base_mesh.num_vertices {
        return Err(SubdivError::PointCount {
            num_vertices: base_mesh.num_vertices,
            points: points.len(),
        });
    }
    // Before any refinement: a bad point fails at once.
    crate::primvar::check_finite(0, points)?;
    r.set_memory_budget(budget);
    r.refine_uniform(levels)?;
    let all = PrimvarRefiner::new(&r).interpolate_all(points)?;
    Ok(all
        .into_iter()
        .enumerate()
        .map(|(l, points)| {
            let faces = r.faces(l);
            if !(0..faces.len()).any(|f| faces.is_hole(f)) {
                return PolyMesh {
                    face_sizes: faces.iter().map(|f| f.len() as u32).collect(),
                    face_vertices: faces.vertices().to_vec(),
                    points,
                };
            }
            // Hole faces are refined but not emitted (OpenSubdiv's holes).
            let kept = || (0..faces.len()).filter(|&f| !faces.is_hole(f));
            PolyMesh {
                face_sizes: kept().map(|f| faces.face(f).len() as u32).collect(),
                face_vertices: kept().flat_map(|f| faces.face(f).iter().copied()).collect(),
                points,
            }
        })
        .collect())
}
