// SPDX-License-Identifier: Apache-2.0
// Authoring in C++: build a scene with two materials, render it natively, export it for
// POV-Ray. Usage: author_scene OUT_DIR  (writes OUT_DIR/scene.exr and OUT_DIR/scene.pov)
#include <cstdio>
#include <fstream>
#include <string>

#include <specula/specula.h>

int main(int argc, char** argv) {
    using namespace specula;
    WorkerThreads workers;  // the render's threads end before the program does
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
        return 2;
    }
    const std::string out = argv[1];
    try {
        const Scene scene =
            SceneBuilder()
                .image(200, 150)
                .camera(looking_at({0, 1.5, 6}, {0, 0.8, 0}, 45))
                .point_light({3, 5, 4}, {1, 1, 1})
                .material("red", Material::phong().color({0.8, 0.15, 0.1}).ks(0.6).ns(60))
                .material("floor",
                          Material::lambert()
                              .color(bind("checker").colors({{0.8, 0.8, 0.8}, {0.2, 0.2, 0.3}}))
                              .kd(0.8))
                .sphere({0, 1, 0}, 1, "red")
                .place(Placement().scale({1.2, 0.8, 1}).rotate({0, 30, 0}))  // an ellipsoid
                .plane({0, 1, 0}, 0, "floor")
                .build();

        const Image img = render(scene, {.spp = 4});
        write_exr(out + "/scene.exr", img);
        std::ofstream(out + "/scene.pov") << export_povray(scene);
        std::printf("wrote %s/scene.exr and %s/scene.pov\n", out.c_str(), out.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "author_scene: %s\n", e.what());
        return 2;
    }
    return 0;
}
