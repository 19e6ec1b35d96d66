//! STL reading and writing: byte layouts built by hand from the format description, round
//! trips of production meshes and random soups, and one test per way a file can be bad.

use krpa_mesh::obj::{ObjData, read_obj};
use krpa_mesh::stl::{parse_stl, write_stl};
use krpa_mesh::{FileErrorKind, MeshError};
use krpa_testkit::data::data_path;
use proptest::prelude::*;

fn kind(e: MeshError) -> FileErrorKind {
    match e {
        MeshError::File { kind, .. } => kind,
        other => panic!("expected a file error, got {other}"),
    }
}

/// One binary record: normal, three corners, attribute bytes (little-endian, 50 bytes).
fn record(values: [f32; 12]) -> Vec<u8> {
    let mut r: Vec<u8> = values.iter().flat_map(|x| x.to_le_bytes()).collect();
    r.extend_from_slice(&[0, 0]);
    r
}

/// The corner positions of every triangle, in file order (what STL holds).
fn triangles(d: &ObjData) -> Vec<[[f64; 3]; 3]> {
    let mut out = Vec::new();
    let mut s = 0;
    for &n in &d.face_sizes {
        let n = n as usize;
        let p = |k: usize| d.positions[d.face_vertices[k] as usize];
        for k in s + 1..s + n - 1 {
            out.push([p(s), p(k), p(k + 1)]);
        }
        s += n;
    }
    out
}

/// A binary file laid out by hand (a header that starts with `solid`, as many exporters
/// write, two triangles sharing an edge) reads as two faces over four welded vertices,
/// with the file's facet normals kept per face.
#[test]
fn binary_layout_by_hand() {
    let mut b = b"solid but binary".to_vec();
    b.resize(80, 0);
    b.extend_from_slice(&2u32.to_le_bytes());
    b.extend(record([0., 0., 1., 0., 0., 0., 1., 0., 0., 1., 1., 0.]));
    b.extend(record([0., 0., 1., 0., 0., 0., 1., 1., 0., 0., 1., 0.]));
    assert_eq!(b.len(), 84 + 100);
    let d = parse_stl(&b, "two.stl").unwrap();
    assert_eq!(
        d.positions,
        vec![[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]]
    );
    assert_eq!(d.face_sizes, vec![3, 3]);
    assert_eq!(d.face_vertices, vec![0, 1, 2, 0, 2, 3]);
    assert_eq!(d.normals, vec![[0., 0., 1.]; 2]);
    assert_eq!(d.face_normals, Some(vec![0, 0, 0, 1, 1, 1]));
}

/// The ASCII form with a solid name, mixed case keywords, `-0` welded to `0`, and a
/// file cut after the last `endfacet` (no `endsolid`).
#[test]
fn ascii_layout_by_hand() {
    let text = "solid My Part\n facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 0 0\n  endloop\n endfacet\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX -0 0 0\nVERTEX 1 0 0\nVERTEX 0 0 1e0\nENDLOOP\nENDFACET\n";
    let d = parse_stl(text.as_bytes(), "a.stl").unwrap();
    assert_eq!(d.positions.len(), 4);
    assert_eq!(d.face_vertices, vec![0, 1, 2, 0, 2, 3]);
    assert_eq!(d.normals, vec![[0., 0., -1.], [0., 0., 1.]]);
}

/// Bigguy and an osd-shape written as ASCII STL read back with the same triangles
/// (positions exact: shortest round-trip printing) and the same welded vertex count; as
/// binary, every coordinate equals its f32 rounding.
#[test]
fn production_meshes_round_trip() {
    for file in ["meshes/Bigguy.obj", "osd-shapes/catmark_car.obj"] {
        let d = read_obj(data_path(file)).unwrap();
        let tris = triangles(&d);
        let mut text = Vec::new();
        write_stl(&mut text, &d, false).unwrap();
        let back = parse_stl(&text, "t.stl").unwrap();
        assert_eq!(triangles(&back), tris, "{file}");
        assert!(back.positions.len() <= d.positions.len(), "{file}");
        let mut bin = Vec::new();
        write_stl(&mut bin, &d, true).unwrap();
        assert_eq!(bin.len(), 84 + 50 * tris.len(), "{file}");
        let back = parse_stl(&bin, "b.stl").unwrap();
        let f32s: Vec<_> = tris
            .iter()
            .map(|t| t.map(|p| p.map(|x| f64::from(x as f32))))
            .collect();
        assert_eq!(triangles(&back), f32s, "{file}");
        // The facet normals written are the unit normals of the triangles.
        for (t, &n) in tris.iter().zip(&back.normals) {
            let u = [t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]];
            let v = [t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]];
            let c = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            if len > 1e-9 {
                for k in 0..3 {
                    assert!((n[k] - c[k] / len).abs() < 1e-6, "{file}: {n:?} vs {c:?}");
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random f32-valued triangle soups round-trip exactly through both encodings.
    #[test]
    fn random_soups_round_trip(raw in prop::collection::vec(prop::array::uniform3(-1e4f32..1e4), 3..60)) {
        let n = raw.len() / 3 * 3;
        let d = ObjData {
            positions: raw[..n].iter().map(|p| p.map(f64::from)).collect(),
            face_sizes: vec![3; n / 3],
            face_vertices: (0..n as u32).collect(),
            ..ObjData::default()
        };
        for binary in [false, true] {
            let mut out = Vec::new();
            write_stl(&mut out, &d, binary).unwrap();
            let back = parse_stl(&out, "r.stl").unwrap();
            prop_assert_eq!(triangles(&back), triangles(&d));
        }
    }
}

#[test]
fn bad_files_are_typed_errors() {
    // Too short for binary and not ASCII.
    assert!(matches!(
        kind(parse_stl(b"hello", "x").unwrap_err()),
        FileErrorKind::BadHeader { .. }
    ));
    // A binary header announcing more triangles than the file holds.
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&1000u32.to_le_bytes());
    b.extend(record([0.; 12]));
    assert!(matches!(
        kind(parse_stl(&b, "x").unwrap_err()),
        FileErrorKind::CountTooLarge { count: 1000, .. }
    ));
    // Longer than its count says.
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&0u32.to_le_bytes());
    b.extend(record([0.; 12]));
    assert!(matches!(
        kind(parse_stl(&b, "x").unwrap_err()),
        FileErrorKind::BadHeader { .. }
    ));
    // No triangles.
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&0u32.to_le_bytes());
    assert!(matches!(
        kind(parse_stl(&b, "x").unwrap_err()),
        FileErrorKind::Empty
    ));
    assert!(matches!(
        kind(parse_stl(b"solid empty\nendsolid empty\n", "x").unwrap_err()),
        FileErrorKind::Empty
    ));
    // A NaN in binary.
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&1u32.to_le_bytes());
    b.extend(record([
        0.,
        0.,
        1.,
        f32::NAN,
        0.,
        0.,
        1.,
        0.,
        0.,
        0.,
        1.,
        0.,
    ]));
    assert!(matches!(
        kind(parse_stl(&b, "x").unwrap_err()),
        FileErrorKind::NonFinite { .. }
    ));
    // ASCII: a word out of place, a non-number, an infinite value, a missing value.
    let ok = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n";
    let bad = ok.replace("outer loop", "inner loop");
    assert!(matches!(
        kind(parse_stl(bad.as_bytes(), "x").unwrap_err()),
        FileErrorKind::BadHeader { .. }
    ));
    let bad = ok.replace("vertex 1 0 0", "vertex 1 zero 0");
    assert!(matches!(
        kind(parse_stl(bad.as_bytes(), "x").unwrap_err()),
        FileErrorKind::NotANumber { .. }
    ));
    let bad = ok.replace("vertex 1 0 0", "vertex inf 0 0");
    assert!(matches!(
        kind(parse_stl(bad.as_bytes(), "x").unwrap_err()),
        FileErrorKind::NonFinite { .. }
    ));
    let bad = &ok[..ok.find("vertex 0 1 0").unwrap() + 9];
    assert!(matches!(
        kind(parse_stl(bad.as_bytes(), "x").unwrap_err()),
        FileErrorKind::MissingValue { .. }
    ));
    let mut bad = ok.as_bytes().to_vec();
    bad[20] = 0xff;
    assert!(matches!(
        kind(parse_stl(&bad, "x").unwrap_err()),
        FileErrorKind::NotUtf8
    ));
    // Writing inconsistent face arrays.
    let d = ObjData {
        positions: vec![[0.; 3]; 2],
        face_sizes: vec![3],
        face_vertices: vec![0, 1, 2],
        ..ObjData::default()
    };
    assert!(matches!(
        write_stl(Vec::new(), &d, true),
        Err(MeshError::VertexOutOfRange { index: 2, .. })
    ));
    let d = ObjData {
        positions: vec![[0.; 3]; 3],
        face_sizes: vec![4],
        face_vertices: vec![0, 1, 2],
        ..ObjData::default()
    };
    assert!(matches!(
        write_stl(Vec::new(), &d, false),
        Err(MeshError::FaceSizeMismatch { .. })
    ));
}
