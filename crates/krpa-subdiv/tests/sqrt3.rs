//! Kobbelt's sqrt(3) (`krpa_subdiv::sqrt3`) against OpenMesh's `Sqrt3T` and CGAL's
//! `Sqrt3_subdivision` on closed and open triangle meshes at 1-3 steps (positions to 1e-12 of
//! the bounding-box diagonal, same faces up to order), and its laws and published values.

mod splits;

use ffi_ref::cgal::{self, CgalScheme};
use ffi_ref::openmesh::{self, OmScheme};
use krpa_scheme::Sqrt3;
use krpa_subdiv::{PolyMesh, SubdivError, TopologyDescriptor, sqrt3, sqrt3_limit};
use krpa_testkit::compare::compare_meshes;
use krpa_testkit::{shapes, strategies};
use proptest::prelude::*;
use splits::{affine, boundary_edges, euler, run};

const TOL: f64 = 1e-12;

fn same_as_oracles(s: &ffi_ref::MeshSoup, steps: u32) -> Result<(), TestCaseError> {
    let k = run(sqrt3, s, steps as usize).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let last = &k[steps as usize];
    let om = openmesh::subdivide(s, OmScheme::Sqrt3, steps).unwrap();
    let cg = cgal::subdivide(s, CgalScheme::Sqrt3, steps).unwrap();
    compare_meshes(last, &om, TOL).map_err(|e| TestCaseError::fail(format!("vs OpenMesh: {e}")))?;
    compare_meshes(last, &cg, TOL).map_err(|e| TestCaseError::fail(format!("vs CGAL: {e}")))?;
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Closed triangle meshes: krpa = OpenMesh = CGAL at 1-3 steps.
    #[test]
    fn closed_meshes_equal_openmesh_and_cgal(s in strategies::closed_tri_shape(), steps in 1u32..=3) {
        same_as_oracles(&s, steps)?;
    }

    /// Open triangle meshes (grids, fans): the boundary rule (fixed in odd steps, trisected
    /// by (1, 16, 10) / 27 and (4, 19, 4) / 27 in even steps) equals both oracles.
    #[test]
    fn open_meshes_equal_openmesh_and_cgal(s in strategies::open_tri_shape(), steps in 1u32..=3) {
        same_as_oracles(&s, steps)?;
    }

    /// Affine invariance: refining the mapped mesh = mapping the refined mesh.
    #[test]
    fn affine_invariance(s in prop_oneof![strategies::closed_tri_shape(), strategies::open_tri_shape()]) {
        let a = run(sqrt3, &s, 2).unwrap();
        let b = run(sqrt3, &s.map_positions(affine), 2).unwrap();
        prop_assert!(compare_meshes(&a[2].map_positions(affine), &b[2], TOL).is_ok());
    }

    /// Euler characteristic kept; a closed mesh triples its faces and gains one vertex per
    /// face; an open one trisects its boundary every second step.
    #[test]
    fn counts_and_euler(s in prop_oneof![strategies::closed_tri_shape(), strategies::open_tri_shape()]) {
        let l = run(sqrt3, &s, 3).unwrap();
        for k in 1..4 {
            prop_assert_eq!(euler(&l[k]), euler(&s));
            let b = boundary_edges(&l[k - 1]);
            let expected_b = if k % 2 == 0 { 3 * b } else { b };
            prop_assert_eq!(boundary_edges(&l[k]), expected_b);
            if b == 0 {
                prop_assert_eq!(l[k].num_faces(), 3 * l[k - 1].num_faces());
                prop_assert_eq!(l[k].num_vertices(), l[k - 1].num_vertices() + l[k - 1].num_faces());
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The limit mask beta_n = 3 alpha_n / (1 + 3 alpha_n) is the left eigenvector of the
    /// vertex's subdivision matrix: computed from levels 0, 1 and 2 it gives the same point
    /// for every base vertex (to 1e-12 of the size), and the refined vertices converge to it
    /// at the rate of the second eigenvalue.
    #[test]
    fn limit_is_invariant_under_refinement(s in strategies::closed_tri_shape()) {
        let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices);
        let levels = sqrt3(&d, &s.positions, 2).unwrap();
        let limits: Vec<Vec<[f64; 3]>> = levels.iter().map(|l| sqrt3_limit(l).unwrap()).collect();
        let tol = 1e-12 * s.scale();
        let dist = |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt();
        for (v, &lim) in limits[0].iter().enumerate() {
            prop_assert!(dist(lim, limits[1][v]) <= tol && dist(lim, limits[2][v]) <= tol);
            // p - (mean of the ring) is the left eigenvector of the other eigenvalue,
            // 2/3 - alpha_n = (2 + 2 cos(2 pi / n)) / 9 <= 4/9, and the distance to the limit
            // is a multiple of it: two steps shrink it by (4/9)^2 < 1/4 at least.
            let (d0, d2) = (dist(levels[0].points[v], lim), dist(levels[2].points[v], lim));
            prop_assert!(d2 <= 0.25 * d0 + tol, "{d0} {d2}");
        }
    }
}

#[test]
fn limit_needs_a_closed_mesh() {
    let g = shapes::tri_grid(2, 2);
    let m = PolyMesh {
        face_sizes: g.face_sizes.clone(),
        face_vertices: g.face_indices.clone(),
        points: g.positions.clone(),
    };
    assert_eq!(
        sqrt3_limit(&m).unwrap_err(),
        SubdivError::Boundary {
            what: "sqrt3 limit positions",
            vertex: 0
        }
    );
}

/// Kobbelt 2000 (sqrt(3)-Subdivision, SIGGRAPH): alpha_n = (4 - 2 cos(2 pi / n)) / 9, so alpha_6 = 1/3 (the regular
/// vertex keeps 2/3 of itself and takes 1/18 from each neighbour), alpha_3 = 5/9.
#[test]
fn published_alpha() {
    assert!((Sqrt3::alpha(6) - 1.0 / 3.0).abs() < 1e-15);
    assert!((Sqrt3::alpha(3) - 5.0 / 9.0).abs() < 1e-15);
    // A regular planar vertex stays in its plane and, by symmetry, in place.
    let fan = shapes::fan(6, false);
    let l = run(sqrt3, &fan, 1).unwrap();
    assert!(l[1].positions[0].iter().all(|x| x.abs() < 1e-15));
}

/// Two steps of sqrt(3) are a triadic split: on a closed mesh 9 faces per face.
#[test]
fn two_steps_are_triadic() {
    let s = shapes::icosahedron();
    let l = run(sqrt3, &s, 2).unwrap();
    assert_eq!(l[2].num_faces(), 9 * 20);
}

/// The boundary of a flat triangle grid stays on its line in odd steps (fixed) and, away from
/// the corners, in even steps (the ternary B-spline rule reproduces straight lines).
#[test]
fn straight_boundary_stays_straight() {
    let g = shapes::tri_grid(3, 2);
    let l = run(sqrt3, &g, 2).unwrap();
    let ys: Vec<f64> = g.positions.iter().map(|p| p[1]).collect();
    let (lo, hi) = (
        ys.iter().cloned().fold(f64::MAX, f64::min),
        ys.iter().cloned().fold(f64::MIN, f64::max),
    );
    for s in &l[1..] {
        let on_line = s
            .positions
            .iter()
            .filter(|p| (p[1] - lo).abs() < 1e-12)
            .count();
        let on_top = s
            .positions
            .iter()
            .filter(|p| (p[1] - hi).abs() < 1e-12)
            .count();
        assert!(on_line >= 4 && on_top >= 4);
    }
    // Level 2 trisects the 3 bottom edges into 10 points; the two corners and the two
    // points next to them take 4/27 resp. 1/27 of the corner's neighbour on the side
    // boundary and leave the line, the other 6 stay on it.
    assert_eq!(
        l[2].positions
            .iter()
            .filter(|p| (p[1] - lo).abs() < 1e-12)
            .count(),
        6
    );
}

#[test]
fn errors_name_the_element() {
    let q = shapes::cube();
    let e = run(sqrt3, &q, 1).unwrap_err();
    assert_eq!(
        e,
        SubdivError::NotTriangle {
            scheme: "sqrt3",
            face: 0,
            size: 4
        }
    );
    // Three triangles on one edge.
    let d = TopologyDescriptor::new(5, &[3, 3, 3], &[0, 1, 2, 1, 0, 3, 0, 1, 4]);
    let e = sqrt3(&d, &[[0.0; 3]; 5], 1).unwrap_err();
    assert_eq!(
        e,
        SubdivError::NonManifoldEdge {
            from: 0,
            to: 1,
            face: 2
        }
    );
    let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    assert_eq!(
        sqrt3(&d, &[[0.0; 3]; 2], 1).unwrap_err(),
        SubdivError::PointCount {
            num_vertices: 3,
            points: 2
        }
    );
    let d = TopologyDescriptor::new(3, &[3], &[0, 1, 5]);
    assert!(matches!(
        sqrt3(&d, &[[0.0; 3]; 3], 1),
        Err(SubdivError::VertexOutOfRange {
            face: 0,
            corner: 2,
            ..
        })
    ));
    let d = TopologyDescriptor::new(3, &[3], &[0, 1, 1]);
    assert_eq!(
        sqrt3(&d, &[[0.0; 3]; 3], 1).unwrap_err(),
        SubdivError::RepeatedVertex { face: 0, vertex: 1 }
    );
    // A hole is refined and its children left out: the one triangle leaves no face.
    let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]).with_holes(&[0]);
    let all = sqrt3(&d, &[[0.0; 3]; 3], 1).unwrap();
    assert_eq!((all[1].points.len(), all[1].face_sizes.len()), (4, 0));
    // Two fans sharing vertex 0 (a bow tie).
    let d = TopologyDescriptor::new(5, &[3, 3], &[0, 1, 2, 0, 3, 4]);
    assert_eq!(
        sqrt3(&d, &[[0.0; 3]; 5], 1).unwrap_err(),
        SubdivError::NonManifoldVertex { vertex: 0 }
    );
    let d = TopologyDescriptor::new(3, &[3], &[0, 1]);
    assert!(matches!(
        sqrt3(&d, &[[0.0; 3]; 3], 1),
        Err(SubdivError::IndexCountMismatch { .. })
    ));
    let d = TopologyDescriptor::new(3, &[2], &[0, 1]);
    assert!(matches!(
        sqrt3(&d, &[[0.0; 3]; 3], 1),
        Err(SubdivError::DegenerateFace { face: 0, size: 2 })
    ));
}
