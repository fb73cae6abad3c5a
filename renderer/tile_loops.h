// SPDX-License-Identifier: Apache-2.0
// The render's two tile loops over the prepared scene: a fixed number of samples in every
// pixel, or adaptive sampling to an error target (renderer/adaptive.h). Both trace one batch
// of camera rays per sample index over a tile's pixels, so a pixel's value depends on its own
// samples alone: the same on any thread count, and the same in a batch of any size
// (Tracer::trace_camera).
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "imaging/image.h"
#include "renderer/differentials.h"
#include "renderer/prepared_scene.h"
#include "renderer/render.h"
#include "renderer/tracer.h"

namespace specula {

// The rays of every worker, added up as each one finishes.
struct WorkerTotals {
    std::atomic<std::uint64_t> camera{0}, secondary{0}, shadow{0}, cut{0}, skipped{0}, blocked{0};
};

// What every tile shares: the scene, the plan, the camera, the options and the totals.
struct TileContext {
    const PreparedScene& prep;
    const RenderPlan& plan;
    const RenderOptions& opts;
    const Interior& at_camera;
    // The sample count sample_position() places samples for (renderer/sampler.h): the fixed
    // count, or adaptive sampling's cap.
    int position_count;
    WorkerTotals& totals;
    // The count every pixel's samples come in multiples of, over which they share an area
    // light's shadow rays (renderer/light_split.h): the fixed count or adaptive sampling's
    // first pass, 1 when every sample traces every ray.
    int light_base = 1;
};

// One worker's tracer and scratch, for the tiles of one block; its ray counts join the totals
// when it ends.
class SPECULA_RENDERER_INTERNAL TileWorker {
  public:
    explicit TileWorker(const TileContext& ctx);
    ~TileWorker();
    TileWorker(const TileWorker&) = delete;
    TileWorker& operator=(const TileWorker&) = delete;

    // Traces sample k of every pixel of tile t, row by row, into out (or, if null, into the
    // worker's own buffer); returns where the colours are.
    const glm::vec3* trace(int k, const TilePixels& t, glm::vec3* out = nullptr);
    // The same for `count` pixels given by image index (y * width + x); with `centre`, one
    // ray through each pixel's centre tracing every area light's every ray.
    const glm::vec3* trace(int k, const std::uint32_t* pixels, int count, bool centre = false);
    // Scratch of n colours for a caller's per-tile sums, kept from tile to tile.
    glm::vec3* sums(std::size_t n) {
        m_sum.resize(n);
        return m_sum.data();
    }

  private:
    // Fills the camera ray of sample k for pixels 0..count-1, where pixel(j, x, y) gives the
    // j-th pixel's coordinates and returns its index, then traces them into out.
    template <class Pixel>
    const glm::vec3* trace_pixels(int k, int count, Pixel pixel, glm::vec3* out,
                                  bool centre = false);

    const TileContext& m_ctx;
    std::uint32_t m_seed;  // render_seed_mix of the render's seed (renderer/sampler.h)
    RayCounters m_count;
    Tracer m_tracer;
    RayBatch m_rays;
    std::vector<RayDifferential> m_rds;
    ScratchVector<glm::vec3> m_colour, m_sum;
};

// Every pixel of `img` at ctx.opts.spp samples.
SPECULA_RENDERER_INTERNAL void render_fixed(const TileContext& ctx, Image& img);

// Every pixel of `img` adaptively: a first pass (each pixel's centre, or a net of several
// samples), then rounds where the estimate is above
// ctx.opts.error_target (renderer/adaptive.h). Fills the adaptive figures of `stats`.
SPECULA_RENDERER_INTERNAL void render_adaptive(const TileContext& ctx, Image& img,
                                               RenderStats* stats);

}  // namespace specula
