// SPDX-License-Identifier: Apache-2.0
#include "validation/pov_noise_table.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "imaging/error.h"
#include "materials/params/format.h"

namespace specula {
namespace fs = std::filesystem;

namespace {

// The shortest decimal of at most 12 significant digits within 1e-12 of x: the literal POV-Ray's
// table was written with, which the measurement recovers to about 1e-15.
double snapped(double x) {
    for (int digits = 1; digits <= 12; ++digits) {
        char b[64];
        std::snprintf(b, sizeof b, "%.*e", digits - 1, x);
        const double d = std::strtod(b, nullptr);
        if (std::abs(d - x) <= 1e-12) return d;
    }
    return x;
}

// POV-Ray's s-curve weight of the upper corner at fraction f (pov_noise.cpp).
double scurve(double f) {
    return f * f * (3.0 - 2.0 * f);
}

// Two unknowns (a, b) from v_i = p_i a + q_i b, least squares over the samples.
bool solve2(const std::vector<double>& p, const std::vector<double>& q,
            const std::vector<double>& v, double& a, double& b) {
    double pp = 0, pq = 0, qq = 0, pv = 0, qv = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        pp += p[i] * p[i];
        pq += p[i] * q[i];
        qq += q[i] * q[i];
        pv += p[i] * v[i];
        qv += q[i] * v[i];
    }
    const double det = pp * qq - pq * pq;
    if (v.size() < 2 || !(std::abs(det) > 1e-9)) return false;
    a = (pv * qq - qv * pq) / det;
    b = (pp * qv - pq * pv) / det;
    return true;
}

// One measured value: which quantity, at which point.
struct Sample {
    enum Kind { Noise1, DNoise } kind;
    int component = 0;  // DNoise's
    glm::dvec3 p;
    double value = 0;  // Noise's value; DNoise's component
};

constexpr double kScale = 0.1;
constexpr std::size_t kNone =
    std::size_t(-1);  // the turbulence warp's scale in the DNoise functions
const double kOffsets[] = {0.2, 0.4, 0.6, 0.8};

}  // namespace

std::string sdl_arguments(const glm::dvec3& p) {
    return format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.z);
}

std::vector<double> povray_values(const PovrayRunner& pov, const std::vector<std::string>& prelude,
                                  const std::vector<std::string>& expressions,
                                  const std::string& workdir) {
    std::string sdl = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n";
    sdl += "#include \"functions.inc\"\n";
    for (const std::string& line : prelude)
        sdl += line + "\n";
    for (std::size_t i = 0; i < expressions.size(); ++i)
        sdl += "#debug concat(\"V " + std::to_string(i) + " \", str(" + expressions[i] +
               ", 0, 20), \"\\n\")\n";
    sdl += "camera { location <0, 0, -1> look_at 0 }\n";
    const PovrayResult r = pov.render(sdl, 1, 1, workdir);
    if (!r.ok) throw ToolError("measuring POV-Ray's noise: " + r.error);
    std::ifstream in(r.log_path);
    std::map<std::size_t, double> got;
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t at = line.find("V ");
        if (at == std::string::npos) continue;
        std::istringstream s(line.substr(at + 2));
        std::size_t i = 0;
        std::string v;
        if (s >> i >> v) got[i] = std::strtod(v.c_str(), nullptr);
    }
    std::vector<double> out(expressions.size());
    for (std::size_t i = 0; i < expressions.size(); ++i) {
        const auto it = got.find(i);
        if (it == got.end())
            throw ToolError("measuring POV-Ray's noise: POV-Ray printed no value for " +
                            expressions[i] + " (log: " + r.log_path + ")");
        out[i] = it->second;
    }
    return out;
}

std::string dturbulence_function(const std::string& name, int c, double scale,
                                 const PovTurbulence& t) {
    glm::dvec3 axis(0.0), warp(0.0);
    axis[c] = 1;
    warp[c] = scale;
    // frequency 0: the gradient's own value, frac(p_c + scale D_c), with no wave step after.
    return "#declare " + name + " = function { pattern { gradient <" + sdl_arguments(axis) +
           "> frequency 0 warp { turbulence <" + sdl_arguments(warp) + "> octaves " +
           std::to_string(t.octaves) + " omega " + format_number(t.omega) + " lambda " +
           format_number(t.lambda) + " } } }";
}

double dnoise_from(double w, double p_c, double scale) {
    double d = w - (p_c - std::floor(p_c));
    d -= std::round(d);
    return d / scale;
}

PovNoiseTable measure_pov_noise_table(const PovrayRunner& pov, const std::string& workdir) {
    // A lattice point for each key, on x = 0 (any cell serves; small coordinates keep the
    // printed values' absolute precision high).
    std::vector<glm::ivec3> at(256, glm::ivec3(-1));
    for (int y = 0; y < 64; ++y)
        for (int z = 0; z < 64; ++z)
            if (at[std::size_t(PovNoise::key(0, y, z))].x < 0)
                at[std::size_t(PovNoise::key(0, y, z))] = {0, y, z};
    for (int k = 0; k < 256; ++k)
        if (at[std::size_t(k)].x < 0)
            throw ToolError("measuring POV-Ray's noise: no lattice point found for key " +
                            std::to_string(k));
    std::vector<Sample> samples;
    // Where each key's samples are: the lattice point's three, then per axis the runs of four
    // offsets for noise and (the last key only) for DNoise's z component.
    struct Runs {
        std::size_t lattice = 0;
        std::size_t offsets[3][2] = {{0, kNone}, {0, kNone}, {0, kNone}};
    };
    std::vector<Runs> runs(256);
    const auto add = [&](Sample::Kind kind, int c, const glm::dvec3& p) {
        samples.push_back({kind, c, p, 0});
    };
    for (int k = 0; k < 256; ++k) {
        const glm::dvec3 P(at[std::size_t(k)]);
        Runs& r = runs[std::size_t(k)];
        r.lattice = samples.size();
        add(Sample::Noise1, 0, P);
        add(Sample::DNoise, 1, P);
        add(Sample::DNoise, 2, P);
        for (int a = 0; a < 3; ++a) {
            glm::dvec3 q = P;
            r.offsets[a][0] = samples.size();
            for (double f : kOffsets) {
                q[a] = P[a] + f;
                add(Sample::Noise1, 0, q);
            }
            // The vector noise's own gradients matter only where noise's do not reach them:
            // the last key's z component (E[264..266]).
            if (k == 255) {
                r.offsets[a][1] = samples.size();
                for (double f : kOffsets) {
                    q[a] = P[a] + f;
                    add(Sample::DNoise, 2, q);
                }
            }
        }
    }
    std::vector<std::string> prelude, expr;
    const PovTurbulence one{1, 0.5, 2.0};
    for (int c = 1; c < 3; ++c)
        prelude.push_back(dturbulence_function("D" + std::to_string(c), c, kScale, one));
    for (const Sample& s : samples)
        expr.push_back(s.kind == Sample::Noise1
                           ? "f_noise_generator(" + sdl_arguments(s.p) + ", 1)"
                           : "D" + std::to_string(s.component) + "(" + sdl_arguments(s.p) + ")");
    const std::vector<double> v = povray_values(pov, prelude, expr, workdir);
    for (std::size_t i = 0; i < samples.size(); ++i)
        samples[i].value = samples[i].kind == Sample::Noise1
                               ? v[i]
                               : dnoise_from(v[i], samples[i].p[samples[i].component], kScale);

    // The constants: noise at a lattice point is E[k]/2 + 1/2, DNoise's component c E[k+4c]/2.
    std::vector<std::vector<double>> est(267);
    std::vector<double> half(267, std::nan(""));
    for (int k = 0; k < 256; ++k) {
        const Sample* s = &samples[runs[std::size_t(k)].lattice];
        est[std::size_t(k)].push_back(2 * (s[0].value - 0.5));
        est[std::size_t(k + 4)].push_back(2 * s[1].value);
        est[std::size_t(k + 8)].push_back(2 * s[2].value);
    }
    for (std::size_t j = 0; j < 267; ++j)
        if (!est[j].empty()) half[j] = est[j][0] / 2;
    // The gradients: along axis a from a lattice point, v = t (E_lo/2 + g_lo f) + s (E_hi/2 +
    // g_hi (f - 1)) with s the s-curve at f and t = 1 - s; two unknowns per axis and point.
    for (int k = 0; k < 256; ++k) {
        const glm::ivec3 P = at[std::size_t(k)];
        for (int a = 0; a < 3; ++a) {
            glm::ivec3 H = P;
            H[a] += 1;
            const int hi = PovNoise::key(H.x, H.y, H.z);
            for (int c = 0; c < 2; ++c) {
                const std::size_t run = runs[std::size_t(k)].offsets[a][c];
                if (run == kNone) continue;
                // c 0: noise, constant E[k] (noise's +1/2 removed); c 1: DNoise's z, E[k+8].
                const int base = c == 0 ? 0 : 8;
                std::vector<double> p, q, rhs;
                for (int n = 0; n < 4; ++n) {
                    const double f = kOffsets[n];
                    const Sample& s = samples[run + std::size_t(n)];
                    double value = s.value;
                    if (c == 0) {
                        if (value <= 0 || value >= 1) continue;  // clamped: says nothing
                        value -= 0.5;
                    }
                    const double sc = scurve(f), tc = 1 - sc;
                    p.push_back(tc * f);
                    q.push_back(sc * (f - 1));
                    rhs.push_back(value - tc * half[std::size_t(k + base)] -
                                  sc * half[std::size_t(hi + base)]);
                }
                double glo = 0, ghi = 0;
                if (solve2(p, q, rhs, glo, ghi)) {
                    est[std::size_t(k + base + 1 + a)].push_back(glo);
                    est[std::size_t(hi + base + 1 + a)].push_back(ghi);
                }
            }
        }
    }
    PovNoiseTable table{};
    for (std::size_t j = 0; j < 267; ++j) {
        if (est[j].empty())
            throw ToolError("measuring POV-Ray's noise: table entry " + std::to_string(j) +
                            " was not reached");
        double lo = est[j][0], hi = est[j][0];
        for (double e : est[j]) {
            lo = std::min(lo, e);
            hi = std::max(hi, e);
        }
        if (hi - lo > 1e-9)
            throw ToolError("measuring POV-Ray's noise: table entry " + std::to_string(j) +
                            " measured inconsistently (" + format_number(lo) + " to " +
                            format_number(hi) + ")");
        table[j] = snapped(est[j][0]);
    }
    // Every value POV-Ray printed, reproduced.
    const PovNoise noise(table);
    for (const Sample& s : samples) {
        const double mine =
            s.kind == Sample::Noise1 ? noise.noise(s.p, 1) : noise.dnoise(s.p)[s.component];
        if (!(std::abs(mine - s.value) <= 1e-12))
            throw ToolError("measuring POV-Ray's noise: the measured table gives " +
                            format_number(mine) + " at (" + sdl_arguments(s.p) + "), POV-Ray " +
                            format_number(s.value));
    }
    return table;
}

std::string specula_cache_dir() {
    if (const char* d = std::getenv("SPECULA_CACHE_DIR"); d && *d) return d;
    if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d)
        return (fs::path(d) / "specula").string();
    if (const char* d = std::getenv("HOME"); d && *d)
        return (fs::path(d) / ".cache" / "specula").string();
    return "";
}

PovNoiseTable pov_noise_table(const PovrayRunner& pov) {
    const std::string version = pov.version();
    if (version.empty())
        throw ToolError("POV-Ray's noise table is measured from POV-Ray, which was not found");
    const std::string dir = specula_cache_dir();
    const fs::path file = dir.empty() ? fs::path() : fs::path(dir) / pov_noise_cache_name(version);
    if (!file.empty()) {
        std::ifstream in(file);
        std::string magic, line;
        if (in && std::getline(in, magic) && magic == "specula povray noise table 1" &&
            std::getline(in, line) && line == version) {
            PovNoiseTable t{};
            std::size_t n = 0;
            while (n < t.size() && in >> t[n])
                ++n;
            if (n == t.size()) return t;
        }
    }
    const fs::path work =
        fs::temp_directory_path() / ("specula-noise-" + std::to_string(::getpid()));
    const PovNoiseTable t = measure_pov_noise_table(pov, work.string());
    std::error_code ec;
    fs::remove_all(work, ec);
    if (!file.empty()) {
        fs::create_directories(file.parent_path(), ec);
        const fs::path tmp = file.string() + "." + std::to_string(::getpid());
        {
            std::ofstream out(tmp);
            out << "specula povray noise table 1\n" << version << "\n";
            for (double e : t)
                out << format_number(e) << "\n";
        }
        fs::rename(tmp, file, ec);  // a cache that cannot be written is measured again
    }
    return t;
}

std::string pov_version_tag(const std::string& version) {
    // "POV-Ray 3.7.0.10.unofficial" -> "3.7.0.10.unofficial": the first word with a digit,
    // kept to characters that are safe in a file name.
    std::istringstream words(version);
    std::string w, number = "unknown";
    while (words >> w)
        if (w.find_first_of("0123456789") != std::string::npos) {
            number = w;
            break;
        }
    for (char& c : number)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
    return number;
}

std::string pov_noise_cache_name(const std::string& version) {
    return "povray-" + pov_version_tag(version) + "-noise-table.txt";
}

PovrayNoiseSource::PovrayNoiseSource(PovrayOptions opts) : m_opts(std::move(opts)) {}
PovrayNoiseSource::~PovrayNoiseSource() = default;

const PovNoise& PovrayNoiseSource::pov_noise() {
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_noise) m_noise = std::make_unique<PovNoise>(pov_noise_table(PovrayRunner(m_opts)));
    return *m_noise;
}

}  // namespace specula
