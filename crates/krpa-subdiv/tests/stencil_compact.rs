//! The compact stencil layout (`CompactStencilTable`, issue 16): `F64` equals the CSR
//! table bit for bit, `F32` equals it bit for bit where every weight is an `f32` and stays
//! within `StencilTable::f32_error_bound` elsewhere, the vector and buffer forms agree, and
//! one and two threads agree.

mod common;

use ffi_ref::{Boundary, OsdOptions, Scheme};
use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{
    CompactStencilTable, StencilPrecision, StencilTable, SubdivError, TopologyDescriptor, refine,
};
use krpa_testkit::data;
use proptest::prelude::*;

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
}

/// Every way of applying `st` to `base` (CSR buffer and vector, compact `F64` buffer and
/// vector, on one and two threads) gives the same values bit for bit; returns them.
fn all_forms_agree(st: &StencilTable, base: &[[f64; 3]]) -> Result<Vec<[f64; 3]>, String> {
    let mut want = vec![[0.0; 3]; st.len()];
    st.apply(base, &mut want).map_err(|e| e.to_string())?;
    let c = st
        .to_compact(StencilPrecision::F64)
        .map_err(|e| e.to_string())?;
    if !c.is_exact() || c.to_table() != *st {
        return Err("F64 compact table is not the table".into());
    }
    for threads in [1, 2] {
        let p = pool(threads);
        let forms: [(&str, Vec<[f64; 3]>); 3] = p.install(|| {
            let mut buf = vec![[7.0; 3]; st.len()];
            c.apply(base, &mut buf).expect("apply");
            [
                ("csr vec", st.apply_to_vec(base).expect("vec")),
                ("compact buffer", buf),
                ("compact vec", c.apply_to_vec(base).expect("vec")),
            ]
        });
        for (name, got) in forms {
            if got != want {
                let i = (0..want.len()).find(|&i| got.get(i) != Some(&want[i]));
                return Err(format!("{name}, {threads} threads: row {i:?} differs"));
            }
        }
    }
    Ok(want)
}

#[test]
fn compact_f64_equals_the_table_on_the_regression_shapes() {
    let shapes = data::osd_shapes().expect("osd-shapes");
    let mut failures = Vec::new();
    let mut checked = 0;
    for s in shapes.iter().filter(|s| s.soup.num_faces() < 2000) {
        let o = OsdOptions::new(
            s.scheme.unwrap_or(Scheme::CatmullClark),
            s.boundary.unwrap_or(Boundary::EdgeOnly),
        );
        let Ok(r) = common::refiner(&s.soup, &o, 2) else {
            continue;
        };
        let st = StencilTable::refined(&r, 2).expect("stencils");
        let [lim, _, _] = StencilTable::limit(&r, 2, false).expect("limit stencils");
        for (what, t) in [("refined", st), ("limit", lim)] {
            if let Err(e) = all_forms_agree(&t, &s.soup.positions) {
                failures.push(format!("{} {what}: {e}", s.name));
            }
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked} tables");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn production(name: &str, level: usize) -> (StencilTable, Vec<[f64; 3]>) {
    let path = data::data_path(&format!("meshes/{name}.obj"));
    let soup = data::load_obj(&path).expect("mesh").soup;
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_holes(&soup.holes);
    let r = refine(SchemeKind::CatmullClark, Options::default(), &d, level).expect("refines");
    (
        StencilTable::refined(&r, level).expect("stencils"),
        soup.positions,
    )
}

/// T-Rex and ArmorGuy at level 2 (the benchmark's tables): `F64` bit for bit, `F32` within
/// its bound row by row. Their extraordinary vertices give weights such as `1/3` and `1/25`
/// that are not `f32`s, which `is_f32_exact` reports.
#[test]
fn production_meshes_level_2() {
    for name in ["T-Rex", "ArmorGuy"] {
        let (st, base) = production(name, 2);
        let want = all_forms_agree(&st, &base).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(!st.is_f32_exact(), "{name}");
        let c = st.to_compact(StencilPrecision::F32).expect("f32");
        assert!(!c.is_exact());
        // Runs: fewer than rows, and the bytes about half the CSR's.
        eprintln!(
            "{name} L2: {} rows, {} runs, {} entries, {} bytes (CSR {})",
            c.len(),
            c.num_runs(),
            st.indices().len(),
            c.num_bytes(),
            4 * (st.len() + 1) + 12 * st.indices().len()
        );
        assert!(c.num_runs() * 2 < c.len(), "{name}: {} runs", c.num_runs());
        let csr = 4 * (st.len() + 1) + 12 * st.indices().len();
        assert!(
            c.num_bytes() * 2 <= csr + csr / 10,
            "{name}: {} vs {csr}",
            c.num_bytes()
        );
        let max_abs = base.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        let got = c.apply_to_vec(&base).expect("apply");
        let mut moved = 0;
        for (i, (a, b)) in got.iter().zip(&want).enumerate() {
            let bound = st.f32_error_bound(i, max_abs);
            for k in 0..3 {
                let d = (a[k] - b[k]).abs();
                assert!(d <= bound, "{name} row {i}: {d:e} > {bound:e}");
                moved += usize::from(d > 0.0);
            }
        }
        assert!(moved > 0, "{name}: f32 weights changed nothing");
    }
}

/// Catmull-Clark on a closed all-quad torus (every vertex of valence 4): every weight of
/// every level is dyadic, so the `f32` table is exact and gives the `f64` output bit for
/// bit. Its limit stencils are not exact (the regular limit mask is `(16, 4, 1) / 36`),
/// and are reported so.
#[test]
fn regular_catmull_clark_weights_are_exact_in_f32() {
    let soup = krpa_testkit::shapes::quad_torus(24, 16);
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
    for level in 1..=3 {
        let r = refine(SchemeKind::CatmullClark, Options::default(), &d, level).expect("r");
        let st = StencilTable::refined(&r, level).expect("stencils");
        assert!(st.is_f32_exact(), "level {level}");
        let c = st.to_compact(StencilPrecision::F32).expect("f32");
        assert!(c.is_exact() && c.to_table() == st);
        let want = all_forms_agree(&st, &soup.positions).expect("forms");
        for threads in [1, 2] {
            let got = pool(threads).install(|| c.apply_to_vec(&soup.positions).expect("apply"));
            assert!(got == want, "level {level}, {threads} threads");
        }
        let [lim, _, _] = StencilTable::limit(&r, level, false).expect("limit");
        assert!(!lim.is_f32_exact(), "level {level} limit");
    }
}

/// A run never holds more than 4096 rows; long runs split and still apply in order.
#[test]
fn long_runs_split() {
    let n = 10_000usize;
    let offsets: Vec<u32> = (0..=n as u32).map(|i| 2 * i).collect();
    let indices: Vec<u32> = (0..n as u32).flat_map(|i| [i % 50, 50 + i % 50]).collect();
    let weights: Vec<f64> = (0..n).flat_map(|i| [i as f64, 1.0]).collect();
    let st = StencilTable::from_parts(offsets, indices, weights, 100).expect("table");
    let c = st.to_compact(StencilPrecision::F64).expect("compact");
    assert_eq!(c.num_runs(), 3);
    let base: Vec<f64> = (0..100).map(f64::from).collect();
    let out = c.apply_to_vec(&base).expect("apply");
    for (i, v) in out.iter().enumerate() {
        assert_eq!(
            *v,
            i as f64 * (i % 50) as f64 + (50 + i % 50) as f64,
            "row {i}"
        );
    }
}

/// The bound is reached: a weight halfway between two `f32`s (`1 + 2^-24`) rounds by
/// exactly `2^-24`, within the bound; a weight just below `1 + 2^-23` rounds to it, where a
/// conversion that truncated would miss by almost `2^-23`, twice the bound.
#[test]
fn f32_bound_is_tight() {
    let u = f64::from(f32::EPSILON);
    for (w, x) in [(1.0 + u / 2.0, 3.0f64), (1.0 + u * (1.0 - 1e-6), -3.0)] {
        let st = StencilTable::from_parts(vec![0, 1], vec![0], vec![w], 1).expect("table");
        let c = st.to_compact(StencilPrecision::F32).expect("f32");
        let got = c.apply_to_vec(&[x]).expect("apply")[0];
        let want = st.apply_to_vec(&[x]).expect("apply")[0];
        let bound = st.f32_error_bound(0, x.abs());
        let d = (got - want).abs();
        assert!(
            d <= bound && bound < 1.01 * u / 2.0 * w * x.abs(),
            "{w}: {d:e} vs {bound:e}"
        );
        let truncated = f64::from(f32::from_bits((w as f32).to_bits() - 1));
        if x < 0.0 {
            assert!(
                truncated < w && (truncated - w).abs() * x.abs() > bound,
                "{w}"
            );
        }
    }
}

#[test]
fn errors() {
    let st = StencilTable::from_parts(vec![0, 1, 3], vec![0, 1, 2], vec![1.0, 3.0, 1e-3], 3)
        .expect("table");
    let c = st.to_compact(StencilPrecision::F32).expect("compact");
    let mut out = [0.0f64; 2];
    assert!(matches!(
        c.apply(&[1.0, 2.0], &mut out),
        Err(SubdivError::BufferLength {
            expected: 3,
            found: 2,
            ..
        })
    ));
    assert!(matches!(
        c.apply(&[1.0, 2.0, 3.0], &mut out[..1]),
        Err(SubdivError::BufferLength {
            expected: 2,
            found: 1,
            ..
        })
    ));
    assert!(matches!(
        c.apply_to_vec(&[1.0, f64::INFINITY, 3.0]),
        Err(SubdivError::NonFinite {
            level: 0,
            vertex: 1
        })
    ));
    // Empty stencils over no base values: no value to make their zeros from.
    let empty = StencilTable::from_parts(vec![0, 0, 0], vec![], vec![], 0).expect("table");
    let ce = empty.to_compact(StencilPrecision::F64).expect("compact");
    assert!(matches!(
        ce.apply_to_vec::<f64>(&[]),
        Err(SubdivError::BufferLength {
            expected: 1,
            found: 0,
            ..
        })
    ));
    assert!(empty.apply_to_vec::<f64>(&[]).is_err());
    let mut out = [5.0f64; 2];
    ce.apply(&[], &mut out).expect("buffer form has its zeros");
    assert_eq!(out, [0.0, 0.0]);
    // A weight beyond f32's range, in the second stencil.
    let big =
        StencilTable::from_parts(vec![0, 1, 2], vec![0, 0], vec![1.0, -1e39], 1).expect("table");
    assert!(matches!(
        big.to_compact(StencilPrecision::F32),
        Err(SubdivError::InvalidStencilTable { stencil: 1, .. })
    ));
    assert!(big.to_compact(StencilPrecision::F64).is_ok());
}

/// A random table: `rows` rows of 0 to 40 entries (so both the fixed-length loops, up to
/// 32, and the general one run), sorted distinct indices below `num_base`, weights of
/// random sign over several binades (some below `f32`'s normal range).
fn table() -> impl Strategy<Value = (StencilTable, Vec<f64>)> {
    (prop_oneof![Just(40usize), Just(70_000usize)], 1usize..60).prop_flat_map(|(nb, rows)| {
        let row = (0usize..41).prop_flat_map(move |n| {
            (
                proptest::collection::vec(0..nb as u32, n),
                proptest::collection::vec((-1.0f64..1.0, -140i32..4), n),
            )
        });
        (
            proptest::collection::vec(row, rows),
            proptest::collection::vec(-1.0f64..1.0, 40),
            -8i32..8,
        )
            .prop_map(move |(rows, xs, e)| {
                let mut offsets = vec![0u32];
                let (mut idx, mut w) = (Vec::new(), Vec::new());
                for (mut set, ws) in rows {
                    set.sort_unstable();
                    set.dedup();
                    idx.extend(set.iter().copied());
                    w.extend(ws[..set.len()].iter().map(|&(m, p)| m * 2f64.powi(p)));
                    offsets.push(idx.len() as u32);
                }
                let st = StencilTable::from_parts(offsets, idx, w, nb).expect("valid");
                // Base values: the 40 drawn ones, repeated (and scaled) up to `nb`.
                let xs = (0..nb).map(|k| xs[k % 40] * 2f64.powi(e + (k / 40 % 3) as i32));
                (st, xs.collect())
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// `F32`: each row within `f32_error_bound` of the `f64` table (the bound holds), and
    /// bit for bit when `is_f32_exact`; `F64`: bit for bit; `to_table` round trips the
    /// widened weights; u16 (40 base values) and u32 (70 000) indices.
    #[test]
    fn f32_within_its_bound((st, xs) in table()) {
        let max_abs = xs.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let want = st.apply_to_vec(&xs).unwrap();
        let c64 = st.to_compact(StencilPrecision::F64).unwrap();
        prop_assert_eq!(&c64.apply_to_vec(&xs).unwrap(), &want);
        let c: CompactStencilTable = st.to_compact(StencilPrecision::F32).unwrap();
        let got = c.apply_to_vec(&xs).unwrap();
        let mut buf = vec![0.0; st.len()];
        c.apply(&xs, &mut buf).unwrap();
        prop_assert_eq!(&buf, &got);
        prop_assert_eq!(c.is_exact(), st.is_f32_exact());
        if c.is_exact() {
            prop_assert_eq!(&got, &want);
        }
        for (i, (a, b)) in got.iter().zip(&want).enumerate() {
            let bound = st.f32_error_bound(i, max_abs);
            prop_assert!((a - b).abs() <= bound, "row {}: {:e} > {:e}", i, (a - b).abs(), bound);
        }
        let back = c.to_table();
        prop_assert_eq!(back.offsets(), st.offsets());
        prop_assert_eq!(back.indices(), st.indices());
        for (x, y) in back.weights().iter().zip(st.weights()) {
            prop_assert_eq!(*x, f64::from(*y as f32));
        }
    }
}
