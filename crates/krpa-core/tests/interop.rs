//! The optional point types (glam's `Vec3A`, nalgebra's points) agree with `[f64; 3]` /
//! `[f32; 3]`, and the serde forms of `Homogeneous` and `Interval` round-trip.

#![allow(clippy::unwrap_used)]

use krpa_core::{Coordinates, Cross, Euclidean, Linear};
use proptest::prelude::*;

fn arb3() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-1e3..1e3_f64)
}

fn close(a: [f64; 3], b: [f64; 3], scale: f64) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() <= 1e-9 * (1.0 + scale))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// `Vec3A` (16-byte aligned, f32) combines, dots and crosses like `[f32; 3]`.
    #[cfg(feature = "glam")]
    #[test]
    fn vec3a_matches_arrays(a in arb3(), b in arb3(), t in -2.0..2.0_f32) {
        let fa = a.map(|x| x as f32);
        let fb = b.map(|x| x as f32);
        let (ga, gb) = (glam::Vec3A::from_array(fa), glam::Vec3A::from_array(fb));
        prop_assert_eq!(ga.lerp_to(gb, t).to_array(), fa.lerp_to(fb, t));
        prop_assert_eq!(Linear::sub(ga, gb).to_array(), Linear::sub(fa, fb));
        let scale = (Euclidean::norm(fa) * Euclidean::norm(fb)) as f64;
        prop_assert!(((Euclidean::dot(ga, gb) - Euclidean::dot(fa, fb)) as f64).abs() <= 1e-5 * (1.0 + scale));
        let c = Cross::cross(ga, gb).to_array().map(f64::from);
        let d = fa.cross(fb).map(f64::from);
        prop_assert!((0..3).all(|i| (c[i] - d[i]).abs() <= 1e-5 * (1.0 + scale)));
        prop_assert_eq!(<glam::Vec3A as Coordinates>::from_fn(|i| fa[i]), ga);
        prop_assert_eq!(ga.coord(3), 0.0);
    }

    /// nalgebra's `Point3` and `Vector3` combine, dot and cross like `[f64; 3]`.
    #[cfg(feature = "nalgebra")]
    #[test]
    fn nalgebra_points_match_arrays(a in arb3(), b in arb3(), t in -2.0..2.0_f64) {
        let (pa, pb) = (nalgebra::Point3::from(a), nalgebra::Point3::from(b));
        let m = pa.lerp_to(pb, t);
        prop_assert!(close([m.x, m.y, m.z], a.lerp_to(b, t), a.norm() + b.norm()));
        let scale = a.norm() * b.norm();
        prop_assert!((Euclidean::dot(pa, pb) - Euclidean::dot(a, b)).abs() <= 1e-9 * (1.0 + scale));
        let c = Cross::cross(pa, pb);
        prop_assert!(close([c.x, c.y, c.z], a.cross(b), scale));
        prop_assert_eq!(<nalgebra::Point3<f64> as Coordinates>::from_fn(|i| a[i]), pa);
        prop_assert_eq!(pa.coord(2), a[2]);
        prop_assert_eq!(pa.coord(3), 0.0);
        let (va, vb) = (nalgebra::Vector3::from(a), nalgebra::Vector3::from(b));
        let v = va.lerp_to(vb, t);
        prop_assert!(close([v.x, v.y, v.z], a.lerp_to(b, t), a.norm() + b.norm()));
    }

    /// `Homogeneous` and `Interval` survive JSON unchanged (f64 prints the shortest
    /// round-trip form).
    #[cfg(feature = "serde")]
    #[test]
    fn serde_round_trips(a in arb3(), w in 0.01..100.0_f64, lo in -1e3..1e3_f64, len in 0.0..1e3_f64) {
        let h = krpa_core::Homogeneous::lift(a, w);
        let back: krpa_core::Homogeneous<[f64; 3]> =
            serde_json::from_str(&serde_json::to_string(&h).unwrap()).unwrap();
        prop_assert_eq!(back, h);
        let i = krpa_core::Interval::new(lo, lo + len).unwrap();
        let text = serde_json::to_string(&i).unwrap();
        let back: krpa_core::Interval<f64> = serde_json::from_str(&text).unwrap();
        prop_assert_eq!(back, i);
    }
}

/// A reversed interval in a file is a deserialisation error naming the reason, not an
/// interval with `lo > hi`.
#[cfg(feature = "serde")]
#[test]
fn serde_rejects_reversed_interval() {
    let err = serde_json::from_str::<krpa_core::Interval<f64>>("[2.0, 1.0]").unwrap_err();
    assert!(err.to_string().contains("lo > hi"), "{err}");
    let i: krpa_core::Interval<f64> = serde_json::from_str("[1.0, 2.0]").unwrap();
    assert_eq!((i.lo(), i.hi()), (1.0, 2.0));
}
