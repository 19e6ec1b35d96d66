//! Analytic parametric surfaces with exact partial derivatives of every order: the
//! [`Sphere`], the axis-aligned [`Ellipsoid`] and the [`Torus`] around the third axis.
//!
//! **Conventions.** `u` is the longitude (angle around the third coordinate axis, from the
//! first axis towards the second), `v` the latitude (sphere and ellipsoid, `[-pi/2, pi/2]`,
//! south pole first) or the angle around the tube (torus, `[0, 2 pi]`, starting on the outer
//! equator). With this order `S_u x S_v` points **outward** wherever it is not zero, so the
//! right-hand rule of a tessellation over `(u, v)` agrees with the outward normals.
//!
//! **Poles.** At `v = +-pi/2` the sphere and the ellipsoid have `S_u = 0`, so `S_u x S_v`
//! vanishes; [`Sphere::unit_normal`] and [`Ellipsoid::unit_normal`] are the closed-form
//! outward normals (the normalised gradient of the implicit equation), which are defined
//! there too (`+-` the third axis).
//!
//! **Derivatives.** Every coordinate is a product of `cos` and `sin` of `u` and `v` (plus a
//! constant), so `d^{k+l} / du^k dv^l` follows from `cos^{(k)}(x) = cos(x + k pi / 2)` and
//! `sin^{(k)}(x) = sin(x + k pi / 2)`, applied by cycling signs (no rounding of the phase).
//! Evaluation clamps `(u, v)` into the domain, like every [`ParametricSurface`].

use crate::{ParametricSurface, PatchError};
use krpa_core::prelude::*;
use krpa_core::{Coordinates, Cross, Interval};

/// `(cos^{(k)}(x), sin^{(k)}(x))`.
#[inline]
fn trig_der<S: Real>(k: usize, c: S, s: S) -> (S, S) {
    match k % 4 {
        0 => (c, s),
        1 => (-s, c),
        2 => (-c, -s),
        _ => (s, -c),
    }
}

fn check_positive<S: Real>(what: &'static str, x: S) -> Result<(), PatchError> {
    if x.is_finite() && x > S::zero() {
        Ok(())
    } else {
        Err(PatchError::InvalidArgument(format!(
            "{what} must be finite and positive, got {}",
            x.as_f64()
        )))
    }
}

fn check_center<P: Linear>(p: P) -> Result<(), PatchError> {
    if p.sub(p) == P::zero() {
        Ok(())
    } else {
        Err(PatchError::NotFinite {
            what: "center",
            index: 0,
        })
    }
}

fn point3<P: Coordinates>(x: P::Scalar, y: P::Scalar, z: P::Scalar) -> P {
    P::from_fn(|i| match i {
        0 => x,
        1 => y,
        2 => z,
        _ => P::Scalar::zero(),
    })
}

/// The `(u, v)` domain `[0, 2 pi] x [-pi/2, pi/2]` of the sphere and the ellipsoid.
fn latlong_domain<S: Real>() -> (Interval<S>, Interval<S>) {
    let half = S::FRAC_PI_2();
    (
        Interval::new(S::zero(), S::TAU()).unwrap_or_else(|_| Interval::unit()),
        Interval::new(-half, half).unwrap_or_else(|_| Interval::unit()),
    )
}

/// Shared by the sphere and the ellipsoid: radii `(a, b, c)`.
fn ellipsoid_derivatives<P: Coordinates>(
    center: P,
    radii: [P::Scalar; 3],
    u: P::Scalar,
    v: P::Scalar,
    d: usize,
    out: &mut [P],
) {
    let (du, dv) = latlong_domain::<P::Scalar>();
    let (u, v) = (crate::clamp_nan(&du, u), crate::clamp_nan(&dv, v));
    let (su, cu) = u.sin_cos();
    let (sv, cv) = v.sin_cos();
    let w = d + 1;
    for o in out.iter_mut().take(w * w) {
        *o = P::zero();
    }
    let [a, b, c] = radii;
    for k in 0..=d {
        let (cuk, suk) = trig_der(k, cu, su);
        for l in 0..=d - k {
            let (cvl, svl) = trig_der(l, cv, sv);
            let z = if k == 0 { c * svl } else { P::Scalar::zero() };
            let mut p = point3::<P>(a * cvl * cuk, b * cvl * suk, z);
            if k == 0 && l == 0 {
                p = p.add(center);
            }
            out[k * w + l] = p;
        }
    }
}

/// A sphere of radius `r` around `center`:
/// `S(u, v) = center + r (cos v cos u, cos v sin u, sin v)` on `[0, 2 pi] x [-pi/2, pi/2]`
/// (conventions, poles and derivatives in the [module docs](self)).
///
/// ```
/// use glam::DVec3;
/// use krpa_patch::{ParametricSurface, Sphere};
/// let s = Sphere::new(DVec3::ZERO, 2.0).unwrap();
/// let p = s.point(0.0, 0.0);
/// assert!(p.distance(DVec3::new(2.0, 0.0, 0.0)) < 1e-15);
/// let (_, su, sv) = s.point_and_partials(0.0, 0.0);
/// assert!(su.cross(sv).normalize().distance(DVec3::X) < 1e-15); // outward
/// assert_eq!(s.unit_normal(0.0, std::f64::consts::FRAC_PI_2), DVec3::Z); // north pole
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere<P: Coordinates> {
    center: P,
    radius: P::Scalar,
}

impl<P: Coordinates + Cross> Sphere<P> {
    /// The sphere of `radius` around `center`.
    ///
    /// # Errors
    /// [`PatchError::InvalidArgument`] when `radius` is not finite and positive;
    /// [`PatchError::NotFinite`] for a non-finite center.
    ///
    /// ```
    /// use krpa_patch::Sphere;
    /// assert!(Sphere::new([0.0; 3], 1.0).is_ok());
    /// assert!(Sphere::new([0.0; 3], -1.0).is_err());
    /// assert!(Sphere::new([f64::NAN, 0.0, 0.0], 1.0).is_err());
    /// ```
    pub fn new(center: P, radius: P::Scalar) -> Result<Self, PatchError> {
        check_center(center)?;
        check_positive("sphere radius", radius)?;
        Ok(Self { center, radius })
    }

    /// The center.
    ///
    /// ```
    /// use krpa_patch::Sphere;
    /// assert_eq!(Sphere::new([1.0, 2.0, 3.0], 1.0).unwrap().center(), [1.0, 2.0, 3.0]);
    /// ```
    pub fn center(&self) -> P {
        self.center
    }

    /// The radius.
    ///
    /// ```
    /// use krpa_patch::Sphere;
    /// assert_eq!(Sphere::new([0.0; 3], 3.0).unwrap().radius(), 3.0);
    /// ```
    pub fn radius(&self) -> P::Scalar {
        self.radius
    }

    /// The outward unit normal `(cos v cos u, cos v sin u, sin v)`, defined at the poles too.
    ///
    /// ```
    /// use krpa_patch::Sphere;
    /// let s = Sphere::new([0.0; 3], 5.0).unwrap();
    /// assert_eq!(s.unit_normal(1.0, -std::f64::consts::FRAC_PI_2)[2], -1.0);
    /// ```
    pub fn unit_normal(&self, u: P::Scalar, v: P::Scalar) -> P {
        let (du, dv) = latlong_domain::<P::Scalar>();
        let (su, cu) = crate::clamp_nan(&du, u).sin_cos();
        let v = crate::clamp_nan(&dv, v);
        if v.abs() >= dv.hi() {
            // Exactly +-e3 at the poles (cos(pi/2) rounds to 6e-17, not 0).
            return point3(P::Scalar::zero(), P::Scalar::zero(), v.signum());
        }
        let (sv, cv) = v.sin_cos();
        point3(cv * cu, cv * su, sv)
    }
}

impl<P: Coordinates + Cross> ParametricSurface for Sphere<P> {
    type Point = P;
    fn domain(&self) -> (Interval<P::Scalar>, Interval<P::Scalar>) {
        latlong_domain()
    }
    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, d: usize, out: &mut [P]) {
        let r = self.radius;
        ellipsoid_derivatives(self.center, [r, r, r], u, v, d, out);
    }
}

/// An axis-aligned ellipsoid with semi-axes `(a, b, c)` around `center`:
/// `S(u, v) = center + (a cos v cos u, b cos v sin u, c sin v)` on
/// `[0, 2 pi] x [-pi/2, pi/2]`; it satisfies `(x/a)^2 + (y/b)^2 + (z/c)^2 = 1` (relative to
/// the center). Conventions in the [module docs](self).
///
/// ```
/// use krpa_patch::{Ellipsoid, ParametricSurface};
/// let e = Ellipsoid::new([0.0; 3], [1.0, 2.0, 3.0]).unwrap();
/// let p = e.point(0.7, 0.2);
/// let f: f64 = p[0] * p[0] + p[1] * p[1] / 4.0 + p[2] * p[2] / 9.0;
/// assert!((f - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipsoid<P: Coordinates> {
    center: P,
    radii: [P::Scalar; 3],
}

impl<P: Coordinates + Cross> Ellipsoid<P> {
    /// The ellipsoid with semi-axes `radii = [a, b, c]` along the coordinate axes.
    ///
    /// # Errors
    /// [`PatchError::InvalidArgument`] when a semi-axis is not finite and positive;
    /// [`PatchError::NotFinite`] for a non-finite center.
    ///
    /// ```
    /// use krpa_patch::Ellipsoid;
    /// assert!(Ellipsoid::new([0.0; 3], [1.0, 0.0, 1.0]).is_err());
    /// ```
    pub fn new(center: P, radii: [P::Scalar; 3]) -> Result<Self, PatchError> {
        check_center(center)?;
        for r in radii {
            check_positive("ellipsoid semi-axis", r)?;
        }
        Ok(Self { center, radii })
    }

    /// The center.
    ///
    /// ```
    /// use krpa_patch::Ellipsoid;
    /// assert_eq!(Ellipsoid::new([1.0; 3], [1.0; 3]).unwrap().center(), [1.0; 3]);
    /// ```
    pub fn center(&self) -> P {
        self.center
    }

    /// The semi-axes `[a, b, c]`.
    ///
    /// ```
    /// use krpa_patch::Ellipsoid;
    /// assert_eq!(Ellipsoid::new([0.0; 3], [1.0, 2.0, 3.0]).unwrap().radii(), [1.0, 2.0, 3.0]);
    /// ```
    pub fn radii(&self) -> [P::Scalar; 3] {
        self.radii
    }

    /// The outward unit normal: `(b c cos v cos u, a c cos v sin u, a b sin v)` normalised,
    /// which is the direction of the gradient `(x / a^2, y / b^2, z / c^2)`; at the poles it
    /// is `+-` the third axis.
    ///
    /// ```
    /// use krpa_patch::Ellipsoid;
    /// let e = Ellipsoid::new([0.0; 3], [1.0, 2.0, 3.0]).unwrap();
    /// assert_eq!(e.unit_normal(0.0, std::f64::consts::FRAC_PI_2), [0.0, 0.0, 1.0]);
    /// ```
    pub fn unit_normal(&self, u: P::Scalar, v: P::Scalar) -> P {
        let (du, dv) = latlong_domain::<P::Scalar>();
        let (su, cu) = crate::clamp_nan(&du, u).sin_cos();
        let v = crate::clamp_nan(&dv, v);
        if v.abs() >= dv.hi() {
            return point3(P::Scalar::zero(), P::Scalar::zero(), v.signum());
        }
        let (sv, cv) = v.sin_cos();
        let [a, b, c] = self.radii;
        let n = point3::<P>(b * c * cv * cu, a * c * cv * su, a * b * sv);
        // |n| >= min(ab, bc, ac) > 0 for validated semi-axes.
        n.normalized().unwrap_or(n)
    }
}

impl<P: Coordinates + Cross> ParametricSurface for Ellipsoid<P> {
    type Point = P;
    fn domain(&self) -> (Interval<P::Scalar>, Interval<P::Scalar>) {
        latlong_domain()
    }
    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, d: usize, out: &mut [P]) {
        ellipsoid_derivatives(self.center, self.radii, u, v, d, out);
    }
}

/// A ring torus around the third axis through `center`, with major radius `R` (center to
/// tube center) and minor radius `r` (tube), `R > r > 0`:
/// `S(u, v) = center + ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)` on
/// `[0, 2 pi] x [0, 2 pi]`. It satisfies `(sqrt(x^2 + y^2) - R)^2 + z^2 = r^2` and
/// `S_u x S_v = r (R + r cos v) n` with the outward unit normal
/// `n = (cos v cos u, cos v sin u, sin v)`.
///
/// ```
/// use krpa_patch::{ParametricSurface, Torus};
/// let t = Torus::new([0.0; 3], 3.0, 1.0).unwrap();
/// assert_eq!(t.point(0.0, 0.0), [4.0, 0.0, 0.0]);
/// assert_eq!(t.point(0.0, std::f64::consts::PI)[0], 2.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torus<P: Coordinates> {
    center: P,
    major: P::Scalar,
    minor: P::Scalar,
}

impl<P: Coordinates + Cross> Torus<P> {
    /// The torus with major radius `major` and minor radius `minor`.
    ///
    /// # Errors
    /// [`PatchError::InvalidArgument`] unless both radii are finite and positive and
    /// `major > minor` (horn and spindle tori self-intersect, so their normals cannot all be
    /// outward); [`PatchError::NotFinite`] for a non-finite center.
    ///
    /// ```
    /// use krpa_patch::Torus;
    /// assert!(Torus::new([0.0; 3], 1.0, 1.0).is_err());
    /// assert!(Torus::new([0.0; 3], 2.0, 1.0).is_ok());
    /// ```
    pub fn new(center: P, major: P::Scalar, minor: P::Scalar) -> Result<Self, PatchError> {
        check_center(center)?;
        check_positive("torus major radius", major)?;
        check_positive("torus minor radius", minor)?;
        if major <= minor {
            return Err(PatchError::InvalidArgument(format!(
                "torus major radius {} must exceed the minor radius {}",
                major.as_f64(),
                minor.as_f64()
            )));
        }
        Ok(Self {
            center,
            major,
            minor,
        })
    }

    /// The center.
    ///
    /// ```
    /// use krpa_patch::Torus;
    /// assert_eq!(Torus::new([0.0, 0.0, 1.0], 2.0, 1.0).unwrap().center(), [0.0, 0.0, 1.0]);
    /// ```
    pub fn center(&self) -> P {
        self.center
    }

    /// `(R, r)`: the major and minor radii.
    ///
    /// ```
    /// use krpa_patch::Torus;
    /// assert_eq!(Torus::new([0.0; 3], 2.0, 1.0).unwrap().radii(), (2.0, 1.0));
    /// ```
    pub fn radii(&self) -> (P::Scalar, P::Scalar) {
        (self.major, self.minor)
    }

    /// The outward unit normal `(cos v cos u, cos v sin u, sin v)`.
    ///
    /// ```
    /// use krpa_patch::Torus;
    /// let t = Torus::new([0.0; 3], 2.0, 1.0).unwrap();
    /// assert_eq!(t.unit_normal(0.0, 0.0), [1.0, 0.0, 0.0]);
    /// ```
    pub fn unit_normal(&self, u: P::Scalar, v: P::Scalar) -> P {
        let (du, dv) = self.domain();
        let (su, cu) = crate::clamp_nan(&du, u).sin_cos();
        let (sv, cv) = crate::clamp_nan(&dv, v).sin_cos();
        point3(cv * cu, cv * su, sv)
    }
}

impl<P: Coordinates + Cross> ParametricSurface for Torus<P> {
    type Point = P;
    fn domain(&self) -> (Interval<P::Scalar>, Interval<P::Scalar>) {
        let full =
            Interval::new(P::Scalar::zero(), P::Scalar::TAU()).unwrap_or_else(|_| Interval::unit());
        (full, full)
    }
    fn derivatives_into(&self, u: P::Scalar, v: P::Scalar, d: usize, out: &mut [P]) {
        let (du, dv) = self.domain();
        let (u, v) = (crate::clamp_nan(&du, u), crate::clamp_nan(&dv, v));
        let (su, cu) = u.sin_cos();
        let (sv, cv) = v.sin_cos();
        let w = d + 1;
        for o in out.iter_mut().take(w * w) {
            *o = P::zero();
        }
        let (big, r) = (self.major, self.minor);
        for k in 0..=d {
            let (cuk, suk) = trig_der(k, cu, su);
            for l in 0..=d - k {
                let (cvl, svl) = trig_der(l, cv, sv);
                // rho(v) = R + r cos v and its l-th derivative.
                let rho = if l == 0 { big + r * cv } else { r * cvl };
                let z = if k == 0 { r * svl } else { P::Scalar::zero() };
                let mut p = point3::<P>(rho * cuk, rho * suk, z);
                if k == 0 && l == 0 {
                    p = p.add(self.center);
                }
                out[k * w + l] = p;
            }
        }
    }
}
