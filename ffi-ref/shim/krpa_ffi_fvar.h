// krpa ffi-ref: face-varying refinement and limits through OpenSubdiv Far (osd_fvar.cpp).
// Same conventions as krpa_ffi.h: a status per call, results in numbered slots.
#ifndef KRPA_FFI_FVAR_H
#define KRPA_FFI_FVAR_H

#include "krpa_ffi.h"

#ifdef __cplusplus
extern "C" {
#endif

// One face-varying channel: values of three doubles each (pad UVs with a zero) and one value
// index per face-vertex, in the order of the topology's face_indices.
typedef struct krpa_fvar_channel {
    int32_t mode;                 // Sdc FVarLinearInterpolation: 0 none, 1 corners only,
                                  // 2 corners plus one, 3 corners plus two, 4 boundaries, 5 all
    int32_t num_values;
    const double* values;         // 3 * num_values
    const int32_t* value_indices; // one per face-vertex
} krpa_fvar_channel;

// Uniform refinement to `level` with one face-varying channel, interpolated by
// PrimvarRefiner::InterpolateFaceVarying. For each level l in 0..=level: f[l] the channel's
// values (3 per value), i[l] value indices per face-vertex (faces in level order). When
// `limit` is non-zero, f[level + 1] holds PrimvarRefiner::LimitFaceVarying of the last
// level's values. i[level + 1] holds, per vertex of the last level, 1 where
// DoesVertexFVarTopologyMatch is false (a seam or fvar-boundary vertex).
int krpa_osd_fvar_refine(const krpa_topology* t, const krpa_osd_options* o,
                         const krpa_fvar_channel* c, int32_t level, int32_t limit,
                         krpa_result** out);

// Bfr face-varying evaluation of the channel (Bfr::RefinerSurfaceFactory::
// InitFaceVaryingSurface + Surface::Evaluate, double precision) at n locations (face[k],
// u[k], v[k]) in Bfr's own face parameterisation. f[0] values, f[1] d/du, f[2] d/dv (three
// doubles per location); i[0] 1 where the face has a face-varying surface, else 0 (holes,
// faces without a limit: their f entries are zero).
int krpa_osd_bfr_fvar_eval(const krpa_topology* t, const krpa_osd_options* o,
                           const krpa_fvar_channel* c, int32_t n, const int32_t* face,
                           const double* u, const double* v, krpa_result** out);

#ifdef __cplusplus
}
#endif

#endif
