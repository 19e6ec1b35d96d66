//! Tessellation of the limit surface at per-edge rates from a chordal tolerance.

use super::{EvalError, LimitSurface, Tessellation};
use std::collections::HashMap;

type P3 = [f64; 3];

/// The largest per-edge rate [`LimitSurface::edge_rates`] accepts as a cap.
pub const MAX_EDGE_RATE: usize = 1024; // not a weight: a size limit

impl LimitSurface {
    /// One rate per base edge from a chordal tolerance: for each edge of a Catmull-Clark
    /// quad with a limit surface, the smallest rate `r` (searched over `1, 2, 4, ...` up
    /// to the first power of two that meets `tolerance`, then every rate between it and
    /// the previous power) such that the limit curve of the edge, sampled at the middles
    /// of its `r` segments `u = (s + 1/2) / r`, lies within `tolerance` of the chords,
    /// capped at `max_rate` (an edge at the cap may miss the tolerance). Each edge is
    /// measured once, on the lowest-numbered face that has it, so both faces see the same
    /// rate; a smaller tolerance never gives a smaller rate. `rates[f][k]` is the rate of
    /// edge `k` (corner `k` to `k + 1`) of face `f`, empty for faces without a limit.
    ///
    /// The search is the per-edge rate of OpenSubdiv Bfr's `Tessellation` (its outer
    /// rates), with the error measured on the exact limit curve.
    ///
    /// # Errors
    /// [`EvalError::Unsupported`] for a tolerance that is not positive and finite, a
    /// `max_rate` of 0 or above [`MAX_EDGE_RATE`], Loop, or a face that is not a quad
    /// (naming it); the evaluator's errors.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(8, &[4; 6], &fv), &p).unwrap();
    /// let coarse = s.edge_rates(0.05, 64).unwrap();
    /// let fine = s.edge_rates(0.001, 64).unwrap();
    /// assert!(coarse[0][0] < fine[0][0] && fine[0][0] <= 64);
    /// ```
    pub fn edge_rates(
        &self,
        tolerance: f64,
        max_rate: usize,
    ) -> Result<Vec<Vec<usize>>, EvalError> {
        if !(tolerance > 0.0 && tolerance.is_finite()) {
            return Err(EvalError::Unsupported {
                face: 0,
                what: "a tolerance that is not positive and finite",
            });
        }
        if max_rate == 0 || max_rate > MAX_EDGE_RATE {
            return Err(EvalError::Unsupported {
                face: 0,
                what: "a maximum edge rate outside 1 to 1024",
            });
        }
        self.check_quads()?;
        let lev = self.base();
        let mut known: HashMap<(u32, u32), usize> = HashMap::new();
        let mut rates = vec![Vec::new(); lev.num_faces()];
        for (f, rf) in rates.iter_mut().enumerate() {
            if !self.has_limit(f) {
                continue;
            }
            let c = lev.face_vertices(f);
            for k in 0..c.len() {
                let (a, b) = (c[k], c[(k + 1) % c.len()]);
                let key = (a.min(b), a.max(b));
                let r = match known.get(&key) {
                    Some(&r) => r,
                    None => {
                        let r = self.edge_rate(f, k, tolerance, max_rate)?;
                        known.insert(key, r);
                        r
                    }
                };
                rf.push(r);
            }
        }
        Ok(rates)
    }

    /// Tessellates every base face with a limit surface at the per-edge rates of
    /// [`edge_rates`](Self::edge_rates)`(tolerance, max_rate)`: the points of each base
    /// edge at `s / r` for its own rate `r`, evaluated once and shared by index (so shared
    /// edges are bit-identical and welded, and a closed input gives a closed 2-manifold
    /// with the input's Euler characteristic); each face's interior at the largest rate
    /// `R` of its edges, a grid of quads at `(i, j) / R`. A face whose edges all have rate
    /// `R` is the uniform `R x R` grid of quads; otherwise its outer ring is stitched with
    /// triangles ([`Tessellation::triangles`]) from each edge's points to the interior
    /// grid's outer line (points `1 / R` from the edge), as OpenSubdiv Bfr's
    /// `Tessellation` stitches its outer rates to its inner rate. Every vertex records the
    /// `(face, u, v)` it was evaluated at.
    ///
    /// # Errors
    /// Those of [`edge_rates`](Self::edge_rates), and [`EvalError::Unsupported`] when the
    /// output would have more than `u32::MAX` vertices.
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(8, &[4; 6], &fv), &p).unwrap();
    /// let t = s.tessellate_tolerance(0.01, 64).unwrap();
    /// let faces = t.quads.len() + t.triangles.len();
    /// // Closed: every edge is shared by two faces, 2 E = 4 Q + 3 T, and V - E + F = 2.
    /// let e = (4 * t.quads.len() + 3 * t.triangles.len()) / 2;
    /// assert_eq!(t.positions.len() + faces - e, 2);
    /// ```
    pub fn tessellate_tolerance(
        &self,
        tolerance: f64,
        max_rate: usize,
    ) -> Result<Tessellation, EvalError> {
        let rates = self.edge_rates(tolerance, max_rate)?;
        self.tessellate_edge_rates(&rates)
    }

    /// Whether [`edge_rates`](Self::edge_rates) and
    /// [`tessellate_tolerance`](Self::tessellate_tolerance) take this surface: Catmull-Clark
    /// with every face that has a limit surface a quad (Loop and non-quads are not built at
    /// per-edge rates yet; [`rate_for_tolerance`](Self::rate_for_tolerance) serves them).
    ///
    /// ```
    /// # use krpa_scheme::{Options, SchemeKind}; use krpa_subdiv::*;
    /// let p: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    /// let fv = [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5];
    /// let s = LimitSurface::new(SchemeKind::CatmullClark, Options::default(), &TopologyDescriptor::new(8, &[4; 6], &fv), &p).unwrap();
    /// assert!(s.edge_rates_supported());
    /// ```
    pub fn edge_rates_supported(&self) -> bool {
        self.check_quads().is_ok()
    }

    /// Loop and non-quad faces are not built yet at per-edge rates.
    fn check_quads(&self) -> Result<(), EvalError> {
        if self.is_loop() {
            return Err(EvalError::Unsupported {
                face: 0,
                what: "per-edge tessellation rates under Loop",
            });
        }
        for f in 0..self.num_faces() {
            if self.has_limit(f) && self.num_subfaces(f) != 1 {
                return Err(EvalError::Unsupported {
                    face: f,
                    what: "a per-edge tessellation rate on a face that is not a quad",
                });
            }
        }
        Ok(())
    }

    /// The smallest rate of edge `k` of quad `f` within `tolerance` (see `edge_rates`).
    fn edge_rate(
        &self,
        f: usize,
        k: usize,
        tolerance: f64,
        max_rate: usize,
    ) -> Result<usize, EvalError> {
        let mut p = 1;
        while p < max_rate && self.edge_error(f, k, p)? > tolerance {
            p = (2 * p).min(max_rate);
        }
        if p == max_rate && self.edge_error(f, k, p)? > tolerance {
            return Ok(max_rate);
        }
        for r in p / 2 + 1..p {
            if self.edge_error(f, k, r)? <= tolerance {
                return Ok(r);
            }
        }
        Ok(p)
    }

    /// The largest distance of the limit curve of edge `k` of quad `f`, at the middles of
    /// its `r` segments, from the chords' middles.
    fn edge_error(&self, f: usize, k: usize, r: usize) -> Result<f64, EvalError> {
        let mut worst = 0.0f64;
        let mut prev = self.evaluate_at(f, edge_uv(k, 0.0))?;
        for s in 1..=r {
            let next = self.evaluate_at(f, edge_uv(k, s as f64 / r as f64))?;
            let half = 0.5; // not a weight: the middle of a segment
            let mid = self.evaluate_at(f, edge_uv(k, (s as f64 - half) / r as f64))?;
            let e = (0..3)
                .map(|i| (mid[i] - half * (prev[i] + next[i])).powi(2))
                .sum::<f64>()
                .sqrt();
            worst = worst.max(e);
            prev = next;
        }
        Ok(worst)
    }

    fn evaluate_at(&self, f: usize, (u, v): (f64, f64)) -> Result<P3, EvalError> {
        Ok(self.evaluate(f, u, v)?.position)
    }

    /// The tessellation at given per-edge rates (`rates[f][k]`, consistent across shared
    /// edges); see `tessellate_tolerance`.
    fn tessellate_edge_rates(&self, rates: &[Vec<usize>]) -> Result<Tessellation, EvalError> {
        let too_many = EvalError::Unsupported {
            face: 0,
            what: "a tessellation with more than u32::MAX vertices",
        };
        let mut total: u64 = 0;
        for rf in rates {
            let big = rf.iter().copied().max().unwrap_or(0) as u64 + 1;
            total = total
                .checked_add(big.checked_mul(big).ok_or(too_many.clone())?)
                .ok_or(too_many.clone())?;
        }
        if total > u64::from(u32::MAX) {
            return Err(too_many);
        }
        let lev = self.base();
        let mut t = Tessellation::default();
        let mut corner_ids: HashMap<u32, u32> = HashMap::new();
        // Per edge (low, high vertex): the first id of its interior points and whether they
        // run from low to high.
        let mut edge_ids: HashMap<(u32, u32), (u32, bool)> = HashMap::new();
        let push = |t: &mut Tessellation, f: usize, (u, v): (f64, f64)| -> Result<u32, EvalError> {
            let p = self.evaluate(f, u, v)?;
            t.positions.push(p.position);
            t.normals.push(p.normal());
            t.params.push((f as u32, u, v));
            Ok(t.positions.len() as u32 - 1)
        };
        for (f, rf) in rates.iter().enumerate() {
            if rf.is_empty() {
                continue;
            }
            let c = lev.face_vertices(f);
            // The outer ring, edge by edge: ids of the points s = 0..=r of edge k.
            let mut sides: Vec<Vec<u32>> = Vec::with_capacity(4);
            let mut corner = [0u32; 4];
            for (k, id) in corner.iter_mut().enumerate() {
                *id = match corner_ids.get(&c[k]) {
                    Some(&id) => id,
                    None => {
                        let id = push(&mut t, f, edge_uv(k, 0.0))?;
                        corner_ids.insert(c[k], id);
                        id
                    }
                };
            }
            for k in 0..4 {
                let r = rf[k];
                let (a, b) = (c[k], c[(k + 1) % 4]);
                let key = (a.min(b), a.max(b));
                let forward = a < b;
                let (start, owner_forward) = match edge_ids.get(&key) {
                    Some(&x) => x,
                    None => {
                        let start = t.positions.len() as u32;
                        for s in 1..r {
                            push(&mut t, f, edge_uv_step(k, s, r))?;
                        }
                        edge_ids.insert(key, (start, forward));
                        (start, forward)
                    }
                };
                let mut side = Vec::with_capacity(r + 1);
                side.push(corner[k]);
                for s in 1..r {
                    let step = if forward == owner_forward { s } else { r - s };
                    side.push(start + step as u32 - 1);
                }
                side.push(corner[(k + 1) % 4]);
                sides.push(side);
            }
            let n = rf.iter().copied().max().unwrap_or(1);
            let at_grid = |i: usize, j: usize| (i as f64 / n as f64, j as f64 / n as f64);
            let mut grid = vec![0u32; (n + 1) * (n + 1)];
            for j in 1..n {
                for i in 1..n {
                    grid[j * (n + 1) + i] = push(&mut t, f, at_grid(i, j))?;
                }
            }
            let at = |grid: &[u32], i: usize, j: usize| grid[j * (n + 1) + i];
            if rf.iter().all(|&r| r == n) {
                // The uniform grid: the ring is the grid's boundary.
                for (k, side) in sides.iter().enumerate() {
                    for (s, &id) in side.iter().enumerate() {
                        let (i, j) = edge_cell(k, s, n);
                        grid[j * (n + 1) + i] = id;
                    }
                }
                for j in 0..n {
                    for i in 0..n {
                        t.quads.push([
                            at(&grid, i, j),
                            at(&grid, i + 1, j),
                            at(&grid, i + 1, j + 1),
                            at(&grid, i, j + 1),
                        ]);
                    }
                }
                continue;
            }
            // n >= 2 here: the inner quads, then the ring stitched side by side.
            for j in 1..n - 1 {
                for i in 1..n - 1 {
                    t.quads.push([
                        at(&grid, i, j),
                        at(&grid, i + 1, j),
                        at(&grid, i + 1, j + 1),
                        at(&grid, i, j + 1),
                    ]);
                }
            }
            for (k, outer) in sides.iter().enumerate() {
                // The inner line of side k: n - 1 points from inner corner k to k + 1, at
                // (t + 1) / n along the side.
                let inner: Vec<u32> = (0..n - 1)
                    .map(|s| {
                        let (i, j) = inner_cell(k, s, n);
                        at(&grid, i, j)
                    })
                    .collect();
                stitch(&mut t.triangles, outer, &inner, n);
            }
        }
        Ok(t)
    }
}

/// The `(u, v)` of the point at `x` (0 to 1) along edge `k` of a quad, corner `k` to
/// `k + 1` (corners at (0, 0), (1, 0), (1, 1), (0, 1)).
fn edge_uv(k: usize, x: f64) -> (f64, f64) {
    match k {
        0 => (x, 0.0),
        1 => (1.0, x),
        2 => (1.0 - x, 1.0),
        _ => (0.0, 1.0 - x),
    }
}

/// The `(u, v)` of step `s` of `r` along edge `k`, as the uniform grid computes it
/// (`(r - s) / r` rather than `1 - s / r`), so that equal rates give equal parameters.
fn edge_uv_step(k: usize, s: usize, r: usize) -> (f64, f64) {
    let (i, j) = edge_cell(k, s, r);
    (i as f64 / r as f64, j as f64 / r as f64)
}

/// The grid cell of step `s` along edge `k` of an `n x n` grid.
fn edge_cell(k: usize, s: usize, n: usize) -> (usize, usize) {
    match k {
        0 => (s, 0),
        1 => (n, s),
        2 => (n - s, n),
        _ => (0, n - s),
    }
}

/// The grid cell of step `s` (0 to `n - 2`) along the inner line of side `k` (one cell in
/// from edge `k`), from inner corner `k` to inner corner `k + 1`.
fn inner_cell(k: usize, s: usize, n: usize) -> (usize, usize) {
    match k {
        0 => (1 + s, 1),
        1 => (n - 1, 1 + s),
        2 => (n - 1 - s, n - 1),
        _ => (1, n - 1 - s),
    }
}

/// Triangles between an outer line (`outer`, `a + 1` points at `s / a` along the side) and
/// the inner line (`inner`, `b + 1 = n - 1` points at `(t + 1) / n`), counter-clockwise
/// (the inner line on the left), advancing along whichever line's next point comes first.
fn stitch(tris: &mut Vec<[u32; 3]>, outer: &[u32], inner: &[u32], n: usize) {
    let (a, b) = (outer.len() - 1, inner.len() - 1);
    let po = |s: usize| s as f64 / a as f64;
    let pi = |s: usize| (s + 1) as f64 / n as f64;
    let (mut o, mut i) = (0, 0);
    while o < a || i < b {
        if o < a && (i == b || po(o + 1) <= pi(i + 1)) {
            tris.push([outer[o], outer[o + 1], inner[i]]);
            o += 1;
        } else {
            tris.push([outer[o], inner[i + 1], inner[i]]);
            i += 1;
        }
    }
}
