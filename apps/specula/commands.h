// SPDX-License-Identifier: Apache-2.0
// The subcommands of `specula`, one file each.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace specula {

inline constexpr int kExitOk = 0, kExitFailed = 1, kExitBadInput = 2, kExitInternal = 3;

// `specula render`'s EXR compression when none is named: chosen by measurement
// (docs/benchmark.md, "The EXR write"): of the lossless ones the fastest to write a 1080p
// float image (zip halves the file but takes ten times as long, half the whole process).
inline constexpr const char* kDefaultExrCompression = "none";

struct RenderArgs {
    std::string scene, output;
    int spp = 1, threads = 0;
    bool no_specialize = false, show_plan = false;
    std::string renderer = "raytrace";       // or "scanline" (meshes only)
    bool perspective_correct = false;        // scanline: attributes over w, not screen-space
    std::string visibility;                  // "single" or "packets": the Embree-only baseline
    std::string visibility_rays = "all";     // or "unshadowed", "camera": which of its rays
    std::vector<std::string> sets;           // --set POINTER=VALUE, applied before loading
    std::string precision = "float";         // or "double": the shading reference
    std::string area_light_rays = "shared";  // or "full": every sample traces every ray
    double error_target = 0;                 // > 0: adaptive sampling (renderer/adaptive.h)
    int max_spp = 256;                       // adaptive sampling's cap
    std::uint32_t seed = 0;                  // the pixels' sample patterns
    std::string exr_compression = kDefaultExrCompression;
    std::string pixel_type = "float";  // the EXR's: float or half
};
void add_render_command(CLI::App& app, RenderArgs& a);
int run_render(const RenderArgs& a);

struct ExportArgs {
    std::string scene, output;
};
void add_export_command(CLI::App& app, ExportArgs& a);
int run_export(const ExportArgs& a);

struct ImportArgs {
    std::vector<std::string> files, materials, library_path, headers;
    std::string output;
    std::string povray;  // measures POV-Ray's built-in colour maps when a pigment needs one
    int width = 320, height = 240;  // a scene's image, POV-Ray's +W and +H
    bool skip_unsupported = false;
};
void add_import_command(CLI::App& app, ImportArgs& a);
int run_import(const ImportArgs& a);

struct ValidateArgs {
    std::string suite, out = "out/validation";
    // --library: POV-Ray library files validated item by item (validation/library_suite.h).
    std::vector<std::string> library, library_headers, library_items;
    std::vector<std::string> cases;
    bool update_references = false, no_specialize = false;
    int threads = 0, jobs = 1;
    std::string shard;  // "K/N"; "": the whole selection
    double timeout = 300;
    std::string povray;
    std::string baseline, junit;  // "": none
    double tolerance = 0.1;
};
void add_validate_command(CLI::App& app, ValidateArgs& a);
int run_validate(const ValidateArgs& a);

struct ReportArgs {
    std::string action;  // "compare" | "merge": the subcommand given
    std::string old_dir, new_dir, junit;
    double tolerance = 0.1;
    std::vector<std::string> shards;  // merge: the shard report folders
    std::string out;                  // merge: the joined report's folder
};
void add_report_command(CLI::App& app, ReportArgs& a);
int run_report(const ReportArgs& a);

struct BenchArgs {
    std::string suite, out = "out/bench";
    std::vector<std::string> scenes, knobs;
    std::vector<int> spp;
    int repetitions = 3, threads = 0, ref_spp = 0;
    std::string resolution;  // "WxH"; "": each scene's own
    bool no_povray = false;
    std::string povray_front = "quick";  // POV-Ray's adaptive settings: none, quick, full
    std::string povray;
    double timeout = 600;
};
void add_bench_command(CLI::App& app, BenchArgs& a);
int run_bench(const BenchArgs& a);

struct PluginsArgs {
    bool markdown = false;
};
void add_plugins_command(CLI::App& app, PluginsArgs& a);
int run_plugins(const PluginsArgs& a);

struct CheckPluginArgs {
    std::string name;
    std::vector<std::string> plugin_path;
    std::uint64_t seed = 20261216;
    long count = 20000;
    std::optional<std::uint64_t> only_seed;
};
void add_check_plugin_command(CLI::App& app, CheckPluginArgs& a);
int run_check_plugin(const CheckPluginArgs& a);

}  // namespace specula
