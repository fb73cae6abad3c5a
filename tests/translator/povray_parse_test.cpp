// SPDX-License-Identifier: Apache-2.0
// Every scene the loader accepts exports to SDL that POV-Ray parses without a warning, or is
// refused by the export with the reason (a feature POV-Ray cannot express: Schlick's Fresnel,
// the classic attenuation beyond one power of d, ...; docs/povray-mapping.md). Random scenes are
// drawn from the plugin schemas of the registry, so a new plugin is covered by declaring it: each
// use gets random values within its declared ranges (and their edges), material inputs are now and
// then bound to a random pattern. The scenes the loader or the export refuse are counted and
// skipped; the accepted ones are parsed and rendered at 1x1 by POV-Ray, many per process as the
// frames of an animation that includes one scene each.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include "fuzz/fuzz_outcome.h"

#include "imaging/color.h"
#include "imaging/error.h"
#include "imaging/texture_sample.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/params/params.h"
#include "sceneio/scene_json.h"
#include "support/allocatable_cap.h"
#include "support/shell.h"
#include "translator/povray_writer.h"
#include "validation/pov_bakes.h"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace specula {
namespace {

// Plugins the generator cannot give a valid use: the image pattern reads a file (its export is
// tested with real files in the suite and tests/cli).
const std::set<std::string> kNeedsAFile = {"image"};

class SceneDraw {
  public:
    explicit SceneDraw(std::uint32_t seed) : rng_(seed) {}

    json scene() {
        json s;
        s["image"] = {{"width", 8}, {"height", 6}};
        s["camera"] = {{"location", {0, 1, 7}}, {"look_at", {0, 0, 0}}, {"angle", 50}};
        if (chance(0.5)) s["ambient_light"] = colour_value(nullptr);
        if (chance(0.3)) s["background"] = colour_value(nullptr);
        if (chance(0.3)) s["max_trace_level"] = int(uniform(1, 12));
        if (chance(0.3)) s["adc_bailout"] = pick({0.0, 1.0 / 255, 0.1, 1.0});
        for (int i = 0, n = int(uniform(1, 3.99)); i < n; ++i)
            s["lights"].push_back(use(PluginKind::Light));
        for (int i = 0, n = chance(0.4) ? int(uniform(1, 2.99)) : 0; i < n; ++i)
            s["atmosphere"].push_back(use(PluginKind::Effect));
        const int materials = int(uniform(1, 3.99));
        for (int m = 0; m < materials; ++m)
            s["materials"]["m" + std::to_string(m)] = material();
        for (int i = 0, n = int(uniform(1, 3.99)); i < n; ++i) {
            json o = use(PluginKind::Shape);
            o["material"] = "m" + std::to_string(int(uniform(0, materials - 0.01)));
            if (chance(0.3)) o["transform"] = transform();
            s["objects"].push_back(o);
        }
        return s;
    }

    // The plugins a scene drawn last used (to check that every plugin was accepted somewhere).
    std::set<std::string> used;

  private:
    bool chance(double p) { return std::uniform_real_distribution<>(0, 1)(rng_) < p; }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
    template <class T>
    T pick(std::initializer_list<T> v) {
        return *(v.begin() + int(uniform(0, double(v.size()) - 1e-9)));
    }

    const PluginInfo& random_plugin(PluginKind kind) {
        std::vector<const PluginInfo*> all;
        for (const PluginInfo* p : Registry::global().list(kind))
            if (!kNeedsAFile.count(p->name)) all.push_back(p);
        const PluginInfo& p = *all[std::size_t(uniform(0, double(all.size()) - 1e-9))];
        used.insert(p.name);
        return p;
    }

    // A number within [min, max]: mostly a typical value, sometimes an edge of the range.
    double number_value(const ParamSpec& s) {
        const double lo = std::isfinite(s.min) ? s.min : -1e3;
        const double hi = std::isfinite(s.max) ? s.max : 1e3;
        double v;
        if (chance(0.15)) {
            v = chance(0.5) ? lo : hi;
        } else {
            const double a = std::max(lo, -10.0), b = std::min(hi, 10.0);
            v = a <= b ? uniform(a, b) : uniform(lo, hi);
        }
        if (s.min_exclusive && v <= s.min) v = s.min + std::max(1e-3, std::abs(s.min) * 1e-3);
        return v;
    }

    json colour_value(const ParamSpec* s) {
        const double hi = s && std::isfinite(s->max) ? s->max : 2.0;
        if (chance(0.1)) return json::array({0, 0, 0});
        return json::array({uniform(0, hi), uniform(0, hi), uniform(0, hi)});
    }

    json vector_value(const ParamSpec& s) {
        const double lo = std::isfinite(s.min) ? s.min + 1e-3 : -3;  // a bounded vector's floor
        json v = json::array({uniform(lo, 3), uniform(lo, 3), uniform(lo, 3)});
        if (s.nonzero_vector && chance(0.2)) v = json::array({0, 1, 0});  // axis-aligned
        return v;
    }

    json value(const ParamSpec& s, bool bindable) {
        switch (s.type) {
            case ParamType::Number:
                if (bindable && chance(0.2)) return binding(s);
                return number_value(s);
            case ParamType::Integer: {
                const double lo = std::isfinite(s.min) ? s.min : -5;
                const double hi = std::isfinite(s.max) ? std::min(s.max, lo + 12) : lo + 12;
                return int(std::floor(uniform(lo, hi + 0.999)));
            }
            case ParamType::Bool:
                return chance(0.5);
            case ParamType::Color:
                if (bindable && chance(0.2)) return binding(s);
                return colour_value(&s);
            case ParamType::Vector:
                return vector_value(s);
            case ParamType::String:
                return std::get<std::string>(s.default_value);
            case ParamType::Enum:
                return s.choices[std::size_t(uniform(0, double(s.choices.size()) - 1e-9))];
        }
        return nullptr;
    }

    // Random values for a random subset of the schema (the rest keep their defaults).
    void fill(json& o, const PluginInfo& p, bool bindable) {
        for (const ParamSpec& s : p.schema.specs())
            if (!s.is_path && chance(0.7)) o[s.name] = value(s, bindable);
    }

    json use(PluginKind kind) {
        const PluginInfo& p = random_plugin(kind);
        json o = {{"type", p.name}};
        fill(o, p, false);
        return o;
    }

    // A pattern feeding the input `s`: a map of valid values of that input.
    json binding(const ParamSpec& s) {
        const PluginInfo& p = random_plugin(PluginKind::Pattern);
        json b = {{"pattern", p.name}};
        fill(b, p, false);
        const auto output = [&]() -> json {
            return s.type == ParamType::Color ? colour_value(&s) : json(number_value(s));
        };
        if (p.pattern.style == MapStyle::List) {
            for (int i = 0; i < p.pattern.list_entries; ++i)
                b["map"].push_back(output());
        } else {
            double at = 0;
            for (int i = 0, n = int(uniform(1, 4.99)); i < n; ++i) {
                at = std::min(1.0, at + uniform(0, 0.5));
                b["map"].push_back(json::array({at, output()}));
            }
        }
        if (chance(0.5)) b["transform"] = transform();
        if (chance(0.2)) b["mapping"] = "uv";
        return b;
    }

    json material() {
        json m;
        if (chance(0.8)) {
            ParamSpec c;
            c.type = ParamType::Color;
            m["color"] = value(c, true);
        }
        if (chance(0.3)) m["ior"] = pick({1.0, 1.0001, 1.33, 1.5, 2.4, 10.0});
        for (int i = 0, n = int(uniform(0, 3.99)); i < n; ++i) {
            const PluginInfo& t = random_plugin(PluginKind::Term);
            json o = json::object();
            fill(o, t, true);
            m[t.name] = o;
        }
        return m;
    }

    json transform() {
        json t = json::array();
        for (int i = 0, n = int(uniform(1, 3.99)); i < n; ++i) {
            switch (int(uniform(0, 2.99))) {
                case 0:
                    t.push_back({{"scale", uniform(0.2, 3)}});
                    break;
                case 1:
                    t.push_back({{"rotate", {uniform(-180, 180), uniform(-180, 180), 0}}});
                    break;
                default:
                    t.push_back({{"translate", {uniform(-2, 2), uniform(-2, 2), 0}}});
            }
        }
        return t;
    }

    std::mt19937 rng_;
};

using testing::slurp;

std::string povray_binary() {
    if (const char* b = std::getenv("SPECULA_POVRAY"); b && *b) return b;
    return std::system("command -v povray > /dev/null 2>&1") == 0 ? "povray" : "";
}

// What POV-Ray said about one frame (one scene): "" when it parsed and rendered silently.
struct FrameLog {
    std::map<int, std::string> complaints;  // frame -> the lines with a warning or an error
    int last_frame = 0;                     // the last frame POV-Ray started
};

FrameLog read_frames(const std::string& log) {
    FrameLog f;
    static const std::regex frame_line(R"(^Rendering frame (\d+) of \d+)");
    static const std::regex complaint(R"((Warning|Error|error))");
    std::istringstream in(log);
    std::string line;
    int frame = 0;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_search(line, m, frame_line)) {
            frame = f.last_frame = std::stoi(m[1]);
        } else if (frame > 0 && std::regex_search(line, complaint) &&
                   line.find("Warning Stream") == std::string::npos &&
                   line.find("Error Stream") == std::string::npos &&
                   // POV-Ray's notice that a feature it supports is labelled experimental
                   // (backside diffuse), not a complaint about the scene.
                   line.find("uses the following experimental feature(s)") == std::string::npos) {
            f.complaints[frame] += line + "\n";
        }
    }
    return f;
}

// An export refusal without its place: "/materials/m1/phong/ns: x" -> "phong/ns: x", digits
// dropped, so that refusals of one kind count together.
std::string reason_kind(const std::string& message) {
    std::string m = std::regex_replace(message, std::regex(R"(^random\.json: )"), "");
    m = std::regex_replace(m, std::regex(R"(/(materials|objects|lights|atmosphere)/[^/: ]+)"), "");
    m = std::regex_replace(m, std::regex(R"([-0-9.e+]+[0-9])"), "N");
    return m.substr(0, 160);
}

// Runs POV-Ray over the scenes s1.pov..s<n>.pov in `dir` (as the frames of one animation);
// the complaints of each frame that did not parse and render silently.
std::map<int, std::string> povray_complaints(const std::string& povray, const fs::path& dir,
                                             int n) {
    std::ofstream(dir / "batch.pov")
        << "#version 3.7;\n#include concat(\"s\", str(frame_number, 0, 0), \".pov\")\n";
    // POV-Ray stops an animation at the first frame that fails to parse: start again after it.
    std::map<int, std::string> complaints;
    for (int first = 1; first <= n;) {
        const std::string cmd = "cd " + dir.string() + " && timeout 600 " + povray +
                                " -D +W1 +H1 +Ibatch.pov +Oframe.exr +FE +KFI1 +KFF" +
                                std::to_string(n) + " +SF" + std::to_string(first) +
                                " > log.txt 2>&1";
        const int rc = std::system(cmd.c_str());
        const FrameLog f = read_frames(slurp(dir / "log.txt"));
        for (const auto& [frame, lines] : f.complaints)
            complaints[frame] += lines;
        if (rc == 0 && f.last_frame == n) break;
        if (f.last_frame < first) {
            complaints[first] += "POV-Ray did not start this frame:\n" + slurp(dir / "log.txt");
            break;
        }
        complaints[f.last_frame] += rc == 0 ? "" : "(POV-Ray stopped at this frame)\n";
        first = f.last_frame + 1;
    }
    return complaints;
}

TEST(PovrayParse, EveryAcceptedRandomSceneParsesWithoutAWarning) {
    const std::string povray = povray_binary();
    if (povray.empty()) GTEST_SKIP() << "povray not installed";
    const std::uint32_t seed = std::getenv("SPECULA_PARSE_SEED")
                                   ? std::uint32_t(std::atol(std::getenv("SPECULA_PARSE_SEED")))
                                   : 20261216u;
    constexpr int kScenes = 400;  // enough for each of the ~40 patterns to appear 5 times
    const fs::path dir =
        fs::temp_directory_path() / ("specula_povray_parse_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);

    SceneDraw draw(seed);
    std::vector<std::string> scenes;  // the JSON of frame k + 1
    std::map<std::string, int> accepted_uses;
    int drawn = 0, refused_by_loader = 0, refused_by_export = 0;
    std::map<std::string, int> export_refusals;  // why the export refused, without the place
    while (int(scenes.size()) < kScenes && drawn < 30 * kScenes) {
        ++drawn;
        draw.used.clear();
        const std::string text = draw.scene().dump(1);
        std::string sdl;
        try {
            const Scene scene = load_scene_text(text, "random.json");
            try {
                sdl = export_povray(scene);
            } catch (const InputError& e) {
                ++refused_by_export;
                ++export_refusals[reason_kind(e.what())];
                continue;
            }
        } catch (const InputError&) {
            ++refused_by_loader;
            continue;
        }
        scenes.push_back(text);
        for (const std::string& p : draw.used)
            ++accepted_uses[p];
        std::ofstream(dir / ("s" + std::to_string(scenes.size()) + ".pov")) << sdl;
    }
    std::cout << "seed " << seed << ": " << drawn << " drawn, " << refused_by_loader
              << " refused by the loader, " << refused_by_export << " by the export, "
              << scenes.size() << " parsed by POV-Ray\n";
    for (const auto& [why, n] : export_refusals)
        std::cout << "  export refused " << n << ": " << why << "\n";
    ASSERT_EQ(int(scenes.size()), kScenes) << "too few random scenes are accepted";
    // The generator reaches every plugin: each is in accepted scenes several times.
    for (PluginKind k : kAllPluginKinds)
        for (const PluginInfo* p : Registry::global().list(k))
            if (!kNeedsAFile.count(p->name)) {
                EXPECT_GE(accepted_uses[p->name], 5) << p->name << " is rarely accepted";
            }

    const std::map<int, std::string> complaints = povray_complaints(povray, dir, kScenes);
    for (const auto& [frame, lines] : complaints)
        ADD_FAILURE() << "seed " << seed << ", scene " << frame << " (s" << frame << ".pov in "
                      << dir.string() << "):\n"
                      << lines << scenes[std::size_t(frame - 1)];
    if (complaints.empty()) fs::remove_all(dir);
}

// The export's forms the random scenes cannot reach, each parsed by POV-Ray: an image texture,
// bump map and environment map with every filter and mapping, read directly (sRGB, raw) and
// through a baked linear copy (ACEScg); colour, texture and slope maps up to POV-Ray's 256
// entries.
TEST(PovrayParse, EveryImageFilterMappingBakeAndMapLengthParses) {
    const std::string povray = povray_binary();
    if (povray.empty()) GTEST_SKIP() << "povray not installed";
    const fs::path dir =
        fs::temp_directory_path() / ("specula_povray_parse_images_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path png = dir / "grid.png";
    fs::copy_file(fs::path(SPECULA_TEST_DIR) / "../validation/suite/tex_planar/grid16x8.png", png);

    const json base = {
        {"image", {{"width", 8}, {"height", 6}}},
        {"camera", {{"location", {0, 1, 7}}, {"look_at", {0, 0, 0}}}},
        {"lights", {{{"type", "point"}, {"position", {2, 3, 4}}}}},
        {"objects",
         {{{"type", "sphere"}, {"radius", 1}, {"material", "m"}},
          {{"type", "box"}, {"min", {-3, -2, -1}}, {"max", {-2, -1, 0}}, {"material", "m"}}}}};
    std::vector<json> scenes;
    const auto with_material = [&](const json& m) {
        json s = base;
        s["materials"]["m"] = m;
        return s;
    };
    // A map of n entries from 0 to 1, each output made by `out`.
    const auto map_of = [](int n, const std::function<json(double)>& out) {
        json map = json::array();
        for (int i = 0; i < n; ++i) {
            const double t = n == 1 ? 0.0 : double(i) / (n - 1);
            map.push_back(json::array({t, out(t)}));
        }
        return map;
    };
    for (const char* filter : kTextureFilterNames)
        for (const char* space : {"srgb_texture", "raw", "acescg"})
            for (const char* map_type : {"planar", "spherical", "cylindrical"})
                for (bool once : {false, true}) {
                    const json image = {{"pattern", "image"},   {"file", png.string()},
                                        {"colorspace", space},  {"filter", filter},
                                        {"map_type", map_type}, {"once", once}};
                    scenes.push_back(with_material({{"color", image}, {"lambert", {{"kd", 0.6}}}}));
                }
    for (const char* filter : kTextureFilterNames) {
        const json height = {{"pattern", "image"},
                             {"file", png.string()},
                             {"colorspace", "raw"},
                             {"filter", filter}};
        scenes.push_back(with_material(
            {{"color", {0.5, 0.5, 0.5}}, {"lambert", {{"kd", 0.6}}}, {"normal", height}}));
        for (const char* space : {"srgb_texture", "acescg"}) {
            json s = with_material({{"color", {0.5, 0.5, 0.5}}, {"lambert", {{"kd", 0.6}}}});
            s["environment"] = {{"type", "sphere"},
                                {"file", png.string()},
                                {"colorspace", space},
                                {"filter", filter}};
            scenes.push_back(s);
        }
    }
    for (int n : {1, 2, 255, 256}) {
        const auto grey = [](double t) { return json::array({t, t, t}); };
        scenes.push_back(
            with_material({{"color", {{"pattern", "gradient"}, {"map", map_of(n, grey)}}},
                           {"lambert", {{"kd", 0.6}}}}));
        const auto kd = [](double t) { return json(0.2 + 0.6 * t); };
        scenes.push_back(with_material(
            {{"color", {0.5, 0.5, 0.5}},
             {"lambert", {{"kd", {{"pattern", "gradient"}, {"map", map_of(n, kd)}}}}}}));
        const auto slope = [](double t) { return json::array({t, 0.5}); };
        scenes.push_back(with_material(
            {{"color", {0.5, 0.5, 0.5}},
             {"lambert", {{"kd", 0.6}}},
             {"normal",
              {{"pattern", "onion"}, {"method", "povray"}, {"slope_map", map_of(n, slope)}}}}));
    }
    int bakes = 0;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const fs::path sub = dir / ("b" + std::to_string(i + 1));
        fs::create_directories(sub);
        const Scene scene = load_scene_text(scenes[i].dump(), (dir / "scene.json").string());
        const PovExport pov = export_povray_to(scene, sub.string());
        TextureCache cache(ColorManager(SPECULA_DEFAULT_OCIO_CONFIG));
        check_pov_images(cache, pov.images, pov.bakes);
        write_pov_bakes(cache, pov.bakes);
        bakes += int(pov.bakes.size());
        std::ofstream(dir / ("s" + std::to_string(i + 1) + ".pov")) << pov.text;
    }
    EXPECT_GT(bakes, 0) << "no scene took the bake path";
    const std::map<int, std::string> complaints =
        povray_complaints(povray, dir, int(scenes.size()));
    for (const auto& [frame, lines] : complaints)
        ADD_FAILURE() << "scene " << frame << " (s" << frame << ".pov in " << dir.string() << "):\n"
                      << lines << scenes[std::size_t(frame - 1)].dump(1);
    if (complaints.empty()) fs::remove_all(dir);
}

// The translator fuzz target's inputs, sampled, exported as the target exports them and
// parsed by POV-Ray: its hand-made seeds and regressions, suite scenes (its seed corpus), and
// seeded mutations of them (numbers moved to the edges of their ranges, entries dropped or
// repeated), the fuzzer's kind of input within what the loader accepts. With
// SPECULA_FUZZ_CORPUS (a fuzzer's corpus folder), 20 of its files join them. An export may
// refuse with an InputError; one it accepts that POV-Ray refuses fails the test.
TEST(PovrayParse, TheTranslatorFuzzTargetsInputsParse) {
    const std::string povray = povray_binary();
    if (povray.empty()) GTEST_SKIP() << "povray not installed";
    const fs::path root = fs::path(SPECULA_TEST_DIR) / "..";
    const fs::path dir =
        fs::temp_directory_path() / ("specula_povray_parse_fuzz_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::mt19937 rng(20261224u);
    const auto sorted_files = [](const fs::path& folder, const std::string& name) {
        std::vector<fs::path> out;
        if (fs::is_directory(folder))
            for (const auto& e : fs::recursive_directory_iterator(folder))
                if (e.is_regular_file() && e.path().filename().string()[0] != '.' &&
                    (name.empty() || e.path().filename() == name))
                    out.push_back(e.path());
        std::sort(out.begin(), out.end());
        return out;
    };
    std::vector<fs::path> inputs = sorted_files(root / "fuzz/seeds/scene", "");
    for (const fs::path& p : sorted_files(root / "fuzz/regressions/fuzz_translator", ""))
        inputs.push_back(p);
    std::vector<fs::path> suite = sorted_files(root / "validation/suite", "scene.json");
    std::shuffle(suite.begin(), suite.end(), rng);
    suite.resize(std::min<std::size_t>(suite.size(), 12));
    if (const char* corpus = std::getenv("SPECULA_FUZZ_CORPUS")) {
        std::vector<fs::path> c = sorted_files(corpus, "");
        std::shuffle(c.begin(), c.end(), rng);
        c.resize(std::min<std::size_t>(c.size(), 20));
        inputs.insert(inputs.end(), c.begin(), c.end());
    }
    std::vector<std::pair<std::string, std::string>> texts;  // (source name, JSON text)
    for (const fs::path& p : inputs)
        texts.push_back({p.string(), slurp(p)});
    // Two mutations of each: a number moved to an edge, an entry of a list dropped or repeated.
    static const double kEdges[] = {0, 1, -1, 0.5, 1e-15, 255, 256, 1e6, 1e15, -1e15};
    for (const fs::path& p : suite) {
        const std::string text = slurp(p);
        texts.push_back({p.string(), text});
        for (int k = 0; k < 3; ++k) {
            json j = json::parse(text);
            std::vector<json*> numbers, arrays;
            const std::function<void(json&)> walk = [&](json& v) {
                if (v.is_number()) numbers.push_back(&v);
                // Lists of things (objects, lights, map entries), not vectors.
                if (v.is_array() && !v.empty() && v[0].is_structured()) arrays.push_back(&v);
                if (v.is_structured())
                    for (json& c : v)
                        walk(c);
            };
            walk(j);
            if (!numbers.empty())
                *numbers[rng() % numbers.size()] = kEdges[rng() % std::size(kEdges)];
            if (!arrays.empty()) {
                json& a = *arrays[rng() % arrays.size()];
                const std::size_t i = rng() % a.size();
                if (rng() % 2)
                    a.erase(i);
                else
                    a.push_back(a[i]);
            }
            texts.push_back({p.string(), j.dump(1)});
        }
    }
    int parsed = 0, refused = 0;
    std::vector<std::string> accepted;
    // The target's memory budget, so that what it accepts is what is exported here.
    const testing::AllocatableCap budget(fuzz::kFuzzAllocatableBytes);
    for (const auto& [source, text] : texts) {
        try {
            const Scene scene = load_scene_text(text, source);
            const fs::path sub = dir / ("b" + std::to_string(accepted.size() + 1));
            fs::create_directories(sub);
            const PovExport pov = export_povray_to(scene, sub.string());
            TextureCache cache(ColorManager(SPECULA_DEFAULT_OCIO_CONFIG));
            check_pov_images(cache, pov.images, pov.bakes);
            write_pov_bakes(cache, pov.bakes);
            accepted.push_back(source + "\n" + text);
            std::ofstream(dir / ("s" + std::to_string(accepted.size()) + ".pov")) << pov.text;
            ++parsed;
        } catch (const InputError& e) {
            ++refused;
            std::cout << "  refused: " << std::string(e.what()).substr(0, 200) << "\n";
        }
    }
    std::cout << texts.size() << " inputs: " << refused << " refused by the loader or the "
              << "export, " << parsed << " parsed by POV-Ray\n";
    EXPECT_GE(parsed, 24) << "too few inputs are accepted to test the export";
    const std::map<int, std::string> complaints = povray_complaints(povray, dir, parsed);
    for (const auto& [frame, lines] : complaints)
        ADD_FAILURE() << "input " << frame << " (s" << frame << ".pov in " << dir.string() << "):\n"
                      << lines << accepted[std::size_t(frame - 1)];
    if (complaints.empty()) fs::remove_all(dir);
}

}  // namespace
}  // namespace specula
