//! Exact evaluation of the Loop limit surface (`LimitSurface` with `SchemeKind::Loop`)
//! against OpenSubdiv: at the dyadic barycentric parameters `(face, i / 2^L, j / 2^L)`,
//! `i + j <= 2^L`, the surface equals the limit position of the corresponding vertex of
//! uniform level `L` (`Far::PrimvarRefiner::Limit` through ffi-ref), taken past the level
//! where every semi-sharp sharpness has decayed; on regular faces it equals `Bfr::Surface`
//! with its derivatives (Bfr's triangle parameterisation: corner 0 at `(0, 0)`, corner 1
//! at `(1, 0)`, corner 2 at `(0, 1)`).

mod common;

use ffi_ref::{Boundary, MeshSoup, OsdOptions, Scheme};
use krpa_scheme::Rule;
use krpa_subdiv::{EvalError, Level, LimitSurface, Refiner, TopologyDescriptor};
use krpa_testkit::data;
use proptest::strategy::Strategy;

use common::limit_surface as surface;

/// The vertices of level `levels` at the barycentric grid `(i, j) / 2^levels` of triangle
/// `face` (`i + j <= 2^levels`, rows of increasing `j`, `i` fastest: index
/// `j (2n + 3 - j) / 2 + i` for `n = 2^levels`).
fn dyadic_vertices(r: &Refiner, face: usize, levels: usize) -> Option<Vec<u32>> {
    let c = r.level(0).face_vertices(face);
    let mut table: Vec<u32> = vec![c[0], c[1], c[2]];
    for l in 0..levels {
        let n = 1usize << l;
        let lev = r.level(l);
        let rf = r.refinement(l);
        let at = |i: usize, j: usize| table[index(n, i, j)];
        let edge = |a: u32, b: u32| lev.find_edge(a, b);
        let m = 2 * n;
        let mut next = Vec::with_capacity((m + 1) * (m + 2) / 2);
        for j in 0..=m {
            for i in 0..=m - j {
                let v = match (i % 2, j % 2) {
                    (0, 0) => rf.vertex_child_vertex(at(i / 2, j / 2) as usize),
                    (1, 0) => rf.edge_child_vertex(edge(at(i / 2, j / 2), at(i / 2 + 1, j / 2))?),
                    (0, 1) => rf.edge_child_vertex(edge(at(i / 2, j / 2), at(i / 2, j / 2 + 1))?),
                    _ => rf.edge_child_vertex(edge(at(i / 2 + 1, j / 2), at(i / 2, j / 2 + 1))?),
                };
                next.push(v as u32);
            }
        }
        table = next;
    }
    Some(table)
}

fn index(n: usize, i: usize, j: usize) -> usize {
    j * (2 * n + 3 - j) / 2 + i
}

/// Where OpenSubdiv's `Limit` is not the limit (the list): darts and interior
/// vertices of valence 2 or less (Loop: two triangles glued along two edges), non-manifold
/// vertices.
fn osd_limit_inexact(lev: &Level, v: usize) -> bool {
    lev.vertex_rule(v) == Rule::Dart
        || (!lev.is_vertex_boundary(v) && lev.vertex_faces(v).len() <= 2)
        || lev.is_vertex_non_manifold(v)
}

#[derive(Default)]
struct Tally {
    points: usize,
    skipped: usize,
    faces: usize,
    failures: Vec<String>,
}

/// Compares one mesh at `levels`, every `step`-th face; `false` when krpa or OpenSubdiv
/// rejects it.
fn compare_dyadic(
    name: &str,
    soup: &MeshSoup,
    o: &OsdOptions,
    levels: &[usize],
    step: usize,
    t: &mut Tally,
) -> bool {
    let Ok(s) = surface(soup, o) else {
        return false;
    };
    let top = *levels.iter().max().unwrap_or(&1);
    let Ok(r) = common::refiner(soup, o, top) else {
        return false;
    };
    let scale = soup.scale().max(1e-300);
    for &l in levels {
        let Ok(osd) = ffi_ref::osd::limit(soup, o, l as u32) else {
            return false;
        };
        let lev = r.level(l);
        for f in (0..soup.num_faces()).step_by(step) {
            if !s.has_limit(f) {
                continue;
            }
            t.faces += 1;
            let Some(table) = dyadic_vertices(&r, f, l) else {
                t.failures
                    .push(format!("{name} face {f}: no dyadic grid at level {l}"));
                continue;
            };
            let n = 1usize << l;
            // One grid evaluation per face (Bfr's layout at K = n + 1) and pointwise
            // evaluation: the same points.
            let grid = s.evaluate_grid(f, n + 1);
            for j in 0..=n {
                for i in 0..=n - j {
                    let v = table[index(n, i, j)] as usize;
                    if osd_limit_inexact(lev, v) {
                        t.skipped += 1;
                        continue;
                    }
                    let (u, w) = (i as f64 / n as f64, j as f64 / n as f64);
                    let p = match s.evaluate(f, u, w) {
                        Ok(p) => p.position,
                        Err(e) => {
                            t.failures.push(format!("{name} face {f} ({u}, {w}): {e}"));
                            continue;
                        }
                    };
                    if let Ok(g) = &grid
                        && g[index(n, i, j)].position != p
                    {
                        t.failures
                            .push(format!("{name} face {f} ({u}, {w}): grid differs"));
                    }
                    let q = osd.positions[v];
                    let d = (0..3).map(|k| (p[k] - q[k]).abs()).fold(0.0, f64::max) / scale;
                    if d > 1e-12 && t.failures.len() < 40 {
                        t.failures.push(format!(
                            "{name} L{l} face {f} ({u}, {w}) vertex {v}: {p:?} vs {q:?} ({d:e})"
                        ));
                    }
                    t.points += 1;
                }
            }
        }
    }
    true
}

/// The decay level: past it every semi-sharp sharpness is 0 (uniform creasing).
fn settle_level(soup: &MeshSoup) -> usize {
    let semi = |s: f32| {
        if s > 0.0 && s < 10.0 {
            s.ceil() as usize
        } else {
            0
        }
    };
    soup.creases
        .iter()
        .map(|c| semi(c.2))
        .chain(soup.corners.iter().map(|c| semi(c.1)))
        .max()
        .unwrap_or(0)
}

fn loop_shapes() -> Vec<(String, MeshSoup, OsdOptions)> {
    data::osd_shapes()
        .expect("osd-shapes")
        .into_iter()
        .filter(|sh| sh.scheme == Some(Scheme::Loop))
        .filter(|sh| sh.creasing.is_none_or(|c| c == ffi_ref::Creasing::Uniform))
        .filter(|sh| sh.soup.face_sizes.iter().all(|&n| n == 3))
        .map(|sh| {
            let o = OsdOptions::new(Scheme::Loop, sh.boundary_or_default());
            (sh.name, sh.soup, o)
        })
        .collect()
}

#[test]
fn osd_shapes_equal_osd_limit_at_dyadic_parameters() {
    let mut t = Tally::default();
    let mut done = Vec::new();
    for (name, soup, o) in loop_shapes() {
        let l0 = settle_level(&soup);
        if l0 > 3 || soup.num_faces() > 600 {
            continue;
        }
        let before = t.points;
        compare_dyadic(&name, &soup, &o, &[l0.max(1), l0 + 2], 1, &mut t);
        if t.points > before {
            done.push(name);
        }
    }
    assert!(
        t.failures.is_empty(),
        "{} failures ({} points, {} skipped):\n{}",
        t.failures.len(),
        t.points,
        t.skipped,
        t.failures.join("\n")
    );
    eprintln!(
        "{} Loop shapes, {} faces, {} points, {} skipped",
        done.len(),
        t.faces,
        t.points,
        t.skipped
    );
    assert!(
        done.len() >= 20 && t.points > 5_000,
        "{done:?} {}",
        t.points
    );
}

fn tagged(soup: MeshSoup) -> impl Strategy<Value = MeshSoup> {
    use proptest::prelude::*;
    let edges = soup.edges();
    let (ne, nv, nf) = (edges.len(), soup.num_vertices(), soup.num_faces());
    let sharpness = prop_oneof![Just(0.5f32), Just(1.0), Just(1.5), Just(2.0), Just(10.0)];
    (
        proptest::collection::vec((0..ne.max(1), sharpness.clone()), 0..=ne.min(8)),
        proptest::collection::vec((0..nv.max(1), sharpness), 0..=nv.min(3)),
        proptest::collection::vec(0..nf.max(1), 0..=usize::from(nf > 4)),
    )
        .prop_map(move |(es, vs, hs)| {
            let mut s = soup.clone();
            s.creases = es
                .iter()
                .filter(|_| ne > 0)
                .map(|&(i, x)| (edges[i].0, edges[i].1, x))
                .collect();
            s.corners = vs.iter().map(|&(i, x)| (i as u32, x)).collect();
            s.holes = hs.iter().map(|&f| f as u32).collect();
            s.holes.sort_unstable();
            s.holes.dedup();
            s
        })
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 300, ..Default::default() })]
    /// Random triangle meshes (tetrahedra, octahedra, icosahedra, triangle tori, triangle
    /// grids, fans of valence 3 to 9, jittered) with random creases, corners (semi-sharp and
    /// infinite) and holes under every boundary mode: equal to OpenSubdiv's `Limit` at the
    /// dyadic parameters of the first level past the decay.
    #[test]
    fn random_meshes_equal_osd_limit_at_dyadic_parameters(
        (soup, boundary) in proptest::prop_oneof![
            krpa_testkit::strategies::closed_tri_shape(),
            krpa_testkit::strategies::open_tri_shape(),
        ]
        .prop_flat_map(tagged)
        .prop_flat_map(|s| (proptest::strategy::Just(s), 0usize..3))
    ) {
        let b = [Boundary::EdgeOnly, Boundary::EdgeAndCorner, Boundary::None][boundary];
        let o = OsdOptions::loop_scheme(b);
        let mut t = Tally::default();
        let l = settle_level(&soup).max(1);
        proptest::prop_assert!(compare_dyadic("random", &soup, &o, &[l], 1, &mut t), "rejected");
        proptest::prop_assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
        let n = 1usize << l;
        proptest::prop_assert!(t.points + t.skipped == t.faces * (n + 1) * (n + 2) / 2);
    }
}

/// Quads split into two triangles along the diagonal from their corner 0 (n-gons fanned).
fn triangulated(soup: &MeshSoup) -> MeshSoup {
    let mut out = soup.clone();
    out.face_sizes.clear();
    out.face_indices.clear();
    out.holes.clear();
    let mut at = 0;
    for &n in &soup.face_sizes {
        let f = &soup.face_indices[at..at + n as usize];
        for k in 1..n as usize - 1 {
            out.face_sizes.push(3);
            out.face_indices.extend([f[0], f[k], f[k + 1]]);
        }
        at += n as usize;
    }
    out
}

/// A Loop production-like mesh: T-Rex and Bigguy (untagged) triangulated, every fifth face
/// at level 2.
#[test]
fn triangulated_production_meshes_equal_osd_limit() {
    let mut t = Tally::default();
    let mut done = Vec::new();
    for sh in data::production_meshes().expect("meshes") {
        if !["T-Rex", "Bigguy"].iter().any(|n| sh.name.contains(n)) {
            continue;
        }
        let soup = triangulated(&sh.soup);
        let o = OsdOptions::new(Scheme::Loop, sh.boundary_or_default());
        let l = settle_level(&soup).max(2);
        if compare_dyadic(&sh.name, &soup, &o, &[l], 5, &mut t) {
            done.push(sh.name.clone());
        }
    }
    eprintln!(
        "{done:?}: {} faces, {} points, {} skipped",
        t.faces, t.points, t.skipped
    );
    assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
    assert!(
        done.len() == 2 && t.points > 10_000,
        "{done:?} {}",
        t.points
    );
}

fn weyl(k: usize, a: f64) -> f64 {
    (k as f64 * a).fract()
}

/// A point inside the triangle from two numbers in [0, 1).
fn inside(a: f64, b: f64) -> (f64, f64) {
    let u = 0.05 + 0.85 * a;
    (u, (0.95 - u) * (0.05 + 0.9 * b))
}

/// On regular faces `Bfr::Surface` is the same box-spline patch: points and first
/// derivatives to 1e-12 of the bounding box. On the other faces Bfr approximates near
/// extraordinary vertices; the largest difference there is printed.
#[test]
fn regular_faces_equal_bfr() {
    let (mut regular, mut irregular, mut worst_irregular) = (0, 0, 0.0f64);
    let mut failures = Vec::new();
    let mut shapes = loop_shapes();
    for sh in data::production_meshes().expect("meshes") {
        if sh.name.contains("T-Rex") {
            let o = OsdOptions::new(Scheme::Loop, sh.boundary_or_default());
            shapes.push((sh.name.clone(), triangulated(&sh.soup), o));
        }
    }
    for (name, soup, o) in shapes {
        let Ok(s) = surface(&soup, &o) else { continue };
        let mut at = Vec::new();
        for f in (0..soup.num_faces()).step_by(1 + soup.num_faces() / 400) {
            if !s.has_limit(f) {
                continue;
            }
            for k in 0..6 {
                let (u, v) = inside(
                    weyl(k + f, 0.618_033_988_749_895),
                    weyl(k + 3 * f, 0.754_877_666_246_693),
                );
                at.push(ffi_ref::Location {
                    face: f as u32,
                    u,
                    v,
                });
            }
        }
        let Some((r, i, w)) = common::compare_with_bfr(&name, &s, &soup, &o, &at, &mut failures)
        else {
            continue;
        };
        regular += r;
        irregular += i;
        worst_irregular = worst_irregular.max(w);
    }
    eprintln!(
        "Bfr (Loop): {regular} regular points equal; {irregular} irregular, largest position difference {worst_irregular:e}"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(regular > 1000, "{regular}");
}

fn edge_param(k: usize, tau: f64) -> (f64, f64) {
    match k {
        0 => (tau, 0.0),
        1 => (1.0 - tau, tau),
        _ => (0.0, 1.0 - tau),
    }
}

/// Position and normal agree across every shared edge (evaluated from both faces; normals
/// across smooth edges), derivatives match central differences, and the surface of an
/// affinely mapped mesh is the mapped surface.
#[test]
fn continuity_finite_differences_and_affine_invariance() {
    let (mut edges, mut fd, mut aff) = (0, 0, 0);
    let mut failures = Vec::new();
    let dist = |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max);
    for (name, soup, o) in loop_shapes().into_iter().filter(|x| x.1.num_faces() <= 300) {
        let Ok(s) = surface(&soup, &o) else { continue };
        let Ok(r) = common::refiner(&soup, &o, 0) else {
            continue;
        };
        let lev = r.level(0);
        let scale = soup.scale();
        // Faces at interior vertices of valence 2 (two triangles glued into a pillow) are
        // left out: refinement never makes their pieces regular, so their points take the
        // limit of the level-60 vertex at them (positions exact, derivatives not).
        let pillow = |f: usize| {
            lev.face_vertices(f).iter().any(|&v| {
                !lev.is_vertex_boundary(v as usize) && lev.vertex_faces(v as usize).len() <= 2
            })
        };
        for f in 0..lev.num_faces() {
            if !s.has_limit(f) || pillow(f) {
                continue;
            }
            let fv = lev.face_vertices(f);
            for k in 0..3 {
                let (a, b) = (fv[k], fv[(k + 1) % 3]);
                let Some(e) = lev.find_edge(a, b) else {
                    continue;
                };
                if lev.edge_faces(e).len() != 2 {
                    continue;
                }
                let Some(&g) = lev.edge_faces(e).iter().find(|&&g| g as usize != f) else {
                    continue;
                };
                let g = g as usize;
                if !s.has_limit(g) || pillow(g) {
                    continue;
                }
                let gv = lev.face_vertices(g);
                let Some(m) = (0..3).find(|&m| gv[m] == b && gv[(m + 1) % 3] == a) else {
                    continue;
                };
                let smooth = lev.edge_sharpness(e) < 10.0;
                for tau in [0.0, 0.3, 0.5, 0.8] {
                    let (u1, v1) = edge_param(k, tau);
                    let (u2, v2) = edge_param(m, 1.0 - tau);
                    let p = s.evaluate(f, u1, v1).unwrap();
                    let q = s.evaluate(g, u2, v2).unwrap();
                    if dist(p.position, q.position) > 1e-12 * scale {
                        failures.push(format!("{name} faces {f}/{g} edge {k} at {tau}: positions"));
                    }
                    let (n1, n2) = (p.normal(), q.normal());
                    let vertex_smooth = !(p.irregular || q.irregular)
                        || lev.vertex_rule(a as usize) == Rule::Smooth;
                    if smooth
                        && vertex_smooth
                        && n1 != [0.0; 3]
                        && n2 != [0.0; 3]
                        && dist(n1, n2) > 1e-9
                    {
                        failures.push(format!(
                            "{name} faces {f}/{g} edge {k} at {tau}: normals {n1:?} {n2:?}"
                        ));
                    }
                    edges += 1;
                }
            }
            // Central differences at an interior point.
            let (u, v, h) = (
                0.2 + 0.3 * weyl(f, 0.618),
                0.2 + 0.3 * weyl(f, 0.7548),
                1e-5,
            );
            let p = s.evaluate(f, u, v).unwrap();
            let pu = |du: f64, dv: f64| s.evaluate(f, u + du, v + dv).unwrap();
            let (a, b, c, d) = (pu(h, 0.0), pu(-h, 0.0), pu(0.0, h), pu(0.0, -h));
            let diff = |x: [f64; 3], y: [f64; 3]| -> [f64; 3] {
                core::array::from_fn(|i| (x[i] - y[i]) / (2.0 * h))
            };
            let checks = [
                (p.du, diff(a.position, b.position)),
                (p.dv, diff(c.position, d.position)),
                (p.duu, diff(a.du, b.du)),
                (p.dvv, diff(c.dv, d.dv)),
                (p.duv, diff(c.du, d.du)),
            ];
            for (i, (x, y)) in checks.iter().enumerate() {
                if dist(*x, *y) > 1e-4 * scale.max(1.0) {
                    failures.push(format!("{name} face {f}: derivative {i} {x:?} vs {y:?}"));
                }
            }
            fd += 1;
        }
        let map = |p: [f64; 3]| -> [f64; 3] {
            [
                2.0 * p[0] + 0.5 * p[1] - p[2] + 1.0,
                -0.3 * p[0] + 1.5 * p[1] + 0.25 * p[2] - 2.0,
                0.7 * p[0] - 0.2 * p[1] + 3.0 * p[2] + 0.5,
            ]
        };
        let mut moved = soup.clone();
        moved.positions.iter_mut().for_each(|p| *p = map(*p));
        let t = surface(&moved, &o).unwrap();
        for f in (0..lev.num_faces()).filter(|&f| s.has_limit(f)).take(20) {
            let (u, v) = inside(weyl(f + 1, 0.618), weyl(f + 2, 0.7548));
            let (p, q) = (s.evaluate(f, u, v).unwrap(), t.evaluate(f, u, v).unwrap());
            if dist(map(p.position), q.position) > 1e-12 * moved.scale() {
                failures.push(format!("{name} face {f}: not affine invariant"));
            }
            aff += 1;
        }
    }
    eprintln!("{edges} edge points, {fd} finite-difference points, {aff} affine points");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(edges > 1000 && fd > 200 && aff > 100, "{edges} {fd} {aff}");
}

/// Bad input: a face out of range, `(u, v)` outside the triangle or not finite, a hole, a
/// face without a limit surface (boundary none), each a typed error naming the face.
#[test]
fn bad_input_is_a_typed_error() {
    use krpa_scheme::{BoundaryInterpolation, Options, SchemeKind};
    let soup = krpa_testkit::shapes::tri_grid(3, 3);
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_holes(&[4]);
    let s = LimitSurface::new(SchemeKind::Loop, Options::default(), &d, &soup.positions).unwrap();
    let nf = soup.num_faces();
    assert_eq!(
        s.evaluate(nf, 0.2, 0.2).unwrap_err(),
        EvalError::FaceOutOfRange {
            face: nf,
            faces: nf
        }
    );
    for (u, v) in [
        (0.6, 0.6),
        (-0.1, 0.2),
        (0.2, -1e-9),
        (f64::NAN, 0.1),
        (0.1, f64::INFINITY),
    ] {
        assert!(
            matches!(
                s.evaluate(0, u, v),
                Err(EvalError::ParameterOutOfRange { face: 0, .. })
            ),
            "({u}, {v})"
        );
    }
    assert_eq!(
        s.evaluate(4, 0.2, 0.2).unwrap_err(),
        EvalError::Hole { face: 4 }
    );
    assert!(s.evaluate(0, 0.5, 0.5).is_ok() && s.evaluate(5, 1.0, 0.0).is_ok());
    assert_eq!(
        s.evaluate_grid(4, 5).unwrap_err(),
        EvalError::Hole { face: 4 }
    );
    let o = Options::default().with_boundary(BoundaryInterpolation::None);
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let s = LimitSurface::new(SchemeKind::Loop, o, &d, &soup.positions).unwrap();
    assert_eq!(
        s.evaluate(0, 0.2, 0.2).unwrap_err(),
        EvalError::NoLimit { face: 0 }
    );
    // Loop needs triangles; a quad is refused by the engine with a typed error.
    let q = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    assert!(matches!(
        LimitSurface::new(SchemeKind::Loop, Options::default(), &q, &[[0.0; 3]; 4]),
        Err(EvalError::Subdiv(_))
    ));
    // Bfr's triangle grid: K (K + 1) / 2 points in rows of increasing v.
    let g = s_grid();
    assert_eq!(g.len(), 15);
}

fn s_grid() -> Vec<krpa_subdiv::LimitPoint> {
    use krpa_scheme::{Options, SchemeKind};
    let soup = krpa_testkit::shapes::icosahedron();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let s = LimitSurface::new(SchemeKind::Loop, Options::default(), &d, &soup.positions).unwrap();
    let g = s.evaluate_grid(3, 5).unwrap();
    let mut n = 0;
    for j in 0..5 {
        for i in 0..5 - j {
            let p = s.evaluate(3, i as f64 / 4.0, j as f64 / 4.0).unwrap();
            assert_eq!(p, g[n]);
            n += 1;
        }
    }
    g
}

/// Tessellations of closed Loop inputs are closed 2-manifolds (every directed edge once,
/// its reverse once) with the input's Euler characteristic, and each vertex is the surface
/// at its recorded `(face, u, v)`.
#[test]
fn tessellations_of_closed_inputs_are_closed_manifolds() {
    let mut shapes: Vec<(String, MeshSoup)> = loop_shapes()
        .into_iter()
        .filter(|(_, s, _)| s.is_closed() && s.num_faces() <= 100)
        .map(|(n, s, _)| (n, s))
        .collect();
    shapes.push(("icosahedron".into(), krpa_testkit::shapes::icosahedron()));
    shapes.push(("torus".into(), krpa_testkit::shapes::tri_torus(5, 4)));
    let mut done = 0;
    for (name, soup) in shapes {
        let o = OsdOptions::loop_scheme(Boundary::EdgeOnly);
        let Ok(s) = surface(&soup, &o) else { continue };
        if (0..soup.num_faces()).any(|f| !s.has_limit(f)) {
            continue;
        }
        for rate in [1, 3] {
            let t = s.tessellate(rate).unwrap();
            assert!(t.quads.is_empty());
            let mut edges = std::collections::HashMap::new();
            for q in &t.triangles {
                for k in 0..3 {
                    *edges.entry((q[k], q[(k + 1) % 3])).or_insert(0) += 1;
                }
            }
            for (&(a, b), &c) in &edges {
                assert!(
                    c == 1 && edges.get(&(b, a)) == Some(&1),
                    "{name}: edge {a}-{b}"
                );
            }
            let chi =
                t.positions.len() as i64 - (edges.len() / 2) as i64 + t.triangles.len() as i64;
            let chi0 =
                soup.num_vertices() as i64 - soup.edges().len() as i64 + soup.num_faces() as i64;
            assert_eq!(chi, chi0, "{name} rate {rate}");
            for (i, &(f, u, v)) in t.params.iter().enumerate() {
                assert_eq!(
                    s.evaluate(f as usize, u, v).unwrap().position,
                    t.positions[i]
                );
            }
        }
        // A tolerance picks a finer rate for a smaller tolerance.
        let coarse = s.rate_for_tolerance(3e-2 * soup.scale()).unwrap();
        let fine = s.rate_for_tolerance(3e-3 * soup.scale()).unwrap();
        assert!(coarse < fine, "{name}: rates {coarse} {fine}");
        done += 1;
    }
    assert!(done >= 4, "{done}");
}

/// A regular triangle torus (every vertex of valence 6) is all box-spline patches.
#[test]
fn regular_torus_is_all_patches() {
    use krpa_scheme::{Options, SchemeKind};
    let soup = krpa_testkit::shapes::tri_torus(8, 6);
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let s = LimitSurface::new(SchemeKind::Loop, Options::default(), &d, &soup.positions).unwrap();
    let regular = (0..soup.num_faces()).filter(|&f| s.is_regular(f)).count();
    assert_eq!(regular, soup.num_faces());
}
