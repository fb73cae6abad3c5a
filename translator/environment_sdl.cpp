// SPDX-License-Identifier: Apache-2.0
#include "translator/environment_sdl.h"

#include <glm/geometric.hpp>

#include "materials/model/environment.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// One image as the image pattern exports it (decoding, bakes, interpolate, once).
std::string image_sdl(const Registry& reg, const PluginUse& use, const PovContext& ctx,
                      const std::string& where) {
    PovContext c = ctx;
    c.where = where;
    const PovPlugin p = require_pov_plugin(reg, PluginKind::Pattern, use.type, where);
    return p.impl.emit(p.info, use.params, c);
}

// The map's pigment, evaluated by POV-Ray at the (transformed) unit direction.
std::string map_pigment(const EnvironmentDesc& env, const Registry& reg, const PovContext& ctx) {
    switch (env.layout) {
        case EnvironmentLayout::sphere:
            return "pigment { " + image_sdl(reg, env.images[0], ctx, env.where) + " }";
        case EnvironmentLayout::cylinder:
            // t = (1 + y) / 2: the point's inverse transform is y' = (y + 1) / 2.
            return "pigment { " + image_sdl(reg, env.images[0], ctx, env.where) +
                   " scale <1, 2, 1> translate <0, -1, 0> }";
        case EnvironmentLayout::cube:
            break;
    }
    if (!env.cube_faces())
        return "pigment { " + image_sdl(reg, env.images[0], ctx, env.where) + " warp { cubic } }";
    // POV-Ray's cubic pattern picks the face in its +x, +y, +z, -x, -y, -z order; each face's
    // image is the cross's cell, scaled to the unit square. Warps and transforms act on the
    // point in the reverse of the order written, so the cell transform written before the
    // warp is undone after it.
    std::string s = "pigment { cubic";
    for (int i = 0; i < 6; ++i) {
        const std::string where = env.where + "/faces/" + kCubeFaceKeys[i];
        s += "\n    pigment { " + image_sdl(reg, env.images[std::size_t(i)], ctx, where) +
             " scale <0.25, " + sdl_number(1.0 / 3.0) + ", 1> translate <" +
             sdl_number(environment_detail::kCellS[i]) + ", " +
             sdl_number(environment_detail::kCellT[i]) + ", 0> warp { cubic } }";
    }
    return s + "\n  }";
}

// Unreflected rays see the background colour: a box round everything in that colour, lit by
// its emission alone, hidden from mirror rays (and from the refracted rays they spawn, which
// POV-Ray still counts as reflection rays) and from shadows. A mesh, not a solid: a solid
// round the camera would enter every ray's interior list, and POV-Ray's Fresnel then takes a
// ray leaving glass for one leaving into the glass itself (ComputeRelativeIOR reads the last
// interior entered, the glass, as the one beyond), so internal Fresnel reflections would vanish.
// A mesh without inside_vector has no inside.
std::string background_box(const Scene& scene, const Bounds& bounds) {
    const double r =
        10.0 * (bounds.radius + glm::length(scene.camera.location - bounds.center)) + 1e3;
    const glm::dvec3 c = to_pov(bounds.center);
    const auto corner = [&](int i) {
        return sdl_vector(c + r * glm::dvec3(i & 4 ? 1 : -1, i & 2 ? 1 : -1, i & 1 ? 1 : -1));
    };
    // The six faces as corner indices (bit 2: x, bit 1: y, bit 0: z), two triangles each.
    static const int kQuads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                     {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    std::string s =
        "// The background colour for rays never reflected (the map is not the "
        "background)\nmesh {\n";
    const auto triangle = [&](int i, int j, int k) {
        return "  triangle { " + corner(i) + ", " + corner(j) + ", " + corner(k) + " }\n";
    };
    for (const auto& q : kQuads)
        s += triangle(q[0], q[1], q[2]) + triangle(q[0], q[2], q[3]);
    return s + "  texture { pigment { rgb " + sdl_vector(scene.background) +
           " } finish { ambient 0 diffuse 0 emission 1 } }\n  no_reflection no_shadow\n}\n";
}

}  // namespace

std::string environment_sdl(const Registry& reg, const PovContext& ctx) {
    const Scene& scene = ctx.scene;
    if (!scene.environment) return "";
    const EnvironmentDesc& env = *scene.environment;
    std::string s = "// Environment map (" + std::string(to_string(env.layout)) + ", " +
                    to_string(env.mode) + ")\nsky_sphere {\n  " + map_pigment(env, reg, ctx) +
                    pov_transform(env.transform.steps()) + "\n}\n";
    if (env.background) return s;
    return s + background_box(scene, ctx.bounds);
}

std::string environment_object_modifiers(const Scene& scene) {
    return scene.environment && scene.environment->mode == EnvironmentMode::classic
               ? " no_reflection"
               : "";
}

}  // namespace specula
