//! Tangents of the exact limit surface against OpenSubdiv's limit masks, for Catmull-Clark
//! and Loop.
//!
//! At the dyadic parameters of level `L` (quads: `(i, j) / 2^L`; triangles: Bfr's
//! barycentric `(i, j) / 2^L`, `i + j <= 2^L`) the surface's normal `du x dv`
//! (`LimitSurface::evaluate`) has the direction of `du x dv` of OpenSubdiv's limit tangents
//! at the corresponding vertex of level `L` (`Far::PrimvarRefiner::Limit` through ffi-ref),
//! to an angle of 1e-10, with the same orientation, taken past the level where every
//! semi-sharp sharpness has decayed. Compared where the surface has one tangent plane at
//! the point: smooth vertices, boundary vertices with the crease rule (one side) and corners
//! with one face. Interior crease vertices (two one-sided tangent planes) and corners with
//! several faces have no single normal and are counted, not compared.
//!
//! Where OpenSubdiv's `Limit` is inexact (the list: darts, i.e. the ends of
//! infinitely sharp crease chains inside the surface; interior vertices of valence 2; the
//! vertices of non-quads at level 0 under Catmull-Clark), krpa's exact value is instead
//! what `Limit` converges to: at the vertex's child at levels 2 to 8 the distance of
//! OpenSubdiv's position to krpa's (and beside non-quads the angle between the normals)
//! decreases geometrically towards 0 (`inexact_vertices_converge_to_krpa`).
//!
//! Found here and left as known defects (counted and printed, not compared): at a
//! boundary crease vertex with other than the regular number of faces OpenSubdiv's
//! tangent across the boundary is an approximation that changes with the level (krpa-scheme
//! has the same masks, and krpa's normal exactly at such a vertex is the level-0 mask's:
//! up to 0.3 rad off the limit of the normals of nearby points); at darts and interior
//! valence-2 vertices krpa's normal exactly at the vertex is not exact either (see the
//! convergence test).

mod common;

use ffi_ref::{Boundary, MeshSoup, OsdOptions, Scheme};
use krpa_scheme::{Rule, SchemeKind};
use krpa_subdiv::{Level, Refiner};
use krpa_testkit::data;
use proptest::strategy::Strategy;

type P3 = [f64; 3];

use common::limit_surface as surface;

fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: P3) -> f64 {
    dot(a, a).sqrt()
}

/// The angle between `a` and `b` (robust near 0), `None` when either is zero.
fn angle(a: P3, b: P3) -> Option<f64> {
    if norm(a) == 0.0 || norm(b) == 0.0 {
        return None;
    }
    Some(norm(cross(a, b)).atan2(dot(a, b)))
}

fn sci(e: &[f64]) -> String {
    let v: Vec<String> = e.iter().map(|x| format!("{x:.1e}")).collect();
    v.join(" ")
}

fn dist(a: P3, b: P3) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

/// The vertices of level `levels` at the dyadic grid of base face `face` with their
/// parameters: quads `(i, j) / 2^levels` (`i` along corner 0 -> 1), triangles the
/// barycentric `(i, j) / 2^levels` (`i + j <= 2^levels`). `None` for other faces.
fn dyadic(r: &Refiner, face: usize, levels: usize) -> Option<Vec<(u32, f64, f64)>> {
    let c = r.level(0).face_vertices(face);
    let tri = match (c.len(), r.scheme()) {
        (3, SchemeKind::Loop) => true,
        (4, SchemeKind::CatmullClark) => false,
        _ => return None,
    };
    // Quads: a (n + 1)^2 table, index j (n + 1) + i; triangles: rows of increasing j.
    let idx = |n: usize, i: usize, j: usize| {
        if tri {
            j * (2 * n + 3 - j) / 2 + i
        } else {
            j * (n + 1) + i
        }
    };
    let mut table: Vec<u32> = if tri {
        vec![c[0], c[1], c[2]]
    } else {
        vec![c[0], c[1], c[3], c[2]]
    };
    for l in 0..levels {
        let n = 1usize << l;
        let lev = r.level(l);
        let rf = r.refinement(l);
        let at = |i: usize, j: usize| table[idx(n, i, j)];
        let edge = |a: u32, b: u32| lev.find_edge(a, b);
        let m = 2 * n;
        let mut next = Vec::new();
        for j in 0..=m {
            let top = if tri { m - j } else { m };
            for i in 0..=top {
                let v = match (i % 2, j % 2) {
                    (0, 0) => rf.vertex_child_vertex(at(i / 2, j / 2) as usize),
                    (1, 0) => rf.edge_child_vertex(edge(at(i / 2, j / 2), at(i / 2 + 1, j / 2))?),
                    (0, 1) => rf.edge_child_vertex(edge(at(i / 2, j / 2), at(i / 2, j / 2 + 1))?),
                    _ if tri => {
                        rf.edge_child_vertex(edge(at(i / 2 + 1, j / 2), at(i / 2, j / 2 + 1))?)
                    }
                    _ => {
                        let (a, far) = (at(i / 2, j / 2), at(i / 2 + 1, j / 2 + 1));
                        let e = edge(a, at(i / 2 + 1, j / 2))?;
                        let f = *lev
                            .edge_faces(e)
                            .iter()
                            .find(|&&f| lev.face_vertices(f as usize).contains(&far))?;
                        rf.face_child_vertex(f as usize)?
                    }
                };
                next.push(v as u32);
            }
        }
        table = next;
    }
    let n = 1usize << levels;
    let mut out = Vec::new();
    for j in 0..=n {
        let top = if tri { n - j } else { n };
        for i in 0..=top {
            out.push((
                table[idx(n, i, j)],
                i as f64 / n as f64,
                j as f64 / n as f64,
            ));
        }
    }
    Some(out)
}

/// Where OpenSubdiv's `Limit` is not the limit: darts, interior vertices of valence 2 (or
/// less), non-manifold vertices.
fn osd_limit_inexact(lev: &Level, v: usize) -> bool {
    lev.vertex_rule(v) == Rule::Dart
        || (!lev.is_vertex_boundary(v) && lev.vertex_faces(v).len() <= 2)
        || lev.is_vertex_non_manifold(v)
}

/// Whether the limit surface has one tangent plane at vertex `v` of a level past the decay.
fn one_tangent_plane(lev: &Level, v: usize) -> bool {
    let boundary = lev.is_vertex_boundary(v);
    match lev.vertex_rule(v) {
        Rule::Smooth => true,
        Rule::Crease => boundary,
        Rule::Corner => boundary && lev.vertex_faces(v).len() == 1,
        _ => false,
    }
}

/// A boundary crease vertex with other than the regular number of faces (Catmull-Clark 2,
/// Loop 3): there OpenSubdiv's limit tangent across the boundary, and krpa-scheme's (the
/// same masks), are approximations (they change with the level), and so is krpa's normal
/// exactly at such a vertex; measured and printed, not compared.
fn extraordinary_boundary(lev: &Level, v: usize, scheme: SchemeKind) -> bool {
    let regular = if scheme == SchemeKind::Loop { 3 } else { 2 };
    lev.is_vertex_boundary(v)
        && lev.vertex_rule(v) == Rule::Crease
        && lev.vertex_faces(v).len() != regular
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

#[derive(Default, Debug)]
struct Tally {
    compared: usize,
    no_single_plane: usize,
    inexact: usize,
    boundary_xord: usize,
    worst_boundary_xord: f64,
    worst: f64,
    failures: Vec<String>,
}

/// Compares the normals of one mesh at level `l`; `false` when krpa or OpenSubdiv rejects
/// it.
fn compare_normals(name: &str, soup: &MeshSoup, o: &OsdOptions, l: usize, t: &mut Tally) -> bool {
    let Ok(s) = surface(soup, o) else {
        return false;
    };
    let Ok(r) = common::refiner(soup, o, l) else {
        return false;
    };
    let Ok(osd) = ffi_ref::osd::limit(soup, o, l as u32) else {
        return false;
    };
    let base = r.level(0);
    let lev = r.level(l);
    for f in 0..soup.num_faces() {
        if !s.has_limit(f) {
            continue;
        }
        // Faces at interior valence-2 vertices: OpenSubdiv's `Limit` is inexact there (see
        // the convergence test).
        if base.face_vertices(f).iter().any(|&v| {
            let v = v as usize;
            !base.is_vertex_boundary(v) && base.vertex_faces(v).len() <= 2
        }) {
            continue;
        }
        let Some(grid) = dyadic(&r, f, l) else {
            continue;
        };
        for (v, u, w) in grid {
            let v = v as usize;
            if osd_limit_inexact(lev, v) {
                t.inexact += 1;
                continue;
            }
            if !one_tangent_plane(lev, v) {
                t.no_single_plane += 1;
                continue;
            }
            let p = match s.evaluate(f, u, w) {
                Ok(p) => p,
                Err(e) => {
                    t.failures.push(format!("{name} face {f} ({u}, {w}): {e}"));
                    continue;
                }
            };
            let ours = cross(p.du, p.dv);
            let theirs = cross(osd.du[v], osd.dv[v]);
            if extraordinary_boundary(lev, v, r.scheme()) {
                t.boundary_xord += 1;
                let a = angle(ours, theirs).unwrap_or(f64::NAN);
                t.worst_boundary_xord = t.worst_boundary_xord.max(a);
                continue;
            }
            let Some(a) = angle(ours, theirs) else {
                t.failures.push(format!(
                    "{name} L{l} face {f} ({u}, {w}) vertex {v}: a zero normal {ours:?} / {theirs:?}"
                ));
                continue;
            };
            t.worst = t.worst.max(a);
            if a > 1e-10 && t.failures.len() < 40 {
                t.failures.push(format!(
                    "{name} L{l} face {f} ({u}, {w}) vertex {v} ({:?}): angle {a:e}",
                    lev.vertex_rule(v)
                ));
            }
            t.compared += 1;
        }
    }
    true
}

fn shapes(scheme: Scheme) -> Vec<(String, MeshSoup, OsdOptions)> {
    data::osd_shapes()
        .expect("osd-shapes")
        .into_iter()
        .filter(|sh| sh.scheme.unwrap_or(Scheme::CatmullClark) == scheme)
        .filter(|sh| sh.creasing.is_none_or(|c| c == ffi_ref::Creasing::Uniform))
        .filter(|sh| sh.soup.num_faces() <= 400 && sh.soup.manifold_defect().is_none())
        .map(|sh| {
            let mut o = OsdOptions::new(scheme, sh.boundary_or_default());
            if let Some(tw) = sh.triangles {
                o = o.with_triangles(tw);
            }
            (sh.name, sh.soup, o)
        })
        .collect()
}

fn osd_shapes_normals(scheme: Scheme, min_shapes: usize, min_points: usize) {
    let mut t = Tally::default();
    let mut done = 0;
    for (name, soup, o) in shapes(scheme) {
        let l0 = settle_level(&soup);
        if l0 > 3 {
            continue;
        }
        // Catmull-Clark from level 1 (level 0 is inexact beside non-quads); two levels.
        for l in [l0.max(1), l0.max(1) + 1] {
            if compare_normals(&name, &soup, &o, l, &mut t) && l == l0.max(1) {
                done += 1;
            }
        }
    }
    eprintln!(
        "{scheme:?}: {done} shapes, {} normals compared (largest angle {:e}), {} without one tangent plane, {} inexact, {} at extraordinary boundary vertices (largest angle {:e})",
        t.compared, t.worst, t.no_single_plane, t.inexact, t.boundary_xord, t.worst_boundary_xord
    );
    assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
    assert!(
        done >= min_shapes && t.compared >= min_points,
        "{done} {}",
        t.compared
    );
}

/// Catmull-Clark osd-shapes: normals equal to OpenSubdiv's limit tangents' in direction.
#[test]
fn catmull_clark_normals_equal_osd_limit_tangents() {
    osd_shapes_normals(Scheme::CatmullClark, 40, 20_000);
}

/// Loop osd-shapes: the same.
#[test]
fn loop_normals_equal_osd_limit_tangents() {
    osd_shapes_normals(Scheme::Loop, 15, 5_000);
}

fn tagged(soup: MeshSoup) -> impl proptest::strategy::Strategy<Value = MeshSoup> {
    use proptest::prelude::*;
    let edges = soup.edges();
    let (ne, nv) = (edges.len(), soup.num_vertices());
    let sharpness = prop_oneof![Just(0.5f32), Just(1.0), Just(2.0), Just(10.0)];
    (
        proptest::collection::vec((0..ne.max(1), sharpness.clone()), 0..=ne.min(8)),
        proptest::collection::vec((0..nv.max(1), sharpness), 0..=nv.min(3)),
    )
        .prop_map(move |(es, vs)| {
            let mut s = soup.clone();
            s.creases = es
                .iter()
                .filter(|_| ne > 0)
                .map(|&(i, x)| (edges[i].0, edges[i].1, x))
                .collect();
            s.corners = vs.iter().map(|&(i, x)| (i as u32, x)).collect();
            s
        })
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 128, ..Default::default() })]
    /// Random quad meshes with creases and corners under every boundary mode, at the first
    /// level past the decay.
    #[test]
    fn random_quad_meshes_normals_equal_osd(
        (soup, boundary) in proptest::prop_oneof![
            krpa_testkit::strategies::closed_quad_shape(),
            krpa_testkit::strategies::open_quad_shape(),
        ]
        .prop_flat_map(tagged)
        .prop_flat_map(|s| (proptest::strategy::Just(s), 0usize..3))
    ) {
        let b = [Boundary::EdgeOnly, Boundary::EdgeAndCorner, Boundary::None][boundary];
        let o = OsdOptions::catmull_clark(b);
        let mut t = Tally::default();
        let l = settle_level(&soup).max(1);
        proptest::prop_assert!(compare_normals("random", &soup, &o, l, &mut t), "rejected");
        proptest::prop_assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
    }

    /// Random triangle meshes under Loop, the same.
    #[test]
    fn random_triangle_meshes_normals_equal_osd(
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
        proptest::prop_assert!(compare_normals("random", &soup, &o, l, &mut t), "rejected");
        proptest::prop_assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
    }
}

/// Small meshes with the places where OpenSubdiv's `Limit` is inexact.
fn inexact_cases() -> Vec<(&'static str, MeshSoup, OsdOptions)> {
    use krpa_testkit::shapes;
    let cc = OsdOptions::catmull_clark(Boundary::EdgeAndCorner);
    let lp = OsdOptions::loop_scheme(Boundary::EdgeAndCorner);
    let jitter = |mut s: MeshSoup| {
        for (k, p) in s.positions.iter_mut().enumerate() {
            for (i, x) in p.iter_mut().enumerate() {
                *x += 0.1 * ((k * 3 + i) as f64 * 0.618_033_988_749_895).fract() - 0.05;
            }
        }
        s
    };
    // A cube with one infinitely sharp edge: both ends are darts.
    let mut cube_dart = jitter(shapes::cube());
    let (a, b) = cube_dart.edges()[0];
    cube_dart.creases = vec![(a, b, 10.0)];
    // An octahedron with an open chain of two sharp edges: darts at its ends.
    let mut octa_dart = jitter(shapes::octahedron());
    let e = octa_dart.edges();
    let (a, b) = e[0];
    let c = e
        .iter()
        .find_map(|&(x, y)| match (x == b && y != a, y == b && x != a) {
            (true, _) => Some((x, y)),
            (_, true) => Some((x, y)),
            _ => None,
        })
        .expect("a second edge at b");
    octa_dart.creases = vec![(a, b, 10.0), (c.0, c.1, 10.0)];
    // Two quads (two triangles) glued along their boundary: interior valence-2 vertices.
    let pillow_q = MeshSoup::new(
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.1, 0.2],
            [1.2, 1.0, -0.1],
            [0.1, 0.9, 0.3],
        ],
        vec![4, 4],
        vec![0, 1, 2, 3, 0, 3, 2, 1],
    )
    .expect("pillow");
    let pillow_t = MeshSoup::new(
        vec![[0.0, 0.0, 0.0], [1.0, 0.1, 0.2], [0.2, 1.0, -0.1]],
        vec![3, 3],
        vec![0, 1, 2, 0, 2, 1],
    )
    .expect("pillow");
    // A Catmull-Clark pyramid (a square and four triangles): level 0 beside non-quads.
    let pyramid = jitter(shapes::pyramid(4));
    vec![
        ("cube with a dart edge", cube_dart, cc),
        ("octahedron with a dart chain", octa_dart, lp),
        ("quad pillow", pillow_q, cc),
        ("triangle pillow", pillow_t, lp),
        ("pyramid", pyramid, cc),
    ]
}

/// At the base vertices where OpenSubdiv's `Limit` is inexact, its value at the vertex's
/// child of level `L` converges to krpa's exact limit as `L` grows (levels 2 to 8): the
/// position error falls geometrically (each level at most 0.75 of the last until rounding,
/// 1e-13 of the box, is reached; measured: about 0.45 per level at darts, 0.25 at the
/// valence-2 vertices of the quad pillow, rounding from level 1 beside non-quads) and is
/// below 1e-3 of the box at level 8. The normal's angle is checked the same way beside
/// non-quads. At darts and interior valence-2 vertices krpa's derivatives exactly at the
/// vertex come from the tangent masks at the last local level (2^-60 of the face, below
/// the points' rounding), so its normal there is not exact: printed, not asserted (a known
/// defect; points off the vertex are exact).
#[test]
fn inexact_vertices_converge_to_krpa() {
    let mut report = Vec::new();
    let mut failures = Vec::new();
    let mut cases = 0;
    for (name, soup, o) in inexact_cases() {
        let s = surface(&soup, &o).unwrap_or_else(|e| panic!("{name}: {e}"));
        let r = common::refiner(&soup, &o, 8).unwrap_or_else(|e| panic!("{name}: {e}"));
        let base = r.level(0);
        let scale = soup.scale();
        let nonquad = |v: usize| {
            o.scheme == Scheme::CatmullClark
                && base
                    .vertex_faces(v)
                    .iter()
                    .any(|&f| base.face_vertices(f as usize).len() != 4)
        };
        let targets: Vec<usize> = (0..base.num_vertices())
            .filter(|&v| osd_limit_inexact(base, v) || nonquad(v))
            .collect();
        assert!(!targets.is_empty(), "{name}: no inexact vertex");
        let limits: Vec<_> = (0..=8)
            .map(|l| ffi_ref::osd::limit(&soup, &o, l).unwrap_or_else(|e| panic!("{name}: {e}")))
            .collect();
        for v in targets {
            // krpa's exact value at v: the corner of an incident face.
            let f = base.vertex_faces(v)[0] as usize;
            let k = base
                .face_vertices(f)
                .iter()
                .position(|&x| x as usize == v)
                .unwrap();
            let (u, w) = match (base.face_vertices(f).len(), k) {
                (3, 0) | (4, 0) => (0.0, 0.0),
                (_, 1) => (1.0, 0.0),
                (3, 2) => (0.0, 1.0),
                (4, 2) => (1.0, 1.0),
                (4, 3) => (0.0, 1.0),
                _ => continue,
            };
            let exact = s.evaluate(f, u, w).unwrap();
            let normal = cross(exact.du, exact.dv);
            let mut child = v;
            let mut pos = Vec::new();
            let mut ang = Vec::new();
            for (l, lim) in limits.iter().enumerate() {
                if l > 0 {
                    child = r.refinement(l - 1).vertex_child_vertex(child);
                }
                pos.push(dist(lim.positions[child], exact.position) / scale);
                ang.push(angle(cross(lim.du[child], lim.dv[child]), normal).unwrap_or(f64::NAN));
            }
            let floor = 1e-13; // of the box
            // krpa's normal exactly at a dart or an interior valence-2 vertex is not exact
            // (see the module docs); there only the position is checked.
            let normal_exact = !osd_limit_inexact(base, v);
            // Angles: OpenSubdiv's tangents at deep levels are differences of nearby points,
            // so their rounding grows by about 2 per level; 1e-10 is the tolerance.
            let checks: &[(&str, &Vec<f64>, f64)] = if normal_exact {
                &[("position", &pos, floor), ("normal angle", &ang, 1e-10)]
            } else {
                &[("position", &pos, floor)]
            };
            for &(what, e, floor) in checks {
                let ok =
                    (2..8).all(|l| e[l + 1] <= 0.75 * e[l] || e[l + 1] <= floor) && e[8] < 1e-3;
                if !ok {
                    failures.push(format!("{name} vertex {v} {what}: {}", sci(e)));
                }
            }
            report.push(format!(
                "{name} vertex {v} ({:?}, {} faces): level 0 {:.1e}, levels 2..8 position {}, angle {}",
                base.vertex_rule(v),
                base.vertex_faces(v).len(),
                pos[0],
                sci(&pos[2..]),
                sci(&ang[2..])
            ));
            cases += 1;
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(cases >= 8, "{cases}");
}
