//! Serde support (feature `serde`): every type is written as the arguments of its
//! validating constructor and read back through it, so a file can never produce a value
//! the constructor would reject; the constructor's error becomes the deserialiser's.

use krpa_core::Linear;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::BezierTriangle;

#[derive(Serialize, Deserialize)]
struct Triangle<Pts> {
    degree: usize,
    points: Pts,
}

/// `{"degree": n, "points": [...]}` in [`BezierTriangle::new`]'s order.
impl<P: Linear + Serialize> Serialize for BezierTriangle<P> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        Triangle {
            degree: self.degree(),
            points: self.control_points(),
        }
        .serialize(s)
    }
}

/// Through [`BezierTriangle::new`].
impl<'de, P: Linear + Deserialize<'de>> Deserialize<'de> for BezierTriangle<P> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let t = Triangle::<Vec<P>>::deserialize(d)?;
        BezierTriangle::new(t.degree, t.points).map_err(D::Error::custom)
    }
}
