// SPDX-License-Identifier: Apache-2.0
// POV-Ray's `warp { turbulence }` among a pattern's steps: read from a scene file with its
// place among the steps, evaluated where it is written (the steps after it first, then the
// displacement in POV-Ray's axes, then the steps before it), written back to POV-Ray at the
// same place, read by import, and refused with a message where it has no meaning.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "importer/pov_parser.h"
#include "importer/pov_to_specula.h"
#include "materials/mapping/pov_noise.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/compiled_material.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "sceneio/scene_json.h"
#include "support/load_error.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

using json = nlohmann::json;
const auto& error_of = specula::testing::load_error;

// Any table serves: these check where the warp acts, not POV-Ray's noise (which
// tests/validation/pov_noise_test.cpp checks against POV-Ray).
const PovNoiseTable& made_up_table() {
    static const PovNoiseTable t = [] {
        PovNoiseTable out{};
        PovRandom r{4242u};
        for (double& v : out)
            v = r.next() / 16383.5 - 1.0;
        return out;
    }();
    return t;
}

// A material "m" whose lambert kd follows a gradient along y through `steps`, on a plane.
json scene_with(const json& steps) {
    json s = json::parse(R"({
      "materials": {"m": {"color": [1, 1, 1],
        "lambert": {"kd": {"pattern": "gradient", "direction": [0, 1, 0],
                           "map": [[0, 0], [1, 1]]}}}},
      "objects": [{"type": "plane", "material": "m"}]})");
    s["materials"]["m"]["lambert"]["kd"]["transform"] = steps;
    return s;
}

const PatternBinding& kd_binding(const Scene& s) {
    for (const PluginUse& t : s.materials.at(0).terms)
        if (t.type == "lambert") return *t.params.binding("kd");
    throw std::logic_error("no lambert");
}

// The kd the compiled material's binding gives at object-space point p: its pattern read at
// p through the binding's placement and warps, mapped by the identity map [0, 0], [1, 1].
double kd_at(const Scene& scene, PovNoiseSource& noise, const glm::dvec3& p) {
    const CompiledMaterial m = CompiledMaterial::compile(scene.materials.at(0), Registry::global(),
                                                         scene, nullptr, &noise);
    const CompiledBinding& b = m.bindings.at(0);
    return b.pattern->value(glm::dvec3(b.from_object * glm::dvec4(p, 1.0)), SurfaceInteraction{});
}

TEST(TurbulenceWarp, StepsAroundAWarpKeepTheirPlaceAndItsSettings) {
    const Scene s = load_scene_text(scene_with(json::parse(R"([{"scale": 0.5},
          {"warp": {"turbulence": [0.4, 0.2, 0.1], "octaves": 4, "omega": 0.6, "lambda": 2.3}},
          {"scale": 1.5}, {"warp": {"turbulence": 0.3}}, {"rotate": [0, 0, 20]}])"))
                                        .dump(),
                                    "t.json");
    const PatternBinding& b = kd_binding(s);
    ASSERT_EQ(b.placement.steps().size(), 3u);
    ASSERT_EQ(b.warps.size(), 2u);
    EXPECT_EQ(b.warps[0].at, 1u);
    EXPECT_EQ(b.warps[0].amount, glm::dvec3(0.4, 0.2, 0.1));
    EXPECT_EQ(b.warps[0].turbulence.octaves, 4);
    EXPECT_EQ(b.warps[0].turbulence.omega, 0.6);
    EXPECT_EQ(b.warps[0].turbulence.lambda, 2.3);
    EXPECT_EQ(b.warps[1].at, 2u);
    EXPECT_EQ(b.warps[1].amount, glm::dvec3(0.3));  // a number is the same on every axis
    EXPECT_EQ(b.warps[1].turbulence.octaves, 6);    // POV-Ray's defaults
    EXPECT_EQ(b.warps[1].turbulence.omega, 0.5);
    EXPECT_EQ(b.warps[1].turbulence.lambda, 2.0);
}

TEST(TurbulenceWarp, TheWarpActsBetweenTheStepsAfterItAndTheStepsBeforeIt) {
    FixedPovNoise source(made_up_table());
    const PovNoise& noise = source.pov_noise();
    const PovTurbulence t{3, 0.7, 2.5};
    const glm::dvec3 amount(0.6, 0.3, 0.45);
    const Scene s = load_scene_text(scene_with(json::parse(R"([{"scale": [0.5, 0.8, 0.5]},
          {"warp": {"turbulence": [0.6, 0.3, 0.45], "octaves": 3, "omega": 0.7, "lambda": 2.5}},
          {"rotate": [0, 0, 30]}, {"translate": [0.2, 0.1, 0.3]}])"))
                                        .dump(),
                                    "t.json");
    const Transform before({{TransformStep::Kind::Scale, {0.5, 0.8, 0.5}}});
    const Transform after({{TransformStep::Kind::Rotate, {0, 0, 30}},
                           {TransformStep::Kind::Translate, {0.2, 0.1, 0.3}}});
    // The gradient's own value at a point: the same binding with no steps.
    const Scene bare = load_scene_text(scene_with(json::array()).dump(), "t.json");
    const auto gradient = [&](const glm::dvec3& q) { return kd_at(bare, source, q); };
    for (const glm::dvec3 p :
         {glm::dvec3(0.3, 0.2, -0.7), glm::dvec3(-1.4, 0.9, 2.2), glm::dvec3(2.05, -0.35, 0.15)}) {
        // Back through the steps after the warp, displaced in POV-Ray's axes (z mirrored),
        // then back through the steps before it.
        const glm::dvec3 q = after.inverse_point(p);
        const glm::dvec3 d = noise.dturbulence({q.x, q.y, -q.z}, t) * amount;
        const glm::dvec3 w = before.inverse_point({q.x + d.x, q.y + d.y, q.z - d.z});
        EXPECT_NEAR(kd_at(s, source, p), gradient(w), 1e-9) << p.x;
        // The displacement matters at these points: the unwarped value differs.
        EXPECT_GT(std::abs(gradient(before.inverse_point(q)) - gradient(w)), 1e-3);
    }
}

TEST(TurbulenceWarp, AZeroWarpLeavesThePlacementAsItWas) {
    FixedPovNoise source(made_up_table());
    const json steps = json::parse(
        R"([{"scale": 0.4}, {"rotate": [10, 20, 30]}, {"translate": [0.1, 0.2, 0.3]}, {"scale": 1.7}])");
    json warped = steps;
    warped.insert(warped.begin() + 2, json::parse(R"({"warp": {"turbulence": 0}})"));
    const Scene plain = load_scene_text(scene_with(steps).dump(), "t.json");
    const Scene split = load_scene_text(scene_with(warped).dump(), "t.json");
    for (const glm::dvec3 p : {glm::dvec3(0.3, 0.2, -0.7), glm::dvec3(-1.4, 0.9, 2.2)})
        EXPECT_NEAR(kd_at(split, source, p), kd_at(plain, source, p), 1e-6);
}

TEST(TurbulenceWarp, TheSlopeMethodReadsAroundThePointItsTurbulenceMoved) {
    // POV-Ray warps a normal's point once and reads the pattern around the warped point: the
    // turbulence does not move the four points again.
    FixedPovNoise source(made_up_table());
    const PatternPlugin& g = Registry::global().require<PatternPlugin>("gradient", "t");
    const auto make = [&](std::map<std::string, ParamValue> given) {
        std::unique_ptr<Pattern> p = g.create(validate_params(g.info().schema, given, "t: "));
        p->prepare({nullptr, "t", &source});
        return p;
    };
    const glm::dvec3 turbulence(0.5, 0.3, 0.4);
    const auto warped = make({{"direction", glm::dvec3(1, 0.5, 0.25)}, {"turbulence", turbulence}});
    const auto plain = make({{"direction", glm::dvec3(1, 0.5, 0.25)}});
    PatternTurbulence t;
    t.amount = turbulence;
    const SurfaceInteraction si;
    for (const glm::dvec3 q : {glm::dvec3(0.3, 0.2, -0.7), glm::dvec3(-1.4, 0.9, 2.2)}) {
        const glm::dvec3 d(0.02, -0.01, 0.015);
        EXPECT_EQ(warped->value_around(q, glm::dvec3(0.0), si), warped->value(q, si));
        // The warped point in POV-Ray's axes, moved by d there, read by the unwarped gradient.
        const glm::dvec3 w = pov_turbulence_warp(source.pov_noise(), pov_axes(q), t) + pov_axes(d);
        EXPECT_NEAR(warped->value_around(q, d, si), plain->value(pov_axes(w), si), 1e-12);
        EXPECT_GT(std::abs(warped->value_around(q, d, si) - warped->value(q + d, si)), 1e-6);
    }
}

TEST(TurbulenceWarp, BadWarpsAreRefusedWithTheirPlace) {
    EXPECT_EQ(
        error_of(scene_with(json::parse(R"([{"scale": 2}, {"warp": {"octaves": 3}}])")).dump()),
        "t.json: /materials/m/lambert/kd/transform/1/warp: a warp needs \"turbulence\" (a "
        "number or [x, y, z]; the only warp there is), with \"octaves\", \"omega\" and "
        "\"lambda\" if not the defaults");
    EXPECT_EQ(
        error_of(
            scene_with(json::parse(R"([{"scale": 2}, {"warp": {"turbulence": 1, "octaves": 11}}])"))
                .dump()),
        "t.json: /materials/m/lambert/kd/transform/1/warp/octaves: expected an integer in "
        "[1, 10], got 11");
    EXPECT_NE(
        error_of(scene_with(json::parse(R"([{"warp": {"turbulence": 1, "octave": 2}}])")).dump())
            .find("t.json: /materials/m/lambert/kd/transform/0/warp/octave: unknown "
                  "parameter"),
        std::string::npos);
    json s = scene_with(json::array());
    s["objects"][0]["transform"] = json::parse(R"([{"warp": {"turbulence": 1}}])");
    EXPECT_EQ(error_of(s.dump()),
              "t.json: /objects/0/transform/0/warp: unknown step (expected translate, rotate, "
              "scale or matrix; a warp belongs to a pattern's transform)");
}

TEST(TurbulenceWarp, ANormalsPatternIsWarpedWhileItsFrameFollowsTheStepsAlone) {
    // POV-Ray warps the normal's point through every warp, but carries the normal through the
    // transformations only (Warp_Normal): the frame is the whole placement's.
    json n = scene_with(json::array());
    n["materials"]["m"]["normal"] = json::parse(
        R"({"pattern": "bumps", "method": "povray",
            "transform": [{"scale": 0.5}, {"warp": {"turbulence": 0.3}}, {"rotate": [0, 40, 0]}]})");
    FixedPovNoise source(made_up_table());
    const Scene s = load_scene_text(n.dump(), "t.json");
    const CompiledMaterial m =
        CompiledMaterial::compile(s.materials.at(0), Registry::global(), s, nullptr, &source);
    ASSERT_TRUE(m.bump);
    const Transform whole(
        {{TransformStep::Kind::Scale, {0.5, 0.5, 0.5}}, {TransformStep::Kind::Rotate, {0, 40, 0}}});
    const Transform after({{TransformStep::Kind::Rotate, {0, 40, 0}}});
    EXPECT_EQ(m.bump->frame, whole.inverse());
    EXPECT_EQ(m.bump->from_object, after.inverse());
    ASSERT_EQ(m.bump->warps.stages.size(), 1u);
    const std::string sdl = export_povray(s);
    EXPECT_NE(sdl.find("accuracy 0.02 scale <0.5, 0.5, 0.5> warp { turbulence <0.3, 0.3, 0.3> "
                       "octaves 6 omega 0.5 lambda 2 } rotate <0, -40, 0>"),
              std::string::npos)
        << sdl;
}

TEST(TurbulenceWarp, TheExportWritesEachWarpWhereItStands) {
    const json kd = scene_with(json::parse(R"([{"scale": 0.5},
          {"warp": {"turbulence": [0.4, 0.2, 0.1], "octaves": 4, "omega": 0.6, "lambda": 2.3}},
          {"scale": 1.5}])"));
    const std::string kd_sdl = export_povray(load_scene_text(kd.dump(), "t.json"));
    EXPECT_NE(kd_sdl.find("scale <0.5, 0.5, 0.5> warp { turbulence <0.4, 0.2, 0.1> octaves 4 "
                          "omega 0.6 lambda 2.3 } scale <1.5, 1.5, 1.5>"),
              std::string::npos)
        << kd_sdl;
    json colour = scene_with(json::array());
    colour["materials"]["m"]["lambert"]["kd"] = 0.6;
    colour["materials"]["m"]["color"] = json::parse(
        R"({"pattern": "checker", "map": [[1, 1, 1], [0, 0, 0]],
            "transform": [{"warp": {"turbulence": 0.3, "octaves": 2}}, {"scale": 0.8}]})");
    const std::string sdl = export_povray(load_scene_text(colour.dump(), "t.json"));
    EXPECT_NE(sdl.find("warp { turbulence <0.3, 0.3, 0.3> octaves 2 omega 0.5 lambda 2 } scale "
                       "<0.8, 0.8, 0.8>"),
              std::string::npos)
        << sdl;
    // A term input's textures stand within the warped pattern: a patterned colour among them
    // would be read at the warped point, which Specula's colour is not.
    colour["materials"]["m"]["lambert"]["kd"] = kd["materials"]["m"]["lambert"]["kd"];
    try {
        (void)export_povray(load_scene_text(colour.dump(), "t.json"));
        FAIL() << "exported";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.json: /materials/m/color: POV-Ray reads the entries of a turbulent "
                  "pattern's map at its turbulent point; a pattern within them has no POV-Ray "
                  "form");
    }
}

TEST(TurbulenceWarp, AnEntryPatternWithinAWarpedPatternHasNoPovRayForm) {
    json s = scene_with(json::array());
    s["materials"]["m"]["color"] = json::parse(
        R"({"pattern": "gradient", "direction": [1, 0, 0],
            "map": [[0, [1, 0, 0]], [1, {"pattern": "checker", "map": [[1, 1, 1], [0, 0, 0]]}]],
            "transform": [{"warp": {"turbulence": 0.3}}]})");
    try {
        (void)export_povray(load_scene_text(s.dump(), "t.json"));
        FAIL() << "exported";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.json: /materials/m/color/map/1: POV-Ray reads the entries of a turbulent "
                  "pattern's map at its turbulent point; a pattern within them has no POV-Ray "
                  "form");
    }
}

TEST(TurbulenceWarp, ImportReadsTurbulenceWarpsInPlaceAndRefusesTheOthers) {
    pov::Parser p;
    p.parse_text(
        "#declare X = pigment { checker rgb 1, rgb 0 scale 0.5\n"
        "  warp { turbulence <0.4, 0.2, 0.1> octaves 4.7 omega 0.6 lambda 2.3 } scale 1.5 }\n"
        "#declare Y = pigment { bozo color_map { [0 rgb 0] [1 rgb 1] }\n"
        "  warp { turbulence 0.5 octaves 14 } }\n"
        "#declare T = texture { normal { bumps 0.3 warp { turbulence 0.2 } scale 0.5 } }\n",
        "t.inc");
    const json x = pov::to_specula("X", p.globals().at("X"), Registry::global()).at("X");
    EXPECT_EQ(x["color"]["transform"], json::parse(R"([{"scale": [0.5, 0.5, 0.5]},
                {"warp": {"turbulence": [0.4, 0.2, 0.1], "octaves": 4, "omega": 0.6,
                          "lambda": 2.3}},
                {"scale": [1.5, 1.5, 1.5]}])"));
    const json y = pov::to_specula("Y", p.globals().at("Y"), Registry::global()).at("Y");
    EXPECT_EQ(y["color"]["transform"][0]["warp"]["octaves"], 10);  // POV-Ray keeps 1..10
    const json t = pov::to_specula("T", p.globals().at("T"), Registry::global()).at("T");
    EXPECT_EQ(t["normal"]["transform"],
              json::parse(R"([{"warp": {"turbulence": [0.2, 0.2, 0.2], "octaves": 6,
                                        "omega": 0.5, "lambda": 2.0}},
                              {"scale": [0.5, 0.5, 0.5]}])"));
    const auto parse_error = [](const std::string& text) {
        try {
            pov::Parser q;
            q.parse_text(text, "t.inc");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(parse_error("#declare X = pigment { checker warp { repeat x } }"),
              "t.inc:1:39: 'warp { repeat }' (of the warps, turbulence is read) is not supported "
              "by import");
    EXPECT_EQ(
        parse_error("#declare X = pigment { bozo warp { turbulence 1 flip x } }"),
        "t.inc:1:49: expected octaves, omega, lambda or '}' in a turbulence warp, got 'flip'");
}

}  // namespace
}  // namespace specula
