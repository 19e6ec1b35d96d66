//! The `krpa` command: inspect, convert, render and subdivide meshes, and draw the gallery
//! of krpa's figures.
//!
//! ## Place in the layers
//!
//! The top of the stack: depends on every layer (krpa-core, -basis, -curve, -patch, -tri,
//! -implicit, -mesh, -scheme, -subdiv, -render) and only parses arguments, reports and
//! prints; nothing depends on it.
//!
//! ```text
//! $ krpa tessellate --rate 4 cube.obj -o cube.glb   # the format by the extension
//! $ krpa info --json cube.stl                       # {"format": "stl", "faces": ..., ...}
//! ```
//!
//! (a binary crate has no doctests: `tests/eval.rs` and `tests/formats.rs` run these
//! commands and check their output and exit codes).
//!
//! Exit codes: 0 success; 2 usage error (from the argument parser); 3 bad input (a file
//! that cannot be read or is not a valid mesh, an unsupported file extension, an output
//! path that cannot be written, a mesh the scheme cannot take such as quads for Loop, a
//! subdivision whose estimated memory passes the budget); 4 internal (a feature this build does not have yet, such
//! as a subdivision scheme whose engine has not landed, or a bug). Every error is one line
//! on stderr.
//!
//! The command's own faults: an unwritable stderr is ignored (the exit code still tells);
//! a closed stdout pipe (`krpa info x.obj | head -c1`) ends the command quietly with exit 0,
//! as `cat` and `ls` end under SIGPIPE without a message; any other stdout failure (a full
//! disk, `> /dev/full`) is exit 3 with one line on stderr. SIGINT, SIGTERM and SIGHUP
//! remove the temporary file of an output being written (`.NAME.PID.tmp`) and then end
//! the process as the signal does by default; SIGKILL cannot be caught, so it leaves that
//! temporary file (never a partial output under the real name). Inputs must be regular
//! files or pipes (a device such as `/dev/zero` is bad input) within the memory budget;
//! an output that is a symlink is written through to its target, the link kept.
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

use std::io::Write as _;
use std::sync::Mutex;

/// Warnings of the running command, printed by [`flush_warnings`]: after the work (so
/// that they do not break a progress bar) and, when the run fails, after its error line.
static WARNINGS: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// Keeps a warning for [`flush_warnings`] (printed as `krpa: warning: MSG`).
pub fn warn(msg: String) {
    WARNINGS.lock().unwrap_or_else(|e| e.into_inner()).push(msg);
}

/// Prints the warnings kept so far on stderr, in the order they were given.
pub fn flush_warnings() {
    let w = std::mem::take(&mut *WARNINGS.lock().unwrap_or_else(|e| e.into_inner()));
    for m in w {
        eprintln!("krpa: warning: {}", m.replace('\n', " "));
    }
}

/// The first error writing to stdout; later output is dropped.
static STDOUT_ERROR: Mutex<Option<std::io::Error>> = Mutex::new(None);

/// Writes one line to stdout without panicking: a failure is kept for [`main`] to report.
pub fn print_out(args: std::fmt::Arguments<'_>) {
    let mut failed = STDOUT_ERROR.lock().unwrap_or_else(|e| e.into_inner());
    if failed.is_none()
        && let Err(e) = writeln!(std::io::stdout().lock(), "{args}")
    {
        *failed = Some(e);
    }
}

/// Standard output as a [`std::io::Write`] that never fails: the first error is kept for [`main`]
/// to report, as [`print_out`] does (a closed pipe ends quietly, a full disk is exit 3), and
/// later bytes are dropped. Mesh files written to `-` go through it.
pub struct StdoutSink;

impl std::io::Write for StdoutSink {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let mut failed = STDOUT_ERROR.lock().unwrap_or_else(|e| e.into_inner());
        if failed.is_none()
            && let Err(e) = std::io::stdout().lock().write_all(buf)
        {
            *failed = Some(e);
        }
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        let mut failed = STDOUT_ERROR.lock().unwrap_or_else(|e| e.into_inner());
        if failed.is_none()
            && let Err(e) = std::io::stdout().lock().flush()
        {
            *failed = Some(e);
        }
        Ok(())
    }
}

/// Writes one line to stderr, ignoring failure (there is nowhere left to report it).
pub fn print_err(args: std::fmt::Arguments<'_>) {
    let _ = writeln!(std::io::stderr().lock(), "{args}");
}

// These two shadow the standard macros in every module of this crate (declared below), so
// that no output of the command can panic on a closed or full stream, which the standard
// macros do (and a panic while reporting a panic aborts).
macro_rules! println {
    () => { $crate::print_out(format_args!("")) };
    ($($t:tt)*) => { $crate::print_out(format_args!($($t)*)) };
}
macro_rules! eprintln {
    () => { $crate::print_err(format_args!("")) };
    ($($t:tt)*) => { $crate::print_err(format_args!($($t)*)) };
}

/// Removes the temporary files of outputs being written when SIGINT, SIGTERM or SIGHUP
/// arrives, then ends the process as that signal does by default.
fn install_signal_cleanup() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(sig) = signals.forever().next() {
            krpa_mesh::remove_temporary_files();
            let _ = signal_hook::low_level::emulate_default_handler(sig);
            std::process::exit(128 + sig);
        }
    });
}

mod commands;
mod engine;
mod eval;
mod gallery;
mod info;
mod meshio;
mod own;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use krpa_render::View;

/// `--precision` of the OBJ writer (krpa-mesh's [`krpa_mesh::Precision`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PrecisionArg {
    /// The shortest decimal that reads back as the same f64.
    Shortest,
    /// The shortest decimal that reads back as the same f32.
    F32,
}

impl From<PrecisionArg> for krpa_mesh::Precision {
    fn from(p: PrecisionArg) -> Self {
        match p {
            PrecisionArg::Shortest => krpa_mesh::Precision::Shortest,
            PrecisionArg::F32 => krpa_mesh::Precision::F32,
        }
    }
}

/// A failure, with the exit code it maps to.
#[derive(Debug)]
pub enum CliError {
    /// Exit code 3: the input (or the output path) is bad.
    BadInput(String),
    /// Exit code 4: internal error or a feature not built yet.
    Internal(String),
}

impl CliError {
    fn code(&self) -> u8 {
        match self {
            CliError::BadInput(_) => 3,
            CliError::Internal(_) => 4,
        }
    }
    fn message(&self) -> &str {
        match self {
            CliError::BadInput(m) | CliError::Internal(m) => m,
        }
    }
}

const EXIT_CODES: &str = "Exit codes: 0 ok, 2 usage, 3 bad input (unreadable or invalid file, unsupported \
extension, unwritable output, a mesh the scheme cannot take, a run over the memory budget), 4 internal (including features not built yet).";

#[derive(Parser, Debug)]
#[command(
    name = "krpa",
    version,
    about = "Curves, surfaces and subdivision surfaces: inspect, convert, render and subdivide meshes",
    after_help = EXIT_CODES
)]
struct Cli {
    /// The format of `-` (standard input or output), for any command's mesh paths.
    #[arg(long, global = true, value_enum)]
    format: Option<meshio::Format>,
    #[command(subcommand)]
    command: Command,
}

/// Subdivision schemes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Scheme {
    /// Catmull-Clark (quads).
    CatmullClark,
    /// Loop (triangles).
    Loop,
    /// Bilinear (linear splitting).
    Bilinear,
    /// Doo-Sabin (dual quads).
    DooSabin,
    /// Mid-edge (dual).
    MidEdge,
    /// Modified butterfly (interpolating triangles).
    Butterfly,
    /// Kobbelt (interpolating quads).
    Kobbelt,
    /// sqrt(3) (Kobbelt's triangle scheme).
    Sqrt3,
    /// Interpolating sqrt(3) (Labsik and Greiner; closed triangle meshes).
    #[value(name = "interpolating-sqrt3")]
    InterpolatingSqrt3,
}

impl Scheme {
    /// The name as written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Scheme::CatmullClark => "catmull-clark",
            Scheme::Loop => "loop",
            Scheme::Bilinear => "bilinear",
            Scheme::DooSabin => "doo-sabin",
            Scheme::MidEdge => "mid-edge",
            Scheme::Butterfly => "butterfly",
            Scheme::Kobbelt => "kobbelt",
            Scheme::Sqrt3 => "sqrt3",
            Scheme::InterpolatingSqrt3 => "interpolating-sqrt3",
        }
    }
}

/// Boundary interpolation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Boundary {
    /// Boundary faces do not produce limit surface.
    None,
    /// Boundary edges are sharp.
    EdgeOnly,
    /// Boundary edges are sharp and corners (vertices of one face) are kept.
    EdgeAndCorner,
}

/// Crease sharpness decay.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Creasing {
    /// Sharpness decreases by one per level.
    Uniform,
    /// Chaikin's averaging of neighbouring sharpness.
    Chaikin,
}

/// Loop's smooth vertex weight.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum LoopWeights {
    /// Loop's original weight, as OpenSubdiv.
    Loop,
    /// Warren's 3 / (8 n) (3/16 at valence 3).
    Warren,
}

/// The mid-edge scheme's weights.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MidEdgeWeights {
    /// Every new vertex at its edge's midpoint (Peters and Reif's basic scheme, OpenMesh's).
    Basic,
    /// The improved circulant mask at faces of other than four sides.
    Improved,
}

/// `WIDTHxHEIGHT`, checked against the renderer's own limits (with the supersampling
/// `render` uses), so that every size accepted here renders.
fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || {
        format!(
            "size `{s}` is not WIDTHxHEIGHT with each side 1 to {}",
            krpa_render::MAX_SIDE
        )
    };
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.parse().map_err(|_| bad())?;
    let h: u32 = h.parse().map_err(|_| bad())?;
    krpa_render::check_image_size(w, h, krpa_render::RenderOptions::default().supersample)
        .map_err(|e| e.to_string())?;
    Ok((w, h))
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Subdivide a mesh N times with a scheme and write the result.
    #[command(
        after_help = "Schemes built: catmull-clark, loop (triangle meshes only) and bilinear, by krpa-subdiv (equal to OpenSubdiv); sqrt3 (triangles; Kobbelt's boundary rule, equal to OpenMesh and CGAL on untagged meshes), doo-sabin (equal to CGAL), butterfly (modified butterfly, triangles, equal to OpenMesh), mid-edge (Peters and Reif's basic scheme, equal to OpenMesh's midpoint), kobbelt (Kobbelt's interpolatory quad scheme on quad meshes: interior vertices of any valence from 3, through virtual points; boundary vertices of any valence, the grid lines from the interior ending there) and interpolating-sqrt3 (Labsik and Greiner's, triangles, their boundary kept in odd steps and trisected by the ternary four-point rule in even ones, equal to OpenMesh on closed meshes and on open ones without faces of two boundary edges), by krpa-subdiv's engine with their own splits. All six take crease and corner tags and write the decayed ones: sqrt3 and interpolating-sqrt3 refine a crease as their boundary (kept in odd steps, trisected by the ternary cubic B-spline rule, resp. the ternary four-point rule, in even ones; sharpness decays by one per two steps; interpolating-sqrt3 refines sharpness below 1 as smooth), butterfly and kobbelt by the four-point rule along the crease chain (sharpness decays by one per step, --creasing chaikin as in OpenSubdiv), doo-sabin and mid-edge by Chaikin's rule (the quadratic B-spline: a crease edge's two faces share its points at 1/4 and 3/4; sharpness decays by one per step; a semi-sharp edge below 1 pulls doo-sabin's corner points towards them and leaves mid-edge's midpoints as they are; their boundaries stay CGAL's and OpenMesh's), semi-sharp values blend as in OpenSubdiv and sharp corners stay fixed. All six take hole tags and the three boundary modes: a hole face is refined as if it were there (every point as without it, as OpenSubdiv refines holes) and its child faces are holes; for sqrt3, interpolating-sqrt3, doo-sabin and mid-edge, whose child faces straddle parent faces, every child face that overlaps a hole face is a hole (for doo-sabin and mid-edge the faces left are those of the mesh without the hole faces); --boundary none makes the faces at the boundary holes, as OpenSubdiv does; edge-and-corner keeps the corners of one face as sharp corners where the scheme has a boundary rule (doo-sabin and mid-edge make no boundary faces, so there it equals edge-only). --limit through krpa-subdiv's limits: sqrt3 by Kobbelt's limit mask inside and the ternary cubic B-spline's limit on the boundary and on creases (a sharp corner is its own limit; a semi-sharp edge below 1 has no limit rule; on an open or creased mesh refined an odd number of levels the interior vertices of faces on the boundary or a crease have no rule: bad input naming the vertex; use an even level count), the interpolating butterfly, kobbelt and interpolating-sqrt3 by the points themselves (every refined point is on the limit surface, so --limit writes the same points); doo-sabin and mid-edge have their limit points at faces, not vertices, so --limit exits 4 for them.

Boundary mode and crease method come from the file's tags (OBJ `t interpolateboundary` 0 none, 1 edge-and-corner, 2 edge-only; `t creasemethod` normal or chaikin), else edge-only and uniform; the flags override them. `t smoothtriangles` chooses Catmull-Clark's triangle weights. Creases, corners and holes from the tags go to the refiner.

The output is the last level: its faces (hole faces stay, tagged `t hole`, as OpenSubdiv refines and tags them; OFF and PLY cannot tag them, so there they are left out), its creases and corners with their decayed sharpness, and the boundary, crease-method and triangle tags used, so that subdividing it again continues the same surface. Texture coordinates and normals are not refined and not written.

--threads sets the worker threads of refinement and interpolation, for every scheme (default: one per core); the results do not depend on it. A run whose estimated memory (every level's topology, positions, output) passes --memory-budget (default 4 GiB) stops before refining, with exit code 3 and the estimate; krpa-subdiv holds each level's topology to the same budget. --precision f32 writes OBJ numbers as the shortest decimals that read back as the same f32 (other formats ignore it, with a warning). --stats prints one JSON line: scheme, levels, limit, threads, memory_budget, precision, input and output {vertices, edges, faces} (base and last level), and ns {read, build, refine, interpolate, limit, assemble, write, total}, whose phases add up to total (the wall time of the command up to the stats line). Progress bars for refining, interpolating and writing are drawn on a terminal for large runs. Warnings are printed after the work; when the run fails, after its error line."
    )]
    Subdivide {
        /// The scheme.
        #[arg(long, value_enum)]
        scheme: Scheme,
        /// Number of refinement levels (0 to 10).
        #[arg(long, value_parser = clap::value_parser!(u32).range(0..=10))]
        levels: u32,
        /// Boundary interpolation (default: the file's tag, else edge-only).
        #[arg(long, value_enum)]
        boundary: Option<Boundary>,
        /// Crease sharpness decay (default: the file's tag, else uniform).
        #[arg(long, value_enum)]
        creasing: Option<Creasing>,
        /// Loop's smooth vertex weight: loop (the original, OpenSubdiv's; default) or warren
        /// (3 / (8 n)); --scheme loop only. No file tag holds it.
        #[arg(long, value_enum)]
        loop_weights: Option<LoopWeights>,
        /// The mid-edge scheme's weights: basic (every new vertex at its edge's midpoint;
        /// default) or improved (at faces of other than four sides a circulant mask that
        /// gives the regular contraction 1/2 per two steps); --scheme mid-edge only.
        #[arg(long, value_enum)]
        mid_edge_weights: Option<MidEdgeWeights>,
        /// Interpolation of the texture coordinates (OBJ `vt`, refined as face-varying data
        /// with their seams): none, corners-only, corners-plus1, corners-plus2, boundaries
        /// or all (default: the file's facevaryinginterpolateboundary tag, else all).
        #[arg(long, value_name = "MODE", value_parser = engine::parse_fvar_mode)]
        fvar_mode: Option<krpa_scheme::FVarLinearInterpolation>,
        /// Write the limit positions of the last level instead of its refined positions.
        #[arg(long)]
        limit: bool,
        /// Worker threads (1 to 256; default: one per core) for refinement and interpolation.
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=256))]
        threads: Option<u32>,
        /// Print one JSON line of counts and phase times (nanoseconds) to stderr.
        #[arg(long)]
        stats: bool,
        /// Memory the run may use: bytes, or a number with K, M, G or T (powers of 1024),
        /// e.g. 512M or 4G (default 4G).
        #[arg(long, value_name = "SIZE", value_parser = engine::parse_memory_budget)]
        memory_budget: Option<usize>,
        /// Numbers in OBJ output: shortest (reads back as the same f64) or f32 (the shortest
        /// that reads back as the same f32, about half the bytes).
        #[arg(long, value_name = "shortest|f32", default_value = "shortest", value_parser = engine::parse_precision)]
        precision: krpa_mesh::Precision,
        /// Input mesh (.obj, .off or .ply).
        input: PathBuf,
        /// Output mesh (.obj, .off or .ply).
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Print counts, Euler characteristic, genus, components, boundary loops, histograms,
    /// creases, non-manifold elements and the bounding box of a mesh.
    Info {
        /// Input mesh (.obj, .off, .ply or .stl; `-` with --format).
        input: PathBuf,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Convert a mesh between OBJ, OFF, PLY and STL, or export it as glTF (by extension).
    #[command(
        after_help = "Formats by extension: .obj, .off, .ply (ASCII up to 10000 vertices plus faces, binary little-endian beyond), .stl (read ASCII or binary, written binary), .gltf and .glb (glTF 2.0, written only; normals and texture coordinates kept, polygons cut into fans). `-` reads standard input or writes standard output, with --format. OFF and STL hold no subdivision tags or texture coordinates, OFF no normals; PLY holds texture coordinates (per vertex, or per corner at seams), normals and colours but no tags; OBJ holds no colours. When a conversion drops something, one note on stderr says what."
    )]
    Convert {
        /// Input mesh (.obj, .off, .ply or .stl; `-` with --format).
        input: PathBuf,
        /// Output mesh (.obj, .off, .ply, .stl, .gltf or .glb; `-` with --format; .ply is ASCII
        /// for small meshes, binary for large).
        output: PathBuf,
        /// Digits of the OBJ output's floats: `shortest` reads back as the same f64 (up to 17
        /// significant digits), `f32` as the same f32 (up to 9; about half the bytes).
        #[arg(long, value_enum, default_value_t = PrecisionArg::Shortest)]
        precision: PrecisionArg,
    },
    /// Cut every polygon of a mesh into triangles.
    Triangulate {
        /// Input mesh (.obj, .off, .ply or .stl; `-` with --format).
        input: PathBuf,
        /// Output mesh (by extension; `-` with --format).
        output: PathBuf,
        /// Digits of the OBJ output's floats (as for `krpa convert`).
        #[arg(long, value_enum, default_value_t = PrecisionArg::Shortest)]
        precision: PrecisionArg,
        /// Ear clipping in the plane of each face (for non-convex polygons) instead of fans
        /// from the first corner.
        #[arg(long)]
        ears: bool,
    },
    /// Render a mesh to PNG: shaded faces, creases highlighted, optional wireframe.
    Render {
        /// Input mesh (.obj, .off or .ply).
        input: PathBuf,
        /// Output image (.png).
        #[arg(short, long)]
        output: PathBuf,
        /// Subdivide first with this scheme (needs --levels; the file's tags give boundary
        /// mode and crease method).
        #[arg(long, value_enum, requires = "levels")]
        scheme: Option<Scheme>,
        /// Subdivision levels for --scheme (0 to 10).
        #[arg(long, requires = "scheme", value_parser = clap::value_parser!(u32).range(0..=10))]
        levels: Option<u32>,
        /// Draw every polygon edge.
        #[arg(long)]
        wireframe: bool,
        /// Smooth shading with vertex normals.
        #[arg(long)]
        smooth: bool,
        /// Perspective camera (default: orthographic).
        #[arg(long)]
        perspective: bool,
        /// Image size WIDTHxHEIGHT.
        #[arg(long, default_value = "800x600", value_parser = parse_size)]
        size: (u32, u32),
        /// View: front, back, left, right, top, bottom, iso or AZIMUTH,ELEVATION (degrees).
        #[arg(long, default_value = "iso", value_parser = clap::value_parser!(View))]
        view: View,
    },
    /// Evaluate the exact limit surface (Catmull-Clark or Loop) on a grid per face or at
    /// listed (face, u, v).
    #[command(
        after_help = "--grid K: every base face with a limit surface on a K x K grid (u = i/(K-1), v = j/(K-1), i fastest), one block of vertices per face in face order (an n-gon: one K x K block per sub-face in corner order, Bfr's sub-face parameterisation), written as a mesh with each block's grid faces and exact normals (the layout of OpenSubdiv Bfr's tutorial grids). Holes and boundary faces under boundary none are skipped. When the input OBJ has texture coordinates (vt on every corner), they are evaluated on the same grid as face-varying data, as OpenSubdiv's Bfr does (the limit of the UV topology, seams as boundaries, --fvar-mode deciding what is linear), and written as vt with f v/vt/vn. --at FILE: lines `face u v` (blank lines and # comments skipped), one JSON object per line with position, du and dv (and duu, duv, dvv with --derivatives; \"irregular\": true at an extraordinary vertex, where du and dv are its limit tangents; \"uv\": [u, v] when the input has texture coordinates, and \"uv_du\", \"uv_dv\" with --derivatives); on an n-gon (u, v) is Bfr's: sub-face k is the half-tile at (k % udim, k / udim), udim = 2 below 5 sides, 3 below 10, else 1 + floor(sqrt(n - 1)). Loop (--scheme loop): triangles, barycentric (u, v) (corner 0 at (0, 0), corner 1 at (1, 0), corner 2 at (0, 1)); --grid K gives the points i + j <= K-1 in rows of increasing j (u = i/(K-1), v = j/(K-1)), K (K + 1) / 2 per face, with the grid's triangles. A bad (face, u, v), a hole or a face without a limit is bad input (3); other schemes are not built yet (4). tessellate splits Catmull-Clark non-quads into Bfr's sub-faces of rate/2 x rate/2 quads (an odd rate there is bad input)."
    )]
    Eval {
        /// The scheme: catmull-clark or loop.
        #[arg(long, value_enum, default_value = "catmull-clark")]
        scheme: Scheme,
        /// Boundary interpolation (default: the file's tag, else edge-only).
        #[arg(long, value_enum)]
        boundary: Option<Boundary>,
        /// Crease sharpness decay (default: the file's tag, else uniform).
        #[arg(long, value_enum)]
        creasing: Option<Creasing>,
        /// A K x K grid per face (2 to 1024).
        #[arg(long, value_parser = clap::value_parser!(u32).range(2..=1024), conflicts_with = "at", required_unless_present = "at")]
        grid: Option<u32>,
        /// A file of `face u v` lines.
        #[arg(long)]
        at: Option<PathBuf>,
        /// Also write second derivatives (with --at).
        #[arg(long)]
        derivatives: bool,
        /// Interpolation of the texture coordinates (OBJ `vt`, evaluated as face-varying data
        /// with their seams, as OpenSubdiv's Bfr): none, corners-only, corners-plus1,
        /// corners-plus2, boundaries or all (default: the file's
        /// facevaryinginterpolateboundary tag, else all).
        #[arg(long, value_name = "MODE", value_parser = engine::parse_fvar_mode)]
        fvar_mode: Option<krpa_scheme::FVarLinearInterpolation>,
        /// Input mesh (.obj, .off or .ply).
        input: PathBuf,
        /// Output: a mesh for --grid, JSON lines for --at.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Tessellate the exact limit surface (Catmull-Clark quads, Loop triangles) into a watertight mesh.
    #[command(
        after_help = "--rate N: an N x N grid per base face (default 8), vertices on shared edges and corners evaluated once and shared, so the mesh is closed where the input is. --tolerance T: Catmull-Clark quad meshes get one rate per base edge, the smallest (up to 1024) whose segments stay within T of the limit curve of the edge at their middles, each face's interior at the largest of its edges' rates and its outer ring stitched with triangles, welded; Loop and meshes with non-quads get the smallest uniform rate 1, 2, 4, ... 1024 whose cells stay within T of the surface at their centres and edge midpoints. Positions and normals are exact."
    )]
    Tessellate {
        /// The scheme: catmull-clark (quads) or loop (triangles).
        #[arg(long, value_enum, default_value = "catmull-clark")]
        scheme: Scheme,
        /// Quads per face edge (1 to 1024).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024), conflicts_with = "tolerance")]
        rate: Option<u32>,
        /// Chordal tolerance, in the mesh's units.
        #[arg(long)]
        tolerance: Option<f64>,
        /// Boundary interpolation (default: the file's tag, else edge-only).
        #[arg(long, value_enum)]
        boundary: Option<Boundary>,
        /// Crease sharpness decay (default: the file's tag, else uniform).
        #[arg(long, value_enum)]
        creasing: Option<Creasing>,
        /// Input mesh (.obj, .off or .ply).
        input: PathBuf,
        /// Output mesh (.obj, .off or .ply).
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Draw the figures of the lectures krpa implements into a folder, with index.html.
    Gallery {
        /// Output folder (created if missing).
        #[arg(long, default_value = "gallery")]
        out: PathBuf,
    },
}

fn run(cli: Cli) -> Result<(), CliError> {
    meshio::set_stdio_format(cli.format);
    match cli.command {
        Command::Subdivide {
            scheme,
            levels,
            boundary,
            creasing,
            loop_weights,
            mid_edge_weights,
            fvar_mode,
            limit,
            threads,
            stats,
            memory_budget,
            precision,
            input,
            output,
        } => commands::subdivide(&commands::SubdivideArgs {
            scheme,
            levels,
            boundary,
            creasing,
            loop_weights,
            mid_edge_weights,
            fvar_mode,
            limit,
            threads,
            stats,
            memory_budget: memory_budget.unwrap_or(krpa_subdiv::DEFAULT_MEMORY_BUDGET),
            precision,
            input,
            output,
        }),
        Command::Info { input, json } => info::info(&input, json),
        Command::Convert {
            input,
            output,
            precision,
        } => commands::convert(&input, &output, precision.into()),
        Command::Triangulate {
            input,
            output,
            precision,
            ears,
        } => commands::triangulate(&input, &output, ears, precision.into()),
        Command::Render {
            input,
            output,
            scheme,
            levels,
            wireframe,
            smooth,
            perspective,
            size,
            view,
        } => commands::render(&commands::RenderArgs {
            input,
            output,
            scheme,
            levels,
            wireframe,
            smooth,
            perspective,
            size,
            view,
        }),
        Command::Eval {
            scheme,
            boundary,
            creasing,
            grid,
            at,
            derivatives,
            fvar_mode,
            input,
            output,
        } => eval::eval(&eval::EvalArgs {
            scheme,
            boundary,
            creasing,
            samples: match (grid, at) {
                (Some(k), _) => eval::Samples::Grid(k),
                (None, Some(p)) => eval::Samples::At(p),
                (None, None) => eval::Samples::Grid(2),
            },
            derivatives,
            fvar_mode,
            input,
            output,
        }),
        Command::Tessellate {
            scheme,
            rate,
            tolerance,
            boundary,
            creasing,
            input,
            output,
        } => eval::tessellate(scheme, rate, tolerance, boundary, creasing, &input, &output),
        Command::Gallery { out } => gallery::gallery(&out),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // clap prints help to stdout and errors to stderr; neither may panic.
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    install_signal_cleanup();
    // A panic is a bug: report it on one line and exit with code 4.
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".to_string());
        let at = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!("krpa: internal error: {}{at}", msg.replace('\n', " "));
    }));
    let result = std::panic::catch_unwind(|| run(cli));
    if !matches!(result, Ok(Err(_))) {
        flush_warnings();
    }
    let flushed = std::io::stdout().flush();
    let stdout_error = STDOUT_ERROR
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .take()
        .or(flushed.err());
    match result {
        Ok(Ok(())) => match stdout_error {
            None => ExitCode::SUCCESS,
            // The reader went away (`| head`): end quietly, as other Unix tools do.
            Some(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
            Some(e) => {
                eprintln!("krpa: cannot write to standard output: {e}");
                ExitCode::from(3)
            }
        },
        Ok(Err(e)) => {
            // The error that ends the run first, then what was said along the way.
            eprintln!("krpa: {}", e.message().replace('\n', " "));
            flush_warnings();
            ExitCode::from(e.code())
        }
        Err(_) => ExitCode::from(4),
    }
}
