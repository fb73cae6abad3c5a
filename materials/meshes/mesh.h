// SPDX-License-Identifier: Apache-2.0
// Triangle meshes in object space: read from Wavefront OBJ or tessellated from a primitive,
// with vertex normals (the plain average of the adjacent faces' normals, an angle-weighted
// average, or the file's) and UVs when present. Shared by the `mesh` shape plugin, the
// Gouraud vertex shading (materials/meshes/mesh_shading.h) and the POV-Ray export (mesh2), so that
// all three see the same triangles, normals and UVs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace specula {

class ParamSet;

/// How a mesh is shaded (the three classic polygon-rendering methods).
enum class MeshShading {
    Flat,     // one normal per face: the face's own
    Gouraud,  // the illumination model at the vertices, intensities interpolated
    Phong,    // normals interpolated and renormalised, the model per pixel
};
MeshShading mesh_shading_from(const std::string& name);

/// Where vertex normals come from.
enum class NormalRule {
    Average,  // N_v = sum_k N_k / |sum_k N_k| over the faces k around v (unit face normals)
    Angle,    // the same sum, each N_k weighted by the face's angle at v (Thuermer-Wuethrich)
    File,     // the OBJ's own `vn` (refused when the file has none)
};

struct MeshData {
    std::vector<glm::dvec3> positions;  // object space
    std::vector<glm::uvec3> faces;      // indices into positions, one per triangle
    /// Unit vertex normals and, per face, the three indices into them.
    std::vector<glm::dvec3> normals;
    std::vector<glm::uvec3> normal_index;
    /// Texture coordinates and their per-face indices; both empty when the mesh has none.
    std::vector<glm::dvec2> uvs;
    std::vector<glm::uvec3> uv_index;

    bool has_uv() const { return !uvs.empty(); }
};

/// The unit normal of triangle (a, b, c), (b - a) x (c - a) normalised; zero when degenerate.
glm::dvec3 face_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

/// Vertex normals over `positions` from the faces around each vertex (`rule` Average or
/// Angle), and normal_index = faces. Zero-area faces add nothing; a vertex whose weighted
/// normals sum to zero (a sheet folded back on itself, inconsistent winding) or that no
/// proper face touches gets the normal of the first proper face around it, else +y, so that
/// every normal is unit length.
void compute_vertex_normals(MeshData& mesh, NormalRule rule);

/// Tessellated primitives, centred at the origin with y as the axis, with UVs (u around the
/// axis from +x, v along it) and exact analytic vertex normals replaced by `rule`'s averages.
/// `segments` around, `rings` along (>= 3 and >= 2).
MeshData uv_sphere(double radius, int segments, int rings);
MeshData cylinder(double radius, double height, int segments, int rings);  // open tube
MeshData torus(double major, double minor, int segments, int rings);

/// Reads a Wavefront OBJ (polygons fanned into triangles). Throws InputError "file: <file>:
/// <what>" (or "normals: ..."), starting with the parameter's name as PluginInfo::check
/// answers, naming the line of a coordinate that is not a finite number.
MeshData load_obj(const std::string& file, bool want_file_normals);

/// The mesh a `mesh` shape's parameters describe, normals made by their rule. Meshes are
/// cached by their parameters for the process, so a scene's several uses of one shape
/// (bounds, renderer, export) read a file once.
/// Throws load_obj's errors.
std::shared_ptr<const MeshData> build_mesh(const ParamSet& p);

}  // namespace specula
