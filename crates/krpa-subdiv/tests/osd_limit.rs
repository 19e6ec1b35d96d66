//! Limit positions and tangents equal to OpenSubdiv's `PrimvarRefiner::Limit`.

mod common;

use ffi_ref::{OsdOptions, Scheme};
use krpa_subdiv::PrimvarRefiner;
use krpa_testkit::data;

#[test]
fn osd_shapes_limit_positions_and_tangents_levels_0_to_2() {
    let shapes = data::osd_shapes().expect("osd-shapes");
    let mut failures = Vec::new();
    let mut compared = 0;
    for s in &shapes {
        let o = OsdOptions::new(
            s.scheme.unwrap_or(Scheme::CatmullClark),
            s.boundary_or_default(),
        );
        let o = match s.creasing {
            Some(c) => o.with_creasing(c),
            None => o,
        };
        let o = match s.triangles {
            Some(t) => o.with_triangles(t),
            None => o,
        };
        for level in 0..=2u32 {
            let Ok(osd) = ffi_ref::osd::limit(&s.soup, &o, level) else {
                continue;
            };
            let Ok(r) = common::refiner(&s.soup, &o, level as usize) else {
                failures.push(format!("{} level {level}: krpa rejects", s.name));
                continue;
            };
            let all = PrimvarRefiner::new(&r)
                .interpolate_all(&s.soup.positions)
                .unwrap();
            let src = &all[level as usize];
            let n = src.len();
            let (mut p, mut t1, mut t2) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
            PrimvarRefiner::new(&r)
                .limit(level as usize, src, &mut p, Some((&mut t1, &mut t2)))
                .unwrap();
            let scale = s.soup.scale();
            let cmp = krpa_testkit::compare::compare_points;
            if let Err(e) = cmp(&p, &osd.positions, 1e-12, Some(scale)) {
                failures.push(format!("{} level {level} positions: {e}", s.name));
            }
            if let Err(e) = cmp(&t1, &osd.du, 1e-11, Some(scale)) {
                failures.push(format!("{} level {level} tan1: {e}", s.name));
            }
            if let Err(e) = cmp(&t2, &osd.dv, 1e-11, Some(scale)) {
                failures.push(format!("{} level {level} tan2: {e}", s.name));
            }
            compared += 1;
        }
    }
    assert!(
        failures.is_empty(),
        "{} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(compared > 200, "only {compared} comparisons");
}
