//! Optional parallelism: with the `rayon` feature these run on rayon's current pool,
//! without it they run sequentially with the same results (every parallel loop writes
//! disjoint outputs, so the results never depend on the number of threads).

/// Elements per parallel task: large enough to amortise scheduling.
pub(crate) const CHUNK: usize = 4096;

/// Runs `a` and `b`, potentially in parallel.
#[inline]
pub(crate) fn join<A, B, RA, RB>(a: A, b: B) -> (RA, RB)
where
    A: FnOnce() -> RA + Send,
    B: FnOnce() -> RB + Send,
    RA: Send,
    RB: Send,
{
    #[cfg(feature = "rayon")]
    {
        rayon::join(a, b)
    }
    #[cfg(not(feature = "rayon"))]
    {
        (a(), b())
    }
}

/// Calls `f(start, chunk)` for consecutive chunks of `CHUNK` elements of `data`
/// (`start` is the index of the chunk's first element), potentially in parallel.
#[inline]
pub(crate) fn for_chunks<T: Send>(data: &mut [T], f: impl Fn(usize, &mut [T]) + Sync + Send) {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        data.par_chunks_mut(CHUNK)
            .enumerate()
            .for_each(|(i, c)| f(i * CHUNK, c));
    }
    #[cfg(not(feature = "rayon"))]
    {
        for (i, c) in data.chunks_mut(CHUNK).enumerate() {
            f(i * CHUNK, c);
        }
    }
}

/// Calls `f(items, part)` for consecutive ranges of about `CHUNK` of `n` items, where `part`
/// is `data[bound(items.start)..bound(items.end)]` (`bound` is non-decreasing, `bound(0) = 0`
/// and `bound(n) = data.len()`), potentially in parallel: for outputs whose items take a
/// varying number of slots, such as the children of faces of different sizes.
pub(crate) fn for_ranges<T: Send>(
    data: &mut [T],
    n: usize,
    bound: impl Fn(usize) -> usize,
    f: impl Fn(core::ops::Range<usize>, &mut [T]) + Sync + Send,
) {
    let mut parts = Vec::with_capacity(n / CHUNK + 1);
    let mut rest = data;
    let mut start = 0;
    while start < n {
        let end = (start + CHUNK).min(n);
        let len = bound(end) - bound(start);
        let cur = core::mem::take(&mut rest);
        let (part, tail) = cur.split_at_mut(len.min(cur.len()));
        parts.push((start..end, part));
        rest = tail;
        start = end;
    }
    for_each_part(parts, |(r, part)| f(r, part));
}

/// Calls `f` on every part (disjoint pieces of work prepared by the caller), potentially in
/// parallel.
pub(crate) fn for_each_part<T: Send>(parts: Vec<T>, f: impl Fn(T) + Sync + Send) {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        parts.into_par_iter().for_each(f);
    }
    #[cfg(not(feature = "rayon"))]
    {
        for p in parts {
            f(p);
        }
    }
}

/// Appends `f(state, i)` for every `i` of `items`, in order, to `out`: each value is written
/// once, straight into `out`'s spare capacity, so no buffer is pre-filled. With the `rayon`
/// feature this is rayon's indexed `par_extend` (it writes each task's values in place) over
/// tasks of at least [`CHUNK`] items, each with its own `init()` state; without it,
/// `Vec::extend`. Every value depends on `i` alone (the state is scratch space), so the
/// result does not depend on the number of threads.
pub(crate) fn extend_indexed<T: Send, S>(
    out: &mut Vec<T>,
    items: core::ops::Range<usize>,
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(&mut S, usize) -> T + Sync + Send,
) {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        out.par_extend(items.into_par_iter().with_min_len(CHUNK).map_init(init, f));
    }
    #[cfg(not(feature = "rayon"))]
    {
        let mut state = init();
        out.extend(items.map(|i| f(&mut state, i)));
    }
}

/// `f(state, i)` for every `i < n`, in order, potentially in parallel (each task with its
/// own `init()` state, scratch space only): for a few coarse tasks whose results the caller
/// joins, such as the chunks of rows of a stencil step.
pub(crate) fn map_tasks<T: Send, S>(
    n: usize,
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(&mut S, usize) -> T + Sync + Send,
) -> Vec<T> {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map_init(init, f).collect()
    }
    #[cfg(not(feature = "rayon"))]
    {
        let mut state = init();
        (0..n).map(|i| f(&mut state, i)).collect()
    }
}
