//! Exact evaluation of the Loop limit surface at `(face, u, v)`.
//!
//! The parameterisation is Bfr's for triangles: `(u, v)` barycentric, corner 0 at
//! `(0, 0)`, corner 1 at `(1, 0)`, corner 2 at `(0, 1)`, the point `(1 - u - v) c0 + u c1 +
//! v c2` of the domain triangle (OpenSubdiv `Bfr::Parameterization`, type `TRI`).
//!
//! A triangle whose corners are regular is one quartic box-spline patch over 12 control
//! points (krpa-basis [`loop_patch_weights`]; Stam, *Evaluation of Loop subdivision
//! surfaces*, SIGGRAPH 1998 course notes): every corner a smooth interior vertex of valence
//! 6, or a crease vertex whose infinitely sharp (or boundary) crease runs straight through
//! it with three faces on the patch's side; points beyond such a crease are phantom points
//! completed by the parallelogram rule ([`LOOP_PHANTOM_POINT_WEIGHTS`]), so the crease is a
//! boundary rule of the patch. Elsewhere the triangle's two rings of faces are refined once
//! by the engine and the child triangle holding the point is evaluated in its place (three
//! corner children and the middle one), until it is regular (feature-adaptive refinement,
//! as for Catmull-Clark in `eval.rs`, whose extraction of local meshes it shares). A point
//! exactly at a vertex that never becomes regular takes the vertex's limit mask.

use super::eval::{
    EvalError, LimitPoint, MAX_DEPTH, Piece, across, corner_child, corner_offset, extract, to_base,
    vertex_limit,
};
use super::stam::{StamBasis, stam_tri_patch};
use crate::{Level, PrimvarRefiner, Refiner};
use krpa_basis::{LOOP_PATCH_LATTICE, loop_monomial_derivatives, loop_patch_power_form};
use krpa_scheme::{LOOP_PHANTOM_POINT_WEIGHTS, Rule, SHARPNESS_INFINITE};

type P3 = [f64; 3];

/// The six lattice directions in counter-clockwise order.
const DIRS: [(i32, i32); 6] = [(1, 0), (0, 1), (-1, 1), (-1, 0), (0, -1), (1, -1)]; // not a weight: lattice directions
/// The piece's corners in lattice coordinates, and the direction index of the next corner
/// seen from each.
const CORNERS: [(i32, i32); 3] = [(0, 0), (1, 0), (0, 1)]; // not a weight: lattice coordinates
const NEXT_DIR: [usize; 3] = [0, 2, 4]; // not a weight: direction indices

/// The identity Jacobian of a base piece.
const IDENTITY: [[f64; 2]; 2] = [[1.0, 0.0], [0.0, 1.0]]; // not a weight: the identity map

fn slot(x: (i32, i32)) -> Option<usize> {
    LOOP_PATCH_LATTICE.iter().position(|p| *p == [x.0, x.1])
}

fn cross(d: (i32, i32), x: (i32, i32)) -> i32 {
    d.0 * x.1 - d.1 * x.0
}

fn add(a: (i32, i32), b: (i32, i32)) -> (i32, i32) {
    (a.0 + b.0, a.1 + b.1)
}

/// The corners of the piece in parameter order.
pub(crate) fn tri_corners(lev: &Level, piece: Piece) -> [u32; 3] {
    let vs = lev.face_vertices(piece.face);
    core::array::from_fn(|k| vs[(piece.rotation + k) % 3])
}

/// In triangle `g`, the vertices after `v`: `[next, previous]`.
pub(crate) fn tri_from(lev: &Level, g: usize, v: u32) -> Option<[u32; 2]> {
    let vs = lev.face_vertices(g);
    if vs.len() != 3 {
        return None;
    }
    let i = vs.iter().position(|&x| x == v)?;
    Some([vs[(i + 1) % 3], vs[(i + 2) % 3]])
}

/// Whether edge `(a, b)` stops a fan walk: a boundary edge or an infinitely sharp one.
fn stops(lev: &Level, a: u32, b: u32) -> Option<bool> {
    let e = lev.find_edge(a, b)?;
    Some(lev.edge_faces(e).len() != 2 || lev.edge_sharpness(e) >= SHARPNESS_INFINITE)
}

/// A crease line of the net: a point on it and its direction, in lattice coordinates.
type Line = ((i32, i32), (i32, i32));

/// The 12 control points of the piece (in the order of [`LOOP_PATCH_LATTICE`]) if its
/// corners are regular, with phantom points beyond straight infinitely sharp or boundary
/// creases through its corners.
pub(crate) fn regular_tri_net(lev: &Level, pts: &[P3], piece: Piece) -> Option<[P3; 12]> {
    if lev.face_vertices(piece.face).len() != 3 {
        return None;
    }
    let c = tri_corners(lev, piece);
    let mut ids: [Option<u32>; 12] = [None; 12];
    let mut lines: Vec<Line> = Vec::new();
    let set = |ids: &mut [Option<u32>; 12], x: (i32, i32), v: u32| -> Option<()> {
        let k = slot(x)?;
        match ids[k] {
            Some(w) if w != v => None,
            _ => {
                ids[k] = Some(v);
                Some(())
            }
        }
    };
    for k in 0..3 {
        let (v, a, b) = (c[k], c[(k + 1) % 3], c[(k + 2) % 3]);
        let vi = v as usize;
        if lev.is_vertex_non_manifold(vi) || lev.vertex_sharpness(vi) != 0.0 {
            return None;
        }
        let p = CORNERS[k];
        let d0 = NEXT_DIR[k];
        set(&mut ids, p, v)?;
        set(&mut ids, add(p, DIRS[d0]), a)?;
        set(&mut ids, add(p, DIRS[(d0 + 1) % 6]), b)?;
        // Counter-clockwise from the piece across (v, b).
        let (mut cur, mut nb, mut idx) = (piece.face, b, d0 + 1);
        let mut ccw_stop = None;
        let mut closed = false;
        for _ in 0..6 {
            if stops(lev, v, nb)? {
                ccw_stop = Some(idx);
                break;
            }
            let g = across(lev, v, nb, cur)?;
            let [nx, x] = tri_from(lev, g, v)?;
            if nx != nb {
                return None;
            }
            idx += 1;
            if idx == d0 + 6 {
                if x != a || g == piece.face {
                    return None;
                }
                closed = true;
                break;
            }
            set(&mut ids, add(p, DIRS[idx % 6]), x)?;
            (cur, nb) = (g, x);
        }
        let edges = lev.vertex_edges(vi);
        if closed {
            let smooth = !lev.is_vertex_boundary(vi)
                && lev.vertex_faces(vi).len() == 6
                && lev.vertex_rule(vi) == Rule::Smooth
                && edges.iter().all(|&e| lev.edge_sharpness(e as usize) == 0.0);
            if !smooth {
                return None;
            }
            continue;
        }
        let ccw = ccw_stop?;
        // Clockwise from the piece across (v, a).
        let (mut cur, mut nb, mut idx) = (piece.face, a, d0 as i32);
        let mut cw_stop = None;
        for _ in 0..6 {
            if stops(lev, v, nb)? {
                cw_stop = Some(idx);
                break;
            }
            let g = across(lev, v, nb, cur)?;
            let [x, pv] = tri_from(lev, g, v)?;
            if pv != nb {
                return None;
            }
            idx -= 1;
            set(&mut ids, add(p, DIRS[idx.rem_euclid(6) as usize]), x)?;
            (cur, nb) = (g, x);
        }
        let cw = cw_stop?;
        // A straight crease: three faces on the piece's side, two sharp edges at v, every
        // other edge at v smooth.
        let sharp_edges = edges
            .iter()
            .filter(|&&e| {
                lev.edge_faces(e as usize).len() != 2
                    || lev.edge_sharpness(e as usize) >= SHARPNESS_INFINITE
            })
            .count();
        let semi = edges.iter().any(|&e| {
            let s = lev.edge_sharpness(e as usize);
            s > 0.0 && s < SHARPNESS_INFINITE
        });
        if ccw as i32 - cw != 3 || sharp_edges != 2 || semi || lev.vertex_rule(vi) != Rule::Crease {
            return None;
        }
        let dir = DIRS[ccw % 6];
        if !lines
            .iter()
            .any(|&(q, e)| cross(e, dir) == 0 && cross(e, (p.0 - q.0, p.1 - q.1)) == 0)
        {
            lines.push((p, dir));
        }
    }
    // Positions: real points, then the phantoms beyond each crease line.
    let mut out = [[0.0; 3]; 12];
    let mut real = [false; 12];
    for k in 0..12 {
        let x = (LOOP_PATCH_LATTICE[k][0], LOOP_PATCH_LATTICE[k][1]);
        let beyond = lines.iter().any(|&l| beyond(l, x));
        if let (Some(v), false) = (ids[k], beyond) {
            out[k] = pts[v as usize];
            real[k] = true;
        }
    }
    let [wa, wb, wc] = LOOP_PHANTOM_POINT_WEIGHTS;
    for k in 0..12 {
        if real[k] {
            continue;
        }
        let x = (LOOP_PATCH_LATTICE[k][0], LOOP_PATCH_LATTICE[k][1]);
        let mut across_lines = lines.iter().filter(|&&l| beyond(l, x));
        let (Some(&(q, d)), None) = (across_lines.next(), across_lines.next()) else {
            return None;
        };
        let on: Vec<(i32, i32)> = DIRS
            .iter()
            .map(|&u| add(x, u))
            .filter(|&y| cross(d, (y.0 - q.0, y.1 - q.1)) == 0)
            .collect();
        let &[ya, yb] = on.as_slice() else {
            return None;
        };
        let yc = (ya.0 + yb.0 - x.0, ya.1 + yb.1 - x.1);
        let (ka, kb, kc) = (slot(ya)?, slot(yb)?, slot(yc)?);
        if !(real[ka] && real[kb] && real[kc]) {
            return None;
        }
        let (pa, pb, pc) = (out[ka], out[kb], out[kc]);
        out[k] = core::array::from_fn(|i| wa * pa[i] + wb * pb[i] + wc * pc[i]);
    }
    Some(out)
}

/// Whether lattice point `x` lies strictly beyond line `l` (on the side away from the
/// piece).
fn beyond(l: Line, x: (i32, i32)) -> bool {
    let (q, d) = l;
    let side: i32 = CORNERS
        .iter()
        .map(|&c| cross(d, (c.0 - q.0, c.1 - q.1)))
        .sum();
    cross(d, (x.0 - q.0, x.1 - q.1)) * side < 0
}

/// The box-spline patch with net `g` at `(s, t)`, derivatives mapped by `jac`.
pub(crate) fn tri_point(g: &[P3; 12], s: f64, t: f64, jac: [[f64; 2]; 2]) -> LimitPoint {
    tri_power_point(&loop_patch_power_form(g), s, t, jac)
}

/// The patch in power form ([`loop_patch_power_form`], once per patch) at `(s, t)`.
pub(crate) fn tri_power_point(c: &[P3; 15], s: f64, t: f64, jac: [[f64; 2]; 2]) -> LimitPoint {
    tri_power_point_with(c, &loop_monomial_derivatives(s, t), jac)
}

/// The monomials of a point with their derivatives ([`loop_monomial_derivatives`]).
pub(crate) type Monomials = [[f64; 15]; 6];

/// [`tri_power_point`] with the point's monomials computed beforehand (once per grid
/// point for all faces); the same arithmetic.
pub(crate) fn tri_power_point_with(c: &[P3; 15], w: &Monomials, jac: [[f64; 2]; 2]) -> LimitPoint {
    // Plain loops (a closure per row is not inlined and costs twice the arithmetic).
    let mut l = [[0.0; 3]; 6];
    for (acc, row) in l.iter_mut().zip(w) {
        for (x, cm) in row.iter().zip(c) {
            acc[0] += x * cm[0];
            acc[1] += x * cm[1];
            acc[2] += x * cm[2];
        }
    }
    to_base(&l, jac)
}

/// The child triangle holding `(s, t)` (0, 1, 2: the corner children; 3: the middle one),
/// the coordinates in it and the Jacobian `d(s, t) / d(s', t')`.
pub(crate) fn tri_child(s: f64, t: f64) -> (usize, f64, f64, [[f64; 2]; 2]) {
    let h = 0.5; // not a weight: the child triangles' scale
    let w = (1.0 - s) - t;
    if s + t <= h {
        (0, s + s, t + t, [[h, 0.0], [0.0, h]])
    } else if s >= h {
        (1, t + t, w + w, [[-h, -h], [h, 0.0]])
    } else if t >= h {
        (2, w + w, s + s, [[0.0, h], [-h, -h]])
    } else {
        (3, 1.0 - (s + s), 1.0 - (t + t), [[-h, 0.0], [0.0, -h]])
    }
}

/// After one step of `r`: the child of piece (a face of level 0) holding child `which`
/// ([`tri_child`]), as a piece of level 1.
fn child_piece(r: &Refiner, piece: Piece, which: usize) -> Result<(usize, usize), EvalError> {
    let internal = |what| EvalError::Internal { what };
    if which < 3 {
        let start = corner_offset(r, piece.face);
        return corner_child(r, piece.face, start, (piece.rotation + which) % 3);
    }
    let lev0 = r.level(0);
    let c = tri_corners(lev0, piece);
    let child = r
        .refinement(0)
        .face_child_faces(piece.face, 0, 3)
        .nth(3)
        .ok_or(internal("no middle child"))?;
    let e = lev0.find_edge(c[1], c[2]).ok_or(internal("no edge"))?;
    let m = r.refinement(0).edge_child_vertex(e) as u32;
    let rotation = r
        .level(1)
        .face_vertices(child)
        .iter()
        .position(|&x| x == m)
        .ok_or(internal("middle child misses an edge point"))?;
    Ok((child, rotation))
}

/// Whether refining next to `v` reaches regular pieces: a smooth interior vertex of valence
/// 6, a crease vertex with three faces on a boundary or a straight crease (three and three
/// faces) inside.
fn becomes_regular(lev: &Level, v: usize) -> bool {
    let nf = lev.vertex_faces(v).len();
    let boundary = lev.is_vertex_boundary(v);
    match lev.vertex_rule(v) {
        Rule::Smooth => !boundary && nf == 6,
        Rule::Crease if boundary => nf == 3,
        Rule::Crease => {
            // Edges and faces alternate around an interior vertex: the faces between the two
            // crease edges are the difference of their positions.
            let sharp: Vec<usize> = lev
                .vertex_edges(v)
                .iter()
                .enumerate()
                .filter(|&(_, &e)| lev.edge_sharpness(e as usize) > 0.0)
                .map(|(i, _)| i)
                .collect();
            nf == 6 && matches!(sharp.as_slice(), &[i, j] if j - i == 3)
        }
        _ => false,
    }
}

/// The limit at a corner of the piece from the vertex's limit mask, when `(s, t)` is that
/// corner and refinement would never make the pieces at it regular (as `corner_limit` of
/// `eval.rs`); with `force`, the corner nearest `(s, t)` whatever it is.
fn corner_limit(
    r: &Refiner,
    pts: &[P3],
    piece: Piece,
    s: f64,
    t: f64,
    force: bool,
) -> Result<Option<LimitPoint>, EvalError> {
    let w = (1.0 - s) - t;
    let k = if force {
        if w >= s && w >= t {
            0
        } else if s >= t {
            1
        } else {
            2
        }
    } else {
        match (s, t) {
            (0.0, 0.0) => 0,
            (1.0, 0.0) => 1,
            (0.0, 1.0) => 2,
            _ => return Ok(None),
        }
    };
    let lev = r.level(0);
    let v = tri_corners(lev, piece)[k] as usize;
    vertex_limit(r, 0, pts, v, force, becomes_regular(lev, v))
}

/// Evaluates `samples` (`(index, u, v)`) of base triangle `face` of `r` (points `pts`)
/// into `out[index]`.
///
/// `monomials`, when given, holds the monomials of each sample's `(u, v)` by its index
/// (a grid's, computed once for all faces).
pub(crate) fn evaluate_samples(
    r: &Refiner,
    pts: &[P3],
    bases: &[Option<StamBasis>],
    face: usize,
    samples: &[(usize, f64, f64)],
    monomials: Option<&[Monomials]>,
    out: &mut [LimitPoint],
) -> Result<(), EvalError> {
    let base = r.level(0);
    let piece = Piece {
        face,
        rotation: 0,
        jac: IDENTITY,
    };
    if let Some(g) = regular_tri_net(base, pts, piece) {
        let c = loop_patch_power_form(&g);
        for &(n, u, v) in samples {
            out[n] = match monomials.and_then(|m| m.get(n)) {
                Some(w) => tri_power_point_with(&c, w, piece.jac),
                None => tri_power_point(&c, u, v, piece.jac),
            };
        }
        return Ok(());
    }
    if let Some(mut sp) = stam_tri_patch(base, pts, piece, bases) {
        for &(n, u, v) in samples {
            out[n] = sp.evaluate(u, v, MAX_DEPTH);
        }
        return Ok(());
    }
    let local = extract(r, base, pts, piece)?;
    let piece = Piece {
        face: local.face,
        ..piece
    };
    descend(bases, local.refiner, &local.points, piece, samples, out, 0)
}

/// Whether base triangle `face` is one box-spline patch.
pub(crate) fn is_regular(r: &Refiner, pts: &[P3], face: usize) -> bool {
    let piece = Piece {
        face,
        rotation: 0,
        jac: IDENTITY,
    };
    regular_tri_net(r.level(0), pts, piece).is_some()
}

fn descend(
    bases: &[Option<StamBasis>],
    local: Refiner,
    points: &[P3],
    piece: Piece,
    samples: &[(usize, f64, f64)],
    out: &mut [LimitPoint],
    depth: usize,
) -> Result<(), EvalError> {
    let lev = local.level(0);
    // The power form once per patch (`tri_point` would redo it per point).
    let net = regular_tri_net(lev, points, piece).map(|g| loop_patch_power_form(&g));
    let force = depth >= MAX_DEPTH;
    let mut stam = match (&net, force) {
        (None, false) => stam_tri_patch(lev, points, piece, bases),
        _ => None,
    };
    let mut rest = Vec::new();
    for &(n, s, t) in samples {
        if let Some(q) = corner_limit(&local, points, piece, s, t, force)? {
            out[n] = q;
        } else if let Some(c) = &net {
            out[n] = tri_power_point(c, s, t, piece.jac);
        } else if let Some(sp) = &mut stam {
            out[n] = sp.evaluate(s, t, MAX_DEPTH - depth);
        } else {
            rest.push((n, s, t));
        }
    }
    if rest.is_empty() {
        return Ok(());
    }
    let mut r = local;
    r.refine_uniform(1)?;
    let pts = PrimvarRefiner::new(&r).interpolate(1, points)?;
    for which in 0..4 {
        let mut inside = Vec::new();
        let mut jc = IDENTITY;
        for &(n, s, t) in &rest {
            let (w, s2, t2, j) = tri_child(s, t);
            if w == which {
                inside.push((n, s2, t2));
                jc = j;
            }
        }
        if inside.is_empty() {
            continue;
        }
        let (face, rotation) = child_piece(&r, piece, which)?;
        let next = Piece {
            face,
            rotation,
            jac: super::eval::mul(piece.jac, jc),
        };
        let lev1 = r.level(1);
        if let Some(g) = regular_tri_net(lev1, &pts, next) {
            let c = loop_patch_power_form(&g);
            for &(n, s, t) in &inside {
                out[n] = tri_power_point(&c, s, t, next.jac);
            }
            continue;
        }
        if let Some(mut sp) = stam_tri_patch(lev1, &pts, next, bases) {
            for &(n, s, t) in &inside {
                out[n] = sp.evaluate(s, t, MAX_DEPTH - depth - 1);
            }
            continue;
        }
        let sub = extract(&r, lev1, &pts, next)?;
        let next = Piece {
            face: sub.face,
            ..next
        };
        descend(
            bases,
            sub.refiner,
            &sub.points,
            next,
            &inside,
            out,
            depth + 1,
        )?;
    }
    Ok(())
}
