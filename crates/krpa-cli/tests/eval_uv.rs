//! `krpa eval` with texture coordinates: `--grid K` writes the face-varying UVs as `vt`
//! (`f v/vt/vn`), `--at` lines gain `uv` (and `uv_du`, `uv_dv` with `--derivatives`), both
//! equal to the library's `FaceVaryingSurface` under `--fvar-mode` or the file's tag.

use std::path::Path;
use std::process::{Command, Output};

use krpa_mesh::obj::{ObjData, parse_obj};
use krpa_scheme::{FVarLinearInterpolation as Mode, Options, SchemeKind};
use krpa_subdiv::{FVarChannel, FaceVaryingSurface, TopologyDescriptor};

fn krpa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
        .args(args)
        .output()
        .expect("run krpa")
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p.display().to_string()
}

/// The cube unfolded as a cross (14 UVs): seams along the cut edges.
const CUBE_UV: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
vt 0.25 0\nvt 0.5 0\nvt 0 0.25\nvt 0.25 0.25\nvt 0.5 0.25\nvt 0.75 0.25\nvt 1 0.25\n\
vt 0 0.5\nvt 0.25 0.5\nvt 0.5 0.5\nvt 0.75 0.5\nvt 1 0.5\nvt 0.25 0.75\nvt 0.5 0.75\n\
f 1/1 4/2 3/5 2/4\nf 5/9 6/10 7/14 8/13\nf 1/3 2/4 6/9 5/8\nf 2/4 3/5 7/10 6/9\n\
f 3/5 4/6 8/11 7/10\nf 4/6 1/7 5/12 8/11\n";

/// The library's face-varying surface of `text` under `mode` (the CLI's defaults:
/// Catmull-Clark, edge-only boundaries).
fn library(text: &str, mode: Mode) -> (ObjData, FaceVaryingSurface) {
    let data = parse_obj(text).unwrap();
    let d = TopologyDescriptor::new(data.positions.len(), &data.face_sizes, &data.face_vertices);
    let c = FVarChannel::new(data.texcoords.len(), data.face_texcoords.clone().unwrap()).unwrap();
    let s = FaceVaryingSurface::from_uvs(
        SchemeKind::CatmullClark,
        Options::default(),
        &d,
        &c,
        mode,
        &data.texcoords,
    )
    .unwrap();
    (data, s)
}

#[test]
fn grid_writes_the_face_varying_uvs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cube = write(dir.path(), "cube.obj", CUBE_UV);
    let out = dir.path().join("grid.obj");
    for (flag, mode) in [
        ("none", Mode::None),
        ("corners-plus1", Mode::CornersPlus1),
        ("all", Mode::All),
    ] {
        let o = krpa(&[
            "eval",
            "--grid",
            "4",
            "--fvar-mode",
            flag,
            &cube,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = std::fs::read_to_string(&out).unwrap();
        let got = parse_obj(&text).unwrap();
        assert_eq!(got.texcoords.len(), 6 * 16);
        assert_eq!(
            got.face_texcoords.as_deref(),
            Some(got.face_vertices.as_slice())
        );
        let (_, s) = library(CUBE_UV, mode);
        let mut k = 0;
        for f in 0..6 {
            for p in s.evaluate_grid(f, 4).unwrap() {
                let t = got.texcoords[k];
                assert!(
                    (t[0] - p.position[0]).abs() < 1e-12 && (t[1] - p.position[1]).abs() < 1e-12,
                    "{flag} face {f}: {t:?} vs {:?}",
                    p.position
                );
                k += 1;
            }
        }
    }
    // The modes differ: at a corner of the cross (a UV with one face) mode none moves it
    // inside, corners-plus1 keeps it.
    let run = |flag: &str| {
        let o = krpa(&[
            "eval",
            "--grid",
            "2",
            "--fvar-mode",
            flag,
            &cube,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success());
        parse_obj(&std::fs::read_to_string(&out).unwrap())
            .unwrap()
            .texcoords[0]
    };
    let near = |p: [f64; 2]| (p[0] - 0.25).abs() < 1e-14 && p[1].abs() < 1e-14;
    assert!(near(run("corners-plus1")));
    assert!(!near(run("none")));
}

#[test]
fn the_file_tag_chooses_the_mode_and_no_vt_means_no_uvs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let tagged = format!("{CUBE_UV}t facevaryinginterpolateboundary 1/0/0 4\n");
    let cube = write(dir.path(), "cube.obj", &tagged);
    let out = dir.path().join("grid.obj");
    let o = krpa(&["eval", "--grid", "3", &cube, "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let got = parse_obj(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let (_, s) = library(CUBE_UV, Mode::Boundaries);
    let p = s.evaluate_grid(2, 3).unwrap()[4].position;
    let t = got.texcoords[2 * 9 + 4];
    assert!((t[0] - p[0]).abs() < 1e-12 && (t[1] - p[1]).abs() < 1e-12);
    // Without vt: no texture coordinates in the output.
    let plain: String = CUBE_UV
        .lines()
        .filter(|l| !l.starts_with("vt"))
        .map(|l| {
            if l.starts_with("f ") {
                let c: Vec<&str> = l
                    .split_whitespace()
                    .skip(1)
                    .map(|c| c.split('/').next().unwrap())
                    .collect();
                format!("f {}\n", c.join(" "))
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let plain = write(dir.path(), "plain.obj", &plain);
    let o = krpa(&["eval", "--grid", "3", &plain, "-o", out.to_str().unwrap()]);
    assert!(o.status.success());
    let got = parse_obj(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert!(got.texcoords.is_empty() && got.face_texcoords.is_none());
    let at = write(dir.path(), "at.txt", "0 0.5 0.5\n");
    let json = dir.path().join("at.jsonl");
    let o = krpa(&["eval", "--at", &at, &plain, "-o", json.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(!std::fs::read_to_string(&json).unwrap().contains("\"uv\""));
}

#[test]
fn at_lines_gain_uv() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cube = write(dir.path(), "cube.obj", CUBE_UV);
    let at = write(dir.path(), "at.txt", "0 0.5 0.5\n3 0.25 0.75\n5 1 0\n");
    let out = dir.path().join("at.jsonl");
    let o = krpa(&[
        "eval",
        "--at",
        &at,
        "--derivatives",
        "--fvar-mode",
        "corners-only",
        &cube,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, s) = library(CUBE_UV, Mode::CornersOnly);
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    for l in &lines {
        let (f, u, v) = (
            l["face"].as_u64().unwrap() as usize,
            l["u"].as_f64().unwrap(),
            l["v"].as_f64().unwrap(),
        );
        let p = s.evaluate(f, u, v).unwrap();
        for (key, want) in [("uv", p.position), ("uv_du", p.du), ("uv_dv", p.dv)] {
            let got = l[key].as_array().unwrap();
            assert_eq!(got.len(), 2, "{key}");
            for c in 0..2 {
                assert!(
                    (got[c].as_f64().unwrap() - want[c]).abs() < 1e-12,
                    "{key} {l}"
                );
            }
        }
    }
    // A bad vt index is bad input naming the file.
    let bad = write(
        dir.path(),
        "bad.obj",
        &CUBE_UV.replace("f 1/1 4/2", "f 1/99 4/2"),
    );
    let o = krpa(&["eval", "--at", &at, &bad, "-o", out.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}
