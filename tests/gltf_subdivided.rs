//! A subdivided osd-shape exported as glTF re-reads (through the `gltf` crate's accessors)
//! with the same positions, normals, texture coordinates and indices: Catmull-Clark limit
//! positions and limit normals (krpa-subdiv), a vertex-varying UV channel refined as a
//! primvar, written by krpa-mesh's glTF writer in both encodings.
#![cfg(all(feature = "subdiv", feature = "gltf"))]
#![allow(clippy::unwrap_used)]

use krpa::mesh::gltf::{write_glb, write_gltf};
use krpa::mesh::obj::{ObjData, read_obj};
use krpa::scheme::{Options, SchemeKind};
use krpa::subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor};
use krpa_testkit::data::data_path;

/// Positions, normals, texture coordinates and indices as a glTF reader sees them.
type Read = (Vec<[f32; 3]>, Vec<[f32; 3]>, Vec<[f32; 2]>, Vec<u32>);

fn read(bytes: &[u8]) -> Read {
    use base64_free::decode;
    let doc = gltf::Gltf::from_slice(bytes).unwrap();
    let buffer = match doc.blob.clone() {
        Some(b) => b,
        None => {
            let b = doc.buffers().next().unwrap();
            let gltf::buffer::Source::Uri(uri) = b.source() else {
                panic!()
            };
            decode(
                uri.strip_prefix("data:application/octet-stream;base64,")
                    .unwrap(),
            )
        }
    };
    let prim = doc.meshes().next().unwrap().primitives().next().unwrap();
    let r = prim.reader(|_| Some(&buffer));
    (
        r.read_positions().unwrap().collect(),
        r.read_normals().unwrap().collect(),
        r.read_tex_coords(0).unwrap().into_f32().collect(),
        r.read_indices().unwrap().into_u32().collect(),
    )
}

/// A small independent base64 decoder (RFC 4648), so this test needs no extra crate.
mod base64_free {
    pub fn decode(s: &str) -> Vec<u8> {
        let val = |c: u8| match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        };
        let mut out = Vec::new();
        for chunk in s.as_bytes().chunks(4) {
            let n = chunk.iter().filter(|&&c| c != b'=').count();
            let mut acc = 0u32;
            for (k, &c) in chunk.iter().enumerate() {
                if c != b'=' {
                    acc |= u32::from(val(c)) << (18 - 6 * k);
                }
            }
            out.extend_from_slice(&acc.to_be_bytes()[1..n]);
        }
        out
    }
}

#[test]
fn subdivided_osd_shape_round_trips_through_gltf() {
    let d = read_obj(data_path("osd-shapes/catmark_torus.obj")).unwrap();
    let desc = TopologyDescriptor::new(d.positions.len(), &d.face_sizes, &d.face_vertices);
    let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &desc).unwrap();
    let levels = 2;
    r.refine_uniform(levels).unwrap();
    let pr = PrimvarRefiner::new(&r);
    let refined = pr.interpolate_all(&d.positions).unwrap();
    let uv0: Vec<[f64; 2]> = d
        .positions
        .iter()
        .map(|p| [p[0] * 0.5 + 0.5, p[1] * 0.5 + 0.5])
        .collect();
    let uvs = pr.interpolate_all(&uv0).unwrap();
    let n = refined[levels].len();
    let (mut pos, mut du, mut dv) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
    pr.limit(levels, &refined[levels], &mut pos, Some((&mut du, &mut dv)))
        .unwrap();
    let normals: Vec<[f64; 3]> = du
        .iter()
        .zip(&dv)
        .map(|(a, b)| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        })
        .collect();
    let mut out = ObjData {
        positions: pos.clone(),
        normals: normals.clone(),
        texcoords: uvs[levels].clone(),
        ..ObjData::default()
    };
    for f in r.faces(levels).iter() {
        out.face_sizes.push(f.len() as u32);
        out.face_vertices.extend_from_slice(f);
    }
    out.face_normals = Some(out.face_vertices.clone());
    out.face_texcoords = Some(out.face_vertices.clone());

    // Expected: one glTF vertex per refined vertex (every corner uses the same index for
    // position, normal and UV), fans of the quads.
    let want_pos: Vec<[f32; 3]> = pos.iter().map(|p| p.map(|x| x as f32)).collect();
    let want_nrm: Vec<[f32; 3]> = normals
        .iter()
        .map(|n| {
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            n.map(|x| (x / l) as f32)
        })
        .collect();
    let want_uv: Vec<[f32; 2]> = uvs[levels]
        .iter()
        .map(|t| [t[0] as f32, (1.0 - t[1]) as f32])
        .collect();
    let mut want_idx = Vec::new();
    for f in r.faces(levels).iter() {
        for k in 1..f.len() - 1 {
            want_idx.extend([f[0], f[k], f[k + 1]]);
        }
    }
    // Faces are visited in order, so the first use of each vertex decides its glTF index:
    // map through that order.
    let mut first = vec![u32::MAX; n];
    let mut order = Vec::new();
    for &v in &out.face_vertices {
        if first[v as usize] == u32::MAX {
            first[v as usize] = order.len() as u32;
            order.push(v as usize);
        }
    }
    for binary in [true, false] {
        let mut bytes = Vec::new();
        if binary {
            write_glb(&mut bytes, &out).unwrap();
        } else {
            write_gltf(&mut bytes, &out).unwrap();
        }
        let (p, nn, t, idx) = read(&bytes);
        assert_eq!(p.len(), n);
        assert_eq!(p, order.iter().map(|&v| want_pos[v]).collect::<Vec<_>>());
        assert_eq!(nn, order.iter().map(|&v| want_nrm[v]).collect::<Vec<_>>());
        assert_eq!(t, order.iter().map(|&v| want_uv[v]).collect::<Vec<_>>());
        assert_eq!(
            idx,
            want_idx
                .iter()
                .map(|&v| first[v as usize])
                .collect::<Vec<_>>()
        );
    }
}
