//! OFF and PLY reading, writing and bad files.

use krpa_mesh::formats::{parse_off, parse_ply, write_off, write_ply};
use krpa_mesh::obj::read_obj;
use krpa_mesh::{FileErrorKind, MeshError};

use krpa_testkit::data::data_path;

fn kind(e: MeshError) -> FileErrorKind {
    match e {
        MeshError::File { kind, .. } => kind,
        other => panic!("expected a file error, got {other}"),
    }
}

/// Bigguy (tests/data/meshes) written as OFF, ASCII PLY and binary PLY reads back exactly.
#[test]
fn off_and_ply_round_trip_a_production_mesh() {
    let d = read_obj(data_path("meshes/Bigguy.obj")).unwrap();
    let mut off = Vec::new();
    write_off(&mut off, &d).unwrap();
    let back = parse_off(&off, "b.off").unwrap();
    assert_eq!(
        (&back.positions, &back.face_sizes, &back.face_vertices),
        (&d.positions, &d.face_sizes, &d.face_vertices)
    );
    for binary in [false, true] {
        let mut ply = Vec::new();
        write_ply(&mut ply, &d, binary).unwrap();
        let back = parse_ply(&ply, "b.ply").unwrap();
        assert_eq!(
            (&back.positions, &back.face_sizes, &back.face_vertices),
            (&d.positions, &d.face_sizes, &d.face_vertices)
        );
    }
}

const PLY_HEAD: &str = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

#[test]
fn bad_off_empty_and_header() {
    assert_eq!(
        kind(parse_off(b"", "e.off").unwrap_err()),
        FileErrorKind::Empty
    );
    assert!(matches!(
        kind(parse_off(b"PLY 1 2 3", "e.off").unwrap_err()),
        FileErrorKind::BadHeader { .. }
    ));
    assert!(matches!(
        kind(parse_off(b"OFF x 1 0", "e.off").unwrap_err()),
        FileErrorKind::BadHeader { .. }
    ));
}

#[test]
fn bad_off_absurd_counts() {
    let e = parse_off(b"OFF\n99999999999 1 0\n0 0 0\n", "a.off").unwrap_err();
    assert_eq!(
        kind(e),
        FileErrorKind::CountTooLarge {
            what: "vertex",
            count: 99999999999
        }
    );
    let e = parse_off(b"OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n", "a.off").unwrap_err();
    assert!(matches!(
        kind(e),
        FileErrorKind::CountTooLarge { what: "face", .. }
    ));
}

#[test]
fn bad_off_truncated_non_numeric_nan_index() {
    assert!(matches!(
        kind(parse_off(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1", "t.off").unwrap_err()),
        FileErrorKind::Truncated { .. }
    ));
    assert!(matches!(
        kind(parse_off(b"OFF\n3 1 0\n0 0 0\n1 q 0\n0 1 0\n3 0 1 2", "t.off").unwrap_err()),
        FileErrorKind::NotANumber { .. }
    ));
    assert!(matches!(
        kind(parse_off(b"OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2", "t.off").unwrap_err()),
        FileErrorKind::NonFinite { .. }
    ));
    assert!(matches!(
        kind(parse_off(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3", "t.off").unwrap_err()),
        FileErrorKind::IndexOutOfRange { index: 3, count: 3 }
    ));
    assert!(matches!(
        kind(parse_off(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1", "t.off").unwrap_err()),
        FileErrorKind::FaceTooSmall { size: 2 }
    ));
    assert_eq!(
        kind(parse_off(b"OFF\n\xff\xfe", "g.off").unwrap_err()),
        FileErrorKind::NotUtf8
    );
}

#[test]
fn bad_ply_classes() {
    // Truncated payload.
    let t = format!("{PLY_HEAD}0 0 0\n1 0 0\n");
    assert!(matches!(
        kind(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        FileErrorKind::Ply { .. } | FileErrorKind::CountTooLarge { .. }
    ));
    // Non-numeric.
    let t = format!("{PLY_HEAD}0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n");
    assert!(matches!(
        kind(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        FileErrorKind::Ply { .. }
    ));
    // NaN.
    let t = format!("{PLY_HEAD}0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
    assert!(matches!(
        kind(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        FileErrorKind::NonFinite { .. } | FileErrorKind::Ply { .. }
    ));
    // Index out of range.
    let t = format!("{PLY_HEAD}0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
    assert_eq!(
        kind(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        FileErrorKind::IndexOutOfRange { index: 5, count: 3 }
    );
    // Absurd counts.
    let t = PLY_HEAD.replace("element vertex 3", "element vertex 4000000000");
    assert!(matches!(
        kind(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        FileErrorKind::CountTooLarge { what: "vertex", .. }
    ));
    // Empty and garbage.
    assert!(matches!(
        kind(parse_ply(b"", "t.ply").unwrap_err()),
        FileErrorKind::Ply { .. }
    ));
    let mut g = Vec::new();
    let mut x: u32 = 7;
    for _ in 0..2048 {
        x = x.wrapping_mul(1664525).wrapping_add(1013904223);
        g.push((x >> 24) as u8);
    }
    assert!(parse_ply(&g, "g.ply").is_err());
    let mut h = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
    h.extend_from_slice(&g[..40]);
    assert!(parse_ply(&h, "g.ply").is_err());
}
