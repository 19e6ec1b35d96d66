//! The ternary cubic B-spline rule: a hand-computed step, and the refined polygon as the
//! control polygon of the same uniform cubic B-spline on knots trisected, evaluated
//! independently by krpa-basis (The NURBS Book A2.1 + A2.2). The ternary 4-point rule:
//! interpolation, cubic precision (samples of a random cubic at the integers refine to its
//! samples at the thirds, away from the ghost-point ends), counts and errors.

use krpa_basis::KnotVector;
use krpa_core::{Euclidean, Linear};
use krpa_curve::{
    CurveError, PolygonKind, ternary_cubic_bspline_subdivision, ternary_four_point_subdivision,
};
use proptest::prelude::*;

type V2 = [f64; 2];

fn bspline_point(points: &[V2], kv: &KnotVector<f64>, u: f64) -> V2 {
    let d = kv.degree();
    let span = kv.find_span(u);
    let mut n = vec![0.0; d + 1];
    kv.basis_funs(span, u, &mut n);
    (0..=d).fold([0.0, 0.0], |acc, j| {
        acc.add_scaled(points[span - d + j], n[j])
    })
}

/// The knots `0, 1, ..., n + 3` trisected `levels` times, restricted to the points the
/// open rule keeps: spacing `h = 3^-levels`, `u_i = 3 - 3 h + i h` (domain `[3, n]`).
fn trisected_knots(n_points: usize, levels: usize) -> KnotVector<f64> {
    let h = (1.0_f64 / 3.0).powi(levels as i32);
    let knots = (0..n_points + 4)
        .map(|i| 3.0 - 3.0 * h + i as f64 * h)
        .collect();
    KnotVector::new(knots, 3).unwrap()
}

/// Kobbelt 2000, section 4: one ternary step of the polygon (0, 27, 54, 81) on a line maps
/// to equally spaced points (the rule reproduces linear functions), and on the parabola
/// samples (i, i^2) every new point lies on the same parabola shifted by the B-spline's
/// constant offset 1/3 h^2 (computed by hand: the cubic B-spline of samples of x^2 is
/// x^2 + 1/3 in unit spacing; after trisection the control points of that curve are
/// x^2 + 1/27).
#[test]
fn hand_computed_steps() {
    let line: Vec<V2> = (0..4).map(|i| [27.0 * i as f64, 0.0]).collect();
    let r = ternary_cubic_bspline_subdivision(&line, PolygonKind::Open, 1).unwrap();
    let want: Vec<V2> = (0..6)
        .map(|i| [27.0 + 9.0 * (i as f64 - 1.0), 0.0])
        .collect();
    assert_eq!(r, want);
    let parabola: Vec<V2> = (0..6).map(|i| [i as f64, (i * i) as f64]).collect();
    let r = ternary_cubic_bspline_subdivision(&parabola, PolygonKind::Open, 1).unwrap();
    for q in &r {
        let y = q[0] * q[0] + 1.0 / 3.0 - 1.0 / 27.0;
        assert!((q[1] - y).abs() < 1e-12, "{q:?}");
    }
}

#[test]
fn counts_and_errors() {
    let p: Vec<V2> = (0..5).map(|i| [i as f64, (i % 2) as f64]).collect();
    let c = ternary_cubic_bspline_subdivision(&p, PolygonKind::Closed, 2).unwrap();
    assert_eq!(c.len(), 45);
    let o = ternary_cubic_bspline_subdivision(&p, PolygonKind::Open, 2).unwrap();
    assert_eq!(o.len(), 3 * (3 * 5 - 6) - 6);
    assert_eq!(
        ternary_cubic_bspline_subdivision(&p, PolygonKind::Open, 0).unwrap(),
        p
    );
    assert!(matches!(
        ternary_cubic_bspline_subdivision(&p[..3], PolygonKind::Open, 1),
        Err(CurveError::TooFewPoints {
            needed: 4,
            got: 3,
            ..
        })
    ));
    assert!(matches!(
        ternary_cubic_bspline_subdivision(&p[..2], PolygonKind::Closed, 1),
        Err(CurveError::TooFewPoints {
            needed: 3,
            got: 2,
            ..
        })
    ));
    assert!(matches!(
        ternary_cubic_bspline_subdivision(&p, PolygonKind::Closed, 200),
        Err(CurveError::InvalidArgument(_))
    ));
}

fn polygon(min: usize, max: usize) -> impl Strategy<Value = Vec<V2>> {
    prop::collection::vec(prop::array::uniform2(-10.0..10.0_f64), min..=max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The open refinement is the control polygon of the same uniform cubic B-spline on the
    /// trisected knots.
    #[test]
    fn open_refinement_preserves_the_bspline(p in polygon(4, 9), levels in 1..4_usize, us in prop::collection::vec(0.0..=1.0_f64, 8)) {
        let r = ternary_cubic_bspline_subdivision(&p, PolygonKind::Open, levels).unwrap();
        let kv = KnotVector::uniform(p.len(), 3).unwrap();
        let kr = trisected_knots(r.len(), levels);
        let (lo, hi) = kv.domain();
        prop_assert_eq!(kr.domain(), (lo, hi));
        for s in us {
            let u = lo + s * (hi - lo);
            let a = bspline_point(&p, &kv, u);
            let b = bspline_point(&r, &kr, u);
            prop_assert!(a.distance(b) <= 1e-11, "u = {u}: {a:?} vs {b:?}");
        }
    }

    /// The closed rule is periodic: the open refinement of the wrapped polygon
    /// `p_0 .. p_{n-1}, p_0, p_1, p_2` is a cyclic window of the closed refinement.
    #[test]
    fn closed_refinement_is_the_periodic_bspline(p in polygon(3, 8), levels in 1..4_usize) {
        let closed = ternary_cubic_bspline_subdivision(&p, PolygonKind::Closed, levels).unwrap();
        prop_assert_eq!(closed.len(), p.len() * 3usize.pow(levels as u32));
        let wrapped: Vec<V2> = p.iter().chain(p.iter().cycle().take(3)).copied().collect();
        let open = ternary_cubic_bspline_subdivision(&wrapped, PolygonKind::Open, levels).unwrap();
        let m = closed.len();
        let found = (0..m).any(|off| {
            open.iter().enumerate().all(|(j, q)| q.distance(closed[(off + j) % m]) <= 1e-11)
        });
        prop_assert!(found);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The ternary 4-point rule keeps every old point and reproduces cubics: the samples
    /// `(t, c(t))` at `t = 0..n` refine to `(t, c(t))` at the thirds, except on the end
    /// edges, where the ghost points are linear extrapolations.
    #[test]
    fn ternary_four_point_keeps_points_and_reproduces_cubics(
        c in prop::array::uniform4(-2.0..2.0_f64),
        n in 4usize..12,
        levels in 1usize..3,
    ) {
        let f = |t: f64| c[0] + t * (c[1] + t * (c[2] + t * c[3]));
        let p: Vec<V2> = (0..n).map(|i| [i as f64, f(i as f64)]).collect();
        let r = ternary_four_point_subdivision(&p, PolygonKind::Open, 1).unwrap();
        prop_assert_eq!(r.len(), 3 * n - 2);
        for i in 0..n {
            prop_assert_eq!(r[3 * i], p[i]);
        }
        for (k, q) in r.iter().enumerate().take(3 * n - 5).skip(3) {
            let t = k as f64 / 3.0;
            prop_assert!((q[0] - t).abs() < 1e-12 && (q[1] - f(t)).abs() < 1e-9, "{k}: {q:?}");
        }
        let closed = ternary_four_point_subdivision(&p, PolygonKind::Closed, levels).unwrap();
        prop_assert_eq!(closed.len(), n * 3usize.pow(levels as u32));
    }
}

#[test]
fn ternary_four_point_counts_and_errors() {
    let p: [V2; 2] = [[0.0, 0.0], [1.0, 0.0]];
    // Two points: a straight segment trisected.
    let r = ternary_four_point_subdivision(&p, PolygonKind::Open, 1).unwrap();
    assert_eq!(r.len(), 4);
    assert!((r[1][0] - 1.0 / 3.0).abs() < 1e-15 && (r[2][0] - 2.0 / 3.0).abs() < 1e-15);
    assert!(matches!(
        ternary_four_point_subdivision(&p[..1], PolygonKind::Open, 1),
        Err(CurveError::TooFewPoints { .. })
    ));
    assert!(matches!(
        ternary_four_point_subdivision(&p, PolygonKind::Closed, 1),
        Err(CurveError::TooFewPoints { .. })
    ));
    assert!(matches!(
        ternary_four_point_subdivision(&p, PolygonKind::Open, 200),
        Err(CurveError::InvalidArgument(_))
    ));
}
