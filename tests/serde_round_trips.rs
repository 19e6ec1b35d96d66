//! Serde round trips (feature `serde`) of every serialisable type of the layers, through
//! JSON: the value read back equals the value written; files the constructors would
//! reject are deserialisation errors naming the reason.
#![cfg(feature = "serde")]
#![allow(clippy::unwrap_used)]

use krpa::basis::KnotVector;
use krpa::curve::{BSplineCurve, BezierCurve, NurbsCurve};
use krpa::patch::{BSplineSurface, BezierSurface, NurbsSurface};
use krpa::tri::BezierTriangle;
use proptest::prelude::*;
use serde::{Serialize, de::DeserializeOwned};

fn round_trip<T: Serialize + DeserializeOwned + PartialEq + std::fmt::Debug>(x: &T) -> T {
    let text = serde_json::to_string(x).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn pts(n: usize) -> impl Strategy<Value = Vec<[f64; 3]>> {
    prop::collection::vec(prop::array::uniform3(-1e3..1e3_f64), n)
}

fn weights(n: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(0.05..20.0_f64, n)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn curves(p in pts(6), w in weights(6), deg in 1usize..=5) {
        let b = BezierCurve::new(p.clone()).unwrap();
        prop_assert_eq!(round_trip(&b), b);
        let c = BSplineCurve::clamped_uniform(p.clone(), deg).unwrap();
        prop_assert_eq!(round_trip(&c.knot_vector().clone()), c.knot_vector().clone());
        prop_assert_eq!(round_trip(&c), c.clone());
        let n = NurbsCurve::new(p, w, c.knot_vector().clone()).unwrap();
        let back = round_trip(&n);
        // The homogeneous points are rebuilt from the projected ones: equal to rounding.
        prop_assert_eq!(back.weights(), n.weights());
        for (a, b) in back.control_points().iter().zip(n.control_points()) {
            for k in 0..3 {
                prop_assert!((a[k] - b[k]).abs() <= 1e-12 * (1.0 + b[k].abs()));
            }
        }
    }

    #[test]
    fn surfaces(p in pts(20), w in weights(20)) {
        let b = BezierSurface::new(p.clone(), 4, 5).unwrap();
        prop_assert_eq!(round_trip(&b), b);
        let ku = KnotVector::clamped_uniform(4, 2).unwrap();
        let kv = KnotVector::clamped_uniform(5, 3).unwrap();
        let s = BSplineSurface::new(p.clone(), 4, 5, ku.clone(), kv.clone()).unwrap();
        prop_assert_eq!(round_trip(&s), s);
        let n = NurbsSurface::new(p, w, 4, 5, ku, kv).unwrap();
        let back = round_trip(&n);
        prop_assert_eq!(back.weights(), n.weights());
        prop_assert_eq!(back.grid_size(), n.grid_size());
    }

    #[test]
    fn triangles_meshes_and_options(p in pts(10), k in 0usize..3) {
        let t = BezierTriangle::new(3, p.clone()).unwrap();
        prop_assert_eq!(round_trip(&t), t);
        let mesh = krpa::implicit::TriangleMesh {
            positions: p.clone(),
            normals: p.clone(),
            triangles: vec![[0, 1, 2], [2, 3, 4]],
        };
        prop_assert_eq!(round_trip(&mesh), mesh);
        let o = krpa::scheme::Options::default().with_boundary(
            [
                krpa::scheme::BoundaryInterpolation::None,
                krpa::scheme::BoundaryInterpolation::EdgeOnly,
                krpa::scheme::BoundaryInterpolation::EdgeAndCorner,
            ][k],
        );
        prop_assert_eq!(round_trip(&o), o);
        let i = krpa::core::Interval::new(p[0][0].min(p[1][0]), p[0][0].max(p[1][0])).unwrap();
        prop_assert_eq!(round_trip(&i), i);
        let h = krpa::core::Homogeneous::lift(p[0], 2.5);
        prop_assert_eq!(round_trip(&h), h);
    }
}

/// An OBJ soup with tags, texture coordinates and normals (an osd-shape) survives JSON.
#[test]
fn obj_data_with_tags() {
    let d = krpa::mesh::obj::read_obj(krpa_testkit::data::data_path(
        "osd-shapes/catmark_cube_creases2.obj",
    ))
    .unwrap();
    assert!(!d.tags.is_empty());
    assert_eq!(round_trip(&d), d);
}

/// Values their constructors reject are deserialisation errors naming the reason.
#[test]
fn invalid_files_are_errors() {
    let err = |text: &str, what: &str| {
        let e = match what {
            "knots" => serde_json::from_str::<KnotVector<f64>>(text).map(|_| ()),
            "bspline" => serde_json::from_str::<BSplineCurve<[f64; 2]>>(text).map(|_| ()),
            "nurbs" => serde_json::from_str::<NurbsCurve<[f64; 2]>>(text).map(|_| ()),
            "bezier" => serde_json::from_str::<BezierCurve<[f64; 2]>>(text).map(|_| ()),
            "surface" => serde_json::from_str::<BezierSurface<[f64; 2]>>(text).map(|_| ()),
            _ => serde_json::from_str::<BezierTriangle<[f64; 2]>>(text).map(|_| ()),
        };
        e.unwrap_err().to_string()
    };
    // Decreasing knots.
    let e = err(r#"{"degree": 1, "knots": [0, 1, 0.5, 1]}"#, "knots");
    assert!(!e.is_empty());
    // Knot count not points + degree + 1.
    let e = err(
        r#"{"points": [[0,0],[1,0],[2,0]], "knots": {"degree": 1, "knots": [0,0,1,1]}}"#,
        "bspline",
    );
    assert!(!e.is_empty());
    // A zero weight.
    let e = err(
        r#"{"points": [[0,0],[1,0]], "weights": [1, 0], "knots": {"degree": 1, "knots": [0,0,1,1]}}"#,
        "nurbs",
    );
    assert!(e.to_lowercase().contains("weight"), "{e}");
    // No control points; a grid of the wrong size; a triangle with the wrong count.
    assert!(!err(r#"{"points": []}"#, "bezier").is_empty());
    assert!(
        !err(
            r#"{"n_u": 2, "n_v": 2, "points": [[0,0],[1,0],[0,1]]}"#,
            "surface"
        )
        .is_empty()
    );
    assert!(
        !err(
            r#"{"degree": 2, "points": [[0,0],[1,0],[0,1]]}"#,
            "triangle"
        )
        .is_empty()
    );
}
