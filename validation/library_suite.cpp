// SPDX-License-Identifier: Apache-2.0
#include "validation/library_suite.h"

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "imaging/atomic_file.h"
#include "imaging/error.h"
#include "importer/pov_parser.h"
#include "importer/pov_to_specula.h"
#include "validation/pov_default_maps.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// The probe: a sphere and a box over a checker floor, one light, a sky-coloured background to
// reflect, 160x120; the same in both renderers (POV-Ray's z mirrored, the objects placed by a
// translate after the texture so that patterns move with them, as in Specula). Both stand a
// little above the floor: a transparent solid's face lying in the floor's plane leaves to each
// renderer which of two coincident surfaces a ray meets.
json probe_scene(json materials, const std::string& item) {
    materials["probe_floor"] = {
        {"color", {{"pattern", "checker"}, {"map", {{0.9, 0.9, 0.9}, {0.2, 0.25, 0.3}}}}},
        {"ambient", {{"ka", {0.1, 0.1, 0.1}}}},
        {"lambert", {{"kd", 0.6}}}};
    return {
        {"image", {{"width", 160}, {"height", 120}}},
        {"camera", {{"location", {0, 2.2, 5.5}}, {"look_at", {0, 0.8, 0}}, {"angle", 45}}},
        {"background", {0.3, 0.4, 0.6}},
        {"lights", {{{"type", "point"}, {"position", {4, 7, 5}}}}},
        {"materials", materials},
        {"objects",
         {{{"type", "sphere"},
           {"radius", 0.9},
           {"material", item},
           {"transform", {{{"translate", {-1.0, 0.95, 0}}}}}},
          {{"type", "box"},
           {"min", {-0.6, 0, -0.6}},
           {"max", {0.6, 1.2, 0.6}},
           {"material", item},
           {"transform", {{{"translate", {1.2, 0.05, -0.2}}}}}},
          {{"type", "plane"}, {"normal", {0, 1, 0}}, {"offset", 0}, {"material", "probe_floor"}}}}};
}

std::string probe_pov(const std::vector<std::string>& includes, const std::string& use) {
    std::string s =
        "// The library probe, by hand in POV-Ray's terms: the item from its own file.\n"
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n";
    for (const std::string& f : includes)
        s += "#include \"" + f + "\"\n";
    s += "camera { location <0, 2.2, -5.5> look_at <0, 0.8, 0> right x * 160 / 120 angle 45 }\n"
         "background { rgb <0.3, 0.4, 0.6> }\n"
         "light_source { <4, 7, -5> color rgb 1 }\n"
         "sphere { 0, 0.9 " +
         use + " translate <-1, 0.95, 0> }\n" + "box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> " + use +
         " translate <1.2, 0.05, 0.2> }\n"
         "plane { y, 0 texture { pigment { checker rgb 0.9 rgb <0.2, 0.25, 0.3> }"
         " finish { ambient 0.1 diffuse 0.6 } } }\n";
    return s;
}

bool has_crand(const pov::Value& v) {
    const auto layers = [](const pov::Texture& t) {
        for (const pov::TextureLayer& l : t.layers)
            if (l.finish && l.finish->crand != 0) return true;
        return false;
    };
    if (const auto* t = std::get_if<pov::Texture>(&v)) return layers(*t);
    if (const auto* m = std::get_if<pov::Material>(&v)) return m->texture && layers(*m->texture);
    if (const auto* f = std::get_if<pov::Finish>(&v)) return f->crand != 0;
    return false;
}

json thresholds(bool statistical) {
    const std::string why =
        " POV-Ray renders the item from its own include file; POV-Ray writes half floats, so "
        "ours is rounded to half first.";
    const json fixed = {{"max_mean_abs", 0.001},
                        {"max_frac_over_1_255", 0.001},
                        {"reason", "Deterministic scene at 1 spp; the suite's 1/1000 gate." + why}};
    const json stats = {{"max_mean_difference", 0.0025},
                        {"max_std_ratio_error", 0.02},
                        {"reason",
                         "The item has crand, which POV-Ray draws unseeded: judged on the image's "
                         "statistics, as finish_crand." +
                             why}};
    const json t = statistical ? stats : fixed;
    return {{"native_vs_povray", t}, {"native_vs_handwritten", t}};
}

// An item as POV-Ray uses it in the probe, and the value Specula imports for that use.
struct Use {
    std::string sdl;
    pov::Value value;
};

Use use_of(const std::string& name, const pov::Value& v) {
    if (std::holds_alternative<pov::Texture>(v)) return {"texture { " + name + " }", v};
    if (std::holds_alternative<pov::Material>(v)) return {"material { " + name + " }", v};
    if (const auto* p = std::get_if<pov::Pigment>(&v)) {
        pov::TextureLayer l;
        l.pigment = *p;
        return {"texture { pigment { " + name + " } }", pov::Texture{{l}}};
    }
    // A finish on a neutral grey, an interior behind a clear glass-like surface.
    pov::Pigment grey;
    grey.colour = {0.7, 0.7, 0.7, 0, 0};
    if (const auto* f = std::get_if<pov::Finish>(&v)) {
        pov::TextureLayer l;
        l.pigment = grey;
        l.finish = *f;
        return {"texture { pigment { rgb 0.7 } finish { " + name + " } }", pov::Texture{{l}}};
    }
    const auto& in = std::get<pov::Interior>(v);
    pov::TextureLayer l;
    l.pigment = pov::Pigment{};
    l.pigment->colour = {1, 1, 1, 0.9, 0};
    l.finish = pov::Finish{};
    l.finish->ambient = {0, 0, 0};
    l.finish->diffuse = 0.1;
    l.finish->phong = 0.5;
    l.finish->phong_size = 60;
    pov::Material m;
    m.texture = pov::Texture{{l}};
    m.interior = in;
    return {
        "material { texture { pigment { rgbf <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0.1 "
        "phong 0.5 phong_size 60 } } interior { " +
            name + " } }",
        m};
}

}  // namespace

LibrarySuite write_library_suite(const LibraryOptions& o, const std::string& suite_dir) {
    LibrarySuite out;
    std::set<std::string> only(o.only.begin(), o.only.end());
    const pov::DefaultMaps default_maps = povray_default_maps(o.povray);
    fs::create_directories(suite_dir);
    for (const std::string& file : o.files) {
        pov::ParseOptions po;
        po.include_path = o.library_path;
        if (const std::string dir = pov::povray_include_dir(); !dir.empty())
            po.include_path.push_back(dir);
        pov::Parser parser(po);
        std::vector<std::string> includes;
        for (const std::string& h : o.headers) {
            parser.parse_text("#include \"" + h + "\"\n", "--header " + h);
            includes.push_back(h);
        }
        // A bare name such as metals.inc is POV-Ray's own file when none is here.
        fs::path where = file;
        if (!fs::exists(where) && where.is_relative() && !pov::povray_include_dir().empty())
            where = fs::path(pov::povray_include_dir()) / file;
        const std::string path = fs::absolute(where).lexically_normal().string();
        parser.parse_file(path);
        includes.push_back(path);
        const std::string stem = fs::path(file).stem().string();
        for (const pov::Declared& d : parser.declared()) {
            const pov::Value& v = parser.globals().at(d.name);
            if (!pov::is_material_item(v) || d.at.source->name != path) continue;
            if (!only.empty() && !only.count(d.name)) continue;
            const Use use = use_of(d.name, v);
            json materials = json::object();
            try {
                for (const auto& [n, m] :
                     pov::to_specula(d.name, use.value, Registry::global(), default_maps))
                    materials[n] = m;
            } catch (const pov::SyntaxError& e) {
                out.skipped.push_back(stem + ": " + d.name + ": " + e.what());
                continue;
            }
            const fs::path dir = fs::path(suite_dir) / (stem + "-" + d.name);
            fs::create_directories(dir);
            detail::write_text_atomic((dir / "scene.json").string(),
                                      probe_scene(materials, d.name).dump(1) + "\n");
            detail::write_text_atomic((dir / "item.pov").string(), probe_pov(includes, use.sdl));
            const json c = {{"description", stem + ".inc's " + d.name +
                                                ", imported, against "
                                                "POV-Ray rendering it from " +
                                                fs::path(file).filename().string()},
                            {"scene", "scene.json"},
                            {"spp", 1},
                            {"handwritten_pov", "item.pov"},
                            {"thresholds", thresholds(has_crand(v))}};
            detail::write_text_atomic((dir / "case.json").string(), c.dump(1) + "\n");
            ++out.cases;
        }
    }
    return out;
}

}  // namespace specula
