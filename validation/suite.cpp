// SPDX-License-Identifier: Apache-2.0
#include "validation/suite.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "imaging/atomic_file.h"
#include "imaging/color.h"
#include "imaging/error.h"
#include "imaging/image_io.h"
#include "imaging/input_file.h"
#include "imaging/interrupt.h"
#include "imaging/suggest.h"
#include "imaging/texture_cache.h"
#include "materials/params/format.h"
#include "renderer/render.h"
#include "report/viewer_data.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"
#include "validation/diff_images.h"
#include "validation/pov_bakes.h"
#include "validation/pov_noise_table.h"
#include "validation/povray_runner.h"
#include "validation/thresholds.h"

#ifndef SPECULA_VERSION
#define SPECULA_VERSION "unknown"
#endif

namespace specula {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The colour space of POV-Ray's +FE output and of Specula's native render.
constexpr const char* kPovrayOutputSpace = "lin_rec709";

[[noreturn]] void bad(const std::string& file, const std::string& ptr, const std::string& what) {
    throw InputError(file + ": " + ptr + ": " + what);
}

}  // namespace

CaseSpec parse_case(const std::string& text, const std::string& file, const std::string& dir_name) {
    const fs::path dir(dir_name);
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        // parse_error, and out_of_range for a number beyond a double (1e999): the fuzzer's
        // regression fuzz/regressions/fuzz_case_reader/number_overflow.json escaped as such.
        throw InputError(file + ": malformed JSON: " + e.what());
    }
    if (!j.is_object()) bad(file, "/", "expected an object");
    CaseSpec c;
    c.name = dir.filename().string();
    c.dir = dir.string();
    c.scene_file = (dir / "scene.json").string();
    for (const auto& [k, v] : j.items()) {
        const std::string at = "/" + k;
        if (k == "description") {
            if (!v.is_string()) bad(file, at, "expected a string");
            c.description = v.get<std::string>();
        } else if (k == "scene") {
            if (!v.is_string()) bad(file, at, "expected a file name");
            c.scene_file = (dir / v.get<std::string>()).string();
        } else if (k == "spp") {
            if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 65536)
                bad(file, at, "expected an integer in [1, 65536]");
            c.spp = v.get<int>();
        } else if (k == "reference") {
            if (!v.is_object() || !v.contains("file") || !v.contains("colorspace") ||
                !v["file"].is_string() || !v["colorspace"].is_string() || v.size() != 2)
                bad(file, at,
                    "expected {\"file\": \"<name>.exr\", \"colorspace\": \"<OCIO space>\"}");
            c.reference_file = (dir / v["file"].get<std::string>()).string();
            c.reference_colorspace = v["colorspace"].get<std::string>();
        } else if (k == "thresholds") {
            if (!v.is_object()) bad(file, at, "expected an object");
            for (const auto& [tk, tv] : v.items()) {
                if (tk == "native_vs_povray")
                    c.vs_povray = read_thresholds(tv, file, at + "/" + tk);
                else if (tk == "native_vs_reference")
                    c.vs_reference = read_thresholds(tv, file, at + "/" + tk);
                else if (tk == "native_vs_handwritten")
                    c.vs_handwritten = read_thresholds(tv, file, at + "/" + tk);
                else
                    bad(file, at + "/" + tk,
                        "unknown key (expected native_vs_povray, native_vs_reference, "
                        "native_vs_handwritten)");
            }
            if (!v.contains("native_vs_povray")) bad(file, at, "expected native_vs_povray");
            if (j.contains("reference") != v.contains("native_vs_reference"))
                bad(file, at + "/native_vs_reference",
                    j.contains("reference") ? "missing: a reference needs its thresholds"
                                            : "given without a reference to compare with");
        } else if (k == "study") {
            c.study = read_study(v, file, at);
        } else if (k == "handwritten_pov") {
            // A file of the case's own folder: a case never reaches outside it.
            const std::string name = v.is_string() ? v.get<std::string>() : "";
            if (name.empty() || name.find('/') != std::string::npos || name[0] == '.' ||
                fs::path(name).extension() != ".pov")
                bad(file, at, "expected the name of a .pov file in the case's folder");
            c.handwritten_pov = (dir / name).string();
        } else {
            bad(file, at,
                "unknown key (expected description, scene, spp, reference, thresholds, study, "
                "handwritten_pov)");
        }
    }
    const bool hw_thresholds = j.contains("thresholds") && j["thresholds"].is_object() &&
                               j["thresholds"].contains("native_vs_handwritten");
    if (c.handwritten_pov.empty() == hw_thresholds)
        bad(file, "/thresholds/native_vs_handwritten",
            c.handwritten_pov.empty() ? "given without a handwritten_pov to compare with"
                                      : "missing: a handwritten_pov needs its thresholds");
    // Without a reference, the hand-written scene is what POV-Ray renders independently (the
    // library cases: POV-Ray's own include file, which nothing here wrote).
    if (c.reference_file.empty() && c.handwritten_pov.empty())
        bad(file, "/reference", "missing: a case needs a reference or a handwritten_pov");
    if (!j.contains("thresholds")) bad(file, "/thresholds", "missing");
    return c;
}

namespace {

CaseSpec read_case(const fs::path& dir) {
    const std::string file = (dir / "case.json").string();
    check_input_file(file, "case file", kMaxJsonFileBytes);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_case(text.str(), file, dir.string());
}

std::string now_utc() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

void set_diff_images(Comparison& cmp, const DiffImages& d) {
    cmp.heatmap = d.heatmap;
    cmp.mask = d.mask;
    cmp.diff_exr = d.diff_exr;
    cmp.heatmap_scale = d.scale;
}

// Runs one case; every failure inside it is recorded in the report, not thrown.
CaseReport run_case(const CaseSpec& c, const ValidateOptions& opts, const fs::path& out,
                    const ColorManager& cm, const PovrayRunner& pov,
                    const PovrayOptions& pov_options, PovNoiseSource& pov_noise,
                    const Registry& reg) {
    CaseReport r;
    r.name = c.name;
    r.description = c.description;
    r.reference_colorspace = c.reference_colorspace;
    const fs::path dir = out / "cases" / c.name;
    const std::string rel = "cases/" + c.name + "/";
    fs::create_directories(dir);
    auto error = [&](const std::string& msg) {
        r.status = "error";
        r.messages.push_back(msg);
        return r;
    };

    Scene scene;
    std::string pov_text;
    TextureCache textures(cm);  // one read per texture for both the bakes and the native render
    try {
        scene = load_scene_file(c.scene_file, reg);
        // Textures POV-Ray cannot decode as they are get a linear copy beside scene.pov.
        PovExport pov = export_povray_to(scene, dir.string(), reg);
        check_pov_images(textures, pov.images, pov.bakes);
        write_pov_bakes(textures, pov.bakes);
        pov_text = std::move(pov.text);
    } catch (const InputError& e) {
        return error(e.what());
    }
    detail::write_text_atomic((dir / "scene.pov").string(), pov_text);
    r.pov = rel + "scene.pov";

    // Native render.
    RenderOptions ro;
    ro.spp = c.spp;
    ro.threads = opts.threads;
    ro.specialize = opts.specialize;
    ro.textures = &textures;
    ro.pov_noise = &pov_noise;
    RenderStats stats;
    const Image native = render(scene, ro, &stats, reg);
    r.native_s = stats.seconds;
    write_exr((dir / "native.exr").string(), native, ExrPixel::Float, kPovrayOutputSpace);
    write_png8((dir / "native.png").string(), cm.to_display(native));
    r.image_native = rel + "native.exr";
    r.preview_native = rel + "native.png";

    // The viewer's pointer read-out: the linear images as compared (the reference converted).
    Image reference;
    auto write_pixels = [&](const Image* povray = nullptr) {
        std::vector<std::pair<std::string, const Image*>> imgs{{"native", &native}};
        if (povray && povray->width == native.width && povray->height == native.height)
            imgs.emplace_back("povray", povray);
        if (reference.width == native.width && reference.height == native.height)
            imgs.emplace_back("reference", &reference);
        detail::write_text_atomic((dir / "pixels.js").string(), pixel_script(c.name, imgs));
        r.pixels = rel + "pixels.js";
    };

    // Reference: rewritten only on request, converted from its declared space when read.
    const bool has_reference = !c.reference_file.empty();
    if (has_reference && !cm.has_space(c.reference_colorspace))
        return error(c.dir + "/case.json: /reference/colorspace: unknown OCIO colour space '" +
                     c.reference_colorspace + "' in " + cm.config_path());
    if (opts.update_references && has_reference) {
        Image ref = native;
        cm.from_scene_linear(ref, c.reference_colorspace);
        write_exr(c.reference_file, ref, ExrPixel::Float, c.reference_colorspace);
        r.messages.push_back("reference rewritten from this native render (" +
                             c.reference_colorspace + ")");
    }
    if (!has_reference) {
        // Compared with POV-Ray's renders alone.
    } else if (fs::exists(c.reference_file)) {
        Image ref = read_image(c.reference_file);
        fs::copy_file(c.reference_file, dir / "reference.exr",
                      fs::copy_options::overwrite_existing);
        r.image_reference = rel + "reference.exr";
        cm.to_scene_linear(ref, c.reference_colorspace);
        write_png8((dir / "reference.png").string(), cm.to_display(ref));
        r.preview_reference = rel + "reference.png";
        Comparison& cmp = r.native_vs_reference;
        cmp.present = true;
        cmp.thresholds = c.vs_reference;
        if (ref.width != native.width || ref.height != native.height) {
            r.messages.push_back("reference is " + std::to_string(ref.width) + "x" +
                                 std::to_string(ref.height) + ", the render " +
                                 std::to_string(native.width) + "x" +
                                 std::to_string(native.height));
            cmp.present = false;
        } else {
            measure_comparison(cmp, native, ref, cm);
            set_diff_images(cmp,
                            write_diff_images(native, ref, cm, dir.string(), rel, "reference"));
            reference = std::move(ref);
        }
    } else {
        r.messages.push_back("no reference at " + c.reference_file +
                             "; run `specula validate --update-references` to create it");
    }

    // POV-Ray.
    const PovrayResult pr =
        pov.render(pov_text, scene.width, scene.height, (dir / "povray").string());
    r.povray_s = pr.wall_s;
    r.povray_trace_s = pr.trace_s;
    if (!pr.log_path.empty())
        r.povray_log = rel + "povray/" + fs::path(pr.log_path).filename().string();
    if (!pr.ok) {
        write_pixels();
        return error(pr.error);
    }
    r.image_povray = rel + "povray/" + fs::path(pr.image_path).filename().string();
    // With assumed_gamma 1.0 POV-Ray's EXR holds its raw, scene-linear values
    // (docs/povray-semantics.md 13.1); the conversion is an identity today, and the place to change
    // if the working space does.
    Image pov_image = pr.image;
    cm.to_scene_linear(pov_image, kPovrayOutputSpace);
    write_png8((dir / "povray.png").string(), cm.to_display(pov_image));
    r.preview_povray = rel + "povray.png";
    {
        Comparison& cmp = r.native_vs_povray;
        cmp.present = true;
        cmp.thresholds = c.vs_povray;
        // POV-Ray writes half floats (docs/povray-semantics.md 0): compare like with like.
        const Image native_half = round_to_half(native);
        measure_comparison(cmp, native_half, pov_image, cm);
        set_diff_images(cmp,
                        write_diff_images(native_half, pov_image, cm, dir.string(), rel, "povray"));
    }
    if (!c.handwritten_pov.empty()) {
        check_input_file(c.handwritten_pov, "hand-written scene", kMaxJsonFileBytes);
        std::ifstream in(c.handwritten_pov, std::ios::binary);
        if (!in) {
            write_pixels(&pov_image);
            return error(c.handwritten_pov + ": cannot read the hand-written scene");
        }
        std::ostringstream text;
        text << in.rdbuf();
        fs::copy_file(c.handwritten_pov, dir / "handwritten.pov",
                      fs::copy_options::overwrite_existing);
        r.pov_handwritten = rel + "handwritten.pov";
        const PovrayResult hw = pov.render(text.str(), scene.width, scene.height,
                                           (dir / "povray_handwritten").string());
        if (!hw.ok) {
            write_pixels(&pov_image);
            return error("the hand-written " + fs::path(c.handwritten_pov).filename().string() +
                         ": " + hw.error);
        }
        r.image_handwritten =
            rel + "povray_handwritten/" + fs::path(hw.image_path).filename().string();
        Image hw_image = hw.image;
        cm.to_scene_linear(hw_image, kPovrayOutputSpace);
        Comparison& cmp = r.native_vs_handwritten;
        cmp.present = true;
        cmp.thresholds = c.vs_handwritten;
        const Image native_half = round_to_half(native);
        measure_comparison(cmp, native_half, hw_image, cm);
        set_diff_images(
            cmp, write_diff_images(native_half, hw_image, cm, dir.string(), rel, "handwritten"));
    }
    write_pixels(&pov_image);

    auto judge = [&](Comparison& cmp, const std::string& what) {
        if (!cmp.present) return false;
        if (std::string why = judge_comparison(cmp, what); !why.empty())
            r.messages.push_back(std::move(why));
        return cmp.pass;
    };
    const bool ok_pov = judge(r.native_vs_povray, "native vs POV-Ray");
    const bool ok_ref = !has_reference || judge(r.native_vs_reference, "native vs reference");
    const bool ok_hw = !r.native_vs_handwritten.present ||
                       judge(r.native_vs_handwritten, "native vs the hand-written POV-Ray scene");
    if (has_reference && !r.native_vs_reference.present)
        return error(r.messages.empty() ? "no reference" : r.messages.back());
    bool ok_study = true;
    if (c.study.present) {
        try {
            r.study = run_study(c.study, c.dir + "/case.json", c.scene_file, dir.string(), rel, cm,
                                pov_options, ro, reg);
        } catch (const InputError& e) {
            return error(e.what());
        }
        for (const StudyRow& row : r.study.rows) {
            if (!row.message.empty())
                r.messages.push_back("study row " + row.name + ": " + row.message);
            if (!row.pass && row.message.empty()) {
                std::ostringstream s;
                s << "study row " << row.name << ": mean_abs vs truth " << row.vs_truth.mean_abs
                  << " (";
                if (row.bound_min >= 0)
                    s << "min " << row.bound_min << (row.bound >= 0 ? ", " : "");
                if (row.bound >= 0) s << "max " << row.bound;
                s << ")";
                r.messages.push_back(s.str());
            }
        }
        ok_study = r.study.pass();
    }
    r.status = ok_pov && ok_ref && ok_hw && ok_study ? "pass" : "fail";
    return r;
}

}  // namespace

bool ValidateResult::all_pass() const {
    return std::all_of(cases.begin(), cases.end(),
                       [](const CaseReport& c) { return c.status == "pass"; });
}

std::vector<CaseSpec> load_suite(const std::string& suite_dir) {
    std::error_code ec;
    if (!fs::is_directory(suite_dir, ec))
        throw InputError(suite_dir + ": not a directory (expected a validation suite)");
    std::vector<CaseSpec> cases;
    for (const auto& e : fs::directory_iterator(suite_dir))
        if (e.is_directory() && fs::exists(e.path() / "case.json"))
            cases.push_back(read_case(e.path()));
    std::sort(cases.begin(), cases.end(),
              [](const CaseSpec& a, const CaseSpec& b) { return a.name < b.name; });
    if (cases.empty()) throw InputError(suite_dir + ": no case folders (each needs a case.json)");
    return cases;
}

namespace {

struct Fnv1a {
    std::uint64_t h = 14695981039346656037ull;
    void add(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i)
            h = (h ^ p[i]) * 1099511628211ull;
    }
    void add(const std::string& s) { add(s.data(), s.size() + 1); }  // with its terminator
    void add_file(const fs::path& p) {
        check_input_file(p.string(), "suite file", kMaxImageFileBytes);
        std::ifstream in(p, std::ios::binary);
        if (!in) throw InputError(p.string() + ": cannot read (hashing the suite)");
        char buf[1 << 16];
        std::uint64_t size = 0;
        while (in.read(buf, sizeof buf) || in.gcount() > 0) {
            add(buf, std::size_t(in.gcount()));
            size += std::uint64_t(in.gcount());
        }
        add(&size, sizeof size);
    }
};

}  // namespace

std::string suite_digest(const std::vector<CaseSpec>& cases) {
    Fnv1a f;
    for (const CaseSpec& c : cases) {
        f.add(c.name);
        const fs::path dir(c.dir);
        std::vector<fs::path> files;
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& p : files) {
            f.add(fs::relative(p, dir).generic_string());
            f.add_file(p);
        }
        // A scene or reference outside the folder counts too; one not there yet (a reference
        // to be created by --update-references) counts by its name alone.
        for (const std::string& extra : {c.scene_file, c.reference_file}) {
            if (extra.empty()) continue;
            const fs::path rel = fs::path(extra).lexically_relative(dir);
            if (rel.empty() || *rel.begin() == "..") {
                f.add(extra);
                if (fs::is_regular_file(extra)) f.add_file(extra);
            }
        }
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
    return std::string("fnv1a64:") + hex;
}

ValidateResult run_validation(const ValidateOptions& opts, const Registry& reg) {
    std::vector<CaseSpec> cases = load_suite(opts.suite_dir);
    if (!opts.only.empty()) {
        for (const std::string& want : opts.only)
            if (std::none_of(cases.begin(), cases.end(),
                             [&](const CaseSpec& c) { return c.name == want; })) {
                std::string names;
                std::vector<std::string> known;
                for (const CaseSpec& c : cases) {
                    names += (names.empty() ? "" : ", ") + c.name;
                    known.push_back(c.name);
                }
                throw InputError("--case: no case named '" + printable(want) + "' in " +
                                 opts.suite_dir + did_you_mean(want, known, '\'') +
                                 " (cases: " + names + ")");
            }
        std::erase_if(cases, [&](const CaseSpec& c) {
            return std::find(opts.only.begin(), opts.only.end(), c.name) == opts.only.end();
        });
    }
    if (opts.jobs < 0) throw InputError("--jobs: expected a number >= 0 (0: one per core)");
    ValidateResult res;
    RunInfo& run = res.meta.run;
    run.present = true;
    run.specialize = opts.specialize;
    run.update_references = opts.update_references;
    run.shard = opts.shard;
    for (const CaseSpec& c : cases)
        run.selection.push_back(c.name);
    // Before any reference is rewritten: the digest is of the suite as it was given.
    run.suite_digest = suite_digest(cases);
    {
        std::vector<CaseSpec> mine;
        for (std::size_t i : shard_positions(cases.size(), opts.shard))
            mine.push_back(std::move(cases[i]));
        cases = std::move(mine);
    }

    const ColorManager cm = opts.ocio_config.empty()
                                ? ColorManager::from_environment(SPECULA_DEFAULT_OCIO_CONFIG)
                                : ColorManager(opts.ocio_config);
    PovrayOptions po;
    po.binary = opts.povray_binary;
    po.timeout_s = opts.povray_timeout_s;
    po.threads = opts.threads;
    const PovrayRunner pov(po);
    PovrayNoiseSource pov_noise(po);  // measured or read from the cache when a case needs it

    const fs::path out = fs::absolute(opts.out_dir);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out))
        throw InputError(opts.out_dir + ": cannot create the output directory: " + ec.message());

    res.meta.specula_version = SPECULA_VERSION;
    res.meta.povray_version = pov.version().empty() ? "not found" : pov.version();
    res.meta.povray_command = pov.binary();
    res.meta.ocio_config = cm.config_path();
    res.meta.suite_dir = fs::absolute(opts.suite_dir).string();
    res.meta.created_utc = now_utc();

    // Each case is independent (its own folder, scene, texture cache and POV-Ray process), so
    // workers take the next case in suite order and put its report in that case's slot: the
    // report comes out in suite order whatever finishes first.
    const std::size_t n = cases.size();
    res.cases.resize(n);
    std::atomic<std::size_t> next{0};
    std::atomic<int> done{0};
    std::mutex progress_mutex;
    // Cleared for a case that an interrupt may have cut short (its POV-Ray killed): the
    // report of an interrupted run holds the cases that finished whole, and only those.
    std::vector<char> whole(n, 0);
    auto worker = [&] {
        for (std::size_t i; !detail::interrupted() && (i = next++) < n;) {
            if (opts.progress) {
                const std::lock_guard<std::mutex> lock(progress_mutex);
                opts.progress(done.load(), int(n), cases[i].name);
            }
            // Whatever goes wrong inside one case (a bad spp, a full disk) is that case's
            // error; the other cases still run and the report is still written.
            try {
                res.cases[i] = run_case(cases[i], opts, out, cm, pov, po, pov_noise, reg);
            } catch (const std::exception& e) {
                CaseReport r;
                r.name = cases[i].name;
                r.description = cases[i].description;
                r.status = "error";
                r.messages.push_back(e.what());
                res.cases[i] = r;
            }
            whole[i] = !detail::interrupted();
            ++done;
            if (opts.progress) {  // what finished, for a log that is not a terminal
                const std::lock_guard<std::mutex> lock(progress_mutex);
                opts.progress(done.load(), int(n), cases[i].name + ": " + res.cases[i].status);
            }
        }
    };
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t jobs = std::min<std::size_t>(opts.jobs == 0 ? hw : opts.jobs, n);
    if (jobs <= 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (std::size_t j = 0; j < jobs; ++j)
            pool.emplace_back(worker);
        for (std::thread& t : pool)
            t.join();
    }
    if (detail::interrupted()) {
        run.interrupted = true;
        std::vector<CaseReport> kept;
        for (std::size_t i = 0; i < n; ++i)
            if (whole[i]) kept.push_back(std::move(res.cases[i]));
        res.cases = std::move(kept);
    } else if (opts.progress) {
        opts.progress(int(n), int(n), "");
    }
    if (opts.before_report) opts.before_report(res.meta, res.cases);
    write_report(out.string(), res.meta, res.cases);
    res.report_html = (out / "report.html").string();
    res.report_json = (out / "report.json").string();
    return res;
}

}  // namespace specula
