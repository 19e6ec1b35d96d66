//! Layers krpa-mesh and krpa-patch: Sederberg and Parry's free-form deformation
//! ("Free-Form Deformation of Solid Geometric Models", SIGGRAPH 1986) of a mesh, through a
//! trivariate Bezier lattice.
//!
//! `cargo run --example ffd_mesh [OUT_DIR] [MESH.obj]` embeds the mesh (default: the
//! production mesh `Bigguy.obj`) in a lattice fitted to its bounding box, checks that the
//! undeformed lattice leaves it in place (linear precision), then bends it by moving the
//! top layer of lattice points sideways and writes `ffd_bent.obj`.

use krpa::mesh::SurfaceMesh;
use krpa::mesh::obj::{read_obj, write_obj_file};
use krpa::patch::FreeFormDeformation;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args
        .next()
        .map_or_else(std::env::temp_dir, std::path::PathBuf::from);
    let input = args.next().unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/meshes/Bigguy.obj").to_string()
    });
    let data = read_obj(&input)?;
    let (mut mesh, _) = SurfaceMesh::from_obj(&data, Default::default())?;
    let (lo, hi) = mesh.bounding_box().ok_or("empty mesh")?;
    let size = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
    let axes = [
        [size[0], 0.0, 0.0],
        [0.0, size[1], 0.0],
        [0.0, 0.0, size[2]],
    ];
    let degrees = [2, 3, 2];
    let mut ffd = FreeFormDeformation::new(lo, axes, degrees)?;

    // Linear precision: the undeformed lattice maps every point to itself.
    let before = mesh.positions().to_vec();
    let same = ffd.deformed(&before);
    let scale = size.iter().fold(0.0f64, |a, &s| a.max(s));
    for (a, b) in before.iter().zip(&same) {
        for k in 0..3 {
            assert!(
                (a[k] - b[k]).abs() <= 1e-12 * scale,
                "identity lattice moved a point"
            );
        }
    }

    // Bend: shift the lattice layers along x in proportion to the square of their height.
    for j in 0..=degrees[1] {
        let h = j as f64 / degrees[1] as f64;
        for i in 0..=degrees[0] {
            for k in 0..=degrees[2] {
                ffd.move_lattice_point(i, j, k, [0.5 * size[0] * h * h, 0.0, 0.0])?;
            }
        }
    }
    ffd.deform_mesh(&mut mesh);
    mesh.validate()?;
    // The lowest points stay where they were; the highest move the furthest.
    let after = mesh.positions();
    let (mut low_shift, mut high_shift) = (0.0f64, 0.0f64);
    for (a, b) in before.iter().zip(after) {
        let h = (a[1] - lo[1]) / size[1];
        let dx = b[0] - a[0];
        if h < 0.05 {
            low_shift = low_shift.max(dx.abs());
        }
        if h > 0.95 {
            high_shift = high_shift.max(dx);
        }
    }
    assert!(low_shift < 0.01 * size[0] && high_shift > 0.4 * size[0]);
    write_obj_file(out.join("ffd_bent.obj"), &mesh.to_obj())?;
    println!(
        "{input}: {} vertices bent; bottom moved at most {low_shift:.4}, top up to {high_shift:.4}",
        after.len()
    );
    Ok(())
}
