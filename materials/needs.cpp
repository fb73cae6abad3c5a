// SPDX-License-Identifier: Apache-2.0
#include "materials/needs.h"

namespace specula {

std::string describe(Need n) {
    static const std::pair<Need, const char*> names[] = {{Need::AmbientLight, "ambient_light"},
                                                         {Need::DirectLight, "direct_light"},
                                                         {Need::ShadowRays, "shadow_rays"},
                                                         {Need::UV, "uv"},
                                                         {Need::TangentFrame, "tangent_frame"},
                                                         {Need::ReflectionRays, "reflection_rays"},
                                                         {Need::RefractionRays, "refraction_rays"},
                                                         {Need::ObjectPoint, "object_point"},
                                                         {Need::Patterns, "patterns"},
                                                         {Need::Derivatives, "derivatives"},
                                                         {Need::ShadingNormals, "shading_normals"},
                                                         {Need::VertexShading, "vertex_shading"}};
    std::string s;
    for (const auto& [bit, name] : names)
        if (has(n, bit)) s += (s.empty() ? "" : "|") + std::string(name);
    return s.empty() ? "none" : s;
}

}  // namespace specula
