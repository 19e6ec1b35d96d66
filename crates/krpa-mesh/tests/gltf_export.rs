//! glTF export re-read by an independent reader (the `gltf` crate's accessors; base64
//! decoding by the `base64` crate): every triangle corner carries the source corner's
//! position, normal and texture coordinate.

use base64::Engine;
use krpa_mesh::MeshError;
use krpa_mesh::gltf::{write_glb, write_gltf};
use krpa_mesh::obj::{ObjData, parse_obj, read_obj};
use krpa_testkit::data::data_path;

/// What a glTF reader sees: per triangle corner, position, normal and UV.
type Corner = ([f32; 3], Option<[f32; 3]>, Option<[f32; 2]>);

fn read_back(bytes: &[u8]) -> Vec<Corner> {
    let doc = gltf::Gltf::from_slice(bytes).unwrap();
    let buffer: Vec<u8> = match doc.blob.clone() {
        Some(b) => b,
        None => {
            let b = doc.buffers().next().unwrap();
            let gltf::buffer::Source::Uri(uri) = b.source() else {
                panic!("no buffer")
            };
            let data = uri
                .strip_prefix("data:application/octet-stream;base64,")
                .unwrap();
            base64::engine::general_purpose::STANDARD
                .decode(data)
                .unwrap()
        }
    };
    let mesh = doc.meshes().next().unwrap();
    let prim = mesh.primitives().next().unwrap();
    assert_eq!(prim.mode(), gltf::mesh::Mode::Triangles);
    let r = prim.reader(|_| Some(&buffer));
    let pos: Vec<[f32; 3]> = r.read_positions().unwrap().collect();
    let nrm: Option<Vec<[f32; 3]>> = r.read_normals().map(|i| i.collect());
    let uv: Option<Vec<[f32; 2]>> = r.read_tex_coords(0).map(|i| i.into_f32().collect());
    // POSITION's min and max are required and must bound the positions.
    let acc = prim.get(&gltf::Semantic::Positions).unwrap();
    let (min, max) = (acc.min().unwrap(), acc.max().unwrap());
    for p in &pos {
        for k in 0..3 {
            assert!(
                min[k].as_f64().unwrap() as f32 <= p[k] && p[k] <= max[k].as_f64().unwrap() as f32
            );
        }
    }
    r.read_indices()
        .unwrap()
        .into_u32()
        .map(|i| {
            let i = i as usize;
            (
                pos[i],
                nrm.as_ref().map(|n| n[i]),
                uv.as_ref().map(|t| t[i]),
            )
        })
        .collect()
}

/// The expected corners: fans of every face, f32 positions, unit normals, `1 - v`.
fn expected(d: &ObjData) -> Vec<Corner> {
    let mut out = Vec::new();
    let mut s = 0;
    let corner = |k: usize| -> Corner {
        let p = d.positions[d.face_vertices[k] as usize].map(|x| x as f32);
        let n = d.face_normals.as_ref().map(|f| {
            let n = d.normals[f[k] as usize];
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            n.map(|x| (x / l) as f32)
        });
        let t = d.face_texcoords.as_ref().map(|f| {
            let t = d.texcoords[f[k] as usize];
            [t[0] as f32, (1.0 - t[1]) as f32]
        });
        (p, n, t)
    };
    for &n in &d.face_sizes {
        let n = n as usize;
        for k in s + 1..s + n - 1 {
            out.extend([corner(s), corner(k), corner(k + 1)]);
        }
        s += n;
    }
    out
}

/// A production mesh with real UV seams (tests/data/meshes-uv), with per-vertex normals
/// added as OBJ corner normals, in both encodings.
#[test]
fn uv_mesh_round_trips_through_glb_and_gltf() {
    let mut d = read_obj(data_path("meshes-uv/Bigguy.obj")).unwrap();
    assert!(d.face_texcoords.is_some());
    let (mesh, _) = krpa_mesh::SurfaceMesh::from_obj(&d, Default::default()).unwrap();
    d.normals = mesh.vertex_normals();
    d.face_normals = Some(d.face_vertices.clone());
    let want = expected(&d);
    let mut glb = Vec::new();
    write_glb(&mut glb, &d).unwrap();
    assert_eq!(read_back(&glb), want);
    let mut text = Vec::new();
    write_gltf(&mut text, &d).unwrap();
    assert_eq!(read_back(&text), want);
    // Seams duplicate vertices: more glTF vertices than positions, fewer than corners.
    let doc = gltf::Gltf::from_slice(&glb).unwrap();
    let count = doc.accessors().next().unwrap().count();
    assert!(
        count > d.positions.len() && count < d.face_vertices.len(),
        "{count}"
    );
}

/// Without corner attributes the glTF vertices are the positions, in order.
#[test]
fn plain_soup_keeps_vertex_order() {
    let d = read_obj(data_path("osd-shapes/catmark_car.obj")).unwrap();
    let d = ObjData {
        texcoords: vec![],
        face_texcoords: None,
        normals: vec![],
        face_normals: None,
        ..d
    };
    let mut glb = Vec::new();
    write_glb(&mut glb, &d).unwrap();
    assert_eq!(read_back(&glb), expected(&d));
    let doc = gltf::Gltf::from_slice(&glb).unwrap();
    assert_eq!(doc.accessors().next().unwrap().count(), d.positions.len());
}

#[test]
fn bad_input_is_rejected() {
    let rejected = |r: Result<(), MeshError>| matches!(r, Err(MeshError::OperationRejected { .. }));
    let huge = parse_obj("v 1e300 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert!(rejected(write_glb(Vec::new(), &huge)));
    let zero_normal = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n").unwrap();
    assert!(rejected(write_gltf(Vec::new(), &zero_normal)));
    let no_faces = parse_obj("v 0 0 0\n").unwrap();
    assert!(rejected(write_glb(Vec::new(), &no_faces)));
    let mut bad = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    bad.face_vertices[2] = 7;
    assert!(rejected(write_glb(Vec::new(), &bad)));
    bad.face_sizes[0] = 4;
    assert!(matches!(
        write_glb(Vec::new(), &bad),
        Err(MeshError::FaceSizeMismatch { .. })
    ));
}
