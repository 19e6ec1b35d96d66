//! `krpa subdivide --scheme S` for the six schemes beyond OpenSubdiv's takes hole tags and
//! every boundary mode (issue 13): the written OBJ (faces in order, points, the `hole` tag)
//! equals krpa-subdiv's engine on the same input and options, on two threads, with no
//! warning; bad hole tags exit 3.

use std::path::Path;
use std::process::{Command, Output};

use krpa_scheme::{BoundaryInterpolation, Options, SchemeKind};
use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
use krpa_testkit::MeshSoup;
use krpa_testkit::compare::compare_points;
use krpa_testkit::shapes;

fn krpa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
        .args(args)
        .output()
        .expect("run krpa")
}

fn parse(path: &Path) -> krpa_mesh::obj::ObjData {
    let bytes = std::fs::read(path).expect("read");
    krpa_mesh::obj::parse_obj_bytes(&bytes, &path.display().to_string()).expect("parse")
}

/// The soup as OBJ text with one `t hole` line per hole face.
fn obj(s: &MeshSoup) -> String {
    let mut t = String::new();
    for p in &s.positions {
        t.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
    }
    for f in s.faces() {
        let idx: Vec<String> = f.iter().map(|v| (v + 1).to_string()).collect();
        t.push_str(&format!("f {}\n", idx.join(" ")));
    }
    for h in &s.holes {
        t.push_str(&format!("t hole 1/0/0 {h}\n"));
    }
    t
}

/// The six schemes with a mesh each can refine, holes tagged.
fn cases() -> Vec<(&'static str, SchemeKind, MeshSoup)> {
    let quads = shapes::grid_with_holes(5, 4, &[6, 13]);
    let mut tris = shapes::tri_grid(5, 4);
    tris.holes = vec![12, 13, 27];
    vec![
        ("sqrt3", SchemeKind::Sqrt3, tris.clone()),
        (
            "interpolating-sqrt3",
            SchemeKind::InterpolatingSqrt3,
            tris.clone(),
        ),
        ("butterfly", SchemeKind::Butterfly, tris),
        ("doo-sabin", SchemeKind::DooSabin, quads.clone()),
        ("mid-edge", SchemeKind::MidEdge, quads.clone()),
        ("kobbelt", SchemeKind::Kobbelt, quads),
    ]
}

/// The command's output equals the engine's under `boundary` (the flag's name and the
/// library's mode), with or without the soup's holes.
fn equals_the_library(
    scheme: &str,
    kind: SchemeKind,
    s: &MeshSoup,
    boundary: (&str, BoundaryInterpolation),
    levels: usize,
) {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = dir.path().join("in.obj");
    std::fs::write(&input, obj(s)).expect("write");
    let out = dir.path().join("out.obj");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        scheme,
        "--levels",
        &levels.to_string(),
        "--threads",
        "2",
        "--boundary",
        boundary.0,
        input.to_str().expect("path"),
        "-o",
        out.to_str().expect("path"),
    ]);
    let e = String::from_utf8_lossy(&o.stderr);
    let what = format!("{scheme} --boundary {} holes {:?}", boundary.0, s.holes);
    assert_eq!(o.status.code(), Some(0), "{what}: {e}");
    assert!(!e.contains("warning"), "{what}: {e}");
    let d = TopologyDescriptor::new(s.num_vertices(), &s.face_sizes, &s.face_indices)
        .with_holes(&s.holes);
    let options = Options {
        boundary: boundary.1,
        ..Options::default()
    };
    let mut r = Refiner::new(kind, options, &d).expect("defined");
    r.refine_uniform(levels).expect("refines");
    let points = PrimvarRefiner::new(&r)
        .interpolate_all(&s.positions)
        .expect("interpolates");
    let got = parse(&out);
    let faces = r.faces(levels);
    assert_eq!(got.face_vertices, faces.vertices(), "{what}");
    compare_points(&got.positions, &points[levels], 1e-12, None).expect("same points");
    let holes: Vec<u32> = (0..faces.len() as u32)
        .filter(|&f| faces.is_hole(f as usize))
        .collect();
    assert_eq!(got.tags.holes, holes, "{what}");
    if !s.holes.is_empty() || boundary.1 == BoundaryInterpolation::None {
        assert!(!holes.is_empty(), "{what}: holes at the last level");
    }
    assert!(got.tags.interpolate_boundary.is_some(), "{what}");
}

#[test]
fn every_own_scheme_takes_holes_and_every_boundary_mode() {
    let modes = [
        ("none", BoundaryInterpolation::None),
        ("edge-only", BoundaryInterpolation::EdgeOnly),
        ("edge-and-corner", BoundaryInterpolation::EdgeAndCorner),
    ];
    for (scheme, kind, s) in cases() {
        for &mode in &modes {
            equals_the_library(scheme, kind, &s, mode, 2);
            let mut plain = s.clone();
            plain.holes.clear();
            equals_the_library(scheme, kind, &plain, mode, 1);
        }
    }
}

#[test]
fn bad_hole_tags_are_bad_input_for_every_own_scheme() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (scheme, _, s) in cases() {
        let mut bad = s.clone();
        bad.holes = vec![s.num_faces() as u32 + 7];
        let input = dir.path().join(format!("{scheme}.obj"));
        std::fs::write(&input, obj(&bad)).expect("write");
        let out = dir.path().join("out.obj");
        let o = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            "1",
            input.to_str().expect("path"),
            "-o",
            out.to_str().expect("path"),
        ]);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(3), "{scheme}: {e}");
        assert!(e.contains("hole"), "{scheme}: {e}");
    }
}
