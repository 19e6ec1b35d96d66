//! The C++ peer of `krpa subdivide -o OUT.obj` (`Prepared::subdivide_to_obj`) writes what
//! OpenSubdiv's oracle path refines: the same last-level faces and, through `%.17g`, the same
//! doubles bit for bit.

use ffi_ref::osd_bench::Prepared;
use ffi_ref::{Boundary, OsdOptions, osd};
use krpa_testkit::data;

#[test]
fn subdivide_to_obj_writes_the_refined_level_exactly() {
    let shape = data::load_obj(&data::data_path("osd-shapes/catmark_cube_creases1.obj")).unwrap();
    let o = OsdOptions::catmull_clark(Boundary::EdgeAndCorner);
    let path = std::env::temp_dir().join(format!("krpa-ffi-peer-{}.obj", std::process::id()));
    let bytes = Prepared::new(&shape.soup)
        .unwrap()
        .subdivide_to_obj(&o, 2, &path)
        .unwrap();
    let written = data::load_obj(&path).unwrap();
    assert_eq!(std::fs::metadata(&path).unwrap().len(), bytes);
    std::fs::remove_file(&path).unwrap();
    let want = osd::refine_uniform(&shape.soup, &o, 2)
        .unwrap()
        .pop()
        .unwrap();
    assert_eq!(written.soup.positions, want.positions);
    assert_eq!(written.soup.face_sizes, want.face_sizes);
    assert_eq!(written.soup.face_indices, want.face_indices);
}

#[test]
fn subdivide_to_obj_reports_an_unwritable_path() {
    let shape = data::load_obj(&data::data_path("osd-shapes/catmark_cube.obj")).unwrap();
    let o = OsdOptions::catmull_clark(Boundary::EdgeOnly);
    let e = Prepared::new(&shape.soup)
        .unwrap()
        .subdivide_to_obj(&o, 1, std::path::Path::new("/nonexistent-dir/x.obj"))
        .unwrap_err();
    assert!(matches!(e, ffi_ref::FfiError::Rejected { .. }), "{e}");
}
