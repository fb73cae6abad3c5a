// SPDX-License-Identifier: Apache-2.0
#include "renderer/geometry.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "materials/error.h"
#include "materials/format.h"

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
        if (!shape->intersect(a->primID, o, d, RTCRayN_tnear(ray, a->N, i),
                              RTCRayN_tfar(ray, a->N, i), t, Ng))
            continue;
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
        if (shape->intersect(a->primID, o, d, RTCRayN_tnear(a->ray, a->N, i),
                             RTCRayN_tfar(a->ray, a->N, i), t, Ng))
            RTCRayN_tfar(a->ray, a->N, i) = -INFINITY;  // Embree's "occluded"
    }
}

}  // namespace

// Turns one shape's self-description into an Embree geometry (or an analytic plane) and
// records which object each new geometry ID belongs to.
// How far from the camera a triangle's corners may lie (see EmbreeSink::triangles).
constexpr float kMaxTriangleCoordinate = 1e12f;

class EmbreeSink final : public GeometrySink {
  public:
    EmbreeSink(Geometry& g, int object) : m_g(g), m_object(object) {}

    void spheres(const std::vector<glm::vec4>& cr) override {
        RTCGeometry geom = rtcNewGeometry(m_g.m_device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* buf = static_cast<glm::vec4*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(glm::vec4), cr.size()));
        std::copy(cr.begin(), cr.end(), buf);
        attach(geom);
    }
    void triangles(const std::vector<glm::vec3>& v, const std::vector<glm::uvec3>& idx) override {
        // Embree's triangle test (Moeller-Trumbore, in float) multiplies three coordinates;
        // past about 3e12 from the camera that overflows float, hits are lost, and a mirror
        // box of +-1e13 made Embree abort. Refused, with the reason, before Embree sees it.
        for (const glm::vec3& p : v)
            for (int a = 0; a < 3; ++a)
                if (!(std::abs(p[a]) <= kMaxTriangleCoordinate))
                    throw InputError(m_g.m_source + ": /objects/" + std::to_string(m_object) +
                                     ": a triangle corner lies " + format_number(std::abs(p[a])) +
                                     " from the camera along an axis; Embree intersects "
                                     "triangles in float with products of three coordinates, "
                                     "which overflow beyond 1e12 (expected within +-1e12 of "
                                     "the camera)");
        RTCGeometry geom = rtcNewGeometry(m_g.m_device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), v.size()));
        for (std::size_t k = 0; k < v.size(); ++k)
            for (int a = 0; a < 3; ++a)
                vb[3 * k + a] = v[k][a];
        auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), idx.size()));
        for (std::size_t k = 0; k < idx.size(); ++k)
            for (int a = 0; a < 3; ++a)
                ib[3 * k + a] = idx[k][a];
        attach(geom);
    }
    void user(unsigned count) override {
        RTCGeometry geom = rtcNewGeometry(m_g.m_device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(geom, count);
        rtcSetGeometryUserData(geom, const_cast<Shape*>(m_g.m_shapes[std::size_t(m_object)]));
        rtcSetGeometryBoundsFunction(geom, user_bounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, user_intersect);
        rtcSetGeometryOccludedFunction(geom, user_occluded);
        attach(geom);
    }
    void plane(const glm::vec3& n, float d) override { m_g.m_planes.push_back({n, d, m_object}); }

  private:
    void attach(RTCGeometry geom) {
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(m_g.m_scene, geom);
        rtcReleaseGeometry(geom);
        if (m_g.m_geom_object.size() <= id) m_g.m_geom_object.resize(id + 1, -1);
        m_g.m_geom_object[id] = m_object;
    }

    Geometry& m_g;
    int m_object;
};

Geometry::Geometry(const std::vector<const Shape*>& shapes, std::string source)
    : m_shapes(shapes), m_source(std::move(source)) {
    m_device = shared_device();
    m_scene = rtcNewScene(m_device);
    rtcSetSceneBuildQuality(m_scene, RTC_BUILD_QUALITY_HIGH);
    try {
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            EmbreeSink sink(*this, int(i));
            shapes[i]->attach(sink);
        }
    } catch (...) {
        rtcReleaseScene(m_scene);  // the destructor does not run when the constructor throws
        m_scene = nullptr;
        throw;
    }
    rtcCommitScene(m_scene);
    if (rtcGetDeviceError(m_device) != RTC_ERROR_NONE) {
        rtcReleaseScene(m_scene);  // the destructor does not run when the constructor throws
        m_scene = nullptr;
        throw std::runtime_error("Embree error while building the scene");
    }
}

Geometry::~Geometry() {
    if (m_scene) rtcReleaseScene(m_scene);
}

bool Geometry::intersect(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax,
                         Hit& hit) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = o.x;
    rh.ray.org_y = o.y;
    rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x;
    rh.ray.dir_y = d.y;
    rh.ray.dir_z = d.z;
    rh.ray.tnear = tmin;
    rh.ray.tfar = tmax;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_scene, &ctx, &rh);

    bool found = false;
    hit.o = o;
    hit.d = d;
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        // Every geometry was attached through EmbreeSink, which filled the table.
        if (rh.hit.geomID >= m_geom_object.size() || m_geom_object[rh.hit.geomID] < 0)
            throw std::logic_error("Geometry: hit on an Embree geometry no shape attached");
        found = true;
        hit.t = rh.ray.tfar;
        hit.object = m_geom_object[rh.hit.geomID];
        hit.prim = rh.hit.primID;
        hit.bary = {rh.hit.u, rh.hit.v};
        hit.Ng = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
    }
    // Planes: n.(o + t d) = offset.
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

bool Geometry::occluded(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax) const {
    for (const PlaneF& p : m_planes) {
        const float nd = glm::dot(p.n, d);
        if (nd == 0.0f) continue;
        const float t = (p.offset - glm::dot(p.n, o)) / nd;
        if (t > tmin && t < tmax) return true;
    }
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
