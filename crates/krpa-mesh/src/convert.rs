//! Conversion between [`ObjData`] polygon soups and [`SurfaceMesh`].

use crate::error::MeshError;
use crate::mesh::{BuildOptions, BuildReport, EdgeId, FaceId, SurfaceMesh, VertexId, build};
use crate::obj::ObjData;
use crate::ops::Triangulation;
use crate::tags::{EdgeCrease, SubdivTags};

/// Name of the half-edge attribute (`[f64; 2]`) holding per-corner texture coordinates.
pub const UV_ATTRIBUTE: &str = "uv";
/// Name of the half-edge attribute (`[f64; 3]`) holding per-corner normals.
pub const NORMAL_ATTRIBUTE: &str = "normal";

impl SurfaceMesh {
    /// Builds a mesh from OBJ data: positions and faces as in
    /// [`from_polygons`](Self::from_polygons); crease tags become edge sharpness, corner
    /// tags vertex sharpness, hole tags hole faces (a later tag on the same element wins);
    /// per-corner UVs and normals become the half-edge attributes [`UV_ATTRIBUTE`] and
    /// [`NORMAL_ATTRIBUTE`]; the mesh-wide options are kept in
    /// [`subdivision_options`](Self::subdivision_options). A tag on a vertex that was split
    /// (see [`BuildOptions`]) applies to the copies too.
    ///
    /// # Errors
    /// Those of [`from_polygons`](Self::from_polygons), and
    /// [`MeshError::TagOutOfRange`] (vertex or face index), [`MeshError::TagEdgeNotFound`]
    /// (crease on two vertices without an edge), [`MeshError::InvalidSharpness`].
    ///
    /// ```
    /// let d = krpa_mesh::obj::parse_obj(
    ///     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nt crease 2/1/0 0 1 3\n")?;
    /// let (m, _) = krpa_mesh::SurfaceMesh::from_obj(&d, Default::default())?;
    /// let e = m.find_edge(krpa_mesh::VertexId(0), krpa_mesh::VertexId(1)).unwrap();
    /// assert_eq!(m.edge_sharpness(e), 3.0);
    /// # Ok::<(), krpa_mesh::MeshError>(())
    /// ```
    pub fn from_obj(
        data: &ObjData,
        options: BuildOptions,
    ) -> Result<(SurfaceMesh, BuildReport), MeshError> {
        let (mut m, report, he_of_corner) = build(
            data.positions.clone(),
            &data.face_sizes,
            &data.face_vertices,
            options,
        )?;
        let nv = data.positions.len();
        // The copies of each split vertex, as CSR lists indexed by the original vertex.
        let mut copy_offs = vec![0u32; nv + 1];
        for (_, o) in &report.split_vertices {
            copy_offs[o.idx() + 1] += 1;
        }
        for i in 0..nv {
            copy_offs[i + 1] += copy_offs[i];
        }
        let mut fill = copy_offs.clone();
        let mut copy_list = vec![0u32; report.split_vertices.len()];
        for (n, o) in &report.split_vertices {
            copy_list[fill[o.idx()] as usize] = n.0;
            fill[o.idx()] += 1;
        }
        drop(fill);
        let copies = |v: u32| {
            let (a, b) = (copy_offs[v as usize], copy_offs[v as usize + 1]);
            std::iter::once(v).chain(copy_list[a as usize..b as usize].iter().copied())
        };
        // Edges by the original vertices of their ends, found in edge id order: a crease tag
        // names the first edge between any copies of its two vertices. A hash map keeps
        // the tags linear however high the valence.
        let original = |v: VertexId| -> u32 {
            if v.idx() < nv {
                v.0
            } else {
                report.split_vertices[v.idx() - nv].1.0
            }
        };
        let mut edge_of: std::collections::HashMap<(u32, u32), EdgeId> =
            std::collections::HashMap::new();
        if !data.tags.creases.is_empty() {
            edge_of.reserve(m.num_edges());
            for e in m.edges() {
                let (a, b) = m.edge_vertices(e);
                let (a, b) = (original(a), original(b));
                edge_of.entry((a.min(b), a.max(b))).or_insert(e);
            }
        }
        for c in &data.tags.creases {
            for v in [c.v0, c.v1] {
                if v as usize >= nv {
                    return Err(MeshError::TagOutOfRange {
                        what: "crease",
                        index: v,
                        count: nv,
                    });
                }
            }
            let e = edge_of
                .get(&(c.v0.min(c.v1), c.v0.max(c.v1)))
                .copied()
                .ok_or(MeshError::TagEdgeNotFound { v0: c.v0, v1: c.v1 })?;
            m.set_edge_sharpness(e, c.sharpness)?;
        }
        for &(v, s) in &data.tags.corners {
            if v as usize >= nv {
                return Err(MeshError::TagOutOfRange {
                    what: "corner",
                    index: v,
                    count: nv,
                });
            }
            for w in copies(v).collect::<Vec<_>>() {
                m.set_vertex_sharpness(VertexId(w), s)?;
            }
        }
        for &f in &data.tags.holes {
            if f as usize >= m.face_capacity() {
                return Err(MeshError::TagOutOfRange {
                    what: "hole",
                    index: f,
                    count: m.face_capacity(),
                });
            }
            m.set_hole(FaceId(f), true);
        }
        m.options = SubdivTags {
            creases: Vec::new(),
            corners: Vec::new(),
            holes: Vec::new(),
            ..data.tags.clone()
        };
        if let Some(ft) = &data.face_texcoords {
            m.hattr.add(UV_ATTRIBUTE, [0.0f64; 2])?;
            if let Some(col) = m.hattr.get_mut::<[f64; 2]>(UV_ATTRIBUTE) {
                for (c, &t) in ft.iter().enumerate() {
                    col[he_of_corner[c] as usize] = data.texcoords[t as usize];
                }
            }
        }
        if let Some(fnn) = &data.face_normals {
            m.hattr.add(NORMAL_ATTRIBUTE, [0.0f64; 3])?;
            if let Some(col) = m.hattr.get_mut::<[f64; 3]>(NORMAL_ATTRIBUTE) {
                for (c, &t) in fnn.iter().enumerate() {
                    col[he_of_corner[c] as usize] = data.normals[t as usize];
                }
            }
        }
        Ok((m, report))
    }

    /// The mesh as OBJ data: live vertices and faces renumbered densely in id order; edges
    /// with sharpness > 0 as crease tags, vertices with sharpness > 0 as corner tags, hole
    /// faces as a hole tag, the mesh-wide options as their tags; [`UV_ATTRIBUTE`] and
    /// [`NORMAL_ATTRIBUTE`], when present, as one `vt` / `vn` per face corner.
    ///
    /// ```
    /// let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nt corner 1/1/0 2 4\n";
    /// let d = krpa_mesh::obj::parse_obj(text)?;
    /// let (m, _) = krpa_mesh::SurfaceMesh::from_obj(&d, Default::default())?;
    /// assert!(m.to_obj().same_content(&d));
    /// # Ok::<(), krpa_mesh::MeshError>(())
    /// ```
    pub fn to_obj(&self) -> ObjData {
        let mut remap = vec![u32::MAX; self.vertex_capacity()];
        let mut d = ObjData::default();
        for v in self.vertices() {
            remap[v.idx()] = d.positions.len() as u32;
            d.positions.push(self.position(v));
        }
        let uv = self.hattr.get::<[f64; 2]>(UV_ATTRIBUTE);
        let nn = self.hattr.get::<[f64; 3]>(NORMAL_ATTRIBUTE);
        let mut ft = Vec::new();
        let mut fnn = Vec::new();
        let mut face_remap = vec![u32::MAX; self.face_capacity()];
        for f in self.faces() {
            face_remap[f.idx()] = d.face_sizes.len() as u32;
            let mut n = 0u32;
            for h in self.face_halfedges(f) {
                d.face_vertices.push(remap[self.from_vertex(h).idx()]);
                if let Some(uv) = uv {
                    ft.push(d.texcoords.len() as u32);
                    d.texcoords.push(uv[h.idx()]);
                }
                if let Some(nn) = nn {
                    fnn.push(d.normals.len() as u32);
                    d.normals.push(nn[h.idx()]);
                }
                n += 1;
            }
            d.face_sizes.push(n);
        }
        if uv.is_some() {
            d.face_texcoords = Some(ft);
        }
        if nn.is_some() {
            d.face_normals = Some(fnn);
        }
        d.tags = SubdivTags {
            creases: Vec::new(),
            corners: Vec::new(),
            holes: Vec::new(),
            ..self.options.clone()
        };
        for e in self.edges() {
            let s = self.edge_sharpness(e);
            if s > 0.0 {
                let (a, b) = self.edge_vertices(e);
                d.tags.creases.push(EdgeCrease {
                    v0: remap[a.idx()],
                    v1: remap[b.idx()],
                    sharpness: s,
                });
            }
        }
        for v in self.vertices() {
            let s = self.vertex_sharpness(v);
            if s > 0.0 {
                d.tags.corners.push((remap[v.idx()], s));
            }
        }
        for f in self.faces() {
            if self.is_hole(f) {
                d.tags.holes.push(face_remap[f.idx()]);
            }
        }
        d
    }
}

impl ObjData {
    /// The soup with every polygon cut into triangles by the half-edge mesh
    /// ([`SurfaceMesh::from_obj`], [`SurfaceMesh::triangulate`] by `method` on every face,
    /// [`SurfaceMesh::to_obj`]), each triangle keeping what its polygon had: its group,
    /// object, material and smoothing group ([`FaceAttributes::for_faces`]) and, at each
    /// corner, the texture-coordinate and normal indices of the polygon's corner at the same
    /// vertex (the `vt` and `vn` lists are kept as they are, so UV seams and shared normals
    /// stay shared). Tags on existing edges and vertices are kept; new diagonals are smooth.
    /// Triangles are listed in the mesh's face order: each polygon's first triangle where
    /// the polygon was, the others after every original face. O(C log n) for C corners and
    /// faces of at most n corners, beyond the triangulation itself.
    ///
    /// # Errors
    /// Those of [`SurfaceMesh::from_obj`] and [`SurfaceMesh::triangulate`];
    /// [`MeshError::InvalidElement`] (`what` = "texture coordinate" or "normal") for a
    /// corner index past its list.
    ///
    /// [`FaceAttributes::for_faces`]: crate::obj::FaceAttributes::for_faces
    ///
    /// ```
    /// use krpa_mesh::Triangulation;
    /// let d = krpa_mesh::obj::parse_obj(
    ///     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
    ///      usemtl red\nf 1/1 2/2 3/3 4/4\n",
    /// )?;
    /// let t = d.triangulate(Triangulation::Fan)?;
    /// assert_eq!(t.face_sizes, [3, 3]);
    /// assert_eq!(t.attributes.face_materials, [Some(0), Some(0)]);
    /// // Each corner keeps the `vt` of its vertex.
    /// let uv = t.face_texcoords.as_ref().unwrap();
    /// assert!(t.face_vertices.iter().zip(uv).all(|(&v, &i)| v == i));
    /// assert_eq!(t.texcoords, d.texcoords);
    /// # Ok::<(), krpa_mesh::MeshError>(())
    /// ```
    pub fn triangulate(&self, method: Triangulation) -> Result<ObjData, MeshError> {
        let (mut mesh, report) = SurfaceMesh::from_obj(self, BuildOptions::default())?;
        let nf = self.face_sizes.len();
        // The input face of every face id; faces are built in input order.
        let mut source = vec![u32::MAX; mesh.face_capacity()];
        for f in 0..nf {
            for t in mesh.triangulate(FaceId(f as u32), method)? {
                if let Some(s) = source.get_mut(t.idx()) {
                    *s = f as u32;
                } else {
                    source.resize(t.idx() + 1, u32::MAX);
                    source[t.idx()] = f as u32;
                }
            }
        }
        let mut out = mesh.to_obj();
        // `to_obj` lists live faces and vertices in id order.
        let sources: Vec<u32> = mesh
            .faces()
            .map(|f| source.get(f.idx()).copied().unwrap_or(u32::MAX))
            .collect();
        out.attributes = self.attributes.for_faces(&sources)?;
        if self.face_texcoords.is_none() && self.face_normals.is_none() {
            return Ok(out);
        }
        let nv = self.positions.len();
        let original: Vec<u32> = mesh
            .vertices()
            .map(|v| {
                if v.idx() < nv {
                    v.0
                } else {
                    report.split_vertices[v.idx() - nv].1.0
                }
            })
            .collect();
        // Each input face's corners sorted by vertex, to find the corner at a vertex.
        let mut first = Vec::with_capacity(nf + 1);
        let mut at = 0usize;
        for &n in &self.face_sizes {
            first.push(at);
            at += n as usize;
        }
        first.push(at);
        let mut by_vertex: Vec<(u32, u32)> = self
            .face_vertices
            .iter()
            .enumerate()
            .map(|(c, &v)| (v, c as u32))
            .collect();
        for f in 0..nf {
            by_vertex[first[f]..first[f + 1]].sort_unstable();
        }
        let mut corners = Vec::with_capacity(out.face_vertices.len());
        let mut at = 0usize;
        for (k, &n) in out.face_sizes.iter().enumerate() {
            let s = sources[k] as usize;
            let face = &by_vertex[first[s]..first[s + 1]];
            for &v in &out.face_vertices[at..at + n as usize] {
                let v = original[v as usize];
                let i = face.binary_search_by_key(&v, |&(w, _)| w).map_err(|_| {
                    MeshError::InvalidElement {
                        what: "triangle corner",
                        index: v,
                    }
                })?;
                corners.push(face[i].1 as usize);
            }
            at += n as usize;
        }
        let pick = |idx: &Option<Vec<u32>>, len: usize, what: &'static str| {
            idx.as_ref()
                .map(|idx| {
                    corners
                        .iter()
                        .map(|&c| {
                            let i = idx[c];
                            if (i as usize) < len {
                                Ok(i)
                            } else {
                                Err(MeshError::InvalidElement { what, index: i })
                            }
                        })
                        .collect::<Result<Vec<u32>, MeshError>>()
                })
                .transpose()
        };
        out.face_texcoords = pick(
            &self.face_texcoords,
            self.texcoords.len(),
            "texture coordinate",
        )?;
        out.texcoords = if out.face_texcoords.is_some() {
            self.texcoords.clone()
        } else {
            Vec::new()
        };
        out.face_normals = pick(&self.face_normals, self.normals.len(), "normal")?;
        out.normals = if out.face_normals.is_some() {
            self.normals.clone()
        } else {
            Vec::new()
        };
        Ok(out)
    }
}
