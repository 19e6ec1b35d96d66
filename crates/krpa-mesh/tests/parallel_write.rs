//! The OBJ and PLY writers with the `rayon` feature format their lines in chunks on the
//! current pool; the bytes must be those of a pool of one thread, for meshes of several
//! chunks and waves (the production meshes of tests/data, tiled to 240k vertices and
//! faces). The OBJ text is also read back by krpa-testkit's own loader (independent of
//! krpa-mesh): the same positions bit for bit and the same faces.

use krpa_mesh::Precision;
use krpa_mesh::formats::{PlyEncoding, write_ply};
use krpa_mesh::obj::{ObjData, read_obj, write_obj_with};
use krpa_testkit::data::data_path;

/// Every production mesh, each eight times (shifted, so that the copies print differently),
/// in one soup with groups and materials per face.
fn tiled() -> ObjData {
    let mut d = ObjData::default();
    let names = ["ArmorGuy", "T-Rex", "Car", "Bigguy", "Imrod", "Monsterfrog"];
    for copy in 0..8 {
        for name in names {
            let m = read_obj(data_path(&format!("meshes/{name}.obj"))).unwrap();
            let base = d.positions.len() as u32;
            let shift = f64::from(copy) * 0.1;
            d.positions.extend(
                m.positions
                    .iter()
                    .map(|p| [p[0] + shift, p[1] * 3.0, p[2] / 7.0]),
            );
            d.face_sizes.extend_from_slice(&m.face_sizes);
            d.face_vertices
                .extend(m.face_vertices.iter().map(|&v| v + base));
        }
    }
    let nf = d.face_sizes.len();
    d.attributes.groups = names.iter().map(|s| s.to_string()).collect();
    d.attributes.face_groups = (0..nf).map(|f| Some((f / 1000 % 6) as u32)).collect();
    d.attributes.materials = vec!["skin".into(), "metal".into()];
    d.attributes.face_materials = (0..nf).map(|f| Some((f / 777 % 2) as u32)).collect();
    d
}

fn on_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn writers_give_the_same_bytes_on_any_pool() {
    let d = tiled();
    assert!(d.positions.len() > 200_000 && d.face_sizes.len() > 200_000);
    let obj = |p| {
        let mut out = Vec::new();
        write_obj_with(&mut out, &d, p).unwrap();
        out
    };
    let ply = |e| {
        let mut out = Vec::new();
        write_ply(&mut out, &d, e).unwrap();
        out
    };
    let encodings = [
        PlyEncoding::Ascii,
        PlyEncoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian,
    ];
    let one = on_pool(1, || {
        (
            obj(Precision::Shortest),
            obj(Precision::F32),
            encodings.map(ply),
        )
    });
    for threads in [2, 3, 5] {
        on_pool(threads, || {
            assert!(obj(Precision::Shortest) == one.0, "OBJ, {threads} threads");
            assert!(obj(Precision::F32) == one.1, "OBJ f32, {threads} threads");
            for (k, e) in encodings.into_iter().enumerate() {
                assert!(ply(e) == one.2[k], "PLY {e:?}, {threads} threads");
            }
        });
    }
    // The text itself, read by an independent loader.
    let shape =
        krpa_testkit::data::parse_obj("tiled", std::str::from_utf8(&one.0).unwrap()).unwrap();
    assert!(
        shape
            .soup
            .positions
            .iter()
            .zip(&d.positions)
            .all(|(a, b)| a.map(f64::to_bits) == b.map(f64::to_bits))
    );
    assert_eq!(shape.soup.positions.len(), d.positions.len());
    assert_eq!(shape.soup.face_sizes, d.face_sizes);
    assert_eq!(shape.soup.face_indices, d.face_vertices);
}
