//! One run of the `limit_eval` benchmark's job, for instruction counts under callgrind:
//! surface setup plus the evaluation of every base quad (Loop: triangle) of one mesh on a
//! 9 x 9 grid, by krpa or by OpenSubdiv's `Bfr::Surface` (through ffi-ref).
//!
//! Run: `cargo build --release -p krpa-subdiv --example limit_eval_once`, then
//! `valgrind --tool=callgrind target/release/examples/limit_eval_once krpa|bfr
//! ArmorGuy|T-Rex|LoopTorus20k`; the `Ir` totals of the two sides give the ratio.

use ffi_ref::{Boundary, Location, MeshSoup, OsdOptions};
use krpa_scheme::{BoundaryInterpolation, Options, SchemeKind};
use krpa_subdiv::{LimitSurface, TopologyDescriptor};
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

fn faces(s: &LimitSurface) -> Vec<usize> {
    (0..s.num_faces())
        .filter(|&f| s.has_limit(f) && s.num_subfaces(f) == 1)
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (side, name) = match args.as_slice() {
        [_, a, b] => (a.as_str(), b.as_str()),
        _ => {
            eprintln!("usage: limit_eval_once krpa|bfr ArmorGuy|T-Rex|LoopTorus20k");
            std::process::exit(2);
        }
    };
    let (soup, scheme) = if name == "LoopTorus20k" {
        (krpa_testkit::shapes::tri_torus(100, 100), SchemeKind::Loop)
    } else {
        let meshes = krpa_testkit::data::production_meshes().expect("meshes");
        let sh = meshes
            .into_iter()
            .find(|m| m.name == name)
            .expect("no such mesh");
        (sh.soup, SchemeKind::CatmullClark)
    };
    match side {
        "krpa" => {
            let s = surface(&soup, scheme);
            let g = s.evaluate_grids(&faces(&s), 9).expect("grids");
            println!("krpa: {} faces", black_box(g).len());
        }
        "bfr" => {
            // The locations are computed outside Bfr's part, as in the bench.
            let s = surface(&soup, scheme);
            let grid: Vec<(f64, f64)> = if scheme == SchemeKind::Loop {
                (0..9)
                    .flat_map(|j| (0..9 - j).map(move |i| (i as f64 / 8.0, j as f64 / 8.0)))
                    .collect()
            } else {
                (0..81)
                    .map(|n| ((n % 9) as f64 / 8.0, (n / 9) as f64 / 8.0))
                    .collect()
            };
            let at: Vec<Location> = faces(&s)
                .iter()
                .flat_map(|&f| {
                    grid.iter().map(move |&(u, v)| Location {
                        face: f as u32,
                        u,
                        v,
                    })
                })
                .collect();
            drop(s);
            let o = if scheme == SchemeKind::Loop {
                OsdOptions::loop_scheme(Boundary::EdgeOnly)
            } else {
                OsdOptions::catmull_clark(Boundary::EdgeOnly)
            };
            let r = ffi_ref::osd::bfr_eval(&soup, &o, &at).expect("bfr");
            println!("bfr: {} points", black_box(r).points.positions.len());
        }
        _ => {
            eprintln!("the side is krpa or bfr");
            std::process::exit(2);
        }
    }
}
