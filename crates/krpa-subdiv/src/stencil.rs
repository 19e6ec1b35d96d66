//! Stencil tables: refined or limit points as weighted sums of the base points.

mod compact;
mod kernel;

pub use compact::{CompactStencilTable, StencilPrecision};

use crate::primvar::{Sink, interpolate_step};
use crate::{Primvar, Refiner, SubdivError};

/// Rows of `(base vertex, weight)` pairs in CSR form (OpenSubdiv's `Far::StencilTable`):
/// row `i` gives vertex `i` of the chosen level as `sum_k w_k P[index_k]` over the base
/// vertices `P`. Indices within a row are sorted.
///
/// ```
/// use krpa_subdiv::{PrimvarRefiner, Refiner, StencilTable, TopologyDescriptor};
/// use krpa_scheme::{Options, SchemeKind};
/// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
/// let mut r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
/// r.refine_uniform(2).unwrap();
/// let st = StencilTable::refined(&r, 2).unwrap();
/// let base = [[0.0f64, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// let mut out = vec![[0.0; 2]; st.len()];
/// st.apply(&base, &mut out).unwrap();
/// let direct = PrimvarRefiner::new(&r).interpolate_all(&base).unwrap();
/// for (a, b) in out.iter().zip(&direct[2]) {
///     assert!((a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15);
/// }
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StencilTable {
    offsets: Vec<u32>,
    indices: Vec<u32>,
    weights: Vec<f64>,
    num_base: usize,
}

struct Rows {
    start: Vec<u32>,
    len: Vec<u32>,
    idx: Vec<u32>,
    w: Vec<f64>,
}

impl Rows {
    fn identity(n: usize) -> Self {
        Rows {
            start: (0..n as u32).collect(),
            len: vec![1; n],
            idx: (0..n as u32).collect(),
            w: vec![1.0; n],
        }
    }
    fn row(&self, i: usize) -> (&[u32], &[f64]) {
        let s = self.start[i] as usize;
        let e = s + self.len[i] as usize;
        (&self.idx[s..e], &self.w[s..e])
    }
}

/// Adds `s` times the row `(idx, w)` to the dense accumulator `acc`, listing in `touched`
/// the entries that were zero.
fn add_row(acc: &mut [f64], touched: &mut Vec<u32>, idx: &[u32], w: &[f64], s: f64) {
    for (&i, &x) in idx.iter().zip(w) {
        let a = &mut acc[i as usize];
        // A sum that returns to zero may be listed twice: rows are deduplicated.
        if *a == 0.0 {
            touched.push(i);
        }
        *a += s * x;
    }
}

/// Moves the nonzero sums of `acc` at the `touched` entries (in index order) to `idx` /
/// `w`, leaving `acc` zero; returns how many there were.
fn take_row(acc: &mut [f64], touched: &mut Vec<u32>, idx: &mut Vec<u32>, w: &mut Vec<f64>) -> u32 {
    touched.sort_unstable();
    touched.dedup();
    let start = idx.len();
    for &i in touched.iter() {
        let a = core::mem::take(&mut acc[i as usize]);
        if a != 0.0 {
            idx.push(i);
            w.push(a);
        }
    }
    (idx.len() - start) as u32
}

/// One term of a child vertex: `w` times parent vertex `src` or (with `child`) the finished
/// child vertex `src`.
#[derive(Clone, Copy)]
struct Term {
    src: u32,
    child: bool,
    w: f64,
}

/// A sink that records one refinement step's terms, child vertex by child vertex in the
/// order the masks give them, and the depth of each child: 0 when it reads parent vertices
/// only, otherwise one more than the deepest child vertex it reads (Catmull-Clark's edge
/// and vertex points read the face points: depth 1).
struct Recorder {
    start: Vec<usize>,
    len: Vec<usize>,
    depth: Vec<u32>,
    terms: Vec<Term>,
    current: u32,
}

impl Recorder {
    fn new(n: usize) -> Self {
        Recorder {
            start: vec![0; n],
            len: vec![0; n],
            depth: vec![0; n],
            terms: Vec::new(),
            current: 0,
        }
    }
    fn terms(&self, dst: usize) -> &[Term] {
        &self.terms[self.start[dst]..self.start[dst] + self.len[dst]]
    }
}

impl Sink for Recorder {
    fn begin(&mut self, dst: usize) {
        self.start[dst] = self.terms.len();
        self.current = 0;
    }
    fn parent(&mut self, _dst: usize, src: usize, w: f64) {
        self.terms.push(Term {
            src: src as u32,
            child: false,
            w,
        });
    }
    fn child(&mut self, _dst: usize, other: usize, w: f64) {
        self.terms.push(Term {
            src: other as u32,
            child: true,
            w,
        });
        self.current = self.current.max(self.depth[other] + 1);
    }
    fn end(&mut self, dst: usize) {
        self.len[dst] = self.terms.len() - self.start[dst];
        self.depth[dst] = self.current;
    }
}

/// The stencils of one step's child vertices over the base vertices: the rows of the
/// recorded terms composed with the stencils `parent` of the parent vertices (and with the
/// child rows already formed), depth by depth, the rows of one depth in parallel chunks.
/// Each row is formed from its terms in their recorded order, so the result does not depend
/// on the number of threads (nor on the chunking).
fn compose_step(parent: &Rows, rec: &Recorder, nb: usize) -> Rows {
    let n = rec.start.len();
    let mut child = Rows {
        start: vec![0; n],
        len: vec![0; n],
        idx: Vec::new(),
        w: Vec::new(),
    };
    let chunk = crate::par::CHUNK;
    let max_depth = rec.depth.iter().copied().max().unwrap_or(0);
    for d in 0..=max_depth {
        let rows: Vec<usize> = (0..n).filter(|&i| rec.depth[i] == d).collect();
        let done = &child;
        let parts = crate::par::map_tasks(
            rows.len().div_ceil(chunk),
            || (vec![0.0; nb], Vec::new()),
            |(acc, touched), c| {
                let mine = &rows[c * chunk..((c + 1) * chunk).min(rows.len())];
                let (mut lens, mut idx, mut w) = (Vec::with_capacity(mine.len()), vec![], vec![]);
                for &dst in mine {
                    touched.clear();
                    for t in rec.terms(dst) {
                        let (i, x) = if t.child {
                            done.row(t.src as usize)
                        } else {
                            parent.row(t.src as usize)
                        };
                        add_row(acc, touched, i, x, t.w);
                    }
                    lens.push(take_row(acc, touched, &mut idx, &mut w));
                }
                (lens, idx, w)
            },
        );
        for (c, (lens, idx, w)) in parts.into_iter().enumerate() {
            let mut at = child.idx.len() as u32;
            for (j, l) in lens.into_iter().enumerate() {
                let dst = rows[c * chunk + j];
                child.start[dst] = at;
                child.len[dst] = l;
                at += l;
            }
            child.idx.extend(idx);
            child.w.extend(w);
        }
    }
    child
}

impl StencilTable {
    /// The stencils of the vertices of `level` over the base vertices, composed level by
    /// level with the same masks as [`PrimvarRefiner`](crate::PrimvarRefiner) (for the
    /// five schemes beyond OpenSubdiv's, its per-step weight tables), for every scheme.
    ///
    /// # Errors
    /// [`SubdivError::NoSuchLevel`] when `level` was not refined.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// let st = StencilTable::refined(&r, 1).unwrap();
    /// assert_eq!(st.row(3), (&[0u32, 1][..], &[0.5, 0.5][..])); // an edge midpoint
    /// // Mid-edge on one quad: a child vertex per edge, the mean of its ends.
    /// let quad = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let r = refine(SchemeKind::MidEdge, Options::default(), &quad, 1).unwrap();
    /// assert_eq!(StencilTable::refined(&r, 1).unwrap().row(0), (&[0u32, 1][..], &[0.5, 0.5][..]));
    /// ```
    pub fn refined(refiner: &Refiner, level: usize) -> Result<Self, SubdivError> {
        let rows = Self::rows(refiner, level)?;
        Ok(Self::from_rows(&rows, refiner.level(0).num_vertices()))
    }

    fn rows(refiner: &Refiner, level: usize) -> Result<Rows, SubdivError> {
        if level >= refiner.num_levels() {
            return Err(SubdivError::NoSuchLevel {
                level,
                levels: refiner.num_levels(),
            });
        }
        let nb = refiner.level(0).num_vertices();
        let mut rows = Rows::identity(nb);
        for l in 1..=level {
            let n = refiner.num_vertices(l);
            let mut rec = Recorder::new(n);
            match refiner.weight_table(l - 1) {
                // The step's weight table, row by row.
                Some(t) => {
                    for i in 0..t.len() {
                        rec.begin(i);
                        t.for_each_term(i, |parent, w| rec.parent(i, parent, w));
                        rec.end(i);
                    }
                }
                None => {
                    crate::primvar::check_masks(refiner.scheme(), "stencils")?;
                    interpolate_step(
                        refiner.scheme(),
                        &refiner.options(),
                        refiner.level(l - 1),
                        refiner.vertex_rules(l),
                        refiner.refinement(l - 1),
                        &mut rec,
                    );
                }
            }
            rows = compose_step(&rows, &rec, nb);
        }
        Ok(rows)
    }

    fn from_rows(rows: &Rows, num_base: usize) -> Self {
        let mut t = StencilTable {
            offsets: vec![0],
            num_base,
            ..Self::default()
        };
        for i in 0..rows.start.len() {
            let (idx, w) = rows.row(i);
            t.indices.extend_from_slice(idx);
            t.weights.extend_from_slice(w);
            t.offsets.push(t.indices.len() as u32);
        }
        t
    }

    /// Stencils of the limit positions (and, when `tangents`, of the two limit tangents) at
    /// the vertices of `level`, over the base vertices: the masks of
    /// [`PrimvarRefiner::limit`](crate::PrimvarRefiner::limit) composed with the refined
    /// stencils of `level`, for every scheme where it has a rule (the dual schemes: the
    /// limit of each vertex's face one level down).
    ///
    /// # Errors
    /// [`SubdivError::NoSuchLevel`] when `level` was not refined,
    /// [`SubdivError::NoLimitRule`] naming the first vertex without a rule.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::Bilinear, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// let [pos, _, _] = StencilTable::limit(&r, 1, false).unwrap();
    /// assert_eq!(pos.row(0), (&[0u32][..], &[1.0][..])); // bilinear limits are the points
    /// // Butterfly interpolates: the limit stencil of a refined vertex is its refined stencil.
    /// let r = refine(SchemeKind::Butterfly, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// let [pos, _, _] = StencilTable::limit(&r, 1, false).unwrap();
    /// assert_eq!(pos.row(3), StencilTable::refined(&r, 1).unwrap().row(3));
    /// ```
    pub fn limit(
        refiner: &Refiner,
        level: usize,
        tangents: bool,
    ) -> Result<[Self; 3], SubdivError> {
        crate::limit::check_sites(refiner.scheme(), false)?;
        Self::limit_rows(refiner, level, false, tangents)
    }

    /// Stencils of the limit points (and, when `tangents`, of the two tangents) at the
    /// faces of `level` for the dual schemes (Doo-Sabin, mid-edge): the masks of
    /// [`PrimvarRefiner::face_limit`](crate::PrimvarRefiner::face_limit) composed with the
    /// refined stencils of `level`, one row per face.
    ///
    /// # Errors
    /// [`SubdivError::NoSuchLevel`] when `level` was not refined,
    /// [`SubdivError::LimitSites`] for the primal schemes (see [`limit`](Self::limit)).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::MidEdge, Options::default(), &TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]), 1).unwrap();
    /// let [pos, _, _] = StencilTable::face_limit(&r, 1, false).unwrap();
    /// // The child face of the quad: the centroid of its edge midpoints, that of the quad.
    /// assert_eq!(pos.row(0), (&[0u32, 1, 2, 3][..], &[0.25; 4][..]));
    /// ```
    pub fn face_limit(
        refiner: &Refiner,
        level: usize,
        tangents: bool,
    ) -> Result<[Self; 3], SubdivError> {
        crate::limit::check_sites(refiner.scheme(), true)?;
        Self::limit_rows(refiner, level, true, tangents)
    }

    fn limit_rows(
        refiner: &Refiner,
        level: usize,
        faces: bool,
        tangents: bool,
    ) -> Result<[Self; 3], SubdivError> {
        let rows = Self::rows(refiner, level)?;
        let nb = refiner.level(0).num_vertices();
        let mut out: [StencilTable; 3] = core::array::from_fn(|_| StencilTable {
            offsets: vec![0],
            num_base: nb,
            ..Self::default()
        });
        let mut acc = vec![0.0; nb];
        let mut touched = Vec::new();
        let mut first_error = None;
        crate::limit::for_each_limit(refiner, level, faces, tangents, |site, t| {
            let t = match t {
                Ok(t) => t,
                Err(e) => {
                    first_error.get_or_insert((site, e));
                    return;
                }
            };
            for (k, terms) in [&t.pos, &t.tan1, &t.tan2].into_iter().enumerate() {
                if k > 0 && !tangents {
                    continue;
                }
                touched.clear();
                for &(v, w) in terms {
                    let (i, x) = rows.row(v as usize);
                    add_row(&mut acc, &mut touched, i, x, w);
                }
                let tab = &mut out[k];
                take_row(&mut acc, &mut touched, &mut tab.indices, &mut tab.weights);
                tab.offsets.push(tab.indices.len() as u32);
            }
        });
        if let Some((site, e)) = first_error {
            return Err(crate::limit::no_rule_error(
                refiner.scheme(),
                level,
                faces,
                site,
                e,
            ));
        }
        Ok(out)
    }

    /// The stencils of the face-varying values of `level` of `fvar`'s channel over the
    /// channel's base values (OpenSubdiv's `Far::StencilTableFactory::Create` with
    /// `INTERPOLATE_FACE_VARYING` and the channel's index): the same rows
    /// [`FVarRefiner::interpolate`](crate::FVarRefiner::interpolate) applies, composed
    /// level by level. Row `i` is value `i` of the level (numbered as
    /// [`FVarRefiner::indices`](crate::FVarRefiner::indices) names them).
    ///
    /// # Errors
    /// [`SubdivError::NoSuchLevel`] for a level not below `fvar.num_levels()`.
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// // Two quads with a UV seam along their shared edge: 8 values at level 0.
    /// let d = TopologyDescriptor::new(6, &[4, 4], &[0, 1, 4, 3, 1, 2, 5, 4]);
    /// let r = refine(SchemeKind::CatmullClark, Options::default(), &d, 2).unwrap();
    /// let c = FVarChannel::new(8, vec![0, 1, 2, 3, 4, 5, 6, 7]).unwrap();
    /// let f = FVarRefiner::new(&r, &c, FVarLinearInterpolation::None).unwrap();
    /// let st = StencilTable::face_varying(&f, 2).unwrap();
    /// let base: Vec<[f64; 2]> = (0..8).map(|k| [k as f64, (k * k % 5) as f64]).collect();
    /// let mut out = vec![[0.0; 2]; st.len()];
    /// st.apply(&base, &mut out).unwrap();
    /// let direct = f.interpolate_all(&base).unwrap();
    /// for (a, b) in out.iter().zip(&direct[2]) {
    ///     assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12);
    /// }
    /// assert_eq!(st.num_base(), 8);
    /// ```
    pub fn face_varying(fvar: &crate::FVarRefiner<'_>, level: usize) -> Result<Self, SubdivError> {
        fvar.stencil_table(level, false)
    }

    /// The stencils of the face-varying limit values at `level` over the channel's base
    /// values (the rows of [`FVarRefiner::limit`](crate::FVarRefiner::limit) after those of
    /// [`face_varying`](Self::face_varying)).
    ///
    /// # Errors
    /// As [`face_varying`](Self::face_varying).
    ///
    /// ```
    /// # use krpa_scheme::*; use krpa_subdiv::*;
    /// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    /// let r = refine(SchemeKind::CatmullClark, Options::default(), &d, 1).unwrap();
    /// let f = FVarRefiner::new(&r, &FVarChannel::new(4, vec![0, 1, 2, 3]).unwrap(), FVarLinearInterpolation::None).unwrap();
    /// let st = StencilTable::face_varying_limit(&f, 1).unwrap();
    /// let base = [0.0_f64, 6.0, 12.0, 6.0];
    /// let mut out = vec![0.0; st.len()];
    /// st.apply(&base, &mut out).unwrap();
    /// let direct = f.limit(1, &f.interpolate(1, &base).unwrap()).unwrap();
    /// assert!(out.iter().zip(&direct).all(|(a, b)| (a - b).abs() < 1e-12));
    /// ```
    pub fn face_varying_limit(
        fvar: &crate::FVarRefiner<'_>,
        level: usize,
    ) -> Result<Self, SubdivError> {
        fvar.stencil_table(level, true)
    }

    /// The table whose row `i` is base value `i`.
    pub(crate) fn identity(n: usize) -> Self {
        StencilTable {
            offsets: (0..=n as u32).collect(),
            indices: (0..n as u32).collect(),
            weights: vec![1.0; n],
            num_base: n,
        }
    }

    /// A table of CSR parts the crate built (offsets from 0, sorted rows).
    pub(crate) fn from_csr(
        offsets: Vec<u32>,
        indices: Vec<u32>,
        weights: Vec<f64>,
        num_base: usize,
    ) -> Self {
        StencilTable {
            offsets,
            indices,
            weights,
            num_base,
        }
    }

    /// Number of stencils (rows).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// assert_eq!(StencilTable::refined(&r, 1).unwrap().len(), 6);
    /// ```
    pub fn len(&self) -> usize {
        // A default table has no offsets at all: no stencils.
        self.offsets.len().saturating_sub(1)
    }
    /// Whether there are no stencils.
    ///
    /// ```
    /// assert!(krpa_subdiv::StencilTable::default().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.offsets.len() <= 1
    }
    /// Stencil `i`: base vertex indices and weights. Panics if `i >= len()`.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// let st = StencilTable::refined(&r, 1).unwrap();
    /// let (i, w) = st.row(0);
    /// assert_eq!((i.len(), w.iter().sum::<f64>()), (3, 1.0));
    /// ```
    pub fn row(&self, i: usize) -> (&[u32], &[f64]) {
        let (s, e) = (self.offsets[i] as usize, self.offsets[i + 1] as usize);
        (&self.indices[s..e], &self.weights[s..e])
    }

    /// `out[i] = sum_k w_k base[index_k]` for every stencil.
    ///
    /// # Errors
    /// [`SubdivError::BufferLength`] when `base` does not hold one value per base vertex or
    /// `out` one per stencil, [`SubdivError::NonFinite`] naming the first base value that is
    /// NaN or infinite.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// let st = StencilTable::refined(&r, 1).unwrap();
    /// let mut out = [0.0f64; 6];
    /// st.apply(&[0.0, 3.0, 6.0], &mut out).unwrap();
    /// assert_eq!(out[3], 1.5);
    /// assert!(st.apply(&[0.0], &mut out).is_err());
    /// ```
    pub fn apply<P: Primvar>(&self, base: &[P], out: &mut [P]) -> Result<(), SubdivError> {
        if base.len() != self.num_base {
            return Err(SubdivError::BufferLength {
                what: "stencil sources",
                expected: self.num_base,
                found: base.len(),
            });
        }
        if out.len() != self.len() {
            return Err(SubdivError::BufferLength {
                what: "stencil results",
                expected: self.len(),
                found: out.len(),
            });
        }
        crate::primvar::check_finite(0, base)?;
        let (all_offsets, indices, weights) =
            (&self.offsets[..], &self.indices[..], &self.weights[..]);
        // The plain loop (the kernels' term order, [`kernel::row_sum`]): the fixed-length
        // dispatch of `kernel::row_value` measured slower here than this loop (issue 16's
        // stencil run), so the CSR table keeps it.
        crate::par::for_chunks(out, |start, chunk| {
            let offsets = &all_offsets[start..start + chunk.len() + 1];
            for (o, se) in chunk.iter_mut().zip(offsets.windows(2)) {
                let (s, e) = (se[0] as usize, se[1] as usize);
                let (idx, w) = (&indices[s..e], &weights[s..e]);
                // Two sums in locals (registers for small primvars) taking alternate terms,
                // so that consecutive additions need not wait for each other; one store.
                let mut even = o.clone();
                even.clear();
                let mut odd = even.clone();
                let (ki, wi) = (idx.chunks_exact(2), w.chunks_exact(2));
                let (kr, wr) = (ki.remainder(), wi.remainder());
                for (k, x) in ki.zip(wi) {
                    even.add_weighted(&base[k[0] as usize], x[0]);
                    odd.add_weighted(&base[k[1] as usize], x[1]);
                }
                if let (Some(&k), Some(&x)) = (kr.first(), wr.first()) {
                    even.add_weighted(&base[k as usize], x);
                }
                // not a weight: the two partial sums are added with unit factor
                even.add_weighted(&odd, 1.0);
                *o = even;
            }
        });
        Ok(())
    }

    /// The stencils applied to `base`, in a new vector: each value written once, in order,
    /// straight into the vector's storage (no pre-filled buffer; parallel over chunks of
    /// rows with the `rayon` feature). Equal to [`apply`](Self::apply) bit for bit.
    ///
    /// # Errors
    /// As [`apply`](Self::apply); [`SubdivError::BufferLength`] also for a table of
    /// (necessarily empty) stencils over no base values, whose zeros have no value to be
    /// made from.
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// let st = StencilTable::refined(&r, 1).unwrap();
    /// let out = st.apply_to_vec(&[0.0f64, 3.0, 6.0]).unwrap();
    /// assert_eq!((out.len(), out[3]), (6, 1.5));
    /// assert!(st.apply_to_vec(&[0.0f64]).is_err());
    /// ```
    pub fn apply_to_vec<P: Primvar>(&self, base: &[P]) -> Result<Vec<P>, SubdivError> {
        if base.len() != self.num_base {
            return Err(SubdivError::BufferLength {
                what: "stencil sources",
                expected: self.num_base,
                found: base.len(),
            });
        }
        crate::primvar::check_finite(0, base)?;
        let Some(zero) = compact::zero_of(base, self.len())? else {
            return Ok(Vec::new());
        };
        let mut out = Vec::with_capacity(self.len());
        let (offsets, indices, weights) = (&self.offsets[..], &self.indices[..], &self.weights[..]);
        crate::par::extend_indexed(
            &mut out,
            0..self.len(),
            || (),
            |_, i| {
                let (s, e) = (offsets[i] as usize, offsets[i + 1] as usize);
                kernel::row_value(base, &indices[s..e], &weights[s..e], &zero)
            },
        );
        Ok(out)
    }
}

// The table's flat parts: CSR slices for GPU upload or other engines (each a slice of
// plain `u32` / `f64`, so `bytemuck::cast_slice` views them as bytes), and the validating
// constructor that takes them back.
impl StencilTable {
    /// Builds a table from its CSR parts: stencil `i` is
    /// `indices[offsets[i]..offsets[i + 1]]` with the same range of `weights`, over
    /// `num_base` base vertices (the layout of OpenSubdiv's `Far::StencilTable`, with
    /// offsets instead of sizes).
    ///
    /// # Errors
    /// [`SubdivError::InvalidStencilTable`] naming the first stencil at fault when
    /// `offsets` is empty or does not start at 0, decreases, or does not end at
    /// `indices.len()`; when `weights` and `indices` differ in length; when an index is at
    /// or above `num_base` or the indices of a stencil do not increase strictly; when a
    /// weight is NaN or infinite.
    ///
    /// ```
    /// use krpa_subdiv::{StencilTable, SubdivError};
    /// // Two stencils over three base vertices: P0 and (P1 + P2) / 2.
    /// let st = StencilTable::from_parts(vec![0, 1, 3], vec![0, 1, 2], vec![1.0, 0.5, 0.5], 3)?;
    /// let mut out = [0.0f64; 2];
    /// st.apply(&[2.0, 4.0, 8.0], &mut out)?;
    /// assert_eq!(out, [2.0, 6.0]);
    /// assert_eq!((st.offsets(), st.indices(), st.weights(), st.num_base()), (&[0, 1, 3][..], &[0, 1, 2][..], &[1.0, 0.5, 0.5][..], 3));
    /// let e = StencilTable::from_parts(vec![0, 1, 3], vec![0, 2, 1], vec![1.0, 0.5, 0.5], 3);
    /// assert!(matches!(e, Err(SubdivError::InvalidStencilTable { stencil: 1, .. })));
    /// # Ok::<(), SubdivError>(())
    /// ```
    pub fn from_parts(
        offsets: Vec<u32>,
        indices: Vec<u32>,
        weights: Vec<f64>,
        num_base: usize,
    ) -> Result<Self, SubdivError> {
        let bad = |stencil: usize, problem: &'static str| {
            Err(SubdivError::InvalidStencilTable { stencil, problem })
        };
        if offsets.first() != Some(&0) {
            return bad(0, "the offsets must start with 0");
        }
        if weights.len() != indices.len() {
            return bad(0, "indices and weights differ in length");
        }
        if offsets.last().map(|&o| o as usize) != Some(indices.len()) {
            return bad(
                offsets.len().saturating_sub(2),
                "the last offset is not the number of indices",
            );
        }
        for (i, w) in offsets.windows(2).enumerate() {
            let (s, e) = (w[0] as usize, w[1] as usize);
            if e < s {
                return bad(i, "the offsets decrease");
            }
            let row = &indices[s..e];
            if row.iter().any(|&k| k as usize >= num_base) {
                return bad(i, "an index is not below the number of base vertices");
            }
            if row.windows(2).any(|p| p[1] <= p[0]) {
                return bad(i, "the indices of a stencil must increase strictly");
            }
            if weights[s..e].iter().any(|x| !x.is_finite()) {
                return bad(i, "a weight is NaN or infinite");
            }
        }
        Ok(Self {
            offsets,
            indices,
            weights,
            num_base,
        })
    }

    /// The CSR offsets, `len() + 1` of them: stencil `i` is entries
    /// `offsets[i]..offsets[i + 1]` of [`indices`](Self::indices) and
    /// [`weights`](Self::weights).
    ///
    /// ```
    /// # use krpa_subdiv::*; use krpa_scheme::*;
    /// let r = refine(SchemeKind::Loop, Options::default(), &TopologyDescriptor::new(3, &[3], &[0, 1, 2]), 1).unwrap();
    /// let st = StencilTable::refined(&r, 1).unwrap();
    /// assert_eq!(st.offsets().len(), st.len() + 1);
    /// assert_eq!(*st.offsets().last().unwrap() as usize, st.indices().len());
    /// ```
    pub fn offsets(&self) -> &[u32] {
        &self.offsets
    }

    /// The base-vertex index of every entry, stencil after stencil (sorted within one).
    ///
    /// ```
    /// let st = krpa_subdiv::StencilTable::from_parts(vec![0, 2], vec![0, 1], vec![0.5, 0.5], 2).unwrap();
    /// assert_eq!(st.indices(), &[0, 1]);
    /// ```
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// The weight of every entry, parallel to [`indices`](Self::indices).
    ///
    /// ```
    /// let st = krpa_subdiv::StencilTable::from_parts(vec![0, 2], vec![0, 1], vec![0.25, 0.75], 2).unwrap();
    /// assert_eq!(st.weights(), &[0.25, 0.75]);
    /// ```
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The number of base vertices the stencils read (the length [`apply`](Self::apply)
    /// expects of its input).
    ///
    /// ```
    /// let st = krpa_subdiv::StencilTable::from_parts(vec![0, 1], vec![4], vec![1.0], 5).unwrap();
    /// assert_eq!(st.num_base(), 5);
    /// ```
    pub fn num_base(&self) -> usize {
        self.num_base
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The level-by-level composition as it was before the parallel build: one sink that
    /// forms each row as the masks name its terms.
    struct SequentialSink<'a> {
        parent: &'a Rows,
        child: Rows,
        acc: Vec<f64>,
        touched: Vec<u32>,
    }

    impl Sink for SequentialSink<'_> {
        fn begin(&mut self, _dst: usize) {
            self.touched.clear();
        }
        fn parent(&mut self, _dst: usize, src: usize, w: f64) {
            let (i, x) = self.parent.row(src);
            add_row(&mut self.acc, &mut self.touched, i, x, w);
        }
        fn child(&mut self, _dst: usize, other: usize, w: f64) {
            let (s, e) = (
                self.child.start[other] as usize,
                (self.child.start[other] + self.child.len[other]) as usize,
            );
            let (i, x) = (self.child.idx[s..e].to_vec(), self.child.w[s..e].to_vec());
            add_row(&mut self.acc, &mut self.touched, &i, &x, w);
        }
        fn end(&mut self, dst: usize) {
            self.child.start[dst] = self.child.idx.len() as u32;
            self.child.len[dst] = take_row(
                &mut self.acc,
                &mut self.touched,
                &mut self.child.idx,
                &mut self.child.w,
            );
        }
    }

    fn sequential(refiner: &Refiner, level: usize) -> StencilTable {
        let nb = refiner.level(0).num_vertices();
        let mut rows = Rows::identity(nb);
        for l in 1..=level {
            let n = refiner.num_vertices(l);
            let mut sink = SequentialSink {
                parent: &rows,
                child: Rows {
                    start: vec![0; n],
                    len: vec![0; n],
                    idx: Vec::new(),
                    w: Vec::new(),
                },
                acc: vec![0.0; nb],
                touched: Vec::new(),
            };
            match refiner.weight_table(l - 1) {
                Some(t) => {
                    for i in 0..t.len() {
                        sink.begin(i);
                        t.for_each_term(i, |p, w| sink.parent(i, p, w));
                        sink.end(i);
                    }
                }
                None => interpolate_step(
                    refiner.scheme(),
                    &refiner.options(),
                    refiner.level(l - 1),
                    refiner.vertex_rules(l),
                    refiner.refinement(l - 1),
                    &mut sink,
                ),
            }
            rows = sink.child;
        }
        StencilTable::from_rows(&rows, nb)
    }

    /// The depth-by-depth build (in chunks, on one and on two threads) equals the
    /// sequential one-sink composition entry for entry: Catmull-Clark on two production
    /// meshes with their creases (face points at depth 0, edge and vertex points reading
    /// them at depth 1), Loop and two table schemes on a triangle torus.
    #[test]
    fn parallel_build_equals_sequential_build() {
        use krpa_scheme::{Options, SchemeKind};
        let mut cases = Vec::new();
        for name in ["T-Rex", "Bigguy"] {
            let path = krpa_testkit::data::data_path(&format!("meshes/{name}.obj"));
            let soup = krpa_testkit::data::load_obj(&path).expect("mesh").soup;
            cases.push((SchemeKind::CatmullClark, soup, 2));
        }
        let torus = krpa_testkit::shapes::tri_torus(12, 10);
        for scheme in [SchemeKind::Loop, SchemeKind::Sqrt3, SchemeKind::Butterfly] {
            cases.push((scheme, torus.clone(), 2));
        }
        for (scheme, soup, level) in cases {
            let creases: Vec<[u32; 2]> = soup.creases.iter().map(|c| [c.0, c.1]).collect();
            let cs: Vec<f32> = soup.creases.iter().map(|c| c.2).collect();
            let d = crate::TopologyDescriptor::new(
                soup.num_vertices(),
                &soup.face_sizes,
                &soup.face_indices,
            )
            .with_creases(&creases, &cs);
            let r = crate::refine(scheme, Options::default(), &d, level).expect("refines");
            let want = sequential(&r, level);
            assert!(want.len() > 1000, "{scheme:?}: {}", want.len());
            for threads in [1, 2] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .expect("pool");
                let got = pool
                    .install(|| StencilTable::refined(&r, level))
                    .expect("st");
                assert!(got == want, "{scheme:?}, {threads} threads: tables differ");
            }
        }
    }
}
