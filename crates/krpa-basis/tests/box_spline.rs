//! The regular Loop patch basis (quartic three-direction box spline): partition of unity,
//! non-negativity, derivatives against finite differences, published values at the corners
//! (Loop's limit mask) and C2 continuity across the triangle's edges (the same box spline
//! seen from the neighbouring lattice triangle).

use krpa_basis::{
    LOOP_PATCH_LATTICE, loop_patch_bezier_points, loop_patch_weights, triangle_bernstein_all_into,
    triangle_index,
};
use proptest::prelude::*;

/// The centred box spline `N(x, y)` at any point of the plane, from the patch over the
/// lattice triangle holding it: lower triangles `(p, p + e1, p + e2)` are patches directly;
/// an upper triangle `(p + e1, p + e1 + e2, p + e2)` is the lower one reflected through its
/// edge's midpoint, `(s, t) -> (1 - s, 1 - t)` with the lattice reflected too.
fn box_spline(x: f64, y: f64) -> [f64; 6] {
    let (i, j) = (x.floor(), y.floor());
    let (s, t) = (x - i, y - j);
    let (a, b) = (-i as i32, -j as i32);
    if s + t <= 1.0 {
        let w = loop_patch_weights(s, t);
        match LOOP_PATCH_LATTICE.iter().position(|&p| p == [a, b]) {
            Some(k) => core::array::from_fn(|d| w[d][k]),
            None => [0.0; 6],
        }
    } else {
        // Point (s, t) of the upper triangle = (1 - s, 1 - t) of the lower one seen from
        // the opposite corner (1, 1) with the lattice turned by 180 degrees.
        let w = loop_patch_weights(1.0 - s, 1.0 - t);
        let q = [1 - a, 1 - b];
        let sign = [1.0, -1.0, -1.0, 1.0, 1.0, 1.0];
        match LOOP_PATCH_LATTICE.iter().position(|&p| p == q) {
            Some(k) => core::array::from_fn(|d| sign[d] * w[d][k]),
            None => [0.0; 6],
        }
    }
}

#[test]
fn corners_are_loops_limit_mask() {
    // Loop's regular limit mask (valence 6): 1/2 at the vertex, 1/12 at each neighbour
    // (Loop 1987; Hoppe et al., SIGGRAPH 1994, chi = 1 / (3 / (8 beta) + n)).
    for (k, (s, t)) in [(0.0f64, 0.0f64), (1.0, 0.0), (0.0, 1.0)]
        .into_iter()
        .enumerate()
    {
        let w = loop_patch_weights(s, t);
        let c = LOOP_PATCH_LATTICE[k];
        for (m, p) in LOOP_PATCH_LATTICE.iter().enumerate() {
            let d = [p[0] - c[0], p[1] - c[1]];
            let nb = [[1, 0], [0, 1], [-1, 1], [-1, 0], [0, -1], [1, -1]].contains(&d);
            let want = if m == k {
                0.5
            } else if nb {
                1.0 / 12.0
            } else {
                0.0
            };
            assert!(
                (w[0][m] - want).abs() < 1e-15,
                "corner {k} point {m}: {}",
                w[0][m]
            );
        }
    }
}

/// The box spline is symmetric under the lattice's symmetries: swapping `s` and `t`
/// swaps `(a, b)` with `(b, a)`.
#[test]
fn symmetric_under_swapping_directions() {
    for (s, t) in [(0.1f64, 0.2f64), (0.3, 0.6), (0.25, 0.25)] {
        let (w, v) = (loop_patch_weights(s, t), loop_patch_weights(t, s));
        for (k, p) in LOOP_PATCH_LATTICE.iter().enumerate() {
            let m = LOOP_PATCH_LATTICE
                .iter()
                .position(|q| *q == [p[1], p[0]])
                .unwrap();
            assert!((w[0][k] - v[0][m]).abs() < 1e-15);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..Default::default() })]
    #[test]
    fn partition_of_unity_and_non_negative(s in 0.0..1.0f64, f in 0.0..1.0f64) {
        let t = (1.0 - s) * f;
        let w = loop_patch_weights(s, t);
        prop_assert!((w[0].iter().sum::<f64>() - 1.0).abs() < 1e-14);
        prop_assert!(w[0].iter().all(|&x| x >= -1e-15));
        for d in &w[1..] {
            prop_assert!(d.iter().sum::<f64>().abs() < 1e-13);
        }
        // f32 agrees.
        let w32 = loop_patch_weights(s as f32, t as f32);
        prop_assert!((0..12).all(|k| (f64::from(w32[0][k]) - w[0][k]).abs() < 1e-6));
    }

    #[test]
    fn derivatives_equal_finite_differences(s in 0.05..0.9f64, f in 0.05..0.95f64) {
        let t = (1.0 - s) * f;
        let h = 1e-5;
        let w = loop_patch_weights(s, t);
        let (sp, sm) = (loop_patch_weights(s + h, t), loop_patch_weights(s - h, t));
        let (tp, tm) = (loop_patch_weights(s, t + h), loop_patch_weights(s, t - h));
        for k in 0..12 {
            let fd = |a: f64, b: f64| (a - b) / (2.0 * h);
            prop_assert!((w[1][k] - fd(sp[0][k], sm[0][k])).abs() < 1e-8);
            prop_assert!((w[2][k] - fd(tp[0][k], tm[0][k])).abs() < 1e-8);
            prop_assert!((w[3][k] - fd(sp[1][k], sm[1][k])).abs() < 1e-8);
            prop_assert!((w[4][k] - fd(tp[1][k], tm[1][k])).abs() < 1e-8);
            prop_assert!((w[5][k] - fd(tp[2][k], tm[2][k])).abs() < 1e-8);
        }
    }

    /// The box spline is C2: values and first and second derivatives agree on both sides
    /// of every lattice line through its support.
    #[test]
    fn c2_across_lattice_lines(x in -2.0..2.0f64, y in -2.0..2.0f64, dir in 0usize..3) {
        let eps = 1e-9;
        // Snap to a lattice line of direction `dir` and step across it.
        let (p, q) = match dir {
            0 => { let y = y.round(); ((x, y - eps), (x, y + eps)) }
            1 => { let x = x.round(); ((x - eps, y), (x + eps, y)) }
            _ => { let c = (x + y).round(); let x = c - y; ((x - eps, y), (x + eps, y)) }
        };
        let (a, b) = (box_spline(p.0, p.1), box_spline(q.0, q.1));
        for d in 0..6 {
            prop_assert!((a[d] - b[d]).abs() < 1e-7, "d = {d}: {} vs {}", a[d], b[d]);
        }
    }

    /// The patch as a quartic Bezier triangle (`loop_patch_bezier_points`): the Bernstein
    /// sum at barycentric `(1 - s - t, s, t)` equals the box-spline sum, for random nets.
    #[test]
    fn bezier_points_equal_the_box_spline(
        s in 0.0..1.0f64,
        f in 0.0..1.0f64,
        pts in proptest::array::uniform12(-10.0..10.0f64),
    ) {
        let t = (1.0 - s) * f;
        let b = loop_patch_bezier_points(&pts);
        let mut bern = [0.0; 15];
        triangle_bernstein_all_into(4, 1.0 - s - t, s, t, &mut bern).unwrap();
        let bezier: f64 = bern.iter().zip(&b).map(|(w, p)| w * p).sum();
        let w = loop_patch_weights(s, t);
        let direct: f64 = w[0].iter().zip(&pts).map(|(w, p)| w * p).sum();
        prop_assert!((bezier - direct).abs() < 1e-12, "{bezier} vs {direct}");
    }
}

/// The B-net of the box spline `M_222` over a lattice triangle at its centre: 24 times the
/// Bezier ordinates of the centre's basis function are the integers of the B-net as drawn
/// in the box-spline literature (de Boor, Hoellig and Riemenschneider, *Box splines*, 1993):
/// 12 at the centre and next to it (the gradient vanishes at the maximum), 2 at the two
/// far corners (its Loop limit weight 1/12), symmetric under swapping `c1` and `c2`.
#[test]
fn bezier_points_of_the_centre_function() {
    let mut pts = [0.0f64; 12];
    pts[0] = 1.0;
    let b = loop_patch_bezier_points(&pts);
    // In the layout of krpa_basis::triangle: (4,0,0), (3,1,0), (3,0,1), (2,2,0), ...
    let expected = [12, 12, 12, 8, 10, 8, 4, 6, 6, 4, 2, 3, 4, 3, 2];
    for (k, (&x, &e)) in b.iter().zip(&expected).enumerate() {
        assert!(
            (24.0 * x - f64::from(e)).abs() < 1e-13,
            "ordinate {k}: {} vs {e}",
            24.0 * x
        );
    }
    let at = |i, j, k| b[triangle_index(4, i, j, k).unwrap()];
    for i in 0..=4 {
        for j in 0..=4 - i {
            assert!((at(i, j, 4 - i - j) - at(i, 4 - i - j, j)).abs() < 1e-15);
        }
    }
}
