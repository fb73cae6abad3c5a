// SPDX-License-Identifier: Apache-2.0
// String and enumeration parameters through the JSON loader: file names resolve relative to
// the scene file, enumerations accept only their choices, and both reach POV-Ray templates.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/model/builtin.h"
#include "sceneio/scene_json.h"
#include "support/registry.h"

namespace specula {
namespace {

// A test-only term with a file name and a choice (what an image texture will declare).
class NoTerm final : public ShadingTerm {
  public:
    explicit NoTerm(const ParamSet&) {}
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "labelled",
        .summary = "test-only term with string parameters",
        .schema = {path("file", "an image"), text("label", "none", "free text"),
                   choice("filter", "bilinear", {"nearest", "bilinear", "mipmap"}, "a choice")}};
    return i;
}

Registry registry() {
    return testing::builtins_with({std::make_shared<NativePlugin<TermPlugin, NoTerm>>(info)});
}

Scene load(const std::string& term, const std::string& source, const Registry& reg) {
    return load_scene_text(R"({"materials": {"m": {"labelled": )" + term + "}}}", source, reg);
}

TEST(StringParams, FileNamesResolveRelativeToTheSceneFile) {
    const Registry reg = registry();
    const Scene s =
        load(R"({"file": "maps/wood.png", "label": "oak"})", "scenes/a/scene.json", reg);
    const ParamSet& p = s.materials[0].terms[0].params;
    EXPECT_EQ(p.str("file"), "scenes/a/maps/wood.png");
    EXPECT_EQ(p.str("label"), "oak");  // not a path: as written
    EXPECT_EQ(p.str("filter"), "bilinear");
    // Absolute names stay as they are; ".." is folded.
    EXPECT_EQ(load(R"({"file": "/data/x.exr"})", "a/scene.json", reg)
                  .materials[0]
                  .terms[0]
                  .params.str("file"),
              "/data/x.exr");
    EXPECT_EQ(load(R"({"file": "../x.exr"})", "a/b/scene.json", reg)
                  .materials[0]
                  .terms[0]
                  .params.str("file"),
              "a/x.exr");
}

TEST(StringParams, EnumerationsAcceptOnlyTheirChoices) {
    const Registry reg = registry();
    try {
        load(R"({"filter": "cubic"})", "t.json", reg);
        ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.json: /materials/m/labelled/filter: expected one of \"nearest\", "
                  "\"bilinear\", \"mipmap\", got \"cubic\"");
    }
    try {
        load(R"({"file": 3})", "t.json", reg);
        ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.json: /materials/m/labelled/file: expected a file name (a string), got 3");
    }
}

}  // namespace
}  // namespace specula
