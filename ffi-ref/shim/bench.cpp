// Lean OpenSubdiv entry points for krpa's side-by-side benchmarks (krpa-subdiv/benches).
//
// Unlike osd.cpp, nothing here copies levels into result slots or builds face lists: each
// call does exactly the work a benchmark times and returns only what a benchmark needs to keep
// the work observable (vertex counts, a checksum, the caller's output buffer). This file is
// compiled on its own at -O3 (osd.cpp is at -O1), because PrimvarRefiner::Interpolate and
// StencilTable::UpdateValues are header templates instantiated here: timing them at -O1
// would understate OpenSubdiv.
#include "common.hpp"
#include "osd_common.hpp"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <cstdio>
#include <memory>
#include <vector>

using namespace OpenSubdiv;

struct krpa_osd_bench_stencils {
    std::unique_ptr<const Far::StencilTableReal<double>> table;
    int32_t num_base = 0;
};

namespace {

using BenchPoint = krpa::Point3;

std::unique_ptr<Far::TopologyRefiner> bench_refiner(const krpa_topology* t,
                                                    const krpa_osd_options* o, int32_t level,
                                                    bool full_last) {
    // The caller (ffi_ref::osd_bench) validated the soup once; only null pointers are checked.
    if (t == nullptr || o == nullptr) throw krpa::Rejected{"null argument"};
    if (level < 0 || level > 10) throw krpa::Rejected{"refinement level must be in 0..=10"};
    using Desc = Far::TopologyDescriptor;
    Desc d = krpa::osd_descriptor(*t);
    Far::TopologyRefinerFactory<Desc>::Options fo(krpa::osd_scheme(o->scheme),
                                                  krpa::osd_sdc_options(*o));
    std::unique_ptr<Far::TopologyRefiner> r(Far::TopologyRefinerFactory<Desc>::Create(d, fo));
    if (!r) throw krpa::Rejected{"OpenSubdiv rejected the topology"};
    Far::TopologyRefiner::UniformOptions uo(level);
    uo.fullTopologyInLastLevel = full_last;
    r->RefineUniform(uo);
    return r;
}

}  // namespace

extern "C" {

int krpa_osd_bench_refine(const krpa_topology* t, const krpa_osd_options* o, int32_t level,
                          int32_t full_topology_in_last_level, int32_t* num_vertices,
                          double* checksum) {
    return krpa::status_of([&] {
        auto r = bench_refiner(t, o, level, full_topology_in_last_level != 0);
        // One buffer per level, as krpa's PrimvarRefiner::interpolate_all returns them.
        std::vector<std::vector<BenchPoint>> lv(static_cast<size_t>(r->GetNumLevels()));
        lv[0].resize(static_cast<size_t>(t->num_vertices));
        for (int32_t v = 0; v < t->num_vertices; ++v)
            for (int k = 0; k < 3; ++k) lv[0][v].p[k] = t->positions[3 * v + k];
        Far::PrimvarRefinerReal<double> pr(*r);
        for (int l = 1; l < r->GetNumLevels(); ++l) {
            lv[l].resize(static_cast<size_t>(r->GetLevel(l).GetNumVertices()));
            BenchPoint* dst = lv[l].data();
            pr.Interpolate(l, lv[l - 1].data(), dst);
        }
        const auto& last = lv.back();
        double s = 0.0;
        for (const auto& p : last) s += p.p[0] + p.p[1] + p.p[2];
        if (num_vertices) *num_vertices = static_cast<int32_t>(last.size());
        if (checksum) *checksum = s;
    });
}

int krpa_osd_bench_stencils_new(const krpa_topology* t, const krpa_osd_options* o,
                                int32_t level, krpa_osd_bench_stencils** out) {
    if (out == nullptr) return KRPA_BAD_ARGUMENT;
    *out = nullptr;
    return krpa::status_of([&] {
        auto r = bench_refiner(t, o, level, false);
        Far::StencilTableFactoryReal<double>::Options so;
        so.generateIntermediateLevels = false;
        so.generateOffsets = true;
        so.generateControlVerts = (level == 0);
        so.interpolationMode = Far::StencilTableFactoryReal<double>::INTERPOLATE_VERTEX;
        std::unique_ptr<krpa_osd_bench_stencils> h(new krpa_osd_bench_stencils());
        h->table.reset(Far::StencilTableFactoryReal<double>::Create(*r, so));
        if (!h->table) throw krpa::Rejected{"OpenSubdiv built no stencil table"};
        h->num_base = t->num_vertices;
        *out = h.release();
    });
}

int32_t krpa_osd_bench_stencils_count(const krpa_osd_bench_stencils* h) {
    return h ? h->table->GetNumStencils() : 0;
}

int krpa_osd_bench_stencils_apply(const krpa_osd_bench_stencils* h, const double* src,
                                  int32_t num_src, double* dst, int32_t num_dst) {
    if (h == nullptr || src == nullptr || dst == nullptr || num_src != h->num_base ||
        num_dst != h->table->GetNumStencils()) {
        krpa::last_error() = "bad stencil apply arguments";
        return KRPA_BAD_ARGUMENT;
    }
    return krpa::status_of([&] {
        const BenchPoint* s = reinterpret_cast<const BenchPoint*>(src);
        BenchPoint* d = reinterpret_cast<BenchPoint*>(dst);
        h->table->UpdateValues(s, d);
    });
}

void krpa_osd_bench_stencils_free(krpa_osd_bench_stencils* h) { delete h; }

int krpa_osd_bench_subdivide_obj(const krpa_topology* t, const krpa_osd_options* o,
                                 int32_t level, const char* path, int64_t* bytes) {
    if (path == nullptr) {
        krpa::last_error() = "null path";
        return KRPA_BAD_ARGUMENT;
    }
    return krpa::status_of([&] {
        auto r = bench_refiner(t, o, level, false);
        // Two buffers, as a program that only needs the last level would keep them.
        std::vector<BenchPoint> prev(static_cast<size_t>(t->num_vertices)), next;
        for (int32_t v = 0; v < t->num_vertices; ++v)
            for (int k = 0; k < 3; ++k) prev[v].p[k] = t->positions[3 * v + k];
        Far::PrimvarRefinerReal<double> pr(*r);
        for (int l = 1; l < r->GetNumLevels(); ++l) {
            next.resize(static_cast<size_t>(r->GetLevel(l).GetNumVertices()));
            BenchPoint* dst = next.data();
            pr.Interpolate(l, prev.data(), dst);
            prev.swap(next);
        }
        std::FILE* f = std::fopen(path, "w");
        if (f == nullptr) throw krpa::Rejected{std::string("cannot open ") + path};
        std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
        long long n = 0;
        for (const auto& p : prev) n += std::fprintf(f, "v %.17g %.17g %.17g\n", p.p[0], p.p[1], p.p[2]);
        const Far::TopologyLevel& last = r->GetLevel(r->GetMaxLevel());
        for (int face = 0; face < last.GetNumFaces(); ++face) {
            Far::ConstIndexArray fv = last.GetFaceVertices(face);
            n += std::fprintf(f, "f");
            for (int k = 0; k < fv.size(); ++k) n += std::fprintf(f, " %d", fv[k] + 1);
            n += std::fprintf(f, "\n");
        }
        if (std::fclose(f) != 0) throw krpa::Rejected{std::string("cannot write ") + path};
        if (bytes) *bytes = n;
    });
}

}  // extern "C"
