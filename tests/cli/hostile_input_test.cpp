// SPDX-License-Identifier: Apache-2.0
// The `specula` command against input that is not what it claims: files that are FIFOs or
// devices, textures the export would name to POV-Ray unread, numeric options of "nan", and an
// output that would replace an input. Each is one message, exit 2, and nothing written.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "support/address_sanitizer.h"
#include "support/shell.h"

namespace fs = std::filesystem;

namespace {

using specula::testing::CmdRun;
using specula::testing::quote;
using specula::testing::slurp;

class Hostile : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("specula_hostile_" + std::string(info->name()) + "_" + std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // `timeout` bounds a run that would hang, so a regression fails instead of stalling ctest.
    CmdRun run(const std::string& args) {
        return specula::testing::run_shell(dir, "timeout 60 " SPECULA_CLI " " + args, "cli");
    }

    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name, std::ios::binary) << text;
        return (dir / name).string();
    }

    static std::string scene(const std::string& object) {
        return R"({"image": {"width": 8, "height": 6},
  "camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
  "lights": [{"type": "point", "position": [2, 3, 4]}],
  "materials": {"m": {"color": [0.8, 0.1, 0.1], "lambert": {"kd": 0.6}}},
  "objects": [)" +
               object + "]}";
    }
    static std::string sphere() {
        return R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})";
    }
    static std::string mesh(const std::string& file) {
        return R"({"type": "mesh", "file": ")" + file + R"(", "material": "m"})";
    }
    static std::string textured(const std::string& file, const std::string& extra = "") {
        std::string s = scene(sphere());
        const std::string constant = R"("color": [0.8, 0.1, 0.1])";
        s.replace(s.find(constant), constant.size(),
                  R"("color": {"pattern": "image", "file": ")" + file +
                      R"(", "colorspace": "srgb_texture")" + extra + "}");
        return s;
    }

    void write_png(const fs::path& file, const std::string& format = "") {
        const std::string name = file.string();
        auto out =
            format.empty() ? OIIO::ImageOutput::create(name) : OIIO::ImageOutput::create(format);
        ASSERT_TRUE(out) << OIIO::geterror();
        const unsigned char px[2 * 2 * 3] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 1, 2, 3};
        ASSERT_TRUE(out->open(name, OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px));
        ASSERT_TRUE(out->close());
    }

    // Exit 2 with one line holding `what`, and the output not written (what libpng prints
    // itself is folded into the message too).
    void expect_refused(const CmdRun& r, const std::string& what, const fs::path& output) {
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(output)) << output;
    }

    fs::path dir;
};

// A scene, texture, mesh or material library that is a FIFO or a device is refused before it
// is opened (the open of a FIFO would block for ever), a link to one too.
TEST_F(Hostile, FilesThatAreNotRegularFilesAreRefused) {
    ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
    fs::create_symlink("/dev/zero", dir / "zero.obj");
    fs::create_symlink("/dev/urandom", dir / "noise.png");
    const fs::path out = dir / "o.exr";
    expect_refused(run("render " + (dir / "fifo").string() + " -o " + out.string()),
                   "fifo: scene file: is a FIFO; expected a regular file", out);

    std::string s = write("obj.json", scene(mesh("zero.obj")));
    expect_refused(run("render " + s + " -o " + out.string()),
                   "zero.obj: OBJ file: is a character device; expected a regular file", out);
    expect_refused(run("export " + s + " -o " + (dir / "o.pov").string()),
                   "zero.obj: OBJ file: is a character device", dir / "o.pov");

    write("m.obj", "mtllib fifo\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    s = write("mtl.json", scene(mesh("m.obj")));
    expect_refused(run("render " + s + " -o " + out.string()),
                   "fifo: OBJ material library: is a FIFO", out);

    // A suite whose case.json is a FIFO: refused before the suite runs.
    fs::create_directories(dir / "suite/a_case");
    ASSERT_EQ(mkfifo((dir / "suite/a_case/case.json").c_str(), 0600), 0);
    const CmdRun v =
        run("validate --suite " + (dir / "suite").string() + " --out " + (dir / "report").string());
    EXPECT_EQ(v.code, 2) << v.err;
    EXPECT_NE(v.err.find("a_case/case.json: case file: is a FIFO"), std::string::npos) << v.err;

    s = write("tex.json", textured("noise.png"));
    expect_refused(run("render " + s + " -o " + out.string()),
                   "noise.png: texture: is a character device", out);
    expect_refused(run("export " + s + " -o " + (dir / "o.pov").string()),
                   "noise.png: texture: is a character device", dir / "o.pov");
}

// The export opens every image it names: what POV-Ray could not read is refused, with the
// scene and the JSON path, before the .pov is written.
TEST_F(Hostile, ExportOpensTheTexturesItNames) {
    const fs::path pov = dir / "o.pov";
    const std::string where = "/materials/m/color/file: ";
    std::string s = write("s.json", textured("missing.png"));
    expect_refused(run("export " + s + " -o " + pov.string()),
                   s + ": " + where + (dir / "missing.png").string() +
                       ": cannot read texture: file does not exist",
                   pov);
    write("empty.png", "");
    s = write("s.json", textured("empty.png"));
    expect_refused(run("export " + s + " -o " + pov.string()), "expected an image file", pov);
    fs::create_directories(dir / "folder.png");
    s = write("s.json", textured("folder.png"));
    expect_refused(run("export " + s + " -o " + pov.string()), "is a directory", pov);
    write_png(dir / "good.png");
    const std::string png = slurp(dir / "good.png");
    write("cut.png", png.substr(0, png.size() / 2));
    s = write("s.json", textured("cut.png"));
    expect_refused(run("export " + s + " -o " + pov.string()), "cut.png: ", pov);

    // A JPEG named .png: POV-Ray would read it as the PNG its keyword says.
    write_png(dir / "photo.png", "jpeg");
    s = write("s.json", textured("photo.png"));
    expect_refused(run("export " + s + " -o " + pov.string()),
                   "photo.png: its content is jpeg, but its name says png", pov);

    s = write("s.json", textured("good.png"));
    const CmdRun r = run("export " + s + " -o " + pov.string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(pov).find("image_map { png \"" + (dir / "good.png").string()),
              std::string::npos);
}

// POV-Ray reads a file name as written (no escapes) and parses at most 255 bytes of it.
TEST_F(Hostile, ExportRefusesFileNamesPovRayCannotReadBack) {
    const fs::path pov = dir / "o.pov";
    write_png(dir / "a\\b.png");
    std::string s = write("s.json", textured("a\\\\b.png"));
    expect_refused(run("export " + s + " -o " + pov.string()),
                   "POV-Ray reads file names without escapes", pov);
    const fs::path deep = dir / std::string(240, 'd');
    fs::create_directories(deep);
    write_png(deep / "t.png");
    s = write("s.json", textured((deep / "t.png").string()));
    expect_refused(run("export " + s + " -o " + pov.string()),
                   "POV-Ray parses file names of at most 255 bytes", pov);
}

// POV-Ray's color_map holds 256 entries; a longer map is refused by the export, naming it.
TEST_F(Hostile, ExportRefusesAColourMapPovRayCannotHold) {
    for (int n : {256, 257}) {
        std::string map;
        for (int i = 0; i < n; ++i)
            map += (i ? ", " : "") + std::string("[") + std::to_string(i / double(n - 1)) +
                   ", [0.5, 0.5, 0.5]]";
        std::string s = scene(sphere());
        const std::string constant = R"("color": [0.8, 0.1, 0.1])";
        s.replace(s.find(constant), constant.size(),
                  R"("color": {"pattern": "gradient", "map": [)" + map + "]}");
        const std::string file = write("s.json", s);
        const CmdRun r = run("export " + file + " -o " + (dir / "o.pov").string());
        if (n == 256) {
            EXPECT_EQ(r.code, 0) << r.err;
            fs::remove(dir / "o.pov");
        } else {
            expect_refused(r,
                           file +
                               ": /materials/m/color/map: 257 map entries; POV-Ray's "
                               "color_map holds at most 256",
                           dir / "o.pov");
        }
    }
}

// Coordinates are bounded in an OBJ as in a scene, and its faces must be whole indices.
TEST_F(Hostile, ObjLinesAreCheckedAsTheRenderNeedsThem) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const struct {
        std::string obj, message;
    } bad[] = {
        {"v 1e308 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "bad.obj:1: `v` has a coordinate beyond 1e15"},
        {tri + "vt 1e308 0\nf 1/1 2/1 3/1\n", "bad.obj:4: `vt` has a coordinate beyond 1e15"},
        {tri + "f 1.5 2 3\n", "bad.obj:4: face corner `1.5`: expected whole, non-zero"},
        {tri + "f 1 2 99999999999999999999\n", "bad.obj:4: face corner `99999999999999999999`"},
        {"v 0 0 0\rv 1 0 0\rv 0 nan 0\rf 1 2 3\r",
         "bad.obj:3: `v` has a coordinate that is not a finite number"},
    };
    for (const auto& b : bad) {
        write("bad.obj", b.obj);
        const std::string s = write("s.json", scene(mesh("bad.obj")));
        for (const char* cmd : {"render", "export"}) {
            const fs::path out = dir / (std::string("o.") + (cmd[0] == 'r' ? "exr" : "pov"));
            expect_refused(run(std::string(cmd) + " " + s + " -o " + out.string()), b.message, out);
        }
    }
    // A polygon of 10^5 corners would take tinyobjloader half a minute to triangulate.
    std::string big;
    std::string face = "f";
    for (int i = 0; i < 100000; ++i) {
        const double a = 6.283185307179586 * i / 100000;
        big += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
        face += " " + std::to_string(i + 1);
    }
    write("bad.obj", big + face + "\n");
    const std::string s = write("s.json", scene(mesh("bad.obj")));
    expect_refused(run("render " + s + " -o " + (dir / "o.exr").string()),
                   "bad.obj:100001: a face with more than 256 corners", dir / "o.exr");
}

// Segments and rings are bounded each, and their product too (10^10 quads otherwise).
TEST_F(Hostile, TessellationIsBoundedAsAProduct) {
    const std::string s =
        write("s.json", scene(R"({"type": "mesh", "source": "uv_sphere", "segments": 100000,
                            "rings": 100000, "material": "m"})"));
    expect_refused(run("render " + s + " -o " + (dir / "o.exr").string()),
                   "100000 segments x 100000 rings = 10000000000 quads; expected at most 10000000",
                   dir / "o.exr");
}

// Every numeric option refuses nan and inf (a nan timeout would switch the timeout off), and
// a resolution beyond int is refused, not wrapped.
TEST_F(Hostile, NumericOptionsRefuseNan) {
    // Each run would stop at once on its other arguments (no such case, suite or folder) if
    // the value were accepted, with another message.
    const std::string none = (dir / "none").string();
    for (const std::string& args : std::vector<std::string>{
             "validate --case none --povray-timeout nan",
             "validate --case none --povray-timeout inf", "validate --case none --tolerance nan",
             "bench --suite " + none + " --timeout nan",
             "report compare " + none + " " + none + " --tolerance nan",
             "report merge " + none + " --out " + none + " --tolerance -inf",
             "bench --suite " + none + " --resolution 4294967297x1"}) {
        const CmdRun r = run(args);
        EXPECT_EQ(r.code, 2) << args << ": " << r.err;
        const bool named = r.err.find("expected a finite number") != std::string::npos ||
                           r.err.find("4294967297x1: expected WxH") != std::string::npos;
        EXPECT_TRUE(named) << args << ": " << r.err;
    }
}

// A value echoed in a message is shown escaped, whatever layer wrote the message: a colour
// space with a newline and an escape sequence stays on the one line.
TEST_F(Hostile, EchoedValuesAreEscaped) {
    std::string s = textured("t.png");
    s.replace(s.find("srgb_texture"), 12, "x\\n\\u001b[2Jy");
    write_png(dir / "t.png");
    const std::string file = write("s.json", s);
    expect_refused(run("render " + file + " -o " + (dir / "o.exr").string()),
                   "unknown colour space 'x\\u000a\\u001b[2Jy'", dir / "o.exr");
}

// An empty output name is bad input (exit 2), not an internal error.
TEST_F(Hostile, EmptyOutputNamesAreBadInput) {
    const std::string s = write("s.json", scene(sphere()));
    CmdRun r = run("export " + s + " -o ''");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("-o: expected the name of a .pov file"), std::string::npos) << r.err;
    r = run("validate --case none --out ''");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--out: expected the name of a folder"), std::string::npos) << r.err;
    r = run("report merge " + (dir / "none").string() + " --out ''");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--out: expected the name of a folder"), std::string::npos) << r.err;
}

// An output never replaces an input: the scene or an image the scene names.
TEST_F(Hostile, ExportNeverReplacesItsInput) {
    // A scene file named like SDL passes the extension check; the output still never
    // replaces it.
    const std::string s = write("s.pov", scene(sphere()));
    const std::string before = slurp(s);
    CmdRun r = run("export " + s + " -o " + s);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("the output is the scene file itself"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(s), before);

    write_png(dir / "t.png");
    const std::string t = write("t.json", textured("t.png"));
    const std::string image = slurp(dir / "t.png");
    r = run("export " + t + " -o " + quote((dir / "t.png").string()));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("expected an output name ending in .pov"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir / "t.png"), image);
}

// A texture or environment map whose header asks for more than the process may allocate,
// texels and filter table together, is refused from the header (a 15-byte file declaring
// 16384^2), with the cost and the limit; the address-space limit makes it so on any machine.
TEST_F(Hostile, TexturesAndTheirTablesAreCheckedAgainstMemory) {
    if (specula::testing::kAddressSanitizer)
        GTEST_SKIP()
            << "AddressSanitizer reserves terabytes of address space: no RLIMIT_AS fits it";
    std::ofstream(dir / "huge.ppm", std::ios::binary) << "P6\n16384 16384\n255\n";
    const std::string limited = "ulimit -v 4194304 && timeout 60 " SPECULA_CLI " render ";
    const fs::path out = dir / "o.exr";
    std::string s = write("sat.json", textured("huge.ppm", R"(, "filter": "sat")"));
    CmdRun r = specula::testing::run_shell(dir, limited + s + " -o " + out.string(), "sat");
    expect_refused(r, "huge.ppm: a 16384x16384 texture with filter 'sat' needs 12.0 GiB", out);
    EXPECT_NE(r.err.find("summed-area table 6.0 GiB (6443237424 bytes)); only "), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("can be allocated (the memory available and the address-space limit, "
                         "ulimit -v)"),
              std::string::npos)
        << r.err;

    std::string env = scene(sphere());
    env.insert(1, R"("environment": {"type": "sphere", "file": "huge.ppm", "filter": "mipmap"},)");
    s = write("env.json", env);
    r = specula::testing::run_shell(dir, limited + s + " -o " + out.string(), "env");
    expect_refused(r, "/environment/file: " + (dir / "huge.ppm").string(), out);
    EXPECT_NE(r.err.find("a 16384x16384 texture with filter 'mipmap' needs 10.0 GiB"),
              std::string::npos)
        << r.err;
}

// A cube cross is 4 x 3 square cells: another aspect is refused by render and export alike,
// with the file, its size and what would do.
TEST_F(Hostile, ACubeCrossMustBeFourByThree) {
    auto out = OIIO::ImageOutput::create((dir / "strip.png").string());
    ASSERT_TRUE(out);
    const std::vector<unsigned char> px(8 * 6 * 3, 128);  // enough for both images
    ASSERT_TRUE(
        out->open((dir / "strip.png").string(), OIIO::ImageSpec(12, 2, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    ASSERT_TRUE(out->close());
    std::string env = scene(sphere());
    env.insert(1, R"("environment": {"type": "cube", "file": "strip.png"},)");
    const std::string s = write("cube.json", env);
    const std::string expected = "/environment/file: " + (dir / "strip.png").string() +
                                 ": a cube cross is 4 x 3 square cells (POV-Ray's warp { cubic "
                                 "}); the image is 12x2, expected a width:height of 4:3 (e.g. "
                                 "4x3), or six \"faces\"";
    expect_refused(run("render " + s + " -o " + (dir / "o.exr").string()), expected, dir / "o.exr");
    expect_refused(run("export " + s + " -o " + (dir / "o.pov").string()), expected, dir / "o.pov");

    // 8x6 is a cross.
    out = OIIO::ImageOutput::create((dir / "cross.png").string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(
        out->open((dir / "cross.png").string(), OIIO::ImageSpec(8, 6, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    ASSERT_TRUE(out->close());
    env = scene(sphere());
    env.insert(1, R"("environment": {"type": "cube", "file": "cross.png"},)");
    const CmdRun r = run("render " + write("cross.json", env) + " -o " + (dir / "o.exr").string());
    EXPECT_EQ(r.code, 0) << r.err;
}

// What libpng prints itself (OpenImageIO leaves it libpng's default handlers) is folded into
// the message: a corrupt PNG is one line of stderr, naming the file, for render and export.
TEST_F(Hostile, ACorruptPngIsOneLine) {
    write_png(dir / "t.png");
    std::string png = slurp(dir / "t.png");
    // Past the header: the pixel data's CRC no longer matches, and libpng says so itself.
    for (std::size_t i = 40; i < png.size() - 12; ++i)
        png[i] = char(png[i] ^ 0x5a);
    std::ofstream(dir / "bad.png", std::ios::binary) << png;
    std::ofstream(dir / "cut.png", std::ios::binary) << png.substr(0, 40);
    for (const char* name : {"bad.png", "cut.png"}) {
        const std::string s = write("s.json", textured(name));
        for (const std::string& cmd :
             {std::string("render ") + s + " -o " + (dir / "o.exr").string(),
              std::string("export ") + s + " -o " + (dir / "o.pov").string()}) {
            const CmdRun r = run(cmd);
            EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << cmd << "\n" << r.err;
            EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
        }
    }
}

}  // namespace
