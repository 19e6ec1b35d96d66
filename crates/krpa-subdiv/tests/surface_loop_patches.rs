//! Patch export of the Loop limit surface (`LimitSurface::regular_patches` under
//! `SchemeKind::Loop`): every exported quartic Bezier triangle (krpa-tri's de Casteljau
//! evaluation) equals `LimitSurface::evaluate` at random barycentric `(u, v)` (Bfr's
//! parameterisation, the triangle at `(1 - u - v, u, v)`) to 1e-12 of the bounding box, with
//! its first derivatives; on the triangle osd-shapes it also equals OpenSubdiv's
//! `Bfr::Surface` (independent of krpa's evaluator); and the split into exported and
//! irregular faces is exactly `is_regular`.

mod common;

use ffi_ref::{Boundary, MeshSoup, OsdOptions, Scheme};
use krpa_subdiv::{LimitSurface, PatchExport};
use krpa_testkit::data;
use proptest::strategy::Strategy;

type P3 = [f64; 3];

use common::limit_surface as surface;

fn weyl(k: usize, a: f64) -> f64 {
    (k as f64 * a).fract()
}

/// A point of the closed triangle from two numbers in [0, 1).
fn inside(a: f64, b: f64) -> (f64, f64) {
    (a, (1.0 - a) * b)
}

fn dist(a: P3, b: P3) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

/// `(s, t)` on an exported triangle: position, d/ds, d/dt from krpa-tri. With `s` = the
/// weight of corner 1 and `t` of corner 2, `d/ds = D_(-1,1,0)` and `d/dt = D_(-1,0,1)`;
/// krpa-tri's `partials` gives `D_(1,0,-1)` and `D_(0,1,-1)`.
fn triangle_point(t: &krpa_tri::BezierTriangle<P3>, s: f64, tt: f64) -> [P3; 3] {
    let (p, bu, bv) = t.partials(1.0 - s - tt, s, tt);
    let ds = core::array::from_fn(|k| bv[k] - bu[k]);
    let dt = core::array::from_fn(|k| -bu[k]);
    [p, ds, dt]
}

/// Checks one surface's export; returns the number of points compared.
fn check_export(
    name: &str,
    s: &LimitSurface,
    soup: &MeshSoup,
    samples: usize,
    failures: &mut Vec<String>,
) -> usize {
    let e: PatchExport = s.regular_patches();
    let nf = soup.num_faces();
    let want: Vec<usize> = (0..nf)
        .filter(|&f| s.has_limit(f) && !s.is_regular(f))
        .collect();
    if e.irregular != want {
        failures.push(format!("{name}: irregular {:?} vs {want:?}", e.irregular));
    }
    let exported: Vec<usize> = e.triangles.iter().map(|(f, _)| *f).collect();
    let regular: Vec<usize> = (0..nf).filter(|&f| s.is_regular(f)).collect();
    if exported != regular || !e.patches.is_empty() {
        failures.push(format!(
            "{name}: exported {exported:?} vs regular {regular:?}"
        ));
    }
    let scale = soup.scale().max(1e-300);
    let mut compared = 0;
    for (f, t) in &e.triangles {
        for k in 0..samples {
            let (u, v) = inside(
                weyl(k + f, 0.618_033_988_749_895),
                weyl(k + 3 * f, 0.754_877_666_246_693),
            );
            let p = match s.evaluate(*f, u, v) {
                Ok(p) => p,
                Err(err) => {
                    failures.push(format!("{name} face {f}: {err}"));
                    continue;
                }
            };
            let [q, qs, qt] = triangle_point(t, u, v);
            let d = dist(p.position, q).max(dist(p.du, qs)).max(dist(p.dv, qt)) / scale;
            if d > 1e-12 && failures.len() < 40 {
                failures.push(format!("{name} face {f} ({u}, {v}): {d:e}"));
            }
            compared += 1;
        }
    }
    compared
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

/// Every triangle osd-shape of Loop: the export equals the evaluator, and on the exported
/// faces krpa-tri's evaluation equals OpenSubdiv's `Bfr::Surface` (points and first
/// derivatives, 1e-12 of the box).
#[test]
fn osd_shapes_export_equals_the_evaluator_and_bfr() {
    let (mut failures, mut compared, mut with_patches, mut bfr_points) = (Vec::new(), 0, 0, 0);
    for (name, soup, o) in loop_shapes() {
        let Ok(s) = surface(&soup, &o) else { continue };
        compared += check_export(&name, &s, &soup, 12, &mut failures);
        let e = s.regular_patches();
        if e.triangles.is_empty() {
            continue;
        }
        with_patches += 1;
        let at: Vec<ffi_ref::Location> = e
            .triangles
            .iter()
            .flat_map(|(f, _)| {
                (0..6).map(move |k| {
                    let (u, v) = inside(
                        weyl(5 * k + f, 0.414_213_562),
                        weyl(k + 7 * f, 0.302_775_637),
                    );
                    ffi_ref::Location {
                        face: *f as u32,
                        u,
                        v,
                    }
                })
            })
            .collect();
        let Ok(bfr) = ffi_ref::osd::bfr_eval(&soup, &o, &at) else {
            continue;
        };
        let tri: std::collections::HashMap<usize, &krpa_tri::BezierTriangle<P3>> =
            e.triangles.iter().map(|(f, t)| (*f, t)).collect();
        let scale = soup.scale().max(1e-300);
        for (i, l) in at.iter().enumerate() {
            if !bfr.found[i] {
                continue;
            }
            let [q, qs, qt] = triangle_point(tri[&(l.face as usize)], l.u, l.v);
            let b = &bfr.points;
            let d = dist(q, b.positions[i])
                .max(dist(qs, b.du[i]))
                .max(dist(qt, b.dv[i]))
                / scale;
            if d > 1e-12 {
                failures.push(format!(
                    "{name} Bfr face {} ({}, {}): {d:e}",
                    l.face, l.u, l.v
                ));
            }
            bfr_points += 1;
        }
    }
    eprintln!("{with_patches} shapes with patches, {compared} points, {bfr_points} against Bfr");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        with_patches >= 8 && compared > 1500 && bfr_points > 700,
        "{with_patches} {compared} {bfr_points}"
    );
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

/// A production mesh: triangulated T-Rex (its creases kept) and a regular triangle torus
/// (every face exported).
#[test]
fn production_mesh_and_regular_torus() {
    let mut failures = Vec::new();
    let sh = data::production_meshes()
        .expect("meshes")
        .into_iter()
        .find(|sh| sh.name.contains("T-Rex"))
        .expect("T-Rex");
    let soup = triangulated(&sh.soup);
    let o = OsdOptions::new(Scheme::Loop, sh.boundary_or_default());
    let s = surface(&soup, &o).expect("T-Rex surface");
    let n = check_export(&sh.name, &s, &soup, 2, &mut failures);
    let torus = krpa_testkit::shapes::tri_torus(12, 8);
    let ot = OsdOptions::loop_scheme(Boundary::EdgeOnly);
    let st = surface(&torus, &ot).expect("torus");
    let m = check_export("torus", &st, &torus, 4, &mut failures);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(st.regular_patches().triangles.len(), torus.num_faces());
    assert!(n > 1000 && m == 4 * torus.num_faces(), "{n} {m}");
}

fn tagged(soup: MeshSoup) -> impl Strategy<Value = MeshSoup> {
    use proptest::prelude::*;
    let edges = soup.edges();
    let (ne, nv, nf) = (edges.len(), soup.num_vertices(), soup.num_faces());
    let sharpness = prop_oneof![Just(0.5f32), Just(1.0), Just(2.0), Just(10.0)];
    (
        proptest::collection::vec((0..ne.max(1), sharpness.clone()), 0..=ne.min(6)),
        proptest::collection::vec((0..nv.max(1), sharpness), 0..=nv.min(2)),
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
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 256, ..Default::default() })]
    /// Random triangle meshes (closed and open, jittered) with random creases, corners and
    /// holes under every boundary mode: the export equals the evaluator and the split is
    /// `is_regular`.
    #[test]
    fn random_meshes_export_equals_the_evaluator(
        (soup, boundary) in proptest::prop_oneof![
            krpa_testkit::strategies::closed_tri_shape(),
            krpa_testkit::strategies::open_tri_shape(),
        ]
        .prop_flat_map(tagged)
        .prop_flat_map(|s| (proptest::strategy::Just(s), 0usize..3))
    ) {
        let b = [Boundary::EdgeOnly, Boundary::EdgeAndCorner, Boundary::None][boundary];
        let o = OsdOptions::loop_scheme(b);
        let Ok(s) = surface(&soup, &o) else { return Ok(()) };
        let mut failures = Vec::new();
        check_export("random", &s, &soup, 4, &mut failures);
        proptest::prop_assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
}
