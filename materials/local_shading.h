// SPDX-License-Identifier: Apache-2.0
// The local illumination model of one point, composed from a material's terms and the scene's
// lights in either precision: the entry point of the double-precision reference (DESIGN.md
// "Precision"), and what the property tests compare float against (tests/precision).
#pragma once

#include <span>

#include <glm/geometric.hpp>

#include "materials/shading.h"

namespace specula {

/// A float hit as the double-precision reference sees it: its point, normal and view
/// direction, its colour and the values its terms' prepare() left (eta, opacity,
/// transmission), all widened exactly, and its `count` inputs copied into `record`, which the
/// result points at. The renderer's `--precision double` shades from this, so that float and
/// double start from the same numbers and differ by the shading alone.
inline SurfacePointD widened(const SurfacePoint& sp, std::size_t count, double* record) {
    SurfacePointD d;
    for (std::size_t i = 0; i < count; ++i)
        record[i] = double(sp.inputs[i]);
    d.inputs = record;
    d.base = glm::dvec3(sp.base);
    d.eta = double(sp.eta);
    d.opacity = double(sp.opacity);
    d.transmission = glm::dvec3(sp.transmission);
    d.P = glm::dvec3(sp.P);
    d.N = glm::dvec3(sp.N);
    d.V = glm::dvec3(sp.V);
    return d;
}

/// The point's terms prepared, then the sum of their ambient parts and, for every light that
/// reaches the point from in front (N.L > kBacklightEpsilon), of their direct parts, with that
/// light's colour scaled by `visibility[i]` (its shadow factor; all 1 when empty). This is the
/// composition the renderer's Tracer::local makes (renderer/render.cpp), which computes the
/// visibility by tracing shadow rays; SP is SurfacePoint (float) or SurfacePointD (double).
template <class SP, class T = typename SP::Scalar>
Vec3T<T> shade_local(std::span<const ShadingTerm* const> terms, SP& sp,
                     std::span<const Light* const> lights, const Vec3T<T>& Ia,
                     std::span<const Vec3T<T>> visibility = {}) {
    for (const ShadingTerm* t : terms)
        t->prepare(sp);
    Vec3T<T> result(T(0));
    for (const ShadingTerm* t : terms)
        result += t->ambient(sp, Ia);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        BasicLightSample<T> ls;
        if (!lights[i]->illuminate(sp.P, ls)) continue;
        if (!(glm::dot(sp.N, ls.L) > T(kBacklightEpsilon))) continue;  // behind the surface
        if (!visibility.empty()) ls.Il *= visibility[i];
        for (const ShadingTerm* t : terms)
            result += t->direct(sp, ls);
    }
    return result;
}

}  // namespace specula
