// SPDX-License-Identifier: Apache-2.0
// `specula export SCENE.json -o OUT.pov`: a self-contained POV-Ray 3.7 scene.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "imaging/atomic_file.h"
#include "materials/error.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"

namespace specula {

void add_export_command(CLI::App& app, ExportArgs& a) {
    CLI::App* c = app.add_subcommand("export", "Export a scene as POV-Ray 3.7 SDL");
    c->add_option("scene", a.scene, "Scene file (JSON)")->required();
    c->add_option("-o,--output", a.output, "Output .pov file")->required();
}

int run_export(const ExportArgs& a) {
    const Scene scene = load_scene_file(a.scene);
    const std::string text = export_povray(scene);  // before touching the output
    detail::write_text_atomic(a.output, text);
    std::printf("%s: POV-Ray 3.7 scene (%dx%d); render with: povray +I%s +W%d +H%d +FE -D\n",
                a.output.c_str(), scene.width, scene.height, a.output.c_str(), scene.width,
                scene.height);
    return kExitOk;
}

}  // namespace specula
