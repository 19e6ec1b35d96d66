//! Building a half-edge mesh from a 1M-face soup, and OBJ read and write of a 1M-face mesh;
//! the builder on the inputs that were quadratic (issue 12) at four sizes each, so that the
//! slope shows: a bowtie vertex with N fans (split), a manifold vertex of valence N, one
//! face of N corners.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use krpa_mesh::obj::{ObjData, parse_obj, write_obj};
use krpa_mesh::{BuildOptions, SurfaceMesh};
use std::hint::black_box;

/// A 1000 x 1000 quad grid: 1M faces.
fn grid_soup(n: u32) -> ObjData {
    let mut d = ObjData::default();
    for j in 0..=n {
        for i in 0..=n {
            d.positions.push([
                i as f64 * 0.001,
                j as f64 * 0.001,
                ((i * j) % 7) as f64 * 0.1,
            ]);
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
    d
}

fn benches(c: &mut Criterion) {
    let d = grid_soup(1000);
    let faces = d.face_sizes.len() as u64;
    let mut g = c.benchmark_group("mesh_1M_faces");
    g.sample_size(10);
    g.throughput(Throughput::Elements(faces));
    g.bench_function("build_halfedge", |b| {
        b.iter(|| {
            SurfaceMesh::from_polygons(
                d.positions.clone(),
                &d.face_sizes,
                &d.face_vertices,
                BuildOptions::default(),
            )
            .map(|(m, _)| m.edge_count())
            .unwrap_or(0)
        })
    });
    let mut text = Vec::new();
    write_obj(&mut text, &d).unwrap_or(());
    let s = String::from_utf8(text.clone()).unwrap_or_default();
    g.throughput(Throughput::Bytes(text.len() as u64));
    g.bench_function("obj_read", |b| {
        b.iter(|| {
            parse_obj(black_box(&s))
                .map(|d| d.face_sizes.len())
                .unwrap_or(0)
        })
    });
    g.bench_function("obj_write", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(text.len());
            write_obj(&mut out, black_box(&d)).unwrap_or(());
            out.len()
        })
    });
    g.finish();
}

/// `n` triangles sharing only vertex 0 (`n` fans), a closed fan of `n` triangles around
/// vertex 0, and one `n`-gon.
fn hard_soups(n: u32) -> [(&'static str, ObjData); 3] {
    let mut bowtie = ObjData::default();
    bowtie.positions.push([0.0; 3]);
    for i in 0..n {
        bowtie.positions.push([f64::from(i), 1.0, 0.0]);
        bowtie.positions.push([f64::from(i), 0.0, 1.0]);
        bowtie.face_sizes.push(3);
        bowtie.face_vertices.extend([0, 2 * i + 1, 2 * i + 2]);
    }
    let mut fan = ObjData::default();
    fan.positions.push([0.0; 3]);
    for i in 0..n {
        let t = f64::from(i) / f64::from(n) * std::f64::consts::TAU;
        fan.positions.push([t.cos(), t.sin(), 0.0]);
        fan.face_sizes.push(3);
        fan.face_vertices.extend([0, 1 + i, 1 + (i + 1) % n]);
    }
    let mut face = ObjData::default();
    for i in 0..n {
        let t = f64::from(i) / f64::from(n) * std::f64::consts::TAU;
        face.positions.push([t.cos(), t.sin(), 0.0]);
    }
    face.face_sizes.push(n);
    face.face_vertices.extend(0..n);
    [("bowtie", bowtie), ("fan", fan), ("big_face", face)]
}

fn builder_slopes(c: &mut Criterion) {
    let mut g = c.benchmark_group("build_hard_vertex");
    g.sample_size(10);
    let split = BuildOptions {
        split_non_manifold_vertices: true,
    };
    for n in [10_000u32, 40_000, 160_000, 640_000] {
        for (name, d) in hard_soups(n) {
            g.throughput(Throughput::Elements(d.face_vertices.len() as u64));
            g.bench_function(format!("{name}/{n}"), |b| {
                b.iter(|| {
                    SurfaceMesh::from_polygons(
                        d.positions.clone(),
                        &d.face_sizes,
                        &d.face_vertices,
                        split,
                    )
                    .map(|(m, _)| m.vertex_count())
                    .unwrap_or(0)
                })
            });
        }
    }
    g.finish();
}

criterion_group!(mesh, benches, builder_slopes);
criterion_main!(mesh);
