// SPDX-License-Identifier: Apache-2.0
// `specula export SCENE.json -o OUT.pov`: a self-contained POV-Ray 3.7 scene.
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "imaging/atomic_file.h"
#include "imaging/color.h"
#include "imaging/error.h"
#include "imaging/texture_cache.h"
#include "renderer/environment.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"
#include "validation/pov_bakes.h"

namespace specula {

void add_export_command(CLI::App& app, ExportArgs& a) {
    CLI::App* c = app.add_subcommand("export", "Export a scene as POV-Ray 3.7 SDL");
    c->add_option("scene", a.scene, "Scene file (JSON)")->required();
    c->add_option("-o,--output", a.output, "Output .pov file")->required();
}

namespace {

// A path as one shell word, quoted only when it needs to be, so the printed command pastes.
std::string shell_word(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-./+,:=") == std::string::npos)
        return s;
    std::string out = "'";
    for (char c : s)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

int run_export(const ExportArgs& a) {
    namespace fs = std::filesystem;
    if (a.output.empty()) throw InputError("-o: expected the name of a .pov file, got \"\"");
    // SDL written into x.png or scene.json would overwrite an image or the scene itself.
    if (fs::path(a.output).extension() != ".pov")
        throw InputError(a.output + ": expected an output name ending in .pov (POV-Ray SDL)");
    const Scene scene = load_scene_file(a.scene);
    const fs::path dir = fs::absolute(a.output).parent_path();
    const PovExport pov = export_povray_to(scene, dir.string());  // before touching the output
    // The output never replaces an input: the scene or an image it names.
    std::error_code ec;
    if (fs::equivalent(a.output, a.scene, ec))
        throw InputError(a.output + ": the output is the scene file itself; give another -o");
    for (const PovImageFile& im : pov.images)
        if (fs::equivalent(a.output, im.file, ec))
            throw InputError(a.output + ": the output is the scene's image " + im.file +
                             "; give another -o");
    // Textures POV-Ray cannot decode as they are: their linear copies first, so the .pov never
    // names a file that is missing.
    if (!pov.bakes.empty() || !pov.images.empty()) {
        TextureCache cache(ColorManager::from_environment(SPECULA_DEFAULT_OCIO_CONFIG));
        check_pov_images(cache, pov.images, pov.bakes);
        if (scene.environment) check_cube_cross(*scene.environment, cache);
        write_pov_bakes(cache, pov.bakes);
        for (const PovTextureBake& b : pov.bakes)
            std::printf("%s: linear copy of %s (%s) for POV-Ray\n", b.target.c_str(),
                        b.source.c_str(), b.colorspace.c_str());
    }
    detail::write_text_atomic(a.output, pov.text);
    std::printf("%s: POV-Ray 3.7 scene (%dx%d); render with: %s\n", a.output.c_str(), scene.width,
                scene.height, povray_command(shell_word(a.output), scene).c_str());
    return kExitOk;
}

}  // namespace specula
