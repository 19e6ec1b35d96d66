//! [`CompactStencilTable`]: a stencil table laid out for application, moving as few bytes
//! per entry as the table allows.

use super::StencilTable;
use super::kernel::{self, Index, Weight};
use crate::{Primvar, SubdivError};

/// Rows per run and per parallel task (about): a run of rows of equal size never spans more.
const RUN_ROWS: usize = crate::par::CHUNK;

/// The largest base-vertex count whose indices are stored in 16 bits.
// not a weight: the number of values of a u16
const U16_BASE: usize = 1 << 16;

/// The precision [`StencilTable::to_compact`] stores a table's weights in.
///
/// * `F64`: the weights as they are; application gives the same values as
///   [`StencilTable::apply`], bit for bit.
/// * `F32`: every weight rounded to the nearest `f32` (half the bytes). The arithmetic of
///   application stays that of the primvar (`f64` for `[f64; 3]`); only the weights are
///   rounded, each by at most `2^-24 |w|` (`|w| >= 2^-126`, the normal range of `f32`) or
///   `2^-150` (below it). When every weight is exactly an `f32`
///   ([`StencilTable::is_f32_exact`]; Catmull-Clark's weights on regular meshes are dyadic
///   and are), the results equal the `F64` table's bit for bit; otherwise
///   [`StencilTable::f32_error_bound`] bounds the difference.
///
/// ```
/// use krpa_subdiv::{StencilPrecision, StencilTable};
/// let st = StencilTable::from_parts(vec![0, 2], vec![0, 1], vec![0.1, 0.9], 2).unwrap();
/// let c = st.to_compact(StencilPrecision::F32).unwrap();
/// assert_eq!(c.precision(), StencilPrecision::F32);
/// assert!(!c.is_exact()); // 0.1 is not an f32
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StencilPrecision {
    /// `f64` weights (8 bytes each).
    F64,
    /// `f32` weights (4 bytes each), widened exactly to `f64` for the arithmetic.
    F32,
}

#[derive(Clone, Debug, PartialEq)]
enum Indices {
    U16(Vec<u16>),
    U32(Vec<u32>),
}

#[derive(Clone, Debug, PartialEq)]
enum Weights {
    F64(Vec<f64>),
    F32(Vec<f32>),
}

/// Consecutive rows of one size: the rows up to (not including) `end`, `size` entries each.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Run {
    end: u32,
    size: u32,
}

/// Where a parallel task starts: its first run, row and entry.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Task {
    run: u32,
    row: u32,
    entry: u32,
}

/// A stencil table laid out for repeated application (OpenSubdiv's `Far::StencilTable`
/// holds a size and an offset per row, an `int` index and a weight per entry):
///
/// * rows of equal size in runs, so that the table keeps one `(end, size)` pair per run
///   instead of an offset per row, and the inner loop over a run's rows has a fixed length
///   (compiled for every size up to 32);
/// * base-vertex indices in 16 bits when the table reads at most 65 536 base vertices
///   (most cages), 32 otherwise;
/// * weights in `f64` or `f32` ([`StencilPrecision`]).
///
/// An entry is 10 bytes (`u16` + `f64`) or 6 (`u16` + `f32`), against the 12 of
/// [`StencilTable`]'s CSR arrays. Application writes every output once, in order, in
/// parallel chunks of rows with the `rayon` feature; the result does not depend on the
/// number of threads. Built by [`StencilTable::to_compact`]; [`to_table`](Self::to_table)
/// gives the CSR form back (weights widened exactly).
///
/// ```
/// # use krpa_subdiv::*; use krpa_scheme::*;
/// let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
/// let r = refine(SchemeKind::CatmullClark, Options::default(), &d, 2).unwrap();
/// let st = StencilTable::refined(&r, 2).unwrap();
/// let c = st.to_compact(StencilPrecision::F32).unwrap();
/// let base = [[0.0f64, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// let mut out = vec![[0.0; 2]; st.len()];
/// st.apply(&base, &mut out).unwrap();
/// // Catmull-Clark's weights on one quad are dyadic: f32 holds them exactly.
/// assert!(c.is_exact());
/// assert_eq!(c.apply_to_vec(&base).unwrap(), out);
/// assert!(c.num_bytes() < 12 * st.indices().len());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct CompactStencilTable {
    runs: Vec<Run>,
    /// Task starts, then one past the end (`runs.len()`, `len()`, the number of entries).
    tasks: Vec<Task>,
    indices: Indices,
    weights: Weights,
    num_base: usize,
    len: usize,
    exact: bool,
}

impl StencilTable {
    /// The table in the compact layout of [`CompactStencilTable`], with weights of
    /// `precision`.
    ///
    /// # Errors
    /// [`SubdivError::InvalidStencilTable`] naming the first stencil with a weight beyond
    /// `f32`'s range (`|w| > f32::MAX` after rounding) when `precision` is `F32`.
    ///
    /// ```
    /// use krpa_subdiv::{StencilPrecision, StencilTable, SubdivError};
    /// let st = StencilTable::from_parts(vec![0, 1, 3], vec![0, 1, 2], vec![1.0, 0.75, 0.25], 3)?;
    /// let c = st.to_compact(StencilPrecision::F64)?;
    /// assert_eq!((c.len(), c.num_base(), c.to_table()), (2, 3, st));
    /// let big = StencilTable::from_parts(vec![0, 1], vec![0], vec![1e300], 1)?;
    /// assert!(matches!(big.to_compact(StencilPrecision::F32), Err(SubdivError::InvalidStencilTable { stencil: 0, .. })));
    /// # Ok::<(), SubdivError>(())
    /// ```
    pub fn to_compact(
        &self,
        precision: StencilPrecision,
    ) -> Result<CompactStencilTable, SubdivError> {
        let weights = match precision {
            StencilPrecision::F64 => Weights::F64(self.weights.clone()),
            StencilPrecision::F32 => {
                let mut w = Vec::with_capacity(self.weights.len());
                for (i, se) in self.offsets.windows(2).enumerate() {
                    for &x in &self.weights[se[0] as usize..se[1] as usize] {
                        let f = x as f32;
                        if !f.is_finite() {
                            return Err(SubdivError::InvalidStencilTable {
                                stencil: i,
                                problem: "a weight is beyond the range of f32",
                            });
                        }
                        w.push(f);
                    }
                }
                Weights::F32(w)
            }
        };
        let exact = match &weights {
            Weights::F64(_) => true,
            Weights::F32(w) => w
                .iter()
                .zip(&self.weights)
                .all(|(&f, &x)| f64::from(f) == x),
        };
        let indices = if self.num_base <= U16_BASE {
            Indices::U16(
                self.indices
                    .iter()
                    .map(|&k| u16::try_from(k).unwrap_or(u16::MAX))
                    .collect(),
            )
        } else {
            Indices::U32(self.indices.clone())
        };
        let (runs, tasks) = layout(&self.offsets);
        Ok(CompactStencilTable {
            runs,
            tasks,
            indices,
            weights,
            num_base: self.num_base,
            len: self.len(),
            exact,
        })
    }

    /// Whether every weight is exactly an `f32`, so that
    /// [`to_compact(StencilPrecision::F32)`](Self::to_compact) loses nothing and its
    /// application equals this table's bit for bit.
    ///
    /// ```
    /// use krpa_subdiv::StencilTable;
    /// let dyadic = StencilTable::from_parts(vec![0, 2], vec![0, 1], vec![0.375, 0.625], 2).unwrap();
    /// let third = StencilTable::from_parts(vec![0, 1], vec![0], vec![1.0 / 3.0], 1).unwrap();
    /// assert!(dyadic.is_f32_exact() && !third.is_f32_exact());
    /// ```
    pub fn is_f32_exact(&self) -> bool {
        self.weights.iter().all(|&x| f64::from(x as f32) == x)
    }

    /// A bound on `|c_i - t_i|` for every value `x` with components of magnitude at most
    /// `max_abs`, where `t_i` is row `i` of [`apply`](Self::apply) and `c_i` that of this
    /// table's `F32` compact form, both in `f64` arithmetic: with `S = sum_k |w_k|` over the
    /// row's `n` weights, `u = 2^-24` (the weights' rounding), `e = 2^-53` (`f64`'s),
    ///
    /// `|c_i - t_i| <= (u S + n 2^-150 + 2 (n + 1) e (1 + u) S) max_abs`
    ///
    /// (the rounding of each weight, and the `f64` rounding of both sums,
    /// `gamma_(n+1) <= (n + 1) e` per sum to first order, taken with a factor `1 + 2^-20`
    /// of margin). Panics if `i >= len()`.
    ///
    /// ```
    /// use krpa_subdiv::{StencilPrecision, StencilTable};
    /// let st = StencilTable::from_parts(vec![0, 2], vec![0, 1], vec![0.1, 0.9], 2).unwrap();
    /// let c = st.to_compact(StencilPrecision::F32).unwrap();
    /// let x = [3.0f64, -2.0];
    /// let (a, b) = (st.apply_to_vec(&x).unwrap()[0], c.apply_to_vec(&x).unwrap()[0]);
    /// let bound = st.f32_error_bound(0, 3.0);
    /// assert!(a != b && (a - b).abs() <= bound && bound < 3.0 * f64::from(f32::EPSILON));
    /// ```
    pub fn f32_error_bound(&self, i: usize, max_abs: f64) -> f64 {
        let (_, w) = self.row(i);
        let n = w.len() as f64;
        let s: f64 = w.iter().map(|x| x.abs()).sum();
        let u = f64::from(f32::EPSILON) / 2.0;
        let e = f64::EPSILON / 2.0;
        let tiny = f64::from(f32::from_bits(1)) / 2.0;
        let sums = (n + 1.0) * e * (1.0 + u) * s;
        (u * s + n * tiny + sums + sums) * max_abs * (1.0 + f64::from(f32::EPSILON) * 8.0)
    }
}

/// The runs of equal-size rows (at most [`RUN_ROWS`] rows each) and the tasks of about
/// `RUN_ROWS` rows that apply them, of a table with CSR `offsets`.
fn layout(offsets: &[u32]) -> (Vec<Run>, Vec<Task>) {
    let mut runs: Vec<Run> = Vec::new();
    let mut tasks = Vec::new();
    let mut run_start = 0usize;
    let mut task_start = 0usize;
    for (i, se) in offsets.windows(2).enumerate() {
        let size = se[1] - se[0];
        let extend = runs
            .last()
            .is_some_and(|r| r.size == size && i - run_start < RUN_ROWS);
        if !extend {
            if tasks.is_empty() || i - task_start >= RUN_ROWS {
                tasks.push(Task {
                    run: runs.len() as u32,
                    row: i as u32,
                    entry: se[0],
                });
                task_start = i;
            }
            runs.push(Run {
                end: i as u32,
                size,
            });
            run_start = i;
        }
        if let Some(r) = runs.last_mut() {
            r.end = i as u32 + 1;
        }
    }
    tasks.push(Task {
        run: runs.len() as u32,
        row: offsets.len().saturating_sub(1) as u32,
        entry: offsets.last().copied().unwrap_or(0),
    });
    (runs, tasks)
}

impl CompactStencilTable {
    /// Number of stencils (rows).
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// let st = StencilTable::from_parts(vec![0, 1, 2], vec![0, 0], vec![1.0, 2.0], 1).unwrap();
    /// assert_eq!(st.to_compact(StencilPrecision::F32).unwrap().len(), 2);
    /// ```
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no stencils.
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// assert!(StencilTable::default().to_compact(StencilPrecision::F64).unwrap().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The number of base vertices the stencils read.
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// let st = StencilTable::from_parts(vec![0, 1], vec![4], vec![1.0], 5).unwrap();
    /// assert_eq!(st.to_compact(StencilPrecision::F64).unwrap().num_base(), 5);
    /// ```
    pub fn num_base(&self) -> usize {
        self.num_base
    }

    /// The precision of the stored weights.
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// let c = StencilTable::default().to_compact(StencilPrecision::F64).unwrap();
    /// assert_eq!(c.precision(), StencilPrecision::F64);
    /// ```
    pub fn precision(&self) -> StencilPrecision {
        match self.weights {
            Weights::F64(_) => StencilPrecision::F64,
            Weights::F32(_) => StencilPrecision::F32,
        }
    }

    /// Whether the stored weights are exactly those of the table it was made from (always
    /// for `F64`; for `F32` when [`StencilTable::is_f32_exact`] held), so that application
    /// equals [`StencilTable::apply`] bit for bit.
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// let st = StencilTable::from_parts(vec![0, 1], vec![0], vec![0.1], 1).unwrap();
    /// assert!(st.to_compact(StencilPrecision::F64).unwrap().is_exact());
    /// assert!(!st.to_compact(StencilPrecision::F32).unwrap().is_exact());
    /// ```
    pub fn is_exact(&self) -> bool {
        self.exact
    }

    /// The number of runs of consecutive rows of equal size (each at most 4096 rows).
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// // Sizes 1, 1, 2: two runs.
    /// let st = StencilTable::from_parts(vec![0, 1, 2, 4], vec![0, 1, 0, 1], vec![1.0; 4], 2).unwrap();
    /// assert_eq!(st.to_compact(StencilPrecision::F64).unwrap().num_runs(), 2);
    /// ```
    pub fn num_runs(&self) -> usize {
        self.runs.len()
    }

    /// The bytes the table's arrays hold (runs, task starts, indices, weights), the memory
    /// an application streams through.
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// let st = StencilTable::from_parts(vec![0, 2], vec![0, 1], vec![0.5; 2], 2).unwrap();
    /// // One run (8 bytes), two task starts (24), two u16 indices and two f32 weights.
    /// assert_eq!(st.to_compact(StencilPrecision::F32).unwrap().num_bytes(), 8 + 24 + 4 + 8);
    /// ```
    pub fn num_bytes(&self) -> usize {
        use core::mem::size_of;
        let idx = match &self.indices {
            Indices::U16(v) => v.len() * size_of::<u16>(),
            Indices::U32(v) => v.len() * size_of::<u32>(),
        };
        let w = match &self.weights {
            Weights::F64(v) => v.len() * size_of::<f64>(),
            Weights::F32(v) => v.len() * size_of::<f32>(),
        };
        self.runs.len() * size_of::<Run>() + self.tasks.len() * size_of::<Task>() + idx + w
    }

    /// The table in CSR form, its weights widened to `f64` (exactly).
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// let st = StencilTable::from_parts(vec![0, 2, 3], vec![0, 1, 1], vec![0.375, 0.625, 1.0], 2).unwrap();
    /// assert_eq!(st.to_compact(StencilPrecision::F32).unwrap().to_table(), st);
    /// ```
    pub fn to_table(&self) -> StencilTable {
        let mut offsets = Vec::with_capacity(self.len + 1);
        offsets.push(0);
        let mut row = 0;
        let mut entry = 0;
        for r in &self.runs {
            for _ in row..r.end {
                entry += r.size;
                offsets.push(entry);
            }
            row = r.end;
        }
        let indices = match &self.indices {
            Indices::U16(v) => v.iter().map(|&k| u32::from(k)).collect(),
            Indices::U32(v) => v.clone(),
        };
        let weights = match &self.weights {
            Weights::F64(v) => v.clone(),
            Weights::F32(v) => v.iter().map(|&x| f64::from(x)).collect(),
        };
        StencilTable::from_csr(offsets, indices, weights, self.num_base)
    }

    fn check<P: Primvar>(&self, base: &[P]) -> Result<(), SubdivError> {
        if base.len() != self.num_base {
            return Err(SubdivError::BufferLength {
                what: "stencil sources",
                expected: self.num_base,
                found: base.len(),
            });
        }
        crate::primvar::check_finite(0, base)
    }

    /// `out[i] = sum_k w_k base[index_k]` for every stencil, written once per row in row
    /// order, run by run (parallel over chunks of rows with the `rayon` feature).
    ///
    /// # Errors
    /// [`SubdivError::BufferLength`] when `base` does not hold one value per base vertex or
    /// `out` one per stencil, [`SubdivError::NonFinite`] naming the first base value that is
    /// NaN or infinite.
    ///
    /// ```
    /// # use krpa_subdiv::*;
    /// let st = StencilTable::from_parts(vec![0, 1, 3], vec![0, 1, 2], vec![1.0, 0.5, 0.5], 3).unwrap();
    /// let c = st.to_compact(StencilPrecision::F32).unwrap();
    /// let mut out = [0.0f64; 2];
    /// c.apply(&[2.0, 4.0, 8.0], &mut out).unwrap();
    /// assert_eq!(out, [2.0, 6.0]);
    /// assert!(c.apply(&[2.0, 4.0, f64::NAN], &mut out).is_err());
    /// ```
    pub fn apply<P: Primvar>(&self, base: &[P], out: &mut [P]) -> Result<(), SubdivError> {
        self.check(base)?;
        if out.len() != self.len {
            return Err(SubdivError::BufferLength {
                what: "stencil results",
                expected: self.len,
                found: out.len(),
            });
        }
        match (&self.indices, &self.weights) {
            (Indices::U16(i), Weights::F64(w)) => self.apply_runs(i, w, base, out),
            (Indices::U16(i), Weights::F32(w)) => self.apply_runs(i, w, base, out),
            (Indices::U32(i), Weights::F64(w)) => self.apply_runs(i, w, base, out),
            (Indices::U32(i), Weights::F32(w)) => self.apply_runs(i, w, base, out),
        }
        Ok(())
    }

    fn apply_runs<P: Primvar, I: Index, W: Weight>(
        &self,
        idx: &[I],
        w: &[W],
        base: &[P],
        out: &mut [P],
    ) {
        let mut parts = Vec::with_capacity(self.tasks.len());
        let mut rest = out;
        for t in self.tasks.windows(2) {
            let cur = core::mem::take(&mut rest);
            let (part, tail) = cur.split_at_mut((t[1].row - t[0].row) as usize);
            parts.push((t[0], t[1], part));
            rest = tail;
        }
        let runs = &self.runs[..];
        crate::par::for_each_part(parts, |(t, next, part)| {
            let Some(first) = part.first() else {
                return;
            };
            let mut zero = first.clone();
            zero.clear();
            let (mut row, mut entry) = (t.row as usize, t.entry as usize);
            for r in &runs[t.run as usize..next.run as usize] {
                let (end, size) = (r.end as usize, r.size as usize);
                let n = (end - row) * size;
                let o = &mut part[row - t.row as usize..end - t.row as usize];
                let (k, x) = (&idx[entry..entry + n], &w[entry..entry + n]);
                kernel::run_values(base, end - row, size, k, x, &zero, |j, v| o[j] = v);
                (row, entry) = (end, entry + n);
            }
        });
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
    /// # use krpa_subdiv::*;
    /// let st = StencilTable::from_parts(vec![0, 1, 3], vec![0, 1, 2], vec![1.0, 0.25, 0.75], 3).unwrap();
    /// let c = st.to_compact(StencilPrecision::F64).unwrap();
    /// assert_eq!(c.apply_to_vec(&[2.0f64, 4.0, 8.0]).unwrap(), vec![2.0, 7.0]);
    /// ```
    pub fn apply_to_vec<P: Primvar>(&self, base: &[P]) -> Result<Vec<P>, SubdivError> {
        self.check(base)?;
        let zero = zero_of(base, self.len)?;
        let Some(zero) = zero else {
            return Ok(Vec::new());
        };
        let mut out = Vec::with_capacity(self.len);
        match (&self.indices, &self.weights) {
            (Indices::U16(i), Weights::F64(w)) => self.extend(i, w, base, &zero, &mut out),
            (Indices::U16(i), Weights::F32(w)) => self.extend(i, w, base, &zero, &mut out),
            (Indices::U32(i), Weights::F64(w)) => self.extend(i, w, base, &zero, &mut out),
            (Indices::U32(i), Weights::F32(w)) => self.extend(i, w, base, &zero, &mut out),
        }
        Ok(out)
    }

    fn extend<P: Primvar, I: Index, W: Weight>(
        &self,
        idx: &[I],
        w: &[W],
        base: &[P],
        zero: &P,
        out: &mut Vec<P>,
    ) {
        let start = Cursor {
            run: 0,
            row: 0,
            entry: 0,
        };
        crate::par::extend_indexed(
            out,
            0..self.len,
            || start,
            |c, i| {
                c.seek(self, i);
                let size = self.runs[c.run].size as usize;
                let s = c.entry + (i - c.row) * size;
                kernel::row_value(base, &idx[s..s + size], &w[s..s + size], zero)
            },
        );
    }
}

/// A cleared value to start the sums from, taken from `base` (`None` for a table of no
/// rows).
pub(super) fn zero_of<P: Primvar>(base: &[P], rows: usize) -> Result<Option<P>, SubdivError> {
    if rows == 0 {
        return Ok(None);
    }
    let Some(first) = base.first() else {
        return Err(SubdivError::BufferLength {
            what: "stencil sources (a value to make the zeros of empty stencils from)",
            expected: 1,
            found: 0,
        });
    };
    let mut zero = first.clone();
    zero.clear();
    Ok(Some(zero))
}

/// The run holding a row: its index, first row and first entry.
#[derive(Clone, Copy)]
struct Cursor {
    run: usize,
    row: usize,
    entry: usize,
}

impl Cursor {
    /// Moves to the run of row `i` (`i < t.len()`): one step forward from the previous row's
    /// run, a search through the task starts otherwise.
    #[inline]
    fn seek(&mut self, t: &CompactStencilTable, i: usize) {
        let end = |c: &Cursor| t.runs.get(c.run).map_or(0, |r| r.end as usize);
        if i >= self.row && i < end(self) {
            return;
        }
        if i == end(self) && self.run + 1 < t.runs.len() {
            let r = t.runs[self.run];
            self.entry += (r.end as usize - self.row) * r.size as usize;
            self.row = r.end as usize;
            self.run += 1;
            return;
        }
        let k = t
            .tasks
            .partition_point(|s| s.row as usize <= i)
            .saturating_sub(1);
        let s = t.tasks[k];
        *self = Cursor {
            run: s.run as usize,
            row: s.row as usize,
            entry: s.entry as usize,
        };
        while i >= end(self) {
            let r = t.runs[self.run];
            self.entry += (r.end as usize - self.row) * r.size as usize;
            self.row = r.end as usize;
            self.run += 1;
        }
    }
}
