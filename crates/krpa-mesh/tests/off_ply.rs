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
        write_ply(
            &mut ply,
            &d,
            if binary {
                krpa_mesh::formats::PlyEncoding::BinaryLittleEndian
            } else {
                krpa_mesh::formats::PlyEncoding::Ascii
            },
        )
        .unwrap();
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

fn file_error(e: MeshError) -> (usize, FileErrorKind) {
    match e {
        MeshError::File { line, kind, .. } => (line, kind),
        other => panic!("expected a file error with a line, got {other}"),
    }
}

fn byte_error(e: MeshError) -> (u64, FileErrorKind) {
    match e {
        MeshError::FileAtByte { offset, kind, .. } => (offset, kind),
        other => panic!("expected a file error with a byte offset, got {other}"),
    }
}

/// Issue 12: PLY errors name the file, the line (header, ASCII) and the reason, instead
/// of a Debug dump of the parser's error at line 0. The header is 9 lines.
#[test]
fn ply_errors_name_file_line_and_reason() {
    let t = format!("{PLY_HEAD}0 0 0\n1 0 0\n");
    assert_eq!(
        file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        (12, FileErrorKind::Truncated { what: "vertices" })
    );
    let t = format!("{PLY_HEAD}0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n");
    let e = parse_ply(t.as_bytes(), "t.ply").unwrap_err();
    assert_eq!(e.to_string(), "t.ply:11: `x` is not a number");
    let t = format!("{PLY_HEAD}0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
    assert_eq!(
        file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        (
            11,
            FileErrorKind::NonFinite {
                token: "NaN".into()
            }
        )
    );
    let t = format!("{PLY_HEAD}0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
    assert_eq!(
        file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        (13, FileErrorKind::IndexOutOfRange { index: 5, count: 3 })
    );
    let t = format!("{PLY_HEAD}0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
    assert_eq!(
        file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        (13, FileErrorKind::FaceTooSmall { size: 2 })
    );
    // Absurd counts: the line of the element.
    let t = PLY_HEAD.replace("element vertex 3", "element vertex 4000000000");
    assert_eq!(
        file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err()),
        (
            3,
            FileErrorKind::CountTooLarge {
                what: "vertex",
                count: 4_000_000_000
            }
        )
    );
    // Header faults, each on its line.
    let t = PLY_HEAD.replace("property float y", "property flaot y");
    let (line, k) = file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err());
    assert_eq!(line, 5);
    assert!(matches!(k, FileErrorKind::BadHeader { reason } if reason.contains("flaot")));
    let t = PLY_HEAD.replace("format ascii 1.0", "format ebcdic 1.0");
    assert_eq!(
        file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err()).0,
        2
    );
    let t = PLY_HEAD.replace("property float z\n", "");
    let (line, k) = file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err());
    assert_eq!(line, 3);
    assert!(matches!(k, FileErrorKind::BadHeader { reason } if reason.contains("x, y, z")));
    let t = PLY_HEAD.replace("end_header\n", "");
    assert!(matches!(
        file_error(parse_ply(t.as_bytes(), "t.ply").unwrap_err()).1,
        FileErrorKind::Truncated { .. }
    ));
    // Empty and garbage.
    assert_eq!(
        file_error(parse_ply(b"", "t.ply").unwrap_err()),
        (0, FileErrorKind::Empty)
    );
    let mut g = Vec::new();
    let mut x: u32 = 7;
    for _ in 0..2048 {
        x = x.wrapping_mul(1664525).wrapping_add(1013904223);
        g.push((x >> 24) as u8);
    }
    assert!(matches!(
        file_error(parse_ply(&g, "g.ply").unwrap_err()),
        (1, FileErrorKind::BadHeader { .. })
    ));
}

/// Binary bodies: errors carry the byte offset of the value being read.
#[test]
fn binary_ply_errors_name_the_byte_offset() {
    let head = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    let h = head.len() as u64;
    let mut body = Vec::new();
    for p in [[0f32, 0., 0.], [1., 0., 0.], [0., 1., 0.]] {
        for x in p {
            body.extend_from_slice(&x.to_le_bytes());
        }
    }
    body.push(3);
    for i in [0i32, 1, 7] {
        body.extend_from_slice(&i.to_le_bytes());
    }
    let file = [&head[..], &body].concat();
    // Index 7 is the third index: after 36 bytes of vertices, the count and two indices.
    assert_eq!(
        byte_error(parse_ply(&file, "b.ply").unwrap_err()),
        (
            h + 36 + 1 + 8,
            FileErrorKind::IndexOutOfRange { index: 7, count: 3 }
        )
    );
    // Cut inside the second vertex's y.
    let cut = &file[..head.len() + 12 + 6];
    assert_eq!(
        byte_error(parse_ply(cut, "b.ply").unwrap_err()),
        (h + 16, FileErrorKind::Truncated { what: "vertices" })
    );
    let e = parse_ply(cut, "b.ply").unwrap_err();
    assert_eq!(
        e.to_string(),
        format!("b.ply: byte {}: file ends while reading vertices", h + 16)
    );
    // A NaN coordinate.
    let mut nan = file.clone();
    nan[head.len() + 4..head.len() + 8].copy_from_slice(&f32::NAN.to_le_bytes());
    assert!(matches!(
        byte_error(parse_ply(&nan, "b.ply").unwrap_err()),
        (o, FileErrorKind::NonFinite { .. }) if o == h + 4
    ));
}

/// A hand-written big-endian file (values from Turk's format description: a cube corner
/// triangle) reads as the same soup as its ASCII form.
#[test]
fn big_endian_ply_reads_like_ascii() {
    let mut f = b"ply\nformat binary_big_endian 1.0\ncomment made by hand\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n".to_vec();
    for (p, c) in [
        ([0.5f64, 0., 0.], [255u8, 0, 0]),
        ([1., 0.25, 0.], [0, 255, 0]),
        ([0., 1., -2.], [0, 0, 51]),
    ] {
        for x in p {
            f.extend_from_slice(&x.to_be_bytes());
        }
        f.extend_from_slice(&c);
    }
    f.push(3);
    for i in [0u32, 1, 2] {
        f.extend_from_slice(&i.to_be_bytes());
    }
    let d = parse_ply(&f, "be.ply").unwrap();
    let a = parse_ply(b"ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n0.5 0 0 255 0 0\n1 0.25 0 0 255 0\n0 1 -2 0 0 51\n3 0 1 2\n", "a.ply").unwrap();
    assert_eq!(d, a);
    assert_eq!(d.positions[2], [0.0, 1.0, -2.0]);
    assert_eq!(d.vertex_colors[2], [0.0, 0.0, 0.2, 1.0]);
}

/// Other elements and properties (edge elements, confidence, per-face lists) are read past.
#[test]
fn unknown_elements_and_properties_are_skipped() {
    let t = b"ply\nformat ascii 1.0\nobj_info scanner\nelement vertex 3\nproperty float x\nproperty float confidence\nproperty float y\nproperty float z\nproperty list uchar float extra\nelement face 1\nproperty uchar flags\nproperty list uchar int vertex_index\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n0 9 0 0 2 1 1\n1 9 0 0 0\n0 9 1 0 1 5\n7 3 0 1 2\n0 1\n";
    let d = parse_ply(t, "s.ply").unwrap();
    assert_eq!(
        d.positions,
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    );
    assert_eq!(
        (d.face_sizes.clone(), d.face_vertices.clone()),
        (vec![3], vec![0, 1, 2])
    );
}

/// Normals, UVs (per vertex and per corner with seams) and colours survive every encoding.
#[test]
fn ply_round_trips_normals_uvs_and_colours() {
    use krpa_mesh::formats::PlyEncoding;
    // Two triangles; vertex 1 and 2 carry different UVs in the two faces (a seam).
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.3 0.7\nvt 0.9 0.1\nvt 1 1\nvn 0 0 1\nvn 0 0.6 0.8\nvn 0.6 0 0.8\nvn 0 0 1\nf 1/1/1 2/2/2 3/3/3\nf 2/5/2 4/6/4 3/4/3\n";
    let mut d = krpa_mesh::obj::parse_obj(obj).unwrap();
    d.vertex_colors = vec![
        [1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 1.0],
        [0.2, 0.4, 0.6, 1.0],
        [0.1, 0.2, 0.3, 0.5],
    ];
    let corner_uv = |d: &krpa_mesh::obj::ObjData| -> Vec<[f64; 2]> {
        d.face_texcoords
            .as_ref()
            .unwrap()
            .iter()
            .map(|&i| d.texcoords[i as usize])
            .collect()
    };
    let corner_n = |d: &krpa_mesh::obj::ObjData| -> Vec<[f64; 3]> {
        d.face_normals
            .as_ref()
            .unwrap()
            .iter()
            .map(|&i| d.normals[i as usize])
            .collect()
    };
    for enc in [
        PlyEncoding::Ascii,
        PlyEncoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian,
    ] {
        let mut out = Vec::new();
        write_ply(&mut out, &d, enc).unwrap();
        let text = String::from_utf8_lossy(&out);
        assert!(
            text.contains("property list uchar double texcoord"),
            "{enc:?}"
        );
        assert!(text.contains("property float alpha"), "{enc:?}");
        let back = parse_ply(&out, "rt.ply").unwrap();
        assert_eq!(back.positions, d.positions);
        assert_eq!(back.face_vertices, d.face_vertices);
        assert_eq!(corner_uv(&back), corner_uv(&d));
        assert_eq!(corner_n(&back), corner_n(&d));
        assert_eq!(back.vertex_colors, d.vertex_colors);
    }
    // Without the seam the UVs are per vertex (`s t`) and colours fit in uchar.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.5\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
    let mut d = krpa_mesh::obj::parse_obj(obj).unwrap();
    d.vertex_colors = vec![
        [1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0, 1.0],
    ];
    let mut out = Vec::new();
    write_ply(&mut out, &d, PlyEncoding::Ascii).unwrap();
    let text = String::from_utf8(out.clone()).unwrap();
    assert!(
        text.contains("property double s\nproperty double t\nproperty uchar red\n"),
        "{text}"
    );
    assert!(
        text.ends_with("0 0 0 0.25 0.5 255 0 0\n1 0 0 1 0 0 255 0\n0 1 0 0 1 0 0 255\n3 0 1 2\n"),
        "{text}"
    );
    let back = parse_ply(&out, "uv.ply").unwrap();
    assert_eq!(corner_uv(&back), corner_uv(&d));
    assert_eq!(back.vertex_colors, d.vertex_colors);
}

/// The names other tools use for UVs read the same.
#[test]
fn ply_uv_property_names() {
    for (u, v) in [
        ("u", "v"),
        ("s", "t"),
        ("texture_u", "texture_v"),
        ("texture_s", "texture_t"),
    ] {
        let t = format!(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty float {u}\nproperty float {v}\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0.5 0.25\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"
        );
        let d = parse_ply(t.as_bytes(), "n.ply").unwrap();
        assert_eq!(d.texcoords[0], [0.5, 0.25], "{u} {v}");
        assert_eq!(d.face_texcoords, Some(vec![0, 1, 2]));
    }
}

/// The memory limit counts what reading allocates, from the header, before reading.
#[test]
fn ply_memory_limit_is_checked_from_the_header() {
    use krpa_mesh::formats::read_ply_from;
    let t = format!("{PLY_HEAD}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    // 3 vertices of 24 bytes and one face of 16: 88 bytes.
    assert!(read_ply_from(t.as_bytes(), "m.ply", 88).is_ok());
    assert!(matches!(
        read_ply_from(t.as_bytes(), "m.ply", 87).unwrap_err(),
        MeshError::TooLarge {
            size: 88,
            limit: 87,
            ..
        }
    ));
    // A stream announcing 2^31 vertices is refused before anything is allocated.
    let t = PLY_HEAD.replace("element vertex 3", "element vertex 2147483647");
    assert!(matches!(
        read_ply_from(t.as_bytes(), "m.ply", 1 << 32).unwrap_err(),
        MeshError::TooLarge { .. } | MeshError::TooManyElements { .. }
    ));
}

mod ply_properties {
    use krpa_mesh::formats::{PlyEncoding, parse_ply, write_ply};
    use krpa_mesh::obj::ObjData;
    use proptest::prelude::*;

    const ENCODINGS: [PlyEncoding; 3] = [
        PlyEncoding::Ascii,
        PlyEncoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian,
    ];

    /// A random soup: 3 to 12 vertices, faces of 3 to 300 corners (so that list counts
    /// pass a byte), optional per-corner UVs, per-vertex normals and colours.
    fn soup() -> impl Strategy<Value = ObjData> {
        (
            3usize..12,
            1usize..6,
            any::<bool>(),
            any::<bool>(),
            any::<bool>(),
            any::<bool>(),
        )
            .prop_flat_map(|(nv, nf, uv, normals, colours, big)| {
                let max = if big { 300 } else { 6 };
                (
                    proptest::collection::vec(proptest::array::uniform3(-1e9f64..1e9), nv),
                    proptest::collection::vec(proptest::collection::vec(0..nv as u32, 3..max), nf),
                    proptest::collection::vec(proptest::array::uniform2(-2.0f64..2.0), 1..8),
                    proptest::collection::vec(proptest::array::uniform4(0u8..=255), nv),
                    Just((uv, normals, colours)),
                )
            })
            .prop_map(|(positions, faces, uvs, cols, (uv, normals, colours))| {
                let mut d = ObjData {
                    positions,
                    ..Default::default()
                };
                for f in &faces {
                    d.face_sizes.push(f.len() as u32);
                    d.face_vertices.extend(f);
                }
                let nv = d.positions.len();
                if uv {
                    d.texcoords = uvs.clone();
                    d.face_texcoords = Some(
                        (0..d.face_vertices.len())
                            .map(|k| (k % uvs.len()) as u32)
                            .collect(),
                    );
                }
                if normals {
                    d.normals = (0..nv).map(|v| [v as f64, 0.5, -1.0]).collect();
                    d.face_normals = Some(d.face_vertices.clone());
                }
                if colours {
                    d.vertex_colors = cols
                        .iter()
                        .map(|c| c.map(|x| f32::from(x) / 255.0))
                        .collect();
                }
                d
            })
    }

    fn corners<const N: usize>(idx: &Option<Vec<u32>>, vals: &[[f64; N]]) -> Option<Vec<[f64; N]>> {
        idx.as_ref()
            .map(|i| i.iter().map(|&k| vals[k as usize]).collect())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Every encoding gives back positions and faces exactly, the UV and normal of every
        /// corner, and the colours.
        #[test]
        fn round_trip(d in soup()) {
            for enc in ENCODINGS {
                let mut out = Vec::new();
                write_ply(&mut out, &d, enc).unwrap();
                let back = parse_ply(&out, "p.ply").unwrap();
                prop_assert_eq!(&back.positions, &d.positions);
                prop_assert_eq!(&back.face_sizes, &d.face_sizes);
                prop_assert_eq!(&back.face_vertices, &d.face_vertices);
                prop_assert_eq!(corners(&back.face_texcoords, &back.texcoords), corners(&d.face_texcoords, &d.texcoords));
                prop_assert_eq!(corners(&back.face_normals, &back.normals), corners(&d.face_normals, &d.normals));
                prop_assert_eq!(&back.vertex_colors, &d.vertex_colors);
            }
        }

        /// Cut binary files are errors; cut or damaged files never panic, hang or allocate
        /// past what their size allows.
        #[test]
        fn damaged_files_are_errors(d in soup(), cut in any::<proptest::sample::Index>(), flips in proptest::collection::vec((any::<proptest::sample::Index>(), any::<u8>()), 1..4)) {
            for enc in ENCODINGS {
                let mut out = Vec::new();
                write_ply(&mut out, &d, enc).unwrap();
                let n = cut.index(out.len());
                let cut_result = parse_ply(&out[..n], "cut.ply");
                // A binary body has an exact size; an ASCII one cut inside its last number
                // can still be a valid file.
                if enc != PlyEncoding::Ascii {
                    prop_assert!(cut_result.is_err());
                }
                let mut bad = out.clone();
                for (at, b) in &flips {
                    let i = at.index(bad.len());
                    bad[i] = *b;
                }
                let _ = parse_ply(&bad, "bad.ply");
            }
        }
    }
}
