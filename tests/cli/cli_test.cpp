// SPDX-License-Identifier: Apache-2.0
// The `specula` command as a user meets it: bad input gives one clear message on stderr and
// exit code 2, and nothing half-written is left behind.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

struct CliRun {
    int code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("specula_cli_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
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
    EXPECT_NE(r.err.find("s.json: malformed JSON: number overflow parsing '1e999'"),
              std::string::npos)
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

TEST_F(Cli, HelpForEverySubcommand) {
    for (const char* sub :
         {"render", "export", "validate", "report", "report compare", "plugins"}) {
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

}  // namespace
