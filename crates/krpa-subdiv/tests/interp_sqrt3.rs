//! The interpolating sqrt(3) scheme of Labsik and Greiner (`krpa_subdiv::interpolating_sqrt3`,
//! weights in `krpa_scheme::InterpolatingSqrt3`) against OpenMesh's `InterpolatingSqrt3LGT`
//! through ffi-ref: closed triangle meshes (random ones from krpa-testkit and every closed
//! manifold triangle mesh of `tests/data/osd-shapes`) and open ones without ears (the
//! boundary rules of Labsik and Greiner) at 1 to 3 steps, positions to 1e-12 of the
//! bounding-box diagonal, faces up to order; where OpenMesh's ear rule is dead code, krpa's
//! ear rule by hand. Also: interpolation, affine invariance, and that the comparison fails
//! for a wrong weight.
//!
//! Where the oracle is wrong: OpenMesh keeps the extraordinary weights in a table of 50
//! valences and indexes it without a check, so shapes with a vertex of valence 50 or more
//! (`loop_pole64`, `loop_pole360`) are left out.

mod splits;

use ffi_ref::MeshSoup;
use ffi_ref::openmesh::{self, OmScheme};
use krpa_curve::{PolygonKind, ternary_four_point_subdivision};
use krpa_scheme::{InterpolatingSqrt3, Options, SchemeKind};
use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor, interpolating_sqrt3};
use krpa_testkit::compare::compare_meshes;
use krpa_testkit::{data, shapes, strategies};
use proptest::prelude::*;
use splits::{affine, keeps_points, run};

const TOL: f64 = 1e-12;

fn max_valence(s: &MeshSoup) -> usize {
    let mut n = vec![0usize; s.num_vertices()];
    for (a, b) in s.edges() {
        n[a as usize] += 1;
        n[b as usize] += 1;
    }
    n.into_iter().max().unwrap_or(0)
}

fn same_as_openmesh(s: &MeshSoup, steps: u32) -> Result<(), String> {
    let k = run(interpolating_sqrt3, s, steps as usize).map_err(|e| e.to_string())?;
    let om =
        openmesh::subdivide(s, OmScheme::InterpolatingSqrt3, steps).map_err(|e| e.to_string())?;
    compare_meshes(&k[steps as usize], &om, TOL).map_err(|e| format!("vs OpenMesh: {e}"))
}

/// The engine (`SchemeKind::InterpolatingSqrt3` on the sqrt(3) split, its weight table from
/// `InterpolatingSqrt3`): the last level of `Refiner` and `PrimvarRefiner` against OpenMesh,
/// and against the own function vertex for vertex (the same numbering) to 1e-12.
fn engine_same_as_openmesh(s: &MeshSoup, steps: u32) -> Result<(), String> {
    let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices);
    let mut r = Refiner::new(SchemeKind::InterpolatingSqrt3, Options::default(), &d)
        .map_err(|e| e.to_string())?;
    r.refine_uniform(steps as usize)
        .map_err(|e| e.to_string())?;
    let points = PrimvarRefiner::new(&r)
        .interpolate_all(&s.positions)
        .map_err(|e| e.to_string())?;
    let faces = r.faces(steps as usize);
    let ours = MeshSoup::new(
        points[steps as usize].clone(),
        faces.iter().map(|f| f.len() as u32).collect(),
        faces.vertices().to_vec(),
    )
    .map_err(|e| e.to_string())?;
    let om =
        openmesh::subdivide(s, OmScheme::InterpolatingSqrt3, steps).map_err(|e| e.to_string())?;
    compare_meshes(&ours, &om, TOL).map_err(|e| format!("engine vs OpenMesh: {e}"))?;
    let own = run(interpolating_sqrt3, s, steps as usize).map_err(|e| e.to_string())?;
    let scale = s
        .positions
        .iter()
        .flatten()
        .fold(1.0f64, |m, x| m.max(x.abs()));
    for (i, (a, b)) in points[steps as usize]
        .iter()
        .zip(&own[steps as usize].positions)
        .enumerate()
    {
        let d = (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max);
        if d > TOL * scale {
            return Err(format!("engine vs own, vertex {i}: {a:?} vs {b:?}"));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// The engine on random closed triangle meshes equals OpenMesh at 1 to 3 steps.
    #[test]
    fn engine_equals_openmesh(s in strategies::closed_tri_shape(), steps in 1u32..=3) {
        engine_same_as_openmesh(&s, steps).map_err(TestCaseError::fail)?;
    }
}

/// The soup of level `level` of the engine's refinement of `s` (its faces and points).
fn engine_level(s: &MeshSoup, level: usize) -> MeshSoup {
    let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices);
    let mut r = Refiner::new(SchemeKind::InterpolatingSqrt3, Options::default(), &d).unwrap();
    r.refine_uniform(level).unwrap();
    let points = PrimvarRefiner::new(&r)
        .interpolate_all(&s.positions)
        .unwrap();
    let faces = r.faces(level);
    MeshSoup::new(
        points[level].clone(),
        faces.iter().map(|f| f.len() as u32).collect(),
        faces.vertices().to_vec(),
    )
    .unwrap()
}

/// Whether a face of `s` has two or more boundary edges (an ear).
fn has_ear(s: &MeshSoup) -> bool {
    let mut uses = std::collections::HashMap::new();
    for (a, b) in s.edges() {
        uses.insert((a.min(b), a.max(b)), 0usize);
    }
    let faces: Vec<&[u32]> = s
        .face_sizes
        .iter()
        .scan(0usize, |o, &n| {
            let f = &s.face_indices[*o..*o + n as usize];
            *o += n as usize;
            Some(f)
        })
        .collect();
    for f in &faces {
        for i in 0..f.len() {
            let (a, b) = (f[i], f[(i + 1) % f.len()]);
            *uses.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    faces.iter().any(|f| {
        (0..f.len())
            .filter(|&i| {
                let (a, b) = (f[i], f[(i + 1) % f.len()]);
                uses[&(a.min(b), a.max(b))] == 1
            })
            .count()
            >= 2
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Open triangle meshes without ears (triangle fans, jittered; and every open shape of
    /// krpa-testkit once refined, which leaves no ear) equal OpenMesh's boundary rules at
    /// 1 to 3 steps: the boundary kept in odd steps and trisected by the ternary four-point
    /// rule in even ones, the face points of boundary triangles by the one-edge rule,
    /// interior faces at boundary vertices by the 12-point stencil walking along the
    /// boundary as OpenMesh's half-edges do.
    #[test]
    fn open_meshes_equal_openmesh(s in strategies::open_tri_shape(), steps in 1u32..=3) {
        let base = if has_ear(&s) { engine_level(&s, 1) } else { s };
        prop_assert!(!has_ear(&base));
        engine_same_as_openmesh(&base, steps).map_err(TestCaseError::fail)?;
    }
}

/// Where OpenMesh differs: its `InterpolatingSqrt3LGT` means to give a triangle with two
/// boundary edges (an ear) the point `7/24 b + 3/8 (a + c) - 1/24 d` and a lone triangle
/// its centroid, but tests `is_boundary` on the face's own next and previous half-edges,
/// which are never boundary half-edges, so every boundary triangle takes the one-edge rule
/// on its first boundary edge (walking along the boundary for the far points). krpa
/// applies the rules as written ([`InterpolatingSqrt3::BOUNDARY_FACE_EAR`],
/// `BOUNDARY_FACE_ALONE`): checked by hand here, on the unit square of two ears, and the
/// difference from OpenMesh is asserted so that a change on either side is seen.
#[test]
fn ears_take_the_ear_rule_where_openmesh_does_not() {
    let s = shapes::tri_grid(1, 1);
    assert!(has_ear(&s));
    let l1 = engine_level(&s, 1);
    let [t, o, d] = InterpolatingSqrt3::BOUNDARY_FACE_EAR;
    let fv = &s.face_indices;
    for f in 0..2 {
        let c = &fv[3 * f..3 * f + 3];
        // The tip: the corner not on the diagonal (the edge shared by both faces).
        let shared: Vec<u32> = c
            .iter()
            .copied()
            .filter(|v| fv[3 * (1 - f)..3 * (2 - f)].contains(v))
            .collect();
        let tip = *c.iter().find(|v| !shared.contains(v)).unwrap();
        let far = *fv[3 * (1 - f)..3 * (2 - f)]
            .iter()
            .find(|v| !shared.contains(v))
            .unwrap();
        let p = |v: u32| s.positions[v as usize];
        let want: Vec<f64> = (0..3)
            .map(|k| t * p(tip)[k] + o * (p(shared[0])[k] + p(shared[1])[k]) + d * p(far)[k])
            .collect();
        let got = l1.positions[4 + f];
        assert!(
            (0..3).all(|k| (got[k] - want[k]).abs() < 1e-15),
            "face {f}: {got:?} vs {want:?}"
        );
    }
    let om = openmesh::subdivide(&s, OmScheme::InterpolatingSqrt3, 1).unwrap();
    assert!(compare_meshes(&l1, &om, TOL).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random closed triangle meshes (tetrahedra, octahedra, icosahedra, tori; jittered).
    #[test]
    fn closed_meshes_equal_openmesh(s in strategies::closed_tri_shape(), steps in 1u32..=3) {
        same_as_openmesh(&s, steps).map_err(TestCaseError::fail)?;
    }

    /// Every level keeps the points of the level before (interpolating), and refining an
    /// affinely mapped mesh is mapping the refined mesh.
    #[test]
    fn interpolates_and_is_affine_invariant(s in strategies::closed_tri_shape()) {
        let a = run(interpolating_sqrt3, &s, 2).unwrap();
        prop_assert!(keeps_points(&a[0], &a[1]) && keeps_points(&a[1], &a[2]));
        let b = run(interpolating_sqrt3, &s.map_positions(affine), 2).unwrap();
        prop_assert!(compare_meshes(&a[2].map_positions(affine), &b[2], TOL).is_ok());
    }
}

#[test]
fn closed_osd_shapes_equal_openmesh() {
    let mut failures = Vec::new();
    let mut compared = 0;
    for shape in data::osd_shapes().expect("osd-shapes") {
        let s = MeshSoup {
            creases: Vec::new(),
            corners: Vec::new(),
            holes: Vec::new(),
            ..shape.soup.clone()
        };
        let mut used = vec![false; s.num_vertices()];
        for &v in &s.face_indices {
            used[v as usize] = true;
        }
        if !s.is_triangles()
            || !s.is_closed()
            || s.manifold_defect().is_some()
            || !used.iter().all(|&u| u)
            || max_valence(&s) >= 50
        {
            continue;
        }
        compared += 1;
        for steps in 1..=3 {
            if let Err(e) = same_as_openmesh(&s, steps) {
                failures.push(format!("{} at {steps}: {e}", shape.name));
            }
        }
    }
    assert!(compared >= 5, "only {compared} closed triangle shapes");
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The extraordinary stencils at valences 3 to 20: they sum to 1, and on a planar regular
/// ring around the corner their neighbour part points from the corner towards the face (it
/// is symmetric about the face's direction), as a face point must.
#[test]
fn corner_stencils_are_affine_and_symmetric() {
    let mut w = Vec::new();
    for k in 3..=20 {
        let c = InterpolatingSqrt3::corner_weights(k, &mut w);
        assert!((c + w.iter().sum::<f64>() - 1.0).abs() < 1e-14, "k = {k}");
        // The corner at the origin, its ring on the unit circle; the face lies between
        // u_{K-1} and u_0, at angle 0.
        let (mut x, mut y) = (0.0, 0.0);
        for (i, wi) in w.iter().enumerate() {
            // u_0 is the corner before the vertex in the face, then away from the face:
            // put u_i at angle -(2 pi i / K) - pi / K from the face direction (angle 0).
            let t = -(2.0 * std::f64::consts::PI * i as f64 / k as f64)
                - std::f64::consts::PI / k as f64;
            x += wi * t.cos();
            y += wi * t.sin();
        }
        assert!(y.abs() < 1e-14, "k = {k}: off the face direction by {y}");
        assert!(x > 0.0, "k = {k}");
    }
}

/// The comparison can fail: OpenMesh's result differs from Kobbelt's (approximating)
/// sqrt(3) on the same mesh.
#[test]
fn comparison_detects_another_scheme() {
    let s = shapes::icosahedron();
    let k = run(krpa_subdiv::sqrt3, &s, 1).unwrap();
    let om = openmesh::subdivide(&s, OmScheme::InterpolatingSqrt3, 1).unwrap();
    assert!(compare_meshes(&k[1], &om, TOL).is_err());
}

// Creases (issue 13): a crease edge of sharpness at least 1 is refined as the boundary
// (kept in odd steps, trisected in even ones by the ternary four-point rule along its
// chain, one unit of sharpness per step pair), so after every two steps a crease chain is
// krpa-curve's `ternary_four_point_subdivision` of the chain (an independent
// implementation of the rule, from Hassan, Ivrissimtzis, Dodgson and Sabin 2002).

type P3 = [f64; 3];

/// A triangulated torus of `n x m` vertices (radii 3 and 1), vertex `(i, j)` at `i m + j`,
/// each moved by `jitter[k]`.
fn torus(n: usize, m: usize, jitter: &[P3]) -> MeshSoup {
    let mut pos = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (u, v) = (
                i as f64 / n as f64 * std::f64::consts::TAU,
                j as f64 / m as f64 * std::f64::consts::TAU,
            );
            let r = 3.0 + v.cos();
            let d = jitter.get(i * m + j).copied().unwrap_or([0.0; 3]);
            pos.push([r * u.cos() + d[0], r * u.sin() + d[1], v.sin() + d[2]]);
        }
    }
    let at = |i: usize, j: usize| ((i % n) * m + j % m) as u32;
    let mut fv = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            fv.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    MeshSoup::new(pos, vec![3; fv.len() / 3], fv).unwrap()
}

/// The chain of sharp (or, with `boundary`, boundary) edges of `level` from `start`
/// through `second`: its vertices in order, until it closes or ends.
fn chain(level: &krpa_subdiv::Level, start: u32, second: u32, boundary: bool) -> Vec<u32> {
    let on = |e: u32| {
        if boundary {
            level.edge_faces(e as usize).len() == 1
        } else {
            level.edge_sharpness(e as usize) > 0.0
        }
    };
    let mut out = vec![start, second];
    loop {
        let (prev, cur) = (out[out.len() - 2], out[out.len() - 1]);
        let next: Vec<u32> = level
            .vertex_edges(cur as usize)
            .iter()
            .filter(|&&e| on(e))
            .map(|&e| {
                let [a, b] = level.edge_vertices(e as usize);
                if a == cur { b } else { a }
            })
            .filter(|&x| x != prev)
            .collect();
        match next.as_slice() {
            [] => return out,
            [x] if *x == start => return out,
            [x] => out.push(*x),
            _ => panic!("the chain branches at {cur}"),
        }
        assert!(out.len() <= level.num_vertices());
    }
}

/// Refines `s` with its tags, `levels` steps, on `threads` rayon threads.
fn tagged(s: &MeshSoup, levels: usize, threads: usize) -> (Refiner, Vec<Vec<P3>>) {
    let creases: Vec<[u32; 2]> = s.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = s.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = s.corners.iter().map(|c| c.0).collect();
    let vs: Vec<f32> = s.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &vs);
    let mut r = Refiner::new(SchemeKind::InterpolatingSqrt3, Options::default(), &d).unwrap();
    r.refine_uniform(levels).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let p = pool.install(|| {
        PrimvarRefiner::new(&r)
            .interpolate_all(&s.positions)
            .unwrap()
    });
    (r, p)
}

fn distance(a: P3, b: P3) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt()
}

fn jitter(n: usize) -> impl Strategy<Value = Vec<P3>> {
    prop::collection::vec(prop::array::uniform3(-0.2..0.2_f64), n)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A closed crease chain (a meridian of a jittered torus) after 2 and 4 steps is the
    /// ternary four-point rule applied once and twice to the chain, to 1e-12; an open chain
    /// (half a meridian, its ends darts) is the open rule with krpa-curve's ghost points
    /// `2 p_0 - p_1` (the phantom `InterpolatingSqrt3::END_EXTRAPOLATION`).
    #[test]
    fn crease_chains_are_the_ternary_four_point_rule(
        j in jitter(8 * 6),
        sharpness in prop_oneof![Just(2.0f32), Just(10.0f32)],
        closed in any::<bool>(),
    ) {
        let mut s = torus(8, 6, &j);
        let (n, kind) = if closed { (6, PolygonKind::Closed) } else { (3, PolygonKind::Open) };
        s.creases = (0..n).map(|k| (k, (k + 1) % 6, sharpness)).collect();
        let (r, p) = tagged(&s, 4, 1);
        let vertices: Vec<u32> = (0..if closed { 6 } else { 4 }).collect();
        let points: Vec<P3> = vertices.iter().map(|&v| s.positions[v as usize]).collect();
        for pair in 1..=2usize {
            let want = ternary_four_point_subdivision(&points, kind, pair).unwrap();
            // The first new vertex after vertex 0 on the chain towards vertex 1: the chain
            // of the refined level, started at 0 in the direction whose third vertex is 1.
            let level = r.level(2 * pair);
            if sharpness < 10.0 && pair == 2 {
                // Sharpness 2: sharp for two step pairs, then smooth (no sharp edge left).
                prop_assert!((0..level.num_edges()).all(|e| level.edge_sharpness(e) == 0.0));
                continue;
            }
            let firsts: Vec<u32> = level
                .vertex_edges(0)
                .iter()
                .filter(|&&e| level.edge_sharpness(e as usize) > 0.0)
                .map(|&e| level.edge_vertices(e as usize).into_iter().find(|&x| x != 0).unwrap())
                .collect();
            let stride = 3usize.pow(pair as u32);
            let got = firsts
                .into_iter()
                .map(|f| chain(level, 0, f, false))
                .find(|c| c.get(stride) == Some(&1))
                .expect("the chain through 0 and 1");
            prop_assert_eq!(got.len(), want.len());
            for (k, (&v, w)) in got.iter().zip(&want).enumerate() {
                let q = p[2 * pair][v as usize];
                prop_assert!(distance(q, *w) <= 1e-12, "pair {pair}, point {k}: {q:?} vs {w:?}");
            }
        }
    }

    /// The boundary of an open mesh (a jittered triangle fan) after 2 steps is the closed
    /// ternary four-point rule applied to the boundary polygon.
    #[test]
    fn boundaries_are_the_ternary_four_point_rule(v in 3u32..10, j in jitter(10)) {
        let mut s = shapes::fan(v, false);
        for (p, d) in s.positions.iter_mut().zip(&j) {
            for k in 0..3 {
                p[k] += d[k];
            }
        }
        let (r, p) = tagged(&s, 2, 1);
        let ring: Vec<P3> = (1..=v).map(|k| s.positions[k as usize]).collect();
        let want = ternary_four_point_subdivision(&ring, PolygonKind::Closed, 1).unwrap();
        let level = r.level(2);
        let firsts: Vec<u32> = level
            .vertex_edges(1)
            .iter()
            .filter(|&&e| level.edge_faces(e as usize).len() == 1)
            .map(|&e| level.edge_vertices(e as usize).into_iter().find(|&x| x != 1).unwrap())
            .collect();
        let got = firsts
            .into_iter()
            .map(|f| chain(level, 1, f, true))
            .find(|c| c.get(3) == Some(&2))
            .expect("the boundary through 1 and 2");
        prop_assert_eq!(got.len(), want.len());
        for (k, (&x, w)) in got.iter().zip(&want).enumerate() {
            prop_assert!(distance(p[2][x as usize], *w) <= 1e-12, "point {k}");
        }
    }

    /// Sharpness 0 on every edge and vertex equals the untagged result bit for bit.
    #[test]
    fn zero_sharpness_equals_untagged(
        s in prop_oneof![strategies::closed_tri_shape(), strategies::open_tri_shape()],
        levels in 1usize..4,
    ) {
        let plain = tagged(&s, levels, 1).1;
        let mut z = s.clone();
        z.creases = s.edges().into_iter().map(|(a, b)| (a, b, 0.0)).collect();
        z.corners = (0..s.num_vertices() as u32).map(|v| (v, 0.0)).collect();
        prop_assert_eq!(tagged(&z, levels, 1).1, plain);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Random closed and open triangle meshes with random sharp and semi-sharp creases and
    /// corners refine without error to finite points, keep every vertex of the level
    /// before, are identical on one and two threads, and their stencil tables equal the
    /// level-by-level interpolation.
    #[test]
    fn random_creases_refine(
        s in prop_oneof![strategies::closed_tri_shape(), strategies::open_tri_shape()]
            .prop_flat_map(strategies::creased),
        levels in 1usize..4,
    ) {
        let (r, one) = tagged(&s, levels, 1);
        let (_, two) = tagged(&s, levels, 2);
        prop_assert!(one.iter().flatten().flatten().all(|x| x.is_finite()));
        prop_assert_eq!(&one, &two);
        let scale = s.scale().max(1.0);
        for l in 0..=levels {
            if l > 0 {
                prop_assert_eq!(&one[l][..one[l - 1].len()], &one[l - 1][..]);
            }
            let st = krpa_subdiv::StencilTable::refined(&r, l).unwrap();
            let mut out = vec![[0.0; 3]; st.len()];
            st.apply(&s.positions, &mut out).unwrap();
            prop_assert_eq!(out.len(), one[l].len());
            for (a, b) in out.iter().zip(&one[l]) {
                prop_assert!(distance(*a, *b) <= 1e-12 * scale, "level {l}: {a:?} vs {b:?}");
            }
        }
    }
}
