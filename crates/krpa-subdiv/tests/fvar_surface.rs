//! Face-varying evaluation at `(face, u, v)` ([`FaceVaryingSurface`]) against OpenSubdiv
//! 3.5's Bfr (`Bfr::RefinerSurfaceFactory::InitFaceVaryingSurface` + `Surface::Evaluate`,
//! through `ffi_ref::fvar::bfr_eval`): every osd-shape with `vt` and the meshes-uv meshes
//! under each of the six modes, with the shapes' own scheme and tags, on a grid of
//! parameters per face (25 per quad sub-face, 15 per triangle). Where the channel's
//! face is a regular patch (Bfr is exact there), or the mode is linear, values and first
//! derivatives agree to 1e-12 of the UV bounding box; elsewhere Bfr approximates (Gregory
//! patches over its local refinement) and the largest difference is reported. Random
//! seamed meshes by proptest; the laws of face-varying data.

mod common;

use common::fvar::{diagonal, obj_uvs, osd_mode, own_options, seamed_channel, seamed_mesh};
use ffi_ref::fvar::{self as osd_fvar};
use ffi_ref::{Location, OsdOptions, Scheme};
use krpa_scheme::{FVarLinearInterpolation as Mode, SchemeKind};
use krpa_subdiv::{
    EvalError, FVarChannel, FaceVaryingSurface, LimitSurface, SubdivError, TopologyDescriptor,
};
use krpa_testkit::{MeshSoup, data};
use proptest::prelude::*;

/// One face-edge: (face, corner, face size, first corner index).
type FaceEdge = (usize, usize, usize, usize);

/// Bfr's tile width of an `n`-gon's sub-faces.
fn udim(n: usize) -> usize {
    if n < 5 {
        2
    } else if n < 10 {
        3
    } else {
        1 + ((n - 1) as f64).sqrt() as usize
    }
}

/// The sample locations of every face: a 5 x 5 grid per quad (per sub-face of other
/// Catmull-Clark faces, in Bfr's tile coordinates), the 15 points `i + j <= 4` of Loop's
/// triangles.
fn locations(soup: &MeshSoup, scheme: Scheme) -> Vec<Location> {
    let mut at = Vec::new();
    for (f, &n) in soup.face_sizes.iter().enumerate() {
        let face = f as u32;
        let n = n as usize;
        if scheme == Scheme::Loop {
            for j in 0..5 {
                for i in 0..5 - j {
                    at.push(Location {
                        face,
                        u: i as f64 / 4.0,
                        v: j as f64 / 4.0,
                    });
                }
            }
        } else if n == 4 {
            for j in 0..5 {
                for i in 0..5 {
                    at.push(Location {
                        face,
                        u: i as f64 / 4.0,
                        v: j as f64 / 4.0,
                    });
                }
            }
        } else {
            let w = udim(n);
            for k in 0..n {
                let (ti, tj) = ((k % w) as f64, (k / w) as f64);
                for j in 0..5 {
                    for i in 0..5 {
                        at.push(Location {
                            face,
                            u: ti + i as f64 / 8.0,
                            v: tj + j as f64 / 8.0,
                        });
                    }
                }
            }
        }
    }
    at
}

fn descriptor_parts(soup: &MeshSoup) -> (Vec<[u32; 2]>, Vec<f32>, Vec<u32>, Vec<f32>) {
    (
        soup.creases.iter().map(|c| [c.0, c.1]).collect(),
        soup.creases.iter().map(|c| c.2).collect(),
        soup.corners.iter().map(|c| c.0).collect(),
        soup.corners.iter().map(|c| c.1).collect(),
    )
}

fn surface(
    soup: &MeshSoup,
    o: &OsdOptions,
    uv: &[[f64; 2]],
    idx: &[u32],
    mode: Mode,
) -> Result<FaceVaryingSurface, EvalError> {
    let (cr, cs, co, ks) = descriptor_parts(soup);
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&cr, &cs)
        .with_corners(&co, &ks)
        .with_holes(&soup.holes);
    let c = FVarChannel::new(uv.len(), idx.to_vec())?;
    let values: Vec<[f64; 3]> = uv.iter().map(|p| [p[0], p[1], 0.0]).collect();
    FaceVaryingSurface::new(
        common::kind(o.scheme),
        common::options(o),
        &d,
        &c,
        mode,
        &values,
    )
}

/// How one comparison came out.
#[derive(Debug, Default, Clone, Copy)]
struct Outcome {
    /// Points compared to 1e-12 (regular faces, linear modes).
    exact: usize,
    /// Points on faces where Bfr approximates.
    approximate: usize,
    /// The largest value difference there, relative to the UV box.
    worst: f64,
}

/// Compares krpa's face-varying surface with Bfr's at the sample locations; `Ok(None)` when
/// OpenSubdiv refuses the input (non-manifold soups, topology it rejects).
fn compare(
    name: &str,
    soup: &MeshSoup,
    o: &OsdOptions,
    uv: &[[f64; 2]],
    idx: &[u32],
    mode: Mode,
) -> Result<Option<Outcome>, String> {
    let ch = osd_fvar::FVarChannel {
        mode: osd_mode(mode),
        values: uv.to_vec(),
        indices: idx.to_vec(),
    };
    let at = locations(soup, o.scheme);
    let bfr = match osd_fvar::bfr_eval(soup, o, &ch, &at) {
        Ok(b) => b,
        Err(ffi_ref::FfiError::Rejected { .. }) => return Ok(None),
        Err(e) => return Err(format!("{name}: oracle failed: {e}")),
    };
    let s = surface(soup, o, uv, idx, mode).map_err(|e| format!("{name} {mode:?}: krpa: {e}"))?;
    let scale = diagonal(uv);
    let mut out = Outcome::default();
    let mut failures = Vec::new();
    for (i, l) in at.iter().enumerate() {
        let face = l.face as usize;
        let ours = s.evaluate(face, l.u, l.v);
        if !bfr.found[i] {
            if ours.is_ok() {
                // Bfr has no surface here (a hole, no vertex limit); krpa must agree.
                return Err(format!(
                    "{name} {mode:?}: face {face} evaluates, Bfr has none"
                ));
            }
            continue;
        }
        let p = ours.map_err(|e| format!("{name} {mode:?} face {face}: {e}"))?;
        let d = |a: [f64; 3], b: [f64; 3]| {
            (0..2).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max) / scale
        };
        let b = &bfr.points;
        let dp = d(p.position, b.positions[i]);
        let exact = s.is_linear() || s.channel_surface().is_some_and(|c| c.is_regular(face));
        if exact {
            out.exact += 1;
            let e = dp.max(d(p.du, b.du[i])).max(d(p.dv, b.dv[i]));
            if e > 1e-12 {
                failures.push(format!("face {face} ({}, {}): {e:e}", l.u, l.v));
            }
        } else {
            out.approximate += 1;
            out.worst = out.worst.max(dp);
        }
    }
    if !failures.is_empty() {
        return Err(format!(
            "{name} {mode:?}: {} regular points differ, first {}",
            failures.len(),
            failures[..failures.len().min(3)].join("; ")
        ));
    }
    Ok(Some(out))
}

#[test]
fn osd_shapes_with_uvs_every_mode_equal_bfr() {
    let mut failures = Vec::new();
    let (mut shapes, mut runs, mut rejected) = (0, 0, 0);
    let mut total = Outcome::default();
    for s in data::osd_shapes().expect("osd-shapes") {
        let text = std::fs::read_to_string(data::data_path(&format!("osd-shapes/{}.obj", s.name)))
            .expect("shape file");
        let Some((uv, idx)) = obj_uvs(&text) else {
            continue;
        };
        if idx.len() != s.soup.face_indices.len() {
            continue;
        }
        shapes += 1;
        let o = own_options(&s);
        for mode in Mode::ALL {
            if std::env::var_os("KRPA_TRACE").is_some() {
                eprintln!("{} {mode:?}", s.name);
            }
            match compare(&s.name, &s.soup, &o, &uv, &idx, mode) {
                Ok(Some(out)) => {
                    runs += 1;
                    total.exact += out.exact;
                    total.approximate += out.approximate;
                    total.worst = total.worst.max(out.worst);
                }
                Ok(None) => rejected += 1,
                Err(e) => failures.push(e),
            }
        }
    }
    eprintln!(
        "{shapes} shapes, {runs} runs ({rejected} refused by Bfr): {} points to 1e-12, {} where Bfr approximates (largest difference {:e} of the UV box)",
        total.exact, total.approximate, total.worst
    );
    assert!(
        failures.is_empty(),
        "{} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert_eq!(shapes, 109);
    assert_eq!(runs + rejected, 6 * shapes);
    assert!(runs >= 6 * 90, "{runs}");
    assert!(total.exact > 50_000, "{total:?}");
}

#[test]
fn uv_meshes_every_mode_equal_bfr() {
    let mut failures = Vec::new();
    let mut total = Outcome::default();
    let meshes = data::uv_meshes().expect("meshes-uv");
    let mut runs = 0;
    for s in &meshes {
        let text = std::fs::read_to_string(data::data_path(&format!("meshes-uv/{}.obj", s.name)))
            .expect("mesh file");
        let (uv, idx) = obj_uvs(&text).expect("uvs");
        let o = own_options(s);
        for mode in Mode::ALL {
            match compare(&s.name, &s.soup, &o, &uv, &idx, mode) {
                Ok(Some(out)) => {
                    runs += 1;
                    total.exact += out.exact;
                    total.approximate += out.approximate;
                    total.worst = total.worst.max(out.worst);
                }
                Ok(None) => failures.push(format!("{}: refused by Bfr", s.name)),
                Err(e) => failures.push(e),
            }
        }
    }
    eprintln!(
        "{runs} runs: {} points to 1e-12, {} where Bfr approximates (largest difference {:e} of the UV box)",
        total.exact, total.approximate, total.worst
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(runs, 18);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]
    /// Random meshes (n-gons, boundaries, holes, random creases and sharp vertices, every
    /// boundary mode, both crease methods, Catmull-Clark, Loop and bilinear) with random
    /// seams under a random mode: equal to Bfr on regular channel faces and linear modes.
    #[test]
    fn random_seams_equal_bfr(
        ((soup, _k, cuts, seed), o, mode) in seamed_mesh().prop_flat_map(|m| {
            let k = m.1;
            (Just(m), common::any_options(k), 0usize..6)
        })
    ) {
        let (uv, idx) = seamed_channel(&soup, &cuts, seed);
        let out = compare("random", &soup, &o, &uv, &idx, Mode::ALL[mode]);
        prop_assert!(out.is_ok(), "{:?}", out);
    }

    /// A constant channel evaluates to that constant with zero derivatives, whatever the
    /// seams (every face-vertex its own value, all equal) and the mode.
    #[test]
    fn constant_channel_is_constant(
        ((soup, _k, _cuts, _seed), o, mode, c) in seamed_mesh().prop_flat_map(|m| {
            let k = m.1;
            (Just(m), common::any_options(k), 0usize..6, -10.0f64..10.0)
        })
    ) {
        let n = soup.face_indices.len();
        let idx: Vec<u32> = (0..n as u32).collect();
        let uv = vec![[c, 2.0 * c]; n];
        let Ok(s) = surface(&soup, &o, &uv, &idx, Mode::ALL[mode]) else {
            return Ok(());
        };
        for l in locations(&soup, o.scheme) {
            let Ok(p) = s.evaluate(l.face as usize, l.u, l.v) else { continue };
            let tol = 1e-12 * c.abs().max(1.0);
            prop_assert!((p.position[0] - c).abs() <= tol && (p.position[1] - 2.0 * c).abs() <= tol, "{p:?}");
            prop_assert!(p.du.iter().chain(&p.dv).all(|x| x.abs() <= 1e-10), "{p:?}");
        }
    }
}

/// With no seams and a smooth mode, the face-varying surface is the vertex limit surface of
/// the same values (the channel topology is the vertex topology), on every Catmull-Clark
/// and Loop osd-shape: values and derivatives to 1e-12 at every sample.
#[test]
fn without_seams_equals_vertex_evaluation() {
    let mut checked = 0;
    for s in data::osd_shapes().expect("osd-shapes") {
        let o = own_options(&s);
        if o.scheme == Scheme::Bilinear || s.soup.manifold_defect().is_some() {
            continue;
        }
        let p: Vec<[f64; 3]> = s.soup.positions.clone();
        let uv: Vec<[f64; 2]> = p.iter().map(|q| [q[0], q[1]]).collect();
        let Ok(f) = surface(&s.soup, &o, &uv, &s.soup.face_indices, Mode::None) else {
            continue;
        };
        let (cr, cs, co, ks) = descriptor_parts(&s.soup);
        let d = TopologyDescriptor::new(
            s.soup.num_vertices(),
            &s.soup.face_sizes,
            &s.soup.face_indices,
        )
        .with_creases(&cr, &cs)
        .with_corners(&co, &ks)
        .with_holes(&s.soup.holes);
        let flat: Vec<[f64; 3]> = p.iter().map(|q| [q[0], q[1], 0.0]).collect();
        let Ok(v) = LimitSurface::new(common::kind(o.scheme), common::options(&o), &d, &flat)
        else {
            continue;
        };
        let scale = s.soup.scale();
        for l in locations(&s.soup, o.scheme).iter().step_by(3) {
            let (a, b) = (
                f.evaluate(l.face as usize, l.u, l.v),
                v.evaluate(l.face as usize, l.u, l.v),
            );
            match (a, b) {
                (Ok(a), Ok(b)) => {
                    let e = (0..3)
                        .map(|k| {
                            (a.position[k] - b.position[k])
                                .abs()
                                .max((a.du[k] - b.du[k]).abs())
                                .max((a.dv[k] - b.dv[k]).abs())
                        })
                        .fold(0.0, f64::max);
                    assert!(
                        e <= 1e-12 * scale,
                        "{} face {} ({}, {}): {e:e}",
                        s.name,
                        l.face,
                        l.u,
                        l.v
                    );
                }
                (Err(a), Err(b)) => assert_eq!(a, b, "{}", s.name),
                (a, b) => panic!("{} face {}: {a:?} vs {b:?}", s.name, l.face),
            }
        }
        checked += 1;
    }
    assert!(checked >= 100, "{checked}");
}

/// Values are continuous across non-seam edges: at the midpoint and ends of every edge whose
/// two faces agree on both values, the two faces evaluate to the same value (1e-12), on
/// every osd-shape with UVs under every mode.
#[test]
fn continuous_across_non_seam_edges() {
    let mut checked = 0usize;
    for s in data::osd_shapes().expect("osd-shapes") {
        let text = std::fs::read_to_string(data::data_path(&format!("osd-shapes/{}.obj", s.name)))
            .expect("shape file");
        let Some((uv, idx)) = obj_uvs(&text) else {
            continue;
        };
        if idx.len() != s.soup.face_indices.len() || s.soup.manifold_defect().is_some() {
            continue;
        }
        let o = own_options(&s);
        let tol = 1e-12 * diagonal(&uv);
        // Each face-edge as (face, corner i, size), keyed by its vertex pair.
        let mut edges: std::collections::HashMap<(u32, u32), Vec<FaceEdge>> = Default::default();
        let mut start = 0;
        for (f, &n) in s.soup.face_sizes.iter().enumerate() {
            let n = n as usize;
            for i in 0..n {
                let (a, b) = (
                    s.soup.face_indices[start + i],
                    s.soup.face_indices[start + (i + 1) % n],
                );
                edges
                    .entry((a.min(b), a.max(b)))
                    .or_default()
                    .push((f, i, n, start));
            }
            start += n;
        }
        for mode in Mode::ALL {
            let Ok(fs) = surface(&s.soup, &o, &uv, &idx, mode) else {
                continue;
            };
            // The value on face f at parameter t along its edge i (from corner i to i + 1).
            let at = |f: usize, i: usize, n: usize, t: f64| -> Option<[f64; 3]> {
                let (u, v) = if o.scheme == Scheme::Loop {
                    [(t, 0.0), (1.0 - t, t), (0.0, 1.0 - t)][i]
                } else if n == 4 {
                    [(t, 0.0), (1.0, t), (1.0 - t, 1.0), (0.0, 1.0 - t)][i]
                } else {
                    // Sub-face i's s-edge runs from corner i to the middle of edge i; sub-face
                    // i + 1's t-edge from corner i + 1 back to it.
                    let w = udim(n);
                    let tile = |k: usize| ((k % w) as f64, (k / w) as f64);
                    if t <= 0.5 {
                        let (ti, tj) = tile(i);
                        (ti + t, tj)
                    } else {
                        let (ti, tj) = tile((i + 1) % n);
                        (ti, tj + (1.0 - t))
                    }
                };
                fs.evaluate(f, u, v).ok().map(|p| p.position)
            };
            for list in edges.values() {
                let [(f, i, n, sf), (g, j, m, sg)] = list[..] else {
                    continue;
                };
                // Not a seam: both faces give both ends the same values.
                let fa = idx[sf + i];
                let fb = idx[sf + (i + 1) % n];
                let ga = idx[sg + j];
                let gb = idx[sg + (j + 1) % m];
                if !(fa == gb && fb == ga) {
                    continue;
                }
                for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
                    let (Some(p), Some(q)) = (at(f, i, n, t), at(g, j, m, 1.0 - t)) else {
                        continue;
                    };
                    let e = (p[0] - q[0]).abs().max((p[1] - q[1]).abs());
                    assert!(e <= tol, "{} {mode:?} faces {f}/{g} t {t}: {e:e}", s.name);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 10_000, "{checked}");
}

/// Every typed error of the constructor and of evaluation.
#[test]
fn typed_errors() {
    let d = TopologyDescriptor::new(6, &[4, 4], &[0, 1, 4, 3, 1, 2, 5, 4]).with_holes(&[1]);
    let o = krpa_scheme::Options::default();
    let c = FVarChannel::new(8, (0..8).collect()).unwrap();
    let v = vec![[0.0; 3]; 8];
    let cc = SchemeKind::CatmullClark;
    assert!(matches!(
        FaceVaryingSurface::new(SchemeKind::Sqrt3, o, &d, &c, Mode::None, &v),
        Err(EvalError::Unsupported { .. })
    ));
    let short = FVarChannel::new(8, (0..7).collect()).unwrap();
    assert_eq!(
        FaceVaryingSurface::new(cc, o, &d, &short, Mode::None, &v).unwrap_err(),
        EvalError::Subdiv(SubdivError::FVarIndexCount {
            expected: 8,
            found: 7
        })
    );
    assert_eq!(
        FaceVaryingSurface::new(cc, o, &d, &c, Mode::None, &v[..5]).unwrap_err(),
        EvalError::ValueCount {
            expected: 8,
            found: 5
        }
    );
    let mut nan = v.clone();
    nan[3][1] = f64::NAN;
    assert_eq!(
        FaceVaryingSurface::new(cc, o, &d, &c, Mode::None, &nan).unwrap_err(),
        EvalError::NonFinite { index: 3 }
    );
    for mode in [Mode::None, Mode::All] {
        let s = FaceVaryingSurface::new(cc, o, &d, &c, mode, &v).unwrap();
        assert_eq!(
            s.evaluate(1, 0.5, 0.5).unwrap_err(),
            EvalError::Hole { face: 1 }
        );
        assert_eq!(
            s.evaluate(2, 0.5, 0.5).unwrap_err(),
            EvalError::FaceOutOfRange { face: 2, faces: 2 }
        );
        assert!(matches!(
            s.evaluate(0, 1.5, 0.5),
            Err(EvalError::ParameterOutOfRange { face: 0, .. })
        ));
        assert!(matches!(
            s.evaluate_grid(0, 1),
            Err(EvalError::Unsupported { .. })
        ));
    }
    let none = o.with_boundary(krpa_scheme::BoundaryInterpolation::None);
    let d2 = TopologyDescriptor::new(6, &[4, 4], &[0, 1, 4, 3, 1, 2, 5, 4]);
    let s = FaceVaryingSurface::new(cc, none, &d2, &c, Mode::None, &v).unwrap();
    assert_eq!(
        s.evaluate(0, 0.5, 0.5).unwrap_err(),
        EvalError::NoLimit { face: 0 }
    );
}

/// `evaluate_grid` equals `evaluate` point for point, smooth and linear, quads, n-gons and
/// triangles.
#[test]
fn grids_equal_pointwise_evaluation() {
    for s in data::osd_shapes().expect("osd-shapes").iter().take(40) {
        let text = std::fs::read_to_string(data::data_path(&format!("osd-shapes/{}.obj", s.name)))
            .expect("shape file");
        let Some((uv, idx)) = obj_uvs(&text) else {
            continue;
        };
        if idx.len() != s.soup.face_indices.len() {
            continue;
        }
        let o = own_options(s);
        for mode in [Mode::CornersPlus1, Mode::All] {
            let Ok(fs) = surface(&s.soup, &o, &uv, &idx, mode) else {
                continue;
            };
            for face in 0..fs.num_faces().min(6) {
                let Ok(g) = fs.evaluate_grid(face, 3) else {
                    continue;
                };
                let n = s.soup.face_sizes[face] as usize;
                let mut k = 0;
                let subs = if o.scheme == Scheme::Loop || n == 4 {
                    1
                } else {
                    n
                };
                for sub in 0..subs {
                    for j in 0..3 {
                        let row = if o.scheme == Scheme::Loop { 3 - j } else { 3 };
                        for i in 0..row {
                            let (mut u, mut v) = (i as f64 / 2.0, j as f64 / 2.0);
                            if subs > 1 {
                                let w = udim(n);
                                u = (sub % w) as f64 + u / 2.0;
                                v = (sub / w) as f64 + v / 2.0;
                            }
                            let p = fs.evaluate(face, u, v).unwrap();
                            let e = (0..2)
                                .map(|c| (p.position[c] - g[k].position[c]).abs())
                                .fold(0.0, f64::max);
                            assert!(e < 1e-14, "{} face {face}: {e:e}", s.name);
                            k += 1;
                        }
                    }
                }
                assert_eq!(k, g.len());
            }
        }
    }
}
