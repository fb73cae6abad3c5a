// SPDX-License-Identifier: Apache-2.0
// Triangle meshes: the plain vertex-normal average and the angle-weighted one against values
// worked by hand, degenerate input (zero-area faces, cancelling normals, non-manifold edges,
// non-finite coordinates), the tessellated primitives' counts and orientation, the Phong
// normal and uv of a hit, Gouraud vertex intensities, and the mesh2 export of each method.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/meshes/mesh.h"
#include "materials/meshes/mesh_shading.h"
#include "materials/model/registry.h"
#include "materials/params/builder.h"
#include "renderer/mesh_shading.h"
#include "sceneio/scene_json.h"
#include "support/allocatable_cap.h"
#include "support/input_error.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double eps = 1e-12) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

MeshData triangles(std::vector<glm::dvec3> p, std::vector<glm::uvec3> f) {
    MeshData m;
    m.positions = std::move(p);
    m.faces = std::move(f);
    return m;
}

// A temporary OBJ file with the given text; removed with the object.
struct ObjFile {
    std::filesystem::path path;
    explicit ObjFile(const std::string& text, const std::string& name = "mesh_test.obj")
        : path(std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name)) {
        std::ofstream(path) << text;
    }
    ~ObjFile() { std::filesystem::remove(path); }
};

TEST(MeshNormals, SeedAverageOfTwoFacesAtRightAngles) {
    // Face 0 in z = 0 (normal +z), face 1 in x = 0 (normal +x), sharing the edge O-(0,1,0).
    MeshData m = triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 2, 3}});
    compute_vertex_normals(m, NormalRule::Average);
    const double h = 1 / std::sqrt(2.0);
    expect_near(m.normals[0], {h, 0, h});  // (N_0 + N_1) / |N_0 + N_1|
    expect_near(m.normals[2], {h, 0, h});
    expect_near(m.normals[1], {0, 0, 1});  // one face only: its own normal
    expect_near(m.normals[3], {1, 0, 0});
    EXPECT_EQ(m.normal_index, m.faces);
}

TEST(MeshNormals, AngleWeightedFollowsTheCornerAngles) {
    // At O: face 0 has a 90-degree corner (normal +z), face 1 a 45-degree one (normal +x).
    MeshData m = triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}}, {{0, 1, 2}, {0, 2, 3}});
    MeshData avg = m;
    compute_vertex_normals(m, NormalRule::Angle);
    compute_vertex_normals(avg, NormalRule::Average);
    expect_near(m.normals[0], glm::normalize(glm::dvec3(M_PI / 4, 0, M_PI / 2)));
    expect_near(avg.normals[0], glm::normalize(glm::dvec3(1, 0, 1)));
}

TEST(MeshNormals, DegenerateInputGivesUnitNormals) {
    MeshData m = triangles(
        {
            {0, 0, 0},
            {1, 0, 0},
            {0, 1, 0},  // a proper face
            {2, 0, 0},
            {3, 0, 0},
            {4, 0, 0},  // collinear: zero area
            {5, 5, 5},  // only in a face with a repeated vertex
            {0, 0, 5},
            {1, 0, 5},
            {0, 1, 5},  // the same face twice, wound both ways
        },
        {{0, 1, 2}, {3, 4, 5}, {6, 6, 6}, {0, 2, 1}, {7, 8, 9}, {7, 9, 8}});
    compute_vertex_normals(m, NormalRule::Average);
    compute_vertex_normals(m, NormalRule::Angle);
    for (const glm::dvec3& n : m.normals)
        EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    // Zero-area faces add nothing: a vertex only they touch gets +y.
    expect_near(m.normals[4], {0, 1, 0});
    expect_near(m.normals[6], {0, 1, 0});
    // Normals summing to zero (inconsistent winding): the first proper face's normal.
    expect_near(m.normals[7], {0, 0, 1});
    expect_near(m.normals[0], {0, 0, 1});
}

TEST(MeshNormals, NonManifoldEdgeIsAveragedLikeAnyOther) {
    // Three faces on one edge (a "book" of three pages), normals +z, +x and -z.
    MeshData m = triangles({{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {-1, 0, 0}},
                           {{0, 2, 1}, {0, 1, 3}, {0, 1, 4}});
    compute_vertex_normals(m, NormalRule::Average);
    const glm::dvec3 n0 = face_normal(m.positions[0], m.positions[2], m.positions[1]);
    const glm::dvec3 n1 = face_normal(m.positions[0], m.positions[1], m.positions[3]);
    const glm::dvec3 n2 = face_normal(m.positions[0], m.positions[1], m.positions[4]);
    expect_near(m.normals[0], glm::normalize(n0 + n1 + n2));
}

TEST(MeshPrimitives, CountsAndOutwardFaces) {
    const MeshData s = uv_sphere(2.0, 8, 4);
    EXPECT_EQ(s.positions.size(), 2u + 3u * 8u);
    EXPECT_EQ(s.faces.size(), 2u * 8u * 3u);
    EXPECT_EQ(s.uv_index.size(), s.faces.size());
    const MeshData t = torus(1.0, 0.25, 12, 6), c = cylinder(1.0, 2.0, 10, 3);
    EXPECT_EQ(t.faces.size(), 2u * 12u * 6u);
    EXPECT_EQ(c.positions.size(), 10u * 4u);
    const auto outward = [](const MeshData& m, auto centre_of) {
        for (const glm::uvec3& f : m.faces) {
            const glm::dvec3 a = m.positions[f.x], b = m.positions[f.y], c = m.positions[f.z];
            const glm::dvec3 mid = (a + b + c) / 3.0;
            EXPECT_GT(glm::dot(face_normal(a, b, c), mid - centre_of(mid)), 0.0);
        }
    };
    outward(s, [](glm::dvec3) { return glm::dvec3(0.0); });
    outward(c, [](glm::dvec3 p) { return glm::dvec3(0, p.y, 0); });
    outward(t, [](glm::dvec3 p) { return glm::normalize(glm::dvec3(p.x, 0, p.z)); });
    // Averaged normals of a 32 x 16 sphere stay within 1.5 degrees of the radial direction
    // (measured: 1.17 degrees, on the rings next to the poles, where a fan of pole triangles
    // meets the quads' halves and the unweighted average leans towards the pole).
    MeshData fine = uv_sphere(1.0, 32, 16);
    compute_vertex_normals(fine, NormalRule::Average);
    for (std::size_t i = 0; i < fine.positions.size(); ++i)
        EXPECT_GT(glm::dot(fine.normals[i], glm::normalize(fine.positions[i])),
                  std::cos(1.5 * M_PI / 180));
}

TEST(MeshObj, ReadsQuadsUvsAndNormals) {
    const ObjFile f(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 2\n"
        "f 1/1/1 2/2/1 3/3/1 4/4/1\n");
    const MeshData m = load_obj(f.path.string(), true);
    ASSERT_EQ(m.faces.size(), 2u);  // the quad, fanned
    ASSERT_TRUE(m.has_uv());
    expect_near(m.normals[0], {0, 0, 1});  // normalised
    EXPECT_EQ(m.uvs[m.uv_index[1].z], glm::dvec2(0, 1));
}

TEST(MeshObj, NonFiniteCoordinatesAreRefusedWithTheirLine) {
    for (const char* bad : {"nan", "inf", "-1e999"}) {
        const ObjFile f(std::string("v 0 0 0\nv 1 0 0\n# a comment\nv 0 ") + bad + " 0\nf 1 2 3\n");
        const std::string msg = testing::input_error([&] { load_obj(f.path.string(), false); });
        EXPECT_NE(msg.find(f.path.string() + ":4:"), std::string::npos) << msg;
        EXPECT_EQ(msg.rfind("file: ", 0), 0u) << msg;
    }
}

TEST(MeshObj, FileNormalsMustBeThere) {
    const ObjFile f("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_NE(testing::input_error([&] { load_obj(f.path.string(), true); }).find("normals: "),
              std::string::npos);
    const ObjFile g("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "bad_index.obj");
    EXPECT_NE(testing::input_error([&] { load_obj(g.path.string(), false); }).find("vertex 7"),
              std::string::npos);
}

TEST(MeshScene, BadFileIsNamedWithItsJsonPointer) {
    const ObjFile f("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
    const std::string msg = testing::input_error([&] {
        load_scene_text(R"({"materials": {"m": {"lambert": {}}}, "objects": [{"type": "mesh",
                           "file": ")" +
                            f.path.string() + R"(", "material": "m"}]})",
                        "scene.json");
    });
    EXPECT_EQ(msg, "scene.json: /objects/0/file: " + f.path.string() +
                       ":2: `v` has a coordinate that is not a finite number");
}

std::unique_ptr<Shape> make_mesh(const std::map<std::string, ParamValue>& given,
                                 const Placement& place = {}) {
    const ShapePlugin* p = Registry::global().find<ShapePlugin>("mesh");
    return p->create(validate_params(p->info().schema, given, "test: "), Transform(place.steps()),
                     RenderFrame{});
}

TEST(MeshShape, PhongNormalIsTheRenormalisedBarycentricBlend) {
    const ObjFile f(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 1 0 1\nvn 0 1 1\n"
        "f 1/1/1 2/2/2 3/3/3\n");
    const auto shape = make_mesh({{"file", f.path.string()}, {"normals", std::string("file")}},
                                 Placement().scale({2, 1, 1}));
    SurfaceInteraction si;
    // The ray straight down -z through object point (0.25, 0.25): barycentrics (0.5, .25, .25).
    const glm::vec3 o(0.5f, 0.25f, 1.0f), d(0, 0, -1);
    si.P = o + d;
    shape->decode({o, d, 1.0f, 0, {0.25f, 0.25f}, {0, 0, 0}}, si, Fill{true, true, true});
    const double h = 1 / std::sqrt(2.0);
    // Object-space blend 0.5 (0,0,1) + 0.25 (h,0,h) + 0.25 (0,h,h), then M^-T = diag(1/2, 1, 1).
    const glm::dvec3 blend =
        glm::dvec3(0, 0, 0.5) + 0.25 * glm::dvec3(h, 0, h) + 0.25 * glm::dvec3(0, h, h);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(blend.x / 2, blend.y, blend.z));
    expect_near(glm::dvec3(si.Ns), expected, 1e-6);
    expect_near(glm::dvec3(si.Ng), {0, 0, 1}, 1e-7);
    expect_near(si.P_object, {0.25, 0.25, 0}, 1e-7);
    EXPECT_NEAR(si.uv.x, 0.25f, 1e-6f);
    EXPECT_NEAR(si.uv.y, 0.25f, 1e-6f);
    // A ray from behind: the shading normal turns by its own sign, as POV-Ray's.
    SurfaceInteraction back = si;
    turn_shading_normal(back, glm::vec3(0, 0, 1));
    expect_near(glm::dvec3(back.N), -expected, 1e-6);
    // Flat shading has no interpolated normal.
    SurfaceInteraction flat;
    make_mesh({{"file", f.path.string()}, {"shading", std::string("flat")}})
        ->decode({o, d, 1.0f, 0, {0.25f, 0.25f}, {0, 0, 0}}, flat, Fill{});
    EXPECT_EQ(flat.Ns, glm::vec3(0.0f));
}

TEST(MeshShape, GouraudIntensitiesAreTheModelAtTheVertices) {
    // One triangle in z = 0 facing +z, Lambert kd 0.5 on C = (1, 0.5, 0.25), a light straight
    // above vertex 0 at height 1: I_v = kd C (N.L) with N.L = 1 / |(x_v, y_v, 1)|.
    const ObjFile f("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const Scene scene =
        SceneBuilder()
            .camera(looking_at({0, 0, 5}, {0, 0, 0}))
            .point_light({0, 0, 1}, {1, 1, 1})
            .material("m", Material::none().color({1, 0.5, 0.25}).term("lambert", {{"kd", 0.5}}))
            .object("mesh", {{"file", f.path.string()}, {"shading", std::string("gouraud")}}, "m")
            .build();
    const auto shape = make_mesh({{"file", f.path.string()}, {"shading", std::string("gouraud")}});
    const VertexColors vc = gouraud_vertex_colors(scene, 0, *shape, Registry::global());
    ASSERT_EQ(vc.color.size(), 3u);
    const glm::dvec3 c(1, 0.5, 0.25);
    expect_near(glm::dvec3(vc.color[vc.index[0].x]), 0.5 * c, 1e-6);
    expect_near(glm::dvec3(vc.color[vc.index[0].y]), 0.5 * c / std::sqrt(2.0), 1e-6);
    // Interpolated with the barycentrics (u, v) of P = (1 - u - v) P0 + u P1 + v P2.
    const glm::vec3 mid = gouraud_at(vc, 0, {0.5f, 0.0f});
    expect_near(glm::dvec3(mid), 0.5 * (0.5 * c + 0.5 * c / std::sqrt(2.0)), 1e-6);
    // What the method cannot carry is refused, naming the object.
    const Scene mirror =
        SceneBuilder()
            .material("m", Material::lambert().term("mirror", {{"kr", glm::dvec3(0.5)}}))
            .object("mesh", {{"file", f.path.string()}, {"shading", std::string("gouraud")}}, "m")
            .build();
    EXPECT_NE(testing::input_error([&] {
                  gouraud_vertex_colors(mirror, 0, *shape, Registry::global());
              }).find("/objects/0/shading: gouraud shading evaluates"),
              std::string::npos);
    // A film of constant thickness is carried (the vertices' model tints it); a turbulent one
    // follows the point, which the vertices cannot.
    const auto with_film = [&](double turbulence) {
        return SceneBuilder()
            .material("m", Material::lambert().irid(0.4, 0.5, turbulence))
            .object("mesh", {{"file", f.path.string()}, {"shading", std::string("gouraud")}}, "m")
            .build();
    };
    EXPECT_EQ(gouraud_vertex_colors(with_film(0), 0, *shape, Registry::global()).color.size(), 3u);
    EXPECT_NE(testing::input_error([&] {
                  gouraud_vertex_colors(with_film(0.3), 0, *shape, Registry::global());
              }).find("material 'm' has a turbulent iridescent film"),
              std::string::npos);
}

TEST(MeshExport, EachMethodWritesItsMesh2) {
    const auto scene_for = [](const std::string& shading) {
        return SceneBuilder()
            .point_light({0, 5, 5}, {1, 1, 1})
            .material("m", Material::phong())
            .object("mesh",
                    {{"source", std::string("uv_sphere")},
                     {"segments", 6.0},
                     {"rings", 3.0},
                     {"shading", shading}},
                    "m")
            .build();
    };
    const std::string flat = export_povray(scene_for("flat"));
    const std::string phong = export_povray(scene_for("phong"));
    const std::string gouraud = export_povray(scene_for("gouraud"));
    for (const std::string* s : {&flat, &phong, &gouraud}) {
        EXPECT_NE(s->find("mesh2 {"), std::string::npos);
        EXPECT_NE(s->find("vertex_vectors { 14,"), std::string::npos);  // 2 poles + 2 x 6
        EXPECT_NE(s->find("face_indices { 24,"), std::string::npos);
    }
    EXPECT_EQ(flat.find("normal_vectors"), std::string::npos);
    EXPECT_NE(phong.find("normal_vectors { 14,"), std::string::npos);
    EXPECT_NE(phong.find("normal_indices { 24,"), std::string::npos);
    EXPECT_NE(gouraud.find("texture_list { 14,"), std::string::npos);
    EXPECT_NE(gouraud.find("finish { ambient 0 diffuse 0 emission 1 }"), std::string::npos);
    EXPECT_EQ(gouraud.find("normal_vectors"), std::string::npos);
}

// Sizes the input asks for are checked against what can be allocated before anything is
// built: the tessellation, and then the mesh2 text, which is several times the mesh.
Scene torus_scene(double segments, double rings) {
    return SceneBuilder()
        .point_light({0, 5, 5}, {1, 1, 1})
        .material("m", Material::phong())
        .object("mesh",
                {{"source", std::string("torus")}, {"segments", segments}, {"rings", rings}}, "m")
        .build();
}

TEST(MeshBudget, TessellationAndExportAreRefusedBeyondWhatCanBeAllocated) {
    const testing::AllocatableCap cap(std::uint64_t(4) << 20);  // 4 MiB
    const std::string big = testing::input_error([] { export_povray(torus_scene(1000, 1000)); });
    EXPECT_NE(
        big.find("segments: 1000 segments x 1000 rings need up to 175.8 MiB (184368184 bytes) "
                 "for the mesh; only 4.0 MiB (4194304 bytes) can be allocated"),
        std::string::npos)
        << big;
    // 101 x 101 corners fit the mesh (1.9 MB), not its text and the text's copies.
    const std::string text = testing::input_error([] { export_povray(torus_scene(100, 100)); });
    EXPECT_NE(text.find("the mesh2 text of 20000 triangles needs up to "), std::string::npos)
        << text;
    EXPECT_NE(text.find("; only 4.0 MiB (4194304 bytes) can be allocated"), std::string::npos)
        << text;
    const testing::AllocatableCap more(std::uint64_t(64) << 20);
    EXPECT_NE(export_povray(torus_scene(100, 100)).find("face_indices { 20000,"),
              std::string::npos);
}

// The grids reserve what they hold, so building one never doubles a vector past the budget.
TEST(MeshBudget, GridsAreBuiltInTheirReservation) {
    for (const MeshData& m : {cylinder(1.0, 2.0, 37, 11), torus(1.0, 0.25, 37, 11)}) {
        EXPECT_LE(m.positions.capacity(), std::size_t(38 * 12));
        EXPECT_EQ(m.faces.capacity(), m.faces.size());
        EXPECT_EQ(m.uv_index.capacity(), m.uv_index.size());
    }
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// FNV-1a over a mesh's topology (faces, uv indices) and its UVs' bits: j / segments is
// correctly rounded, so the digest is the same on every IEEE machine. Positions (cos, sin)
// are left out, as they may differ by libm.
std::uint64_t topology_digest(const MeshData& m) {
    std::uint64_t h = 1469598103934665603ull;
    const auto add = [&](const void* p, std::size_t n) {
        const unsigned char* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i)
            h = (h ^ b[i]) * 1099511628211ull;
    };
    add(m.faces.data(), m.faces.size() * sizeof(glm::uvec3));
    add(m.uv_index.data(), m.uv_index.size() * sizeof(glm::uvec3));
    add(m.uvs.data(), m.uvs.size() * sizeof(glm::dvec2));
    return h;
}

// The cylinder's and torus's quad grids share one triangulation helper; these digests were
// taken from the builders before it was factored out, so the meshes stay identical.
TEST(MeshPrimitives, GridTriangulationUnchangedByRefactor) {
    struct Case {
        int segments, rings;
        std::uint64_t cylinder, torus;
    };
    const Case cases[] = {
        {3, 2, 10934084859811332124ull, 1058679702100610866ull},
        {12, 6, 11876767262109881803ull, 4850910313165228107ull},
        {7, 5, 16210079350743043809ull, 9179138816890440284ull},
    };
    for (const Case& c : cases) {
        const MeshData cy = cylinder(1.0, 2.0, c.segments, c.rings);
        const MeshData to = torus(1.0, 0.25, c.segments, c.rings);
        std::printf("grid %d x %d: cylinder %llu torus %llu\n", c.segments, c.rings,
                    (unsigned long long)topology_digest(cy),
                    (unsigned long long)topology_digest(to));
        EXPECT_EQ(topology_digest(cy), c.cylinder) << c.segments << " x " << c.rings;
        EXPECT_EQ(topology_digest(to), c.torus) << c.segments << " x " << c.rings;
        EXPECT_EQ(cy.faces.size(), std::size_t(2 * c.segments * c.rings));
        EXPECT_EQ(to.faces.size(), std::size_t(2 * c.segments * c.rings));
    }
}

}  // namespace
}  // namespace specula
