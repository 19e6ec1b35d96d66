//! Mesh figures, as PNG through the z-buffer renderer.

use krpa_mesh::obj::ObjData;
use krpa_mesh::tags::EdgeCrease;
use krpa_render::mesh::{MeshStyle, control_net, mesh_scene};
use krpa_render::{Camera, Image, RenderOptions, Rgb, Scene, View};
use krpa_scheme::SchemeKind;

// Panels of one figure share their scale: they are fitted to one frame.
use super::view3d::{cross3, dot3, panel, sub3};
use super::{Figure, Output};
use crate::engine;

/// The unit cube as six quads, counter-clockwise seen from outside.
pub fn cube() -> ObjData {
    let positions = vec![
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [1.0, 1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
        [1.0, -1.0, 1.0],
        [1.0, 1.0, 1.0],
        [-1.0, 1.0, 1.0],
    ];
    let faces = [
        [0, 3, 2, 1],
        [4, 5, 6, 7],
        [0, 1, 5, 4],
        [1, 2, 6, 5],
        [2, 3, 7, 6],
        [3, 0, 4, 7],
    ];
    ObjData {
        positions,
        face_sizes: vec![4; 6],
        face_vertices: faces.iter().flatten().copied().collect(),
        ..Default::default()
    }
}

/// The cube with its top four edges creased at sharpness 1, 2, 3 and infinite.
fn creased_cube() -> ObjData {
    let mut d = cube();
    for (v0, v1, s) in [(4, 5, 1.0), (5, 6, 2.0), (6, 7, 3.0), (7, 4, 10.0)] {
        d.tags.creases.push(EdgeCrease {
            v0,
            v1,
            sharpness: s,
        });
    }
    // Rotate so the creased face looks at the camera.
    for p in &mut d.positions {
        *p = [p[0], p[2], -p[1]];
    }
    d
}

/// A regular tetrahedron.
fn tetrahedron() -> ObjData {
    ObjData {
        positions: vec![
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ],
        face_sizes: vec![3; 4],
        face_vertices: vec![0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2],
        ..Default::default()
    }
}

/// The cube with its top face (y = 1) pulled out into a narrower block: ten quads.
fn extruded_cube() -> ObjData {
    let mut d = cube();
    // Face 4 is [2, 3, 7, 6], the top; its copy 8..12 sits higher and half as wide.
    let top = [2u32, 3, 7, 6];
    for &v in &top {
        let p = d.positions[v as usize];
        d.positions.push([0.5 * p[0], 2.2, 0.5 * p[2]]);
    }
    let mut faces: Vec<u32> = d.face_vertices[..16].to_vec();
    faces.extend_from_slice(&d.face_vertices[20..24]);
    for k in 0..4 {
        let (a, b) = (top[k], top[(k + 1) % 4]);
        faces.extend([a, b, 8 + (k as u32 + 1) % 4, 8 + k as u32]);
    }
    faces.extend([8, 9, 10, 11]);
    d.face_sizes = vec![4; faces.len() / 4];
    d.face_vertices = faces;
    d
}

/// An octahedron stretched along y: eight triangles, counter-clockwise from outside.
fn octahedron() -> ObjData {
    let positions = vec![
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.6, 0.0],
        [0.0, -1.6, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    let mut face_vertices = Vec::new();
    for x in [0u32, 1] {
        for y in [2u32, 3] {
            for z in [4u32, 5] {
                // Orient outwards: the normal must point away from the centre.
                let (a, b, c) = (
                    positions[x as usize],
                    positions[y as usize],
                    positions[z as usize],
                );
                let n = cross3(sub3(b, a), sub3(c, a));
                let centroid = [a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]];
                if dot3(n, centroid) > 0.0 {
                    face_vertices.extend([x, y, z]);
                } else {
                    face_vertices.extend([x, z, y]);
                }
            }
        }
    }
    ObjData {
        positions,
        face_sizes: vec![3; 8],
        face_vertices,
        ..Default::default()
    }
}

/// An open 4x4 grid of quads with a raised middle: a mesh with a boundary.
fn open_grid() -> ObjData {
    let n = 4usize;
    let mut positions = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, z) = (i as f64 - 2.0, j as f64 - 2.0);
            let y = 1.2 * (-(x * x + z * z) / 2.0).exp();
            positions.push([x * 0.5, y, z * 0.5]);
        }
    }
    let mut face_vertices = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = (j * (n + 1) + i) as u32;
            let s = (n + 1) as u32;
            face_vertices.extend([a, a + s, a + s + 1, a + 1]);
        }
    }
    ObjData {
        positions,
        face_sizes: vec![4; n * n],
        face_vertices,
        ..Default::default()
    }
}

fn shot(d: &ObjData, view: View) -> Result<Image, String> {
    let style = MeshStyle {
        wireframe: Some((Rgb(30, 40, 60), 1.2)),
        ..Default::default()
    };
    let scene = mesh_scene(d, &style).map_err(|e| e.to_string())?;
    let bounds = scene.bounds().ok_or("empty mesh")?;
    let opts = RenderOptions {
        width: 360,
        height: 300,
        ..Default::default()
    };
    let cam = Camera::fit(bounds, view, true, 1.2).map_err(|e| e.to_string())?;
    krpa_render::render(&scene, &cam, &opts).map_err(|e| e.to_string())
}

fn control_meshes() -> Result<Output, String> {
    let iso = View::ISO;
    let imgs = [
        shot(&cube(), iso)?,
        shot(
            &creased_cube(),
            View {
                azimuth: 20.0,
                elevation: 30.0,
            },
        )?,
        shot(
            &tetrahedron(),
            View {
                azimuth: 15.0,
                elevation: 20.0,
            },
        )?,
        shot(
            &open_grid(),
            View {
                azimuth: 30.0,
                elevation: 35.0,
            },
        )?,
    ];
    let g = Image::grid(&imgs, 4, 8, Rgb::WHITE).map_err(|e| e.to_string())?;
    g.to_png().map(Output::Png).map_err(|e| e.to_string())
}

/// `d` refined `levels` times by `scheme` with the options of its tags (edge-only
/// boundary and uniform creasing by default); with `limit`, the limit positions of the last
/// level.
fn refined(d: &ObjData, scheme: SchemeKind, levels: u32, limit: bool) -> Result<ObjData, String> {
    let job = engine::Job {
        limit,
        ..engine::Job::new(scheme, engine::options(&d.tags, None, None), levels)
    };
    engine::subdivide(d, "figure", &job, || {})
        .map(|s| s.data)
        .map_err(|e| match e {
            crate::CliError::BadInput(m) | crate::CliError::Internal(m) => m,
        })
}

/// Each quad of `d` split along its first diagonal into two triangles.
fn triangulated(d: &ObjData) -> ObjData {
    let mut face_vertices = Vec::new();
    let mut at = 0usize;
    for &n in &d.face_sizes {
        let f = &d.face_vertices[at..at + n as usize];
        at += n as usize;
        for k in 2..f.len() {
            face_vertices.extend([f[0], f[k - 1], f[k]]);
        }
    }
    ObjData {
        positions: d.positions.clone(),
        face_sizes: vec![3; face_vertices.len() / 3],
        face_vertices,
        tags: d.tags.clone(),
        ..Default::default()
    }
}

/// The smooth shaded surface of `d`, without wireframe or crease highlights.
fn smooth_scene(d: &ObjData) -> Result<Scene, String> {
    let style = MeshStyle {
        smooth: true,
        creases: false,
        ..Default::default()
    };
    mesh_scene(d, &style).map_err(|e| e.to_string())
}

/// Adds the control net of `cage` (thin dark lines and points) to `scene`.
fn with_cage(mut scene: Scene, cage: &ObjData) -> Scene {
    let (mut lines, mut points) = control_net(cage, Rgb(40, 50, 70));
    lines.width = 1.0;
    points.radius = 2.2;
    scene.lines.push(lines);
    scene.points.push(points);
    scene
}

fn grid_png(imgs: &[Image], cols: usize) -> Result<Output, String> {
    Image::grid(imgs, cols, 8, Rgb::WHITE)
        .and_then(|g| g.to_png())
        .map(Output::Png)
        .map_err(|e| e.to_string())
}

const CUBE_FRAME: ([f64; 3], [f64; 3]) = ([-1.0; 3], [1.0; 3]);
const CUBE_VIEW: View = View {
    azimuth: 35.0,
    elevation: 25.0,
};

fn cube_catmull_clark() -> Result<Output, String> {
    let cube = cube();
    let mut imgs = Vec::new();
    for levels in [1, 2, 3, 5] {
        let d = refined(&cube, SchemeKind::CatmullClark, levels, false)?;
        let style = MeshStyle {
            creases: false,
            // Up to level 3 the faces are large enough to show their edges.
            wireframe: (levels <= 3).then_some((Rgb(30, 40, 60), 1.0)),
            smooth: levels > 3,
            ..Default::default()
        };
        let mut scene = mesh_scene(&d, &style).map_err(|e| e.to_string())?;
        let (mut cage, _) = control_net(&cube, Rgb(150, 160, 175));
        cage.width = 1.0;
        scene.lines.push(cage);
        imgs.push(panel(&scene, CUBE_FRAME, CUBE_VIEW, (260, 240))?);
    }
    grid_png(&imgs, 4)
}

fn catmull_clark_triangles_loop() -> Result<Output, String> {
    let cube = cube();
    let tri = triangulated(&cube);
    let panels = [
        (&cube, SchemeKind::CatmullClark),
        (&tri, SchemeKind::CatmullClark),
        (&tri, SchemeKind::Loop),
    ];
    let mut imgs = Vec::new();
    for (cage, scheme) in panels {
        let d = refined(cage, scheme, 4, false)?;
        let scene = with_cage(smooth_scene(&d)?, cage);
        imgs.push(panel(&scene, CUBE_FRAME, CUBE_VIEW, (300, 280))?);
    }
    grid_png(&imgs, 3)
}

/// The cube with the loop of four edges around its top face creased at `sharpness`.
fn cube_with_crease_loop(sharpness: f64) -> ObjData {
    let mut d = cube();
    if sharpness > 0.0 {
        for (v0, v1) in [(4, 5), (5, 6), (6, 7), (7, 4)] {
            d.tags.creases.push(EdgeCrease { v0, v1, sharpness });
        }
    }
    // Turn the creased face (z = 1) up.
    for p in &mut d.positions {
        *p = [p[0], p[2], -p[1]];
    }
    d
}

fn sharp_edges() -> Result<Output, String> {
    let mut scenes = Vec::new();
    for s in [0.0, 1.0, 2.0, 3.0, 10.0] {
        let cage = cube_with_crease_loop(s);
        scenes.push(smooth_scene(&refined(
            &cage,
            SchemeKind::CatmullClark,
            4,
            false,
        )?)?);
    }
    // One frame for all five, so that their sizes compare.
    let frame = scenes
        .iter()
        .filter_map(Scene::bounds)
        .reduce(|(a, b), (c, d)| {
            (
                [a[0].min(c[0]), a[1].min(c[1]), a[2].min(c[2])],
                [b[0].max(d[0]), b[1].max(d[1]), b[2].max(d[2])],
            )
        })
        .ok_or("empty scenes")?;
    let view = View {
        azimuth: 30.0,
        elevation: 28.0,
    };
    let imgs = scenes
        .iter()
        .map(|sc| panel(sc, frame, view, (220, 220)))
        .collect::<Result<Vec<_>, _>>()?;
    grid_png(&imgs, 5)
}

fn limit_surface() -> Result<Output, String> {
    let panels = [
        (extruded_cube(), SchemeKind::CatmullClark, CUBE_VIEW),
        (
            open_grid(),
            SchemeKind::CatmullClark,
            View {
                azimuth: 30.0,
                elevation: 35.0,
            },
        ),
        (
            octahedron(),
            SchemeKind::Loop,
            View {
                azimuth: 25.0,
                elevation: 20.0,
            },
        ),
    ];
    let mut imgs = Vec::new();
    for (cage, scheme, view) in panels {
        let d = refined(&cage, scheme, 3, true)?;
        let scene = with_cage(smooth_scene(&d)?, &cage);
        let frame = scene.bounds().ok_or("empty scene")?;
        imgs.push(panel(&scene, frame, view, (300, 280))?);
    }
    grid_png(&imgs, 3)
}

/// `d` refined `levels` times by one of krpa-subdiv's own-split schemes.
fn refined_own(d: &ObjData, scheme: crate::Scheme, levels: u32) -> Result<ObjData, String> {
    let own = crate::own::own(scheme).ok_or("not an own-split scheme")?;
    crate::own::subdivide(
        d,
        "figure",
        own,
        levels,
        krpa_subdiv::DEFAULT_MEMORY_BUDGET,
        false,
        false,
        (None, None, None),
    )
    .map(|s| s.data)
    .map_err(|e| match e {
        crate::CliError::BadInput(m) | crate::CliError::Internal(m) => m,
    })
}

/// Flat faces with their edges when `wire`, else shaded smooth; the cage in light grey.
fn steps_panel(d: &ObjData, cage: &ObjData, wire: bool) -> Result<Image, String> {
    let style = MeshStyle {
        creases: false,
        wireframe: wire.then_some((Rgb(30, 40, 60), 1.0)),
        smooth: !wire,
        ..Default::default()
    };
    let mut scene = mesh_scene(d, &style).map_err(|e| e.to_string())?;
    let (mut lines, _) = control_net(cage, Rgb(150, 160, 175));
    lines.width = 1.0;
    scene.lines.push(lines);
    panel(&scene, CUBE_FRAME, CUBE_VIEW, (260, 240))
}

fn cube_doo_sabin() -> Result<Output, String> {
    let cube = cube();
    let mut imgs = Vec::new();
    for levels in [1, 2, 3, 5] {
        let d = refined_own(&cube, crate::Scheme::DooSabin, levels)?;
        imgs.push(steps_panel(&d, &cube, levels <= 3)?);
    }
    grid_png(&imgs, 4)
}

fn four_schemes() -> Result<Output, String> {
    let cube = cube();
    let tri = triangulated(&cube);
    let panels = [
        refined(&tri, SchemeKind::Loop, 4, false)?,
        refined_own(&tri, crate::Scheme::Butterfly, 4)?,
        refined(&cube, SchemeKind::CatmullClark, 4, false)?,
        refined_own(&cube, crate::Scheme::DooSabin, 4)?,
    ];
    let mut scenes = Vec::new();
    for (d, cage) in panels.iter().zip([&tri, &tri, &cube, &cube]) {
        scenes.push(with_cage(smooth_scene(d)?, cage));
    }
    // One frame for all four, large enough for the interpolating butterfly, which bulges
    // outside the cube between its corners.
    let mut frame = CUBE_FRAME;
    for b in scenes.iter().filter_map(|s| s.bounds()) {
        for k in 0..3 {
            frame.0[k] = frame.0[k].min(b.0[k]);
            frame.1[k] = frame.1[k].max(b.1[k]);
        }
    }
    let mut imgs = Vec::new();
    for scene in &scenes {
        imgs.push(panel(scene, frame, CUBE_VIEW, (260, 240))?);
    }
    grid_png(&imgs, 4)
}

fn sqrt3_mid_edge() -> Result<Output, String> {
    let cube = cube();
    let tri = triangulated(&cube);
    let mut imgs = Vec::new();
    for levels in [1, 2, 4] {
        let d = refined_own(&tri, crate::Scheme::Sqrt3, levels)?;
        imgs.push(steps_panel(&d, &tri, levels <= 2)?);
    }
    for levels in [1, 2, 4] {
        let d = refined_own(&cube, crate::Scheme::MidEdge, levels)?;
        imgs.push(steps_panel(&d, &cube, levels <= 2)?);
    }
    grid_png(&imgs, 3)
}

fn kobbelt_grid() -> Result<Output, String> {
    let grid = open_grid();
    let view = View {
        azimuth: 30.0,
        elevation: 35.0,
    };
    let frame = ([-1.2, -0.1, -1.2], [1.2, 1.3, 1.2]);
    let mut imgs = Vec::new();
    for levels in [1, 2, 4] {
        let d = refined_own(&grid, crate::Scheme::Kobbelt, levels)?;
        let style = MeshStyle {
            creases: false,
            wireframe: (levels <= 2).then_some((Rgb(30, 40, 60), 1.0)),
            smooth: levels > 2,
            ..Default::default()
        };
        let scene = with_cage(mesh_scene(&d, &style).map_err(|e| e.to_string())?, &grid);
        imgs.push(panel(&scene, frame, view, (300, 260))?);
    }
    grid_png(&imgs, 3)
}

/// The mesh figures.
/// The cube with a UV square per face (24 texture coordinates: every edge is a seam),
/// refined five times with its UVs under `mode`, drawn with an 8 x 8 checkerboard looked
/// up at each refined quad's UV centroid (two surfaces, one per colour).
fn checkered_cube(mode: krpa_scheme::FVarLinearInterpolation) -> Result<Scene, String> {
    let mut cube = cube();
    let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    cube.texcoords = (0..cube.num_faces()).flat_map(|_| square).collect();
    cube.face_texcoords = Some((0..cube.face_vertices.len() as u32).collect());
    let job = engine::Job {
        fvar_mode: Some(mode),
        ..engine::Job::new(
            SchemeKind::CatmullClark,
            engine::options(&cube.tags, None, None),
            5,
        )
    };
    let d = engine::subdivide(&cube, "figure", &job, || {})
        .map_err(|e| match e {
            crate::CliError::BadInput(m) | crate::CliError::Internal(m) => m,
        })?
        .data;
    let uv_idx = d.face_texcoords.as_ref().ok_or("no UVs came back")?;
    let checks = 8.0; // not a weight: checkerboard squares per side
    let mut parts: [(Vec<u32>, Vec<u32>); 2] = Default::default();
    let mut at = 0usize;
    for &n in &d.face_sizes {
        let corners = at..at + n as usize;
        at += n as usize;
        let (mut u, mut v) = (0.0, 0.0);
        for k in corners.clone() {
            let t = d.texcoords[uv_idx[k] as usize];
            u += t[0] / f64::from(n);
            v += t[1] / f64::from(n);
        }
        let dark = ((u * checks).floor() + (v * checks).floor()) as i64 % 2 == 0;
        let part = &mut parts[usize::from(dark)];
        part.0.push(n);
        part.1.extend_from_slice(&d.face_vertices[corners]);
    }
    let mut scene = Scene::default();
    for ((sizes, corners), color) in parts.iter().zip([Rgb(235, 225, 200), Rgb(50, 60, 90)]) {
        let s = krpa_render::Surface::from_polygons(d.positions.clone(), sizes, corners, color)
            .map_err(|e| e.to_string())?;
        scene.surfaces.push(s.smooth());
    }
    Ok(scene)
}

fn textured_seams() -> Result<Output, String> {
    use krpa_scheme::FVarLinearInterpolation as Mode;
    let mut imgs = Vec::new();
    for mode in [Mode::None, Mode::All] {
        // The same geometry in both: each fitted tightly to its own points.
        imgs.push(super::view3d::own_panel(
            &checkered_cube(mode)?,
            CUBE_VIEW,
            (360, 340),
        )?);
    }
    grid_png(&imgs, 2)
}

pub fn figures() -> Vec<Figure> {
    vec![
        Figure {
            stem: "textured_seams",
            title: "Texture coordinates with seams under two face-varying modes",
            caption: "The cube with its own UV square on each face (so every edge is a UV seam), five Catmull-Clark steps, the UVs refined as a face-varying channel by krpa-subdiv's FVarRefiner (equal to OpenSubdiv) and shown by an 8 x 8 checkerboard looked up at each small quad's UV centroid. Left, mode none (OpenSubdiv's LINEAR_NONE): the UVs are smoothed like the positions, with the seams as smooth boundaries and the UV corners not kept, so each face's UV square is pulled in at its corners and the checkerboard is bent and torn near the cube's corners. Right, mode all (LINEAR_ALL): the UVs are interpolated linearly, and the checks stay in straight rows up to the seams.",
            draw: textured_seams,
        },
        Figure {
            stem: "control_meshes",
            title: "The control meshes of the subdivision figures",
            caption: "The built-in coarse meshes the subdivision figures start from, rendered by krpa-render's z-buffer rasteriser (perspective camera, Lambert plus hemispheric light, wireframe): the cube; the cube with four edges creased at sharpness 1, 2, 3 (red, wider with sharpness) and infinite (dark red); a tetrahedron; an open grid with a boundary.",
            draw: control_meshes,
        },
        Figure {
            stem: "cube_catmull_clark",
            title: "The cube after 1, 2, 3 and 5 steps of Catmull-Clark",
            caption: "krpa-subdiv's Catmull-Clark refinement (equal to OpenSubdiv) of the cube, one camera for all four, the cube drawn light grey: after 1, 2 and 3 steps with the quads drawn flat, after 5 steps (6144 quads) shaded smooth. The surface shrinks towards the limit surface, which touches each face of the cube at its centre.",
            draw: cube_catmull_clark,
        },
        Figure {
            stem: "catmull_clark_triangles_loop",
            title: "Catmull-Clark, Catmull-Clark after triangulation, and Loop",
            caption: "Four steps on the cube (control net drawn dark): Catmull-Clark on its six quads; Catmull-Clark on the same cube cut into twelve triangles, where the triangles' extraordinary face points leave a lumpy, asymmetric surface; Loop on those twelve triangles, smooth but shaped by the valences of the triangulation (4 and 5, not 3).",
            draw: catmull_clark_triangles_loop,
        },
        Figure {
            stem: "sharp_edges",
            title: "Sharp edges of sharpness 0, 1, 2, 3 and infinite",
            caption: "The cube with the loop of four edges around its top face tagged with sharpness 0, 1, 2, 3 and infinite (10), four Catmull-Clark steps with uniform sharpness decay: a semi-sharp edge of sharpness s is subdivided with the sharp rules for s steps and smoothly after that, so the rounded rim narrows as s grows; the infinitely sharp loop stays a crease at the limit, and the edges below it stay smooth.",
            draw: sharp_edges,
        },
        Figure {
            stem: "limit_surface",
            title: "A control mesh with its limit surface",
            caption: "Control nets (dark lines and points) and the limit surface evaluated at the vertices of three refinement levels (krpa-subdiv's limit masks, equal to OpenSubdiv's), shaded smooth: a cube with its top pulled out into a narrower block (ten quads) under Catmull-Clark, the open grid under Catmull-Clark with edge-only boundary interpolation (the boundary curve is the cubic B-spline of the boundary control points), a stretched octahedron under Loop. The limit surface lies inside the control net and does not pass through its points.",
            draw: limit_surface,
        },
        Figure {
            stem: "cube_doo_sabin",
            title: "The cube after 1, 2, 3 and 5 steps of Doo-Sabin",
            caption: "krpa-subdiv's Doo-Sabin refinement (equal to CGAL's) of the cube, the cube drawn light grey: every corner of every face becomes a vertex (9/16, 3/16, 3/16, 1/16 of the quad's corners), and each old face, edge and vertex becomes a face, so after one step the cube's corners are cut off into triangles and its edges into quads; after 5 steps shaded smooth. The limit is the biquadratic B-spline surface away from the eight triangles.",
            draw: cube_doo_sabin,
        },
        Figure {
            stem: "four_schemes",
            title: "Loop, butterfly, Catmull-Clark and Doo-Sabin side by side",
            caption: "Four steps of four schemes, control net drawn dark: Loop and the modified butterfly on the cube cut into twelve triangles, Catmull-Clark and Doo-Sabin on its six quads. The butterfly is interpolating: its surface passes through the cube's corners and bulges between them, where the approximating schemes shrink inside the net.",
            draw: four_schemes,
        },
        Figure {
            stem: "sqrt3_mid_edge",
            title: "sqrt(3) and mid-edge steps",
            caption: "Top: Kobbelt's sqrt(3) scheme on the triangulated cube after 1, 2 and 4 steps (each step inserts face centroids and flips the old edges, so the faces triple and the triangles turn by 30 degrees). Bottom: Peters and Reif's mid-edge scheme on the cube after 1, 2 and 4 steps (each step joins the edge midpoints: the cube becomes a cuboctahedron, then every vertex has valence 4).",
            draw: sqrt3_mid_edge,
        },
        Figure {
            stem: "kobbelt_grid",
            title: "Kobbelt's interpolatory quad scheme on an open grid",
            caption: "The open 4 x 4 grid with a raised middle (control net dark) after 1, 2 and 4 steps of Kobbelt's scheme: every old point stays, edge and face points come from the four-point rule (-1, 9, 9, -1) / 16 along the grid lines, with the linear extrapolation 2 a - b where a line ends, so the surface passes through the net and its boundary is the four-point curve of the boundary points.",
            draw: kobbelt_grid,
        },
    ]
}
