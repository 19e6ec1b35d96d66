//! `osd_subdivide IN.obj LEVEL OUT.obj [edge-only|edge-and-corner]`: the C++ peer of
//! `krpa subdivide IN.obj -l LEVEL -o OUT.obj` for whole-program comparisons (wall time and
//! peak memory under `/usr/bin/time -v`): OpenSubdiv Far refinement with the file's crease
//! tags, `PrimvarRefiner::Interpolate`, and a plain `fprintf("%.17g")` OBJ writer, all in
//! `ffi-ref/shim/bench.cpp` at -O3. Prints the phase times in seconds on stderr.

use ffi_ref::osd_bench::Prepared;
use ffi_ref::{Boundary, OsdOptions, Scheme};
use std::process::ExitCode;
use std::time::Instant;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        eprintln!("usage: osd_subdivide IN.obj LEVEL OUT.obj [edge-only|edge-and-corner]");
        return ExitCode::from(2);
    }
    let Ok(level) = args[2].parse::<u32>() else {
        eprintln!("osd_subdivide: LEVEL must be a number");
        return ExitCode::from(2);
    };
    let t0 = Instant::now();
    let shape = match krpa_testkit::data::load_obj(std::path::Path::new(&args[1])) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("osd_subdivide: {e}");
            return ExitCode::from(3);
        }
    };
    let boundary = match args.get(4).map(String::as_str) {
        Some("edge-and-corner") => Boundary::EdgeAndCorner,
        _ => shape.boundary_or_default(),
    };
    let mut o = OsdOptions::new(shape.scheme.unwrap_or(Scheme::CatmullClark), boundary);
    if let Some(c) = shape.creasing {
        o.creasing = c;
    }
    let prepared = match Prepared::new(&shape.soup) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("osd_subdivide: {e}");
            return ExitCode::from(3);
        }
    };
    let t1 = Instant::now();
    match prepared.subdivide_to_obj(&o, level, std::path::Path::new(&args[3])) {
        Ok(bytes) => {
            let t2 = Instant::now();
            eprintln!(
                "read {:.3} s, refine+interpolate+write {:.3} s, {bytes} bytes",
                (t1 - t0).as_secs_f64(),
                (t2 - t1).as_secs_f64()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("osd_subdivide: {e}");
            ExitCode::from(3)
        }
    }
}
