// SPDX-License-Identifier: Apache-2.0
// The visibility baseline: the render's camera rays and the shadow rays of their hits through
// Embree alone, with no shading, so that the benchmark can say how far the whole tracer is
// from the cost of its visibility queries.
#include <atomic>
#include <chrono>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/flush_denormals.h"
#include "renderer/prepared_scene.h"
#include "renderer/render.h"
#include "renderer/tiles.h"

namespace specula {

void trace_visibility(const Scene& scene, const RenderOptions& opts, bool packets,
                      RenderStats& stats, const Registry& reg) {
    const PreparedScene prep(scene, opts, reg);
    const CompiledScene& compiled = prep.compiled;
    const Geometry& geo = prep.geo;
    const CameraFrame& cam = prep.cam;
    const RayTolerances& tol = prep.tol;
    const glm::vec3 origin(cam.origin);
    const int tiles_x = tiles_across(scene.width), tiles_y = tiles_across(scene.height);
    std::atomic<std::uint64_t> camera_rays{0}, shadow_rays{0};
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint32_t seed = render_seed_mix(opts.seed);
    auto body = [&](const TileBlock& r) {
        const FlushDenormals ftz;
        RayBatch rays, shadow;
        HitBatch hits;
        std::vector<char> blocked;
        std::uint64_t n_camera = 0, n_shadow = 0;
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
                n_camera += std::uint64_t(rays.size());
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
                shadow.clear();
                for (int i = 0; i < rays.size(); ++i) {
                    if (!hits.found[std::size_t(i)]) continue;
                    const Hit& h = hits.hit[std::size_t(i)];
                    const glm::vec3 P = h.o + h.t * h.d;
                    const float err = hit_error(h.o, h.t, geo.error_scale(h.object));
                    const glm::vec3 Ng = glm::normalize(h.Ng);
                    const glm::vec3 N = glm::dot(Ng, h.d) > 0.0f ? -Ng : Ng;
                    for (const auto& light : compiled.lights) {
                        LightSample ls;
                        if (!light->casts_shadows() || !light->illuminate(P, ls) ||
                            !(glm::dot(N, ls.L) > kBacklightEpsilon))
                            continue;
                        for (int k = 0; k < light->shadow_ray_count(); ++k) {
                            const ShadowRay sr = light->shadow_ray(P, ls, k);
                            const Departure from =
                                RayTolerances::leave(P, Ng, err, sr.dir, tol.shadow);
                            shadow.push(from.o, sr.dir, from.tmin,
                                        tol.shadow_end(sr.distance, err));
                        }
                    }
                }
                n_shadow += std::uint64_t(shadow.size());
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
        camera_rays += n_camera;
        shadow_rays += n_shadow;
    };
    for_tiles(tiles_x, tiles_y, opts.threads, body);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.camera_rays = camera_rays;
    stats.shadow_rays = shadow_rays;
}

}  // namespace specula
