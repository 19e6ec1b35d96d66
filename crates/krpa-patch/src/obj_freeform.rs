//! The free-form part of Wavefront OBJ: rational and polynomial Bezier and B-spline curves
//! and surfaces, read into krpa-curve and krpa-patch types.
//!
//! It lives here rather than in krpa-mesh so that the mesh layer keeps no dependency on the
//! curve and surface layers; it parses the text itself and shares nothing with krpa-mesh's
//! polygon reader (an OBJ file with both is read by both).
//!
//! Statements (Wavefront Technologies, *Advanced Visualizer* manual, appendix B1, "Object
//! Files (.obj)", sections "Free-form curve/surface attributes" and "Free-form curve/surface
//! body statements"):
//!
//! * `v x y z [w]`: control points; `w` (default 1) is the weight of rational geometry;
//! * `cstype [rat] bezier|bspline`: the type of what follows (`cardinal`, `taylor` and
//!   `bmatrix` are rejected as unsupported);
//! * `deg du [dv]`: the degrees;
//! * `curv u0 u1 v1 v2 ...`: a curve over `[u0, u1]` with control points `v1 v2 ...`
//!   (1-based or negative, as in the polygon statements);
//! * `surf s0 s1 t0 t1 v1 v2 ...`: a surface over `[s0, s1] x [t0, t1]`; the control points
//!   are listed with `u` varying fastest (corner references `v/vt/vn` keep only `v`);
//! * `parm u|v p0 p1 ...`: for `bspline` the knot vector, for `bezier` the segment breaks
//!   (a Bezier curve of `k` segments of degree `p` has `k p + 1` control points, and becomes
//!   a B-spline with each interior break repeated `p` times);
//! * `end` closes the body. Trimming (`trim`, `hole`, `scrv`), special points (`sp`),
//!   connectivity (`con`) and the display statements are ignored, one note per kind.
//!
//! The domain given on `curv` and `surf` must lie in the knot range; krpa's types evaluate
//! on the whole knot range (a sub-range is the caller's `segment`). Non-rational geometry
//! becomes [`BSplineCurve`] / [`BSplineSurface`], rational becomes [`NurbsCurve`] /
//! [`NurbsSurface`]; points are `[f64; 3]`. The control grid of a surface is stored as
//! everywhere in krpa-patch, `points[i * n_v + j]` with `i` along `u`.
//!
//! ```
//! use krpa_patch::obj_freeform::{FreeFormCurve, parse_obj_freeform};
//! let text = "v 0 0 0\nv 1 1 0\nv 2 0 0\ncstype bezier\ndeg 2\ncurv 0 1 1 2 3\nparm u 0 1\nend\n";
//! let ff = parse_obj_freeform(text)?;
//! let FreeFormCurve::BSpline(c) = &ff.curves[0] else { panic!() };
//! use krpa_curve::ParametricCurve;
//! assert_eq!(c.point(0.5), [1.0, 0.5, 0.0]);
//! # Ok::<(), krpa_patch::obj_freeform::FreeFormError>(())
//! ```

use krpa_basis::{KnotError, KnotVector};
use krpa_curve::{BSplineCurve, CurveError, NurbsCurve};

use crate::{BSplineSurface, NurbsSurface, PatchError};

/// Why the free-form part of an OBJ file could not be read; `line` is 1-based.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FreeFormError {
    /// A malformed statement.
    #[error("line {line}: {reason}")]
    Syntax {
        /// The line.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// A statement krpa does not read (a curve type other than Bezier and B-spline).
    #[error("line {line}: {what} is not supported")]
    Unsupported {
        /// The line.
        line: usize,
        /// What.
        what: String,
    },
    /// A control point index that refers to no `v` defined so far.
    #[error("line {line}: vertex {index} out of range (there are {count})")]
    IndexOutOfRange {
        /// The line.
        line: usize,
        /// The index as written.
        index: i64,
        /// Vertices defined so far.
        count: usize,
    },
    /// The counts of a body do not fit its degree and `parm` values.
    #[error("line {line}: {reason}")]
    Shape {
        /// The line of the `end` (or of the next body).
        line: usize,
        /// What does not fit.
        reason: String,
    },
    /// The knots are invalid.
    #[error("line {line}: knots: {source}")]
    Knots {
        /// The line.
        line: usize,
        /// The knot error.
        source: KnotError,
    },
    /// The curve constructor rejected the data.
    #[error("line {line}: curve: {source}")]
    Curve {
        /// The line.
        line: usize,
        /// The error.
        source: CurveError,
    },
    /// The surface constructor rejected the data.
    #[error("line {line}: surface: {source}")]
    Surface {
        /// The line.
        line: usize,
        /// The error.
        source: PatchError,
    },
}

/// A curve of an OBJ file.
#[derive(Clone, Debug, PartialEq)]
pub enum FreeFormCurve {
    /// `cstype bezier` or `bspline`.
    BSpline(BSplineCurve<[f64; 3]>),
    /// `cstype rat bezier` or `rat bspline`.
    Nurbs(NurbsCurve<[f64; 3]>),
}

/// A surface of an OBJ file.
#[derive(Clone, Debug, PartialEq)]
pub enum FreeFormSurface {
    /// `cstype bezier` or `bspline`.
    BSpline(BSplineSurface<[f64; 3]>),
    /// `cstype rat bezier` or `rat bspline`.
    Nurbs(NurbsSurface<[f64; 3]>),
}

/// The free-form geometry of an OBJ file, in file order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ObjFreeForm {
    /// The `curv` bodies.
    pub curves: Vec<FreeFormCurve>,
    /// The `surf` bodies.
    pub surfaces: Vec<FreeFormSurface>,
    /// What was ignored (one note per kind of statement).
    pub notes: Vec<String>,
}

#[derive(Clone, Copy, PartialEq)]
enum Basis {
    Bezier,
    BSpline,
}

/// A `curv` or `surf` body being read.
struct Body {
    line: usize,
    surface: bool,
    points: Vec<u32>,
    parm_u: Option<Vec<f64>>,
    parm_v: Option<Vec<f64>>,
}

struct State {
    rational: bool,
    basis: Option<Basis>,
    deg: Option<(usize, usize)>,
}

fn num(line: usize, t: &str) -> Result<f64, FreeFormError> {
    let x: f64 = t.parse().map_err(|_| FreeFormError::Syntax {
        line,
        reason: format!("`{t}` is not a number"),
    })?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(FreeFormError::Syntax {
            line,
            reason: format!("`{t}` is not a finite number"),
        })
    }
}

/// The knots of one direction: B-spline `parm` values as they are, Bezier breaks expanded.
fn knots(basis: Basis, deg: usize, parm: &[f64]) -> Vec<f64> {
    match basis {
        Basis::BSpline => parm.to_vec(),
        Basis::Bezier => {
            let mut k = Vec::with_capacity(parm.len() * deg + 2);
            for (i, &p) in parm.iter().enumerate() {
                let m = if i == 0 || i + 1 == parm.len() {
                    deg + 1
                } else {
                    deg
                };
                k.extend(std::iter::repeat_n(p, m));
            }
            k
        }
    }
}

/// Parses the free-form statements of OBJ text (polygon statements are skipped).
///
/// # Errors
/// [`FreeFormError`] naming the line: syntax, unsupported curve types, indices out of
/// range, counts that do not fit the degree and knots, and the constructors' own errors.
///
/// ```
/// use krpa_patch::obj_freeform::parse_obj_freeform;
/// let e = parse_obj_freeform("v 0 0 0\ncstype cardinal\n").unwrap_err();
/// assert!(e.to_string().contains("line 2"));
/// ```
pub fn parse_obj_freeform(text: &str) -> Result<ObjFreeForm, FreeFormError> {
    let mut out = ObjFreeForm::default();
    let mut v: Vec<([f64; 3], f64)> = Vec::new();
    let mut st = State {
        rational: false,
        basis: None,
        deg: None,
    };
    let mut body: Option<Body> = None;
    let mut noted: Vec<String> = Vec::new();
    let mut logical = String::new();
    let mut start_line = 0;
    for (i, raw) in text.lines().enumerate() {
        let raw = raw.split('#').next().unwrap_or("");
        if logical.is_empty() {
            start_line = i + 1;
        }
        if let Some(head) = raw.trim_end().strip_suffix('\\') {
            logical.push_str(head);
            logical.push(' ');
            continue;
        }
        logical.push_str(raw);
        let line = start_line;
        let stmt = std::mem::take(&mut logical);
        let mut toks = stmt.split_ascii_whitespace();
        let Some(kw) = toks.next() else { continue };
        let rest: Vec<&str> = toks.collect();
        let syntax = |reason: &str| FreeFormError::Syntax {
            line,
            reason: reason.to_string(),
        };
        match kw {
            "v" => {
                if rest.len() < 3 {
                    return Err(syntax("`v` needs x y z"));
                }
                let p = [
                    num(line, rest[0])?,
                    num(line, rest[1])?,
                    num(line, rest[2])?,
                ];
                let w = match rest.get(3) {
                    Some(t) => num(line, t)?,
                    None => 1.0,
                };
                v.push((p, w));
            }
            "cstype" => {
                let (rat, name) = match rest.as_slice() {
                    ["rat", name] => (true, *name),
                    [name] => (false, *name),
                    _ => return Err(syntax("`cstype` needs [rat] and a type")),
                };
                st.rational = rat;
                st.basis = Some(match name {
                    "bezier" => Basis::Bezier,
                    "bspline" => Basis::BSpline,
                    other => {
                        return Err(FreeFormError::Unsupported {
                            line,
                            what: format!("cstype {other}"),
                        });
                    }
                });
            }
            "deg" => {
                let d: Result<Vec<usize>, _> = rest.iter().map(|t| t.parse::<usize>()).collect();
                match d.as_deref() {
                    Ok([du]) => st.deg = Some((*du, *du)),
                    Ok([du, dv]) => st.deg = Some((*du, *dv)),
                    _ => return Err(syntax("`deg` needs one or two non-negative integers")),
                }
            }
            "curv" | "surf" => {
                if body.is_some() {
                    return Err(syntax("a new body before `end`"));
                }
                let surface = kw == "surf";
                let skip = if surface { 4 } else { 2 };
                if rest.len() < skip + 2 {
                    return Err(syntax(
                        "a body needs its parameter range and control points",
                    ));
                }
                for t in &rest[..skip] {
                    num(line, t)?;
                }
                let mut points = Vec::with_capacity(rest.len() - skip);
                for t in &rest[skip..] {
                    let first = t.split('/').next().unwrap_or("");
                    let k: i64 = first
                        .parse()
                        .map_err(|_| syntax(&format!("`{t}` is not a vertex index")))?;
                    let count = v.len();
                    let idx = if k > 0 { k - 1 } else { count as i64 + k };
                    if k == 0 || idx < 0 || idx as usize >= count {
                        return Err(FreeFormError::IndexOutOfRange {
                            line,
                            index: k,
                            count,
                        });
                    }
                    points.push(idx as u32);
                }
                body = Some(Body {
                    line,
                    surface,
                    points,
                    parm_u: None,
                    parm_v: None,
                });
            }
            "parm" => {
                let b = body
                    .as_mut()
                    .ok_or_else(|| syntax("`parm` outside a body"))?;
                let (dir, vals) = rest
                    .split_first()
                    .ok_or_else(|| syntax("`parm` needs u or v"))?;
                let vals: Vec<f64> = vals
                    .iter()
                    .map(|t| num(line, t))
                    .collect::<Result<_, _>>()?;
                match *dir {
                    "u" => b.parm_u = Some(vals),
                    "v" if b.surface => b.parm_v = Some(vals),
                    _ => return Err(syntax("`parm` needs u (curves) or u / v (surfaces)")),
                }
            }
            "end" => {
                let b = body.take().ok_or_else(|| syntax("`end` without a body"))?;
                finish(&b, &st, &v, line, &mut out)?;
            }
            "trim" | "hole" | "scrv" | "sp" | "con" | "vp" | "bmat" | "step" | "ctech"
            | "stech" | "curv2" | "bsp" | "bzp" | "cdc" | "cdp" | "res"
                if !noted.iter().any(|n| n == kw) =>
            {
                noted.push(kw.to_string());
                out.notes.push(format!("line {line}: `{kw}` ignored"));
            }
            _ => {} // polygon and grouping statements: krpa-mesh's reader
        }
    }
    if let Some(b) = body {
        return Err(FreeFormError::Shape {
            line: b.line,
            reason: "the body has no `end`".to_string(),
        });
    }
    Ok(out)
}

fn finish(
    b: &Body,
    st: &State,
    v: &[([f64; 3], f64)],
    line: usize,
    out: &mut ObjFreeForm,
) -> Result<(), FreeFormError> {
    let shape = |reason: String| FreeFormError::Shape { line, reason };
    let basis = st
        .basis
        .ok_or_else(|| shape("no `cstype` before the body".into()))?;
    let (du, dv) = st
        .deg
        .ok_or_else(|| shape("no `deg` before the body".into()))?;
    let pu = b
        .parm_u
        .as_deref()
        .ok_or_else(|| shape("no `parm u`".into()))?;
    let ku = KnotVector::new(knots(basis, du, pu), du)
        .map_err(|source| FreeFormError::Knots { line, source })?;
    let nu = ku.knots().len() - du - 1;
    let pts: Vec<[f64; 3]> = b.points.iter().map(|&i| v[i as usize].0).collect();
    let ws: Vec<f64> = b.points.iter().map(|&i| v[i as usize].1).collect();
    if !b.surface {
        if pts.len() != nu {
            return Err(shape(format!(
                "degree {du} and {} parm values need {nu} control points, the curve has {}",
                pu.len(),
                pts.len()
            )));
        }
        let c = if st.rational {
            FreeFormCurve::Nurbs(
                NurbsCurve::new(pts, ws, ku)
                    .map_err(|source| FreeFormError::Curve { line, source })?,
            )
        } else {
            FreeFormCurve::BSpline(
                BSplineCurve::new(pts, ku)
                    .map_err(|source| FreeFormError::Curve { line, source })?,
            )
        };
        out.curves.push(c);
        return Ok(());
    }
    let pv = b
        .parm_v
        .as_deref()
        .ok_or_else(|| shape("no `parm v`".into()))?;
    let kv = KnotVector::new(knots(basis, dv, pv), dv)
        .map_err(|source| FreeFormError::Knots { line, source })?;
    let nv = kv.knots().len() - dv - 1;
    if nu.checked_mul(nv) != Some(pts.len()) {
        return Err(shape(format!(
            "a {nu} x {nv} control grid is needed by the degrees and parm values, the surface has {} points",
            pts.len()
        )));
    }
    // OBJ lists u fastest (k = i + j n_u); krpa stores points[i * n_v + j].
    let mut grid = Vec::with_capacity(pts.len());
    let mut wgrid = Vec::with_capacity(pts.len());
    for i in 0..nu {
        for j in 0..nv {
            grid.push(pts[i + j * nu]);
            wgrid.push(ws[i + j * nu]);
        }
    }
    let surface_err = |source| FreeFormError::Surface { line, source };
    let s = if st.rational {
        FreeFormSurface::Nurbs(NurbsSurface::new(grid, wgrid, nu, nv, ku, kv).map_err(surface_err)?)
    } else {
        FreeFormSurface::BSpline(BSplineSurface::new(grid, nu, nv, ku, kv).map_err(surface_err)?)
    };
    out.surfaces.push(s);
    Ok(())
}
