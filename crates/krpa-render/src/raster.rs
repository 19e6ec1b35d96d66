//! A z-buffer rasteriser: triangles, lines and points into a supersampled pixel buffer,
//! shaded with Lambert plus hemispheric light, encoded as PNG.
//!
//! Every sample keeps the depth of the nearest surface drawn so far (the view depth for an
//! orthographic camera, `-1/depth` for a perspective camera: both vary linearly across a
//! projected triangle), so intersecting and mutually overlapping triangles come out right
//! whatever their order. Normals are interpolated perspective-correctly. Lines and points
//! are depth-tested too, pulled towards the camera by a small bias so that edges lying on a
//! surface stay visible while edges behind it are hidden. Triangles and lines with a vertex
//! behind a perspective camera's near plane are skipped. The supersampled buffer is box
//! filtered down to the output size; everything is deterministic.

use crate::camera::{Camera, cross, dot, normalize, sub};
use crate::{RenderError, Rgb};

/// Light and material constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shading {
    /// Direction towards the light in view coordinates (x right, y up, z into the
    /// picture); normalised when used.
    pub light: [f64; 3],
    /// Hemispheric light from above (view-space up).
    pub sky: Rgb,
    /// Hemispheric light from below.
    pub ground: Rgb,
    /// Weight of the hemispheric term.
    pub ambient: f64,
    /// Weight of the Lambert term.
    pub diffuse: f64,
}

impl Default for Shading {
    fn default() -> Shading {
        Shading {
            light: [-0.4, 0.55, -0.75],
            sky: Rgb(240, 245, 255),
            ground: Rgb(150, 140, 130),
            ambient: 0.5,
            diffuse: 0.6,
        }
    }
}

/// Image size, background, supersampling and shading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Output width in pixels.
    pub width: u32,
    /// Output height in pixels.
    pub height: u32,
    /// Background colour.
    pub background: Rgb,
    /// Samples per pixel along each axis (1 to 4); 3 gives smooth edges.
    pub supersample: u32,
    /// Light and material.
    pub shading: Shading,
}

impl Default for RenderOptions {
    fn default() -> RenderOptions {
        RenderOptions {
            width: 800,
            height: 600,
            background: Rgb::WHITE,
            supersample: 3,
            shading: Shading::default(),
        }
    }
}

/// A triangulated surface of one colour.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Per-vertex normals for smooth shading; `None` shades every triangle flat.
    pub normals: Option<Vec<[f64; 3]>>,
    /// Triangles as vertex indices, counter-clockwise seen from the front.
    pub triangles: Vec<[u32; 3]>,
    /// Colour of the front side.
    pub color: Rgb,
    /// Colour of the back side (seen through holes and on open surfaces).
    pub back_color: Rgb,
}

impl Surface {
    /// The surface of a polygon soup (`face_sizes[i]` corners per face, corners flat in
    /// `face_vertices`), each polygon split into a fan from its first corner (exact for
    /// convex polygons); faces with fewer than 3 corners are skipped. Shaded flat; see
    /// [`smooth`](Self::smooth).
    ///
    /// # Errors
    /// [`RenderError::FaceSizeMismatch`] if the sizes do not add up to the corner count,
    /// [`RenderError::BadIndex`] for a corner naming a missing vertex,
    /// [`RenderError::NonFinite`] for a non-finite position.
    ///
    /// ```
    /// use krpa_render::{Rgb, Surface};
    /// let s = Surface::from_polygons(vec![[0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
    ///     &[4], &[0, 1, 2, 3], Rgb::BLUE)?;
    /// assert_eq!(s.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    /// assert!(Surface::from_polygons(vec![[0.0; 3]], &[3], &[0, 1, 2], Rgb::BLUE).is_err());
    /// # Ok::<(), krpa_render::RenderError>(())
    /// ```
    pub fn from_polygons(
        positions: Vec<[f64; 3]>,
        face_sizes: &[u32],
        face_vertices: &[u32],
        color: Rgb,
    ) -> Result<Surface, RenderError> {
        let total: usize = face_sizes.iter().map(|&n| n as usize).sum();
        if total != face_vertices.len() {
            return Err(RenderError::FaceSizeMismatch {
                sizes: total,
                corners: face_vertices.len(),
            });
        }
        if !positions.iter().all(|p| p.iter().all(|c| c.is_finite())) {
            return Err(RenderError::NonFinite("vertex position"));
        }
        let mut triangles = Vec::with_capacity(total);
        let mut at = 0;
        for (f, &n) in face_sizes.iter().enumerate() {
            let corners = &face_vertices[at..at + n as usize];
            at += n as usize;
            if let Some(&v) = corners.iter().find(|&&v| v as usize >= positions.len()) {
                return Err(RenderError::BadIndex {
                    what: "face",
                    index: f,
                    vertex: v,
                    count: positions.len(),
                });
            }
            for k in 2..corners.len() {
                triangles.push([corners[0], corners[k - 1], corners[k]]);
            }
        }
        Ok(Surface {
            positions,
            normals: None,
            triangles,
            color,
            back_color: color.mix(Rgb(200, 120, 60), 0.6),
        })
    }

    /// The same surface with smooth normals: at each vertex the area-weighted average of
    /// the normals of its triangles.
    ///
    /// ```
    /// use krpa_render::{Rgb, Surface};
    /// let s = Surface::from_polygons(vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     &[3], &[0, 1, 2], Rgb::BLUE)?.smooth();
    /// assert_eq!(s.normals.unwrap()[0], [0.0, 0.0, 1.0]);
    /// # Ok::<(), krpa_render::RenderError>(())
    /// ```
    pub fn smooth(mut self) -> Surface {
        let mut n = vec![[0.0; 3]; self.positions.len()];
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| self.positions.get(i as usize).copied());
            let (Some(a), Some(b), Some(c)) = (a, b, c) else {
                continue;
            };
            let fnorm = cross(sub(b, a), sub(c, a));
            for &i in t {
                let m = &mut n[i as usize];
                for k in 0..3 {
                    m[k] += fnorm[k];
                }
            }
        }
        self.normals = Some(
            n.into_iter()
                .map(|v| normalize(v).unwrap_or([0.0; 3]))
                .collect(),
        );
        self
    }
}

/// Line segments of one colour and width (in output pixels).
#[derive(Clone, Debug, PartialEq)]
pub struct Lines {
    /// The segments.
    pub segments: Vec<[[f64; 3]; 2]>,
    /// Colour.
    pub color: Rgb,
    /// Width in output pixels.
    pub width: f64,
}

/// Round points of one colour and radius (in output pixels).
#[derive(Clone, Debug, PartialEq)]
pub struct Points {
    /// The points.
    pub points: Vec<[f64; 3]>,
    /// Colour.
    pub color: Rgb,
    /// Radius in output pixels.
    pub radius: f64,
}

/// Everything to draw.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Shaded surfaces.
    pub surfaces: Vec<Surface>,
    /// Line overlays (wireframes, creases, control nets).
    pub lines: Vec<Lines>,
    /// Point overlays (control points).
    pub points: Vec<Points>,
}

impl Scene {
    /// The bounding box of every position, segment end and point, `None` if there are none.
    ///
    /// ```
    /// use krpa_render::{Points, Rgb, Scene};
    /// let mut s = Scene::default();
    /// assert_eq!(s.bounds(), None);
    /// s.points.push(Points { points: vec![[1.0, 2.0, 3.0], [-1.0, 0.0, 5.0]], color: Rgb::RED, radius: 2.0 });
    /// assert_eq!(s.bounds(), Some(([-1.0, 0.0, 3.0], [1.0, 2.0, 5.0])));
    /// ```
    pub fn bounds(&self) -> Option<([f64; 3], [f64; 3])> {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        let mut add = |p: &[f64; 3]| {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        };
        for s in &self.surfaces {
            for t in &s.triangles {
                for &i in t {
                    if let Some(p) = s.positions.get(i as usize) {
                        add(p);
                    }
                }
            }
        }
        for l in &self.lines {
            l.segments.iter().flatten().for_each(&mut add);
        }
        for p in &self.points {
            p.points.iter().for_each(&mut add);
        }
        (lo[0] <= hi[0]).then_some((lo, hi))
    }
}

/// An RGB image.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Image {
    /// An image of one colour.
    ///
    /// # Errors
    /// [`RenderError::BadSize`] for a side of 0 or above 16384 pixels.
    ///
    /// ```
    /// use krpa_render::{Image, Rgb};
    /// let img = Image::filled(3, 2, Rgb::RED)?;
    /// assert_eq!((img.width(), img.height(), img.pixel(2, 1)), (3, 2, Some(Rgb::RED)));
    /// # Ok::<(), krpa_render::RenderError>(())
    /// ```
    pub fn filled(width: u32, height: u32, color: Rgb) -> Result<Image, RenderError> {
        check_size(width, height, 1)?;
        let n = width as usize * height as usize;
        let mut rgb = Vec::with_capacity(3 * n);
        for _ in 0..n {
            rgb.extend_from_slice(&[color.0, color.1, color.2]);
        }
        Ok(Image { width, height, rgb })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour at `(x, y)` (origin top left), `None` outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Option<Rgb> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = 3 * (y as usize * self.width as usize + x as usize);
        Some(Rgb(self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]))
    }

    /// Copies `other` into this image with its top-left corner at `(x, y)`, clipped.
    pub fn blit(&mut self, other: &Image, x: u32, y: u32) {
        for j in 0..other.height {
            let ty = y as u64 + u64::from(j);
            if ty >= u64::from(self.height) {
                break;
            }
            for i in 0..other.width {
                let tx = x as u64 + u64::from(i);
                if tx >= u64::from(self.width) {
                    break;
                }
                let s = 3 * (j as usize * other.width as usize + i as usize);
                let d = 3 * (ty as usize * self.width as usize + tx as usize);
                self.rgb[d..d + 3].copy_from_slice(&other.rgb[s..s + 3]);
            }
        }
    }

    /// Images side by side in rows of `cols`, `gap` pixels apart, on `background`; cells
    /// are as large as the largest image.
    ///
    /// # Errors
    /// [`RenderError::EmptyScene`] for no images, [`RenderError::BadSize`] if the result
    /// is too large.
    ///
    /// ```
    /// use krpa_render::{Image, Rgb};
    /// let a = Image::filled(10, 10, Rgb::RED)?;
    /// let g = Image::grid(&[a.clone(), a.clone(), a], 2, 4, Rgb::WHITE)?;
    /// assert_eq!((g.width(), g.height()), (24, 24));
    /// assert_eq!(g.pixel(12, 0), Some(Rgb::WHITE));
    /// # Ok::<(), krpa_render::RenderError>(())
    /// ```
    pub fn grid(
        images: &[Image],
        cols: usize,
        gap: u32,
        background: Rgb,
    ) -> Result<Image, RenderError> {
        let cols = cols.clamp(1, images.len().max(1));
        let cw = images
            .iter()
            .map(|i| i.width)
            .max()
            .ok_or(RenderError::EmptyScene)?;
        let ch = images.iter().map(|i| i.height).max().unwrap_or(1);
        let rows = images.len().div_ceil(cols);
        let w = (cols as u64 * u64::from(cw) + (cols as u64 - 1) * u64::from(gap))
            .min(u64::from(u32::MAX)) as u32;
        let h = (rows as u64 * u64::from(ch) + (rows as u64 - 1) * u64::from(gap))
            .min(u64::from(u32::MAX)) as u32;
        let mut out = Image::filled(w, h, background)?;
        for (k, img) in images.iter().enumerate() {
            let (r, c) = ((k / cols) as u32, (k % cols) as u32);
            out.blit(img, c * (cw + gap), r * (ch + gap));
        }
        Ok(out)
    }

    /// PNG bytes (8-bit RGBA, opaque), the same for the same image.
    ///
    /// # Errors
    /// [`RenderError::Png`] if the encoder fails.
    ///
    /// ```
    /// use krpa_render::{Image, Rgb};
    /// let png = Image::filled(4, 4, Rgb::BLUE)?.to_png()?;
    /// assert_eq!(&png[1..4], b"PNG");
    /// # Ok::<(), krpa_render::RenderError>(())
    /// ```
    pub fn to_png(&self) -> Result<Vec<u8>, RenderError> {
        let mut pm =
            tiny_skia::Pixmap::new(self.width, self.height).ok_or(RenderError::BadSize {
                width: self.width,
                height: self.height,
            })?;
        for (d, s) in pm
            .data_mut()
            .chunks_exact_mut(4)
            .zip(self.rgb.chunks_exact(3))
        {
            d[..3].copy_from_slice(s);
            d[3] = 255;
        }
        pm.encode_png().map_err(|e| RenderError::Png(e.to_string()))
    }
}

/// The largest side of an image, in pixels.
pub const MAX_SIDE: u32 = 16384;
/// The most samples (pixels times supersampling squared) a render may hold: about 1.9 GB of
/// colour and depth buffers (24 bytes per sample).
pub const MAX_SAMPLES: u64 = 80_000_000;

/// Checks an image size against the renderer's limits: each side 1 to [`MAX_SIDE`] and
/// `width * height * supersample^2` at most [`MAX_SAMPLES`]. Callers that take sizes from
/// users (the `krpa` command) check with this, so that they accept exactly what
/// [`render`] accepts.
///
/// # Errors
/// [`RenderError::BadSize`] for a side of 0 or above [`MAX_SIDE`],
/// [`RenderError::TooManySamples`] past [`MAX_SAMPLES`].
///
/// ```
/// use krpa_render::{RenderError, check_image_size};
/// assert!(check_image_size(2981, 2981, 3).is_ok());
/// let e = check_image_size(3000, 3000, 3).unwrap_err();
/// assert!(matches!(e, RenderError::TooManySamples { samples: 81_000_000, max_square: 2981, .. }));
/// assert!(matches!(check_image_size(0, 10, 3), Err(RenderError::BadSize { .. })));
/// ```
pub fn check_image_size(width: u32, height: u32, supersample: u32) -> Result<(), RenderError> {
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        return Err(RenderError::BadSize { width, height });
    }
    let ss = u64::from(supersample.max(1));
    let samples = u64::from(width) * u64::from(height) * ss * ss;
    if samples > MAX_SAMPLES {
        let max_square = ((MAX_SAMPLES / (ss * ss)) as f64).sqrt() as u32;
        return Err(RenderError::TooManySamples {
            width,
            height,
            supersample: supersample.max(1),
            samples,
            limit: MAX_SAMPLES,
            max_square,
        });
    }
    Ok(())
}

fn check_size(width: u32, height: u32, ss: u32) -> Result<(), RenderError> {
    check_image_size(width, height, ss)
}

/// The supersampled colour and depth buffers.
struct Target {
    w: usize,
    h: usize,
    color: Vec<[u8; 3]>,
    depth: Vec<f64>,
}

/// A projected vertex: pixel position in samples, depth key (smaller is nearer) and the
/// perspective weight `1 / depth` (1 for orthographic cameras).
#[derive(Clone, Copy)]
struct Vert {
    x: f64,
    y: f64,
    key: f64,
    pw: f64,
}

/// The pixel bounds `[floor(min), ceil(max)]` of the coordinates `c` of a triangle's
/// corners along one axis, clipped to `[0, limit]`.
fn pixel_bounds(c: [f64; 3], limit: f64) -> (f64, f64) {
    let lo = c
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .floor()
        .max(0.0);
    let hi = c
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max)
        .ceil()
        .min(limit);
    (lo, hi)
}

impl Target {
    /// Calls `shade` with perspective-corrected barycentric weights for every sample of
    /// the triangle that passes the depth test (`key < depth`), writing its colour and depth.
    fn triangle(&mut self, v: [Vert; 3], mut shade: impl FnMut([f64; 3]) -> [u8; 3]) {
        let area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
        if area.is_nan() || area.abs() <= 1e-12 {
            return;
        }
        let (min_x, max_x) = pixel_bounds(v.map(|p| p.x), self.w as f64);
        let (min_y, max_y) = pixel_bounds(v.map(|p| p.y), self.h as f64);
        if !(min_x < max_x && min_y < max_y) {
            return;
        }
        let inv = 1.0 / area;
        for py in min_y as usize..max_y as usize {
            let y = py as f64 + 0.5;
            for px in min_x as usize..max_x as usize {
                let x = px as f64 + 0.5;
                let e = |a: Vert, b: Vert| (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
                let l0 = e(v[1], v[2]) * inv;
                let l1 = e(v[2], v[0]) * inv;
                let l2 = 1.0 - l0 - l1;
                if l0 < 0.0 || l1 < 0.0 || l2 < 0.0 {
                    continue;
                }
                let key = l0 * v[0].key + l1 * v[1].key + l2 * v[2].key;
                let i = py * self.w + px;
                if key.is_nan() || key >= self.depth[i] {
                    continue;
                }
                let q = [l0 * v[0].pw, l1 * v[1].pw, l2 * v[2].pw];
                let s = q[0] + q[1] + q[2];
                let b = if s > 0.0 {
                    [q[0] / s, q[1] / s, q[2] / s]
                } else {
                    [l0, l1, l2]
                };
                self.depth[i] = key;
                self.color[i] = shade(b);
            }
        }
    }
}

struct Projector<'a> {
    camera: &'a Camera,
    w: u32,
    h: u32,
    perspective: bool,
}

impl Projector<'_> {
    /// Projects a view-space point, with its depth reduced by `bias` for the test.
    fn vert(&self, v: [f64; 3], bias: f64) -> Option<Vert> {
        let s = self.camera.view_to_screen(v, self.w, self.h)?;
        let d = s[2] - bias;
        Some(if self.perspective {
            let d = d.max(s[2] * 0.5);
            Vert {
                x: s[0],
                y: s[1],
                key: -1.0 / d,
                pw: 1.0 / s[2],
            }
        } else {
            Vert {
                x: s[0],
                y: s[1],
                key: d,
                pw: 1.0,
            }
        })
    }
}

fn to_u8(c: [f64; 3]) -> [u8; 3] {
    c.map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8)
}

fn shade(n: [f64; 3], base: [f64; 3], s: &Shading, light: [f64; 3]) -> [u8; 3] {
    let lambert = dot(n, light).max(0.0);
    let t = 0.5 + 0.5 * n[1];
    let (sky, ground) = (s.sky.to_f64(), s.ground.to_f64());
    let mut c = [0.0; 3];
    for k in 0..3 {
        let hemi = ground[k] + (sky[k] - ground[k]) * t;
        c[k] = base[k] * (s.ambient * hemi + s.diffuse * lambert);
    }
    to_u8(c)
}

/// Renders `scene` through `camera` into an image of `options.width x options.height`.
///
/// # Errors
/// [`RenderError::BadSize`] for a zero or huge image or a supersampling factor outside
/// 1 to 4, [`RenderError::NonFinite`] for a non-finite coordinate,
/// [`RenderError::BadIndex`] for a triangle naming a missing vertex.
///
/// ```
/// use krpa_render::{render, Camera, RenderOptions, Rgb, Scene, Surface, View};
/// // Two overlapping squares: the nearer one (z = 1) must win wherever both are drawn.
/// let square = |z: f64, c| Surface::from_polygons(
///     vec![[-1.0, -1.0, z], [1.0, -1.0, z], [1.0, 1.0, z], [-1.0, 1.0, z]], &[4], &[0, 1, 2, 3], c);
/// let mut scene = Scene::default();
/// scene.surfaces.push(square(1.0, Rgb::RED)?);
/// scene.surfaces.push(square(0.0, Rgb::BLUE)?); // drawn later, but behind
/// let cam = Camera::fit(scene.bounds().unwrap(), View::FRONT, false, 1.0)?;
/// let opts = RenderOptions { width: 40, height: 40, ..Default::default() };
/// let img = render(&scene, &cam, &opts)?;
/// let c = img.pixel(20, 20).unwrap();
/// assert!(c.0 > c.2, "red in front: {c:?}");
/// # Ok::<(), krpa_render::RenderError>(())
/// ```
pub fn render(
    scene: &Scene,
    camera: &Camera,
    options: &RenderOptions,
) -> Result<Image, RenderError> {
    let ss = options.supersample;
    if !(1..=4).contains(&ss) {
        return Err(RenderError::BadSize {
            width: options.width,
            height: options.height,
        });
    }
    check_size(options.width, options.height, ss)?;
    let (w, h) = (options.width * ss, options.height * ss);
    let bg = [
        options.background.0,
        options.background.1,
        options.background.2,
    ];
    let mut t = Target {
        w: w as usize,
        h: h as usize,
        color: vec![bg; w as usize * h as usize],
        depth: vec![f64::INFINITY; w as usize * h as usize],
    };
    let proj = Projector {
        camera,
        w,
        h,
        perspective: camera.is_perspective(),
    };
    let radius = match scene.bounds() {
        Some((lo, hi)) => {
            if !lo.iter().chain(hi.iter()).all(|c| c.is_finite()) {
                return Err(RenderError::NonFinite("scene coordinate"));
            }
            let d = sub(hi, lo);
            0.5 * dot(d, d).sqrt()
        }
        None => 1.0,
    };
    let bias = radius * 4e-3;
    let light = normalize(options.shading.light).unwrap_or([0.0, 0.0, -1.0]);

    for s in &scene.surfaces {
        let n = s.positions.len();
        let view: Vec<[f64; 3]> = s.positions.iter().map(|&p| camera.to_view(p)).collect();
        let normals: Option<Vec<[f64; 3]>> = s
            .normals
            .as_ref()
            .filter(|ns| ns.len() == n)
            .map(|ns| ns.iter().map(|&v| camera.dir_to_view(v)).collect());
        let (front, back) = (s.color.to_f64(), s.back_color.to_f64());
        for (ti, tri) in s.triangles.iter().enumerate() {
            if let Some(&v) = tri.iter().find(|&&v| v as usize >= n) {
                return Err(RenderError::BadIndex {
                    what: "triangle",
                    index: ti,
                    vertex: v,
                    count: n,
                });
            }
            let p = tri.map(|i| view[i as usize]);
            let (Some(a), Some(b), Some(c)) = (
                proj.vert(p[0], 0.0),
                proj.vert(p[1], 0.0),
                proj.vert(p[2], 0.0),
            ) else {
                continue;
            };
            // Face normal (world cross product, then to view space), turned towards the
            // viewer; a triangle whose normal had to be turned shows its back.
            let w = tri.map(|i| s.positions[i as usize]);
            let world_n = cross(sub(w[1], w[0]), sub(w[2], w[0]));
            let mut fnorm = normalize(camera.dir_to_view(world_n)).unwrap_or([0.0, 0.0, -1.0]);
            let centre = [0, 1, 2].map(|k| (p[0][k] + p[1][k] + p[2][k]) / 3.0);
            let to_eye = if proj.perspective {
                centre.map(|x| -x)
            } else {
                [0.0, 0.0, -1.0]
            };
            let flip = dot(fnorm, to_eye) < 0.0;
            if flip {
                fnorm = fnorm.map(|x| -x);
            }
            let base = if flip { back } else { front };
            let vn = normals.as_ref().map(|ns| {
                tri.map(|i| {
                    let m = ns[i as usize];
                    if flip { m.map(|x| -x) } else { m }
                })
            });
            let sh = &options.shading;
            t.triangle([a, b, c], |bary| {
                let nrm = match &vn {
                    Some(vn) => {
                        let m = [0, 1, 2]
                            .map(|k| bary[0] * vn[0][k] + bary[1] * vn[1][k] + bary[2] * vn[2][k]);
                        normalize(m).unwrap_or(fnorm)
                    }
                    None => fnorm,
                };
                shade(nrm, base, sh, light)
            });
        }
    }

    for l in &scene.lines {
        let hw = (l.width * f64::from(ss) / 2.0).max(0.5);
        let col = [l.color.0, l.color.1, l.color.2];
        for seg in &l.segments {
            let (Some(a), Some(b)) = (
                proj.vert(camera.to_view(seg[0]), bias),
                proj.vert(camera.to_view(seg[1]), bias),
            ) else {
                continue;
            };
            let (dx, dy) = (b.x - a.x, b.y - a.y);
            let len = dx.hypot(dy);
            let (ux, uy) = if len > 1e-12 {
                (dx / len, dy / len)
            } else {
                (1.0, 0.0)
            };
            let (nx, ny) = (-uy * hw, ux * hw);
            let (ex, ey) = (ux * hw, uy * hw);
            let at = |v: Vert, sx: f64, sy: f64| Vert {
                x: v.x + sx,
                y: v.y + sy,
                ..v
            };
            let q = [
                at(a, -ex + nx, -ey + ny),
                at(a, -ex - nx, -ey - ny),
                at(b, ex - nx, ey - ny),
                at(b, ex + nx, ey + ny),
            ];
            t.triangle([q[0], q[1], q[2]], |_| col);
            t.triangle([q[0], q[2], q[3]], |_| col);
        }
    }

    for p in &scene.points {
        let r = (p.radius * f64::from(ss)).max(0.5);
        let col = [p.color.0, p.color.1, p.color.2];
        for &pt in &p.points {
            let Some(c) = proj.vert(camera.to_view(pt), 2.0 * bias) else {
                continue;
            };
            let (x0, x1) = (
                (c.x - r).floor().max(0.0),
                (c.x + r).ceil().min(f64::from(w)),
            );
            let (y0, y1) = (
                (c.y - r).floor().max(0.0),
                (c.y + r).ceil().min(f64::from(h)),
            );
            if !(x0 < x1 && y0 < y1) {
                continue;
            }
            for py in y0 as usize..y1 as usize {
                for px in x0 as usize..x1 as usize {
                    let (dx, dy) = (px as f64 + 0.5 - c.x, py as f64 + 0.5 - c.y);
                    let i = py * t.w + px;
                    if dx * dx + dy * dy <= r * r && c.key < t.depth[i] {
                        t.depth[i] = c.key;
                        t.color[i] = col;
                    }
                }
            }
        }
    }

    // Box filter down to the output size.
    let (ow, oh, s) = (options.width as usize, options.height as usize, ss as usize);
    let mut rgb = Vec::with_capacity(3 * ow * oh);
    let n = (s * s) as u32;
    for y in 0..oh {
        for x in 0..ow {
            let mut acc = [0u32; 3];
            for j in 0..s {
                for i in 0..s {
                    let c = t.color[(y * s + j) * t.w + x * s + i];
                    for k in 0..3 {
                        acc[k] += u32::from(c[k]);
                    }
                }
            }
            for a in acc {
                rgb.push(((a + n / 2) / n) as u8);
            }
        }
    }
    Ok(Image {
        width: options.width,
        height: options.height,
        rgb,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::View;

    fn quad(z: f64, half: f64, c: Rgb) -> Surface {
        Surface::from_polygons(
            vec![
                [-half, -half, z],
                [half, -half, z],
                [half, half, z],
                [-half, half, z],
            ],
            &[4],
            &[0, 1, 2, 3],
            c,
        )
        .unwrap()
    }

    #[test]
    fn intersecting_triangles_resolve_per_sample() {
        // Two planes crossing along x = 0: left half one colour, right half the other.
        let a = Surface::from_polygons(
            vec![
                [-1.0, -1.0, -1.0],
                [1.0, -1.0, 1.0],
                [1.0, 1.0, 1.0],
                [-1.0, 1.0, -1.0],
            ],
            &[4],
            &[0, 1, 2, 3],
            Rgb::RED,
        )
        .unwrap();
        let b = Surface::from_polygons(
            vec![
                [-1.0, -1.0, 1.0],
                [1.0, -1.0, -1.0],
                [1.0, 1.0, -1.0],
                [-1.0, 1.0, 1.0],
            ],
            &[4],
            &[0, 1, 2, 3],
            Rgb::BLUE,
        )
        .unwrap();
        let scene = Scene {
            surfaces: vec![a, b],
            ..Default::default()
        };
        for persp in [false, true] {
            let cam = Camera::fit(scene.bounds().unwrap(), View::FRONT, persp, 1.0).unwrap();
            let img = render(
                &scene,
                &cam,
                &RenderOptions {
                    width: 64,
                    height: 64,
                    ..Default::default()
                },
            )
            .unwrap();
            let l = img.pixel(20, 32).unwrap();
            let r = img.pixel(44, 32).unwrap();
            assert!(l.2 > l.0, "left is blue (b is nearer there): {l:?}");
            assert!(r.0 > r.2, "right is red: {r:?}");
        }
    }

    #[test]
    fn hidden_lines_are_hidden_and_visible_lines_drawn() {
        let mut scene = Scene {
            surfaces: vec![quad(0.0, 1.0, Rgb::WHITE)],
            ..Default::default()
        };
        scene.lines.push(Lines {
            segments: vec![[[-0.5, 0.0, 0.0], [0.5, 0.0, 0.0]]],
            color: Rgb::RED,
            width: 3.0,
        });
        scene.lines.push(Lines {
            segments: vec![[[0.0, -0.5, -0.5], [0.0, 0.5, -0.5]]],
            color: Rgb::GREEN,
            width: 3.0,
        });
        let cam = Camera::fit(scene.bounds().unwrap(), View::FRONT, false, 1.0).unwrap();
        let img = render(
            &scene,
            &cam,
            &RenderOptions {
                width: 64,
                height: 64,
                supersample: 1,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(img.pixel(24, 32), Some(Rgb::RED));
        let c = img.pixel(32, 22).unwrap();
        assert_ne!(c, Rgb::GREEN);
    }

    #[test]
    fn front_face_gets_front_colour() {
        let scene = Scene {
            surfaces: vec![quad(0.0, 1.0, Rgb(0, 0, 255))],
            ..Default::default()
        };
        let o = RenderOptions {
            width: 16,
            height: 16,
            ..Default::default()
        };
        let front = render(
            &scene,
            &Camera::fit(scene.bounds().unwrap(), View::FRONT, false, 1.0).unwrap(),
            &o,
        )
        .unwrap();
        let back = render(
            &scene,
            &Camera::fit(scene.bounds().unwrap(), "back".parse().unwrap(), false, 1.0).unwrap(),
            &o,
        )
        .unwrap();
        let (f, b) = (front.pixel(8, 8).unwrap(), back.pixel(8, 8).unwrap());
        assert!(f.2 > f.0 && b.0 > f.0, "front {f:?} back {b:?}");
    }

    #[test]
    fn rendering_is_deterministic_and_sizes_checked() {
        let scene = Scene {
            surfaces: vec![quad(0.0, 1.0, Rgb::BLUE).smooth()],
            ..Default::default()
        };
        let cam = Camera::fit(scene.bounds().unwrap(), View::ISO, true, 1.5).unwrap();
        let o = RenderOptions {
            width: 60,
            height: 40,
            ..Default::default()
        };
        let a = render(&scene, &cam, &o).unwrap().to_png().unwrap();
        let b = render(&scene, &cam, &o).unwrap().to_png().unwrap();
        assert_eq!(a, b);
        assert!(render(&scene, &cam, &RenderOptions { width: 0, ..o }).is_err());
        assert!(
            render(
                &scene,
                &cam,
                &RenderOptions {
                    supersample: 9,
                    ..o
                }
            )
            .is_err()
        );
        assert!(
            render(
                &scene,
                &cam,
                &RenderOptions {
                    width: 16384,
                    height: 16384,
                    ..o
                }
            )
            .is_err()
        );
    }
}
