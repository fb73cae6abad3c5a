// SPDX-License-Identifier: Apache-2.0
// The SDL lexical helpers and render_template: exact, round-tripping numbers, strings that
// cannot be escaped from, and templates that agree exactly with their emitters.
#include "translator/sdl.h"

#include <clocale>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/model/scene.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"
#include "translator/templates.h"

namespace specula {
namespace {

TEST(SdlNumber, ShortestForm) {
    EXPECT_EQ(sdl_number(0.1), "0.1");
    EXPECT_EQ(sdl_number(-3), "-3");
    EXPECT_EQ(sdl_number(1e-7), "1e-07");
    EXPECT_EQ(sdl_number(1e20), "1e+20");
    EXPECT_EQ(sdl_number(40), "40");
    EXPECT_EQ(sdl_number(0.025), "0.025");
    EXPECT_EQ(sdl_number(1.0 / 3.0), "0.3333333333333333");
}

TEST(SdlNumber, ZeroAndNegativeZeroAreBothZero) {
    // "-0" would make otherwise identical scenes differ in text.
    EXPECT_EQ(sdl_number(0.0), "0");
    EXPECT_EQ(sdl_number(-0.0), "0");
}

TEST(SdlNumber, RoundTripsExactly) {
    const double values[] = {0.1,
                             0.2 + 0.1,  // 0.30000000000000004
                             -3,
                             1e-7,
                             1e20,
                             123456.789,
                             -2.5e-300,
                             5e-324,  // the smallest subnormal
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(),
                             1.0 / 3.0,
                             -1234567890123456789.0};
    for (const double v : values) {
        const std::string s = sdl_number(v);
        EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
        // Nothing a POV-Ray number cannot contain.
        EXPECT_EQ(s.find_first_not_of("0123456789+-.e"), std::string::npos) << s;
    }
}

TEST(SdlNumber, IgnoresTheLocale) {
    // A locale with a decimal comma must not leak into SDL; skipped where none is installed.
    const char* old = std::setlocale(LC_ALL, nullptr);
    const std::string saved = old ? old : "C";
    if (!std::setlocale(LC_ALL, "de_DE.UTF-8") && !std::setlocale(LC_ALL, "fr_FR.UTF-8"))
        GTEST_SKIP() << "no locale with a decimal comma installed";
    const std::string s = sdl_number(0.5);
    std::setlocale(LC_ALL, saved.c_str());
    EXPECT_EQ(s, "0.5");
}

TEST(SdlVector, AnglesAndCommas) {
    EXPECT_EQ(sdl_vector({1, -2, 0.5}), "<1, -2, 0.5>");
    EXPECT_EQ(sdl_vector({-0.0, 1e-7, 1e20}), "<0, 1e-07, 1e+20>");
}

TEST(SdlString, QuotesAndEscapes) {
    EXPECT_EQ(sdl_string("scene.png", "output"), "\"scene.png\"");
    EXPECT_EQ(sdl_string("a\"b\\c", "output"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(sdl_string("", "output"), "\"\"");
}

TEST(SdlString, RejectsWhatCannotBeWritten) {
    for (const std::string& bad :
         {std::string("line\nbreak"), std::string("nul\0byte", 8), std::string("tab\there"),
          std::string("caf\xc3\xa9"), std::string("del\x7f")}) {
        try {
            sdl_string(bad, "image path");
            ADD_FAILURE() << "accepted " << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("image path: ", 0), 0u) << e.what();
        }
    }
}

// The closing quote of an SDL literal is the first '"' not preceded by an odd run of '\'.
std::size_t literal_end(const std::string& lit) {
    for (std::size_t i = 1; i < lit.size(); ++i) {
        if (lit[i] == '\\') {
            ++i;  // skip the escaped character
            continue;
        }
        if (lit[i] == '"') return i;
    }
    return std::string::npos;
}

TEST(SdlString, AnInjectionAttemptStaysInsideTheString) {
    const std::string evil = "x\" } #include \"evil";
    // As a material name it never gets near SDL: the scene check refuses it.
    EXPECT_FALSE(is_valid_name(evil));
    // As a string (a path) it is escaped: the literal ends only at its last character.
    const std::string lit = sdl_string(evil, "path");
    EXPECT_EQ(lit, "\"x\\\" } #include \\\"evil\"");
    EXPECT_EQ(literal_end(lit), lit.size() - 1);
    // A trailing backslash cannot escape the closing quote either.
    const std::string lit2 = sdl_string("dir\\", "path");
    EXPECT_EQ(literal_end(lit2), lit2.size() - 1);
}

TEST(IsValidName, Rules) {
    EXPECT_TRUE(is_valid_name("red"));
    EXPECT_TRUE(is_valid_name("_x-1"));
    EXPECT_TRUE(is_valid_name(std::string(64, 'a')));
    EXPECT_FALSE(is_valid_name(std::string(65, 'a')));
    EXPECT_FALSE(is_valid_name(""));
    EXPECT_FALSE(is_valid_name("9lives"));
    EXPECT_FALSE(is_valid_name("-x"));
    EXPECT_FALSE(is_valid_name("a b"));
    EXPECT_FALSE(is_valid_name("a.b"));
}

TEST(SdlIdentifier, PrefixAndDashes) {
    EXPECT_EQ(sdl_identifier("M_", "red"), "M_red");
    EXPECT_EQ(sdl_identifier("M_", "red-metal_2"), "M_red_metal_2");
    // The prefix keeps names clear of SDL keywords such as "sphere".
    EXPECT_EQ(sdl_identifier("M_", "sphere"), "M_sphere");
}

TEST(SdlCommentText, CannotEndTheLine) {
    const std::string t = sdl_comment_text("a\nb\r\nc\x7f");
    EXPECT_EQ(t.find('\n'), std::string::npos);
    EXPECT_EQ(t.find('\r'), std::string::npos);
    EXPECT_EQ(t, "a?b??c?");
    EXPECT_EQ(sdl_comment_text("scenes/a b.json"), "scenes/a b.json");
}

TEST(RenderTemplate, SubstitutesEveryPlaceholder) {
    EXPECT_EQ(
        render_template("sphere { {{c}}, {{r}} } // {{r}}", {{"c", "<0, 0, 0>"}, {"r", "1"}}, "t"),
        "sphere { <0, 0, 0>, 1 } // 1");
}

TEST(RenderTemplate, ValuesAreNotExpandedAgain) {
    // A value that happens to contain braces is text, never a placeholder.
    EXPECT_EQ(render_template("a {{x}} b", {{"x", "{{y}}"}}, "t"), "a {{y}} b");
}

TEST(RenderTemplate, MissingValueIsALogicError) {
    try {
        render_template("a {{x}} {{y}}", {{"x", "1"}}, "shapes/t.pov");
        ADD_FAILURE() << "no error";
    } catch (const std::logic_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("shapes/t.pov"), std::string::npos) << msg;
        EXPECT_NE(msg.find("y"), std::string::npos) << msg;
    }
    EXPECT_THROW(render_template("a {{x", {{"x", "1"}}, "t"), std::logic_error);
}

TEST(RenderTemplate, UnusedValueIsALogicError) {
    try {
        render_template("a {{x}}", {{"x", "1"}, {"extra", "2"}}, "t.pov");
        ADD_FAILURE() << "no error";
    } catch (const std::logic_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("t.pov"), std::string::npos) << msg;
        EXPECT_NE(msg.find("extra"), std::string::npos) << msg;
    }
}

TEST(RenderTemplate, DocumentationLinesAreDropped) {
    const std::string text =
        "//! What this template is for.\n"
        "//! {{x}} in a doc line needs no value.\n"
        "light { {{x}} }\n"
        "// an ordinary comment stays\n";
    EXPECT_EQ(render_template(text, {{"x", "1"}}, "t"),
              "light { 1 }\n// an ordinary comment stays");
}

TEST(BuiltinTemplate, EmbeddedFilesAndMissingOnes) {
    EXPECT_NE(builtin_template("scene.pov").find("#version 3.7;"), std::string::npos);
    EXPECT_NE(builtin_template("terms/phong.pov").find("phong_size"), std::string::npos);
    EXPECT_THROW(builtin_template("terms/nope.pov"), std::logic_error);
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// End to end: a texture file whose name is written to break out of its SDL string
// (quotes, braces, #include, #system, #fopen, comment terminators) is exported with every one
// of those inside a string literal, and a name with a newline is refused.
TEST(SdlString, HostileFileNamesNeverBecomeSdl) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "specula_sdl_hostile";
    fs::remove_all(dir);
    fs::create_directories(dir);
    // '/' cannot be in a file name, so the comment terminators come from the folders:
    // ".../q\" } ... *" + "/" + "* #fopen ..." gives "*/*".
    const std::string evil = "q } #include evil.inc #system { rm } *" + std::string("/") +
                             "* #fopen F passwd read" + "/{.png";
    fs::create_directories((dir / evil).parent_path());
    fs::copy_file(fs::path(SPECULA_TEST_DIR) / "../validation/suite/tex_planar/grid16x8.png",
                  dir / evil);
    const auto scene_with = [&](const std::string& file) {
        std::string quoted;  // as a JSON string
        for (char c : file)
            quoted += c == '"'    ? std::string("\\\"")
                      : c == '\\' ? std::string("\\\\")
                      : c == '\n' ? std::string("\\n")
                                  : std::string(1, c);
        const std::string text =
            R"({"camera": {"location": [0, 0, 5], "look_at": [0, 0, 0]},
                "materials": {"m": {"color": {"pattern": "image", "file": ")" +
            quoted + R"("}, "ambient": {"ka": 1}}},
                "objects": [{"type": "sphere", "radius": 1, "material": "m"}]})";
        return load_scene_text(text, (dir / "s.json").string());
    };
    const std::string pov = export_povray(scene_with(evil));
    // Remove every string literal and comment; what is left is SDL the writer wrote itself.
    std::string code;
    for (std::size_t i = 0; i < pov.size(); ++i) {
        if (pov[i] == '"') {
            i += literal_end(pov.substr(i));
        } else if (pov.compare(i, 2, "//") == 0) {
            i = pov.find('\n', i);
            if (i == std::string::npos) break;
            code += '\n';
        } else {
            code += pov[i];
        }
    }
    EXPECT_NE(pov.find("evil.inc"), std::string::npos) << "the name is not in the export at all";
    EXPECT_NE(pov.find("*/*"), std::string::npos);
    for (const char* bad : {"evil", "#system", "#fopen", "passwd", "*/", "/*", "rm }"})
        EXPECT_EQ(code.find(bad), std::string::npos) << bad << " escaped its string:\n" << pov;
    // POV-Ray does not unescape file names, so a quote or a backslash cannot be written in one:
    // the export refuses the name instead of writing SDL that would not read back.
    for (const std::string name : {"q\" #include \"evil.inc\".png", "back\\slash.png"}) {
        fs::copy_file(dir / evil, dir / name);
        try {
            export_povray(scene_with(name));
            ADD_FAILURE() << "exported " << name;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("POV-Ray reads file names without escapes"),
                      std::string::npos)
                << e.what();
        }
    }
    // A newline cannot be written inside an SDL string at all: the export refuses it.
    const std::string newline = "line\n#system {rm}.png";
    fs::copy_file(dir / evil, dir / newline);
    EXPECT_THROW(export_povray(scene_with(newline)), InputError);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace specula
