//! The mid-edge scheme's improved weights at extraordinary faces
//! ([`MidEdgeWeights::Improved`], [`MidEdge::improved_weights`]), checked three ways:
//!
//! * the mask's Fourier symbol is the one the derivation asks for: modulus 1 at frequency
//!   0, `1/sqrt 2` at frequencies 1 and `n - 1` (two steps: the subdominant pair `1/2`, the
//!   value of the regular quad case), 0 elsewhere, with the half-edge phase `pi l / n`;
//! * on the engine, the harmonics of every extraordinary face's corners contract per step
//!   by exactly those moduli (the face block of the local subdivision matrix), where the
//!   basic scheme's contract by `|cos(pi l / n)|` (J. Peters and U. Reif, *The simplest
//!   subdivision scheme for smoothing polyhedra*, ACM TOG 16(4), 1997: the two-step face
//!   eigenvalues `(1 + cos(2 pi l / n)) / 2`), and the centroid is kept;
//! * on quad meshes without extraordinary faces the two weightings agree bit for bit.
//!
//! The laws every scheme keeps (stencils, threads, limit invariance) run for the improved
//! weights in `every_scheme.rs` (module `mid_edge_improved`).

use krpa_scheme::{MidEdge, MidEdgeWeights, Options, SchemeKind};
use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};

type P = [f64; 3];

/// The Fourier symbol `sum_k w_k exp(2 pi i k l / n)` of a mask, as (re, im).
fn symbol(w: &[f64], l: usize) -> (f64, f64) {
    let n = w.len() as f64;
    w.iter().enumerate().fold((0.0, 0.0), |(re, im), (k, &x)| {
        let a = std::f64::consts::TAU * (k * l) as f64 / n;
        (re + x * a.cos(), im + x * a.sin())
    })
}

#[test]
fn improved_mask_has_the_derived_symbol() {
    let mut w = Vec::new();
    for n in 3..=16usize {
        MidEdge::improved_weights(n, &mut w);
        assert_eq!(w.len(), n);
        for l in 0..n {
            let (re, im) = symbol(&w, l);
            let modulus = re.hypot(im);
            let want = match l {
                0 => 1.0,
                l if l == 1 || l == n - 1 => std::f64::consts::FRAC_1_SQRT_2,
                _ => 0.0,
            };
            assert!(
                (modulus - want).abs() < 1e-14,
                "n {n} l {l}: |mu| {modulus} vs {want}"
            );
            if l == 1 {
                let phase = im.atan2(re);
                let want = std::f64::consts::PI / n as f64;
                assert!(
                    (phase - want).abs() < 1e-14,
                    "n {n}: phase {phase} vs {want}"
                );
            }
        }
    }
}

/// A planar-ish polar net: a central `n`-gon, then `rings` rings of `n` quads each, with a
/// deterministic bump so that the net is not flat.
fn polar(n: usize, rings: usize) -> (Vec<P>, Vec<u32>, Vec<u32>) {
    let mut points = Vec::new();
    for r in 0..=rings {
        for j in 0..n {
            let a = std::f64::consts::TAU * j as f64 / n as f64 + 0.1 * r as f64;
            let rad = 1.0 + r as f64 + 0.05 * (j as f64 * 1.7).sin();
            points.push([
                rad * a.cos(),
                rad * a.sin(),
                0.3 * (j as f64 + r as f64).cos(),
            ]);
        }
    }
    let id = |r: usize, j: usize| (r * n + j % n) as u32;
    let (mut sizes, mut verts) = (vec![n as u32], (0..n as u32).collect::<Vec<_>>());
    for r in 1..=rings {
        for j in 0..n {
            sizes.push(4);
            verts.extend([id(r - 1, j + 1), id(r - 1, j), id(r, j), id(r, j + 1)]);
        }
    }
    (points, sizes, verts)
}

/// The amplitude of harmonic `l` of a polygon's corners: `|sum_j exp(2 pi i j l / n) q_j|`.
fn harmonic(q: &[P], l: usize) -> f64 {
    let n = q.len() as f64;
    (0..3)
        .map(|k| {
            let (re, im) = q.iter().enumerate().fold((0.0, 0.0), |(re, im), (j, p)| {
                let a = std::f64::consts::TAU * (j * l) as f64 / n;
                (re + p[k] * a.cos(), im + p[k] * a.sin())
            });
            re * re + im * im
        })
        .sum::<f64>()
        .sqrt()
}

fn refine(weights: MidEdgeWeights, n: usize, levels: usize) -> (Refiner, Vec<Vec<P>>) {
    let (points, sizes, verts) = polar(n, 4);
    let d = TopologyDescriptor::new(points.len(), &sizes, &verts);
    let options = Options::default().with_mid_edge_weights(weights);
    let mut r = Refiner::new(SchemeKind::MidEdge, options, &d).unwrap();
    r.refine_uniform(levels).unwrap();
    let all = PrimvarRefiner::new(&r).interpolate_all(&points).unwrap();
    (r, all)
}

/// Checks the per-step contraction of every interior non-quad face's harmonics from
/// `first` on; returns how many faces were checked.
fn contraction(weights: MidEdgeWeights, n: usize, first: usize) -> usize {
    let levels = 5;
    let (r, all) = refine(weights, n, levels);
    let mut checked = 0;
    for l in first..levels {
        let (lv, next) = (r.level(l), r.level(l + 1));
        for f in 0..lv.num_faces() {
            let fv = lv.face_vertices(f);
            let m = fv.len();
            let interior = lv
                .face_edges(f)
                .iter()
                .all(|&e| lv.edge_faces(e as usize).len() == 2);
            if m == 4 || !interior {
                continue;
            }
            // A face's child face has its index (the dual split lists faces from faces first).
            let q0: Vec<P> = fv.iter().map(|&v| all[l][v as usize]).collect();
            let q1: Vec<P> = next
                .face_vertices(f)
                .iter()
                .map(|&v| all[l + 1][v as usize])
                .collect();
            assert_eq!(q1.len(), m);
            let c0 = harmonic(&q0, 0) / m as f64;
            let c1 = harmonic(&q1, 0) / m as f64;
            // The centroid itself (harmonic 0 as a vector) is kept.
            let mean = |q: &[P], k: usize| q.iter().map(|p| p[k]).sum::<f64>() / m as f64;
            for k in 0..3 {
                assert!(
                    (mean(&q0, k) - mean(&q1, k)).abs() < 1e-12,
                    "centroid moved"
                );
            }
            assert!((c0 - c1).abs() < 1e-12);
            let a1 = harmonic(&q0, 1);
            for h in 1..m {
                let want = match weights {
                    MidEdgeWeights::Improved if h == 1 || h == m - 1 => {
                        std::f64::consts::FRAC_1_SQRT_2
                    }
                    MidEdgeWeights::Improved => 0.0,
                    MidEdgeWeights::Basic => {
                        (std::f64::consts::PI * h as f64 / m as f64).cos().abs()
                    }
                };
                let (x0, x1) = (harmonic(&q0, h), harmonic(&q1, h));
                assert!(
                    (x1 - want * x0).abs() < 1e-10 * a1,
                    "{weights:?} n {n} level {l} face {f} (size {m}) harmonic {h}: {x1} vs {want} x {x0}"
                );
            }
            checked += 1;
        }
    }
    checked
}

#[test]
fn extraordinary_faces_contract_by_the_regular_eigenvalue() {
    for n in [3, 5, 6, 7, 8, 12] {
        // From level 2 on every improved face is surrounded by quads.
        assert!(contraction(MidEdgeWeights::Improved, n, 2) >= 3, "n {n}");
        // The basic scheme's face blocks are circulant at every level.
        assert!(contraction(MidEdgeWeights::Basic, n, 0) >= 5, "n {n}");
    }
}

#[test]
fn quad_meshes_without_extraordinary_faces_are_unchanged() {
    let s = krpa_testkit::shapes::quad_torus(5, 4);
    let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices);
    let run = |w| {
        let mut r = Refiner::new(
            SchemeKind::MidEdge,
            Options::default().with_mid_edge_weights(w),
            &d,
        )
        .unwrap();
        r.refine_uniform(3).unwrap();
        PrimvarRefiner::new(&r)
            .interpolate_all(&s.positions)
            .unwrap()
    };
    assert_eq!(run(MidEdgeWeights::Basic), run(MidEdgeWeights::Improved));
    // Not vacuous: the polar net's pentagon takes the improved mask from the first step.
    let (improved, basic) = (
        refine(MidEdgeWeights::Improved, 5, 3).1,
        refine(MidEdgeWeights::Basic, 5, 3).1,
    );
    assert_eq!(improved[0], basic[0]);
    assert_ne!(improved[1], basic[1]);
}
