//! Limits through one refinement step: where a site of level `L` has no limit mask of its
//! own but its descendants one level down do, its limit is the limit of those descendants
//! pulled back through the step's weights.
//!
//! If `S` is the step's matrix (child values `= S` parent values) and `l` a limit mask at
//! level `L + 1` (a left eigenvector of eigenvalue 1 of the local subdivision matrix there),
//! then `l S` is the limit mask at level `L`: the limit surface does not change under
//! refinement, and the dominant left eigenvector of the two-step matrix `S' S` is `l S` when
//! `l` is that of `S S'`. Two uses:
//!
//! * sqrt(3) at odd levels (the next step trisects the boundary and the creases): an
//!   interior vertex one of whose faces has a boundary or crease edge gets no face point in
//!   that face, so its one-ring block is not closed; one level down, its child (the same
//!   index) is refined by the interior rules and has Kobbelt's mask on its new ring
//!   ([`Sqrt3::limit_mask`], [`Sqrt3::tangent_masks`]), pulled back through the trisecting
//!   step ([`crate::split::weights::sqrt3`]).
//! * the dual schemes (Doo-Sabin, mid-edge) at vertices: a vertex has no child vertex, but
//!   its children (its corner points, or its edge midpoints) form its vertex face one level
//!   down, whose limit point is the face's limit ([`DooSabin::face_limit_weights`],
//!   [`MidEdge::face_limit_weights`]: the centroid) with the first harmonic of its corners as
//!   tangents; pulled back through the step ([`crate::split::weights::doo_sabin`],
//!   [`crate::split::weights::mid_edge`]), this is the vertex's limit.

use crate::Level;
use crate::limit::{LimitTerms, NoRule};
use crate::split::weights::WeightTable;
use krpa_scheme::{DooSabin, Mask, MidEdge, SchemeKind, Sqrt3};

/// `out += w * row(child)` for each `(child, w)`, the rows of `table` expanded into the
/// parent vertices.
fn pull_back(table: &WeightTable, terms: &[(u32, f64)], out: &mut Vec<(u32, f64)>) {
    for &(c, w) in terms {
        table.for_each_term(c as usize, |p, x| out.push((p as u32, w * x)));
    }
}

/// The trisecting sqrt(3) step from an odd level: its weights and, per parent vertex, the
/// child triangles around its child (which has the parent's index).
pub(crate) struct Sqrt3Step {
    table: WeightTable,
    /// Child triangles (three indices each).
    faces: Vec<u32>,
    /// Per parent vertex `v`, the child triangles containing `v`:
    /// `tri[offsets[v]..offsets[v + 1]]`.
    offsets: Vec<u32>,
    tri: Vec<u32>,
}

impl Sqrt3Step {
    /// The step from `l` (an odd level of a sqrt(3) refiner), or `None` when the split
    /// refuses it (a face with two crease edges, which no refined level has).
    pub(crate) fn new(l: &Level) -> Option<Self> {
        let (count, faces, _) = crate::split::sqrt3::faces(l, true).ok()?;
        let table = crate::split::weights::sqrt3(l, true);
        if table.len() != count {
            return None;
        }
        let nv = l.num_vertices();
        let mut offsets = vec![0u32; nv + 1];
        for &x in &faces {
            if (x as usize) < nv {
                offsets[x as usize + 1] += 1;
            }
        }
        for v in 0..nv {
            offsets[v + 1] += offsets[v];
        }
        let mut next = offsets.clone();
        let mut tri = vec![0u32; offsets[nv] as usize];
        for (t, corners) in faces.chunks_exact(3).enumerate() {
            for &x in corners {
                if (x as usize) < nv {
                    tri[next[x as usize] as usize] = t as u32;
                    next[x as usize] += 1;
                }
            }
        }
        Some(Self {
            table,
            faces,
            offsets,
            tri,
        })
    }

    /// The ring of `v`'s child, counter-clockwise (each child triangle `(v, x, y)` makes
    /// `y` follow `x`), or `None` when it is not one closed fan.
    fn child_ring(&self, v: usize, ring: &mut Vec<u32>) -> Option<()> {
        let (a, b) = (self.offsets[v] as usize, self.offsets[v + 1] as usize);
        let mut succ: Vec<(u32, u32)> = self.tri[a..b]
            .iter()
            .map(|&t| {
                let c = &self.faces[3 * t as usize..3 * t as usize + 3];
                let k = c.iter().position(|&x| x as usize == v).unwrap_or(0);
                (c[(k + 1) % 3], c[(k + 2) % 3])
            })
            .collect();
        succ.sort_unstable();
        ring.clear();
        let start = succ.first()?.0;
        let mut x = start;
        for _ in 0..succ.len() {
            ring.push(x);
            let i = succ.binary_search_by_key(&x, |&(p, _)| p).ok()?;
            x = succ[i].1;
            if x == start {
                break;
            }
        }
        (x == start && ring.len() == succ.len()).then_some(())
    }

    /// The limit terms of interior vertex `v` of the odd level: Kobbelt's masks of its child
    /// pulled back through the step.
    pub(crate) fn terms(
        &self,
        v: usize,
        tangents: bool,
        ring: &mut Vec<u32>,
        masks: &mut [Mask; 3],
        child: &mut Vec<(u32, f64)>,
        out: &mut LimitTerms,
    ) -> Result<(), NoRule> {
        self.child_ring(v, ring).ok_or(NoRule {
            what: "position",
            reason: "the child of this sqrt(3) vertex has no closed ring",
        })?;
        let n = ring.len();
        let [pm, t1, t2] = masks;
        Sqrt3::limit_mask(n, pm);
        Sqrt3::tangent_masks(n, t1, t2);
        let which: &[&Mask] = if tangents { &[pm, t1, t2] } else { &[pm] };
        for (k, m) in which.iter().enumerate() {
            child.clear();
            child.extend(ring.iter().copied().zip(m.edge.iter().copied()));
            child.push((v as u32, m.vertex.first().copied().unwrap_or(0.0)));
            let dst = match k {
                0 => &mut out.pos,
                1 => &mut out.tan1,
                _ => &mut out.tan2,
            };
            pull_back(&self.table, child, dst);
        }
        Ok(())
    }
}

/// Buffers of [`DualStep::terms`], reused from vertex to vertex.
#[derive(Default)]
pub(crate) struct DualScratch {
    weights: [Vec<f64>; 3],
    children: Vec<u32>,
    child: Vec<(u32, f64)>,
}

/// A dual step (Doo-Sabin or mid-edge) from a level: its weights and the child vertex of
/// each parent corner (Doo-Sabin) or edge (mid-edge).
pub(crate) struct DualStep {
    scheme: SchemeKind,
    table: WeightTable,
    /// Per parent corner (Doo-Sabin) or edge (mid-edge) its child vertex (`u32::MAX`: none
    /// of its own, beside a crease).
    child: Vec<u32>,
    /// Whether the level has tags the dual rules read (`split::dual::has_tags`).
    tagged: bool,
}

impl DualStep {
    /// The step from `l` under `scheme` (Doo-Sabin or mid-edge).
    pub(crate) fn new(l: &Level, scheme: SchemeKind) -> Self {
        use crate::split::dual::{Plan, Point, has_tags};
        let doo = scheme == SchemeKind::DooSabin;
        let table = if doo {
            crate::split::weights::doo_sabin(l)
        } else {
            crate::split::weights::mid_edge(l, krpa_scheme::MidEdgeWeights::Basic)
        };
        let n = if doo {
            l.num_face_vertices()
        } else {
            l.num_edges()
        };
        let tagged = has_tags(l);
        let child = if tagged {
            // The creased numbering: invert the plan's smooth points.
            let mut child = vec![u32::MAX; n];
            for (i, x) in Plan::new(l, scheme).points.iter().enumerate() {
                match *x {
                    Point::Corner { face, local } if doo => {
                        child[l.face_offsets[face as usize] as usize + local as usize] = i as u32;
                    }
                    Point::Middle(e) if !doo => child[e as usize] = i as u32,
                    _ => {}
                }
            }
            child
        } else {
            (0..n as u32).collect()
        };
        Self {
            scheme,
            table,
            child,
            tagged,
        }
    }

    /// The limit terms of vertex `v`: the limit of its vertex face one level down, pulled
    /// back. Defined at interior vertices all of whose faces keep the smooth face rule
    /// (`split::dual::face_is_smooth`).
    pub(crate) fn terms(
        &self,
        l: &Level,
        v: usize,
        tangents: bool,
        scratch: &mut DualScratch,
        out: &mut LimitTerms,
    ) -> Result<(), NoRule> {
        use crate::split::dual::{face_is_smooth, is_interior};
        if l.is_vertex_non_manifold(v) {
            return Err(NoRule {
                what: "position",
                reason: "a non-manifold vertex has no limit rule in this scheme",
            });
        }
        if !is_interior(l, v) {
            return Err(NoRule {
                what: "position",
                reason: "a dual-scheme vertex on the boundary makes no face one level down",
            });
        }
        let doo = self.scheme == SchemeKind::DooSabin;
        if self.tagged
            && !l
                .vertex_faces(v)
                .iter()
                .all(|&f| face_is_smooth(l, self.scheme, f as usize))
        {
            return Err(NoRule {
                what: "position",
                reason: "a dual-scheme vertex beside a crease, semi-sharp edge or sharp vertex",
            });
        }
        let DualScratch {
            weights,
            children,
            child,
        } = scratch;
        children.clear();
        if doo {
            for (&f, &j) in l.vertex_faces(v).iter().zip(l.vertex_face_corners(v)) {
                children.push(self.child[l.face_offsets[f as usize] as usize + j as usize]);
            }
        } else {
            children.extend(l.vertex_edges(v).iter().map(|&e| self.child[e as usize]));
        }
        if children.contains(&u32::MAX) {
            return Err(NoRule {
                what: "position",
                reason: "a dual-scheme vertex beside a crease, semi-sharp edge or sharp vertex",
            });
        }
        let k = children.len();
        let [w, c, s] = weights;
        if doo {
            DooSabin::face_limit_weights(k, w);
            DooSabin::face_tangent_weights(k, c, s);
        } else {
            MidEdge::face_limit_weights(k, w);
            MidEdge::face_tangent_weights(k, c, s);
        }
        let which: &[&Vec<f64>] = if tangents { &[w, c, s] } else { &[w] };
        for (i, m) in which.iter().enumerate() {
            child.clear();
            child.extend(children.iter().copied().zip(m.iter().copied()));
            let dst = match i {
                0 => &mut out.pos,
                1 => &mut out.tan1,
                _ => &mut out.tan2,
            };
            pull_back(&self.table, child, dst);
        }
        Ok(())
    }
}
