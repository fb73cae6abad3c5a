// SPDX-License-Identifier: Apache-2.0
#include "renderer/render.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "materials/camera.h"
#include "materials/error.h"
#include "renderer/geometry.h"

namespace specula {
namespace {

constexpr int kTile = 16;

struct CompiledMaterial {
    glm::vec3 color;
    std::vector<std::unique_ptr<ShadingTerm>> terms;
};

// The scene bound to native plugin instances, built once per render.
struct Compiled {
    std::vector<CompiledMaterial> materials;
    std::vector<std::unique_ptr<Light>> lights;
    std::vector<int> object_material;
    glm::vec3 ambient_light, background;
};

Compiled compile(const Scene& scene, const Registry& reg) {
    Compiled c;
    for (const MaterialDesc& m : scene.materials) {
        CompiledMaterial cm{glm::vec3(m.color), {}};
        for (const PluginUse& t : m.terms) {
            const TermPlugin* p = reg.find_term(t.type);
            if (!p) throw InputError(scene.source + ": unknown term plugin '" + t.type + "'");
            cm.terms.push_back(p->create(t.params));
        }
        c.materials.push_back(std::move(cm));
    }
    for (const PluginUse& l : scene.lights) {
        const LightPlugin* p = reg.find_light(l.type);
        if (!p) throw InputError(scene.source + ": unknown light plugin '" + l.type + "'");
        c.lights.push_back(p->create(l.params));
    }
    for (const ObjectDesc& o : scene.objects)
        c.object_material.push_back(o.material);
    c.ambient_light = glm::vec3(scene.ambient_light);
    c.background = glm::vec3(scene.background);
    return c;
}

std::uint32_t hash32(std::uint32_t x) {  // a well-mixed integer hash (Wellons' lowbias32)
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

struct Counters {
    std::uint64_t camera = 0, shadow = 0;
};

glm::vec3 shade(const Compiled& c, const Geometry& geo, const RenderPlan& plan, const glm::vec3& o,
                const glm::vec3& d, Counters& n) {
    ++n.camera;
    Hit hit;
    if (!geo.intersect(o, d, kMinHitDistance, std::numeric_limits<float>::infinity(), hit))
        return c.background;
    const CompiledMaterial& m = c.materials[c.object_material[hit.object]];
    SurfacePoint sp;
    sp.P = o + hit.t * d;
    sp.V = -d;
    // Back faces shade like front faces: the normal turns towards the viewer (POVRAY.md 2.1).
    sp.N = glm::dot(hit.Ng, d) > 0.0f ? -hit.Ng : hit.Ng;
    sp.base = m.color;

    glm::vec3 result(0.0f);
    if (plan.ambient)
        for (const auto& t : m.terms)
            result += t->ambient(sp, c.ambient_light);
    if (!plan.direct) return result;
    for (const auto& light : c.lights) {
        LightSample ls;
        if (!light->illuminate(sp.P, ls)) continue;
        if (!(glm::dot(sp.N, ls.L) > kBacklightEpsilon)) continue;  // light behind the surface
        if (plan.shadows && light->casts_shadows()) {
            // Shadow rays start at the hit point itself, as POV-Ray's; the tolerance at both
            // ends keeps the surface and the light's own position from counting as blockers.
            float visible = 0.0f;
            const int count = light->shadow_ray_count();
            for (int k = 0; k < count; ++k) {
                const ShadowRay r = light->shadow_ray(sp.P, ls, k);
                ++n.shadow;
                if (!geo.occluded(sp.P, r.dir, kShadowTolerance, r.distance - kShadowTolerance))
                    visible += r.weight;
            }
            if (!(visible > 0.0f)) continue;
            ls.Il *= visible;
        }
        for (const auto& t : m.terms)
            result += t->direct(sp, ls);
    }
    return result;
}

}  // namespace

glm::vec2 sample_position(int k, int n, std::uint32_t pixel) {
    if (n <= 1) return {0.5f, 0.5f};
    // R2 sequence: the plastic constant's reciprocals give well-spread 2-D points.
    const double a1 = 0.7548776662466927, a2 = 0.5698402909980532;
    const std::uint32_t h = hash32(pixel);
    const double r1 = (h & 0xFFFF) / 65536.0, r2 = (h >> 16) / 65536.0;
    double x = 0.5 + a1 * (k + 1) + r1, y = 0.5 + a2 * (k + 1) + r2;
    return {float(x - std::floor(x)), float(y - std::floor(y))};
}

Image render(const Scene& scene, const RenderOptions& opts, RenderStats* stats,
             const Registry& reg) {
    if (opts.spp < 1 || opts.spp > 65536)
        throw InputError("--spp: expected an integer in [1, 65536], got " +
                         std::to_string(opts.spp));
    if (opts.threads < 0 || opts.threads > 1024)
        throw InputError("--threads: expected an integer in [0, 1024], got " +
                         std::to_string(opts.threads));
    const auto t0 = std::chrono::steady_clock::now();
    const RenderPlan plan = make_plan(scene, reg, opts.specialize);
    const Compiled compiled = compile(scene, reg);
    const Geometry geo(scene);
    const CameraFrame cam = camera_frame(scene.camera, scene.width, scene.height);
    const glm::vec3 origin(cam.origin);

    Image img(scene.width, scene.height);
    const int tiles_x = (scene.width + kTile - 1) / kTile,
              tiles_y = (scene.height + kTile - 1) / kTile;
    std::atomic<int> tiles_done{0};
    std::atomic<std::uint64_t> camera_rays{0}, shadow_rays{0};

    auto body = [&](const tbb::blocked_range2d<int>& r) {
        // Flush denormals: pow() of tiny bases would otherwise crawl, and Embree asks for it.
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
        Counters n;
        for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
            for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) {
                for (int y = ty * kTile; y < std::min(scene.height, (ty + 1) * kTile); ++y)
                    for (int x = tx * kTile; x < std::min(scene.width, (tx + 1) * kTile); ++x) {
                        const std::uint32_t pixel = std::uint32_t(y) * scene.width + x;
                        glm::vec3 sum(0.0f);
                        for (int k = 0; k < opts.spp; ++k) {
                            const glm::vec2 s = sample_position(k, opts.spp, pixel);
                            // The ray is built in double, as POV-Ray does, then handed over.
                            const glm::dvec3 dd =
                                camera_ray(cam, x + s.x, y + s.y, scene.width, scene.height);
                            const glm::vec3 d(glm::normalize(dd));
                            sum += shade(compiled, geo, plan, origin, d, n);
                        }
                        img.set(x, y, sum / float(opts.spp));
                    }
                const int done = ++tiles_done;
                if (opts.progress) opts.progress(done, tiles_x * tiles_y);
            }
        camera_rays += n.camera;
        shadow_rays += n.shadow;
    };
    const tbb::blocked_range2d<int> range(0, tiles_y, 1, 0, tiles_x, 1);
    if (opts.threads > 0) {
        tbb::task_arena arena(opts.threads);
        arena.execute([&] { tbb::parallel_for(range, body); });
    } else {
        tbb::parallel_for(range, body);
    }
    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stats->camera_rays = camera_rays;
        stats->shadow_rays = shadow_rays;
        stats->plan = plan;
    }
    return img;
}

}  // namespace specula
