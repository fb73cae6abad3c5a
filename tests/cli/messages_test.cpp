// SPDX-License-Identifier: Apache-2.0
// The messages a user meets off the README's path: a misspelt command, option, key, plugin,
// case or scene names the one meant; a file that cannot be opened says why; a clash of names
// names both sides; the plugins table keeps its columns.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/shell.h"

namespace fs = std::filesystem;
using specula::testing::quote;
using specula::testing::slurp;

namespace {

class Messages : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("specula_messages_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
               std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    specula::testing::CmdRun run(const std::string& args, const std::string& env = "") {
        return specula::testing::run_shell(dir, env + " " + SPECULA_CLI + " " + args, "run");
    }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }
    // A valid scene; `material` and `object` are the holes the tests fill.
    std::string scene(const std::string& material = R"("lambert": {"kd": 0.6})",
                      const std::string& object = R"("radius": 1)",
                      const std::string& light = R"("type": "point")") {
        return write("s.json", R"({"image": {"width": 16, "height": 12},
  "camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
  "lights": [{)" + light + R"(, "position": [2, 3, 4]}],
  "materials": {"red": {"color": [0.8, 0.1, 0.1], )" +
                                   material + R"(}},
  "objects": [{"type": "sphere", "center": [0, 0, 0], )" +
                                   object + R"(, "material": "red"}]})");
    }
    std::string out(const char* name) const { return (dir / name).string(); }

    fs::path dir;
};

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(Messages, MisspeltSubcommandIsNamedWithTheNearestOne) {
    auto r = run("rendr s.json -o o.exr");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "specula: unknown command 'rendr' (did you mean 'render'?)");
    EXPECT_HAS(r.err, "commands: render, export, import, validate, report, bench, plugins");
    r = run("report compaer a b");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "report: unknown command 'compaer' (did you mean 'compare'?)");
    r = run("frobnicate");  // nothing near: the list alone
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
    EXPECT_HAS(r.err, "unknown command 'frobnicate'");
}

TEST_F(Messages, MisspeltOptionIsNamedBeforeAMissingRequiredOne) {
    const std::string s = scene();
    auto r = run("render " + s + " --outptu " + out("o.exr"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "specula: render: unknown option '--outptu' (did you mean '--output'?)");
    EXPECT_HAS(r.err, "see specula render --help");
    EXPECT_FALSE(fs::exists(dir / "o.exr"));
    r = run("validate --cases ambient_only --out " + out("v"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "validate: unknown option '--cases' (did you mean '--case'?)");
    // A negative number is a value, not an option.
    r = run("validate --tolerance -1 --baseline " + dir.string());
    EXPECT_EQ(r.err.find("unknown option"), std::string::npos) << r.err;
}

TEST_F(Messages, NonIntegerOptionSaysWhatItExpects) {
    const std::string s = scene();
    auto r = run("render " + s + " -o " + out("o.exr") + " --spp abc");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "--spp: expected an integer in [1, 65536], got 'abc'");
    r = run("render " + s + " -o " + out("o.exr") + " --spp 0");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "--spp: expected an integer in [1, 65536], got '0'");
    r = run("render " + s + " -o " + out("o.exr") + " --threads 2.5");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "--threads: expected an integer in [0, 1024], got '2.5'");
}

TEST_F(Messages, MisspeltSceneKeysAndPluginsAreNamedWithTheNearestOne) {
    auto r = run("render " + scene(R"("colr": [1, 1, 1])") + " -o " + out("o.exr"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "s.json: /materials/red/colr: unknown key");
    EXPECT_HAS(r.err, "(did you mean \"color\"?)");
    r = run("render " + scene(R"("phnog": {"ks": 0.5})") + " -o " + out("o.exr"));
    EXPECT_HAS(r.err, "/materials/red/phnog: unknown key");
    EXPECT_HAS(r.err, "(did you mean \"phong\"?)");
    r = run("render " + scene(R"("phong": {"kss": 0.5})") + " -o " + out("o.exr"));
    EXPECT_HAS(r.err, "/materials/red/phong/kss: unknown parameter");
    EXPECT_HAS(r.err, "(did you mean \"ks\"?)");
    r = run("render " + scene(R"("lambert": {"kd": 0.6})", R"("radus": 1)") + " -o " +
            out("o.exr"));
    EXPECT_HAS(r.err, "/objects/0/radus: unknown key");
    EXPECT_HAS(r.err, "(did you mean \"radius\"?)");
    r = run("render " +
            scene(R"("lambert": {"kd": 0.6})", R"("radius": 1)", R"("type": "pointt")") + " -o " +
            out("o.exr"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "/lights/0/type: unknown light plugin \"pointt\"");
    EXPECT_HAS(r.err, "(did you mean \"point\"?)");
    EXPECT_FALSE(fs::exists(dir / "o.exr"));
}

TEST_F(Messages, UnknownTermFarFromAnyHintsAtThePluginPath) {
    const std::string s = scene(R"("brilliant_diffuse": {"kd": 0.7})");
    const auto r = run("render " + s + " -o " + out("o.exr"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "/materials/red/brilliant_diffuse: unknown key");
    EXPECT_HAS(r.err, "SPECULA_PLUGIN_PATH");
}

TEST_F(Messages, AShapeParameterOffersNoPattern) {
    const auto r = run("render " + scene(R"("lambert": {"kd": 0.6})", R"("radius": "1")") + " -o " +
                       out("o.exr"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "/objects/0/radius: expected");
    EXPECT_EQ(r.err.find("pattern"), std::string::npos) << r.err;
    // A term's number still may follow a pattern, and says so.
    const auto t = run("render " + scene(R"("lambert": {"kd": "1"})") + " -o " + out("o.exr"));
    EXPECT_HAS(t.err, "or a pattern object");
}

TEST_F(Messages, AFileThatCannotBeOpenedSaysWhy) {
    auto r = run("render " + out("nope.json") + " -o " + out("o.exr"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "nope.json: cannot open scene file: No such file or directory");
    const std::string s = scene();
    fs::permissions(s, fs::perms::none);
    if (access(s.c_str(), R_OK) == 0) GTEST_SKIP() << "running as root: permissions do not bind";
    r = run("render " + s + " -o " + out("o.exr"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "s.json: cannot open scene file: Permission denied");
}

TEST_F(Messages, ExportRefusesAnOutputThatIsNotPov) {
    const std::string s = scene();
    for (const char* name : {"x.png", "x.exr", "x.json", "x"}) {
        const auto r = run("export " + s + " -o " + out(name));
        EXPECT_EQ(r.code, 2) << name;
        EXPECT_HAS(r.err, std::string(name) + ": expected an output name ending in .pov");
        EXPECT_FALSE(fs::exists(dir / name)) << name;
    }
}

// The header's command and the printed one write scene.pov.exr, so a native scene.exr beside
// the .pov survives POV-Ray's run.
TEST_F(Messages, ExportNamesAPovrayOutputThatCannotClash) {
    const std::string s = scene();
    auto r = run("render " + s + " -o " + out("scene.exr"));
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string native = slurp(dir / "scene.exr");
    r = run("export " + s + " -o " + out("scene.pov"));
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string cmd =
        "povray +I" + out("scene.pov") + " +O" + out("scene.pov") + ".exr +FE +W16 +H12 -A -D";
    EXPECT_HAS(r.out, "render with: " + cmd);
    EXPECT_HAS(slurp(dir / "scene.pov"),
               "// Render: povray +I<this file> +O<this file>.exr +FE +W16 +H12 -A -D\n");
    if (std::system("command -v povray > /dev/null 2>&1") != 0) GTEST_SKIP() << "no povray";
    const auto p = specula::testing::run_shell(
        dir, "cd " + quote(dir.string()) + " && HOME=" + quote(dir.string()) + " " + cmd, "povray");
    EXPECT_EQ(p.code, 0) << p.err;
    EXPECT_TRUE(fs::exists(dir / "scene.pov.exr"));
    EXPECT_EQ(slurp(dir / "scene.exr"), native) << "POV-Ray overwrote the native render";
}

TEST_F(Messages, APluginRegisteredTwiceNamesBothLibraries) {
    const fs::path lib = fs::path(SPECULA_PLUGIN_DIR) / "libspecula_brilliance.so";
    ASSERT_TRUE(fs::exists(lib)) << lib;
    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    fs::copy_file(lib, dir / "a" / "libone.so");
    fs::copy_file(lib, dir / "b" / "libtwo.so");
    const auto r = run("plugins", "SPECULA_PLUGIN_PATH=" + out("a") + ":" + out("b"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, out("b") +
                          "/libtwo.so: plugin 'brilliant_diffuse' is registered twice: "
                          "first by " +
                          out("a") + "/libone.so");
}

// Within one table the type and default columns start at the same place on every line.
TEST_F(Messages, PluginsTableColumnsAlign) {
    const auto r = run("plugins", std::string("SPECULA_PLUGIN_PATH=") + SPECULA_PLUGIN_DIR);
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream in(r.out);
    std::string line;
    std::set<std::size_t> columns;
    int tables = 0;
    const auto check = [&] {
        EXPECT_LE(columns.size(), 1u) << "a table's default column moves:\n" << r.out;
        columns.clear();
    };
    while (std::getline(in, line)) {
        if (line.rfind("    ", 0) != 0) {
            check();
            ++tables;
            continue;
        }
        columns.insert(line.find("  default "));
    }
    check();
    EXPECT_GT(tables, 10);
}

TEST_F(Messages, UnknownCaseAndBenchSceneAreNamedWithTheNearestOne) {
    auto r = run("validate --case ambient_onyl --out " + out("v"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "no case named 'ambient_onyl'");
    EXPECT_HAS(r.err, "(did you mean 'ambient_only'?)");
    EXPECT_FALSE(fs::exists(dir / "v"));
    r = run("bench --scene nine_sphere --no-povray --out " + out("b"));
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "no benchmark scene 'nine_sphere'");
    EXPECT_HAS(r.err, "(did you mean 'nine_spheres'?)");
    EXPECT_HAS(r.err, "scenes: area_soft_shadows, combined_all");
    EXPECT_FALSE(fs::exists(dir / "b"));
}

TEST_F(Messages, CheckPluginNamesWhatItExpects) {
    auto r = run("check-plugin phnog --count 10");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "no term, light or effect plugin 'phnog' (did you mean 'phong'?)");
    EXPECT_HAS(r.err, "--plugin-path or SPECULA_PLUGIN_PATH");
    r = run("check-plugin phong --count 0");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "--count: expected an integer in [1, 100000000], got '0'");
    r = run("check-plugin phong --seed 18446744073709551616");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err,
               "--seed: expected a whole number from 0 to 18446744073709551615, got "
               "'18446744073709551616'");
    r = run("check-plugin phong --only -3");
    EXPECT_EQ(r.code, 2);
    EXPECT_HAS(r.err, "--only: expected a whole number");
    // The checks can fail on a built-in too: lambert's crand darkens below zero on purpose.
    r = run("check-plugin lambert --count 200");
    EXPECT_EQ(r.code, 1);
    EXPECT_HAS(r.out, "term lambert: property \"non-negative\" fails for seed ");
    EXPECT_HAS(r.out, "reproduce: specula check-plugin lambert --only ");
    r = run("check-plugin phong --seed 7 --count 300");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_HAS(r.out, "term phong: 300 configurations (seed 7), every property holds");
}

}  // namespace
