//! Implementations of the point traits for scalars, arrays and the vector crates.

use crate::{Coordinates, Cross, Euclidean, Linear, Real};
#[allow(unused_imports)]
use num_traits::Float;

macro_rules! scalar_impl {
    ($t:ty) => {
        impl Linear for $t {
            type Scalar = $t;
            #[inline]
            fn zero() -> Self {
                0.0
            }
            #[inline]
            fn add(self, o: Self) -> Self {
                self + o
            }
            #[inline]
            fn sub(self, o: Self) -> Self {
                self - o
            }
            #[inline]
            fn scale(self, s: Self) -> Self {
                self * s
            }
        }
        impl Euclidean for $t {
            #[inline]
            fn dot(self, o: Self) -> Self {
                self * o
            }
            #[inline]
            fn norm(self) -> Self {
                self.abs()
            }
        }
        impl Coordinates for $t {
            const DIM: usize = 1;
            #[inline]
            fn coord(&self, i: usize) -> Self {
                if i == 0 { *self } else { 0.0 }
            }
            #[inline]
            fn from_fn(mut f: impl FnMut(usize) -> Self) -> Self {
                f(0)
            }
        }
    };
}
scalar_impl!(f32);
scalar_impl!(f64);

impl<S: Real, const N: usize> Linear for [S; N] {
    type Scalar = S;
    #[inline]
    fn zero() -> Self {
        [S::zero(); N]
    }
    // In-place loops over a copy rather than `core::array::from_fn`, whose loop the
    // optimiser does not always unroll for small `N` (the subdivision inner loops are
    // dominated by `add_scaled` on `[f64; 3]`); the operations and their order are the same.
    #[inline]
    fn add(mut self, o: Self) -> Self {
        for (a, &b) in self.iter_mut().zip(o.iter()) {
            *a += b;
        }
        self
    }
    #[inline]
    fn sub(mut self, o: Self) -> Self {
        for (a, &b) in self.iter_mut().zip(o.iter()) {
            *a -= b;
        }
        self
    }
    #[inline]
    fn scale(mut self, s: S) -> Self {
        for a in self.iter_mut() {
            *a *= s;
        }
        self
    }
    #[inline]
    fn add_scaled(mut self, o: Self, s: S) -> Self {
        for (a, &b) in self.iter_mut().zip(o.iter()) {
            *a += b * s;
        }
        self
    }
}

impl<S: Real, const N: usize> Euclidean for [S; N] {
    #[inline]
    fn dot(self, o: Self) -> S {
        let mut acc = S::zero();
        for i in 0..N {
            acc += self[i] * o[i];
        }
        acc
    }
}

impl<S: Real, const N: usize> Coordinates for [S; N] {
    const DIM: usize = N;
    #[inline]
    fn coord(&self, i: usize) -> S {
        self.get(i).copied().unwrap_or(S::zero())
    }
    #[inline]
    fn from_fn(f: impl FnMut(usize) -> S) -> Self {
        core::array::from_fn(f)
    }
}

impl<S: Real> Cross for [S; 3] {
    #[inline]
    fn cross(self, o: Self) -> Self {
        [
            self[1] * o[2] - self[2] * o[1],
            self[2] * o[0] - self[0] * o[2],
            self[0] * o[1] - self[1] * o[0],
        ]
    }
}

#[cfg(feature = "glam")]
mod glam_impls {
    use super::*;
    use glam::{DVec2, DVec3, DVec4, Vec2, Vec3, Vec3A, Vec4};

    macro_rules! glam_impl {
        ($t:ty, $s:ty, $n:expr) => {
            impl Linear for $t {
                type Scalar = $s;
                #[inline]
                fn zero() -> Self {
                    <$t>::ZERO
                }
                #[inline]
                fn add(self, o: Self) -> Self {
                    self + o
                }
                #[inline]
                fn sub(self, o: Self) -> Self {
                    self - o
                }
                #[inline]
                fn scale(self, s: $s) -> Self {
                    self * s
                }
                #[inline]
                fn add_scaled(self, o: Self, s: $s) -> Self {
                    self + o * s
                }
            }
            impl Euclidean for $t {
                #[inline]
                fn dot(self, o: Self) -> $s {
                    <$t>::dot(self, o)
                }
            }
            impl Coordinates for $t {
                const DIM: usize = $n;
                #[inline]
                fn coord(&self, i: usize) -> $s {
                    if i < $n { self[i] } else { 0.0 }
                }
                #[inline]
                fn from_fn(f: impl FnMut(usize) -> $s) -> Self {
                    let a: [$s; $n] = core::array::from_fn(f);
                    <$t>::from_array(a)
                }
            }
        };
    }
    glam_impl!(Vec2, f32, 2);
    glam_impl!(Vec3, f32, 3);
    glam_impl!(Vec3A, f32, 3);
    glam_impl!(Vec4, f32, 4);
    glam_impl!(DVec2, f64, 2);
    glam_impl!(DVec3, f64, 3);
    glam_impl!(DVec4, f64, 4);

    impl Cross for Vec3 {
        #[inline]
        fn cross(self, o: Self) -> Self {
            Vec3::cross(self, o)
        }
    }
    impl Cross for Vec3A {
        #[inline]
        fn cross(self, o: Self) -> Self {
            Vec3A::cross(self, o)
        }
    }
    impl Cross for DVec3 {
        #[inline]
        fn cross(self, o: Self) -> Self {
            DVec3::cross(self, o)
        }
    }
}

#[cfg(feature = "nalgebra")]
mod nalgebra_impls {
    use super::*;
    use nalgebra::SVector;

    impl<S: Real + nalgebra::Scalar, const D: usize> Linear for SVector<S, D> {
        type Scalar = S;
        #[inline]
        fn zero() -> Self {
            SVector::from_fn(|_, _| S::zero())
        }
        #[inline]
        fn add(self, o: Self) -> Self {
            SVector::from_fn(|i, _| self[i] + o[i])
        }
        #[inline]
        fn sub(self, o: Self) -> Self {
            SVector::from_fn(|i, _| self[i] - o[i])
        }
        #[inline]
        fn scale(self, s: S) -> Self {
            SVector::from_fn(|i, _| self[i] * s)
        }
    }
    impl<S: Real + nalgebra::Scalar, const D: usize> Euclidean for SVector<S, D> {
        #[inline]
        fn dot(self, o: Self) -> S {
            let mut acc = S::zero();
            for i in 0..D {
                acc += self[i] * o[i];
            }
            acc
        }
    }
    impl<S: Real + nalgebra::Scalar, const D: usize> Coordinates for SVector<S, D> {
        const DIM: usize = D;
        #[inline]
        fn coord(&self, i: usize) -> S {
            if i < D { self[i] } else { S::zero() }
        }
        #[inline]
        fn from_fn(mut f: impl FnMut(usize) -> S) -> Self {
            SVector::from_fn(|i, _| f(i))
        }
    }
    // Points: the affine combinations act on the coordinates, as for vectors (krpa forms
    // only combinations whose weights sum to one, or differences, so the result is again a
    // point or a vector as the caller intends).
    impl<S: Real + nalgebra::Scalar, const D: usize> Linear for nalgebra::Point<S, D> {
        type Scalar = S;
        #[inline]
        fn zero() -> Self {
            nalgebra::Point::from(<SVector<S, D> as Linear>::zero())
        }
        #[inline]
        fn add(self, o: Self) -> Self {
            nalgebra::Point::from(Linear::add(self.coords, o.coords))
        }
        #[inline]
        fn sub(self, o: Self) -> Self {
            nalgebra::Point::from(Linear::sub(self.coords, o.coords))
        }
        #[inline]
        fn scale(self, s: S) -> Self {
            nalgebra::Point::from(Linear::scale(self.coords, s))
        }
    }
    impl<S: Real + nalgebra::Scalar, const D: usize> Euclidean for nalgebra::Point<S, D> {
        #[inline]
        fn dot(self, o: Self) -> S {
            Euclidean::dot(self.coords, o.coords)
        }
    }
    impl<S: Real + nalgebra::Scalar, const D: usize> Coordinates for nalgebra::Point<S, D> {
        const DIM: usize = D;
        #[inline]
        fn coord(&self, i: usize) -> S {
            Coordinates::coord(&self.coords, i)
        }
        #[inline]
        fn from_fn(f: impl FnMut(usize) -> S) -> Self {
            nalgebra::Point::from(<SVector<S, D> as Coordinates>::from_fn(f))
        }
    }
    impl<S: Real + nalgebra::Scalar> Cross for nalgebra::Point<S, 3> {
        #[inline]
        fn cross(self, o: Self) -> Self {
            nalgebra::Point::from(Cross::cross(self.coords, o.coords))
        }
    }
    impl<S: Real + nalgebra::Scalar> Cross for SVector<S, 3> {
        #[inline]
        fn cross(self, o: Self) -> Self {
            SVector::from([
                self[1] * o[2] - self[2] * o[1],
                self[2] * o[0] - self[0] * o[2],
                self[0] * o[1] - self[1] * o[0],
            ])
        }
    }
}

#[cfg(feature = "mint")]
mod mint_impls {
    use super::*;

    macro_rules! mint_impl {
        ($t:ident, $n:expr, $($f:ident),+) => {
            impl<S: Real> Linear for mint::$t<S> {
                type Scalar = S;
                #[inline]
                fn zero() -> Self {
                    mint::$t { $($f: S::zero()),+ }
                }
                #[inline]
                fn add(self, o: Self) -> Self {
                    mint::$t { $($f: self.$f + o.$f),+ }
                }
                #[inline]
                fn sub(self, o: Self) -> Self {
                    mint::$t { $($f: self.$f - o.$f),+ }
                }
                #[inline]
                fn scale(self, s: S) -> Self {
                    mint::$t { $($f: self.$f * s),+ }
                }
            }
            impl<S: Real> Euclidean for mint::$t<S> {
                #[inline]
                fn dot(self, o: Self) -> S {
                    S::zero() $(+ self.$f * o.$f)+
                }
            }
            impl<S: Real> Coordinates for mint::$t<S> {
                const DIM: usize = $n;
                #[inline]
                fn coord(&self, i: usize) -> S {
                    let a: [S; $n] = (*self).into();
                    a.get(i).copied().unwrap_or(S::zero())
                }
                #[inline]
                fn from_fn(f: impl FnMut(usize) -> S) -> Self {
                    let a: [S; $n] = core::array::from_fn(f);
                    a.into()
                }
            }
        };
    }
    mint_impl!(Vector2, 2, x, y);
    mint_impl!(Vector3, 3, x, y, z);
    mint_impl!(Vector4, 4, x, y, z, w);
    mint_impl!(Point2, 2, x, y);
    mint_impl!(Point3, 3, x, y, z);

    impl<S: Real> Cross for mint::Vector3<S> {
        #[inline]
        fn cross(self, o: Self) -> Self {
            let c = [self.x, self.y, self.z].cross([o.x, o.y, o.z]);
            c.into()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Homogeneous, affine_combination};
    use proptest::prelude::*;

    fn arb3() -> impl Strategy<Value = [f64; 3]> {
        prop::array::uniform3(-1e3..1e3_f64)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        #[test]
        fn lerp_is_exact_at_ends(a in arb3(), b in arb3()) {
            prop_assert_eq!(a.lerp_to(b, 0.0), a);
            prop_assert_eq!(a.lerp_to(b, 1.0), b);
        }

        #[test]
        fn glam_matches_arrays(a in arb3(), b in arb3(), t in -2.0..2.0_f64) {
            let ga = glam::DVec3::from_array(a);
            let gb = glam::DVec3::from_array(b);
            let g = ga.lerp_to(gb, t).to_array();
            let r = a.lerp_to(b, t);
            for i in 0..3 {
                prop_assert!((g[i] - r[i]).abs() <= 1e-12 * (1.0 + r[i].abs()));
            }
            prop_assert!((ga.dot(gb) - Euclidean::dot(a, b)).abs() <= 1e-9 * (1.0 + a.norm() * b.norm()));
            let c = Cross::cross(ga, gb).to_array();
            let d = a.cross(b);
            for i in 0..3 {
                prop_assert!((c[i] - d[i]).abs() <= 1e-9 * (1.0 + a.norm() * b.norm()));
            }
        }

        #[test]
        fn homogeneous_lift_project_round_trip(a in arb3(), w in 0.01..100.0_f64) {
            let h = Homogeneous::lift(a, w);
            let p = h.project();
            for i in 0..3 {
                prop_assert!((p[i] - a[i]).abs() <= 1e-12 * (1.0 + a[i].abs()));
            }
        }

        #[test]
        fn affine_combination_is_translation_invariant(
            a in arb3(), b in arb3(), c in arb3(), s in arb3(), t in 0.0..1.0_f64
        ) {
            let w = [t * 0.5, 1.0 - t, t * 0.5];
            let p = affine_combination(&[a, b, c], &w).unwrap();
            let q = affine_combination(&[a.add(s), b.add(s), c.add(s)], &w).unwrap();
            let r = p.add(s);
            for i in 0..3 {
                prop_assert!((q[i] - r[i]).abs() <= 1e-9 * (1.0 + r[i].abs()));
            }
        }
    }

    #[test]
    fn f32_paths_work() {
        let a = glam::Vec3::new(1.0, 2.0, 3.0);
        assert_eq!(a.scale(2.0), glam::Vec3::new(2.0, 4.0, 6.0));
        assert_eq!(
            <glam::Vec3 as Coordinates>::from_fn(|i| i as f32),
            glam::Vec3::new(0.0, 1.0, 2.0)
        );
        assert_eq!(1.5_f32.coord(0), 1.5);
        assert_eq!(1.5_f32.coord(1), 0.0);
    }

    #[test]
    fn normalized_rejects_zero() {
        assert!([0.0_f64, 0.0].normalized().is_none());
        assert_eq!([0.0_f64, 2.0].normalized(), Some([0.0, 1.0]));
    }

    #[test]
    fn interval_errors() {
        use crate::{Interval, IntervalError};
        assert!(matches!(
            Interval::new(f64::NAN, 1.0),
            Err(IntervalError::NotFinite { .. })
        ));
        assert!(matches!(
            Interval::new(1.0, 0.0),
            Err(IntervalError::Reversed { .. })
        ));
        let i = Interval::new(0.0, 0.0).unwrap();
        assert_eq!(i.normalize(0.0), 0.0);
        assert_eq!(Interval::<f64>::unit().clamp(f64::NAN), 0.0);
    }
}
