//! Parametric surface figures (krpa-patch), as PNG through the z-buffer renderer.

use std::f64::consts::{PI, TAU};

use krpa_basis::KnotVector;
use krpa_curve::{BezierCurve, NurbsCurve, ParametricCurve};
use krpa_patch::{
    BSplineSurface, BezierSurface, BilinearPatch, CoonsPatch, Ellipsoid, FreeFormDeformation,
    ParametricSurface, Sphere, SurfaceTessellation, nurbs_revolve, nurbs_torus, tessellate_grid,
};
use krpa_render::{Lines, Rgb, Scene, Surface, View};

use super::view3d::{
    arrow, common_frame, cross3, grid_net, grid_png, iso_lines, own_panel, panel, points, polyline,
    polylines, surface, up,
};
use super::{Figure, Output};

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

const FACE: Rgb = Rgb(95, 150, 205);
const NET: Rgb = Rgb(40, 50, 70);

fn shaded(t: &SurfaceTessellation<[f64; 3]>, color: Rgb) -> Surface {
    surface(&t.positions, &t.normals, &t.triangles, color)
}

fn unit(v: [f64; 3], len: f64) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 { v.map(|c| c * len / n) } else { v }
}

fn sphere_frame() -> Result<Output, String> {
    let s = Sphere::new([0.0; 3], 1.0).map_err(err)?;
    let t = tessellate_grid(&s, 73, 37).map_err(err)?;
    let mut scene = Scene::default();
    scene.surfaces.push(shaded(&t, Rgb(200, 210, 225)));
    // Meridians (u constant) every 30 degrees, parallels (v constant) every 15.
    let meridians: Vec<Vec<[f64; 3]>> = (0..12)
        .map(|k| {
            let u = k as f64 * TAU / 12.0;
            (0..=48)
                .map(|j| s.point(u, -PI / 2.0 + PI * j as f64 / 48.0))
                .collect()
        })
        .collect();
    let parallels: Vec<Vec<[f64; 3]>> = (1..12)
        .map(|k| {
            let v = -PI / 2.0 + k as f64 * PI / 12.0;
            (0..=96)
                .map(|i| s.point(TAU * i as f64 / 96.0, v))
                .collect()
        })
        .collect();
    scene
        .lines
        .push(polylines(&meridians, Rgb(200, 60, 50), 1.1));
    scene
        .lines
        .push(polylines(&parallels, Rgb(40, 120, 60), 1.1));
    // The frame at one visible point.
    let (u0, v0) = (TAU - 2.0, 0.45);
    let (p, su, sv) = s.point_and_partials(u0, v0);
    let n = cross3(su, sv);
    let len = 0.6;
    let mut lines = vec![
        arrow(p, unit(su, len), sv, Rgb(200, 30, 30), 3.0),
        arrow(p, unit(sv, len), su, Rgb(20, 130, 40), 3.0),
        arrow(p, unit(n, len), sv, Rgb(30, 60, 200), 3.0),
    ];
    scene.lines.append(&mut lines);
    scene.points.push(points(&[p], Rgb::BLACK, 4.0));
    let view = View {
        azimuth: 25.0,
        elevation: 20.0,
    };
    grid_png(&[own_panel(&scene, view, (460, 420))?], 1)
}

fn bilinear() -> Result<Output, String> {
    let c = [
        [0.0, 0.0, 0.0],
        [2.0, 0.0, 1.1],
        [0.0, 2.0, 1.1],
        [2.0, 2.0, 0.0],
    ];
    let s = BilinearPatch::new(c[0], c[1], c[2], c[3]);
    let n = 21;
    let t = tessellate_grid(&s, n, n).map_err(err)?;
    let mut scene = Scene::default();
    scene.surfaces.push(shaded(&t, FACE));
    scene.lines.push(polylines(
        &iso_lines(&t.positions, n, n, 2, 2),
        Rgb(30, 45, 70),
        0.9,
    ));
    let diagonal: Vec<[f64; 3]> = (0..=40)
        .map(|k| {
            let t = k as f64 / 40.0;
            s.point(t, t)
        })
        .collect();
    scene.lines.push(polyline(&diagonal, Rgb::ORANGE, 2.5));
    scene.points.push(points(&c, Rgb(200, 40, 40), 4.0));
    let view = View {
        azimuth: 55.0,
        elevation: 24.0,
    };
    grid_png(&[own_panel(&scene, view, (460, 380))?], 1)
}

fn bezier(points: &[[f64; 3]]) -> Result<BezierCurve<[f64; 3]>, String> {
    BezierCurve::new(points.to_vec()).map_err(err)
}

fn curve_points<C: ParametricCurve<Point = [f64; 3]>>(c: &C, n: usize) -> Vec<[f64; 3]> {
    let d = c.domain();
    (0..=n)
        .map(|k| c.point(d.denormalize(k as f64 / n as f64)))
        .collect()
}

fn coons() -> Result<Output, String> {
    let c0 = bezier(&[
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 1.3],
        [2.0, 0.0, -0.5],
        [3.0, 0.0, 0.2],
    ])?;
    let c1 = bezier(&[
        [0.0, 3.0, 0.4],
        [1.0, 3.0, -0.6],
        [2.0, 3.0, 1.0],
        [3.0, 3.0, 0.0],
    ])?;
    let d0 = bezier(&[[0.0, 0.0, 0.0], [-0.4, 1.5, 1.4], [0.0, 3.0, 0.4]])?;
    let d1 = bezier(&[
        [3.0, 0.0, 0.2],
        [3.3, 1.0, -0.8],
        [3.0, 2.0, 0.9],
        [3.0, 3.0, 0.0],
    ])?;
    let curves = [&c0, &c1, &d0, &d1].map(|c| curve_points(c, 64));
    let s = CoonsPatch::new(c0, c1, d0, d1, 1e-9).map_err(err)?;
    let n = 25;
    let t = tessellate_grid(&s, n, n).map_err(err)?;
    let mut scene = Scene::default();
    scene.surfaces.push(shaded(&t, Rgb(205, 210, 220)));
    scene.lines.push(polylines(
        &iso_lines(&t.positions, n, n, 3, 3),
        Rgb(110, 120, 140),
        0.8,
    ));
    for (k, c) in curves.iter().enumerate() {
        scene.lines.push(polyline(
            c,
            [Rgb::RED, Rgb::BLUE, Rgb::GREEN, Rgb::ORANGE][k],
            3.0,
        ));
    }
    let view = View {
        azimuth: 20.0,
        elevation: 48.0,
    };
    grid_png(&[own_panel(&scene, view, (480, 400))?], 1)
}

/// Heights of the bicubic control lattice.
const BICUBIC_Z: [[f64; 4]; 4] = [
    [0.0, 0.4, 0.4, 0.0],
    [0.3, 1.6, 1.0, 0.2],
    [0.2, 0.8, -0.6, 0.4],
    [0.0, 0.3, 0.5, 0.9],
];

fn bicubic_bezier() -> Result<Output, String> {
    let g: [[[f64; 3]; 4]; 4] =
        std::array::from_fn(|i| std::array::from_fn(|j| [i as f64, j as f64, BICUBIC_Z[i][j]]));
    let s = BezierSurface::bicubic(g);
    let n = 33;
    let t = tessellate_grid(&s, n, n).map_err(err)?;
    let mut scene = Scene::default();
    scene.surfaces.push(shaded(&t, FACE));
    scene.lines.push(polylines(
        &iso_lines(&t.positions, n, n, 4, 4),
        Rgb(60, 90, 130),
        0.7,
    ));
    let (lines, pts) = grid_net(s.control_points(), 4, 4, NET);
    scene.lines.push(lines);
    scene.points.push(pts);
    let view = View {
        azimuth: 30.0,
        elevation: 30.0,
    };
    grid_png(&[own_panel(&scene, view, (480, 400))?], 1)
}

/// Newell's teapot: the 32 bicubic Bezier patches of `teapot.obj` (OBJ free-form surfaces)
/// read by krpa-patch's `obj_freeform`, each tessellated on a 17 x 17 grid.
fn teapot() -> Result<Output, String> {
    let ff =
        krpa_patch::obj_freeform::parse_obj_freeform(include_str!("teapot.obj")).map_err(err)?;
    if ff.surfaces.len() != 32 {
        return Err(format!(
            "teapot.obj holds {} surfaces, not 32",
            ff.surfaces.len()
        ));
    }
    let mut scene = Scene::default();
    for s in &ff.surfaces {
        let krpa_patch::obj_freeform::FreeFormSurface::BSpline(s) = s else {
            return Err("teapot.obj: a rational patch".to_string());
        };
        let t = tessellate_grid(s, 17, 17).map_err(err)?;
        scene.surfaces.push(shaded(&t, FACE));
        scene.lines.push(polylines(
            &iso_lines(&t.positions, 17, 17, 16, 16),
            Rgb(60, 90, 130),
            0.6,
        ));
    }
    let view = View {
        azimuth: 35.0,
        elevation: 25.0,
    };
    grid_png(&[own_panel(&scene, view, (560, 380))?], 1)
}

/// Heights of the 4 x 5 B-spline control grid.
const BSPLINE_Z: [[f64; 5]; 4] = [
    [0.0, 0.3, 0.6, 0.3, 0.0],
    [0.4, 1.5, 0.2, 1.2, 0.3],
    [0.2, 0.9, -0.5, 1.4, 0.5],
    [0.0, 0.2, 0.6, 0.4, 0.8],
];

fn bspline_30x40() -> Result<Output, String> {
    let mut pts = Vec::new();
    for (i, row) in BSPLINE_Z.iter().enumerate() {
        for (j, &z) in row.iter().enumerate() {
            pts.push([i as f64, j as f64, z]);
        }
    }
    let s = BSplineSurface::clamped_uniform(pts, 4, 5, 3, 3).map_err(err)?;
    let t = tessellate_grid(&s, 30, 40).map_err(err)?;
    let (net, net_pts) = grid_net(s.control_points(), 4, 5, Rgb(200, 40, 40));
    let mut wire = Scene::default();
    wire.surfaces.push(shaded(&t, Rgb(232, 236, 244)));
    wire.lines.push(polylines(
        &iso_lines(&t.positions, 30, 40, 1, 1),
        Rgb(40, 60, 100),
        0.7,
    ));
    wire.lines.push(net.clone());
    wire.points.push(net_pts.clone());
    let mut solid = Scene::default();
    solid.surfaces.push(shaded(&t, FACE));
    solid.lines.push(net);
    solid.points.push(net_pts);
    let frame = common_frame(&[wire.clone(), solid.clone()])?;
    let view = View {
        azimuth: 35.0,
        elevation: 32.0,
    };
    let imgs = [
        panel(&wire, frame, view, (420, 360))?,
        panel(&solid, frame, view, (420, 360))?,
    ];
    grid_png(&imgs, 2)
}

fn nurbs() -> Result<Output, String> {
    let torus = nurbs_torus([0.0; 3], 2.0, 0.7).map_err(err)?;
    let profile = NurbsCurve::new(
        vec![
            [0.7, 0.0, 0.0],
            [1.5, 0.0, 0.2],
            [1.4, 0.0, 1.1],
            [0.4, 0.0, 1.5],
            [0.6, 0.0, 2.3],
            [1.0, 0.0, 2.6],
        ],
        vec![1.0; 6],
        KnotVector::clamped_uniform(6, 3).map_err(err)?,
    )
    .map_err(err)?;
    let vase = nurbs_revolve(&profile, [0.0; 3], [0.0, 0.0, 1.0], TAU).map_err(err)?;
    let mut imgs = Vec::new();
    for (s, view) in [
        (
            &torus,
            View {
                azimuth: 20.0,
                elevation: 40.0,
            },
        ),
        (
            &vase,
            View {
                azimuth: 20.0,
                elevation: 22.0,
            },
        ),
    ] {
        let t = tessellate_grid(s, 65, 33).map_err(err)?;
        let (nu, nv) = s.grid_size();
        let mut scene = Scene::default();
        scene.surfaces.push(shaded(&t, FACE));
        let (lines, pts) = grid_net(&s.control_points(), nu, nv, NET);
        scene.lines.push(lines);
        scene.points.push(pts);
        imgs.push(own_panel(&scene, view, (400, 380))?);
    }
    grid_png(&imgs, 2)
}

/// The lattice lines of a free-form deformation with `dims` points per direction.
fn lattice_lines(ffd: &FreeFormDeformation<[f64; 3]>, color: Rgb) -> Lines {
    let [a, b, c] = ffd.degrees().map(|d| d + 1);
    let mut segments = Vec::new();
    for i in 0..a {
        for j in 0..b {
            for k in 0..c {
                let Some(p) = ffd.lattice_point(i, j, k) else {
                    continue;
                };
                for q in [
                    ffd.lattice_point(i + 1, j, k),
                    ffd.lattice_point(i, j + 1, k),
                    ffd.lattice_point(i, j, k + 1),
                ]
                .into_iter()
                .flatten()
                {
                    segments.push([up(p), up(q)]);
                }
            }
        }
    }
    Lines {
        segments,
        color,
        width: 1.2,
    }
}

fn lattice_points(ffd: &FreeFormDeformation<[f64; 3]>) -> Vec<[f64; 3]> {
    let [a, b, c] = ffd.degrees().map(|d| d + 1);
    let mut out = Vec::new();
    for i in 0..a {
        for j in 0..b {
            for k in 0..c {
                out.extend(ffd.lattice_point(i, j, k));
            }
        }
    }
    out
}

fn ffd() -> Result<Output, String> {
    let bar = Ellipsoid::new([0.0; 3], [2.0, 0.55, 0.55]).map_err(err)?;
    let mut t = tessellate_grid(&bar, 97, 33).map_err(err)?;
    t.weld(1e-9).map_err(err)?;
    let mut ffd = FreeFormDeformation::new(
        [-2.1, -0.7, -0.7],
        [[4.2, 0.0, 0.0], [0.0, 1.4, 0.0], [0.0, 0.0, 1.4]],
        [3, 1, 1],
    )
    .map_err(err)?;
    let rest = ffd.clone();
    // Lift the two middle slabs, twist the right end.
    for i in 1..3 {
        for j in 0..2 {
            for k in 0..2 {
                ffd.move_lattice_point(i, j, k, [0.0, 0.0, 1.1])
                    .map_err(err)?;
            }
        }
    }
    for (j, k, d) in [
        (0, 0, [0.0, 0.0, -0.5]),
        (1, 0, [0.0, -0.5, 0.0]),
        (1, 1, [0.0, 0.0, 0.5]),
        (0, 1, [0.0, 0.5, 0.0]),
    ] {
        ffd.move_lattice_point(3, j, k, d).map_err(err)?;
    }
    let deformed = ffd.deformed(&t.positions);
    let mut scenes = Vec::new();
    for (pos, lattice, color) in [
        (&t.positions, &rest, FACE),
        (&deformed, &ffd, Rgb(200, 150, 90)),
    ] {
        let mut scene = Scene::default();
        let s = Surface {
            positions: pos.iter().map(|&p| up(p)).collect(),
            normals: None,
            triangles: t.triangles.clone(),
            color,
            back_color: color.mix(Rgb(200, 120, 60), 0.6),
        };
        scene.surfaces.push(s.smooth());
        scene.lines.push(lattice_lines(lattice, NET));
        scene
            .points
            .push(points(&lattice_points(lattice), NET, 2.8));
        scenes.push(scene);
    }
    let frame = common_frame(&scenes)?;
    let view = View {
        azimuth: 20.0,
        elevation: 25.0,
    };
    let imgs = scenes
        .iter()
        .map(|s| panel(s, frame, view, (440, 340)))
        .collect::<Result<Vec<_>, _>>()?;
    grid_png(&imgs, 2)
}

/// The parametric surface figures.
pub fn figures() -> Vec<Figure> {
    vec![
        Figure {
            stem: "teapot",
            title: "Newell's teapot: 32 bicubic Bezier patches",
            caption: "Martin Newell's 1975 teapot, the published 306 control points and 32 patches, stored in the repository as OBJ free-form surfaces (cstype bezier, deg 3 3) and read by krpa-patch's obj_freeform into B-spline surfaces; each patch tessellated on a 17 x 17 grid (tessellate_grid) and shaded, patch boundaries drawn. The lid and bottom patches have a degenerate edge (one point repeated), where their normals come from a nudged parameter.",
            draw: teapot,
        },
        Figure {
            stem: "sphere_frame",
            title: "A parametric sphere with iso-parametric curves and a UV frame with its normal",
            caption: "krpa-patch's Sphere, S(u, v) = (cos v cos u, cos v sin u, sin v), tessellated by tessellate_grid and shaded; red curves of constant u (meridians, every 30 degrees) and green curves of constant v (parallels, every 15 degrees), all evaluated by ParametricSurface::point. At one point the partials from point_and_partials: S_u (red arrow, along the parallel), S_v (green, along the meridian) and the normal n = S_u x S_v (blue), each drawn at length 0.6.",
            draw: sphere_frame,
        },
        Figure {
            stem: "bilinear_patch",
            title: "A bilinear patch",
            caption: "krpa-patch's BilinearPatch through four corner points (red) that do not lie in a plane: S(u, v) = (1-u)(1-v) P00 + u(1-v) P10 + (1-u)v P01 + uv P11, tessellated on a 21 x 21 grid. Its iso-parametric lines (every second drawn) are straight: the patch is a doubly ruled hyperbolic paraboloid, curved although every iso-parametric line is straight: its diagonal u = v (orange) is a parabola.",
            draw: bilinear,
        },
        Figure {
            stem: "coons_patch",
            title: "A Coons patch from four curves",
            caption: "krpa-patch's bilinearly blended CoonsPatch filling four Bezier boundary curves that meet at the corners (bottom red and top blue, cubic; left green, quadratic; right orange, cubic): the sum of the two ruled surfaces between opposite curves minus the bilinear patch of the corners. The grey iso-parametric lines of the tessellation run from curve to curve.",
            draw: coons,
        },
        Figure {
            stem: "bicubic_bezier",
            title: "A bicubic Bezier patch with its control lattice",
            caption: "krpa-patch's BezierSurface::bicubic from a 4 x 4 control lattice (dark lines and points) over a square, tessellated on a 33 x 33 grid: the patch interpolates the four corner control points, is tangent to the lattice there, and lies in the convex hull of the sixteen points.",
            draw: bicubic_bezier,
        },
        Figure {
            stem: "bspline_30x40",
            title: "A B-spline patch of 4x5 control points sampled 30x40",
            caption: "The lecture's example: BSplineSurface::clamped_uniform of degree 3 x 3 on a 4 x 5 control grid (red), sampled by tessellate_grid at 30 x 40 parameter values. Left the wireframe of the 30 x 40 sample grid, right the shaded surface; both with the control net. With 4 points in u the u direction is a single Bezier span; the 5 points in v give two spans joined C2.",
            draw: bspline_30x40,
        },
        Figure {
            stem: "nurbs_surface",
            title: "A NURBS surface",
            caption: "Two exact NURBS surfaces of krpa-patch with their control nets (dark): the torus of nurbs_torus (the 9-point circle swept around the 9-point circle, 9 x 9 rational biquadratic control points, weights 1, 1/sqrt 2 and 1/2), and a vase made by nurbs_revolve from a cubic profile curve of six points (9 x 6 control points). Both are exact surfaces of revolution, which polynomial B-splines cannot be; the vase is open at the top, showing its tan inside.",
            draw: nurbs,
        },
        Figure {
            stem: "ffd",
            title: "A Bezier-volume deformation",
            caption: "Sederberg-Parry free-form deformation with krpa-patch's FreeFormDeformation: a Bezier volume of degree 3 x 1 x 1 (a 4 x 2 x 2 lattice, dark) around an ellipsoidal bar (the Ellipsoid, tessellated and welded). Left the rest lattice, which maps every point to itself; right the same mesh after moving the two middle slabs of lattice points up and twisting the right end slab: deformed maps each vertex through the trivariate Bernstein polynomial, bending and twisting the bar smoothly.",
            draw: ffd,
        },
    ]
}
