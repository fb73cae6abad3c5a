// SPDX-License-Identifier: Apache-2.0
// What a plugin requires from the renderer. A RenderPlan is the union over the plugins a scene
// uses, and the renderer skips every stage no plugin asked for.
#pragma once

#include <cstdint>
#include <string>

namespace specula {

enum class Need : std::uint32_t {
    None = 0,
    AmbientLight = 1u << 0,     // the global ambient intensity Ia
    DirectLight = 1u << 1,      // a per-light loop (N.L, light colour)
    Emission = 1u << 2,         // light the surface gives off, summed with the ambient terms
    ShadowRays = 1u << 3,       // occlusion tests towards lights
    UV = 1u << 4,               // surface parameters (u, v): uv-mapped patterns
    TangentFrame = 1u << 5,     // dP/du, dP/dv (bump mapping, next)
    ReflectionRays = 1u << 6,   // recursive mirror rays
    RefractionRays = 1u << 7,   // transmitted rays, transparent shadows
    ObjectPoint = 1u << 8,      // the hit point in object space (solid patterns)
    Patterns = 1u << 9,         // inputs bound to patterns, evaluated per hit
    Derivatives = 1u << 10,     // ray differentials: each hit's footprint dP/dx, dP/dy
    ShadingNormals = 1u << 11,  // interpolated normals (Phong-shaded meshes), turned per hit
    VertexShading = 1u << 12,   // the model at mesh vertices, interpolated (Gouraud meshes)
};

constexpr Need operator|(Need a, Need b) {
    return Need(std::uint32_t(a) | std::uint32_t(b));
}
constexpr Need& operator|=(Need& a, Need b) {
    return a = a | b;
}
constexpr bool has(Need set, Need n) {
    return (std::uint32_t(set) & std::uint32_t(n)) != 0;
}

/// "direct_light|shadow_rays": stable names for logs and for `specula plugins`.
std::string describe(Need n);

class Registry;
struct MaterialDesc;
struct PatternBinding;
struct BumpDesc;

/// What one material needs: its terms' instance needs and those of its bindings.
Need material_needs(const MaterialDesc& m, const Registry& reg);

/// What a pattern binding needs: the per-hit evaluation and the point it reads.
Need binding_needs(const PatternBinding& b, const Registry& reg);

/// What a bump (and its normal_map's entries) needs at every hit.
Need bump_needs(const BumpDesc& b, const Registry& reg);

}  // namespace specula
