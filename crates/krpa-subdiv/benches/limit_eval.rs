//! Exact limit evaluation against OpenSubdiv's `Bfr::Surface`, in one criterion group per
//! mesh so that the ratio comes from one run: surface setup plus the evaluation of every
//! base face on a 9 x 9 grid (positions and first derivatives; krpa also computes the
//! second derivatives).
//!
//! * `limit_eval_9x9/<mesh>/krpa`: `LimitSurface::new` and `evaluate_grids(faces, 9)` for
//!   every face with a limit surface, on a rayon pool of one thread (with the `rayon`
//!   feature; without it the evaluation is sequential anyway);
//! * `limit_eval_9x9/<mesh>/bfr`: `ffi_ref::osd::bfr_eval` at the same 81 locations per face
//!   (OpenSubdiv's topology refiner, `Bfr::RefinerSurfaceFactory`, per face
//!   `InitVertexSurface`, `PreparePatchPoints` and `Surface::Evaluate` with first
//!   derivatives; ffi-ref's copies of the soup in and of the results out are inside the
//!   measurement, a small overhead krpa does not pay).
//! * `limit_eval_threads/<mesh>/krpa` and `.../krpa-2t` (with `--features rayon`): the krpa
//!   job on pools of one and of two threads, always in wall time (the process's CPU time
//!   sums over the threads and cannot show a speedup). On a shared machine this ratio is
//!   only as good as the two cores the run was given.
//!
//! Throughput: evaluated points. Meshes: ArmorGuy and T-Rex (Catmull-Clark, edge-only
//! boundaries, their own creases) and a 20 000-triangle Loop torus (krpa-testkit's
//! `tri_torus(100, 100)`, every vertex of valence 6), on Bfr's triangle grid of size 9 (the
//! 45 points `i + j <= 8` per face).
//!
//! Run: `KRPA_BENCH_CPU=1 cargo bench -p krpa-subdiv --features rayon --bench limit_eval --
//! --warm-up-time 1 --measurement-time 3 [filter]`; with `KRPA_BENCH_CPU=1` the
//! `limit_eval_9x9` groups measure the process's CPU time (`krpa_testkit::bench::CpuTime`),
//! else wall time. `examples/limit_eval_once.rs` runs one side once, for callgrind.

use criterion::measurement::Measurement;
use criterion::{Criterion, Throughput};
use ffi_ref::{Boundary, Location, MeshSoup, OsdOptions};
use krpa_scheme::{BoundaryInterpolation, Options, SchemeKind};
use krpa_subdiv::{LimitSurface, TopologyDescriptor};
use krpa_testkit::bench::{CpuTime, cpu_requested};
use std::hint::black_box;

fn surface(soup: &MeshSoup, scheme: SchemeKind) -> LimitSurface {
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
    let ks: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &ks)
        .with_holes(&soup.holes);
    let o = Options::default().with_boundary(BoundaryInterpolation::EdgeOnly);
    LimitSurface::new(scheme, o, &d, &soup.positions).expect("surface")
}

/// The quads with a limit surface: ffi-ref passes Bfr `(u, v)` in the unit square only, so
/// the n-gons (Bfr's sub-face tiles reach past it) are left out of both sides.
fn quads(s: &LimitSurface) -> Vec<usize> {
    (0..s.num_faces())
        .filter(|&f| s.has_limit(f) && s.num_subfaces(f) == 1)
        .collect()
}

fn krpa_run(soup: &MeshSoup, scheme: SchemeKind) -> f64 {
    let s = surface(soup, scheme);
    let faces = quads(&s);
    let grids = s.evaluate_grids(&faces, 9).expect("grids");
    grids.iter().map(|g| g[4].position[0]).sum()
}

/// One mesh of the benchmark: its soup, scheme and the locations Bfr is asked for.
struct Case {
    name: &'static str,
    soup: MeshSoup,
    scheme: SchemeKind,
    at: Vec<Location>,
}

fn cases() -> Vec<Case> {
    let meshes = krpa_testkit::data::production_meshes().expect("meshes");
    let torus = krpa_testkit::shapes::tri_torus(100, 100);
    ["T-Rex", "ArmorGuy"]
        .into_iter()
        .filter_map(|name| {
            let sh = meshes.iter().find(|m| m.name == name)?;
            Some((name, sh.soup.clone(), SchemeKind::CatmullClark))
        })
        .chain([("LoopTorus20k", torus, SchemeKind::Loop)])
        .map(|(name, soup, scheme)| {
            let s = surface(&soup, scheme);
            let faces = quads(&s);
            // Bfr's grids: 9 x 9 on quads, the 45 points i + j <= 8 on triangles.
            let grid: Vec<(f64, f64)> = if scheme == SchemeKind::Loop {
                (0..9)
                    .flat_map(|j| (0..9 - j).map(move |i| (i as f64 / 8.0, j as f64 / 8.0)))
                    .collect()
            } else {
                (0..81)
                    .map(|n| ((n % 9) as f64 / 8.0, (n / 9) as f64 / 8.0))
                    .collect()
            };
            let at: Vec<Location> = faces
                .iter()
                .flat_map(|&f| {
                    grid.iter().map(move |&(u, v)| Location {
                        face: f as u32,
                        u,
                        v,
                    })
                })
                .collect();
            Case {
                name,
                soup,
                scheme,
                at,
            }
        })
        .collect()
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
}

/// krpa and Bfr in one group per mesh, single-threaded, in the measurement `M`.
fn against_bfr<M: Measurement>(c: &mut Criterion<M>, cases: &[Case]) {
    let one = pool(1);
    for case in cases {
        let (soup, scheme) = (&case.soup, case.scheme);
        let o = if scheme == SchemeKind::Loop {
            OsdOptions::loop_scheme(Boundary::EdgeOnly)
        } else {
            OsdOptions::catmull_clark(Boundary::EdgeOnly)
        };
        let mut g = c.benchmark_group(format!("limit_eval_9x9/{}", case.name));
        g.throughput(Throughput::Elements(case.at.len() as u64));
        g.bench_function("krpa", |b| {
            b.iter(|| one.install(|| black_box(krpa_run(black_box(soup), scheme))))
        });
        g.bench_function("bfr", |b| {
            b.iter(|| {
                black_box(ffi_ref::osd::bfr_eval(black_box(soup), &o, &case.at).expect("bfr"))
            })
        });
        g.finish();
    }
}

/// The krpa job on one and on two threads, in wall time.
#[cfg(feature = "rayon")]
fn threads(c: &mut Criterion, cases: &[Case]) {
    for case in cases {
        let (soup, scheme) = (&case.soup, case.scheme);
        let mut g = c.benchmark_group(format!("limit_eval_threads/{}", case.name));
        g.throughput(Throughput::Elements(case.at.len() as u64));
        for (id, n) in [("krpa", 1), ("krpa-2t", 2)] {
            let p = pool(n);
            g.bench_function(id, |b| {
                b.iter(|| p.install(|| black_box(krpa_run(black_box(soup), scheme))))
            });
        }
        g.finish();
    }
}

fn main() {
    let cases = cases();
    if cpu_requested() {
        let mut c = Criterion::default()
            .with_measurement(CpuTime)
            .sample_size(10)
            .configure_from_args();
        against_bfr(&mut c, &cases);
        c.final_summary();
    } else {
        let mut c = Criterion::default().sample_size(10).configure_from_args();
        against_bfr(&mut c, &cases);
        c.final_summary();
    }
    #[cfg(feature = "rayon")]
    {
        let mut c = Criterion::default().sample_size(10).configure_from_args();
        threads(&mut c, &cases);
        c.final_summary();
    }
}
