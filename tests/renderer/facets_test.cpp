// SPDX-License-Identifier: Apache-2.0
// Facets (surface-detail polygons): the polygon checks and the slab test against hand-worked
// points, the order in which overlapping sets win, the scene format's messages, renders in
// which the parent decides visibility and the facet the colour (exact with ambient-only
// materials), the plan that skips them, the scanline rasterizer's refusal and the export.
#include <gtest/gtest.h>

#include "materials/mapping/facets.h"
#include "materials/model/registry.h"
#include "renderer/plan.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "support/input_error.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

using testing::input_error;

const std::vector<glm::dvec3> kSquare = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};
// An L: the notch (0.5..1) x (0.5..1) is outside.
const std::vector<glm::dvec3> kL = {{0, 0, 0},     {1, 0, 0},   {1, 0, 0.5},
                                    {0.5, 0, 0.5}, {0.5, 0, 1}, {0, 0, 1}};

TEST(Facets, PolygonChecks) {
    EXPECT_EQ(facet_polygon_error(kSquare), "");
    EXPECT_EQ(facet_polygon_error(kL), "");
    EXPECT_EQ(facet_polygon_error({{0, 0, 0}, {1, 0, 0}}), "expected 3 to 256 vertices, got 2");
    EXPECT_EQ(facet_polygon_error({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 1}}),
              "vertex 2 repeats vertex 1; expected distinct consecutive vertices");
    EXPECT_EQ(facet_polygon_error({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}),
              "expected a polygon of non-zero area (its vertices are collinear)");
    EXPECT_EQ(facet_polygon_error({{0, 0, 0}, {0, 0, 1}, {1, 0.01, 1}, {1, 0, 0}})
                  .rfind("expected a planar polygon: vertex ", 0),
              0u);
    // A lopsided bow tie (a symmetric one has no area at all): edges 0 and 2 cross.
    EXPECT_EQ(facet_polygon_error({{0, 0, 0}, {2, 0, 2}, {2, 0, 0}, {0, 0, 1}}),
              "expected a simple polygon: edges 0 and 2 cross");
    EXPECT_EQ(facet_polygon_error({{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 0, 1}}),
              "expected a simple polygon: edges 0 and 1 fold back over each other");
    EXPECT_EQ(facet_polygon_error({{0, 0, 0}, {1, 0, 0}, {0, 0, 1e16}}),
              "vertex 2: expected coordinates within +-1e15");
}

TEST(Facets, FrameFollowsTheVertexOrder) {
    // (0,0,0) -> (0,0,1) -> (1,0,1): counter-clockwise seen from +y, so n = +y.
    const FacetPolygon f = facet_polygon(kSquare, 0.1);
    EXPECT_NEAR(f.n.y, 1.0, 1e-15);
    EXPECT_NEAR(f.e1.z, 1.0, 1e-15);  // along the first edge
    EXPECT_NEAR(f.e2.x, 1.0, 1e-15);  // n x e1
    ASSERT_EQ(f.points.size(), 4u);
    EXPECT_EQ(f.points[2], glm::dvec2(1, 1));
}

TEST(Facets, SlabContainsByDepthAndEvenOdd) {
    const FacetPolygon sq = facet_polygon(kSquare, 0.1);
    EXPECT_TRUE(facet_contains(sq, 0.1, {0.5, 0.0, 0.5}));
    EXPECT_TRUE(facet_contains(sq, 0.1, {0.5, 0.099, 0.5}));
    EXPECT_TRUE(facet_contains(sq, 0.1, {0.5, -0.099, 0.5}));
    EXPECT_FALSE(facet_contains(sq, 0.1, {0.5, 0.101, 0.5}));
    EXPECT_FALSE(facet_contains(sq, 0.1, {1.01, 0.0, 0.5}));
    EXPECT_FALSE(facet_contains(sq, 0.1, {0.5, 0.0, -0.01}));
    const FacetPolygon l = facet_polygon(kL, 0.1);
    EXPECT_TRUE(facet_contains(l, 0.1, {0.25, 0, 0.75}));
    EXPECT_TRUE(facet_contains(l, 0.1, {0.75, 0, 0.25}));
    EXPECT_FALSE(facet_contains(l, 0.1, {0.75, 0, 0.75}));  // the notch
}

TEST(Facets, FirstSetHoldingThePointWins) {
    FacetSet a{1, 0.1, {kSquare}}, b{2, 0.1, {kL}};
    const FacetLookup ab({a, b}), ba({b, a});
    EXPECT_EQ(ab.material_at({0.25, 0, 0.25}, 0), 1);
    EXPECT_EQ(ba.material_at({0.25, 0, 0.25}, 0), 2);
    EXPECT_EQ(ba.material_at({0.75, 0, 0.75}, 0), 1);  // only the square there
    EXPECT_EQ(ab.material_at({3, 0, 3}, 7), 7);
    EXPECT_TRUE(FacetLookup().empty());
}

// A floor seen from straight above: the parent ambient-only grey, a facet square red in the
// middle and, over its corner, a green one listed first. Ambient with ka 1 and Ia 1 gives the
// colour itself, exactly.
std::string floor_scene(const std::string& extra_objects = "",
                        const std::string& facets_json = "") {
    const std::string facets = facets_json.empty() ? R"([{"material": "green", "depth": 0.01,
                       "polygons": [[[0.5, 0, 0.5], [0.5, 0, 1.5], [1.5, 0, 1.5], [1.5, 0, 0.5]]]},
                      {"material": "red", "depth": 0.01,
                       "polygons": [[[-1, 0, -1], [-1, 0, 1], [1, 0, 1], [1, 0, -1]]]}])"
                                                   : facets_json;
    return R"({"image": {"width": 40, "height": 40},
      "camera": {"location": [0, 10, 0], "look_at": [0, 0, 0], "sky": [0, 0, -1], "angle": 40},
      "materials": {
        "grey": {"color": [0.5, 0.5, 0.5], "ambient": {"ka": 1}},
        "red": {"color": [1, 0, 0], "ambient": {"ka": 1}},
        "green": {"color": [0, 1, 0], "ambient": {"ka": 1}}},
      "objects": [)" +
           extra_objects + R"({"type": "plane", "material": "grey", "facets": )" + facets + "}]}";
}

TEST(Facets, ParentDecidesVisibilityFacetsTheColour) {
    const Scene s = load_scene_text(floor_scene(), "floor.json");
    for (bool specialize : {true, false}) {
        RenderOptions o;
        o.specialize = specialize;
        o.threads = 1;
        RenderStats st;
        const Image img = render(s, o, &st);
        EXPECT_TRUE(st.plan.facets);
        // The view spans 2 tan(20 deg) 10 = 7.28 units over 40 pixels: 0.18 per pixel, x to
        // the right, z down the image (sky -z).
        EXPECT_EQ(img.at(20, 20), glm::vec3(1, 0, 0));  // (0.09, 0, 0.09): red only
        EXPECT_EQ(img.at(23, 23), glm::vec3(0, 1, 0));  // (0.64, 0, 0.64): both; green first
        EXPECT_EQ(img.at(15, 24), glm::vec3(1, 0, 0));  // (-0.82, 0, 0.82): red only
        EXPECT_EQ(img.at(2, 2), glm::vec3(0.5f));       // off every facet: the floor's
    }
}

TEST(Facets, FacetsDoNotOccludeNorCastShadows) {
    // A sphere between camera and floor hides the facets: the facet is not geometry.
    const Scene s = load_scene_text(
        floor_scene(
            R"({"type": "sphere", "center": [0, 2, 0], "radius": 0.5, "material": "grey"},)"),
        "floor.json");
    const Image img = render(s);
    EXPECT_EQ(img.at(20, 20), glm::vec3(0.5f));
    EXPECT_EQ(img.at(15, 24), glm::vec3(1, 0, 0));
}

TEST(Facets, PlanSkipsThemWhenNoObjectHasAny) {
    const Scene with = load_scene_text(floor_scene(), "floor.json");
    Scene without = with;
    without.objects[0].facets.clear();
    const RenderPlan p = make_plan(with, Registry::global());
    EXPECT_TRUE(p.facets);
    EXPECT_TRUE(p.object_point);  // the lookup reads the object-space point
    const RenderPlan q = make_plan(without, Registry::global());
    EXPECT_FALSE(q.facets);
    EXPECT_FALSE(q.object_point);
    EXPECT_TRUE(make_plan(without, Registry::global(), false).facets);  // the off switch
}

TEST(Facets, SceneFormatMessages) {
    const auto err = [](const std::string& facets) {
        return input_error([&] { load_scene_text(floor_scene("", facets), "f.json"); });
    };
    const std::string sq = R"([[-1, 0, -1], [-1, 0, 1], [1, 0, 1], [1, 0, -1]])";
    EXPECT_EQ(err("[]"),
              "f.json: /objects/0/facets: expected a non-empty array of facet sets, got []");
    EXPECT_EQ(
        err(R"([{"material": "red", "depth": 0.1, "polygons": [)" + sq + R"(], "colour": 1}])"),
        "f.json: /objects/0/facets/0/colour: unknown key (expected one of: material, depth, "
        "polygons)");
    EXPECT_EQ(err(R"([{"material": "red", "polygons": [)" + sq + "]}]"),
              "f.json: /objects/0/facets/0: missing key \"depth\"");
    EXPECT_EQ(err(R"([{"material": "blue", "depth": 0.1, "polygons": [)" + sq + "]}]"),
              "f.json: /objects/0/facets/0/material: unknown material \"blue\"");
    EXPECT_EQ(err(R"([{"material": "red", "depth": 0, "polygons": [)" + sq + "]}]"),
              "f.json: /objects/0/facets/0/depth: expected a number in (0, 1e15], got 0");
    EXPECT_EQ(
        err(R"([{"material": "red", "depth": 0.1, "polygons": []}])"),
        "f.json: /objects/0/facets/0/polygons: expected a non-empty array of polygons, got []");
    EXPECT_EQ(err(R"([{"material": "red", "depth": 0.1, "polygons": [[[0, 0, 0], [1, 0, 0]]]}])"),
              "f.json: /objects/0/facets/0/polygons/0: expected 3 to 256 vertices, got 2");
    EXPECT_EQ(
        err(R"([{"material": "red", "depth": 0.1, "polygons": [[[0, 0, 0], [1, 0], [0, 0, 1]]]}])"),
        "f.json: /objects/0/facets/0/polygons/0/1: expected an array of 3 numbers, got [1,0]");
}

TEST(Facets, RefusedWhereTheyCannotShade) {
    const std::string gouraud =
        R"({"image": {"width": 8, "height": 8}, "camera": {"location": [0, 0, 5]},
      "materials": {"a": {"ambient": {"ka": 1}}, "glass": {"ior": 1.5, "ambient": {"ka": 1}}},
      "objects": [{"type": "mesh", "source": "uv_sphere", "shading": "gouraud", "material": "a",
        "facets": [{"material": "a", "depth": 0.1,
                    "polygons": [[[0, 0, 1], [1, 0, 1], [1, 1, 1]]]}]}]})";
    EXPECT_EQ(input_error([&] {
                  load_scene_text(gouraud, "g.json");
              }).rfind("g.json: /objects/0/facets: a Gouraud-shaded mesh interpolates", 0),
              0u);
    std::string other_ior = gouraud;
    other_ior.replace(other_ior.find("\"gouraud\""), 9, "\"phong\"");
    other_ior.replace(other_ior.find("\"material\": \"a\", \"depth\""), 15,
                      "\"material\": \"glass\"");
    EXPECT_EQ(input_error([&] { load_scene_text(other_ior, "g.json"); }),
              "g.json: /objects/0/facets/0/material: material 'glass' has ior 1.5 and the "
              "object's 'a' 1; a facet shades the surface, the object's interior stays its own, "
              "so expected the same ior");
    // The scanline rasterizer draws no facets.
    std::string phong = gouraud;
    phong.replace(phong.find("\"gouraud\""), 9, "\"phong\"");
    RenderOptions o;
    o.renderer = RendererKind::Scanline;
    const Scene s = load_scene_text(phong, "g.json");
    EXPECT_EQ(input_error([&] { render(s, o); }),
              "g.json: /objects/0/facets: the scanline rasterizer has no facets (render the scene "
              "with the ray tracer)");
}

TEST(Facets, ExportNestsObjectPatternsFirstSetOutermost) {
    const std::string pov = export_povray(load_scene_text(floor_scene(), "floor.json"));
    EXPECT_NE(pov.find("#declare F_0_0 =\n  prism { linear_sweep linear_spline -0.01, 0.01, 5"),
              std::string::npos)
        << pov;
    EXPECT_NE(pov.find("texture { object { F_0_0 texture { object { F_0_1 texture { M_grey } "
                       "texture { M_red } } } texture { M_green } } }"),
              std::string::npos)
        << pov;
}

}  // namespace
}  // namespace specula
