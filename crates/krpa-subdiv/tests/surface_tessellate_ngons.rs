//! Tessellation of Catmull-Clark faces that are not quads (`LimitSurface::tessellate`):
//! Bfr's sub-faces, `(rate / 2)^2` quads each, welded with the neighbouring faces. Closed
//! inputs with triangles, pentagons and larger faces give closed, consistently oriented
//! 2-manifolds with the input's Euler characteristic; every vertex is the surface at its
//! recorded `(face, u, v)` (Bfr's parameters of the face) to 1e-12 of the bounding box,
//! and every point of the faces' `evaluate_grid` blocks is a vertex;
//! an odd rate on a mesh with non-quads is a typed error naming the face.

mod common;

use ffi_ref::{Boundary, MeshSoup, OsdOptions, Scheme};
use krpa_subdiv::EvalError;
use krpa_testkit::data;

use common::limit_surface as surface;

fn shapes() -> Vec<(String, MeshSoup, OsdOptions)> {
    use krpa_testkit::shapes;
    let o = OsdOptions::catmull_clark(Boundary::EdgeOnly);
    let mut out: Vec<(String, MeshSoup, OsdOptions)> = vec![
        ("tetrahedron".into(), shapes::tetrahedron(), o),
        ("octahedron".into(), shapes::octahedron(), o),
        ("pyramid 5".into(), shapes::pyramid(5), o),
        ("prism 6".into(), shapes::prism(6), o),
        ("prism 3".into(), shapes::prism(3), o),
    ];
    for sh in data::osd_shapes().expect("osd-shapes") {
        let closed = sh.soup.is_closed() && sh.soup.manifold_defect().is_none();
        let ngons = sh.soup.face_sizes.iter().any(|&n| n != 4);
        if sh.scheme.unwrap_or(Scheme::CatmullClark) == Scheme::CatmullClark
            && closed
            && ngons
            && sh.soup.num_faces() <= 300
        {
            let mut o = OsdOptions::new(Scheme::CatmullClark, sh.boundary_or_default());
            if let Some(tw) = sh.triangles {
                o = o.with_triangles(tw);
            }
            out.push((sh.name, sh.soup, o));
        }
    }
    out
}

#[test]
fn closed_inputs_with_ngons_give_closed_manifolds() {
    let mut done = 0;
    let mut points = 0;
    for (name, soup, o) in shapes() {
        let Ok(s) = surface(&soup, &o) else { continue };
        if (0..soup.num_faces()).any(|f| !s.has_limit(f)) {
            continue;
        }
        for rate in [2, 4] {
            let t = s.tessellate(rate).unwrap_or_else(|e| panic!("{name}: {e}"));
            let mut edges = std::collections::HashMap::new();
            for q in &t.quads {
                for k in 0..4 {
                    *edges.entry((q[k], q[(k + 1) % 4])).or_insert(0) += 1;
                }
            }
            for (&(a, b), &c) in &edges {
                assert!(
                    c == 1 && edges.get(&(b, a)) == Some(&1),
                    "{name} rate {rate}: edge {a}-{b}"
                );
            }
            let chi = t.positions.len() as i64 - (edges.len() / 2) as i64 + t.quads.len() as i64;
            let chi0 =
                soup.num_vertices() as i64 - soup.edges().len() as i64 + soup.num_faces() as i64;
            assert_eq!(chi, chi0, "{name} rate {rate}");
            // Quad count: rate^2 per quad, n (rate / 2)^2 per n-gon.
            let want: usize = soup
                .face_sizes
                .iter()
                .map(|&n| {
                    if n == 4 {
                        rate * rate
                    } else {
                        n as usize * (rate / 2) * (rate / 2)
                    }
                })
                .sum();
            assert_eq!(t.quads.len(), want, "{name} rate {rate}");
            let scale = soup.scale();
            // Every point of the faces' own grids (`evaluate_grid`: one block per sub-face
            // of an n-gon, K = rate / 2 + 1) is a vertex of the tessellation, so no shared
            // vertex sits at another place of the face than its grid point.
            let q = 1e-9 * scale;
            let key = |p: [f64; 3]| p.map(|x| (x / q).round() as i64);
            let mut cells: std::collections::HashMap<[i64; 3], Vec<usize>> = Default::default();
            for (i, &p) in t.positions.iter().enumerate() {
                cells.entry(key(p)).or_default().push(i);
            }
            for f in 0..soup.num_faces() {
                let k = if soup.face_sizes[f] == 4 {
                    rate + 1
                } else {
                    rate / 2 + 1
                };
                for g in s.evaluate_grid(f, k).unwrap() {
                    let c = key(g.position);
                    let found = (0..27).any(|m| {
                        let d = [m % 3, (m / 3) % 3, m / 9].map(|x| x as i64 - 1);
                        cells
                            .get(&[c[0] + d[0], c[1] + d[1], c[2] + d[2]])
                            .is_some_and(|ids| {
                                ids.iter().any(|&i| {
                                    let p = t.positions[i];
                                    (0..3).all(|a| (p[a] - g.position[a]).abs() <= 1e-12 * scale)
                                })
                            })
                    });
                    assert!(
                        found,
                        "{name} rate {rate} face {f}: grid point {:?} missing",
                        g.position
                    );
                }
            }
            for (i, &(f, u, v)) in t.params.iter().enumerate() {
                let p = s.evaluate(f as usize, u, v).unwrap().position;
                let q = t.positions[i];
                let d = (0..3).map(|k| (p[k] - q[k]).abs()).fold(0.0, f64::max);
                assert!(
                    d <= 1e-12 * scale,
                    "{name} vertex {i} ({f}, {u}, {v}): {d:e}"
                );
                points += 1;
            }
        }
        done += 1;
    }
    eprintln!("{done} closed shapes with non-quads, {points} vertices checked");
    assert!(done >= 8, "{done}");
}

#[test]
fn odd_rate_on_ngons_is_a_typed_error() {
    let soup = krpa_testkit::shapes::pyramid(4);
    let s = surface(&soup, &OsdOptions::catmull_clark(Boundary::EdgeOnly)).unwrap();
    let f = (0..soup.num_faces())
        .find(|&f| soup.face_sizes[f] != 4)
        .unwrap();
    assert!(matches!(
        s.tessellate(3),
        Err(EvalError::Unsupported { face, .. }) if face == f
    ));
    // The tolerance picks an even rate when there are non-quads.
    let r = s.rate_for_tolerance(1e9).unwrap();
    assert_eq!(r, 2);
    assert!(s.tessellate(r).is_ok());
}
