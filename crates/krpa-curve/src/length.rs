//! Arc length, its inverse, and arc-length tables for uniform-length resampling.
//!
//! The arc length of `C` over `[t0, t1]` is `L = integral_{t0}^{t1} |C'(t)| dt`. It is
//! computed by adaptive 7-point Gauss-Legendre quadrature (exact for polynomials of degree
//! 13 on each panel; Abramowitz and Stegun, *Handbook of Mathematical Functions*, 25.4.29
//! and table 25.4): the interval is cut into 8 panels, and a panel whose estimate differs
//! from the sum of the estimates over its two halves by more than its share of `accuracy`
//! is bisected recursively. `accuracy` is an absolute error in length, in the units of the
//! points, but never finer than `16 eps` of the length estimated from the 8 panels (finer
//! is below the rounding of the speed itself: with control points of size 1e200 the speed
//! carries noise of about 1e184). The share halves with each bisection, and a panel is also accepted when the
//! difference is at the level of rounding (`16 eps` of its length), after 40 bisections, or
//! once one integral has made 2^16 bisections in all, so the work is bounded whatever the
//! curve. Speeds with kinks or cusps (piecewise curves evaluated across their joints,
//! singular points) converge more slowly but still converge. A speed that is NaN or
//! infinite somewhere (control points near the overflow threshold, whose derivative
//! overflows) is reported as [`CurveError::SpeedNotFinite`] instead of summed.

use crate::{CurveError, ParametricCurve};
use krpa_core::prelude::*;

type Scalar<C> = <<C as ParametricCurve>::Point as Linear>::Scalar;

/// Nodes of the 7-point Gauss-Legendre rule on `[-1, 1]` (the non-negative half; the rule
/// is symmetric).
const GL7_NODES: [f64; 4] = [
    0.0,
    0.405_845_151_377_397_2,
    0.741_531_185_599_394_4,
    0.949_107_912_342_758_5,
];
/// Weights of the 7-point Gauss-Legendre rule, matching [`GL7_NODES`].
const GL7_WEIGHTS: [f64; 4] = [
    0.417_959_183_673_469_4,
    0.381_830_050_505_118_9,
    0.279_705_391_489_276_7,
    0.129_484_966_168_869_7,
];

/// The maximal bisection depth of the adaptive quadrature.
const MAX_DEPTH: u32 = 40;
/// Initial number of panels.
const INITIAL_PANELS: usize = 8;
/// The most bisections one integral makes; past it, panels are accepted as they are.
const MAX_BISECTIONS: usize = 1 << 16;

/// `integral_a^b f` by the 7-point Gauss-Legendre rule.
pub(crate) fn gauss_legendre_7<S: Real>(a: S, b: S, f: &mut impl FnMut(S) -> S) -> S {
    let half = S::from_f64(0.5);
    let mid = (a + b) * half;
    let rad = (b - a) * half;
    let mut sum = S::from_f64(GL7_WEIGHTS[0]) * f(mid);
    for k in 1..4 {
        let x = S::from_f64(GL7_NODES[k]) * rad;
        sum += S::from_f64(GL7_WEIGHTS[k]) * (f(mid - x) + f(mid + x));
    }
    sum * rad
}

/// The integral over `[a, b]` of a panel whose one-panel estimate is `whole`, bisected
/// while the two halves disagree with it; `budget` counts the bisections left.
fn adaptive<S: Real>(
    a: S,
    b: S,
    whole: S,
    accuracy: S,
    depth: u32,
    budget: &mut usize,
    f: &mut impl FnMut(S) -> S,
) -> Result<S, CurveError> {
    let mid = (a + b) * S::from_f64(0.5);
    let left = gauss_legendre_7(a, mid, f);
    let right = gauss_legendre_7(mid, b, f);
    let both = left + right;
    if !both.is_finite() {
        return Err(CurveError::SpeedNotFinite { t: mid.as_f64() });
    }
    let diff = (both - whole).abs();
    let rounding = S::from_f64(16.0) * S::EPSILON_REL * both.abs();
    if diff <= accuracy
        || diff <= rounding
        || depth >= MAX_DEPTH
        || *budget == 0
        || !(mid > a && mid < b)
    {
        return Ok(both);
    }
    *budget -= 1;
    let half = accuracy * S::from_f64(0.5);
    let l = adaptive(a, mid, left, half, depth + 1, budget, f)?;
    let r = adaptive(mid, b, right, half, depth + 1, budget, f)?;
    Ok(l + r)
}

/// `integral_a^b f` by adaptive Gauss-Legendre quadrature to the absolute `accuracy`, or
/// [`CurveError::SpeedNotFinite`] when `f` is NaN or infinite at a node (or the sum
/// overflows).
pub(crate) fn integrate<S: Real>(
    a: S,
    b: S,
    accuracy: S,
    f: &mut impl FnMut(S) -> S,
) -> Result<S, CurveError> {
    if a == b {
        return Ok(S::zero());
    }
    let mut budget = MAX_BISECTIONS;
    let n = S::from_usize(INITIAL_PANELS);
    let mut panels = [(S::zero(), S::zero(), S::zero()); INITIAL_PANELS];
    let mut estimate = S::zero();
    let mut lo = a;
    for (i, panel) in panels.iter_mut().enumerate() {
        let hi = if i + 1 == INITIAL_PANELS {
            b
        } else {
            a + (b - a) * (S::from_usize(i + 1) / n)
        };
        let whole = gauss_legendre_7(lo, hi, f);
        if !whole.is_finite() {
            let mid = (lo + hi) * S::from_f64(0.5);
            return Err(CurveError::SpeedNotFinite { t: mid.as_f64() });
        }
        estimate += whole.abs();
        *panel = (lo, hi, whole);
        lo = hi;
    }
    // No finer than the rounding of the length itself.
    let accuracy = accuracy.max(S::from_f64(16.0) * S::EPSILON_REL * estimate);
    let share = accuracy / n;
    let mut total = S::zero();
    for (lo, hi, whole) in panels {
        total += adaptive(lo, hi, whole, share, 0, &mut budget, f)?;
    }
    if total.is_finite() {
        Ok(total)
    } else {
        Err(CurveError::SpeedNotFinite { t: b.as_f64() })
    }
}

fn check_accuracy<S: Real>(accuracy: S) -> Result<(), CurveError> {
    if accuracy > S::zero() && accuracy.is_finite() {
        Ok(())
    } else {
        Err(CurveError::InvalidArgument(format!(
            "accuracy must be finite and positive, got {accuracy}"
        )))
    }
}

fn check_in_domain<C: ParametricCurve>(
    curve: &C,
    what: &'static str,
    t: Scalar<C>,
) -> Result<(), CurveError> {
    let d = curve.domain();
    if !t.is_finite() {
        return Err(CurveError::NotFinite { what, index: 0 });
    }
    if !d.contains(t) {
        return Err(CurveError::ParameterOutOfRange {
            what,
            value: t.as_f64(),
            lo: d.lo().as_f64(),
            hi: d.hi().as_f64(),
        });
    }
    Ok(())
}

fn speed<C>(curve: &C) -> impl FnMut(Scalar<C>) -> Scalar<C> + '_
where
    C: ParametricCurve,
    C::Point: Euclidean,
{
    let mut buf = [C::Point::zero(); 2];
    move |t| {
        curve.derivatives_into(t, &mut buf);
        robust_norm(buf[1])
    }
}

/// `|v|`, rescaled when the sum of squares overflows although the components are finite
/// (derivatives of size 1e200 have a finite length, but their squares overflow).
fn robust_norm<P: Euclidean>(v: P) -> P::Scalar {
    let n = v.norm();
    if n.is_finite() {
        return n;
    }
    // sqrt(MIN_POSITIVE) * eps: 3e-170 for f64, 1e-26 for f32; the scaled components'
    // squares then fit, and the length is scaled back (infinite only if it really is).
    let s = P::Scalar::min_positive_value().sqrt() * P::Scalar::EPSILON_REL;
    v.scale(s).norm() / s
}

/// The arc length `integral_{t0}^{t1} |C'(t)| dt` of `curve` over `[t0, t1]`, to the
/// absolute `accuracy` (see the module docs for the adaptive Gauss-Legendre scheme).
/// `t0 == t1` gives zero.
///
/// Errors: [`CurveError::InvalidArgument`] when `accuracy` is not finite and positive,
/// [`CurveError::NotFinite`] for a NaN or infinite parameter,
/// [`CurveError::ParameterOutOfRange`] when `t0` is outside the domain or `t1` is outside
/// `[t0, domain.hi]`, and [`CurveError::SpeedNotFinite`] when the speed is NaN or infinite
/// somewhere (for example control points of size 1e308, whose differences overflow).
///
/// Reference: Abramowitz and Stegun, 25.4.29; Farin, *Curves and Surfaces for CAGD*,
/// 5th ed., section 11.1 (arc length).
///
/// ```
/// use krpa_curve::{BezierCurve, curve_arc_length};
/// // A straight segment of length 5; a bent curve with the same ends is longer.
/// let line = BezierCurve::new(vec![[0.0_f64, 0.0], [3.0, 4.0]]).unwrap();
/// assert!((curve_arc_length(&line, 0.0, 1.0, 1e-12).unwrap() - 5.0).abs() < 1e-12);
/// let c = BezierCurve::new(vec![[0.0_f64, 0.0], [0.0, 4.0], [3.0, 4.0]]).unwrap();
/// assert!(curve_arc_length(&c, 0.0, 1.0, 1e-9).unwrap() > 5.0);
/// ```
pub fn curve_arc_length<C>(
    curve: &C,
    t0: Scalar<C>,
    t1: Scalar<C>,
    accuracy: Scalar<C>,
) -> Result<Scalar<C>, CurveError>
where
    C: ParametricCurve,
    C::Point: Euclidean,
{
    check_accuracy(accuracy)?;
    check_in_domain(curve, "t0", t0)?;
    if !t1.is_finite() {
        return Err(CurveError::NotFinite {
            what: "t1",
            index: 0,
        });
    }
    let hi = curve.domain().hi();
    if t1 < t0 || t1 > hi {
        return Err(CurveError::ParameterOutOfRange {
            what: "t1",
            value: t1.as_f64(),
            lo: t0.as_f64(),
            hi: hi.as_f64(),
        });
    }
    integrate(t0, t1, accuracy, &mut speed(curve))
}

/// The total arc length of `curve` over its whole domain, to the absolute `accuracy`.
///
/// Errors: [`CurveError::InvalidArgument`] when `accuracy` is not finite and positive;
/// [`CurveError::SpeedNotFinite`] as [`curve_arc_length`].
///
/// ```
/// use krpa_curve::{BezierCurve, total_arc_length};
/// let line = BezierCurve::new(vec![[0.0_f64, 0.0, 0.0], [1.0, 2.0, 2.0]]).unwrap();
/// assert!((total_arc_length(&line, 1e-12).unwrap() - 3.0).abs() < 1e-12);
/// ```
pub fn total_arc_length<C>(curve: &C, accuracy: Scalar<C>) -> Result<Scalar<C>, CurveError>
where
    C: ParametricCurve,
    C::Point: Euclidean,
{
    let d = curve.domain();
    curve_arc_length(curve, d.lo(), d.hi(), accuracy)
}

/// Solves `base_len + length(base_t, t) = target` for `t` in `[lo, hi]` by Newton's method
/// with a bisection safeguard; `f(lo) <= 0 <= f(hi)` is assumed.
fn solve_length<C>(
    curve: &C,
    mut lo: Scalar<C>,
    mut hi: Scalar<C>,
    base_t: Scalar<C>,
    base_len: Scalar<C>,
    target: Scalar<C>,
    accuracy: Scalar<C>,
) -> Result<Scalar<C>, CurveError>
where
    C: ParametricCurve,
    C::Point: Euclidean,
{
    let half = Scalar::<C>::from_f64(0.5);
    let quad_acc = accuracy * Scalar::<C>::from_f64(0.25);
    let mut sp = speed(curve);
    // Initial guess: a Newton step from the base, or the middle of the bracket.
    let v0 = sp(base_t);
    let guess = base_t + (target - base_len) / v0;
    let mut t = if v0 > Scalar::<C>::zero() && guess > lo && guess < hi {
        guess
    } else {
        (lo + hi) * half
    };
    let mut known_t = base_t;
    let mut known_len = base_len;
    for _ in 0..100 {
        let len = if t >= known_t {
            known_len + integrate(known_t, t, quad_acc, &mut sp)?
        } else {
            known_len - integrate(t, known_t, quad_acc, &mut sp)?
        };
        let f = len - target;
        if f.abs() <= accuracy * half {
            return Ok(t);
        }
        if f < Scalar::<C>::zero() {
            lo = t;
        } else {
            hi = t;
        }
        known_t = t;
        known_len = len;
        let v = sp(t);
        let newton = t - f / v;
        let next = if v > Scalar::<C>::zero() && newton > lo && newton < hi {
            newton
        } else {
            (lo + hi) * half
        };
        if !(next > lo && next < hi) || hi - lo <= Scalar::<C>::EPSILON_REL * (hi.abs() + lo.abs())
        {
            return Ok(t);
        }
        t = next;
    }
    Ok(t)
}

/// The parameter `t` at which the arc length from the start of the domain equals `s`:
/// `length(domain.lo, t) = s`, found by Newton's method on the length (whose derivative is
/// the speed `|C'(t)|`) with a bisection safeguard, until the length at the returned `t`
/// is within `accuracy` of `s`. Where the curve stands still (an interval of zero speed),
/// any parameter of that interval may be returned.
///
/// `s = 0` returns `domain.lo`, and `s` equal to the total length returns `domain.hi` (also
/// for a zero-length curve, where only `s = 0` is allowed and `domain.lo` is returned).
///
/// Errors: [`CurveError::InvalidArgument`] when `accuracy` is not finite and positive,
/// [`CurveError::NotFinite`] when `s` is NaN or infinite, and
/// [`CurveError::ParameterOutOfRange`] when `s` is outside `[0, L]` by more than `accuracy`
/// (lengths inside that slack are clamped), [`CurveError::SpeedNotFinite`] as
/// [`curve_arc_length`].
///
/// Reference: Farin, *Curves and Surfaces for CAGD*, 5th ed., section 11.1; Wang, Sederberg
/// and Saito, "Arc-length parametrization" (Newton on the length function).
///
/// ```
/// use krpa_curve::{BezierCurve, parameter_at_arc_length};
/// let line = BezierCurve::new(vec![[0.0_f64, 0.0], [3.0, 4.0]]).unwrap();
/// let t = parameter_at_arc_length(&line, 2.5, 1e-12).unwrap();
/// assert!((t - 0.5).abs() < 1e-12);
/// assert!(parameter_at_arc_length(&line, 6.0, 1e-12).is_err());
/// ```
pub fn parameter_at_arc_length<C>(
    curve: &C,
    s: Scalar<C>,
    accuracy: Scalar<C>,
) -> Result<Scalar<C>, CurveError>
where
    C: ParametricCurve,
    C::Point: Euclidean,
{
    check_accuracy(accuracy)?;
    if !s.is_finite() {
        return Err(CurveError::NotFinite {
            what: "arc length",
            index: 0,
        });
    }
    let d = curve.domain();
    let total = integrate(
        d.lo(),
        d.hi(),
        accuracy * Scalar::<C>::from_f64(0.25),
        &mut speed(curve),
    )?;
    if s < -accuracy || s > total + accuracy {
        return Err(CurveError::ParameterOutOfRange {
            what: "arc length",
            value: s.as_f64(),
            lo: 0.0,
            hi: total.as_f64(),
        });
    }
    if s <= Scalar::<C>::zero() {
        return Ok(d.lo());
    }
    if s >= total {
        return Ok(d.hi());
    }
    solve_length(
        curve,
        d.lo(),
        d.hi(),
        d.lo(),
        Scalar::<C>::zero(),
        s,
        accuracy,
    )
}

/// A table of cumulative arc lengths `s_i = length(t_0, t_i)` at `n + 1` equally spaced
/// parameters `t_0 = domain.lo < ... < t_n = domain.hi`, for fast inverse arc length and
/// uniform-length resampling. Each entry is accurate to the table's `accuracy`.
///
/// ```
/// use krpa_curve::{ArcLengthTable, BezierCurve};
/// let c = BezierCurve::new(vec![[0.0_f64, 0.0], [1.0, 2.0], [3.0, 0.0]]).unwrap();
/// let table = ArcLengthTable::new(&c, 16, 1e-10).unwrap();
/// let ts = table.uniform_parameters(&c, 5).unwrap();
/// assert_eq!(ts.len(), 5);
/// assert_eq!((ts[0], ts[4]), (0.0, 1.0));
/// let l = table.total_length();
/// let s2 = krpa_curve::curve_arc_length(&c, 0.0, ts[2], 1e-12).unwrap();
/// assert!((s2 - l / 2.0).abs() < 1e-9);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ArcLengthTable<S: Real> {
    params: Vec<S>,
    lengths: Vec<S>,
    accuracy: S,
}

impl<S: Real> ArcLengthTable<S> {
    /// Builds the table with `intervals` equal parameter intervals, each length to
    /// `accuracy / intervals` so that the total is within `accuracy`.
    ///
    /// Errors: [`CurveError::InvalidArgument`] when `intervals == 0`, when `intervals + 1`
    /// entries cannot be allocated, or `accuracy` is not finite and positive;
    /// [`CurveError::SpeedNotFinite`] as [`curve_arc_length`].
    pub fn new<C>(curve: &C, intervals: usize, accuracy: S) -> Result<Self, CurveError>
    where
        C: ParametricCurve,
        C::Point: Euclidean<Scalar = S>,
    {
        check_accuracy(accuracy)?;
        if intervals == 0 {
            return Err(CurveError::InvalidArgument(
                "an arc-length table needs at least one interval, got 0".into(),
            ));
        }
        let d = curve.domain();
        let n = S::from_usize(intervals);
        let share = accuracy / n;
        let mut sp = speed(curve);
        let too_many = || {
            CurveError::InvalidArgument(format!(
                "an arc-length table of {intervals} intervals cannot be allocated"
            ))
        };
        let entries = intervals.checked_add(1).ok_or_else(too_many)?;
        let (mut params, mut lengths) = (Vec::new(), Vec::new());
        params.try_reserve_exact(entries).map_err(|_| too_many())?;
        lengths.try_reserve_exact(entries).map_err(|_| too_many())?;
        params.push(d.lo());
        lengths.push(S::zero());
        let mut acc = S::zero();
        for i in 1..=intervals {
            let t = if i == intervals {
                d.hi()
            } else {
                d.denormalize(S::from_usize(i) / n)
            };
            let prev = params[i - 1];
            acc += integrate(prev, t, share, &mut sp)?;
            params.push(t);
            lengths.push(acc);
        }
        Ok(Self {
            params,
            lengths,
            accuracy,
        })
    }

    /// The sample parameters `t_0, ..., t_n`.
    pub fn parameters(&self) -> &[S] {
        &self.params
    }

    /// The cumulative lengths `s_0 = 0, ..., s_n = L`.
    pub fn lengths(&self) -> &[S] {
        &self.lengths
    }

    /// The total length `L = s_n`.
    pub fn total_length(&self) -> S {
        self.lengths.last().copied().unwrap_or(S::zero())
    }

    /// The parameter at arc length `s` from the start (see [`parameter_at_arc_length`]):
    /// the table brackets `s`, then Newton with bisection refines within that interval
    /// to the table's accuracy. `curve` must be the curve the table was built for.
    ///
    /// Errors: [`CurveError::NotFinite`] for a NaN or infinite `s`,
    /// [`CurveError::ParameterOutOfRange`] when `s` is outside `[0, L]` by more than the
    /// accuracy (lengths inside that slack are clamped).
    pub fn parameter_at<C>(&self, curve: &C, s: S) -> Result<S, CurveError>
    where
        C: ParametricCurve,
        C::Point: Euclidean<Scalar = S>,
    {
        if !s.is_finite() {
            return Err(CurveError::NotFinite {
                what: "arc length",
                index: 0,
            });
        }
        let total = self.total_length();
        if s < -self.accuracy || s > total + self.accuracy {
            return Err(CurveError::ParameterOutOfRange {
                what: "arc length",
                value: s.as_f64(),
                lo: 0.0,
                hi: total.as_f64(),
            });
        }
        let last = self.params.len() - 1;
        if s <= S::zero() {
            return Ok(self.params[0]);
        }
        if s >= total {
            return Ok(self.params[last]);
        }
        // The last i with lengths[i] <= s.
        let i = self.lengths.partition_point(|&l| l <= s).saturating_sub(1);
        let i = i.min(last - 1);
        if self.lengths[i] == s {
            return Ok(self.params[i]);
        }
        solve_length(
            curve,
            self.params[i],
            self.params[i + 1],
            self.params[i],
            self.lengths[i],
            s,
            self.accuracy,
        )
    }

    /// `count` parameters at equal arc-length spacing `L / (count - 1)` from the start to the
    /// end, for uniform-length resampling (`count == 1` gives the start only). Each is
    /// accurate to the table's accuracy in length.
    ///
    /// Errors: [`CurveError::InvalidArgument`] when `count == 0` or `count` samples cannot
    /// be allocated; [`CurveError::SpeedNotFinite`] as [`curve_arc_length`].
    pub fn uniform_parameters<C>(&self, curve: &C, count: usize) -> Result<Vec<S>, CurveError>
    where
        C: ParametricCurve,
        C::Point: Euclidean<Scalar = S>,
    {
        if count == 0 {
            return Err(CurveError::InvalidArgument(
                "uniform resampling needs at least one sample, got 0".into(),
            ));
        }
        if count == 1 {
            return Ok(vec![self.params[0]]);
        }
        let total = self.total_length();
        let step = S::from_usize(count - 1);
        let mut out = Vec::new();
        out.try_reserve_exact(count).map_err(|_| {
            CurveError::InvalidArgument(format!("{count} samples cannot be allocated"))
        })?;
        for k in 0..count - 1 {
            out.push(self.parameter_at(curve, total * S::from_usize(k) / step)?);
        }
        out.push(self.params[self.params.len() - 1]);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 7-point Gauss-Legendre rule is exact for polynomials of degree <= 13
    /// (Abramowitz and Stegun, 25.4.29): integral_{-1}^{1} x^k = 2/(k+1) for even k.
    #[test]
    fn gauss_legendre_7_exact_to_degree_13() {
        for k in 0..=13_i32 {
            let got = gauss_legendre_7(-1.0_f64, 1.0, &mut |x| x.powi(k));
            let want = if k % 2 == 0 {
                2.0 / f64::from(k + 1)
            } else {
                0.0
            };
            assert!((got - want).abs() < 1e-15, "x^{k}: {got} vs {want}");
        }
        // Degree 14 is not integrated exactly: the rule has exactly 7 points.
        let got = gauss_legendre_7(-1.0_f64, 1.0, &mut |x| x.powi(14));
        assert!((got - 2.0 / 15.0).abs() > 1e-6);
    }

    #[test]
    fn adaptive_integral_of_sqrt_meets_accuracy() {
        // integral_0^1 sqrt(x) = 2/3, with an endpoint singularity in the derivative.
        let got = integrate(0.0_f64, 1.0, 1e-10, &mut |x: f64| x.sqrt()).unwrap();
        assert!((got - 2.0 / 3.0).abs() < 1e-10);
    }
}
