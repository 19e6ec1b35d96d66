//! Tessellation at per-edge rates from a chordal tolerance
//! (`LimitSurface::edge_rates`, `LimitSurface::tessellate_tolerance`): on the closed
//! all-quad Catmull-Clark osd-shapes (creases, corners, extraordinary vertices), at two
//! tolerances, the output is a closed, consistently oriented 2-manifold with the input's
//! Euler characteristic although the edge rates differ within faces; every vertex is the
//! exact surface at its recorded `(face, u, v)` (bit for bit); the limit curve of every
//! base edge lies within the tolerance of its chords at every segment middle, checked both
//! per edge from the rates and on the output's own edges along base edges; a smaller
//! tolerance never gives a coarser edge; bad tolerances and caps are typed errors.

mod common;

use ffi_ref::{MeshSoup, OsdOptions, Scheme};
use krpa_subdiv::{EvalError, LimitSurface};
use krpa_testkit::data;

use common::limit_surface as surface;

const MAX_RATE: usize = 32;

fn shapes() -> Vec<(String, MeshSoup, LimitSurface)> {
    let mut out = Vec::new();
    for sh in data::osd_shapes().expect("osd-shapes") {
        let closed = sh.soup.is_closed() && sh.soup.manifold_defect().is_none();
        if sh.scheme.unwrap_or(Scheme::CatmullClark) != Scheme::CatmullClark
            || !closed
            || sh.soup.face_sizes.iter().any(|&n| n != 4)
            || sh.soup.num_faces() > 300
        {
            continue;
        }
        let o = OsdOptions::new(Scheme::CatmullClark, sh.boundary_or_default());
        let Ok(s) = surface(&sh.soup, &o) else {
            continue;
        };
        if (0..sh.soup.num_faces()).any(|f| !s.has_limit(f)) {
            continue;
        }
        out.push((sh.name, sh.soup, s));
    }
    out
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt()
}

#[test]
fn closed_watertight_exact_and_within_tolerance() {
    let (mut done, mut mixed_faces, mut segments, mut vertices) = (0, 0, 0, 0);
    for (name, soup, s) in shapes() {
        let scale = soup.scale();
        for tol in [1e-2 * scale, 2e-3 * scale] {
            let rates = s.edge_rates(tol, MAX_RATE).unwrap();
            let t = s
                .tessellate_tolerance(tol, MAX_RATE)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            // Closed, oriented 2-manifold: every directed edge once, its reverse once.
            let mut edges = std::collections::HashMap::new();
            let faces = t.quads.iter().map(|q| q.as_slice());
            for f in faces.chain(t.triangles.iter().map(|q| q.as_slice())) {
                for k in 0..f.len() {
                    *edges.entry((f[k], f[(k + 1) % f.len()])).or_insert(0) += 1;
                }
            }
            for (&(a, b), &c) in &edges {
                assert!(
                    c == 1 && edges.get(&(b, a)) == Some(&1),
                    "{name} tol {tol}: edge {a}-{b}"
                );
            }
            let nf = (t.quads.len() + t.triangles.len()) as i64;
            let chi = t.positions.len() as i64 - (edges.len() / 2) as i64 + nf;
            let chi0 =
                soup.num_vertices() as i64 - soup.edges().len() as i64 + soup.num_faces() as i64;
            assert_eq!(chi, chi0, "{name} tol {tol}");
            // Every vertex is used.
            let mut used = vec![false; t.positions.len()];
            for &(a, _) in edges.keys() {
                used[a as usize] = true;
            }
            assert!(used.iter().all(|&u| u), "{name}: an unused vertex");
            // Exact: the recorded parameters give the positions bit for bit.
            for (i, &(f, u, v)) in t.params.iter().enumerate() {
                let p = s.evaluate(f as usize, u, v).unwrap().position;
                assert_eq!(p, t.positions[i], "{name} vertex {i} ({f}, {u}, {v})");
                vertices += 1;
            }
            // Per edge: the chordal error at its rate, sampled again here.
            for (f, rf) in rates.iter().enumerate() {
                if rf.iter().any(|&r| r != rf[0]) {
                    mixed_faces += 1;
                }
                for (k, &r) in rf.iter().enumerate() {
                    let at = |x: f64| {
                        let (u, v) = match k {
                            0 => (x, 0.0),
                            1 => (1.0, x),
                            2 => (1.0 - x, 1.0),
                            _ => (0.0, 1.0 - x),
                        };
                        s.evaluate(f, u, v).unwrap().position
                    };
                    for i in 0..r {
                        let (a, b) = (at(i as f64 / r as f64), at((i + 1) as f64 / r as f64));
                        let m = at((i as f64 + 0.5) / r as f64);
                        let e = dist(m, [0, 1, 2].map(|c| 0.5 * (a[c] + b[c])));
                        assert!(
                            r == MAX_RATE || e <= tol * (1.0 + 1e-9),
                            "{name} face {f} edge {k} rate {r}: {e:e} > {tol:e}"
                        );
                    }
                }
            }
            // On the output: every segment whose ends lie on one side of one face's square.
            for &(a, b) in edges.keys().filter(|k| k.0 < k.1) {
                let (fa, ua, va) = t.params[a as usize];
                let (fb, ub, vb) = t.params[b as usize];
                let side = (ua == ub && (ua == 0.0 || ua == 1.0))
                    || (va == vb && (va == 0.0 || va == 1.0));
                if fa != fb || !side {
                    continue;
                }
                let m = s
                    .evaluate(fa as usize, 0.5 * (ua + ub), 0.5 * (va + vb))
                    .unwrap()
                    .position;
                let (pa, pb) = (t.positions[a as usize], t.positions[b as usize]);
                let e = dist(m, [0, 1, 2].map(|c| 0.5 * (pa[c] + pb[c])));
                let capped = rates[fa as usize].contains(&MAX_RATE);
                assert!(
                    capped || e <= tol * (1.0 + 1e-9),
                    "{name} segment {a}-{b}: {e:e} > {tol:e}"
                );
                segments += 1;
            }
        }
        done += 1;
    }
    eprintln!(
        "{done} shapes, {mixed_faces} faces with differing edge rates, {vertices} vertices, \
         {segments} boundary segments checked"
    );
    assert!(done >= 5, "{done}");
    assert!(mixed_faces >= 50, "{mixed_faces}");
}

#[test]
fn smaller_tolerance_is_never_coarser() {
    let mut edges = 0;
    for (name, soup, s) in shapes() {
        let scale = soup.scale();
        let mut prev = s.edge_rates(0.05 * scale, 64).unwrap();
        for tol in [2e-2, 1e-2, 3e-3, 1e-3] {
            let r = s.edge_rates(tol * scale, 64).unwrap();
            for (a, b) in prev.iter().flatten().zip(r.iter().flatten()) {
                assert!(b >= a, "{name} tol {tol}: {b} < {a}");
                edges += 1;
            }
            prev = r;
        }
    }
    assert!(edges > 1000, "{edges}");
}

#[test]
fn shared_edges_have_one_rate() {
    for (name, soup, s) in shapes() {
        let rates = s.edge_rates(3e-3 * soup.scale(), MAX_RATE).unwrap();
        let mut seen = std::collections::HashMap::new();
        let mut at = 0;
        for (f, &n) in soup.face_sizes.iter().enumerate() {
            let c = &soup.face_indices[at..at + n as usize];
            at += n as usize;
            for k in 0..c.len() {
                let (a, b) = (c[k], c[(k + 1) % c.len()]);
                let r = *seen.entry((a.min(b), a.max(b))).or_insert(rates[f][k]);
                assert_eq!(r, rates[f][k], "{name} face {f} edge {k}");
            }
        }
    }
}

#[test]
fn bad_tolerances_and_caps_are_typed_errors() {
    let (_, soup, s) = shapes().into_iter().next().expect("a shape");
    let scale = soup.scale();
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(
                s.tessellate_tolerance(tol, 8),
                Err(EvalError::Unsupported { what, .. }) if what.contains("tolerance")
            ),
            "{tol}"
        );
    }
    for cap in [0, krpa_subdiv::MAX_EDGE_RATE + 1, usize::MAX] {
        assert!(
            matches!(
                s.edge_rates(1e-2 * scale, cap),
                Err(EvalError::Unsupported { what, .. }) if what.contains("maximum edge rate")
            ),
            "{cap}"
        );
    }
    // Non-quads are named.
    let pyr = krpa_testkit::shapes::pyramid(4);
    let o = OsdOptions::catmull_clark(ffi_ref::Boundary::EdgeOnly);
    let p = surface(&pyr, &o).unwrap();
    let tri = pyr.face_sizes.iter().position(|&n| n == 3).unwrap();
    assert!(matches!(
        p.edge_rates(0.01, 8),
        Err(EvalError::Unsupported { face, .. }) if face == tri
    ));
}
