//! Watertight tessellation of the limit surface.

use super::{EvalError, LimitSurface};
use std::collections::HashMap;

type P3 = [f64; 3];

/// A quad mesh on the limit surface (see [`LimitSurface::tessellate`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Tessellation {
    /// Vertex positions on the limit surface.
    pub positions: Vec<P3>,
    /// Unit normals (zero where the surface has none).
    pub normals: Vec<P3>,
    /// Where each vertex came from: `(base face, u, v)`. A vertex shared by several faces
    /// records the face it was evaluated on.
    pub params: Vec<(u32, f64, f64)>,
    /// Quads, counter-clockwise as the base faces (Catmull-Clark).
    pub quads: Vec<[u32; 4]>,
    /// Triangles, counter-clockwise as the base faces (Loop).
    pub triangles: Vec<[u32; 3]>,
}

impl LimitSurface {
    /// The smallest uniform rate `1, 2, 4, ..., 1024` at which the tessellation stays within
    /// `tolerance` of the surface, measured at the centre and edge midpoints of every cell
    /// against the bilinear interpolation of its corners (a sampled chordal error, so a
    /// bound only at those points). Per-edge rates are not built: one rate serves all faces.
    ///
    /// # Errors
    /// [`EvalError::Unsupported`] for a tolerance that is not positive and finite, or that
    /// needs a rate above 1024; the evaluator's errors for unsupported faces.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(8, &[4; 6], &fv), &p).unwrap();
    /// let coarse = s.rate_for_tolerance(0.05).unwrap();
    /// let fine = s.rate_for_tolerance(0.001).unwrap();
    /// assert!(coarse < fine && fine <= 64);
    /// ```
    pub fn rate_for_tolerance(&self, tolerance: f64) -> Result<usize, EvalError> {
        if !(tolerance > 0.0 && tolerance.is_finite()) {
            return Err(EvalError::Unsupported {
                face: 0,
                what: "a tolerance that is not positive and finite",
            });
        }
        // Non-quads (Catmull-Clark) take even rates (see `tessellate`).
        let ngons = (0..self.num_faces()).any(|f| self.has_limit(f) && self.num_subfaces(f) != 1);
        let mut rate = if ngons { 2 } else { 1 }; // not a weight: the smallest rate
        while rate <= 1024 {
            if self.chordal_error(rate)? <= tolerance {
                return Ok(rate);
            }
            rate *= 2;
        }
        Err(EvalError::Unsupported {
            face: 0,
            what: "a tolerance needing a rate above 1024",
        })
    }

    fn chordal_error(&self, rate: usize) -> Result<f64, EvalError> {
        if self.is_loop() {
            return self.chordal_error_triangles(rate);
        }
        let h = 1.0 / rate as f64;
        let mut worst = 0.0f64;
        for f in 0..self.num_faces() {
            // Non-quads (Bfr's sub-faces) are not sampled: the quads' error bounds the rate.
            if !self.has_limit(f) || self.num_subfaces(f) != 1 {
                continue;
            }
            let mut corner = vec![[0.0; 3]; (rate + 1) * (rate + 1)];
            for j in 0..=rate {
                for i in 0..=rate {
                    corner[j * (rate + 1) + i] =
                        self.evaluate(f, i as f64 * h, j as f64 * h)?.position;
                }
            }
            let at = |i: usize, j: usize| corner[j * (rate + 1) + i];
            for j in 0..rate {
                for i in 0..rate {
                    let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                    // not a weight: sample points of the unit square
                    for (x, y) in [(0.5, 0.5), (0.5, 0.0), (0.0, 0.5), (1.0, 0.5), (0.5, 1.0)] {
                        let bil: P3 = core::array::from_fn(|k| {
                            (1.0 - x) * (1.0 - y) * a[k]
                                + x * (1.0 - y) * b[k]
                                + x * y * c[k]
                                + (1.0 - x) * y * d[k]
                        });
                        let u = ((i as f64 + x) * h).min(1.0);
                        let v = ((j as f64 + y) * h).min(1.0);
                        let p = self.evaluate(f, u, v)?.position;
                        let e = (0..3).map(|k| (p[k] - bil[k]).powi(2)).sum::<f64>().sqrt();
                        worst = worst.max(e);
                    }
                }
            }
        }
        Ok(worst)
    }

    /// Tessellates every base face that has a limit surface into a `rate x rate` grid of
    /// quads at `u, v = i / rate`, welded along shared edges and corners: a vertex on an
    /// edge or at a corner is evaluated once (from the lowest-numbered face that has it) and
    /// shared by index, so neighbouring faces agree bit for bit and a closed input gives a
    /// closed 2-manifold with the input's Euler characteristic. Faces without a limit
    /// (holes, boundary faces under boundary interpolation none) are left out. A
    /// Catmull-Clark face that is not a quad is tessellated by Bfr's sub-faces (one quad per
    /// corner, [`LimitSurface::evaluate_subface`]), each into `(rate / 2)^2` quads, so its
    /// base edges have `rate` segments as a quad's do; its vertices record Bfr's `(u, v)`
    /// of the face. Under Loop every triangle becomes `rate^2` [`Tessellation::triangles`]
    /// at the barycentric points `(i, j) / rate`, welded the same way.
    ///
    /// # Errors
    /// [`EvalError::Unsupported`] for `rate` 0 or above 1024, and for an odd rate when a
    /// Catmull-Clark face with a limit surface is not a quad (naming the face).
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let d = TopologyDescriptor::new(8, &[4; 6], &fv);
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &d, &p).unwrap();
    /// let t = s.tessellate(4).unwrap();
    /// // 8 corners, 12 edges x 3, 6 faces x 9: V - E + F = 2.
    /// assert_eq!((t.positions.len(), t.quads.len()), (8 + 36 + 54, 96));
    /// ```
    pub fn tessellate(&self, rate: usize) -> Result<Tessellation, EvalError> {
        if rate == 0 || rate > 1024 {
            return Err(EvalError::Unsupported {
                face: 0,
                what: "a tessellation rate outside 1 to 1024",
            });
        }
        if self.is_loop() {
            return self.tessellate_triangles(rate);
        }
        let lev = self.base();
        let n = rate;
        let mut t = Tessellation::default();
        let mut weld = Welder::default();
        let push = |t: &mut Tessellation, f: usize, u: f64, v: f64| -> Result<u32, EvalError> {
            let p = self.evaluate(f, u, v)?;
            t.positions.push(p.position);
            t.normals.push(p.normal());
            t.params.push((f as u32, u, v));
            Ok(t.positions.len() as u32 - 1)
        };
        let uv = |i: usize, j: usize| (i as f64 / n as f64, j as f64 / n as f64);
        for f in 0..lev.num_faces() {
            if !self.has_limit(f) {
                continue;
            }
            if self.num_subfaces(f) != 1 {
                self.tessellate_ngon(&mut t, &mut weld, f, n)?;
                continue;
            }
            let c = lev.face_vertices(f);
            let mut grid = vec![0u32; (n + 1) * (n + 1)];
            // Edge k from corner k to k + 1: grid cell of step s (1..n).
            let edge_cell = |k: usize, s: usize| match k {
                0 => (s, 0),
                1 => (n, s),
                2 => (n - s, n),
                _ => (0, n - s),
            };
            weld.face(
                &mut t,
                c,
                &[(0, 0), (n, 0), (n, n), (0, n)],
                n,
                edge_cell,
                |t, i, j| {
                    let (u, v) = uv(i, j);
                    push(t, f, u, v)
                },
                |i, j, id| grid[j * (n + 1) + i] = id,
            )?;
            for j in 1..n {
                for i in 1..n {
                    let (u, v) = uv(i, j);
                    grid[j * (n + 1) + i] = push(&mut t, f, u, v)?;
                }
            }
            for j in 0..n {
                for i in 0..n {
                    let at = |i: usize, j: usize| grid[j * (n + 1) + i];
                    t.quads
                        .push([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
                }
            }
        }
        Ok(t)
    }

    /// One non-quad face `f` of Catmull-Clark at rate `n` (even): each of Bfr's sub-faces
    /// (the quad at a corner, `s` towards the middle of edge `k`, `t` towards the middle of
    /// edge `k - 1`) into `(n / 2)^2` quads, so that each base edge has `n` segments as a
    /// quad's does. Base corners and edges are welded with the neighbours (`weld`); the
    /// lines from the edge middles to the face centre and the centre are shared between the
    /// face's own sub-faces. Parameters are recorded in Bfr's `(u, v)` of the face.
    fn tessellate_ngon(
        &self,
        t: &mut Tessellation,
        weld: &mut Welder,
        f: usize,
        n: usize,
    ) -> Result<(), EvalError> {
        // not a weight: sub-faces take half the rate
        if !n.is_multiple_of(2) {
            return Err(EvalError::Unsupported {
                face: f,
                what: "an odd tessellation rate on a non-quad face (each of its sub-faces takes half the rate)",
            });
        }
        let c = self.base().face_vertices(f).to_vec();
        let m = c.len();
        let h = n / 2; // not a weight: a sub-face spans half of each base edge
        let udim = super::eval::subface_udim(m);
        let push = |t: &mut Tessellation, k: usize, i: usize, j: usize| -> Result<u32, EvalError> {
            let (s, tt) = (i as f64 / h as f64, j as f64 / h as f64);
            let p = self.evaluate_subface(f, k, s, tt)?;
            t.positions.push(p.position);
            t.normals.push(p.normal());
            let half = 0.5; // not a weight: a sub-face is half a tile
            let (tu, tv) = ((k % udim) as f64, (k / udim) as f64);
            t.params.push((f as u32, tu + half * s, tv + half * tt));
            Ok(t.positions.len() as u32 - 1)
        };
        // Base corners.
        let mut corner = Vec::with_capacity(m);
        for (k, &v) in c.iter().enumerate() {
            let id = match weld.corner_ids.get(&v) {
                Some(&id) => id,
                None => {
                    let id = push(t, k, 0, 0)?;
                    weld.corner_ids.insert(v, id);
                    id
                }
            };
            corner.push(id);
        }
        // Base edges: step s (1..n) of edge k from corner k lies in sub-face k at (s, 0)
        // up to the middle, beyond it in sub-face k + 1 at (0, n - s).
        let mut edge = vec![Vec::with_capacity(n - 1); m];
        for k in 0..m {
            let (a, b) = (c[k], c[(k + 1) % m]);
            let key = (a.min(b), a.max(b));
            let forward = a < b;
            let (start, owner_forward) = match weld.edge_ids.get(&key) {
                Some(&x) => x,
                None => {
                    let start = t.positions.len() as u32;
                    for s in 1..n {
                        if s <= h {
                            push(t, k, s, 0)?;
                        } else {
                            push(t, (k + 1) % m, 0, n - s)?;
                        }
                    }
                    weld.edge_ids.insert(key, (start, forward));
                    (start, forward)
                }
            };
            for s in 1..n {
                let step = if forward == owner_forward { s } else { n - s };
                edge[k].push(start + step as u32 - 1);
            }
        }
        let edge_at = |k: usize, s: usize| {
            if s == 0 {
                corner[k]
            } else if s == n {
                corner[(k + 1) % m]
            } else {
                edge[k][s - 1]
            }
        };
        // The centre and the spokes: spoke k from the middle of edge k (step 0) to the
        // centre (step h), sub-face k's line s = 1.
        let centre = push(t, 0, h, h)?;
        let mut spoke = Vec::with_capacity(m);
        for k in 0..m {
            let mut ids = Vec::with_capacity(h + 1);
            ids.push(edge_at(k, h));
            for j in 1..h {
                ids.push(push(t, k, h, j)?);
            }
            ids.push(centre);
            spoke.push(ids);
        }
        for k in 0..m {
            let prev = (k + m - 1) % m;
            let mut grid = vec![0u32; (h + 1) * (h + 1)];
            for j in 0..=h {
                for i in 0..=h {
                    grid[j * (h + 1) + i] = match (i, j) {
                        (i, 0) => edge_at(k, i),
                        (0, j) => edge_at(prev, n - j),
                        (i, j) if i == h => spoke[k][j],
                        (i, j) if j == h => spoke[prev][i],
                        (i, j) => push(t, k, i, j)?,
                    };
                }
            }
            for j in 0..h {
                for i in 0..h {
                    let at = |i: usize, j: usize| grid[j * (h + 1) + i];
                    t.quads
                        .push([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
                }
            }
        }
        Ok(())
    }

    /// [`chordal_error`](Self::chordal_error) of Loop's triangle grids: at the centroid and
    /// edge midpoints of every cell against the linear interpolation of its corners.
    fn chordal_error_triangles(&self, rate: usize) -> Result<f64, EvalError> {
        let n = rate;
        let h = 1.0 / n as f64;
        let mut worst = 0.0f64;
        let third = 1.0 / 3.0; // not a weight: the centroid's parameter
        let half = 0.5; // not a weight: an edge midpoint's parameter
        for f in 0..self.num_faces() {
            if !self.has_limit(f) {
                continue;
            }
            let g = self.evaluate_grid(f, n + 1)?;
            let at = |i: usize, j: usize| g[tri_index(n, i, j)].position;
            // Every cell's corners (grid points) and its sample points, evaluated in one
            // batch (one local refinement per piece for all of them).
            let mut cells: Vec<[(usize, usize); 3]> = Vec::new();
            for j in 0..n {
                for i in 0..n - j {
                    cells.push([(i, j), (i + 1, j), (i, j + 1)]);
                    if i + j + 1 < n {
                        cells.push([(i + 1, j), (i + 1, j + 1), (i, j + 1)]);
                    }
                }
            }
            let at_cell = [(third, third), (half, 0.0), (half, half), (0.0, half)];
            let mut samples = Vec::with_capacity(4 * cells.len());
            let mut lin = Vec::with_capacity(4 * cells.len());
            for c in &cells {
                let [a, b, d] = c.map(|(i, j)| (i as f64, j as f64));
                let [pa, pb, pd] = c.map(|(i, j)| at(i, j));
                for &(x, y) in &at_cell {
                    let w = (1.0 - x) - y;
                    let u = ((w * a.0 + x * b.0 + y * d.0) * h).max(0.0);
                    let v = ((w * a.1 + x * b.1 + y * d.1) * h).max(0.0);
                    samples.push((samples.len(), u, v));
                    lin.push(core::array::from_fn::<f64, 3, _>(|k| {
                        w * pa[k] + x * pb[k] + y * pd[k]
                    }));
                }
            }
            let mut out = vec![super::LimitPoint::default(); samples.len()];
            self.evaluate_triangle_samples(f, &samples, &mut out)?;
            for (p, l) in out.iter().zip(&lin) {
                let e = (0..3)
                    .map(|k| (p.position[k] - l[k]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                worst = worst.max(e);
            }
        }
        Ok(worst)
    }

    /// [`tessellate`](Self::tessellate) for Loop: every triangle with a limit surface into
    /// `rate^2` triangles at the barycentric points `(i, j) / rate`, `i + j <= rate`, welded
    /// as the quads are.
    fn tessellate_triangles(&self, rate: usize) -> Result<Tessellation, EvalError> {
        let lev = self.base();
        let n = rate;
        let mut t = Tessellation::default();
        let mut weld = Welder::default();
        for f in 0..lev.num_faces() {
            if !self.has_limit(f) {
                continue;
            }
            // The face's grid in Bfr's layout, evaluated once; shared vertices take the
            // points of the face that first had them.
            let g = self.evaluate_grid(f, n + 1)?;
            let push = |t: &mut Tessellation, i: usize, j: usize| -> u32 {
                let p = &g[tri_index(n, i, j)];
                t.positions.push(p.position);
                t.normals.push(p.normal());
                // The grid's own parameters (evaluate_grid's i * h), so that evaluating them
                // again gives these points bit for bit.
                let h = 1.0 / n as f64;
                t.params.push((f as u32, i as f64 * h, j as f64 * h));
                t.positions.len() as u32 - 1
            };
            let c = lev.face_vertices(f);
            let mut grid = vec![0u32; (n + 1) * (n + 2) / 2];
            // Edge k from corner k to k + 1: grid point of step s (1..n).
            let edge_cell = |k: usize, s: usize| match k {
                0 => (s, 0),
                1 => (n - s, s),
                _ => (0, n - s),
            };
            weld.face(
                &mut t,
                c,
                &[(0, 0), (n, 0), (0, n)],
                n,
                edge_cell,
                |t, i, j| Ok(push(t, i, j)),
                |i, j, id| grid[tri_index(n, i, j)] = id,
            )?;
            for j in 1..n {
                for i in 1..n - j {
                    grid[tri_index(n, i, j)] = push(&mut t, i, j);
                }
            }
            let at = |i: usize, j: usize| grid[tri_index(n, i, j)];
            for j in 0..n {
                for i in 0..n - j {
                    t.triangles.push([at(i, j), at(i + 1, j), at(i, j + 1)]);
                    if i + j + 1 < n {
                        t.triangles
                            .push([at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
                    }
                }
            }
        }
        Ok(t)
    }
}

/// The index of `(i, j)`, `i + j <= n`, in Bfr's triangle grid (rows of increasing `j`).
fn tri_index(n: usize, i: usize, j: usize) -> usize {
    // not a weight: the row offsets of a triangular grid
    j * (2 * n + 3 - j) / 2 + i
}

/// The vertices on base vertices and base edges, shared between the faces that have them:
/// each is evaluated once, from the first face that reaches it.
#[derive(Default)]
struct Welder {
    corner_ids: HashMap<u32, u32>,
    /// Per edge (low, high vertex): the first id of its interior points and whether they run
    /// from low to high.
    edge_ids: HashMap<(u32, u32), (u32, bool)>,
}

impl Welder {
    /// Sets the grid ids of face corners `c` (at grid points `corners`) and of the `n - 1`
    /// interior points of each edge (`edge_cell(k, s)`: step `s` of edge `k`, from corner
    /// `k` to `k + 1`), pushing the points not seen before.
    #[allow(clippy::too_many_arguments)]
    fn face(
        &mut self,
        t: &mut Tessellation,
        c: &[u32],
        corners: &[(usize, usize)],
        n: usize,
        edge_cell: impl Fn(usize, usize) -> (usize, usize),
        mut push: impl FnMut(&mut Tessellation, usize, usize) -> Result<u32, EvalError>,
        mut set: impl FnMut(usize, usize, u32),
    ) -> Result<(), EvalError> {
        for (k, &(i, j)) in corners.iter().enumerate() {
            let id = match self.corner_ids.get(&c[k]) {
                Some(&id) => id,
                None => {
                    let id = push(t, i, j)?;
                    self.corner_ids.insert(c[k], id);
                    id
                }
            };
            set(i, j, id);
        }
        let m = corners.len();
        for k in 0..m {
            let (a, b) = (c[k], c[(k + 1) % m]);
            let key = (a.min(b), a.max(b));
            let forward = a < b;
            let (start, owner_forward) = match self.edge_ids.get(&key) {
                Some(&x) => x,
                None => {
                    let start = t.positions.len() as u32;
                    for s in 1..n {
                        let (i, j) = edge_cell(k, s);
                        push(t, i, j)?;
                    }
                    self.edge_ids.insert(key, (start, forward));
                    (start, forward)
                }
            };
            for s in 1..n {
                let (i, j) = edge_cell(k, s);
                let step = if forward == owner_forward { s } else { n - s };
                set(i, j, start + step as u32 - 1);
            }
        }
        Ok(())
    }
}
