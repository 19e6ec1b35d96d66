//! Serde support (feature `serde`): every type is written as the arguments of its
//! validating constructor and read back through it, so a file can never produce a value
//! the constructor would reject; the constructor's error becomes the deserialiser's.

use krpa_basis::KnotVector;
use krpa_core::Linear;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::{BSplineCurve, BezierCurve, NurbsCurve};

#[derive(Serialize, Deserialize)]
struct Bezier<Pts> {
    points: Pts,
}

#[derive(Serialize, Deserialize)]
struct BSpline<Pts, K> {
    points: Pts,
    knots: K,
}

#[derive(Serialize, Deserialize)]
struct Nurbs<Pts, W, K> {
    points: Pts,
    weights: W,
    knots: K,
}

/// `{"points": [...]}`.
impl<P: Linear + Serialize> Serialize for BezierCurve<P> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        Bezier {
            points: self.control_points(),
        }
        .serialize(s)
    }
}

/// Through [`BezierCurve::new`].
impl<'de, P: Linear + Deserialize<'de>> Deserialize<'de> for BezierCurve<P> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let b = Bezier::<Vec<P>>::deserialize(d)?;
        BezierCurve::new(b.points).map_err(D::Error::custom)
    }
}

/// `{"points": [...], "knots": {"degree": p, "knots": [...]}}`.
impl<P: Linear + Serialize> Serialize for BSplineCurve<P>
where
    P::Scalar: Serialize,
{
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        BSpline {
            points: self.control_points(),
            knots: self.knot_vector(),
        }
        .serialize(s)
    }
}

/// Through [`KnotVector::new`] and [`BSplineCurve::new`].
impl<'de, P: Linear + Deserialize<'de>> Deserialize<'de> for BSplineCurve<P>
where
    P::Scalar: Deserialize<'de>,
{
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let b = BSpline::<Vec<P>, KnotVector<P::Scalar>>::deserialize(d)?;
        BSplineCurve::new(b.points, b.knots).map_err(D::Error::custom)
    }
}

/// `{"points": [...], "weights": [...], "knots": {...}}` (the projected points and their
/// weights, not the homogeneous ones).
impl<P: Linear + Serialize> Serialize for NurbsCurve<P>
where
    P::Scalar: Serialize,
{
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        Nurbs {
            points: self.control_points(),
            weights: self.weights(),
            knots: self.knot_vector(),
        }
        .serialize(s)
    }
}

/// Through [`KnotVector::new`] and [`NurbsCurve::new`].
impl<'de, P: Linear + Deserialize<'de>> Deserialize<'de> for NurbsCurve<P>
where
    P::Scalar: Deserialize<'de>,
{
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let b = Nurbs::<Vec<P>, Vec<P::Scalar>, KnotVector<P::Scalar>>::deserialize(d)?;
        NurbsCurve::new(b.points, b.weights, b.knots).map_err(D::Error::custom)
    }
}
