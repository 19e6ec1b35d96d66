//! Runs the `krpa` binary: help, usage errors, info and convert on the test meshes, every
//! bad-input class of krpa-mesh, render (also after subdivision), subdivide (equal to
//! krpa-subdiv on OpenSubdiv's shapes, stats, tags, memory guard, the own-split schemes equal
//! to the library; `--limit` of the newer schemes in tests/limit_cmd.rs),
//! and the gallery.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use krpa_scheme::{
    BoundaryInterpolation, CreasingMethod, Options, SchemeKind, TriangleSubdivision,
};
use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
use krpa_testkit::compare::{compare_meshes, compare_points};
use krpa_testkit::{Boundary, Creasing, TriangleWeights, data as testdata};

fn krpa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
        .args(args)
        .output()
        .expect("run krpa")
}

fn code(o: &Output) -> i32 {
    o.status.code().expect("exit code")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A test-data path (`tests/data/...`) as a string argument.
fn data(rel: &str) -> String {
    krpa_testkit::data::data_path(rel)
        .to_string_lossy()
        .into_owned()
}

fn osd_shapes() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(data("osd-shapes"))
        .expect("osd-shapes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "obj"))
        .collect();
    v.sort();
    assert!(v.len() > 50, "osd-shapes found: {}", v.len());
    v
}

fn production() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(data("meshes"))
        .expect("meshes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "obj"))
        .collect();
    v.sort();
    v
}

/// Exit code 3, exactly one line on stderr naming the problem, no panic.
fn assert_bad_input(o: &Output, what: &str) {
    let e = stderr(o);
    assert_eq!(code(o), 3, "{what}: exit code, stderr {e:?}");
    assert_eq!(e.lines().count(), 1, "{what}: one line on stderr: {e:?}");
    assert!(e.starts_with("krpa: "), "{what}: {e:?}");
    assert!(!e.contains("panicked"), "{what}: {e:?}");
}

#[test]
fn help_for_every_command() {
    for args in [
        vec!["--help"],
        vec!["subdivide", "--help"],
        vec!["info", "--help"],
        vec!["convert", "--help"],
        vec!["render", "--help"],
        vec!["gallery", "--help"],
        vec!["help", "render"],
    ] {
        let o = krpa(&args);
        assert_eq!(code(&o), 0, "{args:?}");
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(out.contains("Usage:"), "{args:?}: {out}");
    }
    let top = String::from_utf8_lossy(&krpa(&["--help"]).stdout).into_owned();
    for cmd in [
        "subdivide",
        "info",
        "convert",
        "render",
        "gallery",
        "Exit codes",
    ] {
        assert!(top.contains(cmd), "{cmd} missing from --help");
    }
    let sub = String::from_utf8_lossy(&krpa(&["subdivide", "--help"]).stdout).into_owned();
    for s in [
        "catmull-clark",
        "loop",
        "bilinear",
        "doo-sabin",
        "mid-edge",
        "butterfly",
        "kobbelt",
        "sqrt3",
        "edge-and-corner",
        "chaikin",
        "--limit",
        "--threads",
        "--stats",
    ] {
        assert!(sub.contains(s), "{s} missing from subdivide --help");
    }
}

#[test]
fn usage_errors_exit_2() {
    let cube = data("osd-shapes/catmark_cube.obj");
    for args in [
        vec![],
        vec!["frobnicate"],
        vec!["subdivide", &cube],
        vec![
            "subdivide",
            "--scheme",
            "nope",
            "--levels",
            "1",
            &cube,
            "-o",
            "x.obj",
        ],
        vec![
            "subdivide",
            "--scheme",
            "loop",
            "--levels",
            "99",
            &cube,
            "-o",
            "x.obj",
        ],
        vec!["render", &cube, "-o", "x.png", "--size", "0x10"],
        vec!["render", &cube, "-o", "x.png", "--view", "sideways"],
        vec!["render", &cube, "-o", "x.png", "--scheme", "loop"],
        vec!["info"],
    ] {
        let o = krpa(&args);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn info_on_every_shared_mesh() {
    for p in osd_shapes().into_iter().chain(production()) {
        let p = p.to_str().expect("utf-8 path");
        let o = krpa(&["info", p, "--json"]);
        assert_eq!(code(&o), 0, "{p}: {}", stderr(&o));
        let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
        let (v, e, f) = (
            j["vertices"].as_i64().expect("vertices"),
            j["edges"].as_i64().expect("edges"),
            j["faces"].as_i64().expect("faces"),
        );
        assert_eq!(j["euler_characteristic"].as_i64(), Some(v - e + f), "{p}");
        let text = krpa(&["info", p]);
        assert_eq!(code(&text), 0, "{p}");
        assert!(String::from_utf8_lossy(&text.stdout).contains("genus"));
    }
    let o = krpa(&["info", &data("osd-shapes/catmark_cube.obj"), "--json"]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(
        (&j["vertices"], &j["edges"], &j["faces"], &j["genus"]),
        (&8.into(), &12.into(), &6.into(), &0.into())
    );
    assert_eq!(j["face_sizes"]["4"], 6);
    assert_eq!(j["valences"]["3"], 8);
    assert_eq!(j["boundary_loops"], 0);
    // A torus has genus 1.
    let o = krpa(&["info", &data("osd-shapes/catmark_torus.obj"), "--json"]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(j["genus"], 1);
    // Non-manifold input is described, not rejected.
    let o = krpa(&[
        "info",
        &data("osd-shapes/catmark_nonman_edge100.obj"),
        "--json",
    ]);
    assert_eq!(code(&o), 0);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert!(j["non_manifold_edges"].as_u64().expect("count") >= 1);
    assert!(j["not_a_surface"].is_string());
}

fn read(path: &Path) -> (Vec<[f64; 3]>, Vec<u32>, Vec<u32>) {
    let bytes = std::fs::read(path).expect("read");
    let name = path.display().to_string();
    let d = match path.extension().and_then(|e| e.to_str()) {
        Some("obj") => krpa_mesh::obj::parse_obj_bytes(&bytes, &name),
        Some("off") => krpa_mesh::formats::parse_off(&bytes, &name),
        _ => krpa_mesh::formats::parse_ply(&bytes, &name),
    }
    .expect("parse");
    (d.positions, d.face_sizes, d.face_vertices)
}

#[test]
fn convert_round_trips_through_off_and_ply() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut inputs: Vec<PathBuf> = osd_shapes().into_iter().step_by(9).collect();
    inputs.extend(production().into_iter().take(2));
    for p in inputs {
        let (pos, sizes, corners) = read(&p);
        for ext in ["off", "ply", "obj"] {
            let out = dir.path().join(format!("m.{ext}"));
            let o = krpa(&[
                "convert",
                p.to_str().expect("path"),
                out.to_str().expect("path"),
            ]);
            assert_eq!(code(&o), 0, "{}: {}", p.display(), stderr(&o));
            let (q, s, c) = read(&out);
            assert_eq!((&s, &c), (&sizes, &corners), "{} -> {ext}", p.display());
            assert_eq!(q.len(), pos.len());
            for (a, b) in pos.iter().zip(&q) {
                for k in 0..3 {
                    assert!(
                        (a[k] - b[k]).abs() <= 1e-6 * a[k].abs().max(1.0),
                        "{a:?} {b:?}"
                    );
                }
            }
        }
    }
    // Tags cannot go to OFF: one note on stderr.
    let out = dir.path().join("c.off");
    let o = krpa(&[
        "convert",
        &data("osd-shapes/catmark_cube_creases1.obj"),
        out.to_str().expect("path"),
    ]);
    assert_eq!(code(&o), 0);
    assert_eq!(stderr(&o).lines().count(), 1);
    assert!(stderr(&o).contains("subdivision tags"));
}

/// `(file name, contents)` of one bad file per class of krpa-mesh's reader errors.
fn bad_files() -> Vec<(&'static str, Vec<u8>)> {
    let ply_head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    let ply = |body: &str| format!("{ply_head}{body}").into_bytes();
    let mut garbage = Vec::new();
    let mut x: u32 = 12345;
    for _ in 0..600 {
        x = x.wrapping_mul(1_103_515_245).wrapping_add(12345);
        garbage.push((x >> 16) as u8);
    }
    vec![
        ("empty.obj", b"".to_vec()),
        ("only_comments.obj", b"# nothing\n\n".to_vec()),
        ("truncated.obj", b"v 0 0 0\nv 1 0\n".to_vec()),
        ("non_numeric.obj", b"v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n".to_vec()),
        ("nan.obj", b"v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n".to_vec()),
        ("inf.obj", b"v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n".to_vec()),
        ("index_zero.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n".to_vec()),
        ("index_range.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n".to_vec()),
        ("small_face.obj", b"v 0 0 0\nv 1 0 0\nf 1 2\n".to_vec()),
        ("bad_tag.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt crease 2/1/0 0\n".to_vec()),
        ("garbage.obj", garbage.clone()),
        ("empty.off", b"".to_vec()),
        ("header.off", b"PLY 1 2 3\n".to_vec()),
        ("absurd.off", b"OFF\n99999999999 1 0\n0 0 0\n".to_vec()),
        ("absurd_faces.off", b"OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n".to_vec()),
        ("truncated.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1".to_vec()),
        ("non_numeric.off", b"OFF\n3 1 0\n0 0 0\n1 q 0\n0 1 0\n3 0 1 2\n".to_vec()),
        ("nan.off", b"OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n".to_vec()),
        ("inf.off", b"OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n".to_vec()),
        ("index_range.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n".to_vec()),
        ("negative.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n".to_vec()),
        ("garbage.off", [b"OFF\n".to_vec(), garbage.clone()].concat()),
        ("empty.ply", b"".to_vec()),
        ("truncated.ply", ply("0 0 0\n1 0 0\n")),
        ("non_numeric.ply", ply("0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n")),
        ("nan.ply", ply("0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")),
        ("inf.ply", ply("0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n")),
        ("index_range.ply", ply("0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")),
        (
            "absurd.ply",
            ply_head
                .replace("element vertex 3", "element vertex 4000000000")
                .into_bytes(),
        ),
        ("garbage.ply", garbage.clone()),
        (
            "garbage_binary.ply",
            [
                b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec(),
                garbage[..20].to_vec(),
            ]
            .concat(),
        ),
        ("unknown.stl", b"solid x\n".to_vec()),
    ]
}

#[test]
fn every_bad_input_class_exits_3_with_one_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (name, bytes) in bad_files() {
        let p = dir.path().join(name);
        std::fs::write(&p, &bytes).expect("write");
        let p = p.to_str().expect("path");
        let out_obj = dir.path().join("out.obj");
        let out_png = dir.path().join("out.png");
        let (oo, op) = (
            out_obj.to_str().expect("path"),
            out_png.to_str().expect("path"),
        );
        for args in [
            vec!["info", p],
            vec!["info", p, "--json"],
            vec!["convert", p, oo],
            vec!["render", p, "-o", op],
            vec![
                "subdivide",
                "--scheme",
                "catmull-clark",
                "--levels",
                "2",
                p,
                "-o",
                oo,
            ],
        ] {
            let o = krpa(&args);
            assert_bad_input(&o, &format!("{name} {}", args[0]));
            assert!(
                !out_obj.exists() && !out_png.exists(),
                "{name}: partial output"
            );
        }
    }
    // Files that are not there, and outputs that cannot be written.
    assert_bad_input(&krpa(&["info", "/nonexistent/x.obj"]), "missing file");
    let cube = data("osd-shapes/catmark_cube.obj");
    assert_bad_input(
        &krpa(&["convert", &cube, "/nonexistent/dir/x.off"]),
        "bad output dir",
    );
    assert_bad_input(&krpa(&["convert", &cube, "x.xyz"]), "bad output ext");
    assert_bad_input(&krpa(&["render", &cube, "-o", "x.jpg"]), "render to jpg");
    // A directory leaves no temporary file behind when the rename fails.
    let target = dir.path().join("taken.off");
    std::fs::create_dir(&target).expect("mkdir");
    let o = krpa(&["convert", &cube, target.to_str().expect("path")]);
    assert_bad_input(&o, "output is a directory");
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .expect("dir")
        .map(|e| e.expect("e").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
}

/// kobbelt, sqrt3, doo-sabin, butterfly and mid-edge through the binary on two threads: the
/// written OBJ equals krpa-subdiv's engine (`Refiner` and `PrimvarRefiner`) on the same input
/// (order included; the engine's points equal the schemes' own functions in krpa-subdiv's
/// tests/engine_topology.rs), stats count the base and the last level and the threads; crease
/// tags of a scheme without crease rules (interpolating sqrt(3)) are ignored with one warning.
#[test]
fn own_split_schemes_equal_the_library() {
    let dir = tempfile::tempdir().expect("tempdir");
    let grid = dir.path().join("grid.obj");
    let mut text = String::new();
    for j in 0..4 {
        for i in 0..5 {
            text.push_str(&format!("v {i} {j} {}\n", (i * j) % 3));
        }
    }
    for j in 0..3 {
        for i in 0..4 {
            let a = j * 5 + i + 1;
            text.push_str(&format!("f {} {} {} {}\n", a, a + 1, a + 6, a + 5));
        }
    }
    std::fs::write(&grid, text).expect("write grid");
    let grid_tris = dir.path().join("tris.obj");
    std::fs::write(
        &grid_tris,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\nf 1 2 4\nf 1 4 3\n",
    )
    .expect("write triangles");
    let grid_tris = grid_tris.to_str().expect("path").to_string();
    let grid = grid.to_str().expect("path").to_string();
    let cases = [
        ("kobbelt", grid.as_str(), SchemeKind::Kobbelt),
        ("sqrt3", "osd-shapes/loop_cube.obj", SchemeKind::Sqrt3),
        ("sqrt3", grid_tris.as_str(), SchemeKind::Sqrt3),
        (
            "interpolating-sqrt3",
            "osd-shapes/loop_cube.obj",
            SchemeKind::InterpolatingSqrt3,
        ),
        (
            "interpolating-sqrt3",
            grid_tris.as_str(),
            SchemeKind::InterpolatingSqrt3,
        ),
        (
            "butterfly",
            "osd-shapes/loop_cube.obj",
            SchemeKind::Butterfly,
        ),
        ("butterfly", grid_tris.as_str(), SchemeKind::Butterfly),
        (
            "doo-sabin",
            "osd-shapes/catmark_cube.obj",
            SchemeKind::DooSabin,
        ),
        (
            "mid-edge",
            "osd-shapes/catmark_cube.obj",
            SchemeKind::MidEdge,
        ),
    ];
    let mut checked = 0;
    for (scheme, input, kind) in cases {
        let input = if input.starts_with('/') {
            input.to_string()
        } else {
            data(input)
        };
        let out = dir.path().join(format!("{scheme}.obj"));
        let o = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            "2",
            "--threads",
            "2",
            "--stats",
            &input,
            "-o",
            out.to_str().expect("path"),
        ]);
        assert_eq!(code(&o), 0, "{scheme}: {}", stderr(&o));
        // The stats line comes last (after the warning that the own schemes drop UVs).
        let e = stderr(&o);
        let stats: serde_json::Value =
            serde_json::from_str(e.trim().lines().last().unwrap_or("")).expect("a JSON line");
        assert_eq!(stats["scheme"], scheme);
        assert_eq!(stats["threads"], 2);
        let (p, sizes, fv) = read(Path::new(&input));
        let d = TopologyDescriptor::new(p.len(), &sizes, &fv);
        let mut r = Refiner::new(kind, Options::default(), &d).expect("defined");
        r.refine_uniform(2).expect("refines");
        let points = PrimvarRefiner::new(&r)
            .interpolate_all(&p)
            .expect("interpolates");
        let faces = r.faces(2);
        let want_sizes: Vec<u32> = faces.iter().map(|f| f.len() as u32).collect();
        let (q, qs, qfv) = read(&out);
        assert_eq!(qs, want_sizes, "{scheme}");
        assert_eq!(qfv, faces.vertices(), "{scheme}");
        compare_points(&q, &points[2], 1e-12, None).expect("same points");
        assert_eq!(stats["output"]["faces"], want_sizes.len());
        assert_eq!(stats["output"]["vertices"], points[2].len());
        assert_eq!(stats["input"]["vertices"], p.len());
        checked += 1;
    }
    assert_eq!(checked, 9);
    // Crease tags: every scheme takes them now, so no warning that they are ignored.
    let out = dir.path().join("creased.obj");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "interpolating-sqrt3",
        "--levels",
        "1",
        &data("osd-shapes/loop_cube_creases1.obj"),
        "-o",
        out.to_str().expect("path"),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let e = stderr(&o);
    assert!(!e.contains("are ignored"), "{e}");
    // --limit of an interpolating scheme: the refined points, which lie on the limit.
    let limit = dir.path().join("limit.obj");
    for (name, o) in [("plain", &out), ("limit", &limit)] {
        let mut args = vec!["subdivide", "--scheme", "butterfly", "--levels", "2"];
        if name == "limit" {
            args.push("--limit");
        }
        let input = data("osd-shapes/loop_cube.obj");
        args.extend([input.as_str(), "-o", o.to_str().expect("path")]);
        assert_eq!(code(&krpa(&args)), 0, "{name}");
    }
    assert_eq!(read(&out), read(&limit));
    // sqrt3 --limit on a closed mesh: the library's limit of the last level (Kobbelt's
    // mask, as the own function's); on an open one the engine's limit (at odd levels
    // tests/limit_cmd.rs).
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "sqrt3",
        "--levels",
        "2",
        "--limit",
        &data("osd-shapes/loop_cube.obj"),
        "-o",
        limit.to_str().expect("path"),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let (p, sizes, fv) = read(Path::new(&data("osd-shapes/loop_cube.obj")));
    let levels =
        krpa_subdiv::sqrt3(&TopologyDescriptor::new(p.len(), &sizes, &fv), &p, 2).expect("refines");
    let want = krpa_subdiv::sqrt3_limit(&levels[2]).expect("closed");
    compare_points(&read(&limit).0, &want, 1e-12, None).expect("limit points");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "sqrt3",
        "--levels",
        "2",
        "--limit",
        &grid_tris,
        "-o",
        limit.to_str().expect("path"),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let (p, sizes, fv) = read(Path::new(&grid_tris));
    let mut r = krpa_subdiv::Refiner::new(
        krpa_scheme::SchemeKind::Sqrt3,
        krpa_scheme::Options::default(),
        &TopologyDescriptor::new(p.len(), &sizes, &fv),
    )
    .expect("refiner");
    r.refine_uniform(2).expect("refines");
    let pr = krpa_subdiv::PrimvarRefiner::new(&r);
    let all = pr.interpolate_all(&p).expect("interpolates");
    let mut want = vec![[0.0; 3]; all[2].len()];
    pr.limit(2, &all[2], &mut want, None).expect("limits");
    compare_points(&read(&limit).0, &want, 1e-12, None).expect("open limit points");
    // A quad mesh is bad input for the triangle schemes, a mesh with triangles for kobbelt.
    for (scheme, shape) in [
        ("sqrt3", "catmark_cube"),
        ("butterfly", "catmark_cube"),
        ("kobbelt", "catmark_nonquads"),
    ] {
        let o = krpa(&[
            "subdivide",
            "--scheme",
            scheme,
            "--levels",
            "1",
            &data(&format!("osd-shapes/{shape}.obj")),
            "-o",
            out.to_str().expect("path"),
        ]);
        assert_bad_input(&o, scheme);
    }
}

/// krpa-subdiv's options for a shape as OpenSubdiv's regression runs it (from the test
/// kit's own reader, independent of the binary's tag handling).
fn library_options(s: &testdata::Shape) -> Options {
    Options {
        boundary: match s.boundary_or_default() {
            Boundary::None => BoundaryInterpolation::None,
            Boundary::EdgeOnly => BoundaryInterpolation::EdgeOnly,
            Boundary::EdgeAndCorner => BoundaryInterpolation::EdgeAndCorner,
        },
        creasing: match s.creasing {
            Some(Creasing::Chaikin) => CreasingMethod::Chaikin,
            _ => CreasingMethod::Uniform,
        },
        triangle_subdivision: match s.triangles {
            Some(TriangleWeights::Smooth) => TriangleSubdivision::Smooth,
            _ => TriangleSubdivision::Catmark,
        },
        ..Options::default()
    }
}

/// The library's refinement of a shape: (positions of the last level, or their limit; face
/// sizes; face vertices; holes).
fn library(
    s: &testdata::Shape,
    kind: SchemeKind,
    levels: usize,
    limit: bool,
) -> (Vec<[f64; 3]>, Vec<u32>, Vec<u32>, Vec<u32>) {
    let soup = &s.soup;
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
    let ks: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &ks)
        .with_holes(&soup.holes);
    let mut r = Refiner::new(kind, library_options(s), &d).expect("refiner");
    r.refine_uniform(levels).expect("refine");
    let all = PrimvarRefiner::new(&r)
        .interpolate_all(&soup.positions)
        .expect("interpolate");
    let mut pos = all[levels].clone();
    if limit {
        let mut lim = vec![[0.0; 3]; pos.len()];
        PrimvarRefiner::new(&r)
            .limit(levels, &pos, &mut lim, None)
            .expect("limit");
        pos = lim;
    }
    let l = r.level(levels);
    let sizes = (0..l.num_faces())
        .map(|f| l.face_vertices(f).len() as u32)
        .collect();
    let fv = (0..l.num_faces())
        .flat_map(|f| l.face_vertices(f).to_vec())
        .collect();
    let holes = (0..l.num_faces())
        .filter(|&f| l.is_face_hole(f))
        .map(|f| f as u32)
        .collect();
    (pos, sizes, fv, holes)
}

const LIBRARY_SHAPES: [(&str, &str); 17] = [
    ("catmark_cube_creases1", "catmull-clark"),
    ("catmark_cube_corner3", "catmull-clark"),
    ("catmark_chaikin1", "catmull-clark"),
    ("catmark_edgenone", "catmull-clark"),
    ("catmark_edgecorner", "catmull-clark"),
    ("catmark_hole_test1", "catmull-clark"),
    ("catmark_smoothtris1", "catmull-clark"),
    ("catmark_nonquads", "catmull-clark"),
    ("catmark_pyramid_creases1", "catmull-clark"),
    ("catmark_nonman_verts", "catmull-clark"),
    ("catmark_nonman_edge100", "catmull-clark"),
    ("loop_cube_creases1", "loop"),
    ("loop_chaikin0", "loop"),
    ("loop_triangle_edgenone", "loop"),
    ("loop_saddle_edgecorner", "loop"),
    ("bilinear_cube", "bilinear"),
    ("bilinear_nonquads1", "bilinear"),
];

fn scheme_kind(name: &str) -> SchemeKind {
    match name {
        "catmull-clark" => SchemeKind::CatmullClark,
        "loop" => SchemeKind::Loop,
        _ => SchemeKind::Bilinear,
    }
}

#[test]
fn subdivide_equals_the_library_on_osd_shapes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("o.obj");
    let out_s = out.to_str().expect("path");
    for (name, scheme) in LIBRARY_SHAPES {
        let input = data(&format!("osd-shapes/{name}.obj"));
        let shape = testdata::load_obj(Path::new(&input)).expect("shape");
        for levels in [1usize, 2] {
            for limit in [false, true] {
                if limit && levels == 1 {
                    continue;
                }
                let lv = levels.to_string();
                let mut args = vec!["subdivide", "--scheme", scheme, "--levels", &lv];
                if limit {
                    args.push("--limit");
                }
                args.extend([input.as_str(), "-o", out_s]);
                let o = krpa(&args);
                assert_eq!(code(&o), 0, "{name} {levels}: {}", stderr(&o));
                // The only warning: that the shape's normals are not kept (catmull-clark and
                // loop keep them with --limit).
                let e = stderr(&o);
                assert!(
                    e.lines().all(|l| l.contains("normals are dropped")),
                    "{name}: {e}"
                );
                let got = testdata::load_obj(&out).expect("output reads");
                let (pos, sizes, fv, holes) = library(&shape, scheme_kind(scheme), levels, limit);
                let what = format!("{name} {scheme} level {levels} limit {limit}");
                assert_eq!(got.soup.face_sizes, sizes, "{what}: face sizes");
                assert_eq!(got.soup.face_indices, fv, "{what}: faces");
                assert_eq!(got.soup.holes, holes, "{what}: holes");
                compare_points(&got.soup.positions, &pos, 1e-12, Some(shape.soup.scale()))
                    .unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_eq!(got.boundary, Some(shape.boundary_or_default()), "{what}");
            }
        }
    }
}

#[test]
fn the_output_tags_continue_the_surface() {
    // Subdividing once and then once more equals subdividing twice: the refined creases,
    // corners, holes and options written into the output carry everything refinement needs.
    let dir = tempfile::tempdir().expect("tempdir");
    let p = |n: &str| dir.path().join(n).to_str().expect("path").to_string();
    for (name, scheme) in [
        ("catmark_cube_creases1", "catmull-clark"),
        ("catmark_chaikin1", "catmull-clark"),
        ("catmark_cube_corner3", "catmull-clark"),
        ("catmark_edgenone", "catmull-clark"),
        ("catmark_edgecorner", "catmull-clark"),
        ("catmark_hole_test1", "catmull-clark"),
        ("loop_cube_creases1", "loop"),
        ("loop_triangle_edgenone", "loop"),
    ] {
        let input = data(&format!("osd-shapes/{name}.obj"));
        let run = |levels: &str, i: &str, o: &str| {
            let r = krpa(&[
                "subdivide",
                "--scheme",
                scheme,
                "--levels",
                levels,
                i,
                "-o",
                o,
            ]);
            assert_eq!(code(&r), 0, "{name}: {}", stderr(&r));
        };
        run("2", &input, &p("two.obj"));
        run("1", &input, &p("one.obj"));
        run("1", &p("one.obj"), &p("again.obj"));
        let a = testdata::load_obj(Path::new(&p("two.obj"))).expect("two");
        let b = testdata::load_obj(Path::new(&p("again.obj"))).expect("again");
        compare_meshes(&a.soup, &b.soup, 1e-12).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(a.soup.holes.len(), b.soup.holes.len(), "{name}: holes");
    }
}

#[test]
fn subdivide_stats_is_one_json_line_with_counts_and_phase_times() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (ext, extra) in [
        ("obj", None),
        ("ply", Some("--limit")),
        ("off", Some("--threads")),
    ] {
        let out = dir.path().join(format!("o.{ext}"));
        let mut args = vec![
            "subdivide",
            "--scheme",
            "catmull-clark",
            "--levels",
            "2",
            "--stats",
        ];
        match extra {
            Some("--threads") => args.extend(["--threads", "3"]),
            Some(f) => args.push(f),
            None => {}
        }
        let cube = data("osd-shapes/catmark_cube.obj");
        args.extend([cube.as_str(), "-o", out.to_str().expect("path")]);
        let o = krpa(&args);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        let e = stderr(&o);
        // The stats line, after the warning that the cube's normals are dropped (kept with
        // --limit).
        let lines: Vec<&str> = e
            .lines()
            .filter(|l| !l.contains("normals are dropped"))
            .collect();
        assert_eq!(lines.len(), 1, "{e}");
        assert_eq!(
            e.lines().count(),
            1 + usize::from(extra != Some("--limit")),
            "{e}"
        );
        let j: serde_json::Value = serde_json::from_str(lines[0]).expect("JSON");
        assert_eq!(j["scheme"], "catmull-clark");
        assert_eq!(j["levels"], 2);
        assert_eq!(j["limit"], extra == Some("--limit"));
        if extra == Some("--threads") {
            assert_eq!(j["threads"], 3);
        }
        for (k, v) in [("vertices", 8), ("edges", 12), ("faces", 6)] {
            assert_eq!(j["input"][k], v, "input {k}");
        }
        // The cube after two steps: 96 quads, 192 edges, 98 vertices.
        for (k, v) in [("vertices", 98), ("edges", 192), ("faces", 96)] {
            assert_eq!(j["output"][k], v, "output {k}");
        }
        for k in ["read", "build", "refine", "interpolate", "limit", "write"] {
            assert!(j["ns"][k].is_u64(), "ns.{k} in {e}");
        }
        assert!(j["ns"]["refine"].as_u64() > Some(0));
        assert_eq!(
            j["ns"]["limit"].as_u64() > Some(0),
            extra == Some("--limit")
        );
        let (pos, sizes, _) = read(&out);
        assert_eq!((pos.len(), sizes.len()), (98, 96), "{ext}");
    }
}

#[test]
fn subdivide_rejects_what_the_scheme_cannot_take() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("o.obj");
    let out_s = out.to_str().expect("path");
    // Loop on quads.
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "loop",
        "--levels",
        "1",
        &data("osd-shapes/catmark_cube.obj"),
        "-o",
        out_s,
    ]);
    assert_bad_input(&o, "loop on quads");
    assert!(
        stderr(&o).contains("Loop scheme needs triangles"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    // Absurd levels hit the memory guard before anything is allocated.
    let t = std::time::Instant::now();
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "catmull-clark",
        "--levels",
        "10",
        &data("osd-shapes/catmark_car.obj"),
        "-o",
        out_s,
    ]);
    assert_bad_input(&o, "memory guard");
    let e = stderr(&o);
    assert!(
        e.contains("needs about") && e.contains("GiB") && e.contains("budget"),
        "{e}"
    );
    assert!(
        t.elapsed().as_secs() < 20,
        "the guard must not refine first"
    );
    assert!(!out.exists());
    // Tags naming what is not there.
    // Tags OpenSubdiv skips with a warning are skipped with one warning line, and the
    // subdivision goes ahead.
    for (file, bytes) in [
        (
            "crease.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\nt crease 2/1/0 0 3 2\n",
        ),
        (
            "corner.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt corner 1/1/0 9 1\n",
        ),
    ] {
        let p = dir.path().join(file);
        std::fs::write(&p, bytes).expect("write");
        let o = krpa(&[
            "subdivide",
            "--scheme",
            "catmull-clark",
            "--levels",
            "1",
            p.to_str().expect("path"),
            "-o",
            out_s,
        ]);
        assert_eq!(o.status.code(), Some(0), "{file}: {}", stderr(&o));
        let e = stderr(&o);
        assert_eq!(e.lines().count(), 1, "{file}: {e}");
        assert!(e.contains("warning"), "{file}: {e}");
        assert!(out.exists());
        std::fs::remove_file(&out).expect("remove");
    }
    // A hole out of range is an error (OpenSubdiv's behaviour there is undefined).
    let file = "hole.obj";
    let p = dir.path().join(file);
    std::fs::write(&p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt hole 1/0/0 5\n").expect("write");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "catmull-clark",
        "--levels",
        "1",
        p.to_str().expect("path"),
        "-o",
        out_s,
    ]);
    assert_bad_input(&o, file);
    assert!(!out.exists());
}

#[test]
fn subdivide_flags_override_tags_and_off_drops_holes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("o.obj");
    let input = data("osd-shapes/catmark_edgenone.obj");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "catmull-clark",
        "--levels",
        "1",
        "--boundary",
        "edge-and-corner",
        "--creasing",
        "chaikin",
        &input,
        "-o",
        out.to_str().expect("path"),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let got = testdata::load_obj(&out).expect("reads");
    assert_eq!(got.boundary, Some(Boundary::EdgeAndCorner));
    assert_eq!(got.creasing, Some(Creasing::Chaikin));
    let mut shape = testdata::load_obj(Path::new(&input)).expect("shape");
    shape.boundary = Some(Boundary::EdgeAndCorner);
    shape.creasing = Some(Creasing::Chaikin);
    let (pos, _, fv, _) = library(&shape, SchemeKind::CatmullClark, 1, false);
    assert_eq!(got.soup.face_indices, fv);
    compare_points(&got.soup.positions, &pos, 1e-12, Some(shape.soup.scale())).expect("positions");
    // Holes: OBJ keeps the refined hole faces with their tag, OFF leaves them out.
    let hole = data("osd-shapes/catmark_hole_test1.obj");
    let off = dir.path().join("h.off");
    for o in [&out, &off] {
        let r = krpa(&[
            "subdivide",
            "--scheme",
            "catmull-clark",
            "--levels",
            "2",
            &hole,
            "-o",
            o.to_str().expect("path"),
        ]);
        assert_eq!(code(&r), 0, "{}", stderr(&r));
    }
    let with = testdata::load_obj(&out).expect("obj");
    assert!(!with.soup.holes.is_empty());
    let (_, off_sizes, _) = read(&off);
    assert_eq!(
        off_sizes.len(),
        with.soup.num_faces() - with.soup.holes.len()
    );
}

#[test]
fn render_writes_a_png_of_the_requested_size() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("r.png");
    let o = krpa(&[
        "render",
        &data("osd-shapes/catmark_cube_creases1.obj"),
        "-o",
        out.to_str().expect("path"),
        "--wireframe",
        "--size",
        "120x80",
        "--view",
        "30,20",
        "--perspective",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let bytes = std::fs::read(&out).expect("png");
    let pm = tiny_skia::Pixmap::decode_png(&bytes).expect("decodes");
    assert_eq!((pm.width(), pm.height()), (120, 80));
    // The corner is background, the centre is the mesh.
    let px = |x: u32, y: u32| pm.pixel(x, y).expect("pixel");
    assert_eq!(
        (px(0, 0).red(), px(0, 0).green(), px(0, 0).blue()),
        (255, 255, 255)
    );
    assert_ne!(px(60, 40).red(), 255);
    // Subdivided first: the smooth cube leaves the image corner white and fills the middle.
    let o = krpa(&[
        "render",
        &data("osd-shapes/catmark_cube.obj"),
        "-o",
        out.to_str().expect("path"),
        "--scheme",
        "catmull-clark",
        "--levels",
        "3",
        "--size",
        "64x64",
        "--smooth",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let pm = tiny_skia::Pixmap::decode_png(&std::fs::read(&out).expect("png")).expect("png");
    assert_eq!(pm.pixel(1, 1).expect("pixel").red(), 255);
    assert_ne!(pm.pixel(32, 32).expect("pixel").red(), 255);
    std::fs::remove_file(&out).expect("rm");
    for (scheme, shape) in [("loop", "catmark_cube"), ("kobbelt", "catmark_nonquads")] {
        let exit = 3;
        let o = krpa(&[
            "render",
            &data(&format!("osd-shapes/{shape}.obj")),
            "-o",
            out.to_str().expect("path"),
            "--scheme",
            scheme,
            "--levels",
            "1",
        ]);
        assert_eq!(code(&o), exit, "{scheme}: {}", stderr(&o));
        assert_eq!(stderr(&o).lines().count(), 1);
        assert!(!out.exists());
    }
}

fn gallery_files(dir: &Path) -> Vec<String> {
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index.html");
    let files: Vec<String> = html
        .split("src=\"")
        .skip(1)
        .map(|s| s.split('"').next().expect("quote").to_string())
        .collect();
    assert!(files.len() >= 12, "{files:?}");
    assert!(html.contains("Pending"));
    files
}

#[test]
fn gallery_files_exist_decode_and_are_deterministic() {
    let a = tempfile::tempdir().expect("tempdir");
    let b = tempfile::tempdir().expect("tempdir");
    for d in [&a, &b] {
        let o = krpa(&["gallery", "--out", d.path().to_str().expect("path")]);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
    }
    let files = gallery_files(a.path());
    assert_eq!(files, gallery_files(b.path()));
    for f in &files {
        let bytes = std::fs::read(a.path().join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert_eq!(
            bytes,
            std::fs::read(b.path().join(f)).expect("second run"),
            "{f} differs"
        );
        if f.ends_with(".svg") {
            let text = std::str::from_utf8(&bytes).expect("utf-8");
            let doc = roxmltree::Document::parse(text).unwrap_or_else(|e| panic!("{f}: {e}"));
            assert_eq!(doc.root_element().tag_name().name(), "svg", "{f}");
            assert!(!text.contains("NaN"), "{f}");
        } else if f.ends_with(".png") {
            tiny_skia::Pixmap::decode_png(&bytes).unwrap_or_else(|e| panic!("{f}: {e}"));
        } else {
            panic!("unexpected file {f}");
        }
    }
    assert_eq!(
        std::fs::read(a.path().join("index.html")).expect("a"),
        std::fs::read(b.path().join("index.html")).expect("b")
    );
    // Every file in the folder is referenced (no temporary leftovers).
    let mut present: Vec<String> = std::fs::read_dir(a.path())
        .expect("dir")
        .map(|e| e.expect("e").file_name().to_string_lossy().into_owned())
        .filter(|n| n != "index.html")
        .collect();
    present.sort();
    let mut listed = files.clone();
    listed.sort();
    assert_eq!(present, listed);
    gallery_limit_figures_are_non_trivial(a.path(), &files);
}

/// The limit-surface figures of issue 14 are listed and drawn: each PNG shows a large
/// shaded surface with many colours, the curvature map has both ends of its colour bar,
/// and the caption carries the computed legend.
fn gallery_limit_figures_are_non_trivial(dir: &Path, files: &[String]) {
    for stem in ["limit_extraordinary_iso", "mean_curvature"] {
        let f = format!("{stem}.png");
        assert!(files.contains(&f), "{stem} not listed: {files:?}");
        let bytes = std::fs::read(dir.join(&f)).expect("png");
        let pm = tiny_skia::Pixmap::decode_png(&bytes).expect("decode");
        assert!(pm.width() >= 400 && pm.height() >= 300, "{stem}");
        let px: Vec<[u8; 3]> = pm
            .data()
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        let drawn = px.iter().filter(|p| **p != [255, 255, 255]).count();
        assert!(
            drawn * 8 > px.len(),
            "{stem}: {drawn} of {} pixels drawn",
            px.len()
        );
        let distinct: std::collections::HashSet<_> = px.iter().collect();
        assert!(distinct.len() > 200, "{stem}: {} colours", distinct.len());
        if stem == "mean_curvature" {
            // The bar's end colours: blue (40, 80, 190) and red (200, 45, 35) mixed in.
            let red = px.iter().any(|p| p[0] > 180 && p[1] < 90 && p[2] < 90);
            let blue = px.iter().any(|p| p[2] > 170 && p[0] < 90);
            assert!(red && blue, "{stem}: colour bar missing");
        }
    }
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index");
    assert!(html.contains("Colour bar (right): mean curvature from -"));
    assert!(html.contains("lambda_4 / lambda_2^2 = "));
}

/// PLY keeps texture coordinates (per corner at the real UV seams of the production meshes)
/// and normals: `convert` to PLY and back reads the same corner values, with no note.
#[test]
fn convert_to_ply_keeps_uvs_at_seams() {
    let dir = tempfile::tempdir().expect("tempdir");
    for name in ["Bigguy", "ArmorGuy"] {
        // (Bigguy is written as ASCII, ArmorGuy as binary.)
        let input = data(&format!("meshes-uv/{name}.obj"));
        let obj = krpa_mesh::obj::read_obj(&input).expect("obj");
        let uvs = |d: &krpa_mesh::obj::ObjData| -> Vec<[f64; 2]> {
            d.face_texcoords
                .as_ref()
                .expect("uv indices")
                .iter()
                .map(|&i| d.texcoords[i as usize])
                .collect()
        };
        let out = dir.path().join(format!("{name}.ply"));
        let o = krpa(&["convert", &input, out.to_str().expect("path")]);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        let back = krpa_mesh::formats::read_ply(&out).expect("ply");
        assert_eq!(back.positions, obj.positions, "{name}");
        assert_eq!(back.face_vertices, obj.face_vertices, "{name}");
        assert_eq!(uvs(&back), uvs(&obj), "{name}");
        // Binary PLY past 10000 vertices plus faces, ASCII below.
        let head = std::fs::read(&out).expect("read");
        let large = obj.positions.len() + obj.face_sizes.len() > 10_000;
        let want: &[u8] = if large {
            b"ply\nformat binary_little_endian 1.0\n"
        } else {
            b"ply\nformat ascii 1.0\n"
        };
        assert!(head.starts_with(want), "{name}");
        // And back to OBJ: the same corner UVs.
        let again = dir.path().join(format!("{name}.obj"));
        let o = krpa(&[
            "convert",
            out.to_str().expect("path"),
            again.to_str().expect("path"),
        ]);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        let round = krpa_mesh::obj::read_obj(&again).expect("obj");
        assert_eq!(uvs(&round), uvs(&obj), "{name}");
    }
}

/// `--loop-weights warren` reaches the library's options: the output equals krpa-subdiv
/// with `LoopWeights::Warren`, differs from the default (Loop's original, OpenSubdiv's),
/// and `--loop-weights loop` is the default; other schemes warn and ignore it.
#[test]
fn subdivide_loop_weights_warren_equals_library() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = data("osd-shapes/loop_icosahedron.obj");
    let obj = krpa_mesh::obj::read_obj(&input).expect("obj");
    let library = |w: krpa_scheme::LoopWeights| -> Vec<[f64; 3]> {
        let d = TopologyDescriptor::new(obj.positions.len(), &obj.face_sizes, &obj.face_vertices);
        let o = krpa_subdiv::options_from_tags(&obj.tags).with_loop_weights(w);
        let r = krpa_subdiv::refine(SchemeKind::Loop, o, &d, 2).expect("refine");
        PrimvarRefiner::new(&r)
            .interpolate_all(&obj.positions)
            .expect("interpolate")
            .pop()
            .expect("level")
    };
    let mut outs = Vec::new();
    for flag in [None, Some("loop"), Some("warren")] {
        let out = dir.path().join(format!("{flag:?}.obj"));
        let mut args = vec!["subdivide", "--scheme", "loop", "--levels", "2"];
        if let Some(f) = flag {
            args.extend(["--loop-weights", f]);
        }
        args.extend([input.as_str(), "-o", out.to_str().expect("path")]);
        let o = krpa(&args);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        outs.push(krpa_mesh::obj::read_obj(&out).expect("obj").positions);
    }
    let close = |a: &[[f64; 3]], b: &[[f64; 3]]| {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(p, q)| (0..3).all(|k| (p[k] - q[k]).abs() < 1e-12))
    };
    let (loop_w, warren_w) = (
        library(krpa_scheme::LoopWeights::Loop),
        library(krpa_scheme::LoopWeights::Warren),
    );
    assert!(close(&outs[0], &loop_w));
    assert!(close(&outs[1], &loop_w));
    assert!(close(&outs[2], &warren_w));
    assert!(!close(&outs[2], &loop_w), "warren equals loop's original");
    let out = dir.path().join("cc.obj");
    let cube = data("osd-shapes/catmark_cube.obj");
    let o = krpa(&[
        "subdivide",
        "--scheme",
        "catmull-clark",
        "--levels",
        "1",
        "--loop-weights",
        "warren",
        &cube,
        "-o",
        out.to_str().expect("path"),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("--loop-weights applies to loop only"));
}

/// `--scheme butterfly` and `--scheme kobbelt` take the file's crease and corner tags (issue
/// 13): no warning, the library's `Refiner` with the same tags and options point for point
/// at levels 1 and 2, a result that differs from the untagged one, and output tags that
/// continue the surface (once and once more equals twice).
#[test]
fn butterfly_and_kobbelt_take_crease_tags() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = |n: &str| dir.path().join(n).to_str().expect("path").to_string();
    for (name, scheme, kind) in [
        ("loop_cube_creases1", "butterfly", SchemeKind::Butterfly),
        ("loop_chaikin0", "butterfly", SchemeKind::Butterfly),
        ("catmark_cube_creases1", "kobbelt", SchemeKind::Kobbelt),
        ("catmark_cube_corner3", "kobbelt", SchemeKind::Kobbelt),
    ] {
        let input = data(&format!("osd-shapes/{name}.obj"));
        let shape = testdata::load_obj(Path::new(&input)).expect("shape");
        assert!(
            !shape.soup.creases.is_empty() || !shape.soup.corners.is_empty(),
            "{name}"
        );
        let run = |levels: &str, i: &str, o: &str| {
            let r = krpa(&[
                "subdivide",
                "--scheme",
                scheme,
                "--levels",
                levels,
                i,
                "-o",
                o,
            ]);
            assert_eq!(code(&r), 0, "{name}: {}", stderr(&r));
            let e = stderr(&r);
            assert!(!e.contains("ignored"), "{name}: {e}");
        };
        for levels in [1usize, 2] {
            let out = p(&format!("{levels}.obj"));
            run(&levels.to_string(), &input, &out);
            let got = testdata::load_obj(Path::new(&out)).expect("output reads");
            let (pos, sizes, fv, _) = library(&shape, kind, levels, false);
            let what = format!("{name} {scheme} level {levels}");
            assert_eq!(got.soup.face_sizes, sizes, "{what}: face sizes");
            assert_eq!(got.soup.face_indices, fv, "{what}: faces");
            compare_points(&got.soup.positions, &pos, 1e-12, Some(shape.soup.scale()))
                .unwrap_or_else(|e| panic!("{what}: {e}"));
            let mut plain = shape.clone();
            plain.soup.creases.clear();
            plain.soup.corners.clear();
            let (untagged, ..) = library(&plain, kind, levels, false);
            assert!(
                compare_points(&pos, &untagged, 1e-9, Some(shape.soup.scale())).is_err(),
                "{what}: the tags change nothing"
            );
        }
        run("1", &p("1.obj"), &p("again.obj"));
        let a = testdata::load_obj(Path::new(&p("2.obj"))).expect("two");
        let b = testdata::load_obj(Path::new(&p("again.obj"))).expect("again");
        compare_meshes(&a.soup, &b.soup, 1e-12).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}
