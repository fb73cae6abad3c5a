// SPDX-License-Identifier: Apache-2.0
// export_povray of patterns and placements: pigments with colour lists and colour_maps,
// texture_map / list textures for bound term inputs (and the refusals where POV-Ray's blend
// of lit textures is not the blend of the input), object transforms step by step in POV-Ray's
// frame, and a plane's normal made unit length.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/params/builder.h"
#include "support/input_error.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

using specula::testing::input_error;

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

// Material "m" on a unit sphere at the origin.
Scene with_material(const Material& m) {
    return SceneBuilder()
        .image(16, 12)
        .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
        .point_light({5, 5, 5}, {1, 1, 1})
        .material("m", m)
        .sphere({0, 0, 0}, 1, "m")
        .build();
}

std::string exported(const Material& m) {
    return export_povray(with_material(m));
}

// The text of the `#declare M_m = texture { ... }` block, up to the next top-level "}".
std::string texture_of(const std::string& sdl) {
    const std::size_t b = sdl.find("#declare M_m = texture {");
    if (b == std::string::npos) return "";
    const std::size_t e = sdl.find("\n}", b);
    return sdl.substr(b, e == std::string::npos ? std::string::npos : e + 2 - b);
}

// POV-Ray's `//` runs to the end of the line: what follows it on an image_map's line must not
// be the block's closing braces. The footprint filters, which have no POV-Ray form, say so in
// a block comment inside the block.
TEST(PatternExport, AFilterWithoutAPovRayFormIsRemarkedWithoutEndingTheBlock) {
    for (const char* filter : {"mipmap", "anisotropic", "sat"}) {
        SCOPED_TRACE(filter);
        const std::string sdl =
            exported(Material::lambert().color(bind("image")
                                                   .param("file", std::string("/textures/a.png"))
                                                   .param("colorspace", std::string("srgb_texture"))
                                                   .param("filter", std::string(filter))));
        const std::size_t at = sdl.find("image_map {");
        ASSERT_NE(at, std::string::npos) << sdl;
        const std::string line = sdl.substr(at, sdl.find('\n', at) - at);
        EXPECT_EQ(line.find("//"), std::string::npos) << line;
        EXPECT_TRUE(contains(line, std::string("interpolate 2 /* Specula's ") + filter +
                                       " filter: no POV-Ray form */ }"))
            << line;
    }
}

// The entries "[v ... ]" of the first texture_map in `text`, in order.
std::vector<std::string> texture_map_entries(const std::string& text) {
    std::vector<std::string> out;
    const std::size_t map = text.find("texture_map {");
    if (map == std::string::npos) return out;
    // Each entry opens with "[value" on a line of its own, one step deeper than the map, and
    // closes with "]" at the same depth.
    const std::size_t line = text.rfind('\n', map);
    const std::string indent = text.substr(line + 1, map - line - 1) + "  ";
    for (std::size_t p = text.find("\n" + indent + "[", map); p != std::string::npos;
         p = text.find("\n" + indent + "[", p + 1)) {
        const std::size_t e = text.find("\n" + indent + "]", p);
        if (e == std::string::npos) break;
        out.push_back(text.substr(p + 1, e - p - 1));
    }
    return out;
}

// How often `part` occurs in `s`.
int count(const std::string& s, const std::string& part) {
    int n = 0;
    for (std::size_t p = s.find(part); p != std::string::npos; p = s.find(part, p + 1))
        ++n;
    return n;
}

TEST(PatternExport, CheckerColourIsAPigmentList) {
    const std::string sdl = exported(Material::lambert().color(
        bind("checker").scale({0.5, 0.5, 0.5}).colors({{1, 0, 0}, {0, 0, 1}})));
    EXPECT_TRUE(
        contains(sdl, "pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> scale <0.5, 0.5, 0.5> }"))
        << texture_of(sdl);
}

TEST(PatternExport, CheckerPlacementIsConvertedStepByStep) {
    // Rotations and translations of a pattern go to POV-Ray's frame like an object's.
    const std::string sdl = exported(Material::lambert().color(
        bind("checker").rotate({10, 20, 30}).translate({1, 2, 3}).colors({{1, 1, 1}, {0, 0, 0}})));
    EXPECT_TRUE(contains(sdl,
                         "pigment { checker rgb <1, 1, 1>, rgb <0, 0, 0> rotate <-10, -20, 30> "
                         "translate <1, 2, -3> }"))
        << texture_of(sdl);
}

TEST(PatternExport, GradientColourIsAColourMap) {
    const std::string sdl = exported(Material::lambert().color(
        bind("gradient")
            .param("direction", glm::dvec3(0, 1, 2))
            .param("frequency", 2.0)
            .param("phase", 0.25)
            .param("wave", std::string("triangle"))
            .color_map({{0.0, glm::dvec3(1, 0.5, 0)}, {1.0, glm::dvec3(0, 0.25, 1)}})));
    // The direction in POV-Ray's axes (z mirrored); the wave as POV-Ray's keyword.
    EXPECT_TRUE(contains(sdl,
                         "pigment { gradient <0, 1, -2> frequency 2 phase 0.25 triangle_wave "
                         "color_map { [0 rgb <1, 0.5, 0>] [1 rgb <0, 0.25, 1>] } }"))
        << texture_of(sdl);
}

TEST(PatternExport, TransparentFilterReachesEveryColourOfTheList) {
    const std::string sdl = exported(Material::lambert()
                                         .color(bind("checker").colors({{1, 0, 0}, {0, 0, 1}}))
                                         .term("transparent", {{"transmit", 0.5}}));
    EXPECT_TRUE(contains(sdl,
                         "pigment { checker rgb <1, 0, 0> filter 0 transmit 0.5, rgb <0, 0, 1> "
                         "filter 0 transmit 0.5 }"))
        << texture_of(sdl);
}

TEST(PatternExport, KdOnAGradientIsATextureMapOfLitTextures) {
    const std::string sdl =
        exported(Material::lambert()
                     .color({0.5, 0.5, 0.5})
                     .set("kd", bind("gradient").value_map({{0.0, 0.2}, {1.0, 0.8}})));
    const std::string tex = texture_of(sdl);
    EXPECT_TRUE(contains(tex, "gradient <1, 0, 0> frequency 1 phase 0 ramp_wave\n  texture_map {"))
        << tex;
    const std::vector<std::string> entries = texture_map_entries(tex);
    ASSERT_EQ(entries.size(), 2u) << tex;
    // Each entry is the whole material with kd at that map value.
    EXPECT_EQ(entries[0].rfind("    [0\n", 0), 0u) << entries[0];
    EXPECT_EQ(entries[1].rfind("    [1\n", 0), 0u) << entries[1];
    EXPECT_TRUE(contains(entries[0], "diffuse 0.2\n")) << entries[0];
    EXPECT_FALSE(contains(entries[0], "diffuse 0.8")) << entries[0];
    EXPECT_TRUE(contains(entries[1], "diffuse 0.8\n")) << entries[1];
    EXPECT_FALSE(contains(entries[1], "diffuse 0.2")) << entries[1];
    for (const std::string& e : entries) {
        EXPECT_TRUE(contains(e, "pigment { rgb <0.5, 0.5, 0.5> }")) << e;
        EXPECT_TRUE(contains(e, "ambient 0.1\n")) << e;
    }
    // No constant kd is left outside the map.
    EXPECT_EQ(count(tex, "diffuse 0.6"), 0) << tex;
}

TEST(PatternExport, NestedEntriesUndoTheEnclosingPlacement) {
    // kd's checker is the outer pattern; the colour's own checker inside each entry first
    // undoes kd's placement, so that it stands in object space as Specula evaluates it.
    const std::string sdl =
        exported(Material::lambert()
                     .color(bind("checker").scale({0.5, 0.5, 0.5}).colors({{1, 1, 1}, {0, 0, 0}}))
                     .set("kd", bind("checker").translate({0, 0, 1}).values({0.25, 0.75})));
    const std::string tex = texture_of(sdl);
    EXPECT_EQ(count(tex,
                    "pigment { checker rgb <1, 1, 1>, rgb <0, 0, 0> scale <0.5, 0.5, 0.5> "
                    "transform { translate <0, 0, -1> inverse } }"),
              2)
        << tex;
    // The outer pattern's own placement follows its two textures.
    EXPECT_TRUE(contains(tex, "\n  }\n  translate <0, 0, -1>\n}")) << tex;
}

TEST(PatternExport, ContinuousPatternOnAnExponentIsRefused) {
    EXPECT_EQ(input_error([] {
                  exported(Material::phong().set(
                      "ns", bind("gradient").value_map({{0.0, 10.0}, {1.0, 100.0}})));
              }),
              "SceneBuilder: /materials/m/phong/ns: POV-Ray blends lit textures, which equals a "
              "blend of 'ns' only for inputs the lit colour is linear in; use a list pattern "
              "(checker) for this one");
}

TEST(PatternExport, ListPatternOnAnExponentIsTwoTextures) {
    const std::string sdl =
        exported(Material::phong().set("ns", bind("checker").values({10.0, 100.0})));
    const std::string tex = texture_of(sdl);
    EXPECT_TRUE(contains(tex, "#declare M_m = texture {\n  checker\n  texture {")) << tex;
    EXPECT_EQ(count(tex, "\n  texture {"), 2) << tex;
    const std::size_t a = tex.find("phong 0.5 phong_size 10\n"),
                      b = tex.find("phong 0.5 phong_size 100\n");
    ASSERT_NE(a, std::string::npos) << tex;
    ASSERT_NE(b, std::string::npos) << tex;
    EXPECT_LT(a, b);  // the first entry where the checker is 0
    EXPECT_FALSE(contains(tex, "texture_map")) << tex;
}

TEST(PatternExport, AListPatternsEntriesComeBeforeItsModifiers) {
    // POV-Ray reads a list pattern's entries right after its keyword.
    const std::string sdl =
        exported(Material::lambert().color(bind("brick")
                                               .param("brick_size", glm::dvec3(1, 0.5, 0.75))
                                               .param("turbulence", 0.25)
                                               .colors({{1, 1, 1}, {0.5, 0.1, 0}})));
    // The size as written: its z component is a length, not a coordinate to mirror.
    EXPECT_TRUE(contains(sdl,
                         "pigment { brick rgb <1, 1, 1>, rgb <0.5, 0.1, 0> brick_size <1, 0.5, "
                         "0.75> mortar 0.5 turbulence <0.25, 0.25, 0.25> octaves 6 omega 0.5 "
                         "lambda 2 }"))
        << texture_of(sdl);
    const std::string tex = texture_of(exported(Material::phong().set(
        "ns", bind("hexagon").param("turbulence", 0.5).values({10.0, 100.0, 1000.0}))));
    EXPECT_TRUE(contains(tex, "#declare M_m = texture {\n  hexagon\n  texture {")) << tex;
    EXPECT_EQ(count(tex, "\n  texture {"), 3) << tex;
    EXPECT_TRUE(contains(tex, "\n  } turbulence <0.5, 0.5, 0.5> octaves 6 omega 0.5 lambda 2"))
        << tex;
}

TEST(PatternExport, UvMappedTermInputIsRefused) {
    EXPECT_EQ(input_error([] {
                  exported(Material::lambert().set(
                      "kd", bind("checker").uv_mapping().values({0.25, 0.75})));
              }),
              "SceneBuilder: /materials/m/lambert/kd: a uv-mapped pattern on a term input has no "
              "POV-Ray form here yet (the material's colour can be uv-mapped)");
    // The colour itself can be uv-mapped.
    const std::string sdl = exported(Material::lambert().color(
        bind("checker").uv_mapping().scale({0.25, 0.25, 0.25}).colors({{1, 1, 1}, {0, 0, 0}})));
    EXPECT_TRUE(contains(sdl,
                         "pigment { uv_mapping checker rgb <1, 1, 1>, rgb <0, 0, 0> scale "
                         "<0.25, 0.25, 0.25> }"))
        << texture_of(sdl);
}

TEST(PatternExport, ObjectTransformsFollowTheTextureInTheOrderWritten) {
    const Scene s = SceneBuilder()
                        .image(16, 12)
                        .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
                        .material("m", Material::lambert())
                        .sphere({0, 0, -1}, 1, "m")
                        .place(Placement()
                                   .scale({2, 1, 1})
                                   .rotate({10, 20, 30})
                                   .translate({1, 2, 3})
                                   .matrix({1, 0, 2, 0, 1, 0, 3, 0, 1, 4, 5, 6}))
                        .build();
    const std::string sdl = export_povray(s);
    EXPECT_TRUE(contains(sdl,
                         "sphere { <0, 0, 1>, 1 texture { M_m } scale <2, 1, 1> rotate "
                         "<-10, -20, 30> translate <1, 2, -3> matrix <1, 0, -2, 0, 1, 0, -3, 0, "
                         "1, 4, 5, -6> }"))
        << sdl;
}

TEST(PatternExport, PlaneNormalIsMadeUnitLength) {
    const Scene s = SceneBuilder()
                        .image(16, 12)
                        .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
                        .material("m", Material::lambert())
                        .plane({0, 2, 0}, 4, "m")
                        .plane({0, 0, 3}, -6, "m")
                        .build();
    const std::string sdl = export_povray(s);
    EXPECT_TRUE(contains(sdl, "plane { <0, 1, 0>, 2 texture { M_m } }")) << sdl;
    EXPECT_TRUE(contains(sdl, "plane { <0, 0, -1>, -2 texture { M_m } }")) << sdl;
}

}  // namespace
}  // namespace specula
