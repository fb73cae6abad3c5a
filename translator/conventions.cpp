// SPDX-License-Identifier: Apache-2.0
#include "translator/conventions.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace specula {

glm::dvec3 to_pov(const glm::dvec3& v) {
    return {v.x, v.y, -v.z};
}

double phong_size_from_ns(double ns) {
    return ns;
}

double roughness_from_blinn_ns(double ns) {
    return 1.0 / ns;
}

std::optional<PovFade> pov_fade(const Attenuation& a) {
    PovFade f;
    if (a.has_fade()) {
        f.distance = a.fade_distance;
        f.power = a.fade_power;
    }
    if (!a.has_polynomial()) return f;
    if (a.a1 == 0 && a.a2 == 0) {  // a constant: 1/a0 (a0 > 0, or it was refused on load)
        f.color_scale = 1.0 / a.a0;
        return f;
    }
    if (a.has_fade() || a.a0 <= 0 || (a.a1 != 0 && a.a2 != 0)) return std::nullopt;
    const double p = a.a1 != 0 ? 1.0 : 2.0;
    const double ap = a.a1 != 0 ? a.a1 : a.a2;
    f.distance = std::pow(a.a0 / ap, 1.0 / p);
    // POV-Ray ignores a fade distance this small, so such a fade would not be the same light.
    if (!(f.distance > kFadeEpsilon) || !std::isfinite(f.distance)) return std::nullopt;
    f.power = p;
    f.color_scale = 1.0 / (2.0 * a.a0);
    return f;
}

Bounds finite_bounds(const Scene& scene) {
    glm::dvec3 lo = scene.camera.location, hi = scene.camera.location;
    auto grow = [&](const glm::dvec3& a, const glm::dvec3& b) {
        lo = glm::min(lo, a);
        hi = glm::max(hi, b);
    };
    for (const ObjectDesc& o : scene.objects) {
        if (const Sphere* s = std::get_if<Sphere>(&o.shape))
            grow(s->center - glm::dvec3(s->radius), s->center + glm::dvec3(s->radius));
        else if (const Box* b = std::get_if<Box>(&o.shape))
            grow(b->min, b->max);
    }
    return {(lo + hi) * 0.5, glm::length(hi - lo) * 0.5};
}

glm::dvec3 parallel_light_center(const Bounds& b, const glm::dvec3& direction) {
    return b.center - glm::normalize(direction) * (2.0 * b.radius + kParallelLightMargin);
}

}  // namespace specula
