//! `krpa subdivide`, `krpa convert` and `krpa render`.

use std::path::{Path, PathBuf};

use std::collections::HashSet;
use std::io::IsTerminal;

use krpa_mesh::obj::ObjData;
use krpa_render::mesh::{MeshStyle, mesh_scene};
use krpa_render::{Camera, RenderOptions, Rgb, View};

use crate::engine;
use crate::engine::Laps;
use crate::meshio::{Format, read_mesh, write_file, write_mesh, write_mesh_with};
use crate::own;
use crate::{Boundary, CliError, Creasing, LoopWeights, MidEdgeWeights, Scheme};

/// Arguments of `krpa subdivide`.
pub struct SubdivideArgs {
    pub scheme: Scheme,
    pub levels: u32,
    pub boundary: Option<Boundary>,
    pub creasing: Option<Creasing>,
    pub loop_weights: Option<LoopWeights>,
    pub mid_edge_weights: Option<MidEdgeWeights>,
    pub fvar_mode: Option<krpa_scheme::FVarLinearInterpolation>,
    pub limit: bool,
    pub threads: Option<u32>,
    pub stats: bool,
    pub memory_budget: usize,
    pub precision: krpa_mesh::Precision,
    pub input: PathBuf,
    pub output: PathBuf,
}

/// A progress bar on stderr, drawn only on a terminal and only for `large` runs.
pub(crate) fn bar(large: bool, len: u64, template: &str) -> indicatif::ProgressBar {
    if !(std::io::stderr().is_terminal() && large) {
        return indicatif::ProgressBar::hidden();
    }
    let b = if len == 0 {
        let b = indicatif::ProgressBar::new_spinner();
        b.enable_steady_tick(std::time::Duration::from_millis(120));
        b
    } else {
        indicatif::ProgressBar::new(len)
    };
    if let Ok(style) = indicatif::ProgressStyle::with_template(template) {
        b.set_style(style);
    }
    b
}

/// Refines the input with krpa-subdiv and writes the last level (or its limit positions).
///
/// Boundary mode and crease method come from the flags, else the file's tags, else
/// edge-only and uniform. For OFF and PLY, which cannot tag holes, hole faces are left out
/// of the output; OBJ keeps them with a `hole` tag. The run is held to
/// `memory_budget` (the CLI's estimate of the whole run before refining, and the library's
/// per-level topology budget while refining). With `stats`, one JSON line on stderr gives
/// the scheme, the counts of the base and the last level and the nanoseconds of each phase,
/// which add up to `total`.
pub fn subdivide(a: &SubdivideArgs) -> Result<(), CliError> {
    let mut laps = Laps::start();
    let out_format = Format::of(&a.output)?;
    if a.precision != krpa_mesh::Precision::Shortest && out_format != Format::Obj {
        crate::warn(format!(
            "--precision applies to OBJ output; {} is written with its own number format",
            out_format.name().to_ascii_uppercase()
        ));
    }
    let read_bar = bar(
        std::fs::metadata(&a.input).is_ok_and(|m| m.len() > 20 << 20),
        0,
        "{spinner} reading {msg} {elapsed}",
    );
    read_bar.set_message(a.input.display().to_string());
    let (data, _) = read_mesh(&a.input)?;
    read_bar.finish_and_clear();
    let read_ns = laps.lap();
    let name = a.input.display().to_string();
    // The last level is large (about 250k faces): bars on a terminal.
    let large = (data.face_vertices.len() as f64) * 4f64.powi(a.levels as i32 - 1) > 2.5e5;
    if a.loop_weights.is_some() && a.scheme != Scheme::Loop {
        crate::warn(format!(
            "--loop-weights applies to loop only; ignored for {}",
            a.scheme.name()
        ));
    }
    if a.mid_edge_weights.is_some() && a.scheme != Scheme::MidEdge {
        crate::warn(format!(
            "--mid-edge-weights applies to mid-edge only; ignored for {}",
            a.scheme.name()
        ));
    }
    if let Some(own) = own::own(a.scheme) {
        if a.limit && !own.has_limit() {
            return Err(CliError::Internal(format!(
                "limit positions of the {} scheme are not built yet",
                a.scheme.name()
            )));
        }
        let (pool, threads) = pool(a.threads)?;
        let b = bar(large, 0, "{spinner} subdividing {elapsed}");
        // Checks, warnings and starting the workers count as building.
        let setup_ns = laps.lap();
        let r = pool.install(|| {
            own::subdivide(
                &data,
                &name,
                own,
                a.levels,
                a.memory_budget,
                a.stats,
                a.limit,
                (
                    a.boundary,
                    a.creasing,
                    a.mid_edge_weights.map(|w| match w {
                        MidEdgeWeights::Basic => krpa_scheme::MidEdgeWeights::Basic,
                        MidEdgeWeights::Improved => krpa_scheme::MidEdgeWeights::Improved,
                    }),
                ),
            )
        });
        let mut r = r?;
        r.times.reconcile(setup_ns, laps.lap());
        b.finish_and_clear();
        if data.face_texcoords.is_some() || a.fvar_mode.is_some() {
            crate::warn(format!(
                "texture coordinates are kept by catmull-clark, loop and bilinear; {} drops them",
                a.scheme.name()
            ));
        }
        return finish(a, r, read_ns, out_format, (&pool, threads), large, laps);
    }
    let scheme = engine::kind(a.scheme)?;
    let mut options = engine::options(&data.tags, a.boundary, a.creasing);
    if let Some(w) = a.loop_weights
        && scheme == krpa_scheme::SchemeKind::Loop
    {
        options.loop_weights = match w {
            LoopWeights::Loop => krpa_scheme::LoopWeights::Loop,
            LoopWeights::Warren => krpa_scheme::LoopWeights::Warren,
        };
    }
    let job = engine::Job {
        fvar_mode: a.fvar_mode,
        limit: a.limit,
        budget: a.memory_budget,
        count_edges: a.stats,
        ..engine::Job::new(scheme, options, a.levels)
    };
    let steps = 2 * u64::from(a.levels) + u64::from(a.limit);
    let b = bar(
        large && steps > 0,
        steps,
        "subdividing {bar:40} {pos}/{len} {elapsed}",
    );
    let (pool, threads) = pool(a.threads)?;
    // Checks, warnings and starting the workers count as building.
    let setup_ns = laps.lap();
    let result = pool.install(|| engine::subdivide(&data, &name, &job, || b.inc(1)));
    let mut r = result?;
    r.times.reconcile(setup_ns, laps.lap());
    b.finish_and_clear();
    finish(a, r, read_ns, out_format, (&pool, threads), large, laps)
}

/// krpa-subdiv's parallel parts (child topology and interpolation) run on a local pool of
/// `threads` workers (`--threads`), by default one per available core.
fn pool(threads: Option<u32>) -> Result<(rayon::ThreadPool, usize), CliError> {
    let threads = threads.map_or_else(
        || std::thread::available_parallelism().map_or(1, |n| n.get()),
        |n| n as usize,
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| CliError::Internal(format!("cannot start {threads} worker threads: {e}")))?;
    Ok((pool, threads))
}

/// Writes `data` to `path` (OBJ numbers at `precision`).
fn write_with(
    path: &Path,
    data: &ObjData,
    precision: krpa_mesh::Precision,
) -> Result<(), CliError> {
    if precision == krpa_mesh::Precision::Shortest || Format::of(path)? != Format::Obj {
        return write_mesh(path, data);
    }
    let result = if crate::meshio::is_stdio(path) {
        // StdoutSink never fails; its error is reported by `main`.
        let mut out = std::io::BufWriter::new(crate::StdoutSink);
        let r = krpa_mesh::obj::write_obj_with(&mut out, data, precision);
        let _ = std::io::Write::flush(&mut out);
        r
    } else {
        krpa_mesh::obj::write_obj_file_with(path, data, precision)
    };
    result.map_err(|e| match e {
        e @ (krpa_mesh::MeshError::Io { .. } | krpa_mesh::MeshError::Unwritable { .. }) => {
            CliError::BadInput(format!("cannot write {e}"))
        }
        e => CliError::Internal(format!("cannot encode {}: {e}", path.display())),
    })
}

/// Writes the result of `krpa subdivide` (its lines formatted on the run's pool) and its
/// stats line.
fn finish(
    a: &SubdivideArgs,
    mut r: engine::Subdivided,
    read_ns: u64,
    out_format: Format,
    (pool, threads): (&rayon::ThreadPool, usize),
    large: bool,
    mut laps: Laps,
) -> Result<(), CliError> {
    let b = bar(large, 0, "{spinner} writing {msg} {elapsed}");
    b.set_message(a.output.display().to_string());
    if out_format != Format::Obj && !r.data.tags.holes.is_empty() {
        drop_holes(&mut r.data);
    }
    let written = pool.install(|| write_with(&a.output, &r.data, a.precision));
    b.finish_and_clear();
    written?;
    // Freeing the output is part of writing it (not left for after the stats line).
    drop(std::mem::take(&mut r.data));
    let write_ns = laps.lap();
    if a.stats {
        let tm = r.times;
        // Every phase is a lap of one clock: they add up to the total exactly.
        let total = laps.total();
        let counts = |c: engine::Counts| serde_json::json!({"vertices": c.vertices, "edges": c.edges, "faces": c.faces});
        let precision = match a.precision {
            krpa_mesh::Precision::F32 => "f32",
            _ => "shortest",
        };
        let line = serde_json::json!({
            "scheme": a.scheme.name(),
            "levels": a.levels,
            "limit": a.limit,
            "threads": threads,
            "memory_budget": a.memory_budget,
            "precision": precision,
            "input": counts(r.input),
            "output": counts(r.output),
            "ns": {
                "read": read_ns,
                "build": tm.build,
                "refine": tm.refine,
                "interpolate": tm.interpolate,
                "limit": tm.limit,
                "assemble": tm.assemble,
                "write": write_ns,
                "total": total,
            },
        });
        crate::flush_warnings();
        eprintln!("{line}");
    }
    Ok(())
}

/// Removes the faces tagged as holes (and the tag).
fn drop_holes(d: &mut ObjData) {
    let holes: HashSet<u32> = d.tags.holes.drain(..).collect();
    let mut sizes = Vec::with_capacity(d.face_sizes.len());
    let mut corners = Vec::with_capacity(d.face_vertices.len());
    let mut uv_corners = Vec::new();
    let mut normal_corners = Vec::new();
    let mut kept = Vec::new();
    let mut at = 0usize;
    for (f, &n) in d.face_sizes.iter().enumerate() {
        let end = at + n as usize;
        if !holes.contains(&(f as u32)) {
            kept.push(f as u32);
            sizes.push(n);
            corners.extend_from_slice(&d.face_vertices[at..end]);
            if let Some(t) = &d.face_texcoords {
                uv_corners.extend_from_slice(&t[at..end]);
            }
            if let Some(t) = &d.face_normals {
                normal_corners.extend_from_slice(&t[at..end]);
            }
        }
        at = end;
    }
    d.face_sizes = sizes;
    d.face_vertices = corners;
    if d.face_texcoords.is_some() {
        d.face_texcoords = Some(uv_corners);
    }
    if d.face_normals.is_some() {
        d.face_normals = Some(normal_corners);
    }
    // `kept` holds faces of `d`, so the attributes have a value for each.
    d.attributes = d.attributes.for_faces(&kept).unwrap_or_default();
}

/// Says on stderr that `--precision f32` does nothing for a target other than OBJ (the
/// binary formats hold their own float width; OFF and ASCII PLY print shortest decimals).
fn note_precision(target: Format, precision: krpa_mesh::Precision) {
    if precision != krpa_mesh::Precision::Shortest && target != Format::Obj {
        eprintln!(
            "krpa: note: --precision applies to OBJ output; {} is written as usual",
            target.name().to_ascii_uppercase()
        );
    }
}

/// Reads any format and writes any format (OBJ floats at `precision`); after writing, says
/// on stderr what the target could not hold.
pub fn convert(
    input: &Path,
    output: &Path,
    precision: krpa_mesh::Precision,
) -> Result<(), CliError> {
    let target = Format::of(output)?;
    let (data, _) = read_mesh(input)?;
    write_mesh_with(output, &data, precision)?;
    note_precision(target, precision);
    note_lost(target, &data);
    if target.triangles_only() && data.face_sizes.iter().any(|&n| n > 3) {
        eprintln!(
            "krpa: note: {} holds triangles only; polygons are cut into fans from their first corner (krpa triangulate --ears for non-convex ones)",
            target.name().to_ascii_uppercase()
        );
    }
    Ok(())
}

/// `krpa triangulate`: every polygon cut into triangles by the half-edge mesh's
/// [`SurfaceMesh::triangulate`](krpa_mesh::SurfaceMesh::triangulate) (fan or ear
/// clipping), through [`ObjData::triangulate`]: tags on existing edges and vertices are
/// kept, new diagonals are smooth, each triangle keeps its polygon's group, object,
/// material and smoothing group and its corners' `vt` / `vn` indices.
pub fn triangulate(
    input: &Path,
    output: &Path,
    ears: bool,
    precision: krpa_mesh::Precision,
) -> Result<(), CliError> {
    let target = Format::of(output)?;
    let (data, _) = read_mesh(input)?;
    let method = if ears {
        krpa_mesh::Triangulation::EarClipping
    } else {
        krpa_mesh::Triangulation::Fan
    };
    let out = data.triangulate(method).map_err(crate::meshio::bad)?;
    write_mesh_with(output, &out, precision)?;
    note_precision(target, precision);
    note_lost(target, &out);
    Ok(())
}

/// Says on stderr what of `data` the target format could not hold.
fn note_lost(target: Format, data: &ObjData) {
    let lost = target.cannot_hold(data);
    if !lost.is_empty() {
        eprintln!(
            "krpa: note: {} cannot hold {}; they are not written",
            target.name().to_ascii_uppercase(),
            lost.join(", ")
        );
    }
}

/// Arguments of `krpa render`.
pub struct RenderArgs {
    pub input: PathBuf,
    pub output: PathBuf,
    pub scheme: Option<Scheme>,
    pub levels: Option<u32>,
    pub wireframe: bool,
    pub smooth: bool,
    pub perspective: bool,
    pub size: (u32, u32),
    pub view: View,
}

/// Renders a mesh to PNG, first subdivided with `scheme` `levels` times if given (with the
/// file's boundary mode and crease method).
pub fn render(a: &RenderArgs) -> Result<(), CliError> {
    let is_png = a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(CliError::BadInput(format!(
            "{}: the output of render must be a .png file",
            a.output.display()
        )));
    }
    let (mut data, _) = read_mesh(&a.input)?;
    if let (Some(s), Some(levels)) = (a.scheme, a.levels)
        && let Some(own) = own::own(s)
    {
        let name = a.input.display().to_string();
        data = own::subdivide(
            &data,
            &name,
            own,
            levels,
            krpa_subdiv::DEFAULT_MEMORY_BUDGET,
            false,
            false,
            (None, None, None),
        )?
        .data;
    } else if let (Some(s), Some(levels)) = (a.scheme, a.levels) {
        let scheme = engine::kind(s)?;
        let options = engine::options(&data.tags, None, None);
        let job = engine::Job {
            count_edges: false,
            ..engine::Job::new(scheme, options, levels)
        };
        let name = a.input.display().to_string();
        data = engine::subdivide(&data, &name, &job, || {})?.data;
    }
    let style = MeshStyle {
        smooth: a.smooth,
        wireframe: a.wireframe.then_some((Rgb(30, 40, 60), 1.0)),
        ..Default::default()
    };
    let scene = mesh_scene(&data, &style)
        .map_err(|e| CliError::BadInput(format!("{}: {e}", a.input.display())))?;
    scene.bounds().ok_or_else(|| {
        CliError::BadInput(format!(
            "{}: the mesh has no faces to draw",
            a.input.display()
        ))
    })?;
    let (w, h) = a.size;
    let aspect = f64::from(w) / f64::from(h);
    let camera = Camera::fit_points(&scene.drawn_points(), a.view, a.perspective, aspect)
        .map_err(|e| CliError::BadInput(format!("{}: {e}", a.input.display())))?;
    let options = RenderOptions {
        width: w,
        height: h,
        ..Default::default()
    };
    let png = krpa_render::render(&scene, &camera, &options)
        .and_then(|img| img.to_png())
        .map_err(|e| CliError::Internal(format!("cannot render {}: {e}", a.input.display())))?;
    write_file(&a.output, &png)
}
