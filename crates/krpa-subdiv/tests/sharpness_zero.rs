//! Sharpness 0 is no crease: for each of the eight schemes, a mesh whose every edge and
//! vertex is tagged with sharpness 0 refines to exactly (bit for bit) the untagged result
//! (issue 13, acceptance "sharpness 0 equals the untagged result exactly"; 256 cases each).

use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{
    PolyMesh, PrimvarRefiner, Refiner, SubdivError, TopologyDescriptor, butterfly, doo_sabin,
    kobbelt, mid_edge, sqrt3,
};
use krpa_testkit::MeshSoup;
use krpa_testkit::strategies::{closed_shape, closed_tri_shape, open_quad_shape, open_tri_shape};
use proptest::prelude::*;

/// Every edge of `soup` (as vertex pairs, each once) and every vertex.
fn all_edges(soup: &MeshSoup) -> Vec<[u32; 2]> {
    let mut e = Vec::new();
    let mut at = 0;
    for &n in &soup.face_sizes {
        let f = &soup.face_indices[at..at + n as usize];
        for j in 0..f.len() {
            let (a, b) = (f[j], f[(j + 1) % f.len()]);
            e.push([a.min(b), a.max(b)]);
        }
        at += n as usize;
    }
    e.sort_unstable();
    e.dedup();
    e
}

fn refined(scheme: SchemeKind, d: &TopologyDescriptor<'_>, p: &[[f64; 3]]) -> Vec<Vec<[f64; 3]>> {
    let mut r = Refiner::new(scheme, Options::default(), d).unwrap();
    r.refine_uniform(2).unwrap();
    PrimvarRefiner::new(&r).interpolate_all(p).unwrap()
}

type Own =
    fn(&TopologyDescriptor<'_>, &[[f64; 3]], usize) -> Result<Vec<PolyMesh<[f64; 3]>>, SubdivError>;

/// Untagged and zero-tagged runs of every scheme that takes `soup`.
fn check(soup: &MeshSoup, refiner: &[SchemeKind], own: &[(&str, Own)]) {
    let creases = all_edges(soup);
    let zeros = vec![0.0f32; creases.len()];
    let corners: Vec<u32> = (0..soup.num_vertices() as u32).collect();
    let corner_zeros = vec![0.0f32; corners.len()];
    let plain = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let tagged = plain
        .with_creases(&creases, &zeros)
        .with_corners(&corners, &corner_zeros);
    for &s in refiner {
        assert_eq!(
            refined(s, &tagged, &soup.positions),
            refined(s, &plain, &soup.positions),
            "{s:?}"
        );
    }
    for (name, f) in own {
        let a = f(&plain, &soup.positions, 2);
        let b = f(&tagged, &soup.positions, 2);
        assert_eq!(a, b, "{name}");
        assert!(a.is_ok(), "{name}: {a:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn zero_sharpness_equals_untagged_on_polygon_meshes(soup in closed_shape()) {
        check(
            &soup,
            &[SchemeKind::CatmullClark, SchemeKind::Bilinear],
            &[("doo-sabin", doo_sabin::<[f64; 3]>), ("mid-edge", mid_edge::<[f64; 3]>)],
        );
    }

    #[test]
    fn zero_sharpness_equals_untagged_on_triangle_meshes(soup in closed_tri_shape()) {
        check(
            &soup,
            &[SchemeKind::Loop],
            &[("sqrt3", sqrt3::<[f64; 3]>), ("butterfly", butterfly::<[f64; 3]>)],
        );
    }

    #[test]
    fn zero_sharpness_equals_untagged_on_open_meshes(
        quads in open_quad_shape(),
        tris in open_tri_shape(),
        (m, n) in (3u32..7, 3u32..6),
    ) {
        check(&quads, &[SchemeKind::CatmullClark, SchemeKind::Bilinear], &[]);
        check(&tris, &[SchemeKind::Loop], &[("sqrt3", sqrt3::<[f64; 3]>), ("butterfly", butterfly::<[f64; 3]>)]);
        // Kobbelt on regular nets: a quad torus and a grid.
        let torus = krpa_testkit::shapes::quad_torus(m, n);
        check(&torus, &[], &[("kobbelt", kobbelt::<[f64; 3]>)]);
        let grid = krpa_testkit::shapes::grid(m, n);
        check(&grid, &[], &[("kobbelt", kobbelt::<[f64; 3]>)]);
    }
}

#[test]
fn own_schemes_check_tags_as_the_refiner_does() {
    let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    let p = [[0.0; 3]; 4];
    let e = doo_sabin(&d.with_creases(&[[0, 1]], &[-1.0]), &p, 1).unwrap_err();
    assert!(
        matches!(
            e,
            krpa_subdiv::SubdivError::NegativeSharpness {
                what: "crease",
                index: 0,
                ..
            }
        ),
        "{e}"
    );
    let e = mid_edge(&d.with_corners(&[0], &[f32::NAN]), &p, 1).unwrap_err();
    assert!(
        matches!(
            e,
            krpa_subdiv::SubdivError::NanSharpness {
                what: "corner",
                index: 0
            }
        ),
        "{e}"
    );
    let e = mid_edge(&d.with_creases(&[[0, 1]], &[]), &p, 1).unwrap_err();
    assert!(
        matches!(
            e,
            krpa_subdiv::SubdivError::TagLengthMismatch {
                what: "creases",
                ..
            }
        ),
        "{e}"
    );
    // Kobbelt, Doo-Sabin and mid-edge have crease rules: a semi-sharp crease refines.
    assert!(kobbelt(&d.with_creases(&[[0, 1]], &[0.5]), &p, 1).is_ok());
    assert!(doo_sabin(&d.with_creases(&[[0, 1]], &[0.5]), &p, 1).is_ok());
    assert!(mid_edge(&d.with_creases(&[[0, 1]], &[0.5]), &p, 1).is_ok());
}
