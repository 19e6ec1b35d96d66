//! Face-varying refinement equal to OpenSubdiv 3.5 (through `ffi_ref::fvar`): every
//! osd-shape with `vt` texture coordinates and the three meshes-uv meshes, levels 1 to 3,
//! under each of Sdc's six `FVarLinearInterpolation` modes, with the shapes' own scheme and
//! tags.
//!
//! What is compared, level by level:
//! - the number of values (`GetNumFVarValues`);
//! - the face-varying indices value for value: krpa's index of every face-vertex equals
//!   OpenSubdiv's (`GetFaceFVarValues`, faces in the same order), checked exactly; where it
//!   differs the test reports it and falls back to the canonical map below, so the report
//!   says which of the two held;
//! - through the canonical map (krpa value -> OpenSubdiv value, read off corner by corner,
//!   required to be one-to-one), every value to 1e-12 of the diagonal of the base UVs'
//!   bounding box.

mod common;

use common::fvar::{diagonal, obj_uvs, osd_mode, own_options, seamed_channel, seamed_mesh};

use ffi_ref::fvar as osd_fvar;
use ffi_ref::{OsdOptions, Scheme};
use krpa_scheme::FVarLinearInterpolation as Mode;
use krpa_subdiv::{FVarChannel, FVarRefiner, PrimvarRefiner, Refiner, TopologyDescriptor};
use krpa_testkit::{MeshSoup, data};
use proptest::prelude::*;

/// How one comparison came out.
#[derive(Debug, Default, Clone, Copy)]
struct Outcome {
    /// Levels whose indices were identical to OpenSubdiv's.
    identical: usize,
    /// Levels equal only through the canonical map.
    mapped: usize,
}

/// Compares krpa's channel with OpenSubdiv's at levels 1..=levels; `Ok(None)` when
/// OpenSubdiv rejects the input.
#[allow(clippy::too_many_arguments)]
fn compare(
    name: &str,
    soup: &MeshSoup,
    o: &OsdOptions,
    uv: &[[f64; 2]],
    idx: &[u32],
    mode: Mode,
    levels: usize,
    tol: f64,
) -> Result<Option<Outcome>, String> {
    let ch = osd_fvar::FVarChannel {
        mode: osd_mode(mode),
        values: uv.to_vec(),
        indices: idx.to_vec(),
    };
    let osd = match osd_fvar::refine(soup, o, &ch, levels as u32) {
        Ok(l) => l,
        Err(ffi_ref::FfiError::Rejected { .. }) => return Ok(None),
        Err(e) => return Err(format!("{name}: oracle failed: {e}")),
    };
    let r = common::refiner(soup, o, levels).map_err(|e| format!("{name}: krpa: {e}"))?;
    let c = FVarChannel::new(uv.len(), idx.to_vec()).map_err(|e| format!("{name}: {e}"))?;
    let f = FVarRefiner::new(&r, &c, mode).map_err(|e| format!("{name}: {e}"))?;
    let ours = f.interpolate_all(uv).map_err(|e| format!("{name}: {e}"))?;
    let scale = diagonal(uv);
    let mut out = Outcome::default();
    for l in 1..=levels {
        let tag = format!("{name} {mode:?} level {l}");
        let (ki, oi) = (f.indices(l), &osd[l].indices);
        if f.num_values(l) != osd[l].values.len() {
            return Err(format!(
                "{tag}: {} values, OpenSubdiv {}",
                f.num_values(l),
                osd[l].values.len()
            ));
        }
        if ki.len() != oi.len() {
            return Err(format!(
                "{tag}: {} indices, OpenSubdiv {}",
                ki.len(),
                oi.len()
            ));
        }
        if ki == oi.as_slice() {
            out.identical += 1;
        } else {
            out.mapped += 1;
        }
        let n = f.num_values(l);
        let mut to_osd = vec![u32::MAX; n];
        let mut from_osd = vec![u32::MAX; n];
        for (k, (&a, &b)) in ki.iter().zip(oi).enumerate() {
            let (a, b) = (a as usize, b as usize);
            if to_osd[a] == u32::MAX && from_osd[b] == u32::MAX {
                to_osd[a] = b as u32;
                from_osd[b] = a as u32;
            } else if to_osd[a] as usize != b || from_osd[b] as usize != a {
                return Err(format!(
                    "{tag}: face-vertex {k}: krpa value {a}, OpenSubdiv {b}: the partitions of the corners into values differ"
                ));
            }
        }
        for (a, &b) in to_osd.iter().enumerate() {
            if b == u32::MAX {
                continue;
            }
            let (p, q) = (ours[l][a], osd[l].values[b as usize]);
            let d = (p[0] - q[0]).abs().max((p[1] - q[1]).abs());
            if d.is_nan() || d > tol * scale {
                return Err(format!(
                    "{tag}: value {a} (OpenSubdiv {b}) {p:?} against {q:?} (off {d:e})"
                ));
            }
        }
    }
    Ok(Some(out))
}

#[test]
fn osd_shapes_with_uvs_levels_1_to_3_every_mode() {
    let mut failures = Vec::new();
    let (mut shapes, mut runs, mut identical, mut mapped, mut rejected) = (0, 0, 0, 0, 0);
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
            match compare(&s.name, &s.soup, &o, &uv, &idx, mode, 3, 1e-12) {
                Ok(Some(out)) => {
                    runs += 1;
                    identical += out.identical;
                    mapped += out.mapped;
                }
                Ok(None) => rejected += 1,
                Err(e) => failures.push(e),
            }
        }
    }
    eprintln!(
        "{shapes} shapes, {runs} runs, {identical} levels with identical indices, {mapped} through the canonical map, {rejected} rejected by OpenSubdiv"
    );
    assert!(
        failures.is_empty(),
        "{} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert_eq!(shapes, 109);
    assert_eq!(runs + rejected, 6 * shapes);
}

#[test]
fn uv_meshes_levels_1_to_3_every_mode() {
    let mut failures = Vec::new();
    let mut runs = 0;
    let meshes = data::uv_meshes().expect("meshes-uv");
    for s in &meshes {
        let text = std::fs::read_to_string(data::data_path(&format!("meshes-uv/{}.obj", s.name)))
            .expect("mesh file");
        let (uv, idx) = obj_uvs(&text).expect("uvs");
        let o = own_options(s);
        for mode in Mode::ALL {
            match compare(&s.name, &s.soup, &o, &uv, &idx, mode, 3, 1e-12) {
                Ok(Some(_)) => runs += 1,
                Ok(None) => failures.push(format!("{}: rejected by OpenSubdiv", s.name)),
                Err(e) => failures.push(e),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(meshes.len(), 3);
    assert_eq!(runs, 18);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 320, ..ProptestConfig::default() })]
    /// Random meshes (n-gons, boundaries, holes, random creases and sharp vertices, every
    /// boundary mode, both crease methods) with random seams (cut edges) under a random
    /// mode, levels 1 to 3: equal to OpenSubdiv.
    #[test]
    fn random_seams_equal_opensubdiv(
        ((soup, k, cuts, seed), o, mode, levels) in seamed_mesh().prop_flat_map(|m| {
            let k = m.1;
            (Just(m), common::any_options(k), 0usize..6, 1usize..=3)
        })
    ) {
        let _ = k;
        let (uv, idx) = seamed_channel(&soup, &cuts, seed);
        let out = compare("random", &soup, &o, &uv, &idx, Mode::ALL[mode], levels, 1e-12);
        prop_assert!(out.is_ok(), "{:?}", out);
    }
}

fn xy(s: &MeshSoup) -> Vec<[f64; 2]> {
    s.positions.iter().map(|p| [p[0], p[1]]).collect()
}

fn close(a: &[[f64; 2]], b: &[[f64; 2]], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| near(p, q, tol))
}

fn near(p: &[f64; 2], q: &[f64; 2], tol: f64) -> bool {
    (p[0] - q[0]).abs() <= tol && (p[1] - q[1]).abs() <= tol
}

/// `a` and `b` agree at every vertex used by a face of `level` (a vertex on no face has
/// no face-varying value: OpenSubdiv gives it value 0 of the channel, as krpa does).
fn close_on_faces(r: &Refiner, level: usize, a: &[[f64; 2]], b: &[[f64; 2]], tol: f64) -> bool {
    a.len() == b.len()
        && r.faces(level)
            .vertices()
            .iter()
            .all(|&v| near(&a[v as usize], &b[v as usize], tol))
}

/// OpenSubdiv's laws of `FVarLinearInterpolation` ("Face-Varying Interpolation Rules"):
/// with no seam and mode "none" face-varying data is vertex data (same numbering, values to
/// 1e-12 of the bounding box); on every osd-shape with its own tags, levels 1 to 3.
#[test]
fn without_seams_mode_none_is_vertex_interpolation() {
    let mut checked = 0;
    for s in data::osd_shapes().expect("osd-shapes") {
        let o = own_options(&s);
        let Ok(r) = common::refiner(&s.soup, &o, 3) else {
            continue;
        };
        let p = xy(&s.soup);
        let c = FVarChannel::new(p.len(), s.soup.face_indices.clone()).unwrap();
        let f = FVarRefiner::new(&r, &c, Mode::None).unwrap();
        let ours = f.interpolate_all(&p).unwrap();
        let vertex = PrimvarRefiner::new(&r).interpolate_all(&p).unwrap();
        let tol = 1e-12 * diagonal(&p);
        for l in 1..=3 {
            let fv: Vec<u32> = r.faces(l).vertices().to_vec();
            assert_eq!(f.indices(l), fv.as_slice(), "{} level {l}", s.name);
            assert!(
                close_on_faces(&r, l, &ours[l], &vertex[l], tol),
                "{} level {l}",
                s.name
            );
        }
        checked += 1;
    }
    assert!(checked >= 100, "{checked}");
}

/// Mode "all" is bilinear interpolation: a Catmull-Clark channel without seams under mode
/// "all" equals the bilinear scheme's vertex interpolation (same quad split), on every
/// Catmull-Clark osd-shape without holes.
#[test]
fn mode_all_is_bilinear() {
    let mut checked = 0;
    for s in data::osd_shapes().expect("osd-shapes") {
        if s.scheme.unwrap_or(Scheme::CatmullClark) != Scheme::CatmullClark
            || !s.soup.holes.is_empty()
        {
            continue;
        }
        let o = own_options(&s);
        let Ok(r) = common::refiner(&s.soup, &o, 2) else {
            continue;
        };
        let mut ob = o;
        ob.scheme = Scheme::Bilinear;
        let Ok(rb) = common::refiner(&s.soup, &ob, 2) else {
            continue;
        };
        let p = xy(&s.soup);
        let c = FVarChannel::new(p.len(), s.soup.face_indices.clone()).unwrap();
        let ours = FVarRefiner::new(&r, &c, Mode::All)
            .unwrap()
            .interpolate_all(&p)
            .unwrap();
        let bilinear = PrimvarRefiner::new(&rb).interpolate_all(&p).unwrap();
        let tol = 1e-12 * diagonal(&p);
        for l in 1..=2 {
            assert!(
                close_on_faces(&r, l, &ours[l], &bilinear[l], tol),
                "{} level {l}",
                s.name
            );
        }
        checked += 1;
    }
    assert!(checked >= 50, "{checked}");
}

/// A constant channel stays constant under every mode (every rule is an affine
/// combination), with the shapes' real seams, on every osd-shape with UVs.
#[test]
fn constant_channel_stays_constant() {
    let mut checked = 0;
    for s in data::osd_shapes().expect("osd-shapes") {
        let text = std::fs::read_to_string(data::data_path(&format!("osd-shapes/{}.obj", s.name)))
            .expect("shape file");
        let Some((uv, idx)) = obj_uvs(&text) else {
            continue;
        };
        let Ok(r) = common::refiner(&s.soup, &own_options(&s), 2) else {
            continue;
        };
        let c = FVarChannel::new(uv.len(), idx).unwrap();
        for mode in Mode::ALL {
            let f = FVarRefiner::new(&r, &c, mode).unwrap();
            let all = f.interpolate_all(&vec![[0.25, -3.0]; uv.len()]).unwrap();
            assert!(
                close(&all[2], &vec![[0.25, -3.0]; f.num_values(2)], 1e-14),
                "{} {mode:?}",
                s.name
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 109);
}

/// Bad input: a channel with the wrong number of indices, an index out of range, a NaN.
#[test]
fn bad_channels_are_typed_errors() {
    use krpa_scheme::{Options, SchemeKind};
    use krpa_subdiv::SubdivError;
    let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
    r.refine_uniform(1).unwrap();
    let short = FVarChannel::new(4, vec![0, 1, 2]).unwrap();
    assert_eq!(
        FVarRefiner::new(&r, &short, Mode::All).unwrap_err(),
        SubdivError::FVarIndexCount {
            expected: 4,
            found: 3
        }
    );
    assert_eq!(
        FVarChannel::new(3, vec![0, 1, 2, 3]).unwrap_err(),
        SubdivError::FVarIndexOutOfRange {
            face_vertex: 3,
            index: 3,
            num_values: 3
        }
    );
    let f = FVarRefiner::new(
        &r,
        &FVarChannel::new(4, vec![0, 1, 2, 3]).unwrap(),
        Mode::None,
    )
    .unwrap();
    assert_eq!(
        f.interpolate(1, &[[0.0, 0.0], [1.0, 0.0], [f64::NAN, 1.0], [0.0, 1.0]])
            .unwrap_err(),
        SubdivError::FVarNonFinite { level: 0, value: 2 }
    );
    assert!(matches!(
        f.interpolate(1, &[[0.0, 0.0]; 3]),
        Err(SubdivError::BufferLength { .. })
    ));
    assert!(matches!(
        f.interpolate(2, &[[0.0, 0.0]; 9]),
        Err(SubdivError::NoSuchLevel { .. })
    ));
}

/// Face-varying limits equal to OpenSubdiv's `LimitFaceVarying` at levels 1 and 2 on every
/// manifold osd-shape with `vt` (the oracle takes manifold input only), under every mode.
/// Values at vertices whose fvar topology matches compare to 1e-12 of the UV box; values at
/// seams and fvar boundaries to 1e-7, because OpenSubdiv 3.5's `limitFVar` writes the curve
/// weights as `1.0f/6.0f` and `2.0f/3.0f`, single-precision even in
/// `PrimvarRefinerReal<double>` (krpa uses exact sixths).
///
/// Level 0 is not compared: there OpenSubdiv's `limitFVar` reads the tag of a value at the
/// channel's value index (`getValueTag(vValue)`, `valueTopologyMatches(vValues[0])`) while
/// the tags are stored per vertex-value, the same index only from level 1 on; at the base
/// level it takes another value's tag (170 of 1782 runs differ, every one at level 0 and
/// none at levels 1-2). krpa reads each value's own tag, as OpenSubdiv does from level 1.
#[test]
fn limits_equal_opensubdiv_levels_1_and_2() {
    let mut failures = Vec::new();
    let (mut runs, mut tight, mut loose) = (0, 0usize, 0usize);
    for s in data::osd_shapes().expect("osd-shapes") {
        let text = std::fs::read_to_string(data::data_path(&format!("osd-shapes/{}.obj", s.name)))
            .expect("shape file");
        let Some((uv, idx)) = obj_uvs(&text) else {
            continue;
        };
        if s.soup.manifold_defect().is_some() {
            continue;
        }
        let o = own_options(&s);
        let scale = diagonal(&uv);
        for mode in Mode::ALL {
            for level in 1..=2usize {
                let ch = osd_fvar::FVarChannel {
                    mode: osd_mode(mode),
                    values: uv.clone(),
                    indices: idx.clone(),
                };
                let Ok(osd) = osd_fvar::refine_with_limit(&s.soup, &o, &ch, level as u32) else {
                    continue;
                };
                let r = common::refiner(&s.soup, &o, level).unwrap();
                let c = FVarChannel::new(uv.len(), idx.clone()).unwrap();
                let f = FVarRefiner::new(&r, &c, mode).unwrap();
                let vals = f.interpolate_all(&uv).unwrap();
                let ours = f.limit(level, &vals[level]).unwrap();
                let fv = r.faces(level).vertices().to_vec();
                let ix = f.indices(level);
                assert_eq!(ix, osd.levels[level].indices.as_slice());
                runs += 1;
                for (k, &val) in ix.iter().enumerate() {
                    let v = fv[k] as usize;
                    let (p, q) = (ours[val as usize], osd.limit[val as usize]);
                    let tol = if osd.mismatch[v] { 1e-7 } else { 1e-12 };
                    if osd.mismatch[v] {
                        loose += 1
                    } else {
                        tight += 1
                    }
                    let d = (p[0] - q[0]).abs().max((p[1] - q[1]).abs());
                    if d.is_nan() || d > tol * scale {
                        failures.push(format!(
                            "{} {mode:?} level {level}: value {val} at vertex {v} (mismatch {}) {p:?} against {q:?}",
                            s.name, osd.mismatch[v]
                        ));
                        break;
                    }
                }
            }
        }
    }
    eprintln!("{runs} runs, {tight} corners to 1e-12, {loose} at fvar seams to 1e-7");
    assert!(
        failures.is_empty(),
        "{} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(runs > 1000, "{runs}");
    assert!(loose > 0 && tight > 0);
}

/// Face-varying stencil tables (`StencilTable::face_varying`, OpenSubdiv's
/// `StencilTableFactory` with `INTERPOLATE_FACE_VARYING`) applied to the base values equal
/// `FVarRefiner::interpolate` level by level, and `face_varying_limit` equals
/// `FVarRefiner::limit` of the interpolated values (levels 1 and up), to 1e-12 of the UV
/// box diagonal; every row's weights sum to 1 (affine invariance). Returns the number of rows checked.
fn stencils_equal_interpolation(
    soup: &MeshSoup,
    o: &OsdOptions,
    uv: &[[f64; 2]],
    idx: &[u32],
    mode: Mode,
    levels: usize,
) -> Result<usize, String> {
    let Ok(r) = common::refiner(soup, o, levels) else {
        return Ok(0);
    };
    let Ok(c) = FVarChannel::new(uv.len(), idx.to_vec()) else {
        return Ok(0);
    };
    let f = FVarRefiner::new(&r, &c, mode).map_err(|e| e.to_string())?;
    let tol = 1e-12 * diagonal(uv);
    let all = f.interpolate_all(uv).map_err(|e| e.to_string())?;
    let mut rows = 0;
    for l in 0..=levels {
        let st = krpa_subdiv::StencilTable::face_varying(&f, l).map_err(|e| e.to_string())?;
        let lim =
            krpa_subdiv::StencilTable::face_varying_limit(&f, l).map_err(|e| e.to_string())?;
        let direct_lim = f.limit(l, &all[l]).map_err(|e| e.to_string())?;
        // Limits from level 1 (level 0 may hold non-quads, whose limit masks the level
        // cannot give, as `limits_equal_opensubdiv_levels_1_and_2` says).
        let checks = [(&st, &all[l], "values"), (&lim, &direct_lim, "limits")];
        for (table, want, what) in &checks[..if l == 0 { 1 } else { 2 }] {
            if table.len() != want.len() {
                return Err(format!(
                    "level {l} {what}: {} rows for {}",
                    table.len(),
                    want.len()
                ));
            }
            let mut out = vec![[0.0; 2]; table.len()];
            table.apply(uv, &mut out).map_err(|e| e.to_string())?;
            for (i, (a, b)) in out.iter().zip(want.iter()).enumerate() {
                if !near(a, b, tol) {
                    return Err(format!(
                        "level {l} {what} row {i}: {a:?} vs {b:?} ({mode:?})"
                    ));
                }
                let sum: f64 = table.row(i).1.iter().sum();
                if (sum - 1.0).abs() > 1e-12 {
                    return Err(format!("level {l} {what} row {i}: weights sum to {sum}"));
                }
            }
            rows += table.len();
        }
    }
    Ok(rows)
}

#[test]
fn fvar_stencils_equal_interpolation_on_osd_shapes() {
    let (mut shapes, mut rows) = (0, 0);
    let mut failures = Vec::new();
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
            match stencils_equal_interpolation(&s.soup, &o, &uv, &idx, mode, 3) {
                Ok(n) => rows += n,
                Err(e) => failures.push(format!("{}: {e}", s.name)),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(shapes, 109);
    assert!(rows > 100_000, "{rows}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]
    /// Random seamed meshes with creases, corners, holes and every boundary mode under a
    /// random mode, levels 1 to 3: the stencils equal level-by-level interpolation.
    #[test]
    fn fvar_stencils_equal_interpolation_on_random_seams(
        ((soup, k, cuts, seed), o, mode, levels) in seamed_mesh().prop_flat_map(|m| {
            let k = m.1;
            (Just(m), common::any_options(k), 0usize..6, 1usize..=3)
        })
    ) {
        let _ = k;
        let (uv, idx) = seamed_channel(&soup, &cuts, seed);
        let out = stencils_equal_interpolation(&soup, &o, &uv, &idx, Mode::ALL[mode], levels);
        prop_assert!(out.is_ok(), "{:?}", out);
    }
}
