// SPDX-License-Identifier: Apache-2.0
#include "translator/conventions.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "translator/sdl.h"

namespace specula {

glm::dvec3 to_pov(const glm::dvec3& v) {
    return {v.x, v.y, -v.z};
}

glm::dvec3 pov_rotation(const glm::dvec3& d) {
    return {-d.x, -d.y, d.z};
}

std::array<double, 12> pov_matrix(const std::array<double, 12>& m) {
    std::array<double, 12> out = m;
    // Entry (row r, column c) of the 4x3 layout is m[3r + c]; z is row 2 / column 2, and the
    // translation row 3 is a point whose z mirrors.
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 3; ++c) {
            const bool row_z = r == 2, col_z = c == 2;
            if (r < 3 ? (row_z != col_z) : col_z) out[3 * r + c] = -m[3 * r + c];
        }
    return out;
}

std::string pov_transform(const std::vector<TransformStep>& steps) {
    std::string s;
    for (const TransformStep& t : steps) {
        switch (t.kind) {
            case TransformStep::Kind::Translate:
                s += " translate " + sdl_vector(to_pov(t.v));
                break;
            case TransformStep::Kind::Rotate:
                s += " rotate " + sdl_vector(pov_rotation(t.v));
                break;
            case TransformStep::Kind::Scale:
                s += " scale " + sdl_vector(t.v);
                break;
            case TransformStep::Kind::Matrix: {
                const std::array<double, 12> m = pov_matrix(t.m);
                s += " matrix <";
                for (int i = 0; i < 12; ++i)
                    s += (i ? ", " : "") + sdl_number(m[i]);
                s += ">";
                break;
            }
        }
    }
    return s;
}

glm::dvec3 from_pov(const glm::dvec3& v) {
    return to_pov(v);
}

glm::dvec3 rotation_from_pov(const glm::dvec3& degrees) {
    return pov_rotation(degrees);
}

std::array<double, 12> matrix_from_pov(const std::array<double, 12>& m) {
    return pov_matrix(m);
}

double ns_from_phong_size(double phong_size) {
    return phong_size;
}

double blinn_ns_from_roughness(double roughness) {
    return 1.0 / roughness;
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

Bounds finite_bounds(const Scene& scene, const Registry& reg) {
    glm::dvec3 lo = scene.camera.location, hi = scene.camera.location;
    auto grow = [&](const glm::dvec3& a, const glm::dvec3& b) {
        lo = glm::min(lo, a);
        hi = glm::max(hi, b);
    };
    // Each shape reports its own placed bounds; infinite ones (planes) are left out.
    for (const ObjectDesc& o : scene.objects) {
        const ShapePlugin* p = reg.find<ShapePlugin>(o.shape.type);
        if (!p) continue;
        const Aabb b = p->create(o.shape.params, o.transform, RenderFrame{})->bounds();
        if (!b.infinite) grow(b.lo, b.hi);
    }
    return {(lo + hi) * 0.5, glm::length(hi - lo) * 0.5};
}

glm::dvec3 parallel_light_center(const Bounds& b, const glm::dvec3& direction) {
    return b.center - glm::normalize(direction) * (2.0 * b.radius + kParallelLightMargin);
}

}  // namespace specula
