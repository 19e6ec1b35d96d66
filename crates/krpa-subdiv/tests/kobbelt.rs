//! Kobbelt's interpolatory quad scheme (`krpa_subdiv::kobbelt`) on regular nets: equal to the
//! tensor product of krpa-curve's four-point curve scheme (an independent implementation,
//! with the same linear extrapolation at open ends) on grids and tori, faces included;
//! reproduction of bicubic polynomials, interpolation, counts and errors. With
//! extraordinary interior vertices (Kobbelt's virtual points): interpolation, and bicubic
//! reproduction on the regular part of stars of valence 3, 5, 6 and 7.

mod splits;

use ffi_ref::MeshSoup;
use krpa_curve::{FOUR_POINT_DEFAULT_TENSION, PolygonKind, four_point_subdivision};
use krpa_subdiv::{SubdivError, kobbelt};
use krpa_testkit::compare::compare_meshes;
use krpa_testkit::{shapes, strategies};
use proptest::prelude::*;
use splits::{affine, euler, run};

const TOL: f64 = 1e-12;

/// One tensor-product step on an `rows x cols` array of points (row-major), each direction
/// open or closed.
fn tensor_step(
    p: &[[f64; 3]],
    rows: usize,
    cols: usize,
    kind_rows: PolygonKind,
    kind_cols: PolygonKind,
) -> (Vec<[f64; 3]>, usize, usize) {
    let refine = |v: &[[f64; 3]], k| {
        four_point_subdivision(v, k, FOUR_POINT_DEFAULT_TENSION, 1).expect("4-point")
    };
    // Along each row (varying column index).
    let rows_refined: Vec<Vec<[f64; 3]>> = (0..rows)
        .map(|r| refine(&p[r * cols..(r + 1) * cols], kind_cols))
        .collect();
    let c2 = rows_refined[0].len();
    let mut cols_refined = Vec::new();
    for c in 0..c2 {
        let col: Vec<[f64; 3]> = rows_refined.iter().map(|row| row[c]).collect();
        cols_refined.push(refine(&col, kind_rows));
    }
    let r2 = cols_refined[0].len();
    let mut out = vec![[0.0; 3]; r2 * c2];
    for (c, col) in cols_refined.iter().enumerate() {
        for (r, q) in col.iter().enumerate() {
            out[r * c2 + c] = *q;
        }
    }
    (out, r2, c2)
}

/// The grid `m x n` of `shapes::grid` with the given points, refined `levels` times by the
/// tensor-product reference, as a soup with `shapes::grid`'s topology.
fn grid_reference(s: &MeshSoup, m: usize, n: usize, levels: usize) -> MeshSoup {
    let (mut p, mut rows, mut cols) = (s.positions.clone(), n + 1, m + 1);
    for _ in 0..levels {
        (p, rows, cols) = tensor_step(&p, rows, cols, PolygonKind::Open, PolygonKind::Open);
    }
    let g = shapes::grid((cols - 1) as u32, (rows - 1) as u32);
    MeshSoup { positions: p, ..g }
}

/// The same for `shapes::quad_torus(m, n)` (vertex `i n + j`, closed both ways).
fn torus_reference(s: &MeshSoup, m: usize, n: usize, levels: usize) -> MeshSoup {
    let (mut p, mut rows, mut cols) = (s.positions.clone(), m, n);
    for _ in 0..levels {
        (p, rows, cols) = tensor_step(&p, rows, cols, PolygonKind::Closed, PolygonKind::Closed);
    }
    let t = shapes::quad_torus(rows as u32, cols as u32);
    MeshSoup { positions: p, ..t }
}

fn grid_shape() -> impl Strategy<Value = (MeshSoup, usize, usize)> {
    (1usize..6, 1usize..5).prop_flat_map(|(m, n)| {
        (
            strategies::jittered(shapes::grid(m as u32, n as u32), 0.1),
            Just(m),
            Just(n),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Open grids (any shape, jittered in 3D), 1-3 steps: krpa = the tensor-product
    /// four-point reference of krpa-curve, points and faces.
    #[test]
    fn grids_equal_the_tensor_product_four_point((s, m, n) in grid_shape(), levels in 1usize..=3) {
        let k = run(kobbelt, &s, levels).unwrap();
        let r = grid_reference(&s, m, n, levels);
        let c = compare_meshes(&k[levels], &r, TOL);
        prop_assert!(c.is_ok(), "{:?}", c);
    }

    /// Tori (closed, all valence 4), 1-2 steps.
    #[test]
    fn tori_equal_the_tensor_product_four_point(
        s in (4u32..7, 4u32..6).prop_flat_map(|(m, n)| (strategies::jittered(shapes::quad_torus(m, n), 0.05), Just(m as usize), Just(n as usize))),
        levels in 1usize..=2,
    ) {
        let (s, m, n) = s;
        let k = run(kobbelt, &s, levels).unwrap();
        let r = torus_reference(&s, m, n, levels);
        let c = compare_meshes(&k[levels], &r, TOL);
        prop_assert!(c.is_ok(), "{:?}", c);
    }

    /// Interpolating (old points kept index for index), V' = V + E + F, F' = 4 F, Euler
    /// characteristic kept, affine invariance.
    #[test]
    fn laws((s, _, _) in grid_shape()) {
        let l = run(kobbelt, &s, 2).unwrap();
        for k in 1..3 {
            let (old, new) = (&l[k - 1], &l[k]);
            prop_assert_eq!(&new.positions[..old.num_vertices()], &old.positions[..]);
            prop_assert_eq!(new.num_vertices(), old.num_vertices() + old.edges().len() + old.num_faces());
            prop_assert_eq!(new.num_faces(), 4 * old.num_faces());
            prop_assert_eq!(euler(new), euler(old));
        }
        let b = run(kobbelt, &s.map_positions(affine), 2).unwrap();
        prop_assert!(compare_meshes(&l[2].map_positions(affine), &b[2], TOL).is_ok());
    }
}

/// The four-point rule with w = 1/16 reproduces cubics (Dyn, Levin and Gregory 1987), so the
/// tensor product reproduces bicubic polynomials: on a 6 x 6 grid lifted to a bicubic
/// height, every new point whose stencil stays inside the grid (1.5 spacings from the
/// boundary) lies on the surface; bilinear heights are reproduced everywhere (the end
/// extrapolation is linear).
#[test]
fn reproduces_bicubics() {
    let f = |x: f64, y: f64| x * x * x * y * y - 2.0 * x * y * y * y + x * x - y + 1.0;
    let g = shapes::grid(6, 6).map_positions(|p| [p[0], p[1], f(p[0], p[1])]);
    let l = run(kobbelt, &g, 1).unwrap();
    let mut inside = 0;
    for p in &l[1].positions {
        if (1.5..=4.5).contains(&p[0]) && (1.5..=4.5).contains(&p[1]) {
            assert!((p[2] - f(p[0], p[1])).abs() < 1e-11, "{p:?}");
            inside += 1;
        }
    }
    assert_eq!(inside, 7 * 7);
    let b = |x: f64, y: f64| 2.0 * x - 3.0 * y + 0.5 * x * y + 1.0;
    let g = shapes::grid(3, 2).map_positions(|p| [p[0], p[1], b(p[0], p[1])]);
    let l = run(kobbelt, &g, 3).unwrap();
    for p in &l[3].positions {
        assert!((p[2] - b(p[0], p[1])).abs() < 1e-12, "{p:?}");
    }
}

/// The face point is the same whichever pair of opposite edges the rule runs across: on a
/// regular net the two orders of the tensor product agree. Checked by rotating each face's
/// corner list by one (which swaps the roles of the two directions).
#[test]
fn face_points_do_not_depend_on_the_direction() {
    let s =
        shapes::grid(4, 3).map_positions(|p| [p[0], p[1], (p[0] * 1.3).sin() * (p[1] * 0.7).cos()]);
    let mut r = s.clone();
    for f in r.face_indices.chunks_mut(4) {
        f.rotate_left(1);
    }
    let a = run(kobbelt, &s, 2).unwrap();
    let b = run(kobbelt, &r, 2).unwrap();
    assert!(compare_meshes(&a[2], &b[2], TOL).is_ok());
}

#[test]
fn errors_name_the_element() {
    let e = run(kobbelt, &shapes::tetrahedron(), 1).unwrap_err();
    assert_eq!(
        e,
        SubdivError::NotQuad {
            scheme: "Kobbelt",
            face: 0,
            size: 3
        }
    );
}

/// `k` sectors of `m x m` quads around a centre of valence `k`: sector `s`'s vertex
/// `(i, j)` is at `i e_s + j e_{s+1}` in the plane, `e_s` the unit vector at angle
/// `2 pi s / k`, with height `f(x, y)` (ids: centre 0, then the rays, then each sector's
/// inner vertices).
fn star(k: u32, m: u32, f: impl Fn(f64, f64) -> f64) -> MeshSoup {
    let id = move |s: u32, i: u32, j: u32| -> u32 {
        if i == 0 && j == 0 {
            0
        } else if j == 0 {
            1 + (s % k) * m + (i - 1)
        } else if i == 0 {
            1 + ((s + 1) % k) * m + (j - 1)
        } else {
            1 + k * m + s * m * m + (i - 1) * m + (j - 1)
        }
    };
    let nv = (1 + k * m + k * m * m) as usize;
    let mut p = vec![[f64::NAN; 3]; nv];
    let e = |s: u32| {
        let a = std::f64::consts::TAU * f64::from(s) / f64::from(k);
        (a.cos(), a.sin())
    };
    let mut fv = Vec::new();
    for s in 0..k {
        let (e0, e1) = (e(s), e(s + 1));
        for i in 0..=m {
            for j in 0..=m {
                let (a, b) = (f64::from(i), f64::from(j));
                let (x, y) = (a * e0.0 + b * e1.0, a * e0.1 + b * e1.1);
                p[id(s, i, j) as usize] = [x, y, f(x, y)];
                if i < m && j < m {
                    fv.extend([
                        id(s, i, j),
                        id(s, i + 1, j),
                        id(s, i + 1, j + 1),
                        id(s, i, j + 1),
                    ]);
                }
            }
        }
    }
    let faces = fv.len() / 4;
    MeshSoup::new(p, vec![4; faces], fv).unwrap()
}

/// A polynomial of total degree 3 (so of degree 3 in each sector's grid coordinates).
fn cubic(x: f64, y: f64) -> f64 {
    x * x * x - 2.0 * x * x * y + 0.5 * y * y * y + x * y - x + 2.0
}

fn quadratic(x: f64, y: f64) -> f64 {
    0.7 * x * x - 1.3 * x * y + 0.4 * y * y + 2.0 * x - 0.5 * y + 3.0
}

/// The refined point nearest to `(x, y)` in the plane, if one is within 1e-12.
fn at(p: &[[f64; 3]], x: f64, y: f64) -> Option<[f64; 3]> {
    p.iter()
        .find(|q| (q[0] - x).abs() < 1e-12 && (q[1] - y).abs() < 1e-12)
        .copied()
}

/// Kobbelt's rule at extraordinary vertices (valences 3, 5, 6, 7): the refinement
/// interpolates every old vertex; on the regular part (sector 0, away from the centre and
/// the boundary) the new edge and face points reproduce a cubic polynomial exactly (the
/// tensor four-point rule); at the centre, on this planar regular star, the edge points of
/// the centre's edges reproduce a quadratic (the virtual point is the quadratic's value at
/// the reflected point; valence 3: linear functions only, so it is checked from 5 up).
#[test]
fn extraordinary_vertices_interpolate_and_reproduce_cubics_on_the_regular_part() {
    let m = 8;
    for k in [3, 5, 6, 7] {
        let soup = star(k, m, cubic);
        let l = run(kobbelt, &soup, 2).unwrap();
        assert!(splits::keeps_points(&l[0], &l[1]) && splits::keeps_points(&l[1], &l[2]));
        let p1 = &l[1].positions;
        let e1 = (
            (std::f64::consts::TAU / f64::from(k)).cos(),
            (std::f64::consts::TAU / f64::from(k)).sin(),
        );
        let xy = |a: f64, b: f64| (a + b * e1.0, b * e1.1);
        let mut checked = 0;
        // Edge points of edges whose four-point stencil lies in sector 0, off the centre.
        for i in 1..=m - 2 {
            for j in 1..m {
                let (i, j) = (f64::from(i), f64::from(j));
                for (a, b) in [(i + 0.5, j), (j, i + 0.5)] {
                    let (x, y) = xy(a, b);
                    let q =
                        at(p1, x, y).unwrap_or_else(|| panic!("k = {k}: no point at ({a}, {b})"));
                    assert!((q[2] - cubic(x, y)).abs() < 1e-9, "k = {k} at ({a}, {b})");
                    checked += 1;
                }
            }
        }
        // Face points whose 4 x 4 stencil lies in sector 0, off the centre and the boundary.
        for i in 2..=m - 3 {
            for j in 2..=m - 3 {
                let (x, y) = xy(f64::from(i) + 0.5, f64::from(j) + 0.5);
                let q = at(p1, x, y).unwrap_or_else(|| panic!("k = {k}: no face point"));
                assert!(
                    (q[2] - cubic(x, y)).abs() < 1e-9,
                    "k = {k} face at ({x}, {y})"
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 2 * (m - 2) * (m - 1) + (m - 4) * (m - 4));
        if k >= 5 {
            let soup = star(k, m, quadratic);
            let l = run(kobbelt, &soup, 1).unwrap();
            for s in 0..k {
                let a = std::f64::consts::TAU * f64::from(s) / f64::from(k);
                let (x, y) = (0.5 * a.cos(), 0.5 * a.sin());
                let q = at(&l[1].positions, x, y).unwrap_or_else(|| panic!("k = {k}: centre edge"));
                assert!(
                    (q[2] - quadratic(x, y)).abs() < 1e-12,
                    "k = {k}: centre edge {s}"
                );
            }
        }
    }
}

/// The cube (every vertex of valence 3) and quad fans of valence 3 to 8 refine; at valence
/// 4 the fan is a regular net, refined as before (the virtual point is the real one).
#[test]
fn closed_and_open_extraordinary_meshes_refine() {
    let l = run(kobbelt, &shapes::cube(), 3).unwrap();
    assert_eq!(l[3].num_faces(), 6 * 64);
    assert!(splits::keeps_points(&l[0], &l[3]));
    for v in 3..=8 {
        let l = run(kobbelt, &shapes::fan(v, true), 2).unwrap();
        assert!(splits::keeps_points(&l[0], &l[2]));
        assert_eq!(euler(&l[2]), euler(&shapes::fan(v, true)));
    }
}

/// `k` sectors of `m x m` quads fanned around a boundary centre, sector `s` spanning the
/// unit vectors at angles `s alpha` and `(s + 1) alpha` (ids: centre 0, the `k + 1` rays,
/// then each sector's inner vertices), heights `f(x, y)`. With `alpha = pi / 2` and `k = 3`
/// this is a planar L: a regular grid with a concave corner.
fn open_star(k: u32, m: u32, alpha: f64, f: impl Fn(f64, f64) -> f64) -> MeshSoup {
    let id = move |s: u32, i: u32, j: u32| -> u32 {
        if i == 0 && j == 0 {
            0
        } else if j == 0 {
            1 + s * m + (i - 1)
        } else if i == 0 {
            1 + (s + 1) * m + (j - 1)
        } else {
            1 + (k + 1) * m + s * m * m + (i - 1) * m + (j - 1)
        }
    };
    let nv = (1 + (k + 1) * m + k * m * m) as usize;
    let mut p = vec![[f64::NAN; 3]; nv];
    let e = |s: u32| ((f64::from(s) * alpha).cos(), (f64::from(s) * alpha).sin());
    let mut fv = Vec::new();
    for s in 0..k {
        let (e0, e1) = (e(s), e(s + 1));
        for i in 0..=m {
            for j in 0..=m {
                let (a, b) = (f64::from(i), f64::from(j));
                let (x, y) = (a * e0.0 + b * e1.0, a * e0.1 + b * e1.1);
                p[id(s, i, j) as usize] = [x, y, f(x, y)];
                if i < m && j < m {
                    fv.extend([
                        id(s, i, j),
                        id(s, i + 1, j),
                        id(s, i + 1, j + 1),
                        id(s, i, j + 1),
                    ]);
                }
            }
        }
    }
    let faces = fv.len() / 4;
    MeshSoup::new(p, vec![4; faces], fv).unwrap()
}

/// Kobbelt's rule at extraordinary boundary vertices (a boundary centre of 3 to 6 faces,
/// 4 to 7 edges; derived in `krpa_subdiv::kobbelt`'s documentation): the refinement
/// interpolates every old vertex; on the regular part (sector 0, two rings away from the
/// centre and the boundary) edge and face points reproduce a cubic; and the boundary
/// through the centre (from the far end of ray 0 in to the centre and out along ray `k`,
/// both ends corners of the net) is krpa-curve's open four-point curve of that polygon,
/// to 1e-12, after one and two steps.
#[test]
fn extraordinary_boundary_vertices_interpolate_reproduce_cubics_and_follow_the_curve() {
    let m = 8;
    for (k, alpha) in [
        (3, std::f64::consts::FRAC_PI_2),
        (4, 1.3),
        (5, 1.1),
        (6, 0.9),
    ] {
        let soup = open_star(k, m, alpha, cubic);
        let l = run(kobbelt, &soup, 2).unwrap();
        assert!(splits::keeps_points(&l[0], &l[1]) && splits::keeps_points(&l[1], &l[2]));
        let p1 = &l[1].positions;
        let e1 = (alpha.cos(), alpha.sin());
        let xy = |a: f64, b: f64| (a + b * e1.0, b * e1.1);
        let mut checked = 0;
        for i in 2..=m - 3 {
            for j in 2..=m - 3 {
                let (i, j) = (f64::from(i), f64::from(j));
                for (a, b) in [(i + 0.5, j), (j, i + 0.5), (i + 0.5, j + 0.5)] {
                    let (x, y) = xy(a, b);
                    let q =
                        at(p1, x, y).unwrap_or_else(|| panic!("k = {k}: no point at ({a}, {b})"));
                    assert!((q[2] - cubic(x, y)).abs() < 1e-9, "k = {k} at ({a}, {b})");
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 3 * (m - 4) * (m - 4));
        // The boundary polygon through the centre: ray 0 inwards, the centre, ray k outwards.
        let ray = |s: u32, i: u32| soup.positions[(1 + s * m + (i - 1)) as usize];
        let mut polygon: Vec<[f64; 3]> = (1..=m).rev().map(|i| ray(0, i)).collect();
        polygon.push(soup.positions[0]);
        polygon.extend((1..=m).map(|i| ray(k, i)));
        for (levels, level) in l.iter().enumerate().skip(1) {
            let want = four_point_subdivision(
                &polygon,
                PolygonKind::Open,
                FOUR_POINT_DEFAULT_TENSION,
                levels,
            )
            .unwrap();
            for (n, w) in want.iter().enumerate() {
                let near = level
                    .positions
                    .iter()
                    .map(|q| (0..3).map(|c| (q[c] - w[c]).abs()).fold(0.0, f64::max))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    near < 1e-12,
                    "k = {k}, level {levels}: curve point {n} off by {near}"
                );
            }
        }
    }
}

/// Refines `s` (its hole tags applied or not) by `scheme` through the engine: the refiner
/// and every level's points.
fn holed_run(
    scheme: krpa_scheme::SchemeKind,
    s: &MeshSoup,
    holes: bool,
    levels: usize,
) -> (krpa_subdiv::Refiner, Vec<Vec<[f64; 3]>>) {
    let none: &[u32] = &[];
    let d = krpa_subdiv::TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices)
        .with_holes(if holes { &s.holes } else { none });
    let mut r = krpa_subdiv::Refiner::new(scheme, krpa_scheme::Options::default(), &d).unwrap();
    r.refine_uniform(levels).unwrap();
    let p = krpa_subdiv::PrimvarRefiner::new(&r)
        .interpolate_all(&s.positions)
        .unwrap();
    (r, p)
}

/// Holes (OpenSubdiv's): a hole face is refined as if it were there, so every point equals
/// the refinement without holes bit for bit, its `4^l` child faces at level `l` are flagged
/// holes and no other face is, and `kobbelt()` leaves exactly those faces out.
fn holes_are_refined_and_left_out(
    scheme: krpa_scheme::SchemeKind,
    s: &MeshSoup,
    levels: usize,
) -> Result<(), TestCaseError> {
    let (r, p) = holed_run(scheme, s, true, levels);
    let (r0, p0) = holed_run(scheme, s, false, levels);
    prop_assert_eq!(&p, &p0);
    for l in 0..=levels {
        let (f, f0) = (r.faces(l), r0.faces(l));
        prop_assert_eq!(f.len(), f0.len());
        let flagged = (0..f.len()).filter(|&i| f.is_hole(i)).count();
        prop_assert_eq!(flagged, s.holes.len() * 4usize.pow(l as u32));
        for i in 0..f.len() {
            prop_assert_eq!(f.face(i), f0.face(i));
            let parent = r.base_faces(l).unwrap()[i];
            prop_assert_eq!(f.is_hole(i), s.holes.contains(&parent));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Kobbelt on grids with holes (see `holes_are_refined_and_left_out`), and the one-call
    /// function leaves the hole faces out.
    #[test]
    fn kobbelt_refines_holes(s in strategies::grid_with_holes(), levels in 1usize..=3) {
        holes_are_refined_and_left_out(krpa_scheme::SchemeKind::Kobbelt, &s, levels)?;
        let d = krpa_subdiv::TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices)
            .with_holes(&s.holes);
        let out = kobbelt(&d, &s.positions, levels).unwrap();
        let all = run(kobbelt, &s, levels).unwrap();
        prop_assert_eq!(
            out[levels].num_faces(),
            all[levels].num_faces() - s.holes.len() * 4usize.pow(levels as u32)
        );
        prop_assert_eq!(&out[levels].points, &all[levels].positions);
    }

    /// Butterfly on the same grids triangulated (both triangles of a hole quad are holes).
    #[test]
    fn butterfly_refines_holes(s in strategies::grid_with_holes(), levels in 1usize..=3) {
        let mut t = s.clone();
        t.face_indices = s
            .face_indices
            .chunks(4)
            .flat_map(|q| [q[0], q[1], q[2], q[0], q[2], q[3]])
            .collect();
        t.face_sizes = vec![3; 2 * s.face_sizes.len()];
        t.holes = s.holes.iter().flat_map(|&f| [2 * f, 2 * f + 1]).collect();
        holes_are_refined_and_left_out(krpa_scheme::SchemeKind::Butterfly, &t, levels)?;
    }
}
