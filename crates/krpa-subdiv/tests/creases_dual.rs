//! Creases of the dual schemes, Doo-Sabin and mid-edge (issue 13, "sharp and semi-sharp
//! creases for every scheme"): Chaikin's quadratic B-spline rule along crease chains
//! (Chaikin, *Computer Graphics and Image Processing* 3, 1974; the crease and boundary
//! rule of Doo-Sabin surfaces, Nasri 1987), checked against krpa-curve's own `chaikin`
//! (an independent implementation of the corner-cutting masks `(3, 1) / 4`, `(1, 3) / 4`).
//! A sharp chain's refined points are the Chaikin points of the chain after every step; a
//! corner keeps its position and ends the chains through it; semi-sharp edges blend the
//! smooth and sharp points by OpenSubdiv's rule and decay by one per step.

#![allow(clippy::needless_range_loop)]

mod common;

use krpa_core::Euclidean;
use krpa_curve::{PolygonKind, chaikin};
use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{Level, PrimvarRefiner, Refiner, SubdivError, TopologyDescriptor};
use krpa_testkit::MeshSoup;
use krpa_testkit::strategies::{
    closed_quad_shape, closed_tri_shape, creased, open_quad_shape, open_tri_shape,
};
use proptest::prelude::*;

type P3 = [f64; 3];

const DUAL: [SchemeKind; 2] = [SchemeKind::DooSabin, SchemeKind::MidEdge];

/// A quad torus of `n x m` vertices (`n` around the axis, `m` around the tube), radii 3
/// and 1, vertex `(i, j)` at index `i m + j`, each moved by `jitter[k]`.
fn torus(n: usize, m: usize, jitter: &[P3]) -> (Vec<P3>, Vec<u32>, Vec<u32>) {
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
            fv.extend_from_slice(&[at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    let sizes = vec![4; fv.len() / 4];
    (pos, sizes, fv)
}

fn refine(
    scheme: SchemeKind,
    d: &TopologyDescriptor<'_>,
    pos: &[P3],
    levels: usize,
) -> (Refiner, Vec<Vec<P3>>) {
    let mut r = Refiner::new(scheme, Options::default(), d).unwrap();
    r.refine_uniform(levels).unwrap();
    let p = PrimvarRefiner::new(&r).interpolate_all(pos).unwrap();
    (r, p)
}

/// The sharp neighbours of `v` in `level`.
fn sharp_neighbours(level: &Level, v: u32) -> Vec<u32> {
    level
        .vertex_edges(v as usize)
        .iter()
        .filter(|&&e| level.edge_sharpness(e as usize) > 0.0)
        .map(|&e| {
            let [a, b] = level.edge_vertices(e as usize);
            if a == v { b } else { a }
        })
        .collect()
}

/// Every sharp chain of `level` as its vertices in order: closed chains (every vertex with
/// two sharp edges) once each, open ones from an end (a vertex with one sharp edge or more
/// than two) to the next end.
fn sharp_chains(level: &Level) -> (Vec<Vec<u32>>, Vec<Vec<u32>>) {
    let n = level.num_vertices();
    let degree: Vec<usize> = (0..n as u32)
        .map(|v| sharp_neighbours(level, v).len())
        .collect();
    let mut used = std::collections::HashSet::new();
    let (mut closed, mut open) = (Vec::new(), Vec::new());
    let key = |a: u32, b: u32| (a.min(b), a.max(b));
    let walk = |start: u32, first: u32, used: &mut std::collections::HashSet<(u32, u32)>| {
        let mut chain = vec![start, first];
        used.insert(key(start, first));
        loop {
            let cur = *chain.last().unwrap();
            if cur == start || degree[cur as usize] != 2 {
                return chain;
            }
            let next = sharp_neighbours(level, cur)
                .into_iter()
                .find(|&x| !used.contains(&key(cur, x)))
                .unwrap();
            used.insert(key(cur, next));
            chain.push(next);
        }
    };
    for v in 0..n as u32 {
        if degree[v as usize] != 0 && degree[v as usize] != 2 {
            for w in sharp_neighbours(level, v) {
                if !used.contains(&key(v, w)) {
                    open.push(walk(v, w, &mut used));
                }
            }
        }
    }
    for v in 0..n as u32 {
        if degree[v as usize] == 2
            && let Some(w) = sharp_neighbours(level, v)
                .into_iter()
                .find(|&w| !used.contains(&key(v, w)))
        {
            let mut c = walk(v, w, &mut used);
            c.pop();
            closed.push(c);
        }
    }
    (closed, open)
}

/// Whether `got` is `want` as a closed (any rotation) or open sequence, in either direction,
/// to `tol`.
fn same_sequence(got: &[P3], want: &[P3], closed: bool, tol: f64) -> bool {
    if got.len() != want.len() {
        return false;
    }
    let n = got.len();
    let shifts = if closed { n } else { 1 };
    for reverse in [false, true] {
        for s in 0..shifts {
            let ok = (0..n).all(|k| {
                let i = if reverse {
                    (s + n - k) % n
                } else {
                    (s + k) % n
                };
                let i = if !closed && reverse { n - 1 - k } else { i };
                got[i].distance(want[k]) <= tol
            });
            if ok {
                return true;
            }
        }
    }
    false
}

fn jitter(n: usize) -> impl Strategy<Value = Vec<P3>> {
    prop::collection::vec(prop::array::uniform3(-0.2..0.2_f64), n)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// A closed crease chain (a meridian of a jittered quad torus, infinitely sharp) after
    /// 1, 2 and 3 steps of either dual scheme is krpa-curve's closed Chaikin polygon of the
    /// chain after as many rounds, to 1e-12; it stays the one closed sharp chain.
    #[test]
    fn closed_chain_is_chaikin(j in jitter(8 * 6), scheme in prop::sample::select(DUAL.to_vec())) {
        let (pos, sizes, fv) = torus(8, 6, &j);
        let creases: Vec<[u32; 2]> = (0..6).map(|k| [k, (k + 1) % 6]).collect();
        let cs = vec![10.0f32; creases.len()];
        let d = TopologyDescriptor::new(pos.len(), &sizes, &fv).with_creases(&creases, &cs);
        let (r, p) = refine(scheme, &d, &pos, 3);
        let chain: Vec<P3> = (0..6).map(|v| pos[v]).collect();
        for l in 1..=3 {
            let want = chaikin(&chain, PolygonKind::Closed, l).unwrap();
            let (closed, open) = sharp_chains(r.level(l));
            prop_assert!(open.is_empty(), "level {l}: open chains {open:?}");
            prop_assert_eq!(closed.len(), 1);
            let got: Vec<P3> = closed[0].iter().map(|&v| p[l][v as usize]).collect();
            prop_assert!(same_sequence(&got, &want, true, 1e-12), "{scheme:?} level {l}: {got:?} vs {want:?}");
        }
    }

    /// An open crease chain between two sharp corners (part of a meridian, corners tagged
    /// infinitely sharp at its ends) refines, step after step, to the corners with the
    /// open Chaikin polygon of the previous chain between them (krpa-curve's open `chaikin`
    /// drops the ends; the corners keep them), to 1e-12; the corners stay where they are.
    #[test]
    fn open_chain_between_corners_is_chaikin(j in jitter(8 * 8), scheme in prop::sample::select(DUAL.to_vec())) {
        let (pos, sizes, fv) = torus(8, 8, &j);
        let creases: Vec<[u32; 2]> = (0..4).map(|k| [k, k + 1]).collect();
        let cs = vec![10.0f32; creases.len()];
        let d = TopologyDescriptor::new(pos.len(), &sizes, &fv)
            .with_creases(&creases, &cs)
            .with_corners(&[0, 4], &[10.0, 10.0]);
        let (r, p) = refine(scheme, &d, &pos, 3);
        let mut chain: Vec<P3> = (0..5).map(|v| pos[v]).collect();
        for l in 1..=3 {
            let mut want = vec![chain[0]];
            want.extend(chaikin(&chain, PolygonKind::Open, 1).unwrap());
            want.push(*chain.last().unwrap());
            let (closed, open) = sharp_chains(r.level(l));
            prop_assert!(closed.is_empty());
            prop_assert_eq!(open.len(), 1);
            let got: Vec<P3> = open[0].iter().map(|&v| p[l][v as usize]).collect();
            prop_assert!(same_sequence(&got, &want, false, 1e-12), "{scheme:?} level {l}: {got:?} vs {want:?}");
            let ends = [got[0], got[got.len() - 1]];
            prop_assert!(ends == [pos[0], pos[4]] || ends == [pos[4], pos[0]]);
            chain = want;
        }
    }
}

/// A corner by the crease count (a meridian and a parallel crossing: four crease edges)
/// stays where it is at every level, and the four chains end there; a sharp vertex with no
/// crease edges is kept too (Doo-Sabin: the corners around it meet there; mid-edge: its
/// face is fanned around it).
#[test]
fn corners_stay() {
    let (pos, sizes, fv) = torus(8, 6, &[]);
    let mut creases: Vec<[u32; 2]> = (0..6).map(|k| [k, (k + 1) % 6]).collect();
    creases.extend((0..8u32).map(|i| [i * 6, ((i + 1) % 8) * 6]));
    let cs = vec![10.0f32; creases.len()];
    for scheme in DUAL {
        let d = TopologyDescriptor::new(pos.len(), &sizes, &fv).with_creases(&creases, &cs);
        let (r, p) = refine(scheme, &d, &pos, 3);
        for l in 1..=3 {
            let lv = r.level(l);
            let hubs: Vec<u32> = (0..lv.num_vertices() as u32)
                .filter(|&v| sharp_neighbours(lv, v).len() == 4)
                .collect();
            assert_eq!(hubs.len(), 1, "{scheme:?} level {l}");
            assert_eq!(p[l][hubs[0] as usize], pos[0], "{scheme:?} level {l}");
            let (closed, open) = sharp_chains(lv);
            assert_eq!((closed.len(), open.len()), (0, 2), "{scheme:?} level {l}");
        }
        // A sharp vertex alone: its point is kept, level after level.
        let d = TopologyDescriptor::new(pos.len(), &sizes, &fv).with_corners(&[20], &[10.0]);
        let (_, p) = refine(scheme, &d, &pos, 3);
        for (l, level) in p.iter().enumerate().skip(1) {
            assert!(level.contains(&pos[20]), "{scheme:?} level {l}");
        }
    }
}

/// The corner index of every (face, local) of `level`, with the face's vertices.
fn corners_of(level: &Level) -> Vec<(usize, usize)> {
    (0..level.num_faces())
        .flat_map(|f| (0..level.face_vertices(f).len()).map(move |j| (f, j)))
        .collect()
}

/// Semi-sharp creases: a meridian of sharpness `s < 1` keeps Doo-Sabin's smooth topology,
/// moves each corner point beside it to `(1 - s)` of its smooth point plus `s` of the
/// Chaikin point of the crease edge at its side (OpenSubdiv's blend), and decays to smooth.
/// Mid-edge points are the mean of the two Chaikin points of their edge, so a semi-sharp
/// edge changes nothing there. Sharpness 1.5 is sharp for one step, semi-sharp (0.5) in
/// the next, smooth after.
#[test]
fn semi_sharp_blend_and_decay() {
    let (pos, sizes, fv) = torus(8, 6, &[]);
    let creases: Vec<[u32; 2]> = (0..6).map(|k| [k, (k + 1) % 6]).collect();
    let plain = TopologyDescriptor::new(pos.len(), &sizes, &fv);
    let (r0, smooth) = refine(SchemeKind::DooSabin, &plain, &pos, 1);
    let l0 = r0.level(0);
    let on_chain = |a: u32, b: u32| a < 6 && b < 6 && ((a + 1) % 6 == b || (b + 1) % 6 == a);
    for s in [0.25f32, 0.5, 0.75] {
        let cs = vec![s; creases.len()];
        let d = plain.with_creases(&creases, &cs);
        let (r, p) = refine(SchemeKind::DooSabin, &d, &pos, 1);
        assert_eq!(r.faces(1).vertices(), r0.faces(1).vertices());
        for (c, &(f, j)) in corners_of(l0).iter().enumerate() {
            let vs = l0.face_vertices(f);
            let (v, prev, next) = (
                vs[j],
                vs[(j + vs.len() - 1) % vs.len()],
                vs[(j + 1) % vs.len()],
            );
            let w = [prev, next].into_iter().find(|&w| on_chain(v, w));
            let want = match w {
                Some(w) => {
                    let t = f64::from(s);
                    let q =
                        [0, 1, 2].map(|k| 0.75 * pos[v as usize][k] + 0.25 * pos[w as usize][k]);
                    [0, 1, 2].map(|k| (1.0 - t) * smooth[1][c][k] + t * q[k])
                }
                None => smooth[1][c],
            };
            assert!(p[1][c].distance(want) <= 1e-14, "s = {s}, corner {c}");
        }
        assert!((0..r.level(1).num_edges()).all(|e| r.level(1).edge_sharpness(e) == 0.0));
        let (_, m) = refine(SchemeKind::MidEdge, &d, &pos, 1);
        let (_, m0) = refine(SchemeKind::MidEdge, &plain, &pos, 1);
        assert_eq!(m, m0);
    }
    for scheme in DUAL {
        let cs = vec![1.5f32; creases.len()];
        let d = plain.with_creases(&creases, &cs);
        let (r, _) = refine(scheme, &d, &pos, 2);
        let sharp = |l: usize| -> Vec<f32> {
            (0..r.level(l).num_edges())
                .map(|e| r.level(l).edge_sharpness(e))
                .filter(|&x| x > 0.0)
                .collect()
        };
        assert_eq!(sharp(1).len(), 12, "{scheme:?}");
        assert!(sharp(1).iter().all(|&x| x == 0.5), "{scheme:?}");
        assert!(sharp(2).is_empty(), "{scheme:?}");
    }
}

/// Sharpness 0 everywhere equals the untagged refinement exactly (faces and points).
#[test]
fn sharpness_zero_is_untagged() {
    let (pos, sizes, fv) = torus(8, 6, &[]);
    let creases: Vec<[u32; 2]> = (0..6).map(|k| [k, (k + 1) % 6]).collect();
    let cs = vec![0.0f32; creases.len()];
    let plain = TopologyDescriptor::new(pos.len(), &sizes, &fv);
    let zero = plain.with_creases(&creases, &cs).with_corners(&[7], &[0.0]);
    for scheme in DUAL {
        let (r0, p0) = refine(scheme, &plain, &pos, 3);
        let (r1, p1) = refine(scheme, &zero, &pos, 3);
        assert_eq!(p0, p1, "{scheme:?}");
        for l in 1..=3 {
            assert_eq!(r0.faces(l).vertices(), r1.faces(l).vertices(), "{scheme:?}");
        }
    }
}

/// Refines `soup` with its tags on a pool of `threads` rayon threads.
fn tagged_run(
    scheme: SchemeKind,
    soup: &MeshSoup,
    levels: usize,
    threads: usize,
) -> Result<(Refiner, Vec<Vec<P3>>), SubdivError> {
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
    let vs: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &vs);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut r = Refiner::new(scheme, Options::default(), &d)?;
        r.refine_uniform(levels)?;
        let p = PrimvarRefiner::new(&r).interpolate_all(&soup.positions)?;
        Ok((r, p))
    })
}

fn any_shape() -> BoxedStrategy<MeshSoup> {
    prop_oneof![
        closed_quad_shape(),
        open_quad_shape(),
        closed_tri_shape(),
        open_tri_shape()
    ]
    .prop_flat_map(creased)
    .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Random closed and open meshes with random sharp and semi-sharp creases and corners
    /// refine by both dual schemes without error (or the untagged mesh's own error: an
    /// interior vertex of valence 2), to finite points, identically on one and two threads;
    /// the composed stencils equal the level-by-level interpolation; face limits are
    /// defined where no tag touches the face (else `NoLimitRule` naming it) and equal to
    /// the limit of the face's child face one level down.
    #[test]
    fn random_creases_refine(soup in any_shape(), levels in 1..4usize, scheme in prop::sample::select(DUAL.to_vec())) {
        let one = tagged_run(scheme, &soup, levels, 1);
        let (r, one) = match one {
            Ok(x) => x,
            Err(e) => {
                // Only what the untagged mesh refuses too.
                let mut plain = soup.clone();
                plain.creases.clear();
                plain.corners.clear();
                let again = tagged_run(scheme, &plain, levels, 1).err();
                prop_assert_eq!(Some(&e), again.as_ref(), "{:?}", scheme);
                return Ok(());
            }
        };
        let (_, two) = tagged_run(scheme, &soup, levels, 2).unwrap();
        prop_assert!(one.iter().flatten().flatten().all(|x| x.is_finite()));
        prop_assert_eq!(&one, &two);
        if let Err(e) = common::stencils_equal_interpolation(&r, &soup.positions) {
            return Err(TestCaseError::fail(e));
        }
        let pr = PrimvarRefiner::new(&r);
        let scale = soup.scale().max(1.0);
        for l in 0..levels {
            let nf = r.level(l).num_faces();
            let mut here = vec![[0.0; 3]; nf];
            let defined = pr.face_limit_where_defined(l, &one[l], &mut here, None).unwrap();
            let mut below = vec![[0.0; 3]; r.level(l + 1).num_faces()];
            let below_defined = pr.face_limit_where_defined(l + 1, &one[l + 1], &mut below, None).unwrap();
            for f in 0..nf {
                if defined[f] {
                    prop_assert!(below_defined[f], "level {l} face {f}: child without a limit");
                    prop_assert!(here[f].distance(below[f]) <= 1e-9 * scale, "level {l} face {f}");
                }
            }
            let mut all = vec![[0.0; 3]; nf];
            match pr.face_limit(l, &one[l], &mut all, None) {
                Ok(()) => prop_assert!(defined.iter().all(|&d| d)),
                Err(SubdivError::NoLimitRule { site, index, .. }) => {
                    prop_assert_eq!(site, "face");
                    prop_assert!(!defined[index]);
                }
                Err(e) => return Err(TestCaseError::fail(e.to_string())),
            }
        }
    }
}
