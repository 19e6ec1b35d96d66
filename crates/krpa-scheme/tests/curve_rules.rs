//! Each crease curve rule of `krpa_scheme::CurveRule`, applied to a closed polyline, equals
//! krpa-curve's curve of that rule to 1e-12 (krpa-curve is written independently, from the
//! same published rules): the cubic B-spline rule against `cubic_bspline_subdivision`,
//! Chaikin's against `chaikin`, the 4-point rule against `four_point_subdivision`, the
//! ternary 4-point rule against `ternary_four_point_subdivision`, and the
//! ternary cubic rule against the periodic cubic B-spline itself (its refined polygon, with
//! knots trisected, defines the same curve). Limit masks are points of the curves.

use krpa_curve::{
    BSplineCurve, FOUR_POINT_DEFAULT_TENSION, PolygonKind, chaikin, cubic_bspline_subdivision,
    four_point_subdivision, ternary_four_point_subdivision,
};
use krpa_scheme::{CurveMask, CurveRule};
use proptest::prelude::*;

type P2 = [f64; 2];

fn close(a: &[P2], b: &[P2]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(p, q)| (p[0] - q[0]).abs() < 1e-12 && (p[1] - q[1]).abs() < 1e-12)
}

fn refine_n(rule: CurveRule, p: &[P2], levels: usize) -> Vec<P2> {
    let mut cur = p.to_vec();
    for _ in 0..levels {
        cur = rule.refine_closed(&cur);
    }
    cur
}

fn apply(mask: CurveMask, p: &[P2], i: usize) -> P2 {
    let n = p.len() as isize;
    let mut q = [0.0; 2];
    for (k, &w) in mask.weights.iter().enumerate() {
        let j = (i as isize + mask.first + k as isize).rem_euclid(n) as usize;
        q[0] += w * p[j][0];
        q[1] += w * p[j][1];
    }
    q
}

fn polygon() -> impl Strategy<Value = Vec<P2>> {
    proptest::collection::vec(
        (-10.0f64..10.0, -10.0f64..10.0).prop_map(|(x, y)| [x, y]),
        4..12,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Binary cubic B-spline (Catmull-Clark and Loop creases): krpa-curve writes
    /// `e_0, v_1, ..., e_{n-1}, v_0`, the rule `v_0, e_0, v_1, ...`: one shift apart.
    #[test]
    fn cubic_rule_is_krpa_curve_cubic_bspline(p in polygon(), levels in 1usize..4) {
        let ours = refine_n(CurveRule::CubicBSpline, &p, levels);
        let theirs = cubic_bspline_subdivision(&p, PolygonKind::Closed, levels).unwrap();
        let m = ours.len();
        let shifted: Vec<P2> = (0..m).map(|j| ours[(j + (1 << levels) - 1) % m]).collect();
        prop_assert!(close(&shifted, &theirs));
    }

    /// Chaikin's rule (Doo-Sabin and mid-edge creases), same order as krpa-curve's.
    #[test]
    fn quadratic_rule_is_krpa_curve_chaikin(p in polygon(), levels in 1usize..4) {
        let ours = refine_n(CurveRule::QuadraticBSpline, &p, levels);
        let theirs = chaikin(&p, PolygonKind::Closed, levels).unwrap();
        prop_assert!(close(&ours, &theirs));
    }

    /// The 4-point rule (butterfly and Kobbelt creases), same order as krpa-curve's.
    #[test]
    fn four_point_rule_is_krpa_curve_four_point(p in polygon(), levels in 1usize..4) {
        let ours = refine_n(CurveRule::FourPoint, &p, levels);
        let theirs =
            four_point_subdivision(&p, PolygonKind::Closed, FOUR_POINT_DEFAULT_TENSION, levels)
                .unwrap();
        prop_assert!(close(&ours, &theirs));
        // Interpolating: the old points are kept, every 2^levels-th.
        for (i, q) in p.iter().enumerate() {
            prop_assert_eq!(*q, ours[i << levels]);
        }
    }

    /// The ternary 4-point rule (interpolating sqrt(3) boundaries and creases), same order
    /// as krpa-curve's.
    #[test]
    fn ternary_four_point_rule_is_krpa_curve_ternary_four_point(p in polygon(), levels in 1usize..3) {
        let ours = refine_n(CurveRule::TernaryFourPoint, &p, levels);
        let theirs = ternary_four_point_subdivision(&p, PolygonKind::Closed, levels).unwrap();
        prop_assert!(close(&ours, &theirs));
        let step = 3usize.pow(levels as u32);
        for (i, q) in p.iter().enumerate() {
            prop_assert_eq!(*q, ours[i * step]);
        }
    }

    /// The ternary cubic rule (Kobbelt's sqrt(3) boundary, two steps): the refined polygon
    /// of `3 n` points is the control polygon of the same periodic cubic B-spline with knot
    /// spacing 1/3. Control point `k` of krpa-curve's periodic curve (knots `u_i = i`)
    /// belongs to parameter `k + 2`, so refined point `q_{3i}` (the vertex point of `p_i`,
    /// at refined parameter `3 i + 2`) sits at original parameter `i + 2`: `t = u / 3 + 4/3`.
    #[test]
    fn ternary_rule_is_the_same_cubic_bspline(p in polygon()) {
        let n = p.len();
        let q = CurveRule::TernaryCubicBSpline.refine_closed(&p);
        prop_assert_eq!(q.len(), 3 * n);
        let c = BSplineCurve::periodic(p.clone(), 3).unwrap();
        let d = BSplineCurve::periodic(q, 3).unwrap();
        for s in 0..=(30 * n) {
            let u = 3.0 + s as f64 / 10.0;
            let mut t = u / 3.0 + 4.0 / 3.0;
            if t < 3.0 {
                t += n as f64;
            }
            let (a, b) = (d.point(u), c.point(t.min(n as f64 + 3.0)));
            prop_assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12,
                "u = {u}: {a:?} vs {b:?}");
        }
    }

    /// Limit masks: the cubic rules' `(1, 4, 1) / 6` is the B-spline at the point's
    /// parameter `i + 2`; Chaikin's edge midpoint is the quadratic B-spline at `i + 2`.
    #[test]
    fn limit_masks_are_points_of_the_curves(p in polygon()) {
        let n = p.len();
        let cubic = BSplineCurve::periodic(p.clone(), 3).unwrap();
        let quad = BSplineCurve::periodic(p.clone(), 2).unwrap();
        for i in 0..n {
            let t = (i + 2) as f64;
            let t3 = if t < 3.0 { t + n as f64 } else { t };
            for rule in [CurveRule::CubicBSpline, CurveRule::TernaryCubicBSpline] {
                let l = apply(rule.limit_mask(), &p, i);
                let c = cubic.point(t3);
                prop_assert!((l[0] - c[0]).abs() < 1e-12 && (l[1] - c[1]).abs() < 1e-12);
            }
            let l = apply(CurveRule::QuadraticBSpline.limit_mask(), &p, i);
            let c = quad.point(t);
            prop_assert!((l[0] - c[0]).abs() < 1e-12 && (l[1] - c[1]).abs() < 1e-12);
            prop_assert_eq!(apply(CurveRule::FourPoint.limit_mask(), &p, i), p[i]);
        }
    }
}

/// The semi-sharp blend, the same for every scheme: Catmull-Clark's and Loop's edge masks
/// at sharpness `s` in (0, 1) are `s * midpoint + (1 - s) * smooth` (DeRose, Kass and
/// Truong 1998), for several `s`.
#[test]
fn semi_sharp_blend_is_shared() {
    use krpa_scheme::{
        CatmullClark, EdgeNeighborhood, Loop, Mask, Options, Scheme, semi_sharp_blend,
    };
    let (mut m, mut smooth) = (Mask::new(), Mask::new());
    for s in [0.125f32, 0.25, 0.5, 0.75, 0.9] {
        let t = f64::from(s);
        assert_eq!(semi_sharp_blend(s), t);
        let e = EdgeNeighborhood::new(s, &[4, 4]);
        CatmullClark::edge_vertex_mask(&Options::default(), &e, &mut m, None, None);
        CatmullClark::smooth_edge_mask(&Options::default(), &e, &mut smooth);
        for (w, sw) in m.vertex.iter().zip(&smooth.vertex) {
            assert!((w - (t * 0.5 + (1.0 - t) * sw)).abs() < 1e-16);
        }
        let e = EdgeNeighborhood::new(s, &[3, 3]);
        Loop::edge_vertex_mask(&Options::default(), &e, &mut m, None, None);
        Loop::smooth_edge_mask(&Options::default(), &e, &mut smooth);
        for (w, sw) in m.face.iter().zip(&smooth.face) {
            assert!((w - (1.0 - t) * sw).abs() < 1e-16);
        }
        assert!((m.sum() - 1.0).abs() < 1e-15);
    }
}
