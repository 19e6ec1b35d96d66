// OpenSubdiv pieces shared by osd.cpp (the oracle entry points) and bench.cpp (the lean
// benchmark entry points): the point type of primvar interpolation, the scheme and options
// of a krpa_osd_options, and the Far descriptor of a topology.
#ifndef KRPA_FFI_OSD_COMMON_HPP
#define KRPA_FFI_OSD_COMMON_HPP

#include "common.hpp"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/sdc/options.h>
#include <opensubdiv/sdc/types.h>

#include <mutex>
#include <string>

namespace krpa {

using namespace OpenSubdiv;

// Far reports topology errors through a process-wide callback; the shim routes them into a
// thread-local buffer so that a factory's nullptr comes back with its reason. One buffer and
// one installation for every translation unit (inline functions have one instance).
inline std::string& far_errors() {
    thread_local std::string text;
    return text;
}

inline void on_far_error(Far::ErrorType, const char* message) {
    std::string& t = far_errors();
    if (!t.empty()) t += "; ";
    t += message ? message : "(no message)";
}

inline void on_far_warning(const char*) {}

inline void install_far_callbacks() {
    static std::once_flag once;
    std::call_once(once, [] {
        Far::SetErrorCallback(on_far_error);
        Far::SetWarningCallback(on_far_warning);
    });
}

// Three packed doubles with the Clear / AddWithWeight interface Far's templates call.
struct Point3 {
    double p[3];
    void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
    void AddWithWeight(const Point3& s, double w) {
        p[0] += w * s.p[0];
        p[1] += w * s.p[1];
        p[2] += w * s.p[2];
    }
};
static_assert(sizeof(Point3) == 3 * sizeof(double), "Point3 must be three packed doubles");

inline Sdc::SchemeType osd_scheme(int32_t s) {
    switch (s) {
        case 0: return Sdc::SCHEME_BILINEAR;
        case 1: return Sdc::SCHEME_CATMARK;
        case 2: return Sdc::SCHEME_LOOP;
        default: throw Rejected{"unknown OpenSubdiv scheme " + std::to_string(s)};
    }
}

inline Sdc::Options osd_sdc_options(const krpa_osd_options& o) {
    Sdc::Options opts;
    switch (o.boundary) {
        case 0: opts.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_NONE); break;
        case 1: opts.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY); break;
        case 2: opts.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER); break;
        default: throw Rejected{"unknown boundary mode " + std::to_string(o.boundary)};
    }
    switch (o.creasing) {
        case 0: opts.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM); break;
        case 1: opts.SetCreasingMethod(Sdc::Options::CREASE_CHAIKIN); break;
        default: throw Rejected{"unknown creasing method " + std::to_string(o.creasing)};
    }
    switch (o.triangles) {
        case 0: opts.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK); break;
        case 1: opts.SetTriangleSubdivision(Sdc::Options::TRI_SUB_SMOOTH); break;
        default: throw Rejected{"unknown triangle weights " + std::to_string(o.triangles)};
    }
    opts.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_ALL);
    return opts;
}

// The Far descriptor over a topology's arrays (no copy: it borrows them).
inline Far::TopologyDescriptor osd_descriptor(const krpa_topology& t) {
    Far::TopologyDescriptor d;
    d.numVertices = t.num_vertices;
    d.numFaces = t.num_faces;
    d.numVertsPerFace = t.face_sizes;
    d.vertIndicesPerFace = t.face_indices;
    d.numCreases = t.num_creases;
    d.creaseVertexIndexPairs = t.crease_pairs;
    d.creaseWeights = t.crease_weights;
    d.numCorners = t.num_corners;
    d.cornerVertexIndices = t.corner_vertices;
    d.cornerWeights = t.corner_weights;
    d.numHoles = t.num_holes;
    d.holeIndices = t.holes;
    return d;
}

}  // namespace krpa

#endif
