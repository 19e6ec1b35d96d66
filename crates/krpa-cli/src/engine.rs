//! Subdivision through krpa-subdiv: an [`ObjData`] with its OpenSubdiv tags becomes a
//! [`TopologyDescriptor`], is refined uniformly, and the last level comes back as an
//! [`ObjData`] with the tags that describe it.
//!
//! This is a small conversion of krpa-cli's own; krpa-subdiv may later offer its own
//! conversion from krpa-mesh types, which would replace it.

use std::time::Instant;

use krpa_mesh::obj::ObjData;
use krpa_mesh::tags::{EdgeCrease, SubdivTags};
use krpa_scheme::{BoundaryInterpolation, CreasingMethod, Options, SchemeKind};
use krpa_subdiv::{
    DEFAULT_MEMORY_BUDGET, FVarChannel, FVarRefiner, Level, LevelEstimate, PrimvarRefiner, Refiner,
    SubdivError, TopologyDescriptor,
};

use crate::{Boundary, CliError, Creasing, Scheme};

/// The library's scheme of a command-line scheme (its capabilities are
/// [`SchemeKind`]'s: `has_limit`, `supports_creases` and the like).
pub fn scheme_kind(scheme: Scheme) -> SchemeKind {
    match scheme {
        Scheme::CatmullClark => SchemeKind::CatmullClark,
        Scheme::Loop => SchemeKind::Loop,
        Scheme::Bilinear => SchemeKind::Bilinear,
        Scheme::DooSabin => SchemeKind::DooSabin,
        Scheme::MidEdge => SchemeKind::MidEdge,
        Scheme::Butterfly => SchemeKind::Butterfly,
        Scheme::Kobbelt => SchemeKind::Kobbelt,
        Scheme::Sqrt3 => SchemeKind::Sqrt3,
        Scheme::InterpolatingSqrt3 => SchemeKind::InterpolatingSqrt3,
    }
}

/// The OpenSubdiv-equivalent engine of a command-line scheme, or the "not built yet" error
/// (exit 4) for the others (the schemes whose points krpa-subdiv's own functions compute go
/// through `own` first).
pub fn kind(scheme: Scheme) -> Result<SchemeKind, CliError> {
    let k = scheme_kind(scheme);
    if k.is_opensubdiv() {
        Ok(k)
    } else {
        Err(CliError::Internal(format!(
            "scheme {} has no OpenSubdiv-equivalent engine (its points are computed by krpa-subdiv's own functions)",
            scheme.name()
        )))
    }
}

/// The options of a file: flags over tags over the defaults (edge-only boundary, uniform
/// creasing, Catmull-Clark triangle weights).
///
/// Tag values follow OpenSubdiv: `interpolateboundary` 0 none, 1 edge-and-corner, 2
/// edge-only; `creasemethod` normal or chaikin; `smoothtriangles` catmark or smooth.
pub fn options(
    tags: &SubdivTags,
    boundary: Option<Boundary>,
    creasing: Option<Creasing>,
) -> Options {
    // The file's tags through the library's one conversion; the flags over them.
    let mut o = krpa_subdiv::options_from_tags(tags);
    if let Some(b) = boundary {
        o.boundary = match b {
            Boundary::None => BoundaryInterpolation::None,
            Boundary::EdgeOnly => BoundaryInterpolation::EdgeOnly,
            Boundary::EdgeAndCorner => BoundaryInterpolation::EdgeAndCorner,
        };
    }
    if let Some(c) = creasing {
        o.creasing = match c {
            Creasing::Uniform => CreasingMethod::Uniform,
            Creasing::Chaikin => CreasingMethod::Chaikin,
        };
    }
    o
}

/// Vertex, edge and face counts of a level.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Vertices.
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Faces (hole faces included).
    pub faces: usize,
}

impl Counts {
    fn of(l: &Level) -> Counts {
        Counts {
            vertices: l.num_vertices(),
            edges: l.num_edges(),
            faces: l.num_faces(),
        }
    }
}

/// Nanoseconds spent in each phase of [`subdivide`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Timings {
    /// Building and validating the base level.
    pub build: u64,
    /// Refining the topology.
    pub refine: u64,
    /// Interpolating positions level by level.
    pub interpolate: u64,
    /// Limit positions (0 without `limit`).
    pub limit: u64,
    /// Assembling the output mesh from the last level (its faces, and its tags when the
    /// base level has any creases or corners to carry on).
    pub assemble: u64,
}

impl Timings {
    /// The sum of the phases.
    pub fn sum(&self) -> u64 {
        [
            self.build,
            self.refine,
            self.interpolate,
            self.limit,
            self.assemble,
        ]
        .iter()
        .fold(0u64, |a, &b| a.saturating_add(b))
    }

    /// Makes the phases cover a caller's laps exactly: `setup` (the caller's checks and
    /// worker start before the call) is added to building, and whatever of `span` (the
    /// call's own lap) the phases did not time (entering and leaving the call, the steps
    /// between the phases) to assembling, so that `setup + span` equals [`sum`](Self::sum).
    pub fn reconcile(&mut self, setup: u64, span: u64) {
        self.build = self.build.saturating_add(setup);
        let untimed = span.saturating_sub(self.sum().saturating_sub(setup));
        self.assemble = self.assemble.saturating_add(untimed);
    }
}

/// A stopwatch of contiguous laps: each [`lap`](Self::lap) is the time since the previous
/// one (or the start), so the laps add up to [`total`](Self::total) exactly and no
/// instant of the run falls between two phases.
#[derive(Clone, Copy, Debug)]
pub struct Laps {
    start: Instant,
    last: Instant,
}

impl Laps {
    /// Starts the clock.
    pub fn start() -> Laps {
        let now = Instant::now();
        Laps {
            start: now,
            last: now,
        }
    }

    /// Nanoseconds since the previous lap (or the start).
    pub fn lap(&mut self) -> u64 {
        let now = Instant::now();
        let d = now.duration_since(self.last);
        self.last = now;
        u64::try_from(d.as_nanos()).unwrap_or(u64::MAX)
    }

    /// Nanoseconds from the start to the last lap: the sum of every lap.
    pub fn total(&self) -> u64 {
        u64::try_from(self.last.duration_since(self.start).as_nanos()).unwrap_or(u64::MAX)
    }
}

/// What [`subdivide`] does.
#[derive(Clone, Copy, Debug)]
pub struct Job {
    /// The scheme.
    pub scheme: SchemeKind,
    /// Its options.
    pub options: Options,
    /// Refinement levels.
    pub levels: u32,
    /// The face-varying mode of the texture coordinates over the file's tag.
    pub fvar_mode: Option<krpa_scheme::FVarLinearInterpolation>,
    /// Replace the positions of the last level by their limit positions.
    pub limit: bool,
    /// Bytes the whole run may use (topology of every level, positions, output text).
    pub budget: usize,
    /// Count the edges of the last level (by the refiner's index arithmetic, without
    /// building them; otherwise [`Subdivided::output`]'s `edges` is 0).
    pub count_edges: bool,
}

impl Job {
    /// A job with krpa-subdiv's default memory budget and no limit.
    pub fn new(scheme: SchemeKind, options: Options, levels: u32) -> Job {
        Job {
            scheme,
            options,
            levels,
            fvar_mode: None,
            limit: false,
            budget: DEFAULT_MEMORY_BUDGET,
            count_edges: true,
        }
    }
}

/// The refined mesh and what it took.
pub struct Subdivided {
    /// The last level with its positions and tags.
    pub data: ObjData,
    /// Counts of the base level.
    pub input: Counts,
    /// Counts of the last level.
    pub output: Counts,
    /// Phase times.
    pub times: Timings,
}

fn nanos(t: Instant) -> u64 {
    u64::try_from(t.elapsed().as_nanos()).unwrap_or(u64::MAX)
}

/// Parses a memory budget: a positive whole number of bytes, optionally followed by `K`,
/// `M`, `G` or `T` (powers of 1024, either case, with an optional `B` or `iB`): `512M`,
/// `4G`, `1500000`. The product is checked, so `99999999999T` is an error, not a wrap.
///
/// # Errors
/// A message naming the problem (empty, not a number, unknown unit, zero, too large).
pub fn parse_memory_budget(s: &str) -> Result<usize, String> {
    let t = s.trim();
    let digits = t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
    let (num, unit) = t.split_at(digits);
    if num.is_empty() {
        return Err(format!(
            "'{s}' is not a size: expected bytes such as 1000000, 512M or 4G"
        ));
    }
    let shift = match unit.to_ascii_lowercase().as_str() {
        "" | "b" => 0,
        "k" | "kb" | "kib" => 10,
        "m" | "mb" | "mib" => 20,
        "g" | "gb" | "gib" => 30,
        "t" | "tb" | "tib" => 40,
        _ => {
            return Err(format!(
                "unknown unit '{unit}' in '{s}': use K, M, G or T (powers of 1024)"
            ));
        }
    };
    let n: usize = num
        .parse()
        .map_err(|_| format!("'{s}' is too large for this machine"))?;
    let bytes = n
        .checked_mul(1usize << shift)
        .ok_or_else(|| format!("'{s}' is too large for this machine"))?;
    if bytes == 0 {
        return Err("the memory budget must be at least one byte".to_string());
    }
    Ok(bytes)
}

/// Parses an OBJ number precision: `shortest` (bit-exact `f64`) or `f32` (the shortest
/// decimal that reads back as the same `f32`).
///
/// # Errors
/// The `--fvar-mode` value: one of krpa-scheme's mode names.
pub fn parse_fvar_mode(s: &str) -> Result<krpa_scheme::FVarLinearInterpolation, String> {
    s.parse()
        .map_err(|e: krpa_scheme::UnknownFVarMode| e.to_string())
}

/// A message listing the two values.
pub fn parse_precision(s: &str) -> Result<krpa_mesh::Precision, String> {
    match s {
        "shortest" => Ok(krpa_mesh::Precision::Shortest),
        "f32" => Ok(krpa_mesh::Precision::F32),
        _ => Err(format!("'{s}' is not a precision: use shortest or f32")),
    }
}

/// `bytes` for people: "3.2 GiB (3435973837 bytes)".
pub fn human_bytes(bytes: u128) -> String {
    const UNITS: [&str; 5] = ["bytes", "KiB", "MiB", "GiB", "TiB"];
    let mut v = bytes as f64;
    let mut u = 0;
    while v >= 1024.0 && u + 1 < UNITS.len() {
        v /= 1024.0;
        u += 1;
    }
    if u == 0 {
        format!("{bytes} bytes")
    } else {
        format!("{v:.1} {} ({bytes} bytes)", UNITS[u])
    }
}

/// The estimated peak memory of refining to `levels`, from the refiner's own prediction of
/// every level (`est`, [`Refiner::estimate`]: exact counts and its topology bytes per
/// level): the topology of every level, two position buffers of the last levels, a limit
/// buffer and the output text (about 64 bytes a vertex and 8 a corner). Returns the first
/// level whose running total passes `budget`, with that total.
fn over_budget(est: &[LevelEstimate], levels: u32, budget: usize) -> Option<(u32, u128)> {
    // `est` stops early when the levels stop growing: later levels are its last one.
    let at = |l: usize| est.get(l).or(est.last()).copied().unwrap_or_default();
    let base = at(0);
    let mut total = base.bytes as u128 + 24 * base.vertices as u128;
    for l in 1..=levels {
        let (p, c) = (at(l as usize - 1), at(l as usize));
        if l as usize >= est.len() && c.bytes == 0 {
            // Nothing left to grow or to hold.
            break;
        }
        let (v, pv, nc) = (c.vertices as u128, p.vertices as u128, c.corners as u128);
        total += c.bytes as u128;
        let peak = total + 24 * (v + pv) + 24 * v + 64 * v + 8 * nc;
        if peak > budget as u128 {
            return Some((l, peak));
        }
    }
    None
}

/// A krpa-subdiv error on file `name` as a CLI error: input problems (and the memory
/// guard) are bad input, buffer and level errors are bugs.
pub fn subdiv_error(name: &str, e: SubdivError) -> CliError {
    match e {
        SubdivError::NotTriangle {
            scheme, face, size, ..
        } => CliError::BadInput(format!(
            "{name}: face {face} has {size} vertices but the {scheme} scheme needs triangles (triangulate the mesh first, or use {})",
            if scheme == "Loop" {
                "catmull-clark"
            } else {
                "doo-sabin or mid-edge"
            }
        )),
        SubdivError::NotQuad {
            scheme, face, size, ..
        } => CliError::BadInput(format!(
            "{name}: face {face} has {size} vertices but the {scheme} scheme needs quads"
        )),
        SubdivError::MemoryBudget {
            level,
            estimated,
            budget,
        } => CliError::BadInput(format!(
            "{name}: refining to level {level} needs about {} of topology, over the memory budget of {}",
            human_bytes(estimated as u128),
            human_bytes(budget as u128)
        )),
        SubdivError::BufferLength { .. } | SubdivError::NoSuchLevel { .. } => {
            CliError::Internal(format!("{name}: {e}"))
        }
        e => CliError::BadInput(format!("{name}: {e}")),
    }
}

/// The shortest decimal of an `f32` sharpness, as `f64` (0.3, not 0.30000001192092896).
fn sharpness_f64(s: f32) -> f64 {
    s.to_string().parse().unwrap_or(f64::from(s))
}

/// Refines `data` (named `name` in errors) as `job` says; `step` is called once per phase
/// step (refining a level, interpolating a level, the limit) for progress reporting.
///
/// The result holds every face of the last level; faces whose base face is a hole are
/// refined and stay holes (OpenSubdiv's semantics: holes are refined, tagged, and left out
/// of the limit surface), listed in the `hole` tag. Its creases and corners are the
/// sharpness of the last level's edges and vertices (decayed as the creasing method says),
/// except what the boundary mode implies, and it carries the `interpolateboundary`,
/// `creasemethod` and (for Catmull-Clark) `smoothtriangles` tags of `job`, so that
/// subdividing the result further with the same scheme continues the same surface (under
/// boundary mode `none` the boundary edges are written as infinitely sharp creases: the
/// boundary faces of the result are holes already, and explicit creases keep a further run
/// from making holes of the next ring). Texture coordinates are refined as a face-varying
/// channel; groups, objects, materials and smoothing groups go to every child face from its
/// base face (`Refiner::base_faces`, for every scheme). Normals (`vn`, or PLY's per-vertex
/// normals) are recomputed with `job.limit` for Catmull-Clark and Loop, one unit normal per
/// output vertex from the limit tangents (`PrimvarRefiner::limit_normals`), and dropped
/// with a warning otherwise. Vertex colours (PLY) are vertex primvars: refined by the
/// scheme's vertex rules like the positions, and taken to their limit with `job.limit`.
///
/// # Errors
/// Bad input (exit 3) for a descriptor krpa-subdiv rejects (including the Loop scheme on
/// non-triangles) and for a run whose estimated memory passes `job.budget`.
pub fn subdivide(
    data: &ObjData,
    name: &str,
    job: &Job,
    mut step: impl FnMut(),
) -> Result<Subdivided, CliError> {
    let t = Instant::now();
    // Texture coordinates on some corners only: an error here (the reader drops them with
    // a note giving the line), since subdivide would silently lose the file's UVs.
    if let Some(note) = data
        .notes
        .iter()
        .find(|n| n.contains(krpa_mesh::obj::PARTIAL_TEXCOORDS))
    {
        let line = note.rsplit(' ').next().unwrap_or("0");
        return Err(CliError::BadInput(format!(
            "{name}:{line}: texture coordinates on some face corners only (give every corner a vt index, or none)"
        )));
    }
    let arrays = TagArrays::of(data);
    let d = arrays.descriptor(data);
    let mut r = Refiner::new(job.scheme, job.options, &d).map_err(|e| subdiv_error(name, e))?;
    // Tags that OpenSubdiv skips with a warning (a crease between vertices that share no
    // edge, a corner out of range) are skipped here too, and said on stderr.
    for w in r.warnings() {
        crate::warn(format!("{name}: {w}"));
    }
    let base = Counts::of(r.level(0));
    if let Some((level, bytes)) =
        over_budget(&r.estimate(job.levels as usize), job.levels, job.budget)
    {
        return Err(CliError::BadInput(format!(
            "{name}: refining to level {level} needs about {} of memory, over the budget of {}",
            human_bytes(bytes),
            human_bytes(job.budget as u128)
        )));
    }
    r.set_memory_budget(job.budget);
    let build = nanos(t);

    let t = Instant::now();
    for l in 1..=job.levels as usize {
        r.refine_uniform(l).map_err(|e| subdiv_error(name, e))?;
        step();
    }
    let refine = nanos(t);

    let t = Instant::now();
    let pr = PrimvarRefiner::new(&r);
    let mut pos = data.positions.clone();
    for l in 1..=job.levels as usize {
        pos = pr.interpolate(l, &pos).map_err(|e| subdiv_error(name, e))?;
        step();
    }
    // Texture coordinates: one face-varying channel with the file's seams.
    let last = job.levels as usize;
    let mode = job
        .fvar_mode
        .unwrap_or_else(|| krpa_subdiv::fvar_mode_from_tags(&data.tags));
    let uvs = match &data.face_texcoords {
        Some(idx) => {
            let c = FVarChannel::new(data.texcoords.len(), idx.clone())
                .map_err(|e| subdiv_error(name, e))?;
            let f = FVarRefiner::new(&r, &c, mode).map_err(|e| subdiv_error(name, e))?;
            let mut uv = data.texcoords.clone();
            for l in 1..=last {
                uv = f.interpolate(l, &uv).map_err(|e| subdiv_error(name, e))?;
            }
            if job.limit {
                uv = f.limit(last, &uv).map_err(|e| subdiv_error(name, e))?;
            }
            Some((uv, f.indices(last).to_vec()))
        }
        None => None,
    };
    // Vertex colours (PLY): vertex primvars, refined by the scheme's own vertex rules as
    // the positions are (and taken to their limit with them).
    let mut colors: Vec<[f64; 4]> = if data.vertex_colors.len() == data.positions.len() {
        data.vertex_colors
            .iter()
            .map(|c| c.map(f64::from))
            .collect()
    } else {
        Vec::new()
    };
    if !colors.is_empty() {
        for l in 1..=last {
            colors = pr
                .interpolate(l, &colors)
                .map_err(|e| subdiv_error(name, e))?;
        }
    }
    let interpolate = nanos(t);

    // Normals of the input are not refined: with `limit` (Catmull-Clark and Loop, whose
    // limit tangents exist) they are recomputed from the limit surface, else dropped.
    let with_normals = data.face_normals.is_some()
        && job.limit
        && matches!(job.scheme, SchemeKind::CatmullClark | SchemeKind::Loop);
    if data.face_normals.is_some() && !with_normals {
        crate::warn(format!(
            "{name}: the input's normals are dropped: {}",
            normals_dropped_because(job.scheme, job.limit)
        ));
    }
    let t = Instant::now();
    let mut normals = Vec::new();
    if job.limit {
        let mut lim = vec![[0.0; 3]; pos.len()];
        if with_normals {
            normals = vec![[0.0; 3]; pos.len()];
            pr.limit_normals(last, &pos, &mut lim, &mut normals)
                .map_err(|e| subdiv_error(name, e))?;
        } else {
            // A vertex without a limit rule (a dual scheme's boundary, a sqrt(3) dart)
            // keeps its refined position, with a warning.
            lim.clone_from(&pos);
            let defined = pr
                .limit_where_defined(last, &pos, &mut lim, None)
                .map_err(|e| subdiv_error(name, e))?;
            if let Some(first) = defined.iter().position(|&d| !d) {
                let missing = defined.iter().filter(|&&d| !d).count();
                crate::warn(format!(
                    "{name}: {missing} of {} vertices have no limit rule in the {} scheme (the first: vertex {first}) and keep their refined positions",
                    defined.len(),
                    job.scheme.name()
                ));
            }
        }
        pos = lim;
        if !colors.is_empty() {
            let mut lim = colors.clone();
            pr.limit_where_defined(last, &colors, &mut lim, None)
                .map_err(|e| subdiv_error(name, e))?;
            colors = lim;
        }
        step();
    }
    let limit = if job.limit { nanos(t) } else { 0 };
    // The last level's tags from its sharp features (for the quad and triangle splits
    // computed from its parent: its edges are never built) and its faces' hole flags; its
    // edge count by the refiner's arithmetic.
    let t = Instant::now();
    let faces = r.faces(last);
    let holes = (0..faces.len())
        .filter(|&f| faces.is_hole(f))
        .map(|f| f as u32)
        .collect();
    // Sharpness only decays, and non-manifold features are sharp from the base: a base
    // level with no crease or corner to carry on has none at the last level either (not
    // looked for there: for the splits that write only faces that would build the level).
    let base_tags = level_tags(&r.sharp_features(0), Vec::new(), job);
    let tags = if base_tags.creases.is_empty() && base_tags.corners.is_empty() {
        SubdivTags { holes, ..base_tags }
    } else {
        level_tags(&r.sharp_features(last), holes, job)
    };
    let output = Counts {
        vertices: r.num_vertices(last),
        edges: if job.count_edges {
            r.estimate(last).last().map_or(0, |e| e.edges)
        } else {
            0
        },
        faces: faces.len(),
    };
    // Groups, objects, materials and smoothing groups: every face takes its base face's.
    let attributes = if data.attributes.is_empty() {
        Default::default()
    } else {
        let base_faces = r.base_faces(last).map_err(|e| subdiv_error(name, e))?;
        data.attributes
            .for_faces(&base_faces)
            .map_err(|e| CliError::Internal(format!("{name}: {e}")))?
    };
    let faces = r.faces(last);
    let mut tags = tags;
    let (texcoords, face_texcoords) = match uvs {
        Some((uv, idx)) => {
            // The mode goes with the UVs, so that the output re-reads with the same channel.
            tags.face_varying_interpolate_boundary = Some(mode.tag());
            (uv, Some(idx))
        }
        None => (Vec::new(), None),
    };
    let out = ObjData {
        positions: pos,
        texcoords,
        face_sizes: faces.iter().map(|f| f.len() as u32).collect(),
        face_vertices: faces.vertices().to_vec(),
        face_texcoords,
        face_normals: with_normals.then(|| faces.vertices().to_vec()),
        normals,
        vertex_colors: colors.iter().map(|c| c.map(|x| x as f32)).collect(),
        tags,
        attributes,
        ..Default::default()
    };
    // Freeing every level is part of the run: timed here, not after the phases.
    drop(r);
    let assemble = nanos(t);
    Ok(Subdivided {
        data: out,
        input: base,
        output,
        times: Timings {
            build,
            refine,
            interpolate,
            limit,
            assemble,
        },
    })
}

/// Why `krpa subdivide` drops the input's normals (see [`subdivide`]).
pub fn normals_dropped_because(scheme: SchemeKind, limit: bool) -> String {
    if matches!(scheme, SchemeKind::CatmullClark | SchemeKind::Loop) {
        "refined normals are recomputed from the limit surface only with --limit".to_string()
    } else if limit {
        format!(
            "normals are recomputed from the limit surface for catmull-clark and loop only, not for {}",
            scheme.name()
        )
    } else {
        format!(
            "normals are recomputed from the limit surface with --limit for catmull-clark and loop only, not for {}",
            scheme.name()
        )
    }
}

/// The tags that describe a level as a new base mesh: its sharp features `sharp` (less
/// what the boundary mode implies) and its hole faces `holes`.
fn level_tags(sharp: &krpa_subdiv::SharpFeatures, holes: Vec<u32>, job: &Job) -> SubdivTags {
    let o = job.options;
    let implied_boundary = o.boundary != BoundaryInterpolation::None;
    let creases = sharp
        .edges
        .iter()
        .filter(|e| !(implied_boundary && e.boundary))
        .map(|e| EdgeCrease {
            v0: e.vertices[0],
            v1: e.vertices[1],
            sharpness: sharpness_f64(e.sharpness),
        })
        .collect();
    let corner_implied = |v: &krpa_subdiv::SharpVertex| {
        o.boundary == BoundaryInterpolation::EdgeAndCorner && v.boundary && v.num_faces == 1
    };
    let corners = sharp
        .vertices
        .iter()
        .filter(|v| !corner_implied(v))
        .map(|v| (v.vertex as u32, sharpness_f64(v.sharpness)))
        .collect();
    let mut tags = SubdivTags {
        creases,
        corners,
        holes,
        ..Default::default()
    };
    krpa_subdiv::options_to_tags(&o, &mut tags);
    // `smoothtriangles` only means something to Catmull-Clark.
    if job.scheme != SchemeKind::CatmullClark {
        tags.smooth_triangles = None;
    }
    tags
}

/// The crease and corner tags of an OBJ file as the flat arrays a [`TopologyDescriptor`]
/// borrows (one conversion for `subdivide`, `eval` and `tessellate`).
pub struct TagArrays {
    creases: Vec<[u32; 2]>,
    crease_sharpness: Vec<f32>,
    corners: Vec<u32>,
    corner_sharpness: Vec<f32>,
}

impl TagArrays {
    /// The arrays of `data`'s tags.
    pub fn of(data: &ObjData) -> Self {
        let tags = &data.tags;
        TagArrays {
            creases: tags.creases.iter().map(|c| [c.v0, c.v1]).collect(),
            crease_sharpness: tags.creases.iter().map(|c| c.sharpness as f32).collect(),
            corners: tags.corners.iter().map(|c| c.0).collect(),
            corner_sharpness: tags.corners.iter().map(|c| c.1 as f32).collect(),
        }
    }

    /// The descriptor of `data`'s faces with these creases and corners and its holes.
    pub fn descriptor<'a>(&'a self, data: &'a ObjData) -> TopologyDescriptor<'a> {
        TopologyDescriptor::new(data.positions.len(), &data.face_sizes, &data.face_vertices)
            .with_creases(&self.creases, &self.crease_sharpness)
            .with_corners(&self.corners, &self.corner_sharpness)
            .with_holes(&data.tags.holes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use krpa_mesh::tags::InterpolateBoundary;

    #[test]
    fn budget_projection_counts_like_the_refiner() {
        // A cube refined 10 times by Catmull-Clark: 6 * 4^10 faces.
        let cube = crate::gallery::cube_for_tests();
        let d = TopologyDescriptor::new(8, &cube.face_sizes, &cube.face_vertices);
        let r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
        let est = r.estimate(10);
        assert_eq!(est[10].faces, 6 << 20);
        assert_eq!(over_budget(&est, 10, usize::MAX), None);
        let (level, bytes) = over_budget(&est, 10, 1 << 20).unwrap();
        assert!((4..=6).contains(&level), "{level}");
        assert!(bytes > 1 << 20);
        assert_eq!(human_bytes(512), "512 bytes");
        assert_eq!(human_bytes(3 << 30), "3.0 GiB (3221225472 bytes)");
    }

    #[test]
    fn the_library_memory_guard_is_bad_input_with_the_estimate() {
        let e = subdiv_error(
            "m.obj",
            SubdivError::MemoryBudget {
                level: 7,
                estimated: 5 << 30,
                budget: 4 << 30,
            },
        );
        match e {
            CliError::BadInput(m) => {
                assert!(m.contains("level 7") && m.contains("5.0 GiB"), "{m}");
                assert!(m.starts_with("m.obj: "), "{m}");
            }
            CliError::Internal(m) => panic!("internal: {m}"),
        }
        let e = subdiv_error(
            "m.obj",
            SubdivError::NoSuchLevel {
                level: 3,
                levels: 1,
            },
        );
        assert!(matches!(e, CliError::Internal(_)));
        // The guard of the refiner itself, below the run's own estimate.
        let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
        let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
        r.set_memory_budget(1000);
        let e = subdiv_error("q.obj", r.refine_uniform(5).unwrap_err());
        assert!(matches!(e, CliError::BadInput(ref m) if m.contains("needs about")));
    }

    #[test]
    fn level_zero_is_the_base_mesh_with_its_tags() {
        let mut d = crate::gallery::cube_for_tests();
        d.tags.creases.push(EdgeCrease {
            v0: 4,
            v1: 5,
            sharpness: 2.5,
        });
        let job = Job::new(SchemeKind::CatmullClark, Options::default(), 0);
        let s = subdivide(&d, "cube", &job, || {}).unwrap();
        assert_eq!(s.data.positions, d.positions);
        assert_eq!(s.data.face_vertices, d.face_vertices);
        assert_eq!(s.data.tags.creases, d.tags.creases);
        assert_eq!(s.input, s.output);
        assert_eq!(
            s.data.tags.interpolate_boundary,
            Some(InterpolateBoundary::EdgeOnly)
        );
    }

    #[test]
    fn memory_budgets_parse_with_units_and_checked_products() {
        assert_eq!(parse_memory_budget("1500000"), Ok(1_500_000));
        assert_eq!(parse_memory_budget("512M"), Ok(512 << 20));
        assert_eq!(parse_memory_budget("4G"), Ok(4 << 30));
        assert_eq!(parse_memory_budget("4gib"), Ok(4 << 30));
        assert_eq!(parse_memory_budget("64k"), Ok(64 << 10));
        for bad in [
            "",
            "M",
            "4X",
            "-1",
            "1.5G",
            "0",
            "0G",
            "99999999999999999999",
            "99999999999T",
        ] {
            assert!(parse_memory_budget(bad).is_err(), "{bad}");
        }
        assert_eq!(parse_precision("f32"), Ok(krpa_mesh::Precision::F32));
        assert!(parse_precision("f64").is_err());
    }

    #[test]
    fn sharpness_prints_short() {
        assert_eq!(sharpness_f64(0.3), 0.3);
        assert_eq!(sharpness_f64(10.0), 10.0);
    }
}
