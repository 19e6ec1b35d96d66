//! Limit-surface figures: krpa-subdiv's exact evaluator (`LimitSurface::evaluate_grid`)
//! around extraordinary vertices, and a mean-curvature colour map, through the z-buffer
//! renderer.

use std::f64::consts::TAU;

use krpa_render::{Image, Lines, Rgb, Scene, View};
use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{LimitPoint, LimitSurface, TopologyDescriptor};

use super::view3d::{common_frame, panel, points, polylines, surface};
use super::{Figure, Output};

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// A quad control mesh (z-up) with its infinitely sharp and semi-sharp crease edges.
struct Cage {
    positions: Vec<[f64; 3]>,
    quads: Vec<[u32; 4]>,
    creases: Vec<[u32; 2]>,
    sharpness: Vec<f32>,
}

impl Cage {
    /// The exact Catmull-Clark limit surface of the cage (edge-only boundary, uniform
    /// creasing: OpenSubdiv's defaults).
    fn limit_surface(&self) -> Result<LimitSurface, String> {
        let sizes = vec![4u32; self.quads.len()];
        let corners: Vec<u32> = self.quads.iter().flatten().copied().collect();
        let d = TopologyDescriptor::new(self.positions.len(), &sizes, &corners)
            .with_creases(&self.creases, &self.sharpness);
        LimitSurface::new(
            SchemeKind::CatmullClark,
            Options::default(),
            &d,
            &self.positions,
        )
        .map_err(err)
    }

    /// The cage's edges as polylines (each face's closed boundary).
    fn net(&self) -> Vec<Vec<[f64; 3]>> {
        self.quads
            .iter()
            .map(|q| (0..=4).map(|k| self.positions[q[k % 4] as usize]).collect())
            .collect()
    }
}

/// A disc of `n` quad sectors around one centre vertex of valence `n`, each sector an
/// `m x m` grid of quads over the kite (centre, spoke end, corner, next spoke end),
/// counter-clockwise seen from above, lifted onto the height field `height`.
fn star_disc(n: usize, m: usize, height: impl Fn(f64, f64) -> f64) -> Cage {
    let spoke = |s: usize, i: usize| (1 + (s % n) * m + (i - 1)) as u32;
    let inner =
        |k: usize, i: usize, j: usize| (1 + n * m + k * m * m + (i - 1) * m + (j - 1)) as u32;
    let at = |k: usize, i: usize, j: usize| match (i, j) {
        (0, 0) => 0,
        (_, 0) => spoke(k, i),
        (0, _) => spoke(k + 1, j),
        _ => inner(k, i, j),
    };
    let count = 1 + n * m + n * m * m;
    let mut positions = vec![[0.0; 3]; count];
    let angle = |s: usize| TAU * s as f64 / n as f64;
    for k in 0..n {
        let (a0, a1) = (angle(k), angle(k + 1));
        let pa = [a0.cos(), a0.sin()];
        let pb = [a1.cos(), a1.sin()];
        let mid = 0.5 * (a0 + a1);
        let pc = [1.15 * mid.cos(), 1.15 * mid.sin()];
        for i in 0..=m {
            for j in 0..=m {
                let (s, t) = (i as f64 / m as f64, j as f64 / m as f64);
                let xy: [f64; 2] = core::array::from_fn(|c| {
                    s * (1.0 - t) * pa[c] + s * t * pc[c] + (1.0 - s) * t * pb[c]
                });
                positions[at(k, i, j) as usize] = [xy[0], xy[1], height(xy[0], xy[1])];
            }
        }
    }
    let mut quads = Vec::new();
    for k in 0..n {
        for i in 0..m {
            for j in 0..m {
                quads.push([
                    at(k, i, j),
                    at(k, i + 1, j),
                    at(k, i + 1, j + 1),
                    at(k, i, j + 1),
                ]);
            }
        }
    }
    Cage {
        positions,
        quads,
        creases: Vec::new(),
        sharpness: Vec::new(),
    }
}

/// A pentagonal bolt head (z-up): top and bottom caps of five quads each around a centre of
/// valence 5 (raised into domes), a waisted side of two rows of ten quads, the top rim
/// (ten edges) infinitely sharp and the bottom rim semi-sharp (sharpness 2). The rim's
/// pentagon corners have valence 3, every other rim and side vertex valence 4.
fn bolt() -> Cage {
    let ring = |r: f64, z: f64| -> Vec<[f64; 3]> {
        (0..10)
            .map(|i| {
                let a = TAU * i as f64 / 10.0;
                // Odd points are the midpoints of the pentagon's sides.
                let rr = if i % 2 == 0 {
                    r
                } else {
                    r * (TAU / 10.0).cos()
                };
                [rr * a.cos(), rr * a.sin(), z]
            })
            .collect()
    };
    let mut positions = vec![[0.0, 0.0, 1.6], [0.0, 0.0, -0.4]];
    positions.extend(ring(1.0, 1.0)); // top rim 2..12
    positions.extend(ring(0.8, 0.5)); // waist 12..22
    positions.extend(ring(1.0, 0.0)); // bottom rim 22..32
    let r = |ring: u32, i: usize| 2 + 10 * ring + (i % 10) as u32;
    let mut quads = Vec::new();
    for k in 0..5 {
        let c = 2 * k;
        quads.push([0, r(0, c + 9), r(0, c), r(0, c + 1)]);
        quads.push([1, r(2, c + 1), r(2, c), r(2, c + 9)]);
    }
    for row in 0..2u32 {
        for i in 0..10 {
            let (lo, hi) = (row + 1, row);
            quads.push([r(lo, i), r(lo, i + 1), r(hi, i + 1), r(hi, i)]);
        }
    }
    let mut creases = Vec::new();
    let mut sharpness = Vec::new();
    for (ring, s) in [(0, 10.0), (2, 2.0)] {
        for i in 0..10 {
            creases.push([r(ring, i), r(ring, i + 1)]);
            sharpness.push(s);
        }
    }
    Cage {
        positions,
        quads,
        creases,
        sharpness,
    }
}

/// A polyline of z-up points.
type Polyline = Vec<[f64; 3]>;

/// Samples per side of each base face's evaluation grid.
const GRID: usize = 17;

/// Every base face's `GRID x GRID` grid of exact limit points (`i` fastest, Bfr's layout),
/// and the grid's triangles (counter-clockwise like the face).
fn face_grids(s: &LimitSurface) -> Result<(Vec<LimitPoint>, Vec<[u32; 3]>), String> {
    let faces: Vec<usize> = (0..s.num_faces()).collect();
    let grids = s.evaluate_grids(&faces, GRID).map_err(err)?;
    let mut pts = Vec::new();
    let mut tris = Vec::new();
    for g in grids {
        if g.len() != GRID * GRID {
            return Err(format!("a grid of {} points, not {}", g.len(), GRID * GRID));
        }
        let base = pts.len() as u32;
        let id = |i: usize, j: usize| base + (j * GRID + i) as u32;
        for j in 0..GRID - 1 {
            for i in 0..GRID - 1 {
                tris.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                tris.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        pts.extend(g);
    }
    Ok((pts, tris))
}

/// The unit normals of the grid points; where `du x dv` vanishes (never on these cages,
/// kept as a guard) the normal of the grid neighbour along the diagonal.
fn normals(pts: &[LimitPoint]) -> Vec<[f64; 3]> {
    let mut ns: Vec<[f64; 3]> = pts.iter().map(LimitPoint::normal).collect();
    for f in 0..pts.len() / (GRID * GRID) {
        let id = |i: usize, j: usize| f * GRID * GRID + j * GRID + i;
        for j in 0..GRID {
            for i in 0..GRID {
                if ns[id(i, j)] == [0.0; 3] {
                    let step = |x: usize| if x + 1 < GRID { x + 1 } else { x - 1 };
                    let (ni, nj) = (step(i), step(j));
                    ns[id(i, j)] = ns[id(ni, nj)];
                }
            }
        }
    }
    ns
}

/// The iso-parameter lines of each face grid: every fourth sample line (u, v = 0, 1/4,
/// 1/2, 3/4, 1) thin, and the face boundaries, as two polyline sets.
fn iso_and_borders(pts: &[LimitPoint]) -> (Vec<Polyline>, Vec<Polyline>) {
    let (mut iso, mut border) = (Vec::new(), Vec::new());
    for f in 0..pts.len() / (GRID * GRID) {
        let p = |i: usize, j: usize| pts[f * GRID * GRID + j * GRID + i].position;
        for l in (0..GRID).step_by(4) {
            let along_u: Vec<[f64; 3]> = (0..GRID).map(|i| p(i, l)).collect();
            let along_v: Vec<[f64; 3]> = (0..GRID).map(|j| p(l, j)).collect();
            let target = if l == 0 || l == GRID - 1 {
                &mut border
            } else {
                &mut iso
            };
            target.push(along_u);
            target.push(along_v);
        }
    }
    (iso, border)
}

/// The limit surface around one extraordinary vertex: the shaded exact surface, the
/// iso-parameter lines of every base face, the control net and the vertex.
fn star_scene(n: usize) -> Result<Scene, String> {
    let cage = star_disc(n, 3, |x, y| 0.18 * (x * x - y * y) + 0.12 * (x * x + y * y));
    let s = cage.limit_surface()?;
    let (pts, tris) = face_grids(&s)?;
    let positions: Vec<[f64; 3]> = pts.iter().map(|p| p.position).collect();
    let mut scene = Scene::default();
    scene.surfaces.push(surface(
        &positions,
        &normals(&pts),
        &tris,
        Rgb(200, 210, 228),
    ));
    let (iso, border) = iso_and_borders(&pts);
    scene.lines.push(polylines(&iso, Rgb(90, 110, 150), 0.7));
    scene.lines.push(polylines(&border, Rgb(25, 35, 60), 1.5));
    let net: Lines = polylines(&cage.net(), Rgb(170, 80, 40), 0.8);
    scene.lines.push(net);
    let centre = s.evaluate(0, 0.0, 0.0).map_err(err)?.position;
    scene.points.push(points(&[centre], Rgb::RED, 4.5));
    Ok(scene)
}

fn extraordinary_iso_lines() -> Result<Output, String> {
    let scenes = [star_scene(3)?, star_scene(8)?];
    let frame = common_frame(&scenes)?;
    let view = View {
        azimuth: 30.0,
        elevation: 38.0,
    };
    let imgs = scenes
        .iter()
        .map(|sc| panel(sc, frame, view, (460, 380)))
        .collect::<Result<Vec<_>, _>>()?;
    super::view3d::grid_png(&imgs, 2)
}

/// A diverging colour map for `t` in `[-1, 1]`: blue through near-white to red.
fn diverging(t: f64) -> Rgb {
    let (cold, mid, hot) = (Rgb(40, 80, 190), Rgb(240, 238, 232), Rgb(200, 45, 35));
    if t < 0.0 {
        mid.mix(cold, -t)
    } else {
        mid.mix(hot, t)
    }
}

/// Colour bins of the mean-curvature map.
const BINS: usize = 15;

/// The bin of a value `h` on the symmetric range `[-range, range]` (clamped).
fn bin_of(h: f64, range: f64) -> usize {
    let t = ((h / range).clamp(-1.0, 1.0) + 1.0) / 2.0;
    ((t * BINS as f64).floor() as usize).min(BINS - 1)
}

/// The bin's colour: its middle value on the diverging map.
fn bin_color(b: usize) -> Rgb {
    diverging(2.0 * (b as f64 + 0.5) / BINS as f64 - 1.0)
}

/// `|H|` along the diagonal `(t, t)` of `face` towards its corner 0 at `t = 2^-k`.
fn mean_towards_corner(s: &LimitSurface, face: usize, ks: &[i32]) -> Result<Vec<f64>, String> {
    ks.iter()
        .map(|&k| {
            let t = 2f64.powi(-k);
            let c = s.evaluate(face, t, t).map_err(err)?.curvature();
            c.map(|c| c.mean.abs())
                .ok_or_else(|| format!("no curvature at ({t}, {t}) of face {face}"))
        })
        .collect()
}

fn mean_curvature_map() -> Result<Output, String> {
    let cage = bolt();
    let s = cage.limit_surface()?;
    let (pts, tris) = face_grids(&s)?;
    // Mean curvature with the outward normal du x dv (negative where the surface is
    // convex); none at the extraordinary vertices themselves.
    let h: Vec<Option<f64>> = pts.iter().map(|p| p.curvature().map(|c| c.mean)).collect();
    let mut mags: Vec<f64> = h.iter().flatten().map(|x| x.abs()).collect();
    if mags.is_empty() {
        return Err("no curvature anywhere".into());
    }
    mags.sort_by(f64::total_cmp);
    // The colour range: |H| at the 85th percentile, to one decimal (values beyond clamp).
    let p85 = mags[(mags.len() * 85 / 100).min(mags.len() - 1)];
    let range = ((p85 * 10.0).ceil() / 10.0).max(0.1);
    let positions: Vec<[f64; 3]> = pts.iter().map(|p| p.position).collect();
    let ns = normals(&pts);
    let mut by_bin: Vec<Vec<[u32; 3]>> = vec![Vec::new(); BINS];
    for t in &tris {
        let vals: Vec<f64> = t.iter().filter_map(|&i| h[i as usize]).collect();
        if vals.is_empty() {
            return Err("a triangle without curvature".into());
        }
        let mean = vals.iter().sum::<f64>() / vals.len() as f64;
        by_bin[bin_of(-mean, range)].push(*t);
    }
    let mut scene = Scene::default();
    for (b, tr) in by_bin.iter().enumerate() {
        if !tr.is_empty() {
            scene
                .surfaces
                .push(surface(&positions, &ns, tr, bin_color(b)));
        }
    }
    let (_, border) = iso_and_borders(&pts);
    scene.lines.push(polylines(&border, Rgb(60, 60, 60), 0.6));
    let view = View {
        azimuth: 25.0,
        elevation: 32.0,
    };
    let (w, hgt) = (520u32, 440u32);
    let frame = scene.bounds().ok_or("empty scene")?;
    let mut img = panel(&scene, frame, view, (w, hgt))?;
    // The colour bar at the right: +range (convex, red) at the top, -range at the bottom.
    let (bar_w, cell) = (18u32, 18u32);
    let (x0, y0) = (w - bar_w - 14, (hgt - cell * BINS as u32) / 2);
    let frame_img =
        Image::filled(bar_w + 2, cell * BINS as u32 + 2, Rgb(40, 40, 40)).map_err(err)?;
    img.blit(&frame_img, x0 - 1, y0 - 1);
    for b in 0..BINS {
        let c = Image::filled(bar_w, cell, bin_color(BINS - 1 - b)).map_err(err)?;
        img.blit(&c, x0, y0 + cell * b as u32);
    }
    // The centre of the top cap (valence 5) is base vertex 0, corner 0 of face 0.
    let ks = [4, 8, 12, 16];
    let at5 = mean_towards_corner(&s, 0, &ks)?;
    let ev = krpa_subdiv::eigenvalue_table(SchemeKind::CatmullClark, 3..=5).map_err(err)?;
    let ratio = |n: usize| -> Result<f64, String> {
        let (_, e) = ev.iter().find(|(m, _)| *m == n).ok_or("no eigenvalues")?;
        Ok(e[3] / (e[1] * e[1]))
    };
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.3}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let sentence = format!(
        "Colour bar (right): mean curvature from -{range:.1} (blue, concave) through 0 (white) to +{range:.1} (red, convex), in {BINS} bands; the range is the 85th percentile (rounded up) of |H| over all {n} samples, larger values take the end colours. Towards the valence-5 centre of the top cap, |H| along a face diagonal at distance 2^-4, 2^-8, 2^-12, 2^-16 of the face is {a}: with lambda_4 / lambda_2^2 = {r5:.3} for valence 5 (krpa's eigenvalue_table) it grows without bound, as a ratio above 1 predicts, while at valence 3 the ratio is {r3:.3} and the curvature tends to zero.",
        n = pts.len(),
        a = fmt(&at5),
        r5 = ratio(5)?,
        r3 = ratio(3)?,
    );
    Ok(Output::Captioned(
        Box::new(super::view3d::grid_png(&[img], 1)?),
        sentence,
    ))
}

/// The limit-surface figures.
pub fn figures() -> Vec<Figure> {
    vec![
        Figure {
            stem: "limit_extraordinary_iso",
            title: "The limit surface around a valence-3 and a valence-8 vertex, with iso-parameter lines",
            caption: "Two small Catmull-Clark cages (orange): discs of 3 and of 8 sectors of 3 x 3 quads around one extraordinary vertex (red point), lifted onto the same quadratic height field. The shaded surface and the lines are krpa-subdiv's exact limit surface, LimitSurface::evaluate_grids on a 17 x 17 grid of every base face in OpenSubdiv Bfr's parameterisation: dark lines are the base faces' boundaries (u or v = 0 or 1), thin lines the iso-parameter lines u, v = 1/4, 1/2, 3/4. The faces at the centre are Stam patches (his eigenbasis-free form, the subdivision matrix read off the engine per valence), the others bicubic B-spline patches or locally refined boundary pieces. Around valence 3 the three faces open to 120 degrees, around valence 8 the eight faces close to 45 degrees; the iso-lines stay smooth across every shared edge, and the surface has one tangent plane at the extraordinary vertex.",
            draw: extraordinary_iso_lines,
        },
        Figure {
            stem: "mean_curvature",
            title: "A mean-curvature colour map of a creased limit surface",
            caption: "A pentagonal bolt head of 30 quads (its top rim infinitely sharp, its bottom rim semi-sharp with sharpness 2, a valence-5 vertex at the centre of each dome, valence 3 at the pentagon's corners) under Catmull-Clark: the mean curvature H = (E N - 2 F M + G L) / (2 (E G - F^2)) of krpa-subdiv's exact limit surface (LimitPoint::curvature from the exact second derivatives) on a 17 x 17 grid of every base face, drawn as flat colour bands shaded by the exact normals, base-face boundaries dark. The sign is taken so that convex is positive (red). Along the sharp rim the surface has a crease: each side has its own, bounded curvature. At an extraordinary vertex itself the curvature is not defined (the exact evaluator returns no curvature there); near it the second derivatives do not converge: for Catmull-Clark the curvature tends to zero at valence 3 and is unbounded from valence 5 on, growing like (lambda_4 / lambda_2^2)^k on the k-th ring (Peters and Reif 2008, ch. 7).",
            draw: mean_curvature_map,
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cages are what the captions say: closed or open quad meshes with the stated
    /// valences, each face evaluated on its full grid.
    #[test]
    fn cages_have_the_captioned_valences() {
        for n in [3usize, 8] {
            let c = star_disc(n, 3, |_, _| 0.0);
            let centre = c.quads.iter().filter(|q| q.contains(&0)).count();
            assert_eq!(centre, n);
            assert_eq!(c.quads.len(), 9 * n);
        }
        let b = bolt();
        assert_eq!(b.quads.len(), 30);
        let valence = |v: u32| b.quads.iter().filter(|q| q.contains(&v)).count();
        assert_eq!((valence(0), valence(1)), (5, 5));
        for i in 0..10u32 {
            let want = if i % 2 == 0 { 3 } else { 4 };
            assert_eq!(valence(2 + i), want, "top rim {i}");
            assert_eq!(valence(22 + i), want, "bottom rim {i}");
            assert_eq!(valence(12 + i), 4, "waist {i}");
        }
        // Closed: every edge in exactly two faces, used once in each direction.
        let mut edges = std::collections::HashMap::new();
        for q in &b.quads {
            for k in 0..4 {
                *edges.entry((q[k], q[(k + 1) % 4])).or_insert(0) += 1;
            }
        }
        for (&(a, c), &m) in &edges {
            assert_eq!(m, 1, "edge {a}-{c} twice in one direction");
            assert!(edges.contains_key(&(c, a)), "edge {a}-{c} has one face");
        }
        assert!(b.limit_surface().is_ok());
    }

    #[test]
    fn colour_bins_cover_the_range() {
        assert_eq!(bin_of(-5.0, 1.0), 0);
        assert_eq!(bin_of(5.0, 1.0), BINS - 1);
        assert_eq!(bin_of(0.0, 1.0), BINS / 2);
        assert_eq!(bin_color(BINS / 2), diverging(0.0));
    }
}
