//! The index-buffer output of sampling and polygonization.

use krpa_core::{Cross, Euclidean, Linear};

/// A triangle mesh as flat buffers: one position and one unit normal per vertex, and
/// triangles as index triples, wound counter-clockwise seen from the side the normals point
/// to (so `(p1 - p0) x (p2 - p0)` points along the vertex normals).
///
/// ```
/// use krpa_implicit::TriangleMesh;
/// let m = TriangleMesh {
///     positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
///     normals: vec![[0.0, 0.0, 1.0]; 3],
///     triangles: vec![[0, 1, 2]],
/// };
/// assert_eq!(m.area_vector(0), Some([0.0, 0.0, 0.5]));
/// assert_eq!(m.area_vector(1), None);
/// assert_eq!(m.indices(), vec![0, 1, 2]);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TriangleMesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Unit vertex normals, parallel to `positions`.
    pub normals: Vec<[f64; 3]>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleMesh {
    /// The triangle indices flattened, three per triangle (for `glDrawElements`-style
    /// consumers and for `krpa_mesh::SurfaceMesh::from_polygons` with face sizes all 3).
    pub fn indices(&self) -> Vec<u32> {
        self.triangles.iter().flatten().copied().collect()
    }

    /// Half the cross product `(p1 - p0) x (p2 - p0)` of triangle `t`: its area times its
    /// unit normal.
    ///
    /// `None` when `t` or one of its vertex indices is out of range (the fields are public,
    /// so a caller may have edited them).
    pub fn area_vector(&self, t: usize) -> Option<[f64; 3]> {
        let tri = self.triangles.get(t)?;
        let a = *self.positions.get(tri[0] as usize)?;
        let b = *self.positions.get(tri[1] as usize)?;
        let c = *self.positions.get(tri[2] as usize)?;
        Some(b.sub(a).cross(c.sub(a)).scale(0.5))
    }

    /// The smallest triangle area (`None` for no triangles, or when a triangle has an index
    /// out of range).
    ///
    /// ```
    /// use krpa_implicit::TriangleMesh;
    /// assert_eq!(TriangleMesh::default().min_area(), None);
    /// ```
    pub fn min_area(&self) -> Option<f64> {
        (0..self.triangles.len())
            .map(|t| self.area_vector(t).map(|a| a.norm()))
            .try_fold(f64::INFINITY, |acc, a| a.map(|a| acc.min(a)))
            .filter(|_| !self.triangles.is_empty())
    }
}
