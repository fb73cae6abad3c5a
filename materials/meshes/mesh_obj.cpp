// SPDX-License-Identifier: Apache-2.0
// Wavefront OBJ through tinyobjloader (its double-precision build). tinyobjloader reads a
// number it cannot parse as 0 and says nothing, and reads any file it is given (a FIFO, a
// device), so the file and each material library it names are checked first, and every line
// that tinyobjloader would read loosely is checked here, with its line number.
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <tiny_obj_loader.h>

#include "imaging/error.h"
#include "imaging/input_file.h"
#include "materials/meshes/mesh.h"
#include "materials/model/scene.h"

namespace specula {
namespace {

// tinyobjloader triangulates a polygon in time quadratic in its corners, so a face may have at
// most this many (a 10^5-gon would take half a minute).
constexpr std::size_t kMaxFaceCorners = 256;

struct LineCheck {
    const std::string& file;
    int number;

    [[noreturn]] void bad(const std::string& what) const {
        throw InputError("file: " + file + ":" + std::to_string(number) + ": " + what);
    }
};

// Coordinates within the range the renderer resolves (kMaxCoordinate), as for a scene's own.
void check_numbers(const LineCheck& at, const std::string& tag, const char* s) {
    for (;;) {
        char* next = nullptr;
        const double x = std::strtod(s, &next);
        if (next == s) break;
        if (!std::isfinite(x)) at.bad("`" + tag + "` has a coordinate that is not a finite number");
        if (std::abs(x) > kMaxCoordinate)
            at.bad("`" + tag +
                   "` has a coordinate beyond 1e15 in magnitude, which the renderer "
                   "cannot resolve");
        s = next;
    }
}

// Each corner of a face is v, v/t, v//n or v/t/n with whole (possibly negative) indices that
// fit an int; tinyobjloader would read "1.5" as 1 and wrap 99999999999999999999.
void check_face(const LineCheck& at, const std::string& rest) {
    std::size_t corners = 0, pos = 0;
    while ((pos = rest.find_first_not_of(" \t", pos)) != std::string::npos) {
        const std::size_t end = std::min(rest.find_first_of(" \t", pos), rest.size());
        const std::string corner = rest.substr(pos, end - pos);
        pos = end;
        if (++corners > kMaxFaceCorners)
            at.bad("a face with more than " + std::to_string(kMaxFaceCorners) +
                   " corners; split it into smaller faces");
        std::size_t k = 0;
        for (int part = 0; k <= corner.size() && part < 3; ++part) {
            const std::size_t slash = std::min(corner.find('/', k), corner.size());
            const std::string index = corner.substr(k, slash - k);
            k = slash + 1;
            if (index.empty() && part > 0) continue;  // v//n, v/t/
            errno = 0;
            char* end_ptr = nullptr;
            const long long v = std::strtoll(index.c_str(), &end_ptr, 10);
            if (index.empty() || *end_ptr != '\0' || errno == ERANGE || v == 0 || v > INT_MAX ||
                v < -INT_MAX)
                at.bad("face corner `" + corner +
                       "`: expected whole, non-zero vertex indices (v, v/t, v//n or v/t/n)");
        }
        if (k <= corner.size()) at.bad("face corner `" + corner + "`: more than three indices");
    }
}

// Checks every line tinyobjloader reads loosely, and every material library the file names.
// Lines end at "\n", "\r\n" or a lone "\r", as tinyobjloader splits them.
void check_lines(const std::string& file) {
    check_input_file(file, "OBJ file", kMaxMeshFileBytes);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError("file: cannot read " + file);
    const std::filesystem::path dir = std::filesystem::path(file).parent_path();
    std::string chunk;
    int number = 0;
    while (std::getline(in, chunk)) {
        for (std::size_t b = 0; b <= chunk.size();) {
            std::size_t e = chunk.find('\r', b);
            if (e == std::string::npos) e = chunk.size();
            if (e == chunk.size() && b == e && b > 0) break;  // the "\r" of "\r\n"
            const std::string line = chunk.substr(b, e - b);
            b = e + 1;
            const LineCheck at{file, ++number};
            const std::size_t start = line.find_first_not_of(" \t");
            if (start == std::string::npos) continue;
            const std::size_t end = std::min(line.find_first_of(" \t", start), line.size());
            const std::string tag = line.substr(start, end - start);
            if (tag == "v" || tag == "vn" || tag == "vt") {
                check_numbers(at, tag, line.c_str() + end);
            } else if (tag == "f") {
                check_face(at, line.substr(end));
            } else if (tag == "mtllib") {
                std::size_t p = end;
                while ((p = line.find_first_not_of(" \t", p)) != std::string::npos) {
                    const std::size_t q = std::min(line.find_first_of(" \t", p), line.size());
                    check_input_file((dir / line.substr(p, q - p)).string(), "OBJ material library",
                                     kMaxMeshFileBytes);
                    p = q;
                }
            }
        }
    }
}

}  // namespace

MeshData load_obj(const std::string& file, bool want_file_normals) {
    if (file.empty()) throw InputError("file: expected an OBJ file name");
    check_lines(file);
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
