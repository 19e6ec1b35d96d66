//! The one place that calls the shim: marshalling a [`MeshSoup`] into the C descriptor,
//! running a call, turning its status into [`FfiError`], and copying results out of the
//! shim-owned result object (freed on drop).
#![allow(unsafe_code)]

use crate::sys;
use crate::{FfiError, Library};
use krpa_testkit::MeshSoup;

/// The soup as the 32-bit arrays the C++ libraries take; borrowed by [`Marshalled::topology`].
pub(crate) struct Marshalled {
    positions: Vec<f64>,
    face_sizes: Vec<i32>,
    face_indices: Vec<i32>,
    crease_pairs: Vec<i32>,
    crease_weights: Vec<f32>,
    corner_vertices: Vec<i32>,
    corner_weights: Vec<f32>,
    holes: Vec<i32>,
}

impl Marshalled {
    /// Validates the soup and converts it (`validate` guarantees every count and index fits
    /// in an `i32`).
    pub(crate) fn new(soup: &MeshSoup) -> Result<Self, FfiError> {
        soup.validate()?;
        let i = |v: u32| v as i32;
        Ok(Marshalled {
            positions: soup.positions.iter().flatten().copied().collect(),
            face_sizes: soup.face_sizes.iter().map(|&v| i(v)).collect(),
            face_indices: soup.face_indices.iter().map(|&v| i(v)).collect(),
            crease_pairs: soup
                .creases
                .iter()
                .flat_map(|&(a, b, _)| [i(a), i(b)])
                .collect(),
            crease_weights: soup.creases.iter().map(|c| c.2).collect(),
            corner_vertices: soup.corners.iter().map(|c| i(c.0)).collect(),
            corner_weights: soup.corners.iter().map(|c| c.1).collect(),
            holes: soup.holes.iter().map(|&h| i(h)).collect(),
        })
    }

    /// A descriptor pointing into `self`; valid while `self` lives and is not mutated.
    pub(crate) fn topology(&self) -> sys::Topology {
        sys::Topology {
            num_vertices: (self.positions.len() / 3) as i32,
            positions: self.positions.as_ptr(),
            num_faces: self.face_sizes.len() as i32,
            face_sizes: self.face_sizes.as_ptr(),
            face_indices: self.face_indices.as_ptr(),
            num_creases: self.crease_weights.len() as i32,
            crease_pairs: self.crease_pairs.as_ptr(),
            crease_weights: self.crease_weights.as_ptr(),
            num_corners: self.corner_weights.len() as i32,
            corner_vertices: self.corner_vertices.as_ptr(),
            corner_weights: self.corner_weights.as_ptr(),
            num_holes: self.holes.len() as i32,
            holes: self.holes.as_ptr(),
        }
    }
}

/// A result object returned by the shim; freed on drop.
pub(crate) struct RawResult(*mut sys::KrpaResult);

impl Drop for RawResult {
    fn drop(&mut self) {
        // SAFETY: the pointer came from a successful shim call and is freed exactly once.
        unsafe { sys::krpa_result_free(self.0) }
    }
}

fn last_error() -> String {
    // SAFETY: a null buffer with capacity 0 only asks for the length; the second call writes
    // at most `len` bytes into a buffer of that size. The message is thread-local in the shim,
    // so it belongs to the call just made on this thread.
    unsafe {
        let len = sys::krpa_last_error(std::ptr::null_mut(), 0);
        let mut buf = vec![0u8; len];
        let n = sys::krpa_last_error(buf.as_mut_ptr(), len);
        buf.truncate(n.min(len));
        String::from_utf8_lossy(&buf).into_owned()
    }
}

/// Runs a shim call that fills `*out`, mapping its status to an error.
///
/// `call` must be a function of the shim that either returns `KRPA_OK` and stores a fresh
/// result in `out`, or returns another status and leaves `out` null (as every function in
/// `krpa_ffi.h` does, through `krpa::guarded`).
pub(crate) fn call(
    library: Library,
    call: impl FnOnce(*mut *mut sys::KrpaResult) -> std::ffi::c_int,
) -> Result<RawResult, FfiError> {
    let mut out: *mut sys::KrpaResult = std::ptr::null_mut();
    let status = call(&mut out);
    if status == sys::KRPA_OK && !out.is_null() {
        return Ok(RawResult(out));
    }
    if !out.is_null() {
        // Never happens with the guarded shim; free rather than leak if it does.
        drop(RawResult(out));
    }
    let message = last_error();
    Err(match status {
        sys::KRPA_REJECTED => FfiError::Rejected { library, message },
        sys::KRPA_EXCEPTION => FfiError::Exception { library, message },
        sys::KRPA_UNKNOWN_EXCEPTION => FfiError::UnknownException { library },
        sys::KRPA_BAD_ALLOC => FfiError::OutOfMemory { library },
        sys::KRPA_BAD_ARGUMENT => FfiError::BadArgument { library, message },
        other => FfiError::Exception {
            library,
            message: format!("unexpected status {other}: {message}"),
        },
    })
}

impl RawResult {
    /// Copy of double slot `k` (empty if the slot does not exist).
    pub(crate) fn f(&self, k: usize) -> Vec<f64> {
        let mut len = 0usize;
        // SAFETY: the shim returns a pointer to `len` doubles owned by the live result, or
        // null with len 0; we copy before the result can be freed.
        unsafe {
            let p = sys::krpa_result_f(self.0, k, &mut len);
            if p.is_null() || len == 0 {
                Vec::new()
            } else {
                std::slice::from_raw_parts(p, len).to_vec()
            }
        }
    }

    /// Copy of integer slot `k` (empty if the slot does not exist).
    pub(crate) fn i(&self, k: usize) -> Vec<i32> {
        let mut len = 0usize;
        // SAFETY: as for `f`.
        unsafe {
            let p = sys::krpa_result_i(self.0, k, &mut len);
            if p.is_null() || len == 0 {
                Vec::new()
            } else {
                std::slice::from_raw_parts(p, len).to_vec()
            }
        }
    }

    /// Double slot `k` as points (3 doubles each).
    pub(crate) fn points(&self, k: usize) -> Vec<[f64; 3]> {
        self.f(k)
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect()
    }

    /// Integer slot `k` as unsigned values (the shim only stores non-negative ones there).
    pub(crate) fn u(&self, k: usize) -> Vec<u32> {
        self.i(k).into_iter().map(|v| v.max(0) as u32).collect()
    }
}

// The safe wrappers below keep each `unsafe` block next to its justification.

/// Calls `f(topology, out)` with the marshalled soup.
pub(crate) fn with_topology(
    library: Library,
    soup: &MeshSoup,
    f: impl FnOnce(&sys::Topology, *mut *mut sys::KrpaResult) -> std::ffi::c_int,
) -> Result<RawResult, FfiError> {
    let m = Marshalled::new(soup)?;
    let t = m.topology();
    call(library, |out| f(&t, out))
}

pub(crate) mod calls {
    //! Safe one-line wrappers of each shim function: every pointer argument points into a
    //! live Rust value for the duration of the call, array lengths are passed alongside, and
    //! the shim does not keep any pointer after returning.
    use super::*;

    pub(crate) fn osd_refine(
        t: &sys::Topology,
        o: &sys::OsdOptions,
        level: i32,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note.
        unsafe { sys::krpa_osd_refine_uniform(t, o, level, out) }
    }
    pub(crate) fn osd_limit(
        t: &sys::Topology,
        o: &sys::OsdOptions,
        level: i32,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note.
        unsafe { sys::krpa_osd_limit(t, o, level, out) }
    }
    pub(crate) fn osd_stencils(
        t: &sys::Topology,
        o: &sys::OsdOptions,
        level: i32,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note.
        unsafe { sys::krpa_osd_stencils(t, o, level, out) }
    }
    pub(crate) type Locs<'a> = (&'a [i32], &'a [f64], &'a [f64]);
    pub(crate) fn osd_limit_stencils(
        t: &sys::Topology,
        o: &sys::OsdOptions,
        iso: i32,
        l: Locs<'_>,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note; the three location slices have equal lengths.
        unsafe {
            sys::krpa_osd_limit_stencils(
                t,
                o,
                iso,
                l.0.len() as i32,
                l.0.as_ptr(),
                l.1.as_ptr(),
                l.2.as_ptr(),
                out,
            )
        }
    }
    pub(crate) fn osd_patch_eval(
        t: &sys::Topology,
        o: &sys::OsdOptions,
        iso: i32,
        l: Locs<'_>,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note; the three location slices have equal lengths.
        unsafe {
            sys::krpa_osd_patch_eval(
                t,
                o,
                iso,
                l.0.len() as i32,
                l.0.as_ptr(),
                l.1.as_ptr(),
                l.2.as_ptr(),
                out,
            )
        }
    }
    pub(crate) fn osd_bfr_eval(
        t: &sys::Topology,
        o: &sys::OsdOptions,
        l: Locs<'_>,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note; the three location slices have equal lengths.
        unsafe {
            sys::krpa_osd_bfr_eval(
                t,
                o,
                l.0.len() as i32,
                l.0.as_ptr(),
                l.1.as_ptr(),
                l.2.as_ptr(),
                out,
            )
        }
    }
    pub(crate) fn om_subdivide(
        t: &sys::Topology,
        scheme: i32,
        it: i32,
        param: f64,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note.
        unsafe { sys::krpa_om_subdivide(t, scheme, it, param, out) }
    }
    pub(crate) fn om_queries(t: &sys::Topology, out: *mut *mut sys::KrpaResult) -> i32 {
        // SAFETY: see the module note.
        unsafe { sys::krpa_om_queries(t, out) }
    }
    pub(crate) fn cgal_subdivide(
        t: &sys::Topology,
        scheme: i32,
        it: i32,
        out: *mut *mut sys::KrpaResult,
    ) -> i32 {
        // SAFETY: see the module note.
        unsafe { sys::krpa_cgal_subdivide(t, scheme, it, out) }
    }
}

/// `krpa_osd_fvar_refine` over the marshalled soup and a channel of `values` (three doubles
/// each) and `indices` (one per face-vertex).
pub(crate) fn fvar_refine(
    soup: &MeshSoup,
    o: &sys::OsdOptions,
    mode: i32,
    values: &[f64],
    indices: &[i32],
    level: i32,
    limit: bool,
) -> Result<RawResult, FfiError> {
    let library = Library::OpenSubdiv;
    if !values.len().is_multiple_of(3) || values.len() / 3 > i32::MAX as usize {
        return Err(FfiError::BadArgument {
            library,
            message: "fvar values must be three doubles each, at most i32::MAX of them".into(),
        });
    }
    let c = sys::FVarChannel {
        mode,
        num_values: (values.len() / 3) as i32,
        values: values.as_ptr(),
        value_indices: indices.as_ptr(),
    };
    with_topology(library, soup, |t, out| {
        // SAFETY: `t`, `o` and `c` point into values that live through the call; `c`'s
        // arrays hold `num_values` values of three doubles and, as the caller checked, one
        // index per face-vertex of the soup; the shim keeps no pointer after returning.
        unsafe { sys::krpa_osd_fvar_refine(t, o, &c, level, i32::from(limit), out) }
    })
}

/// `krpa_osd_bfr_fvar_eval` over the marshalled soup, a channel as in [`fvar_refine`] and
/// `n` locations given as three equal-length slices.
#[allow(clippy::too_many_arguments)]
pub(crate) fn fvar_bfr_eval(
    soup: &MeshSoup,
    o: &sys::OsdOptions,
    mode: i32,
    values: &[f64],
    indices: &[i32],
    face: &[i32],
    u: &[f64],
    v: &[f64],
) -> Result<RawResult, FfiError> {
    let library = Library::OpenSubdiv;
    let n = face.len();
    if !values.len().is_multiple_of(3)
        || values.len() / 3 > i32::MAX as usize
        || u.len() != n
        || v.len() != n
        || n > i32::MAX as usize
    {
        return Err(FfiError::BadArgument {
            library,
            message: "fvar values must be three doubles each; one u and v per face".into(),
        });
    }
    let c = sys::FVarChannel {
        mode,
        num_values: (values.len() / 3) as i32,
        values: values.as_ptr(),
        value_indices: indices.as_ptr(),
    };
    with_topology(library, soup, |t, out| {
        // SAFETY: `t`, `o` and `c` point into values that live through the call; `c`'s
        // arrays hold `num_values` values of three doubles and, as the caller checked, one
        // index per face-vertex; `face`, `u` and `v` hold `n` entries each; the shim keeps
        // no pointer after returning.
        unsafe {
            sys::krpa_osd_bfr_fvar_eval(
                t,
                o,
                &c,
                n as i32,
                face.as_ptr(),
                u.as_ptr(),
                v.as_ptr(),
                out,
            )
        }
    })
}

pub(crate) mod bench {
    //! Safe wrappers of the benchmark entry points (`shim/bench.cpp`), kept apart from the
    //! oracle calls above. Every pointer points into a live Rust value for the duration of
    //! the call; the shim keeps none of them.
    use super::*;

    /// Maps a status of a bench call (no result object) to an error.
    fn status(library: Library, s: std::ffi::c_int) -> Result<(), FfiError> {
        if s == sys::KRPA_OK {
            return Ok(());
        }
        let message = last_error();
        Err(match s {
            sys::KRPA_REJECTED => FfiError::Rejected { library, message },
            sys::KRPA_BAD_ALLOC => FfiError::OutOfMemory { library },
            sys::KRPA_BAD_ARGUMENT => FfiError::BadArgument { library, message },
            sys::KRPA_UNKNOWN_EXCEPTION => FfiError::UnknownException { library },
            _ => FfiError::Exception { library, message },
        })
    }

    pub(crate) fn refine(
        library: Library,
        t: &sys::Topology,
        o: &sys::OsdOptions,
        level: i32,
        full_last: bool,
    ) -> Result<(usize, f64), FfiError> {
        let (mut n, mut sum) = (0i32, 0.0f64);
        // SAFETY: see the module note; `n` and `sum` are live locals.
        let s = unsafe {
            sys::krpa_osd_bench_refine(t, o, level, i32::from(full_last), &mut n, &mut sum)
        };
        status(library, s)?;
        Ok((n.max(0) as usize, sum))
    }

    pub(crate) fn subdivide_obj(
        library: Library,
        t: &sys::Topology,
        o: &sys::OsdOptions,
        level: i32,
        path: &std::ffi::CStr,
    ) -> Result<u64, FfiError> {
        let mut bytes = 0i64;
        // SAFETY: see the module note; `path` is a NUL-terminated string that outlives the
        // call and `bytes` a live local.
        let s =
            unsafe { sys::krpa_osd_bench_subdivide_obj(t, o, level, path.as_ptr(), &mut bytes) };
        status(library, s)?;
        Ok(bytes.max(0) as u64)
    }

    /// `krpa_cgal_bench_subdivide` (`om`: false) or `krpa_om_bench_subdivide` (true):
    /// (vertices, faces, coordinate sum) after `iterations` steps of `scheme`.
    pub(crate) fn peer_subdivide(
        library: Library,
        t: &sys::Topology,
        om: bool,
        scheme: i32,
        iterations: i32,
    ) -> Result<(usize, usize, f64), FfiError> {
        let (mut nv, mut nf, mut sum) = (0i32, 0i32, 0.0f64);
        // SAFETY: see the module note; the three outputs are live locals.
        let s = unsafe {
            if om {
                sys::krpa_om_bench_subdivide(t, scheme, iterations, &mut nv, &mut nf, &mut sum)
            } else {
                sys::krpa_cgal_bench_subdivide(t, scheme, iterations, &mut nv, &mut nf, &mut sum)
            }
        };
        status(library, s)?;
        Ok((nv.max(0) as usize, nf.max(0) as usize, sum))
    }

    /// A shim-owned stencil table, freed on drop.
    pub(crate) struct Stencils(*mut sys::BenchStencils);

    // SAFETY: the table is immutable after creation and the shim's apply only reads it.
    unsafe impl Send for Stencils {}
    // SAFETY: as above; concurrent applies only read the table.
    unsafe impl Sync for Stencils {}

    impl Drop for Stencils {
        fn drop(&mut self) {
            // SAFETY: the pointer came from a successful `stencils_new` and is freed once.
            unsafe { sys::krpa_osd_bench_stencils_free(self.0) }
        }
    }

    pub(crate) fn stencils_new(
        library: Library,
        t: &sys::Topology,
        o: &sys::OsdOptions,
        level: i32,
    ) -> Result<Stencils, FfiError> {
        let mut h: *mut sys::BenchStencils = std::ptr::null_mut();
        // SAFETY: see the module note; `h` is a live local the shim fills on success.
        let s = unsafe { sys::krpa_osd_bench_stencils_new(t, o, level, &mut h) };
        status(library, s)?;
        if h.is_null() {
            return Err(FfiError::Exception {
                library,
                message: "no stencil table".into(),
            });
        }
        Ok(Stencils(h))
    }

    impl Stencils {
        pub(crate) fn count(&self) -> usize {
            // SAFETY: `self.0` is a live table.
            unsafe { sys::krpa_osd_bench_stencils_count(self.0) }.max(0) as usize
        }

        pub(crate) fn apply(
            &self,
            library: Library,
            src: &[[f64; 3]],
            dst: &mut [[f64; 3]],
        ) -> Result<(), FfiError> {
            if src.len() > i32::MAX as usize || dst.len() > i32::MAX as usize {
                return Err(FfiError::BadArgument {
                    library,
                    message: "buffer too long".into(),
                });
            }
            // SAFETY: `[f64; 3]` slices are contiguous doubles; the shim checks both counts
            // against the table before reading `src` or writing `dst`.
            let s = unsafe {
                sys::krpa_osd_bench_stencils_apply(
                    self.0,
                    src.as_ptr().cast(),
                    src.len() as i32,
                    dst.as_mut_ptr().cast(),
                    dst.len() as i32,
                )
            };
            status(library, s)
        }
    }
}
