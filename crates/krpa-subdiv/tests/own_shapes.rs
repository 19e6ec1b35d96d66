//! The schemes with their own splits on real meshes: every manifold shape of
//! `tests/data/osd-shapes` and the production meshes of `tests/data/meshes` (geometry only;
//! their tags are for OpenSubdiv's schemes) against the oracles: Doo-Sabin = CGAL and
//! mid-edge = OpenMesh's midpoint on all of them, sqrt(3) = OpenMesh = CGAL and the modified
//! butterfly = OpenMesh on the triangle meshes; two steps (one for the production meshes),
//! positions to 1e-12 of the bounding-box diagonal, faces up to order.
//!
//! Where an oracle is wrong: OpenMesh's `Sqrt3T` keeps its weights in a table of 50 valences
//! (`init_weights(_max_valence = 50)`) and indexes it without a check, so at a vertex of
//! valence 50 or more it reads past the table; on the shapes with such a pole
//! (`loop_pole64`, `loop_pole360`) sqrt(3) is compared with CGAL only, which follows the
//! paper's `alpha_n` like krpa.
//!
//! Some production meshes have vertices at the same position; refined corner points then
//! coincide too and a comparison by position cannot tell them apart, so such meshes are
//! first moved by a deterministic offset of 1e-7 of their size per vertex (the same input
//! for krpa and the oracles).

mod splits;

use ffi_ref::MeshSoup;
use ffi_ref::cgal::{self, CgalScheme};
use ffi_ref::openmesh::{self, OmScheme};
use krpa_subdiv::{butterfly, doo_sabin, mid_edge, sqrt3};
use krpa_testkit::compare::compare_meshes;
use krpa_testkit::data;

const TOL: f64 = 1e-12;

/// Geometry and faces only.
fn plain(s: &MeshSoup) -> MeshSoup {
    MeshSoup {
        creases: Vec::new(),
        corners: Vec::new(),
        holes: Vec::new(),
        ..s.clone()
    }
}

/// Shapes the oracles can take: manifold, every vertex used, no interior vertex of valence
/// 2 (OpenMesh asserts against the faces of two vertices the dual schemes would make).
fn usable(s: &MeshSoup) -> bool {
    let mut used = vec![false; s.num_vertices()];
    for &v in &s.face_indices {
        used[v as usize] = true;
    }
    s.manifold_defect().is_none() && used.iter().all(|&u| u) && !splits::has_interior_valence_two(s)
}

/// The largest number of edges at a vertex.
fn max_valence(s: &MeshSoup) -> usize {
    let mut n = vec![0usize; s.num_vertices()];
    for (a, b) in s.edges() {
        n[a as usize] += 1;
        n[b as usize] += 1;
    }
    n.into_iter().max().unwrap_or(0)
}

/// OpenMesh's sqrt(3) weight table ends before this valence.
const OPENMESH_SQRT3_VALENCES: usize = 50;

/// The soup with coincident vertices moved apart (see the module docs).
fn separated(s: &MeshSoup) -> MeshSoup {
    let mut sorted = s.positions.clone();
    sorted.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    if sorted.windows(2).all(|w| w[0] != w[1]) {
        return s.clone();
    }
    let d = 1e-7 * s.scale();
    let mut t = s.clone();
    for (i, p) in t.positions.iter_mut().enumerate() {
        for (k, x) in p.iter_mut().enumerate() {
            // A fixed pseudo-random offset in [-d, d] per vertex and coordinate.
            let h = ((i * 3 + k) as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 11;
            *x += d * (2.0 * (h as f64 / (1u64 << 53) as f64) - 1.0);
        }
    }
    t
}

fn check(name: &str, s: &MeshSoup, steps: u32) -> Vec<String> {
    let mut failures = Vec::new();
    let mut same = |what: &str, k: &MeshSoup, o: &MeshSoup| {
        if let Err(e) = compare_meshes(k, o, TOL) {
            failures.push(format!("{name} {what}: {e}"));
        }
    };
    let n = steps as usize;
    let k = splits::run(doo_sabin, s, n).expect("Doo-Sabin refines");
    same(
        "Doo-Sabin vs CGAL",
        &k[n],
        &cgal::subdivide(s, CgalScheme::DooSabin, steps).expect("CGAL"),
    );
    let k = splits::run(mid_edge, s, n).expect("mid-edge refines");
    same(
        "mid-edge vs OpenMesh",
        &k[n],
        &openmesh::subdivide(s, OmScheme::Midpoint, steps).expect("OpenMesh"),
    );
    if s.is_triangles() {
        let k = splits::run(sqrt3, s, n).expect("sqrt3 refines");
        if max_valence(s) < OPENMESH_SQRT3_VALENCES {
            same(
                "sqrt3 vs OpenMesh",
                &k[n],
                &openmesh::subdivide(s, OmScheme::Sqrt3, steps).expect("OpenMesh"),
            );
        }
        same(
            "sqrt3 vs CGAL",
            &k[n],
            &cgal::subdivide(s, CgalScheme::Sqrt3, steps).expect("CGAL"),
        );
        let k = splits::run(butterfly, s, n).expect("butterfly refines");
        same(
            "butterfly vs OpenMesh",
            &k[n],
            &openmesh::subdivide(s, OmScheme::ModifiedButterfly, steps).expect("OpenMesh"),
        );
    }
    failures
}

#[test]
fn osd_shapes_equal_the_oracles() {
    let shapes = data::osd_shapes().expect("osd-shapes");
    let mut failures = Vec::new();
    let (mut polygons, mut triangles, mut poles) = (0, 0, 0);
    for shape in &shapes {
        let s = separated(&plain(&shape.soup));
        if !usable(&s) {
            continue;
        }
        polygons += 1;
        triangles += usize::from(s.is_triangles());
        poles += usize::from(s.is_triangles() && max_valence(&s) >= OPENMESH_SQRT3_VALENCES);
        failures.extend(check(&shape.name, &s, 2));
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(
        polygons >= 80 && triangles >= 10,
        "{polygons} shapes, {triangles} triangle meshes"
    );
    // loop_pole64 and loop_pole360: sqrt(3) compared with CGAL only.
    assert_eq!(poles, 2);
}

#[test]
fn production_meshes_equal_the_oracles() {
    let meshes = data::production_meshes().expect("meshes");
    let mut failures = Vec::new();
    let mut compared = 0;
    for shape in &meshes {
        let s = separated(&plain(&shape.soup));
        if !usable(&s) {
            continue;
        }
        compared += 1;
        failures.extend(check(&shape.name, &s, 1));
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(compared >= 4, "{compared} meshes compared");
}
