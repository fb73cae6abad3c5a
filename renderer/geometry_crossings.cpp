// SPDX-License-Identifier: Apache-2.0
// Every surface a shadow ray crosses, in one search: Embree's intersection filter keeps the
// hits of see-through objects and turns them down, so that its traversal goes on past them,
// and takes any other object's hit, which then bounds the rest of the search. A ray through
// a glass sphere to its light costs one traversal instead of one per crossing and a last one
// that finds nothing.
#include <algorithm>

#include "renderer/geometry.h"

namespace specula {

// The search's state, reached from Embree's filter through the context it is handed (the
// context comes first, so that a pointer to it is a pointer to the whole).
struct CrossingSearch {
    RTCIntersectContext context;
    const Geometry* geometry;
    const char* opaque;  // per object: the search stops at its hits
    Crossings* out;
    bool overflow = false;

    // Embree's filter: a see-through object's hit is kept and turned down (valid 0), any
    // other taken, as is a see-through one past Crossings::kMax, which ends the search as
    // one that cannot be answered.
    static void filter(const RTCFilterFunctionNArguments* a) {
        auto* s = reinterpret_cast<CrossingSearch*>(a->context);
        for (unsigned i = 0; i < a->N; ++i) {
            if (!a->valid[i]) continue;
            const unsigned geom = RTCHitN_geomID(a->hit, a->N, i);
            // Every geometry was attached through EmbreeSink, which filled the table.
            const int object = s->geometry->m_geom_object[geom];
            if (s->opaque[object]) continue;
            if (int(s->out->hits.size()) >= Crossings::kMax) {
                s->overflow = true;
                continue;
            }
            Hit h;
            h.t = RTCRayN_tfar(a->ray, a->N, i);
            h.object = object;
            h.prim = RTCHitN_primID(a->hit, a->N, i);
            h.bary = {RTCHitN_u(a->hit, a->N, i), RTCHitN_v(a->hit, a->N, i)};
            h.Ng = {RTCHitN_Ng_x(a->hit, a->N, i), RTCHitN_Ng_y(a->hit, a->N, i),
                    RTCHitN_Ng_z(a->hit, a->N, i)};
            s->out->hits.push_back(h);
            a->valid[i] = 0;
        }
    }
};

// The same for 8-wide occlusion packets: lane k of the packet whose first ray is `first`
// keeps its see-through hits in the batch's slots of ray first + k, and takes any other hit,
// or one past its slots, which ends the lane as blocked (a ray to ask again).
struct PacketCrossingSearch {
    RTCIntersectContext context;
    const Geometry* geometry;
    const char* opaque;
    CrossingBatch* out;
    int first = 0;

    static void filter(const RTCFilterFunctionNArguments* a) {
        auto* s = reinterpret_cast<PacketCrossingSearch*>(a->context);
        if (a->N != unsigned(RayBatch::kPacket)) return;  // lanes not the packet's: all taken
        for (unsigned i = 0; i < a->N; ++i) {
            if (!a->valid[i]) continue;
            const int object = s->geometry->m_geom_object[RTCHitN_geomID(a->hit, a->N, i)];
            if (s->opaque[object]) continue;
            const std::size_t ray = std::size_t(s->first) + i;
            unsigned char& count = s->out->count[ray];
            Hit* kept = &s->out->hits[ray * CrossingBatch::kPerRay];
            const float t = RTCRayN_tfar(a->ray, a->N, i);
            const unsigned prim = RTCHitN_primID(a->hit, a->N, i);
            // A packet's lanes may be traversed again one by one, meeting a primitive twice.
            a->valid[i] = 0;
            if (std::any_of(kept, kept + count, [&](const Hit& h) {
                    return h.t == t && h.object == object && h.prim == prim;
                }))
                continue;
            if (count >= CrossingBatch::kPerRay) {
                a->valid[i] = -1;
                continue;
            }
            Hit& h = kept[count++];
            h.t = t;
            h.object = object;
            h.prim = prim;
            h.bary = {RTCHitN_u(a->hit, a->N, i), RTCHitN_v(a->hit, a->N, i)};
            h.Ng = {RTCHitN_Ng_x(a->hit, a->N, i), RTCHitN_Ng_y(a->hit, a->N, i),
                    RTCHitN_Ng_z(a->hit, a->N, i)};
        }
    }
};

void Geometry::occluded_crossings(const RayBatch& rays, std::vector<char>& out,
                                  const std::vector<char>* planes_only, const char* opaque,
                                  CrossingBatch& kept) const {
    const int n = rays.size();
    out.resize(std::size_t(n));
    kept.count.assign(std::size_t(n), 0);
    kept.hits.resize(std::size_t(n) * CrossingBatch::kPerRay);
    PacketCrossingSearch search{{}, this, opaque, &kept};
    rtcInitIntersectContext(&search.context);
    search.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    search.context.filter = &PacketCrossingSearch::filter;
    for (int first = 0; first < n; first += RayBatch::kPacket) {
        const int lanes = std::min(RayBatch::kPacket, n - first);
        alignas(32) RTCRay8 r;
        alignas(32) int valid[RayBatch::kPacket];
        load_packet(rays, first, lanes, r, valid);
        // A plane in the way settles a ray before Embree sees it, as in `occluded`; the
        // search again takes it in turn with what else the ray crosses.
        int live = 0;
        for (int k = 0; k < lanes; ++k) {
            const std::size_t i = std::size_t(first + k);
            const bool plane = plane_blocks(rays.o[i], rays.d[i], rays.tmin[i], rays.tmax[i]);
            if (plane || (planes_only && (*planes_only)[i])) {
                valid[k] = 0;
                out[i] = plane ? CrossingBatch::kBlocked : 0;
            } else {
                ++live;
            }
        }
        search.first = first;
        if (live) rtcOccluded8(valid, m_scene, &search.context, &r);
        for (int k = 0; k < lanes; ++k) {
            if (!valid[k]) continue;
            const std::size_t i = std::size_t(first + k);
            out[i] = r.tfar[k] < 0.0f ? CrossingBatch::kBlocked
                     : kept.count[i]  ? CrossingBatch::kCrossed
                                      : 0;
        }
    }
}

bool Geometry::crossings(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax,
                         const char* opaque, bool bounded, Crossings& out) const {
    out.hits.clear();
    out.stopped = false;
    CrossingSearch search{{}, this, opaque, &out};
    if (bounded) {
        rtcInitIntersectContext(&search.context);
        search.context.filter = &CrossingSearch::filter;
        RTCRayHit rh{};
        one_ray(o, d, tmin, tmax, rh);
        rtcIntersect1(m_scene, &search.context, &rh);
        if (search.overflow) return false;
        out.stopped = took_hit(rh, out.stop);
    }
    // The planes, which Embree does not hold, in the same terms.
    for (const PlaneF& p : m_planes) {
        const float nd = glm::dot(p.n, d);
        if (nd == 0.0f) continue;
        const float t = (p.offset - glm::dot(p.n, o)) / nd;
        if (!(t > tmin && t < tmax)) continue;
        Hit h;
        h.t = t;
        h.object = p.object;
        h.prim = 0;
        h.Ng = p.n;
        if (opaque[p.object]) {
            if (!out.stopped || t < out.stop.t) {
                out.stop = h;
                out.stopped = true;
            }
        } else if (int(out.hits.size()) < Crossings::kMax) {
            out.hits.push_back(h);
        } else {
            return false;
        }
    }
    // Hits kept before a nearer stop was taken lie past it.
    if (out.stopped)
        out.hits.erase(std::remove_if(out.hits.begin(), out.hits.end(),
                                      [&](const Hit& h) { return !(h.t < out.stop.t); }),
                       out.hits.end());
    for (Hit& h : out.hits) {
        h.o = o;
        h.d = d;
    }
    out.stop.o = o;
    out.stop.d = d;
    return true;
}

}  // namespace specula
