// SPDX-License-Identifier: Apache-2.0
// The visibility baseline: the render's rays through Embree alone, with no shading, so that the
// benchmark can say how far the whole tracer is from the cost of its visibility queries. The
// camera rays go in packets; from every hit, the shadow rays of the lights in front of it; and
// the ray tree the materials ask for (mirror, refracted, continued, totally reflected rays),
// followed one ray at a time, depth first, as the render follows it, through the same gates:
// max_trace_level, adc_bailout on the weights the material's coefficients give about the
// geometric normal, and each camera sample's budget. A shadow ray is one occlusion query, also
// where the render follows it through transparent blockers to filter it. Without the shadow
// rays it is the render's floor: the rays whose nearest hit any render of the scene must find.
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/flush_denormals.h"
#include "renderer/light_split.h"
#include "renderer/optics.h"
#include "renderer/prepared_scene.h"
#include "renderer/render.h"
#include "renderer/tiles.h"
#include "renderer/tracer.h"

namespace specula {

namespace {

struct Counts {
    std::uint64_t camera = 0, shadow = 0, secondary = 0;
};

// One tile's rays: its shadow rays gathered (traced in one call), and its secondary rays
// followed at once.
class TreeWalker {
  public:
    TreeWalker(const CompiledScene& sc, const Geometry& geo, const RayTolerances& tol,
               const RenderPlan& plan, VisibilityRays rays, Counts& n)
        : m_scene(sc),
          m_geo(geo),
          m_tol(tol),
          m_plan(plan),
          m_shadows(rays == VisibilityRays::All),
          m_secondaries(rays != VisibilityRays::Camera && (plan.reflection || plan.refraction)),
          m_n(n) {}

    RayBatch shadow;

    // A hit of a ray of `level` and `weight` inside `inside`: its shadow rays, then its own
    // secondary rays.
    void hit(const Hit& h, int level, float weight, const Interior& inside) {
        const glm::vec3 P = h.o + h.t * h.d;
        const float err = hit_error(h.o, h.t, m_geo.error_scale(h.object));
        const glm::vec3 Ng = glm::normalize(h.Ng);
        const bool front = glm::dot(Ng, h.d) < 0.0f;
        const glm::vec3 N = front ? Ng : -Ng;
        if (m_shadows) shadow_rays(P, Ng, N, err);
        if (m_secondaries) children(h, P, Ng, N, err, level, weight, inside);
    }

    // Sample `sample` of its pixel, whose samples share area lights over multiples of `base`.
    void start_sample(int sample, int base) {
        m_budget = kSecondaryBudget;
        m_sample = sample;
        m_base = base;
    }

  private:
    // From P, the rays of each shadow-casting light in front of it.
    void shadow_rays(const glm::vec3& P, const glm::vec3& Ng, const glm::vec3& N, float err) {
        for (const auto& light : m_scene.lights) {
            LightSample ls;
            if (!light->casts_shadows() || !light->illuminate(P, ls) ||
                !(glm::dot(N, ls.L) > kBacklightEpsilon))
                continue;
            // The rays of this sample's block of the light's grid, as the render traces them.
            const int all = light->shadow_ray_count();
            const std::vector<int>* block = m_splits.block(*light, all, m_base, m_sample).rays;
            const int count = block ? int(block->size()) : all;
            for (int q = 0; q < count; ++q) {
                const ShadowRay sr = light->shadow_ray(P, ls, block ? (*block)[std::size_t(q)] : q);
                const Departure from = RayTolerances::leave(P, Ng, err, sr.dir, m_tol.shadow);
                shadow.push(from.o, sr.dir, from.tmin, m_tol.shadow_end(sr.distance, err));
            }
        }
    }

    // The material's coefficients at the hit, about the geometric normal: its constant inputs
    // (a pattern's input counts as its compiled value), Fresnel's angle and index ratio.
    void children(const Hit& h, const glm::vec3& P, const glm::vec3& Ng, const glm::vec3& N,
                  float err, int level, float weight, const Interior& inside) {
        const CompiledMaterial& m =
            m_scene.materials[std::size_t(m_scene.object_material[std::size_t(h.object)])];
        const CompiledMaterial& top = m.top();
        if (!(m.reflects || m.transmits)) return;
        const bool entering = !inside.contains(h.object);
        const float n_here = inside.here(), n_beyond = inside.beyond(h.object, m.ior, entering);
        SurfacePoint sp{};
        sp.P = P;
        sp.Ng = Ng;
        sp.N = N;
        sp.V = -h.d;
        sp.object = h.object;
        sp.inputs = top.record.data();
        sp.base = glm::vec3(sp.inputs[0], sp.inputs[1], sp.inputs[2]);
        sp.eta = n_beyond / n_here;
        top.prepare(sp);
        if (m.conserves_energy) conserve_energy(m, sp);
        const bool transmits =
            m_plan.refraction && m.transmits &&
            std::min(1.0f, std::abs(grey(sp.transmission))) > m_scene.adc_bailout;
        const float eta = n_here / n_beyond;
        const bool same = std::abs(eta - 1.0f) < kSameIor;
        const bool total = transmits && !same && totally_reflects(h.d, facing(h.d, N), eta);
        const auto leave = [&](const glm::vec3& dir) {
            return RayTolerances::leave(P, Ng, err, dir, m_tol.hit);
        };
        if (m_plan.reflection && top.reflects && !total) {
            const glm::vec3 r = mirror_reflectivity(top, sp);
            if (max3(r) > 0.0f) {
                const float w = mirror_weight(top, sp, r);
                const glm::vec3 R = reflect_dir(h.d, N);
                secondary(leave(R), R, level + 1, weight * w, inside,
                          level + 1 > m_scene.max_trace_level);
            }
        }
        if (!transmits) return;
        const float w = weight * max3(glm::abs(sp.transmission));
        const Interior beyond = inside.crossed(h.object, m.ior, entering);
        if (same) {  // continued: no trace level used, but the level's gate passed
            secondary(leave(h.d), h.d, level, w, beyond, level >= m_scene.max_trace_level);
        } else if (total) {
            const glm::vec3 R = reflect_dir(h.d, N);
            secondary(leave(R), R, level + 1, w, inside, level + 1 > m_scene.max_trace_level);
        } else {
            glm::vec3 T;
            refract_dir(h.d, facing(h.d, N), eta, T);
            secondary(leave(T), T, level + 1, w, beyond, level + 1 > m_scene.max_trace_level);
        }
    }

    // The gates of Tracer::secondary and Tracer::admitted, then the ray.
    void secondary(const Departure& from, const glm::vec3& d, int level, float weight,
                   const Interior& inside, bool too_deep) {
        if (too_deep || weight < m_scene.adc_bailout || !(weight <= kMaxPathWeight) ||
            m_budget == 0)
            return;
        --m_budget;
        ++m_n.secondary;
        Hit h;
        if (m_geo.intersect(from.o, d, from.tmin, std::numeric_limits<float>::infinity(), h))
            hit(h, level, weight, inside);
    }

    const CompiledScene& m_scene;
    const Geometry& m_geo;
    const RayTolerances& m_tol;
    const RenderPlan& m_plan;
    const bool m_shadows, m_secondaries;  // which rays besides the camera's
    Counts& m_n;
    std::uint32_t m_budget = kSecondaryBudget;
    int m_sample = 0, m_base = 1;  // start_sample
    LightSplits m_splits;          // how area lights share their rays
};

}  // namespace

void trace_visibility(const Scene& scene, const RenderOptions& opts, bool packets,
                      RenderStats& stats, const Registry& reg, VisibilityRays which) {
    const RenderPlan plan = make_plan(scene, reg, opts.specialize);
    const PreparedScene prep(scene, opts, reg);
    const CompiledScene& compiled = prep.compiled;
    const Geometry& geo = prep.geo;
    const CameraFrame& cam = prep.cam;
    const RayTolerances& tol = prep.tol;
    const glm::vec3 origin(cam.origin);
    // The solids around the camera (render space has it at the origin), as the render's.
    Interior at_camera{};
    for (std::size_t i = 0; i < compiled.shapes.size(); ++i)
        if (compiled.shapes[i]->inside(glm::dvec3(0.0)))
            at_camera = at_camera.crossed(
                int(i), compiled.materials[std::size_t(compiled.object_material[i])].ior, true);
    const int tiles_x = tiles_across(scene.width), tiles_y = tiles_across(scene.height);
    std::atomic<std::uint64_t> camera_rays{0}, shadow_rays{0}, secondary_rays{0};
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint32_t seed = render_seed_mix(opts.seed);
    const int light_base = opts.area_light_rays == AreaLightRays::Full ? 1 : opts.spp;
    auto body = [&](const TileBlock& r) {
        const FlushDenormals ftz;
        RayBatch rays;
        HitBatch hits;
        std::vector<char> blocked;
        Counts n;
        TreeWalker walk(compiled, geo, tol, plan, which, n);
        for (int ty = r.row_begin; ty < r.row_end; ++ty)
            for (int tx = r.col_begin; tx < r.col_end; ++tx) {
                rays.clear();
                const auto [x0, x1, y0, y1] = tile_pixels(tx, ty, scene.width, scene.height);
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x)
                        for (int k = 0; k < opts.spp; ++k) {
                            const glm::vec2 s = sample_position(
                                k, opts.spp, std::uint32_t(y) * scene.width + x, seed);
                            rays.push(origin,
                                      glm::vec3(glm::normalize(camera_ray(
                                          cam, x + s.x, y + s.y, scene.width, scene.height))),
                                      tol.hit, std::numeric_limits<float>::infinity());
                        }
                n.camera += std::uint64_t(rays.size());
                hits.hit.resize(std::size_t(rays.size()));
                hits.found.resize(std::size_t(rays.size()));
                if (packets) {
                    geo.intersect(rays, hits);
                } else {
                    for (int i = 0; i < rays.size(); ++i) {
                        const std::size_t j = std::size_t(i);
                        hits.found[j] = geo.intersect(rays.o[j], rays.d[j], rays.tmin[j],
                                                      rays.tmax[j], hits.hit[j]);
                    }
                }
                walk.shadow.clear();
                for (int i = 0; i < rays.size(); ++i) {
                    if (!hits.found[std::size_t(i)]) continue;
                    walk.start_sample(i % opts.spp, light_base);
                    walk.hit(hits.hit[std::size_t(i)], 1, 1.0f, at_camera);
                }
                const RayBatch& shadow = walk.shadow;
                n.shadow += std::uint64_t(shadow.size());
                if (packets) {
                    geo.occluded(shadow, blocked);
                } else {
                    blocked.resize(std::size_t(shadow.size()));
                    for (int i = 0; i < shadow.size(); ++i) {
                        const std::size_t j = std::size_t(i);
                        blocked[j] =
                            geo.occluded(shadow.o[j], shadow.d[j], shadow.tmin[j], shadow.tmax[j]);
                    }
                }
            }
        camera_rays += n.camera;
        shadow_rays += n.shadow;
        secondary_rays += n.secondary;
    };
    for_tiles(tiles_x, tiles_y, opts.threads, body);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.camera_rays = camera_rays;
    stats.shadow_rays = shadow_rays;
    stats.secondary_rays = secondary_rays;
}

}  // namespace specula
