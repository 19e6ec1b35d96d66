//! Serde support (feature `serde`): every type is written as the arguments of its
//! validating constructor and read back through it, so a file can never produce a value
//! the constructor would reject; the constructor's error becomes the deserialiser's.

use krpa_core::Real;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::KnotVector;

#[derive(Serialize)]
struct KnotsRef<'a, S> {
    degree: usize,
    knots: &'a [S],
}

#[derive(Deserialize)]
struct Knots<S> {
    degree: usize,
    knots: Vec<S>,
}

/// `{"degree": p, "knots": [...]}`.
impl<S: Real + Serialize> Serialize for KnotVector<S> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        KnotsRef {
            degree: self.degree(),
            knots: self.knots(),
        }
        .serialize(s)
    }
}

/// Through [`KnotVector::new`].
impl<'de, S: Real + Deserialize<'de>> Deserialize<'de> for KnotVector<S> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let k = Knots::<S>::deserialize(d)?;
        KnotVector::new(k.knots, k.degree).map_err(D::Error::custom)
    }
}
