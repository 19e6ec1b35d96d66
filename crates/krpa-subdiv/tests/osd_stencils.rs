//! Stencil tables equal to level-by-level interpolation and to OpenSubdiv's tables.

mod common;

use ffi_ref::{Boundary, OsdOptions, Scheme};
use krpa_subdiv::{PrimvarRefiner, StencilTable};
use krpa_testkit::data;

#[test]
fn stencils_equal_interpolation_and_opensubdiv() {
    let shapes = data::osd_shapes().expect("osd-shapes");
    let mut failures = Vec::new();
    for s in shapes.iter().filter(|s| s.soup.num_faces() < 2000) {
        let o = OsdOptions::new(
            s.scheme.unwrap_or(Scheme::CatmullClark),
            s.boundary.unwrap_or(Boundary::EdgeOnly),
        );
        let o = match s.creasing {
            Some(c) => o.with_creasing(c),
            None => o,
        };
        let r = match common::refiner(&s.soup, &o, 2) {
            Ok(r) => r,
            Err(e) => {
                failures.push(format!("{}: krpa rejects: {e}", s.name));
                continue;
            }
        };
        let all = PrimvarRefiner::new(&r)
            .interpolate_all(&s.soup.positions)
            .unwrap();
        let st = StencilTable::refined(&r, 2).unwrap();
        let mut out = vec![[0.0; 3]; st.len()];
        st.apply(&s.soup.positions, &mut out).unwrap();
        let scale = s.soup.scale();
        if let Err(e) = krpa_testkit::compare::compare_points(&out, &all[2], 1e-13, Some(scale)) {
            failures.push(format!("{} vs interpolation: {e}", s.name));
        }
        if let Ok(osd) = ffi_ref::osd::stencils(&s.soup, &o, 2) {
            let theirs = osd.apply(&s.soup.positions).unwrap();
            if let Err(e) = krpa_testkit::compare::compare_points(&out, &theirs, 1e-12, Some(scale))
            {
                failures.push(format!("{} vs OpenSubdiv: {e}", s.name));
            }
        }
        // Limit stencils equal the limit of the interpolated level.
        let [lp, _, _] = StencilTable::limit(&r, 2, false).unwrap();
        let mut lim = vec![[0.0; 3]; lp.len()];
        lp.apply(&s.soup.positions, &mut lim).unwrap();
        let mut direct = vec![[0.0; 3]; lim.len()];
        PrimvarRefiner::new(&r)
            .limit(2, &all[2], &mut direct, None)
            .unwrap();
        if let Err(e) = krpa_testkit::compare::compare_points(&lim, &direct, 1e-13, Some(scale)) {
            failures.push(format!("{} limit stencils: {e}", s.name));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
