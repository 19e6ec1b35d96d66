//! Serde support (feature `serde`): every type is written as the arguments of its
//! validating constructor and read back through it, so a file can never produce a value
//! the constructor would reject; the constructor's error becomes the deserialiser's.

use krpa_basis::KnotVector;
use krpa_core::Linear;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::{BSplineSurface, BezierSurface, NurbsSurface};

#[derive(Serialize, Deserialize)]
struct Bezier<Pts> {
    n_u: usize,
    n_v: usize,
    points: Pts,
}

#[derive(Serialize, Deserialize)]
struct BSpline<Pts, K> {
    n_u: usize,
    n_v: usize,
    points: Pts,
    knots_u: K,
    knots_v: K,
}

#[derive(Serialize, Deserialize)]
struct Nurbs<Pts, W, K> {
    n_u: usize,
    n_v: usize,
    points: Pts,
    weights: W,
    knots_u: K,
    knots_v: K,
}

/// `{"n_u", "n_v", "points"}` (points row-major, `points[i * n_v + j]`, `i` along `u`).
impl<P: Linear + Serialize> Serialize for BezierSurface<P> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        let (n_u, n_v) = self.grid_size();
        Bezier {
            n_u,
            n_v,
            points: self.control_points(),
        }
        .serialize(s)
    }
}

/// Through [`BezierSurface::new`].
impl<'de, P: Linear + Deserialize<'de>> Deserialize<'de> for BezierSurface<P> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let b = Bezier::<Vec<P>>::deserialize(d)?;
        BezierSurface::new(b.points, b.n_u, b.n_v).map_err(D::Error::custom)
    }
}

/// `{"n_u", "n_v", "points", "knots_u", "knots_v"}`.
impl<P: Linear + Serialize> Serialize for BSplineSurface<P>
where
    P::Scalar: Serialize,
{
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        let (n_u, n_v) = self.grid_size();
        BSpline {
            n_u,
            n_v,
            points: self.control_points(),
            knots_u: self.knots_u(),
            knots_v: self.knots_v(),
        }
        .serialize(s)
    }
}

/// Through [`KnotVector::new`] and [`BSplineSurface::new`].
impl<'de, P: Linear + Deserialize<'de>> Deserialize<'de> for BSplineSurface<P>
where
    P::Scalar: Deserialize<'de>,
{
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let b = BSpline::<Vec<P>, KnotVector<P::Scalar>>::deserialize(d)?;
        BSplineSurface::new(b.points, b.n_u, b.n_v, b.knots_u, b.knots_v).map_err(D::Error::custom)
    }
}

/// `{"n_u", "n_v", "points", "weights", "knots_u", "knots_v"}` (projected points).
impl<P: Linear + Serialize> Serialize for NurbsSurface<P>
where
    P::Scalar: Serialize,
{
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        let (n_u, n_v) = self.grid_size();
        Nurbs {
            n_u,
            n_v,
            points: self.control_points(),
            weights: self.weights(),
            knots_u: self.knots_u(),
            knots_v: self.knots_v(),
        }
        .serialize(s)
    }
}

/// Through [`KnotVector::new`] and [`NurbsSurface::new`].
impl<'de, P: Linear + Deserialize<'de>> Deserialize<'de> for NurbsSurface<P>
where
    P::Scalar: Deserialize<'de>,
{
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let b = Nurbs::<Vec<P>, Vec<P::Scalar>, KnotVector<P::Scalar>>::deserialize(d)?;
        NurbsSurface::new(b.points, b.weights, b.n_u, b.n_v, b.knots_u, b.knots_v)
            .map_err(D::Error::custom)
    }
}
