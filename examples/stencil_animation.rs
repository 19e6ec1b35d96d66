//! Layers krpa-scheme and krpa-subdiv: stencil tables. The limit surface of a refined
//! Catmull-Clark grid is a fixed linear map of the base points (OpenSubdiv's
//! `Far::StencilTable`), so animating a control point re-evaluates the surface with one
//! sparse product per frame, without refining again.
//!
//! `cargo run --example stencil_animation` lifts the centre vertex of the grid over ten frames and checks
//! the two laws that make stencils useful: the motion of the surface is linear in the
//! motion of the point, and limit points whose stencil does not use that vertex stay put (a cubic B-spline
//! surface is local: only the surface over the 4 x 4 faces around the vertex moves).

use krpa::scheme::{Options, SchemeKind};
use krpa::subdiv::{StencilTable, TopologyDescriptor, refine};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // An 8 x 8 grid of quads in the plane z = 0, vertex (i, j) at index 9 j + i.
    let base: Vec<[f64; 3]> = (0..81)
        .map(|k| [(k % 9) as f64, (k / 9) as f64, 0.0])
        .collect();
    let mut fv = Vec::new();
    for j in 0..8u32 {
        for i in 0..8u32 {
            let a = 9 * j + i;
            fv.extend([a, a + 1, a + 10, a + 9]);
        }
    }
    let d = TopologyDescriptor::new(81, &[4; 64], &fv);
    let moved = 40; // the centre vertex (4, 4)
    let levels = 2;
    let r = refine(SchemeKind::CatmullClark, Options::default(), &d, levels)?;
    let [limit, _, _] = StencilTable::limit(&r, levels, false)?;
    let n = limit.len();

    let frame = |t: f64| -> Result<Vec<[f64; 3]>, Box<dyn std::error::Error>> {
        let mut pts = base.clone();
        pts[moved] = [4.0, 4.0, t]; // lift the centre
        let mut out = vec![[0.0; 3]; n];
        limit.apply(&pts, &mut out)?;
        Ok(out)
    };
    let rest = frame(0.0)?;
    let step = frame(0.1)?;
    let uses_v0: Vec<bool> = (0..n)
        .map(|i| limit.row(i).0.contains(&(moved as u32)))
        .collect();
    let moving = uses_v0.iter().filter(|&&u| u).count();
    for k in 1..=10 {
        let t = 0.1 * f64::from(k);
        let now = frame(t)?;
        for i in 0..n {
            for c in 0..3 {
                let linear = rest[i][c] + f64::from(k) * (step[i][c] - rest[i][c]);
                assert!(
                    (now[i][c] - linear).abs() < 1e-12,
                    "frame {k}, point {i}: not linear"
                );
            }
            if !uses_v0[i] {
                assert_eq!(
                    now[i], rest[i],
                    "point {i} moved without depending on the lifted vertex"
                );
            }
        }
        let top = now.iter().map(|p| p[2]).fold(0.0, f64::max);
        println!("frame {k:2}: centre lifted to {t:.1}, highest limit point at z = {top:.4}");
    }
    println!("{n} limit points, {moving} depend on the lifted vertex, the others stay fixed");
    assert!(moving > 0 && moving < n);
    Ok(())
}
