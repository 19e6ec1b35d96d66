// Face-varying data through OpenSubdiv Far: refinement of one channel's topology with the
// vertex topology, interpolation of its values level by level, and its limit values.
#include "common.hpp"
#include "krpa_ffi_fvar.h"
#include "osd_common.hpp"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
#include <vector>

using namespace OpenSubdiv;

namespace {

using krpa::Point3;

Sdc::Options::FVarLinearInterpolation fvar_mode(int32_t m) {
    switch (m) {
        case 0: return Sdc::Options::FVAR_LINEAR_NONE;
        case 1: return Sdc::Options::FVAR_LINEAR_CORNERS_ONLY;
        case 2: return Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1;
        case 3: return Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2;
        case 4: return Sdc::Options::FVAR_LINEAR_BOUNDARIES;
        case 5: return Sdc::Options::FVAR_LINEAR_ALL;
        default: throw krpa::Rejected{"unknown face-varying mode " + std::to_string(m)};
    }
}

// Checks the channel against the topology: every value index in range, one per face-vertex.
void check_channel(const krpa_topology& t, const krpa_fvar_channel* c) {
    if (c == nullptr) throw krpa::Rejected{"null face-varying channel"};
    if (c->num_values < 0) throw krpa::Rejected{"negative face-varying value count"};
    if (c->num_values > 0 && c->values == nullptr) throw krpa::Rejected{"null fvar values"};
    size_t corners = 0;
    for (int32_t f = 0; f < t.num_faces; ++f) corners += static_cast<size_t>(t.face_sizes[f]);
    if (corners > 0 && c->value_indices == nullptr) throw krpa::Rejected{"null fvar indices"};
    for (size_t k = 0; k < corners; ++k) {
        int32_t i = c->value_indices[k];
        if (i < 0 || i >= c->num_values)
            throw krpa::Rejected{"face-varying index " + std::to_string(i) + " at face-vertex " +
                                 std::to_string(k) + " is out of range"};
    }
}

std::unique_ptr<Far::TopologyRefiner> make_fvar_refiner(const krpa_topology* t,
                                                        const krpa_osd_options* o,
                                                        const krpa_fvar_channel* c) {
    krpa::check_topology(t);
    if (o == nullptr) throw krpa::Rejected{"null options"};
    check_channel(*t, c);
    krpa::install_far_callbacks();
    krpa::far_errors().clear();
    using Desc = Far::TopologyDescriptor;
    Desc d = krpa::osd_descriptor(*t);
    Desc::FVarChannel channel;
    channel.numValues = c->num_values;
    channel.valueIndices = c->value_indices;
    d.numFVarChannels = 1;
    d.fvarChannels = &channel;
    Sdc::Options sdc = krpa::osd_sdc_options(*o);
    sdc.SetFVarLinearInterpolation(fvar_mode(c->mode));
    Far::TopologyRefinerFactory<Desc>::Options fo(krpa::osd_scheme(o->scheme), sdc);
    Far::TopologyRefiner* r = Far::TopologyRefinerFactory<Desc>::Create(d, fo);
    if (r == nullptr) {
        std::string why = krpa::far_errors().empty() ? "unspecified" : krpa::far_errors();
        throw krpa::Rejected{"OpenSubdiv rejected the topology: " + why};
    }
    return std::unique_ptr<Far::TopologyRefiner>(r);
}

void put(std::vector<double>& out, const std::vector<Point3>& pts) {
    out.resize(3 * pts.size());
    for (size_t v = 0; v < pts.size(); ++v)
        for (int k = 0; k < 3; ++k) out[3 * v + k] = pts[v].p[k];
}

}  // namespace

extern "C" int krpa_osd_fvar_refine(const krpa_topology* t, const krpa_osd_options* o,
                                    const krpa_fvar_channel* c, int32_t level, int32_t limit,
                                    krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        if (level < 0 || level > 8) throw krpa::Rejected{"fvar level must be in 0..=8"};
        auto r = make_fvar_refiner(t, o, c);
        Far::TopologyRefiner::UniformOptions uo(level);
        uo.fullTopologyInLastLevel = true;
        r->RefineUniform(uo);
        if (!krpa::far_errors().empty())
            throw krpa::Rejected{"OpenSubdiv refinement failed: " + krpa::far_errors()};
        std::vector<std::vector<Point3>> lv(static_cast<size_t>(level) + 1);
        lv[0].resize(static_cast<size_t>(c->num_values));
        for (int32_t v = 0; v < c->num_values; ++v)
            for (int k = 0; k < 3; ++k) lv[0][v].p[k] = c->values[3 * v + k];
        Far::PrimvarRefinerReal<double> pr(*r);
        for (int l = 1; l <= level; ++l) {
            lv[l].resize(static_cast<size_t>(r->GetLevel(l).GetNumFVarValues(0)));
            Point3* dst = lv[l].data();
            pr.InterpolateFaceVarying(l, lv[l - 1].data(), dst, 0);
        }
        for (int l = 0; l <= level; ++l) {
            put(res.fslot(l), lv[l]);
            const Far::TopologyLevel& tl = r->GetLevel(l);
            auto& idx = res.islot(l);
            for (int f = 0; f < tl.GetNumFaces(); ++f) {
                Far::ConstIndexArray fv = tl.GetFaceFVarValues(f, 0);
                for (int k = 0; k < fv.size(); ++k) idx.push_back(fv[k]);
            }
        }
        const Far::TopologyLevel& last = r->GetLevel(level);
        auto& seam = res.islot(static_cast<size_t>(level) + 1);
        for (int v = 0; v < last.GetNumVertices(); ++v)
            seam.push_back(last.DoesVertexFVarTopologyMatch(v, 0) ? 0 : 1);
        if (limit != 0) {
            std::vector<Point3> lim(lv[level].size());
            Point3* dst = lim.data();
            pr.LimitFaceVarying(lv[level].data(), dst, 0);
            put(res.fslot(static_cast<size_t>(level) + 1), lim);
        }
    });
}

extern "C" int krpa_osd_bfr_fvar_eval(const krpa_topology* t, const krpa_osd_options* o,
                                      const krpa_fvar_channel* c, int32_t n,
                                      const int32_t* face, const double* u, const double* v,
                                      krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        if (n < 0) throw krpa::Rejected{"negative location count"};
        if (n > 0 && (face == nullptr || u == nullptr || v == nullptr))
            throw krpa::Rejected{"null location array"};
        auto r = make_fvar_refiner(t, o, c);
        Bfr::RefinerSurfaceFactory<> factory(*r);
        Bfr::Surface<double> surface;
        const Bfr::Surface<double>::PointDescriptor pd(3);
        auto& P = res.fslot(0);
        auto& Du = res.fslot(1);
        auto& Dv = res.fslot(2);
        auto& found = res.islot(0);
        P.assign(3 * static_cast<size_t>(n), 0.0);
        Du.assign(3 * static_cast<size_t>(n), 0.0);
        Dv.assign(3 * static_cast<size_t>(n), 0.0);
        found.assign(static_cast<size_t>(n), 0);
        std::vector<double> patch;
        int current = -1;
        bool valid = false;
        for (int32_t k = 0; k < n; ++k) {
            if (face[k] < 0 || face[k] >= t->num_faces)
                throw krpa::Rejected{"face " + std::to_string(face[k]) + " out of range"};
            if (face[k] != current) {
                current = face[k];
                valid = factory.InitFaceVaryingSurface(current, &surface, 0) && surface.IsValid();
                if (valid) {
                    patch.assign(3 * static_cast<size_t>(surface.GetNumPatchPoints()), 0.0);
                    surface.PreparePatchPoints(c->values, pd, patch.data(), pd);
                }
            }
            if (!valid) continue;
            found[k] = 1;
            const double uv[2] = {u[k], v[k]};
            surface.Evaluate(uv, patch.data(), pd, &P[3 * k], &Du[3 * k], &Dv[3 * k]);
        }
    });
}
