//! Knot vectors and the B-spline basis (*The NURBS Book*, chapter 2).

use crate::BasisError;
use krpa_core::Real;

/// Degrees below this use stack scratch space in `basis_funs`; higher degrees allocate.
const STACK_DEGREE: usize = 16;

/// Why a knot vector was rejected. Every variant names the offending knot or count.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum KnotError {
    /// The degree is zero; B-splines here have degree at least 1.
    #[error("degree must be at least 1, got 0")]
    DegreeZero,
    /// A knot is NaN or infinite.
    #[error("knot {index} is not finite ({value})")]
    NotFinite {
        /// Index of the knot.
        index: usize,
        /// Its value, widened to f64.
        value: f64,
    },
    /// A knot is smaller than its predecessor.
    #[error("knot {index} ({value}) is smaller than knot {} ({previous})", index - 1)]
    Decreasing {
        /// Index of the knot that breaks the order.
        index: usize,
        /// Its value.
        value: f64,
        /// The value of the knot before it.
        previous: f64,
    },
    /// Fewer than `2 (p + 1)` knots: no room for `p + 1` control points.
    #[error("{knots} knots are too few for degree {degree}: at least {} are needed", degree.saturating_add(1).saturating_mul(2))]
    TooFewKnots {
        /// Number of knots given.
        knots: usize,
        /// The degree.
        degree: usize,
    },
    /// The knot count does not equal `n + p + 2` for `n + 1` control points.
    #[error("{knots} knots do not fit {points} control points of degree {degree}: expected {}", points.saturating_add(*degree).saturating_add(1))]
    CountMismatch {
        /// Number of knots.
        knots: usize,
        /// Number of control points.
        points: usize,
        /// The degree.
        degree: usize,
    },
    /// An interior knot repeats more than `p` times (the curve would be discontinuous), or an
    /// end knot more than `p + 1` times.
    #[error(
        "knot value {value} (first at index {index}) has multiplicity {multiplicity}, more than the allowed {allowed}"
    )]
    MultiplicityTooHigh {
        /// Index of the first knot with this value.
        index: usize,
        /// The knot value.
        value: f64,
        /// How often it occurs.
        multiplicity: usize,
        /// The maximum allowed there (`p` inside, `p + 1` at the ends).
        allowed: usize,
    },
    /// The domain `[u_p, u_{m-p}]` has zero length.
    #[error("the domain [u_p, u_(m-p)] = [{lo}, {hi}] is empty")]
    EmptyDomain {
        /// `u_p`.
        lo: f64,
        /// `u_{m-p}`.
        hi: f64,
    },
    /// A constructor that builds the knots itself got too few control points: `points`
    /// given, at least `needed` required (`p + 1` for open vectors, `max(2, p)` distinct
    /// points for periodic ones).
    #[error("{points} control points are too few: at least {needed} are needed")]
    TooFewPoints {
        /// Number of control points given.
        points: usize,
        /// The minimum for this degree and constructor.
        needed: usize,
    },
    /// A requested size overflows `usize` or cannot be allocated (for example
    /// `clamped_uniform(usize::MAX, 3)`, whose knot count `n + p + 1` wraps).
    #[error("{what} is too large: {count} {unit} cannot be counted or allocated")]
    TooLarge {
        /// What was being built.
        what: &'static str,
        /// The size asked for (saturated at `usize::MAX` when it overflowed).
        count: usize,
        /// The unit of `count`.
        unit: &'static str,
    },
    /// A knot spacing `u_{i+1} - u_i` is positive but subnormal (below the smallest normal
    /// number of the scalar type): the basis recurrence divides by it, which overflows to
    /// infinity and evaluates to NaN.
    #[error("knots {index} and {} are {gap} apart, a subnormal spacing", index + 1)]
    SubnormalSpacing {
        /// Index of the first knot of the pair.
        index: usize,
        /// The spacing, widened to f64.
        gap: f64,
    },
}

/// Reserves room for exactly `count` values, or reports [`KnotError::TooLarge`].
fn try_with_capacity<S>(what: &'static str, count: usize) -> Result<Vec<S>, KnotError> {
    let mut v = Vec::new();
    v.try_reserve_exact(count)
        .map_err(|_| KnotError::TooLarge {
            what,
            count,
            unit: "knots",
        })?;
    Ok(v)
}

/// A validated, non-decreasing knot vector `U = {u_0, ..., u_m}` for B-splines of degree `p`.
///
/// Conventions (*The NURBS Book*, section 2.2): with `n + 1` control points, `m = n + p + 1`.
/// The domain is `[u_p, u_{m-p}]`. Interior knots have multiplicity at most `p` and the end
/// knots at most `p + 1`, so every curve over this vector is continuous. Parameters outside
/// the domain are clamped into it; at the last knot the last non-empty span is used, so
/// clamped curves interpolate their last control point.
///
/// ```
/// use krpa_basis::KnotVector;
/// // The NURBS Book, Ex. 2.3: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2.
/// let kv = KnotVector::<f64>::new(vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 5.0, 5.0, 5.0], 2).unwrap();
/// assert_eq!(kv.find_span(2.5), 4);
/// let mut n = [0.0_f64; 3];
/// kv.basis_funs(4, 2.5, &mut n);
/// assert!((n[0] - 1.0 / 8.0).abs() < 1e-15);
/// assert!((n[1] - 6.0 / 8.0).abs() < 1e-15);
/// assert!((n[2] - 1.0 / 8.0).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct KnotVector<S: Real> {
    knots: Vec<S>,
    degree: usize,
}

impl<S: Real> KnotVector<S> {
    /// Validates `knots` for degree `degree`: finite, non-decreasing, at least `2 (p + 1)`
    /// knots, multiplicities at most `p` inside and `p + 1` at the ends, non-empty domain.
    ///
    /// # Errors
    /// The first failed check, in this order: [`KnotError::DegreeZero`],
    /// [`KnotError::NotFinite`], [`KnotError::Decreasing`] or
    /// [`KnotError::SubnormalSpacing`] (a positive spacing below the smallest normal
    /// number, on which the basis recurrence would overflow), [`KnotError::TooFewKnots`],
    /// [`KnotError::MultiplicityTooHigh`], [`KnotError::EmptyDomain`].
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::new(vec![0.0_f64, 0.0, 0.5, 1.0, 1.0], 1).unwrap();
    /// assert_eq!(kv.num_points(), 3);
    /// assert!(KnotVector::new(vec![0.0_f64, 1.0, 0.5, 1.0], 1).is_err());
    /// ```
    pub fn new(knots: Vec<S>, degree: usize) -> Result<Self, KnotError> {
        if degree == 0 {
            return Err(KnotError::DegreeZero);
        }
        for (i, k) in knots.iter().enumerate() {
            if !k.is_finite() {
                return Err(KnotError::NotFinite {
                    index: i,
                    value: k.as_f64(),
                });
            }
        }
        for i in 1..knots.len() {
            if knots[i] < knots[i - 1] {
                return Err(KnotError::Decreasing {
                    index: i,
                    value: knots[i].as_f64(),
                    previous: knots[i - 1].as_f64(),
                });
            }
            let gap = knots[i] - knots[i - 1];
            if gap > S::zero() && gap < S::min_positive_value() {
                return Err(KnotError::SubnormalSpacing {
                    index: i - 1,
                    gap: gap.as_f64(),
                });
            }
        }
        // `2 (p + 1)` without wrapping: a degree that large cannot fit any knot vector.
        let needed = degree.checked_add(1).and_then(|d| d.checked_mul(2));
        if needed.is_none_or(|needed| knots.len() < needed) {
            return Err(KnotError::TooFewKnots {
                knots: knots.len(),
                degree,
            });
        }
        let m = knots.len() - 1;
        let mut i = 0;
        while i <= m {
            let mut j = i;
            while j < m && knots[j + 1] == knots[i] {
                j += 1;
            }
            let mult = j - i + 1;
            let at_end = i == 0 || j == m;
            let allowed = if at_end { degree + 1 } else { degree };
            if mult > allowed {
                return Err(KnotError::MultiplicityTooHigh {
                    index: i,
                    value: knots[i].as_f64(),
                    multiplicity: mult,
                    allowed,
                });
            }
            i = j + 1;
        }
        let (lo, hi) = (knots[degree], knots[m - degree]);
        if lo >= hi {
            return Err(KnotError::EmptyDomain {
                lo: lo.as_f64(),
                hi: hi.as_f64(),
            });
        }
        Ok(Self { knots, degree })
    }

    /// The clamped (open uniform) knot vector for `n_points` control points on `[0, 1]`:
    /// `p + 1` zeros, equally spaced interior knots, `p + 1` ones.
    ///
    /// # Errors
    /// [`KnotError::DegreeZero`] for `degree == 0`; [`KnotError::TooFewPoints`] when
    /// `n_points < degree + 1`; [`KnotError::TooLarge`] when the knot count
    /// `n_points + degree + 1` overflows or cannot be allocated;
    /// [`KnotError::MultiplicityTooHigh`] when the scalar type cannot tell the interior knots
    /// apart (more than about `2^24` segments in `f32`).
    ///
    /// ```
    /// use krpa_basis::{KnotError, KnotVector};
    /// let kv = KnotVector::<f64>::clamped_uniform(5, 2).unwrap();
    /// assert_eq!(kv.knots(), &[0.0, 0.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 1.0, 1.0]);
    /// assert!(matches!(KnotVector::<f64>::clamped_uniform(usize::MAX, 3), Err(KnotError::TooLarge { .. })));
    /// ```
    pub fn clamped_uniform(n_points: usize, degree: usize) -> Result<Self, KnotError> {
        let count = check_uniform_args(n_points, degree)?;
        let segments = n_points - degree;
        let mut knots = try_with_capacity("clamped uniform knot vector", count)?;
        knots.extend(std::iter::repeat_n(S::zero(), degree + 1));
        for i in 1..segments {
            knots.push(S::from_usize(i) / S::from_usize(segments));
        }
        knots.extend(std::iter::repeat_n(S::one(), degree + 1));
        Self::new(knots, degree)
    }

    /// The uniform (unclamped) knot vector `u_i = i` for `n_points` control points; its domain
    /// is `[p, n_points]`. The curve does not in general interpolate its end points.
    ///
    /// # Errors
    /// [`KnotError::DegreeZero`] for `degree == 0`; [`KnotError::TooFewPoints`] when
    /// `n_points < degree + 1`; [`KnotError::TooLarge`] when the knot count
    /// `n_points + degree + 1` overflows or cannot be allocated;
    /// [`KnotError::MultiplicityTooHigh`] when the scalar type cannot tell the knots apart
    /// (beyond `2^24` in `f32`).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::<f64>::uniform(4, 3).unwrap();
    /// assert_eq!(kv.knots().len(), 8);
    /// assert_eq!(kv.domain(), (3.0, 4.0));
    /// assert!(KnotVector::<f64>::uniform(usize::MAX - 2, 3).is_err());
    /// ```
    pub fn uniform(n_points: usize, degree: usize) -> Result<Self, KnotError> {
        let count = check_uniform_args(n_points, degree)?;
        let mut knots = try_with_capacity("uniform knot vector", count)?;
        knots.extend((0..count).map(S::from_usize));
        Self::new(knots, degree)
    }

    /// The knot vector of a closed (periodic) B-spline with `n_unique` distinct control
    /// points: uniform knots `u_i = i` for the `n_unique + p` wrapped control points
    /// `P_0, ..., P_{n-1}, P_0, ..., P_{p-1}`. The domain is `[p, n_unique + p]`; the curve
    /// is `C^{p-1}` everywhere, including where it closes (the basis at the end of the
    /// domain is the basis at its start shifted by `n_unique` indices).
    ///
    /// # Errors
    /// [`KnotError::DegreeZero`] for `degree == 0`; [`KnotError::TooFewPoints`] when
    /// `n_unique < max(2, degree)` (fewer would wrap the control polygon more than once);
    /// [`KnotError::TooLarge`] as [`uniform`](Self::uniform) for `n_unique + degree`
    /// points.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::<f64>::periodic(4, 3).unwrap();
    /// assert_eq!(kv.knots().len(), 4 + 3 + 3 + 1);
    /// assert_eq!(kv.domain(), (3.0, 7.0));
    /// ```
    pub fn periodic(n_unique: usize, degree: usize) -> Result<Self, KnotError> {
        if degree == 0 {
            return Err(KnotError::DegreeZero);
        }
        let needed = degree.max(2);
        if n_unique < needed {
            return Err(KnotError::TooFewPoints {
                points: n_unique,
                needed,
            });
        }
        let wrapped = n_unique.checked_add(degree).ok_or(KnotError::TooLarge {
            what: "periodic knot vector",
            count: usize::MAX,
            unit: "control points",
        })?;
        Self::uniform(wrapped, degree)
    }

    /// Checks that this vector carries exactly `n_points` control points (`m = n + p + 1`).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::<f64>::clamped_uniform(5, 3).unwrap();
    /// assert!(kv.check_points(5).is_ok());
    /// assert!(kv.check_points(4).is_err());
    /// ```
    pub fn check_points(&self, n_points: usize) -> Result<(), KnotError> {
        let expected = n_points
            .checked_add(self.degree)
            .and_then(|c| c.checked_add(1));
        if expected != Some(self.knots.len()) {
            return Err(KnotError::CountMismatch {
                knots: self.knots.len(),
                points: n_points,
                degree: self.degree,
            });
        }
        Ok(())
    }

    /// The knots `u_0, ..., u_m`.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::new(vec![0.0_f64, 0.0, 1.0, 1.0], 1).unwrap();
    /// assert_eq!(kv.knots(), &[0.0, 0.0, 1.0, 1.0]);
    /// ```
    #[inline]
    pub fn knots(&self) -> &[S] {
        &self.knots
    }
    /// The degree `p`.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// assert_eq!(KnotVector::<f64>::uniform(6, 3).unwrap().degree(), 3);
    /// ```
    #[inline]
    pub fn degree(&self) -> usize {
        self.degree
    }
    /// The number of control points this vector carries, `m - p`.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// assert_eq!(KnotVector::<f64>::uniform(6, 3).unwrap().num_points(), 6);
    /// ```
    #[inline]
    pub fn num_points(&self) -> usize {
        self.knots.len() - self.degree - 1
    }
    /// The domain `(u_p, u_{m-p})`.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// assert_eq!(KnotVector::<f64>::uniform(6, 3).unwrap().domain(), (3.0, 6.0));
    /// ```
    #[inline]
    pub fn domain(&self) -> (S, S) {
        let m = self.knots.len() - 1;
        (self.knots[self.degree], self.knots[m - self.degree])
    }
    /// `u` clamped into the domain. NaN stays NaN, so that evaluation at a NaN parameter
    /// gives a NaN point instead of a plausible one (the crate-wide convention; the span
    /// search maps NaN to the first span, see [`find_span`](Self::find_span)).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::<f64>::clamped_uniform(4, 3).unwrap();
    /// assert_eq!((kv.clamp(-1.0), kv.clamp(0.5), kv.clamp(2.0)), (0.0, 0.5, 1.0));
    /// assert!(kv.clamp(f64::NAN).is_nan());
    /// ```
    #[inline]
    pub fn clamp(&self, u: S) -> S {
        let (lo, hi) = self.domain();
        if u < lo {
            lo
        } else if u > hi {
            hi
        } else {
            u
        }
    }
    /// Whether the first and last `p + 1` knots are equal (the curve interpolates its end
    /// control points).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// assert!(KnotVector::<f64>::clamped_uniform(4, 3).unwrap().is_clamped());
    /// assert!(!KnotVector::<f64>::uniform(4, 3).unwrap().is_clamped());
    /// ```
    pub fn is_clamped(&self) -> bool {
        let p = self.degree;
        let m = self.knots.len() - 1;
        self.knots[..=p].iter().all(|&k| k == self.knots[0])
            && self.knots[m - p..].iter().all(|&k| k == self.knots[m])
    }

    /// The span index `k` with `u_k <= u < u_{k+1}` and `p <= k <= n` (*The NURBS Book*
    /// A2.1, by binary search). `u` is clamped into the domain first; at the upper end the
    /// last non-empty span is returned. A NaN `u` gives the first span `p` (an index is
    /// needed; the basis functions at NaN are NaN).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::new(vec![0.0_f64, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 5.0, 5.0, 5.0], 2).unwrap();
    /// assert_eq!(kv.find_span(2.5), 4);
    /// assert_eq!(kv.find_span(1.0), 3);
    /// // The last knot belongs to the last non-empty span [4, 5).
    /// assert_eq!(kv.find_span(5.0), 7);
    /// ```
    #[inline]
    pub fn find_span(&self, u: S) -> usize {
        let u = self.clamp(u);
        let p = self.degree;
        let n = self.knots.len() - p - 2;
        let k = &self.knots;
        if u >= k[n + 1] {
            // Last non-empty span.
            let mut s = n;
            while s > p && k[s] >= k[n + 1] {
                s -= 1;
            }
            return s;
        }
        // partition_point over k[p..=n+1]: first index whose knot is > u, minus one.
        let idx = k[p..=n + 1].partition_point(|&x| x <= u);
        (p + idx - 1).clamp(p, n)
    }

    /// How often `u` occurs in the knot vector (exact comparison).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::new(vec![0.0_f64, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 5.0, 5.0, 5.0], 2).unwrap();
    /// assert_eq!((kv.multiplicity(4.0), kv.multiplicity(5.0), kv.multiplicity(0.5)), (2, 3, 0));
    /// ```
    pub fn multiplicity(&self, u: S) -> usize {
        self.knots.iter().filter(|&&k| k == u).count()
    }

    /// The distinct knot values with their multiplicities, in increasing order.
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::new(vec![0.0, 0.0, 0.5, 1.0, 1.0], 1).unwrap();
    /// assert_eq!(kv.distinct(), vec![(0.0, 2), (0.5, 1), (1.0, 2)]);
    /// ```
    pub fn distinct(&self) -> Vec<(S, usize)> {
        let mut out: Vec<(S, usize)> = Vec::new();
        for &k in &self.knots {
            match out.last_mut() {
                Some((v, m)) if *v == k => *m += 1,
                _ => out.push((k, 1)),
            }
        }
        out
    }

    /// The `p + 1` non-zero basis functions `N_{span-p,p}(u), ..., N_{span,p}(u)` into
    /// `out[..p + 1]` (*The NURBS Book* A2.2, the triangular recurrence that never divides
    /// by zero). `span` must come from [`find_span`](Self::find_span) for the same `u`.
    ///
    /// # Panics
    /// If `out` is shorter than `p + 1` or `span` is out of `p..=n` (caller bugs, not data;
    /// [`try_basis_funs`](Self::try_basis_funs) reports them as errors instead).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::<f64>::uniform(4, 1).unwrap();
    /// let mut n = [0.0; 2];
    /// kv.basis_funs(kv.find_span(1.25), 1.25, &mut n);
    /// // Hat functions: N_{0,1}(1.25) = 0.75, N_{1,1}(1.25) = 0.25.
    /// assert_eq!(n, [0.75, 0.25]);
    /// ```
    pub fn basis_funs(&self, span: usize, u: S, out: &mut [S]) {
        if let Err(e) = self.check_span_and_buffer(span, out.len()) {
            panic!("KnotVector::basis_funs: {e}");
        }
        self.basis_funs_unchecked(span, u, out);
    }

    /// [`basis_funs`](Self::basis_funs) with its caller bugs as typed errors.
    ///
    /// # Errors
    /// [`BasisError::SpanOutOfRange`] when `span` is outside `p..=n`;
    /// [`BasisError::BufferTooShort`] when `out` holds fewer than `p + 1` values.
    ///
    /// ```
    /// use krpa_basis::{BasisError, KnotVector};
    /// let kv = KnotVector::<f64>::uniform(4, 1).unwrap();
    /// let mut n = [0.0; 2];
    /// kv.try_basis_funs(1, 1.25, &mut n).unwrap();
    /// assert_eq!(n, [0.75, 0.25]);
    /// assert_eq!(kv.try_basis_funs(9, 1.25, &mut n), Err(BasisError::SpanOutOfRange { span: 9, lo: 1, hi: 3 }));
    /// assert_eq!(kv.try_basis_funs(1, 1.25, &mut n[..1]), Err(BasisError::BufferTooShort { needed: 2, got: 1 }));
    /// ```
    pub fn try_basis_funs(&self, span: usize, u: S, out: &mut [S]) -> Result<(), BasisError> {
        self.check_span_and_buffer(span, out.len())?;
        self.basis_funs_unchecked(span, u, out);
        Ok(())
    }

    /// The argument checks of the basis function evaluators: `p <= span <= n` and room for
    /// `p + 1` values.
    fn check_span_and_buffer(&self, span: usize, len: usize) -> Result<(), BasisError> {
        let (lo, hi) = (self.degree, self.num_points() - 1);
        if span < lo || span > hi {
            return Err(BasisError::SpanOutOfRange { span, lo, hi });
        }
        if len <= self.degree {
            return Err(BasisError::BufferTooShort {
                needed: self.degree + 1,
                got: len,
            });
        }
        Ok(())
    }

    fn basis_funs_unchecked(&self, span: usize, u: S, out: &mut [S]) {
        let p = self.degree;
        if p < STACK_DEGREE {
            let mut left = [S::zero(); STACK_DEGREE];
            let mut right = [S::zero(); STACK_DEGREE];
            self.basis_funs_with(span, u, out, &mut left, &mut right);
        } else {
            let mut left = vec![S::zero(); p + 1];
            let mut right = vec![S::zero(); p + 1];
            self.basis_funs_with(span, u, out, &mut left, &mut right);
        }
    }

    /// A2.2 with caller-provided scratch of length at least `p + 1`.
    fn basis_funs_with(&self, span: usize, u: S, out: &mut [S], left: &mut [S], right: &mut [S]) {
        let u = self.clamp(u);
        basis_funs_in(&self.knots, self.degree, span, u, out, left, right);
    }

    /// The non-zero basis functions and their derivatives up to order `d` (*The NURBS Book*
    /// A2.3). Returns `ders` with `ders[k][j] = N^{(k)}_{span-p+j,p}(u)`; orders above `p`
    /// are zero.
    ///
    /// # Panics
    /// If `span` is out of `p..=n` (a caller bug, not data;
    /// [`try_ders_basis_funs`](Self::try_ders_basis_funs) reports it as an error instead).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::<f64>::new(vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 5.0, 5.0, 5.0], 2).unwrap();
    /// let d = kv.ders_basis_funs(4, 2.5, 2);
    /// // The NURBS Book Ex. 2.4: N'_{2,2}(2.5) = -1/2, N'_{3,2} = 0, N'_{4,2} = 1/2.
    /// assert!((d[1][0] + 0.5).abs() < 1e-15 && d[1][1].abs() < 1e-15 && (d[1][2] - 0.5).abs() < 1e-15);
    /// // Second derivatives: 1, -2, 1.
    /// assert!((d[2][0] - 1.0).abs() < 1e-14 && (d[2][1] + 2.0).abs() < 1e-14);
    /// ```
    pub fn ders_basis_funs(&self, span: usize, u: S, d: usize) -> Vec<Vec<S>> {
        match self.try_ders_basis_funs(span, u, d) {
            Ok(ders) => ders,
            Err(e) => panic!("KnotVector::ders_basis_funs: {e}"),
        }
    }

    /// [`ders_basis_funs`](Self::ders_basis_funs) with a bad span as a typed error. Orders
    /// above `p` are zero rows, and `d` is capped at `p` for the rows that are computed, so
    /// a huge `d` cannot allocate more than `p + 1` rows plus the zero rows asked for.
    ///
    /// # Errors
    /// [`BasisError::SpanOutOfRange`] when `span` is outside `p..=n`;
    /// [`BasisError::TooLarge`] when the `d + 1` rows asked for overflow or cannot be
    /// allocated.
    ///
    /// ```
    /// use krpa_basis::{BasisError, KnotVector};
    /// let kv = KnotVector::<f64>::clamped_uniform(4, 2).unwrap();
    /// assert_eq!(kv.try_ders_basis_funs(2, 0.5, 1).unwrap()[0].len(), 3);
    /// assert!(matches!(kv.try_ders_basis_funs(0, 0.5, 1), Err(BasisError::SpanOutOfRange { .. })));
    /// ```
    pub fn try_ders_basis_funs(
        &self,
        span: usize,
        u: S,
        d: usize,
    ) -> Result<Vec<Vec<S>>, BasisError> {
        self.check_span_and_buffer(span, self.degree + 1)?;
        let too_large = |count| BasisError::TooLarge {
            what: "derivative rows of the basis functions",
            count,
        };
        let rows = d.checked_add(1).ok_or(too_large(usize::MAX))?;
        let mut ders: Vec<Vec<S>> = Vec::new();
        ders.try_reserve_exact(rows).map_err(|_| too_large(rows))?;
        let p = self.degree;
        let u = self.clamp(u);
        let k = &self.knots;
        let mut ndu = vec![vec![S::zero(); p + 1]; p + 1];
        let mut left = vec![S::zero(); p + 1];
        let mut right = vec![S::zero(); p + 1];
        ndu[0][0] = S::one();
        for j in 1..=p {
            left[j] = u - k[span + 1 - j];
            right[j] = k[span + j] - u;
            let mut saved = S::zero();
            for r in 0..j {
                // Lower triangle: knot differences; upper triangle: basis functions.
                ndu[j][r] = right[r + 1] + left[j - r];
                let temp = ndu[r][j - 1] / ndu[j][r];
                ndu[r][j] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            ndu[j][j] = saved;
        }
        ders.resize(rows, vec![S::zero(); p + 1]);
        for j in 0..=p {
            ders[0][j] = ndu[j][p];
        }
        let dd = d.min(p);
        let mut a = [vec![S::zero(); p + 1], vec![S::zero(); p + 1]];
        for r in 0..=p {
            let (mut s1, mut s2) = (0usize, 1usize);
            a[0][0] = S::one();
            for kk in 1..=dd {
                let mut dv = S::zero();
                let rk = r as isize - kk as isize;
                let pk = p - kk;
                if r >= kk {
                    let rk = rk as usize;
                    a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                    dv = a[s2][0] * ndu[rk][pk];
                }
                let j1 = if rk >= -1 { 1 } else { (-rk) as usize };
                // The book's test `r - 1 <= pk`, written without underflow.
                let j2 = if r <= pk + 1 { kk - 1 } else { p - r };
                for j in j1..=j2 {
                    let idx = (rk + j as isize) as usize;
                    a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][idx];
                    dv += a[s2][j] * ndu[idx][pk];
                }
                if r <= pk {
                    a[s2][kk] = -a[s1][kk - 1] / ndu[pk + 1][r];
                    dv += a[s2][kk] * ndu[r][pk];
                }
                ders[kk][r] = dv;
                std::mem::swap(&mut s1, &mut s2);
            }
        }
        let mut fac = S::from_usize(p);
        for kk in 1..=dd {
            for j in 0..=p {
                ders[kk][j] *= fac;
            }
            fac *= S::from_usize(p - kk);
        }
        Ok(ders)
    }

    /// The single basis function `N_{i,p}(u)` (the quantity of *The NURBS Book* A2.4), for
    /// `i` in `0..=n`, read off the non-zero window of [`basis_funs`](Self::basis_funs)
    /// (which needs no allocation for `p < 16`). Returns 0 for `i > n` and off the window. At the domain's upper end the last function is 1 for a
    /// clamped vector (the last-knot convention).
    ///
    /// ```
    /// use krpa_basis::KnotVector;
    /// let kv = KnotVector::<f64>::new(vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 5.0, 5.0, 5.0], 2).unwrap();
    /// assert!((kv.one_basis_fun(3, 2.5) - 0.75).abs() < 1e-15);
    /// assert_eq!(kv.one_basis_fun(7, 5.0), 1.0);
    /// ```
    pub fn one_basis_fun(&self, i: usize, u: S) -> S {
        let p = self.degree;
        let n = self.num_points() - 1;
        if i > n {
            return S::zero();
        }
        let span = self.find_span(u);
        if i + p < span || i > span {
            return S::zero();
        }
        if p < STACK_DEGREE {
            let mut out = [S::zero(); STACK_DEGREE];
            self.basis_funs(span, u, &mut out);
            out[i + p - span]
        } else {
            let mut out = vec![S::zero(); p + 1];
            self.basis_funs(span, u, &mut out);
            out[i + p - span]
        }
    }
}

/// The argument checks of the uniform constructors: a positive degree and at least
/// `degree + 1` control points. Returns the knot count `n_points + degree + 1`, checked.
fn check_uniform_args(n_points: usize, degree: usize) -> Result<usize, KnotError> {
    if degree == 0 {
        return Err(KnotError::DegreeZero);
    }
    let needed = degree.saturating_add(1);
    if n_points < needed {
        return Err(KnotError::TooFewPoints {
            points: n_points,
            needed,
        });
    }
    n_points.checked_add(needed).ok_or(KnotError::TooLarge {
        what: "uniform knot vector",
        count: usize::MAX,
        unit: "knots",
    })
}

/// The `p + 1` non-zero basis functions of degree `p` at `u`, in the span `span` of the
/// knot values `knots`, into `out[..p + 1]` (*The NURBS Book* A2.2, as
/// [`KnotVector::basis_funs`]), with caller-provided scratch `left` and `right` of length at
/// least `p + 1`. For evaluators that keep their own knot slice and stack buffers: `u` is
/// used as given (not clamped) and nothing is allocated.
///
/// # Panics
/// If a buffer is shorter than `p + 1` or `span` is outside `p..knots.len() - p` (caller
/// bugs, not data).
///
/// ```
/// use krpa_basis::basis_funs_in;
/// let k = [0.0_f64, 1.0, 2.0, 3.0, 4.0, 5.0];
/// let (mut n, mut left, mut right) = ([0.0; 2], [0.0; 2], [0.0; 2]);
/// basis_funs_in(&k, 1, 1, 1.25, &mut n, &mut left, &mut right);
/// // Hat functions: N_{0,1}(1.25) = 0.75, N_{1,1}(1.25) = 0.25.
/// assert_eq!(n, [0.75, 0.25]);
/// ```
#[inline(always)]
pub fn basis_funs_in<S: Real>(
    knots: &[S],
    p: usize,
    span: usize,
    u: S,
    out: &mut [S],
    left: &mut [S],
    right: &mut [S],
) {
    let k = knots;
    out[0] = S::one();
    for j in 1..=p {
        left[j] = u - k[span + 1 - j];
        right[j] = k[span + j] - u;
        let mut saved = S::zero();
        for r in 0..j {
            let temp = out[r] / (right[r + 1] + left[j - r]);
            out[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        out[j] = saved;
    }
}
