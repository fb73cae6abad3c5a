// SPDX-License-Identifier: Apache-2.0
// POV-Ray's mesh2: its vertex, normal and uv arrays and their index arrays, each `name { count,
// item, item ... }`, read as written and checked (counts, indices in range) so that the OBJ the
// scene import writes from them is whole. Per-vertex textures (texture_list) have no Specula
// counterpart.
#include <cmath>

#include "importer/pov_parser.h"

namespace specula::pov {
namespace {

// More items than any mesh a scene file carries; a count beyond it is refused before anything
// is allocated for it.
constexpr double kMaxItems = 1e7;

}  // namespace

std::shared_ptr<const Mesh2> Parser::mesh2() {
    auto m = std::make_shared<Mesh2>();
    bool faces = false;
    Position faces_at;
    // Reads `{ count, item, ... }` with `item` called once per entry.
    const auto array = [&](const Token& k, const auto& item) {
        expect_open(k.text.c_str());
        const Token at = peek();
        const double n = number();
        if (!(n >= 0) || n > kMaxItems || n != std::floor(n))
            throw SyntaxError(at.at,
                              "a " + k.text + " count must be a whole number in [0, " + "10^7]");
        for (long long i = 0; i < (long long)n; ++i) {
            if (peek().symbol(",")) next();
            item();
        }
        if (peek().symbol(",")) next();
        const Token close = next();
        if (!close.symbol("}"))
            expected(close,
                     "'}' after the " + std::to_string((long long)n) + " entries of " + k.text);
    };
    const auto index3 = [&](std::vector<std::array<long long, 3>>& out, const Token& k) {
        array(k, [&] {
            const Vec v = vector(3);
            std::array<long long, 3> f{};
            for (int i = 0; i < 3; ++i) {
                const double x = v.v[std::size_t(i)];
                if (!(x >= 0) || x > kMaxItems)
                    throw SyntaxError(k.at, "an index of " + k.text + " is not in [0, 10^7]");
                f[std::size_t(i)] = (long long)x;
            }
            out.push_back(f);
        });
    };
    for (;;) {
        const Token& t = peek();
        if (t.word("vertex_vectors")) {
            const Token k = next();
            array(k, [&] { m->vertices.push_back(vec3()); });
        } else if (t.word("normal_vectors")) {
            const Token k = next();
            array(k, [&] { m->normals.push_back(vec3()); });
        } else if (t.word("uv_vectors")) {
            const Token k = next();
            array(k, [&] {
                const Vec v = vector(2);
                m->uvs.push_back({v.v[0], v.v[1]});
            });
        } else if (t.word("face_indices")) {
            faces = true;
            faces_at = t.at;
            index3(m->faces, next());
        } else if (t.word("normal_indices")) {
            index3(m->normal_indices, next());
        } else if (t.word("uv_indices")) {
            index3(m->uv_indices, next());
        } else if (t.word("texture_list")) {
            unsupported(next(), "a mesh2's texture_list (per-vertex textures)");
        } else if (t.word("inside_vector")) {
            next();
            vec3();  // only media and CSG ask a mesh for its inside
        } else {
            break;
        }
    }
    if (!faces || m->faces.empty()) throw SyntaxError(peek().at, "a mesh2 needs face_indices");
    const Position at = faces_at;  // the indices are checked where the faces are written
    const auto check = [&](const std::vector<std::array<long long, 3>>& idx, std::size_t size,
                           const char* what) {
        for (const auto& f : idx)
            for (long long i : f)
                if (i >= (long long)size)
                    throw SyntaxError(at, std::string("a mesh2's ") + what + " index " +
                                              std::to_string(i) + " is past its " +
                                              std::to_string(size) + " entries");
    };
    check(m->faces, m->vertices.size(), "vertex");
    const auto same_count = [&](const std::vector<std::array<long long, 3>>& idx,
                                const char* what) {
        if (!idx.empty() && idx.size() != m->faces.size())
            throw SyntaxError(at, std::string("a mesh2's ") + what + " has " +
                                      std::to_string(idx.size()) + " entries for " +
                                      std::to_string(m->faces.size()) + " faces");
    };
    same_count(m->normal_indices, "normal_indices");
    same_count(m->uv_indices, "uv_indices");
    // Without their own indices, normals and uvs follow the vertices.
    if (!m->normals.empty())
        check(m->normal_indices.empty() ? m->faces : m->normal_indices, m->normals.size(),
              "normal");
    if (!m->uvs.empty())
        check(m->uv_indices.empty() ? m->faces : m->uv_indices, m->uvs.size(), "uv");
    return m;
}

}  // namespace specula::pov
