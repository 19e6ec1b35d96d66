//! The production meshes of `tests/data/meshes` (converted from jdupuy/HalfedgeCatmullClark,
//! see its README) refined by Catmull-Clark to levels 1-3 under edge-only and
//! edge-and-corner boundaries, with their crease tags: equal to OpenSubdiv 3.5 face for face
//! (index for index) and in positions to 1e-12 of the bounding-box diagonal. ArmorGuy, whose
//! sharpness 1 to 4 tells the crease methods apart, also under Chaikin creasing.

mod common;

use ffi_ref::{Boundary, Creasing, OsdOptions};
use krpa_testkit::data;

fn check(name: &str) {
    check_with(name, Creasing::Uniform);
}

fn check_with(name: &str, creasing: Creasing) {
    let path = data::data_dir().join("meshes").join(format!("{name}.obj"));
    let shape = data::load_obj(&path).expect("production mesh");
    assert!(
        shape.soup.num_faces() > 700,
        "{name}: {} faces",
        shape.soup.num_faces()
    );
    for b in [Boundary::EdgeOnly, Boundary::EdgeAndCorner] {
        let o = OsdOptions::catmull_clark(b).with_creasing(creasing);
        assert_eq!(
            common::compare_refinement(name, &shape.soup, &o, 3, 1e-12),
            Ok(true),
            "{name} {b:?}"
        );
    }
}

macro_rules! meshes {
    ($($test:ident => $name:literal),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                check($name);
            }
        )*
    };
}

meshes! {
    armorguy_levels_1_to_3 => "ArmorGuy",
    bigguy_levels_1_to_3 => "Bigguy",
    bishop_levels_1_to_3 => "Bishop",
    car_levels_1_to_3 => "Car",
    imrod_levels_1_to_3 => "Imrod",
    monsterfrog_levels_1_to_3 => "Monsterfrog",
    rook_levels_1_to_3 => "Rook",
    t_rex_levels_1_to_3 => "T-Rex",
}

#[test]
fn armorguy_chaikin_levels_1_to_3() {
    check_with("ArmorGuy", Creasing::Chaikin);
}

#[test]
fn all_production_meshes_are_tested() {
    let names: Vec<String> = data::production_meshes()
        .expect("production meshes")
        .into_iter()
        .map(|s| s.name)
        .collect();
    assert_eq!(
        names,
        [
            "ArmorGuy",
            "Bigguy",
            "Bishop",
            "Car",
            "Imrod",
            "Monsterfrog",
            "Rook",
            "T-Rex"
        ]
    );
}
