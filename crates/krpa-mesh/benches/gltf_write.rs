//! glTF and STL writing of a 1M-face mesh (a 1000 x 1000 quad grid with per-vertex normals
//! and UVs), into memory; throughput in output bytes.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use krpa_mesh::gltf::{write_glb, write_gltf};
use krpa_mesh::obj::ObjData;
use krpa_mesh::stl::write_stl;
use std::hint::black_box;

fn grid(n: u32) -> ObjData {
    let mut d = ObjData::default();
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (f64::from(i) / f64::from(n), f64::from(j) / f64::from(n));
            d.positions.push([u, v, ((i * j) % 7) as f64 * 0.01]);
            d.normals.push([0.0, 0.0, 1.0]);
            d.texcoords.push([u, v]);
        }
    }
    let id = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            d.face_sizes.push(4);
            d.face_vertices
                .extend([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    d.face_normals = Some(d.face_vertices.clone());
    d.face_texcoords = Some(d.face_vertices.clone());
    d
}

fn benches(c: &mut Criterion) {
    let d = grid(1000);
    let mut g = c.benchmark_group("write_1M_faces");
    g.sample_size(10);
    type Writer = fn(&mut Vec<u8>, &ObjData) -> Result<(), krpa_mesh::MeshError>;
    let writers: [(&str, Writer); 3] = [
        ("glb", |w, d| write_glb(w, d)),
        ("gltf", |w, d| write_gltf(w, d)),
        ("stl_binary", |w, d| write_stl(w, d, true)),
    ];
    for (name, write) in writers {
        let mut probe = Vec::new();
        write(&mut probe, &d).unwrap_or_else(|e| panic!("{name}: {e}"));
        g.throughput(Throughput::Bytes(probe.len() as u64));
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut out = Vec::with_capacity(probe.len());
                write(&mut out, black_box(&d)).unwrap_or_else(|e| panic!("{name}: {e}"));
                black_box(out.len())
            })
        });
    }
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
