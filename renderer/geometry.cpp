// SPDX-License-Identifier: Apache-2.0
#include "renderer/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "imaging/memory_budget.h"
#include "materials/params/format.h"

namespace specula {
namespace {

// One Embree device for the process: creating one costs milliseconds (it sets up its own
// thread pool), which would dominate small renders. Never released; the OS reclaims it.
RTCDevice shared_device() {
    static RTCDevice device = [] {
        RTCDevice d = rtcNewDevice(nullptr);
        if (!d) throw std::runtime_error("Embree: cannot create a device");
        return d;
    }();
    return device;
}

// User primitives: Embree asks the shape for bounds and intersections (an ellipsoid).
void user_bounds(const RTCBoundsFunctionArguments* a) {
    const auto* shape = static_cast<const Shape*>(a->geometryUserPtr);
    const Aabb b = shape->bounds_of(a->primID);
    // Widened by a float step so that rounding to float never cuts the shape.
    const auto lo = [](double v) { return std::nextafter(float(v), -INFINITY); };
    const auto hi = [](double v) { return std::nextafter(float(v), INFINITY); };
    *a->bounds_o = {lo(b.lo.x), lo(b.lo.y), lo(b.lo.z), 0, hi(b.hi.x), hi(b.hi.y), hi(b.hi.z), 0};
}

// Whether a search with a filter (Geometry::crossings) takes the user shape's hit at t: the
// filter sees it as Embree's own shapes' hits, on a one-ray copy of lane i.
bool filter_takes(const RTCIntersectFunctionNArguments* a, RTCRayN* ray, unsigned i, float t,
                  const glm::vec3& Ng) {
    RTCRayHit one{};
    one.ray.org_x = RTCRayN_org_x(ray, a->N, i);
    one.ray.org_y = RTCRayN_org_y(ray, a->N, i);
    one.ray.org_z = RTCRayN_org_z(ray, a->N, i);
    one.ray.dir_x = RTCRayN_dir_x(ray, a->N, i);
    one.ray.dir_y = RTCRayN_dir_y(ray, a->N, i);
    one.ray.dir_z = RTCRayN_dir_z(ray, a->N, i);
    one.ray.tnear = RTCRayN_tnear(ray, a->N, i);
    one.ray.tfar = t;
    one.hit = {Ng.x, Ng.y, Ng.z, 0.0f, 0.0f, a->primID, a->geomID, {a->context->instID[0]}};
    int valid = -1;
    const RTCFilterFunctionNArguments f{&valid,
                                        a->geometryUserPtr,
                                        a->context,
                                        reinterpret_cast<RTCRayN*>(&one.ray),
                                        reinterpret_cast<RTCHitN*>(&one.hit),
                                        1};
    rtcFilterIntersection(a, &f);
    return valid != 0;
}

void user_intersect(const RTCIntersectFunctionNArguments* a) {
    const auto* shape = static_cast<const Shape*>(a->geometryUserPtr);
    RTCRayN* ray = RTCRayHitN_RayN(a->rayhit, a->N);
    RTCHitN* hit = RTCRayHitN_HitN(a->rayhit, a->N);
    for (unsigned i = 0; i < a->N; ++i) {
        if (!a->valid[i]) continue;
        const glm::vec3 o(RTCRayN_org_x(ray, a->N, i), RTCRayN_org_y(ray, a->N, i),
                          RTCRayN_org_z(ray, a->N, i));
        const glm::vec3 d(RTCRayN_dir_x(ray, a->N, i), RTCRayN_dir_y(ray, a->N, i),
                          RTCRayN_dir_z(ray, a->N, i));
        float t;
        glm::vec3 Ng;
        const float tfar = RTCRayN_tfar(ray, a->N, i);
        if (!shape->intersect(a->primID, o, d, RTCRayN_tnear(ray, a->N, i), tfar, t, Ng)) continue;
        // Under a filter, each of the shape's hits in turn until one is taken, as Embree
        // offers both of a sphere's. The next is sought past t's float, which may lie short
        // of the root it rounds.
        if (a->context->filter) {
            bool taken = filter_takes(a, ray, i, t, Ng);
            for (int more = 0; !taken && more < 16; ++more) {
                if (!shape->intersect(a->primID, o, d, std::nextafter(t, INFINITY), tfar, t, Ng))
                    break;
                taken = filter_takes(a, ray, i, t, Ng);
            }
            if (!taken) continue;
        }
        RTCRayN_tfar(ray, a->N, i) = t;
        RTCHitN_Ng_x(hit, a->N, i) = Ng.x;
        RTCHitN_Ng_y(hit, a->N, i) = Ng.y;
        RTCHitN_Ng_z(hit, a->N, i) = Ng.z;
        RTCHitN_u(hit, a->N, i) = 0;
        RTCHitN_v(hit, a->N, i) = 0;
        RTCHitN_primID(hit, a->N, i) = a->primID;
        RTCHitN_geomID(hit, a->N, i) = a->geomID;
        RTCHitN_instID(hit, a->N, i, 0) = a->context->instID[0];
    }
}

// Whether an occlusion search with a filter (Geometry::occluded_crossings) takes the user
// shape's hit at t on lane i: the filter sees the lane's ray with that t, as Embree's own
// shapes' hits.
bool filter_takes(const RTCOccludedFunctionNArguments* a, unsigned i, float t,
                  const glm::vec3& Ng) {
    constexpr unsigned kMaxLanes = 16;
    alignas(64) float hit[8 * kMaxLanes] = {};  // RTCHitN's eight arrays of N
    auto* h = reinterpret_cast<RTCHitN*>(hit);
    RTCHitN_Ng_x(h, a->N, i) = Ng.x;
    RTCHitN_Ng_y(h, a->N, i) = Ng.y;
    RTCHitN_Ng_z(h, a->N, i) = Ng.z;
    RTCHitN_primID(h, a->N, i) = a->primID;
    RTCHitN_geomID(h, a->N, i) = a->geomID;
    RTCHitN_instID(h, a->N, i, 0) = a->context->instID[0];
    int valid[kMaxLanes] = {};
    valid[i] = -1;
    float& tfar = RTCRayN_tfar(a->ray, a->N, i);
    const float before = tfar;
    tfar = t;
    const RTCFilterFunctionNArguments f{valid, a->geometryUserPtr, a->context, a->ray, h, a->N};
    rtcFilterOcclusion(a, &f);
    tfar = before;
    return valid[i] != 0;
}

void user_occluded(const RTCOccludedFunctionNArguments* a) {
    const auto* shape = static_cast<const Shape*>(a->geometryUserPtr);
    for (unsigned i = 0; i < a->N; ++i) {
        if (!a->valid[i]) continue;
        const glm::vec3 o(RTCRayN_org_x(a->ray, a->N, i), RTCRayN_org_y(a->ray, a->N, i),
                          RTCRayN_org_z(a->ray, a->N, i));
        const glm::vec3 d(RTCRayN_dir_x(a->ray, a->N, i), RTCRayN_dir_y(a->ray, a->N, i),
                          RTCRayN_dir_z(a->ray, a->N, i));
        float t;
        glm::vec3 Ng;
        const float tfar = RTCRayN_tfar(a->ray, a->N, i);
        if (!shape->intersect(a->primID, o, d, RTCRayN_tnear(a->ray, a->N, i), tfar, t, Ng))
            continue;
        // Under a filter, each hit in turn until one is taken, as for intersection.
        if (a->context->filter && a->N <= 16) {
            bool taken = filter_takes(a, i, t, Ng);
            for (int more = 0; !taken && more < 16; ++more) {
                if (!shape->intersect(a->primID, o, d, std::nextafter(t, INFINITY), tfar, t, Ng))
                    break;
                taken = filter_takes(a, i, t, Ng);
            }
            if (!taken) continue;
        }
        RTCRayN_tfar(a->ray, a->N, i) = -INFINITY;  // Embree's "occluded"
    }
}

}  // namespace

// Turns one shape's self-description into an Embree geometry (or an analytic plane) and
// records which object each new geometry ID belongs to.
// How far from the camera a triangle's corners may lie (see EmbreeSink::triangles).
constexpr float kMaxTriangleCoordinate = 1e12f;
// What Embree may take per triangle (see EmbreeSink::triangles).
constexpr std::uint64_t kEmbreeBytesPerTriangle = 128;

class EmbreeSink final : public GeometrySink {
  public:
    EmbreeSink(Geometry& g, int object) : m_g(g), m_object(object) {}

    void spheres(const std::vector<glm::vec4>& cr) override {
        RTCGeometry geom = rtcNewGeometry(m_g.m_device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* buf = static_cast<glm::vec4*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(glm::vec4), cr.size()));
        std::copy(cr.begin(), cr.end(), buf);
        for (const glm::vec4& s : cr)
            grow(std::abs(s.w));
        attach(geom);
    }
    void triangles(const std::vector<glm::vec3>& v, const std::vector<glm::uvec3>& idx) override {
        // Embree's triangle test (Moeller-Trumbore, in float) multiplies three coordinates;
        // past about 3e12 from the camera that overflows float, hits are lost, and a mirror
        // box of +-1e13 made Embree abort. Refused, with the reason, before Embree sees it.
        for (const glm::vec3& p : v)
            for (int a = 0; a < 3; ++a)
                if (!(std::abs(p[a]) <= kMaxTriangleCoordinate))
                    throw InputError(where() + ": a triangle corner lies " +
                                     format_number(std::abs(p[a])) +
                                     " from the camera along an axis; Embree intersects "
                                     "triangles in float with products of three coordinates, "
                                     "which overflow beyond 1e12 (expected within +-1e12 of "
                                     "the camera)");
        // What Embree keeps and builds for them (its buffers, the BVH and the build's scratch:
        // 96 bytes per triangle measured at 2 x 10^6, with room), checked before it
        // allocates: a failed allocation would otherwise surface as a null buffer or a
        // build that stops with no reason given.
        const std::uint64_t need = std::uint64_t(idx.size()) * kEmbreeBytesPerTriangle;
        if (const std::uint64_t can = allocatable_bytes(); need > can)
            throw InputError(where() + ": its " + std::to_string(idx.size()) +
                             " triangles need up to " + byte_size(need) +
                             " for Embree's ray-tracing structure; " + allocatable_phrase(can));
        RTCGeometry geom = rtcNewGeometry(m_g.m_device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), v.size()));
        auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), idx.size()));
        if (!vb || !ib) {
            rtcReleaseGeometry(geom);
            throw InputError(where() + ": Embree could not allocate the buffers of its " +
                             std::to_string(idx.size()) + " triangles (out of memory)");
        }
        for (std::size_t k = 0; k < v.size(); ++k)
            for (int a = 0; a < 3; ++a)
                vb[3 * k + a] = v[k][a];
        for (std::size_t k = 0; k < idx.size(); ++k)
            for (int a = 0; a < 3; ++a) {
                ib[3 * k + a] = idx[k][a];
                grow(glm::length(v[idx[k][a]] - v[idx[k][(a + 1) % 3]]));
            }
        attach(geom);
    }
    void user(unsigned count) override {
        RTCGeometry geom = rtcNewGeometry(m_g.m_device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(geom, count);
        rtcSetGeometryUserData(geom, const_cast<Shape*>(m_g.m_shapes[std::size_t(m_object)]));
        rtcSetGeometryBoundsFunction(geom, user_bounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, user_intersect);
        rtcSetGeometryOccludedFunction(geom, user_occluded);
        const Aabb b = m_g.m_shapes[std::size_t(m_object)]->bounds();
        grow(float(0.5 * glm::length(b.hi - b.lo)));
        attach(geom);
    }
    void plane(const glm::vec3& n, float d) override {
        m_g.m_planes.push_back({n, d, m_object});
        grow(std::abs(d));
        m_plane = true;
    }
    bool was_plane() const { return m_plane; }

  private:
    std::string where() const { return m_g.m_source + ": /objects/" + std::to_string(m_object); }
    void grow(float scale) {
        float& e = m_g.m_error_scale[std::size_t(m_object)];
        e = std::max(e, scale);
    }
    void attach(RTCGeometry geom) {
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(m_g.m_scene, geom);
        rtcReleaseGeometry(geom);
        if (m_g.m_geom_object.size() <= id) m_g.m_geom_object.resize(id + 1, -1);
        m_g.m_geom_object[id] = m_object;
    }

    Geometry& m_g;
    int m_object;
    bool m_plane = false;
};

Geometry::Geometry(const std::vector<const Shape*>& shapes, std::string source)
    : m_shapes(shapes), m_source(std::move(source)), m_error_scale(shapes.size(), 0.0f) {
    m_device = shared_device();
    m_scene = rtcNewScene(m_device);
    rtcSetSceneBuildQuality(m_scene, RTC_BUILD_QUALITY_HIGH);
    // Geometry::crossings searches with a filter of its own; no other search sets one.
    rtcSetSceneFlags(m_scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    try {
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            EmbreeSink sink(*this, int(i));
            shapes[i]->attach(sink);
            const Aabb b = shapes[i]->bounds();
            const SolidBall ball = shapes[i]->solid_ball();
            if (b.infinite) {
                m_unbounded = m_unbounded || !sink.was_plane();
            } else {
                const glm::dvec3 c = 0.5 * (b.lo + b.hi);
                const double r = 0.5 * glm::length(b.hi - b.lo);
                m_extent = std::max(m_extent, glm::length(c) + r);
                // A sphere is its own bounding ball, tighter than its box's by sqrt(3).
                m_balls.push_back(ball.whole ? Ball{ball.centre, ball.radius, b, int(i)}
                                             : Ball{c, r, b, int(i)});
                if (ball.radius > 0.0) m_blockers.push_back({ball, b, int(i)});
            }
            m_convex.push_back(shapes[i]->convex());
            m_solid.push_back(ball);
        }
        for (const PlaneF& p : m_planes)
            m_extent = std::max(m_extent, double(std::abs(p.offset)));
    } catch (...) {
        rtcReleaseScene(m_scene);  // the destructor does not run when the constructor throws
        m_scene = nullptr;
        throw;
    }
    rtcCommitScene(m_scene);
    if (const RTCError e = rtcGetDeviceError(m_device); e != RTC_ERROR_NONE) {
        rtcReleaseScene(m_scene);  // the destructor does not run when the constructor throws
        m_scene = nullptr;
        // Running out of memory is the scene's size meeting the machine; any other error is
        // ours.
        if (e == RTC_ERROR_OUT_OF_MEMORY)
            throw InputError(m_source +
                             ": Embree ran out of memory building the scene's "
                             "ray-tracing structure; " +
                             allocatable_phrase(allocatable_bytes()));
        throw std::runtime_error("Embree error while building the scene");
    }
}

Geometry::~Geometry() {
    if (m_scene) rtcReleaseScene(m_scene);
}

void Geometry::intersect(const RayBatch& rays, HitBatch& out) const {
    const int n = rays.size();
    out.hit.resize(std::size_t(n));
    out.found.resize(std::size_t(n));
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int first = 0; first < n; first += RayBatch::kPacket) {
        const int lanes = std::min(RayBatch::kPacket, n - first);
        alignas(32) RTCRayHit8 rh;
        alignas(32) int valid[RayBatch::kPacket];
        load_packet(rays, first, lanes, rh.ray, valid);
        for (int k = 0; k < RayBatch::kPacket; ++k) {
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect8(valid, m_scene, &ctx, &rh);
        for (int k = 0; k < lanes; ++k) {
            const std::size_t i = std::size_t(first + k);
            Hit& hit = out.hit[i];
            hit.o = rays.o[i];
            hit.d = rays.d[i];
            bool found = false;
            if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID) {
                found = true;
                hit.t = rh.ray.tfar[k];
                hit.object = decoded_object(rh.hit.geomID[k]);
                hit.prim = rh.hit.primID[k];
                hit.bary = {rh.hit.u[k], rh.hit.v[k]};
                hit.Ng = {rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]};
            }
            out.found[i] = nearer_plane(hit.o, hit.d, rays.tmin[i], rays.tmax[i], found, hit);
        }
    }
}

void Geometry::occluded(const RayBatch& rays, std::vector<char>& out, bool bounded) const {
    const int n = rays.size();
    out.resize(std::size_t(n));
    if (!bounded || n == 1) {  // one ray: the single-ray kernel, same answer, less set-up
        for (int i = 0; i < n; ++i) {
            const std::size_t j = std::size_t(i);
            out[j] = bounded ? occluded(rays.o[j], rays.d[j], rays.tmin[j], rays.tmax[j])
                             : plane_blocks(rays.o[j], rays.d[j], rays.tmin[j], rays.tmax[j]);
        }
        return;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int first = 0; first < n; first += RayBatch::kPacket) {
        const int lanes = std::min(RayBatch::kPacket, n - first);
        alignas(32) RTCRay8 r;
        alignas(32) int valid[RayBatch::kPacket];
        load_packet(rays, first, lanes, r, valid);
        // A plane in the way settles a ray before Embree sees it, as in the single-ray query.
        int live = 0;
        for (int k = 0; k < lanes; ++k) {
            const std::size_t i = std::size_t(first + k);
            if (plane_blocks(rays.o[i], rays.d[i], rays.tmin[i], rays.tmax[i])) {
                valid[k] = 0;
                out[i] = 1;
            } else {
                ++live;
            }
        }
        if (live) rtcOccluded8(valid, m_scene, &ctx, &r);
        for (int k = 0; k < lanes; ++k)
            if (valid[k]) out[std::size_t(first + k)] = r.tfar[k] < 0.0f;
    }
}

// The packet loop of the plain `occluded` above, with the rays proven clear kept from
// Embree: a loop of its own, so that the plain one's stays as short as it is.
void Geometry::occluded(const RayBatch& rays, std::vector<char>& out,
                        const std::vector<char>& planes_only) const {
    const int n = rays.size();
    out.resize(std::size_t(n));
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int first = 0; first < n; first += RayBatch::kPacket) {
        const int lanes = std::min(RayBatch::kPacket, n - first);
        alignas(32) RTCRay8 r;
        alignas(32) int valid[RayBatch::kPacket];
        load_packet(rays, first, lanes, r, valid);
        int live = 0;
        for (int k = 0; k < lanes; ++k) {
            const std::size_t i = std::size_t(first + k);
            const bool plane = plane_blocks(rays.o[i], rays.d[i], rays.tmin[i], rays.tmax[i]);
            if (plane || planes_only[i]) {
                valid[k] = 0;
                out[i] = plane;
            } else {
                ++live;
            }
        }
        if (live) rtcOccluded8(valid, m_scene, &ctx, &r);
        for (int k = 0; k < lanes; ++k)
            if (valid[k]) out[std::size_t(first + k)] = r.tfar[k] < 0.0f;
    }
}

int Geometry::decoded_object(unsigned geom) const {
    // Every geometry was attached through EmbreeSink, which filled the table.
    if (geom >= m_geom_object.size() || m_geom_object[geom] < 0)
        throw std::logic_error("Geometry: hit on an Embree geometry no shape attached");
    return m_geom_object[geom];
}

// Planes: n.(o + t d) = offset, nearer than the hit found so far (or tmax).
bool Geometry::nearer_plane(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax,
                            bool found, Hit& hit) const {
    for (const PlaneF& p : m_planes) {
        const float nd = glm::dot(p.n, d);
        if (nd == 0.0f) continue;
        const float t = (p.offset - glm::dot(p.n, o)) / nd;
        const float best = found ? hit.t : tmax;
        if (t > tmin && t < best) {
            found = true;
            hit.t = t;
            hit.object = p.object;
            hit.prim = 0;
            hit.Ng = p.n;
        }
    }
    return found;
}

bool Geometry::plane_blocks(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax) const {
    for (const PlaneF& p : m_planes) {
        const float nd = glm::dot(p.n, d);
        if (nd == 0.0f) continue;
        const float t = (p.offset - glm::dot(p.n, o)) / nd;
        if (t > tmin && t < tmax) return true;
    }
    return false;
}

bool Geometry::intersect(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax, Hit& hit,
                         bool bounded) const {
    if (!bounded) {
        hit.o = o;
        hit.d = d;
        return nearer_plane(o, d, tmin, tmax, false, hit);
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    one_ray(o, d, tmin, tmax, rh);
    rtcIntersect1(m_scene, &ctx, &rh);
    hit.o = o;
    hit.d = d;
    return nearer_plane(o, d, tmin, tmax, took_hit(rh, hit), hit);
}

bool Geometry::occluded(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax) const {
    if (plane_blocks(o, d, tmin, tmax)) return true;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r{};
    r.org_x = o.x;
    r.org_y = o.y;
    r.org_z = o.z;
    r.dir_x = d.x;
    r.dir_y = d.y;
    r.dir_z = d.z;
    r.tnear = tmin;
    r.tfar = tmax;
    r.mask = 0xFFFFFFFFu;
    rtcOccluded1(m_scene, &ctx, &r);
    return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

}  // namespace specula
