//! Explicit and implicit surface figures (krpa-implicit), as PNG through the z-buffer
//! renderer.

use krpa_core::Interval;
use krpa_implicit::{
    Blob, Blobby, ExplicitSurface, FnHeight, Grid, PolygonizeOptions, Quadric, QuadricKind,
    TriangleMesh, polygonize, sample_height_field,
};
use krpa_render::{Rgb, Scene, View};

use super::view3d::{grid_png, iso_lines, own_panel, polylines, surface};
use super::{Figure, Output};

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The height field of the figure: `z = 0.6 sin x cos y + 0.25 exp(-(x^2 + y^2))`.
fn height() -> impl ExplicitSurface {
    FnHeight::new(
        |x: f64, y: f64| 0.6 * x.sin() * y.cos() + 0.25 * (-(x * x + y * y)).exp(),
        |x: f64, y: f64| {
            let g = -0.5 * (-(x * x + y * y)).exp();
            [
                0.6 * x.cos() * y.cos() + g * x,
                -0.6 * x.sin() * y.sin() + g * y,
            ]
        },
    )
}

fn explicit_surface() -> Result<Output, String> {
    let n = 64usize;
    let iv = Interval::new(-3.0, 3.0).map_err(err)?;
    let m = sample_height_field(&height(), iv, iv, [n, n], 1 << 20).map_err(err)?;
    let mut scene = mesh_scene(&m, Rgb(95, 150, 205));
    // Vertex (i, j) is j * (n + 1) + i: lines of constant y are the rows.
    scene.lines.push(polylines(
        &iso_lines(&m.positions, n + 1, n + 1, 4, 4),
        Rgb(40, 55, 80),
        0.8,
    ));
    let view = View {
        azimuth: 30.0,
        elevation: 35.0,
    };
    grid_png(&[own_panel(&scene, view, (640, 420))?], 1)
}

/// A quadric polygonized inside a box, and its classified type.
/// A scene of the one shaded surface `m` in `color`.
fn mesh_scene(m: &TriangleMesh, color: Rgb) -> Scene {
    let mut scene = Scene::default();
    scene
        .surfaces
        .push(surface(&m.positions, &m.normals, &m.triangles, color));
    scene
}

fn quadric_mesh(q: &Quadric, lo: [f64; 3], hi: [f64; 3]) -> Result<TriangleMesh, String> {
    let cell = 0.09;
    let cells = [0, 1, 2].map(|a| ((hi[a] - lo[a]) / cell).ceil() as usize);
    let grid = Grid::new(lo, hi, cells).map_err(err)?;
    polygonize(q, &grid, &PolygonizeOptions::default()).map_err(err)
}

/// A quadric and the corners of the box that clips it.
type Clipped = (Quadric, [f64; 3], [f64; 3]);

/// The five quadrics of the figure with the boxes that clip them.
fn quadrics() -> Result<Vec<Clipped>, String> {
    Ok(vec![
        (
            Quadric::ellipsoid([0.0; 3], [1.3, 0.9, 0.7]).map_err(err)?,
            [-1.5, -1.1, -0.9],
            [1.5, 1.1, 0.9],
        ),
        (
            Quadric::hyperboloid_one_sheet([0.6, 0.6, 0.8]).map_err(err)?,
            [-1.6, -1.6, -1.4],
            [1.6, 1.6, 1.4],
        ),
        (
            Quadric::hyperboloid_two_sheets([0.7, 0.7, 0.5]).map_err(err)?,
            [-1.3, -1.3, -1.6],
            [1.3, 1.3, 1.6],
        ),
        (
            Quadric::elliptic_paraboloid(0.8, 0.8).map_err(err)?,
            [-1.3, -1.3, -0.2],
            [1.3, 1.3, 2.4],
        ),
        (
            Quadric::hyperbolic_paraboloid(1.0, 1.0).map_err(err)?,
            [-1.3, -1.3, -1.8],
            [1.3, 1.3, 1.8],
        ),
    ])
}

fn kind_name(k: QuadricKind) -> String {
    // The Debug names are CamelCase words: split them.
    let mut s = String::new();
    for (i, c) in format!("{k:?}").chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            s.push(' ');
        }
        s.extend(c.to_lowercase());
    }
    s.replace("hyperboloid one", "hyperboloid of one")
        .replace("hyperboloid two", "hyperboloid of two")
}

fn five_quadrics() -> Result<Output, String> {
    let mut imgs = Vec::new();
    let mut kinds = Vec::new();
    for (q, lo, hi) in &quadrics()? {
        let m = quadric_mesh(q, *lo, *hi)?;
        let scene = mesh_scene(&m, Rgb(95, 150, 205));
        let view = View {
            azimuth: 30.0,
            elevation: 28.0,
        };
        imgs.push(own_panel(&scene, view, (240, 260))?);
        let c = q.classify();
        kinds.push(format!(
            "{} (signatures {:?} of A and {:?} of the 4x4 matrix)",
            kind_name(c.kind),
            c.signature3,
            c.signature4
        ));
    }
    let png = grid_png(&imgs, 5)?;
    Ok(Output::Captioned(
        Box::new(png),
        format!(
            "Quadric::classify, run on the five quadrics drawn, reads left to right: {}.",
            kinds.join("; ")
        ),
    ))
}

fn blobby() -> Result<Output, String> {
    let blobs = [
        ([-1.0, 0.0, 0.0], 1.0, 1.5),
        ([0.9, 0.3, 0.0], 1.0, 1.4),
        ([0.0, 0.1, 1.0], 0.9, 1.2),
        ([0.2, -0.9, -0.4], 0.8, 1.1),
    ]
    .iter()
    .map(|&(c, s, r)| Blob::wyvill(c, s, r))
    .collect::<Result<Vec<_>, _>>()
    .map_err(err)?;
    let b = Blobby::new(blobs, 0.42).map_err(err)?;
    let grid = Grid::with_cell_size([-2.4, -2.0, -1.6], [2.4, 2.0, 2.2], 0.07).map_err(err)?;
    let m = polygonize(&b, &grid, &PolygonizeOptions::default()).map_err(err)?;
    // The front-side blue of the quadrics figure: tan there marks back sides.
    let scene = mesh_scene(&m, Rgb(95, 150, 205));
    let view = View {
        azimuth: 25.0,
        elevation: 20.0,
    };
    grid_png(&[own_panel(&scene, view, (480, 380))?], 1)
}

/// The explicit and implicit surface figures.
pub fn figures() -> Vec<Figure> {
    vec![
        Figure {
            stem: "explicit_surface",
            title: "An explicit surface z = f(x, y)",
            caption: "The height field z = 0.6 sin x cos y + 0.25 exp(-(x^2 + y^2)) on [-3, 3]^2, sampled on a 64 x 64 grid by krpa-implicit's sample_height_field (an ExplicitSurface built with FnHeight) and shaded with its exact normals (-f_x, -f_y, 1) / |.|; every fourth grid line drawn.",
            draw: explicit_surface,
        },
        Figure {
            stem: "quadrics",
            title: "The five quadrics",
            caption: "Left to right: the ellipsoid, the hyperboloid of one sheet, the hyperboloid of two sheets, the elliptic paraboloid and the hyperbolic paraboloid (krpa-implicit's Quadric constructors), polygonized by marching tetrahedra (polygonize) inside a box; the open ones are clipped by that box, front sides (where the gradient points) blue, back sides tan.",
            draw: five_quadrics,
        },
        Figure {
            stem: "blobby",
            title: "A blobby (metaball) surface",
            caption: "Four Wyvill soft-object blobs summed and thresholded at 0.42 (krpa-implicit's Blobby, Blob::wyvill), polygonized by marching tetrahedra: where the blobs' supports overlap their fields add and the spheres melt into one another. The surface is closed and outward-oriented, so only front sides (blue, as in the quadrics figure) are seen.",
            draw: blobby,
        },
    ]
}
