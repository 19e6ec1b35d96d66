//! `PrimvarRefiner::interpolate` writes each child value once, in output order, into a new
//! vector (no pre-filled buffer; issue 16). It must equal, bit for bit, the chunked
//! `interpolate_into` that writes into a caller's buffer (the path OpenSubdiv's comparisons
//! have always checked), under both child vertex orders, on one and two threads. The child
//! vertex rules, now written the same way, enter the values (a crease or corner child
//! changes its point), so the faces-first order's points at level 1, permuted back by the
//! parent-to-child maps, check them too.

mod common;

use ffi_ref::{Creasing, OsdOptions, TriangleWeights};
use krpa_scheme::SchemeKind;
use krpa_subdiv::{PrimvarRefiner, Refiner, TopologyDescriptor, VertexOrder};
use krpa_testkit::data;

/// The shape refined `levels` times under `o` with child vertices in `order`.
fn refiner(soup: &ffi_ref::MeshSoup, o: &OsdOptions, levels: usize, order: VertexOrder) -> Refiner {
    let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
    let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
    let corners: Vec<u32> = soup.corners.iter().map(|c| c.0).collect();
    let ks: Vec<f32> = soup.corners.iter().map(|c| c.1).collect();
    let d = TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices)
        .with_creases(&creases, &cs)
        .with_corners(&corners, &ks)
        .with_holes(&soup.holes);
    let mut r = Refiner::new(common::kind(o.scheme), common::options(o), &d).expect("valid shape");
    r.set_vertex_order(order);
    r.refine_uniform(levels).expect("within budget");
    r
}

/// Every level of `base` by `interpolate` and by `interpolate_into`, compared bit for bit;
/// returns the levels.
fn both_paths(r: &Refiner, base: &[[f64; 3]], what: &str) -> Vec<Vec<[f64; 3]>> {
    let p = PrimvarRefiner::new(r);
    let mut levels = vec![base.to_vec()];
    for l in 1..r.num_levels() {
        let streamed = p.interpolate(l, &levels[l - 1]).expect("interpolate");
        let mut into = vec![[f64::NAN; 3]; r.num_vertices(l)];
        p.interpolate_into(l, &levels[l - 1], &mut into)
            .expect("interpolate_into");
        assert_eq!(streamed.len(), into.len(), "{what} L{l}");
        for (i, (a, b)) in streamed.iter().zip(&into).enumerate() {
            let same = a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(same, "{what} L{l} vertex {i}: {a:?} != {b:?}");
        }
        levels.push(streamed);
    }
    levels
}

/// Checks one shape: both paths equal; the faces-first order is the vertices-first one
/// permuted by the parent-to-child maps; two threads equal one.
fn check(soup: &ffi_ref::MeshSoup, o: &OsdOptions, levels: usize, what: &str) -> usize {
    let vf = refiner(soup, o, levels, VertexOrder::VerticesFirst);
    let ff = refiner(soup, o, levels, VertexOrder::FacesFirst);
    let a = both_paths(&vf, &soup.positions, what);
    let b = both_paths(&ff, &soup.positions, what);
    // One level: the child of each parent element sits at its own index in each order.
    let (ra, rb) = (vf.refinement(0), ff.refinement(0));
    let p = vf.level(0);
    let mut pairs: Vec<(usize, usize)> = (0..p.num_vertices())
        .map(|v| (ra.vertex_child_vertex(v), rb.vertex_child_vertex(v)))
        .collect();
    pairs.extend((0..p.num_edges()).map(|e| (ra.edge_child_vertex(e), rb.edge_child_vertex(e))));
    for f in 0..p.num_faces() {
        if let (Some(x), Some(y)) = (ra.face_child_vertex(f), rb.face_child_vertex(f)) {
            pairs.push((x, y));
        }
    }
    assert_eq!(
        pairs.len(),
        vf.num_vertices(1),
        "{what}: every child paired"
    );
    for &(x, y) in &pairs {
        assert_eq!(a[1][x], b[1][y], "{what}: child {x} / {y}");
    }
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("pool");
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    let b2 = two.install(|| both_paths(&ff, &soup.positions, what));
    let a1 = one.install(|| both_paths(&vf, &soup.positions, what));
    assert_eq!(a, a1, "{what}: one thread");
    assert_eq!(b, b2, "{what}: two threads");
    pairs.len()
}

#[test]
fn streamed_interpolation_equals_the_buffer_path_on_every_osd_shape() {
    let mut cases = 0;
    for shape in data::osd_shapes().expect("osd shapes") {
        let Some(scheme) = shape.scheme else { continue };
        let mut o = match common::kind(scheme) {
            SchemeKind::Loop => OsdOptions::loop_scheme(shape.boundary_or_default()),
            SchemeKind::Bilinear => OsdOptions::bilinear(shape.boundary_or_default()),
            _ => OsdOptions::catmull_clark(shape.boundary_or_default()),
        };
        o = o
            .with_creasing(shape.creasing.unwrap_or(Creasing::Uniform))
            .with_triangles(shape.triangles.unwrap_or(TriangleWeights::CatmullClark));
        check(&shape.soup, &o, 2, &shape.name);
        cases += 1;
    }
    assert!(cases > 50, "{cases} shapes");
}

#[test]
fn streamed_interpolation_equals_the_buffer_path_on_a_production_mesh() {
    // Big enough for several parallel tasks per phase at level 2.
    let path = data::data_path("meshes/T-Rex.obj");
    let shape = data::load_obj(&path).expect("production mesh");
    let o = OsdOptions::catmull_clark(ffi_ref::Boundary::EdgeOnly);
    let children = check(&shape.soup, &o, 2, "T-Rex");
    assert!(children > 3 * 4096, "{children} children");
}
