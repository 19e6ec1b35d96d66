//! The refinement engine's splits for the schemes beyond OpenSubdiv's (sqrt(3), Doo-Sabin,
//! butterfly, mid-edge, Kobbelt, interpolating sqrt(3)): the public one-call functions
//! (checked against OpenMesh, CGAL and krpa-curve in their own test files) are the engine's
//! levels, faces in order and points bit for bit, with the engine's errors, on random closed
//! and open meshes at 1 to 3 levels; `Refiner::estimate` bounds the built counts (exact on
//! closed meshes); the rules that are not defined are typed errors; stencils, threads and
//! sharpness 0.

mod common;

use ffi_ref::MeshSoup;
use krpa_scheme::{Options, SchemeKind, Split};
use krpa_subdiv::{
    PolyMesh, PrimvarRefiner, Refiner, SubdivError, TopologyDescriptor, butterfly, doo_sabin,
    interpolating_sqrt3, kobbelt, mid_edge, sqrt3,
};
use krpa_testkit::{shapes, strategies};
use proptest::prelude::*;

type Run =
    fn(&TopologyDescriptor<'_>, &[[f64; 3]], usize) -> Result<Vec<PolyMesh<[f64; 3]>>, SubdivError>;

/// A face rotated to start at its smallest index (orientation kept).
fn canonical(face: &[u32]) -> Vec<u32> {
    let k = (0..face.len()).min_by_key(|&k| face[k]).unwrap_or(0);
    face[k..].iter().chain(&face[..k]).copied().collect()
}

fn sorted_faces<'a>(
    faces: impl Iterator<Item = &'a [u32]>,
    rename: impl Fn(u32) -> u32,
) -> Vec<Vec<u32>> {
    let mut out: Vec<Vec<u32>> = faces
        .map(|f| canonical(&f.iter().map(|&v| rename(v)).collect::<Vec<_>>()))
        .collect();
    out.sort_unstable();
    out
}

fn poly_faces(m: &PolyMesh<[f64; 3]>) -> Vec<Vec<u32>> {
    let mut at = 0usize;
    let faces: Vec<&[u32]> = m
        .face_sizes
        .iter()
        .map(|&n| {
            let f = &m.face_vertices[at..at + n as usize];
            at += n as usize;
            f
        })
        .collect();
    sorted_faces(faces.into_iter(), |v| v)
}

/// Refines `soup` with `scheme` on the engine and with `own`, and compares every level's
/// faces (in order), or that both fail with the same error.
fn same_faces(scheme: SchemeKind, own: Run, soup: &MeshSoup, levels: usize) -> Result<(), String> {
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let theirs = own(&d, &soup.positions, levels);
    let ours = Refiner::new(scheme, Options::default(), &d).and_then(|mut r| {
        r.refine_uniform(levels)?;
        Ok(r)
    });
    let (theirs, r) = match (theirs, ours) {
        (Ok(t), Ok(r)) => (t, r),
        // The same error where the rule is not defined.
        (Err(a), Err(b)) if a == b => return Ok(()),
        (a, b) => return Err(format!("own {:?} vs engine {:?}", a.err(), b.err())),
    };
    let estimate = r.estimate(levels);
    for l in 1..=levels {
        let lev = r.level(l);
        let faces = r.faces(l);
        let sizes: Vec<u32> = faces.iter().map(|f| f.len() as u32).collect();
        if sizes != theirs[l].face_sizes || faces.vertices() != theirs[l].face_vertices {
            return Err(format!("{scheme:?} level {l}: faces differ"));
        }
        // The full level (built on demand for the newest) has the same faces.
        let full = sorted_faces((0..lev.num_faces()).map(|f| lev.face_vertices(f)), |v| v);
        if full != poly_faces(&theirs[l]) {
            return Err(format!("{scheme:?} level {l}: full level's faces differ"));
        }
        if lev.num_vertices() != theirs[l].points.len() {
            return Err(format!("{scheme:?} level {l}: vertex counts differ"));
        }
        // The estimate bounds the counts; estimate and level agree on the base level.
        let e = estimate[l.min(estimate.len() - 1)];
        let counts = [
            lev.num_vertices(),
            lev.num_edges(),
            lev.num_faces(),
            lev.num_face_vertices(),
        ];
        let bound = [e.vertices, e.edges, e.faces, e.corners];
        if counts.iter().zip(&bound).any(|(c, b)| c > b) {
            return Err(format!(
                "{scheme:?} level {l}: {counts:?} over the estimate {bound:?}"
            ));
        }
        let closed = (0..soup.num_vertices()).all(|v| !r.level(0).is_vertex_boundary(v));
        if closed && counts != bound {
            return Err(format!(
                "{scheme:?} level {l}: {counts:?} != estimate {bound:?} on a closed mesh"
            ));
        }
    }
    Ok(())
}

fn tri_shape() -> BoxedStrategy<MeshSoup> {
    prop_oneof![strategies::closed_tri_shape(), strategies::open_tri_shape()].boxed()
}

fn any_shape() -> BoxedStrategy<MeshSoup> {
    prop_oneof![
        strategies::closed_tri_shape(),
        strategies::open_tri_shape(),
        strategies::closed_quad_shape(),
        strategies::open_quad_shape(),
        strategies::closed_shape(),
    ]
    .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn sqrt3_split_equals_its_own_function(s in tri_shape(), levels in 1usize..=3) {
        let r = same_faces(SchemeKind::Sqrt3, sqrt3, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
        let r = same_faces(SchemeKind::InterpolatingSqrt3, interpolating_sqrt3, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
    }

    #[test]
    fn butterfly_split_equals_its_own_function(s in tri_shape(), levels in 1usize..=3) {
        let r = same_faces(SchemeKind::Butterfly, butterfly, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
    }

    #[test]
    fn dual_splits_equal_their_own_functions(s in any_shape(), levels in 1usize..=2) {
        let r = same_faces(SchemeKind::DooSabin, doo_sabin, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
        let r = same_faces(SchemeKind::MidEdge, mid_edge, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
    }
}

/// Kobbelt on regular quad nets: grids and tori.
#[test]
fn kobbelt_split_equals_its_own_function() {
    let mut checked = 0;
    for (m, n) in [(2, 2), (3, 5), (4, 3)] {
        for s in [shapes::grid(m, n), shapes::quad_torus(m + 2, n + 2)] {
            same_faces(SchemeKind::Kobbelt, kobbelt, &s, 2).unwrap();
            checked += 1;
        }
    }
    assert_eq!(checked, 6);
}

/// Each scheme's split and capability table, and the sqrt(3) alternation: level 1 keeps a
/// boundary edge's triangle, level 2 trisects it.
#[test]
fn splits_and_capabilities() {
    let expect = [
        (SchemeKind::Bilinear, Split::ToQuads),
        (SchemeKind::CatmullClark, Split::ToQuads),
        (SchemeKind::Loop, Split::ToTriangles),
        (SchemeKind::Sqrt3, Split::Sqrt3),
        (SchemeKind::DooSabin, Split::Dual),
        (SchemeKind::Butterfly, Split::ToTriangles),
        (SchemeKind::MidEdge, Split::MidEdge),
        (SchemeKind::Kobbelt, Split::ToQuads),
        (SchemeKind::InterpolatingSqrt3, Split::Sqrt3),
    ];
    assert_eq!(expect.len(), SchemeKind::ALL.len());
    for (k, s) in expect {
        assert_eq!(k.split(), s, "{k:?}");
        // Every scheme, the six beyond OpenSubdiv's included, takes creases and corners.
        assert!(k.supports_creases(), "{k:?}");
    }
    let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    let mut r = Refiner::new(SchemeKind::Sqrt3, Options::default(), &d).unwrap();
    r.refine_uniform(2).unwrap();
    // One triangle: three around its centre, then each boundary edge trisected.
    assert_eq!((r.level(1).num_vertices(), r.level(1).num_faces()), (4, 3));
    assert_eq!((r.level(2).num_vertices(), r.level(2).num_faces()), (10, 9));
}

/// Where a rule is not defined, `Refiner::new` names the element; the weights are not on
/// the engine yet, which is a typed error too.
#[test]
fn undefined_rules_are_typed_errors() {
    let quad = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    for k in [SchemeKind::Sqrt3, SchemeKind::Butterfly, SchemeKind::Loop] {
        let e = Refiner::new(k, Options::default(), &quad).unwrap_err();
        assert_eq!(
            e,
            SubdivError::NotTriangle {
                scheme: k.name(),
                face: 0,
                size: 4
            }
        );
    }
    let tri = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    let e = Refiner::new(SchemeKind::Kobbelt, Options::default(), &tri).unwrap_err();
    assert_eq!(
        e,
        SubdivError::NotQuad {
            scheme: "Kobbelt",
            face: 0,
            size: 3
        }
    );
    // An edge in three faces.
    let fv = [0, 1, 2, 1, 0, 3, 0, 1, 4];
    let d = TopologyDescriptor::new(5, &[3; 3], &fv);
    let e = Refiner::new(SchemeKind::DooSabin, Options::default(), &d).unwrap_err();
    assert!(
        matches!(e, SubdivError::NonManifoldEdge { from: 0, to: 1, .. }),
        "{e:?}"
    );
    // Interpolating sqrt(3) takes creases now (its ternary four-point rule).
    let creased = tri.with_creases(&[[0, 1]], &[2.0]);
    assert!(Refiner::new(SchemeKind::InterpolatingSqrt3, Options::default(), &creased).is_ok());
    // Boundary mode none makes holes of the faces at a boundary (OpenSubdiv's rule), which
    // every scheme refines: the one face of an open mesh is a hole.
    let none = Options {
        boundary: krpa_scheme::BoundaryInterpolation::None,
        ..Options::default()
    };
    for k in SchemeKind::ALL.into_iter().filter(|k| !k.is_opensubdiv()) {
        let open = if k.required_face_size() == Some(4) {
            &quad
        } else {
            &tri
        };
        let mut r = Refiner::new(k, none, open).unwrap();
        r.refine_uniform(1).unwrap();
        assert!(r.faces(0).is_hole(0), "{k:?}");
        assert!(
            (0..r.faces(1).len()).all(|f| r.faces(1).is_hole(f)),
            "{k:?}"
        );
    }
    let (p, sizes, fv) = (0..4u32, [3u32; 4], [0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2]);
    let tetra = TopologyDescriptor::new(p.len(), &sizes, &fv);
    assert!(Refiner::new(SchemeKind::Sqrt3, none, &tetra).is_ok());
    // Kobbelt at a boundary vertex of four edges (an open fan of three quads): defined.
    let fv = [0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 7];
    let d = TopologyDescriptor::new(8, &[4; 3], &fv);
    assert!(Refiner::new(SchemeKind::Kobbelt, Options::default(), &d).is_ok());
    // Holes: taken by every scheme (the sqrt(3) and dual splits flag the child faces that
    // overlap a hole; tests/holes_own.rs).
    for k in SchemeKind::ALL.into_iter().filter(|k| !k.is_opensubdiv()) {
        let open = if k.required_face_size() == Some(4) {
            &quad
        } else {
            &tri
        };
        let holed = open.with_holes(&[0]);
        assert!(Refiner::new(k, Options::default(), &holed).is_ok(), "{k:?}");
    }
    // Every scheme's weights are on the engine: butterfly keeps the corners of one triangle
    // and puts each edge point at the four-point rule of the boundary polygon (the mean
    // of the edge's ends there).
    let mut r = Refiner::new(SchemeKind::Butterfly, Options::default(), &tri).unwrap();
    r.refine_uniform(1).unwrap();
    let v = PrimvarRefiner::new(&r)
        .interpolate(1, &[0.0f64, 16.0, 32.0])
        .unwrap();
    assert_eq!(&v[..3], &[0.0, 16.0, 32.0]);
    // Edge 0 -> 1: (-32 + 9 * 0 + 9 * 16 - 32) / 16 = 5.
    assert_eq!(v[r.refinement(0).edge_child_vertex(0)], 5.0);
}

/// The engine's points (`PrimvarRefiner` over the step's weight table, built from
/// krpa-scheme's rule functions on `Level` neighbourhoods) are the own function's, vertex
/// for vertex and bit for bit; `Ok` when the own function refuses the mesh (`same_faces`
/// checks that the engine refuses it alike).
fn same_points(scheme: SchemeKind, own: Run, soup: &MeshSoup, levels: usize) -> Result<(), String> {
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let Ok(theirs) = own(&d, &soup.positions, levels) else {
        return Ok(());
    };
    let mut r = Refiner::new(scheme, Options::default(), &d).map_err(|e| e.to_string())?;
    r.refine_uniform(levels).map_err(|e| e.to_string())?;
    let ours = PrimvarRefiner::new(&r)
        .interpolate_all(&soup.positions)
        .map_err(|e| e.to_string())?;
    for l in 0..=levels {
        if ours[l] != theirs[l].points {
            return Err(format!("{scheme:?} level {l}: points differ"));
        }
    }
    Ok(())
}

/// Bit-identical points on one and on two rayon threads.
#[cfg(feature = "rayon")]
fn same_on_two_threads(scheme: SchemeKind, soup: &MeshSoup, levels: usize) -> Result<(), String> {
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut r = Refiner::new(scheme, Options::default(), &d).ok()?;
            r.refine_uniform(levels).ok()?;
            PrimvarRefiner::new(&r)
                .interpolate_all(&soup.positions)
                .ok()
        })
    };
    if run(1) == run(2) {
        Ok(())
    } else {
        Err(format!("{scheme:?}: one and two threads differ"))
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn sqrt3_points_equal_its_own_function(s in tri_shape(), levels in 1usize..=3) {
        let r = same_points(SchemeKind::Sqrt3, sqrt3, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
        let r = same_points(SchemeKind::InterpolatingSqrt3, interpolating_sqrt3, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
        #[cfg(feature = "rayon")]
        prop_assert!(same_on_two_threads(SchemeKind::Sqrt3, &s, levels).is_ok());
    }

    #[test]
    fn dual_points_equal_their_own_functions(s in any_shape(), levels in 1usize..=2) {
        for (k, f) in [(SchemeKind::DooSabin, doo_sabin as Run), (SchemeKind::MidEdge, mid_edge as Run)] {
            let r = same_points(k, f, &s, levels);
            prop_assert!(r.is_ok(), "{:?}", r);
            #[cfg(feature = "rayon")]
            prop_assert!(same_on_two_threads(k, &s, levels).is_ok());
        }
    }
}

/// Quad nets for Kobbelt: grids, tori and fans (an extraordinary interior vertex of
/// valence 3 to 6, Kobbelt's virtual points), with a random perturbation.
fn quad_net() -> BoxedStrategy<MeshSoup> {
    let base = prop_oneof![
        (2u32..5, 2u32..5).prop_map(|(m, n)| shapes::grid(m, n)),
        (3u32..6, 3u32..6).prop_map(|(m, n)| shapes::quad_torus(m, n)),
        (3u32..7).prop_map(|n| shapes::fan(n, true)),
    ];
    (base, proptest::collection::vec(-0.25f64..0.25, 64))
        .prop_map(|(mut s, jitter)| {
            for (i, p) in s.positions.iter_mut().enumerate() {
                for (k, x) in p.iter_mut().enumerate() {
                    *x += jitter[(3 * i + k) % jitter.len()];
                }
            }
            s
        })
        .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn butterfly_points_equal_its_own_function(s in tri_shape(), levels in 1usize..=3) {
        let r = same_points(SchemeKind::Butterfly, butterfly, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
        #[cfg(feature = "rayon")]
        prop_assert!(same_on_two_threads(SchemeKind::Butterfly, &s, levels).is_ok());
    }

    #[test]
    fn kobbelt_points_equal_its_own_function(s in quad_net(), levels in 1usize..=2) {
        let r = same_points(SchemeKind::Kobbelt, kobbelt, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
        #[cfg(feature = "rayon")]
        prop_assert!(same_on_two_threads(SchemeKind::Kobbelt, &s, levels).is_ok());
    }
}

/// `StencilTable::refined` at every level equals level-by-level interpolation (the same
/// weight tables composed), to 1e-12 of the coordinates' scale.
fn stencils_equal_interpolation(
    scheme: SchemeKind,
    soup: &MeshSoup,
    levels: usize,
) -> Result<(), String> {
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let Ok(mut r) = Refiner::new(scheme, Options::default(), &d) else {
        return Ok(());
    };
    r.refine_uniform(levels).map_err(|e| e.to_string())?;
    common::stencils_equal_interpolation(&r, &soup.positions)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn stencils_equal_interpolation_for_the_triangle_schemes(s in tri_shape(), levels in 1usize..=3) {
        for k in [SchemeKind::Sqrt3, SchemeKind::Butterfly, SchemeKind::InterpolatingSqrt3] {
            let r = stencils_equal_interpolation(k, &s, levels);
            prop_assert!(r.is_ok(), "{:?}", r);
        }
    }

    #[test]
    fn stencils_equal_interpolation_for_the_dual_schemes(s in any_shape(), levels in 1usize..=2) {
        for k in [SchemeKind::DooSabin, SchemeKind::MidEdge] {
            let r = stencils_equal_interpolation(k, &s, levels);
            prop_assert!(r.is_ok(), "{:?}", r);
        }
    }

    #[test]
    fn stencils_equal_interpolation_for_kobbelt(s in quad_net(), levels in 1usize..=2) {
        let r = stencils_equal_interpolation(SchemeKind::Kobbelt, &s, levels);
        prop_assert!(r.is_ok(), "{:?}", r);
    }
}

/// Sharpness 0 is no crease: tagging every edge of a mesh with sharpness-0 creases and
/// every vertex with sharpness-0 corners gives exactly the untagged levels and points, for
/// each of the five newer schemes.
#[test]
fn sharpness_zero_equals_untagged() {
    let cases = [
        (SchemeKind::Sqrt3, shapes::octahedron()),
        (SchemeKind::Butterfly, shapes::tri_grid(3, 3)),
        (SchemeKind::DooSabin, shapes::cube()),
        (SchemeKind::MidEdge, shapes::grid(3, 2)),
        (SchemeKind::Kobbelt, shapes::grid(3, 3)),
    ];
    for (k, s) in cases {
        let edges: Vec<[u32; 2]> = s.edges().into_iter().map(|(a, b)| [a, b]).collect();
        let zeros = vec![0.0f32; edges.len()];
        let verts: Vec<u32> = (0..s.num_vertices() as u32).collect();
        let vzeros = vec![0.0f32; verts.len()];
        let plain = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices);
        let tagged = plain
            .with_creases(&edges, &zeros)
            .with_corners(&verts, &vzeros);
        let run = |d: &TopologyDescriptor<'_>| {
            let mut r = Refiner::new(k, Options::default(), d).unwrap();
            r.refine_uniform(2).unwrap();
            let faces: Vec<Vec<u32>> = (0..r.level(2).num_faces())
                .map(|f| r.level(2).face_vertices(f).to_vec())
                .collect();
            let points = PrimvarRefiner::new(&r)
                .interpolate_all(&s.positions)
                .unwrap();
            (faces, points)
        };
        assert_eq!(run(&plain), run(&tagged), "{k:?}");
    }
}
