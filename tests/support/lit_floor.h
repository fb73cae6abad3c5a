// SPDX-License-Identifier: Apache-2.0
// A floor's lighting for render tests that need shadows of every kind: a camera above the
// floor looking down at the origin, two point lights and a small area light (shadow edges
// and penumbrae). Tests add their own materials and objects.
#pragma once

#include "materials/params/builder.h"

namespace specula::testing {

inline SceneBuilder lit_floor(int width, int height, double area_samples) {
    SceneBuilder b;
    b.image(width, height)
        .camera(looking_at({0, 4, 9}, {0, 0.5, 0}, 55))
        .point_light({4, 7, 5}, {1, 1, 1})
        .point_light({-5, 5, 4}, {0.4, 0.4, 0.5})
        .light("area", {{"position", glm::dvec3(0, 6, -2)},
                        {"axis1", glm::dvec3(0.5, 0, 0)},
                        {"axis2", glm::dvec3(0, 0, 0.5)},
                        {"samples1", area_samples},
                        {"samples2", area_samples},
                        {"color", glm::dvec3(0.3, 0.3, 0.3)}});
    return b;
}

}  // namespace specula::testing
