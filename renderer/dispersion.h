// SPDX-License-Identifier: Apache-2.0
// Dispersion where a ray meets a surface (docs/povray-semantics.md 6.1): the relative
// dispersion across it, taken from the ray's interiors as the relative index is, how many
// bands white light splits into there, and the index ratio a ray already split refracts by.
// The split itself is the tracer's (renderer/secondary_rays.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "materials/model/dispersion.h"
#include "renderer/compile.h"
#include "renderer/interior.h"

namespace specula {

/// What a surface does to the spectrum of the ray meeting it.
struct SurfaceDispersion {
    float ratio = 1.0f;  // d_here / d_beyond, as eta is n_here / n_beyond; 1: none
    int bands = 0;       // how many bands white light splits into here
    /// POV-Ray's test: the surface disperses unless |ratio - 1| < EPSILON.
    bool on() const { return std::abs(ratio - 1.0f) >= kSameIor; }
};

/// The dispersion across the surface of `object` for a ray inside `inside`, `entering` it or
/// not. As for the index: the atmosphere's is 1; a ray entering takes the innermost solid's
/// over the object's; one leaving the object's over the next solid out's, and then splits into
/// the larger of their two band counts (POV-Ray's ComputeRefraction); leaving a region where
/// solids overlap gives 1. An interior belongs to its object, so the object's own material
/// holds it (a facet cannot change it).
inline SurfaceDispersion dispersion_across(const CompiledScene& scene, const Interior& inside,
                                           int object, bool entering) {
    const auto solid = [&](int o) -> const CompiledMaterial& {
        return scene.materials[std::size_t(scene.object_material[std::size_t(o)])];
    };
    const CompiledMaterial& own = solid(object);
    const float here = inside.count ? solid(inside.objects[inside.count - 1]).dispersion : 1.0f;
    if (entering) return {here / own.dispersion, own.dispersion_samples};
    for (int i = inside.count - 1; i >= 0; --i)
        if (inside.objects[i] != object) {
            const CompiledMaterial& outer = solid(inside.objects[i]);
            return {here / outer.dispersion,
                    std::max(own.dispersion_samples, outer.dispersion_samples)};
        }
    return {here, own.dispersion_samples};
}

/// Whether a ray bends at the surface at all: POV-Ray continues it straight on, as a continued
/// ray, only where neither the index nor the dispersion changes.
inline bool bends(float eta, const SurfaceDispersion& sd) {
    return std::abs(eta - 1.0f) >= kSameIor || sd.on();
}

/// Whether white light splits into bands at the surface: it disperses, and the ray is not
/// already one band of an earlier split.
inline bool splits(const SurfaceDispersion& sd, const Interior& inside) {
    return sd.on() && inside.wavelength == 0.0f;
}

/// The index ratio a ray that does not split refracts by: at a dispersing surface a band's
/// own (its wavelength's index), elsewhere eta itself.
inline float refracting_eta(float eta, const SurfaceDispersion& sd, const Interior& inside) {
    return sd.on() && inside.wavelength != 0.0f ? band_ior(eta, sd.ratio, inside.wavelength) : eta;
}

}  // namespace specula
