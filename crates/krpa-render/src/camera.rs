//! Cameras: orthographic and perspective projections of 3D points onto an image.

use std::str::FromStr;

use crate::RenderError;

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub(crate) fn normalize(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = dot(a, a).sqrt();
    (n.is_finite() && n > 1e-300).then(|| [a[0] / n, a[1] / n, a[2] / n])
}
fn finite3(p: [f64; 3]) -> bool {
    p.iter().all(|c| c.is_finite())
}

/// How 3D points are projected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Parallel projection; `half_height` is half the visible height in world units.
    Orthographic {
        /// Half the visible height in world units.
        half_height: f64,
    },
    /// Central projection with a vertical field of view in degrees (between 1 and 170).
    Perspective {
        /// Vertical field of view in degrees.
        fov_y_degrees: f64,
    },
}

/// A viewing direction: the eye sits at `azimuth` degrees around the y axis (0 looks from
/// +z, 90 from +x) and `elevation` degrees above the x-z plane, looking at the target with
/// y up.
///
/// Parsed from `front`, `back`, `left`, `right`, `top`, `bottom`, `iso`, or `AZ,EL` in
/// degrees:
///
/// ```
/// use krpa_render::View;
/// assert_eq!("iso".parse::<View>()?, View::ISO);
/// assert_eq!("30,-10".parse::<View>()?, View { azimuth: 30.0, elevation: -10.0 });
/// assert!("sideways".parse::<View>().is_err());
/// # Ok::<(), String>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Degrees around the y axis, from +z towards +x.
    pub azimuth: f64,
    /// Degrees above the x-z plane, in `[-90, 90]`.
    pub elevation: f64,
}

impl View {
    /// From +z.
    pub const FRONT: View = View {
        azimuth: 0.0,
        elevation: 0.0,
    };
    /// A three-quarter view from the front right and above.
    pub const ISO: View = View {
        azimuth: 35.0,
        elevation: 25.0,
    };

    /// The unit vector from the target towards the eye.
    ///
    /// ```
    /// use krpa_render::View;
    /// let d = View::FRONT.direction();
    /// assert!((d[2] - 1.0).abs() < 1e-15 && d[0].abs() < 1e-15);
    /// ```
    pub fn direction(self) -> [f64; 3] {
        let (a, e) = (self.azimuth.to_radians(), self.elevation.to_radians());
        [e.cos() * a.sin(), e.sin(), e.cos() * a.cos()]
    }
}

impl FromStr for View {
    type Err = String;
    fn from_str(s: &str) -> Result<View, String> {
        let v = |azimuth, elevation| Ok(View { azimuth, elevation });
        match s {
            "front" => v(0.0, 0.0),
            "back" => v(180.0, 0.0),
            "right" => v(90.0, 0.0),
            "left" => v(-90.0, 0.0),
            "top" => v(0.0, 90.0),
            "bottom" => v(0.0, -90.0),
            "iso" => Ok(View::ISO),
            _ => {
                let bad = || {
                    format!(
                        "view `{s}` is not one of front, back, left, right, top, bottom, iso or AZIMUTH,ELEVATION in degrees"
                    )
                };
                let (a, e) = s.split_once(',').ok_or_else(bad)?;
                let a: f64 = a.trim().parse().map_err(|_| bad())?;
                let e: f64 = e.trim().parse().map_err(|_| bad())?;
                if !(a.is_finite() && e.is_finite() && (-90.0..=90.0).contains(&e)) {
                    return Err(bad());
                }
                v(a, e)
            }
        }
    }
}

/// A camera: eye, target, up vector and projection.
///
/// ```
/// use krpa_render::{Camera, Projection};
/// let cam = Camera::look_at([0.0, 0.0, 5.0], [0.0; 3], [0.0, 1.0, 0.0],
///     Projection::Orthographic { half_height: 1.0 })?;
/// let p = cam.to_screen([0.0, 1.0, 0.0], 100, 100).unwrap();
/// assert!((p[0] - 50.0).abs() < 1e-12 && p[1].abs() < 1e-12); // top centre
/// assert!((p[2] - 5.0).abs() < 1e-12); // depth along the view direction
/// # Ok::<(), krpa_render::RenderError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    eye: [f64; 3],
    right: [f64; 3],
    up: [f64; 3],
    forward: [f64; 3],
    projection: Projection,
    near: f64,
}

impl Camera {
    /// The camera at `eye` looking at `target`, with `up` projected to the vertical.
    /// Perspective cameras clip at a near distance of one thousandth of the eye-target
    /// distance.
    ///
    /// # Errors
    /// [`RenderError::Camera`] if a vector is not finite, the eye is on the target, `up` is
    /// parallel to the view direction, the orthographic height is not positive or the field
    /// of view is outside `[1, 170]` degrees.
    pub fn look_at(
        eye: [f64; 3],
        target: [f64; 3],
        up: [f64; 3],
        projection: Projection,
    ) -> Result<Camera, RenderError> {
        if !(finite3(eye) && finite3(target) && finite3(up)) {
            return Err(RenderError::Camera(
                "eye, target and up must be finite".into(),
            ));
        }
        let d = sub(target, eye);
        let dist = dot(d, d).sqrt();
        let forward =
            normalize(d).ok_or_else(|| RenderError::Camera("the eye is on the target".into()))?;
        let right = normalize(cross(forward, up))
            .filter(|_| {
                let u = normalize(up).unwrap_or([0.0; 3]);
                dot(u, forward).abs() < 1.0 - 1e-12
            })
            .ok_or_else(|| RenderError::Camera("up is parallel to the view direction".into()))?;
        let up = cross(right, forward);
        match projection {
            Projection::Orthographic { half_height }
                if !(half_height > 0.0 && half_height.is_finite()) =>
            {
                return Err(RenderError::Camera(format!(
                    "orthographic half height {half_height} is not positive"
                )));
            }
            Projection::Perspective { fov_y_degrees }
                if !(1.0..=170.0).contains(&fov_y_degrees) =>
            {
                return Err(RenderError::Camera(format!(
                    "field of view {fov_y_degrees} is not between 1 and 170 degrees"
                )));
            }
            _ => {}
        }
        Ok(Camera {
            eye,
            right,
            up,
            forward,
            projection,
            near: dist * 1e-3,
        })
    }

    /// A camera looking from `view` at the box `(min, max)` so that the whole box (its
    /// bounding sphere) fits an image of the given aspect ratio (width / height).
    /// Perspective cameras use a 30 degree vertical field of view.
    ///
    /// # Errors
    /// [`RenderError::NonFinite`] for a non-finite box or aspect, otherwise as
    /// [`look_at`](Self::look_at).
    ///
    /// ```
    /// use krpa_render::{Camera, View};
    /// let cam = Camera::fit(([-1.0; 3], [1.0; 3]), View::ISO, true, 1.0)?;
    /// for corner in [[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0], [1.0, -1.0, 1.0]] {
    ///     let p = cam.to_screen(corner, 200, 200).unwrap();
    ///     assert!(p[0] > 0.0 && p[0] < 200.0 && p[1] > 0.0 && p[1] < 200.0);
    /// }
    /// # Ok::<(), krpa_render::RenderError>(())
    /// ```
    pub fn fit(
        bounds: ([f64; 3], [f64; 3]),
        view: View,
        perspective: bool,
        aspect: f64,
    ) -> Result<Camera, RenderError> {
        let (lo, hi) = bounds;
        if !(finite3(lo) && finite3(hi) && aspect.is_finite() && aspect > 0.0) {
            return Err(RenderError::NonFinite("camera bounds"));
        }
        let c = [
            (lo[0] + hi[0]) / 2.0,
            (lo[1] + hi[1]) / 2.0,
            (lo[2] + hi[2]) / 2.0,
        ];
        let half = sub(hi, c);
        let r = dot(half, half).sqrt().max(1e-9);
        let dir = view.direction();
        let up = if view.elevation.abs() > 89.0 {
            // Looking straight down (up): screen up is -z (+z).
            [0.0, 0.0, -view.elevation.signum()]
        } else {
            [0.0, 1.0, 0.0]
        };
        // The sphere must fit vertically and horizontally.
        let fit = r * 1.04 * (1.0f64).max(1.0 / aspect);
        let (dist, projection) = if perspective {
            let fov = 30.0f64;
            let half_angle = (fov / 2.0).to_radians();
            let h = half_angle.tan() * aspect.min(1.0);
            // Distance at which a sphere of radius `fit'` is inside the narrower half angle.
            let narrow = h.atan();
            (
                r * 1.04 / narrow.sin(),
                Projection::Perspective { fov_y_degrees: fov },
            )
        } else {
            (3.0 * r, Projection::Orthographic { half_height: fit })
        };
        let eye = [
            c[0] + dir[0] * dist,
            c[1] + dir[1] * dist,
            c[2] + dir[2] * dist,
        ];
        Camera::look_at(eye, c, up, projection)
    }

    /// A camera looking from `view` that frames `points` tightly: the target is moved to
    /// the centre of the points' projected extent and the image is filled to a 4 % margin
    /// along its tighter side, where [`fit`](Self::fit) frames the bounding sphere of the
    /// bounding box (loose for flat or elongated objects). Orthographic: the half height is
    /// the larger of the projected half extents (the horizontal one divided by `aspect`).
    /// Perspective (30 degree vertical field of view): the eye distance is the smallest
    /// at which every point is inside the frustum, `max_p (s_p + max(|x_p| / tan_x,
    /// |y_p| / tan_y))` with `s_p` the point's offset towards the eye.
    ///
    /// # Errors
    /// [`RenderError::NonFinite`] for no points, a non-finite point or aspect; otherwise as
    /// [`look_at`](Self::look_at).
    ///
    /// ```
    /// use krpa_render::{Camera, View};
    /// // A flat 4 x 1 strip seen from the front fills the width of a 4:1 image.
    /// let pts = [[-2.0, -0.5, 0.0], [2.0, -0.5, 0.0], [2.0, 0.5, 0.0], [-2.0, 0.5, 0.0]];
    /// let cam = Camera::fit_points(&pts, View::FRONT, false, 4.0)?;
    /// let left = cam.to_screen(pts[0], 400, 100).unwrap();
    /// let right = cam.to_screen(pts[2], 400, 100).unwrap();
    /// assert!(left[0] > 0.0 && left[0] < 10.0 && right[0] > 390.0 && right[0] < 400.0);
    /// # Ok::<(), krpa_render::RenderError>(())
    /// ```
    pub fn fit_points(
        points: &[[f64; 3]],
        view: View,
        perspective: bool,
        aspect: f64,
    ) -> Result<Camera, RenderError> {
        if points.is_empty()
            || !points.iter().all(|&p| finite3(p))
            || !(aspect.is_finite() && aspect > 0.0)
        {
            return Err(RenderError::NonFinite("camera points"));
        }
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in points {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        // Orientation from the sphere fit; only its axes are used.
        let base = Camera::fit((lo, hi), view, false, aspect)?;
        let c = [
            (lo[0] + hi[0]) / 2.0,
            (lo[1] + hi[1]) / 2.0,
            (lo[2] + hi[2]) / 2.0,
        ];
        let (right, up, back) = (base.right, base.up, base.forward.map(|x| -x));
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &p in points {
            let d = sub(p, c);
            let (x, y) = (dot(d, right), dot(d, up));
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let (xm, ym) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let target = [
            c[0] + right[0] * xm + up[0] * ym,
            c[1] + right[1] * xm + up[1] * ym,
            c[2] + right[2] * xm + up[2] * ym,
        ];
        let half = sub(hi, c);
        let r = dot(half, half).sqrt().max(1e-9);
        let margin = 1.04;
        let (dist, projection) = if perspective {
            let fov = 30.0f64;
            let tan_y = (fov / 2.0).to_radians().tan() / margin;
            let tan_x = tan_y * aspect;
            let mut d = 0.0f64;
            for &p in points {
                let q = sub(p, target);
                let (x, y, s) = (dot(q, right), dot(q, up), dot(q, back));
                d = d.max(s + (x.abs() / tan_x).max(y.abs() / tan_y));
            }
            // Keep the eye outside the points' box.
            (
                d.max(1.5 * r),
                Projection::Perspective { fov_y_degrees: fov },
            )
        } else {
            let h = ((x1 - x0) / 2.0 / aspect).max((y1 - y0) / 2.0).max(1e-9) * margin;
            (3.0 * r, Projection::Orthographic { half_height: h })
        };
        let eye = [
            target[0] + back[0] * dist,
            target[1] + back[1] * dist,
            target[2] + back[2] * dist,
        ];
        Camera::look_at(eye, target, base.up, projection)
    }

    /// The eye position.
    pub fn eye(&self) -> [f64; 3] {
        self.eye
    }

    /// The unit view direction.
    pub fn forward(&self) -> [f64; 3] {
        self.forward
    }

    /// The projection.
    pub fn projection(&self) -> Projection {
        self.projection
    }

    /// World point to view coordinates `(right, up, depth along the view direction)`.
    pub fn to_view(&self, p: [f64; 3]) -> [f64; 3] {
        let d = sub(p, self.eye);
        [dot(d, self.right), dot(d, self.up), dot(d, self.forward)]
    }

    /// World direction to view coordinates.
    pub fn dir_to_view(&self, v: [f64; 3]) -> [f64; 3] {
        [dot(v, self.right), dot(v, self.up), dot(v, self.forward)]
    }

    /// View coordinates to pixel coordinates `(x right, y down, depth)` in an image of
    /// `width x height`; `None` behind the near plane of a perspective camera or for a
    /// non-finite point.
    pub fn view_to_screen(&self, v: [f64; 3], width: u32, height: u32) -> Option<[f64; 3]> {
        let (w, h) = (f64::from(width), f64::from(height));
        let aspect = w / h;
        let (nx, ny) = match self.projection {
            Projection::Orthographic { half_height } => {
                (v[0] / (half_height * aspect), v[1] / half_height)
            }
            Projection::Perspective { fov_y_degrees } => {
                if v[2] <= self.near {
                    return None;
                }
                let t = (fov_y_degrees.to_radians() / 2.0).tan();
                (v[0] / (v[2] * t * aspect), v[1] / (v[2] * t))
            }
        };
        let s = [(nx + 1.0) / 2.0 * w, (1.0 - ny) / 2.0 * h, v[2]];
        finite3(s).then_some(s)
    }

    /// World point to pixel coordinates; see [`view_to_screen`](Self::view_to_screen).
    pub fn to_screen(&self, p: [f64; 3], width: u32, height: u32) -> Option<[f64; 3]> {
        self.view_to_screen(self.to_view(p), width, height)
    }

    /// True for a perspective camera.
    pub fn is_perspective(&self) -> bool {
        matches!(self.projection, Projection::Perspective { .. })
    }
}
