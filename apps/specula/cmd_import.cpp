// SPDX-License-Identifier: Apache-2.0
// `specula import FILE.inc|FILE.pov... -o OUT.json`: a POV-Ray scene as a Specula scene, or,
// for files without scene items, their material items as a Specula material library (a scene
// file holding materials only), each item by its name.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/specula/commands.h"
#include "imaging/atomic_file.h"
#include "imaging/error.h"
#include "importer/pov_parser.h"
#include "importer/pov_scene_to_specula.h"
#include "importer/pov_to_specula.h"
#include "sceneio/scene_json.h"
#include "validation/pov_default_maps.h"

namespace specula {

namespace {

// Writes what import made once Specula has read it back: a value POV-Ray accepts and Specula
// does not (a radius of 1e300) stops here, before anything is written.
void write_checked(const nlohmann::json& j, const std::string& path, const std::string& from) {
    const std::string text = j.dump(2) + "\n";
    try {
        load_scene_text(text, path);
    } catch (const InputError& e) {
        throw InputError(from + ": imported, it is not a scene Specula reads: " + e.what());
    }
    detail::write_text_atomic(path, text);
}

}  // namespace

void add_import_command(CLI::App& app, ImportArgs& a) {
    CLI::App* c = app.add_subcommand(
        "import",
        "Read POV-Ray files and write them as a Specula scene (files with a camera, lights or "
        "objects) or as a material library");
    c->add_option("files", a.files, "POV-Ray files (.inc, .pov)")->required();
    c->add_option("-o,--output", a.output, "Output library (JSON)")->required();
    c->add_option("--material", a.materials,
                  "Only these items (repeatable); default: every material item the files declare")
        ->allow_extra_args(false);
    c->add_option("-L,--library-path", a.library_path,
                  "Folders searched for #include (repeatable), before POV-Ray's include folder")
        ->allow_extra_args(false);
    c->add_option("--header", a.headers,
                  "Files read first, as POV-Ray's +HI (e.g. colors.inc, which stones1.inc "
                  "expects; repeatable)")
        ->allow_extra_args(false);
    c->add_option("--povray", a.povray,
                  "POV-Ray binary that built-in colour maps (pigment { wood }) are measured "
                  "from (default: $SPECULA_POVRAY, then PATH)");
    c->add_option("--width", a.width, "A scene's image width, POV-Ray's +W (image_width)")
        ->check(CLI::Range(1, 16384));
    c->add_option("--height", a.height, "A scene's image height, POV-Ray's +H (image_height)")
        ->check(CLI::Range(1, 16384));
    c->add_flag("--skip-unsupported", a.skip_unsupported,
                "Write the items import supports and list the others, instead of stopping");
}

int run_import(const ImportArgs& a) {
    namespace fs = std::filesystem;
    using nlohmann::json;
    if (fs::path(a.output).extension() != ".json")
        throw InputError(a.output + ": expected an output name ending in .json");
    if (const std::string why = detail::unwritable_reason(a.output); !why.empty())
        throw InputError(a.output + ": cannot write the library: " + why);
    pov::ParseOptions opts;
    opts.include_path = a.library_path;
    opts.image_width = a.width;
    opts.image_height = a.height;
    if (const std::string dir = pov::povray_include_dir(); !dir.empty())
        opts.include_path.push_back(dir);
    pov::Parser parser(opts);
    // A header as an #include from the working folder, so that the search path applies.
    for (const std::string& h : a.headers)
        parser.parse_text("#include \"" + h + "\"\n", "--header " + h);
    std::set<std::string> own;  // the files named, as the parser names them
    for (const std::string& f : a.files) {
        parser.parse_file(f);
        own.insert(f);
    }
    PovrayOptions pov;
    pov.binary = a.povray;
    const pov::DefaultMaps default_maps = povray_default_maps(pov);
    if (parser.scene().any()) {
        if (!a.materials.empty())
            throw InputError("--material: " + a.files.front() +
                             " is a scene (it has a camera, lights or objects); --material "
                             "picks items of a material library");
        pov::SceneImport si;
        si.width = a.width;
        si.height = a.height;
        si.default_maps = default_maps;
        std::vector<std::pair<std::string, std::string>> meshes;
        si.mesh_base = (fs::path(a.output).parent_path() / fs::path(a.output).stem()).string();
        si.files = &meshes;
        const json scene = pov::scene_to_specula(parser.scene(), si);
        // The meshes first, since the scene is checked by loading it; none stays on failure.
        std::vector<std::string> written;
        try {
            for (const auto& [path, text] : meshes) {
                if (std::find(a.files.begin(), a.files.end(), path) != a.files.end())
                    throw InputError(path +
                                     ": the mesh file import writes would replace an "
                                     "input; choose another -o");
                detail::write_text_atomic(path, text);
                written.push_back(path);
            }
            write_checked(scene, a.output, a.files.front());
        } catch (...) {
            std::error_code ec;
            for (const std::string& w : written)
                fs::remove(w, ec);
            throw;
        }
        std::printf("%s: a scene of %zu object%s, %zu light%s and %zu material%s\n",
                    a.output.c_str(), scene["objects"].size(),
                    scene["objects"].size() == 1 ? "" : "s", scene["lights"].size(),
                    scene["lights"].size() == 1 ? "" : "s", scene["materials"].size(),
                    scene["materials"].size() == 1 ? "" : "s");
        return kExitOk;
    }
    std::set<std::string> wanted(a.materials.begin(), a.materials.end());
    json materials = json::object();
    int items = 0;
    std::vector<std::string> skipped;
    const bool all = wanted.empty();
    for (const pov::Declared& d : parser.declared()) {
        const pov::Value& v = parser.globals().at(d.name);
        if (!pov::is_material_item(v)) continue;
        if (all ? !own.count(d.at.source->name) : !wanted.count(d.name)) continue;
        wanted.erase(d.name);
        try {
            for (const auto& [name, m] :
                 pov::to_specula(d.name, v, Registry::global(), default_maps))
                materials[name] = m;
            ++items;
        } catch (const pov::SyntaxError& e) {
            if (!a.skip_unsupported) throw;
            skipped.push_back(d.name + ": " + e.what());
        }
    }
    if (!a.materials.empty() && !wanted.empty())
        throw InputError("--material " + *wanted.begin() +
                         ": no such material item in the files read");
    write_checked({{"materials", materials}}, a.output, a.files.front());
    std::printf("%s: %d item%s as %zu Specula material%s\n", a.output.c_str(), items,
                items == 1 ? "" : "s", materials.size(), materials.size() == 1 ? "" : "s");
    for (const std::string& s : skipped)
        std::printf("skipped %s\n", s.c_str());
    return kExitOk;
}

}  // namespace specula
