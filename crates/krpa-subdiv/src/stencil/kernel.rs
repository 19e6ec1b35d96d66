//! The inner loops of stencil application, shared by [`StencilTable`](super::StencilTable)
//! and [`CompactStencilTable`](super::CompactStencilTable): one sum per row, written once.
//!
//! Every row is summed in the same order whatever the storage (index width, weight
//! precision, fixed or variable length): two partial sums taking alternate terms (so that
//! consecutive additions need not wait for each other), the odd one added to the even one
//! at the end. With weights that are exactly representable the results therefore agree bit
//! for bit between the layouts.

use crate::Primvar;

/// A stored base-vertex index.
pub(crate) trait Index: Copy + Send + Sync {
    fn at(self) -> usize;
}
impl Index for u16 {
    #[inline(always)]
    fn at(self) -> usize {
        usize::from(self)
    }
}
impl Index for u32 {
    #[inline(always)]
    fn at(self) -> usize {
        self as usize
    }
}

/// A stored weight, widened to `f64` (exactly) for the arithmetic.
pub(crate) trait Weight: Copy + Send + Sync {
    fn get(self) -> f64;
}
impl Weight for f64 {
    #[inline(always)]
    fn get(self) -> f64 {
        self
    }
}
impl Weight for f32 {
    #[inline(always)]
    fn get(self) -> f64 {
        f64::from(self)
    }
}

/// `sum_k w[k] base[idx[k]]`, starting from `zero` (a cleared value).
#[inline(always)]
pub(crate) fn row_sum<P: Primvar, I: Index, W: Weight>(
    base: &[P],
    idx: &[I],
    w: &[W],
    zero: &P,
) -> P {
    let mut even = zero.clone();
    let mut odd = zero.clone();
    let (ki, kr) = idx.as_chunks::<2>();
    let (wi, wr) = w.as_chunks::<2>();
    for (k, x) in ki.iter().zip(wi) {
        even.add_weighted(&base[k[0].at()], x[0].get());
        odd.add_weighted(&base[k[1].at()], x[1].get());
    }
    if let (Some(&k), Some(&x)) = (kr.first(), wr.first()) {
        even.add_weighted(&base[k.at()], x.get());
    }
    // not a weight: the two partial sums are added with unit factor
    even.add_weighted(&odd, 1.0);
    even
}

/// [`row_sum`] of a row of `N` entries: the loop has a fixed trip count.
#[inline(always)]
fn row_fixed<P: Primvar, I: Index, W: Weight, const N: usize>(
    base: &[P],
    idx: &[I; N],
    w: &[W; N],
    zero: &P,
) -> P {
    row_sum(base, idx, w, zero)
}

/// Dispatches `$body` with the const `$n` bound to the row size for the sizes that have a
/// fixed-length loop, `$other` for the rest.
macro_rules! by_size {
    ($size:expr, $n:ident => $body:expr, _ => $other:expr) => {
        by_size!(@ $size, $n => $body, $other,
            [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23,
             24, 25, 26, 27, 28, 29, 30, 31, 32])
    };
    (@ $size:expr, $n:ident => $body:expr, $other:expr, [$($k:literal),*]) => {
        match $size {
            $($k => {
                const $n: usize = $k;
                $body
            })*
            _ => $other,
        }
    };
}

/// The value of one row (any length), through the fixed-length loop where there is one.
#[inline]
pub(crate) fn row_value<P: Primvar, I: Index, W: Weight>(
    base: &[P],
    idx: &[I],
    w: &[W],
    zero: &P,
) -> P {
    by_size!(idx.len(), N => match (idx.as_chunks::<N>().0.first(), w.as_chunks::<N>().0.first()) {
        (Some(k), Some(x)) => row_fixed(base, k, x, zero),
        _ => row_sum(base, idx, w, zero),
    }, _ => row_sum(base, idx, w, zero))
}

/// Calls `emit(j, value)` for the rows `j = 0..rows` of a run of rows of `size` entries
/// each (`idx` and `w` hold the run's `rows * size` entries, row after row), with a
/// fixed-length inner loop for the common sizes.
#[inline]
pub(crate) fn run_values<P: Primvar, I: Index, W: Weight>(
    base: &[P],
    rows: usize,
    size: usize,
    idx: &[I],
    w: &[W],
    zero: &P,
    mut emit: impl FnMut(usize, P),
) {
    by_size!(size, N => {
        let (ki, wi) = (idx.as_chunks::<N>().0, w.as_chunks::<N>().0);
        for (j, (k, x)) in ki.iter().zip(wi).enumerate() {
            emit(j, row_fixed(base, k, x, zero));
        }
    }, _ => {
        if size == 0 {
            (0..rows).for_each(|j| emit(j, zero.clone()));
            return;
        }
        for (j, (k, x)) in idx.chunks_exact(size).zip(w.chunks_exact(size)).enumerate() {
            emit(j, row_sum(base, k, x, zero));
        }
    })
}
