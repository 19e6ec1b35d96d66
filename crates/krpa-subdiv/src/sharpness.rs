//! Child sharpness and vertex rules (`Vtr::Refinement::subdivideEdgeSharpness`,
//! `subdivideVertexSharpness`): the same for every split, since they only use the
//! parent-to-child maps of [`Refinement`].

use crate::Refinement;
use crate::level::Level;
use crate::par::extend_indexed;
use krpa_scheme::{Crease, Rule, is_sharp};

/// The rules of the `cv` child vertices of `p`, from the parent alone
/// (`Vtr::Refinement::subdivideVertexSharpness` and the tags that follow): a face point is
/// smooth; an edge point has the parent edge's two halves as its only possibly sharp edges;
/// a vertex point has the halves at it of the parent vertex's edges and the decayed vertex
/// sharpness. `None` when `p` has a degenerate edge (both halves at one vertex), whose rules
/// come from the child's own relations.
#[inline(never)]
pub(crate) fn rules_from_parent(
    p: &Level,
    r: &Refinement,
    crease: &Crease,
    cv: usize,
) -> Option<Vec<Rule>> {
    if p.edge_verts.iter().any(|&[a, b]| a == b) {
        return None;
    }
    let (vb, fb, eb) = r.bases();
    let (vb, fb, eb) = (vb as usize, fb as usize, eb as usize);
    let (nv, ne) = (p.num_vertices(), p.num_edges());
    let nf = cv.checked_sub(nv + ne)?;
    // Each rule written once, in child order: the children of vertices, faces and edges
    // are three contiguous runs (face points stay smooth).
    let mut rules = Vec::with_capacity(cv);
    let mut runs = [(vb, nv, 0u8), (fb, nf, 1), (eb, ne, 2)];
    runs.sort_by_key(|r| r.0);
    for (start, len, kind) in runs {
        if len == 0 {
            continue;
        }
        if start != rules.len() {
            return None;
        }
        match kind {
            0 => extend_indexed(
                &mut rules,
                0..len,
                || (Vec::new(), Vec::new()),
                |(parent, child), v| vertex_rule(p, crease, v, parent, child),
            ),
            1 => rules.resize(start + len, Rule::Smooth),
            _ => extend_indexed(&mut rules, 0..len, Vec::new, |around, e| {
                let s = p.edge_sharpness[e];
                if s <= 0.0 {
                    return Rule::Smooth;
                }
                let sharp = p.edge_verts[e]
                    .iter()
                    .filter(|&&v| is_sharp(half_sharpness(p, crease, s, v as usize, around)))
                    .count();
                crease.vertex_rule(0.0, sharp)
            }),
        }
    }
    if rules.len() != cv {
        return None;
    }
    Some(rules)
}

/// The rule of the child of parent vertex `v` (`parent` and `child` are scratch).
#[inline]
fn vertex_rule(
    p: &Level,
    crease: &Crease,
    v: usize,
    parent: &mut Vec<f32>,
    child: &mut Vec<f32>,
) -> Rule {
    // Sharpness only decays: a smooth parent vertex (no sharp edge, not sharp itself) has a
    // smooth child.
    if p.vert_rules[v] == Rule::Smooth {
        return Rule::Smooth;
    }
    let edges = p.vertex_edges(v);
    let sharp = if crease.is_uniform() {
        edges
            .iter()
            .filter(|&&e| is_sharp(crease.subdivide_uniform(p.edge_sharpness[e as usize])))
            .count()
    } else {
        parent.clear();
        parent.extend(edges.iter().map(|&e| p.edge_sharpness[e as usize]));
        child.clear();
        child.resize(parent.len(), 0.0);
        crease.subdivide_edges_around_vertex(parent, child);
        child.iter().filter(|&&x| is_sharp(x)).count()
    };
    let vs = crease.subdivide_vertex(p.vert_sharpness[v]);
    crease.vertex_rule(vs, sharp)
}

/// The child sharpness of the half at vertex `v` of an edge of sharpness `s > 0`
/// (`around` is scratch for Chaikin's neighbourhood).
#[inline]
pub(crate) fn half_sharpness(
    p: &Level,
    crease: &Crease,
    s: f32,
    v: usize,
    around: &mut Vec<f32>,
) -> f32 {
    if crease.is_uniform() {
        crease.subdivide_uniform(s)
    } else {
        around.clear();
        around.extend(
            p.vertex_edges(v)
                .iter()
                .map(|&x| p.edge_sharpness[x as usize]),
        );
        crease.subdivide_edge_at_vertex(s, around)
    }
}

/// Child sharpness (`Vtr::Refinement::subdivideEdgeSharpness` / `subdivideVertexSharpness`)
/// and rules.
#[inline(never)]
pub(crate) fn subdivide_sharpness(
    p: &Level,
    c: &mut Level,
    r: &Refinement,
    crease: &Crease,
    rules: Option<Vec<Rule>>,
) {
    c.edge_sharpness = vec![0.0; c.num_edges()];
    let mut around = Vec::new();
    for (e, ev) in p.edge_verts.iter().enumerate() {
        let s = p.edge_sharpness[e];
        if s <= 0.0 {
            continue;
        }
        let halves = r.edge_child_edges(e);
        for k in 0..2 {
            c.edge_sharpness[halves[k]] = half_sharpness(p, crease, s, ev[k] as usize, &mut around);
        }
    }
    c.vert_sharpness = vec![0.0; c.num_vertices()];
    for v in 0..p.num_vertices() {
        c.vert_sharpness[r.vertex_child_vertex(v)] = crease.subdivide_vertex(p.vert_sharpness[v]);
    }
    match rules
        .filter(|x| x.len() == c.num_vertices())
        .or_else(|| rules_from_parent(p, r, crease, c.num_vertices()))
    {
        Some(rules) => c.vert_rules = rules,
        None => c.compute_rules(crease),
    }
}

/// A sharp edge of a level (positive sharpness), as [`Refiner::sharp_features`](crate::Refiner::sharp_features) lists it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SharpEdge {
    /// The edge's index in its level.
    pub edge: usize,
    /// Its vertices, in the order of [`Level::edge_vertices`].
    pub vertices: [u32; 2],
    /// Its sharpness ([`Level::edge_sharpness`]; `+inf` or from 10 up is infinitely sharp).
    pub sharpness: f32,
    /// Whether it is a boundary edge ([`Level::is_edge_boundary`]).
    pub boundary: bool,
}

/// A sharp vertex of a level (positive sharpness), as [`Refiner::sharp_features`](crate::Refiner::sharp_features) lists
/// it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SharpVertex {
    /// The vertex's index in its level.
    pub vertex: usize,
    /// Its sharpness ([`Level::vertex_sharpness`]).
    pub sharpness: f32,
    /// Whether it is a boundary vertex ([`Level::is_vertex_boundary`]).
    pub boundary: bool,
    /// How many faces it is in (`Level::vertex_faces(v).len()`).
    pub num_faces: usize,
}

/// The sharp edges and vertices of a level, each list in index order
/// ([`Refiner::sharp_features`](crate::Refiner::sharp_features)).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SharpFeatures {
    /// Every edge of positive sharpness, by increasing edge index.
    pub edges: Vec<SharpEdge>,
    /// Every vertex of positive sharpness, by increasing vertex index.
    pub vertices: Vec<SharpVertex>,
}

impl SharpFeatures {
    /// The sharp features of a level with all its relations.
    fn of_level(l: &Level) -> Self {
        let edges = (0..l.num_edges())
            .filter(|&e| l.edge_sharpness[e] > 0.0)
            .map(|e| SharpEdge {
                edge: e,
                vertices: l.edge_verts[e],
                sharpness: l.edge_sharpness[e],
                boundary: l.is_edge_boundary(e),
            })
            .collect();
        let vertices = (0..l.num_vertices())
            .filter(|&v| l.vert_sharpness[v] > 0.0)
            .map(|v| SharpVertex {
                vertex: v,
                sharpness: l.vert_sharpness[v],
                boundary: l.is_vertex_boundary(v),
                num_faces: l.vertex_faces(v).len(),
            })
            .collect();
        SharpFeatures { edges, vertices }
    }

    /// The sharp features of the child of `p` under `r` for the quad and triangle splits,
    /// from the parent alone: what [`subdivide_sharpness`] gives the child's edges (the two
    /// halves of each sharp parent edge, `[edge point, child of the end]` as both splits
    /// number them) and vertices (the children of the parent's vertices); a half keeps its
    /// parent edge's boundary flag and a vertex child its parent's faces count (one child
    /// face per parent face at the vertex).
    fn of_child(p: &Level, r: &Refinement, crease: &Crease) -> Self {
        let mut edges = Vec::new();
        let mut around = Vec::new();
        for (e, ev) in p.edge_verts.iter().enumerate() {
            let s = p.edge_sharpness[e];
            if s <= 0.0 {
                continue;
            }
            let halves = r.edge_child_edges(e);
            let m = r.edge_child_vertex(e) as u32;
            let boundary = p.is_edge_boundary(e);
            for k in 0..2 {
                let v = ev[k] as usize;
                let cs = half_sharpness(p, crease, s, v, &mut around);
                if cs > 0.0 {
                    edges.push(SharpEdge {
                        edge: halves[k],
                        vertices: [m, r.vertex_child_vertex(v) as u32],
                        sharpness: cs,
                        boundary,
                    });
                }
            }
        }
        edges.sort_unstable_by_key(|x| x.edge);
        let mut vertices: Vec<SharpVertex> = (0..p.num_vertices())
            .filter_map(|v| {
                let cs = crease.subdivide_vertex(p.vert_sharpness[v]);
                (cs > 0.0).then(|| SharpVertex {
                    vertex: r.vertex_child_vertex(v),
                    sharpness: cs,
                    boundary: p.is_vertex_boundary(v),
                    num_faces: p.vertex_faces(v).len(),
                })
            })
            .collect();
        vertices.sort_unstable_by_key(|x| x.vertex);
        SharpFeatures { edges, vertices }
    }
}

impl crate::Refiner {
    /// The sharp edges and vertices of level `i` (its creases and corners, with the
    /// boundary and non-manifold sharpening of the base level and the decay of every step),
    /// each list in index order: the same as reading [`Level::edge_sharpness`] and
    /// [`Level::vertex_sharpness`] of [`level(i)`](crate::Refiner::level), but for the
    /// newest level of the quad and triangle splits (Catmull-Clark, Loop, bilinear) computed
    /// from its parent (`Vtr::Refinement::subdivideEdgeSharpness` /
    /// `subdivideVertexSharpness`), without building that level's edges: what a writer of
    /// the last level's crease tags needs, in O(sharp features + parent edges) time. Panics
    /// if `i >= num_levels()`, as [`level`](crate::Refiner::level).
    ///
    /// ```
    /// use krpa_subdiv::*; use krpa_scheme::*;
    /// // Two quads side by side, their shared edge a crease of sharpness 2: after one
    /// // step its two halves have sharpness 1 (uniform decay).
    /// let d = TopologyDescriptor::new(6, &[4, 4], &[0, 1, 4, 3, 1, 2, 5, 4])
    ///     .with_creases(&[[1, 4]], &[2.0]);
    /// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
    /// r.refine_uniform(1).unwrap();
    /// let f = r.sharp_features(1);
    /// let inner: Vec<f32> = f.edges.iter().filter(|e| !e.boundary).map(|e| e.sharpness).collect();
    /// assert_eq!(inner, [1.0, 1.0]);
    /// let l = r.level(1);
    /// for e in &f.edges {
    ///     assert_eq!(l.edge_vertices(e.edge), e.vertices);
    ///     assert_eq!(l.edge_sharpness(e.edge), e.sharpness);
    /// }
    /// ```
    pub fn sharp_features(&self, i: usize) -> SharpFeatures {
        if i > 0 && i + 1 == self.num_levels() {
            let r = self.refinement(i - 1);
            if crate::split::indexed(r.split()).is_some() {
                return SharpFeatures::of_child(self.level(i - 1), r, &Crease::new(self.options()));
            }
        }
        SharpFeatures::of_level(self.level(i))
    }
}
