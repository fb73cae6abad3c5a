// SPDX-License-Identifier: Apache-2.0
// Validating one material from a program, as `specula validate` does a case: the scene
// rendered natively, exported and rendered by POV-Ray, the two compared under the suite's
// 1/1000 gate. Usage: validate_material OUT_DIR  (POV-Ray's work folder is OUT_DIR/povray).
// Exit 0: the renderers agree; 1: they do not; 2: bad input or no POV-Ray.
#include <cstdio>
#include <string>

#include <specula/specula.h>

#include "validation/metrics.h"
#include "validation/povray_runner.h"

int main(int argc, char** argv) {
    using namespace specula;
    WorkerThreads workers;
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
        return 2;
    }
    try {
        const Scene scene = SceneBuilder()
                                .image(96, 72)
                                .camera(looking_at({0, 0.5, 4}, {0, 0, 0}, 40))
                                .point_light({3, 4, 5}, {1, 1, 1})
                                .material("gold", Material::lambert()
                                                      .color({0.9, 0.7, 0.2})
                                                      .term("phong", {{"ks", 0.6}, {"ns", 40}}))
                                .sphere({0, 0, 0}, 1, "gold")
                                .build();
        // POV-Ray writes half floats: the native image is rounded the same way first.
        const Image native = round_to_half(render(scene));
        const PovrayResult pov = PovrayRunner().render(
            export_povray(scene), scene.width, scene.height, std::string(argv[1]) + "/povray");
        if (!pov.ok) {
            std::fprintf(stderr, "validate_material: %s\n", pov.error.c_str());
            return 2;
        }
        const Metrics m = compare_images(native, pov.image, default_colors());
        const bool pass = m.mean_abs <= 1e-3 && m.frac_over_1_255 <= 1e-3;
        std::printf("gold: mean |native - POV-Ray| %.3g, share of pixels off by > 1/255 %.3g: %s\n",
                    m.mean_abs, m.frac_over_1_255, pass ? "pass" : "fail");
        return pass ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "validate_material: %s\n", e.what());
        return 2;
    }
}
