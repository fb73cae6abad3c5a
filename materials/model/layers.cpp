// SPDX-License-Identifier: Apache-2.0
#include "materials/model/layers.h"

#include <string>
#include <variant>

#include "imaging/error.h"
#include "materials/model/scene.h"

namespace specula {
namespace {

// Appends the stack of material `i` bottom first (the order layers are written in), following
// nested layered materials; `path` holds the layered materials being expanded, for cycles.
void expand(const Scene& s, int i, std::vector<int>& path, std::vector<int>& out,
            const std::string& at) {
    const MaterialDesc& m = s.materials[std::size_t(i)];
    if (m.layers.empty()) {
        out.push_back(i);
        return;
    }
    for (int p : path)
        if (p == i)
            throw InputError(at + ": material '" + m.name +
                             "' contains itself through its layers; expected a stack of "
                             "materials without cycles");
    path.push_back(i);
    for (std::size_t k = 0; k < m.layers.size(); ++k) {
        const int j = s.find_material(m.layers[k]);
        if (j < 0)
            throw InputError(at + "/layers/" + std::to_string(k) + ": refers to no material ('" +
                             m.layers[k] + "')");
        expand(s, j, path, out, at);
    }
    path.pop_back();
}

std::vector<int> bottom_first(const Scene& s, int material, const std::string& at) {
    std::vector<int> path, out;
    expand(s, material, path, out, at);
    return out;
}

}  // namespace

std::vector<int> layer_stack(const Scene& s, int material) {
    std::vector<int> out = bottom_first(s, material, s.source);
    return {out.rbegin(), out.rend()};
}

void check_layers(const Scene& s) {
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const MaterialDesc& m = s.materials[i];
        if (m.layers.empty()) continue;
        const std::string at = s.source + ": /materials/" + m.name;
        const glm::dvec3* c = std::get_if<glm::dvec3>(&m.color);
        const bool irid = m.irid != 0 || m.irid_thickness != 0 || m.irid_turbulence != 0;
        if (!m.terms.empty() || m.normal || !c || *c != glm::dvec3(1) || irid)
            throw InputError(at +
                             "/layers: a layered material is shaded by its layers alone; "
                             "expected no colour, terms, normal or irid beside \"layers\" (give "
                             "them to a layer)");
        const std::vector<int> stack = bottom_first(s, int(i), at);
        if (int(stack.size()) > kMaxLayers)
            throw InputError(at + "/layers: " + std::to_string(stack.size()) +
                             " layers after nested layered materials are expanded; at most " +
                             std::to_string(kMaxLayers));
        for (int j : stack)
            if (s.materials[std::size_t(j)].has_interior())
                throw InputError(
                    at + "/layers: layer '" + s.materials[std::size_t(j)].name +
                    "' has an interior of its own (ior, fade, caustics or dispersion); a "
                    "layer shades the surface and the interior is the layered material's, so "
                    "expected them on '" +
                    m.name + "'");
    }
}

}  // namespace specula
