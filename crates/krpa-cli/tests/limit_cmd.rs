//! `krpa subdivide --limit` for the schemes whose vertex limits come from one step down
//! (krpa-subdiv's `src/limit_step.rs`): sqrt(3) on open meshes at odd levels, Doo-Sabin and
//! mid-edge at vertices. Each run exits 0 and writes the library's limit positions
//! (`PrimvarRefiner::limit_where_defined`; a vertex without a rule, a dual scheme's boundary
//! vertex, keeps its refined position, with one warning).

use std::path::Path;
use std::process::{Command, Output};

use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
use krpa_testkit::compare::compare_points;

fn krpa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
        .args(args)
        .output()
        .expect("run krpa")
}

fn read(path: &Path) -> (Vec<[f64; 3]>, Vec<u32>, Vec<u32>) {
    let bytes = std::fs::read(path).expect("read");
    let d = krpa_mesh::obj::parse_obj_bytes(&bytes, &path.display().to_string()).expect("parse");
    (d.positions, d.face_sizes, d.face_vertices)
}

/// The library's limit of the last level (refined positions where there is no rule) and
/// how many vertices have none.
fn library(kind: SchemeKind, input: &Path, levels: usize) -> (Vec<[f64; 3]>, usize) {
    let (p, sizes, fv) = read(input);
    let d = TopologyDescriptor::new(p.len(), &sizes, &fv);
    let mut r = Refiner::new(kind, Options::default(), &d).expect("refiner");
    r.refine_uniform(levels).expect("refines");
    let pr = PrimvarRefiner::new(&r);
    let all = pr.interpolate_all(&p).expect("interpolates");
    let mut lim = all[levels].clone();
    let ok = pr
        .limit_where_defined(levels, &all[levels], &mut lim, None)
        .expect("limits");
    (lim, ok.iter().filter(|&&d| !d).count())
}

fn run(scheme: &str, levels: &str, input: &Path, out: &Path) -> String {
    let o = krpa(&[
        "subdivide",
        "--scheme",
        scheme,
        "--levels",
        levels,
        "--limit",
        input.to_str().expect("path"),
        "-o",
        out.to_str().expect("path"),
    ]);
    let e = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(0), "{scheme} {levels}: {e}");
    e
}

#[test]
fn limit_works_for_sqrt3_at_odd_levels_and_the_dual_schemes() {
    let dir = tempfile::tempdir().expect("tempdir");
    // An open triangle grid (3 x 2 squares, each cut in two), bumped.
    let tris = dir.path().join("tris.obj");
    let mut text = String::new();
    for j in 0..3 {
        for i in 0..4 {
            text.push_str(&format!(
                "v {i} {j} {}\n",
                ((i * 3 + j * 5) % 4) as f64 * 0.2
            ));
        }
    }
    for j in 0..2 {
        for i in 0..3 {
            let a = j * 4 + i + 1;
            text.push_str(&format!(
                "f {} {} {}\nf {} {} {}\n",
                a,
                a + 1,
                a + 5,
                a,
                a + 5,
                a + 4
            ));
        }
    }
    std::fs::write(&tris, text).expect("write");
    // A closed cube and an open box (the cube without its top), quads.
    let cube = dir.path().join("cube.obj");
    let v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1.2\n";
    let sides = "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    std::fs::write(&cube, format!("{v}{sides}f 5 6 7 8\n")).expect("write");
    let open = dir.path().join("box.obj");
    std::fs::write(&open, format!("{v}{sides}")).expect("write");
    let out = dir.path().join("out.obj");
    let cases = [
        ("sqrt3", SchemeKind::Sqrt3, &tris, 1, false),
        ("sqrt3", SchemeKind::Sqrt3, &tris, 3, false),
        ("doo-sabin", SchemeKind::DooSabin, &cube, 2, false),
        ("doo-sabin", SchemeKind::DooSabin, &open, 2, true),
        ("mid-edge", SchemeKind::MidEdge, &cube, 2, false),
        ("mid-edge", SchemeKind::MidEdge, &open, 1, true),
    ];
    for (name, kind, input, levels, boundary) in cases {
        let e = run(name, &levels.to_string(), input, &out);
        let (want, missing) = library(kind, input, levels);
        assert_eq!(missing > 0, boundary, "{name} {levels}");
        assert_eq!(
            e.contains("have no limit rule"),
            boundary,
            "{name} {levels}: {e}"
        );
        compare_points(&read(&out).0, &want, 1e-12, None)
            .unwrap_or_else(|m| panic!("{name} {levels}: {m}"));
        // The limit moved the points (this is not the refined mesh).
        let plain = dir.path().join("plain.obj");
        let o = krpa(&[
            "subdivide",
            "--scheme",
            name,
            "--levels",
            &levels.to_string(),
            input.to_str().expect("path"),
            "-o",
            plain.to_str().expect("path"),
        ]);
        assert_eq!(o.status.code(), Some(0));
        assert!(
            compare_points(&read(&plain).0, &want, 1e-9, None).is_err(),
            "{name}"
        );
    }
}
