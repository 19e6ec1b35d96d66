//! `Refiner::sharp_features` of the newest level, computed from its parent without building
//! the level's edges, against the same features read from the full level
//! (`Refiner::level`): edge for edge and vertex for vertex (index, vertices in
//! `edge_vertices` order, sharpness bit for bit, boundary flag, faces at the vertex), on
//! every OpenSubdiv regression shape and the production meshes with creases, for each
//! shape's scheme (Catmull-Clark, Loop, bilinear) under every boundary mode and both crease
//! methods, at levels 1 and 2.

mod common;

use ffi_ref::{Boundary, Creasing, OsdOptions, Scheme};
use krpa_subdiv::{Level, Refiner, SharpEdge, SharpFeatures, SharpVertex};
use krpa_testkit::data;

/// The sharp features of a full level, read through its public accessors.
fn read_level(l: &Level) -> SharpFeatures {
    SharpFeatures {
        edges: (0..l.num_edges())
            .filter(|&e| l.edge_sharpness(e) > 0.0)
            .map(|e| SharpEdge {
                edge: e,
                vertices: l.edge_vertices(e),
                sharpness: l.edge_sharpness(e),
                boundary: l.is_edge_boundary(e),
            })
            .collect(),
        vertices: (0..l.num_vertices())
            .filter(|&v| l.vertex_sharpness(v) > 0.0)
            .map(|v| SharpVertex {
                vertex: v,
                sharpness: l.vertex_sharpness(v),
                boundary: l.is_vertex_boundary(v),
                num_faces: l.vertex_faces(v).len(),
            })
            .collect(),
    }
}

fn same_bits(a: &SharpFeatures, b: &SharpFeatures) -> bool {
    a == b
        && a.edges
            .iter()
            .zip(&b.edges)
            .all(|(x, y)| x.sharpness.to_bits() == y.sharpness.to_bits())
        && a.vertices
            .iter()
            .zip(&b.vertices)
            .all(|(x, y)| x.sharpness.to_bits() == y.sharpness.to_bits())
}

/// Checks one shape under every option; returns how many (options, level) cases had sharp
/// features to compare.
fn check(name: &str, soup: &ffi_ref::MeshSoup, scheme: Scheme) -> usize {
    let mut cases = 0;
    for boundary in [Boundary::None, Boundary::EdgeOnly, Boundary::EdgeAndCorner] {
        for creasing in [Creasing::Uniform, Creasing::Chaikin] {
            let o = OsdOptions::new(scheme, boundary).with_creasing(creasing);
            for levels in 1..=2 {
                let r: Refiner = match common::refiner(soup, &o, levels) {
                    Ok(r) => r,
                    // Inputs krpa refuses (Loop on non-triangles and the like).
                    Err(_) => continue,
                };
                // First, before anything builds the newest level.
                let fast = r.sharp_features(levels);
                let full = read_level(r.level(levels));
                assert!(
                    same_bits(&fast, &full),
                    "{name} {o:?} level {levels}: {} / {} edges, {} / {} vertices",
                    fast.edges.len(),
                    full.edges.len(),
                    fast.vertices.len(),
                    full.vertices.len()
                );
                // Older levels read their full level.
                assert!(same_bits(
                    &r.sharp_features(levels - 1),
                    &read_level(r.level(levels - 1))
                ));
                if !full.edges.is_empty() || !full.vertices.is_empty() {
                    cases += 1;
                }
            }
        }
    }
    cases
}

#[test]
fn newest_level_features_from_the_parent_equal_the_full_level() {
    let mut cases = 0;
    let mut shapes = data::osd_shapes().expect("osd shapes");
    shapes.extend(data::production_meshes().expect("production meshes"));
    for s in shapes {
        if s.soup.num_faces() > 20_000 {
            continue;
        }
        let scheme = s.scheme.unwrap_or(Scheme::CatmullClark);
        cases += check(&s.name, &s.soup, scheme);
    }
    // Creased shapes, boundaries under edge-only and edge-and-corner: many cases.
    assert!(cases > 100, "{cases} cases with sharp features");
}
