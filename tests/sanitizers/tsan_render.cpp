// SPDX-License-Identifier: Apache-2.0
// The renderer under ThreadSanitizer (the build-tsan tree of `./dev.sh test`): each scene given
// is rendered on several threads, twice, through one texture cache per render as `specula
// render` does (textures read, converted and filtered lazily by whichever thread asks first).
// TSan aborts on a data race; the two renders must also agree bit for bit and be finite.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <tbb/global_control.h>

#include "imaging/color.h"
#include "imaging/texture_cache.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s THREADS SCENE.json...\n", argv[0]);
        return 2;
    }
    try {
        const int threads = std::atoi(argv[1]);
        // TBB caps its workers at the cores less one; lift the cap, so that a two-core machine
        // also runs the render on `threads` threads, each stealing tiles from the others.
        const tbb::global_control workers(tbb::global_control::max_allowed_parallelism,
                                          std::size_t(threads));
        const specula::ColorManager cm =
            specula::ColorManager::from_environment(SPECULA_DEFAULT_OCIO_CONFIG);
        for (int i = 2; i < argc; ++i) {
            const specula::Scene scene = specula::load_scene_file(argv[i]);
            specula::Image first;
            for (int run = 0; run < 2; ++run) {
                specula::TextureCache textures(cm);
                specula::RenderOptions o;
                o.threads = threads;
                o.textures = &textures;
                specula::RenderStats stats;
                specula::Image img = specula::render(scene, o, &stats);
                for (float v : img.rgb)
                    if (!std::isfinite(v)) {
                        std::fprintf(stderr, "%s: a pixel is %g\n", argv[i], double(v));
                        return 1;
                    }
                if (run == 0) {
                    first = std::move(img);
                } else if (img.rgb != first.rgb) {
                    std::fprintf(stderr, "%s: two renders on %d threads differ\n", argv[i],
                                 threads);
                    return 1;
                }
                std::printf("%s: %dx%d on %d threads, %.2f s, %llu camera rays\n", argv[i],
                            scene.width, scene.height, threads, stats.seconds,
                            static_cast<unsigned long long>(stats.camera_rays));
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tsan_render: %s\n", e.what());
        return 1;
    }
    return 0;
}
