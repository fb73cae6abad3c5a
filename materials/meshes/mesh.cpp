// SPDX-License-Identifier: Apache-2.0
#include "materials/meshes/mesh.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>

#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "imaging/memory_budget.h"
#include "materials/params/params.h"

namespace specula {

MeshShading mesh_shading_from(const std::string& name) {
    if (name == "flat") return MeshShading::Flat;
    if (name == "gouraud") return MeshShading::Gouraud;
    return MeshShading::Phong;
}

glm::dvec3 face_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    // A zero-area face has no normal; neither has one whose cross product over- or underflows.
    if (!(len > 0.0) || !std::isfinite(len)) return glm::dvec3(0.0);
    return n / len;
}

namespace {

// The angle of triangle (p, q, r) at p; 0 when an edge there has no length.
double corner_angle(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
    const glm::dvec3 a = q - p, b = r - p;
    const double la = glm::length(a), lb = glm::length(b);
    if (!(la > 0.0) || !(lb > 0.0)) return 0.0;
    // atan2 of |a x b| and a.b: accurate at every angle, unlike acos near 0 and pi.
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace

void compute_vertex_normals(MeshData& mesh, NormalRule rule) {
    const std::size_t n = mesh.positions.size();
    std::vector<glm::dvec3> sum(n, glm::dvec3(0.0)), first(n, glm::dvec3(0.0));
    for (const glm::uvec3& f : mesh.faces) {
        const glm::dvec3 &a = mesh.positions[f.x], &b = mesh.positions[f.y],
                         &c = mesh.positions[f.z];
        const glm::dvec3 nk = face_normal(a, b, c);
        if (nk == glm::dvec3(0.0)) continue;
        const double w[3] = {rule == NormalRule::Angle ? corner_angle(a, b, c) : 1.0,
                             rule == NormalRule::Angle ? corner_angle(b, c, a) : 1.0,
                             rule == NormalRule::Angle ? corner_angle(c, a, b) : 1.0};
        for (int k = 0; k < 3; ++k) {
            sum[f[k]] += w[k] * nk;
            if (first[f[k]] == glm::dvec3(0.0)) first[f[k]] = nk;
        }
    }
    mesh.normals.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const double len = glm::length(sum[v]);
        // Cancelling normals (a fold, or faces wound both ways) leave a sum of round-off:
        // below 1e-9 of one face's weight it points nowhere in particular.
        if (len > 1e-9)
            mesh.normals[v] = sum[v] / len;
        else
            mesh.normals[v] = first[v] != glm::dvec3(0.0) ? first[v] : glm::dvec3(0, 1, 0);
    }
    mesh.normal_index = mesh.faces;
}

namespace {

// A (segments + 1) x (rings + 1) grid of UVs, the seam's column repeated at u = 1.
// What a segments x rings grid holds at most, counted per corner of the (segments + 1) x
// (rings + 1) lattice: a position, a UV, a normal and the two sums compute_vertex_normals
// keeps per vertex, and two triangles' position, normal and UV indices.
constexpr std::uint64_t kGridBytesPerCorner =
    sizeof(glm::dvec3) * 4 + sizeof(glm::dvec2) + 2 * 3 * sizeof(glm::uvec3);

std::uint64_t grid_corners(int segments, int rings) {
    return std::uint64_t(segments + 1) * std::uint64_t(rings + 1);
}

// Room for the whole grid up front, so the vectors never double past what the budget counted.
void reserve_grid(MeshData& m, int segments, int rings) {
    const std::size_t corners = grid_corners(segments, rings);
    m.positions.reserve(corners);
    m.uvs.reserve(corners + 2 * std::size_t(segments));
    m.faces.reserve(2 * std::size_t(segments) * std::size_t(rings));
    m.uv_index.reserve(m.faces.capacity());
}

void grid_uvs(MeshData& m, int segments, int rings) {
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= segments; ++j)
            m.uvs.emplace_back(double(j) / segments, double(i) / rings);
}
unsigned grid_uv(int i, int j, int segments) {
    return unsigned(i * (segments + 1) + j);
}

// Two triangles (a, b, c), (a, c, d) of a quad whose corners run counter-clockwise seen from
// outside; `pa`.. are the positions' indices, `ua`.. the UVs'. Degenerate halves (at a pole)
// are left out by the callers.
void add_tri(MeshData& m, glm::uvec3 p, glm::uvec3 uv) {
    m.faces.push_back(p);
    m.uv_index.push_back(uv);
}

// The UV grid and the two triangles of every quad of a segments x rings grid without poles
// (the cylinder's and the torus's): `pos(i, j)` gives the position index of ring i, segment j
// (j may be `segments`, the seam, and i `rings`), and the UVs repeat the seam's column.
template <class Pos>
void add_grid(MeshData& m, int segments, int rings, Pos pos) {
    grid_uvs(m, segments, rings);
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const glm::uvec3 uv0(grid_uv(i, j, segments), grid_uv(i, j + 1, segments),
                                 grid_uv(i + 1, j + 1, segments));
            add_tri(m, {pos(i, j), pos(i, j + 1), pos(i + 1, j + 1)}, uv0);
            add_tri(m, {pos(i, j), pos(i + 1, j + 1), pos(i + 1, j)},
                    {uv0.x, uv0.z, grid_uv(i + 1, j, segments)});
        }
}

}  // namespace

MeshData uv_sphere(double radius, int segments, int rings) {
    MeshData m;
    reserve_grid(m, segments, rings);
    // Positions: the south pole, rings - 1 latitude circles, the north pole; u turns from +x
    // towards -z (POV-Ray's sphere map in Specula's axes), v from the south pole up.
    m.positions.emplace_back(0, -radius, 0);
    for (int i = 1; i < rings; ++i) {
        const double lat = M_PI * (double(i) / rings - 0.5);
        for (int j = 0; j < segments; ++j) {
            const double th = 2 * M_PI * j / segments;
            m.positions.emplace_back(radius * std::cos(lat) * std::cos(th), radius * std::sin(lat),
                                     -radius * std::cos(lat) * std::sin(th));
        }
    }
    m.positions.emplace_back(0, radius, 0);
    const unsigned north = unsigned(m.positions.size() - 1);
    const auto pos = [&](int i, int j) -> unsigned {
        if (i == 0) return 0;
        if (i == rings) return north;
        return unsigned(1 + (i - 1) * segments + (j % segments));
    };
    grid_uvs(m, segments, rings);
    // The poles' UVs: the middle of each segment, so a texture's pole pinches evenly.
    const unsigned pole_uv = unsigned(m.uvs.size());
    for (int j = 0; j < segments; ++j)
        m.uvs.emplace_back((j + 0.5) / segments, 0.0);
    for (int j = 0; j < segments; ++j)
        m.uvs.emplace_back((j + 0.5) / segments, 1.0);
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const unsigned a = pos(i, j), b = pos(i, j + 1), c = pos(i + 1, j + 1),
                           d = pos(i + 1, j);
            const unsigned ua = grid_uv(i, j, segments), ub = grid_uv(i, j + 1, segments),
                           uc = grid_uv(i + 1, j + 1, segments), ud = grid_uv(i + 1, j, segments);
            if (i == 0) {
                add_tri(m, {a, c, d}, {pole_uv + j, uc, ud});
            } else if (i == rings - 1) {
                add_tri(m, {a, b, c}, {ua, ub, pole_uv + segments + j});
            } else {
                add_tri(m, {a, b, c}, {ua, ub, uc});
                add_tri(m, {a, c, d}, {ua, uc, ud});
            }
        }
    return m;
}

MeshData cylinder(double radius, double height, int segments, int rings) {
    MeshData m;
    reserve_grid(m, segments, rings);
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double th = 2 * M_PI * j / segments;
            m.positions.emplace_back(radius * std::cos(th), height * (double(i) / rings - 0.5),
                                     -radius * std::sin(th));
        }
    add_grid(m, segments, rings,
             [&](int i, int j) { return unsigned(i * segments + (j % segments)); });
    return m;
}

MeshData torus(double major, double minor, int segments, int rings) {
    MeshData m;
    reserve_grid(m, segments, rings);
    // theta around the y axis (segments), phi around the tube from the outer equator up (rings).
    for (int j = 0; j < segments; ++j) {
        const double th = 2 * M_PI * j / segments;
        const glm::dvec3 radial(std::cos(th), 0, -std::sin(th));
        for (int i = 0; i < rings; ++i) {
            const double ph = 2 * M_PI * i / rings;
            m.positions.push_back((major + minor * std::cos(ph)) * radial +
                                  glm::dvec3(0, minor * std::sin(ph), 0));
        }
    }
    // Along theta then up phi: outward, as the sphere's quads (u around, v up).
    add_grid(m, segments, rings,
             [&](int i, int j) { return unsigned((j % segments) * rings + (i % rings)); });
    return m;
}

std::shared_ptr<const MeshData> build_mesh(const ParamSet& p) {
    const std::string source = p.str("source"), normals = p.str("normals");
    const std::string key =
        source + "|" + p.str("file") + "|" + normals + "|" + std::to_string(p.number("radius")) +
        "|" + std::to_string(p.number("minor_radius")) + "|" + std::to_string(p.number("height")) +
        "|" + std::to_string(int(p.number("segments"))) + "|" +
        std::to_string(int(p.number("rings")));
    std::string stamp;
    if (source == "file") {
        std::error_code ec;
        const auto t = std::filesystem::last_write_time(p.str("file"), ec);
        if (!ec) stamp = std::to_string(t.time_since_epoch().count());
    }
    const std::string full = key + "|" + stamp;
    // A few meshes stay cached: the scene check, the bounds, the renderer and the export each
    // make the shape anew. Entries nobody else holds are let go beyond that.
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const MeshData>> cache;
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (auto it = cache.find(full); it != cache.end()) return it->second;
    }
    const NormalRule rule = normals == "angle"  ? NormalRule::Angle
                            : normals == "file" ? NormalRule::File
                                                : NormalRule::Average;
    const int seg = int(p.number("segments")), rings = int(p.number("rings"));
    // Each bound alone lets the product ask for 10^10 quads; the grid is bounded as a whole.
    constexpr long long kMaxGridQuads = 10'000'000;
    if (source != "file" && (long long)seg * rings > kMaxGridQuads)
        throw InputError(
            "segments: " + std::to_string(seg) + " segments x " + std::to_string(rings) +
            " rings = " + std::to_string((long long)seg * rings) + " quads; expected at most " +
            std::to_string(kMaxGridQuads) + " (an OBJ file takes more)");
    if (source != "file")
        if (const std::uint64_t need = grid_corners(seg, rings) * kGridBytesPerCorner,
            can = allocatable_bytes();
            need > can)
            throw InputError("segments: " + std::to_string(seg) + " segments x " +
                             std::to_string(rings) + " rings need up to " + byte_size(need) +
                             " for the mesh; " + allocatable_phrase(can));
    MeshData m;
    if (source == "uv_sphere")
        m = uv_sphere(p.number("radius"), seg, rings);
    else if (source == "cylinder")
        m = cylinder(p.number("radius"), p.number("height"), seg, rings);
    else if (source == "torus")
        m = torus(p.number("radius"), p.number("minor_radius"), seg, rings);
    else
        m = load_obj(p.str("file"), rule == NormalRule::File);
    if (rule != NormalRule::File) compute_vertex_normals(m, rule);
    auto shared = std::make_shared<const MeshData>(std::move(m));
    const std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= 4)
        for (auto it = cache.begin(); it != cache.end();)
            it = it->second.use_count() == 1 ? cache.erase(it) : std::next(it);
    cache[full] = shared;
    return shared;
}

}  // namespace specula
