// SPDX-License-Identifier: Apache-2.0
// The `specula` command as a user meets it: bad input gives one clear message on stderr and
// exit code 2, and nothing half-written is left behind.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "support/address_sanitizer.h"
#include "support/shell.h"

namespace fs = std::filesystem;

namespace {

struct CliRun {
    int code = -1;
    std::string out, err;
};

using specula::testing::slurp;

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        // Suite, test and process in the name: checkouts testing side by side on one machine
        // (and ctest -j) must never share, and delete, each other's folders.
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() / ("specula_cli_" + std::string(info->test_suite_name()) +
                                           "_" + info->name() + "_" + std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    CliRun run(const std::string& args, const std::string& env = "") {
        const std::string cmd = env + " " + SPECULA_CLI + " " + args + " > " +
                                (dir / "stdout").string() + " 2> " + (dir / "stderr").string();
        const int status = std::system(cmd.c_str());
        CliRun r;
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = slurp(dir / "stdout");
        r.err = slurp(dir / "stderr");
        return r;
    }

    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }

    // A valid scene with one hole to fill per test.
    static std::string scene(
        const std::string& material = R"("ambient": {"ka": 0.1}, "lambert": {"kd": 0.6})") {
        return R"({"image": {"width": 16, "height": 12},
  "camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
  "lights": [{"type": "point", "position": [2, 3, 4]}],
  "materials": {"red": {"color": [0.8, 0.1, 0.1], )" +
               material + R"(}},
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "red"}]})";
    }

    fs::path dir;
};

TEST_F(Cli, RendersExrAndPng) {
    const std::string s = write("s.json", scene());
    CliRun r = run("render " + s + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "o.exr"));
    r = run("render " + s + " -o " + (dir / "o.png").string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "o.png"));
}

TEST_F(Cli, MeshByScanlineAndANonFiniteObjIsExitTwo) {
    const std::string mesh = R"({"image": {"width": 16, "height": 12},
  "camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
  "lights": [{"type": "point", "position": [2, 3, 4]}],
  "materials": {"red": {"color": [0.8, 0.1, 0.1], "lambert": {"kd": 0.6}}},
  "objects": [{"type": "mesh", "source": "uv_sphere", "shading": "gouraud", "material": "red"}]})";
    const std::string s = write("m.json", mesh);
    CliRun r = run("render " + s + " -o " + (dir / "o.exr").string() + " --renderer scanline");
    EXPECT_EQ(r.code, 0) << r.err;
    // 2 x 32 segments x 15 rings of quads (the default 32 x 16, fans at the poles).
    EXPECT_NE(r.out.find("scanline: 960 triangles drawn, 0 skipped"), std::string::npos) << r.out;
    write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
    const std::string b = write("b.json", scene());
    std::string text = slurp(b);
    const std::string sphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1,)";
    text.replace(text.find(sphere), sphere.size(), R"({"type": "mesh", "file": "bad.obj",)");
    write("b.json", text);
    r = run("render " + b + " -o " + (dir / "b.exr").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("b.json: /objects/0/file: " + (dir / "bad.obj").string() +
                         ":3: `v` has a coordinate that is not a finite number"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "b.exr"));
}

TEST_F(Cli, MalformedJson) {
    const std::string s = write("s.json", "{\n  \"image\": {\"width\": 16,,}\n}");
    const CliRun r = run("render " + s + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("s.json: line 2, column"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.exr"));
}

TEST_F(Cli, NaNIsNotJson) {
    const std::string s = write("s.json", scene(R"("lambert": {"kd": NaN})"));
    const CliRun r = run("render " + s + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;
}

TEST_F(Cli, UnknownPlugin) {
    const std::string s = write("s.json", scene(R"("phnog": {"ks": 0.5})"));
    const CliRun r = run("render " + s + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("s.json: /materials/red/phnog: unknown key"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("phong"), std::string::npos) << "lists the known plugins: " << r.err;
}

TEST_F(Cli, ParameterOutOfRange) {
    const std::string s = write("s.json", scene(R"("phong": {"ks": 0.5, "ns": -3})"));
    const CliRun r = run("export " + s + " -o " + (dir / "o.pov").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("s.json: /materials/red/phong/ns: expected a number >= 0, got -3"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.pov"));
}

TEST_F(Cli, OverflowingNumberIsRejected) {
    const std::string s = write("s.json", scene(R"("lambert": {"kd": 1e999})"));
    const CliRun r = run("render " + s + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 2);
    // The JSON parser itself refuses it, before any path is known, and says which number.
    EXPECT_NE(r.err.find("malformed JSON: number overflow parsing '1e999'"), std::string::npos)
        << r.err;
}

TEST_F(Cli, MissingSceneFile) {
    const CliRun r =
        run("render " + (dir / "nope.json").string() + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("nope.json: cannot open scene file"), std::string::npos) << r.err;
}

TEST_F(Cli, UnwritableOutput) {
    const std::string s = write("s.json", scene());
    CliRun r = run("render " + s + " -o " + (dir / "missing_dir" / "o.exr").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("o.exr: cannot write"), std::string::npos) << r.err;
    r = run("export " + s + " -o " + (dir / "missing_dir" / "o.pov").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("o.pov"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "missing_dir"));
}

TEST_F(Cli, WrongOutputExtension) {
    const std::string s = write("s.json", scene());
    const CliRun r = run("render " + s + " -o " + (dir / "o.tiff").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("expected an output name ending in .exr or .png"), std::string::npos);
}

TEST_F(Cli, BadUsage) {
    EXPECT_EQ(run("").code, 2);
    EXPECT_EQ(run("frobnicate").code, 2);
    const std::string s = write("s.json", scene());
    EXPECT_EQ(run("render " + s + " -o " + (dir / "o.exr").string() + " --spp 0").code, 2);
    EXPECT_EQ(run("render " + s).code, 2);  // -o is required
}

TEST_F(Cli, RenderToAnErrorTargetStatesItsSamples) {
    const std::string s = write("s.json", scene());
    const std::string o = (dir / "adaptive.exr").string();
    CliRun r = run("render " + s + " -o " + o + " --error-target 0.01 --max-spp 16 --seed 3");
    EXPECT_EQ(r.code, 0) << r.err;
    // The mean samples per pixel stand where a fixed count does (the benchmark reads it).
    EXPECT_NE(r.out.find(" spp, "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("adaptive: error target 0.01, max 16 spp: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" per pixel, estimated RMSE "), std::string::npos) << r.out;
    for (const char* bad : {" --error-target -1", " --error-target 2", " --max-spp 0"})
        EXPECT_EQ(run("render " + s + " -o " + o + bad).code, 2) << bad;
}

// The visibility baseline traces the render's rays, or the floor's (no shadow rays), or the
// camera's alone; the ray set without the baseline is a usage error.
TEST_F(Cli, VisibilityBaselineStatesWhichRaysItTraced) {
    const std::string s = write("s.json", scene());
    const std::string o = (dir / "vis.exr").string();
    const auto counts = [&](const std::string& rays) {
        const CliRun r = run("render " + s + " -o " + o + " --visibility-baseline packets" + rays);
        EXPECT_EQ(r.code, 0) << r.err;
        return r.out;
    };
    const std::string all = counts(""), floor = counts(" --visibility-rays unshadowed");
    EXPECT_NE(all.find("visibility baseline (packets rays, all): "), std::string::npos) << all;
    EXPECT_EQ(all.find(" 0 shadow rays"), std::string::npos) << all;
    EXPECT_NE(floor.find("visibility baseline (packets rays, unshadowed): "), std::string::npos)
        << floor;
    EXPECT_NE(floor.find(" 0 shadow rays"), std::string::npos) << floor;
    EXPECT_NE(counts(" --visibility-rays camera").find(" 0 shadow rays, 0 secondary rays"),
              std::string::npos);
    EXPECT_EQ(run("render " + s + " -o " + o + " --visibility-rays camera").code, 2);
    EXPECT_EQ(run("render " + s + " -o " + o +
                  " --visibility-baseline packets --visibility-rays "
                  "some")
                  .code,
              2);
}

TEST_F(Cli, RenderSetReplacesSceneValues) {
    const std::string s = write("s.json", scene());
    const std::string o = (dir / "set.exr").string();
    CliRun r = run("render " + s + " -o " + o + " --set /image/width=8 --set /image/height=6");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(o + ": 8x6, 1 spp"), std::string::npos) << r.out;
    r = run("render " + s + " -o " + o + " --set /lights/7/color=[1,1,1]");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(s + ": /lights/7/color: no object or array at /lights/7"),
              std::string::npos)
        << r.err;
    r = run("render " + s + " -o " + o + " --set image");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--set image: expected POINTER=VALUE"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpForEverySubcommand) {
    for (const char* sub : {"render", "export", "validate", "report", "report compare",
                            "report merge", "bench", "plugins"}) {
        const CliRun r = run(std::string(sub) + " --help");
        EXPECT_EQ(r.code, 0) << sub;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
    }
}

TEST_F(Cli, ValidateRejectsBadSuiteAndUnknownCase) {
    CliRun r =
        run("validate --suite " + (dir / "nosuite").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
    r = run("validate --case no_such_case --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no case named 'no_such_case'"), std::string::npos) << r.err;
}

TEST_F(Cli, ReportOptionsAreCheckedBeforeAnythingRuns) {
    write("file", "x");
    CliRun r = run("validate --case ambient_only --junit " + (dir / "file" / "j.xml").string() +
                   " --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find((dir / "file" / "j.xml").string() + ": cannot write file"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    r = run("validate --case ambient_only --baseline " + (dir / "nothing").string() + " --out " +
            (dir / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("nothing/report.json: cannot open"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    r = run("validate --tolerance -1 --baseline " + dir.string());
    EXPECT_EQ(r.code, 2);
    r = run("report");  // a group: needs `compare`
    EXPECT_EQ(r.code, 2);
    r = run("report compare " + (dir / "a").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("NEW"), std::string::npos) << r.err;
}

TEST_F(Cli, PovrayMissingIsAnErrorCaseNotACrash) {
    const CliRun r = run("validate --case ambient_only --povray " + (dir / "no-povray").string() +
                         " --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.out.find("ambient_only"), std::string::npos);
    EXPECT_NE(r.out.find("error"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir / "out" / "report.html"));
    EXPECT_TRUE(fs::exists(dir / "out" / "report.json"));
}

TEST_F(Cli, ExternalPluginFromPluginPath) {
    const std::string s =
        write("s.json", scene(R"("brilliant_diffuse": {"kd": 0.7, "brilliance": 3})"));
    CliRun r = run("render " + s + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 2) << "unknown without the plugin path";
    const std::string env = std::string("SPECULA_PLUGIN_PATH=") + SPECULA_PLUGIN_DIR;
    r = run("render " + s + " -o " + (dir / "o.exr").string(), env);
    EXPECT_EQ(r.code, 0) << r.err;
    r = run("export " + s + " -o " + (dir / "o.pov").string(), env);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(dir / "o.pov").find("diffuse 0.7 brilliance 3"), std::string::npos);
    r = run("plugins", env);
    EXPECT_NE(r.out.find("brilliant_diffuse"), std::string::npos);
}

TEST_F(Cli, BadPluginPath) {
    const std::string s = write("s.json", scene());
    CliRun r = run("render " + s + " -o " + (dir / "o.exr").string(),
                   "SPECULA_PLUGIN_PATH=" + (dir / "nodir").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("SPECULA_PLUGIN_PATH"), std::string::npos) << r.err;
    fs::create_directories(dir / "plugins");
    write("plugins/libfake.so", "not an ELF file");
    r = run("render " + s + " -o " + (dir / "o.exr").string(),
            "SPECULA_PLUGIN_PATH=" + (dir / "plugins").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("libfake.so: cannot load plugin library"), std::string::npos) << r.err;
}

// OpenImageIO and OpenColorIO live in the imaging module, loaded only when an image is read, a
// non-EXR image written or a colour converted (imaging/module_api.h). With the module missing,
// everything else still works, which shows it is never loaded there; what needs it fails with
// one message naming the file and where the module belongs, exit 3, and leaves no output.
TEST_F(Cli, ImagingModuleLoadsOnlyWhenAnImageNeedsIt) {
    const std::string missing = (dir / "no_such_module.so").string();
    const std::string env = "SPECULA_IMAGING_MODULE=" + missing;
    const std::string s = write("s.json", scene());
    CliRun r = run("plugins", env);
    EXPECT_EQ(r.code, 0) << r.err;
    r = run("export " + s + " -o " + (dir / "o.pov").string(), env);
    EXPECT_EQ(r.code, 0) << r.err;
    r = run("render " + s + " -o " + (dir / "o.exr").string(), env);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "o.exr"));

    r = run("render " + s + " -o " + (dir / "o.png").string(), env);
    EXPECT_EQ(r.code, 3);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("specula: cannot load the imaging module " + missing + " (", 0), 0u)
        << r.err;
    EXPECT_NE(r.err.find("SPECULA_IMAGING_MODULE"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.png"));
}

// ---- Bad image textures, end to end ----

void write_image(const fs::path& file, int w, int h, OIIO::TypeDesc type, const void* px) {
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(w, h, 3, type))) << out->geterror();
    ASSERT_TRUE(out->write_image(type, px)) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

// One texture the cache must refuse: the file it names (made by `make` in the test's folder,
// or not at all), its declared colour space, and the reason the message must give.
struct BadTexture {
    std::string file, colorspace, reason;
    std::function<void(const fs::path&)> make;
};

std::vector<BadTexture> bad_textures() {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    return {
        {"missing.png", "auto", "cannot read texture: file does not exist", nullptr},
        {"junk.png", "auto", "expected an image file",
         [](const fs::path& f) { std::ofstream(f) << "this is not an image"; }},
        {"fine.png", "rec2020_oops", "unknown colour space 'rec2020_oops'",
         [](const fs::path& f) {
             const unsigned char px[2 * 2 * 3] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 1, 2, 3};
             write_image(f, 2, 2, OIIO::TypeDesc::UINT8, px);
         }},
        {"zero.ppm", "auto", "image is 0x5; expected at least 1x1 texels",
         [](const fs::path& f) { std::ofstream(f, std::ios::binary) << "P6\n0 5\n255\n"; }},
        // A header claiming 10^10 texels and holding none: refused before any allocation.
        {"huge.ppm", "auto", "image header claims 100000x100000",
         [](const fs::path& f) {
             std::ofstream(f, std::ios::binary) << "P6\n100000 100000\n255\n";
         }},
        {"nan.exr", "auto", "channel G is NaN; expected finite values",
         [nan](const fs::path& f) {
             const float px[2 * 1 * 3] = {0.5f, 0.5f, 0.5f, 0.5f, nan, 0.5f};
             write_image(f, 2, 1, OIIO::TypeDesc::FLOAT, px);
         }},
        {"inf.exr", "auto", "channel R is infinite",
         [inf](const fs::path& f) {
             const float px[2 * 1 * 3] = {inf, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
             write_image(f, 2, 1, OIIO::TypeDesc::FLOAT, px);
         }},
    };
}

std::string image_material(const std::string& file, const std::string& colorspace) {
    return R"("color": {"pattern": "image", "file": ")" + file + R"(", "colorspace": ")" +
           colorspace + R"(", "filter": "mipmap"}, "lambert": {"kd": 0.6})";
}

class CliTexture : public Cli {
  protected:
    // `scene()` with the constant colour replaced by the image pattern.
    static std::string image_scene(const std::string& file, const std::string& colorspace) {
        std::string s = scene(image_material(file, colorspace));
        const std::string constant = R"("color": [0.8, 0.1, 0.1], )";
        s.erase(s.find(constant), constant.size());
        return s;
    }
    // Defined below, after the helpers it uses. `acescg`: images read as "auto" are declared
    // ACEScg instead, the colour space the export must bake (and so read).
    void expect_each_bad_texture_refused(const std::string& command, const std::string& out,
                                         bool acescg);
};

int lines(const std::string& s) {
    return int(std::count(s.begin(), s.end(), '\n'));
}

// The folder holds only what the test put there (the scene, the image, the captured streams):
// no output, no partial or temporary file.
void expect_only(const fs::path& dir, const std::vector<std::string>& names) {
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << "left behind: " << n;
    }
}

// Every bad texture through `command` (render or export, writing `out`): exit 2 with one line
// naming the scene, the JSON pointer, the image and the reason; no output, no partial file.
void CliTexture::expect_each_bad_texture_refused(const std::string& command, const std::string& out,
                                                 bool acescg) {
    for (BadTexture b : bad_textures()) {
        SCOPED_TRACE(b.file);
        if (acescg && b.colorspace == "auto") b.colorspace = "acescg";
        if (b.make) b.make(dir / b.file);
        const std::string s = write("s.json", image_scene(b.file, b.colorspace));
        const CliRun r = run(command + " " + s + " -o " + (dir / out).string());
        std::cout << command << ", " << b.file << ": " << r.err;
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_EQ(lines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(s + ": /materials/red/color/file: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(b.file + ": "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(b.reason), std::string::npos) << r.err;
        expect_only(dir, {"s.json", b.file, "stdout", "stderr"});
        fs::remove(dir / b.file);
    }
}

TEST_F(CliTexture, BadImageTextureRenderIsOneMessageAndNoOutput) {
    expect_each_bad_texture_refused("render", "o.exr", false);
}

// The export reads an image only where it bakes a linear copy for POV-Ray (a colour space
// POV-Ray cannot decode, here ACEScg): there the same refusal, and neither .pov nor copy.
TEST_F(CliTexture, BadImageTextureExportIsOneMessageAndNoOutput) {
    expect_each_bad_texture_refused("export", "o.pov", true);
}

// The same scene with a good ACEScg texture exports, baking its copy beside the .pov.
TEST_F(CliTexture, GoodAcescgTextureExportsWithItsBakedCopy) {
    const float px[2 * 1 * 3] = {0.2f, 0.4f, 0.6f, 0.8f, 0.1f, 0.3f};
    write_image(dir / "good.exr", 2, 1, OIIO::TypeDesc::FLOAT, px);
    const std::string s = write("s.json", image_scene("good.exr", "acescg"));
    const CliRun r = run("export " + s + " -o " + (dir / "o.pov").string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "o.pov"));
    EXPECT_TRUE(fs::exists(dir / "texture0_good.exr"));
}

}  // namespace

// -o onto a device, FIFO or symlink: a rename would replace it with a regular file
// (as root, -o /dev/null destroyed /dev/null). Devices and FIFOs are refused, links written
// through.
TEST_F(Cli, OutputOntoFifoIsRefusedAndSymlinkWrittenThrough) {
    const std::string s = write("s.json", scene());
    ASSERT_EQ(mkfifo((dir / "o.exr").c_str(), 0600), 0);
    CliRun r = run("render " + s + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("o.exr: cannot write image: it is not a regular file"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::is_fifo(dir / "o.exr"));
    ASSERT_EQ(mkfifo((dir / "o.pov").c_str(), 0600), 0);
    r = run("export " + s + " -o " + (dir / "o.pov").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(fs::is_fifo(dir / "o.pov"));

    fs::create_directories(dir / "real");
    fs::create_symlink(dir / "real" / "x.exr", dir / "link.exr");
    r = run("render " + s + " -o " + (dir / "link.exr").string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.exr"));
    EXPECT_TRUE(fs::is_regular_file(dir / "real" / "x.exr"));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir / "real"), fs::directory_iterator{}), 1);
}

// A resolution whose pixels cannot be allocated is refused before anything is allocated, with
// the numbers: a 16384x16384 render (6 GiB of pixels) under a 4 GiB address-space limit.
TEST_F(Cli, AnImageThatCannotBeAllocatedIsRefusedWithTheNumbers) {
    if (specula::testing::kAddressSanitizer)
        GTEST_SKIP()
            << "AddressSanitizer reserves terabytes of address space: no RLIMIT_AS fits it";
    std::string text = scene();
    const std::string small = R"("width": 16, "height": 12)";
    text.replace(text.find(small), small.size(), R"("width": 16384, "height": 16384)");
    const std::string s = write("s.json", text);
    const CliRun r = run("render " + s + " -o " + (dir / "o.exr").string(), "ulimit -v 4194304;");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(s + ": /image: a 16384x16384 render needs 6.0 GiB (6442450944 bytes) "
                             "for its pixels"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("can be allocated"), std::string::npos) << r.err;
    expect_only(dir, {"s.json", "stdout", "stderr"});
}

// Killing `validate` must not orphan its POV-Ray: SIGTERM and SIGINT kill the child's process
// group (interrupt.h), and validate then ends with the report of the cases that finished (none
// here: the one case was cut short), exit 128 + the signal; SIGKILL reaches the child through
// PR_SET_PDEATHSIG.
TEST_F(Cli, KilledValidateTakesItsPovrayAlong) {
    const fs::path pids = dir / "pids";
    const fs::path fake = dir / "fake-povray";
    std::ofstream(fake) << "#!/bin/sh\n"
                           "[ \"$1\" = --version ] && { echo 'POV-Ray 3.7.0 (fake)'; exit 0; }\n"
                           "echo $$ >> "
                        << pids.string() << "\nexec sleep 300\n";
    fs::permissions(fake, fs::perms::owner_all);
    // A POV-Ray process still running (a zombie, reparented where nobody reaps, is gone).
    const auto alive = [](pid_t p) {
        std::ifstream stat("/proc/" + std::to_string(p) + "/stat");
        std::string pid, comm, state;
        return stat >> pid >> comm >> state && state != "Z";
    };
    for (int sig : {SIGTERM, SIGINT, SIGKILL}) {
        fs::remove(pids);
        const pid_t cli = fork();
        if (cli == 0) {
            const std::string out = (dir / ("out" + std::to_string(sig))).string();
            const int null = open("/dev/null", O_WRONLY);
            dup2(null, 1);
            dup2(null, 2);
            execl(SPECULA_CLI, SPECULA_CLI, "validate", "--case", "ambient_only", "--povray",
                  fake.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        pid_t child = 0;
        for (int i = 0; i < 400 && !child; ++i) {
            usleep(25000);
            std::ifstream(pids) >> child;
        }
        ASSERT_GT(child, 0) << "the fake POV-Ray never started";
        kill(cli, sig);
        int status = 0;
        waitpid(cli, &status, 0);
        const std::string out = (dir / ("out" + std::to_string(sig))).string();
        if (sig == SIGKILL) {
            EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << sig << ": " << status;
        } else {
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + sig)
                << sig << ": " << status;
            const std::string report = slurp(out + "/report.json");
            EXPECT_NE(report.find("\"interrupted\": true"), std::string::npos) << report;
            EXPECT_EQ(report.find("\"name\": \"ambient_only\""), std::string::npos)
                << "a case cut short is not reported: " << report;
        }
        bool gone = false;
        for (int i = 0; i < 200 && !gone; ++i) {
            gone = !alive(child);
            if (!gone) usleep(10000);
        }
        EXPECT_TRUE(gone) << "POV-Ray " << child << " outlived validate killed by " << sig;
        if (!gone) kill(child, SIGKILL);
    }
}
