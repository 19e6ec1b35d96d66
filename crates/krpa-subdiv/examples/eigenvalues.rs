//! Prints the eigenvalue table of the Catmull-Clark and Loop subdivision matrices at smooth
//! interior vertices of valence 3 to 16 (the leading five eigenvalues of each), and Reif's
//! C1 test for each.
//!
//! ```text
//! cargo run -p krpa-subdiv --example eigenvalues
//! ```

use krpa_scheme::SchemeKind;
use krpa_subdiv::{SubdivisionMatrix, VertexConfig, eigenvalue_table};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    for scheme in [SchemeKind::CatmullClark, SchemeKind::Loop] {
        println!("{scheme:?}: eigenvalues of the one-ring subdivision matrix");
        println!("  n  lambda_1  lambda_2  lambda_3  lambda_4  lambda_5  C1");
        for (n, ev) in eigenvalue_table(scheme, 3..=16)? {
            let c1 = SubdivisionMatrix::new(scheme, VertexConfig::Interior { valence: n })?
                .reif()?
                .is_c1();
            let row: Vec<String> = ev.iter().take(5).map(|x| format!("{x:8.6}")).collect();
            println!(
                "{n:3}  {}  {}",
                row.join("  "),
                if c1 { "yes" } else { "no" }
            );
        }
        println!();
    }
    Ok(())
}
