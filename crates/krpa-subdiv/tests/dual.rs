//! Doo-Sabin (`krpa_subdiv::doo_sabin`) against CGAL's `DooSabin_subdivision`, and the basic
//! mid-edge scheme (`krpa_subdiv::mid_edge`) against OpenMesh's `MidpointT`, on closed and
//! open polygon meshes at 1-3 steps (positions to 1e-12 of the bounding-box diagonal, same
//! faces up to order); laws, published values and a hand-computed case.

mod splits;

use ffi_ref::cgal::{self, CgalScheme};
use ffi_ref::openmesh::{self, OmScheme};
use krpa_subdiv::{SubdivError, TopologyDescriptor, doo_sabin, mid_edge};
use krpa_testkit::compare::compare_meshes;
use krpa_testkit::{shapes, strategies};
use proptest::prelude::*;
use splits::{affine, euler, run};

const TOL: f64 = 1e-12;

fn any_shape() -> BoxedStrategy<ffi_ref::MeshSoup> {
    prop_oneof![
        strategies::closed_shape(),
        strategies::open_quad_shape(),
        strategies::open_tri_shape()
    ]
    .prop_filter("interior vertex of valence 2", |s| {
        !splits::has_interior_valence_two(s)
    })
    .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Doo-Sabin = CGAL on closed and open meshes with faces of any size, 1-3 steps.
    #[test]
    fn doo_sabin_equals_cgal(s in any_shape(), steps in 1u32..=3) {
        let k = run(doo_sabin, &s, steps as usize).unwrap();
        let c = cgal::subdivide(&s, CgalScheme::DooSabin, steps).unwrap();
        prop_assert!(compare_meshes(&k[steps as usize], &c, TOL).map_err(|e| e.to_string()).is_ok(),
            "{:?}", compare_meshes(&k[steps as usize], &c, TOL));
    }

    /// Mid-edge = OpenMesh's midpoint subdivider on closed and open meshes, 1-3 steps.
    #[test]
    fn mid_edge_equals_openmesh_midpoint(s in any_shape(), steps in 1u32..=3) {
        let k = run(mid_edge, &s, steps as usize).unwrap();
        let m = openmesh::subdivide(&s, OmScheme::Midpoint, steps).unwrap();
        prop_assert!(compare_meshes(&k[steps as usize], &m, TOL).is_ok(),
            "{:?}", compare_meshes(&k[steps as usize], &m, TOL));
    }

    /// Dual laws on closed meshes: F' = V + E + F, V' = number of corners, every vertex of
    /// valence 4 after one step, Euler characteristic kept, face centroids kept.
    #[test]
    fn doo_sabin_laws(s in strategies::closed_shape()) {
        let l = run(doo_sabin, &s, 2).unwrap();
        let (v, e, f) = (s.num_vertices(), s.edges().len(), s.num_faces());
        prop_assert_eq!(l[1].num_faces(), v + e + f);
        prop_assert_eq!(l[1].num_vertices(), s.face_indices.len());
        prop_assert_eq!(euler(&l[1]), euler(&s));
        prop_assert_eq!(euler(&l[2]), euler(&s));
        let mut valence = vec![0usize; l[1].num_vertices()];
        for (a, b) in l[1].edges() {
            valence[a as usize] += 1;
            valence[b as usize] += 1;
        }
        prop_assert!(valence.iter().all(|&n| n == 4));
        // The corner rule is circulant with weights summing to 1, so a face's face-face (the
        // first F faces of the child, in order) keeps its centroid: the limit point of the
        // face is its centroid.
        let centroid = |m: &ffi_ref::MeshSoup, f: usize| {
            let face = m.face(f);
            let mut c = [0.0; 3];
            for &v in face {
                for (c, x) in c.iter_mut().zip(m.positions[v as usize]) {
                    *c += x / face.len() as f64;
                }
            }
            c
        };
        for f in 0..s.num_faces() {
            let (a, b) = (centroid(&s, f), centroid(&l[1], f));
            prop_assert!((0..3).all(|k| (a[k] - b[k]).abs() <= 1e-12 * s.scale()));
        }
    }

    /// Mid-edge laws on closed meshes: V' = E, F' = F + V, valence 4, Euler kept.
    #[test]
    fn mid_edge_laws(s in strategies::closed_shape()) {
        let l = run(mid_edge, &s, 1).unwrap();
        prop_assert_eq!(l[1].num_vertices(), s.edges().len());
        prop_assert_eq!(l[1].num_faces(), s.num_faces() + s.num_vertices());
        prop_assert_eq!(euler(&l[1]), euler(&s));
        prop_assert_eq!(l[1].edges().len(), 2 * s.edges().len());
    }

    /// Affine invariance of both schemes.
    #[test]
    fn affine_invariance(s in any_shape()) {
        for scheme in [doo_sabin as splits::SchemeFn, mid_edge] {
            let a = run(scheme, &s, 2).unwrap();
            let b = run(scheme, &s.map_positions(affine), 2).unwrap();
            prop_assert!(compare_meshes(&a[2].map_positions(affine), &b[2], TOL).is_ok());
        }
    }
}

/// Doo and Sabin 1978: at a quad the corner rule is the biquadratic B-spline rule
/// (9 p + 3 (q + r) + s) / 16, the tensor product of (3/4, 1/4) with itself, so it
/// reproduces bilinear functions: on the grid lifted to z = x y every new point stays on it.
#[test]
fn regular_grid_is_biquadratic() {
    let g = shapes::grid(4, 4).map_positions(|p| [p[0], p[1], p[0] * p[1]]);
    let l = run(doo_sabin, &g, 2).unwrap();
    for p in &l[2].positions {
        assert!((p[2] - p[0] * p[1]).abs() < 1e-13, "{p:?}");
    }
}

/// A triangle's corner weights: alpha_0 = (3 + 5) / 12 = 2/3, alpha_1 = alpha_2 =
/// (3 + 2 cos(2 pi / 3)) / 12 = 1/6; the tetrahedron's first corner point, computed by hand.
#[test]
fn doo_sabin_triangle_by_hand() {
    let t = shapes::tetrahedron();
    let l = run(doo_sabin, &t, 1).unwrap();
    let f = t.face(0);
    let (a, b, c) = (
        t.positions[f[0] as usize],
        t.positions[f[1] as usize],
        t.positions[f[2] as usize],
    );
    let want: Vec<f64> = (0..3).map(|k| (4.0 * a[k] + b[k] + c[k]) / 6.0).collect();
    for (got, want) in l[1].positions[0].iter().zip(&want) {
        assert!((got - want).abs() < 1e-15);
    }
    // The tetrahedron becomes the truncated tetrahedron's combinatorics: 4 triangles from the
    // faces, 6 quads from the edges, 4 triangles from the vertices.
    let mut sizes = l[1].face_sizes.clone();
    sizes.sort_unstable();
    assert_eq!(sizes, [3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4]);
}

/// Peters and Reif 1997 by hand: one mid-edge step on the cube gives the cuboctahedron (12
/// edge midpoints, 6 squares and 8 triangles), a second step the 24 midpoints of the
/// cuboctahedron's edges with 6 + 8 + 12 faces.
#[test]
fn mid_edge_cube_by_hand() {
    let c = shapes::cube();
    let l = run(mid_edge, &c, 2).unwrap();
    assert_eq!((l[1].num_vertices(), l[1].num_faces()), (12, 14));
    let mut sizes = l[1].face_sizes.clone();
    sizes.sort_unstable();
    assert_eq!(sizes, [3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4]);
    // An edge midpoint of the cube has one coordinate at the centre, the others extreme.
    let (lo, hi) = c.bounding_box();
    let mid: Vec<f64> = (0..3).map(|k| (lo[k] + hi[k]) / 2.0).collect();
    for p in &l[1].positions {
        let central = (0..3).filter(|&k| (p[k] - mid[k]).abs() < 1e-15).count();
        assert_eq!(central, 1, "{p:?}");
    }
    assert_eq!((l[2].num_vertices(), l[2].num_faces()), (24, 26));
}

/// Where krpa differs from CGAL: an interior vertex of valence 2 (two quads sharing two
/// edges) would become a face of two vertices. CGAL's Doo-Sabin makes that 2-gon; krpa
/// reports the vertex (a 2-gon is not a polygon a `TopologyDescriptor` can hold).
#[test]
fn valence_two_is_an_error_where_cgal_makes_a_two_gon() {
    let s = shapes::fan(2, true);
    let c = cgal::subdivide(&s, CgalScheme::DooSabin, 1).unwrap();
    assert!(c.face_sizes.contains(&2));
    let e = run(doo_sabin, &s, 1).unwrap_err();
    assert_eq!(
        e,
        SubdivError::LowValence {
            scheme: "Doo-Sabin",
            vertex: 0,
            valence: 2
        }
    );
    let e = run(mid_edge, &s, 1).unwrap_err();
    assert_eq!(
        e,
        SubdivError::LowValence {
            scheme: "mid-edge",
            vertex: 0,
            valence: 2
        }
    );
}

/// Two mid-edge steps by hand (Peters and Reif 1997): the second step takes midpoints of the
/// edges between midpoints of consecutive edges of a face, so on a quad torus the level-2
/// points are exactly `(p_prev + 2 p + p_next) / 4` over every corner `p` of every face, one
/// per corner (V2 = 4 F0).
#[test]
fn mid_edge_two_steps_by_hand() {
    let t = shapes::quad_torus(5, 4);
    let l = run(mid_edge, &t, 2).unwrap();
    let mut want = Vec::new();
    for f in t.faces() {
        let n = f.len();
        for i in 0..n {
            let (a, b, c) = (f[(i + n - 1) % n], f[i], f[(i + 1) % n]);
            let (pa, pb, pc) = (
                t.positions[a as usize],
                t.positions[b as usize],
                t.positions[c as usize],
            );
            want.push([0, 1, 2].map(|k| (pa[k] + 2.0 * pb[k] + pc[k]) / 4.0));
        }
    }
    assert_eq!(l[2].num_vertices(), 4 * t.num_faces());
    krpa_testkit::compare::match_points(&l[2].positions, &want, 1e-12 * t.scale()).unwrap();
}

#[test]
fn errors_name_the_element() {
    let d = TopologyDescriptor::new(5, &[3, 3], &[0, 1, 2, 0, 3, 4]);
    assert_eq!(
        doo_sabin(&d, &[[0.0; 3]; 5], 1).unwrap_err(),
        SubdivError::NonManifoldVertex { vertex: 0 }
    );
    let d = TopologyDescriptor::new(4, &[4, 4], &[0, 1, 2, 3, 0, 1, 2, 3]);
    assert_eq!(
        mid_edge(&d, &[[0.0; 3]; 4], 1).unwrap_err(),
        SubdivError::NonManifoldEdge {
            from: 0,
            to: 1,
            face: 1
        }
    );
    // A corner tag is accepted (creases are on the engine); on a boundary vertex it
    // changes nothing (boundary vertices make no faces).
    let plain = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    let d = plain.with_corners(&[0], &[1.0]);
    let p: Vec<[f64; 3]> = (0..4).map(|i| [i as f64, (i * i) as f64, 0.0]).collect();
    assert_eq!(
        doo_sabin(&d, &p, 2).unwrap()[2].points,
        doo_sabin(&plain, &p, 2).unwrap()[2].points
    );
}
