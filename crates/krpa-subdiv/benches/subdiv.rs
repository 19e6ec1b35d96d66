//! krpa-subdiv against OpenSubdiv 3.5, side by side in one criterion group per case so that
//! the ratio comes from one run:
//!
//! * `catmark/<mesh>/L<n>`: Catmull-Clark, edge-only boundaries, the meshes' own creases;
//!   topology from the base soup to level `n` plus the positions of every level
//!   (krpa: `Refiner::new`, `refine_uniform`, `PrimvarRefiner::interpolate_all`; OpenSubdiv:
//!   `TopologyRefinerFactory::Create`, `RefineUniform`, `PrimvarRefiner::Interpolate` per level,
//!   through the lean entry point `ffi_ref::osd_bench`). Throughput: faces of level `n`.
//!   krpa keeps its newest level reduced to faces and vertex rules until asked for more,
//!   the same work as `opensubdiv_lean` (OpenSubdiv without `fullTopologyInLastLevel`, its
//!   default); `opensubdiv` builds the full last level.
//! * `loop/torus20k/L<n>`: the same for Loop on a 20 000-triangle torus.
//! * `stencil_build/<mesh>/L<n>`: refinement plus the stencil table of level `n`.
//! * `stencil_apply/<mesh>/L<n>`: applying that table to the base positions (f64 output):
//!   `krpa` (`StencilTable::apply`, CSR), `krpa_compact` (`CompactStencilTable`, f64
//!   weights), `krpa_f32` (f32 weights) into a buffer and `krpa_f32_vec` into a new vector,
//!   against `Far::StencilTableReal<double>::UpdateValues`. Throughput: stencils.
//!
//! * `hostile/<case>/<n>` (issue 12): inputs that used to take quadratic time, at four sizes
//!   each so that the slope shows (throughput: elements of the input, so a flat figure
//!   across sizes is linear): `bowtie_new` (`Refiner::new` on `n` triangles sharing one
//!   vertex), `revisit_new` (`Refiner::new` on one face visiting vertex 0 `n` times),
//!   `big_face_doo_sabin` and `big_face_catmark` (one step of an `n`-gon).
//!
//! With the `rayon` feature every krpa function runs inside a local pool of one thread
//! (`krpa`) and of two threads (`krpa_2t`).
//!
//! Run: `cargo bench -p krpa-subdiv --bench subdiv [--features rayon] -- --warm-up-time 1
//! --measurement-time 3 [filter]` (`KRPA_BENCH_ONLY=stencil` and the like skip the set-up
//! of the other families).
//!
//! With `KRPA_BENCH_CPU=1` the measurement is the CPU time of the process (user and system,
//! summed over its threads, `CLOCK_PROCESS_CPUTIME_ID`) instead of wall time, and only
//! the single-threaded functions run: on a machine shared with other work this keeps the
//! krpa / OpenSubdiv ratio from depending on how much CPU the process was given.

use criterion::measurement::Measurement;
use criterion::{BenchmarkGroup, Criterion, Throughput};
use ffi_ref::osd_bench::Prepared;
use ffi_ref::{Boundary, MeshSoup, OsdOptions};
use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{PrimvarRefiner, Refiner, StencilPrecision, StencilTable, TopologyDescriptor};
use krpa_testkit::bench::CpuTime;
use std::hint::black_box;

struct Case {
    soup: MeshSoup,
    creases: Vec<[u32; 2]>,
    crease_s: Vec<f32>,
    corners: Vec<u32>,
    corner_s: Vec<f32>,
}

impl Case {
    fn new(soup: MeshSoup) -> Self {
        Case {
            creases: soup.creases.iter().map(|c| [c.0, c.1]).collect(),
            crease_s: soup.creases.iter().map(|c| c.2).collect(),
            corners: soup.corners.iter().map(|c| c.0).collect(),
            corner_s: soup.corners.iter().map(|c| c.1).collect(),
            soup,
        }
    }
    fn descriptor(&self) -> TopologyDescriptor<'_> {
        TopologyDescriptor::new(
            self.soup.num_vertices(),
            &self.soup.face_sizes,
            &self.soup.face_indices,
        )
        .with_creases(&self.creases, &self.crease_s)
        .with_corners(&self.corners, &self.corner_s)
        .with_holes(&self.soup.holes)
    }
    fn refiner(&self, scheme: SchemeKind, level: usize) -> Refiner {
        let mut r = Refiner::new(scheme, Options::default(), &self.descriptor())
            .expect("valid benchmark mesh");
        r.refine_uniform(level).expect("refinement within budget");
        r
    }
    /// The krpa work of one `catmark`/`loop` iteration.
    fn refine_and_interpolate(&self, scheme: SchemeKind, level: usize) -> Vec<Vec<[f64; 3]>> {
        let r = self.refiner(scheme, level);
        PrimvarRefiner::new(&r)
            .interpolate_all(&self.soup.positions)
            .expect("buffer lengths match")
    }
}

fn mesh(name: &str) -> Case {
    let path = krpa_testkit::data::data_path(&format!("meshes/{name}.obj"));
    let shape = krpa_testkit::data::load_obj(&path).expect("production mesh");
    Case::new(shape.soup)
}

fn cpu_mode() -> bool {
    std::env::var_os("KRPA_BENCH_CPU").is_some()
}

/// Runs `f` single-threaded (`krpa`) and, with the rayon feature, on two threads (`krpa_2t`).
fn krpa_functions<M: Measurement>(g: &mut BenchmarkGroup<'_, M>, f: impl FnMut() + Send) {
    krpa_functions_named(g, "krpa", f);
}

/// [`krpa_functions`] under the names `name` and `name_2t`.
fn krpa_functions_named<M: Measurement>(
    g: &mut BenchmarkGroup<'_, M>,
    name: &str,
    mut f: impl FnMut() + Send,
) {
    #[cfg(feature = "rayon")]
    {
        for threads in [1, 2] {
            if threads > 1 && cpu_mode() {
                continue;
            }
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("thread pool");
            let id = if threads > 1 {
                format!("{name}_2t")
            } else {
                name.to_string()
            };
            g.bench_function(id, |b| b.iter(|| pool.install(&mut f)));
        }
    }
    #[cfg(not(feature = "rayon"))]
    g.bench_function(name, |b| b.iter(&mut f));
}

fn refine_group<M: Measurement>(
    c: &mut Criterion<M>,
    label: &str,
    case: &Case,
    scheme: SchemeKind,
    level: usize,
) {
    let osd_opts = match scheme {
        SchemeKind::Loop => OsdOptions::loop_scheme(Boundary::EdgeOnly),
        _ => OsdOptions::catmull_clark(Boundary::EdgeOnly),
    };
    let prepared = Prepared::new(&case.soup).expect("valid soup");
    // Same work: the same number of vertices and (to rounding) the same positions.
    let ours = case.refine_and_interpolate(scheme, level);
    let last = ours.last().expect("levels");
    let sum: f64 = last.iter().map(|p| p[0] + p[1] + p[2]).sum();
    let (n, osd_sum) = prepared.refine(&osd_opts, level as u32, true).expect("osd");
    assert_eq!(n, last.len(), "{label}: vertex counts differ");
    let scale = last
        .iter()
        .map(|p| p[0].abs() + p[1].abs() + p[2].abs())
        .sum::<f64>();
    assert!(
        (sum - osd_sum).abs() <= 1e-9 * scale.max(1.0),
        "{label}: positions differ"
    );
    let faces = case.refiner(scheme, level).level(level).num_faces() as u64;
    drop(ours);

    let mut g = c.benchmark_group(label);
    g.throughput(Throughput::Elements(faces));
    if faces > 200_000 {
        g.sample_size(10);
    }
    krpa_functions(&mut g, || {
        black_box(case.refine_and_interpolate(scheme, level));
    });
    g.bench_function("opensubdiv", |b| {
        b.iter(|| black_box(prepared.refine(&osd_opts, level as u32, true).expect("osd")))
    });
    g.bench_function("opensubdiv_lean", |b| {
        b.iter(|| {
            black_box(
                prepared
                    .refine(&osd_opts, level as u32, false)
                    .expect("osd"),
            )
        })
    });
    g.finish();
}

fn catmark<M: Measurement>(c: &mut Criterion<M>) {
    for name in ["ArmorGuy", "T-Rex", "Car", "Bigguy"] {
        let case = mesh(name);
        for level in 1..=4 {
            refine_group(
                c,
                &format!("catmark/{name}/L{level}"),
                &case,
                SchemeKind::CatmullClark,
                level,
            );
        }
    }
}

fn loop_torus<M: Measurement>(c: &mut Criterion<M>) {
    // 100 x 100 quads split into 20 000 triangles, every vertex of valence 6.
    let case = Case::new(krpa_testkit::shapes::tri_torus(100, 100));
    for level in 1..=3 {
        refine_group(
            c,
            &format!("loop/torus20k/L{level}"),
            &case,
            SchemeKind::Loop,
            level,
        );
    }
}

fn stencils<M: Measurement>(c: &mut Criterion<M>) {
    let osd_opts = OsdOptions::catmull_clark(Boundary::EdgeOnly);
    for (name, level) in [("T-Rex", 2usize), ("ArmorGuy", 2)] {
        let case = mesh(name);
        let prepared = Prepared::new(&case.soup).expect("valid soup");
        let r = case.refiner(SchemeKind::CatmullClark, level);
        let ours = StencilTable::refined(&r, level).expect("stencils");
        let theirs = prepared
            .stencils(&osd_opts, level as u32)
            .expect("osd stencils");
        assert_eq!(ours.len(), theirs.len());
        let n = ours.len() as u64;

        let mut g = c.benchmark_group(format!("stencil_build/{name}/L{level}"));
        g.throughput(Throughput::Elements(n));
        g.sample_size(10);
        krpa_functions(&mut g, || {
            let r = case.refiner(SchemeKind::CatmullClark, level);
            black_box(StencilTable::refined(&r, level).expect("stencils"));
        });
        g.bench_function("opensubdiv", |b| {
            b.iter(|| black_box(prepared.stencils(&osd_opts, level as u32).expect("osd")))
        });
        g.finish();

        let base = &case.soup.positions;
        let mut out = vec![[0.0f64; 3]; ours.len()];
        let mut out2 = vec![[0.0f64; 3]; ours.len()];
        ours.apply(base, &mut out).expect("apply");
        theirs.apply(base, &mut out2).expect("apply");
        for (a, b) in out.iter().zip(&out2) {
            for k in 0..3 {
                assert!((a[k] - b[k]).abs() <= 1e-9 * (1.0 + b[k].abs()));
            }
        }
        let compact = ours.to_compact(StencilPrecision::F64).expect("compact");
        let compact32 = ours.to_compact(StencilPrecision::F32).expect("compact f32");
        let mut out3 = vec![[0.0f64; 3]; ours.len()];
        compact.apply(base, &mut out3).expect("apply");
        assert!(out3 == out, "{name}: compact f64 differs from the table");
        let mut g = c.benchmark_group(format!("stencil_apply/{name}/L{level}"));
        g.throughput(Throughput::Elements(n));
        krpa_functions(&mut g, || {
            ours.apply(base, &mut out).expect("apply");
            black_box(&out);
        });
        krpa_functions_named(&mut g, "krpa_compact", || {
            compact.apply(base, &mut out3).expect("apply");
            black_box(&out3);
        });
        krpa_functions_named(&mut g, "krpa_f32", || {
            compact32.apply(base, &mut out3).expect("apply");
            black_box(&out3);
        });
        krpa_functions_named(&mut g, "krpa_f32_vec", || {
            black_box(compact32.apply_to_vec(base).expect("apply"));
        });
        g.bench_function("opensubdiv", |b| {
            b.iter(|| {
                theirs.apply(base, &mut out2).expect("apply");
                black_box(&out2);
            })
        });
        g.finish();
    }
}

fn hostile<M: Measurement>(c: &mut Criterion<M>) {
    let sizes = [8_000u32, 16_000, 32_000, 64_000];
    let mut g = c.benchmark_group("hostile/bowtie_new");
    for n in sizes {
        let fv: Vec<u32> = (0..n).flat_map(|i| [0, 2 * i + 1, 2 * i + 2]).collect();
        let sizes = vec![3u32; n as usize];
        let d = TopologyDescriptor::new(2 * n as usize + 1, &sizes, &fv);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_function(format!("{n}"), |b| {
            b.iter(|| black_box(Refiner::new(SchemeKind::Loop, Options::default(), &d)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("hostile/revisit_new");
    for n in sizes.map(|n| n / 2) {
        let fv: Vec<u32> = (1..=n).flat_map(|i| [0, i]).collect();
        let size = [fv.len() as u32];
        let d = TopologyDescriptor::new(n as usize + 1, &size, &fv);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_function(format!("{n}"), |b| {
            b.iter(|| {
                black_box(Refiner::new(
                    SchemeKind::CatmullClark,
                    Options::default(),
                    &d,
                ))
            })
        });
    }
    g.finish();
    for name in ["big_face_doo_sabin", "big_face_catmark"] {
        let mut g = c.benchmark_group(format!("hostile/{name}"));
        for n in sizes.map(|n| n.min(krpa_subdiv::MAX_FACE_SIZE as u32)) {
            let fv: Vec<u32> = (0..n).collect();
            let size = [n];
            let d = TopologyDescriptor::new(n as usize, &size, &fv);
            let p: Vec<[f64; 3]> = (0..n)
                .map(|i| {
                    let t = i as f64 * std::f64::consts::TAU / n as f64;
                    [t.cos(), t.sin(), 0.0]
                })
                .collect();
            g.throughput(Throughput::Elements(n as u64));
            g.bench_function(format!("{n}"), |b| {
                b.iter(|| {
                    if name == "big_face_doo_sabin" {
                        black_box(krpa_subdiv::doo_sabin(&d, &p, 1).expect("doo-sabin"));
                    } else {
                        let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d)
                            .expect("refiner");
                        r.refine_uniform(1).expect("refine");
                        black_box(PrimvarRefiner::new(&r).interpolate_all(&p).expect("p"));
                    }
                })
            });
        }
        g.finish();
    }
}

/// A family of groups: its name and the function that sets it up and runs it.
type Family<M> = (&'static str, fn(&mut Criterion<M>));

fn run<M: Measurement>(mut c: Criterion<M>) {
    // `KRPA_BENCH_ONLY=stencil` (a substring of the family names `hostile`, `catmark`,
    // `loop`, `stencil`) skips the other families' set-up too, not only their timing.
    let only = std::env::var("KRPA_BENCH_ONLY").unwrap_or_default();
    let families: [Family<M>; 4] = [
        ("hostile", hostile),
        ("catmark", catmark),
        ("loop", loop_torus),
        ("stencil", stencils),
    ];
    for (name, family) in families {
        if name.contains(only.as_str()) {
            family(&mut c);
        }
    }
    c.final_summary();
}

fn main() {
    if cpu_mode() {
        run(Criterion::default()
            .with_measurement(CpuTime)
            .configure_from_args());
    } else {
        run(Criterion::default().configure_from_args());
    }
}
