//! `krpa subdivide --scheme sqrt3|doo-sabin|mid-edge` takes crease and corner tags (issue 13): the written OBJ
//! equals krpa-subdiv's engine on the same tagged input (order included), on two threads,
//! with the decayed creases written back; no "tags are ignored" warning.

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

fn data(rel: &str) -> String {
    krpa_testkit::data::data_path(rel)
        .to_string_lossy()
        .into_owned()
}

fn parse(path: &Path) -> krpa_mesh::obj::ObjData {
    let bytes = std::fs::read(path).expect("read");
    krpa_mesh::obj::parse_obj_bytes(&bytes, &path.display().to_string()).expect("parse")
}

/// `krpa subdivide --scheme scheme --levels levels --threads 2` on each of `shapes` equals
/// the engine on the same tagged input, the tags change the topology, and the written
/// creases are the last level's sharp edges.
fn takes_tags(scheme: &str, kind: SchemeKind, shapes: &[&str], levels: usize) {
    let dir = tempfile::tempdir().expect("tempdir");
    for &shape in shapes {
        let input = data(&format!("osd-shapes/{shape}.obj"));
        let out = dir.path().join(format!("{shape}.obj"));
        let o = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            &levels.to_string(),
            "--threads",
            "2",
            &input,
            "-o",
            out.to_str().expect("path"),
        ]);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(0), "{shape}: {e}");
        assert!(!e.contains("ignored"), "{shape}: {e}");
        let base = parse(Path::new(&input));
        let tags = &base.tags;
        assert!(!tags.creases.is_empty(), "{shape} has creases");
        let creases: Vec<[u32; 2]> = tags.creases.iter().map(|c| [c.v0, c.v1]).collect();
        let cs: Vec<f32> = tags.creases.iter().map(|c| c.sharpness as f32).collect();
        let corners: Vec<u32> = tags.corners.iter().map(|c| c.0).collect();
        let vs: Vec<f32> = tags.corners.iter().map(|c| c.1 as f32).collect();
        let d =
            TopologyDescriptor::new(base.positions.len(), &base.face_sizes, &base.face_vertices)
                .with_creases(&creases, &cs)
                .with_corners(&corners, &vs);
        let mut r = Refiner::new(kind, Options::default(), &d).expect("defined");
        r.refine_uniform(levels).expect("refines");
        let points = PrimvarRefiner::new(&r)
            .interpolate_all(&base.positions)
            .expect("interpolates");
        let got = parse(&out);
        let faces = r.faces(levels);
        assert_eq!(got.face_vertices, faces.vertices(), "{shape}");
        compare_points(&got.positions, &points[levels], 1e-12, None).expect("same points");
        // The tags differ from the untagged result, and the remaining creases are written.
        let plain =
            TopologyDescriptor::new(base.positions.len(), &base.face_sizes, &base.face_vertices);
        let mut u = Refiner::new(kind, Options::default(), &plain).expect("defined");
        u.refine_uniform(levels).expect("refines");
        assert_ne!(
            u.faces(levels).vertices(),
            faces.vertices(),
            "{shape}: the creases change the topology"
        );
        let lv = r.level(levels);
        let sharp = (0..lv.num_edges())
            .filter(|&e| lv.edge_sharpness(e) > 0.0 && !lv.is_edge_boundary(e))
            .count();
        assert_eq!(got.tags.creases.len(), sharp, "{shape}");
        // The boundary mode goes with the result, as for the OpenSubdiv schemes.
        assert!(got.tags.interpolate_boundary.is_some(), "{shape}");
    }
}

#[test]
fn sqrt3_takes_crease_and_corner_tags() {
    takes_tags(
        "sqrt3",
        SchemeKind::Sqrt3,
        &[
            "loop_cube_creases1",
            "loop_icos_semisharp",
            "loop_cubes_infsharp",
        ],
        3,
    );
    let dir = tempfile::tempdir().expect("tempdir");
    // --limit at an odd level of a creased mesh: the interior vertices of the faces along
    // a crease have no mask of their own before the trisecting step; their limit is the
    // next level's mask pulled back through the step (`krpa_subdiv`'s `limit_step`), so
    // the run succeeds without a warning about limits and writes the mesh.
    let out = dir.path().join("limit.obj");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "sqrt3",
        "--levels",
        "1",
        "--limit",
        &data("osd-shapes/loop_cube_creases1.obj"),
        "-o",
        out.to_str().expect("path"),
    ]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{e}");
    assert!(!e.contains("no limit rule"), "{e}");
    assert!(out.exists());
}

/// Doo-Sabin and mid-edge take crease and corner tags (Chaikin's rule along creases).
#[test]
fn dual_schemes_take_crease_and_corner_tags() {
    let shapes = [
        "catmark_cube_creases1",
        "catmark_cube_creases2",
        "catmark_cubes_semisharp",
        "catmark_tent_creases0",
    ];
    takes_tags("doo-sabin", SchemeKind::DooSabin, &shapes, 2);
    takes_tags("mid-edge", SchemeKind::MidEdge, &shapes, 2);
}

/// `--mid-edge-weights improved` reaches the library's options: the output equals the
/// engine with `MidEdgeWeights::Improved`, differs from the default (basic), `basic` is
/// the default, and other schemes warn and ignore the flag.
#[test]
fn mid_edge_weights_reach_the_engine() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = data("osd-shapes/catmark_pyramid.obj");
    let base = parse(Path::new(&input));
    let library = |w: krpa_scheme::MidEdgeWeights| -> Vec<[f64; 3]> {
        let d =
            TopologyDescriptor::new(base.positions.len(), &base.face_sizes, &base.face_vertices);
        let o = Options::default().with_mid_edge_weights(w);
        let mut r = Refiner::new(SchemeKind::MidEdge, o, &d).expect("refiner");
        r.refine_uniform(3).expect("refine");
        PrimvarRefiner::new(&r)
            .interpolate_all(&base.positions)
            .expect("interpolate")
            .pop()
            .expect("level")
    };
    let mut outs = Vec::new();
    for flag in [None, Some("basic"), Some("improved")] {
        let out = dir.path().join(format!("{flag:?}.obj"));
        let mut args = vec!["subdivide", "--scheme", "mid-edge", "--levels", "3"];
        if let Some(f) = flag {
            args.extend(["--mid-edge-weights", f]);
        }
        args.extend([input.as_str(), "-o", out.to_str().expect("path")]);
        let o = krpa(&args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        outs.push(parse(&out).positions);
    }
    let (basic, improved) = (
        library(krpa_scheme::MidEdgeWeights::Basic),
        library(krpa_scheme::MidEdgeWeights::Improved),
    );
    compare_points(&outs[0], &basic, 1e-12, None).expect("default is basic");
    compare_points(&outs[1], &basic, 1e-12, None).expect("basic");
    compare_points(&outs[2], &improved, 1e-12, None).expect("improved");
    assert!(
        compare_points(&outs[2], &basic, 1e-6, None).is_err(),
        "improved equals basic"
    );
    let out = dir.path().join("doo_sabin_with_mid_edge_weights.obj");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "doo-sabin",
        "--levels",
        "1",
        "--mid-edge-weights",
        "improved",
        &input,
        "-o",
        out.to_str().expect("path"),
    ]);
    assert_eq!(o.status.code(), Some(0));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("--mid-edge-weights applies to mid-edge only"),
        "{e}"
    );
}
