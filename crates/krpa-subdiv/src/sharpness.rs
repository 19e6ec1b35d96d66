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
