//! The one table from a [`SchemeKind`] to its rules: every scheme's rules type of
//! krpa-scheme implements [`Rules`], and the engine reaches a scheme's weights only through
//! [`dispatch`] (its one `match` over the schemes), never by naming a scheme.
//!
//! A scheme's rules are either OpenSubdiv-style masks (a [`Scheme`] impl: Bilinear,
//! Catmull-Clark, Loop), which the generic interpolation, limit and face-varying code runs
//! monomorphised over ([`with_masks`]), or a weight table per step (sqrt(3), Doo-Sabin,
//! butterfly, mid-edge, Kobbelt, interpolating sqrt(3)), built from the scheme's rule
//! functions on the parent [`Level`] ([`step_table`]).

use krpa_scheme::{
    Bilinear, Butterfly, CatmullClark, Crease, DooSabin, InterpolatingSqrt3, Kobbelt, Loop,
    MidEdge, Scheme, SchemeKind, Sqrt3,
};

use crate::split::weights::{self, WeightTable};
use crate::{Level, Refinement};

/// Code generic over a mask scheme ([`Scheme`]), run by [`with_masks`].
pub(crate) trait MaskVisitor {
    /// What the code returns.
    type Output;
    /// Runs the code for the mask scheme `S`.
    fn visit<S: Scheme>(self) -> Self::Output;
}

/// The engine's view of one scheme's rules: masks or a per-step weight table (exactly one
/// of the two).
pub(crate) trait Rules: 'static {
    /// Runs `v` over the scheme's masks; `None` for a scheme whose weights are a table.
    fn with_masks<V: MaskVisitor>(v: V) -> Option<V::Output> {
        let _ = v;
        None
    }
    /// The weight table of the step `r` from `p`; `None` for a mask scheme.
    fn table(p: &Level, r: &Refinement, crease: &Crease) -> Option<WeightTable> {
        let _ = (p, r, crease);
        None
    }
}

/// Code generic over a scheme's [`Rules`], run by [`dispatch`].
pub(crate) trait RulesVisitor {
    /// What the code returns.
    type Output;
    /// Runs the code for the rules `R`.
    fn visit<R: Rules>(self) -> Self::Output;
}

/// Runs `v` with the rules of `kind`: the one place where a [`SchemeKind`] becomes its
/// rules type. A new scheme is one line here.
pub(crate) fn dispatch<V: RulesVisitor>(kind: SchemeKind, v: V) -> V::Output {
    match kind {
        SchemeKind::Bilinear => v.visit::<Bilinear>(),
        SchemeKind::CatmullClark => v.visit::<CatmullClark>(),
        SchemeKind::Loop => v.visit::<Loop>(),
        SchemeKind::Sqrt3 => v.visit::<Sqrt3>(),
        SchemeKind::DooSabin => v.visit::<DooSabin>(),
        SchemeKind::Butterfly => v.visit::<Butterfly>(),
        SchemeKind::MidEdge => v.visit::<MidEdge>(),
        SchemeKind::Kobbelt => v.visit::<Kobbelt>(),
        SchemeKind::InterpolatingSqrt3 => v.visit::<InterpolatingSqrt3>(),
    }
}

/// Runs `v` over the masks of `kind`; `None` when its weights are a table (the entry
/// points refuse those first, or take the table).
pub(crate) fn with_masks<V: MaskVisitor>(kind: SchemeKind, v: V) -> Option<V::Output> {
    struct Masks<V>(V);
    impl<V: MaskVisitor> RulesVisitor for Masks<V> {
        type Output = Option<V::Output>;
        fn visit<R: Rules>(self) -> Self::Output {
            R::with_masks(self.0)
        }
    }
    dispatch(kind, Masks(v))
}

/// The weight table of the step `r` from `p` under `kind`; `None` for the mask schemes.
pub(crate) fn step_table(
    kind: SchemeKind,
    p: &Level,
    r: &Refinement,
    crease: &Crease,
) -> Option<WeightTable> {
    struct Table<'a>(&'a Level, &'a Refinement, &'a Crease);
    impl RulesVisitor for Table<'_> {
        type Output = Option<WeightTable>;
        fn visit<R: Rules>(self) -> Self::Output {
            R::table(self.0, self.1, self.2)
        }
    }
    dispatch(kind, Table(p, r, crease))
}

/// The mask schemes: their [`Scheme`] impl.
macro_rules! mask_rules {
    ($($s:ty),*) => {$(
        impl Rules for $s {
            fn with_masks<V: MaskVisitor>(v: V) -> Option<V::Output> {
                Some(v.visit::<Self>())
            }
        }
    )*};
}
mask_rules!(Bilinear, CatmullClark, Loop);

impl Rules for Sqrt3 {
    fn table(p: &Level, r: &Refinement, _: &Crease) -> Option<WeightTable> {
        Some(weights::sqrt3(p, r.trisects()))
    }
}

impl Rules for InterpolatingSqrt3 {
    fn table(p: &Level, r: &Refinement, _: &Crease) -> Option<WeightTable> {
        Some(weights::interpolating_sqrt3(p, r.trisects()))
    }
}

impl Rules for DooSabin {
    fn table(p: &Level, _: &Refinement, _: &Crease) -> Option<WeightTable> {
        Some(weights::doo_sabin(p))
    }
}

impl Rules for MidEdge {
    fn table(p: &Level, _: &Refinement, crease: &Crease) -> Option<WeightTable> {
        Some(weights::mid_edge(p, crease.options().mid_edge_weights))
    }
}

impl Rules for Butterfly {
    fn table(p: &Level, r: &Refinement, crease: &Crease) -> Option<WeightTable> {
        Some(weights::butterfly(p, r, crease))
    }
}

impl Rules for Kobbelt {
    fn table(p: &Level, r: &Refinement, crease: &Crease) -> Option<WeightTable> {
        Some(weights::kobbelt(p, r, crease))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Kind;
    impl MaskVisitor for Kind {
        type Output = SchemeKind;
        fn visit<S: Scheme>(self) -> SchemeKind {
            S::KIND
        }
    }

    /// The table sends every mask scheme to its own `Scheme` impl and no table scheme to
    /// masks.
    #[test]
    fn every_kind_reaches_its_own_rules() {
        for k in SchemeKind::ALL {
            let masks = with_masks(k, Kind);
            if k.is_opensubdiv() {
                assert_eq!(masks, Some(k), "{k:?}");
            } else {
                assert_eq!(masks, None, "{k:?}");
            }
        }
    }
}
