// SPDX-License-Identifier: Apache-2.0
// Scene files written to break the loader, as a hostile user would: each gives one printable
// message of bounded length, never a crash.
#include <unistd.h>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/load_error.h"

namespace specula {
namespace {

using testing::load_error;

bool printable_line(const std::string& m) {
    for (unsigned char c : m)
        if (c < 0x20 || c == 0x7F) return false;
    return true;
}

TEST(HostileJson, DeepNestingIsRefusedBeforeAnythingRecurses) {
    // 100000 levels crashed render and export (stack overflow in the message's dump()).
    for (int depth : {10000, 100000})
        for (const auto& [open, close] : {std::pair{"[", "]"}, std::pair{"{\"a\":", "}"}}) {
            std::string text;
            for (int i = 0; i < depth; ++i)
                text += open;
            text += "1";
            for (int i = 0; i < depth; ++i)
                text += close;
            const std::string m = load_error(text);
            EXPECT_NE(m.find("nested deeper than 64 levels"), std::string::npos)
                << m.substr(0, 300);
            EXPECT_LT(m.size(), 400u);
        }
}

TEST(HostileJson, DepthLimitSitsAtSixtyFour) {
    // 64 levels are parsed (and then refused for what they are, not for their depth).
    std::string text = "{\"description\": ";
    for (int i = 0; i < 63; ++i)
        text += "[";
    for (int i = 0; i < 63; ++i)
        text += "]";
    text += "}";
    EXPECT_NE(load_error(text).find("expected a string"), std::string::npos);
    text = "{\"description\": " + std::string(64, '[') + std::string(64, ']') + "}";
    EXPECT_NE(load_error(text).find("nested deeper than 64"), std::string::npos);
}

TEST(HostileJson, NulInAKeyDoesNotCutTheMessage) {
    const std::string m = load_error(R"({"\u0000x": 1})");
    EXPECT_NE(m.find("t.json: /\\u0000x: unknown key"), std::string::npos) << m;
}

TEST(HostileJson, ControlCharactersAreEscaped) {
    std::string m = load_error(R"({"a\u001b[31m\nb": 1})");
    EXPECT_TRUE(printable_line(m)) << m;
    EXPECT_NE(m.find("a\\u001b[31m\\u000ab"), std::string::npos) << m;
    m = load_error(
        R"({"materials": {"m": {}}, "objects": [{"type": "x\u001b]0;owned\u0007\ny", "material": "m"}]})");
    EXPECT_TRUE(printable_line(m)) << m;
    EXPECT_NE(m.find("unknown object type \"x\\u001b]0;owned\\u0007\\u000ay\""), std::string::npos)
        << m;
    m = load_error(R"({"lights": [{"type": "p\r\noint"}]})");
    EXPECT_TRUE(printable_line(m)) << m;
}

TEST(HostileJson, LongNamesAreCutWithTheirLength) {
    const std::string name(1 << 20, 'k');
    std::string m = load_error("{\"" + name + "\": 1}");
    EXPECT_LT(m.size(), 400u);
    EXPECT_NE(m.find("...(1048576 bytes)"), std::string::npos) << m.substr(0, 300);
    m = load_error(R"({"materials": {"m": {}}, "objects": [{"type": ")" + name +
                   R"(", "material": "m"}]})");
    EXPECT_LT(m.size(), 400u);
    EXPECT_NE(m.find("...(1048576 bytes)"), std::string::npos) << m.substr(0, 300);
}

TEST(HostileJson, OverflowingNumberHasLineAndColumn) {
    const std::string m = load_error("{\n  \"image\": {\"width\": 1e999}}");
    EXPECT_NE(m.find("t.json: line 2, column 22: malformed JSON: number overflow parsing '1e999'"),
              std::string::npos)
        << m;
}

// Resource bounds: a 100 MB scene file is refused with its size, after reading no more than
// the 64 MiB limit (so /dev/zero is refused too); one just under the limit loads.
TEST(HostileJson, SceneFilesBeyondSixtyFourMebibytesAreRefusedWithTheirSize) {
    const std::filesystem::path f = std::filesystem::temp_directory_path() /
                                    ("specula_huge_scene_" + std::to_string(getpid()) + ".json");
    const std::string scene = R"({"image": {"width": 4, "height": 3}})";
    const auto write_padded = [&](std::size_t bytes) {
        std::ofstream out(f, std::ios::binary);
        out << scene;
        const std::string spaces(1 << 20, ' ');
        for (std::size_t n = scene.size(); n < bytes; n += spaces.size())
            out.write(spaces.data(), std::streamsize(std::min(spaces.size(), bytes - n)));
    };
    write_padded(100'000'000);
    ASSERT_EQ(std::filesystem::file_size(f), 100'000'000u);
    try {
        load_scene_file(f.string());
        ADD_FAILURE() << "a 100 MB scene file loaded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(": 100000000 bytes: a scene file may hold at most "
                                             "67108864 bytes (64 MiB)"),
                  std::string::npos)
            << e.what();
    }
    write_padded(60'000'000);
    EXPECT_EQ(load_scene_file(f.string()).width, 4);
    std::filesystem::remove(f);
    try {
        load_scene_file("/dev/zero");
        ADD_FAILURE() << "/dev/zero loaded";
    } catch (const InputError& e) {
        // Refused before it is opened: a device is not a regular file.
        EXPECT_NE(std::string(e.what()).find("/dev/zero: scene file: is a character device"),
                  std::string::npos)
            << e.what();
    }
}

// An object's keys are kept in file order in a list, so n keys cost n^2 / 2 comparisons: 10^5
// keys took 77 s. Objects are refused beyond 10^4 keys, as they are met; 10^4 keys are quick.
std::string object_of(int keys) {
    std::string text = "{\"x\": {";
    for (int i = 0; i < keys; ++i)
        text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\": 0";
    return text + "}}";
}

TEST(HostileJson, AnObjectOfManyKeysIsRefusedQuickly) {
    const std::clock_t t0 = std::clock();  // CPU time: the machine may be shared
    std::string m = load_error(object_of(100000));
    EXPECT_NE(m.find("t.json: /x/k10000: an object of more than 10000 keys"), std::string::npos)
        << m.substr(0, 300);
    m = load_error(object_of(10000));
    EXPECT_NE(m.find("t.json: /x: unknown key"), std::string::npos) << m.substr(0, 300);
    EXPECT_LT(double(std::clock() - t0) / CLOCKS_PER_SEC, 10.0);
}

}  // namespace
}  // namespace specula
