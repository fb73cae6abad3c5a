// SPDX-License-Identifier: Apache-2.0
// Every input a fuzzer found failing (fuzz/regressions/<target>/), replayed as a unit test in
// every build tree, sanitized or not: each must load (and export) or be refused with an
// InputError, never crash or throw anything else. The fuzz tests replay them too.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/fuzz_outcome.h"
#include "imaging/error.h"
#include "sceneio/scene_json.h"
#include "support/allocatable_cap.h"
#include "support/shell.h"
#include "translator/povray_writer.h"
#include "validation/suite.h"

namespace fs = std::filesystem;

namespace specula {
namespace {

std::vector<fs::path> inputs(const std::string& target) {
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(fs::path(SPECULA_FUZZ_REGRESSIONS) / target))
        if (e.path().filename().string()[0] != '.') found.push_back(e.path());
    return found;
}

using testing::slurp;

// Runs f on every input of `target`: success or InputError, nothing else. Within the fuzz
// targets' memory budget, as they ran it: a 10^7-quad mesh fits this machine, not the fuzzer.
template <class F>
void replay(const std::string& target, F f) {
    const testing::AllocatableCap budget(fuzz::kFuzzAllocatableBytes);
    for (const fs::path& p : inputs(target)) {
        SCOPED_TRACE(p.string());
        try {
            f(slurp(p));
        } catch (const InputError&) {
        } catch (const std::exception& e) {
            ADD_FAILURE() << "escaped: " << e.what();
        }
    }
}

TEST(FuzzRegressions, SceneLoader) {
    replay("fuzz_scene_loader", [](const std::string& t) { load_scene_text(t, "fuzz.json"); });
}

TEST(FuzzRegressions, Translator) {
    replay("fuzz_translator", [](const std::string& t) {
        export_povray_to(load_scene_text(t, "fuzz.json"), "fuzz-export");
    });
}

TEST(FuzzRegressions, CaseReader) {
    ASSERT_FALSE(inputs("fuzz_case_reader").empty());
    replay("fuzz_case_reader", [](const std::string& t) { parse_case(t, "case.json", "c"); });
}

// The first one found: a number beyond a double escaped the case reader as nlohmann's
// out_of_range instead of a message.
TEST(FuzzRegressions, CaseNumberOverflowIsAMessage) {
    try {
        parse_case(R"({"spp": 1e999})", "case.json", "c");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("case.json: malformed JSON: "), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("number overflow"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace specula
