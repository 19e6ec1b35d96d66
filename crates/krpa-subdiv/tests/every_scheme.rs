//! The laws every scheme of the engine keeps, for each of the nine `SchemeKind`s, by
//! proptest over random meshes valid for the scheme (closed and open where it is defined),
//! 256 cases per law and scheme:
//!
//! * `StencilTable::refined` equals level-by-level interpolation (1e-12 of the coordinates);
//! * refined points, stencils and limits are bit-identical on one and two rayon threads;
//! * limit positions are invariant under one more refinement step: the limit of a vertex of
//!   level L equals that of its child vertex at level L + 1 (for the dual schemes, the limit
//!   point of face f at level L equals that of its child face f; their vertex limits are
//!   checked in tests/vertex_limits.rs), 1e-10 of the bounding box;
//!   a site with a rule keeps one one level down;
//! * limit tangents span the same plane at a site and at its child (normals parallel).
//!
//! A mutation of a limit mask (e.g. `beta_n` of `Sqrt3::limit_weights` times 1.01) makes
//! the invariance law fail for sqrt(3) at once.

mod common;

use ffi_ref::MeshSoup;
use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{PrimvarRefiner, Refiner, StencilTable, TopologyDescriptor};
use krpa_testkit::{shapes, strategies};
use proptest::prelude::*;

type P = [f64; 3];

/// A scheme with its options.
type Scheme = (SchemeKind, Options);

fn tri_shape() -> BoxedStrategy<MeshSoup> {
    prop_oneof![strategies::closed_tri_shape(), strategies::open_tri_shape()].boxed()
}

fn any_shape() -> BoxedStrategy<MeshSoup> {
    prop_oneof![
        strategies::closed_tri_shape(),
        strategies::open_tri_shape(),
        strategies::closed_quad_shape(),
        strategies::open_quad_shape(),
        strategies::closed_shape(),
    ]
    .boxed()
}

/// Quad nets for Kobbelt: grids, tori and fans (an extraordinary interior vertex of
/// valence 3 to 6), jittered.
fn quad_net() -> BoxedStrategy<MeshSoup> {
    let base = prop_oneof![
        (2u32..6, 2u32..6).prop_map(|(m, n)| shapes::grid(m, n)),
        (3u32..6, 3u32..6).prop_map(|(m, n)| shapes::quad_torus(m, n)),
        (3u32..7).prop_map(|n| shapes::fan(n, true)),
    ];
    (base, proptest::collection::vec(-0.25f64..0.25, 64))
        .prop_map(|(mut s, jitter)| {
            for (i, p) in s.positions.iter_mut().enumerate() {
                for (k, x) in p.iter_mut().enumerate() {
                    *x += jitter[(3 * i + k) % jitter.len()];
                }
            }
            s
        })
        .boxed()
}

/// The meshes a scheme is defined on.
fn meshes(scheme: SchemeKind) -> BoxedStrategy<MeshSoup> {
    match scheme {
        SchemeKind::Loop
        | SchemeKind::Sqrt3
        | SchemeKind::Butterfly
        | SchemeKind::InterpolatingSqrt3 => tri_shape(),
        SchemeKind::Kobbelt => quad_net(),
        _ => any_shape(),
    }
}

/// The refiner of `soup` at `levels` levels, `None` where the scheme refuses the mesh (a
/// typed error: the dual schemes' valence-2 vertices, Kobbelt's boundary valences).
fn refiner(scheme: Scheme, soup: &MeshSoup, levels: usize) -> Option<Refiner> {
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    let mut r = Refiner::new(scheme.0, scheme.1, &d).ok()?;
    r.refine_uniform(levels).ok()?;
    Some(r)
}

fn bbox_diagonal(points: &[P]) -> f64 {
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (0..3)
        .map(|k| (hi[k] - lo[k]).powi(2))
        .sum::<f64>()
        .sqrt()
        .max(1e-300)
}

fn dist(a: &P, b: &P) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

fn stencils_equal_interpolation(
    scheme: Scheme,
    soup: &MeshSoup,
    levels: usize,
) -> Result<(), String> {
    let Some(r) = refiner(scheme, soup, levels) else {
        return Ok(());
    };
    common::stencils_equal_interpolation(&r, &soup.positions)
}

/// Limits of every site of `level` where defined: positions, tangents (`None` where the
/// site has no tangent rule) and whether the position is defined.
#[allow(clippy::type_complexity)]
fn limits(
    r: &Refiner,
    level: usize,
    values: &[P],
) -> Result<(Vec<Option<P>>, Vec<Option<(P, P)>>), String> {
    let pr = PrimvarRefiner::new(r);
    let l = r.level(level);
    let n = if r.scheme().limit_at_faces() {
        l.num_faces()
    } else {
        l.num_vertices()
    };
    let mut pos = vec![[0.0; 3]; n];
    let faces = r.scheme().limit_at_faces();
    let ok = if faces {
        pr.face_limit_where_defined(level, values, &mut pos, None)
    } else {
        pr.limit_where_defined(level, values, &mut pos, None)
    }
    .map_err(|e| e.to_string())?;
    let (mut a, mut b, mut pos2) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
    let ok_t = if faces {
        pr.face_limit_where_defined(level, values, &mut pos2, Some((&mut a, &mut b)))
    } else {
        pr.limit_where_defined(level, values, &mut pos2, Some((&mut a, &mut b)))
    }
    .map_err(|e| e.to_string())?;
    let p = (0..n).map(|i| ok[i].then_some(pos[i])).collect();
    let t = (0..n).map(|i| ok_t[i].then_some((a[i], b[i]))).collect();
    Ok((p, t))
}

/// The child site at `level + 1` of site `i` of `level`.
fn child(r: &Refiner, level: usize, i: usize) -> usize {
    if r.scheme().limit_at_faces() {
        i // a face's child face has its index (the dual splits list faces from faces first)
    } else {
        r.refinement(level).vertex_child_vertex(i)
    }
}

fn cross(a: &P, b: &P) -> P {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: &P) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// The unit normal of a tangent pair, `None` when the pair is (nearly) degenerate.
fn normal(t: &(P, P)) -> Option<P> {
    let c = cross(&t.0, &t.1);
    let (nc, s) = (norm(&c), norm(&t.0) * norm(&t.1));
    (nc > 1e-6 * s && s > 0.0).then(|| c.map(|x| x / nc))
}

/// Whether OpenSubdiv's masks (Catmull-Clark, Loop) are the exact limit at vertex `i` of
/// `level`: not at an interior vertex of valence 2 (a known exception of OpenSubdiv's, see
/// `tests/surface.rs`), and for tangents only at interior vertices and boundaries of two
/// faces, where they are the unmodified rules' left eigenvectors (`tests/eigen.rs`,
/// `tangent_masks_span_the_subdominant_eigenspace`); the other schemes' masks are exact
/// wherever they are defined.
fn exact_masks(r: &Refiner, level: usize, i: usize, tangents: bool) -> bool {
    if !matches!(r.scheme(), SchemeKind::CatmullClark | SchemeKind::Loop) {
        return true;
    }
    let l = r.level(level);
    let boundary = l.is_vertex_boundary(i);
    if l.is_vertex_non_manifold(i) || (!boundary && l.vertex_edges(i).len() == 2) {
        return false;
    }
    !tangents || !boundary || l.vertex_faces(i).len() == 2
}

/// Limit invariance under one more step (`tangents`: the tangent planes instead).
fn limits_invariant(
    scheme: Scheme,
    soup: &MeshSoup,
    levels: usize,
    tangents: bool,
) -> Result<usize, String> {
    let Some(r) = refiner(scheme, soup, levels) else {
        return Ok(0);
    };
    let all = PrimvarRefiner::new(&r)
        .interpolate_all(&soup.positions)
        .map_err(|e| e.to_string())?;
    let tol = 1e-10 * bbox_diagonal(&soup.positions);
    // Catmull-Clark's limit masks are exact on quads, from level 1 on.
    let first = usize::from(scheme.0 == SchemeKind::CatmullClark);
    let mut checked = 0;
    for l in first..levels {
        let (p0, t0) = limits(&r, l, &all[l])?;
        let (p1, t1) = limits(&r, l + 1, &all[l + 1])?;
        for i in 0..p0.len() {
            if !exact_masks(&r, l, i, tangents) {
                continue;
            }
            let c = child(&r, l, i);
            if tangents {
                let Some(a) = &t0[i] else { continue };
                let Some(b) = &t1[c] else {
                    return Err(format!(
                        "{scheme:?} level {l} site {i}: tangents, but none at its child {c}"
                    ));
                };
                let (Some(na), Some(nb)) = (normal(a), normal(b)) else {
                    continue;
                };
                let s = norm(&cross(&na, &nb));
                if s > 1e-8 {
                    return Err(format!(
                        "{scheme:?} level {l} site {i}: tangent planes differ by {s:e} ({a:?} vs {b:?})"
                    ));
                }
            } else {
                let Some(a) = &p0[i] else { continue };
                let Some(b) = &p1[c] else {
                    return Err(format!(
                        "{scheme:?} level {l} site {i}: a limit, but none at its child {c}"
                    ));
                };
                if dist(a, b) > tol {
                    return Err(format!(
                        "{scheme:?} level {l} site {i}: limit {a:?} vs child {b:?}"
                    ));
                }
            }
            checked += 1;
        }
    }
    Ok(checked)
}

#[cfg(feature = "rayon")]
fn same_on_two_threads(scheme: Scheme, soup: &MeshSoup, levels: usize) -> Result<(), String> {
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| e.to_string())?;
        pool.install(|| {
            let Some(r) = refiner(scheme, soup, levels) else {
                return Ok(None);
            };
            let all = PrimvarRefiner::new(&r)
                .interpolate_all(&soup.positions)
                .map_err(|e| e.to_string())?;
            let st = StencilTable::refined(&r, levels).map_err(|e| e.to_string())?;
            let lim = limits(&r, levels, &all[levels])?;
            Ok::<_, String>(Some((all, st, lim)))
        })
    };
    if run(1)? == run(2)? {
        Ok(())
    } else {
        Err(format!("{scheme:?}: one and two threads differ"))
    }
}

macro_rules! laws {
    ($name:ident, $kind:expr) => {
        laws!($name, $kind, Options::default());
    };
    ($name:ident, $kind:expr, $options:expr) => {
        mod $name {
            use super::*;

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(256))]

                #[test]
                fn stencils_equal_interpolation(s in meshes($kind), levels in 1usize..=2) {
                    let r = super::stencils_equal_interpolation(($kind, $options), &s, levels);
                    prop_assert!(r.is_ok(), "{:?}", r);
                }

                #[cfg(feature = "rayon")]
                #[test]
                fn independent_of_the_thread_count(s in meshes($kind), levels in 1usize..=2) {
                    let r = same_on_two_threads(($kind, $options), &s, levels);
                    prop_assert!(r.is_ok(), "{:?}", r);
                }

                #[test]
                fn limits_invariant_under_refinement(s in meshes($kind), levels in 1usize..=3) {
                    let r = limits_invariant(($kind, $options), &s, levels, false);
                    prop_assert!(r.is_ok(), "{:?}", r);
                }

                #[test]
                fn tangent_planes_invariant_under_refinement(s in meshes($kind), levels in 1usize..=3) {
                    let r = limits_invariant(($kind, $options), &s, levels, true);
                    prop_assert!(r.is_ok(), "{:?}", r);
                }
            }
        }
    };
}

laws!(catmull_clark, SchemeKind::CatmullClark);
laws!(loop_, SchemeKind::Loop);
laws!(bilinear, SchemeKind::Bilinear);
laws!(sqrt3, SchemeKind::Sqrt3);
laws!(interpolating_sqrt3, SchemeKind::InterpolatingSqrt3);
laws!(doo_sabin, SchemeKind::DooSabin);
laws!(mid_edge, SchemeKind::MidEdge);
laws!(
    mid_edge_improved,
    SchemeKind::MidEdge,
    Options::default().with_mid_edge_weights(krpa_scheme::MidEdgeWeights::Improved)
);
laws!(butterfly, SchemeKind::Butterfly);
laws!(kobbelt, SchemeKind::Kobbelt);

/// The laws are not vacuous: on fixed meshes each scheme has sites with limits and (except
/// interpolating sqrt(3)) with tangents, and they are checked.
#[test]
fn every_scheme_has_checked_limits() {
    let cases = [
        (SchemeKind::CatmullClark, shapes::cube()),
        (SchemeKind::Loop, shapes::octahedron()),
        (SchemeKind::Bilinear, shapes::cube()),
        (SchemeKind::Sqrt3, shapes::octahedron()),
        (SchemeKind::Sqrt3, shapes::tri_grid(3, 3)),
        (SchemeKind::InterpolatingSqrt3, shapes::octahedron()),
        (SchemeKind::InterpolatingSqrt3, shapes::tri_grid(3, 3)),
        (SchemeKind::DooSabin, shapes::cube()),
        (SchemeKind::MidEdge, shapes::cube()),
        (SchemeKind::Butterfly, shapes::octahedron()),
        (SchemeKind::Kobbelt, shapes::quad_torus(4, 4)),
    ];
    let improved = Options::default().with_mid_edge_weights(krpa_scheme::MidEdgeWeights::Improved);
    let cases = cases
        .into_iter()
        .map(|(k, s)| ((k, Options::default()), s))
        .chain([((SchemeKind::MidEdge, improved), shapes::octahedron())]);
    for (k, s) in cases {
        let p = limits_invariant(k, &s, 3, false).unwrap();
        assert!(p > 0, "{k:?}: no limit positions checked");
        if k.0 != SchemeKind::InterpolatingSqrt3 {
            let t = limits_invariant(k, &s, 3, true).unwrap();
            assert!(t > 0, "{k:?}: no tangents checked");
        }
    }
}
