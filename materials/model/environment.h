// SPDX-License-Identifier: Apache-2.0
// The environment map of a scene: an image of the universe around it at infinity, looked up by
// direction (materials/mapping/environment_mapping.h) by the rays that leave the scene. Scene-level,
// like the background, and absent (a null pointer in Scene) when the scene has none, so that
// such scenes pay nothing for it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "materials/mapping/environment_mapping.h"
#include "materials/model/transform.h"
#include "materials/params/params.h"

namespace specula {

enum class EnvironmentMode {
    traced,   // mirror rays are traced; only those that leave the scene read the map
    classic,  // mirror rays read the map at once: no object is ever seen in a reflection
};

inline const char* to_string(EnvironmentMode m) {
    return m == EnvironmentMode::traced ? "traced" : "classic";
}
inline const char* to_string(EnvironmentLayout l) {
    return l == EnvironmentLayout::sphere     ? "sphere"
           : l == EnvironmentLayout::cylinder ? "cylinder"
                                              : "cube";
}

struct EnvironmentDesc {
    EnvironmentLayout layout = EnvironmentLayout::sphere;
    EnvironmentMode mode = EnvironmentMode::traced;
    /// Camera rays that leave the scene see the map too (POV-Ray's sky_sphere); false: they
    /// see Scene::background and only reflected rays see the map.
    bool background = true;
    /// Map space -> world: the direction is carried back by its inverse as a point, as
    /// POV-Ray's sky_sphere transforms do (docs/povray-semantics.md 8), so rotations are what make sense.
    Transform transform;
    /// Uses of the `image` pattern that hold the texels, with the map's file, colour space and
    /// filter: one for the sphere (map_type spherical), the cylinder (cylindrical) and a cube
    /// cross (planar); six for a cube of face images (planar, `once`), in CubeFace order.
    std::vector<PluginUse> images;
    /// Where it was written, for messages ("scene.json: /environment").
    std::string where;

    bool cube_faces() const { return layout == EnvironmentLayout::cube && images.size() == 6; }
};
using EnvironmentPtr = std::shared_ptr<const EnvironmentDesc>;

/// The keys of a cube's six face images, in CubeFace order, in Specula's right-handed axes:
/// POV-Ray's +z' face is Specula's -z ("-z", the face the default camera looks at).
inline const char* const kCubeFaceKeys[6] = {"+x", "+y", "-z", "-x", "-y", "+z"};

}  // namespace specula
