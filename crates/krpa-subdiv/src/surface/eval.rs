//! Exact evaluation of the Catmull-Clark limit surface at (face, u, v); Loop's is in
//! `tri.rs`, which shares the local extraction here.

use super::stam::{MAX_VALENCE, MIN_VALENCE, StamBasis, stam_patch};
use super::tri;
use crate::{Level, PrimvarRefiner, Refiner, SubdivError, TopologyDescriptor};
use krpa_basis::{bspline_matrix, matrix_weights};
use krpa_scheme::{Options, Rule, SHARPNESS_INFINITE, SchemeKind};

type P3 = [f64; 3];

/// The most local refinement steps of one evaluation. A point `2^-MAX_DEPTH` from an
/// irregular vertex (about `1e-18` of the face) takes that vertex's limit.
pub(crate) const MAX_DEPTH: usize = 60;

/// The limit surface and its derivatives at one `(face, u, v)`: `du = dP/du`,
/// `duu = d2P/du2`, `duv = d2P/du dv`, `dvv = d2P/dv2`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LimitPoint {
    /// Position.
    pub position: P3,
    /// First partial derivative along `u`.
    pub du: P3,
    /// First partial derivative along `v`.
    pub dv: P3,
    /// Second partial derivative along `u`.
    pub duu: P3,
    /// Mixed second partial derivative.
    pub duv: P3,
    /// Second partial derivative along `v`.
    pub dvv: P3,
    /// Whether the point is an irregular vertex (extraordinary, a crease end or a corner of
    /// more than one face): `du` and `dv` are then its limit tangents (OpenSubdiv's tangent
    /// masks, whose cross product is the limit normal), not parametric derivatives, and the
    /// second derivatives are zero.
    pub irregular: bool,
}

impl LimitPoint {
    /// The unit normal `du x dv / |du x dv|` (zero where the tangents are parallel or zero,
    /// as at an extraordinary vertex; see [`LimitSurface::evaluate`]).
    ///
    /// ```
    /// let p = krpa_subdiv::LimitPoint { du: [2.0, 0.0, 0.0], dv: [0.0, 3.0, 0.0], ..Default::default() };
    /// assert_eq!(p.normal(), [0.0, 0.0, 1.0]);
    /// ```
    pub fn normal(&self) -> P3 {
        let [a, b] = [self.du, self.dv];
        let n = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if l > 0.0 && l.is_finite() {
            n.map(|x| x / l)
        } else {
            [0.0; 3]
        }
    }
}

/// What can go wrong evaluating a limit surface; each variant names the face.
///
/// ```
/// use krpa_subdiv::EvalError;
/// let e = EvalError::FaceOutOfRange { face: 7, faces: 6 };
/// assert!(e.to_string().contains("face 7"));
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EvalError {
    /// A face index at or above the number of base faces.
    #[error("face {face} is out of range (the mesh has {faces} faces)")]
    FaceOutOfRange {
        /// The face given.
        face: usize,
        /// The number of base faces.
        faces: usize,
    },
    /// `(u, v)` outside the unit square, or not finite.
    #[error("face {face}: (u, v) = ({u}, {v}) is outside the unit square")]
    ParameterOutOfRange {
        /// The face.
        face: usize,
        /// The `u` given.
        u: f64,
        /// The `v` given.
        v: f64,
    },
    /// The face is tagged as a hole.
    #[error("face {face} is a hole")]
    Hole {
        /// The face.
        face: usize,
    },
    /// The face has no limit surface (a boundary face under boundary interpolation `none`).
    #[error("face {face} has no limit surface (boundary interpolation none)")]
    NoLimit {
        /// The face.
        face: usize,
    },
    /// The face or scheme is not supported by the evaluator yet.
    #[error("face {face}: {what} is not supported by the limit evaluator")]
    Unsupported {
        /// The face (0 for a scheme-wide limitation).
        face: usize,
        /// What is missing.
        what: &'static str,
    },
    /// The number of points differs from the number of base vertices.
    #[error("{found} points were given for {expected} vertices")]
    PointCount {
        /// Base vertices.
        expected: usize,
        /// Points given.
        found: usize,
    },
    /// The number of face-varying values differs from the channel's value count
    /// ([`FaceVaryingSurface::new`](crate::FaceVaryingSurface::new)).
    #[error("{found} face-varying values were given for a channel of {expected}")]
    ValueCount {
        /// The channel's value count.
        expected: usize,
        /// Values given.
        found: usize,
    },
    /// A point (or face-varying value) is not finite.
    #[error("point {index} is not finite")]
    NonFinite {
        /// Its index.
        index: usize,
    },
    /// The topology was rejected.
    #[error(transparent)]
    Subdiv(#[from] SubdivError),
    /// An inconsistency in the local refinement (a krpa bug).
    #[error("internal error: {what}")]
    Internal {
        /// What was inconsistent.
        what: &'static str,
    },
}

/// The Catmull-Clark or Loop limit surface of a base mesh, evaluated exactly at `(face, u, v)` by
/// feature-adaptive refinement (Niessner, Loop, Meyer and DeRose, TOG 31, 2012): a face is a
/// bicubic B-spline patch where its neighbourhood is regular (phantom points `2 P_0 - P_1`
/// across sharp or boundary edges), a Stam patch where one smooth extraordinary vertex is
/// its only irregularity (Stam 1998, matrices read off the engine per valence), elsewhere
/// the engine's [`Refiner`](crate::Refiner) refines its two rings once and the quadrant
/// holding `(u, v)` is evaluated in its place. Non-quads use Bfr's sub-faces.
///
/// Under [`SchemeKind::Loop`] the faces are triangles with Bfr's barycentric `(u, v)`
/// (corner 0 at `(0, 0)`, corner 1 at `(1, 0)`, corner 2 at `(0, 1)`, `u + v <= 1`):
/// regular triangles are quartic box-spline patches (krpa-basis
/// [`loop_patch_weights`](krpa_basis::loop_patch_weights)), with phantom points across
/// straight infinitely sharp or boundary creases, the rest refined locally the same way.
///
/// ```
/// use krpa_scheme::{Options, SchemeKind};
/// use krpa_subdiv::{LimitSurface, TopologyDescriptor};
/// // A 4 x 4 grid of quads over 5 x 5 points on the plane z = x + 2 y.
/// let mut fv = Vec::new();
/// for j in 0..4u32 { for i in 0..4u32 { let a = 5 * j + i; fv.extend([a, a + 1, a + 6, a + 5]); } }
/// let p: Vec<[f64; 3]> = (0..25).map(|k| { let (x, y) = ((k % 5) as f64, (k / 5) as f64); [x, y, x + 2.0 * y] }).collect();
/// let d = TopologyDescriptor::new(25, &[4; 16], &fv);
/// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &p).unwrap();
/// // Face 5 (second row, second column) is regular: the B-spline reproduces the plane.
/// let q = s.evaluate(5, 0.25, 0.5).unwrap();
/// assert!((q.position[0] - 1.25).abs() < 1e-14 && (q.position[1] - 1.5).abs() < 1e-14);
/// assert!((q.du[2] - 1.0).abs() < 1e-13 && (q.dv[2] - 2.0).abs() < 1e-13);
/// ```
#[derive(Debug)]
pub struct LimitSurface {
    refiner: Refiner,
    points: Vec<P3>,
    holes: Vec<bool>,
    /// Stam's matrices per valence (index = valence), for the valences of the base vertices
    /// and the sizes of the base faces (the valences of face points after one step).
    bases: Vec<Option<StamBasis>>,
}

/// The current piece: a quad of a level, the face corner at the piece's `(0, 0)`, and the
/// affine map from the piece's `(s, t)` to the base face's `(u, v)`:
/// `(u, v) = origin + jac (s, t)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Piece {
    pub(crate) face: usize,
    pub(crate) rotation: usize,
    pub(crate) jac: [[f64; 2]; 2],
}

/// The samples of a grid of size `k` and their basis weights, made once and shared by
/// every face of [`LimitSurface::evaluate_grids`].
struct GridPlan {
    k: usize,
    /// `(index, u, v)` of each point: the `k x k` grid, `i` fastest, or (Loop) Bfr's
    /// triangle grid.
    samples: Vec<(usize, f64, f64)>,
    /// Catmull-Clark: the B-spline weights at `i / (k - 1)` for `i < k` (`u` and `v` alike).
    weights: Vec<[[f64; 4]; 3]>,
    /// Loop: the power-form monomials of each sample, by its index.
    monomials: Vec<tri::Monomials>,
}

impl LimitSurface {
    /// The limit surface of `descriptor` under `scheme` and `options` with base points
    /// `points` (one per vertex).
    ///
    /// # Errors
    /// [`EvalError::Unsupported`] for schemes other than Catmull-Clark and Loop (Loop
    /// needs triangles: other faces are the engine's [`SubdivError`]),
    /// [`EvalError::PointCount`], [`EvalError::NonFinite`], and the topology's
    /// [`SubdivError`]s.
    ///
    /// ```
    /// use krpa_scheme::{Options, SchemeKind};
    /// use krpa_subdiv::{EvalError, LimitSurface, TopologyDescriptor};
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let e = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &[[0.0; 3]; 3]).unwrap_err();
    /// assert_eq!(e, EvalError::PointCount { expected: 4, found: 3 });
    /// ```
    pub fn new(
        scheme: SchemeKind,
        options: Options,
        descriptor: &TopologyDescriptor<'_>,
        points: &[P3],
    ) -> Result<Self, EvalError> {
        if !matches!(scheme, SchemeKind::CatmullClark | SchemeKind::Loop) {
            return Err(EvalError::Unsupported {
                face: 0,
                what: "a scheme other than Catmull-Clark and Loop",
            });
        }
        let refiner = Refiner::new(scheme, options, descriptor)?;
        let n = refiner.level(0).num_vertices();
        if points.len() != n {
            return Err(EvalError::PointCount {
                expected: n,
                found: points.len(),
            });
        }
        if let Some(index) = points.iter().position(|p| p.iter().any(|x| !x.is_finite())) {
            return Err(EvalError::NonFinite { index });
        }
        let mut holes = vec![false; refiner.level(0).num_faces()];
        for &h in descriptor.holes {
            if let Some(x) = holes.get_mut(h as usize) {
                *x = true;
            }
        }
        let base = refiner.level(0);
        let mut bases: Vec<Option<StamBasis>> = Vec::new();
        let valences = (0..base.num_vertices())
            .map(|v| base.vertex_faces(v).len())
            .chain((0..base.num_faces()).map(|f| base.face_vertices(f).len()));
        // Loop: the vertex valences (refinement makes no new extraordinary vertices).
        let loop_scheme = scheme == SchemeKind::Loop;
        let regular = if loop_scheme { 6 } else { 4 }; // not a weight: regular valences
        for n in valences {
            if (MIN_VALENCE..=MAX_VALENCE).contains(&n) && n != regular {
                if bases.len() <= n {
                    bases.resize(n + 1, None);
                }
                if bases[n].is_none() {
                    bases[n] = Some(if loop_scheme {
                        StamBasis::new_loop(n, options)?
                    } else {
                        StamBasis::new(n, options)?
                    });
                }
            }
        }
        Ok(Self {
            refiner,
            points: points.to_vec(),
            holes,
            bases,
        })
    }

    /// The number of base faces.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &[[0.0; 3]; 4]).unwrap();
    /// assert_eq!(s.num_faces(), 1);
    /// ```
    pub fn num_faces(&self) -> usize {
        self.refiner.level(0).num_faces()
    }

    /// Whether base face `face` has a limit surface (it exists, is not a hole and not a
    /// boundary face under boundary interpolation none).
    ///
    /// ```
    /// # use krpa_scheme::{BoundaryInterpolation, Options, SchemeKind}; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let o = Options::default().with_boundary(BoundaryInterpolation::None);
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, o, &d, &[[0.0; 3]; 4]).unwrap();
    /// assert!(!s.has_limit(0) && !s.has_limit(1));
    /// ```
    pub fn has_limit(&self, face: usize) -> bool {
        self.check_face(face).is_ok()
    }

    /// Whether base face `face` is one bicubic B-spline patch (its 4 x 4 neighbourhood is
    /// regular, with phantom points across infinitely sharp or boundary edges): the faces
    /// a patch export can hand over as they are. Other faces are evaluated by local
    /// refinement.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let d = TopologyDescriptor::new(8, &[4; 6], &fv);
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &p).unwrap();
    /// assert!(!s.is_regular(0)); // every corner of a cube has valence 3
    /// ```
    pub fn is_regular(&self, face: usize) -> bool {
        if self.is_loop() {
            return self.check_face(face).is_ok()
                && tri::is_regular(&self.refiner, &self.points, face);
        }
        self.check_face(face).is_ok()
            && regular_net(
                self.refiner.level(0),
                &self.points,
                Piece {
                    face,
                    rotation: 0,
                    jac: [[1.0, 0.0], [0.0, 1.0]],
                },
            )
            .is_some()
    }

    /// Loop: `samples` (`(index, u, v)`) of triangle `face` into `out[index]`, sharing the
    /// local refinement between them.
    pub(crate) fn evaluate_triangle_samples(
        &self,
        face: usize,
        samples: &[(usize, f64, f64)],
        out: &mut [LimitPoint],
    ) -> Result<(), EvalError> {
        self.check_face(face)?;
        tri::evaluate_samples(
            &self.refiner,
            &self.points,
            &self.bases,
            face,
            samples,
            None,
            out,
        )
    }

    /// Whether the scheme is Loop (triangles, barycentric `(u, v)`).
    pub(crate) fn is_loop(&self) -> bool {
        self.refiner.scheme() == SchemeKind::Loop
    }

    /// The subdivision scheme of the surface.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(3, &[3], &[0, 1, 2]);
    /// let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    /// let s = LimitSurface::new(SchemeKind::Loop, Options::default(), &d, &p).unwrap();
    /// assert_eq!(s.scheme(), SchemeKind::Loop);
    /// ```
    pub fn scheme(&self) -> SchemeKind {
        self.refiner.scheme()
    }

    pub(crate) fn base(&self) -> &Level {
        self.refiner.level(0)
    }

    #[cfg(feature = "patch")]
    pub(crate) fn points(&self) -> &[P3] {
        &self.points
    }

    fn check_face(&self, face: usize) -> Result<(), EvalError> {
        let l = self.refiner.level(0);
        if face >= l.num_faces() {
            return Err(EvalError::FaceOutOfRange {
                face,
                faces: l.num_faces(),
            });
        }
        if self.holes[face] {
            return Err(EvalError::Hole { face });
        }
        if l.is_face_hole(face) {
            return Err(EvalError::NoLimit { face });
        }
        Ok(())
    }

    /// The number of sub-faces of base face `face` in OpenSubdiv Bfr's parameterisation: 1
    /// for a quad, `n` for an `n`-gon (one unit-square sub-face per corner), 0 for a face out
    /// of range.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(5, &[5], &[0, 1, 2, 3, 4]);
    /// let p: Vec<[f64; 3]> = (0..5).map(|i| { let a = i as f64 * 1.2566; [a.cos(), a.sin(), 0.0] }).collect();
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &p).unwrap();
    /// assert_eq!((s.num_subfaces(0), s.num_subfaces(1)), (5, 0));
    /// ```
    pub fn num_subfaces(&self, face: usize) -> usize {
        let l = self.refiner.level(0);
        let whole = if self.is_loop() { 3 } else { 4 }; // not a weight: face sizes
        match l.num_faces() > face {
            true if l.face_vertices(face).len() == whole => 1,
            true => l.face_vertices(face).len(),
            false => 0,
        }
    }

    /// Bfr's `(u, v)` of an `n`-gon to its sub-face and the normalised `(s, t)` in it: the
    /// face's domain is a grid of tiles `udim` wide (`udim = 2` for `n < 5`, 3 for
    /// `5 <= n < 10`, else `1 + floor(sqrt(n - 1))`), sub-face `k` is the half-tile
    /// `[k % udim, k % udim + 1/2] x [k / udim, k / udim + 1/2]` and `(s, t)` is twice the
    /// offset in it (OpenSubdiv `Bfr::Parameterization`, type `QUAD_SUBFACES`).
    fn subface_of(&self, face: usize, u: f64, v: f64) -> Result<(usize, f64, f64), EvalError> {
        let n = self.refiner.level(0).face_vertices(face).len();
        let udim = subface_udim(n);
        let out = EvalError::ParameterOutOfRange { face, u, v };
        if !(u >= 0.0 && v >= 0.0 && u.is_finite() && v.is_finite()) {
            return Err(out);
        }
        let (ti, tj) = (u.floor(), v.floor());
        let (s, t) = ((u - ti) + (u - ti), (v - tj) + (v - tj));
        let k = tj as usize * udim + ti as usize;
        if ti as usize >= udim || k >= n || s > 1.0 || t > 1.0 {
            return Err(out);
        }
        Ok((k, s, t))
    }

    /// The limit surface at the normalised `(s, t)` of sub-face `sub` of base face `face`:
    /// for an `n`-gon sub-face `k` is the quad of the first refinement at corner `k`, `s`
    /// running from the corner to the middle of edge `k` (to corner `k + 1`) and `t` to the
    /// middle of edge `k - 1` (Bfr's sub-face orientation); for a quad, sub-face 0 is the
    /// face. Derivatives are with respect to `(s, t)`.
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate); [`EvalError::ParameterOutOfRange`] for a sub-face
    /// index at or above [`num_subfaces`](Self::num_subfaces).
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(5, &[5], &[0, 1, 2, 3, 4]);
    /// let p: Vec<[f64; 3]> = (0..5).map(|i| { let a = i as f64 * 1.2566; [a.cos(), a.sin(), 0.0] }).collect();
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &p).unwrap();
    /// // Sub-face 3 of the pentagon is Bfr's tile (0, 1): (u, v) = (0, 1) + (s, t) / 2.
    /// let a = s.evaluate_subface(0, 3, 0.5, 0.25).unwrap();
    /// let b = s.evaluate(0, 0.25, 1.125).unwrap();
    /// assert_eq!(a.position, b.position);
    /// // All sub-faces meet at the face's centre.
    /// let c = s.evaluate_subface(0, 1, 1.0, 1.0).unwrap().position;
    /// assert!((c[0] - s.evaluate_subface(0, 4, 1.0, 1.0).unwrap().position[0]).abs() < 1e-14);
    /// ```
    pub fn evaluate_subface(
        &self,
        face: usize,
        sub: usize,
        s: f64,
        t: f64,
    ) -> Result<LimitPoint, EvalError> {
        self.check_face(face)?;
        let n = self.num_subfaces(face);
        if sub >= n || !(0.0..=1.0).contains(&s) || !(0.0..=1.0).contains(&t) {
            return Err(EvalError::ParameterOutOfRange { face, u: s, v: t });
        }
        if n == 1 {
            return self.evaluate(face, s, t);
        }
        let mut out = [LimitPoint::default()];
        self.subface_samples(face, sub..sub + 1, &[(0, s, t)], &mut out)?;
        let [p] = out;
        Ok(p)
    }

    /// Evaluates `samples` (`(index, s, t)`) on each sub-face in `subs` of the non-quad
    /// `face` into consecutive blocks of `out` (`samples.len()` points each): one local
    /// refinement of the face's neighbourhood for all of them, then the child quad at each
    /// corner.
    fn subface_samples(
        &self,
        face: usize,
        subs: core::ops::Range<usize>,
        samples: &[(usize, f64, f64)],
        out: &mut [LimitPoint],
    ) -> Result<(), EvalError> {
        let base = self.refiner.level(0);
        let piece = Piece {
            face,
            rotation: 0,
            jac: [[1.0, 0.0], [0.0, 1.0]],
        };
        let local = extract(&self.refiner, base, &self.points, piece)?;
        let mut r = local.refiner;
        r.refine_uniform(1)?;
        let pts = PrimvarRefiner::new(&r).interpolate(1, &local.points)?;
        let start = corner_offset(&r, local.face);
        let m = samples.len();
        let mut next = Vec::new();
        // Every sub-face enters the hierarchy, with or without samples, so that its shape
        // (and so every value) does not depend on which sub-faces are asked for.
        for sub in 0..self.num_subfaces(face) {
            let (child, rotation) = corner_child(&r, local.face, start, sub)?;
            let child = Piece {
                face: child,
                rotation,
                jac: [[1.0, 0.0], [0.0, 1.0]],
            };
            let mine = if subs.contains(&sub) {
                let first = (sub - subs.start) * m;
                samples.iter().map(|&(n, s, t)| (first + n, s, t)).collect()
            } else {
                Vec::new()
            };
            place_child(
                &self.bases,
                r.level(1),
                &pts,
                child,
                mine,
                out,
                1,
                &mut next,
            );
        }
        refine_pending(&self.bases, r, pts, next, out, 1)
    }

    /// The limit surface on a `k x k` grid of base face `face` (`u = i / (k - 1)`,
    /// `v = j / (k - 1)`, `i` fastest; for Loop Bfr's triangle grid, the `k (k + 1) / 2`
    /// points `i + j <= k - 1` in rows of increasing `j`), equal point for point to
    /// [`evaluate`](Self::evaluate) but sharing the local refinement between the points:
    /// an irregular face's local hierarchy (the pending pieces of each level refined
    /// together, the same for any samples) is built once for all of them. For an
    /// `n`-gon, `n` such grids, one per sub-face in corner order, over the normalised
    /// `(s, t)` of [`evaluate_subface`](Self::evaluate_subface) (the layout of
    /// OpenSubdiv Bfr's tessellations), equal to it point for point.
    ///
    /// # Errors
    /// As [`evaluate`](Self::evaluate); [`EvalError::Unsupported`] for `k` below 2 or above
    /// 4096.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(8, &[4; 6], &fv), &p).unwrap();
    /// let g = s.evaluate_grid(2, 9).unwrap();
    /// assert_eq!(g.len(), 81);
    /// assert_eq!(g[10], s.evaluate(2, 0.125, 0.125).unwrap());
    /// ```
    pub fn evaluate_grid(&self, face: usize, k: usize) -> Result<Vec<LimitPoint>, EvalError> {
        self.check_face(face)?;
        let plan = self.grid_plan(k).ok_or(EvalError::Unsupported {
            face,
            what: "a grid size outside 2 to 4096",
        })?;
        self.grid_with(face, &plan)
    }

    /// The samples and basis weights of a grid of size `k`, or `None` for `k` outside 2 to
    /// 4096.
    fn grid_plan(&self, k: usize) -> Option<GridPlan> {
        if !(2..=4096).contains(&k) {
            return None;
        }
        let h = 1.0 / (k - 1) as f64;
        let samples: Vec<(usize, f64, f64)> = if self.is_loop() {
            // Bfr's triangle grid: the points i + j <= k - 1, in rows of increasing j.
            (0..k)
                .flat_map(|j| (0..k - j).map(move |i| (i, j)))
                .enumerate()
                .map(|(n, (i, j))| (n, i as f64 * h, j as f64 * h))
                .collect()
        } else {
            (0..k * k)
                .map(|n| (n, (n % k) as f64 * h, (n / k) as f64 * h))
                .collect()
        };
        let (weights, monomials) = if self.is_loop() {
            let m = samples
                .iter()
                .map(|&(_, u, v)| krpa_basis::loop_monomial_derivatives(u, v))
                .collect();
            (Vec::new(), m)
        } else {
            let w = (0..k).map(|i| bspline_weights(i as f64 * h)).collect();
            (w, Vec::new())
        };
        Some(GridPlan {
            k,
            samples,
            weights,
            monomials,
        })
    }

    /// [`evaluate_grid`](Self::evaluate_grid) of a checked `face` with a precomputed plan.
    fn grid_with(&self, face: usize, plan: &GridPlan) -> Result<Vec<LimitPoint>, EvalError> {
        let (k, samples) = (plan.k, plan.samples.as_slice());
        if self.is_loop() {
            let mut out = vec![LimitPoint::default(); samples.len()];
            tri::evaluate_samples(
                &self.refiner,
                &self.points,
                &self.bases,
                face,
                samples,
                Some(&plan.monomials),
                &mut out,
            )?;
            return Ok(out);
        }
        let subs = self.num_subfaces(face);
        if subs != 1 {
            // One k x k grid per sub-face in corner order, (s, t) = (i, j) / (k - 1).
            let mut out = vec![LimitPoint::default(); subs * k * k];
            self.subface_samples(face, 0..subs, samples, &mut out)?;
            return Ok(out);
        }
        let piece = Piece {
            face,
            rotation: 0,
            jac: [[1.0, 0.0], [0.0, 1.0]],
        };
        let base = self.refiner.level(0);
        if let Some(g) = regular_net(base, &self.points, piece) {
            // The grid's rows share their v: the net is contracted along v once per row,
            // the same arithmetic as `bspline_point` at each point.
            let mut out = Vec::with_capacity(k * k);
            for wv in &plan.weights {
                let col = bspline_columns(&g, wv);
                out.extend(
                    plan.weights
                        .iter()
                        .map(|wu| bspline_from_columns(&col, wu, piece.jac)),
                );
            }
            return Ok(out);
        }
        let mut out = vec![LimitPoint::default(); k * k];
        if let Some(mut sp) = stam_patch(base, &self.points, piece, &self.bases) {
            for &(n, u, v) in samples {
                out[n] = sp.evaluate(u, v, MAX_DEPTH);
            }
            return Ok(out);
        }
        self.adaptive_samples(face, samples, &mut out)?;
        Ok(out)
    }

    /// Evaluates `samples` (`(index, u, v)`) of the quad `face`, which is neither a regular
    /// nor a Stam patch, into `out[index]` through the face's local hierarchy
    /// ([`refine_pending`]), whose shape does not depend on the samples: one point
    /// ([`evaluate`](Self::evaluate)) and a grid get the same values, bit for bit.
    fn adaptive_samples(
        &self,
        face: usize,
        samples: &[(usize, f64, f64)],
        out: &mut [LimitPoint],
    ) -> Result<(), EvalError> {
        let base = self.refiner.level(0);
        let piece = Piece {
            face,
            rotation: 0,
            jac: [[1.0, 0.0], [0.0, 1.0]],
        };
        let local = extract(&self.refiner, base, &self.points, piece)?;
        let pending = vec![Pending {
            piece: Piece {
                face: local.face,
                ..piece
            },
            samples: samples.to_vec(),
        }];
        split_pending(&self.bases, local, pending, out, 0)
    }

    /// [`evaluate_grid`](Self::evaluate_grid) for each of `faces`, in parallel over the
    /// faces with the `rayon` feature (on rayon's current pool); the results are the same
    /// for any number of threads.
    ///
    /// # Errors
    /// The first error of [`evaluate_grid`](Self::evaluate_grid) in face order.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(8, &[4; 6], &fv), &p).unwrap();
    /// let all = s.evaluate_grids(&[0, 3, 5], 5).unwrap();
    /// assert_eq!(all[1], s.evaluate_grid(3, 5).unwrap());
    /// assert!(s.evaluate_grids(&[0, 6], 5).is_err());
    /// ```
    pub fn evaluate_grids(
        &self,
        faces: &[usize],
        k: usize,
    ) -> Result<Vec<Vec<LimitPoint>>, EvalError> {
        // The samples and weights are the same for every face: made once.
        let Some(plan) = self.grid_plan(k) else {
            return faces.iter().map(|&f| self.evaluate_grid(f, k)).collect();
        };
        let one = |&f: &usize| {
            self.check_face(f)?;
            self.grid_with(f, &plan)
        };
        #[cfg(feature = "rayon")]
        {
            use rayon::prelude::*;
            // Faces differ in cost by two orders of magnitude (a regular patch against a
            // face along a semi-sharp crease), and neighbours alike: runs of at most 16
            // faces keep the work stealing fine-grained enough to balance the threads.
            let run = 16; // not a weight: a chunk length
            faces.par_iter().with_max_len(run).map(one).collect()
        }
        #[cfg(not(feature = "rayon"))]
        {
            faces.iter().map(one).collect()
        }
    }

    /// The limit surface at `(u, v)` of base face `face` (`u`, `v` in `[0, 1]`; for Loop
    /// barycentric, `u, v >= 0`, `u + v <= 1`, the point `(1 - u - v) c0 + u c1 + v c2` of
    /// the domain triangle), with its first and second partial derivatives. On an `n`-gon `(u, v)` is Bfr's: sub-face `k`
    /// is the half-tile at `(k % udim, k / udim)` (see
    /// [`evaluate_subface`](Self::evaluate_subface)), and the derivatives are with respect to
    /// these `(u, v)` (twice the sub-face's).
    ///
    /// At an extraordinary vertex (a corner of the face with `(u, v)` at it; likewise at a
    /// crease end or a corner of more than one face) the position is exact, `du` and `dv`
    /// are the vertex's limit tangents and [`LimitPoint::irregular`] is set: the parametric
    /// derivatives there are zero for valence 3 and unbounded above 4 (they scale as `(2 lambda)^k` with `lambda` the
    /// subdominant eigenvalue, see [`SubdivisionMatrix`](crate::SubdivisionMatrix)).
    /// At darts and at boundary vertices with other than the regular number of faces (2
    /// for Catmull-Clark, 3 for Loop), where OpenSubdiv's masks are not the limit, the
    /// position and the tangents come from the eigen-analysis of the vertex's own one-ring
    /// subdivision matrix (dominant and subdominant left eigenvectors, once the sharpness
    /// has decayed), so the normal is the limit of the normals along the face
    /// (`tests/surface_corner_normals.rs`). At interior vertices of valence 2 the tangents
    /// are still the masks of the last local level, and not exact.
    ///
    /// Precision: within `2^-k` of an irregular vertex the point is found at depth `k` of
    /// the local refinement, where the control points differ by about `2^-k` of the face;
    /// positions keep full precision, first derivatives lose about `k` bits and second
    /// derivatives about `2k` bits (past depth 20 the second derivatives are rounding noise).
    /// Stam's eigenbasis evaluation, which avoids this, is not built.
    ///
    /// # Errors
    /// [`EvalError::FaceOutOfRange`], [`EvalError::ParameterOutOfRange`],
    /// [`EvalError::Hole`], [`EvalError::NoLimit`].
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &p).unwrap();
    /// assert!(matches!(s.evaluate(0, 1.5, 0.0), Err(EvalError::ParameterOutOfRange { face: 0, .. })));
    /// assert!(matches!(s.evaluate(3, 0.5, 0.5), Err(EvalError::FaceOutOfRange { face: 3, faces: 1 })));
    /// // A single quad with edge-only boundaries: the corners are smooth boundary points.
    /// let c = s.evaluate(0, 0.5, 0.5).unwrap();
    /// assert!((c.position[0] - 0.5).abs() < 1e-14 && (c.position[1] - 0.5).abs() < 1e-14);
    /// ```
    pub fn evaluate(&self, face: usize, u: f64, v: f64) -> Result<LimitPoint, EvalError> {
        self.check_face(face)?;
        if self.is_loop() {
            // Barycentric (u, v): u, v >= 0 and u + v <= 1, up to rounding of the sum.
            let slack = 4.0 * f64::EPSILON; // not a weight: rounding of u + v
            if !(u >= 0.0 && v >= 0.0 && u + v <= 1.0 + slack) {
                return Err(EvalError::ParameterOutOfRange { face, u, v });
            }
            let mut out = [LimitPoint::default()];
            tri::evaluate_samples(
                &self.refiner,
                &self.points,
                &self.bases,
                face,
                &[(0, u, v)],
                None,
                &mut out,
            )?;
            let [p] = out;
            return Ok(p);
        }
        if self.num_subfaces(face) != 1 {
            let (k, s, t) = self.subface_of(face, u, v)?;
            let mut p = self.evaluate_subface(face, k, s, t)?;
            // d(s, t) / d(u, v) = 2.
            let two = |x: P3| x.map(|c| c + c);
            let four = |x: P3| two(two(x));
            if !p.irregular {
                (p.du, p.dv) = (two(p.du), two(p.dv));
                (p.duu, p.duv, p.dvv) = (four(p.duu), four(p.duv), four(p.dvv));
            }
            return Ok(p);
        }
        if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
            return Err(EvalError::ParameterOutOfRange { face, u, v });
        }
        let base = self.refiner.level(0);
        let piece = Piece {
            face,
            rotation: 0,
            jac: [[1.0, 0.0], [0.0, 1.0]],
        };
        // Level 0 is evaluated in place; deeper levels live in the face's local hierarchy.
        if let Some(q) = regular_patch(base, &self.points, piece, u, v) {
            return Ok(q);
        }
        if let Some(mut sp) = stam_patch(base, &self.points, piece, &self.bases) {
            return Ok(sp.evaluate(u, v, MAX_DEPTH));
        }
        let mut out = [LimitPoint::default()];
        self.adaptive_samples(face, &[(0, u, v)], &mut out)?;
        let [p] = out;
        Ok(p)
    }
}

pub(crate) fn mul(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    let mut c = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    c
}

/// The quadrant of `(s, t)` (the piece corner it lies at), the coordinates in the child
/// piece, and the Jacobian `d(s, t) / d(s', t')`.
fn quadrant(s: f64, t: f64) -> (usize, f64, f64, [[f64; 2]; 2]) {
    // The piece corners split the unit square at its middle; each child piece is the
    // quadrant scaled by two (the Jacobian scales by a half).
    let h = 0.5; // not a weight: the middle of the unit square
    let (u, v, w, z) = (s + s, t + t, (1.0 - s) + (1.0 - s), (1.0 - t) + (1.0 - t));
    match (s >= h, t >= h) {
        (false, false) => (0, u, v, [[h, 0.0], [0.0, h]]),
        (true, false) => (1, v, w, [[0.0, -h], [h, 0.0]]),
        (true, true) => (2, w, z, [[-h, 0.0], [0.0, -h]]),
        (false, true) => (3, z, u, [[0.0, h], [-h, 0.0]]),
    }
}

/// The deepest level of a face's shared local hierarchy ([`refine_pending`]); past it, and
/// once the sharpness around every pending piece has settled, each piece with samples goes
/// on alone ([`descend`]).
const SHARED_DEPTH: usize = 16; // not a weight: a refinement depth

/// A piece of a face's local hierarchy that is neither a regular nor a Stam patch, with the
/// samples (`(index, s, t)` in the piece) that fall in it.
struct Pending {
    piece: Piece,
    samples: Vec<(usize, f64, f64)>,
}

/// The Jacobian `d(s, t) / d(s', t')` of quadrant `k` (see [`quadrant`]).
fn quadrant_jac(k: usize) -> [[f64; 2]; 2] {
    let h = 0.5; // not a weight: the middle of the unit square
    match k {
        0 => [[h, 0.0], [0.0, h]],
        1 => [[0.0, -h], [h, 0.0]],
        2 => [[-h, 0.0], [0.0, -h]],
        _ => [[0.0, h], [-h, 0.0]],
    }
}

/// Child `child` of level 1 of a local hierarchy at `depth`: its `samples` are evaluated
/// in place when it is a regular or a Stam patch, else it is pushed onto `next` (with or
/// without samples).
#[allow(clippy::too_many_arguments)]
fn place_child(
    bases: &[Option<StamBasis>],
    lev1: &Level,
    pts: &[P3],
    child: Piece,
    samples: Vec<(usize, f64, f64)>,
    out: &mut [LimitPoint],
    depth: usize,
    next: &mut Vec<Pending>,
) {
    if let Some(g) = regular_net(lev1, pts, child) {
        for &(n, s, t) in &samples {
            out[n] = bspline_point(&g, s, t, child.jac);
        }
    } else if let Some(mut sp) = stam_patch(lev1, pts, child, bases) {
        for &(n, s, t) in &samples {
            out[n] = sp.evaluate(s, t, MAX_DEPTH - depth);
        }
    } else {
        next.push(Pending {
            piece: child,
            samples,
        });
    }
}

/// Whether the rules around the piece have settled: no semi-sharp vertex or edge at its
/// corners (further refinement then only resolves the irregular vertices themselves).
fn settled_piece(lev: &Level, piece: Piece) -> bool {
    let settled = |x: f32| x == 0.0 || x >= SHARPNESS_INFINITE;
    lev.face_vertices(piece.face).iter().all(|&v| {
        settled(lev.vertex_sharpness(v as usize))
            && lev
                .vertex_edges(v as usize)
                .iter()
                .all(|&e| settled(lev.edge_sharpness(e as usize)))
    })
}

/// Refines the `pending` pieces of level 0 of `local` (at `depth`) together, one step for
/// all of them, and goes on with their children ([`refine_pending`]).
fn split_pending(
    bases: &[Option<StamBasis>],
    local: Local,
    pending: Vec<Pending>,
    out: &mut [LimitPoint],
    depth: usize,
) -> Result<(), EvalError> {
    let mut r = local.refiner;
    r.refine_uniform(1)?;
    let pts = PrimvarRefiner::new(&r).interpolate(1, &local.points)?;
    // The first face-vertex of each face of level 0 (`corner_offset` for all at once).
    let lev0 = r.level(0);
    let mut starts = Vec::with_capacity(lev0.num_faces());
    let mut acc = 0;
    for f in 0..lev0.num_faces() {
        starts.push(acc);
        acc += lev0.face_vertices(f).len();
    }
    let mut next = Vec::new();
    for p in pending {
        let mut inside: [Vec<(usize, f64, f64)>; 4] = Default::default();
        for &(n, s, t) in &p.samples {
            let (q, s2, t2, _) = quadrant(s, t);
            inside[q].push((n, s2, t2));
        }
        for (k, samples) in inside.into_iter().enumerate() {
            let fc = (p.piece.rotation + k) % 4;
            let (child, rotation) = corner_child(&r, p.piece.face, starts[p.piece.face], fc)?;
            let child = Piece {
                face: child,
                rotation,
                jac: mul(p.piece.jac, quadrant_jac(k)),
            };
            place_child(
                bases,
                r.level(1),
                &pts,
                child,
                samples,
                out,
                depth + 1,
                &mut next,
            );
        }
    }
    refine_pending(bases, r, pts, next, out, depth + 1)
}

/// The pieces `pending` of level 1 of `r` (points `pts`, at `depth`): while the sharpness
/// around some of them has not settled, their two rings are extracted together as one
/// local mesh and refined together ([`split_pending`]; the feature-adaptive refinement of
/// one face, as OpenSubdiv Far refines only a selection of faces), whether or not they hold
/// samples, so that the hierarchy does not depend on the samples asked for. Then each piece
/// with samples goes on in its own two rings ([`descend`]): what is left are the points
/// next to irregular vertices, whose pieces never become regular.
fn refine_pending(
    bases: &[Option<StamBasis>],
    r: Refiner,
    pts: Vec<P3>,
    mut pending: Vec<Pending>,
    out: &mut [LimitPoint],
    depth: usize,
) -> Result<(), EvalError> {
    if pending.is_empty() {
        return Ok(());
    }
    let lev1 = r.level(1);
    if depth >= SHARED_DEPTH || pending.iter().all(|p| settled_piece(lev1, p.piece)) {
        for p in &pending {
            alone(bases, &r, &pts, p.piece, &p.samples, out, depth)?;
        }
        return Ok(());
    }
    let seeds: Vec<u32> = pending.iter().map(|p| p.piece.face as u32).collect();
    let local = extract_many(&r, lev1, &pts, &seeds)?;
    for (i, p) in pending.iter_mut().enumerate() {
        p.piece.face = i;
    }
    drop((r, pts));
    split_pending(bases, local, pending, out, depth)
}

/// Evaluates `samples` (`(index, s, t)` in the piece) into `out`, refining the piece once
/// for all of them when it is not regular.
fn descend(
    bases: &[Option<StamBasis>],
    local: Local,
    piece: Piece,
    samples: &[(usize, f64, f64)],
    out: &mut [LimitPoint],
    depth: usize,
) -> Result<(), EvalError> {
    let lev = local.refiner.level(0);
    let regular = regular_net(lev, &local.points, piece);
    let mut stam = if regular.is_none() && depth < MAX_DEPTH {
        stam_patch(lev, &local.points, piece, bases)
    } else {
        None
    };
    let mut rest = Vec::new();
    for &(n, s, t) in samples {
        let force = depth >= MAX_DEPTH;
        if let Some(q) = corner_limit(&local.refiner, 0, &local.points, piece, s, t, force)? {
            out[n] = q;
        } else if let Some(g) = &regular {
            out[n] = bspline_point(g, s, t, piece.jac);
        } else if let Some(sp) = &mut stam {
            out[n] = sp.evaluate(s, t, MAX_DEPTH - depth);
        } else if force {
            // Within 2^-60 of an irregular vertex: its limit.
            let (k, _, _, _) = quadrant(s, t);
            let c = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)][k];
            out[n] = corner_limit(&local.refiner, 0, &local.points, piece, c.0, c.1, true)?.ok_or(
                EvalError::Internal {
                    what: "no limit at the last level",
                },
            )?;
        } else {
            rest.push((n, s, t));
        }
    }
    if rest.is_empty() {
        return Ok(());
    }
    let mut r = local.refiner;
    r.refine_uniform(1)?;
    let pts = PrimvarRefiner::new(&r).interpolate(1, &local.points)?;
    let start = corner_offset(&r, piece.face);
    for k in 0..4 {
        let mut inside = Vec::new();
        let mut jc = [[0.0; 2]; 2];
        for &(n, s, t) in &rest {
            let (q, s2, t2, j) = quadrant(s, t);
            if q == k {
                inside.push((n, s2, t2));
                jc = j;
            }
        }
        if inside.is_empty() {
            continue;
        }
        let fc = (piece.rotation + k) % 4;
        let (child, rotation) = corner_child(&r, piece.face, start, fc)?;
        let next = Piece {
            face: child,
            rotation,
            jac: mul(piece.jac, jc),
        };
        eval_child(bases, &r, &pts, next, &inside, out, depth + 1)?;
    }
    Ok(())
}

/// The index of `face`'s first face-vertex in level 0 of `r` (the `start` that
/// [`Refinement::face_child_faces`](crate::Refinement::face_child_faces) takes).
pub(crate) fn corner_offset(r: &Refiner, face: usize) -> usize {
    let lev0 = r.level(0);
    (0..face).map(|f| lev0.face_vertices(f).len()).sum()
}

/// After one step of `r`: the child face of level-0 `face` at its corner `corner` (`start`
/// from [`corner_offset`]), and the position in that child of the corner's child vertex
/// (the child's rotation).
pub(crate) fn corner_child(
    r: &Refiner,
    face: usize,
    start: usize,
    corner: usize,
) -> Result<(usize, usize), EvalError> {
    let corners = r.level(0).face_vertices(face);
    let child = r
        .refinement(0)
        .face_child_faces(face, start, corners.len())
        .nth(corner)
        .ok_or(EvalError::Internal {
            what: "no child face",
        })?;
    let v = *corners.get(corner).ok_or(EvalError::Internal {
        what: "no such corner",
    })?;
    let vc = r.refinement(0).vertex_child_vertex(v as usize) as u32;
    let rotation = r
        .level(1)
        .face_vertices(child)
        .iter()
        .position(|&x| x == vc)
        .ok_or(EvalError::Internal {
            what: "child face misses its corner",
        })?;
    Ok((child, rotation))
}

/// Evaluates `samples` of `piece`, a face of level 1 of `r` (points `pts`) at `depth`: in
/// place when it is a regular or a Stam patch (its two rings lie in the refined
/// neighbourhood), else in its own extracted neighbourhood.
fn eval_child(
    bases: &[Option<StamBasis>],
    r: &Refiner,
    pts: &[P3],
    piece: Piece,
    samples: &[(usize, f64, f64)],
    out: &mut [LimitPoint],
    depth: usize,
) -> Result<(), EvalError> {
    let lev1 = r.level(1);
    if let Some(g) = regular_net(lev1, pts, piece) {
        for &(n, s, t) in samples {
            out[n] = bspline_point(&g, s, t, piece.jac);
        }
        return Ok(());
    }
    if let Some(mut sp) = stam_patch(lev1, pts, piece, bases) {
        for &(n, s, t) in samples {
            out[n] = sp.evaluate(s, t, MAX_DEPTH - depth);
        }
        return Ok(());
    }
    alone(bases, r, pts, piece, samples, out, depth)
}

/// Evaluates `samples` of `piece`, a face of level 1 of `r` (points `pts`) at `depth` that
/// is neither a regular nor a Stam patch, in its own two rings: the samples at a corner
/// that takes its limit mask ([`corner_limit`]) first, in place; the rest in the piece's
/// extracted neighbourhood ([`descend`]), which is only built when some are left.
fn alone(
    bases: &[Option<StamBasis>],
    r: &Refiner,
    pts: &[P3],
    piece: Piece,
    samples: &[(usize, f64, f64)],
    out: &mut [LimitPoint],
    depth: usize,
) -> Result<(), EvalError> {
    let force = depth >= MAX_DEPTH;
    let mut rest = Vec::new();
    for &(n, s, t) in samples {
        match corner_limit(r, 1, pts, piece, s, t, force)? {
            Some(q) => out[n] = q,
            None => rest.push((n, s, t)),
        }
    }
    if rest.is_empty() {
        return Ok(());
    }
    let sub = extract(r, r.level(1), pts, piece)?;
    let next = Piece {
        face: sub.face,
        ..piece
    };
    descend(bases, sub, next, &rest, out, depth)
}

/// A local mesh: the faces within two rings of a piece, as a refiner of its own.
pub(crate) struct Local {
    pub(crate) refiner: Refiner,
    pub(crate) points: Vec<P3>,
    pub(crate) face: usize,
}

pub(crate) fn extract(
    r: &Refiner,
    lev: &Level,
    pts: &[P3],
    piece: Piece,
) -> Result<Local, EvalError> {
    extract_many(r, lev, pts, &[piece.face as u32])
}

/// The faces within two rings of any of `seeds` (distinct faces of `lev`) as one local
/// mesh, seed `i` becoming local face `i` (for one seed: [`extract`]).
pub(crate) fn extract_many(
    r: &Refiner,
    lev: &Level,
    pts: &[P3],
    seeds: &[u32],
) -> Result<Local, EvalError> {
    // The faces seen: a mark per face of a small level (a local one, a few times the size
    // of the result), else a sorted vector (the base level, where marks would cost a pass
    // over the whole mesh per face).
    let small = lev.num_faces() <= 4096; // not a weight: a face count
    let mut marks = vec![false; if small { lev.num_faces() } else { 0 }];
    let mut seen_f: Vec<u32> = Vec::new();
    let mut first_time = |f: u32| -> bool {
        if small {
            !core::mem::replace(&mut marks[f as usize], true)
        } else {
            match seen_f.binary_search(&f) {
                Ok(_) => false,
                Err(i) => {
                    seen_f.insert(i, f);
                    true
                }
            }
        }
    };
    for &f in seeds {
        first_time(f);
    }
    let mut faces: Vec<u32> = seeds.to_vec();
    let mut ring: Vec<u32> = seeds
        .iter()
        .flat_map(|&f| lev.face_vertices(f as usize).iter().copied())
        .collect();
    for _ in 0..2 {
        let mut next = Vec::new();
        for &v in &ring {
            for &f in lev.vertex_faces(v as usize) {
                if first_time(f) {
                    faces.push(f);
                    next.extend_from_slice(lev.face_vertices(f as usize));
                }
            }
        }
        ring = next;
    }
    // Local ids in order of first appearance; `map` is sorted by base vertex.
    let mut sizes = Vec::with_capacity(faces.len());
    let mut global = Vec::new();
    for &f in &faces {
        let vs = lev.face_vertices(f as usize);
        sizes.push(vs.len() as u32);
        global.extend_from_slice(vs);
    }
    let mut map: Vec<(u32, u32)> = global.iter().map(|&v| (v, u32::MAX)).collect();
    map.sort_unstable();
    map.dedup();
    let mut local_pts = Vec::with_capacity(map.len());
    let mut fv = Vec::with_capacity(global.len());
    for &v in &global {
        let i = map
            .binary_search_by_key(&v, |x| x.0)
            .map_err(|_| EvalError::Internal {
                what: "a face vertex outside the local mesh",
            })?;
        if map[i].1 == u32::MAX {
            map[i].1 = local_pts.len() as u32;
            local_pts.push(pts[v as usize]);
        }
        fv.push(map[i].1);
    }
    let local = |v: u32| {
        map.binary_search_by_key(&v, |x| x.0)
            .map(|i| map[i].1)
            .map_err(|_| EvalError::Internal {
                what: "crease outside the local mesh",
            })
    };
    let mut creases = Vec::new();
    let mut sharp = Vec::new();
    let mut seen_e: Vec<u32> = Vec::new();
    for &f in &faces {
        for &e in lev.face_edges(f as usize) {
            let s = lev.edge_sharpness(e as usize);
            if s > 0.0
                && let Err(i) = seen_e.binary_search(&e)
            {
                seen_e.insert(i, e);
                let [a, b] = lev.edge_vertices(e as usize);
                creases.push([local(a)?, local(b)?]);
                sharp.push(s);
            }
        }
    }
    let mut corners = Vec::new();
    let mut corner_sharp = Vec::new();
    for &(v, id) in &map {
        let s = lev.vertex_sharpness(v as usize);
        if s > 0.0 {
            corners.push(id);
            corner_sharp.push(s);
        }
    }
    let holes: Vec<u32> = faces
        .iter()
        .enumerate()
        .filter(|&(_, &f)| lev.is_face_hole(f as usize))
        .map(|(i, _)| i as u32)
        .collect();
    let d = TopologyDescriptor::new(local_pts.len(), &sizes, &fv)
        .with_creases(&creases, &sharp)
        .with_corners(&corners, &corner_sharp)
        .with_holes(&holes);
    // Boundary edges and corners arrive already sharpened; the cut of the local mesh is a
    // boundary too, which only changes points on the cut.
    let refiner = Refiner::new(r.scheme(), r.options(), &d)?;
    Ok(Local {
        refiner,
        points: local_pts,
        face: 0,
    })
}

/// The corners of the piece in parameter order (corner 0 at `(0, 0)`, 1 at `(1, 0)`, ...).
pub(crate) fn piece_corners(lev: &Level, piece: Piece) -> [u32; 4] {
    let vs = lev.face_vertices(piece.face);
    core::array::from_fn(|k| vs[(piece.rotation + k) % 4])
}

/// The other face of edge `(a, b)` than `f`.
pub(crate) fn across(lev: &Level, a: u32, b: u32, f: usize) -> Option<usize> {
    let e = lev.find_edge(a, b)?;
    let fs = lev.edge_faces(e);
    if fs.len() != 2 {
        return None;
    }
    fs.iter().map(|&x| x as usize).find(|&x| x != f)
}

/// In quad `g`, the vertices after `v`: `[next, opposite, previous]`.
pub(crate) fn quad_from(lev: &Level, g: usize, v: u32) -> Option<[u32; 3]> {
    let vs = lev.face_vertices(g);
    if vs.len() != 4 {
        return None;
    }
    let i = vs.iter().position(|&x| x == v)?;
    Some([vs[(i + 1) % 4], vs[(i + 2) % 4], vs[(i + 3) % 4]])
}

pub(crate) fn sharp(lev: &Level, a: u32, b: u32) -> Option<f32> {
    lev.find_edge(a, b).map(|e| lev.edge_sharpness(e))
}

/// The 4 x 4 control points of the piece (`g[i][j]`, `i` along `s`) if its neighbourhood is
/// regular, with phantom points across infinitely sharp or boundary edges.
pub(crate) fn regular_net(lev: &Level, pts: &[P3], piece: Piece) -> Option<[[P3; 4]; 4]> {
    if lev.face_vertices(piece.face).len() != 4 {
        return None;
    }
    let c = piece_corners(lev, piece);
    let f = piece.face;
    let pos: [(i32, i32); 4] = [(1, 1), (2, 1), (2, 2), (1, 2)];
    let mut g: [[Option<P3>; 4]; 4] = [[None; 4]; 4];
    let inf = |s: Option<f32>| s.is_some_and(|s| s >= SHARPNESS_INFINITE);
    // Which sides of the piece are sharp: side k runs from corner k to corner k + 1.
    let mut side = [false; 4];
    for k in 0..4 {
        let s = sharp(lev, c[k], c[(k + 1) % 4])?;
        if inf(Some(s)) {
            side[k] = true;
        } else if s > 0.0 {
            return None;
        }
    }
    for k in 0..4 {
        let v = c[k];
        let (n, p) = (c[(k + 1) % 4], c[(k + 3) % 4]);
        let vs = lev.vertex_sharpness(v as usize);
        if vs > 0.0 && (vs < SHARPNESS_INFINITE || lev.vertex_rule(v as usize) != Rule::Corner) {
            return None;
        }
        let (pk, pn, pp) = (pos[k], pos[(k + 1) % 4], pos[(k + 3) % 4]);
        let dn = (pn.0 - pk.0, pn.1 - pk.1);
        let dp = (pp.0 - pk.0, pp.1 - pk.1);
        let at = |a: i32, b: i32| {
            (
                (pk.0 + a * dn.0 + b * dp.0) as usize,
                (pk.1 + a * dn.1 + b * dp.1) as usize,
            )
        };
        let set = |g: &mut [[Option<P3>; 4]; 4], ij: (usize, usize), x: u32| {
            g[ij.0][ij.1] = Some(pts[x as usize])
        };
        set(&mut g, at(0, 0), v);
        let (sn, sp) = (side[k], side[(k + 3) % 4]);
        let nf = lev.vertex_faces(v as usize).len();
        let ne = lev.vertex_edges(v as usize).len();
        let boundary = lev.is_vertex_boundary(v as usize);
        match (sn, sp) {
            (false, false) => {
                if boundary || nf != 4 || ne != 4 || lev.vertex_rule(v as usize) != Rule::Smooth {
                    return None;
                }
                if lev
                    .vertex_edges(v as usize)
                    .iter()
                    .any(|&e| lev.edge_sharpness(e as usize) != 0.0)
                {
                    return None;
                }
                let a = across(lev, v, p, f)?;
                let [x1, x2, x3] = quad_from(lev, a, v)?; // x1 = p, x3 opposite the next side
                if x1 != p {
                    return None;
                }
                let b = across(lev, v, n, f)?;
                let [y1, y2, y3] = quad_from(lev, b, v)?; // y3 = n
                if y3 != n {
                    return None;
                }
                let d = across(lev, v, x3, a)?;
                let [z1, z2, z3] = quad_from(lev, d, v)?;
                if z1 != x3 || z3 != y1 {
                    return None;
                }
                set(&mut g, at(-1, 0), x3);
                set(&mut g, at(-1, 1), x2);
                set(&mut g, at(0, -1), y1);
                set(&mut g, at(1, -1), y2);
                set(&mut g, at(-1, -1), z2);
            }
            (true, false) | (false, true) => {
                // One sharp side at v: a regular crease vertex whose crease runs straight on.
                if lev.vertex_rule(v as usize) != Rule::Crease {
                    return None;
                }
                let (along, other) = if sn { (n, p) } else { (p, n) };
                // The face across the smooth side of the piece at v.
                let a = across(lev, v, other, f)?;
                let q = quad_from(lev, a, v)?;
                // Walking from `other`, the quad a is [v, other, diag, out] or reversed.
                let (diag, out) = if q[0] == other {
                    (q[1], q[2])
                } else if q[2] == other {
                    (q[1], q[0])
                } else {
                    return None;
                };
                let crease_edges: Vec<u32> = lev
                    .vertex_edges(v as usize)
                    .iter()
                    .copied()
                    .filter(|&e| lev.edge_sharpness(e as usize) > 0.0)
                    .collect();
                if crease_edges.len() != 2
                    || crease_edges
                        .iter()
                        .any(|&e| lev.edge_sharpness(e as usize) < SHARPNESS_INFINITE)
                {
                    return None;
                }
                let continues = crease_edges.iter().any(|&e| {
                    let [x, y] = lev.edge_vertices(e as usize);
                    (x == v && y == out) || (y == v && x == out)
                });
                let along_sharp = inf(sharp(lev, v, along));
                if !continues || !along_sharp || inf(sharp(lev, v, other)) {
                    return None;
                }
                // The smooth side must be a regular fan: on a boundary 2 faces, inside 4
                // with the far side ignored (the crease decouples it).
                if boundary && (nf != 2 || ne != 3) || !boundary && (nf != 4 || ne != 4) {
                    return None;
                }
                if sn {
                    // along = next: out is at (-1, 0), diag at (-1, 1); phantoms at b = -1.
                    set(&mut g, at(-1, 0), out);
                    set(&mut g, at(-1, 1), diag);
                } else {
                    set(&mut g, at(0, -1), out);
                    set(&mut g, at(1, -1), diag);
                }
            }
            (true, true) => {
                // A corner of the mesh: only this face, corner rule.
                if nf != 1 || lev.vertex_rule(v as usize) != Rule::Corner {
                    return None;
                }
            }
        }
    }
    // Phantom points: reflect across sharp sides, then the corners.
    let get = |g: &[[Option<P3>; 4]; 4], i: usize, j: usize| g[i][j];
    let [we, wi] = krpa_scheme::PHANTOM_POINT_WEIGHTS;
    let refl = |a: P3, b: P3| -> P3 { core::array::from_fn(|d| we * a[d] + wi * b[d]) };
    // Side 0: v = 0 row (j = 0) from j = 1, 2; side 1: i = 3 from i = 2, 1; side 2: j = 3;
    // side 3: i = 0.
    for i in 1..3 {
        if side[0] {
            g[i][0] = Some(refl(get(&g, i, 1)?, get(&g, i, 2)?));
        }
        if side[2] {
            g[i][3] = Some(refl(get(&g, i, 2)?, get(&g, i, 1)?));
        }
    }
    for j in 1..3 {
        if side[3] {
            g[0][j] = Some(refl(get(&g, 1, j)?, get(&g, 2, j)?));
        }
        if side[1] {
            g[3][j] = Some(refl(get(&g, 2, j)?, get(&g, 1, j)?));
        }
    }
    // Corners of the grid: across the sharp side next to them (along the column when the
    // row side is sharp, else along the row).
    for (i, j, row_side, di, dj) in [
        (0usize, 0usize, 0usize, 1i32, 1i32),
        (3, 0, 0, -1, 1),
        (3, 3, 2, -1, -1),
        (0, 3, 2, 1, -1),
    ] {
        if g[i][j].is_none() {
            let (i1, i2) = ((i as i32 + di) as usize, (i as i32 + 2 * di) as usize);
            let (j1, j2) = ((j as i32 + dj) as usize, (j as i32 + 2 * dj) as usize);
            g[i][j] = Some(if side[row_side] {
                refl(get(&g, i, j1)?, get(&g, i, j2)?)
            } else {
                refl(get(&g, i1, j)?, get(&g, i2, j)?)
            });
        }
    }
    let mut out = [[[0.0; 3]; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            out[i][j] = g[i][j]?;
        }
    }
    Some(out)
}

fn regular_patch(lev: &Level, pts: &[P3], piece: Piece, s: f64, t: f64) -> Option<LimitPoint> {
    let g = regular_net(lev, pts, piece)?;
    Some(bspline_point(&g, s, t, piece.jac))
}

/// The bicubic B-spline with net `g` (`g[i][j]`, `i` along `s`) at `(s, t)`, with its
/// derivatives mapped to the base face by `jac` (see [`to_base`]).
pub(crate) fn bspline_point(g: &[[P3; 4]; 4], s: f64, t: f64, jac: [[f64; 2]; 2]) -> LimitPoint {
    let m = bspline_matrix::<f64>();
    let (wu, wv) = (matrix_weights(&m, s), matrix_weights(&m, t));
    bspline_from_columns(&bspline_columns(g, &wv), &wu, jac)
}

/// The uniform cubic B-spline weights (with first and second derivatives) at `t`, as
/// [`bspline_point`] takes them.
pub(crate) fn bspline_weights(t: f64) -> [[f64; 4]; 3] {
    matrix_weights(&bspline_matrix::<f64>(), t)
}

/// The net contracted along `t` with the weights `wv` of one `t`:
/// `col[i][b] = sum_j wv[b][j] g[i][j]`; shared by the points of a grid row.
pub(crate) fn bspline_columns(g: &[[P3; 4]; 4], wv: &[[f64; 4]; 3]) -> [[P3; 3]; 4] {
    let mut col = [[[0.0; 3]; 3]; 4];
    for (i, row) in g.iter().enumerate() {
        for (b, w) in wv.iter().enumerate() {
            let mut acc = [0.0; 3];
            for (x, p) in w.iter().zip(row) {
                acc[0] += x * p[0];
                acc[1] += x * p[1];
                acc[2] += x * p[2];
            }
            col[i][b] = acc;
        }
    }
    col
}

/// The point of [`bspline_point`] from the columns of its `t` ([`bspline_columns`]) and the
/// weights `wu` of its `s`.
pub(crate) fn bspline_from_columns(
    col: &[[P3; 3]; 4],
    wu: &[[f64; 4]; 3],
    jac: [[f64; 2]; 2],
) -> LimitPoint {
    let sum = |a: usize, b: usize| -> P3 {
        let mut acc = [0.0; 3];
        for i in 0..4 {
            let w = wu[a][i];
            let c = col[i][b];
            acc[0] += w * c[0];
            acc[1] += w * c[1];
            acc[2] += w * c[2];
        }
        acc
    };
    let local = [
        sum(0, 0),
        sum(1, 0),
        sum(0, 1),
        sum(2, 0),
        sum(1, 1),
        sum(0, 2),
    ];
    to_base(&local, jac)
}

/// Derivatives in the piece's `(s, t)` to the base face's `(u, v)`:
/// `[P_u P_v] = [P_s P_t] J^-1`, `H_uv = J^-T H_st J^-1`.
pub(crate) fn to_base(l: &[P3; 6], jac: [[f64; 2]; 2]) -> LimitPoint {
    if jac == [[1.0, 0.0], [0.0, 1.0]] {
        // The identity (a base face evaluated in place): the general formula below gives
        // these values up to the sign of zero terms, which `==` does not see.
        return LimitPoint {
            position: l[0],
            du: l[1],
            dv: l[2],
            duu: l[3],
            duv: l[4],
            dvv: l[5],
            irregular: false,
        };
    }
    let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
    let k = [
        [jac[1][1] / det, -jac[0][1] / det],
        [-jac[1][0] / det, jac[0][0] / det],
    ];
    let comb =
        |a: P3, x: f64, b: P3, y: f64| -> P3 { core::array::from_fn(|d| a[d] * x + b[d] * y) };
    // P_u = P_s k00 + P_t k10, P_v = P_s k01 + P_t k11.
    let du = comb(l[1], k[0][0], l[2], k[1][0]);
    let dv = comb(l[1], k[0][1], l[2], k[1][1]);
    let h = |a: usize, b: usize| -> P3 {
        core::array::from_fn(|d| {
            let (ss, st, tt) = (l[3][d], l[4][d], l[5][d]);
            k[0][a] * (ss * k[0][b] + st * k[1][b]) + k[1][a] * (st * k[0][b] + tt * k[1][b])
        })
    };
    LimitPoint {
        position: l[0],
        du,
        dv,
        duu: h(0, 0),
        duv: h(0, 1),
        dvv: h(1, 1),
        irregular: false,
    }
}

/// Whether refining next to `v` reaches regular pieces: a smooth interior vertex of valence
/// 4, a crease vertex with two faces on a boundary or four inside, a corner of one face.
fn becomes_regular(lev: &Level, v: usize) -> bool {
    let nf = lev.vertex_faces(v).len();
    let boundary = lev.is_vertex_boundary(v);
    match lev.vertex_rule(v) {
        Rule::Smooth => !boundary && nf == 4,
        Rule::Crease => (boundary && nf == 2) || (!boundary && nf == 4),
        Rule::Corner => nf == 1,
        Rule::Dart => false,
    }
}

/// The limit at a corner of the piece (a face of level `level` of `r`) from the vertex's
/// limit mask, when `(s, t)` is that
/// corner and refinement would never make the piece at it regular: an extraordinary vertex
/// whose rule has settled (no semi-sharp edges or sharpness at it) with quads around it.
/// With `force` (the last level, where the piece is `2^-60` of the face) any vertex.
fn corner_limit(
    r: &Refiner,
    level: usize,
    pts: &[P3],
    piece: Piece,
    s: f64,
    t: f64,
    force: bool,
) -> Result<Option<LimitPoint>, EvalError> {
    let k = match (s, t) {
        (0.0, 0.0) => 0,
        (1.0, 0.0) => 1,
        (1.0, 1.0) => 2,
        (0.0, 1.0) => 3,
        _ => return Ok(None),
    };
    let lev = r.level(level);
    let c = piece_corners(lev, piece);
    let v = c[k] as usize;
    let refine_on = becomes_regular(lev, v)
        || lev
            .vertex_faces(v)
            .iter()
            .any(|&f| lev.face_vertices(f as usize).len() != 4);
    vertex_limit(r, level, pts, v, force, refine_on)
}

/// The limit of vertex `v` of level `level` of `r` from its limit and tangent masks, unless
/// (without `force`) refinement should go on there: `refine_on` (the scheme's own test that
/// pieces at `v` become regular), sharpness not settled yet, a dart, or a smooth boundary
/// vertex. Shared by Catmull-Clark and Loop.
pub(crate) fn vertex_limit(
    r: &Refiner,
    level: usize,
    pts: &[P3],
    v: usize,
    force: bool,
    refine_on: bool,
) -> Result<Option<LimitPoint>, EvalError> {
    let lev = r.level(level);
    if !force {
        let settled = |x: f32| x == 0.0 || x >= SHARPNESS_INFINITE;
        let is_settled = settled(lev.vertex_sharpness(v))
            && lev
                .vertex_edges(v)
                .iter()
                .all(|&e| settled(lev.edge_sharpness(e as usize)));
        // Where the scheme's masks are not the limit (darts, interior valence 2, boundary
        // vertices with other than the regular number of faces): the position and tangent
        // plane from the eigen-analysis of the vertex's own subdivision matrix.
        if !refine_on
            && is_settled
            && super::corner::needs_eigen_limit(r, level, v)
            && let Some([position, du, dv]) = super::corner::eigen_limit(r, level, pts, v)
        {
            return Ok(Some(LimitPoint {
                position,
                du,
                dv,
                irregular: true,
                ..LimitPoint::default()
            }));
        }
        if refine_on
            || !is_settled
            || lev.vertex_rule(v) == Rule::Dart
            || (lev.vertex_rule(v) == Rule::Smooth && lev.is_vertex_boundary(v))
            // Interior valence 2: the level-0 limit mask is not the limit there (the
            // pillow of two quads: a third of the box off); refined to the last level.
            || (!lev.is_vertex_boundary(v) && lev.vertex_faces(v).len() <= 2)
        // not a weight: a valence
        {
            return Ok(None);
        }
    }
    // The vertex's masks alone (the values `PrimvarRefiner::limit` gives it).
    let [position, du, dv] =
        crate::limit::limit_of_vertex(r, level, v, pts).ok_or(EvalError::Internal {
            what: "no limit masks at a local vertex",
        })?;
    Ok(Some(LimitPoint {
        position,
        du,
        dv,
        irregular: true,
        ..LimitPoint::default()
    }))
}

/// Bfr's tile-grid width for an `n`-gon's sub-faces (`Bfr::Parameterization`).
pub(crate) fn subface_udim(n: usize) -> usize {
    // not a weight: Bfr's tile counts
    if n < 10 {
        2 + usize::from(n > 4)
    } else {
        1 + (n - 1).isqrt()
    }
}
