//! Curvature of the limit surface from its first and second derivatives.

use super::LimitPoint;

type P3 = [f64; 3];

fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Gaussian and mean curvature, principal curvatures and directions at a point of the limit
/// surface (do Carmo, *Differential Geometry of Curves and Surfaces*, 1976, section 3-3):
/// with `E, F, G` the first and `L, M, N` the second fundamental form (`L = P_uu . n`,
/// `n = P_u x P_v / |P_u x P_v|`), `K = (LN - M^2) / (EG - F^2)`,
/// `H = (EN - 2FM + GL) / (2 (EG - F^2))`, `k = H +- sqrt(H^2 - K)`.
///
/// Signs follow the normal `P_u x P_v`: a sphere evaluated counter-clockwise from outside
/// has `H < 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Curvature {
    /// Gaussian curvature `k1 k2`.
    pub gaussian: f64,
    /// Mean curvature `(k1 + k2) / 2`.
    pub mean: f64,
    /// Principal curvatures, `k1 >= k2`.
    pub principal: [f64; 2],
    /// Unit principal directions (tangent vectors) of `k1` and `k2`.
    pub directions: [P3; 2],
}

impl LimitPoint {
    /// The curvature at the point, `None` where the tangents are parallel or zero and at an
    /// irregular vertex itself ([`LimitPoint::irregular`]).
    ///
    /// Near an extraordinary vertex of valence `n` the curvature behaves as
    /// `(lambda_4 / lambda_2^2)^k` on the `k`-th ring (Peters and Reif, *Subdivision
    /// Surfaces*, 2008, ch. 7): for Catmull-Clark `lambda_4 < lambda_2^2` at valence 3, so
    /// the curvature tends to zero there, and `lambda_4 > lambda_2^2` from valence 5 on, so
    /// it is unbounded (see [`eigenvalue_table`](crate::eigenvalue_table)).
    ///
    /// ```
    /// use krpa_subdiv::LimitPoint;
    /// // The paraboloid z = (u^2 + v^2) / 2 at its apex: K = 1, H = 1, k1 = k2 = 1.
    /// let p = LimitPoint { du: [1.0, 0.0, 0.0], dv: [0.0, 1.0, 0.0], duu: [0.0, 0.0, 1.0],
    ///     dvv: [0.0, 0.0, 1.0], ..Default::default() };
    /// let c = p.curvature().unwrap();
    /// assert!((c.gaussian - 1.0).abs() < 1e-15 && (c.mean - 1.0).abs() < 1e-15);
    /// assert_eq!(c.principal, [1.0, 1.0]);
    /// ```
    pub fn curvature(&self) -> Option<Curvature> {
        let n = self.normal();
        if n == [0.0; 3] || self.irregular {
            return None;
        }
        let (e, f, g) = (
            dot(self.du, self.du),
            dot(self.du, self.dv),
            dot(self.dv, self.dv),
        );
        let (l, m, nn) = (dot(self.duu, n), dot(self.duv, n), dot(self.dvv, n));
        let det = e * g - f * f;
        if det <= 0.0 || !det.is_finite() {
            return None;
        }
        let gaussian = (l * nn - m * m) / det;
        let mean = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
        let disc = (mean * mean - gaussian).max(0.0).sqrt();
        let principal = [mean + disc, mean - disc];
        let unit = |a: f64, b: f64| -> Option<P3> {
            let t: P3 = core::array::from_fn(|i| a * self.du[i] + b * self.dv[i]);
            let len = dot(t, t).sqrt();
            (len > 0.0).then(|| t.map(|x| x / len))
        };
        let direction = |k: f64| -> Option<P3> {
            // (L - kE) a + (M - kF) b = 0 and (M - kF) a + (N - kG) b = 0.
            let (r1, r2) = ((l - k * e, m - k * f), (m - k * f, nn - k * g));
            let c1 = (r1.1, -r1.0);
            let c2 = (r2.1, -r2.0);
            let pick = if c1.0.hypot(c1.1) >= c2.0.hypot(c2.1) {
                c1
            } else {
                c2
            };
            unit(pick.0, pick.1)
        };
        let d1 = direction(principal[0]);
        let first = match d1 {
            Some(d) if disc > 1e-12 * mean.abs().max(1e-300) => d,
            _ => unit(1.0, 0.0)?,
        };
        // The second direction is orthogonal to the first in the tangent plane.
        let second = [
            n[1] * first[2] - n[2] * first[1],
            n[2] * first[0] - n[0] * first[2],
            n[0] * first[1] - n[1] * first[0],
        ];
        Some(Curvature {
            gaussian,
            mean,
            principal,
            directions: [first, second],
        })
    }
}
