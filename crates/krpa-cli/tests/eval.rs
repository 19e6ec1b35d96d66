//! `krpa eval` and `krpa tessellate` end to end: outputs agree with the library's
//! `LimitSurface`, bad (face, u, v) and holes are bad input (3), unbuilt schemes exit 4.

use std::path::Path;
use std::process::{Command, Output};

fn krpa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
        .args(args)
        .output()
        .expect("run krpa")
}

const CUBE: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nt hole 1/0/0 5\n";

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p.display().to_string()
}

#[test]
fn grid_writes_one_block_per_face_and_skips_holes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cube = write(dir.path(), "cube.obj", CUBE);
    let out = dir.path().join("grid.obj");
    let o = krpa(&["eval", "--grid", "5", &cube, "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let v = text.lines().filter(|l| l.starts_with("v ")).count();
    let f = text.lines().filter(|l| l.starts_with("f ")).count();
    // Five faces (face 5 is a hole), 25 vertices and 16 grid quads each.
    assert_eq!((v, f), (5 * 25, 5 * 16));
    // The first vertex is face 0 at (0, 0): the limit of cube corner 0, pulled inside
    // (every coordinate in (0, 1/2)).
    let first: Vec<f64> = text
        .lines()
        .find(|l| l.starts_with("v "))
        .unwrap()
        .split_whitespace()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    assert!(first.iter().all(|&x| x > 0.0 && x < 0.5), "{first:?}");
}

/// A pentagon surrounded by five quads: `--grid K` writes one K x K block per sub-face of
/// the pentagon in corner order (Bfr's layout), so the pentagon gives 5 blocks, and the
/// last point of every pentagon block is the face's centre.
#[test]
fn grid_writes_one_block_per_subface_of_an_ngon() {
    let mut obj = String::new();
    for k in 0..5 {
        let a = k as f64 * std::f64::consts::TAU / 5.0;
        obj.push_str(&format!("v {} {} 0\n", a.cos(), a.sin()));
    }
    for k in 0..5 {
        let a = k as f64 * std::f64::consts::TAU / 5.0;
        obj.push_str(&format!("v {} {} 0.3\n", 2.0 * a.cos(), 2.0 * a.sin()));
    }
    obj.push_str("f 1 2 3 4 5\n");
    for k in 0..5 {
        let (a, b) = (k + 1, (k + 1) % 5 + 1);
        obj.push_str(&format!("f {b} {a} {} {}\n", a + 5, b + 5));
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let input = write(dir.path(), "pent.obj", &obj);
    let out = dir.path().join("grid.obj");
    let o = krpa(&["eval", "--grid", "3", &input, "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let vs: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| l.starts_with("v "))
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|x| x.parse().unwrap())
                .collect()
        })
        .collect();
    let f = text.lines().filter(|l| l.starts_with("f ")).count();
    // 5 sub-faces of the pentagon + 5 quads, 9 vertices and 4 grid quads each.
    assert_eq!((vs.len(), f), (10 * 9, 10 * 4));
    for sub in 1..5 {
        let (a, b) = (&vs[8], &vs[sub * 9 + 8]);
        assert!((0..3).all(|k| (a[k] - b[k]).abs() < 1e-9), "{a:?} {b:?}");
    }
    // The centre of a symmetric pentagon cap is on the axis.
    assert!(
        vs[8][0].abs() < 1e-9 && vs[8][1].abs() < 1e-9,
        "{:?}",
        vs[8]
    );
}

#[test]
fn at_writes_json_lines_and_rejects_bad_samples() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cube = write(dir.path(), "cube.obj", CUBE);
    let at = write(dir.path(), "at.txt", "# face u v\n0 0.5 0.5\n3 0.25 0.75\n");
    let out = dir.path().join("at.jsonl");
    let o = krpa(&[
        "eval",
        "--at",
        &at,
        "--derivatives",
        &cube,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[1]["face"], 3);
    for key in ["position", "du", "dv", "duu", "duv", "dvv"] {
        assert_eq!(lines[0][key].as_array().unwrap().len(), 3, "{key}");
    }
    // The centre of the bottom face (z = 0, normal -z) by symmetry lies at x = y = 0.5.
    let p = &lines[0]["position"];
    assert!(
        (p[0].as_f64().unwrap() - 0.5).abs() < 1e-14
            && (p[1].as_f64().unwrap() - 0.5).abs() < 1e-14
    );
    for (bad, what) in [
        ("9 0.5 0.5\n", "face 9"),
        ("0 1.5 0.5\n", "outside"),
        ("5 0.5 0.5\n", "hole"),
        ("0 x 0.5\n", "expected"),
    ] {
        let at = write(dir.path(), "bad.txt", bad);
        let o = krpa(&["eval", "--at", &at, &cube, "-o", out.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(3), "{bad}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(what),
            "{bad}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    // Loop needs triangles: the cube's quads are bad input; bilinear is not built (4).
    let o = krpa(&[
        "eval",
        "--scheme",
        "loop",
        "--grid",
        "3",
        &cube,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3));
    let o = krpa(&[
        "eval",
        "--scheme",
        "bilinear",
        "--grid",
        "3",
        &cube,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(4));
    let o = krpa(&["eval", &cube, "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn tessellate_is_watertight() {
    let dir = tempfile::tempdir().expect("tempdir");
    let closed = CUBE.replace("t hole 1/0/0 5\n", "");
    let cube = write(dir.path(), "cube.obj", &closed);
    let out = dir.path().join("t.obj");
    for args in [vec!["--rate", "4"], vec!["--tolerance", "0.01"]] {
        let mut a = vec!["tessellate"];
        a.extend(args.iter().copied());
        a.extend([cube.as_str(), "-o", out.to_str().unwrap()]);
        let o = krpa(&a);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let info = krpa(&["info", "--json", out.to_str().unwrap()]);
        let j: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
        assert_eq!(j["euler_characteristic"], 2, "{j}");
    }
    let o = krpa(&[
        "tessellate",
        "--tolerance",
        "0",
        &cube,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3));
}

/// `krpa tessellate` writes the format of the output's extension: the same 6 x 3 x 3 quads
/// of the closed cube at rate 3 in OBJ, OFF and PLY, as 2 triangles each in STL and glTF
/// (read back by `krpa info` and by the gltf crate); an unknown extension is bad input
/// before any work.
#[test]
fn tessellate_chooses_the_format_by_extension() {
    let dir = tempfile::tempdir().expect("tempdir");
    let closed = CUBE.replace("t hole 1/0/0 5\n", "");
    let cube = write(dir.path(), "cube.obj", &closed);
    let quads = 6 * 3 * 3;
    for ext in ["obj", "off", "ply", "stl", "gltf", "glb"] {
        let out = dir.path().join(format!("t.{ext}"));
        let o = krpa(&[
            "tessellate",
            "--rate",
            "3",
            &cube,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(
            o.status.success(),
            "{ext}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let bytes = std::fs::read(&out).expect("output");
        match ext {
            "gltf" | "glb" => {
                let doc = gltf::Gltf::from_slice(&bytes).expect("glTF re-read");
                let prim = doc.meshes().next().unwrap().primitives().next().unwrap();
                assert_eq!(prim.indices().unwrap().count(), 3 * 2 * quads, "{ext}");
                assert!(prim.get(&gltf::Semantic::Normals).is_some(), "{ext}");
                if ext == "glb" {
                    assert_eq!(&bytes[..4], b"glTF");
                } else {
                    assert_eq!(bytes[0], b'{');
                }
            }
            _ => {
                let info = krpa(&["info", "--json", out.to_str().unwrap()]);
                assert!(info.status.success(), "{ext}");
                let j: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
                assert_eq!(j["format"], ext, "{j}");
                let faces = if ext == "stl" { 2 * quads } else { quads };
                assert_eq!(j["faces"], faces, "{ext}: {j}");
                assert_eq!(j["euler_characteristic"], 2, "{ext}: {j}");
            }
        }
    }
    let bad = dir.path().join("t.xyz");
    let o = krpa(&[
        "tessellate",
        "--rate",
        "3",
        &cube,
        "-o",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown mesh format"));
    // Off a terminal no progress is drawn: a successful run leaves stderr empty.
    let out = dir.path().join("t.ply");
    let o = krpa(&[
        "tessellate",
        "--rate",
        "3",
        &cube,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(
        o.status.success() && o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

const OCTAHEDRON: &str = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n\
f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";

/// Loop: `--grid K` writes Bfr's triangle grid per face (the points i + j <= K - 1 in rows
/// of increasing j, (K - 1)^2 triangles), equal to the library; `--at` takes barycentric
/// (u, v) and refuses u + v > 1; `tessellate --scheme loop` is a closed triangle mesh with
/// the octahedron's Euler characteristic.
#[test]
fn loop_grid_at_and_tessellate() {
    use krpa_scheme::{Options, SchemeKind};
    use krpa_subdiv::{LimitSurface, TopologyDescriptor};
    let dir = tempfile::tempdir().expect("tempdir");
    let oct = write(dir.path(), "oct.obj", OCTAHEDRON);
    let out = dir.path().join("grid.obj");
    let o = krpa(&[
        "eval",
        "--scheme",
        "loop",
        "--grid",
        "5",
        &oct,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let verts: Vec<[f64; 3]> = text
        .lines()
        .filter(|l| l.starts_with("v "))
        .map(|l| {
            let x: Vec<f64> = l
                .split_whitespace()
                .skip(1)
                .map(|x| x.parse().unwrap())
                .collect();
            [x[0], x[1], x[2]]
        })
        .collect();
    let f = text.lines().filter(|l| l.starts_with("f ")).count();
    assert_eq!((verts.len(), f), (8 * 15, 8 * 16));
    let fv: Vec<u32> = vec![
        0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5,
    ];
    let p = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    let d = TopologyDescriptor::new(6, &[3; 8], &fv);
    let s = LimitSurface::new(SchemeKind::Loop, Options::default(), &d, &p).unwrap();
    // Face 2, block 2: point (i, j) = (1, 2) at index 2 * 15 + 5 + 4 + 1.
    let q = s.evaluate(2, 0.25, 0.5).unwrap().position;
    let w = verts[2 * 15 + 10];
    assert!((0..3).all(|k| (q[k] - w[k]).abs() < 1e-12), "{q:?} {w:?}");
    // --at.
    let at = write(dir.path(), "at.txt", "2 0.25 0.5\n");
    let json = dir.path().join("at.jsonl");
    let o = krpa(&[
        "eval",
        "--scheme",
        "loop",
        "--at",
        &at,
        &oct,
        "-o",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let line = std::fs::read_to_string(&json).unwrap();
    assert!(line.contains(&format!("{:?}", q[0])), "{line}");
    let bad = write(dir.path(), "bad.txt", "2 0.75 0.5\n");
    let o = krpa(&[
        "eval",
        "--scheme",
        "loop",
        "--at",
        &bad,
        &oct,
        "-o",
        json.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3));
    // tessellate.
    let tess = dir.path().join("tess.obj");
    let o = krpa(&[
        "tessellate",
        "--scheme",
        "loop",
        "--rate",
        "4",
        &oct,
        "-o",
        tess.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&tess).unwrap();
    let v = text.lines().filter(|l| l.starts_with("v ")).count();
    let f = text.lines().filter(|l| l.starts_with("f ")).count();
    // 6 corners + 12 edges x 3 + 8 faces x 3 interior; 8 x 16 triangles; E = 3 F / 2.
    assert_eq!((v, f), (6 + 36 + 24, 128));
    assert_eq!(v as i64 - 3 * f as i64 / 2 + f as i64, 2);
}

/// `krpa tessellate --tolerance T` on a Catmull-Clark quad mesh takes one rate per base
/// edge: a box four times longer than wide gets more segments on its long edges, so its
/// side faces are stitched with triangles, and the output stays a closed mesh with Euler
/// characteristic 2; a smaller tolerance gives more vertices.
#[test]
fn tessellate_tolerance_takes_per_edge_rates() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut obj = String::new();
    for i in 0..8 {
        let (x, y, z) = (4 * (i & 1), (i >> 1) & 1, (i >> 2) & 1);
        obj.push_str(&format!("v {x} {y} {z}\n"));
    }
    obj.push_str("f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n");
    let bx = write(dir.path(), "box.obj", &obj);
    let mut verts = Vec::new();
    for tol in ["0.02", "0.005"] {
        let out = dir.path().join(format!("t{tol}.obj"));
        let o = krpa(&[
            "tessellate",
            "--tolerance",
            tol,
            &bx,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = std::fs::read_to_string(&out).unwrap();
        let tris = text
            .lines()
            .filter(|l| l.starts_with("f ") && l.split_whitespace().count() == 4)
            .count();
        assert!(tris > 0, "tolerance {tol}: no stitched triangles");
        let info = krpa(&["info", "--json", out.to_str().unwrap()]);
        let j: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
        assert_eq!(j["euler_characteristic"], 2, "{j}");
        verts.push(text.lines().filter(|l| l.starts_with("v ")).count());
    }
    assert!(verts[1] > verts[0], "{verts:?}");
}
