// SPDX-License-Identifier: Apache-2.0
// Wavefront OBJ through tinyobjloader (its double-precision build). tinyobjloader reads a
// coordinate it cannot parse as 0 and says nothing, so every `v`, `vn` and `vt` line is first
// checked here, and a NaN or an infinity is refused with its line.
#include <cmath>
#include <cstdlib>
#include <fstream>

#include <tiny_obj_loader.h>

#include "imaging/error.h"
#include "materials/meshes/mesh.h"

namespace specula {
namespace {

// Throws at the first vertex line whose numbers are not all finite.
void check_finite(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw InputError("file: cannot read " + file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::size_t at = line.find_first_not_of(" \t");
        if (at == std::string::npos || line[at] != 'v') continue;
        const std::size_t end = line.find_first_of(" \t", at);
        const std::string tag = line.substr(at, end - at);
        if (tag != "v" && tag != "vn" && tag != "vt") continue;
        const char* s = line.c_str() + end;
        for (;;) {
            char* next = nullptr;
            const double x = std::strtod(s, &next);
            if (next == s) break;
            if (!std::isfinite(x))
                throw InputError("file: " + file + ":" + std::to_string(number) + ": `" + tag +
                                 "` has a coordinate that is not a finite number");
            s = next;
        }
    }
}

}  // namespace

MeshData load_obj(const std::string& file, bool want_file_normals) {
    if (file.empty()) throw InputError("file: expected an OBJ file name");
    check_finite(file);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(file, config))
        throw InputError("file: " + file + ": " +
                         (reader.Error().empty() ? "not a readable OBJ file" : reader.Error()));
    const tinyobj::attrib_t& at = reader.GetAttrib();
    MeshData m;
    for (std::size_t i = 0; i + 2 < at.vertices.size(); i += 3)
        m.positions.emplace_back(at.vertices[i], at.vertices[i + 1], at.vertices[i + 2]);
    for (std::size_t i = 0; i + 2 < at.normals.size(); i += 3)
        m.normals.emplace_back(at.normals[i], at.normals[i + 1], at.normals[i + 2]);
    for (std::size_t i = 0; i + 1 < at.texcoords.size(); i += 2)
        m.uvs.emplace_back(at.texcoords[i], at.texcoords[i + 1]);
    // UVs are carried when every corner has one; normals are read only when asked for.
    bool all_uv = !m.uvs.empty(), all_n = true;
    for (const tinyobj::shape_t& s : reader.GetShapes()) {
        const auto& idx = s.mesh.indices;
        for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
            glm::uvec3 f, n, t;
            for (int c = 0; c < 3; ++c) {
                const tinyobj::index_t& i = idx[k + c];
                if (i.vertex_index < 0 || std::size_t(i.vertex_index) >= m.positions.size())
                    throw InputError("file: " + file + ": a face refers to vertex " +
                                     std::to_string(i.vertex_index + 1) + " of " +
                                     std::to_string(m.positions.size()));
                f[c] = unsigned(i.vertex_index);
                all_n =
                    all_n && i.normal_index >= 0 && std::size_t(i.normal_index) < m.normals.size();
                all_uv =
                    all_uv && i.texcoord_index >= 0 && std::size_t(i.texcoord_index) < m.uvs.size();
                n[c] = unsigned(std::max(i.normal_index, 0));
                t[c] = unsigned(std::max(i.texcoord_index, 0));
            }
            m.faces.push_back(f);
            m.normal_index.push_back(n);
            m.uv_index.push_back(t);
        }
    }
    if (m.faces.empty()) throw InputError("file: " + file + ": no faces");
    if (!all_uv) {
        m.uvs.clear();
        m.uv_index.clear();
    }
    if (want_file_normals) {
        if (!all_n)
            throw InputError("normals: " + file +
                             " does not give every face corner a normal (`f v/t/n`); "
                             "use \"average\" or \"angle\"");
        // The file's normals, unit length; a zero one (no direction) becomes +y.
        for (glm::dvec3& v : m.normals) {
            const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
            v = len > 0 ? v / len : glm::dvec3(0, 1, 0);
        }
    } else {
        m.normals.clear();
        m.normal_index.clear();
    }
    return m;
}

}  // namespace specula
