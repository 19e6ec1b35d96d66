//! The face-varying oracle (`ffi_ref::fvar`) checked against OpenSubdiv's own vertex path and
//! against laws stated in OpenSubdiv's documentation of `Sdc::Options::FVarLinearInterpolation`
//! ("Face-Varying Interpolation Rules", OpenSubdiv 3 subdivision-surface overview):
//! - without seams and with mode "none", face-varying data interpolates exactly as vertex data;
//! - mode "all" is bilinear interpolation of the values;
//! - a constant channel stays constant;
//!
//! and on the osd-shapes that carry `vt` texture coordinates (their real seams) under all six
//! modes: refinement succeeds, index counts match the refined faces, values are finite and
//! every refined value lies in the bounding box of the base values (all six rules are convex
//! combinations).

use ffi_ref::fvar::{self, FVarChannel, FVarMode};
use ffi_ref::{Boundary, OsdOptions, Scheme, osd};
use krpa_testkit::{MeshSoup, data, shapes};

/// `vt` values and the `v/vt` index of every face-vertex of an OBJ file, in face order, or
/// `None` when the file has no texture coordinates on every face-vertex.
fn obj_uvs(text: &str) -> Option<(Vec<[f64; 2]>, Vec<u32>)> {
    let mut vt = Vec::new();
    let mut idx = Vec::new();
    for line in text.lines() {
        let mut w = line.split_whitespace();
        match w.next() {
            Some("vt") => {
                let u: f64 = w.next()?.parse().ok()?;
                let v: f64 = w.next()?.parse().ok()?;
                vt.push([u, v]);
            }
            Some("f") => {
                for corner in w {
                    let t = corner.split('/').nth(1)?;
                    let i: i64 = t.parse().ok()?;
                    let i = if i < 0 { vt.len() as i64 + i } else { i - 1 };
                    idx.push(u32::try_from(i).ok()?);
                }
            }
            _ => {}
        }
    }
    (!vt.is_empty()).then_some((vt, idx))
}

fn options_of(s: &data::Shape) -> OsdOptions {
    let mut o = OsdOptions::new(
        s.scheme.unwrap_or(Scheme::CatmullClark),
        s.boundary_or_default(),
    );
    if let Some(c) = s.creasing {
        o.creasing = c;
    }
    if let Some(t) = s.triangles {
        o.triangles = t;
    }
    o
}

/// Per face-vertex values of a vertex-interpolated level (positions' first two components).
fn per_corner(level: &ffi_ref::RefinedLevel) -> Vec<[f64; 2]> {
    level
        .face_indices
        .iter()
        .map(|&v| {
            let p = level.positions[v as usize];
            [p[0], p[1]]
        })
        .collect()
}

fn fvar_per_corner(level: &fvar::FVarLevel) -> Vec<[f64; 2]> {
    level
        .indices
        .iter()
        .map(|&i| level.values[i as usize])
        .collect()
}

fn close(a: &[[f64; 2]], b: &[[f64; 2]], tol: f64) -> Result<(), String> {
    if a.len() != b.len() {
        return Err(format!("{} values against {}", a.len(), b.len()));
    }
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        if (x[0] - y[0]).abs() > tol || (x[1] - y[1]).abs() > tol {
            return Err(format!("face-vertex {k}: {x:?} against {y:?}"));
        }
    }
    Ok(())
}

/// The soup with its positions replaced by (x, y, 0) of the given per-vertex values.
fn with_positions(soup: &MeshSoup, values: &[[f64; 2]]) -> MeshSoup {
    let mut s = soup.clone();
    s.positions = values.iter().map(|v| [v[0], v[1], 0.0]).collect();
    s
}

#[test]
fn no_seams_mode_none_equals_vertex_interpolation() {
    for (name, soup, scheme) in [
        ("cube", shapes::cube(), Scheme::CatmullClark),
        ("octahedron", shapes::octahedron(), Scheme::Loop),
    ] {
        let values: Vec<[f64; 2]> = soup
            .positions
            .iter()
            .map(|p| [p[0] + 0.5 * p[2], p[1]])
            .collect();
        let channel = FVarChannel {
            mode: FVarMode::None,
            values: values.clone(),
            indices: soup.face_indices.clone(),
        };
        let opts = OsdOptions::new(scheme, Boundary::EdgeOnly);
        let f = fvar::refine(&soup, &opts, &channel, 3).unwrap();
        let v = osd::refine_uniform(&with_positions(&soup, &values), &opts, 3).unwrap();
        for l in 0..=3 {
            close(&fvar_per_corner(&f[l]), &per_corner(&v[l]), 1e-13)
                .unwrap_or_else(|e| panic!("{name} level {l}: {e}"));
        }
    }
}

#[test]
fn mode_all_equals_bilinear_interpolation() {
    let soup = shapes::cube();
    let n = soup.face_indices.len();
    // Every face-vertex its own value: a seam along every edge.
    let values: Vec<[f64; 2]> = (0..n).map(|k| [k as f64 * 0.25, (k % 4) as f64]).collect();
    let channel = FVarChannel {
        mode: FVarMode::All,
        values: values.clone(),
        indices: (0..n as u32).collect(),
    };
    let f = fvar::refine(
        &soup,
        &OsdOptions::catmull_clark(Boundary::EdgeOnly),
        &channel,
        2,
    )
    .unwrap();
    // The same values as vertex data of six disjoint quads under the bilinear scheme.
    let mut disjoint = soup.clone();
    disjoint.face_indices = (0..n as u32).collect();
    disjoint.creases.clear();
    let v = osd::refine_uniform(
        &with_positions(&disjoint, &values),
        &OsdOptions::new(Scheme::Bilinear, Boundary::EdgeOnly),
        2,
    )
    .unwrap();
    for l in 0..=2 {
        close(&fvar_per_corner(&f[l]), &per_corner(&v[l]), 1e-13)
            .unwrap_or_else(|e| panic!("level {l}: {e}"));
    }
}

#[test]
fn constant_channel_stays_constant_under_every_mode() {
    let soup = shapes::cube();
    let n = soup.face_indices.len();
    for mode in FVarMode::ALL {
        let channel = FVarChannel {
            mode,
            values: vec![[0.3, -2.0]; n],
            indices: (0..n as u32).map(|k| k / 2).collect(),
        };
        let r = fvar::refine_with_limit(
            &soup,
            &OsdOptions::catmull_clark(Boundary::EdgeAndCorner),
            &channel,
            2,
        )
        .unwrap();
        for (l, level) in r.levels.iter().enumerate() {
            for v in &level.values {
                let ok = (v[0] - 0.3).abs() < 1e-14 && (v[1] + 2.0).abs() < 1e-14;
                assert!(ok, "{mode:?} level {l}: {v:?}");
            }
        }
        // OpenSubdiv 3.5's `limitFVar` writes the crease limit mask of a face-varying value
        // with float literals (`1.0f/6.0f`, `2.0f/3.0f`, primvarRefiner.h), whatever REAL is:
        // its face-varying limits at fvar creases are exact only to float precision (found
        // here; a constant 0.3 comes back as 0.30000000894069667).
        for v in &r.limit {
            let ok = (v[0] - 0.3).abs() < 1e-7 && (v[1] + 2.0).abs() < 1e-7;
            assert!(ok, "{mode:?} limit: {v:?}");
        }
    }
}

#[test]
fn osd_shapes_with_uvs_refine_under_every_mode() {
    let mut with_uv = 0;
    for shape in data::osd_shapes().unwrap() {
        let text =
            std::fs::read_to_string(data::data_path(&format!("osd-shapes/{}.obj", shape.name)))
                .unwrap();
        let Some((values, indices)) = obj_uvs(&text) else {
            continue;
        };
        if indices.len() != shape.soup.face_indices.len() || shape.soup.manifold_defect().is_some()
        {
            continue;
        }
        with_uv += 1;
        let (lo, hi) = values
            .iter()
            .fold(([f64::MAX; 2], [f64::MIN; 2]), |(lo, hi), v| {
                (
                    [lo[0].min(v[0]), lo[1].min(v[1])],
                    [hi[0].max(v[0]), hi[1].max(v[1])],
                )
            });
        let slack = 1e-12 * (1.0 + (hi[0] - lo[0]).max(hi[1] - lo[1]));
        let opts = options_of(&shape);
        let vertex = osd::refine_uniform(&shape.soup, &opts, 2).unwrap();
        for mode in FVarMode::ALL {
            let channel = FVarChannel {
                mode,
                values: values.clone(),
                indices: indices.clone(),
            };
            let r = fvar::refine_with_limit(&shape.soup, &opts, &channel, 2)
                .unwrap_or_else(|e| panic!("{} {mode:?}: {e}", shape.name));
            for (l, level) in r.levels.iter().enumerate() {
                assert_eq!(
                    level.indices.len(),
                    vertex[l].face_indices.len(),
                    "{} {mode:?} level {l}",
                    shape.name
                );
                for v in &level.values {
                    assert!(
                        v[0] >= lo[0] - slack
                            && v[0] <= hi[0] + slack
                            && v[1] >= lo[1] - slack
                            && v[1] <= hi[1] + slack,
                        "{} {mode:?} level {l}: {v:?} outside the base values' box",
                        shape.name
                    );
                }
            }
            assert_eq!(r.limit.len(), r.levels[2].values.len());
            assert!(r.limit.iter().all(|v| v[0].is_finite() && v[1].is_finite()));
            assert_eq!(r.mismatch.len(), vertex[2].positions.len());
        }
    }
    assert!(with_uv >= 90, "only {with_uv} manifold osd-shapes with UVs");
}

#[test]
fn production_meshes_with_seams_have_mismatched_vertices() {
    for shape in data::uv_meshes().unwrap() {
        let text =
            std::fs::read_to_string(data::data_path(&format!("meshes-uv/{}.obj", shape.name)))
                .unwrap();
        let (values, indices) = obj_uvs(&text).expect("UVs");
        let channel = FVarChannel {
            mode: FVarMode::CornersPlus1,
            values,
            indices,
        };
        let r = fvar::refine_with_limit(
            &shape.soup,
            &OsdOptions::catmull_clark(Boundary::EdgeAndCorner),
            &channel,
            1,
        )
        .unwrap();
        let seams = r.mismatch.iter().filter(|&&m| m).count();
        assert!(seams > 100, "{}: {seams} seam vertices", shape.name);
    }
}

#[test]
fn bad_channels_are_typed_errors() {
    let soup = shapes::cube();
    let opts = OsdOptions::catmull_clark(Boundary::EdgeOnly);
    let short = FVarChannel {
        mode: FVarMode::All,
        values: vec![[0.0; 2]; 4],
        indices: vec![0; 3],
    };
    assert!(matches!(
        fvar::refine(&soup, &opts, &short, 1),
        Err(ffi_ref::FfiError::BadArgument { .. })
    ));
    let out_of_range = FVarChannel {
        mode: FVarMode::All,
        values: vec![[0.0; 2]; 4],
        indices: vec![4; 24],
    };
    assert!(matches!(
        fvar::refine(&soup, &opts, &out_of_range, 1),
        Err(ffi_ref::FfiError::BadArgument { .. })
    ));
    let ok = FVarChannel {
        mode: FVarMode::All,
        values: vec![[0.0; 2]; 4],
        indices: vec![0; 24],
    };
    assert!(fvar::refine(&soup, &opts, &ok, 9).is_err());
}
