//! The 122 OpenSubdiv regression shapes of `tests/data/osd-shapes` through the OpenSubdiv path:
//! each refines to level 2 with its own scheme and tags (hierarchical-edit tags ignored,
//! faces with repeated vertices and non-manifold topology accepted as OpenSubdiv accepts
//! them), with face counts checked against the splitting rules and the level-2 stencil table
//! checked against primvar refinement.

use ffi_ref::{OsdOptions, Scheme, osd};
use krpa_testkit::compare::compare_points;
use krpa_testkit::data::{self, Shape};

fn options(s: &Shape) -> OsdOptions {
    let mut o = OsdOptions::new(
        s.scheme.unwrap_or(Scheme::CatmullClark),
        s.boundary_or_default(),
    );
    if let Some(c) = s.creasing {
        o = o.with_creasing(c);
    }
    if let Some(t) = s.triangles {
        o = o.with_triangles(t);
    }
    o
}

/// Faces after two levels: quad-splitting schemes turn an n-gon into n quads, then each quad
/// into 4; Loop turns each triangle into 4 per level.
fn expected_faces(s: &Shape) -> usize {
    match s.scheme {
        Some(Scheme::Loop) => 16 * s.soup.num_faces(),
        _ => 4 * s.soup.face_sizes.iter().map(|&n| n as usize).sum::<usize>(),
    }
}

#[test]
fn all_osd_shapes_refine_to_level_2() {
    let shapes = data::osd_shapes().expect("tests/data/osd-shapes loads");
    assert_eq!(shapes.len(), 122);
    let mut failures = Vec::new();
    for s in &shapes {
        let o = options(s);
        match osd::refine_uniform(&s.soup, &o, 2) {
            Ok(levels) => {
                if levels[2].face_sizes.len() != expected_faces(s) {
                    failures.push(format!(
                        "{}: {} faces at level 2, expected {}",
                        s.name,
                        levels[2].face_sizes.len(),
                        expected_faces(s)
                    ));
                }
                if levels[2].positions.iter().flatten().any(|c| !c.is_finite()) {
                    failures.push(format!("{}: non-finite positions", s.name));
                }
                let st = osd::stencils(&s.soup, &o, 2).expect("stencils");
                let applied = st
                    .apply(&s.soup.positions)
                    .expect("stencil indices in range");
                if let Err(e) =
                    compare_points(&applied, &levels[2].positions, 1e-12, Some(s.soup.scale()))
                {
                    failures.push(format!("{}: stencils vs refinement: {e}", s.name));
                }
            }
            Err(e) => failures.push(format!("{}: {e}", s.name)),
        }
    }
    assert!(
        failures.is_empty(),
        "{} shapes failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The limit positions and tangents of the level-2 vertices of every manifold shape are
/// finite; non-manifold shapes are refused with a typed error (OpenSubdiv 3.5's limit-tangent
/// masks overrun a buffer on some of them, see `ffi_ref::osd::limit`).
#[test]
fn all_manifold_osd_shapes_have_finite_limits() {
    let shapes = data::osd_shapes().expect("tests/data/osd-shapes loads");
    let mut evaluated = 0;
    for s in &shapes {
        if s.soup.manifold_defect().is_some() {
            let e = osd::limit(&s.soup, &options(s), 2).unwrap_err();
            assert!(
                matches!(e, ffi_ref::FfiError::Rejected { .. }),
                "{}: {e}",
                s.name
            );
            continue;
        }
        evaluated += 1;
        let lim = osd::limit(&s.soup, &options(s), 2).unwrap_or_else(|e| panic!("{}: {e}", s.name));
        let levels = osd::refine_uniform(&s.soup, &options(s), 2).unwrap();
        assert_eq!(lim.positions.len(), levels[2].positions.len(), "{}", s.name);
        assert!(
            lim.positions
                .iter()
                .chain(&lim.du)
                .chain(&lim.dv)
                .flatten()
                .all(|c| c.is_finite()),
            "{}",
            s.name
        );
    }
    assert_eq!(evaluated, 109);
}
