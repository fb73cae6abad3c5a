// SPDX-License-Identifier: Apache-2.0
// A small scene with every stage of the local model in use and edges of every kind (silhouettes,
// shadows, highlights), for tests of whole renders.
#pragma once

#include "materials/params/builder.h"

namespace specula::testing {

// Every stage in use: ambient, diffuse, both highlights, two lights of both kinds.
inline Scene busy_scene() {
    return SceneBuilder()
        .image(40, 30)
        .camera(looking_at({1, 2, 6}, {0, 0.5, 0}, 50))
        .background({0.05, 0.1, 0.2})
        .point_light({4, 6, 4}, {1, 0.9, 0.8})
        .directional_light({-1, -2, -0.5}, {0.3, 0.3, 0.4})
        .material("shiny", Material::phong().color({0.8, 0.2, 0.1}).ns(25))
        .material("satin", Material::blinn_phong().color({0.2, 0.4, 0.8}).ns(60))
        .sphere({0, 1, 0}, 1, "shiny")
        .box({1.2, 0, -1}, {2.2, 1, 0}, "satin")
        .plane({0, 1, 0}, 0, "satin")
        .build();
}

}  // namespace specula::testing
