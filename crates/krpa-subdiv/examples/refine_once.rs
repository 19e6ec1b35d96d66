//! One run of the `subdiv` benchmark's `catmark` / `loop` job, for instruction counts under
//! callgrind: topology from the base soup to level `n` plus the positions of every level, by
//! krpa (`Refiner::new`, `refine_uniform`, `PrimvarRefiner::interpolate_all`) or by
//! OpenSubdiv's default mode (`osd`: `TopologyRefinerFactory::Create`, `RefineUniform`
//! without `fullTopologyInLastLevel`, `PrimvarRefiner::Interpolate`, through ffi-ref).
//!
//! Run: `cargo build --release -p krpa-subdiv --example refine_once`, then
//! `valgrind --tool=callgrind target/release/examples/refine_once krpa|osd
//! ArmorGuy|T-Rex|Car|LoopTorus20k LEVEL`; the `Ir` totals of the two sides, less the
//! loading of the mesh (`load` as the side), give the ratio.

use ffi_ref::osd_bench::Prepared;
use ffi_ref::{Boundary, MeshSoup, OsdOptions};
use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
use std::hint::black_box;

fn krpa(soup: &MeshSoup, scheme: SchemeKind, level: usize) -> usize {
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
    let ks: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &ks)
        .with_holes(&soup.holes);
    let mut r = Refiner::new(scheme, Options::default(), &d).expect("valid mesh");
    r.refine_uniform(level).expect("within budget");
    let p = PrimvarRefiner::new(&r)
        .interpolate_all(&soup.positions)
        .expect("lengths match");
    p.last().map_or(0, Vec::len)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (side, name, level) = match args.as_slice() {
        [_, a, b, c] => (a.as_str(), b.as_str(), c.parse::<u32>().unwrap_or(2)),
        _ => {
            eprintln!("usage: refine_once krpa|osd|load ArmorGuy|T-Rex|Car|LoopTorus20k LEVEL");
            std::process::exit(2);
        }
    };
    let (soup, scheme) = if name == "LoopTorus20k" {
        (krpa_testkit::shapes::tri_torus(100, 100), SchemeKind::Loop)
    } else {
        let path = krpa_testkit::data::data_path(&format!("meshes/{name}.obj"));
        let shape = krpa_testkit::data::load_obj(&path).expect("production mesh");
        (shape.soup, SchemeKind::CatmullClark)
    };
    let opts = if scheme == SchemeKind::Loop {
        OsdOptions::loop_scheme(Boundary::EdgeOnly)
    } else {
        OsdOptions::catmull_clark(Boundary::EdgeOnly)
    };
    // Marshalling for OpenSubdiv happens outside its timed part in the bench: do it for
    // every side so that the `load` baseline covers it.
    let prepared = Prepared::new(&soup).expect("valid soup");
    let n = match side {
        "krpa" => krpa(&soup, scheme, level as usize),
        "osd" => prepared.refine(&opts, level, false).expect("osd").0,
        "load" => 0,
        _ => {
            eprintln!("the side is krpa, osd or load");
            std::process::exit(2);
        }
    };
    println!("{side}: {} vertices", black_box(n));
}
