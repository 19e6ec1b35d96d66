//! Shared helpers: soups into refiners, OpenSubdiv comparisons.
#![allow(dead_code)]

pub mod fvar;

use ffi_ref::{Boundary, Creasing, MeshSoup, OsdOptions, Scheme, TriangleWeights};
use krpa_scheme::{
    BoundaryInterpolation, CreasingMethod, Options, SchemeKind, TriangleSubdivision,
};
use krpa_subdiv::{
    EvalError, LimitSurface, PrimvarRefiner, Refiner, SubdivError, TopologyDescriptor,
};

pub fn kind(s: Scheme) -> SchemeKind {
    match s {
        Scheme::Bilinear => SchemeKind::Bilinear,
        Scheme::CatmullClark => SchemeKind::CatmullClark,
        Scheme::Loop => SchemeKind::Loop,
    }
}

pub fn options(o: &OsdOptions) -> Options {
    Options {
        boundary: match o.boundary {
            Boundary::None => BoundaryInterpolation::None,
            Boundary::EdgeOnly => BoundaryInterpolation::EdgeOnly,
            Boundary::EdgeAndCorner => BoundaryInterpolation::EdgeAndCorner,
        },
        creasing: match o.creasing {
            Creasing::Uniform => CreasingMethod::Uniform,
            Creasing::Chaikin => CreasingMethod::Chaikin,
        },
        triangle_subdivision: match o.triangles {
            TriangleWeights::CatmullClark => TriangleSubdivision::Catmark,
            TriangleWeights::Smooth => TriangleSubdivision::Smooth,
        },
        ..Options::default()
    }
}

pub fn refiner(soup: &MeshSoup, o: &OsdOptions, levels: usize) -> Result<Refiner, SubdivError> {
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
    let ks: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &ks)
        .with_holes(&soup.holes);
    let mut r = Refiner::new(kind(o.scheme), options(o), &d)?;
    r.refine_uniform(levels)?;
    Ok(r)
}

/// Compares krpa with OpenSubdiv at levels 1..=levels: same faces (index for index), same
/// holes, positions within `tol` of the bounding-box diagonal. Returns Ok(false) when
/// OpenSubdiv rejects the input.
pub fn compare_refinement(
    name: &str,
    soup: &MeshSoup,
    o: &OsdOptions,
    levels: usize,
    tol: f64,
) -> Result<bool, String> {
    let osd = match ffi_ref::osd::refine_uniform(soup, o, levels as u32) {
        Ok(l) => l,
        Err(e) => {
            // OpenSubdiv rejects it: krpa must reject it too.
            return match refiner(soup, o, levels) {
                Err(_) => Ok(false),
                Ok(_) => Err(format!("{name}: OpenSubdiv rejects ({e}) but krpa accepts")),
            };
        }
    };
    let r = match refiner(soup, o, levels) {
        Ok(r) => r,
        Err(e) => return Err(format!("{name}: krpa rejects: {e}")),
    };
    let all = PrimvarRefiner::new(&r)
        .interpolate_all(&soup.positions)
        .map_err(|e| format!("{name}: {e}"))?;
    let scale = soup.scale();
    for l in 1..=levels {
        let lv = r.level(l);
        let ol = &osd[l];
        let sizes: Vec<u32> = (0..lv.num_faces())
            .map(|f| lv.face_vertices(f).len() as u32)
            .collect();
        if sizes != ol.face_sizes {
            return Err(format!("{name} {o:?} level {l}: face sizes differ"));
        }
        let idx: Vec<u32> = (0..lv.num_faces())
            .flat_map(|f| lv.face_vertices(f).to_vec())
            .collect();
        // The faces kept without the level's relations are the full level's.
        let lazy = r.faces(l);
        if lazy.vertices() != &idx[..]
            || (0..lv.num_faces()).any(|f| lazy.is_hole(f) != lv.is_face_hole(f))
        {
            return Err(format!(
                "{name} {o:?} level {l}: Refiner::faces differs from the level"
            ));
        }
        if idx != ol.face_indices {
            let k = idx.iter().zip(&ol.face_indices).position(|(a, b)| a != b);
            return Err(format!(
                "{name} {o:?} level {l}: face indices differ at {k:?}"
            ));
        }
        let holes: Vec<bool> = (0..lv.num_faces()).map(|f| lv.is_face_hole(f)).collect();
        if holes != ol.holes {
            let k = holes.iter().zip(&ol.holes).position(|(a, b)| a != b);
            return Err(format!(
                "{name} {o:?} level {l}: holes differ at face {k:?}"
            ));
        }
        krpa_testkit::compare::compare_points(&all[l], &ol.positions, tol, Some(scale))
            .map_err(|e| format!("{name} {o:?} level {l}: {e}"))?;
    }
    Ok(true)
}

/// Random base shapes from krpa-testkit, each with a scheme it suits: closed and open quad
/// shapes for Catmull-Clark (plus grids with holes when `with_holes`), closed and open
/// triangle shapes for Loop, closed shapes for bilinear; all equally likely.
pub fn shape_and_scheme(with_holes: bool) -> proptest::strategy::BoxedStrategy<(MeshSoup, Scheme)> {
    use krpa_testkit::strategies as st;
    use proptest::prelude::*;
    let mut arms: Vec<BoxedStrategy<(MeshSoup, Scheme)>> = vec![
        st::closed_shape()
            .prop_map(|s| (s, Scheme::CatmullClark))
            .boxed(),
        st::open_quad_shape()
            .prop_map(|s| (s, Scheme::CatmullClark))
            .boxed(),
    ];
    if with_holes {
        arms.push(
            st::grid_with_holes()
                .prop_map(|s| (s, Scheme::CatmullClark))
                .boxed(),
        );
    }
    arms.push(
        st::closed_tri_shape()
            .prop_map(|s| (s, Scheme::Loop))
            .boxed(),
    );
    arms.push(st::open_tri_shape().prop_map(|s| (s, Scheme::Loop)).boxed());
    arms.push(
        st::closed_shape()
            .prop_map(|s| (s, Scheme::Bilinear))
            .boxed(),
    );
    proptest::strategy::Union::new(arms).boxed()
}

/// OpenSubdiv options for `scheme` under any boundary mode and either crease method.
pub fn any_options(scheme: Scheme) -> impl proptest::strategy::Strategy<Value = OsdOptions> {
    use proptest::prelude::*;
    (
        prop_oneof![
            Just(Boundary::None),
            Just(Boundary::EdgeOnly),
            Just(Boundary::EdgeAndCorner)
        ],
        any::<bool>(),
    )
        .prop_map(move |(boundary, chaikin)| {
            OsdOptions::new(scheme, boundary).with_creasing(if chaikin {
                Creasing::Chaikin
            } else {
                Creasing::Uniform
            })
        })
}

/// Points of `s` at `at` against OpenSubdiv's `Bfr::Surface` of the same shape: returns
/// `(regular, irregular, worst)`, the counts of points Bfr found on regular and on
/// irregular faces and the largest position difference on irregular faces (relative to the
/// bounding box), and pushes onto `failures` every regular point whose position, `du` or
/// `dv` differs by more than 1e-12 of the box. `None` when Bfr refuses the shape.
pub fn compare_with_bfr(
    name: &str,
    s: &krpa_subdiv::LimitSurface,
    soup: &MeshSoup,
    o: &OsdOptions,
    at: &[ffi_ref::Location],
    failures: &mut Vec<String>,
) -> Option<(usize, usize, f64)> {
    let bfr = ffi_ref::osd::bfr_eval(soup, o, at).ok()?;
    let scale = soup.scale();
    let (mut regular, mut irregular, mut worst) = (0, 0, 0.0f64);
    for (i, l) in at.iter().enumerate() {
        if !bfr.found[i] {
            continue;
        }
        let p = s.evaluate(l.face as usize, l.u, l.v).unwrap();
        let d = |a: [f64; 3], b: [f64; 3]| {
            (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max) / scale
        };
        let b = &bfr.points;
        let e = d(p.position, b.positions[i])
            .max(d(p.du, b.du[i]))
            .max(d(p.dv, b.dv[i]));
        if s.is_regular(l.face as usize) {
            regular += 1;
            if e > 1e-12 {
                failures.push(format!("{name} face {} ({}, {}): {e:e}", l.face, l.u, l.v));
            }
        } else {
            irregular += 1;
            worst = worst.max(d(p.position, b.positions[i]));
        }
    }
    Some((regular, irregular, worst))
}

/// `StencilTable::refined` of `r` at every level up to its last equals level-by-level
/// interpolation of `positions` (the same weights composed), to 1e-12 of the coordinates'
/// scale; the error names the level and vertex.
pub fn stencils_equal_interpolation(r: &Refiner, positions: &[[f64; 3]]) -> Result<(), String> {
    let scheme = r.scheme();
    let direct = PrimvarRefiner::new(r)
        .interpolate_all(positions)
        .map_err(|e| e.to_string())?;
    let scale = positions
        .iter()
        .flatten()
        .fold(1.0f64, |m, x| m.max(x.abs()));
    for (l, direct) in direct.iter().enumerate() {
        let st = krpa_subdiv::StencilTable::refined(r, l).map_err(|e| e.to_string())?;
        let mut out = vec![[0.0; 3]; st.len()];
        st.apply(positions, &mut out).map_err(|e| e.to_string())?;
        if out.len() != direct.len() {
            return Err(format!("{scheme:?} level {l}: stencil count differs"));
        }
        for (i, (a, b)) in out.iter().zip(direct).enumerate() {
            let d = (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max);
            if d > 1e-12 * scale {
                return Err(format!("{scheme:?} level {l} vertex {i}: {a:?} vs {b:?}"));
            }
        }
    }
    Ok(())
}

/// The exact limit surface of a soup with its tags (creases, corners, holes) under OpenSubdiv's
/// options `o`.
pub fn limit_surface(soup: &MeshSoup, o: &OsdOptions) -> Result<LimitSurface, EvalError> {
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
    let ks: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &ks)
        .with_holes(&soup.holes);
    LimitSurface::new(kind(o.scheme), options(o), &d, &soup.positions)
}
