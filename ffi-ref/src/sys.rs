//! Raw declarations of the shim's C interface (`shim/krpa_ffi.h`). Keep in sync with it.
#![allow(unsafe_code)]

use std::ffi::c_int;

pub(crate) const KRPA_OK: c_int = 0;
pub(crate) const KRPA_REJECTED: c_int = 1;
pub(crate) const KRPA_EXCEPTION: c_int = 2;
pub(crate) const KRPA_UNKNOWN_EXCEPTION: c_int = 3;
pub(crate) const KRPA_BAD_ALLOC: c_int = 4;
pub(crate) const KRPA_BAD_ARGUMENT: c_int = 5;

#[repr(C)]
pub(crate) struct Topology {
    pub num_vertices: i32,
    pub positions: *const f64,
    pub num_faces: i32,
    pub face_sizes: *const i32,
    pub face_indices: *const i32,
    pub num_creases: i32,
    pub crease_pairs: *const i32,
    pub crease_weights: *const f32,
    pub num_corners: i32,
    pub corner_vertices: *const i32,
    pub corner_weights: *const f32,
    pub num_holes: i32,
    pub holes: *const i32,
}

#[repr(C)]
pub(crate) struct OsdOptions {
    pub scheme: i32,
    pub boundary: i32,
    pub creasing: i32,
    pub triangles: i32,
}

/// Opaque result object owned by the shim.
#[repr(C)]
pub(crate) struct KrpaResult {
    _private: [u8; 0],
}

unsafe extern "C" {
    pub(crate) fn krpa_result_f(r: *const KrpaResult, slot: usize, len: *mut usize) -> *const f64;
    pub(crate) fn krpa_result_i(r: *const KrpaResult, slot: usize, len: *mut usize) -> *const i32;
    pub(crate) fn krpa_result_free(r: *mut KrpaResult);
    pub(crate) fn krpa_last_error(buf: *mut u8, cap: usize) -> usize;

    pub(crate) fn krpa_osd_refine_uniform(
        t: *const Topology,
        o: *const OsdOptions,
        level: i32,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_osd_limit(
        t: *const Topology,
        o: *const OsdOptions,
        level: i32,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_osd_stencils(
        t: *const Topology,
        o: *const OsdOptions,
        level: i32,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_osd_limit_stencils(
        t: *const Topology,
        o: *const OsdOptions,
        isolation: i32,
        n: i32,
        ptex: *const i32,
        u: *const f64,
        v: *const f64,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_osd_patch_eval(
        t: *const Topology,
        o: *const OsdOptions,
        isolation: i32,
        n: i32,
        ptex: *const i32,
        u: *const f64,
        v: *const f64,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_osd_bfr_eval(
        t: *const Topology,
        o: *const OsdOptions,
        n: i32,
        face: *const i32,
        u: *const f64,
        v: *const f64,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_om_subdivide(
        t: *const Topology,
        scheme: i32,
        iterations: i32,
        param: f64,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_om_queries(t: *const Topology, out: *mut *mut KrpaResult) -> c_int;
    pub(crate) fn krpa_cgal_subdivide(
        t: *const Topology,
        scheme: i32,
        iterations: i32,
        out: *mut *mut KrpaResult,
    ) -> c_int;
}

// ---- Face-varying refinement (shim/osd_fvar.cpp, krpa_ffi_fvar.h); used by `fvar`. ----

/// One face-varying channel (`krpa_fvar_channel`).
#[repr(C)]
pub(crate) struct FVarChannel {
    pub mode: i32,
    pub num_values: i32,
    pub values: *const f64,
    pub value_indices: *const i32,
}

unsafe extern "C" {
    pub(crate) fn krpa_osd_fvar_refine(
        t: *const Topology,
        o: *const OsdOptions,
        c: *const FVarChannel,
        level: i32,
        limit: i32,
        out: *mut *mut KrpaResult,
    ) -> c_int;
    pub(crate) fn krpa_osd_bfr_fvar_eval(
        t: *const Topology,
        o: *const OsdOptions,
        c: *const FVarChannel,
        n: i32,
        face: *const i32,
        u: *const f64,
        v: *const f64,
        out: *mut *mut KrpaResult,
    ) -> c_int;
}

// ---- Benchmark entry points (shim/bench.cpp); used by `osd_bench` only. ----

/// Opaque stencil table kept by the shim for repeated application.
#[repr(C)]
pub(crate) struct BenchStencils {
    _private: [u8; 0],
}

unsafe extern "C" {
    pub(crate) fn krpa_osd_bench_refine(
        t: *const Topology,
        o: *const OsdOptions,
        level: i32,
        full_topology_in_last_level: i32,
        num_vertices: *mut i32,
        checksum: *mut f64,
    ) -> c_int;
    pub(crate) fn krpa_osd_bench_stencils_new(
        t: *const Topology,
        o: *const OsdOptions,
        level: i32,
        out: *mut *mut BenchStencils,
    ) -> c_int;
    pub(crate) fn krpa_osd_bench_stencils_count(h: *const BenchStencils) -> i32;
    pub(crate) fn krpa_osd_bench_stencils_apply(
        h: *const BenchStencils,
        src: *const f64,
        num_src: i32,
        dst: *mut f64,
        num_dst: i32,
    ) -> c_int;
    pub(crate) fn krpa_osd_bench_stencils_free(h: *mut BenchStencils);
    pub(crate) fn krpa_osd_bench_subdivide_obj(
        t: *const Topology,
        o: *const OsdOptions,
        level: i32,
        path: *const std::ffi::c_char,
        bytes: *mut i64,
    ) -> c_int;
    pub(crate) fn krpa_cgal_bench_subdivide(
        t: *const Topology,
        scheme: i32,
        iterations: i32,
        num_vertices: *mut i32,
        num_faces: *mut i32,
        checksum: *mut f64,
    ) -> c_int;
    pub(crate) fn krpa_om_bench_subdivide(
        t: *const Topology,
        scheme: i32,
        iterations: i32,
        num_vertices: *mut i32,
        num_faces: *mut i32,
        checksum: *mut f64,
    ) -> c_int;
}
