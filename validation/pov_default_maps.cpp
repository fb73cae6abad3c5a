// SPDX-License-Identifier: Apache-2.0
#include "validation/pov_default_maps.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "imaging/error.h"
#include "importer/pov_keywords.h"
#include "materials/mapping/pattern.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/params/format.h"
#include "translator/conventions.h"
#include "validation/pov_noise_table.h"

namespace specula {
namespace fs = std::filesystem;

namespace {

using Colour = std::array<double, 5>;
const char* const kComponents[] = {"red", "green", "blue", "filter", "transmit"};

// The map's entries lie on the thousandths, as POV-Ray keeps them (single precision); the
// values between them check that no entry lies elsewhere.
constexpr int kSteps = 1000;
constexpr double kBetween = 0.37;

double sample_value(int i) {
    const int k = i / 2;
    return i % 2 == 0 ? double(float(double(k) / kSteps))
                      : double(float((double(k) + kBetween) / kSteps));
}
constexpr int kSamples = 2 * kSteps + 1;

// Whether c lies on the line through (va, a) and (vb, b) at vc.
bool on_line(double va, const Colour& a, double vb, const Colour& b, double vc, const Colour& c) {
    for (int j = 0; j < 5; ++j) {
        const double at = a[j] + (b[j] - a[j]) * (vc - va) / (vb - va);
        if (!(std::abs(at - c[j]) <= 1e-6)) return false;
    }
    return true;
}

glm::dvec3 lookup_component(const std::vector<pov::MapEntry>& m, int j, double v) {
    std::vector<MapEntry> one;
    for (const pov::MapEntry& e : m)
        one.push_back(MapEntry{e.value, glm::dvec3(e.colour[std::size_t(j)], 0, 0)});
    return lookup(one, MapStyle::Blend, v);
}

Colour lookup_at(const std::vector<pov::MapEntry>& m, double v) {
    Colour out{};
    for (int j = 0; j < 5; ++j)
        out[std::size_t(j)] = lookup_component(m, j, v).x;
    return out;
}

// The entries of a piecewise-linear map from its colours at the thousandths (`grid`, kSteps+1):
// a run of colours on one line ends where the next leaves it; the next run starts at that
// thousandth when the colour bends there, after it when it jumps, and POV-Ray's map then holds
// two entries at the thousandth (its lookup takes the lower one at the value itself).
std::vector<pov::MapEntry> entries_from(const std::vector<double>& v,
                                        const std::vector<Colour>& c) {
    const int last = int(v.size()) - 1;
    std::vector<pov::MapEntry> out;
    int s = 0;
    while (s < last) {
        int e = s + 1;
        while (e < last && on_line(v[s], c[s], v[e], c[e], v[e + 1], c[e + 1]))
            ++e;
        if (out.empty() || out.back().value != v[s] || out.back().colour != c[s])
            out.push_back({v[s], c[s]});
        out.push_back({v[e], c[e]});
        if (e == last) break;
        const bool bends =
            e + 2 <= last && on_line(v[e], c[e], v[e + 1], c[e + 1], v[e + 2], c[e + 2]);
        if (bends || e + 2 > last) {
            s = e;
            continue;
        }
        // A jump at v[e]: the run after it, extended back to v[e].
        int f = e + 2;
        while (f < last && on_line(v[e + 1], c[e + 1], v[f], c[f], v[f + 1], c[f + 1]))
            ++f;
        Colour back{};
        for (int j = 0; j < 5; ++j)
            back[std::size_t(j)] = double(float(
                c[e + 1][j] + (c[f][j] - c[e + 1][j]) * (v[e] - v[e + 1]) / (v[f] - v[e + 1])));
        out.push_back({v[e], back});
        s = e + 1;
        out.push_back({v[s], c[s]});
    }
    // Below the first entry and above the last the colour holds: drop entries that repeat it.
    while (out.size() > 1 && out[0].colour == out[1].colour)
        out.erase(out.begin());
    while (out.size() > 1 && out[out.size() - 1].colour == out[out.size() - 2].colour)
        out.pop_back();
    // Drop an entry that lies on the line of its neighbours (a run's shared end).
    for (std::size_t i = 1; i + 1 < out.size();) {
        const pov::MapEntry &a = out[i - 1], &b = out[i], &n = out[i + 1];
        if (a.value != b.value && b.value != n.value &&
            on_line(a.value, a.colour, n.value, n.colour, b.value, b.colour))
            out.erase(out.begin() + std::ptrdiff_t(i));
        else
            ++i;
    }
    // A jump at the last entry is taken upwards by POV-Ray's lookup (a value at or above the
    // last entry shows the last colour): where the colour at the jump's value is not the one
    // below it, the jump lies one thousandth higher, the colour below extended to it.
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i].value != out[i + 1].value) continue;
        const auto k = std::size_t(std::lround(out[i].value * kSteps));
        if (k + 1 >= v.size() || lookup_at(out, v[k]) == c[k]) continue;
        Colour up = out[i].colour;
        if (i > 0)
            for (int j = 0; j < 5; ++j) {
                const pov::MapEntry& a = out[i - 1];
                up[std::size_t(j)] = double(
                    float(a.colour[j] + (out[i].colour[j] - a.colour[j]) * (v[k + 1] - a.value) /
                                            (out[i].value - a.value)));
            }
        out[i] = {v[k + 1], up};
        out[i + 1] = {v[k + 1], c[k + 1]};
        if (i + 2 < out.size() && out[i + 2].value == v[k + 1] && out[i + 2].colour == c[k + 1])
            out.erase(out.begin() + std::ptrdiff_t(i + 2));
    }
    return out;
}

// The blend patterns (a colour map of their own) and the list patterns (colours of their own).
const std::vector<std::string> kBlend = {"bozo", "marble", "wood", "agate", "radial"};
const std::vector<std::string> kList = {"checker", "hexagon", "brick"};

// Points (in POV-Ray's axes) inside each cell of a list pattern, by cell, as Specula's own
// plugin of that name cuts space: each at least 0.01 from a cell's edge along every axis.
// Up to kPerCell points per cell, from a grid offset from the integers and halves on which
// these patterns put their edges.
constexpr int kPerCell = 6;
std::vector<std::vector<glm::dvec3>> cell_points(const std::string& name) {
    const PatternPlugin* plugin = Registry::global().find<PatternPlugin>(name);
    if (!plugin)
        throw ToolError("measuring POV-Ray's default colours: no pattern plugin '" + name + "'");
    const std::unique_ptr<Pattern> pattern =
        plugin->create(validate_params(plugin->info().schema, {}, ""));
    const SurfaceInteraction si{};
    const auto cell = [&](const glm::dvec3& pov) {
        return int(std::floor(pattern->value(from_pov(pov), si)));
    };
    std::vector<std::vector<glm::dvec3>> out(std::size_t(pov::list_entries(name)));
    for (double x = -0.87; x < 9.5; x += 0.5)
        for (double y = -0.87; y < 4.5; y += 0.5)
            for (double z = -0.87; z < 6; z += 0.5) {
                const glm::dvec3 q(x, y, z);
                const int c = cell(q);
                if (c < 0 || c >= int(out.size()) || int(out[std::size_t(c)].size()) >= kPerCell)
                    continue;
                bool inside = true;
                for (int a = 0; a < 3 && inside; ++a)
                    for (const double d : {-0.01, 0.01}) {
                        glm::dvec3 r = q;
                        r[a] += d;
                        inside = inside && cell(r) == c;
                    }
                if (inside) out[std::size_t(c)].push_back(q);
            }
    for (std::size_t c = 0; c < out.size(); ++c)
        if (out[c].empty())
            throw ToolError("measuring POV-Ray's default colours: no point found inside cell " +
                            std::to_string(c) + " of '" + name + "'");
    return out;
}

std::string sdl_for(const std::vector<std::vector<std::vector<glm::dvec3>>>& cells) {
    std::string sdl = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n";
    char number[128];
    const auto print = [&](const std::string& tag, const std::string& at) {
        sdl += "#declare C = F(" + at + ");\n";
        for (int j = 0; j < 5; ++j)
            sdl += "#debug concat(\"" + tag + " " + std::to_string(j) + " \", str(C." +
                   kComponents[j] + ", 0, 20), \"\\n\")\n";
    };
    for (std::size_t p = 0; p < kBlend.size(); ++p)
        for (int i = 0; i < kSamples; ++i) {
            std::snprintf(number, sizeof number, "%.17g", sample_value(i));
            sdl += "#declare F = function { pigment { " + kBlend[p] + " frequency 1e-30 phase " +
                   number + " ramp_wave } }\n";
            print("M " + std::to_string(p) + " " + std::to_string(i), "0.3, 0.2, 0.1");
            sdl += "#undef F\n";
        }
    for (std::size_t p = 0; p < kList.size(); ++p) {
        sdl += "#declare F = function { pigment { " + kList[p] + " } }\n";
        int i = 0;
        for (const std::vector<glm::dvec3>& points : cells[p])
            for (const glm::dvec3& q : points) {
                std::snprintf(number, sizeof number, "%.17g, %.17g, %.17g", q.x, q.y, q.z);
                print("L " + std::to_string(p) + " " + std::to_string(i++), number);
            }
        sdl += "#undef F\n";
    }
    return sdl + "camera { location <0, 0, -1> look_at 0 }\n";
}

// Reads the lines `TAG p i j value` of the log into got[p][i][j], counting each in seen.
void read_colours(const std::string& log, char tag, std::vector<std::vector<Colour>>& got,
                  std::vector<std::vector<int>>& seen) {
    std::ifstream in(log);
    std::string line;
    const std::string start = std::string(1, tag) + " ";
    while (std::getline(in, line)) {
        const std::size_t at = line.find(start);
        if (at == std::string::npos) continue;
        std::istringstream s(line.substr(at + 2));
        std::size_t p = 0, i = 0, j = 0;
        std::string v;
        if (!(s >> p >> i >> j >> v) || p >= got.size() || i >= got[p].size() || j >= 5) continue;
        got[p][i][j] = std::strtod(v.c_str(), nullptr);
        ++seen[p][i];
    }
}

}  // namespace

const std::vector<std::string>& pov_default_map_patterns() {
    static const std::vector<std::string> p = [] {
        std::vector<std::string> all = kBlend;
        all.insert(all.end(), kList.begin(), kList.end());
        return all;
    }();
    return p;
}

std::vector<std::vector<pov::MapEntry>> measure_pov_default_maps(const PovrayRunner& pov,
                                                                 const std::string& workdir) {
    std::vector<std::vector<std::vector<glm::dvec3>>> cells;
    for (const std::string& name : kList)
        cells.push_back(cell_points(name));
    const PovrayResult r = pov.render(sdl_for(cells), 1, 1, workdir);
    if (!r.ok) throw ToolError("measuring POV-Ray's default colour maps: " + r.error);
    std::vector<std::vector<Colour>> got(kBlend.size(), std::vector<Colour>(kSamples));
    std::vector<std::vector<int>> seen(kBlend.size(), std::vector<int>(kSamples));
    read_colours(r.log_path, 'M', got, seen);
    std::vector<std::vector<pov::MapEntry>> maps;
    for (std::size_t p = 0; p < kBlend.size(); ++p) {
        std::vector<double> grid_v;
        std::vector<Colour> grid_c;
        for (int i = 0; i < kSamples; ++i) {
            if (seen[p][std::size_t(i)] != 5)
                throw ToolError(
                    "measuring POV-Ray's default colour maps: POV-Ray printed no "
                    "colour of '" +
                    kBlend[p] + "' at " + format_number(sample_value(i)) + " (log: " + r.log_path +
                    ")");
            if (i % 2 == 0) {
                grid_v.push_back(sample_value(i));
                grid_c.push_back(got[p][std::size_t(i)]);
            }
        }
        std::vector<pov::MapEntry> m = entries_from(grid_v, grid_c);
        for (int i = 0; i < kSamples; ++i)
            for (int j = 0; j < 5; ++j) {
                const double mine = lookup_component(m, j, sample_value(i)).x;
                const double theirs = got[p][std::size_t(i)][std::size_t(j)];
                if (!(std::abs(mine - theirs) <= 1e-6))
                    throw ToolError("measuring POV-Ray's default colour maps: the map read for '" +
                                    kBlend[p] + "' gives " + format_number(mine) + " at " +
                                    format_number(sample_value(i)) + ", POV-Ray " +
                                    format_number(theirs));
            }
        maps.push_back(std::move(m));
    }
    // A list pattern's colours: one per cell, the same at every point of the cell, or the two
    // renderers do not cut space alike.
    std::vector<std::vector<Colour>> list(kList.size());
    std::vector<std::vector<int>> list_seen(kList.size());
    for (std::size_t p = 0; p < kList.size(); ++p) {
        std::size_t n = 0;
        for (const auto& points : cells[p])
            n += points.size();
        list[p].resize(n);
        list_seen[p].resize(n);
    }
    read_colours(r.log_path, 'L', list, list_seen);
    for (std::size_t p = 0; p < kList.size(); ++p) {
        std::vector<pov::MapEntry> m;
        std::size_t i = 0;
        for (std::size_t c = 0; c < cells[p].size(); ++c) {
            pov::MapEntry e;
            e.value = double(c);
            for (std::size_t k = 0; k < cells[p][c].size(); ++k, ++i) {
                const glm::dvec3& q = cells[p][c][k];
                if (list_seen[p][i] != 5)
                    throw ToolError(
                        "measuring POV-Ray's default colours: POV-Ray printed no "
                        "colour of '" +
                        kList[p] + "' (log: " + r.log_path + ")");
                if (k == 0) e.colour = list[p][i];
                for (int j = 0; j < 5; ++j)
                    if (!(std::abs(list[p][i][std::size_t(j)] - e.colour[std::size_t(j)]) <= 1e-6))
                        throw ToolError("measuring POV-Ray's default colours: POV-Ray's '" +
                                        kList[p] + "' shows two colours within Specula's cell " +
                                        std::to_string(c) + " (at <" + format_number(q.x) + ", " +
                                        format_number(q.y) + ", " + format_number(q.z) + ">)");
            }
            m.push_back(e);
        }
        maps.push_back(std::move(m));
    }
    return maps;
}

std::string pov_default_maps_cache_name(const std::string& version) {
    return "povray-" + pov_version_tag(version) + "-default-maps.txt";
}

namespace {

constexpr const char* kMagic = "specula povray default maps 2";

// The cached maps, or none when the file is missing, for another version or not whole.
std::vector<std::vector<pov::MapEntry>> read_cache(const fs::path& file,
                                                   const std::string& version) {
    std::ifstream in(file);
    std::string magic, v;
    if (!in || !std::getline(in, magic) || magic != kMagic || !std::getline(in, v) || v != version)
        return {};
    std::vector<std::vector<pov::MapEntry>> maps;
    for (std::size_t p = 0; p < pov_default_map_patterns().size(); ++p) {
        std::string name;
        std::size_t n = 0;
        if (!(in >> name >> n) || name != pov_default_map_patterns()[p] || n == 0 || n > 64)
            return {};
        std::vector<pov::MapEntry> m(n);
        for (pov::MapEntry& e : m) {
            if (!(in >> e.value)) return {};
            for (double& c : e.colour)
                if (!(in >> c)) return {};
        }
        maps.push_back(std::move(m));
    }
    return maps;
}

void write_cache(const fs::path& file, const std::string& version,
                 const std::vector<std::vector<pov::MapEntry>>& maps) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    const fs::path tmp = file.string() + "." + std::to_string(::getpid());
    {
        std::ofstream out(tmp);
        out << kMagic << "\n" << version << "\n";
        for (std::size_t p = 0; p < maps.size(); ++p) {
            out << pov_default_map_patterns()[p] << " " << maps[p].size() << "\n";
            for (const pov::MapEntry& e : maps[p]) {
                out << format_number(e.value);
                for (double c : e.colour)
                    out << " " << format_number(c);
                out << "\n";
            }
        }
    }
    fs::rename(tmp, file, ec);  // a cache that cannot be written is measured again
}

struct DefaultMapCache {
    PovrayOptions opts;
    std::mutex mutex;
    bool loaded = false;
    std::map<std::string, std::vector<pov::MapEntry>> maps;

    std::vector<pov::MapEntry> get(const std::string& pattern) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!loaded) load();
        const auto it = maps.find(pattern);
        return it == maps.end() ? std::vector<pov::MapEntry>{} : it->second;
    }

    void load() {
        const PovrayRunner pov(opts);
        const std::string version = pov.version();
        if (version.empty())
            throw ToolError(
                "POV-Ray's default colour maps are measured from POV-Ray, which "
                "was not found");
        const std::string dir = specula_cache_dir();
        const fs::path file =
            dir.empty() ? fs::path() : fs::path(dir) / pov_default_maps_cache_name(version);
        std::vector<std::vector<pov::MapEntry>> m;
        if (!file.empty()) m = read_cache(file, version);
        if (m.empty()) {
            const fs::path work =
                fs::temp_directory_path() / ("specula-maps-" + std::to_string(::getpid()));
            m = measure_pov_default_maps(pov, work.string());
            std::error_code ec;
            fs::remove_all(work, ec);
            if (!file.empty()) write_cache(file, version, m);
        }
        for (std::size_t p = 0; p < m.size(); ++p)
            maps[pov_default_map_patterns()[p]] = m[p];
        loaded = true;
    }
};

}  // namespace

pov::DefaultMaps povray_default_maps(PovrayOptions opts) {
    auto cache = std::make_shared<DefaultMapCache>();
    cache->opts = std::move(opts);
    return [cache](const std::string& pattern) { return cache->get(pattern); };
}

}  // namespace specula
