// SPDX-License-Identifier: Apache-2.0
// Ray casting for the scene's shapes. Each object's shape describes itself through the
// GeometrySink (materials/model/shape.h); Embree holds the bounded ones, a short list the infinite
// planes. A decoder table indexed by Embree geometry ID leads from a hit back to its object,
// so no code here knows any particular shape. Queries are thread-safe after construction.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "materials/model/shape.h"
#include "renderer/scratch_vector.h"

namespace specula {

/// A hit: what the shape's decode reads (the ray, t, primitive, barycentrics, the structure's
/// normal), filled in place so that nothing is copied per hit, and the object it belongs to.
struct Hit : RayHit {
    int object = -1;  // index into Scene::objects
};

/// The smallest hit distance of any camera, reflected or transmitted ray: POV-Ray's
/// MIN_ISECT_DEPTH (docs/povray-semantics.md 0).
inline constexpr float kMinHitDistance = 1e-4f;
/// Shadow blockers closer than this to either end of a shadow ray are ignored, as POV-Ray's
/// SHADOW_TOLERANCE (docs/povray-semantics.md 4): it keeps a surface from shadowing itself.
inline constexpr float kShadowTolerance = 1e-3f;

/// Rays traced together (a tile's camera rays, the shadow rays of a batch of hits), as
/// arrays: Geometry hands them to Embree in 8-wide packets (`rtcIntersect8`, `rtcOccluded8`).
/// Each ray's answer is exactly the one the single-ray query gives (tests/renderer).
struct RayBatch {
    static constexpr int kPacket = 8;  // Embree's packet width used here (AVX2's 8 floats)
    ScratchVector<glm::vec3> o, d;
    ScratchVector<float> tmin, tmax;

    int size() const { return int(o.size()); }
    void clear() {
        o.clear();
        d.clear();
        tmin.clear();
        tmax.clear();
    }
    void push(const glm::vec3& origin, const glm::vec3& dir, float t0, float t1) {
        o.push_back(origin);
        d.push_back(dir);
        tmin.push_back(t0);
        tmax.push_back(t1);
    }
    /// Room for n rays, left unwritten: fill each with set(), then resize to those written.
    /// Inlined in each of the shadow paths, where a call per batch is measurable.
    [[gnu::always_inline]] void resize(int n) {
        o.resize(std::size_t(n));
        d.resize(std::size_t(n));
        tmin.resize(std::size_t(n));
        tmax.resize(std::size_t(n));
    }
    void set(int i, const glm::vec3& origin, const glm::vec3& dir, float t0, float t1) {
        const std::size_t j = std::size_t(i);
        o[j] = origin;
        d[j] = dir;
        tmin[j] = t0;
        tmax[j] = t1;
    }
};

/// One Embree packet's lanes from rays [first, first + n) of the batch; lanes past n are
/// switched off (valid 0).
template <class Packet>
void load_packet(const RayBatch& rays, int first, int n, Packet& p, int* valid) {
    for (int k = 0; k < RayBatch::kPacket; ++k) {
        const int i = first + std::min(k, n - 1);  // idle lanes repeat a live ray, unused
        valid[k] = k < n ? -1 : 0;
        p.org_x[k] = rays.o[std::size_t(i)].x;
        p.org_y[k] = rays.o[std::size_t(i)].y;
        p.org_z[k] = rays.o[std::size_t(i)].z;
        p.dir_x[k] = rays.d[std::size_t(i)].x;
        p.dir_y[k] = rays.d[std::size_t(i)].y;
        p.dir_z[k] = rays.d[std::size_t(i)].z;
        p.tnear[k] = rays.tmin[std::size_t(i)];
        p.tfar[k] = rays.tmax[std::size_t(i)];
        p.mask[k] = 0xFFFFFFFFu;
        p.time[k] = 0.0f;
        p.flags[k] = 0;
    }
}

/// The nearest hits of a RayBatch: hit[i] answers ray i, found[i] false when it escaped.
struct HitBatch {
    std::vector<Hit> hit;
    std::vector<char> found;
};

/// The surfaces one shadow ray crosses (Geometry::crossings): those of objects that may let
/// light through, in no particular order, and the nearest of an opaque one, where it stops.
struct Crossings {
    static constexpr int kMax = 64;  // see-through crossings kept; more: the caller steps
    std::vector<Hit> hits;
    Hit stop;
    bool stopped = false;
};

/// What Geometry::occluded_crossings keeps of the rays of a batch that cross only
/// see-through surfaces: ray i's hits[i * kPerRay, + count[i]), in no particular order, with
/// o and d unset. kCrossed is such a ray's answer; kBlocked one that met an opaque object or
/// more crossings than it keeps, which the caller asks again (Geometry::crossings).
struct CrossingBatch {
    static constexpr int kPerRay = 4;
    static constexpr char kBlocked = 1, kCrossed = 2;
    std::vector<unsigned char> count;
    std::vector<Hit> hits;
};

/// The segments from an apex to the convex hull of up to four ends (an area light's rays
/// from one point, to its rectangle), in double, as the proofs of Geometry take them. Not
/// `valid` when the ends are more than four, not finite, or one lies at the apex.
struct Pyramid {
    glm::dvec3 apex{0.0};
    glm::dvec3 end[4], edge[4], unit[4];  // the ends, end - apex, and that made unit length
    glm::dvec3 axis{0.0};                 // unit, towards the edges' sum
    double reach = 0.0;                   // the longest edge
    int count = 0;
    bool valid = false;
    Pyramid(const glm::vec3& from, const glm::vec3* ends, int count);
    /// The least height of an end over the plane through the apex of unit normal n: every
    /// ray is at least this long, and its ratio to `reach` bounds the sine of every ray's
    /// elevation over that plane from below (a linear height over a convex distance, both at
    /// their worst on an end).
    double least_height(const glm::dvec3& n) const {
        double h = INFINITY;
        for (int i = 0; i < count; ++i)
            h = std::min(h, glm::dot(n, edge[i]));
        return h;
    }
};

/// The surface a hit's shadow rays leave (Geometry::leaves_for_good): its object, outward
/// normal and the point's error bound, and the least distance any ray takes a hit at.
struct LeavingSurface {
    int object;
    glm::vec3 Ng;
    float err, tmin;
};

class Geometry {
  public:
    /// `shapes[i]` is object i's placed shape; they must outlive the Geometry.
    /// `source` names the scene file in the InputError of a shape the float kernels cannot
    /// intersect (triangles beyond 1e12 from the camera).
    explicit Geometry(const std::vector<const Shape*>& shapes, std::string source = "");
    ~Geometry();
    Geometry(const Geometry&) = delete;
    Geometry& operator=(const Geometry&) = delete;

    /// Nearest hit in (tmin, tmax); false when none. Sets hit.o and hit.d to the ray.
    /// `bounded` false asks the planes only (the caller has proven, by may_block, that no
    /// bounded shape is in the way).
    bool intersect(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax, Hit& hit,
                   bool bounded = true) const;
    /// In one search, every surface the ray meets in (tmin, tmax) up to the nearest of an
    /// object marked `opaque` (out.stop, when out.stopped). False when more than
    /// Crossings::kMax others lie before it (out then holds some of them). `bounded` as for
    /// intersect.
    bool crossings(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax,
                   const char* opaque, bool bounded, Crossings& out) const;
    /// `occluded` for every ray of the batch, through 8-wide packets, with what each ray
    /// crosses of the objects not marked `opaque` kept (`kept`) where that is all it meets:
    /// out[i] 0 (nothing in the way), CrossingBatch::kBlocked or kCrossed. `planes_only`:
    /// null, or per ray as for occluded.
    void occluded_crossings(const RayBatch& rays, std::vector<char>& out,
                            const std::vector<char>* planes_only, const char* opaque,
                            CrossingBatch& kept) const;
    /// Any hit in (tmin, tmax).
    bool occluded(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax) const;
    /// `intersect` for every ray of the batch, through 8-wide packets.
    void intersect(const RayBatch& rays, HitBatch& out) const;
    /// `occluded` for every ray of the batch, through 8-wide packets: out[i] for ray i.
    /// `bounded` false: the planes only, as for intersect.
    void occluded(const RayBatch& rays, std::vector<char>& out, bool bounded = true) const;
    /// The same with the planes only for each ray whose `planes_only[i]` is set (proven
    /// clear of every bounded shape, by may_block_from).
    void occluded(const RayBatch& rays, std::vector<char>& out,
                  const std::vector<char>& planes_only) const;
    /// False proves that no bounded shape meets any ray of the batch within its
    /// (tmin, tmax): the rays' far ends lie close together (a point light's shadow rays) and
    /// the cone from there over the rays' origins misses every shape's bounding sphere, with
    /// a margin far above float rounding. True when that cannot be shown.
    bool may_block(const RayBatch& rays) const;
    /// The same for every segment of the pyramid `p` (an area light's rays from one hit, to
    /// its rectangle): false proves that the pyramid meets no shape, each either outside the
    /// cone from the apex over the ends by its bounding sphere or separated from the pyramid
    /// by a plane, with may_block's margins. Object `passed_over` (the surface the rays leave,
    /// when leaves_for_good shows that they never meet it again) is not asked.
    bool may_block_from(const Pyramid& p, int passed_over = -1) const;
    /// Whether every ray from `from`'s point, the apex of `p`, towards its ends leaves the
    /// surface for good: its shape is convex, and each ray rises above the tangent plane by
    /// more than twice the point's error before it may take a hit.
    bool leaves_for_good(const LeavingSurface& from, const Pyramid& p) const;
    /// True proves that every segment of `p` meets, farther than `near` from the apex and
    /// within `far` of the segment's length, an object whose `opaque[object]` is set (null: any
    /// object), through the inside of a ball its shape holds (Shape::solid_ball), with margins
    /// far above float rounding: an area light's rays from a point in the umbra of a ball, or
    /// of a box.
    bool blocked_from(const Pyramid& p, float near, float far, const char* opaque) const;
    /// True proves that every segment of `p`, from a point of `from`'s own surface (the apex),
    /// goes into that object, a sphere, and meets its surface once more, farther than
    /// 2 kSkipReach from.tmin from the apex and more than twice the far end's tolerance (the
    /// larger of from.tmin and the reach's share kHitError plus from.err) from the end: a
    /// shadow ray from a glass sphere's far side crosses its own surface, once, on its way
    /// to an area light beyond.
    bool crosses_own_once(const LeavingSurface& from, const Pyramid& p) const;
    /// Whether a plane may meet a segment of `p`: false proves that every plane leaves the
    /// pyramid on one side, with a margin far above float rounding, or is object
    /// `passed_over` (as may_block_from).
    bool planes_may_block_from(const Pyramid& p, int passed_over = -1) const;
    /// The shape of object `i`.
    const Shape& shape(int i) const { return *m_shapes[std::size_t(i)]; }
    /// How large object `i`'s own float arithmetic is, in render units, beside the ray's:
    /// a sphere's radius, the longest edge of a triangle, a plane's distance from the camera,
    /// the bounding radius of a user shape. A hit's error grows with it (renderer/offsets.h).
    float error_scale(int i) const { return m_error_scale[std::size_t(i)]; }
    /// How far the shapes reach from the camera (render space's origin): the farthest point
    /// of any bounded shape's bounding sphere, and the nearest point of any plane.
    double extent() const { return m_extent; }

  private:
    friend class EmbreeSink;
    friend struct CrossingSearch;
    friend struct PacketCrossingSearch;
    int decoded_object(unsigned geom) const;
    // A single ray for Embree, no hit yet; the hit it found, into `hit` (false: none).
    // Inline: Geometry::intersect is on the hot path of every secondary ray.
    static void one_ray(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax,
                        RTCRayHit& rh) {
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
    }
    bool took_hit(const RTCRayHit& rh, Hit& hit) const {
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
        hit.t = rh.ray.tfar;
        hit.object = decoded_object(rh.hit.geomID);
        hit.prim = rh.hit.primID;
        hit.bary = {rh.hit.u, rh.hit.v};
        hit.Ng = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
        return true;
    }
    bool nearer_plane(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax, bool found,
                      Hit& hit) const;
    bool plane_blocks(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax) const;
    // Whether a bounded shape's ball may meet a segment within `spread` of the cone from A
    // around the unit `axis` (cos^2 of its half-angle `cos2_half`) no farther than `reach`
    // from A: may_block's last step.
    bool cone_meets_balls(const glm::dvec3& A, const glm::dvec3& axis, double cos2_half,
                          double reach, double spread) const;
    struct PlaneF {
        glm::vec3 n;
        float offset;
        int object;
    };
    RTCDevice m_device = nullptr;
    RTCScene m_scene = nullptr;
    std::vector<const Shape*> m_shapes;
    std::string m_source;
    std::vector<int> m_geom_object;    // Embree geometry ID -> object: the decoder table
    std::vector<float> m_error_scale;  // per object, error_scale()
    std::vector<PlaneF> m_planes;
    struct Ball {
        glm::dvec3 c;
        double r;
        Aabb box;  // the shape's bounds
        int object;
    };
    std::vector<Ball> m_balls;  // bounding spheres of the bounded shapes, for may_block
    struct Blocker {
        SolidBall ball;
        Aabb box;  // the shape's bounds: a point farther from it is outside the solid
        int object;
    };
    std::vector<Blocker> m_blockers;  // the shapes with a solid ball, for blocked_from
    std::vector<char> m_convex;       // per object, Shape::convex
    std::vector<SolidBall> m_solid;   // per object, Shape::solid_ball
    bool m_unbounded = false;         // a shape with no bounds that is not a plane
    double m_extent = 0.0;
};

}  // namespace specula
