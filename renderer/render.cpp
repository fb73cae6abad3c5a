// SPDX-License-Identifier: Apache-2.0
// render(): the scene prepared, the tile grid traced in parallel by one Tracer per worker, the
// pixels averaged over their samples, and the statistics of the run.
#include "renderer/render.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "imaging/error.h"
#include "imaging/texture.h"
#include "renderer/flush_denormals.h"
#include "renderer/image_memory.h"
#include "renderer/prepared_scene.h"
#include "renderer/scanline.h"
#include "renderer/tiles.h"
#include "renderer/tracer.h"

namespace specula {
namespace {

// The solids around the camera, as POV-Ray's initial interior list (render space has the
// camera at its origin).
Interior interior_at_camera(const CompiledScene& compiled) {
    Interior inside{};
    for (std::size_t i = 0; i < compiled.shapes.size(); ++i)
        if (compiled.shapes[i]->inside(glm::dvec3(0.0)))
            inside = inside.crossed(
                int(i), compiled.materials[std::size_t(compiled.object_material[i])].ior, true);
    return inside;
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& opts, RenderStats* stats,
             const Registry& reg) {
    if (opts.spp < 1 || opts.spp > 65536)
        throw InputError("--spp: expected an integer in [1, 65536], got " +
                         std::to_string(opts.spp));
    if (opts.threads < 0 || opts.threads > 1024)
        throw InputError("--threads: expected an integer in [0, 1024], got " +
                         std::to_string(opts.threads));
    check_image_fits(scene.source, scene.width, scene.height);
    if (opts.renderer == RendererKind::Scanline) {
        if (opts.precision == ShadingPrecision::Double)
            throw InputError(
                "--precision double: the ray tracer's shading reference; the "
                "scanline rasterizer shades in float only");
        return render_scanline(scene, opts, stats, reg);
    }
    const auto t0 = std::chrono::steady_clock::now();
    RenderPlan plan = make_plan(scene, reg, opts.specialize);
    if (opts.precision == ShadingPrecision::Double) {
        plan.double_shading = true;
        plan.log.push_back("local shading: in double, the reference (--precision double)");
    }
    const PreparedScene prep(scene, opts, reg);
    const RenderFrame& frame = prep.frame;
    const CompiledScene& compiled = prep.compiled;
    const Geometry& geo = prep.geo;
    const CameraFrame& cam = prep.cam;
    const glm::vec3 origin(cam.origin);
    const float camera_tmin = prep.tol.hit;

    const Interior camera_interior = interior_at_camera(compiled);
    const auto traced_from = std::chrono::steady_clock::now();

    // Every pixel is set by its tile below.
    Image img = Image::unfilled(scene.width, scene.height);
    const int tiles_x = tiles_across(scene.width), tiles_y = tiles_across(scene.height);
    std::atomic<int> tiles_done{0};
    std::atomic<std::uint64_t> camera_rays{0}, secondary_rays{0}, shadow_rays{0}, cut_rays{0},
        skipped_rays{0};

    auto body = [&](const TileBlock& r) {
        // Flush denormals: pow() of tiny bases would otherwise crawl, and Embree asks for it.
        const FlushDenormals ftz;
        RayCounters n;
        Tracer tracer(compiled, geo, plan, frame, prep.tol, n);
        const Interior& at_camera = camera_interior;
        RayBatch rays;
        std::vector<RayDifferential> rds;
        ScratchVector<glm::vec3> colour, sum;
        for (int ty = r.row_begin; ty < r.row_end; ++ty)
            for (int tx = r.col_begin; tx < r.col_end; ++tx) {
                const auto [x0, x1, y0, y1] = tile_pixels(tx, ty, scene.width, scene.height);
                const std::size_t pixels = std::size_t((x1 - x0) * (y1 - y0));
                sum.resize(pixels);
                colour.resize(pixels);
                // One batch per sample: the tile's camera rays, row by row.
                for (int k = 0; k < opts.spp; ++k) {
                    rays.resize(int(pixels));
                    rds.clear();
                    int ray = 0;
                    for (int y = y0; y < y1; ++y)
                        for (int x = x0; x < x1; ++x) {
                            const std::uint32_t pixel = std::uint32_t(y) * scene.width + x;
                            const glm::vec2 s = sample_position(k, opts.spp, pixel, opts.seed);
                            // The ray is built in double, as POV-Ray does, then handed over.
                            const glm::dvec3 dd =
                                camera_ray(cam, x + s.x, y + s.y, scene.width, scene.height);
                            rays.set(ray++, origin, glm::vec3(glm::normalize(dd)), camera_tmin,
                                     std::numeric_limits<float>::infinity());
                            if (plan.derivatives)
                                rds.push_back(camera_differential(
                                    glm::vec3(dd), glm::vec3(cam.right), glm::vec3(cam.up),
                                    scene.width, scene.height));
                        }
                    n.camera += pixels;
                    // The first sample lands in the sum itself: no zeroing, no adding.
                    tracer.trace_camera(rays, rds, at_camera, k ? colour.data() : sum.data());
                    if (k)
                        for (std::size_t i = 0; i < pixels; ++i)
                            sum[i] += colour[i];
                }
                std::size_t i = 0;
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x)
                        img.set(x, y, sum[i++] / float(opts.spp));
                const int done = ++tiles_done;
                if (opts.progress) opts.progress(done, tiles_x * tiles_y);
            }
        camera_rays += n.camera;
        secondary_rays += n.secondary;
        shadow_rays += n.shadow;
        cut_rays += n.cut;
        skipped_rays += n.skipped;
    };
    for_tiles(tiles_x, tiles_y, opts.threads, body);
    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stats->setup_seconds = std::chrono::duration<double>(traced_from - t0).count();
        stats->camera_rays = camera_rays;
        stats->shadow_rays = shadow_rays;
        stats->secondary_rays = secondary_rays;
        stats->cut_rays = cut_rays;
        stats->shadow_rays_skipped = skipped_rays;
        stats->plan = plan;
        if (opts.textures) {
            stats->textures = opts.textures->count();
            stats->texture_bytes = opts.textures->memory_bytes();
        }
    }
    return img;
}

}  // namespace specula
