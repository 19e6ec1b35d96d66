//! Uniform refinement equal to OpenSubdiv 3.5 (through ffi-ref): same faces index for index,
//! same holes, positions to 1e-12 of the bounding-box diagonal. All 122 osd-shapes (those
//! with degenerate edges included), levels 1-3, with their own tags and under every boundary
//! mode and crease method.

mod common;

use ffi_ref::{Boundary, Creasing, OsdOptions, Scheme};
use krpa_testkit::data;

fn own_options(s: &data::Shape) -> OsdOptions {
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

#[test]
fn osd_shapes_with_their_own_tags_levels_1_to_3() {
    let shapes = data::osd_shapes().expect("osd-shapes");
    let mut failures = Vec::new();
    let mut compared = 0;
    for s in &shapes {
        match common::compare_refinement(&s.name, &s.soup, &own_options(s), 3, 1e-12) {
            Ok(true) => compared += 1,
            Ok(false) => failures.push(format!("{}: rejected by both", s.name)),
            Err(e) => failures.push(e),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} failed:\n{}",
        failures.len(),
        shapes.len(),
        failures.join("\n")
    );
    assert_eq!(shapes.len(), 122);
    assert_eq!(compared, shapes.len());
}

#[test]
fn osd_shapes_under_every_boundary_mode_and_crease_method() {
    let shapes = data::osd_shapes().expect("osd-shapes");
    let mut failures = Vec::new();
    let mut compared = 0;
    for s in &shapes {
        for b in [Boundary::None, Boundary::EdgeOnly, Boundary::EdgeAndCorner] {
            for c in [Creasing::Uniform, Creasing::Chaikin] {
                let mut o = own_options(s);
                o.boundary = b;
                o.creasing = c;
                match common::compare_refinement(&s.name, &s.soup, &o, 3, 1e-12) {
                    Ok(true) => compared += 1,
                    Ok(false) => failures.push(format!("{} {o:?}: rejected by both", s.name)),
                    Err(e) => failures.push(e),
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert_eq!(compared, 6 * shapes.len());
}
