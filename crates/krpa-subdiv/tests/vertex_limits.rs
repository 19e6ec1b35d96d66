//! Vertex limits that come from one step down (`src/limit_step.rs`): sqrt(3) at odd levels
//! next to a boundary or crease (Kobbelt's mask of the child, pulled back through the
//! trisecting step), and the dual schemes at vertices (the limit point of the face a
//! vertex's children make one level down, pulled back through the step).
//!
//! * By proptest (256 cases each): the pulled-back limits are invariant under one more step
//!   (sqrt(3): the limit of the vertex's child; dual: the face limit of its vertex face),
//!   to 1e-10 of the bounding box, with parallel tangent planes, and every interior vertex
//!   of an untagged mesh has one.
//! * On fixed meshes: the refined points converge to the limits (levels 6 to 8, at the rate
//!   of the subdominant eigenvalue), and the limit tangents are orthogonal to the normal the
//!   refined net converges to.

use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{Level, PrimvarRefiner, Refiner, TopologyDescriptor};
use krpa_testkit::{MeshSoup, shapes, strategies};
use proptest::prelude::*;
use std::collections::HashMap;

type P = [f64; 3];

fn refiner(scheme: SchemeKind, soup: &MeshSoup, levels: usize) -> Option<Refiner> {
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let mut r = Refiner::new(scheme, Options::default(), &d).ok()?;
    r.refine_uniform(levels).ok()?;
    Some(r)
}

fn diagonal(points: &[P]) -> f64 {
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (0..3)
        .map(|k| (hi[k] - lo[k]).powi(2))
        .sum::<f64>()
        .sqrt()
        .max(1e-300)
}

fn sub(a: &P, b: &P) -> P {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: &P, b: &P) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: &P) -> f64 {
    dot(a, a).sqrt()
}
fn cross(a: &P, b: &P) -> P {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: P) -> Option<P> {
    let n = norm(&a);
    (n > 1e-300).then(|| a.map(|x| x / n))
}

/// Vertex limits (positions; tangents where defined) of `level`.
#[allow(clippy::type_complexity)]
fn vertex_limits(r: &Refiner, level: usize, values: &[P]) -> (Vec<Option<P>>, Vec<Option<(P, P)>>) {
    let pr = PrimvarRefiner::new(r);
    let n = values.len();
    let mut pos = vec![[0.0; 3]; n];
    let ok = pr
        .limit_where_defined(level, values, &mut pos, None)
        .unwrap();
    let (mut a, mut b, mut p2) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
    let ok_t = pr
        .limit_where_defined(level, values, &mut p2, Some((&mut a, &mut b)))
        .unwrap();
    (
        (0..n).map(|i| ok[i].then_some(pos[i])).collect(),
        (0..n).map(|i| ok_t[i].then_some((a[i], b[i]))).collect(),
    )
}

/// Whether two tangent pairs span the same plane (when both are non-degenerate).
fn same_plane(a: &(P, P), b: &(P, P)) -> Result<(), String> {
    let (Some(na), Some(nb)) = (unit(cross(&a.0, &a.1)), unit(cross(&b.0, &b.1))) else {
        return Err("degenerate tangents".into());
    };
    let s = norm(&cross(&na, &nb));
    if s > 1e-8 {
        return Err(format!("tangent planes differ by {s:e}"));
    }
    Ok(())
}

fn interior(l: &Level, v: usize) -> bool {
    !l.vertex_faces(v).is_empty() && !l.is_vertex_boundary(v) && !l.is_vertex_non_manifold(v)
}

/// sqrt(3) on open meshes: every interior vertex of every level has a limit and tangents,
/// invariant under one more step. Returns the number of vertices checked at odd levels next
/// to the boundary (the ones that come from the pull-back).
fn sqrt3_law(soup: &MeshSoup, levels: usize) -> Result<usize, String> {
    let Some(r) = refiner(SchemeKind::Sqrt3, soup, levels) else {
        return Ok(0);
    };
    let all = PrimvarRefiner::new(&r)
        .interpolate_all(&soup.positions)
        .unwrap();
    let tol = 1e-10 * diagonal(&soup.positions);
    let mut pulled = 0;
    for l in 0..levels {
        let lev = r.level(l);
        let (p0, t0) = vertex_limits(&r, l, &all[l]);
        let (p1, t1) = vertex_limits(&r, l + 1, &all[l + 1]);
        for v in 0..lev.num_vertices() {
            if !interior(lev, v) {
                continue;
            }
            let (Some(a), Some(ta)) = (&p0[v], &t0[v]) else {
                return Err(format!("level {l} vertex {v}: interior, but no limit"));
            };
            let c = r.refinement(l).vertex_child_vertex(v);
            let (Some(b), Some(tb)) = (&p1[c], &t1[c]) else {
                return Err(format!("level {l} vertex {v}: no limit at its child"));
            };
            let d = norm(&sub(a, b));
            if d > tol {
                return Err(format!(
                    "level {l} vertex {v}: limit {a:?} vs child {b:?} ({d:e})"
                ));
            }
            same_plane(ta, tb).map_err(|e| format!("level {l} vertex {v}: {e}"))?;
            let near = lev.vertex_faces(v).iter().any(|&f| {
                lev.face_edges(f as usize)
                    .iter()
                    .any(|&e| lev.edge_faces(e as usize).len() == 1)
            });
            if l % 2 == 1 && near {
                pulled += 1;
            }
        }
    }
    Ok(pulled)
}

/// The children of vertex `v` of `lev` in an untagged dual step (Doo-Sabin: its corners'
/// indices; mid-edge: its edges' indices), counter-clockwise.
fn dual_children(scheme: SchemeKind, lev: &Level, v: usize) -> Vec<u32> {
    if scheme == SchemeKind::DooSabin {
        let start = |f: usize| (0..f).map(|g| lev.face_vertices(g).len()).sum::<usize>();
        lev.vertex_faces(v)
            .iter()
            .zip(lev.vertex_face_corners(v))
            .map(|(&f, &j)| (start(f as usize) + j as usize) as u32)
            .collect()
    } else {
        lev.vertex_edges(v).to_vec()
    }
}

/// The face of `lev` with exactly the vertices `vs`, if one.
fn face_index(lev: &Level) -> HashMap<Vec<u32>, usize> {
    (0..lev.num_faces())
        .map(|f| {
            let mut k = lev.face_vertices(f).to_vec();
            k.sort_unstable();
            (k, f)
        })
        .collect()
}

/// The dual schemes: the vertex limit of every interior vertex equals the face limit of
/// its vertex face one level down, tangent planes included. Returns the vertices checked.
fn dual_law(scheme: SchemeKind, soup: &MeshSoup, levels: usize) -> Result<usize, String> {
    let Some(r) = refiner(scheme, soup, levels) else {
        return Ok(0);
    };
    let pr = PrimvarRefiner::new(&r);
    let all = pr.interpolate_all(&soup.positions).unwrap();
    let tol = 1e-10 * diagonal(&soup.positions);
    let mut checked = 0;
    for l in 0..levels {
        let lev = r.level(l);
        let (p0, t0) = vertex_limits(&r, l, &all[l]);
        let below = r.level(l + 1);
        let nf = below.num_faces();
        let (mut fp, mut fa, mut fb) = (vec![[0.0; 3]; nf], vec![[0.0; 3]; nf], vec![[0.0; 3]; nf]);
        pr.face_limit(l + 1, &all[l + 1], &mut fp, Some((&mut fa, &mut fb)))
            .map_err(|e| e.to_string())?;
        let faces = face_index(below);
        for v in 0..lev.num_vertices() {
            let inner = !lev.vertex_faces(v).is_empty()
                && !lev.is_vertex_non_manifold(v)
                && lev
                    .vertex_edges(v)
                    .iter()
                    .all(|&e| lev.edge_faces(e as usize).len() == 2);
            if !inner {
                if p0[v].is_some() && !lev.vertex_edges(v).is_empty() {
                    return Err(format!("level {l} vertex {v}: a limit on the boundary"));
                }
                continue;
            }
            let (Some(a), Some(ta)) = (&p0[v], &t0[v]) else {
                return Err(format!("level {l} vertex {v}: interior, but no limit"));
            };
            let mut key = dual_children(scheme, lev, v);
            key.sort_unstable();
            let f = *faces
                .get(&key)
                .ok_or(format!("level {l} vertex {v}: no vertex face below"))?;
            let d = norm(&sub(a, &fp[f]));
            if d > tol {
                return Err(format!(
                    "level {l} vertex {v}: {a:?} vs face {f} {:?} ({d:e})",
                    fp[f]
                ));
            }
            same_plane(ta, &(fa[f], fb[f])).map_err(|e| format!("level {l} vertex {v}: {e}"))?;
            checked += 1;
        }
    }
    Ok(checked)
}

fn any_shape() -> BoxedStrategy<MeshSoup> {
    prop_oneof![
        strategies::closed_tri_shape(),
        strategies::open_tri_shape(),
        strategies::closed_quad_shape(),
        strategies::open_quad_shape(),
        strategies::closed_shape(),
    ]
    .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn sqrt3_open_limits_invariant_under_refinement(
        s in prop_oneof![strategies::open_tri_shape(), strategies::closed_tri_shape()],
        levels in 1usize..=3,
    ) {
        let r = sqrt3_law(&s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
    }

    #[test]
    fn doo_sabin_vertex_limits_are_their_vertex_faces(s in any_shape(), levels in 1usize..=2) {
        let r = dual_law(SchemeKind::DooSabin, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
    }

    #[test]
    fn mid_edge_vertex_limits_are_their_vertex_faces(s in any_shape(), levels in 1usize..=2) {
        let r = dual_law(SchemeKind::MidEdge, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
    }
}

/// The laws above are not vacuous on fixed meshes.
#[test]
fn the_laws_check_something() {
    let pulled = sqrt3_law(&shapes::tri_grid(3, 3), 3).unwrap();
    assert!(pulled >= 6, "{pulled}");
    for scheme in [SchemeKind::DooSabin, SchemeKind::MidEdge] {
        let fan = dual_law(scheme, &shapes::fan(5, true), 2).unwrap();
        assert!(fan >= 1, "{scheme:?}: {fan}");
        assert!(
            dual_law(scheme, &shapes::cube(), 2).unwrap() >= 8 + 12,
            "{scheme:?}"
        );
    }
}

/// A deterministic bump, so that the surfaces are not planar.
fn bumped(mut s: MeshSoup) -> MeshSoup {
    for (i, p) in s.positions.iter_mut().enumerate() {
        p[2] += 0.3 * ((i * 7 % 11) as f64 / 11.0 - 0.5) + 0.2 * p[0] * p[1];
    }
    s
}

/// Newell's normal of a closed polygon.
fn newell(poly: &[P]) -> P {
    let mut n = [0.0; 3];
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    n
}

/// `|t . n| / |t|` for both tangents.
fn off_plane(t: &(P, P), n: &P) -> f64 {
    let n = unit(*n).unwrap();
    (dot(&t.0, &n) / norm(&t.0))
        .abs()
        .max((dot(&t.1, &n) / norm(&t.1)).abs())
}

/// sqrt(3) at an odd level next to the boundary (level 1 of a triangle grid, a vertex
/// whose face has a boundary edge): the vertex's own descendants at levels 6, 7, 8 (it
/// keeps its index) approach the pulled-back limit at the rate of the vertex block's second
/// eigenvalue, `(2 cos(pi / 6) / 3)^2 = 1/3` per step at valence 6 (Kobbelt 2000); the ring
/// around it at level 8 has a normal orthogonal to the limit tangents.
#[test]
fn sqrt3_refined_points_converge_to_the_pulled_back_limit() {
    let soup = bumped(shapes::tri_grid(3, 3));
    let r = refiner(SchemeKind::Sqrt3, &soup, 8).unwrap();
    let all = PrimvarRefiner::new(&r)
        .interpolate_all(&soup.positions)
        .unwrap();
    let scale = diagonal(&soup.positions);
    let lev = r.level(1);
    let (p, t) = vertex_limits(&r, 1, &all[1]);
    let mut tested = 0;
    for v in 0..lev.num_vertices() {
        let near = interior(lev, v)
            && lev.vertex_faces(v).iter().any(|&f| {
                lev.face_edges(f as usize)
                    .iter()
                    .any(|&e| lev.edge_faces(e as usize).len() == 1)
            });
        if !near {
            continue;
        }
        let (lim, tan) = (p[v].unwrap(), t[v].unwrap());
        let e: Vec<f64> = (6..=8)
            .map(|l| norm(&sub(&all[l][v], &lim)) / scale)
            .collect();
        assert!(e[2] < 1e-3, "vertex {v}: {e:?}");
        assert!(e[2] < 0.5 * e[1] && e[1] < 0.5 * e[0], "vertex {v}: {e:?}");
        // The ring at level 8, in the order of the vertex's edges (counter-clockwise).
        let l8 = r.level(8);
        let ring: Vec<P> = l8
            .vertex_edges(v)
            .iter()
            .map(|&e| {
                let [a, b] = l8.edge_vertices(e as usize);
                all[8][if a as usize == v { b } else { a } as usize]
            })
            .collect();
        let off = off_plane(&tan, &newell(&ring));
        assert!(
            off < 2e-2,
            "vertex {v}: tangents {off} off the converged plane"
        );
        tested += 1;
    }
    assert!(tested >= 6, "{tested}");
}

/// The dual schemes at the centre of a quad fan of valence 5: the vertex face one level
/// down (found by its corners, the centre's children) is nested into itself level after
/// level (a face's child face keeps its index); its corners at levels 6, 7, 8 approach the
/// centre's vertex limit at the rate of the face block's subdominant eigenvalue (Doo-Sabin:
/// 1/2, Doo and Sabin 1978; mid-edge: `cos(pi / 5)`, Peters and Reif 1997), and the face's
/// normal at level 8 is orthogonal to the limit tangents.
#[test]
fn dual_refined_faces_converge_to_the_vertex_limit() {
    for (scheme, rate, levels) in [
        (SchemeKind::DooSabin, 0.5, 7),
        (SchemeKind::MidEdge, (std::f64::consts::PI / 5.0).cos(), 8),
    ] {
        let soup = bumped(shapes::fan(5, true));
        let r = refiner(scheme, &soup, levels).unwrap();
        let all = PrimvarRefiner::new(&r)
            .interpolate_all(&soup.positions)
            .unwrap();
        let scale = diagonal(&soup.positions);
        let (p, t) = vertex_limits(&r, 0, &all[0]);
        let (lim, tan) = (p[0].unwrap(), t[0].unwrap());
        let mut key = dual_children(scheme, r.level(0), 0);
        key.sort_unstable();
        let f = face_index(r.level(1))[&key];
        let e: Vec<f64> = (levels - 2..=levels)
            .map(|l| {
                r.level(l)
                    .face_vertices(f)
                    .iter()
                    .map(|&x| norm(&sub(&all[l][x as usize], &lim)) / scale)
                    .fold(0.0, f64::max)
            })
            .collect();
        // Each step shrinks the distance by the rate (up to the next mode's share).
        for w in e.windows(2) {
            let ratio = w[1] / w[0];
            assert!(
                (ratio - rate).abs() < 0.02,
                "{scheme:?}: {e:?}, ratio {ratio} vs {rate}"
            );
        }
        let corners: Vec<P> = r
            .level(levels)
            .face_vertices(f)
            .iter()
            .map(|&x| all[levels][x as usize])
            .collect();
        let off = off_plane(&tan, &newell(&corners));
        assert!(
            off < 1e-2,
            "{scheme:?}: tangents {off} off the converged plane"
        );
    }
}
