// SPDX-License-Identifier: Apache-2.0
// `specula render SCENE.json -o OUT.exr|OUT.png`: the native renderer.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "apps/specula/progress.h"
#include "apps/specula/resources.h"
#include "apps/specula/usage.h"
#include "imaging/atomic_file.h"
#include "imaging/color.h"
#include "imaging/error.h"
#include "imaging/image_io.h"
#include "imaging/texture_cache.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "sceneio/scene_overrides.h"
#include "validation/pov_noise_table.h"

namespace specula {

void add_render_command(CLI::App& app, RenderArgs& a) {
    CLI::App* c = app.add_subcommand("render", "Render a scene natively");
    c->add_option("scene", a.scene, "Scene file (JSON, docs/scene-format.md)")->required();
    c->add_option("-o,--output", a.output,
                  "Output image: .exr = linear float OpenEXR, .png = sRGB preview (via OCIO)")
        ->required();
    c->add_option("--spp", a.spp, "Samples per pixel (1 = pixel centres, as POV-Ray)")
        ->check(integer_in(1, 65536));
    c->add_option("--error-target", a.error_target,
                  "Adaptive sampling: a first pass (each pixel's centre, or a net of --spp "
                  "samples), then rounds of more samples where they lower the estimated error "
                  "most, until the image's estimated RMSE "
                  "is at most this (linear RGB clamped to [0, 1], the unit of the benchmark's "
                  "RMSE; docs/sampling.md)")
        ->check(CLI::Range(0.0, 1.0));
    c->add_option("--max-spp", a.max_spp, "Adaptive sampling's cap on samples per pixel")
        ->check(integer_in(1, 65536));
    c->add_option("--seed", a.seed,
                  "Seed of the pixels' sample patterns above 1 spp: the same seed, the same "
                  "image; another, independent samples (1 spp: pixel centres whatever the seed)")
        ->capture_default_str();
    c->add_option("--area-light-rays", a.area_light_rays,
                  "Above 1 spp: shared, a pixel's samples share each area light's N1 x N2 "
                  "shadow rays, each tracing its block of them (the same image in the limit, "
                  "for a fraction of the rays); full, every sample traces them all "
                  "(docs/sampling.md)")
        ->check(CLI::IsMember({"shared", "full"}))
        ->capture_default_str();
    c->add_option("--threads", a.threads, "Worker threads (0 = all cores)")
        ->check(integer_in(0, 1024));
    c->add_flag("--no-specialize", a.no_specialize,
                "Run every render stage even if the scene does not need it");
    c->add_flag("--plan", a.show_plan, "Print the render plan (what runs, what is skipped)");
    c->add_option("--renderer", a.renderer,
                  "raytrace, or scanline: a rasterizer with a z-buffer (meshes only, "
                  "local model, docs/meshes.md)")
        ->check(CLI::IsMember({"raytrace", "scanline"}));
    c->add_option("--visibility-baseline", a.visibility,
                  "Instead of rendering, trace the render's rays (camera, shadow, reflected and "
                  "refracted) through Embree alone, no shading (the hot path's limit): single "
                  "rays or 8-wide packets")
        ->check(CLI::IsMember({"single", "packets"}));
    c->add_option("--visibility-rays", a.visibility_rays,
                  "Which rays the visibility baseline traces: all, unshadowed (camera and "
                  "secondary rays: the floor no render of the scene can go below) or camera")
        ->check(CLI::IsMember({"all", "unshadowed", "camera"}))
        ->needs("--visibility-baseline")
        ->capture_default_str();
    c->add_option("--precision", a.precision,
                  "Local shading in float (the renderer's) or double: the reference float's "
                  "error is measured against, the same hits and shadows (docs/precision.md)")
        ->check(CLI::IsMember({"float", "double"}));
    c->add_flag("--perspective-correct", a.perspective_correct,
                "Scanline: interpolate over w (perspective-correct) instead of in screen space");
    c->add_option("--exr-compression", a.exr_compression,
                  "EXR compression (OpenImageIO's names): lossless none, rle, zips, zip, piz "
                  "(zip:N, zips:N: deflate level N, 1 fastest to 9 smallest); pxr24 (lossless "
                  "for half only); lossy b44, b44a, dwaa, dwab")
        ->capture_default_str();
    c->add_option("--pixel-type", a.pixel_type, "EXR pixels: float, or half (as POV-Ray's +FE)")
        ->check(CLI::IsMember({"float", "half"}))
        ->capture_default_str();
    c->add_option("--set", a.sets,
                  "POINTER=VALUE: replace one value of the scene before loading it, e.g. "
                  "--set /lights/0/samples1=8 --set /image/width=320 (repeatable; VALUE is "
                  "JSON, or else a string)");
}

namespace {

// The process's CPU time: on a loaded machine a render's wall time says little, the CPU its
// threads used does (TBB's idle workers add a little).
double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace

int run_render(const RenderArgs& a) {
    const std::string ext = std::filesystem::path(a.output).extension().string();
    if (ext != ".exr" && ext != ".png")
        throw InputError(a.output + ": expected an output name ending in .exr or .png");
    if (const std::string why = detail::unwritable_reason(a.output); !why.empty())
        throw InputError(a.output + ": cannot write image: " + why);
    std::vector<SceneOverride> sets;
    for (const std::string& t : a.sets)
        sets.push_back(parse_override(t, "--set"));
    const Scene scene = sets.empty() ? load_scene_file(a.scene)
                                     : load_scene_text(scene_text_with(a.scene, sets), a.scene);

    // One colour config for the textures (each file read and converted once) and the preview,
    // loaded only when one of them needs it: a scene without image textures rendered to EXR
    // never loads OCIO or OIIO (imaging/module_api.h), and starts in milliseconds.
    LazyTextureCache textures([] { return ColorManager::from_environment(default_ocio_config()); });
    if (ext == ".png") textures.colors();  // a bad config is reported before rendering
    // POV-Ray's noise table, for scenes whose patterns read POV-Ray's noise: from the cache,
    // else measured from the installed POV-Ray, on the first such pattern only.
    PovrayNoiseSource pov_noise;
    RenderOptions opts;
    opts.textures = &textures;
    opts.pov_noise = &pov_noise;
    opts.spp = a.spp;
    opts.threads = a.threads;
    opts.error_target = a.error_target;
    opts.max_spp = a.max_spp;
    opts.seed = a.seed;
    opts.area_light_rays =
        a.area_light_rays == "full" ? AreaLightRays::Full : AreaLightRays::Shared;
    opts.specialize = !a.no_specialize;
    opts.renderer = a.renderer == "scanline" ? RendererKind::Scanline : RendererKind::RayTrace;
    opts.perspective_correct = a.perspective_correct;
    opts.precision = a.precision == "double" ? ShadingPrecision::Double : ShadingPrecision::Float;
    const ExrCodec compression = parse_exr_compression(a.exr_compression, "--exr-compression");
    const ExrPixel pixel = a.pixel_type == "half" ? ExrPixel::Half : ExrPixel::Float;
    if (!a.visibility.empty()) {
        RenderStats vs;
        const double cpu0 = cpu_seconds();
        const VisibilityRays rays = a.visibility_rays == "camera"       ? VisibilityRays::Camera
                                    : a.visibility_rays == "unshadowed" ? VisibilityRays::Unshadowed
                                                                        : VisibilityRays::All;
        trace_visibility(scene, opts, a.visibility == "packets", vs, Registry::global(), rays);
        std::printf(
            "visibility baseline (%s rays, %s): %.4g s (%.3f s CPU), %llu camera rays, %llu "
            "shadow rays, %llu secondary rays\n",
            a.visibility.c_str(), a.visibility_rays.c_str(), vs.seconds, cpu_seconds() - cpu0,
            (unsigned long long)vs.camera_rays, (unsigned long long)vs.shadow_rays,
            (unsigned long long)vs.secondary_rays);
        return kExitOk;
    }
    Progress progress("render: tiles");
    opts.progress = [&](int done, int total) { progress.update(done, total); };
    RenderStats stats;
    const double cpu0 = cpu_seconds();
    Image img = render(scene, opts, &stats);
    const double cpu = cpu_seconds() - cpu0;
    progress.finish();

    const auto w0 = std::chrono::steady_clock::now();
    if (ext == ".exr") {
        write_exr(a.output, img, pixel, "lin_rec709", compression);
    } else {
        write_png8(a.output, textures.colors().to_display(img));
    }
    const double write_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    if (a.show_plan) {
        for (const std::string& line : stats.plan.log)
            std::printf("%s\n", line.c_str());
        std::printf(
            "shadow rays answered without Embree: %llu proven clear of every bounded shape, "
            "%llu proven blocked by an opaque one\n",
            (unsigned long long)stats.shadow_rays_skipped,
            (unsigned long long)stats.shadow_rays_blocked);
    }
    // The set-up (compile, BVH) is stated apart: the benchmark compares the tracing after it
    // with POV-Ray's trace time, which excludes its parse and bounding. Four significant
    // digits, not milliseconds: a small render's tracing is the difference of the two, and
    // "0.005 s; set-up 0.004 s" left it 1 ms give or take a rounding.
    // Adaptive sampling states its mean samples per pixel where a fixed count stands, so that
    // the benchmark reads the line of either alike.
    const double pixels = double(scene.width) * double(scene.height);
    char spp[32];
    if (a.error_target > 0)
        std::snprintf(spp, sizeof spp, "%.4g", double(stats.samples) / pixels);
    else
        std::snprintf(spp, sizeof spp, "%d", a.spp);
    std::printf(
        "%s: %dx%d, %s spp, %.4g s (%.3f s CPU; set-up %.4g s), %llu camera rays, %llu shadow "
        "rays, %llu secondary rays\n",
        a.output.c_str(), scene.width, scene.height, spp, stats.seconds, cpu, stats.setup_seconds,
        (unsigned long long)stats.camera_rays, (unsigned long long)stats.shadow_rays,
        (unsigned long long)stats.secondary_rays);
    if (a.error_target > 0)
        std::printf(
            "adaptive: error target %g, max %d spp: %llu samples, %.3f per pixel, estimated "
            "RMSE %.3g, %llu pixels at max spp above the target\n",
            a.error_target, a.max_spp, (unsigned long long)stats.samples,
            double(stats.samples) / pixels, stats.estimated_rmse,
            (unsigned long long)stats.pixels_at_max);
    // On a line of its own: the summary line's format is what the benchmark parses.
    if (ext == ".exr")
        std::printf("%s: written in %.4g s (%s, %s)\n", a.output.c_str(), write_s,
                    exr_compression_name(compression).c_str(), a.pixel_type.c_str());
    if (stats.cut_rays)
        std::fprintf(stderr,
                     "specula: warning: %llu reflected or transmitted rays were not traced: a "
                     "camera sample spawned more than 1024, or a path amplified light more than "
                     "1e6-fold (lower max_trace_level, raise adc_bailout, or keep transparent "
                     "colours <= 1)\n",
                     (unsigned long long)stats.cut_rays);
    if (stats.triangles || stats.triangles_skipped)
        std::printf("scanline: %llu triangles drawn, %llu skipped (a vertex behind the camera)\n",
                    (unsigned long long)stats.triangles,
                    (unsigned long long)stats.triangles_skipped);
    if (stats.textures)
        std::printf("textures: %zu file%s, %.2f MiB of texels and filters\n", stats.textures,
                    stats.textures == 1 ? "" : "s", double(stats.texture_bytes) / (1 << 20));
    return kExitOk;
}

}  // namespace specula
