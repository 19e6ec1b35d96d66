//! `krpa eval` and `krpa tessellate`: the exact limit surface of a mesh at (face, u, v).

use std::fmt::Write as _;
use std::path::PathBuf;

use krpa_mesh::obj::ObjData;
use krpa_scheme::FVarLinearInterpolation;
use krpa_subdiv::{EvalError, FVarChannel, FaceVaryingSurface, LimitPoint, LimitSurface};

use crate::meshio::{read_mesh, write_file, write_mesh};
use crate::{Boundary, CliError, Creasing, Scheme, engine};

/// Where `krpa eval` evaluates.
#[derive(Clone, Debug)]
pub enum Samples {
    /// A `k x k` grid per face.
    Grid(u32),
    /// `face u v` lines of a file.
    At(PathBuf),
}

/// The arguments of `krpa eval`.
#[derive(Clone, Debug)]
pub struct EvalArgs {
    pub scheme: Scheme,
    pub boundary: Option<Boundary>,
    pub creasing: Option<Creasing>,
    pub samples: Samples,
    pub derivatives: bool,
    /// The face-varying mode of the texture coordinates (default: the file's tag).
    pub fvar_mode: Option<FVarLinearInterpolation>,
    pub input: PathBuf,
    pub output: PathBuf,
}

fn eval_error(name: &str, e: EvalError) -> CliError {
    match e {
        EvalError::Unsupported { .. } | EvalError::Internal { .. } => {
            CliError::Internal(format!("{name}: {e}"))
        }
        EvalError::Subdiv(s) => engine::subdiv_error(name, s),
        _ => CliError::BadInput(format!("{name}: {e}")),
    }
}

/// The limit surface of a mesh file with its tags (flags over tags, as `subdivide`).
fn load(
    scheme: Scheme,
    boundary: Option<Boundary>,
    creasing: Option<Creasing>,
    input: &std::path::Path,
) -> Result<(LimitSurface, String), CliError> {
    let (s, _, name) = load_with_uvs(scheme, boundary, creasing, None, input)?;
    Ok((s, name))
}

/// [`load`], plus the face-varying surface of the file's texture coordinates (OBJ `vt`)
/// when it has them, under `fvar_mode` (default: the file's facevaryinginterpolateboundary
/// tag, else all).
fn load_with_uvs(
    scheme: Scheme,
    boundary: Option<Boundary>,
    creasing: Option<Creasing>,
    fvar_mode: Option<FVarLinearInterpolation>,
    input: &std::path::Path,
) -> Result<(LimitSurface, Option<FaceVaryingSurface>, String), CliError> {
    let name = input.display().to_string();
    let (data, _) = read_mesh(input)?;
    let kind = engine::kind(scheme)?;
    if !matches!(scheme, Scheme::CatmullClark | Scheme::Loop) {
        return Err(CliError::Internal(format!(
            "{name}: exact evaluation of {} is not built yet (Catmull-Clark and Loop only)",
            scheme.name()
        )));
    }
    let tags = &data.tags;
    let arrays = engine::TagArrays::of(&data);
    let d = arrays.descriptor(&data);
    let options = engine::options(tags, boundary, creasing);
    let s =
        LimitSurface::new(kind, options, &d, &data.positions).map_err(|e| eval_error(&name, e))?;
    let uv = match &data.face_texcoords {
        Some(idx) => {
            let mode = fvar_mode.unwrap_or_else(|| krpa_subdiv::fvar_mode_from_tags(tags));
            let c = FVarChannel::new(data.texcoords.len(), idx.clone())
                .map_err(|e| engine::subdiv_error(&name, e))?;
            Some(
                FaceVaryingSurface::from_uvs(kind, options, &d, &c, mode, &data.texcoords)
                    .map_err(|e| eval_error(&name, e))?,
            )
        }
        None => None,
    };
    Ok((s, uv, name))
}

fn json3(out: &mut String, key: &str, p: [f64; 3]) {
    let _ = write!(out, ",\"{key}\":[{:?},{:?},{:?}]", p[0], p[1], p[2]);
}

fn json2(out: &mut String, key: &str, p: [f64; 3]) {
    let _ = write!(out, ",\"{key}\":[{:?},{:?}]", p[0], p[1]);
}

fn json_line(
    face: usize,
    u: f64,
    v: f64,
    p: &LimitPoint,
    uv: Option<&LimitPoint>,
    derivatives: bool,
) -> String {
    let mut s = format!("{{\"face\":{face},\"u\":{u:?},\"v\":{v:?}");
    json3(&mut s, "position", p.position);
    json3(&mut s, "du", p.du);
    json3(&mut s, "dv", p.dv);
    if derivatives {
        json3(&mut s, "duu", p.duu);
        json3(&mut s, "duv", p.duv);
        json3(&mut s, "dvv", p.dvv);
    }
    if let Some(t) = uv {
        json2(&mut s, "uv", t.position);
        if derivatives {
            json2(&mut s, "uv_du", t.du);
            json2(&mut s, "uv_dv", t.dv);
        }
    }
    if p.irregular {
        s.push_str(",\"irregular\":true");
    }
    s.push_str("}\n");
    s
}

/// `krpa eval`.
pub fn eval(a: &EvalArgs) -> Result<(), CliError> {
    let (s, uv, name) = load_with_uvs(a.scheme, a.boundary, a.creasing, a.fvar_mode, &a.input)?;
    match &a.samples {
        Samples::Grid(k) => {
            let k = *k as usize;
            let mut out = ObjData::default();
            for f in 0..s.num_faces() {
                if !s.has_limit(f) {
                    continue;
                }
                // One k x k block per sub-face (1 for a quad, n for an n-gon); for Loop
                // one triangular block of the points i + j <= k - 1, rows of increasing j.
                let mut first = out.positions.len() as u32;
                for p in s.evaluate_grid(f, k).map_err(|e| eval_error(&name, e))? {
                    out.positions.push(p.position);
                    out.normals.push(p.normal());
                }
                // The texture coordinates on the same grid (the same layout).
                if let Some(t) = &uv {
                    for p in t.evaluate_grid(f, k).map_err(|e| eval_error(&name, e))? {
                        out.texcoords.push([p.position[0], p.position[1]]);
                    }
                }
                if a.scheme == Scheme::Loop {
                    let n = k - 1;
                    let at = |i: usize, j: usize| first + (j * (2 * n + 3 - j) / 2 + i) as u32;
                    for j in 0..n {
                        for i in 0..n - j {
                            out.face_sizes.push(3);
                            out.face_vertices
                                .extend([at(i, j), at(i + 1, j), at(i, j + 1)]);
                            if i + j + 1 < n {
                                out.face_sizes.push(3);
                                out.face_vertices.extend([
                                    at(i + 1, j),
                                    at(i + 1, j + 1),
                                    at(i, j + 1),
                                ]);
                            }
                        }
                    }
                    continue;
                }
                for _ in 0..s.num_subfaces(f) {
                    for j in 0..k - 1 {
                        for i in 0..k - 1 {
                            let at = |i: usize, j: usize| first + (j * k + i) as u32;
                            out.face_sizes.push(4);
                            out.face_vertices.extend([
                                at(i, j),
                                at(i + 1, j),
                                at(i + 1, j + 1),
                                at(i, j + 1),
                            ]);
                        }
                    }
                    first += (k * k) as u32;
                }
            }
            out.face_normals = Some(out.face_vertices.clone());
            if uv.is_some() {
                out.face_texcoords = Some(out.face_vertices.clone());
            }
            write_with_progress(&a.output, &out)
        }
        Samples::At(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::BadInput(format!("{}: {e}", path.display())))?;
            let mut out = String::new();
            for (n, line) in text.lines().enumerate() {
                let line = line.trim();
                if line.is_empty() || line.starts_with('#') {
                    continue;
                }
                let bad = || {
                    CliError::BadInput(format!(
                        "{}:{}: expected `face u v`, found `{line}`",
                        path.display(),
                        n + 1
                    ))
                };
                let mut it = line.split_whitespace();
                let face: usize = it.next().and_then(|x| x.parse().ok()).ok_or_else(bad)?;
                let u: f64 = it.next().and_then(|x| x.parse().ok()).ok_or_else(bad)?;
                let v: f64 = it.next().and_then(|x| x.parse().ok()).ok_or_else(bad)?;
                if it.next().is_some() {
                    return Err(bad());
                }
                let at = || format!("{}:{}", path.display(), n + 1);
                let p = s.evaluate(face, u, v).map_err(|e| eval_error(&at(), e))?;
                let t = match &uv {
                    Some(t) => Some(t.evaluate(face, u, v).map_err(|e| eval_error(&at(), e))?),
                    None => None,
                };
                out.push_str(&json_line(face, u, v, &p, t.as_ref(), a.derivatives));
            }
            write_file(&a.output, out.as_bytes())
        }
    }
}

/// `krpa tessellate`.
pub fn tessellate(
    scheme: Scheme,
    rate: Option<u32>,
    tolerance: Option<f64>,
    boundary: Option<Boundary>,
    creasing: Option<Creasing>,
    input: &std::path::Path,
    output: &std::path::Path,
) -> Result<(), CliError> {
    let (s, name) = load(scheme, boundary, creasing, input)?;
    // Per-edge rates where the library builds them (Catmull-Clark quads), else one rate.
    let per_edge = s.edge_rates_supported();
    let rate = match (rate, tolerance) {
        (Some(r), _) => r as usize,
        (None, Some(t)) => {
            if !(t > 0.0 && t.is_finite()) {
                return Err(CliError::BadInput(format!("tolerance {t} is not positive")));
            }
            if per_edge {
                0
            } else {
                s.rate_for_tolerance(t).map_err(|e| eval_error(&name, e))?
            }
        }
        (None, None) => 8,
    };
    // On a terminal, large tessellations show a spinner while sampling, then while writing.
    let large = rate == 0 || s.num_faces().saturating_mul(rate.saturating_mul(rate)) > LARGE_FACES;
    let b = crate::commands::bar(large, 0, "{spinner} tessellating {msg} {elapsed}");
    b.set_message(name.clone());
    let t = match (rate, tolerance) {
        (0, Some(tol)) => s.tessellate_tolerance(tol, krpa_subdiv::MAX_EDGE_RATE),
        _ => s.tessellate(rate),
    }
    .map_err(|e| eval_error(&name, e));
    b.finish_and_clear();
    let t = t?;
    let mut out = ObjData {
        positions: t.positions,
        normals: t.normals,
        ..ObjData::default()
    };
    for q in &t.quads {
        out.face_sizes.push(4);
        out.face_vertices.extend_from_slice(q);
    }
    for q in &t.triangles {
        out.face_sizes.push(3);
        out.face_vertices.extend_from_slice(q);
    }
    out.face_normals = Some(out.face_vertices.clone());
    write_with_progress(output, &out)
}

/// Output meshes from this many faces up get progress spinners on a terminal (as
/// `subdivide`'s: about 250k faces).
const LARGE_FACES: usize = 250_000;

/// [`write_mesh`] in the format of `output`'s extension, under a spinner on a terminal when
/// the mesh is large: writing is most of the time of a large run.
fn write_with_progress(output: &std::path::Path, out: &ObjData) -> Result<(), CliError> {
    let b = crate::commands::bar(
        out.face_sizes.len() >= LARGE_FACES,
        0,
        "{spinner} writing {msg} {elapsed}",
    );
    b.set_message(output.display().to_string());
    let written = write_mesh(output, out);
    b.finish_and_clear();
    written
}
