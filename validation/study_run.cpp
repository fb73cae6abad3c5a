// SPDX-License-Identifier: Apache-2.0
// Running a case's study (validation/study.h): the renders, the comparisons, the images.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "imaging/color.h"
#include "imaging/error.h"
#include "imaging/image_io.h"
#include "imaging/input_file.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"
#include "validation/povray_runner.h"
#include "validation/study.h"

namespace specula {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The heat maps' full scale: a study's errors are aliasing, far above a display step.
constexpr double kStudyHeatmapScale = 0.25;

std::string text_of(const std::string& path) {
    check_input_file(path, "scene", kMaxJsonFileBytes);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A file name safe for any row name (a parameter value is arbitrary text).
std::string file_stem(const std::string& name) {
    std::string out;
    for (unsigned char c : name)
        out += std::isalnum(c) ? char(c) : '_';
    return out.empty() ? "_" : out;
}

}  // namespace

StudyResult run_study(const StudySpec& spec, const std::string& case_file,
                      const std::string& scene_file, const std::string& dir, const std::string& rel,
                      const ColorManager& cm, const PovrayOptions& pov, const RenderOptions& ro,
                      const Registry& reg) {
    StudyResult res;
    res.present = true;
    res.parameter = spec.parameter;
    res.reason = spec.reason;
    res.truth_value = spec.truth_value;
    res.truth_spp = spec.truth_spp;
    for (const std::string& a : spec.povray_args)
        res.povray_args += (res.povray_args.empty() ? "" : " ") + a;

    const json base = json::parse(text_of(scene_file));
    const json::json_pointer at(spec.parameter);
    if (!base.contains(at))
        throw InputError(case_file + ": /study/parameter: the scene " + scene_file +
                         " has nothing at " + spec.parameter);
    // The scene with the parameter set to `value`; loaded as the scene file itself, so that
    // relative texture paths and messages are the scene's.
    const auto variant = [&](const std::string& value) {
        json j = base;
        j[at] = value;
        return load_scene_text(j.dump(), scene_file, reg);
    };
    const fs::path out(dir);
    const auto row_images = [&](StudyRow& row, const Image& img, const Image& truth) {
        const std::string stem = "study_" + file_stem(row.name);
        write_png8((out / (stem + ".png")).string(), cm.to_display(img));
        write_png8((out / (stem + "_diff.png")).string(), heatmap(img, truth, kStudyHeatmapScale));
        row.preview = rel + stem + ".png";
        row.heatmap = rel + stem + "_diff.png";
        row.vs_truth = compare_images(img, truth, cm);
        const bool finite = row.vs_truth.nonfinite == 0;
        if (auto b = spec.max_mean_abs.find(row.name); b != spec.max_mean_abs.end()) {
            row.bound = b->second;
            row.pass = finite && row.vs_truth.mean_abs <= row.bound;
        }
        // A lower bound: the row must stay this far from the truth (two methods that must
        // not silently become one).
        if (auto b = spec.min_mean_abs.find(row.name); b != spec.min_mean_abs.end()) {
            row.bound_min = b->second;
            row.pass = row.pass && finite && row.vs_truth.mean_abs >= row.bound_min;
        }
    };

    RenderOptions truth_opts = ro;
    truth_opts.spp = spec.truth_spp;
    RenderStats truth_stats;
    const Image truth = render(variant(spec.truth_value), truth_opts, &truth_stats, reg);
    res.truth_s = truth_stats.seconds;
    write_exr((out / "study_truth.exr").string(), truth);
    write_png8((out / "study_truth.png").string(), cm.to_display(truth));
    res.truth_preview = rel + "study_truth.png";

    for (const std::string& value : spec.values) {
        StudyRow row;
        row.name = value;
        RenderStats st;
        const Image img = render(variant(value), ro, &st, reg);
        row.seconds = st.seconds;
        row_images(row, img, truth);
        res.rows.push_back(row);
    }

    // POV-Ray's row: the scene as it is, with its anti-aliasing.
    PovrayOptions po = pov;
    po.extra_args.insert(po.extra_args.end(), spec.povray_args.begin(), spec.povray_args.end());
    const PovrayRunner runner(po);
    const Scene scene = load_scene_file(scene_file, reg);
    const PovExport pex = export_povray_to(scene, (out / "study_povray").string(), reg);
    StudyRow row;
    row.name = "povray";
    if (!pex.bakes.empty()) {
        row.pass = false;
        row.message = "the study's POV-Ray row needs textures POV-Ray reads as they are";
    } else {
        const PovrayResult pr =
            runner.render(pex.text, scene.width, scene.height, (out / "study_povray").string());
        if (!pr.ok) {
            row.pass = false;
            row.message = pr.error;
        } else {
            row.seconds = pr.trace_s >= 0 ? pr.trace_s : pr.wall_s;
            Image img = pr.image;
            cm.to_scene_linear(img, "lin_rec709");
            row_images(row, img, truth);
        }
    }
    res.rows.push_back(row);
    return res;
}

}  // namespace specula
