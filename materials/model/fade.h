// SPDX-License-Identifier: Apache-2.0
// POV-Ray's interior fade (docs/povray-semantics.md 6): what light keeps after travelling a
// distance inside a solid, applied where it leaves the solid.
#pragma once

#include <cmath>

#include <glm/exponential.hpp>
#include <glm/vec3.hpp>

namespace specula {

/// A solid's fade, as the renderer holds it.
struct Fade {
    float distance = 0, power = 0;
    glm::vec3 colour{0.0f};
    /// POV-Ray fades where |fade_distance| > EPSILON (1e-10), whatever the power: with power 0
    /// light keeps colour + (1 - colour) / 2 at every distance, a quirk it documents.
    bool on() const { return distance > 1e-10f; }
    /// Shadow rays fade only for a power above 0 (POV-Ray's ComputeShadowTexture).
    bool on_shadows() const { return on() && power > 0; }
};

/// The factor per channel after `d` inside: exp(-(1 - colour) d / distance) for a power of
/// 1000 and more, colour + (1 - colour) / (1 + (d / distance)^power) below.
inline glm::vec3 fade_factor(const Fade& f, float d) {
    const float x = d / f.distance;
    if (f.power >= 1000) return glm::exp(-(glm::vec3(1.0f) - f.colour) * x);
    return f.colour + (glm::vec3(1.0f) - f.colour) / (1.0f + std::pow(x, f.power));
}

}  // namespace specula
