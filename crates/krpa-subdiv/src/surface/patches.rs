//! The regular pieces of the limit surface as krpa-patch B-spline surfaces (Catmull-Clark)
//! and krpa-tri quartic Bezier triangles (Loop).

use super::LimitSurface;
use super::eval::{Piece, regular_net};
use super::tri::regular_tri_net;
use krpa_basis::{KnotVector, loop_patch_bezier_points};
use krpa_patch::BSplineSurface;
use krpa_tri::BezierTriangle;

/// The regular faces of a limit surface as bicubic B-spline surfaces, and the faces that
/// need the exact irregular evaluator (see [`LimitSurface::regular_patches`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PatchExport {
    /// `(base face, surface)`: a uniform bicubic `BSplineSurface` over `[0, 1]^2` (knots
    /// `-3 .. 4`) whose `(u, v)` is the face's.
    pub patches: Vec<(usize, BSplineSurface<[f64; 3]>)>,
    /// Loop: `(base face, triangle)`: a quartic krpa-tri `BezierTriangle` (the face's
    /// box-spline patch, [`loop_patch_bezier_points`]) whose barycentric `(u, v, w)` is
    /// `(1 - s - t, s, t)` for the face's Bfr parameters `(s, t)`: the face at `(s, t)` is
    /// `triangle.point(1 - s - t, s, t)`. Empty under Catmull-Clark.
    pub triangles: Vec<(usize, BezierTriangle<[f64; 3]>)>,
    /// Faces with a limit surface that are not one bicubic patch (next to an extraordinary
    /// vertex, a semi-sharp crease, an irregular crease or corner): evaluate them with
    /// [`LimitSurface::evaluate`].
    pub irregular: Vec<usize>,
}

impl LimitSurface {
    /// Exports every regular base face ([`is_regular`](Self::is_regular)) as a krpa-patch
    /// `BSplineSurface` (its 4 x 4 control points, with phantom points across sharp or
    /// boundary edges) and lists the faces that are not regular. Faces without a limit
    /// surface are in neither list. Under Loop the regular triangles (the same test as
    /// [`is_regular`](Self::is_regular): corners of valence 6, or on straight infinitely
    /// sharp or boundary creases, with phantom points by the parallelogram rule) are
    /// quartic box-spline patches, exported exactly as quartic Bezier triangles in
    /// [`PatchExport::triangles`] (the patch is a polynomial of degree 4; Stam, *Evaluation
    /// of Loop subdivision surfaces*, 1998, for the patch, Lai 1992 for its B-net).
    ///
    /// ```
    /// use krpa_patch::ParametricSurface;
    /// use krpa_scheme::{BoundaryInterpolation, Options, SchemeKind};
    /// use krpa_subdiv::{LimitSurface, TopologyDescriptor};
    /// let mut fv = Vec::new();
    /// for j in 0..4u32 { for i in 0..4u32 { let a = 5 * j + i; fv.extend([a, a + 1, a + 6, a + 5]); } }
    /// let p: Vec<[f64; 3]> = (0..25).map(|k| [(k % 5) as f64, (k / 5) as f64, ((k * 7) % 3) as f64]).collect();
    /// let d = TopologyDescriptor::new(25, &[4; 16], &fv);
    /// let o = Options::default().with_boundary(BoundaryInterpolation::EdgeAndCorner);
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, o, &d, &p).unwrap();
    /// let e = s.regular_patches();
    /// // A 4 x 4 grid with sharp corners: every face is regular (phantom points).
    /// assert_eq!((e.patches.len(), e.irregular.len()), (16, 0));
    /// // Under edge-only the corners are boundary vertices of one face, not regular.
    /// let s2 = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &p).unwrap();
    /// assert_eq!(s2.regular_patches().irregular, vec![0, 3, 12, 15]);
    /// let (f, b) = &e.patches[5];
    /// let q = s.evaluate(*f, 0.3, 0.6).unwrap().position;
    /// let r = b.point(0.3, 0.6);
    /// assert!((0..3).all(|k| (q[k] - r[k]).abs() < 1e-13));
    /// ```
    ///
    /// Loop:
    ///
    /// ```
    /// use krpa_scheme::{Options, SchemeKind};
    /// use krpa_subdiv::{LimitSurface, TopologyDescriptor};
    /// // A triangulated 6 x 6 grid of a torus: every vertex has valence 6.
    /// let (n, m) = (6u32, 6u32);
    /// let id = |i: u32, j: u32| (i % n) * m + (j % m);
    /// let mut fv = Vec::new();
    /// for i in 0..n { for j in 0..m {
    ///     fv.extend([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
    /// } }
    /// let p: Vec<[f64; 3]> = (0..n * m).map(|k| {
    ///     let (a, b) = ((k / m) as f64, (k % m) as f64);
    ///     let (x, y) = (a * std::f64::consts::TAU / 6.0, b * std::f64::consts::TAU / 6.0);
    ///     [(3.0 + y.cos()) * x.cos(), (3.0 + y.cos()) * x.sin(), y.sin()]
    /// }).collect();
    /// let d = TopologyDescriptor::new(36, &[3; 72], &fv);
    /// let s = LimitSurface::new(SchemeKind::Loop, Options::default(), &d, &p).unwrap();
    /// let e = s.regular_patches();
    /// assert_eq!((e.triangles.len(), e.irregular.len(), e.patches.len()), (72, 0, 0));
    /// let (f, t) = &e.triangles[7];
    /// let q = s.evaluate(*f, 0.2, 0.5).unwrap().position;
    /// let r = t.point(0.3, 0.2, 0.5);
    /// assert!((0..3).all(|k| (q[k] - r[k]).abs() < 1e-12));
    /// ```
    pub fn regular_patches(&self) -> PatchExport {
        let mut out = PatchExport {
            patches: Vec::new(),
            triangles: Vec::new(),
            irregular: Vec::new(),
        };
        for f in 0..self.num_faces() {
            if !self.has_limit(f) {
                continue;
            }
            let piece = Piece {
                face: f,
                rotation: 0,
                jac: [[1.0, 0.0], [0.0, 1.0]], // not a weight: the identity map
            };
            if self.is_loop() {
                let triangle = regular_tri_net(self.base(), self.points(), piece).and_then(|g| {
                    let degree = 4; // not a weight: the quartic patch's degree
                    BezierTriangle::new(degree, loop_patch_bezier_points(&g).to_vec()).ok()
                });
                match triangle {
                    Some(t) => out.triangles.push((f, t)),
                    None => out.irregular.push(f),
                }
                continue;
            }
            let surface = regular_net(self.base(), self.points(), piece).and_then(|g| {
                let pts: Vec<[f64; 3]> = g.iter().flat_map(|row| row.iter().copied()).collect();
                let knots = || KnotVector::new((-3..=4).map(f64::from).collect(), 3).ok();
                BSplineSurface::new(pts, 4, 4, knots()?, knots()?).ok()
            });
            match surface {
                Some(s) => out.patches.push((f, s)),
                None => out.irregular.push(f),
            }
        }
        out
    }
}
