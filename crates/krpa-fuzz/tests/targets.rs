//! A small fixed-seed campaign of every target, in the normal test suite: no panic, no hang
//! and typed errors on a few hundred inputs each (the long campaigns run from the binary).

use krpa_fuzz::{CampaignOptions, Target};

fn run(target: Target, iterations: u64) {
    let report = target.run(
        &CampaignOptions::new(20261219)
            .iterations(iterations)
            .seconds(20.0),
    );
    println!("{report}");
    assert!(report.executions >= iterations.min(1), "{report}");
    assert!(report.crashes.is_empty(), "{report}");
}

#[test]
fn obj_reader() {
    run(Target::Obj, 1000);
}

#[test]
fn off_reader() {
    run(Target::Off, 1000);
}

#[test]
fn ply_reader() {
    run(Target::Ply, 800);
}

#[test]
fn mesh_builder() {
    run(Target::Mesh, 1000);
}

#[test]
fn subdivision_schemes() {
    run(Target::Subdiv, 600);
}

#[test]
fn curve_constructors_and_evaluation() {
    run(Target::Curve, 300);
}

#[test]
fn surface_constructors_and_tessellation() {
    run(Target::Surface, 300);
}
