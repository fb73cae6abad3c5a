// SPDX-License-Identifier: Apache-2.0
#include "renderer/geometry.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace specula {
namespace {

// Outward normals of a box's faces in the order the triangles are built below.
const glm::vec3 kBoxFaceNormals[6] = {{-1, 0, 0}, {1, 0, 0},  {0, -1, 0},
                                      {0, 1, 0},  {0, 0, -1}, {0, 0, 1}};
// Corner indices (bit 0: x max, bit 1: y max, bit 2: z max), two triangles per face.
const unsigned kBoxTris[12][3] = {{0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}, {0, 1, 5}, {0, 5, 4},
                                  {2, 6, 7}, {2, 7, 3}, {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}};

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

}  // namespace

Geometry::Geometry(const Scene& scene) {
    m_device = shared_device();
    m_scene = rtcNewScene(m_device);
    rtcSetSceneBuildQuality(m_scene, RTC_BUILD_QUALITY_HIGH);

    std::vector<glm::vec4> spheres;
    std::vector<glm::vec3> box_verts;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Shape& s = scene.objects[i].shape;
        if (const Sphere* sp = std::get_if<Sphere>(&s)) {
            spheres.emplace_back(glm::vec3(sp->center), float(sp->radius));
            m_sphere_objects.push_back(int(i));
            m_sphere_centers.emplace_back(sp->center);
            m_sphere_radii.push_back(float(sp->radius));
        } else if (const Plane* pl = std::get_if<Plane>(&s)) {
            m_planes.push_back({glm::vec3(pl->normal), float(pl->offset), int(i)});
        } else if (const Box* b = std::get_if<Box>(&s)) {
            for (int c = 0; c < 8; ++c)
                box_verts.emplace_back(c & 1 ? b->max.x : b->min.x, c & 2 ? b->max.y : b->min.y,
                                       c & 4 ? b->max.z : b->min.z);
            m_box_objects.push_back(int(i));
        }
    }
    if (!spheres.empty()) {
        RTCGeometry g = rtcNewGeometry(m_device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* buf = static_cast<glm::vec4*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(glm::vec4), spheres.size()));
        std::copy(spheres.begin(), spheres.end(), buf);
        rtcCommitGeometry(g);
        m_sphere_geom = rtcAttachGeometry(m_scene, g);
        rtcReleaseGeometry(g);
    }
    if (!box_verts.empty()) {
        const std::size_t nbox = m_box_objects.size();
        RTCGeometry g = rtcNewGeometry(m_device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), box_verts.size()));
        for (std::size_t k = 0; k < box_verts.size(); ++k)
            for (int a = 0; a < 3; ++a)
                v[3 * k + a] = box_verts[k][a];
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 12 * nbox));
        for (std::size_t b = 0; b < nbox; ++b)
            for (int t = 0; t < 12; ++t)
                for (int c = 0; c < 3; ++c)
                    idx[3 * (12 * b + t) + c] = unsigned(8 * b) + kBoxTris[t][c];
        rtcCommitGeometry(g);
        m_box_geom = rtcAttachGeometry(m_scene, g);
        rtcReleaseGeometry(g);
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
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        found = true;
        hit.t = rh.ray.tfar;
        if (rh.hit.geomID == m_sphere_geom) {
            const unsigned p = rh.hit.primID;
            hit.object = m_sphere_objects[p];
            // From the hit point, not Embree's Ng: unit length by construction of the sphere.
            hit.Ng = (o + hit.t * d - m_sphere_centers[p]) / m_sphere_radii[p];
            hit.Ng = glm::normalize(hit.Ng);
        } else if (rh.hit.geomID == m_box_geom) {
            hit.object = m_box_objects[rh.hit.primID / 12];
            hit.Ng = kBoxFaceNormals[(rh.hit.primID % 12) / 2];
        } else {
            // Each Embree geometry kind must be decoded above; reaching here is a build bug.
            throw std::logic_error("Geometry: hit on an unknown Embree geometry");
        }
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
