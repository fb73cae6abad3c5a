// SPDX-License-Identifier: Apache-2.0
#include "renderer/bump_mapping.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace specula {
namespace {

// The height pattern's value at pattern-space point q: an image's greyscale, else the value.
double bump_height(const CompiledBump& b, const glm::dvec3& q, const SurfaceInteraction& si) {
    if (b.raster) return bump_greyscale(b.pattern->color({q, {}, {}}, si).rgb);
    const double v = b.pattern->value(q, si);
    return b.slope_map.empty() ? v : povray_slope_map_height(b.slope_map, v);
}

glm::dvec3 perturbed(const CompiledBump& b, const SurfaceInteraction& si,
                     const glm::dmat3& object_from_render);

// The height pattern's point for object-space (or uv) point p: through the placement's steps
// and its warps.
glm::dvec3 bump_point(const CompiledBump& b, const glm::dvec3& p) {
    return b.warps.apply(glm::dvec3(b.from_object * glm::dvec4(p, 1.0)));
}

// POV-Ray's normal_map (docs/povray-semantics.md 11.9): the pattern's value picks one or two
// entries; each entry's normal, unit in the pattern's frame, blends there by the map's weights,
// and the blend goes back by M^-T, normalised. An entry's own frame is carried to the
// pattern's by M^-T (normalised), as POV-Ray's entries return into their enclosing frame.
glm::dvec3 blended(const CompiledBump& b, const SurfaceInteraction& si,
                   const glm::dmat3& object_from_render) {
    const glm::dmat3 pattern_from_render = glm::dmat3(b.frame) * object_from_render;
    const glm::dmat3 to_pattern = glm::inverse(glm::transpose(pattern_from_render));
    const auto entry = [&](std::size_t i) {
        return glm::normalize(to_pattern * perturbed(*b.entries[i], si, object_from_render));
    };
    if (b.style == MapStyle::Average) {
        // POV-Ray's average: every entry's normal by its weight, over the weights' sum.
        glm::dvec3 sum(0.0);
        for (std::size_t i = 0; i < b.entries.size(); ++i)
            sum += b.entry_values[i].value * entry(i);
        return glm::normalize(glm::transpose(pattern_from_render) *
                              (sum / total_weight(b.entry_values)));
    }
    const glm::dvec3 q = bump_point(b, si.P_object);
    const MapSpan s = map_span(b.entry_values, b.style, b.pattern->value(q, si));
    glm::dvec3 out = entry(s.cur);
    if (s.prev != s.cur) out = (1.0 - s.f) * entry(s.prev) + s.f * out;
    return glm::normalize(glm::transpose(pattern_from_render) * out);
}

// The perturbed unit normal in render space, in double; si.N itself where nothing changes it.
glm::dvec3 perturbed(const CompiledBump& b, const SurfaceInteraction& si,
                     const glm::dmat3& object_from_render) {
    const glm::dvec3 n(si.N);
    if (!b.entries.empty()) return blended(b, si, object_from_render);
    if (b.method == BumpMethod::PovRay) {
        // docs/povray-semantics.md 10.1: the normal into pattern space by the inverse transpose of the
        // pattern-to-render map M (that is, by M^T), normalised; perturbed in POV-Ray's axes
        // (z mirrored, translator/conventions.h); back by M^-T and normalised again.
        // uv-mapped, POV-Ray reads the pattern at (u, v, 0) through the normal's own transforms
        // only and perturbs the world normal carried through those same transforms: the
        // object's transformation is never applied (normal.cpp: Perturb_Normal's uv_mapping
        // branch skips the outer warps, where the object's transform lands), and nothing of
        // the uv directions enters the frame, which stays X' = N x y.
        const bool uv = b.mapping == Mapping::UV;
        const glm::dmat3 pattern_from_render =
            uv ? glm::dmat3(b.frame) : glm::dmat3(b.frame) * object_from_render;
        const glm::dvec3 q =
            bump_point(b, uv ? glm::dvec3(si.uv.x, si.uv.y, 0.0) : glm::dvec3(si.P_object));
        glm::dvec3 np = glm::normalize(glm::inverse(glm::transpose(pattern_from_render)) * n);
        np.z = -np.z;
        glm::dvec3 out;
        if (b.raster) {
            double g[3];
            // Off a `once` image the normal is not changed.
            if (!b.raster->bump_map_heights(q, g)) return n;
            if (same_height(g[0], g[1]) && same_height(g[1], g[2])) return n;
            out = povray_bump_map_normal(np, g[0], g[1], g[2], b.size);
        } else if (b.form) {
            out = b.form->perturb(q, np, b.size);
        } else {
            double v[4];
            const glm::dvec3* dir = slope_directions();
            for (int k = 0; k < 4; ++k) {
                const glm::dvec3 dk(dir[k].x, dir[k].y, -dir[k].z);
                // Around the warped point, as POV-Ray samples it: the pattern's turbulence
                // warp moves the centre only.
                v[k] = b.pattern->value_around(q, b.step * dk, si);
                if (!b.slope_map.empty()) v[k] = povray_slope_map_height(b.slope_map, v[k]);
            }
            if (same_height(v[0], v[1]) && same_height(v[1], v[2]) && same_height(v[2], v[3]))
                return n;
            out = povray_slope_normal(np, v, b.size, b.step);
        }
        out = glm::normalize(out);
        out.z = -out.z;
        return glm::normalize(glm::transpose(pattern_from_render) * out);
    }
    // Blinn's: b = A h(u, v), differentiated centrally along u and v.
    const glm::dvec3 pu(si.dpdu), pv(si.dpdv);
    const glm::dmat3& to_object = object_from_render;
    const auto height = [&](double du, double dv) {
        const glm::dvec3 q =
            b.mapping == Mapping::UV
                ? bump_point(b, {si.uv.x + du, si.uv.y + dv, 0.0})
                : bump_point(b, glm::dvec3(si.P_object) + to_object * (du * pu + dv * pv));
        return b.size * bump_height(b, q, si);
    };
    const double u0 = height(-b.step, 0.0), u1 = height(b.step, 0.0);
    const double v0 = height(0.0, -b.step), v1 = height(0.0, b.step);
    if (same_height(u0, u1) && same_height(v0, v1)) return n;
    const double bu = (u1 - u0) / (2.0 * b.step), bv = (v1 - v0) / (2.0 * b.step);
    const glm::dvec3 out = blinn_bump_normal(pu, pv, n, bu, bv);
    const double len = glm::length(out);
    // Degenerate tangents (a sphere's pole): no frame to perturb in.
    if (!(len > 0.0) || !std::isfinite(len)) return n;
    return out / len;
}

}  // namespace

glm::vec3 bumped_normal(const CompiledBump& b, const SurfaceInteraction& si,
                        const glm::dmat3& object_from_render) {
    return glm::vec3(perturbed(b, si, object_from_render));
}

}  // namespace specula
