//! `krpa convert` and `krpa triangulate` keep OBJ's per-face attributes where the output
//! can hold them: groups, objects, materials and smoothing groups per face, and the
//! face-varying `vt` / `vn` indices of every corner. Each triangle's source polygon is
//! found here from the vertices alone (the one input face holding all three), not from the
//! library's own face map.

use krpa_mesh::obj::{FaceAttributes, ObjData, parse_obj, read_obj};
use krpa_testkit::{MeshSoup, data::data_path, shapes};
use std::process::Command;

/// The names in force at face `f`: object, group, material, smoothing group.
fn at(a: &FaceAttributes, f: usize) -> (Option<&str>, Option<&str>, Option<&str>, u32) {
    fn name<'a>(names: &'a [String], per_face: &[Option<u32>], f: usize) -> Option<&'a str> {
        per_face
            .get(f)
            .copied()
            .flatten()
            .map(|i| names[i as usize].as_str())
    }
    (
        name(&a.objects, &a.face_objects, f),
        name(&a.groups, &a.face_groups, f),
        name(&a.materials, &a.face_materials, f),
        a.face_smoothing.get(f).copied().unwrap_or(0),
    )
}

/// `soup` as OBJ text: an object, groups and materials changing from face to face, one
/// `vt` per corner (every edge a UV seam) and one `vn` per face.
fn obj_text(soup: &MeshSoup) -> String {
    let mut t = String::from("mtllib shapes.mtl\no thing\n");
    for p in &soup.positions {
        t += &format!("v {} {} {}\n", p[0], p[1], p[2]);
    }
    let mut vt = 0;
    for f in 0..soup.face_sizes.len() {
        t += &format!("vn 0 0 {}\n", f + 1);
        for (k, _) in soup.face(f).iter().enumerate() {
            t += &format!("vt {} {}\n", f, k as f64 / 8.0);
        }
    }
    for f in 0..soup.face_sizes.len() {
        if f % 3 == 0 {
            t += &format!("g part{}\n", f / 3);
        }
        t += if f % 2 == 0 {
            "usemtl red\ns 1\n"
        } else {
            "usemtl blue\ns off\n"
        };
        t += "f";
        for v in soup.face(f) {
            vt += 1;
            t += &format!(" {}/{}/{}", v + 1, vt, f + 1);
        }
        t += "\n";
    }
    t
}

fn krpa(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_krpa"))
        .args(args)
        .output()
        .expect("run krpa")
}

fn corners(d: &ObjData, f: usize) -> std::ops::Range<usize> {
    let start: usize = d.face_sizes[..f].iter().map(|&n| n as usize).sum();
    start..start + d.face_sizes[f] as usize
}

/// Checks that every triangle of `t` carries the attributes, UVs and normals of the one
/// face of `d` holding its three vertices; returns the number of triangles checked.
fn check_triangles(d: &ObjData, t: &ObjData, what: &str) -> usize {
    assert!(t.face_sizes.iter().all(|&n| n == 3), "{what}: triangles");
    let expected: usize = d.face_sizes.iter().map(|&n| n as usize - 2).sum();
    assert_eq!(
        t.face_sizes.len(),
        expected,
        "{what}: n - 2 triangles per face"
    );
    assert_eq!(t.positions, d.positions, "{what}: positions kept");
    // Faces by vertex, to find a triangle's polygon.
    let mut faces_of = vec![Vec::new(); d.positions.len()];
    for f in 0..d.face_sizes.len() {
        for c in corners(d, f) {
            faces_of[d.face_vertices[c] as usize].push(f);
        }
    }
    let value = |data: &ObjData, c: usize| {
        (
            data.face_texcoords
                .as_ref()
                .map(|i| data.texcoords[i[c] as usize]),
            data.face_normals
                .as_ref()
                .map(|i| data.normals[i[c] as usize]),
        )
    };
    for k in 0..t.face_sizes.len() {
        let tri = corners(t, k);
        let vs: Vec<u32> = t.face_vertices[tri.clone()].to_vec();
        let holds = |f: usize| {
            vs.iter()
                .all(|v| corners(d, f).any(|c| d.face_vertices[c] == *v))
        };
        let mut srcs: Vec<usize> = faces_of[vs[0] as usize]
            .iter()
            .copied()
            .filter(|&f| holds(f))
            .collect();
        srcs.dedup();
        assert_eq!(srcs.len(), 1, "{what}: triangle {k} lies in one polygon");
        let s = srcs[0];
        assert_eq!(
            at(&t.attributes, k),
            at(&d.attributes, s),
            "{what}: triangle {k}"
        );
        for c in tri {
            let v = t.face_vertices[c];
            let src = corners(d, s).find(|&sc| d.face_vertices[sc] == v).unwrap();
            assert_eq!(
                value(t, c),
                value(d, src),
                "{what}: triangle {k}, vertex {v}"
            );
        }
    }
    // The `vt` and `vn` lists are kept whole (indices, not copies per corner).
    assert_eq!(t.texcoords, d.texcoords, "{what}: vt list");
    assert_eq!(t.normals, d.normals, "{what}: vn list");
    t.face_sizes.len()
}

#[test]
fn convert_obj_to_obj_keeps_face_attributes_and_fvar_indices() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut cases = 0;
    for (name, soup) in [("cube", shapes::cube()), ("prism", shapes::prism(7))] {
        let text = obj_text(&soup);
        let input = dir.path().join(format!("{name}.obj"));
        std::fs::write(&input, &text).unwrap();
        let output = dir.path().join(format!("{name}-out.obj"));
        let r = krpa(&["convert", input.to_str().unwrap(), output.to_str().unwrap()]);
        assert_eq!(
            r.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&r.stderr)
        );
        let d = parse_obj(&text).unwrap();
        let back = read_obj(&output).unwrap();
        assert!(back.same_content(&d), "{name}: OBJ to OBJ keeps everything");
        cases += 1;
    }
    // Formats without groups say so.
    let input = dir.path().join("cube.obj");
    let r = krpa(&[
        "convert",
        input.to_str().unwrap(),
        dir.path().join("c.ply").to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(0));
    assert!(
        String::from_utf8_lossy(&r.stderr)
            .contains("groups, objects, materials and smoothing groups"),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    assert_eq!(cases, 2);
}

#[test]
fn triangulate_gives_each_triangle_its_polygons_attributes_and_fvar_indices() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut triangles = 0;
    let mut inputs: Vec<(String, ObjData, std::path::PathBuf)> = Vec::new();
    for (name, soup) in [
        ("cube", shapes::cube()),
        ("prism", shapes::prism(7)),
        ("pyramid", shapes::pyramid(9)),
        ("grid", shapes::grid(3, 4)),
    ] {
        let text = obj_text(&soup);
        let input = dir.path().join(format!("{name}.obj"));
        std::fs::write(&input, &text).unwrap();
        inputs.push((name.to_string(), parse_obj(&text).unwrap(), input));
    }
    // A production mesh with real UV seams (tests/data/meshes-uv), quads throughout.
    let uv = data_path("meshes-uv/Bigguy.obj");
    inputs.push(("Bigguy".to_string(), read_obj(&uv).unwrap(), uv));
    for (name, d, input) in &inputs {
        for ears in [false, true] {
            let output = dir.path().join(format!("{name}-{ears}-tri.obj"));
            let mut args = vec![
                "triangulate",
                input.to_str().unwrap(),
                output.to_str().unwrap(),
            ];
            if ears {
                args.push("--ears");
            }
            let r = krpa(&args);
            assert_eq!(
                r.status.code(),
                Some(0),
                "{}",
                String::from_utf8_lossy(&r.stderr)
            );
            let t = read_obj(&output).unwrap();
            triangles += check_triangles(d, &t, &format!("{name}, ears {ears}"));
        }
    }
    assert!(triangles > 5000, "{triangles} triangles checked");
}
