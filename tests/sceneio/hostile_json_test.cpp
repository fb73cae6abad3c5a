// SPDX-License-Identifier: Apache-2.0
// Scene files written to break the loader (issue 12, "found when tried as a hostile user
// would"): each gives one printable message of bounded length, never a crash.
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
    for (const auto& [open, close] : {std::pair{"[", "]"}, std::pair{"{\"a\":", "}"}}) {
        std::string text;
        for (int i = 0; i < 100000; ++i)
            text += open;
        text += "1";
        for (int i = 0; i < 100000; ++i)
            text += close;
        const std::string m = load_error(text);
        EXPECT_NE(m.find("nested deeper than 64 levels"), std::string::npos) << m.substr(0, 300);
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

}  // namespace
}  // namespace specula
