//! Exact evaluation of the Catmull-Clark limit surface (`LimitSurface`) against OpenSubdiv:
//! at the dyadic parameters `(face, i / 2^L, j / 2^L)` the surface equals the limit position
//! of the corresponding vertex of uniform level `L` (`Far::PrimvarRefiner::Limit` through
//! ffi-ref), taken past the level where every semi-sharp sharpness has decayed; on regular
//! faces it equals `Bfr::Surface` with its derivatives.

mod common;

use proptest::strategy::Strategy;

use ffi_ref::{Boundary, MeshSoup, OsdOptions, Scheme};
use krpa_scheme::Rule;
use krpa_subdiv::{EvalError, Level, Refiner};
use krpa_testkit::data;

use common::limit_surface as surface;

/// The vertices of level `levels` at the dyadic grid `(i, j) / 2^levels` of quad `face`
/// (`i` along `u`, fastest), found through the parent-to-child maps.
fn dyadic_vertices(r: &Refiner, face: usize, levels: usize) -> Option<Vec<u32>> {
    let c = r.level(0).face_vertices(face);
    dyadic_from(r, vec![c[0], c[1], c[3], c[2]], 0, levels)
}

/// The vertices of level `levels` at the dyadic grid `(i, j) / 2^(levels - 1)` of sub-face
/// `sub` of the non-quad `face` (Bfr's orientation: `s` from corner `sub` to the middle of
/// edge `sub`, `t` to the middle of edge `sub - 1`), `levels >= 1`.
fn dyadic_subface_vertices(
    r: &Refiner,
    face: usize,
    sub: usize,
    levels: usize,
) -> Option<Vec<u32>> {
    let lev = r.level(0);
    let rf = r.refinement(0);
    let c = lev.face_vertices(face);
    let n = c.len();
    let (a, b, p) = (c[sub], c[(sub + 1) % n], c[(sub + n - 1) % n]);
    let start = vec![
        rf.vertex_child_vertex(a as usize) as u32,
        rf.edge_child_vertex(lev.find_edge(a, b)?) as u32,
        rf.edge_child_vertex(lev.find_edge(p, a)?) as u32,
        rf.face_child_vertex(face)? as u32,
    ];
    dyadic_from(r, start, 1, levels)
}

fn dyadic_from(r: &Refiner, start: Vec<u32>, from: usize, levels: usize) -> Option<Vec<u32>> {
    let mut table = start;
    for l in from..levels {
        let n = 1usize << (l - from);
        let lev = r.level(l);
        let rf = r.refinement(l);
        let at = |i: usize, j: usize| table[j * (n + 1) + i];
        let edge = |a: u32, b: u32| lev.find_edge(a, b);
        let m = 2 * n;
        let mut next = Vec::with_capacity((m + 1) * (m + 1));
        for j in 0..=m {
            for i in 0..=m {
                let v = match (i % 2, j % 2) {
                    (0, 0) => rf.vertex_child_vertex(at(i / 2, j / 2) as usize),
                    (1, 0) => rf.edge_child_vertex(edge(at(i / 2, j / 2), at(i / 2 + 1, j / 2))?),
                    (0, 1) => rf.edge_child_vertex(edge(at(i / 2, j / 2), at(i / 2, j / 2 + 1))?),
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
    Some(table)
}

/// Where OpenSubdiv's `Limit` is not the limit (the list): darts, interior vertices
/// of valence 2, and vertices next to a non-quad (only at level 0, not used here).
fn osd_limit_inexact(lev: &Level, v: usize) -> bool {
    lev.vertex_rule(v) == Rule::Dart
        || (!lev.is_vertex_boundary(v) && lev.vertex_faces(v).len() == 2)
        || lev.is_vertex_non_manifold(v)
}

struct Tally {
    /// Sub-faces of non-quads compared (Bfr's parameterisation).
    ngon_subfaces: usize,
    points: usize,
    skipped: usize,
    faces: usize,
    failures: Vec<String>,
}

/// Compares one mesh; returns `false` when krpa or OpenSubdiv rejects it.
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
            // Interior valence-2 vertices: two faces share two edges there, and OpenSubdiv's
            // `Limit` is inexact next to them (the exceptions); left out.
            let base = r.level(0);
            if base.face_vertices(f).iter().any(|&v| {
                let v = v as usize;
                !base.is_vertex_boundary(v) && base.vertex_faces(v).len() == 2
            }) {
                continue;
            }
            t.faces += 1;
            // Quads: the face itself from level 0; n-gons: each sub-face from level 1.
            let subs = s.num_subfaces(f);
            for sub in 0..subs {
                let (table, n) = if subs == 1 {
                    (dyadic_vertices(&r, f, l), 1usize << l)
                } else if l >= 1 {
                    t.ngon_subfaces += 1;
                    (dyadic_subface_vertices(&r, f, sub, l), 1usize << (l - 1))
                } else {
                    continue;
                };
                let Some(table) = table else {
                    t.failures
                        .push(format!("{name} face {f}: no dyadic grid at level {l}"));
                    continue;
                };
                for j in 0..=n {
                    for i in 0..=n {
                        let v = table[j * (n + 1) + i] as usize;
                        if osd_limit_inexact(lev, v) {
                            t.skipped += 1;
                            continue;
                        }
                        let (u, w) = (i as f64 / n as f64, j as f64 / n as f64);
                        let e = if subs == 1 {
                            s.evaluate(f, u, w)
                        } else {
                            s.evaluate_subface(f, sub, u, w)
                        };
                        let p = match e {
                            Ok(p) => p.position,
                            Err(e) => {
                                t.failures.push(format!("{name} face {f} ({u}, {w}): {e}"));
                                continue;
                            }
                        };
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

#[test]
fn osd_shapes_equal_osd_limit_at_dyadic_parameters() {
    let shapes = data::osd_shapes().expect("osd-shapes");
    let mut t = Tally {
        ngon_subfaces: 0,
        points: 0,
        skipped: 0,
        faces: 0,
        failures: Vec::new(),
    };
    let mut shapes_done = 0;
    for sh in &shapes {
        if sh.scheme.unwrap_or(Scheme::CatmullClark) != Scheme::CatmullClark {
            continue;
        }
        if sh.creasing.is_some_and(|c| c != ffi_ref::Creasing::Uniform) {
            continue;
        }
        let mut o = OsdOptions::new(Scheme::CatmullClark, sh.boundary_or_default());
        if let Some(tw) = sh.triangles {
            o = o.with_triangles(tw);
        }
        let l0 = settle_level(&sh.soup);
        if l0 > 3 || sh.soup.num_faces() > 400 {
            continue;
        }
        let before = t.points;
        let _ = compare_dyadic(&sh.name, &sh.soup, &o, &[l0.max(1), l0 + 2], 1, &mut t);
        if t.points > before {
            shapes_done += 1;
        }
    }
    assert!(
        t.failures.is_empty(),
        "{} failures ({} points compared, {} skipped):\n{}",
        t.failures.len(),
        t.points,
        t.skipped,
        t.failures.join("\n")
    );
    eprintln!(
        "{shapes_done} shapes, {} faces ({} n-gon sub-faces), {} points, {} skipped",
        t.faces, t.ngon_subfaces, t.points, t.skipped
    );
    assert!(
        shapes_done >= 40 && t.points > 10_000,
        "{shapes_done} shapes, {} points",
        t.points
    );
    assert!(t.ngon_subfaces > 100, "{} n-gon sub-faces", t.ngon_subfaces);
}

/// Non-quad faces in Bfr's parameterisation (one unit-square sub-face per corner in tiles of
/// `udim` columns, `Bfr::Parameterization`): `evaluate(face, u, v)` at Bfr's own `(u, v)`
/// against `Bfr::Surface`. Every sub-face has the face point (valence `n`) as a corner, so
/// Bfr approximates there; the difference is printed and bounded by its approximation
/// error. Also: the grid is `n` blocks of `evaluate_subface`, and `evaluate` at Bfr's
/// `(u, v)` is `evaluate_subface` with derivatives scaled by 2.
#[test]
fn non_quad_faces_in_bfr_parameterisation() {
    let (mut points, mut worst, mut faces) = (0, 0.0f64, 0);
    let (mut diffs, mut worst_at) = (Vec::new(), String::new());
    let mut kinds: Vec<Vec<f64>> = vec![Vec::new(); 3];
    for (name, soup, o) in quad_shapes() {
        if soup.face_sizes.iter().all(|&n| n == 4) {
            continue;
        }
        let Ok(s) = surface(&soup, &o) else { continue };
        let mut at = Vec::new();
        for f in 0..soup.num_faces() {
            let n = soup.face_sizes[f] as usize;
            if n == 4 || !s.has_limit(f) {
                continue;
            }
            faces += 1;
            let udim = if n < 10 {
                2 + usize::from(n > 4)
            } else {
                1 + (n - 1).isqrt()
            };
            for sub in 0..n {
                for k in 0..5 {
                    let (a, b) = (
                        weyl(k + f + sub, 0.618_033_988_749_895),
                        weyl(k + 3 * f, 0.754_877_666_246_693),
                    );
                    let p = s
                        .evaluate(
                            f,
                            (sub % udim) as f64 + a / 2.0,
                            (sub / udim) as f64 + b / 2.0,
                        )
                        .unwrap();
                    // The sub-face coordinates as Bfr converts them: twice the offset in the tile.
                    let (u, v) = ((sub % udim) as f64 + a / 2.0, (sub / udim) as f64 + b / 2.0);
                    let (a, b) = (2.0 * (u - u.floor()), 2.0 * (v - v.floor()));
                    let q = s.evaluate_subface(f, sub, a, b).unwrap();
                    assert_eq!(p.position, q.position, "{name} face {f} sub-face {sub}");
                    if !p.irregular {
                        assert_eq!(p.du, q.du.map(|x| 2.0 * x), "{name} face {f}");
                    }
                }
            }
            // ffi-ref takes (u, v) in [0, 1]^2 only: all of sub-face 0 (both axes), the
            // t axis of sub-face 1 (u = 1) and the s axis of sub-face udim (v = 1).
            for k in 0..9 {
                let (a, b) = (
                    weyl(k + f, 0.618_033_988_749_895) / 2.0,
                    weyl(k + 3 * f, 0.754_877_666_246_693) / 2.0,
                );
                for (u, v) in [(a, b), (1.0, b), (a, 1.0)] {
                    at.push(ffi_ref::Location {
                        face: f as u32,
                        u,
                        v,
                    });
                }
            }
            let g = s.evaluate_grid(f, 5).unwrap();
            assert_eq!(g.len(), 25 * n);
            for sub in 0..n {
                for idx in [0, 7, 24] {
                    let (a, b) = ((idx % 5) as f64 / 4.0, (idx / 5) as f64 / 4.0);
                    assert_eq!(
                        g[sub * 25 + idx],
                        s.evaluate_subface(f, sub, a, b).unwrap(),
                        "{name} {f}"
                    );
                }
            }
            // Outside the sub-face tiles: a typed error.
            assert!(matches!(
                s.evaluate(f, udim as f64 + 0.25, 0.25),
                Err(EvalError::ParameterOutOfRange { .. })
            ));
        }
        // Interior valence-2 vertices: OpenSubdiv 3.5's Bfr crashes (SIGSEGV) on
        // catmark_val2_interior's n-gons and differs by 4e-2 at them elsewhere (its limit
        // there is not the limit, as `Limit`'s; the exceptions). The dyadic
        // comparison with `Limit` covers these shapes away from those vertices.
        if name.starts_with("catmark_val2") {
            continue;
        }
        let Ok(bfr) = ffi_ref::osd::bfr_eval(&soup, &o, &at) else {
            continue;
        };
        let scale = soup.scale();
        for (i, l) in at.iter().enumerate() {
            if !bfr.found[i] {
                continue;
            }
            let p = s.evaluate(l.face as usize, l.u, l.v).unwrap();
            let d = (0..3)
                .map(|k| (p.position[k] - bfr.points.positions[i][k]).abs())
                .fold(0.0, f64::max)
                / scale;
            if d > worst {
                worst_at = format!("{name} face {} ({}, {})", l.face, l.u, l.v);
            }
            worst = worst.max(d);
            diffs.push(d);
            kinds[usize::from(l.u == 1.0) + 2 * usize::from(l.v == 1.0)].push(d);
            points += 1;
        }
    }
    diffs.sort_by(f64::total_cmp);
    for k in &mut kinds {
        k.sort_by(f64::total_cmp);
        // Sub-face 0, the t axis of sub-face 1, the s axis of sub-face udim: each equal to
        // rounding at most points (a wrong orientation or layout moves all of them).
        assert!(
            k.len() > 500 && k[k.len() / 2] < 1e-14,
            "{} points, median {:e}",
            k.len(),
            k[k.len() / 2]
        );
    }
    let q = |x: f64| diffs[((diffs.len() - 1) as f64 * x) as usize];
    eprintln!(
        "n-gons: {faces} faces, {points} points against Bfr, position difference of the bounding box: median {:e}, 90% {:e}, largest {worst:e} at {worst_at}",
        q(0.5),
        q(0.9)
    );
    assert!(faces > 20 && points > 500, "{faces} faces, {points} points");
    // Most points lie on Bfr's regular sub-patches, exact there: equal to rounding, which
    // also pins the sub-face layout and orientation; the rest within Bfr's approximation.
    assert!(q(0.5) < 1e-14, "median {:e}", q(0.5));
    assert!(worst < 5e-2, "{worst:e} at {worst_at}");
}

#[test]
fn bad_parameters_are_typed_errors() {
    let cube = krpa_testkit::shapes::cube();
    let o = OsdOptions::catmull_clark(Boundary::EdgeOnly);
    let s = surface(&cube, &o).unwrap();
    assert_eq!(
        s.evaluate(6, 0.5, 0.5).unwrap_err(),
        EvalError::FaceOutOfRange { face: 6, faces: 6 }
    );
    for (u, v) in [
        (-0.1, 0.5),
        (0.5, 1.0001),
        (f64::NAN, 0.0),
        (0.0, f64::INFINITY),
    ] {
        assert!(matches!(
            s.evaluate(2, u, v),
            Err(EvalError::ParameterOutOfRange { face: 2, .. })
        ));
    }
    let mut holed = cube.clone();
    holed.holes = vec![3];
    let s = surface(&holed, &o).unwrap();
    assert_eq!(
        s.evaluate(3, 0.5, 0.5).unwrap_err(),
        EvalError::Hole { face: 3 }
    );
    assert!(s.evaluate(2, 0.5, 0.5).is_ok());
    // A grid under boundary none: its boundary faces have no limit surface.
    let grid = krpa_testkit::shapes::grid(3, 3);
    let s = surface(&grid, &OsdOptions::catmull_clark(Boundary::None)).unwrap();
    assert_eq!(
        s.evaluate(0, 0.5, 0.5).unwrap_err(),
        EvalError::NoLimit { face: 0 }
    );
    assert!(s.evaluate(4, 0.5, 0.5).is_ok());
}

/// A small deterministic sequence in [0, 1) (Weyl), for sample parameters.
fn weyl(k: usize, a: f64) -> f64 {
    (k as f64 * a).fract()
}

fn quad_shapes() -> Vec<(String, MeshSoup, OsdOptions)> {
    let shapes = data::osd_shapes().expect("osd-shapes");
    shapes
        .into_iter()
        .filter(|sh| sh.scheme.unwrap_or(Scheme::CatmullClark) == Scheme::CatmullClark)
        .filter(|sh| sh.creasing.is_none_or(|c| c == ffi_ref::Creasing::Uniform))
        .filter(|sh| sh.soup.num_faces() <= 200)
        .map(|sh| {
            let mut o = OsdOptions::new(Scheme::CatmullClark, sh.boundary_or_default());
            if let Some(tw) = sh.triangles {
                o = o.with_triangles(tw);
            }
            (sh.name, sh.soup, o)
        })
        .collect()
}

/// On regular faces `Bfr::Surface` is the same bicubic patch: points and first derivatives
/// to 1e-12 of the bounding box. On the other faces Bfr approximates near extraordinary
/// vertices (its regular patches around them are exact, its irregular ones Gregory-like
/// approximations); the largest difference there is printed.
#[test]
fn regular_faces_equal_bfr() {
    let (mut regular, mut irregular, mut worst_irregular) = (0, 0, 0.0f64);
    let mut failures = Vec::new();
    for (name, soup, o) in quad_shapes() {
        let Ok(s) = surface(&soup, &o) else { continue };
        let mut at = Vec::new();
        for f in 0..soup.num_faces() {
            if !s.has_limit(f) || s.num_subfaces(f) != 1 {
                continue;
            }
            for k in 0..9 {
                at.push(ffi_ref::Location {
                    face: f as u32,
                    u: weyl(k + f, 0.618_033_988_749_895),
                    v: weyl(k + 3 * f, 0.754_877_666_246_693),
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
        "Bfr: {regular} regular points equal; {irregular} irregular, largest position difference {worst_irregular:e}"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(regular > 1000, "{regular}");
}

fn edge_param(k: usize, tau: f64) -> (f64, f64) {
    match k {
        0 => (tau, 0.0),
        1 => (1.0, tau),
        2 => (1.0 - tau, 1.0),
        _ => (0.0, 1.0 - tau),
    }
}

/// Position and normal agree across every shared edge (evaluated from both faces; normals
/// only across smooth edges), derivatives match central differences, and the surface of an
/// affinely mapped mesh is the mapped surface.
#[test]
fn continuity_finite_differences_and_affine_invariance() {
    let (mut edges, mut fd, mut aff) = (0, 0, 0);
    let mut failures = Vec::new();
    for (name, soup, o) in quad_shapes().into_iter().step_by(3) {
        let Ok(s) = surface(&soup, &o) else { continue };
        let Ok(r) = common::refiner(&soup, &o, 0) else {
            continue;
        };
        let lev = r.level(0);
        let scale = soup.scale();
        let dist =
            |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max);
        for f in 0..lev.num_faces() {
            if !s.has_limit(f) || s.num_subfaces(f) != 1 {
                continue;
            }
            let fv = lev.face_vertices(f);
            for k in 0..4 {
                let (a, b) = (fv[k], fv[(k + 1) % 4]);
                let Some(e) = lev.find_edge(a, b) else {
                    continue;
                };
                let Some(&g) = lev.edge_faces(e).iter().find(|&&g| g as usize != f) else {
                    continue;
                };
                let g = g as usize;
                if lev.edge_faces(e).len() != 2 || !s.has_limit(g) || s.num_subfaces(g) != 1 {
                    continue;
                }
                let gv = lev.face_vertices(g);
                let Some(m) = (0..4).find(|&m| gv[m] == b && gv[(m + 1) % 4] == a) else {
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
                    // At a corner or crease vertex the surface has no tangent plane.
                    let vertex_smooth = !(p.irregular || q.irregular)
                        || lev.vertex_rule(a as usize) == krpa_scheme::Rule::Smooth;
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
                0.3 + 0.4 * weyl(f, 0.618),
                0.3 + 0.4 * weyl(f, 0.7548),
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
                if dist(*x, *y) > 1e-5 * scale.max(1.0) * 10.0 {
                    failures.push(format!("{name} face {f}: derivative {i} {x:?} vs {y:?}"));
                }
            }
            fd += 1;
        }
        // Affine invariance: x -> A x + t.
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
        for f in (0..lev.num_faces())
            .filter(|&f| s.has_limit(f) && s.num_subfaces(f) == 1)
            .take(20)
        {
            let (u, v) = (weyl(f + 1, 0.618), weyl(f + 2, 0.7548));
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

fn tagged(soup: MeshSoup) -> impl proptest::strategy::Strategy<Value = MeshSoup> {
    use proptest::prelude::*;
    let edges = soup.edges();
    let (ne, nv) = (edges.len(), soup.num_vertices());
    let sharpness = prop_oneof![Just(0.5f32), Just(1.0), Just(1.5), Just(2.0), Just(10.0)];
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
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 300, ..Default::default() })]
    /// Random quad meshes (cubes, tori, grids, fans, grids with holes, jittered) with random
    /// creases and corners (semi-sharp and infinite) under every boundary mode: equal to
    /// OpenSubdiv's `Limit` at the dyadic parameters of the first level past the decay.
    #[test]
    fn random_meshes_equal_osd_limit_at_dyadic_parameters(
        (soup, boundary) in proptest::prop_oneof![
            krpa_testkit::strategies::closed_quad_shape(),
            krpa_testkit::strategies::open_quad_shape(),
            krpa_testkit::strategies::grid_with_holes(),
        ]
        .prop_flat_map(tagged)
        .prop_flat_map(|s| (proptest::strategy::Just(s), 0usize..3))
    ) {
        let b = [Boundary::EdgeOnly, Boundary::EdgeAndCorner, Boundary::None][boundary];
        let o = OsdOptions::catmull_clark(b);
        let mut t = Tally { ngon_subfaces: 0, points: 0, skipped: 0, faces: 0, failures: Vec::new() };
        let l = settle_level(&soup).max(1);
        proptest::prop_assert!(compare_dyadic("random", &soup, &o, &[l], 1, &mut t), "rejected");
        proptest::prop_assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
        // Every face with a limit was compared at (2^l + 1)^2 points, less the exceptions.
        proptest::prop_assert!(t.points + t.skipped == t.faces * ((1 << l) + 1) * ((1 << l) + 1));
    }
}

/// The production meshes whose semi-sharp creases decay within two levels (Bigguy, Imrod,
/// Monsterfrog, T-Rex: untagged), every seventh face at level 2. ArmorGuy (sharpness 4),
/// Bishop, Car and Rook (6 to 7.9) would need OpenSubdiv's `Limit` at levels 5 to 9 of the
/// whole mesh and are left to the osd-shapes and random meshes, which have the same tags.
#[test]
fn production_meshes_equal_osd_limit_at_dyadic_parameters() {
    let mut t = Tally {
        ngon_subfaces: 0,
        points: 0,
        skipped: 0,
        faces: 0,
        failures: Vec::new(),
    };
    let mut done = Vec::new();
    for sh in data::production_meshes().expect("meshes") {
        if settle_level(&sh.soup) > 2 {
            continue;
        }
        let o = OsdOptions::new(Scheme::CatmullClark, sh.boundary_or_default());
        let l = settle_level(&sh.soup).max(2);
        if compare_dyadic(&sh.name, &sh.soup, &o, &[l], 7, &mut t) {
            done.push(sh.name.clone());
        }
    }
    eprintln!(
        "{done:?}: {} faces, {} points, {} skipped",
        t.faces, t.points, t.skipped
    );
    assert!(t.failures.is_empty(), "{}", t.failures.join("\n"));
    assert!(
        done.len() >= 4 && t.points > 20_000,
        "{done:?} {}",
        t.points
    );
}

/// Principal curvatures equal the normal curvature of the surface curves along the principal
/// directions, measured by second differences of positions. Towards an extraordinary vertex
/// the curvature scales by `lambda_4 / lambda_2^2` per level (eigenvalues from
/// `SubdivisionMatrix`): it decays at valence 3 (0.991 per level, so slowly that it first
/// rises) and grows without bound at valence 5 (1.124 per level). Measured at depths 3 to
/// 19; deeper, second derivatives lose two bits per level to rounding.
#[test]
fn curvature_against_second_differences_and_at_extraordinary_vertices() {
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut checked = 0;
    for (name, soup, o) in quad_shapes().into_iter().step_by(4) {
        let Ok(s) = surface(&soup, &o) else { continue };
        for f in (0..soup.num_faces())
            .filter(|&f| s.has_limit(f) && s.num_subfaces(f) == 1)
            .take(12)
        {
            let (u, v) = (0.3 + 0.4 * weyl(f, 0.618), 0.3 + 0.4 * weyl(f + 5, 0.7548));
            let p = s.evaluate(f, u, v).unwrap();
            let Some(c) = p.curvature() else { continue };
            assert!(
                (c.principal[0] * c.principal[1] - c.gaussian).abs()
                    <= 1e-9 * c.gaussian.abs().max(1.0)
            );
            assert!(
                (c.principal[0] + c.principal[1] - 2.0 * c.mean).abs()
                    <= 1e-9 * c.mean.abs().max(1.0)
            );
            let n = p.normal();
            for (k, d) in c.principal.iter().zip(c.directions) {
                // d = a du + b dv.
                let (e, ff, g) = (dot(p.du, p.du), dot(p.du, p.dv), dot(p.dv, p.dv));
                let (x, y) = (dot(d, p.du), dot(d, p.dv));
                let det = e * g - ff * ff;
                let (a, b) = ((g * x - ff * y) / det, (e * y - ff * x) / det);
                let h = 1e-4;
                let at = |t: f64| s.evaluate(f, u + a * t, v + b * t).unwrap().position;
                let (p0, p1, m1) = (at(0.0), at(h), at(-h));
                let c2: [f64; 3] =
                    core::array::from_fn(|i| (p1[i] - 2.0 * p0[i] + m1[i]) / (h * h));
                let speed2 = (a * a * e + 2.0 * a * b * ff + b * b * g).max(1e-300);
                let kn = dot(c2, n) / speed2;
                let tol = 1e-4 * (1.0 + k.abs()) * soup.scale().max(1.0);
                assert!((kn - k).abs() < tol, "{name} face {f}: {kn} vs {k}");
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked}");
    // The cube: every corner has valence 3. Along the diagonal towards corner 0 of face 0.
    let cube = krpa_testkit::shapes::cube();
    let s = surface(&cube, &OsdOptions::catmull_clark(Boundary::EdgeOnly)).unwrap();
    let h: Vec<f64> = (3..20)
        .step_by(2)
        .map(|k| {
            let t = 0.5f64.powi(k);
            let c = s.evaluate(0, t, 0.7 * t).unwrap().curvature().unwrap();
            c.principal[0].abs().max(c.principal[1].abs())
        })
        .collect();
    eprintln!("valence-3 largest principal curvature towards the corner: {h:?}");
    let rate = |n: usize| {
        let ev = krpa_subdiv::SubdivisionMatrix::new(
            krpa_scheme::SchemeKind::CatmullClark,
            krpa_subdiv::VertexConfig::Interior { valence: n },
        )
        .unwrap()
        .eigenvalues()
        .unwrap();
        (ev[3] / (ev[1] * ev[1])).powi(2)
    };
    // Two levels per sample: the ratio tends to (lambda_4 / lambda_2^2)^2 (0.982 at n = 3).
    let last = h[h.len() - 1] / h[h.len() - 2];
    assert!(
        last < 1.0 && (last - rate(3)).abs() < 0.01,
        "{last} vs {}: {h:?}",
        rate(3)
    );
    // A valence-5 vertex: five quads around a centre (a fan, closed off by a boundary ring
    // far away); the mean curvature grows towards the centre.
    let fan = krpa_testkit::shapes::fan(5, true);
    let mut bumped = fan.clone();
    for (i, p) in bumped.positions.iter_mut().enumerate() {
        p[2] += [0.3, -0.2, 0.5, 0.1, -0.4, 0.2, 0.0, 0.3, -0.1, 0.25, 0.15][i % 11];
    }
    let s = surface(&bumped, &OsdOptions::catmull_clark(Boundary::EdgeOnly)).unwrap();
    let centre = (0..bumped.num_faces())
        .find(|&f| s.has_limit(f))
        .expect("a face");
    let h: Vec<f64> = (3..20)
        .step_by(2)
        .map(|k| {
            let t = 0.5f64.powi(k);
            s.evaluate(centre, t, 0.7 * t)
                .unwrap()
                .curvature()
                .map_or(0.0, |c| c.principal[0].abs().max(c.principal[1].abs()))
        })
        .collect();
    eprintln!("valence-5 largest principal curvature towards the centre: {h:?}");
    assert!(h.windows(2).all(|w| w[1] > w[0]), "{h:?}");
    let last = h[h.len() - 1] / h[h.len() - 2];
    assert!(
        last > 1.0 && (last - rate(5)).abs() < 0.05,
        "{last} vs {}: {h:?}",
        rate(5)
    );
}

/// Tessellations of closed all-quad inputs are closed 2-manifolds (every edge in exactly
/// two quads, once each way) with the input's Euler characteristic; every vertex lies on
/// the surface at its recorded `(face, u, v)`.
#[test]
fn tessellations_of_closed_inputs_are_closed_manifolds() {
    let mut shapes: Vec<(String, MeshSoup)> = quad_shapes()
        .into_iter()
        .filter(|(_, s, _)| s.is_closed() && s.face_sizes.iter().all(|&n| n == 4))
        .map(|(n, s, _)| (n, s))
        .collect();
    shapes.push(("cube".into(), krpa_testkit::shapes::cube()));
    shapes.push(("torus".into(), krpa_testkit::shapes::quad_torus(5, 4)));
    let mut done = 0;
    for (name, soup) in shapes {
        let o = OsdOptions::catmull_clark(Boundary::EdgeOnly);
        let Ok(s) = surface(&soup, &o) else { continue };
        if (0..soup.num_faces()).any(|f| !s.has_limit(f) || s.num_subfaces(f) != 1) {
            continue;
        }
        for rate in [1, 3] {
            let t = s.tessellate(rate).unwrap();
            let mut edges = std::collections::HashMap::new();
            for q in &t.quads {
                for k in 0..4 {
                    *edges.entry((q[k], q[(k + 1) % 4])).or_insert(0) += 1;
                }
            }
            for (&(a, b), &c) in &edges {
                assert!(
                    c == 1 && edges.get(&(b, a)) == Some(&1),
                    "{name}: edge {a}-{b}"
                );
            }
            let chi = t.positions.len() as i64 - (edges.len() / 2) as i64 + t.quads.len() as i64;
            let e0 = soup.edges().len() as i64;
            let chi0 = soup.num_vertices() as i64 - e0 + soup.num_faces() as i64;
            assert_eq!(chi, chi0, "{name} rate {rate}");
            for (i, &(f, u, v)) in t.params.iter().enumerate() {
                assert_eq!(
                    s.evaluate(f as usize, u, v).unwrap().position,
                    t.positions[i]
                );
            }
        }
        done += 1;
    }
    assert!(done >= 5, "{done}");
}

/// The exported patches are the surface: krpa-patch's de Boor evaluation of each exported
/// `BSplineSurface` equals the evaluator (and so OpenSubdiv), and the irregular list holds
/// exactly the faces with a limit that are not regular.
#[test]
fn patch_export_equals_the_evaluator() {
    let mut compared = 0;
    for (name, soup, o) in quad_shapes() {
        let Ok(s) = surface(&soup, &o) else { continue };
        let e = s.regular_patches();
        let want: Vec<usize> = (0..soup.num_faces())
            .filter(|&f| s.has_limit(f) && !s.is_regular(f))
            .collect();
        assert_eq!(e.irregular, want, "{name}");
        assert_eq!(
            e.patches.len() + e.irregular.len(),
            (0..soup.num_faces()).filter(|&f| s.has_limit(f)).count()
        );
        for (f, b) in &e.patches {
            for k in 0..4 {
                let (u, v) = (weyl(k + f, 0.618), weyl(k + 2 * f, 0.7548));
                let p = s.evaluate(*f, u, v).unwrap().position;
                let q = b.point(u, v);
                let d = (0..3).map(|i| (p[i] - q[i]).abs()).fold(0.0, f64::max);
                assert!(d < 1e-13 * soup.scale().max(1.0), "{name} face {f}: {d:e}");
                compared += 1;
            }
        }
    }
    assert!(compared > 1000, "{compared}");
}

/// `evaluate_grid` shares the local refinement between the points of a face and gives the
/// same values as `evaluate`, bit for bit.
#[test]
fn grid_evaluation_equals_pointwise_evaluation() {
    let mut compared = 0;
    for (name, soup, o) in quad_shapes().into_iter().step_by(2) {
        let Ok(s) = surface(&soup, &o) else { continue };
        for f in (0..soup.num_faces()).filter(|&f| s.has_limit(f) && s.num_subfaces(f) == 1) {
            let g = s.evaluate_grid(f, 5).unwrap();
            for (n, p) in g.iter().enumerate() {
                let (u, v) = ((n % 5) as f64 / 4.0, (n / 5) as f64 / 4.0);
                assert_eq!(
                    *p,
                    s.evaluate(f, u, v).unwrap(),
                    "{name} face {f} ({u}, {v})"
                );
                compared += 1;
            }
        }
    }
    assert!(compared > 10_000, "{compared}");
}
