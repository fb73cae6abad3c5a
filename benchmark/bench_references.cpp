// SPDX-License-Identifier: Apache-2.0
// The converged native references of `specula bench` (benchmark/bench_points.h), kept between
// runs: a reference takes longer than all of a scene's points together.
#include <cstdint>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "benchmark/bench_points.h"
#include "imaging/error.h"
#include "imaging/image_io.h"

#ifndef SPECULA_VERSION
#define SPECULA_VERSION "unknown"
#endif

namespace specula {

namespace bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string fnv1a64(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text)
        h = (h ^ c) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)h);
    return hex;
}

}  // namespace

Reference reference(Runner& run, const BenchSceneSpec& s, const Setting& set, const fs::path& out,
                    const std::string& tag) {
    const std::string key = fnv1a64(scene_text_with(s.scene_file, set.overrides) + "\n" +
                                    set.key() + "\n" + SPECULA_VERSION);
    const std::string rel = "references/" + s.name + "-" + tag + "-" + key + ".exr";
    const fs::path exr = out / rel;
    const fs::path meta = exr.string() + ".json";
    Reference r;
    r.file = rel;
    std::error_code ec;
    if (fs::is_regular_file(exr, ec) && fs::is_regular_file(meta, ec)) {
        r.image = read_image(exr.string());
        r.seconds = json::parse(slurp(meta), nullptr, false).value("render_s", 0.0);
        r.cached = true;
        return r;
    }
    fs::create_directories(exr.parent_path());
    // A cache, written once and read by every later run: lossless ZIP halves it (the
    // measured renders write uncompressed, where the write's time counts).
    Runner::Native n = run.native(s, set, 1, exr, {"--exr-compression", "zip"});
    if (!n.message.empty())
        throw InputError(s.manifest + ": the reference did not render: " + n.message);
    r.image = std::move(n.image);
    r.seconds = n.render_s.at(0);
    std::ofstream(meta) << json{{"render_s", r.seconds}, {"settings", set.key()}}.dump(1) << "\n";
    return r;
}

}  // namespace bench

}  // namespace specula
