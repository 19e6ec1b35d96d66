//! Layers krpa-mesh, krpa-scheme and krpa-subdiv: Catmull-Clark subdivision of an OBJ with
//! creases (OpenSubdiv's `t crease` tags), with limit positions and limit normals.
//!
//! `cargo run --example catmull_clark_ply [OUT_DIR] [MESH.obj]` refines the mesh (default:
//! the osd-shape `catmark_cube_creases2.obj`) two levels, writes the limit surface's
//! positions as binary PLY (`cc_limit.ply`) and, since krpa-mesh's PLY writer holds
//! positions and faces only, the same surface with its limit normals as OBJ
//! (`cc_limit.obj`). It checks that the normals are unit length and point out of the
//! closed mesh.

use krpa::mesh::obj::{ObjData, read_obj, write_obj_file};
use krpa::mesh::{SurfaceMesh, formats::write_ply_file};
use krpa::scheme::SchemeKind;
use krpa::subdiv::{MeshTopology, PrimvarRefiner, Refiner};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args
        .next()
        .map_or_else(std::env::temp_dir, std::path::PathBuf::from);
    let input = args.next().unwrap_or_else(|| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/osd-shapes/catmark_cube_creases2.obj"
        )
        .to_string()
    });
    let data = read_obj(&input)?;
    assert!(!data.tags.creases.is_empty(), "{input} has no creases");
    let (mesh, _) = SurfaceMesh::from_obj(&data, Default::default())?;
    let topo = MeshTopology::from_mesh(&mesh);
    let mut refiner = Refiner::new(SchemeKind::CatmullClark, topo.options, &topo.descriptor())?;
    let levels = 2;
    refiner.refine_uniform(levels)?;

    let primvars = PrimvarRefiner::new(&refiner);
    let refined = primvars.interpolate_all(&topo.positions)?;
    let last = &refined[levels];
    let n = last.len();
    let (mut pos, mut du, mut dv) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
    primvars.limit(levels, last, &mut pos, Some((&mut du, &mut dv)))?;

    let centroid = pos
        .iter()
        .fold([0.0; 3], |a, p| [a[0] + p[0], a[1] + p[1], a[2] + p[2]]);
    let centroid = centroid.map(|c| c / n as f64);
    let mut normals = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b) = (du[i], dv[i]);
        let c = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        assert!(len > 0.0, "vertex {i}: degenerate limit tangents");
        let nrm = c.map(|x| x / len);
        let out_dir = [
            pos[i][0] - centroid[0],
            pos[i][1] - centroid[1],
            pos[i][2] - centroid[2],
        ];
        assert!(
            nrm[0] * out_dir[0] + nrm[1] * out_dir[1] + nrm[2] * out_dir[2] > 0.0,
            "vertex {i}: normal points inward"
        );
        normals.push(nrm);
    }

    let faces = refiner.faces(levels);
    let mut surface = ObjData {
        positions: pos,
        ..ObjData::default()
    };
    for f in faces.iter() {
        surface.face_sizes.push(f.len() as u32);
        surface.face_vertices.extend_from_slice(f);
    }
    write_ply_file(out.join("cc_limit.ply"), &surface, true)?;
    surface.normals = normals;
    surface.face_normals = Some(surface.face_vertices.clone());
    write_obj_file(out.join("cc_limit.obj"), &surface)?;
    println!(
        "{input}: {} base faces -> {} limit faces, {} vertices with unit outward normals; wrote {}",
        data.face_sizes.len(),
        surface.face_sizes.len(),
        n,
        out.join("cc_limit.ply").display()
    );
    Ok(())
}
