//! Shared helpers of the surface figures: z-up shapes placed into the renderer's y-up
//! world, surfaces from index buffers, polylines, arrows and control nets as line overlays,
//! and panels laid out side by side.

use krpa_render::{Camera, Image, Lines, Points, RenderOptions, Rgb, Scene, Surface, View};

use super::Output;

/// A point of a z-up shape in the renderer's y-up world: `(x, y, z) -> (x, z, -y)`, a
/// rotation, so orientations and normals are kept.
pub fn up(p: [f64; 3]) -> [f64; 3] {
    [p[0], p[2], -p[1]]
}

/// A smooth surface from z-up index buffers (positions, unit normals, counter-clockwise
/// triangles seen from the side the normals point to).
pub fn surface(
    positions: &[[f64; 3]],
    normals: &[[f64; 3]],
    triangles: &[[u32; 3]],
    color: Rgb,
) -> Surface {
    Surface {
        positions: positions.iter().map(|&p| up(p)).collect(),
        normals: Some(normals.iter().map(|&n| up(n)).collect()),
        triangles: triangles.to_vec(),
        color,
        back_color: color.mix(Rgb(200, 120, 60), 0.6),
    }
}

/// Line segments along a z-up polyline.
pub fn polyline(points: &[[f64; 3]], color: Rgb, width: f64) -> Lines {
    Lines {
        segments: points.windows(2).map(|w| [up(w[0]), up(w[1])]).collect(),
        color,
        width,
    }
}

/// Several z-up polylines of one colour and width as one line overlay.
pub fn polylines(lines: &[Vec<[f64; 3]>], color: Rgb, width: f64) -> Lines {
    Lines {
        segments: lines
            .iter()
            .flat_map(|l| l.windows(2).map(|w| [up(w[0]), up(w[1])]))
            .collect(),
        color,
        width,
    }
}

/// z-up points as a point overlay.
pub fn points(ps: &[[f64; 3]], color: Rgb, radius: f64) -> Points {
    Points {
        points: ps.iter().map(|&p| up(p)).collect(),
        color,
        radius,
    }
}

/// The control net of an `n_u x n_v` grid laid out `i * n_v + j` (z-up): lines along both
/// directions, and the points.
pub fn grid_net(pts: &[[f64; 3]], n_u: usize, n_v: usize, color: Rgb) -> (Lines, Points) {
    let mut rows = Vec::new();
    for i in 0..n_u {
        rows.push(
            (0..n_v)
                .filter_map(|j| pts.get(i * n_v + j).copied())
                .collect(),
        );
    }
    for j in 0..n_v {
        rows.push(
            (0..n_u)
                .filter_map(|i| pts.get(i * n_v + j).copied())
                .collect(),
        );
    }
    (polylines(&rows, color, 1.3), points(pts, color, 2.6))
}

/// `a - b`.
pub(super) fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The cross product `a x b`.
pub(super) fn cross3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The dot product `a . b`.
pub(super) fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn add(a: [f64; 3], b: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

/// An arrow (z-up) from `from` along `dir` (drawn at its full length), its head two short
/// strokes in the plane of `dir` and `side`.
pub fn arrow(from: [f64; 3], dir: [f64; 3], side: [f64; 3], color: Rgb, width: f64) -> Lines {
    let tip = add(from, dir, 1.0);
    let len = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
    let sl = (side[0] * side[0] + side[1] * side[1] + side[2] * side[2]).sqrt();
    let mut segments = vec![[up(from), up(tip)]];
    if len > 0.0 && sl > 0.0 {
        let back = add(tip, dir, -0.22);
        for s in [1.0, -1.0] {
            segments.push([up(tip), up(add(back, side, s * 0.09 * len / sl))]);
        }
    }
    Lines {
        segments,
        color,
        width,
    }
}

/// The bounding box of several scenes (so that panels share their scale).
pub fn common_frame(scenes: &[Scene]) -> Result<([f64; 3], [f64; 3]), String> {
    scenes
        .iter()
        .filter_map(Scene::bounds)
        .reduce(|(a, b), (c, d)| {
            (
                [a[0].min(c[0]), a[1].min(c[1]), a[2].min(c[2])],
                [b[0].max(d[0]), b[1].max(d[1]), b[2].max(d[2])],
            )
        })
        .ok_or_else(|| "empty scenes".to_string())
}

/// A panel of `w` x `h` pixels showing `scene` through a perspective camera fitted to
/// `frame`.
pub fn panel(
    scene: &Scene,
    frame: ([f64; 3], [f64; 3]),
    view: View,
    (w, h): (u32, u32),
) -> Result<Image, String> {
    let cam =
        Camera::fit(frame, view, true, f64::from(w) / f64::from(h)).map_err(|e| e.to_string())?;
    let opts = RenderOptions {
        width: w,
        height: h,
        ..Default::default()
    };
    krpa_render::render(scene, &cam, &opts).map_err(|e| e.to_string())
}

/// A panel framing the scene's own points tightly (`Camera::fit_points`).
pub fn own_panel(scene: &Scene, view: View, (w, h): (u32, u32)) -> Result<Image, String> {
    let cam = Camera::fit_points(
        &scene.drawn_points(),
        view,
        true,
        f64::from(w) / f64::from(h),
    )
    .map_err(|e| e.to_string())?;
    let opts = RenderOptions {
        width: w,
        height: h,
        ..Default::default()
    };
    krpa_render::render(scene, &cam, &opts).map_err(|e| e.to_string())
}

/// Panels side by side (`cols` per row) as one PNG.
pub fn grid_png(imgs: &[Image], cols: usize) -> Result<Output, String> {
    Image::grid(imgs, cols, 8, Rgb::WHITE)
        .and_then(|g| g.to_png())
        .map(Output::Png)
        .map_err(|e| e.to_string())
}

/// Iso-parametric polylines of a `n_u x n_v` sample grid laid out `i * n_v + j`: every
/// `step_u`-th line of constant `u` (index `i`) and every `step_v`-th of constant `v`.
pub fn iso_lines(
    pts: &[[f64; 3]],
    n_u: usize,
    n_v: usize,
    step_u: usize,
    step_v: usize,
) -> Vec<Vec<[f64; 3]>> {
    let mut out = Vec::new();
    let (su, sv) = (step_u.max(1), step_v.max(1));
    for i in (0..n_u).filter(|i| i % su == 0 || *i == n_u - 1) {
        out.push(
            (0..n_v)
                .filter_map(|j| pts.get(i * n_v + j).copied())
                .collect(),
        );
    }
    for j in (0..n_v).filter(|j| j % sv == 0 || *j == n_v - 1) {
        out.push(
            (0..n_u)
                .filter_map(|i| pts.get(i * n_v + j).copied())
                .collect(),
        );
    }
    out
}
