// SPDX-License-Identifier: Apache-2.0
// The native renderer: TBB over 8x8 tiles, each tile's camera and shadow rays traced in 8-wide
// Embree packets and its hits shaded in a batch (its reflected and refracted hits one batch per
// depth of its ray tree), float shading, deterministic output for a given scene and sample
// count (sample positions depend only on pixel, sample index and seed: renderer/sampler.h);
// with an error target, adaptive (renderer/adaptive.h).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>

#include <glm/vec2.hpp>

#include "imaging/image.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "renderer/plan.h"
#include "renderer/sampler.h"

namespace specula {

class PovNoiseSource;
class TextureSource;

/// The ray tracer, or the scanline rasterizer (meshes only, renderer/scanline.h).
enum class RendererKind { RayTrace, Scanline };

/// The precision of the local shading: float (the renderer's), or double, the reference of
/// docs/architecture.md "Precision" (docs/precision.md): every term and light evaluated in double from
/// the same hits, inputs and shadow visibility, so that the two images differ by float's
/// shading error alone. Rays, hits and patterns are float (Embree's) in both.
enum class ShadingPrecision { Float, Double };

/// How the samples of a pixel trace an area light's N1 x N2 shadow rays (docs/sampling.md).
/// Shared: a pixel's samples come in multiples of its first count (the fixed spp, or adaptive
/// sampling's first pass), and each traces its own block of the grid, so that the pixel still
/// sums every ray of it (renderer/light_split.h). Full: every sample traces them all. The
/// two are the same at 1 spp, and converge to the same image.
enum class AreaLightRays { Shared, Full };

struct RenderOptions {
    int spp = 1;      // samples per pixel; 1 = one ray through the pixel centre, like POV-Ray
    int threads = 0;  // 0 = all cores
    bool specialize = true;  // false: run every stage whatever the scene needs
    /// Where image textures come from (a TextureCache, imaging/texture_cache.h, reads each file
    /// once); required by scenes with image patterns, which otherwise stop with a message.
    TextureSource* textures = nullptr;
    /// Called now and then from worker threads with (tiles done, tiles total).
    std::function<void(int, int)> progress;
    /// Last, so that positional initialisers of the members above keep their meaning.
    RendererKind renderer = RendererKind::RayTrace;
    /// Scanline only: interpolate attributes over w (perspective-correct) instead of the
    /// classic screen-space interpolation, to measure the difference between the two.
    bool perspective_correct = false;
    /// Ray tracer only: double is the shading reference (slower; `specula render --precision`).
    ShadingPrecision precision = ShadingPrecision::Float;
    /// Where POV-Ray's noise comes from (its table measured from the installed POV-Ray,
    /// validation/pov_noise_table.h); required by scenes whose patterns read it, which
    /// otherwise stop with a message.
    PovNoiseSource* pov_noise = nullptr;
    /// Adaptive sampling when > 0: a first pass of each pixel's centre (spp 1) or of a net of
    /// `spp` samples, then rounds that give the pixels short of their best count (a first net
    /// of 4, or twice their samples) more, until the image's estimated RMSE is at or below
    /// this target or every pixel left has max_spp (renderer/adaptive.h defines the estimate). Its unit is the benchmark's
    /// RMSE: linear RGB, per channel.
    double error_target = 0;
    int max_spp = 256;  // adaptive sampling's cap, in [1, 65536]
    /// Seeds the pixels' sample patterns (renderer/sampler.h): the same seed, the same image;
    /// another seed, samples independent of it, so that a reference shares none with the
    /// images it judges. No effect at 1 spp (pixel centres).
    std::uint32_t seed = 0;
    AreaLightRays area_light_rays = AreaLightRays::Shared;
};

struct RenderStats {
    double seconds = 0;
    /// Of seconds, the set-up before the first ray: the plan, the scene moved to the camera and
    /// compiled, Embree's BVH built (POV-Ray counts its equivalent as parse and bounding time,
    /// not trace time). 0 for the scanline rasterizer.
    double setup_seconds = 0;
    std::uint64_t camera_rays = 0, shadow_rays = 0, secondary_rays = 0;
    /// Secondary rays not traced because a camera sample had used up its budget (1024 rays)
    /// or a path's weight passed 1e6 (renderer/tracer.h); 0 for every suite scene.
    std::uint64_t cut_rays = 0;
    /// Of shadow_rays, those answered without Embree: a tile's shadow rays towards a light
    /// whose cone meets no bounded shape (Geometry::may_block) test the planes only, and so do
    /// an area light's rays from a hit whose pyramid towards its rectangle meets none
    /// (Geometry::may_block_from), which are not even written when no plane can meet them
    /// either, nor those from a see-through sphere's surface that cross only that surface
    /// again (Geometry::crosses_own_once). Exact; 0 with specialisation off.
    std::uint64_t shadow_rays_skipped = 0;
    /// Of shadow_rays, those known blocked without being traced: an area light's rays from a
    /// hit whose pyramid towards its rectangle passes through a ball inside an opaque object
    /// (Geometry::blocked_from). Exact; 0 with specialisation off.
    std::uint64_t shadow_rays_blocked = 0;
    RenderPlan plan;
    std::size_t textures = 0;       // image files the render's texture cache read
    std::size_t texture_bytes = 0;  // their texels and filters (TextureCache::memory_bytes)
    /// The scanline rasterizer: triangles drawn, and skipped for a vertex behind the camera.
    std::uint64_t triangles = 0, triangles_skipped = 0;
    /// Camera samples taken (every pixel's, all rounds); samples / (width x height) is the
    /// mean per pixel.
    std::uint64_t samples = 0;
    /// Adaptive sampling only (else 0): the image's estimated RMSE, the root of the mean over
    /// pixels of each pixel's estimated squared standard error; and the pixels at max_spp
    /// whose own estimate is still above the target.
    double estimated_rmse = 0;
    std::uint64_t pixels_at_max = 0;
};

/// Renders `scene` into a scene-linear Rec.709 image. Throws InputError for bad options.
Image render(const Scene& scene, const RenderOptions& opts = {}, RenderStats* stats = nullptr,
             const Registry& reg = Registry::global());

/// Which of the render's rays the visibility baseline traces.
enum class VisibilityRays {
    All,         ///< camera, secondary and shadow rays: the render's whole ray tree
    Unshadowed,  ///< camera and secondary rays: those whose nearest hit every render must find
                 ///< (a shadow ray may be answered without Embree, docs/sampling.md)
    Camera,      ///< the camera rays alone
};

/// The visibility-only baseline: the camera rays `render` traces, the reflected, refracted
/// and continued rays of the ray tree their materials ask for (to max_trace_level, gated by
/// adc_bailout on the weights of the materials' constant coefficients about the geometric
/// normal, and by each sample's budget, one ray at a time as the render's), and from every hit
/// the shadow rays of each shadow-casting light in front of it (the geometric normal turned to
/// the viewer), through Embree alone with no shading; `rays` leaves out the shadow rays, or
/// everything but the camera rays. `packets`: camera and shadow rays 8-wide (`rtcIntersect8` /
/// `rtcOccluded8`, per 8x8 tile), else single rays. Fills seconds (the tracing alone, after
/// the scene is built) and the ray counts.
void trace_visibility(const Scene& scene, const RenderOptions& opts, bool packets,
                      RenderStats& stats, const Registry& reg = Registry::global(),
                      VisibilityRays rays = VisibilityRays::All);

}  // namespace specula
