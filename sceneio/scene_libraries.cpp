// SPDX-License-Identifier: Apache-2.0
#include "sceneio/scene_libraries.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "imaging/error.h"
#include "imaging/input_file.h"
#include "materials/params/format.h"
#include "sceneio/json_document.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string scene_too_large(const std::string& source, std::uintmax_t size) {
    return source + ": " + (size ? std::to_string(size) + " bytes" : std::string("too large")) +
           ": a scene file may hold at most " + std::to_string(kMaxSceneFileBytes) +
           " bytes (64 MiB); meshes belong in OBJ files, images in image files";
}

namespace {

// The names a scene's objects and facet sets shade with.
void used_names(const json& root, std::vector<std::string>& out) {
    if (!root.contains("objects") || !root["objects"].is_array()) return;
    for (const json& o : root["objects"]) {
        if (!o.is_object()) continue;
        if (o.contains("material") && o["material"].is_string()) out.push_back(o["material"]);
        if (!o.contains("facets") || !o["facets"].is_array()) continue;
        for (const json& f : o["facets"])
            if (f.is_object() && f.contains("material") && f["material"].is_string())
                out.push_back(f["material"]);
    }
}

void layer_names(const json& material, std::vector<std::string>& out) {
    if (!material.is_object() || !material.contains("layers") || !material["layers"].is_array())
        return;
    for (const json& l : material["layers"])
        if (l.is_string()) out.push_back(l);
}

}  // namespace

std::string read_scene_json_text(const std::string& path, const std::string& what) {
    check_input_file(path, what, UINTMAX_MAX);  // the size: below, in its own words
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;  // what the open failed with: missing, a folder, no permission
        throw InputError(path + ": cannot open " + what + ": " +
                         (err ? std::strerror(err) : "unreadable"));
    }
    // Read at most one byte past the limit, so neither a huge file nor an endless one
    // (/dev/zero, a FIFO) is ever held whole.
    std::string text;
    char chunk[1 << 16];
    while (text.size() <= kMaxSceneFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
        text.append(chunk, std::size_t(in.gcount()));
    if (text.size() > kMaxSceneFileBytes) {
        std::error_code ec;
        const auto size = fs::file_size(path, ec);
        throw InputError(scene_too_large(path, ec ? 0 : std::uintmax_t(size)));
    }
    return text;
}

std::vector<LibraryMaterial> library_materials(const json& root, const std::string& source) {
    if (!root.is_object() || !root.contains("libraries")) return {};
    const json& libs = root["libraries"];
    const auto fail = [&](const std::string& ptr, const std::string& what) {
        throw InputError(source + ": " + ptr + ": " + what);
    };
    if (!libs.is_array()) fail("/libraries", "expected an array of library file names");
    if (libs.size() > 256) fail("/libraries", "at most 256 libraries");
    // Each library's materials, in the order named; a file named twice is read once.
    std::vector<std::pair<std::string, json>> files;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < libs.size(); ++i) {
        const std::string ptr = "/libraries/" + std::to_string(i);
        if (!libs[i].is_string() || libs[i].get<std::string>().empty())
            fail(ptr, "expected the name of a library file (a string)");
        const std::string name = libs[i];
        const std::string path =
            fs::path(name).is_absolute()
                ? name
                : (fs::path(source).parent_path() / name).lexically_normal().string();
        if (!seen.insert(path).second) continue;
        const json lib = parse_json_document(read_scene_json_text(path, "material library"), path);
        if (!lib.is_object() || !lib.contains("materials") || !lib["materials"].is_object())
            throw InputError(path + ": expected a material library: an object with \"materials\"");
        for (const auto& [k, v] : lib.items())
            if (k != "materials" && k != "description")
                throw InputError(path + ": /" + k +
                                 ": a material library holds \"materials\" (and a "
                                 "\"description\") only");
        files.emplace_back(path, lib["materials"]);
    }
    const json own = root.contains("materials") && root["materials"].is_object() ? root["materials"]
                                                                                 : json::object();
    std::vector<std::string> wanted;
    used_names(root, wanted);
    for (const auto& [name, m] : own.items())
        layer_names(m, wanted);
    std::vector<LibraryMaterial> out;
    std::set<std::string> done;
    while (!wanted.empty()) {
        const std::string name = wanted.back();
        wanted.pop_back();
        if (own.contains(name) || !done.insert(name).second) continue;
        const LibraryMaterial* found = nullptr;
        LibraryMaterial m;
        for (const auto& [path, mats] : files) {
            if (!mats.contains(name)) continue;
            if (found)
                fail("/libraries", "material \"" + printable(name) + "\" is in both " +
                                       found->file + " and " + path +
                                       "; the scene cannot tell which it means");
            m = {name, mats[name], path};
            found = &m;
        }
        if (!found) continue;
        layer_names(m.body, wanted);
        out.push_back(std::move(m));
    }
    return out;
}

}  // namespace specula
