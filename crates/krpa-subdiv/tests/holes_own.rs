//! Holes and boundary mode none for the splits whose child faces straddle parent faces
//! (sqrt(3), interpolating sqrt(3), Doo-Sabin, mid-edge), as OpenSubdiv refines holes: a
//! hole face is refined as if it were there, so every point of every level equals the
//! unholed refinement bit for bit, and the child faces that overlap a hole face are flagged
//! holes and left out of the one-call functions' output.
//!
//! The flags are checked by laws that do not read the split's code: the rule is a union
//! (the flags of two hole sets are the or of each set's flags), a child whose parent face is
//! a hole is one, at level 1 of sqrt(3) a child triangle is a hole exactly when one of its
//! vertices is the new vertex of a hole face (Kobbelt 2000: the new vertex of face `f` is
//! child vertex `V + f` after an odd step), and, for the dual schemes, whose every point
//! depends on one parent face, edge or vertex alone, the faces left are exactly the faces
//! the scheme makes of the mesh with the hole faces removed (its boundary rule: no faces at
//! a boundary, CGAL's), compared as polygons of points.

// The comparisons index several parallel per-level and per-face tables at once, and the
// scheme table names full function types: plain index loops and spelled-out types read
// better here.
#![allow(clippy::type_complexity, clippy::needless_range_loop)]

mod common;

use krpa_scheme::{BoundaryInterpolation, Options, SchemeKind};
use krpa_subdiv::{
    PolyMesh, PrimvarRefiner, Refiner, SubdivError, TopologyDescriptor, doo_sabin,
    interpolating_sqrt3, mid_edge, sqrt3,
};
use krpa_testkit::{MeshSoup, strategies};
use proptest::prelude::*;

const TRI: [SchemeKind; 2] = [SchemeKind::Sqrt3, SchemeKind::InterpolatingSqrt3];
const DUAL: [SchemeKind; 2] = [SchemeKind::DooSabin, SchemeKind::MidEdge];

/// The soup's descriptor with its creases and corners and the hole faces `holes`.
fn run(
    scheme: SchemeKind,
    options: Options,
    s: &MeshSoup,
    holes: &[u32],
    levels: usize,
) -> Result<(Refiner, Vec<Vec<[f64; 3]>>), SubdivError> {
    let creases: Vec<[u32; 2]> = s.creases.iter().map(|&(a, b, _)| [a, b]).collect();
    let cs: Vec<f32> = s.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = s.corners.iter().map(|c| c.0).collect();
    let ks: Vec<f32> = s.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &ks)
        .with_holes(holes);
    let mut r = Refiner::new(scheme, options, &d)?;
    r.refine_uniform(levels)?;
    let p = PrimvarRefiner::new(&r).interpolate_all(&s.positions)?;
    Ok((r, p))
}

/// The hole flags of every level.
fn flags(r: &Refiner) -> Vec<Vec<bool>> {
    (0..r.num_levels())
        .map(|l| {
            let f = r.faces(l);
            (0..f.len()).map(|i| f.is_hole(i)).collect()
        })
        .collect()
}

/// The faces of every level.
fn faces(r: &Refiner) -> Vec<Vec<Vec<u32>>> {
    (0..r.num_levels())
        .map(|l| r.faces(l).iter().map(<[u32]>::to_vec).collect())
        .collect()
}

/// Every law of the module documentation but the removal comparison, for `holes` (split
/// into two halves for the union law) on `s`.
fn holes_hold(
    scheme: SchemeKind,
    s: &MeshSoup,
    holes: &[u32],
    levels: usize,
) -> Result<(), TestCaseError> {
    let o = Options::default();
    let Ok((r0, p0)) = run(scheme, o, s, &[], levels) else {
        // A mesh the scheme refuses is refused alike with holes.
        prop_assert!(run(scheme, o, s, holes, levels).is_err());
        return Ok(());
    };
    let (r, p) =
        run(scheme, o, s, holes, levels).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(
        &p,
        &p0,
        "{:?}: points differ from the unholed refinement",
        scheme
    );
    prop_assert_eq!(faces(&r), faces(&r0), "{:?}: faces differ", scheme);
    let fl = flags(&r);
    prop_assert!(flags(&r0).iter().flatten().all(|&h| !h));
    // Level 0 is the tags.
    for (f, &h) in fl[0].iter().enumerate() {
        prop_assert_eq!(h, holes.contains(&(f as u32)));
    }
    for l in 1..=levels {
        // A child of a hole is a hole, so a non-hole face has a non-hole base face.
        let parents = r
            .parent_faces(l)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        for (i, &h) in fl[l].iter().enumerate() {
            if fl[l - 1][parents[i] as usize] {
                prop_assert!(
                    h,
                    "{:?} level {}: child {} of a hole is no hole",
                    scheme,
                    l,
                    i
                );
            }
        }
        // Holes never vanish: a hole face has a child flagged.
        for (f, &h) in fl[l - 1].iter().enumerate() {
            if h {
                prop_assert!(
                    parents
                        .iter()
                        .zip(&fl[l])
                        .any(|(&q, &c)| q as usize == f && c),
                    "{:?} level {}: hole {} has no hole child",
                    scheme,
                    l,
                    f
                );
            }
        }
    }
    if TRI.contains(&scheme) {
        // Level 1 (an odd step): the new vertex of face f is V + f.
        let nv = s.num_vertices() as u32;
        let f1 = r.faces(1);
        for i in 0..f1.len() {
            let want = f1
                .face(i)
                .iter()
                .any(|&v| v >= nv && holes.contains(&(v - nv)));
            prop_assert_eq!(fl[1][i], want, "{:?}: child {} at level 1", scheme, i);
        }
    }
    // The union law.
    let (a, b) = holes.split_at(holes.len() / 2);
    let (ra, _) = run(scheme, o, s, a, levels).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let (rb, _) = run(scheme, o, s, b, levels).map_err(|e| TestCaseError::fail(e.to_string()))?;
    for (l, level) in fl.iter().enumerate() {
        let (fa, fb) = (flags(&ra), flags(&rb));
        for (i, &h) in level.iter().enumerate() {
            prop_assert_eq!(h, fa[l][i] || fb[l][i], "{:?} level {}: union", scheme, l);
        }
    }
    // The one-call function leaves the hole faces out.
    let own: fn(
        &TopologyDescriptor<'_>,
        &[[f64; 3]],
        usize,
    ) -> Result<Vec<PolyMesh<[f64; 3]>>, SubdivError> = match scheme {
        SchemeKind::Sqrt3 => sqrt3,
        SchemeKind::InterpolatingSqrt3 => interpolating_sqrt3,
        SchemeKind::DooSabin => doo_sabin,
        _ => mid_edge,
    };
    if s.creases.is_empty() && s.corners.is_empty() {
        let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices)
            .with_holes(holes);
        let all = own(&d, &s.positions, levels).map_err(|e| TestCaseError::fail(e.to_string()))?;
        for (l, m) in all.iter().enumerate() {
            let kept = fl[l].iter().filter(|&&h| !h).count();
            prop_assert_eq!(m.face_sizes.len(), kept);
            prop_assert_eq!(&m.points, &p[l]);
        }
    }
    // Stencils of the holed refiner equal its interpolation.
    common::stencils_equal_interpolation(&r, &s.positions).map_err(TestCaseError::fail)?;
    Ok(())
}

/// The non-hole faces of the last level as polygons of points, each rotated to start at its
/// smallest point, sorted.
fn point_polygons(r: &Refiner, p: &[Vec<[f64; 3]>], skip_holes: bool) -> Vec<Vec<[u64; 3]>> {
    let l = r.num_levels() - 1;
    let f = r.faces(l);
    let key = |q: [f64; 3]| q.map(f64::to_bits);
    let mut out: Vec<Vec<[u64; 3]>> = (0..f.len())
        .filter(|&i| !(skip_holes && f.is_hole(i)))
        .map(|i| {
            let poly: Vec<[u64; 3]> = f.face(i).iter().map(|&v| key(p[l][v as usize])).collect();
            let k = (0..poly.len()).min_by_key(|&k| poly[k]).unwrap_or(0);
            poly[k..].iter().chain(&poly[..k]).copied().collect()
        })
        .collect();
    out.sort_unstable();
    out
}

/// Doo-Sabin and mid-edge: the faces the holes leave are the scheme's faces of the mesh
/// without the hole faces, point for point (skipped where the mesh without them is one the
/// scheme refuses, such as a vertex pinched by two holes).
fn holes_are_the_boundary(
    scheme: SchemeKind,
    s: &MeshSoup,
    holes: &[u32],
    levels: usize,
) -> Result<bool, TestCaseError> {
    let o = Options::default();
    let Ok((r, p)) = run(scheme, o, s, holes, levels) else {
        return Ok(false);
    };
    let mut cut = s.clone();
    cut.face_sizes.clear();
    cut.face_indices.clear();
    let mut at = 0usize;
    for (f, &n) in s.face_sizes.iter().enumerate() {
        let face = &s.face_indices[at..at + n as usize];
        at += n as usize;
        if !holes.contains(&(f as u32)) {
            cut.face_sizes.push(n);
            cut.face_indices.extend_from_slice(face);
        }
    }
    cut.holes.clear();
    let Ok((rc, pc)) = run(scheme, o, &cut, &[], levels) else {
        return Ok(false);
    };
    prop_assert_eq!(
        point_polygons(&r, &p, true),
        point_polygons(&rc, &pc, false),
        "{:?}: the faces left by the holes are not the faces of the cut mesh",
        scheme
    );
    Ok(true)
}

/// Up to a third of the soup's faces as holes.
fn with_holes(soup: MeshSoup) -> impl Strategy<Value = (MeshSoup, Vec<u32>)> {
    let nf = soup.face_sizes.len() as u32;
    proptest::sample::subsequence((0..nf).collect::<Vec<_>>(), 1..=(nf as usize / 3).max(1))
        .prop_map(move |h| (soup.clone(), h))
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

/// Plain or creased (random sharp and semi-sharp edges and corners).
fn maybe_creased(s: BoxedStrategy<MeshSoup>) -> BoxedStrategy<MeshSoup> {
    s.prop_flat_map(|soup| prop_oneof![Just(soup.clone()), strategies::creased(soup)].boxed())
        .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn sqrt3_holes_are_refined_and_flagged(
        (s, holes) in maybe_creased(tri_shape()).prop_flat_map(with_holes),
        levels in 1usize..=3,
    ) {
        for k in TRI {
            holes_hold(k, &s, &holes, levels)?;
        }
    }

    #[test]
    fn dual_holes_are_refined_and_flagged(
        (s, holes) in maybe_creased(any_shape()).prop_flat_map(with_holes),
        levels in 1usize..=2,
    ) {
        for k in DUAL {
            holes_hold(k, &s, &holes, levels)?;
        }
    }

    #[test]
    fn dual_holes_equal_the_mesh_without_them(
        (s, holes) in any_shape().prop_flat_map(with_holes),
        levels in 1usize..=3,
    ) {
        for k in DUAL {
            holes_are_the_boundary(k, &s, &holes, levels)?;
        }
    }
}

/// The removal comparison is not vacuous: on a grid with interior holes it runs for both
/// dual schemes at 1-3 levels.
#[test]
fn dual_holes_equal_the_mesh_without_them_on_grids() {
    let s = krpa_testkit::shapes::grid_with_holes(5, 4, &[6, 13]);
    let holes = s.holes.clone();
    for k in DUAL {
        for levels in 1..=3 {
            assert!(
                holes_are_the_boundary(k, &s, &holes, levels).unwrap(),
                "{k:?}"
            );
        }
    }
}

/// Boundary mode none makes the faces at a boundary holes at the base level, as
/// OpenSubdiv's factory does; refined as edge-only refines (the same points bit for bit, the
/// same faces), with the children of those faces flagged by the hole rule.
fn boundary_none_holds(
    scheme: SchemeKind,
    s: &MeshSoup,
    levels: usize,
) -> Result<(), TestCaseError> {
    let none = Options {
        boundary: BoundaryInterpolation::None,
        ..Options::default()
    };
    let Ok((re, pe)) = run(scheme, Options::default(), s, &[], levels) else {
        return Ok(());
    };
    let (rn, pn) =
        run(scheme, none, s, &[], levels).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(&pn, &pe);
    prop_assert_eq!(faces(&rn), faces(&re));
    // The holes of mode none are the tagged holes of the faces at a vertex of a boundary
    // edge that is not tagged infinitely sharp (OpenSubdiv's rule).
    let infinite = |a: u32, b: u32| {
        s.creases
            .iter()
            .any(|&(x, y, w)| w >= 10.0 && ((x, y) == (a, b) || (x, y) == (b, a)))
    };
    let boundary: Vec<u32> = s
        .edge_uses()
        .into_iter()
        .filter(|&((a, b), n)| n == 1 && !infinite(a, b))
        .flat_map(|((a, b), _)| [a, b])
        .collect();
    let at_boundary: Vec<u32> = (0..s.face_sizes.len() as u32)
        .filter(|&f| s.face(f as usize).iter().any(|v| boundary.contains(v)))
        .collect();
    let (rh, _) = run(scheme, Options::default(), s, &at_boundary, levels)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(flags(&rn), flags(&rh));
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn boundary_none_makes_boundary_faces_holes(
        s in maybe_creased(any_shape()),
        levels in 1usize..=2,
    ) {
        for k in SchemeKind::ALL.into_iter().filter(|k| !k.is_opensubdiv()) {
            if k.required_face_size().is_some_and(|n| !s.face_sizes.iter().all(|&m| m as usize == n)) {
                continue;
            }
            boundary_none_holds(k, &s, levels)?;
        }
    }
}

/// Holes and boundary mode none on one and two rayon threads: the same faces, flags and
/// points bit for bit.
#[cfg(feature = "rayon")]
#[test]
fn holes_on_two_threads() {
    let s = krpa_testkit::shapes::grid_with_holes(6, 5, &[7, 14, 15]);
    let t = krpa_testkit::shapes::tri_torus(6, 5);
    for (k, soup, holes) in [
        (SchemeKind::DooSabin, &s, s.holes.clone()),
        (SchemeKind::MidEdge, &s, s.holes.clone()),
        (SchemeKind::Sqrt3, &t, vec![0, 3, 17]),
        (SchemeKind::InterpolatingSqrt3, &t, vec![2, 9]),
    ] {
        for options in [
            Options::default(),
            Options {
                boundary: BoundaryInterpolation::None,
                ..Options::default()
            },
        ] {
            let go = |threads: usize| {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                pool.install(|| {
                    let (r, p) = run(k, options, soup, &holes, 3).unwrap();
                    (faces(&r), flags(&r), p)
                })
            };
            let one = go(1);
            assert!(one.1.last().unwrap().contains(&true), "{k:?}");
            assert_eq!(one, go(2), "{k:?}");
        }
    }
}

/// Boundary mode edge-and-corner makes the vertices of one face sharp corners (OpenSubdiv's
/// `VTX_BOUNDARY_EDGE_AND_CORNER`): sqrt(3) keeps them fixed at every level (its corner
/// rule), and the points differ from edge-only's for sqrt(3), interpolating sqrt(3) and
/// butterfly, whose boundary curves end there. Kobbelt's boundary rule already ends its
/// grid lines at the corners of the net, and Doo-Sabin and mid-edge make no boundary faces
/// (CGAL's and OpenMesh's boundary), so for those three the mode equals edge-only, bit for
/// bit.
#[test]
fn edge_and_corner_keeps_the_corners_of_one_face() {
    let corner = Options {
        boundary: BoundaryInterpolation::EdgeAndCorner,
        ..Options::default()
    };
    let quads = strategies_free_grid(false);
    let tris = strategies_free_grid(true);
    for k in SchemeKind::ALL.into_iter().filter(|k| !k.is_opensubdiv()) {
        let s = if k.required_face_size() == Some(3) {
            &tris
        } else {
            &quads
        };
        let (_, a) = run(k, Options::default(), s, &[], 3).unwrap();
        let (_, b) = run(k, corner, s, &[], 3).unwrap();
        let corners: Vec<usize> = (0..s.num_vertices())
            .filter(|&v| s.faces().filter(|f| f.contains(&(v as u32))).count() == 1)
            .collect();
        assert!(!corners.is_empty());
        match k {
            SchemeKind::DooSabin | SchemeKind::MidEdge | SchemeKind::Kobbelt => {
                assert_eq!(a, b, "{k:?}: edge-and-corner equals edge-only")
            }
            _ => {
                assert_ne!(a, b, "{k:?}: the corners change the boundary");
                for l in 0..=3 {
                    for &v in &corners {
                        assert_eq!(b[l][v], s.positions[v], "{k:?} level {l}: corner {v}");
                    }
                }
            }
        }
    }
}

/// A jittered 4 x 3 grid (triangulated with `tris`), so no symmetry hides a rule.
fn strategies_free_grid(tris: bool) -> MeshSoup {
    let g = if tris {
        krpa_testkit::shapes::tri_grid(4, 3)
    } else {
        krpa_testkit::shapes::grid(4, 3)
    };
    g.map_positions(|p| {
        let h = (p[0] * 12.9898 + p[1] * 78.233).sin() * 0.05;
        [p[0] + h, p[1] - h, p[2] + 2.0 * h]
    })
}
