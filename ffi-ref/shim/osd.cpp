// The OpenSubdiv side of the shim: Far refinement, primvar interpolation, limits, stencil
// tables, patch-table evaluation and Bfr::Surface evaluation, all in double precision.
#include "common.hpp"
#include "osd_common.hpp"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/error.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <memory>
#include <mutex>

using namespace OpenSubdiv;

namespace {

using krpa::Point3;

using Refiner = std::unique_ptr<Far::TopologyRefiner>;

Refiner make_refiner(const krpa_topology* t, const krpa_osd_options* o) {
    krpa::check_topology(t);
    if (o == nullptr) throw krpa::Rejected{"null options"};
    krpa::install_far_callbacks();
    krpa::far_errors().clear();
    using Desc = Far::TopologyDescriptor;
    Desc d = krpa::osd_descriptor(*t);
    Far::TopologyRefinerFactory<Desc>::Options fo(krpa::osd_scheme(o->scheme), krpa::osd_sdc_options(*o));
    Far::TopologyRefiner* r = Far::TopologyRefinerFactory<Desc>::Create(d, fo);
    if (r == nullptr) {
        std::string why = krpa::far_errors().empty() ? "unspecified" : krpa::far_errors();
        throw krpa::Rejected{"OpenSubdiv rejected the topology: " + why};
    }
    return Refiner(r);
}

void check_level(int32_t level) {
    if (level < 0 || level > 10) throw krpa::Rejected{"refinement level must be in 0..=10"};
}

void refine_uniform(Far::TopologyRefiner& r, int32_t level) {
    Far::TopologyRefiner::UniformOptions uo(level);
    uo.fullTopologyInLastLevel = true;
    r.RefineUniform(uo);
    if (!krpa::far_errors().empty())
        throw krpa::Rejected{"OpenSubdiv refinement failed: " + krpa::far_errors()};
}

// Positions of every level, level 0 first.
std::vector<std::vector<Point3>> interpolate_levels(const Far::TopologyRefiner& r,
                                                    const krpa_topology& t) {
    std::vector<std::vector<Point3>> lv(static_cast<size_t>(r.GetNumLevels()));
    lv[0].resize(static_cast<size_t>(t.num_vertices));
    for (int32_t v = 0; v < t.num_vertices; ++v)
        for (int k = 0; k < 3; ++k) lv[0][v].p[k] = t.positions[3 * v + k];
    Far::PrimvarRefinerReal<double> pr(r);
    for (int l = 1; l < r.GetNumLevels(); ++l) {
        lv[l].resize(static_cast<size_t>(r.GetLevel(l).GetNumVertices()));
        Point3* dst = lv[l].data();
        pr.Interpolate(l, lv[l - 1].data(), dst);
    }
    return lv;
}

void put_points(std::vector<double>& out, const std::vector<Point3>& pts) {
    out.resize(3 * pts.size());
    for (size_t v = 0; v < pts.size(); ++v)
        for (int k = 0; k < 3; ++k) out[3 * v + k] = pts[v].p[k];
}

// Adaptive patches: Gregory-basis end caps, infinitely sharp patches, double precision.
Far::PatchTableFactory::Options patch_options(int32_t isolation) {
    Far::PatchTableFactory::Options po(isolation);
    po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    po.SetPatchPrecision<double>();
    po.useInfSharpPatch = true;
    return po;
}

void check_locations(int32_t n, const int32_t* f, const double* u, const double* v) {
    if (n < 0) throw krpa::Rejected{"negative location count"};
    if (n > 0 && (f == nullptr || u == nullptr || v == nullptr))
        throw krpa::Rejected{"null location array"};
}

}  // namespace

extern "C" {

int krpa_osd_refine_uniform(const krpa_topology* t, const krpa_osd_options* o, int32_t level,
                            krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        check_level(level);
        Refiner r = make_refiner(t, o);
        refine_uniform(*r, level);
        auto lv = interpolate_levels(*r, *t);
        for (int l = 0; l <= level; ++l) {
            put_points(res.fslot(l), lv[l]);
            const Far::TopologyLevel& tl = r->GetLevel(l);
            auto& sizes = res.islot(3 * l);
            auto& idx = res.islot(3 * l + 1);
            auto& hole = res.islot(3 * l + 2);
            for (int f = 0; f < tl.GetNumFaces(); ++f) {
                Far::ConstIndexArray fv = tl.GetFaceVertices(f);
                sizes.push_back(fv.size());
                for (int k = 0; k < fv.size(); ++k) idx.push_back(fv[k]);
                hole.push_back(tl.IsFaceHole(f) ? 1 : 0);
            }
        }
    });
}

int krpa_osd_limit(const krpa_topology* t, const krpa_osd_options* o, int32_t level,
                   krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        check_level(level);
        Refiner r = make_refiner(t, o);
        refine_uniform(*r, level);
        auto lv = interpolate_levels(*r, *t);
        const auto& last = lv[static_cast<size_t>(level)];
        std::vector<Point3> pos(last.size()), du(last.size()), dv(last.size());
        Far::PrimvarRefinerReal<double> pr(*r);
        Point3* pp = pos.data();
        Point3* pu = du.data();
        Point3* pv = dv.data();
        pr.Limit(last.data(), pp, pu, pv);
        put_points(res.fslot(0), pos);
        put_points(res.fslot(1), du);
        put_points(res.fslot(2), dv);
    });
}

int krpa_osd_stencils(const krpa_topology* t, const krpa_osd_options* o, int32_t level,
                      krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        check_level(level);
        Refiner r = make_refiner(t, o);
        refine_uniform(*r, level);
        Far::StencilTableFactoryReal<double>::Options so;
        so.generateIntermediateLevels = false;
        so.generateOffsets = true;
        so.generateControlVerts = (level == 0);
        so.interpolationMode = Far::StencilTableFactoryReal<double>::INTERPOLATE_VERTEX;
        std::unique_ptr<const Far::StencilTableReal<double>> st(
            Far::StencilTableFactoryReal<double>::Create(*r, so));
        if (!st) throw krpa::Rejected{"OpenSubdiv built no stencil table"};
        res.islot(0).assign(st->GetSizes().begin(), st->GetSizes().end());
        res.islot(1).assign(st->GetControlIndices().begin(), st->GetControlIndices().end());
        res.fslot(0).assign(st->GetWeights().begin(), st->GetWeights().end());
    });
}

int krpa_osd_limit_stencils(const krpa_topology* t, const krpa_osd_options* o,
                            int32_t isolation, int32_t n, const int32_t* ptex,
                            const double* u, const double* v, krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        check_level(isolation);
        check_locations(n, ptex, u, v);
        Refiner r = make_refiner(t, o);
        // The same adaptive refinement and patch table as krpa_osd_patch_eval, so that the two
        // differ only in how they combine the points (composed stencils vs direct evaluation).
        Far::PatchTableFactory::Options po = patch_options(isolation);
        r->RefineAdaptive(po.GetRefineAdaptiveOptions());
        std::unique_ptr<Far::PatchTable> pt(Far::PatchTableFactory::Create(*r, po));
        if (!pt) throw krpa::Rejected{"OpenSubdiv built no patch table"};
        using LF = Far::LimitStencilTableFactoryReal<double>;
        LF::LocationArrayVec locs;
        for (int32_t k = 0; k < n; ++k) {
            LF::LocationArray a;
            a.ptexIdx = ptex[k];
            a.numLocations = 1;
            a.s = u + k;
            a.t = v + k;
            locs.push_back(a);
        }
        std::unique_ptr<const Far::LimitStencilTableReal<double>> st(
            LF::Create(*r, locs, nullptr, pt.get()));
        if (!st) throw krpa::Rejected{"OpenSubdiv built no limit stencil table"};
        if (st->GetNumStencils() != n)
            throw krpa::Rejected{"some locations have no limit stencil (hole or bad ptex face)"};
        res.islot(0).assign(st->GetSizes().begin(), st->GetSizes().end());
        res.islot(1).assign(st->GetControlIndices().begin(), st->GetControlIndices().end());
        res.fslot(0).assign(st->GetWeights().begin(), st->GetWeights().end());
        res.fslot(1).assign(st->GetDuWeights().begin(), st->GetDuWeights().end());
        res.fslot(2).assign(st->GetDvWeights().begin(), st->GetDvWeights().end());
    });
}

int krpa_osd_patch_eval(const krpa_topology* t, const krpa_osd_options* o, int32_t isolation,
                        int32_t n, const int32_t* ptex, const double* u, const double* v,
                        krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        check_level(isolation);
        check_locations(n, ptex, u, v);
        Refiner r = make_refiner(t, o);
        Far::PatchTableFactory::Options po = patch_options(isolation);
        r->RefineAdaptive(po.GetRefineAdaptiveOptions());
        std::unique_ptr<Far::PatchTable> pt(Far::PatchTableFactory::Create(*r, po));
        if (!pt) throw krpa::Rejected{"OpenSubdiv built no patch table"};
        // All refined vertices of all levels, then the patch table's local points.
        const int nref = r->GetNumVerticesTotal();
        std::vector<Point3> verts(static_cast<size_t>(nref + pt->GetNumLocalPoints()));
        for (int32_t k = 0; k < t->num_vertices; ++k)
            for (int c = 0; c < 3; ++c) verts[k].p[c] = t->positions[3 * k + c];
        Far::PrimvarRefinerReal<double> pr(*r);
        Point3* src = verts.data();
        for (int l = 1; l < r->GetNumLevels(); ++l) {
            Point3* dst = src + r->GetLevel(l - 1).GetNumVertices();
            pr.Interpolate(l, src, dst);
            src = dst;
        }
        // The patch table was built in double precision; its local-point stencils must be read
        // as such (ComputeLocalPointValues assumes float).
        if (pt->GetNumLocalPoints() > 0) {
            const Far::StencilTableReal<double>* local = pt->GetLocalPointStencilTable<double>();
            if (local == nullptr) throw krpa::Rejected{"patch table has no local-point stencils"};
            local->UpdateValues(verts.data(), verts.data() + nref);
        }
        Far::PatchMap map(*pt);
        auto& P = res.fslot(0);
        auto& Du = res.fslot(1);
        auto& Dv = res.fslot(2);
        auto& found = res.islot(0);
        P.assign(3 * static_cast<size_t>(n), 0.0);
        Du.assign(3 * static_cast<size_t>(n), 0.0);
        Dv.assign(3 * static_cast<size_t>(n), 0.0);
        found.assign(static_cast<size_t>(n), 0);
        double wP[20], wDu[20], wDv[20];
        for (int32_t k = 0; k < n; ++k) {
            const Far::PatchTable::PatchHandle* h = map.FindPatch(ptex[k], u[k], v[k]);
            if (h == nullptr) continue;
            found[k] = 1;
            pt->EvaluateBasis(*h, u[k], v[k], wP, wDu, wDv);
            Far::ConstIndexArray cvs = pt->GetPatchVertices(*h);
            if (cvs.size() > 20) throw krpa::Rejected{"patch with more than 20 points"};
            for (int j = 0; j < cvs.size(); ++j)
                for (int c = 0; c < 3; ++c) {
                    const double x = verts[cvs[j]].p[c];
                    P[3 * k + c] += wP[j] * x;
                    Du[3 * k + c] += wDu[j] * x;
                    Dv[3 * k + c] += wDv[j] * x;
                }
        }
    });
}

int krpa_osd_bfr_eval(const krpa_topology* t, const krpa_osd_options* o, int32_t n,
                      const int32_t* face, const double* u, const double* v, krpa_result** out) {
    return krpa::guarded(out, [&](krpa_result& res) {
        check_locations(n, face, u, v);
        Refiner r = make_refiner(t, o);
        Bfr::RefinerSurfaceFactory<> factory(*r);
        Bfr::Surface<double> surface;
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
                valid = factory.InitVertexSurface(current, &surface) && surface.IsValid();
                if (valid) {
                    patch.assign(3 * static_cast<size_t>(surface.GetNumPatchPoints()), 0.0);
                    surface.PreparePatchPoints(t->positions, Bfr::Surface<double>::PointDescriptor(3),
                                               patch.data(), Bfr::Surface<double>::PointDescriptor(3));
                }
            }
            if (!valid) continue;
            found[k] = 1;
            const double uv[2] = {u[k], v[k]};
            surface.Evaluate(uv, patch.data(), Bfr::Surface<double>::PointDescriptor(3), &P[3 * k],
                             &Du[3 * k], &Dv[3 * k]);
        }
    });
}

}  // extern "C"
