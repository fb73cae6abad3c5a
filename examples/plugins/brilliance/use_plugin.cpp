// SPDX-License-Identifier: Apache-2.0
// A program using an external plugin: it loads the libraries of $SPECULA_PLUGIN_PATH (one
// call), authors a material with the plugin's term, renders it and exports it for POV-Ray.
// Usage: SPECULA_PLUGIN_PATH=<dir of libspecula_brilliance.so> use_plugin OUT_DIR
#include <cstdio>
#include <fstream>
#include <string>

#include <specula/specula.h>

int main(int argc, char** argv) {
    using namespace specula;
    WorkerThreads workers;
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
        return 2;
    }
    const std::string out = argv[1];
    try {
        for (const std::string& lib : Registry::global().load_environment_plugins())
            std::printf("loaded %s\n", lib.c_str());
        const Scene scene =
            SceneBuilder()
                .image(64, 48)
                .camera(looking_at({0, 0, 4}, {0, 0, 0}, 40))
                .point_light({2, 3, 4}, {1, 1, 1})
                .material("matte", Material::none()
                                       .color({0.8, 0.6, 0.2})
                                       .term("ambient", {{"ka", 0.1}})
                                       .term("brilliant_diffuse", {{"kd", 0.7}, {"brilliance", 3}}))
                .sphere({0, 0, 0}, 1, "matte")
                .build();
        write_png(out + "/plugin.png", render(scene));
        std::ofstream(out + "/plugin.pov") << export_povray(scene);
        std::printf("wrote %s/plugin.png and %s/plugin.pov\n", out.c_str(), out.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "use_plugin: %s\n", e.what());
        return 2;
    }
    return 0;
}
